// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "flexarm/response/transfer_function.hpp"
#include "flexarm/roots/search.hpp"

using namespace flexarm;

TEST_CASE("static compliance of a cantilever: L^3/3EI and L^2/2EI", "[response]") {
  const double L = 1.3, EI = 2.5, mu = 0.7;
  const Chain beam({Beam{L, EI, mu}}, Boundary::clamped, Boundary::free);
  const std::vector<Sensor> sensors{{SensorKind::deflection, 0, L, "tip"}, {SensorKind::slope, 0, L, "slope"}};
  const std::vector<Actuator> force{{ActuatorKind::point_force, 0, L, "tip force"}};
  const auto g = transfer_function(Plant(beam, sensors, force), complex(0, 0));
  // s = 0 exactly: the power series makes the static limit exact, so 1e-13
  CHECK(std::abs(g(0, 0) - L * L * L / (3 * EI)) <= 1e-13 * L * L * L / (3 * EI));
  // psi = -dw/dz (types.hpp)
  CHECK(std::abs(g(1, 0) + L * L / (2 * EI)) <= 1e-13 * L * L / (2 * EI));
  // a force at mid-span: w(L) = a^2 (3L - a) / 6EI
  const std::vector<Actuator> mid{{ActuatorKind::point_force, 0, L / 2, "mid force"}};
  const double a = L / 2;
  CHECK(std::abs(transfer_function(Plant(beam, sensors, mid), complex(0, 0))(0, 0) - a * a * (3 * L - a) / (6 * EI)) <= 1e-13);
}

TEST_CASE("reciprocity (Maxwell-Betti): G_ab = G_ba for force and deflection", "[response]") {
  const Chain arm({Beam{0.7, 1.0, 1.0}, RotaryJoint{3.0, 0.2, 0, 0, true}, Beam{0.5, 2.0, 0.5}, PointMass{0.3, 0.01}},
                  Boundary::clamped, Boundary::free);
  const std::vector<Sensor> at_a{{SensorKind::deflection, 0, 0.3, "a"}}, at_b{{SensorKind::deflection, 2, 0.4, "b"}};
  const std::vector<Actuator> f_a{{ActuatorKind::point_force, 0, 0.3, "a"}}, f_b{{ActuatorKind::point_force, 2, 0.4, "b"}};
  for (const complex s : {complex(0.1, 2.0), complex(-0.5, 17.0), complex(1.0, 0.0), complex(-3.0, 150.0)}) {
    const complex ab = transfer_function(Plant(arm, at_a, f_b), s)(0, 0), ba = transfer_function(Plant(arm, at_b, f_a), s)(0, 0);
    // a symmetric dynamic stiffness: equal to rounding amplified by the solve (1e-11)
    CHECK(std::abs(ab - ba) <= 1e-11 * std::abs(ab));
  }
}

TEST_CASE("joint torque to joint angle: 1/k statically, and a pole at every eigenvalue", "[response]") {
  const double k = 4.0;
  const Chain arm({Beam{0.5, 1, 1}, RotaryJoint{k, 0, 0, 0, true}, Beam{0.5, 1, 1}}, Boundary::clamped, Boundary::free);
  const std::vector<Sensor> angle{{SensorKind::joint_angle, 1, 0, "theta"}};
  const std::vector<Actuator> torque{{ActuatorKind::joint_torque, 1, 0, "tau"}};
  // the outer beam carries no load at s = 0, so theta = tau / k exactly
  CHECK(std::abs(transfer_function(Plant(arm, angle, torque), complex(0, 0))(0, 0) - 1.0 / k) <= 1e-14);
  RootSearchOptions<double> options;
  options.count = 2;
  const complex lambda = find_eigenvalues(arm, options).roots[1].value;
  CHECK_THROWS_AS(transfer_function(Plant(arm, angle, torque), lambda), pole_error);
  // approaching the pole G grows like 1/(s - lambda)
  const complex g1 = transfer_function(Plant(arm, angle, torque), lambda + 1e-4)(0, 0);
  const complex g2 = transfer_function(Plant(arm, angle, torque), lambda + 1e-5)(0, 0);
  CHECK(std::abs(g2 / g1) == Approx(10.0).epsilon(1e-3));
}

TEST_CASE("G(s) where the block system would be too large or s is not finite: invalid_argument, no overflow",
          "[response]") {
  using Catch::Matchers::Contains;
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  const std::vector<Sensor> tip{{SensorKind::deflection, 0, 1.0, "tip"}};
  const std::vector<Actuator> force{{ActuatorKind::point_force, 0, 1.0, "tip force"}};
  // |beta| = sqrt(|s|) = 1e6 would need ~7e5 pieces (a dense matrix of ~1e14 bytes) and an
  // infinite s an infinite count: both overflowed the int piece count
  CHECK_THROWS_WITH(transfer_function(Plant(beam, tip, force), complex(0, 1e12)), Contains("needs more than 2048 beam pieces"));
  CHECK_THROWS_WITH(transfer_function(Plant(beam, tip, force), complex(0, std::numeric_limits<double>::infinity())),
                    Contains("s: must be finite"));
  // |beta| = 3000 (mode ~955) is still within the limit: 2000 pieces
  CHECK_NOTHROW(detail::BlockSystem<double>(beam, complex(0, 9e6)));
}
