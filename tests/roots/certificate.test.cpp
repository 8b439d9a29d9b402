// SPDX-License-Identifier: MIT
// RootSearchOptions::certificate (issue 13, item 1): find_eigenvalues certifies a conservative
// chain by the Wittrick-Williams count (automatic, the default) and everything else by the
// argument principle. The two paths are independent algorithms on the same D(s) (a count of
// natural frequencies from the dynamic stiffness's pivots with a bracketed solve along the axis,
// against a contour's winding with Muller runs in the plane), so on every conservative chain
// they must give the same count and the same roots; damped chains must keep the contour.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "flexarm/plant/plant_characteristic.hpp"
#include "flexarm/roots/search.hpp"
#include "flexarm/roots/wittrick_williams.hpp"

using namespace flexarm;

namespace certificate_test {

struct NamedChain {
  std::string name;
  Chain chain;
  int count;  ///< roots asked for (conjugates and zero roots counted)
  /// false: the count cannot certify this chain and automatic must fall back to the contour (a
  /// frequency with no sign change of D in the count's interval: a double frequency, or the
  /// count's rounding behind a very stiff support)
  bool counted = true;
};

/// Every conservative chain of the tests: Fig. 4-1 (tests/roots, tests/design), the cantilever
/// and its pinned, free and sliding variants (tests/chain/closed_forms), masses, springs, rigid
/// links and bodies (tests/roots/wittrick_williams, tests/elements/lumped), a joint spring with
/// position-only feedback (case 2's kp), the closely spaced pairs and the two-span beam of
/// tests/roots/certification, the hinge chains with rigid-body motions.
std::vector<NamedChain> conservative_chains() {
  const Beam half{0.5, 1, 1}, unit{1, 1, 1};
  const RotaryJoint hinge{0, 0, 0, 0, true};
  return {
      {"Fig. 4-1 arm (no dampers), 10 modes", Chain({half, RotaryJoint{1e-6, 0, 0, 0, true}, half}, Boundary::clamped, Boundary::free), 20},
      {"Fig. 4-1 arm, 7 roots (a pair cut by N)", Chain({half, RotaryJoint{1e-6, 0, 0, 0, true}, half}, Boundary::clamped, Boundary::free), 7},
      {"Fig. 4-1 arm with kp = 2.5 (position-only feedback)",
       Chain({half, RotaryJoint{1e-6, 0, 2.5, 0, true}, half}, Boundary::clamped, Boundary::free), 20},
      {"joint spring k = 4 and kp = 1.5", Chain({half, RotaryJoint{4, 0, 1.5, 0, true}, half}, Boundary::clamped, Boundary::free), 16},
      {"cantilever, 100 modes", Chain({unit}, Boundary::clamped, Boundary::free), 200},
      {"free-free beam (2 rigid-body motions)", Chain({unit}, Boundary::free, Boundary::free), 12},
      {"free-free beam, 3 roots (inside the zeros)", Chain({unit}, Boundary::free, Boundary::free), 3},
      {"pinned-free beam (1 rigid-body motion)", Chain({unit}, Boundary::pinned, Boundary::free), 12},
      {"pinned-pinned beam", Chain({unit}, Boundary::pinned, Boundary::pinned), 12},
      {"clamped-pinned beam", Chain({unit}, Boundary::clamped, Boundary::pinned), 12},
      {"sliding-sliding beam", Chain({unit}, Boundary::sliding, Boundary::sliding), 12},
      // two unit links on a free hinge: the inner link clamped-pinned and the outer pinned-free
      // share tan b = tanh b, so the arm has double frequencies (D does not change sign there)
      {"hinged arm, clamped-free (1 rigid-body motion, double frequencies)", Chain({unit, hinge, unit}, Boundary::clamped, Boundary::free),
       12, false},
      {"hinged arm, free-free (3 rigid-body motions)", Chain({unit, hinge, unit}, Boundary::free, Boundary::free), 14},
      {"free-free beam with masses",
       Chain({PointMass{0.3, 0.01}, Beam{0.6, 2, 1}, PointMass{0.2, 0.0}, Beam{0.4, 2, 1}, PointMass{0.5, 0.02}}, Boundary::free,
             Boundary::free),
       16},
      {"joints, rigid links, a spring and a rigid body",
       Chain({Beam{0.3, 2, 0.5}, PointMass{0.2, 0.01}, RigidLink{0.1}, RotaryJoint{5, 0, 0, 0, false}, Beam{0.7, 1, 1.5},
              TranslationalSpring{3, 0}, RigidBody{0.3, 0.02, 0.2, 0.05}, Beam{0.4, 0.5, 1}},
             Boundary::pinned, Boundary::free),
       16},
      {"ground springs on a free-free beam, a payload on a rigid link",
       Chain({TranslationalSpring{50, 0}, unit, TranslationalSpring{20, 0}, RigidLink{0.25}, PointMass{0.4, 0.05}}, Boundary::free,
             Boundary::free),
       12},
      {"two-span beam on a stiff support", Chain({unit, TranslationalSpring{1e5, 0.0}, unit}, Boundary::pinned, Boundary::pinned), 16},
      // the count's switch moves by ~5e-7 relative behind the 1e12 support (measured), more than
      // the pairs' split in places: no sign change of D in some intervals
      {"closely spaced pairs (1e-6 apart)",
       Chain({unit, TranslationalSpring{1e12, 0.0}, RotaryJoint{5e-6}, unit}, Boundary::pinned, Boundary::pinned), 12, false},
      {"no beams: a rigid body on two springs",
       Chain({TranslationalSpring{3, 0}, RigidBody{2, 0.4, 1.2, 0.5}, TranslationalSpring{5, 0}}, Boundary::free, Boundary::free), 6},
  };
}

RootSearchOptions<double> with(int count, Certificate certificate) {
  RootSearchOptions<double> options;
  options.count = count;
  options.certificate = certificate;
  return options;
}

int zeros(const RootSet<double>& set) {
  int n = 0;
  for (const auto& r : set.roots) n += r.value == complex(0);
  return n;
}

}  // namespace certificate_test

