// SPDX-License-Identifier: MIT
/// \file
/// \brief Exact Bernoulli-Euler beam element (sec. 3.2): transfer matrix and stable compound.
#pragma once

#include <algorithm>
#include <cmath>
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

  void validate(const std::string& field) const {
    check_positive(length, field + "/length");
    check_positive(EI, field + "/EI");
    check_positive(mu, field + "/mu");
  }

  /// beta with beta^4 = -s^2 L^4 mu / EI (sec. 3.2); beta = L (mu/EI)^(1/4) sqrt(-i s), which is
  /// real and positive on the positive imaginary axis. C0..C3 depend only on beta^4.
  Complex<Scalar> beta(const Complex<Scalar>& s) const { return beta_of(s, length); }

  /// beta of a piece of this beam of length x.
  Complex<Scalar> beta_of(const Complex<Scalar>& s, Scalar x) const {
    using std::pow;
    using std::sqrt;
    return x * pow(mu / EI, Scalar(0.25)) * sqrt(Complex<Scalar>(0, -1) * s);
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
    const Complex<Scalar> b4 = -s * s * (x * x * x * x * mu / EI);
    const auto c = abs(b) <= NumericTraits<Scalar>::segment_beta_limit()
                       ? detail::beam_functions_series(b4)
                       : detail::beam_functions_closed(b);
    const Scalar a = x * x / EI;
    TransferMatrix<Scalar> t;
    t << c[0], x * c[1], a * c[2], a * x * c[3],             //
        b4 * c[3] / x, c[0], a * c[1] / x, a * c[2],          //
        b4 * c[2] / a, b4 * x * c[3] / a, c[0], x * c[1],     //
        b4 * c[1] / (a * x), b4 * c[2] / a, b4 * c[3] / x, c[0];
    return t;
  }

  /// y <- C2(T(s)) y * exp(-returned log scale). The compound is evaluated without forming
  /// products of cosh-sized terms: T = Q E Q^{-1} with E = expm(beta Pi) circulant and
  /// Q = diag(1, kappa, EI kappa^2, EI kappa^3), kappa = beta / L, so
  ///   C2(T) = C2(Q) W diag(exp(sigma_p beta)) W^{-1} C2(Q)^{-1}
  /// (see CirculantCompoundBasis); the factor exp(rho), rho = |Re beta| + |Im beta| = the
  /// largest Re(sigma_p beta), is returned as a log scale instead of being multiplied in.
  /// Small |beta| uses the power series (Q^{-1} would divide by powers of beta there).
  Scalar apply_compound(const Complex<Scalar>& s, CompoundVector<Scalar>& y) const {
    using std::abs;
    using std::exp;
    const Complex<Scalar> b = beta(s);
    if (abs(b) < NumericTraits<Scalar>::series_beta_limit()) {
      y = detail::compound2(transfer_matrix(s)) * y;
      return Scalar(0);
    }
    const auto& basis = detail::CirculantCompoundBasis<Scalar>::instance();
    const Complex<Scalar> kappa = b / length;
    const std::array<Complex<Scalar>, 4> q{Complex<Scalar>(1), kappa, EI * kappa * kappa,
                                           EI * kappa * kappa * kappa};
    std::array<Complex<Scalar>, 6> qq;
    for (int p = 0; p < 6; ++p) {
      const auto [i, j] = detail::kPairs[static_cast<std::size_t>(p)];
      qq[static_cast<std::size_t>(p)] = q[static_cast<std::size_t>(i)] * q[static_cast<std::size_t>(j)];
    }
    CompoundVector<Scalar> z;
    for (int p = 0; p < 6; ++p) z(p) = y(p) / qq[static_cast<std::size_t>(p)];
    z = basis.W_inv * z;
    const Scalar rho = abs(b.real()) + abs(b.imag());
    for (int p = 0; p < 6; ++p) z(p) *= exp(basis.sigma[static_cast<std::size_t>(p)] * b - rho);
    y = basis.W * z;
    for (int p = 0; p < 6; ++p) y(p) *= qq[static_cast<std::size_t>(p)];
    return rho;
  }
};

using Beam = BasicBeam<double>;

}  // namespace flexarm
