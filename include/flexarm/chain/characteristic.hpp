// SPDX-License-Identifier: MIT
/// \file
/// \brief P(s), P_h(s) and det P_h(s) (eqs. 7-8): the plain product and the stable compound form.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <variant>

#include "flexarm/chain/chain.hpp"
#include "flexarm/detail/beam_functions.hpp"
#include "flexarm/detail/compound.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/elements/beam.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// P(s) = T_n(s) ... T_1(s): the plain product, x_right = P(s) x_left. Loses all digits of
/// det P_h to cancellation at high frequency and overflows beyond |beta| ~ 700; kept as the
/// textbook baseline and for small problems.
template <class Scalar>
TransferMatrix<Scalar> chain_transfer_matrix(const BasicChain<Scalar>& chain, const Complex<Scalar>& s) {
  TransferMatrix<Scalar> p = TransferMatrix<Scalar>::Identity();
  for (const auto& e : chain.elements()) p = transfer_matrix(e, s) * p;
  return p;
}

/// P_h(s) of eq. (7): the rows of P that the right boundary condition sets to zero, and the
/// columns of the states the left boundary condition leaves unknown.
template <class Scalar>
Eigen::Matrix<Complex<Scalar>, 2, 2> homogeneous_matrix(const BasicChain<Scalar>& chain,
                                                       const Complex<Scalar>& s) {
  const TransferMatrix<Scalar> p = chain_transfer_matrix(chain, s);
  const auto rows = constrained_states(chain.right());
  const auto cols = unknown_states(chain.left());
  Eigen::Matrix<Complex<Scalar>, 2, 2> h;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) h(i, j) = p(rows[static_cast<std::size_t>(i)], cols[static_cast<std::size_t>(j)]);
  return h;
}

/// det P_h(s) of eq. (8) from the plain product (see chain_transfer_matrix for its limits).
template <class Scalar>
Complex<Scalar> plain_determinant(const BasicChain<Scalar>& chain, const Complex<Scalar>& s) {
  return homogeneous_matrix(chain, s).determinant();
}

/// The characteristic function at one s, with how close s is to a root.
template <class Scalar>
struct CharacteristicValue {
  /// D(s) = det P_h(s) * prod_joints k_eff(s): entire in s, zero exactly at the eigenvalues.
  ScaledComplex<Scalar> value;
  /// The residual eta = |D(s)| / D_terms(s), in [0, 1] (docs/residual.md): D_terms is the sum of
  /// the magnitudes of the terms of D as it is evaluated (every factor of every element's
  /// compound by its magnitude, every subtraction an addition). Rounding in the evaluation is
  /// bounded by a small multiple of eps D_terms, so eta of a few hundred eps or less says that D
  /// is zero to within its own rounding (s is a root to working precision; as a backward error:
  /// no relative perturbation of the evaluation's factors below about eta / m makes D(s) = 0,
  /// m the factors per term, a few per element); eta ~ 0.1..1 far from a root. The same
  /// number in any units: a change of units is a diagonal scaling of the states, under which
  /// every term and D itself scale alike (exactly, for power-of-two unit factors).
  /// The dimensionless residual of a root (Root::residual).
  Scalar relative = 0;
};

