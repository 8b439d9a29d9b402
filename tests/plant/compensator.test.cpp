// SPDX-License-Identifier: MIT
// A dynamic compensator closed around a plant (plant/compensator.hpp, plant_characteristic.hpp):
// the closed loop's roots against an independent FE model with the compensator's states, against
// det(I + H G) of the open loop, and in the case where the compensator does not act; the Schur
// route of the bordered determinant against the dense bordered matrix.
#include <catch2/catch.hpp>
#include <cmath>

#include "flexarm/flexarm.hpp"
#include "support/fe_model.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;

namespace {

// the paper's arm with a light damper at the joint (the FE model carries it as c [1 -1; -1 1])
Chain damped_arm() {
  return Chain({Beam{0.5, 1.0, 1.0}, RotaryJoint{1e-6, 0.005, 0.0, 0.0, true}, Beam{0.5, 1.0, 1.0}}, Boundary::clamped,
               Boundary::free);
}

// a stable second-order compensator from the joint angle to its torque (a lead filter)
Compensator lead_filter() {
  Compensator c;
  c.A.resize(2, 2);
  c.A << -2.0, 1.0, -1.5, -3.0;
  c.B.resize(2, 1);
  c.B << 1.0, 2.5;
  c.C.resize(1, 2);
  c.C << 0.8, 0.6;
  return c;
}

RootSearchOptions<double> first(int count) {
  RootSearchOptions<double> o;
  o.count = count;
  return o;
}

}  // namespace

TEST_CASE("a compensator that does not act adds its own eigenvalues and moves none of the plant's", "[compensator]") {
  // C = 0: u = 0 whatever the compensator's states do, so the closed loop is block-triangular:
  // its roots are the chain's and eig(A) = -2.5 +- 1.118i exactly. Tolerance 1e-12 relative:
  // both routes are accurate to ~1e-15 (the eigenvalues of A by the bordered determinant's roots).
  const Plant plant(testing::paper_arm(), {{SensorKind::joint_angle, 1, 0.0, "angle"}}, testing::paper_actuators());
  Compensator idle = lead_filter();
  idle.C.setZero();
  const auto closed = find_eigenvalues(plant.with_compensator(idle), first(10));
  auto expected = find_eigenvalues(plant.chain(), first(8));
  REQUIRE(closed.certified);
  REQUIRE(expected.certified);
  std::vector<complex> want;
  for (const auto& r : expected.roots) want.push_back(r.value);
  want.push_back({-2.5, std::sqrt(1.25)});  // trace -5, determinant 7.5
  want.push_back({-2.5, -std::sqrt(1.25)});
  sort_roots(want);
  REQUIRE(closed.roots.size() == want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    INFO("root " << k << ": " << closed.roots[k].value << " against " << want[k]);
    CHECK(std::abs(closed.roots[k].value - want[k]) <= 1e-12 * std::abs(want[k]));
  }
}

TEST_CASE("the Schur route of the compensated determinant is the dense bordered determinant", "[compensator]") {
  // det [A + B K C, B C_c; -B_c C, sI - A_c] = det(sI - A_c) det(A + B (K + H(s)) C): two
  // factorisations of the same matrix, equal to rounding times its condition (measured ~1e-15;
  // tolerance 1e-11 relative, s kept away from the roots so that the condition stays small).
  const Plant plant(damped_arm(), {{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::deflection, 2, 0.5, "tip"}},
                    {{ActuatorKind::joint_torque, 1, 0.0, "torque"}, {ActuatorKind::point_force, 2, 0.3, "force"}});
  Compensator c;
  c.A.resize(3, 3);
  c.A << -1.0, 2.0, 0.0, -2.0, -1.0, 0.5, 0.0, 0.3, -4.0;
  c.B.resize(3, 2);
  c.B << 1.0, 0.2, -0.5, 1.0, 0.3, 0.7;
  c.C.resize(2, 3);
  c.C << 0.4, -0.2, 0.9, 0.1, 0.5, -0.3;
  Eigen::MatrixXd k(2, 2);
  k << 0.3, 0.0, 0.0, 0.2;  // and some static feedback beside it
  const Plant closed = plant.with_output_feedback(k).with_compensator(c);
  for (const complex s : {complex(0.3, 0.2), complex(-1, 3), complex(0.1, 30), complex(2, 100)}) {
    INFO("s = " << s);
    const auto schur = detail::closed_loop_determinant(closed, s);
    const auto dense = detail::bordered_determinant(closed, s, ComplexMatrix<double>(closed.output_feedback().cast<complex>()));
    const complex ratio = schur.mantissa / dense.mantissa * std::exp(schur.log_scale - dense.log_scale);
    CHECK(std::abs(ratio - 1.0) <= 1e-11);
  }
}

