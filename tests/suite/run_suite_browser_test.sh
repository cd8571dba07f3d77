#!/usr/bin/env bash
# CTest suite_browser: a suite run with regressions, an expected failure and passes (the fake
# renderer, fake_renderer.sh), its index.html checked in headless Chromium (suite_browser.mjs).
# Then checks that the check can fail: a copy whose table is out of order, whose counts are
# wrong and whose heatmap link is broken must be rejected, for those reasons.
# Usage: run_suite_browser_test.sh SHADELAB NODE NODE_DIR CHROMIUM OUT_DIR SCENES_DIR
set -uo pipefail
shadelab="$1"; node="$2"; node_dir="$3"; chromium="$4"; out="$5"; scenes="$6"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

fail() { echo "FAIL: $*" >&2; exit 1; }
{ [ -n "$node" ] && [[ "$node" != *NOTFOUND ]] && command -v "$node" >/dev/null 2>&1; } ||
  fail "node (Node.js) was not found; install it (.ci/install-deps) and re-run cmake"
[ -d "$node_dir/node_modules/playwright-core" ] ||
  fail "the playwright-core package is missing; run 'npm install' in $node_dir (or .ci/install-deps)"
{ [ -n "$chromium" ] && [[ "$chromium" != *NOTFOUND ]] && [ -x "$chromium" ]; } ||
  fail "Chromium was not found; install Debian's chromium (.ci/install-deps) and re-run cmake"

rm -rf "$out"
mkdir -p "$out/state"
cat > "$out/list.txt" <<LIST
pass.a $scenes/light-point.gltf 64x64 gouraud
pass.b $scenes/light-spot.gltf 64x64 flat
fail.c $scenes/perspective-receding.gltf 96x96 gouraud
crash.d $scenes/light-point.gltf 64x64 gouraud
pass.e $scenes/term-diffuse.gltf 64x64 gouraud
fail.f $scenes/perspective-receding.gltf 64x64 gouraud
small.g $scenes/light-point.gltf 64x64 gouraud
LIST
printf 'fail.f,Fail\n' > "$out/baseline.csv"
FAKE_SHADELAB="$shadelab" FAKE_STATE="$out/state" "$shadelab" suite run "$out/list.txt" -o "$out/results" -q \
  --renderer "$here/fake_renderer.sh {scene} {out} {width} {height} {method}" --baseline "$out/baseline.csv"
rc=$?
[ "$rc" -eq 2 ] || fail "suite run exited $rc, want 2 (regressions)"
"$node" "$here/suite_browser.mjs" "$out/results" "$node_dir" "$chromium" || fail "the results page does not pass in Chromium"

# A broken copy: the last row moved to the top, a count changed, the heatmap's link broken.
cp -r "$out/results" "$out/broken"
perl -0pi -e 's{(<table id="results">.*?<tbody>\n)(.*?)(<tr[^\n]*\n)(</tbody>)}{$1$3$2$4}s; s{class="count">1<}{class="count">4<}; s{images/fail\.c\.heatmap\.png}{images/fail.c.heatmap-missing.png}' \
  "$out/broken/index.html"
cmp -s "$out/results/index.html" "$out/broken/index.html" && fail "could not break the copy (page layout changed?)"
"$node" "$here/suite_browser.mjs" "$out/broken" "$node_dir" "$chromium" > "$out/broken.log" 2>&1
rc=$?
[ "$rc" -eq 1 ] || { cat "$out/broken.log"; fail "the broken page was not rejected (exit $rc, want 1)"; }
for why in "regressions come first" "the counts match" "images load"; do
  grep -q "^FAIL .*$why" "$out/broken.log" || { cat "$out/broken.log"; fail "the broken page was rejected, but not for '$why'"; }
done
echo "suite_browser: the broken copy was rejected as it should be"
