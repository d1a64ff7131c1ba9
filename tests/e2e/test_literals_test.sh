#!/usr/bin/env bash
# Every many-digit literal of the unit tests is traced (docs/conventions.md,
# "Where an expected value comes from"): scripts/check-test-literals.py
# passes on the tree, and fails on a file with an untraced literal, a
# worksheet that prints another value, or a citation of the wrong line.
# Usage: test_literals_test.sh SOURCE_DIR
set -u
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/lib.sh"
check="$src/scripts/check-test-literals.py"

python3 "$check" >"$work/stdout" 2>"$work/stderr" || {
  cat "$work/stdout" "$work/stderr" >&2
  fail "untraced many-digit literals in tests/ (trace each as docs/conventions.md says)"
}

line=$(grep -n 'show("typical_fn040"' "$src/scripts/worksheets/rr_network.py" | cut -d: -f1)
[ -n "$line" ] || fail "scripts/worksheets/rr_network.py prints no typical_fn040"
cat >"$work/bad_test.cc" <<CC
TEST(A, B) {
  EXPECT_NEAR(f(), 0.123456789, 1e-12);
  // source: scripts/worksheets/rr_network.py:$line typical_fn040
  EXPECT_NEAR(g(), 0.0181402636789999, 1e-12);
  // source: scripts/worksheets/rr_network.py:$((line + 1)) typical_fn040
  EXPECT_NEAR(h(), 0.0181402636785343, 1e-12);
  const double expected = 2.718281828;
  // regression: pinned; 1e-3 is the scatter of the solver's tolerance.
  EXPECT_NEAR(k(), 3.14159265, 1e-3);
}
CC
expect_rc 1 python3 "$check" "$work/bad_test.cc"
expect_in "$work/stdout" "bad_test.cc:2: 0.123456789: no // source: or // regression: comment"
expect_in "$work/stdout" "bad_test.cc:4: 0.0181402636789999: scripts/worksheets/rr_network.py prints typical_fn040"
expect_in "$work/stdout" "bad_test.cc:6: 0.0181402636785343: scripts/worksheets/rr_network.py:$((line + 1)) does not name typical_fn040"
expect_in "$work/stdout" "bad_test.cc:7: 2.718281828: no // source: or // regression: comment"
if grep -q "3.14159265" "$work/stdout"; then fail "a // regression: pin was reported as untraced"; fi
expect_rc 0 python3 "$check" --assertions "$src/tests/hydro/rr_network_test.cc"
echo "test literals: every many-digit literal of tests/ is traced"
