// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of errors.hpp, types.hpp and chain/boundary.hpp: Status, Boundary,
/// ScaledComplex, and flexarm::invalid_argument as InvalidArgument (a ValueError).
#include "bindings.hpp"
#include "flexarm/chain/boundary.hpp"

namespace flexarm::python {

void bind_core(py::module_& m) {
  // flexarm::invalid_argument derives from std::invalid_argument, which pybind11 would already
  // turn into ValueError; a named subclass lets callers catch exactly the library's errors.
  py::register_exception<invalid_argument>(m, "InvalidArgument", PyExc_ValueError);
  m.attr("InvalidArgument").attr("__doc__") =
      "Bad input to flexarm (a subclass of ValueError).\n\n"
      "The message names the offending field first: a JSON pointer such as ``/chain/2/EI`` for\n"
      "specs, or the argument's name (``poles``, ``s``, ``sensors/0/element``) otherwise.";
  // G(s) at one of its poles: a fact about s, not bad input, but still a ValueError for callers
  py::register_exception<pole_error>(m, "PoleError", PyExc_ValueError);
  m.attr("PoleError").attr("__doc__") =
      "G(s) asked for at an eigenvalue of the chain, where it has a pole (a subclass of ValueError).";

  py::enum_<Status>(m, "Status",
                    "Outcome of an iterative algorithm (errors.hpp). Non-convergence is reported as a\n"
                    "Status on the result, never raised.")
      .value("converged", Status::converged, "the stopping rule was met")
      .value("max_iterations", Status::max_iterations, "the iteration limit was reached first")
      .value("diverged", Status::diverged, "the iterates grew or left the region of validity")
      .value("stalled", Status::stalled, "no further progress was possible (e.g. a singular step)")
      .value("failed", Status::failed, "a numerical breakdown (non-finite values)");
  set_str(m.attr("Status"), [](Status s) { return std::string(to_string(s)); });

  py::enum_<Boundary> boundary(m, "Boundary",
                               "Boundary condition at an end of a chain: each sets two of the four states\n"
                               "[-w, psi, M, V] to zero. Wherever a Boundary is expected its name may be\n"
                               "passed instead (\"clamped\", \"pinned\", \"free\", \"sliding\" or \"guided\").");
  boundary.value("clamped", Boundary::clamped, "w = 0, psi = 0")
      .value("pinned", Boundary::pinned, "w = 0, M = 0")
      .value("free", Boundary::free, "M = 0, V = 0")
      .value("sliding", Boundary::sliding, "psi = 0, V = 0 (guided)")
      .def(py::init([](const std::string& name) { return boundary_from_string(name, "boundary"); }), py::arg("name"),
           "Boundary from its name.\n\n"
           "Parameters\n----------\nname : str\n    \"clamped\", \"pinned\", \"free\", \"sliding\" or \"guided\".\n\n"
           "Raises\n------\nValueError\n    For any other name.");
  set_str(boundary, [](Boundary b) { return std::string(to_string(b)); });
  py::implicitly_convertible<py::str, Boundary>();

  py::class_<ScaledComplex<double>>(m, "ScaledComplex",
                                    "A complex number stored as ``mantissa * exp(log_scale)`` so that characteristic\n"
                                    "functions of long or high-frequency chains neither overflow nor underflow.")
      .def(py::init([](complex mantissa, double log_scale) { return ScaledComplex<double>{mantissa, log_scale}; }),
           py::arg("mantissa") = complex(0), py::arg("log_scale") = 0.0)
      .def_readwrite("mantissa", &ScaledComplex<double>::mantissa, "complex mantissa (dimension of the value)")
      .def_readwrite("log_scale", &ScaledComplex<double>::log_scale, "natural logarithm of the scale factor")
      .def("value", &ScaledComplex<double>::value,
           "The plain value ``mantissa * exp(log_scale)``.\n\n"
           "Returns\n-------\ncomplex\n    May overflow to inf for a large log_scale.")
      .def("log_abs", &ScaledComplex<double>::log_abs,
           "``log |value|``, finite even where value() would overflow.\n\n"
           "Returns\n-------\nfloat\n    Natural logarithm of the modulus (-inf for an exact zero).")
      .def("__repr__", [](const ScaledComplex<double>& v) {
        return "ScaledComplex(mantissa=" + repr_complex(v.mantissa) + ", log_scale=" + repr_double(v.log_scale) + ")";
      });
}

}  // namespace flexarm::python
