// SPDX-License-Identifier: MIT
/// \file
/// \brief `flexarm_design response`: the exact G(j omega) of the spec's plant or of its designed
/// closed loop over a frequency grid, with the modal model's G_n(j omega) beside it.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "flexarm/io/response_spec.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "response_common.hpp"

namespace flexarm::cli {

namespace {

/// The grid of the spec's "response" object with the command line's overrides.
FrequencyGrid frequency_grid(const Arguments& a, const std::optional<FrequencyGrid>& from_spec) {
  const bool override_range = a.has("start") || a.has("stop") || a.has("points") || a.has("spacing");
  if (!override_range) {
    if (!from_spec)
      throw invalid_argument("/response/frequencies: missing field (give the grid in the spec's response object, or --start and --stop)");
    return *from_spec;
  }
  FrequencyGrid g;
  if (from_spec && from_spec->list.empty()) g = *from_spec;
  if (!a.has("start") || !a.has("stop"))
    FLEXARM_CHECK(from_spec && from_spec->list.empty(), a.has("start") ? "--stop" : "--start",
                  "needed (the spec's response object has no frequency range to take it from)");
  g.start = a.number("start", g.start);
  g.stop = a.number("stop", g.stop);
  g.points = a.integer("points", g.points, 2, ResponseSpecLimits::max_frequencies);
  const std::string spacing = a.text("spacing", g.spacing == FrequencyGrid::Spacing::log ? "log" : "linear");
  if (spacing == "log") g.spacing = FrequencyGrid::Spacing::log;
  else if (spacing == "linear") g.spacing = FrequencyGrid::Spacing::linear;
  else throw invalid_argument("--spacing: expected log or linear, got '" + one_line(spacing) + "'");
  if (g.spacing == FrequencyGrid::Spacing::log) FLEXARM_CHECK(g.start > 0, "--start", "must be positive for a log grid");
  else FLEXARM_CHECK(g.start >= 0, "--start", "must be non-negative");
  FLEXARM_CHECK(g.stop > g.start, "--stop", "must be greater than the start");
  validate(g, "frequencies");
  return g;
}

nlohmann::ordered_json numbers(const std::vector<double>& v) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (double x : v) j.push_back(std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr));
  return j;
}

}  // namespace

