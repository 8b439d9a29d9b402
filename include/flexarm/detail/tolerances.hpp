// SPDX-License-Identifier: MIT
/// \file
/// \brief Every internal threshold of the root search, the counting and the sizing, named once.
///
/// Each entry says what kind of number it is:
///  - **margin**: a safety margin, far from where the decision it guards could go wrong; any
///    value within a few orders of magnitude gives the same results (changing one moves no
///    reported digit on the shipped specs).
///  - **accuracy**: an accuracy goal or an equality judged to rounding; it sets how close two
///    computed numbers must be and scales with the working precision where said.
/// Thresholds a user may want to change are options (RootSearchOptions, MullerOptions,
/// RootCountOptions, BasicSizingOptions), not here. Nothing here is a double-only literal:
/// exponent ranges follow std::numeric_limits<Scalar>.
#pragma once

#include <cmath>
#include <limits>

#include "flexarm/types.hpp"

namespace flexarm::detail {

/// 2^e as a constant expression (ldexp is not constexpr).
template <class Scalar>
constexpr Scalar power_of_two(int e) {
  Scalar x(1);
  for (; e > 0; --e) x *= Scalar(2);
  for (; e < 0; ++e) x /= Scalar(2);
  return x;
}

template <class Scalar>
struct Tolerances {
  using limits = std::numeric_limits<Scalar>;

  // --- the root search (roots/search.hpp) ------------------------------------------------

  /// margin: roots at s = 0 are counted in |s| < zero_disc * omega1, far inside the smallest
  /// seed (omega1 1e-8 is seeded at 1e-8; 1e-7 of it leaves no other root inside).
  static constexpr Scalar zero_disc() { return Scalar(1e-7); }
  /// accuracy: D(0) with a relative value below this (64 eps) is a root at the origin to
  /// rounding, and is counted.
  static constexpr Scalar zero_value() { return Scalar(64) * limits::epsilon(); }
  /// margin: |s| below origin_scale * omega1 is the origin itself (a run that met the deflated
  /// zero root), and the floor of relative distances near it.
  static constexpr Scalar origin_scale() { return Scalar(1e-12); }
  /// margin: a converged Muller run is checked by probing f at root +- probe_step * |root|
  /// (at least probe_floor * omega1) ...
  static constexpr Scalar probe_step() { return Scalar(1e-4); }
  static constexpr Scalar probe_floor() { return Scalar(1e-9); }
  /// margin: ... and is a genuine root when |f(root)| is below root_contrast times |f| there
  /// (rules out a run that stopped on rounding noise where f is flat).
  static constexpr Scalar root_contrast() { return Scalar(1e-5); }
  /// margin: the deflation product is rescaled by a power of two whenever it leaves
  /// [2^-e, 2^e] with e = rescale_exponent (300 for double: far from over- and underflow,
  /// 2^724 from either end).
  static constexpr int rescale_exponent() { return limits::max_exponent * 75 / 256; }

  // --- Muller (roots/muller.hpp) -----------------------------------------------------------

  /// accuracy: once a step is below noise_floor * |s|, a step that fails to shrink means the
  /// iteration has reached the rounding noise of f (converged there).
  static constexpr Scalar muller_noise_floor() { return Scalar(1e-9); }

  // --- the argument principle (roots/argument_principle.hpp) -----------------------------

  /// margin: the winding must be within this many turns of an integer; with phase steps of at
  /// most pi/4 a resolved contour is within rounding (1e-12 turns) of one.
  static constexpr Scalar winding_integrality() { return Scalar(0.1); }

  // --- the characteristic function and beam functions (chain/, detail/) --------------------

  /// margin: a squared modulus below this may have lost digits to gradual underflow; then
  /// |d| is taken by hypot instead (min / eps^2: squares of numbers above min / eps are exact
  /// to rounding).
  static constexpr Scalar square_underflow() { return limits::min() / (limits::epsilon() * limits::epsilon()); }
  /// margin: sqrt(-i s) by the closed form when 2^-e < |s|^2 < 2^e, e = 900 for double (the
  /// squares neither overflow nor lose precision); libm's csqrt outside.
  static constexpr Scalar square_range_low() { return power_of_two<Scalar>(-(limits::max_exponent * 225 / 256)); }
  static constexpr Scalar square_range_high() { return power_of_two<Scalar>(limits::max_exponent * 225 / 256); }

  /// accuracy: the power series of the beam functions stops when a term is below this
  /// relative to the sum (a quarter ulp: the sum is then correct to rounding).
  static constexpr Scalar series_tolerance() { return limits::epsilon() * Scalar(0.25); }

  // --- the transfer function (response/transfer_function.hpp) -----------------------------

  /// margin: the block system is singular at s (s an eigenvalue of the chain to working
  /// precision) when its solution grows past this relative to the data, 1 / (16 eps): a
  /// solution that large carries no correct digit.
  static constexpr Scalar pole_growth() { return Scalar(1) / (Scalar(16) * limits::epsilon()); }

  // --- the sizing (sizing/) ---------------------------------------------------------------

  /// margin: the secant check of the affine joint-stiffness solve starts from the closed-form
  /// stiffness and this multiple of it (0.1 % away).
  static constexpr Scalar secant_start_ratio() { return Scalar(1.001); }
  /// margin: R_min's bracket is widened by factors of 2 at most this many times each way
  /// (2^200: far beyond any physical radius).
  static constexpr int bracket_doublings() { return 200; }
};

}  // namespace flexarm::detail
