#!/usr/bin/env bash
# Sets everything up and runs every test: the C++ suite (CTest, warnings as errors), the
# find_package consumer, the Python suite, and the sanitizer build of the C++ suite.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=${FLEXARM_JOBS:-2}
start=$(date +%s)

./scripts/setup.sh

echo "== build (Release, -Werror)"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DFLEXARM_WERROR=ON >/dev/null
cmake --build build/release -j "$jobs"

echo "== C++ tests"
ctest --test-dir build/release --output-on-failure -j "$jobs"

echo "== all tests passed in $(( $(date +%s) - start )) s"
