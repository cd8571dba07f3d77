#!/usr/bin/env bash
# A renderer that misbehaves on purpose, for the suite runner's tests (runner_cli_test.cpp).
#
#   fake_renderer.sh SCENE OUT WIDTH HEIGHT METHOD                    (a command template)
#   fake_renderer.sh SCENE -o OUT --size WxH --method METHOD          (shadelab-gl, one case)
#   fake_renderer.sh --caselist LIST -o DIR                           (shadelab-gl, a batch)
#
# What it does is chosen by the case's name (OUT's file name up to its first dot):
#   pass, slow (after half a second)  draws the scene with shadelab's rasterizer: a legal image
#   fail      draws it with screen-space interpolation (a catalogue mistake)
#   flake     fails the first time it is called for OUT's name, passes afterwards
#   crash     writes to stderr and kills itself with SIGSEGV (in a batch too)
#   exit      writes to stderr and exits 3
#   hang      never ends (its shell's pid in FAKE_STATE/NAME.pid)
#   small     draws the image at half the size asked for
#   garbage   writes bytes that are no image
#   noimage   exits 0 without writing anything
# The environment gives FAKE_SHADELAB (the shadelab binary) and FAKE_STATE (a folder: the
# flake counters, and calls.log, one line per case drawn: "NAME single|batch").
set -u
shadelab="${FAKE_SHADELAB:?}"
state="${FAKE_STATE:?}"

draw() {  # draw NAME SCENE OUT W H METHOD MODE
  local name="$1" scene="$2" out="$3" w="$4" h="$5" method="$6" mode="$7"
  echo "$name $mode" >> "$state/calls.log"
  local kind="${name%%.*}"
  case "$kind" in
    pass) exec_render "$scene" "$out" "${w}x${h}" "$method" ;;
    slow) sleep 0.5; exec_render "$scene" "$out" "${w}x${h}" "$method" ;;
    fail) exec_render "$scene" "$out" "${w}x${h}" "$method" --interp screen ;;
    flake)
      if [ -e "$state/$name.flaked" ]; then
        exec_render "$scene" "$out" "${w}x${h}" "$method"
      else
        touch "$state/$name.flaked"
        exec_render "$scene" "$out" "${w}x${h}" "$method" --interp screen
      fi ;;
    crash) echo "fake renderer: crashing on $name on purpose" >&2; kill -SEGV $$ ;;
    exit) echo "fake renderer: giving up on $name" >&2; exit 3 ;;
    hang) echo $$ > "$state/$name.pid"; sleep 300 ;;
    small) exec_render "$scene" "$out" "$((w / 2))x$((h / 2))" "$method" ;;
    garbage) printf 'this is not a PNG file\n' > "$out" ;;
    noimage) ;;
    *) echo "fake renderer: no behaviour for $name" >&2; exit 4 ;;
  esac
}

exec_render() {  # SCENE OUT SIZE METHOD [FLAGS...]
  local scene="$1" out="$2" size="$3" method="$4"
  shift 4
  "$shadelab" render "$scene" -o "$out" --size "$size" --method "$method" --threads 1 "$@" > /dev/null || exit 5
}

if [ "${1:-}" = "--caselist" ]; then
  list="$2" dir="$4"
  while read -r name scene size method; do
    case "$name" in ''|'#'*) continue ;; esac
    # As the caselist format says: a relative SCENE is relative to the list's folder.
    case "$scene" in /*) ;; *) scene="$(dirname "$list")/$scene" ;; esac
    draw "$name" "$scene" "$dir/$name.png" "${size%x*}" "${size#*x}" "$method" batch || exit $?
  done < "$list"
elif [ "${2:-}" = "-o" ]; then
  size="$5"
  out="$3"
  name="$(basename "$out")"; name="${name%.png}"
  draw "$name" "$1" "$out" "${size%x*}" "${size#*x}" "$7" single
else
  out="$2"
  name="$(basename "$out")"; name="${name%.png}"
  draw "$name" "$1" "$out" "$3" "$4" "$5" single
fi
