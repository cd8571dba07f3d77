#!/usr/bin/env bash
# CTest suite_slurm: the conformance suite on a real one-node Slurm cluster, through the scripts
# users run (examples/slurm). It starts a private munged, slurmctld and slurmd (its own
# slurm.conf, key, socket, ports and state in a temporary folder; nothing in /etc is read or
# written), generates the corpus, submits it twice as a 4-task job array with a dependent merge
# (ids 0-3 through submit.sh, ids 1-4 with sbatch directly), and checks that
#   * the shards split the cases: together they hold each case once, with the local run's outcome;
#   * each merge equals one local `suite run --jobs 2` of every case: results.csv without its
#     last (seconds) column, failures.csv, junit.xml without time attributes.
# The daemons it started are stopped by their pids on exit, whatever happens; the temporary
# folder is removed when the test passes and kept, with the daemons' logs, when it fails.
#
# Usage: run_slurm_test.sh SHADELAB SCENES_DIR
#   SCENES_DIR: the gallery scenes (scenes/); two are added to the corpus by absolute path, as
#               a user's own cases would be.
# Environment: SHADELAB_SLURM_RENDERER (default shadelab:gouraud), SHADELAB_SLURM_TIMEOUT (seconds for the
#   whole test, default 840; CTest's TIMEOUT is set above it so the clean-up always runs),
#   SHADELAB_SLURM_KEEP=1 keeps the temporary folder when the test passes too.
set -uo pipefail
shadelab="$1"; scenes="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
examples="$(cd "$here/../../examples/slurm" && pwd)"
renderer="${SHADELAB_SLURM_RENDERER:-shadelab:gouraud}"
started=$SECONDS
deadline=$((SECONDS + ${SHADELAB_SLURM_TIMEOUT:-840}))

fail() { echo "FAIL: $*" >&2; exit 1; }
note() { echo "suite_slurm [$((SECONDS - started)) s]: $*"; }

# Slurm and munge come from Debian (slurm-wlm, munge); this test installs nothing.
for tool in munged munge unmunge slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v "$tool" >/dev/null 2>&1 ||
    fail "$tool was not found: Slurm and munge are missing; run .ci/install-deps (it installs Debian's slurm-wlm and munge)"
done
# slurmd starts each job as its user, so it runs as root; this cluster's daemons all do.
[ "$(id -u)" -eq 0 ] || fail "this test runs slurmd, which must run as root (it is $(id -un))"
[ -x "$shadelab" ] || fail "the shadelab executable $shadelab does not exist"
[ -d "$scenes" ] || fail "the scenes folder $scenes does not exist"

# munged refuses a socket whose folders are not searchable by all, so the top is 0711; the key's
# folder stays private. A socket path must fit in 108 bytes, so this lives in TMPDIR, not the
# build tree.
tmp="$(mktemp -d "${TMPDIR:-/tmp}/shadelab-slurm.XXXXXX")" || fail "could not make a temporary folder"
chmod 0711 "$tmp"
# Every process of this run inherits this, the daemons and, through sbatch, the jobs' processes:
# the clean-up finds what is left of them by it.
export SHADELAB_SLURM_TEST_RUN="$tmp"
mkdir -p "$tmp/munge" "$tmp/run" "$tmp/log" "$tmp/state" "$tmp/spool" "$tmp/work"
chmod 0700 "$tmp/munge"
chmod 0755 "$tmp/run"
conf="$tmp/slurm.conf"
socket="$tmp/run/munge.sock"
# Nothing of the caller's Slurm may leak in: not a site's defaults for sbatch or squeue, and
# not, when this test itself runs as a Slurm job, the array variables the local run would
# take for a shard of its own. Nor the scripts' SUITE_* settings.
while read -r v; do unset "$v"; done < <(compgen -e | grep -E '^(SLURM|SBATCH|SQUEUE|SINFO|SCONTROL|SCANCEL|SUITE)_')
export SLURM_CONF="$conf"

munged_pid=""; slurmctld_pid=""; slurmd_pid=""; passed=0

