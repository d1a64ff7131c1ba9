#!/usr/bin/env bash
# Boats of the shared 2026 feed that once failed in the whole-feed run, each
# through every stage to the certificate:
#   03440004WDT (NOR.csv)  the beat optimum at 24 kt 5 deg below the first
#                          grid angle sailed: da-nmp refused the polar's step;
#   04340004VLU (EST.json) a run optimum 0.04 deg short of 180 deg: certify's
#                          DW180 asked the polar outside its range.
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

for pair in NOR.csv:03440004WDT EST.json:04340004VLU; do
  "$bin/orcfeed" boats "$feeds/${pair%%:*}" -o "$work/fleet" -q --ref "${pair#*:}"
  rc=$?
  [ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || fail "orcfeed boats ${pair%%:*} --ref ${pair#*:} exited $rc"
done
make -s -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BUILD="$build" -j2 \
  > "$work/make.log" 2>&1 || { tail -20 "$work/make.log" >&2; fail "the fleet run failed"; }
expect_in "$work/out/summary.txt" "2 boats, 0 failed stages"
for ref in 03440004WDT 04340004VLU; do
  [ -f "$work/out/$ref/cert.pb" ] || fail "no certificate for $ref"
done
echo "feed regressions: pass"
