// SPDX-License-Identifier: MIT
/// \file
/// \brief The loop's plant, labels and CSV numbers of `response` and `simulate`.
#include "response_common.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "flexarm/errors.hpp"

namespace flexarm::cli {

ResponseLoop loop_option(const Arguments& a, ResponseLoop fallback) {
  if (!a.has("loop")) return fallback;
  const std::string v = a.text("loop", "");
  if (v == "spec") return ResponseLoop::spec;
  if (v == "designed") return ResponseLoop::designed;
  throw invalid_argument("--loop: expected spec or designed, got '" + one_line(v) + "'");
}

LoopPlant loop_plant(const ArmSpec& spec, ResponseLoop loop, const Arguments& a) {
  if (loop == ResponseLoop::spec) return {spec.plant, std::nullopt};
  FLEXARM_CHECK(spec.design.has_value(), "/design", "the designed loop needs a design section");
  DesignResult<double> d = design<double>(spec.plant, *spec.design);
  note(a, spec.name + ": design: " + to_string(d.status) + (d.specification_met() ? ", specification met" : ", specification NOT met") +
              ": " + d.message);
  FLEXARM_CHECK(d.closed_loop_plant.has_value(), "/design", "the design gave no closed loop: " << d.message);
  Plant p = *d.closed_loop_plant;
  return {std::move(p), std::move(d)};
}

nlohmann::ordered_json design_summary(const DesignResult<double>& d) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["status"] = to_string(d.status);
  j["specification_met"] = d.specification_met();
  j["message"] = d.message;
  j["position_gain"] = d.position_gain;
  j["velocity_gain"] = d.velocity_gain;
  nlohmann::ordered_json k = nlohmann::ordered_json::array();
  for (int r = 0; r < d.gains.rows(); ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int c = 0; c < d.gains.cols(); ++c) row.push_back(d.gains(r, c));
    k.push_back(row);
  }
  j["K"] = k;
  return j;
}

namespace {
std::string point_label(const std::string& name, const char* kind, std::size_t element, double position, bool point) {
  if (!name.empty()) return name;
  std::string s = std::string(kind) + " at element " + std::to_string(element);
  if (point && position != 0) s += ", position " + csv_number(position);
  return s;
}
}  // namespace

std::string sensor_label(const Sensor& s) {
  return point_label(s.name, to_string(s.kind), s.element, s.position, !is_joint_sensor(s.kind));
}
std::string actuator_label(const Actuator& a) {
  return point_label(a.name, to_string(a.kind), a.element, a.position, a.kind == ActuatorKind::point_force);
}

std::string csv_number(double x) {
  if (!std::isfinite(x)) return "";
  char buffer[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
    if (std::strtod(buffer, nullptr) == x) break;
  }
  return buffer;
}

}  // namespace flexarm::cli
