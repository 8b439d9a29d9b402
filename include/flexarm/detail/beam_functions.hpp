// SPDX-License-Identifier: MIT
/// \file
/// \brief The beam functions C0..C3 of sec. 3.2 and the exponential form of a beam's compound.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "flexarm/detail/compound.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/types.hpp"

namespace flexarm::detail {

/// Complex arithmetic for the hot loops: the plain formulas, without the inf/nan recovery of the
/// library's complex product (__muldc3), which costs a call-guarding branch per product and
/// blocks vectorisation. Every operand in these loops is finite, where the results are identical.
template <class Scalar>
inline Complex<Scalar> mul(const Complex<Scalar>& a, const Complex<Scalar>& b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
/// i a
template <class Scalar>
inline Complex<Scalar> times_i(const Complex<Scalar>& a) {
  return {-a.imag(), a.real()};
}
/// (1 + i) a
template <class Scalar>
inline Complex<Scalar> times_one_plus_i(const Complex<Scalar>& a) {
  return {a.real() - a.imag(), a.real() + a.imag()};
}
/// (1 - i) a
template <class Scalar>
inline Complex<Scalar> times_one_minus_i(const Complex<Scalar>& a) {
  return {a.real() + a.imag(), a.imag() - a.real()};
}

/// The principal square root of -i s (Re >= 0), the s-dependence of beta (sec. 3.2). Uses
/// |s| = sqrt(re^2 + im^2) where that cannot overflow or underflow and the half-angle formulas,
/// whose terms are all of one sign (accurate to a few ulp); std::sqrt (libm's csqrt) elsewhere.
template <class Scalar>
inline Complex<Scalar> sqrt_minus_i(const Complex<Scalar>& s) {
  using std::abs;
  using std::copysign;
  using std::sqrt;
  const Scalar x = s.imag(), y = -s.real();  // -i s = x + i y
  // s real: sqrt(|y|/2) (1 +- i) with equal parts, as csqrt gives, so that a real chain's
  // characteristic function stays exactly real on the real axis
  if (x == Scalar(0)) {
    const Scalar t = sqrt(abs(y) / Scalar(2));
    return {t, copysign(t, y)};
  }
  const Scalar n = x * x + y * y;
  // 2^-900 < |s|^2 < 2^900: no overflow, no precision lost to underflow of the squares
  constexpr Scalar low = Tolerances<Scalar>::square_range_low(), high = Tolerances<Scalar>::square_range_high();
  if (!(n > low && n < high)) return sqrt(Complex<Scalar>(x, y));
  const Scalar t = sqrt((sqrt(n) + abs(x)) / Scalar(2));  // >= sqrt(|s| / 2) > 0
  if (x >= Scalar(0)) return {t, y / (Scalar(2) * t)};
  return {abs(y) / (Scalar(2) * t), copysign(t, y)};  // the sign of csqrt on the cut
}

/// cos x and sin x for double, inline (libm's sincos is a call with a slower general
/// reduction; this saves ~8% of the instructions of a Fig. 4-1 characteristic): the reduction
/// x = n pi/2 + r of fdlibm's medium range (pi/2 in 33-bit pieces, so n pi/2 is exact to
/// ~1e-37 |n|; |n| < 2^19 here) and FreeBSD's kernel polynomials on |r| <= pi/4 (under 1 ulp).
/// The absolute error is within 2 ulp of 1, which is all a phase factor needs (the complex value
/// cis x has modulus 1). Larger |x|, non-finite x and other scalars go to std::cos / std::sin.
template <class Scalar>
inline void cos_sin(Scalar x, Scalar& c, Scalar& s) {
  using std::abs;
  using std::cos;
  using std::sin;
  if constexpr (std::is_same_v<Scalar, double>) {
    if (abs(x) <= 823549.0) {  // 2^19 pi/2
      constexpr double inv_pio2 = 6.36619772367581382433e-01;
      constexpr double pio2_1 = 1.57079632673412561417e+00;   // first 33 bits of pi/2
      constexpr double pio2_2 = 6.07710050630396597660e-11;   // second 33 bits
      constexpr double pio2_2t = 2.02226624879595063154e-21;  // pi/2 - (pio2_1 + pio2_2)
      constexpr double round = 6755399441055744.0;            // 1.5 * 2^52: adds round to integer
      const double n = (x * inv_pio2 + round) - round;
      const double r = ((x - n * pio2_1) - n * pio2_2) - n * pio2_2t;
      const double z = r * r, w = z * z;
      const double rs = 8.33333333332248946124e-03 + z * (-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06) +
                        z * w * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10);
      const double sr = r + z * r * (-1.66666666666666324348e-01 + z * rs);
      const double rc = z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 + z * 2.48015872894767294178e-05)) +
                        w * w * (-2.75573143513906633035e-07 + z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
      const double hz = 0.5 * z, one_hz = 1.0 - hz;
      const double cr = one_hz + (((1.0 - one_hz) - hz) + z * rc);
      switch (static_cast<long long>(n) & 3) {
        case 0: c = cr; s = sr; return;
        case 1: c = -sr; s = cr; return;
        case 2: c = -cr; s = -sr; return;
        default: c = sr; s = -cr; return;
      }
    }
  }
  c = cos(x);
  s = sin(x);
}

