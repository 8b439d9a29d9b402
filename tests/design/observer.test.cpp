// SPDX-License-Identifier: MIT
// Fewer measurements than modelled modes (design/observer_design.hpp): the shipped observer
// designs converge and meet their specification, checked on an independent FE model with the
// compensator's states; spillover into an undamped mode is reported, and the FE model sees the
// same instability; specs the observer route cannot take are refused naming the field.
#include <catch2/catch.hpp>
#include <cmath>

#include "flexarm/flexarm.hpp"
#include "flexarm/io/spec.hpp"
#include "support/fe_model.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;

namespace {

ArmSpec shipped(const char* name) { return load_spec(std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/" + name + ".json"); }

double nearest_distance(const std::vector<complex>& list, const complex& z) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : list) best = std::min(best, std::abs(w - z));
  return best;
}

std::string refusal(const Plant& plant, const DesignSpec& spec) {
  try {
    (void)design(plant, spec);
  } catch (const invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("an observer on the joint angle alone places four poles of the paper's arm and the FE model agrees",
          "[design][observer][fe]") {
  // One sensor, model order 4: the compensator's closed loop has 8 placed poles (4 targets with
  // conjugates, 4 observer poles). Converged means every one of them within the spec's 1e-6
  // (relative) of its target on the exact model; the verdict adds stability and dominance of
  // every certified root. Independently, the FE model (Hermite cubics, 24 elements per beam) with
  // the same compensator's states must have a root within 1e-5 relative of each target (its
  // discretisation error at these frequencies is below 1e-7; 1e-5 leaves the design tolerance
  // and the FE error room) and no root in the right half plane among its lowest 12.
  const auto spec = shipped("observer_joint_angle");
  const auto result = design(spec.plant, *spec.design);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK(result.specification_met());
  CHECK(result.feedback == FeedbackStructure::observer);
  REQUIRE(result.compensator);
  CHECK(result.compensator->states() == 4);
  CHECK(result.gains.isZero(0.0));
  CHECK(result.higher_modes_certified());
  const auto& c = *result.compensator;
  const auto fe = flexarm_test::fe_compensated_eigenvalues(spec.plant.chain(), 1, 24, c.A, c.B, c.C);
  std::vector<complex> targets = result.targets;
  targets.insert(targets.end(), result.observer_targets.begin(), result.observer_targets.end());
  REQUIRE(targets.size() == 8);
  for (const auto& t : targets) {
    INFO("target " << t);
    CHECK(nearest_distance(fe, t) <= 1e-5 * std::abs(t));
  }
  for (std::size_t k = 0; k < 12 && k < fe.size(); ++k) {
    INFO("FE root " << fe[k]);
    CHECK(fe[k].real() < 0);
  }
}

TEST_CASE("an observer on the tip deflection (non-collocated) meets its specification", "[design][observer]") {
  // The return difference of the open loop, det(I + H(s) G(s)) with H the compensator's gain and
  // G the exact open-loop transfer function (no bordered determinant involved), must vanish at
  // every placed pole: below 1e-5 of 1 + |H| |G| (the terms that cancel). G and H are accurate
  // to ~1e-14 there, but the poles only to the design's tolerance, 1e-6 relative, which leaves
  // |d| ~ 1e-6 |s| |d'(s)|: up to a few 1e-6 of the terms at these poles.
  const auto spec = shipped("observer_tip_deflection");
  const auto result = design(spec.plant, *spec.design);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK(result.specification_met());
  REQUIRE(result.compensator);
  for (const auto& m : result.higher_modes()) {
    if (!m.placed) continue;
    INFO("placed root " << m.eigenvalue);
    const auto h = result.compensator->evaluate(m.eigenvalue);
    const ComplexMatrix<double> g = transfer_function(spec.plant, m.eigenvalue);
    const complex d = 1.0 + (h.gain * g)(0, 0);
    CHECK(std::abs(d) <= 1e-5 * (1.0 + std::abs(h.gain(0, 0)) * std::abs(g(0, 0))));
  }
}

namespace {

/// The strain-gauge arm's FE closed loop with the design's compensator (independent of the
/// exact model). A gauge at a link's root, next to a massless joint, reads the moment the joint
/// transmits, so in the FE model it is k theta + c theta' + d u (k, c the joint's spring and
/// damper, u its motor, d the feedthrough's sign): no curvature needs to be differentiated, and
/// the beams' Kelvin-Voigt damping does not enter it (it enters the FE damping matrix as c K_e).
/// The FE model fixes each joint vector r only up to sign (tests/support/fe_model.hpp), so the
/// discrete choices (the elbow's orientation against the shoulder's, each gauge's two signs) are
/// those that match the exact G at s = 0.5i; their values are the FE model's own, and G_fe must
/// then agree with G to 1e-6 relative (16 elements per beam: the O(h^4) error at 0.5 rad/s is
/// far below that).
std::vector<complex> fe_strain_gauge_loop(const Plant& plant, const Compensator& cc) {
  using RealMatrix = Eigen::MatrixXd;
  const int epb = 16;
  const auto& chain = plant.chain();
  const auto fe = flexarm_test::assemble_fe(chain, epb);
  const Eigen::Index n = fe.M.rows();
  const std::size_t joint_of[2] = {0, 2};
  double stiffness[2], damping[2];
  Eigen::VectorXd r[2];
  for (int j = 0; j < 2; ++j) {
    const auto& joint = std::get<RotaryJoint>(chain.element(joint_of[j]));
    stiffness[j] = joint.stiffness + joint.position_gain;
    damping[j] = joint.damping + joint.velocity_gain;
    r[j] = flexarm_test::fe_joint_vector(chain, joint_of[j], epb);
  }
  // y = Cq q + Cv q' + D u for angles (shoulder, elbow) then gauges (links 1, 2); u enters as R u
  const auto fe_ports = [&](double elbow_sign, const double gauge_sign[2], const double feed_sign[2], RealMatrix& cq,
                            RealMatrix& cv, RealMatrix& dm, RealMatrix& rm) {
    const Eigen::VectorXd oriented[2] = {r[0], elbow_sign * r[1]};
    cq = RealMatrix::Zero(4, n);
    cv = RealMatrix::Zero(4, n);
    dm = RealMatrix::Zero(4, 2);
    rm = RealMatrix(n, 2);
    for (int j = 0; j < 2; ++j) {
      rm.col(j) = oriented[j];
      cq.row(j) = oriented[j].transpose();
      cq.row(2 + j) = gauge_sign[j] * stiffness[j] * oriented[j].transpose();
      cv.row(2 + j) = gauge_sign[j] * damping[j] * oriented[j].transpose();
      dm(2 + j, j) = feed_sign[j];
    }
  };
  const complex s0(0.0, 0.5);
  const ComplexMatrix<double> g0 = transfer_function(plant, s0);
  const ComplexMatrix<double> dynamic = (s0 * s0 * fe.M + s0 * fe.C + fe.K).cast<complex>();
  const auto fe_g = [&](const RealMatrix& cq, const RealMatrix& cv, const RealMatrix& dm, const RealMatrix& rm) {
    const ComplexMatrix<double> x = dynamic.partialPivLu().solve(rm.cast<complex>());
    return ComplexMatrix<double>((cq.cast<complex>() + s0 * cv.cast<complex>()) * x + dm.cast<complex>());
  };
  double best_mismatch = std::numeric_limits<double>::infinity();
  RealMatrix cq, cv, dm, rm;
  for (const double elbow : {1.0, -1.0})
    for (const double g1 : {1.0, -1.0})
      for (const double g2 : {1.0, -1.0})
        for (const double d1 : {1.0, -1.0})
          for (const double d2 : {1.0, -1.0}) {
            const double gs[2] = {g1, g2}, ds[2] = {d1, d2};
            RealMatrix tq, tv, td, tr;
            fe_ports(elbow, gs, ds, tq, tv, td, tr);
            const double mismatch = (fe_g(tq, tv, td, tr) - g0).norm() / g0.norm();
            if (mismatch < best_mismatch) {
              best_mismatch = mismatch;
              cq = tq;
              cv = tv;
              dm = td;
              rm = tr;
            }
          }
  INFO("FE transfer function against the exact G at 0.5i: " << best_mismatch << " relative");
  REQUIRE(best_mismatch <= 1e-6);
  // [q, q', x_c]: M q'' = -K q - C q' + R u, u = -C_c x_c, x_c' = A_c x_c + B_c (Cq q + Cv q' + D u)
  const Eigen::Index q = cc.A.rows();
  RealMatrix a = RealMatrix::Zero(2 * n + q, 2 * n + q), b = RealMatrix::Identity(2 * n + q, 2 * n + q);
  a.block(0, n, n, n).setIdentity();
  a.block(n, 0, n, n) = -fe.K;
  a.block(n, n, n, n) = -fe.C;
  a.block(n, 2 * n, n, q) = -rm * cc.C;
  a.block(2 * n, 0, q, n) = cc.B * cq;
  a.block(2 * n, n, q, n) = cc.B * cv;
  a.block(2 * n, 2 * n, q, q) = cc.A - cc.B * dm * cc.C;
  b.block(n, n, n, n) = fe.M;
  return flexarm_test::fe_detail::finite_eigenvalues<double>(a, b);
}

/// Through a second code path, the return difference det(I + H(s) G(s)) (H the compensator's
/// 2 x 4 transfer function, G the exact plant's 4 x 2) is singular at every placed pole: its
/// smallest singular value below 1e-5 of 1 + |H| |G| (the bound of the tip-deflection case
/// above: poles to the design's 1e-6). Returns the number of placed poles.
int check_return_difference_at_placed_poles(const Plant& plant, const DesignResult<double>& result) {
  int placed = 0;
  for (const auto& m : result.higher_modes()) {
    if (!m.placed) continue;
    ++placed;
    INFO("placed root " << m.eigenvalue);
    const auto h = result.compensator->evaluate(m.eigenvalue);
    const ComplexMatrix<double> g = transfer_function(plant, m.eigenvalue);
    const ComplexMatrix<double> d = ComplexMatrix<double>::Identity(2, 2) + h.gain * g;
    Eigen::JacobiSVD<ComplexMatrix<double>> svd(d);
    CHECK(svd.singularValues()(1) <= 1e-5 * (1.0 + h.gain.norm() * g.norm()));
  }
  return placed;
}

/// An FE root within 1e-5 relative of each target and observer target (the design's 1e-6 and
/// the FE error).
void check_fe_roots_at_targets(const DesignResult<double>& result, const std::vector<complex>& fe_roots) {
  std::vector<complex> all_targets = result.targets;
  all_targets.insert(all_targets.end(), result.observer_targets.begin(), result.observer_targets.end());
  for (const auto& t : all_targets) {
    INFO("target " << t << ", nearest FE root at " << nearest_distance(fe_roots, t));
    CHECK(nearest_distance(fe_roots, t) <= 1e-5 * std::abs(t));
  }
}

/// The shipped strain-gauge arm with its beams' Kelvin-Voigt damping replaced by c.
Plant with_beam_damping(const Plant& plant, double c) {
  std::vector<Element> elements = plant.chain().elements();
  for (auto& e : elements)
    if (auto* b = std::get_if<Beam>(&e)) b->damping_time = c;
  return Plant(Chain(elements, plant.chain().left(), plant.chain().right()), plant.sensors(), plant.actuators());
}

}  // namespace

TEST_CASE("two links with a root strain gauge on each and 0.2% material damping: the design meets its specification",
          "[design][observer][fe]") {
  // examples/specs/two_link_strain_gauges.json: two motors, both angles and both root bending
  // moments, no rates, beams with Kelvin-Voigt damping time 0.002 s (a damping ratio of
  // c omega / 2: 0.17 % at 1.7 rad/s, 1.4 % at 13.7 rad/s, the first unmodelled mode). The four
  // sensors read only the two modelled modes' displacements, so the real modal C (4 x 4) has
  // rank 2 and the observer is placed through two independent output combinations (place_poles
  // on C^T of rank 2). The loop converges, the verdict examines the 8 placed poles and
  // check_modes (8) roots beyond them, certified, and every one is stable.
  const auto spec = shipped("two_link_strain_gauges");
  REQUIRE(spec.design->check_modes == DesignSpec{}.check_modes);
  REQUIRE(spec.plant.outputs() == 4);
  REQUIRE(spec.plant.inputs() == 2);
  for (const auto& e : spec.plant.chain().elements())
    if (const auto* b = std::get_if<Beam>(&e)) REQUIRE(b->damping_time == 0.002);
  const auto result = design(spec.plant, *spec.design);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK(result.specification_met());
  CHECK(result.verdict.targets_met);
  CHECK(result.verdict.stable);
  CHECK(result.higher_modes_certified());
  REQUIRE(result.compensator);
  CHECK(result.compensator->states() == 4);
  CHECK(result.higher_modes().size() >= 8u + static_cast<std::size_t>(spec.design->check_modes));
  CHECK(check_return_difference_at_placed_poles(spec.plant, result) == 8);  // 4 targets, 4 observer poles

  // The FE closed loop with the same compensator (the Kelvin-Voigt damping as c K_e) must have a
  // root within 1e-5 relative of each of the 8 placed poles (the design's 1e-6 and the FE error),
  // and no root in the right half plane below 60 rad/s (the verdict's 16 examined roots reach
  // 44.4 rad/s). Its lightly damped roots there are the exact loop's: each examined exact root
  // has an FE root within 1e-4 relative (the FE's O(h^4) error grows with the frequency:
  // measured 2.6e-7 at 7.4 rad/s, 5.0e-6 at 24.3 and 2.0e-5 at 44.4).
  const auto fe_roots = fe_strain_gauge_loop(spec.plant, *result.compensator);
  check_fe_roots_at_targets(result, fe_roots);
  for (const auto& z : fe_roots) {
    if (std::abs(z) >= 60.0) continue;
    INFO("FE root " << z);
    CHECK(z.real() < 0);
  }
  for (const auto& m : result.higher_modes()) {
    INFO("exact closed-loop root " << m.eigenvalue << ", nearest FE root at " << nearest_distance(fe_roots, m.eigenvalue));
    CHECK(nearest_distance(fe_roots, m.eigenvalue) <= 1e-4 * std::abs(m.eigenvalue));
  }
}

TEST_CASE("the undamped strain-gauge arm: the poles placed through rank-2 outputs, the spillover reported",
          "[design][observer][fe]") {
  // The same arm without material damping (the paper's undamped beams). The loop still converges
  // and places all 8 poles, but the compensator destabilises the unmodelled modes near 13.7 and
  // 24.3 rad/s (observer spillover on an undamped arm). With the default check_modes the verdict
  // examines the 8 placed poles and 8 roots beyond them (checked_root_count), so it sees them and
  // the design does not meet its specification. (Before checked_root_count, the default examined
  // max(8 + 2, 8) roots, two beyond the placed ones, and called this loop "met".)
  const auto spec = shipped("two_link_strain_gauges");
  const Plant plant = with_beam_damping(spec.plant, 0.0);
  const auto result = design(plant, *spec.design);
  INFO(result.message);
  REQUIRE(result.status == Status::converged);
  CHECK_FALSE(result.specification_met());
  CHECK(result.verdict.targets_met);
  CHECK_FALSE(result.verdict.stable);
  CHECK(result.higher_modes_certified());
  REQUIRE(result.compensator);
  std::vector<complex> unstable;
  for (const auto& m : result.higher_modes())
    if (m.eigenvalue.real() >= 0 && m.eigenvalue.imag() > 0) unstable.push_back(m.eigenvalue);
  REQUIRE(unstable.size() == 2);
  CHECK(result.higher_modes().size() >= 8u + static_cast<std::size_t>(spec.design->check_modes));
  CHECK(check_return_difference_at_placed_poles(plant, result) == 8);

  // The FE closed loop must have a root within 1e-5 relative of each of the 8 placed poles, and
  // below 30 rad/s its unstable roots must be the exact loop's two, each within 1e-4 relative
  // (the FE's O(h^4) error in omega at 24 rad/s is ~1e-5).
  const auto fe_roots = fe_strain_gauge_loop(plant, *result.compensator);
  check_fe_roots_at_targets(result, fe_roots);
  int fe_unstable = 0;
  for (const auto& z : fe_roots)
    if (std::abs(z) < 30.0 && z.real() >= 0 && z.imag() > 0) {
      ++fe_unstable;
      INFO("FE root " << z << ", nearest exact unstable root at " << nearest_distance(unstable, z));
      CHECK(nearest_distance(unstable, z) <= 1e-4 * std::abs(z));
    }
  CHECK(fe_unstable == 2);
}

TEST_CASE("an observer's spillover into an undamped mode is reported, and the FE model sees it too", "[design][observer][fe]") {
  // The paper's arm has no damping at all: an observer on a two-state model meets its targets
  // (converged) but drives the unmodelled first flexible mode unstable. The verdict must say so
  // (specification not met, the root named), and the independent FE model with the same
  // compensator must have that root in the right half plane as well (within 1e-5 relative).
  const Plant plant(testing::paper_arm(), {{SensorKind::joint_angle, 1, 0.0, "angle"}}, testing::paper_actuators());
  DesignSpec spec;
  spec.feedback = FeedbackStructure::observer;
  spec.targets = {{-0.35, 0.35}};
  spec.observer_targets = {{-0.7, 0.7}};
  const auto result = design(plant, spec);
  INFO(result.message);
  CHECK(result.status == Status::converged);
  CHECK_FALSE(result.specification_met());
  CHECK_FALSE(result.verdict.stable);
  REQUIRE(result.compensator);
  const ModeCheck<double>* unstable = nullptr;
  for (const auto& m : result.verdict.modes)
    if (m.unstable && m.eigenvalue.imag() > 0) {
      unstable = &m;
      break;
    }
  REQUIRE(unstable != nullptr);
  CHECK(unstable->eigenvalue.real() > 0);
  bool named = false;
  for (const auto& f : result.verdict.failures) named = named || f.find("is not stable") != std::string::npos;
  CHECK(named);
  const auto& c = *result.compensator;
  const auto fe = flexarm_test::fe_compensated_eigenvalues(plant.chain(), 1, 24, c.A, c.B, c.C);
  const complex z = unstable->eigenvalue;
  INFO("unstable root " << z);
  CHECK(nearest_distance(fe, z) <= 1e-5 * std::abs(z));
}

TEST_CASE("the observer route refuses what it cannot design, naming the field", "[design][observer][errors]") {
  const Plant plant(testing::paper_arm(), {{SensorKind::joint_angle, 1, 0.0, "angle"}}, testing::paper_actuators());
  DesignSpec spec;
  spec.targets = {{-0.35, 0.35}};
  // one sensor, two states, static feedback: points to the observer
  CHECK_THAT(refusal(plant, spec), Catch::Contains("design/model_order") && Catch::Contains("\"feedback\": \"observer\""));
  spec.feedback = FeedbackStructure::observer;
  CHECK_THAT(refusal(plant, spec), Catch::Contains("design/observer_targets"));
  spec.observer_targets = {{-0.7, 0.7}, {-1.0, 0.0}};
  CHECK_THAT(refusal(plant, spec), Catch::Contains("design/observer_targets") && Catch::Contains("3"));
  spec.observer_targets = {{0.7, 0.7}};
  CHECK_THAT(refusal(plant, spec), Catch::Contains("left half plane"));
  spec.observer_targets = {{-0.7, 0.7}};
  spec.method = DesignMethod::exact;
  CHECK_THAT(refusal(plant, spec), Catch::Contains("design/method"));
  spec.method = DesignMethod::loop;
  // a deflection sensor at the clamped root reads nothing of any mode
  const Plant blind(testing::paper_arm(), {{SensorKind::deflection, 0, 0.0, "root"}}, testing::paper_actuators());
  CHECK_THAT(refusal(blind, spec), Catch::Contains("sensors") && Catch::Contains("not seen"));
  // observer targets with static feedback are a contradiction
  DesignSpec both;
  both.targets = {{-0.35, 0.35}};
  both.observer_targets = {{-0.7, 0.7}};
  const Plant two(testing::paper_arm(), testing::paper_sensors(), testing::paper_actuators());
  CHECK_THAT(refusal(two, both), Catch::Contains("design/observer_targets"));
}
