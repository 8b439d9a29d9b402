// SPDX-License-Identifier: MIT
/// \file
/// \brief The "response" and "simulate" objects of a spec: strict parsing with JSON-pointer
/// messages (docs/spec_schema.md).
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "flexarm/io/response_spec.hpp"
#include "flexarm/io/simulate_spec.hpp"
#include "json_reader.hpp"
#include "response_parts.hpp"

namespace flexarm {

const char* to_string(ResponseLoop loop) { return loop == ResponseLoop::designed ? "designed" : "spec"; }

const char* to_string(SimulateInput::Kind kind) {
  switch (kind) {
    case SimulateInput::Kind::step: return "step";
    case SimulateInput::Kind::impulse: return "impulse";
    case SimulateInput::Kind::ramp: return "ramp";
    case SimulateInput::Kind::smooth_step: return "smooth_step";
    case SimulateInput::Kind::joint_command: return "joint_command";
  }
  return "step";
}

std::vector<double> FrequencyGrid::values() const {
  if (!list.empty()) return list;
  std::vector<double> w(static_cast<std::size_t>(points));
  const double last = static_cast<double>(points - 1);
  for (int k = 0; k < points; ++k) {
    const double x = static_cast<double>(k) / last;
    w[static_cast<std::size_t>(k)] =
        spacing == Spacing::log ? start * std::pow(stop / start, x) : start + (stop - start) * x;
  }
  w.front() = start;
  w.back() = stop;
  return w;
}

void validate(const FrequencyGrid& grid, const std::string& field) {
  if (!grid.list.empty()) {
    FLEXARM_CHECK(static_cast<int>(grid.list.size()) <= ResponseSpecLimits::max_frequencies, field,
                  "at most " << ResponseSpecLimits::max_frequencies << " frequencies");
    for (std::size_t k = 0; k < grid.list.size(); ++k) check_nonnegative(grid.list[k], field + "/" + std::to_string(k));
    return;
  }
  FLEXARM_CHECK(grid.points >= 2, field + "/points", "must be at least 2");
  FLEXARM_CHECK(grid.points <= ResponseSpecLimits::max_frequencies, field + "/points",
                "must be at most " << ResponseSpecLimits::max_frequencies);
  if (grid.spacing == FrequencyGrid::Spacing::log) check_positive(grid.start, field + "/start");
  else check_nonnegative(grid.start, field + "/start");
  check_finite(grid.stop, field + "/stop");
  FLEXARM_CHECK(grid.stop > grid.start, field + "/stop", "must be greater than start");
}

std::vector<double> SimulateSpec::times() const {
  std::vector<double> t(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k) t[static_cast<std::size_t>(k)] = horizon * static_cast<double>(k) / static_cast<double>(points - 1);
  t.back() = horizon;
  return t;
}

namespace io_detail {
namespace {

ResponseLoop parse_loop(const Object& o, const ArmSpec& spec) {
  const std::string loop = o.string_or("loop", "spec");
  if (loop == "spec") return ResponseLoop::spec;
  if (loop != "designed") fail(o.at("loop"), "unknown loop \"" + printable(loop) + "\" (expected spec or designed)");
  if (!spec.design) fail(o.at("loop"), "\"designed\" needs a design section (the loop to close)");
  return ResponseLoop::designed;
}

FrequencyGrid parse_grid(const json& j, const std::string& p) {
  FrequencyGrid g;
  if (j.is_array()) {
    if (j.empty()) fail(p, "needs at least one frequency");
    if (j.size() > static_cast<std::size_t>(ResponseSpecLimits::max_frequencies))
      fail(p, "at most " + std::to_string(ResponseSpecLimits::max_frequencies) + " frequencies");
    for (std::size_t k = 0; k < j.size(); ++k) g.list.push_back(nonnegative(as_number(j[k], child(p, k)), child(p, k)));
    return g;
  }
  const Object o(j, p, {"start", "stop", "points", "spacing"});
  const std::string spacing = o.string_or("spacing", "log");
  if (spacing == "linear") g.spacing = FrequencyGrid::Spacing::linear;
  else if (spacing != "log") fail(o.at("spacing"), "unknown spacing \"" + printable(spacing) + "\" (expected log or linear)");
  g.start = o.number("start");
  if (g.spacing == FrequencyGrid::Spacing::log) positive(g.start, o.at("start"));
  else nonnegative(g.start, o.at("start"));
  g.stop = o.number("stop");
  if (!(g.stop > g.start)) fail(o.at("stop"), "must be greater than start");
  g.points = o.integer_or("points", g.points, 2, ResponseSpecLimits::max_frequencies);
  return g;
}

}  // namespace

ResponseSpec parse_response(const json& j, const std::string& p, const ArmSpec& spec) {
  const Object o(j, p, {"frequencies", "model_order", "loop"});
  ResponseSpec r;
  if (spec.design) {
    r.model_order = spec.design->model_order;
    r.fit = spec.design->fit;
  }
  if (const json* f = o.find("frequencies")) r.frequencies = parse_grid(*f, o.at("frequencies"));
  r.model_order = o.integer_or("model_order", r.model_order, 1, SpecLimits::max_model_order);
  r.loop = parse_loop(o, spec);
  if (spec.plant.outputs() == 0) fail("/sensors", "the response command needs at least one sensor");
  if (spec.plant.inputs() == 0) fail("/actuators", "the response command needs at least one actuator");
  return r;
}

SimulateSpec parse_simulate(const json& j, const std::string& p, const ArmSpec& spec) {
  const Object o(j, p, {"input", "outputs", "horizon", "points", "poles", "remainder_order", "loop"});
  SimulateSpec s;
  const Plant& plant = spec.plant;
  if (plant.inputs() == 0) fail("/actuators", "the simulate command needs at least one actuator");

  // the input: the fields that the kind uses, and no others
  const std::string ip = o.at("input");
  const json& ji = o.require("input");
  if (!ji.is_object()) fail(ip, "expected an object, got " + type_of(ji));
  const auto kt = ji.find("kind");
  if (kt == ji.end()) fail(child(ip, "kind"), "missing field");
  const std::string kind = as_string(*kt, child(ip, "kind"));
  std::vector<std::string> allowed = {"kind", "actuator"};
  SimulateInput& in = s.input;
  if (kind == "step" || kind == "impulse") {
    in.kind = kind == "step" ? SimulateInput::Kind::step : SimulateInput::Kind::impulse;
    allowed.push_back("amplitude");
  } else if (kind == "ramp") {
    in.kind = SimulateInput::Kind::ramp;
    allowed.push_back("slope");
  } else if (kind == "smooth_step" || kind == "joint_command") {
    in.kind = kind == "smooth_step" ? SimulateInput::Kind::smooth_step : SimulateInput::Kind::joint_command;
    allowed.push_back("amplitude");
    allowed.push_back("duration");
  } else {
    fail(child(ip, "kind"), "unknown input kind \"" + printable(kind) +
                                "\" (expected step, impulse, ramp, smooth_step or joint_command)");
  }
  const Object io(ji, ip, allowed);
  const int actuator = io.integer_or("actuator", 0, 0, std::numeric_limits<int>::max());
  if (actuator >= plant.inputs())
    fail(io.at("actuator"), "actuator " + std::to_string(actuator) + " does not exist (the spec has " +
                                std::to_string(plant.inputs()) + (plant.inputs() == 1 ? " actuator)" : " actuators)"));
  in.actuator = static_cast<std::size_t>(actuator);
  in.amplitude = io.number_or("amplitude", in.amplitude);
  in.slope = io.number_or("slope", in.slope);
  if (in.kind == SimulateInput::Kind::smooth_step) in.duration = positive(io.number("duration"), io.at("duration"));
  if (in.kind == SimulateInput::Kind::joint_command) {
    in.duration = nonnegative(io.number_or("duration", 0.0), io.at("duration"));
    if (plant.actuators()[in.actuator].kind != ActuatorKind::joint_torque)
      fail(io.at("actuator"), "a joint command needs a joint torque actuator (actuator " + std::to_string(actuator) +
                                  " is a point force)");
  }

  if (const json* jo = o.find("outputs")) {
    const std::string op = o.at("outputs");
    as_array(*jo, op);
    for (std::size_t i = 0; i < jo->size(); ++i) {
      const std::string sp = child(op, i);
      s.outputs.push_back(parse_sensor_object((*jo)[i], sp));
      validate(s.outputs.back(), plant.chain(), sp);
    }
  }
  if (plant.outputs() == 0 && s.outputs.empty())
    fail(o.at("outputs"), "the spec has no sensors: give the outputs to simulate");

  s.horizon = positive(o.number("horizon"), o.at("horizon"));
  s.points = o.integer_or("points", s.points, 2, ResponseSpecLimits::max_times);
  s.poles = o.integer_or("poles", s.poles, 1, ResponseSpecLimits::max_poles);
  s.remainder_order = o.integer_or("remainder_order", s.remainder_order, 0, ResponseSpecLimits::max_remainder_order);
  s.loop = parse_loop(o, spec);
  return s;
}

}  // namespace io_detail

ResponseStudy parse_response_study(const std::string& text, const std::string& origin) {
  using namespace io_detail;
  ArmSpec spec = parse_spec(text, origin);  // validates the "response" object too
  const json root = parse_document(text, origin, SpecLimits::max_nesting);
  ResponseSpec r;
  if (const auto it = root.find("response"); it != root.end()) {
    r = parse_response(*it, "/response", spec);
  } else {
    if (spec.design) {
      r.model_order = spec.design->model_order;
      r.fit = spec.design->fit;
    }
    if (spec.plant.outputs() == 0) fail("/sensors", "the response command needs at least one sensor");
    if (spec.plant.inputs() == 0) fail("/actuators", "the response command needs at least one actuator");
  }
  return ResponseStudy{std::move(spec), std::move(r)};
}

ResponseStudy load_response_study(const std::string& path) {
  const std::string text = io_detail::read_document(path, SpecLimits::max_file_bytes, "spec");
  return parse_response_study(text, path == "-" ? "<stdin>" : path);
}

SimulateStudy parse_simulate_study(const std::string& text, const std::string& origin) {
  using namespace io_detail;
  ArmSpec spec = parse_spec(text, origin);  // validates the "simulate" object too
  const json root = parse_document(text, origin, SpecLimits::max_nesting);
  const auto it = root.find("simulate");
  if (it == root.end()) fail("/simulate", "missing field (the input, outputs and time grid to simulate)");
  SimulateSpec s = parse_simulate(*it, "/simulate", spec);
  return SimulateStudy{std::move(spec), std::move(s)};
}

SimulateStudy load_simulate_study(const std::string& path) {
  const std::string text = io_detail::read_document(path, SpecLimits::max_file_bytes, "spec");
  return parse_simulate_study(text, path == "-" ? "<stdin>" : path);
}

}  // namespace flexarm
