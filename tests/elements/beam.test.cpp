// SPDX-License-Identifier: MIT
// Truth tests of the exact beam element (sec. 3.2): the beam functions C0..C3, the transfer
// matrix and its compound, against long-double closed forms, the matrix exponential of the
// paper's state equation, and the group properties every transfer matrix must have.
#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <initializer_list>
#include <limits>
#include <vector>

#include <unsupported/Eigen/MatrixFunctions>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/detail/beam_functions.hpp"
#include "flexarm/elements/beam.hpp"
#include "flexarm/roots/muller.hpp"
#include "support/reference_roots.hpp"

using namespace flexarm;
using flexarm_test::ComplexL;
using flexarm_test::Real;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Closed forms of sec. 3.2 in long double: C0 = (cosh b + cos b)/2, C1 = (sinh b + sin b)/(2b),
// C2 = (cosh b - cos b)/(2b^2), C3 = (sinh b - sin b)/(2b^3). Written here, not taken from the
// library. For 0.2 <= |b| <= 1.5 the cancellation in C3 costs a factor ~3/|b|^2 <= 75 of the
// long-double epsilon 1.1e-19, i.e. < 1e-17: far below double rounding.
std::array<ComplexL, 4> closed_forms_ld(ComplexL b) {
  const ComplexL ch = std::cosh(b), sh = std::sinh(b), c = std::cos(b), s = std::sin(b);
  return {(ch + c) / 2.0L, (sh + s) / (2.0L * b), (ch - c) / (2.0L * b * b), (sh - s) / (2.0L * b * b * b)};
}

ComplexL to_ld(complex z) { return {z.real(), z.imag()}; }

// The paper's state equation d/dz x = A x (sec. 3.2, with s^2 = -omega^2): x = [-w, psi, M, V].
// With Kelvin-Voigt damping time c the moment is EI (w'' + c dw''/dt): psi' = M / (EI (1 + c s)).
Eigen::Matrix<ComplexL, 4, 4> state_matrix(ComplexL s, Real EI, Real mu, Real c = 0) {
  Eigen::Matrix<ComplexL, 4, 4> a = Eigen::Matrix<ComplexL, 4, 4>::Zero();
  a(0, 1) = 1;
  a(1, 2) = 1.0L / (EI * (1.0L + c * s));
  a(2, 3) = 1;
  a(3, 0) = -mu * s * s;
  return a;
}

// T = expm(A L) in long double, an independent route to the transfer matrix. A is balanced
// first by the real diagonal D = diag(1, k, EI k^2, EI k^3), k = |s|^(1/2) (mu/EI)^(1/4) (the
// standard diagonal balancing, so that Pade scaling-and-squaring sees entries of one size).
Eigen::Matrix<ComplexL, 4, 4> expm_transfer_matrix(ComplexL s, Real L, Real EI, Real mu, Real c = 0) {
  const Real k = std::max(Real(1e-3), std::sqrt(std::abs(s)) * std::pow(mu / EI, Real(0.25)));
  const Eigen::Matrix<ComplexL, 4, 1> d(1, k, EI * k * k, EI * k * k * k);
  const Eigen::Matrix<ComplexL, 4, 4> a = state_matrix(s, EI, mu, c);
  Eigen::Matrix<ComplexL, 4, 4> b = d.asDiagonal() * a * d.cwiseInverse().asDiagonal();
  Eigen::Matrix<ComplexL, 4, 4> e = (b * ComplexL(L)).exp();
  return d.cwiseInverse().asDiagonal() * e * d.asDiagonal();
}

template <class M>
double rel_norm_diff(const M& a, const M& b) {
  return static_cast<double>((a - b).norm() / b.norm());
}

// s values of assorted directions: lightly damped, overdamped, unstable, on both axes.
std::vector<complex> sample_s(double magnitude) {
  std::vector<complex> out;
  for (double angle : {0.5, 0.51, 0.6, 0.75, 0.97, 1.0, 1.2, 1.5, -0.5, -0.9}) {  // in units of pi
    out.push_back(std::polar(magnitude, angle * 3.14159265358979323846));
  }
  return out;
}

