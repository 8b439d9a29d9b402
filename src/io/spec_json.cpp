// SPDX-License-Identifier: MIT
/// \file
/// \brief JSON spec parsing and writing: strict schema checks with JSON-pointer messages.
#include "flexarm/io/spec.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace flexarm {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& pointer, const std::string& message) {
  throw invalid_argument(pointer + ": " + message);
}

/// One reference token of a JSON pointer (RFC 6901: "~" -> "~0", "/" -> "~1").
std::string escape_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string child(const std::string& pointer, const std::string& key) {
  return pointer + "/" + escape_token(key);
}
std::string child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

/// Printable form of bytes from a broken document (messages stay one line of ASCII).
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// ---------------------------------------------------------------------------------------------
// Parsing: a SAX handler that builds the DOM and knows the pointer of the value being read, so
// that a number overflowing to inf (1e999), a duplicate key or excessive nesting is reported at
// its field, not as a bare character offset.

class DomBuilder {
 public:
  json root;
  std::string error;  ///< set when the handler itself stops the parse

  bool null() { return put(json(nullptr)); }
  bool boolean(bool v) { return put(json(v)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t& /*text*/) { return put(json(v)); }
  bool string(json::string_t& v) { return put(json(std::move(v))); }
  bool binary(json::binary_t& v) { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t /*elements*/) { return open(json::object()); }
  bool start_array(std::size_t /*elements*/) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    json& top = *frames_.back().value;
    if (top.contains(k)) {
      error = child(container_path(), k) + ": duplicate key";
      return false;
    }
    frames_.back().key = k;
    frames_.back().pending = true;
    return true;
  }
  bool parse_error(std::size_t /*position*/, const std::string& /*last_token*/, const nlohmann::detail::exception& ex) {
    parse_failure = ex.what();
    parse_failure_id = ex.id;
    failure_path = path();
    return false;
  }

  std::string parse_failure;
  int parse_failure_id = 0;
  std::string failure_path;

  /// Pointer of the value about to be read (of the member whose key was just read, or of the
  /// next element of the innermost array).
  std::string path() const { return path_to(frames_.size()); }

  /// Pointer of the container being read (the innermost open object or array).
  std::string container_path() const { return frames_.empty() ? std::string() : path_to(frames_.size() - 1); }

 private:
  /// Through the first `depth` frames: an outer array's open child is its last element; in the
  /// innermost frame the next value goes at index size(), or is the member whose key was read.
  std::string path_to(std::size_t depth) const {
    std::string p;
    for (std::size_t i = 0; i < depth; ++i) {
      const auto& f = frames_[i];
      if (f.value->is_object()) {
        if (i + 1 == frames_.size() && !f.pending) break;  // between members: the object itself
        p = child(p, f.key);
      } else {
        p = child(p, f.value->size() - (i + 1 < frames_.size() ? 1 : 0));
      }
    }
    return p;
  }

  struct Frame {
    json* value;
    std::string key;
    bool pending = false;  ///< an object's key was read and its value not yet
  };
  std::vector<Frame> frames_;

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
    frames_.back().pending = false;
    json& slot = top[frames_.back().key];
    slot = std::move(v);
    return &slot;
  }
  bool put(json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(json&& container) {
    if (static_cast<int>(frames_.size()) >= SpecLimits::max_nesting) {
      error = (frames_.empty() ? std::string("/") : path()) + ": nested deeper than " +
              std::to_string(SpecLimits::max_nesting) + " levels";
      return false;
    }
    json* p = place(std::move(container));
    frames_.push_back({p, {}, false});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
};

/// nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 5: ..." without
/// the bracketed id and the "parse error at" prefix.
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
  const bool ok = json::sax_parse(text, &builder, json::input_format_t::json, /*strict=*/true,
                                  /*ignore_comments=*/false);
  if (ok) return std::move(builder.root);
  if (!builder.error.empty()) throw invalid_argument(builder.error);
  // 406: a number that does not fit a double (1e999): a schema error at its field
  if (builder.parse_failure_id == 406) {
    std::string what = strip_nlohmann_prefix(builder.parse_failure);
    const auto quote = what.find('\'');
    const std::string number = quote == std::string::npos ? std::string() : what.substr(quote);
    fail(builder.failure_path.empty() ? origin : builder.failure_path,
         "number " + number + " is out of the range of a double (must be a finite number)");
  }
  std::string where;
  if (!builder.failure_path.empty()) where = " (in " + builder.failure_path + ")";
  fail(origin, "invalid JSON" + where + ": " + strip_nlohmann_prefix(builder.parse_failure));
}

