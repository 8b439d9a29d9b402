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
#include "flexarm/design/design_spec.hpp"
#include "flexarm/design/exact_joint_gains.hpp"
#include "flexarm/design/verdict.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/plant/plant_characteristic.hpp"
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
  /// total kp, kv at the first actuated joint after this iteration (the chain's own and what
  /// the design folded in)
  Scalar position_gain = 0, velocity_gain = 0;
  /// m x p: the output feedback u = -K y the design has added to the plant so far (DesignResult::gains)
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> gains;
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
  /// The plant with the final gains closed around it (BasicPlant::with_output_feedback).
  std::optional<BasicPlant<Scalar>> closed_loop_plant;
  /// The closed loop with the final gains against the targets (design/verdict.hpp).
  DesignVerdict<Scalar> verdict;
  bool specification_met = false;                   ///< verdict.specification_met
  std::vector<ModeCheck<Scalar>> higher_modes;      ///< the first check_modes closed-loop eigenvalues, classified
  /// The certificate of the closed-loop eigenvalue list (RootSet::certified and its counts).
  bool higher_modes_certified = false;
  int higher_modes_found = 0, higher_modes_counted = -1;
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

namespace detail {

/// Whether every complex value of the list has its conjugate in it (as often as itself).
template <class Scalar>
bool conjugate_closed(const std::vector<Complex<Scalar>>& values) {
  for (const auto& v : values) {
    if (RootOrder<Scalar>::is_real(v)) continue;
    const auto count = [&](const Complex<Scalar>& w) {
      return std::count_if(values.begin(), values.end(), [&](const Complex<Scalar>& u) { return RootOrder<Scalar>::same(u, w); });
    };
    if (count(v) != count(std::conj(v))) return false;
  }
  return true;
}

/// For each target the nearest root not yet taken (the dominant poles tracked to the
/// prediction). The tracked set must be closed under conjugation, or the modal model built on it
/// is not that of a real system and its gains are not real: when the nearest roots are not (two
/// real targets near one complex pair's upper member and a real root, say), the pairs (target,
/// root) are taken by increasing distance, a complex root only together with its conjugate and
/// the free target nearest to that.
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
  if (out.size() < targets.size() || conjugate_closed(out)) return out;
  // the roots as units: a real root, or a complex root with its conjugate
  std::vector<std::vector<std::size_t>> units;
  std::vector<bool> used(roots.size(), false);
  for (std::size_t r = 0; r < roots.size(); ++r) {
    if (used[r]) continue;
    used[r] = true;
    std::vector<std::size_t> unit{r};
    if (!RootOrder<Scalar>::is_real(roots[r].value))
      for (std::size_t k = r + 1; k < roots.size(); ++k)
        if (!used[k] && RootOrder<Scalar>::same(roots[k].value, std::conj(roots[r].value))) {
          used[k] = true;
          unit.push_back(k);
          break;
        }
    if (unit.size() == 2 || RootOrder<Scalar>::is_real(roots[r].value)) units.push_back(unit);
  }
  // every choice of units with as many roots as targets (a few units: the search's count),
  // matched greedily by distance; the smallest total distance wins
  const std::size_t nu = std::min<std::size_t>(units.size(), 16);
  Scalar best_cost = std::numeric_limits<Scalar>::infinity();
  std::vector<Complex<Scalar>> best;
  for (unsigned long mask = 1; mask < (1ul << nu); ++mask) {
    std::vector<std::size_t> chosen;
    for (std::size_t u = 0; u < nu; ++u)
      if (mask & (1ul << u)) chosen.insert(chosen.end(), units[u].begin(), units[u].end());
    if (chosen.size() != targets.size()) continue;
    std::vector<std::size_t> root_of(targets.size(), roots.size());
    std::vector<bool> free_root(chosen.size(), true);
    Scalar cost = 0;
    for (std::size_t step = 0; step < targets.size(); ++step) {
      std::size_t bt = 0, br = 0;
      Scalar bd = std::numeric_limits<Scalar>::infinity();
      for (std::size_t t = 0; t < targets.size(); ++t)
        for (std::size_t c = 0; c < chosen.size(); ++c)
          if (root_of[t] == roots.size() && free_root[c] && abs(roots[chosen[c]].value - targets[t]) < bd) {
            bd = abs(roots[chosen[c]].value - targets[t]);
            bt = t;
            br = c;
          }
      root_of[bt] = chosen[br];
      free_root[br] = false;
      cost += bd;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best.clear();
      for (std::size_t t = 0; t < targets.size(); ++t) best.push_back(roots[root_of[t]].value);
    }
  }
  return best.empty() ? out : best;
}

/// Whether the plant is one joint torque fed back the angle and/or rate of its own joint: the
/// paper's loop, whose gains fold into the joint (and the exact one-joint design applies).
template <class Scalar>
bool is_joint_feedback(const BasicPlant<Scalar>& plant) {
  if (plant.inputs() != 1 || plant.actuators()[0].kind != ActuatorKind::joint_torque) return false;
  for (const auto& x : plant.sensors())
    if (!is_joint_sensor(x.kind) || x.element != plant.actuators()[0].element) return false;
  return true;
}

