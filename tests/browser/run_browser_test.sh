#!/usr/bin/env bash
# CTest report_browser: writes a small report (sphere gallery, two gallery scenes, artefacts) and checks it in
# headless Chromium (report_browser.mjs). Then checks that the browser check can fail at all: a
# copy of one scene page whose wipe and readout are broken must be rejected.
# Usage: run_browser_test.sh SHADELAB NODE NODE_DIR CHROMIUM OUT_DIR SCENES_DIR
set -uo pipefail
shadelab="$1"; node="$2"; node_dir="$3"; chromium="$4"; out="$5"; scenes="$6"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

fail() { echo "FAIL: $*" >&2; exit 1; }
if [ -z "$node" ] || [[ "$node" == *NOTFOUND ]] || ! command -v "$node" >/dev/null 2>&1; then
  fail "node (Node.js) was not found; install it (.ci/install-deps) and re-run cmake"
fi
[ -d "$node_dir/node_modules/playwright-core" ] ||
  fail "the playwright-core package is missing; run 'npm install' in $node_dir (or .ci/install-deps)"
{ [ -n "$chromium" ] && [[ "$chromium" != *NOTFOUND ]] && [ -x "$chromium" ]; } ||
  fail "Chromium was not found; install Debian's chromium (.ci/install-deps) and re-run cmake"

rm -rf "$out"
mkdir -p "$out"
"$shadelab" report sphere-gallery "$scenes/perspective-receding.gltf" "$scenes/term-specular-high.gltf" -o "$out/report" \
  --size 96x96 --tessellations 8,16 --reference-spp 4 --sweep-spp 1 --quiet ||
  fail "shadelab report did not write the report"
"$node" "$here/report_browser.mjs" "$out/report" "$node_dir" "$chromium" || fail "the report does not work in Chromium"

# The same check on a broken copy: the wipe never clips, the readout shows wrong values.
mkdir -p "$out/broken"
cp -r "$out/report/index.html" "$out/report/sphere-8" "$out/report/sphere-8.html" "$out/report/"*.svg "$out/broken/"
sed -i "s/sel('ib').style.clipPath = /sel('ib').style.unused = /; s/sel('readout').textContent = t;/sel('readout').textContent = t.replace(\/\\\\d\/g, '9');/" \
  "$out/broken/sphere-8.html"
cmp -s "$out/report/sphere-8.html" "$out/broken/sphere-8.html" && fail "could not break the copy (page script changed?)"
"$node" "$here/report_browser.mjs" "$out/broken" "$node_dir" "$chromium" > "$out/broken.log" 2>&1
rc=$?
[ "$rc" -eq 1 ] || { cat "$out/broken.log"; fail "a page with a broken wipe and readout was not rejected (exit $rc, want 1)"; }
grep -q "FAIL sphere-8.html: wipe [0-9]*%: left of the line" "$out/broken.log" && grep -q "FAIL sphere-8.html: zoom 1: the readout" "$out/broken.log" ||
  { cat "$out/broken.log"; fail "the broken copy was rejected, but not for its wipe and readout"; }
echo "report_browser: the broken copy was rejected as it should be"