// The worst difference of transfer_matrix from expm(A L) (expm_transfer_matrix, c the beam's
// damping time) over sample_s at each magnitude, compared in the balanced basis, where all
// entries are of one size.
double worst_expm_difference(const Beam& beam, std::initializer_list<double> magnitudes) {
  const Real L = beam.length, EI = beam.EI, mu = beam.mu, c = beam.damping_time;
  double worst = 0;
  for (double magnitude : magnitudes) {
    for (const complex s : sample_s(magnitude)) {
      const auto t = beam.transfer_matrix(s).cast<ComplexL>().eval();
      const auto ref = expm_transfer_matrix(to_ld(s), L, EI, mu, c);
      const Real k = std::max(Real(1e-3), std::sqrt(std::abs(to_ld(s))) * std::pow(mu / EI, Real(0.25)));
      const Eigen::Matrix<ComplexL, 4, 1> d(1, k, EI * k * k, EI * k * k * k);
      const auto tb = (d.asDiagonal() * t * d.cwiseInverse().asDiagonal()).eval();
      const auto rb = (d.asDiagonal() * ref * d.cwiseInverse().asDiagonal()).eval();
      worst = std::max(worst, rel_norm_diff(tb, rb));
    }
  }
  return worst;
}

// The worst difference of apply_compound from compound2 of the long-double T (the direct
// definition, 2x2 minors) over sample_s at each magnitude, on start vectors that exercise every
// column.
double worst_compound_difference(const Beam& beam, std::initializer_list<double> magnitudes) {
  BasicBeam<Real> beam_ld{beam.length, beam.EI, beam.mu};
  beam_ld.damping_time = beam.damping_time;
  double worst = 0;
  for (double magnitude : magnitudes) {
    for (const complex s : sample_s(magnitude)) {
      for (int p = 0; p < 6; ++p) {
        CompoundVector<double> y = CompoundVector<double>::Zero();
        y(p) = 1;
        y(5 - p) = complex(0.25, -0.5);  // a mixed start vector exercises every column
        CompoundVector<Real> y_ld = y.cast<ComplexL>();
        const double log_scale = beam.apply_compound(s, y);
        const auto ref = (detail::compound2(beam_ld.transfer_matrix(to_ld(s))) * y_ld).eval();
        const auto got = (y.cast<ComplexL>() * std::exp(Real(log_scale))).eval();
        worst = std::max(worst, rel_norm_diff(got, ref));
      }
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("beam functions: the power series matches the long-double closed forms at moderate beta",
          "[elements][beam]") {
  double worst = 0;
  for (double r : {0.2, 0.5, 0.9, 1.2, 1.5}) {
    for (int k = 0; k < 16; ++k) {
      const complex beta = std::polar(r, 2 * 3.14159265358979323846 * (k + 0.3) / 16);
      // x = beta^4 rounded once; the reference is evaluated at a beta whose fourth power is
      // that same x (to long-double rounding), so both sides see one argument.
      const complex x = beta * beta * beta * beta;
      const ComplexL beta_ld = std::pow(to_ld(x), 0.25L);
      const auto series = detail::beam_functions_series(x);
      const auto ref = closed_forms_ld(beta_ld);
      for (int i = 0; i < 4; ++i) {
        const double err = static_cast<double>(std::abs(to_ld(series[static_cast<std::size_t>(i)]) -
                                                        ref[static_cast<std::size_t>(i)]) /
                                               std::abs(ref[static_cast<std::size_t>(i)]));
        worst = std::max(worst, err);
      }
    }
  }
  INFO("worst relative error " << worst);
  // The series has at most ~10 terms, each rounded once, with |x| <= 5.1 < 4! so the terms
  // decrease from the first and there is no cancellation: a few epsilon. 8 eps = 1.8e-15.
  CHECK(worst <= 8 * kEps);
}

TEST_CASE("beam functions: near beta = 0 the series is right where the closed form is not", "[elements][beam]") {
  const double beta = 1e-5;
  const complex x(beta * beta * beta * beta, 0);
  const auto series = detail::beam_functions_series(x);
  const auto series_ld = detail::beam_functions_series(to_ld(x));
  // Independent reference: the first terms of C_k = sum x^n / (4n + k)!, exact to far below
  // rounding at x = 1e-20 (the next term is ~x^2 / 8! ~ 1e-45).
  const std::array<Real, 4> taylor{1 + 1e-20L / 24, 1 + 1e-20L / 120, 0.5L + 1e-20L / 720, 1.0L / 6 + 1e-20L / 5040};
  for (int k = 0; k < 4; ++k) {
    const auto i = static_cast<std::size_t>(k);
    INFO("C" << k);
    // 2 eps: the double series at x = 1e-20 is the rounded first term (1, 1/2, 1/6 are
    // correctly rounded or exact) plus a negligible correction.
    CHECK(std::abs(to_ld(series[i]) - ComplexL(taylor[i])) <= 2 * kEps * std::abs(taylor[i]));
    // long-double series against the explicit Taylor terms: long-double rounding (1e-19) x 4
    CHECK(std::abs(series_ld[i] - ComplexL(taylor[i])) <= 4e-19L * std::abs(taylor[i]));
  }
  // The trap the series avoids: the double closed form of C3 = (sinh b - sin b) / (2 b^3) at
  // b = 1e-5 subtracts two numbers ~1e-5 to get ~1.7e-16, so the ~1e-21 rounding of sinh b
  // becomes a relative error of ~1e-6 (3.7e-6 with glibc). The check asks only for > 1e-9,
  // far above what the series achieves (above), to document that the closed form is unusable.
  const auto closed = detail::beam_functions_closed(complex(beta, 0));
  const double closed_err = std::abs(closed[3] - static_cast<double>(taylor[3])) / static_cast<double>(taylor[3]);
  INFO("closed-form C3 relative error at beta = 1e-5: " << closed_err);
  CHECK(closed_err > 1e-9);
}

TEST_CASE("beam functions at s = 0 are exactly 1, 1, 1/2, 1/6 and T(0) is the static beam", "[elements][beam]") {
  const auto c = detail::beam_functions_series(complex(0));
  CHECK(c[0] == complex(1));
  CHECK(c[1] == complex(1));
  CHECK(c[2] == complex(0.5));
  CHECK(c[3] == complex(1.0 / 6.0));
  // Statics of a beam (the s = 0 solution of the state equation, integrated by hand):
  // -w(L) = -w + L psi + L^2 M / (2 EI) + L^3 V / (6 EI), psi(L) = psi + L M / EI + L^2 V / (2 EI),
  // M(L) = M + L V, V(L) = V. Entries are products of at most three roundings: 4 eps relative.
  const double L = 1.7, EI = 2.3, mu = 0.6;
  const auto t = Beam{L, EI, mu}.transfer_matrix(complex(0));
  Eigen::Matrix4d expected;
  expected << 1, L, L * L / (2 * EI), L * L * L / (6 * EI),  //
      0, 1, L / EI, L * L / (2 * EI),                        //
      0, 0, 1, L,                                           //
      0, 0, 0, 1;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      INFO("T(" << i << "," << j << ")");
      CHECK(std::abs(t(i, j) - expected(i, j)) <= 4 * kEps * std::abs(expected(i, j)));
    }
}

TEST_CASE("beam transfer matrix equals expm(A L) of the paper's state equation", "[elements][beam]") {
  // Covers both branches of transfer_matrix (series for |beta| <= 1.5, closed forms above).
  // |beta| stays below 3 here: beyond that the long-double scaling-and-squaring of expm itself
  // loses digits (1e-12 at |beta| ~ 6, measured against the library's long-double T and an
  // own Taylor expm), and the closed forms are the same analytic expressions there anyway.
  const Beam beam{1.3, 0.7, 2.1};
  const double worst = worst_expm_difference(beam, {0.05, 0.5, 1.0, 1.4, 1.6, 2.2, 3.0});
  INFO("worst balanced relative difference " << worst);
  // |beta| <= 3, entries ~cosh 3 = 10 in the balanced basis: the closed forms and the series
  // round each entry to a few eps, the rounding of beta (eps |beta|) moves them a little more;
  // expm in long double is good to ~1e-17 here. 1e-14 is ~45 eps, a margin over the observed
  // ~4 eps.
  CHECK(worst <= 1e-14);
}

TEMPLATE_TEST_CASE("beam transfer matrices compose: T(L1 + L2) = T(L2) T(L1)", "[elements][beam]", double, long double) {
  using S = TestType;
  const BasicBeam<S> beam{S(2), S(1.5), S(0.8)};
  double worst = 0;
  // piece lengths that put one, both or neither piece on the series branch
  for (const auto& [l1d, l2d] : {std::pair{0.3, 1.7}, std::pair{1.0, 1.0}, std::pair{0.05, 0.9}, std::pair{1.9, 0.1}}) {
    const S l1 = S(l1d), l2 = S(l2d);
    for (double magnitude : {0.1, 2.0, 6.0, 20.0}) {
      for (const complex sd : sample_s(magnitude)) {
        const Complex<S> s(S(sd.real()), S(sd.imag()));
        const auto whole = beam.piece_transfer_matrix(s, l1 + l2);
        const auto product = (beam.piece_transfer_matrix(s, l2) * beam.piece_transfer_matrix(s, l1)).eval();
        // normalised by the product of the factors' norms: the rounding of a product is
        // bounded by that, not by the norm of the result (entries may cancel)
        const double err = static_cast<double>((whole - product).norm() /
                                               (beam.piece_transfer_matrix(s, l2).norm() * beam.piece_transfer_matrix(s, l1).norm()));
        worst = std::max(worst, err);
      }
    }
  }
  // The bound 1e-13 in double = 450 eps; with |beta| up to ~7, each entry carries
  // ~|beta| eps from the rounding of beta (and l1 + l2 one rounding), ~1e-15, so 450 eps of
  // the scalar is a wide margin in either: nothing here but the scalar's own rounding.
  const double bound = 450 * static_cast<double>(std::numeric_limits<S>::epsilon());
  INFO("worst relative difference " << worst << ", bound " << bound);
  CHECK(worst <= bound);
}

TEMPLATE_TEST_CASE("beam transfer matrices are unimodular and symplectic", "[elements][beam]", double, long double) {
  using S = TestType;
  // T^T J T = J, J = antidiag(1, -1, 1, -1): J A is symmetric for the state matrix A of sec. 3.2
  // (the property behind the paper's "symmetry about the cross diagonal"), so exp(A L) preserves
  // J. Its determinant is 1 (trace A = 0).
  Eigen::Matrix<Complex<S>, 4, 4> j = Eigen::Matrix<Complex<S>, 4, 4>::Zero();
  j(0, 3) = 1;
  j(1, 2) = -1;
  j(2, 1) = 1;
  j(3, 0) = -1;
  const BasicBeam<S> beam{S(1.2), S(0.9), S(1.7)};
  double worst_det = 0, worst_symplectic = 0;
  for (double magnitude : {0.01, 1.0, 2.0, 5.0, 12.0}) {
    for (const complex sd : sample_s(magnitude)) {
      const Complex<S> s(S(sd.real()), S(sd.imag()));
      const auto t = beam.transfer_matrix(s);
      // Hadamard's bound |det| <= prod of column norms sets the scale of the rounding of det
      S hadamard = 1;
      for (int c = 0; c < 4; ++c) hadamard *= t.col(c).norm();
      worst_det = std::max(worst_det, static_cast<double>(std::abs(t.determinant() - S(1)) / hadamard));
      worst_symplectic = std::max(worst_symplectic, static_cast<double>((t.transpose() * j * t - j).norm() / (t.norm() * t.norm())));
    }
  }
  // A 4x4 LU determinant and a 4x4 triple product: each a sum of a few dozen rounded terms
  // bounded by those scales, with entries themselves ~|beta| eps off; 1e-14 ~ 45 eps in
  // double, and the same 45 eps of the scalar in long double (only its rounding enters).
  const double bound = 45 * static_cast<double>(std::numeric_limits<S>::epsilon());
  INFO("det: worst |det T - 1| / prod |col| = " << worst_det << "; symplectic: " << worst_symplectic << ", bound " << bound);
  CHECK(worst_det <= bound);
  CHECK(worst_symplectic <= bound);
}

TEST_CASE("beam compound: the exponential form equals the minors of T computed in long double", "[elements][beam]") {
  // apply_compound builds C2(T) from exp((+-1 +- i) beta) and rescales; compound2 of T in long
  // double is the direct definition (2x2 minors). The minors are differences of products of
  // entries ~cosh|beta| that cancel down to ~cosh|beta|, so the long-double reference is good
  // to ~eps_ld e^|beta| relative; here |beta| <= 8.2, i.e. ~4e-16: a valid reference.
  const double worst = worst_compound_difference(Beam{0.9, 1.6, 0.5}, {2.0, 10.0, 40.0, 100.0, 150.0});
  INFO("worst relative difference " << worst);
  // The exponential form rounds each exp to ~|beta| eps (~2e-15 at |beta| = 8) and mixes them
  // through the exact 6x6 bases W, W^-1 and the scalings Q; 1e-13 is a margin of ~30 over the
  // observed 3e-15 and covers the reference's own ~4e-16.
  CHECK(worst <= 1e-13);
}

TEST_CASE("damped beam (Kelvin-Voigt): the transfer matrix equals expm(A L) with EI (1 + c s)", "[elements][beam][damped]") {
  // An independent route: the state equation with psi' = M / (EI (1 + c s)), exponentiated in
  // long double, against T = D T_EI D^-1 of piece_transfer_matrix (the undamped form at the
  // damped beta^4, D = diag(1, 1, 1 + c s, 1 + c s)). c = 0.05 puts the singularity at s = -20;
  // |s| <= 3 keeps |1 + c s| >= 0.85 and |beta| below 3 (the expm reference's range, above).
  Beam beam{1.3, 0.7, 2.1};
  beam.damping_time = 0.05;
  const double worst = worst_expm_difference(beam, {0.05, 0.5, 1.0, 1.4, 1.6, 2.2, 3.0});
  INFO("worst balanced relative difference " << worst);
  // as the undamped test: a few eps per entry, 1 + c s adds one rounding; 1e-14 is the same margin
  CHECK(worst <= 1e-14);
}

TEST_CASE("damped beam (Kelvin-Voigt): the compound equals the minors of T computed in long double", "[elements][beam][damped]") {
  // The exponential form of the compound between the scalings by 1 + c s (apply_compound), and
  // the series form at small |beta|, against compound2 of the long-double T (itself checked
  // against expm above). c = 0.004: the singularity at s = -250, |s| <= 100 keeps |1 + c s|
  // >= 0.6; |beta| up to 6.5, where the long-double minors are good to ~4e-17.
  Beam beam{0.9, 1.6, 0.5};
  beam.damping_time = 0.004;
  const double worst = worst_compound_difference(beam, {0.5, 2.0, 10.0, 40.0, 100.0});
  INFO("worst relative difference " << worst);
  // as the undamped compound (1e-13, observed 3e-15 there): the scalings by 1 + c s are exact up
  // to one rounding each
  CHECK(worst <= 1e-13);
}

TEST_CASE("damped beam: a negative or non-finite damping time is refused, naming the field", "[elements][beam][damped]") {
  using Catch::Matchers::StartsWith;
  for (const double c : {-1e-3, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Beam beam{1.0, 1.0, 1.0};
    beam.damping_time = c;
    INFO("damping_time " << c);
    CHECK_THROWS_WITH(beam.validate("/chain/0"), StartsWith("/chain/0/damping_time: "));
  }
  Beam zero{1.0, 1.0, 1.0};
  CHECK_NOTHROW(zero.validate("/chain/0"));
}

TEST_CASE("large |beta| (~800): characteristic stays finite, is right, and its roots are right", "[elements][beam]") {
  // cosh(800) ~ 1e347 overflows double (limit ~1e308), so the plain transfer matrix is inf
  // there; the compound form carries the growth in log_scale.
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  {
    // s = i 800^2: beta = sqrt(-i s) = 800 exactly (sqrt of an exact square)
    const complex s(0, 640000);
    const auto t = Beam{1.0, 1.0, 1.0}.transfer_matrix(s);
    CHECK_FALSE(std::isfinite(std::abs(t(0, 0))));  // documents the overflow of the plain form
    const auto d = characteristic(beam, s);
    REQUIRE(std::isfinite(std::abs(d.value.mantissa)));
    REQUIRE(std::isfinite(d.value.log_scale));
    // D = det P_h = (1 + cosh b cos b) / 2 for a clamped-free beam (see characteristic.test.cpp),
    // finite in long double (max ~1e4932)
    const Real b = 800;
    const Real expected_log = std::log(std::abs((1 + std::cosh(b) * std::cos(b)) / 2));
    INFO("log_scale " << d.value.log_scale << ", log|D| " << d.value.log_abs() << ", expected " << static_cast<double>(expected_log));
    // log_scale is of the order of beta (the growth exp(|Re b| + |Im b|) is what it absorbs)
    CHECK(d.value.log_scale > 700);
    CHECK(d.value.log_scale < 900);
    // log|D| to 1e-12 relative: the value itself is checked to |beta| eps below
    CHECK(std::abs(d.value.log_abs() - static_cast<double>(expected_log)) <= 1e-12 * static_cast<double>(expected_log));
  }
  {
    // complex s with beta = 800 (1 + 0.01 i): beta^2 = 639936 + 12800 i exactly, s = i beta^2
    const complex s(-12800, 639936);
    const auto d = characteristic(beam, s);
    REQUIRE(std::isfinite(std::abs(d.value.mantissa)));
    const ComplexL b(800, 8);
    const ComplexL expected = (1.0L + std::cosh(b) * std::cos(b)) / 2.0L;
    const ComplexL got = to_ld(d.value.mantissa) * std::exp(Real(d.value.log_scale));
    const double err = static_cast<double>(std::abs(got - expected) / std::abs(expected));
    INFO("relative error of D at beta = 800 (1 + 0.01 i): " << err);
    // D ~ cosh(b) cos(b) has condition ~|b| with respect to b, and b = sqrt(-i s) carries one
    // rounding: |b| eps ~ 1.8e-13; 1e-11 leaves a margin of ~50.
    CHECK(err <= 1e-11);
  }
  // roots near beta = 800: modes n = 254, 255, 256 of the cantilever, b ~ (n - 1/2) pi
  for (int n : {254, 255, 256}) {
    const Real guess = (n - 0.5L) * flexarm_test::kPi;
    const Real b = flexarm_test::bracketed_newton(flexarm_test::frequency_equation::clamped_free, guess - 0.5L, guess + 0.5L);
    const double omega = static_cast<double>(b * b);
    const double spacing = 2 * static_cast<double>(b) * 3.14159265358979323846;  // d(omega)/dn
    auto f = [&](const complex& s) { return characteristic(beam, s).value; };
    // seeds a tenth of the mode spacing off the root
    const auto r = muller<double>(f, complex(0, omega - 0.1 * spacing), complex(0, omega + 0.1 * spacing),
                                  complex(0, omega + 0.05 * spacing));
    REQUIRE(r.status == Status::converged);
    const double err = std::abs(r.root - complex(0, omega)) / omega;
    INFO("mode " << n << " (beta " << static_cast<double>(b) << "): relative error " << err);
    // the closed-form bound
    CHECK(err <= 1e-10);
  }
}

TEST_CASE("beam validation rejects parameters whose combinations leave the range of a double", "[elements][beam]") {
  using Catch::Matchers::StartsWith;
  const std::string out_of_scale = "/chain/0: length, EI and mu are out of scale: ";
  // each positive, but mu/EI overflows: the root search seeded at omega = 0 and never ended
  CHECK_THROWS_WITH(Beam({1.0, 1e-300, 1e300}).validate("/chain/0"), StartsWith(out_of_scale + "mu/EI = inf"));
  // subnormal parameters: L^2/EI underflows to 0 (the search seeded at omega = inf)
  CHECK_THROWS_WITH(Beam({5e-324, 5e-324, 5e-324}).validate("/chain/0"), StartsWith(out_of_scale));
  // L^4 overflows although the frequency scale alone would be fine
  CHECK_THROWS_WITH(Beam({1e90, 1e200, 1e20}).validate("/chain/0"), StartsWith(out_of_scale));
  // representable, but beyond the 1e+-100 rad/s of max_frequency_decades
  CHECK_THROWS_WITH(Beam({1e-60, 1.0, 1.0}).validate("/chain/0"),
                    StartsWith(out_of_scale + "the frequency scale sqrt(EI/(mu L^4)) = 1e+120 rad/s"));
  CHECK_THROWS_WITH(Beam({1e60, 1.0, 1.0}).validate("/chain/0"), StartsWith(out_of_scale));
  // inside the range (sqrt(EI/(mu L^4)) = 1e+-98) and ordinary SI beams pass
  CHECK_NOTHROW(Beam({1e-49, 1.0, 1.0}).validate("/chain/0"));
  CHECK_NOTHROW(Beam({1e49, 1.0, 1.0}).validate("/chain/0"));
  CHECK_NOTHROW(Beam({2.0, 2.1e11 * 8.3e-9, 7850 * 1.0e-3}).validate("/chain/0"));  // a steel tube
}
