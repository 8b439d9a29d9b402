#!/usr/bin/env bash
# Sets everything up, builds flexarm_design and runs the paper's example (Fig. 4-1).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j "${FLEXARM_JOBS:-2}" --target flexarm_design
./build/release/apps/flexarm_design/flexarm_design analyze examples/specs/book_majette_fig4_1.json
