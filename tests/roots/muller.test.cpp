// SPDX-License-Identifier: MIT
// Muller's iteration on functions with known roots, its stopping rules one by one, and its
// behaviour on non-finite values.
#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/roots/muller.hpp"

using namespace flexarm;

namespace {

using Scaled = ScaledComplex<double>;

// p(s) = prod (s - r_k), evaluated as the product (no expanded coefficients, so no rounding
// of coefficients moves the roots).
struct Polynomial {
  std::vector<complex> roots;
  Scaled operator()(const complex& s) const {
    complex v(1);
    for (const complex& r : roots) v *= s - r;
    return {v, 0.0};
  }
};

}  // namespace

TEST_CASE("muller converges to each simple root of a polynomial", "[roots][muller]") {
  const Polynomial p{{complex(1, 0), complex(0, 2), complex(-3, 0), complex(0.5, -0.5), complex(-1, 1.5)}};
  for (const complex& r : p.roots) {
    // seeds a tenth of the nearest root distance away, on three sides
    const double h = 0.1;
    const auto m = muller<double>(p, r + complex(h, 0), r + complex(0, h), r + complex(-h, -h) * 0.7);
    INFO("root " << r << ": found " << m.root << " in " << m.iterations << " iterations");
    REQUIRE(m.status == Status::converged);
    // a simple, well-separated root of a product of five factors: a few eps
    CHECK(std::abs(m.root - r) <= 8 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(r)));
    CHECK(m.iterations <= 12);  // superlinear (order 1.84) from 1e-1 to 1e-16 takes ~6 steps
  }
}

TEST_CASE("muller is exact on a quadratic: one step lands on a root", "[roots][muller]") {
  // The parabola through three points of a quadratic is the quadratic itself, so the first
  // step goes to one of its roots up to rounding; the second iteration then finds f = 0 or a
  // step of a few eps |s| (below the 1e-13 rule) and stops. Exactly 2 iterations from any three
  // distinct seeds: a wasted or wrong update anywhere in the iteration shows as a third.
  const Polynomial p{{complex(1.5, -0.25), complex(-2, 3)}};
  const std::vector<std::array<complex, 3>> seeds{{complex(0.3, 0.1), complex(-0.4, 0.2), complex(0.1, -0.5)},
                                                  {complex(5, 5), complex(4, 6), complex(6, 4.5)},
                                                  {complex(1.4, -0.2), complex(1.6, -0.3), complex(1.5, -0.1)}};
  for (const auto& x : seeds) {
    const auto m = muller<double>(p, x[0], x[1], x[2]);
    INFO("seeds " << x[0] << ", " << x[1] << ", " << x[2] << ": " << m.root << " after " << m.iterations << " iterations");
    REQUIRE(m.status == Status::converged);
    const double err = std::min(std::abs(m.root - p.roots[0]) / std::abs(p.roots[0]), std::abs(m.root - p.roots[1]) / std::abs(p.roots[1]));
    CHECK(err <= 8 * std::numeric_limits<double>::epsilon());  // a few roundings of the one step
    CHECK(m.iterations == 2);
  }
}

