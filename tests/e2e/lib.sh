# Shared by the end-to-end tests: assertions that say what failed.
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_rc() {  # expect_rc CODE COMMAND...: runs COMMAND, checks its exit code
  local want=$1; shift
  "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  [ "$rc" -eq "$want" ] || { cat "$work/stderr" >&2; fail "'$*' exited $rc, expected $want"; }
}
expect_in() {  # expect_in FILE TEXT
  grep -qF -- "$2" "$1" || { cat "$1" >&2; fail "$1 lacks '$2'"; }
}
stages() {  # stages BOAT DIR: off2hull, lpp and riganal of a sample boat into DIR ($bin, $src set)
  local f=$src/pipelines/sample-fleet/$1
  mkdir -p "$2"
  expect_rc 0 "$bin/off2hull" "$f/boat.off" -o "$2/hull.pb"
  expect_rc 0 "$bin/lpp" "$2/hull.pb" "$f/boat.txtpb" -o "$2/lpp.pb"
  expect_rc 0 "$bin/riganal" "$f/boat.txtpb" "$2/lpp.pb" -o "$2/rig.pb"
}
