// SPDX-License-Identifier: MIT
/// \file
/// \brief What a design's closed loop does: the mode shapes of its checked modes and the step
/// summary of a reference step (issue 14, item 3), computed on request, not inside design().
///
/// Mode shapes. The checked modes are the design's `higher_modes()` (the lowest
/// checked_root_count closed-loop eigenvalues in root order, the placed targets among them: what
/// the verdict reports); one shape per conjugate pair (the member with Im >= 0) and per real root. Each is the
/// null vector of the closed loop's block system (any output feedback included), normalised as
/// ModeShape: the largest |w| at the element ends is 1, real and positive there.
///
/// Step summary. The feedback is u = -K (y - r) over the plant's sensors, K the design's total
/// gains: DesignResult::gains plus the joint gains the plant had before the design, on the first
/// angle / rate sensor of each actuated joint (so K holds the closed loop's total kp on the
/// joint angle and kv on its rate in the paper's case). A reference step is a unit step of the
/// reference r_i of one displacement-type sensor i (a joint angle, deflection, slope, moment or
/// shear) with the references of the rate sensors held at 0: u = -K y + K e_i, a step of height
/// K(:, i) of every actuator. (The rate reference is not the derivative of the step: that would be
/// an impulse kv delta(t) of torque, an unbounded peak; `simulate`'s joint_command holds it.)
/// There is one step per displacement-type sensor that the feedback uses (K(:, i) != 0). Outputs:
///  - the commanded sensor i itself: final value, peak, overshoot, rise time, settling time;
///  - the tip deflection (w at the right end of the chain's last beam) and the root bending
///    moment (M at the left end of its first beam: the clamp's strain gauge): peaks, finals;
///  - each actuator's whole output u_a = -K (y - r): a joint's motor torque from the joint's
///    moment balance, tau = k theta + c theta' - M at the joint (elements/rotary_joint.hpp; exact
///    whatever the feedback, and without the joint rate, whose step response jumps at t = 0+ and
///    whose error estimate is therefore pessimistic), a point force as K e_i - F y from the
///    outputs (F the bordered static gains: none folds into a point force).
/// At t = 0+ the torque of the collocated PD is not kp: Euler-Bernoulli links take no moment at
/// the first instant (their moment per unit joint rate falls like s^{-1/2}), so the joint starts turning
/// at theta' = kp / kv and the damping term -kv theta' cancels kp r: the torque starts at 0 and
/// peaks later.
/// Horizon and grid: T = decays / sigma, sigma the slowest decay rate -Re(lambda) of the placed
/// closed-loop roots and of the roots below the largest target's |s| (the roots that can
/// dominate, verdict condition (c); the slowest target when the verdict holds), so e^{-decays}
/// of the dominant terms is left at T; lightly damped higher modes ring on but with amplitudes
/// that only fall, their peak contribution is in the first periods. The grid is equally spaced
/// with points_per_period points per period 2 pi / |lambda| of the outermost pole used, at most
/// max_points. The response is time_response's (certified poles, exact residues, exact
/// quasi-static remainder), its error estimate reported per output.
/// Nothing is computed (available = false, with the reason) when the design failed, the closed
/// loop is not certified stable, or the feedback is a dynamic compensator (its reference enters
/// through the compensator's states, x_c' = A x_c + B (y - r), which no plant input reaches).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "flexarm/design/design_result.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/response/step_summary.hpp"
#include "flexarm/response/time_response.hpp"

