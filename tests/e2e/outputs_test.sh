#!/usr/bin/env bash
# End-to-end: every output all or nothing, and the file name decides the
# format. A tool that fails writes none of its outputs and leaves no
# temporary file; an output named for another format, or two outputs with
# one path, is a usage error (exit 1).
# Usage: outputs_test.sh BIN_DIR SOURCE_DIR
set -u
bin=$1
src=$2
work=$(mktemp -d)
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"

no_temporaries() {  # no_temporaries DIR
  [ -z "$(find "$1" -name '.*.tmp.*')" ] || fail "temporary files left in $1: $(find "$1" -name '.*.tmp.*')"
}
absent() { for f in "$@"; do [ ! -e "$f" ] || fail "$f was written"; done; }

fleet=$src/pipelines/sample-fleet
boat=$fleet/cr10/boat.txtpb

# The file name decides the format.
expect_rc 1 "$bin/hullgen" --loa 12 --lwl 10.8 --beam 3.7 --canoe-draft 0.42 --displacement 5600 -o "$work/x.pb"
expect_in "$work/stderr" "-o $work/x.pb: an ORC offset file is written here, so the file name must end in .off"
absent "$work/x.pb"
expect_rc 0 "$bin/off2hull" "$fleet/cr10/boat.off" -o "$work/hull.pb"
expect_rc 1 "$bin/off2hull" "$fleet/cr10/boat.off" -o "$work/hull.html"
expect_in "$work/stderr" "must end in .pb, .txtpb or .json"
expect_rc 1 "$bin/orcdump" --binary "$work/hull.pb" -o "$work/x.txtpb"
expect_in "$work/stderr" "--binary asks for binary, but -o $work/x.txtpb names a text file"
absent "$work/x.txtpb"
expect_rc 1 "$bin/orcdump" --json "$work/hull.pb" -o "$work/x.pb"
absent "$work/x.pb"
expect_rc 0 "$bin/orcdump" --json "$work/hull.pb" -o "$work/hull.json"
expect_rc 1 "$bin/lpp" "$work/hull.pb" "$boat" -o "$work/hull.pb"
expect_in "$work/stderr" "is also an input"

# The stages of cr10, with a synthetic polar.
expect_rc 0 "$bin/lpp" "$work/hull.pb" "$boat" -o "$work/lpp.pb"
expect_rc 0 "$bin/riganal" "$boat" "$work/lpp.pb" -o "$work/rig.pb"
expect_rc 1 "$bin/riganal" "$boat" "$work/lpp.pb" -o "$work/rig.csv"
expect_rc 0 "$bin/../test-bin/write_synthetic_polar" "$work/polar.pb"
expect_rc 0 "$bin/da-nmp" "$work/polar.pb" "$work/lpp.pb" "$work/rig.pb" "$boat" -o "$work/rated.pb"
expect_rc 1 "$bin/da-nmp" "$work/polar.pb" "$work/lpp.pb" "$work/rig.pb" "$boat" -o "$work/rated.txt"
rated=("$work/rated.pb" "$work/lpp.pb" "$work/rig.pb" "$boat")

# certify: two outputs with one path, an HTML page named .pb.
expect_rc 1 "$bin/certify" "${rated[@]}" -o "$work/c.pb" --html "$work/c.pb"
expect_in "$work/stderr" "--html $work/c.pb: an HTML page is written here"
expect_rc 1 "$bin/certify" "${rated[@]}" -o "$work/c.txt" --text "$work/c.txt"
expect_rc 1 "$bin/certify" "${rated[@]}" -o "$work/c.pb" --text "$work/c.html"
expect_rc 1 "$bin/certify" "${rated[@]}" -o "$work/c.pb" --html "$work/c.html" --text "$work/./c.html"
absent "$work/c.pb" "$work/c.html" "$work/c.txt"
# A later output that cannot be written: no certificate either.
expect_rc 1 "$bin/certify" "${rated[@]}" -o "$work/c.pb" --html "$work/missing/c.html"
expect_in "$work/stderr" "the folder $work/missing does not exist"
absent "$work/c.pb"
mkdir -p "$work/c.txt/in-the-way"
expect_rc 1 "$bin/certify" "${rated[@]}" -o "$work/c.pb" --html "$work/c.html" --text "$work/c.txt"
expect_in "$work/stderr" "$work/c.txt: is a folder"
absent "$work/c.pb" "$work/c.html"
rm -r "$work/c.txt"
if [ "$(id -u)" -ne 0 ]; then  # root writes into read-only folders
  mkdir "$work/ro" && chmod a-w "$work/ro"
  expect_rc 1 "$bin/certify" "${rated[@]}" -o "$work/c.pb" --text "$work/ro/c.txt"
  absent "$work/c.pb"
