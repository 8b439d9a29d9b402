// SPDX-License-Identifier: MIT
// `flexarm_design response` and `flexarm_design simulate`, run as a user would
// (FLEXARM_DESIGN_EXE) on examples/specs/case2_response.json (Table 4-1's case 2 with a
// "response" and a "simulate" object), checked against what the test computes itself: the exact
// G(j omega) of the same closed loop, the static value 1/(k + kp), the initial slope 1/kv, the
// early-time law of two Euler-Bernoulli beams meeting at the joint, and CSV against JSON.
#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flexarm/io/spec.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "support/cli_runner.hpp"

// a namespace of its own for the unity group (tests/CMakeLists.txt): no name of this file
// meets a name of another file of the group
namespace response_cli_test {

namespace fs = std::filesystem;
using flexarm::complex;

namespace {

const std::string kExe = FLEXARM_DESIGN_EXE;
const fs::path kSource = FLEXARM_SOURCE_DIR;
const fs::path kCase2 = kSource / "examples/specs/case2_response.json";

std::string slurp(const fs::path& path) { return flexarm_test::read_text(path); }
using flexarm_test::shell_quote;
using Outcome = flexarm_test::CliRun;

/// Runs flexarm_design with `args` (already quoted).
Outcome run_cli(const std::string& args) { return flexarm_test::run_cli(kExe, args); }

void require_binary() {
  INFO("FLEXARM_DESIGN_EXE = '" << kExe << "' (empty: the flexarm_design target was not configured)");
  REQUIRE_FALSE(kExe.empty());
  REQUIRE(fs::is_regular_file(kExe));
}

/// The rows of a CSV text (header first), each split at commas; an empty field stays "".
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream l(line);
    while (std::getline(l, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.push_back("");
    rows.push_back(fields);
  }
  return rows;
}

/// A JSON number as the CSV writes it back: exactly the same double, or "" for null.
bool same_number(const std::string& csv, const nlohmann::json& j) {
  if (j.is_null()) return csv.empty();
  return !csv.empty() && std::strtod(csv.c_str(), nullptr) == j.get<double>();
}

/// The designed closed loop of case 2 rebuilt from the spec and the gains the CLI reports.
flexarm::Plant closed_loop(const nlohmann::json& report) {
  const flexarm::ArmSpec spec = flexarm::load_spec(kCase2.string());
  const double kp = report.at("design").at("position_gain").get<double>();
  const double kv = report.at("design").at("velocity_gain").get<double>();
  return spec.plant.with_joint_gains(1, kp, kv);
}

}  // namespace

TEST_CASE("response CLI: the designed case-2 loop's G(j omega) is the exact transfer function at the same omega",
          "[apps][cli][response]") {
  require_binary();
  const Outcome r = run_cli("response -q " + shell_quote(kCase2.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("command") == "response");
  CHECK(j.at("loop") == "designed");
  CHECK(j.at("design").at("specification_met") == true);
  CHECK(j.at("sensors") == nlohmann::json::array({"joint_angle at element 1", "joint_rate at element 1"}));
  const auto& w = j.at("frequencies");
  REQUIRE(w.size() == 101);
  CHECK(w.front().get<double>() == 0.01);
  CHECK(w.back().get<double>() == 1000.0);
  CHECK(j.at("singular_frequencies").empty());  // a damped loop has no eigenvalue on the axis
  REQUIRE(j.at("model").at("certificate").at("certified") == true);
  REQUIRE(j.at("responses").size() == 2);

  const flexarm::Plant plant = closed_loop(j);
  // the designed gains reproduce the targets' closed loop; its static compliance is 1/(k + kp)
  const double kp = j.at("design").at("position_gain").get<double>();
  const auto& angle = j.at("responses").at(0);
  const auto& rate = j.at("responses").at(1);
  Eigen::VectorXcd lambdas(static_cast<Eigen::Index>(j.at("model").at("eigenvalues").size()));
  for (std::size_t e = 0; e < j.at("model").at("eigenvalues").size(); ++e) {
    const auto& l = j.at("model").at("eigenvalues").at(e);
    lambdas(static_cast<Eigen::Index>(e)) = complex(l.at(0).get<double>(), l.at(1).get<double>());
  }
  const auto model = flexarm::build_modal_model(plant, lambdas, flexarm::FitOptions{});
  double worst_exact = 0, worst_model = 0, worst_identity = 0, worst_difference = 0;
  for (std::size_t f = 0; f < w.size(); ++f) {
    const complex s(0, w.at(f).get<double>());
    const auto g = flexarm::transfer_function(plant, s);
    const complex ga(angle.at("exact").at("re").at(f).get<double>(), angle.at("exact").at("im").at(f).get<double>());
    const complex gr(rate.at("exact").at("re").at(f).get<double>(), rate.at("exact").at("im").at(f).get<double>());
    const complex na(angle.at("model").at("re").at(f).get<double>(), angle.at("model").at("im").at(f).get<double>());
    worst_exact = std::max({worst_exact, std::abs(ga - g(0, 0)) / std::abs(g(0, 0)), std::abs(gr - g(1, 0)) / std::abs(g(1, 0))});
    worst_model = std::max(worst_model, std::abs(na - model.transfer_function(s)(0, 0)) / std::abs(na));
    // two sensors of one joint: the rate is s times the angle, G_rate = j omega G_angle
    worst_identity = std::max(worst_identity, std::abs(gr - s * ga) / std::abs(gr));
    worst_difference = std::max(worst_difference, std::abs(angle.at("relative_difference").at(f).get<double>() -
                                                           std::abs(na - ga) / std::abs(ga)));
  }
  // The CLI and this test evaluate the same banded solve at the same omega and gains (JSON
  // numbers are the shortest decimals that read back exactly), compiled separately (another
  // translation unit, its own extern templates and vectorisation): a few ulps per entry, far
  // below 1e-12. The modal model is a least-squares fit of B over 8 sample points: its rounding
  // is the fit's conditioning times eps, 1e-10 leaves room for that.
  CHECK(worst_exact <= 1e-12);
  CHECK(worst_model <= 1e-10);
  CHECK(worst_identity <= 1e-12);
  CHECK(worst_difference <= 1e-12);
  // at omega = 0.01 (100 x below the dominant pair's 1.92) G is the static compliance 1/(k + kp)
  // to O(omega kv / (k + kp)) = 1e-2 relative
  const double g0 = angle.at("exact").at("re").at(0).get<double>();
  CHECK(std::abs(g0 * (1e-6 + kp) - 1) <= 2e-2);
  INFO("max relative difference " << j.at("max_relative_difference"));
  WARN("response CLI: exact G vs transfer_function " << worst_exact << ", modal G vs build_modal_model " << worst_model
                                                     << ", G_rate - j omega G_angle " << worst_identity);
}

TEST_CASE("response CLI: --csv has the JSON's numbers, one row per frequency, the grid from the command line",
          "[apps][cli][response]") {
  require_binary();
  const std::string spec = shell_quote(kCase2.string());
  const Outcome js = run_cli("response -q --points 9 --loop spec " + spec);
  const Outcome cs = run_cli("response -q --points 9 --loop spec --csv " + spec);
  INFO(js.err << cs.err);
  REQUIRE(js.status == 0);
  REQUIRE(cs.status == 0);
  const auto j = nlohmann::json::parse(js.out);
  CHECK(j.at("loop") == "spec");
  CHECK_FALSE(j.contains("design"));
  const auto rows = csv_rows(cs.out);
  REQUIRE(rows.size() == 10);  // header + 9 frequencies
  REQUIRE(rows[0].size() == 11);
  CHECK(rows[0][0] == "omega");
  CHECK(rows[0][1] == "exact_re_0_0");
  CHECK(rows[0][10] == "relative_difference_1_0");
  for (std::size_t f = 0; f < 9; ++f) {
    const auto& row = rows[f + 1];
    REQUIRE(row.size() == 11);
    CHECK(same_number(row[0], j.at("frequencies").at(f)));
    for (std::size_t e = 0; e < 2; ++e) {
      const auto& x = j.at("responses").at(e);
      CHECK(same_number(row[1 + 5 * e], x.at("exact").at("re").at(f)));
      CHECK(same_number(row[2 + 5 * e], x.at("exact").at("im").at(f)));
      CHECK(same_number(row[3 + 5 * e], x.at("model").at("re").at(f)));
      CHECK(same_number(row[4 + 5 * e], x.at("model").at("im").at(f)));
      CHECK(same_number(row[5 + 5 * e], x.at("relative_difference").at(f)));
    }
  }
  // the spec's own plant (joint spring 1e-6, no damping): the modal model of its first pair
  // (the nearly rigid rotation at 0.0049 rad/s) is its G at 0.01 rad/s within 1e-4 (the omitted
  // modes' static share, measured 5.5e-6)
  CHECK(j.at("responses").at(0).at("relative_difference").at(0).get<double>() <= 1e-4);

  const Outcome grid = run_cli("response -q --start 0.1 --stop 10 --points 3 " +
                               shell_quote((kSource / "examples/specs/case2_flexible.json").string()));
  INFO(grid.err);
  REQUIRE(grid.status == 0);
  const auto g = nlohmann::json::parse(grid.out);
  REQUIRE(g.at("frequencies").size() == 3);
  CHECK(g.at("frequencies").at(0).get<double>() == 0.1);
  CHECK(std::abs(g.at("frequencies").at(1).get<double>() - 1.0) <= 4e-16);  // 0.1 * 100^(1/2), rounded
  CHECK(g.at("frequencies").at(2).get<double>() == 10.0);
}

TEST_CASE("simulate CLI: a torque step at the joint of the designed case-2 loop settles at 1/(k + kp)",
          "[apps][cli][simulate]") {
  require_binary();
  const Outcome r = run_cli("simulate -q " + shell_quote(kCase2.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("command") == "simulate");
  CHECK(j.at("certified") == true);
  CHECK(j.at("status") == "converged");
  CHECK(j.at("poles_used").get<int>() >= 40);
  CHECK(j.at("poles").size() == j.at("poles_used").get<std::size_t>());
  CHECK(j.at("input").at("kind") == "step");
  const auto& outputs = j.at("outputs");
  REQUIRE(outputs.size() == 4);  // the spec's angle and rate, then the tip and the root moment
  CHECK(outputs.at(2).at("name") == "tip deflection");
  CHECK(outputs.at(3).at("name") == "root moment");
  const auto& t = j.at("times");
  REQUIRE(t.size() == 401);
  CHECK(t.back().get<double>() == 20.0);

  const double k = 1e-6, kp = j.at("design").at("position_gain").get<double>();
  const double theta = outputs.at(0).at("values").back().get<double>();
  const double tip = outputs.at(2).at("values").back().get<double>();
  // Statically the outer beam (free end) carries no moment: the joint spring k + kp balances the
  // unit torque, theta = 1/(k + kp), the outer beam turns rigidly, and the tip moves by
  // -0.5 theta (psi = -dw/dz, types.hpp). The expansion's static value is exact; at t = 20 the
  // dominant pair (decay 1.36) is gone, but the fourth closed-loop pair (61.7 rad/s, damping
  // ratio 1.1e-4, decay 0.0067) still rings; its share of the angle is ~3e-6 relative and of the
  // tip ~1.4e-5 (measured): 1e-5 and 5e-5 leave room for it.
  CHECK(std::abs(theta * (k + kp) - 1) <= 1e-5);
  CHECK(std::abs(-2 * tip * (k + kp) - 1) <= 5e-5);
  // the angle starts from 0: the expansion's value at t = 0 is -e_0, the ringing the error
  // estimate names (docs/time_response.md), small against the static value
  const double theta0 = outputs.at(0).at("values").at(0).get<double>();
  CHECK(std::abs(theta0) <= outputs.at(0).at("error_estimate").get<double>() * (1 + 1e-12));
  CHECK(std::abs(theta0) <= 1e-4);
  // the step summary: about the exact static values (G(0) from the expansion, e_0 - sum c / lambda:
  // the contour's rounding, 1e-9 allowed), its peak the largest sample or beyond it by the
  // parabola's refinement (at most the step's |y'| dt = 1/kv x 0.05 for the angle)
  const auto& sa = outputs.at(0).at("step_summary");
  CHECK(std::abs(sa.at("final_value").get<double>() * (k + kp) - 1) <= 1e-9);
  CHECK(std::abs(-2 * outputs.at(2).at("step_summary").at("final_value").get<double>() * (k + kp) - 1) <= 1e-9);
  CHECK(std::abs(outputs.at(3).at("step_summary").at("final_value").get<double>()) <= 1e-9);  // no static root moment
  CHECK(outputs.at(3).at("step_summary").at("overshoot").is_null());  // the moment returns to 0: no move
  double largest = 0;
  for (const auto& v : outputs.at(0).at("values")) largest = std::max(largest, std::abs(v.get<double>()));
  const double peak = sa.at("peak").get<double>();
  CHECK(peak >= largest);
  CHECK(peak <= largest + 0.05 / j.at("design").at("velocity_gain").get<double>());
  CHECK(sa.at("overshoot").get<double>() >= 0);
  CHECK(sa.at("rise_time").get<double>() > 0);
  CHECK(sa.at("settled") == true);
  CHECK(sa.at("settling_time").get<double>() < 20);
  WARN("case-2 designed loop, unit torque step at the joint: angle overshoot " << sa.at("overshoot") << ", rise time "
                                                                              << sa.at("rise_time") << ", settling time "
                                                                              << sa.at("settling_time") << ", peak " << peak);
}

TEST_CASE("simulate CLI: the joint angle starts with the slope 1/kv and the two-beam early-time law",
          "[apps][cli][simulate]") {
  require_binary();
  const std::string spec = shell_quote(kCase2.string());
  // the first millisecond, with 40 and with 80 poles
  const Outcome r40 = run_cli("simulate -q --horizon 0.001 --points 2 --poles 40 " + spec);
  const Outcome r80 = run_cli("simulate -q --horizon 0.001 --points 2 --poles 80 " + spec);
  INFO(r40.err << r80.err);
  REQUIRE(r40.status == 0);
  REQUIRE(r80.status == 0);
  const auto j40 = nlohmann::json::parse(r40.out), j80 = nlohmann::json::parse(r80.out);
  const double kv = j80.at("design").at("velocity_gain").get<double>();
  // At high frequency the joint's damper kv s dominates the beams' impedance (~ sqrt(s)): a torque
  // step first turns the joint at the rate 1/kv (the joint rate jumps to 1/kv at t = 0+). The
  // expansion's rate at t = 0 is e_0, which misses the omitted modes' share of that jump; it
  // falls like N^-2 (measured 1.7e-3 at 40 poles, 4.4e-4 at 80): within 1e-3 at 80 poles, and
  // smaller than at 40.
  const double rate40 = j40.at("outputs").at(1).at("values").at(0).get<double>();
  const double rate80 = j80.at("outputs").at(1).at("values").at(0).get<double>();
  CHECK(std::abs(rate80 * kv - 1) <= 1e-3);
  CHECK(std::abs(rate80 * kv - 1) < std::abs(rate40 * kv - 1) / 2);
  // The angle itself at t = 1e-3: G(s) = 1/(kv s + k + kp + Z(s)) with Z(s) = sqrt(s) / c the
  // end-moment impedance of the two beams meeting at the joint, semi-infinite while no wave has
  // come back from the ends (t << L^2 sqrt(mu / EI) = 0.25): each end turns by sqrt(2) M / sqrt(s)
  // for EI = mu = 1, so c = 2 sqrt(2). Then G = 1/(kv s) - Z/(kv s)^2 + Z^2/(kv s)^3 - ..., and the
  // step response theta = t/kv - (4 / (3 sqrt(pi))) t^{3/2} / (c kv^2) + t^2 / (2 c^2 kv^3) - ...
  // The two-term law must hold to the size of the third term (5.4e-5 at t = 1e-3, twice that
  // allowed) plus the expansion's error estimate; the second term (7.6e-4) is far above that, so
  // a wrong c or a wrong sign fails.
  const double pi = 3.14159265358979323846, c = 2 * std::sqrt(2.0), t = 1e-3;
  const double theta = j80.at("outputs").at(0).at("values").at(1).get<double>();
  const double two_terms = t / kv - 4 / (3 * std::sqrt(pi)) * std::pow(t, 1.5) / (c * kv * kv);
  const double third = t * t / (2 * c * c * kv * kv * kv);
  const double estimate = j80.at("outputs").at(0).at("error_estimate").get<double>();
  INFO("theta(1e-3) = " << theta << ", two-term law " << two_terms << ", third term " << third << ", estimate " << estimate);
  CHECK(std::abs(theta - two_terms) <= 2 * third + estimate);
  CHECK(std::abs(theta - t / kv) > 4 * third);  // the second term is really there
}

TEST_CASE("simulate CLI: --csv has the JSON's numbers, one row per time", "[apps][cli][simulate]") {
  require_binary();
  const std::string spec = shell_quote(kCase2.string());
  const Outcome js = run_cli("simulate -q --loop spec --horizon 2 --points 11 " + spec);
  const Outcome cs = run_cli("simulate -q --loop spec --horizon 2 --points 11 --csv " + spec);
  INFO(js.err << cs.err);
  REQUIRE(js.status == 0);
  REQUIRE(cs.status == 0);
  const auto j = nlohmann::json::parse(js.out);
  CHECK(j.at("loop") == "spec");
  const auto rows = csv_rows(cs.out);
  REQUIRE(rows.size() == 12);
  CHECK(rows[0] == std::vector<std::string>{"t", "y0", "y1", "y2", "y3"});
  for (std::size_t k = 0; k < 11; ++k) {
    REQUIRE(rows[k + 1].size() == 5);
    CHECK(same_number(rows[k + 1][0], j.at("times").at(k)));
    for (std::size_t i = 0; i < 4; ++i) CHECK(same_number(rows[k + 1][i + 1], j.at("outputs").at(i).at("values").at(k)));
  }
}

TEST_CASE("response and simulate CLI: bad input exits 2 with one line naming the field", "[apps][cli][response][simulate]") {
  require_binary();
  const std::string case2 = shell_quote(kCase2.string());
  const std::string plain = shell_quote((kSource / "examples/specs/case2_flexible.json").string());
  const std::string bad = (kSource / "tests/data/bad").string() + "/";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"simulate " + plain, "/simulate: missing field"},
      {"response " + plain, "/response/frequencies: missing field"},
      {"response " + plain + " --start 1", "--stop: needed"},
      {"response " + case2 + " --points 1", "--points: must be at least 2"},
      {"response " + case2 + " --spacing cubic", "--spacing: expected log or linear, got 'cubic'"},
      {"response " + case2 + " --loop closed", "--loop: expected spec or designed, got 'closed'"},
      {"response " + case2 + " --model-order 0", "--model-order: must be at least 1"},
      {"simulate " + case2 + " --horizon -1", "--horizon: must be positive"},
      {"simulate " + case2 + " --points 0", "--points: must be at least 2"},
      {"simulate " + case2 + " --remainder-order 9", "--remainder-order: must be at most 8"},
      {"simulate " + shell_quote(bad + "simulate_negative_horizon.json"), "/simulate/horizon: must be positive"},
      {"simulate " + shell_quote(bad + "simulate_zero_points.json"), "/simulate/points: must be at least 2"},
      {"simulate " + shell_quote(bad + "simulate_unknown_output.json"), "/simulate/outputs/0/type: unknown sensor type \"tip_deflection\""},
      {"response " + shell_quote(bad + "response_zero_points.json"), "/response/frequencies/points: must be at least 2"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const Outcome r = run_cli(c.args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("flexarm_design: error: " + c.message, 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  for (const std::string help : {"response --help", "simulate -h"}) {
    const Outcome r = run_cli(help);
    CHECK(r.status == 0);
    CHECK(r.out.rfind("usage: flexarm_design " + help.substr(0, help.find(' ')), 0) == 0);
  }
}

TEST_CASE("response and simulate CLI: a designed loop that does not meet its specification exits 1, report written",
          "[apps][cli][response][simulate]") {
  require_binary();
  // tip_deflection_link converges on its targets but fails the verdict (its design exits 1 too)
  const fs::path source = kSource / "examples/specs/tip_deflection_link.json";
  const Outcome r = run_cli("response -q --loop designed --start 0.1 --stop 10 --points 3 " + shell_quote(source.string()));
  INFO(r.err);
  CHECK(r.status == 1);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("design").at("specification_met") == false);
  CHECK(j.at("responses").at(0).at("exact").at("re").size() == 3);

  const fs::path spec = fs::temp_directory_path() / ("flexarm_response_cli_" + std::to_string(::getpid()) + "_unmet.json");
  auto doc = nlohmann::json::parse(slurp(source));
  doc["simulate"] = {{"input", {{"kind", "smooth_step"}, {"duration", 1.0}}}, {"horizon", 2.0}, {"points", 5}, {"loop", "designed"}};
  std::ofstream(spec) << doc.dump();
  const Outcome s = run_cli("simulate -q " + shell_quote(spec.string()));
  fs::remove(spec);
  INFO(s.err);
  CHECK(s.status == 1);
  const auto k = nlohmann::json::parse(s.out);
  CHECK(k.at("certified") == true);  // the poles are fine: the exit status is the design's verdict
  CHECK(k.at("design").at("specification_met") == false);
  CHECK(k.at("outputs").at(0).at("values").size() == 5);
}

TEST_CASE("simulate CLI: extra outputs leave the spec's outputs unchanged, output feedback included (two motors)",
          "[apps][cli][simulate]") {
  require_binary();
  // two_link_two_motors: the design's 2 x 4 gain matrix has entries that do not fold into a joint
  // (one motor fed the other joint's angle), kept as output feedback on the spec's four sensors;
  // the plant with an extra tip sensor must keep that feedback on them (a zero column for the
  // tip), so the four outputs are the same with and without it. The same closed loop, but its
  // bordered system has one more measurement point, so the root search and the contours run on a
  // different (equivalent) matrix: the poles agree to the search's convergence, 1e-10 of the
  // response's size allowed (measured: identical bits). Dropping the feedback would change the
  // loop's poles at O(1).
  const fs::path source = kSource / "examples/specs/two_link_two_motors.json";
  auto doc = nlohmann::json::parse(slurp(source));
  doc["simulate"] = {{"input", {{"kind", "smooth_step"}, {"actuator", 1}, {"duration", 2.0}}},
                     {"horizon", 5.0}, {"points", 6}, {"poles", 30}, {"loop", "designed"}};
  const fs::path plain = fs::temp_directory_path() / ("flexarm_response_cli_" + std::to_string(::getpid()) + "_a.json");
  const fs::path extra = fs::temp_directory_path() / ("flexarm_response_cli_" + std::to_string(::getpid()) + "_b.json");
  std::ofstream(plain) << doc.dump();
  doc["simulate"]["outputs"] = {{{"type", "deflection"}, {"element", 4}, {"name", "tip"}}};
  std::ofstream(extra) << doc.dump();
  const Outcome a = run_cli("simulate -q " + shell_quote(plain.string()));
  const Outcome b = run_cli("simulate -q " + shell_quote(extra.string()));
  fs::remove(plain);
  fs::remove(extra);
  INFO(a.err << b.err);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  REQUIRE(ja.at("design").at("K").size() == 2);
  REQUIRE(ja.at("outputs").size() == 4);
  REQUIRE(jb.at("outputs").size() == 5);
  CHECK(jb.at("outputs").at(4).at("name") == "tip");
  REQUIRE(ja.at("poles").size() == jb.at("poles").size());
  for (std::size_t r = 0; r < ja.at("poles").size(); ++r) {
    const complex pa(ja.at("poles").at(r).at(0).get<double>(), ja.at("poles").at(r).at(1).get<double>());
    const complex pb(jb.at("poles").at(r).at(0).get<double>(), jb.at("poles").at(r).at(1).get<double>());
    CHECK(std::abs(pa - pb) <= 1e-10 * std::max(1.0, std::abs(pa)));
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& va = ja.at("outputs").at(i).at("values");
    const auto& vb = jb.at("outputs").at(i).at("values");
    double size = 0, difference = 0;
    for (std::size_t k = 0; k < va.size(); ++k) {
      size = std::max(size, std::abs(va.at(k).get<double>()));
      difference = std::max(difference, std::abs(va.at(k).get<double>() - vb.at(k).get<double>()));
    }
    CHECK(size > 0);
    CHECK(difference <= 1e-10 * size);
  }
  // the elbow's move reaches the tip: it moves
  double tip = 0;
  for (const auto& v : jb.at("outputs").at(4).at("values")) tip = std::max(tip, std::abs(v.get<double>()));
  CHECK(tip > 0.1);
}

TEST_CASE("output to a device or a FIFO (-o) writes into it instead of renaming a file over it", "[apps][cli]") {
  require_binary();
  // `-o /dev/null` is a common idiom; the atomic temporary-and-rename used for files would
  // replace the device itself with a regular file (as root). A FIFO in a scratch directory
  // stands for the device here: a reader (killed after 20 s if nothing opens the FIFO) copies
  // what the CLI writes, and the FIFO must still be a FIFO afterwards.
  const fs::path dir = fs::temp_directory_path() / ("flexarm_response_cli_fifo_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path fifo = dir / "pipe", copy = dir / "copy.json";
  REQUIRE(std::system(("mkfifo " + shell_quote(fifo.string())).c_str()) == 0);
  const std::string cmd = "(timeout 20 cat " + shell_quote(fifo.string()) + " > " + shell_quote(copy.string()) + " &) ; " +
                          shell_quote(kExe) + " analyze -q -n 2 -m 0 " +
                          shell_quote((kSource / "examples/specs/case2_flexible.json").string()) + " -o " +
                          shell_quote(fifo.string()) + "; status=$?; sleep 0.5; exit $status";
  const int rc = std::system(cmd.c_str());
  CHECK((WIFEXITED(rc) ? WEXITSTATUS(rc) : -1) == 0);
  CHECK(fs::is_fifo(fs::symlink_status(fifo)));
  const auto j = nlohmann::json::parse(slurp(copy));
  CHECK(j.at("command") == "analyze");
  CHECK(j.at("eigenvalues").size() == 2);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST_CASE("response CLI: the undamped spec loop: G(0) = 1/k, a frequency on an eigenvalue is reported, not a number",
          "[apps][cli][response]") {
  require_binary();
  // case 2 as written (joint spring k = 1e-6, no gains, no damping): the joint angle's static
  // compliance is exactly 1/k (the free outer beam carries no moment, the spring takes the
  // torque), and its first eigenvalue is the nearly rigid rotation at 0.004898975216460417i
  // (analyze's value), on the imaginary axis: there G is infinite
  auto doc = nlohmann::json::parse(slurp(kSource / "examples/specs/case2_flexible.json"));
  doc["response"] = {{"frequencies", {0.0, 0.004898975216460417, 1.0}}};
  const fs::path spec = fs::temp_directory_path() / ("flexarm_response_cli_" + std::to_string(::getpid()) + "_undamped.json");
  std::ofstream(spec) << doc.dump();
  const Outcome r = run_cli("response -q " + shell_quote(spec.string()));
  fs::remove(spec);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& angle = j.at("responses").at(0);
  // the banded solve at s = 0 of a chain whose stiffnesses span 1e-6 .. 1 (EI / L = 2): its
  // rounding is at most the stiffness ratio times eps, 2e6 x 2.2e-16 = 4.4e-10 (measured 2e-16);
  // 1e-9 allows that
  CHECK(std::abs(angle.at("exact").at("re").at(0).get<double>() * 1e-6 - 1) <= 1e-9);
  CHECK(angle.at("exact").at("im").at(0).get<double>() == 0.0);
  REQUIRE(j.at("singular_frequencies").size() == 1);
  CHECK(j.at("singular_frequencies").at(0).get<double>() == 0.004898975216460417);
  CHECK(angle.at("exact").at("re").at(1).is_null());
  CHECK(angle.at("relative_difference").at(1).is_null());
  CHECK(angle.at("exact").at("re").at(2).is_number());
}

}  // namespace response_cli_test
