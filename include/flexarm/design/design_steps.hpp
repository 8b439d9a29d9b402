// SPDX-License-Identifier: MIT
/// \file
/// \brief The steps every design route shares: validation, controllability, tracking the true poles to
/// the targets, the error against them.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "flexarm/design/design_spec.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

/// One certified root search a design ran: which iteration it belongs to (0: the open loop; a
/// step-control trial counts with its iteration; the exact one-joint design's check counts as
/// iteration -1), its cost in characteristic evaluations (RootSet::evaluations), whether it was
/// seeded, and its certificate.
struct DesignSearchRecord {
  int iteration = 0;
  int evaluations = 0;
  bool seeded = false;
  bool certified = false;
};

/// The root searches of one design() call, in the order they ran (design()'s optional last
/// argument; the static route with fewer sensors than states has two: the open loop and the
/// closed loop with the solved gains). For
/// measuring what seeding saves (tests/design/seeding.test.cpp, flexarm_bench).
struct DesignSearchLog {
  std::vector<DesignSearchRecord> searches;
  long evaluations() const {
    long n = 0;
    for (const auto& r : searches) n += r.evaluations;
    return n;
  }
  bool all_certified() const {
    return std::all_of(searches.begin(), searches.end(), [](const DesignSearchRecord& r) { return r.certified; });
  }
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

/// Validation phase: the plant and the spec fit the loop (at least one actuator, observer targets
/// for an observer, targets in the open left half plane, as many as the model's states). Returns
/// the targets with their conjugates.
template <class Scalar>
std::vector<Complex<Scalar>> check_design(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec) {
  FLEXARM_CHECK(plant.inputs() >= 1, "actuators", "the design needs at least one actuator");
  FLEXARM_CHECK(spec.model_order >= 1, "design/model_order", "must be at least 1");
  // fewer sensors than model states with static feedback: the exact pole conditions place what
  // m p gains can (design/static_output_design.hpp); the closed-form one-joint gains need both
  // the joint's angle and rate
  FLEXARM_CHECK(spec.feedback == FeedbackStructure::observer || plant.outputs() >= spec.model_order ||
                    spec.method == DesignMethod::loop,
                "design/method",
                "the exact one-joint gains need as many sensors as model states (" << plant.outputs() << " sensors, model order "
                                                                                  << spec.model_order << ")");
  if (spec.feedback == FeedbackStructure::observer) {
    FLEXARM_CHECK(plant.outputs() >= 1, "sensors", "an observer needs at least one sensor");
    const auto observer = complete_conjugates(spec.observer_targets);
    FLEXARM_CHECK(static_cast<int>(observer.size()) == spec.model_order, "design/observer_targets",
                  "an observer needs model_order (" << spec.model_order << ") poles with conjugates, got " << observer.size());
    for (const auto& t : observer)
      FLEXARM_CHECK(t.real() < Scalar(0), "design/observer_targets", "every observer target must lie in the open left half plane");
    FLEXARM_CHECK(spec.method == DesignMethod::loop, "design/method",
                  "the exact one-joint gains feed back the joint's angle and rate; an observer design is a loop");
  } else {
    FLEXARM_CHECK(spec.observer_targets.empty(), "design/observer_targets", "are for \"feedback\": \"observer\" only");
  }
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

/// Calls f(k, lambda) once for each distinct modelled eigenvalue: the upper member of a pair
/// stands for its conjugate, the first of repeated ones for its twins.
template <class Scalar, class F>
void for_each_distinct_mode(const std::vector<Complex<Scalar>>& modelled, F&& f) {
  for (std::size_t k = 0; k < modelled.size(); ++k) {
    const Complex<Scalar> l = modelled[k];
    if (l.imag() < Scalar(0) || (k > 0 && l == modelled[k - 1])) continue;  // checked with its conjugate or its twin
    f(k, l);
  }
}

/// True if `l` is a nonzero root of `roots` with no other root within Tolerances::isolated_root()
/// of |l|: a simple root, with exactly one mode (mode_readings' `simple`).
template <class Scalar>
bool is_isolated_root(const std::vector<Root<Scalar>>& roots, const Complex<Scalar>& l) {
  using std::abs;
  if (l == Complex<Scalar>(0)) return false;
  int near = 0;
  for (const auto& r : roots) near += abs(r.value - l) <= Tolerances<Scalar>::isolated_root() * abs(l);
  return near == 1;
}

/// The rank of a ports x modes readings matrix, singular values above `tolerance`.
template <class Scalar>
int readings_rank(const ComplexMatrix<Scalar>& readings, Scalar tolerance) {
  Eigen::JacobiSVD<ComplexMatrix<Scalar>> svd(readings);
  int rank = 0;
  for (int i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()(i) > tolerance;
  return rank;
}

/// "modelled mode k (s = ...": the start of a refusal naming the mode, with `shapes`
/// independent motions there.
template <class Scalar>
std::string modelled_mode_text(std::size_t k, const Complex<Scalar>& l, int shapes) {
  using std::abs;
  std::ostringstream why;
  why << "modelled mode " << k + 1 << " (s = " << l.real() << (l.imag() < 0 ? " - " : " + ") << abs(l.imag()) << "i";
  if (l == Complex<Scalar>(0)) why << ", " << (shapes == 1 ? "a rigid-body motion" : "rigid-body motions");
  return why.str();
}

/// Before any iteration: every modelled mode must be movable by the actuators (the rank of
/// their participation, for repeated modes), or no gain can place it; throws naming the mode.
/// `roots`: the whole root set the modelled modes come from (which of them are simple).
template <class Scalar>
void check_controllable(const BasicPlant<Scalar>& plant, const std::vector<Complex<Scalar>>& modelled,
                        const std::vector<Root<Scalar>>& roots) {
  for_each_distinct_mode(modelled, [&](std::size_t k, const Complex<Scalar>& l) {
    const auto participation = mode_readings(plant, l, is_isolated_root(roots, l)).participation;
    const int shapes = static_cast<int>(participation.cols());
    const int rank = readings_rank<Scalar>(participation, Tolerances<Scalar>::participation());
    if (rank == shapes) return;
    std::ostringstream why;
    why << modelled_mode_text(k, l, shapes) << ") cannot be moved by the actuators: ";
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
  });
}

/// Before an observer design: every modelled mode must be seen by the sensors (the rank of
/// their observation, for repeated modes: a rigid-body motion needs a displacement sensor), or
/// no observer can estimate it; throws naming the mode.
template <class Scalar>
void check_observable(const BasicPlant<Scalar>& plant, const std::vector<Complex<Scalar>>& modelled,
                      const std::vector<Root<Scalar>>& roots) {
  for_each_distinct_mode(modelled, [&](std::size_t k, const Complex<Scalar>& l) {
    auto seen = mode_readings(plant, l, is_isolated_root(roots, l)).observation;
    // a rigid-body motion's position is seen by displacements only: a rate reads 0 there
    if (l == Complex<Scalar>(0))
      for (int i = 0; i < plant.outputs(); ++i)
        if (is_rate_sensor(plant.sensors()[static_cast<std::size_t>(i)].kind)) seen.row(i).setZero();
    const int shapes = static_cast<int>(seen.cols());
    const int rank = readings_rank<Scalar>(seen, Tolerances<Scalar>::participation());
    if (rank == shapes) return;
    std::ostringstream why;
    why << modelled_mode_text(k, l, shapes) << ") is not seen by the sensors: ";
    if (shapes > 1) why << (shapes - rank) << " of the " << shapes << " independent motions there are invisible to them";
    else why << "each reads it at a node of the mode";
    why << "; an observer cannot estimate it";
    throw invalid_argument("sensors: " + why.str());
  });
}

/// The real part of a gain from a placement on real data (real up to rounding); a warning
/// `subject` + " an imaginary part of ..." when the imaginary part was more than rounding.
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> real_gain(const ComplexMatrix<Scalar>& k, const std::string& subject,
                                                                  std::vector<std::string>& warnings) {
  using std::abs;
  Scalar imaginary = 0, size = 0;
  for (int i = 0; i < k.rows(); ++i)
    for (int j = 0; j < k.cols(); ++j) {
      imaginary = std::max(imaginary, abs(k(i, j).imag()));
      size = std::max(size, abs(k(i, j)));
    }
  if (imaginary > Tolerances<Scalar>::imaginary_gain() * std::max(size, Scalar(1)))
    warnings.push_back(subject + " an imaginary part of " + std::to_string(static_cast<double>(imaginary)) + " (dropped)");
  return k.real();
}

/// The search options of a design's root search seeded (RootSearchOptions::seeds) from `first`,
/// then every root of the previous certified set `previous` (a neighbouring closed loop: the
/// last accepted iterate's); the options unchanged when seeding is off. Seeds change the cost,
/// never the roots or whether they are certified.
template <class Scalar>
RootSearchOptions<Scalar> seeded_options(const RootSearchOptions<Scalar>& search, bool seed,
                                         const std::vector<Complex<Scalar>>& first, const RootSet<Scalar>* previous) {
  RootSearchOptions<Scalar> out = search;
  if (!seed) return out;
  out.seeds.insert(out.seeds.end(), first.begin(), first.end());
  if (previous)
    for (const auto& r : previous->roots) out.seeds.push_back(r.value);
  return out;
}

/// find_eigenvalues with the search entered in `log` (if given).
template <class Scalar, class System>
RootSet<Scalar> logged_search(const System& system, const RootSearchOptions<Scalar>& options, int iteration, DesignSearchLog* log) {
  auto roots = find_eigenvalues(system, options);
  if (log) log->searches.push_back({iteration, roots.evaluations, !options.seeds.empty(), roots.certified});
  return roots;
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

}  // namespace detail

}  // namespace flexarm
