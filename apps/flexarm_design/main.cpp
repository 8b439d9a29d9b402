// SPDX-License-Identifier: MIT
/// \file
/// \brief flexarm_design: dispatches `analyze | design | sizing | robustness | response | simulate`; a bare spec file means design.
#include <iostream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "flexarm/errors.hpp"

namespace flexarm::cli {

namespace {

std::string general_usage() {
  std::string u = "usage: ";
  u += program_name();
  u += " <command> SPEC.json [options]\n"
       "       flexarm_design SPEC.json [options]      (the design command)\n"
       "       flexarm_design --help | --version\n"
       "\n"
       "Controller design for flexible arms (Book & Majette 1983): exact transfer-matrix models,\n"
       "their eigenvalues, the model-update design loop, and exact frequency and time responses.\n"
       "SPEC.json is described in docs/spec_schema.md; \"-\" reads the spec from standard input.\n"
       "\n"
       "commands:\n"
       "  analyze   eigenvalues (certified count), damping, residuals, mode shapes\n"
       "  design    the model-update design loop of sec. 4 (needs a \"design\" section)\n"
       "  sizing    the strength/stiffness sizing study of sec. 2\n"
       "  robustness  the designed gains over the payload and parameter ranges of the spec\n"
       "  response  exact G(j omega) over a frequency grid, the modal model's beside it (JSON or --csv)\n"
       "  simulate  exact time response to a step, impulse, ramp, smooth move or joint command (JSON or --csv)\n"
       "\n"
       "common options: --output/-o FILE, --quiet/-q, --help/-h; see flexarm_design <command> --help\n"
       "exit status: 0 success, 1 ran but the specification was not met, 2 bad input or error\n";
  return u;
}

int dispatch(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::cerr << general_usage();
    return exit_bad_input;
  }
  const std::string& first = args.front();
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (first == "--help" || first == "-h" || first == "help") {
    std::cout << general_usage();
    return exit_success;
  }
  if (first == "--version" || first == "-V") {
    std::cout << program_name() << " " << version() << "\n";
    return exit_success;
  }
  if (first == "analyze") return run_analyze(rest);
  if (first == "design") return run_design(rest);
  if (first == "sizing") return run_sizing(rest);
  if (first == "robustness") return run_robustness(rest);
  if (first == "response") return run_response(rest);
  if (first == "simulate") return run_simulate(rest);
  // a bare spec (or options followed by one) is the design command; a word that is neither a
  // command nor a plausible spec file is most likely a mistyped command
  const bool looks_like_file = first == "-" || first[0] == '-' || first.find('.') != std::string::npos ||
                               first.find('/') != std::string::npos;
  if (!looks_like_file)
    throw invalid_argument("'" + one_line(first) +
                           "': unknown command (expected analyze, design, sizing, robustness, response or simulate, or a spec file; see " +
                           program_name() + " --help)");
  return run_design(args);
}

}  // namespace
}  // namespace flexarm::cli

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + (argc > 0 ? argc : 0));
  return flexarm::cli::guarded([&] { return flexarm::cli::dispatch(args); });
}
