// SPDX-License-Identifier: MIT
// `flexarm_design robustness` on the shipped case-2 robustness spec, run as a user would
// (FLEXARM_DESIGN_EXE), its numbers checked against single `flexarm_design analyze` runs at the
// same payloads; and the "robustness" object's schema errors, each naming its JSON pointer.
#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "flexarm/io/robustness.hpp"

// a namespace of its own for the unity group (tests/CMakeLists.txt): no name of this file
// meets a name of another file of the group
namespace robustness_cli_test {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

const std::string kRobustnessExe = FLEXARM_DESIGN_EXE;
const fs::path kRobustnessSpec = fs::path(FLEXARM_SOURCE_DIR) / "examples/specs/case2_robustness.json";

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct CliRun {
  int status = -1;
  std::string err;
};

CliRun run_cli(const std::string& args, const fs::path& scratch) {
  const fs::path err = scratch / "stderr.txt";
  const std::string cmd = "'" + kRobustnessExe + "' " + args + " 2>'" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(err)};
}

fs::path scratch_dir() {
  const fs::path p = fs::temp_directory_path() / ("flexarm_robustness_test_" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p;
}

std::string with_robustness(const std::string& robustness) {
  nlohmann::json j = nlohmann::json::parse(slurp(kRobustnessSpec));
  j["robustness"] = nlohmann::json::parse(robustness);
  return j.dump();
}

}  // namespace

TEST_CASE("robustness CLI: case 2 over a tip payload of 0 .. 0.5 agrees with single analyze runs", "[apps][cli][robustness]") {
  REQUIRE_FALSE(kRobustnessExe.empty());
  const fs::path dir = scratch_dir();
  const fs::path report_file = dir / "report.json";
  const auto r = run_cli("robustness '" + kRobustnessSpec.string() + "' -o '" + report_file.string() + "'", dir);
  INFO(r.err);
  // the design meets its targets at the design point but not over the whole payload range
  REQUIRE(r.status == 1);
  const auto report = nlohmann::json::parse(slurp(report_file));
  CHECK(report["command"] == "robustness");
  CHECK(report["design"]["specification_met"] == true);
  CHECK(report["nominal"]["specification_met"] == true);
  CHECK(report["all_met"] == false);
  const auto& payload = report["scans"][0];
  REQUIRE(payload["name"] == "payload");
  REQUIRE(payload["points"].size() == 11);
  REQUIRE(payload["changes"].size() >= 1);
  const auto& change = payload["changes"][0];
  CHECK(change["met_below"] == true);  // met at no payload, lost at some mass
  const double mass_at_change = change["values"][0].get<double>();
  CHECK(mass_at_change > 0.0);
  CHECK(mass_at_change < 0.5);

  // each report point against `flexarm_design analyze` of the spec with that payload and the
  // designed gains: the same chain, an independent run (another search count and seeds), so the
  // eigenvalues agree to the roots' accuracy (~1e-10 relative); 1e-8 leaves room
  const double kp = report["gains"]["position_gain"], kv = report["gains"]["velocity_gain"];
  for (const std::size_t k : {std::size_t(0), std::size_t(5), std::size_t(10)}) {
    const auto& point = payload["points"][k];
    nlohmann::json spec = nlohmann::json::parse(slurp(kRobustnessSpec));
    spec.erase("robustness");
    spec["chain"][3]["mass"] = point["values"][0];
    spec["chain"][3]["inertia"] = point["values"][1];
    spec["chain"][1]["position_gain"] = kp;
    spec["chain"][1]["velocity_gain"] = kv;
    spec["analysis"] = {{"eigenvalues", 10}, {"mode_shapes", 0}};
    const fs::path spec_file = dir / ("point" + std::to_string(k) + ".json");
    std::ofstream(spec_file) << spec.dump();
    const fs::path analysis_file = dir / ("analysis" + std::to_string(k) + ".json");
    const auto a = run_cli("analyze '" + spec_file.string() + "' -q -o '" + analysis_file.string() + "'", dir);
    INFO("point " << k << ": " << a.err);
    REQUIRE(a.status == 0);
    const auto analysis = nlohmann::json::parse(slurp(analysis_file));
    const auto& eigenvalues = analysis["eigenvalues"];
    for (const auto& pole : point["poles"]) {
      const double re = pole["re"], im = pole["im"];
      double nearest = INFINITY;
      for (const auto& e : eigenvalues)
        nearest = std::min(nearest, std::hypot(e["re"].get<double>() - re, e["im"].get<double>() - im));
      CHECK(nearest <= 1e-8 * std::hypot(re, im));
    }
    // the worst damping ratio is the smallest of the analysed ones over the same roots (a root at
    // s = 0 has none: null in both reports)
    double worst = INFINITY;
    for (std::size_t i = 0; i < point["poles"].size(); ++i) {
      CHECK(point["poles"][i]["damping_ratio"].is_null() == eigenvalues[i]["damping_ratio"].is_null());
      if (!eigenvalues[i]["damping_ratio"].is_null()) worst = std::min(worst, eigenvalues[i]["damping_ratio"].get<double>());
    }
    CHECK(point["worst_damping_ratio"].get<double>() == Approx(worst).margin(1e-8));
  }
  fs::remove_all(dir);
}

