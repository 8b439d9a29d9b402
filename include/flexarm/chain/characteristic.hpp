// SPDX-License-Identifier: MIT
/// \file
/// \brief P(s), P_h(s) and det P_h(s) (eqs. 7-8): the plain product and the stable compound form.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <optional>
#include <type_traits>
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

/// The e with 2^(e-1) <= x < 2^e for a positive finite normal x (std::frexp's exponent; for
/// double read from the bits, which the compiler keeps inline; 0 and subnormals give -1022 there).
template <class Scalar>
inline int binary_exponent(Scalar x) {
  if constexpr (std::is_same_v<Scalar, double> && std::numeric_limits<double>::is_iec559) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    return static_cast<int>((bits >> 52) & 0x7ff) - 1022;
  } else {
    int e = 0;
    std::frexp(x, &e);
    return e;
  }
}

/// z 2^k for -1022 <= k <= 1023 (std::ldexp; for double a product by 2^k built from the bits,
/// exact where the result is normal, as ldexp is).
template <class Scalar>
inline Complex<Scalar> scale_by_power_of_two(const Complex<Scalar>& z, int k) {
  if constexpr (std::is_same_v<Scalar, double> && std::numeric_limits<double>::is_iec559) {
    const std::uint64_t bits = static_cast<std::uint64_t>(1023 + k) << 52;
    double f = 0;
    std::memcpy(&f, &bits, sizeof f);
    return {z.real() * f, z.imag() * f};
  } else {
    using std::ldexp;
    return {ldexp(z.real(), k), ldexp(z.imag(), k)};
  }
}

