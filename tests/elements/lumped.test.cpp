// SPDX-License-Identifier: MIT
// Truth tests of the lumped elements (point mass, rotary joint, ground spring, rigid link, rigid
// body): group properties of their transfer matrices, and the eigenvalues of small lumped
// systems against their equations of motion written by hand (which fixes every sign).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/roots/argument_principle.hpp"
#include "flexarm/roots/muller.hpp"
#include "flexarm/roots/search.hpp"
#include "support/reference_roots.hpp"

using namespace flexarm;
using flexarm_test::Real;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<complex> sample_s() {
  return {complex(0, 1), complex(-0.3, 2.5), complex(1.7, -0.4), complex(-4, 0), complex(0.2, 9), complex(-12, -30)};
}

Eigen::Matrix<complex, 4, 4> symplectic_form() {
  Eigen::Matrix<complex, 4, 4> j = Eigen::Matrix<complex, 4, 4>::Zero();
  j(0, 3) = 1;
  j(1, 2) = -1;
  j(2, 1) = 1;
  j(3, 0) = -1;
  return j;
}

// Roots of a s^2 + b s + c = 0 (real coefficients), smaller |s| first, conjugates with the
// negative imaginary part first: the order find_eigenvalues reports.
std::vector<complex> quadratic_roots(double a, double b, double c) {
  const complex disc = std::sqrt(complex(b * b - 4 * a * c));
  // cancellation-free pair: q = -(b + sign(b) sqrt(disc)) / 2, roots q / a and c / q
  const complex q = -0.5 * (b + (b >= 0 ? disc : -disc));
  std::vector<complex> r{q / a, c / q};
  std::sort(r.begin(), r.end(), [](const complex& x, const complex& y) {
    return std::abs(x) != std::abs(y) ? std::abs(x) < std::abs(y) : x.imag() < y.imag();
  });
  if (std::abs(std::abs(r[0]) - std::abs(r[1])) < 1e-14 * std::abs(r[0]) && r[0].imag() > r[1].imag())
    std::swap(r[0], r[1]);
  return r;
}

// The two roots of a lumped system whose characteristic function is a quadratic. Chains
// without beams have finitely many roots, which find_eigenvalues cannot certify (it needs an
// (N+1)-th root to place its contour; see the known-issue case at the end), so the check here
// is direct: the argument principle counts exactly 2 zeros of D in a disc 10x wider than the
// roots, and Muller, started 30% away, converges onto each expected root.
// Returns the worst relative error.
double check_two_roots(const Chain& chain, const std::vector<complex>& expected) {
  auto d = [&](const complex& s) { return characteristic(chain, s).value; };
  const double radius = 10 * std::max(std::abs(expected[0]), std::abs(expected[1]));
  const auto counted = count_roots_in_disc<double>(d, complex(0), radius, false);
  REQUIRE(counted.status == Status::converged);
  CHECK(counted.count == 2);
  double worst = 0;
  for (const complex& r : expected) {
    const double h = 0.3 * std::abs(r);
    const auto m = muller<double>(d, r + complex(h, 0), r + complex(0, h), r + complex(-h, -h) * 0.5);
    INFO("expected " << r << ", Muller " << m.root << " (" << to_string(m.status) << ")");
    REQUIRE(m.status == Status::converged);
    const double err = std::abs(m.root - r) / std::abs(r);
    // Muller's stopping step is 1e-13 |s| and it converges superlinearly onto a simple root;
    // 1e-12 is a margin of 10 over that stopping rule.
    CHECK(err <= 1e-12);
    worst = std::max(worst, err);
  }
  return worst;
}

// |D(s) / p(s)| must not depend on s when D = const * p: the spread of the ratio over samples.
template <class P>
double ratio_spread(const Chain& chain, P&& p) {
  std::vector<complex> ratios;
  for (const complex s : sample_s()) ratios.push_back(characteristic(chain, s).value.value() / p(s));
  double spread = 0;
  for (const complex& r : ratios) spread = std::max(spread, std::abs(r - ratios[0]) / std::abs(ratios[0]));
  return spread;
}

}  // namespace