namespace detail {

/// D(s), and with Terms the magnitudes of its terms (CharacteristicValue::relative), by
/// propagating the Plucker coordinates of the left end's admissible 2-plane through the compound
/// of each element. Without Terms this is characteristic_value; the value is the same bit for
/// bit either way (the terms are a second vector that never feeds back into the first).
template <bool Terms, class Scalar>
CharacteristicValue<Scalar> propagate_characteristic(const BasicChain<Scalar>& chain, const Complex<Scalar>& s) {
  using std::abs;
  using std::exp;
  using std::ldexp;
  using std::log;
  using std::sqrt;
  const auto left = unknown_states(chain.left());
  const auto right = constrained_states(chain.right());
  const int out = pair_index(right[0], right[1]);
  CompoundVector<Scalar> y = CompoundVector<Scalar>::Zero();
  y(pair_index(left[0], left[1])) = Scalar(1);
  Scalar log_scale = 0;
  // the magnitudes of the terms, ya, share y's scalings (rho of each beam, the renormalisations);
  // ya alone is also rescaled by powers of two (exactly) when it leaves [lo, hi], counted in
  // terms_exponent: the true magnitudes are ya 2^terms_exponent exp(log_scale)
  TermVector<Scalar> ya = TermVector<Scalar>::Zero();
  ya(pair_index(left[0], left[1])) = Scalar(1);
  int terms_exponent = 0;
  // the slow path of the original per-element normalisation: exact max |y_p|, early exit on a
  // zero or non-finite vector; returns false on early exit
  auto normalise = [&](CharacteristicValue<Scalar>& early) {
    // a vector with an inf or NaN entry is reported as NaN, never as a false exact root: the
    // maximum below is not defined with NaN entries (Eigen's maxCoeff may skip them, which
    // once let a NaN vector through as an exact zero with a huge log scale)
    const Scalar norm = y.allFinite() ? y.cwiseAbs().maxCoeff() : std::numeric_limits<Scalar>::quiet_NaN();
    const bool finite = std::isfinite(norm);  // the modulus of a finite entry may overflow
    if (!finite || !(norm > Scalar(0))) {
      // an exactly zero (finite) vector is a true zero of D
      const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
      early = finite ? CharacteristicValue<Scalar>{{Complex<Scalar>(0), log_scale}, Scalar(0)}
                     : CharacteristicValue<Scalar>{{Complex<Scalar>(nan, nan), log_scale}, nan};
      return false;
    }
    y /= norm;
    if constexpr (Terms) ya /= norm;
    log_scale += log(norm);
    return true;
  };
  // [min^(1/4), min^(-1/4)] of the type: about 1e+-77 for double
  const Scalar lo = sqrt(sqrt(std::numeric_limits<Scalar>::min())), hi = Scalar(1) / lo;
  CharacteristicValue<Scalar> early;
  // identical beams (a uniform arm split at joints or masses) share the factors of their
  // compound: the square root, exps and sincos of beta are computed once per s
  const BasicBeam<Scalar>* last_beam = nullptr;
  std::optional<BeamCompound<Scalar>> last_compound;  // empty: the series branch
  BeamCompoundTerms<Scalar> last_terms;
  for (const auto& e : chain.elements()) {
    if (const auto* beam = std::get_if<BasicBeam<Scalar>>(&e)) {
      if (!last_beam || beam->length != last_beam->length || beam->EI != last_beam->EI || beam->mu != last_beam->mu) {
        last_beam = beam;
        if (beam->uses_series(s))
          last_compound.reset();
        else
          last_compound.emplace(beam->beta(s), beam->length, beam->EI);  // = compound_factors(s)
        if constexpr (Terms)
          if (last_compound) last_terms = BeamCompoundTerms<Scalar>(*last_compound);
      }
      if (!last_compound) {
        log_scale += beam->apply_compound(s, y);
        // the series form's terms: those of T's entries (C0..C3 have no cancellation there)
        if constexpr (Terms) apply_lumped_compound_terms(beam->transfer_matrix(s), ya);
      } else {
        last_compound->apply(y);
        if constexpr (Terms) last_terms.apply(ya);
        log_scale += last_compound->rho;
      }
    } else {
      if constexpr (Terms) {
        if (const auto* joint = std::get_if<BasicRotaryJoint<Scalar>>(&e)) {
          // (k_eff I + N) ya, k_eff = (k + kp) + (c + kv) s by the magnitudes of its two terms
          const Scalar k = abs(joint->stiffness + joint->position_gain) +
                           abs(joint->damping + joint->velocity_gain) * magnitude(s);
          const Scalar y1 = ya(1), y5 = ya(5);
          ya *= k;
          ya(0) += y1;
          ya(4) += y5;
        } else {
          apply_lumped_compound_terms(transfer_matrix(e, s), ya);
        }
      }
      log_scale += apply_compound(e, s, y);
    }
    // sum of |Re| + |Im|: within a factor 12 of max |y_p|, and inf or NaN if any part is
    Scalar size = 0;
    for (int p = 0; p < 6; ++p) size += abs(y(p).real()) + abs(y(p).imag());
    if (!(size >= lo && size <= hi) && !normalise(early)) return early;
    if constexpr (Terms) {
      const Scalar top = ya.maxCoeff();  // the terms are finite and >= 0 while y is finite
      if (top > hi || (top < lo && top > Scalar(0))) {
        int exponent = 0;
        std::frexp(top, &exponent);
        ya *= ldexp(Scalar(1), -exponent);
        terms_exponent += exponent;
      }
    }
  }
  // max |y_p| from the largest squared modulus: lo <= size <= hi keeps the squares in range
  Scalar largest = 0;
  for (int p = 0; p < 6; ++p) largest = std::max(largest, y(p).real() * y(p).real() + y(p).imag() * y(p).imag());
  const Scalar norm = sqrt(largest);
  const Complex<Scalar> d = y(out) / norm;
  if constexpr (!Terms) {
    return {{d, log_scale + log(norm)}, Scalar(0)};
  } else {
    // |d| <= 1; its square is exact enough unless it underflows (then hypot; detail/tolerances.hpp)
    const Scalar d2 = d.real() * d.real() + d.imag() * d.imag();
    const Scalar size = d2 > Tolerances<Scalar>::square_underflow() ? sqrt(d2) : abs(d);
    // eta = |y_out| / (ya_out 2^terms_exponent), |y_out| = |d| norm: norm <= ~hi and, where
    // ya_out >= lo, norm / ya_out <= ~hi^2 (1e154 for double) is finite, and the power of two is
    // exact (ldexp); a smaller ya_out goes through logarithms. At most 1 but for rounding.
    Scalar eta = 0;
    if (size > Scalar(0) && ya(out) >= lo)
      eta = std::min(Scalar(1), ldexp(size * (norm / ya(out)), -terms_exponent));
    else if (size > Scalar(0) && ya(out) > Scalar(0))
      eta = std::min(Scalar(1), exp(log(size) + log(norm) - log(ya(out)) -
                                    Scalar(terms_exponent) * Scalar(0.69314718055994530941723212145817657L)));
    else if (size > Scalar(0))
      eta = Scalar(1);  // no terms but a value: cannot happen in exact arithmetic
    return {{d, log_scale + log(norm)}, eta};
  }
}

}  // namespace detail

