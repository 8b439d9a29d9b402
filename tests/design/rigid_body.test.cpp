// SPDX-License-Identifier: MIT
// Rigid-body modes in the modal model and the design loop (issue 11 item 3): a free actuated
// joint (k = 0), a damped free joint, a pinned base. The truths: the outer link's inertia about
// the hinge (the rigid-body residue of G), the rigid-body closed form of the first gains, the
// exact one-joint solution, and the paper's arm with its small spring.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>

#include "flexarm/design/design_loop.hpp"
#include "flexarm/design/robustness.hpp"
#include "flexarm/response/transfer_function.hpp"

using namespace flexarm;
using Catch::Matchers::Contains;

namespace {

/// The Fig. 4-1 arm (two unit links) with the joint's stiffness and damping given.
Plant fig41(double stiffness, double damping = 0.0, Boundary base = Boundary::clamped) {
  const Chain arm({Beam{0.5, 1.0, 1.0}, RotaryJoint{stiffness, damping, 0.0, 0.0, true}, Beam{0.5, 1.0, 1.0}}, base, Boundary::free);
  return Plant(arm, {{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::joint_rate, 1, 0.0, "rate"}},
               {{ActuatorKind::joint_torque, 1, 0.0, "torque"}});
}

DesignSpec case2() {
  DesignSpec spec;
  spec.targets = {{-1.36, 1.36}};
  spec.tolerance = 1e-6;
  return spec;
}

// The outer link (length 0.5, mu 1) turning about the hinge: J = mu L^3 / 3.
constexpr double kOuterInertia = 0.125 / 3.0;

}  // namespace

TEST_CASE("a free joint's double root at 0 becomes a rigid-body pair with the hinge inertia as its residue", "[modal][rigid]") {
  const Plant plant = fig41(0.0);
  RootSearchOptions<double> search;
  search.count = 4;
  const auto roots = find_eigenvalues(plant.chain(), search);
  REQUIRE(roots.certified);
  REQUIRE(roots.roots[0].value == complex(0));
  REQUIRE(roots.roots[1].value == complex(0));
  Eigen::VectorXcd lambda(2);
  lambda << complex(0), complex(0);
  const auto model = build_modal_model(plant, lambda);
  REQUIRE(model.rigid_modes == 1);
  const Eigen::MatrixXcd a = model.A();
  CHECK(a(0, 1) == complex(1));
  CHECK(a(1, 0) == complex(0));
  // C: the angle reads the amplitude, the rate reads the rate; the normalised shape has tip
  // deflection 1 = 0.5 theta, so theta = 2 (to rounding of the null vector)
  CHECK(std::abs(std::abs(model.C(0, 0)) - 2.0) < 1e-13);
  CHECK(model.C(0, 1) == complex(0));
  CHECK(model.C(1, 0) == complex(0));
  CHECK(std::abs(model.C(1, 1) - model.C(0, 0)) < 1e-13);
  // theta / tau -> 1 / (J s^2) as s -> 0: C_q B_v is the residue 1/J. The points on the circle
  // (radius 1e-3 of the frequency scale, pi^2) are equally spaced, so the elastic modes'
  // smooth remainder G_e(s) = G_e(0) + O(s^2) aliases into neither 1/s nor 1/s^2 (8 points):
  // what is left is rounding amplified by the fit's conditioning (measured 5e-17; the 1/s
  // coefficient, which carries the remainder's odd part, 1.3e-14)
  const complex residue = model.C(0, 0) * model.B(1, 0);
  CHECK(std::abs(residue - 1.0 / kOuterInertia) < 1e-13 * (1.0 / kOuterInertia));
  CHECK(std::abs(model.C(0, 0) * model.B(0, 0)) < 1e-12 / kOuterInertia);  // no 1/s term: nothing dissipates
  // and the exact G agrees: s^2 theta/tau at s = 1e-4 i is 1/J + O(s^2)
  const complex s(0, 1e-4);
  const complex exact = s * s * transfer_function(plant, s)(0, 0);
  CHECK(std::abs(exact - 1.0 / kOuterInertia) < 1e-6 / kOuterInertia);
  const complex modelled = s * s * model.transfer_function(s)(0, 0);
  CHECK(std::abs(modelled - exact) < 1e-6 / kOuterInertia);
  // the real form is the same Jordan block
  const auto real = model.to_real_form();
  CHECK(real.A(0, 1) == 1.0);
  CHECK(real.A(0, 0) == 0.0);
}

