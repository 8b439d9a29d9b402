// SPDX-License-Identifier: MIT
/// \file
/// \brief Strength radius, stiffness radius and the speed penalty of sec. 2 (Fig. 2-2).
///
/// The sizing is a driver (size_arm) over named steps, each in its own header:
///   problem.hpp            what is asked (motion, bandwidth) and the options
///   clamped_frequency.hpp  the first eigenvalue of the exact model
///   strength_design.hpp    R_strength (sec. 2.2.1) and the bang-bang law theta / T^2 = M / 4J
///   drive_stiffness.hpp    the elbow spring and the belt drive that reach a frequency
///   stiffness_design.hpp   R_min, the least-inertia R_stiffness and its verification (sec. 2.2.2)
///   study.hpp              the headline design and the Fig. 2-2 sweep of a study
/// The general bracketed root finder they use is roots/bracketed_root.hpp.
#pragma once

#include <string>
#include <vector>

#include "flexarm/errors.hpp"
#include "flexarm/sizing/clamped_frequency.hpp"
#include "flexarm/sizing/drive_stiffness.hpp"
#include "flexarm/sizing/problem.hpp"
#include "flexarm/sizing/stiffness_design.hpp"
#include "flexarm/sizing/strength_design.hpp"

namespace flexarm {

/// Both designs and the speed penalty of sec. 2.3.
template <class Scalar>
struct BasicSizingResult {
  BasicStrengthDesign<Scalar> strength;
  BasicStiffnessDesign<Scalar> stiffness;
  Scalar required_frequency = 0;          ///< alpha x bandwidth (rad/s)
  Scalar torque = 0;                      ///< actuator torque of the strength-limited arm (N m)
  Scalar theta_over_T2_strength = 0;      ///< = the target (rad / s^2)
  Scalar theta_over_T2_stiffness = 0;     ///< M / 4 J_stiffness with the same torque
  Scalar speed_ratio = 1;                 ///< theta_over_T2_stiffness / theta_over_T2_strength
  Scalar angle_strength = 0;              ///< angle moved in the target time T (rad)
  Scalar angle_stiffness = 0;             ///< angle the stiffness-limited arm moves in T (rad)
  bool stiffness_governs = false;         ///< R_stiffness > R_strength
  Status status = Status::failed;
  std::string message;
};

template <class Scalar>
struct BasicSweepPoint {
  std::string material;
  Scalar length = 0;
  Scalar payload_mass = 0;
  BasicSizingResult<Scalar> result;
};

using SizingResult = BasicSizingResult<double>;
using SweepPoint = BasicSweepPoint<double>;

/// Both designs and the speed penalty (sec. 2.3): the actuator torque is sized for the
/// strength-limited arm's theta / T^2; the same torque moves the stiffness-limited arm at
/// theta / T^2 = M / 4 J(R_stiffness). If R_stiffness <= R_strength stiffness costs nothing.
template <class Scalar>
BasicSizingResult<Scalar> size_arm(const BasicSizingProblem<Scalar>& problem,
                                   const BasicSizingOptions<Scalar>& options = {}) {
  BasicSizingResult<Scalar> out;
  out.required_frequency = problem.required_clamped_frequency();
  out.strength = strength_design(problem, options);
  out.torque = out.strength.torque;
  out.stiffness = stiffness_design(problem, out.torque, options);
  out.theta_over_T2_strength = problem.theta_over_T2();
  out.stiffness_governs = out.stiffness.radius > out.strength.radius;
  const Scalar j = out.stiffness_governs ? out.stiffness.joint_inertia : out.strength.joint_inertia;
  out.theta_over_T2_stiffness = bang_bang_theta_over_T2(out.torque, j);
  out.speed_ratio = out.theta_over_T2_stiffness / out.theta_over_T2_strength;
  out.angle_strength = problem.angle;
  out.angle_stiffness = out.theta_over_T2_stiffness * problem.time * problem.time;
  const bool ok = out.strength.status == Status::converged && out.stiffness.status == Status::converged;
  out.status = ok ? Status::converged : (out.stiffness.status != Status::converged ? out.stiffness.status : out.strength.status);
  out.message = ok ? std::string("converged") : out.stiffness.message;
  return out;
}

/// Fig. 2-2: the sizing over every (length, payload) pair, lengths outer, payloads inner.
template <class Scalar>
std::vector<BasicSweepPoint<Scalar>> sizing_sweep(const BasicSizingProblem<Scalar>& problem,
                                                  const std::vector<Scalar>& lengths,
                                                  const std::vector<Scalar>& payload_masses,
                                                  const BasicSizingOptions<Scalar>& options = {}) {
  std::vector<BasicSweepPoint<Scalar>> out;
  out.reserve(lengths.size() * payload_masses.size());
  for (Scalar L : lengths)
    for (Scalar m : payload_masses) {
      BasicSizingProblem<Scalar> p = problem;
      p.arm.length = L;
      p.arm.payload_mass = m;
      out.push_back({p.arm.link_material.name, L, m, size_arm(p, options)});
    }
  return out;
}

}  // namespace flexarm
