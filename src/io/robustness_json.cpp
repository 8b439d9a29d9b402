// SPDX-License-Identifier: MIT
/// \file
/// \brief The "robustness" object of a spec (strict schema, JSON-pointer messages) and the report
/// of a robustness run.
#include "flexarm/io/robustness.hpp"

#include <cstdlib>
#include <limits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "flexarm/io/design_report.hpp"
#include "flexarm/io/report.hpp"
#include "json_reader.hpp"
#include "json_values.hpp"

namespace flexarm {
namespace {

using nlohmann::json;
using namespace io_detail;

constexpr int kMaxPoints = 100000;

/// [low, high] of a range (two numbers), or one number for a fixed value.
std::pair<double, double> parse_range(const json& j, const std::string& p) {
  if (j.is_number()) {
    const double v = as_number(j, p);
    return {v, v};
  }
  if (!j.is_array() || j.size() != 2) fail(p, "expected a range [low, high] or a number, " + got(j));
  const double low = as_number(j[0], child(p, std::size_t(0)));
  const double high = as_number(j[1], child(p, std::size_t(1)));
  if (high < low) fail(p, "the range must have low <= high");
  return {low, high};
}

/// Both ends of a range must make a valid chain: the element's own check, under the range's pointer.
void check_ends(const Chain& chain, std::size_t element, const std::string& field, std::pair<double, double> range,
                const std::string& p) {
  const std::pair<double, const char*> ends[] = {{range.first, "0"}, {range.second, "1"}};
  for (const auto& end : ends) {
    try {
      (void)with_element_parameter(chain, element, field, end.first);
    } catch (const invalid_argument& e) {
      const std::string text = e.what();
      const auto colon = text.find(": ");
      fail(p + (range.first == range.second ? "" : "/" + std::string(end.second)),
           colon == std::string::npos ? text : text.substr(colon + 2));
    }
  }
}

/// "/chain/<i>/<field>" naming a number of an existing element.
std::pair<std::size_t, std::string> parse_parameter(const std::string& pointer, const Chain& chain, const std::string& p) {
  const std::string prefix = "/chain/";
  const auto slash = pointer.find('/', prefix.size());
  if (pointer.compare(0, prefix.size(), prefix) != 0 || slash == std::string::npos || slash == prefix.size())
    fail(p, "expected a JSON pointer /chain/<element>/<field>, got \"" + printable(pointer) + "\"");
  const std::string index = pointer.substr(prefix.size(), slash - prefix.size());
  for (const char c : index)
    if (c < '0' || c > '9') fail(p, "\"" + printable(pointer) + "\": the element index must be a non-negative integer");
  if (index.size() > 9) fail(p, "\"" + printable(pointer) + "\": no such element");
  const auto element = static_cast<std::size_t>(std::strtoul(index.c_str(), nullptr, 10));
  const std::string field = pointer.substr(slash + 1);
  if (element >= chain.size())
    fail(p, "\"" + printable(pointer) + "\": element " + index + " does not exist (the chain has " +
                std::to_string(chain.size()) + ")");
  BasicElement<double> e = chain.element(element);
  if (detail::parameter_slot(e, field) == nullptr)
    fail(p, "\"" + printable(pointer) + "\": a " + element_type_name(e) + " has no number \"" + printable(field) + "\"");
  return {element, field};
}

RobustnessSpec parse_robustness(const json& j, const std::string& p, const Chain& chain) {
  const Object o(j, p, {"payload", "tolerances", "target_tolerance", "bisections", "points"});
  RobustnessSpec r;
  const int points = o.integer_or("points", 11, 2, kMaxPoints);
  r.target_tolerance = o.number_or("target_tolerance", r.target_tolerance);
  check_positive(r.target_tolerance, o.at("target_tolerance"));
  r.bisections = o.integer_or("bisections", r.bisections, 0, 60);
  if (const json* jp = o.find("payload")) {
    const Object po(*jp, o.at("payload"), {"element", "mass", "inertia", "points"});
    const auto element =
        static_cast<std::size_t>(as_integer(po.require("element"), po.at("element"), 0, std::numeric_limits<int>::max()));
    if (element >= chain.size())
      fail(po.at("element"), "element " + std::to_string(element) + " does not exist (the chain has " +
                                 std::to_string(chain.size()) + ")");
    const auto& e = chain.element(element);
    if (!std::holds_alternative<PointMass>(e) && !std::holds_alternative<RigidBody>(e))
      fail(po.at("element"), "the payload must be a mass or rigid_body element, element " + std::to_string(element) +
                                 " is a " + element_type_name(e));
    RobustnessScanSpec<double> scan;
    scan.name = "payload";
    scan.points = po.integer_or("points", points, 2, kMaxPoints);
    const auto mass = parse_range(po.require("mass"), po.at("mass"));
    check_ends(chain, element, "mass", mass, po.at("mass"));
    scan.parameters.push_back({element, "mass", mass.first, mass.second});
    if (const json* ji = po.find("inertia")) {
      const auto inertia = parse_range(*ji, po.at("inertia"));
      check_ends(chain, element, "inertia", inertia, po.at("inertia"));
      scan.parameters.push_back({element, "inertia", inertia.first, inertia.second});
    }
    r.scans.push_back(std::move(scan));
  }
  if (const json* jt = o.find("tolerances")) {
    const std::string tp = o.at("tolerances");
    as_array(*jt, tp);
    for (std::size_t i = 0; i < jt->size(); ++i) {
      const std::string ip = child(tp, i);
      const Object to((*jt)[i], ip, {"parameter", "relative", "range", "points"});
      const auto [element, field] = parse_parameter(to.string("parameter"), chain, to.at("parameter"));
      const double nominal = element_parameter(chain, element, field);
      std::pair<double, double> range;
      if (to.find("relative") && to.find("range")) fail(ip, "give either \"relative\" or \"range\", not both");
      if (const json* jr = to.find("relative")) {
        const double rel = as_number(*jr, to.at("relative"));
        check_nonnegative(rel, to.at("relative"));
        if (rel >= 1) fail(to.at("relative"), "must be below 1 (a fraction of the nominal value)");
        if (nominal == 0) fail(to.at("relative"), "the nominal value is 0: give an absolute \"range\" instead");
        const double a = nominal * (1 - rel), b = nominal * (1 + rel);
        range = {std::min(a, b), std::max(a, b)};
        check_ends(chain, element, field, range, to.at("relative"));
      } else if (const json* jg = to.find("range")) {
        range = parse_range(*jg, to.at("range"));
        check_ends(chain, element, field, range, to.at("range"));
      } else {
        fail(ip, "needs \"relative\" (a fraction of the nominal value) or \"range\" ([low, high])");
      }
      RobustnessScanSpec<double> scan;
      scan.name = "/chain/" + std::to_string(element) + "/" + field;
      scan.points = to.integer_or("points", points, 2, kMaxPoints);
      scan.parameters.push_back({element, field, range.first, range.second});
      r.scans.push_back(std::move(scan));
    }
  }
  if (r.scans.empty()) fail(p, "needs a \"payload\" or at least one entry of \"tolerances\"");
  return r;
}

using J = nlohmann::ordered_json;

J complex_list(const std::vector<complex>& zs) {
  J a = J::array();
  for (const auto& z : zs) a.push_back(complex_json<J>(z));
  return a;
}

J check_json(const ClosedLoopCheck<double>& c) {
  J j;
  const auto& v = c.verdict;
  j["specification_met"] = v.specification_met;
  j["certified"] = v.certified;
  j["targets_met"] = v.targets_met;
  j["stable"] = v.stable;
  j["targets_dominant"] = v.targets_dominant;
  j["worst_damping_ratio"] = number<J>(c.worst_damping_ratio);
  j["smallest_decay_rate"] = number<J>(c.smallest_decay_rate);
  j["dominant_poles"] = complex_list(c.dominant);
  J poles = J::array();
  for (const auto& m : v.modes) {
    J e;
    mode_check_to_json(e, m);
    poles.push_back(e);
  }
  j["poles"] = poles;
  j["certificate"] = {{"found", v.found}, {"counted", v.counted ? J(*v.counted) : J(nullptr)}, {"certified", v.certified}};
  j["failures"] = v.failures;
  return j;
}

J values_json(const std::vector<double>& values) {
  J a = J::array();
  for (double x : values) a.push_back(number<J>(x));
  return a;
}

}  // namespace

RobustnessStudy parse_robustness_study(const std::string& text, const std::string& origin) {
  ArmSpec spec = parse_spec(text, origin);
  const json root = parse_document(text, origin, SpecLimits::max_nesting);
  if (!spec.design) fail("/design", "the robustness command needs a design section (the gains to judge)");
  const auto it = root.find("robustness");
  if (it == root.end()) fail("/robustness", "missing field (the ranges to judge the design over)");
  RobustnessSpec r = parse_robustness(*it, "/robustness", spec.plant.chain());
  return RobustnessStudy{std::move(spec), std::move(r)};
}

RobustnessStudy load_robustness_study(const std::string& path) {
  const std::string text = read_document(path, SpecLimits::max_file_bytes, "spec");
  return parse_robustness_study(text, path == "-" ? "<stdin>" : path);
}

void robustness_report(J& j, const RobustnessResult<double>& result, const std::string& name,
                       const DesignResult<double>& design) {
  j["name"] = name;
  j["all_met"] = result.all_met;
  J d;
  d["status"] = to_string(design.status);
  d["specification_met"] = design.specification_met();
  d["method"] = to_string(design.method);
  d["message"] = design.message;
  j["design"] = d;
  j["joint"] = result.joint;
  j["gains"] = {{"position_gain", result.position_gain}, {"velocity_gain", result.velocity_gain}};
  j["targets"] = complex_list(result.targets);
  j["target_tolerance"] = result.verdict_options.tolerance;
  j["stability_margin"] = result.verdict_options.stability_margin;
  j["light_damping"] = result.verdict_options.light_damping;
  const auto where = [&result](std::optional<int> scan, std::optional<int> point) {
    J w;
    if (!scan || !point) {  // the nominal point
      w["scan"] = nullptr;
      w["point"] = nullptr;
      w["values"] = J::array();
    } else {
      const auto& s = result.scans[static_cast<std::size_t>(*scan)];
      w["scan"] = s.name;
      w["point"] = *point;
      w["values"] = values_json(s.points[static_cast<std::size_t>(*point)].values);
    }
    return w;
  };
  J worst = where(result.worst_damping_scan, result.worst_damping_point);
  worst["value"] = number<J>(result.worst_damping_ratio);
  j["worst_damping_ratio"] = worst;
  J decay = where(result.smallest_decay_scan, result.smallest_decay_point);
  decay["value"] = number<J>(result.smallest_decay_rate);
  j["smallest_decay_rate"] = decay;
  j["nominal"] = check_json(result.nominal);
  J scans = J::array();
  for (const auto& s : result.scans) {
    J js;
    js["name"] = s.name;
    J params = J::array();
    for (const auto& p : s.parameters) params.push_back({{"pointer", p.pointer()}, {"low", p.low}, {"high", p.high}});
    js["parameters"] = params;
    js["all_met"] = s.all_met;
    js["worst_damping_ratio"] = number<J>(s.worst_damping_ratio);
    js["smallest_decay_rate"] = number<J>(s.smallest_decay_rate);
    J changes = J::array();
    for (const auto& c : s.changes) {
      J jc;
      jc["u"] = c.u;
      jc["values"] = values_json(c.values);
      jc["met_below"] = c.met_below;
      jc["u_met"] = c.u_met;
      jc["u_not_met"] = c.u_not_met;
      jc["failures"] = c.failures;
      changes.push_back(jc);
    }
    js["changes"] = changes;
    J points = J::array();
    for (const auto& pt : s.points) {
      J jp;
      jp["u"] = pt.u;
      jp["values"] = values_json(pt.values);
      J body = check_json(pt.check);
      for (auto it = body.begin(); it != body.end(); ++it) jp[it.key()] = std::move(it.value());
      points.push_back(jp);
    }
    js["points"] = points;
    scans.push_back(js);
  }
  j["scans"] = scans;
}

std::string robustness_report_json(const RobustnessResult<double>& result, const std::string& name,
                                   const DesignResult<double>& design, int indent) {
  J j = J::object();
  robustness_report(j, result, name, design);
  return j.dump(indent) + "\n";
}

}  // namespace flexarm
