#!/usr/bin/env bash
# summary.sh FLEET OUT "BOATS" "STAGE_FILES" [ORCDUMP]: the fleet summary, one
# line a boat and stage with its ratings (GPH, ILCWA, CDL) where the
# certificate was made, then the list of failures with their messages.
set -u
fleet=$1
out=$2
read -r -a boats <<<"$3"
read -r -a stages <<<"$4"
orcdump=${5:-}

# GPH, ILCWA (windward/leeward ToD) and CDL of a certificate, from its text form.
ratings() {
  [ -n "$orcdump" ] && [ -x "$orcdump" ] || return 0
  "$orcdump" "$1" 2>/dev/null | awk '
    /^scoring \{/ { in_scoring = 1 }
    in_scoring && /^  gph_s_per_nm:/ { gph = $2 }
    in_scoring && /^  cdl_m:/ { cdl = $2 }
    in_scoring && /^  windward_leeward \{/ { wl = 1 }
    wl && /tod_s_per_nm:/ { ilcwa = $2; wl = 0 }
    END { if (gph != "") printf "%8s %8s %7s", gph, ilcwa, cdl }'
}

printf '%-12s' boat
for s in "${stages[@]}"; do printf ' %-10s' "${s%.pb}"; done
printf ' %8s %8s %7s\n' GPH ILCWA CDL
failures=()
for b in "${boats[@]}"; do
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
  [ -f "$out/$b/cert.pb" ] && printf ' %s' "$(ratings "$out/$b/cert.pb")"
  printf '\n'
done
printf '\n%d boats, %d failed stages\n' "${#boats[@]}" "${#failures[@]}"
for f in "${failures[@]}"; do printf '  %s\n' "$f"; done
