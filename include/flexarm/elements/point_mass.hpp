// SPDX-License-Identifier: MIT
/// \file
/// \brief Point mass with rotary inertia.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flexarm/detail/beam_functions.hpp"
#include "flexarm/detail/compound.hpp"
#include "flexarm/detail/tolerances.hpp"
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

  /// y <- C2(T(s)) y. T = I + a E_{V,-w} + b E_{M,psi} (a = -m s^2, b = J s^2), so with
  /// Y' = T Y T^T on the Plucker coordinates written out the update is
  ///   y1 += b y0,  y4 -= a y0,  y5 += -a y1 + b y4 - (a b) y0
  /// (the old y's on the right): five complex products instead of forming the 6x6 compound
  /// (72) and multiplying it (36). Where |a| or |b| exceeds min^(-1/4) (|s| ~ 1e77 and beyond),
  /// detail::apply_lumped_compound's scaled product, which keeps the minors in range.
  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    const Complex<Scalar> a = -mass * s * s, b = inertia * s * s;  // the entries of transfer_matrix
    const Scalar limit = detail::Tolerances<Scalar>::compound_entry_limit();
    const Scalar big = std::max(detail::magnitude(a), detail::magnitude(b));
    if (!(big <= limit)) return detail::apply_lumped_compound(transfer_matrix(s), y);
    const Complex<Scalar> y0 = y(0), y1 = y(1), y4 = y(4);
    const Complex<Scalar> ab = detail::mul(a, b);
    y(1) = y1 + detail::mul(b, y0);
    y(4) = y4 - detail::mul(a, y0);
    y(5) = y(5) - detail::mul(a, y1) + detail::mul(b, y4) - detail::mul(ab, y0);
    return Scalar(0);
  }
};

using PointMass = BasicPointMass<double>;

}  // namespace flexarm
