// SPDX-License-Identifier: MIT
// The "response" and "simulate" objects of a spec (io/response_spec.hpp, io/simulate_spec.hpp):
// defaults, the grids they describe, and every bad field refused with its JSON pointer.
#include "flexarm/io/simulate_spec.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "flexarm/io/response_spec.hpp"

// a namespace of its own for the unity group (tests/CMakeLists.txt): no name of this file
// meets a name of another file of the group
namespace response_spec_test {

using namespace flexarm;
using nlohmann::json;

namespace {

const std::string kSpecs = std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Table 4-1's case 2 with its design section and a minimal "simulate" object, edited by `edit`.
std::string case2(const std::function<void(json&)>& edit) {
  json j = json::parse(read_file(kSpecs + "case2_flexible.json"));
  j["simulate"] = {{"input", {{"kind", "step"}}}, {"horizon", 5.0}};
  edit(j);
  return j.dump();
}

/// The message of the invalid_argument that `parse` throws on `text` ("" if none is thrown).
template <class F>
std::string error_of(F parse, const std::string& text) {
  try {
    parse(text, "spec.json");
  } catch (const flexarm::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string simulate_error(const std::string& text) { return error_of(parse_simulate_study, text); }
std::string response_error(const std::string& text) { return error_of(parse_response_study, text); }

}  // namespace

TEST_CASE("simulate object: defaults and the time grid", "[io][simulate_spec]") {
  const SimulateStudy s = parse_simulate_study(case2([](json&) {}));
  const SimulateSpec& sim = s.simulate;
  CHECK(sim.input.kind == SimulateInput::Kind::step);
  CHECK(sim.input.actuator == 0);
  CHECK(sim.input.amplitude == 1.0);
  CHECK(sim.outputs.empty());
  CHECK(sim.horizon == 5.0);
  CHECK(sim.points == 201);
  CHECK(sim.poles == 20);
  CHECK(sim.remainder_order == 2);
  CHECK(sim.loop == ResponseLoop::spec);
  const auto t = sim.times();
  REQUIRE(t.size() == 201);
  CHECK(t.front() == 0.0);
  CHECK(t.back() == 5.0);  // the end exactly, not 200 * (5 / 200) rounded
  // equal steps of horizon / (points - 1) = 0.025, to rounding of k * 5 / 200 (a few ulps of 5)
  for (std::size_t k = 1; k < t.size(); ++k) CHECK(std::abs(t[k] - t[k - 1] - 0.025) <= 1e-15);
}

TEST_CASE("simulate object: every field read, extra outputs as sensor objects", "[io][simulate_spec]") {
  const SimulateStudy s = parse_simulate_study(case2([](json& j) {
    j["simulate"] = {{"input", {{"kind", "joint_command"}, {"actuator", 0}, {"amplitude", 0.25}, {"duration", 2.0}}},
                     {"outputs", {{{"type", "deflection"}, {"element", 2}, {"position", 0.5}, {"name", "tip"}},
                                  {{"type", "moment"}, {"element", 0}}}},
                     {"horizon", 30},
                     {"points", 3001},
                     {"poles", 50},
                     {"remainder_order", 4},
                     {"loop", "designed"}};
  }));
  const SimulateSpec& sim = s.simulate;
  CHECK(sim.input.kind == SimulateInput::Kind::joint_command);
  CHECK(sim.input.amplitude == 0.25);
  CHECK(sim.input.duration == 2.0);
  REQUIRE(sim.outputs.size() == 2);
  CHECK(sim.outputs[0].kind == SensorKind::deflection);
  CHECK(sim.outputs[0].element == 2);
  CHECK(sim.outputs[0].position == 0.5);
  CHECK(sim.outputs[0].name == "tip");
  CHECK(sim.outputs[1].kind == SensorKind::moment);
  CHECK(sim.outputs[1].position == 0.0);
  CHECK(sim.horizon == 30.0);
  CHECK(sim.points == 3001);
  CHECK(sim.poles == 50);
  CHECK(sim.remainder_order == 4);
  CHECK(sim.loop == ResponseLoop::designed);
  // the spec itself is unchanged by the object (it is kept out of ArmSpec, as "robustness" is)
  CHECK(s.spec.plant.outputs() == 2);
  const SimulateStudy ramp = parse_simulate_study(case2([](json& j) { j["simulate"]["input"] = {{"kind", "ramp"}, {"slope", -3}}; }));
  CHECK(ramp.simulate.input.kind == SimulateInput::Kind::ramp);
  CHECK(ramp.simulate.input.slope == -3.0);
  const SimulateStudy smooth =
      parse_simulate_study(case2([](json& j) { j["simulate"]["input"] = {{"kind", "smooth_step"}, {"duration", 1.5}}; }));
  CHECK(smooth.simulate.input.duration == 1.5);
}

TEST_CASE("simulate object: each bad field is refused with its JSON pointer", "[io][simulate_spec][errors]") {
  struct Case {
    std::function<void(json&)> edit;
    std::string message;  // the start of the message
  };
  const Case cases[] = {
      {[](json& j) { j["simulate"]["horizon"] = -1; }, "/simulate/horizon: must be positive"},
      {[](json& j) { j["simulate"]["horizon"] = 0; }, "/simulate/horizon: must be positive"},
      {[](json& j) { j["simulate"]["horizon"] = "inf"; }, "/simulate/horizon: expected a number, got string \"inf\""},
      {[](json& j) { j["simulate"].erase("horizon"); }, "/simulate/horizon: missing field"},
      {[](json& j) { j["simulate"]["points"] = 0; }, "/simulate/points: must be at least 2"},
      {[](json& j) { j["simulate"]["points"] = 1; }, "/simulate/points: must be at least 2"},
      {[](json& j) { j["simulate"]["points"] = 2.5; }, "/simulate/points: expected an integer, got 2.5"},
      {[](json& j) { j["simulate"]["poles"] = 0; }, "/simulate/poles: must be at least 1"},
      {[](json& j) { j["simulate"]["remainder_order"] = 9; }, "/simulate/remainder_order: must be at most 8"},
      {[](json& j) { j["simulate"]["loop"] = "closed"; }, "/simulate/loop: unknown loop \"closed\" (expected spec or designed)"},
      {[](json& j) { j["simulate"]["time"] = 1; }, "/simulate/time: unknown field (expected input, outputs, horizon, points, poles, remainder_order, loop)"},
      {[](json& j) { j["simulate"].erase("input"); }, "/simulate/input: missing field"},
      {[](json& j) { j["simulate"]["input"] = {{"amplitude", 1}}; }, "/simulate/input/kind: missing field"},
      {[](json& j) { j["simulate"]["input"] = {{"kind", "sine"}}; }, "/simulate/input/kind: unknown input kind \"sine\""},
      {[](json& j) { j["simulate"]["input"]["actuator"] = 1; }, "/simulate/input/actuator: actuator 1 does not exist (the spec has 1 actuator)"},
      {[](json& j) { j["simulate"]["input"]["actuator"] = -1; }, "/simulate/input/actuator: must be at least 0"},
      {[](json& j) { j["simulate"]["input"]["slope"] = 1; }, "/simulate/input/slope: unknown field (expected kind, actuator, amplitude)"},
      {[](json& j) { j["simulate"]["input"] = {{"kind", "ramp"}, {"amplitude", 1}}; },
       "/simulate/input/amplitude: unknown field (expected kind, actuator, slope)"},
      {[](json& j) { j["simulate"]["input"] = {{"kind", "smooth_step"}}; }, "/simulate/input/duration: missing field"},
      {[](json& j) { j["simulate"]["input"] = {{"kind", "smooth_step"}, {"duration", 0}}; }, "/simulate/input/duration: must be positive"},
      {[](json& j) { j["simulate"]["input"] = {{"kind", "joint_command"}, {"duration", -1}}; },
       "/simulate/input/duration: must be non-negative"},
      {[](json& j) {
         j["actuators"].push_back({{"type", "point_force"}, {"element", 2}, {"position", 0.5}});
         j["simulate"]["input"] = {{"kind", "joint_command"}, {"actuator", 1}};
       },
       "/simulate/input/actuator: a joint command needs a joint torque actuator (actuator 1 is a point force)"},
      {[](json& j) { j["simulate"]["outputs"] = {{{"type", "tip"}, {"element", 2}}}; }, "/simulate/outputs/0/type: unknown sensor type \"tip\""},
      {[](json& j) { j["simulate"]["outputs"] = {{{"type", "joint_angle"}, {"element", 0}}}; },
       "/simulate/outputs/0/element: element 0 is not a joint"},
      {[](json& j) { j["simulate"]["outputs"] = {{{"type", "moment"}, {"element", 9}}}; }, "/simulate/outputs/0/element: element 9 does not exist"},
      {[](json& j) { j["simulate"]["outputs"] = {{"type", "moment"}}; }, "/simulate/outputs: expected an array"},
      {[](json& j) {
         j.erase("design");
         j["simulate"]["loop"] = "designed";
       },
       "/simulate/loop: \"designed\" needs a design section"},
      {[](json& j) { j.erase("simulate"); }, "/simulate: missing field"},
  };
  for (const auto& c : cases) {
    const std::string text = case2(c.edit);
    const std::string message = simulate_error(text);
    INFO(text);
    CHECK(message.rfind(c.message, 0) == 0);
    if (message.rfind(c.message, 0) != 0) INFO(message);
    // every command refuses the spec, not only simulate: parse_spec checks the object too, except
    // for a missing "simulate" object (only the simulate command needs one)
    if (c.message.rfind("/simulate: missing", 0) != 0) {
      std::string spec_message;
      try {
        parse_spec(text, "spec.json");
      } catch (const flexarm::invalid_argument& e) {
        spec_message = e.what();
      }
      CHECK(spec_message == message);
    }
  }
}

TEST_CASE("response object: defaults from the design section, grids in closed form", "[io][response_spec]") {
  SECTION("no response object: model order and fit of the design, no grid") {
    const ResponseStudy r = parse_response_study(case2([](json& j) {
      j["design"]["fit"] = {{"points_per_eigenvalue", 6}, {"offset", 0.01}};
    }));
    CHECK_FALSE(r.response.frequencies.has_value());
    CHECK(r.response.model_order == 2);
    CHECK(r.response.fit.points_per_eigenvalue == 6);
    CHECK(r.response.fit.offset == 0.01);
    CHECK(r.response.loop == ResponseLoop::spec);
  }
  SECTION("a log grid: ends exact, a constant ratio (stop / start)^(1 / (points - 1))") {
    const ResponseStudy r = parse_response_study(case2([](json& j) {
      j["response"] = {{"frequencies", {{"start", 0.01}, {"stop", 1000}, {"points", 101}}}, {"model_order", 4}, {"loop", "designed"}};
    }));
    REQUIRE(r.response.frequencies.has_value());
    CHECK(r.response.model_order == 4);
    CHECK(r.response.loop == ResponseLoop::designed);
    const auto w = r.response.frequencies->values();
    REQUIRE(w.size() == 101);
    CHECK(w.front() == 0.01);
    CHECK(w.back() == 1000.0);
    // 10^(5/100) per step; each value is one pow of a rounded ratio: a few ulps (1e-14 relative)
    for (std::size_t k = 1; k < w.size(); ++k) CHECK(std::abs(w[k] / w[k - 1] / std::pow(10.0, 0.05) - 1) <= 1e-14);
  }
  SECTION("a linear grid from 0 and an explicit list") {
    const ResponseStudy r = parse_response_study(case2([](json& j) {
      j["response"] = {{"frequencies", {{"start", 0}, {"stop", 2}, {"points", 5}, {"spacing", "linear"}}}};
    }));
    CHECK(r.response.frequencies->values() == std::vector<double>{0, 0.5, 1, 1.5, 2});  // exact in binary
    const ResponseStudy l = parse_response_study(case2([](json& j) { j["response"] = {{"frequencies", {3.0, 0.0, 1.5}}}; }));
    CHECK(l.response.frequencies->values() == std::vector<double>{3.0, 0.0, 1.5});  // as given, in order
  }
}

TEST_CASE("response object: each bad field is refused with its JSON pointer", "[io][response_spec][errors]") {
  struct Case {
    std::function<void(json&)> edit;
    std::string message;
  };
  const Case cases[] = {
      {[](json& j) { j["response"] = {{"frequencies", {{"start", 0.1}, {"stop", 10}, {"points", 0}}}}; },
       "/response/frequencies/points: must be at least 2"},
      {[](json& j) { j["response"] = {{"frequencies", {{"start", 0}, {"stop", 10}}}}; }, "/response/frequencies/start: must be positive"},
      {[](json& j) { j["response"] = {{"frequencies", {{"start", -1}, {"stop", 10}, {"spacing", "linear"}}}}; },
       "/response/frequencies/start: must be non-negative"},
      {[](json& j) { j["response"] = {{"frequencies", {{"start", 10}, {"stop", 10}}}}; }, "/response/frequencies/stop: must be greater than start"},
      {[](json& j) { j["response"] = {{"frequencies", {{"start", 1}, {"stop", 10}, {"spacing", "octave"}}}}; },
       "/response/frequencies/spacing: unknown spacing \"octave\" (expected log or linear)"},
      {[](json& j) { j["response"] = {{"frequencies", {{"start", 1}}}}; }, "/response/frequencies/stop: missing field"},
      {[](json& j) { j["response"] = {{"frequencies", {{"start", 1}, {"stop", 2}, {"step", 1}}}}; },
       "/response/frequencies/step: unknown field (expected start, stop, points, spacing)"},
      {[](json& j) { j["response"] = {{"frequencies", json::array()}}; }, "/response/frequencies: needs at least one frequency"},
      {[](json& j) { j["response"] = {{"frequencies", {1.0, -2.0}}}; }, "/response/frequencies/1: must be non-negative"},
      {[](json& j) { j["response"] = {{"model_order", 0}}; }, "/response/model_order: must be at least 1"},
      {[](json& j) { j["response"] = {{"model_order", 41}}; }, "/response/model_order: must be at most 40"},
      {[](json& j) { j["response"] = {{"loop", "open"}}; }, "/response/loop: unknown loop \"open\""},
      {[](json& j) { j["response"] = {{"grid", 1}}; }, "/response/grid: unknown field (expected frequencies, model_order, loop)"},
      {[](json& j) {
         j.erase("design");
         j["response"] = {{"loop", "designed"}};
       },
       "/response/loop: \"designed\" needs a design section"},
  };
  for (const auto& c : cases) {
    const std::string text = case2(c.edit);
    const std::string message = response_error(text);
    INFO(text);
    INFO(message);
    CHECK(message.rfind(c.message, 0) == 0);
  }
}

}  // namespace response_spec_test
