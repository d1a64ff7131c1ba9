#!/usr/bin/env bash
# End-to-end: every stage checks that the files it is given belong together
# (made from one another, for one boat) and refuses a mixture naming both
# files (exit 1, nothing written), unless --allow-mixed, which records a
# warning and exits 2.
# Usage: partners_test.sh BIN_DIR SOURCE_DIR
set -u
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"

fleet=$src/pipelines/sample-fleet
for b in rc12 sb8; do
  mkdir -p "$work/$b"
  expect_rc 0 "$bin/off2hull" "$fleet/$b/boat.off" -o "$work/$b/hull.pb"
  expect_rc 0 "$bin/lpp" "$work/$b/hull.pb" "$fleet/$b/boat.txtpb" -o "$work/$b/lpp.pb"
  expect_rc 0 "$bin/riganal" "$fleet/$b/boat.txtpb" "$work/$b/lpp.pb" -o "$work/$b/rig.pb"
done
expect_rc 0 "$bin/../test-bin/write_synthetic_polar" "$work/polar.pb"
rc12=("$work/rc12/lpp.pb" "$work/rc12/rig.pb" "$fleet/rc12/boat.txtpb")
sb8=("$work/sb8/lpp.pb" "$work/sb8/rig.pb" "$fleet/sb8/boat.txtpb")
expect_rc 0 "$bin/da-nmp" "$work/polar.pb" "${rc12[@]}" -o "$work/rc12/rated.pb"

# lpp: rc12's hull with cr10's boat file (which names its own offset file).
expect_rc 1 "$bin/lpp" "$work/rc12/hull.pb" "$fleet/cr10/boat.txtpb" -o "$work/mixed-lpp.pb"
expect_in "$work/stderr" "$work/rc12/hull.pb and $fleet/cr10/boat.txtpb do not belong together"
expect_in "$work/stderr" "different offset files"
[ ! -e "$work/mixed-lpp.pb" ] || fail "lpp wrote a mixture"
expect_rc 2 "$bin/lpp" "$work/rc12/hull.pb" "$fleet/cr10/boat.txtpb" -o "$work/mixed-lpp.txtpb" --allow-mixed
expect_in "$work/stderr" "warning: mixed inputs (--allow-mixed)"
expect_in "$work/mixed-lpp.txtpb" "mixed inputs (--allow-mixed)"

# riganal: rc12's boat with sb8's lpp.pb.
expect_rc 1 "$bin/riganal" "$fleet/rc12/boat.txtpb" "$work/sb8/lpp.pb" -o "$work/mixed-rig.pb"
expect_in "$work/stderr" "$work/sb8/lpp.pb was made from another boat file"
[ ! -e "$work/mixed-rig.pb" ] || fail "riganal wrote a mixture"
expect_rc 2 "$bin/riganal" "$fleet/rc12/boat.txtpb" "$work/sb8/lpp.pb" -o "$work/mixed-rig.pb" --allow-mixed

# da-nmp: rc12's rig with sb8's lpp.pb and boat file.
expect_rc 1 "$bin/da-nmp" "$work/polar.pb" "$work/sb8/lpp.pb" "$work/rc12/rig.pb" "$fleet/sb8/boat.txtpb" \
  -o "$work/mixed-rated.pb"
expect_in "$work/stderr" "do not belong together"
[ ! -e "$work/mixed-rated.pb" ] || fail "da-nmp wrote a mixture"

# certify: rc12's rated polar with sb8's files, which would have been
# certified under sb8's RefNo.
expect_rc 1 "$bin/certify" "$work/rc12/rated.pb" "${sb8[@]}" -o "$work/mixed-cert.pb" --html "$work/mixed.html"
expect_in "$work/stderr" "$work/rc12/rated.pb was made from another lpp.pb"
expect_in "$work/stderr" "more mixtures"
[ ! -e "$work/mixed-cert.pb" ] && [ ! -e "$work/mixed.html" ] || fail "certify wrote a mixture"
expect_rc 2 "$bin/certify" "$work/rc12/rated.pb" "${sb8[@]}" -o "$work/mixed-cert.txtpb" --allow-mixed
expect_in "$work/mixed-cert.txtpb" "mixed inputs (--allow-mixed)"
# One boat's files pass.
expect_rc 0 "$bin/certify" "$work/rc12/rated.pb" "${rc12[@]}" -o "$work/rc12/cert.pb"
echo "partners: all checks passed"
