// SPDX-License-Identifier: MIT
/// \file
/// \brief State-space design with frequency-domain model update (sec. 4.1).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/control/pole_placement.hpp"
#include "flexarm/design/design_spec.hpp"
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
  Scalar condition = 0;   ///< of the placement (PolePlacement::condition)
  Scalar error = 0;       ///< max over targets of |true pole - target|
};

template <class Scalar>
struct ModeCheck {
  Complex<Scalar> eigenvalue;
  Scalar natural_frequency = 0;  ///< |s|
  Scalar damping_ratio = 0;      ///< -Re(s) / |s|
  bool lightly_damped = false;   ///< damping ratio below DesignSpec::light_damping (and stable)
  bool unstable = false;         ///< Re(s) > 0
  bool placed = false;           ///< one of the poles the loop placed
};

template <class Scalar>
struct DesignResult {
  Status status = Status::failed;
  std::string message;
  std::vector<DesignIteration<Scalar>> iterations;  ///< [0] is the starting point
  std::vector<Complex<Scalar>> targets;             ///< with conjugates completed
  std::size_t joint = 0;                            ///< the controlled joint (element index)
  Scalar position_gain = 0, velocity_gain = 0;      ///< final total kp, kv
  std::vector<ModeCheck<Scalar>> higher_modes;      ///< the first check_modes closed-loop eigenvalues
  /// The certificate of the closed-loop eigenvalue list (RootSet::certified and its counts).
  bool higher_modes_certified = false;
  int higher_modes_found = 0, higher_modes_counted = -1;
  bool dominant_placed = true;  ///< false when the placed poles are not the lowest-frequency ones
  std::vector<std::string> warnings;
  std::optional<BasicChain<Scalar>> closed_loop;  ///< the chain with the final gains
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

}  // namespace detail