TEST_CASE("case 2 with a free joint designs to the same total stiffness and damping as with the paper's spring", "[design][rigid]") {
  const auto free = design(fig41(0.0), case2());
  const auto paper = design(fig41(1e-6), case2());
  REQUIRE(free.status == Status::converged);
  REQUIRE(paper.status == Status::converged);
  CHECK(free.specification_met());
  CHECK(free.iterations.size() == paper.iterations.size());  // 5 iterations, as Table 4-2
  // the characteristic function depends on k + kp alone: the designs meet the same targets to
  // the loop's tolerance (1e-6), so the totals agree to it times the gains' sensitivity
  // (measured 2.4e-11 and 1.9e-11)
  const double total_free = free.position_gain, total_paper = 1e-6 + paper.position_gain;
  CHECK(std::abs(total_free - total_paper) < 1e-5 * total_paper);
  CHECK(std::abs(free.velocity_gain - paper.velocity_gain) < 1e-5 * paper.velocity_gain);
  // the exact one-joint solution is the independent route (measured 4.7e-8, 4.2e-8: the loop
  // stops within 1e-6 of the poles)
  REQUIRE(free.exact.has_value());
  REQUIRE(free.exact->gains.status == Status::converged);
  CHECK(std::abs(free.position_gain - free.exact->gains.position_gain) < 1e-5 * total_free);
  CHECK(std::abs(free.velocity_gain - free.exact->gains.velocity_gain) < 1e-5 * free.velocity_gain);
  // iteration 1 designs on the rigid pair alone, 1/(J s^2): J s^2 + kv s + kp = J (s - p)(s - conj p)
  // gives kp = J |p|^2, kv = 2 J |Re p|, up to the fit's error (measured 3.6e-16 and 1.8e-14)
  const auto& first = free.iterations[1];
  const double magnitude2 = 1.36 * 1.36 * 2;
  CHECK(std::abs(first.position_gain - kOuterInertia * magnitude2) < 1e-12 * kOuterInertia * magnitude2);
  CHECK(std::abs(first.velocity_gain - kOuterInertia * 2 * 1.36) < 1e-12 * kOuterInertia * 2 * 1.36);
}

TEST_CASE("a damped free joint has a simple root at 0 and designs like a stiff one", "[design][rigid]") {
  const Plant plant = fig41(0.0, 0.05);
  RootSearchOptions<double> search;
  search.count = 3;
  const auto roots = find_eigenvalues(plant.chain(), search);
  REQUIRE(roots.roots[0].value == complex(0));
  REQUIRE(roots.roots[1].value != complex(0));  // the angle settles: one root at 0, not two
  const auto result = design(plant, case2());
  REQUIRE(result.status == Status::converged);
  CHECK(result.specification_met());
  REQUIRE(result.exact.has_value());
  // the exact gains are totals over the joint's own c = 0.05 the same way (4 iterations;
  // measured 1.6e-7, 1.1e-7)
  CHECK(std::abs(result.position_gain - result.exact->gains.position_gain) < 1e-5 * std::abs(result.position_gain));
  CHECK(std::abs(result.velocity_gain - result.exact->gains.velocity_gain) < 1e-5 * std::abs(result.velocity_gain));
}

