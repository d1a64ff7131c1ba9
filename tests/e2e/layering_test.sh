#!/usr/bin/env bash
# No include runs upward: a library includes only libraries before it in the
# order of docs/architecture.md, and nothing in lib/ includes tools/ or
# tests/. Usage: layering_test.sh SOURCE_DIR
set -u
src=$1
order=(core io rules offsets hull lpp boat rig aero hydro solver vpp rating feed certificate export
       scoring fleet)
declare -A rank
for i in "${!order[@]}"; do rank[${order[$i]}]=$i; done
status=0
for dir in "$src"/lib/*/; do
  lib=$(basename "$dir")
  if [ -z "${rank[$lib]+x}" ]; then
    echo "FAIL: lib/$lib is not in the library order of tests/e2e/layering_test.sh and docs/architecture.md" >&2
    status=1
    continue
  fi
  while IFS=: read -r file line include; do
    target=$(sed -E 's|#include "([a-z]+)/([a-z_0-9]+)/.*|\1 \2|' <<<"$include")
    read -r top other <<<"$target"
    if [ "$top" != lib ]; then
      echo "FAIL: ${file#"$src"/}:$line includes $top/ — a library includes only lib/ and proto/" >&2
      status=1
    elif [ -z "${rank[$other]+x}" ] || ((rank[$other] > rank[$lib])); then
      echo "FAIL: ${file#"$src"/}:$line: lib/$lib includes lib/$other, which comes after it" >&2
      status=1
    fi
  done < <(grep -Hn '^#include "\(lib\|tools\|tests\|bench\)/' "$dir"*.cc "$dir"*.h 2>/dev/null)
done
((status)) || echo "layering: every include of lib/ runs downward"
exit $status
