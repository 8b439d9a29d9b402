// SPDX-License-Identifier: MIT
/// \file
/// \brief The stiffness-limited design of sec. 2.2.2: R_min, the least-inertia radius, its check.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/detail/tolerances.hpp"
#include "flexarm/roots/bracketed_root.hpp"
#include "flexarm/sizing/clamped_frequency.hpp"
#include "flexarm/sizing/drive_stiffness.hpp"
#include "flexarm/sizing/problem.hpp"

namespace flexarm {

/// The stiffness-limited design (sec. 2.2.2): the radius and drive of least total actuator
/// inertia whose clamped frequency reaches alpha x bandwidth.
template <class Scalar>
struct BasicStiffnessDesign {
  Scalar radius = 0;            ///< R_stiffness (m)
  Scalar min_radius = 0;        ///< R_min: the radius that reaches the frequency with a rigid drive
  Scalar link_mass = 0;         ///< (kg)
  Scalar drive_stiffness = 0;   ///< k (N m / rad)
  Scalar drive_area = 0;        ///< per member (m^2)
  Scalar drive_mass = 0;        ///< (kg)
  Scalar drive_stress = 0;      ///< tight-span stress under the actuator torque (Pa)
  bool drive_strength_governs = false;  ///< the drive is sized by its stress, not by stiffness
  BasicActuatorInertia<Scalar> inertia;  ///< both actuators' inertias
  Scalar objective = 0;         ///< elbow + shoulder_weight x shoulder: what the split minimised
  Scalar joint_inertia = 0;     ///< J about the elbow (kg m^2), for theta / T^2
  BasicNaturalFrequency<Scalar> clamped_frequency;  ///< verification of the design by the search
  Scalar frequency_error = 0;   ///< |omega_1 - required| / required (0 if the drive's strength governs)
  int evaluations = 0;          ///< characteristic-function solves in the optimisation
  Status status = Status::failed;
  std::string message;
};

/// R_min of rigid_drive_min_radius.
template <class Scalar>
struct BasicMinRadius {
  Scalar radius = 0;  ///< R_min (m), when converged
  /// converged; failed when no radius brackets the frequency; max_iterations from the
  /// false-position solve
  Status status = Status::failed;
  int evaluations = 0;  ///< clamped-frequency searches spent (bracket and solve)
};

using StiffnessDesign = BasicStiffnessDesign<double>;
using MinRadius = BasicMinRadius<double>;

/// R_min: the radius at which the rigid-drive (cantilever + payload) fundamental equals omega;
/// below it no drive is stiff enough. The fundamental grows monotonically with R (Rayleigh:
/// EI ~ R^4, mass at most ~ R^2), so a bracket is widened by factors of 2 and closed by false
/// position (roots/bracketed_root.hpp) on the exact first eigenvalue.
template <class Scalar>
BasicMinRadius<Scalar> rigid_drive_min_radius(const BasicArm<Scalar>& arm, Scalar omega,
                                              const BasicSizingOptions<Scalar>& options = {}) {
  using std::log;
  using std::exp;
  auto g = [&](Scalar log_r) { return log(clamped_frequency(arm.rigid_drive_chain(exp(log_r)), options).value / omega); };
  BasicMinRadius<Scalar> out;
  const int doublings = detail::Tolerances<Scalar>::bracket_doublings();
  Scalar lo = log(arm.length / Scalar(100)), hi = lo;
  Scalar glo = g(lo), ghi = glo;
  const Scalar step = log(Scalar(2));
  while (glo > 0 && out.evaluations < doublings) { lo -= step; glo = g(lo); ++out.evaluations; }
  hi = lo;
  ghi = glo;
  while (ghi <= 0 && out.evaluations < 2 * doublings) { hi += step; ghi = g(hi); ++out.evaluations; }
  if (!(glo <= 0 && ghi > 0)) return out;
  if (hi - lo > step) lo = hi - step, glo = g(lo);
  // a relative tolerance on R is an absolute one on log R
  const auto root = bracketed_root<Scalar>(g, lo, hi, glo, ghi, options.radius_tolerance, options.max_iterations);
  out.evaluations += root.iterations;
  out.status = root.status;
  out.radius = exp(root.root);
  return out;
}

namespace detail {

/// The least-inertia search of stiffness_design over u = log(R / R_min - 1): the objective
/// (infinite where no drive reaches the frequency) and its two steps, a log scan and a
/// golden-section refinement.
template <class Scalar>
class LeastInertiaSearch {
 public:
  LeastInertiaSearch(const BasicSizingProblem<Scalar>& problem, Scalar torque, Scalar r_min,
                     const BasicSizingOptions<Scalar>& options, BasicStiffnessDesign<Scalar>& out)
      : problem_(problem), torque_(torque), r_min_(r_min), options_(options), out_(out) {}

