// SPDX-License-Identifier: MIT
/// \file
/// \brief Massless rigid link, and a rigid body with mass and inertia.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "flexarm/detail/compound.hpp"
#include "flexarm/detail/tolerances.hpp"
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

  /// y <- C2(T) y. T = I + l (E_{-w,psi} + E_{M,V}), so with Y' = T Y T^T written out
  ///   y1 += l (y2 + y3) + l^2 y4,  y2 += l y4,  y3 += l y4
  /// (the old y's on the right): real scalings instead of the 6x6 compound. A length beyond
  /// min^(-1/4) goes through detail::apply_lumped_compound's scaled product.
  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    return apply_link(length, s, y);
  }

  static Scalar apply_link(Scalar l, const Complex<Scalar>& s, CompoundVector<Scalar>& y) {
    const Scalar limit = detail::Tolerances<Scalar>::compound_entry_limit();
    if (!(l <= limit)) return detail::apply_lumped_compound(BasicRigidLink{l}.transfer_matrix(s), y);
    const Complex<Scalar> y2 = y(2), y3 = y(3), y4 = y(4);
    y(1) += (y2 + y3) * l + y4 * (l * l);
    y(2) = y2 + y4 * l;
    y(3) = y3 + y4 * l;
    return Scalar(0);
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

  /// y <- C2(T) y as the three factors of T in turn (C2 of a product is the product of the
  /// C2s): Link(e), the point mass, Link(l - e), each written out.
  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    Scalar log_scale = BasicRigidLink<Scalar>::apply_link(center_offset, s, y);
    log_scale += BasicPointMass<Scalar>{mass, inertia}.apply_compound(s, y);
    log_scale += BasicRigidLink<Scalar>::apply_link(length - center_offset, s, y);
    return log_scale;
  }
};

using RigidLink = BasicRigidLink<double>;
using RigidBody = BasicRigidBody<double>;

}  // namespace flexarm
