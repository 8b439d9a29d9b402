// SPDX-License-Identifier: MIT
// The residue route to B (issue 12 item 4; modal/residues.hpp): against the closed-form residues
// of a Bernoulli-Euler cantilever, against the SVD fit as its offset goes to 0, against a rigid
// body's inertia, and through the design loop (Table 4-2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flexarm/design/design_loop.hpp"
#include "flexarm/io/spec.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "support/first_roots.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;
using Catch::Matchers::Contains;
using flexarm::testing::first_roots;

namespace {

constexpr double kPi = 3.141592653589793;

/// The clamped-free Bernoulli-Euler cantilever (L, EI, mu), in closed form: beta_k L from
/// cosh x cos x = -1 (Newton from the textbook seeds), the mode shape
/// phi(z) = cosh bz - cos bz - sigma (sinh bz - sin bz), sigma = (cosh bL + cos bL) / (sinh bL + sin bL),
/// and its modal mass mu int_0^L phi^2 dz (Simpson, 4000 intervals: ~1e-15 relative for these
/// smooth shapes). With a tip force F and deflection sensors at z_i the modal equations
/// m_k q'' + m_k omega_k^2 q = phi_k(L) F give G(s) = sum_k phi_k(z_i) phi_k(L) / (m_k (s^2 + omega_k^2)):
/// the residue at s = i omega_k is phi_k(z_i) phi_k(L) / (2 i omega_k m_k).
struct Cantilever {
  double L, EI, mu;
  double beta_l(int k) const {  // k = 0, 1, ...
    double x = k == 0 ? 1.8751 : (k + 0.5) * kPi;
    for (int i = 0; i < 50; ++i) {
      const double f = std::cosh(x) * std::cos(x) + 1, df = std::sinh(x) * std::cos(x) - std::cosh(x) * std::sin(x);
      x -= f / df;
    }
    return x;
  }
  double omega(int k) const { return beta_l(k) * beta_l(k) * std::sqrt(EI / (mu * L * L * L * L)); }
  double phi(int k, double z) const {
    const double b = beta_l(k) / L, bl = beta_l(k);
    const double sigma = (std::cosh(bl) + std::cos(bl)) / (std::sinh(bl) + std::sin(bl));
    return std::cosh(b * z) - std::cos(b * z) - sigma * (std::sinh(b * z) - std::sin(b * z));
  }
  double modal_mass(int k) const {
    const int n = 4000;
    const double h = L / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      sum += w * phi(k, i * h) * phi(k, i * h);
    }
    return mu * sum * h / 3;
  }
  /// p x 1: the residue of G at s = +i omega_k for sensors at `z` and a force at the tip
  Eigen::MatrixXcd residue(int k, const std::vector<double>& z) const {
    Eigen::MatrixXcd r(static_cast<int>(z.size()), 1);
    for (std::size_t i = 0; i < z.size(); ++i)
      r(static_cast<int>(i), 0) = phi(k, z[i]) * phi(k, L) / (complex(0, 2 * omega(k)) * modal_mass(k));
    return r;
  }
};

const Cantilever kBeam{1.3, 2.5, 0.7};
const std::vector<double> kSensorPositions{1.3, 0.8};

Plant cantilever_plant() {
  const Chain beam({Beam{kBeam.L, kBeam.EI, kBeam.mu}}, Boundary::clamped, Boundary::free);
  return Plant(beam, {{SensorKind::deflection, 0, kSensorPositions[0], "tip"}, {SensorKind::deflection, 0, kSensorPositions[1], "z = 0.8"}},
               {{ActuatorKind::point_force, 0, kBeam.L, "tip force"}});
}

FitOptions residue_fit(double offset = 1e-3, int points = 0) {
  FitOptions fit;
  fit.method = FitMethod::residue;
  fit.offset = offset;
  fit.contour_points = points;
  return fit;
}

