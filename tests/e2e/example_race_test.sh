#!/usr/bin/env bash
# End-to-end: pipelines/example-race.txtpb scores with the certificates of
# the feed files it names (ORC's 2026 feed in ../shared/data). Skips (77)
# without ../shared, as a user's fresh clone has none; set ORC_SHARED_DIR.
# Usage: example_race_test.sh BIN_DIR SOURCE_DIR
set -u
bin=$1
src=$2
feed=${ORC_SHARED_DIR:-$src/../shared}/data/orc-feed-2026
if [ ! -d "$feed" ]; then
  echo "skipped: $feed is not present (a fresh clone has no ../shared; set ORC_SHARED_DIR)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"

race=$src/pipelines/example-race.txtpb
# The feed files the example names, and the certificates it enters.
files=$(sed -n 's/^#.*orcfeed import \(.*\) -o certs\/$/\1/p' "$race")
[ -n "$files" ] || fail "the example race names no feed files"
paths=()
for f in $files; do paths+=("$feed/$f"); done
"$bin/orcfeed" import "${paths[@]}" -o "$work/certs" >"$work/stdout" 2>"$work/stderr"
rc=$?
[ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || { cat "$work/stderr" >&2; fail "orcfeed import exited $rc"; }
certs=()
for ref in $(sed -n 's/^entries { certificate: "\([^"]*\)".*/\1/p' "$race"); do
  [ -f "$work/certs/$ref.pb" ] || fail "certificate $ref of the example race is in none of: $files"
  certs+=("$work/certs/$ref.pb")
done
expect_rc 0 "$bin/score" "$race" "${certs[@]}" -o "$work/results.pb" --text
expect_in "$work/results.txt" "Autumn Series, race 3"
echo "example race: scored with ${#certs[@]} certificates from $files"
