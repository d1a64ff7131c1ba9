#!/usr/bin/env bash
# End-to-end: hull to polar with vpp-solve on a sample boat (report and SVG
# beside polar.pb, byte-identical reruns), and bad inputs: exit 1, a message
# naming the file, nothing written.
# vpp_solve_test.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$src/tests/e2e/lib.sh"

nothing_written() {  # nothing_written FILE...
  for f in "$@"; do [ ! -e "$f" ] || fail "$f was written by a failed run"; done
  [ -z "$(ls -A "$work" | grep '\.tmp\.')" ] || fail "a temporary file was left behind"
}

cr=$src/pipelines/sample-fleet/cr10/boat.txtpb
stages cr10 "$work/cr10"
stages rc12 "$work/rc12"
d=$work/cr10
expect_rc 0 "$bin/vpp-solve" "$d/lpp.pb" "$d/rig.pb" "$cr" -o "$d/polar.pb" --tws 6,12 \
  --report "$d/polar.txt" --svg "$d/polar.svg"
expect_in "$work/stderr" "wrote $d/polar.pb: 2 sail configurations, 2 wind speeds"
expect_in "$d/polar.txt" "TWS 6.0 kt"
expect_in "$d/polar.txt" "beat: TWA"
expect_in "$d/polar.svg" "<svg"
"$bin/orcdump" "$d/polar.pb" >"$d/polar.txtpb" || fail "orcdump of polar.pb"
expect_in "$d/polar.txtpb" 'tool: "vpp-solve"'
expect_in "$d/polar.txtpb" 'role: "lpp"'
expect_rc 0 "$bin/vpp-solve" "$d/lpp.pb" "$d/rig.pb" "$cr" -o "$d/again.pb" --tws 6,12
cmp -s "$d/polar.pb" "$d/again.pb" || fail "vpp-solve is not deterministic"
# And on to a certificate that says where its polar came from.
expect_rc 0 "$bin/vpp-solve" "$d/lpp.pb" "$d/rig.pb" "$cr" -o "$d/full.pb"
expect_rc 0 "$bin/da-nmp" "$d/full.pb" "$d/lpp.pb" "$d/rig.pb" "$cr" -o "$d/rated.pb"
expect_rc 0 "$bin/certify" "$d/rated.pb" "$d/lpp.pb" "$d/rig.pb" "$cr" -o "$d/cert.pb"
expect_in "$work/stderr" "GPH"

# Bad inputs: each exits 1, names what is wrong and writes nothing.
out=$work/bad.pb
expect_rc 1 "$bin/vpp-solve" "$d/hull.pb" "$d/rig.pb" "$cr" -o "$out" --report "$work/bad.txt"
expect_in "$work/stderr" "lpp.pb"
nothing_written "$out" "$work/bad.txt"
head -c 100 "$d/lpp.pb" >"$work/truncated.pb"
expect_rc 1 "$bin/vpp-solve" "$work/truncated.pb" "$d/rig.pb" "$cr" -o "$out"
expect_in "$work/stderr" "truncated.pb"
nothing_written "$out"
expect_rc 1 "$bin/vpp-solve" "$d/lpp.pb" "$work/missing.pb" "$cr" -o "$out"
expect_in "$work/stderr" "missing.pb"
nothing_written "$out"
expect_rc 1 "$bin/vpp-solve" "$work/rc12/lpp.pb" "$d/rig.pb" "$cr" -o "$out"   # rc12's hull, cr10's rig
expect_in "$work/stderr" "rc12/lpp.pb"
nothing_written "$out"
expect_rc 1 "$bin/vpp-solve" "$d/lpp.pb" "$d/rig.pb" "$cr" -o "$out" --tws 6,x
expect_in "$work/stderr" "--tws"
nothing_written "$out"
expect_rc 1 "$bin/vpp-solve" "$d/lpp.pb" "$d/rig.pb" "$cr" -o "$out" --tws 12,6
nothing_written "$out"
expect_rc 1 "$bin/vpp-solve" "$d/lpp.pb" "$d/rig.pb" "$cr" -o "$work/polar.xml"
nothing_written "$work/polar.xml"
expect_rc 1 "$bin/vpp-solve" "$d/lpp.pb" "$d/rig.pb" "$cr" -o "$out" --report "$out"
nothing_written "$out"
echo "vpp-solve end-to-end: ok"