/// max over modes of |C_j b_j^T - R_j| / |R_j|, R_j in closed form (the mode of each member of
/// a pair: k = j / 2; the lower member's residue is the conjugate)
double closed_form_error(const ModalModel<double>& model) {
  double worst = 0;
  for (int j = 0; j < model.eigenvalues.size(); ++j) {
    const int k = j / 2;
    Eigen::MatrixXcd exact = kBeam.residue(k, kSensorPositions);
    if (model.eigenvalues(j).imag() < 0) exact = exact.conjugate();
    const Eigen::MatrixXcd ours = model.C.col(j) * model.B.row(j);
    worst = std::max(worst, (ours - exact).norm() / exact.norm());
  }
  return worst;
}

}  // namespace

TEST_CASE("residue route: the cantilever's residues in closed form (tip force, deflection sensors)", "[modal][residue]") {
  const Plant plant = cantilever_plant();
  const auto lambda = first_roots(plant.chain(), 6);  // three conjugate pairs
  // the roots are the closed form's frequencies (Newton on cosh x cos x = -1; the search's
  // relative accuracy ~1e-13)
  for (int j = 0; j < 6; ++j) CHECK(std::abs(std::abs(lambda(j)) - kBeam.omega(j / 2)) <= 1e-12 * kBeam.omega(j / 2));
  for (const double offset : {1e-4, 1e-3, 1e-2, 0.1, 0.3}) {
    const auto model = build_modal_model(plant, lambda, residue_fit(offset));
    const double error = closed_form_error(model);
    INFO("offset " << offset << ": max |C_j b_j - R_j| / |R_j| = " << error << ", fit residual " << model.fit_residual
                   << ", evaluations " << model.evaluations);
    // 1e-10: the brief's goal. Measured 1e-13 .. 5e-12 (the roots' and the mode shapes' rounding,
    // G at offset |lambda| from its pole); the trapezoid points are set for double precision at
    // every offset, so the error does not grow with it.
    CHECK(error <= 1e-10);
    // the route's own check: a lone simple pole explains the contour's data. Its quadrature part
    // is the half rule's error, ~(r / D)^{N/2} with N set for the full rule's (r / D)^N ~ eps:
    // measured 3e-12 (offset 1e-4) .. 1.9e-8 (offset 0.3, the second mode's circle 0.36 of the
    // way to the first); bound 1e-7, far below the design loop's max_fit_residual (0.5).
    CHECK(model.fit_residual <= 1e-7);
    // conjugate contours are mirrored (6 contours, 3 of them evaluated), and the count the study
    // takes from the geometry alone is the count made (no contour met a pole)
    const auto geometry = detail::residue_geometry<double>(lambda, offset, 0, 1.0, false);
    CHECK(geometry.evaluations() == model.evaluations);
    CHECK(geometry.contours.size() == 6);
    CHECK(model.evaluations == static_cast<int>(model.sample_points.size()));
  }
}

TEST_CASE("residue route: the trapezoid error falls geometrically with the points", "[modal][residue]") {
  // A wide circle (offset 0.3: r = 0.3 |lambda_1|) around the first mode only: the nearest other
  // singularity is its conjugate at 2 omega_1, so the error of N points falls like
  // (0.3 / 2)^N = 0.15^N (the Taylor terms of degree N - 1 of the rest of G alias): from 4 to
  // 8 points by ~0.15^4 = 5e-4. Bound: a 100-fold fall (a rule that did not converge, or a
  // misplaced point, falls far less), and the automatic count at the 1e-10 goal.
  const Plant plant = cantilever_plant();
  const auto lambda = first_roots(plant.chain(), 2);
  const double e4 = closed_form_error(build_modal_model(plant, lambda, residue_fit(0.3, 4)));
  const double e8 = closed_form_error(build_modal_model(plant, lambda, residue_fit(0.3, 8)));
  const auto automatic = build_modal_model(plant, lambda, residue_fit(0.3));
  const double ea = closed_form_error(automatic);
  INFO("4 points " << e4 << ", 8 points " << e8 << ", automatic (" << automatic.evaluations << " evaluations) " << ea);
  CHECK(e8 <= 1e-2 * e4);
  CHECK(ea <= 1e-10);
  // the half-rule estimate is in the fit residual: with 4 points it reports the error it makes
  CHECK(build_modal_model(plant, lambda, residue_fit(0.3, 4)).fit_residual >= 0.1 * e4);
}

