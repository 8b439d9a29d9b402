// SPDX-License-Identifier: MIT
/// \file
/// \brief The clamped-actuator natural frequency: the first eigenvalue of the exact model.
#pragma once

#include <cmath>
#include <string>

#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"
#include "flexarm/sizing/problem.hpp"

namespace flexarm {

/// The clamped-actuator natural frequency: |s| of the first eigenvalue of the exact model.
template <class Scalar>
struct BasicNaturalFrequency {
  Scalar value = 0;          ///< |s_1| (rad/s)
  Complex<Scalar> root{0};   ///< s_1 (upper half plane)
  bool certified = false;    ///< the argument principle confirmed the root count
  Status status = Status::failed;
  std::string message;
};

using NaturalFrequency = BasicNaturalFrequency<double>;

/// The first eigenvalue of a chain by the exact transfer-matrix model (roots/search.hpp).
template <class Scalar>
BasicNaturalFrequency<Scalar> clamped_frequency(const BasicChain<Scalar>& chain,
                                                const BasicSizingOptions<Scalar>& options = {}) {
  using std::abs;
  BasicNaturalFrequency<Scalar> f;
  const auto roots = find_eigenvalues(chain, options.roots);
  f.certified = roots.certified;
  f.status = roots.status;
  f.message = roots.message;
  if (roots.roots.empty()) {
    f.status = Status::failed;
    return f;
  }
  // ordered by |s| with conjugates adjacent: take the upper member of the first pair
  Complex<Scalar> s = roots.roots.front().value;
  if (roots.roots.size() > 1 && roots.roots[1].value.imag() > s.imag() &&
      abs(abs(roots.roots[1].value) - abs(s)) <= RootOrder<Scalar>::conjugate_tolerance() * abs(s))
    s = roots.roots[1].value;
  f.root = s;
  f.value = abs(s);
  return f;
}

}  // namespace flexarm
