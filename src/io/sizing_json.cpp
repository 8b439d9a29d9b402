// SPDX-License-Identifier: MIT
/// \file
/// \brief Sizing spec parsing (strict, JSON-pointer messages), the study runner, JSON and CSV reports.
#include "flexarm/io/sizing_spec.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <nlohmann/json.hpp>

namespace flexarm {
namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void fail(const std::string& pointer, const std::string& message) {
  throw invalid_argument(pointer + ": " + message);
}

std::string child(const std::string& pointer, const std::string& key) {
  std::string t;
  for (char c : key) t += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return pointer + "/" + t;
}
std::string child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  return out;
}

// ---------------------------------------------------------------------------------------------
// A SAX handler that builds the DOM and tracks the pointer being read, so that duplicate keys,
// numbers overflowing a double (1e999) and excessive nesting are reported at their field.

class DomBuilder {
 public:
  json root;
  std::string error;
  std::string parse_failure;
  int parse_failure_id = 0;
  std::string failure_path;

  bool null() { return put(json(nullptr)); }
  bool boolean(bool v) { return put(json(v)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t& /*text*/) { return put(json(v)); }
  bool string(json::string_t& v) { return put(json(std::move(v))); }
  bool binary(json::binary_t& v) { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t /*n*/) { return open(json::object()); }
  bool start_array(std::size_t /*n*/) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    if (frames_.back().value->contains(k)) {
      error = child(path_to(frames_.size() - 1), k) + ": duplicate key";
      return false;
    }
    frames_.back().key = k;
    return true;
  }
  bool parse_error(std::size_t /*pos*/, const std::string& /*token*/, const nlohmann::detail::exception& ex) {
    parse_failure = ex.what();
    parse_failure_id = ex.id;
    failure_path = path_to(frames_.size());
    return false;
  }

 private:
  struct Frame {
    json* value;
    std::string key;
  };
  std::vector<Frame> frames_;

  std::string path_to(std::size_t depth) const {
    std::string p;
    for (std::size_t i = 0; i < depth; ++i) {
      const auto& f = frames_[i];
      if (f.value->is_object())
        p = child(p, f.key);
      else
        p = child(p, f.value->size() - (i + 1 < frames_.size() ? 1 : 0));
    }
    return p;
  }
  json* place(json&& v) {
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    json& top = *frames_.back().value;
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    json& slot = top[frames_.back().key];
    slot = std::move(v);
    return &slot;
  }
  bool put(json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(json&& container) {
    if (static_cast<int>(frames_.size()) >= SizingSpecLimits::max_nesting) {
      error = (frames_.empty() ? std::string("/") : path_to(frames_.size())) + ": nested deeper than " +
              std::to_string(SizingSpecLimits::max_nesting) + " levels";
      return false;
    }
    json* p = place(std::move(container));
    frames_.push_back({p, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
};

std::string strip_nlohmann_prefix(std::string what) {
  const auto close = what.find("] ");
  if (what.rfind("[json.exception.", 0) == 0 && close != std::string::npos) what = what.substr(close + 2);
  const std::string prefix = "parse error at ";
  if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
  return printable(what);
}

json parse_document(const std::string& text, const std::string& origin) {
  if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }))
    fail(origin, "empty document (expected a JSON object)");
  DomBuilder builder;
  if (json::sax_parse(text, &builder, json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/false))
    return std::move(builder.root);
  if (!builder.error.empty()) throw invalid_argument(builder.error);
  if (builder.parse_failure_id == 406)  // a number that does not fit a double
    fail(builder.failure_path.empty() ? origin : builder.failure_path,
         "number out of the range of a double (must be a finite number)");
  const std::string where = builder.failure_path.empty() ? std::string() : " (in " + builder.failure_path + ")";
  fail(origin, "invalid JSON" + where + ": " + strip_nlohmann_prefix(builder.parse_failure));
}

// ---------------------------------------------------------------------------------------------
// Typed access with pointers.

std::string type_of(const json& j) { return j.is_number() ? "number" : j.type_name(); }

std::string got(const json& j) {
  if (j.is_string()) {
    std::string t;
    for (char c : j.get_ref<const json::string_t&>()) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!t.empty() && (t[0] == '+' || t[0] == '-')) t = t.substr(1);
    if (t == "nan" || t == "inf" || t == "infinity")
      return "got string \"" + printable(j.get<std::string>()) + "\" (JSON has no NaN or infinity; give a finite number)";
  }
  return "got " + type_of(j);
}

