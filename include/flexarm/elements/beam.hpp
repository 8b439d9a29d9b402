// SPDX-License-Identifier: MIT
/// \file
/// \brief Exact Bernoulli-Euler beam element (sec. 3.2): transfer matrix and stable compound.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flexarm/detail/beam_functions.hpp"
#include "flexarm/detail/compound.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// A uniform Bernoulli-Euler beam, modelled exactly (no discretisation).
template <class Scalar>
struct BasicBeam {
  Scalar length;  ///< L (length)
  Scalar EI;      ///< bending stiffness (force x length^2)
  Scalar mu;      ///< mass per unit length (mass / length)
  /// Kelvin-Voigt (strain-rate) damping time c (time): the bending moment is
  /// EI (w'' + c dw''/dt), so in the Laplace domain EI becomes EI (1 + c s) and a mode of
  /// frequency omega gets a damping ratio of about c omega / 2. 0 (the default) is the paper's
  /// undamped beam. With c > 0 the beam functions have an essential singularity at s = -1/c
  /// (infinitely many overdamped roots accumulate there), so eigenvalues are counted only in
  /// |s| < singular_radius() / 2.
  Scalar damping_time = 0;

  /// The beam's frequency scale sqrt(EI / (mu L^4)) (rad/s; the first clamped-free eigenvalue is
  /// 3.516 times it) must lie within 10^(+-max_frequency_decades). The root search works from
  /// ~1e-21 (duplicate tolerance) to ~1e9 (2000 eigenvalues) times this scale and forms s^2
  /// there, so 100 decades keep every such value well inside a double (1e+-308); a physical arm
  /// in any common unit system is within 1e+-20.
  static constexpr int max_frequency_decades = 100;

  void validate(const std::string& field) const {
    using std::abs;
    using std::isnormal;
    using std::log10;
    using std::sqrt;
    check_positive(length, field + "/length");
    check_positive(EI, field + "/EI");
    check_positive(mu, field + "/mu");
    check_nonnegative(damping_time, field + "/damping_time");
    // positive parameters can still combine to inf or 0 (EI = 1e-300, mu = 1e300): the search
    // would then seed at omega = 0 or inf and never finish. The products are formed as in
    // wavenumber_scale and piece_transfer_matrix.
    const Scalar ratio = mu / EI, flexibility = length * length / EI,
                 time_squared = length * length * length * length * mu / EI;
    FLEXARM_CHECK(isnormal(ratio) && isnormal(flexibility) && isnormal(time_squared), field,
                  "length, EI and mu are out of scale: mu/EI = " << ratio << ", L^2/EI = " << flexibility
                      << ", L^4 mu/EI = " << time_squared << " leave the range of a floating-point number"
                      << " (rescale the units)");
    FLEXARM_CHECK(abs(log10(time_squared)) <= Scalar(2 * max_frequency_decades), field,
                  "length, EI and mu are out of scale: the frequency scale sqrt(EI/(mu L^4)) = "
                      << Scalar(1) / sqrt(time_squared) << " rad/s is outside 1e-" << max_frequency_decades
                      << "..1e" << max_frequency_decades << " (rescale the units)");
  }

  /// beta with beta^4 = -s^2 L^4 mu / (EI (1 + c s)) (sec. 3.2, c = damping_time); undamped,
  /// beta = L (mu/EI)^(1/4) sqrt(-i s), which is real and positive on the positive imaginary
  /// axis. C0..C3 depend only on beta^4, so any fourth root serves; the damped one divides by the
  /// principal fourth root of 1 + c s, continuous in |s| < 1/c.
  Complex<Scalar> beta(const Complex<Scalar>& s) const { return beta_of(s, length); }

  /// beta of a piece of this beam of length x.
  Complex<Scalar> beta_of(const Complex<Scalar>& s, Scalar x) const {
    using std::sqrt;
    const Complex<Scalar> undamped = x * wavenumber_scale() * detail::sqrt_minus_i(s);
    return damping_time == Scalar(0) ? undamped : undamped / sqrt(sqrt(loss_factor(s)));
  }

