#!/usr/bin/env bash
# Submits a conformance suite to Slurm: a job array of SHARDS tasks (suite-shard.sbatch, one
# shard each) and a merge that starts when every task has ended (suite-merge.sbatch).
#
#   submit.sh CASELIST RESULTS_ROOT RENDERER [SHARDS]     (SHARDS: default 4)
#
# RESULTS_ROOT must be new or empty and visible at the same path on every node (a shared file
# system), as must CASELIST, its scenes and the shadelab executable. Afterwards:
#   RESULTS_ROOT/shard-ID/   one task's results (array ids 0..SHARDS-1)
#   RESULTS_ROOT/all/        the merged results: results.csv, failures.csv, junit.xml
#   RESULTS_ROOT/logs/       each job's output (shard-ID.out, merge.out)
# It prints the two job ids, `shards JOBID` and `merge JOBID`; follow them with
# `squeue -j JOBID` or `scontrol show job JOBID`.
#
# The environment it reads:
#   SHADELAB             the executable (default: `shadelab` on PATH); made absolute here
#   SUITE_CPUS_PER_TASK  CPUs per array task (default 1); each task runs that many cases at once
#                        unless SUITE_JOBS says otherwise
#   SBATCH_PARTITION, SBATCH_TIMELIMIT, SBATCH_ACCOUNT, ...  read by sbatch itself for both jobs
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
fail() { echo "submit.sh: $*" >&2; exit 2; }

[ $# -ge 3 ] && [ $# -le 4 ] || fail "usage: submit.sh CASELIST RESULTS_ROOT RENDERER [SHARDS]"
caselist="$(realpath -e -- "$1")" || fail "the caselist $1 does not exist"
root="$(realpath -m -- "$2")"
renderer="$3"
shards="${4:-4}"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "SHARDS must be a positive whole number (got '$shards')"
command -v sbatch >/dev/null 2>&1 || fail "sbatch was not found: run this where Slurm's client commands are installed"
shadelab="${SHADELAB:-shadelab}"
shadelab="$(command -v -- "$shadelab")" || fail "shadelab was not found (set SHADELAB to the executable)"
shadelab="$(realpath -e -- "$shadelab")"
# An old run's shard folders would be merged with this one's.
if [ -d "$root" ] && [ -n "$(ls -A -- "$root")" ]; then
  fail "$root is not empty: give a new folder (an older run's shards would be merged with this one's)"
fi
mkdir -p -- "$root/logs"

# The jobs get the executable (and SUITE_JOBS) through the environment, everything else as
# arguments. --export=ALL is sbatch's default, but a site may set SBATCH_EXPORT=NONE, so it is
# said here; naming variables in it instead (--export=ALL,SHADELAB=...) would make slurmd run
# a login shell to load the user's environment before each task (1.2 s a task, measured).
export SHADELAB="$shadelab"
[ -z "${SUITE_JOBS:-}" ] || export SUITE_JOBS
cpus="${SUITE_CPUS_PER_TASK:-1}"

shard_job="$(sbatch --parsable --export=ALL --array="0-$((shards - 1))" \
  --cpus-per-task="$cpus" --output="$root/logs/shard-%a.out" \
  "$here/suite-shard.sbatch" "$caselist" "$root" "$renderer")"
shard_job="${shard_job%%;*}"  # --parsable prints JOBID or JOBID;CLUSTER
merge_job="$(sbatch --parsable --export=ALL --dependency="afterany:$shard_job" \
  --kill-on-invalid-dep=yes --output="$root/logs/merge.out" \
  "$here/suite-merge.sbatch" "$root" "$shards")"
merge_job="${merge_job%%;*}"
echo "shards $shard_job"
echo "merge $merge_job"