TEST_CASE("the compensated closed loop's roots are the FE model's with the compensator's states", "[compensator][fe]") {
  // The FE model (tests/support/fe_model.hpp) shares nothing with the transfer matrices but the
  // physical parameters; with the compensator's states appended its first-order form has the
  // closed loop's eigenvalues. Hermite cubics converge like h^4: from 12 to 24 elements per beam
  // the error must fall by ~16 (at least 8 asserted; measured 16.0 on the flexible modes) and be
  // below 1e-6 relative at 24 (measured 5e-7 at the 61.7 rad/s mode, 2e-9 on the lowest roots).
  const auto arm = damped_arm();
  const Plant plant(arm, {{SensorKind::joint_angle, 1, 0.0, "angle"}}, testing::paper_actuators());
  const auto comp = lead_filter();
  const auto exact = find_eigenvalues(plant.with_compensator(comp), first(8));
  REQUIRE(exact.certified);
  const auto coarse = flexarm_test::fe_compensated_eigenvalues(arm, 1, 12, comp.A, comp.B, comp.C);
  const auto fine = flexarm_test::fe_compensated_eigenvalues(arm, 1, 24, comp.A, comp.B, comp.C);
  const auto nearest = [](const std::vector<complex>& list, const complex& z) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : list) best = std::min(best, std::abs(w - z));
    return best;
  };
  for (const auto& r : exact.roots) {
    const double scale = std::abs(r.value), e12 = nearest(coarse, r.value) / scale, e24 = nearest(fine, r.value) / scale;
    INFO("root " << r.value << ": FE error 12 el. " << e12 << ", 24 el. " << e24);
    CHECK(e24 <= 1e-6);
    // the h^4 rate where discretisation dominates; below ~1e-8 the QZ rounding of this
    // non-normal pencil does (measured: 48 elements are no closer than 24 on the lowest roots)
    if (e24 > 1e-8) CHECK(e12 >= 8 * e24);
  }
}

TEST_CASE("every compensated closed-loop root makes the open loop's return difference singular", "[compensator]") {
  // Independent of the bordered determinant: det(I + H(s) G(s)) with the open loop's exact G
  // (the block system solved for the inputs) must vanish at every closed-loop root, here a
  // non-collocated loop (tip deflection to the joint torque). Tolerance: 1e-9 of
  // 1 + |H| |G|, the size of the terms that cancel (G is accurate to ~1e-14 relative near, but
  // not at, its poles; measured ~1e-12).
  const Plant plant(damped_arm(), {{SensorKind::deflection, 2, 0.5, "tip"}}, testing::paper_actuators());
  const auto comp = lead_filter();
  const auto roots = find_eigenvalues(plant.with_compensator(comp), first(8));
  REQUIRE(roots.certified);
  for (const auto& r : roots.roots) {
    INFO("root " << r.value);
    const auto h = comp.evaluate(r.value);
    REQUIRE_FALSE(h.singular);
    const ComplexMatrix<double> g = transfer_function(plant, r.value);
    const complex d = 1.0 + (h.gain * g)(0, 0);
    CHECK(std::abs(d) <= 1e-9 * (1.0 + std::abs(h.gain(0, 0)) * std::abs(g(0, 0))));
  }
}

TEST_CASE("a compensator that does not fit the plant is refused naming the field", "[compensator][errors]") {
  const Plant plant(testing::paper_arm(), {{SensorKind::joint_angle, 1, 0.0, "angle"}}, testing::paper_actuators());
  const auto message = [&](const Compensator& c) {
    try {
      (void)plant.with_compensator(c);
    } catch (const invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  Compensator c = lead_filter();
  c.B.resize(2, 2);
  c.B.setOnes();
  CHECK_THAT(message(c), Catch::Contains("compensator/B") && Catch::Contains("2 x 1"));
  c = lead_filter();
  c.C(0, 1) = std::nan("");
  CHECK_THAT(message(c), Catch::Contains("compensator/C") && Catch::Contains("not finite"));
  c = lead_filter();
  c.A.resize(2, 3);
  CHECK_THAT(message(c), Catch::Contains("compensator/A"));
  CHECK_THAT(message(Compensator{}), Catch::Contains("compensator/A"));
  const Plant once = plant.with_compensator(lead_filter());
  CHECK_THROWS_WITH(once.with_compensator(lead_filter()), Catch::Contains("already has a compensator"));
}
