// SPDX-License-Identifier: MIT
/// \file
/// \brief Every internal threshold of the algorithms, named once: the root search, the counting
/// (argument principle and Wittrick-Williams), the time response's pole expansion, the modal fit
/// and its residues, the mode shapes, the pole placement, the design loop and the sizing.
///
/// Each entry says what kind of number it is:
///  - **margin**: a safety margin, far from where the decision it guards could go wrong; any
///    value within a few orders of magnitude gives the same results (changing one moves no
///    reported digit on the shipped specs).
///  - **accuracy**: an accuracy goal or an equality judged to rounding; it sets how close two
///    computed numbers must be and scales with the working precision where said.
/// Thresholds a user may want to change are options (RootSearchOptions, MullerOptions,
/// RootCountOptions, BasicSizingOptions), not here. Nothing here is a double-only literal:
/// exponent ranges follow std::numeric_limits<Scalar>.
#pragma once

#include <cmath>
#include <limits>

#include "flexarm/types.hpp"

namespace flexarm::detail {

/// 2^e as a constant expression (ldexp is not constexpr).
template <class Scalar>
constexpr Scalar power_of_two(int e) {
  Scalar x(1);
  for (; e > 0; --e) x *= Scalar(2);
  for (; e < 0; ++e) x /= Scalar(2);
  return x;
}

template <class Scalar>
struct Tolerances {
  using limits = std::numeric_limits<Scalar>;

  // --- the root search (roots/search.hpp) ------------------------------------------------

  /// margin: roots at s = 0 are counted in |s| < zero_disc * omega1, far inside the smallest
  /// seed (omega1 1e-8 is seeded at 1e-8; 1e-7 of it leaves no other root inside).
  static constexpr Scalar zero_disc() { return Scalar(1e-7); }
  /// accuracy: D(0) with a relative value below this (64 eps) is a root at the origin to
  /// rounding, and is counted.
  static constexpr Scalar zero_value() { return Scalar(64) * limits::epsilon(); }
  /// margin: |s| below origin_scale * omega1 is the origin itself (a run that met the deflated
  /// zero root), and the floor of relative distances near it.
  static constexpr Scalar origin_scale() { return Scalar(1e-12); }
  /// margin: a converged Muller run is checked by probing f at root +- probe_step * |root|
  /// (at least probe_floor * omega1) ...
  static constexpr Scalar probe_step() { return Scalar(1e-4); }
  static constexpr Scalar probe_floor() { return Scalar(1e-9); }
  /// margin: ... and is a genuine root when |f(root)| is below root_contrast times |f| there
  /// (rules out a run that stopped on rounding noise where f is flat).
  static constexpr Scalar root_contrast() { return Scalar(1e-5); }
  /// margin: the deflation product is rescaled by a power of two whenever it leaves
  /// [2^-e, 2^e] with e = rescale_exponent (300 for double: far from over- and underflow,
  /// 2^724 from either end).
  static constexpr int rescale_exponent() { return limits::max_exponent * 75 / 256; }

  /// margin: a Muller run from a neighbouring chain's root (RootSearchOptions::seeds) starts
  /// with points seed_step * |seed| apart and may go seed_reach * |seed| from the seed: a root
  /// moves a small fraction of its size between neighbours, and a quarter keeps the run from
  /// jumping to the next root (the roots are further apart than that above the first).
  static constexpr Scalar seed_step() { return Scalar(1e-3); }
  static constexpr Scalar seed_reach() { return Scalar(0.25); }

  // --- Muller (roots/muller.hpp) -----------------------------------------------------------

  /// accuracy: once a step is below noise_floor * |s|, a step that fails to shrink means the
  /// iteration has reached the rounding noise of f (converged there).
  static constexpr Scalar muller_noise_floor() { return Scalar(1e-9); }

  // --- the argument principle (roots/argument_principle.hpp) -----------------------------

