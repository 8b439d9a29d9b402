// SPDX-License-Identifier: MIT
// Runs the built flexarm_design binary (FLEXARM_DESIGN_EXE) as a user would.
#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

// a namespace of its own for the unity group (tests/CMakeLists.txt): no name of this file
// meets a name of another file of the group
namespace cli_test {

namespace fs = std::filesystem;

namespace {

const std::string kExe = FLEXARM_DESIGN_EXE;
const fs::path kSource = FLEXARM_SOURCE_DIR;
const fs::path kExample = kSource / "examples/specs/book_majette_fig4_1.json";

using flexarm_test::read_text;
std::string quote(const std::string& s) { return flexarm_test::shell_quote(s); }

/// A scratch directory, removed on destruction.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    static int counter = 0;
    path = fs::temp_directory_path() /
           ("flexarm_cli_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

using Run = flexarm_test::CliRun;

/// Runs flexarm_design with `args` (already quoted as needed) and an optional stdin file.
Run run(const std::string& args, const std::string& stdin_file = "") { return flexarm_test::run_cli(kExe, args, stdin_file); }

/// The suite always builds flexarm_design (tests/CMakeLists.txt passes its path): a missing
/// binary is a failure of the test, never a silent pass with zero assertions.
void require_binary() {
  INFO("FLEXARM_DESIGN_EXE = '" << kExe << "' (empty: the flexarm_design target was not configured)");
  REQUIRE_FALSE(kExe.empty());
  REQUIRE(fs::is_regular_file(kExe));
}

bool one_line(const std::string& s) { return !s.empty() && s.back() == '\n' && std::count(s.begin(), s.end(), '\n') == 1; }
bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

TEST_CASE("analyze the Fig. 4-1 example: exit 0 and the paper's first eigenvalue", "[apps][cli]") {
  require_binary();
  const Run r = run("analyze " + quote(kExample.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("command") == "analyze");
  CHECK(j.at("spec") == "book_majette_fig4_1");
  const auto& first = j.at("eigenvalues").at(0);
  // Table 4-2, iteration 0: 0.0 + 0.004899 j, to the 4 digits the paper prints
  CHECK(std::abs(first.at("re").get<double>()) < 1e-10);
  CHECK(first.at("im").get<double>() == Approx(0.004899).epsilon(1e-4));
  CHECK(j.at("eigenvalues").size() == 10);
  CHECK(j.at("certificate").at("certified") == true);
  CHECK(j.at("mode_shapes").size() == 4);
  // the summary goes to stderr, one line
  CHECK(one_line(r.err));
  CHECK(starts_with(r.err, "flexarm_design: book_majette_fig4_1: "));
}

TEST_CASE("analyze options: --output, --quiet, --eigenvalues, --modes, standard input", "[apps][cli]") {
  require_binary();
  ScratchDir dir;
  const fs::path out = dir.path / "report.json";
  SECTION("--output writes the file atomically and nothing to stdout") {
    const Run r = run("analyze " + quote(kExample.string()) + " --quiet --output " + quote(out.string()));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out.empty());
    CHECK(r.err.empty());
    CHECK(dir.entries() == std::vector<std::string>{"report.json"});  // no temporary left behind
    const auto j = nlohmann::json::parse(read_text(out));
    CHECK(j.at("eigenvalues").at(0).at("im").get<double>() == Approx(0.004899).epsilon(1e-4));
  }
  SECTION("--eigenvalues and --modes override the spec") {
    const Run r = run("analyze -q --eigenvalues=2 --modes 0 " + quote(kExample.string()));
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("eigenvalues").size() == 2);
    CHECK(j.at("requested_eigenvalues") == 2);
    CHECK_FALSE(j.contains("mode_shapes"));
  }
  SECTION("\"-\" reads the spec from standard input") {
    const Run r = run("analyze -q -n 2 -m 1 -", kExample.string());
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("spec") == "book_majette_fig4_1");
    CHECK(j.at("mode_shapes").size() == 1);
  }
}

TEST_CASE("every spec in tests/data/bad: exit 2, one line naming the field, no output file", "[apps][cli]") {
  require_binary();
  // what each file's message must start with, after "flexarm_design: error: " ("@" stands for the
  // file's path: errors before or outside the schema name the file)
  const std::map<std::string, std::string> expected = {
      {"actuator_unactuated_joint.json", "/actuators/0/element: joint 1 is not actuated"},
      {"bad_boundary.json", "/boundary/left: unknown boundary condition \"welded\""},
      {"beam_frequency_scale.json", "/chain/0: length, EI and mu are out of scale: the frequency scale sqrt(EI/(mu L^4)) = 1e+120 rad/s is outside 1e-100..1e100"},
      {"beam_out_of_scale.json", "/chain/0: length, EI and mu are out of scale: mu/EI = inf"},
      {"binary.bin", "@: invalid JSON: line 1, column 1: "},
      {"deep_nesting.json", "/chain/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0: nested deeper than 64 levels"},
      {"description_not_string.json", "/description: expected a string, got number"},
      {"duplicate_key.json", "/chain/0/EI: duplicate key"},
      {"eigenvalues_not_integer.json", "/analysis/eigenvalues: expected an integer, got 1.5"},
      {"empty.json", "@: empty document (expected a JSON object)"},
      {"empty_chain.json", "/chain: a chain needs at least one element"},
      {"imaginary_axis_target.json", "/design/targets/0: target [0.0,0.35] is in the closed right half plane"},
      {"inf_string.json", "/chain/2/length: expected a number, got string \"inf\""},
      {"missing_field.json", "/chain/0/mu: missing field"},
      {"model_order_too_large.json", "/design/model_order: must be at most 40"},
      {"model_order_unpaired.json", "/design/targets: the targets stand for 2 poles"},
      {"model_order_zero.json", "/design/model_order: must be at least 1"},
      {"nan_string.json", "/chain/0/EI: expected a number, got string \"NaN\""},
      {"negative_element_index.json", "/actuators/0/element: must be at least 0"},
      {"negative_damping_time.json", "/chain/2/damping_time: must be non-negative"},
      {"negative_length.json", "/chain/0/length: must be positive"},
      {"negative_mu.json", "/chain/2/mu: must be positive"},
      {"negative_stiffness.json", "/chain/1/stiffness: must be non-negative"},
      {"not_json.txt", "@: invalid JSON: line 1, column 1: "},
      {"origin_target.json", "/design/targets/0: a target at the origin is not allowed"},
      {"overflow_1e999.json", "/chain/0/EI: number '1e999' is out of the range of a double"},
      {"rhp_target.json", "/design/targets/0: target [0.35,0.35] is in the closed right half plane"},
      {"rigid_body_offset.json", "/chain/1/center_offset: must not exceed length"},
      {"sensor_nonexistent_element.json", "/sensors/0/element: element 7 does not exist"},
      {"sensor_on_beam.json", "/sensors/1/element: element 0 is not a joint"},
      {"target_not_complex.json", "/design/targets/0: expected a complex number [re, im], got an array of 1"},
      {"top_level_array.json", "@: expected a JSON object at the top level, got array"},
      {"trailing_garbage.json", "@: invalid JSON: line "},
      {"truncated.json", "@: invalid JSON (in /chain/0): line "},
      {"unknown_element_type.json", "/chain/2/type: unknown element type \"bem\""},
      {"unknown_key.json", "/chain/0/EIx: unknown field (expected type, length, EI, mu, damping_time)"},
      {"unknown_top_level_key.json", "/desing: unknown field (expected name, chain, boundary, sensors, actuators, analysis, design, robustness, response, simulate)"},
      // the "response" and "simulate" objects are checked with the rest of the spec (io/simulate_spec.hpp)
      {"response_log_from_zero.json", "/response/frequencies/start: must be positive"},
      {"response_unknown_loop.json", "/response/loop: unknown loop \"closed\" (expected spec or designed)"},
      {"response_zero_points.json", "/response/frequencies/points: must be at least 2"},
      {"simulate_actuator_out_of_range.json", "/simulate/input/actuator: actuator 1 does not exist (the spec has 1 actuator)"},
      {"simulate_designed_without_design.json", "/simulate/loop: \"designed\" needs a design section"},
      {"simulate_missing_horizon.json", "/simulate/horizon: missing field"},
      {"simulate_negative_horizon.json", "/simulate/horizon: must be positive"},
      {"simulate_output_off_element.json", "/simulate/outputs/0/position: must not exceed the element's length 0.5"},
      {"simulate_unknown_field.json", "/simulate/horizn: unknown field (expected input, outputs, horizon, points, poles, remainder_order, loop)"},
      {"simulate_unknown_input_kind.json", "/simulate/input/kind: unknown input kind \"chirp\""},
      {"simulate_unknown_output.json", "/simulate/outputs/0/type: unknown sensor type \"tip_deflection\""},
      {"simulate_unused_input_field.json", "/simulate/input/duration: unknown field (expected kind, actuator, amplitude)"},
      {"simulate_zero_points.json", "/simulate/points: must be at least 2"},
      {"wrong_type_boolean.json", "/chain/1/actuated: expected true or false, got string"},
      {"wrong_type_chain.json", "/chain: expected an array, got object"},
      {"wrong_type_number.json", "/chain/0/EI: expected a number, got string"},
      {"zero_EI.json", "/chain/0/EI: must be positive"},
      {"zero_length.json", "/chain/2/length: must be positive"},
  };
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "tests/data/bad")) {
    if (!entry.is_regular_file()) continue;
    ++files;
    const std::string name = entry.path().filename().string();
    INFO(name);
    const auto it = expected.find(name);
    REQUIRE(it != expected.end());  // a new bad spec needs its expected message here
    std::string want = it->second;
    if (want[0] == '@') want = entry.path().string() + want.substr(1);

    ScratchDir dir;
    const fs::path out = dir.path / "out.json";
    const Run r = run("analyze " + quote(entry.path().string()) + " --output " + quote(out.string()));
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(one_line(r.err));
    CHECK(starts_with(r.err, "flexarm_design: error: " + want));
    CHECK(dir.entries().empty());  // neither the report nor a temporary
  }
  CHECK(files == static_cast<int>(expected.size()));
}

