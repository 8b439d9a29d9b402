// SPDX-License-Identifier: MIT
// The step-response summary (response/step_summary.hpp) against closed forms: a first-order lag
// (rise ln 9, settling ln 50, no overshoot) and a second-order oscillator (overshoot
// exp(-zeta pi / sqrt(1 - zeta^2)) at the peak time pi / omega_d; the settling time against a
// bisection of the closed form itself).
#include "flexarm/response/step_summary.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

using namespace flexarm;

namespace {

const double kPi = 3.14159265358979323846;

std::vector<double> grid(double horizon, int points) {
  std::vector<double> t(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k) t[static_cast<std::size_t>(k)] = horizon * k / (points - 1);
  return t;
}

std::vector<double> sample(const std::vector<double>& t, const std::function<double(double)>& f) {
  std::vector<double> y;
  for (double x : t) y.push_back(f(x));
  return y;
}

/// The root of f in [a, b] (f(a), f(b) of opposite signs) by bisection to rounding.
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200 && b - a > 1e-15 * std::max(1.0, std::abs(b)); ++i) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm > 0) == (fa > 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

TEST_CASE("step summary of a first-order lag: rise time ln 9, settling time ln 50, no overshoot", "[step_summary]") {
  const auto t = grid(10, 10001);  // dt = 1e-3
  const auto y = sample(t, [](double x) { return 2 * (1 - std::exp(-x)); });
  const auto s = step_summary(t, y, 2.0);
  CHECK(s.initial == 0.0);
  CHECK(s.final_value == 2.0);
  // linear interpolation of a crossing errs by ~ y'' dt^2 / (8 y') = dt^2 / 8 = 1.25e-7 here
  CHECK(std::abs(s.rise_time - std::log(9.0)) <= 1e-6);           // e^{-t} from 0.9 to 0.1
  CHECK(std::abs(s.settling_time - std::log(50.0)) <= 1e-6);      // e^{-t} = 0.02
  CHECK(s.settled);
  CHECK(s.overshoot == 0.0);  // monotone: the furthest excursion is below the final value
  // the peak is the last sample: the response still rises there (no refinement at the end)
  CHECK(s.peak == y.back());
  CHECK(s.peak_time == 10.0);
}

TEST_CASE("step summary of a second-order oscillator: overshoot exp(-zeta pi / sqrt(1 - zeta^2)) at pi / omega_d",
          "[step_summary]") {
  for (const double zeta : {0.1, 0.3, 0.707}) {
    const double wn = 2.0, wd = wn * std::sqrt(1 - zeta * zeta);
    // the unit-step response of wn^2 / (s^2 + 2 zeta wn s + wn^2), scaled by -3 (a move downward)
    const auto unit = [&](double x) {
      return 1 - std::exp(-zeta * wn * x) * (std::cos(wd * x) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * x));
    };
    const double amplitude = -3;
    const auto t = grid(30, 3001);  // dt = 0.01, omega_d dt <= 0.02
    const auto y = sample(t, [&](double x) { return amplitude * unit(x); });
    const auto s = step_summary(t, y, amplitude);
    INFO("zeta " << zeta << ": overshoot " << s.overshoot << ", peak time " << s.peak_time << ", rise " << s.rise_time
                 << ", settling " << s.settling_time);
    const double overshoot = std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta));
    // the parabola through three samples errs by ~ |y'''| dt^3 at the peak: (wn^3 |A|) 1e-6 ~ 2e-5 of the move
    CHECK(std::abs(s.overshoot - overshoot) <= 2e-5);
    CHECK(std::abs(s.peak_time - kPi / wd) <= 1e-3);
    CHECK(std::abs(s.peak - amplitude * (1 + overshoot)) <= 6e-5);
    // rise and settling times against the closed form's own crossings (bisection)
    const double t10 = bisect([&](double x) { return unit(x) - 0.1; }, 0, kPi / wd);
    const double t90 = bisect([&](double x) { return unit(x) - 0.9; }, 0, kPi / wd);
    CHECK(std::abs(s.rise_time - (t90 - t10)) <= 1e-4);  // linear interpolation: ~ dt^2 |y''| / |y'|
    // settling: the last time |unit - 1| = 0.02 before the horizon, found on a 1e-4 scan then bisected
    double last = 0;
    for (double x = 0; x < 30; x += 1e-4)
      if (std::abs(unit(x) - 1) > 0.02) last = x;
    const double edge = unit(last) > 1 ? 1.02 : 0.98;
    const double truth = bisect([&](double x) { return unit(x) - edge; }, last, last + 1e-4);
    CHECK(s.settled);
    CHECK(std::abs(s.settling_time - truth) <= 1e-4);
    // the envelope bound: settled once e^{-zeta wn t} / sqrt(1 - zeta^2) <= 0.02
    CHECK(s.settling_time <= std::log(1 / (0.02 * std::sqrt(1 - zeta * zeta))) / (zeta * wn) + 1e-9);
  }
}

