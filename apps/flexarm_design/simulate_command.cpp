// SPDX-License-Identifier: MIT
/// \file
/// \brief `flexarm_design simulate`: the exact time response of the spec's plant or of its
/// designed closed loop (response/time_response.hpp: certified poles, exact residues and the
/// quasi-static remainder) to the input of the spec's "simulate" object.
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "flexarm/io/simulate_spec.hpp"
#include "flexarm/response/step_summary.hpp"
#include "flexarm/response/time_response.hpp"
#include "response_common.hpp"

namespace flexarm::cli {

namespace {

/// The plant with the extra outputs after its sensors; output feedback that does not fold into
/// a joint stays on the plant's own sensors (zero columns for the extra ones).
Plant with_outputs(const Plant& plant, const std::vector<Sensor>& extra) {
  if (extra.empty()) return plant;
  std::vector<Sensor> sensors = plant.sensors();
  sensors.insert(sensors.end(), extra.begin(), extra.end());
  Plant out(plant.chain(), sensors, plant.actuators());
  if (!plant.has_output_feedback()) return out;
  Plant::GainMatrix k = Plant::GainMatrix::Zero(plant.inputs(), out.outputs());
  k.leftCols(plant.outputs()) = plant.output_feedback();
  return out.with_output_feedback(k);
}

InputSignal input_signal(const SimulateInput& in, const Plant& plant) {
  switch (in.kind) {
    case SimulateInput::Kind::step: return step_input<double>(in.actuator, in.amplitude);
    case SimulateInput::Kind::impulse: return impulse_input<double>(in.actuator, in.amplitude);
    case SimulateInput::Kind::ramp: return ramp_input<double>(in.actuator, in.slope);
    case SimulateInput::Kind::smooth_step: return smooth_step_input<double>(in.actuator, in.amplitude, in.duration);
    case SimulateInput::Kind::joint_command: return joint_command_input<double>(plant, in.actuator, in.amplitude, in.duration);
  }
  return step_input<double>(in.actuator, in.amplitude);
}

nlohmann::ordered_json input_json(const SimulateInput& in, const Plant& plant) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["kind"] = to_string(in.kind);
  j["actuator"] = in.actuator;
  j["actuator_name"] = actuator_label(plant.actuators()[in.actuator]);
  if (in.kind == SimulateInput::Kind::ramp) j["slope"] = in.slope;
  else j["amplitude"] = in.amplitude;
  if (in.kind == SimulateInput::Kind::smooth_step || in.kind == SimulateInput::Kind::joint_command) j["duration"] = in.duration;
  return j;
}

/// The value of the input after its last piece began (a constant for step, smooth_step and
/// joint_command; nothing for an impulse or a ramp, whose response does not settle at a value).
std::optional<double> final_input(const SimulateInput& in, const InputSignal& u) {
  if (in.kind == SimulateInput::Kind::impulse || in.kind == SimulateInput::Kind::ramp) return std::nullopt;
  const auto& last = u.pieces.back().taylor;
  for (std::size_t n = 1; n < last.size(); ++n)
    if (last[n] != 0) return std::nullopt;
  return last.empty() ? 0.0 : last[0];
}

nlohmann::ordered_json summary_json(const StepSummary<double>& s) {
  auto number = [](double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); };
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["final_value"] = number(s.final_value);
  j["peak"] = number(s.peak);
  j["peak_time"] = number(s.peak_time);
  j["overshoot"] = number(s.overshoot);
  j["rise_time"] = number(s.rise_time);
  j["settling_time"] = number(s.settling_time);
  j["settled"] = s.settled;
  return j;
}

}  // namespace