using namespace certificate_test;

TEST_CASE("certificate: on every conservative chain the count and the contour give the same roots", "[roots][certificate]") {
  // Tolerance 1e-12 relative: the contour's roots stop at Muller's 1e-13 relative step (it
  // converges superlinearly, so they are nearer), the count's bracket closes to 4 eps; 1e-12
  // covers both stopping rules with a factor of ten (observed ~1e-15). Zero roots are exact on
  // both paths (counted, divided out), so they must agree exactly.
  for (const auto& t : conservative_chains()) {
    INFO(t.name);
    REQUIRE(is_conservative(t.chain));
    const auto counted = find_eigenvalues(t.chain, with(t.count, Certificate::automatic));
    const auto contour = find_eigenvalues(t.chain, with(t.count, Certificate::argument_principle));
    INFO("count: " << counted.message << "\ncontour: " << contour.message);
    REQUIRE(contour.certificate == Certificate::argument_principle);
    REQUIRE(contour.certified);
    REQUIRE(counted.certified);
    CHECK(counted.status == Status::converged);
    if (!t.counted) {
      // the fallback: the contour's own result, bit for bit, and the message says why
      CHECK(counted.certificate == Certificate::argument_principle);
      CHECK_THAT(counted.message, Catch::Contains("Wittrick-Williams count could not certify"));
      REQUIRE(counted.roots.size() == contour.roots.size());
      for (std::size_t k = 0; k < contour.roots.size(); ++k) CHECK(counted.roots[k].value == contour.roots[k].value);
      CHECK(counted.evaluations > contour.evaluations);
      // and the forced count says it cannot certify, without throwing
      const auto forced = find_eigenvalues(t.chain, with(t.count, Certificate::wittrick_williams));
      CHECK(forced.certificate == Certificate::wittrick_williams);
      CHECK_FALSE(forced.certified);
      continue;
    }
    CHECK(counted.certificate == Certificate::wittrick_williams);
    // the same count: as many roots found, and the same number counted in the disc
    REQUIRE(counted.roots.size() == contour.roots.size());
    CHECK(counted.found_in_disc == contour.found_in_disc);
    REQUIRE(counted.counted_in_disc.has_value());
    CHECK(*counted.counted_in_disc == *contour.counted_in_disc);
    CHECK(counted.found_in_disc == static_cast<int>(counted.roots.size()));
    CHECK(zeros(counted) == zeros(contour));
    for (std::size_t k = 0; k < contour.roots.size(); ++k) {
      const complex a = counted.roots[k].value, b = contour.roots[k].value;
      INFO("root " << k << ": " << a << " (count) against " << b << " (contour)");
      if (b == complex(0)) {
        CHECK(a == complex(0));
        continue;
      }
      CHECK(std::abs(a - b) <= 1e-12 * std::abs(b));
      CHECK(a.real() == 0.0);  // the count's roots are on the axis by construction
      // the residual is the characteristic's at the root, as on the contour path
      CHECK(counted.roots[k].residual == characteristic(t.chain, a).relative);
      CHECK(counted.roots[k].residual <= 1e-12);
    }
    // the radius: both halfway between the last root kept and the next (for a chain without
    // beams, 4 times the largest), so they agree to the roots' accuracy
    CHECK(std::abs(counted.radius - contour.radius) <= 1e-12 * contour.radius);
    // and the count is an independent check of the contour's certificate there
    const auto at_radius = count_natural_frequencies_below(t.chain, contour.radius);
    REQUIRE(at_radius.status == Status::converged);
    CHECK(2 * at_radius.count == *contour.counted_in_disc);
    // cheaper (the point of the count): deterministic evaluation counts, not times
    CHECK(counted.evaluations < contour.evaluations);
  }
}