TEST_CASE("residue route: the SVD fit's B tends to it as the offset goes to 0", "[modal][residue]") {
  // fit_options.hpp: close to the poles the fit's B tends to the exact residue; several_inputs'
  // test measured the bias as c offset^2 of the largest residue (c <= 14.2 on the paper's arm).
  // Here the residue route is the reference: the difference must fall ~100-fold per decade,
  // bound 20 offset^2 + 1e-10 of the largest residue (the 1e-10: G at 1e-5 |lambda| from a pole
  // carries ~1e5 eps in each fit point), and the route's own error (closed form) is below 1e-10.
  const Chain arm = flexarm::testing::paper_arm().with_joint_gains(1, 0.1, 0.1);
  const Plant plant(arm, flexarm::testing::paper_sensors(), flexarm::testing::paper_actuators());
  const auto lambda = first_roots(arm, 6);
  const auto exact = build_modal_model(plant, lambda, residue_fit());
  CHECK(exact.fit_residual <= 1e-8);
  double largest = 0;
  for (int j = 0; j < lambda.size(); ++j) largest = std::max(largest, (exact.C.col(j) * exact.B.row(j)).norm());
  std::vector<double> errors;
  for (const double offset : {1e-2, 1e-3, 1e-4}) {
    FitOptions fit;
    fit.offset = offset;
    const auto svd = build_modal_model(plant, lambda, fit);
    double error = 0;
    for (int j = 0; j < lambda.size(); ++j)
      error = std::max(error, (svd.C.col(j) * svd.B.row(j) - exact.C.col(j) * exact.B.row(j)).norm() / largest);
    INFO("offset " << offset << ": max_j |C_j (b_svd - b_residue)| / largest residue = " << error);
    CHECK(error <= 20 * offset * offset + 1e-10);
    errors.push_back(error);
  }
  // the difference shrinks with the offset (30-fold per decade at least: offset^2 is 100-fold)
  CHECK(errors[1] <= errors[0] / 30);
  CHECK(errors[2] <= errors[1] / 30);
}

