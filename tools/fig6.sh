#!/usr/bin/env bash
# Reproduces the paper's Fig. 6 (effect of the controller gains on the errors) as two parameter
# sweeps of scenarios/paper_replication.yaml (kinematic plant, 0.1 s sample time):
#   (a) control.beta (1/s) against control.v_tissue (m/s, log-spaced)
#   (b) control.lambda (1/s) against control.approach_gain (1/s, log-spaced)
# Each sweep writes OUT/<a|b>/sweep.csv and the heatmaps heatmap_path_error_std_m.png and
# heatmap_rcm_error_max_m.png (errors in um). Most points fail the scenario's `expect`
# thresholds (status 4): they are recorded and drawn all the same.
#
# Usage: tools/fig6.sh [--rcmsim PATH] [--out DIR] [--jobs N] [--docs]
#   --rcmsim PATH  the rcmsim executable (default: rcmsim on PATH, else build/rcmsim)
#   --out DIR      output folder (default: runs/fig6); existing files in it are overwritten
#   --jobs N       worker threads per sweep (default: all cores)
#   --docs         also copy the four heatmaps to docs/img/fig6_<a|b>_<metric>.png
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rcmsim=""
out="runs/fig6"
jobs=""
docs=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rcmsim) rcmsim="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --docs) docs=1; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "fig6.sh: unknown argument '$1' (see --help)" >&2; exit 1 ;;
  esac
done
if [[ -z "$rcmsim" ]]; then
  if command -v rcmsim >/dev/null 2>&1; then
    rcmsim="$(command -v rcmsim)"
  else
    rcmsim="$root/build/rcmsim"
  fi
fi
if [[ ! -x "$rcmsim" ]]; then
  echo "fig6.sh: no rcmsim executable at '$rcmsim' (build it or pass --rcmsim)" >&2
  exit 1
fi

scenario="$root/scenarios/paper_replication.yaml"
jobs_arg=()
[[ -n "$jobs" ]] && jobs_arg=(--jobs "$jobs")

# (a) beta from -20 to -1 1/s (20 values; beta*period >= -2 keeps the Euler loop stable) against
# v_tissue from 1 mm/s to 0.1 m/s (21 log-spaced values), the paper's ranges
"$rcmsim" sweep "$scenario" --quiet "${jobs_arg[@]}" \
  --param control.beta=-20:-1:20 --param control.v_tissue=0.001:0.1:21log --out "$out/a"

# (b) lambda from 1 to 20 1/s (20 values; lambda*period = 2 is the stability limit) against the
# approach gain from 0.1 to 10 1/s (21 log-spaced values)
"$rcmsim" sweep "$scenario" --quiet "${jobs_arg[@]}" \
  --param control.lambda=1:20:20 --param control.approach_gain=0.1:10:21log --out "$out/b"

if [[ "$docs" == 1 ]]; then
  mkdir -p "$root/docs/img"
  for s in a b; do
    for m in path_error_std_m rcm_error_max_m; do
      cp "$out/$s/heatmap_$m.png" "$root/docs/img/fig6_${s}_$m.png"
    done
  done
  echo "fig6.sh: heatmaps copied to docs/img/fig6_*.png"
fi
