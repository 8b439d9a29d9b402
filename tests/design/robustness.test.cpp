// SPDX-License-Identifier: MIT
// Robustness of fixed gains (design/robustness.hpp) on a rigid arm whose closed loop is known in
// closed form: one actuated joint turning a rigid link with a tip payload has the characteristic
// polynomial J s^2 + kv s + kp with J = m L^2 + I, so the poles, their damping ratio and the
// payload at which a pole leaves the target's tolerance disc are all independent of the root
// search.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "flexarm/design/robustness.hpp"

using namespace flexarm;
using Catch::Matchers::Contains;

namespace {

constexpr double kL = 1.0, kKp = 1.0, kKv = 1.2;

Chain rigid_arm(double mass, double inertia) {
  return Chain({RotaryJoint{0.0, 0.0, kKp, kKv, true}, RigidLink{kL}, PointMass{mass, inertia}}, Boundary::clamped,
               Boundary::free);
}

/// The upper closed-loop pole of J s^2 + kv s + kp = 0 (complex for J > kv^2 / (4 kp) = 0.36).
complex rigid_pole(double J) {
  const complex root = std::sqrt(complex(kKv * kKv - 4 * J * kKp, 0.0));
  const complex s = (-kKv + root) / (2 * J);
  return s.imag() < 0 ? std::conj(s) : s;
}

/// The payload scan: mass 0.5 .. 1.5 with inertia 0.01 .. 0.03 (J from 0.51 to 1.53: underdamped).
RobustnessScanSpec<double> payload_scan(int points) {
  return {"payload", {{2, "mass", 0.5, 1.5}, {2, "inertia", 0.01, 0.03}}, points};
}

double inertia_at(double u) { return (0.5 + u) * kL * kL + 0.01 + u * 0.02; }

/// The distance from s to the nearest of `poles`.
double nearest(const std::vector<complex>& poles, const complex& s) {
  double d = INFINITY;
  for (const auto& p : poles) d = std::min(d, std::abs(p - s));
  return d;
}

}  // namespace

TEST_CASE("robustness: the poles and damping over a payload follow the rigid closed form", "[design][robustness]") {
  const Chain nominal = rigid_arm(0.5, 0.01);
  const std::vector<complex> targets = complete_conjugates(std::vector<complex>{rigid_pole(inertia_at(0.0))});
  RobustnessSpec spec;
  spec.scans = {payload_scan(6)};
  RootSearchOptions<double> search;
  search.count = 4;
  const auto result = robustness(nominal, 0, targets, spec, VerdictOptions<double>{}, search);
  REQUIRE(result.scans.size() == 1);
  const auto& scan = result.scans[0];
  REQUIRE(scan.points.size() == 6);
  CHECK(result.position_gain == kKp);
  CHECK(result.velocity_gain == kKv);
  for (const auto& p : scan.points) {
    const double J = inertia_at(p.u);
    INFO("u = " << p.u << ": " << p.check.roots.message);
    // the grid: mass and inertia on their lines, the ends exact
    CHECK(p.values[0] == Approx(0.5 + p.u).epsilon(1e-15));
    CHECK(p.values[1] == Approx(0.01 + 0.02 * p.u).epsilon(1e-14));
    REQUIRE(p.check.roots.certified);
    REQUIRE(p.check.roots.roots.size() == 2);  // a quadratic: exactly two roots, counted
    const complex s = rigid_pole(J);
    // the search converges to ~1e-12 relative on a smooth quadratic; 1e-9 leaves room
    REQUIRE(p.check.dominant.size() == 2);
    CHECK(nearest(p.check.dominant, s) <= 1e-9 * std::abs(s));
    CHECK(nearest(p.check.dominant, std::conj(s)) <= 1e-9 * std::abs(s));
    // zeta = kv / (2 sqrt(kp J)) for both roots of an underdamped pair; -Re s = kv / (2 J)
    CHECK(p.check.worst_damping_ratio == Approx(kKv / (2 * std::sqrt(kKp * J))).epsilon(1e-9));
    CHECK(p.check.smallest_decay_rate == Approx(kKv / (2 * J)).epsilon(1e-9));
  }
  CHECK(scan.points.front().values[0] == 0.5);
  CHECK(scan.points.back().values[0] == 1.5);
  CHECK(scan.points.back().values[1] == 0.03);
  // the damping falls with the payload: the worst is the heaviest point
  CHECK(result.worst_damping_scan == 0);
  CHECK(result.worst_damping_point == 5);
  CHECK(result.worst_damping_ratio == Approx(kKv / (2 * std::sqrt(kKp * inertia_at(1.0)))).epsilon(1e-9));
}