/// Validation phase: the plant and the spec fit the loop (at least one actuator, at least as many
/// measurements as model states, targets in the open left half plane, no more targets than
/// states). Returns the targets with their conjugates.
template <class Scalar>
std::vector<Complex<Scalar>> check_design(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec) {
  FLEXARM_CHECK(plant.inputs() >= 1, "actuators", "the design needs at least one actuator");
  FLEXARM_CHECK(spec.model_order >= 1, "design/model_order", "must be at least 1");
  FLEXARM_CHECK(plant.outputs() >= spec.model_order, "design/model_order",
                "static output feedback u = -K_x C^+ y places the model's poles only with at least as many measurements as "
                "model states ("
                    << plant.outputs() << " sensors, model order " << spec.model_order
                    << "); fewer measurements than modes need an observer, which this version does not design");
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

/// kp, kv of joint `element` of the plant's chain (0, 0 if it is not a joint).
template <class Scalar>
std::pair<Scalar, Scalar> joint_gains(const BasicPlant<Scalar>& plant, std::size_t element) {
  if (const auto* j = std::get_if<BasicRotaryJoint<Scalar>>(&plant.chain().element(element)))
    return {j->position_gain, j->velocity_gain};
  return {Scalar(0), Scalar(0)};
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
  Scalar imaginary = 0, size = 0;
  for (int a = 0; a < gains.rows(); ++a)
    for (int i = 0; i < gains.cols(); ++i) {
      imaginary = std::max(imaginary, abs(gains(a, i).imag()));
      size = std::max(size, abs(gains(a, i)));
    }
  out.gains = gains.real();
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
///     max_step_halvings times) and keep the first that does not;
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
/// For one joint fed back its own angle and rate with two target poles the exact gains
/// (design/exact_joint_gains.hpp) are computed too and judged the same way; DesignSpec::method
/// chooses which gives the result.
/// \param plant the arm with its initial gains, p sensors (at least model_order) and m actuators
/// \param spec targets (1/time) and options
/// \param on_iteration called with each iteration as it completes (progress output), if given
/// \return the iterations, the final gains K (m x p), the verdict; non-convergence is a status,
///   not an error
/// \throws invalid_argument for a plant or spec the loop cannot take (fewer sensors than model
///   states, targets in the right half plane, a modelled mode no actuator moves), naming the field
/// \code
/// DesignSpec spec;
/// spec.targets = {{-1.36, 1.36}};
/// const auto result = design(plant, spec);  // Table 4-2, case 2: 5 iterations
/// \endcode
template <class Scalar>
DesignResult<Scalar> design(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec,
                            const std::function<void(const DesignIteration<Scalar>&)>& on_iteration = {}) {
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
  RootSearchOptions<Scalar> search;
  search.count = std::max(spec.model_order + 2, spec.check_modes);

  auto true_roots = find_eigenvalues(current, search);
  // iteration 0: the dominant poles are the lowest-frequency ones
  DesignIteration<Scalar> it0;
  for (int k = 0; k < spec.model_order && k < static_cast<int>(true_roots.roots.size()); ++k)
    it0.true_poles.push_back(true_roots.roots[static_cast<std::size_t>(k)].value);
  FLEXARM_CHECK(static_cast<int>(it0.true_poles.size()) == spec.model_order, "design/model_order",
                "the chain has fewer than " << spec.model_order << " eigenvalues");
  detail::check_controllable(plant, it0.true_poles);
  std::tie(it0.position_gain, it0.velocity_gain) = detail::joint_gains(current, joint);
  it0.gains = added;
  std::tie(it0.error, it0.relative_error) = detail::target_error(detail::track(true_roots.roots, result.targets), result.targets);
  result.iterations.push_back(it0);
  if (on_iteration) on_iteration(it0);

  std::vector<C> dominant = it0.true_poles;
  std::size_t best = 0;  // the iterate with the smallest error
  auto best_roots = true_roots;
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
    // step control: the full increment, halved while it makes the error grow
    const Scalar previous_error = result.iterations.back().relative_error;
    std::vector<C> tracked;
    BasicPlant<Scalar> trial = current;
    for (int halving = 0;; ++halving) {
      trial = current.with_output_feedback(it.step * update.gains);
      true_roots = find_eigenvalues(trial, search);
      tracked = detail::track(true_roots.roots, result.targets);
      std::tie(it.error, it.relative_error) = detail::target_error(tracked, result.targets);
      if (it.relative_error <= previous_error || halving == spec.max_step_halvings) break;
      it.step /= 2;
    }
    current = trial;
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

  if (result.joint_feedback) result.exact = detail::exact_design(plant, joint, result.targets, search, judge);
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
  result.closed_loop = result.closed_loop_plant->chain();
  return result;
}

}  // namespace flexarm
