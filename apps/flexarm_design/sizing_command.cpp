// SPDX-License-Identifier: MIT
/// \file
/// \brief `flexarm_design sizing`: strength vs stiffness radius and the speed penalty (sec. 2, Fig. 2-2).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "flexarm/io/sizing_spec.hpp"
#include "flexarm/sizing/study.hpp"

namespace flexarm::cli {

int run_sizing(const std::vector<std::string>& args) {
  const std::vector<OptionSpec> options = {
      {"csv", 0, "FILE", "also write the sweep (Fig. 2-2 data) as CSV to FILE (atomically; \"-\": standard output)"},
      {"no-sweep", 0, "", "size the headline arm only, skipping the spec's sweep"},
  };
  const Arguments a = parse_arguments("sizing", args, options);
  if (a.help()) {
    std::cout << usage("sizing", "SPEC.json [options]",
                       "Sizes the arm of Fig. 2-1 (sec. 2): the strength radius R_strength (root stress\n"
                       "3.7 M / R^3 at the allowable stress under a bang-bang move, theta / T^2 = M / 4J), the\n"
                       "stiffness radius R_stiffness (least total actuator inertia, link and belt drive, whose\n"
                       "clamped-actuator natural frequency from the exact transfer-matrix model reaches alpha x\n"
                       "the servo bandwidth), and the speed penalty: the theta / T^2 the stiffness-limited arm\n"
                       "reaches with the strength-limited arm's actuator. The spec's \"sweep\" over arm length\n"
                       "and payload gives the curves of Fig. 2-2 (--csv; scripts/plot_sizing.py plots them).\n"
                       "The spec is described in docs/sizing.md. Exit status 1 when a design did not converge\n"
                       "or its clamped frequency was not confirmed by the root search.",
                       options);
    return exit_success;
  }
  SizingSpec spec = load_sizing_spec(a.spec_path());
  if (a.has("no-sweep")) spec.sweep.reset();
  const std::string csv = a.text("csv", "");
  if (a.has("csv") && csv.empty()) throw invalid_argument("--csv: needs a file name");
  if (a.has("csv") && !spec.sweep) throw invalid_argument("--csv: the spec has no \"sweep\" to write");
  if (a.has("csv") && csv == "-" && a.output() == "-")
    throw invalid_argument("--csv: standard output already carries the JSON report (give --output FILE)");
  if (a.has("csv") && csv != "-" && csv == a.output())
    throw invalid_argument("--csv: the same file as --output");

  const SizingStudy study{sizing_study(spec.problem, spec.sweep, spec.drive_follows_link), spec};

  write_output(a.output(), to_text(envelope("sizing", study)));
  if (a.has("csv")) write_output(csv, sizing_sweep_csv(study));

  const SizingResult& d = study.design;
  std::ostringstream summary;
  summary << std::setprecision(4) << spec.name << ": R_strength " << d.strength.radius * 1e3 << " mm, R_stiffness "
          << d.stiffness.radius * 1e3 << " mm; theta/T^2 " << d.theta_over_T2_strength << " -> "
          << d.theta_over_T2_stiffness << " rad/s^2 (x" << d.speed_ratio << ")";
  if (study.spec.sweep) {
    std::size_t n = 0;
    for (const auto& f : study.sweep) n += f.size();
    summary << "; sweep of " << n << " designs";
  }
  summary << (study.ok() ? "" : "; NOT all designs converged");
  note(a, summary.str());
  return study.ok() ? exit_success : exit_not_met;
}

}  // namespace flexarm::cli
