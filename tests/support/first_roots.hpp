// SPDX-License-Identifier: MIT
/// \file
/// \brief The first n eigenvalues of a chain as an Eigen vector (the input of build_modal_model).
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "flexarm/roots/search.hpp"

namespace flexarm::testing {

/// The n eigenvalues of smallest magnitude, in find_eigenvalues' order (conjugates adjacent).
template <class Scalar>
Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> first_roots(const BasicChain<Scalar>& chain, int n) {
  RootSearchOptions<Scalar> options;
  options.count = n;
  const auto roots = find_eigenvalues(chain, options);
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> l(n);
  for (int k = 0; k < n; ++k) l(k) = roots.roots.at(static_cast<std::size_t>(k)).value;
  return l;
}

}  // namespace flexarm::testing
