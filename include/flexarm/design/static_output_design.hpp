// SPDX-License-Identifier: MIT
/// \file
/// \brief Static output feedback with fewer measurements than model states: the closed-loop
/// pole conditions solved on the exact transfer function (issue 12, item 3b).
///
/// With m actuators and p < n sensors, u = -K y has m p free gains and no modal right inverse
/// (K_x C^+ does not give K_x back). What it can place is a classical count: each real pole is
/// one real condition on K, each conjugate pair two, so n poles need m p >= n (necessary;
/// generically sufficient when m p > n, Wang 1992), and m + p - 1 of them (<= m p) can be placed
/// generically whatever n is (Kimura 1975, Davison & Wang 1975). One input (or one output) is the
/// linear case: then exactly p (or m) poles are placed, and the conditions are linear in K.
///
/// The conditions are exact. With y = G(s) u for the plant as given and u = -K y added,
///
///   closed-loop characteristic(s) = open-loop characteristic(s) * det(I_m + K G(s)),
///
/// so a target lambda that is not an open-loop eigenvalue is a true closed-loop pole exactly
/// when f(lambda) = det(I_m + K G(lambda)) = 0: one real equation at a real target (G is real
/// there), two (real and imaginary parts) at the upper member of a pair (its conjugate follows
/// for a real K). G(lambda) is the exact transfer function (response/transfer_function.hpp),
/// evaluated once per target; no modal model, no fit and no model update are needed for the
/// placed poles, and the closed loop's certified root search then checks them independently.
///
/// The unknowns are solved for in scaled coordinates K~ = D_u K D_y (D_y the size of each
/// sensor's reading at the targets, D_u that of each actuator's effect), so that neither the
/// solution nor the minimum-norm choice among several depends on the units of the ports: Newton
/// steps of minimum norm (the conditions are fewer than the gains when m p > conditions), with
/// backtracking on |f|, from K = 0 (one step when m = 1 or p = 1: f is affine in K) and then
/// from a few seeded pseudo-random starts when the conditions are nonlinear.
///
/// Which targets: all n when m p >= n and the conditions can be solved; otherwise the dominant
/// ones (lowest |s| first, whole conjugate pairs) up to m + p - 1 conditions. The others are
/// reported as unplaced (DesignResult::unplaced_targets) and the verdict still judges the closed
/// loop against every target, so such a design does not meet its specification unless the
/// unplaced targets happen to be met: the count is a limit of the feedback structure, not of the
/// algorithm (with fewer sensors than modes, `feedback: observer` places them all).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "flexarm/design/design_result.hpp"
#include "flexarm/design/design_spec.hpp"
#include "flexarm/design/design_steps.hpp"
#include "flexarm/design/verdict.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

/// How the pole conditions det(I + K G(lambda_i)) = 0 were solved (solve_pole_conditions).
template <class Scalar>
struct PoleConditionSolution {
  Status status = Status::failed;
  std::string message;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> gains;  ///< K, m x p (zero when failed)
  int conditions = 0;  ///< real conditions: 1 per real target, 2 per conjugate pair
  int starts = 0;      ///< Newton starts tried
  int iterations = 0;  ///< Newton steps of the start that converged (or of all starts, when none did)
  /// max over the targets of |det(I + K~ G~)| relative to its rounding level (below 1: solved)
  Scalar residual = 0;
};

namespace detail {

/// The adjugate of a small square matrix (cofactors from the (k-1) x (k-1) minors): the
/// derivative of the determinant, d det(M) = tr(adj(M) dM), which stays finite where M is
/// singular (as it is at a solution), unlike det(M) M^-1.
template <class Scalar>
ComplexMatrix<Scalar> adjugate(const ComplexMatrix<Scalar>& a) {
  const Eigen::Index k = a.rows();
  ComplexMatrix<Scalar> adj(k, k);
  if (k == 1) {
    adj(0, 0) = Complex<Scalar>(1);
    return adj;
  }
  ComplexMatrix<Scalar> minor(k - 1, k - 1);
  for (Eigen::Index i = 0; i < k; ++i)
    for (Eigen::Index j = 0; j < k; ++j) {
      // adj(i, j) = (-1)^(i+j) det(a without row j and column i)
      for (Eigen::Index r = 0, rr = 0; r < k; ++r) {
        if (r == j) continue;
        for (Eigen::Index c = 0, cc = 0; c < k; ++c) {
          if (c == i) continue;
          minor(rr, cc++) = a(r, c);
        }
        ++rr;
      }
      const Complex<Scalar> d = k == 2 ? minor(0, 0) : Eigen::PartialPivLU<ComplexMatrix<Scalar>>(minor).determinant();
      adj(i, j) = (i + j) % 2 ? -d : d;
    }
  return adj;
}

/// A deterministic value in [-1, 1] (splitmix64): the Newton starts are the same on every
/// platform and in every run.
inline double unit_noise(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
}

}  // namespace detail