// ---------------------------------------------------------------------------------------------
// Typed access with pointers.

std::string type_of(const json& j) {
  if (j.is_number()) return "number";
  return j.type_name();
}

bool looks_like_nonfinite(const std::string& s) {
  std::string t = lower(s);
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t = t.substr(1);
  return t == "nan" || t == "inf" || t == "infinity";
}

std::string got(const json& j) {
  if (j.is_string() && looks_like_nonfinite(j.get_ref<const json::string_t&>()))
    return "got string \"" + printable(j.get_ref<const json::string_t&>()) +
           "\" (JSON has no NaN or infinity; give a finite number)";
  return "got " + type_of(j);
}

double as_number(const json& j, const std::string& pointer) {
  if (!j.is_number()) fail(pointer, "expected a number, " + got(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(pointer, "must be a finite number");
  return v;
}

/// An integer in [lo, hi]; integral floats (2.0) are accepted.
long long as_integer(const json& j, const std::string& pointer, long long lo, long long hi) {
  if (!j.is_number()) fail(pointer, "expected an integer, " + got(j));
  long long v = 0;
  if (j.is_number_unsigned()) {
    const auto u = j.get<json::number_unsigned_t>();
    if (u > static_cast<json::number_unsigned_t>(hi)) fail(pointer, "must be at most " + std::to_string(hi));
    v = static_cast<long long>(u);
  } else if (j.is_number_integer()) {
    v = j.get<json::number_integer_t>();
  } else {
    const double d = j.get<double>();
    if (!std::isfinite(d) || d != std::floor(d)) fail(pointer, "expected an integer, got " + j.dump());
    if (d < static_cast<double>(lo)) fail(pointer, "must be at least " + std::to_string(lo));
    if (d > static_cast<double>(hi)) fail(pointer, "must be at most " + std::to_string(hi));
    v = static_cast<long long>(d);
  }
  if (v < lo) fail(pointer, "must be at least " + std::to_string(lo));
  if (v > hi) fail(pointer, "must be at most " + std::to_string(hi));
  return v;
}

std::string as_string(const json& j, const std::string& pointer) {
  if (!j.is_string()) fail(pointer, "expected a string, got " + type_of(j));
  return j.get<std::string>();
}

bool as_boolean(const json& j, const std::string& pointer) {
  if (!j.is_boolean()) fail(pointer, "expected true or false, got " + type_of(j));
  return j.get<bool>();
}

const json& as_array(const json& j, const std::string& pointer) {
  if (!j.is_array()) fail(pointer, "expected an array, got " + type_of(j));
  return j;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

/// A JSON object with a fixed set of allowed keys; "description" (a string) is allowed in every
/// object for human notes and is not listed in messages.
class Object {
 public:
  Object(const json& j, std::string pointer, std::vector<std::string> allowed)
      : j_(j), pointer_(std::move(pointer)), allowed_(std::move(allowed)) {
    if (!j_.is_object()) fail(pointer_, "expected an object, got " + type_of(j_));
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (it.key() == "description") {
        as_string(it.value(), child(pointer_, it.key()));
        continue;
      }
      if (std::find(allowed_.begin(), allowed_.end(), it.key()) == allowed_.end())
        fail(child(pointer_, it.key()), "unknown field (expected " + join(allowed_) + ")");
    }
  }

  const std::string& pointer() const { return pointer_; }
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
  int integer_or(const std::string& key, int fallback, long long lo, long long hi) const {
    const json* v = find(key);
    return v ? static_cast<int>(as_integer(*v, at(key), lo, hi)) : fallback;
  }
  std::string string(const std::string& key) const { return as_string(require(key), at(key)); }
  std::string string_or(const std::string& key, const std::string& fallback) const {
    const json* v = find(key);
    return v ? as_string(*v, at(key)) : fallback;
  }
  bool boolean_or(const std::string& key, bool fallback) const {
    const json* v = find(key);
    return v ? as_boolean(*v, at(key)) : fallback;
  }

 private:
  const json& j_;
  std::string pointer_;
  std::vector<std::string> allowed_;
};

/// The "type" of an element, sensor or actuator object, checked before its other fields so
/// that the allowed set can depend on it.
std::string type_field(const json& j, const std::string& pointer) {
  if (!j.is_object()) fail(pointer, "expected an object, got " + type_of(j));
  const auto it = j.find("type");
  if (it == j.end()) fail(child(pointer, "type"), "missing field");
  return as_string(*it, child(pointer, "type"));
}

// ---------------------------------------------------------------------------------------------
// The schema.

Element parse_element(const json& j, const std::string& p) {
  const std::string type = type_field(j, p);
  if (type == "beam") {
    const Object o(j, p, {"type", "length", "EI", "mu"});
    return Beam{o.number("length"), o.number("EI"), o.number("mu")};
  }
  if (type == "joint") {
    const Object o(j, p, {"type", "stiffness", "damping", "position_gain", "velocity_gain", "actuated"});
    RotaryJoint r;
    r.stiffness = o.number_or("stiffness", r.stiffness);
    r.damping = o.number_or("damping", r.damping);
    r.position_gain = o.number_or("position_gain", r.position_gain);
    r.velocity_gain = o.number_or("velocity_gain", r.velocity_gain);
    r.actuated = o.boolean_or("actuated", r.actuated);
    return r;
  }
  if (type == "mass") {
    const Object o(j, p, {"type", "mass", "inertia"});
    PointMass m;
    m.mass = o.number_or("mass", m.mass);
    m.inertia = o.number_or("inertia", m.inertia);
    return m;
  }
  if (type == "spring") {
    const Object o(j, p, {"type", "stiffness", "damping"});
    TranslationalSpring s;
    s.stiffness = o.number_or("stiffness", s.stiffness);
    s.damping = o.number_or("damping", s.damping);
    return s;
  }
  if (type == "link") {
    const Object o(j, p, {"type", "length"});
    RigidLink l;
    l.length = o.number("length");  // required: the default 0 is not a valid link
    return l;
  }
  if (type == "rigid_body") {
    const Object o(j, p, {"type", "mass", "inertia", "length", "center_offset"});
    RigidBody b;
    b.mass = o.number_or("mass", b.mass);
    b.inertia = o.number_or("inertia", b.inertia);
    b.length = o.number_or("length", b.length);
    b.center_offset = o.number_or("center_offset", b.center_offset);
    return b;
  }
  fail(child(p, "type"), "unknown element type \"" + printable(type) +
                             "\" (expected beam, joint, mass, spring, link or rigid_body)");
}

std::size_t element_index(const Object& o) {
  return static_cast<std::size_t>(
      as_integer(o.require("element"), o.at("element"), 0, std::numeric_limits<int>::max()));
}

Sensor parse_sensor(const json& j, const std::string& p) {
  const std::string type = type_field(j, p);
  Sensor s;
  if (type == "joint_angle" || type == "joint_rate") {
    const Object o(j, p, {"type", "element", "name"});
    s.kind = type == "joint_angle" ? SensorKind::joint_angle : SensorKind::joint_rate;
    s.element = element_index(o);
    s.name = o.string_or("name", "");
  } else if (type == "deflection" || type == "slope") {
    const Object o(j, p, {"type", "element", "position", "name"});
    s.kind = type == "deflection" ? SensorKind::deflection : SensorKind::slope;
    s.element = element_index(o);
    s.position = o.number_or("position", 0.0);
    s.name = o.string_or("name", "");
  } else {
    fail(child(p, "type"), "unknown sensor type \"" + printable(type) +
                               "\" (expected joint_angle, joint_rate, deflection or slope)");
  }
  return s;
}

Actuator parse_actuator(const json& j, const std::string& p) {
  const std::string type = type_field(j, p);
  Actuator a;
  if (type == "joint_torque") {
    const Object o(j, p, {"type", "element", "name"});
    a.kind = ActuatorKind::joint_torque;
    a.element = element_index(o);
    a.name = o.string_or("name", "");
  } else if (type == "point_force") {
    const Object o(j, p, {"type", "element", "position", "name"});
    a.kind = ActuatorKind::point_force;
    a.element = element_index(o);
    a.position = o.number_or("position", 0.0);
    a.name = o.string_or("name", "");
  } else {
    fail(child(p, "type"), "unknown actuator type \"" + printable(type) + "\" (expected joint_torque or point_force)");
  }
  return a;
}

complex parse_complex(const json& j, const std::string& p) {
  if (!j.is_array()) fail(p, "expected a complex number [re, im], " + got(j));
  if (j.size() != 2)
    fail(p, "expected a complex number [re, im], got an array of " + std::to_string(j.size()));
  return {as_number(j[0], child(p, std::size_t(0))), as_number(j[1], child(p, std::size_t(1)))};
}

/// [re, im] with the shortest decimals that read back exactly (0.35, not 0.34999999999999998).
std::string format_complex(const complex& z) { return json::array({z.real(), z.imag()}).dump(-1, ' ', true); }

DesignSpec parse_design(const json& j, const std::string& p) {
  const Object o(j, p,
                 {"targets", "model_order", "tolerance", "max_iterations", "check_modes", "light_damping", "fit"});
  DesignSpec d;
  d.model_order = o.integer_or("model_order", d.model_order, 1, SpecLimits::max_model_order);

  const std::string tp = o.at("targets");
  const json& targets = as_array(o.require("targets"), tp);
  if (targets.empty()) fail(tp, "needs at least one target");
  int poles = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string ip = child(tp, i);
    const complex t = parse_complex(targets[i], ip);
    if (t == complex(0)) fail(ip, "a target at the origin is not allowed (targets must have Re s < 0)");
    if (t.real() >= 0)
      fail(ip, "target " + format_complex(t) + " is in the closed right half plane (targets must have Re s < 0)");
    for (std::size_t k = 0; k < d.targets.size(); ++k)
      if (d.targets[k] == t || d.targets[k] == std::conj(t))
        fail(ip, "repeats target " + std::to_string(k) +
                     (t.imag() != 0 ? " (a complex target already stands for its conjugate)" : ""));
    d.targets.push_back(t);
    poles += t.imag() != 0 ? 2 : 1;
  }
  if (poles != d.model_order)
    fail(tp, "the targets stand for " + std::to_string(poles) +
                 " poles (a complex target counts with its conjugate) but model_order is " +
                 std::to_string(d.model_order));

  d.tolerance = o.number_or("tolerance", d.tolerance);
  check_positive(d.tolerance, o.at("tolerance"));
  d.max_iterations = o.integer_or("max_iterations", d.max_iterations, 1, SpecLimits::max_iterations);
  d.check_modes = o.integer_or("check_modes", d.check_modes, 0, SpecLimits::max_check_modes);
  d.light_damping = o.number_or("light_damping", d.light_damping);
  check_nonnegative(d.light_damping, o.at("light_damping"));
  FLEXARM_CHECK(d.light_damping <= 1, o.at("light_damping"), "must be a damping ratio in [0, 1]");
  if (const json* f = o.find("fit")) {
    const Object fo(*f, o.at("fit"), {"points_per_eigenvalue", "offset"});
    d.fit.points_per_eigenvalue =
        fo.integer_or("points_per_eigenvalue", d.fit.points_per_eigenvalue, 1, SpecLimits::max_fit_points);
    d.fit.offset = fo.number_or("offset", d.fit.offset);
    check_positive(d.fit.offset, fo.at("offset"));
    FLEXARM_CHECK(d.fit.offset < 1, fo.at("offset"), "must be less than 1 (a fraction of |lambda|)");
  }
  return d;
}

AnalysisOptions parse_analysis(const json& j, const std::string& p) {
  const Object o(j, p, {"eigenvalues", "mode_shapes", "points_per_element"});
  AnalysisOptions a;
  a.eigenvalues = o.integer_or("eigenvalues", a.eigenvalues, 1, SpecLimits::max_eigenvalues);
  a.mode_shapes = o.integer_or("mode_shapes", a.mode_shapes, 0, SpecLimits::max_mode_shapes);
  a.points_per_element = o.integer_or("points_per_element", a.points_per_element,
                                      SpecLimits::min_points_per_element, SpecLimits::max_points_per_element);
  return a;
}

std::string stem_of(const std::string& origin) {
  const std::string s = std::filesystem::path(origin).stem().string();
  return s.empty() ? origin : s;
}

ArmSpec parse_root(const json& root, const std::string& origin) {
  if (!root.is_object()) fail(origin, "expected a JSON object at the top level, got " + type_of(root));
  const Object o(root, "", {"name", "chain", "boundary", "sensors", "actuators", "analysis", "design"});

  const std::string name = o.string_or("name", stem_of(origin));
  const std::string description = o.string_or("description", "");

  const json& jc = as_array(o.require("chain"), "/chain");
  std::vector<Element> elements;
  if (jc.empty()) fail("/chain", "a chain needs at least one element");
  for (std::size_t i = 0; i < jc.size(); ++i) {
    // validated here too (Chain repeats it) so that errors come in document order
    elements.push_back(parse_element(jc[i], child("/chain", i)));
    validate(elements.back(), child("/chain", i));
  }

  const Object bo(o.require("boundary"), "/boundary", {"left", "right"});
  const Boundary left = boundary_from_string(bo.string("left"), "/boundary/left");
  const Boundary right = boundary_from_string(bo.string("right"), "/boundary/right");

  Chain chain(std::move(elements), left, right, "/chain");  // validates: "/chain/2/EI: must be positive"

  std::vector<Sensor> sensors;
  if (const json* js = o.find("sensors")) {
    as_array(*js, "/sensors");
    for (std::size_t i = 0; i < js->size(); ++i) {
      const std::string sp = child("/sensors", i);
      sensors.push_back(parse_sensor((*js)[i], sp));
      validate(sensors.back(), chain, sp);
    }
  }
  std::vector<Actuator> actuators;
  if (const json* ja = o.find("actuators")) {
    as_array(*ja, "/actuators");
    for (std::size_t i = 0; i < ja->size(); ++i) {
      const std::string ap = child("/actuators", i);
      actuators.push_back(parse_actuator((*ja)[i], ap));
      validate(actuators.back(), chain, ap);
    }
  }

  AnalysisOptions analysis;
  if (const json* ja = o.find("analysis")) analysis = parse_analysis(*ja, "/analysis");

  std::optional<DesignSpec> design;
  if (const json* jd = o.find("design")) {
    design = parse_design(*jd, "/design");
    // the model-update loop feeds back measured outputs to actuators (sec. 4.2)
    if (actuators.empty()) fail("/actuators", "a spec with a design section needs at least one actuator");
    if (sensors.empty()) fail("/sensors", "a spec with a design section needs at least one sensor");
  }
  return ArmSpec{name, description, std::move(chain), std::move(sensors), std::move(actuators), analysis,
                 std::move(design)};
}

// ---------------------------------------------------------------------------------------------
// Writing (templated on the JSON type: ordered_json keeps the schema's key order in files).

template <class J>
J complex_json(const complex& z) {
  return J::array({z.real(), z.imag()});
}

template <class J>
J element_json(const Element& e) {
  J j = J::object();
  j["type"] = element_type_name(e);
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Beam>) {
          j["length"] = x.length;
          j["EI"] = x.EI;
          j["mu"] = x.mu;
        } else if constexpr (std::is_same_v<T, RotaryJoint>) {
          j["stiffness"] = x.stiffness;
          j["damping"] = x.damping;
          j["position_gain"] = x.position_gain;
          j["velocity_gain"] = x.velocity_gain;
          j["actuated"] = x.actuated;
        } else if constexpr (std::is_same_v<T, PointMass>) {
          j["mass"] = x.mass;
          j["inertia"] = x.inertia;
        } else if constexpr (std::is_same_v<T, TranslationalSpring>) {
          j["stiffness"] = x.stiffness;
          j["damping"] = x.damping;
        } else if constexpr (std::is_same_v<T, RigidLink>) {
          j["length"] = x.length;
        } else if constexpr (std::is_same_v<T, RigidBody>) {
          j["mass"] = x.mass;
          j["inertia"] = x.inertia;
          j["length"] = x.length;
          j["center_offset"] = x.center_offset;
        }
      },
      e);
  return j;
}

