// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of response/time_response.hpp: input signals, the pole expansion of G(s)
/// (certified poles, exact principal parts, the exact quasi-static remainder) and the exact
/// time responses built on it; the heavy calls run with the GIL released.
#include <algorithm>
#include <optional>

#include "bindings.hpp"
#include "flexarm/response/time_response.hpp"

namespace flexarm::python {
namespace {

using Piece = InputPiece<double>;
using Signal = InputSignal;
using Options = PoleExpansionOptions<double>;
using Term = PoleTerm<double>;
using Expansion = PoleExpansion<double>;
using Response = TimeResponse<double>;

/// A 1-D float64 array holding a copy of `values`.
py::array_t<double> to_real_array(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

/// The times of a response from any 1-D array-like of floats; anything else is refused naming
/// "times" (the C++ checks each entry: "times/<k>" for a negative or non-finite one).
std::vector<double> times_from(const py::object& times) {
  RealArray t = RealArray::ensure(times);
  if (!t) {
    PyErr_Clear();
    throw invalid_argument("times: must be a 1-D array of floats (time)");
  }
  FLEXARM_CHECK(t.ndim() <= 1, "times", "must be 1-D, got " << t.ndim() << " dimensions");
  return std::vector<double>(t.data(), t.data() + t.size());
}

std::string status_text(Status s) { return std::string(to_string(s)); }

}  // namespace

void bind_time_response(py::module_& m) {
  using py::arg;

  // --- inputs ------------------------------------------------------------------------------

  py::class_<Piece>(m, "InputPiece", R"doc(
One piece of an input signal: from `start` to the next piece's start (or for ever),
``u(t) = sum_n taylor[n] (t - start)^n / n!``, plus an impulse ``impulse * delta(t - start)``.

Parameters
----------
start : float
    Time at which the piece begins (time, >= 0).
taylor : sequence of float, optional
    u, u', u'', ... at start+ (actuator units / time^n; at most 9 coefficients).
impulse : float, optional
    Weight of the impulse at start (actuator units x time).
)doc")
      .def(py::init([](double start, std::vector<double> taylor, double impulse) {
             return Piece{start, std::move(taylor), impulse};
           }),
           arg("start") = 0.0, arg("taylor") = std::vector<double>{}, arg("impulse") = 0.0)
      .def_readwrite("start", &Piece::start, "time at which the piece begins (time)")
      .def_readwrite("taylor", &Piece::taylor, "u, u', u'', ... at start+ (list of float)")
      .def_readwrite("impulse", &Piece::impulse, "weight of delta(t - start) (actuator units x time)")
      .def("__repr__", [](const Piece& p) {
        return "InputPiece(start=" + repr_double(p.start) + ", taylor=" + py::repr(py::cast(p.taylor)).cast<std::string>() +
               ", impulse=" + repr_double(p.impulse) + ")";
      });

  py::class_<Signal>(m, "InputSignal", R"doc(
The input u(t) of one actuator: piecewise polynomial with impulses at the break points (0 before
the first piece). Made by `step_input`, `impulse_input`, `ramp_input`, `smooth_step_input`,
`joint_command_input`, or from pieces.

Parameters
----------
actuator : int
    Index into the plant's actuators.
pieces : sequence of InputPiece
    Starting at strictly increasing times >= 0 (checked when a response is computed: the
    messages name ``pieces/<i>/start``, ``pieces/<i>/taylor``, ...).
)doc")
      .def(py::init([](std::size_t actuator, std::vector<Piece> pieces) { return Signal{actuator, std::move(pieces)}; }),
           arg("actuator") = 0, arg("pieces") = std::vector<Piece>{})
      .def_readwrite("actuator", &Signal::actuator, "index into the plant's actuators")
      .def_readwrite("pieces", &Signal::pieces, "list of InputPiece")
      .def(
          "value",
          [](const Signal& s, const py::object& times) {
            const std::vector<double> t = times_from(times);
            std::vector<double> u(t.size(), 0.0);
            for (std::size_t k = 0; k < t.size(); ++k)
              for (const auto& p : s.pieces)
                if (p.start <= t[k]) u[k] = detail::derivative_at(p, 0, t[k] - p.start);
            return to_real_array(u);
          },
          arg("times"), R"doc(
u(t) at the given times, without the impulses (a pyflexarm convenience for plots).

Parameters
----------
times : array_like of float
    Times (time).

Returns
-------
numpy.ndarray
    1-D float, the polynomial part of the signal (actuator units).
)doc")
      .def("__repr__", [](const Signal& s) {
        return "InputSignal(actuator=" + std::to_string(s.actuator) + ", " + std::to_string(s.pieces.size()) + " pieces)";
      });

  m.def("step_input", &step_input<double>, arg("actuator"), arg("amplitude") = 1.0, R"doc(
A step of height `amplitude` of actuator `actuator` at t = 0.

Parameters
----------
actuator : int
    Index into the plant's actuators.
amplitude : float, optional
    Height (actuator units; default 1).

Returns
-------
InputSignal
)doc");
  m.def("impulse_input", &impulse_input<double>, arg("actuator"), arg("amplitude") = 1.0, R"doc(
An impulse ``amplitude * delta(t)`` of actuator `actuator`.

Parameters
----------
actuator : int
    Index into the plant's actuators.
amplitude : float, optional
    Weight (actuator units x time; default 1).

Returns
-------
InputSignal
)doc");
  m.def("ramp_input", &ramp_input<double>, arg("actuator"), arg("slope"), R"doc(
A ramp ``u = slope * t`` of actuator `actuator` from t = 0.

Parameters
----------
actuator : int
    Index into the plant's actuators.
slope : float
    (actuator units / time).

Returns
-------
InputSignal
)doc");
  m.def("smooth_step_input", &smooth_step_input<double>, arg("actuator"), arg("amplitude"), arg("duration"), R"doc(
The smooth point-to-point move from 0 to `amplitude` over [0, duration]: the quintic
``A (10 x^3 - 15 x^4 + 6 x^5)``, x = t / duration, whose first two derivatives vanish at both ends.

Parameters
----------
actuator : int
    Index into the plant's actuators.
amplitude : float
    Final value (actuator units).
duration : float
    Length of the move (time, > 0).

Returns
-------
InputSignal

Raises
------
ValueError
    Naming ``duration`` unless it is finite and positive.
)doc");
  m.def(
      "joint_command_input",
      [](const Plant& plant, std::size_t actuator, double amplitude, double duration) {
        return joint_command_input(plant, actuator, amplitude, duration);
      },
      arg("plant"), arg("actuator"), arg("amplitude"), arg("duration") = 0.0, R"doc(
The torque of a command r(t) of joint `actuator`'s angle through the joint's own loop
``u = -kp (theta - r) - kv (theta' - r')``, i.e. the added torque ``kp r + kv r'`` (sec. 4.3.1).

Parameters
----------
plant : Plant
    The closed loop (its joint's position_gain and velocity_gain are kp and kv).
actuator : int
    Index of a joint_torque actuator of the plant.
amplitude : float
    Final angle of the command (rad).
duration : float, optional
    0 (default): a step of r (the torque then holds an impulse ``kv * amplitude`` at t = 0);
    otherwise the quintic move over [0, duration] (time).

Returns
-------
InputSignal

Raises
------
ValueError
    Naming ``actuator`` (not a joint torque, or out of range) or ``duration`` (negative).
)doc");

  // --- the expansion -----------------------------------------------------------------------

  py::class_<Options>(m, "PoleExpansionOptions", R"doc(
Options of `pole_expansion`.

Parameters
----------
count : int
    N, the roots of smallest magnitude used (a conjugate pair cut by N is completed; >= 1).
search : RootSearchOptions
    The root search (its ``count`` is replaced by the one above).
remainder_order : int
    q: the quasi-static terms ``e_0 u + e_1 u' + ... + e_q u^(q)`` of the remainder used (0..8).
samples : int
    Points per contour; 0 (default) takes 48 (the trapezoid error falls like 0.4^samples).
)doc")
      .def(py::init([](int count, const RootSearchOptions<double>& search, int remainder_order, int samples) {
             Options o;
             o.count = count;
             o.search = search;
             o.remainder_order = remainder_order;
             o.samples = samples;
             return o;
           }),
           arg("count") = Options{}.count, arg("search") = RootSearchOptions<double>{},
           arg("remainder_order") = Options{}.remainder_order, arg("samples") = Options{}.samples)
      .def_readwrite("count", &Options::count, "N: the roots of smallest magnitude used")
      .def_readwrite("search", &Options::search, "RootSearchOptions of the root search")
      .def_readwrite("remainder_order", &Options::remainder_order, "q: quasi-static terms of the remainder used (0..8)")
      .def_readwrite("samples", &Options::samples, "points per contour (0: automatic)")
      .def("__repr__", [](const Options& o) {
        return "PoleExpansionOptions(count=" + std::to_string(o.count) + ", remainder_order=" +
               std::to_string(o.remainder_order) + ", samples=" + std::to_string(o.samples) + ")";
      });

  py::class_<Term>(m, "PoleTerm", R"doc(
The principal part of G at one root, or at a conjugate pair: near the pole lambda,
``G(s) ~ sum_j laurent[j - 1] / (s - lambda)^j``.
)doc")
      .def_readonly("pole", &Term::pole, "lambda (1/time); the upper member of a pair")
      .def_readonly("pair", &Term::pair, "the term stands for lambda and conj(lambda) (coefficients conjugated)")
      .def_readonly("multiplicity", &Term::multiplicity, "q: roots at s = 0 may be multiple, others are simple")
      .def_readonly("laurent", &Term::laurent, "list of p x m complex arrays: laurent[j - 1] = c_{-j}")
      .def_readonly("radius", &Term::radius, "of the contour that gave the coefficients (1/time)")
      .def("__repr__", [](const Term& t) {
        return "PoleTerm(pole=" + repr_complex(t.pole) + ", pair=" + (t.pair ? "True" : "False") +
               ", multiplicity=" + std::to_string(t.multiplicity) + ")";
      });

  py::class_<Expansion>(m, "PoleExpansion", R"doc(
G(s) as the principal parts at its certified poles plus an exact remainder,
``G(s) = sum of the terms' principal parts + E(s)``, ``E(s) = sum_j remainder[j] s^j`` in
``|s| < remainder_radius``. Made by `pole_expansion`; used by `time_response` and
`release_response`.

``status`` is ``converged`` when the roots are certified, ``max_iterations`` when they are not
(the expansion is still built; ``message`` says so) and ``failed`` when a contour could not be
evaluated (then no response can be computed from it).
)doc")
      .def_readonly("roots", &Expansion::roots, "RootSet: the certified poles with their certificate")
      .def_readonly("terms", &Expansion::terms, "list of PoleTerm, one per distinct root (pairs once)")
      .def_readonly("remainder", &Expansion::remainder, "list of p x m complex arrays: e_j = E^(j)(0) / j!")
      .def_readonly("remainder_order", &Expansion::remainder_order, "q: e_0 .. e_q are used in responses")
      .def_readonly("remainder_radius", &Expansion::remainder_radius, "of the contour that gave the e_j (1/time)")
      .def_readonly("poles_used", &Expansion::poles_used, "roots used, with multiplicity and conjugates")
      .def_readonly("evaluations", &Expansion::evaluations, "exact G evaluations of the contours")
      .def_readonly("outputs", &Expansion::outputs, "p, the plant's sensors")
      .def_readonly("inputs", &Expansion::inputs, "m, the plant's actuators")
      .def_readonly("certified", &Expansion::certified, "the roots' certificate (all roots in |s| < roots.radius used)")
      .def_readonly("status", &Expansion::status, "Status: converged, max_iterations (not certified) or failed")
      .def_readonly("message", &Expansion::message, "str")
      .def(
          "poles",
          [](const Expansion& e) {
            std::vector<complex> v;
            for (const auto& r : e.roots.roots) v.push_back(r.value);
            return to_array(v);
          },
          R"doc(
The poles used, as an array (conjugates and repeated zeros included).

Returns
-------
numpy.ndarray
    1-D complex (1/time), in the order of ``roots.roots``.
)doc")
      .def(
          "static_gain", [](const Expansion& e) { return static_gain(e); },
          R"doc(
G(0) from the expansion: ``e_0 - sum c_{-1} / lambda`` (exact whatever N is).

Returns
-------
numpy.ndarray
    p x m complex (real up to rounding; sensor units per actuator unit).

Raises
------
ValueError
    Naming ``expansion`` if s = 0 is a pole (rigid-body motion: no static equilibrium) or the
    expansion failed.
)doc")
      .def("__repr__", [](const Expansion& e) {
        return "PoleExpansion(" + std::to_string(e.poles_used) + " poles, certified=" + (e.certified ? "True" : "False") +
               ", status=" + status_text(e.status) + ")";
      });

  m.def(
      "pole_expansion",
      [](const Plant& plant, std::optional<Options> options, std::optional<int> count) {
        Options o = options.value_or(Options{});
        if (count) o.count = *count;
        py::gil_scoped_release release;
        return pole_expansion(plant, o);
      },
      arg("plant"), arg("options") = py::none(), py::kw_only(), arg("count") = py::none(), R"doc(
The plant's G(s) as certified poles with exact principal parts plus an exact remainder.

The poles are `find_eigenvalues` of the plant (the closed loop: joint gains folded into the
chain, any other output feedback in the bordered block system); the Laurent coefficients at
each and the remainder's Taylor coefficients come from the exact G by the trapezoid rule on
small circles, not from a fit (docs/time_response.md). Runs with the GIL released.

Parameters
----------
plant : Plant
    At least one sensor and one actuator.
options : PoleExpansionOptions, optional
    N, the root search, the remainder order, the contour samples (default N = 20).
count : int, optional
    N, overriding ``options.count``.

Returns
-------
PoleExpansion
    Non-convergence is its ``status``, not an exception.

Raises
------
ValueError
    Naming ``sensors``, ``actuators``, ``count``, ``remainder_order`` or ``samples``.
)doc");

  // --- responses ---------------------------------------------------------------------------

  py::class_<Response>(m, "TimeResponse", R"doc(
Sensor responses y(t) on a time grid, with their own check.

``outputs[i, k]`` is sensor i at ``times[k]``. ``error_estimate[i]`` is the estimated size of
what the N poles and the remainder leave out (the ringing of the omitted modes: for a step
exactly the error at t = 0+) -- an estimate, not a bound.
)doc")
      .def_property_readonly(
          "times", [](const Response& r) { return to_real_array(r.times); }, "1-D float, as given (time)")
      .def_readonly("outputs", &Response::outputs, "p x len(times) float: sensor i at times[k] (units of sensor i)")
      .def_readonly("error_estimate", &Response::error_estimate,
                    "per sensor: estimated size of the truncation (units of the sensor)")
      .def_readonly("remainder_size", &Response::remainder_size,
                    "per sensor: max over the grid of the quasi-static remainder's part of y")
      .def_readonly("poles_used", &Response::poles_used, "poles used, with multiplicity and conjugates")
      .def_readonly("radius", &Response::radius, "of the certified disc (1/time)")
      .def_readonly("certified", &Response::certified, "the poles' certificate")
      .def_readonly("status", &Response::status, "Status of the expansion")
      .def_readonly("message", &Response::message, "str")
      .def("__repr__", [](const Response& r) {
        return "TimeResponse(" + std::to_string(r.outputs.rows()) + " outputs x " + std::to_string(r.times.size()) +
               " times, poles_used=" + std::to_string(r.poles_used) + ", certified=" + (r.certified ? "True" : "False") + ")";
      });

  m.def(
      "time_response",
      [](const Expansion& expansion, const Signal& input, const py::object& times) {
        const std::vector<double> t = times_from(times);
        py::gil_scoped_release release;
        return time_response(expansion, input, t);
      },
      arg("expansion"), arg("input"), arg("times"), R"doc(
The sensors' exact response to an input of one actuator, from the pole expansion.

``y(t) = sum over the terms of c x(t)`` (modal coordinates propagated exactly piece by piece)
``+ sum_{j <= q} e_j u^(j)(t)`` (the remainder: the omitted modes quasi-statically). Zero
initial conditions; an impulse at a piece's start acts at that instant (y is taken just after
it). Runs with the GIL released.

Parameters
----------
expansion : PoleExpansion
    From `pole_expansion` (a failed one is refused).
input : InputSignal
    The actuator and its piecewise-polynomial signal.
times : array_like of float
    Where y is wanted (time, >= 0, finite, any order).

Returns
-------
TimeResponse

Raises
------
ValueError
    Naming ``times/<k>``, ``actuator``, ``pieces/<i>/...`` or ``expansion``.
)doc");

  m.def(
      "release_response",
      [](const Expansion& expansion, std::size_t actuator, double amplitude, const py::object& times) {
        const std::vector<double> t = times_from(times);
        py::gil_scoped_release release;
        return release_response(expansion, actuator, amplitude, t);
      },
      arg("expansion"), arg("actuator"), arg("amplitude"), arg("times"), R"doc(
The free response from the static equilibrium under a constant input `amplitude` of actuator
`actuator`, held for t < 0 and removed at t = 0.

``y(t) = G(0) amplitude - (step response)(t)``: the released static shape rings in every mode.
Runs with the GIL released.

Parameters
----------
expansion : PoleExpansion
    From `pole_expansion`, without a pole at s = 0.
actuator : int
    The input that held the plant.
amplitude : float
    Its value for t < 0 (actuator units).
times : array_like of float
    Where y is wanted (time, >= 0).

Returns
-------
TimeResponse

Raises
------
ValueError
    As `time_response`, and naming ``expansion`` if s = 0 is a pole (no static equilibrium).
)doc");
}

}  // namespace flexarm::python
