#!/usr/bin/env bash
# regenerate-fixtures.sh [--check] BIN_DIR: makes again, with the built
# executables in BIN_DIR, the committed test fixtures that are stage outputs:
#   tests/data/aero/<boat>_rig.txtpb   riganal on the sample fleet's boat
#                                      (pipelines/sample-fleet/<boat>), from
#                                      boat.txtpb and the lpp.pb of boat.off
# Without --check it writes them; with --check it compares and exits 1
# naming every fixture that is stale (a stage, the rules data or a sample
# boat changed since it was made), so that the tests never run on outputs
# the code no longer gives. Rerun without --check and commit the result.
set -u
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi
bin=${1:?usage: regenerate-fixtures.sh [--check] BIN_DIR}
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for dir in "$src"/pipelines/sample-fleet/*/; do
  boat=$(basename "$dir")
  fixture=tests/data/aero/${boat}_rig.txtpb
  "$bin/off2hull" -q "$dir/boat.off" -o "$work/$boat.hull.pb" &&
    "$bin/lpp" -q "$work/$boat.hull.pb" "$dir/boat.txtpb" -o "$work/$boat.lpp.pb" &&
    "$bin/riganal" -q "$dir/boat.txtpb" "$work/$boat.lpp.pb" -o "$work/$boat.rig.txtpb"
  rc=$?
  # Exit code 2: done, with warnings recorded in the file.
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 2 ]; then
    echo "FAIL: the stages of $boat exited $rc" >&2
    status=1
    continue
  fi
  {
    echo "# riganal on pipelines/sample-fleet/$boat (boat.txtpb, and lpp.pb from off2hull and lpp"
    echo "# on boat.off); fixture of tests/aero. Made by scripts/regenerate-fixtures.sh: do not edit."
    cat "$work/$boat.rig.txtpb"
  } > "$work/$boat.fixture"
  if ((check)); then
    if ! cmp -s "$work/$boat.fixture" "$src/$fixture"; then
      echo "FAIL: $fixture is stale — run scripts/regenerate-fixtures.sh $bin and commit it:" >&2
      diff "$src/$fixture" "$work/$boat.fixture" | head -6 >&2
      status=1
    fi
  else
    cp "$work/$boat.fixture" "$src/$fixture"
    echo "wrote $fixture"
  fi
done
((status)) || ((!check)) || echo "fixtures: every fixture is what the stages make today"
exit $status
