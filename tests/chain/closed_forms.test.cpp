// SPDX-License-Identifier: MIT
// Truth by closed forms: eigenvalues of single beams and of a cantilever with a tip body, from
// frequency equations derived and solved independently (support/reference_roots.hpp).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "flexarm/roots/search.hpp"
#include "support/reference_roots.hpp"

using namespace flexarm;
using flexarm_test::ComplexL;
using flexarm_test::Real;
namespace fe = flexarm_test::frequency_equation;

namespace {

// The bound for closed-form roots, from the conditioning of a root of D. characteristic.test.cpp
// shows D(s) of a beam carries a relative error ~c |beta| eps (c a few: beta is one rounding
// from s, and D ~ cosh(beta) cos(beta) has relative condition ~|beta| in beta). Near a simple
// root the slope is |s dD/ds| = |beta / 2| |dD/dbeta| ~ |beta| / 2 times the size of D's
// terms, so the root moves by |ds / s| ~ c |beta| eps / (|beta| / 2) = 2 c eps: independent of
// the mode number, a few eps (measured <= 5e-16, the rounding of s itself). Muller's last step
// is below 1e-13 |s| and, superlinear, leaves an error far below it. 1e-13 = 450 eps: a margin
// of ~100 over what is reached, and a loss of three digits fails (the former 1e-10 let five
// go). The long-double references are exact to ~1e-18.
//
// The same derivation holds in any scalar: the root's error is a few eps of the scalar the
// chain is computed in, and Muller's 1e-13 stopping step leaves, by its superlinear
// convergence (order 1.84), an error ~(1e-13)^1.84 below long-double rounding as well. So the
// bound is 450 eps of the scalar: 1e-13 in double, 4.9e-17 in long double (the references,
// bracketed Newton in long double to 4 eps, are ~4e-19: inside it).
template <class Scalar>
double closed_form_tolerance() {
  return 450 * static_cast<double>(std::numeric_limits<Scalar>::epsilon());
}

// Compares roots with the reference list; rigid-body modes (expected exactly 0) must come out
// as exact zeros (the search divides them out and reports s = 0 itself) or within 1e-12 of
// the first nonzero root's magnitude. Returns the worst relative error of the nonzero roots.
template <class Scalar>
double worst_relative_error(const RootSet<Scalar>& found, const std::vector<ComplexL>& expected) {
  REQUIRE(found.roots.size() == expected.size());
  double scale = 0;
  for (const auto& e : expected) scale = std::max(scale, static_cast<double>(std::abs(e)));
  double worst = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const ComplexL r(found.roots[k].value.real(), found.roots[k].value.imag());
    const auto e = expected[k];
    INFO("root " << k << ": found (" << static_cast<double>(r.real()) << "," << static_cast<double>(r.imag())
                 << "), expected (" << static_cast<double>(e.real()) << "," << static_cast<double>(e.imag()) << ")");
    if (std::abs(e) == 0) {
      CHECK(static_cast<double>(std::abs(r)) <= 1e-12 * scale);
      continue;
    }
    const double err = static_cast<double>(std::abs(r - e) / std::abs(e));
    CHECK(err <= closed_form_tolerance<Scalar>());
    worst = std::max(worst, err);
  }
  return worst;
}

struct BoundaryCase {
  const char* name;
  Boundary left, right;
  int zeros;                               // rigid-body roots at s = 0 (two per rigid mode)
  std::function<std::vector<Real>(int)> betas;  // the first n positive roots b of the equation
};

std::function<std::vector<Real>(int)> roots_of(Real (*f)(Real)) {
  return [f](int n) { return flexarm_test::positive_roots(f, n); };
}
// b = (n + offset) pi exactly, n = 1, 2, ...
std::function<std::vector<Real>(int)> multiples_of_pi(Real offset) {
  return [offset](int n) {
    std::vector<Real> b;
    for (int k = 1; k <= n; ++k) b.push_back((k + offset) * flexarm_test::kPi);
    return b;
  };
}

}  // namespace

