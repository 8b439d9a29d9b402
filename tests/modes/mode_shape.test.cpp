// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/roots/search.hpp"

using namespace flexarm;

TEST_CASE("cantilever mode shapes match the closed form, also at high order", "[modes]") {
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  RootSearchOptions<double> options;
  options.count = 40;
  const auto roots = find_eigenvalues(beam, options);
  for (int n : {1, 2, 5, 20}) {
    const complex lambda = roots.roots[static_cast<std::size_t>(2 * n - 1)].value;
    const double b = std::sqrt(lambda.imag());
    const auto shape = mode_shape(beam, lambda, 41);
    CHECK(shape.residual < 1e-12);
    // w(x) ~ cosh bx - cos bx - sigma (sinh bx - sin bx), sigma = (cosh b + cos b)/(sinh b + sin b).
    // cosh bx - sigma sinh bx = e^{bx}(1 - sigma)/2 + e^{-bx}(1 + sigma)/2 with
    // 1 - sigma = (sin b - cos b - e^{-b}) / (sinh b + sin b), so that mode 20 (e^b ~ 1e27)
    // is evaluated without cancellation
    const double eb = std::exp(-b);
    const double sigma = (1 + eb * eb + 2 * eb * std::cos(b)) / (1 - eb * eb + 2 * eb * std::sin(b));
    auto w = [&](double x) {
      const double grow = std::exp(b * (x - 1)) * (std::sin(b) - std::cos(b) - eb) / (1 - eb * eb + 2 * eb * std::sin(b));
      return grow + std::exp(-b * x) * (1 + sigma) / 2 - std::cos(b * x) + sigma * std::sin(b * x);
    };
    const double tip = w(1.0);
    double worst = 0;
    for (const auto& p : shape.samples) {
      const double expected = w(p.z) / tip;
      worst = std::max(worst, std::abs(-p.state(kMinusW) - expected));
    }
    INFO("mode " << n << " worst " << worst);
    // the closed form itself loses ~1e-12 at mode 20 through sigma's rounding
    CHECK(worst < 1e-9);
    // boundary conditions: w = psi = 0 at the root, M = V = 0 at the tip (relative to the
    // largest M, V along the beam)
    double mv = 0;
    for (const auto& p : shape.samples) mv = std::max({mv, std::abs(p.state(kMoment)), std::abs(p.state(kShear))});
    CHECK(std::abs(shape.samples.front().state(kMinusW)) < 1e-12);
    CHECK(std::abs(shape.samples.front().state(kPsi)) < 1e-12 * b);
    CHECK(std::abs(shape.samples.back().state(kMoment)) < 1e-11 * mv);
    CHECK(std::abs(shape.samples.back().state(kShear)) < 1e-11 * mv);
  }
}

TEST_CASE("mode shapes of a pinned-pinned beam are normalised by slope", "[modes]") {
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::pinned, Boundary::pinned);
  const complex lambda(0, 3.141592653589793 * 3.141592653589793);  // sin(pi x), omega = pi^2
  const auto shape = mode_shape(beam, lambda, 11);
  // psi = -w' = -pi cos(pi x) / pi at x = 0 after normalising psi to 1 there
  for (const auto& p : shape.samples) CHECK(std::abs(p.state(kPsi) - std::cos(3.141592653589793 * p.z)) < 1e-9);
}

TEST_CASE("an exactly singular A(lambda) still gives its null vector (the SVD fallback)", "[modes]") {
  // a free joint (k = 0) at s = 0: the outboard beam turns rigidly about the joint. The elimination
  // meets an exactly zero pivot here (entries at s = 0 are exact), so this takes the SVD path;
  // the checks hold on either path.
  const Chain arm({Beam{0.5, 1, 1}, RotaryJoint{0, 0, 0, 0, true}, Beam{0.5, 1, 1}}, Boundary::clamped, Boundary::free);
  const auto shape = mode_shape(arm, complex(0, 0), 5);
  CHECK(shape.residual < 1e-14);  // rounding of |A| |x| (observed 1.5e-16)
  // w = 0 inboard, w = (z - 0.5) / 0.5 outboard (tip normalised to 1), psi = -w' = -2 there
  for (const auto& p : shape.samples) {
    const double w = p.element == 0 ? 0.0 : (p.z - 0.5) / 0.5;
    INFO("z " << p.z);
    CHECK(std::abs(-p.state(kMinusW) - w) < 1e-13);
    CHECK(std::abs(p.state(kMoment)) < 1e-13);
  }
  CHECK(std::abs(shape.joint_angles[1] - complex(-2, 0)) < 1e-13);  // psi jumps by theta, 0 -> -2
}
