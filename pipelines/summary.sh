#!/usr/bin/env bash
# summary.sh FLEET OUT BOATS_FILE "STAGE_FILES" [UNUSABLE_FILE]: the fleet
# summary, one line a boat and stage, then the list of failures with their
# messages. BOATS_FILE holds the boat names (blank-separated: the Makefile
# admits no blanks in them), UNUSABLE_FILE the folders set aside, one a line.
# Names come from files, not arguments, so that a fleet of any size fits.
set -u
fleet=$1
out=$2
read -r -d '' -a boats <"$3"
read -r -a stages <<<"$4"
unusable=${5:-/dev/null}
printf '%-12s' boat
for s in "${stages[@]}"; do printf ' %-10s' "${s%.pb}"; done
printf '\n'
failures=()
for b in "${boats[@]}"; do
  [ -f "$fleet/$b/boat.off" ] || failures+=("$b/boat.off: missing — every boat folder needs boat.off (its offsets) beside boat.txtpb")
  [ -f "$fleet/$b/boat.txtpb" ] || failures+=("$b/boat.txtpb: missing — every boat needs one beside boat.off")
  printf '%-12s' "$b"
  for s in "${stages[@]}"; do
    f=$out/$b/$s
    if [ -f "$f" ] && [ -f "$f.log" ]; then state=warnings
    elif [ -f "$f" ]; then state=ok
    elif [ -f "$f.log" ]; then state=FAILED; failures+=("$b/$s: $(grep -m1 -v '^\s*$' "$f.log")")
    else state=-
    fi
    printf ' %-10s' "$state"
  done
  printf '\n'
done
set_aside=0
while IFS= read -r name; do
  [ -n "$name" ] || continue
  set_aside=$((set_aside + 1))
  case $name in
    *' '*) why="has a space" ;;
    *:*) why="has a colon" ;;
    *) why="has a character other than letters, digits and . _ + @ -" ;;
  esac
  failures+=("'$name': set aside — the folder name $why, which make cannot carry; rename it (e.g. '$(printf '%s' "$name" | tr -c 'A-Za-z0-9._+@-' '_')')")
done <"$unusable"
printf '\n%d boats, %d failed stages' "${#boats[@]}" "$((${#failures[@]} - set_aside))"
[ "$set_aside" -eq 0 ] || printf ', %d folders set aside' "$set_aside"
printf '\n'
for f in "${failures[@]}"; do printf '  %s\n' "$f"; done