TEST_CASE("reference: the long-double frequency equations reproduce the textbook beta L", "[chain][closed_forms]") {
  // Independent of flexarm: the standard tabulated values (e.g. Blevins, Formulas for Natural
  // Frequency and Mode Shape), quoted to 8 decimals, so 1e-8 absolute is their own rounding.
  const auto cf = flexarm_test::positive_roots(fe::clamped_free, 3);
  CHECK(std::abs(static_cast<double>(cf[0]) - 1.87510407) < 1e-8);
  CHECK(std::abs(static_cast<double>(cf[1]) - 4.69409113) < 1e-8);
  CHECK(std::abs(static_cast<double>(cf[2]) - 7.85475744) < 1e-8);
  const auto ff = flexarm_test::positive_roots(fe::free_free, 2);
  CHECK(std::abs(static_cast<double>(ff[0]) - 4.73004074) < 1e-8);
  CHECK(std::abs(static_cast<double>(ff[1]) - 7.85320462) < 1e-8);
  const auto pf = flexarm_test::positive_roots(fe::pinned_free, 2);
  CHECK(std::abs(static_cast<double>(pf[0]) - 3.92660231) < 1e-8);
  CHECK(std::abs(static_cast<double>(pf[1]) - 7.06858275) < 1e-8);
  const auto sf = flexarm_test::positive_roots(fe::sliding_free, 2);
  CHECK(std::abs(static_cast<double>(sf[0]) - 2.36502037) < 1e-8);
  CHECK(std::abs(static_cast<double>(sf[1]) - 5.49780392) < 1e-8);
  // The residual of each root in its own (O(1)-bounded) equation is at long-double rounding.
  for (Real b : cf) CHECK(std::abs(static_cast<double>(fe::clamped_free(b))) < 1e-17);
}

TEMPLATE_TEST_CASE("first 10 roots of a uniform beam for every pair of boundary conditions", "[chain][closed_forms]", double,
                   long double) {
  using S = TestType;
  const std::vector<BoundaryCase> cases{
      {"clamped-free", Boundary::clamped, Boundary::free, 0, roots_of(fe::clamped_free)},
      {"free-clamped", Boundary::free, Boundary::clamped, 0, roots_of(fe::clamped_free)},
      {"pinned-free (rigid rotation at 0)", Boundary::pinned, Boundary::free, 2, roots_of(fe::pinned_free)},
      {"free-pinned", Boundary::free, Boundary::pinned, 2, roots_of(fe::pinned_free)},
      {"free-free (two rigid-body modes)", Boundary::free, Boundary::free, 4, roots_of(fe::free_free)},
      {"clamped-clamped", Boundary::clamped, Boundary::clamped, 0, roots_of(fe::free_free)},
      {"clamped-pinned", Boundary::clamped, Boundary::pinned, 0, roots_of(fe::pinned_free)},
      {"pinned-clamped", Boundary::pinned, Boundary::clamped, 0, roots_of(fe::pinned_free)},
      {"sliding-free (rigid translation at 0)", Boundary::sliding, Boundary::free, 2, roots_of(fe::sliding_free)},
      {"free-sliding", Boundary::free, Boundary::sliding, 2, roots_of(fe::sliding_free)},
      // sliding-clamped: w = A cosh + C cos, w(1) = w'(1) = 0 gives the sliding-free equation
      {"sliding-clamped", Boundary::sliding, Boundary::clamped, 0, roots_of(fe::sliding_free)},
      // pinned-pinned: sin b sinh b = 0, b = n pi
      {"pinned-pinned", Boundary::pinned, Boundary::pinned, 0, multiples_of_pi(0)},
      // sliding-sliding: sin b sinh b = 0 as well, plus the rigid translation
      {"sliding-sliding", Boundary::sliding, Boundary::sliding, 2, multiples_of_pi(0)},
      // sliding-pinned: w = A cosh + C cos, w(1) = w''(1) = 0 gives cos b cosh b = 0, b = (n - 1/2) pi
      {"sliding-pinned", Boundary::sliding, Boundary::pinned, 0, multiples_of_pi(-0.5L)},
  };
  const int count = 10;
  for (const auto& c : cases) {
    SECTION(c.name) {
      // L = 1, EI = mu = 1: omega = b^2
      const BasicChain<S> beam({BasicBeam<S>{S(1), S(1), S(1)}}, c.left, c.right);
      RootSearchOptions<S> options;
      options.count = count;
      const auto found = find_eigenvalues(beam, options);
      INFO(c.name << ": " << found.message);
      REQUIRE(found.certified);
      const auto expected = flexarm_test::beam_spectrum(c.zeros, c.betas(count), 1, 1, 1, count);
      const double worst = worst_relative_error(found, expected);
      INFO("worst relative error " << worst);
      CHECK(worst <= closed_form_tolerance<S>());
    }
  }
}

