// SPDX-License-Identifier: MIT
#include "flexarm/sizing/sizing.hpp"  // first: the header compiles on its own

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace flexarm;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The headline arm of sec. 2.3 (L = 1.4 m, 10 kg, steel, pi rad in 1 s) with a 10 Hz servo.
SizingProblem headline(const Material& m = materials::steel()) {
  SizingProblem p;
  p.arm.length = 1.4;
  p.arm.payload_mass = 10.0;
  p.arm.link_material = m;
  p.arm.drive_material = m;
  p.angle = kPi;
  p.time = 1.0;
  p.servo_bandwidth = 2 * kPi * 10.0;
  p.alpha = 3.0;
  return p;
}

double ratio_of(const SizingProblem& p) {
  const auto r = size_arm(p);
  REQUIRE(r.status == Status::converged);
  return r.speed_ratio;
}

}  // namespace

TEST_CASE("bang-bang: theta / T^2 = M / 4J", "[sizing][strength]") {
  // integrate J theta'' = +M for T/2, -M for T/2 (exact steps for piecewise constant torque)
  const double M = 3.0, J = 2.0, T = 1.7;
  const int n = 1000;
  const double dt = T / n;
  double theta = 0, rate = 0;
  for (int i = 0; i < n; ++i) {
    const double acc = (i < n / 2 ? M : -M) / J;
    theta += rate * dt + acc * dt * dt / 2;
    rate += acc * dt;
  }
  // 1e-12: sums of 1000 exact steps; the arm stops at T
  CHECK(std::abs(rate) <= 1e-12);
  CHECK(theta / (T * T) == Approx(bang_bang_theta_over_T2(M, J)).epsilon(1e-12));
  CHECK(bang_bang_theta_over_T2(M, J) == Approx(M / (4 * J)).epsilon(1e-15));
}

TEST_CASE("R_strength: root stress at the allowable under the bang-bang torque", "[sizing][strength]") {
  const SizingProblem p = headline();
  const auto s = strength_design(p);
  REQUIRE(s.status == Status::converged);
  // 1e-12: Newton to 1e-10 in R converges quadratically; the last step is far smaller
  CHECK(s.stress == Approx(200e6).epsilon(1e-12));
  CHECK(s.torque == Approx(4 * s.joint_inertia * kPi).epsilon(1e-14));
  CHECK(s.stress == Approx(HollowSection{1, 0.9}.stress_coefficient() * s.torque / std::pow(s.radius, 3)).epsilon(1e-13));
  // hand check, independent of the cubic: bisect sigma(R) = allowable with the section formulas
  double lo = 1e-4, hi = 1.0;
  for (int it = 0; it < 200; ++it) {
    const double R = (lo + hi) / 2;
    const double J = 7850 * HollowSection{R, 0.9}.area() * std::pow(1.4, 3) / 3 + 10 * 1.4 * 1.4;
    (HollowSection{R, 0.9}.bending_stress(4 * J * kPi) > 200e6 ? lo : hi) = R;
  }
  CHECK(s.radius == Approx((lo + hi) / 2).epsilon(1e-10));
  // a weightless link: R = (3.7 x 4 m L^2 theta/T^2 / sigma)^(1/3) in closed form
  SizingProblem q = p;
  q.arm.link_material.density = 1e-12;
  const double closed = std::cbrt(HollowSection{1, 0.9}.stress_coefficient() * 4 * 10 * 1.4 * 1.4 * kPi / 200e6);
  CHECK(strength_design(q).radius == Approx(closed).epsilon(1e-10));
  // the strength-limited arm is far too soft for the servo (that is the point of sec. 2)
  CHECK(s.rigid_drive_frequency.value < p.required_clamped_frequency());
  CHECK(s.clamped_frequency.value < s.rigid_drive_frequency.value);
}

