// SPDX-License-Identifier: MIT
/// \file
/// \brief What a sizing (sec. 2) is asked to achieve, and the options of its solves.
#pragma once

#include <string>

#include "flexarm/errors.hpp"
#include "flexarm/roots/search.hpp"
#include "flexarm/sizing/arm.hpp"

namespace flexarm {

/// What a sizing is asked to achieve: a bang-bang move of `angle` in `time` (sec. 2.3) and a
/// clamped-actuator natural frequency of alpha x the servo bandwidth (sec. 2.2.2).
template <class Scalar>
struct BasicSizingProblem {
  BasicArm<Scalar> arm;
  Scalar angle = Scalar(3.14159265358979323846264338327950288L);  ///< theta (rad)
  Scalar time = Scalar(1);                                        ///< T (s)
  Scalar servo_bandwidth = 0;  ///< desired closed-loop bandwidth (rad/s)
  Scalar alpha = Scalar(3);    ///< clamped frequency / bandwidth; ~3 for position + velocity feedback
  /// Weight of the shoulder actuator's inertia in the quantity the material split minimises,
  /// elbow + shoulder_weight x shoulder (design rule 2). 1: "the total inertia experienced by all
  /// motors"; 0: the elbow actuator's alone (the belt then costs almost nothing).
  Scalar shoulder_weight = Scalar(1);

  void validate(const std::string& field) const {
    arm.validate(field + "/arm");
    check_positive(angle, field + "/motion/angle");
    check_positive(time, field + "/motion/time");
    check_positive(servo_bandwidth, field + "/stiffness/servo_bandwidth");
    check_positive(alpha, field + "/stiffness/alpha");
    check_nonnegative(shoulder_weight, field + "/stiffness/shoulder_weight");
  }

  /// The quantity the material split minimises (kg m^2).
  Scalar split_objective(const BasicActuatorInertia<Scalar>& j) const { return j.elbow + shoulder_weight * j.shoulder; }

  /// theta / T^2 (rad / s^2) of the strength-limited design: the actuator is sized for it.
  Scalar theta_over_T2() const { return angle / (time * time); }
  /// alpha x bandwidth (rad/s): the clamped-actuator natural frequency the arm must reach.
  Scalar required_clamped_frequency() const { return alpha * servo_bandwidth; }
};

/// Tolerances and search limits of the sizing, gathered in one place (the internal margins
/// are in detail/tolerances.hpp). Every tolerance here is an accuracy goal.
template <class Scalar>
struct BasicSizingOptions {
  /// Relative tolerance on R for R_strength and for the rigid-drive limit R_min. 1e-10: far
  /// below any engineering meaning, well above the ~1e-13 noise of the computed frequencies.
  Scalar radius_tolerance = Scalar(1e-10);
  /// Relative tolerance on R at the least-inertia optimum. The objective is flat there (an error
  /// d in R changes it by ~d^2), so 1e-7 in R is ~1e-14 in the inertia: rounding level.
  Scalar optimum_tolerance = Scalar(1e-7);
  /// The optimum is first bracketed on a log scan of R / R_min - 1 over [scan_low, scan_high].
  int scan_points = 60;
  Scalar scan_low = Scalar(1e-5);
  Scalar scan_high = Scalar(1e3);
  /// A verified design's first eigenvalue must match the required frequency to this (relative):
  /// the drive is solved from the exact characteristic function, so only rounding separates them.
  Scalar frequency_tolerance = Scalar(1e-8);
  int max_iterations = 300;
  RootSearchOptions<Scalar> roots = [] {
    RootSearchOptions<Scalar> o;
    o.count = 2;  // the fundamental conjugate pair
    return o;
  }();
};

using SizingProblem = BasicSizingProblem<double>;
using SizingOptions = BasicSizingOptions<double>;

}  // namespace flexarm
