#!/usr/bin/env bash
# End-to-end: polar-export and polar-compare on a velocity prediction, a certificate from
# certify and one from orcfeed import; bad usage and input exit 1 and write
# nothing. polar_tools_test.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$src/tests/e2e/lib.sh"

boat=$src/pipelines/sample-fleet/cr10/boat.txtpb
hull=$src/tests/data/rating/cr10_rating_hull.txtpb
expect_rc 0 "$bin/../test-bin/write_synthetic_polar" "$work/polar.pb"
expect_rc 0 "$bin/riganal" "$boat" "$src/tests/data/rig/cr10_hull.txtpb" -o "$work/rig.pb"
expect_rc 2 "$bin/da-nmp" "$work/polar.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/rated.pb" --allow-mixed
expect_rc 2 "$bin/certify" "$work/rated.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/cert.pb" --allow-mixed
expect_rc 2 "$bin/orcfeed" import "$src/tests/data/feed/fin-excerpt.json" -o "$work/feed"

# Each source, each format by its file name.
for input in "$work/polar.pb" "$work/rated.pb" "$work/cert.pb" "$work/feed/04140004VE8.pb"; do
  name=$(basename "$input" .pb)
  for ext in csv txt pol json; do
    expect_rc 0 "$bin/polar-export" "$input" -o "$work/$name.$ext"
  done
  expect_in "$work/$name.csv" "Beat angle,"
  expect_in "$work/$name.txt" "!Expedition polar - "
  expect_in "$work/$name.pol" "twa/tws;"
  expect_in "$work/$name.json" '"winds": ['
done
expect_in "$work/stderr" "wrote $work/04140004VE8.json (json, 9 wind speeds"
expect_in "$work/polar.txt" "before Dynamic Allowance"
# qtVlm's grid under .csv, the efficiency, the rows.
expect_rc 0 "$bin/polar-export" "$work/cert.pb" -o "$work/qtvlm.csv" --format qtvlm --efficiency 0.9 --step 10
head -1 "$work/qtvlm.csv" | grep -q '^twa/tws;4;6;8;10;12;14;16;20;24$' || fail "qtvlm header: $(head -1 "$work/qtvlm.csv")"
grep -q '^90;' "$work/qtvlm.csv" || fail "no 90 deg row with --step 10"
grep -q '^85;' "$work/qtvlm.csv" && fail "an 85 deg row with --step 10"
expect_rc 0 "$bin/polar-export" "$work/cert.pb" -o "$work/orc.csv" --angles 52,60,75,90,110,120,135,150
[ "$(grep -c '^[0-9]' "$work/orc.csv")" -eq 8 ] || fail "--angles gave $(grep -c '^[0-9]' "$work/orc.csv") rows"
# Same input, same bytes.
expect_rc 0 "$bin/polar-export" "$work/cert.pb" -o "$work/again.txt"
cmp -s "$work/cert.txt" "$work/again.txt" || fail "polar-export is not deterministic"

# Bad usage and input: exit 1, nothing written.
expect_rc 1 "$bin/polar-export" "$work/cert.pb" -o "$work/x.pb"
expect_in "$work/stderr" "the file name does not say the format"
expect_rc 1 "$bin/polar-export" "$work/cert.pb" -o "$work/x.json" --format expedition
expect_in "$work/stderr" "must end in .txt"
expect_rc 1 "$bin/polar-export" "$work/cert.pb" -o "$work/x.csv" --efficiency 3
expect_in "$work/stderr" "efficiency 3 — expected a factor in (0, 1.5]"
expect_rc 1 "$bin/polar-export" "$work/rig.pb" -o "$work/x.csv"
expect_in "$work/stderr" "cert.pb (orc.v1.Certificate)"
expect_rc 1 "$bin/polar-export" "$work/cert.pb" -o "$work/x.csv" --angles 90,60
expect_in "$work/stderr" "expected increasing angles"
for f in x.pb x.json x.csv; do [ ! -e "$work/$f" ] || fail "polar-export wrote $f on bad input"; done

# polar-compare: a velocity prediction, certify's and ORC's certificate.
expect_rc 0 "$bin/polar-compare" "$work/polar.pb" "$work/cert.pb" "$work/feed/04140004VE8.pb" -o "$work/compare.html"
expect_in "$work/stderr" "wrote $work/compare.html: 3 boats at 9 wind speeds"
expect_in "$work/compare.html" 'id="tws-24"'
expect_rc 0 "$bin/polar-compare" "$work/polar.pb" "$work/cert.pb" "$work/feed/04140004VE8.pb" -o "$work/again.html"
cmp -s "$work/compare.html" "$work/again.html" || fail "polar-compare is not deterministic"
expect_rc 1 "$bin/polar-compare" "$work/cert.pb" -o "$work/one.html"
expect_in "$work/stderr" "expected two or more to compare"
expect_rc 1 "$bin/polar-compare" "$work/cert.pb" "$work/rig.pb" -o "$work/bad.html"
expect_rc 1 "$bin/polar-compare" "$work/cert.pb" "$work/polar.pb" -o "$work/bad.csv"
expect_rc 1 "$bin/polar-compare" "$work/cert.pb" "$work/polar.pb" -o "$work/bad.html" --angles 0
for f in one.html bad.html bad.csv; do [ ! -e "$work/$f" ] || fail "polar-compare wrote $f on bad input"; done
echo "polar tools: ok"