fi
expect_rc 0 "$bin/certify" "${rated[@]}" -o "$work/c.pb" --html "$work/c.html" --text "$work/c.txt"
[ -s "$work/c.pb" ] && [ -s "$work/c.html" ] && [ -s "$work/c.txt" ] || fail "certify wrote not all three"
no_temporaries "$work"

# score: the same for results and their renderings.
cat >"$work/race.txtpb" <<RACE
name: "Outputs race"
course { kind: COURSE_KIND_WINDWARD_LEEWARD distance_nm: 6 }
method: SCORING_METHOD_TIME_ON_DISTANCE
entries { certificate: "GER1010" elapsed: "1:05:00" }
RACE
expect_rc 1 "$bin/score" "$work/race.txtpb" "$work/c.pb" -o "$work/r.pb" --html "$work/missing/r.html"
absent "$work/r.pb"
expect_rc 1 "$bin/score" "$work/race.txtpb" "$work/c.pb" -o "$work/r.pb" --csv "$work/r.txt"
expect_in "$work/stderr" "--csv $work/r.txt: CSV is written here, so the file name must end in .csv"
expect_rc 1 "$bin/score" "$work/race.txtpb" "$work/c.pb" -o "$work/c.pb"
expect_in "$work/stderr" "is also an input"
absent "$work/r.pb" "$work/r.txt" "$work/r.csv" "$work/r.html"
expect_rc 0 "$bin/score" "$work/race.txtpb" "$work/c.pb" -o "$work/r.pb" --text --csv --html
[ -s "$work/r.txt" ] && [ -s "$work/r.csv" ] && [ -s "$work/r.html" ] || fail "score wrote not all"
no_temporaries "$work"

# orcfeed import: a file in the way is the user's error; nothing written.
feed=$src/tests/data/feed/fin-excerpt.csv
echo "not a folder" >"$work/certs"
expect_rc 1 "$bin/orcfeed" import "$feed" -o "$work/certs"
expect_in "$work/stderr" "$work/certs: is a file"
expect_rc 1 "$bin/orcfeed" import "$feed" -o "$work/certs/sub"
absent "$work/certs/sub"
if [ "$(id -u)" -ne 0 ]; then
  mkdir -p "$work/ro2" && chmod a-w "$work/ro2"
  expect_rc 1 "$bin/orcfeed" import "$feed" -o "$work/ro2/certs"
  expect_rc 1 "$bin/orcfeed" import "$feed" -o "$work/ro2"
fi
# A clean import after one with a bad record leaves no stale left-out.txt.
expect_rc 2 "$bin/orcfeed" import "$feed" -o "$work/feed"
[ -f "$work/feed/left-out.txt" ] || fail "no left-out.txt for a bad record"
grep -v BADUP1201 "$feed" >"$work/clean.csv"
expect_rc 0 "$bin/orcfeed" import "$work/clean.csv" -o "$work/feed"
absent "$work/feed/left-out.txt"
expect_rc 1 "$bin/orcfeed" recompute "$feed" -o "$work/r.json"
expect_in "$work/stderr" "must end in .jsonl or .ndjson"
no_temporaries "$work"
echo "outputs: all checks passed"
