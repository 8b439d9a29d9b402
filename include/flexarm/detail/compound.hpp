// SPDX-License-Identifier: MIT
/// \file
/// \brief Second compound matrices (2x2 minors) of 4x4 transfer matrices.
///
/// Why: det P_h(s) of a chain is one 2x2 minor of P(s) = T_n ... T_1, and by Cauchy-Binet the
/// minors of a product are the product of the compounds. Propagating the 6-vector of minors
/// (the Plucker coordinates of the 2-plane of states that satisfy the left boundary condition)
/// element by element never forms the differences of cosh^2-sized terms that destroy the plain
/// product at high frequency: each beam's compound is built in closed form from
/// exp((+-1 +- i) beta), whose growth is the growth of the minors themselves.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "flexarm/detail/tolerances.hpp"
#include "flexarm/types.hpp"

namespace flexarm::detail {

/// The index pairs of the compound, in lexicographic order.
inline constexpr std::array<std::pair<int, int>, 6> kPairs{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// Position of pair (i, j), i < j, in kPairs (-1 for any other pair): j - 1 + i (5 - i) / 2,
/// in closed form (the search through kPairs was a loop at run time, once per evaluation).
constexpr int pair_index(int i, int j) {
  return (0 <= i && i < j && j <= 3) ? j - 1 + i * (5 - i) / 2 : -1;
}

/// C2(T)[P][Q] = det T([i,j],[k,l]) for P = (i,j), Q = (k,l).
template <class Derived>
Eigen::Matrix<typename Derived::Scalar, 6, 6> compound2(const Eigen::MatrixBase<Derived>& t) {
  Eigen::Matrix<typename Derived::Scalar, 6, 6> c;
  for (int p = 0; p < 6; ++p) {
    const auto [i, j] = kPairs[static_cast<std::size_t>(p)];
    for (int q = 0; q < 6; ++q) {
      const auto [k, l] = kPairs[static_cast<std::size_t>(q)];
      c(p, q) = t(i, k) * t(j, l) - t(i, l) * t(j, k);
    }
  }
  return c;
}

/// y <- C2(t) y for the T of a lumped element, returning the log of a scale factor taken out
/// of y. The minors of T are products of two entries: a point mass has m J s^4 among them,
/// which overflows for |s| beyond ~(max / (m J))^(1/4) ~ 1e77 although every entry of T is
/// finite, and the overflowed (or inf - inf = NaN) entries would make D a fake exact zero or
/// NaN. Where the largest entry a exceeds min^(-1/4) (~1e77 for double) T is divided by a
/// first: C2(T / a) = C2(T) / a^2, so the minors stay below ~1, and 2 log a goes to the log
/// scale. Below that bound the plain product is used, bit for bit as before.
template <class Scalar>
Scalar apply_lumped_compound(const TransferMatrix<Scalar>& t, CompoundVector<Scalar>& y) {
  using std::abs;
  using std::log;
  Scalar big = 0;  // |Re| + |Im| >= |t_ij|, and inf or NaN if the entry is
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) big = std::max(big, abs(t(i, j).real()) + abs(t(i, j).imag()));
  const Scalar limit = Tolerances<Scalar>::compound_entry_limit();
  if (!(big > limit)) {  // the usual case (and NaN, which then propagates as NaN)
    y = compound2(t) * y;
    return Scalar(0);
  }
  const TransferMatrix<Scalar> scaled = t / big;  // an infinite entry gives NaN, reported as such
  y = compound2(scaled) * y;
  return Scalar(2) * log(big);
}

// --- the magnitudes of the terms (the residual of CharacteristicValue, docs/residual.md) ----

/// The magnitudes of the terms of the propagated minors: a real 6-vector that goes through the
/// same steps as the Plucker vector with every factor replaced by its magnitude and every
/// subtraction by an addition (a running error bound, Higham, Accuracy and Stability of
/// Numerical Algorithms, sec. 3.3). Complex magnitudes are |Re| + |Im|, which is
/// submultiplicative (|ab| <= |a| |b|) and scales with a real positive factor, so the vector
/// transforms with a change of units exactly as the minors do.
template <class Scalar>
using TermVector = Eigen::Matrix<Scalar, 6, 1>;

/// |Re z| + |Im z|: within sqrt(2) of |z|, and bounds it from above.
template <class Scalar>
Scalar magnitude(const Complex<Scalar>& z) {
  using std::abs;
  return abs(z.real()) + abs(z.imag());
}

/// ya <- |C2|(ta) ya with |C2|(ta)[(i,j),(k,l)] = ta_ik ta_jl + ta_il ta_jk: the magnitudes of
/// the two products that form each minor of a T whose entries have magnitudes ta (the terms of
/// compound2(t) * y and of apply_compound2(t, y) alike).
template <class Scalar>
void apply_compound2_terms(const Eigen::Matrix<Scalar, 4, 4>& ta, TermVector<Scalar>& ya) {
  Scalar z[4][4];
  for (int i = 0; i < 4; ++i) {
    z[i][0] = ta(i, 1) * ya(0) + ta(i, 2) * ya(1) + ta(i, 3) * ya(2);
    z[i][1] = ta(i, 0) * ya(0) + ta(i, 2) * ya(3) + ta(i, 3) * ya(4);
    z[i][2] = ta(i, 0) * ya(1) + ta(i, 1) * ya(3) + ta(i, 3) * ya(5);
    z[i][3] = ta(i, 0) * ya(2) + ta(i, 1) * ya(4) + ta(i, 2) * ya(5);
  }
  for (int p = 0; p < 6; ++p) {
    const auto [i, l] = kPairs[static_cast<std::size_t>(p)];
    ya(p) = z[i][0] * ta(l, 0) + z[i][1] * ta(l, 1) + z[i][2] * ta(l, 2) + z[i][3] * ta(l, 3);
  }
}

/// The terms of apply_lumped_compound(t, y): the same scaling by the largest entry where it
/// applies, so that ya and y keep one common scale.
template <class Scalar>
void apply_lumped_compound_terms(const TransferMatrix<Scalar>& t, TermVector<Scalar>& ya) {
  Eigen::Matrix<Scalar, 4, 4> ta;
  Scalar big = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      ta(i, j) = magnitude(t(i, j));
      big = std::max(big, ta(i, j));
    }
  const Scalar limit = Tolerances<Scalar>::compound_entry_limit();
  if (big > limit) ta /= big;
  apply_compound2_terms(ta, ya);
}