int run_simulate(const std::vector<std::string>& args) {
  const std::vector<OptionSpec> options = {
      {"csv", 0, "", "write CSV (one row per time) instead of JSON"},
      {"horizon", 0, "T", "last time of the grid (default: simulate.horizon)"},
      {"points", 0, "N", "times in [0, horizon] (default: simulate.points, 201)"},
      {"poles", 0, "N", "poles of the expansion (default: simulate.poles, 20)"},
      {"remainder-order", 0, "Q", "quasi-static remainder terms e_0 u + ... + e_Q u^(Q), 0..8 (default: 2)"},
      {"loop", 0, "L", "spec (the spec's joint gains) or designed (the closed loop of its design)"},
  };
  const Arguments a = parse_arguments("simulate", args, options);
  if (a.help()) {
    std::cout << usage("simulate", "SPEC.json [options]",
                       "The exact time response of the spec's sensors (and of the extra outputs of its \"simulate\"\n"
                       "object) to one actuator's input: a step, an impulse, a ramp, the smooth quintic move or a\n"
                       "joint command through the joint's loop (docs/spec_schema.md, docs/time_response.md). The\n"
                       "response is the sum over the first N certified poles of residue x exponential plus the exact\n"
                       "quasi-static remainder of the omitted modes, no fit and no numerical inverse Laplace\n"
                       "transform. --loop designed runs the spec's design first and takes its closed loop. Writes\n"
                       "JSON (the certificate, poles used and an error estimate per output), or CSV with --csv.\n"
                       "Exit status 1 when the poles could not be certified (the response is still written) or the\n"
                       "design did not meet its specification.",
                       options);
    return exit_success;
  }
  const SimulateStudy study = load_simulate_study(a.spec_path());
  const ArmSpec& spec = study.spec;
  SimulateSpec s = study.simulate;
  s.horizon = a.number("horizon", s.horizon);
  FLEXARM_CHECK(s.horizon > 0, "--horizon", "must be positive");
  s.points = a.integer("points", s.points, 2, ResponseSpecLimits::max_times);
  s.poles = a.integer("poles", s.poles, 1, ResponseSpecLimits::max_poles);
  s.remainder_order = a.integer("remainder-order", s.remainder_order, 0, ResponseSpecLimits::max_remainder_order);
  s.loop = loop_option(a, s.loop);

  const LoopPlant lp = loop_plant(spec, s.loop, a);
  const Plant plant = with_outputs(lp.plant, s.outputs);
  const InputSignal input = input_signal(s.input, plant);

  PoleExpansionOptions<double> o;
  o.count = s.poles;
  o.remainder_order = s.remainder_order;
  const PoleExpansion<double> expansion = pole_expansion(plant, o);
  const bool failed = expansion.status == Status::failed || expansion.terms.empty();
  const std::vector<double> times = s.times();
  TimeResponse<double> y;
  if (!failed) y = time_response(expansion, input, times);
  const bool certified = !failed && expansion.certified && expansion.status == Status::converged;
  // the step summary (response/step_summary.hpp) of every output, for an input that settles at a
  // constant, about the exact static value G(0) u_final; not with a pole at s = 0 (no static value)
  std::optional<ComplexMatrix<double>> g0;
  const std::optional<double> u_final = final_input(s.input, input);
  if (!failed && u_final && times.size() >= 3) {
    bool rigid = false;
    for (const auto& term : expansion.terms) rigid = rigid || term.pole == complex(0);
    if (!rigid) g0 = static_gain(expansion);
  }
  const bool met = certified && (!lp.design || lp.design->specification_met());
  const int p = plant.outputs();

  if (a.has("csv")) {
    FLEXARM_CHECK(!failed, "expansion", "the pole expansion failed (no response to write): " << expansion.message);
    std::ostringstream csv;
    csv << "t";
    for (int i = 0; i < p; ++i) csv << ",y" << i;
    csv << "\n";
    for (std::size_t k = 0; k < times.size(); ++k) {
      csv << csv_number(times[k]);
      for (int i = 0; i < p; ++i) csv << "," << csv_number(y.outputs(i, static_cast<int>(k)));
      csv << "\n";
    }
    write_output(a.output(), csv.str());
  } else {
    nlohmann::ordered_json body = nlohmann::ordered_json::object();
    body["name"] = spec.name;
    body["loop"] = to_string(s.loop);
    if (lp.design) body["design"] = design_summary(*lp.design);
    body["input"] = input_json(s.input, plant);
    body["certified"] = certified;
    body["status"] = to_string(expansion.status);
    body["message"] = expansion.message;
    body["poles_requested"] = s.poles;
    body["poles_used"] = expansion.poles_used;
    body["radius"] = expansion.roots.radius;
    body["remainder_order"] = expansion.remainder_order;
    body["evaluations"] = expansion.evaluations;
    nlohmann::ordered_json poles = nlohmann::ordered_json::array();
    for (const auto& r : expansion.roots.roots) poles.push_back({r.value.real(), r.value.imag()});
    body["poles"] = poles;
    body["times"] = times;
    body["outputs"] = nlohmann::ordered_json::array();
    for (int i = 0; i < p; ++i) {
      nlohmann::ordered_json oj = nlohmann::ordered_json::object();
      oj["name"] = sensor_label(plant.sensors()[static_cast<std::size_t>(i)]);
      oj["type"] = to_string(plant.sensors()[static_cast<std::size_t>(i)].kind);
      if (failed) {
        oj["values"] = nlohmann::ordered_json::array();
        oj["error_estimate"] = nullptr;
        oj["remainder_size"] = nullptr;
      } else {
        std::vector<double> v(times.size());
        for (std::size_t k = 0; k < times.size(); ++k) v[k] = y.outputs(i, static_cast<int>(k));
        oj["values"] = v;
        oj["error_estimate"] = y.error_estimate(i);
        oj["remainder_size"] = y.remainder_size(i);
        if (g0) {
          StepSummaryOptions<double> so;
          so.initial = 0.0;  // from rest: every output is 0 before the input begins
          oj["step_summary"] =
              summary_json(step_summary(times, v, (*g0)(i, static_cast<int>(s.input.actuator)).real() * *u_final, so));
        }
      }
      body["outputs"].push_back(oj);
    }
    write_output(a.output(), to_text(envelope("simulate", body)));
  }

  std::ostringstream summary;
  summary << spec.name << ": " << to_string(s.input.kind) << " of actuator " << s.input.actuator << ", " << to_string(s.loop)
          << " loop, " << times.size() << " times to " << s.horizon << ", " << p << " outputs; " << expansion.message;
  if (!failed) {
    double e = 0;
    for (int i = 0; i < p; ++i) e = std::max(e, y.error_estimate(i));
    summary << "; largest error estimate " << e;
  }
  note(a, summary.str());
  return met ? exit_success : exit_not_met;
}

}  // namespace flexarm::cli
