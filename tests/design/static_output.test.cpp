// SPDX-License-Identifier: MIT
// Static output feedback with fewer sensors than model states (issue 12, item 3b): the exact
// pole conditions det(I + K G(target)) = 0 (design/static_output_design.hpp), checked against
// the closed-form one-joint gains, an independent finite-element closed loop, random
// state-space systems (eigenvalues of A - B K C), and the symmetry of conservative arms.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "flexarm/flexarm.hpp"
#include "flexarm/io/spec.hpp"
#include "support/fe_model.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;

namespace {

double nearest_distance(const std::vector<complex>& values, const complex& z) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& v : values) d = std::min(d, std::abs(v - z));
  return d;
}

std::vector<complex> closed_loop_roots(const DesignResult<double>& result) {
  std::vector<complex> out;
  for (const auto& m : result.verdict.modes) out.push_back(m.eigenvalue);
  return out;
}

// The two unit links of several_inputs.test.cpp on free motorised joints: four roots at s = 0.
Chain two_links() {
  return Chain({RotaryJoint{0.0, 0.0, 0.0, 0.0, true}, Beam{1.0, 1.0, 1.0}, RotaryJoint{0.0, 0.0, 0.0, 0.0, true},
                Beam{1.0, 1.0, 1.0}, PointMass{0.5, 0.05}},
               Boundary::clamped, Boundary::free);
}

std::vector<Actuator> two_motors() {
  return {{ActuatorKind::joint_torque, 0, 0.0, "shoulder"}, {ActuatorKind::joint_torque, 2, 0.0, "elbow"}};
}

// Eigenvalues of the Hermite FE model (tests/support/fe_model.hpp) with u = -K y closed around
// it, for joint-angle and joint-rate sensors and joint torques (the ports of these tests).
std::vector<complex> fe_static_feedback_roots(const Plant& plant, const Eigen::MatrixXd& k, int epb) {
  using Matrix = Eigen::MatrixXd;
  const auto fe = flexarm_test::assemble_fe(plant.chain(), epb);
  // fe_joint_vector fixes r only up to sign; cross-coupled gains see the relative sign of two
  // joints, so all are oriented alike: the outboard side's rotation (the larger coordinate
  // index) counts positive, as a joint angle (outboard minus inboard rotation) does
  const auto oriented = [&](std::size_t joint) {
    Eigen::VectorXd r = flexarm_test::fe_joint_vector(plant.chain(), joint, epb);
    Eigen::Index last = r.size() - 1;
    while (last > 0 && std::abs(r(last)) < 1e-12) --last;
    return r(last) < 0 ? Eigen::VectorXd(-r) : r;
  };
  const auto n = fe.M.rows();
  Matrix a = Matrix::Zero(2 * n, 2 * n), b = Matrix::Identity(2 * n, 2 * n);
  a.block(0, n, n, n).setIdentity();
  a.block(n, 0, n, n) = -fe.K;
  a.block(n, n, n, n) = -fe.C;
  // M q'' + C q' + K q = sum_a r_a u_a, u_a = -sum_i K(a, i) y_i, y_i = r_i^T q or r_i^T q'
  for (int act = 0; act < plant.inputs(); ++act) {
    const Eigen::VectorXd ra = oriented(plant.actuators()[static_cast<std::size_t>(act)].element);
    for (int i = 0; i < plant.outputs(); ++i) {
      const auto& sensor = plant.sensors()[static_cast<std::size_t>(i)];
      REQUIRE((sensor.kind == SensorKind::joint_angle || sensor.kind == SensorKind::joint_rate));
      const Eigen::VectorXd ri = oriented(sensor.element);
      a.block(n, sensor.kind == SensorKind::joint_angle ? 0 : n, n, n) -= k(act, i) * ra * ri.transpose();
    }
  }
  b.block(n, n, n, n) = fe.M;
  return flexarm_test::fe_detail::finite_eigenvalues<double>(a, b);
}

}  // namespace

