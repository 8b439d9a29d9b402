// SPDX-License-Identifier: MIT
/// \file
/// \brief Massless rigid link, and a rigid body with mass and inertia.
#pragma once

#include <string>

#include "flexarm/detail/compound.hpp"
#include "flexarm/elements/point_mass.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// A massless rigid link of length l: -w grows by l psi, M by l V (the EI -> infinity limit
/// of a massless beam).
template <class Scalar>
struct BasicRigidLink {
  Scalar length = 0;

  void validate(const std::string& field) const { check_positive(length, field + "/length"); }

  TransferMatrix<Scalar> transfer_matrix(const Complex<Scalar>& /*s*/) const { return matrix(length); }

  static TransferMatrix<Scalar> matrix(Scalar l) {
    TransferMatrix<Scalar> t = TransferMatrix<Scalar>::Identity();
    t(kMinusW, kPsi) = l;
    t(kMoment, kShear) = l;
    return t;
  }

  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    return detail::apply_lumped_compound(transfer_matrix(s), y);
  }
};

/// A rigid body between two attachment points a distance `length` apart, of mass m and
/// rotary inertia J about its centre of mass, which lies on the line between the attachment
/// points at `center_offset` from the left one: T = Link(l - e) PointMass(m, J) Link(e).
template <class Scalar>
struct BasicRigidBody {
  Scalar mass = 0;
  Scalar inertia = 0;        ///< about the centre of mass
  Scalar length = 0;         ///< distance between the attachment points (may be 0)
  Scalar center_offset = 0;  ///< from the left attachment point to the centre of mass

  void validate(const std::string& field) const {
    check_nonnegative(mass, field + "/mass");
    check_nonnegative(inertia, field + "/inertia");
    check_nonnegative(length, field + "/length");
    check_nonnegative(center_offset, field + "/center_offset");
    FLEXARM_CHECK(center_offset <= length, field + "/center_offset", "must not exceed length");
  }

  TransferMatrix<Scalar> transfer_matrix(const Complex<Scalar>& s) const {
    const BasicPointMass<Scalar> m{mass, inertia};
    return BasicRigidLink<Scalar>::matrix(length - center_offset) * m.transfer_matrix(s) *
           BasicRigidLink<Scalar>::matrix(center_offset);
  }

  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    return detail::apply_lumped_compound(transfer_matrix(s), y);
  }
};

using RigidLink = BasicRigidLink<double>;
using RigidBody = BasicRigidBody<double>;

}  // namespace flexarm
