// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

#include "flexarm/roots/search.hpp"

using namespace flexarm;

namespace {
// Root of the cantilever frequency equation 1 + cosh b cos b = 0, written as cos b + 1/cosh b = 0,
// which has no cancellation; Newton in long double from the asymptotic (n - 1/2) pi.
long double cantilever_beta(int n) {
  long double b = (n - 0.5L) * 3.14159265358979323846264338327950288L;
  for (int it = 0; it < 50; ++it) {
    const long double f = std::cos(b) + 1.0L / std::cosh(b);
    const long double df = -std::sin(b) - std::tanh(b) / std::cosh(b);
    b -= f / df;
  }
  return b;
}
}  // namespace

TEMPLATE_TEST_CASE("first 100 clamped-free eigenvalues match the frequency equation to 450 eps", "[roots][search]", double,
                   long double) {
  using Scalar = TestType;
  using S = Scalar;
  const BasicChain<S> beam({BasicBeam<S>{S(1), S(1), S(1)}}, Boundary::clamped, Boundary::free);
  RootSearchOptions<S> options;
  options.count = 200;  // 100 conjugate pairs
  const auto roots = find_eigenvalues(beam, options);
  REQUIRE(roots.certified);
  REQUIRE(roots.roots.size() == 200);
  // The error of a simple root is ~2 c eps whatever the mode (closed_forms.test.cpp derives it
  // from D's relative error c |beta| eps over its relative slope |beta| / 2): a few eps of the
  // scalar, not growing with n up to beta = 314. Muller stops at a step below 1e-13 |s| in both
  // scalars, but it converges superlinearly (order 1.84), so the error left after that step is
  // ~(1e-13)^1.84, below long-double rounding too: the bound scales with the scalar's eps.
  // 450 eps (1e-13 in double, 4.9e-17 in long double): a margin of ~100 over the measured worst,
  // where the former 1e-10 let five digits go. The reference is Newton in long double, exact to
  // ~1e-19, far inside the long-double bound.
  const double bound = 450 * static_cast<double>(std::numeric_limits<S>::epsilon());
  double worst = 0;
  for (int n = 1; n <= 100; ++n) {
    const auto& r = roots.roots[static_cast<std::size_t>(2 * n - 1)].value;  // the +i member
    const long double expected = cantilever_beta(n) * cantilever_beta(n);
    // undamped: D is real on the imaginary axis up to rounding, so Re s is ~eps |s|
    CHECK(static_cast<double>(std::abs(static_cast<long double>(r.real())) / expected) <= bound);
    worst = std::max(worst, static_cast<double>(std::abs(static_cast<long double>(r.imag()) - expected) / expected));
  }
  INFO("worst relative error " << worst << ", bound " << bound);
  CHECK(worst <= bound);
}
