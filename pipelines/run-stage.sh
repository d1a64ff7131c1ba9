#!/usr/bin/env bash
# run-stage.sh [--with FILE]... OUTPUT COMMAND...: runs one stage of the fleet
# pipeline for Make. The stage's messages go to OUTPUT.log. Exit codes 0
# (done) and 2 (done, warnings recorded in the output) are success; the log is
# kept when there were warnings. Any other code is a failure: the log is
# printed, kept for the fleet summary, and OUTPUT is removed if the stage left
# one. Each --with FILE is a file the stage makes together with OUTPUT
# (certify's pages): removed before the stage runs and when it fails.
#
# The messages are kept in memory and the log written only when the stage has
# finished, so that a stage killed half-way (its output written or not) never
# leaves a log that marks a later good output "warnings". Hidden temporary
# files a killed stage left beside OUTPUT are removed first (one make at a
# time runs into an OUT: Makefile.fleet holds its lock). Every run adds the
# boat to OUT/.make/changed, when it starts and when it ends: that tells make
# to remake the summary, and summary.sh where to look.
#
# Only the stage itself is a process of its own when nothing is left to clean
# up (no dirname, basename, touch, tail or rm): over ten thousand boats the
# fleet's overhead is mostly processes started.
set -u
with=()
while [ "${1:-}" = --with ]; do
  with+=("$2")
  shift 2
done
output=$1
shift
case $output in
  */*) dir=${output%/*} ;;
  *) dir=. ;;
esac
base=${output##*/}
case $dir in
  */*) state=${dir%/*}/.make ;;
  *) state=./.make ;;
esac
boat=${dir##*/}
changed=$state/changed
log=$output.log
running=$dir/.$base.log.tmp.$$
echo "$boat" >> "$changed" 2>/dev/null
[ -d "$dir" ] || mkdir -p "$dir"
shopt -s nullglob
stale=("$dir/.$base".tmp.* "$dir/.$base".log.tmp.*)
[ -e "$log" ] && stale+=("$log")
for f in "${with[@]}"; do [ ! -e "$f" ] || stale+=("$f"); done
[ "${#stale[@]}" -eq 0 ] || rm -f "${stale[@]}"
no_temporary() { [ ! -e "$running" ] || rm -f "$running"; }
trap 'no_temporary; echo "$boat" >> "$changed" 2>/dev/null' EXIT
trap 'no_temporary; trap - INT; kill -INT $$' INT
trap 'no_temporary; trap - TERM; kill -TERM $$' TERM
messages=$("$@" 2>&1 >/dev/null)
rc=$?
last=${messages##*$'\n'}
if [ "$rc" -eq 0 ]; then
  printf '%s\n' "$last"
  exit 0
fi
# The log put in place whole: written under a hidden name, then renamed.
if [ -n "$messages" ]; then printf '%s\n' "$messages" > "$running"; else : > "$running"; fi
if [ "$rc" -eq 2 ] && [ -f "$output" ]; then
  mv -f "$running" "$log"
  printf '%s (with warnings, see %s)\n' "$last" "$log"
  exit 0
fi
rm -f "$output" "$dir/.$base".tmp.* "${with[@]}"
mv -f "$running" "$log"
echo "FAILED ($rc): $output" >&2
sed 's/^/  /' "$log" >&2
exit 1
