// SPDX-License-Identifier: MIT
/// \file
/// \brief Strength radius, stiffness radius and the speed penalty of sec. 2 (Fig. 2-2).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/roots/search.hpp"
#include "flexarm/sizing/arm.hpp"

namespace flexarm {

/// What a sizing is asked to achieve: a bang-bang move of `angle` in `time` (sec. 2.3) and a
/// clamped-actuator natural frequency of alpha x the servo bandwidth (sec. 2.2.2).
template <class Scalar>
struct BasicSizingProblem {
  BasicArm<Scalar> arm;
  Scalar angle = Scalar(3.14159265358979323846264338327950288L);  ///< theta (rad)
  Scalar time = Scalar(1);                                        ///< T (s)
  Scalar servo_bandwidth = 0;  ///< desired closed-loop bandwidth (rad/s)
  Scalar alpha = Scalar(3);    ///< clamped frequency / bandwidth; ~3 for position + velocity feedback
  /// Weight of the shoulder actuator's inertia in the quantity the material split minimises,
  /// elbow + shoulder_weight x shoulder (design rule 2). 1: "the total inertia experienced by all
  /// motors"; 0: the elbow actuator's alone (the belt then costs almost nothing).
  Scalar shoulder_weight = Scalar(1);

  void validate(const std::string& field) const {
    arm.validate(field + "/arm");
    check_positive(angle, field + "/motion/angle");
    check_positive(time, field + "/motion/time");
    check_positive(servo_bandwidth, field + "/stiffness/servo_bandwidth");
    check_positive(alpha, field + "/stiffness/alpha");
    check_nonnegative(shoulder_weight, field + "/stiffness/shoulder_weight");
  }

  /// The quantity the material split minimises (kg m^2).
  Scalar split_objective(const BasicActuatorInertia<Scalar>& j) const { return j.elbow + shoulder_weight * j.shoulder; }