  Scalar radius_at(Scalar u) const {
    using std::exp;
    return r_min_ * (Scalar(1) + exp(u));
  }

  /// The least drive area at R: for the frequency, or for the torque if that needs more.
  BasicDriveArea<Scalar> area_at(Scalar R) {
    ++out_.evaluations;
    auto a = drive_area_for_frequency(problem_.arm, R, problem_.required_clamped_frequency(), options_);
    if (a.status == Status::converged) a.area = std::max(a.area, problem_.arm.drive_area_for_torque(torque_, R));
    return a;
  }

  Scalar objective(Scalar u) {
    const Scalar R = radius_at(u);
    const auto a = area_at(R);
    return a.status != Status::converged ? std::numeric_limits<Scalar>::infinity()
                                         : problem_.split_objective(problem_.arm.actuator_inertia(R, a.area));
  }

  /// Step 1: the objective on a log scan; the index of its least value (nothing if infinite
  /// everywhere). Sets stalled when the least lies at an end of the scan.
  bool scan() {
    using std::log;
    const int n = std::max(options_.scan_points, 3);
    const Scalar u0 = log(options_.scan_low), u1 = log(options_.scan_high);
    us_.assign(static_cast<std::size_t>(n), Scalar(0));
    std::vector<Scalar> js(static_cast<std::size_t>(n));
    best_ = 0;
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      us_[k] = u0 + (u1 - u0) * Scalar(i) / Scalar(n - 1);
      js[k] = objective(us_[k]);
      if (js[k] < js[best_]) best_ = k;
    }
    if (!(js[best_] < std::numeric_limits<Scalar>::infinity())) {
      out_.status = Status::failed;
      out_.message = "no drive reaches the required clamped frequency (beyond the belt's own resonance?)";
      return false;
    }
    out_.status = Status::converged;
    if (best_ == 0 || best_ + 1 == static_cast<std::size_t>(n)) {
      out_.status = Status::stalled;
      out_.message = "the least-inertia radius lies at the edge of the scanned range";
    }
    return true;
  }

  /// Step 2: golden section on [u_{best-1}, u_{best+1}] to optimum_tolerance in R; returns u.
  Scalar refine() {
    using std::sqrt;
    const std::size_t n = us_.size();
    Scalar a = us_[best_ == 0 ? 0 : best_ - 1], b = us_[std::min(best_ + 1, n - 1)];
    const Scalar g = (sqrt(Scalar(5)) - Scalar(1)) / Scalar(2);
    Scalar x1 = b - g * (b - a), x2 = a + g * (b - a);
    Scalar f1 = objective(x1), f2 = objective(x2);
    int golden = 0;
    // |du| = |dR| / (R - R_min): the tolerance is on R
    while (golden < options_.max_iterations && radius_at(b) - radius_at(a) > options_.optimum_tolerance * radius_at(a)) {
      if (f1 < f2) {
        b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = objective(x1);
      } else {
        a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = objective(x2);
      }
      ++golden;
    }
    if (golden >= options_.max_iterations && out_.status == Status::converged) {
      out_.status = Status::max_iterations;
      out_.message = "golden-section refinement did not reach the radius tolerance";
    }
    return f1 < f2 ? x1 : x2;
  }

