// SPDX-License-Identifier: MIT
/// \file
/// \brief Rotary joint: torsional spring, damper, torque actuator and joint feedback.
#pragma once

#include <string>

#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// A massless rotary joint between two elements. The joint angle theta = psi_right - psi_left;
/// deflection, moment and shear pass through. Its moment balance is
///   k_eff(s) theta = M + tau,   k_eff(s) = (k + kp) + (c + kv) s,
/// where tau is the actuator torque input (positive in the sense of theta) and the feedback
/// u = -(kp theta + kv theta_dot) acts as an added spring kp and damper kv.
///
/// A soft or free joint (k_eff -> 0) makes T(s) contain 1/k_eff. The stable formulation never
/// divides: the chain's characteristic function carries the factor k_eff(s) of every joint
/// (k_eff C2(T) = k_eff I + N, polynomial in k_eff), and the block system keeps theta as an
/// unknown. That factor has no zeros of its own where the joint is not locked: at k_eff = 0 the
/// product equals the free-joint term N y, so no spurious root appears.
template <class Scalar>
struct BasicRotaryJoint {
  Scalar stiffness = 0;       ///< k, torque per radian
  Scalar damping = 0;         ///< c, torque per (radian / time)
  Scalar position_gain = 0;   ///< kp of the feedback u = -(kp theta + kv theta_dot)
  Scalar velocity_gain = 0;   ///< kv of the feedback
  bool actuated = false;      ///< whether a torque actuator acts across the joint

  void validate(const std::string& field) const {
    check_nonnegative(stiffness, field + "/stiffness");
    check_nonnegative(damping, field + "/damping");
    check_finite(position_gain, field + "/position_gain");
    check_finite(velocity_gain, field + "/velocity_gain");
  }

  Complex<Scalar> effective_stiffness(const Complex<Scalar>& s) const {
    return Complex<Scalar>(stiffness + position_gain) + (damping + velocity_gain) * s;
  }

  /// T(s) = I + E_{psi,M} / k_eff(s): the plain form, singular for a free joint.
  TransferMatrix<Scalar> transfer_matrix(const Complex<Scalar>& s) const {
    TransferMatrix<Scalar> t = TransferMatrix<Scalar>::Identity();
    t(kPsi, kMoment) = Scalar(1) / effective_stiffness(s);
    return t;
  }

  /// y <- k_eff(s) C2(T(s)) y = (k_eff I + N) y, N = C2(I + E_{psi,M}) - I (rank-one T - I
  /// makes C2 linear in 1/k_eff). Returns the log scale (always 0).
  /// N has two entries, both 1: N[(0,1),(0,2)] (the minor of rows -w, psi over columns -w, M) and
  /// N[(1,3),(2,3)]; written out, the update is six scalings and two additions.
  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    const Complex<Scalar> k = effective_stiffness(s);
    const Scalar kr = k.real(), ki = k.imag();
    const Complex<Scalar> y1 = y(1), y5 = y(5);
    if (ki == Scalar(0)) {  // no damping: a real scaling, the same values as the complex one
      for (int p = 0; p < 6; ++p) y(p) *= kr;
    } else {
      for (int p = 0; p < 6; ++p)
        y(p) = Complex<Scalar>(kr * y(p).real() - ki * y(p).imag(), kr * y(p).imag() + ki * y(p).real());
    }
    y(0) += y1;
    y(4) += y5;
    return Scalar(0);
  }
};

using RotaryJoint = BasicRotaryJoint<double>;

}  // namespace flexarm
