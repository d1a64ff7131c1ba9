#!/usr/bin/env bash
# check-format.sh [--fix] [--changed [BASE] | --lines [BASE] | FILE...]:
# checks C++ files against the repository's .clang-format (clang-format 14,
# Debian 12 package clang-format). Lists every file that is not formatted and
# exits 1; with --fix formats instead. What is checked:
#   FILE...          those files, whole;
#   (nothing)        every tracked .cc and .h;
#   --changed [BASE] the whole of every file that differs from BASE (main);
#   --lines [BASE]   only the lines that differ from BASE (git clang-format):
#                    the check to run before a commit while the tree is not
#                    yet formatted as a whole.
# The one tree-wide reformat is `scripts/check-format.sh --fix`.
set -euo pipefail
cd "$(dirname "$0")/.."
fix=0
lines=
files=()
while (($#)); do
  case $1 in
    --fix) fix=1 ;;
    --changed|--lines)
      mode=$1 base=main
      if (($# > 1)) && [[ $2 != -* ]]; then base=$2; shift; fi
      if [[ $mode == --lines ]]; then lines=$base; shift; continue; fi
      mapfile -t files < <(git diff --name-only --diff-filter=d "$base" -- '*.cc' '*.h')
      ((${#files[@]})) || { echo "check-format: no C++ file differs from $base"; exit 0; } ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) files+=("$1") ;;
  esac
  shift
done
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed (apt-get install clang-format)" >&2; exit 2; }
if [[ -n $lines ]]; then
  if ((fix)); then
    git clang-format --force --extensions cc,h "$lines"
    exit 0
  fi
  out=$(git clang-format --diff --extensions cc,h "$lines" || true)
  if [[ -z $out || $out == *"no modified files to format"* || $out == *"did not modify any files"* ]]; then
    echo "check-format: the lines changed since $lines are formatted"
    exit 0
  fi
  printf '%s\n' "$out"
  echo "check-format: lines changed since $lines are not formatted (scripts/check-format.sh --fix --lines $lines)"
  exit 1
fi
((${#files[@]})) || mapfile -t files < <(git ls-files '*.cc' '*.h')
if ((fix)); then
  clang-format -i --style=file "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --style=file "$f" | cmp -s - "$f" || bad+=("$f")
done
if ((${#bad[@]})); then
  printf 'check-format: not formatted (scripts/check-format.sh --fix FILE...):\n'
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "check-format: ${#files[@]} files formatted"
