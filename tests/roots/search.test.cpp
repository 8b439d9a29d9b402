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

TEST_CASE("every root carries the Muller iterations of the run that found it", "[roots][search]") {
  // A free-free beam: s = 0 four times, its two rigid-body modes (counted, never iterated
  // to: 0 iterations; certification.test.cpp checks the multiplicity), and flexible pairs (each found by one Muller run, which takes at
  // least one step and at most max_iterations). The runs are internal to the search, so the
  // bounds are the check: a field left unfilled (always 0) fails the lower bound.
  // The chain is conservative: the Muller runs are the contour path's (forced here; the
  // Wittrick-Williams path's iterations are checked below).
  const Chain free_free({Beam{1.0, 1.0, 1.0}}, Boundary::free, Boundary::free);
  RootSearchOptions<double> options;
  options.count = 8;
  options.certificate = Certificate::argument_principle;
  const auto roots = find_eigenvalues(free_free, options);
  REQUIRE(roots.certified);
  REQUIRE(roots.certificate == Certificate::argument_principle);
  int zero = 0;
  for (std::size_t i = 0; i < roots.roots.size(); ++i) {
    const auto& r = roots.roots[i];
    INFO("root " << r.value << ": " << r.iterations << " iterations");
    if (r.value == complex(0)) {
      ++zero;
      CHECK(r.iterations == 0);
    } else {
      CHECK(r.iterations >= 1);
      CHECK(r.iterations <= options.muller.max_iterations);
    }
    // the two members of a conjugate pair come from one run
    if (i + 1 < roots.roots.size() && roots.roots[i + 1].value == std::conj(r.value) && r.value.imag() != 0)
      CHECK(roots.roots[i + 1].iterations == r.iterations);
  }
  CHECK(zero == 4);
}

TEST_CASE("on the Wittrick-Williams path every root carries the iterations of its bracketed solve", "[roots][search]") {
  // the default on the same free-free beam: zeros (the kinematics' rigid motions) 0 iterations,
  // each flexible pair the steps of one solve along the axis (false position, or the count's
  // bisection where D's sign does not change: at least one step, at most 100 + 64 of them,
  // NaturalFrequencyOptions::max_iterations and the bisection of a double's bits)
  const Chain free_free({Beam{1.0, 1.0, 1.0}}, Boundary::free, Boundary::free);
  RootSearchOptions<double> options;
  options.count = 8;
  const auto roots = find_eigenvalues(free_free, options);
  REQUIRE(roots.certified);
  REQUIRE(roots.certificate == Certificate::wittrick_williams);
  int zero = 0;
  for (std::size_t i = 0; i < roots.roots.size(); ++i) {
    const auto& r = roots.roots[i];
    INFO("root " << r.value << ": " << r.iterations << " iterations");
    if (r.value == complex(0)) {
      ++zero;
      CHECK(r.iterations == 0);
    } else {
      CHECK(r.iterations >= 1);
      CHECK(r.iterations <= 164);
    }
    if (i + 1 < roots.roots.size() && roots.roots[i + 1].value == std::conj(r.value) && r.value.imag() != 0)
      CHECK(roots.roots[i + 1].iterations == r.iterations);
  }
  CHECK(zero == 4);
}
