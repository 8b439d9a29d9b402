// SPDX-License-Identifier: MIT
// The design loop with several actuators and cross-coupled output feedback (issue 12): a
// two-link arm with a motor at the shoulder and at the elbow, both angles and rates measured.
#include <catch2/catch.hpp>
#include <cmath>

#include "flexarm/flexarm.hpp"

using namespace flexarm;

namespace {

// Two unit links (L = 1, EI = 1, mu = 1) on free motorised joints, a tip mass: four roots at
// s = 0 (two rigid-body motions), the first elastic pair at 7.19 rad/s.
Plant two_link_arm() {
  const Chain arm({RotaryJoint{0.0, 0.0, 0.0, 0.0, true}, Beam{1.0, 1.0, 1.0}, RotaryJoint{0.0, 0.0, 0.0, 0.0, true},
                   Beam{1.0, 1.0, 1.0}, PointMass{0.5, 0.05}},
                  Boundary::clamped, Boundary::free);
  return Plant(arm,
               {{SensorKind::joint_angle, 0, 0.0, "shoulder angle"},
                {SensorKind::joint_angle, 2, 0.0, "elbow angle"},
                {SensorKind::joint_rate, 0, 0.0, "shoulder rate"},
                {SensorKind::joint_rate, 2, 0.0, "elbow rate"}},
               {{ActuatorKind::joint_torque, 0, 0.0, "shoulder"}, {ActuatorKind::joint_torque, 2, 0.0, "elbow"}});
}

}  // namespace

TEST_CASE("two motors, two angles and two rates: the loop places four poles of the exact closed loop",
          "[design][several_inputs]") {
  const Plant plant = two_link_arm();
  DesignSpec spec;
  spec.model_order = 4;
  spec.targets = {{-0.2, 0.0}, {-0.25, 0.0}, {-0.3, 0.0}, {-0.35, 0.0}};
  const auto result = design(plant, spec);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK_FALSE(result.joint_feedback);
  CHECK(result.specification_met());
  CHECK(result.verdict.certified);
  REQUIRE(result.gains.rows() == 2);
  REQUIRE(result.gains.cols() == 4);
  // cross-coupled: each motor uses the other joint's measurements too
  CHECK(std::abs(result.gains(0, 1)) > 1e-3);
  CHECK(std::abs(result.gains(1, 0)) > 1e-3);
  // Independent check of the placement: every target is a zero of det(I + K G(s)), G the exact
  // transfer function of the open loop (a block solve of the plant without feedback, not the
  // bordered determinant the loop searched). The targets are met to 1e-6 relative (the loop's
  // tolerance), so det(I + K G(target)) is of order 1e-6 times its derivative's scale; bound
  // 1e-4 of the terms' size (1 + |K| |G|)^2.
  double worst = 0;
  for (const auto& t : result.targets) {
    const ComplexMatrix<double> g = transfer_function(plant, t);
    const Eigen::MatrixXcd loop = Eigen::MatrixXcd::Identity(2, 2) + result.gains.cast<complex>() * g;
    const double scale = 1.0 + result.gains.norm() * g.norm();
    INFO("target " << t << ": |det(I + K G)| = " << std::abs(loop.determinant()) << ", scale " << scale);
    CHECK(std::abs(loop.determinant()) <= 1e-4 * scale * scale);
    worst = std::max(worst, std::abs(loop.determinant()));
  }
  // and points that are not closed-loop roots give determinants far larger (the check can fail)
  for (const complex s : {complex(-0.5, 0.0), complex(-0.275, 0.1), complex(-0.1, 0.0)}) {
    const ComplexMatrix<double> g = transfer_function(plant, s);
    const Eigen::MatrixXcd loop = Eigen::MatrixXcd::Identity(2, 2) + result.gains.cast<complex>() * g;
    INFO("s = " << s << ": |det(I + K G)| = " << std::abs(loop.determinant()) << ", at the targets at most " << worst);
    CHECK(std::abs(loop.determinant()) > 1e3 * worst);
  }
  // the closed loop the result carries is the plant with these gains
  REQUIRE(result.closed_loop_plant.has_value());
  CHECK(result.closed_loop_plant->has_output_feedback());
}

TEST_CASE("tip-deflection feedback: the targets are met, the spillover instability is reported, not hidden",
          "[design][several_inputs]") {
  // A motor at the base of one link, its tip deflection and tip rate measured (non-collocated):
  // the loop puts the rigid-body pair at the targets, but the feedback destabilises the elastic
  // modes (the classic limit of non-collocated control of a flexible link). The verdict must say
  // so. Independent check of the instability: the unstable root it names is a zero of
  // det(I + K G(s)) = 1 + K G(s) with G the open loop's exact transfer function (same bound as
  // above: the root is accurate to ~1e-12, G to ~1e-14).
  const Chain link({RotaryJoint{0.0, 0.0, 0.0, 0.0, true}, Beam{1.0, 1.0, 1.0}, PointMass{0.2, 0.01}}, Boundary::clamped,
                   Boundary::free);
  const Plant plant(link, {{SensorKind::deflection, 1, 1.0, "tip"}, {SensorKind::deflection_rate, 1, 1.0, "tip rate"}},
                    {{ActuatorKind::joint_torque, 0, 0.0, "motor"}});
  DesignSpec spec;
  spec.targets = {{-1.0, 1.0}};
  const auto result = design(plant, spec);
  INFO(result.message);
  CHECK(result.status == Status::converged);
  CHECK(result.verdict.targets_met);
  CHECK_FALSE(result.verdict.stable);
  CHECK_FALSE(result.specification_met());
  bool checked = false;
  for (const auto& mode : result.verdict.modes) {
    if (!mode.unstable || !(mode.eigenvalue.real() > 0)) continue;
    const ComplexMatrix<double> g = transfer_function(plant, mode.eigenvalue);
    const complex loop = 1.0 + (result.gains.cast<complex>() * g)(0, 0);
    const double scale = 1.0 + result.gains.norm() * g.norm();
    INFO("unstable root " << mode.eigenvalue << ": |1 + K G| = " << std::abs(loop) << ", scale " << scale);
    CHECK(std::abs(loop) <= 1e-8 * scale);
    checked = true;
  }
  CHECK(checked);
}

TEST_CASE("two motors, complex target pairs: the real modal form gives real gains that place them",
          "[design][several_inputs]") {
  // Two damped pairs instead of four real poles: the placement on the real modal form must pick
  // conjugate eigenvectors (a real K); checked as above against det(I + K G) of the open loop.
  const Plant plant = two_link_arm();
  DesignSpec spec;
  spec.model_order = 4;
  spec.targets = {{-0.3, 0.3}, {-0.5, 0.5}};
  const auto result = design(plant, spec);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK(result.specification_met());
  for (const auto& t : result.targets) {
    const ComplexMatrix<double> g = transfer_function(plant, t);
    const Eigen::MatrixXcd loop = Eigen::MatrixXcd::Identity(2, 2) + result.gains.cast<complex>() * g;
    const double scale = 1.0 + result.gains.norm() * g.norm();
    CHECK(std::abs(loop.determinant()) <= 1e-4 * scale * scale);
  }
  for (const auto& w : result.warnings) CHECK(w.find("imaginary part") == std::string::npos);
}