/// D(s) and its residual (CharacteristicValue::relative) by propagating the Plucker
/// coordinates of the left end's admissible 2-plane through the compound of each element
/// (detail/compound.hpp explains why this keeps full precision), and beside them the magnitudes
/// of their terms for the residual (about 1.1 times the cost of characteristic_value on Fig. 4-1).
/// Cost of the value: one 6-vector update per element; beams use one square root of s, two
/// real exps and two sincos (their growth is carried as log scales, never multiplied in),
/// shared by consecutive identical beams.
///
/// The vector is renormalised only when its size leaves [m^(1/4), m^(-1/4)], m the smallest
/// normal number (about 1e+-77 for double): one element changes it by far less than the
/// remaining ~1e230 of headroom, and floating-point
/// arithmetic is scale-invariant away from overflow and underflow, so skipping the intermediate
/// divisions changes the result by rounding only. The final normalisation by the largest minor
/// is the same as if it had been done after every element.
///
/// No scaling of the states is needed for the value or for the residual: every operation of
/// the evaluation combines quantities of one physical dimension, so a change of units (a
/// diagonal similarity of the state [-w, psi, M, V]) scales every intermediate value by a fixed
/// factor and, for power-of-two factors, changes no bit of the roots (docs/residual.md).
template <class Scalar>
CharacteristicValue<Scalar> characteristic(const BasicChain<Scalar>& chain, const Complex<Scalar>& s) {
  return detail::propagate_characteristic<true>(chain, s);
}

/// D(s) alone, the same value as characteristic(chain, s).value bit for bit, without the
/// residual's terms: what the root search evaluates.
template <class Scalar>
ScaledComplex<Scalar> characteristic_value(const BasicChain<Scalar>& chain, const Complex<Scalar>& s) {
  return detail::propagate_characteristic<false>(chain, s).value;
}

}  // namespace flexarm