/// The sum of |Re| + |Im| of the entries of y (within a factor 12 of max |y_p|, and inf or NaN
/// if any part is), summed as a tree: the plain left-to-right sum was a chain of 11 dependent
/// additions after every element, a tenth of a Fig. 4-1 evaluation.
template <class Scalar>
inline Scalar size_of(const CompoundVector<Scalar>& y) {
  using std::abs;
  Scalar part[6];
  for (int p = 0; p < 6; ++p) part[p] = abs(y(p).real()) + abs(y(p).imag());
  return ((part[0] + part[1]) + (part[2] + part[3])) + (part[4] + part[5]);
}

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
  // copied from a table of the six unit vectors: Zero() then one entry (or any loop of zeros, and
  // a default-constructed BeamCompound or std::optional of one) is compiled to a memset, a
  // `rep stos` whose start-up cost was ~15% of a Fig. 4-1 evaluation
  const int first_pair = pair_index(left[0], left[1]);
  static const std::array<CompoundVector<Scalar>, 6> units = [] {
    std::array<CompoundVector<Scalar>, 6> u;
    for (int p = 0; p < 6; ++p) u[static_cast<std::size_t>(p)] = CompoundVector<Scalar>::Unit(p);
    return u;
  }();
  CompoundVector<Scalar> y = units[static_cast<std::size_t>(first_pair)];
  Scalar log_scale = 0;
  // the magnitudes of the terms, ya, share y's scalings (rho of each beam, the renormalisations);
  // ya alone is also rescaled by powers of two (exactly) when it leaves [lo, hi], counted in
  // terms_exponent: the true magnitudes are ya 2^terms_exponent exp(log_scale)
  TermVector<Scalar> ya;
  int terms_exponent = 0;
  if constexpr (Terms) {
    for (int p = 0; p < 6; ++p) ya(p) = p == first_pair ? Scalar(1) : Scalar(0);
  }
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
  const Scalar lo = Tolerances<Scalar>::compound_range_low(), hi = Scalar(1) / lo;
  CharacteristicValue<Scalar> early;
  // identical beams (a uniform arm split at joints or masses) share the factors of their
  // compound: the square root, exps and sincos of beta are computed once per s
  // the factors live in raw storage (constructed in place when a beam needs them; both types are
  // trivially destructible): no zeroing of ~360 bytes per call
  static_assert(std::is_trivially_destructible_v<BeamCompound<Scalar>> &&
                std::is_trivially_destructible_v<BeamCompoundTerms<Scalar>>);
  const BasicBeam<Scalar>* last_beam = nullptr;
  alignas(BeamCompound<Scalar>) unsigned char compound_storage[sizeof(BeamCompound<Scalar>)];
  alignas(BeamCompoundTerms<Scalar>) unsigned char terms_storage[sizeof(BeamCompoundTerms<Scalar>)];
  const BeamCompoundTerms<Scalar>* last_terms = nullptr;
  // whether y holds the scaled coordinates r of last_compound (y = C2(Q) r, BeamCompound::leave):
  // an identical beam or a joint after a beam acts on r directly, anything else needs y
  bool scaled = false;
  bool complete = false;  // whether last_compound->complete() was called
  BeamCompound<Scalar>* last_compound = nullptr;  // null: the series branch
  auto leave = [&] {
    if (!complete) last_compound->complete();
    complete = true;
    last_compound->leave(y);
  };
  // y is still the unit vector e_(first_pair) before the first element
  bool first = true;
  for (const auto& e : chain.elements()) {
    const auto* beam = std::get_if<BasicBeam<Scalar>>(&e);
    if (beam && beam->damping_time != Scalar(0)) {
      // a damped beam (EI (1 + c s)) takes its own compound, scalings by 1 + c s included, and
      // shares no factors: the fast path below is the undamped beam's
      if (scaled) leave();
      scaled = false;
      last_beam = nullptr;
      if constexpr (Terms) {
        if (beam->uses_series(s)) {
          apply_lumped_compound_terms(beam->transfer_matrix(s), ya);
        } else {  // the terms of the undamped form, between the magnitudes of the scalings
          const Scalar d = abs(beam->loss_factor(s));
          for (int p = 1; p < 5; ++p) ya(p) /= d;
          ya(5) /= d * d;
          BeamCompoundTerms<Scalar>(beam->compound_factors(s)).apply(ya);
          for (int p = 1; p < 5; ++p) ya(p) *= d;
          ya(5) *= d * d;
        }
      }
      log_scale += beam->apply_compound(s, y);
    } else if (beam) {
      const bool same = last_beam && beam->length == last_beam->length && beam->EI == last_beam->EI &&
                        beam->mu == last_beam->mu;
      if (scaled && same) {
        last_compound->apply_scaled(y);
      } else {
        if (scaled) leave();
        scaled = false;
        if (!same) {
          last_beam = beam;
          if (beam->uses_series(s)) {
            last_compound = nullptr;
          } else {  // compound_factors(s) without the diagonals (complete() when needed)
            const Complex<Scalar> root = sqrt_minus_i(s);
            const Scalar scale = beam->wavenumber_scale();
            last_compound = ::new (static_cast<void*>(compound_storage)) BeamCompound<Scalar>(
                (beam->length * scale) * root, scale * root, beam->EI, true);  // beta, kappa
            complete = false;
            if constexpr (Terms) {
              last_compound->complete();
              complete = true;
              last_terms = ::new (static_cast<void*>(terms_storage)) BeamCompoundTerms<Scalar>(*last_compound);
            }
          }
        }
        if (last_compound) {
          if (first) {
            last_compound->apply_unit_to_scaled(first_pair, y);
          } else {
            if (!complete) last_compound->complete();
            complete = true;
            last_compound->apply_to_scaled(y);
          }
          scaled = true;
        }
      }
      if (!last_compound) {
        log_scale += beam->apply_compound(s, y);
        // the series form's terms: those of T's entries (C0..C3 have no cancellation there)
        if constexpr (Terms) apply_lumped_compound_terms(beam->transfer_matrix(s), ya);
      } else {
        if constexpr (Terms) last_terms->apply(ya);
        log_scale += last_compound->rho;
      }
    } else {
      const auto* joint = std::get_if<BasicRotaryJoint<Scalar>>(&e);
      if constexpr (Terms) {
        if (joint) {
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
      if (scaled && joint) {
        last_compound->apply_joint_scaled(joint->effective_stiffness(s), y);
      } else {
        if (scaled) leave();
        scaled = false;
        log_scale += apply_compound(e, s, y);
      }
    }
    first = false;
    const Scalar size = size_of(y);
    if (!(size >= lo && size <= hi)) {
      // a beam's compound is nonsingular and y was not zero before it: a zero vector after a
      // beam is underflow of its factors (at |beta| ~ 1e60 and beyond, 1 / kappa^5 -> 0), not a
      // zero of D; reported as NaN, never as a false exact root
      if (size == Scalar(0) && std::holds_alternative<BasicBeam<Scalar>>(e)) {
        const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
        return {{Complex<Scalar>(nan, nan), log_scale}, nan};
      }
      if (!normalise(early)) return early;
    }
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
  // the mantissa is y_out / 2^e with 2^(e-1) <= |Re| + |Im| of y_out < 2^e (for y_out = 0 or
  // subnormal, e is that of the smallest normal number): an exact scaling, so
  // |mantissa| < 1, and e ln 2 goes to the log scale (no square root, division or logarithm; a
  // power-of-two change of units shifts e and leaves the mantissa's bits alone)
  Complex<Scalar> y_out = scaled ? last_compound->leave_entry(y, out) : y(out);
  Scalar out_size = magnitude(y_out);
  if (scaled && !(out_size <= hi)) {  // C2(Q)'s entry took it beyond hi (or to inf): rescale r first
    if (!normalise(early)) return early;
    y_out = last_compound->leave_entry(y, out);
    out_size = magnitude(y_out);
  }
  if (!(out_size <= std::numeric_limits<Scalar>::max())) {  // that entry of C2(Q) itself overflows: NaN, never a false root
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    return {{Complex<Scalar>(nan, nan), log_scale}, nan};
  }
  // out_size is at most about hi (2^256 for double), and -e within the fast range of
  // scale_by_power_of_two, except after a rescaling of r above: there ldexp
  int e = 0;
  Complex<Scalar> d;
  if (out_size <= hi) {
    e = binary_exponent(out_size);
    d = scale_by_power_of_two(y_out, -e);
  } else {
    std::frexp(out_size, &e);
    d = Complex<Scalar>(ldexp(y_out.real(), -e), ldexp(y_out.imag(), -e));
  }
  const Scalar value_log = log_scale + Scalar(e) * Scalar(0.69314718055994530941723212145817657L);
  if constexpr (!Terms) {
    return {{d, value_log}, Scalar(0)};
  } else {
    // |d| < 1; its square is exact enough unless it underflows (then hypot; detail/tolerances.hpp)
    const Scalar d2 = d.real() * d.real() + d.imag() * d.imag();
    const Scalar d_size = d2 > Tolerances<Scalar>::square_underflow() ? sqrt(d2) : abs(d);
    // eta = |y_out| / (ya_out 2^terms_exponent), |y_out| = |d| 2^e: where ya_out >= lo,
    // |d| / ya_out <= 1 / lo (1e77 for double) is finite, and the power of two is exact
    // (ldexp); a smaller ya_out goes through logarithms. At most 1 but for rounding.
    Scalar eta = 0;
    if (d_size > Scalar(0) && ya(out) >= lo)
      eta = std::min(Scalar(1), ldexp(d_size / ya(out), e - terms_exponent));
    else if (d_size > Scalar(0) && ya(out) > Scalar(0))
      eta = std::min(Scalar(1), exp(log(d_size) - log(ya(out)) +
                                    Scalar(e - terms_exponent) * Scalar(0.69314718055994530941723212145817657L)));
    else if (d_size > Scalar(0))
      eta = Scalar(1);  // no terms but a value: cannot happen in exact arithmetic
    return {{d, value_log}, eta};
  }
}

}  // namespace detail

/// D(s) and its residual (CharacteristicValue::relative) by propagating the Plucker
/// coordinates of the left end's admissible 2-plane through the compound of each element
/// (detail/compound.hpp explains why this keeps full precision), and beside them the magnitudes
/// of their terms for the residual (about 1.3 times the cost of characteristic_value on Fig. 4-1).
/// Cost of the value: one 6-vector update per element, nothing allocated; beams use one square
/// root of s, two real exps and two inline sincos (one of each on the imaginary axis, where beta
/// is real; their growth is carried as log scales, never multiplied in), shared by consecutive
/// identical beams. Between a beam and the next element the vector stays in the beam's scaled
/// coordinates (detail::BeamCompound::apply_to_scaled) while that element is a joint or an
/// identical beam, which act on them directly: the diagonal scalings by powers of kappa are
/// applied only where the chain changes beam (the Fig. 4-1 chain needs two entries of them in all).
///
/// The vector is renormalised only when its size leaves [m^(1/4), m^(-1/4)], m the smallest
/// normal number (about 1e+-77 for double): one element changes it by far less than the
/// remaining ~1e230 of headroom, and floating-point
/// arithmetic is scale-invariant away from overflow and underflow, so skipping the intermediate
/// divisions changes the result by rounding only. The value is returned as the minor divided by
/// a power of two near its own size (exact), the exponent going into the log scale: the same as
/// if the vector had been normalised after every element but for rounding, and no division,
/// square root or logarithm at the end.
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