/// y <- C2(t) y without forming C2(t). With Y the antisymmetric matrix of the Plucker
/// coordinates (Y_ij = y_(ij) for i < j), C2(t) y are the coordinates of t Y t^T (Cauchy-Binet):
/// 72 complex products instead of the 108 of compound2(t) * y.
template <class Scalar>
void apply_compound2(const TransferMatrix<Scalar>& t, CompoundVector<Scalar>& y) {
  using C = Complex<Scalar>;
  // z = t Y, column by column: Y e_k has the three entries +-y_(jk), j != k
  C z[4][4];
  for (int i = 0; i < 4; ++i) {
    const C t0 = t(i, 0), t1 = t(i, 1), t2 = t(i, 2), t3 = t(i, 3);
    z[i][0] = -(mul(t1, y(0)) + mul(t2, y(1)) + mul(t3, y(2)));
    z[i][1] = mul(t0, y(0)) - mul(t2, y(3)) - mul(t3, y(4));
    z[i][2] = mul(t0, y(1)) + mul(t1, y(3)) - mul(t3, y(5));
    z[i][3] = mul(t0, y(2)) + mul(t1, y(4)) + mul(t2, y(5));
  }
  for (int p = 0; p < 6; ++p) {  // (t Y) t^T, upper triangle
    const auto [i, l] = kPairs[static_cast<std::size_t>(p)];
    y(p) = (mul(z[i][0], t(l, 0)) + mul(z[i][1], t(l, 1))) + (mul(z[i][2], t(l, 2)) + mul(z[i][3], t(l, 3)));
  }
}

