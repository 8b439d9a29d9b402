// SPDX-License-Identifier: MIT
/// \file
/// \brief Robustness of a design: the closed loop with fixed gains over ranges of the payload and
/// of the chain's parameters, the worst damping, the smallest decay rate and where the verdict
/// (design/verdict.hpp) changes.
///
/// A scan moves one or more numbers of the chain together along a line, value = low + u (high -
/// low) for u in [0, 1] on a grid of `points` (the payload scan moves a mass element's mass and
/// rotary inertia together; a tolerance scan moves one parameter). At each point the closed loop
/// is found (find_eigenvalues, certified) and judged against the targets; between two grid points
/// whose verdicts differ the change is located by bisection on u.
///
/// The verdict's condition (a) uses RobustnessSpec::target_tolerance, not the design's tolerance:
/// fixed gains meet the targets exactly only at the design point, so "the design meets its
/// targets" over a range means "within a stated relative distance" (e.g. 5 %).
#pragma once

#include <optional>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "flexarm/design/design_loop.hpp"
#include "flexarm/design/verdict.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

/// One number of one element of the chain, by element index and field name as in the spec schema
/// (beam: length, EI, mu; joint: stiffness, damping, position_gain, velocity_gain; mass: mass,
/// inertia; spring: stiffness, damping; link: length; rigid_body: mass, inertia, length,
/// center_offset), moved from `low` to `high` along a scan.
template <class Scalar>
struct ParameterRange {
  std::size_t element = 0;
  std::string field;
  Scalar low = 0, high = 0;
  /// "/chain/<element>/<field>": the parameter's JSON pointer in the spec.
  std::string pointer() const { return "/chain/" + std::to_string(element) + "/" + field; }
};

/// Parameters moved together along one line, at `points` evenly spaced values of u in [0, 1].
template <class Scalar>
struct RobustnessScanSpec {
  std::string name;                                 ///< "payload", or the parameter's pointer
  std::vector<ParameterRange<Scalar>> parameters;   ///< value = low + u (high - low)
  int points = 11;                                  ///< grid points, at least 2
};

template <class Scalar>
struct BasicRobustnessSpec {
  std::vector<RobustnessScanSpec<Scalar>> scans;
  /// Condition (a) of the verdict over the ranges: every target met within this relative
  /// distance |root - target| / |target| (the design's own tolerance is met only at the design point).
  Scalar target_tolerance = Scalar(0.05);
  /// Halvings of the grid interval around a change of the verdict (2^-30 of an interval by default).
  int bisections = 30;
};

using RobustnessSpec = BasicRobustnessSpec<double>;

/// The closed loop at one point: its certified roots, their verdict and summary numbers.
template <class Scalar>
struct ClosedLoopCheck {
  RootSet<Scalar> roots;
  DesignVerdict<Scalar> verdict;
  /// For each target (conjugates included) the nearest root not yet taken (the dominant poles).
  std::vector<Complex<Scalar>> dominant;
  /// min over the roots found of -Re s / |s| (dimensionless), over those that have one
  /// (ModeCheck::damping_ratio: a root at s = 0 has none; it is not stable by the verdict and
  /// shows in smallest_decay_rate as 0); NaN when no root has one.
  Scalar worst_damping_ratio = std::numeric_limits<Scalar>::quiet_NaN();
  /// min over the roots found of -Re s (1/time): the distance of the slowest root from the
  /// imaginary axis, negative when a root is unstable (NaN when no root was found).
  Scalar smallest_decay_rate = std::numeric_limits<Scalar>::quiet_NaN();
};

/// One point of a scan.
template <class Scalar>
struct RobustnessPoint {
  Scalar u = 0;                ///< position on the scan's line, in [0, 1]
  std::vector<Scalar> values;  ///< of the scan's parameters, in their order
  ClosedLoopCheck<Scalar> check;
};

/// A change of the verdict (specification_met) between two grid points, located by bisection.
template <class Scalar>
struct VerdictChange {
  Scalar u = 0;                ///< the bisected position (midpoint of the final bracket)
  Scalar u_met = 0, u_not_met = 0;  ///< the final bracket: the specification is met at u_met, not at u_not_met
  std::vector<Scalar> values;  ///< the parameters at u
  bool met_below = false;      ///< met on the side of smaller u
  std::vector<std::string> failures;  ///< the verdict's failures at u_not_met (why it changes)
};

