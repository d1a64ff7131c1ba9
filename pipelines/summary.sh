#!/usr/bin/env bash
# summary.sh FLEET OUT BOATS_FILE "STAGE_FILES" [UNUSABLE_FILE [CHANGED_FILE CACHE_FILE [ORCDUMP]]]:
# the fleet summary, one line a boat and stage with its ratings (GPH, ILCWA,
# CDL, read from cert.pb with ORCDUMP) where the certificate was made, then
# the list of failures with their messages. BOATS_FILE holds the boat names, UNUSABLE_FILE the
# folders set aside (names make cannot carry), one a line. Names come from
# files, not arguments, so that a fleet of any size fits.
#
# The state of a boat's stage: ok (its file), warnings (its file and a log),
# FAILED (a log only; the message is the log's first line) or - (not run).
#
# With CHANGED_FILE (boats whose stages ran since the last summary, one a
# line: run-stage.sh appends them) and CACHE_FILE (every boat's row of the
# last summary), only the changed boats are looked at, so that one boat
# changed in ten thousand costs milliseconds; the whole fleet is listed again
# (two finds joined in awk) when there is no cache, or the boats, the stages
# or this script changed. CHANGED_FILE is taken (renamed to
# CHANGED_FILE.taken) and left empty before anything is written, so that the
# summary is newer than it and a boat added while this runs is looked at the
# next time; if the summary fails, its boats are put back.
set -u
fleet=$1
out=$2
boats=$3
stages=$4
unusable=${5:-/dev/null}
changed=${6:-}
cache=${7:-}
orcdump=${8:-}

taken=/dev/null
again=()
had_changed=0
if [ -n "$changed" ]; then
  taken=$changed.taken
  if [ -f "$changed" ]; then
    mv -f "$changed" "$taken" && had_changed=1
  else
    : > "$taken"
  fi
  : >> "$changed"
  mapfile -t again < <(LC_ALL=C sort -u "$taken")
fi
put_back() { [ "$had_changed" -eq 0 ] || cat "$taken" >> "$changed"; }

# The cache's first line, read without a process of its own (read, not head):
# the one-boat summary of ten thousand is a few processes.
first=
[ -z "$cache" ] || [ ! -f "$cache" ] || IFS= read -r first < "$cache"
full=1
if [ -n "$cache" ] && [ -f "$cache" ] && [ "$had_changed" -eq 1 ] &&
   [ "$first" = "#stages $stages" ] &&
   [ "$cache" -nt "$boats" ] && [ "$cache" -nt "$unusable" ] && [ "$cache" -nt "$0" ] &&
   [ "${#again[@]}" -le 2000 ]; then
  full=0
fi

