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

#include "flexarm/types.hpp"

namespace flexarm::detail {

/// The index pairs of the compound, in lexicographic order.
inline constexpr std::array<std::pair<int, int>, 6> kPairs{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// Position of pair (i, j), i < j, in kPairs.
constexpr int pair_index(int i, int j) {
  for (int p = 0; p < 6; ++p)
    if (kPairs[static_cast<std::size_t>(p)].first == i &&
        kPairs[static_cast<std::size_t>(p)].second == j)
      return p;
  return -1;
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
  using std::sqrt;
  Scalar big = 0;  // |Re| + |Im| >= |t_ij|, and inf or NaN if the entry is
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) big = std::max(big, abs(t(i, j).real()) + abs(t(i, j).imag()));
  const Scalar limit = Scalar(1) / sqrt(sqrt(std::numeric_limits<Scalar>::min()));
  if (!(big > limit)) {  // the usual case (and NaN, which then propagates as NaN)
    y = compound2(t) * y;
    return Scalar(0);
  }
  const TransferMatrix<Scalar> scaled = t / big;  // an infinite entry gives NaN, reported as such
  y = compound2(scaled) * y;
  return Scalar(2) * log(big);
}

}  // namespace flexarm::detail
