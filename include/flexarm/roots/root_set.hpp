// SPDX-License-Identifier: MIT
/// \file
/// \brief What an eigenvalue search returns (RootSet), its options (RootSearchOptions), which
/// certificate it takes (Certificate), and the chain's frequency scale the searches share.
///
/// Kept apart from roots/search.hpp so that roots/wittrick_williams.hpp (which search.hpp uses
/// for conservative chains) can build the same result without including the search.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/roots/muller.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// How a root set is proved complete (RootSearchOptions::certificate asks, RootSet::certificate
/// says which was taken).
enum class Certificate {
  /// Options only: the Wittrick-Williams count where it applies (find_eigenvalues of a chain
  /// that is_conservative accepts, with no flexible frequency too close to its rigid-body
  /// motions), else the argument principle. Never the value of a RootSet's field.
  automatic,
  /// The argument principle: the winding of D(s) around |s| = radius counts the roots inside
  /// (roots/argument_principle.hpp). Any chain, any characteristic function.
  argument_principle,
  /// The Wittrick-Williams count of natural frequencies below omega = radius, exact from one
  /// sweep of the dynamic stiffness (roots/wittrick_williams.hpp); conservative chains only.
  wittrick_williams,
};

inline const char* to_string(Certificate c) {
  switch (c) {
    case Certificate::automatic: return "automatic";
    case Certificate::argument_principle: return "argument_principle";
    case Certificate::wittrick_williams: return "wittrick_williams";
  }
  return "unknown";
}

template <class Scalar>
struct Root {
  Complex<Scalar> value;
  /// Residual of the characteristic function at the root (CharacteristicValue::relative: |D|
  /// over the magnitudes of its terms, the same number in any units; docs/residual.md).
  Scalar residual = 0;
  /// Iterations of the solve that found the root (its conjugate shares them): Muller's on the
  /// argument-principle path, the bracketed solve's along the axis (or the count's bisection
  /// steps) on the Wittrick-Williams path; 0 for a root at s = 0, which is counted, not
  /// iterated to.
  int iterations = 0;
};

template <class Scalar>
struct RootSet {
  std::vector<Root<Scalar>> roots;  ///< ordered by |s|, then by imaginary part (conjugates adjacent)
  Status status = Status::failed;
  /// Roots found and roots counted in |s| < radius (by `certificate`: the argument principle's
  /// winding, or twice the Wittrick-Williams count of frequencies below omega = radius, each
  /// conjugate and each zero root counted); certified when equal.
  int found_in_disc = 0;
  /// The count, or nothing when the contour could not be resolved (or no count was taken).
  std::optional<int> counted_in_disc;
  Scalar radius = 0;
  bool certified = false;  ///< found_in_disc == counted_in_disc (then status is converged)
  /// The count that certifies (or failed to certify) the set: argument_principle or
  /// wittrick_williams, never automatic.
  Certificate certificate = Certificate::argument_principle;
  /// Evaluations of the characteristic function, and on the Wittrick-Williams path the count's
  /// sweeps as well (one sweep costs about as much as one evaluation).
  int evaluations = 0;
  std::string message;
};

template <class Scalar>
struct RootSearchOptions {
  int count = 10;  ///< N: the roots of smallest magnitude; a conjugate pair cut by N is completed
  MullerOptions<Scalar> muller{};
  int max_rounds = 6;  ///< rounds of seeding (each round widens or densifies the seeds)
  /// Roots within this relative distance are one root (two Muller runs that met the same root).
  Scalar duplicate_tolerance = Scalar(1e-9);
  /// A root whose imaginary part is below this times |s| is taken as real (the characteristic
  /// function of a real chain is real on the real axis, so such a root is real to rounding).
  Scalar real_tolerance = Scalar(1e-10);
  /// Roots of a neighbouring chain (the previous point of a scan or sweep): a Muller run starts
  /// from each (upper members; zeros skipped) before any other seed, and when these runs give
  /// the first `count` roots the argument principle certifies them at once, as it certifies any
  /// other list, and the axes are never swept. When they do not, the search goes on as without
  /// seeds. Seeds change how many evaluations the roots cost, never whether they are certified.
  /// The Wittrick-Williams path does not use them (the count brackets every root by itself).
  std::vector<Complex<Scalar>> seeds;
  /// Which count certifies the roots (docs/wittrick_williams.md): automatic (the default) takes
  /// the Wittrick-Williams count for find_eigenvalues of a conservative chain and the argument
  /// principle otherwise (and when the count cannot certify, saying so in the message);
  /// argument_principle forces the contour; wittrick_williams forces the count (a chain that
  /// is not conservative, or a characteristic that is not a chain's own, is then an
  /// invalid_argument naming `certificate`). muller, max_rounds, duplicate_tolerance,
  /// real_tolerance and seeds serve the argument-principle path only.
  Certificate certificate = Certificate::automatic;
};

namespace detail {

/// Sum over beams of L (mu/EI)^(1/4): beta_total = G sqrt(omega) on the imaginary axis, and beam
/// eigenvalues come about once per pi of beta_total, so omega(phi) = (pi phi / G)^2 spaces seeds
/// by mode count phi.
template <class Scalar>
Scalar beta_growth(const BasicChain<Scalar>& chain) {
  using std::pow;
  Scalar g = 0;
  for (const auto& e : chain.elements())
    if (const auto* b = std::get_if<BasicBeam<Scalar>>(&e)) g += b->length * pow(b->mu / b->EI, Scalar(0.25));
  return g;
}

/// Half the distance from the origin to the nearest essential singularity of a damped beam's
/// functions (s = -1/damping_time; BasicBeam::singular_radius): a count of roots by the
/// argument principle is taken only in discs smaller than this. Infinite without damped beams.
template <class Scalar>
Scalar count_radius_limit(const BasicChain<Scalar>& chain) {
  Scalar r = std::numeric_limits<Scalar>::infinity();
  for (const auto& e : chain.elements())
    if (const auto* b = std::get_if<BasicBeam<Scalar>>(&e)) r = std::min(r, b->singular_radius() / Scalar(2));
  return r;
}

/// omega at mode count phi, for a chain of beta_growth g: (pi phi / g)^2; a chain without beams
/// gets log-spaced frequencies, 10^(phi - 3). The search spaces its seeds by it, and its value at
/// phi = 1/2 (omega1) is the scale of the disc that counts the roots at s = 0.
template <class Scalar>
Scalar mode_count_frequency(Scalar g, Scalar phi) {
  using std::pow;
  const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
  return g > 0 ? pow(pi * phi / g, Scalar(2)) : pow(Scalar(10), phi - Scalar(3));
}

}  // namespace detail

}  // namespace flexarm
