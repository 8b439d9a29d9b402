// SPDX-License-Identifier: MIT
// The B study of issue 12 item 4 (docs/b_matrix_study.md): the SVD fit at several points per
// eigenvalue and offsets against the residue route, through the design loop, on the paper's
// three cases and the two-motor two-link arm. Hidden ([.study]): it prints a table, it does not
// judge. Run: build/x/tests/flexarm_tests "[.study]"   (FLEXARM_STUDY_REPEATS=n: timing runs, default 3)
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "flexarm/design/design_loop.hpp"
#include "flexarm/io/spec.hpp"
#include "flexarm/modal/modal_model.hpp"

using namespace flexarm;

namespace {

struct StudyRow {
  std::string route;
  int iterations = 0;
  std::string status;
  bool met = false;
  double accuracy = 0;  // relative error of the kept iterate's true poles against the targets
  long evaluations = 0;  // exact G evaluations of the B step, over the iterations
  double milliseconds = 0;  // per design (median)
  double fit_residual = 0;  // largest over the iterations
};

/// Exact G evaluations one model update makes, from its modelled eigenvalues and the options
/// (the SVD fit: n points_per_eigenvalue; the residue route: its contours, conjugates mirrored).
/// A sample point or contour turned off another pole would add some; none are expected here.
long update_evaluations(const Plant& plant, const std::vector<complex>& modelled, const FitOptions& fit) {
  if (fit.method == FitMethod::svd) return static_cast<long>(modelled.size()) * fit.points_per_eigenvalue;
  Eigen::VectorXcd lambda(static_cast<int>(modelled.size()));
  std::vector<complex> sorted = modelled;
  std::stable_partition(sorted.begin(), sorted.end(), [](const complex& z) { return z == complex(0); });  // zeros first
  for (std::size_t k = 0; k < sorted.size(); ++k) lambda(static_cast<int>(k)) = sorted[k];
  const double zero_scale = detail::mode_count_frequency(detail::beta_growth(plant.chain()), 1.0);
  const bool zeros = std::count(sorted.begin(), sorted.end(), complex(0)) > 0;
  // the zeros are rigid-body pairs when the model has them; the geometry needs only whether c_{-2} is wanted
  const bool jordan = zeros && build_modal_model(plant, lambda, fit).rigid_modes > 0;
  return detail::residue_geometry<double>(lambda, fit.offset, fit.contour_points, zero_scale, jordan).evaluations();
}

StudyRow run(const Plant& plant, DesignSpec spec, const FitOptions& fit, const std::string& route, int repeats) {
  spec.fit = fit;
  StudyRow row;
  row.route = route;
  std::vector<double> times;
  DesignResult<double> result;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    result = design(plant, spec);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  row.milliseconds = times[times.size() / 2];
  row.iterations = static_cast<int>(result.iterations.size()) - 1;
  row.status = to_string(result.status);
  row.met = result.specification_met();
  row.accuracy = result.iterations[0].relative_error;
  for (const auto& it : result.iterations) row.accuracy = std::min(row.accuracy, it.relative_error);
  // the plant each update modelled: the first is the plant as given, whose zeros (if any) are
  // rigid-body pairs; the others are closed loops, whose modelled poles are off 0
  for (std::size_t k = 1; k < result.iterations.size(); ++k) {
    row.evaluations += update_evaluations(plant, result.iterations[k].model_poles, fit);
    row.fit_residual = std::max(row.fit_residual, result.iterations[k].fit_residual);
  }
  return row;
}

/// Median time of one exact G evaluation of the plant at a point near its first targets (ms).
double g_milliseconds(const Plant& plant, const complex& s) {
  std::vector<double> times;
  for (int r = 0; r < 7; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 50; ++k) (void)transfer_function(plant, s * (1.0 + 1e-3 * k));
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / 50);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

TEST_CASE("B study: SVD fit (points per eigenvalue, offset) against the residue route, through the design loop", "[.study]") {
  const char* env = std::getenv("FLEXARM_STUDY_REPEATS");
  const int repeats = env ? std::max(1, std::atoi(env)) : 3;
  const std::vector<std::string> specs{"case1_stiff", "case2_flexible", "case3_floppy", "two_link_two_motors"};
  for (const auto& name : specs) {
    const ArmSpec arm = load_spec(std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/" + name + ".json");
    REQUIRE(arm.design);
    const double g_ms = g_milliseconds(arm.plant, arm.design->targets[0]);
    std::printf("\n### %s (model order %d, %d sensors, %d actuators; one exact G evaluation %.4f ms)\n\n", name.c_str(),
                arm.design->model_order, arm.plant.outputs(), arm.plant.inputs(), g_ms);
    std::printf("| route | iterations | status | spec met | accuracy | G evaluations | B-step time (ms) | design time (ms) | largest fit residual |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    std::vector<StudyRow> rows;
    for (const double offset : {1e-4, 1e-3, 1e-2, 0.1}) {
      for (const int points : {1, 2, 4, 8}) {
        FitOptions fit;
        fit.points_per_eigenvalue = points;
        fit.offset = offset;
        char label[64];
        std::snprintf(label, sizeof label, "svd, %d pt, offset %g", points, offset);
        rows.push_back(run(arm.plant, *arm.design, fit, label, repeats));
      }
      FitOptions fit;
      fit.method = FitMethod::residue;
      fit.offset = offset;
      char label[64];
      std::snprintf(label, sizeof label, "**residue**, offset %g", offset);
      rows.push_back(run(arm.plant, *arm.design, fit, label, repeats));
    }
    for (const auto& r : rows)
      std::printf("| %s | %d | %s | %s | %.1e | %ld | %.2f | %.1f | %.1e |\n", r.route.c_str(), r.iterations, r.status.c_str(),
                  r.met ? "yes" : "no", r.accuracy, r.evaluations, static_cast<double>(r.evaluations) * g_ms, r.milliseconds,
                  r.fit_residual);
    std::fflush(stdout);
  }
}