 private:
  const BasicSizingProblem<Scalar>& problem_;
  Scalar torque_, r_min_;
  const BasicSizingOptions<Scalar>& options_;
  BasicStiffnessDesign<Scalar>& out_;
  std::vector<Scalar> us_;
  std::size_t best_ = 0;
};

/// Step 3 of stiffness_design: the design at radius R, and its verification by the root search.
template <class Scalar>
void complete_stiffness_design(const BasicSizingProblem<Scalar>& problem, Scalar torque, Scalar R,
                               const BasicSizingOptions<Scalar>& options, BasicStiffnessDesign<Scalar>& out) {
  using std::abs;
  const auto& arm = problem.arm;
  const Scalar omega = problem.required_clamped_frequency();
  const auto frequency_drive = drive_area_for_frequency(arm, R, omega, options);
  // a drive that reaches no frequency counts as area -1: the torque's drive governs
  const Scalar area_frequency = frequency_drive.status == Status::converged ? frequency_drive.area : Scalar(-1);
  const Scalar area_torque = arm.drive_area_for_torque(torque, R);
  out.radius = R;
  out.link_mass = arm.link_mass(R);
  out.drive_strength_governs = area_torque > area_frequency;
  out.drive_area = std::max(area_frequency, area_torque);
  out.drive_stiffness = arm.drive_stiffness(out.drive_area, R);
  out.drive_mass = arm.drive_mass(out.drive_area);
  out.drive_stress = torque / (R * out.drive_area);
  out.inertia = arm.actuator_inertia(R, out.drive_area);
  out.objective = problem.split_objective(out.inertia);
  out.joint_inertia = arm.joint_inertia(R);
  out.clamped_frequency = clamped_frequency(arm.clamped_chain(R, out.drive_area), options);
  out.frequency_error = out.drive_strength_governs ? Scalar(0) : abs(out.clamped_frequency.value - omega) / omega;
  const bool verified = out.clamped_frequency.certified &&
                        (out.drive_strength_governs ? out.clamped_frequency.value >= omega * (Scalar(1) - options.frequency_tolerance)
                                                    : out.frequency_error <= options.frequency_tolerance);
  if (!verified) {
    out.status = Status::failed;
    out.message = "the root search does not confirm the clamped frequency of the design";
  }
  if (out.status == Status::converged) out.message = "least-inertia design verified by the root search";
}

}  // namespace detail

/// R_stiffness (sec. 2.2.2): over R > R_min, the drive is the least that gives the required
/// clamped frequency (or carries the torque, if that needs more), and R is chosen to minimise the
/// total inertia both actuators move (design rule 2). The driver over four steps: R_min
/// (rigid_drive_min_radius), a log scan and a golden-section refinement of u = log(R / R_min - 1)
/// (detail::LeastInertiaSearch), and the design at the optimum verified by the root search
/// (detail::complete_stiffness_design).
template <class Scalar>
BasicStiffnessDesign<Scalar> stiffness_design(const BasicSizingProblem<Scalar>& problem, Scalar torque,
                                              const BasicSizingOptions<Scalar>& options = {}) {
  problem.validate("");
  check_nonnegative(torque, "torque");
  BasicStiffnessDesign<Scalar> out;
  const auto r_min = rigid_drive_min_radius(problem.arm, problem.required_clamped_frequency(), options);
  out.evaluations += r_min.evaluations;
  out.min_radius = r_min.radius;
  if (r_min.status != Status::converged) {
    out.status = Status::failed;
    out.message = "no radius reaches the required clamped frequency with a rigid drive";
    return out;
  }
  detail::LeastInertiaSearch<Scalar> search(problem, torque, r_min.radius, options, out);
  if (!search.scan()) return out;
  const Scalar R = search.radius_at(search.refine());
  detail::complete_stiffness_design(problem, torque, R, options, out);
  return out;
}

}  // namespace flexarm
