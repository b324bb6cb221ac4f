#!/usr/bin/env bash
# The Slurm path of gyrophase sweep, end to end on one machine (ctest label "slurm", opt-in:
#   GYROPHASE_SLURM_TEST=1 ctest --preset release -L slurm
# without it the test is skipped, exit 77). It installs Debian's slurm-wlm and munge when they
# are missing, starts munged, slurmctld and slurmd on localhost with a configuration of its own
# (a temporary folder; nothing under /etc/slurm is touched), runs the script of
# `gyrophase sweep --emit slurm` (a job array of 3 shards and the dependent merge), waits for
# the merge, checks that the merged table is byte-identical to the single run, and stops the
# daemons.
#   slurm_test.sh GYROPHASE SOURCE_DIR
set -euo pipefail
[ "${GYROPHASE_SLURM_TEST:-}" = 1 ] || { echo "skipped: set GYROPHASE_SLURM_TEST=1"; exit 77; }
gyrophase=$1
source_dir=$2
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi
work=$(mktemp -d /tmp/gyrophase_slurm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
host=$(hostname -s)
mkdir -p "$work"/{state,spool,run}
# munge: a key and a socket of our own.
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 status=none
chmod 600 "$work/munge.key"
munged --force --key-file="$work/munge.key" --socket="$work/munge.socket" \
  --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munge.seed"
pids+=("$(cat "$work/munged.pid")")
cat > "$work/slurm.conf" <<CONF
ClusterName=gyrophase-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 60); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %t | grep -q idle || { echo "slurm did not come up"; tail -20 "$work"/*.log; exit 1; }

cd "$work"
request=("$source_dir/assets/scenes/static_regulator.toml" --vary suspension.tau=0.04:0.2:9
         --vary 'suspension.kappa=[40, 80]' --compute speeds,closed_loop --refine speeds)
"$gyrophase" sweep "${request[@]}" -o single.csv >/dev/null
"$gyrophase" sweep "${request[@]}" --emit slurm --shards 3 -o merged.csv > job.sh
bash job.sh
for _ in $(seq 180); do
  [ -f merged.csv ] && [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 1
done
[ -f merged.csv ] || { echo "the merge did not run"; squeue; cat merged.csv.parts/*.out; exit 1; }
cmp single.csv merged.csv
ls merged.csv.parts/part-{0,1,2}-of-3.json >/dev/null
echo "slurm: 3 array tasks and the dependent merge; merged.csv is byte-identical to the single run"
