#!/bin/bash
# A sweep as a Slurm job array plus a merge job that runs when every task has succeeded
# (docs/sweeps.md, "A cluster: Slurm job array").
#   tools/cluster/slurm_sweep.sh N OUT_DIR SCENARIO.yaml [rcmsim sweep options...]
# writes OUT_DIR/shard_1..N/sweep.csv, then OUT_DIR/sweep.csv (sweep-merge), the same file, to
# the bit, that one `rcmsim sweep` of the whole grid writes; and OUT_DIR/logs/. Prints the merge
# job's id. Environment: RCMSIM (the binary, default rcmsim on PATH, seen by every task),
# CPUS (cores per task, default 1), SBATCH_EXTRA (more sbatch options, e.g. "--time=01:00:00
# --partition=long"), WAIT=1 (wait for the merge job and exit with its status).
set -euo pipefail
if [ "$#" -lt 3 ]; then
  echo "usage: $0 N OUT_DIR SCENARIO.yaml [rcmsim sweep options...]" >&2
  exit 1
fi
N="$1" OUT="$2" SCENARIO="$3"
shift 3
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$OUT/logs"
export RCMSIM="${RCMSIM:-rcmsim}"
# shellcheck disable=SC2086
jid=$(sbatch --parsable --export=ALL --array=1-"$N" --cpus-per-task="${CPUS:-1}" \
  --output="$OUT/logs/shard_%a.out" ${SBATCH_EXTRA:-} "$here/sweep_shard.sh" "$N" "$OUT" "$SCENARIO" "$@")
wait_flag=""
if [ "${WAIT:-0}" = "1" ]; then wait_flag="--wait"; fi
# shellcheck disable=SC2086
sbatch --parsable $wait_flag --export=ALL --dependency=afterok:"$jid" --job-name=rcmsim-merge \
  --output="$OUT/logs/merge.out" ${SBATCH_EXTRA:-} \
  --wrap "\"$RCMSIM\" sweep-merge --out \"$OUT/sweep.csv\" \"$OUT\"/shard_*/sweep.csv"