TEST_CASE("one motor, its angle and rate, four model states: the dominant pair placed as the closed-form gains place it",
          "[design][static_output]") {
  // m = 1, p = 2: m + p - 1 = 2 conditions, one pair. The exact one-joint gains
  // (design/exact_joint_gains.hpp, a closed-form 2 x 2 solve) are the independent answer; both are
  // solutions of the same two exact conditions, so they agree to rounding of the conditions
  // (~1e-13 relative; bound 1e-10).
  const Plant plant(testing::paper_arm(), testing::paper_sensors(), testing::paper_actuators());
  DesignSpec spec;
  spec.model_order = 4;
  spec.targets = {{-1.36, 1.36}, {-2.0, 10.0}};
  const auto result = design(plant, spec);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  const auto exact = exact_joint_gains(plant.chain(), 1, std::vector<complex>{{-1.36, 1.36}, {-1.36, -1.36}});
  REQUIRE(exact.status == Status::converged);
  CHECK(std::abs(result.position_gain - exact.position_gain) <= 1e-10 * std::abs(exact.position_gain));
  CHECK(std::abs(result.velocity_gain - exact.velocity_gain) <= 1e-10 * std::abs(exact.velocity_gain));
  // the certified closed loop has the pair (the search's accuracy ~1e-12; the verdict's 1e-6)
  CHECK(result.verdict.certified);
  CHECK(nearest_distance(closed_loop_roots(result), {-1.36, 1.36}) <= 1e-10 * std::abs(complex(-1.36, 1.36)));
  // the second pair is beyond the two gains: reported, and the specification is not met
  REQUIRE(result.unplaced_targets.size() == 2);
  CHECK(result.unplaced_targets[0] == complex(-2.0, 10.0));
  CHECK_FALSE(result.specification_met());
  REQUIRE_FALSE(result.verdict.failures.empty());
  CHECK_THAT(result.verdict.failures[0], Catch::Contains("not placed") && Catch::Contains("m + p - 1 = 2"));
  REQUIRE(result.iterations.size() == 2);
  CHECK(result.iterations[1].placed_poles.size() == 2);
}

TEST_CASE("angle and tip deflection without a rate: the placed pair's mirror image is reported unstable",
          "[design][static_output]") {
  // Position feedback on an undamped arm keeps the closed loop conservative in form: G(s) is a
  // function of s^2, so det(I + K G(s)) vanishes at -lambda whenever it vanishes at lambda. The
  // placed pair -1.36 +- 1.36j therefore brings 1.36 -+ 1.36j with it, and the verdict must say
  // so. Independent check of the mirror root: 1 + K G(-lambda) with G the open loop's exact
  // transfer function, zero to the root's accuracy (~1e-12 relative; bound 1e-8 of the terms).
  const Plant plant(testing::paper_arm(), {{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::deflection, 2, 0.5, "tip"}},
                    testing::paper_actuators());
  DesignSpec spec;
  spec.model_order = 4;
  spec.targets = {{-1.36, 1.36}, {-2.0, 10.0}};
  const auto result = design(plant, spec);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK_FALSE(result.verdict.stable);
  CHECK_FALSE(result.specification_met());
  const complex mirror(1.36, 1.36);
  const auto roots = closed_loop_roots(result);
  CHECK(nearest_distance(roots, mirror) <= 1e-9 * std::abs(mirror));
  CHECK(nearest_distance(roots, -mirror) <= 1e-9 * std::abs(mirror));
  const ComplexMatrix<double> g = transfer_function(plant, mirror);
  const complex loop = 1.0 + (result.gains.cast<complex>() * g)(0, 0);
  CHECK(std::abs(loop) <= 1e-8 * (1.0 + result.gains.norm() * g.norm()));
}

TEST_CASE("two motors, a shoulder angle and an elbow rate: m p = n, all four poles placed, checked by finite elements",
          "[design][static_output]") {
  // m = p = 2, n = 4 (two pairs): as many gains as conditions, solved by Newton (nonlinear: the
  // conditions are quadratic in K). Independent check: the closed loop of the Hermite FE model
  // (12 elements per link) with the same gains has eigenvalues at the targets. Its discretisation
  // error there is far below 1e-8, but QZ on the first-order form loses accuracy next to the
  // double root at 0, more as the mesh stiffens (measured: 5e-7 relative at 12 elements, 1e-6 at
  // 24, 1e-5 at 48), so 12 elements and a bound of 1e-5 relative. The elbow's rigid-body
  // angle is seen by no displacement sensor, so s = 0 stays a closed-loop root: the verdict
  // must report it (it is not stable), and the FE model must have it too (to the ~1e-6 to which
  // QZ resolves a double root at 0).
  const Plant plant(two_links(), {{SensorKind::joint_angle, 0, 0.0, "shoulder angle"}, {SensorKind::joint_rate, 2, 0.0, "elbow rate"}},
                    two_motors());
  DesignSpec spec;
  spec.model_order = 4;
  spec.targets = {{-0.3, 0.3}, {-0.5, 0.5}};
  const auto result = design(plant, spec);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK(result.unplaced_targets.empty());
  CHECK(result.verdict.targets_met);
  CHECK(result.verdict.certified);
  CHECK_FALSE(result.verdict.stable);
  CHECK(nearest_distance(closed_loop_roots(result), 0.0) <= 1e-12);

  const auto fe_roots = fe_static_feedback_roots(plant, result.gains, 12);
  for (const auto& t : result.targets) {
    INFO("target " << t);
    CHECK(nearest_distance(fe_roots, t) <= 1e-5 * std::abs(t));
  }
  // a double root at 0: QZ resolves it to ~sqrt(eps |K|) ~ 1e-7..1e-6
  CHECK(nearest_distance(fe_roots, 0.0) <= 1e-5);
}

