#!/usr/bin/env bash
# End-to-end: riganal -> da-nmp -> certify on the sample cr10 with a
# synthetic polar (hull quantities from a RatingHullInputs file and from
# off2hull -> lpp), orcfeed import of a feed excerpt, and score over a
# certificate of each kind; bad inputs give exit 1 and no output.
# rating_tools_test.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$src/tests/e2e/lib.sh"

boat=$src/pipelines/sample-fleet/cr10/boat.txtpb
hull=$src/tests/data/rating/cr10_rating_hull.txtpb
expect_rc 0 "$bin/riganal" "$boat" "$src/tests/data/rig/cr10_hull.txtpb" -o "$work/rig.pb"
expect_rc 0 "$bin/../test-bin/write_synthetic_polar" "$work/polar.pb"

# Two hand-written files of hull quantities (one for riganal, one for the
# rating) are not made from one another: a mixture the user must allow.
expect_rc 1 "$bin/da-nmp" "$work/polar.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/rated.pb"
expect_in "$work/stderr" "$work/rig.pb was made from another lpp.pb"
[ ! -e "$work/rated.pb" ] || fail "da-nmp wrote output for mixed inputs"
expect_rc 2 "$bin/da-nmp" "$work/polar.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/rated.pb" --allow-mixed
expect_in "$work/stderr" "Cruiser/Racer complying with Appendix 1"
expect_in "$work/stderr" "RS 0.13 %"

expect_rc 2 "$bin/certify" "$work/rated.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/cert.pb" --allow-mixed \
  --html "$work/cert.html" --text "$work/cert.txt" --issue-date 2026-09-01
expect_in "$work/stderr" "RefNo GER1010"
expect_in "$work/cert.html" "Cirrus"
expect_in "$work/cert.html" "<svg"
expect_in "$work/cert.txt" "Time allowances in secs/NM"
expect_in "$work/cert.txt" "1 Sep 2026"
# The synthetic polar is not vpp-solve's: the certificate says so on its face.
expect_in "$work/cert.html" "written by write_synthetic_polar, not by vpp-solve"
expect_in "$work/cert.txt" "Read before use"
expect_in "$work/cert.txt" "Warning, certify:"  # the mixture allowed above, on the face
"$bin/orcdump" "$work/cert.pb" >"$work/cert.txtpb" || fail "orcdump of cert.pb"
expect_in "$work/cert.txtpb" 'tool: "certify"'
# Same inputs, same bytes.
expect_rc 2 "$bin/certify" "$work/rated.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/again.pb" --allow-mixed \
  --issue-date 2026-09-01
cmp -s "$work/cert.pb" "$work/again.pb" || fail "certify is not deterministic"

# The hull quantities from lpp.pb itself: off2hull -> lpp on the sample.
expect_rc 0 "$bin/off2hull" "$src/pipelines/sample-fleet/cr10/boat.off" -o "$work/hull.pb"
expect_rc 0 "$bin/lpp" "$work/hull.pb" "$boat" -o "$work/lpp.pb"
expect_rc 0 "$bin/riganal" "$boat" "$work/lpp.pb" -o "$work/rig-lpp.pb"
expect_rc 0 "$bin/da-nmp" "$work/polar.pb" "$work/lpp.pb" "$work/rig-lpp.pb" "$boat" -o "$work/rated-lpp.pb"
expect_rc 0 "$bin/certify" "$work/rated-lpp.pb" "$work/lpp.pb" "$work/rig-lpp.pb" "$boat" \
  -o "$work/cert-lpp.txtpb" --text "$work/cert-lpp.txt"
expect_in "$work/cert-lpp.txtpb" 'role: "lpp"'
expect_in "$work/cert-lpp.txt" "IMS L"
expect_in "$work/cert-lpp.txt" "LSM0"
expect_in "$work/cert-lpp.txt" "Stability and crew"

# The whole chain with vpp-solve's prediction: a rating, so no stand-in
# note; warnings the solver records (exit 2) would be on the face instead.
expect_ok() {  # expect_ok COMMAND...: exit 0 or 2 (done, warnings recorded)
  "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  [ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || { cat "$work/stderr" >&2; fail "'$*' exited $rc"; }
}
expect_ok "$bin/vpp-solve" "$work/lpp.pb" "$work/rig-lpp.pb" "$boat" -o "$work/vpp.pb"
expect_ok "$bin/da-nmp" "$work/vpp.pb" "$work/lpp.pb" "$work/rig-lpp.pb" "$boat" -o "$work/rated-vpp.pb"
expect_rc 0 "$bin/certify" "$work/rated-vpp.pb" "$work/lpp.pb" "$work/rig-lpp.pb" "$boat" \
  -o "$work/cert-vpp.pb" --text "$work/cert-vpp.txt"
