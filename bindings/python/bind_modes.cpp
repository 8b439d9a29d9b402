// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of modes/mode_shape.hpp: mode shapes as numpy arrays along the arm.
#include "bindings.hpp"
#include "flexarm/modes/mode_shape.hpp"

namespace flexarm::python {
namespace {

using Shape = ModeShape<double>;
using Sample = ModeSample<double>;

/// One real column over the samples.
template <class F>
py::array_t<double> real_column(const Shape& shape, F&& f) {
  py::array_t<double> out(static_cast<py::ssize_t>(shape.samples.size()));
  auto* d = out.mutable_data();
  for (std::size_t k = 0; k < shape.samples.size(); ++k) d[k] = f(shape.samples[k]);
  return out;
}

/// One state component over the samples; `sign` -1 turns the state's -w into w.
py::array_t<std::complex<double>> state_column(const Shape& shape, int component, double sign) {
  py::array_t<std::complex<double>> out(static_cast<py::ssize_t>(shape.samples.size()));
  auto* d = out.mutable_data();
  for (std::size_t k = 0; k < shape.samples.size(); ++k) d[k] = sign * shape.samples[k].state(component);
  return out;
}

}  // namespace

void bind_modes(py::module_& m) {
  using py::arg;

  py::class_<Sample>(m, "ModeSample", "One sample of a mode shape.")
      .def_readonly("element", &Sample::element, "index of the element the sample lies in")
      .def_readonly("position", &Sample::position, "distance from that element's left end (length)")
      .def_readonly("z", &Sample::z, "arc length from the left end of the chain (length)")
      .def_property_readonly(
          "state", [](const Sample& s) -> Eigen::Vector4cd { return s.state; },
          "the state [-w, psi, M, V] (length, rad, force*length, force; per unit of the normalisation)")
      .def("__repr__", [](const Sample& s) {
        return "ModeSample(element=" + std::to_string(s.element) + ", z=" + repr_double(s.z) + ")";
      });

  py::class_<Shape>(m, "ModeShape", R"doc(
A mode shape (sec. 3.3.3), normalised so that the largest |w| at the element ends is 1 and
real positive there (by |psi| if no station deflects).

Besides the C++ fields (``eigenvalue``, ``samples``, ``joint_angles``, ``residual``) it offers
the samples as numpy arrays along the arm: ``z``, ``element``, ``position``, ``states`` and the
state components ``w`` (deflection, not the state's -w), ``psi``, ``M``, ``V``.
)doc")
      .def_readonly("eigenvalue", &Shape::eigenvalue, "the eigenvalue s of the mode (1/time)")
      .def_readonly("samples", &Shape::samples, "list of ModeSample, along each beam in chain order")
      .def_property_readonly(
          "joint_angles", [](const Shape& s) { return to_array(s.joint_angles); },
          "theta of every rotary joint, indexed like the chain's elements, 0 for others (rad)")
      .def_readonly("residual", &Shape::residual, "|A x| / (|A| |x|) of the null vector (dimensionless)")
      .def_property_readonly(
          "z", [](const Shape& s) { return real_column(s, [](const Sample& x) { return x.z; }); },
          "arc length of each sample from the left end (length)")
      .def_property_readonly(
          "position", [](const Shape& s) { return real_column(s, [](const Sample& x) { return x.position; }); },
          "distance of each sample from its element's left end (length)")
      .def_property_readonly(
          "element",
          [](const Shape& s) {
            py::array_t<py::ssize_t> out(static_cast<py::ssize_t>(s.samples.size()));
            for (std::size_t k = 0; k < s.samples.size(); ++k)
              out.mutable_data()[k] = static_cast<py::ssize_t>(s.samples[k].element);
            return out;
          },
          "element index of each sample")
      .def_property_readonly(
          "states",
          [](const Shape& s) {
            py::array_t<std::complex<double>> out({static_cast<py::ssize_t>(s.samples.size()), py::ssize_t(4)});
            auto* d = out.mutable_data();
            for (std::size_t k = 0; k < s.samples.size(); ++k)
              for (int c = 0; c < 4; ++c) d[4 * k + static_cast<std::size_t>(c)] = s.samples[k].state(c);
            return out;
          },
          "(n, 4) complex array of the states [-w, psi, M, V] at the samples")
      .def_property_readonly(
          "w", [](const Shape& s) { return state_column(s, kMinusW, -1.0); }, "deflection w at the samples (length)")
      .def_property_readonly(
          "psi", [](const Shape& s) { return state_column(s, kPsi, 1.0); }, "slope state psi = -dw/dz (rad)")
      .def_property_readonly(
          "M", [](const Shape& s) { return state_column(s, kMoment, 1.0); }, "bending moment (force*length)")
      .def_property_readonly(
          "V", [](const Shape& s) { return state_column(s, kShear, 1.0); }, "shear force (force)")
      .def("__repr__", [](const Shape& s) {
        return "ModeShape(eigenvalue=" + repr_complex(s.eigenvalue) + ", " + std::to_string(s.samples.size()) +
               " samples, residual=" + repr_double(s.residual) + ")";
      });

  m.def("mode_shape", &mode_shape<double>, arg("chain"), arg("lambda_"), arg("points_per_beam") = 21,
        py::call_guard<py::gil_scoped_release>(), R"doc(
The mode shape at an eigenvalue: the null vector of the chain's equations (sec. 3.3.3).

Parameters
----------
chain : Chain
    The arm.
lambda_ : complex
    The eigenvalue (1/time), e.g. from `find_eigenvalues`.
points_per_beam : int, optional
    Equally spaced samples along each beam, ends included (>= 2; default 21).

Returns
-------
ModeShape
    Samples along each beam; ``residual`` is small when `lambda_` is an eigenvalue.

Raises
------
ValueError
    If points_per_beam < 2.
)doc");

  m.def("mode_shapes", &mode_shapes<double>, arg("chain"), arg("lambda_"), arg("points_per_beam") = 21,
        py::call_guard<py::gil_scoped_release>(), R"doc(
Every independent mode shape at an eigenvalue (sec. 3.3.3: q of them where P_h has rank 4 - q).

One at a simple eigenvalue; at s = 0 one per rigid-body motion (a free joint's rotation, a
pinned base's rotation about the pin, a free-free chain's translation and rotation). The shapes
are a basis of the null space, each normalised as `mode_shape`'s.

Parameters
----------
chain : Chain
    The arm.
lambda_ : complex
    The eigenvalue (1/time).
points_per_beam : int, optional
    Equally spaced samples along each beam, ends included (>= 2; default 21).

Returns
-------
list of ModeShape
)doc");

  static const char* const mode_outputs_doc = R"doc(
The sensors' values in the normalised mode at an eigenvalue: ``c_ij = w_j(z_i)`` of eq. (4).

Parameters
----------
plant : Plant
    The arm with its sensors (or pass ``chain, lambda_, sensors``).
lambda_ : complex
    The eigenvalue (1/time).

Returns
-------
numpy.ndarray
    1-D complex, one entry per sensor (the sensor's unit per unit of the normalisation); a
    rate sensor gives lambda times its angle.
)doc";
  m.def(
      "mode_outputs",
      [](const Plant& plant, complex lambda) {
        py::gil_scoped_release release;
        return Eigen::VectorXcd(mode_outputs(plant, lambda));
      },
      arg("plant"), arg("lambda_"), mode_outputs_doc);
  m.def(
      "mode_outputs",
      [](const Chain& chain, complex lambda, const std::vector<Sensor>& sensors) {
        const Plant plant(chain, sensors);
        py::gil_scoped_release release;
        return Eigen::VectorXcd(mode_outputs(plant, lambda));
      },
      arg("chain"), arg("lambda_"), arg("sensors"), mode_outputs_doc);
}

}  // namespace flexarm::python