/// The design loop of sec. 4.1 for one actuated joint with angle and/or rate feedback:
///  1. exact model (transfer matrices) with the current joint gains;
///  2. modal model of the tracked dominant poles (build_modal_model: Lambda, C, B by SVD fit);
///  3. place the model's poles at the targets (u = -K x), K C^{-1} = physical gain increments
///     on the measured joint angle (kp) and rate (kv) — real for a real chain;
///  4. add them to the joint, recompute the true poles from det P_h(s) = 0, track them to the
///     targets;
///  5. stop when every true pole is within `tolerance` of its target (converged), when the
///     error has grown for three iterations in a row (diverged), or at max_iterations.
/// Afterwards the first `check_modes` closed-loop eigenvalues are examined (sec. 4.3.3).
/// `on_iteration`, if given, is called with each iteration as it completes (progress output).
template <class Scalar>
DesignResult<Scalar> design(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec,
                            const std::function<void(const DesignIteration<Scalar>&)>& on_iteration = {}) {
  using std::abs;
  using C = Complex<Scalar>;
  DesignResult<Scalar> result;
  const auto& chain = plant.chain();
  const auto& sensors = plant.sensors();
  const auto& actuators = plant.actuators();
  FLEXARM_CHECK(actuators.size() == 1 && actuators[0].kind == ActuatorKind::joint_torque, "actuators",
                "the design loop folds output feedback into one actuated joint: exactly one joint_torque actuator is needed");
  const std::size_t joint = actuators[0].element;
  result.joint = joint;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    FLEXARM_CHECK((sensors[i].kind == SensorKind::joint_angle || sensors[i].kind == SensorKind::joint_rate) &&
                      sensors[i].element == joint,
                  "sensors/" + std::to_string(i),
                  "the design loop needs the angle and/or rate of the actuated joint " << joint
                      << " (other feedback cannot be folded into the joint's spring and damper)");
  }
  FLEXARM_CHECK(spec.model_order >= 1, "design/model_order", "must be at least 1");
  FLEXARM_CHECK(static_cast<int>(sensors.size()) == spec.model_order, "design/model_order",
                "output feedback u = k' C^-1 y needs as many measurements as model states (" << sensors.size()
                                                                                              << " sensors, model order "
                                                                                              << spec.model_order << ")");
  result.targets = complete_conjugates(spec.targets);
  FLEXARM_CHECK(static_cast<int>(result.targets.size()) == spec.model_order, "design/targets",
                "with conjugates the targets number " << result.targets.size() << ", the model order is " << spec.model_order);
  for (const auto& t : result.targets)
    FLEXARM_CHECK(t.real() < Scalar(0), "design/targets", "every target must lie in the open left half plane");
  FLEXARM_CHECK(spec.tolerance > Scalar(0), "design/tolerance", "must be positive");
  FLEXARM_CHECK(spec.max_iterations >= 1, "design/max_iterations", "must be at least 1");

  const auto& j0 = chain.joint(joint);
  Scalar kp = j0.position_gain, kv = j0.velocity_gain;
  BasicPlant<Scalar> current = plant;
  RootSearchOptions<Scalar> search;
  search.count = std::max(spec.model_order + 2, spec.check_modes);

  auto true_roots = find_eigenvalues(current.chain(), search);
  auto error_of = [&](const std::vector<C>& poles) {
    Scalar e = 0;
    for (std::size_t k = 0; k < poles.size(); ++k) e = std::max(e, abs(poles[k] - result.targets[k]));
    return e;
  };
  // iteration 0: the dominant poles are the lowest-frequency ones
  DesignIteration<Scalar> it0;
  for (int k = 0; k < spec.model_order && k < static_cast<int>(true_roots.roots.size()); ++k)
    it0.true_poles.push_back(true_roots.roots[static_cast<std::size_t>(k)].value);
  FLEXARM_CHECK(static_cast<int>(it0.true_poles.size()) == spec.model_order, "design/model_order",
                "the chain has fewer than " << spec.model_order << " eigenvalues");
  it0.position_gain = kp;
  it0.velocity_gain = kv;
  it0.error = error_of(detail::track(true_roots.roots, result.targets));
  result.iterations.push_back(it0);
  if (on_iteration) on_iteration(it0);

  std::vector<C> dominant = it0.true_poles;
  int growing = 0;
  result.status = Status::max_iterations;
  for (int iteration = 1; iteration <= spec.max_iterations; ++iteration) {
    DesignIteration<Scalar> it;
    it.index = iteration;
    Eigen::Matrix<C, Eigen::Dynamic, 1> lambda(spec.model_order);
    for (int k = 0; k < spec.model_order; ++k) lambda(k) = dominant[static_cast<std::size_t>(k)];
    const auto model = build_modal_model(current, lambda, spec.fit);
    it.model_poles = dominant;
    it.fit_residual = model.fit_residual;
    const auto placement = place_poles<Scalar>(model.A(), model.B, result.targets);
    it.condition = placement.condition;
    if (!placement.warning.empty()) result.warnings.push_back("iteration " + std::to_string(iteration) + ": " + placement.warning);
    if (placement.status != Status::converged) {
      result.status = Status::failed;
      result.message = "pole placement failed at iteration " + std::to_string(iteration) + ": " + placement.warning;
      break;
    }
    Eigen::ComplexEigenSolver<ComplexMatrix<Scalar>> closed(model.A() - model.B * placement.K);
    for (int k = 0; k < closed.eigenvalues().size(); ++k) it.placed_poles.push_back(closed.eigenvalues()(k));
    // physical gains: u = -K x = -K C^{-1} y
    Eigen::FullPivLU<ComplexMatrix<Scalar>> clu(model.C);
    if (!clu.isInvertible() || model.output_condition() > Scalar(1e12)) {
      result.status = Status::failed;
      result.message = "the output matrix C is singular at iteration " + std::to_string(iteration) +
                       ": the measurements do not observe the modelled modes";
      break;
    }
    const ComplexMatrix<Scalar> gains = placement.K * clu.inverse();  // 1 x p
    Scalar imaginary = 0, size = 0;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      const C g = gains(0, static_cast<int>(i));
      imaginary = std::max(imaginary, abs(g.imag()));
      size = std::max(size, abs(g));
      (sensors[i].kind == SensorKind::joint_angle ? kp : kv) += g.real();
    }
    if (imaginary > Scalar(1e-8) * std::max(size, Scalar(1)))
      result.warnings.push_back("iteration " + std::to_string(iteration) + ": the output gains have an imaginary part of " +
                                std::to_string(static_cast<double>(imaginary)) + " (dropped)");
    current = current.with_joint_gains(joint, kp, kv);
    it.position_gain = kp;
    it.velocity_gain = kv;
    true_roots = find_eigenvalues(current.chain(), search);
    dominant = detail::track(true_roots.roots, result.targets);
    it.true_poles = dominant;
    if (static_cast<int>(dominant.size()) != spec.model_order) {
      result.status = Status::failed;
      result.message = "the root search lost the dominant poles at iteration " + std::to_string(iteration) + ": " + true_roots.message;
      result.iterations.push_back(it);
      break;
    }
    it.error = error_of(dominant);
    const Scalar previous_error = result.iterations.back().error;
    result.iterations.push_back(it);
    if (on_iteration) on_iteration(it);
    if (it.error <= spec.tolerance) {
      result.status = Status::converged;
      result.message = "the true dominant poles meet the targets within " + std::to_string(static_cast<double>(spec.tolerance)) +
                       " after " + std::to_string(iteration) + " iterations";
      break;
    }
    growing = it.error > previous_error ? growing + 1 : 0;
    if (growing >= 3 || !std::isfinite(static_cast<double>(it.error))) {
      result.status = Status::diverged;
      result.message = "the error grew for three iterations in a row (now " + std::to_string(static_cast<double>(it.error)) + ")";
      break;
    }
  }
  if (result.status == Status::max_iterations)
    result.message = "the targets were not met within " + std::to_string(spec.max_iterations) + " iterations (error " +
                     std::to_string(static_cast<double>(result.iterations.back().error)) + ")";
  result.position_gain = kp;
  result.velocity_gain = kv;

  // higher modes (sec. 4.3.3)
  result.higher_modes_certified = true_roots.certified;
  result.higher_modes_found = true_roots.found_in_disc;
  result.higher_modes_counted = true_roots.counted_in_disc;
  if (!true_roots.certified) result.warnings.push_back("closed-loop eigenvalues not certified: " + true_roots.message);
  const auto& placed = result.iterations.back().true_poles;
  for (std::size_t k = 0; k < true_roots.roots.size() && static_cast<int>(k) < spec.check_modes; ++k) {
    ModeCheck<Scalar> mc;
    mc.eigenvalue = true_roots.roots[k].value;
    mc.natural_frequency = abs(mc.eigenvalue);
    mc.damping_ratio = mc.natural_frequency > 0 ? -mc.eigenvalue.real() / mc.natural_frequency : Scalar(1);
    mc.unstable = mc.eigenvalue.real() > 0;
    mc.lightly_damped = !mc.unstable && mc.damping_ratio < spec.light_damping;
    mc.placed = std::any_of(placed.begin(), placed.end(), [&](const C& p) { return abs(p - mc.eigenvalue) <= Scalar(1e-9) * abs(p); });
    if (mc.unstable && mc.eigenvalue.imag() >= 0) result.warnings.push_back("closed-loop eigenvalue " + std::to_string(static_cast<double>(mc.eigenvalue.real())) + (mc.eigenvalue.imag() < 0 ? "" : "+") + std::to_string(static_cast<double>(mc.eigenvalue.imag())) + "i is unstable");
    result.higher_modes.push_back(mc);
  }
  for (int k = 0; k < spec.model_order && k < static_cast<int>(result.higher_modes.size()); ++k)
    if (!result.higher_modes[static_cast<std::size_t>(k)].placed) result.dominant_placed = false;
  if (!result.dominant_placed)
    result.warnings.push_back("the placed poles are not the lowest-frequency closed-loop poles: the loop placed a pair other than the dominant one (sec. 4.3.3)");
  for (const auto& mc : result.higher_modes)
    if (mc.lightly_damped && !mc.placed && mc.eigenvalue.imag() >= 0)  // one warning per pair
      result.warnings.push_back("closed-loop mode at " + std::to_string(static_cast<double>(mc.natural_frequency)) +
                                " rad/s is lightly damped (damping ratio " + std::to_string(static_cast<double>(mc.damping_ratio)) + ")");
  result.closed_loop = current.chain();
  return result;
}

}  // namespace flexarm
