// SPDX-License-Identifier: MIT
// summarize_design (design/design_summary.hpp) on Table 4-1's designs, against closed forms (the
// static values), an independent model (the Hermite FE model of the tests, integrated exactly by
// its eigen-decomposition), identities (the joint's moment balance against the gains; the
// boundary conditions of the mode shapes) and the second-order overshoot where it applies.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>
#include <complex>
#include <vector>

#include "flexarm/design/design_loop.hpp"
#include "flexarm/design/design_summary.hpp"
#include "support/fe_model.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;
using flexarm::testing::paper_actuators;
using flexarm::testing::paper_arm;
using flexarm::testing::paper_sensors;
using flexarm_test::assemble_fe;
using flexarm_test::fe_joint_vector;
using flexarm_test::FeMatrices;

namespace {

DesignResult<double> paper_design(complex target) {
  DesignSpec spec;
  spec.targets = {target};
  return design(Plant(paper_arm(), paper_sensors(), paper_actuators()), spec);
}

/// The FE model's step response (zero initial state, joint torque `amplitude` from t = 0) of the
/// joint angle r^T q and of a second output t^T q, on equally spaced times from 0, for the FE ODE
/// M q'' + C q' + K q = r u: z = [q, q'], z' = A z + b u. The deviation d = z - z_s from the static
/// state z_s = [K^-1 r u, 0] obeys d' = A d, d(0) = -z_s, so d(t_k) = Phi^k d(0) with
/// Phi = exp(A dt) (Pade with scaling and squaring: no eigenvectors of the stiff, non-normal A).
struct FeStep {
  std::vector<double> angle, other;
};
FeStep fe_step(const FeMatrices<double>& fe, const Eigen::VectorXd& r, const Eigen::VectorXd& t, double amplitude,
               const std::vector<double>& times) {
  const Eigen::Index n = fe.M.rows();
  const Eigen::MatrixXd minv = fe.M.inverse();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -minv * fe.K;
  a.bottomRightCorner(n, n) = -minv * fe.C;
  const Eigen::VectorXd q_static = fe.K.ldlt().solve(r * amplitude);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(2 * n);
  d.head(n) = -q_static;
  const Eigen::MatrixXd phi = (a * (times[1] - times[0])).exp();
  FeStep out;
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (k > 0) d = phi * d;
    const Eigen::VectorXd q = q_static + d.head(n);
    out.angle.push_back(r.dot(q));
    out.other.push_back(t.dot(q));
  }
  return out;
}

/// The FE linear form of the deflection at the chain's right end: a unit ground spring there adds
/// exactly t t^T to K (the trick of fe_joint_vector; the sign of t is the FE's convention).
Eigen::VectorXd fe_tip_vector(const Chain& chain, int elements_per_beam) {
  std::vector<Element> elements = chain.elements();
  elements.push_back(TranslationalSpring{1.0, 0.0});
  const Chain with_spring(elements, chain.left(), chain.right());
  const Eigen::MatrixXd tt = assemble_fe(with_spring, elements_per_beam).K - assemble_fe(chain, elements_per_beam).K;
  Eigen::Index k = 0;
  tt.diagonal().maxCoeff(&k);
  return tt.col(k) / std::sqrt(tt(k, k));
}

}  // namespace

TEST_CASE("design summary, case 2: the static values in closed form", "[design][summary]") {
  const auto result = paper_design({-1.36, 1.36});
  REQUIRE(result.specification_met());
  const auto summary = summarize_design(result);
  const auto& s = summary.step;
  INFO(s.reason << s.message);
  REQUIRE(s.available);
  CHECK(s.certified);
  REQUIRE(s.steps.size() == 1);  // the joint angle's reference (the rate's is held at 0)
  const auto& step = s.steps[0];
  CHECK(step.sensor == 0);
  const auto& joint = result.closed_loop_plant->chain().joint(1);
  const double k = joint.stiffness, kp = joint.position_gain;
  // the torque step is the closed loop's total kp (plus and minus what the design folded in: rounding)
  CHECK(std::abs(step.inputs.at(0) - kp) <= 1e-14 * kp);
  // theta -> kp / (k + kp) (the joint's spring and kp in series with nothing else statically);
  // G(0) is exact whatever the number of poles (contour integrals converging like 0.4^48), so
  // only rounding is left: 1e-10 relative
  const double theta = kp / (k + kp);
  CHECK(std::abs(step.commanded.summary.final_value - theta) <= 1e-10 * theta);
  // no static load on the links: the inner one stays straight and the outer one turns rigidly
  // by theta, so the tip sits at w = -L theta (psi = -dw/dz, types.hpp), L = 0.5
  CHECK(std::abs(step.tip_deflection.summary.final_value + 0.5 * theta) <= 1e-10 * theta);
  // the torque acts between the links: the clamp carries no static moment (to rounding of the
  // moment's size, its peak)
  CHECK(std::abs(step.root_moment.summary.final_value) <= 1e-12 * std::abs(step.root_moment.summary.peak));
  // the spring holds the arm: tau = kp (1 - theta) = k theta (1e-6 of kp: the moment's static
  // value, a sum of terms of the size of kp, cancels to rounding, 1e-16 kp = 1e-10 of k theta)
  REQUIRE(step.actuators.size() == 1);
  CHECK(std::abs(step.actuators[0].summary.final_value - k * theta) <= 1e-8 * k * theta);
  // the commanded angle settles inside the horizon, after its rise; the horizon is 10 / 1.36
  CHECK(step.commanded.summary.settled);
  CHECK(step.commanded.summary.rise_time < step.commanded.summary.settling_time);
  CHECK(std::abs(s.horizon - 10 / 1.36) <= 1e-6 * s.horizon);  // sigma = the placed pair's 1.36 (1e-6: the placement)
}

