// SPDX-License-Identifier: MIT
/// \file
/// \brief The order of eigenvalue lists and the pairing of conjugates, defined once.
///
/// Every list of eigenvalues, targets or poles in flexarm is ordered by magnitude, ties broken
/// by the imaginary part (so the lower member of a conjugate pair comes first), and two values
/// are conjugates when they agree to RootOrder::conjugate_tolerance() relative to their
/// magnitude. The search stores one member of a pair and conjugates it, so its pairs are exact;
/// the tolerance serves values that went through arithmetic (targets, fitted or placed poles).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "flexarm/types.hpp"

namespace flexarm {

template <class Scalar>
struct RootOrder {
  /// Relative distance below which z and conj(w) are taken as one pair: far above the rounding
  /// of a few operations on the value (~1e-15), far below any physical separation of modes.
  static constexpr Scalar conjugate_tolerance() { return Scalar(1e-9); }

  /// a before b: smaller |s| first, then smaller Im s.
  static bool before(const Complex<Scalar>& a, const Complex<Scalar>& b) {
    using std::abs;
    const Scalar ma = abs(a), mb = abs(b);
    return ma != mb ? ma < mb : a.imag() < b.imag();
  }

  /// True when a and b are a conjugate pair (a non-real value and, to the tolerance, its conjugate).
  static bool conjugates(const Complex<Scalar>& a, const Complex<Scalar>& b) {
    using std::abs;
    const Scalar scale = std::max(abs(a), abs(b));
    return !is_real(a) && abs(a - std::conj(b)) <= conjugate_tolerance() * scale;
  }

  /// True when Im z is zero to the tolerance (a real eigenvalue or target).
  static bool is_real(const Complex<Scalar>& z) {
    using std::abs;
    return abs(z.imag()) <= conjugate_tolerance() * abs(z);
  }

  /// True when a and b are the same value to the tolerance.
  static bool same(const Complex<Scalar>& a, const Complex<Scalar>& b) {
    using std::abs;
    return abs(a - b) <= conjugate_tolerance() * std::max(abs(a), abs(b));
  }
};

/// Sorts values in the order of RootOrder.
template <class Scalar>
void sort_roots(std::vector<Complex<Scalar>>& values) {
  std::sort(values.begin(), values.end(), &RootOrder<Scalar>::before);
}

/// The values with every non-real value's conjugate added (unless already present), sorted.
template <class Scalar>
std::vector<Complex<Scalar>> complete_conjugates(const std::vector<Complex<Scalar>>& values) {
  std::vector<Complex<Scalar>> out;
  const auto has = [&out](const Complex<Scalar>& z) {
    return std::any_of(out.begin(), out.end(), [&](const Complex<Scalar>& o) { return RootOrder<Scalar>::same(o, z); });
  };
  for (const auto& v : values) {
    if (!has(v)) out.push_back(v);
    if (v.imag() != Scalar(0) && !has(std::conj(v))) out.push_back(std::conj(v));
  }
  sort_roots(out);
  return out;
}

/// partner[j]: the index of the conjugate of values[j] in the list, or -1 for a real value or
/// a value without its conjugate. Each index is paired at most once.
template <class Scalar>
std::vector<int> conjugate_partners(const std::vector<Complex<Scalar>>& values) {
  const std::size_t n = values.size();
  std::vector<int> partner(n, -1);
  for (std::size_t j = 0; j < n; ++j) {
    if (partner[j] >= 0 || RootOrder<Scalar>::is_real(values[j])) continue;
    for (std::size_t k = j + 1; k < n; ++k)
      if (partner[k] < 0 && RootOrder<Scalar>::conjugates(values[j], values[k])) {
        partner[j] = static_cast<int>(k);
        partner[k] = static_cast<int>(j);
        break;
      }
  }
  return partner;
}

/// Reorders each adjacent conjugate pair of a sorted list so that its Im s > 0 member comes
/// first (the order of reports, which list modes by their upper member). `value` maps an
/// element to its complex value.
template <class Scalar, class T, class Value>
void upper_member_first(std::vector<T>& list, Value value) {
  for (std::size_t i = 0; i + 1 < list.size(); ++i) {
    if (RootOrder<Scalar>::conjugates(value(list[i]), value(list[i + 1]))) {
      if (value(list[i]).imag() < Scalar(0)) std::swap(list[i], list[i + 1]);
      ++i;
    }
  }
}

}  // namespace flexarm