TEST_CASE("solve_pole_conditions: random state-space systems, the targets become eigenvalues of A - B K C",
          "[design][static_output]") {
  // Independent of the transfer-function conditions: the closed loop of a random real system
  // (A, B, C) with u = -K y is A - B K C, whose eigenvalues (Eigen's solver) must contain the
  // targets. Tolerance: Newton stops at ~64 eps of the terms of det(I + K G); the eigenvalues of
  // a random 6 x 6 matrix move by that times their condition (<~1e4 here); bound 1e-7 relative.
  std::mt19937 rng(12);
  std::normal_distribution<double> normal;
  int solved = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 6, m = 2, p = 3;
    Eigen::MatrixXd a(n, n), bm(n, m), cm(p, n);
    for (auto* x : {&a, &bm, &cm})
      for (int i = 0; i < x->rows(); ++i)
        for (int j = 0; j < x->cols(); ++j) (*x)(i, j) = normal(rng);
    // m p = 6 = n: all six targets (three pairs) are conditions
    const std::vector<complex> targets{{-1.0, 0.5}, {-2.0, 1.0}, {-1.5, 2.0}};
    std::vector<ComplexMatrix<double>> g;
    for (const auto& t : targets)
      g.push_back(cm.cast<complex>() * (t * Eigen::MatrixXcd::Identity(n, n) - a.cast<complex>()).lu().solve(bm.cast<complex>()));
    const auto sol = solve_pole_conditions<double>(g, {false, false, false});
    INFO("trial " << trial << ": " << sol.message);
    if (sol.status != Status::converged) continue;  // a real solution need not exist (m p = n)
    ++solved;
    Eigen::EigenSolver<Eigen::MatrixXd> eig(a - bm * sol.gains * cm);
    std::vector<complex> values;
    for (int i = 0; i < n; ++i) values.push_back(eig.eigenvalues()(i));
    for (const auto& t : targets) CHECK(nearest_distance(values, t) <= 1e-7 * std::abs(t));
  }
  // most random systems with m p = n have a real solution; the solver must find them
  CHECK(solved >= 5);
}

TEST_CASE("solve_pole_conditions: the gains do not depend on the sensors' units", "[design][static_output]") {
  // A sensor read in other units (its row of G times c) must give the same loop: that column of
  // K divided by c, to rounding (the scaled coordinates make the minimum-norm choice unit-free;
  // bound 1e-12 relative). One input, two sensors, one real target: one condition for two gains.
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  const int n = 4;
  Eigen::MatrixXd a(n, n), bm(n, 1), cm(2, n);
  for (auto* x : {&a, &bm, &cm})
    for (int i = 0; i < x->rows(); ++i)
      for (int j = 0; j < x->cols(); ++j) (*x)(i, j) = normal(rng);
  const complex t(-0.7, 0.0);
  const ComplexMatrix<double> g = cm.cast<complex>() * (t * Eigen::MatrixXcd::Identity(n, n) - a.cast<complex>()).lu().solve(bm.cast<complex>());
  ComplexMatrix<double> scaled = g;
  scaled.row(1) *= 1e3;  // millimetres for metres
  const auto one = solve_pole_conditions<double>({g}, {true});
  const auto other = solve_pole_conditions<double>({scaled}, {true});
  REQUIRE(one.status == Status::converged);
  REQUIRE(other.status == Status::converged);
  CHECK(std::abs(other.gains(0, 0) - one.gains(0, 0)) <= 1e-12 * one.gains.norm());
  CHECK(std::abs(other.gains(0, 1) * 1e3 - one.gains(0, 1)) <= 1e-12 * one.gains.norm());
  // and the one condition holds: 1 + K G(t) = 0
  CHECK(std::abs(1.0 + (one.gains.cast<complex>() * g)(0, 0)) <= 1e-12 * (1.0 + one.gains.norm() * g.norm()));
}

