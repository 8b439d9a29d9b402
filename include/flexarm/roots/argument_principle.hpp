// SPDX-License-Identifier: MIT
/// \file
/// \brief Counting the zeros of an analytic function inside a disc by the argument principle.
#pragma once

#include <cmath>
#include <vector>

#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

template <class Scalar>
struct RootCount {
  int count = 0;          ///< zeros inside the contour, with multiplicity
  bool reliable = false;  ///< false if the contour could not be resolved (a zero on it)
  int evaluations = 0;
};

template <class Scalar>
struct RootCountOptions {
  /// Largest phase change accepted between neighbouring samples; the count is exact when no
  /// true change between samples exceeds pi, and pi/4 leaves a wide margin.
  Scalar max_phase_step = Scalar(0.7853981633974483);
  int initial_samples = 32;
  int max_depth = 40;  ///< bisections of one interval before declaring a zero on the contour
};

/// Number of zeros of f inside the disc |s - center| < radius, from the winding of arg f along
/// the circle. The phase is tracked with adaptive bisection wherever it changes by more than
/// max_phase_step between samples. f returns ScaledComplex (only the mantissa's phase is used,
/// the positive scale factor does not change it).
///
/// conjugate_symmetric: f(conj s) = conj f(s) and the centre is real, so the winding over the
/// whole circle is twice that over the upper half (half the evaluations).
template <class Scalar, class F>
RootCount<Scalar> count_roots_in_disc(F&& f, Complex<Scalar> center, Scalar radius,
                                      bool conjugate_symmetric,
                                      const RootCountOptions<Scalar>& options = {}) {
  using std::abs;
  using std::arg;
  using std::cos;
  using std::sin;
  using C = Complex<Scalar>;
  const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
  const Scalar span = conjugate_symmetric ? pi : Scalar(2) * pi;
  RootCount<Scalar> out;
  auto at = [&](Scalar t) {
    ++out.evaluations;
    return f(center + radius * C(cos(t), sin(t))).mantissa;
  };
  struct Node {
    Scalar t;
    C v;
  };
  std::vector<Node> stack;
  const int n = options.initial_samples;
  Scalar winding = 0;
  bool ok = true;
  C prev_v = at(Scalar(0));
  if (prev_v == C(0)) return out;
  for (int k = 1; k <= n && ok; ++k) {
    const Scalar t0 = span * Scalar(k - 1) / Scalar(n), t1 = span * Scalar(k) / Scalar(n);
    // depth-first refinement of [t0, t1]
    struct Interval {
      Scalar a, b;
      C va, vb;
      int depth;
    };
    std::vector<Interval> work{{t0, t1, prev_v, at(t1), 0}};
    if (work.back().vb == C(0)) return out;
    const C end_v = work.back().vb;
    while (!work.empty()) {
      Interval iv = work.back();
      work.pop_back();
      const Scalar d = arg(iv.vb / iv.va);
      if (abs(d) <= options.max_phase_step) {
        winding += d;
        continue;
      }
      if (iv.depth >= options.max_depth) {
        ok = false;
        break;
      }
      const Scalar m = (iv.a + iv.b) / 2;
      const C vm = at(m);
      if (vm == C(0) || !detail::is_finite(abs(vm))) {
        ok = false;
        break;
      }
      // push the right half first so that the left half is processed first (in order)
      work.push_back({m, iv.b, vm, iv.vb, iv.depth + 1});
      work.push_back({iv.a, m, iv.va, vm, iv.depth + 1});
    }
    prev_v = end_v;
  }
  if (!ok) return out;
  Scalar total = conjugate_symmetric ? Scalar(2) * winding : winding;
  const Scalar turns = total / (Scalar(2) * pi);
  out.count = static_cast<int>(std::lround(static_cast<double>(turns)));
  // with conjugate symmetry f is real on the axis, so the half winding is a multiple of pi
  // a negative count is impossible for an analytic f: the contour was under-sampled
  out.reliable = abs(turns - Scalar(out.count)) < Scalar(0.1) && out.count >= 0;
  return out;
}

}  // namespace flexarm
