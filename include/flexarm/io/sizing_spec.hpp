// SPDX-License-Identifier: MIT
/// \file
/// \brief The sizing spec (sec. 2: strength vs stiffness, Fig. 2-2 sweep) and its JSON report.
/// The schema is documented in docs/sizing.md. Includes nlohmann/json_fwd.hpp only.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexarm/sizing/sizing.hpp"
#include "flexarm/sizing/study.hpp"

namespace flexarm {

/// Limits on what a sizing spec may ask for (a sweep point costs ~40 ms).
struct SizingSpecLimits {
  static constexpr std::size_t max_file_bytes = std::size_t(16) << 20;
  static constexpr int max_nesting = 32;
  static constexpr std::size_t max_sweep_values = 1000;   ///< per axis
  static constexpr std::size_t max_sweep_materials = 16;
  static constexpr std::size_t max_sweep_points = 20000;  ///< lengths x payloads x materials
};

/// The "sweep" section of a sizing spec: the Fig. 2-2 sweep of sizing/study.hpp.
using SizingSweepSpec = SizingSweep;

struct SizingSpec {
  std::string name;
  std::string description;
  /// The headline design (the spec's arm, motion and stiffness requirement).
  SizingProblem problem;
  /// Whether the drive is of the link's material (no "drive/material" given): then a sweep
  /// material replaces both; otherwise the drive keeps its own material.
  bool drive_follows_link = true;
  std::optional<SizingSweepSpec> sweep;
  /// "notes": the spec's own justification of its numbers, echoed into the report.
  std::vector<std::pair<std::string, std::string>> notes;
};

/// Parses a sizing spec from JSON text. Throws flexarm::invalid_argument whose message starts
/// with the JSON pointer of the offending field ("/arm/length: must be positive"), or with
/// `origin` for text that is not JSON. Unknown fields, duplicate keys, non-finite and
/// non-physical values are rejected.
SizingSpec parse_sizing_spec(const std::string& text, const std::string& origin = "spec");

/// Reads and parses a sizing spec file ("-": standard input); unreadable paths, directories and
/// files over 16 MiB are rejected with invalid_argument naming the path.
SizingSpec load_sizing_spec(const std::string& path);

/// The problem of one sweep point of the spec (sizing/study.hpp's sweep_problem).
inline SizingProblem sweep_problem(const SizingSpec& spec, const Material& material, double length, double payload_mass) {
  return sweep_problem(spec.problem, spec.drive_follows_link, material, length, payload_mass);
}

/// What a sizing report holds: the spec and what the study (sizing/study.hpp's
/// sizing_study, run by the caller) computed for it. Data only: the io layer reads and writes.
struct SizingStudy : SizingStudyResult {
  SizingSpec spec;
};

/// The report as pretty JSON text (indent 2; shortest round-trip doubles; non-finite as null).
std::string sizing_report_json(const SizingStudy& study, int indent = 2);
/// The sweep as CSV, one row per (material, length, payload), header first (docs/sizing.md).
std::string sizing_sweep_csv(const SizingStudy& study);

/// ADL serializers (include <nlohmann/json.hpp> to use them).
void to_json(nlohmann::ordered_json& j, const Material& m);
void to_json(nlohmann::ordered_json& j, const SizingResult& r);
void to_json(nlohmann::ordered_json& j, const SizingStudy& study);

}  // namespace flexarm
