// SPDX-License-Identifier: MIT
// The design does not depend on the units (issue 16): the paper's arm in other units of length,
// mass and time designs in the same iterations to the same poles, scaled.
#include <catch2/catch.hpp>

#include <cmath>

#include "flexarm/design/design_loop.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;
using flexarm::testing::paper_cases;

TEST_CASE("the design in other units: same iterations, poles and gains scaled", "[design][units]") {
  // lengths x 3, EI x 1e4, mu x 10 (issue 16's example): Bernoulli-Euler roots scale with
  // sqrt(EI / mu) / L^2, so time scales by 1 / f with f = sqrt(1e4 / 10) / 9; a joint stiffness
  // (torque / rad = EI / L) scales by 1e4 / 3, a rate gain by that over f
  const double length = 3.0, ei = 1e4, mu = 10.0;
  const double f = std::sqrt(ei / mu) / (length * length), stiffness = ei / length;
  const Chain scaled({Beam{0.5 * length, ei, mu}, RotaryJoint{1e-6 * stiffness, 0.0, 0.0, 0.0, true}, Beam{0.5 * length, ei, mu}},
                     Boundary::clamped, Boundary::free);
  const Plant base(flexarm::testing::paper_arm(), flexarm::testing::paper_sensors(), flexarm::testing::paper_actuators());
  const Plant other(scaled, flexarm::testing::paper_sensors(), flexarm::testing::paper_actuators());
  for (const auto& c : paper_cases()) {
    DesignSpec spec;
    spec.targets = {c.target};
    const auto a = design(base, spec);
    spec.targets = {c.target * f};
    const auto b = design(other, spec);
    INFO(c.name << ": " << a.message << " / " << b.message);
    REQUIRE(a.status == Status::converged);
    REQUIRE(b.status == Status::converged);
    // the tolerance is relative, so the stopping rule sees the same numbers
    CHECK(a.iterations.size() == b.iterations.size());
    for (std::size_t i = 0; i < a.iterations.size() && i < b.iterations.size(); ++i)
      // each iterate is the same computation in other units, but not the same numbers. Measured:
      // up to 2.6e-7 relative in an intermediate iterate. The root residual is not the cause (it
      // is unit-independent since issue 13 item 4, docs/residual.md, and the search does not
      // stop on it); where the difference enters is not analysed. Bounded here by the loop's own
      // tolerance (1e-6), which is what makes the iteration counts equal
      CHECK(std::abs(b.iterations[i].true_poles.back() / f - a.iterations[i].true_poles.back()) <=
            spec.tolerance * std::abs(a.iterations[i].true_poles.back()));
    // the final gains: both runs stop within 1e-6 of the same (scaled) targets
    CHECK(b.position_gain / stiffness == Approx(a.position_gain).epsilon(1e-5));
    CHECK(b.velocity_gain * f / stiffness == Approx(a.velocity_gain).epsilon(1e-5));
  }
}
