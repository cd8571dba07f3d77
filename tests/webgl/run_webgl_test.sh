#!/usr/bin/env bash
# CTest verify_webgl_swiftshader: every gallery scene (scenes/*.gltf) and every oracle scene
# (tests/oracle/oracle_scenes.h), flat, Gouraud and Phong, drawn by SwiftShader through the WebGL
# 2 page, must verify with zero violating pixels (tests/webgl/README.md).
# Usage: run_webgl_test.sh SHADELAB DRAWLIST NODE NODE_DIR CHROMIUM OUT_DIR SCENES_DIR WITH_ORACLE
# Everything it makes stays in OUT_DIR: scenes/ (the oracle scenes as files), lists/ (draw
# lists), images/ (SwiftShader's PNGs), verify/ (verify's JSON), heatmaps/ (failing images),
# diagnostics/ (shadelab's own renders of failing cases), cases.json, verdicts.txt,
# probe_rules.txt (how SwiftShader rasterizes: probe_rules.mjs).
set -uo pipefail
shadelab="$1"; drawlist="$2"; node="$3"; node_dir="$4"; chromium="$5"; out="$6"; scenes="$7"; with_oracle="$8"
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
mkdir -p "$out"/{scenes,lists,images,verify,heatmaps,diagnostics}
t_start=$(date +%s.%N)
elapsed() { echo "$(date +%s.%N) $1" | awk '{printf "%.1f", $1 - $2}'; }

# The cases: scene k, method m (0 flat, 1 Gouraud, 2 Phong) is drawn at size (3k + m) mod 7 of
# the list below, so every method meets every size and the scenes' order fixes the assignment.
sizes=(64x64 97x61 128x128 200x150 256x256 511x384 512x512)
methods=(flat gouraud phong)
names=(); files=(); oracle=()
for f in "$scenes"/*.gltf; do
  names+=("$(basename "$f" .gltf)"); files+=("$f"); oracle+=(0)
done
[ "${#names[@]}" -ge 30 ] || fail "only ${#names[@]} gallery scenes in $scenes"
if [ "$with_oracle" = 1 ]; then
  mapfile -t oracle_names < <("$drawlist" --list-oracle) || fail "shadelab-webgl-drawlist --list-oracle failed"
  [ "${#oracle_names[@]}" -ge 6 ] || fail "only ${#oracle_names[@]} oracle scenes"
  for n in "${oracle_names[@]}"; do
    names+=("oracle-$n"); files+=("$out/scenes/$n.gltf"); oracle+=(1)
  done
else
  echo "note: built with SHADELAB_BUILD_ORACLE=OFF: the oracle scenes are not drawn"
fi

# The draw lists (one per scene and size), two at a time.
jobs=()
cases="["
for k in "${!names[@]}"; do
  for m in 0 1 2; do
    size=${sizes[$(( (3 * k + m) % 7 ))]}
    id="${names[$k]}-${size}-${methods[$m]}"
    list="$out/lists/${names[$k]}-$size.json"
    if [ "${oracle[$k]}" = 1 ]; then
      jobs+=("--oracle ${names[$k]#oracle-} --write-scene $out/scenes/${names[$k]#oracle-}-$size.gltf --size $size -o $list")
      file="$out/scenes/${names[$k]#oracle-}-$size.gltf"
    else
      jobs+=("${files[$k]} --size $size -o $list")
      file="${files[$k]}"
    fi
    [ "$cases" = "[" ] || cases+=","
    cases+="{\"id\":\"$id\",\"scene\":\"$file\",\"name\":\"${names[$k]}\",\"size\":\"$size\",\"method\":\"${methods[$m]}\","
    cases+="\"drawList\":\"$list\",\"output\":\"$out/images/$id.png\"}"
  done
done
# The fill-rule scene is also drawn at 256x256, the one size at which its squares' edges run
# exactly through pixel centres (tests/oracle/oracle_scenes.cpp), with every method.
if [ "$with_oracle" = 1 ]; then
  for m in 0 1 2; do
    n=fill_rule_pixel_centre_edges; size=256x256; id="oracle-$n-$size-${methods[$m]}"
    jobs+=("--oracle $n --write-scene $out/scenes/$n-$size.gltf --size $size -o $out/lists/oracle-$n-$size.json")
    cases+=",{\"id\":\"$id\",\"scene\":\"$out/scenes/$n-$size.gltf\",\"name\":\"oracle-$n\",\"size\":\"$size\","
    cases+="\"method\":\"${methods[$m]}\",\"drawList\":\"$out/lists/oracle-$n-$size.json\",\"output\":\"$out/images/$id.png\"}"
  done
fi
cases+="]"
echo "{\"cases\": $cases}" > "$out/cases.json"
printf '%s\n' "${jobs[@]}" | sort -u > "$out/drawlist_jobs.txt"
# shellcheck disable=SC2086
xargs -P 2 -L 1 "$drawlist" < "$out/drawlist_jobs.txt" 2> "$out/drawlist.log" ||
  { cat "$out/drawlist.log"; fail "shadelab-webgl-drawlist could not write every draw list"; }
echo "draw lists: $(wc -l < "$out/drawlist_jobs.txt") in $(elapsed "$t_start") s"

# SwiftShader draws every case in one browser session.
t_draw=$(date +%s.%N)
"$node" "$here/run_webgl.mjs" "$out/cases.json" "$node_dir" "$chromium" > "$out/draw.log" 2>&1
rc=$?
cat "$out/draw.log"
[ "$rc" -eq 0 ] || fail "the WebGL page did not draw every case (exit $rc)"
echo "SwiftShader drew $(grep -c '^drew ' "$out/draw.log") images in $(elapsed "$t_draw") s"

# verify every image, two at a time; then the verdicts, and diagnostics of the failing ones.
t_verify=$(date +%s.%N)
"$node" -e '
  const cs = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).cases;
  for (const c of cs) console.log([c.scene, c.output, c.method, c.id].join("\t"));' "$out/cases.json" > "$out/verify_jobs.tsv"
while IFS=$'\t' read -r scene image method id; do
  printf '%s\0' "$scene" "$image" --method "$method" --threads 1 -q --json "$out/verify/$id.json" \
    --heatmap "$out/heatmaps/$id.png"
done < "$out/verify_jobs.tsv" | xargs -0 -P 2 -n 11 "$shadelab" verify 2> "$out/verify.log"
echo "verify: $(wc -l < "$out/verify_jobs.tsv") images in $(elapsed "$t_verify") s"

t_report=$(date +%s.%N)
"$node" "$here/report_webgl.mjs" "$out" "$shadelab" "$node_dir" | tee "$out/verdicts.txt"
rc=${PIPESTATUS[0]}
echo "report and diagnostics in $(elapsed "$t_report") s"

# How SwiftShader snaps, owns edges, shares edges and clips (diagnostics, not the verdict).
t_probe=$(date +%s.%N)
"$node" "$here/probe_rules.mjs" "$node_dir" "$chromium" | tee "$out/probe_rules.txt"
echo "probe_rules: exit ${PIPESTATUS[0]} (1: SwiftShader broke a GL rule, see above) in $(elapsed "$t_probe") s; total $(elapsed "$t_start") s"
[ "$rc" -eq 0 ] || fail "verify refused SwiftShader images (see $out/verdicts.txt, $out/verify, $out/heatmaps)"
echo "verify_webgl_swiftshader: every SwiftShader image is conformant"
