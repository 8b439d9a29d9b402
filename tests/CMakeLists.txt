find_package(Catch2 2.13 REQUIRED)
include(${Catch2_DIR}/Catch.cmake)

# One test file per concept, tests/<area>/<concept>.test.cpp, all in one executable.
file(GLOB_RECURSE FLEXARM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
# design/long_double.test.cpp instantiates the whole design loop (the modal fit, the SVD, the
# placement) for long double in the test itself, since libflexarm compiles it for double only:
# the longest test file (221 s of CPU in release in the eighth session, 253 s on a loaded
# machine in the ninth; 287 s of wall time in the last sanitizer build's Ninja log). The
# sanitizer tree of scripts/test.sh leaves it out (OFF): there the same templates run for double
# under ASan/UBSan in the other design tests, and the release tree compiles and runs this file.
# The other tests' long-double parts (references for the double results: the chain, the root
# search and the responses in long double, which libflexarm compiles) stay in both trees.
option(FLEXARM_TEST_LONG_DOUBLE_DESIGN "Compile and run the design loop in long double (tests/design/long_double.test.cpp)" ON)
if(NOT FLEXARM_TEST_LONG_DOUBLE_DESIGN)
  list(REMOVE_ITEM FLEXARM_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/design/long_double.test.cpp)
endif()
# support/fe_model.cpp first: Ninja starts the files in this order, and the FE model is one of the
# longest (42 s under the sanitizers); listed last, it compiled alone at the end of the sanitizer
# build for 30 s while the other core had nothing left to do (tenth session's clean runs).
add_executable(flexarm_tests support/fe_model.cpp main.cpp ${FLEXARM_TEST_SOURCES})
target_link_libraries(flexarm_tests PRIVATE flexarm::flexarm flexarm::io Catch2::Catch2)
target_include_directories(flexarm_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(flexarm_tests PRIVATE
  FLEXARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLEXARM_DESIGN_EXE="$<$<TARGET_EXISTS:flexarm_design>:$<TARGET_FILE:flexarm_design>>")
flexarm_project_warnings(flexarm_tests)

# Compile time. Nearly all of it is the same Eigen/flexarm templates (the SVD, the eigen-solvers,
# the modal fit, the placement and the design loop for complex matrices) instantiated again in
# each test file that reaches them.
# - FLEXARM_TEST_UNITY: groups of test files that instantiate the same templates are compiled
#   as one translation unit each, so that each of those templates is instantiated once per group
#   (the groups below): the design group (the files that reach the design loop's templates and
#   the finite-element reference model), the closed loops of designs, the JSON files. All
#   test files in one unit would be cheaper still, but they share helper names in their anonymous
#   namespaces (kPi, error_of, to_ld, ...): a unity build of them is ambiguous at best and a silent
#   change of overload at worst. A file in a group must not declare a name that another file of
#   the group declares too (the compiler reports a redefinition or an ambiguous call), or it keeps
#   its declarations in a namespace of its own (the JSON group).
# - tests/support/fe_model.cpp: the finite-element reference model (Eigen's generalized
#   eigen-solver, RealQZ) compiled once; tests/support/fe_model.hpp declares it extern.
# - FLEXARM_TEST_PCH: the third-party headers and the umbrella header are precompiled once and not
#   parsed again for each test file.
# Files that must see their own header first (a header that "compiles on its own", a file that
# "includes nothing" else) and main.cpp (Catch2's main, CATCH_CONFIG_MAIN) get neither.
option(FLEXARM_TEST_UNITY "Compile groups of C++ test files that share templates as one translation unit each" ON)
option(FLEXARM_TEST_PCH "Precompiled headers for the C++ test files" ON)
set(flexarm_alone ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
foreach(file IN LISTS FLEXARM_TEST_SOURCES)
  file(STRINGS ${file} alone REGEX "compiles on its own|includes nothing")
  if(alone)
    list(APPEND flexarm_alone ${file})
  endif()
endforeach()
set_source_files_properties(${flexarm_alone} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON)
# main.cpp is Catch2's implementation (the session, the reporters, the command line), no numerics:
# at -O0 it compiles in a third to a half of the time (22 s of CPU at -O3, 49 s at -O1 under the
# sanitizers), and its speed does not matter. Still instrumented by ASan/UBSan in the sanitizer
# build (at -O0 every access is checked, none is optimised away). A source's options come last on
# the command line, so this -O0 wins over the build type's level.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/main.cpp PROPERTIES COMPILE_OPTIONS -O0)
# design/long_double.test.cpp instantiates the whole design loop (modal fit, SVD, placement) for
# long double, which libflexarm does not compile: the longest test file by far (221 s of CPU
# with the PCH at -O3 in release). It keeps the target's level and the PCH: without the PCH, at
# -O0, it took 392 s in a clean Ninja build (and 324 s against 405 s at -O3 standalone, both
# without the PCH), so the instantiation of the templates, not the optimiser, is its cost.
if(FLEXARM_TEST_UNITY)
  set_target_properties(flexarm_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  # files without a group are compiled one by one, as without FLEXARM_TEST_UNITY
  function(flexarm_test_group group)
    foreach(file IN LISTS ARGN)
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${file}.test.cpp)
        set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/${file}.test.cpp PROPERTIES UNITY_GROUP ${group})
      endif()
    endforeach()
  endfunction()
  flexarm_test_group(design design/design_loop control/pole_placement modal/modal_model design/observer chain/fe_comparison)
  # The closed loops of the design results: the static output feedback, the design summary and
  # the compensated plant. After the design group they were the three heaviest files compiled on
  # their own (40, 37 and 32 s of wall time in the eighth session's release Ninja log; together,
  # with the FE model in support/fe_model.cpp, 75 s of CPU on a loaded machine). A group of their
  # own rather than more files in the design group: two units of about the same length keep both
  # cores busy at the end of a build.
  flexarm_test_group(closed_loop design/design_summary design/static_output plant/compensator)
  # The JSON files: the spec, study and report parsers' tests and the command-line tests read and
  # write JSON (nlohmann::json's parser and serializer, instantiated once per unit): 54 s of CPU
  # in release for the group, 103 s for its eight files compiled one by one (same machine, same
  # load). Each file
  # keeps its declarations in a namespace of its own (cli_test, spec_test, ...), so no helper of
  # one (kExe, error_of, run_cli, ...) meets another's, and its using-directives stay its own.
  flexarm_test_group(json apps/cli apps/design_report_cli apps/response_cli apps/robustness_cli
                     io/report io/response_spec io/spec sizing/sizing_spec)
endif()
if(FLEXARM_TEST_PCH)
  target_precompile_headers(flexarm_tests PRIVATE
    <algorithm> <cmath> <complex> <functional> <string> <vector>
    <Eigen/Dense> <Eigen/Eigenvalues> <Eigen/SVD> <catch2/catch.hpp> <flexarm/flexarm.hpp>)
endif()

# --warn NoTests: a test whose name matches no test case fails (exit 2) instead of passing with
# "No tests ran". catch_discover_tests splits a test case name at a ';' (a CMake list), and the
# pieces match nothing: eight test cases named with a ';' had passed that way without running
# (found in the tenth session; one of them failed when run).
catch_discover_tests(flexarm_tests TEST_PREFIX "cpp:" EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 600)

# find_package(flexarm) from an installed tree, by a separate consumer project.
add_test(NAME consumer:find_package
  COMMAND ${CMAKE_COMMAND}
    -DFLEXARM_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DFLEXARM_LIBRARY=${FLEXARM_BUILD_LIBRARY}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer:find_package PROPERTIES TIMEOUT 600)

# No header includes one from a later step of the method (scripts/check_layering.py); the
# fixture with an upward edge proves that the check can fail.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME layering:include_graph COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
                                               ${PROJECT_SOURCE_DIR}/include)
  add_test(NAME layering:rejects_upward_edge COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
                                                     ${CMAKE_CURRENT_SOURCE_DIR}/data/layering_upward)
  set_tests_properties(layering:rejects_upward_edge PROPERTIES PASS_REGULAR_EXPRESSION "chain/chain.hpp \\(chain\\) includes flexarm/design/loop.hpp \\(design\\): an upward edge")
endif()
