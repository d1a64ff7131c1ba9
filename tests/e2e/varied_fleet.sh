#!/usr/bin/env bash
# varied_fleet.sh SOURCE_DIR BIN_DIR FLEET N: a fleet of N boats for the
# tests at scale, without ../shared: the sample fleet's boats with hulls
# scaled by 0.96 to 1.04 (hullgen from each boat's hullgen.args, length
# scale s, displacement s^3) and their freeboards re-measured on the new
# offsets; rig and sails as sampled.
set -eu
src=$1
bin=$2
fleet=$3
n=$4
mkdir -p "$fleet"
samples=("$src"/pipelines/sample-fleet/*/)
for i in $(seq 0 $((n - 1))); do
  sample=${samples[$((i % ${#samples[@]}))]}
  step=$((i / ${#samples[@]}))
  s=$(awk -v k="$step" 'BEGIN { printf "%.4f", 0.96 + 0.005 * (k % 17) }')
  name=$(basename "$sample")-$(printf '%03d' "$i")
  mkdir -p "$fleet/$name"
  args=$(awk -v s="$s" '{
    for (i = 1; i <= NF; i++) {
      if ($i ~ /^--(loa|lwl|beam|canoe-draft|draft)$/) { printf "%s %.4f ", $i, $(i + 1) * s; i++ }
      else if ($i == "--displacement") { printf "%s %.1f ", $i, $(i + 1) * s * s * s; i++ }
      else printf "%s ", $i
    }
  }' "$sample/hullgen.args")
  # shellcheck disable=SC2086
  summary=$("$bin/hullgen" $args -o "$fleet/$name/boat.off" 2>&1)
  read -r ffm fam < <(echo "$summary" | sed -n 's/.*freeboards \([0-9.]*\) m at X [0-9.]*, \([0-9.]*\) m at X.*/\1 \2/p')
  [ -n "$ffm" ] || { echo "varied_fleet: hullgen $args: $summary" >&2; exit 1; }
  sed -e "s/^\(  ffm_m: \).*/\1$ffm/" -e "s/^\(  fam_m: \).*/\1$fam/" "$sample/boat.txtpb" > "$fleet/$name/boat.txtpb"
done
