// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of modal/modal_model.hpp and the FitOptions of design/design_spec.hpp.
#include "bindings.hpp"
#include "flexarm/modal/modal_model.hpp"

namespace flexarm::python {

void bind_modal(py::module_& m) {
  using py::arg;
  using Model = ModalModel<double>;
  using RealModel = RealModalModel<double>;

  const auto fit_method = [](const std::string& name) {
    return enum_from_name<FitMethod>(name, {{"svd", FitMethod::svd}, {"residue", FitMethod::residue}}, "fit/method", "fit method");
  };
  py::class_<FitOptions>(m, "FitOptions", R"doc(
How B of the modal model is obtained. Method ``"svd"`` (default): the least-squares fit of eq. (9)
at `points_per_eigenvalue` points on a circle of radius ``offset * |lambda|`` around each
modelled eigenvalue lambda. Method ``"residue"``: the exact residue of G(s) at each eigenvalue by
the trapezoid rule on that circle (capped at 0.4 of the distance to the nearest other modelled
eigenvalue), with `contour_points` points (0: set for double precision), b_j = C_j^+ R_j.

Parameters
----------
points_per_eigenvalue : int
    Points per eigenvalue of the SVD fit (>= 1; default 4).
offset : float
    Radius as a fraction of |lambda|, in (0, 1) (dimensionless; default 1e-3, with which the
    C++ reproduces every iterate of Table 4-2 within 4.2e-4).
method : str
    ``"svd"`` or ``"residue"``.
contour_points : int
    Points per residue contour: 0 (automatic) or an even number >= 4.
)doc")
      .def(py::init([fit_method](int points_per_eigenvalue, double offset, const std::string& method, int contour_points) {
             FitOptions f;
             f.points_per_eigenvalue = points_per_eigenvalue;
             f.offset = offset;
             f.method = fit_method(method);
             f.contour_points = contour_points;
             return f;
           }),
           arg("points_per_eigenvalue") = FitOptions{}.points_per_eigenvalue, arg("offset") = FitOptions{}.offset,
           arg("method") = to_string(FitOptions{}.method), arg("contour_points") = FitOptions{}.contour_points)
      .def_readwrite("points_per_eigenvalue", &FitOptions::points_per_eigenvalue, "points per eigenvalue")
      .def_readwrite("offset", &FitOptions::offset, "radius as a fraction of |lambda| (dimensionless)")
      .def_property(
          "method", [](const FitOptions& f) { return std::string(to_string(f.method)); },
          [fit_method](FitOptions& f, const std::string& name) { f.method = fit_method(name); }, "\"svd\" or \"residue\"")
      .def_readwrite("contour_points", &FitOptions::contour_points, "points per residue contour (0: automatic)")
      .def("__repr__", [](const FitOptions& f) {
        return "FitOptions(points_per_eigenvalue=" + std::to_string(f.points_per_eigenvalue) + ", offset=" + repr_double(f.offset) +
               ", method=\"" + to_string(f.method) + "\", contour_points=" + std::to_string(f.contour_points) + ")";
      });

  py::class_<RealModel>(m, "RealModalModel", R"doc(
The real form of a modal model, ``dq/dt = A q + B u, y = C q``: a 2 x 2 block
``[[sigma, omega], [-omega, sigma]]`` per complex pair (q1 = Re x, q2 = -Im x of the member with
omega > 0), 1 x 1 blocks for real eigenvalues. The form python-control and MATLAB accept.
)doc")
      .def_readonly("A", &RealModel::A, "n x n real (1/time)")
      .def_readonly("B", &RealModel::B, "n x m real")
      .def_readonly("C", &RealModel::C, "p x n real")
      .def("__repr__", [](const RealModel& r) {
        return "RealModalModel(n=" + std::to_string(r.A.rows()) + ", m=" + std::to_string(r.B.cols()) +
               ", p=" + std::to_string(r.C.rows()) + ")";
      });

  py::class_<Model>(m, "ModalModel", R"doc(
The modal state-space model ``dx/dt = A x + B u, y = C x`` (eqs. 2-6).

A is Lambda, diagonal, except for rigid-body modes: each undamped rigid-body motion (a free
joint, a pinned base) is a double root at s = 0 and a pair of states (amplitude, rate) with the
Jordan block ``[[0, 1], [0, 0]]``; these pairs come first.

Parameters
----------
eigenvalues : array_like of complex
    The eigenvalues of A, in state order (1/time).
B : array_like of complex
    n x m input matrix.
C : array_like of complex
    p x n output matrix, ``c_ij = w_j(z_i)`` (eq. 4).
fit_residual : float, optional
    Relative residual of the fit of B (dimensionless).
sample_points : array_like of complex, optional
    Where G(s) was sampled for the fit (1/time).
rigid_modes : int, optional
    Rigid-body pairs at the head of the states (their eigenvalues must be 0).

Notes
-----
Usually made by `build_modal_model`; the constructor lets other models use ``to_real_form``.
)doc")
      .def(py::init([](const Eigen::VectorXcd& eigenvalues, const Eigen::MatrixXcd& B, const Eigen::MatrixXcd& C,
                       double fit_residual, std::vector<complex> sample_points, int rigid_modes) {
             FLEXARM_CHECK(B.rows() == eigenvalues.size(), "B", "needs one row per eigenvalue (" << eigenvalues.size() << ")");
             FLEXARM_CHECK(C.cols() == eigenvalues.size(), "C", "needs one column per eigenvalue (" << eigenvalues.size() << ")");
             FLEXARM_CHECK(rigid_modes >= 0 && 2 * rigid_modes <= eigenvalues.size(), "rigid_modes",
                           "must lie in [0, n/2], got " << rigid_modes);
             for (int j = 0; j < 2 * rigid_modes; ++j)
               FLEXARM_CHECK(eigenvalues(j) == complex(0), "eigenvalues", "a rigid-body pair's eigenvalues are 0 (entry " << j << ")");
             Model model;
             model.rigid_modes = rigid_modes;
             model.eigenvalues = eigenvalues;
             model.B = B;
             model.C = C;
             model.fit_residual = fit_residual;
             model.sample_points = std::move(sample_points);
             return model;
           }),
           arg("eigenvalues"), arg("B"), arg("C"), arg("fit_residual") = 0.0, arg("sample_points") = std::vector<complex>{},
           arg("rigid_modes") = 0)
      .def_readonly("eigenvalues", &Model::eigenvalues, "the eigenvalues of A in state order, 1-D complex (1/time)")
      .def_readonly("rigid_modes", &Model::rigid_modes,
                    "rigid-body pairs (amplitude, rate) at the head of the states, each a Jordan block at 0")
      .def_readonly("B", &Model::B, "n x m complex, fitted by SVD (eq. 9)")
      .def_readonly("C", &Model::C, "p x n complex, c_ij = w_j(z_i) (eq. 4)")
      .def_readonly("fit_residual", &Model::fit_residual,
                    "||X b - g|| / ||g||: what the n modes cannot explain of the exact G at the samples")
      .def_property_readonly(
          "sample_points", [](const Model& mm) { return to_array(mm.sample_points); },
          "where the exact G(s) was sampled for the fit, 1-D complex (1/time)")
      .def("A", &Model::A, R"doc(
A as a matrix: Lambda, with a 1 above the diagonal in each rigid-body pair.

Returns
-------
numpy.ndarray
    n x n complex (1/time).
)doc")
      .def(
          "transfer_function",
          [](const Model& mm, const py::object& s) {
            return evaluate_over(s, static_cast<int>(mm.C.rows()), static_cast<int>(mm.B.cols()),
                                 [&](const complex& z) { return mm.transfer_function(z); });
          },
          arg("s"), R"doc(
``G_n(s) = C (sI - Lambda)^-1 B`` (eq. 5), vectorised over s with the GIL released.

Parameters
----------
s : complex or array_like of complex
    Laplace variable(s) (1/time).

Returns
-------
numpy.ndarray
    Complex, shape ``(p, m)`` for a scalar s, ``np.shape(s) + (p, m)`` for an array.
)doc")
      .def("to_real_form", &Model::to_real_form, R"doc(
The equivalent real model (see RealModalModel).

Returns
-------
RealModalModel

Raises
------
ValueError
    Unless the eigenvalues are real or in adjacent conjugate pairs (as `find_eigenvalues`
    orders them).
)doc")
      .def(
          "to_statespace",
          [](const Model& mm) {
            py::module_ control;
            try {
              control = py::module_::import("control");
            } catch (py::error_already_set& e) {
              if (!e.matches(PyExc_ImportError)) throw;
              PyErr_SetString(PyExc_ImportError,
                              "ModalModel.to_statespace() needs python-control (pip install control)");
              throw py::error_already_set();
            }
            const RealModel r = mm.to_real_form();
            const Eigen::MatrixXd d = Eigen::MatrixXd::Zero(r.C.rows(), r.B.cols());
            return control.attr("StateSpace")(r.A, r.B, r.C, d);
          },
          R"doc(
The real form as a ``control.StateSpace`` (python-control, optional; it does not accept
complex matrices, hence the real form).

Returns
-------
control.StateSpace
    ``(A, B, C, 0)`` of `to_real_form` (time in the model's unit).

Raises
------
ImportError
    If python-control is not installed.
)doc")
      .def("__repr__", [](const Model& mm) {
        return "ModalModel(n=" + std::to_string(mm.eigenvalues.size()) + ", m=" + std::to_string(mm.B.cols()) +
               ", p=" + std::to_string(mm.C.rows()) + ", fit_residual=" + repr_double(mm.fit_residual) + ")";
      });

  static const char* const build_doc = R"doc(
The modal model for given (exact) eigenvalues of a plant (sec. 3.3).

C from the normalised mode shapes at the sensors; B from the least-squares solution of eq. (9)
by SVD, with G(s) computed exactly at sample points around each eigenvalue. Runs with the GIL
released.

Parameters
----------
plant : Plant
    The arm with its p sensors and m actuators (or pass ``chain, sensors, actuators``).
eigenvalues : array_like of complex
    The n modelled eigenvalues (1/time), conjugate pairs adjacent for `to_real_form`.
fit : FitOptions, optional
    Sample points of the fit.

Returns
-------
ModalModel

Raises
------
ValueError
    For an empty eigenvalue list, bad FitOptions, or sensors/actuators that do not fit.
)doc";
  m.def(
      "build_modal_model",
      [](const Plant& plant, const Eigen::VectorXcd& eigenvalues, const FitOptions& fit) {
        py::gil_scoped_release release;
        return build_modal_model(plant, eigenvalues, fit);
      },
      arg("plant"), arg("eigenvalues"), arg("fit") = FitOptions{}, build_doc);
  m.def(
      "build_modal_model",
      [](const Chain& chain, const std::vector<Sensor>& sensors, const std::vector<Actuator>& actuators,
         const Eigen::VectorXcd& eigenvalues, const FitOptions& fit) {
        const Plant plant(chain, sensors, actuators);
        py::gil_scoped_release release;
        return build_modal_model(plant, eigenvalues, fit);
      },
      arg("chain"), arg("sensors"), arg("actuators"), arg("eigenvalues"), arg("fit") = FitOptions{}, build_doc);
}

}  // namespace flexarm::python
