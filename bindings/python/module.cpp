// SPDX-License-Identifier: MIT
/// \file
/// \brief pyflexarm._core: the one extension module; each area is bound in its bind_<area>.cpp.
#include "bindings.hpp"

#ifndef FLEXARM_VERSION
#define FLEXARM_VERSION "unknown"
#endif

PYBIND11_MODULE(_core, m) {
  m.doc() = R"doc(
Exact transfer-matrix models of flexible arms and the model-update controller design of
Book & Majette (1983) -- the compiled core of pyflexarm.

Import ``pyflexarm`` rather than this module: it re-exports everything here and adds
``load_spec`` for paths, ``spec_from_dict`` and the ``plot`` submodule.

Conventions (defined once in include/flexarm/types.hpp): the state at a station is
``[-w, psi, M, V]`` (negated deflection, slope ``psi = -dw/dz``, bending moment, shear force);
``s`` is the Laplace variable (1/time; ``s = j*omega`` with omega in rad/time on the imaginary
axis). Units are any consistent set (e.g. SI: m, kg, N, s); docstrings name the dimension.
Bad input raises ``ValueError`` (``InvalidArgument``) with a message naming the field;
non-convergence is a ``Status`` on the result, never an exception.
)doc";
  m.attr("__version__") = FLEXARM_VERSION;
  using namespace flexarm::python;
  bind_core(m);
  bind_elements(m);
  bind_chain(m);
  bind_roots(m);
  bind_response(m);
  bind_time_response(m);
  bind_modes(m);
  bind_modal(m);
  bind_control(m);
  bind_design(m);
  bind_io(m);
  bind_sizing(m);
  bind_robustness(m);
}
