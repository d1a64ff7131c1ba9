#!/usr/bin/env bash
# run-stage.sh OUTPUT COMMAND...: runs one stage of the fleet pipeline for
# Make. The stage's messages go to OUTPUT.log. Exit codes 0 (done) and 2 (done,
# warnings recorded in the output) are success; the log is kept when there
# were warnings. Any other code is a failure: the log is printed, kept for the
# fleet summary, and OUTPUT is removed if the stage left one.
#
# The log is written under a hidden name and put in place only when the stage
# has finished, so that a stage killed half-way (its output written or not)
# never leaves a log that marks a later good output "warnings". Hidden
# temporary files a killed stage left beside OUTPUT are removed first (one
# make at a time runs into an OUT: Makefile.fleet holds its lock). Every run
# touches OUT/.make/stages-ran, which tells make to remake the summary, and
# adds the boat to OUT/.make/changed, which tells summary.sh where to look.
set -u
output=$1
shift
dir=$(dirname "$output")
base=$(basename "$output")
state=$(dirname "$dir")/.make
ran=$state/stages-ran
echo "$(basename "$dir")" >> "$state/changed" 2>/dev/null
touch "$ran" 2>/dev/null
log=$output.log
running=$dir/.$base.log.tmp.$$
rm -f "$log" "$dir/.$base".tmp.* "$dir/.$base".log.tmp.*
trap 'rm -f "$running"; touch "$ran" 2>/dev/null' EXIT
trap 'rm -f "$running"; trap - INT; kill -INT $$' INT
trap 'rm -f "$running"; trap - TERM; kill -TERM $$' TERM
"$@" 2>"$running" >/dev/null
rc=$?
if [ "$rc" -eq 0 ]; then
  printf '%s\n' "$(tail -n 1 "$running")"
  exit 0
fi
if [ "$rc" -eq 2 ] && [ -f "$output" ]; then
  mv -f "$running" "$log"
  printf '%s (with warnings, see %s)\n' "$(tail -n 1 "$log")" "$log"
  exit 0
fi
rm -f "$output" "$dir/.$base".tmp.*
mv -f "$running" "$log"
echo "FAILED ($rc): $output" >&2
sed 's/^/  /' "$log" >&2
exit 1
