// SPDX-License-Identifier: MIT
/// \file
/// \brief JSON report of a design run.
#include "flexarm/io/design_report.hpp"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "flexarm/io/report.hpp"

namespace flexarm {

namespace {
nlohmann::ordered_json complex_list(const std::vector<complex>& zs) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& z : zs) {
    nlohmann::ordered_json c;
    complex_to_json(c, z);
    a.push_back(c);
  }
  return a;
}
nlohmann::ordered_json verdict_json(const DesignVerdict<double>& v) {
  nlohmann::ordered_json j;
  j["specification_met"] = v.specification_met;
  j["certified"] = v.certified;
  j["targets_met"] = v.targets_met;
  j["stable"] = v.stable;
  j["targets_dominant"] = v.targets_dominant;
  j["failures"] = v.failures;
  return j;
}
// --- the closed loop's mode shapes and step summary (design/design_summary.hpp) ----------------
nlohmann::ordered_json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); }
/// a port's name, or its kind and element when it has none (row and column names, step summaries)
std::string port_label(const std::string& name, const char* kind, std::size_t element) {
  return name.empty() ? std::string(kind) + " at element " + std::to_string(element) : name;
}
/// final value, peak and its time, the error estimate; with `full` also overshoot, rise and settling
nlohmann::ordered_json output_summary_json(const OutputSummary<double>& o, bool full) {
  const StepSummary<double>& s = o.summary;
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["final_value"] = finite_or_null(s.final_value);
  j["peak"] = finite_or_null(s.peak);
  j["peak_time"] = finite_or_null(s.peak_time);
  if (full) {
    j["overshoot"] = finite_or_null(s.overshoot);
    j["rise_time"] = finite_or_null(s.rise_time);
    j["settling_time"] = finite_or_null(s.settling_time);
    j["settled"] = s.settled;
  }
  j["error_estimate"] = finite_or_null(o.error_estimate);
  return j;
}
nlohmann::ordered_json mode_shapes_json(const DesignResult<double>& result, const DesignSummary<double>& summary) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& shape : summary.mode_shapes) {
    nlohmann::ordered_json e = nlohmann::ordered_json::object();
    std::size_t index = 0;  // of the shape's eigenvalue in higher_modes
    while (index + 1 < result.higher_modes().size() && result.higher_modes()[index].eigenvalue != shape.eigenvalue) ++index;
    e["mode_index"] = index;
    nlohmann::ordered_json m;
    to_json(m, shape);
    for (auto it = m.begin(); it != m.end(); ++it) e[it.key()] = it.value();
    a.push_back(e);
  }
  return a;
}
nlohmann::ordered_json step_response_json(const DesignResult<double>& result, const StepResponseSummary<double>& s) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["available"] = s.available;
  if (!s.available) {
    j["reason"] = s.reason;
    return j;
  }
  const Plant& plant = *result.closed_loop_plant;
  const auto& chain = plant.chain();
  j["reference"] = "unit step of one displacement sensor's reference r in u = -K (y - r), rate references 0";
  j["decay_rate"] = s.decay_rate;
  j["horizon"] = s.horizon;
  j["points"] = s.points;
  j["poles_used"] = s.poles_used;
  j["certified"] = s.certified;
  j["message"] = s.message;
  j["tip"] = {{"element", s.tip_element}, {"position", element_length(chain.element(s.tip_element))}};
  j["root"] = {{"element", s.root_element}, {"position", 0.0}};
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const auto& step : s.steps) {
    const Sensor& sensor = plant.sensors()[step.sensor];
    nlohmann::ordered_json e = nlohmann::ordered_json::object();
    e["sensor"] = port_label(sensor.name, to_string(sensor.kind), sensor.element);
    e["sensor_index"] = step.sensor;
    e["inputs"] = step.inputs;
    e["commanded"] = output_summary_json(step.commanded, true);
    e["tip_deflection"] = output_summary_json(step.tip_deflection, false);
    e["root_moment"] = output_summary_json(step.root_moment, false);
    nlohmann::ordered_json actuators = nlohmann::ordered_json::array();
    for (std::size_t a = 0; a < step.actuators.size(); ++a) {
      const Actuator& act = plant.actuators()[a];
      nlohmann::ordered_json u = output_summary_json(step.actuators[a], false);
      nlohmann::ordered_json named = {{"actuator", port_label(act.name, to_string(act.kind), act.element)}};
      for (auto it = u.begin(); it != u.end(); ++it) named[it.key()] = it.value();
      actuators.push_back(named);
    }
    e["actuators"] = actuators;
    steps.push_back(e);
  }
  j["steps"] = steps;
  return j;
}
}  // namespace