  /// margin: the winding must be within this many turns of an integer; with phase steps of at
  /// most pi/4 a resolved contour is within rounding (1e-12 turns) of one.
  static constexpr Scalar winding_integrality() { return Scalar(0.1); }

  // --- the Wittrick-Williams count (roots/wittrick_williams.hpp) ---------------------------

  /// margin: the kinematic constraint matrix of the rigid-body motions (unit coefficients and
  /// positions divided by the chain's length) has a pivot below this relative to its largest:
  /// two supports closer than about 1e-9 of the chain's length are one support.
  static constexpr Scalar count_rigid_rank() { return Scalar(1e-9); }
  /// margin: on a chain with rigid-body motions the count is refused below this times omega1
  /// (the search's frequency scale, mode_count_frequency(g, 1/2)): the negative pivot of a
  /// rigid motion is ~ -omega^2 m, found from stiffness terms of size ~ omega1^2 m, so its
  /// sign is reliable only for (omega/omega1)^2 well above eps; at 1e-6 it is ~1e-12 against
  /// rounding of ~1e-16 (the search's zero disc is 1e-7 omega1: the same scale).
  static constexpr Scalar count_rigid_floor() { return Scalar(1e-6); }
  /// accuracy: the closed (exponential) form of a beam's dynamic stiffness from b = 1 on (as the
  /// compound's series_beta_limit); below, the power series of C0..C3 (the closed forms lose
  /// b^-4 relative to cancellation as b -> 0, the series none).
  static constexpr Scalar count_series_limit() { return Scalar(1); }
  /// margin: a pivot exactly 0 (omega is, to the last bit, a natural frequency of a part of the
  /// chain with the rest clamped): the count is taken at omega (1 + k nudge) for k = 1..retries
  /// instead, a few ulps away.
  static constexpr Scalar count_nudge() { return Scalar(4) * limits::epsilon(); }
  static constexpr int count_retries() { return 3; }
  /// margin: a finite spectrum found whole is certified by the count below this multiple of its
  /// largest natural frequency (well beyond it, as the contour's disc of roots/search.hpp).
  static constexpr Scalar count_whole_radius() { return Scalar(4); }
  /// accuracy: find_eigenvalues takes the count's roots only when every residual
  /// (CharacteristicValue::relative) is below this (issue 13: every accepted root below 1e-12;
  /// a root of the stable characteristic has ~0.27 b eps, 2e-13 at b = 1600), else the contour.
  static constexpr Scalar count_accepted_residual() { return Scalar(1e-12); }

  // --- the characteristic function and beam functions (chain/, detail/) --------------------

  /// margin: a squared modulus below this may have lost digits to gradual underflow; then
  /// |d| is taken by hypot instead (min / eps^2: squares of numbers above min / eps are exact
  /// to rounding).
  static constexpr Scalar square_underflow() { return limits::min() / (limits::epsilon() * limits::epsilon()); }
  /// margin: sqrt(-i s) by the closed form when 2^-e < |s|^2 < 2^e, e = 900 for double (the
  /// squares neither overflow nor lose precision); libm's csqrt outside.
  static constexpr Scalar square_range_low() { return power_of_two<Scalar>(-(limits::max_exponent * 225 / 256)); }
  static constexpr Scalar square_range_high() { return power_of_two<Scalar>(limits::max_exponent * 225 / 256); }
  /// margin: an element's compound is formed from its transfer matrix's entries directly while
  /// they are at most min^(-1/4) (~1e77 for double), so that its 2x2 minors and their products
  /// with the propagated vector stay finite; larger entries are scaled first. The same range,
  /// [min^(1/4), min^(-1/4)], is the one the propagated vector is kept in (chain/characteristic.hpp).
  static Scalar compound_range_low() {
    using std::sqrt;
    return sqrt(sqrt(limits::min()));
  }
  static Scalar compound_entry_limit() { return Scalar(1) / compound_range_low(); }

