#!/usr/bin/env bash
# Installs what flexarm needs on a fresh Debian machine (idempotent: installs only what is missing).
#   scripts/setup.sh        the C++ side and the Python side
#   scripts/setup.sh cpp    the C++ side only (what scripts/run_example.sh needs: no Python at all)
#   scripts/setup.sh debs   every Debian package of the first form, no virtual environment
#                           (scripts/test.sh: it makes the venv in the background)
#   Debian: a C++17 compiler, CMake, Eigen 3.4, nlohmann-json, Catch2 2.13, clang + its runtime
#           (libFuzzer and the sanitizers); for the Python side (the test command) also Ninja,
#           python3-venv and python3-dev
#   PyPI:   numpy, scipy, pytest, pybind11 and pybind11-stubgen (both pinned: the generated
#           stubs), scikit-build-core (the bindings and their tests), matplotlib and python-control (test dependencies: the plot and export tests), mypy
#           (stubtest), dask + distributed (the sweep tests on a LocalCluster), tqdm and pyarrow (the
#           sweep's progress bar and Parquet output) -- always into a virtual environment, never
#           into the system interpreter (Debian's own python3 refuses that anyway: PEP 668,
#           EXTERNALLY-MANAGED)
# FLEXARM_VENV is the virtual environment (default build/venv); it is made with ${PYTHON:-python3},
# the python3 first on the PATH unless PYTHON says otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
case "$what" in
  all|cpp|debs) ;;
  *) echo "usage: scripts/setup.sh [cpp|debs]" >&2; exit 2 ;;
esac

debs=(g++ cmake make libeigen3-dev nlohmann-json3-dev catch2 clang libclang-rt-14-dev)
# ninja-build: the test command's generator (scripts/test.sh: it keeps both cores busy)
[ "$what" != cpp ] && debs+=(ninja-build python3-venv python3-dev)
missing=()
for p in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
if [ "$what" != all ]; then
  echo "setup: Debian packages present ($what)"
  exit 0
fi

venv=${FLEXARM_VENV:-build/venv}
base=${PYTHON:-python3}
# a venv whose interpreter no longer runs (its base python moved or was removed) is made anew
if [ -e "$venv" ] && ! "$venv/bin/python" -c "import sys; assert sys.prefix != sys.base_prefix" 2>/dev/null; then
  echo "setup: $venv is not a working virtual environment; making it anew"
  rm -rf "$venv"
fi
if [ ! -e "$venv" ]; then
  echo "setup: making the virtual environment $venv with $(command -v "$base") ($("$base" -V 2>&1))"
  mkdir -p "$(dirname "$venv")"
  "$base" -m venv "$venv"
fi
PY="$venv/bin/python"

pymissing=()
for m in numpy scipy pytest scikit_build_core matplotlib control mypy dask distributed tqdm pyarrow; do
  "$PY" -c "import $m" 2>/dev/null || pymissing+=("${m//_/-}")
done
# pinned: pybind11 writes the extension's signatures and pybind11-stubgen the stubs made from
# them, so the generated _core.pyi is the same on every machine only with the versions that
# scripts/generate_stubs.py names (tests/python/test_stubs.py runs it in its --check mode)
pins=$("$PY" scripts/generate_stubs.py --pins)  # (set -e: a failure here stops the setup)
for pin in $pins; do
  "$PY" -c "import importlib.metadata as m, sys; sys.exit(m.version('${pin%%==*}') != '${pin##*==}')" 2>/dev/null ||
    pymissing+=("$pin")
done
if [ ${#pymissing[@]} -gt 0 ]; then
  echo "setup: installing Python packages into $venv: ${pymissing[*]}"
  PIP_REQUIRE_VIRTUALENV=1 "$PY" -m pip install -q --disable-pip-version-check "${pymissing[@]}"
fi
echo "setup: dependencies present (Python: $PY)"
