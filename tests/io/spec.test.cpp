// SPDX-License-Identifier: MIT
#include "flexarm/io/spec.hpp"

#include <catch2/catch.hpp>
#include <sys/fsuid.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

// a namespace of its own for the unity group (tests/CMakeLists.txt): no name of this file
// meets a name of another file of the group
namespace spec_test {

using namespace flexarm;
using nlohmann::json;

namespace {

const std::string kSpecs = std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The message of the invalid_argument that parsing `text` throws ("" if none is thrown).
std::string error_of(const std::string& text, const std::string& origin = "spec.json") {
  try {
    parse_spec(text, origin);
  } catch (const flexarm::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// The Table 4-1 case 1 spec, edited by `edit`, as text.
std::string edited(const std::function<void(json&)>& edit) {
  json j = json::parse(read_text(kSpecs + "case1_stiff.json"));
  edit(j);
  return j.dump(2);
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

struct BadCase {
  const char* what;
  std::function<void(json&)> edit;
  const char* message;  // the exact message
};

}  // namespace

TEST_CASE("the Fig. 4-1 example spec parses into the paper's chain", "[io][spec]") {
  const ArmSpec spec = load_spec(kSpecs + "book_majette_fig4_1.json");
  CHECK(spec.name == "book_majette_fig4_1");
  CHECK_FALSE(spec.description.empty());
  REQUIRE(spec.plant.chain().size() == 3);
  CHECK(spec.plant.chain().left() == Boundary::clamped);
  CHECK(spec.plant.chain().right() == Boundary::free);
  for (std::size_t i : {std::size_t(0), std::size_t(2)}) {
    const auto* b = std::get_if<Beam>(&spec.plant.chain().element(i));
    REQUIRE(b != nullptr);
    CHECK(b->length == 0.5);
    CHECK(b->EI == 1.0);
    CHECK(b->mu == 1.0);
  }
  const auto* j = std::get_if<RotaryJoint>(&spec.plant.chain().element(1));
  REQUIRE(j != nullptr);
  CHECK(j->stiffness == 1e-6);
  CHECK(j->damping == 0.0);
  CHECK(j->position_gain == 0.0);
  CHECK(j->velocity_gain == 0.0);
  CHECK(j->actuated);
  REQUIRE(spec.plant.sensors().size() == 2);
  CHECK(spec.plant.sensors()[0].kind == SensorKind::joint_angle);
  CHECK(spec.plant.sensors()[1].kind == SensorKind::joint_rate);
  CHECK(spec.plant.sensors()[0].element == 1);
  CHECK(spec.plant.sensors()[1].element == 1);
  REQUIRE(spec.plant.actuators().size() == 1);
  CHECK(spec.plant.actuators()[0].kind == ActuatorKind::joint_torque);
  CHECK(spec.plant.actuators()[0].element == 1);
  CHECK(spec.analysis.eigenvalues == 10);
  CHECK(spec.analysis.mode_shapes == 4);
  CHECK(spec.analysis.points_per_element == 21);
  CHECK_FALSE(spec.design.has_value());
}

TEST_CASE("the Table 4-1 specs carry their design targets", "[io][spec]") {
  const struct {
    const char* file;
    complex target;
  } cases[] = {{"case1_stiff.json", {-0.35, 0.35}}, {"case2_flexible.json", {-1.36, 1.36}}, {"case3_floppy.json", {-0.3, 3.0}}};
  for (const auto& c : cases) {
    INFO(c.file);
    const ArmSpec spec = load_spec(kSpecs + c.file);
    REQUIRE(spec.design.has_value());
    REQUIRE(spec.design->targets.size() == 1);
    CHECK(spec.design->targets[0] == c.target);
    CHECK(spec.design->model_order == 2);
    CHECK(spec.design->tolerance == 1e-6);
    CHECK(spec.design->max_iterations == 20);
    // unspecified fields take the defaults of DesignSpec
    const DesignSpec defaults;
    CHECK(spec.design->check_modes == defaults.check_modes);
    CHECK(spec.design->light_damping == defaults.light_damping);
    CHECK(spec.design->fit.points_per_eigenvalue == defaults.fit.points_per_eigenvalue);
    CHECK(spec.design->fit.offset == defaults.fit.offset);
    CHECK(spec.plant.chain().size() == 3);
  }
}

TEST_CASE("every element type and option round-trips through spec_to_json", "[io][spec]") {
  const std::string text = R"({
    "name": "all_elements", "description": "every kind of element",
    "chain": [
      {"type": "beam", "length": 0.7, "EI": 2.5, "mu": 0.3, "description": "upper arm"},
      {"type": "joint", "stiffness": 3.0, "damping": 0.1, "position_gain": 1.5, "velocity_gain": -0.25, "actuated": true},
      {"type": "mass", "mass": 0.2, "inertia": 0.01},
      {"type": "spring", "stiffness": 10.0, "damping": 0.5},
      {"type": "link", "length": 0.1},
      {"type": "rigid_body", "mass": 1.0, "inertia": 0.05, "length": 0.2, "center_offset": 0.05},
      {"type": "beam", "length": 0.3, "EI": 1.0, "mu": 1.0}
    ],
    "boundary": {"left": "pinned", "right": "sliding"},
    "sensors": [{"type": "deflection", "element": 6, "position": 0.3, "name": "tip"},
                {"type": "slope", "element": 0, "position": 0.35},
                {"type": "joint_rate", "element": 1}],
    "actuators": [{"type": "point_force", "element": 0, "position": 0.7}, {"type": "joint_torque", "element": 1}],
    "analysis": {"eigenvalues": 6, "mode_shapes": 2, "points_per_element": 5},
    "design": {"targets": [[-2, 1], [-3, 0]], "model_order": 3, "tolerance": 1e-8, "max_iterations": 7,
               "check_modes": 4, "light_damping": 0.05, "fit": {"points_per_eigenvalue": 6, "offset": 0.1}}
  })";
  const ArmSpec a = parse_spec(text);
  const ArmSpec b = parse_spec(spec_to_json(a));
  CHECK(spec_to_json(a) == spec_to_json(b));

  CHECK(b.name == "all_elements");
  CHECK(b.description == "every kind of element");
  REQUIRE(b.plant.chain().size() == 7);
  CHECK(b.plant.chain().left() == Boundary::pinned);
  CHECK(b.plant.chain().right() == Boundary::sliding);
  const auto& j = std::get<RotaryJoint>(b.plant.chain().element(1));
  CHECK(j.stiffness == 3.0);
  CHECK(j.damping == 0.1);
  CHECK(j.position_gain == 1.5);
  CHECK(j.velocity_gain == -0.25);
  const auto& m = std::get<PointMass>(b.plant.chain().element(2));
  CHECK(m.mass == 0.2);
  CHECK(m.inertia == 0.01);
  const auto& s = std::get<TranslationalSpring>(b.plant.chain().element(3));
  CHECK(s.stiffness == 10.0);
  CHECK(s.damping == 0.5);
  CHECK(std::get<RigidLink>(b.plant.chain().element(4)).length == 0.1);
  const auto& r = std::get<RigidBody>(b.plant.chain().element(5));
  CHECK(r.mass == 1.0);
  CHECK(r.inertia == 0.05);
  CHECK(r.length == 0.2);
  CHECK(r.center_offset == 0.05);
  REQUIRE(b.plant.sensors().size() == 3);
  CHECK(b.plant.sensors()[0].kind == SensorKind::deflection);
  CHECK(b.plant.sensors()[0].position == 0.3);
  CHECK(b.plant.sensors()[0].name == "tip");
  CHECK(b.plant.sensors()[1].kind == SensorKind::slope);
  CHECK(b.plant.sensors()[2].kind == SensorKind::joint_rate);
  REQUIRE(b.plant.actuators().size() == 2);
  CHECK(b.plant.actuators()[0].kind == ActuatorKind::point_force);
  CHECK(b.plant.actuators()[0].position == 0.7);
  CHECK(b.analysis.eigenvalues == 6);
  CHECK(b.analysis.mode_shapes == 2);
  CHECK(b.analysis.points_per_element == 5);
  REQUIRE(b.design);
  CHECK(b.design->targets == std::vector<complex>{{-2, 1}, {-3, 0}});
  CHECK(b.design->model_order == 3);
  CHECK(b.design->tolerance == 1e-8);
  CHECK(b.design->max_iterations == 7);
  CHECK(b.design->check_modes == 4);
  CHECK(b.design->light_damping == 0.05);
  CHECK(b.design->fit.points_per_eigenvalue == 6);
  CHECK(b.design->fit.offset == 0.1);
}

TEST_CASE("doubles round-trip exactly through spec_to_json", "[io][spec]") {
  // awkward values: the writer must use enough digits (shortest round-trip, <= 17 significant)
  const double values[] = {0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 123456789.123456789, std::nextafter(1.0, 2.0)};
  for (double v : values) {
    INFO(v);
    // mu = EI: 1e-300 alone would put the beam's frequency scale out of range (1e-150 rad/s)
    const ArmSpec a = parse_spec(edited([&](json& j) { j["chain"][0]["EI"] = j["chain"][0]["mu"] = v; }));
    const ArmSpec b = parse_spec(spec_to_json(a));
    CHECK(std::get<Beam>(b.plant.chain().element(0)).EI == v);
    CHECK(std::get<Beam>(b.plant.chain().element(0)).mu == v);
  }
}

TEST_CASE("optional fields take the defaults of the C++ structs", "[io][spec]") {
  const ArmSpec s = parse_spec(R"({"chain": [{"type": "beam", "length": 1, "EI": 1, "mu": 1}, {"type": "joint"}],
                                  "boundary": {"left": "clamped", "right": "free"}})",
                               "/some/dir/minimal.json");
  CHECK(s.name == "minimal");  // the file's stem
  const AnalysisOptions analysis;
  CHECK(s.analysis.eigenvalues == analysis.eigenvalues);
  CHECK(s.analysis.mode_shapes == analysis.mode_shapes);
  CHECK(s.analysis.points_per_element == analysis.points_per_element);
  const RotaryJoint joint;
  const auto& parsed = std::get<RotaryJoint>(s.plant.chain().element(1));
  CHECK(parsed.stiffness == joint.stiffness);
  CHECK(parsed.actuated == joint.actuated);
  CHECK(s.plant.sensors().empty());
  CHECK(s.plant.actuators().empty());
  CHECK_FALSE(s.design);
  // an integral float is an integer; "guided" is sliding
  const ArmSpec t = parse_spec(edited([](json& j) {
    j["analysis"]["eigenvalues"] = 4.0;
    j["boundary"]["right"] = "guided";
  }));
  CHECK(t.analysis.eigenvalues == 4);
  CHECK(t.plant.chain().right() == Boundary::sliding);
}