TEST_CASE("standard input is bounded like a file", "[apps][cli]") {
  require_binary();
  ScratchDir dir;
  const fs::path big = dir.path / "big.json";
  std::ofstream(big) << "{\"description\": \"" << std::string((std::size_t(16) << 20) + 1, 'x') << "\"}";
  const Run r = run("analyze -", big.string());
  CHECK(r.status == 2);
  CHECK(r.err == "flexarm_design: error: <stdin>: input is larger than the 16 MiB limit for a spec\n");
}

TEST_CASE("a failed run leaves an existing output file as it was", "[apps][cli]") {
  require_binary();
  ScratchDir dir;
  const fs::path out = dir.path / "report.json";
  std::ofstream(out) << "previous report\n";
  const Run r = run("analyze " + quote((kSource / "tests/data/bad/zero_EI.json").string()) + " -o " + quote(out.string()));
  CHECK(r.status == 2);
  CHECK(read_text(out) == "previous report\n");
  CHECK(dir.entries() == std::vector<std::string>{"report.json"});
}

TEST_CASE("command-line errors: exit 2 with one line, --help and --version exit 0", "[apps][cli]") {
  require_binary();
  const std::string spec = quote(kExample.string());
  struct Case {
    std::string args;
    std::string message;  // the start of the line after "flexarm_design: error: "
  };
  const std::vector<Case> errors = {
      {"analyze " + spec + " --frobnicate", "--frobnicate: unknown option (see flexarm_design analyze --help)"},
      {"analyze " + spec + " --eigenvalues", "--eigenvalues: missing value N"},
      {"analyze " + spec + " --eigenvalues ten", "--eigenvalues: expected an integer, got 'ten'"},
      {"analyze " + spec + " --eigenvalues 0", "--eigenvalues: must be at least 1"},
      {"analyze " + spec + " --quiet=yes", "--quiet: takes no value"},
      {"analyze", "missing the spec file argument"},
      {"analyze " + spec + " " + spec, "expected one spec file, got 2 arguments"},
      {"analyze /nonexistent/arm.json", "/nonexistent/arm.json: no such file"},
      {"analyze " + quote(kSource.string()), kSource.string() + ": is a directory, not a spec file"},
      {"analyze " + spec + " -o /nonexistent/dir/report.json", "/nonexistent/dir/report.json: cannot create a file"},
      {"analyse " + spec, "'analyse': unknown command"},
  };
  for (const auto& c : errors) {
    INFO(c.args);
    const Run r = run(c.args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(one_line(r.err));
    CHECK(starts_with(r.err, "flexarm_design: error: " + c.message));
  }
  {
    const Run r = run("");
    CHECK(r.status == 2);
    CHECK(starts_with(r.err, "usage: flexarm_design"));
  }
  {
    const Run r = run("--version");
    CHECK(r.status == 0);
    CHECK(starts_with(r.out, "flexarm_design "));
  }
  const std::vector<std::string> helps = {"--help", "-h", "analyze --help", "analyze -h --bogus " + spec};
  for (const auto& help : helps) {
    INFO(help);
    const Run r = run(help);
    CHECK(r.status == 0);
    CHECK(starts_with(r.out, "usage: flexarm_design"));
  }
}

TEST_CASE("design with two motors: exit 0 and the 2 x 4 gain matrix with its row and column names", "[apps][cli]") {
  require_binary();
  const Run r = run("design -q " + quote((kSource / "examples/specs/two_link_two_motors.json").string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("specification_met") == true);
  CHECK(j.at("joint_feedback") == false);
  const auto& k = j.at("output_feedback");
  CHECK(k.at("actuators") == nlohmann::json::array({"shoulder", "elbow"}));
  CHECK(k.at("sensors") == nlohmann::json::array({"shoulder angle", "elbow angle", "shoulder rate", "elbow rate"}));
  REQUIRE(k.at("K").size() == 2);
  CHECK(k.at("K").at(0).size() == 4);
  // the report's final dominant poles are the targets within the spec's tolerance (1e-6 relative)
  const auto& last = j.at("iterations").back().at("dominant_poles");
  REQUIRE(last.size() == 4);
  for (const auto& p : last) {
    const double re = p.at(0).get<double>(), im = p.at(1).get<double>();  // [re, im]
    bool near = false;
    for (double t : {-0.2, -0.25, -0.3, -0.35}) near = near || std::hypot(re - t, im) <= 1e-6 * std::abs(t);
    CHECK(near);
  }
}

TEST_CASE("design with an observer on the joint angle alone: exit 0 and the compensator in the report", "[apps][cli]") {
  // The spec's one sensor cannot place a four-state model statically; the report carries the
  // observer-based compensator (4 states, from 1 sensor to 1 actuator) and the verdict on all the
  // closed loop's roots. The placed poles are re-read from the report and compared with the
  // spec's targets and observer targets (1e-6 relative, the spec's tolerance).
  require_binary();
  const Run r = run("design -q " + quote((kSource / "examples/specs/observer_joint_angle.json").string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("specification_met") == true);
  CHECK(j.at("feedback") == "observer");
  const auto& c = j.at("compensator");
  CHECK(c.at("states") == 4);
  CHECK(c.at("sensors") == nlohmann::json::array({"angle"}));
  REQUIRE(c.at("A").size() == 4);
  CHECK(c.at("B").at(0).size() == 1);
  CHECK(c.at("C").size() == 1);
  const std::vector<std::complex<double>> wanted{{-1.36, 1.36}, {-0.5, 9.87}, {-2.5, 2.5}, {-1.0, 9.87}};
  const auto& last = j.at("iterations").back().at("dominant_poles");
  REQUIRE(last.size() == 8);
  for (const auto& p : last) {
    const std::complex<double> z(p.at(0).get<double>(), std::abs(p.at(1).get<double>()));
    bool near = false;
    for (const auto& t : wanted) near = near || std::abs(z - t) <= 1e-6 * std::abs(t);
    CHECK(near);
  }
}

}  // namespace cli_test
