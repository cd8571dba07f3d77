#!/bin/sh
# The exit codes of shadelab's GoogleTest main() (tests/support/gtest_main.cpp), on the probe
# binary given as $1: all pass 0; a skip 77 (CTest's SKIP_RETURN_CODE); a skip beside a failure
# 1 (the failure is not hidden); a skip under SHADELAB_REQUIRE_EVERY_TEST=1 1, saying why.
probe=$1
status=0
expect() {  # expect CODE ENV...
  want=$1
  shift
  out=$(env -u SHADELAB_REQUIRE_EVERY_TEST "$@" "$probe" 2>&1)
  got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $* -> exit $got, expected $want"
    echo "$out"
    status=1
  else
    echo "ok: $* -> exit $got"
  fi
}
expect 0
expect 77 PROBE_SKIP=1
expect 1 PROBE_SKIP=1 PROBE_FAIL=1
expect 1 PROBE_FAIL=1
expect 1 PROBE_SKIP=1 SHADELAB_REQUIRE_EVERY_TEST=1
expect 0 SHADELAB_REQUIRE_EVERY_TEST=1
out=$(env PROBE_SKIP=1 SHADELAB_REQUIRE_EVERY_TEST=1 "$probe" 2>&1)
case $out in
  *"1 test(s) skipped with SHADELAB_REQUIRE_EVERY_TEST=1"*"run .ci/install-deps"*) echo "ok: the reason is given" ;;
  *) echo "FAIL: no reason given under SHADELAB_REQUIRE_EVERY_TEST=1:"; echo "$out"; status=1 ;;
esac
exit $status
