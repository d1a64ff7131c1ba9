#!/usr/bin/env bash
# From published certificates to a fleet report: orcfeed boats on the feed
# excerpt, the fleet Makefile over the boats it made, a certificate for each
# (a synthetic polar through da-nmp and certify until vpp-solve lands),
# fleet-report against the published certificates and fleet-diff of two runs.
# Usage: feed_fleet_test.sh SOURCE_DIR BUILD_DIR
set -u
src=$1
build=$2
bin=$build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"

# The excerpt's bad record is left out with its reason: exit 2.
expect_rc 2 "$bin/orcfeed" boats "$src/tests/data/feed/fin-excerpt.json" -o "$work/fleet"
expect_in "$work/fleet/left-out.txt" "BADIMSL01"
for ref in 04140004VE8 04140004WH2; do
  for f in boat.off boat.txtpb published.pb; do
    [ -f "$work/fleet/$ref/$f" ] || fail "orcfeed boats wrote no $ref/$f"
  done
done
# Run again: nothing changes, so make has nothing to redo.
touch "$work/t0"; sleep 1.1
expect_rc 2 "$bin/orcfeed" boats "$src/tests/data/feed/fin-excerpt.json" -o "$work/fleet"
[ -z "$(find "$work/fleet" -newer "$work/t0" -type f)" ] || fail "a second orcfeed boats rewrote files"

fleet() { make -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$1" BUILD="$build" -j2; }
expect_rc 0 fleet "$work/out"
expect_in "$work/out/summary.txt" "2 boats, 0 failed stages"

for ref in 04140004VE8 04140004WH2; do
  [ -f "$work/out/$ref/cert.pb" ] || fail "the fleet made no certificate for $ref"
done

# The report finds the fleet from the run, and compares both boats.
expect_rc 0 "$bin/fleet-report" "$work/out" --csv
expect_in "$work/stderr" "2 boats, 2 computed, 2 compared with their published certificates"
expect_in "$work/out/report.html" "Satusaari"
expect_in "$work/out/report.html" "<svg"
expect_in "$work/out/report.csv" "04140004WH2,"
expect_rc 0 make -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BUILD="$build" report

# A second run with one boat no longer complying with IMS Appendix 1 (its
# certificate shows a dynamic allowance, which orcfeed reads as compliance;
# at 14 years it then has none, 3.6): the diff names it.
cp -r "$work/fleet" "$work/fleet2"
grep -q "cruiser_racer_appendix1: true" "$work/fleet2/04140004VE8/boat.txtpb" ||
  fail "orcfeed did not take 04140004VE8 (a Cruiser/Racer with a published DA) to comply with Appendix 1"
sed -i '/cruiser_racer_appendix1: true/d' "$work/fleet2/04140004VE8/boat.txtpb"
make -f "$src/Makefile.fleet" FLEET="$work/fleet2" OUT="$work/out2" BUILD="$build" -j2 >/dev/null 2>&1 ||
  fail "the second run failed"
expect_rc 0 "$bin/fleet-diff" "$work/out" "$work/out2" -o "$work/diff.html" --csv
expect_in "$work/stderr" "2 boats rated in both runs, 1 changed"
expect_in "$work/diff.html" "04140004VE8"
expect_in "$work/diff.csv" "04140004VE8,"
grep -q "^04140004WH2,.*,0.000,.*$" "$work/diff.csv" || fail "the unchanged boat shows a change: $(cat "$work/diff.csv")"
echo "feed fleet: all checks passed"