int run_response(const std::vector<std::string>& args) {
  const std::vector<OptionSpec> options = {
      {"csv", 0, "", "write CSV (one row per frequency) instead of JSON"},
      {"start", 0, "W", "lowest frequency, rad/time (default: response.frequencies.start)"},
      {"stop", 0, "W", "highest frequency, rad/time (default: response.frequencies.stop)"},
      {"points", 0, "N", "frequencies in the grid (default: response.frequencies.points, 200)"},
      {"spacing", 0, "S", "log or linear (default: response.frequencies.spacing, log)"},
      {"loop", 0, "L", "spec (the spec's joint gains) or designed (the closed loop of its design)"},
      {"model-order", 0, "N", "states of the modal model (default: response.model_order, design.model_order, 2)"},
  };
  const Arguments a = parse_arguments("response", args, options);
  if (a.help()) {
    std::cout << usage("response", "SPEC.json [options]",
                       "The frequency response G(j omega) of the spec's sensors to its actuators, exact (the\n"
                       "transfer-matrix model, sec. 3.3.4), and beside it the modal model's G_n(j omega)\n"
                       "(sec. 3.3: the first N certified eigenvalues, C from mode shapes, B fitted by SVD with the\n"
                       "design's fit options) and their relative difference |G_n - G| / |G| per entry. The\n"
                       "grid comes from the spec's \"response\" object (docs/spec_schema.md) or --start/--stop.\n"
                       "--loop designed runs the spec's design first and takes its closed loop. Writes JSON\n"
                       "(real and imaginary parts), or CSV with --csv. Exit status 1 when the eigenvalues of the\n"
                       "modal model could not be certified or the design did not meet its specification.",
                       options);
    return exit_success;
  }
  const ResponseStudy study = load_response_study(a.spec_path());
  const ArmSpec& spec = study.spec;
  const ResponseSpec& r = study.response;
  const FrequencyGrid grid = frequency_grid(a, r.frequencies);
  const ResponseLoop loop = loop_option(a, r.loop);
  const int order = a.integer("model-order", r.model_order, 1, SpecLimits::max_model_order);
  const LoopPlant lp = loop_plant(spec, loop, a);
  const Plant& plant = lp.plant;
  FLEXARM_CHECK(plant.outputs() > 0, "/sensors", "the response command needs at least one sensor");
  FLEXARM_CHECK(plant.inputs() > 0, "/actuators", "the response command needs at least one actuator");

  // the modal model of the first `order` eigenvalues (a conjugate pair cut by the count is completed)
  RootSearchOptions<double> search;
  search.count = order;
  const RootSet<double> roots = find_eigenvalues(plant, search);
  Eigen::VectorXcd lambdas(static_cast<Eigen::Index>(roots.roots.size()));
  for (std::size_t j = 0; j < roots.roots.size(); ++j) lambdas(static_cast<Eigen::Index>(j)) = roots.roots[j].value;
  const ModalModel<double> model = build_modal_model(plant, lambdas, r.fit);

  const std::vector<double> w = grid.values();
  const int p = plant.outputs(), m = plant.inputs(), nw = static_cast<int>(w.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // [entry][frequency], entry = i * m + k
  std::vector<std::vector<double>> exact_re(static_cast<std::size_t>(p * m), std::vector<double>(w.size(), nan)),
      exact_im = exact_re, model_re = exact_re, model_im = exact_re, difference = exact_re;
  std::vector<double> singular;
  double worst = 0;
  for (int f = 0; f < nw; ++f) {
    const complex s(0, w[static_cast<std::size_t>(f)]);
    const auto g = detail::try_transfer_function(plant, s);  // nothing at an eigenvalue on the axis
    if (!g) singular.push_back(w[static_cast<std::size_t>(f)]);
    const ComplexMatrix<double> gn = model.transfer_function(s);
    for (int i = 0; i < p; ++i)
      for (int k = 0; k < m; ++k) {
        const auto e = static_cast<std::size_t>(i * m + k), fi = static_cast<std::size_t>(f);
        model_re[e][fi] = gn(i, k).real();
        model_im[e][fi] = gn(i, k).imag();
        if (!g) continue;
        exact_re[e][fi] = (*g)(i, k).real();
        exact_im[e][fi] = (*g)(i, k).imag();
        const double d = std::abs(gn(i, k) - (*g)(i, k)) / std::abs((*g)(i, k));
        difference[e][fi] = d;
        if (std::isfinite(d)) worst = std::max(worst, d);
      }
  }
  const bool met = roots.certified && (!lp.design || lp.design->specification_met());

  if (a.has("csv")) {
    std::ostringstream csv;
    csv << "omega";
    for (int i = 0; i < p; ++i)
      for (int k = 0; k < m; ++k) {
        const std::string ik = "_" + std::to_string(i) + "_" + std::to_string(k);
        csv << ",exact_re" << ik << ",exact_im" << ik << ",model_re" << ik << ",model_im" << ik << ",relative_difference" << ik;
      }
    csv << "\n";
    for (int f = 0; f < nw; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      csv << csv_number(w[fi]);
      for (std::size_t e = 0; e < exact_re.size(); ++e)
        csv << "," << csv_number(exact_re[e][fi]) << "," << csv_number(exact_im[e][fi]) << "," << csv_number(model_re[e][fi])
            << "," << csv_number(model_im[e][fi]) << "," << csv_number(difference[e][fi]);
      csv << "\n";
    }
    write_output(a.output(), csv.str());
  } else {
    nlohmann::ordered_json body = nlohmann::ordered_json::object();
    body["name"] = spec.name;
    body["loop"] = to_string(loop);
    if (lp.design) body["design"] = design_summary(*lp.design);
    body["sensors"] = nlohmann::ordered_json::array();
    for (const auto& x : plant.sensors()) body["sensors"].push_back(sensor_label(x));
    body["actuators"] = nlohmann::ordered_json::array();
    for (const auto& x : plant.actuators()) body["actuators"].push_back(actuator_label(x));
    body["frequencies"] = numbers(w);
    nlohmann::ordered_json mj = nlohmann::ordered_json::object();
    mj["order"] = lambdas.size();
    mj["eigenvalues"] = nlohmann::ordered_json::array();
    for (int j = 0; j < lambdas.size(); ++j) mj["eigenvalues"].push_back({lambdas(j).real(), lambdas(j).imag()});
    mj["rigid_modes"] = model.rigid_modes;
    mj["fit_residual"] = model.fit_residual;
    mj["fit"] = {{"points_per_eigenvalue", r.fit.points_per_eigenvalue}, {"offset", r.fit.offset}};
    mj["certificate"] = {{"found", roots.found_in_disc},
                         {"counted", roots.counted_in_disc ? nlohmann::ordered_json(*roots.counted_in_disc) : nlohmann::ordered_json(nullptr)},
                         {"radius", roots.radius},
                         {"certified", roots.certified},
                         {"status", to_string(roots.status)},
                         {"message", roots.message}};
    body["model"] = mj;
    body["responses"] = nlohmann::ordered_json::array();
    for (int i = 0; i < p; ++i)
      for (int k = 0; k < m; ++k) {
        const auto e = static_cast<std::size_t>(i * m + k);
        nlohmann::ordered_json rj = nlohmann::ordered_json::object();
        rj["sensor"] = i;
        rj["actuator"] = k;
        rj["exact"] = {{"re", numbers(exact_re[e])}, {"im", numbers(exact_im[e])}};
        rj["model"] = {{"re", numbers(model_re[e])}, {"im", numbers(model_im[e])}};
        rj["relative_difference"] = numbers(difference[e]);
        body["responses"].push_back(rj);
      }
    body["max_relative_difference"] = worst;
    body["singular_frequencies"] = numbers(singular);
    write_output(a.output(), to_text(envelope("response", body)));
  }

  std::ostringstream summary;
  summary << spec.name << ": G(j omega) of the " << to_string(loop) << " loop at " << nw << " frequencies, "
          << p << " x " << m << "; modal model of order " << lambdas.size() << " (fit residual " << model.fit_residual
          << "), max |G_n - G| / |G| " << worst;
  if (!singular.empty()) summary << "; " << singular.size() << " frequencies on an eigenvalue (no exact G there)";
  if (!roots.certified) summary << "; eigenvalues NOT certified: " << roots.message;
  note(a, summary.str());
  return met ? exit_success : exit_not_met;
}

}  // namespace flexarm::cli