void to_json(nlohmann::ordered_json& j, const DesignRun& run) {
  const DesignResult<double>& result = run.result;
  const DesignSpec& spec = run.spec;
  j = nlohmann::ordered_json::object();
  j["name"] = run.name;
  j["status"] = to_string(result.status);
  j["specification_met"] = result.specification_met();
  j["method"] = to_string(result.method);
  j["message"] = result.message;
  j["joint"] = result.joint;
  j["targets"] = complex_list(result.targets);
  // static output feedback with fewer sensors than model states: what the gains could not place
  if (!result.unplaced_targets.empty()) j["unplaced_targets"] = complex_list(result.unplaced_targets);
  j["tolerance"] = spec.tolerance;
  j["model_order"] = spec.model_order;
  j["fit"] = {{"points_per_eigenvalue", spec.fit.points_per_eigenvalue}, {"offset", spec.fit.offset}, {"method", to_string(spec.fit.method)}};
  nlohmann::ordered_json iterations = nlohmann::ordered_json::array();
  for (const auto& it : result.iterations) {
    nlohmann::ordered_json e;
    e["index"] = it.index;
    e["dominant_poles"] = complex_list(it.true_poles);
    e["error"] = it.error;
    e["model_poles"] = complex_list(it.model_poles);
    e["placed_poles"] = complex_list(it.placed_poles);
    if (!it.requested_poles.empty()) e["requested_poles"] = complex_list(it.requested_poles);
    e["position_gain"] = it.position_gain;
    e["velocity_gain"] = it.velocity_gain;
    e["fit_residual"] = it.fit_residual;
    e["condition"] = it.condition;
    e["relative_error"] = it.relative_error;
    e["step"] = it.step;
    iterations.push_back(e);
  }
  j["iterations"] = iterations;
  j["gains"] = {{"position_gain", result.position_gain}, {"velocity_gain", result.velocity_gain}};
  j["joint_feedback"] = result.joint_feedback;
  j["feedback"] = to_string(result.feedback);
  if (result.closed_loop_plant) {
    // u = -K y: rows the actuators, columns the sensors, by name (kind and element when unnamed)
    const auto& plant = *result.closed_loop_plant;
    nlohmann::ordered_json k;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array(), columns = nlohmann::ordered_json::array();
    for (const auto& a : plant.actuators()) rows.push_back(port_label(a.name, to_string(a.kind), a.element));
    for (const auto& x : plant.sensors()) columns.push_back(port_label(x.name, to_string(x.kind), x.element));
    const auto matrix_json = [](const Eigen::MatrixXd& m) {  // row by row
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (Eigen::Index r = 0; r < m.rows(); ++r) {
        nlohmann::ordered_json row = nlohmann::ordered_json::array();
        for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
        out.push_back(row);
      }
      return out;
    };
    k["actuators"] = rows;
    k["sensors"] = columns;
    k["K"] = matrix_json(result.gains);
    k["output_condition"] = result.output_condition;
    j["output_feedback"] = k;
    if (result.compensator) {
      // x_c' = A x_c + B y, u = -C x_c, in the real modal coordinates of the design's model
      nlohmann::ordered_json c;
      c["states"] = result.compensator->states();
      c["actuators"] = rows;
      c["sensors"] = columns;
      c["A"] = matrix_json(result.compensator->A);
      c["B"] = matrix_json(result.compensator->B);
      c["C"] = matrix_json(result.compensator->C);
      c["observer_targets"] = complex_list(result.observer_targets);
      j["compensator"] = c;
    }
  }
  nlohmann::ordered_json modes = nlohmann::ordered_json::array();
  for (const auto& m : result.higher_modes()) {
    nlohmann::ordered_json e;
    mode_check_to_json(e, m);
    modes.push_back(e);
  }
  j["higher_modes"] = modes;
  j["higher_modes_certificate"] = {{"found", result.higher_modes_found()},
                                   {"counted", result.higher_modes_counted() ? nlohmann::ordered_json(*result.higher_modes_counted())
                                                                           : nlohmann::ordered_json(nullptr)},
                                   {"certified", result.higher_modes_certified()}};
  j["dominant_placed"] = result.dominant_placed;
  j["verdict"] = verdict_json(result.verdict);
  if (result.exact) {
    nlohmann::ordered_json x;
    x["status"] = to_string(result.exact->gains.status);
    x["message"] = result.exact->gains.message;
    x["gains"] = {{"position_gain", result.exact->gains.position_gain}, {"velocity_gain", result.exact->gains.velocity_gain}};
    x["verdict"] = verdict_json(result.exact->verdict);
    j["exact"] = x;
  }
  j["warnings"] = result.warnings;
  // the closed loop's mode shapes and step summary, when computed (after every other key)
  if (run.summary) {
    j["mode_shapes"] = mode_shapes_json(result, *run.summary);
    j["step_response"] = step_response_json(result, run.summary->step);
  }
}

void mode_check_to_json(nlohmann::ordered_json& j, const ModeCheck<double>& mode) {
  eigenvalue_to_json(j, mode.eigenvalue, 0.0);
  j.erase("residual");
  j["placed"] = mode.placed;
  j["unstable"] = mode.unstable;
  j["dominates_targets"] = mode.dominates_targets;
  j["lightly_damped"] = mode.lightly_damped;
}

}  // namespace flexarm
