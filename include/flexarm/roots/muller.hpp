// SPDX-License-Identifier: MIT
/// \file
/// \brief Muller's method for one complex root of an analytic function, with a secant fallback.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

template <class Scalar>
struct MullerOptions {
  /// Converged when a step is below relative_tolerance * |s| + absolute_tolerance.
  /// 1e-13: three digits above double rounding, so noise in f cannot block convergence.
  Scalar relative_tolerance = Scalar(1e-13);
  Scalar absolute_tolerance = Scalar(0);
  int max_iterations = 80;
  /// Largest step (0 = no limit): keeps the iteration near its starting point, so a search
  /// that seeds it densely finds nearby roots rather than wandering to distant ones.
  Scalar max_step = Scalar(0);
  /// Largest distance of an iterate from the starting point x2 (0 = no limit): an iteration that
  /// leaves this disc stops as diverged at once, so a search whose seeds each cover their own
  /// neighbourhood spends no evaluations on a run that has wandered off to another seed's roots.
  Scalar max_distance = Scalar(0);
};

template <class Scalar>
struct MullerResult {
  Complex<Scalar> root;
  Status status = Status::failed;
  int iterations = 0;
  Scalar last_step = std::numeric_limits<Scalar>::infinity();
};

/// Muller's iteration (quadratic interpolation through the last three iterates, the root of the
/// parabola nearest the newest iterate). f maps Complex<Scalar> to ScaledComplex<Scalar>; the
/// three values are brought to a common scale before the divided differences, so f may be of any
/// magnitude. Where the parabola degenerates, a secant step is taken.
/// Stopping rules: |step| <= relative_tolerance |s| + absolute_tolerance (converged); f(s) == 0
/// exactly (converged); once |step| < 1e-9 |s|, a step that fails to shrink means rounding noise
/// has been reached (converged); non-finite values (failed); an iterate beyond max_distance of
/// x2 (diverged); max_iterations (max_iterations).
template <class Scalar, class F>
MullerResult<Scalar> muller(F&& f, Complex<Scalar> x0, Complex<Scalar> x1, Complex<Scalar> x2,
                            const MullerOptions<Scalar>& options = {}) {
  using std::abs;
  using std::exp;
  using std::sqrt;
  using C = Complex<Scalar>;
  ScaledComplex<Scalar> g0 = f(x0), g1 = f(x1), g2 = f(x2);
  const C start = x2;
  MullerResult<Scalar> result;
  Scalar previous_step = std::numeric_limits<Scalar>::infinity();
  for (int it = 1; it <= options.max_iterations; ++it) {
    result.iterations = it;
    if (g2.mantissa == C(0)) {
      result.root = x2;
      result.status = Status::converged;
      result.last_step = 0;
      return result;
    }
    const Scalar top = std::max({g0.log_scale, g1.log_scale, g2.log_scale});
    const C f0 = g0.mantissa * exp(g0.log_scale - top);
    const C f1 = g1.mantissa * exp(g1.log_scale - top);
    const C f2 = g2.mantissa * exp(g2.log_scale - top);
    const C h1 = x1 - x0, h2 = x2 - x1;
    C step;
    if (h1 == C(0) || h2 == C(0) || h1 + h2 == C(0)) {
      result.root = x2;
      result.status = Status::stalled;
      return result;
    }
    const C d1 = (f1 - f0) / h1, d2 = (f2 - f1) / h2;
    const C a = (d2 - d1) / (h2 + h1);
    const C b = a * h2 + d2;
    const C disc = sqrt(b * b - Scalar(4) * a * f2);
    const C den = abs(b + disc) >= abs(b - disc) ? b + disc : b - disc;
    if (den != C(0))
      step = Scalar(-2) * f2 / den;
    else if (d2 != C(0))
      step = -f2 / d2;  // secant fallback
    else
      step = h2;  // flat: move on and hope for curvature
    if (options.max_step > Scalar(0) && abs(step) > options.max_step)
      step *= options.max_step / abs(step);
    const C x3 = x2 + step;
    const Scalar size = abs(step);
    if (!detail::is_finite(abs(x3))) {
      result.root = x2;
      result.status = Status::failed;
      return result;
    }
    if (options.max_distance > Scalar(0) && abs(x3 - start) > options.max_distance) {
      result.root = x2;
      result.status = Status::diverged;
      return result;
    }
    x0 = x1;
    g0 = g1;
    x1 = x2;
    g1 = g2;
    x2 = x3;
    g2 = f(x2);
    if (!detail::is_finite(abs(g2.mantissa)) ||
        !detail::is_finite(g2.log_scale)) {
      result.root = x1;
      result.status = Status::failed;
      return result;
    }
    result.root = x2;
    result.last_step = size;
    const Scalar scale = abs(x2);
    if (size <= options.relative_tolerance * scale + options.absolute_tolerance) {
      result.status = Status::converged;
      return result;
    }
    if (size < Scalar(1e-9) * scale && size >= previous_step) {
      result.status = Status::converged;  // at the rounding-noise floor of f
      return result;
    }
    previous_step = size;
  }
  result.status = Status::max_iterations;
  return result;
}

}  // namespace flexarm