TEMPLATE_TEST_CASE("damped beams: each mode's roots solve s^2 + c omega_k^2 s + omega_k^2 = 0", "[chain][closed_forms][damped]",
                   double, long double) {
  // Kelvin-Voigt damping (EI -> EI (1 + c s)) keeps the mode shapes of a uniform beam and turns
  // each undamped frequency omega_k (the frequency equation's) into the pair
  // s = -c omega_k^2 / 2 +- i omega_k sqrt(1 - c^2 omega_k^2 / 4), |s| = omega_k; rigid-body
  // roots stay at 0. c = 1e-4: the first 10 roots reach omega ~ 1100, damping ratio 0.055,
  // well inside the count's limit |s| < 1/(2c) = 5000.
  using S = TestType;
  const Real c = 1e-4L;
  const std::vector<BoundaryCase> cases{
      {"clamped-free", Boundary::clamped, Boundary::free, 0, roots_of(fe::clamped_free)},
      {"free-free (two rigid-body modes)", Boundary::free, Boundary::free, 4, roots_of(fe::free_free)},
      {"pinned-pinned", Boundary::pinned, Boundary::pinned, 0, multiples_of_pi(0)},
  };
  const int count = 10;
  for (const auto& bc : cases) {
    SECTION(bc.name) {
      BasicBeam<S> beam{S(1), S(1), S(1)};
      beam.damping_time = S(c);
      RootSearchOptions<S> options;
      options.count = count;
      const auto found = find_eigenvalues(BasicChain<S>({beam}, bc.left, bc.right), options);
      INFO(bc.name << ": " << found.message);
      REQUIRE(found.certified);
      REQUIRE(static_cast<int>(found.roots.size()) == count);
      std::vector<ComplexL> expected(static_cast<std::size_t>(bc.zeros), ComplexL(0));
      for (const Real b : bc.betas(count)) {
        const Real w = b * b;  // L = EI = mu = 1
        const ComplexL root(-c * w * w / 2, w * std::sqrt(1 - c * c * w * w / 4));
        expected.push_back(root);
        expected.push_back(std::conj(root));
      }
      expected.resize(static_cast<std::size_t>(count));
      double worst = 0;
      for (const auto& e : expected) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& r : found.roots)
          best = std::min(best, static_cast<double>(std::abs(ComplexL(r.value.real(), r.value.imag()) - e)));
        if (std::abs(e) == 0) {
          CHECK(best <= 1e-12);  // the zero roots: deflated exactly
          continue;
        }
        const double err = best / static_cast<double>(std::abs(e));
        INFO("expected (" << static_cast<double>(e.real()) << ", " << static_cast<double>(e.imag()) << "): error " << err);
        // as the undamped roots (450 eps): the damping moves each root by a real shift only
        CHECK(err <= closed_form_tolerance<S>());
        worst = std::max(worst, err);
      }
      INFO("worst relative error " << worst);
      CHECK(worst <= closed_form_tolerance<S>());
    }
  }
}