TEST_CASE("certificate: the count's roots match the cantilever's frequency equation", "[roots][certificate]") {
  // independent of both searches: the roots of cos b cosh b = -1 by Newton in long double (as
  // tests/roots/search.test.cpp), omega = b^2 for the unit beam; 450 eps as there (the roots of
  // the stable characteristic are within a few eps, the bracket closes to 4 eps)
  const Chain cantilever({Beam{1, 1, 1}}, Boundary::clamped, Boundary::free);
  const auto roots = find_eigenvalues(cantilever, with(60, Certificate::automatic));
  REQUIRE(roots.certified);
  REQUIRE(roots.certificate == Certificate::wittrick_williams);
  REQUIRE(roots.roots.size() == 60u);
  for (int n = 1; n <= 30; ++n) {
    long double b = (n - 0.5L) * 3.14159265358979323846264338327950288L;
    for (int it = 0; it < 50; ++it) b -= (std::cos(b) + 1.0L / std::cosh(b)) / (-std::sin(b) - std::tanh(b) / std::cosh(b));
    const double exact = static_cast<double>(b * b);
    const complex upper = roots.roots[static_cast<std::size_t>(2 * n - 1)].value;
    CHECK(roots.roots[static_cast<std::size_t>(2 * n - 2)].value == std::conj(upper));
    CHECK(std::abs(upper.imag() - exact) <= 450 * 2.220446049250313e-16 * exact);
  }
}

TEST_CASE("certificate: a joint closed by position-only feedback through the plant takes the count", "[roots][certificate]") {
  // the joint angle fed back to the joint torque folds into kp (Plant::with_output_feedback), so
  // the closed loop is a conservative chain and find_eigenvalues(plant) is the chain's search
  const Chain fig41({Beam{0.5, 1, 1}, RotaryJoint{1e-6, 0, 0, 0, true}, Beam{0.5, 1, 1}}, Boundary::clamped, Boundary::free);
  const Plant plant(fig41, {{SensorKind::joint_angle, 1, 0.0, "angle"}}, {{ActuatorKind::joint_torque, 1, 0.0, "torque"}});
  Eigen::MatrixXd k(1, 1);
  k << 2.5;
  const Plant closed = plant.with_output_feedback(k);
  REQUIRE_FALSE(closed.has_output_feedback());
  const auto counted = find_eigenvalues(closed, with(12, Certificate::automatic));
  const auto contour = find_eigenvalues(closed, with(12, Certificate::argument_principle));
  REQUIRE(counted.certified);
  REQUIRE(contour.certified);
  CHECK(counted.certificate == Certificate::wittrick_williams);
  REQUIRE(counted.roots.size() == contour.roots.size());
  for (std::size_t i = 0; i < contour.roots.size(); ++i)  // 1e-12: as in the first test case
    CHECK(std::abs(counted.roots[i].value - contour.roots[i].value) <= 1e-12 * std::abs(contour.roots[i].value));
  // a gain that does not fold into a joint (the tip deflection to the torque) is a bordered
  // closed loop: the contour, and a forced count is refused by name
  const Plant tip(fig41, {{SensorKind::deflection, 2, 0.5, "tip"}}, {{ActuatorKind::joint_torque, 1, 0.0, "torque"}});
  Eigen::MatrixXd kt(1, 1);
  kt << 0.3;
  const Plant bordered = tip.with_output_feedback(kt);
  REQUIRE(bordered.has_output_feedback());
  CHECK(find_eigenvalues(bordered, with(6, Certificate::automatic)).certificate == Certificate::argument_principle);
  CHECK_THROWS_WITH(find_eigenvalues(bordered, with(6, Certificate::wittrick_williams)), Catch::Contains("certificate"));
}