TEST_CASE("robustness: the payload where the verdict changes is the closed-form one", "[design][robustness]") {
  const Chain nominal = rigid_arm(0.5, 0.01);
  const complex target = rigid_pole(inertia_at(0.0));
  const std::vector<complex> targets = complete_conjugates(std::vector<complex>{target});
  RobustnessSpec spec;
  spec.scans = {payload_scan(5)};
  spec.target_tolerance = 0.1;
  RootSearchOptions<double> search;
  search.count = 4;
  const auto result = robustness(nominal, 0, targets, spec, VerdictOptions<double>{}, search);
  const auto& scan = result.scans[0];
  // the closed form: |s(J(u)) - t| / |t| grows monotonically with u here; bisect the formula
  const auto distance = [&](double u) { return std::abs(rigid_pole(inertia_at(u)) - target) / std::abs(target); };
  REQUIRE(distance(0.0) == 0.0);
  REQUIRE(distance(1.0) > 0.1);
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double mid = (lo + hi) / 2;
    (distance(mid) <= 0.1 ? lo : hi) = mid;
  }
  REQUIRE(scan.changes.size() == 1);
  const auto& c = scan.changes[0];
  CHECK(c.met_below);
  CHECK(c.u_met < c.u_not_met);
  // 30 halvings of a grid step of 0.25: a bracket of 2.3e-10; the roots' error (~1e-12
  // relative) moves the change by less than that, so 1e-8 is a safe bound
  CHECK(std::abs(c.u - lo) <= 1e-8);
  CHECK(c.values[0] == Approx(0.5 + lo).epsilon(1e-8));
  CHECK_THAT(c.failures.front(), Contains("is not met"));
  CHECK_FALSE(scan.all_met);
  CHECK_FALSE(result.all_met);
  CHECK(result.nominal.verdict.specification_met);
  // every grid point's verdict is the closed form's
  for (const auto& p : scan.points) CHECK(p.check.verdict.specification_met == (distance(p.u) <= 0.1));
}

TEST_CASE("robustness: a tolerance scan moves one parameter, no change, no bisection", "[design][robustness]") {
  // joint damping 0 .. 0.05 adds to kv: s from J s^2 + (kv + c) s + kp, at most 6.8 % from the
  // target at c = 0.05 (closed form), so all within 10 %
  const Chain nominal = rigid_arm(0.5, 0.01);
  const complex target = rigid_pole(inertia_at(0.0));
  RobustnessSpec spec;
  spec.scans = {{"/chain/0/damping", {{0, "damping", 0.0, 0.05}}, 3}};
  spec.target_tolerance = 0.1;
  RootSearchOptions<double> search;
  search.count = 4;
  const auto result = robustness(nominal, 0, complete_conjugates(std::vector<complex>{target}), spec,
                                 VerdictOptions<double>{}, search);
  const auto& scan = result.scans[0];
  CHECK(scan.all_met);
  CHECK(scan.changes.empty());
  const double J = inertia_at(0.0);
  const double c = 0.05, kv = kKv + c;
  const complex s = (-kv + std::sqrt(complex(kv * kv - 4 * J * kKp, 0.0))) / (2 * J);
  CHECK(std::abs(s - target) / std::abs(target) == Approx(0.068).margin(0.001));
  CHECK(nearest(scan.points.back().check.dominant, s) <= 1e-9 * std::abs(s));
  CHECK(scan.parameters[0].pointer() == "/chain/0/damping");
}

TEST_CASE("robustness: bad scans are refused naming the parameter", "[design][robustness][errors]") {
  const Chain nominal = rigid_arm(0.5, 0.01);
  const std::vector<complex> targets = {{-1.0, 1.0}, {-1.0, -1.0}};
  RootSearchOptions<double> search;
  RobustnessSpec spec;
  spec.scans = {{"x", {{1, "EI", 0.0, 1.0}}, 3}};
  CHECK_THROWS_WITH(robustness(nominal, 0, targets, spec, VerdictOptions<double>{}, search),
                    Contains("/chain/1/EI") && Contains("a link has no number \"EI\""));
  spec.scans = {{"x", {{2, "mass", -1.0, 1.0}}, 3}};
  CHECK_THROWS_WITH(robustness(nominal, 0, targets, spec, VerdictOptions<double>{}, search), Contains("/chain/2/mass"));
  spec.scans = {{"x", {{7, "mass", 0.0, 1.0}}, 3}};
  CHECK_THROWS_WITH(robustness(nominal, 0, targets, spec, VerdictOptions<double>{}, search), Contains("does not exist"));
  spec.scans = {payload_scan(1)};
  CHECK_THROWS_WITH(robustness(nominal, 0, targets, spec, VerdictOptions<double>{}, search), Contains("points: must be at least 2"));
  CHECK(element_parameter(nominal, 2, "inertia") == 0.01);
  CHECK(element_parameter(with_element_parameter(nominal, 2, "inertia", 0.5), 2, "inertia") == 0.5);
}
