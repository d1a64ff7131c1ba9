#!/usr/bin/env bash
# Boats of the shared 2026 feed that once failed in the whole-feed run, each
# through every stage to the certificate:
#   03440004WDT (NOR.csv)  the beat optimum at 24 kt 5 deg below the first
#                          grid angle sailed: da-nmp refused the polar's step;
#   04340004VLU (EST.json) a run optimum 0.04 deg short of 180 deg: certify's
#                          DW180 asked the polar outside its range;
#   04140004V06 (FIN.json) 3.3 t on 1.0 m of draft: hullgen's keel (0.28 m2)
#                          past 20 deg of leeway found no beat at 20-24 kt;
#   03620004VTT (CRO.json) a Stag 29 whose jib, sailed at 56 and 60 deg in
#                          24 kt, was judged overpowered at 58 from the
#                          march's start: a gap da-nmp refused;
#   03080004NUI (SUI.json) the march towards the wind stopped at a verdict at
#                          20 kt 66 deg and never solved 62-64, which the
#                          survey sailed below (60): a gap da-nmp refused.
# 04340004VLU has no spinnaker: with a jib downwind of 1.064 x its jib alone
# its run VMG at 4-12 kt was 10-19 % slower than ORC's, at least the default
# spinnaker's size it is within 3 % (docs/fidelity.md, item 8); it must stay
# within 6 % (the feed's 90th percentile of run errors at those winds).
# Skipped (77) without the shared feed: a user's clone has none.
# Usage: feed_regressions_test.sh SOURCE_DIR BUILD_DIR
set -u
src=$1
build=$2
bin=$build/bin
feeds=${ORC_SHARED_DIR:-$src/../shared}/data/orc-feed-2026
[ -d "$feeds" ] || { echo "SKIP: $feeds is absent (the shared ORC feed)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"

for pair in NOR.csv:03440004WDT EST.json:04340004VLU FIN.json:04140004V06 CRO.json:03620004VTT \
  SUI.json:03080004NUI; do
  "$bin/orcfeed" boats "$feeds/${pair%%:*}" -o "$work/fleet" -q --ref "${pair#*:}"
  rc=$?
  [ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || fail "orcfeed boats ${pair%%:*} --ref ${pair#*:} exited $rc"
done
make -s -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BUILD="$build" -j2 \
  > "$work/make.log" 2>&1 || { tail -20 "$work/make.log" >&2; fail "the fleet run failed"; }
expect_in "$work/out/summary.txt" "5 boats, 0 failed stages"
for ref in 03440004WDT 04340004VLU 04140004V06 03620004VTT 03080004NUI; do
  [ -f "$work/out/$ref/cert.pb" ] || fail "no certificate for $ref"
done
python3 "$src/scripts/fidelity-table.py" --csv --orcdump "$bin/orcdump" "$work/fleet" "$work/out" \
  > "$work/cells.csv" || fail "fidelity-table.py failed"
python3 - "$work/cells.csv" <<'PY' || fail "04340004VLU's run is off ORC's (jib downwind, 5.2.2-5.2.3)"
import csv, sys
cells = {(r["boat"], r["column"], r["tws_kt"]): float(r["speed_error_pct"])
         for r in csv.DictReader(open(sys.argv[1]))}
bad = [(t, cells[("04340004VLU", "run", t)]) for t in ("4", "6", "8", "10", "12")
       if abs(cells[("04340004VLU", "run", t)]) > 6]
if bad:
    print("04340004VLU run VMG error beyond 6 %:", bad)
    sys.exit(1)
PY
echo "feed regressions: pass"