  /// theta / T^2 (rad / s^2) of the strength-limited design: the actuator is sized for it.
  Scalar theta_over_T2() const { return angle / (time * time); }
  /// alpha x bandwidth (rad/s): the clamped-actuator natural frequency the arm must reach.
  Scalar required_clamped_frequency() const { return alpha * servo_bandwidth; }
};

/// Tolerances and search limits of the sizing, gathered in one place.
template <class Scalar>
struct BasicSizingOptions {
  /// Relative tolerance on R for R_strength and for the rigid-drive limit R_min. 1e-10: far
  /// below any engineering meaning, well above the ~1e-13 noise of the computed frequencies.
  Scalar radius_tolerance = Scalar(1e-10);
  /// Relative tolerance on R at the least-inertia optimum. The objective is flat there (an error
  /// d in R changes it by ~d^2), so 1e-7 in R is ~1e-14 in the inertia: rounding level.
  Scalar optimum_tolerance = Scalar(1e-7);
  /// The optimum is first bracketed on a log scan of R / R_min - 1 over [scan_low, scan_high].
  int scan_points = 60;
  Scalar scan_low = Scalar(1e-5);
  Scalar scan_high = Scalar(1e3);
  /// A verified design's first eigenvalue must match the required frequency to this (relative):
  /// the drive is solved from the exact characteristic function, so only rounding separates them.
  Scalar frequency_tolerance = Scalar(1e-8);
  int max_iterations = 300;
  RootSearchOptions<Scalar> roots = [] {
    RootSearchOptions<Scalar> o;
    o.count = 2;  // the fundamental conjugate pair
    return o;
  }();
};

/// The clamped-actuator natural frequency: |s| of the first eigenvalue of the exact model.
template <class Scalar>
struct BasicNaturalFrequency {
  Scalar value = 0;          ///< |s_1| (rad/s)
  Complex<Scalar> root{0};   ///< s_1 (upper half plane)
  bool certified = false;    ///< the argument principle confirmed the root count
  Status status = Status::failed;
  std::string message;
};

/// The strength-limited design (sec. 2.2.1): the smallest R whose root stress under the
/// bang-bang torque M = 4 J theta / T^2 is the allowable stress.
template <class Scalar>
struct BasicStrengthDesign {
  Scalar radius = 0;          ///< R_strength (m)
  Scalar link_mass = 0;       ///< link 2 (kg)
  Scalar joint_inertia = 0;   ///< J about the elbow (kg m^2)
  Scalar torque = 0;          ///< M = 4 J theta / T^2 (N m): the actuator is sized to this
  Scalar stress = 0;          ///< 3.7 M / R^3 at the link root (Pa), = allowable
  Scalar drive_area = 0;      ///< per member, sized for the torque alone (m^2)
  Scalar drive_mass = 0;      ///< (kg)
  /// Clamped frequencies (rad/s) with that drive and with a rigid drive (an upper bound).
  BasicNaturalFrequency<Scalar> clamped_frequency;
  BasicNaturalFrequency<Scalar> rigid_drive_frequency;
  int iterations = 0;
  Status status = Status::failed;
};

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

/// Both designs and the speed penalty of sec. 2.3.
template <class Scalar>
struct BasicSizingResult {
  BasicStrengthDesign<Scalar> strength;
  BasicStiffnessDesign<Scalar> stiffness;
  Scalar required_frequency = 0;          ///< alpha x bandwidth (rad/s)
  Scalar torque = 0;                      ///< actuator torque of the strength-limited arm (N m)
  Scalar theta_over_T2_strength = 0;      ///< = the target (rad / s^2)
  Scalar theta_over_T2_stiffness = 0;     ///< M / 4 J_stiffness with the same torque
  Scalar speed_ratio = 1;                 ///< theta_over_T2_stiffness / theta_over_T2_strength
  Scalar angle_strength = 0;              ///< angle moved in the target time T (rad)
  Scalar angle_stiffness = 0;             ///< angle the stiffness-limited arm moves in T (rad)
  bool stiffness_governs = false;         ///< R_stiffness > R_strength
  Status status = Status::failed;
  std::string message;
};

template <class Scalar>
struct BasicSweepPoint {
  std::string material;
  Scalar length = 0;
  Scalar payload_mass = 0;
  BasicSizingResult<Scalar> result;
};

using SizingProblem = BasicSizingProblem<double>;
using SizingOptions = BasicSizingOptions<double>;
using NaturalFrequency = BasicNaturalFrequency<double>;
using StrengthDesign = BasicStrengthDesign<double>;
using StiffnessDesign = BasicStiffnessDesign<double>;
using SizingResult = BasicSizingResult<double>;
using SweepPoint = BasicSweepPoint<double>;

/// The first eigenvalue of a chain by the exact transfer-matrix model (roots/search.hpp).
template <class Scalar>
BasicNaturalFrequency<Scalar> clamped_frequency(const BasicChain<Scalar>& chain,
                                                const BasicSizingOptions<Scalar>& options = {}) {
  using std::abs;
  BasicNaturalFrequency<Scalar> f;
  const auto roots = find_eigenvalues(chain, options.roots);
  f.certified = roots.certified;
  f.status = roots.status;
  f.message = roots.message;
  if (roots.roots.empty()) {
    f.status = Status::failed;
    return f;
  }
  // ordered by |s| with conjugates adjacent: take the upper member of the first pair
  Complex<Scalar> s = roots.roots.front().value;
  if (roots.roots.size() > 1 && roots.roots[1].value.imag() > s.imag() &&
      abs(abs(roots.roots[1].value) - abs(s)) <= Scalar(1e-9) * abs(s))
    s = roots.roots[1].value;
  f.root = s;
  f.value = abs(s);
  return f;
}

/// theta / T^2 = M / 4J (sec. 2.3): bang-bang with torque M for T/2 then -M for T/2 moves a
/// rigid inertia J by 2 x (1/2)(M/J)(T/2)^2 = M T^2 / (4J).
template <class Scalar>
Scalar bang_bang_theta_over_T2(Scalar torque, Scalar inertia) {
  return torque / (Scalar(4) * inertia);
}

/// R_strength (sec. 2.2.1): sigma = c M / R^3 = allowable with M = 4 J(R) theta / T^2 and
/// J(R) = mu(R) L^3 / 3 + m L^2 + J_p, mu = rho pi (1 - q^2) R^2. That is the cubic
///   R^3 - b R^2 - d = 0,  b = 4 c a rho pi (1 - q^2) L^3 / (3 sigma),  d = 4 c a (m L^2 + J_p) / sigma,
/// a = theta / T^2, which has exactly one positive root (R > b); Newton from R0 = b + d^(1/3)
/// (to its right, where the cubic is convex) converges monotonically.
template <class Scalar>
BasicStrengthDesign<Scalar> strength_design(const BasicSizingProblem<Scalar>& problem,
                                            const BasicSizingOptions<Scalar>& options = {}) {
  using std::abs;
  using std::cbrt;
  problem.validate("");
  const auto& arm = problem.arm;
  const Scalar pi = BasicHollowSection<Scalar>::pi();
  const Scalar L = arm.length;
  const Scalar q = arm.inner_ratio;
  const Scalar c = arm.section(Scalar(1)).stress_coefficient();
  const Scalar a = problem.theta_over_T2();
  const Scalar sigma = arm.link_material.allowable_stress;
  const Scalar b = Scalar(4) * c * a * arm.link_material.density * pi * (Scalar(1) - q * q) * L * L * L / (Scalar(3) * sigma);
  const Scalar d = Scalar(4) * c * a * (arm.payload_mass * L * L + arm.payload_inertia) / sigma;
  BasicStrengthDesign<Scalar> out;
  Scalar R = b + cbrt(d);
  out.status = Status::max_iterations;
  for (int it = 0; it < options.max_iterations; ++it) {
    out.iterations = it + 1;
    const Scalar f = R * R * R - b * R * R - d;
    const Scalar df = Scalar(3) * R * R - Scalar(2) * b * R;
    if (!(df > Scalar(0))) break;
    const Scalar step = f / df;
    R -= step;
    if (abs(step) <= options.radius_tolerance * R) {
      out.status = Status::converged;
      break;
    }
  }
  out.radius = R;
  out.link_mass = arm.link_mass(R);
  out.joint_inertia = arm.joint_inertia(R);
  out.torque = Scalar(4) * out.joint_inertia * a;
  out.stress = arm.section(R).bending_stress(out.torque);
  out.drive_area = arm.drive_area_for_torque(out.torque, R);
  out.drive_mass = arm.drive_mass(out.drive_area);
  out.clamped_frequency = clamped_frequency(arm.clamped_chain(R, out.drive_area), options);
  out.rigid_drive_frequency = clamped_frequency(arm.rigid_drive_chain(R), options);
  return out;
}

namespace detail {

/// a / b for two scaled values, as a plain complex number.
template <class Scalar>
Complex<Scalar> scaled_ratio(const ScaledComplex<Scalar>& a, const ScaledComplex<Scalar>& b) {
  using std::exp;
  return a.mantissa / b.mantissa * exp(a.log_scale - b.log_scale);
}

/// Illinois false position on a bracket [lo, hi] with f(lo) < 0 < f(hi) (or the reverse);
/// stops when the bracket is narrower than tol (absolute, in x).
template <class Scalar, class F>
Scalar bracketed_root(F&& f, Scalar lo, Scalar hi, Scalar flo, Scalar fhi, Scalar tol, int max_iterations,
                      int& iterations, Status& status) {
  using std::abs;
  int side = 0;
  status = Status::max_iterations;
  Scalar x = lo;
  for (iterations = 0; iterations < max_iterations; ++iterations) {
    x = (lo * fhi - hi * flo) / (fhi - flo);
    // fall back to bisection if the false-position point is not strictly inside
    if (!(x > std::min(lo, hi) && x < std::max(lo, hi))) x = (lo + hi) / 2;
    const Scalar fx = f(x);
    if (fx == Scalar(0) || abs(hi - lo) <= tol) {
      status = Status::converged;
      return x;
    }
    if ((fx < 0) == (flo < 0)) {
      lo = x;
      flo = fx;
      if (side == -1) fhi /= 2;
      side = -1;
    } else {
      hi = x;
      fhi = fx;
      if (side == 1) flo /= 2;
      side = 1;
    }
  }
  return x;
}

}  // namespace detail

/// The joint stiffness result of required_joint_stiffness.
template <class Scalar>
struct BasicRequiredStiffness {
  Scalar stiffness = 0;   ///< k_e (N m / rad); <= 0 means no positive spring reaches omega
  Scalar residual = 0;    ///< |D(i omega)| / |k_e D_rigid(i omega)|, dimensionless
  bool feasible = false;
};

/// The elbow spring k_e that puts an eigenvalue of the clamped arm (no inertia at the elbow)
/// exactly at s = i omega. The characteristic function of a chain with one joint is affine in
/// the joint's stiffness (rotary_joint.hpp: k C2(T) = k I + N), so
///   D(i omega; k) = k D_rigid(i omega) + D(i omega; 0),   k_e = -D(i omega; 0) / D_rigid(i omega),
/// with D_rigid the chain without the joint: two exact evaluations, no lumping (then checked by a
/// third: the residual). For omega below
/// the rigid-drive fundamental the eigenvalue placed is the fundamental (interlacing: the
/// free-joint chain's second frequency lies above the clamped chain's first).
template <class Scalar>
BasicRequiredStiffness<Scalar> required_joint_stiffness(const BasicArm<Scalar>& arm, Scalar R, Scalar omega,
                                                        const BasicSizingOptions<Scalar>& options = {}) {
  using std::abs;
  const Complex<Scalar> s(0, omega);
  const auto rigid = characteristic(arm.rigid_drive_chain(R), s).value;
  // D(k) / D_rigid: real on the imaginary axis (undamped chain) up to rounding
  auto g = [&](Scalar k) {
    return detail::scaled_ratio(characteristic(arm.clamped_chain_with_stiffness(R, k), s).value, rigid).real();
  };
  BasicRequiredStiffness<Scalar> out;
  Scalar k = -g(Scalar(0));
  // the residual is g(k) / k = |D(k)| / |k D_rigid|: 0 at a root, 1 for a unit error in k
  auto residual = [&](Scalar kk) { return abs(g(kk)) / abs(kk); };
  out.feasible = k > Scalar(0) && detail::is_finite(k);
  if (!out.feasible) return out;
  out.residual = residual(k);
  // the affine identity is exact for the compound formulation; should a formulation ever scale
  // D differently, secant steps on g restore the root (and the residual shows whether they did)
  Scalar k_prev = k * Scalar(1.001), g_prev = g(k_prev);
  for (int it = 0; it < options.max_iterations && out.residual > options.frequency_tolerance; ++it) {
    const Scalar gk = g(k);
    if (gk == g_prev) break;
    const Scalar next = k - gk * (k - k_prev) / (gk - g_prev);
    k_prev = k;
    g_prev = gk;
    k = next;
    if (!(k > Scalar(0)) || !detail::is_finite(k)) {
      out.feasible = false;
      return out;
    }
    out.residual = residual(k);
  }
  out.stiffness = k;
  return out;
}

/// The drive area per member that makes the clamped fundamental exactly omega, belt inertia
/// included. The belt's inertia at the elbow, J_b = k rho L^2 / (3 E), sits at the joint's own
/// station, where a spring k and an inertia J_b act on the link root as one spring k - J_b omega^2
/// at s = i omega; so k = k_e / (1 - rho L^2 omega^2 / (3 E)). Returns a negative area when no
/// drive reaches omega (R <= R_min, or omega beyond the belt's own resonance).
template <class Scalar>
Scalar drive_area_for_frequency(const BasicArm<Scalar>& arm, Scalar R, Scalar omega,
                                const BasicSizingOptions<Scalar>& options = {}) {
  const auto ke = required_joint_stiffness(arm, R, omega, options);
  const auto& m = arm.drive_material;
  const Scalar belt = Scalar(1) - m.density * arm.length * arm.length * omega * omega / (Scalar(3) * m.youngs_modulus);
  if (!ke.feasible || !(belt > Scalar(0))) return Scalar(-1);
  return arm.drive_area_for_stiffness(ke.stiffness / belt, R);
}

/// R_min: the radius at which the rigid-drive (cantilever + payload) fundamental equals omega;
/// below it no drive is stiff enough. The fundamental grows monotonically with R (Rayleigh:
/// EI ~ R^4, mass at most ~ R^2), so a bracket is widened by factors of 2 and closed by false
/// position on the exact first eigenvalue.
template <class Scalar>
Scalar rigid_drive_min_radius(const BasicArm<Scalar>& arm, Scalar omega, const BasicSizingOptions<Scalar>& options,
                              Status& status, int& iterations) {
  using std::log;
  using std::exp;
  auto g = [&](Scalar log_r) { return log(clamped_frequency(arm.rigid_drive_chain(exp(log_r)), options).value / omega); };
  Scalar lo = log(arm.length / Scalar(100)), hi = lo;
  Scalar glo = g(lo), ghi = glo;
  iterations = 0;
  const Scalar step = log(Scalar(2));
  while (glo > 0 && iterations < 200) { lo -= step; glo = g(lo); ++iterations; }
  hi = lo;
  ghi = glo;
  while (ghi <= 0 && iterations < 400) { hi += step; ghi = g(hi); ++iterations; }
  if (!(glo <= 0 && ghi > 0)) {
    status = Status::failed;
    return Scalar(0);
  }
  if (hi - lo > step) lo = hi - step, glo = g(lo);
  int it = 0;
  // a relative tolerance on R is an absolute one on log R
  const Scalar x = detail::bracketed_root<Scalar>(g, lo, hi, glo, ghi, options.radius_tolerance, options.max_iterations, it,
                                                  status);
  iterations += it;
  return exp(x);
}

/// R_stiffness (sec. 2.2.2): over R > R_min, the drive is the least that gives the required
/// clamped frequency (or carries the torque, if that needs more), and R is chosen to minimise the
/// total inertia both actuators move (design rule 2). Minimised over u = log(R / R_min - 1) by a
/// log scan and golden-section refinement; the design is then verified by the root search.
template <class Scalar>
BasicStiffnessDesign<Scalar> stiffness_design(const BasicSizingProblem<Scalar>& problem, Scalar torque,
                                              const BasicSizingOptions<Scalar>& options = {}) {
  using std::abs;
  using std::exp;
  using std::log;
  problem.validate("");
  check_nonnegative(torque, "torque");
  const auto& arm = problem.arm;
  const Scalar omega = problem.required_clamped_frequency();
  BasicStiffnessDesign<Scalar> out;
  int it = 0;
  Status st = Status::failed;
  const Scalar r_min = rigid_drive_min_radius(arm, omega, options, st, it);
  out.evaluations += it;
  out.min_radius = r_min;
  if (st != Status::converged) {
    out.status = Status::failed;
    out.message = "no radius reaches the required clamped frequency with a rigid drive";
    return out;
  }
  auto area_at = [&](Scalar R) {
    ++out.evaluations;
    const Scalar a = drive_area_for_frequency(arm, R, omega, options);
    return a < Scalar(0) ? a : std::max(a, arm.drive_area_for_torque(torque, R));
  };
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  auto objective = [&](Scalar u) {
    const Scalar R = r_min * (Scalar(1) + exp(u));
    const Scalar a = area_at(R);
    return a < Scalar(0) ? inf : problem.split_objective(arm.actuator_inertia(R, a));
  };
  // scan
  const int n = std::max(options.scan_points, 3);
  const Scalar u0 = log(options.scan_low), u1 = log(options.scan_high);
  std::vector<Scalar> us(static_cast<std::size_t>(n)), js(static_cast<std::size_t>(n));
  std::size_t best = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    us[k] = u0 + (u1 - u0) * Scalar(i) / Scalar(n - 1);
    js[k] = objective(us[k]);
    if (js[k] < js[best]) best = k;
  }
  if (!(js[best] < inf)) {
    out.status = Status::failed;
    out.message = "no drive reaches the required clamped frequency (beyond the belt's own resonance?)";
    return out;
  }
  out.status = Status::converged;
  if (best == 0 || best + 1 == static_cast<std::size_t>(n)) {
    out.status = Status::stalled;
    out.message = "the least-inertia radius lies at the edge of the scanned range";
  }
  // golden section on [u_{best-1}, u_{best+1}]
  Scalar a = us[best == 0 ? 0 : best - 1], b = us[std::min(best + 1, static_cast<std::size_t>(n - 1))];
  const Scalar g = (std::sqrt(Scalar(5)) - Scalar(1)) / Scalar(2);
  Scalar x1 = b - g * (b - a), x2 = a + g * (b - a);
  Scalar f1 = objective(x1), f2 = objective(x2);
  int golden = 0;
  // |du| = |dR| / (R - R_min): convert the tolerance on R
  auto r_of = [&](Scalar u) { return r_min * (Scalar(1) + exp(u)); };
  while (golden < options.max_iterations && r_of(b) - r_of(a) > options.optimum_tolerance * r_of(a)) {
    if (f1 < f2) {
      b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = objective(x1);
    } else {
      a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = objective(x2);
    }
    ++golden;
  }
  if (golden >= options.max_iterations && out.status == Status::converged) {
    out.status = Status::max_iterations;
    out.message = "golden-section refinement did not reach the radius tolerance";
  }
  const Scalar u = f1 < f2 ? x1 : x2;
  const Scalar R = r_of(u);
  const Scalar area_frequency = drive_area_for_frequency(arm, R, omega, options);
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
  return out;
}

