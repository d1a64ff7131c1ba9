#!/usr/bin/env bash
# The fleet Makefile's own overhead at fleet scale (a benchmark, not a test):
# a fleet of N boat folders with stand-in stages that cost nothing, brought
# up to date with make -t, then timed:
#   no-op      make with nothing to do (stages and summary checked)
#   one boat   make after touching one boat's boat.off: that boat's chain
#              (stand-in stages, a few ms each) and the summary
#   summary    pipelines/summary.sh alone over the fleet, every boat looked at
#              (a first summary, or one after the stages changed)
#   summary 1  make summary with one boat changed, what the one-boat run pays
#              for it: the other rows come from the last summary's
#   question   make -q stages
# Usage: bench/fleet_scale.sh [N=10000] [REPEATS=3]
# Measured 2026-12-24 (10,000 boats, best of 3, idle machine): no-op 0.75 s,
# one boat touched 1.16 s (its six stand-in stages and the summary), the
# summary alone 1.14 s, make -q 0.67 s. 2026-12-25, on the shared machine at
# a load average of 5 to 7 (the CPU figures are the ones to compare), before
# and after run-stage.sh and the stamps started fewer processes (two a stage
# where there were about twelve): one boat 1.40 s CPU (2.67 s wall), then
# 1.01 s (1.71 s wall); no-op 0.87 s, then 0.80 s; make -q 0.82 s, then
# 0.73 s; the summary of every boat 1.54 s, then 1.64 s; the summary of one
# changed boat, which the one-boat run pays, 0.12 s. Again later that day on
# the machine idle but for this: no-op 0.68 s, one boat 0.85 s wall (0.90 s
# CPU), the summary of every boat 1.18 s, of one changed boat 0.11 s, make
# -q 0.62 s. The stages' make is most of what is left: it stats some 80,000
# files.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-10000}
repeats=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin" "$work/fleet"
for s in $(sed -n 's/^[A-Z0-9_]* ?= \$(BIN)\/\([a-z0-9-]*\)$/\1/p' "$src"/pipelines/*.mk) orcdump; do
  printf '#!/bin/sh\nfor a; do [ "$a" != --rules-digest ] || { echo 0123; exit 0; }; done\nprev=\nfor a; do [ "$prev" = -o ] && out=$a; prev=$a; done\necho x > "$out"\necho "%s: wrote $out" >&2\n' "$s" > "$work/bin/$s"
  chmod +x "$work/bin/$s"
done
(cd "$work/fleet" && seq -f 'boat%05g' 1 "$n" | xargs mkdir)
for d in "$work"/fleet/*/; do : > "$d/boat.off"; : > "$d/boat.txtpb"; done
fleet() { make -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BIN="$work/bin" -j2 "$@"; }
mkdir -p "$work/out" && (cd "$work/out" && seq -f 'boat%05g' 1 "$n" | xargs mkdir)
fleet -t stages >/dev/null
fleet summary >/dev/null
# Wall time and CPU time (user + system, of make and everything it ran):
# on a machine shared with other work the CPU time is the fairer figure.
TIMEFORMAT='%R %U %S'
keep_best() {  # keep_best "REAL USER SYS": the run with the least CPU so far
  best=$(echo "$1 $best" | awk '{ cpu = $2 + $3; if (cpu < $5 || $4 == "") print $1, cpu; else print $4, $5 }')
}
report() { printf '%-10s %6.2f s wall %6.2f s CPU\n' "$1" $best; }
best() {  # best LABEL COMMAND...: the run of least CPU among REPEATS
  local label=$1 t; shift
  best=""
  for _ in $(seq 1 "$repeats"); do
    t=$( { time "$@" >/dev/null 2>&1; } 2>&1)
    keep_best "$t"
  done
  report "$label"
}
echo "fleet of $n boats, $(ls "$src"/pipelines/*.mk | wc -l) stages; best of $repeats"
best no-op fleet
best=""
for _ in $(seq 1 "$repeats"); do
  sleep 1.05
  touch "$work/fleet/boat00042/boat.off"
  t=$( { time fleet >/dev/null 2>&1; } 2>&1)
  keep_best "$t"
done
report "one boat"
best summary "$src/pipelines/summary.sh" "$work/fleet" "$work/out" "$work/out/.make/boats" \
  "$(cd "$work/out/boat00001" && ls *.pb | tr '\n' ' ')" "$work/out/.make/unusable-names"
summary_of_one() { echo boat00042 >> "$work/out/.make/changed" && fleet summary; }
best "summary 1" summary_of_one
best question fleet -q stages
