#!/usr/bin/env bash
# CTest suite_mistakes: the generated corpus through shadelab's own rasterizer, clean and with
# each catalogue mistake its switches can draw. Clean, flat and Gouraud, every case passes (the
# clean baseline is empty). Each mistake is a regression against that baseline (exit 2), and
# every failing case is diagnosed as that mistake or, where it barely shows, "not enough
# evidence": never as another mistake. The freedoms GL 2.1 grants (the other edge owner, a
# polygon as its fan) stay Pass: they are not mistakes.
# Usage: run_mistakes_test.sh SHADELAB OUT_DIR
set -uo pipefail
shadelab="$1"; out="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
"$shadelab" suite generate -o "$out/corpus" > /dev/null || fail "suite generate failed"
# The Gouraud cases only, for the mistakes that draw another shading than the case asks.
{ grep '^#' "$out/corpus/caselist.txt"; grep -v '^#' "$out/corpus/caselist.txt" | awk '$4 == "gouraud"'; } \
  > "$out/corpus/gouraud.txt"

for method in gouraud flat; do
  "$shadelab" suite run "$out/corpus/caselist.txt" -o "$out/clean-$method" --renderer "shadelab:$method" -q ||
    fail "clean shadelab:$method: not every case passes"
done
grep -q ',' <(grep -v '^case,status' "$out/clean-gouraud/failures.csv") && fail "the clean baseline is not empty"
baseline="$out/clean-gouraud/failures.csv"

# mistake NAME CASELIST RENDERER DIAGNOSIS MIN_NAMED
mistake() {
  local name="$1" list="$2" renderer="$3" diagnosis="$4" min="$5"
  "$shadelab" suite run "$list" -o "$out/$name" --renderer "$renderer" --baseline "$baseline" -q
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, want 2 (a regression)"
  local named other
  named=$(awk -F, -v d="$diagnosis" 'NR > 1 && $2 == "Fail" && $4 == d' "$out/$name/results.csv" | wc -l)
  other=$(awk -F, -v d="$diagnosis" 'NR > 1 && $2 != "Pass" && $4 != d && $4 != "not-enough-evidence"' \
    "$out/$name/results.csv")
  [ -z "$other" ] || fail "$name: cases diagnosed as something else: $(echo "$other" | head -3)"
  [ "$named" -ge "$min" ] || fail "$name: only $named cases diagnosed $diagnosis, want >= $min"
  grep -q "<failure type=\"Fail\"" "$out/$name/junit.xml" || fail "$name: junit.xml holds no failure"
  echo "suite_mistakes: $name: $named cases diagnosed $diagnosis, $(grep -c ',Pass,' "$out/$name/results.csv") pass"
}
mistake interp-screen "$out/corpus/caselist.txt" "shadelab:gouraud --interp screen" screen-space-interpolation 60
mistake phong "$out/corpus/gouraud.txt" \
  "$shadelab render {scene} -o {out} --size {width}x{height} --method phong" per-fragment-lighting 60
mistake flat-for-smooth "$out/corpus/gouraud.txt" \
  "$shadelab render {scene} -o {out} --size {width}x{height} --method flat" flat-vs-smooth 60
mistake fog-factor "$out/corpus/caselist.txt" "shadelab:gouraud --fog-interpolation factor" fog-factor 1

for freedom in "--edge-ownership right-top" "--polygons triangulate"; do
  "$shadelab" suite run "$out/corpus/caselist.txt" -o "$out/freedom" --renderer "shadelab:gouraud $freedom" \
    --baseline "$baseline" -q || fail "shadelab:gouraud $freedom is a freedom of GL 2.1, yet cases fail"
  rm -rf "$out/freedom"
done
echo "suite_mistakes: the clean corpus passes; each mistake is a regression named by the diagnosis"
