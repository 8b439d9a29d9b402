cmake_minimum_required(VERSION 3.16)
project(flexarm VERSION 0.1.0 DESCRIPTION "Controller design for flexible arms (Book & Majette 1983)" LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(FLEXARM_TOP_LEVEL ON)
else()
  set(FLEXARM_TOP_LEVEL OFF)
endif()

option(FLEXARM_BUILD_TESTS "Build the C++ tests" ${FLEXARM_TOP_LEVEL})
option(FLEXARM_BUILD_APPS "Build flexarm_design and the benchmarks" ${FLEXARM_TOP_LEVEL})
option(FLEXARM_BUILD_PYTHON "Build the pyflexarm extension" OFF)
option(FLEXARM_WERROR "Treat warnings in flexarm's own targets as errors" OFF)
option(FLEXARM_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
option(FLEXARM_BUILD_LIBRARY "Build libflexarm (flexarm::flexarm, flexarm::shared); OFF: flexarm::flexarm is header-only" ON)
option(FLEXARM_LIBRARY_PCH "Precompiled extern-template header for flexarm's own targets (apps, bindings, flexarm::io)" ON)
set(FLEXARM_SANITIZE "" CACHE STRING "Sanitizers for flexarm's own targets, e.g. address,undefined")
set(FLEXARM_SANITIZE_EXCLUDE "" CACHE STRING "Checks left out of FLEXARM_SANITIZE (-fno-sanitize=...), e.g. alignment,null,pointer-overflow")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FlexarmWarnings)
include(FlexarmLibrary)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)

# FLEXARM_PREBUILT_DIR: a build tree of this same source (its flexarmConfig.cmake, see export()
# below) whose libflexarm and flexarm::io the Python extension links instead of compiling them
# again. scripts/test.sh passes its release tree to pip's build of the extension (the library is
# one long translation unit: ~180 s of CPU saved). Used for the configure that passes it and not
# kept in the cache, so that a later plain `pip install .` in the same build tree compiles its own.
set(FLEXARM_PREBUILT_DIR "" CACHE PATH "A flexarm build tree whose libflexarm and flexarm::io the Python extension links (only FLEXARM_BUILD_PYTHON)")
set(flexarm_prebuilt "${FLEXARM_PREBUILT_DIR}")
unset(FLEXARM_PREBUILT_DIR CACHE)
if(flexarm_prebuilt)
  if(FLEXARM_BUILD_TESTS OR FLEXARM_BUILD_APPS OR FLEXARM_BUILD_FUZZERS OR NOT FLEXARM_BUILD_PYTHON OR NOT FLEXARM_BUILD_LIBRARY)
    message(FATAL_ERROR "FLEXARM_PREBUILT_DIR is for the Python extension alone (FLEXARM_BUILD_PYTHON=ON, "
      "FLEXARM_BUILD_LIBRARY=ON, no tests, apps or fuzzers)")
  endif()
  find_package(flexarm ${PROJECT_VERSION} EXACT CONFIG REQUIRED PATHS "${flexarm_prebuilt}" NO_DEFAULT_PATH)
  # the library was compiled from these headers, not from another checkout's
  get_target_property(flexarm_prebuilt_include flexarm::headers INTERFACE_INCLUDE_DIRECTORIES)
  get_filename_component(flexarm_own_include "${PROJECT_SOURCE_DIR}/include" REALPATH)
  get_filename_component(flexarm_prebuilt_include "${flexarm_prebuilt_include}" REALPATH)
  if(NOT flexarm_prebuilt_include STREQUAL flexarm_own_include)
    message(FATAL_ERROR "FLEXARM_PREBUILT_DIR=${flexarm_prebuilt} was built from ${flexarm_prebuilt_include}, not from ${flexarm_own_include}")
  endif()
  if(NOT TARGET flexarm::io OR NOT TARGET flexarm::flexarm)
    message(FATAL_ERROR "FLEXARM_PREBUILT_DIR=${flexarm_prebuilt}: no compiled flexarm::flexarm and flexarm::io there")
  endif()
  message(STATUS "flexarm: the extension links libflexarm and flexarm::io of ${flexarm_prebuilt}")
  add_subdirectory(bindings/python)
  return()
endif()