TEST_CASE("certificate: damped chains keep the contour, a forced count on them is refused by name", "[roots][certificate]") {
  const Beam half{0.5, 1, 1};
  Beam damped_half = half;
  damped_half.damping_time = 1e-3;  // Kelvin-Voigt: the singularity at s = -1000, far beyond 8 roots
  const std::vector<Chain> damped{
      Chain({half, RotaryJoint{1e-6, 0.05, 0, 0, true}, half}, Boundary::clamped, Boundary::free),  // a joint damper
      Chain({half, RotaryJoint{1e-6, 0, 2.5, 0.7, true}, half}, Boundary::clamped, Boundary::free),  // velocity feedback (case 2)
      Chain({half, TranslationalSpring{1, 0.1}, half}, Boundary::clamped, Boundary::free),           // a damped ground spring
      Chain({half, RotaryJoint{1, 0, -2, 0, true}, half}, Boundary::clamped, Boundary::free),        // a negative joint spring
      Chain({half, RotaryJoint{1e-6, 0, 0, 0, true}, damped_half}, Boundary::clamped, Boundary::free),  // a damped beam
  };
  for (std::size_t i = 0; i < damped.size(); ++i) {
    INFO("chain " << i);
    REQUIRE_FALSE(is_conservative(damped[i]));
    const auto automatic = find_eigenvalues(damped[i], with(8, Certificate::automatic));
    const auto contour = find_eigenvalues(damped[i], with(8, Certificate::argument_principle));
    CHECK(automatic.certificate == Certificate::argument_principle);
    CHECK(automatic.certified);
    // the same search: bit for bit the same roots and cost
    REQUIRE(automatic.roots.size() == contour.roots.size());
    for (std::size_t k = 0; k < contour.roots.size(); ++k) CHECK(automatic.roots[k].value == contour.roots[k].value);
    CHECK(automatic.evaluations == contour.evaluations);
    CHECK_THROWS_AS(find_eigenvalues(damped[i], with(8, Certificate::wittrick_williams)), invalid_argument);
    CHECK_THROWS_WITH(find_eigenvalues(damped[i], with(8, Certificate::wittrick_williams)),
                      Catch::Contains("certificate") && Catch::Contains("/chain/"));
  }
  // and another characteristic function than the chain's own cannot be counted
  const Chain fig41({half, RotaryJoint{1e-6, 0, 0, 0, true}, half}, Boundary::clamped, Boundary::free);
  auto f = [&fig41](const complex& s) { return characteristic_value(fig41, s); };
  CHECK_THROWS_WITH(find_eigenvalues_of(fig41, f, with(4, Certificate::wittrick_williams)), Catch::Contains("certificate"));
}

TEST_CASE("certificate: a damped beam's roots are counted only well inside its singularity at s = -1/c", "[roots][certificate]") {
  // Kelvin-Voigt damping puts an essential singularity at s = -1/c, where infinitely many
  // overdamped roots accumulate: a disc reaching it would count nonsense. The count is taken in
  // |s| < 1/(2c) only; past that the search reports "not certified" and says why.
  Beam beam{1, 1, 1};
  beam.damping_time = 0.01;  // singularity at -100, counts in |s| < 50
  const Chain cantilever({beam}, Boundary::clamped, Boundary::free);
  const ConservativeCheck check = is_conservative(cantilever);
  CHECK_FALSE(check);
  CHECK_THAT(check.reason, Catch::Contains("/chain/0/damping_time"));
  // the first two modes (omega 3.5 and 22.0) fit inside: certified by the contour
  const auto two = find_eigenvalues(cantilever, with(4, Certificate::automatic));
  INFO(two.message);
  CHECK(two.certified);
  CHECK(two.certificate == Certificate::argument_principle);
  CHECK(two.radius < 50);
  // the third (omega 61.7) does not: not certified, and the message names the limit
  const auto three = find_eigenvalues(cantilever, with(6, Certificate::automatic));
  INFO(three.message);
  CHECK_FALSE(three.certified);
  CHECK_THAT(three.message, Catch::Contains("essential singularity") && Catch::Contains("damping_time"));
}

