// SPDX-License-Identifier: MIT
/// \file
/// \brief Point mass with rotary inertia.
#pragma once

#include <string>

#include "flexarm/detail/compound.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// A point mass m with rotary inertia J at a station: V jumps by m s^2 w and M by J s^2 psi
/// (Newton's law with the sign conventions of types.hpp).
template <class Scalar>
struct BasicPointMass {
  Scalar mass = 0;     ///< m (mass)
  Scalar inertia = 0;  ///< J, rotary inertia about the station (mass x length^2)

  void validate(const std::string& field) const {
    check_nonnegative(mass, field + "/mass");
    check_nonnegative(inertia, field + "/inertia");
  }

  TransferMatrix<Scalar> transfer_matrix(const Complex<Scalar>& s) const {
    TransferMatrix<Scalar> t = TransferMatrix<Scalar>::Identity();
    t(kShear, kMinusW) = -mass * s * s;
    t(kMoment, kPsi) = inertia * s * s;
    return t;
  }

  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    return detail::apply_lumped_compound(transfer_matrix(s), y);
  }
};

using PointMass = BasicPointMass<double>;

}  // namespace flexarm
