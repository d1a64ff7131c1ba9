#!/usr/bin/env bash
# End-to-end checks of Makefile.fleet as a new user meets it, with stand-in
# stage executables (shell scripts writing their -o file) so that each check
# takes seconds: folder names make cannot carry, a folder without boat.off,
# a FLEET that does not exist, a stage executable that does not exist,
# swapping a stage and back, temporary files of killed stages, a stage killed
# after writing, two makes into one OUT, concurrent builds of the stage
# executables, and the summary of ten thousand boats.
# Usage: fleet_robustness_test.sh SOURCE_DIR
set -u
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"

# Stand-in stages: every stage of pipelines/*.mk, as a script that records
# its call, waits $FAKE_DELAY seconds, writes its -o file and reports (and,
# asked for the digest of the rules it reads, prints one, as the real ones
# do for Makefile.fleet).
mkdir -p "$work/bin"
stages=$(sed -n 's/^[A-Z0-9_]* ?= \$(BIN)\/\([a-z0-9-]*\)$/\1/p' "$src"/pipelines/*.mk)
[ -n "$stages" ] || fail "no stage executables found in pipelines/*.mk"
for s in $stages; do
  cat > "$work/bin/$s" <<SCRIPT
#!/bin/bash
out=; prev=
for a; do [ "\$prev" = -o ] && out=\$a; prev=\$a; done
for a; do [ "\$a" != --rules-digest ] || { echo "0123 $s"; exit 0; }; done
echo "$s \$out" >> "$work/calls.log"
sleep \${FAKE_DELAY:-0}
[ -z "\${FAKE_HOOK:-}" ] || . "\$FAKE_HOOK"
echo "$s \$*" > "\$out.new" && mv "\$out.new" "\$out"
echo "$s: wrote \$out" >&2
SCRIPT
  chmod +x "$work/bin/$s"
done
# orcdump converts RULES to binary for the stages (Makefile.fleet): a
# stand-in that writes its -o file, not a stage run.
cat > "$work/bin/orcdump" <<SCRIPT
#!/bin/bash
out=; prev=
for a; do [ "\$prev" = -o ] && out=\$a; prev=\$a; done
[ -z "\$out" ] || echo "rules" > "\$out"
SCRIPT
chmod +x "$work/bin/orcdump"
stage_files() { find "$work/out" -name '*.pb' ! -path '*/.make/*' | wc -l; }
new_fleet() {  # new_fleet DIR BOATS...: boat folders with both input files
  local dir=$1; shift
  mkdir -p "$dir"
  for b in "$@"; do mkdir -p "$dir/$b"; echo off > "$dir/$b/boat.off"; echo boat > "$dir/$b/boat.txtpb"; done
}
fleet() { make -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BIN="$work/bin" BUILD="$work/nobuild" -j2 "$@"; }
remade_since() { find "$work/out" -name '*.pb' ! -path '*/.make/*' -newer "$1" | wc -l; }
new_fleet "$work/fleet" alpha beta gamma

# 1. Folder names with a space or a colon are set aside with a message; the
# rest of the fleet runs and the summary is written.
mkdir -p "$work/fleet/my boat" "$work/fleet/x:y"
expect_rc 2 fleet
expect_in "$work/out/summary.txt" "3 boats, 0 failed stages, 2 folders set aside"
expect_in "$work/out/summary.txt" "'my boat': set aside — the folder name has a space"
expect_in "$work/out/summary.txt" "'x:y': set aside — the folder name has a colon"
[ -f "$work/out/gamma/hull.pb" ] || fail "a folder name with a space stopped the fleet"
rm -r "$work/fleet/my boat" "$work/fleet/x:y"
expect_rc 0 fleet
expect_in "$work/out/summary.txt" "3 boats, 0 failed stages"

# 2. A folder without boat.off is named.
mkdir "$work/fleet/bare"
echo boat > "$work/fleet/bare/boat.txtpb"
expect_rc 2 fleet
expect_in "$work/out/summary.txt" "bare/boat.off: missing"
rm -r "$work/fleet/bare"

# 3. A FLEET that does not exist, or holds no boat, is an error that says so.
expect_rc 2 make -f "$src/Makefile.fleet" FLEET="$work/nofleet" OUT="$work/out3" BIN="$work/bin"
expect_in "$work/stderr" "FLEET=$work/nofleet does not exist"
mkdir "$work/empty"
expect_rc 2 make -f "$src/Makefile.fleet" FLEET="$work/empty" OUT="$work/out3" BIN="$work/bin"
expect_in "$work/stderr" "has no boat folders"

# 4. A stage executable that does not exist is named.
expect_rc 2 fleet LPP="$work/no-such-lpp"
expect_in "$work/stderr" "LPP=$work/no-such-lpp: no such file"
rm -rf "$work/out"
expect_rc 2 make -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BIN="$work/emptybin" \
  BUILD="$work/nobuild" -j2
expect_in "$work/stderr" "$work/emptybin/off2hull does not exist, and $work/nobuild is not a CMake build folder"
expect_rc 0 fleet

# 5. Swapping a stage reruns it for every boat, and so does swapping back,
# whatever the executables' times.
cp "$work/bin/lpp" "$work/my-lpp"
touch -d 2001-01-01 "$work/my-lpp"
touch "$work/t5"; sleep 1.1
expect_rc 0 fleet LPP="$work/my-lpp"
[ "$(find "$work/out" -name lpp.pb -newer "$work/t5" | wc -l)" -eq 3 ] || fail "swapping lpp did not rerun it"
touch "$work/t5b"; sleep 1.1
expect_rc 0 fleet
[ "$(find "$work/out" -name lpp.pb -newer "$work/t5b" | wc -l)" -eq 3 ] || fail "swapping lpp back did not rerun it"
[ "$(find "$work/out" -name hull.pb -newer "$work/t5" | wc -l)" -eq 0 ] || fail "swapping lpp reran off2hull"
touch "$work/t5c"; sleep 1.1
expect_rc 0 fleet
[ "$(remade_since "$work/t5c")" -eq 0 ] || fail "a rerun after swapping back remade files"

# 6. Hidden temporary files of killed stages are removed: beside an output
# that is remade, and everywhere after a make that was killed (it leaves
# .make/running behind).
touch "$work/out/alpha/.lpp.pb.tmp.AbC123"
touch "$work/fleet/alpha/boat.txtpb"
expect_rc 0 fleet
[ ! -e "$work/out/alpha/.lpp.pb.tmp.AbC123" ] || fail "the temporary file of a rerun stage was left"
touch "$work/out/beta/.rig.pb.tmp.XyZ789" "$work/out/beta/.hull.pb.log.tmp.4242" "$work/out/.make.running"
expect_rc 0 fleet
leftover=$(find "$work/out" -name '.*.tmp.*')
[ -z "$leftover" ] || fail "temporary files left: $leftover"

# 7. A stage killed after writing its output leaves no "warnings" behind.
# First a run with warnings (exit 2, log kept) ...
printf 'echo "lpp: warning: odd" >&2; echo "lpp $*" > "$out"; echo "lpp: wrote, 1 warnings" >&2; exit 2\n' > "$work/warn.sh"
touch "$work/fleet/beta/boat.txtpb"
FAKE_HOOK="$work/warn.sh" expect_rc 0 fleet
grep -q "^beta .*warnings" "$work/out/summary.txt" || fail "the warnings run was not marked: $(cat "$work/out/summary.txt")"
# ... then the whole make killed (SIGKILL, no clean-up) once lpp has written.
printf 'echo "lpp $*" > "$out"; touch "%s/written"; sleep 30\n' "$work" > "$work/hang.sh"
touch "$work/fleet/beta/boat.txtpb"
FAKE_HOOK="$work/hang.sh" setsid make -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" \
  BIN="$work/bin" BUILD="$work/nobuild" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 100); do [ -f "$work/written" ] && break; sleep 0.1; done
[ -f "$work/written" ] || fail "the hanging stage never wrote"
{ kill -KILL -- -"$pid"; wait "$pid"; } 2>/dev/null
expect_rc 0 fleet
expect_in "$work/out/summary.txt" "3 boats, 0 failed stages"
! grep -q warnings "$work/out/summary.txt" || fail "a killed stage left a 'warnings' mark: $(cat "$work/out/summary.txt")"

# 8. Two makes into one OUT: the second waits for the first, no stage runs
# twice, and its output is not interleaved with the first's.
rm -rf "$work/out" "$work/calls.log"
FAKE_DELAY=0.5 fleet >"$work/first.out" 2>&1 &
first=$!
sleep 0.3
FAKE_DELAY=0.5 fleet >"$work/second.out" 2>&1
wait "$first" || fail "the first make failed: $(cat "$work/first.out")"
expect_in "$work/second.out" "another make is running into $work/out; waiting for it to finish"
calls=$(wc -l < "$work/calls.log")
[ "$calls" -eq "$(stage_files)" ] || fail "$calls stage runs for $(stage_files) files: $(sort "$work/calls.log" | uniq -d)"
! grep -q "wrote" "$work/second.out" || fail "the second make ran stages: $(cat "$work/second.out")"

# 9. Missing stage executables are built one build at a time, however many
# jobs ask for them.
mkdir -p "$work/build/bin"
touch "$work/build/CMakeCache.txt"
cat > "$work/cmake" <<SCRIPT
#!/bin/bash
# fake cmake: cmake --build DIR --target NAME
echo "start \$4 \$(date +%s.%N)" >> "$work/builds.log"
sleep 0.4
cp "$work/bin/\$4" "\$2/bin/\$4"
echo "end \$4 \$(date +%s.%N)" >> "$work/builds.log"
SCRIPT
chmod +x "$work/cmake"
rm -rf "$work/out"
expect_rc 0 make -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BUILD="$work/build" \
  CMAKE="$work/cmake" -j4
awk '{ print $3, ($1 == "start" ? 1 : -1) }' "$work/builds.log" | sort -n |
  awk '{ depth += $2; if (depth > 1) { print "overlap"; exit } }' | grep -q overlap &&
  fail "stage executables were built concurrently: $(cat "$work/builds.log")"
[ "$(grep -c start "$work/builds.log")" -eq "$(echo $stages orcdump | wc -w)" ] || fail "builds: $(cat "$work/builds.log")"

# 10. Slices (the tasks of a job array) run at the same time into one OUT,
# each boat made once; the summary then covers the fleet.
rm -rf "$work/out" "$work/calls.log"
new_fleet "$work/fleet" delta epsilon zeta
FAKE_DELAY=0.3 fleet SLICE=1/2 >"$work/slice1.out" 2>&1 &
first=$!
FAKE_DELAY=0.3 fleet SLICE=2/2 >"$work/slice2.out" 2>&1 || fail "slice 2/2 failed: $(cat "$work/slice2.out")"
wait "$first" || fail "slice 1/2 failed: $(cat "$work/slice1.out")"
! grep -q "another make is running" "$work/slice1.out" "$work/slice2.out" || fail "one slice waited for the other"
expect_in "$work/slice2.out" "slice 2/2 of $work/fleet done"
[ "$(sort "$work/calls.log" | uniq -d | wc -l)" -eq 0 ] || fail "slices made a file twice: $(sort "$work/calls.log" | uniq -d)"
[ "$(wc -l < "$work/calls.log")" -eq $((6 * $(echo $stages | wc -w))) ] || fail "slices made $(wc -l < "$work/calls.log") files"
expect_rc 0 fleet summary
expect_in "$work/out/summary.txt" "6 boats, 0 failed stages"
expect_rc 2 fleet SLICE=3/2
expect_in "$work/stderr" "SLICE=3/2 — expected K/N with 1 <= K <= N"

# 11. Ten thousand boats: the boat list reaches the summary (not as one
# argument: "Argument list too long" at about 10,000 boats before).
mkdir "$work/big"
(cd "$work/big" && seq -f 'boat%05g' 1 10500 | xargs mkdir)
expect_rc 0 make -f "$src/Makefile.fleet" FLEET="$work/big" OUT="$work/bigout" BIN="$work/bin" summary
expect_in "$work/bigout/summary.txt" "10500 boats"
[ "$(grep -c '^boat[0-9]' "$work/bigout/summary.txt")" -eq 10500 ] || fail "the summary misses boats"
# 12. One OUT pointed at another FLEET lists that fleet's boats, even when
# its folder is older than the last listing (a fleet made before).
new_fleet "$work/other" theta iota
touch -d 2020-01-01 "$work/other"
expect_rc 0 make -f "$src/Makefile.fleet" FLEET="$work/other" OUT="$work/bigout" BIN="$work/bin" summary
expect_in "$work/bigout/summary.txt" "2 boats"
echo "fleet robustness: all checks passed"
