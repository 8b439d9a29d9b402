// SPDX-License-Identifier: MIT
/// \file
/// \brief The JSON report of a design run (`flexarm_design design`), documented in
/// docs/spec_schema.md. Includes nlohmann/json_fwd.hpp only.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "flexarm/design/design_loop.hpp"
#include "flexarm/design/design_summary.hpp"

namespace flexarm {

/// What a design report holds: the spec's name, the design specification the status refers
/// to (tolerance, model order, fit), and what design() returned for it.
struct DesignRun {
  std::string name;
  DesignSpec spec;
  DesignResult<double> result;
  /// The closed loop's mode shapes and step summary (summarize_design), written under
  /// `mode_shapes` and `step_response` when present; computed for the report only, not by design().
  std::optional<DesignSummary<double>> summary = std::nullopt;
};

/// The report's body (docs/spec_schema.md), as `flexarm_design design` writes it inside its
/// envelope. Include <nlohmann/json.hpp> to use it.
void to_json(nlohmann::ordered_json& j, const DesignRun& run);

/// One classified closed-loop root (design/verdict.hpp) as the eigenvalue's fields (no
/// residual) and its `placed`, `unstable`, `dominates_targets`, `lightly_damped` flags: the
/// entries of a design report's `higher_modes` and of a robustness check's `poles`.
void mode_check_to_json(nlohmann::ordered_json& j, const ModeCheck<double>& mode);

}  // namespace flexarm
