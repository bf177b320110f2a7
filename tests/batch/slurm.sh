#!/usr/bin/env bash
# A real one-node Slurm (slurm-wlm + munge) in a scratch folder: submits
# scripts/slurm/run-array.sbatch on the short experiment, waits for the merge job, and compares
# the merged run folder with a single-machine run byte for byte. Stops the daemons it started.
source "$(dirname "$0")/lib.sh"
repo=$(cd "$here/../.." && pwd)
command -v slurmctld >/dev/null || fail "slurm-wlm is not installed (scripts/install-deps.sh installs it)"
[ "$(id -u)" -eq 0 ] || { echo "slurm: needs root to start munged/slurmd; skipped"; exit 77; }
node=$(hostname -s)
port=$((20000 + ($$ % 20000) * 2))  # this run's own ports: a daemon left by a killed run holds others
s=$tmp/slurm
mkdir -p "$s"/{state,spool,log,munge}
chmod 700 "$s/munge"
cat > "$s/slurm.conf" <<CONF
ClusterName=categorize-test
SlurmctldHost=$node
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
StateSaveLocation=$s/state
SlurmdSpoolDir=$s/spool
SlurmctldPidFile=$s/slurmctld.pid
SlurmdPidFile=$s/slurmd.pid
SlurmctldLogFile=$s/log/slurmctld.log
SlurmdLogFile=$s/log/slurmd.log
SlurmctldPort=$port
SlurmdPort=$((port + 1))
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$node CPUs=$(nproc) RealMemory=8000 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$s/slurm.conf
stop_daemons() {
  # jobs first (a slurmstepd outlives its slurmd), then SIGTERM, and SIGKILL for a daemon still
  # there after 5 s (a slurmd once survived SIGTERM and kept the next run's node from coming up)
  [ -f "$s/slurmctld.pid" ] && scancel --full "--user=$(id -un)" 2>/dev/null || true
  local pids=() p alive
  for p in "$s/slurmd.pid" "$s/slurmctld.pid" "$s/munged.pid"; do
    [ -f "$p" ] && pids+=("$(cat "$p")")
  done
  for _ in $(seq 50); do
    alive=0
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap stop_daemons EXIT
mungekey --create --keyfile "$s/munge/munge.key" --force >/dev/null 2>&1
chmod 400 "$s/munge/munge.key"
munged --force --key-file "$s/munge/munge.key" --socket "$s/munge/munge.socket" \
  --pid-file "$s/munged.pid" --log-file "$s/log/munged.log" --seed-file "$s/munge/seed"
echo "AuthInfo=socket=$s/munge/munge.socket" >> "$s/slurm.conf"
slurmctld -i -f "$s/slurm.conf"
slurmd -f "$s/slurm.conf"
for i in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %T | grep -q idle || fail "the Slurm node did not come up: $(tail -n 5 "$s"/log/*.log)"

"$bin" run "$here/short.toml" --jobs 2 --out "$tmp/single" --quiet >/dev/null
merge_job=$(CATEGORIZE=$bin bash "$repo/scripts/slurm/run-array.sbatch" "$here/short.toml" "$tmp/array" 3 | tail -1)
for i in $(seq 300); do
  state=$(squeue -h -j "$merge_job" -o %T 2>/dev/null || true)
  [ -z "$state" ] && break
  sleep 1
done
[ -f "$tmp/array/manifest.json" ] || fail "the merge job wrote nothing: $(cat "$tmp"/array.shards/*.out 2>/dev/null | tail -20)"
diff <(fingerprint "$tmp/single") <(fingerprint "$tmp/array") || fail "the Slurm array run differs from the single run"
echo "slurm: 3-task array + merge job equals the single run"
