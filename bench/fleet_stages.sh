#!/usr/bin/env bash
# The real fleet through every stage (a benchmark, not a test): boats made by
# `orcfeed boats` from every feed file of ../shared/data/orc-feed-2026 (the
# first PER_FEED certificates of each), then make -f Makefile.fleet -j JOBS
# to the certificates, timed. Prints
#   boats       made, and what orcfeed boats cost per boat
#   fleet       wall time, boats per minute, CPU per boat (all stages)
#   per stage   CPU per boat run: mean, median, 90th percentile, worst
#   no-op       make again with nothing to do
#   fidelity    fleet-report's computed-against-published lines
# Usage: bench/fleet_stages.sh [PER_FEED=3] [JOBS=2] [KEEP_DIR]
# (run it niced on a shared machine: nice -n 10 bench/fleet_stages.sh)
#
# Measured 2026-12-24 over the whole shared feed (PER_FEED=100000: 1,459
# boats from 7 feed files, -j2, the machine shared with builds and tests,
# so the wall time is high): orcfeed boats 891 s wall (0.61 s per boat);
# CPU per boat run off2hull 0.004 s, lpp 0.081 (worst 0.32), riganal 0.018,
# vpp-solve 0.29 (90th percentile 0.38, worst 0.60), da-nmp 0.039, certify
# 0.033: 0.47 s CPU per boat, 1,266 s wall (69 boats per minute); no-op
# rerun 0.55 s. Computed against published (|delta|: median / 90th
# percentile): GPH 1.29 / 4.7 % (signed median +0.73 %, computed slower),
# ILCWA 1.54 / 5.6 %, APHD 1.19 / 4.6 %, OSN 1.23 / 4.7 %, CDL 2.29 / 7.3 %.
# Three boats failed a stage, each fixed since (tests/e2e/feed_regressions).
# The first 1,000 of those boats on the idle machine (2026-12-24, after the
# fixes): 516 s wall at -j2 (8.6 minutes), 1.0 s CPU per boat with make and
# the shells, 0 failed stages; no-op rerun 0.22 s.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
per_feed=${1:-3}
jobs=${2:-2}
bin=${BIN:-$src/build/bin}
feeds=$src/../shared/data/orc-feed-2026
[ -d "$feeds" ] || { echo "fleet_stages.sh: $feeds missing — the shared ORC feed is needed" >&2; exit 1; }
if [ -n "${3:-}" ]; then work=$3; mkdir -p "$work"; else work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; fi
mkdir -p "$work/fleet"

# Every stage run through GNU time: "stage user sys wall" a line.
cat > "$work/timed" <<SCRIPT
#!/bin/sh
exec /usr/bin/time -a -o "$work/times" -f "\${1##*/} %U %S %e" "\$@"
SCRIPT
chmod +x "$work/timed"
: > "$work/times"

start=$(date +%s.%N)
for f in "$feeds"/*.json "$feeds"/*.csv; do
  name=$(basename "$f")
  case $name in *.csv) [ -f "${f%.csv}.json" ] && continue ;; esac  # the same boats as the JSON
  "$bin/orcfeed" boats "$f" -o "$work/made-$name" --limit "$per_feed" -j "$jobs" -q || [ $? -eq 2 ]
  for b in "$work/made-$name"/*/; do [ -f "$b/boat.off" ] && cp -r "$b" "$work/fleet/"; done
done
made=$(find "$work/fleet" -mindepth 1 -maxdepth 1 -type d | wc -l)
made_s=$(echo "$(date +%s.%N) - $start" | bc)
printf 'boats      %d made from %s (%d per feed file), %.2f s wall for orcfeed boats -j %d\n' \
  "$made" "$feeds" "$per_feed" "$made_s" "$jobs"

cpu0=$(awk '{ print $14 + $15 + $16 + $17 }' /proc/$$/stat)
start=$(date +%s.%N)
make -s -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BIN="$bin" RUN="$work/timed" -j "$jobs" \
  > "$work/make.log" 2>&1 || true
wall=$(echo "$(date +%s.%N) - $start" | bc)
awk -v wall="$wall" -v n="$made" '{ cpu += $2 + $3 } END {
  printf "fleet      %d boats in %.1f s wall at -j: %.1f boats per minute, %.2f s CPU per boat (stages)\n",
    n, wall, 60 * n / wall, cpu / n }' "$work/times"
echo "per stage  CPU per run, s: mean median p90 worst (runs)"
for s in off2hull lpp riganal vpp-solve da-nmp certify; do
  grep "^$s " "$work/times" | awk '{ print $2 + $3 }' | sort -g | awk -v s="$s" '
    { v[NR] = $1; t += $1 } END { if (NR) printf "  %-9s %7.3f %7.3f %7.3f %7.3f (%d)\n", s, t / NR,
      v[int((NR + 1) / 2)], v[int(0.9 * NR + 0.999)], v[NR], NR }'
done
grep -c FAILED "$work/out/summary.txt" | sed 's/^/failed     stages: /' || true

start=$(date +%s.%N)
make -s -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BIN="$bin" -j "$jobs" > /dev/null 2>&1 || true
printf 'no-op      %.2f s wall\n' "$(echo "$(date +%s.%N) - $start" | bc)"

"$bin/fleet-report" "$work/out" -o "$work/report.html" --csv -q 2>/dev/null || true
[ -f "$work/report.html" ] && echo "fidelity   report in $work/report.html (and report.csv)"
