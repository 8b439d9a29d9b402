// SPDX-License-Identifier: MIT
/// \file
/// \brief The elbow spring, and the belt drive, that put the clamped fundamental at a frequency.
#pragma once

#include <cmath>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/sizing/problem.hpp"

namespace flexarm {

/// The joint stiffness result of required_joint_stiffness.
template <class Scalar>
struct BasicRequiredStiffness {
  Scalar stiffness = 0;  ///< k_e (N m / rad), when not failed
  Scalar residual = 0;   ///< |D(i omega)| / |k_e D_rigid(i omega)|, dimensionless
  /// converged: the residual is within frequency_tolerance; failed: no positive finite spring
  /// reaches omega; max_iterations or stalled: the secant check did not bring the residual
  /// below the tolerance (stiffness is then the last iterate).
  Status status = Status::failed;
};

/// The drive of drive_area_for_frequency.
template <class Scalar>
struct BasicDriveArea {
  Scalar area = 0;  ///< per member (m^2), when converged
  /// converged, or failed when no drive reaches omega (R <= R_min, or omega beyond the belt's
  /// own resonance), or the status of the joint stiffness it needed
  Status status = Status::failed;
};

using RequiredStiffness = BasicRequiredStiffness<double>;
using DriveArea = BasicDriveArea<double>;

namespace detail {

/// a / b for two scaled values, as a plain complex number.
template <class Scalar>
Complex<Scalar> scaled_ratio(const ScaledComplex<Scalar>& a, const ScaledComplex<Scalar>& b) {
  using std::exp;
  return a.mantissa / b.mantissa * exp(a.log_scale - b.log_scale);
}

}  // namespace detail

/// The elbow spring k_e that puts an eigenvalue of the clamped arm (no inertia at the elbow)
/// exactly at s = i omega. The characteristic function of a chain with one joint is affine in
/// the joint's stiffness (rotary_joint.hpp: k C2(T) = k I + N), so
///   D(i omega; k) = k D_rigid(i omega) + D(i omega; 0),   k_e = -D(i omega; 0) / D_rigid(i omega),
/// with D_rigid the chain without the joint: two exact evaluations, no lumping (then checked by a
/// third: the residual). For omega below
/// the rigid-drive fundamental the eigenvalue placed is the fundamental (interlacing: the
/// free-joint chain's second frequency lies above the clamped chain's first).
template <class Scalar>
BasicRequiredStiffness<Scalar> required_joint_stiffness(const BasicArm<Scalar>& arm, Scalar R, Scalar omega,
                                                        const BasicSizingOptions<Scalar>& options = {}) {
  using std::abs;
  const Complex<Scalar> s(0, omega);
  const auto rigid = characteristic(arm.rigid_drive_chain(R), s).value;
  // D(k) / D_rigid: real on the imaginary axis (undamped chain) up to rounding
  auto g = [&](Scalar k) {
    return detail::scaled_ratio(characteristic(arm.clamped_chain_with_stiffness(R, k), s).value, rigid).real();
  };
  BasicRequiredStiffness<Scalar> out;
  Scalar k = -g(Scalar(0));
  // the residual is g(k) / k = |D(k)| / |k D_rigid|: 0 at a root, 1 for a unit error in k
  auto residual = [&](Scalar kk) { return abs(g(kk)) / abs(kk); };
  if (!(k > Scalar(0) && detail::is_finite(k))) return out;
  out.residual = residual(k);
  out.status = Status::max_iterations;
  // the affine identity is exact for the compound formulation; should a formulation ever scale
  // D differently, secant steps on g restore the root (and the residual shows whether they did)
  Scalar k_prev = k * detail::Tolerances<Scalar>::secant_start_ratio(), g_prev = g(k_prev);
  for (int it = 0; it < options.max_iterations && out.residual > options.frequency_tolerance; ++it) {
    const Scalar gk = g(k);
    if (gk == g_prev) {
      out.status = Status::stalled;
      break;
    }
    const Scalar next = k - gk * (k - k_prev) / (gk - g_prev);
    k_prev = k;
    g_prev = gk;
    k = next;
    if (!(k > Scalar(0)) || !detail::is_finite(k)) {
      out.status = Status::failed;
      return out;
    }
    out.residual = residual(k);
  }
  if (out.residual <= options.frequency_tolerance) out.status = Status::converged;
  out.stiffness = k;
  return out;
}

/// The drive area per member that makes the clamped fundamental exactly omega, belt inertia
/// included. The belt's inertia at the elbow, J_b = k rho L^2 / (3 E), sits at the joint's own
/// station, where a spring k and an inertia J_b act on the link root as one spring k - J_b omega^2
/// at s = i omega; so k = k_e / (1 - rho L^2 omega^2 / (3 E)).
template <class Scalar>
BasicDriveArea<Scalar> drive_area_for_frequency(const BasicArm<Scalar>& arm, Scalar R, Scalar omega,
                                                const BasicSizingOptions<Scalar>& options = {}) {
  const auto ke = required_joint_stiffness(arm, R, omega, options);
  const auto& m = arm.drive_material;
  const Scalar belt = Scalar(1) - m.density * arm.length * arm.length * omega * omega / (Scalar(3) * m.youngs_modulus);
  BasicDriveArea<Scalar> out;
  if (ke.status != Status::converged) {
    out.status = ke.status;
    return out;
  }
  if (!(belt > Scalar(0))) return out;
  out.area = arm.drive_area_for_stiffness(ke.stiffness / belt, R);
  out.status = Status::converged;
  return out;
}

}  // namespace flexarm