TEST_CASE("R_stiffness: the least-inertia split meets the clamped frequency exactly", "[sizing][stiffness]") {
  const SizingProblem p = headline();
  const auto s = strength_design(p);
  const auto k = stiffness_design(p, s.torque);
  REQUIRE(k.status == Status::converged);
  CHECK(k.clamped_frequency.certified);
  // The design's own check (frequency_error <= 1e-8) is what `converged` already means; check
  // the design independently instead: the same arm with the design's radius and drive area,
  // rebuilt and searched in long double, has its fundamental at the required frequency. The
  // exact drive solve reaches ~1e-15; the radius and area carry one double rounding each,
  // which moves omega by ~1e-16; 1e-12 is a margin of ~1000 (and 1e4 below the old 1e-8).
  BasicArm<long double> arm_ld;
  arm_ld.length = 1.4L;
  arm_ld.payload_mass = 10.0L;
  arm_ld.link_material = materials::steel<long double>();
  arm_ld.drive_material = materials::steel<long double>();
  const auto f_ld = clamped_frequency(arm_ld.clamped_chain(static_cast<long double>(k.radius), static_cast<long double>(k.drive_area)));
  REQUIRE(f_ld.certified);
  CHECK(static_cast<double>(std::abs(f_ld.value - static_cast<long double>(p.required_clamped_frequency()))) <=
        1e-12 * p.required_clamped_frequency());
  CHECK(k.min_radius > s.radius);
  CHECK(k.radius > k.min_radius);
  CHECK(k.drive_area >= p.arm.drive_area_for_torque(s.torque, k.radius));
  CHECK(k.drive_stress <= p.arm.drive_material.allowable_stress);
  // R_min: the rigid-drive fundamental is the requirement there (1e-9: bisection to 1e-10 in R)
  CHECK(clamped_frequency(p.arm.rigid_drive_chain(k.min_radius)).value ==
        Approx(p.required_clamped_frequency()).epsilon(1e-9));
  // a local minimum of the total inertia over R (each R with its own least drive)
  auto objective = [&](double R) {
    const auto drive = drive_area_for_frequency(p.arm, R, p.required_clamped_frequency());
    REQUIRE(drive.status == Status::converged);
    const double area = drive.area;
    return p.arm.actuator_inertia(R, area).total();
  };
  for (double d : {1e-3, 1e-2, 1e-1}) {
    CHECK(objective(k.radius * (1 + d)) > k.objective);
    if (k.radius * (1 - d) > k.min_radius) CHECK(objective(k.radius * (1 - d)) > k.objective);
  }
}

TEST_CASE("speed penalty: the same torque on the stiffness-limited arm", "[sizing][speed]") {
  const SizingProblem p = headline();
  const auto r = size_arm(p);
  REQUIRE(r.status == Status::converged);
  CHECK(r.stiffness_governs);
  CHECK(r.theta_over_T2_strength == Approx(kPi).epsilon(1e-15));
  CHECK(r.theta_over_T2_stiffness == Approx(r.torque / (4 * r.stiffness.joint_inertia)).epsilon(1e-14));
  CHECK(r.speed_ratio == Approx(r.strength.joint_inertia / r.stiffness.joint_inertia).epsilon(1e-13));
  CHECK(r.angle_stiffness == Approx(r.speed_ratio * kPi).epsilon(1e-14));
  // the paper: pi rad in 1 s drops to "approximately 1.5 rad"; with a 10 Hz servo this model
  // gives 1.79 rad (docs/sizing.md): a band around the paper's figure, not a fit to it
  CHECK(r.angle_stiffness > 1.2);
  CHECK(r.angle_stiffness < 2.0);
  // the headline number itself (1.788291) is checked against independent derivations of both
  // radii in sizing_spec.test.cpp ("the headline example of the steel spec"), not pinned here
}

TEST_CASE("a weakly weighted shoulder moves R_stiffness towards the rigid-drive limit", "[sizing][stiffness]") {
  SizingProblem p = headline();
  const auto base = size_arm(p);
  p.shoulder_weight = 0;
  const auto elbow_only = size_arm(p);
  REQUIRE(elbow_only.status == Status::converged);
  CHECK(elbow_only.stiffness.radius < base.stiffness.radius);
  CHECK(elbow_only.stiffness.radius > elbow_only.stiffness.min_radius);
  CHECK(elbow_only.stiffness.drive_mass > base.stiffness.drive_mass);
  CHECK(elbow_only.speed_ratio > base.speed_ratio);
}

