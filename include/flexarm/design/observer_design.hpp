// SPDX-License-Identifier: MIT
/// \file
/// \brief Fewer measurements than modelled modes: an observer-based compensator designed on the
/// modal model and checked on the exact closed loop, plant and compensator together (issue 12,
/// item 3a; the paper's future work, sec. 5).
///
/// With p < n sensors no static gain u = -K y places the n modelled poles (K C^+ is not a right
/// inverse). The standard answer is a state estimate: on the real modal model (A, B, C),
///
///   xhat' = A xhat + B u + L (y - C xhat),   u = -K_x xhat,
///
/// a compensator x_c' = (A - B K_x - L C) x_c + L y, u = -K_x x_c (plant/compensator.hpp). On the
/// model its closed-loop poles are eig(A - B K_x) (the targets) and eig(A - L C) (the observer
/// targets): the separation principle. K_x places the targets on (A, B), L^T the observer
/// targets on (A^T, C^T): the same placement (control/pole_placement.hpp) on the dual.
///
/// On the exact arm the compensator meets modes the model does not have, so the true poles are
/// not the model's. Model update here: the model (fitted once, at the open-loop poles) stays, and
/// what is asked of it is corrected by what the exact closed loop missed,
///
///   requested_{k+1} = requested_k + (target - true pole tracked to it),
///
/// a fixed-point iteration that converges when the exact poles depend on the requested ones
/// with a sensitivity near 1 (a model that is right near its poles); the step is halved where a
/// full correction makes the error grow. The true poles are those of the bordered block system
/// with the compensator's states (plant_characteristic.hpp), found and certified like any other,
/// and the verdict (design/verdict.hpp) judges all of them: the 2n placed ones against the
/// targets and the observer targets, every other root in the certified disc for stability and
/// dominance, so spillover from the modes the model leaves out is reported, never hidden.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "flexarm/control/pole_placement.hpp"
#include "flexarm/design/design_result.hpp"
#include "flexarm/design/design_spec.hpp"
#include "flexarm/design/design_steps.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "flexarm/plant/compensator.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/plant/plant_characteristic.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {
namespace detail {

/// One observer-based compensator of the real modal model and what the model does with it.
template <class Scalar>
struct ObserverUpdate {
  bool ok = false;
  std::string message;  ///< why not, when !ok
  BasicCompensator<Scalar> compensator;
  /// eig of the model's closed loop with the compensator (2n): the requested poles up to the
  /// placements' accuracy.
  std::vector<Complex<Scalar>> placed_poles;
  Scalar condition = 0;  ///< the larger of the two placements' conditions
  std::vector<std::string> warnings;
};

/// K_x on (A, B) at `state_poles`, L on the dual (A^T, C^T) at `observer_poles`, and the
/// compensator (A - B K_x - L C, L, K_x).
template <class Scalar>
ObserverUpdate<Scalar> observer_compensator(const RealModalModel<Scalar>& model, const std::vector<Complex<Scalar>>& state_poles,
                                            const std::vector<Complex<Scalar>>& observer_poles) {
  using C = Complex<Scalar>;
  using Real = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  ObserverUpdate<Scalar> out;
  const auto control = place_poles<Scalar>(model.A.template cast<C>(), model.B.template cast<C>(), state_poles);
  if (!control.warning.empty()) out.warnings.push_back("state feedback: " + control.warning);
  if (control.status != Status::converged) {
    out.message = "placing the targets on the modal model failed: " + control.warning;
    return out;
  }
  const Real at = model.A.transpose(), ct = model.C.transpose();
  const auto estimate = place_poles<Scalar>(at.template cast<C>(), ct.template cast<C>(), observer_poles);
  if (!estimate.warning.empty()) out.warnings.push_back("observer: " + estimate.warning);
  if (estimate.status != Status::converged) {
    out.message = "placing the observer targets on the modal model failed: " + estimate.warning;
    return out;
  }
  out.condition = std::max(control.condition, estimate.condition);
  const Real k = real_gain<Scalar>(control.K, "the state-feedback gain has", out.warnings);
  const Real l = real_gain<Scalar>(estimate.K, "the observer gain has", out.warnings).transpose();
  out.compensator.A = model.A - model.B * k - l * model.C;
  out.compensator.B = l;
  out.compensator.C = k;
  // the model's closed loop [x; x_c]: x' = A x - B K x_c, x_c' = L C x + (A - B K - L C) x_c
  const int n = static_cast<int>(model.A.rows());
  Real loop(2 * n, 2 * n);
  loop << model.A, -model.B * k, l * model.C, out.compensator.A;
  Eigen::EigenSolver<Real> eig(loop, false);
  for (int j = 0; j < eig.eigenvalues().size(); ++j) out.placed_poles.push_back(eig.eigenvalues()(j));
  sort_roots(out.placed_poles);
  out.ok = true;
  return out;
}

/// A correction of the requested poles made conjugate-symmetric (the requests stay a real
/// system's): a complex target's partner gets the conjugate of its correction, a real target
/// the real part of its own. `targets` is in root order (complete_conjugates: pairs adjacent).
template <class Scalar>
std::vector<Complex<Scalar>> conjugate_symmetric(const std::vector<Complex<Scalar>>& targets, std::vector<Complex<Scalar>> d) {
  for (std::size_t k = 0; k < targets.size(); ++k) {
    if (RootOrder<Scalar>::is_real(targets[k])) {
      d[k] = Complex<Scalar>(d[k].real(), 0);
    } else if (targets[k].imag() > 0 && k + 1 < targets.size() && RootOrder<Scalar>::conjugates(targets[k], targets[k + 1])) {
      d[k + 1] = std::conj(d[k]);
    } else if (targets[k].imag() > 0 && k > 0 && RootOrder<Scalar>::conjugates(targets[k], targets[k - 1])) {
      d[k - 1] = std::conj(d[k]);
    }
  }
  return d;
}

/// The secant estimate of how a true pole moves with its request is used only within this
/// distance of 1 (the identity of an exact model): further out it is noise from the coupling of
/// the poles, and the plain correction is safer (a safety margin of the iteration).
template <class Scalar>
constexpr Scalar kMaxSecantDeviation = Scalar(0.8);

/// What the observer iterations leave for design()'s verdict.
template <class Scalar>
struct ObserverOutcome {
  std::size_t best = 0;  ///< index of the iterate with the smallest error
  RootSet<Scalar> best_roots;
  BasicPlant<Scalar> best_plant;
  std::optional<BasicCompensator<Scalar>> best_compensator;
};

/// The observer route of design(): fits the modal model once at the open-loop dominant poles,
/// then iterates the requested poles (the file's comment). Appends the iterations (index 0 is
/// there already) and sets status and message.
template <class Scalar>
ObserverOutcome<Scalar> observer_iterations(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec,
                                            const std::vector<Complex<Scalar>>& all_targets, const RootSearchOptions<Scalar>& search,
                                            RootSet<Scalar> open_roots, DesignResult<Scalar>& result,
                                            DesignSearchLog* log = nullptr) {
  using C = Complex<Scalar>;
  using Gains = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  ObserverOutcome<Scalar> out{0, std::move(open_roots), plant, std::nullopt};
  // the certified roots of the last accepted closed loop (first: the open loop's): the seeds
  RootSet<Scalar> previous_roots = out.best_roots;
  const auto tag = [](int iteration) { return "iteration " + std::to_string(iteration) + ": "; };
  std::vector<C> modelled = result.iterations[0].true_poles;
  sort_roots(modelled);
  Eigen::Matrix<C, Eigen::Dynamic, 1> lambda(static_cast<int>(modelled.size()));
  for (std::size_t k = 0; k < modelled.size(); ++k) lambda(static_cast<int>(k)) = modelled[k];
  ModalModel<Scalar> model;
  try {
    model = build_modal_model(plant, lambda, spec.fit);
  } catch (const pole_error& e) {
    result.status = Status::failed;
    result.message = std::string("the modal model could not be fitted: ") + e.what();
    return out;
  }
  check_observable(plant, result.iterations[0].true_poles, out.best_roots.roots);
  if (model.fit_residual > spec.max_fit_residual) {
    result.status = Status::failed;
    result.message = "the modal model does not fit the exact G(s) near its poles (fit residual " +
                     std::to_string(static_cast<double>(model.fit_residual)) + " > " +
                     std::to_string(static_cast<double>(spec.max_fit_residual)) + ")";
    return out;
  }
  const auto real = model.to_real_form();
  const std::size_t n = result.targets.size();
  using std::abs;
  std::vector<C> requested = all_targets, correction(all_targets.size(), C(0)), previous_asked, previous_tracked;
  int growing = 0;
  result.status = Status::max_iterations;
  for (int iteration = 1; iteration <= spec.max_iterations; ++iteration) {
    DesignIteration<Scalar> it;
    it.index = iteration;
    it.model_poles = modelled;
    it.fit_residual = model.fit_residual;
    it.gains = Gains::Zero(plant.inputs(), plant.outputs());
    const Scalar previous_error = result.iterations.back().relative_error;
    ObserverUpdate<Scalar> update;
    std::vector<C> asked, tracked;
    RootSet<Scalar> roots;
    BasicPlant<Scalar> trial = plant;
    for (int halving = 0;; ++halving) {
      asked = requested;
      for (std::size_t k = 0; k < asked.size(); ++k) asked[k] += it.step * correction[k];
      update = observer_compensator(real, std::vector<C>(asked.begin(), asked.begin() + static_cast<long>(n)),
                                    std::vector<C>(asked.begin() + static_cast<long>(n), asked.end()));
      if (!update.ok) break;
      trial = plant.with_compensator(update.compensator);
      // seeds: the model's closed-loop poles (the requests; in the first iteration the
      // compensator's states are new roots, near them) and all the previous roots
      roots = logged_search(trial, seeded_options(search, spec.seed_searches, update.placed_poles, &previous_roots), iteration, log);
      tracked = track(roots.roots, all_targets);
      std::tie(it.error, it.relative_error) = target_error(tracked, all_targets);
      // the first iteration asks for the targets themselves: nothing to halve
      if (iteration == 1 || it.relative_error <= previous_error || halving == spec.max_step_halvings) break;
      it.step /= 2;
    }
    for (const auto& w : update.warnings) result.warnings.push_back(tag(iteration) + w);
    if (!update.ok) {
      result.status = Status::failed;
      result.message = tag(iteration) + update.message;
      break;
    }
    it.condition = update.condition;
    it.placed_poles = update.placed_poles;
    it.requested_poles = asked;
    it.true_poles = tracked;
    result.iterations.push_back(it);
    previous_roots = roots;
    if (tracked.size() != all_targets.size()) {
      result.status = Status::failed;
      result.message = tag(iteration) + "the root search lost the placed poles: " + roots.message;
      break;
    }
    if (it.relative_error < result.iterations[out.best].relative_error || out.best == 0) {
      out.best = result.iterations.size() - 1;
      out.best_roots = roots;
      out.best_plant = trial;
      out.best_compensator = update.compensator;
    }
    if (it.relative_error <= spec.tolerance) {
      result.status = Status::converged;
      result.message = "the true closed-loop poles (plant and compensator) meet the targets and the observer targets within " +
                       std::to_string(static_cast<double>(spec.tolerance)) + " (relative) after " + std::to_string(iteration) +
                       " iterations";
      break;
    }
    if (!is_finite(it.relative_error)) {
      result.status = Status::failed;
      result.message = tag(iteration) + "the poles are no longer finite";
      break;
    }
    growing = iteration > 1 && it.relative_error > previous_error ? growing + 1 : 0;
    if (growing >= 3) {
      result.status = Status::diverged;
      result.message = "the error grew for three iterations in a row (now " + std::to_string(static_cast<double>(it.relative_error)) +
                       " relative)";
      break;
    }
    if (static_cast<int>(result.iterations.size() - 1 - out.best) >= spec.stall_iterations) {
      result.status = Status::stalled;
      result.message = "the error has not improved for " + std::to_string(spec.stall_iterations) + " iterations (best " +
                       std::to_string(static_cast<double>(result.iterations[out.best].relative_error)) + " relative, at iteration " +
                       std::to_string(out.best) + "): the iterates cycle";
      break;
    }
    // a secant step per pole: the sensitivity of each true pole to its request, from this
    // iteration and the last, where it is measurable and plausible (else 1: the fixed point)
    std::vector<C> d(all_targets.size());
    for (std::size_t k = 0; k < d.size(); ++k) {
      d[k] = all_targets[k] - tracked[k];
      if (previous_asked.empty() || asked[k] == previous_asked[k]) continue;
      const C sensitivity = (tracked[k] - previous_tracked[k]) / (asked[k] - previous_asked[k]);
      if (abs(sensitivity - C(1)) < kMaxSecantDeviation<Scalar>) d[k] /= sensitivity;
    }
    previous_asked = asked;
    previous_tracked = tracked;
    requested = asked;
    correction = conjugate_symmetric(all_targets, d);
  }
  if (result.status == Status::max_iterations)
    result.message = "the targets were not met within " + std::to_string(spec.max_iterations) + " iterations (error " +
                     std::to_string(static_cast<double>(result.iterations.back().relative_error)) + " relative)";
  if (result.status != Status::converged && out.best > 0)
    result.message += "; the compensator of iteration " + std::to_string(out.best) + " (the smallest error) is kept";
  return out;
}

}  // namespace detail
}  // namespace flexarm