TEST_CASE("design summary, case 2: the commanded angle and the tip against the FE model", "[design][summary][fe]") {
  // An independent model: the Hermite FE model (tests/support/fe_model.hpp) of the closed-loop
  // chain (kp, kv folded into the joint), its ODE stepped exactly (exp(A dt)). 10 elements per
  // beam: its dominant eigenvalues are within (beta h)^4 / 720 ~ 3e-8 (relative) of the exact
  // ones. Finer meshes are not more accurate here: they add stiff modes damped by the joint's kv
  // (Re lambda ~ -kv / (mu h^3)) whose exp(A dt) loses digits in the scaling and squaring (20
  // elements: 4e-6 in the overshoot, 40: 3e-4, against 2e-7 with 10).
  const auto result = paper_design({-1.36, 1.36});
  const auto summary = summarize_design(result);
  REQUIRE(summary.step.available);
  const auto& step = summary.step.steps.at(0);
  const Chain& chain = result.closed_loop_plant->chain();
  const auto fe = assemble_fe(chain, 10);
  const Eigen::VectorXd r = fe_joint_vector(chain, 1, 10), t = fe_tip_vector(chain, 10);
  std::vector<double> times;
  const int n = summary.step.points;
  for (int k = 0; k < n; ++k) times.push_back(summary.step.horizon * k / (n - 1));
  const FeStep y = fe_step(fe, r, t, step.inputs.at(0), times);
  StepSummaryOptions<double> so;
  so.initial = 0.0;
  const double theta_final = step.commanded.summary.final_value;
  const auto fe_angle = step_summary(times, y.angle, theta_final, so);
  // the FE tip form's sign is the FE's convention: fixed by the static tip (w = -0.5 theta)
  std::vector<double> tip = y.other;
  if (tip.back() > 0)
    for (double& w : tip) w = -w;
  const auto fe_tip = step_summary(times, tip, step.tip_deflection.summary.final_value, so);
  // the same grid for both, so the summary's interpolation errors largely cancel; what is left
  // is the FE's error and the expansion's (its estimate, 2.7e-5 of the move, is set at t = 0+
  // where the step's omitted modes ring; at the peak it is far smaller: 20 and 40 poles agree to
  // 3e-7). Measured: 2e-7 in overshoot and peak, 2e-6 in rise and settling times, so 1e-6 of the
  // move and 1e-5 (time). A peak time is ill-conditioned at a flat maximum (dt ~ sqrt(2 dy / |y''|)
  // ~ 2e-3 for dy = 2e-7, y'' ~ 0.1): 1e-3 (time); measured 1e-4.
  const auto& ours = step.commanded.summary;
  CHECK(std::abs(ours.overshoot - fe_angle.overshoot) <= 1e-6);
  CHECK(std::abs(ours.peak - fe_angle.peak) <= 1e-6);
  CHECK(std::abs(ours.rise_time - fe_angle.rise_time) <= 1e-5);
  CHECK(std::abs(ours.settling_time - fe_angle.settling_time) <= 1e-5);
  CHECK(std::abs(ours.peak_time - fe_angle.peak_time) <= 1e-3);
  CHECK(std::abs(step.tip_deflection.summary.peak - fe_tip.peak) <= 1e-6 * 0.5);  // the tip moves 0.5 per rad
  CHECK(std::abs(step.tip_deflection.summary.peak_time - fe_tip.peak_time) <= 1e-3);
}

