#!/usr/bin/env bash
# End-to-end checks of the executables: usage text, versions, exit codes, no
# output on bad input, conversions, and that the committed sample-fleet
# offsets are what hullgen makes from their hullgen.args.
# Usage: tools_test.sh BIN_DIR SOURCE_DIR "TOOL..." (the executables the build
# declares; every one of them must be in BIN_DIR).
set -u
bin=$1
src=$2
read -r -a tools <<<"$3"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"

((${#tools[@]})) || fail "no executables named to check"
for tool in "${tools[@]}"; do
  [ -x "$bin/$tool" ] || fail "$bin/$tool is missing — build it (cmake --build build) before the test"
  expect_rc 0 "$bin/$tool" --help
  expect_in "$work/stdout" "Example:"
  expect_in "$work/stdout" "Related tools:"
  expect_in "$work/stdout" "--quiet"
  expect_in "$work/stdout" "--verbose"
  expect_rc 0 "$bin/$tool" --version
  # The version, the commit and the rules identity, one line each.
  head -n 1 "$work/stdout" | grep -qE "^$tool [0-9]+\.[0-9]+\.[0-9]+$" || fail "$tool --version printed '$(cat "$work/stdout")'"
  grep -qE "^commit ([0-9a-f]{12}|unknown)" "$work/stdout" || fail "$tool --version names no commit"
  grep -qE "^rules .+ sha256:[0-9a-f]{16}" "$work/stdout" || fail "$tool --version names no rules identity"
  # Help without internals: enum options list words, flags no {false}.
  expect_rc 0 "$bin/$tool" --help
  if grep -nE -- '->[0-9]|\{false\}|\{true\}|when .* lands' "$work/stdout"; then fail "$tool --help shows internals"; fi
  expect_rc 1 "$bin/$tool" --no-such-option
done

# off2hull: success, bad input gives exit 1 and no output file.
expect_rc 0 "$bin/off2hull" "$src/tests/data/small_metric.off" -o "$work/hull.pb"
[ -s "$work/hull.pb" ] || fail "off2hull wrote no hull.pb"
expect_in "$work/stderr" "wrote $work/hull.pb: 4 stations"
expect_rc 0 "$bin/off2hull" -q "$src/tests/data/small_metric.off" -o "$work/quiet.pb"
[ ! -s "$work/stderr" ] || fail "--quiet printed '$(cat "$work/stderr")'"
head -c 300 /dev/urandom > "$work/junk.off"
expect_rc 1 "$bin/off2hull" "$work/junk.off" -o "$work/junk.pb"
expect_in "$work/stderr" "$work/junk.off:"
[ ! -e "$work/junk.pb" ] || fail "off2hull left an output for bad input"
[ -z "$(ls -A "$work" | grep '\.tmp\.')" ] || fail "a temporary file was left behind"
expect_rc 1 "$bin/off2hull" "$work/missing.off" -o "$work/x.pb"
expect_in "$work/stderr" "cannot open"
expect_rc 1 "$bin/off2hull" "$src/tests/data/small_metric.off" -o "$work/hull.xml"
expect_in "$work/stderr" "the file name must end in .pb, .txtpb or .json"
# Warnings are recorded in the output and give exit code 2.
expect_rc 2 "$bin/off2hull" "$src/tests/data/small_us.off" -o "$work/us.txtpb"
expect_in "$work/us.txtpb" "warnings: "

# orcdump: any stage file, any format, without being told its type.
expect_rc 0 "$bin/orcdump" "$work/hull.pb"
expect_in "$work/stdout" 'schema: "orc.v1.Hull"'
expect_rc 0 "$bin/orcdump" "$work/hull.pb" --json
expect_in "$work/stdout" '"schema": "orc.v1.Hull"'
expect_rc 0 "$bin/orcdump" "$work/hull.pb" -o "$work/hull.txtpb"
expect_rc 0 "$bin/orcdump" "$work/hull.txtpb" -o "$work/hull.json"
expect_rc 0 "$bin/orcdump" "$work/hull.json" -o "$work/back.pb"
cmp -s "$work/hull.pb" "$work/back.pb" || fail "binary -> text -> JSON -> binary changed the file"
expect_rc 0 "$bin/orcdump" "$work/hull.pb" --provenance
expect_in "$work/stdout" 'tool: "off2hull"'
expect_rc 1 "$bin/orcdump" "$work/junk.off"
expect_rc 1 "$bin/orcdump" "$src/tests/data/small_metric.off.pb"

# Same input, byte-identical output.
expect_rc 0 "$bin/off2hull" "$src/tests/data/small_metric.off" -o "$work/again.pb"
cmp -s "$work/hull.pb" "$work/again.pb" || fail "off2hull output is not deterministic"

# The committed sample fleet is exactly what hullgen makes.
for args in "$src"/pipelines/sample-fleet/*/hullgen.args; do
  boat=$(dirname "$args")
  # shellcheck disable=SC2046
  expect_rc 0 "$bin/hullgen" $(cat "$args") -o "$work/regen.off"
  cmp -s "$work/regen.off" "$boat/boat.off" || fail "$boat/boat.off differs from hullgen $(cat "$args")"
done
# hullgen builds lengths that are not round numbers (14.7091 once failed:
# "station X ... misses the hull").
for loa in 14.7091 14.71; do
  expect_rc 0 "$bin/hullgen" --loa "$loa" --lwl 13 --beam 4.3 --canoe-draft 0.55 --displacement 9500 \
    --keel bulb --draft 2.7 -o "$work/odd.off"
done

# fleet-report and fleet-diff: an OUT that is not there is bad input, nothing written.
expect_rc 1 "$bin/fleet-report" "$work/no-such-out" -o "$work/none.html"
[ ! -e "$work/none.html" ] || fail "fleet-report wrote a page for a missing run"
expect_rc 1 "$bin/fleet-diff" "$work/no-such-out" "$work/no-such-out" -o "$work/none.html"
echo "tools: all checks passed (${#tools[@]} executables)"
