#!/usr/bin/env bash
# End-to-end: a rules edit reruns only the stages that read the edited part
# (each stage's --rules-digest in Makefile.fleet), and what the incremental
# run makes is what a fresh run with the edited rules makes (payloads; the
# Provenance of a file not remade keeps the rules it was made with). A
# stage file from before an edit of parts it did not read is still a
# partner; one from before an edit of a part it read is refused.
# Usage: rules_edit_test.sh SOURCE_DIR BUILD_DIR
set -u
src=$1
build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"
bin=$build/bin
mkdir "$work/fleet"
for b in sb8 cr10; do cp -r "$src/pipelines/sample-fleet/$b" "$work/fleet/"; done
cp "$src/lib/rules/orc-2026.txtpb" "$work/rules.txtpb"
fleet() { make -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/${OUTDIR:-out}" BUILD="$build" RULES="${RULES_FILE:-$work/rules.txtpb}" -j2 "$@"; }
# The stage files remade since $1, as "boat/file" lines.
remade() { (cd "$work/out" && find . -name '*.pb' ! -path './.make/*' -newer "$1" | sed 's|^\./||' | sort); }
# The stage files of both boats, for the given file names.
of() { for b in cr10 sb8; do for f in "$@"; do echo "$b/$f"; done; done | sort; }
edit() {  # edit SED_EXPRESSION: one value of the rules, which must change
  local before; before=$(md5sum < "$work/rules.txtpb")
  sed -i "$1" "$work/rules.txtpb"
  [ "$(md5sum < "$work/rules.txtpb")" != "$before" ] || fail "the edit '$1' changed nothing in the rules file"
}
check() {  # check NAME EXPECTED...: a run after an edit remade exactly these
  local name=$1; shift
  touch "$work/t.$name"; sleep 1.1
  expect_rc 0 fleet
  expect_in "$work/out/summary.txt" "2 boats, 0 failed stages"
  local got; got=$(remade "$work/t.$name")
  [ "$got" = "$(of "$@")" ] || fail "after the $name edit the run remade:
$got
expected:
$(of "$@")"
}

expect_rc 0 fleet
cp "$work/out/sb8/lpp.pb" "$work/lpp-before.pb"

# A hydro table (6.2.2's form factor) is read by vpp-solve alone: it and the
# stages after it rerun, off2hull, lpp and riganal do not.
edit 's/form_factor: 1.05$/form_factor: 1.06/'
check hydro polar.pb rated.pb cert.pb
# The rating year (3.6): da-nmp and certify.
edit 's/^  rating_year: 2026$/  rating_year: 2027/'
check rating rated.pb cert.pb
# The crew weight formula of the sailing trim (4.4.3): lpp onward.
edit 's/crew_coefficient: 25.8 /crew_coefficient: 25.9 /'
check lpp lpp.pb rig.pb polar.pb rated.pb cert.pb
# Nothing left to do.
check none
# Another rules file reruns every stage that reads rules (the file is part
# of each stage's identity), with that file's rules even where it is older
# than the last run's copy of the rules (a variant kept from before); and
# so does going back to the first one.
sed 's/form_factor: 1.06$/form_factor: 1.07/' "$work/rules.txtpb" > "$work/variant.txtpb"
touch -d 2020-01-01 "$work/variant.txtpb"
RULES_FILE=$work/variant.txtpb check variant lpp.pb rig.pb polar.pb rated.pb cert.pb
"$bin/orcdump" "$work/out/sb8/polar.pb" --provenance > "$work/prov.txt"
expect_in "$work/prov.txt" "rules_read_sha256: \"$("$bin/vpp-solve" --rules-digest --rules "$work/variant.txtpb" | cut -d' ' -f1)\""
check back lpp.pb rig.pb polar.pb rated.pb cert.pb

# The incremental run made what a fresh run with these rules makes.
OUTDIR=fresh expect_rc 0 fleet
for f in $(of hull.pb lpp.pb rig.pb polar.pb rated.pb cert.pb); do
  a=$("$bin/orcdump" "$work/out/$f" | sed '/^provenance {/,/^}/d')
  b=$("$bin/orcdump" "$work/fresh/$f" | sed '/^provenance {/,/^}/d')
  [ "$a" = "$b" ] || fail "$f of the incremental run differs from a fresh run's"
done

# Each stage records the parts it read; a stage file is checked on them: the
# lpp.pb of before the edits was a partner of vpp-solve after the hydro edit
# (the run above), and after the lpp edit it is refused, the parts named.
"$bin/orcdump" "$work/out/sb8/polar.pb" --provenance > "$work/prov.txt"
expect_in "$work/prov.txt" 'rules_read: "hydro"'
expect_in "$work/prov.txt" "rules_read_sha256: \"$("$bin/vpp-solve" --rules-digest --rules "$work/rules.txtpb" | cut -d' ' -f1)\""
expect_rc 1 "$bin/riganal" "$work/fleet/sb8/boat.txtpb" "$work/lpp-before.pb" --rules "$work/rules.txtpb" \
  -o "$work/rig-mixed.pb"
expect_in "$work/stderr" "lpp-before.pb was made with rules"
expect_in "$work/stderr" "in the parts it read (lpp, "
[ ! -e "$work/rig-mixed.pb" ] || fail "a refused mixture wrote rig-mixed.pb"
echo "rules_edit_test: ok"
