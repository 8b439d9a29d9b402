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
#include <vector>

#include "flexarm/control/pole_placement.hpp"
#include "flexarm/design/design_spec.hpp"
#include "flexarm/design/exact_joint_gains.hpp"
#include "flexarm/design/verdict.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

template <class Scalar>
struct DesignIteration {
  int index = 0;
  /// The true dominant poles of the exact model with this iteration's gains (iteration 0: the
  /// chain as given), tracked to the targets; conjugates included.
  std::vector<Complex<Scalar>> true_poles;
  /// Eigenvalues of the modal model this iteration designed on (the previous true poles), and the
  /// model's poles after placement (equal to the targets up to the placement's accuracy).
  std::vector<Complex<Scalar>> model_poles, placed_poles;
  Scalar position_gain = 0, velocity_gain = 0;  ///< total kp, kv at the joint after this iteration
  Scalar fit_residual = 0;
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
  std::size_t joint = 0;                            ///< the controlled joint (element index)
  Scalar position_gain = 0, velocity_gain = 0;      ///< final total kp, kv (the best iterate if not converged)
  /// The closed loop with the final gains against the targets (design/verdict.hpp).
  DesignVerdict<Scalar> verdict;
  bool specification_met = false;                   ///< verdict.specification_met
  std::vector<ModeCheck<Scalar>> higher_modes;      ///< the first check_modes closed-loop eigenvalues, classified
  /// The certificate of the closed-loop eigenvalue list (RootSet::certified and its counts).
  bool higher_modes_certified = false;
  int higher_modes_found = 0, higher_modes_counted = -1;
  bool dominant_placed = false;  ///< the targets are met and no other root dominates them ((a) and (c))
  std::vector<std::string> warnings;
  std::optional<BasicChain<Scalar>> closed_loop;  ///< the chain with the final gains
  /// The exact one-joint solution, when the plant is one actuated joint fed back its own angle
  /// and/or rate and the targets are two poles (computed for comparison, or as the design when
  /// DesignSpec::method is exact).
  std::optional<ExactDesign<Scalar>> exact;
};

