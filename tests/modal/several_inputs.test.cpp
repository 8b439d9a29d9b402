// SPDX-License-Identifier: MIT
// Modal models with several actuators, joint_rate as an output of G(s), and the eigenvalues of
// the real modal form (issue 16: behaviours with no test).
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "flexarm/modal/modal_model.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;

namespace {
Plant two_input_plant(const Chain& arm) {
  return Plant(arm, {{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::deflection, 2, 0.5, "tip"}},
               {{ActuatorKind::joint_torque, 1, 0.0, "torque"}, {ActuatorKind::point_force, 2, 0.5, "tip force"}});
}
Eigen::VectorXcd first_roots(const Chain& chain, int n) {
  RootSearchOptions<double> options;
  options.count = n;
  const auto roots = find_eigenvalues(chain, options);
  Eigen::VectorXcd l(n);
  for (int k = 0; k < n; ++k) l(k) = roots.roots[static_cast<std::size_t>(k)].value;
  return l;
}
}  // namespace

TEST_CASE("joint_rate is s times joint_angle in the exact G(s)", "[response]") {
  const Chain arm = flexarm::testing::paper_arm().with_joint_gains(1, 0.3, 0.1);
  const Plant plant(arm, {{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::joint_rate, 1, 0.0, "rate"}},
                    {{ActuatorKind::joint_torque, 1, 0.0, "torque"}});
  for (const complex s : {complex(0.2, 1.0), complex(-0.5, 7.0), complex(0.0, 40.0)}) {
    const auto g = transfer_function(plant, s);
    // the rate output is s times the angle unknown of the same solve: rounding of one product
    CHECK(std::abs(g(1, 0) - s * g(0, 0)) <= 4 * std::numeric_limits<double>::epsilon() * std::abs(s * g(0, 0)));
  }
}

TEST_CASE("a modal model with two actuators: each column of B is the residue of its input", "[modal]") {
  const Chain arm = flexarm::testing::paper_arm().with_joint_gains(1, 0.1, 0.1);
  const Plant plant = two_input_plant(arm);
  const auto lambda = first_roots(arm, 4);
  const auto model = build_modal_model(plant, lambda);
  REQUIRE(model.B.cols() == 2);
  const double g0 = transfer_function(plant, complex(0, 0)).norm();
  for (int j = 0; j < lambda.size(); ++j) {
    // independent residue: a contour average of (s - lambda) G(s) on a small circle, per input
    Eigen::MatrixXcd residue = Eigen::MatrixXcd::Zero(2, 2);
    const double radius = 1e-4 * std::abs(lambda(j));
    const int points = 16;
    for (int k = 0; k < points; ++k) {
      const complex d = radius * std::polar(1.0, 2 * 3.141592653589793 * (k + 0.25) / points);
      residue += d * transfer_function(plant, lambda(j) + d) / double(points);
    }
    const Eigen::MatrixXcd ours = model.C.col(j) * model.B.row(j);
    // as for one input (modal_model.test.cpp): the fit points at 1e-3 |lambda| see the truncated
    // modes, ~|G(0)|, which bias the residue by about 1e-3 |lambda| |G(0)|
    const double bias = 2e-3 * std::abs(lambda(j)) * g0;
    INFO("mode " << j << ": residue " << residue.norm() << ", difference " << (ours - residue).norm());
    CHECK((ours - residue).norm() <= bias);
  }
}

TEST_CASE("the real modal form has the modal model's eigenvalues", "[modal]") {
  const Chain arm = flexarm::testing::paper_arm().with_joint_gains(1, 0.2, 0.05);
  const auto lambda = first_roots(arm, 4);  // two conjugate pairs, adjacent (to_real_form's input)
  const auto model = build_modal_model(two_input_plant(arm), lambda);
  const auto real = model.to_real_form();
  Eigen::EigenSolver<Eigen::MatrixXd> eig(real.A);
  REQUIRE(eig.info() == Eigen::Success);
  // each eigenvalue of the real A is one of the modal eigenvalues, each used once: the blocks
  // [sigma, omega; -omega, sigma] have eigenvalues sigma +- j omega exactly, the solver adds
  // rounding of |A| eps
  std::vector<bool> used(static_cast<std::size_t>(lambda.size()), false);
  for (int k = 0; k < eig.eigenvalues().size(); ++k) {
    const complex e = eig.eigenvalues()(k);
    int best = -1;
    for (int j = 0; j < lambda.size(); ++j)
      if (!used[static_cast<std::size_t>(j)] && (best < 0 || std::abs(lambda(j) - e) < std::abs(lambda(best) - e))) best = j;
    REQUIRE(best >= 0);
    used[static_cast<std::size_t>(best)] = true;
    CHECK(std::abs(lambda(best) - e) <= 1e-13 * lambda.cwiseAbs().maxCoeff());
  }
}