/// \brief Solves det(I_m + K G_i) = 0 for a real m x p gain K, one condition per real target
/// and two per conjugate pair (the module comment above: scaled coordinates, minimum-norm
/// Newton steps with backtracking, K = 0 first, then seeded starts).
/// \param g G(lambda_i), p x m each, at the targets' representatives (a real target, or the
///   upper member of a pair)
/// \param real_target whether lambda_i is real (one condition) or a pair's upper member (two)
/// \param extra_starts seeded starts after K = 0 (none are needed when m = 1 or p = 1)
/// \return the gains in the plant's units, or a failed status saying what was tried
template <class Scalar>
PoleConditionSolution<Scalar> solve_pole_conditions(const std::vector<ComplexMatrix<Scalar>>& g, const std::vector<bool>& real_target,
                                                    int extra_starts = 7) {
  using std::abs;
  using std::pow;
  using std::sqrt;
  using Real = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  PoleConditionSolution<Scalar> out;
  FLEXARM_CHECK(!g.empty() && g.size() == real_target.size(), "targets", "one transfer matrix per target is needed");
  const Eigen::Index p = g[0].rows(), m = g[0].cols();
  const Eigen::Index unknowns = m * p;
  for (bool r : real_target) out.conditions += r ? 1 : 2;
  out.gains = Real::Zero(m, p);
  if (out.conditions > unknowns) {
    out.message = std::to_string(out.conditions) + " conditions exceed the " + std::to_string(unknowns) + " gains";
    return out;
  }
  // D_y: each sensor's largest reading over the targets; D_u: each actuator's, after D_y. A port
  // that reads or moves nothing there keeps the scale 1 (its gains then stay at 0: minimum norm).
  Vector dy = Vector::Ones(p), du = Vector::Ones(m);
  for (Eigen::Index i = 0; i < p; ++i) {
    Scalar s = 0;
    for (const auto& gi : g) s = std::max(s, gi.row(i).norm());
    if (s > Scalar(0) && detail::is_finite(s)) dy(i) = s;
  }
  std::vector<ComplexMatrix<Scalar>> gs;  // G~ = D_y^-1 G D_u^-1
  for (const auto& gi : g) gs.push_back(dy.cwiseInverse().asDiagonal() * gi);
  for (Eigen::Index a = 0; a < m; ++a) {
    Scalar s = 0;
    for (const auto& gi : gs) s = std::max(s, gi.col(a).norm());
    if (s > Scalar(0)) du(a) = s;
  }
  for (auto& gi : gs) gi = gi * du.cwiseInverse().asDiagonal();
  const Eigen::Index rank_degree = std::min(m, p);  // det(I + K~ G~) has degree <= min(m, p) in K~
  const auto identity = ComplexMatrix<Scalar>::Identity(m, m);
  // F: the conditions (real parts, and imaginary parts at pairs), each over its rounding level
  const auto evaluate = [&](const Vector& k, Vector& f, Real* jacobian, Scalar& residual) {
    const Real kt = Eigen::Map<const Real>(k.data(), m, p);
    f.resize(out.conditions);
    if (jacobian) jacobian->resize(out.conditions, unknowns);
    residual = 0;
    Eigen::Index row = 0;
    for (std::size_t t = 0; t < gs.size(); ++t) {
      const ComplexMatrix<Scalar> mt = identity + kt.template cast<Complex<Scalar>>() * gs[t];
      const Complex<Scalar> d = m == 1 ? mt(0, 0) : Eigen::PartialPivLU<ComplexMatrix<Scalar>>(mt).determinant();
      // rounding level of det(I + K~ G~): eps times the size of its terms
      const Scalar level = Scalar(64) * std::numeric_limits<Scalar>::epsilon() *
                           pow(Scalar(1) + kt.norm() * gs[t].norm(), static_cast<Scalar>(rank_degree));
      residual = std::max(residual, abs(d) / level);
      if (jacobian) {
        // d det / d K~(a, b) = (G~ adj(M))(b, a)
        const ComplexMatrix<Scalar> ga = gs[t] * detail::adjugate<Scalar>(mt);
        for (Eigen::Index b = 0; b < p; ++b)
          for (Eigen::Index a = 0; a < m; ++a) {
            (*jacobian)(row, a + m * b) = ga(b, a).real();
            if (!real_target[t]) (*jacobian)(row + 1, a + m * b) = ga(b, a).imag();
          }
      }
      f(row++) = d.real();
      if (!real_target[t]) f(row++) = d.imag();
    }
  };
  constexpr int max_steps = 60, max_halvings = 30;
  std::uint64_t seed = 0x5eedf1e8a7c0ffeeull;
  Vector best_k;
  Scalar best_residual = std::numeric_limits<Scalar>::infinity();
  for (int start = 0; start <= extra_starts; ++start) {
    ++out.starts;
    Vector k = Vector::Zero(unknowns);
    if (start > 0) {
      // sizes 1/2 .. 8 in the scaled coordinates, where a gain of 1 doubles a reading
      const Scalar size = Scalar(0.5) * pow(Scalar(2), static_cast<Scalar>((start - 1) % 5));
      for (Eigen::Index u = 0; u < unknowns; ++u) k(u) = size * static_cast<Scalar>(detail::unit_noise(seed));
    }
    Vector f;
    Real jacobian;
    Scalar residual = 0;
    evaluate(k, f, &jacobian, residual);
    int steps = 0;
    for (; steps < max_steps && residual > Scalar(1); ++steps) {
      // the minimum-norm Newton step (fewer conditions than gains: one of many solutions)
      const Vector dk = Eigen::CompleteOrthogonalDecomposition<Real>(jacobian).solve(-f);
      if (!dk.allFinite()) break;
      Scalar alpha = 1;
      Vector trial_f;
      Scalar trial_residual = 0;
      bool accepted = false;
      for (int h = 0; h <= max_halvings; ++h, alpha /= 2) {
        evaluate(k + alpha * dk, trial_f, nullptr, trial_residual);
        if (trial_f.allFinite() && trial_f.norm() < f.norm()) {
          accepted = true;
          break;
        }
      }
      if (!accepted) break;
      k += alpha * dk;
      evaluate(k, f, &jacobian, residual);
    }
    out.iterations += steps;
    if (residual < best_residual) {
      best_residual = residual;
      best_k = k;
    }
    if (residual <= Scalar(1)) {
      out.iterations = steps;
      break;
    }
  }
  out.residual = best_residual;
  if (best_residual <= Scalar(1)) {
    const Real kt = Eigen::Map<const Real>(best_k.data(), m, p);
    out.gains = du.cwiseInverse().asDiagonal() * kt * dy.cwiseInverse().asDiagonal();  // K = D_u^-1 K~ D_y^-1
    if (out.gains.allFinite()) {
      out.status = Status::converged;
      out.message = "solved in " + std::to_string(out.iterations) + " Newton step" + (out.iterations == 1 ? "" : "s") +
                    (out.starts > 1 ? " from start " + std::to_string(out.starts) : std::string());
      return out;
    }
  }
  out.gains = Real::Zero(m, p);
  std::ostringstream why;
  why << "no real gain solves them: Newton from K = 0 and " << extra_starts << " seeded starts (" << out.iterations
      << " steps in all) left |det(I + K G)| at " << static_cast<double>(best_residual)
      << " times its rounding level at best";
  out.message = why.str();
  return out;
}