/// The terms of a beam's exponential-form compound (BeamCompound in beam_functions.hpp; BC is
/// that type, after its complete()): the magnitudes of its factors, and apply() written out as BeamCompound::apply
/// with every product and sum replaced by one of magnitudes (a factor 1 +- i counts as 2).
/// Like the value, the terms carry exp(-rho).
template <class Scalar>
struct BeamCompoundTerms {
  Scalar e0 = 0, e2 = 0, e3 = 0, e5 = 0, e14_4 = 0;
  Scalar in0 = 0, in1 = 0, in23 = 0, in4 = 0, in5 = 0, out0 = 0, out1 = 0, out23 = 0, out4 = 0, out5 = 0;

  BeamCompoundTerms() = default;
  template <class BC>
  explicit BeamCompoundTerms(const BC& c)
      : e0(magnitude(c.e0)), e2(magnitude(c.e2)), e3(magnitude(c.e3)), e5(magnitude(c.e5)), e14_4(c.e14_4),
        in0(magnitude(c.in(0))), in1(magnitude(c.in(1))), in23(magnitude(c.in(2))), in4(magnitude(c.in(4))),
        in5(magnitude(c.in(5))), out0(magnitude(c.out(0))), out1(magnitude(c.out(1))), out23(magnitude(c.out(2))),
        out4(magnitude(c.out(4))), out5(magnitude(c.out(5))) {}

  void apply(TermVector<Scalar>& ya) const {
    const Scalar a0 = ya(0) * in0, a1 = ya(1) * in1, a4 = ya(4) * in4, a5 = ya(5) * in5;
    const Scalar a23 = (ya(2) + ya(3)) * in23;                  // a_sum and a_diff alike
    const Scalar x = Scalar(2) * (a0 + a5) + Scalar(2) * a23;  // x and iy
    const Scalar p = Scalar(2) * (a4 + a1);                     // p and q
    const Scalar z05 = (p + x) * (e0 + e5), z23 = (x + p) * (e2 + e3);
    const Scalar w = Scalar(2) * (a23 + a0 + a5) * e14_4;  // z1 + z4
    const Scalar g = Scalar(2) * (z05 + z23);              // g and h
    ya(0) = (g + w) * out0;
    ya(1) = (z23 + z05) * out1;
    ya(2) = (g + w) * out23;
    ya(3) = (g + w) * out23;
    ya(4) = (z05 + z23) * out4;
    ya(5) = (g + w) * out5;
  }
};

}  // namespace flexarm::detail
