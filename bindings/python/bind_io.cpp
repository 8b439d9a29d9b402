// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of io/spec.hpp and io/report.hpp (the compiled flexarm::io library): JSON
/// specs as the CLI reads them, and the analysis report as the CLI writes it.
#include <optional>

#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "flexarm/io/design_report.hpp"
#include "flexarm/io/report.hpp"
#include "flexarm/io/spec.hpp"

namespace flexarm::python {

void bind_io(py::module_& m) {
  using py::arg;

  py::class_<AnalysisOptions>(m, "AnalysisOptions", R"doc(
What `analyze` (and ``flexarm_design analyze``) reports: the "analysis" section of a spec.

Parameters
----------
eigenvalues : int
    The first N eigenvalues by magnitude (default 10).
mode_shapes : int
    Mode shapes of the first this many modes (Im s >= 0; default 0).
points_per_element : int
    Samples along each beam of a mode shape (default 21).
)doc")
      .def(py::init([](int eigenvalues, int mode_shapes, int points_per_element) {
             return AnalysisOptions{eigenvalues, mode_shapes, points_per_element};
           }),
           arg("eigenvalues") = AnalysisOptions{}.eigenvalues, arg("mode_shapes") = AnalysisOptions{}.mode_shapes,
           arg("points_per_element") = AnalysisOptions{}.points_per_element)
      .def_readwrite("eigenvalues", &AnalysisOptions::eigenvalues, "N eigenvalues by |s|")
      .def_readwrite("mode_shapes", &AnalysisOptions::mode_shapes, "mode shapes of the first modes")
      .def_readwrite("points_per_element", &AnalysisOptions::points_per_element, "samples along each beam")
      .def("__repr__", [](const AnalysisOptions& a) {
        return "AnalysisOptions(eigenvalues=" + std::to_string(a.eigenvalues) + ", mode_shapes=" +
               std::to_string(a.mode_shapes) + ", points_per_element=" + std::to_string(a.points_per_element) + ")";
      });

  py::class_<ArmSpec>(m, "ArmSpec", R"doc(
A parsed, validated spec: chain, sensors, actuators, analysis options and design section.

Usually made by `load_spec`, `parse_spec` or ``pyflexarm.spec_from_dict``; the constructor
validates every sensor and actuator against the chain.

Parameters
----------
name : str
    The spec's name.
chain : Chain
    The arm.
sensors : list of Sensor, optional
actuators : list of Actuator, optional
analysis : AnalysisOptions, optional
design : DesignSpec or None, optional
    The "design" section, if any.
description : str, optional
    Free text.
)doc")
      .def(py::init([](std::string name, Chain chain, std::vector<Sensor> sensors, std::vector<Actuator> actuators,
                       AnalysisOptions analysis, std::optional<DesignSpec> design, std::string description) {
             return ArmSpec{std::move(name), std::move(description),
                            Plant(std::move(chain), std::move(sensors), std::move(actuators), "/"), analysis,
                            std::move(design)};
           }),
           arg("name"), arg("chain"), arg("sensors") = std::vector<Sensor>{}, arg("actuators") = std::vector<Actuator>{},
           arg("analysis") = AnalysisOptions{}, arg("design") = py::none(), arg("description") = "")
      .def_readonly("name", &ArmSpec::name, "the spec's name (the file's stem when absent)")
      .def_readonly("description", &ArmSpec::description, "free text")
      .def_readonly("plant", &ArmSpec::plant, "the Plant: chain, sensors and actuators")
      .def_property_readonly("chain", [](const ArmSpec& s) { return s.plant.chain(); }, "the Chain (plant.chain)")
      .def_property_readonly("sensors", [](const ArmSpec& s) { return s.plant.sensors(); }, "list of Sensor (plant.sensors)")
      .def_property_readonly("actuators", [](const ArmSpec& s) { return s.plant.actuators(); },
                             "list of Actuator (plant.actuators)")
      .def_readonly("analysis", &ArmSpec::analysis, "AnalysisOptions")
      .def_readonly("design", &ArmSpec::design, "DesignSpec, or None without a design section")
      .def("__repr__", [](const ArmSpec& s) {
        return "ArmSpec(name=" + py::repr(py::str(s.name)).cast<std::string>() + ", " + std::to_string(s.plant.chain().size()) +
               " elements, " + std::to_string(s.plant.sensors().size()) + " sensors, " + std::to_string(s.plant.actuators().size()) +
               " actuators" + (s.design ? ", design" : "") + ")";
      });

  m.def("parse_spec", &parse_spec, arg("text"), arg("origin") = "spec", py::call_guard<py::gil_scoped_release>(), R"doc(
Parses a spec from JSON text (the schema of docs/spec_schema.md, as the CLI reads it).

Parameters
----------
text : str
    The JSON document.
origin : str, optional
    Names the source in messages (a file name) and is the default name (its stem).

Returns
-------
ArmSpec

Raises
------
ValueError
    With a JSON pointer to the offending field (``/chain/2/EI: must be positive``), or
    ``<origin>: ...`` for text that is not JSON or not an object.
)doc");
  m.def("load_spec", &load_spec, arg("path"), py::call_guard<py::gil_scoped_release>(), R"doc(
Reads and parses a spec file (``pyflexarm.load_spec`` also accepts ``os.PathLike``).

Parameters
----------
path : str
    The file; "-" reads standard input.

Returns
-------
ArmSpec

Raises
------
ValueError
    For an unreadable path, a directory, a file over 16 MiB (naming the path), or a bad
    document (starting with the JSON pointer, as for `parse_spec`).
)doc");
  m.def("spec_to_json", &spec_to_json, arg("spec"), arg("indent") = 2, R"doc(
The spec as JSON text with every field written out (defaults included);
``parse_spec(spec_to_json(s))`` reproduces s.

Parameters
----------
spec : ArmSpec
indent : int, optional
    Spaces per level (default 2).

Returns
-------
str
)doc");

  py::class_<AnalysisResult>(m, "AnalysisResult", "What `analyze` (``flexarm_design analyze``) computes for a spec.")
      .def_readonly("name", &AnalysisResult::name, "the spec's name")
      .def_readonly("requested", &AnalysisResult::requested, "eigenvalues asked for (the search may return a few more)")
      .def_readonly("roots", &AnalysisResult::roots,
                    "RootSet by |s|; of a conjugate pair the member with Im s > 0 comes first (as the paper's tables)")
      .def_readonly("modes", &AnalysisResult::modes, "list of ModeShape of the first modes (Im s >= 0)")
      .def_readonly("mode_eigenvalue", &AnalysisResult::mode_eigenvalue, "index into roots.roots of each mode")
      .def("__repr__", [](const AnalysisResult& r) {
        return "AnalysisResult(name=" + py::repr(py::str(r.name)).cast<std::string>() + ", " +
               std::to_string(r.roots.roots.size()) + " eigenvalues, " + std::to_string(r.modes.size()) + " modes)";
      });

  m.def(
      "analyze",
      [](const ArmSpec& spec, std::optional<AnalysisOptions> options) {
        py::gil_scoped_release release;
        return analyze(spec.plant.chain(), options.value_or(spec.analysis), spec.name);
      },
      arg("spec"), arg("options") = py::none(), R"doc(
What ``flexarm_design analyze`` computes: eigenvalues (certified) and mode shapes.

Parameters
----------
spec : ArmSpec
options : AnalysisOptions, optional
    Default: the spec's own "analysis" section.

Returns
-------
AnalysisResult
)doc");
  m.def("analysis_report_json", &analysis_report_json, arg("result"), arg("indent") = 2, R"doc(
The analysis report as JSON text, as the CLI writes its body.

Parameters
----------
result : AnalysisResult
indent : int, optional
    Spaces per level (default 2).

Returns
-------
str
    Doubles written as the shortest decimal that reads back to the same double.
)doc");
  m.def(
      "design_report_json",
      [](const DesignResult<double>& result, const std::string& name, const DesignSpec& spec, int indent) {
        DesignRun run{name, spec, result};
        run.summary = summarize_design(result);  // mode_shapes and step_response, as the CLI writes them
        const nlohmann::ordered_json j = run;
        return j.dump(indent) + "\n";
      },
      arg("result"), arg("name"), arg("spec"), arg("indent") = 2, R"doc(
The report of a design run as JSON text: the body that ``flexarm_design design`` writes (it
adds "flexarm_version" and "command"), with the closed loop's ``mode_shapes`` and
``step_response`` (summarize_design).

Parameters
----------
result : DesignResult
name : str
    The spec's name.
spec : DesignSpec
    The specification the status refers to (tolerance, model order, fit).
indent : int, optional
    Spaces per level (default 2).

Returns
-------
str
    Doubles written as the shortest decimal that reads back to the same double.
)doc");
  m.def("natural_frequency", &natural_frequency, arg("s"), R"doc(
Natural frequency ``|s|``.

Parameters
----------
s : complex
    An eigenvalue (1/time).

Returns
-------
float
    (rad/time).
)doc");
  m.def("damping_ratio", &damping_ratio, arg("s"), R"doc(
Damping ratio ``-Re(s) / |s|``.

Parameters
----------
s : complex
    An eigenvalue (1/time).

Returns
-------
float or None
    Dimensionless; None at s = 0 (a rigid-body mode has no damping ratio).
)doc");
}

}  // namespace flexarm::python