# "rating BOAT GPH ILCWA CDL" of a certificate (windward/leeward ToD for
# ILCWA), from its text form.
ratings() {
  [ -n "$orcdump" ] && [ -x "$orcdump" ] || return 0
  "$orcdump" "$out/$1/cert.pb" 2>/dev/null | awk -v b="$1" '
    /^scoring \{/ { in_scoring = 1 }
    in_scoring && /^  gph_s_per_nm:/ { gph = $2 }
    in_scoring && /^  cdl_m:/ { cdl = $2 }
    in_scoring && /^  windward_leeward \{/ { wl = 1 }
    wl && /tod_s_per_nm:/ { ilcwa = $2; wl = 0 }
    END { if (gph != "") print "rating", b, gph, ilcwa, cdl }'
}

files() {  # the inputs and outputs present: "in BOAT/FILE" and "out BOAT/FILE", and ratings
  local b f
  if [ "$full" -eq 1 ]; then
    find "$fleet" -mindepth 2 -maxdepth 2 \( -name boat.off -o -name boat.txtpb \) -printf 'in %P\n'
    find "$out" -mindepth 2 -maxdepth 2 \( -name '*.pb' -o -name '*.pb.log' \) -printf 'out %P\n'
    find "$out" -mindepth 2 -maxdepth 2 -name cert.pb -printf '%h\n' | while IFS= read -r b; do
      ratings "${b##*/}"
    done
    return
  fi
  for b in "${again[@]}"; do
    [ -n "$b" ] || continue
    for f in boat.off boat.txtpb; do [ -f "$fleet/$b/$f" ] && echo "in $b/$f"; done
    for f in "$out/$b"/*.pb "$out/$b"/*.pb.log; do [ -f "$f" ] && echo "out $b/${f##*/}"; done
    [ -f "$out/$b/cert.pb" ] && ratings "$b"
  done
}

new_cache=${cache:-/dev/null}
[ -z "$cache" ] || new_cache=$cache.tmp.$$
files | LC_ALL=C awk -v boats="$boats" -v stages="$stages" -v unusable="$unusable" -v out="$out" \
  -v full="$full" -v changed="$taken" -v cache="${cache:-/dev/null}" -v new_cache="$new_cache" '
  # One boat looked at: its row, and its failures in fail[b, 1..nfail[b]].
  function look(b,   s, f, state, line) {
    nfail[b] = 0
    if (!((b "/boat.off") in input))
      fail[b, ++nfail[b]] = b "/boat.off: missing — every boat folder needs boat.off (its offsets) beside boat.txtpb"
    if (!((b "/boat.txtpb") in input))
      fail[b, ++nfail[b]] = b "/boat.txtpb: missing — every boat needs one beside boat.off"
    row[b] = sprintf("%-12s", b)
    for (s = 1; s <= ns; s++) {
      f = b "/" stage[s]
      if ((f in have) && ((f ".log") in have)) state = "warnings"
      else if (f in have) state = "ok"
      else if ((f ".log") in have) {
        state = "FAILED"
        line = ""
        while ((getline line < (out "/" f ".log")) > 0) if (line ~ /[^ \t]/) break
        close(out "/" f ".log")
        gsub(/\t/, " ", line)
        fail[b, ++nfail[b]] = f ": " line
      } else state = "-"
      row[b] = row[b] sprintf(" %-10s", state)
    }
    if (b in rating) row[b] = row[b] " " rating[b]
  }
  BEGIN { ns = split(stages, stage, " ") }
  $1 == "in" { input[$2] = 1; next }
  $1 == "out" { have[$2] = 1; next }
  $1 == "rating" { rating[$2] = sprintf("%8s %8s %7s", $3, $4, $5); next }
  END {
    if (full == 0) {
      while ((getline line < changed) > 0) if (line != "") again[line] = 1
      while ((getline line < cache) > 0) {
        if (line ~ /^#/) continue
        k = split(line, part, "\t")
        b = part[1]
        if (b in again) continue
        row[b] = part[2]
        nfail[b] = k - 2
        for (i = 3; i <= k; i++) fail[b, i - 2] = part[i]
      }
    }
    printf "%-12s", "boat"
    for (s = 1; s <= ns; s++) { name = stage[s]; sub(/\.pb$/, "", name); printf " %-10s", name }
    printf " %8s %8s %7s\n", "GPH", "ILCWA", "CDL"
    print "#stages " stages > new_cache
    n = 0
    failed = 0
    while ((getline b < boats) > 0) {
      if (b == "") continue
      n++
      if (full == 1 || (b in again) || !(b in row)) look(b)
      print row[b]
      record = b "\t" row[b]
      for (i = 1; i <= nfail[b]; i++) { listed[++nl] = fail[b, i]; record = record "\t" fail[b, i] }
      print record > new_cache
    }
    failed = nl
    aside = 0
    while ((getline name < unusable) > 0) {
      if (name == "") continue
      aside++
      why = name ~ / / ? "has a space" : name ~ /:/ ? "has a colon" : \
            "has a character other than letters, digits and . _ + @ -"
      fixed = name
      gsub(/[^A-Za-z0-9._+@-]/, "_", fixed)
      listed[++nl] = "\047" name "\047: set aside — the folder name " why \
                     ", which make cannot carry; rename it (e.g. \047" fixed "\047)"
    }
    printf "\n%d boats, %d failed stages", n, failed
    if (aside > 0) printf ", %d folders set aside", aside
    printf "\n"
    for (i = 1; i <= nl; i++) printf "  %s\n", listed[i]
  }' || { put_back; exit 1; }
[ -z "$cache" ] || mv -f "$new_cache" "$cache" || { put_back; exit 1; }
