#!/usr/bin/env bash
# End-to-end: a certificate does not depend on where the polar solver's
# searches start (issue 8: the optimum to 1e-5 so that no allowance moves by
# the 0.1 s/NM ORC publishes). Every sample boat's polar is solved twice:
# with the default wind speeds (2-24 kt every 2 kt), and with every knot
# from 2 to 24, where each even wind speed starts from the odd one below it
# instead of the even one (the survey's home point and the fine grid's
# marches then begin elsewhere). Both polars go through da-nmp and certify:
# every published number of the two certificates must agree within one unit
# of its rounding (cert_within_rounding.py: two values either side of a
# rounding boundary differ by one unit while their unrounded values hardly
# differ).
# start_independence_test.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$src/tests/e2e/lib.sh"

every_knot=$(seq -s, 2 1 24)
for dir in "$src"/pipelines/sample-fleet/*/; do
  boat=$(basename "$dir")
  d=$work/$boat
  b=$dir/boat.txtpb
  stages "$boat" "$d"
  for run in default every_knot; do
    tws=()
    [ "$run" = every_knot ] && tws=(--tws "$every_knot")
    expect_rc 0 "$bin/vpp-solve" "$d/lpp.pb" "$d/rig.pb" "$b" -o "$d/$run.polar.pb" "${tws[@]}"
    expect_rc 0 "$bin/da-nmp" "$d/$run.polar.pb" "$d/lpp.pb" "$d/rig.pb" "$b" -o "$d/$run.rated.pb"
    expect_rc 0 "$bin/certify" "$d/$run.rated.pb" "$d/lpp.pb" "$d/rig.pb" "$b" -o "$d/$run.cert.pb"
  done
  python3 "$src/tests/e2e/cert_within_rounding.py" "$bin/orcdump" "$d/default.cert.pb" \
    "$d/every_knot.cert.pb" ||
    fail "$boat: the certificate moves when the polar's searches start elsewhere"
done
echo "start independence: $(ls -d "$src"/pipelines/sample-fleet/*/ | wc -l) sample boats, their certificates from both wind lists within the published rounding"
