// SPDX-License-Identifier: MIT
/// \file
/// \brief State-space design with frequency-domain model update (sec. 4.1), with a verdict.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "flexarm/control/pole_placement.hpp"
#include "flexarm/design/design_result.hpp"
#include "flexarm/design/design_spec.hpp"
#include "flexarm/design/design_steps.hpp"
#include "flexarm/design/exact_joint_gains.hpp"
#include "flexarm/design/observer_design.hpp"
#include "flexarm/design/static_output_design.hpp"
#include "flexarm/design/verdict.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/plant/plant_characteristic.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

namespace detail {

/// The gain increments of one model update (steps 2 and 3 of design()).
template <class Scalar>
struct GainUpdate {
  bool ok = false;
  std::string message;  ///< why not, when !ok
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> gains;  ///< m x p increment of K
  std::vector<Complex<Scalar>> placed_poles;
  Scalar fit_residual = 0, condition = 0, output_condition = 0;
  std::vector<std::string> warnings;
};

/// Modal model of the dominant poles, placement at the targets, u = -K_x x = -K_x C^+ y: the
/// increment of the output gains K (real for a real chain; C^+ = C^-1 when p = n).
template <class Scalar>
GainUpdate<Scalar> model_update(const BasicPlant<Scalar>& current, const std::vector<Complex<Scalar>>& dominant,
                                const std::vector<Complex<Scalar>>& targets, const BasicDesignSpec<Scalar>& spec) {
  using std::abs;
  using C = Complex<Scalar>;
  GainUpdate<Scalar> out;
  // Several inputs: K_x is not unique, and a placement on the complex modal coordinates may
  // pick non-conjugate eigenvectors for conjugate targets, whose gains are complex (their
  // imaginary part cannot be dropped). The real form (RealModalModel) makes the data real, and
  // the placement then gives conjugate eigenvectors and a real K; it needs the modelled poles
  // in root order (conjugates adjacent, zeros first). One input: K is unique, and the modal
  // coordinates in the tracked order keep the paper's arithmetic.
  const bool real_form = current.inputs() > 1;
  std::vector<C> modelled = dominant;
  if (real_form) sort_roots(modelled);
  Eigen::Matrix<C, Eigen::Dynamic, 1> lambda(static_cast<int>(modelled.size()));
  for (std::size_t k = 0; k < modelled.size(); ++k) lambda(static_cast<int>(k)) = modelled[k];
  ModalModel<Scalar> model;
  try {
    model = build_modal_model(current, lambda, spec.fit);
  } catch (const pole_error& e) {
    // every turn of a sample point met another eigenvalue: no model, a failed update, not a crash
    out.message = std::string("the modal model could not be fitted: ") + e.what();
    return out;
  }
  out.fit_residual = model.fit_residual;
  ComplexMatrix<Scalar> model_a = model.A(), model_b = model.B, model_c = model.C;
  if (real_form) {
    const auto r = model.to_real_form();
    model_a = r.A.template cast<C>();
    model_b = r.B.template cast<C>();
    model_c = r.C.template cast<C>();
  }
  const auto placement = place_poles<Scalar>(model_a, model_b, targets);
  out.condition = placement.condition;
  if (!placement.warning.empty()) out.warnings.push_back(placement.warning);
  if (placement.status != Status::converged) {
    out.message = "pole placement failed: " + placement.warning;
    return out;
  }
  Eigen::ComplexEigenSolver<ComplexMatrix<Scalar>> closed(model_a - model_b * placement.K);
  for (int k = 0; k < closed.eigenvalues().size(); ++k) out.placed_poles.push_back(closed.eigenvalues()(k));
  out.output_condition = model.output_condition();
  if (!(out.output_condition <= spec.max_output_condition)) {
    out.message = "the output matrix C is singular: the measurements do not observe the modelled modes (condition " +
                  std::to_string(static_cast<double>(out.output_condition)) + ")";
    return out;
  }
  ComplexMatrix<Scalar> gains;  // m x p
  if (model_c.rows() == model_c.cols()) {
    Eigen::FullPivLU<ComplexMatrix<Scalar>> clu(model_c);
    gains = placement.K * clu.inverse();
  } else {
    // more measurements than states: the least-squares inverse, exact on the model (C^+ C = I)
    gains = placement.K * Eigen::CompleteOrthogonalDecomposition<ComplexMatrix<Scalar>>(model_c).pseudoInverse();
  }
  out.gains = real_gain<Scalar>(gains, "the output gains have", out.warnings);
  out.ok = true;
  return out;
}

/// The exact one-joint design, if the plant and targets allow it (two target poles); `search`
/// carries the seeds (design(): the loop's closed-loop roots, which meet the same targets).
template <class Scalar>
std::optional<ExactDesign<Scalar>> exact_design(const BasicPlant<Scalar>& plant, std::size_t joint,
                                                const std::vector<Complex<Scalar>>& targets,
                                                const RootSearchOptions<Scalar>& search, const VerdictOptions<Scalar>& judge,
                                                DesignSearchLog* log) {
  if (targets.size() != 2) return std::nullopt;
  ExactDesign<Scalar> out;
  out.gains = exact_joint_gains(plant.chain(), joint, targets);
  if (out.gains.status == Status::converged) {
    const auto roots =
        logged_search(plant.chain().with_joint_gains(joint, out.gains.position_gain, out.gains.velocity_gain), search, -1, log);
    out.verdict = judge_closed_loop(roots, targets, judge);
  }
  return out;
}

/// The verdict's conclusions in the result (sec. 4.3.3: the closed-loop eigenvalues, as the
/// verdict classified them), shared by both routes.
template <class Scalar>
void conclude(DesignResult<Scalar>& result) {
  const auto& v = result.verdict;
  result.dominant_placed = v.targets_met && v.targets_dominant;
  for (const auto& f : v.failures) result.warnings.push_back(f);
  for (const auto& w : v.warnings) result.warnings.push_back(w);
  if (!v.specification_met && result.status == Status::converged)
    result.message += ", but the closed loop does not meet the specification (see warnings)";
  result.closed_loop = result.closed_loop_plant->chain();
}

/// The observer route after iteration 0: the iterations (observer_design.hpp), the compensator
/// of the best iterate and the verdict over all closed-loop roots, into `result`.
template <class Scalar>
void finish_observer_design(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec,
                                            const std::vector<Complex<Scalar>>& all_targets, const RootSearchOptions<Scalar>& search,
                                            const VerdictOptions<Scalar>& judge, RootSet<Scalar> open_roots, DesignResult<Scalar>& result,
                                            const std::function<void(const DesignIteration<Scalar>&)>& on_iteration,
                                            DesignSearchLog* log) {
  const std::size_t reported = result.iterations.size();
  auto outcome = observer_iterations(plant, spec, all_targets, search, std::move(open_roots), result, log);
  if (on_iteration)
    for (std::size_t k = reported; k < result.iterations.size(); ++k) on_iteration(result.iterations[k]);
  result.gains = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>::Zero(plant.inputs(), plant.outputs());
  result.compensator = outcome.best_compensator;
  result.closed_loop_plant = outcome.best_plant;
  if (outcome.best_compensator) {
    result.verdict = judge_closed_loop(outcome.best_roots, all_targets, judge);
  } else {
    result.verdict = DesignVerdict<Scalar>{};
    result.verdict.failures.push_back("no compensator was computed: " + result.message);
  }
  std::tie(result.position_gain, result.velocity_gain) = joint_gains(*result.closed_loop_plant, result.joint);
  conclude(result);
}

}  // namespace detail

