#!/usr/bin/env bash
# End-to-end: rating-sensitivity's usage errors exit 1 and write nothing,
# before any pipeline run (the full run is tests/fleet/sensitivity_test.cc).
# sensitivity_tool_test.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$src/tests/e2e/lib.sh"

boat=$src/pipelines/sample-fleet/sb8
tool=$bin/rating-sensitivity
expect_rc 0 "$tool" --help
expect_in "$work/stdout" "main-girths (m)"
expect_rc 1 "$tool" "$boat" --vary P -o "$work/a.html"
expect_in "$work/stderr" "no '=' — expected FIELD=DELTA"
expect_rc 1 "$tool" "$boat" --vary Q=1 -o "$work/b.html"
expect_in "$work/stderr" "no measurement \"Q\" — expected one of P, E, J, IG"
expect_rc 1 "$tool" "$boat" -o "$work/c.pdf"
expect_rc 1 "$tool" "$work/nowhere" -o "$work/d.csv"
expect_in "$work/stderr" "not a folder"
# An upper-case .CSV is a CSV report, as io::CheckOutputs takes it: the
# folder is what is wrong, not the name.
expect_rc 1 "$tool" "$work/nowhere" -o "$work/f.CSV"
expect_in "$work/stderr" "not a folder"
expect_rc 1 "$tool" "$boat" -o "$work/e.html" --makefile "$work/Makefile.fleet"
expect_in "$work/stderr" "no Makefile.fleet there"
for f in a.html b.html c.pdf d.csv e.html f.CSV; do [ ! -e "$work/$f" ] || fail "rating-sensitivity wrote $f on bad input"; done
echo "rating-sensitivity usage: ok"
