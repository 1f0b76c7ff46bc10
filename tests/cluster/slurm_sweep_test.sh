#!/usr/bin/env bash
# docs/sweeps.md's Slurm job-array recipe (tools/cluster/slurm_sweep.sh) on a single-node Slurm
# cluster that this test starts itself (munged, slurmctld and slurmd from Debian's slurm-wlm and
# munge, in a scratch folder, on ports 16817-16818): 3 array tasks and the merge job that depends
# on them give, byte for byte, the file of one sweep of the same grid. Everything it started is
# stopped on exit.
# usage: slurm_sweep_test.sh BINARY SCENARIO_DIR TOOLS_DIR SCRATCH   (exit 77: skipped)
BINARY=$1 SCENARIO_DIR=$2 TOOLS_DIR=$3 SCRATCH=$4
source "$(dirname "$0")/cluster_common.sh"
for p in munged slurmctld slurmd sbatch sinfo; do
  command -v "$p" > /dev/null || PATH="$PATH:/usr/sbin" command -v "$p" > /dev/null ||
    skip "$p not installed (Debian packages slurm-wlm and munge; tools/install-deps.sh --tests)"
done
export PATH="$PATH:/usr/sbin"
[ "$(id -u)" -eq 0 ] || skip "the single-node cluster runs its daemons as root; this test is not root"
rm -rf "$SCRATCH" && mkdir -p "$SCRATCH"/{spool,state,log,munge}
T="$SCRATCH"
stop() {
  for f in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munge/munged.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2> /dev/null || true
  done
}
trap stop EXIT
H=$(hostname -s)
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 2> /dev/null
chmod 600 "$T/munge/munge.key"
munged --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.socket" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/munge/munged.log" --seed-file="$T/munge/seed"
cat > "$T/slurm.conf" << CONF
ClusterName=rcmsimtest
SlurmctldHost=$H(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
NodeName=$H NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$H Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
slurmctld -c
slurmd
for _ in $(seq 60); do
  sinfo -h -o %T 2> /dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %T | grep -q idle || { tail -20 "$T/log/slurmctld.log" "$T/log/slurmd.log"; exit 1; }
reference_sweep
RCMSIM="$BINARY" WAIT=1 SBATCH_EXTRA="--time=00:10:00" \
  "$TOOLS_DIR/cluster/slurm_sweep.sh" 3 "$SCRATCH/slurm" "$SCENARIO" "${SWEEP_ARGS[@]}" > /dev/null
cmp "$SCRATCH/reference/sweep.csv" "$SCRATCH/slurm/sweep.csv"
echo "slurm: 3 array tasks and the merge job on node $H give the single sweep's file to the bit"