/// \brief The design loop of sec. 4.1: static output feedback u = -K y from any sensors to any
/// actuators, designed on the modal model and checked on the exact closed loop.
///
///  1. exact model with the current gains closed around the plant (BasicPlant::with_output_feedback);
///  2. modal model of the tracked dominant poles (build_modal_model: Lambda, C, B by SVD fit,
///     all m columns of B at once);
///  3. place the model's poles at the targets (place_poles: Bass-Gura-type for one input, the
///     robust method for several; u = -K_x x), K_x C^+ = the increment of the physical output
///     gains K (C^+ = C^-1 when there are as many measurements as states) — real for a real chain;
///  4. add it to the loop, recompute the true poles of the exact closed loop, track them to the
///     targets; where the full increment makes the error grow, halve it (up to
///     max_step_halvings times) and keep the first that does not; each of these searches starts
///     from the model's placed poles and all the previous iterate's certified roots
///     (DesignSpec::seed_searches; the cost changes, not the roots or their certificate);
///  5. stop when every true pole is within `tolerance` of its target, relative to |target|
///     (converged); when the error has grown for three iterations in a row or the modal model no
///     longer fits G(s) (fit residual above max_fit_residual: diverged); when the error has not
///     improved for stall_iterations (stalled: a cycle); or at max_iterations.
/// Gains that feed a joint torque its own joint's angle or rate fold into the joint (the chain's
/// fast characteristic: the paper's case costs what it did); the others enter the exact model
/// through the block system (plant/plant_characteristic.hpp).
/// If the loop did not converge, the gains of its best iterate are kept. Then the closed loop
/// with those gains is judged (design/verdict.hpp): `specification_met` only when the targets
/// are met by certified roots, every root is stable and no other root dominates the targets.
/// With fewer measurements than model states, static feedback solves the exact pole conditions
/// det(I + K G(target)) = 0 for as many targets as its m p gains can place (all when m p >= n
/// allows, else the dominant ones within m + p - 1 conditions; design/static_output_design.hpp),
/// and the verdict judges the closed loop against every target. With DesignSpec::feedback
/// observer the feedback is an observer-based compensator instead (design/observer_design.hpp):
/// its states join the closed loop, whose poles, plant and compensator together, are found,
/// certified and judged against the targets and the observer targets.
/// For one joint fed back its own angle and rate with two target poles the exact gains
/// (design/exact_joint_gains.hpp) are computed too and judged the same way; DesignSpec::method
/// chooses which gives the result.
/// \param plant the arm with its initial gains, p sensors (at least one) and m actuators
/// \param spec targets (1/time) and options
/// \param on_iteration called with each iteration as it completes (progress output), if given
/// \param searches if given, every root search of the design is entered there (iteration,
///   evaluations, seeded, certified): the cost of the design, and what DesignSpec::seed_searches
///   saves
/// \return the iterations, the final gains K (m x p), the verdict; non-convergence is a status,
///   not an error
/// \throws invalid_argument for a plant or spec the loop cannot take (static feedback that can
///   place no target, targets in the right half plane, a modelled mode no actuator moves), naming
///   the field
/// \code
/// DesignSpec spec;
/// spec.targets = {{-1.36, 1.36}};
/// const auto result = design(plant, spec);  // Table 4-2, case 2: 5 iterations
/// \endcode
template <class Scalar>
DesignResult<Scalar> design(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec,
                            const std::function<void(const DesignIteration<Scalar>&)>& on_iteration = {},
                            DesignSearchLog* searches = nullptr) {
  using C = Complex<Scalar>;
  using Gains = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  DesignResult<Scalar> result;
  result.targets = detail::check_design(plant, spec);
  result.method = spec.method;
  result.joint_feedback = detail::is_joint_feedback(plant);
  for (const auto& a : plant.actuators())
    if (a.kind == ActuatorKind::joint_torque) {
      result.joint = a.element;
      break;
    }
  const std::size_t joint = result.joint;
  VerdictOptions<Scalar> judge;
  judge.tolerance = spec.tolerance;
  judge.stability_margin = spec.stability_margin;
  judge.light_damping = spec.light_damping;

  BasicPlant<Scalar> current = plant;
  Gains added = Gains::Zero(plant.inputs(), plant.outputs());  // K added so far
  const bool observer = spec.feedback == FeedbackStructure::observer;
  result.feedback = spec.feedback;
  // the targets the closed loop is judged against: an observer's poles are the loop's too
  std::vector<C> all_targets = result.targets;
  if (observer) {
    result.observer_targets = complete_conjugates(spec.observer_targets);
    all_targets.insert(all_targets.end(), result.observer_targets.begin(), result.observer_targets.end());
  }
  // static feedback from fewer sensors than model states: the exact pole conditions
  // (design/static_output_design.hpp), checked before any root is sought
  const bool partial_static = !observer && plant.outputs() < spec.model_order;
  if (partial_static) detail::check_static_output(plant, spec, result.targets);
  RootSearchOptions<Scalar> search;
  search.count = checked_root_count(spec);

  auto true_roots = detail::logged_search(current, search, 0, searches);
  // iteration 0: the dominant poles are the lowest-frequency ones
  DesignIteration<Scalar> it0;
  for (int k = 0; k < spec.model_order && k < static_cast<int>(true_roots.roots.size()); ++k)
    it0.true_poles.push_back(true_roots.roots[static_cast<std::size_t>(k)].value);
  FLEXARM_CHECK(static_cast<int>(it0.true_poles.size()) == spec.model_order, "design/model_order",
                "the chain has fewer than " << spec.model_order << " eigenvalues");
  detail::check_controllable(plant, it0.true_poles, true_roots.roots);
  std::tie(it0.position_gain, it0.velocity_gain) = detail::joint_gains(current, joint);
  it0.gains = added;
  std::tie(it0.error, it0.relative_error) = detail::target_error(detail::track(true_roots.roots, all_targets), all_targets);
  result.iterations.push_back(it0);
  if (on_iteration) on_iteration(it0);
  if (observer) {
    detail::finish_observer_design(plant, spec, all_targets, search, judge, std::move(true_roots), result, on_iteration, searches);
    return result;
  }
  if (partial_static) {
    detail::finish_static_output_design(plant, spec, search, judge, result, on_iteration, searches);
    detail::conclude(result);
    return result;
  }

  std::vector<C> dominant = it0.true_poles;
  std::size_t best = 0;  // the iterate with the smallest error
  auto best_roots = true_roots;
  auto current_roots = true_roots;  // the certified roots of `current`: the next searches' seeds
  BasicPlant<Scalar> best_plant = current;
  int growing = 0;
  result.status = Status::max_iterations;
  const auto tag = [](int iteration) { return "iteration " + std::to_string(iteration) + ": "; };
  for (int iteration = 1; iteration <= spec.max_iterations; ++iteration) {
    DesignIteration<Scalar> it;
    it.index = iteration;
    it.model_poles = dominant;
    const auto update = detail::model_update(current, dominant, result.targets, spec);
    it.fit_residual = update.fit_residual;
    it.condition = update.condition;
    result.output_condition = update.output_condition;
    for (const auto& w : update.warnings) result.warnings.push_back(tag(iteration) + w);
    if (!update.ok) {
      result.status = Status::failed;
      result.message = tag(iteration) + update.message;
      break;
    }
    it.placed_poles = update.placed_poles;
    // step control: the full increment, halved while it makes the error grow. Every trial's
    // search is seeded with the model's placed poles (where the update moves the dominant ones:
    // often further than a seed's reach from where they were, a quarter of their size) and all
    // the current roots (the other roots barely move)
    const Scalar previous_error = result.iterations.back().relative_error;
    std::vector<C> tracked;
    BasicPlant<Scalar> trial = current;
    const auto trial_search = detail::seeded_options(search, spec.seed_searches, update.placed_poles, &current_roots);
    for (int halving = 0;; ++halving) {
      trial = current.with_output_feedback(it.step * update.gains);
      true_roots = detail::logged_search(trial, trial_search, iteration, searches);
      tracked = detail::track(true_roots.roots, result.targets);
      std::tie(it.error, it.relative_error) = detail::target_error(tracked, result.targets);
      if (it.relative_error <= previous_error || halving == spec.max_step_halvings) break;
      it.step /= 2;
    }
    current = trial;
    current_roots = true_roots;
    added += it.step * update.gains;
    it.gains = added;
    std::tie(it.position_gain, it.velocity_gain) = detail::joint_gains(current, joint);
    dominant = tracked;
    it.true_poles = dominant;
    result.iterations.push_back(it);
    if (on_iteration) on_iteration(it);
    if (static_cast<int>(dominant.size()) != spec.model_order) {
      result.status = Status::failed;
      result.message = tag(iteration) + "the root search lost the dominant poles: " + true_roots.message;
      break;
    }
    if (it.relative_error < result.iterations[best].relative_error) {
      best = result.iterations.size() - 1;
      best_roots = true_roots;
      best_plant = current;
    }
    if (it.relative_error <= spec.tolerance) {
      result.status = Status::converged;
      result.message = "the true dominant poles meet the targets within " + std::to_string(static_cast<double>(spec.tolerance)) +
                       " (relative) after " + std::to_string(iteration) + " iterations";
      break;
    }
    if (!detail::is_finite(it.relative_error) || !added.allFinite()) {
      result.status = Status::failed;
      result.message = tag(iteration) + "the gains or the poles are no longer finite";
      break;
    }
    if (it.fit_residual > spec.max_fit_residual) {
      result.status = Status::diverged;
      result.message = tag(iteration) + "the modal model no longer fits the exact G(s) (fit residual " +
                       std::to_string(static_cast<double>(it.fit_residual)) + " > " +
                       std::to_string(static_cast<double>(spec.max_fit_residual)) +
                       "): the dominant poles have left the reach of the model";
      break;
    }
    growing = it.relative_error > previous_error ? growing + 1 : 0;
    if (growing >= 3) {
      result.status = Status::diverged;
      result.message = "the error grew for three iterations in a row (now " + std::to_string(static_cast<double>(it.relative_error)) +
                       " relative)";
      break;
    }
    if (static_cast<int>(result.iterations.size() - 1 - best) >= spec.stall_iterations) {
      result.status = Status::stalled;
      result.message = "the error has not improved for " + std::to_string(spec.stall_iterations) +
                       " iterations (best " + std::to_string(static_cast<double>(result.iterations[best].relative_error)) +
                       " relative, at iteration " + std::to_string(best) + "): the iterates cycle";
      break;
    }
  }
  if (result.status == Status::max_iterations)
    result.message = "the targets were not met within " + std::to_string(spec.max_iterations) + " iterations (error " +
                     std::to_string(static_cast<double>(result.iterations.back().relative_error)) + " relative)";
  if (result.status == Status::converged) {
    best_plant = current;
    best_roots = true_roots;
    best = result.iterations.size() - 1;
  } else {
    // never leave runaway gains: the best iterate's
    result.message += "; the gains of iteration " + std::to_string(best) + " (the smallest error) are kept";
  }
  result.gains = result.iterations[best].gains;
  result.closed_loop_plant = best_plant;
  result.verdict = judge_closed_loop(best_roots, result.targets, judge);

  if (result.joint_feedback)
    result.exact = detail::exact_design(plant, joint, result.targets,
                                        detail::seeded_options(search, spec.seed_searches, {}, &best_roots), judge, searches);
  if (spec.method == DesignMethod::exact) {
    FLEXARM_CHECK(result.joint_feedback, "design/method",
                  "the exact method is for one joint torque fed back its own joint's angle and rate");
    FLEXARM_CHECK(result.exact.has_value(), "design/method",
                  "the exact method places two poles (one conjugate pair or two real targets), the targets number "
                      << result.targets.size());
    if (result.exact->gains.status == Status::converged) {
      const auto [kp0, kv0] = detail::joint_gains(plant, joint);
      const Scalar kp = result.exact->gains.position_gain, kv = result.exact->gains.velocity_gain;
      result.closed_loop_plant = plant.with_joint_gains(joint, kp, kv);
      result.gains = Gains::Zero(plant.inputs(), plant.outputs());
      for (int i = 0; i < plant.outputs(); ++i)
        result.gains(0, i) = plant.sensors()[static_cast<std::size_t>(i)].kind == SensorKind::joint_angle ? kp - kp0 : kv - kv0;
      result.verdict = result.exact->verdict;
    } else {
      result.verdict = DesignVerdict<Scalar>{};
      result.verdict.failures.push_back("exact design: " + result.exact->gains.message);
    }
  }
  std::tie(result.position_gain, result.velocity_gain) = detail::joint_gains(*result.closed_loop_plant, joint);

  detail::conclude(result);
  return result;
}

}  // namespace flexarm
