// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "flexarm/design/design_loop.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;
using flexarm::testing::paper_actuators;
using flexarm::testing::paper_arm;
using flexarm::testing::paper_cases;
using flexarm::testing::paper_sensors;

TEST_CASE("Table 4-2: the three cases converge like the paper's", "[design][paper]") {
  for (const auto& c : paper_cases()) {
    DesignSpec spec;
    spec.targets = {c.target};
    const auto result = design(Plant(paper_arm(), paper_sensors(), paper_actuators()), spec);
    std::printf("Table 4-2, case %s: iteration, paper, flexarm, |difference|\n", c.name);
    INFO("case " << c.name << ": " << result.message);
    REQUIRE(result.status == Status::converged);
    // the paper's iteration counts: stiff 3, flexible 5, floppy 6
    CHECK(result.iterations.size() == c.table_4_2.size());
    for (std::size_t i = 0; i < result.iterations.size() && i < c.table_4_2.size(); ++i) {
      const complex ours = result.iterations[i].true_poles.back();  // the member with Im > 0
      const double diff = std::abs(ours - c.table_4_2[i]);
      std::printf("  %zu  %10.6f %+10.6fj   %10.6f %+10.6fj   %.1e\n", i, c.table_4_2[i].real(), c.table_4_2[i].imag(),
                  ours.real(), ours.imag(), diff);
      // 5e-4: an independent reimplementation agreed within 4e-4 (6e-6 floppy); the rest is
      // the 1983 arithmetic and its unpublished fit points
      CHECK(diff <= 5e-4);
    }
    // converged means within the paper's 6 decimals of the target
    CHECK(std::abs(result.iterations.back().true_poles.back() - c.target) <= 1e-6);
    CHECK(result.dominant_placed);
  }
}

TEST_CASE("flexible case: after iteration 1 the true damping ratio is 0.52", "[design][paper]") {
  DesignSpec spec;
  spec.targets = {{-1.36, 1.36}};
  const auto result = design(Plant(paper_arm(), paper_sensors(), paper_actuators()), spec);
  REQUIRE(result.iterations.size() > 1);
  const complex p = result.iterations[1].true_poles.back();
  const double zeta = -p.real() / std::abs(p);
  // the paper: "the true damping ratio is .52 rather than the desired .707" (two digits)
  CHECK(std::abs(zeta - 0.52) < 0.005);
}

TEST_CASE("closed-loop real roots of the paper's cases", "[design][paper]") {
  // the flexible case has a real root near -4.67 after control (issue 2), the stiff case one
  // near -147.6 (issue 6): both are independent of the tracked dominant pair
  struct Expect {
    complex target;
    double real_root;
  };
  for (const auto& e : {Expect{{-1.36, 1.36}, -4.67}, Expect{{-0.35, 0.35}, -147.6}}) {
    DesignSpec spec;
    spec.targets = {e.target};
    const auto result = design(Plant(paper_arm(), paper_sensors(), paper_actuators()), spec);
    REQUIRE(result.closed_loop.has_value());
    RootSearchOptions<double> options;
    options.count = 24;
    const auto roots = find_eigenvalues(*result.closed_loop, options);
    REQUIRE(roots.certified);
    double nearest = 1e300;
    for (const auto& r : roots.roots)
      if (r.value.imag() == 0.0) nearest = std::min(nearest, std::abs(r.value.real() - e.real_root));
    // 0.01: the values are quoted to three significant digits
    CHECK(nearest < 0.01 * std::abs(e.real_root));
  }
}

TEST_CASE("design loop reports bad requests instead of crashing", "[design][errors]") {
  DesignSpec spec;
  spec.targets = {{0.35, 0.35}};
  CHECK_THROWS_AS(design(Plant(paper_arm(), paper_sensors(), paper_actuators()), spec), invalid_argument);
  spec.targets = {{-0.35, 0.35}};
  spec.model_order = 4;
  CHECK_THROWS_AS(design(Plant(paper_arm(), paper_sensors(), paper_actuators()), spec), invalid_argument);
  spec.model_order = 2;
  std::vector<Sensor> deflection{{SensorKind::deflection, 2, 0.5, "tip"}, {SensorKind::joint_rate, 1, 0.0, "rate"}};
  CHECK_THROWS_WITH(design(Plant(paper_arm(), deflection, paper_actuators()), spec), Catch::Contains("sensors/0"));
}

TEST_CASE("an unreachable specification is reported as a status", "[design][errors]") {
  // 0.707 damping at the floppy case's frequency cannot be reached by joint PD feedback
  // (sec. 4.3.1): the loop must end with a status other than converged, or flag that it placed
  // a pair other than the dominant one (sec. 4.3.3) — never crash or claim success silently
  DesignSpec spec;
  spec.targets = {{-2.12, 2.12}};
  spec.max_iterations = 12;
  const auto result = design(Plant(paper_arm(), paper_sensors(), paper_actuators()), spec);
  INFO(result.message);
  const bool honest = result.status != Status::converged || !result.dominant_placed || !result.warnings.empty();
  CHECK(honest);
}