TEMPLATE_TEST_CASE("lumped transfer matrices are unimodular and symplectic", "[elements][lumped]", double, long double) {
  using S = TestType;
  // T^T J T = J with J = antidiag(1, -1, 1, -1) holds for each element because every lumped
  // element is a conservative (or, with damping, reciprocal) junction: T = I + N with J N
  // symmetric and N^2 = 0 or a product of such factors.
  const Eigen::Matrix<Complex<S>, 4, 4> j = symplectic_form().cast<Complex<S>>();
  const S eps = std::numeric_limits<S>::epsilon();
  const std::vector<BasicElement<S>> elements{BasicPointMass<S>{S(2.5), S(0.3)},
                                              BasicRotaryJoint<S>{S(4), S(0.2), S(1.5), S(0.1), true},
                                              BasicTranslationalSpring<S>{S(7), S(0.4)},
                                              BasicRigidLink<S>{S(0.35)},
                                              BasicRigidBody<S>{S(1.2), S(0.05), S(0.6), S(0.25)}};
  for (const auto& e : elements) {
    INFO(element_type_name(e));
    for (const complex sd : sample_s()) {
      const Complex<S> s(S(sd.real()), S(sd.imag()));
      const auto t = transfer_matrix(e, s);
      // entries are single products of parameters and s: a few eps of the scalar relative to
      // |T|^2 (nothing but its rounding enters, so the bound scales with its eps)
      CHECK(std::abs(t.determinant() - S(1)) <= 8 * eps * t.norm() * t.norm());
      CHECK((t.transpose() * j * t - j).norm() <= 8 * eps * t.norm() * t.norm());
    }
  }
}

TEST_CASE("rotary joint: the compound is k_eff C2(T), and stays finite for a free joint", "[elements][lumped]") {
  const RotaryJoint joint{3.0, 0.5, 1.0, 0.25, true};
  for (const complex s : sample_s()) {
    for (int p = 0; p < 6; ++p) {
      CompoundVector<double> y = CompoundVector<double>::Zero();
      y(p) = 1;
      y((p + 2) % 6) = complex(-0.5, 0.75);
      const CompoundVector<double> reference = joint.effective_stiffness(s) * detail::compound2(joint.transfer_matrix(s)) * y;
      CHECK(joint.apply_compound(s, y) == 0.0);
      // one division by k_eff and one multiplication: a few eps
      CHECK((y - reference).norm() <= 8 * kEps * reference.norm());
    }
  }
  // k_eff = 0: T has 1/k_eff = inf, the compound form does not. It must be the k -> 0 limit of
  // k C2(T); compare with k = 1e-9, which is O(1e-9) away.
  const RotaryJoint free_joint{};
  const RotaryJoint nearly_free{1e-9};
  for (int p = 0; p < 6; ++p) {
    CompoundVector<double> y0 = CompoundVector<double>::Zero(), y1;
    y0(p) = 1;
    y0(5 - p) = 0.5;
    y1 = y0;
    free_joint.apply_compound(complex(0, 2), y0);
    nearly_free.apply_compound(complex(0, 2), y1);
    REQUIRE(std::isfinite(y0.norm()));
    CHECK((y0 - y1).norm() <= 1e-8 * std::max(1.0, y1.norm()));  // O(k) = 1e-9, margin 10
  }
  // the effective stiffness of sec. 4: k_eff(s) = (k + kp) + (c + kv) s
  CHECK(joint.effective_stiffness(complex(0, 2)) == complex(4.0, 1.5));
}

TEST_CASE("pendulum on a torsional spring: (J + m l^2) s^2 + c s + k = 0", "[elements][lumped]") {
  // Clamped base, joint (k, c), massless link l, tip mass m with rotary inertia J about itself.
  // Moment balance about the joint (theta = link angle): (J + m l^2) theta'' + c theta' + k theta = 0.
  // A wrong sign of the mass's shear jump (m s^2 w), of its moment jump (J s^2 psi) or of the
  // link's (-w grows by l psi) would give J - m l^2, -J + ..., or a different lever arm.
  for (const auto& joint : {std::pair{5.0, 0.3}, std::pair{5.0, 12.0}}) {  // under- and overdamped
    const double k = joint.first, c = joint.second;  // not a structured binding: C++17 lambdas cannot capture one
    const double l = 0.7, m = 1.3, J = 0.04;
    const Chain pendulum({RotaryJoint{k, c}, RigidLink{l}, PointMass{m, J}}, Boundary::clamped, Boundary::free);
    const double inertia = J + m * l * l;
    INFO("k " << k << " c " << c);
    // D(s) = det P_h * k_eff must be proportional to the polynomial: the ratio is constant
    // (each evaluation is a handful of roundings: 1e-14)
    CHECK(ratio_spread(pendulum, [&](complex s) { return inertia * s * s + c * s + k; }) <= 1e-14);
    check_two_roots(pendulum, quadratic_roots(inertia, c, k));
  }
}

