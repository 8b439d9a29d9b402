// SPDX-License-Identifier: MIT
// Accuracy and residual independent of physical units (issue 13, item 4): the three-joint arm in
// SI units of examples/specs/three_joint_si.json against long double, the same arms in other
// units, and the first 1000 cantilever roots against the frequency equation.
//
// Why no scaling of the states is needed for the roots: every operation of the characteristic
// function combines quantities of one physical dimension, so a change of units (a diagonal
// similarity of [-w, psi, M, V]) multiplies each intermediate value by a fixed factor, and
// floating-point arithmetic is scale-invariant away from overflow and underflow. The residual,
// |D| over the magnitudes of D's terms (docs/residual.md), is a ratio of two such quantities
// with the same factor: the same number in any units.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/io/spec.hpp"
#include "flexarm/roots/search.hpp"
#include "support/reference_roots.hpp"
#include "support/scalar_cast.hpp"

using namespace flexarm;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

Chain si_arm() {
  return load_spec(std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/three_joint_si.json").plant.chain();
}

RootSet<double> first_roots_of(const Chain& chain, int count) {
  RootSearchOptions<double> options;
  options.count = count;
  return find_eigenvalues(chain, options);
}

// The same chain in other units: a length multiplied by a, a mass by m, a time by t; each
// parameter by its dimension (EI: m a^3 / t^2, mu: m / a, torsional stiffness and gains:
// m a^2 / t^2, their dampers m a^2 / t, ground springs m / t^2, their dampers m / t, rotary
// inertia m a^2), and every eigenvalue s by 1 / t.
Chain in_units(const Chain& chain, double a, double m, double t) {
  std::vector<Element> out;
  for (const auto& e : chain.elements()) {
    if (const auto* b = std::get_if<Beam>(&e))
      out.push_back(Beam{b->length * a, b->EI * m * a * a * a / (t * t), b->mu * m / a});
    else if (const auto* j = std::get_if<RotaryJoint>(&e))
      out.push_back(RotaryJoint{j->stiffness * m * a * a / (t * t), j->damping * m * a * a / t,
                                j->position_gain * m * a * a / (t * t), j->velocity_gain * m * a * a / t, j->actuated});
    else if (const auto* p = std::get_if<PointMass>(&e))
      out.push_back(PointMass{p->mass * m, p->inertia * m * a * a});
    else if (const auto* g = std::get_if<TranslationalSpring>(&e))
      out.push_back(TranslationalSpring{g->stiffness * m / (t * t), g->damping * m / t});
    else if (const auto* l = std::get_if<RigidLink>(&e))
      out.push_back(RigidLink{l->length * a});
    else
      throw std::logic_error("in_units: an element type this test does not know");
  }
  return Chain(out, chain.left(), chain.right());
}

struct Units {
  const char* name;
  double a, m, t;
  bool powers_of_two;
};

// powers of two (every scaled parameter exact) and decimal or odd factors (one or two roundings
// per parameter)
const Units kUnits[] = {{"a = 2^-3, m = 2^5, t = 2^-4", 0.125, 32.0, 0.0625, true},
                        {"a = 2^4, m = 2^-7, t = 2^3", 16.0, 1.0 / 128, 8.0, true},
                        {"mm, g, ms", 1e3, 1e3, 1e-3, false},
                        {"in, lb, t = 7.3", 0.0254, 0.4536, 7.3, false}};

}  // namespace

