#!/usr/bin/env bash
# Sets everything up and runs every test:
#   1. the C++ suite (Release, warnings as errors) with CTest, including the find_package consumer
#      and the CLI tests on examples/specs and the broken-spec corpus tests/data/bad;
#   2. the benchmark, once, in its quick mode (a smoke run: figures are printed, not judged);
#   3. the Python package (pip install . into the virtual environment build/venv), its pytest
#      suite (a skipped test fails the stage: FLEXARM_ALLOW_SKIPS, see tests/python/conftest.py),
#      which runs mypy's stubtest on the extension's stubs (tests/python/test_stubs.py);
#   4. the C++ suite again under AddressSanitizer + UndefinedBehaviorSanitizer (Clang, -O1 -g1,
#      UBSan without its alignment, null and pointer-overflow checks: see build_sanitize;
#      every test but the find_package consumer, which builds its own project, and the design
#      loop in long double, tests/design/long_double.test.cpp, whose templates the other design
#      tests run for double there: FLEXARM_TEST_LONG_DOUBLE_DESIGN=OFF, see tests/CMakeLists.txt);
#   5. a bounded libFuzzer run (Clang; FLEXARM_FUZZ_SECONDS of fuzzing, default 60, on all the
#      cores) on the spec parser and
#      the analysis, seeded from examples/specs and tests/data/bad (header-only: no libflexarm);
#   6. Debian's own /usr/bin/python3 first on the PATH (PEP 668, EXTERNALLY-MANAGED): setup.sh
#      into a second venv (run in the background from the start: it is mostly downloads), the
#      built wheel and the quick Python tests in it, and scripts/run_example.sh.
# The builds of stages 4 and 5 start at once in the background at nice 19 (logs in
# build/sanitize-build.log and build/fuzz-build.log); their stages wait for them.
# FLEXARM_JOBS sets the build parallelism (default 2); FLEXARM_SKIP="python sanitize fuzz
# debian-python" skips stages (for a quick local run; CI runs them all). ccache is used when it
# is installed. Each stage line shows the wall time so far and the CPU time (user+sys) of the
# previous stage, which is what to compare on a busy machine.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${FLEXARM_JOBS:-2}
skip=" ${FLEXARM_SKIP:-} "
start=$(date +%s)
last_cpu=0
last_name=""
stage() {
  # user+sys of this shell's finished children (the builtin runs in this shell, not a subshell)
  local now
  times >build/.times
  now=$(tail -n 1 build/.times | awk '{ n = 0; for (i = 1; i <= 2; i++) { split($i, p, /[ms]/); n += p[1] * 60 + p[2] } printf "%d", n }')
  [ -n "$last_name" ] && echo "-- $last_name: $(( now - last_cpu )) s CPU"
  last_cpu=$now; last_name=$1
  echo; echo "== $1 ($(( $(date +%s) - start )) s)"
}
wants() { [[ "$skip" != *" $1 "* ]]; }

mkdir -p build
# The Debian packages first (apt takes one lock at a time); the virtual environment and its
# Python packages in the background: mostly downloads, which the C++ build need not wait for.
# The Python stage waits for them (log: build/setup-python.log).
./scripts/setup.sh debs
venv=${FLEXARM_VENV:-build/venv}
PY="$venv/bin/python"
# every Python package goes into the venv: a pip that is not in one refuses to install
export PIP_REQUIRE_VIRTUALENV=1 PIP_DISABLE_PIP_VERSION_CHECK=1
./scripts/setup.sh >build/setup-python.log 2>&1 &
setup_pid=$!
# setup_done: waits (once) for the venv's set-up; stops the command with its log when it failed
setup_done() {
  if [ -n "$setup_pid" ]; then
    wait "$setup_pid" || { cat build/setup-python.log; echo "test: scripts/setup.sh failed (log above)" >&2; exit 1; }
    setup_pid=""
    tail -n 1 build/setup-python.log
    "$PY" -c "import sys; assert sys.prefix != sys.base_prefix, sys.prefix" ||
      { echo "test: $PY is not a virtual environment" >&2; exit 1; }
  fi
}

debian_pid=""
if wants debian-python && wants python && [ -x /usr/bin/python3 ]; then
  mkdir -p build
  # the check of item 6 starts now: it waits on the network, not on the cores
  (PATH=/usr/bin:$PATH FLEXARM_VENV=build/venv-debian ./scripts/setup.sh) >build/venv-debian.log 2>&1 &
  debian_pid=$!
fi

# ccache (when installed): CMake reads CMAKE_CXX_COMPILER_LAUNCHER from the environment when it
# configures a build tree, so the consumer project and pip's build of the extension use it too
if command -v ccache >/dev/null && [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(pwd)}
fi