"$bin/orcdump" "$work/cert-vpp.pb" >"$work/cert-vpp.txtpb" || fail "orcdump of cert-vpp.pb"
expect_in "$work/cert-vpp.txtpb" 'polar_tool: "vpp-solve"'
! grep -q "Not a rating of this boat" "$work/cert-vpp.txt" || fail "vpp-solve's certificate says it is no rating"

# The feed excerpt has one bad record: the rest is imported, exit 2.
expect_rc 2 "$bin/orcfeed" import "$src/tests/data/feed/fin-excerpt.json" -o "$work/feed" --html --text
expect_in "$work/stderr" "fin-excerpt.json:4: record RefNo BADIMSL01: field IMSL: null"
[ -f "$work/feed/04140004VE8.pb" ] || fail "orcfeed import wrote no 04140004VE8.pb"
expect_in "$work/feed/left-out.txt" "BADIMSL01"
expect_in "$work/feed/04140004VE8.html" "Not in ORC&#39;s feed: the rig measurements"
expect_in "$work/feed/04140004VE8.txt" "Not in ORC's feed: the rig measurements"
expect_rc 2 "$bin/orcfeed" recompute "$src/tests/data/feed/fin-excerpt.json" -o "$work/r.jsonl"
expect_in "$work/r.jsonl" '{"RefNo":"04140004VE8","values":{"WL":{"published":[1460.9,'

cat >"$work/race.txtpb" <<RACE
name: "End-to-end race"
course { kind: COURSE_KIND_WINDWARD_LEEWARD distance_nm: 6 }
method: SCORING_METHOD_PERFORMANCE_CURVE
entries { certificate: "GER1010" elapsed: "1:05:00" }
entries { certificate: "04140004VE8" elapsed: "1:06:30" }
entries { certificate: "04140004WH2" status: ENTRY_STATUS_DNS }
RACE
certs=("$work/cert.pb" "$work/feed/04140004VE8.pb" "$work/feed/04140004WH2.pb")
expect_rc 0 "$bin/score" "$work/race.txtpb" "${certs[@]}" -o "$work/results.pb" --text --csv --html
expect_in "$work/results.txt" "Cirrus"
expect_in "$work/results.txt" "Satusaari"
expect_in "$work/results.csv" "DNS"
[ -f "$work/results.html" ] || fail "no results.html"

# Bad inputs: exit 1, nothing written.
sed 's/04140004VE8/NOSUCHBOAT/' "$work/race.txtpb" >"$work/bad-race.txtpb"
expect_rc 1 "$bin/score" "$work/bad-race.txtpb" "${certs[@]}" -o "$work/bad.pb"
expect_in "$work/stderr" "bad-race.txtpb:5: entries[1].certificate: \"NOSUCHBOAT\" is not among"
[ ! -e "$work/bad.pb" ] || fail "score wrote output for a bad race"
echo '{"not": "a feed"}' >"$work/x.json"
expect_rc 1 "$bin/orcfeed" import "$work/x.json" -o "$work/none"
[ ! -e "$work/none" ] || fail "orcfeed made a folder for a bad feed"
expect_rc 1 "$bin/da-nmp" "$work/rig.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/bad-rated.pb"
expect_in "$work/stderr" "expected polar.pb (orc.v1.Polar), got a rig file (orc.v1.RigAnalysis), made by riganal"
expect_rc 1 "$bin/certify" "$work/polar.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/bad-cert.pb"
[ ! -e "$work/bad-cert.pb" ] || fail "certify wrote output for a bad input"
expect_rc 1 "$bin/certify" "$work/rated.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/bad-cert.pb" \
  --issue-date 1.9.2026 --allow-mixed
expect_in "$work/stderr" "issue_date \"1.9.2026\": expected a date YYYY-MM-DD"
[ ! -e "$work/bad-cert.pb" ] || fail "certify wrote output for a bad issue date"
echo "rating tools: ok"
