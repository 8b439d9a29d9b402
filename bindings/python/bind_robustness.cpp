// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of design/robustness.hpp, design/verdict.hpp's judge_closed_loop and
/// io/robustness.hpp: fixed gains judged over payload and parameter ranges.
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "flexarm/design/robustness.hpp"
#include "flexarm/design/verdict.hpp"
#include "flexarm/io/robustness.hpp"

namespace flexarm::python {

void bind_robustness(py::module_& m) {
  using py::arg;
  using Options = VerdictOptions<double>;
  using Range = ParameterRange<double>;
  using ScanSpec = RobustnessScanSpec<double>;
  using Check = ClosedLoopCheck<double>;
  using Point = RobustnessPoint<double>;
  using Change = VerdictChange<double>;
  using Scan = RobustnessScan<double>;
  using Result = RobustnessResult<double>;

  py::class_<Options>(m, "VerdictOptions", R"doc(
What the verdict on a closed loop needs (design/verdict.hpp).

Parameters
----------
tolerance : float
    A target is met by a root within this relative distance ``|root - target| / |target|``
    (dimensionless; default 1e-6).
stability_margin : float
    Every root needs ``Re s < -stability_margin |s|`` (dimensionless; default 1e-9).
light_damping : float
    Damping ratio below which a stable root is flagged (dimensionless; default 0.02).
)doc")
      .def(py::init([](double tolerance, double stability_margin, double light_damping) {
             Options o;
             o.tolerance = tolerance;
             o.stability_margin = stability_margin;
             o.light_damping = light_damping;
             return o;
           }),
           arg("tolerance") = Options{}.tolerance, arg("stability_margin") = Options{}.stability_margin,
           arg("light_damping") = Options{}.light_damping)
      .def_readwrite("tolerance", &Options::tolerance, "relative distance that meets a target (dimensionless)")
      .def_readwrite("stability_margin", &Options::stability_margin, "required Re s < -margin |s| (dimensionless)")
      .def_readwrite("light_damping", &Options::light_damping, "damping ratio flagged as light (dimensionless)")
      .def("__repr__", [](const Options& o) {
        return "VerdictOptions(tolerance=" + repr_double(o.tolerance) + ", stability_margin=" + repr_double(o.stability_margin) +
               ", light_damping=" + repr_double(o.light_damping) + ")";
      });

  m.def(
      "judge_closed_loop",
      [](const RootSet<double>& roots, const std::vector<complex>& targets, const Options& options) {
        return judge_closed_loop(roots, complete_conjugates(targets), options);
      },
      arg("roots"), arg("targets"), arg("options") = Options{}, R"doc(
The verdict on a closed-loop root list against targets (design/verdict.hpp): certified, every
target met by a distinct root, every root stable, no other root dominating the targets.

Parameters
----------
roots : RootSet
    The closed-loop eigenvalues with their certificate (`find_eigenvalues`).
targets : sequence of complex
    The requested poles (1/time); a complex target stands for its conjugate too.
options : VerdictOptions, optional
    Tolerance, stability margin, light damping.

Returns
-------
DesignVerdict
)doc");

  py::class_<Range>(m, "ParameterRange", R"doc(
One number of one element of the chain moved from `low` to `high` along a scan.

Parameters
----------
element : int
    Element index in the chain.
field : str
    The number's name as in the spec schema (beam: length, EI, mu; joint: stiffness, damping,
    position_gain, velocity_gain; mass: mass, inertia; spring: stiffness, damping; link:
    length; rigid_body: mass, inertia, length, center_offset).
low, high : float
    The range (the field's units).
)doc")
      .def(py::init([](std::size_t element, std::string field, double low, double high) {
             return Range{element, std::move(field), low, high};
           }),
           arg("element"), arg("field"), arg("low"), arg("high"))
      .def_readwrite("element", &Range::element, "element index")
      .def_readwrite("field", &Range::field, "the number's name")
      .def_readwrite("low", &Range::low, "start of the range")
      .def_readwrite("high", &Range::high, "end of the range")
      .def("pointer", &Range::pointer, R"doc(
The parameter's JSON pointer in the spec.

Returns
-------
str
    ``/chain/<element>/<field>``.
)doc");

  py::class_<ScanSpec>(m, "RobustnessScanSpec", R"doc(
Parameters moved together along one line, value = low + u (high - low) at `points` values of u
in [0, 1].

Parameters
----------
name : str
    ``"payload"`` or the parameter's pointer.
parameters : list of ParameterRange
points : int
    Grid points, at least 2 (default 11).
)doc")
      .def(py::init([](std::string name, std::vector<Range> parameters, int points) {
             return ScanSpec{std::move(name), std::move(parameters), points};
           }),
           arg("name"), arg("parameters"), arg("points") = 11)
      .def_readwrite("name", &ScanSpec::name, "str")
      .def_readwrite("parameters", &ScanSpec::parameters, "list of ParameterRange")
      .def_readwrite("points", &ScanSpec::points, "grid points");

  py::class_<RobustnessSpec>(m, "RobustnessSpec", R"doc(
The "robustness" object of a spec: the scans and the verdict's target tolerance over them.

Parameters
----------
scans : list of RobustnessScanSpec
target_tolerance : float
    A target is met within this relative distance over the ranges (dimensionless; default 0.05).
bisections : int
    Halvings of a grid interval around a change of the verdict (default 30).
)doc")
      .def(py::init([](std::vector<ScanSpec> scans, double target_tolerance, int bisections) {
             RobustnessSpec r;
             r.scans = std::move(scans);
             r.target_tolerance = target_tolerance;
             r.bisections = bisections;
             return r;
           }),
           arg("scans") = std::vector<ScanSpec>{}, arg("target_tolerance") = RobustnessSpec{}.target_tolerance,
           arg("bisections") = RobustnessSpec{}.bisections)
      .def_readwrite("scans", &RobustnessSpec::scans, "list of RobustnessScanSpec")
      .def_readwrite("target_tolerance", &RobustnessSpec::target_tolerance, "relative distance that meets a target")
      .def_readwrite("bisections", &RobustnessSpec::bisections, "halvings around a change of the verdict");

  py::class_<Check>(m, "ClosedLoopCheck", "The closed loop at one point: certified roots, verdict, worst damping.")
      .def_readonly("roots", &Check::roots, "RootSet of the closed loop")
      .def_readonly("verdict", &Check::verdict, "DesignVerdict against the targets")
      .def_property_readonly(
          "dominant", [](const Check& c) { return to_array(c.dominant); },
          "for each target the nearest root not yet taken (1/time)")
      .def_readonly("worst_damping_ratio", &Check::worst_damping_ratio, "min of -Re s/|s| over the roots that have one (dimensionless; a root at s = 0 has none; NaN when no root has one)")
      .def_readonly("smallest_decay_rate", &Check::smallest_decay_rate, "min of -Re s over the roots (1/time)");

  py::class_<Point>(m, "RobustnessPoint", "One point of a scan.")
      .def_readonly("u", &Point::u, "position on the scan's line, in [0, 1]")
      .def_readonly("values", &Point::values, "list of float: the scan's parameters here")
      .def_readonly("check", &Point::check, "ClosedLoopCheck");

  py::class_<Change>(m, "VerdictChange", "A change of the verdict between two grid points, located by bisection.")
      .def_readonly("u", &Change::u, "the bisected position")
      .def_readonly("u_met", &Change::u_met, "the final bracket's end where the specification is met")
      .def_readonly("u_not_met", &Change::u_not_met, "the final bracket's end where it is not")
      .def_readonly("values", &Change::values, "list of float: the parameters at u")
      .def_readonly("met_below", &Change::met_below, "met on the side of smaller u")
      .def_readonly("failures", &Change::failures, "list of str: the verdict's failures at u_not_met");

  py::class_<Scan>(m, "RobustnessScan", "One scan of a robustness run: its points and the changes of the verdict.")
      .def_readonly("name", &Scan::name, "str")
      .def_readonly("parameters", &Scan::parameters, "list of ParameterRange")
      .def_readonly("points", &Scan::points, "list of RobustnessPoint")
      .def_readonly("changes", &Scan::changes, "list of VerdictChange")
      .def_readonly("all_met", &Scan::all_met, "the specification is met at every grid point")
      .def_readonly("worst_damping_ratio", &Scan::worst_damping_ratio, "over the grid points (dimensionless)")
      .def_readonly("smallest_decay_rate", &Scan::smallest_decay_rate, "over the grid points (1/time)");

  py::class_<Result>(m, "RobustnessResult", "Fixed gains judged over the scans of a RobustnessSpec.")
      .def_readonly("joint", &Result::joint, "the controlled joint")
      .def_readonly("position_gain", &Result::position_gain, "fixed kp (torque/rad)")
      .def_readonly("velocity_gain", &Result::velocity_gain, "fixed kv (torque/(rad/time))")
      .def_property_readonly(
          "targets", [](const Result& r) { return to_array(r.targets); }, "targets with conjugates (1/time)")
      .def_readonly("verdict_options", &Result::verdict_options, "VerdictOptions used (tolerance = target_tolerance)")
      .def_readonly("nominal", &Result::nominal, "ClosedLoopCheck of the chain as given")
      .def_readonly("scans", &Result::scans, "list of RobustnessScan")
      .def_readonly("all_met", &Result::all_met, "met at the nominal point and at every grid point")
      .def_readonly("worst_damping_ratio", &Result::worst_damping_ratio, "over every point (dimensionless)")
      .def_readonly("worst_damping_scan", &Result::worst_damping_scan, "its scan (None: the nominal point)")
      .def_readonly("worst_damping_point", &Result::worst_damping_point, "its point in the scan (None: nominal)")
      .def_readonly("smallest_decay_rate", &Result::smallest_decay_rate, "over every point (1/time)")
      .def_readonly("smallest_decay_scan", &Result::smallest_decay_scan, "its scan (None: the nominal point)")
      .def_readonly("smallest_decay_point", &Result::smallest_decay_point, "its point in the scan (None: nominal)");

  py::class_<RobustnessStudy>(m, "RobustnessStudy", "A spec with its \"robustness\" object.")
      .def_readonly("spec", &RobustnessStudy::spec, "ArmSpec")
      .def_readonly("robustness", &RobustnessStudy::robustness, "RobustnessSpec");

  m.def("parse_robustness_study", &parse_robustness_study, arg("text"), arg("origin") = "spec", R"doc(
Parses a spec with its "robustness" object (docs/spec_schema.md) from JSON text.

Parameters
----------
text : str
    The JSON document (it needs a "design" section and a "robustness" object).
origin : str, optional
    Names the source in messages.

Returns
-------
RobustnessStudy

Raises
------
ValueError
    With the JSON pointer of the offending field (``/robustness/payload/mass/1: ...``).
)doc");
  m.def("load_robustness_study", &load_robustness_study, arg("path"), R"doc(
Reads a spec file with a "robustness" object, as ``flexarm_design robustness`` does.

Parameters
----------
path : str
    The file; "-" reads standard input.

Returns
-------
RobustnessStudy
)doc");

  m.def("element_parameter", &element_parameter<double>, arg("chain"), arg("element"), arg("name"), R"doc(
The value of a named number of an element (names as in the spec schema).

Parameters
----------
chain : Chain
element : int
    Element index.
name : str
    E.g. ``"EI"``, ``"mass"``, ``"position_gain"``.

Returns
-------
float
)doc");
  m.def("with_element_parameter", &with_element_parameter<double>, arg("chain"), arg("element"), arg("name"), arg("value"),
        R"doc(
A copy of the chain with one named number of one element replaced (validated).

Parameters
----------
chain : Chain
element : int
    Element index.
name : str
    E.g. ``"EI"``, ``"mass"``.
value : float
    The new value (the field's units).

Returns
-------
Chain
)doc");

  m.def(
      "check_closed_loop",
      [](const Chain& chain, const std::vector<complex>& targets, const Options& options, int count,
         std::vector<complex> seeds) {
        py::gil_scoped_release release;
        RootSearchOptions<double> search;
        search.count = count;
        search.seeds = std::move(seeds);
        return check_closed_loop(chain, complete_conjugates(targets), options, search);
      },
      arg("chain"), arg("targets"), arg("options") = Options{}, arg("count") = 8, arg("seeds") = std::vector<complex>{}, R"doc(
The closed loop of a chain with its gains as they are: certified roots, the verdict against the
targets, the dominant poles, the worst damping ratio and the smallest decay rate. Runs with the
GIL released.

Parameters
----------
chain : Chain
    The arm with its joint gains.
targets : sequence of complex
    The requested poles (1/time); a complex target stands for its conjugate too.
options : VerdictOptions, optional
count : int, optional
    Roots searched (default 8; a design's own verdict examines its spec's
    ``checked_root_count()``: the targets and ``check_modes`` more).
seeds : sequence of complex, optional
    Roots of a neighbouring chain (the previous point of a sweep): the search starts from them
    and is certified all the same, in fewer evaluations.

Returns
-------
ClosedLoopCheck
)doc");

  m.def(
      "analyze_robustness",
      [](const DesignResult<double>& result, const DesignSpec& design_spec, const RobustnessSpec& spec) {
        py::gil_scoped_release release;
        return robustness(result, design_spec, spec);
      },
      arg("result"), arg("design"), arg("spec"), R"doc(
The robustness of a design's gains: its closed loop over every scan of `spec`
(design/robustness.hpp), as ``flexarm_design robustness`` computes it. Runs with the GIL released.

Parameters
----------
result : DesignResult
    The design (its closed_loop, joint and targets).
design : DesignSpec
    Its specification (stability margin, light damping, model order and check_modes).
spec : RobustnessSpec
    The scans and the target tolerance over them.

Returns
-------
RobustnessResult
)doc");
  m.def(
      "analyze_robustness",
      [](const Chain& closed_loop, std::size_t joint, const std::vector<complex>& targets, const RobustnessSpec& spec,
         const Options& options, int count) {
        py::gil_scoped_release release;
        RootSearchOptions<double> search;
        search.count = count;
        return robustness(closed_loop, joint, complete_conjugates(targets), spec, options, search);
      },
      arg("closed_loop"), arg("joint"), arg("targets"), arg("spec"), arg("options") = Options{}, arg("count") = 8, R"doc(
The robustness of fixed gains: the chain as given (its gains) over every scan of `spec`.

Parameters
----------
closed_loop : Chain
    The arm with the gains to judge (the nominal point).
joint : int
    The controlled joint (reported).
targets : sequence of complex
    The requested poles (1/time); a complex target stands for its conjugate too.
spec : RobustnessSpec
options : VerdictOptions, optional
    Its tolerance is replaced by spec.target_tolerance.
count : int, optional
    Roots searched at each point (default 8).

Returns
-------
RobustnessResult
)doc");

  m.def("robustness_report_json", &robustness_report_json, arg("result"), arg("name"), arg("design"), arg("indent") = 2, R"doc(
The report of a robustness run as JSON text: the body that ``flexarm_design robustness`` writes
(it adds "flexarm_version" and "command").

Parameters
----------
result : RobustnessResult
name : str
    The spec's name.
design : DesignResult
    The design whose gains were judged.
indent : int, optional
    Spaces per level (default 2).

Returns
-------
str
)doc");
}

}  // namespace flexarm::python
