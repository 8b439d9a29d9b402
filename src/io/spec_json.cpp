// SPDX-License-Identifier: MIT
/// \file
/// \brief JSON spec parsing and writing: strict schema checks with JSON-pointer messages.
#include "flexarm/io/spec.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "json_reader.hpp"
#include "json_values.hpp"
#include "response_parts.hpp"

namespace flexarm {
namespace {

using nlohmann::json;
using namespace io_detail;  // the strict reader: fail, child, Object, as_number, ...

/// The "type" of an element, sensor or actuator object, checked before its other fields so
/// that the allowed set can depend on it.
std::string type_field(const json& j, const std::string& pointer) {
  if (!j.is_object()) fail(pointer, "expected an object, got " + type_of(j));
  const auto it = j.find("type");
  if (it == j.end()) fail(child(pointer, "type"), "missing field");
  return as_string(*it, child(pointer, "type"));
}

// ---------------------------------------------------------------------------------------------
// The schema.

Element parse_element(const json& j, const std::string& p) {
  const std::string type = type_field(j, p);
  if (type == "beam") {
    const Object o(j, p, {"type", "length", "EI", "mu", "damping_time"});
    Beam b{o.number("length"), o.number("EI"), o.number("mu")};
    b.damping_time = o.number_or("damping_time", b.damping_time);
    return b;
  }
  if (type == "joint") {
    const Object o(j, p, {"type", "stiffness", "damping", "position_gain", "velocity_gain", "actuated"});
    RotaryJoint r;
    r.stiffness = o.number_or("stiffness", r.stiffness);
    r.damping = o.number_or("damping", r.damping);
    r.position_gain = o.number_or("position_gain", r.position_gain);
    r.velocity_gain = o.number_or("velocity_gain", r.velocity_gain);
    r.actuated = o.boolean_or("actuated", r.actuated);
    return r;
  }
  if (type == "mass") {
    const Object o(j, p, {"type", "mass", "inertia"});
    PointMass m;
    m.mass = o.number_or("mass", m.mass);
    m.inertia = o.number_or("inertia", m.inertia);
    return m;
  }
  if (type == "spring") {
    const Object o(j, p, {"type", "stiffness", "damping"});
    TranslationalSpring s;
    s.stiffness = o.number_or("stiffness", s.stiffness);
    s.damping = o.number_or("damping", s.damping);
    return s;
  }
  if (type == "link") {
    const Object o(j, p, {"type", "length"});
    RigidLink l;
    l.length = o.number("length");  // required: the default 0 is not a valid link
    return l;
  }
  if (type == "rigid_body") {
    const Object o(j, p, {"type", "mass", "inertia", "length", "center_offset"});
    RigidBody b;
    b.mass = o.number_or("mass", b.mass);
    b.inertia = o.number_or("inertia", b.inertia);
    b.length = o.number_or("length", b.length);
    b.center_offset = o.number_or("center_offset", b.center_offset);
    return b;
  }
  fail(child(p, "type"), "unknown element type \"" + printable(type) +
                             "\" (expected beam, joint, mass, spring, link or rigid_body)");
}

std::size_t element_index(const Object& o) {
  return static_cast<std::size_t>(
      as_integer(o.require("element"), o.at("element"), 0, std::numeric_limits<int>::max()));
}

Sensor parse_sensor(const json& j, const std::string& p) {
  const std::string type = type_field(j, p);
  Sensor s;
  if (type == "joint_angle" || type == "joint_rate") {
    const Object o(j, p, {"type", "element", "name"});
    s.kind = type == "joint_angle" ? SensorKind::joint_angle : SensorKind::joint_rate;
    s.element = element_index(o);
    s.name = o.string_or("name", "");
  } else {
    // the point sensors, by their names (ports.hpp's to_string)
    static constexpr SensorKind point_kinds[] = {SensorKind::deflection,      SensorKind::slope,  SensorKind::deflection_rate,
                                                 SensorKind::slope_rate,      SensorKind::moment, SensorKind::shear};
    const SensorKind* kind = std::find_if(std::begin(point_kinds), std::end(point_kinds),
                                          [&](SensorKind k) { return type == to_string(k); });
    if (kind == std::end(point_kinds))
      fail(child(p, "type"), "unknown sensor type \"" + printable(type) +
                                 "\" (expected joint_angle, joint_rate, deflection, slope, deflection_rate, slope_rate, moment or shear)");
    const Object o(j, p, {"type", "element", "position", "name"});
    s.kind = *kind;
    s.element = element_index(o);
    s.position = o.number_or("position", 0.0);
    s.name = o.string_or("name", "");
  }
  return s;
}

Actuator parse_actuator(const json& j, const std::string& p) {
  const std::string type = type_field(j, p);
  Actuator a;
  if (type == "joint_torque") {
    const Object o(j, p, {"type", "element", "name"});
    a.kind = ActuatorKind::joint_torque;
    a.element = element_index(o);
    a.name = o.string_or("name", "");
  } else if (type == "point_force") {
    const Object o(j, p, {"type", "element", "position", "name"});
    a.kind = ActuatorKind::point_force;
    a.element = element_index(o);
    a.position = o.number_or("position", 0.0);
    a.name = o.string_or("name", "");
  } else {
    fail(child(p, "type"), "unknown actuator type \"" + printable(type) + "\" (expected joint_torque or point_force)");
  }
  return a;
}

complex parse_complex(const json& j, const std::string& p) {
  if (!j.is_array()) fail(p, "expected a complex number [re, im], " + got(j));
  if (j.size() != 2)
    fail(p, "expected a complex number [re, im], got an array of " + std::to_string(j.size()));
  return {as_number(j[0], child(p, std::size_t(0))), as_number(j[1], child(p, std::size_t(1)))};
}

/// [re, im] with the shortest decimals that read back exactly (0.35, not 0.34999999999999998).
std::string format_complex(const complex& z) { return json::array({z.real(), z.imag()}).dump(-1, ' ', true); }

/// A list of poles in the open left half plane, each complex one standing for its conjugate too,
/// model_order of them in all: the design's targets and observer targets (`noun`).
std::vector<complex> parse_poles(const json& j, const std::string& path, int model_order, const std::string& noun) {
  const json& list = as_array(j, path);
  if (list.empty()) fail(path, "needs at least one " + noun);
  std::vector<complex> out;
  int poles = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string ip = child(path, i);
    const complex t = parse_complex(list[i], ip);
    if (t == complex(0)) fail(ip, "a " + noun + " at the origin is not allowed (" + noun + "s must have Re s < 0)");
    if (t.real() >= 0)
      fail(ip, noun + " " + format_complex(t) + " is in the closed right half plane (" + noun + "s must have Re s < 0)");
    for (std::size_t k = 0; k < out.size(); ++k)
      if (out[k] == t || out[k] == std::conj(t))
        fail(ip, "repeats " + noun + " " + std::to_string(k) +
                     (t.imag() != 0 ? " (a complex " + noun + " already stands for its conjugate)" : ""));
    out.push_back(t);
    poles += t.imag() != 0 ? 2 : 1;
  }
  if (poles != model_order)
    fail(path, "the " + noun + "s stand for " + std::to_string(poles) + " poles (a complex " + noun +
                   " counts with its conjugate) but model_order is " + std::to_string(model_order));
  return out;
}

DesignSpec parse_design(const json& j, const std::string& p) {
  const Object o(j, p,
                 {"targets", "model_order", "tolerance", "max_iterations", "check_modes", "light_damping", "fit", "method",
                  "stability_margin", "max_fit_residual", "feedback", "observer_targets"});
  DesignSpec d;
  d.model_order = o.integer_or("model_order", d.model_order, 1, SpecLimits::max_model_order);
  d.targets = parse_poles(o.require("targets"), o.at("targets"), d.model_order, "target");
  const std::string feedback = o.string_or("feedback", to_string(d.feedback));
  if (feedback == "observer") d.feedback = FeedbackStructure::observer;
  else if (feedback != "static")
    fail(o.at("feedback"), "unknown feedback \"" + printable(feedback) + "\" (expected static or observer)");
  if (const json* ot = o.find("observer_targets")) {
    if (d.feedback != FeedbackStructure::observer)
      fail(o.at("observer_targets"), "observer targets need \"feedback\": \"observer\"");
    d.observer_targets = parse_poles(*ot, o.at("observer_targets"), d.model_order, "observer target");
  } else if (d.feedback == FeedbackStructure::observer) {
    fail(o.at("observer_targets"), "is required with \"feedback\": \"observer\" (the observer's poles, model_order of them)");
  }

  d.tolerance = o.number_or("tolerance", d.tolerance);
  check_positive(d.tolerance, o.at("tolerance"));
  d.max_iterations = o.integer_or("max_iterations", d.max_iterations, 1, SpecLimits::max_iterations);
  d.check_modes = o.integer_or("check_modes", d.check_modes, 0, SpecLimits::max_check_modes);
  d.light_damping = o.number_or("light_damping", d.light_damping);
  check_nonnegative(d.light_damping, o.at("light_damping"));
  FLEXARM_CHECK(d.light_damping <= 1, o.at("light_damping"), "must be a damping ratio in [0, 1]");
  const std::string method = o.string_or("method", to_string(d.method));
  if (method == "exact") d.method = DesignMethod::exact;
  else if (method != "loop") fail(o.at("method"), "unknown method \"" + printable(method) + "\" (expected loop or exact)");
  d.stability_margin = o.number_or("stability_margin", d.stability_margin);
  check_nonnegative(d.stability_margin, o.at("stability_margin"));
  FLEXARM_CHECK(d.stability_margin < 1, o.at("stability_margin"), "must be below 1 (a fraction of |s|)");
  d.max_fit_residual = o.number_or("max_fit_residual", d.max_fit_residual);
  check_positive(d.max_fit_residual, o.at("max_fit_residual"));
  if (const json* f = o.find("fit")) {
    const Object fo(*f, o.at("fit"), {"points_per_eigenvalue", "offset", "method"});
    d.fit.points_per_eigenvalue =
        fo.integer_or("points_per_eigenvalue", d.fit.points_per_eigenvalue, 1, SpecLimits::max_fit_points);
    d.fit.offset = fo.number_or("offset", d.fit.offset);
    check_positive(d.fit.offset, fo.at("offset"));
    FLEXARM_CHECK(d.fit.offset < 1, fo.at("offset"), "must be less than 1 (a fraction of |lambda|)");
    const std::string fit_method = fo.string_or("method", to_string(d.fit.method));
    if (fit_method == "residue") d.fit.method = FitMethod::residue;
    else if (fit_method != "svd")
      fail(fo.at("method"), "unknown method \"" + printable(fit_method) + "\" (expected svd or residue)");
  }
  return d;
}

AnalysisOptions parse_analysis(const json& j, const std::string& p) {
  const Object o(j, p, {"eigenvalues", "mode_shapes", "points_per_element"});
  AnalysisOptions a;
  a.eigenvalues = o.integer_or("eigenvalues", a.eigenvalues, 1, SpecLimits::max_eigenvalues);
  a.mode_shapes = o.integer_or("mode_shapes", a.mode_shapes, 0, SpecLimits::max_mode_shapes);
  a.points_per_element = o.integer_or("points_per_element", a.points_per_element,
                                      SpecLimits::min_points_per_element, SpecLimits::max_points_per_element);
  return a;
}

std::string stem_of(const std::string& origin) {
  const std::string s = std::filesystem::path(origin).stem().string();
  return s.empty() ? origin : s;
}

ArmSpec parse_root(const json& root, const std::string& origin) {
  if (!root.is_object()) fail(origin, "expected a JSON object at the top level, got " + type_of(root));
  const Object o(root, "", {"name", "chain", "boundary", "sensors", "actuators", "analysis", "design", "robustness",
                                "response", "simulate"});

  const std::string name = o.string_or("name", stem_of(origin));
  const std::string description = o.string_or("description", "");

  const json& jc = as_array(o.require("chain"), "/chain");
  std::vector<Element> elements;
  if (jc.empty()) fail("/chain", "a chain needs at least one element");
  for (std::size_t i = 0; i < jc.size(); ++i) {
    // validated here too (Chain repeats it) so that errors come in document order
    elements.push_back(parse_element(jc[i], child("/chain", i)));
    validate(elements.back(), child("/chain", i));
  }

  const Object bo(o.require("boundary"), "/boundary", {"left", "right"});
  const Boundary left = boundary_from_string(bo.string("left"), "/boundary/left");
  const Boundary right = boundary_from_string(bo.string("right"), "/boundary/right");

  Chain chain(std::move(elements), left, right, "/chain");  // validates: "/chain/2/EI: must be positive"

  std::vector<Sensor> sensors;
  if (const json* js = o.find("sensors")) {
    as_array(*js, "/sensors");
    for (std::size_t i = 0; i < js->size(); ++i) {
      const std::string sp = child("/sensors", i);
      sensors.push_back(parse_sensor((*js)[i], sp));
      validate(sensors.back(), chain, sp);
    }
  }
  std::vector<Actuator> actuators;
  if (const json* ja = o.find("actuators")) {
    as_array(*ja, "/actuators");
    for (std::size_t i = 0; i < ja->size(); ++i) {
      const std::string ap = child("/actuators", i);
      actuators.push_back(parse_actuator((*ja)[i], ap));
      validate(actuators.back(), chain, ap);
    }
  }

  AnalysisOptions analysis;
  if (const json* ja = o.find("analysis")) analysis = parse_analysis(*ja, "/analysis");

  std::optional<DesignSpec> design;
  if (const json* jd = o.find("design")) {
    design = parse_design(*jd, "/design");
    // the model-update loop feeds back measured outputs to actuators (sec. 4.2)
    if (actuators.empty()) fail("/actuators", "a spec with a design section needs at least one actuator");
    if (sensors.empty()) fail("/sensors", "a spec with a design section needs at least one sensor");
  }
  // the ports were checked in document order above; the plant holds them with the chain
  ArmSpec spec{name, description, Plant(std::move(chain), std::move(sensors), std::move(actuators), "/"), analysis,
               std::move(design)};
  // the objects of `flexarm_design response` and `simulate` are checked with the rest of the spec
  // (response_json.cpp) and kept out of ArmSpec, as "robustness" is
  if (const json* jr = o.find("response")) parse_response(*jr, "/response", spec);
  if (const json* js = o.find("simulate")) parse_simulate(*js, "/simulate", spec);
  return spec;
}

// ---------------------------------------------------------------------------------------------
// Writing (templated on the JSON type: ordered_json keeps the schema's key order in files).

using io_detail::complex_json;

template <class J>
J element_json(const Element& e) {
  J j = J::object();
  j["type"] = element_type_name(e);
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Beam>) {
          j["length"] = x.length;
          j["EI"] = x.EI;
          j["mu"] = x.mu;
          if (x.damping_time != 0) j["damping_time"] = x.damping_time;  // absent: the paper's undamped beam
        } else if constexpr (std::is_same_v<T, RotaryJoint>) {
          j["stiffness"] = x.stiffness;
          j["damping"] = x.damping;
          j["position_gain"] = x.position_gain;
          j["velocity_gain"] = x.velocity_gain;
          j["actuated"] = x.actuated;
        } else if constexpr (std::is_same_v<T, PointMass>) {
          j["mass"] = x.mass;
          j["inertia"] = x.inertia;
        } else if constexpr (std::is_same_v<T, TranslationalSpring>) {
          j["stiffness"] = x.stiffness;
          j["damping"] = x.damping;
        } else if constexpr (std::is_same_v<T, RigidLink>) {
          j["length"] = x.length;
        } else if constexpr (std::is_same_v<T, RigidBody>) {
          j["mass"] = x.mass;
          j["inertia"] = x.inertia;
          j["length"] = x.length;
          j["center_offset"] = x.center_offset;
        }
      },
      e);
  return j;
}

}  // namespace