bool is_joint_sensor(SensorKind k) { return k == SensorKind::joint_angle || k == SensorKind::joint_rate; }

}  // namespace

ArmSpec parse_spec(const std::string& text, const std::string& origin) {
  return parse_root(parse_document(text, origin), origin);
}

ArmSpec load_spec(const std::string& path) {
  namespace fs = std::filesystem;
  std::string text;
  if (path == "-") {
    // read at most one byte past the limit: a pipe has no size to check first
    std::vector<char> buffer(1 << 16);
    do {
      std::cin.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      text.append(buffer.data(), static_cast<std::size_t>(std::cin.gcount()));
    } while (std::cin && text.size() <= SpecLimits::max_file_bytes);
    if (std::cin.bad()) fail("<stdin>", "read error");
    if (text.size() > SpecLimits::max_file_bytes) fail("<stdin>", "input is larger than the 16 MiB limit for a spec");
    return parse_spec(text, "<stdin>");
  }
  if (path.empty()) fail("spec", "no file name given");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail(path, "no such file");
  if (fs::is_directory(st)) fail(path, "is a directory, not a spec file");
  if (!fs::is_regular_file(st)) fail(path, "is not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot determine the file size: " + ec.message());
  if (size > SpecLimits::max_file_bytes)
    fail(path, "is " + std::to_string(size) + " bytes, larger than the 16 MiB limit for a spec");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  // the file may have grown between the size check and the read
  if (text.size() > SpecLimits::max_file_bytes) fail(path, "is larger than the 16 MiB limit for a spec");
  return parse_spec(text, path);
}