double as_number(const json& j, const std::string& pointer) {
  if (!j.is_number()) fail(pointer, "expected a number, " + got(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(pointer, "must be a finite number");
  return v;
}

std::string as_string(const json& j, const std::string& pointer) {
  if (!j.is_string()) fail(pointer, "expected a string, got " + type_of(j));
  return j.get<std::string>();
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

/// A JSON object with a fixed set of allowed keys ("description", a string, is allowed in any).
class Object {
 public:
  Object(const json& j, std::string pointer, std::vector<std::string> allowed)
      : j_(j), pointer_(std::move(pointer)), allowed_(std::move(allowed)) {
    if (!j_.is_object()) fail(pointer_.empty() ? "/" : pointer_, "expected an object, got " + type_of(j_));
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (it.key() == "description") {
        as_string(it.value(), child(pointer_, it.key()));
        continue;
      }
      if (std::find(allowed_.begin(), allowed_.end(), it.key()) == allowed_.end())
        fail(child(pointer_, it.key()), "unknown field (expected " + join(allowed_) + ")");
    }
  }
  std::string at(const std::string& key) const { return child(pointer_, key); }
  const json* find(const std::string& key) const {
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& require(const std::string& key) const {
    const json* v = find(key);
    if (!v) fail(at(key), "missing field");
    return *v;
  }
  double number(const std::string& key) const { return as_number(require(key), at(key)); }
  double number_or(const std::string& key, double fallback) const {
    const json* v = find(key);
    return v ? as_number(*v, at(key)) : fallback;
  }
  std::string string_or(const std::string& key, const std::string& fallback) const {
    const json* v = find(key);
    return v ? as_string(*v, at(key)) : fallback;
  }

 private:
  const json& j_;
  std::string pointer_;
  std::vector<std::string> allowed_;
};

double positive(double v, const std::string& pointer) {
  if (!(v > 0)) fail(pointer, "must be positive");
  return v;
}
double nonnegative(double v, const std::string& pointer) {
  if (!(v >= 0)) fail(pointer, "must be non-negative");
  return v;
}

/// "steel" or {"name", "base", "youngs_modulus", "density", "allowable_stress"}: with a base,
/// the numbers override the built-in's; without one, all three are required.
Material parse_material(const json& j, const std::string& pointer) {
  if (j.is_string()) return material_by_name(j.get<std::string>(), pointer);
  const Object o(j, pointer, {"name", "base", "youngs_modulus", "density", "allowable_stress"});
  Material m;
  const json* base = o.find("base");
  if (base) {
    m = material_by_name(as_string(*base, o.at("base")), o.at("base"));
    m.youngs_modulus = o.number_or("youngs_modulus", m.youngs_modulus);
    m.density = o.number_or("density", m.density);
    m.allowable_stress = o.number_or("allowable_stress", m.allowable_stress);
  } else {
    m.name = "custom";
    m.youngs_modulus = o.number("youngs_modulus");
    m.density = o.number("density");
    m.allowable_stress = o.number("allowable_stress");
  }
  m.name = o.string_or("name", m.name);
  if (m.name.empty()) fail(o.at("name"), "must not be empty");
  positive(m.youngs_modulus, o.at("youngs_modulus"));
  positive(m.density, o.at("density"));
  positive(m.allowable_stress, o.at("allowable_stress"));
  if (!(m.allowable_stress < m.youngs_modulus))
    fail(o.at("allowable_stress"), "must be below youngs_modulus (a strain above 1 is not an elastic design)");
  return m;
}

std::vector<double> parse_values(const json& j, const std::string& pointer, bool allow_zero) {
  if (!j.is_array()) fail(pointer, "expected an array, got " + type_of(j));
  if (j.empty()) fail(pointer, "must not be empty");
  if (j.size() > SizingSpecLimits::max_sweep_values)
    fail(pointer, "has " + std::to_string(j.size()) + " values, more than " +
                      std::to_string(SizingSpecLimits::max_sweep_values));
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = child(pointer, i);
    const double v = as_number(j[i], p);
    allow_zero ? nonnegative(v, p) : positive(v, p);
    out.push_back(v);
  }
  return out;
}

SizingSpec parse_root(const json& j, const std::string& origin) {
  if (!j.is_object()) fail(origin, "expected a JSON object at the top level, got " + type_of(j));
  const Object root(j, "", {"name", "arm", "motion", "stiffness", "sweep", "notes"});
  SizingSpec spec;
  spec.name = as_string(root.require("name"), root.at("name"));
  if (spec.name.empty()) fail(root.at("name"), "must not be empty");
  spec.description = root.string_or("description", "");

  SizingProblem& p = spec.problem;
  {
    const Object arm(root.require("arm"), "/arm",
                     {"length", "payload_mass", "payload_inertia", "inner_radius_ratio", "material", "drive"});
    p.arm.length = positive(arm.number("length"), arm.at("length"));
    p.arm.payload_mass = nonnegative(arm.number("payload_mass"), arm.at("payload_mass"));
    p.arm.payload_inertia = nonnegative(arm.number_or("payload_inertia", 0.0), arm.at("payload_inertia"));
    p.arm.inner_ratio = nonnegative(arm.number_or("inner_radius_ratio", 0.9), arm.at("inner_radius_ratio"));
    if (!(p.arm.inner_ratio < 1)) fail(arm.at("inner_radius_ratio"), "must be below 1 (a tube needs a wall)");
    const json* m = arm.find("material");
    p.arm.link_material = m ? parse_material(*m, arm.at("material")) : materials::steel();
    p.arm.drive_material = p.arm.link_material;
    p.arm.drive_spans = 2;
    if (const json* d = arm.find("drive")) {
      const Object drive(*d, arm.at("drive"), {"material", "spans"});
      if (const json* dm = drive.find("material")) {
        p.arm.drive_material = parse_material(*dm, drive.at("material"));
        spec.drive_follows_link = false;
      }
      if (const json* s = drive.find("spans")) {
        const double v = as_number(*s, drive.at("spans"));
        if (v != std::floor(v) || v < 1 || v > 64) fail(drive.at("spans"), "must be an integer from 1 to 64");
        p.arm.drive_spans = static_cast<int>(v);
      }
    }
  }
  if (const json* mo = root.find("motion")) {
    const Object motion(*mo, "/motion", {"angle", "time"});
    p.angle = positive(motion.number_or("angle", kPi), motion.at("angle"));
    p.time = positive(motion.number_or("time", 1.0), motion.at("time"));
  }
  {
    const Object st(root.require("stiffness"), "/stiffness", {"servo_bandwidth_hz", "alpha", "shoulder_weight"});
    p.servo_bandwidth = 2 * kPi * positive(st.number("servo_bandwidth_hz"), st.at("servo_bandwidth_hz"));
    p.alpha = positive(st.number_or("alpha", 3.0), st.at("alpha"));
    p.shoulder_weight = nonnegative(st.number_or("shoulder_weight", 1.0), st.at("shoulder_weight"));
  }
  if (const json* sw = root.find("sweep")) {
    const Object sweep(*sw, "/sweep", {"lengths", "payload_masses", "materials"});
    SizingSweepSpec s;
    s.lengths = parse_values(sweep.require("lengths"), sweep.at("lengths"), false);
    s.payload_masses = parse_values(sweep.require("payload_masses"), sweep.at("payload_masses"), true);
    if (const json* ms = sweep.find("materials")) {
      const std::string mp = sweep.at("materials");
      if (!ms->is_array()) fail(mp, "expected an array, got " + type_of(*ms));
      if (ms->empty()) fail(mp, "must not be empty");
      if (ms->size() > SizingSpecLimits::max_sweep_materials)
        fail(mp, "more than " + std::to_string(SizingSpecLimits::max_sweep_materials) + " materials");
      for (std::size_t i = 0; i < ms->size(); ++i) s.materials.push_back(parse_material((*ms)[i], child(mp, i)));
    } else {
      s.materials.push_back(p.arm.link_material);
    }
    const std::size_t points = s.lengths.size() * s.payload_masses.size() * s.materials.size();
    if (points > SizingSpecLimits::max_sweep_points)
      fail("/sweep", std::to_string(points) + " points, more than " + std::to_string(SizingSpecLimits::max_sweep_points));
    spec.sweep = std::move(s);
  }
  if (const json* n = root.find("notes")) {
    if (!n->is_object()) fail("/notes", "expected an object of strings, got " + type_of(*n));
    for (auto it = n->begin(); it != n->end(); ++it)
      spec.notes.emplace_back(it.key(), as_string(it.value(), child("/notes", it.key())));
  }
  // every remaining physical check (e.g. allowable stress below E) with its pointer
  p.validate("");
  return spec;
}

// ---------------------------------------------------------------------------------------------
// Writing.

ojson frequency_json(const NaturalFrequency& f) {
  ojson j = ojson::object();
  j["value"] = f.value;
  j["hz"] = f.value / (2 * kPi);
  j["root"] = ojson::array({f.root.real(), f.root.imag()});
  j["certified"] = f.certified;
  return j;
}

ojson problem_json(const SizingProblem& p, bool drive_follows_link) {
  ojson j = ojson::object();
  ojson arm = ojson::object();
  arm["length"] = p.arm.length;
  arm["payload_mass"] = p.arm.payload_mass;
  arm["payload_inertia"] = p.arm.payload_inertia;
  arm["inner_radius_ratio"] = p.arm.inner_ratio;
  ojson m;
  to_json(m, p.arm.link_material);
  arm["material"] = std::move(m);
  ojson drive = ojson::object();
  ojson dm;
  to_json(dm, p.arm.drive_material);
  drive["material"] = std::move(dm);
  drive["follows_link_material"] = drive_follows_link;
  drive["spans"] = p.arm.drive_spans;
  arm["drive"] = std::move(drive);
  j["arm"] = std::move(arm);
  j["motion"] = ojson{{"angle", p.angle}, {"time", p.time}, {"theta_over_T2", p.theta_over_T2()}};
  j["stiffness"] = ojson{{"servo_bandwidth_hz", p.servo_bandwidth / (2 * kPi)},
                         {"alpha", p.alpha},
                         {"shoulder_weight", p.shoulder_weight},
                         {"required_clamped_frequency", p.required_clamped_frequency()},
                         {"required_clamped_frequency_hz", p.required_clamped_frequency() / (2 * kPi)}};
  return j;
}

/// Shortest decimal that reads back to the same double; "nan"/"inf" never appear in our CSV
/// unless a design failed, and are then written as empty fields.
std::string csv_number(double x) {
  if (!std::isfinite(x)) return "";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

SizingSpec parse_sizing_spec(const std::string& text, const std::string& origin) {
  return parse_root(parse_document(text, origin), origin);
}

SizingSpec load_sizing_spec(const std::string& path) {
  namespace fs = std::filesystem;
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    if (text.size() > SizingSpecLimits::max_file_bytes) fail("<stdin>", "input is larger than 16 MiB");
    return parse_sizing_spec(text, "<stdin>");
  }
  if (path.empty()) fail("spec", "no file name given");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail(path, "no such file");
  if (fs::is_directory(st)) fail(path, "is a directory, not a spec file");
  if (!fs::is_regular_file(st)) fail(path, "is not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot determine the file size: " + ec.message());
  if (size > SizingSpecLimits::max_file_bytes) fail(path, "is larger than the 16 MiB limit for a spec");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  if (text.size() > SizingSpecLimits::max_file_bytes) fail(path, "is larger than the 16 MiB limit for a spec");
  return parse_sizing_spec(text, path);
}

SizingProblem sweep_problem(const SizingSpec& spec, const Material& material, double length, double payload_mass) {
  SizingProblem p = spec.problem;
  p.arm.link_material = material;
  if (spec.drive_follows_link) p.arm.drive_material = material;
  p.arm.length = length;
  p.arm.payload_mass = payload_mass;
  return p;
}

bool SizingStudy::ok() const {
  if (design.status != Status::converged) return false;
  for (const auto& family : sweep)
    for (const auto& point : family)
      if (point.result.status != Status::converged) return false;
  return true;
}

SizingStudy run_sizing_study(const SizingSpec& spec, const SizingOptions& options) {
  SizingStudy study;
  study.spec = spec;
  study.design = size_arm(spec.problem, options);
  if (spec.sweep) {
    for (const auto& m : spec.sweep->materials) {
      std::vector<SweepPoint> family;
      for (double L : spec.sweep->lengths)
        for (double mass : spec.sweep->payload_masses)
          family.push_back({m.name, L, mass, size_arm(sweep_problem(spec, m, L, mass), options)});
      study.sweep.push_back(std::move(family));
    }
  }
  return study;
}

void to_json(ojson& j, const Material& m) {
  j = ojson{{"name", m.name},
            {"youngs_modulus", m.youngs_modulus},
            {"density", m.density},
            {"allowable_stress", m.allowable_stress}};
}

void to_json(ojson& j, const SizingResult& r) {
  j = ojson::object();
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  const auto& s = r.strength;
  j["strength"] = ojson{{"radius", s.radius},
                        {"link_mass", s.link_mass},
                        {"joint_inertia", s.joint_inertia},
                        {"torque", s.torque},
                        {"stress", s.stress},
                        {"drive_area", s.drive_area},
                        {"drive_mass", s.drive_mass},
                        {"clamped_frequency", frequency_json(s.clamped_frequency)},
                        {"rigid_drive_frequency", frequency_json(s.rigid_drive_frequency)},
                        {"iterations", s.iterations},
                        {"status", to_string(s.status)}};
  const auto& k = r.stiffness;
  j["stiffness"] = ojson{{"radius", k.radius},
                         {"min_radius", k.min_radius},
                         {"link_mass", k.link_mass},
                         {"drive_stiffness", k.drive_stiffness},
                         {"drive_area", k.drive_area},
                         {"drive_mass", k.drive_mass},
                         {"drive_stress", k.drive_stress},
                         {"drive_strength_governs", k.drive_strength_governs},
                         {"inertia", ojson{{"elbow", k.inertia.elbow},
                                           {"shoulder", k.inertia.shoulder},
                                           {"total", k.inertia.total()}}},
                         {"objective", k.objective},
                         {"joint_inertia", k.joint_inertia},
                         {"clamped_frequency", frequency_json(k.clamped_frequency)},
                         {"frequency_error", k.frequency_error},
                         {"evaluations", k.evaluations},
                         {"status", to_string(k.status)},
                         {"message", k.message}};
  j["speed"] = ojson{{"required_clamped_frequency", r.required_frequency},
                     {"torque", r.torque},
                     {"theta_over_T2_strength", r.theta_over_T2_strength},
                     {"theta_over_T2_stiffness", r.theta_over_T2_stiffness},
                     {"speed_ratio", r.speed_ratio},
                     {"speed_penalty", 1 - r.speed_ratio},
                     {"angle_strength", r.angle_strength},
                     {"angle_stiffness", r.angle_stiffness},
                     {"stiffness_governs", r.stiffness_governs}};
}

void to_json(ojson& j, const SizingStudy& study) {
  j = ojson::object();
  j["name"] = study.spec.name;
  if (!study.spec.description.empty()) j["description"] = study.spec.description;
  j["units"] = "SI: m, kg, s, N, Pa, rad; frequencies in rad/s unless named _hz";
  j["spec"] = problem_json(study.spec.problem, study.spec.drive_follows_link);
  ojson notes = ojson::object();
  for (const auto& [key, text] : study.spec.notes) notes[key] = text;
  j["notes"] = std::move(notes);
  ojson design;
  to_json(design, study.design);
  j["design"] = std::move(design);
  if (study.spec.sweep) {
    ojson sweep = ojson::object();
    sweep["lengths"] = study.spec.sweep->lengths;
    sweep["payload_masses"] = study.spec.sweep->payload_masses;
    ojson families = ojson::array();
    for (std::size_t f = 0; f < study.sweep.size(); ++f) {
      ojson family = ojson::object();
      ojson m;
      to_json(m, study.spec.sweep->materials[f]);
      family["material"] = std::move(m);
      ojson points = ojson::array();
      for (const auto& pt : study.sweep[f]) {
        const auto& r = pt.result;
        points.push_back(ojson{{"length", pt.length},
                               {"payload_mass", pt.payload_mass},
                               {"R_strength", r.strength.radius},
                               {"R_min", r.stiffness.min_radius},
                               {"R_stiffness", r.stiffness.radius},
                               {"drive_mass", r.stiffness.drive_mass},
                               {"torque", r.torque},
                               {"theta_over_T2_strength", r.theta_over_T2_strength},
                               {"theta_over_T2_stiffness", r.theta_over_T2_stiffness},
                               {"speed_ratio", r.speed_ratio},
                               {"clamped_frequency_strength", r.strength.clamped_frequency.value},
                               {"clamped_frequency_stiffness", r.stiffness.clamped_frequency.value},
                               {"status", to_string(r.status)}});
      }
      family["points"] = std::move(points);
      families.push_back(std::move(family));
    }
    sweep["families"] = std::move(families);
    j["sweep"] = std::move(sweep);
  }
  j["status"] = study.ok() ? "converged" : "failed";
}

std::string sizing_report_json(const SizingStudy& study, int indent) {
  ojson j;
  to_json(j, study);
  return j.dump(indent) + "\n";
}

std::string sizing_sweep_csv(const SizingStudy& study) {
  std::ostringstream out;
  out << "material,length,payload_mass,R_strength,R_min,R_stiffness,link_mass_strength,link_mass_stiffness,"
         "drive_area,drive_mass,drive_stiffness,J_strength,J_stiffness,torque,theta_over_T2_strength,"
         "theta_over_T2_stiffness,speed_ratio,angle_stiffness,clamped_frequency_strength,"
         "rigid_drive_frequency_strength,clamped_frequency_stiffness,required_clamped_frequency,status\n";
  auto row = [&](const std::string& material, double L, double m, const SizingResult& r) {
    const double v[] = {L,
                        m,
                        r.strength.radius,
                        r.stiffness.min_radius,
                        r.stiffness.radius,
                        r.strength.link_mass,
                        r.stiffness.link_mass,
                        r.stiffness.drive_area,
                        r.stiffness.drive_mass,
                        r.stiffness.drive_stiffness,
                        r.strength.joint_inertia,
                        r.stiffness.joint_inertia,
                        r.torque,
                        r.theta_over_T2_strength,
                        r.theta_over_T2_stiffness,
                        r.speed_ratio,
                        r.angle_stiffness,
                        r.strength.clamped_frequency.value,
                        r.strength.rigid_drive_frequency.value,
                        r.stiffness.clamped_frequency.value,
                        r.required_frequency};
    out << csv_field(material);
    for (double x : v) out << ',' << csv_number(x);
    out << ',' << to_string(r.status) << '\n';
  };
  for (const auto& family : study.sweep)
    for (const auto& pt : family) row(pt.material, pt.length, pt.payload_mass, pt.result);
  return out.str();
}

}  // namespace flexarm
