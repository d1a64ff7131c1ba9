#!/usr/bin/env bash
# End-to-end checks of Makefile.fleet on a copy of the sample fleet: a fresh
# run makes every stage file of every boat; a second run does nothing, nor
# one after a comment is added to the rules file;
# touching one boat's input reruns only that boat; a bad boat fails alone,
# is listed in the summary, and a rerun after the fix redoes only it.
# Usage: fleet_test.sh SOURCE_DIR BUILD_DIR
set -u
src=$1
build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"
cp -r "$src/pipelines/sample-fleet" "$work/fleet"
cp "$src/lib/rules/orc-2026.txtpb" "$work/rules.txtpb"
fleet() { make -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BUILD="$build" RULES="$work/rules.txtpb" -j2 "$@"; }
stamp() { find "$work/out" -name '*.pb' -newer "$1" | sort; }

# The stage files every boat gets, and what stages write beside them. A new
# pipelines/<stage>.mk adds its files here, so that a stage that silently
# makes nothing fails the test.
stages="hull.pb lpp.pb rig.pb polar.pb rated.pb cert.pb"
companions="cert.html cert.txt"
declared=$(sed -n 's/^STAGE_FILES += //p' "$src"/pipelines/*.mk | tr ' ' '\n' | sort | xargs)
[ "$declared" = "$(echo $stages | tr ' ' '\n' | sort | xargs)" ] ||
  fail "pipelines/*.mk make '$declared', this test expects '$stages': update the list above"

expect_rc 0 fleet
boats=$(ls "$work/fleet" | wc -l)
expected=$(for b in $(ls "$work/fleet"); do for s in $stages $companions; do echo "$b/$s"; done; done |
  sort)
# Beside them only the summary, the logs of stages with warnings and the
# Makefile's own bookkeeping under .make/.
made=$(cd "$work/out" && find . -type f ! -name '*.pb.log' ! -path ./summary.txt ! -path './.make*' | sed 's|^\./||' |
  sort)
[ "$made" = "$expected" ] ||
  fail "a fresh run made another set of files than every stage of every boat:
$(diff <(echo "$expected") <(echo "$made") | grep '^[<>]')"
for log in $(cd "$work/out" && find . -name '*.log' | sed 's|^\./||'); do
  [ -f "$work/out/${log%.log}" ] || fail "$log is the log of a failed stage"
done
expect_in "$work/out/summary.txt" "$boats boats, 0 failed stages"

touch "$work/t0"
sleep 1.1
expect_rc 0 fleet
[ -z "$(stamp "$work/t0")" ] || fail "a second run remade: $(stamp "$work/t0")"
expect_rc 0 fleet -q stages

# An edit of the rules file that changes no value (a comment) reruns no stage.
echo "# a comment" >> "$work/rules.txtpb"
expect_rc 0 fleet
[ -z "$(stamp "$work/t0")" ] || fail "a comment in the rules file remade: $(stamp "$work/t0")"

touch "$work/t1"
sleep 1.1
touch "$work/fleet/cr10/boat.off"
expect_rc 0 fleet
remade=$(stamp "$work/t1")
[ -n "$remade" ] || fail "touching cr10/boat.off remade nothing"
others=$(echo "$remade" | grep -v "/cr10/")
[ -z "$others" ] || fail "touching cr10/boat.off remade other boats: $others"

# A bad boat: the rest of the fleet finishes, the summary names the failure.
mkdir "$work/fleet/broken"
head -c 500 /dev/urandom > "$work/fleet/broken/boat.off"
cp "$src/pipelines/sample-fleet/sb8/boat.txtpb" "$work/fleet/broken/boat.txtpb"
rm -rf "$work/out/rc12"
expect_rc 2 fleet
[ -f "$work/out/rc12/hull.pb" ] || fail "a bad boat stopped the rest of the fleet"
expect_in "$work/out/summary.txt" "broken/hull.pb: "
expect_in "$work/out/summary.txt" "1 failed stages"
[ ! -e "$work/out/broken/hull.pb" ] || fail "a failed stage left its output"
touch "$work/t2"
sleep 1.1
cp "$src/pipelines/sample-fleet/sb8/boat.off" "$work/fleet/broken/boat.off"
expect_rc 0 fleet
remade=$(stamp "$work/t2" | grep -v "/broken/")
[ -z "$remade" ] || fail "after the fix, remade other boats: $remade"
[ -f "$work/out/broken/hull.pb" ] || fail "after the fix, broken/hull.pb was not made"
expect_in "$work/out/summary.txt" "0 failed stages"

# A boat without its boat.txtpb is named in the summary.
mkdir "$work/fleet/bare"
cp "$src/pipelines/sample-fleet/cr10/boat.off" "$work/fleet/bare/boat.off"
expect_rc 2 fleet
expect_in "$work/out/summary.txt" "bare/boat.txtpb: missing"
rm -r "$work/fleet/bare"

# RUN prefixes every stage (here a wrapper that records its calls).
printf '#!/bin/sh\necho "$@" >> %s/run.log\nexec "$@"\n' "$work" > "$work/run"
chmod +x "$work/run"
rm -rf "$work/out/cr10"
expect_rc 0 fleet RUN="$work/run"
expect_in "$work/run.log" "off2hull"
expect_in "$work/run.log" "cr10"
echo "fleet: all checks passed"
