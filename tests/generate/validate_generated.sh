#!/usr/bin/env bash
# CTest generate_khronos_validator: writes every kind of `shadelab scene` with default and
# non-default options, and runs the Khronos glTF validator on all of them. Also checks that
# the validator step can fail at all, on a hand-written file with a wrong POSITION max.
# Usage: validate_generated.sh SHADELAB NODE NODE_DIR OUT_DIR DATA_DIR
set -uo pipefail
shadelab="$1"; node="$2"; node_dir="$3"; out="$4"; data="$5"

if [ -z "$node" ] || [[ "$node" == *NOTFOUND ]] || ! command -v "$node" >/dev/null 2>&1; then
  echo "FAIL: node (Node.js) was not found; install it (.ci/install-deps) and re-run cmake" >&2
  exit 1
fi
if [ ! -d "$node_dir/node_modules/gltf-validator" ]; then
  echo "FAIL: the gltf-validator package is missing; run 'npm install' in $node_dir (or .ci/install-deps)" >&2
  exit 1
fi

rm -rf "$out"
mkdir -p "$out"
status=0
gen() {  # gen NAME KIND ARGS...   (NAME may end in .glb; else .gltf is added)
  local name="$1"; shift
  [[ "$name" == *.glb ]] || name="$name.gltf"
  if ! "$shadelab" scene "$@" -o "$out/$name" >/dev/null; then
    echo "FAIL: shadelab scene $* did not write $name" >&2
    status=1
  fi
}
gen sphere sphere
gen sphere_coarse sphere --segments 5 --rings 3 --radius 2 --ortho 2.5,2.5 --light "spot:0,0,4:0,0,-1:30:4" --light point:2,2,2 --light-attenuation 1,0.1,0.01
gen grid grid
gen grid_from_above grid --normal 0,1,0 --camera-pos 0,5,0 --light "spot:0,2,0:0,-1,0:90:0" --light "spot:1,2,0:0,-1,0:0:1"
gen grid_tilted grid --cells 3x5 --size 4,2 --normal 1,1,1 --rotate 10,20,30 --double-sided --back-diffuse 0,0,1 --two-side
gen polygon polygon
gen polygon_values polygon --vertices "-1,-1;1,-1;1,1;-1,1" --values 1,0,1,0 --rotate 15 --no-lighting
gen polygon_hexagon polygon --sides 6 --fog linear:1:10 --fog-color 0.5,0.5,0.5 --fog-distance radial
gen tvertex tvertex
gen tvertex_values tvertex --t-position 0.3 --t-value 1 --base-value 0.2 --light none --emission 0.2,0.2,0.2
gen strip strip
gen strip_deep strip --quads 3 --quad-size 1 --depth 1 --light directional:-1,0,-1 --specular-model phong --local-viewer
gen receding receding
gen receding_checker receding --cells 8x80 --size 4,80 --pattern checker --pattern-values 0.2,0.8 --zfar 200 --provoking first --color-material diffuse
gen receding_plain receding --pattern none --light point:0,1,-5 --fog depthcue:1:30:1:0.2 --background 0.2,0.3,0.4 --global-ambient 0,0,0
gen cylinder cylinder
gen cylinder_fine cylinder --segments 64 --rings 8 --radius 0.5 --height 3 --rotate 30,0,15 --double-sided
gen torus torus
gen torus_moved torus --major 2 --minor 0.5 --segments 7 --rings 3 --translate 1,2,3 --rotate 60 --scale 0.5,1,2
gen bilinear bilinear
gen bilinear_single bilinear --corners "0,0,0;2,0,0;2,1,1;0,1,0" --cells 1x1 --area-light 1,0.5,3:0.5,0.5
gen subdivision subdivision
gen subdivision_scaled subdivision --size 1 --scale -1,1,1 --area-light 0,3,0:1,2:2,3 --light point:1,1,1
gen sphere_transformed sphere --translate 0,1,0 --rotate 10,20,30 --scale 0.5 --no-normalize
gen polygon_area polygon --rotate 45 --area-light 0,0,1.5:1,1:4,4 --area-light 1,1,1:0.2,0.2
gen strip_glb.glb strip --scale 2 --translate -1,0,0
gen torus_glb.glb torus --rotate 90,0,0
gen tvertex_glb.glb tvertex --t-value 1
# scene wrap: users' meshes (tests/data/meshes) with and without normals and colours.
meshes="$(cd "$(dirname "${BASH_SOURCE[0]}")/../data/meshes" && pwd)"
gen wrap_obj wrap "$meshes/quad_normals.obj" --light point:0,1,2 --rotate 30 --scale 2
gen wrap_ply_colors.glb wrap "$meshes/colors_binary.ply" --fog exp:0.3 --area-light 0,0,2:1,1
gen wrap_stl wrap "$meshes/tri_binary.stl" --double-sided --two-side
gen wrap_two_objects wrap "$meshes/two_objects.obj" --external-buffer

files=("$out"/*.gltf "$out"/*.glb)
echo "validating ${#files[@]} generated files"
if ! "$node" "$node_dir/validate_gltf.mjs" "${files[@]}"; then
  echo "FAIL: the Khronos validator found errors in generated scenes" >&2
  status=1
fi
# The check must be able to fail: a known-bad file must be refused.
if "$node" "$node_dir/validate_gltf.mjs" "$data/bad_position_max.gltf" >/dev/null 2>&1; then
  echo "FAIL: the validator accepted data/bad_position_max.gltf, whose POSITION max is wrong" >&2
  status=1
fi
exit $status