template <class Scalar>
struct RobustnessScan {
  std::string name;
  std::vector<ParameterRange<Scalar>> parameters;
  std::vector<RobustnessPoint<Scalar>> points;
  std::vector<VerdictChange<Scalar>> changes;
  bool all_met = false;  ///< the specification is met at every grid point
  Scalar worst_damping_ratio = std::numeric_limits<Scalar>::quiet_NaN();  ///< over the grid points
  Scalar smallest_decay_rate = std::numeric_limits<Scalar>::quiet_NaN();  ///< over the grid points
};

template <class Scalar>
struct RobustnessResult {
  std::size_t joint = 0;
  Scalar position_gain = 0, velocity_gain = 0;  ///< the fixed gains
  std::vector<Complex<Scalar>> targets;         ///< conjugates included
  VerdictOptions<Scalar> verdict_options;       ///< tolerance = target_tolerance
  ClosedLoopCheck<Scalar> nominal;              ///< the chain as given (the design point)
  std::vector<RobustnessScan<Scalar>> scans;
  bool all_met = false;                         ///< met at the nominal point and every grid point
  /// Over the nominal point and every grid point, with where it occurs (scan index, point index;
  /// nothing for the nominal point).
  Scalar worst_damping_ratio = std::numeric_limits<Scalar>::quiet_NaN();
  std::optional<int> worst_damping_scan, worst_damping_point;
  Scalar smallest_decay_rate = std::numeric_limits<Scalar>::quiet_NaN();
  std::optional<int> smallest_decay_scan, smallest_decay_point;
};

namespace detail {

/// The address of a named number of an element (nullptr when the element has no such field).
template <class Scalar>
Scalar* parameter_slot(BasicElement<Scalar>& e, const std::string& f) {
  return std::visit(
      [&f](auto& x) -> Scalar* {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, BasicBeam<Scalar>>) {
          if (f == "length") return &x.length;
          if (f == "EI") return &x.EI;
          if (f == "mu") return &x.mu;
          if (f == "damping_time") return &x.damping_time;
        } else if constexpr (std::is_same_v<T, BasicRotaryJoint<Scalar>>) {
          if (f == "stiffness") return &x.stiffness;
          if (f == "damping") return &x.damping;
          if (f == "position_gain") return &x.position_gain;
          if (f == "velocity_gain") return &x.velocity_gain;
        } else if constexpr (std::is_same_v<T, BasicPointMass<Scalar>>) {
          if (f == "mass") return &x.mass;
          if (f == "inertia") return &x.inertia;
        } else if constexpr (std::is_same_v<T, BasicTranslationalSpring<Scalar>>) {
          if (f == "stiffness") return &x.stiffness;
          if (f == "damping") return &x.damping;
        } else if constexpr (std::is_same_v<T, BasicRigidLink<Scalar>>) {
          if (f == "length") return &x.length;
        } else if constexpr (std::is_same_v<T, BasicRigidBody<Scalar>>) {
          if (f == "mass") return &x.mass;
          if (f == "inertia") return &x.inertia;
          if (f == "length") return &x.length;
          if (f == "center_offset") return &x.center_offset;
        }
        return nullptr;
      },
      e);
}

template <class Scalar>
Scalar lerp(Scalar low, Scalar high, Scalar u) {
  return u == Scalar(1) ? high : low + u * (high - low);  // exact at both ends
}

template <class Scalar>
Scalar nan_min(Scalar a, Scalar b) {
  using std::isnan;
  return isnan(a) ? b : (isnan(b) ? a : std::min(a, b));
}

}  // namespace detail

/// The value of a named number of element `element` (see ParameterRange for the names).
/// \throws invalid_argument naming `field` ("/chain/3/EI" by default) for a missing element or a
///   field the element does not have
template <class Scalar>
Scalar element_parameter(const BasicChain<Scalar>& chain, std::size_t element, const std::string& name) {
  const std::string where = "/chain/" + std::to_string(element) + "/" + name;
  FLEXARM_CHECK(element < chain.size(), where, "element " << element << " does not exist (the chain has " << chain.size() << ")");
  BasicElement<Scalar> e = chain.element(element);
  const Scalar* slot = detail::parameter_slot(e, name);
  FLEXARM_CHECK(slot != nullptr, where, "a " << element_type_name(e) << " has no number \"" << name << "\"");
  return *slot;
}

/// A copy of `chain` with one named number of one element replaced; the new chain is validated
/// (a negative mass is refused naming its pointer, "/chain/3/mass: must be non-negative").
template <class Scalar>
BasicChain<Scalar> with_element_parameter(const BasicChain<Scalar>& chain, std::size_t element, const std::string& name,
                                          Scalar value) {
  (void)element_parameter(chain, element, name);  // checks the element and the field
  std::vector<BasicElement<Scalar>> elements = chain.elements();
  *detail::parameter_slot(elements[element], name) = value;
  return BasicChain<Scalar>(std::move(elements), chain.left(), chain.right(), "/chain");
}

