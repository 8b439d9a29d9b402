find_package(Catch2 2.13 REQUIRED)
include(${Catch2_DIR}/Catch.cmake)

# One test file per concept, tests/<area>/<concept>.test.cpp, all in one executable.
file(GLOB_RECURSE FLEXARM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
add_executable(flexarm_tests main.cpp ${FLEXARM_TEST_SOURCES})
target_link_libraries(flexarm_tests PRIVATE flexarm::flexarm flexarm::io Catch2::Catch2)
target_include_directories(flexarm_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(flexarm_tests PRIVATE
  FLEXARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLEXARM_DESIGN_EXE="$<$<TARGET_EXISTS:flexarm_design>:$<TARGET_FILE:flexarm_design>>")
flexarm_project_warnings(flexarm_tests)
catch_discover_tests(flexarm_tests TEST_PREFIX "cpp:" PROPERTIES TIMEOUT 600)

# find_package(flexarm) from an installed tree, by a separate consumer project.
add_test(NAME consumer:find_package
  COMMAND ${CMAKE_COMMAND}
    -DFLEXARM_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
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