TEST_CASE("the SI arm: its first 50 roots against long double, residuals at rounding", "[roots][units]") {
  const Chain arm = si_arm();
  const BasicChain<long double> arm_ld = flexarm::testing::chain_cast<long double>(arm);
  const auto found = first_roots_of(arm, 50);
  RootSearchOptions<long double> options_ld;
  options_ld.count = 50;
  const auto reference = find_eigenvalues(arm_ld, options_ld);
  INFO(found.message << " / long double: " << reference.message);
  REQUIRE(found.certified);
  REQUIRE(reference.certified);
  REQUIRE(found.roots.size() == reference.roots.size());
  REQUIRE(found.roots.size() >= 50);
  double worst = 0, worst_residual = 0, worst_residual_ld = 0;
  for (std::size_t k = 0; k < found.roots.size(); ++k) {
    const std::complex<long double> r(found.roots[k].value.real(), found.roots[k].value.imag());
    const auto e = reference.roots[k].value;
    REQUIRE(std::abs(e) > 0);  // the clamped arm has no rigid-body mode
    const double err = static_cast<double>(std::abs(r - e) / std::abs(e));
    INFO("root " << k << ": " << found.roots[k].value << ", relative difference " << err << ", residual "
                 << found.roots[k].residual << " (long double " << static_cast<double>(reference.roots[k].residual) << ")");
    // the target, 1e-13 (450 eps): the double roots are as accurate as a unit-parameter
    // chain's, a few eps (measured <= 4.4e-16); long double is ~2000 times finer, so the
    // difference is the double root's own error
    CHECK(err <= 1e-13);
    // the residual of an accepted root is the rounding of D's terms: a few eps (measured <= 8e-17;
    // the former residual ran from 1e-13 to 1.0 over these roots); the bound 1e-12
    CHECK(found.roots[k].residual <= 1e-12);
    // and in long double at long-double rounding (eps 1.1e-19; measured <= 3e-20): 1e-16 would
    // still fail a residual that kept the units' ~1e-4 .. 1e-2 (1e-2 measured before)
    CHECK(reference.roots[k].residual <= 1e-16L);
    worst = std::max(worst, err);
    worst_residual = std::max(worst_residual, found.roots[k].residual);
    worst_residual_ld = std::max(worst_residual_ld, static_cast<double>(reference.roots[k].residual));
  }
  WARN("SI arm, " << found.roots.size() << " roots: worst relative difference to long double " << worst
                  << ", worst residual " << worst_residual << " (long double " << worst_residual_ld << ")");
}

TEST_CASE("a change of units changes no root and no residual", "[roots][units]") {
  // Three chains: the SI arm (beams, damped joints, a heavy payload), Fig. 4-1 (unit parameters,
  // the soft joint) and one without beams (springs with a damper, masses, a rigid link).
  const std::vector<std::pair<const char*, Chain>> chains{
      {"SI arm", si_arm()},
      {"Fig. 4-1", Chain({Beam{0.5, 1.0, 1.0}, RotaryJoint{1e-6, 0.0, 0.0, 0.0, true}, Beam{0.5, 1.0, 1.0}},
                         Boundary::clamped, Boundary::free)},
      {"no beams", Chain({TranslationalSpring{4e4, 30.0}, PointMass{100.0, 0.0}, RigidLink{2.0}, PointMass{200.0, 10.0},
                          TranslationalSpring{1e4, 0.0}},
                         Boundary::free, Boundary::free)}};
  for (const auto& [name, chain] : chains) {
    const auto reference = first_roots_of(chain, 30);
    INFO(name << ": " << reference.message);
    REQUIRE(reference.certified);
    const double scale = std::abs(reference.roots.back().value);
    for (const Units& u : kUnits) {
      const Chain scaled = in_units(chain, u.a, u.m, u.t);
      INFO("units " << u.name);
      // (a) the residual at the same points, on and off the axis from 1e-3 to 3 times the
      // largest root found: a ratio of two numbers that the change of units scales alike, so
      // it changes only by rounding. Rounded parameters and intermediates perturb D by a few
      // eps of its terms (times |beta| for a beam, |beta| <= 9 here), so eta moves by that much
      // in absolute terms (it is itself |D| / terms); with powers of two only the square root
      // of an odd power of two in beta and the renormalisations by non-powers of two round.
      // Measured: <= 8 eps over all cases (0 on the SI arm and on the chain without beams for
      // a = 2^-3, m = 2^5, t = 2^-4, where every operation is scaled exactly); bound 256 eps.
      double worst_point = 0;
      for (double r : {1e-3, 1e-2, 0.1, 0.3, 1.0, 3.0})
        for (double angle : {0.5, 0.55, 0.7, 0.95}) {
          const complex s = std::polar(r * scale, angle * 3.14159265358979323846);
          const double eta = characteristic(chain, s).relative, eta_scaled = characteristic(scaled, s / u.t).relative;
          INFO("s = " << s << ": residual " << eta << ", in the other units " << eta_scaled);
          CHECK(std::abs(eta - eta_scaled) <= 256 * kEps);
          worst_point = std::max(worst_point, std::abs(eta - eta_scaled));
        }
      // (b) the roots: the same after conversion. With powers of two the parameters are exact and
      // the values of D are the original's scaled by a power of two, but the logarithms of their
      // log scales (which Muller compares) round: the roots agree to a few eps (measured <= 1.9 eps), bound
      // 32 eps. With decimal factors each parameter carries one or two roundings, which move a
      // simple root by a few eps (measured <= 2.8 eps), bound 64 eps. Either bound is far below
      // a unit effect: the former residual moved ~1e6-fold across these units.
      const auto found = first_roots_of(scaled, 30);
      INFO(found.message);
      REQUIRE(found.certified);
      REQUIRE(found.roots.size() == reference.roots.size());
      const double bound = (u.powers_of_two ? 32 : 64) * kEps;
      double worst_root = 0;
      for (std::size_t k = 0; k < found.roots.size(); ++k) {
        const complex expected = reference.roots[k].value / u.t;
        const double err = std::abs(found.roots[k].value - expected) / std::abs(expected);
        INFO("root " << k << ": relative difference " << err << ", residuals " << reference.roots[k].residual << " and "
                     << found.roots[k].residual);
        CHECK(err <= bound);
        // both residuals at rounding (measured <= 1.1e-15 over all cases): the same number to
        // rounding, in absolute terms, as in (a), although the roots differ by a few eps
        CHECK(found.roots[k].residual <= 1e-12);
        CHECK(std::abs(found.roots[k].residual - reference.roots[k].residual) <= 256 * kEps);
        worst_root = std::max(worst_root, err);
      }
      WARN(name << ", " << u.name << ": residuals differ by at most " << worst_point / kEps << " eps, roots by "
                << worst_root / kEps << " eps");
    }
  }
}