  /// accuracy: the power series of the beam functions (and of the time response's phi_k) stops
  /// when a term is below this relative to the sum (a quarter ulp: the sum is then correct to
  /// rounding).
  static constexpr Scalar series_tolerance() { return limits::epsilon() * Scalar(0.25); }

  // --- the transfer function (response/transfer_function.hpp) -----------------------------

  /// margin: the block system is singular at s (s an eigenvalue of the chain to working
  /// precision) when its solution grows past this relative to the data, 1 / (16 eps): a
  /// solution that large carries no correct digit.
  static constexpr Scalar pole_growth() { return Scalar(1) / (Scalar(16) * limits::epsilon()); }

  // --- the pole expansion of the time response (response/time_response.hpp) ----------------

  /// margin: contour radius / distance to the nearest other singularity; the trapezoid error
  /// falls like 0.4^samples and G stays within a factor 1 / 0.6 of its principal part's size.
  static constexpr Scalar expansion_contour_ratio() { return Scalar(0.4); }
  /// margin: samples beyond those that bring 0.4^samples below 2^-digits.
  static constexpr int expansion_extra_samples() { return 8; }
  /// The trapezoid points of a pole's contour: 0.4^N below 2^-digits, plus the extra ones
  /// (49 for double).
  /// accuracy: two poles of the expansion within this relative distance (64 eps) are one
  /// repeated pole to rounding (refused: only s = 0 may be a multiple pole there).
  static constexpr Scalar expansion_repeated_pole() { return limits::epsilon() * Scalar(64); }
  /// margin: the power series of phi_k(z) (used for |z| < k + 1, where its terms shrink from the
  /// first) stops at series_tolerance, and after at most this many terms (not reached: for
  /// double the terms fall below a quarter ulp of the sum within a few dozen).
  static constexpr int phi_series_terms() { return 400; }
  static int expansion_samples() {
    using std::ceil;
    using std::log2;
    return static_cast<int>(ceil(Scalar(limits::digits) / log2(Scalar(1) / expansion_contour_ratio()))) +
           expansion_extra_samples();
  }

  // --- the modal model (modal/) -----------------------------------------------------------

  /// margin: the fit's sample circles (and the residues' contours) have a radius of at least
  /// fit_radius_floor times the largest modelled |lambda|, so that an eigenvalue near 0 does not
  /// get a circle too small to sample G(s) above its rounding.
  static constexpr Scalar fit_radius_floor() { return Scalar(1e-3); }
  /// margin: a fit sample point on which G is singular (another eigenvalue: a wandering design
  /// run can put one on the circle) is turned about its eigenvalue by fit_turn_angle (rad), at
  /// most fit_max_turns times before the fit gives up: more than enough to step off it.
  static constexpr Scalar fit_turn_angle() { return Scalar(0.3); }
  static constexpr int fit_max_turns() { return 8; }

  // --- the residue route of the modal model (modal/residues.hpp) ---------------------------

  /// margin: the contour radius is at most this fraction of the distance to the nearest other
  /// modelled eigenvalue (the pole expansion's ratio, expansion_contour_ratio: G stays within
  /// 1 / 0.6 of its principal part).
  static constexpr Scalar residue_neighbour_ratio() { return Scalar(0.4); }
  /// margin: fewest trapezoid points (the half rule then still has 4).
  static constexpr int residue_min_points() { return 8; }
  /// margin: points beyond what the geometric rate asks for the working precision.
  static constexpr int residue_extra_points() { return 2; }
  /// margin: a contour on which G is singular at one of its points is turned by this fraction
  /// of its point spacing, at most residue_max_turns times (0.3: no turn brings a point back
  /// to where an earlier turn put one).
  static constexpr Scalar residue_turn_step() { return Scalar(0.3); }
  static constexpr int residue_max_turns() { return 8; }
  /// margin: a contour whose principal part is below this fraction of the largest one is a mode
  /// the sensors or the actuators do not see; its checks are taken relative to this floor.
  static constexpr Scalar residue_unseen() { return Scalar(1e-10); }