namespace io_detail {
Sensor parse_sensor_object(const json& j, const std::string& pointer) { return parse_sensor(j, pointer); }
}  // namespace io_detail

ArmSpec parse_spec(const std::string& text, const std::string& origin) {
  return parse_root(parse_document(text, origin, SpecLimits::max_nesting), origin);
}

ArmSpec load_spec(const std::string& path) {
  const std::string text = read_document(path, SpecLimits::max_file_bytes, "spec");
  return parse_spec(text, path == "-" ? "<stdin>" : path);
}

namespace {

template <class J>
void write_spec(J& j, const ArmSpec& spec) {
  j = J::object();
  j["name"] = spec.name;
  if (!spec.description.empty()) j["description"] = spec.description;
  J chain = J::array();
  for (const auto& e : spec.plant.chain().elements()) chain.push_back(element_json<J>(e));
  j["chain"] = std::move(chain);
  J boundary = J::object();
  boundary["left"] = to_string(spec.plant.chain().left());
  boundary["right"] = to_string(spec.plant.chain().right());
  j["boundary"] = std::move(boundary);
  J sensors = J::array();
  for (const auto& s : spec.plant.sensors()) {
    J js = J::object();
    js["type"] = to_string(s.kind);
    js["element"] = s.element;
    if (!is_joint_sensor(s.kind)) js["position"] = s.position;
    if (!s.name.empty()) js["name"] = s.name;
    sensors.push_back(std::move(js));
  }
  j["sensors"] = std::move(sensors);
  J actuators = J::array();
  for (const auto& a : spec.plant.actuators()) {
    J ja = J::object();
    ja["type"] = to_string(a.kind);
    ja["element"] = a.element;
    if (a.kind == ActuatorKind::point_force) ja["position"] = a.position;
    if (!a.name.empty()) ja["name"] = a.name;
    actuators.push_back(std::move(ja));
  }
  j["actuators"] = std::move(actuators);
  J analysis = J::object();
  analysis["eigenvalues"] = spec.analysis.eigenvalues;
  analysis["mode_shapes"] = spec.analysis.mode_shapes;
  analysis["points_per_element"] = spec.analysis.points_per_element;
  j["analysis"] = std::move(analysis);
  if (spec.design) {
    const DesignSpec& d = *spec.design;
    J targets = J::array();
    for (const auto& t : d.targets) targets.push_back(complex_json<J>(t));
    J design = J::object();
    design["targets"] = std::move(targets);
    design["model_order"] = d.model_order;
    design["tolerance"] = d.tolerance;
    design["max_iterations"] = d.max_iterations;
    design["check_modes"] = d.check_modes;
    design["light_damping"] = d.light_damping;
    design["method"] = to_string(d.method);
    design["feedback"] = to_string(d.feedback);
    if (d.feedback == FeedbackStructure::observer) {
      J observer = J::array();
      for (const auto& t : d.observer_targets) observer.push_back(complex_json<J>(t));
      design["observer_targets"] = std::move(observer);
    }
    design["stability_margin"] = d.stability_margin;
    design["max_fit_residual"] = d.max_fit_residual;
    J fit = J::object();
    fit["points_per_eigenvalue"] = d.fit.points_per_eigenvalue;
    fit["offset"] = d.fit.offset;
    fit["method"] = to_string(d.fit.method);
    design["fit"] = std::move(fit);
    j["design"] = std::move(design);
  }
}

}  // namespace

void to_json(nlohmann::json& j, const ArmSpec& spec) { write_spec(j, spec); }
void to_json(nlohmann::ordered_json& j, const ArmSpec& spec) { write_spec(j, spec); }

std::string spec_to_json(const ArmSpec& spec, int indent) {
  nlohmann::ordered_json j;
  write_spec(j, spec);
  return j.dump(indent) + "\n";
}

}  // namespace flexarm
