// SPDX-License-Identifier: MIT
/// \file
/// \brief The "robustness" object of a spec and the JSON report of `flexarm_design robustness`,
/// documented in docs/spec_schema.md. Includes nlohmann/json_fwd.hpp only.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "flexarm/design/design_loop.hpp"
#include "flexarm/design/robustness.hpp"
#include "flexarm/io/spec.hpp"

namespace flexarm {

/// A spec with its "robustness" object.
struct RobustnessStudy {
  ArmSpec spec;
  RobustnessSpec robustness;
};

/// Parses a spec and its "robustness" object (required, as is the "design" section) from JSON
/// text. Bad fields are refused with their JSON pointer ("/robustness/payload/mass/0: must
/// be non-negative").
RobustnessStudy parse_robustness_study(const std::string& text, const std::string& origin = "spec");

/// Reads a spec file ("-": standard input) and parses it as parse_robustness_study does.
RobustnessStudy load_robustness_study(const std::string& path);

/// The report body of a robustness run: the design's outcome, the fixed gains, the nominal
/// point, every scan (points, verdicts, changes of the verdict) and the worst values.
void robustness_report(nlohmann::ordered_json& j, const RobustnessResult<double>& result, const std::string& name,
                       const DesignResult<double>& design);

/// robustness_report as JSON text (doubles as the shortest decimal that reads back exactly).
std::string robustness_report_json(const RobustnessResult<double>& result, const std::string& name,
                                   const DesignResult<double>& design, int indent = 2);

}  // namespace flexarm
