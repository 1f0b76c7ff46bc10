#!/bin/bash
# A sweep split into N shards run by GNU parallel on this machine, then merged (docs/sweeps.md,
# "One machine: GNU parallel").
#   tools/cluster/parallel_sweep.sh N OUT_DIR SCENARIO.yaml [rcmsim sweep options...]
# runs N shards, JOBS at a time (default N), each `--jobs 1`, into OUT_DIR/shard_I, then writes
# OUT_DIR/sweep.csv: the same file, to the bit, that one `rcmsim sweep` of the grid writes.
# Exits non-zero when a shard failed to run (a shard whose points failed still merges: their
# rows say why, as in one sweep). RCMSIM names the binary (default rcmsim on PATH).
set -euo pipefail
if [ "$#" -lt 3 ]; then
  echo "usage: $0 N OUT_DIR SCENARIO.yaml [rcmsim sweep options...]" >&2
  exit 1
fi
N="$1" OUT="$2" SCENARIO="$3"
shift 3
RCMSIM="${RCMSIM:-rcmsim}"
mkdir -p "$OUT"
# exit 4 is "some points failed", which still leaves a complete shard CSV; the shard number is
# @@, not parallel's {}, which a sweep option such as --set 'expect={}' may hold
parallel --will-cite -j "${JOBS:-$N}" --halt now,fail=1 -I @@ \
  "\"$RCMSIM\" sweep \"$SCENARIO\" --quiet --jobs 1 --shard @@/$N --out \"$OUT/shard_@@\" ${*@Q} || [ \$? -eq 4 ]" \
  ::: $(seq "$N")
"$RCMSIM" sweep-merge --out "$OUT/sweep.csv" "$OUT"/shard_*/sweep.csv