TEST_CASE("design summary: the torque from the joint's moment balance is the gains' -K (y - r)", "[design][summary]") {
  // The summary reads the motor torque as tau = k theta + c theta' - M at the joint. Here it is
  // recomputed from the gains, tau = kp (r - theta) - kv theta', with the same pole expansion of
  // the angle and rate: an identity of G(s) (the joint's moment balance), so only rounding
  // separates the two (1e-9 kp). The peak is compared on the summary's grid.
  const auto result = paper_design({-1.36, 1.36});
  const auto summary = summarize_design(result);
  REQUIRE(summary.step.available);
  const auto& s = summary.step;
  const auto& plant = *result.closed_loop_plant;
  const auto& joint = plant.chain().joint(1);
  const double kp = joint.position_gain, kv = joint.velocity_gain;
  PoleExpansionOptions<double> eo;
  eo.count = 20;
  const auto expansion = pole_expansion(plant, eo);  // sensors: the joint angle and rate
  std::vector<double> times;
  for (int k = 0; k < s.points; ++k) times.push_back(s.horizon * k / (s.points - 1));
  const auto y = time_response(expansion, step_input<double>(0, kp), times);
  std::vector<double> tau(times.size());
  for (std::size_t k = 0; k < times.size(); ++k)
    tau[k] = kp * (1 - y.outputs(0, static_cast<int>(k))) - kv * y.outputs(1, static_cast<int>(k));
  StepSummaryOptions<double> so;
  so.initial = 0.0;
  const auto from_gains = step_summary(times, tau, s.steps[0].actuators[0].summary.final_value, so);
  const auto& from_moment = s.steps[0].actuators[0].summary;
  CHECK(std::abs(from_moment.peak - from_gains.peak) <= 1e-9 * kp);
  CHECK(from_moment.peak_time == Approx(from_gains.peak_time).epsilon(1e-9));

  // At t = 0+ the torque is not kp: the Euler-Bernoulli links take no moment at the first instant
  // (their moment per unit joint rate falls like s^-1/2), so the joint turns at theta' = kp / kv
  // and -kv theta' cancels kp r. The expansion's value at t = 0+ carries its error estimate there
  // (6.5e-4 of kp with 20 poles): the torque is below 1 % of kp, the rate within 1 % of kp / kv,
  // and the peak (7 % of kp, later) lies well above.
  CHECK(std::abs(tau[0]) <= 0.01 * kp);
  CHECK(std::abs(y.outputs(1, 0) - kp / kv) <= 0.01 * kp / kv);
  CHECK(std::abs(from_moment.peak) > 0.05 * kp);
  CHECK(from_moment.peak_time > 0);
}

TEST_CASE("design summary, stiff case: the overshoot is the dominant pair's exp(-zeta pi / sqrt(1 - zeta^2))", "[design][summary]") {
  // With the rate reference at 0 the torque is kp r, and a rigid arm's theta / r would be the pure
  // second order kp / (J s^2 + kv s + kp), whose overshoot is exp(-pi) = 4.32 % at zeta = 0.707. The
  // stiff case is nearly that: its other closed-loop roots lie far out (the real root near -148,
  // the flexible modes above), but the collocated transfer function's zeros and the modes' residues
  // shift the overshoot: 4.245 % here, so 5 % relative. (Not a check for case 2: its real root at
  // -4.67 lies only 2.4 times as far out as the pair and takes the overshoot to 3.0 %.)
  const auto result = paper_design({-0.35, 0.35});
  REQUIRE(result.specification_met());
  const auto summary = summarize_design(result);
  REQUIRE(summary.step.available);
  const double zeta = 1 / std::sqrt(2.0);
  const double pi = std::acos(-1.0);
  const double second_order = std::exp(-zeta * pi / std::sqrt(1 - zeta * zeta));
  CHECK(std::abs(summary.step.steps.at(0).commanded.summary.overshoot - second_order) <= 0.05 * second_order);
}

