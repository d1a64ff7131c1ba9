#!/usr/bin/env bash
# End-to-end: messages for a sailor. A file of the wrong stage names the
# expected and the found stage in words; protobuf's own lines never reach
# stderr; a failure is one line, without double spaces or "a orc.v1".
# Usage: messages_test.sh BIN_DIR SOURCE_DIR
set -u
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"

fleet=$src/pipelines/sample-fleet
boat=$fleet/cr10/boat.txtpb
all_stderr=$work/all-stderr
: >"$all_stderr"
refuse() {  # refuse TEXT COMMAND...: exit 1 with TEXT in a one-line message
  local text=$1; shift
  expect_rc 1 "$@"
  expect_in "$work/stderr" "$text"
  [ "$(wc -l <"$work/stderr")" -eq 1 ] || { cat "$work/stderr" >&2; fail "'$*' printed more than one line"; }
  cat "$work/stderr" >>"$all_stderr"
}

expect_rc 0 "$bin/off2hull" "$fleet/cr10/boat.off" -o "$work/hull.pb"
expect_rc 0 "$bin/lpp" "$work/hull.pb" "$boat" -o "$work/lpp.pb"
expect_rc 0 "$bin/riganal" "$boat" "$work/lpp.pb" -o "$work/rig.pb"
expect_rc 0 "$bin/../test-bin/write_synthetic_polar" "$work/polar.pb"

# Each stage given another stage's file.
refuse "$work/lpp.pb: expected hull.pb (orc.v1.Hull), got an lpp file (orc.v1.Lpp), made by lpp" \
  "$bin/lpp" "$work/lpp.pb" "$boat" -o "$work/x.pb"
refuse "$work/hull.pb: expected lpp.pb (orc.v1.Lpp) or a file of hull inputs for riganal (orc.v1.RigHullInputs), got a hull file (orc.v1.Hull)" \
  "$bin/riganal" "$boat" "$work/hull.pb" -o "$work/x.pb"
refuse "$work/lpp.pb: expected boat.txtpb (orc.v1.Boat), got an lpp file (orc.v1.Lpp)" \
  "$bin/riganal" "$work/lpp.pb" "$work/lpp.pb" -o "$work/x.pb"
refuse "$work/rig.pb: expected polar.pb (orc.v1.Polar), got a rig file (orc.v1.RigAnalysis)" \
  "$bin/da-nmp" "$work/rig.pb" "$work/lpp.pb" "$work/rig.pb" "$boat" -o "$work/x.pb"
refuse "$work/polar.pb: expected rated.pb (orc.v1.Rated), got a polar file (orc.v1.Polar)" \
  "$bin/certify" "$work/polar.pb" "$work/lpp.pb" "$work/rig.pb" "$boat" -o "$work/x.pb"
refuse "$boat: expected race.txtpb (orc.v1.Race), got a boat file (orc.v1.Boat)" \
  "$bin/score" "$boat" "$work/hull.pb" -o "$work/x.pb"
# Bytes that are not what the name says.
cp "$work/hull.pb" "$work/hull-binary.txtpb"
refuse "holds binary data, but its name says text — expected hull.pb (orc.v1.Hull) as text" \
  "$bin/lpp" "$work/hull-binary.txtpb" "$boat" -o "$work/x.pb"
# A binary file whose schema name is not UTF-8: protobuf would log an error line.
printf '\x0a\x05\x0a\x03\xff\xfe\xfd' >"$work/bad-utf8.pb"
refuse "$work/bad-utf8.pb: does not parse as binary protobuf — expected hull.pb (orc.v1.Hull)" \
  "$bin/lpp" "$work/bad-utf8.pb" -o "$work/x.pb"
refuse "does not parse as binary protobuf — expected any stage file of this pipeline" \
  "$bin/orcdump" "$work/bad-utf8.pb"
head -c 4000 /dev/urandom >"$work/random.pb"
expect_rc 1 "$bin/orcdump" "$work/random.pb"
if grep -q "libprotobuf" "$work/stderr"; then fail "protobuf's own log line reached stderr"; fi

# One range per quantity: P of -1 and of 0 are out of the same range.
for p in -1 0; do
  sed "s/^  p_m: .*/  p_m: $p/" "$boat" >"$work/boat-p.txtpb"
  refuse "rig.p_m: $p m is out of range — expected more than 1 and at most 80 m" \
    "$bin/riganal" "$work/boat-p.txtpb" "$work/lpp.pb" -o "$work/x.pb"
done

if grep -n "  \|a orc\.v1" "$all_stderr"; then fail "double spaces or 'a orc.v1' in a message"; fi

# lpp --report shows the declared crew and the crew the VPP's trim uses.
expect_rc 0 "$bin/lpp" --show "$work/lpp.pb"
expect_in "$work/stdout" "Declared crew weight"
expect_in "$work/stdout" "used for the crew righting moment"
expect_in "$work/stdout" "Default crew weight (eq 4.1)"
expect_in "$work/stdout" "used for the sailing trim"
echo "messages: all checks passed"