TEST_CASE("the residual is continuous: it grows linearly with the distance from a root", "[roots][units]") {
  // A backward-error-like residual must measure how far s is from a root on a fixed scale:
  // near a simple root D(s (1 + d)) ~ s D'(s) d, and the terms barely change, so eta grows
  // in proportion to d (and does so in any units). The SI arm's 20th root, moved by
  // d = 1e-9 and 1e-7 relative: the ratio of the residuals is 100 to O(d) and the rounding of
  // the smaller one (~1e-16 against eta(1e-9) ~ 1e-9 * |s D'| / terms); 10 % is generous.
  const Chain arm = si_arm();
  const auto found = first_roots_of(arm, 20);
  REQUIRE(found.certified);
  const complex root = found.roots[19].value;
  for (const Units& u : kUnits) {
    const Chain scaled = in_units(arm, u.a, u.m, u.t);
    const double small = characteristic(scaled, root * (1.0 + 1e-9) / u.t).relative;
    const double large = characteristic(scaled, root * (1.0 + 1e-7) / u.t).relative;
    INFO(u.name << ": residual " << small << " at 1e-9 from the root, " << large << " at 1e-7");
    CHECK(large / small == Approx(100.0).epsilon(0.1));
    CHECK(large < 1e-3);  // still near the root (far from one it is O(1): tests/chain/characteristic.test.cpp)
  }
}

TEST_CASE("the first 1000 cantilever roots against the frequency equation, residuals at rounding", "[roots][units]") {
  // 1 + cos b cosh b = 0 (support/reference_roots.hpp, solved independently in long double to
  // ~4e-19), s = +-i b^2 for L = EI = mu = 1: 500 pairs.
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  const auto betas = flexarm_test::positive_roots(flexarm_test::frequency_equation::clamped_free, 500);
  const auto found = first_roots_of(beam, 1000);
  INFO(found.message);
  REQUIRE(found.certified);
  REQUIRE(found.roots.size() == 1000);
  double worst = 0, worst_residual = 0;
  for (std::size_t k = 0; k < found.roots.size(); ++k) {
    const long double omega = betas[k / 2] * betas[k / 2];
    const std::complex<long double> r(found.roots[k].value.real(), found.roots[k].value.imag());
    const std::complex<long double> expected(0, r.imag() < 0 ? -omega : omega);  // each pair: both signs
    const double err = static_cast<double>(std::abs(r - expected) / omega);
    INFO("root " << k << ": " << found.roots[k].value << ", relative error " << err << ", residual " << found.roots[k].residual);
    // the 1e-14 (45 eps): a root of D is accurate to a few eps at any mode number
    // (tests/chain/closed_forms.test.cpp derives why; measured <= 5e-16)
    CHECK(err <= 1e-14);
    // at the root rounded to double the residual's floor is ~0.27 b eps (tests/chain/
    // characteristic.test.cpp), b <= 1572 here: <= 1e-13 (measured 1.1e-13 worst, at root
    // 960); the bound 1e-12 leaves a margin of ~10
    CHECK(found.roots[k].residual <= 1e-12);
    worst = std::max(worst, err);
    worst_residual = std::max(worst_residual, found.roots[k].residual);
  }
  WARN("first 1000 cantilever roots: worst relative error " << worst << ", worst residual " << worst_residual);
}
