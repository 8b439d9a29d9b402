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

#include <array>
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

}  // namespace flexarm::detail
