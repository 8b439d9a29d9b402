// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of control/pole_placement.hpp: stable placement at any order (one input:
/// modal closed form or Hessenberg eigenvectors; several: KNV), and the plain Ackermann formula.
#include "bindings.hpp"
#include "flexarm/control/pole_placement.hpp"

namespace flexarm::python {

void bind_control(py::module_& m) {
  using py::arg;
  using Options = PolePlacementOptions<double>;
  using Placement = PolePlacement<double>;

  py::class_<Options>(m, "PolePlacementOptions", R"doc(
Options of `place_poles`.

Parameters
----------
condition_warning : float
    Above this closed-loop condition number the gains come with a warning (dimensionless; default 1e8).
max_sweeps : int
    KNV sweeps over the eigenvectors (several inputs).
sweep_tolerance : float
    Relative change of |det X| over a sweep below which the sweeps stop (dimensionless; 1e-3).
pole_tolerance : float
    ``converged`` only when every achieved pole is within this of its request, relative to
    max(|p|, pole_scale) (dimensionless; 1e-8).
pole_scale : float
    Floor of that relative error (1/time); 0: 1e-3 times the largest |p|.
)doc")
      .def(py::init([](double condition_warning, int max_sweeps, double sweep_tolerance, double pole_tolerance,
                       double pole_scale) {
             Options o;
             o.condition_warning = condition_warning;
             o.max_sweeps = max_sweeps;
             o.sweep_tolerance = sweep_tolerance;
             o.pole_tolerance = pole_tolerance;
             o.pole_scale = pole_scale;
             return o;
           }),
           arg("condition_warning") = Options{}.condition_warning, arg("max_sweeps") = Options{}.max_sweeps,
           arg("sweep_tolerance") = Options{}.sweep_tolerance, arg("pole_tolerance") = Options{}.pole_tolerance,
           arg("pole_scale") = Options{}.pole_scale)
      .def_readwrite("condition_warning", &Options::condition_warning, "condition number that triggers a warning")
      .def_readwrite("max_sweeps", &Options::max_sweeps, "KNV sweeps")
      .def_readwrite("sweep_tolerance", &Options::sweep_tolerance, "KNV stopping tolerance")
      .def_readwrite("pole_tolerance", &Options::pole_tolerance, "relative error of the achieved poles for converged")
      .def_readwrite("pole_scale", &Options::pole_scale, "floor of the relative pole error (1/time)");

  py::class_<Placement>(m, "PolePlacement", R"doc(
The result of `place_poles`: gains K with ``u = -K x``, so that ``eig(A - B K)`` are the poles.
(The paper writes ``u = k' x``; its k is -K.)
)doc")
      .def_readonly("K", &Placement::K, "m x n complex gain matrix (real to rounding for real data)")
      .def_readonly("condition", &Placement::condition,
                    "worst eigenvalue condition number of the closed loop (dimensionless; inf when unknown)")
      .def_property_readonly(
          "achieved_poles", [](const Placement& p) { return to_array(p.achieved_poles); },
          "eigenvalues of A - B K, matched to the requested poles (1/time)")
      .def_readonly("pole_error", &Placement::pole_error, "worst relative error of the achieved poles (dimensionless)")
      .def_readonly("method", &Placement::method, "the method that computed K")
      .def_readonly("status", &Placement::status, "Status.converged unless the placement failed")
      .def_readonly("iterations", &Placement::iterations, "KNV sweeps (1 for the direct methods)")
      .def_readonly("warning", &Placement::warning, "set when the result should not be trusted")
      .def("__repr__", [](const Placement& p) {
        return "PolePlacement(status=" + std::string(to_string(p.status)) + ", condition=" + repr_double(p.condition) +
               (p.warning.empty() ? "" : ", warning=" + py::repr(py::str(p.warning)).cast<std::string>()) + ")";
      });

  m.def(
      "place_poles",
      [](const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, const std::vector<complex>& poles, const Options& options) {
        return place_poles<double>(a, b, poles, options);
      },
      arg("A"), arg("B"), arg("poles"), arg("options") = Options{}, py::call_guard<py::gil_scoped_release>(), R"doc(
State-feedback pole placement (sec. 4.2): K such that ``eig(A - B K) = poles``, ``u = -K x``.

One input: the closed form of a diagonal (modal) A, or eigenvectors on the controller-Hessenberg
form, right at any order (not the controllability-matrix formula). Several inputs:
Kautsky-Nichols-Van Dooren robust eigenvector assignment (method 0); B square directly. The
result carries the achieved poles and their error, and is not ``converged`` beyond
``pole_tolerance``. Real A, B with conjugate-closed poles give a real K (to
rounding).

Parameters
----------
A : array_like
    n x n system matrix, real or complex (1/time).
B : array_like
    n x m input matrix, m >= 1; dependent columns (rank r < m, any m) are placed through their r independent combinations.
poles : sequence of complex
    The n desired closed-loop poles (1/time).
options : PolePlacementOptions, optional

Returns
-------
PolePlacement
    ``K`` (m x n complex), ``achieved_poles``, ``pole_error``, ``condition``, ``status`` and
    ``warning``; an uncontrollable pair gives
    ``status == Status.failed`` with the reason in ``warning`` (not an exception).

Raises
------
ValueError
    If the shapes do not match or the number of poles is not n.
)doc");

  m.def(
      "place_poles_single_input",
      [](const Eigen::MatrixXcd& a, const Eigen::VectorXcd& b, const std::vector<complex>& poles, const Options& options) {
        return place_poles_single_input<double>(a, b, poles, options);
      },
      arg("A"), arg("b"), arg("poles"), arg("options") = Options{}, py::call_guard<py::gil_scoped_release>(), R"doc(
One-input placement (sec. 4.2), in a numerically stable form: the modal closed form for a
diagonal A, Hessenberg eigenvectors otherwise. `ackermann` keeps the textbook formula.

Parameters
----------
A : array_like
    n x n system matrix (1/time).
b : array_like
    Input vector of length n.
poles : sequence of complex
    The n desired closed-loop poles (1/time).
options : PolePlacementOptions, optional

Returns
-------
PolePlacement
    ``K`` is 1 x n.

Raises
------
ValueError
    If the shapes do not match or the number of poles is not n.
)doc");
  m.def(
      "ackermann",
      [](const Eigen::MatrixXcd& a, const Eigen::VectorXcd& b, const std::vector<complex>& poles, const Options& options) {
        return ackermann<double>(a, b, poles, options);
      },
      arg("A"), arg("b"), arg("poles"), arg("options") = Options{}, py::call_guard<py::gil_scoped_release>(), R"doc(
Ackermann's formula ``k' = e_n' P^-1 phi(A)``, ``P = [b, Ab, ..., A^(n-1) b]``: the textbook
Bass-Gura gains, for comparison. Loses accuracy past ~8 states (cond P grows exponentially);
its result carries the achieved poles and is not ``converged`` when they are off.

Parameters
----------
A : array_like
    n x n system matrix (1/time).
b : array_like
    Input vector of length n.
poles : sequence of complex
    The n desired closed-loop poles (1/time).
options : PolePlacementOptions, optional

Returns
-------
PolePlacement
    ``condition`` is that of the controllability matrix.

Raises
------
ValueError
    If the shapes do not match or the number of poles is not n.
)doc");
}

}  // namespace flexarm::python