# Ninja when installed (setup.sh installs it): it compiles a target's files while the libraries
# that target links are still being built, so libflexarm's one long translation unit does not
# leave the other core idle (Makefiles start on a target only once everything it links is built).
# A build tree that exists keeps the generator it was made with (CMake refuses to switch).
generator() {
  if [ -f "$1/CMakeCache.txt" ]; then sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$1/CMakeCache.txt"
  elif command -v ninja >/dev/null; then echo Ninja
  else echo "Unix Makefiles"; fi
}
# pip's build of the extension (scikit-build-core: Ninja when installed, else Makefiles, which
# it would run one file at a time) and the consumer test's build
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$jobs}

# The sanitizer and fuzz builds start now, in the background at the lowest priority (nice 19):
# they take the cores whenever the stages in front leave one idle (the release build's last
# long translation units and links, the single-threaded parts of the Python stage, ctest's
# tail) and give them back at once otherwise, so the stages in front run at nearly full speed.
# The builds are the same as in the foreground; their stages below wait for them, print the
# tail of their logs, and stop the command with the whole log when one failed.
build_sanitize() {
  # Clang, not GCC: the same sanitizers, and the release stage already builds with GCC (its
  # warnings as errors), so two compilers see the code. Clang 14 compiles the library's double
  # instantiations (src/instantiations/double.cpp, the longest file of the build) with these
  # flags in 259 s of CPU, GCC 12 in 414 s (twelfth session; GCC's front end alone takes 238 s
  # there, Clang's 62 s). A tree configured with another compiler is made again from scratch.
  # -O1 -g1: ASan's usual level (every access still checked; line tables for the reports) at a
  # third of the compile time of -O2 -g. Only what ctest runs: the tests and the CLI they call.
  # No -Werror here: the release stage has it; sanitizer instrumentation brings its own warnings.
  # Without the long-double design test (its templates run for double here; the release stage
  # compiles and runs it): its longest test file, about 250 s of CPU of some 1600.
  # Three of UBSan's checks are left out: alignment, null and pointer-overflow instrument every
  # pointer use and cost 38 % of the compile time (one test file: 89 s of CPU with them, 55 s
  # without, in the tenth session). What they would see is still caught: a null or misaligned
  # dereference faults, and ASan reports the fault with its stack; an access through an
  # overflowed pointer is outside every object, which ASan checks. Lost: a null reference bound
  # or a member called on null without an access, misaligned scalar accesses (harmless on x86).
  # Every other UBSan check stays (integer overflow, shifts, float-cast-overflow, bounds, enum,
  # bool, return, unreachable, ...), and ASan's use-after-scope, which catches Eigen expressions
  # that outlive their temporaries, although dropping it would save another third.
  if [ -f build/sanitize/CMakeCache.txt ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang' build/sanitize/CMakeCache.txt; then
    rm -rf build/sanitize
  fi
  CXX=clang++ cmake -G "$(generator build/sanitize)" -S . -B build/sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
    -DFLEXARM_WERROR=OFF -DFLEXARM_BUILD_APPS=ON -DFLEXARM_SANITIZE=address,undefined \
    -DFLEXARM_SANITIZE_EXCLUDE=alignment,null,pointer-overflow -DFLEXARM_TEST_LONG_DOUBLE_DESIGN=OFF &&
    cmake --build build/sanitize -j "$jobs" --target flexarm_tests flexarm_design
}
build_fuzz() {
  # header-only (FLEXARM_BUILD_LIBRARY=OFF): the fuzzer reaches the parser and the analysis, whose
  # templates its own files instantiate; libflexarm would add the design loop and the placement
  CXX=clang++ cmake -G "$(generator build/fuzz)" -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
    -DFLEXARM_BUILD_FUZZERS=ON -DFLEXARM_BUILD_TESTS=OFF -DFLEXARM_BUILD_APPS=OFF -DFLEXARM_BUILD_LIBRARY=OFF \
    -DFLEXARM_SANITIZE=address,undefined,fuzzer-no-link &&
    cmake --build build/fuzz -j "$jobs" --target fuzz_spec
}
# One after the other (two builds at once would hold four compilers in memory). The exit code
# says which failed: 1 the sanitizer build, 2 the fuzz build.
background_pid=""
if wants sanitize || wants fuzz; then
  # its own process group (set -m), so that a failure in front stops the whole build with it
  set -m
  (
    renice -n 19 -p "$BASHPID" >/dev/null
    if wants sanitize; then build_sanitize >build/sanitize-build.log 2>&1 || exit 1; fi
    if wants fuzz; then build_fuzz >build/fuzz-build.log 2>&1 || exit 2; fi
  ) &
  background_pid=$!
  set +m
  trap '[ -z "$background_status" ] && kill -- "-$background_pid" 2>/dev/null; true' EXIT
fi
background_status=""
# background_done CODE LOG: waits (once) for the background builds; stops the command with LOG
# when the build that exits with CODE failed, or when the background job died otherwise
background_done() {
  if [ -z "$background_status" ]; then
    background_status=0
    wait "$background_pid" || background_status=$?
  fi
  if [ "$background_status" = "$1" ] || { [ "$background_status" != 0 ] && [ "$background_status" != 1 ] && [ "$background_status" != 2 ]; }; then
    cat "$2"; echo "test: the background build failed with status $background_status (log above: $2)" >&2; exit 1
  fi
  tail -n 1 "$2"
}

stage "C++: build (Release, -Werror)"
cmake -G "$(generator build/release)" -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DFLEXARM_WERROR=ON >/dev/null
cmake --build build/release -j "$jobs"

stage "C++: tests"
ctest --test-dir build/release --output-on-failure -j "$jobs"

if [ -x build/release/apps/flexarm_bench/flexarm_bench ]; then
  stage "benchmark (quick smoke run)"
  build/release/apps/flexarm_bench/flexarm_bench --quick
fi

if wants python; then
  stage "Python: pip install . (venv $venv) and pytest (with stubtest)"
  setup_done
  # no build isolation: setup.sh installed scikit-build-core and pybind11, nothing is fetched here;
  # -Werror as in the C++ release build. The extension links the release build's libflexarm and
  # flexarm::io (FLEXARM_PREBUILT_DIR, see CMakeLists.txt) instead of compiling them again; a
  # plain `pip install .` compiles its own.
  pyopts=(--no-build-isolation --config-settings=cmake.define.FLEXARM_WERROR=ON
          "--config-settings=cmake.define.FLEXARM_PREBUILT_DIR=$(pwd)/build/release")
  "$PY" -m pip install -q "${pyopts[@]}" .
  FLEXARM_NO_SKIPS=1 FLEXARM_DESIGN="$(pwd)/build/release/apps/flexarm_design" \
    "$PY" -m pytest tests/python -q -rs -p no:cacheprovider
fi

if wants sanitize; then
  stage "C++: tests under AddressSanitizer + UndefinedBehaviorSanitizer (build started in the background)"
  background_done 1 build/sanitize-build.log
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build/sanitize --output-on-failure -j "$jobs" -E "consumer:"
fi

if wants fuzz; then
  stage "fuzz: libFuzzer on the spec parser and analysis (${FLEXARM_FUZZ_SECONDS:-60} s over $jobs workers; build started in the background)"
  background_done 2 build/fuzz-build.log
  corpus=build/fuzz/corpus
  rm -rf "$corpus" && mkdir -p "$corpus"
  cp examples/specs/*.json tests/data/bad/* "$corpus"/ 2>/dev/null || true
  # libFuzzer's fork mode, one worker per job sharing the corpus: FLEXARM_FUZZ_SECONDS of fuzzing
  # in all, in that time divided by the jobs. Like a single-process run it stops with a non-zero
  # status on the first crash, timeout or out-of-memory (fork mode ignores the last two unless told)
  fuzz_seconds=${FLEXARM_FUZZ_SECONDS:-60}
  build/fuzz/tests/fuzz/fuzz_spec "$corpus" -fork="$jobs" -ignore_timeouts=0 -ignore_ooms=0 \
    -max_total_time=$(( (fuzz_seconds + jobs - 1) / jobs )) -timeout=20 -rss_limit_mb=4096 -max_len=65536 \
    -print_final_stats=1 2>&1 | grep -v "NEW_FUNC" | tail -n 12
fi

if [ -n "$debian_pid" ]; then
  stage "Debian's /usr/bin/python3 first on the PATH: setup.sh, the wheel in its venv, run_example.sh"
  wait "$debian_pid" || { cat build/venv-debian.log; echo "test: setup.sh failed with Debian's python3" >&2; exit 1; }
  tail -n 3 build/venv-debian.log
  dpy=build/venv-debian/bin/python
  "$dpy" -c "import sys; assert sys.prefix != sys.base_prefix and sys.base_prefix == '/usr', (sys.prefix, sys.base_prefix)"
  # the wheel of the Python stage (its build tree is kept: nothing is compiled again) when Debian's
  # python has the same tag; else pip builds it for that python
  rm -rf build/wheels
  "$PY" -m pip wheel -q --no-deps "${pyopts[@]}" -w build/wheels .
  wheel=$(ls build/wheels/pyflexarm-*.whl)
  if "$dpy" -m pip install -q --no-deps --force-reinstall "$wheel" 2>/dev/null; then :; else
    "$dpy" -m pip install -q "${pyopts[@]}" .
  fi
  FLEXARM_NO_SKIPS=1 FLEXARM_DESIGN="$(pwd)/build/release/apps/flexarm_design" \
    "$dpy" -m pytest -q -p no:cacheprovider -m "not slow" tests/python/test_api.py tests/python/test_plot.py
  PATH=/usr/bin:$PATH ./scripts/run_example.sh
fi

setup_done  # also when the Python stage was skipped: setup.sh is part of the command
stage "done"
echo
echo "== all tests passed in $(( $(date +%s) - start )) s"
