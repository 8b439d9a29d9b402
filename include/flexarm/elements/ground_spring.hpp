// SPDX-License-Identifier: MIT
/// \file
/// \brief Translational spring (with damper) from a station to the ground.
#pragma once

#include <string>

#include "flexarm/detail/compound.hpp"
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

  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    return detail::apply_lumped_compound(transfer_matrix(s), y);
  }
};

using TranslationalSpring = BasicTranslationalSpring<double>;

}  // namespace flexarm
