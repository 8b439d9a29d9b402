// SPDX-License-Identifier: MIT
// Modal models with several actuators, joint_rate as an output of G(s), and the eigenvalues of
// the real modal form (issue 16: behaviours with no test).
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "flexarm/modal/modal_model.hpp"
#include "support/first_roots.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;
using flexarm::testing::first_roots;

namespace {
Plant two_input_plant(const Chain& arm) {
  return Plant(arm, {{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::deflection, 2, 0.5, "tip"}},
               {{ActuatorKind::joint_torque, 1, 0.0, "torque"}, {ActuatorKind::point_force, 2, 0.5, "tip force"}});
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

TEST_CASE("the fitted residues converge to the contour residues like the fit offset squared", "[modal][residues]") {
  // The least-squares B of eq. (9) would be the exact residue if G had only the modelled poles.
  // What the fit must absorb besides them is analytic near each pole; on the K = 4 points of a
  // circle of radius r around lambda_j its Taylor terms (s - lambda_j)^k are orthogonal to the
  // mode's own column 1/(s - lambda_j) except for k = K - 1, and what leaks in through the other
  // modes' columns (smooth near lambda_j) is O(r^2) of |G|: the bias of C_j B_j is c r^2, r =
  // offset |lambda_j|, relative to the largest residue (it does not scale with mode j's own
  // residue). Measured on this two-input model (4 modes) and the one-input model of the paper
  // (6 modes): relative to the largest residue, the difference falls 100-fold per decade of
  // offset (mode 5 of the paper's model: 1.42e-7 at 1e-4, 1.42e-9 at 1e-5, so c = 14.2, the
  // largest; modes 0..4 c <= 3.3), down to the rounding floor (~1e-11: G at 1e-5 |lambda| from
  // a pole carries ~1e5 eps). Bound at offset o: 20 o^2 + 1e-10 (2.0e-7 at 1e-4, 2.1e-9 at
  // 1e-5). A perturbation of B by 1e-6 (relative) moves mode 0's C_j B_j by 1.4e-7 of the
  // largest residue: it fails the 1e-5 bound by a factor ~70, where the default offset's bias
  // (~5e-6 of the third pair's own residue, modal_model.test.cpp) hides it.
  const Chain arm = flexarm::testing::paper_arm().with_joint_gains(1, 0.1, 0.1);
  struct Case {
    const char* name;
    Plant plant;
    int modes;
  };
  const std::vector<Case> cases{{"two inputs", two_input_plant(arm), 4},
                                {"the paper's sensors", Plant(arm, flexarm::testing::paper_sensors(), flexarm::testing::paper_actuators()), 6}};
  for (const auto& c : cases) {
    const auto lambda = first_roots(arm, c.modes);
    // independent residues: contour averages of (s - lambda) G(s) on circles of 1e-4 |lambda|
    // (16 points: exact for the Laurent terms up to degree 15, so the truncation is ~(1e-4)^16)
    std::vector<Eigen::MatrixXcd> residues;
    double largest = 0;
    for (int j = 0; j < lambda.size(); ++j) {
      Eigen::MatrixXcd residue = Eigen::MatrixXcd::Zero(c.plant.outputs(), c.plant.inputs());
      const double radius = 1e-4 * std::abs(lambda(j));
      const int points = 16;
      for (int k = 0; k < points; ++k) {
        const complex d = radius * std::polar(1.0, 2 * 3.141592653589793 * (k + 0.25) / points);
        residue += d * transfer_function(c.plant, lambda(j) + d) / double(points);
      }
      largest = std::max(largest, residue.norm());
      residues.push_back(residue);
    }
    for (const double offset : {1e-4, 1e-5}) {
      FitOptions fit;
      fit.offset = offset;
      const auto model = build_modal_model(c.plant, lambda, fit);
      const double bound = 20 * offset * offset + 1e-10;
      for (int j = 0; j < lambda.size(); ++j) {
        const Eigen::MatrixXcd ours = model.C.col(j) * model.B.row(j);
        const double error = (ours - residues[static_cast<std::size_t>(j)]).norm() / largest;
        INFO(c.name << ", offset " << offset << ", mode " << j << ": |C_j B_j - residue| / largest residue " << error
                    << ", bound " << bound);
        CHECK(error <= bound);
      }
    }
  }
}
