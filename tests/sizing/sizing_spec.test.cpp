// SPDX-License-Identifier: MIT
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "flexarm/io/sizing_spec.hpp"

// a namespace of its own for the unity group (tests/CMakeLists.txt): no name of this file
// meets a name of another file of the group
namespace sizing_spec_test {

using namespace flexarm;

namespace {

std::string example(const std::string& name) { return std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/" + name; }

const char* kMinimal = R"({
  "name": "t",
  "arm": {"length": 1.4, "payload_mass": 10},
  "stiffness": {"servo_bandwidth_hz": 10}
})";

/// kMinimal with `key` of `object` ("" for the top level) set to the raw JSON `value`.
std::string with(const std::string& object, const std::string& key, const std::string& value) {
  nlohmann::json j = nlohmann::json::parse(kMinimal);
  nlohmann::json v = nlohmann::json::parse(value);
  if (object.empty())
    j[key] = v;
  else
    j[object][key] = v;
  return j.dump();
}

std::string error_of(const std::string& text) {
  try {
    parse_sizing_spec(text, "t.json");
  } catch (const invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("the example sizing specs parse", "[sizing][io]") {
  const SizingSpec steel = load_sizing_spec(example("sizing_steel.json"));
  CHECK(steel.name == "sizing_steel");
  CHECK(steel.problem.arm.length == 1.4);
  CHECK(steel.problem.arm.payload_mass == 10.0);
  CHECK(steel.problem.arm.link_material.name == "steel");
  CHECK(steel.drive_follows_link);
  CHECK(steel.problem.servo_bandwidth == Approx(2 * 3.14159265358979323846 * 10).epsilon(1e-15));
  CHECK(steel.problem.required_clamped_frequency() == Approx(188.49555921538757).epsilon(1e-15));
  REQUIRE(steel.sweep);
  CHECK(steel.sweep->materials.size() == 2);
  CHECK(steel.sweep->materials[1].name == "aluminium");
  CHECK(!steel.notes.empty());
  const SizingSpec al = load_sizing_spec(example("sizing_aluminium.json"));
  CHECK(al.problem.arm.link_material.name == "aluminium");
  CHECK(al.problem.arm.drive_material.name == "aluminium");
}

TEST_CASE("the headline example of the steel spec", "[sizing][io][paper]") {
  SizingSpec spec = load_sizing_spec(example("sizing_steel.json"));
  spec.sweep.reset();
  const SizingStudy study{sizing_study(spec.problem, spec.sweep, spec.drive_follows_link), spec};
  REQUIRE(study.ok());
  const auto& d = study.design;
  // sec. 2.3: pi rad in 1 s strength-limited -> "approximately 1.5 rad" stiffness-limited;
  // this model with the spec's 10 Hz servo: 1.79 rad (docs/sizing.md explains the gap)
  CHECK(d.angle_strength == Approx(3.141592653589793).epsilon(1e-15));
  REQUIRE(d.stiffness_governs);
  REQUIRE_FALSE(d.stiffness.drive_strength_governs);  // the drive is sized by the frequency alone
  const Arm& arm = spec.problem.arm;
  const double pi = 3.14159265358979323846, L = arm.length, m = arm.payload_mass, q = arm.inner_ratio;
  const double rho = arm.link_material.density, sigma = arm.link_material.allowable_stress;
  // J about the elbow by hand: the hollow tube mu = rho pi (1 - q^2) R^2 over L, the payload at L
  // (with its own inertia, 0 in this spec)
  auto joint_inertia = [&](double R) { return rho * pi * (1 - q * q) * R * R * L * L * L / 3 + m * L * L + arm.payload_inertia; };

  // R_strength, independently of the design's Newton on the cubic: bisect the root stress
  // sigma_max = M R / I = allowable, I = pi (R^4 - (qR)^4) / 4, under the bang-bang torque
  // M = 4 J(R) theta / T^2. 200 halvings: exact to rounding.
  const double theta_over_T2 = spec.problem.angle / (spec.problem.time * spec.problem.time);
  double lo = 1e-4, hi = 1.0;
  for (int it = 0; it < 200; ++it) {
    const double R = (lo + hi) / 2;
    const double I = pi * (R * R * R * R) * (1 - q * q * q * q) / 4;
    (4 * joint_inertia(R) * theta_over_T2 * R / I > sigma ? lo : hi) = R;
  }
  const double strength_radius = (lo + hi) / 2;
  INFO(std::setprecision(15) << "R_strength: design " << d.strength.radius << ", bisection " << strength_radius);
  // 1e-10: the design's Newton stops at a relative step of 1e-10 (SizingOptions::radius_tolerance)
  CHECK(d.strength.radius == Approx(strength_radius).epsilon(1e-10));

  // R_stiffness, independently of the design's affine drive solve and golden section: the
  // least-inertia radius of J_elbow + J_shoulder, each R with the drive area that puts the
  // clamped fundamental at the required frequency, found by bisecting the root search's
  // frequency over the area (monotone: a stiffer drive raises it) to 1e-14 relative.
  const double omega = spec.problem.required_clamped_frequency();
  auto area_for = [&](double R) {
    double a_lo = 1e-9, a_hi = 1e-1;
    while (a_hi - a_lo > 1e-14 * a_hi) {
      const double a = std::sqrt(a_lo * a_hi);
      const auto f = clamped_frequency(arm.clamped_chain(R, a));
      REQUIRE(f.certified);
      (f.value < omega ? a_lo : a_hi) = a;
    }
    return std::sqrt(a_lo * a_hi);
  };
  auto objective = [&](double R) { return arm.actuator_inertia(R, area_for(R)).total(); };  // shoulder weight 1
  // The vertex of the parabola through R0 (1 - h), R0, R0 (1 + h) is the minimiser up to a
  // term ~h^2 R0 (the cubic term of the objective); two step sizes and Richardson's
  // (4 v(h/2) - v(h)) / 3 remove it, leaving ~h^4 ~ 1e-12 and the noise of the objective
  // (~1e-13 relative, from the area's bisection) divided by its curvature over the step:
  // ~1e-13 / (h / 2)^2 x h / 2 ~ 2e-10 relative.
  const double R0 = d.stiffness.radius, f0 = objective(R0);
  auto vertex = [&](double h) {
    const double fm = objective(R0 * (1 - h)), fp = objective(R0 * (1 + h));
    return R0 * (1 - h * (fp - fm) / (2 * (fp - 2 * f0 + fm)));
  };
  const double h = 2e-3;
  const double stiffness_radius = (4 * vertex(h / 2) - vertex(h)) / 3;
  INFO(std::setprecision(15) << "R_stiffness: design " << d.stiffness.radius << ", independent minimiser " << stiffness_radius);
  // 1e-6: the design's golden section stops at a bracket of 1e-7 R
  // (SizingOptions::optimum_tolerance); a margin of 10 over it and of ~5000 over the vertex's error
  CHECK(d.stiffness.radius == Approx(stiffness_radius).epsilon(1e-6));

  // the headline number: theta moved in T by the same torque, pi J(R_strength) / J(R_stiffness),
  // from the two independent radii. d ln J / d ln R <= 2, so the radii's errors carry over at
  // most doubled: 2e-6 from R_stiffness's 1e-6 bound.
  const double angle = spec.problem.angle * joint_inertia(strength_radius) / joint_inertia(stiffness_radius);
  INFO(std::setprecision(15) << "angle moved stiffness-limited: design " << d.angle_stiffness << ", independent " << angle);
  CHECK(d.angle_stiffness == Approx(angle).epsilon(2e-6));
  // this model's headline figure (docs/sizing.md: 1.79 rad against the paper's "about 1.5")
  CHECK(angle == Approx(1.788291).epsilon(1e-6));
}

TEST_CASE("materials in a spec: built-in, overridden, custom, the drive's own", "[sizing][io]") {
  auto spec = parse_sizing_spec(with("arm", "material", R"({"base": "steel", "allowable_stress": 1e8})"));
  CHECK(spec.problem.arm.link_material.name == "steel");
  CHECK(spec.problem.arm.link_material.allowable_stress == 1e8);
  CHECK(spec.problem.arm.link_material.youngs_modulus == 200e9);
  spec = parse_sizing_spec(
      with("arm", "material", R"({"name": "cfrp", "youngs_modulus": 1.2e11, "density": 1600, "allowable_stress": 5e8})"));
  CHECK(spec.problem.arm.link_material.name == "cfrp");
  CHECK(spec.problem.arm.drive_material.name == "cfrp");
  spec = parse_sizing_spec(with("arm", "drive", R"({"material": "titanium", "spans": 1})"));
  CHECK(!spec.drive_follows_link);
  CHECK(spec.problem.arm.drive_material.name == "titanium");
  CHECK(spec.problem.arm.drive_spans == 1);
  CHECK(sweep_problem(spec, materials::aluminium(), 1.0, 2.0).arm.drive_material.name == "titanium");
}

TEST_CASE("bad sizing specs are rejected with a JSON pointer", "[sizing][io]") {
  using Catch::StartsWith;
  CHECK_THAT(error_of(with("arm", "lenght", "1")), StartsWith("/arm/lenght: unknown field"));
  CHECK_THAT(error_of(with("", "extra", "1")), StartsWith("/extra: unknown field"));
  CHECK_THAT(error_of(with("arm", "length", "\"NaN\"")), StartsWith("/arm/length: expected a number, got string \"NaN\""));
  CHECK_THAT(error_of(with("arm", "length", "-1")), StartsWith("/arm/length: must be positive"));
  CHECK_THAT(error_of(with("arm", "length", "0")), StartsWith("/arm/length: must be positive"));
  CHECK_THAT(error_of(with("arm", "payload_mass", "-0.1")), StartsWith("/arm/payload_mass: must be non-negative"));
  CHECK_THAT(error_of(with("arm", "inner_radius_ratio", "1")), StartsWith("/arm/inner_radius_ratio: must be below 1"));
  CHECK_THAT(error_of(with("arm", "material", "\"cheese\"")), StartsWith("/arm/material: unknown material"));
  CHECK_THAT(error_of(with("arm", "material", R"({"youngs_modulus": 1e9, "allowable_stress": 1e6})")),
             StartsWith("/arm/material/density: missing field"));
  CHECK_THAT(error_of(with("arm", "material", R"({"base": "steel", "allowable_stress": 3e11})")),
             StartsWith("/arm/material/allowable_stress: must be below youngs_modulus"));
  CHECK_THAT(error_of(with("arm", "material", R"({"base": "steel", "density": 0})")),
             StartsWith("/arm/material/density: must be positive"));
  CHECK_THAT(error_of(with("arm", "drive", R"({"spans": 1.5})")), StartsWith("/arm/drive/spans: must be an integer"));
  CHECK_THAT(error_of(with("arm", "drive", R"({"belts": 2})")), StartsWith("/arm/drive/belts: unknown field"));
  CHECK_THAT(error_of(with("stiffness", "servo_bandwidth_hz", "0")),
             StartsWith("/stiffness/servo_bandwidth_hz: must be positive"));
  CHECK_THAT(error_of(with("stiffness", "alpha", "null")), StartsWith("/stiffness/alpha: expected a number"));
  CHECK_THAT(error_of(with("stiffness", "shoulder_weight", "-1")), StartsWith("/stiffness/shoulder_weight"));
  CHECK_THAT(error_of(with("", "motion", R"({"time": 0})")), StartsWith("/motion/time: must be positive"));
  CHECK_THAT(error_of(with("", "sweep", R"({"lengths": [], "payload_masses": [1]})")),
             StartsWith("/sweep/lengths: must not be empty"));
  CHECK_THAT(error_of(with("", "sweep", R"({"lengths": [1, -2], "payload_masses": [1]})")),
             StartsWith("/sweep/lengths/1: must be positive"));
  CHECK_THAT(error_of(with("", "sweep", R"({"lengths": [1], "payload_masses": [1], "materials": ["steel", 3]})")),
             StartsWith("/sweep/materials/1: expected an object"));
  CHECK_THAT(error_of(with("", "notes", R"({"a": 1})")), StartsWith("/notes/a: expected a string"));
  CHECK_THAT(error_of(R"({"name": "t", "arm": {"length": 1e999, "payload_mass": 1}, "stiffness": {"servo_bandwidth_hz": 1}})"),
             StartsWith("/arm/length: number '1e999' is out of the range of a double"));
  CHECK_THAT(error_of(R"({"name": "t", "name": "u"})"), StartsWith("/name: duplicate key"));
  CHECK_THAT(error_of(R"({"name": "t", "stiffness": {"servo_bandwidth_hz": 1}})"), StartsWith("/arm: missing field"));
  CHECK_THAT(error_of("[1, 2]"), StartsWith("t.json: expected a JSON object"));
  CHECK_THAT(error_of("{\"name\": "), StartsWith("t.json: invalid JSON"));
  CHECK_THAT(error_of("  "), StartsWith("t.json: empty document"));
  CHECK_THROWS_WITH(load_sizing_spec("/nonexistent/x.json"), StartsWith("/nonexistent/x.json: no such file"));
  CHECK_THROWS_WITH(load_sizing_spec(FLEXARM_SOURCE_DIR), Catch::Contains("is a directory"));
}

TEST_CASE("the report: JSON fields and one CSV row per sweep point", "[sizing][io]") {
  SizingSpec spec = parse_sizing_spec(
      with("", "sweep", R"({"lengths": [0.8, 1.4], "payload_masses": [5, 20], "materials": ["steel", "aluminium"]})"));
  const SizingStudy study{sizing_study(spec.problem, spec.sweep, spec.drive_follows_link), spec};
  REQUIRE(study.ok());
  const auto j = nlohmann::json::parse(sizing_report_json(study));
  CHECK(j["status"] == "converged");
  CHECK(j["design"]["speed"]["angle_stiffness"].get<double>() == Approx(study.design.angle_stiffness).epsilon(1e-15));
  CHECK(j["design"]["stiffness"]["clamped_frequency"]["certified"] == true);
  CHECK(j["spec"]["stiffness"]["required_clamped_frequency"].get<double>() ==
        Approx(spec.problem.required_clamped_frequency()).epsilon(1e-15));
  REQUIRE(j["sweep"]["families"].size() == 2);
  CHECK(j["sweep"]["families"][1]["material"]["name"] == "aluminium");
  CHECK(j["sweep"]["families"][0]["points"].size() == 4);

  const std::string csv = sizing_sweep_csv(study);
  std::istringstream in(csv);
  std::string line;
  int rows = 0;
  std::getline(in, line);
  CHECK(line.rfind("material,length,payload_mass,R_strength,", 0) == 0);
  const auto columns = std::count(line.begin(), line.end(), ',');
  while (std::getline(in, line)) {
    ++rows;
    CHECK(std::count(line.begin(), line.end(), ',') == columns);
  }
  CHECK(rows == 8);
}

TEST_CASE("flexarm_design sizing: report, CSV and exit codes", "[sizing][cli]") {
  const std::string exe = FLEXARM_DESIGN_EXE;
  // the suite always builds flexarm_design: a missing binary fails, it does not skip
  INFO("FLEXARM_DESIGN_EXE = '" << exe << "'");
  REQUIRE_FALSE(exe.empty());
  REQUIRE(std::filesystem::is_regular_file(exe));
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("flexarm_sizing_cli_" + std::to_string(std::rand()));
  fs::create_directories(dir);
  const fs::path spec = dir / "spec.json", report = dir / "report.json", csv = dir / "sweep.csv", bad = dir / "bad.json";
  std::ofstream(spec) << with("", "sweep", R"({"lengths": [1.0, 1.4], "payload_masses": [10]})");
  std::ofstream(bad) << with("arm", "length", "-1");
  auto run = [&](const std::string& args) {
    const int status = std::system((exe + " sizing " + args + " 2>" + (dir / "stderr.txt").string()).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  CHECK(run(spec.string() + " --quiet --output " + report.string() + " --csv " + csv.string()) == 0);
  std::ifstream r(report);
  const auto j = nlohmann::json::parse(r);
  CHECK(j["status"] == "converged");
  CHECK(j["sweep"]["families"][0]["points"].size() == 2);
  std::ifstream c(csv);
  const std::string text((std::istreambuf_iterator<char>(c)), std::istreambuf_iterator<char>());
  CHECK(std::count(text.begin(), text.end(), '\n') == 3);
  CHECK(run(bad.string() + " --output " + (dir / "none.json").string()) == 2);
  CHECK(!fs::exists(dir / "none.json"));
  std::ifstream e(dir / "stderr.txt");
  const std::string err((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
  CHECK(err.find("/arm/length: must be positive") != std::string::npos);
  CHECK(run(spec.string() + " --frobnicate") == 2);
  CHECK(run("--help > /dev/null") == 0);
  fs::remove_all(dir);
}

}  // namespace sizing_spec_test
