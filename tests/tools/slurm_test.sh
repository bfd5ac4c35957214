#!/usr/bin/env bash
# Usage: slurm_test.sh DSMCL SOURCE_DIR
# A real single-node Slurm cluster on localhost (munged, slurmctld, slurmd
# from Debian's packages; recipe in ../shared/DEPENDENCIES.md), its whole
# configuration and state in a temporary folder, the daemons in the
# foreground (-D) and stopped by PID whatever happens; then a small sweep
# through it: `dsmcl sweep --slurm --submit`, a 2-task job array, each task
# one shard. Every wait has a deadline. Exit 77 (skipped) when Slurm is not
# installed, unless CI is set (CI installs it through tools/setup.sh).
set -u
dsmcl=$1 src=$2
passed=0 failed=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }

for b in munged mungekey slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$b" > /dev/null 2>&1; then
    if [ -n "${CI:-}" ]; then echo "FAIL: $b is not installed (tools/setup.sh installs it)"; exit 1; fi
    echo "SKIP: $b is not installed (tools/setup.sh installs slurmctld slurmd slurm-client munge)"; exit 77
  fi
done

W=$(mktemp -d /tmp/dsmcl_slurm.XXXXXX)
chmod 755 "$W"
pids=()
show_logs() { for f in "$W"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 15 "$f"; }; done; }
cleanup() {
  local p
  for p in "${pids[@]}"; do kill -TERM "$p" 2> /dev/null; done
  for _ in $(seq 50); do
    local alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2> /dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2> /dev/null; wait "$p" 2> /dev/null; done
  rm -rf "$W"
}
trap cleanup EXIT
trap 'exit 1' TERM INT HUP  # through the EXIT trap: the daemons are stopped
deadline=$((SECONDS + 240))  # below ctest's TIMEOUT (300 s), so this script always cleans up itself
left() { echo $((deadline - SECONDS)); }

# Two free ports on the loopback (nothing answers on them).
free_port() {
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 40000))
    (exec 3<> /dev/tcp/127.0.0.1/$p) 2> /dev/null || { echo $p; return; }
  done
  echo 0
}
ctld_port=$(free_port) slurmd_port=$(free_port)
[ "$ctld_port" != 0 ] && [ "$slurmd_port" != 0 ] && [ "$ctld_port" != "$slurmd_port" ] || { echo "FAIL: no free ports"; exit 1; }

mkdir -p "$W/munge" "$W/state" "$W/spool"
chmod 755 "$W/munge"  # munged refuses a 0700 socket folder
timeout 20 mungekey --create --keyfile="$W/munge/munge.key" || { echo "FAIL: mungekey"; exit 1; }
munged -F --force --socket="$W/munge/munge.sock" --key-file="$W/munge/munge.key" \
  --pid-file="$W/munge/munged.pid" --seed-file="$W/munge/munged.seed" --log-file="$W/munged.log" 2>> "$W/munged.log" &
pids+=($!)
for _ in $(seq 100); do [ -S "$W/munge/munge.sock" ] && break; sleep 0.1; done
[ -S "$W/munge/munge.sock" ] && ok "munged is up" || { bad "munged did not start"; show_logs; exit 1; }

user=$(id -un)
cpus=$(timeout 20 slurmd -C | sed -n 's/.* CPUs=\([0-9]*\).*/\1/p' | head -1)
cat > "$W/slurm.conf" << EOF
ClusterName=dsmcltest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$W/munge/munge.sock
StateSaveLocation=$W/state
SlurmdSpoolDir=$W/spool
SlurmctldPidFile=$W/slurmctld.pid
SlurmdPidFile=$W/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=${cpus:-1} RealMemory=500 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$W/slurm.conf
slurmctld -D -i 2> "$W/slurmctld.log" &
pids+=($!)
slurmd -D -N localhost 2> "$W/slurmd.log" &
pids+=($!)
state=""
while [ "$(left)" -gt 0 ]; do
  state=$(timeout 5 sinfo -h -N -n localhost -o %T 2> /dev/null)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] && ok "the node is idle" || { bad "node state '$state' after the deadline"; show_logs; exit 1; }

