// SPDX-License-Identifier: MIT
/// \file
/// \brief Translational spring (with damper) from a station to the ground.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "flexarm/detail/beam_functions.hpp"
#include "flexarm/detail/compound.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// A translational spring k and damper c from a station to the inertial frame (a support
/// spring): the shear jumps by (k + c s) w, exactly as a point mass's does by m s^2 w.
template <class Scalar>
struct BasicTranslationalSpring {
  Scalar stiffness = 0;  ///< force per length
  Scalar damping = 0;    ///< force per (length / time)

  void validate(const std::string& field) const {
    check_nonnegative(stiffness, field + "/stiffness");
    check_nonnegative(damping, field + "/damping");
  }

  TransferMatrix<Scalar> transfer_matrix(const Complex<Scalar>& s) const {
    TransferMatrix<Scalar> t = TransferMatrix<Scalar>::Identity();
    t(kShear, kMinusW) = -(stiffness + damping * s);
    return t;
  }

  /// y <- C2(T) y. T = I + c E_{V,-w}, c = -(k + d s), so with Y' = T Y T^T written out
  ///   y4 -= c y0,  y5 -= c y1
  /// (two complex products instead of the 6x6 compound). Where |c| exceeds min^(-1/4),
  /// detail::apply_lumped_compound's scaled product.
  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    const Complex<Scalar> c = -(stiffness + damping * s);  // the entry of transfer_matrix
    const Scalar limit = detail::Tolerances<Scalar>::compound_entry_limit();
    if (!(detail::magnitude(c) <= limit)) return detail::apply_lumped_compound(transfer_matrix(s), y);
    y(4) -= detail::mul(c, y(0));
    y(5) -= detail::mul(c, y(1));
    return Scalar(0);
  }
};

using TranslationalSpring = BasicTranslationalSpring<double>;

}  // namespace flexarm
