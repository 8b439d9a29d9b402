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
set(FLEXARM_SANITIZE "" CACHE STRING "Sanitizers for flexarm's own targets, e.g. address,undefined")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FlexarmWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)

# The numerical core: header-only.
add_library(flexarm INTERFACE)
add_library(flexarm::flexarm ALIAS flexarm)
target_include_directories(flexarm INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flexarm INTERFACE Eigen3::Eigen)
target_compile_features(flexarm INTERFACE cxx_std_17)

# JSON specs and reports: compiled.
add_library(flexarm_io
  src/io/json_reader.cpp
  src/io/spec_json.cpp
  src/io/report_json.cpp
  src/io/sizing_json.cpp
  src/io/design_report_json.cpp
  src/io/robustness_json.cpp)
add_library(flexarm::io ALIAS flexarm_io)
set_target_properties(flexarm_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
target_link_libraries(flexarm_io PUBLIC flexarm nlohmann_json::nlohmann_json)
flexarm_project_warnings(flexarm_io)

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
install(TARGETS flexarm flexarm_io EXPORT flexarmTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT flexarmTargets NAMESPACE flexarm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexarm)
configure_package_config_file(cmake/flexarmConfig.cmake.in
  ${PROJECT_BINARY_DIR}/flexarmConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexarm)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/flexarmConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/flexarmConfig.cmake ${PROJECT_BINARY_DIR}/flexarmConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexarm)
