#!/usr/bin/env bash
# Sets everything up and runs every test:
#   1. the C++ suite (Release, warnings as errors) with CTest, including the find_package consumer
#      and the CLI tests on examples/specs and the broken-spec corpus tests/data/bad;
#   2. the benchmark, once, in its quick mode (a smoke run: figures are printed, not judged);
#   3. the Python package (pip install .) and its pytest suite;
#   4. the C++ suite again under AddressSanitizer + UndefinedBehaviorSanitizer (GCC; every test
#      but the find_package consumer, which builds its own project);
#   5. a bounded libFuzzer run (Clang; FLEXARM_FUZZ_SECONDS, default 60) on the spec parser and
#      the analysis, seeded from examples/specs and tests/data/bad.
# FLEXARM_JOBS sets the build parallelism (default 2); FLEXARM_SKIP="python sanitize fuzz" skips
# stages (for a quick local run; CI runs them all).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${FLEXARM_JOBS:-2}
skip=" ${FLEXARM_SKIP:-} "
start=$(date +%s)
stage() { echo; echo "== $1 ($(( $(date +%s) - start )) s)"; }

./scripts/setup.sh
PY=${PYTHON:-python3}

stage "C++: build (Release, -Werror)"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DFLEXARM_WERROR=ON >/dev/null
cmake --build build/release -j "$jobs"

stage "C++: tests"
ctest --test-dir build/release --output-on-failure -j "$jobs"

if [ -x build/release/apps/flexarm_bench/flexarm_bench ]; then
  stage "benchmark (quick smoke run)"
  build/release/apps/flexarm_bench/flexarm_bench --quick
fi

if [[ "$skip" != *" python "* ]]; then
  stage "Python: pip install . and pytest"
  # no build isolation: setup.sh installed scikit-build-core and pybind11, nothing is fetched here
  "$PY" -m pip install -q --disable-pip-version-check --no-build-isolation .
  FLEXARM_DESIGN="$(pwd)/build/release/apps/flexarm_design" "$PY" -m pytest tests/python -q
fi

if [[ "$skip" != *" sanitize "* ]]; then
  stage "C++: tests under AddressSanitizer + UndefinedBehaviorSanitizer"
  # no -Werror here: GCC 12 reports false -Wmaybe-uninitialized in std::function/std::regex under ASan
  cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLEXARM_WERROR=OFF \
    -DFLEXARM_SANITIZE=address,undefined >/dev/null
  cmake --build build/sanitize -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build/sanitize --output-on-failure -j "$jobs" -E "consumer:"
fi

if [[ "$skip" != *" fuzz "* ]]; then
  stage "fuzz: libFuzzer on the spec parser and analysis (${FLEXARM_FUZZ_SECONDS:-60} s)"
  CXX=clang++ cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DFLEXARM_BUILD_FUZZERS=ON -DFLEXARM_BUILD_TESTS=OFF -DFLEXARM_BUILD_APPS=OFF \
    -DFLEXARM_SANITIZE=address,undefined,fuzzer-no-link >/dev/null
  cmake --build build/fuzz -j "$jobs" --target fuzz_spec
  corpus=build/fuzz/corpus
  rm -rf "$corpus" && mkdir -p "$corpus"
  cp examples/specs/*.json tests/data/bad/* "$corpus"/ 2>/dev/null || true
  build/fuzz/tests/fuzz/fuzz_spec "$corpus" -max_total_time="${FLEXARM_FUZZ_SECONDS:-60}" -timeout=20 \
    -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 2>&1 | tail -n 12
fi

echo
echo "== all tests passed in $(( $(date +%s) - start )) s"
