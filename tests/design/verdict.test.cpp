// SPDX-License-Identifier: MIT
// The design verdict (design/verdict.hpp) and the exact one-joint gains
// (design/exact_joint_gains.hpp): issue 11's failure cases, each with its expected status and
// message, and the loop checked against the exact solution over a grid of targets.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "flexarm/design/design_loop.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;
using Catch::Matchers::Contains;
using flexarm::testing::paper_actuators;
using flexarm::testing::paper_arm;
using flexarm::testing::paper_cases;
using flexarm::testing::paper_sensors;

namespace {

Plant paper_plant() { return Plant(paper_arm(), paper_sensors(), paper_actuators()); }

bool any_contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

/// An arm with an elbow mass and a tip mass (and inertias) on a free actuated joint (k = 0: the
/// loop starts from the rigid-body pair at s = 0).
Plant massive_plant() {
  const Chain arm({Beam{0.6, 1.0, 1.0}, PointMass{0.2, 0.002}, RotaryJoint{0.0, 0.0, 0.0, 0.0, true}, Beam{0.4, 0.8, 0.7},
                   PointMass{0.3, 0.004}},
                  Boundary::clamped, Boundary::free);
  return Plant(arm, {{SensorKind::joint_angle, 2, 0.0, "angle"}, {SensorKind::joint_rate, 2, 0.0, "rate"}},
               {{ActuatorKind::joint_torque, 2, 0.0, "torque"}});
}

}  // namespace

TEST_CASE("exact gains: the targets are roots of the independent plain determinant", "[design][exact]") {
  // D(s) is affine in the joint impedance, so two complex evaluations give kp, kv; checked here
  // with the textbook product det P_h (chain/characteristic.hpp), which shares no code with the
  // compound-form D the solve used. On this short chain the plain determinant is accurate to
  // ~1e-14 relative to the size of its terms (|P_h| entries of order one at |s| ~ 2).
  for (const auto& c : paper_cases()) {
    const auto gains = exact_joint_gains(paper_arm(), 1, {c.target});
    INFO(c.name << ": " << gains.message);
    REQUIRE(gains.status == Status::converged);
    const Chain closed = paper_arm().with_joint_gains(1, gains.position_gain, gains.velocity_gain);
    const auto h = homogeneous_matrix(closed, c.target);
    const double terms = std::abs(h(0, 0) * h(1, 1)) + std::abs(h(0, 1) * h(1, 0));
    CHECK(std::abs(plain_determinant(closed, c.target)) <= 1e-12 * terms);
  }
}

TEST_CASE("Table 4-2: the loop's final gains are the exact gains", "[design][exact][paper]") {
  for (const auto& c : paper_cases()) {
    DesignSpec spec;
    spec.targets = {c.target};
    const auto result = design(paper_plant(), spec);
    INFO(c.name << ": " << result.message);
    REQUIRE(result.status == Status::converged);
    REQUIRE(result.exact.has_value());
    REQUIRE(result.exact->gains.status == Status::converged);
    // the loop stops within 1e-6 (relative) of the targets; the gains are smooth functions of
    // the pole positions with sensitivities of order one here, so they agree to ~1e-5 relative
    CHECK(result.position_gain == Approx(result.exact->gains.position_gain).epsilon(1e-5));
    CHECK(result.velocity_gain == Approx(result.exact->gains.velocity_gain).epsilon(1e-5));
    CHECK(result.specification_met());
    CHECK(result.exact->verdict.specification_met);
  }
}

TEST_CASE("an unstable closed loop is never reported as meeting the specification", "[design][verdict]") {
  // issue 11: one angle sensor, model order 1, target -0.5: the loop places a real pole at -0.5
  // while another closed-loop root sits at about +0.5
  const Plant plant(paper_arm(), {{SensorKind::joint_angle, 1, 0.0, "angle"}}, paper_actuators());
  DesignSpec spec;
  spec.targets = {{-0.5, 0.0}};
  spec.model_order = 1;
  const auto result = design(plant, spec);
  INFO(result.message);
  CHECK_FALSE(result.specification_met());
  CHECK_FALSE(result.verdict.stable);
  bool unstable_flagged = false;
  for (const auto& m : result.higher_modes())
    if (m.unstable && m.eigenvalue.real() > 0) unstable_flagged = true;
  CHECK(unstable_flagged);
  CHECK(any_contains(result.verdict.failures, "is not stable"));
}

