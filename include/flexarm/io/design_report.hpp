// SPDX-License-Identifier: MIT
/// \file
/// \brief The JSON report of a design run (`flexarm_design design`), documented in
/// docs/spec_schema.md. Includes nlohmann/json_fwd.hpp only.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "flexarm/design/design_loop.hpp"

namespace flexarm {

/// What a design report holds: the spec's name, the design specification the status refers
/// to (tolerance, model order, fit), and what design() returned for it.
struct DesignRun {
  std::string name;
  DesignSpec spec;
  DesignResult<double> result;
};

/// The report's body (docs/spec_schema.md), as `flexarm_design design` writes it inside its
/// envelope. Include <nlohmann/json.hpp> to use it.
void to_json(nlohmann::ordered_json& j, const DesignRun& run);

}  // namespace flexarm
