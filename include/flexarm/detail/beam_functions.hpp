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

/// Forces the inlining of the small per-evaluation steps of the characteristic function that GCC
/// otherwise calls (a call returns a complex in two registers that the caller stores and reloads
/// as one, a store-forwarding stall). Only for GCC and Clang; elsewhere a plain inline.
#if defined(__GNUC__) || defined(__clang__)
#define FLEXARM_HOT_INLINE inline __attribute__((always_inline))
#else
#define FLEXARM_HOT_INLINE inline
#endif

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
      // the quadrant q = n mod 4 without branches (q is as good as random along a search, and
      // a mispredicted switch cost more than the polynomials): (c, s) = (cr, sr), (-sr, cr),
      // (-cr, -sr), (sr, -cr) for q = 0..3, by an indexed pick and exact sign factors
      const long long q = static_cast<long long>(n) & 3;
      const double pick[2] = {cr, sr};
      const double a = pick[q & 1], b = pick[(q & 1) ^ 1];
      c = a * static_cast<double>(1 - ((q + 1) & 2));
      s = b * static_cast<double>(1 - (q & 2));
      return;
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
  /// kappa = beta / L, 1 / kappa, the beam's EI and 1 / EI
  C kappa, inv_kappa;
  Scalar EI = 1, inv_EI = 1;
  /// after complete(): the diagonals of C2(Q)^{-1} / 16 and of C2(Q) (in_factor, out_factor) as
  /// (re, im) pairs; plain arrays, left unset before complete() (complex members would be
  /// zeroed by every construction, a `rep stos` of 192 bytes)
  Scalar in_parts[12], out_parts[12];
  C in(int p) const { return {in_parts[2 * p], in_parts[2 * p + 1]}; }
  C out(int p) const { return {out_parts[2 * p], out_parts[2 * p + 1]}; }

  BeamCompound() = default;
  /// All the factors (apply, and the terms of BeamCompoundTerms).
  BeamCompound(const C& beta, Scalar length, Scalar stiffness)
      : BeamCompound(beta, beta / length, stiffness, false) {
    complete();
  }
  /// The exponentials, kappa = beta / L and 1 / kappa only (what apply_unit_to_scaled,
  /// apply_scaled, apply_joint_scaled and leave_entry need); complete() adds the diagonals of
  /// C2(Q) and C2(Q)^{-1} that apply_to_scaled and leave use. kappa is passed (the caller has
  /// it as (mu/EI)^(1/4) sqrt(-i s) without a division).
  FLEXARM_HOT_INLINE BeamCompound(const C& beta, const C& kappa_, Scalar EI_, bool /*partial*/)
      : kappa(kappa_), EI(EI_) {
    using std::abs;
    using std::exp;
    const Scalar u = beta.real(), v = beta.imag();
    rho = abs(u) + abs(v);
    // the real part of sigma_p beta - rho is (+-u - |u|) + (+-v - |v|), each bracket 0 or
    // -2|.|: the moduli are products of 1, exp(-2|u|), exp(-2|v|); the phases +-(u+v), +-(u-v).
    // On the imaginary axis of s beta is real (v = 0): one exp and one sincos
    const Scalar eu = exp(-abs(u)), ev = v == Scalar(0) ? Scalar(1) : exp(-abs(v));
    const Scalar xu = eu * eu, xv = ev * ev;
    const Scalar u_plus = u >= 0 ? Scalar(1) : xu, u_minus = u >= 0 ? xu : Scalar(1);  // exp(+-u - |u|)
    const Scalar v_plus = v >= 0 ? Scalar(1) : xv, v_minus = v >= 0 ? xv : Scalar(1);  // exp(+-v - |v|)
    Scalar ca, sa, cd, sd;
    cos_sin(u + v, ca, sa);
    if (v == Scalar(0)) {
      cd = ca;
      sd = sa;
    } else {
      cos_sin(u - v, cd, sd);
    }
    e0 = C(u_plus * v_minus * ca, u_plus * v_minus * sa);     // sigma = 1+i:  (u - v) + i (u + v)
    e2 = C(u_plus * v_plus * cd, -(u_plus * v_plus * sd));    // sigma = 1-i:  (u + v) - i (u - v)
    e3 = C(u_minus * v_minus * cd, u_minus * v_minus * sd);   // sigma = -1+i: -(u + v) + i (u - v)
    e5 = C(u_minus * v_plus * ca, -(u_minus * v_plus * sa));  // sigma = -1-i: (v - u) - i (u + v)
    e14_4 = Scalar(4) * (eu * ev);                            // sigma = 0:    exp(-rho)
    // 1/kappa = conj(kappa) / |kappa|^2 (no complex division)
    inv_kappa = std::conj(kappa) * (Scalar(1) / (kappa.real() * kappa.real() + kappa.imag() * kappa.imag()));
    inv_EI = Scalar(1) / EI;
    const C ei_kappa = kappa * EI;
    joint01 = ei_kappa * Scalar(2);
    joint45 = times_i(ei_kappa) * Scalar(0.5);
  }

  /// The diagonals of C2(Q)^{-1} / 16 and C2(Q) for every pair (in0..out5).
  void complete() {
    for (int p = 0; p < 6; ++p) {
      const C a = in_factor(p), b = out_factor(p);
      in_parts[2 * p] = a.real();
      in_parts[2 * p + 1] = a.imag();
      out_parts[2 * p] = b.real();
      out_parts[2 * p + 1] = b.imag();
    }
  }

  /// Entry p of the diagonal of C2(Q)^{-1} / 16 (pairs 2 and 3 share theirs): the pair products
  /// of q are (kappa, EI kappa^2, EI kappa^3, EI kappa^3, EI kappa^4, EI^2 kappa^5); the powers
  /// by products, which stay in range as long as those of kappa do.
  C in_factor(int p) const {
    const Scalar ie = Scalar(0.0625) * inv_EI;
    const C i2 = mul(inv_kappa, inv_kappa);
    switch (p) {
      case 0: return inv_kappa * Scalar(0.0625);
      case 1: return i2 * ie;
      case 2:
      case 3: return mul(i2, inv_kappa) * ie;
      case 4: return mul(i2, i2) * ie;
      default: return mul(mul(i2, i2), inv_kappa) * (ie * inv_EI);
    }
  }
  /// Entry p of the diagonal of C2(Q), with the factors 2 and -2i of rows 1 and 4 of W folded in.
  C out_factor(int p) const {
    const C k2 = mul(kappa, kappa);
    switch (p) {
      case 0: return kappa;
      case 1: return k2 * (Scalar(2) * EI);
      case 2:
      case 3: return mul(k2, kappa) * EI;
      case 4: return times_i(mul(k2, k2)) * (Scalar(-2) * EI);
      default: return mul(mul(k2, k2), kappa) * (EI * EI);
    }
  }

  /// y <- exp(-rho) C2(T) y
  void apply(CompoundVector<Scalar>& y) const {
    apply_to_scaled(y);
    leave(y);
  }

  /// The scaled coordinates of the exponential form: y = C2(Q) r with the factors 2 and -2i of
  /// rows 1 and 4 of W folded in (out0..out5). Consecutive elements that act simply on r
  /// (an identical beam, a joint) keep the vector in these coordinates, which saves the two
  /// diagonal scalings C2(Q) and C2(Q)^{-1} between them (12 complex products per element).
  ///
  /// y <- r of exp(-rho) C2(T) y: apply() without the final scaling by C2(Q).
  void apply_to_scaled(CompoundVector<Scalar>& y) const {
    // C2(Q)^{-1} / 16; W^{-1} uses y2, y3 only as y2 + y3 and y3 - y2, which share a factor
    const C in23 = in(2);
    core(y, mul(y(0), in(0)), mul(y(1), in(1)), mul(y(2) + y(3), in23), mul(y(3) - y(2), in23), mul(y(4), in(4)),
         mul(y(5), in(5)));
  }

  /// y = e_p (the left end's unit vector) -> r of exp(-rho) C2(T) e_p: one factor of
  /// C2(Q)^{-1} instead of six (no complete() needed).
  void apply_unit_to_scaled(int p, CompoundVector<Scalar>& r) const {
    const C f = in_factor(p), zero(Scalar(0), Scalar(0));
    core(r, p == 0 ? f : zero, p == 1 ? f : zero, p == 2 || p == 3 ? f : zero, p == 2 ? -f : p == 3 ? f : zero,
         p == 4 ? f : zero, p == 5 ? f : zero);
  }

  /// r <- r' of the same beam applied once more: C2(Q)^{-1} C2(Q) / 16 with the folded factors
  /// is diag(1, 2, 1, 1, -2i, 1) / 16, exact (powers of two), so no product by the powers of
  /// kappa is needed.
  void apply_scaled(CompoundVector<Scalar>& r) const {
    const Scalar sixteenth = Scalar(0.0625), eighth = Scalar(0.125);
    core(r, r(0) * sixteenth, r(1) * eighth, (r(2) + r(3)) * sixteenth, (r(3) - r(2)) * sixteenth,
         times_i(r(4)) * (-eighth), r(5) * sixteenth);
  }

  /// y <- C2(Q) r (the scaling apply_to_scaled leaves out; after complete()).
  void leave(CompoundVector<Scalar>& r) const {
    for (int p = 0; p < 6; ++p) r(p) = mul(r(p), out(p));
  }

  /// Entry p of C2(Q) r alone (no complete() needed).
  FLEXARM_HOT_INLINE C leave_entry(const CompoundVector<Scalar>& r, int p) const {
    // constant indices, each entry read by its parts
    switch (p) {
      case 0: return mul(C(r(0).real(), r(0).imag()), out_factor(0));
      case 1: return mul(C(r(1).real(), r(1).imag()), out_factor(1));
      case 2: return mul(C(r(2).real(), r(2).imag()), out_factor(2));
      case 3: return mul(C(r(3).real(), r(3).imag()), out_factor(3));
      case 4: return mul(C(r(4).real(), r(4).imag()), out_factor(4));
      default: return mul(C(r(5).real(), r(5).imag()), out_factor(5));
    }
  }

  /// A rotary joint's k_eff C2(T_joint) = k_eff I + N (BasicRotaryJoint::apply_compound: y0 += y1,
  /// y4 += y5 after the scaling by k_eff) in the scaled coordinates: N becomes
  /// r0 += (out1 / out0) r1, r4 += (out5 / out4) r5, with out1 / out0 = 2 EI kappa and
  /// out5 / out4 = (i / 2) EI kappa.
  void apply_joint_scaled(const C& k, CompoundVector<Scalar>& r) const {
    const Scalar kr = k.real(), ki = k.imag();
    const C r1 = r(1), r5 = r(5);
    if (ki == Scalar(0)) {  // no damping: a real scaling, as in BasicRotaryJoint::apply_compound
      for (int p = 0; p < 6; ++p) r(p) *= kr;
    } else {
      for (int p = 0; p < 6; ++p) r(p) = C(kr * r(p).real() - ki * r(p).imag(), kr * r(p).imag() + ki * r(p).real());
    }
    r(0) += mul(joint01, r1);
    r(4) += mul(joint45, r5);
  }

  /// 2 EI kappa and (i / 2) EI kappa (apply_joint_scaled)
  C joint01, joint45;

 private:
  /// 16 W^{-1} C2(Q)^{-1} y = (a0, a1, a_sum, a_diff, a4, a5) -> exp(-rho) times the exponentials,
  /// then W without C2(Q), into r.
  FLEXARM_HOT_INLINE void core(CompoundVector<Scalar>& r, const C& a0, const C& a1, const C& a_sum, const C& a_diff, const C& a4,
            const C& a5) const {
    const C big_u = times_one_plus_i(a0 - a5), big_v = times_one_minus_i(a_sum);
    const C x = big_u + big_v, iy = times_i(big_u - big_v);
    const C p = Scalar(2) * (times_i(a4) - a1), q = Scalar(2) * (a1 + times_i(a4));
    const C z0 = mul(p - x, e0), z5 = mul(p + x, e5);
    const C z2 = mul(iy - q, e2), z3 = mul(iy + q, e3);
    const C z1 = (a_diff - a0 - a5) * e14_4;  // 2 z1 and 2 z4 of the plain product
    const C z4 = times_i(a0 + a_diff + a5) * e14_4;
    // W
    const C n05 = z0 - z5, p05 = z0 + z5, t23 = z2 + z3, d32 = z3 - z2;
    const C g = times_one_plus_i(times_i(n05) - t23), h = times_one_plus_i(times_i(t23) - n05);
    const C w_plus = z1 + times_i(z4), w_minus = z1 - times_i(z4);
    r(0) = g - w_plus;
    r(1) = d32 - p05;
    r(2) = h - w_minus;
    r(3) = h + w_minus;
    r(4) = p05 + d32;
    r(5) = -g - w_plus;
  }
};

}  // namespace flexarm::detail
