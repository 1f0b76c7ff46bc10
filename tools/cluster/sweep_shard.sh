#!/bin/bash
# One Slurm array task of a sharded sweep (docs/sweeps.md). Submitted by slurm_sweep.sh:
#   sbatch --array=1-N sweep_shard.sh N OUT_DIR SCENARIO.yaml [rcmsim sweep options...]
# Task I runs `rcmsim sweep --shard I/N --out OUT_DIR/shard_I` with the given options, on
# --cpus-per-task cores. RCMSIM names the binary (default: rcmsim on PATH).
#SBATCH --job-name=rcmsim-sweep
set -euo pipefail
N="$1" OUT="$2" SCENARIO="$3"
shift 3
I="${SLURM_ARRAY_TASK_ID:?run this as a Slurm array task (sbatch --array=1-N)}"
# exit 4 means some points failed: their rows say why, the shard's CSV is complete and merges
status=0
"${RCMSIM:-rcmsim}" sweep "$SCENARIO" --quiet --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$I/$N" --out "$OUT/shard_$I" "$@" || status=$?
if [ "$status" -eq 4 ]; then
  echo "sweep_shard: shard $I/$N has failed points (see its rows); the shard is complete"
  status=0
fi
exit "$status"