/// Both designs and the speed penalty (sec. 2.3): the actuator torque is sized for the
/// strength-limited arm's theta / T^2; the same torque moves the stiffness-limited arm at
/// theta / T^2 = M / 4 J(R_stiffness). If R_stiffness <= R_strength stiffness costs nothing.
template <class Scalar>
BasicSizingResult<Scalar> size_arm(const BasicSizingProblem<Scalar>& problem,
                                   const BasicSizingOptions<Scalar>& options = {}) {
  BasicSizingResult<Scalar> out;
  out.required_frequency = problem.required_clamped_frequency();
  out.strength = strength_design(problem, options);
  out.torque = out.strength.torque;
  out.stiffness = stiffness_design(problem, out.torque, options);
  out.theta_over_T2_strength = problem.theta_over_T2();
  out.stiffness_governs = out.stiffness.radius > out.strength.radius;
  const Scalar j = out.stiffness_governs ? out.stiffness.joint_inertia : out.strength.joint_inertia;
  out.theta_over_T2_stiffness = bang_bang_theta_over_T2(out.torque, j);
  out.speed_ratio = out.theta_over_T2_stiffness / out.theta_over_T2_strength;
  out.angle_strength = problem.angle;
  out.angle_stiffness = out.theta_over_T2_stiffness * problem.time * problem.time;
  const bool ok = out.strength.status == Status::converged && out.stiffness.status == Status::converged;
  out.status = ok ? Status::converged : (out.stiffness.status != Status::converged ? out.stiffness.status : out.strength.status);
  out.message = ok ? std::string("converged") : out.stiffness.message;
  return out;
}

/// Fig. 2-2: the sizing over every (length, payload) pair, lengths outer, payloads inner.
template <class Scalar>
std::vector<BasicSweepPoint<Scalar>> sizing_sweep(const BasicSizingProblem<Scalar>& problem,
                                                  const std::vector<Scalar>& lengths,
                                                  const std::vector<Scalar>& payload_masses,
                                                  const BasicSizingOptions<Scalar>& options = {}) {
  std::vector<BasicSweepPoint<Scalar>> out;
  out.reserve(lengths.size() * payload_masses.size());
  for (Scalar L : lengths)
    for (Scalar m : payload_masses) {
      BasicSizingProblem<Scalar> p = problem;
      p.arm.length = L;
      p.arm.payload_mass = m;
      out.push_back({p.arm.link_material.name, L, m, size_arm(p, options)});
    }
  return out;
}

}  // namespace flexarm
