// SPDX-License-Identifier: MIT
/// \file
/// \brief `flexarm_design design`: the model-update design loop of sec. 4 on a spec.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "flexarm/design/design_loop.hpp"
#include "flexarm/io/design_report.hpp"
#include "flexarm/io/spec.hpp"

namespace flexarm::cli {

namespace {
std::string pole_text(const complex& z) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f%+.6fj", z.real(), z.imag());
  return buffer;
}
}  // namespace

int run_design(const std::vector<std::string>& args) {
  const std::vector<OptionSpec> options = {
      {"max-iterations", 0, "N", "iteration limit (default: design.max_iterations)"},
      {"tolerance", 0, "X", "|true pole - target| to meet (default: design.tolerance)"},
  };
  const Arguments a = parse_arguments("design", args, options);
  if (a.help()) {
    std::cout << usage("design", "SPEC.json [options]",
                       "Runs the design loop of Book & Majette sec. 4: modal model of the dominant poles\n"
                       "(Lambda, C from mode shapes, B by SVD fit to the exact G(s)), pole placement, output\n"
                       "gains u = -K y (folded into a joint where they feed it its own angle or rate), true\n"
                       "poles of the exact closed loop recomputed, repeated until the true dominant poles\n"
                       "meet the targets. Writes a JSON report (the gain matrix under output_feedback, the\n"
                       "closed loop's mode shapes under mode_shapes, a reference step's summary under\n"
                       "step_response); one progress line per iteration on stderr. Exit status 0 when the\n"
                       "specification is met, 1 when it is not (the report is still written), 2 for bad input.",
                       options);
    return exit_success;
  }
  const ArmSpec spec = load_spec(a.spec_path());
  FLEXARM_CHECK(spec.design.has_value(), "/design", "the spec has no design section");
  DesignSpec d = *spec.design;
  d.max_iterations = a.integer("max-iterations", d.max_iterations, 1, 1000);
  d.tolerance = a.number("tolerance", d.tolerance);
  FLEXARM_CHECK(d.tolerance > 0, "--tolerance", "must be positive");

  DesignRun run{spec.name, d, {}};
  const bool joint_feedback = detail::is_joint_feedback(spec.plant);
  run.result = design<double>(spec.plant, d, [&](const DesignIteration<double>& it) {
    std::ostringstream line;
    line << spec.name << ": iteration " << it.index << ": dominant pole " << pole_text(it.true_poles.back());
    if (d.feedback == FeedbackStructure::observer) line << " (" << it.true_poles.size() << " placed with the observer's)";
    else if (joint_feedback) line << ", kp " << it.position_gain << ", kv " << it.velocity_gain;
    else line << ", |K| " << it.gains.norm();
    line << ", error " << it.error;
    if (it.step < 1) line << ", step " << it.step;
    // static feedback from fewer sensors than states fits no model (the exact pole conditions)
    const bool fitted = d.feedback == FeedbackStructure::observer || spec.plant.outputs() >= d.model_order;
    if (it.index > 0 && fitted) line << ", fit residual " << it.fit_residual;
    note(a, line.str());
  });

  const DesignResult<double>& result = run.result;
  // the closed loop's mode shapes and step summary: for the report only (design() does not pay it)
  run.summary = summarize_design(result);
  write_output(a.output(), to_text(envelope("design", run)));
  note(a, spec.name + ": " + to_string(result.status) + ": " + result.message);
  for (const auto& w : result.warnings) note(a, spec.name + ": warning: " + w);
  // exit 0 only for a closed loop that meets the specification (design/verdict.hpp), not for a
  // loop that merely stopped on its rule
  return result.specification_met() ? exit_success : exit_not_met;
}

}  // namespace flexarm::cli
