#!/usr/bin/env bash
# One task of a Slurm job array runs one shard of a conformance suite (docs/SUITE.md).
#
#   sbatch --array=0-3 suite-shard.sbatch CASELIST RESULTS_ROOT RENDERER
#
# An array of N tasks splits the cases into N shards, and the task with id ID runs the shard at
# position ID-MIN of the array: `shadelab suite run` reads SLURM_ARRAY_TASK_ID,
# SLURM_ARRAY_TASK_COUNT and SLURM_ARRAY_TASK_MIN itself, so this script passes no --shard and
# the array may count from 0 (0-3) or from 1 (1-4). Each task writes RESULTS_ROOT/shard-ID;
# suite-merge.sbatch joins them. submit.sh submits both.
#
# Arguments, or the environment when an argument is absent:
#   CASELIST      SUITE_CASELIST      the list `shadelab suite generate` wrote (DIR/caselist.txt)
#   RESULTS_ROOT  SUITE_RESULTS_ROOT  the folder of all shards' outputs (shared by every node)
#   RENDERER      SUITE_RENDERER      passed to `shadelab suite run --renderer`
#   SHADELAB      the executable (default: `shadelab` on PATH)
#   SUITE_JOBS    cases run at once in the task (default: the task's CPUs, SLURM_CPUS_PER_TASK)
#
# The array must be one unbroken range with step 1 (no `--array=0,2` or `0-7:2`): the shard
# number is the position in that range. Re-run one task with `scontrol requeue JOBID_ID`, which
# keeps the array's variables; a new `sbatch --array=2` would be an array of one task, a
# different sharding.
#SBATCH --job-name=shadelab-suite
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

caselist="${1:-${SUITE_CASELIST:-}}"
root="${2:-${SUITE_RESULTS_ROOT:-}}"
renderer="${3:-${SUITE_RENDERER:-}}"
shadelab="${SHADELAB:-shadelab}"
fail() { echo "suite-shard: $*" >&2; exit 2; }

[ -n "$caselist" ] && [ -n "$root" ] && [ -n "$renderer" ] ||
  fail "usage: sbatch --array=0-N suite-shard.sbatch CASELIST RESULTS_ROOT RENDERER (or set SUITE_CASELIST, SUITE_RESULTS_ROOT, SUITE_RENDERER)"
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] && [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ] ||
  fail "not an array task (SLURM_ARRAY_TASK_ID is not set): submit with sbatch --array=0-N"
# A gap or a step would make the ids no longer number the shards 1..COUNT.
span=$((${SLURM_ARRAY_TASK_MAX:-0} - ${SLURM_ARRAY_TASK_MIN:-0} + 1))
[ "${SLURM_ARRAY_TASK_STEP:-1}" -eq 1 ] && [ "$span" -eq "$SLURM_ARRAY_TASK_COUNT" ] ||
  fail "the array ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX} (step ${SLURM_ARRAY_TASK_STEP:-1}) has $SLURM_ARRAY_TASK_COUNT tasks; it must be one range with step 1"
[ -f "$caselist" ] || fail "the caselist $caselist does not exist (on $(hostname))"

out="$root/shard-$SLURM_ARRAY_TASK_ID"
jobs="${SUITE_JOBS:-${SLURM_CPUS_PER_TASK:-1}}"
echo "suite-shard: job ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} on $(hostname): array position $((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN)) of $SLURM_ARRAY_TASK_COUNT, $jobs at once -> $out"
# exec: the task's exit status is the run's (non-zero when cases fail; the merge runs anyway).
exec "$shadelab" suite run "$caselist" -o "$out" --renderer "$renderer" --jobs "$jobs"