namespace flexarm {

template <class Scalar>
struct DesignSummaryOptions {
  int points_per_beam = 21;  ///< mode shape samples along each beam, ends included
  int poles = 20;            ///< N of the pole expansion (PoleExpansionOptions::count)
  int remainder_order = 2;   ///< q of the quasi-static remainder
  Scalar decays = 10;        ///< horizon T = decays / sigma
  int points_per_period = 8; ///< of the outermost pole used
  int max_points = 20001;    ///< cap on the time grid
  /// rise levels and settling band (the summary starts from rest: `initial` is set to 0)
  StepSummaryOptions<Scalar> step{};
};

/// One output's step summary with the response's own error estimate (an estimate, not a bound;
/// time_response) of the output at any time.
template <class Scalar>
struct OutputSummary {
  std::string name;  ///< "commanded", "tip_deflection", "root_moment", "actuator <k>"
  StepSummary<Scalar> summary;
  Scalar error_estimate = 0;
};

/// The closed loop's response to a unit step of one sensor's reference.
template <class Scalar>
struct ReferenceStep {
  std::size_t sensor = 0;      ///< index of the stepped reference's sensor in the plant
  std::vector<Scalar> inputs;  ///< K(:, sensor): the step of each actuator (actuator units)
  OutputSummary<Scalar> commanded, tip_deflection, root_moment;
  std::vector<OutputSummary<Scalar>> actuators;  ///< u_a, one per actuator, in the plant's order
};

template <class Scalar>
struct StepResponseSummary {
  bool available = false;
  std::string reason;       ///< why not, when !available
  Scalar decay_rate = 0;    ///< sigma of the horizon's rule (1/time)
  Scalar horizon = 0;       ///< T (time)
  int points = 0;           ///< times in [0, T]
  std::size_t tip_element = 0, root_element = 0;  ///< the last and the first beam
  int poles_used = 0;
  bool certified = false;   ///< the expansion's poles are certified
  Status status = Status::failed;
  std::string message;      ///< the expansion's
  std::vector<ReferenceStep<Scalar>> steps;
};

template <class Scalar>
struct DesignSummary {
  /// One per checked mode with Im >= 0 (DesignResult::higher_modes(), the verdict's modes), in that order.
  std::vector<ModeShape<Scalar>> mode_shapes;
  StepResponseSummary<Scalar> step;
};

namespace detail {

/// The closed-loop mode shape at lambda: the null vector of the plant's block system (with its
/// bordered feedback), sampled and normalised as mode_shape.
template <class Scalar>
ModeShape<Scalar> closed_loop_mode_shape(const BasicPlant<Scalar>& plant, const Complex<Scalar>& lambda, int points_per_beam) {
  const auto sys = block_system(plant, lambda, /*with_loads=*/false);
  Scalar residual = 0;
  auto x = null_vector<Scalar>(sys, residual);
  normalize_mode(sys, x);
  return sample_mode(plant.chain(), sys, x, lambda, points_per_beam, residual);
}

/// K of u = -K (y - r) on the design's sensors (see the file comment): DesignResult::gains plus,
/// on the first joint angle (rate) sensor of each torque actuator's own joint, the joint gains
/// the plant had before the design (the closed loop's joint gains less what the design folded in).
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> total_gains(const BasicPlant<Scalar>& closed,
                                                                  const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& added) {
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> k = added;
  for (int a = 0; a < closed.inputs(); ++a) {
    const auto& act = closed.actuators()[static_cast<std::size_t>(a)];
    if (act.kind != ActuatorKind::joint_torque) continue;
    const auto& joint = closed.chain().joint(act.element);
    Scalar own[2] = {joint.position_gain, joint.velocity_gain};  // angle, rate
    int first[2] = {-1, -1};
    for (int i = 0; i < closed.outputs(); ++i) {
      const auto& sen = closed.sensors()[static_cast<std::size_t>(i)];
      if (sen.element != act.element || !is_joint_sensor(sen.kind)) continue;
      const int r = sen.kind == SensorKind::joint_rate ? 1 : 0;
      own[r] -= added(a, i);
      if (first[r] < 0) first[r] = i;
    }
    for (int r = 0; r < 2; ++r)
      if (first[r] >= 0) k(a, first[r]) += own[r];
  }
  return k;
}

}  // namespace detail

/// \brief The closed-loop mode shapes of a design's checked modes and the step summary of its
/// reference steps (see the file comment for the conventions).
/// \param result what design() returned (its closed_loop_plant, gains, targets and verdict)
/// \param options samples, the expansion, the horizon's rule and the summary's levels
/// \return the shapes and the summary; a summary that cannot be trusted is not computed
///   (StepResponseSummary::available, reason)
/// \throws invalid_argument naming the option ("points_per_beam", "poles", "decays",
///   "points_per_period", "max_points") or "result" when the gains do not fit the plant
template <class Scalar>
DesignSummary<Scalar> summarize_design(const DesignResult<Scalar>& result, const DesignSummaryOptions<Scalar>& options = {}) {
  using std::abs;
  using std::ceil;
  using C = Complex<Scalar>;
  FLEXARM_CHECK(options.points_per_beam >= 2, "points_per_beam", "must be at least 2");
  FLEXARM_CHECK(options.poles >= 1, "poles", "must be at least 1");
  FLEXARM_CHECK(options.decays > Scalar(0) && detail::is_finite(options.decays), "decays", "must be finite and positive");
  FLEXARM_CHECK(options.points_per_period >= 2, "points_per_period", "must be at least 2");
  FLEXARM_CHECK(options.max_points >= 3, "max_points", "must be at least 3");
  DesignSummary<Scalar> out;
  if (result.closed_loop_plant) {
    for (const auto& m : result.higher_modes())
      if (m.eigenvalue.imag() >= Scalar(0))
        out.mode_shapes.push_back(detail::closed_loop_mode_shape(*result.closed_loop_plant, m.eigenvalue, options.points_per_beam));
  }

  auto& s = out.step;
  const auto unavailable = [&](const std::string& why) {
    s.available = false;
    s.reason = why;
    return out;
  };
  if (result.status == Status::failed || !result.closed_loop_plant)
    return unavailable("the design failed: " + result.message);
  if (!result.verdict.certified || !result.verdict.stable)
    return unavailable(std::string("the closed loop is not ") +
                                                      (result.verdict.certified ? "stable" : "certified stable") +
                                                      " (verdict): a step response would not settle");
  const BasicPlant<Scalar>& closed = *result.closed_loop_plant;
  if (closed.compensator())
    return unavailable("the feedback is a dynamic compensator: its reference enters through the "
                                                  "compensator's states (x_c' = A x_c + B (y - r)), which no plant input reaches");
  FLEXARM_CHECK(result.gains.rows() == closed.inputs() && result.gains.cols() == closed.outputs(), "result",
                "the design's gains are " << result.gains.rows() << " x " << result.gains.cols() << ", the plant has "
                                          << closed.inputs() << " actuators and " << closed.outputs() << " sensors");
  const auto& chain = closed.chain();
  bool found = false;
  for (std::size_t e = 0; e < chain.size(); ++e)
    if (std::holds_alternative<BasicBeam<Scalar>>(chain.element(e))) {
      if (!found) s.root_element = e;
      s.tip_element = e;
      found = true;
    }
  if (!found) return unavailable("the chain has no beam (no tip deflection or root moment)");

  // the horizon: the slowest of the placed roots and the roots below the largest target's |s|
  Scalar highest = 0;
  for (const auto& t : result.targets) highest = std::max(highest, abs(t));
  s.decay_rate = std::numeric_limits<Scalar>::infinity();
  for (const auto& m : result.verdict.modes)
    if (m.placed || m.natural_frequency < highest) s.decay_rate = std::min(s.decay_rate, -m.eigenvalue.real());
  if (!(s.decay_rate > Scalar(0) && detail::is_finite(s.decay_rate)))
    return unavailable("no decaying dominant root to set the horizon");
  s.horizon = options.decays / s.decay_rate;

  // the outputs: the plant's sensors, then the tip, the root and what each actuator's output is
  // read from: u_a = sum_o weight(a, o) y_o (+ v_a for a point force)
  std::vector<BasicSensor<Scalar>> sensors = closed.sensors();
  const int p = closed.outputs(), m = closed.inputs();
  const int tip = static_cast<int>(sensors.size());
  sensors.push_back({SensorKind::deflection, s.tip_element, element_length(chain.element(s.tip_element)), "tip deflection"});
  const int root = static_cast<int>(sensors.size());
  sensors.push_back({SensorKind::moment, s.root_element, Scalar(0), "root moment"});
  std::vector<std::vector<std::pair<int, Scalar>>> torque_terms(static_cast<std::size_t>(m));
  for (int a = 0; a < m; ++a) {
    const auto& act = closed.actuators()[static_cast<std::size_t>(a)];
    if (act.kind != ActuatorKind::joint_torque) continue;
    // the joint's moment balance (elements/rotary_joint.hpp): (k + c s) theta = M + tau, tau the
    // whole motor torque (input and feedback), so tau = k theta + c theta' - M: exact for any feedback
    const auto& joint = chain.joint(act.element);
    auto& terms = torque_terms[static_cast<std::size_t>(a)];
    terms.push_back({static_cast<int>(sensors.size()), joint.stiffness});
    sensors.push_back({SensorKind::joint_angle, act.element, Scalar(0), ""});
    if (joint.damping != Scalar(0)) {
      terms.push_back({static_cast<int>(sensors.size()), joint.damping});
      sensors.push_back({SensorKind::joint_rate, act.element, Scalar(0), ""});
    }
    terms.push_back({static_cast<int>(sensors.size()), Scalar(-1)});
    sensors.push_back({SensorKind::moment, act.element, Scalar(0), ""});
  }
  BasicPlant<Scalar> extended(chain, sensors, closed.actuators());
  using Gains = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Gains bordered = Gains::Zero(m, extended.outputs());  // the gains that do not fold into a joint
  if (closed.output_feedback().size() > 0) {
    bordered.leftCols(p) = closed.output_feedback();
    extended = extended.with_output_feedback(bordered);
  }

  PoleExpansionOptions<Scalar> eo;
  eo.count = options.poles;
  eo.remainder_order = options.remainder_order;
  const PoleExpansion<Scalar> expansion = pole_expansion(extended, eo);
  s.poles_used = expansion.poles_used;
  s.certified = expansion.certified;
  s.status = expansion.status;
  s.message = expansion.message;
  if (expansion.status == Status::failed || expansion.terms.empty())
    return unavailable("the pole expansion failed: " + expansion.message);
  if (!expansion.certified)
    return unavailable("the pole expansion is not certified: " + expansion.message);
  for (const auto& term : expansion.terms)
    if (term.pole == C(0)) return unavailable("s = 0 is a closed-loop pole: no static value");

  // the grid: points_per_period per period of the outermost pole used
  const Scalar outer = abs(expansion.terms.back().pole);
  const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
  const Scalar wanted = ceil(s.horizon * outer * Scalar(options.points_per_period) / (Scalar(2) * pi)) + Scalar(1);
  s.points = static_cast<int>(std::min(wanted, Scalar(options.max_points)));
  s.points = std::max(s.points, 3);
  std::vector<Scalar> times(static_cast<std::size_t>(s.points));
  for (int k = 0; k < s.points; ++k) times[static_cast<std::size_t>(k)] = s.horizon * Scalar(k) / Scalar(s.points - 1);
  times.back() = s.horizon;

  // unit steps of each actuator, superposed per reference; G(0) for the final values
  const int q = extended.outputs();
  std::vector<TimeResponse<Scalar>> unit;
  for (int a = 0; a < m; ++a) unit.push_back(time_response(expansion, step_input<Scalar>(static_cast<std::size_t>(a)), times));
  const ComplexMatrix<Scalar> g0 = static_gain(expansion);
  const Gains k = detail::total_gains(closed, result.gains);

  StepSummaryOptions<Scalar> so = options.step;
  so.initial = Scalar(0);  // from rest
  const auto summarise = [&](const std::string& name, const std::vector<Scalar>& y, Scalar final_value, Scalar error) {
    OutputSummary<Scalar> o;
    o.name = name;
    o.summary = step_summary(times, y, final_value, so);
    o.error_estimate = error;
    return o;
  };
  for (int i = 0; i < p; ++i) {
    if (is_rate_sensor(closed.sensors()[static_cast<std::size_t>(i)].kind) || k.col(i).isZero(Scalar(0))) continue;
    ReferenceStep<Scalar> step;
    step.sensor = static_cast<std::size_t>(i);
    for (int a = 0; a < m; ++a) step.inputs.push_back(k(a, i));
    // y(t), its final value and error estimate for every output of the extended plant
    Gains y = Gains::Zero(q, s.points);
    std::vector<Scalar> final_value(static_cast<std::size_t>(q), Scalar(0)), error(static_cast<std::size_t>(q), Scalar(0));
    for (int a = 0; a < m; ++a) {
      const Scalar v = k(a, i);
      if (v == Scalar(0)) continue;
      y += v * unit[static_cast<std::size_t>(a)].outputs;
      for (int o = 0; o < q; ++o) {
        final_value[static_cast<std::size_t>(o)] += v * g0(o, a).real();
        error[static_cast<std::size_t>(o)] += abs(v) * unit[static_cast<std::size_t>(a)].error_estimate(o);
      }
    }
    const auto row = [&](int o) {
      std::vector<Scalar> r(static_cast<std::size_t>(s.points));
      for (int t = 0; t < s.points; ++t) r[static_cast<std::size_t>(t)] = y(o, t);
      return r;
    };
    step.commanded = summarise("commanded", row(i), final_value[static_cast<std::size_t>(i)], error[static_cast<std::size_t>(i)]);
    step.tip_deflection = summarise("tip_deflection", row(tip), final_value[static_cast<std::size_t>(tip)], error[static_cast<std::size_t>(tip)]);
    step.root_moment = summarise("root_moment", row(root), final_value[static_cast<std::size_t>(root)], error[static_cast<std::size_t>(root)]);
    // u_a: a joint's motor torque from its moment balance; a point force is v_a - sum_j F(a, j) y_j
    // (no gain folds into a point force: F, the bordered gains, is all its feedback)
    for (int a = 0; a < m; ++a) {
      auto terms = torque_terms[static_cast<std::size_t>(a)];
      const bool force = closed.actuators()[static_cast<std::size_t>(a)].kind == ActuatorKind::point_force;
      if (force)
        for (int j = 0; j < p; ++j)
          if (bordered(a, j) != Scalar(0)) terms.push_back({j, -bordered(a, j)});
      const Scalar constant = force ? k(a, i) : Scalar(0);
      std::vector<Scalar> u(static_cast<std::size_t>(s.points), constant);
      Scalar uf = constant, ue = 0;
      for (const auto& [o, weight] : terms) {
        for (int t = 0; t < s.points; ++t) u[static_cast<std::size_t>(t)] += weight * y(o, t);
        uf += weight * final_value[static_cast<std::size_t>(o)];
        ue += abs(weight) * error[static_cast<std::size_t>(o)];
      }
      step.actuators.push_back(summarise("actuator " + std::to_string(a), u, uf, ue));
    }
    s.steps.push_back(std::move(step));
  }
  if (s.steps.empty()) return unavailable("the feedback uses no displacement sensor: no reference to step");
  s.available = true;
  return out;
}

}  // namespace flexarm
