#!/bin/sh
# The live viewer's speed on this machine (docs/performance.md, docs/viewer.md): `rcmsim view`
# runs a scenario in a 1280x720 window under Xvfb (Mesa's llvmpipe, software OpenGL) to its
# end, paced to real time, and prints its own frame statistics. It exits 1 when the window drew
# fewer than MIN_FPS frames a second or the run fell behind real time (under 0.98x).
#   bench/viewer_speed.sh BUILD/rcmsim [SCENARIO.yaml] [MIN_FPS]
set -eu
rcmsim=${1:?usage: viewer_speed.sh BUILD/rcmsim [SCENARIO.yaml] [MIN_FPS]}
scenario=${2:-$(dirname "$0")/../scenarios/default.yaml}
min_fps=${3:-30}
command -v xvfb-run >/dev/null || { echo "viewer_speed: xvfb-run is missing (tools/install-deps.sh --tests)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
xvfb-run -a -s "-screen 0 1600x900x24" "$rcmsim" view "$scenario" --size 1280x720 --close-at-end --no-plots \
  --out "$out/run" >"$out/log" 2>&1 || true
line=$(grep '^view: drew ' "$out/log" || true)
[ -n "$line" ] || { cat "$out/log" >&2; echo "viewer_speed: the viewer printed no frame statistics" >&2; exit 2; }
echo "$line"
lscpu 2>/dev/null | grep -m1 'Model name' || true
echo "$line" | awk -v min="$min_fps" '{
  fps = $8; sub(/\(/, "", fps); rt = $13; sub(/\(/, "", rt); sub(/x/, "", rt)
  ok = (fps + 0 >= min && rt + 0 >= 0.98)
  printf "viewer_speed: %.1f frames/s (need >= %d), %.2fx real time (need >= 0.98): %s\n", fps, min, rt, ok ? "ok" : "TOO SLOW"
  exit ok ? 0 : 1 }'