TEST_CASE("design summary, case 2: closed-loop mode shapes meet the boundary conditions and the FE model", "[design][summary][modes]") {
  const auto result = paper_design({-1.36, 1.36});
  const auto summary = summarize_design(result);
  std::size_t upper = 0;
  for (const auto& m : result.higher_modes()) upper += m.eigenvalue.imag() >= 0 ? 1 : 0;
  REQUIRE(summary.mode_shapes.size() == upper);
  const Chain& chain = result.closed_loop_plant->chain();
  const auto fe = assemble_fe(chain, 20);
  const Eigen::VectorXd r = fe_joint_vector(chain, 1, 20), t = fe_tip_vector(chain, 20);
  for (const auto& shape : summary.mode_shapes) {
    INFO("mode at " << shape.eigenvalue);
    CHECK(shape.residual < 1e-12);  // a null vector of the closed loop's equations
    double largest_w = 0, largest_m = 0, largest_v = 0;
    for (const auto& x : shape.samples) {
      largest_w = std::max(largest_w, std::abs(x.state(kMinusW)));
      largest_m = std::max(largest_m, std::abs(x.state(kMoment)));
      largest_v = std::max(largest_v, std::abs(x.state(kShear)));
    }
    // the normalisation: the largest |w| at the stations (here the beams' ends) is 1
    CHECK(largest_w == Approx(1.0).epsilon(1e-12));
    // clamped at z = 0 (w = psi = 0), free at the tip (M = V = 0): the transfer matrices over the
    // short spans of the samples keep 1e-10 of the states' size
    const auto& root = shape.samples.front().state;
    const auto& tip = shape.samples.back().state;
    CHECK(std::abs(root(kMinusW)) <= 1e-10);
    CHECK(std::abs(root(kPsi)) <= 1e-10 * largest_w / 0.5);  // slope scale: w over a link length
    CHECK(std::abs(tip(kMoment)) <= 1e-10 * largest_m);
    CHECK(std::abs(tip(kShear)) <= 1e-10 * largest_v);
    // against the FE model: its eigenvector at the same root (the null vector of
    // s^2 M + s C + K) has the same ratio joint angle / tip deflection, up to the FE forms' signs;
    // FE eigenvectors converge like (beta h)^4 (below 1e-5 for the modes up to 62 rad/s with
    // h = 0.025: 1e-4). The checked list now reaches the mode at 200 rad/s (the two placed poles
    // and check_modes more), where this mesh is off by 1e-2 (measured): the FE comparison stops
    // below 100 rad/s, the exact checks above cover every shape.
    const std::complex<double> s = shape.eigenvalue;
    if (std::abs(s) > 100) continue;
    const Eigen::MatrixXcd q = (s * s) * fe.M.cast<std::complex<double>>() + s * fe.C.cast<std::complex<double>>() +
                               fe.K.cast<std::complex<double>>();
    Eigen::JacobiSVD<Eigen::MatrixXcd> svd(q, Eigen::ComputeFullV);
    const Eigen::VectorXcd v = svd.matrixV().col(q.cols() - 1);
    const std::complex<double> fe_ratio = (r.cast<std::complex<double>>().dot(v)) / (t.cast<std::complex<double>>().dot(v));
    const std::complex<double> ours = shape.joint_angles.at(1) / (-tip(kMinusW));
    CHECK(std::min(std::abs(fe_ratio - ours), std::abs(fe_ratio + ours)) <= 1e-4 * std::abs(ours));
  }
}

TEST_CASE("design summary: no numbers for a loop that cannot be trusted", "[design][summary]") {
  // an unstable closed loop: the case 2 design's gains with the sign of kv turned
  auto result = paper_design({-1.36, 1.36});
  REQUIRE(result.closed_loop_plant.has_value());
  const RotaryJoint joint = result.closed_loop_plant->chain().joint(1);  // a copy: the plant is replaced
  result.closed_loop_plant = result.closed_loop_plant->with_joint_gains(1, joint.position_gain, -joint.velocity_gain);
  RootSearchOptions<double> search;
  search.count = 10;
  result.verdict = judge_closed_loop(find_eigenvalues(*result.closed_loop_plant, search), result.targets, VerdictOptions<double>{});
  REQUIRE(result.verdict.certified);
  REQUIRE_FALSE(result.verdict.stable);
  const auto unstable = summarize_design(result);
  CHECK_FALSE(unstable.step.available);
  CHECK(unstable.step.steps.empty());
  CHECK(unstable.step.reason.find("not stable") != std::string::npos);
  result.status = Status::failed;
  result.message = "iteration 1: pole placement failed";
  const auto failed = summarize_design(result);
  CHECK_FALSE(failed.step.available);
  CHECK(failed.step.reason.find("the design failed") != std::string::npos);
  // bad options name the option
  DesignSummaryOptions<double> bad;
  bad.points_per_beam = 1;
  CHECK_THROWS_WITH(summarize_design(result, bad), Catch::Contains("points_per_beam"));
}
