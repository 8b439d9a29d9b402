// SPDX-License-Identifier: MIT
/// \file
/// \brief The hollow circular link section of design rule 1 (sec. 2.1): area, I, section modulus.
#pragma once

#include <cmath>
#include <string>

#include "flexarm/errors.hpp"

namespace flexarm {

/// A thin-walled circular tube of outer radius R and inner radius r = inner_ratio R, constant
/// along the link (sec. 2.1, design rule 1: inner radius 0.9 x outer radius).
template <class Scalar>
struct BasicHollowSection {
  Scalar outer_radius = 0;            ///< R (length)
  Scalar inner_ratio = Scalar(0.9);   ///< r / R, in [0, 1)

  void validate(const std::string& field) const {
    check_positive(outer_radius, field + "/outer_radius");
    check_nonnegative(inner_ratio, field + "/inner_ratio");
    FLEXARM_CHECK(inner_ratio < Scalar(1), field + "/inner_ratio", "must be below 1 (a tube needs a wall)");
  }

  static constexpr Scalar pi() { return Scalar(3.14159265358979323846264338327950288L); }

  Scalar inner_radius() const { return inner_ratio * outer_radius; }

  /// A = pi (R^2 - r^2) (length^2).
  Scalar area() const {
    const Scalar r = inner_radius();
    return pi() * (outer_radius * outer_radius - r * r);
  }

  /// I = pi (R^4 - r^4) / 4, the second moment of area about a diameter (length^4).
  Scalar second_moment() const {
    const Scalar r2 = inner_radius() * inner_radius();
    const Scalar R2 = outer_radius * outer_radius;
    return pi() * (R2 * R2 - r2 * r2) / Scalar(4);
  }

  /// Z = I / c with c = R, the elastic section modulus (length^3).
  Scalar section_modulus() const { return second_moment() / outer_radius; }

  /// sigma_max R^3 / M = 4 / (pi (1 - q^4)), q = r / R: the 3.7 of sec. 2.2.1 for q = 0.9
  /// (3.70235 to six figures). Dimensionless, independent of R.
  Scalar stress_coefficient() const {
    const Scalar q2 = inner_ratio * inner_ratio;
    return Scalar(4) / (pi() * (Scalar(1) - q2 * q2));
  }

  /// sigma_max = M c / I = M R / I (sec. 2.2.1), for a bending moment M (force x length).
  Scalar bending_stress(Scalar moment) const { return moment / section_modulus(); }

  /// Mass per unit length rho A (mass / length) for a material of density rho (mass / length^3).
  Scalar mass_per_length(Scalar density) const { return density * area(); }
};

using HollowSection = BasicHollowSection<double>;

}  // namespace flexarm