TEST_CASE("certificate: seeds do not change the count's roots, whatever they are", "[roots][certificate]") {
  // the count brackets every root by itself and does not use seeds: seeds from the chain's own
  // roots, from another chain, and nonsense give the unseeded result bit for bit
  const Chain chain({Beam{0.5, 1, 1}, RotaryJoint{1e-6, 0, 2.5, 0, true}, Beam{0.5, 1, 1}, PointMass{0.1, 0.001}},
                    Boundary::clamped, Boundary::free);
  const auto reference = find_eigenvalues(chain, with(10, Certificate::automatic));
  REQUIRE(reference.certified);
  REQUIRE(reference.certificate == Certificate::wittrick_williams);
  std::vector<std::vector<complex>> seed_lists{{}, {}, {complex(-3, 40), complex(0, 1e4), complex(5, 0), complex(0)}};
  for (const auto& r : reference.roots) seed_lists[0].push_back(r.value);
  const auto other = find_eigenvalues(Chain({Beam{1, 1, 1}}, Boundary::clamped, Boundary::free), with(10, Certificate::argument_principle));
  for (const auto& r : other.roots) seed_lists[1].push_back(r.value);
  for (const auto& seeds : seed_lists) {
    auto options = with(10, Certificate::automatic);
    options.seeds = seeds;
    const auto seeded = find_eigenvalues(chain, options);
    CHECK(seeded.certified);
    CHECK(seeded.certificate == Certificate::wittrick_williams);
    REQUIRE(seeded.roots.size() == reference.roots.size());
    for (std::size_t k = 0; k < reference.roots.size(); ++k) CHECK(seeded.roots[k].value == reference.roots[k].value);
    CHECK(seeded.radius == reference.radius);
  }
  // seeded and forced onto the contour, the roots are the same to the first test's 1e-12
  auto options = with(10, Certificate::argument_principle);
  options.seeds = seed_lists[0];
  const auto seeded_contour = find_eigenvalues(chain, options);
  REQUIRE(seeded_contour.certified);
  REQUIRE(seeded_contour.roots.size() == reference.roots.size());
  for (std::size_t k = 0; k < reference.roots.size(); ++k)
    CHECK(std::abs(seeded_contour.roots[k].value - reference.roots[k].value) <= 1e-12 * std::abs(reference.roots[k].value));
}

TEST_CASE("certificate: where the count cannot certify, automatic takes the contour and says so", "[roots][certificate]") {
  // A pinned arm whose joint is nearly free (k = 1e-20): one rigid-body motion (the turn about
  // the pin) and a flexible frequency ~1e-10, below the count's resolution of rigid motions
  // (1e-6 omega1, docs/wittrick_williams.md). The count refuses to tell it from a rigid motion,
  // so automatic falls back to the contour (whose zero disc, 1e-7 omega1, takes the tiny root as
  // a zero) and the message says why; a forced count reports the failure in its status.
  const Chain soft({Beam{0.5, 1, 1}, RotaryJoint{1e-20, 0, 0, 0, true}, Beam{0.5, 1, 1}}, Boundary::pinned, Boundary::free);
  REQUIRE(is_conservative(soft));
  const auto automatic = find_eigenvalues(soft, with(8, Certificate::automatic));
  const auto contour = find_eigenvalues(soft, with(8, Certificate::argument_principle));
  INFO(automatic.message);
  CHECK(automatic.certificate == Certificate::argument_principle);
  CHECK_THAT(automatic.message, Catch::Contains("Wittrick-Williams"));
  CHECK(automatic.certified == contour.certified);
  REQUIRE(automatic.roots.size() == contour.roots.size());
  for (std::size_t k = 0; k < contour.roots.size(); ++k) CHECK(automatic.roots[k].value == contour.roots[k].value);
  CHECK(automatic.evaluations > contour.evaluations);  // the count's attempt is paid for, and reported
  RootSet<double> forced;
  REQUIRE_NOTHROW(forced = find_eigenvalues(soft, with(8, Certificate::wittrick_williams)));
  CHECK(forced.certificate == Certificate::wittrick_williams);
  CHECK_FALSE(forced.certified);
  CHECK(forced.status != Status::converged);
  CHECK_THAT(forced.message, Catch::Contains("below"));
}

TEST_CASE("certificate: to_string names each certificate", "[roots][certificate]") {
  CHECK(std::string(to_string(Certificate::automatic)) == "automatic");
  CHECK(std::string(to_string(Certificate::argument_principle)) == "argument_principle");
  CHECK(std::string(to_string(Certificate::wittrick_williams)) == "wittrick_williams");
  CHECK(RootSearchOptions<double>{}.certificate == Certificate::automatic);
}