TEST_CASE("a root at s = 0 has no damping ratio and fails the stability test, not the light-damping one", "[design][verdict][rigid]") {
  // a hand-made certified root list (the verdict's input): a rigid-body root at 0, the targets,
  // and a lightly damped pair above them; the truths are the definitions -Re s / |s| and (b)
  RootSet<double> roots;
  for (const complex s : {complex(0, 0), complex(-1, -2), complex(-1, 2), complex(-0.05, -10), complex(-0.05, 10)})
    roots.roots.push_back({s, 0.0, 0});
  roots.found_in_disc = 5;
  roots.counted_in_disc = 5;
  roots.certified = true;
  roots.status = Status::converged;
  const VerdictOptions<double> options;  // light_damping 0.02, stability_margin 1e-9
  const auto v = judge_closed_loop(roots, {complex(-1, 2), complex(-1, -2)}, options);
  REQUIRE(v.modes.size() == 5);
  const auto& zero = v.modes[0];
  CHECK_FALSE(zero.damping_ratio.has_value());  // no damping ratio, no -1 sentinel
  CHECK(zero.natural_frequency == 0.0);
  CHECK(zero.unstable);              // Re s = 0 is not below -margin |s| = 0
  CHECK_FALSE(zero.lightly_damped);  // caught by (b), never by the light-damping test
  CHECK_FALSE(zero.placed);
  CHECK_FALSE(v.stable);
  CHECK_FALSE(v.specification_met);
  CHECK(any_contains(v.failures, "closed-loop root 0+0j is not stable"));
  for (std::size_t k = 1; k < 5; ++k) {
    const auto& m = v.modes[k];
    REQUIRE(m.damping_ratio.has_value());
    // one division: exact to rounding (1 ulp)
    CHECK(*m.damping_ratio == Approx(-m.eigenvalue.real() / std::abs(m.eigenvalue)).epsilon(1e-15));
  }
  CHECK(v.modes[1].placed);
  CHECK(v.modes[2].placed);
  // 0.05 / |s| = 0.005 < 0.02: flagged, one warning for the pair
  CHECK(v.modes[3].lightly_damped);
  CHECK(v.modes[4].lightly_damped);
  CHECK(v.warnings.size() == 1);
  CHECK(any_contains(v.warnings, "lightly damped (damping ratio 0.00499994)"));
}

TEST_CASE("the verdict examines check_modes roots beyond the placed ones", "[design][verdict]") {
  // Table 4-2, case 2: two placed poles. The verdict's list is the certified lowest
  // 2 + check_modes closed-loop roots, so the first unmodelled modes above the targets (where
  // spillover shows) are always judged, whatever check_modes is; the placed poles never take
  // their places.
  for (const int check_modes : {0, 3, 8}) {
    DesignSpec spec;
    spec.targets = {{-1.36, 1.36}};
    spec.check_modes = check_modes;
    const auto result = design(paper_plant(), spec);
    INFO("check_modes " << check_modes << ": " << result.message);
    REQUIRE(result.status == Status::converged);
    CHECK(checked_root_count(spec) == 2 + check_modes);
    CHECK(result.higher_modes_certified());
    // a conjugate pair cut by the count is completed (RootSearchOptions::count)
    CHECK(result.higher_modes().size() >= static_cast<std::size_t>(2 + check_modes));
    CHECK(result.higher_modes().size() <= static_cast<std::size_t>(3 + check_modes));
    int placed = 0;
    for (const auto& m : result.higher_modes()) placed += m.placed ? 1 : 0;
    CHECK(placed == 2);
  }
}

