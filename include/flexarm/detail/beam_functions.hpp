// SPDX-License-Identifier: MIT
/// \file
/// \brief The beam functions C0..C3 of sec. 3.2 and the exponential form of a beam's compound.
#pragma once

#include <array>
#include <cmath>

#include "flexarm/detail/compound.hpp"
#include "flexarm/types.hpp"

namespace flexarm::detail {

/// C_k(x) = sum_n x^n / (4n+k)!, k = 0..3, with x = beta^4. These are entire in x, so the power
/// series is exact in exact arithmetic; for |beta| <= 1.5 (|x| <= 5.1) it converges to full
/// precision in at most 9 terms without cancellation, unlike the closed forms
/// (sinh b - sin b)/(2 b^3), which lose digits as b -> 0 and are 0/0 at s = 0.
template <class Scalar>
std::array<Complex<Scalar>, 4> beam_functions_series(const Complex<Scalar>& x) {
  using std::abs;
  std::array<Complex<Scalar>, 4> c{};
  for (int k = 0; k < 4; ++k) {
    // term_n = x^n / (4n+k)!
    Complex<Scalar> term(Scalar(1));
    for (int f = 2; f <= k; ++f) term /= Scalar(f);
    Complex<Scalar> sum = term;
    for (int n = 1; n < 60; ++n) {
      const Scalar m = Scalar(4 * n + k);
      term *= x / (m * (m - 1) * (m - 2) * (m - 3));
      sum += term;
      if (abs(term) <= NumericTraits<Scalar>::epsilon() * abs(sum) * Scalar(0.25)) break;
    }
    c[static_cast<std::size_t>(k)] = sum;
  }
  return c;
}

/// C0..C3 from the closed forms of sec. 3.2; used only for |beta| > 1.5 (no cancellation there).
/// Overflows for |Re beta| or |Im beta| beyond ~710, as the functions themselves do.
template <class Scalar>
std::array<Complex<Scalar>, 4> beam_functions_closed(const Complex<Scalar>& beta) {
  using std::cos;
  using std::cosh;
  using std::sin;
  using std::sinh;
  const Complex<Scalar> ch = cosh(beta), sh = sinh(beta), c = cos(beta), sn = sin(beta);
  const Complex<Scalar> b2 = beta * beta;
  return {(ch + c) / Scalar(2), (sh + sn) / (Scalar(2) * beta), (ch - c) / (Scalar(2) * b2),
          (sh - sn) / (Scalar(2) * b2 * beta)};
}

/// The constant part of the exponential form of the compound of E(beta) = expm(beta Pi),
/// where Pi is the cyclic shift (Pi e_{i+1} = e_i, Pi e_0 = e_3). E is circulant with
/// eigenvectors f_k = (1, w_k, w_k^2, w_k^3), w_k = i^k, so
///   C2(E) = W diag(exp(sigma_p beta)) W^{-1},  W = C2(F),  sigma = (1+i, 0, 1-i, -1+i, 0, -1-i),
/// with sigma_p = w_a + w_b for the pairs (a, b) of eigenvalues. Every entry of F, F^{-1}, W and
/// W^{-1} is a small exact binary fraction, so these matrices are exact in floating point.
template <class Scalar>
struct CirculantCompoundBasis {
  Compound<Scalar> W, W_inv;
  std::array<Complex<Scalar>, 6> sigma;

  CirculantCompoundBasis() {
    using C = Complex<Scalar>;
    const std::array<C, 4> w{C(1, 0), C(0, 1), C(-1, 0), C(0, -1)};
    TransferMatrix<Scalar> f, f_inv;
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 4; ++k) {
        C p(1);
        for (int e = 0; e < i; ++e) p *= w[static_cast<std::size_t>(k)];
        f(i, k) = p;
      }
    f_inv = f.adjoint() / Scalar(4);  // the DFT matrix is unitary up to the factor 4
    W = compound2(f);
    W_inv = compound2(f_inv);
    for (int p = 0; p < 6; ++p) {
      const auto [a, b] = kPairs[static_cast<std::size_t>(p)];
      sigma[static_cast<std::size_t>(p)] = w[static_cast<std::size_t>(a)] + w[static_cast<std::size_t>(b)];
    }
  }

  static const CirculantCompoundBasis& instance() {
    static const CirculantCompoundBasis basis;
    return basis;
  }
};

}  // namespace flexarm::detail