TEST_CASE("rigid body on a torsional spring: inertia about the joint is Jc + m e^2", "[elements][lumped]") {
  // The centre of mass is at `center_offset` e from the left attachment point (the joint);
  // e != l/2 tells the offset from the remaining length l - e.
  const double k = 8.0, c = 0.6, m = 2.0, Jc = 0.1, l = 1.0, e = 0.3;
  const Chain body({RotaryJoint{k, c}, RigidBody{m, Jc, l, e}}, Boundary::clamped, Boundary::free);
  const double inertia = Jc + m * e * e;
  CHECK(ratio_spread(body, [&](complex s) { return inertia * s * s + c * s + k; }) <= 1e-14);
  check_two_roots(body, quadratic_roots(inertia, c, k));
}

TEST_CASE("mass on a damped ground spring: m s^2 + c s + k = 0 with Re s = -c / 2m", "[elements][lumped]") {
  // Sliding left end (psi = V = 0) leaves the translation w; the free right end ends the chain.
  // Newton: m w'' + c w' + k w = 0. A sign error of the damper term would put the roots in the
  // right half plane.
  const double m = 0.8, k = 20.0, c = 0.9;
  const Chain oscillator({PointMass{m, 0.2}, TranslationalSpring{k, c}}, Boundary::sliding, Boundary::free);
  CHECK(ratio_spread(oscillator, [&](complex s) { return m * s * s + c * s + k; }) <= 1e-14);
  check_two_roots(oscillator, quadratic_roots(m, c, k));
}

TEMPLATE_TEST_CASE("cantilever with a tip spring to ground", "[elements][lumped]", double, long double) {
  using S = TestType;
  // A tip spring k is a tip mass with m s^2 replaced by -k (its shear jump is +k w instead of
  // m s^2 w): in the tip-body frequency equation alpha b^4 -> -kappa, kappa = k L^3 / EI, i.e.
  //   1 + cos b cosh b - (kappa / b^3) (cos b sinh b - sin b cosh b) = 0.
  const S L = S(1.2), EI = S(1.5), mu = S(0.9), k = S(4);
  const Real kappa = Real(k) * Real(L) * Real(L) * Real(L) / Real(EI);
  auto f = [kappa](Real b) { return flexarm_test::frequency_equation::cantilever_tip_body(b, -kappa / (b * b * b * b), 0); };
  const auto betas = flexarm_test::positive_roots(f, 6);
  const BasicChain<S> arm({BasicBeam<S>{L, EI, mu}, BasicTranslationalSpring<S>{k, S(0)}}, Boundary::clamped, Boundary::free);
  RootSearchOptions<S> options;
  options.count = 12;
  const auto found = find_eigenvalues(arm, options);
  REQUIRE(found.certified);
  const auto expected = flexarm_test::beam_spectrum(0, betas, Real(L), Real(EI), Real(mu), 12);
  double worst = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const std::complex<Real> r(found.roots[i].value.real(), found.roots[i].value.imag());
    worst = std::max(worst, static_cast<double>(std::abs(r - expected[i]) / std::abs(expected[i])));
  }
  // the closed-form bound of closed_forms.test.cpp (a simple root to ~2 c eps of the scalar,
  // from the conditioning of D, and Muller's superlinear stop below that; 450 eps, 1e-13 in
  // double, is a margin of ~100), where the former 1e-10 let five digits go
  const double bound = 450 * static_cast<double>(std::numeric_limits<S>::epsilon());
  INFO("worst relative error " << worst << ", bound " << bound);
  CHECK(worst <= bound);
}

