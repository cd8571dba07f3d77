#!/bin/sh
# The replay in the libFuzzer tree (make sanitize, make fuzz): runs the target once on every
# file of the corpus folder and the crashes folder (libFuzzer runs a file given on its command
# line once, as -runs=0 does), as replay_main.cpp does in the other trees. The corpus must hold
# an input: a replay of nothing fails (exit 2).
#   replay_libfuzzer.sh TARGET CORPUS CRASHES
set -eu
target=$1 corpus=$2 crashes=$3
inputs=$(find "$corpus" "$crashes" -type f ! -name '.*' | LC_ALL=C sort)
if [ -z "$(find "$corpus" -type f ! -name '.*' | head -n 1)" ]; then
  echo "replay: error: the corpus $corpus holds no input; restore it (git checkout -- $corpus)" >&2
  exit 2
fi
# The names hold no blanks (tests/fuzz/README.md): split on newlines.
# shellcheck disable=SC2086
exec "$target" $inputs
