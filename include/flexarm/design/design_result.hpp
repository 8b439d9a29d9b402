// SPDX-License-Identifier: MIT
/// \file
/// \brief What a design returns: its iterations, gains, closed loop and verdict.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/design/design_spec.hpp"
#include "flexarm/design/exact_joint_gains.hpp"
#include "flexarm/design/verdict.hpp"
#include "flexarm/plant/compensator.hpp"
#include "flexarm/plant/plant.hpp"

namespace flexarm {
template <class Scalar>
struct DesignIteration {
  int index = 0;
  /// The true dominant poles of the exact model with this iteration's gains (iteration 0: the
  /// chain as given), tracked to the targets; conjugates included.
  std::vector<Complex<Scalar>> true_poles;
  /// Eigenvalues of the modal model this iteration designed on (the previous true poles), and the
  /// model's poles after placement (equal to the targets up to the placement's accuracy). Static
  /// feedback from fewer sensors than model states fits no model: model_poles is empty there and
  /// placed_poles are the targets whose exact pole conditions were solved.
  std::vector<Complex<Scalar>> model_poles, placed_poles;
  /// Observer designs: the poles asked of the model (targets, then observer targets), corrected
  /// by what the exact closed loop missed; empty for static feedback (it asks for the targets).
  std::vector<Complex<Scalar>> requested_poles;
  /// total kp, kv at the first actuated joint after this iteration (the chain's own and what
  /// the design folded in)
  Scalar position_gain = 0, velocity_gain = 0;
  /// m x p: the output feedback u = -K y the design has added to the plant so far (DesignResult::gains)
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> gains;
  Scalar fit_residual = 0;  ///< of the modal model's B (0 where no model is fitted)
  Scalar condition = 0;       ///< of the placement (PolePlacement::condition)
  Scalar error = 0;           ///< max over targets of |true pole - target|
  Scalar relative_error = 0;  ///< max over targets of |true pole - target| / |target|: the stopping rule's
  /// Fraction of the placement's gain increment taken: 1, or less where the full step made the
  /// error grow (step control).
  Scalar step = 1;
};

/// The exact one-joint design (design/exact_joint_gains.hpp) and its verdict, beside the loop's.
template <class Scalar>
struct ExactDesign {
  ExactJointGains<Scalar> gains;
  DesignVerdict<Scalar> verdict;  ///< of the closed loop with these gains (empty if gains failed)
};

template <class Scalar>
struct DesignResult {
  /// The loop's outcome: converged when its true dominant poles met the targets. Whether the
  /// design meets the specification is `verdict.specification_met`.
  Status status = Status::failed;
  std::string message;
  DesignMethod method = DesignMethod::loop;         ///< which route gave the gains below
  std::vector<DesignIteration<Scalar>> iterations;  ///< [0] is the starting point
  std::vector<Complex<Scalar>> targets;             ///< with conjugates completed
  std::size_t joint = 0;                            ///< the first actuated joint (element index)
  /// final total kp, kv of that joint (the best iterate if not converged): the whole design when
  /// it is one joint fed back its own angle and rate (joint_feedback)
  Scalar position_gain = 0, velocity_gain = 0;
  /// Whether the plant is one joint torque fed back its own joint's angle and/or rate (the
  /// paper's case): then the gains fold into the joint and the exact one-joint design applies.
  bool joint_feedback = false;
  /// m x p, rows the actuators and columns the sensors in the plant's order: the output feedback
  /// u = -K y (u in actuator units, y in sensor units) that the design adds to the plant as given.
  /// For joint feedback, the entries of the angle and rate columns are the added kp and kv.
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> gains;
  /// 2-norm condition of the last modal model's C (p x n): the error gain of K = K_x C^+.
  Scalar output_condition = 0;
  /// Which feedback the design computed (DesignSpec::feedback).
  FeedbackStructure feedback = FeedbackStructure::static_output;
  /// Observer designs: the compensator (u = -C x_c, x_c' = A x_c + B y, in the real modal
  /// coordinates of the model; closed_loop_plant carries it) and the observer targets with
  /// conjugates. `gains` is then zero: the compensator is the whole feedback.
  std::optional<BasicCompensator<Scalar>> compensator;
  std::vector<Complex<Scalar>> observer_targets;
  /// Static output feedback with fewer sensors than model states (design/static_output_design.hpp):
  /// the targets, with conjugates, that the gains could not place (beyond m p or m + p - 1
  /// conditions); empty otherwise. The verdict still judges the closed loop against them.
  std::vector<Complex<Scalar>> unplaced_targets;
  /// The plant with the final gains closed around it (BasicPlant::with_output_feedback).
  std::optional<BasicPlant<Scalar>> closed_loop_plant;
  /// The closed loop with the final gains against the targets (design/verdict.hpp). The
  /// accessors below read it; they hold no state of their own.
  DesignVerdict<Scalar> verdict;
  /// verdict.specification_met
  bool specification_met() const { return verdict.specification_met; }
  /// verdict.modes: every closed-loop eigenvalue the verdict examined (checked_root_count), classified
  const std::vector<ModeCheck<Scalar>>& higher_modes() const { return verdict.modes; }
  /// verdict.certified: the certificate of the closed-loop eigenvalue list (RootSet::certified)
  bool higher_modes_certified() const { return verdict.certified; }
  /// verdict.found: the roots found in the certificate's disc (RootSet::found_in_disc)
  int higher_modes_found() const { return verdict.found; }
  /// verdict.counted: the roots counted there (RootSet::counted_in_disc; nothing when unresolved)
  const std::optional<int>& higher_modes_counted() const { return verdict.counted; }
  bool dominant_placed = false;  ///< the targets are met and no other root dominates them ((a) and (c))
  std::vector<std::string> warnings;
  /// The chain with the final gains folded into its joints (closed_loop_plant's chain; the
  /// whole closed loop when joint_feedback).
  std::optional<BasicChain<Scalar>> closed_loop;
  /// The exact one-joint solution, when the plant is one actuated joint fed back its own angle
  /// and/or rate and the targets are two poles (computed for comparison, or as the design when
  /// DesignSpec::method is exact).
  std::optional<ExactDesign<Scalar>> exact;
};

}  // namespace flexarm