TEST_CASE("residue route: a rigid-body pair reads the hinge inertia in c_{-2}", "[modal][residue][rigid]") {
  // The Fig. 4-1 arm with a free joint: theta / tau = 1 / (J s^2) + (elastic terms) near s = 0,
  // J = mu L^3 / 3 of the outer link (0.5, mu 1) about the hinge, undamped so c_{-1} of the angle
  // is 0 and c_{-1} of the rate is 1 / J. Both from the model's C and B (output_resolvent:
  // c_{-2} = C_q b_r^T, c_{-1} = C_q b_q^T + C_r b_r^T).
  const double inertia = 0.125 / 3.0;
  const Chain arm({Beam{0.5, 1.0, 1.0}, RotaryJoint{0.0, 0.0, 0.0, 0.0, true}, Beam{0.5, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  const Plant plant(arm, flexarm::testing::paper_sensors(), flexarm::testing::paper_actuators());
  const auto lambda = first_roots(arm, 4);  // 0, 0, the first elastic pair
  REQUIRE(lambda(0) == complex(0));
  REQUIRE(lambda(1) == complex(0));
  const auto model = build_modal_model(plant, lambda, residue_fit());
  REQUIRE(model.rigid_modes == 1);
  const Eigen::MatrixXcd c2 = model.C.col(0) * model.B.row(1);
  const Eigen::MatrixXcd c1 = model.C.col(0) * model.B.row(0) + model.C.col(1) * model.B.row(1);
  INFO("c_{-2} " << c2.transpose() << ", c_{-1} " << c1.transpose() << ", fit residual " << model.fit_residual);
  // 1e-10 relative: the contour's rounding (G at 1e-3 of the chain's frequency scale from a double pole)
  CHECK(std::abs(c2(0, 0) - 1 / inertia) <= 1e-10 / inertia);
  CHECK(std::abs(c1(1, 0) - 1 / inertia) <= 1e-10 / inertia);
  // c_{-1} of the angle: 0 for an undamped hinge, against the scale c_{-2} / r of the contour
  const double r = std::abs(model.sample_points[0]);
  CHECK(std::abs(c1(0, 0)) <= 1e-9 * r / inertia);
  CHECK(model.fit_residual <= 1e-8);
  // the elastic pair's B agrees with the SVD fit's to its offset^2 bias (1e-6: 20 (1e-3)^2 of the
  // largest residue, relative here to the pair's own, which is within a factor 10 of it)
  const auto svd = build_modal_model(plant, lambda);
  for (int j = 2; j < 4; ++j) {
    const Eigen::MatrixXcd a = model.C.col(j) * model.B.row(j), b = svd.C.col(j) * svd.B.row(j);
    CHECK((a - b).norm() <= 2e-5 * a.norm());
  }
}

TEST_CASE("residue route: another pole inside the circle shows in the fit residual", "[modal][residue]") {
  // A model of the cantilever's third mode only (omega_k = (beta_k L)^2 = 3.516, 22.03, 61.70 in
  // units of sqrt(EI / mu L^4)), on a circle of 0.9 |lambda_3| capped at 0.4 of the distance to
  // its conjugate: radius 49.4, and the second mode (22.03 i, 39.7 away) lies inside. The contour's c_{-1} is then
  // R_3 + R_2 and its c_{-2} is R_2 (lambda_2 - lambda_3), not 0; |R_k| ~ 1 / omega_k, so R_2 is
  // 2.8 R_3 and the fit residual is of order one (c_{-2} / r alone gives 0.8 * 2.8 / 3.8 ~ 0.6).
  // With all three modes modelled the circle is capped at 0.4 of the distance to the second, the
  // residual is the half rule's estimate (<= 1e-7, as above) and the residues are exact.
  const Plant plant = cantilever_plant();
  const auto all = first_roots(plant.chain(), 6);
  const Eigen::VectorXcd third = all.tail(2);
  const auto alone = build_modal_model(plant, third, residue_fit(0.9));
  const auto with_all = build_modal_model(plant, all, residue_fit(0.9));
  INFO("third mode alone: fit residual " << alone.fit_residual << "; with all three: " << with_all.fit_residual);
  CHECK(alone.fit_residual >= 0.3);
  CHECK(with_all.fit_residual <= 1e-7);
  CHECK(closed_form_error(with_all) <= 1e-10);
}

TEST_CASE("residue route: bad options are refused naming the field", "[modal][residue][errors]") {
  const Plant plant = cantilever_plant();
  const auto lambda = first_roots(plant.chain(), 2);
  CHECK_THROWS_WITH(build_modal_model(plant, lambda, residue_fit(1e-3, 5)), Contains("fit/contour_points"));
  CHECK_THROWS_WITH(build_modal_model(plant, lambda, residue_fit(1e-3, 2)), Contains("fit/contour_points"));
  FitOptions bad;
  bad.method = static_cast<FitMethod>(7);
  CHECK_THROWS_WITH(build_modal_model(plant, lambda, bad), Contains("fit/method"));
}

TEST_CASE("residue route: Table 4-2 through the design loop", "[design][paper][residue]") {
  // The paper's three cases with B from the exact residues (offset 1e-3: the circles of the SVD
  // fit). Measured: the largest difference from the paper's iterates is 1.61e-5 (stiff), 4.22e-4
  // (flexible), 7.36e-6 (floppy), the SVD route's (design_loop.test.cpp) to two digits, and the
  // same iteration counts; the two routes' iterates differ by at most 1.7e-6 (flexible,
  // iteration 2). Iteration 1 agrees to 1e-11 (the open-loop model, whose only poles are near
  // the origin); later the SVD fit's O(offset^2) bias in B (the residual modes seen on its
  // circles, ~1e-6 relative) moves each iterate by ~1e-6 and the loop carries it. So what
  // separates flexarm from the paper is not the route to B but the 1983 arithmetic and its
  // unpublished fit points. Bounds: the SVD route's (25 % above the measured), and 5e-6 between
  // the routes (3 x the measured: a bias of 20 offset^2 = 2e-5 at most).
  for (const auto& c : flexarm::testing::paper_cases()) {
    DesignSpec spec;
    spec.targets = {c.target};
    spec.fit.method = FitMethod::residue;
    const Plant plant(flexarm::testing::paper_arm(), flexarm::testing::paper_sensors(), flexarm::testing::paper_actuators());
    const auto result = design(plant, spec);
    DesignSpec svd_spec = spec;
    svd_spec.fit.method = FitMethod::svd;
    const auto svd = design(plant, svd_spec);
    INFO("case " << c.name << ": " << result.message);
    REQUIRE(result.status == Status::converged);
    CHECK(result.iterations.size() == c.table_4_2.size());
    std::printf("Table 4-2 with residues, case %s: iteration, paper, residue route, |residue - paper|, |residue - svd|\n", c.name);
    double worst = 0;
    for (std::size_t i = 0; i < result.iterations.size() && i < c.table_4_2.size(); ++i) {
      const complex ours = result.iterations[i].true_poles.back();
      const double diff = std::abs(ours - c.table_4_2[i]);
      const double to_svd = i < svd.iterations.size() ? std::abs(ours - svd.iterations[i].true_poles.back()) : -1.0;
      std::printf("  %zu  %10.6f %+10.6fj   %10.6f %+10.6fj   %.1e   %.1e\n", i, c.table_4_2[i].real(), c.table_4_2[i].imag(), ours.real(),
                  ours.imag(), diff, to_svd);
      worst = std::max(worst, diff);
      const double bound = std::string(c.name) == "flexible" ? 5e-4 : std::string(c.name) == "stiff" ? 2e-5 : 1e-5;
      CHECK(diff <= bound);
      CHECK(to_svd >= 0);
      CHECK(to_svd <= 5e-6);
    }
    std::printf("  largest |residue - paper| %.2e, fit residual of the last update %.1e\n", worst, result.iterations.back().fit_residual);
    CHECK(result.specification_met());
    CHECK(result.dominant_placed);
  }
}

TEST_CASE("design.fit.method in the spec: parsed, written back, unknown names refused", "[io][residue]") {
  const std::string base = R"({"chain": [{"type": "beam", "length": 0.5, "EI": 1, "mu": 1},
      {"type": "joint", "stiffness": 1e-6, "actuated": true}, {"type": "beam", "length": 0.5, "EI": 1, "mu": 1}],
    "boundary": {"left": "clamped", "right": "free"},
    "sensors": [{"type": "joint_angle", "element": 1}, {"type": "joint_rate", "element": 1}],
    "actuators": [{"type": "joint_torque", "element": 1}],
    "design": {"targets": [[-1.36, 1.36]], "fit": FIT}})";
  const auto with_fit = [&](const std::string& fit) {
    std::string text = base;
    text.replace(text.find("FIT"), 3, fit);
    return text;
  };
  const auto residue = parse_spec(with_fit(R"({"method": "residue"})"));
  REQUIRE(residue.design);
  CHECK(residue.design->fit.method == FitMethod::residue);
  CHECK(parse_spec(with_fit("{}")).design->fit.method == FitMethod::svd);  // the default
  CHECK(parse_spec(with_fit(R"({"method": "svd", "offset": 0.01})")).design->fit.method == FitMethod::svd);
  // round trip
  CHECK(parse_spec(spec_to_json(residue)).design->fit.method == FitMethod::residue);
  CHECK_THROWS_WITH(parse_spec(with_fit(R"({"method": "contour"})")), Contains("/design/fit/method") && Contains("svd or residue"));
  CHECK_THROWS_WITH(parse_spec(with_fit(R"({"method": 1})")), Contains("/design/fit/method"));
}
