#!/usr/bin/env bash
# Sets up the C++ side (scripts/setup.sh cpp: no Python is needed here), builds flexarm_design
# and runs the paper's example (Fig. 4-1): its eigenvalues, then the design loop for the three cases of Table 4-1 (Table 4-2). Reports go to
# build/reports/*.json; progress lines go to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh cpp
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j "${FLEXARM_JOBS:-2}" --target flexarm_design
exe=build/release/apps/flexarm_design
mkdir -p build/reports
"$exe" analyze examples/specs/book_majette_fig4_1.json -o build/reports/fig4_1_analysis.json
status=0
for c in case1_stiff case2_flexible case3_floppy; do
  "$exe" design "examples/specs/$c.json" -o "build/reports/$c.json" || status=$?
done
echo "reports written to build/reports/"
exit $status
