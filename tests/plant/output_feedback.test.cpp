// SPDX-License-Identifier: MIT
// Static output feedback closed around a plant (plant.hpp, plant_characteristic.hpp): the
// bordered block determinant against the chain's own characteristic, the general route against
// the folded one, and the closed-loop roots against det(I + K G) of the open loop.
#include <catch2/catch.hpp>
#include <cmath>

#include "flexarm/flexarm.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;

namespace {

const double kEps = std::numeric_limits<double>::epsilon();

// det of the block system over the compound D(s) at s
complex determinant_ratio(const Plant& plant, const complex& s) {
  const auto d = detail::closed_loop_determinant(plant, s);
  const auto c = characteristic(plant.chain(), s).value;
  return d.mantissa / c.mantissa * std::exp(d.log_scale - c.log_scale);
}

// a pinned two-beam arm with a damped joint and a tip mass: the sign of the identity differs
// from the clamped paper arm's, and the loads and cuts move the mesh
Chain pinned_arm() {
  return Chain({Beam{1.0, 1.0, 1.0}, RotaryJoint{0.0, 0.1, 0.0, 0.0, true}, Beam{0.7, 2.0, 1.0}, PointMass{0.5, 0.1}},
               Boundary::pinned, Boundary::free);
}

}  // namespace

TEST_CASE("without feedback the block determinant is the chain's characteristic up to a fixed sign",
          "[output_feedback]") {
  // Eliminating the inner nodes of the block system leaves P_h (and k_eff per joint), so
  // det A(s) = sign D(s) with the sign set by the boundary conditions. The mesh grows with |s|
  // (17 to 113 unknowns here): the identity must hold across meshes, or the argument principle
  // would see a jump. Tolerance: 200 eps relative, the rounding of the two computations (measured
  // up to 5.7e-15 = 25 eps, on the pinned arm at s = 400i, 113 unknowns).
  const Plant paper(testing::paper_arm(), testing::paper_sensors(), testing::paper_actuators());
  const Plant pinned(pinned_arm(), {{SensorKind::deflection, 2, 0.3, "w"}}, {{ActuatorKind::point_force, 0, 0.4, "f"}});
  for (const auto& [plant, sign] : {std::pair<const Plant*, double>{&paper, 1.0}, {&pinned, -1.0}}) {
    for (const complex s : {complex(0.3, 0.2), complex(-1, 3), complex(0.1, 30), complex(2, 100), complex(0, 400), complex(-5, 1500)}) {
      INFO("s = " << s);
      CHECK(std::abs(determinant_ratio(*plant, s) - sign) <= 200 * kEps);
    }
  }
}

TEST_CASE("collocated feedback through the general route gives the folded joint's roots", "[output_feedback]") {
  // theta = psi_right - psi_left: slope sensors either side of the joint read the angle as two
  // point sensors, which do not fold into the joint, so K = [-kp, kp, -kv, kv] on them is the
  // joint feedback (kp, kv) taken through the bordered block system. Both routes must give the
  // same closed loop: roots within 1e-13 relative (both are accurate to ~1e-15; measured 6e-16).
  const auto arm = testing::paper_arm();
  const std::vector<Sensor> sensors{{SensorKind::slope, 0, 0.5, "left"},
                                    {SensorKind::slope, 2, 0.0, "right"},
                                    {SensorKind::slope_rate, 0, 0.5, "left rate"},
                                    {SensorKind::slope_rate, 2, 0.0, "right rate"}};
  const Plant plant(arm, sensors, testing::paper_actuators());
  const double kp = 3.1, kv = 1.7;
  Eigen::MatrixXd k(1, 4);
  k << -kp, kp, -kv, kv;
  const Plant closed = plant.with_output_feedback(k);
  REQUIRE(closed.has_output_feedback());
  RootSearchOptions<double> options;
  options.count = 12;
  const auto general = find_eigenvalues(closed, options);
  const auto folded = find_eigenvalues(arm.with_joint_gains(1, kp, kv), options);
  REQUIRE(general.certified);
  REQUIRE(folded.certified);
  REQUIRE(general.roots.size() == folded.roots.size());
  for (std::size_t i = 0; i < general.roots.size(); ++i) {
    INFO("root " << i << ": " << general.roots[i].value << " against " << folded.roots[i].value);
    CHECK(std::abs(general.roots[i].value - folded.roots[i].value) <= 1e-13 * std::abs(folded.roots[i].value));
    // the residual of an accepted root is at rounding level (a lower estimate of sigma_min / |A|)
    CHECK(general.roots[i].residual <= 1e-12);
  }
}

