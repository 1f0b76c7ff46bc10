#!/usr/bin/env bash
# usage: install_check.sh <cmake> <build dir> <consumer source dir> <scratch dir> <executable> [ARGS...]
# Installs <build dir> into <scratch dir>/prefix, builds the consumer against it and runs
# <executable> (a target of the consumer) with ARGS.
set -euo pipefail
cmake_bin=$1 build_dir=$2 consumer_src=$3 scratch=$4 executable=$5
shift 5
rm -rf "$scratch"
mkdir -p "$scratch"
"$cmake_bin" --install "$build_dir" --prefix "$scratch/prefix" > "$scratch/install.log"
# an empty default prefix path keeps the build tree's own package registry out of the search
"$cmake_bin" -S "$consumer_src" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_BUILD_TYPE=Release
"$cmake_bin" --build "$scratch/build" -j2
"$scratch/build/$executable" "$@"