TEST_CASE("bad specs are rejected with the JSON pointer of the offending field", "[io][spec]") {
  const BadCase cases[] = {
      {"unknown key", [](json& j) { j["chain"][0]["EIx"] = j["chain"][0]["EI"]; j["chain"][0].erase("EI"); },
       "/chain/0/EIx: unknown field (expected type, length, EI, mu, damping_time)"},
      {"unknown top-level key", [](json& j) { j["desing"] = j["design"]; j.erase("design"); },
       "/desing: unknown field (expected name, chain, boundary, sensors, actuators, analysis, design, robustness, response, simulate)"},
      {"unknown joint key", [](json& j) { j["chain"][1]["gain"] = 1; },
       "/chain/1/gain: unknown field (expected type, stiffness, damping, position_gain, velocity_gain, actuated)"},
      {"unknown design key", [](json& j) { j["design"]["order"] = 2; },
       "/design/order: unknown field (expected targets, model_order, tolerance, max_iterations, check_modes, "
       "light_damping, fit, method, stability_margin, max_fit_residual, feedback, observer_targets)"},
      {"unknown design method", [](json& j) { j["design"]["method"] = "newton"; },
       "/design/method: unknown method \"newton\" (expected loop or exact)"},
      {"unknown feedback", [](json& j) { j["design"]["feedback"] = "dynamic"; },
       "/design/feedback: unknown feedback \"dynamic\" (expected static or observer)"},
      {"observer without its targets", [](json& j) { j["design"]["feedback"] = "observer"; },
       "/design/observer_targets: is required with \"feedback\": \"observer\" (the observer's poles, model_order of them)"},
      {"observer targets with static feedback", [](json& j) { j["design"]["observer_targets"] = json::parse("[[-1, 1]]"); },
       "/design/observer_targets: observer targets need \"feedback\": \"observer\""},
      {"observer targets short of the model order",
       [](json& j) {
         j["design"]["feedback"] = "observer";
         j["design"]["observer_targets"] = json::parse("[[-1, 0]]");
       },
       "/design/observer_targets: the observer targets stand for 1 poles (a complex observer target counts with its "
       "conjugate) but model_order is 2"},
      {"right-half-plane observer target",
       [](json& j) {
         j["design"]["feedback"] = "observer";
         j["design"]["observer_targets"] = json::parse("[[0.5, 1]]");
       },
       "/design/observer_targets/0: observer target [0.5,1.0] is in the closed right half plane (observer targets must "
       "have Re s < 0)"},
      {"unknown fit key", [](json& j) { j["design"]["fit"] = {{"points", 3}}; },
       "/design/fit/points: unknown field (expected points_per_eigenvalue, offset, method)"},
      {"position on a joint sensor", [](json& j) { j["sensors"][0]["position"] = 0.0; },
       "/sensors/0/position: unknown field (expected type, element, name)"},
      {"key needing escapes", [](json& j) { j["chain"][0]["a/b~c"] = 1; },
       "/chain/0/a~1b~0c: unknown field (expected type, length, EI, mu, damping_time)"},
      {"string for a number", [](json& j) { j["chain"][0]["EI"] = "1.0"; }, "/chain/0/EI: expected a number, got string"},
      {"null for a number", [](json& j) { j["chain"][2]["mu"] = nullptr; }, "/chain/2/mu: expected a number, got null"},
      {"boolean for a number", [](json& j) { j["chain"][1]["stiffness"] = true; },
       "/chain/1/stiffness: expected a number, got boolean"},
      {"string for a boolean", [](json& j) { j["chain"][1]["actuated"] = "yes"; },
       "/chain/1/actuated: expected true or false, got string"},
      {"object for the chain", [](json& j) { j["chain"] = json::object(); }, "/chain: expected an array, got object"},
      {"number for an element", [](json& j) { j["chain"][1] = 5; }, "/chain/1: expected an object, got number"},
      {"number for a name", [](json& j) { j["name"] = 5; }, "/name: expected a string, got number"},
      {"number for a description", [](json& j) { j["chain"][0]["description"] = 5; },
       "/chain/0/description: expected a string, got number"},
      {"\"NaN\"", [](json& j) { j["chain"][0]["EI"] = "NaN"; },
       "/chain/0/EI: expected a number, got string \"NaN\" (JSON has no NaN or infinity; give a finite number)"},
      {"\"-Infinity\"", [](json& j) { j["chain"][2]["length"] = "-Infinity"; },
       "/chain/2/length: expected a number, got string \"-Infinity\" (JSON has no NaN or infinity; give a finite "
       "number)"},
      {"missing field", [](json& j) { j["chain"][0].erase("mu"); }, "/chain/0/mu: missing field"},
      {"missing type", [](json& j) { j["chain"][0].erase("type"); }, "/chain/0/type: missing field"},
      {"missing chain", [](json& j) { j.erase("chain"); }, "/chain: missing field"},
      {"missing boundary", [](json& j) { j.erase("boundary"); }, "/boundary: missing field"},
      {"missing right boundary", [](json& j) { j["boundary"].erase("right"); }, "/boundary/right: missing field"},
      {"missing link length", [](json& j) { j["chain"][2] = {{"type", "link"}}; }, "/chain/2/length: missing field"},
      {"missing targets", [](json& j) { j["design"].erase("targets"); }, "/design/targets: missing field"},
      {"unknown element type", [](json& j) { j["chain"][2]["type"] = "bem"; },
       "/chain/2/type: unknown element type \"bem\" (expected beam, joint, mass, spring, link or rigid_body)"},
      {"unknown sensor type", [](json& j) { j["sensors"][0]["type"] = "angle"; },
       "/sensors/0/type: unknown sensor type \"angle\" (expected joint_angle, joint_rate, deflection, slope, deflection_rate, slope_rate, moment or shear)"},
      {"unknown actuator type", [](json& j) { j["actuators"][0]["type"] = "torque"; },
       "/actuators/0/type: unknown actuator type \"torque\" (expected joint_torque or point_force)"},
      {"unknown boundary", [](json& j) { j["boundary"]["left"] = "welded"; },
       "/boundary/left: unknown boundary condition \"welded\" (expected clamped, pinned, free or sliding)"},
      {"negative length", [](json& j) { j["chain"][0]["length"] = -0.5; }, "/chain/0/length: must be positive"},
      {"zero length", [](json& j) { j["chain"][2]["length"] = 0; }, "/chain/2/length: must be positive"},
      {"zero EI", [](json& j) { j["chain"][0]["EI"] = 0.0; }, "/chain/0/EI: must be positive"},
      {"negative mu", [](json& j) { j["chain"][2]["mu"] = -1.0; }, "/chain/2/mu: must be positive"},
      {"underflow to zero", [](json& j) { j["chain"][0]["mu"] = json::parse("1e-400"); }, "/chain/0/mu: must be positive"},
      {"negative joint stiffness", [](json& j) { j["chain"][1]["stiffness"] = -1e-6; },
       "/chain/1/stiffness: must be non-negative"},
      {"negative joint damping", [](json& j) { j["chain"][1]["damping"] = -0.1; }, "/chain/1/damping: must be non-negative"},
      {"negative spring stiffness", [](json& j) { j["chain"][1] = {{"type", "spring"}, {"stiffness", -1}}; },
       "/chain/1/stiffness: must be non-negative"},
      {"negative mass", [](json& j) { j["chain"][1] = {{"type", "mass"}, {"mass", -1}}; }, "/chain/1/mass: must be non-negative"},
      {"zero link length", [](json& j) { j["chain"][2] = {{"type", "link"}, {"length", 0}}; }, "/chain/2/length: must be positive"},
      {"rigid body offset beyond its length",
       [](json& j) { j["chain"][2] = {{"type", "rigid_body"}, {"mass", 1}, {"length", 0.1}, {"center_offset", 0.2}}; },
       "/chain/2/center_offset: must not exceed length"},
      {"empty chain", [](json& j) { j["chain"] = json::array(); }, "/chain: a chain needs at least one element"},
      {"sensor on a nonexistent element", [](json& j) { j["sensors"][0]["element"] = 7; },
       "/sensors/0/element: element 7 does not exist"},
      {"sensor on a beam", [](json& j) { j["sensors"][1]["element"] = 0; }, "/sensors/1/element: element 0 is not a joint"},
      {"deflection sensor beyond its beam", [](json& j) { j["sensors"][0] = {{"type", "deflection"}, {"element", 2}, {"position", 0.6}}; },
       "/sensors/0/position: must not exceed the element's length 0.5"},
      {"deflection sensor on a nonexistent element", [](json& j) { j["sensors"][0] = {{"type", "slope"}, {"element", 3}}; },
       "/sensors/0/element: element 3 does not exist (the chain has 3)"},
      {"negative element index", [](json& j) { j["actuators"][0]["element"] = -1; }, "/actuators/0/element: must be at least 0"},
      {"fractional element index", [](json& j) { j["actuators"][0]["element"] = 1.5; },
       "/actuators/0/element: expected an integer, got 1.5"},
      {"actuator on an unactuated joint", [](json& j) { j["chain"][1]["actuated"] = false; },
       "/actuators/0/element: joint 1 is not actuated"},
      {"design without actuators", [](json& j) { j["actuators"] = json::array(); },
       "/actuators: a spec with a design section needs at least one actuator"},
      {"right-half-plane target", [](json& j) { j["design"]["targets"] = json::parse("[[0.35, 0.35]]"); },
       "/design/targets/0: target [0.35,0.35] is in the closed right half plane (targets must have Re s < 0)"},
      {"target on the imaginary axis", [](json& j) { j["design"]["targets"] = json::parse("[[0.0, 1.0]]"); },
       "/design/targets/0: target [0.0,1.0] is in the closed right half plane (targets must have Re s < 0)"},
      {"target at the origin", [](json& j) { j["design"]["targets"] = json::parse("[[0.0, 0.0]]"); },
       "/design/targets/0: a target at the origin is not allowed (targets must have Re s < 0)"},
      {"target and its conjugate", [](json& j) { j["design"]["targets"] = json::parse("[[-1, 1], [-1, -1]]"); },
       "/design/targets/1: repeats target 0 (a complex target already stands for its conjugate)"},
      {"target not [re, im]", [](json& j) { j["design"]["targets"] = json::parse("[[-0.35]]"); },
       "/design/targets/0: expected a complex number [re, im], got an array of 1"},
      {"target a bare number", [](json& j) { j["design"]["targets"] = json::parse("[-0.35]"); },
       "/design/targets/0: expected a complex number [re, im], got number"},
      {"target with a string part", [](json& j) { j["design"]["targets"] = json::parse("[[-0.35, \"x\"]]"); },
       "/design/targets/0/1: expected a number, got string"},
      {"no targets", [](json& j) { j["design"]["targets"] = json::array(); }, "/design/targets: needs at least one target"},
      {"model order too large", [](json& j) { j["design"]["model_order"] = 42; }, "/design/model_order: must be at most 40"},
      {"model order zero", [](json& j) { j["design"]["model_order"] = 0; }, "/design/model_order: must be at least 1"},
      {"odd model order with a pair", [](json& j) { j["design"]["model_order"] = 3; },
       "/design/targets: the targets stand for 2 poles (a complex target counts with its conjugate) but model_order is 3"},
      {"zero tolerance", [](json& j) { j["design"]["tolerance"] = 0; }, "/design/tolerance: must be positive"},
      {"zero iterations", [](json& j) { j["design"]["max_iterations"] = 0; }, "/design/max_iterations: must be at least 1"},
      {"damping ratio above 1", [](json& j) { j["design"]["light_damping"] = 1.5; },
       "/design/light_damping: must be a damping ratio in [0, 1]"},
      {"zero fit offset", [](json& j) { j["design"]["fit"] = {{"offset", 0}}; }, "/design/fit/offset: must be positive"},
      {"zero eigenvalues", [](json& j) { j["analysis"]["eigenvalues"] = 0; }, "/analysis/eigenvalues: must be at least 1"},
      {"too many eigenvalues", [](json& j) { j["analysis"]["eigenvalues"] = 1000000; },
       "/analysis/eigenvalues: must be at most 2000"},
      {"one point per element", [](json& j) { j["analysis"]["points_per_element"] = 1; },
       "/analysis/points_per_element: must be at least 2"},
      {"negative mode shapes", [](json& j) { j["analysis"]["mode_shapes"] = -1; }, "/analysis/mode_shapes: must be at least 0"},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    CHECK(error_of(edited(c.edit)) == c.message);
  }
}