/// The closed loop of `chain` (its gains as they are): certified roots, verdict, summary.
/// \param targets the requested poles, conjugates included
/// \param search the root search (count: how many roots the verdict sees)
template <class Scalar>
ClosedLoopCheck<Scalar> check_closed_loop(const BasicChain<Scalar>& chain, const std::vector<Complex<Scalar>>& targets,
                                          const VerdictOptions<Scalar>& options, const RootSearchOptions<Scalar>& search) {
  ClosedLoopCheck<Scalar> out;
  out.roots = find_eigenvalues(chain, search);
  out.verdict = judge_closed_loop(out.roots, targets, options);
  out.dominant = detail::track(out.roots.roots, targets);
  for (const auto& m : out.verdict.modes) {  // one per root, in the roots' order
    if (m.damping_ratio) out.worst_damping_ratio = detail::nan_min(out.worst_damping_ratio, *m.damping_ratio);
    out.smallest_decay_rate = detail::nan_min(out.smallest_decay_rate, -m.eigenvalue.real());
  }
  return out;
}

/// The chain of a scan at position u.
template <class Scalar>
BasicChain<Scalar> scan_chain(const BasicChain<Scalar>& chain, const RobustnessScanSpec<Scalar>& scan, Scalar u) {
  BasicChain<Scalar> c = chain;
  for (const auto& p : scan.parameters) c = with_element_parameter(c, p.element, p.field, detail::lerp(p.low, p.high, u));
  return c;
}

/// Checks a robustness spec against the chain: scans with at least one parameter, each naming
/// an existing number, at least 2 points, target_tolerance positive, bisections in [0, 60].
template <class Scalar>
void validate(const BasicRobustnessSpec<Scalar>& spec, const BasicChain<Scalar>& chain) {
  FLEXARM_CHECK(spec.target_tolerance > Scalar(0) && detail::is_finite(spec.target_tolerance), "/robustness/target_tolerance",
                "must be a positive number");
  FLEXARM_CHECK(spec.bisections >= 0 && spec.bisections <= 60, "/robustness/bisections", "must be in [0, 60]");
  for (std::size_t k = 0; k < spec.scans.size(); ++k) {
    const auto& s = spec.scans[k];
    const std::string where = "/robustness/scans/" + std::to_string(k);
    FLEXARM_CHECK(!s.parameters.empty(), where, "a scan needs at least one parameter");
    FLEXARM_CHECK(s.points >= 2, where + "/points", "must be at least 2");
    for (const auto& p : s.parameters) {
      (void)element_parameter(chain, p.element, p.field);
      FLEXARM_CHECK(detail::is_finite(p.low) && detail::is_finite(p.high), p.pointer(), "the range must be finite");
      // both ends must give a valid chain (a negative mass is refused here, naming its pointer)
      (void)with_element_parameter(chain, p.element, p.field, p.low);
      (void)with_element_parameter(chain, p.element, p.field, p.high);
    }
  }
}