TEST_CASE("step summary: a response that returns to its start, one that has not settled, bad input", "[step_summary]") {
  const auto t = grid(10, 1001);
  SECTION("d = 0 (a root moment after a torque step): no overshoot or rise time, the peak and settling still defined") {
    const auto y = sample(t, [](double x) { return x * std::exp(-x); });  // peak 1/e at t = 1, back to 0
    const auto s = step_summary(t, y, 0.0);
    CHECK(std::isnan(s.overshoot));
    CHECK(std::isnan(s.rise_time));
    CHECK(std::abs(s.peak - std::exp(-1.0)) <= 1e-6);  // parabola at dt = 0.01: ~ y''' dt^3
    CHECK(std::abs(s.peak_time - 1.0) <= 1e-3);
    // within 2 % of the peak, x e^{-x} = 0.02 / e, after the peak
    const double truth = bisect([](double x) { return x * std::exp(-x) - 0.02 * std::exp(-1.0); }, 2, 10);
    CHECK(std::abs(s.settling_time - truth) <= 1e-4);
  }
  SECTION("a move within rounding of none counts as none; the start given explicitly") {
    // a root moment from the expansion: -e_0 (1e-4) at t = 0, a static value 1e-16 that is 0
    const auto y = sample(t, [](double x) { return x * std::exp(-x) - (x == 0 ? 1e-4 : 0); });
    StepSummaryOptions<double> o;
    o.initial = 0.0;
    const auto s = step_summary(t, y, 1e-16, o);
    CHECK(s.initial == 0.0);
    CHECK(std::isnan(s.overshoot));
    const auto moved = step_summary(t, y, 0.5, o);  // a real move: 0.5 of a response of size 1/e
    CHECK(std::abs(moved.overshoot) <= 1e-12);  // x e^{-x} never exceeds 0.5
    CHECK_FALSE(std::isnan(moved.overshoot));
  }
  SECTION("not settled by the last time: settling time NaN") {
    const auto y = sample(t, [](double x) { return 1 - std::cos(x); });  // undamped
    const auto s = step_summary(t, y, 1.0);
    CHECK_FALSE(s.settled);
    CHECK(std::isnan(s.settling_time));
    CHECK(std::abs(s.overshoot - 1.0) <= 1e-6);
  }
  SECTION("bad input names the field") {
    const std::vector<double> two = {0, 1};
    CHECK_THROWS_WITH(step_summary(two, two, 1.0), Catch::StartsWith("times: at least 3 times"));
    CHECK_THROWS_WITH(step_summary(t, std::vector<double>(3, 0.0), 1.0), Catch::StartsWith("values: one value per time"));
    std::vector<double> back = t;
    back[5] = back[4];
    CHECK_THROWS_WITH(step_summary(back, t, 1.0), Catch::StartsWith("times: must be strictly increasing"));
    CHECK_THROWS_WITH(step_summary(t, t, std::numeric_limits<double>::infinity()), Catch::StartsWith("final_value"));
    StepSummaryOptions<double> o;
    o.settling_band = 0;
    CHECK_THROWS_WITH(step_summary(t, t, 1.0, o), Catch::StartsWith("settling_band"));
  }
}
