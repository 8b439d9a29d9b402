// SPDX-License-Identifier: MIT
// The argument-principle count on functions whose zeros are known exactly: polynomials,
// exponential-type entire functions, a scaled function far outside the double range, and
// zeros on (or a hair away from) the contour.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <functional>
#include <utility>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/roots/argument_principle.hpp"
#include "support/reference_roots.hpp"

using namespace flexarm;

namespace {

using Scaled = ScaledComplex<double>;
constexpr double kPi = 3.14159265358979323846;

struct Polynomial {
  std::vector<complex> roots;
  Scaled operator()(const complex& s) const {
    complex v(1);
    for (const complex& r : roots) v *= s - r;
    return {v, 0.0};
  }
  int inside(complex center, double radius) const {
    int n = 0;
    for (const complex& r : roots) n += std::abs(r - center) < radius ? 1 : 0;
    return n;
  }
};

}  // namespace

TEST_CASE("argument principle counts the zeros of polynomials in discs", "[roots][argument_principle]") {
  // real coefficients (conjugate pairs) so both the full and the half-circle variants apply
  const Polynomial p{{complex(0.5, 0), complex(-1, 2), complex(-1, -2), complex(3, 0.5), complex(3, -0.5),
                      complex(0, 4.5), complex(0, -4.5), complex(-6, 0)}};
  for (double radius : {0.3, 1.0, 2.5, 3.1, 4.0, 5.0, 6.5, 100.0}) {
    const int expected = p.inside(complex(0), radius);
    const auto full = count_roots_in_disc<double>(p, complex(0), radius, false);
    const auto half = count_roots_in_disc<double>(p, complex(0), radius, true);
    INFO("radius " << radius);
    REQUIRE(full.status == Status::converged);
    REQUIRE(half.status == Status::converged);
    CHECK(full.count == expected);
    CHECK(half.count == expected);
  }
  // off-centre discs (no symmetry: the full circle)
  for (const auto& [center, radius] : {std::pair{complex(3, 0.5), 0.7}, std::pair{complex(-1, 2), 2.1},
                                       std::pair{complex(1, -1), 3.0}, std::pair{complex(-4, 3), 2.0}}) {
    const auto c = count_roots_in_disc<double>(p, center, radius, false);
    INFO("centre " << center << " radius " << radius);
    REQUIRE(c.status == Status::converged);
    CHECK(c.count == p.inside(center, radius));
  }
}

TEST_CASE("argument principle counts multiple zeros with their multiplicity", "[roots][argument_principle]") {
  const Polynomial p{{complex(0.3, 0), complex(0.3, 0), complex(0.3, 0), complex(-2, 0), complex(0, 0.5), complex(0, -0.5)}};
  const auto c = count_roots_in_disc<double>(p, complex(0), 1.0, true);
  REQUIRE(c.status == Status::converged);
  CHECK(c.count == 5);
}

TEST_CASE("argument principle on exponential-type functions with known zeros", "[roots][argument_principle]") {
  // exp(s) - 1: zeros 2 pi i k; sin s: zeros k pi; cosh s: zeros i (k + 1/2) pi; exp(s) (s - 0.5):
  // the exponential factor has no zeros and must not add winding.
  auto expm1 = [](const complex& s) { return Scaled{std::exp(s) - 1.0, 0.0}; };
  auto sine = [](const complex& s) { return Scaled{std::sin(s), 0.0}; };
  auto cosh_ = [](const complex& s) { return Scaled{std::cosh(s), 0.0}; };
  auto exp_times = [](const complex& s) { return Scaled{std::exp(s) * (s - 0.5), 0.0}; };
  struct Case {
    const char* name;
    std::function<Scaled(const complex&)> f;
    double radius;
    int expected;
  };
  const std::vector<Case> cases{
      {"exp(s) - 1, r = 10", expm1, 10.0, 3},  // k = -1, 0, 1 (2 pi = 6.28 < 10 < 4 pi)
      {"exp(s) - 1, r = 20", expm1, 20.0, 7},  // |k| <= 3 (6 pi = 18.8)
      {"sin s, r = 10", sine, 10.0, 7},        // |k| <= 3 (3 pi = 9.42)
      {"sin s, r = 30", sine, 30.0, 19},       // |k| <= 9 (9 pi = 28.3)
      {"cosh s, r = 10", cosh_, 10.0, 6},      // k + 1/2 in {+-1/2, +-3/2, +-5/2}
      {"exp(s) (s - 0.5), r = 1", exp_times, 1.0, 1},
      {"exp(s) (s - 0.5), r = 40", exp_times, 40.0, 1},
  };
  for (const auto& c : cases) {
    // all of these are real on the real axis, so the half-circle variant applies
    RootCountOptions<double> options;
    options.initial_samples = 64;
    const auto n = count_roots_in_disc<double>(c.f, complex(0), c.radius, true, options);
    INFO(c.name << ": count " << n.count << ", status " << to_string(n.status) << ", evaluations " << n.evaluations);
    REQUIRE(n.status == Status::converged);
    CHECK(n.count == c.expected);
  }
}

