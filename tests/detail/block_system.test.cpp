// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "flexarm/detail/block_system.hpp"
#include "flexarm/plant/plant.hpp"

using namespace flexarm;
using detail::BlockSystem;
using detail::ChainPoint;

namespace {

struct BlockCase {
  std::string name;
  Chain chain;
  std::vector<ChainPoint<double>> points, loads;  // deflection sensors, point forces
  std::vector<Actuator> actuators;
};

std::vector<BlockCase> block_cases() {
  std::vector<BlockCase> cases;
  // Fig. 4-1: the soft joint (k = 1e-6) leaves theta nearly free
  cases.push_back({"Fig. 4-1, k = 1e-6",
                   Chain({Beam{0.5, 1, 1}, RotaryJoint{1e-6, 0, 0, 0, true}, Beam{0.5, 1, 1}}, Boundary::clamped,
                         Boundary::free),
                   {{2, 0.5}},
                   {},
                   {{ActuatorKind::joint_torque, 1, 0.0, "torque"}}});
  // joints, masses and point forces with deflection sensors at the same points
  cases.push_back({"joint, tip mass, forces",
                   Chain({Beam{0.7, 1.0, 1.0}, RotaryJoint{3.0, 0.2, 0, 0, true}, Beam{0.5, 2.0, 0.5}, PointMass{0.3, 0.01}},
                         Boundary::clamped, Boundary::free),
                   {{0, 0.3}, {2, 0.4}, {2, 0.5}},
                   {{0, 0.3}, {2, 0.4}},
                   {{ActuatorKind::point_force, 0, 0.3, "f0"},
                    {ActuatorKind::point_force, 2, 0.4, "f2"},
                    {ActuatorKind::joint_torque, 1, 0.0, "torque"}}});
  // every other element kind, two joints, pinned/sliding ends
  cases.push_back({"springs, rigid bodies, two joints",
                   Chain({Beam{1.0, 2.0, 0.5}, TranslationalSpring{5.0, 0.1}, RotaryJoint{0, 0.5, 2.0, 0.1, true},
                          RigidBody{0.4, 0.02, 0.2, 0.1}, Beam{0.8, 1.0, 1.0}, RigidLink{0.1}, RotaryJoint{1e-6, 0, 0, 0, true},
                          Beam{0.3, 0.5, 0.2}, PointMass{0.2, 0.0}},
                         Boundary::pinned, Boundary::sliding),
                   {{0, 0.25}, {4, 0.8}, {7, 0.1}},
                   {{4, 0.3}},
                   {{ActuatorKind::point_force, 4, 0.3, "f"},
                    {ActuatorKind::joint_torque, 2, 0.0, "t2"},
                    {ActuatorKind::joint_torque, 6, 0.0, "t6"}}});
  return cases;
}

// low s (one piece per beam), near the axis, damped, and high s (hundreds of unknowns)
const std::vector<complex> kPoints{complex(0, 0), complex(0.3, 2.0), complex(-0.5, 17.0), complex(1e-3, 150.0),
                                   complex(-3.0, 1e3), complex(0, 1e4 * (1 + 1e-7))};

}  // namespace

TEST_CASE("block system: the banded solve equals the dense solve of matrix()", "[chain][block_system]") {
  for (const BlockCase& c : block_cases()) {
    for (const complex s : kPoints) {
      INFO(c.name << ", s = " << s);
      const BlockSystem<double> sys(c.chain, s, c.points, c.loads);
      Eigen::MatrixXcd rhs(sys.size(), static_cast<int>(c.actuators.size()));
      for (std::size_t k = 0; k < c.actuators.size(); ++k) rhs.col(static_cast<int>(k)) = detail::input(sys, c.actuators[k]);
      const Eigen::MatrixXcd x_dense = Eigen::PartialPivLU<Eigen::MatrixXcd>(sys.matrix()).solve(rhs);
      const auto lu = sys.factorize();
      REQUIRE(lu.first_zero_pivot() == -1);
      const Eigen::MatrixXcd x = lu.solve(rhs);
      // two partial-pivoting eliminations of one system (columns in another order) differ by
      // their rounding errors: ~1e-15 at low s; at s = 1e4 j (313 unknowns, near-resonant) the
      // dense solution itself is 1.7e-13 off a long-double solve of the same system (the banded
      // one 0.9e-13), so 3e-13
      const double difference = (x - x_dense).norm() / x_dense.norm();
      INFO("unknowns " << sys.size() << ", relative difference " << difference);
      CHECK(difference <= 3e-13);
    }
  }
}

TEST_CASE("block system: the banded form, product and norms read the same entries as matrix()", "[chain][block_system]") {
  for (const BlockCase& c : block_cases()) {
    for (const complex s : {complex(0.3, 2.0), complex(0, 1e3)}) {
      INFO(c.name << ", s = " << s);
      const BlockSystem<double> sys(c.chain, s, c.points, c.loads);
      const Eigen::MatrixXcd a = sys.matrix();
      const auto band = sys.banded();
      // chain-ordered columns: each piece touches only its neighbours. 5 sub-diagonals (a
      // piece's last row reaches its left node's first state) and 3 super-diagonals (a joint's
      // theta); a wider band would mean the column order is broken.
      CHECK(band.sub_diagonals() <= 5);
      CHECK(band.super_diagonals() <= 3);
      const Eigen::MatrixXcd chain_ordered = band.dense();
      for (int u = 0; u < sys.size(); ++u) CHECK(chain_ordered.col(sys.chain_column(u)) == a.col(u));  // exact: a copy
      Eigen::VectorXcd x(sys.size());
      for (int i = 0; i < sys.size(); ++i) x(i) = complex(1.0 + 0.1 * i, 0.5 - 0.03 * i);
      // the same products summed in another order: rounding of |A| |x|
      CHECK((sys.multiply(x) - a * x).norm() <= 1e-15 * a.cwiseAbs().maxCoeff() * x.norm() * sys.size());
      CHECK(sys.max_abs_entry() == Approx(a.cwiseAbs().maxCoeff()).epsilon(1e-15));  // sqrt of max |.|^2 vs hypot
      CHECK(sys.frobenius_norm() == Approx(a.norm()).epsilon(1e-14));                // sums in another order
    }
  }
}