# The sweep, submitted from a working folder of its own (paths in the plan are relative to it).
cd "$W"
scen="$src/scenarios/office_tracking.yaml"
args=("$scen" --seeds 1-2 --vary localizers.0.max_particles=3000,6000 --set duration=3)
timeout 60 "$dsmcl" sweep "${args[@]}" --slurm --submit --tasks 2 --out sweep > submit.txt 2> submit.err
rc=$?
job=$(sed -n 's/^submitted: job \([0-9][0-9]*\).*/\1/p' submit.txt)
[ $rc -eq 0 ] && [ -n "$job" ] && ok "sweep --slurm --submit: job $job" \
  || { bad "submit (exit $rc): $(cat submit.txt submit.err)"; show_logs; exit 1; }
grep -q '^#SBATCH --array=0-1$' sweep/sweep.slurm && ok "the script is a 2-task array" || bad "script: $(cat sweep/sweep.slurm)"
done_ok=0
while [ "$(left)" -gt 0 ]; do
  out=$(timeout 5 squeue -h -j "$job" 2> /dev/null)
  sq=$?
  # A failed squeue prints nothing too: only its success with no lines means done.
  if [ $sq -eq 0 ] && [ -z "$out" ]; then done_ok=1; break; fi
  sleep 0.5
done
[ $done_ok -eq 1 ] && ok "the job array finished" || { bad "job $job still queued at the deadline"; show_logs; exit 1; }

complete=0
for c in localizers.0.max_particles=3000 localizers.0.max_particles=6000; do
  for s in 1 2; do grep -q '"complete": true' "sweep/$c/seed$s/summary.json" 2> /dev/null && complete=$((complete + 1)); done
done
[ $complete -eq 4 ] && ok "all 4 run folders complete" || { bad "$complete of 4 run folders complete"; cat sweep/logs/slurm-* 2> /dev/null; }
n0=$(grep -c "^sweep: [0-9]*/2 runs" "sweep/logs/slurm-${job}_0.out" 2> /dev/null)
n1=$(grep -c "^sweep: [0-9]*/2 runs" "sweep/logs/slurm-${job}_1.out" 2> /dev/null)
grep -q "(shard 0/2: 2)" "sweep/logs/slurm-${job}_0.out" && grep -q "(shard 1/2: 2)" "sweep/logs/slurm-${job}_1.out" \
  && [ "$n0" = 2 ] && [ "$n1" = 2 ] && ok "task k ran shard k, 2 runs each" \
  || bad "task logs: $(cat sweep/logs/slurm-${job}_*.out 2> /dev/null)"

# The runs are the runs a user would make alone.
timeout 60 "$dsmcl" run "$scen" --seed 2 --set duration=3 --set localizers.0.max_particles=6000 --out alone --quiet > /dev/null 2>&1
cmp -s alone/metrics.csv "sweep/localizers.0.max_particles=6000/seed2/metrics.csv" \
  && ok "a run through Slurm is the same as dsmcl run alone" || bad "metrics.csv differs from dsmcl run alone"
# Merged with plot; a local rerun of the same sweep has nothing left to do.
timeout 60 "$dsmcl" plot sweep --out fig.png > plot.txt 2>&1 && [ -s fig.png ] && grep -q "4 run folders" plot.txt \
  && ok "plot merges the shards" || bad "plot: $(cat plot.txt)"
timeout 60 "$dsmcl" sweep "${args[@]}" --out sweep > again.txt 2>&1 && grep -q "4 already complete, 0 to run" again.txt \
  && ok "a local rerun finds every run complete" || bad "rerun: $(cat again.txt)"

echo "dsmcl_slurm: $passed passed, $failed failed"
[ $failed -eq 0 ]