  /// beta^4 of a piece of length x, formed without roots.
  Complex<Scalar> beta4_of(const Complex<Scalar>& s, Scalar x) const {
    const Complex<Scalar> undamped = -s * s * (x * x * x * x * mu / EI);
    return damping_time == Scalar(0) ? undamped : undamped / loss_factor(s);
  }

  /// 1 + c s: the factor of EI in the Laplace domain (1 when undamped).
  Complex<Scalar> loss_factor(const Complex<Scalar>& s) const { return Scalar(1) + damping_time * s; }

  /// 1/c, the distance of the damped beam's essential singularity s = -1/c from the origin
  /// (infinite when undamped).
  Scalar singular_radius() const {
    return damping_time == Scalar(0) ? std::numeric_limits<Scalar>::infinity() : Scalar(1) / damping_time;
  }

  /// (mu/EI)^(1/4), so that beta = L (mu/EI)^(1/4) sqrt(-i s). Two square roots: a quarter
  /// of the cost of pow, and as exact (each root is correctly rounded).
  Scalar wavenumber_scale() const {
    using std::sqrt;
    return sqrt(sqrt(mu / EI));
  }

  /// T(s) of a piece of this beam of length x (default: the whole beam), eq. of sec. 3.2.
  /// Entries grow like cosh|beta|: for |beta| beyond ~700 they overflow, so long or
  /// high-frequency work goes through apply_compound or through shorter pieces.
  TransferMatrix<Scalar> transfer_matrix(const Complex<Scalar>& s) const {
    return piece_transfer_matrix(s, length);
  }
  TransferMatrix<Scalar> piece_transfer_matrix(const Complex<Scalar>& s, Scalar x) const {
    using std::abs;
    const Complex<Scalar> b = beta_of(s, x);
    const Complex<Scalar> b4 = beta4_of(s, x);
    const auto c = abs(b) <= NumericTraits<Scalar>::segment_beta_limit()
                       ? detail::beam_functions_series(b4)
                       : detail::beam_functions_closed(b);
    const Scalar a = x * x / EI;
    TransferMatrix<Scalar> t;
    t << c[0], x * c[1], a * c[2], a * x * c[3],             //
        b4 * c[3] / x, c[0], a * c[1] / x, a * c[2],          //
        b4 * c[2] / a, b4 * x * c[3] / a, c[0], x * c[1],     //
        b4 * c[1] / (a * x), b4 * c[2] / a, b4 * c[3] / x, c[0];
    if (damping_time != Scalar(0)) {
      // EI (1 + c s) in place of EI: T = D T_EI D^{-1}, D = diag(1, 1, 1 + c s, 1 + c s), with
      // T_EI the undamped form at the damped beta^4 (M and V carry the factor, w and psi not)
      const Complex<Scalar> d = loss_factor(s);
      t.template bottomRows<2>() *= d;
      t.template rightCols<2>() /= d;
    }
    return t;
  }