TEST_CASE("muller converges onto double and triple roots (linearly, to the noise floor)", "[roots][muller]") {
  // Near a root of multiplicity k, p is ~c e^k, so rounding noise eps |p| hides the root within
  // a distance ~eps^(1/k): 1.5e-8 for k = 2, 6e-6 for k = 3. The noise-floor stopping rule
  // (step < 1e-9 |s| and not shrinking) has to end the iteration there.
  const Polynomial double_root{{complex(1, 0), complex(1, 0), complex(-2, 0)}};
  const auto m2 = muller<double>(double_root, complex(1.3, 0.1), complex(1.2, -0.2), complex(0.8, 0.05));
  INFO("double root: " << m2.root << " after " << m2.iterations << " iterations (" << to_string(m2.status) << ")");
  CHECK(m2.status == Status::converged);
  CHECK(std::abs(m2.root - complex(1, 0)) <= 1e-6);  // 1.5e-8 times a margin of ~70

  // A triple root in product form has no noise floor (each factor is evaluated to full relative
  // precision), so the iteration keeps converging linearly and needs more than the default 80
  // iterations to meet the 1e-13 step rule: allow 400.
  const Polynomial triple_root{{complex(0, 1), complex(0, 1), complex(0, 1), complex(3, 0)}};
  MullerOptions<double> patient;
  patient.max_iterations = 400;
  const auto m3 = muller<double>(triple_root, complex(0.3, 1.2), complex(-0.2, 0.9), complex(0.1, 0.7), patient);
  INFO("triple root, product form: " << m3.root << " after " << m3.iterations << " iterations (" << to_string(m3.status) << ")");
  CHECK(m3.status == Status::converged);
  CHECK(std::abs(m3.root - complex(0, 1)) <= 1e-10);  // no noise floor: the step rule's 1e-13 x margin
  // Expanded coefficients add rounding noise eps |p|, which hides a root of multiplicity k
  // within ~eps^(1/k): 1.5e-8 (k = 2), 6e-6 (k = 3). The iteration must end near the root and
  // never fail. Its status is not pinned: the noise-floor rule only fires for steps below
  // 1e-9 |s|, smaller than these noise radii, so a noisy multiple root may end by an exact
  // zero, the step rule or max_iterations.
  auto expanded_double = [](const complex& s) { return Scaled{(s * s - 3.0) * s + 2.0, 0.0}; };  // (s-1)^2 (s+2)
  const auto m2e = muller<double>(expanded_double, complex(1.3, 0.1), complex(1.2, -0.2), complex(0.8, 0.05));
  INFO("double root, expanded form: " << m2e.root << " after " << m2e.iterations << " iterations (" << to_string(m2e.status) << ")");
  CHECK((m2e.status == Status::converged || m2e.status == Status::max_iterations));
  CHECK(std::abs(m2e.root - complex(1, 0)) <= 1e-6);  // 1.5e-8 times a margin of ~70
  auto expanded_triple = [](const complex& s) {  // (s - i)^3 (s - 3) = (s^3 - 3i s^2 - 3 s + i)(s - 3)
    const complex i(0, 1);
    return Scaled{(((s - 3.0 * i) * s - 3.0) * s + i) * (s - 3.0), 0.0};
  };
  const auto m3e = muller<double>(expanded_triple, complex(0.3, 1.2), complex(-0.2, 0.9), complex(0.1, 0.7));
  INFO("triple root, expanded form: " << m3e.root << " after " << m3e.iterations << " iterations (" << to_string(m3e.status) << ")");
  CHECK((m3e.status == Status::converged || m3e.status == Status::max_iterations));
  CHECK(std::abs(m3e.root - complex(0, 1)) <= 1e-4);  // 6e-6 times a margin of ~20
}

TEST_CASE("muller: the values may be scaled by any exp(log_scale), different at each point", "[roots][muller]") {
  // f(s) = p(s) written as mantissa * exp(log_scale) with log_scale far outside the double
  // range and different at every s: the iteration must see the same function.
  const Polynomial p{{complex(2, 1), complex(-1, 0)}};
  // value = p(s) e^1000 exactly: the split between mantissa and log_scale varies with s
  auto scaled = [&](const complex& s) {
    const double k = 50 * std::abs(s);
    return Scaled{p(s).mantissa * std::exp(-k), 1000 + k};  // e^1000 alone would overflow
  };
  auto huge = [&](const complex& s) { return Scaled{p(s).mantissa, 5000.0}; };
  for (auto* label : {"varying scale", "constant huge scale"}) {
    const bool varying = std::string(label) == "varying scale";
    const auto m = varying ? muller<double>(scaled, complex(2.2, 1.1), complex(1.8, 0.9), complex(2.1, 0.8))
                           : muller<double>(huge, complex(2.2, 1.1), complex(1.8, 0.9), complex(2.1, 0.8));
    INFO(label << ": " << m.root);
    REQUIRE(m.status == Status::converged);
    CHECK(std::abs(m.root - complex(2, 1)) <= 1e-14);  // as for the unscaled polynomial: a few eps
  }
}

