// SPDX-License-Identifier: MIT
/// \file
/// \brief `flexarm_design analyze`: eigenvalues with their certificate, and mode shapes.
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "flexarm/analysis/analysis.hpp"
#include "flexarm/io/report.hpp"
#include "flexarm/io/spec.hpp"

namespace flexarm::cli {

int run_analyze(const std::vector<std::string>& args) {
  const std::vector<OptionSpec> options = {
      {"eigenvalues", 'n', "N", "report the first N eigenvalues by |s| (default: analysis.eigenvalues)"},
      {"modes", 'm', "N", "mode shapes of the first N modes (default: analysis.mode_shapes)"},
      {"points", 0, "N", "samples along each beam of a mode shape (default: analysis.points_per_element)"},
  };
  const Arguments a = parse_arguments("analyze", args, options);
  if (a.help()) {
    std::cout << usage("analyze", "SPEC.json [options]",
                       "Finds the eigenvalues of the spec's chain (roots of det P_h(s), eq. 8) by magnitude,\n"
                       "certified by an argument-principle count, with natural frequency |s|, damping ratio\n"
                       "-Re(s)/|s| and residual, and optionally mode shapes (sec. 3.3.3). Writes a JSON report;\n"
                       "exit status 1 when the eigenvalue count could not be certified.",
                       options);
    return exit_success;
  }
  const ArmSpec spec = load_spec(a.spec_path());
  AnalysisOptions o = spec.analysis;
  o.eigenvalues = a.integer("eigenvalues", o.eigenvalues, 1, SpecLimits::max_eigenvalues);
  o.mode_shapes = a.integer("modes", o.mode_shapes, 0, SpecLimits::max_mode_shapes);
  o.points_per_element =
      a.integer("points", o.points_per_element, SpecLimits::min_points_per_element, SpecLimits::max_points_per_element);

  const AnalysisResult result = analyze(spec.plant.chain(), o, spec.name);
  write_output(a.output(), to_text(envelope("analyze", result)));

  std::ostringstream summary;
  summary << spec.name << ": " << result.roots.roots.size() << " eigenvalues";
  if (!result.modes.empty()) summary << ", " << result.modes.size() << " mode shapes";
  summary << "; " << result.roots.message;
  note(a, summary.str());
  return result.roots.certified ? exit_success : exit_not_met;
}

}  // namespace flexarm::cli
