// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of sizing/*.hpp and io/sizing_spec.hpp: the strength-versus-stiffness study
/// of sec. 2 (Fig. 2-1 arm, R_strength, R_stiffness, the speed penalty and the Fig. 2-2 sweep).
/// SI units throughout, as in the C++ headers.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "flexarm/io/sizing_spec.hpp"
#include "flexarm/sizing/sizing.hpp"
#include "flexarm/sizing/study.hpp"

namespace flexarm::python {

namespace {

/// A design step takes ~40 ms (root searches), a sweep seconds: the GIL is released for all.
using ReleaseGil = py::call_guard<py::gil_scoped_release>;

void bind_materials(py::module_& m) {
  using py::arg;
  py::class_<Material>(m, "Material", R"doc(
An isotropic, linearly elastic material (SI units).

Parameters
----------
name : str
    Label in reports.
youngs_modulus : float
    E (Pa).
density : float
    rho (kg/m^3).
allowable_stress : float
    Largest bending (or belt) stress under the bang-bang load (Pa); below E.

Raises
------
ValueError
    For a non-positive or non-finite value, naming the field.
)doc")
      .def(py::init([](std::string name, double youngs_modulus, double density, double allowable_stress) {
             Material mat{std::move(name), youngs_modulus, density, allowable_stress};
             mat.validate("material");
             return mat;
           }),
           arg("name"), arg("youngs_modulus"), arg("density"), arg("allowable_stress"))
      .def_readonly("name", &Material::name, "label in reports")
      .def_readonly("youngs_modulus", &Material::youngs_modulus, "E (Pa)")
      .def_readonly("density", &Material::density, "rho (kg/m^3)")
      .def_readonly("allowable_stress", &Material::allowable_stress, "allowable stress (Pa)")
      .def_property_readonly("specific_stiffness", &Material::specific_stiffness, "E / rho (m^2/s^2)")
      .def("__repr__", [](const Material& mat) {
        return "Material(" + py::repr(py::str(mat.name)).cast<std::string>() + ", youngs_modulus=" +
               repr_double(mat.youngs_modulus) + ", density=" + repr_double(mat.density) +
               ", allowable_stress=" + repr_double(mat.allowable_stress) + ")";
      });

  m.def(
      "material_by_name", [](const std::string& name) { return material_by_name<double>(name, "material"); },
      arg("name"), R"doc(
A built-in material: "steel", "aluminium" (or "aluminum"), "titanium", "magnesium".

Allowable stresses are yield / 2 (docs/sizing.md gives the sources).

Parameters
----------
name : str

Returns
-------
Material

Raises
------
ValueError
    For an unknown name, listing the built-ins.
)doc");
  m.def("builtin_materials", &materials::builtin_names, R"doc(
The names `material_by_name` accepts.

Returns
-------
list of str
)doc");

  py::class_<HollowSection>(m, "HollowSection", R"doc(
A circular tube of outer radius R and inner radius inner_ratio * R (sec. 2.1, design rule 1).

Parameters
----------
outer_radius : float
    R (m).
inner_ratio : float, optional
    r / R in [0, 1) (default 0.9, the paper's).
)doc")
      .def(py::init([](double outer_radius, double inner_ratio) {
             HollowSection s{outer_radius, inner_ratio};
             s.validate("section");
             return s;
           }),
           arg("outer_radius"), arg("inner_ratio") = 0.9)
      .def_readonly("outer_radius", &HollowSection::outer_radius, "R (m)")
      .def_readonly("inner_ratio", &HollowSection::inner_ratio, "r / R (dimensionless)")
      .def_property_readonly("inner_radius", &HollowSection::inner_radius, "r (m)")
      .def_property_readonly("area", &HollowSection::area, "A = pi (R^2 - r^2) (m^2)")
      .def_property_readonly("second_moment", &HollowSection::second_moment, "I = pi (R^4 - r^4) / 4 (m^4)")
      .def_property_readonly("section_modulus", &HollowSection::section_modulus, "Z = I / R (m^3)")
      .def_property_readonly("stress_coefficient", &HollowSection::stress_coefficient,
                             "sigma_max R^3 / M = 4 / (pi (1 - q^4)): 3.70 for q = 0.9 (dimensionless)")
      .def("bending_stress", &HollowSection::bending_stress, arg("moment"), R"doc(
The largest bending stress, sigma_max = M R / I.

Parameters
----------
moment : float
    Bending moment M (N m).

Returns
-------
float
    (Pa).
)doc")
      .def("mass_per_length", &HollowSection::mass_per_length, arg("density"), R"doc(
Mass per unit length rho A.

Parameters
----------
density : float
    rho (kg/m^3).

Returns
-------
float
    (kg/m).
)doc")
      .def("__repr__", [](const HollowSection& s) {
        return "HollowSection(outer_radius=" + repr_double(s.outer_radius) + ", inner_ratio=" + repr_double(s.inner_ratio) + ")";
      });
}

void bind_arm(py::module_& m) {
  using py::arg;
  py::class_<ActuatorInertia>(m, "ActuatorInertia", "The inertias both actuators of Fig. 2-1 move (kg m^2).")
      .def_readonly("elbow", &ActuatorInertia::elbow, "elbow actuator: link 2, payload and belt about the elbow")
      .def_readonly("shoulder", &ActuatorInertia::shoulder, "shoulder actuator: link 2, payload and belt about the base")
      .def_property_readonly("total", &ActuatorInertia::total, "elbow + shoulder")
      .def("__repr__", [](const ActuatorInertia& j) {
        return "ActuatorInertia(elbow=" + repr_double(j.elbow) + ", shoulder=" + repr_double(j.shoulder) + ")";
      });

  py::class_<Arm>(m, "Arm", R"doc(
The arm of Fig. 2-1 without its sizes: a rigid link 1 and a flexible tube link 2 of length L
each, a belt drive of `drive_spans` members to an elbow pulley of radius R, a tip payload.

Parameters
----------
length : float
    L of each link (m).
payload_mass : float
    End effector + payload at the tip (kg).
link_material : Material, optional
    Link 2 (default steel).
drive_material : Material, optional
    The belt (default: the link's material).
payload_inertia : float, optional
    The payload's rotary inertia about the tip (kg m^2; default 0, a point mass).
inner_ratio : float, optional
    r / R of link 2 (default 0.9).
drive_spans : int, optional
    Members of the drive loaded in tension and compression (default 2, a belt).
)doc")
      .def(py::init([](double length, double payload_mass, std::optional<Material> link_material,
                       std::optional<Material> drive_material, double payload_inertia, double inner_ratio,
                       int drive_spans) {
             Arm arm;
             arm.length = length;
             arm.payload_mass = payload_mass;
             arm.payload_inertia = payload_inertia;
             arm.inner_ratio = inner_ratio;
             arm.link_material = link_material ? *link_material : materials::steel();
             arm.drive_material = drive_material ? *drive_material : arm.link_material;
             arm.drive_spans = drive_spans;
             arm.validate("arm");
             return arm;
           }),
           arg("length"), arg("payload_mass"), arg("link_material") = py::none(), arg("drive_material") = py::none(),
           arg("payload_inertia") = 0.0, arg("inner_ratio") = 0.9, arg("drive_spans") = 2)
      .def_readonly("length", &Arm::length, "L of each link (m)")
      .def_readonly("payload_mass", &Arm::payload_mass, "tip payload (kg)")
      .def_readonly("payload_inertia", &Arm::payload_inertia, "payload rotary inertia about the tip (kg m^2)")
      .def_readonly("inner_ratio", &Arm::inner_ratio, "r / R of link 2")
      .def_readonly("link_material", &Arm::link_material, "Material of link 2")
      .def_readonly("drive_material", &Arm::drive_material, "Material of the drive")
      .def_readonly("drive_spans", &Arm::drive_spans, "members of the drive")
      .def("section", &Arm::section, arg("R"), R"doc(
Link 2's cross-section for outer radius R.

Parameters
----------
R : float
    Outer radius (m).

Returns
-------
HollowSection
)doc")
      .def("link_beam", &Arm::link_beam, arg("R"), R"doc(
Link 2 as an exact Bernoulli-Euler beam: EI = E pi (R^4 - r^4) / 4, mu = rho A.

Parameters
----------
R : float
    Outer radius (m).

Returns
-------
Beam
)doc")
      .def("joint_inertia", &Arm::joint_inertia, arg("R"), R"doc(
J of sec. 2.3: link 2 and payload about the elbow, mu L^3 / 3 + m L^2 + J_payload.

Parameters
----------
R : float
    Outer radius (m).

Returns
-------
float
    (kg m^2).
)doc")
      .def("drive_stiffness", &Arm::drive_stiffness, arg("area"), arg("R"), R"doc(
Joint stiffness of the drive, k = drive_spans E area R^2 / L.

Parameters
----------
area : float
    Cross-section of each drive member (m^2).
R : float
    Pulley radius = link outer radius (m).

Returns
-------
float
    (N m/rad).
)doc")
      .def("actuator_inertia", &Arm::actuator_inertia, arg("R"), arg("area"), R"doc(
The inertias both actuators move, arm straight.

Parameters
----------
R : float
    Outer radius (m).
area : float
    Cross-section of each drive member (m^2).

Returns
-------
ActuatorInertia
)doc")
      .def("clamped_chain", &Arm::clamped_chain, arg("R"), arg("area"), R"doc(
The clamped-actuator chain of sec. 2.2.2: clamped base, the drive's spring and belt inertia,
link 2, the payload, free tip.

Parameters
----------
R : float
    Outer radius (m).
area : float
    Cross-section of each drive member (m^2).

Returns
-------
Chain
)doc")
      .def("rigid_drive_chain", &Arm::rigid_drive_chain, arg("R"), R"doc(
The limit of an infinitely stiff drive: link 2 clamped at the elbow, with the payload.

Parameters
----------
R : float
    Outer radius (m).

Returns
-------
Chain
)doc")
      .def("__repr__", [](const Arm& a) {
        return "Arm(length=" + repr_double(a.length) + ", payload_mass=" + repr_double(a.payload_mass) +
               ", link_material=" + py::repr(py::str(a.link_material.name)).cast<std::string>() + ")";
      });
}

void bind_problem(py::module_& m) {
  using py::arg;
  py::class_<SizingProblem>(m, "SizingProblem", R"doc(
What a sizing is asked to achieve: a bang-bang move of `angle` in `time` (sec. 2.3) and a
clamped-actuator natural frequency of alpha x servo_bandwidth (sec. 2.2.2).

Parameters
----------
arm : Arm
servo_bandwidth : float
    Desired closed-loop bandwidth (rad/s).
angle : float, optional
    theta (rad; default pi).
time : float, optional
    T (s; default 1).
alpha : float, optional
    Clamped frequency / bandwidth (default 3, for position + velocity feedback).
shoulder_weight : float, optional
    Weight of the shoulder actuator's inertia in what the material split minimises (default 1:
    the total inertia of both motors).
)doc")
      .def(py::init([](Arm arm, double servo_bandwidth, double angle, double time, double alpha, double shoulder_weight) {
             SizingProblem p;
             p.arm = std::move(arm);
             p.servo_bandwidth = servo_bandwidth;
             p.angle = angle;
             p.time = time;
             p.alpha = alpha;
             p.shoulder_weight = shoulder_weight;
             p.validate("problem");
             return p;
           }),
           arg("arm"), arg("servo_bandwidth"), arg("angle") = SizingProblem{}.angle, arg("time") = SizingProblem{}.time,
           arg("alpha") = SizingProblem{}.alpha, arg("shoulder_weight") = SizingProblem{}.shoulder_weight)
      .def_readonly("arm", &SizingProblem::arm, "the Arm")
      .def_readonly("servo_bandwidth", &SizingProblem::servo_bandwidth, "desired bandwidth (rad/s)")
      .def_readonly("angle", &SizingProblem::angle, "theta (rad)")
      .def_readonly("time", &SizingProblem::time, "T (s)")
      .def_readonly("alpha", &SizingProblem::alpha, "clamped frequency / bandwidth")
      .def_readonly("shoulder_weight", &SizingProblem::shoulder_weight, "weight of the shoulder inertia")
      .def_property_readonly("theta_over_T2", &SizingProblem::theta_over_T2, "theta / T^2 (rad/s^2)")
      .def_property_readonly("required_clamped_frequency", &SizingProblem::required_clamped_frequency,
                             "alpha x servo_bandwidth (rad/s)")
      .def("__repr__", [](const SizingProblem& p) {
        return "SizingProblem(length=" + repr_double(p.arm.length) + ", payload_mass=" + repr_double(p.arm.payload_mass) +
               ", servo_bandwidth=" + repr_double(p.servo_bandwidth) + ")";
      });

  py::class_<SizingOptions>(m, "SizingOptions", R"doc(
Tolerances and search limits of the sizing (the defaults are justified in sizing/sizing.hpp).

Parameters
----------
radius_tolerance : float, optional
    Relative tolerance on R_strength and R_min (default 1e-10).
optimum_tolerance : float, optional
    Relative tolerance on R at the least-inertia optimum (default 1e-7; the objective is flat
    there, so this is ~1e-14 in inertia).
frequency_tolerance : float, optional
    Relative mismatch of a verified design's first eigenvalue (default 1e-8).
max_iterations : int, optional
    Per one-dimensional solve (default 300).
)doc")
      .def(py::init([](double radius_tolerance, double optimum_tolerance, double frequency_tolerance, int max_iterations) {
             SizingOptions o;
             check_positive(radius_tolerance, "radius_tolerance");
             check_positive(optimum_tolerance, "optimum_tolerance");
             check_positive(frequency_tolerance, "frequency_tolerance");
             FLEXARM_CHECK(max_iterations >= 1, "max_iterations", "must be at least 1");
             o.radius_tolerance = radius_tolerance;
             o.optimum_tolerance = optimum_tolerance;
             o.frequency_tolerance = frequency_tolerance;
             o.max_iterations = max_iterations;
             return o;
           }),
           arg("radius_tolerance") = SizingOptions{}.radius_tolerance,
           arg("optimum_tolerance") = SizingOptions{}.optimum_tolerance,
           arg("frequency_tolerance") = SizingOptions{}.frequency_tolerance,
           arg("max_iterations") = SizingOptions{}.max_iterations)
      .def_readonly("radius_tolerance", &SizingOptions::radius_tolerance, "relative, on R")
      .def_readonly("optimum_tolerance", &SizingOptions::optimum_tolerance, "relative, on R at the optimum")
      .def_readonly("frequency_tolerance", &SizingOptions::frequency_tolerance, "relative, on omega_1")
      .def_readonly("max_iterations", &SizingOptions::max_iterations, "per one-dimensional solve");
}

void bind_results(py::module_& m) {
  py::class_<NaturalFrequency>(m, "NaturalFrequency", "The first eigenvalue of a chain by the exact model.")
      .def_readonly("value", &NaturalFrequency::value, "|s_1| (rad/s)")
      .def_readonly("root", &NaturalFrequency::root, "s_1, upper half plane (1/s)")
      .def_readonly("certified", &NaturalFrequency::certified, "the argument principle confirmed the root count")
      .def_readonly("status", &NaturalFrequency::status, "Status of the search")
      .def_readonly("message", &NaturalFrequency::message, "what the search reported")
      .def("__repr__", [](const NaturalFrequency& f) {
        return "NaturalFrequency(value=" + repr_double(f.value) + ", certified=" + (f.certified ? "True" : "False") + ")";
      });

  py::class_<StrengthDesign>(m, "StrengthDesign", "The strength-limited design (sec. 2.2.1).")
      .def_readonly("radius", &StrengthDesign::radius, "R_strength (m)")
      .def_readonly("link_mass", &StrengthDesign::link_mass, "link 2 (kg)")
      .def_readonly("joint_inertia", &StrengthDesign::joint_inertia, "J about the elbow (kg m^2)")
      .def_readonly("torque", &StrengthDesign::torque, "M = 4 J theta / T^2 (N m): the actuator is sized to this")
      .def_readonly("stress", &StrengthDesign::stress, "root bending stress (Pa), = the allowable")
      .def_readonly("drive_area", &StrengthDesign::drive_area, "per member, sized for the torque (m^2)")
      .def_readonly("drive_mass", &StrengthDesign::drive_mass, "(kg)")
      .def_readonly("clamped_frequency", &StrengthDesign::clamped_frequency, "NaturalFrequency with that drive")
      .def_readonly("rigid_drive_frequency", &StrengthDesign::rigid_drive_frequency,
                    "NaturalFrequency with a rigid drive (an upper bound)")
      .def_readonly("iterations", &StrengthDesign::iterations, "Newton steps on the cubic")
      .def_readonly("status", &StrengthDesign::status, "Status")
      .def("__repr__", [](const StrengthDesign& d) { return "StrengthDesign(radius=" + repr_double(d.radius) + ")"; });

  py::class_<StiffnessDesign>(m, "StiffnessDesign", "The stiffness-limited design of least actuator inertia (sec. 2.2.2).")
      .def_readonly("radius", &StiffnessDesign::radius, "R_stiffness (m)")
      .def_readonly("min_radius", &StiffnessDesign::min_radius, "R_min: reaches the frequency with a rigid drive (m)")
      .def_readonly("link_mass", &StiffnessDesign::link_mass, "(kg)")
      .def_readonly("drive_stiffness", &StiffnessDesign::drive_stiffness, "k (N m/rad)")
      .def_readonly("drive_area", &StiffnessDesign::drive_area, "per member (m^2)")
      .def_readonly("drive_mass", &StiffnessDesign::drive_mass, "(kg)")
      .def_readonly("drive_stress", &StiffnessDesign::drive_stress, "tight-span stress under the actuator torque (Pa)")
      .def_readonly("drive_strength_governs", &StiffnessDesign::drive_strength_governs,
                    "the drive is sized by its stress, not by stiffness")
      .def_readonly("inertia", &StiffnessDesign::inertia, "ActuatorInertia of both actuators")
      .def_readonly("objective", &StiffnessDesign::objective, "what the split minimised (kg m^2)")
      .def_readonly("joint_inertia", &StiffnessDesign::joint_inertia, "J about the elbow (kg m^2)")
      .def_readonly("clamped_frequency", &StiffnessDesign::clamped_frequency, "NaturalFrequency: the verification")
      .def_readonly("frequency_error", &StiffnessDesign::frequency_error, "|omega_1 - required| / required")
      .def_readonly("evaluations", &StiffnessDesign::evaluations, "characteristic-function solves")
      .def_readonly("status", &StiffnessDesign::status, "Status")
      .def_readonly("message", &StiffnessDesign::message, "how the optimisation ended")
      .def("__repr__", [](const StiffnessDesign& d) { return "StiffnessDesign(radius=" + repr_double(d.radius) + ")"; });

  py::class_<SizingResult>(m, "SizingResult", R"doc(
Both designs and the speed penalty of sec. 2.3 (`size_arm`).

The actuator is sized for the strength-limited arm; the same torque moves the
stiffness-limited arm at theta / T^2 = M / 4J(R_stiffness).
)doc")
      .def_readonly("strength", &SizingResult::strength, "StrengthDesign")
      .def_readonly("stiffness", &SizingResult::stiffness, "StiffnessDesign")
      .def_readonly("required_frequency", &SizingResult::required_frequency, "alpha x bandwidth (rad/s)")
      .def_readonly("torque", &SizingResult::torque, "actuator torque (N m)")
      .def_readonly("theta_over_T2_strength", &SizingResult::theta_over_T2_strength, "the target (rad/s^2)")
      .def_readonly("theta_over_T2_stiffness", &SizingResult::theta_over_T2_stiffness, "with the same torque (rad/s^2)")
      .def_readonly("speed_ratio", &SizingResult::speed_ratio, "stiffness / strength theta / T^2 (dimensionless)")
      .def_readonly("angle_strength", &SizingResult::angle_strength, "angle moved in T, strength-limited (rad)")
      .def_readonly("angle_stiffness", &SizingResult::angle_stiffness, "angle moved in T, stiffness-limited (rad)")
      .def_readonly("stiffness_governs", &SizingResult::stiffness_governs, "R_stiffness > R_strength")
      .def_readonly("status", &SizingResult::status, "Status")
      .def_readonly("message", &SizingResult::message, "how the sizing ended")
      .def("__repr__", [](const SizingResult& r) {
        return "SizingResult(R_strength=" + repr_double(r.strength.radius) + ", R_stiffness=" +
               repr_double(r.stiffness.radius) + ", speed_ratio=" + repr_double(r.speed_ratio) + ")";
      });

  py::class_<SweepPoint>(m, "SweepPoint", "One (material, length, payload) point of the Fig. 2-2 sweep.")
      .def_readonly("material", &SweepPoint::material, "the link material's name")
      .def_readonly("length", &SweepPoint::length, "L (m)")
      .def_readonly("payload_mass", &SweepPoint::payload_mass, "(kg)")
      .def_readonly("result", &SweepPoint::result, "SizingResult")
      .def("__repr__", [](const SweepPoint& p) {
        return "SweepPoint(" + py::repr(py::str(p.material)).cast<std::string>() + ", length=" + repr_double(p.length) +
               ", payload_mass=" + repr_double(p.payload_mass) + ", speed_ratio=" + repr_double(p.result.speed_ratio) + ")";
      });
}

void bind_functions(py::module_& m) {
  using py::arg;
  m.def("size_arm", &size_arm<double>, arg("problem"), arg("options") = SizingOptions{}, ReleaseGil(), R"doc(
Both designs and the speed penalty (sec. 2.3).

Parameters
----------
problem : SizingProblem
options : SizingOptions, optional

Returns
-------
SizingResult
    ``status`` is ``Status.converged`` when both designs converged and were verified.
)doc");
  m.def("sizing_sweep", &sizing_sweep<double>, arg("problem"), arg("lengths"), arg("payload_masses"),
        arg("options") = SizingOptions{}, ReleaseGil(), R"doc(
Fig. 2-2: `size_arm` over every (length, payload) pair, lengths outer, payloads inner.

Parameters
----------
problem : SizingProblem
    Everything but the arm's length and payload mass.
lengths : sequence of float
    (m).
payload_masses : sequence of float
    (kg).
options : SizingOptions, optional

Returns
-------
list of SweepPoint
)doc");
  m.def("strength_design", &strength_design<double>, arg("problem"), arg("options") = SizingOptions{}, ReleaseGil(), R"doc(
R_strength (sec. 2.2.1): the smallest R whose root stress under the bang-bang torque is the
allowable stress.

Parameters
----------
problem : SizingProblem
options : SizingOptions, optional

Returns
-------
StrengthDesign
)doc");
  m.def("stiffness_design", &stiffness_design<double>, arg("problem"), arg("torque"), arg("options") = SizingOptions{},
        ReleaseGil(), R"doc(
R_stiffness (sec. 2.2.2): the radius and drive of least actuator inertia whose clamped
frequency reaches alpha x bandwidth, the drive also carrying `torque`.

Parameters
----------
problem : SizingProblem
torque : float
    The actuator torque the drive must carry (N m).
options : SizingOptions, optional

Returns
-------
StiffnessDesign
)doc");
  m.def("clamped_frequency", &clamped_frequency<double>, arg("chain"), arg("options") = SizingOptions{}, ReleaseGil(),
        R"doc(
The natural frequency |s_1| of a chain's first eigenvalue, from the exact model.

Parameters
----------
chain : Chain
options : SizingOptions, optional
    Its root-search options are used.

Returns
-------
NaturalFrequency
)doc");
  m.def("bang_bang_theta_over_T2", &bang_bang_theta_over_T2<double>, arg("torque"), arg("inertia"), R"doc(
theta / T^2 = M / 4J: torque M for T/2, then -M for T/2, on a rigid inertia J (sec. 2.3).

Parameters
----------
torque : float
    M (N m).
inertia : float
    J (kg m^2).

Returns
-------
float
    (rad/s^2).
)doc");
}

void bind_sizing_io(py::module_& m) {
  using py::arg;
  py::class_<SizingSweepSpec>(m, "SizingSweepSpec", "The \"sweep\" section of a sizing spec (Fig. 2-2).")
      .def_readonly("lengths", &SizingSweepSpec::lengths, "list of L (m)")
      .def_readonly("payload_masses", &SizingSweepSpec::payload_masses, "list of payloads (kg)")
      .def_readonly("materials", &SizingSweepSpec::materials, "list of Material, one family of curves each");

  py::class_<SizingSpec>(m, "SizingSpec", "A parsed, validated sizing spec (docs/sizing.md).")
      .def_readonly("name", &SizingSpec::name, "the spec's name (the file's stem when absent)")
      .def_readonly("description", &SizingSpec::description, "free text")
      .def_readonly("problem", &SizingSpec::problem, "SizingProblem of the headline design")
      .def_readonly("drive_follows_link", &SizingSpec::drive_follows_link,
                    "a sweep material replaces the drive's too (no drive material given)")
      .def_readonly("sweep", &SizingSpec::sweep, "SizingSweepSpec, or None")
      .def_readonly("notes", &SizingSpec::notes, "list of (key, text): the spec's justification of its numbers")
      .def("__repr__", [](const SizingSpec& s) {
        return "SizingSpec(name=" + py::repr(py::str(s.name)).cast<std::string>() + (s.sweep ? ", sweep" : "") + ")";
      });

  m.def("parse_sizing_spec", &parse_sizing_spec, arg("text"), arg("origin") = "spec", ReleaseGil(), R"doc(
Parses a sizing spec from JSON text (docs/sizing.md), as ``flexarm_design sizing`` reads it.

Parameters
----------
text : str
    The JSON document.
origin : str, optional
    Names the source in messages and is the default name.

Returns
-------
SizingSpec

Raises
------
ValueError
    Starting with the JSON pointer of the offending field (``/arm/length: must be positive``).
)doc");
  m.def("load_sizing_spec", &load_sizing_spec, arg("path"), ReleaseGil(), R"doc(
Reads and parses a sizing spec file (``pyflexarm.load_sizing_spec`` also accepts ``os.PathLike``).

Parameters
----------
path : str
    The file; "-" reads standard input.

Returns
-------
SizingSpec

Raises
------
ValueError
    For an unreadable path or a bad document, naming the path or the field.
)doc");
  m.def("sweep_problem", static_cast<SizingProblem (*)(const SizingSpec&, const Material&, double, double)>(&sweep_problem),
        arg("spec"), arg("material"), arg("length"), arg("payload_mass"), R"doc(
The problem of one sweep point: the spec's problem with this material, length and payload.

Parameters
----------
spec : SizingSpec
material : Material
length : float
    (m).
payload_mass : float
    (kg).

Returns
-------
SizingProblem
)doc");

  py::class_<SizingStudy>(m, "SizingStudy", "Everything ``flexarm_design sizing`` computes: the design and the sweep.")
      .def_readonly("spec", &SizingStudy::spec, "the SizingSpec")
      .def_readonly("design", &SizingStudy::design, "SizingResult of the headline design")
      .def_readonly("sweep", &SizingStudy::sweep,
                    "for each sweep material, its list of SweepPoint (lengths outer, payloads inner)")
      .def("ok", &SizingStudy::ok, R"doc(
Whether every design converged and was verified by the root search.

Returns
-------
bool
)doc")
      .def("__repr__", [](const SizingStudy& s) {
        std::size_t points = 0;
        for (const auto& family : s.sweep) points += family.size();
        return "SizingStudy(name=" + py::repr(py::str(s.spec.name)).cast<std::string>() + ", " +
               std::to_string(points) + " sweep points, ok=" + (s.ok() ? "True" : "False") + ")";
      });

  m.def(
      "run_sizing_study",
      [](const SizingSpec& spec, const SizingOptions& options) {
        return SizingStudy{sizing_study(spec.problem, spec.sweep, spec.drive_follows_link, options), spec};
      },
      arg("spec"), arg("options") = SizingOptions{}, ReleaseGil(), R"doc(
The headline design and the sweep of a sizing spec, as ``flexarm_design sizing``.

Parameters
----------
spec : SizingSpec
options : SizingOptions, optional

Returns
-------
SizingStudy
)doc");
  m.def("sizing_report_json", &sizing_report_json, arg("study"), arg("indent") = 2, R"doc(
The sizing report as JSON text, the body ``flexarm_design sizing`` writes.

Parameters
----------
study : SizingStudy
indent : int, optional
    Spaces per level (default 2).

Returns
-------
str
    Doubles as the shortest decimal that reads back to the same double; non-finite as null.
)doc");
  m.def("sizing_sweep_csv", &sizing_sweep_csv, arg("study"), R"doc(
The sweep as CSV, one row per (material, length, payload), header first (docs/sizing.md).

Parameters
----------
study : SizingStudy

Returns
-------
str
)doc");
}

}  // namespace

void bind_sizing(py::module_& m) {
  bind_materials(m);
  bind_arm(m);
  bind_problem(m);
  bind_results(m);
  bind_functions(m);
  bind_sizing_io(m);
}

}  // namespace flexarm::python
