// SPDX-License-Identifier: MIT
/// \file
/// \brief The summary of a sampled step-like response: final value, peak, overshoot, rise time
/// and settling time (issue 14, item 3).
///
/// The response is given on a time grid (a TimeResponse's, for example) together with the value
/// it settles at, which for the exact expansion is known exactly (static_gain times the input's
/// final value) rather than guessed from the last sample. Crossing times are interpolated
/// linearly between samples, the peak by the parabola through the largest sample and its two
/// neighbours: the summary's error falls like dt^2 (crossings) and dt^3 (the peak) with the
/// sample spacing dt.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "flexarm/errors.hpp"

namespace flexarm {

template <class Scalar>
struct StepSummaryOptions {
  Scalar rise_low = Scalar(0.1);       ///< the rise time runs from this fraction of the move ...
  Scalar rise_high = Scalar(0.9);      ///< ... to this one (10 % to 90 % by default)
  Scalar settling_band = Scalar(0.02); ///< settled within this fraction of the move (2 %)
  /// The value the move starts from: 0 for a response from rest (the value before the input
  /// begins); nothing takes y at the first time.
  std::optional<Scalar> initial{};
  /// A move |final_value - initial| below this fraction of the largest |y - final_value| counts
  /// as none (a response that returns to where it started, up to rounding of its static value).
  Scalar no_move = Scalar(1e-6);
};

/// The move is d = final_value - initial (options.initial, else y at the first time); fractions
/// below are of |d|. Fields that the response does
/// not define are NaN: rise and settling times when it never crosses their levels on the grid
/// (or has not settled by its last time), overshoot and rise time when d = 0 (a response that
/// returns to where it started, e.g. a root moment after a step torque).
template <class Scalar>
struct StepSummary {
  Scalar initial = 0;      ///< where the move starts (options.initial, or y at the first time)
  Scalar final_value = 0;  ///< the value the response settles at (given)
  /// The largest |y| on the grid, with its sign, and its time (parabola through the largest
  /// sample and its neighbours).
  Scalar peak = 0, peak_time = 0;
  /// (the furthest excursion beyond final_value in the direction of the move) / |d|, >= 0: for
  /// a second-order system exp(-zeta pi / sqrt(1 - zeta^2)).
  Scalar overshoot = std::numeric_limits<Scalar>::quiet_NaN();
  /// From the first time y has covered rise_low of the move to the first time it has covered
  /// rise_high of it.
  Scalar rise_time = std::numeric_limits<Scalar>::quiet_NaN();
  /// The time after which |y - final_value| stays within settling_band |d| (or, when d = 0,
  /// within settling_band times the peak's distance from final_value) up to the last time.
  Scalar settling_time = std::numeric_limits<Scalar>::quiet_NaN();
  bool settled = false;  ///< whether it is within the band at the last time (settling_time is defined)
};

namespace detail {
/// The time where the line through (t0, y0) and (t1, y1) reaches level (y0 != y1).
template <class Scalar>
Scalar crossing(Scalar t0, Scalar y0, Scalar t1, Scalar y1, Scalar level) {
  return t0 + (t1 - t0) * (level - y0) / (y1 - y0);
}
}  // namespace detail

/// \brief The summary of a step-like response y(t) sampled at increasing times t.
/// \param t the times, strictly increasing, at least 3
/// \param y the response there (same size), finite
/// \param final_value the value the response settles at (for the exact expansion: G(0) times the
///   input's final value)
/// \param options the rise levels and the settling band
/// \throws invalid_argument naming "times" (size, order), "values" (size, not finite),
///   "final_value" (not finite) or the option ("rise_low", "rise_high", "settling_band")
template <class Scalar>
StepSummary<Scalar> step_summary(const std::vector<Scalar>& t, const std::vector<Scalar>& y, Scalar final_value,
                                 const StepSummaryOptions<Scalar>& options = {}) {
  using std::abs;
  FLEXARM_CHECK(t.size() >= 3, "times", "at least 3 times are needed, got " << t.size());
  FLEXARM_CHECK(y.size() == t.size(), "values", "one value per time: " << y.size() << " values for " << t.size() << " times");
  for (std::size_t k = 0; k < t.size(); ++k) {
    check_finite(t[k], "times");
    check_finite(y[k], "values");
    if (k > 0) FLEXARM_CHECK(t[k] > t[k - 1], "times", "must be strictly increasing (times " << k - 1 << " and " << k << ")");
  }
  check_finite(final_value, "final_value");
  if (options.initial) check_finite(*options.initial, "initial");
  FLEXARM_CHECK(options.no_move >= 0 && options.no_move < 1, "no_move", "must lie in [0, 1)");
  FLEXARM_CHECK(options.rise_low > 0 && options.rise_low < options.rise_high && options.rise_high < 1, "rise_low",
                "need 0 < rise_low < rise_high < 1");
  FLEXARM_CHECK(options.settling_band > 0 && options.settling_band < 1, "settling_band", "must lie in (0, 1)");

  StepSummary<Scalar> s;
  const std::size_t n = t.size();
  s.initial = options.initial ? *options.initial : y[0];
  s.final_value = final_value;
  Scalar excursion = 0;  // the largest |y - final_value|
  for (std::size_t k = 0; k < n; ++k) excursion = std::max(excursion, abs(y[k] - final_value));
  const Scalar raw_move = final_value - s.initial;
  const Scalar move = abs(raw_move) <= options.no_move * excursion ? Scalar(0) : raw_move;
  const Scalar direction = move >= 0 ? Scalar(1) : Scalar(-1);

  // the peak: the largest |y|, refined by the parabola through its neighbours
  std::size_t kp = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (abs(y[k]) > abs(y[kp])) kp = k;
  s.peak = y[kp];
  s.peak_time = t[kp];
  auto refine = [&](std::size_t k, Scalar& value, Scalar& time) {
    if (k == 0 || k + 1 >= n) return;
    // Lagrange parabola through (t[k-1], y[k-1]), (t[k], y[k]), (t[k+1], y[k+1]): its vertex
    const Scalar h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
    const Scalar d0 = (y[k] - y[k - 1]) / h0, d1 = (y[k + 1] - y[k]) / h1;
    const Scalar curvature = (d1 - d0) / (h0 + h1);  // half the second derivative
    if (curvature == Scalar(0)) return;
    const Scalar slope_at_k = d0 + curvature * h0;   // derivative of the parabola at t[k]
    const Scalar dt = -slope_at_k / (2 * curvature);
    if (!(abs(dt) <= std::max(h0, h1))) return;
    value = y[k] + slope_at_k * dt + curvature * dt * dt;
    time = t[k] + dt;
  };
  refine(kp, s.peak, s.peak_time);

  if (move != Scalar(0)) {
    // overshoot: the furthest excursion beyond the final value in the direction of the move
    std::size_t ko = 0;
    for (std::size_t k = 1; k < n; ++k)
      if (direction * y[k] > direction * y[ko]) ko = k;
    Scalar extreme = y[ko], extreme_time = t[ko];
    refine(ko, extreme, extreme_time);
    s.overshoot = std::max(Scalar(0), direction * (extreme - final_value) / abs(move));
    // rise: the first crossings of the two levels
    auto first_crossing = [&](Scalar fraction) {
      const Scalar level = s.initial + fraction * move;
      for (std::size_t k = 1; k < n; ++k)
        if (direction * (y[k] - level) >= 0) return detail::crossing(t[k - 1], y[k - 1], t[k], y[k], level);
      return std::numeric_limits<Scalar>::quiet_NaN();
    };
    s.rise_time = first_crossing(options.rise_high) - first_crossing(options.rise_low);
  }

  // settling: the last time outside the band, interpolated to the band's edge
  const Scalar width = options.settling_band * (move != Scalar(0) ? abs(move) : excursion);
  auto outside = [&](std::size_t k) { return abs(y[k] - final_value) > width; };
  s.settled = !outside(n - 1);
  if (s.settled) {
    s.settling_time = t[0];
    for (std::size_t k = n - 1; k-- > 0;)
      if (outside(k)) {
        const Scalar edge = final_value + (y[k] > final_value ? width : -width);
        s.settling_time = detail::crossing(t[k], y[k], t[k + 1], y[k + 1], edge);
        break;
      }
  }
  return s;
}

}  // namespace flexarm
