#!/usr/bin/env bash
# A real one-node Slurm, end to end: starts munged, slurmctld and slurmd (as root, every file in a temporary
# folder, ports on localhost), submits the job array `autotelic sweep slurm` wrote, waits (bounded) and checks
# that every task folder equals an unbroken local sweep's byte for byte. With `requeue` it also requeues a
# running array element (`scontrol requeue`) and checks that it resumes to the same bytes.
# With `bench` it runs 20 tasks of 60 trials and prints the time from submission to the last task done
# against `sweep run --jobs 2` (docs/sweeps.md); TASKS_PER_ELEMENT (default 1) packs the array. With `agent`
# it runs the agent sweep AGENT_SWEEP (a Python agent under PYTHON with PYTHONPATH_DIR on its path) at a tiny
# size, and checks each task's trials.csv against the local sweep's and that `sweep aggregate` reads them.
# Where Slurm cannot start, it fails loudly.
# Usage: tests/slurm_test.sh AUTOTELIC_BIN BASE_CONFIG [plain|requeue|bench|agent AGENT_SWEEP PYTHON PYTHONPATH_DIR]
set -u
bin=$1 base=$2 mode=${3:-plain}
if [ "$mode" = agent ]; then
  agent_sweep=$4
  export AUTOTELIC_PYTHON=$5 PYTHONPATH=$6 MPLBACKEND=Agg
