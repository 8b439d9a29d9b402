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

namespace flexarm {

/// Limits on what a sizing spec may ask for (a sweep point costs ~40 ms).
struct SizingSpecLimits {
  static constexpr std::size_t max_file_bytes = std::size_t(16) << 20;
  static constexpr int max_nesting = 32;
  static constexpr std::size_t max_sweep_values = 1000;   ///< per axis
  static constexpr std::size_t max_sweep_materials = 16;
  static constexpr std::size_t max_sweep_points = 20000;  ///< lengths x payloads x materials
};

/// The Fig. 2-2 sweep: every (length, payload) pair, for each material.
struct SizingSweepSpec {
  std::vector<double> lengths;         ///< m
  std::vector<double> payload_masses;  ///< kg
  std::vector<Material> materials;     ///< link material of each family of curves
};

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

/// The problem of one sweep point.
SizingProblem sweep_problem(const SizingSpec& spec, const Material& material, double length, double payload_mass);

/// Everything `flexarm_design sizing` computes: the headline design and the sweep.
struct SizingStudy {
  SizingSpec spec;
  SizingResult design;
  /// For each sweep material, its points (lengths outer, payloads inner).
  std::vector<std::vector<SweepPoint>> sweep;
  /// Every design converged and was verified by the root search.
  bool ok() const;
};

SizingStudy run_sizing_study(const SizingSpec& spec, const SizingOptions& options = {});

/// The report as pretty JSON text (indent 2; shortest round-trip doubles; non-finite as null).
std::string sizing_report_json(const SizingStudy& study, int indent = 2);
/// The sweep as CSV, one row per (material, length, payload), header first (docs/sizing.md).
std::string sizing_sweep_csv(const SizingStudy& study);

/// ADL serializers (include <nlohmann/json.hpp> to use them).
void to_json(nlohmann::ordered_json& j, const Material& m);
void to_json(nlohmann::ordered_json& j, const SizingResult& r);
void to_json(nlohmann::ordered_json& j, const SizingStudy& study);

}  // namespace flexarm