show_logs() {
  # munged -F logs to its stderr (log/munged.out), the Slurm daemons to their log files.
  for f in "$tmp"/log/*.log "$tmp"/log/munged.out; do
    [ -f "$f" ] || continue
    echo "----- ${f#"$tmp"/} (last 40 lines)" >&2
    tail -n 40 "$f" >&2
  done
  if [ -n "$slurmctld_pid" ] && kill -0 "$slurmctld_pid" 2>/dev/null; then
    echo "----- scontrol show node localhost" >&2
    scontrol show node localhost >&2 2>&1
  fi
}

# Stops a daemon this test started: TERM, up to 10 s, then KILL.
stop_pid() {
  local pid="$1"
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null
}

cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [ -n "$slurmctld_pid" ] && kill -0 "$slurmctld_pid" 2>/dev/null; then
    # Jobs first, so slurmd ends their steps itself; this cluster's scancel reaches only its own jobs.
    scancel --quiet --user="$(id -un)" 2>/dev/null
    for _ in $(seq 100); do [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break; sleep 0.1; done
  fi
  stop_pid "$slurmd_pid"
  stop_pid "$slurmctld_pid"
  stop_pid "$munged_pid"
  # A step or job process left behind is found by this run's mark in its environment, never by
  # name (SLURM_CONF would also catch a shell someone pointed at this cluster to look at it).
  for env in /proc/[0-9]*/environ; do
    local pid="${env#/proc/}"; pid="${pid%/environ}"
    [ "$pid" = "$$" ] || [ "$pid" = "$BASHPID" ] && continue
    grep -qzxF "SHADELAB_SLURM_TEST_RUN=$tmp" "$env" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
  done
  if [ "$passed" = 1 ] && [ "$rc" = 0 ]; then
    if [ -n "${SHADELAB_SLURM_KEEP:-}" ]; then echo "suite_slurm: kept $tmp"; else rm -rf "$tmp"; fi
  else
    show_logs
    echo "suite_slurm: kept $tmp (slurm.conf, logs, results) for a look" >&2
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "suite_slurm: interrupted" >&2; exit 1' INT TERM

# Seconds left for a command run under timeout(1), at least 1 (timeout 0 would mean none).
remaining() { local left=$((deadline - SECONDS)); echo $((left > 0 ? left : 1)); }
# wait_for WHAT COMMAND...: re-runs COMMAND until it succeeds, failing at the deadline.
wait_for() {
  local what="$1"; shift
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || fail "timed out waiting for $what"
    sleep 0.2
  done
}

# Two TCP ports no socket on this machine uses (listening or not), drawn at random so two
# copies of this test do not pick the same ones; should another process take one between the
# draw and the daemon's bind, the bring-up below draws again.
used_ports() {
  local _sl addr _rest
  cat /proc/net/tcp /proc/net/tcp6 2>/dev/null | while read -r _sl addr _rest; do
    [[ "$addr" == *:* ]] && echo $((16#${addr##*:}))
  done
}
pick_port() {
  local used p
  used="$(used_ports) $*"
  for _ in $(seq 200); do
    p=$((20000 + RANDOM % 40000))
    grep -qw "$p" <<<"$used" || { echo "$p"; return 0; }
  done
  return 1
}
cpus="$(nproc)"
: > "$tmp/plugstack.conf"
write_conf() {
  cat > "$conf" <<EOF
# One-node cluster of the suite_slurm test (tests/slurm/run_slurm_test.sh); temporary.
ClusterName=shadelabtest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$tmp/plugstack.conf
# No cgroups: processes are tracked through /proc and tasks are not confined, which is what a
# container without systemd allows.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# Schedule on every event: by default each wave of array tasks started about 3 s after the last
# one ended; with this, 6 tasks of 0.2 s on 2 CPUs take 3.5 s from sbatch to an empty queue.
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
ReturnToService=2
# Finished jobs stay visible to scontrol for the whole test (there is no slurmdbd for sacct).
MinJobAge=3600
KillWait=5
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=256 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
}

# --- bring-up -------------------------------------------------------------------------------
bringup_start=$SECONDS
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none || fail "could not write a munge key"
chmod 0400 "$tmp/munge/munge.key"
munged -F --socket="$socket" --key-file="$tmp/munge/munge.key" --pid-file="$tmp/run/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" >"$tmp/log/munged.out" 2>&1 &
munged_pid=$!
munge_works() { kill -0 "$munged_pid" 2>/dev/null || fail "munged exited"; munge -n -S "$socket" 2>/dev/null | unmunge -S "$socket" >/dev/null 2>&1; }
wait_for "munged to answer on $socket" munge_works

# A daemon that could not bind its port: another process took it after pick_port.
port_taken() { grep -qs "Address already in use" "$tmp/log/$1.out" "$tmp/log/$1.log"; }
ctld_up() {
  if ! kill -0 "$slurmctld_pid" 2>/dev/null; then
    port_taken slurmctld && { clash=1; return 0; }
    fail "slurmctld exited"
  fi
  scontrol ping 2>/dev/null | grep -q "is UP"
}
node_idle() {
  if ! kill -0 "$slurmd_pid" 2>/dev/null; then
    port_taken slurmd && { clash=1; return 0; }
    fail "slurmd exited"
  fi
  [ "$(sinfo -h -n localhost -o %T 2>/dev/null)" = idle ]
}
for attempt in 1 2 3; do
  ctld_port="$(pick_port)" && slurmd_port="$(pick_port "$ctld_port")" || fail "found no free TCP port"
  write_conf
  clash=0
  slurmctld -D -f "$conf" >"$tmp/log/slurmctld.out" 2>&1 &
  slurmctld_pid=$!
  wait_for "slurmctld to answer on port $ctld_port" ctld_up
  if [ "$clash" = 0 ]; then
    slurmd -D -f "$conf" -N localhost >"$tmp/log/slurmd.out" 2>&1 &
    slurmd_pid=$!
    wait_for "the node to be idle" node_idle
  fi
  [ "$clash" = 0 ] && break
  [ "$attempt" -lt 3 ] || fail "a port was taken under the daemons three times (see the logs)"
  note "port $ctld_port or $slurmd_port was taken before the daemons bound it; drawing again"
  stop_pid "$slurmd_pid"; stop_pid "$slurmctld_pid"
  rm -rf "$tmp/state"/* "$tmp/spool"/* "$tmp"/log/slurm*
done
bringup=$((SECONDS - bringup_start))
note "cluster up in ${bringup} s (slurmctld port $ctld_port, slurmd port $slurmd_port, $cpus CPUs)"

# --- the corpus and one local run -----------------------------------------------------------
work="$tmp/work"
timeout "$(remaining)" "$shadelab" suite generate -o "$work/corpus" > "$work/generate.log" 2>&1 ||
  { cat "$work/generate.log" >&2; fail "shadelab suite generate failed"; }
caselist="$work/corpus/caselist.txt"
[ -f "$caselist" ] || fail "shadelab suite generate wrote no $caselist"
# Two gallery scenes by absolute path: a hand-written case beside the generated ones.
[ -z "$(tail -c 1 "$caselist")" ] || echo >> "$caselist"
for s in term-diffuse:gouraud fog-linear:flat; do
  [ -f "$scenes/${s%%:*}.gltf" ] || fail "the gallery scene $scenes/${s%%:*}.gltf is missing"
  echo "gallery.${s%%:*} $scenes/${s%%:*}.gltf 32x32 ${s#*:}" >> "$caselist"
done
ncases="$(grep -cv '^[[:space:]]*\(#\|$\)' "$caselist")"
[ "$ncases" -ge 4 ] || fail "the caselist has $ncases cases; 4 shards need at least 4"

# The exit status of a run with failing cases is not judged here (0 or 1 both pass); a crash is.
run_ok() { [ "$1" -eq 0 ] || [ "$1" -eq 1 ]; }
local_start=$SECONDS
timeout "$(remaining)" "$shadelab" suite run "$caselist" -o "$work/local" --renderer "$renderer" --jobs 2 \
  > "$work/local.log" 2>&1
rc=$?
run_ok "$rc" || { tail -n 40 "$work/local.log" >&2; fail "the local suite run exited $rc"; }
for f in results.csv failures.csv junit.xml; do
  [ -f "$work/local/$f" ] || fail "the local suite run wrote no $f"
done
note "local run of $ncases cases with --jobs 2: $((SECONDS - local_start)) s (exit $rc)"

# --- the arrays -----------------------------------------------------------------------------
array_start=$SECONDS
export SHADELAB="$shadelab"
submitted="$("$examples/submit.sh" "$caselist" "$work/slurm0" "$renderer" 4 2>&1)" ||
  fail "submit.sh failed: $submitted"
shards0="$(sed -n 's/^shards \([0-9]*\)$/\1/p' <<<"$submitted")"
merge0="$(sed -n 's/^merge \([0-9]*\)$/\1/p' <<<"$submitted")"
[ -n "$shards0" ] && [ -n "$merge0" ] || fail "submit.sh printed no job ids: $submitted"
# The same by hand, with ids counted from 1, as docs/SUITE.md shows.
mkdir -p "$work/slurm1/logs"
shards1="$(sbatch --parsable --array=1-4 --output="$work/slurm1/logs/shard-%a.out" \
  "$examples/suite-shard.sbatch" "$caselist" "$work/slurm1" "$renderer")" || fail "sbatch --array=1-4 failed"
merge1="$(sbatch --parsable --dependency="afterany:$shards1" --output="$work/slurm1/logs/merge.out" \
  "$examples/suite-merge.sbatch" "$work/slurm1" 4)" || fail "sbatch of the merge after $shards1 failed"
note "submitted arrays $shards0 (0-3) -> merge $merge0 and $shards1 (1-4) -> merge $merge1"

ended() {
  local states
  states="$(scontrol show job -o "$1" 2>/dev/null)" || return 1
  ! grep -qE "JobState=(PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|REQUEUED|RESIZING)" <<<"$states"
}
all_ended() { ended "$shards0" && ended "$merge0" && ended "$shards1" && ended "$merge1"; }
until all_ended; do
  if [ "$SECONDS" -ge "$deadline" ]; then
    squeue -o "%.12i %.10T %.10M %R" >&2
    for j in "$shards0" "$merge0" "$shards1" "$merge1"; do scontrol show job "$j" >&2; done
    fail "timed out waiting for the jobs"
  fi
  sleep 0.5
done
arrays=$((SECONDS - array_start))
note "both arrays and merges ended in ${arrays} s"

# --- the checks -----------------------------------------------------------------------------
# Each array task ran its shard under Slurm and ended with a run's status; each merge succeeded.
for j in "$shards0" "$shards1"; do
  scontrol show job -o "$j" | grep -o 'ArrayTaskId=[0-9]* .*JobState=[A-Z_]* .*ExitCode=[0-9:]*' |
    sed 's/ .*JobState=/ /; s/ .*ExitCode=/ exit /' | sed "s/^/suite_slurm: array $j task /"
  tasks="$(scontrol show job -o "$j" | grep -c 'ArrayTaskId=')"
  [ "$tasks" -eq 4 ] || fail "array $j has $tasks tasks, not 4"
  while read -r code; do
    run_ok "${code%%:*}" && [ "${code#*:}" = 0 ] || {
      tail -n 20 "$work"/slurm*/logs/shard-*.out >&2
      fail "a task of array $j ended with exit code $code (the signal after the colon)"
    }
  done < <(scontrol show job -o "$j" | sed 's/.*ExitCode=\([0-9:]*\).*/\1/')
done
for j in "$merge0" "$merge1"; do
  state="$(scontrol show job -o "$j" | sed 's/.*JobState=\([A-Z_]*\) .*ExitCode=\([0-9:]*\).*/\1 \2/')"
  [ "$state" = "COMPLETED 0:0" ] || {
    cat "$work"/slurm*/logs/*.out >&2
    fail "merge job $j ended $state, not COMPLETED 0:0"
  }
done

# What a results.csv says of its cases, whatever the run: its rows without the header and
# without the last (seconds) column.
rows() { tail -n +2 "$1" | sed 's/,[^,]*$//'; }
# junit.xml without its timings, which differ between any two runs.
untimed() { sed -E 's/ (time|timestamp|hostname)="[^"]*"//g' "$1"; }
rows "$work/local/results.csv" | sort > "$work/local.rows"
for root in "$work/slurm0" "$work/slurm1"; do
  base=0; [ "$root" = "$work/slurm1" ] && base=1
  for id in $(seq "$base" $((base + 3))); do
    d="$root/shard-$id"
    [ -f "$d/results.csv" ] || fail "array task $id wrote no $d/results.csv (log: $root/logs/shard-$id.out)"
    grep -q "^suite-shard: job " "$root/logs/shard-$id.out" || fail "$root/logs/shard-$id.out is not a suite-shard.sbatch log"
    n="$(rows "$d/results.csv" | wc -l)"
    [ "$n" -ge 1 ] || fail "shard $id of $root ran no case ($ncases cases in 4 shards)"
  done
  # Together the shards hold every case exactly once, each with the local run's outcome.
  for id in $(seq "$base" $((base + 3))); do rows "$root/shard-$id/results.csv"; done | sort > "$root/shards.rows"
  diff -u "$work/local.rows" "$root/shards.rows" > "$root/shards.diff" ||
    { head -n 40 "$root/shards.diff" >&2; fail "the shards of $root do not split the local run's cases (a case missing, twice, or different)"; }
  # The merge is one run of every case.
  all="$root/all"
  for f in results.csv failures.csv junit.xml; do [ -f "$all/$f" ] || fail "the merge wrote no $all/$f"; done
  diff -u <(head -n 1 "$work/local/results.csv"; rows "$work/local/results.csv") \
          <(head -n 1 "$all/results.csv"; rows "$all/results.csv") > "$root/results.diff" ||
    { head -n 40 "$root/results.diff" >&2; fail "$all/results.csv (without seconds) differs from the local run's"; }
  diff -u "$work/local/failures.csv" "$all/failures.csv" > "$root/failures.diff" ||
    { head -n 40 "$root/failures.diff" >&2; fail "$all/failures.csv differs from the local run's"; }
  diff -u <(untimed "$work/local/junit.xml") <(untimed "$all/junit.xml") > "$root/junit.diff" ||
    { head -n 40 "$root/junit.diff" >&2; fail "$all/junit.xml (without timings) differs from the local run's"; }
done
note "both merges equal the local run ($ncases cases)"
note "cluster bring-up ${bringup} s, two 4-task arrays with their merges ${arrays} s"
passed=1
