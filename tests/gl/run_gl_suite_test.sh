#!/usr/bin/env bash
# CTest gl_suite_<driver>: the whole generated corpus through shadelab-gl on one of Mesa's drivers
# (GALLIUM_DRIVER set by CTest) against the shipped baseline (baselines/<driver>.csv): exit 0, and
# exactly the baseline's cases fail (ExpectedFail), so a change in Mesa or in the envelope shows.
# Without the baseline the same run is a regression (exit 2). Drawn around the known defect
# (--work-around-mesa-bugs through a command template), every case passes.
# Usage: run_gl_suite_test.sh SHADELAB SHADELAB_GL BASELINE OUT_DIR
set -uo pipefail
shadelab="$1"; glh="$2"; baseline="$3"; out="$4"
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
"$shadelab" suite generate -o "$out/corpus" > /dev/null || fail "suite generate failed"
cases=$(grep -vc '^#' "$out/corpus/caselist.txt")

"$shadelab" suite run "$out/corpus/caselist.txt" -o "$out/with" --renderer gl --gl "$glh" --baseline "$baseline" \
  > "$out/with.log" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { tail -20 "$out/with.log"; fail "against $baseline: exit $rc, want 0"; }
expected=$(grep -v '^#' "$baseline" | grep -vc '^case,status$\|^$')
got=$(grep -c ',ExpectedFail,' "$out/with/results.csv")
passed=$(grep -c ',Pass,' "$out/with/results.csv")
[ "$got" -eq "$expected" ] || fail "$got ExpectedFail, want the baseline's $expected"
[ $((got + passed)) -eq "$cases" ] || fail "$passed Pass + $got ExpectedFail of $cases cases"

"$shadelab" suite run "$out/corpus/caselist.txt" -o "$out/without" --renderer gl --gl "$glh" > "$out/without.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "without the baseline: exit $rc, want 2 (its failures are regressions then)"

"$shadelab" suite run "$out/corpus/caselist.txt" -o "$out/around" \
  --renderer "$glh {scene} -o {out} --size {width}x{height} --method {method} --work-around-mesa-bugs -q" \
  > "$out/around.log" 2>&1 || { tail -20 "$out/around.log"; fail "drawn around Mesa's defect, not every case passes"; }
echo "gl_suite: $cases cases: $passed Pass and the baseline's $got ExpectedFail; all $cases pass drawn around the defect"