# The numerical core.
# - flexarm::headers: header-only, every template instantiated where it is used (any scalar).
# - flexarm::flexarm (static, position-independent) and flexarm::shared (libflexarm.so): the same
#   headers plus libflexarm, which holds the heavy templates for double (and the chain, the search
#   and the responses for long double) compiled once; FLEXARM_COMPILED_LIBRARY turns on their
#   `extern template` declarations (flexarm/design/extern_templates.hpp, included by flexarm/flexarm.hpp),
#   so a user's file that calls design() compiles in seconds instead of minutes.
add_library(flexarm_headers INTERFACE)
add_library(flexarm::headers ALIAS flexarm_headers)
set_target_properties(flexarm_headers PROPERTIES EXPORT_NAME headers)
target_include_directories(flexarm_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flexarm_headers INTERFACE Eigen3::Eigen)
target_compile_features(flexarm_headers INTERFACE cxx_std_17)

if(FLEXARM_BUILD_LIBRARY)
  # compiled once, for both libraries (position-independent, so the static one links into the
  # Python extension and other shared objects)
  add_library(flexarm_objects OBJECT
    src/instantiations/double.cpp
    src/instantiations/long_double.cpp)
  set_target_properties(flexarm_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(flexarm_objects PUBLIC flexarm_headers)
  target_compile_definitions(flexarm_objects PUBLIC FLEXARM_COMPILED_LIBRARY)
  flexarm_project_warnings(flexarm_objects)

  add_library(flexarm STATIC $<TARGET_OBJECTS:flexarm_objects>)
  add_library(flexarm_shared SHARED $<TARGET_OBJECTS:flexarm_objects>)
  add_library(flexarm::shared ALIAS flexarm_shared)
  set_target_properties(flexarm PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set_target_properties(flexarm_shared PROPERTIES EXPORT_NAME shared OUTPUT_NAME flexarm
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  set(flexarm_libraries flexarm flexarm_shared)
  foreach(lib IN LISTS flexarm_libraries)
    target_link_libraries(${lib} PUBLIC flexarm_headers)
    target_compile_definitions(${lib} INTERFACE FLEXARM_COMPILED_LIBRARY)
    # the sanitizers' link flags (the objects carry their compile flags)
    flexarm_project_warnings(${lib})
  endforeach()
else()
  # header-only: flexarm::flexarm is flexarm::headers (the fuzzer build, or no compiled library wanted)
  add_library(flexarm INTERFACE)
  target_link_libraries(flexarm INTERFACE flexarm_headers)
  set(flexarm_libraries flexarm)
endif()
add_library(flexarm::flexarm ALIAS flexarm)
set_target_properties(flexarm PROPERTIES EXPORT_NAME flexarm)

# JSON specs and reports: compiled.
add_library(flexarm_io
  src/io/json_reader.cpp
  src/io/spec_json.cpp
  src/io/report_json.cpp
  src/io/sizing_json.cpp
  src/io/design_report_json.cpp
  src/io/robustness_json.cpp
  src/io/response_json.cpp)
add_library(flexarm::io ALIAS flexarm_io)
set_target_properties(flexarm_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
target_link_libraries(flexarm_io PUBLIC flexarm nlohmann_json::nlohmann_json)
flexarm_project_warnings(flexarm_io)
flexarm_use_library(flexarm_io <nlohmann/json.hpp>)

if(FLEXARM_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(FLEXARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(FLEXARM_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(FLEXARM_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()

# Install and export so that find_package(flexarm) works for consumers.
install(DIRECTORY include/flexarm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS flexarm_headers ${flexarm_libraries} flexarm_io EXPORT flexarmTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT flexarmTargets NAMESPACE flexarm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexarm)
# the build tree is a package too (FLEXARM_PREBUILT_DIR above: the Python stage of scripts/test.sh)
export(EXPORT flexarmTargets NAMESPACE flexarm:: FILE ${PROJECT_BINARY_DIR}/flexarmTargets.cmake)
configure_package_config_file(cmake/flexarmConfig.cmake.in
  ${PROJECT_BINARY_DIR}/flexarmConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexarm)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/flexarmConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/flexarmConfig.cmake ${PROJECT_BINARY_DIR}/flexarmConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexarm)