namespace {

template <class J>
void write_spec(J& j, const ArmSpec& spec) {
  j = J::object();
  j["name"] = spec.name;
  if (!spec.description.empty()) j["description"] = spec.description;
  J chain = J::array();
  for (const auto& e : spec.chain.elements()) chain.push_back(element_json<J>(e));
  j["chain"] = std::move(chain);
  J boundary = J::object();
  boundary["left"] = to_string(spec.chain.left());
  boundary["right"] = to_string(spec.chain.right());
  j["boundary"] = std::move(boundary);
  J sensors = J::array();
  for (const auto& s : spec.sensors) {
    J js = J::object();
    js["type"] = to_string(s.kind);
    js["element"] = s.element;
    if (!is_joint_sensor(s.kind)) js["position"] = s.position;
    if (!s.name.empty()) js["name"] = s.name;
    sensors.push_back(std::move(js));
  }
  j["sensors"] = std::move(sensors);
  J actuators = J::array();
  for (const auto& a : spec.actuators) {
    J ja = J::object();
    ja["type"] = to_string(a.kind);
    ja["element"] = a.element;
    if (a.kind == ActuatorKind::point_force) ja["position"] = a.position;
    if (!a.name.empty()) ja["name"] = a.name;
    actuators.push_back(std::move(ja));
  }
  j["actuators"] = std::move(actuators);
  J analysis = J::object();
  analysis["eigenvalues"] = spec.analysis.eigenvalues;
  analysis["mode_shapes"] = spec.analysis.mode_shapes;
  analysis["points_per_element"] = spec.analysis.points_per_element;
  j["analysis"] = std::move(analysis);
  if (spec.design) {
    const DesignSpec& d = *spec.design;
    J targets = J::array();
    for (const auto& t : d.targets) targets.push_back(complex_json<J>(t));
    J design = J::object();
    design["targets"] = std::move(targets);
    design["model_order"] = d.model_order;
    design["tolerance"] = d.tolerance;
    design["max_iterations"] = d.max_iterations;
    design["check_modes"] = d.check_modes;
    design["light_damping"] = d.light_damping;
    J fit = J::object();
    fit["points_per_eigenvalue"] = d.fit.points_per_eigenvalue;
    fit["offset"] = d.fit.offset;
    design["fit"] = std::move(fit);
    j["design"] = std::move(design);
  }
}

}  // namespace

void to_json(nlohmann::json& j, const ArmSpec& spec) { write_spec(j, spec); }
void to_json(nlohmann::ordered_json& j, const ArmSpec& spec) { write_spec(j, spec); }

std::string spec_to_json(const ArmSpec& spec, int indent) {
  nlohmann::ordered_json j;
  write_spec(j, spec);
  return j.dump(indent) + "\n";
}

}  // namespace flexarm
