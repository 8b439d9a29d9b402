// SPDX-License-Identifier: MIT
/// \file
/// \brief `flexarm_design robustness`: the designed gains over the spec's payload and parameter ranges.
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "flexarm/design/design_loop.hpp"
#include "flexarm/design/robustness.hpp"
#include "flexarm/io/robustness.hpp"

namespace flexarm::cli {

int run_robustness(const std::vector<std::string>& args) {
  const std::vector<OptionSpec> options = {
      {"points", 0, "N", "grid points of every scan (default: each scan's own)"},
      {"target-tolerance", 0, "X", "|root - target| / |target| that still meets a target (default: robustness.target_tolerance)"},
  };
  const Arguments a = parse_arguments("robustness", args, options);
  if (a.help()) {
    std::cout << usage("robustness", "SPEC.json [options]",
                       "Designs the gains as the design command does, then holds them fixed and finds the\n"
                       "closed-loop poles (certified) over the ranges of the spec's \"robustness\" object: the\n"
                       "payload (mass and inertia together) and each parameter tolerance, one at a time. Reports\n"
                       "the verdict at every point, where it changes (bisected between grid points), the worst\n"
                       "damping ratio and the smallest decay rate. Exit status 0 when the specification is met\n"
                       "over every range, 1 when it is not (the report is still written), 2 for bad input.",
                       options);
    return exit_success;
  }
  RobustnessStudy study = load_robustness_study(a.spec_path());
  const int points = a.integer("points", 0, 2, 100000);
  for (auto& scan : study.robustness.scans)
    if (points > 0) scan.points = points;
  study.robustness.target_tolerance = a.number("target-tolerance", study.robustness.target_tolerance);
  FLEXARM_CHECK(study.robustness.target_tolerance > 0, "--target-tolerance", "must be positive");
  const ArmSpec& spec = study.spec;

  const auto designed = design<double>(spec.plant, *spec.design);
  note(a, spec.name + ": design: " + to_string(designed.status) + ": " + designed.message);
  const auto result = robustness(designed, *spec.design, study.robustness);

  nlohmann::ordered_json report = nlohmann::ordered_json::object();
  report["flexarm_version"] = version();
  report["command"] = "robustness";
  robustness_report(report, result, spec.name, designed);
  write_output(a.output(), to_text(report));
  for (const auto& scan : result.scans) {
    std::ostringstream line;
    line << spec.name << ": " << scan.name << ": " << scan.points.size() << " points, "
         << (scan.all_met ? "met at every point" : "not met everywhere") << ", worst damping ratio "
         << scan.worst_damping_ratio;
    for (const auto& c : scan.changes) {
      line << "; verdict changes at";
      for (std::size_t k = 0; k < c.values.size(); ++k) line << " " << scan.parameters[k].pointer() << " = " << c.values[k];
    }
    note(a, line.str());
  }
  return result.all_met ? exit_success : exit_not_met;
}

}  // namespace flexarm::cli
