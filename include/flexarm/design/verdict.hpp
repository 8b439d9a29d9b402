// SPDX-License-Identifier: MIT
/// \file
/// \brief The verdict on a closed loop against its targets: met, stable, dominant, certified.
///
/// A design is reported as meeting its specification only when all of these hold on the
/// certified closed-loop root list (the roots in the disc |s| < R that the argument principle
/// counted):
///  (a) every target is met, within `tolerance` relative to |target|, by a distinct root;
///  (b) no root has Re s >= -stability_margin |s| (asymptotic stability, with a margin above the
///      roots' accuracy);
///  (c) no other root below the targets' largest natural frequency decays slower than the
///      slowest target: such a root, not the placed ones, would dominate the response (sec. 4.3.3,
///      "a pair other than the dominant pair"). A faster root there is fine.
/// Lightly damped roots above the targets are warnings, not failures (sec. 4.3.3).
#pragma once

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

/// One closed-loop root as the verdict sees it.
template <class Scalar>
struct ModeCheck {
  Complex<Scalar> eigenvalue;
  Scalar natural_frequency = 0;   ///< |s|
  /// -Re(s) / |s|; nothing for a root at s = 0 (a rigid-body mode), which has no damping ratio
  std::optional<Scalar> damping_ratio;
  bool placed = false;            ///< meets a target within the tolerance (relative to |target|)
  bool unstable = false;          ///< Re s >= -stability_margin |s|: fails (b)
  bool dominates_targets = false; ///< not placed, below the targets, slower than they are: fails (c)
  bool lightly_damped = false;    ///< stable, not placed, damping ratio below light_damping (a warning)
};

/// What the verdict needs from the specification.
template <class Scalar>
struct VerdictOptions {
  Scalar tolerance = Scalar(1e-6);          ///< |root - target| / |target| for (a)
  Scalar stability_margin = Scalar(1e-9);   ///< (b): Re s < -margin |s| is required
  Scalar light_damping = Scalar(0.02);      ///< damping ratio below which a root is flagged
};

template <class Scalar>
struct DesignVerdict {
  bool specification_met = false;  ///< certified && targets_met && stable && targets_dominant
  bool certified = false;          ///< the closed-loop root list is certified
  bool targets_met = false;        ///< (a)
  bool stable = false;             ///< (b), over the certified roots
  bool targets_dominant = false;   ///< (c)
  int found = 0;                   ///< roots found in the certificate's disc (RootSet::found_in_disc)
  std::optional<int> counted;      ///< roots counted there (RootSet::counted_in_disc; nothing: unresolved)
  std::vector<ModeCheck<Scalar>> modes;  ///< every root of the list, classified
  std::vector<std::string> failures;     ///< one line per failed condition, naming the root
  std::vector<std::string> warnings;     ///< lightly damped roots, one per pair
};

namespace detail {
template <class Scalar>
std::string pole_text(const Complex<Scalar>& z) {
  char buffer[80];
  std::snprintf(buffer, sizeof buffer, "%.6g%+.6gj", static_cast<double>(z.real()), static_cast<double>(z.imag()));
  return buffer;
}
template <class Scalar>
std::string number_text(Scalar x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.6g", static_cast<double>(x));
  return buffer;
}
}  // namespace detail

/// \brief Judges a closed-loop root list against the targets (conditions (a)-(c) above).
/// \param roots the closed-loop eigenvalues (find_eigenvalues), with their certificate
/// \param targets the requested poles, conjugates included (complete_conjugates)
/// \param options tolerance, stability margin, light damping
template <class Scalar>
DesignVerdict<Scalar> judge_closed_loop(const RootSet<Scalar>& roots, const std::vector<Complex<Scalar>>& targets,
                                        const VerdictOptions<Scalar>& options) {
  using std::abs;
  DesignVerdict<Scalar> v;
  v.certified = roots.certified;
  v.found = roots.found_in_disc;
  v.counted = roots.counted_in_disc;
  Scalar slowest_decay = std::numeric_limits<Scalar>::infinity(), highest = 0;
  for (const auto& t : targets) {
    slowest_decay = std::min(slowest_decay, -t.real());
    highest = std::max(highest, abs(t));
  }
  for (const auto& r : roots.roots) {
    ModeCheck<Scalar> m;
    m.eigenvalue = r.value;
    m.natural_frequency = abs(r.value);
    if (m.natural_frequency > Scalar(0)) m.damping_ratio = -r.value.real() / m.natural_frequency;
    m.unstable = !(r.value.real() < -options.stability_margin * m.natural_frequency);
    v.modes.push_back(m);
  }
  // (a): each target takes the nearest root not yet taken, if within the tolerance
  std::vector<bool> taken(v.modes.size(), false);
  v.targets_met = true;
  for (const auto& t : targets) {
    std::size_t best = v.modes.size();
    for (std::size_t k = 0; k < v.modes.size(); ++k)
      if (!taken[k] && (best == v.modes.size() || abs(v.modes[k].eigenvalue - t) < abs(v.modes[best].eigenvalue - t))) best = k;
    if (best < v.modes.size() && abs(v.modes[best].eigenvalue - t) <= options.tolerance * abs(t)) {
      taken[best] = true;
      v.modes[best].placed = true;
    } else {
      v.targets_met = false;
      v.failures.push_back("target " + detail::pole_text(t) + " is not met" +
                           (best < v.modes.size() ? " (nearest closed-loop root " + detail::pole_text(v.modes[best].eigenvalue) +
                                                        ", relative distance " +
                                                        detail::number_text(abs(v.modes[best].eigenvalue - t) / abs(t)) + ")"
                                                  : " (no closed-loop root found)"));
    }
  }
  v.stable = true;
  v.targets_dominant = true;
  for (auto& m : v.modes) {
    const bool upper = m.eigenvalue.imag() >= Scalar(0);  // one line per conjugate pair
    if (m.unstable) {
      v.stable = false;
      if (upper) v.failures.push_back("closed-loop root " + detail::pole_text(m.eigenvalue) + " is not stable (Re s >= -" +
                                      detail::number_text(options.stability_margin) + " |s|)");
      continue;
    }
    if (m.placed) continue;
    // (c): below the targets (to the tolerance) and decaying slower than the slowest of them
    if (m.natural_frequency < highest * (Scalar(1) + options.tolerance) &&
        -m.eigenvalue.real() < slowest_decay * (Scalar(1) - options.tolerance)) {
      m.dominates_targets = true;
      v.targets_dominant = false;
      if (upper)
        v.failures.push_back("closed-loop root " + detail::pole_text(m.eigenvalue) + " lies below the targets and decays slower (" +
                             detail::number_text(-m.eigenvalue.real()) + " < " +
                             detail::number_text(slowest_decay) + "): it, not the targets, dominates (sec. 4.3.3)");
    }
    // A root at s = 0 has no damping ratio and never reaches this test: Re s = 0 is not below
    // -stability_margin |s| = 0, so it failed (b) as not strictly stable above (`continue`).
    if (m.damping_ratio && *m.damping_ratio < options.light_damping) {
      m.lightly_damped = true;
      if (upper && !m.dominates_targets)
        v.warnings.push_back("closed-loop mode at " + detail::number_text(m.natural_frequency) +
                             " rad/s is lightly damped (damping ratio " + detail::number_text(*m.damping_ratio) + ")");
    }
  }
  if (!v.certified)
    v.failures.push_back("the closed-loop root list is not certified: " + roots.message);
  v.specification_met = v.certified && v.targets_met && v.stable && v.targets_dominant;
  return v;
}

}  // namespace flexarm