/// C_k(x) = sum_n x^n / (4n+k)!, k = 0..3, with x = beta^4. These are entire in x, so the power
/// series is exact in exact arithmetic; for |beta| <= 1.5 (|x| <= 5.1) it converges to full
/// precision in at most 9 terms without cancellation, unlike the closed forms
/// (sinh b - sin b)/(2 b^3), which lose digits as b -> 0 and are 0/0 at s = 0.
/// The stopping test |term| <= eps |sum| / 4 is made on squared moduli (no hypot): C_k stays
/// close to 1/k! in this range, so the square of |sum| cannot underflow, and a term whose square
/// underflows is negligible anyway.
template <class Scalar>
std::array<Complex<Scalar>, 4> beam_functions_series(const Complex<Scalar>& x) {
  const Scalar tol = Tolerances<Scalar>::series_tolerance();
  auto norm2 = [](const Complex<Scalar>& z) { return z.real() * z.real() + z.imag() * z.imag(); };
  std::array<Complex<Scalar>, 4> c{};
  for (int k = 0; k < 4; ++k) {
    // term_n = x^n / (4n+k)!
    Complex<Scalar> term(Scalar(1));
    for (int f = 2; f <= k; ++f) term /= Scalar(f);
    Complex<Scalar> sum = term;
    for (int n = 1; n < 60; ++n) {
      const Scalar m = Scalar(4 * n + k);
      term = x * (Scalar(1) / (m * (m - 1) * (m - 2) * (m - 3))) * term;
      sum += term;
      if (norm2(term) <= tol * tol * norm2(sum)) break;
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

/// The exponential form of one beam's compound at one s, with all that depends on beta alone
/// precomputed (identical beams of a chain share it):
///   C2(T) = exp(rho) C2(Q) W diag(exp(sigma_p beta - rho)) W^{-1} C2(Q)^{-1}
/// (CirculantCompoundBasis; Q = diag(1, kappa, EI kappa^2, EI kappa^3), kappa = beta / L). W and
/// W^{-1} = W^H / 16 are written out: their entries are 0, +-2, +-2i, +-1 +- i and 0, +-1/8,
/// +-i/8, (+-1 +- i)/16, so the products are additions, and the powers of two are folded into
/// the diagonal factors (exact scalings). Only for |beta| >= 1 or so: C2(Q)^{-1} divides by
/// powers of beta.
template <class Scalar>
struct BeamCompound {
  using C = Complex<Scalar>;
  /// exp(sigma_p beta - rho) for sigma = 1+i, 1-i, -1+i, -1-i; 4 exp(-rho) for the two sigma = 0
  C e0, e2, e3, e5;
  Scalar e14_4 = 0;
  /// rho = |Re beta| + |Im beta| = max_p Re(sigma_p beta): the log scale taken out
  Scalar rho = 0;
  /// diagonal of C2(Q)^{-1} / 16 (pairs 2 and 3 share theirs) and of C2(Q), with the factors
  /// 2 and -2i of rows 1 and 4 of W folded in
  C in0, in1, in23, in4, in5, out0, out1, out23, out4, out5;

  BeamCompound() = default;
  BeamCompound(const C& beta, Scalar length, Scalar EI) {
    using std::abs;
    using std::exp;
    const Scalar u = beta.real(), v = beta.imag();
    rho = abs(u) + abs(v);
    // the real part of sigma_p beta - rho is (+-u - |u|) + (+-v - |v|), each bracket 0 or
    // -2|.|: the moduli are products of 1, exp(-2|u|), exp(-2|v|); the phases +-(u+v), +-(u-v)
    const Scalar eu = exp(-abs(u)), ev = exp(-abs(v));
    const Scalar xu = eu * eu, xv = ev * ev;
    const Scalar u_plus = u >= 0 ? Scalar(1) : xu, u_minus = u >= 0 ? xu : Scalar(1);  // exp(+-u - |u|)
    const Scalar v_plus = v >= 0 ? Scalar(1) : xv, v_minus = v >= 0 ? xv : Scalar(1);  // exp(+-v - |v|)
    Scalar ca, sa, cd, sd;
    cos_sin(u + v, ca, sa);
    cos_sin(u - v, cd, sd);
    e0 = C(u_plus * v_minus * ca, u_plus * v_minus * sa);     // sigma = 1+i:  (u - v) + i (u + v)
    e2 = C(u_plus * v_plus * cd, -(u_plus * v_plus * sd));    // sigma = 1-i:  (u + v) - i (u - v)
    e3 = C(u_minus * v_minus * cd, u_minus * v_minus * sd);   // sigma = -1+i: -(u + v) + i (u - v)
    e5 = C(u_minus * v_plus * ca, -(u_minus * v_plus * sa));  // sigma = -1-i: (v - u) - i (u + v)
    e14_4 = Scalar(4) * (eu * ev);                            // sigma = 0:    exp(-rho)

    // the pair products of q are (kappa, EI kappa^2, EI kappa^3, EI kappa^3, EI kappa^4,
    // EI^2 kappa^5); 1/kappa = conj(kappa) / |kappa|^2 (no complex division), and its powers
    // by products, which stay in range as long as those of kappa do
    const C k1 = beta / length;
    const C k2 = mul(k1, k1), k3 = mul(k2, k1), k4 = mul(k2, k2), k5 = mul(k4, k1);
    const C i1 = std::conj(beta) * (length / (u * u + v * v));
    const C i2 = mul(i1, i1), i3 = mul(i2, i1), i4 = mul(i2, i2), i5 = mul(i4, i1);
    const Scalar ie = Scalar(0.0625) / EI;
    in0 = i1 * Scalar(0.0625);
    in1 = i2 * ie;
    in23 = i3 * ie;
    in4 = i4 * ie;
    in5 = i5 * (ie / EI);
    out0 = k1;
    out1 = k2 * (Scalar(2) * EI);
    out23 = k3 * EI;
    out4 = times_i(k4) * (Scalar(-2) * EI);
    out5 = k5 * (EI * EI);
  }

  /// y <- exp(-rho) C2(T) y
  void apply(CompoundVector<Scalar>& y) const {
    // C2(Q)^{-1} / 16; W^{-1} uses y2, y3 only as y2 + y3 and y3 - y2, which share a factor
    const C a0 = mul(y(0), in0), a1 = mul(y(1), in1), a4 = mul(y(4), in4), a5 = mul(y(5), in5);
    const C a_sum = mul(y(2) + y(3), in23), a_diff = mul(y(3) - y(2), in23);
    // 16 W^{-1}, times the exponentials
    const C big_u = times_one_plus_i(a0 - a5), big_v = times_one_minus_i(a_sum);
    const C x = big_u + big_v, iy = times_i(big_u - big_v);
    const C p = Scalar(2) * (times_i(a4) - a1), q = Scalar(2) * (a1 + times_i(a4));
    const C z0 = mul(p - x, e0), z5 = mul(p + x, e5);
    const C z2 = mul(iy - q, e2), z3 = mul(iy + q, e3);
    const C z1 = (a_diff - a0 - a5) * e14_4;            // 2 z1 and 2 z4 of the plain product
    const C z4 = times_i(a0 + a_diff + a5) * e14_4;
    // W, then C2(Q)
    const C n05 = z0 - z5, p05 = z0 + z5, t23 = z2 + z3, d32 = z3 - z2;
    const C g = times_one_plus_i(times_i(n05) - t23), h = times_one_plus_i(times_i(t23) - n05);
    const C w_plus = z1 + times_i(z4), w_minus = z1 - times_i(z4);
    y(0) = mul(g - w_plus, out0);
    y(1) = mul(d32 - p05, out1);
    y(2) = mul(h - w_minus, out23);
    y(3) = mul(h + w_minus, out23);
    y(4) = mul(p05 + d32, out4);
    y(5) = mul(-g - w_plus, out5);
  }
};

}  // namespace flexarm::detail