TEST_CASE("a closed loop with a root at s = 0: no damping ratio there, the worst one over the other roots", "[design][rigid][robustness]") {
  // the damped free joint without gains: a simple root at 0 (the angle drifts), the others damped
  const Plant plant = fig41(0.0, 0.05);
  RootSearchOptions<double> search;
  search.count = 5;
  const auto check = check_closed_loop(plant.chain(), {complex(-1.36, 1.36), complex(-1.36, -1.36)}, VerdictOptions<double>{}, search);
  REQUIRE(check.roots.certified);
  REQUIRE(check.roots.roots[0].value == complex(0));
  REQUIRE(check.verdict.modes.size() == check.roots.roots.size());
  CHECK_FALSE(check.verdict.modes[0].damping_ratio.has_value());
  CHECK(check.verdict.modes[0].unstable);
  CHECK_FALSE(check.verdict.stable);
  // the truth: -Re s / |s| from the root values, over the roots other than 0 (same divisions: exact)
  double worst = INFINITY, decay = INFINITY;
  for (const auto& r : check.roots.roots) {
    decay = std::min(decay, -r.value.real());
    if (r.value != complex(0)) worst = std::min(worst, -r.value.real() / std::abs(r.value));
  }
  REQUIRE(std::isfinite(worst));
  CHECK(worst > 0);  // the joint's damping damps every moving mode
  CHECK(check.worst_damping_ratio == worst);
  CHECK(check.smallest_decay_rate == decay);  // 0: the root at s = 0
  CHECK(decay == 0.0);
}

TEST_CASE("a pinned base's rigid rotation cannot be moved by an elbow torque and is refused before any iteration", "[design][rigid]") {
  const Plant plant = fig41(1e-6, 0.0, Boundary::pinned);
  // the independent fact: angular momentum about the pin is conserved, so the elbow torque
  // excites no 1/s^2 term: below the joint's spring mode theta/tau -> 1/k, and s^2 theta/tau
  // falls like s^2 / k (against the constant residue 1/J = 24 of the free joint)
  for (const double w : {1e-6, 1e-7}) {
    const complex s(0, w);
    CHECK(std::abs(s * s * transfer_function(plant, s)(0, 0)) < 1.01 * w * w / 1e-6);
  }
  int iterations = 0;
  const std::function<void(const DesignIteration<double>&)> count = [&](const DesignIteration<double>&) { ++iterations; };
  CHECK_THROWS_WITH(design(plant, case2(), count),
                    Contains("actuators") && Contains("rigid-body motion") && Contains("cannot be moved by the actuators") &&
                        Contains("joint_torque at element 1"));
  CHECK(iterations == 0);
}

TEST_CASE("an elastic mode with a node at the only actuator is refused before any iteration (the simple-root route)", "[design][readings]") {
  // A clamped-clamped beam in two equal halves, a point force at mid-span: the second mode is
  // antisymmetric, so its deflection at mid-span is exactly 0 (the independent fact) and the
  // force does no work on it. Its root is simple and nonzero, so the check reads it by the band
  // LU (mode_readings' simple route), not the SVD; the refusal must come all the same.
  const Chain beam({Beam{0.5, 1.0, 1.0}, Beam{0.5, 1.0, 1.0}}, Boundary::clamped, Boundary::clamped);
  const Plant plant(beam,
                    {{SensorKind::deflection, 1, 0.0, "mid"}, {SensorKind::deflection_rate, 1, 0.0, "mid rate"},
                     {SensorKind::slope, 1, 0.0, "mid slope"}, {SensorKind::slope_rate, 1, 0.0, "mid slope rate"}},
                    {{ActuatorKind::point_force, 1, 0.0, "mid force"}});
  DesignSpec spec;
  spec.targets = {{-2.0, 20.0}, {-5.0, 60.0}};
  spec.model_order = 4;
  int iterations = 0;
  const std::function<void(const DesignIteration<double>&)> count = [&](const DesignIteration<double>&) { ++iterations; };
  CHECK_THROWS_WITH(design(plant, spec, count),
                    Contains("modelled mode 4") && Contains("cannot be moved by the actuators") &&
                        Contains("point_force at element 1: the point does not move in this mode"));
  CHECK(iterations == 0);
}

TEST_CASE("a modal model takes every root at s = 0 or none", "[modal][rigid]") {
  const Plant plant = fig41(0.0);
  Eigen::VectorXcd one(1);
  one << complex(0);
  CHECK_THROWS_WITH(build_modal_model(plant, one), Contains("the chain has 2 roots at s = 0") && Contains("not 1"));
  Eigen::VectorXcd late(3);
  late << complex(0, 9.8696), complex(0), complex(0);
  CHECK_THROWS_WITH(build_modal_model(plant, late), Contains("must come first"));
}