TEST_CASE("JSON-level errors name the field or the origin", "[io][spec]") {
  const std::string good = read_text(kSpecs + "case1_stiff.json");
  SECTION("a number that overflows a double is reported at its field") {
    std::string text = good;
    text.replace(text.find("\"EI\": 1.0"), 9, "\"EI\": 1e999");
    CHECK(error_of(text) == "/chain/0/EI: number '1e999' is out of the range of a double (must be a finite number)");
    std::string big = good;
    big.replace(big.find("\"mu\": 1.0"), 9, "\"mu\": -" + std::string(400, '9'));
    CHECK(starts_with(error_of(big), "/chain/0/mu: number '-999"));
  }
  SECTION("a duplicate key") {
    std::string text = good;
    text.replace(text.find("\"EI\": 1.0"), 9, "\"EI\": 1.0, \"EI\": 2.0");
    CHECK(error_of(text) == "/chain/0/EI: duplicate key");
  }
  SECTION("truncated JSON names the origin and where it stopped") {
    const std::string msg = error_of(good.substr(0, good.find("\"mu\"") + 9), "arm.json");
    CHECK(starts_with(msg, "arm.json: invalid JSON (in /chain/0): line "));
    CHECK(msg.find("unexpected end of input") != std::string::npos);
  }
  SECTION("text that is not JSON, empty text, a top level that is not an object") {
    CHECK(starts_with(error_of("chain: beam, joint, beam", "notes.txt"), "notes.txt: invalid JSON: line 1, column 1: "));
    CHECK(error_of("", "empty.json") == "empty.json: empty document (expected a JSON object)");
    CHECK(error_of(" \n\t ", "blank.json") == "blank.json: empty document (expected a JSON object)");
    CHECK(error_of("[1, 2]", "list.json") == "list.json: expected a JSON object at the top level, got array");
    CHECK(starts_with(error_of(good + "}", "x.json"), "x.json: invalid JSON: line "));
    // bytes that are not UTF-8 are not echoed into the message
    const std::string msg = error_of(std::string("{\"name\": \"\xff\xfe\"}"), "bin.json");
    CHECK(starts_with(msg, "bin.json: invalid JSON (in /name): "));
    for (unsigned char c : msg) CHECK((c >= 0x20 && c < 0x7f));
  }
  SECTION("nesting is bounded") {
    const std::string deep = "{\"chain\": " + std::string(100, '[') + std::string(100, ']') + "}";
    CHECK(starts_with(error_of(deep), "/chain/0/0/0/"));
    CHECK(error_of(deep).find("nested deeper than 64 levels") != std::string::npos);
  }
}

