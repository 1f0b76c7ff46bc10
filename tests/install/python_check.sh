#!/usr/bin/env bash
# usage: python_check.sh <cmake> <build dir> <scratch dir> <python3> <site dir> <scenario>
# Installs <build dir> into <scratch dir>/prefix and imports the installed rcmsim package from
# there with <python3>: its version, its models (the installed ones) and a short run.
set -euo pipefail
cmake_bin=$1 build_dir=$2 scratch=$3 python=$4 site=$5 scenario=$6
rm -rf "$scratch"
mkdir -p "$scratch"
"$cmake_bin" --install "$build_dir" --prefix "$scratch/prefix" > "$scratch/install.log"
cd "$scratch"
PYTHONPATH="$scratch/prefix/$site" "$python" - "$scratch/prefix" "$scenario" <<'PY'
import os, sys
import rcmsim
prefix, scenario = sys.argv[1], sys.argv[2]
assert rcmsim.__file__.startswith(prefix), rcmsim.__file__
assert rcmsim.model_dir() == os.path.join(prefix, "share", "rcmsim", "models"), rcmsim.model_dir()
r = rcmsim.run(rcmsim.load_scenario(scenario, {"duration": 0.5}))
assert r.completed and len(r.timeseries["t_s"]) == 501, r
print("installed rcmsim", rcmsim.__version__, "ran", r.metrics["control_steps"], "steps")
PY
