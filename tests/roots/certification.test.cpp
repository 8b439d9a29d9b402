// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <random>

#include "flexarm/roots/search.hpp"

using namespace flexarm;

namespace {
// The argument principle count in |s| < R, independently of the search's own contour.
int count_in(const Chain& chain, double radius) {
  auto f = [&](const complex& s) { return characteristic(chain, s).value; };
  const auto c = count_roots_in_disc<double>(f, complex(0), radius, true, {0.5, 512, 50});
  REQUIRE(c.reliable);
  return c.count;
}
int found_in(const RootSet<double>& roots, double radius) {
  int n = 0;
  for (const auto& r : roots.roots) n += std::abs(r.value) < radius;
  return n;
}
}  // namespace

TEST_CASE("closely spaced pairs: a two-span beam on a stiff middle support", "[roots][certify]") {
  // the spans nearly decouple, so symmetric and antisymmetric modes come in close pairs
  const Chain beam({Beam{1.0, 1.0, 1.0}, TranslationalSpring{1e5, 0.0}, Beam{1.0, 1.0, 1.0}}, Boundary::pinned,
                   Boundary::pinned);
  RootSearchOptions<double> options;
  options.count = 16;
  const auto roots = find_eigenvalues(beam, options);
  REQUIRE(roots.certified);
  // the antisymmetric modes are exactly the pinned-pinned modes of one span: omega = (n pi)^2
  for (int n = 1; n <= 3; ++n) {
    const double w = (n * 3.141592653589793) * (n * 3.141592653589793);
    bool seen = false;
    for (const auto& r : roots.roots) seen = seen || std::abs(r.value - complex(0, w)) < 1e-9 * w;
    CHECK(seen);
  }
  // and no pair is missed: an independent count at the middle of the reported range
  const double mid = std::abs(roots.roots[8].value) * 1.0000001;
  CHECK(found_in(roots, mid) == count_in(beam, mid));
}

TEST_CASE("real roots among complex pairs under strong joint damping", "[roots][certify]") {
  const Chain arm({Beam{0.5, 1, 1}, RotaryJoint{2.0, 30.0, 0, 0, true}, Beam{0.5, 1, 1}}, Boundary::clamped, Boundary::free);
  RootSearchOptions<double> options;
  options.count = 12;
  const auto roots = find_eigenvalues(arm, options);
  REQUIRE(roots.certified);
  int real = 0;
  for (const auto& r : roots.roots) real += r.value.imag() == 0.0;
  CHECK(real >= 1);  // the heavily damped joint mode is overdamped
  for (const auto& r : roots.roots) CHECK(r.value.real() <= 1e-12 * std::abs(r.value));  // passive: stable
}

TEST_CASE("roots at the origin are counted with their multiplicity", "[roots][certify]") {
  // a free-free beam has two rigid-body modes: s = 0 four times
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::free, Boundary::free);
  RootSearchOptions<double> options;
  options.count = 8;
  const auto roots = find_eigenvalues(beam, options);
  REQUIRE(roots.certified);
  int zeros = 0;
  for (const auto& r : roots.roots) zeros += r.value == complex(0);
  CHECK(zeros == 4);
  // the first elastic pair: beta = 4.73004074 (1 - cosh b cos b = 0)
  CHECK(std::abs(roots.roots[4].value.imag()) == Approx(4.730040744862704 * 4.730040744862704).epsilon(1e-12));
}

TEST_CASE("property: random chains are certified and agree with an independent count", "[roots][certify][property]") {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int certified = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    std::vector<Element> elements;
    const int pieces = 1 + t % 4;
    for (int p = 0; p < pieces; ++p) {
      elements.push_back(Beam{0.2 + u(rng), 0.5 + 2 * u(rng), 0.5 + u(rng)});
      if (p + 1 < pieces) {
        switch (t % 3) {
          case 0: elements.push_back(RotaryJoint{u(rng) * 5, u(rng) * 0.5, 0, 0, true}); break;
          case 1: elements.push_back(PointMass{u(rng), 0.01 * u(rng)}); break;
          default: elements.push_back(TranslationalSpring{10 * u(rng), u(rng)}); break;
        }
      }
    }
    if (t % 5 == 0) elements.push_back(PointMass{0.5 * u(rng), 0.01 * u(rng)});
    const Boundary left = t % 2 ? Boundary::clamped : Boundary::pinned;
    const Chain chain(elements, left, Boundary::free);
    RootSearchOptions<double> options;
    options.count = 10;
    const auto roots = find_eigenvalues(chain, options);
    INFO("trial " << t << ": " << roots.message);
    CHECK(roots.certified);
    certified += roots.certified;
    if (roots.certified) {
      const double r = 0.5 * (std::abs(roots.roots[3].value) + std::abs(roots.roots[4].value));
      if (std::abs(roots.roots[3].value) != std::abs(roots.roots[4].value)) CHECK(found_in(roots, r) == count_in(chain, r));
    }
  }
  CHECK(certified == trials);
}
