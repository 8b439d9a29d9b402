// SPDX-License-Identifier: MIT
/// \file
/// \brief The exact angle-and-rate gains of one actuated joint that put two closed-loop poles
/// where asked: the closed form behind design.method "exact" and the tests' independent check.
///
/// With torque tau = -kp theta - kv s theta at one joint, the joint acts as a spring of
/// impedance k_eff(s) = k + kp + (c + kv) s, and the characteristic function
/// D(s) = det P_h(s) k_eff(s) is affine in k_eff (the joint's transfer matrix is I plus a rank-one
/// term in 1/k_eff). So for a target t the impedance that makes t a root is the single value
/// Z(t) = -a(t) / b(t) of D = a + b k_eff, and two targets (a conjugate pair, or two real poles)
/// fix kp and kv through two real linear equations. No model, no iteration: what remains to be
/// checked is where the other roots went.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/roots/root_order.hpp"

namespace flexarm {

template <class Scalar>
struct ExactJointGains {
  Status status = Status::failed;
  std::string message;
  Scalar position_gain = 0;  ///< total kp of the joint (torque / rad)
  Scalar velocity_gain = 0;  ///< total kv of the joint (torque time / rad)
};

namespace detail {


/// D(t) with the joint's position gain raised by x (ratio form: D(x) / D(0) as a plain complex,
/// from the scaled values, so that neither overflows).
template <class Scalar>
Complex<Scalar> characteristic_ratio(const BasicChain<Scalar>& chain, std::size_t joint, const Complex<Scalar>& t,
                                     Scalar x) {
  using std::exp;
  const auto& j = chain.joint(joint);
  const auto d0 = characteristic(chain, t).value;
  const auto dx = characteristic(chain.with_joint_gains(joint, j.position_gain + x, j.velocity_gain), t).value;
  return dx.mantissa / d0.mantissa * exp(dx.log_scale - d0.log_scale);
}

/// The complex addition z to k_eff(t) that makes t a root: D(x) = D(0) (1 + x (r - 1) / h) for
/// the ratio r at x = h, so z = -h / (r - 1). Refined once with h = |z|, where the difference
/// r - 1 is of order one and loses no digits.
template <class Scalar>
Complex<Scalar> impedance_to_root(const BasicChain<Scalar>& chain, std::size_t joint, const Complex<Scalar>& t) {
  using std::abs;
  const auto& j = chain.joint(joint);
  Scalar h = std::max({Scalar(1), abs(j.stiffness + j.position_gain), abs(t) * abs(t)});
  Complex<Scalar> z(0);
  for (int pass = 0; pass < 2; ++pass) {
    const Complex<Scalar> r = characteristic_ratio(chain, joint, t, h);
    z = -h / (r - Scalar(1));
    if (!(abs(z) > Scalar(0)) || !detail::is_finite(abs(z))) break;
    h = abs(z);
  }
  return z;
}

}  // namespace detail

/// \brief The total kp, kv of joint `joint` that make `targets` (a conjugate pair or two real
/// values, in the left half plane or not) roots of the closed loop.
/// \param chain the arm, with the joint's current gains (they are replaced, not added to)
/// \param joint element index of a rotary joint
/// \param targets two poles (1/time); a single complex target stands for its pair
/// \return the gains, `converged` when both targets are roots of the chain with them (residual
///   RootOrder tolerance), `failed` with the reason otherwise (no finite solution: the joint
///   does not move the mode, or the targets ask for an impedance that is not real)
/// \code
/// const auto gains = exact_joint_gains(arm, 1, {{-1.36, 1.36}});  // Table 4-1 case 2
/// \endcode
template <class Scalar>
ExactJointGains<Scalar> exact_joint_gains(const BasicChain<Scalar>& chain, std::size_t joint,
                                          const std::vector<Complex<Scalar>>& targets) {
  using std::abs;
  const auto& j = chain.joint(joint, "joint");
  const std::vector<Complex<Scalar>> t = complete_conjugates(targets);
  FLEXARM_CHECK(t.size() == 2, "design/targets",
                "the exact joint design places two poles (a conjugate pair or two real ones), got " << t.size());
  ExactJointGains<Scalar> out;
  // k_eff(t) = k + c t + kp + kv t must equal k_eff now + z(t): kp + kv t = kp0 + kv0 t + z(t)
  Scalar a11, a12, a21, a22, r1, r2;
  const Complex<Scalar> z1 = detail::impedance_to_root(chain, joint, t[1]);
  if (!RootOrder<Scalar>::is_real(t[1])) {
    // one complex equation: its real and imaginary parts
    const Complex<Scalar> rhs = j.position_gain + j.velocity_gain * t[1] + z1;
    a11 = 1, a12 = t[1].real(), r1 = rhs.real();
    a21 = 0, a22 = t[1].imag(), r2 = rhs.imag();
  } else {
    const Complex<Scalar> z0 = detail::impedance_to_root(chain, joint, t[0]);
    a11 = 1, a12 = t[0].real(), r1 = (j.position_gain + j.velocity_gain * t[0].real() + z0).real();
    a21 = 1, a22 = t[1].real(), r2 = (j.position_gain + j.velocity_gain * t[1].real() + z1).real();
  }
  const Scalar det = a11 * a22 - a12 * a21;
  if (!(abs(det) > Scalar(0)) || !detail::is_finite(r1) || !detail::is_finite(r2)) {
    out.message = "no finite gains place these targets (the joint does not move the mode, or the targets coincide)";
    return out;
  }
  out.position_gain = (r1 * a22 - a12 * r2) / det;
  out.velocity_gain = (a11 * r2 - r1 * a21) / det;
  // check: both targets are roots with these gains, to the accuracy of the root search
  const auto closed = chain.with_joint_gains(joint, out.position_gain, out.velocity_gain);
  Scalar worst = 0;
  for (const auto& target : t) worst = std::max(worst, characteristic(closed, target).relative);
  if (!(worst <= detail::Tolerances<Scalar>::exact_root_residual())) {
    out.message = "the gains do not make the targets roots (residual " + std::to_string(static_cast<double>(worst)) +
                  "): the affine solve lost its digits";
    return out;
  }
  out.status = Status::converged;
  out.message = "exact: kp and kv solve D(target) = 0 (residual " + std::to_string(static_cast<double>(worst)) + ")";
  return out;
}

}  // namespace flexarm
