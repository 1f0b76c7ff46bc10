# shared by the cluster tests: the sweep they shard, and its single-machine reference
# usage (sourced): BINARY SCENARIO_DIR SCRATCH are set by the caller
set -euo pipefail
SWEEP_ARGS=(--param control.beta=-20:-1:4 --param control.v_tissue=0.001:0.1:3log --set 'expect={}')
SCENARIO="$SCENARIO_DIR/paper_replication.yaml"
# exit 4 (a point failed: its row says why) still writes the whole grid
reference_sweep() {
  "$BINARY" sweep "$SCENARIO" --quiet "${SWEEP_ARGS[@]}" --out "$SCRATCH/reference" > /dev/null 2>&1 ||
    [ $? -eq 4 ]
}
skip() {
  echo "SKIPPED: $*"
  exit 77
}
