#!/usr/bin/env bash
# CTest suite_corpus_khronos_validator: writes the corpus with the built shadelab and runs the
# Khronos glTF validator on every case's scene (strips, fans, polygons and all); no file may
# have an error. (That the validator step can fail is checked by generate_khronos_validator.)
# Usage: validate_corpus.sh SHADELAB NODE NODE_DIR OUT_DIR
set -uo pipefail
shadelab="$1"; node="$2"; node_dir="$3"; out="$4"

if [ -z "$node" ] || [[ "$node" == *NOTFOUND ]] || ! command -v "$node" >/dev/null 2>&1; then
  echo "FAIL: node (Node.js) was not found; install it (.ci/install-deps) and re-run cmake" >&2
  exit 1
fi
if [ ! -d "$node_dir/node_modules/gltf-validator" ]; then
  echo "FAIL: the gltf-validator package is missing; run 'npm install' in $node_dir (or .ci/install-deps)" >&2
  exit 1
fi
rm -rf "$out"
if ! "$shadelab" suite generate -o "$out"; then
  echo "FAIL: shadelab suite generate -o $out failed" >&2
  exit 1
fi
files=("$out"/cases/*.gltf)
echo "validating ${#files[@]} corpus scenes"
if ! "$node" "$node_dir/validate_gltf.mjs" "${files[@]}" > "$out/validator.txt"; then
  grep -v " 0 errors" "$out/validator.txt" >&2
  echo "FAIL: the Khronos validator found errors in the corpus ($out/validator.txt)" >&2
  exit 1
fi
exit 0