fi
fail() { echo "slurm-test: FAIL: $*" >&2; for f in "$work"/*.log; do [ -f "$f" ] && { echo "== $f" >&2; tail -20 "$f" >&2; }; done; exit 1; }
[ "$(id -u)" -eq 0 ] || { echo "slurm-test: FAIL: must run as root (CI does) to start slurmctld and slurmd" >&2; exit 1; }
"$(dirname "$0")/../scripts/deps" || { echo "slurm-test: FAIL: scripts/deps could not install slurm-wlm and munge" >&2; exit 1; }
for t in munged mungekey slurmctld slurmd sbatch squeue scontrol; do
  command -v "$t" >/dev/null || { echo "slurm-test: FAIL: $t not found after scripts/deps" >&2; exit 1; }
done
work=$(mktemp -d /tmp/autotelic-slurm.XXXXXX)
chmod 755 "$work"
pids=()
cleanup() {
  # Jobs first (their steps outlive slurmd), then the daemons, newest first.
  if [ -n "${job:-}" ]; then
    scancel "$job" 2>/dev/null
    for _ in $(seq 50); do squeue -h 2>/dev/null | grep -q . || break; sleep 0.1; done
  fi
  local i p
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    p=${pids[i]}
    [ -n "$p" ] || continue
    kill "$p" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  rm -rf "$work"
}
trap cleanup EXIT

# munge: its own key, socket and files, so as not to touch (or need) the machine's.
mkdir -p "$work/munge" && chmod 700 "$work/munge"
mungekey --create --keyfile="$work/munge/munge.key" || fail "mungekey"
munged --force --socket="$work/munge/socket" --key-file="$work/munge/munge.key" --pid-file="$work/munge/pid" \
  --log-file="$work/munged.log" --seed-file="$work/munge/seed" || fail "munged did not start"
pids+=("$(cat "$work/munge/pid")")

host=$(hostname -s)
port=$(( 20000 + RANDOM % 20000 ))
cpus=$(nproc)
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=autotelic-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
KillWait=5
MaxArraySize=1001
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -i || fail "slurmctld did not start"
for _ in $(seq 50); do [ -s "$work/slurmctld.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/slurmctld.pid")")
slurmd -N "$host" || fail "slurmd did not start"
for _ in $(seq 50); do [ -s "$work/slurmd.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/slurmd.pid")")
for _ in $(seq 60); do sinfo -h -o %T 2>/dev/null | grep -qE "^idle" && break; sleep 0.5; done
sinfo -h -o %T | grep -qE "^idle" || fail "the node did not come up idle: $(sinfo 2>&1)"

# The sweep: a few tasks of a tiny config, checkpointing every trial so that a requeue resumes mid-run.
trials=3 seeds=1-2
[ "$mode" = requeue ] && trials=150  # long enough to be caught mid-run
[ "$mode" = bench ] && trials=60 seeds=1-10
cat > "$work/sweep.toml" <<SWEEP
base = "$base"
seeds = "$seeds"
trials = $trials
[grid]
"learning.signal" = ["error-centroid", "visual-centroid"]
[set]
"run.checkpoint_every" = 1
SWEEP
file=$work/sweep.toml plan=()
if [ "$mode" = agent ]; then
  # Its base and agent are relative to it; two episodes (trials of 360 steps) per env in each run.
  file=$agent_sweep plan=(--set agent.total-steps=1024 --set agent.num-envs=2 --set agent.num-steps=128)
fi
"$bin" sweep plan "$file" --out "$work/local" "${plan[@]}" >/dev/null || fail "sweep plan"
"$bin" sweep plan "$file" --out "$work/cluster" "${plan[@]}" >/dev/null || fail "sweep plan"
local_start=$(date +%s.%N)
"$bin" sweep run "$work/local" --jobs 2 >/dev/null 2>&1 || fail "local sweep run"
local_s=$(awk -v a="$local_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')

start=$(date +%s.%N)
job=$("$bin" sweep slurm "$work/cluster" --tasks-per-element "${TASKS_PER_ELEMENT:-1}" --submit) || fail "sweep slurm --submit"
[[ "$job" =~ ^[0-9]+$ ]] || fail "sweep slurm --submit printed \"$job\", not a job id"
grep -q -- "--signal=B:USR1@" "$work/cluster/sweep.sbatch" || fail "sweep.sbatch asks for no warning signal"

if [ "$mode" = requeue ]; then
  # Wait for element 0 to be running with a checkpoint on disk, then requeue it.
  target="$work/cluster/points/p000/seed-1"
  for _ in $(seq 600); do [ -f "$target/checkpoint.bin" ] && break; sleep 0.1; done
  [ -f "$target/checkpoint.bin" ] || fail "element 0 wrote no checkpoint"
  [ -f "$target/summary.json" ] && fail "element 0 finished before it could be requeued (make the runs longer)"
  scontrol requeue "${job}_0" || fail "scontrol requeue ${job}_0"
  # Slurm holds a requeued job back for a while (its begin time moves on); let it start again at once.
  for _ in $(seq 100); do
    squeue -h -j "${job}_0" -o %T 2>/dev/null | grep -q PENDING && break
    sleep 0.1
  done
  scontrol update JobId="${job}_0" StartTime=now >/dev/null 2>&1 || true
fi

deadline=$(( $(date +%s) + 300 ))
while squeue -h -j "$job" 2>/dev/null | grep -q .; do
  [ "$(date +%s)" -lt "$deadline" ] || fail "the job array did not finish within 5 minutes: $(squeue 2>&1)"
  sleep 0.2
done
elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
echo "slurm-test: job $job finished in ${elapsed}s (submit to last task done); sweep run --jobs 2: ${local_s}s"

if [ "$mode" = requeue ]; then
  restarts=$(scontrol show job "${job}_0" 2>/dev/null | grep -o "Restarts=[0-9]*" | head -1)
  echo "slurm-test: element 0 after requeue: ${restarts:-no record}"
  grep -q "stopped" "$work/cluster/slurm/${job}_0.out" 2>/dev/null ||
    grep -rq "stopped after trial" "$work/cluster/slurm/" || fail "element 0 was not stopped by the requeue: $(cat "$work/cluster/slurm/"*_0.out)"
  gens=$(ls "$work/cluster/claims/" | grep -c '^0\.')
  [ "$gens" -ge 2 ] || fail "task 0 was claimed $gens time(s); a requeue should claim it again"
fi

for t in $(tail -n +2 "$work/local/tasks.tsv" | cut -f2,3 --output-delimiter=/seed-); do
  [ -f "$work/cluster/points/$t/summary.json" ] || fail "task $t did not finish under Slurm: $(cat "$work/cluster/slurm/"*.out "$work/cluster/agent/"*.log 2>&1 | tail -30)"
  if [ "$mode" = agent ]; then
    [ "$(tail -n +2 "$work/cluster/points/$t/trials.csv" | wc -l)" -ge 2 ] || fail "task $t: fewer than 2 episodes in trials.csv"
    cmp -s "$work/local/points/$t/trials.csv" "$work/cluster/points/$t/trials.csv" || fail "task $t: trials.csv differs from the local sweep's"
  else
    diff -r "$work/local/points/$t" "$work/cluster/points/$t" >/dev/null || fail "task $t differs from the local sweep"
  fi
done
if [ "$mode" = agent ]; then
  "$bin" sweep aggregate "$work/cluster" >/dev/null 2>&1 || fail "sweep aggregate of the agent sweep"
  [ "$(tail -n +2 "$work/cluster/results.csv" | wc -l)" -eq "$(tail -n +2 "$work/cluster/tasks.tsv" | wc -l)" ] ||
    fail "sweep aggregate did not count every agent run: $(cat "$work/cluster/results.csv")"
fi
echo "slurm-test: every task folder equals the local sweep's ($mode)"