namespace detail {

/// For each target the nearest root not yet taken (the dominant poles tracked to the prediction).
template <class Scalar>
std::vector<Complex<Scalar>> track(const std::vector<Root<Scalar>>& roots, const std::vector<Complex<Scalar>>& targets) {
  using std::abs;
  std::vector<Complex<Scalar>> out;
  std::vector<bool> taken(roots.size(), false);
  for (const auto& t : targets) {
    std::size_t best = roots.size();
    for (std::size_t k = 0; k < roots.size(); ++k)
      if (!taken[k] && (best == roots.size() || abs(roots[k].value - t) < abs(roots[best].value - t))) best = k;
    if (best == roots.size()) break;
    taken[best] = true;
    out.push_back(roots[best].value);
  }
  return out;
}

/// Validation phase: the plant and the spec fit the loop (one joint torque, its own angle and/or
/// rate, as many measurements as model states, targets in the open left half plane). Returns the
/// targets with their conjugates.
template <class Scalar>
std::vector<Complex<Scalar>> check_design(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec) {
  const auto& sensors = plant.sensors();
  const auto& actuators = plant.actuators();
  FLEXARM_CHECK(actuators.size() == 1 && actuators[0].kind == ActuatorKind::joint_torque, "actuators",
                "the design loop folds output feedback into one actuated joint: exactly one joint_torque actuator is needed");
  const std::size_t joint = actuators[0].element;
  for (std::size_t i = 0; i < sensors.size(); ++i)
    FLEXARM_CHECK((sensors[i].kind == SensorKind::joint_angle || sensors[i].kind == SensorKind::joint_rate) &&
                      sensors[i].element == joint,
                  "sensors/" + std::to_string(i),
                  "the design loop needs the angle and/or rate of the actuated joint " << joint
                      << " (other feedback cannot be folded into the joint's spring and damper)");
  FLEXARM_CHECK(spec.model_order >= 1, "design/model_order", "must be at least 1");
  FLEXARM_CHECK(static_cast<int>(sensors.size()) == spec.model_order, "design/model_order",
                "output feedback u = k' C^-1 y needs as many measurements as model states (" << sensors.size()
                                                                                              << " sensors, model order "
                                                                                              << spec.model_order << ")");
  auto targets = complete_conjugates(spec.targets);
  FLEXARM_CHECK(static_cast<int>(targets.size()) == spec.model_order, "design/targets",
                "with conjugates the targets number " << targets.size() << ", the model order is " << spec.model_order);
  for (const auto& t : targets)
    FLEXARM_CHECK(t.real() < Scalar(0), "design/targets", "every target must lie in the open left half plane");
  FLEXARM_CHECK(spec.tolerance > Scalar(0), "design/tolerance", "must be positive");
  FLEXARM_CHECK(spec.max_iterations >= 1, "design/max_iterations", "must be at least 1");
  FLEXARM_CHECK(spec.max_fit_residual > Scalar(0), "design/max_fit_residual", "must be positive");
  FLEXARM_CHECK(spec.stability_margin >= Scalar(0), "design/stability_margin", "must not be negative");
  return targets;
}

/// An actuator moves a mode when its participation (ModeReadings) exceeds this: rounding
/// leaves ~1e-15 where it does no work at all, and an actuator merely close to a node of the
/// mode stays far above (a safety margin, not an accuracy goal).
template <class Scalar>
constexpr Scalar kParticipationTolerance = Scalar(1e-8);

/// Before any iteration: every modelled mode must be movable by the actuators (the rank of
/// their participation, for repeated modes), or no gain can place it; throws naming the mode.
template <class Scalar>
void check_controllable(const BasicPlant<Scalar>& plant, const std::vector<Complex<Scalar>>& modelled) {
  using std::abs;
  for (std::size_t k = 0; k < modelled.size(); ++k) {
    const Complex<Scalar> l = modelled[k];
    if (l.imag() < Scalar(0) || (k > 0 && l == modelled[k - 1])) continue;  // checked with its conjugate or its twin
    const auto readings = mode_readings(plant, l);
    const int shapes = static_cast<int>(readings.participation.cols());
    Eigen::JacobiSVD<ComplexMatrix<Scalar>> svd(readings.participation);
    int rank = 0;
    for (int i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()(i) > kParticipationTolerance<Scalar>;
    if (rank == shapes) continue;
    std::ostringstream why;
    why << "modelled mode " << k + 1 << " (s = " << l.real() << (l.imag() < 0 ? " - " : " + ") << abs(l.imag()) << "i";
    if (l == Complex<Scalar>(0)) why << ", " << (shapes == 1 ? "a rigid-body motion" : "rigid-body motions");
    why << ") cannot be moved by the actuators: ";
    if (shapes > 1) why << (shapes - rank) << " of the " << shapes << " independent motions there are beyond their reach";
    else {
      why << "none does work on it (";
      for (int a = 0; a < plant.inputs(); ++a) {
        const auto& act = plant.actuators()[static_cast<std::size_t>(a)];
        why << (a ? "; " : "") << to_string(act.kind) << " at element " << act.element
            << (act.kind == ActuatorKind::joint_torque ? ": the joint does not turn in this mode" : ": the point does not move in this mode");
      }
      why << ")";
    }
    throw invalid_argument("actuators: " + why.str());
  }
}

/// max over targets of |pole - target| (absolute and relative to |target|).
template <class Scalar>
std::pair<Scalar, Scalar> target_error(const std::vector<Complex<Scalar>>& poles, const std::vector<Complex<Scalar>>& targets) {
  using std::abs;
  Scalar e = 0, r = 0;
  for (std::size_t k = 0; k < poles.size() && k < targets.size(); ++k) {
    e = std::max(e, abs(poles[k] - targets[k]));
    r = std::max(r, abs(poles[k] - targets[k]) / abs(targets[k]));
  }
  if (poles.size() < targets.size()) e = r = std::numeric_limits<Scalar>::infinity();
  return {e, r};
}

/// The gain increments of one model update (steps 2 and 3 of design()).
template <class Scalar>
struct GainUpdate {
  bool ok = false;
  std::string message;  ///< why not, when !ok
  Scalar position = 0, velocity = 0;
  std::vector<Complex<Scalar>> placed_poles;
  Scalar fit_residual = 0, condition = 0;
  std::vector<std::string> warnings;
};

/// Modal model of the dominant poles, placement at the targets, u = -K x = -K C^{-1} y mapped to
/// increments of the measured joint angle (kp) and rate (kv) gains.
template <class Scalar>
GainUpdate<Scalar> model_update(const BasicPlant<Scalar>& current, const std::vector<Complex<Scalar>>& dominant,
                                const std::vector<Complex<Scalar>>& targets, const BasicDesignSpec<Scalar>& spec) {
  using std::abs;
  using C = Complex<Scalar>;
  GainUpdate<Scalar> out;
  Eigen::Matrix<C, Eigen::Dynamic, 1> lambda(static_cast<int>(dominant.size()));
  for (std::size_t k = 0; k < dominant.size(); ++k) lambda(static_cast<int>(k)) = dominant[k];
  const auto model = build_modal_model(current, lambda, spec.fit);
  out.fit_residual = model.fit_residual;
  const auto placement = place_poles<Scalar>(model.A(), model.B, targets);
  out.condition = placement.condition;
  if (!placement.warning.empty()) out.warnings.push_back(placement.warning);
  if (placement.status != Status::converged) {
    out.message = "pole placement failed: " + placement.warning;
    return out;
  }
  Eigen::ComplexEigenSolver<ComplexMatrix<Scalar>> closed(model.A() - model.B * placement.K);
  for (int k = 0; k < closed.eigenvalues().size(); ++k) out.placed_poles.push_back(closed.eigenvalues()(k));
  Eigen::FullPivLU<ComplexMatrix<Scalar>> clu(model.C);
  if (!clu.isInvertible() || model.output_condition() > spec.max_output_condition) {
    out.message = "the output matrix C is singular: the measurements do not observe the modelled modes";
    return out;
  }
  const ComplexMatrix<Scalar> gains = placement.K * clu.inverse();  // 1 x p
  Scalar imaginary = 0, size = 0;
  for (int i = 0; i < current.outputs(); ++i) {
    const C g = gains(0, i);
    imaginary = std::max(imaginary, abs(g.imag()));
    size = std::max(size, abs(g));
    (current.sensors()[static_cast<std::size_t>(i)].kind == SensorKind::joint_angle ? out.position : out.velocity) += g.real();
  }
  if (imaginary > Scalar(1e-8) * std::max(size, Scalar(1)))
    out.warnings.push_back("the output gains have an imaginary part of " + std::to_string(static_cast<double>(imaginary)) +
                           " (dropped)");
  out.ok = true;
  return out;
}

/// The exact one-joint design, if the plant and targets allow it (two target poles).
template <class Scalar>
std::optional<ExactDesign<Scalar>> exact_design(const BasicPlant<Scalar>& plant, std::size_t joint,
                                                const std::vector<Complex<Scalar>>& targets,
                                                const RootSearchOptions<Scalar>& search, const VerdictOptions<Scalar>& judge) {
  if (targets.size() != 2) return std::nullopt;
  ExactDesign<Scalar> out;
  out.gains = exact_joint_gains(plant.chain(), joint, targets);
  if (out.gains.status == Status::converged) {
    const auto roots = find_eigenvalues(plant.chain().with_joint_gains(joint, out.gains.position_gain, out.gains.velocity_gain), search);
    out.verdict = judge_closed_loop(roots, targets, judge);
  }
  return out;
}

}  // namespace detail

/// \brief The design loop of sec. 4.1 for one actuated joint with angle and/or rate feedback.
///
///  1. exact model (transfer matrices) with the current joint gains;
///  2. modal model of the tracked dominant poles (build_modal_model: Lambda, C, B by SVD fit);
///  3. place the model's poles at the targets (u = -K x), K C^{-1} = physical gain increments
///     on the measured joint angle (kp) and rate (kv) — real for a real chain;
///  4. add them to the joint, recompute the true poles from det P_h(s) = 0, track them to the
///     targets; where the full increment makes the error grow, halve it (up to
///     max_step_halvings times) and keep the first that does not;
///  5. stop when every true pole is within `tolerance` of its target, relative to |target|
///     (converged); when the error has grown for three iterations in a row or the modal model no
///     longer fits G(s) (fit residual above max_fit_residual: diverged); when the error has not
///     improved for stall_iterations (stalled: a cycle); or at max_iterations.
/// If the loop did not converge, the gains of its best iterate are kept. Then the closed loop
/// with those gains is judged (design/verdict.hpp): `specification_met` only when the targets
/// are met by certified roots, every root is stable and no other root dominates the targets.
/// For one joint with two target poles the exact gains (design/exact_joint_gains.hpp) are
/// computed too and judged the same way; DesignSpec::method chooses which gives the result.
/// \param plant the arm with its initial joint gains, the joint's angle and/or rate as sensors
///   (as many as model_order) and one joint_torque actuator
/// \param spec targets (1/time) and options
/// \param on_iteration called with each iteration as it completes (progress output), if given
/// \return the iterations, the final gains, the verdict; non-convergence is a status, not an error
/// \code
/// DesignSpec spec;
/// spec.targets = {{-1.36, 1.36}};
/// const auto result = design(plant, spec);  // Table 4-2, case 2: 5 iterations
/// \endcode
template <class Scalar>
DesignResult<Scalar> design(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec,
                            const std::function<void(const DesignIteration<Scalar>&)>& on_iteration = {}) {
  using C = Complex<Scalar>;
  DesignResult<Scalar> result;
  result.targets = detail::check_design(plant, spec);
  result.method = spec.method;
  const std::size_t joint = plant.actuators()[0].element;
  result.joint = joint;
  VerdictOptions<Scalar> judge;
  judge.tolerance = spec.tolerance;
  judge.stability_margin = spec.stability_margin;
  judge.light_damping = spec.light_damping;

  const auto& j0 = plant.chain().joint(joint);
  Scalar kp = j0.position_gain, kv = j0.velocity_gain;
  BasicPlant<Scalar> current = plant;
  RootSearchOptions<Scalar> search;
  search.count = std::max(spec.model_order + 2, spec.check_modes);

  auto true_roots = find_eigenvalues(current.chain(), search);
  // iteration 0: the dominant poles are the lowest-frequency ones
  DesignIteration<Scalar> it0;
  for (int k = 0; k < spec.model_order && k < static_cast<int>(true_roots.roots.size()); ++k)
    it0.true_poles.push_back(true_roots.roots[static_cast<std::size_t>(k)].value);
  FLEXARM_CHECK(static_cast<int>(it0.true_poles.size()) == spec.model_order, "design/model_order",
                "the chain has fewer than " << spec.model_order << " eigenvalues");
  detail::check_controllable(plant, it0.true_poles);
  it0.position_gain = kp;
  it0.velocity_gain = kv;
  std::tie(it0.error, it0.relative_error) = detail::target_error(detail::track(true_roots.roots, result.targets), result.targets);
  result.iterations.push_back(it0);
  if (on_iteration) on_iteration(it0);

  std::vector<C> dominant = it0.true_poles;
  std::size_t best = 0;  // the iterate with the smallest error
  auto best_roots = true_roots;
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
    for (const auto& w : update.warnings) result.warnings.push_back(tag(iteration) + w);
    if (!update.ok) {
      result.status = Status::failed;
      result.message = tag(iteration) + update.message;
      break;
    }
    it.placed_poles = update.placed_poles;
    // step control: the full increment, halved while it makes the error grow
    const Scalar previous_error = result.iterations.back().relative_error;
    std::vector<C> tracked;
    for (int halving = 0;; ++halving) {
      it.position_gain = kp + it.step * update.position;
      it.velocity_gain = kv + it.step * update.velocity;
      true_roots = find_eigenvalues(current.with_joint_gains(joint, it.position_gain, it.velocity_gain).chain(), search);
      tracked = detail::track(true_roots.roots, result.targets);
      std::tie(it.error, it.relative_error) = detail::target_error(tracked, result.targets);
      if (it.relative_error <= previous_error || halving == spec.max_step_halvings) break;
      it.step /= 2;
    }
    kp = it.position_gain;
    kv = it.velocity_gain;
    current = current.with_joint_gains(joint, kp, kv);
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
    }
    if (it.relative_error <= spec.tolerance) {
      result.status = Status::converged;
      result.message = "the true dominant poles meet the targets within " + std::to_string(static_cast<double>(spec.tolerance)) +
                       " (relative) after " + std::to_string(iteration) + " iterations";
      break;
    }
    if (!detail::is_finite(it.relative_error) || !detail::is_finite(kp) || !detail::is_finite(kv)) {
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
  if (result.status != Status::converged) {
    // never leave runaway gains: the best iterate's
    const auto& b = result.iterations[best];
    kp = b.position_gain;
    kv = b.velocity_gain;
    true_roots = best_roots;
    result.message += "; the gains of iteration " + std::to_string(best) + " (the smallest error) are kept";
  }
  result.position_gain = kp;
  result.velocity_gain = kv;
  result.verdict = judge_closed_loop(true_roots, result.targets, judge);

  result.exact = detail::exact_design(plant, joint, result.targets, search, judge);
  if (spec.method == DesignMethod::exact) {
    FLEXARM_CHECK(result.exact.has_value(), "design/method",
                  "the exact method places two poles (one conjugate pair or two real targets), the targets number "
                      << result.targets.size());
    if (result.exact->gains.status == Status::converged) {
      kp = result.exact->gains.position_gain;
      kv = result.exact->gains.velocity_gain;
      result.position_gain = kp;
      result.velocity_gain = kv;
      result.verdict = result.exact->verdict;
    } else {
      result.verdict = DesignVerdict<Scalar>{};
      result.verdict.failures.push_back("exact design: " + result.exact->gains.message);
    }
  }

  // sec. 4.3.3: the closed-loop eigenvalues, as the verdict classified them
  const auto& v = result.verdict;
  result.specification_met = v.specification_met;
  result.higher_modes_certified = v.certified;
  result.higher_modes_found = v.found;
  result.higher_modes_counted = v.counted;
  for (std::size_t k = 0; k < v.modes.size() && static_cast<int>(k) < spec.check_modes; ++k) result.higher_modes.push_back(v.modes[k]);
  result.dominant_placed = v.targets_met && v.targets_dominant;
  for (const auto& f : v.failures) result.warnings.push_back(f);
  for (const auto& w : v.warnings) result.warnings.push_back(w);
  if (!v.specification_met && result.status == Status::converged)
    result.message += ", but the closed loop does not meet the specification (see warnings)";
  result.closed_loop = plant.chain().with_joint_gains(joint, kp, kv);
  return result;
}

}  // namespace flexarm