TEST_CASE("feedback on a joint's own angle and rate folds into the joint", "[output_feedback]") {
  const Plant plant(testing::paper_arm(), testing::paper_sensors(), testing::paper_actuators());
  Eigen::MatrixXd k(1, 2);
  k << 0.25, 0.5;
  const Plant closed = plant.with_output_feedback(k).with_output_feedback(k);
  CHECK_FALSE(closed.has_output_feedback());
  CHECK(closed.chain().joint(1).position_gain == 0.5);
  CHECK(closed.chain().joint(1).velocity_gain == 1.0);
}

TEST_CASE("non-collocated feedback: the closed-loop roots are zeros of det(I + K G) of the open loop", "[output_feedback]") {
  // A tip deflection and the elbow angle fed to the base joint torque, the tip's rate to the
  // elbow: nothing folds. Independent check: at each certified closed-loop root lambda,
  // det(I + K G(lambda)) with G from the open-loop block solve must vanish; relative to the size
  // of its terms (1 + |K| |G|) the rounding of G (~1e-14 near the roots) bounds it, 1e-10 here.
  const Chain arm({RotaryJoint{1.0, 0.0, 0.0, 0.0, true}, Beam{1.0, 1.0, 1.0}, RotaryJoint{2.0, 0.05, 0.0, 0.0, true},
                   Beam{1.0, 1.0, 1.0}, PointMass{0.5, 0.05}},
                  Boundary::clamped, Boundary::free);
  const Plant plant(arm,
                    {{SensorKind::deflection, 3, 1.0, "tip"}, {SensorKind::joint_angle, 2, 0.0, "elbow"},
                     {SensorKind::deflection_rate, 3, 1.0, "tip rate"}},
                    {{ActuatorKind::joint_torque, 0, 0.0, "shoulder"}, {ActuatorKind::joint_torque, 2, 0.0, "elbow"}});
  Eigen::MatrixXd k(2, 3);
  k << 0.8, -0.3, 0.2, 0.0, 0.0, 0.4;
  const Plant closed = plant.with_output_feedback(k);
  REQUIRE(closed.has_output_feedback());
  RootSearchOptions<double> options;
  options.count = 8;
  const auto roots = find_eigenvalues(closed, options);
  REQUIRE(roots.certified);
  // the feedback moved the roots off the open loop's (else the check below would be empty)
  const auto open = find_eigenvalues(plant, options);
  CHECK(std::abs(roots.roots[0].value - open.roots[0].value) > 1e-2 * std::abs(open.roots[0].value));
  for (const auto& r : roots.roots) {
    const ComplexMatrix<double> g = transfer_function(plant, r.value);
    const Eigen::MatrixXcd loop = Eigen::MatrixXcd::Identity(2, 2) + k.cast<complex>() * g;
    const double scale = 1.0 + k.norm() * g.norm();
    INFO("root " << r.value << ": |det(I + K G)| = " << std::abs(loop.determinant()) << ", scale " << scale);
    CHECK(std::abs(loop.determinant()) <= 1e-10 * scale * scale);
  }
}

TEST_CASE("moment and shear sensors read the static cantilever's closed forms", "[output_feedback]") {
  // A clamped-free beam with a unit tip force F: the root moment is F L and the shear F
  // everywhere (magnitudes; the state's sign convention decides the sign, which is the same
  // for both readings at every point). At s = 1e-6 the dynamic correction is of order
  // (s / omega_1)^2 ~ 1e-13 relative; tolerance 1e-9.
  const double length = 1.3, ei = 2.0;
  const Chain beam({Beam{length, ei, 1.0}}, Boundary::clamped, Boundary::free);
  const Plant plant(beam,
                    {{SensorKind::moment, 0, 0.0, "root moment"}, {SensorKind::moment, 0, 0.4, "moment at 0.4"},
                     {SensorKind::shear, 0, 0.0, "root shear"}, {SensorKind::shear, 0, 0.9, "shear at 0.9"}},
                    {{ActuatorKind::point_force, 0, length, "tip force"}});
  const ComplexMatrix<double> g = transfer_function(plant, complex(1e-6, 0));
  CHECK(std::abs(std::abs(g(0, 0)) - length) <= 1e-9 * length);
  CHECK(std::abs(std::abs(g(1, 0)) - (length - 0.4)) <= 1e-9 * length);
  CHECK(std::abs(std::abs(g(2, 0)) - 1.0) <= 1e-9);
  CHECK(std::abs(std::abs(g(3, 0)) - 1.0) <= 1e-9);
  CHECK(std::abs(g(0, 0).imag()) <= 1e-9);
}

TEST_CASE("output feedback with the wrong shape or a non-finite gain is refused", "[output_feedback]") {
  const Plant plant(testing::paper_arm(), testing::paper_sensors(), testing::paper_actuators());
  CHECK_THROWS_AS(plant.with_output_feedback(Eigen::MatrixXd::Zero(2, 2)), invalid_argument);
  Eigen::MatrixXd k(1, 2);
  k << 1.0, std::nan("");
  CHECK_THROWS_AS(plant.with_output_feedback(k), invalid_argument);
}
