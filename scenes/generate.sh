#!/usr/bin/env bash
# Regenerates every gallery scene in this folder with the built shadelab:
#
#   scenes/generate.sh [path/to/shadelab]      (default: build/src/cli/shadelab)
#
# One small glTF per classic topic of local shading (scenes/README.md says which shows what).
# Every scene is written by `shadelab scene` alone; nothing else is needed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bin="${1:-$here/../build/src/cli/shadelab}"
[ -x "$bin" ] || { echo "generate.sh: no shadelab at $bin; build it or pass its path" >&2; exit 2; }
cd "$here"
s() { local out="$1"; shift; "$bin" scene "$@" -o "$out.gltf" >/dev/null; echo "$out.gltf"; }

# Polygonal silhouettes: the same sphere at several tessellations.
for n in 6 12 24 48; do s "silhouette-sphere-$n" sphere --segments "$n" --rings $((n / 2)); done
# Perspective distortion: a receding striped floor (screen-space vs perspective interpolation).
s perspective-receding receding --pattern stripes
# Orientation dependence: a quad with values 1,0,1,0 at two rotations (the split diagonal moves).
s orientation-quad-0 polygon --sides 4 --values 1,0,1,0 --no-lighting
s orientation-quad-45 polygon --sides 4 --values 1,0,1,0 --rotate 45 --no-lighting
# T-vertices: a T vertex whose value the neighbour cannot see.
s tvertex-patch tvertex --t-value 1 --base-value 0 --no-lighting
s tvertex-patch-lit tvertex
# Meaningless vertex normals: a corrugated strip whose vertex normals all point +Z.
s strip-normals strip --light directional:-1,0,-1
# The terms of the model one at a time, and specular at low and high shininess.
s term-ambient sphere --light-ambient 1,1,1 --light-diffuse 0,0,0 --light-specular 0,0,0 --global-ambient 0,0,0
s term-diffuse sphere --specular 0,0,0 --ambient 0,0,0 --global-ambient 0,0,0
s term-specular-low sphere --diffuse 0,0,0 --ambient 0,0,0 --global-ambient 0,0,0 --shininess 5
s term-specular-high sphere --diffuse 0,0,0 --ambient 0,0,0 --global-ambient 0,0,0 --shininess 200
# Light types; Warn spot with an exponent series.
s light-directional grid --cells 16x16 --light directional:0,0,-1
s light-point grid --cells 16x16 --light point:0,0,1
s light-spot grid --cells 16x16 --light spot:0,0,1.5:0,0,-1:30:0
for e in 1 8 32 128; do s "light-warn-$e" grid --cells 16x16 --light spot:0,0,1.5:0,0,-1:60:"$e"; done
# Attenuation with distance: constant, linear, quadratic terms.
s attenuation-constant grid --cells 16x16 --light point:0,0,1 --light-attenuation 2,0,0
s attenuation-linear grid --cells 16x16 --light point:0,0,1 --light-attenuation 0,1,0
s attenuation-quadratic grid --cells 16x16 --light point:0,0,1 --light-attenuation 0,0,1
# Atmospheric attenuation: fog and depth cue on the receding floor.
s fog-linear receding --pattern none --fog linear:2:30 --fog-color 0.5,0.5,0.6 --background 0.5,0.5,0.6
s fog-exp receding --pattern none --fog exp:0.08 --fog-color 0.5,0.5,0.6 --background 0.5,0.5,0.6
s fog-depthcue receding --pattern none --fog depthcue:2:30:1:0.1
# OpenGL API: two-sided lighting (a plane seen from its back), local against infinite viewer.
s two-side-on grid --rotate 0,180,0 --double-sided --two-side --back-diffuse 0.2,0.8,0.2
s two-side-off grid --rotate 0,180,0 --double-sided --back-diffuse 0.2,0.8,0.2
s viewer-infinite grid --cells 16x16 --shininess 64
s viewer-local grid --cells 16x16 --shininess 64 --local-viewer
# glColor / glColorMaterial / glShadeModel: vertex colours lit through colour material, and unlit.
s color-material polygon --sides 6 --values 1,0.2,1,0.2,1,0.2 --color-material ambient_and_diffuse
s unlit-vertex-colours polygon --sides 6 --values 1,0,0.5,1,0,0.5 --no-lighting

# Area light against its emulation: a 1 x 1 rectangle 1.5 above the plane, 4 x 4 point lights.
s area-light grid --cells 16x16 --area-light 0,0,1.5:1,1:4,4
# A scaled object with and without GL_NORMALIZE: the sphere's node scaled by 0.5, seen from where
# the unscaled sphere's default camera stands (so the two differ only in the normals' length).
s scaled-normalize sphere --scale 0.5 --camera-pos 0,0,2.8744385227280285
s scaled-no-normalize sphere --scale 0.5 --camera-pos 0,0,2.8744385227280285 --no-normalize
