// SPDX-License-Identifier: MIT
#include "flexarm/sizing/arm.hpp"  // first: the header compiles on its own

#include <catch2/catch.hpp>
#include <cmath>

#include "flexarm/sizing/sizing.hpp"

using namespace flexarm;

namespace {

Arm steel_arm(double length, double payload) {
  Arm a;
  a.length = length;
  a.payload_mass = payload;
  a.link_material = materials::steel();
  a.drive_material = materials::steel();
  return a;
}

/// First root b of the cantilever-with-tip-mass frequency equation (the closed form)
///   1 + cos b cosh b + b r (cos b sinh b - sin b cosh b) = 0,  r = m / (mu L),
/// divided by cosh b (no cancellation) and bisected in long double on (0, 1.9): f > 0 near 0,
/// f(1.9) < 0 for every r >= 0, and the second root lies above pi/2 + ... > 1.9 (it tends to
/// the pinned-free 3.93 as r grows, and is 4.69 for r = 0).
long double tip_mass_beta(long double r) {
  auto f = [r](long double b) {
    return std::cos(b) + 1 / std::cosh(b) + b * r * (std::cos(b) * std::tanh(b) - std::sin(b));
  };
  long double lo = 1e-9L, hi = 1.9L;
  for (int it = 0; it < 200; ++it) {
    const long double mid = (lo + hi) / 2;
    (f(mid) > 0 ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

double tip_mass_omega(const Beam& b, double payload) {
  const long double beta = tip_mass_beta(payload / (b.mu * b.length));
  return static_cast<double>(beta * beta * std::sqrt(static_cast<long double>(b.EI / b.mu)) / (b.length * b.length));
}

}  // namespace

TEST_CASE("belt drive stiffness, mass and inertias by hand", "[sizing][arm]") {
  const Arm a = steel_arm(1.4, 10.0);
  const double A = 1e-4, R = 0.05;
  // k = 2 E A R^2 / L = 2 x 200e9 x 1e-4 x 0.0025 / 1.4 (two spans, pulley radius R)
  CHECK(a.drive_stiffness(A, R) == Approx(1e5 / 1.4).epsilon(1e-14));
  CHECK(a.drive_area_for_stiffness(a.drive_stiffness(A, R), R) == Approx(A).epsilon(1e-14));
  // m = 2 rho A L = 2 x 7850 x 1e-4 x 1.4 = 2.198 kg
  CHECK(a.drive_mass(A) == Approx(2.198).epsilon(1e-14));
  CHECK(a.drive_clamped_inertia(A, R) == Approx(2.198 * 0.0025 / 3).epsilon(1e-14));
  // tight-span force M / R at the allowable stress: A = 100 / (0.05 x 200e6) = 1e-5
  CHECK(a.drive_area_for_torque(100.0, R) == Approx(1e-5).epsilon(1e-14));

  // link: mu = 7850 pi (R^2 - (0.9R)^2) = 7850 pi 0.19 R^2
  const double mu = 7850 * 3.14159265358979323846 * 0.19 * R * R;
  CHECK(a.mass_per_length(R) == Approx(mu).epsilon(1e-13));
  const double L = 1.4;
  CHECK(a.joint_inertia(R) == Approx(mu * L * L * L / 3 + 10 * L * L).epsilon(1e-13));
  const auto j = a.actuator_inertia(R, A);
  const double mb = 2.198;
  CHECK(j.elbow == Approx(mu * L * L * L / 3 + 10 * L * L + mb * R * R).epsilon(1e-13));
  // link 2 about the base: int_L^2L mu z^2 dz = 7 mu L^3 / 3; payload at 2L; belt spans along link 1
  CHECK(j.shoulder == Approx(7 * mu * L * L * L / 3 + 4 * 10 * L * L + mb * L * L / 3).epsilon(1e-13));
  CHECK(j.total() == Approx(j.elbow + j.shoulder).epsilon(1e-15));
}

TEST_CASE("the link is the exact beam of the hollow section", "[sizing][arm]") {
  const Arm a = steel_arm(1.4, 10.0);
  const Beam b = a.link_beam(0.03);
  CHECK(b.length == 1.4);
  CHECK(b.EI == Approx(200e9 * HollowSection{0.03, 0.9}.second_moment()).epsilon(1e-14));
  CHECK(b.mu == Approx(7850 * HollowSection{0.03, 0.9}.area()).epsilon(1e-14));
  const Chain c = a.clamped_chain(0.03, 1e-4);
  REQUIRE(c.size() == 4);  // joint, drive inertia, beam, payload
  CHECK(c.left() == Boundary::clamped);
  CHECK(c.right() == Boundary::free);
  CHECK(c.joint(0).stiffness == Approx(a.drive_stiffness(1e-4, 0.03)).epsilon(1e-15));
}

TEST_CASE("rigid drive: the cantilever with a tip mass, against the closed form", "[sizing][arm][closed_form]") {
  const SizingOptions options;
  for (double payload : {0.0, 0.5, 3.0, 10.0, 100.0}) {
    for (double R : {0.01, 0.04}) {
      const Arm a = steel_arm(1.4, payload);
      const auto f = clamped_frequency(a.rigid_drive_chain(R), options);
      REQUIRE(f.certified);
      const double expected = tip_mass_omega(a.link_beam(R), payload);
      INFO("payload " << payload << " R " << R << ": " << f.value << " vs " << expected);
      // 1e-13: a simple root is accurate to ~2 c eps (closed_forms.test.cpp derives it from the
      // conditioning of D), the closed form is bisected in long double, and the beam's EI and mu
      // are the same doubles on both sides; a margin of ~100 over what is reached
      CHECK(std::abs(f.value - expected) <= 1e-13 * expected);
      CHECK(std::abs(f.root.real()) <= 1e-13 * expected);  // undamped: Re s is rounding
    }
  }
}

TEST_CASE("a very stiff drive reduces to the cantilever with a tip mass", "[sizing][arm][closed_form]") {
  const SizingOptions options;
  const Arm a = steel_arm(1.4, 10.0);
  const double R = 0.03;
  const Beam b = a.link_beam(R);
  const double expected = tip_mass_omega(b, 10.0);
  // First order in the compliance 1/k (complementary energy: the spring stores M(0)^2 / 2k
  // beside the beam's int M^2 / 2EI), d omega / omega = -c EI / (k L) with
  //   c = (1/2) phi''(0)^2 / int_0^1 phi''^2 dx = 2 / int_0^1 g^2 dx,
  //   g = cosh bx + cos bx - sigma (sinh bx + sin bx), sigma = (cosh b + cos b) / (sinh b + sin b)
  // (the cantilever mode; M(1) = 0 fixes sigma). Simpson in long double.
  const long double beta = tip_mass_beta(10.0L / (b.mu * b.length));
  const long double sigma = (std::cosh(beta) + std::cos(beta)) / (std::sinh(beta) + std::sin(beta));
  auto g2 = [&](long double x) {
    const long double g = std::cosh(beta * x) + std::cos(beta * x) - sigma * (std::sinh(beta * x) + std::sin(beta * x));
    return g * g;
  };
  const int n = 2000;
  long double integral = g2(0) + g2(1);
  for (int i = 1; i < n; ++i) integral += (i % 2 ? 4 : 2) * g2(static_cast<long double>(i) / n);
  integral /= 3 * n;
  const double c = static_cast<double>(2 / integral);
  for (double factor : {1e2, 1e4, 1e6, 1e8}) {
    const double k = factor * b.EI / b.length;
    const auto f = clamped_frequency(a.clamped_chain_with_stiffness(R, k), options);
    REQUIRE(f.certified);
    const double drop = (expected - f.value) / expected;
    INFO("k = " << factor << " EI/L: relative drop " << drop << ", first-order " << c / factor);
    // a finite spring only lowers the frequency (Rayleigh)
    CHECK(drop > 0);
    // the second-order term is ~ (c / factor)^2: relative ~1.5 c / factor of the first; at 1e8 the
    // drop (1.6e-8) has ~1e-6 relative rounding noise from omega ~ 1e-14 relative
    const double tolerance = factor >= 1e8 ? 1e-5 : 3 * c / factor;
    CHECK(drop * factor == Approx(c).epsilon(tolerance));
  }
}

TEST_CASE("a very stiff link reduces to a rigid body on the drive spring", "[sizing][arm][closed_form]") {
  // EI x 1e8: the beam's own modes move ~1e4 times higher, so the first mode is the rigid link
  // rotating on the spring: omega^2 = k / (J + J_drive), J = mu L^3 / 3 + m L^2.
  const SizingOptions options;
  Arm a = steel_arm(1.0, 10.0);
  a.link_material.youngs_modulus *= 1e8;
  a.link_material.allowable_stress *= 1e8;
  const double R = 0.02, Jd = 0.3;
  const double J = a.joint_inertia(R);
  const double k = 100 * (J + Jd);  // omega = 10 rad/s
  const auto f = clamped_frequency(a.clamped_chain_with_stiffness(R, k, Jd), options);
  REQUIRE(f.certified);
  // (omega / omega_beam)^2 ~ (10 / 3.7e5)^2 ~ 1e-9 is the size of the neglected coupling
  CHECK(f.value == Approx(10.0).epsilon(1e-8));
}

TEST_CASE("the required drive puts the clamped fundamental exactly at the target", "[sizing][arm]") {
  const SizingOptions options;
  const Arm a = steel_arm(1.4, 10.0);
  const double R = 0.07;
  const double omega = 150.0;  // below the rigid-drive fundamental at this R
  REQUIRE(clamped_frequency(a.rigid_drive_chain(R), options).value > omega);

  const auto ke = required_joint_stiffness(a, R, omega, options);
  REQUIRE(ke.status == Status::converged);
  // 1e-10: the affine solve is exact up to rounding of D (~1e-15 relative)
  CHECK(ke.residual <= 1e-10);
  const auto f1 = clamped_frequency(a.clamped_chain_with_stiffness(R, ke.stiffness), options);
  REQUIRE(f1.certified);
  CHECK(f1.value == Approx(omega).epsilon(1e-10));

  // with the belt's own inertia at the joint (k - J_b omega^2 acts as k_e)
  const auto drive = drive_area_for_frequency(a, R, omega, options);
  REQUIRE(drive.status == Status::converged);
  const double area = drive.area;
  REQUIRE(area > 0);
  CHECK(a.drive_stiffness(area, R) > ke.stiffness);
  const auto f2 = clamped_frequency(a.clamped_chain(R, area), options);
  REQUIRE(f2.certified);
  CHECK(f2.value == Approx(omega).epsilon(1e-10));

  // above the rigid-drive fundamental no drive is stiff enough
  const double too_high = 1.01 * clamped_frequency(a.rigid_drive_chain(R), options).value;
  CHECK(drive_area_for_frequency(a, R, too_high, options).status == Status::failed);
}
