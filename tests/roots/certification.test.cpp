// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <random>
#include <utility>

#include "flexarm/roots/search.hpp"

using namespace flexarm;

namespace {
// The argument principle count in |s| < R, independently of the search's own contour.
int count_in(const Chain& chain, double radius) {
  auto f = [&](const complex& s) { return characteristic(chain, s).value; };
  const auto c = count_roots_in_disc<double>(f, complex(0), radius, true, {0.5, 512, 50});
  REQUIRE(c.status == Status::converged);
  return c.count;
}
/// The option and the certificate it must take on a conservative chain: the default (the count)
/// and the forced contour, so that both certificates meet these cases.
const std::pair<Certificate, Certificate> kCertificates[] = {{Certificate::automatic, Certificate::wittrick_williams},
                                                             {Certificate::argument_principle, Certificate::argument_principle}};
int found_in(const RootSet<double>& roots, double radius) {
  int n = 0;
  for (const auto& r : roots.roots) n += std::abs(r.value) < radius;
  return n;
}
}  // namespace

TEST_CASE("a two-span beam on a stiff middle support: the antisymmetric modes are the span's", "[roots][certify]") {
  // the spans nearly decouple; the antisymmetric modes (w = 0 and M = 0 at the support) are
  // exactly the pinned-pinned modes of one span, the symmetric ones lie ~1.5x away. Both
  // certificates (the chain is conservative: the default takes the Wittrick-Williams count)
  const Chain beam({Beam{1.0, 1.0, 1.0}, TranslationalSpring{1e5, 0.0}, Beam{1.0, 1.0, 1.0}}, Boundary::pinned,
                   Boundary::pinned);
  for (const auto& [certificate, taken] : kCertificates) {
    INFO("certificate " << to_string(taken));
    RootSearchOptions<double> options;
    options.count = 16;
    options.certificate = certificate;
    const auto roots = find_eigenvalues(beam, options);
    REQUIRE(roots.certified);
    CHECK(roots.certificate == taken);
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
}

TEST_CASE("closely spaced pairs: two identical spans joined by a soft hinge, 1e-6 apart", "[roots][certify]") {
  // Two identical pinned-pinned spans (L = EI = mu = 1) meet at a nearly rigid support (a
  // ground spring K = 1e12) through a soft rotary joint k. Uncoupled (k = 0, K = inf) every
  // frequency (n pi)^2 is double. The antisymmetric mode keeps w = 0, M = 0 and equal slopes
  // at the middle, so it stays at (n pi)^2 exactly. The symmetric one (amplitude A per span,
  // modal mass mu L A^2) bends the joint by 2 A n pi, which raises omega^2 by k (2 A n pi)^2 /
  // (mu L A^2), and pushes the support with the shear jump R = 2 EI A (n pi)^3, which lowers it
  // by R^2 / (K mu L A^2) (Rayleigh, first order in k and 1/K):
  //   delta omega / omega = 2 k / (n pi)^2 - 2 (n pi)^2 / K,
  // 1.0e-6, 2.5e-7, 1.1e-7 for n = 1, 2, 3 at k = 5e-6 (the K term is 2e-11 .. 1.8e-10). The
  // search must find both members of every pair (4 roots with the conjugates), keep them
  // apart, and certify the set.
  constexpr double kPi = 3.141592653589793, k = 5e-6, K = 1e12;
  const Chain chain({Beam{1.0, 1.0, 1.0}, TranslationalSpring{K, 0.0}, RotaryJoint{k}, Beam{1.0, 1.0, 1.0}},
                    Boundary::pinned, Boundary::pinned);
  // Both options take the contour: behind the 1e12 support the Wittrick-Williams count's switch
  // moves by ~5e-7 relative (its rounding; measured), so some of its intervals show no sign
  // change of D and automatic falls back (tests/roots/certificate.test.cpp)
  const std::pair<Certificate, Certificate> options_taken[] = {{Certificate::automatic, Certificate::argument_principle},
                                                               {Certificate::argument_principle, Certificate::argument_principle}};
  for (const auto& [certificate, taken] : options_taken) {
    INFO("certificate " << to_string(taken));
    RootSearchOptions<double> options;
    options.count = 12;  // three close pairs of frequencies, each with its conjugates
    options.certificate = certificate;
    const auto roots = find_eigenvalues(chain, options);
    INFO(roots.message);
    REQUIRE(roots.certified);
    CHECK(roots.certificate == taken);
    REQUIRE(roots.roots.size() >= 12);
    for (int n = 1; n <= 3; ++n) {
      const double w = (n * kPi) * (n * kPi);
      // the +i members of the n-th pair: roots 4n - 3 (antisymmetric, lower) and 4n - 1
      const complex lower = roots.roots[static_cast<std::size_t>(4 * n - 3)].value;
      const complex upper = roots.roots[static_cast<std::size_t>(4 * n - 1)].value;
      const double split = (upper.imag() - lower.imag()) / w, predicted = 2 * k / (n * kPi * n * kPi) - 2 * w / K;
      INFO("n = " << n << ": " << lower << ", " << upper << ", relative split " << split << " (first order "
                  << predicted << ")");
      // the conjugates sit next to them (the order of find_eigenvalues: -i first)
      CHECK(roots.roots[static_cast<std::size_t>(4 * n - 4)].value == std::conj(lower));
      CHECK(roots.roots[static_cast<std::size_t>(4 * n - 2)].value == std::conj(upper));
      // undamped: on the imaginary axis (the real part is rounding, ~eps |s|)
      CHECK(std::abs(lower.real()) <= 1e-12 * w);
      CHECK(std::abs(upper.real()) <= 1e-12 * w);
      // the antisymmetric mode to the accuracy of a simple root (~eps; 1e-13 as for the closed forms)
      CHECK(std::abs(lower.imag() - w) <= 1e-13 * w);
      // the split against first order: the second-order terms are ~k = 5e-6 of it (measured
      // <= 1.9e-6 relative), the rounding of the two roots (~1e-16 w each) ~2e-9 of the smallest
      // split; 1e-5 is a margin of 5 (without the K term the n = 3 split is off by 1.6e-3)
      CHECK(std::abs(split - predicted) <= 1e-5 * predicted);
    }
    // no member of a pair hidden behind its twin: an independent count between the 3rd and 4th
    // pairs, and between the members of the 2nd pair (the count must then split the pair)
    const double between_pairs = 0.5 * ((3 * kPi) * (3 * kPi) + (4 * kPi) * (4 * kPi));
    CHECK(found_in(roots, between_pairs) == 12);
    CHECK(count_in(chain, between_pairs) == 12);
    const double inside_pair = 0.5 * (std::abs(roots.roots[5].value) + std::abs(roots.roots[7].value));
    CHECK(found_in(roots, inside_pair) == 6);
    CHECK(count_in(chain, inside_pair) == 6);
  }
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
  // (by the argument principle in a tiny disc, or by the kinematics checked against D(0) on the
  // Wittrick-Williams path: both must give the same)
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::free, Boundary::free);
  for (const auto& [certificate, taken] : kCertificates) {
    INFO("certificate " << to_string(taken));
    RootSearchOptions<double> options;
    options.count = 8;
    options.certificate = certificate;
    const auto roots = find_eigenvalues(beam, options);
    REQUIRE(roots.certified);
    CHECK(roots.certificate == taken);
    int zeros = 0;
    for (const auto& r : roots.roots) zeros += r.value == complex(0);
    CHECK(zeros == 4);
    // the first elastic pair: beta = 4.73004074 (1 - cosh b cos b = 0)
    CHECK(std::abs(roots.roots[4].value.imag()) == Approx(4.730040744862704 * 4.730040744862704).epsilon(1e-12));
  }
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
