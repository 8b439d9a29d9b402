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

#include "json_reader.hpp"

namespace flexarm {
namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr double kPi = 3.14159265358979323846;

using namespace io_detail;  // the strict reader: fail, child, Object, as_number, ...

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
  return parse_root(parse_document(text, origin, SizingSpecLimits::max_nesting), origin);
}

SizingSpec load_sizing_spec(const std::string& path) {
  const std::string text = read_document(path, SizingSpecLimits::max_file_bytes, "spec");
  return parse_sizing_spec(text, path == "-" ? "<stdin>" : path);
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