TEST_CASE("load_spec rejects unusable paths, naming them", "[io][spec]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("flexarm_spec_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto message = [](const std::string& path) -> std::string {
    try {
      load_spec(path);
    } catch (const flexarm::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const std::string missing = (dir / "missing.json").string();
  CHECK(message(missing) == missing + ": no such file");
  CHECK(message(dir.string()) == dir.string() + ": is a directory, not a spec file");

  const std::string big = (dir / "big.json").string();
  {
    std::ofstream out(big, std::ios::binary);
    out << "{\"description\": \"" << std::string(SpecLimits::max_file_bytes, 'x') << "\"}";
  }
  CHECK(starts_with(message(big), big + ": is " + std::to_string(fs::file_size(big)) + " bytes, larger than the 16 MiB"));

  const std::string locked = (dir / "locked.json").string();
  std::ofstream(locked) << read_text(kSpecs + "case1_stiff.json");
  fs::permissions(locked, fs::perms::none);
  {
    // Root reads files whatever their permissions (CAP_DAC_OVERRIDE), and the suite runs as
    // root, so the open is done with the file-system uid of `nobody`: a change of fsuid from 0
    // drops the file-system capabilities of this thread (setfsuid(2)), and setting it back to 0
    // restores them (the guard does so even if a REQUIRE throws). For a non-root user the file
    // is unreadable anyway and no fsuid change is made. The directory is made 0755 so that
    // `nobody` can still stat the file: only the open fails.
    fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                             fs::perms::others_exec);
    constexpr uid_t nobody = 65534;
    struct FsuidGuard {
      bool active = ::geteuid() == 0;
      ~FsuidGuard() {
        if (active) ::setfsuid(0);
      }
    } guard;
    if (guard.active) {
      ::setfsuid(nobody);
      REQUIRE(::setfsuid(nobody) == static_cast<int>(nobody));  // setfsuid returns the current fsuid
    }
    const std::string got = message(locked);
    if (guard.active) {
      ::setfsuid(0);
      REQUIRE(::setfsuid(0) == 0);  // the capabilities are back for the rest of the suite
    }
    CHECK(got == locked + ": cannot open: Permission denied");
  }

  // a file error inside the document still starts with the pointer
  const std::string bad = (dir / "bad.json").string();
  std::ofstream(bad) << edited([](json& j) { j["chain"][0]["EI"] = -1; });
  CHECK(message(bad) == "/chain/0/EI: must be positive");
  fs::remove_all(dir);
}

}  // namespace spec_test