TEST_CASE("runaway gains: no stable design for the floppy arm at |s| = 4.2", "[design][verdict]") {
  // issue 11: targets -3 +- 3j on case 3's arm made kp run to -8.5e103 over 20 iterations. With
  // step control the loop now reaches the targets, and the verdict says why the closed loop is
  // still no design (another root is unstable or slower); the exact solution agrees.
  DesignSpec spec;
  spec.targets = {{-3.0, 3.0}};
  const auto result = design(paper_plant(), spec);
  INFO(result.message);
  for (const auto& f : result.verdict.failures) INFO(f);
  CHECK_FALSE(result.specification_met());
  CHECK((result.verdict.targets_met == false || result.verdict.stable == false || result.verdict.targets_dominant == false));
  CHECK(std::isfinite(result.position_gain));
  CHECK(std::isfinite(result.velocity_gain));
  // the kept gains are those of an iterate, never beyond what the iteration reached sanely
  // (the exact gains' size, within a few orders)
  REQUIRE(result.exact.has_value());
  const double scale = std::abs(result.exact->gains.position_gain) + std::abs(result.exact->gains.velocity_gain) + 1.0;
  CHECK(std::abs(result.position_gain) <= 1e3 * scale);
  CHECK(!result.verdict.failures.empty());
  // the exact route agrees that these targets cannot be met with a stable loop
  CHECK_FALSE(result.exact->verdict.specification_met);
}

TEST_CASE("the exact method is a design of its own, judged the same way", "[design][exact]") {
  DesignSpec spec;
  spec.targets = {{-1.36, 1.36}};
  spec.method = DesignMethod::exact;
  const auto result = design(paper_plant(), spec);
  REQUIRE(result.exact.has_value());
  CHECK(result.method == DesignMethod::exact);
  CHECK(result.position_gain == result.exact->gains.position_gain);
  CHECK(result.specification_met());
  // more than two targets: no closed form, refused naming the field
  spec.targets = {{-1.36, 1.36}, {-3.0, 0.0}, {-4.0, 0.0}};
  spec.model_order = 4;
  const Plant four(paper_arm(),
                   {{SensorKind::joint_angle, 1, 0.0, "a1"}, {SensorKind::joint_rate, 1, 0.0, "r1"},
                    {SensorKind::joint_angle, 1, 0.0, "a2"}, {SensorKind::joint_rate, 1, 0.0, "r2"}},
                   paper_actuators());
  CHECK_THROWS_WITH(design(four, spec), Contains("design/"));
}

TEST_CASE("property: the loop finds every design the exact solution shows feasible, and claims none that is not",
          "[design][exact][property]") {
  // issue 11's acceptance grid: damping 0.2 to 0.9, |s| 0.5 to 4, on the paper's arm and on an
  // arm with elbow and tip masses and a free joint. The exact gains are the independent truth: where their closed
  // loop meets the specification (certified, stable, targets dominant), the loop must meet it
  // too with the same gains (1e-5: the loop stops within 1e-6 of the poles); where it does not,
  // the loop must not claim success.
  int feasible = 0, found = 0, infeasible = 0;
  for (const Plant& plant : {paper_plant(), massive_plant()}) {
    for (const double zeta : {0.2, 0.45, 0.7, 0.9}) {
      for (const double radius : {0.5, 1.2, 2.0, 3.0, 4.0}) {
        DesignSpec spec;
        spec.targets = {std::polar(radius, M_PI - std::acos(zeta))};
        const auto result = design(plant, spec);
        REQUIRE(result.exact.has_value());
        const auto& exact = *result.exact;
        INFO("zeta " << zeta << ", |s| " << radius << ": loop " << to_string(result.status) << " (" << result.message
                     << "), exact " << exact.gains.message);
        if (exact.gains.status == Status::converged && exact.verdict.specification_met) {
          ++feasible;
          CHECK(result.specification_met());
          if (result.specification_met()) {
            ++found;
            CHECK(result.position_gain == Approx(exact.gains.position_gain).epsilon(1e-5));
            CHECK(result.velocity_gain == Approx(exact.gains.velocity_gain).epsilon(1e-5));
          }
        } else {
          ++infeasible;
          CHECK_FALSE(result.specification_met());
        }
      }
    }
  }
  std::printf("design grid: %d feasible (loop found %d), %d infeasible\n", feasible, found, infeasible);
  CHECK(feasible > 0);
  CHECK(infeasible > 0);
}