TEST_CASE("damped beams: splitting a beam into pieces does not move an eigenvalue", "[chain][closed_forms][damped]") {
  // The identity T(L1 + L2 + L3) = T(L3) T(L2) T(L1) holds for the damped beam as for the
  // undamped one; the pieces take the damped compound each (no shared factors), and with a
  // joint and a tip mass the chain is not a closed form. 12 roots; c = 2e-3 (limit |s| < 250).
  Beam whole{1.5, 2.0, 0.8};
  whole.damping_time = 2e-3;
  Beam a = whole, b = whole, c = whole;
  a.length = 0.4;
  b.length = 0.7;
  c.length = 0.4;
  const RotaryJoint joint{2.0, 0.0, 0.0, 0.0, true};
  const PointMass tip{0.3, 0.02};
  const Chain one({joint, whole, tip}, Boundary::clamped, Boundary::free);
  const Chain split({joint, a, b, c, tip}, Boundary::clamped, Boundary::free);
  RootSearchOptions<double> options;
  options.count = 12;
  const auto r1 = find_eigenvalues(one, options), r3 = find_eigenvalues(split, options);
  INFO(r1.message << " / " << r3.message);
  REQUIRE(r1.certified);
  REQUIRE(r3.certified);
  REQUIRE(r1.roots.size() == r3.roots.size());
  double worst = 0;
  for (std::size_t k = 0; k < r1.roots.size(); ++k) {
    const double err = std::abs(r1.roots[k].value - r3.roots[k].value) / std::abs(r1.roots[k].value);
    INFO("root " << k << ": " << r1.roots[k].value << " against " << r3.roots[k].value);
    worst = std::max(worst, err);
    CHECK(r1.roots[k].value.real() < 0);  // every mode is damped
  }
  INFO("worst relative difference " << worst);
  // both are roots to rounding (each ~1e-15 relative); 1e-13 covers the conditioning of the
  // higher roots, as the undamped splitting identity in characteristic.test.cpp
  CHECK(worst <= 1e-13);
}

TEMPLATE_TEST_CASE("beam roots scale as omega = b^2 sqrt(EI/mu) / L^2", "[chain][closed_forms]", double, long double) {
  using S = TestType;
  // Non-unit parameters check the beta of sec. 3.2 (beta^4 = -s^2 L^4 mu / EI) and the scaling
  // of every entry of T by L, EI and a = L^2/EI.
  const Real L = 2.5L, EI = 3.0L, mu = 0.4L;
  const int count = 10;
  for (const auto& [left, right, f, zeros] :
       {std::tuple{Boundary::clamped, Boundary::free, &fe::clamped_free, 0},
        std::tuple{Boundary::free, Boundary::free, &fe::free_free, 4},
        std::tuple{Boundary::pinned, Boundary::free, &fe::pinned_free, 2}}) {
    // L, EI, mu are rounded to S: the reference uses the same rounded values
    const BasicChain<S> beam({BasicBeam<S>{S(L), S(EI), S(mu)}}, left, right);
    RootSearchOptions<S> options;
    options.count = count;
    const auto found = find_eigenvalues(beam, options);
    INFO(to_string(left) << "-" << to_string(right) << ": " << found.message);
    REQUIRE(found.certified);
    const auto expected =
        flexarm_test::beam_spectrum(zeros, flexarm_test::positive_roots(f, count), Real(S(L)), Real(S(EI)), Real(S(mu)), count);
    CHECK(worst_relative_error(found, expected) <= closed_form_tolerance<S>());
  }
}

