// SPDX-License-Identifier: MIT
/// \file
/// \brief What the bind_<area>.cpp files of pyflexarm._core share: one bind function per area,
/// conversions between std::vector<complex> and numpy, and the vectorised evaluation over s.
///
/// The bindings add no numerics of their own: every function forwards to the C++ function of
/// the same name. What they add is conversions (numpy arrays, strings for enums) and, for G(s),
/// a loop over an array of s that runs with the GIL released.
#pragma once

#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <complex>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm::python {

namespace py = pybind11;

using ComplexArray = py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>;
using RealArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// One function per area, called from module.cpp in dependency order (a type must be registered
// before a default argument or a signature uses it).
void bind_core(py::module_& m);       // Status, Boundary, InvalidArgument, ScaledComplex
void bind_elements(py::module_& m);   // Beam, RotaryJoint, PointMass, ...
void bind_chain(py::module_& m);      // Chain, characteristic, chain_transfer_matrix, ...
void bind_roots(py::module_& m);      // RootSearchOptions, RootSet, find_eigenvalues
void bind_response(py::module_& m);   // Sensor, Actuator, transfer_function
void bind_time_response(py::module_& m);  // InputSignal, PoleExpansion, time_response, release_response
void bind_modes(py::module_& m);      // ModeShape, mode_shape, mode_outputs
void bind_modal(py::module_& m);      // FitOptions, ModalModel, build_modal_model
void bind_control(py::module_& m);    // PolePlacement, place_poles
void bind_design(py::module_& m);     // DesignSpec, DesignResult, design
void bind_io(py::module_& m);         // ArmSpec, parse_spec, load_spec, analyze, reports
void bind_sizing(py::module_& m);     // Material, Arm, SizingProblem, size_arm, sizing specs (sec. 2)
void bind_robustness(py::module_& m); // VerdictOptions, judge_closed_loop, check_closed_loop, analyze_robustness

/// A 1-D complex128 array holding a copy of `values`.
inline py::array_t<std::complex<double>> to_array(const std::vector<complex>& values) {
  py::array_t<std::complex<double>> out(static_cast<py::ssize_t>(values.size()));
  auto* data = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) data[i] = values[i];
  return out;
}

/// Python's repr of a complex number ("(-0.35+0.35j)"), for __repr__ of results.
inline std::string repr_complex(const complex& z) { return py::repr(py::cast(z)).cast<std::string>(); }
inline std::string repr_double(double x) { return py::repr(py::float_(x)).cast<std::string>(); }

/// Replaces __str__ of a bound enum by the C++ to_string, so that str(Status.converged) is
/// "converged" as in the JSON reports (py::enum_ installs its own __str__, which .def would
/// only overload, never replace).
template <class F>
void set_str(const py::object& enum_type, F&& to_name) {
  py::setattr(enum_type, "__str__", py::cpp_function(std::forward<F>(to_name), py::name("__str__"), py::is_method(enum_type)));
}

/// Maps a name to an enum value; throws flexarm::invalid_argument (ValueError in Python) naming
/// `field` and the accepted names otherwise. Lets Python pass "clamped" for Boundary.clamped.
template <class Enum>
Enum enum_from_name(const std::string& name, std::initializer_list<std::pair<const char*, Enum>> names,
                    const std::string& field, const std::string& what) {
  std::string expected;
  for (const auto& n : names) {
    if (name == n.first) return n.second;
    expected += (expected.empty() ? "" : ", ") + std::string(n.first);
  }
  throw invalid_argument(field + ": unknown " + what + " \"" + name + "\" (expected " + expected + ")");
}

/// Evaluates f(s) -> p x m complex matrix at every element of the array `s` with the GIL
/// released. Returns an array of shape s.shape + (p, m); a 0-d `s` (a Python scalar) gives
/// shape (p, m). An exception from f (an s on a pole) propagates after the GIL is re-acquired.
template <class F>
py::array_t<std::complex<double>> evaluate_over(const py::object& s, int p, int m, F&& f) {
  ComplexArray points = ComplexArray::ensure(s);
  if (!points) throw py::type_error("s must be a complex number or an array of complex numbers");
  std::vector<py::ssize_t> shape(points.shape(), points.shape() + points.ndim());
  shape.push_back(p);
  shape.push_back(m);
  py::array_t<std::complex<double>> out(shape);
  const py::ssize_t n = points.size();
  const std::complex<double>* in = points.data();
  std::complex<double>* result = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < n; ++k) {
      const auto g = f(in[k]);
      std::complex<double>* slot = result + k * p * m;
      for (int i = 0; i < p; ++i)
        for (int j = 0; j < m; ++j) slot[i * m + j] = g(i, j);
    }
  }
  return out;
}

}  // namespace flexarm::python
