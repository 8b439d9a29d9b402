#!/usr/bin/env bash
# Installs what flexarm needs on a fresh Debian machine (idempotent: installs only what is missing).
#   Debian: a C++17 compiler, CMake, Eigen 3.4, nlohmann-json, Catch2 2.13, clang + its runtime
#           (libFuzzer and the sanitizers)
#   PyPI:   numpy, scipy, pytest, pybind11, scikit-build-core (the Python bindings and tests)
set -euo pipefail

debs=(g++ cmake make libeigen3-dev nlohmann-json3-dev catch2 clang libclang-rt-14-dev python3-dev)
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

PY=${PYTHON:-python3}
pymissing=()
for m in numpy scipy pytest pybind11 scikit_build_core; do
  "$PY" -c "import $m" 2>/dev/null || pymissing+=("${m//_/-}")
done
if [ ${#pymissing[@]} -gt 0 ]; then
  echo "setup: installing Python packages: ${pymissing[*]}"
  "$PY" -m pip install -q --disable-pip-version-check "${pymissing[@]}"
fi
echo "setup: dependencies present"
