// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "flexarm/sizing/section.hpp"

using namespace flexarm;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("hollow section r = 0.9 R: area, I, section modulus by hand", "[sizing][section]") {
  const HollowSection s{0.02, 0.9};
  // hand: r = 0.018; R^2 - r^2 = 4e-4 - 3.24e-4 = 7.6e-5; R^4 - r^4 = 1.6e-7 - 1.04976e-7 = 5.5024e-8
  const double area = kPi * 7.6e-5;
  const double I = kPi * 5.5024e-8 / 4;
  // 1e-14: a few roundings of products of numbers of order one (relative)
  CHECK(s.inner_radius() == Approx(0.018).epsilon(1e-14));
  CHECK(s.area() == Approx(area).epsilon(1e-14));
  CHECK(s.second_moment() == Approx(I).epsilon(1e-13));
  CHECK(s.section_modulus() == Approx(I / 0.02).epsilon(1e-13));
  CHECK(s.mass_per_length(7850.0) == Approx(7850.0 * area).epsilon(1e-14));
}

TEST_CASE("the paper's sigma_max = 3.7 M / R^3 for r = 0.9 R", "[sizing][section]") {
  const HollowSection s{0.05, 0.9};
  // 4 / (pi (1 - 0.6561)) = 4 / (pi 0.3439) = 3.70236...; the paper rounds it to 3.7
  CHECK(s.stress_coefficient() == Approx(4.0 / (kPi * 0.3439)).epsilon(1e-14));
  CHECK(std::abs(s.stress_coefficient() - 3.7) < 0.005);
  // sigma = M c / I, and equals coefficient x M / R^3 at every R (1e-13: rounding)
  for (double R : {0.001, 0.02, 0.3}) {
    const HollowSection t{R, 0.9};
    const double M = 123.0;
    CHECK(t.bending_stress(M) == Approx(M * R / t.second_moment()).epsilon(1e-13));
    CHECK(t.bending_stress(M) == Approx(t.stress_coefficient() * M / (R * R * R)).epsilon(1e-13));
  }
}

TEST_CASE("a solid section (inner ratio 0) is pi R^4 / 4", "[sizing][section]") {
  const HollowSection s{0.1, 0.0};
  CHECK(s.second_moment() == Approx(kPi * 1e-4 / 4).epsilon(1e-14));
  CHECK(s.stress_coefficient() == Approx(4 / kPi).epsilon(1e-14));
}

TEST_CASE("section validation names the field", "[sizing][section]") {
  CHECK_THROWS_WITH((HollowSection{0.0, 0.9}.validate("/s")), "/s/outer_radius: must be positive");
  CHECK_THROWS_WITH((HollowSection{0.1, 1.0}.validate("/s")), Catch::Contains("/s/inner_ratio"));
  CHECK_THROWS_WITH((HollowSection{std::nan(""), 0.9}.validate("/s")), Catch::Contains("finite"));
  CHECK_NOTHROW((HollowSection{0.1, 0.9}.validate("/s")));
}