TEST_CASE("static feedback that can place no target is refused, naming the field and the way out",
          "[design][static_output][errors]") {
  // one motor, its angle only: one gain, one condition, and the target is a pair (two)
  const Plant plant(testing::paper_arm(), {{SensorKind::joint_angle, 1, 0.0, "angle"}}, testing::paper_actuators());
  DesignSpec spec;
  spec.targets = {{-0.35, 0.35}};
  CHECK_THROWS_WITH(design(plant, spec), Catch::Contains("design/model_order") && Catch::Contains("m + p - 1 = 1") &&
                                             Catch::Contains("\"feedback\": \"observer\""));
  // a real target is one condition: placed
  spec.targets = {{-0.35, 0.0}, {-0.5, 0.0}};
  const auto result = design(plant, spec);
  INFO(result.message);
  CHECK(result.status == Status::converged);
  CHECK(result.unplaced_targets.size() == 1);
  // the exact closed-form gains need the angle and the rate
  spec.method = DesignMethod::exact;
  CHECK_THROWS_WITH(design(plant, spec), Catch::Contains("design/method"));
}

TEST_CASE("the shipped two_link_three_sensors spec: two angles and one rate for four states meet the specification",
          "[design][static_output]") {
  // examples/specs/two_link_three_sensors.json: free joints with light dampers, both angles and
  // the shoulder rate. m p = 6 > n = 4 conditions: the minimum-norm solution of the pole
  // conditions leaves the other roots stable here, and the verdict (certified) says the design
  // meets its targets; the FE closed loop (12 elements per link) confirms the four placed poles
  // (bound 1e-5 relative, as above) and that nothing below 10 rad/s is unstable.
  const ArmSpec spec = load_spec(std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/two_link_three_sensors.json");
  REQUIRE(spec.design.has_value());
  const auto result = design(spec.plant, *spec.design);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK(result.specification_met());
  CHECK(result.unplaced_targets.empty());
  REQUIRE(result.gains.rows() == 2);
  REQUIRE(result.gains.cols() == 3);
  const auto fe_roots = fe_static_feedback_roots(spec.plant, result.gains, 12);
  for (const auto& t : result.targets) {
    INFO("target " << t);
    CHECK(nearest_distance(fe_roots, t) <= 1e-5 * std::abs(t));
  }
  for (const auto& z : fe_roots)
    if (std::abs(z) < 10.0) CHECK(z.real() < 0.0);
}

TEST_CASE("the shipped three_joint_space_arm spec: three motors and their rates, SI units and a 14.5 t payload",
          "[design][static_output][fe]") {
  // examples/specs/three_joint_space_arm.json: 3 motors, 3 joint rates, model order 4 (the two
  // payload modes at 0.33 and 1.34 rad/s). m p = 9 >= n = 4 conditions: all four targets are
  // placed by the exact pole conditions and the certified closed loop meets the specification.
  // Independently, the FE closed loop (Hermite cubics, the same 3 x 3 gains) has a root within
  // 2e-5 relative of each target. Its error here is rounding in QZ, not discretisation: the
  // pencil of element stiffnesses ~EI/h^3 (1e8) against a 14.5 t payload and rotational masses
  // ~mu h^3 spreads as h^-6, and the distance to the first pair grows with refinement (measured:
  // 7e-6 relative at 4 elements per beam, 1.7e-5 at 8, 6e-4 at 16), while the payload modes,
  // governed by the joints and the payload, are resolved by 4 elements. So 4 elements, and a
  // bound of three times the measured floor. Nothing in the FE model below 100 rad/s (the lightly
  // damped 50.9 rad/s bending mode included) is unstable.
  const ArmSpec spec = load_spec(std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/three_joint_space_arm.json");
  REQUIRE(spec.design.has_value());
  REQUIRE(spec.plant.inputs() == 3);
  REQUIRE(spec.plant.outputs() == 3);
  const auto result = design(spec.plant, *spec.design);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK(result.specification_met());
  CHECK(result.unplaced_targets.empty());
  CHECK(result.higher_modes_certified());
  REQUIRE(result.gains.rows() == 3);
  REQUIRE(result.gains.cols() == 3);
  const auto fe_roots = fe_static_feedback_roots(spec.plant, result.gains, 4);
  for (const auto& t : result.targets) {
    INFO("target " << t << ", nearest FE root at " << nearest_distance(fe_roots, t));
    CHECK(nearest_distance(fe_roots, t) <= 2e-5 * std::abs(t));
  }
  for (const auto& z : fe_roots)
    if (std::abs(z) < 100.0) {
      INFO("FE root " << z);
      CHECK(z.real() < 0.0);
    }
}