  // --- the mode shapes (modes/) -----------------------------------------------------------

  /// margin: a singular value of the equilibrated block system counts as zero below this
  /// fraction of the largest (at an eigenvalue the null directions sit at ~1e-15, the others,
  /// for two distinct roots even 1e-6 apart, well above 1e-10).
  static constexpr Scalar nullity() { return Scalar(1e-10); }
  /// margin: a nonzero root with no other root of its set within this fraction of |s| is
  /// simple, so it has exactly one mode, and its readings skip the SVD that counts the modes
  /// (mode_readings' `simple`); roots closer than this (and s = 0) keep the SVD. The separation
  /// nullity() is sure to resolve, by the note above: a closer pair is where the count matters.
  static constexpr Scalar isolated_root() { return Scalar(1e-6); }
  /// margin: a shape is normalised on its deflection unless that is below this fraction of the
  /// largest state component at every station (zero to rounding: then on its slope).
  static constexpr Scalar vanishing_component() { return Scalar(1e-8); }
  /// accuracy: stations whose |w| is within this of the largest tie (symmetric modes), and the
  /// leftmost of them fixes the sign, so that the sign is reproducible.
  static constexpr Scalar normalisation_tie() { return Scalar(1e-6); }

  // --- the pole placement (control/) --------------------------------------------------------

  /// margin: the scaled products (characteristic coefficients, determinants) are rescaled by
  /// an exact power of two when their size leaves [1/rescale, rescale], 2^332 for double (far
  /// from over- and underflow; the rescaling changes no digit).
  static constexpr Scalar product_rescale() { return power_of_two<Scalar>(limits::max_exponent * 83 / 256); }
  /// accuracy: two requested poles are conjugates when they agree to this, relative (the user
  /// typed them; a pair that differs in the 12th digit is one pair with a typo, not two poles).
  static constexpr Scalar requested_conjugate() { return Scalar(1e-12); }
  /// margin: a rank-one or rank-two update of the eigenvector basis is skipped when its
  /// determinant is below this (the update would divide by rounding).
  static constexpr Scalar update_breakdown() { return Scalar(1e-12); }
  /// margin: a left-eigenvector coefficient below this norm is taken as absent and replaced by
  /// a unit vector (it only starts the robust iteration).
  static constexpr Scalar coefficient_floor() { return Scalar(1e-8); }
  /// accuracy: the relative pole error of a placement is measured against at least this
  /// fraction of the largest |pole| (a pole at or near 0 has no relative error of its own).
  static constexpr Scalar pole_error_floor() { return Scalar(1e-3); }

  // --- the design loop (design/) ------------------------------------------------------------

  /// margin: an actuator moves a mode, and a sensor sees one, when its relative participation
  /// or reading exceeds this: rounding leaves ~1e-15 where it does no work at all, and an
  /// actuator or sensor merely close to a node of the mode stays far above.
  static constexpr Scalar participation() { return Scalar(1e-8); }
  /// margin: output gains of a real chain are real; an imaginary part above this relative to
  /// the gains is reported (it means the placement paired the conjugates wrongly) and dropped.
  static constexpr Scalar imaginary_gain() { return Scalar(1e-8); }
  /// margin: the largest characteristic residual accepted for a target with the exact joint
  /// gains: D is affine in the effective stiffness, so a correct solve leaves rounding (~1e-14);
  /// far above that the affine model did not hold.
  static constexpr Scalar exact_root_residual() { return Scalar(1e-8); }

  // --- the sizing (sizing/) ---------------------------------------------------------------

  /// margin: the secant check of the affine joint-stiffness solve starts from the closed-form
  /// stiffness and this multiple of it (0.1 % away).
  static constexpr Scalar secant_start_ratio() { return Scalar(1.001); }
  /// margin: R_min's bracket is widened by factors of 2 at most this many times each way
  /// (2^200: far beyond any physical radius).
  static constexpr int bracket_doublings() { return 200; }
};

}  // namespace flexarm::detail
