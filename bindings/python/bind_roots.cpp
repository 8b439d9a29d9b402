// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of roots/search.hpp: the certified eigenvalue search.
#include <optional>

#include "bindings.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm::python {

void bind_roots(py::module_& m) {
  using py::arg;
  using Muller = MullerOptions<double>;
  using Options = RootSearchOptions<double>;
  using R = Root<double>;
  using Set = RootSet<double>;

  py::class_<Muller>(m, "MullerOptions", R"doc(
Options of one Muller run.

Parameters
----------
relative_tolerance : float
    Converged when a step is below ``relative_tolerance * |s| + absolute_tolerance``.
absolute_tolerance : float
    (1/time).
max_iterations : int
    Iterations per run.
max_step : float
    Largest step (1/time); 0 means no limit.
)doc")
      .def(py::init([](double relative_tolerance, double absolute_tolerance, int max_iterations, double max_step) {
             return Muller{relative_tolerance, absolute_tolerance, max_iterations, max_step};
           }),
           arg("relative_tolerance") = Muller{}.relative_tolerance, arg("absolute_tolerance") = Muller{}.absolute_tolerance,
           arg("max_iterations") = Muller{}.max_iterations, arg("max_step") = Muller{}.max_step)
      .def_readwrite("relative_tolerance", &Muller::relative_tolerance, "relative step tolerance (dimensionless)")
      .def_readwrite("absolute_tolerance", &Muller::absolute_tolerance, "absolute step tolerance (1/time)")
      .def_readwrite("max_iterations", &Muller::max_iterations, "iterations per run")
      .def_readwrite("max_step", &Muller::max_step, "largest step (1/time); 0: no limit");

  py::enum_<Certificate>(m, "Certificate", R"doc(
How a root set is proved complete: asked in `RootSearchOptions.certificate`, reported in
`RootSet.certificate` (docs/wittrick_williams.md).

- ``automatic`` (options only): the Wittrick-Williams count for a conservative chain (no
  dampers, no velocity feedback), else the argument principle.
- ``argument_principle``: the winding of D(s) on ``|s| = radius`` (any chain).
- ``wittrick_williams``: the count of natural frequencies below ``radius`` (conservative chains).
)doc")
      .value("automatic", Certificate::automatic, "the count where it applies, else the contour")
      .value("argument_principle", Certificate::argument_principle, "the argument principle's contour")
      .value("wittrick_williams", Certificate::wittrick_williams, "the Wittrick-Williams count");
  set_str(m.attr("Certificate"), [](Certificate c) { return std::string(to_string(c)); });

  py::class_<Options>(m, "RootSearchOptions", R"doc(
Options of `find_eigenvalues`.

Parameters
----------
count : int
    N, the number of eigenvalues of smallest magnitude wanted (a conjugate pair cut by N is
    completed).
muller : MullerOptions
    Options of each Muller run.
max_rounds : int
    Rounds of seeding (each widens or densifies the seeds).
duplicate_tolerance : float
    Roots closer than this relative distance are one root (dimensionless).
real_tolerance : float
    A root with ``|Im s| <= real_tolerance * |s|`` is taken as real (dimensionless).
certificate : Certificate
    Which count certifies the roots: ``automatic`` (the Wittrick-Williams count on a
    conservative chain, else the argument principle), or either one forced
    (``wittrick_williams`` on a chain that is not conservative raises ValueError).
)doc")
      .def(py::init([](int count, const Muller& muller, int max_rounds, double duplicate_tolerance, double real_tolerance,
                       Certificate certificate) {
             Options o;
             o.count = count;
             o.muller = muller;
             o.max_rounds = max_rounds;
             o.duplicate_tolerance = duplicate_tolerance;
             o.real_tolerance = real_tolerance;
             o.certificate = certificate;
             return o;
           }),
           arg("count") = Options{}.count, arg("muller") = Muller{}, arg("max_rounds") = Options{}.max_rounds,
           arg("duplicate_tolerance") = Options{}.duplicate_tolerance, arg("real_tolerance") = Options{}.real_tolerance,
           arg("certificate") = Options{}.certificate)
      .def_readwrite("count", &Options::count, "N: the eigenvalues of smallest magnitude wanted")
      .def_readwrite("muller", &Options::muller, "options of each Muller run")
      .def_readwrite("max_rounds", &Options::max_rounds, "rounds of seeding")
      .def_readwrite("duplicate_tolerance", &Options::duplicate_tolerance, "relative distance of duplicate roots")
      .def_readwrite("real_tolerance", &Options::real_tolerance, "relative |Im s| below which a root is real")
      .def_readwrite("certificate", &Options::certificate, "which count certifies the roots (Certificate)");

  py::class_<R>(m, "Root", "One eigenvalue found by `find_eigenvalues`.")
      .def_readonly("value", &R::value, "the eigenvalue s (1/time)")
      .def_readonly("residual", &R::residual,
                    "dimensionless residual of the characteristic function at the root (CharacteristicValue.relative)")
      .def_readonly("iterations", &R::iterations, "iterations of the solve that found it: Muller's, or the bracketed solve's on the "
                    "Wittrick-Williams path (0 for a root at s = 0)")
      .def("__repr__", [](const R& r) {
        return "Root(value=" + repr_complex(r.value) + ", residual=" + repr_double(r.residual) + ")";
      });

  py::class_<Set>(m, "RootSet", R"doc(
The result of `find_eigenvalues`: the roots and their certificate.

The search is certified when the count named by ``certificate`` (the argument principle, or
twice the Wittrick-Williams count of natural frequencies below ``radius``) gives as many roots
in ``|s| < radius`` as were found; otherwise ``status`` is not ``converged`` and ``message``
says what was tried.
)doc")
      .def_readonly("roots", &Set::roots, "the roots (list of Root), by |s|, then by Im s (conjugates adjacent)")
      .def_readonly("status", &Set::status, "Status.converged when certified")
      .def_readonly("found_in_disc", &Set::found_in_disc, "roots found in |s| < radius")
      .def_readonly("counted_in_disc", &Set::counted_in_disc, "roots counted there by the certificate's count (None: unresolved)")
      .def_readonly("radius", &Set::radius, "radius of the counting disc (1/time)")
      .def_readonly("certified", &Set::certified, "found_in_disc == counted_in_disc")
      .def_readonly("certificate", &Set::certificate,
                    "the count taken: Certificate.argument_principle or Certificate.wittrick_williams")
      .def_readonly("evaluations", &Set::evaluations,
                    "evaluations of the characteristic function (and sweeps of the Wittrick-Williams count)")
      .def_readonly("message", &Set::message, "what was found, or what was tried")
      .def(
          "values",
          [](const Set& s) {
            std::vector<complex> v;
            for (const auto& r : s.roots) v.push_back(r.value);
            return to_array(v);
          },
          R"doc(
The eigenvalues as an array (a pyflexarm convenience).

Returns
-------
numpy.ndarray
    1-D complex, in the order of ``roots`` (1/time).
)doc")
      .def("__len__", [](const Set& s) { return s.roots.size(); })
      .def("__repr__", [](const Set& s) {
        return "RootSet(" + std::to_string(s.roots.size()) + " roots, certified=" + (s.certified ? "True" : "False") +
               ", certificate=" + to_string(s.certificate) + ", status=" + to_string(s.status) + ")";
      });

  m.def(
      "find_eigenvalues",
      [](const Chain& chain, std::optional<Options> options, std::optional<int> count) {
        Options o = options.value_or(Options{});
        if (count) o.count = *count;
        py::gil_scoped_release release;
        return find_eigenvalues(chain, o);
      },
      arg("chain"), arg("options") = py::none(), py::kw_only(), arg("count") = py::none(), R"doc(
The first N eigenvalues of a chain by magnitude: the roots of det P_h(s) (eq. 8).

A conservative chain (no dampers, no velocity feedback) is solved along the imaginary axis and
certified by the Wittrick-Williams count; any other chain (or ``options.certificate =
Certificate.argument_principle``) by Muller runs seeded along the imaginary and real axes (and
on a polar grid if needed), with deflation, certified by an argument-principle count.
``RootSet.certificate`` says which. Runs with the GIL released.

Parameters
----------
chain : Chain
    The arm.
options : RootSearchOptions, optional
    Search options (default: ``RootSearchOptions()``, N = 10).
count : int, optional
    N, overriding ``options.count``.

Returns
-------
RootSet
    Roots by |s| (1/time), conjugate pairs adjacent, with the certificate. Non-convergence is
    reported in ``status`` and ``message``, not raised.

Raises
------
ValueError
    If N < 1, or ``options.certificate`` is ``wittrick_williams`` and the chain is not
    conservative.
)doc");
}

}  // namespace flexarm::python