TEST_CASE("paper's observations over a Fig. 2-2 sweep", "[sizing][sweep][paper]") {
  const std::vector<double> lengths{0.8, 1.4, 2.0};
  const std::vector<double> payloads{3.0, 10.0, 30.0};
  for (const Material& m : {materials::steel(), materials::aluminium()}) {
    const auto points = sizing_sweep(headline(m), lengths, payloads);
    REQUIRE(points.size() == 9);
    auto at = [&](std::size_t i, std::size_t j) { return points[i * payloads.size() + j].result; };
    for (const auto& pt : points) {
      INFO(m.name << " L " << pt.length << " m " << pt.payload_mass);
      REQUIRE(pt.result.status == Status::converged);
      // "The assumption that R_strength < R_stiffness is justified."
      CHECK(pt.result.strength.radius < pt.result.stiffness.radius);
      CHECK(pt.result.speed_ratio < 1);
    }
    for (std::size_t j = 0; j < payloads.size(); ++j)
      for (std::size_t i = 1; i < lengths.size(); ++i) {
        INFO(m.name << ": longer arms pay more (payload " << payloads[j] << ")");
        CHECK(at(i, j).speed_ratio < at(i - 1, j).speed_ratio);
      }
    for (std::size_t i = 0; i < lengths.size(); ++i)
      for (std::size_t j = 1; j < payloads.size(); ++j) {
        INFO(m.name << ": heavier payloads pay less (length " << lengths[i] << ")");
        CHECK(at(i, j).speed_ratio > at(i, j - 1).speed_ratio);
      }
  }
}

TEST_CASE("penalty is larger for high-strength, low-stiffness, dense materials", "[sizing][paper]") {
  const double base = ratio_of(headline());
  auto varied = [](double e, double rho, double sigma) {
    Material m = materials::steel();
    m.youngs_modulus *= e;
    m.density *= rho;
    m.allowable_stress *= sigma;
    return ratio_of(headline(m));
  };
  // the speed ratio falls (the penalty grows) with strength, with density, and as E falls
  CHECK(varied(1, 1, 2) < base);
  CHECK(varied(1, 1, 0.5) > base);
  CHECK(varied(0.5, 1, 1) < base);
  CHECK(varied(2, 1, 1) > base);
  CHECK(varied(1, 1.5, 1) < base);
  CHECK(varied(1, 0.5, 1) > base);
  // and between real alloys at the headline arm: dense steel pays more than aluminium
  CHECK(base < ratio_of(headline(materials::aluminium())));
}

TEST_CASE("sizing validates its problem with field names", "[sizing]") {
  SizingProblem p = headline();
  p.servo_bandwidth = 0;
  CHECK_THROWS_WITH(size_arm(p), "/stiffness/servo_bandwidth: must be positive");
  p = headline();
  p.arm.length = std::nan("");
  CHECK_THROWS_WITH(size_arm(p), "/arm/length: must be a finite number");
}

TEST_CASE("the sizing is templated on the scalar: long double agrees with double", "[sizing][scalar]") {
  const SizingProblem p = headline();
  BasicSizingProblem<long double> q;
  q.arm.length = 1.4L;
  q.arm.payload_mass = 10.0L;
  q.arm.link_material = materials::steel<long double>();
  q.arm.drive_material = materials::steel<long double>();
  q.angle = 3.14159265358979323846264338327950288L;
  q.servo_bandwidth = 2 * q.angle * 10;
  const auto s = strength_design(p);
  const auto sl = strength_design(q);
  REQUIRE(sl.status == Status::converged);
  // 1e-12: double rounding of the same Newton iteration
  CHECK(static_cast<double>(sl.radius) == Approx(s.radius).epsilon(1e-12));
  // the exact drive solve at one radius, and its check by the long-double root search
  const long double R = 0.07L, omega = 150.0L;
  const auto kl = required_joint_stiffness(q.arm, R, omega);
  const auto kd = required_joint_stiffness(p.arm, 0.07, 150.0);
  REQUIRE(kl.status == Status::converged);
  CHECK(static_cast<double>(kl.stiffness) == Approx(kd.stiffness).epsilon(1e-10));
  const auto f = clamped_frequency(q.arm.clamped_chain_with_stiffness(R, kl.stiffness));
  CHECK(f.certified);
  CHECK(static_cast<double>(f.value) == Approx(150.0).epsilon(1e-12));
}

TEST_CASE("a slow enough servo costs nothing: strength governs, no penalty", "[sizing][speed]") {
  SizingProblem p = headline();
  p.servo_bandwidth = 2 * kPi * 0.2;  // 0.6 Hz clamped: below even the strength-limited arm's
  const auto r = size_arm(p);
  REQUIRE(r.status == Status::converged);
  CHECK(!r.stiffness_governs);
  CHECK(r.stiffness.radius < r.strength.radius);
  CHECK(r.strength.clamped_frequency.value > p.required_clamped_frequency());
  CHECK(r.speed_ratio == 1.0);
  CHECK(r.angle_stiffness == Approx(kPi).epsilon(1e-15));
}
