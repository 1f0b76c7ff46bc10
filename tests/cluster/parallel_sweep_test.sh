#!/usr/bin/env bash
# docs/sweeps.md's GNU parallel recipe (tools/cluster/parallel_sweep.sh): 3 shards run by
# parallel and merged give, byte for byte, the file of one sweep of the same grid.
# usage: parallel_sweep_test.sh BINARY SCENARIO_DIR TOOLS_DIR SCRATCH   (exit 77: skipped)
BINARY=$1 SCENARIO_DIR=$2 TOOLS_DIR=$3 SCRATCH=$4
source "$(dirname "$0")/cluster_common.sh"
command -v parallel > /dev/null || skip "GNU parallel not installed (Debian package parallel; tools/install-deps.sh --tests)"
rm -rf "$SCRATCH" && mkdir -p "$SCRATCH"
reference_sweep
RCMSIM="$BINARY" "$TOOLS_DIR/cluster/parallel_sweep.sh" 3 "$SCRATCH/parallel" "$SCENARIO" "${SWEEP_ARGS[@]}"
cmp "$SCRATCH/reference/sweep.csv" "$SCRATCH/parallel/sweep.csv"
rows=$(grep -c . "$SCRATCH/parallel/sweep.csv")
echo "parallel: 3 shards merged into $rows lines, identical to the single sweep"
[ "$rows" -eq 18 ]  # line 1, 4 identity lines (scenario, 2 axes, --set), the header, 12 points