TEMPLATE_TEST_CASE("cantilever with a tip mass, m / (mu L) = 1", "[chain][closed_forms]", double, long double) {
  using S = TestType;
  // Frequency equation (derived in reference_roots.hpp, cantilever_tip_body with gamma = 0):
  //   1 + cos b cosh b + b (m / (mu L)) (cos b sinh b - sin b cosh b) = 0.
  auto f = [](Real b) { return fe::cantilever_tip_body(b, 1, 0); };
  const auto betas = flexarm_test::positive_roots(f, 10);
  // The values quoted in the issue, to 8 decimals (1e-8 absolute is their rounding).
  CHECK(std::abs(static_cast<double>(betas[0]) - 1.24791741) < 1e-8);
  CHECK(std::abs(static_cast<double>(betas[1]) - 4.03113944) < 1e-8);

  // Non-unit parameters so that the mass ratio, not the mass, is what is held at 1.
  // (L, EI, mu, m exact in binary: m / (mu L) is exactly 1 in both scalars)
  const S L = S(1.5), EI = S(4), mu = S(2), m = mu * L;
  const BasicChain<S> arm({BasicBeam<S>{L, EI, mu}, BasicPointMass<S>{m, S(0)}}, Boundary::clamped, Boundary::free);
  RootSearchOptions<S> options;
  options.count = 20;
  const auto found = find_eigenvalues(arm, options);
  REQUIRE(found.certified);
  const auto expected = flexarm_test::beam_spectrum(0, betas, Real(L), Real(EI), Real(mu), 20);
  const double worst = worst_relative_error(found, expected);
  INFO("worst relative error " << worst);
  CHECK(worst <= closed_form_tolerance<S>());
}

TEMPLATE_TEST_CASE("cantilever with a tip rotary inertia, with and without a tip mass", "[chain][closed_forms]", double,
                   long double) {
  using S = TestType;
  // Frequency equation, alpha = m / (mu L), gamma = J / (mu L^3) (derivation in
  // reference_roots.hpp, cantilever_tip_body):
  //   1 + cos b cosh b + alpha b (cos b sinh b - sin b cosh b)
  //     - gamma b^3 (cos b sinh b + sin b cosh b) + alpha gamma b^4 (1 - cos b cosh b) = 0.
  // A wrong sign of the rotary-inertia entry of the point mass's T (M jumps by J s^2 psi)
  // would flip the sign of gamma and move every root.
  const S L = S(0.8), EI = S(2), mu = S(1.25);
  for (const auto& [alpha_exact, gamma_exact] : {std::pair{0.0L, 0.5L}, std::pair{1.0L, 0.1L}, std::pair{0.3L, 0.02L}}) {
    const S m = static_cast<S>(alpha_exact) * mu * L;
    const S J = static_cast<S>(gamma_exact) * mu * L * L * L;
    // the ratios the chain actually has (m and J carry a rounding or two of S; the reference
    // is solved for these, so that it tests the roots and not the rounding of the parameters)
    const Real alpha = Real(m) / (Real(mu) * Real(L)), gamma = Real(J) / (Real(mu) * Real(L) * Real(L) * Real(L));
    const BasicChain<S> arm({BasicBeam<S>{L, EI, mu}, BasicPointMass<S>{m, J}}, Boundary::clamped, Boundary::free);
    RootSearchOptions<S> options;
    options.count = 20;
    const auto found = find_eigenvalues(arm, options);
    INFO("alpha " << static_cast<double>(alpha) << " gamma " << static_cast<double>(gamma) << ": " << found.message);
    REQUIRE(found.certified);
    auto f = [a = alpha, g = gamma](Real b) { return fe::cantilever_tip_body(b, a, g); };
    const auto expected = flexarm_test::beam_spectrum(0, flexarm_test::positive_roots(f, 10), Real(L), Real(EI), Real(mu), 20);
    const double worst = worst_relative_error(found, expected);
    INFO("worst relative error " << worst);
    CHECK(worst <= closed_form_tolerance<S>());
  }
}
