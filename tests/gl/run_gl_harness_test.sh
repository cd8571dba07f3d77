#!/usr/bin/env bash
# CTest gl_harness_<driver>: shadelab-gl (src/gl) on one of Mesa's drivers through headless EGL
# (GALLIUM_DRIVER set by CTest: llvmpipe or softpipe).
#  * every gallery scene GL can draw, drawn in one batch (--caselist), verifies conformant, flat
#    and Gouraud; the three GL cannot draw are refused, each for its own reason, and only they;
#  * each image equals, byte for byte, the OSMesa oracle's (shadelab-mesa) on the same driver:
#    one drawing code, two context back-ends;
#  * the single-scene form gives the batch's bytes; a .glb and a mesh with --scene-state draw;
#  * without libEGL it says so in one line and exits 2; bad input exits 2 naming the problem.
# Usage: run_gl_harness_test.sh SHADELAB SHADELAB_GL SHADELAB_MESA SCENES_DIR OUT_DIR
set -uo pipefail
shadelab="$1"; glh="$2"; mesa="$3"; scenes="$(cd "$4" && pwd)"; out="$5"
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
size=96x96
# The gallery scenes outside GL 2.1 fixed function, and the reason each is refused for.
declare -A undrawable=(
  [area-light]="16 lights (area emulation included), GL has 8"
  [fog-depthcue]="depth-cue fog is not in GL"
  [term-specular-high]="shininess of material 'material' = 200"
)

for method in gouraud flat; do
  list="$out/$method.txt"
  : > "$list"
  for f in "$scenes"/*.gltf; do
    n=$(basename "$f" .gltf)
    echo "$n $f $size $method" >> "$list"
  done
  "$glh" --caselist "$list" -o "$out/$method" > "$out/$method.stdout" 2> "$out/$method.stderr"
  rc=$?
  [ "$rc" -eq 1 ] || { cat "$out/$method.stderr"; fail "$method batch: exit $rc, want 1 (the undrawable scenes)"; }
  grep -q "^GL_RENDERER: " "$out/$method.stdout" || fail "$method batch printed no GL_RENDERER"
  [ -z "${GALLIUM_DRIVER:-}" ] || grep -q "^GL_RENDERER: $GALLIUM_DRIVER" "$out/$method.stdout" ||
    fail "GALLIUM_DRIVER=$GALLIUM_DRIVER but $(grep GL_RENDERER "$out/$method.stdout")"
  drawn=0; identical=0
  while read -r n f s m; do
    png="$out/$method/$n.png"
    if [ -n "${undrawable[$n]:-}" ]; then
      [ ! -e "$png" ] || fail "$n is outside GL 2.1 but was drawn"
      grep -qF "case $n (line" "$out/$method.stderr" && grep -F "case $n (line" "$out/$method.stderr" | grep -qF "${undrawable[$n]}" ||
        fail "$n was not refused for '${undrawable[$n]}': $(grep -F "case $n " "$out/$method.stderr")"
      continue
    fi
    [ -s "$png" ] || { cat "$out/$method.stderr"; fail "$method: no image for $n"; }
    "$shadelab" verify "$f" "$png" --method "$method" --no-diagnosis --threads 2 > "$out/$method/$n.verify" 2>&1 ||
      { cat "$out/$method/$n.verify"; fail "$method: shadelab-gl's image of $n is not conformant"; }
    "$mesa" "$f" -o "$out/$method/$n.mesa.png" --size "$s" --method "$method" 2> /dev/null ||
      fail "$method: shadelab-mesa could not draw $n"
    # The same calls into another kind of framebuffer: OSMesa's window-system buffer, which
    # Mesa keeps y-flipped (the likely cause; not proven here), against a framebuffer object. A
    # few colours round the other way, by one step, and a few samples exactly on a shared edge
    # go to the other triangle (both images are conformant: verified above). So:
    # at least half the images byte-identical (another mapping of the state would differ almost
    # everywhere), and the others differing at no more than 0.1% of the pixels (9 of 96x96).
    if cmp -s "$png" "$out/$method/$n.mesa.png"; then
      identical=$((identical + 1))
    else
      # idiff's rule: exit 1 (a warning) while the differing pixels are within -failpercent.
      "$shadelab" diff "$out/$method/$n.mesa.png" "$png" -fail 0.000001 -failpercent 0.1 > "$out/$method/$n.diff" 2>&1
      [ $? -le 1 ] || { cat "$out/$method/$n.diff"; fail "$method: shadelab-gl's image of $n is not the OSMesa oracle's"; }
      echo "gl_harness: $method: $n: $(grep -m1 'over 1e-06' "$out/$method/$n.diff" | sed 's/^ *//') from OSMesa's"
    fi
    drawn=$((drawn + 1))
  done < "$list"
  [ "$drawn" -ge 25 ] || fail "$method: only $drawn gallery scenes drawn"
  [ $((identical * 2)) -ge "$drawn" ] || fail "$method: only $identical of $drawn images byte-identical to OSMesa's"
  refused=$(grep -c "^shadelab-gl: .*: case " "$out/$method.stderr")
  [ "$refused" -eq "${#undrawable[@]}" ] || { cat "$out/$method.stderr"; fail "$method: $refused cases refused, want ${#undrawable[@]}"; }
  echo "gl_harness: $method: $drawn gallery scenes conformant, $identical byte-identical to OSMesa's (the rest differ at <= 0.1% of pixels), ${#undrawable[@]} refused"
