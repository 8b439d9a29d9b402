// SPDX-License-Identifier: MIT
/// \file
/// \brief What the design loop is asked to achieve (sec. 4.1).
#pragma once

#include <vector>

#include "flexarm/modal/fit_options.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// Which route gives a design's gains.
enum class DesignMethod {
  loop,  ///< the paper's model-update iteration (sec. 4.1)
  exact  ///< one joint, two target poles: the closed-form gains (design/exact_joint_gains.hpp)
};

inline const char* to_string(DesignMethod m) { return m == DesignMethod::exact ? "exact" : "loop"; }

/// How the measurements are fed back to the actuators.
enum class FeedbackStructure {
  static_output,  ///< u = -K y: needs at least as many sensors as model states
  observer        ///< an observer-based compensator (design/observer_design.hpp): any number of sensors
};

inline const char* to_string(FeedbackStructure f) { return f == FeedbackStructure::observer ? "observer" : "static"; }

template <class Scalar>
struct BasicDesignSpec {
  /// Desired poles of the modal model; a complex target stands for its conjugate too.
  std::vector<Complex<Scalar>> targets;
  int model_order = 2;              ///< states of the modal model (default: the dominant pair)
  /// |true - target| / |target| for every dominant pole: the stopping rule and condition (a) of
  /// the verdict. Relative, so that a design does not depend on the units (the paper's 6 decimals
  /// on poles of order one).
  Scalar tolerance = Scalar(1e-6);
  int max_iterations = 20;
  /// Closed-loop eigenvalues the verdict examines beyond the placed ones (the targets and, with
  /// an observer, its targets: checked_root_count). Spillover shows in the modes just above the
  /// modelled ones, so these are counted on top of the placed poles, never taken out of them.
  int check_modes = 8;
  Scalar light_damping = Scalar(0.02);  ///< damping ratio below which a mode is flagged
  BasicFitOptions<Scalar> fit{};
  DesignMethod method = DesignMethod::loop;
  /// Static output feedback, or an observer-based compensator (then observer_targets are needed).
  FeedbackStructure feedback = FeedbackStructure::static_output;
  /// Poles of the observer's error dynamics on the modal model (1/time), model_order of them with
  /// conjugates, in the open left half plane; for FeedbackStructure::observer only. Usually 2-5
  /// times faster than the targets, so that the estimate settles before the arm does.
  std::vector<Complex<Scalar>> observer_targets;
  /// Condition (b) of the verdict: every closed-loop root needs Re s < -stability_margin |s|.
  /// A safety margin above the roots' accuracy (~1e-12 relative), far below any damping a design
  /// would call stable (the lightest mode of Table 4-2's designs has damping ratio ~1e-4).
  Scalar stability_margin = Scalar(1e-9);
  /// The loop stops (diverged) when the modal model's fit residual exceeds this: the dominant
  /// poles no longer explain G(s) near them, so the next gains would be noise. Table 4-2's runs
  /// stay below 0.02; a runaway design reaches 1.
  Scalar max_fit_residual = Scalar(0.5);
  int max_step_halvings = 4;        ///< step control: halvings of a gain increment that made the error grow
  int stall_iterations = 6;         ///< iterations without a new smallest error before the loop stops (a cycle)
  /// Above this condition number of C the output gains K C^-1 are refused: the measurements do
  /// not observe the modelled modes independently.
  Scalar max_output_condition = Scalar(1e12);
  /// Each root search of the loop starts Muller from the previous certified roots (the last
  /// accepted iterate's, all of them; the open loop's in the first iteration) and from the poles
  /// the model update predicts (RootSearchOptions::seeds). The roots and their certificates are
  /// those of a search from scratch (to rounding); only the cost changes. false: every search
  /// from scratch (for comparison; not in the JSON spec).
  bool seed_searches = true;
};

/// The closed-loop roots a design's verdict examines (the lowest in magnitude, certified): every
/// target with its conjugate, the observer's targets with an observer (the compensator's states
/// are poles of the loop too), and check_modes more. With fewer, an observer design on a 4-state
/// model checked 10 roots, 8 of them placed, and called a loop that was unstable at the next
/// two modes "met" (examples/specs/two_link_strain_gauges.json).
template <class Scalar>
int checked_root_count(const BasicDesignSpec<Scalar>& spec) {
  std::size_t placed = complete_conjugates(spec.targets).size();
  if (spec.feedback == FeedbackStructure::observer) placed += complete_conjugates(spec.observer_targets).size();
  return static_cast<int>(placed) + spec.check_modes;
}

using DesignSpec = BasicDesignSpec<double>;

}  // namespace flexarm
