// SPDX-License-Identifier: MIT
/// \file
/// \brief The Fig. 4-1 chain of Book & Majette and the published Table 4-2, for tests.
#pragma once

#include <array>
#include <vector>

#include "flexarm/flexarm.hpp"

namespace flexarm::testing {

/// Two beams L = 0.5, EI = 1, mu = 1, clamped inboard, free outboard, joined by an actuated
/// joint with the initial spring k = 1e-6; joint angle and rate measured.
inline Chain paper_arm() {
  return Chain({Beam{0.5, 1.0, 1.0}, RotaryJoint{1e-6, 0.0, 0.0, 0.0, true}, Beam{0.5, 1.0, 1.0}}, Boundary::clamped,
               Boundary::free);
}
inline std::vector<Sensor> paper_sensors() {
  return {{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::joint_rate, 1, 0.0, "rate"}};
}
inline std::vector<Actuator> paper_actuators() { return {{ActuatorKind::joint_torque, 1, 0.0, "torque"}}; }

struct PaperCase {
  const char* name;
  complex target;
  std::vector<complex> table_4_2;  ///< dominant pole (upper member) per iteration, from 0
};

inline std::array<PaperCase, 3> paper_cases() {
  return {{{"stiff", {-0.35, 0.35}, {{0.0, 0.004899}, {-0.349898, 0.356381}, {-0.350000, 0.349998}, {-0.350000, 0.350000}}},
           {"flexible",
            {-1.36, 1.36},
            {{0.0, 0.004898},
             {-1.107136, 1.819500},
             {-1.486605, 1.200199},
             {-1.377007, 1.351059},
             {-1.359996, 1.360271},
             {-1.360000, 1.360000}}},
           {"floppy",
            {-0.3, 3.0},
            {{0.0, 0.004898},
             {-0.103217, 2.323519},
             {-0.175495, 2.814143},
             {-0.250249, 2.991617},
             {-0.300973, 3.005031},
             {-0.299966, 2.999983},
             {-0.300000, 3.000000}}}}};
}

}  // namespace flexarm::testing