  /// y <- C2(T(s)) y * exp(-returned log scale). The compound is evaluated without forming
  /// products of cosh-sized terms: T = Q E Q^{-1} with E = expm(beta Pi) circulant and
  /// Q = diag(1, kappa, EI kappa^2, EI kappa^3), kappa = beta / L, so
  ///   C2(T) = C2(Q) W diag(exp(sigma_p beta)) W^{-1} C2(Q)^{-1}
  /// (see CirculantCompoundBasis; detail::BeamCompound evaluates it with W, W^{-1} written out,
  /// from one square root, two real exps and two sincos); the factor exp(rho),
  /// rho = |Re beta| + |Im beta| = the largest Re(sigma_p beta), is returned as a log scale
  /// instead of being multiplied in. Small |beta| uses the power series (Q^{-1} would divide by
  /// powers of beta there).
  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    const bool damped = damping_time != Scalar(0);
    if (damped) scale_pairs_by_loss(s, y, false);
    Scalar log_scale = 0;
    if (uses_series(s)) {
      apply_series_compound_undamped_form(s, y);
    } else {
      const detail::BeamCompound<Scalar> compound = compound_factors(s);
      compound.apply(y);
      log_scale = compound.rho;
    }
    if (damped) scale_pairs_by_loss(s, y, true);
    return log_scale;
  }

  /// y <- C2(D) y (forward) or C2(D)^{-1} y, D = diag(1, 1, 1 + c s, 1 + c s) (piece_transfer_matrix):
  /// over the pairs (0,1) (0,2) (0,3) (1,2) (1,3) (2,3) the factors 1, d, d, d, d, d^2.
  void scale_pairs_by_loss(const Complex<Scalar>& s, CompoundVector<Scalar>& y, bool forward) const {
    const Complex<Scalar> d = forward ? loss_factor(s) : Scalar(1) / loss_factor(s);
    for (int p = 1; p < 5; ++p) y(p) *= d;
    y(5) *= d * d;
  }

  /// y <- C2(T(s)) y from the power series (small |beta|); for a damped beam, the undamped form
  /// at the damped beta^4 (apply_compound adds the scalings by 1 + c s around it). T = D E D^{-1} with
  /// D = diag(1, 1/L, 1/a, 1/(a L)), a = L^2/EI, and E the "beta^4-circulant" of C0..C3
  /// (piece_transfer_matrix), so C2(T) y = C2(D) C2(E) C2(D)^{-1} y: real scalings around the
  /// compound of E, applied as E Y E^T.
  void apply_series_compound_undamped_form(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    using C = Complex<Scalar>;
    const Scalar x = length, a = x * x / EI;
    const C b4 = beta4_of(s, x);
    const auto c = detail::beam_functions_series(b4);
    const C l1 = b4 * c[1], l2 = b4 * c[2], l3 = b4 * c[3];
    TransferMatrix<Scalar> e;
    e << c[0], c[1], c[2], c[3],  //
        l3, c[0], c[1], c[2],     //
        l2, l3, c[0], c[1],       //
        l1, l2, l3, c[0];
    // C2(D)^{-1} over the pairs (0,1) (0,2) (0,3) (1,2) (1,3) (2,3), and C2(D)
    const Scalar ax = a * x;
    const Scalar down[6] = {x, a, ax, ax, ax * x, ax * a};
    for (int p = 0; p < 6; ++p) y(p) *= down[p];
    detail::apply_compound2(e, y);
    const Scalar ix = Scalar(1) / x, ia = Scalar(1) / a, iax = ix * ia;
    const Scalar up[6] = {ix, ia, iax, iax, iax * ix, iax * ia};
    for (int p = 0; p < 6; ++p) y(p) *= up[p];
  }

  /// Whether apply_compound takes the power series at s: |beta| < series_beta_limit, tested as
  /// |beta|^4 = L^4 (mu/EI) |s|^2 / |1 + c s| (no root, no hypot).
  bool uses_series(const Complex<Scalar>& s) const {
    const Scalar limit = NumericTraits<Scalar>::series_beta_limit();
    const Scalar l2 = length * length;
    Scalar b4 = l2 * l2 * (mu / EI) * (s.real() * s.real() + s.imag() * s.imag());
    if (damping_time != Scalar(0)) b4 /= std::abs(loss_factor(s));
    return b4 < limit * limit * limit * limit;
  }

  /// The factors of the exponential form of the compound at s (where !uses_series(s)); they
  /// depend on (L, EI, mu, c) and s only, so identical beams of a chain can share them. For a
  /// damped beam they are those of the undamped form at the damped beta (apply_compound).
  detail::BeamCompound<Scalar> compound_factors(const Complex<Scalar>& s) const {
    return detail::BeamCompound<Scalar>(beta(s), length, EI);
  }
};

using Beam = BasicBeam<double>;

}  // namespace flexarm
