// SPDX-License-Identifier: MIT
/// \file
/// \brief Closed-form reference roots of beam frequency equations, solved in long double.
///
/// Independent of the library: each frequency equation is written here from the textbook
/// derivation (w = A cosh bx + B sinh bx + C cos bx + D sin bx, x = z/L, b = beta, boundary
/// conditions applied by hand), divided by cosh b so that no term grows (no cancellation of
/// cosh-sized terms), and solved by bracketing plus safeguarded Newton in long double.
/// With b a root, the eigenvalues are s = +-i omega, omega = b^2 sqrt(EI/mu) / L^2.
#pragma once

#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace flexarm_test {

using Real = long double;
using ComplexL = std::complex<long double>;

inline constexpr Real kPi = 3.14159265358979323846264338327950288L;

/// One root of f in [lo, hi], where f(lo) and f(hi) differ in sign: Newton steps (derivative by
/// central differences, whose O(h^2) error only slows Newton, it does not move the root) that
/// fall back to bisection whenever a step leaves the bracket. Stops when the bracket or the
/// step is at long-double rounding (a few 1e-19 relative).
inline Real bracketed_newton(const std::function<Real(Real)>& f, Real lo, Real hi) {
  using std::abs;
  Real flo = f(lo), fhi = f(hi);
  if (flo == 0) return lo;
  if (fhi == 0) return hi;
  if ((flo > 0) == (fhi > 0)) throw std::logic_error("bracketed_newton: no sign change");
  const Real eps = std::numeric_limits<Real>::epsilon();
  Real x = (lo + hi) / 2;
  for (int it = 0; it < 200; ++it) {
    const Real fx = f(x);
    if (fx == 0) return x;
    if ((fx > 0) == (flo > 0)) {
      lo = x;
      flo = fx;
    } else {
      hi = x;
    }
    const Real h = Real(1e-6) * (1 + abs(x));
    const Real df = (f(x + h) - f(x - h)) / (2 * h);
    Real next = x - fx / df;
    if (!(next > lo && next < hi)) next = (lo + hi) / 2;  // outside the bracket: bisect
    const Real step = abs(next - x);
    x = next;
    if (step <= 4 * eps * abs(x) || hi - lo <= 4 * eps * abs(x)) return x;
  }
  return x;
}

/// The first `count` roots of f in (start, infinity), found by scanning with `step` for sign
/// changes (the cancellation-free forms below are smooth and O(1)-bounded between roots about
/// pi apart, so a step of 0.01 cannot straddle two roots) and refined by bracketed_newton.
inline std::vector<Real> positive_roots(const std::function<Real(Real)>& f, int count, Real start = Real(0.05),
                                        Real step = Real(0.01)) {
  std::vector<Real> roots;
  Real a = start, fa = f(a);
  while (static_cast<int>(roots.size()) < count) {
    const Real b = a + step, fb = f(b);
    if (fb == 0 || (fa > 0) != (fb > 0)) roots.push_back(bracketed_newton(f, a, b));
    a = b;
    fa = fb;
    if (fb == 0) {  // step past an exact zero so that it is not found twice
      a = b + step / 2;
      fa = f(a);
    }
  }
  return roots;
}

/// Frequency equations of a uniform beam, divided by cosh b (b = beta L = the root).
namespace frequency_equation {
/// clamped-free: 1 + cosh b cos b = 0.
inline Real clamped_free(Real b) { return std::cos(b) + 1 / std::cosh(b); }
/// free-free and clamped-clamped: 1 - cosh b cos b = 0.
inline Real free_free(Real b) { return std::cos(b) - 1 / std::cosh(b); }
/// pinned-free and clamped-pinned: tan b = tanh b, i.e. sin b cosh b - cos b sinh b = 0.
inline Real pinned_free(Real b) { return std::sin(b) - std::cos(b) * std::tanh(b); }
/// sliding-free and sliding-clamped: tan b = -tanh b. Sliding (psi = V = 0) at x = 0 leaves
/// w = A cosh bx + C cos bx; free at x = 1 needs A cosh b = C cos b and A sinh b = -C sin b,
/// so sin b cosh b + cos b sinh b = 0.
inline Real sliding_free(Real b) { return std::sin(b) + std::cos(b) * std::tanh(b); }

/// Cantilever with a tip mass m and a tip rotary inertia J at the free end,
/// alpha = m / (mu L), gamma = J / (mu L^3). Derivation: w = A (cosh bx - cos bx) +
/// B (sinh bx - sin bx) meets the clamped end; the free end's natural boundary conditions
/// (from the Lagrangian with T = m wdot^2/2 + J wdot'^2/2 at x = 1) are
///   w''(1) = gamma b^4 w'(1),   w'''(1) = -alpha b^4 w(1)   (primes: d/dx).
/// The 2x2 determinant in (A, B) expands to
///   1 + cos b cosh b + alpha b (cos b sinh b - sin b cosh b)
///     - gamma b^3 (cos b sinh b + sin b cosh b) + alpha gamma b^4 (1 - cos b cosh b) = 0,
/// here divided by cosh b. gamma = 0 gives the tip-mass equation, alpha = gamma = 0 the
/// cantilever.
inline Real cantilever_tip_body(Real b, Real alpha, Real gamma) {
  const Real c = std::cos(b), s = std::sin(b), th = std::tanh(b), sech = 1 / std::cosh(b);
  return sech + c + alpha * b * (c * th - s) - gamma * b * b * b * (c * th + s) +
         alpha * gamma * b * b * b * b * (sech - c);
}
}  // namespace frequency_equation

/// omega of a beam mode with root b: omega = b^2 sqrt(EI / mu) / L^2.
inline Real beam_omega(Real b, Real length, Real EI, Real mu) {
  return b * b * std::sqrt(EI / mu) / (length * length);
}

/// The first `count` eigenvalues in the order find_eigenvalues reports them: `zeros` roots at
/// s = 0 (rigid-body modes), then -i omega, +i omega for each root b in ascending order.
inline std::vector<ComplexL> beam_spectrum(int zeros, const std::vector<Real>& betas, Real length, Real EI,
                                           Real mu, int count) {
  std::vector<ComplexL> out;
  for (int k = 0; k < zeros && static_cast<int>(out.size()) < count; ++k) out.emplace_back(0, 0);
  for (Real b : betas) {
    if (static_cast<int>(out.size()) >= count) break;
    const Real w = beam_omega(b, length, EI, mu);
    out.emplace_back(0, -w);
    if (static_cast<int>(out.size()) < count) out.emplace_back(0, w);
  }
  if (static_cast<int>(out.size()) < count) throw std::logic_error("beam_spectrum: too few betas");
  return out;
}

}  // namespace flexarm_test
