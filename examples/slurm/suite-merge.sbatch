#!/usr/bin/env bash
# Joins the shards of a suite-shard.sbatch array into one set of results, as if one
# `shadelab suite run` had run every case (docs/SUITE.md).
#
#   sbatch --dependency=afterany:ARRAY_JOB_ID suite-merge.sbatch RESULTS_ROOT [SHARDS]
#
# afterany, not afterok: a shard whose cases fail exits non-zero, and those failures are the
# results wanted. A shard that wrote nothing (killed, out of time, a bad node) is refused here
# instead, by name, so a partial merge never passes for the whole suite.
#
# Arguments, or the environment when an argument is absent:
#   RESULTS_ROOT  SUITE_RESULTS_ROOT  the folder holding shard-ID/ for every array task
#   SHARDS        SUITE_SHARDS        how many shard-* folders there must be (recommended: it
#                                     catches a missing task and a stale folder of an old run)
#   SHADELAB      the executable (default: `shadelab` on PATH)
# It writes RESULTS_ROOT/all (results.csv, failures.csv, junit.xml).
#SBATCH --job-name=shadelab-suite-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%j.out
set -euo pipefail

root="${1:-${SUITE_RESULTS_ROOT:-}}"
shards="${2:-${SUITE_SHARDS:-}}"
shadelab="${SHADELAB:-shadelab}"
fail() { echo "suite-merge: $*" >&2; exit 2; }

[ -n "$root" ] || fail "usage: sbatch suite-merge.sbatch RESULTS_ROOT [SHARDS] (or set SUITE_RESULTS_ROOT)"
[ -d "$root" ] || fail "$root is not a folder"
# shard-ID in numeric order of ID (shard-10 after shard-9).
mapfile -t dirs < <(find "$root" -mindepth 1 -maxdepth 1 -type d -name 'shard-*' | sort -V)
[ "${#dirs[@]}" -gt 0 ] || fail "no shard-* folders in $root: did the array run?"
if [ -n "$shards" ] && [ "${#dirs[@]}" -ne "$shards" ]; then
  fail "$root has ${#dirs[@]} shard folders, not $shards: a task did not start, or the folder holds an older run"
fi
for d in "${dirs[@]}"; do
  [ -f "$d/results.csv" ] ||
    fail "$d has no results.csv: that task did not finish (see its slurm-*.out; re-run it with scontrol requeue)"
done
echo "suite-merge: joining ${#dirs[@]} shards of $root -> $root/all"
exec "$shadelab" suite merge "${dirs[@]}" -o "$root/all"
