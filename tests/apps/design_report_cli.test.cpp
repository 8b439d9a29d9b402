// SPDX-License-Identifier: MIT
// `flexarm_design design` writes the closed loop's mode shapes and a reference step's summary
// (design/design_summary.hpp) after the report's other keys, run as a user would
// (FLEXARM_DESIGN_EXE): the keys are there, and their values are checked against what the report
// itself says (the gains, the checked modes) and against closed forms.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

// a namespace of its own for the unity group (tests/CMakeLists.txt): no name of this file
// meets a name of another file of the group
namespace design_report_cli_test {

namespace fs = std::filesystem;

namespace {

const std::string kExe = FLEXARM_DESIGN_EXE;
const fs::path kSource = FLEXARM_SOURCE_DIR;

nlohmann::json design_report(const std::string& spec, int expected_status) {
  INFO("FLEXARM_DESIGN_EXE = '" << kExe << "' (empty: the flexarm_design target was not configured)");
  REQUIRE_FALSE(kExe.empty());
  REQUIRE(fs::is_regular_file(kExe));
  const auto r = flexarm_test::run_cli(kExe, "design -q " + flexarm_test::shell_quote((kSource / "examples/specs" / spec).string()));
  INFO(r.err);
  REQUIRE(r.status == expected_status);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("design report of case 2: mode shapes and the step summary of the joint angle's reference", "[apps][cli][summary]") {
  const auto j = design_report("case2_flexible.json", 0);
  // the new keys come after every other key
  REQUIRE(j.contains("mode_shapes"));
  REQUIRE(j.contains("step_response"));
  // one shape per checked mode with Im >= 0, each at its higher_modes entry
  const auto& modes = j.at("higher_modes");
  std::size_t upper = 0;
  for (const auto& m : modes) upper += m.at("im").get<double>() >= 0 ? 1 : 0;
  REQUIRE(j.at("mode_shapes").size() == upper);
  for (const auto& shape : j.at("mode_shapes")) {
    const auto& m = modes.at(shape.at("mode_index").get<std::size_t>());
    CHECK(shape.at("eigenvalue").at(0) == m.at("re"));
    CHECK(shape.at("eigenvalue").at(1) == m.at("im"));
    const auto& w = shape.at("samples").at("w");
    REQUIRE(w.size() == 42);  // 21 samples on each of the two beams
    // clamped at z = 0: w vanishes there (1e-10 of the normalised |w| <= 1)
    CHECK(std::hypot(w.at(0).at(0).get<double>(), w.at(0).at(1).get<double>()) <= 1e-10);
  }
  const auto& s = j.at("step_response");
  REQUIRE(s.at("available") == true);
  CHECK(s.at("certified") == true);
  REQUIRE(s.at("steps").size() == 1);
  const auto& step = s.at("steps").at(0);
  CHECK(step.at("sensor") == "joint_angle at element 1");
  // the torque step is the report's own total kp; theta settles at kp / (k + kp), k = 1e-6 the
  // spec's joint spring (1e-10 relative: the static value is exact up to rounding)
  const double kp = j.at("gains").at("position_gain").get<double>(), k = 1e-6;
  CHECK(std::abs(step.at("inputs").at(0).get<double>() - kp) <= 1e-14 * kp);
  const auto& c = step.at("commanded");
  CHECK(std::abs(c.at("final_value").get<double>() - kp / (k + kp)) <= 1e-10);
  // sane values: a few per cent of overshoot at damping 0.707, rise before settling before the
  // horizon, the peak after the rise
  const double horizon = s.at("horizon").get<double>();
  CHECK(c.at("overshoot").get<double>() > 0.0);
  CHECK(c.at("overshoot").get<double>() < 0.05);
  CHECK(c.at("settled") == true);
  CHECK(c.at("rise_time").get<double>() < c.at("settling_time").get<double>());
  CHECK(c.at("settling_time").get<double>() < horizon);
  CHECK(c.at("peak_time").get<double>() > c.at("rise_time").get<double>());
  CHECK(std::abs(step.at("tip_deflection").at("final_value").get<double>() + 0.5 * kp / (k + kp)) <= 1e-10);
  CHECK(std::abs(step.at("root_moment").at("peak").get<double>()) > 0.0);
  REQUIRE(step.at("actuators").size() == 1);
  CHECK(step.at("actuators").at(0).at("actuator") == "joint_torque at element 1");
  // the motor torque starts at 0, not at kp (the links take no moment at t = 0+): its peak is later
  CHECK(std::abs(step.at("actuators").at(0).at("peak").get<double>()) > 0.0);
  CHECK(step.at("actuators").at(0).at("peak_time").get<double>() > 0.0);
  for (const char* key : {"commanded", "tip_deflection", "root_moment"})
    CHECK(step.at(key).at("error_estimate").get<double>() >= 0.0);
}

TEST_CASE("design report: no step numbers for an observer or an unstable closed loop, with the reason", "[apps][cli][summary]") {
  const auto observer = design_report("observer_joint_angle.json", 0);
  CHECK(observer.at("step_response").at("available") == false);
  CHECK(observer.at("step_response").at("reason").get<std::string>().find("dynamic compensator") != std::string::npos);
  CHECK_FALSE(observer.at("step_response").contains("steps"));
  const auto unstable = design_report("tip_deflection_link.json", 1);  // the verdict: not stable
  CHECK(unstable.at("verdict").at("stable") == false);
  CHECK(unstable.at("step_response").at("available") == false);
  CHECK(unstable.at("step_response").at("reason").get<std::string>().find("not stable") != std::string::npos);
  CHECK_FALSE(unstable.at("step_response").contains("steps"));
}

}  // namespace design_report_cli_test
