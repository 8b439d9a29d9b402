// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <Eigen/Eigenvalues>

#include "flexarm/modal/modal_model.hpp"
#include "support/first_roots.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;
using flexarm::testing::first_roots;
using flexarm::testing::paper_actuators;
using flexarm::testing::paper_arm;
using flexarm::testing::paper_sensors;

TEST_CASE("B is the residue of the exact G(s): C_j B_j = lim (s - lambda_j) G(s)", "[modal]") {
  const Chain arm = paper_arm().with_joint_gains(1, 0.1, 0.1);
  const auto lambda = first_roots(arm, 6);
  const auto model = build_modal_model(Plant(arm, paper_sensors(), paper_actuators()), lambda);
  for (int j = 0; j < lambda.size(); ++j) {
    // independent residue: a contour average of (s - lambda) G(s) on a small circle
    Eigen::MatrixXcd residue = Eigen::MatrixXcd::Zero(2, 1);
    const double radius = 1e-4 * std::abs(lambda(j));
    const int points = 16;
    for (int k = 0; k < points; ++k) {
      const complex d = radius * std::polar(1.0, 2 * 3.141592653589793 * (k + 0.25) / points);
      residue += d * transfer_function(Plant(arm, paper_sensors(), paper_actuators()), lambda(j) + d) / double(points);
    }
    const Eigen::MatrixXcd ours = model.C.col(j) * model.B.row(j);
    // The fit's points sit at 1e-3 |lambda|, where the truncated modes G_rest ~ |G(0)| bias the
    // fitted residue by about 1e-3 |lambda| |G_rest|; a mode that barely moves the joint (small
    // residue) shows this bias most, so the bound is relative to the largest residue.
    const double bias = 2e-3 * std::abs(lambda(j)) * transfer_function(Plant(arm, paper_sensors(), paper_actuators()), complex(0, 0)).norm();
    INFO("mode " << j << ": residue " << residue.norm() << ", difference " << (ours - residue).norm() << ", bias bound " << bias);
    CHECK((ours - residue).norm() <= bias);
  }
}

TEST_CASE("G_n(s) - G(s) stays bounded at the modelled poles: the model carries their exact poles", "[modal]") {
  const Chain arm = paper_arm().with_joint_gains(1, 0.2, 0.05);
  const auto lambda = first_roots(arm, 6);
  const auto model = build_modal_model(Plant(arm, paper_sensors(), paper_actuators()), lambda);
  for (int j = 0; j < lambda.size(); ++j) {
    auto gap = [&](double distance) {
      const complex s = lambda(j) + distance * std::abs(lambda(j)) * complex(0.6, 0.8);
      return (model.transfer_function(s) - transfer_function(Plant(arm, paper_sensors(), paper_actuators()), s)).norm();
    };
    auto size = [&](double distance) {
      const complex s = lambda(j) + distance * std::abs(lambda(j)) * complex(0.6, 0.8);
      return transfer_function(Plant(arm, paper_sensors(), paper_actuators()), s).norm();
    };
    // G grows like 1/(s - lambda_j) (tenfold from distance 1e-2 to 1e-3 where the mode moves
    // the joint; mode 3 barely does, sec. 4.3.3); the difference (the truncated modes and the
    // fit's bias, analytic at lambda_j) must not grow like that
    CHECK(gap(1e-3) < 2 * gap(1e-2) + 1e-9 * size(1e-3));
  }
}

TEST_CASE("the real form has the same eigenvalues and transfer function", "[modal]") {
  const Chain arm = paper_arm().with_joint_gains(1, 0.2, 0.05);
  const auto lambda = first_roots(arm, 4);
  const auto model = build_modal_model(Plant(arm, paper_sensors(), paper_actuators()), lambda);
  const auto real = model.to_real_form();
  REQUIRE(real.A.rows() == 4);
  // block [sigma, omega; -omega, sigma]
  CHECK(real.A(0, 1) == Approx(-real.A(1, 0)));
  CHECK(real.A(0, 0) == Approx(real.A(1, 1)));
  const complex s(0.3, 1.7);
  const Eigen::MatrixXcd g_real = real.C.cast<complex>() *
                                  (s * Eigen::MatrixXcd::Identity(4, 4) - real.A.cast<complex>()).inverse() *
                                  real.B.cast<complex>();
  // a similarity transform: equal to rounding
  CHECK((g_real - model.transfer_function(s)).norm() <= 1e-12 * g_real.norm());
}