namespace detail {

/// The targets as units, lowest |s| first: a real target, or a pair's upper member (its conjugate
/// follows); `conditions` 1 or 2.
template <class Scalar>
struct TargetUnit {
  Complex<Scalar> representative;
  bool real = true;
  int conditions = 1;
};

template <class Scalar>
std::vector<TargetUnit<Scalar>> target_units(const std::vector<Complex<Scalar>>& targets) {
  std::vector<TargetUnit<Scalar>> units;
  for (const auto& t : targets) {
    if (RootOrder<Scalar>::is_real(t)) units.push_back({Complex<Scalar>(t.real(), Scalar(0)), true, 1});
    else if (t.imag() > Scalar(0)) units.push_back({t, false, 2});
  }
  return units;
}

/// The dominant whole units within `conditions` real conditions, in order (a unit that does
/// not fit is skipped; a later real one may).
template <class Scalar>
std::vector<std::size_t> units_within(const std::vector<TargetUnit<Scalar>>& units, int conditions) {
  std::vector<std::size_t> chosen;
  int count = 0;
  for (std::size_t u = 0; u < units.size(); ++u)
    if (count + units[u].conditions <= conditions) {
      chosen.push_back(u);
      count += units[u].conditions;
    }
  return chosen;
}

inline std::string static_output_structure(int m, int p, int n) {
  std::ostringstream s;
  s << "static output feedback with " << m << " actuator" << (m == 1 ? "" : "s") << " and " << p << " sensor" << (p == 1 ? "" : "s")
    << " (fewer than the model order " << n << "; m p = " << m * p << (m * p >= n ? " >= " : " < ") << "n, m + p - 1 = " << m + p - 1
    << ")";
  return s.str();
}

/// Validation of the static route with fewer sensors than model states, before any root is
/// sought: some target must be placeable (a conjugate pair needs two conditions).
template <class Scalar>
void check_static_output(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec, const std::vector<Complex<Scalar>>& targets) {
  const int m = plant.inputs(), p = plant.outputs();
  FLEXARM_CHECK(p > 0, "sensors", "at least one sensor is needed");
  const auto units = target_units(targets);
  const bool all = m * p >= spec.model_order;
  FLEXARM_CHECK(all || !units_within(units, m + p - 1).empty(), "design/model_order",
                static_output_structure(m, p, spec.model_order)
                    << " places no target: the dominant target is a conjugate pair (2 conditions) and the gains place at most "
                    << m + p - 1 << " pole; add a sensor, or set \"feedback\": \"observer\" and give design/observer_targets");
}

/// The static route with fewer sensors than model states after iteration 0: the pole
/// conditions on the exact G of the plant as given, the closed loop with the gains found, its
/// certified roots and the verdict against every target, into `result`.
template <class Scalar>
void finish_static_output_design(const BasicPlant<Scalar>& plant, const BasicDesignSpec<Scalar>& spec, const RootSearchOptions<Scalar>& search,
                                 const VerdictOptions<Scalar>& judge, DesignResult<Scalar>& result,
                                 const std::function<void(const DesignIteration<Scalar>&)>& on_iteration,
                                 DesignSearchLog* log = nullptr) {
  const int m = plant.inputs(), p = plant.outputs(), n = spec.model_order;
  const auto units = target_units(result.targets);
  // the sets to try: all targets when the gains are enough (m p >= n), then the dominant
  // whole units within m + p - 1 conditions
  std::vector<std::vector<std::size_t>> candidates;
  std::vector<std::size_t> all(units.size());
  for (std::size_t u = 0; u < units.size(); ++u) all[u] = u;
  if (m * p >= n) candidates.push_back(all);
  const auto dominant = units_within(units, m + p - 1);
  if (candidates.empty() || dominant.size() < all.size()) candidates.push_back(dominant);
  const std::string structure = static_output_structure(m, p, n);
  // G at each target once (the candidate sets share them); none where a target is an
  // eigenvalue of the open loop
  std::vector<std::optional<ComplexMatrix<Scalar>>> g_at;
  for (const auto& unit : units) g_at.push_back(try_transfer_function(plant, unit.representative));
  PoleConditionSolution<Scalar> solution;
  std::vector<std::size_t> placed;
  std::vector<std::string> tried;
  for (const auto& set : candidates) {
    std::vector<ComplexMatrix<Scalar>> g;
    std::vector<bool> real;
    for (std::size_t u : set)
      if (g_at[u]) {
        g.push_back(*g_at[u]);
        real.push_back(units[u].real);
      }
    if (g.size() < set.size()) {
      tried.push_back("a target is an eigenvalue of the open loop (G has a pole there)");
      continue;
    }
    // one input or one output: the conditions are affine in K, Newton from 0 is exact
    solution = solve_pole_conditions<Scalar>(g, real, std::min(m, p) == 1 ? 0 : 7);
    tried.push_back(std::to_string(solution.conditions) + " conditions (" + std::to_string(set.size()) + " of " +
                    std::to_string(units.size()) + " targets, pairs counted once): " + solution.message);
    if (solution.status == Status::converged) {
      placed = set;
      break;
    }
  }
  DesignIteration<Scalar> it;
  it.index = 1;  // no model_poles: no modal model is fitted
  result.gains = solution.gains;
  auto closed = plant.with_output_feedback(solution.gains);
  // seeds: the placed targets (true roots now, to Newton's accuracy), their mirror images -lambda
  // (position feedback of a conservative arm keeps the spectrum symmetric about s = 0, so each
  // placed root has one) and the open-loop dominant roots; they change the cost, not the certificate
  std::vector<Complex<Scalar>> seeds;
  for (std::size_t u : placed) {
    seeds.push_back(units[u].representative);
    seeds.push_back(-std::conj(units[u].representative));
  }
  seeds.insert(seeds.end(), result.iterations[0].true_poles.begin(), result.iterations[0].true_poles.end());
  const auto roots = logged_search(closed, seeded_options<Scalar>(search, spec.seed_searches, seeds, nullptr), 1, log);
  it.gains = solution.gains;
  std::tie(it.position_gain, it.velocity_gain) = joint_gains(closed, result.joint);
  it.true_poles = track(roots.roots, result.targets);
  std::tie(it.error, it.relative_error) = target_error(it.true_poles, result.targets);
  // each unit's poles: the target, and its conjugate for a pair
  const auto append_poles = [&units](std::size_t u, std::vector<Complex<Scalar>>& list) {
    list.push_back(units[u].representative);
    if (!units[u].real) list.push_back(std::conj(units[u].representative));
  };
  for (std::size_t u = 0; u < units.size(); ++u)
    append_poles(u, std::find(placed.begin(), placed.end(), u) != placed.end() ? it.placed_poles : result.unplaced_targets);
  result.iterations.push_back(it);
  if (on_iteration) on_iteration(it);

  std::string tried_text;
  for (std::size_t k = 0; k < tried.size(); ++k) tried_text += (k ? "; then " : "") + tried[k];
  if (solution.status == Status::converged) {
    result.status = Status::converged;
    result.message = structure + ": the exact pole conditions det(I + K G(s)) = 0 hold at " +
                     std::to_string(it.placed_poles.size()) + " of the " + std::to_string(result.targets.size()) + " targets (" +
                     tried_text + ")";
  } else {
    result.status = Status::failed;
    result.message = structure + ": " + tried_text;
  }
  result.closed_loop_plant = closed;
  result.verdict = judge_closed_loop(roots, result.targets, judge);
  if (!result.unplaced_targets.empty()) {
    std::ostringstream why;
    why << result.unplaced_targets.size() << " of the " << result.targets.size() << " targets (";
    for (std::size_t k = 0; k < result.unplaced_targets.size(); ++k)
      if (result.unplaced_targets[k].imag() >= Scalar(0))
        why << (k ? ", " : "") << pole_text(result.unplaced_targets[k]) << (RootOrder<Scalar>::is_real(result.unplaced_targets[k]) ? "" : " and its conjugate");
    why << ") are beyond " << structure << ": they were not placed; add sensors, or set \"feedback\": \"observer\"";
    result.verdict.failures.insert(result.verdict.failures.begin(), why.str());
  }
  result.position_gain = it.position_gain;
  result.velocity_gain = it.velocity_gain;
}

}  // namespace detail
}  // namespace flexarm
