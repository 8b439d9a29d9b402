// SPDX-License-Identifier: MIT
/// \file
/// \brief The JSON report of a design run (`flexarm_design design`), documented in
/// docs/spec_schema.md. Includes nlohmann/json_fwd.hpp only.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "flexarm/design/design_loop.hpp"

namespace flexarm {

/// name: the spec's name; tolerance: the specification the status refers to.
void design_report(nlohmann::ordered_json& j, const DesignResult<double>& result, const std::string& name,
                   const DesignSpec& spec);

}  // namespace flexarm