TEST_CASE("argument principle on a function far outside the double range", "[roots][argument_principle]") {
  // f(s) = exp(s^2) (s^2 - 1) as mantissa exp(i Im s^2) (s^2 - 1) and log_scale Re s^2: on
  // |s| = 30, |f| ranges over e^(+-900), beyond double. Zeros: +-1 only.
  auto f = [](const complex& s) {
    const complex s2 = s * s;
    return Scaled{std::exp(complex(0, s2.imag())) * (s2 - 1.0), s2.real()};
  };
  // The phase Im s^2 = R^2 sin 2t swings back and forth by 2 R^2 = 1800 rad: over the half
  // circle it travels 3600 rad in all. Bisection can only refine what the initial samples
  // resolve (a change of 2 pi k + d between samples looks like d), so the initial spacing must
  // keep the change per step below pi: 3600 / pi ~ 1150 samples; 4096 for margin.
  RootCountOptions<double> options;
  options.initial_samples = 4096;
  const auto n = count_roots_in_disc<double>(f, complex(0), 30.0, true, options);
  INFO("evaluations " << n.evaluations);
  REQUIRE(n.status == Status::converged);
  CHECK(n.count == 2);
}

TEST_CASE("an aliased (under-sampled) contour never reports an impossible count as reliable",
          "[roots][argument_principle]") {
  // With the default 32 samples the function above aliases and the winding comes out negative
  // (it was -86, with reliable = true, before roots/argument_principle.hpp was fixed). A count
  // of zeros can never be negative, so such a count must not be "reliable". (This was a
  // [!mayfail] case, which could never fail the suite; it passes now and guards the fix.)
  auto f = [](const complex& s) {
    const complex s2 = s * s;
    return Scaled{std::exp(complex(0, s2.imag())) * (s2 - 1.0), s2.real()};
  };
  const auto n = count_roots_in_disc<double>(f, complex(0), 30.0, true);
  INFO("count " << n.count << ", status " << to_string(n.status));
  CHECK((n.count >= 0 || !(n.status == Status::converged)));
}

TEST_CASE("argument principle counts the roots of a cantilever's characteristic function", "[roots][argument_principle]") {
  // Between the 5th and 6th roots omega = b^2 of 1 + cosh b cos b = 0: 10 zeros (5 pairs)
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  const auto b = flexarm_test::positive_roots(flexarm_test::frequency_equation::clamped_free, 6);
  const double radius = static_cast<double>((b[4] * b[4] + b[5] * b[5]) / 2);
  RootCountOptions<double> options;
  options.initial_samples = 128;
  const auto n = count_roots_in_disc<double>([&](const complex& s) { return characteristic(beam, s).value; }, complex(0),
                                             radius, true, options);
  REQUIRE(n.status == Status::converged);
  CHECK(n.count == 10);
}

TEST_CASE("a zero on the contour makes the count unreliable, a zero a hair off it does not", "[roots][argument_principle]") {
  SECTION("zero exactly at a sample point") {
    const Polynomial p{{complex(1, 0), complex(-0.2, 0)}};  // s = 1 is the sample at angle 0
    const auto c = count_roots_in_disc<double>(p, complex(0), 1.0, false);
    CHECK_FALSE(c.status == Status::converged);
  }
  SECTION("zero on the circle between samples") {
    const Polynomial p{{std::polar(1.0, 0.3), complex(0.1, 0.1)}};
    const auto c = count_roots_in_disc<double>(p, complex(0), 1.0, false);
    CHECK_FALSE(c.status == Status::converged);
  }
  SECTION("conjugate pair on the circle, half-circle variant") {
    const Polynomial p{{std::polar(2.0, 1.1), std::polar(2.0, -1.1)}};
    const auto c = count_roots_in_disc<double>(p, complex(0), 2.0, true);
    CHECK_FALSE(c.status == Status::converged);
  }
  SECTION("zeros 1e-8 inside and 1e-8 outside are resolved") {
    // the phase turns by ~pi over an arc ~1e-8 long: ~25 bisections of a 2 pi / 32 interval,
    // within the default max_depth of 40
    const Polynomial inside{{std::polar(1.0 - 1e-8, 0.3), complex(0.1, 0.1)}};
    const Polynomial outside{{std::polar(1.0 + 1e-8, 0.3), complex(0.1, 0.1)}};
    const auto a = count_roots_in_disc<double>(inside, complex(0), 1.0, false);
    const auto b = count_roots_in_disc<double>(outside, complex(0), 1.0, false);
    REQUIRE(a.status == Status::converged);
    REQUIRE(b.status == Status::converged);
    CHECK(a.count == 2);
    CHECK(b.count == 1);
  }
}
