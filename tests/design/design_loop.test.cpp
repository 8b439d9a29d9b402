// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flexarm/design/design_loop.hpp"
#include "support/fe_model.hpp"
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
      // per case, from what is reached (largest difference over the iterations, with a margin
      // of about 25 %): stiff 1.6e-5, flexible 4.2e-4, floppy 7.6e-6; an independent
      // reimplementation agreed as closely. The rest is the 1983 arithmetic and its unpublished
      // fit points (the paper prints 6 decimals, so 5e-7 is the floor).
      const double bound = std::string(c.name) == "flexible" ? 5e-4 : std::string(c.name) == "stiff" ? 2e-5 : 1e-5;
      CHECK(diff <= bound);
    }
    CHECK(result.specification_met());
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

TEST_CASE("closed-loop real roots of the paper's cases agree with the finite-element model", "[design][paper]") {
  // the flexible case has a real root near -4.67 after control (issue 2), the stiff case one
  // near -147.6 (issue 6). Checked against the Hermite FE model of the tests at the final gains
  // (it shares nothing with the transfer matrices): its error falls like h^4, so the FE value
  // with 40 elements per beam is within |fe(20) - fe(40)| of the exact root (Richardson: about
  // a fifteenth of that), and that difference must itself be small.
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
    const auto nearest_real = [&](const std::vector<complex>& values) {
      double best = values.front().real();
      for (const auto& v : values)
        if (std::abs(v.imag()) <= 1e-9 * std::abs(v) && std::abs(v.real() - e.real_root) < std::abs(best - e.real_root)) best = v.real();
      return best;
    };
    std::vector<complex> exact;
    for (const auto& r : roots.roots) exact.push_back(r.value);
    const double ours = nearest_real(exact);
    const double fe20 = nearest_real(flexarm_test::fe_eigenvalues(flexarm_test::assemble_fe(*result.closed_loop, 20)));
    const double fe40 = nearest_real(flexarm_test::fe_eigenvalues(flexarm_test::assemble_fe(*result.closed_loop, 40)));
    INFO("exact " << ours << ", FE 20 " << fe20 << ", FE 40 " << fe40);
    CHECK(std::abs(fe20 - fe40) <= 1e-4 * std::abs(fe40));
    CHECK(std::abs(ours - fe40) <= std::abs(fe20 - fe40) + 1e-12 * std::abs(fe40));
    // and the value quoted in the issues, to its three digits
    CHECK(std::abs(ours - e.real_root) <= 0.005 * std::abs(e.real_root));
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
  // one measurement for two model states: static output feedback cannot place both poles
  const std::vector<Sensor> angle_only{{SensorKind::joint_angle, 1, 0.0, "angle"}};
  CHECK_THROWS_WITH(design(Plant(paper_arm(), angle_only, paper_actuators()), spec), Catch::Contains("design/model_order"));
}

TEST_CASE("an unreachable specification is reported, and agrees with the exact solution", "[design][errors]") {
  // 0.707 damping at |s| = 3 on the paper's arm: whether joint PD feedback can do it (sec. 4.3.1)
  // is decided independently by the exact gains (design/exact_joint_gains.hpp) and their
  // certified closed loop; the loop's verdict must be the same, and a failure must name the
  // condition that fails
  DesignSpec spec;
  spec.targets = {{-2.12, 2.12}};
  spec.max_iterations = 12;
  const auto result = design(Plant(paper_arm(), paper_sensors(), paper_actuators()), spec);
  INFO(result.message);
  REQUIRE(result.exact.has_value());
  CHECK(result.specification_met() == result.exact->verdict.specification_met);
  if (!result.specification_met()) {
    REQUIRE_FALSE(result.verdict.failures.empty());
    for (const auto& f : result.verdict.failures) INFO(f);
    CHECK((!result.verdict.targets_met || !result.verdict.stable || !result.verdict.targets_dominant || !result.verdict.certified));
  }
}
