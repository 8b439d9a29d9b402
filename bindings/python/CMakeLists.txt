# pyflexarm._core: one extension module over libflexarm (flexarm::flexarm, static) and flexarm::io.
# Built by `pip install .` (scikit-build-core, see pyproject.toml) or by any CMake build with
# -DFLEXARM_BUILD_PYTHON=ON.

# pybind11_add_module adds -flto in Release unless this is set: it doubles the link time of an
# Eigen-heavy module for no measurable gain in the bindings' cost, so it is off unless asked for.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()

find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  # pybind11 from pip installs its CMake config inside the Python package
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
    OUTPUT_VARIABLE FLEXARM_PYBIND11_DIR
    OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE FLEXARM_PYBIND11_RESULT)
  if(NOT FLEXARM_PYBIND11_RESULT EQUAL 0)
    message(FATAL_ERROR "pybind11 not found: pip install pybind11 (or set pybind11_DIR)")
  endif()
  find_package(pybind11 2.10 CONFIG REQUIRED PATHS "${FLEXARM_PYBIND11_DIR}" NO_DEFAULT_PATH)
endif()

# one bind_<area>.cpp per area of the library, compiled in two unity groups (below)
pybind11_add_module(_core MODULE
  module.cpp
  bind_core.cpp
  bind_elements.cpp
  bind_chain.cpp
  bind_roots.cpp
  bind_response.cpp
  bind_time_response.cpp
  bind_modes.cpp
  bind_modal.cpp
  bind_control.cpp
  bind_design.cpp
  bind_io.cpp
  bind_sizing.cpp
  bind_robustness.cpp)
target_link_libraries(_core PRIVATE flexarm::flexarm flexarm::io)
target_compile_definitions(_core PRIVATE FLEXARM_VERSION="${PROJECT_VERSION}")
flexarm_project_warnings(_core)
# the bind_<area>.cpp files link the design loop, the placement, the modal fit and the search
# from libflexarm instead of instantiating them again (their compile time was ~560 s of CPU);
# pybind11 first in the precompiled header, as in bindings.hpp (Python.h before the standard headers)
flexarm_use_library(_core <pybind11/pybind11.h> <pybind11/complex.h> <pybind11/eigen.h> <pybind11/numpy.h> <pybind11/stl.h>)
# Two unity groups of about equal compile time, so that -j2 keeps both cores busy: the files
# instantiate many of the same pybind11 casters and class templates (Eigen matrices, complex
# vectors, the result structs), and one translation unit per group does that once. Measured in
# the tenth session: the thirteen bind_<area>.cpp files one by one 219 s of CPU, as one unity
# file 113 s. FLEXARM_PYTHON_UNITY=OFF compiles them one by one (to find a clash of names).
option(FLEXARM_PYTHON_UNITY "Compile the bindings in two unity groups" ON)
if(FLEXARM_PYTHON_UNITY)
  set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set_source_files_properties(bind_io.cpp bind_modes.cpp bind_response.cpp bind_robustness.cpp bind_core.cpp
                              bind_control.cpp module.cpp PROPERTIES UNITY_GROUP bindings_a)
  set_source_files_properties(bind_design.cpp bind_sizing.cpp bind_modal.cpp bind_time_response.cpp
                              bind_elements.cpp bind_roots.cpp bind_chain.cpp PROPERTIES UNITY_GROUP bindings_b)
endif()

# The wheel holds the package (bindings/python/pyflexarm, see pyproject.toml) and this module
# next to its __init__.py; the component keeps the C++ headers and libraries out of the wheel.
install(TARGETS _core LIBRARY DESTINATION pyflexarm COMPONENT python)
