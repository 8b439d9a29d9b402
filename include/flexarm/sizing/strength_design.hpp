// SPDX-License-Identifier: MIT
/// \file
/// \brief The strength-limited design of sec. 2.2.1 and the bang-bang motion law of sec. 2.3.
#pragma once

#include <cmath>

#include "flexarm/sizing/clamped_frequency.hpp"
#include "flexarm/sizing/problem.hpp"

namespace flexarm {

/// The strength-limited design (sec. 2.2.1): the smallest R whose root stress under the
/// bang-bang torque M = 4 J theta / T^2 is the allowable stress.
template <class Scalar>
struct BasicStrengthDesign {
  Scalar radius = 0;          ///< R_strength (m)
  Scalar link_mass = 0;       ///< link 2 (kg)
  Scalar joint_inertia = 0;   ///< J about the elbow (kg m^2)
  Scalar torque = 0;          ///< M = 4 J theta / T^2 (N m): the actuator is sized to this
  Scalar stress = 0;          ///< 3.7 M / R^3 at the link root (Pa), = allowable
  Scalar drive_area = 0;      ///< per member, sized for the torque alone (m^2)
  Scalar drive_mass = 0;      ///< (kg)
  /// Clamped frequencies (rad/s) with that drive and with a rigid drive (an upper bound).
  BasicNaturalFrequency<Scalar> clamped_frequency;
  BasicNaturalFrequency<Scalar> rigid_drive_frequency;
  int iterations = 0;
  Status status = Status::failed;
};

using StrengthDesign = BasicStrengthDesign<double>;

/// theta / T^2 = M / 4J (sec. 2.3): bang-bang with torque M for T/2 then -M for T/2 moves a
/// rigid inertia J by 2 x (1/2)(M/J)(T/2)^2 = M T^2 / (4J).
template <class Scalar>
Scalar bang_bang_theta_over_T2(Scalar torque, Scalar inertia) {
  return torque / (Scalar(4) * inertia);
}

namespace detail {

/// Step 1 of strength_design: R_strength from sigma = c M / R^3 = allowable with
/// M = 4 J(R) theta / T^2 and J(R) = mu(R) L^3 / 3 + m L^2 + J_p, mu = rho pi (1 - q^2) R^2.
/// That is the cubic
///   R^3 - b R^2 - d = 0,  b = 4 c a rho pi (1 - q^2) L^3 / (3 sigma),  d = 4 c a (m L^2 + J_p) / sigma,
/// a = theta / T^2, which has exactly one positive root (R > b); Newton from R0 = b + d^(1/3)
/// (to its right, where the cubic is convex) converges monotonically. Fills radius,
/// iterations and status.
template <class Scalar>
void strength_radius(const BasicSizingProblem<Scalar>& problem, const BasicSizingOptions<Scalar>& options,
                     BasicStrengthDesign<Scalar>& out) {
  using std::abs;
  using std::cbrt;
  const auto& arm = problem.arm;
  const Scalar pi = BasicHollowSection<Scalar>::pi();
  const Scalar L = arm.length;
  const Scalar q = arm.inner_ratio;
  const Scalar c = arm.section(Scalar(1)).stress_coefficient();
  const Scalar a = problem.theta_over_T2();
  const Scalar sigma = arm.link_material.allowable_stress;
  const Scalar b = Scalar(4) * c * a * arm.link_material.density * pi * (Scalar(1) - q * q) * L * L * L / (Scalar(3) * sigma);
  const Scalar d = Scalar(4) * c * a * (arm.payload_mass * L * L + arm.payload_inertia) / sigma;
  Scalar R = b + cbrt(d);
  out.status = Status::max_iterations;
  for (int it = 0; it < options.max_iterations; ++it) {
    out.iterations = it + 1;
    const Scalar f = R * R * R - b * R * R - d;
    const Scalar df = Scalar(3) * R * R - Scalar(2) * b * R;
    if (!(df > Scalar(0))) break;
    const Scalar step = f / df;
    R -= step;
    if (abs(step) <= options.radius_tolerance * R) {
      out.status = Status::converged;
      break;
    }
  }
  out.radius = R;
}

}  // namespace detail

/// R_strength (sec. 2.2.1) and what follows from it: the radius (detail::strength_radius),
/// the torque the actuator is sized to, the drive that carries it, and the clamped
/// frequencies of that design and of its rigid-drive limit.
template <class Scalar>
BasicStrengthDesign<Scalar> strength_design(const BasicSizingProblem<Scalar>& problem,
                                            const BasicSizingOptions<Scalar>& options = {}) {
  problem.validate("");
  const auto& arm = problem.arm;
  BasicStrengthDesign<Scalar> out;
  detail::strength_radius(problem, options, out);
  const Scalar R = out.radius;
  out.link_mass = arm.link_mass(R);
  out.joint_inertia = arm.joint_inertia(R);
  out.torque = Scalar(4) * out.joint_inertia * problem.theta_over_T2();
  out.stress = arm.section(R).bending_stress(out.torque);
  out.drive_area = arm.drive_area_for_torque(out.torque, R);
  out.drive_mass = arm.drive_mass(out.drive_area);
  out.clamped_frequency = clamped_frequency(arm.clamped_chain(R, out.drive_area), options);
  out.rigid_drive_frequency = clamped_frequency(arm.rigid_drive_chain(R), options);
  return out;
}

}  // namespace flexarm
