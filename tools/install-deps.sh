#!/bin/sh
# Installs the Debian 12 packages rcmsim needs, and nothing else.
# Idempotent: when every package is already installed it only checks and exits (well under 1 s).
# Needs root (or sudo) only when something is missing.
# --fuzz adds clang and its runtime (libFuzzer), for a -DRCMSIM_FUZZ=ON build (docs/hardening.md).
# --tests adds what only the test suite uses: Debian's chromium, which renders report.html
#   headless in report_page_test; slurm-wlm, munge and parallel, for the cluster tests that run
#   docs/sweeps.md's recipes (each test is skipped, saying so, without its packages);
#   python3-pytest and python3-matplotlib, for the Python package's tests and examples; procps
#   (ps, pgrep), with which a hardening test finds ffmpeg's process group; xvfb, xauth and
#   xdotool, with which the viewer's tests (ctest -L gui) drive its window on a virtual display
#   (xvfb-run also runs `rcmsim view` on a machine without a screen).
# pybind11-dev, python3-dev and python3-numpy build the Python package (docs/python.md);
# libglfw3-dev (and Mesa's GLX driver, libgl1-mesa-dri) the viewer, rcmsim-view (docs/viewer.md).
set -eu

PACKAGES="build-essential cmake pkg-config git
libmujoco-dev libeigen3-dev liburdfdom-dev libyaml-cpp-dev libosmesa6-dev liblodepng-dev
libgtest-dev googletest libbenchmark-dev ffmpeg python3 gnuplot-nox fonts-dejavu-core
pybind11-dev python3-dev python3-numpy libglfw3-dev libgl1-mesa-dri"
for arg in "$@"; do
  case "$arg" in
    --fuzz) PACKAGES="$PACKAGES clang libclang-rt-14-dev" ;;
    --tests) PACKAGES="$PACKAGES chromium slurm-wlm munge parallel python3-pytest python3-matplotlib procps xvfb xauth xdotool" ;;
    *) echo "install-deps: unknown option $arg (expected --fuzz or --tests)" >&2; exit 1 ;;
  esac
done

missing=""
for p in $PACKAGES; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  case "$status" in
    *"install ok installed"*) ;;
    *) missing="$missing $p" ;;
  esac
done

if [ -z "$missing" ]; then
  echo "install-deps: all packages present"
  exit 0
fi

echo "install-deps: installing:$missing"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
