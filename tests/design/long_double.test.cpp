// SPDX-License-Identifier: MIT
// The core in long double (issue 16, issue 10 item 8): Table 4-2's flexible case
// (examples/specs/case2_flexible.json) designed in double and in long double, and the building
// blocks of the design (transfer_function, mode_shape, build_modal_model, place_poles) compared
// across the two scalars. Long double (x87, eps 1.1e-19) is ~2000 times finer than double, so
// it is the reference: each difference below is the double result's own error.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/design/design_loop.hpp"
#include "flexarm/io/spec.hpp"
#include "support/first_roots.hpp"
#include "support/scalar_cast.hpp"

using namespace flexarm;
using flexarm::testing::plant_cast;

namespace {
using ld = long double;
using cld = std::complex<long double>;
const ld kEpsLong = std::numeric_limits<ld>::epsilon();

ArmSpec flexible_case() { return load_spec(std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/case2_flexible.json"); }

BasicDesignSpec<ld> design_spec_cast(const DesignSpec& d) {
  BasicDesignSpec<ld> out;
  for (const auto& t : d.targets) out.targets.push_back(cld(t.real(), t.imag()));
  out.model_order = d.model_order;
  out.tolerance = ld(d.tolerance);
  out.max_iterations = d.max_iterations;
  out.check_modes = d.check_modes;
  out.light_damping = ld(d.light_damping);
  out.fit.points_per_eigenvalue = d.fit.points_per_eigenvalue;
  out.fit.offset = ld(d.fit.offset);
  out.method = d.method;
  out.stability_margin = ld(d.stability_margin);
  out.max_fit_residual = ld(d.max_fit_residual);
  out.max_step_halvings = d.max_step_halvings;
  out.stall_iterations = d.stall_iterations;
  out.max_output_condition = ld(d.max_output_condition);
  return out;
}

cld to_ld(const complex& z) { return {z.real(), z.imag()}; }
double distance(const complex& a, const cld& b) { return static_cast<double>(std::abs(to_ld(a) - b)); }

// The upper dominant pole of the chain with joint gains kp, kv, in long double: the root
// nearest the target (as the loop tracks it).
cld dominant_pole(const BasicPlant<ld>& plant, ld kp, ld kv, const cld& target) {
  RootSearchOptions<ld> options;
  options.count = 4;
  const auto roots = find_eigenvalues(plant.with_joint_gains(1, kp, kv).chain(), options);
  cld best = roots.roots.front().value;
  for (const auto& r : roots.roots)
    if (std::abs(r.value - target) < std::abs(best - target)) best = r.value;
  return best;
}
}  // namespace

TEST_CASE("Table 4-2 flexible case in long double: the iterations and gains of double, certified", "[design][long_double]") {
  const ArmSpec spec = flexible_case();
  REQUIRE(spec.design.has_value());
  const auto d = design(spec.plant, *spec.design);
  const BasicPlant<ld> plant_l = plant_cast<ld>(spec.plant);
  const auto l = design(plant_l, design_spec_cast(*spec.design));
  INFO("double: " << d.message << "; long double: " << l.message);
  REQUIRE(d.status == Status::converged);
  REQUIRE(l.status == Status::converged);
  // the same iterations: iteration 0 and the paper's 5
  CHECK(l.iterations.size() == d.iterations.size());
  CHECK(l.iterations.size() == 6);
  for (std::size_t i = 0; i < d.iterations.size() && i < l.iterations.size(); ++i)
    std::printf("long double vs double, iteration %zu: |pole difference| %.2e, kp %.2e, kv %.2e\n", i,
                distance(d.iterations[i].true_poles.back(), l.iterations[i].true_poles.back()),
                std::abs(static_cast<double>(l.iterations[i].position_gain) - d.iterations[i].position_gain),
                std::abs(static_cast<double>(l.iterations[i].velocity_gain) - d.iterations[i].velocity_gain));

  // The gains. The dominant pole p is a smooth function of the gains k = (kp, kv) with a 2x2
  // real Jacobian J (computed here independently of the loop: central differences of the
  // long-double root search, step 1e-6 relative, O(h^2) = 1e-12 error). Each run's last true
  // pole is p(k) plus its root search's error: at most 450 eps_d |p| in double (the closed-form
  // bound of closed_forms.test.cpp), nothing visible in long double. So to first order
  // k_d - k_l = J^-1 (p_d - p_l - r_d), |k_d - k_l| <= |J^-1| (|p_d - p_l| + 450 eps_d |t|):
  // the double gains must agree with the long double ones as closely as double's root search
  // can tell them apart. (The loop's stopping rule alone allows |J^-1| 2e-6 |t|: 7 orders more.)
  const cld target = l.targets.back().imag() > 0 ? l.targets.back() : l.targets.front();
  const ld kp = l.position_gain, kv = l.velocity_gain;
  const ld hp = ld(1e-6) * std::abs(kp), hv = ld(1e-6) * std::abs(kv);
  const cld dp = (dominant_pole(plant_l, kp + hp, kv, target) - dominant_pole(plant_l, kp - hp, kv, target)) / (2 * hp);
  const cld dv = (dominant_pole(plant_l, kp, kv + hv, target) - dominant_pole(plant_l, kp, kv - hv, target)) / (2 * hv);
  Eigen::Matrix<ld, 2, 2> jacobian;
  jacobian << dp.real(), dv.real(), dp.imag(), dv.imag();
  Eigen::JacobiSVD<Eigen::Matrix<ld, 2, 2>> svd(jacobian);
  const ld inverse_norm = 1 / svd.singularValues()(1);
  const double pole_gap = distance(d.iterations.back().true_poles.back(), l.iterations.back().true_poles.back());
  const double bound =
      static_cast<double>(inverse_norm) * (pole_gap + 450 * std::numeric_limits<double>::epsilon() * static_cast<double>(std::abs(target)));
  const double dkp = std::abs(static_cast<double>(kp) - d.position_gain);
  const double dkv = std::abs(static_cast<double>(kv) - d.velocity_gain);
  std::printf("long double vs double: final |dkp| %.2e, |dkv| %.2e (kp %.6f, kv %.6f); |p_d - p_l| %.2e; bound "
              "|J^-1| (|p_d - p_l| + 450 eps |t|) = %.2e (|J^-1| %.3f)\n",
              dkp, dkv, static_cast<double>(kp), static_cast<double>(kv), pole_gap, bound, static_cast<double>(inverse_norm));
  CHECK(std::hypot(dkp, dkv) <= bound);
  // the long double run's closed loop: certified roots, specification met
  CHECK(l.verdict.certified);
  CHECK(l.higher_modes_certified());
  CHECK(l.specification_met());
  CHECK(l.dominant_placed);
}

TEST_CASE("the design's building blocks in long double agree with double", "[design][long_double]") {
  // the flexible case's plant with gains near its design's (exact in both scalars)
  const ArmSpec spec = flexible_case();
  const Plant plant_d = spec.plant.with_joint_gains(1, 0.9, 0.75);
  const BasicPlant<ld> plant_l = plant_cast<ld>(plant_d);

  // transfer_function. The double G is the block system's LU solution; at these |s| (<= 40:
  // |beta| <= 3.2 per beam, pieces of |beta| <= 1.5) the pieces' entries carry ~|beta| eps and
  // the banded LU a few eps (measured 1.1 eps): 450 eps, the closed-form tests' margin of 100
  // over a few eps. The long-double G is 2000 times finer. The rate output is s times the angle
  // of the same solve: one rounding of the scalar.
  double worst_g = 0, worst_rate = 0;
  for (const complex s : {complex(0.2, 1.0), complex(-0.5, 7.0), complex(0.0, 40.0)}) {
    const auto gd = transfer_function(plant_d, s);
    const auto gl = transfer_function(plant_l, to_ld(s));
    for (int i = 0; i < gd.rows(); ++i)
      worst_g = std::max(worst_g, distance(gd(i, 0), gl(i, 0)) / static_cast<double>(std::abs(gl(i, 0))));
    worst_rate = std::max(worst_rate, static_cast<double>(std::abs(gl(1, 0) - to_ld(s) * gl(0, 0)) / (kEpsLong * std::abs(gl(1, 0)))));
  }
  std::printf("long double vs double: transfer_function %.2e relative; rate - s angle %.2f eps\n", worst_g, worst_rate);
  CHECK(worst_g <= 450 * std::numeric_limits<double>::epsilon());
  CHECK(worst_rate <= 4);

  // the dominant pair: a simple root of D to a few eps of the scalar (closed_forms.test.cpp:
  // 450 eps of double)
  const auto lambda_d = flexarm::testing::first_roots(plant_d.chain(), 2);
  const auto lambda_l = flexarm::testing::first_roots(plant_l.chain(), 2);
  const double root_diff = distance(lambda_d(1), lambda_l(1)) / static_cast<double>(std::abs(lambda_l(1)));
  CHECK(root_diff <= 450 * std::numeric_limits<double>::epsilon());

  // mode_shape. The long-double null vector's residual is at its rounding (measured 0.3 eps;
  // the double test's 1e-12 is 4500 eps, here 450 eps of long double). The double shape differs from it by the eigenvalue's error over
  // the relative gap to the next mode (>= 1 here: the next pair is 3x farther) plus its own
  // residual times the inverse iteration's amplification (~1/gap); 100 covers both constants.
  const auto shape_d = mode_shape(plant_d.chain(), lambda_d(1), 21);
  const auto shape_l = mode_shape(plant_l.chain(), lambda_l(1), 21);
  REQUIRE(shape_d.samples.size() == shape_l.samples.size());
  double worst_shape = 0;
  for (std::size_t k = 0; k < shape_d.samples.size(); ++k)
    for (int c = 0; c < 2; ++c)  // -w and psi; the shape is normalised by its largest |w|
      worst_shape = std::max(worst_shape, distance(shape_d.samples[k].state(c), shape_l.samples[k].state(c)));
  const double shape_bound = 100 * (root_diff + shape_d.residual);
  std::printf("long double vs double: root %.2e, mode shape %.2e (bound %.2e); residual double %.2e, long double %.1f eps\n",
              root_diff, worst_shape, shape_bound, shape_d.residual, static_cast<double>(shape_l.residual / kEpsLong));
  CHECK(static_cast<double>(shape_l.residual) <= 450 * static_cast<double>(kEpsLong));
  CHECK(worst_shape <= shape_bound);

  // build_modal_model. The fit's bias (offset^2, several_inputs.test.cpp) is the same in both
  // scalars; what differs is the double rounding: G at the sample points (450 eps relative, as
  // above, 1e3 times larger at 1e-3 |lambda| from a pole where G ~ 1 / (s - lambda) is
  // ill-conditioned in lambda: the root's error over the offset) and the least-squares solve,
  // amplified by cond(X) of the fit's matrix (rebuilt here from C and the sample points:
  // X_(k p + i, j) = C_ij / (s_k - lambda_j)); 10 for the constants.
  const auto model_d = build_modal_model(plant_d, lambda_d);
  const auto model_l = build_modal_model(plant_l, lambda_l);
  const int p = plant_d.outputs(), n = static_cast<int>(lambda_d.size());
  const int r = static_cast<int>(model_d.sample_points.size());
  Eigen::MatrixXcd x(p * r, n);
  for (int k = 0; k < r; ++k)
    for (int j = 0; j < n; ++j) x.block(k * p, j, p, 1) = model_d.C.col(j) / (model_d.sample_points[static_cast<std::size_t>(k)] - lambda_d(j));
  Eigen::JacobiSVD<Eigen::MatrixXcd> xsvd(x);
  const double cond_x = xsvd.singularValues()(0) / xsvd.singularValues()(n - 1);
  double worst_residue = 0, largest = 0;
  for (int j = 0; j < n; ++j) largest = std::max(largest, static_cast<double>((model_l.C.col(j) * model_l.B.row(j)).norm()));
  for (int j = 0; j < n; ++j) {
    const ComplexMatrix<ld> rd = (model_d.C.col(j) * model_d.B.row(j)).cast<cld>();
    worst_residue = std::max(worst_residue, static_cast<double>((rd - model_l.C.col(j) * model_l.B.row(j)).norm()) / largest);
  }
  const double residue_bound = 10 * cond_x * (450 * std::numeric_limits<double>::epsilon() + root_diff / 1e-3);
  std::printf("long double vs double: C_j B_j %.2e of the largest (bound %.2e, cond X %.2e)\n", worst_residue, residue_bound, cond_x);
  CHECK(worst_residue <= residue_bound);

  // place_poles in long double, the achieved poles computed independently (an eigen-solve of
  // A - B K): a perturbation E of A - B K moves pole j by kappa_j |E|, and the solve's rounding
  // is |E| ~ n eps |A - B K| of the scalar; 10 n for the constants.
  const std::vector<cld> targets{cld(-1.36L, -1.36L), cld(-1.36L, 1.36L)};
  const auto placed = place_poles<ld>(model_l.A(), model_l.B, targets);
  REQUIRE(placed.status == Status::converged);
  const ComplexMatrix<ld> closed_matrix = model_l.A() - model_l.B * placed.K;
  Eigen::ComplexEigenSolver<ComplexMatrix<ld>> closed(closed_matrix);
  REQUIRE(closed.info() == Eigen::Success);
  double worst_pole = 0;
  for (const auto& t : targets) {
    ld nearest = std::numeric_limits<ld>::infinity();
    for (int k = 0; k < closed.eigenvalues().size(); ++k) nearest = std::min(nearest, std::abs(closed.eigenvalues()(k) - t));
    worst_pole = std::max(worst_pole, static_cast<double>(nearest / std::abs(t)));
  }
  const double pole_bound =
      static_cast<double>(10 * n * placed.condition * kEpsLong * closed_matrix.norm() / std::abs(targets.front()));
  std::printf("placement in long double: poles %.2e relative (%.1f eps; bound %.2e), condition %.2e, pole_error %.2e\n", worst_pole,
              worst_pole / static_cast<double>(kEpsLong), pole_bound, static_cast<double>(placed.condition),
              static_cast<double>(placed.pole_error));
  CHECK(worst_pole <= pole_bound);
  CHECK(static_cast<double>(placed.pole_error) <= pole_bound);
}