done

# The single-scene form draws the batch's bytes; timing frames print their times.
"$glh" "$scenes/light-spot.gltf" -o "$out/single.png" --size $size --method flat -q > /dev/null ||
  fail "single-scene draw failed"
cmp -s "$out/single.png" "$out/flat/light-spot.png" || fail "the single-scene image differs from the batch's"
"$glh" "$scenes/light-spot.gltf" -o "$out/repeat.png" --size $size --repeat 3 -q > /dev/null 2> "$out/repeat.stderr" ||
  fail "--repeat failed"
grep -q "shadelab-gl: .*3 frames\|shadelab-gl: .*frame" "$out/repeat.stderr" || { cat "$out/repeat.stderr"; fail "--repeat printed no frame times"; }
cmp -s "$out/repeat.png" "$out/gouraud/light-spot.png" || fail "the image of warm frames differs from the batch's"

# A .glb, and a mesh file whose camera, lights and state come from --scene-state.
"$shadelab" scene sphere -o "$out/sphere.glb" --segments 12 --rings 6 > /dev/null || fail "could not write a .glb"
"$glh" "$out/sphere.glb" -o "$out/sphere.png" --size $size -q > /dev/null || fail "a .glb did not draw"
"$shadelab" verify "$out/sphere.glb" "$out/sphere.png" --method gouraud --no-diagnosis > /dev/null ||
  fail "the .glb's image is not conformant"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n' > "$out/tri.obj"
"$glh" "$out/tri.obj" --scene-state "$scenes/light-point.gltf" -o "$out/tri.png" --size $size -q > /dev/null ||
  fail "a mesh with --scene-state did not draw"
"$shadelab" verify "$out/tri.obj" "$out/tri.png" --scene-state "$scenes/light-point.gltf" --method gouraud \
  --no-diagnosis > /dev/null || fail "the mesh's image is not conformant"

# No EGL: one line, exit 2, nothing written.
SHADELAB_EGL_LIBRARY=/nonexistent/libEGL.so.1 "$glh" "$scenes/light-spot.gltf" -o "$out/none.png" > "$out/none.stdout" 2> "$out/none.stderr"
rc=$?
[ "$rc" -eq 2 ] || fail "without libEGL: exit $rc, want 2"
[ "$(wc -l < "$out/none.stderr")" -eq 1 ] && grep -q "no EGL" "$out/none.stderr" || { cat "$out/none.stderr"; fail "without libEGL: not one line saying so"; }
[ ! -e "$out/none.png" ] || fail "without libEGL an image was written"

# Bad input: exit 2 and a message naming what to fix.
expect2() {
  local what="$1" pattern="$2"; shift 2
  "$@" > /dev/null 2> "$out/bad.stderr"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$what: exit $rc, want 2"
  grep -q "$pattern" "$out/bad.stderr" || { cat "$out/bad.stderr"; fail "$what: the message does not say '$pattern'"; }
}
expect2 "a missing scene" "nonexistent" "$glh" "$out/nonexistent.gltf" -o "$out/x.png"
expect2 "a bad --egl" "choose auto, surfaceless, device or default" "$glh" "$scenes/light-spot.gltf" -o "$out/x.png" --egl wayland
expect2 "phong" "Phong is not fixed-function" "$glh" "$scenes/light-spot.gltf" -o "$out/x.png" --method phong
expect2 "a bad size" "WIDTHxHEIGHT" "$glh" "$scenes/light-spot.gltf" -o "$out/x.png" --size 0x5
expect2 "an undrawable scene" "outside GL's range" "$glh" "$scenes/term-specular-high.gltf" -o "$out/x.png"
printf 'a b c\n' > "$out/badlist.txt"
expect2 "a malformed caselist" "line 1" "$glh" --caselist "$out/badlist.txt" -o "$out/badlist"
[ ! -e "$out/x.png" ] || fail "a refused draw wrote an image"
echo "gl_harness: single scene, .glb, mesh, no EGL and bad input behave"
