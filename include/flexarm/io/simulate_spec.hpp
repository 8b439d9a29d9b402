// SPDX-License-Identifier: MIT
/// \file
/// \brief The "simulate" object of a spec: the input, the outputs, the time grid and the pole
/// expansion of `flexarm_design simulate` (response/time_response.hpp), documented in
/// docs/spec_schema.md. Includes nlohmann/json_fwd.hpp only.
#pragma once

#include <string>
#include <vector>

#include "flexarm/io/response_spec.hpp"
#include "flexarm/io/spec.hpp"
#include "flexarm/plant/ports.hpp"

namespace flexarm {

/// The input of a simulation: one actuator's signal (response/time_response.hpp's inputs).
struct SimulateInput {
  /// step: amplitude from t = 0; impulse: amplitude x delta(t); ramp: slope x t;
  /// smooth_step: the quintic move from 0 to amplitude over [0, duration];
  /// joint_command: a reference of the joint's angle through its own loop, u = kp r + kv r'
  /// (r a step of height amplitude when duration is 0, else the quintic move).
  enum class Kind { step, impulse, ramp, smooth_step, joint_command };
  Kind kind = Kind::step;
  std::size_t actuator = 0;  ///< index into the spec's actuators
  double amplitude = 1;      ///< step, impulse, smooth_step, joint_command (actuator units; rad for joint_command)
  double duration = 0;       ///< smooth_step (> 0), joint_command (>= 0) (time)
  double slope = 1;          ///< ramp (actuator units / time)
};
/// "step", "impulse", "ramp", "smooth_step", "joint_command".
const char* to_string(SimulateInput::Kind kind);

/// The spec's "simulate" object, defaults filled in.
struct SimulateSpec {
  SimulateInput input;
  /// Extra outputs after the plant's sensors: sensor objects as in the spec's "sensors" (a root
  /// moment, the tip deflection, ...); the simulated plant has sensors + these as its sensors.
  std::vector<Sensor> outputs;
  double horizon = 0;  ///< the time grid is `points` equally spaced times in [0, horizon] (time)
  int points = 201;
  int poles = 20;           ///< N of the pole expansion (PoleExpansionOptions::count)
  int remainder_order = 2;  ///< q of the quasi-static remainder (0 .. 8)
  ResponseLoop loop = ResponseLoop::spec;

  /// The times: horizon k / (points - 1), k = 0 .. points - 1 (the last one exactly horizon).
  std::vector<double> times() const;
};

/// A spec with its "simulate" object (required).
struct SimulateStudy {
  ArmSpec spec;
  SimulateSpec simulate;
};

/// Parses a spec and its "simulate" object from JSON text. Bad fields are refused with their
/// JSON pointer ("/simulate/horizon: must be positive", "/simulate/outputs/0/type: unknown
/// sensor type ...", "/simulate/input/actuator: actuator 3 does not exist ...").
SimulateStudy parse_simulate_study(const std::string& text, const std::string& origin = "spec");

/// Reads a spec file ("-": standard input) and parses it as parse_simulate_study does.
SimulateStudy load_simulate_study(const std::string& path);

}  // namespace flexarm
