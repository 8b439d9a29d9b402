// SPDX-License-Identifier: MIT
/// \file
/// \brief The subcommands of flexarm_design; each returns the process exit status
/// (0: success / specification met, 1: ran but specification not met, 2: bad input).
#pragma once

#include <string>
#include <vector>

namespace flexarm::cli {

/// `flexarm_design analyze SPEC.json [options]`: eigenvalues, residuals, mode shapes.
int run_analyze(const std::vector<std::string>& args);
/// `flexarm_design design SPEC.json [options]`: the model-update design loop (sec. 4).
int run_design(const std::vector<std::string>& args);
/// `flexarm_design sizing SPEC.json [options]`: the strength/stiffness sizing study (sec. 2).
int run_sizing(const std::vector<std::string>& args);
/// `flexarm_design robustness SPEC.json [options]`: the designed gains over payload and parameter ranges.
int run_robustness(const std::vector<std::string>& args);
/// `flexarm_design response SPEC.json [options]`: exact and modal G(j omega) over a frequency grid.
int run_response(const std::vector<std::string>& args);
/// `flexarm_design simulate SPEC.json [options]`: the exact time response to the spec's "simulate" input.
int run_simulate(const std::vector<std::string>& args);

}  // namespace flexarm::cli