TEST_CASE("muller stopping rules", "[roots][muller]") {
  const Polynomial p{{complex(1, 0), complex(0, 2)}};

  SECTION("an exact zero at the newest iterate ends the iteration at once") {
    const auto m = muller<double>(p, complex(0.5, 0), complex(0.7, 0), complex(1, 0));
    CHECK(m.status == Status::converged);
    CHECK(m.root == complex(1, 0));
    CHECK(m.iterations == 1);
    CHECK(m.last_step == 0.0);
  }
  SECTION("relative tolerance: stops at the first step below rtol |s|") {
    MullerOptions<double> options;
    options.relative_tolerance = 1e-3;
    const auto m = muller<double>(p, complex(1.5, 0.3), complex(1.3, -0.2), complex(1.2, 0.1), options);
    REQUIRE(m.status == Status::converged);
    CHECK(m.last_step <= 1e-3 * std::abs(m.root));
    // the loose tolerance stops it early, but the iterate after a small step of a superlinear
    // method is closer to the root than that step
    CHECK(std::abs(m.root - complex(1, 0)) <= m.last_step);
    MullerOptions<double> tight;
    const auto t = muller<double>(p, complex(1.5, 0.3), complex(1.3, -0.2), complex(1.2, 0.1), tight);
    CHECK(t.iterations >= m.iterations);
  }
  SECTION("absolute tolerance: a root at s = 0 cannot meet a relative rule") {
    const Polynomial at_zero{{complex(0, 0), complex(2, 0)}};
    // shift the root slightly off zero by a non-representable perturbation so that f never
    // becomes an exact zero: f(s) = s (s - 2) + 1e-30
    auto f = [&](const complex& s) { return Scaled{at_zero(s).mantissa + 1e-30, 0.0}; };
    MullerOptions<double> options;
    options.absolute_tolerance = 1e-12;
    const auto m = muller<double>(f, complex(0.3, 0.1), complex(-0.2, 0.2), complex(0.1, -0.1), options);
    REQUIRE(m.status == Status::converged);
    CHECK(m.last_step <= 1e-13 * std::abs(m.root) + 1e-12);
    CHECK(std::abs(m.root) <= 1e-12);  // the root is at 5e-31
  }
  SECTION("max_iterations is reported as such") {
    MullerOptions<double> options;
    options.max_iterations = 1;
    const auto m = muller<double>(p, complex(40, 3), complex(35, -2), complex(30, 1), options);
    CHECK(m.status == Status::max_iterations);
    CHECK(m.iterations == 1);
  }
  SECTION("max_step bounds every step") {
    MullerOptions<double> options;
    options.max_step = 0.05;
    options.max_iterations = 20;
    const complex start(10, 0);
    const auto m = muller<double>(p, start + 0.01, start - 0.01, start, options);
    // 20 steps of at most 0.05 cannot reach a root 9 away
    CHECK(m.status == Status::max_iterations);
    CHECK(std::abs(m.root - start) <= 20 * 0.05 * (1 + 1e-12));
    CHECK(m.last_step <= 0.05 * (1 + 1e-12));
  }
  SECTION("coincident seeds stall instead of dividing by zero") {
    const auto m = muller<double>(p, complex(3, 0), complex(3, 0), complex(2, 0));
    CHECK(m.status == Status::stalled);
  }
}

TEST_CASE("muller reports non-finite values as failed, without crashing", "[roots][muller]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  // NaN beyond |s| = 2 (e.g. a model evaluated outside its range); seeds inside, root outside
  auto nan_outside = [&](const complex& s) {
    return std::abs(s) > 2 ? Scaled{complex(nan, nan), 0.0} : Scaled{s - complex(5, 0), 0.0};
  };
  const auto a = muller<double>(nan_outside, complex(0.5, 0), complex(1, 0.1), complex(1.5, 0));
  CHECK(a.status == Status::failed);
  CHECK(std::isfinite(std::abs(a.root)));  // the last finite iterate is returned
  // NaN from the start
  auto all_nan = [&](const complex&) { return Scaled{complex(nan, 0), 0.0}; };
  CHECK(muller<double>(all_nan, complex(0), complex(1), complex(2)).status == Status::failed);
  // an infinite value, and an infinite log_scale
  auto inf_value = [&](const complex& s) { return std::abs(s) > 1.2 ? Scaled{complex(inf, 0), 0.0} : Scaled{s - 3.0, 0.0}; };
  CHECK(muller<double>(inf_value, complex(0.1), complex(0.5), complex(0.9)).status == Status::failed);
  auto inf_scale = [&](const complex& s) { return std::abs(s) > 1.2 ? Scaled{complex(1, 0), inf} : Scaled{s - 3.0, 0.0}; };
  CHECK(muller<double>(inf_scale, complex(0.1), complex(0.5), complex(0.9)).status == Status::failed);
}

TEST_CASE("muller stops as diverged once an iterate leaves max_distance of the start", "[roots][muller]") {
  // the only root is at 10: from seeds near 0 the iteration must travel ~10 to reach it
  const Polynomial p{{complex(10, 0)}};
  const complex x0(-0.1, 0), x1(0.1, 0), x2(0, 0.1);
  MullerOptions<double> free_run;
  const auto unbounded = muller<double>(p, x0, x1, x2, free_run);
  REQUIRE(unbounded.status == Status::converged);
  CHECK(std::abs(unbounded.root - complex(10, 0)) < 1e-12);  // a linear function: exact to rounding

  MullerOptions<double> confined;
  confined.max_distance = 1.0;
  const auto bounded = muller<double>(p, x0, x1, x2, confined);
  CHECK(bounded.status == Status::diverged);
  CHECK(std::abs(bounded.root - x2) <= 1.0);  // it reports the last iterate inside the disc
  CHECK(bounded.iterations <= 2);             // and gives up at the first step outside

  confined.max_distance = 20.0;  // a disc that holds the root changes nothing
  const auto roomy = muller<double>(p, x0, x1, x2, confined);
  CHECK(roomy.status == Status::converged);
  CHECK(roomy.root == unbounded.root);
}