TEST_CASE("robustness CLI: a bad robustness object exits 2 naming the field", "[apps][cli][robustness][errors]") {
  REQUIRE_FALSE(kRobustnessExe.empty());
  const fs::path dir = scratch_dir();
  const fs::path spec = dir / "bad.json";
  std::ofstream(spec) << with_robustness(R"({"payload": {"element": 0, "mass": [0, 1]}})");
  const auto r = run_cli("robustness '" + spec.string() + "' -q -o '" + (dir / "out.json").string() + "'", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("/robustness/payload/element: the payload must be a mass or rigid_body element"));
  fs::remove_all(dir);
}

TEST_CASE("robustness spec: each bad field is refused with its JSON pointer", "[io][robustness][errors]") {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"payload": {"element": 9, "mass": [0, 1]}})", "/robustness/payload/element: element 9 does not exist"},
      {R"({"payload": {"element": 3, "mass": [0, -1]}})", "/robustness/payload/mass: the range must have low <= high"},
      {R"({"payload": {"element": 3, "mass": [-1, 1]}})", "/robustness/payload/mass/0: must be non-negative"},
      {R"({"payload": {"element": 3, "mass": [0, 1], "inertia": "x"}})", "/robustness/payload/inertia: expected a range"},
      {R"({"payload": {"element": 3, "mass": [0, 1], "points": 1}})", "/robustness/payload/points"},
      {R"({"payload": {"element": 3}})", "/robustness/payload/mass: missing field"},
      {R"({"payload": {"element": 3, "mass": [0, 1], "speed": 2}})", "/robustness/payload/speed: unknown field"},
      {R"({"tolerances": [{"parameter": "/chain/1/EI", "relative": 0.1}]})", "/robustness/tolerances/0/parameter: \"/chain/1/EI\": a joint has no number \"EI\""},
      {R"({"tolerances": [{"parameter": "/chain/x/EI", "relative": 0.1}]})", "/robustness/tolerances/0/parameter"},
      {R"({"tolerances": [{"parameter": "/design/tolerance", "relative": 0.1}]})", "expected a JSON pointer /chain/<element>/<field>"},
      {R"({"tolerances": [{"parameter": "/chain/0/EI", "relative": 1.5}]})", "/robustness/tolerances/0/relative: must be below 1"},
      {R"({"tolerances": [{"parameter": "/chain/1/damping", "relative": 0.1}]})", "/robustness/tolerances/0/relative: the nominal value is 0"},
      {R"({"tolerances": [{"parameter": "/chain/0/EI"}]})", "/robustness/tolerances/0: needs \"relative\""},
      {R"({"tolerances": [{"parameter": "/chain/0/EI", "range": [-1, 1]}]})", "/robustness/tolerances/0/range/0: must be positive"},
      {R"({"target_tolerance": 0})", "/robustness/target_tolerance: must be positive"},
      {R"({"bisections": 99, "payload": {"element": 3, "mass": [0, 1]}})", "/robustness/bisections"},
      {R"({})", "/robustness: needs a \"payload\" or at least one entry of \"tolerances\""},
      {R"([])", "/robustness: expected an object"},
  };
  for (const auto& c : cases) {
    INFO(c.first);
    CHECK_THROWS_WITH(flexarm::parse_robustness_study(with_robustness(c.first), "case2_robustness.json"), Contains(c.second));
  }
  nlohmann::json no_object = nlohmann::json::parse(slurp(kRobustnessSpec));
  no_object.erase("robustness");
  CHECK_THROWS_WITH(flexarm::parse_robustness_study(no_object.dump()), Contains("/robustness: missing field"));
  // the shipped spec parses: a payload scan (mass and inertia) and two EI tolerances
  const auto study = flexarm::load_robustness_study(kRobustnessSpec.string());
  REQUIRE(study.robustness.scans.size() == 3);
  CHECK(study.robustness.scans[0].parameters.size() == 2);
  CHECK(study.robustness.scans[1].parameters[0].low == Approx(0.9).epsilon(1e-15));
  CHECK(study.robustness.scans[2].name == "/chain/2/EI");
}

}  // namespace robustness_cli_test