TEST_CASE("a very stiff joint converges to the locked chain", "[elements][lumped]") {
  // Fig. 4-1 geometry. A joint of stiffness k shifts omega by O(EI / (k L)) relative; at
  // k = 1e10 that is ~1e-10, so the roots agree with the locked chain to 1e-8.
  const Chain stiff({Beam{0.5, 1.0, 1.0}, RotaryJoint{1e10}, Beam{0.5, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  const Chain locked = stiff.with_joints_locked();
  REQUIRE(locked.size() == 2);
  RootSearchOptions<double> options;
  options.count = 8;
  const auto a = find_eigenvalues(stiff, options), b = find_eigenvalues(locked, options);
  REQUIRE(a.certified);
  REQUIRE(b.certified);
  for (std::size_t i = 0; i < 8; ++i) {
    INFO("root " << i << ": " << a.roots[i].value << " vs " << b.roots[i].value);
    CHECK(std::abs(a.roots[i].value - b.roots[i].value) <= 1e-8 * std::abs(b.roots[i].value));
  }
}

TEST_CASE("bad lumped parameters throw invalid_argument naming the field", "[elements][lumped]") {
  auto message_of = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const flexarm::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  CHECK_THAT(message_of([] { Chain({Beam{1, 1, 1}, PointMass{-1.0, 0.0}}, Boundary::clamped, Boundary::free); }),
             Catch::Contains("/chain/1/mass"));
  CHECK_THAT(message_of([] { Chain({Beam{1, 1, 1}, RotaryJoint{-2.0}}, Boundary::clamped, Boundary::free); }),
             Catch::Contains("/chain/1/stiffness"));
  CHECK_THAT(message_of([] { Chain({TranslationalSpring{1.0, std::nan("")}}, Boundary::clamped, Boundary::free); }),
             Catch::Contains("/chain/0/damping"));
  CHECK_THAT(message_of([] { Chain({RigidBody{1.0, 0.1, 0.5, 0.7}}, Boundary::clamped, Boundary::free); }),
             Catch::Contains("/chain/0/center_offset"));
}

TEST_CASE("lumped-only chains (finite spectrum) and |s| ~ 1e77", "[elements][lumped]") {
  // Formerly a [!mayfail] "known issue", which could never fail the suite; both parts pass now.
  // (1) A chain without beams has a polynomial D(s) with finitely many roots. find_eigenvalues
  //     placed its certifying contour between the N-th and the (N+1)-th root found, so when N
  //     was at least the number of roots it could never certify.
  const Chain pendulum({RotaryJoint{5.0, 0.3}, RigidLink{0.7}, PointMass{1.3, 0.04}}, Boundary::clamped,
                       Boundary::free);
  RootSearchOptions<double> options;
  {
    options.count = 2;
    const auto found = find_eigenvalues(pendulum, options);
    INFO(found.message);
    CHECK(found.certified);
  }
  // (2) compound2 of a point mass's T has the entry m J s^4, which overflows near
  //     |s| ~ (1e308 / (m J))^(1/4) ~ 1e77; D came out as an exact 0 with a huge log scale (a
  //     fake exact root: the NaN minors slipped past the normalisation) and the search's seeds
  //     for beamless chains (10^(phi - 3)) reach there: find_eigenvalues(count = 3) of this
  //     oscillator reported s ~ -1e77 - 8e76 i. detail::apply_lumped_compound now scales T
  //     before forming its minors, and characteristic() reports a non-finite vector as NaN.
  //     D there is m s^2 + c s + k (the ratio test above) ~ 0.8 s^2: finite, and not 0.
  const Chain oscillator({PointMass{0.8, 0.2}, TranslationalSpring{20.0, 0.9}}, Boundary::sliding, Boundary::free);
  const auto d = characteristic(oscillator, complex(-7.8e76, -1.04e77));
  INFO("D = " << d.value.mantissa << " exp " << d.value.log_scale << ", relative " << d.relative);
  CHECK(d.value.mantissa != complex(0));
  CHECK(std::isfinite(std::abs(d.value.mantissa)));
  // and it is the right number: D / (m s^2 + c s + k) is the same constant as at s = i
  // (|D| ~ 1e154 is still a finite double). D = mantissa e^log_scale carries the rounding of
  // log_scale ~ 355 as an absolute error, i.e. ~|log_scale| eps relative in D (measured 6e-14);
  // with a handful of roundings on top, (8 + 4 |log_scale|) eps = 3e-13
  auto polynomial = [](complex s) { return 0.8 * s * s + 0.9 * s + 20.0; };
  const complex big(-7.8e76, -1.04e77);
  const complex ratio_big = d.value.value() / polynomial(big);
  const complex ratio_one = characteristic(oscillator, complex(0, 1)).value.value() / polynomial(complex(0, 1));
  INFO("D / p at |s| = 1.3e77: " << ratio_big << ", at s = i: " << ratio_one);
  CHECK(std::abs(ratio_big - ratio_one) <= (8 + 4 * std::abs(d.value.log_scale)) * kEps * std::abs(ratio_one));
  options.count = 3;
  const auto spurious = find_eigenvalues(oscillator, options);
  for (const auto& r : spurious.roots) CHECK(std::abs(r.value) < 1e3);
}
