// SPDX-License-Identifier: MIT
/// \file
/// \brief JSON report of a design run.
#include "flexarm/io/design_report.hpp"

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
}  // namespace

void to_json(nlohmann::ordered_json& j, const DesignRun& run) {
  const DesignResult<double>& result = run.result;
  const DesignSpec& spec = run.spec;
  j = nlohmann::ordered_json::object();
  j["name"] = run.name;
  j["status"] = to_string(result.status);
  j["specification_met"] = result.specification_met;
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
    auto label = [](const std::string& name, const char* kind, std::size_t element) {
      return name.empty() ? std::string(kind) + " at element " + std::to_string(element) : name;
    };
    nlohmann::ordered_json rows = nlohmann::ordered_json::array(), columns = nlohmann::ordered_json::array();
    for (const auto& a : plant.actuators()) rows.push_back(label(a.name, to_string(a.kind), a.element));
    for (const auto& x : plant.sensors()) columns.push_back(label(x.name, to_string(x.kind), x.element));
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
  for (const auto& m : result.higher_modes) {
    nlohmann::ordered_json e;
    mode_check_to_json(e, m);
    modes.push_back(e);
  }
  j["higher_modes"] = modes;
  j["higher_modes_certificate"] = {{"found", result.higher_modes_found},
                                   {"counted", result.higher_modes_counted},
                                   {"certified", result.higher_modes_certified}};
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