/// \brief The robustness of fixed gains: the closed loop over every scan of `spec`.
/// \param closed_loop the chain with the designed gains (DesignResult::closed_loop): the nominal point
/// \param joint the controlled joint (reported; its gains are those of `closed_loop`)
/// \param targets conjugates included (DesignResult::targets)
/// \param verdict stability margin and light damping; its tolerance is replaced by spec.target_tolerance
/// \param search the root search at every point
template <class Scalar>
RobustnessResult<Scalar> robustness(const BasicChain<Scalar>& closed_loop, std::size_t joint,
                                    const std::vector<Complex<Scalar>>& targets, const BasicRobustnessSpec<Scalar>& spec,
                                    VerdictOptions<Scalar> verdict, const RootSearchOptions<Scalar>& search) {
  validate(spec, closed_loop);
  RobustnessResult<Scalar> out;
  out.joint = joint;
  const auto& j = closed_loop.joint(joint);
  out.position_gain = j.position_gain;
  out.velocity_gain = j.velocity_gain;
  out.targets = targets;
  verdict.tolerance = spec.target_tolerance;
  out.verdict_options = verdict;
  // each point's search starts from a neighbour's roots (the previous grid point, or the
  // bracket's end a bisection step moves from): certified all the same, in fewer evaluations
  const auto check = [&](const BasicChain<Scalar>& c, const RootSet<Scalar>* neighbour = nullptr) {
    RootSearchOptions<Scalar> seeded = search;
    if (neighbour)
      for (const auto& r : neighbour->roots) seeded.seeds.push_back(r.value);
    return check_closed_loop(c, targets, verdict, seeded);
  };
  out.nominal = check(closed_loop);
  out.all_met = out.nominal.verdict.specification_met;
  out.worst_damping_ratio = out.nominal.worst_damping_ratio;
  out.smallest_decay_rate = out.nominal.smallest_decay_rate;
  for (std::size_t k = 0; k < spec.scans.size(); ++k) {
    const auto& s = spec.scans[k];
    RobustnessScan<Scalar> scan;
    scan.name = s.name;
    scan.parameters = s.parameters;
    scan.all_met = true;
    const auto values_at = [&s](Scalar u) {
      std::vector<Scalar> v;
      for (const auto& p : s.parameters) v.push_back(detail::lerp(p.low, p.high, u));
      return v;
    };
    for (int i = 0; i < s.points; ++i) {
      RobustnessPoint<Scalar> point;
      point.u = i + 1 == s.points ? Scalar(1) : Scalar(i) / Scalar(s.points - 1);
      point.values = values_at(point.u);
      point.check = check(scan_chain(closed_loop, s, point.u), scan.points.empty() ? nullptr : &scan.points.back().check.roots);
      scan.all_met = scan.all_met && point.check.verdict.specification_met;
      const auto index = static_cast<int>(scan.points.size());
      using std::isnan;
      const Scalar zeta = point.check.worst_damping_ratio, decay = point.check.smallest_decay_rate;
      scan.worst_damping_ratio = detail::nan_min(scan.worst_damping_ratio, zeta);
      scan.smallest_decay_rate = detail::nan_min(scan.smallest_decay_rate, decay);
      if (!isnan(zeta) && (isnan(out.worst_damping_ratio) || zeta < out.worst_damping_ratio)) {
        out.worst_damping_ratio = zeta;
        out.worst_damping_scan = static_cast<int>(k);
        out.worst_damping_point = index;
      }
      if (!isnan(decay) && (isnan(out.smallest_decay_rate) || decay < out.smallest_decay_rate)) {
        out.smallest_decay_rate = decay;
        out.smallest_decay_scan = static_cast<int>(k);
        out.smallest_decay_point = index;
      }
      scan.points.push_back(std::move(point));
    }
    // the changes of the verdict, by bisection between the grid points that bracket them
    for (std::size_t i = 0; i + 1 < scan.points.size(); ++i) {
      const bool a = scan.points[i].check.verdict.specification_met, b = scan.points[i + 1].check.verdict.specification_met;
      if (a == b) continue;
      Scalar met = a ? scan.points[i].u : scan.points[i + 1].u;
      Scalar not_met = a ? scan.points[i + 1].u : scan.points[i].u;
      DesignVerdict<Scalar> failing = a ? scan.points[i + 1].check.verdict : scan.points[i].check.verdict;
      for (int h = 0; h < spec.bisections; ++h) {
        const Scalar mid = (met + not_met) / 2;
        if (mid == met || mid == not_met) break;  // the bracket cannot shrink further
        auto c = check(scan_chain(closed_loop, s, mid), &scan.points[i].check.roots);
        if (c.verdict.specification_met) {
          met = mid;
        } else {
          not_met = mid;
          failing = std::move(c.verdict);
        }
      }
      VerdictChange<Scalar> change;
      change.u_met = met;
      change.u_not_met = not_met;
      change.u = (met + not_met) / 2;
      change.values = values_at(change.u);
      change.met_below = a;
      change.failures = failing.failures;
      scan.changes.push_back(std::move(change));
    }
    out.all_met = out.all_met && scan.all_met;
    out.scans.push_back(std::move(scan));
  }
  return out;
}

/// The robustness of a design's gains: `result.closed_loop` over the scans, with the design's
/// stability margin and light damping, and its root count (checked_root_count, as the design's
/// own verdict).
template <class Scalar>
RobustnessResult<Scalar> robustness(const DesignResult<Scalar>& result, const BasicDesignSpec<Scalar>& design,
                                    const BasicRobustnessSpec<Scalar>& spec) {
  FLEXARM_CHECK(result.closed_loop.has_value(), "design", "the design gave no closed loop: " << result.message);
  VerdictOptions<Scalar> verdict;
  verdict.stability_margin = design.stability_margin;
  verdict.light_damping = design.light_damping;
  RootSearchOptions<Scalar> search;
  search.count = checked_root_count(design);
  return robustness(*result.closed_loop, result.joint, result.targets, spec, verdict, search);
}

}  // namespace flexarm
