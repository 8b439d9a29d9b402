// SPDX-License-Identifier: MIT
// Truth tests of the characteristic function D(s) = det P_h(s) * prod k_eff(s) (eqs. 7-8):
// closed forms of det P_h for single beams, agreement with the textbook product in long
// double, symmetries, and the invariants of its roots (splitting beams, conjugate pairs,
// precision independence) including the two traps of the plain formulation.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/roots/argument_principle.hpp"
#include "flexarm/roots/muller.hpp"
#include "flexarm/roots/search.hpp"
#include "support/reference_roots.hpp"

using namespace flexarm;
using flexarm_test::ComplexL;
using flexarm_test::Real;

namespace {

ComplexL to_ld(complex z) { return {z.real(), z.imag()}; }

// D(s) as a long-double number (mantissa * exp(log_scale) is finite in long double far beyond
// the double overflow).
ComplexL value_ld(const CharacteristicValue<double>& d) {
  return to_ld(d.value.mantissa) * std::exp(Real(d.value.log_scale));
}

constexpr std::array<Boundary, 4> kBoundaries{Boundary::clamped, Boundary::pinned, Boundary::free, Boundary::sliding};

// det P_h of a single beam with L = EI = mu = 1 (so beta^4 = -s^2 and a = 1), worked out by
// hand from the 2x2 minors of T (sec. 3.2) with C0..C3 in closed form. The frequency
// equations of closed_forms.test.cpp are the zeros of these.
ComplexL single_beam_determinant(Boundary left, Boundary right, ComplexL b) {
  const ComplexL ch = std::cosh(b), sh = std::sinh(b), c = std::cos(b), sn = std::sin(b);
  const ComplexL b2 = b * b, b3 = b2 * b, b4 = b2 * b2;
  using B = Boundary;
  if (left == B::clamped && right == B::free) return (1.0L + ch * c) / 2.0L;  // C0^2 - b^4 C1 C3
  if (left == B::free && right == B::free) return b4 * (1.0L - ch * c) / 2.0L;  // b^8 (C2^2 - C1 C3)
  if (left == B::clamped && right == B::clamped) return (1.0L - ch * c) / (2.0L * b4);  // C2^2 - C1 C3
  if (left == B::pinned && right == B::free) return b * (sh * c - sn * ch) / 2.0L;  // b^4 (C0 C3 - C1 C2)
  if (left == B::clamped && right == B::pinned) return (sn * ch - sh * c) / (2.0L * b3);  // C1 C2 - C0 C3
  if (left == B::pinned && right == B::pinned) return sh * sn / b2;  // C1^2 - b^4 C3^2
  if (left == B::sliding && right == B::free) return -b3 * (ch * sn + c * sh) / 2.0L;  // b^8 C2 C3 - b^4 C0 C1
  if (left == B::sliding && right == B::sliding) return -b2 * sh * sn;  // b^8 C3^2 - b^4 C1^2
  throw std::logic_error("no closed form for this pair");
}

// A chain with every element type, damping and joint feedback: no symmetry to hide errors.
template <class Scalar>
BasicChain<Scalar> mixed_chain(Boundary left, Boundary right) {
  using S = Scalar;
  return BasicChain<Scalar>({BasicBeam<S>{S(0.7), S(1.3), S(0.8)}, BasicRotaryJoint<S>{S(5), S(0.3), S(0.5), S(0.1), true},
                             BasicPointMass<S>{S(0.4), S(0.05)}, BasicBeam<S>{S(0.5), S(2), S(1.5)},
                             BasicTranslationalSpring<S>{S(3), S(0.2)}, BasicRigidLink<S>{S(0.2)},
                             BasicRigidBody<S>{S(0.3), S(0.02), S(0.1), S(0.04)}, BasicBeam<S>{S(0.3), S(1), S(1)}},
                            left, right);
}

std::vector<complex> sample_s(double magnitude) {
  std::vector<complex> out;
  for (double angle : {0.1, 0.3, 0.55, 0.7, 0.9, -0.35, -0.8}) out.push_back(std::polar(magnitude, angle * 3.14159265358979323846));
  return out;
}

template <class Scalar>
RootSet<Scalar> roots_of(const BasicChain<Scalar>& chain, int count) {
  RootSearchOptions<Scalar> options;
  options.count = count;
  return find_eigenvalues(chain, options);
}

}  // namespace

TEST_CASE("D(s) of a single beam equals det P_h in closed form, for 8 boundary pairs", "[chain][characteristic]") {
  const Chain::element_type beam = Beam{1.0, 1.0, 1.0};
  double worst = 0;
  for (const auto& [left, right] : {std::pair{Boundary::clamped, Boundary::free}, std::pair{Boundary::free, Boundary::free},
                                    std::pair{Boundary::clamped, Boundary::clamped}, std::pair{Boundary::pinned, Boundary::free},
                                    std::pair{Boundary::clamped, Boundary::pinned}, std::pair{Boundary::pinned, Boundary::pinned},
                                    std::pair{Boundary::sliding, Boundary::free}, std::pair{Boundary::sliding, Boundary::sliding}}) {
    const Chain chain({beam}, left, right);
    for (double magnitude : {0.3, 3.0, 30.0, 300.0, 2500.0}) {  // |beta| from 0.55 to 50
      for (const complex s : sample_s(magnitude)) {
        const auto d = characteristic(chain, s);
        const ComplexL b = std::sqrt(ComplexL(0, -1) * to_ld(s));
        const ComplexL expected = single_beam_determinant(left, right, b);
        const double err = static_cast<double>(std::abs(value_ld(d) - expected) / std::abs(expected));
        INFO(to_string(left) << "-" << to_string(right) << " s = " << s << ": D = " << d.value.mantissa << " e^"
                             << d.value.log_scale << ", relative error " << err);
        // D ~ cosh(b) cos(b) has relative condition ~|b| in b, and b carries one rounding, so
        // the error is ~|b| eps <= 1.1e-14 at |b| = 50; 1e-13 gives a margin of ~10.
        CHECK(err <= 1e-13);
        worst = std::max(worst, err);
      }
    }
  }
  INFO("worst relative error " << worst);
  CHECK(worst <= 1e-13);
}

TEST_CASE("D(s) equals the textbook product det P_h * prod k_eff in long double, every boundary pair", "[chain][characteristic]") {
  // Moderate |s| (beta_total <= ~4.4): there the plain product in long double loses at most
  // eps_ld e^(2 beta_total) ~ 1e-15 relative to cancellation, so it is a valid reference.
  const BasicRotaryJoint<Real> joint{5, 0.3, 0.5, 0.1, true};
  double worst = 0;
  for (Boundary left : kBoundaries) {
    for (Boundary right : kBoundaries) {
      const auto chain = mixed_chain<double>(left, right);
      const auto chain_ld = mixed_chain<Real>(left, right);
      for (double magnitude : {0.05, 1.0, 4.0, 10.0}) {
        for (const complex s : sample_s(magnitude)) {
          const auto d = characteristic(chain, s);
          const ComplexL expected = plain_determinant(chain_ld, to_ld(s)) * joint.effective_stiffness(to_ld(s));
          const double err = static_cast<double>(std::abs(value_ld(d) - expected) / std::abs(expected));
          INFO(to_string(left) << "-" << to_string(right) << " s = " << s << " relative error " << err);
          // each element contributes a few roundings (plus |beta| eps from beta), a dozen
          // elements: ~1e-14; 1e-12 leaves room for samples that fall near a root of D
          CHECK(err <= 1e-12);
          worst = std::max(worst, err);
        }
      }
    }
  }
  INFO("worst relative error " << worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("D of a real chain is real on the real axis and conjugate-symmetric", "[chain][characteristic]") {
  const auto chain = mixed_chain<double>(Boundary::clamped, Boundary::free);
  for (double magnitude : {0.5, 5.0, 50.0, 500.0}) {
    for (const complex s : sample_s(magnitude)) {
      const ComplexL a = value_ld(characteristic(chain, s)), b = value_ld(characteristic(chain, std::conj(s)));
      // both sides are computed independently (beta of conj s is not conj beta: it is i times it
      // or its conjugate), so they differ by rounding: ~|beta| eps per beam, 1e-13 with margin
      CHECK(static_cast<double>(std::abs(a - std::conj(b)) / std::abs(a)) <= 1e-13);
    }
    const ComplexL r = value_ld(characteristic(chain, complex(-magnitude, 0)));
    CHECK(static_cast<double>(std::abs(r.imag()) / std::abs(r)) <= 1e-13);
  }
}

TEST_CASE("the residual `relative` is ~0 at roots and O(1) away from them", "[chain][characteristic]") {
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  const auto betas = flexarm_test::positive_roots(flexarm_test::frequency_equation::clamped_free, 30);
  for (Real b : betas) {
    const auto at_root = characteristic(beam, complex(0, static_cast<double>(b * b)));
    const auto between = characteristic(beam, complex(0, static_cast<double>((b + 1.5L) * (b + 1.5L))));
    INFO("b = " << static_cast<double>(b) << ": relative at the root " << at_root.relative << ", between roots "
                << between.relative);
    // `relative` is |D| over the magnitudes of its terms (docs/residual.md). At the exact root
    // it is the evaluation's rounding, a few eps; at the root rounded to double (s = i b^2 with
    // one rounding, relative error <= eps/2) it adds |s dD/ds| / D_terms times that error, and
    // |s dD/ds| ~ (b / 2) |dD/db| ~ (b / 2) times D's terms, so the floor grows like b eps
    // (measured 0.27 b eps up to b = 93, 20 eps). 4 b eps: a margin of ~15. (The former
    // residual, |D| over the largest propagated minor, had a floor of ~0.4 b^2 eps: its minors
    // carry different units.)
    CHECK(at_root.relative <= 4 * static_cast<double>(b) * std::numeric_limits<double>::epsilon());
    // half a mode spacing away, the propagated plane is far from the demanded one
    CHECK(between.relative >= 1e-3);
  }
}

TEST_CASE("`relative` is dimensionless: the same floor at the roots in other units", "[chain][characteristic]") {
  // Formerly a [!shouldfail] known issue: `relative` divided |D| by the largest propagated
  // minor, and the minors mix the units 1, L, EI, EI^2 ..., so scaling EI and mu together by
  // 1e6 (which leaves every eigenvalue and mode shape unchanged) grew the residual at the same
  // roots ~1e6-fold (7e-14 -> 4e-8 over the first 20 cantilever roots), and L = 1e-3 ~1e3-fold.
  // Now it is |D| over the magnitudes of D's terms, which a change of units scales alike
  // (docs/residual.md): in every case the worst of the first 20 roots (10 pairs, b <= 29.9) is
  // below the rounding floor of the previous test case, 4 b eps <= 2.7e-14 (measured <= 20 eps
  // over 30 roots). It also stays within a factor 100 of the unit chain's (the old check, which
  // failed by ~1e4).
  double residual_unit = 0;
  for (const auto& [length, scale] : {std::pair{1.0, 1.0}, std::pair{1.0, 1e6}, std::pair{1e-3, 1.0}, std::pair{1e3, 1e-6}}) {
    const auto found = roots_of(Chain({Beam{length, scale, scale}}, Boundary::clamped, Boundary::free), 20);
    REQUIRE(found.certified);
    double worst = 0;
    for (const auto& r : found.roots) worst = std::max(worst, r.residual);
    if (length == 1.0 && scale == 1.0) residual_unit = worst;
    INFO("L = " << length << ", EI = mu = " << scale << ": worst residual of the first 20 roots " << worst
                << " (EI = mu = L = 1: " << residual_unit << ")");
    CHECK(worst <= 2.7e-14);
    CHECK(worst <= 100 * std::max(residual_unit, std::numeric_limits<double>::epsilon()));
  }
}

TEST_CASE("trap 1: the plain product loses all digits at high frequency, the compound does not", "[chain][characteristic]") {
  // det P_h of a cantilever is C0^2 - b^4 C1 C3 = (1 + cosh b cos b) / 2: the plain product
  // forms two terms ~cosh^2(b) / 4 and subtracts them, so its absolute error is ~eps cosh^2 b,
  // i.e. a relative error ~eps cosh b. At the 12th root, b = 36.1, cosh b ~ 2e15: eps cosh b ~
  // 0.3 in double (all digits gone), ~1.5e-4 in long double. The compound form never subtracts
  // cosh-sized terms.
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  const BasicChain<Real> beam_ld({BasicBeam<Real>{1, 1, 1}}, Boundary::clamped, Boundary::free);
  const auto betas = flexarm_test::positive_roots(flexarm_test::frequency_equation::clamped_free, 12);
  const Real b12 = betas[11];
  const double omega = static_cast<double>(b12 * b12), spacing = 2 * static_cast<double>(b12) * 3.14159265358979323846;

  // (a) the value of D a quarter of a mode spacing above the 12th root, against the closed form
  const double w = omega + 0.25 * spacing;
  const Real bw = std::sqrt(Real(w));
  const Real exact = (1 + std::cosh(bw) * std::cos(bw)) / 2;
  const double plain_err = static_cast<double>(std::abs(to_ld(plain_determinant(beam, complex(0, w))) - exact) / std::abs(exact));
  const double plain_ld_err = static_cast<double>(std::abs(plain_determinant(beam_ld, ComplexL(0, w)) - exact) / std::abs(exact));
  const double compound_err = static_cast<double>(std::abs(value_ld(characteristic(beam, complex(0, w))) - exact) / std::abs(exact));
  INFO("relative error of D: plain " << plain_err << ", plain in long double " << plain_ld_err << ", compound " << compound_err);
  CHECK(plain_err > 1e-2);               // expected ~eps cosh b ~ 0.3: not one digit is safe
  CHECK(plain_ld_err < 1e-2);            // expected ~eps_ld cosh b ~ 1.5e-4
  CHECK(plain_err > 30 * plain_ld_err);  // the gap is the ratio of the epsilons, ~2000
  CHECK(compound_err <= 1e-13);          // ~|b| eps, as for every other beam test

  // (b) the 12th root itself, by Muller from the same seeds (a fifth of a spacing around it)
  auto plain = [&](const complex& s) { return ScaledComplex<double>{plain_determinant(beam, s), 0.0}; };
  auto plain_ld = [&](const ComplexL& s) { return ScaledComplex<Real>{plain_determinant(beam_ld, s), 0.0L}; };
  auto compound = [&](const complex& s) { return characteristic(beam, s).value; };
  const double x0 = omega - 0.2 * spacing, x1 = omega + 0.15 * spacing, x2 = omega + 0.1 * spacing;
  const auto rp = muller<double>(plain, complex(0, x0), complex(0, x1), complex(0, x2));
  const auto rl = muller<Real>(plain_ld, ComplexL(0, x0), ComplexL(0, x1), ComplexL(0, x2));
  const auto rc = muller<double>(compound, complex(0, x0), complex(0, x1), complex(0, x2));
  const double root_plain = std::abs(rp.root - complex(0, omega)) / omega;
  const double root_plain_ld = static_cast<double>(std::abs(rl.root - ComplexL(0, b12 * b12)) / (b12 * b12));
  const double root_compound = std::abs(rc.root - complex(0, omega)) / omega;
  INFO("12th root relative error: plain " << root_plain << ", plain in long double " << root_plain_ld << ", compound "
                                          << root_compound);
  // The plain root sits where the rounding noise (~eps cosh^2 b) equals the slope (~cosh b)
  // times the offset: an offset ~eps cosh b ~ 0.3 in b, i.e. ~1e-2 relative in omega = b^2
  // (measured 7.7e-3). Anything above 1e-6 misses the 1e-10 goal by four orders.
  CHECK(root_plain > 1e-6);
  CHECK(root_plain > 30 * root_plain_ld);
  REQUIRE(rc.status == Status::converged);
  CHECK(root_compound <= 1e-10);  // the bound
}

TEST_CASE("trap 2: the k = 1e-6 soft joint of Fig. 4-1", "[chain][characteristic]") {
  // Two beams L = 0.5, EI = mu = 1, clamped-free, a joint of stiffness 1e-6 between them. The
  // outer beam swings almost rigidly about the joint: omega_1 ~ sqrt(k / J), J = mu l^3 / 3,
  // which is 0.004899 (the paper's value). The plain T of the joint contains 1/k = 1e6, whose
  // products with the beams' entries swamp the rest: the plain determinant loses the higher
  // roots. The compound carries k_eff as a factor instead.
  const Chain soft({Beam{0.5, 1.0, 1.0}, RotaryJoint{1e-6}, Beam{0.5, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  const BasicChain<Real> soft_ld({BasicBeam<Real>{0.5L, 1, 1}, BasicRotaryJoint<Real>{1e-6L}, BasicBeam<Real>{0.5L, 1, 1}},
                                 Boundary::clamped, Boundary::free);
  RootSearchOptions<double> options;
  options.count = 20;
  RootSearchOptions<Real> options_ld;
  options_ld.count = 20;
  const auto r = find_eigenvalues(soft, options);
  const auto r_ld = find_eigenvalues(soft_ld, options_ld);
  REQUIRE(r.certified);
  REQUIRE(r_ld.certified);
  REQUIRE(r.roots.size() == r_ld.roots.size());

  // the first root: 0.004899 j to 4 digits (the paper prints 0.004899)
  CHECK(std::abs(r.roots[1].value - complex(0, 0.004899)) <= 0.5e-6);
  CHECK(std::abs(r.roots[0].value - complex(0, -0.004899)) <= 0.5e-6);
  // the rigid-pendulum estimate sqrt(k / (mu l^3 / 3)) = sqrt(2.4e-5) agrees to the order of the
  // outer beam's flexibility (k l / EI ~ 5e-7 relative)
  CHECK(std::abs(r.roots[1].value.imag() - std::sqrt(2.4e-5)) <= 1e-5 * std::sqrt(2.4e-5));

  double worst = 0;
  for (std::size_t k = 0; k < r.roots.size(); ++k) {
    const double err = static_cast<double>(std::abs(to_ld(r.roots[k].value) - r_ld.roots[k].value) / std::abs(r_ld.roots[k].value));
    INFO("root " << k << ": " << r.roots[k].value << ", relative difference to long double " << err);
    CHECK(err <= 1e-12);  // the bound: the double result is as good as long double
    worst = std::max(worst, err);
  }
  INFO("worst double vs long double " << worst);

  // the locked chain is the cantilever of length 1: 3.516015 j (1.87510407^2), to the 7 digits
  // quoted
  const auto locked = roots_of(soft.with_joints_locked(), 2);
  REQUIRE(locked.certified);
  CHECK(std::abs(locked.roots[1].value - complex(0, 3.516015)) <= 0.5e-6);

  // The trap itself: the plain formulation (det P_h * k_eff from the plain product) run
  // through the same search loses the higher roots; measured: 1e-10 at the 2nd pair, 1e-7 at
  // the 3rd, and from the 5th pair on it reports roots that do not exist.
  const RotaryJoint joint{1e-6};
  const auto plain = find_eigenvalues_of(
      soft, [&](const complex& s) { return ScaledComplex<double>{plain_determinant(soft, s) * joint.effective_stiffness(s), 0.0}; },
      options);
  double plain_worst = 0;
  for (std::size_t k = 0; k < std::min(plain.roots.size(), r_ld.roots.size()); ++k)
    plain_worst = std::max(plain_worst, static_cast<double>(std::abs(to_ld(plain.roots[k].value) - r_ld.roots[k].value) /
                                                            std::abs(r_ld.roots[k].value)));
  INFO("plain formulation worst relative error " << plain_worst << " (" << plain.message << ")");
  CHECK(plain_worst > 1e-6);
}

TEMPLATE_TEST_CASE("splitting a beam into 2..16 pieces does not move its first 20 eigenvalues", "[chain][characteristic]",
                   double, long double) {
  using S = TestType;
  // the bound, 1e-12 in double = 4500 eps: each piece adds a few roundings to D (~n eps
  // for n pieces, n <= 16) and the split lengths carry one rounding each, which move a simple
  // root by ~eps of the scalar (closed_forms.test.cpp): the bound scales with the scalar's eps
  // (4.9e-16 in long double), Muller's superlinear stop leaving no error of its own above it
  const double bound = 4500 * static_cast<double>(std::numeric_limits<S>::epsilon());
  const S L = S(1.4), EI = S(2.2), mu = S(0.7);
  const auto whole = roots_of(BasicChain<S>({BasicBeam<S>{L, EI, mu}}, Boundary::clamped, Boundary::free), 20);
  REQUIRE(whole.certified);
  std::mt19937 rng(20240517);  // fixed seed: the unequal splits are reproducible
  std::uniform_real_distribution<double> piece(0.2, 1.0);
  double worst = 0;
  for (int n = 2; n <= 16; ++n) {
    for (bool equal : {true, false}) {
      std::vector<S> w(static_cast<std::size_t>(n), S(1));
      if (!equal)
        for (S& x : w) x = S(piece(rng));
      S total = 0;
      for (S x : w) total += x;
      std::vector<typename BasicChain<S>::element_type> parts;
      S used = 0;
      for (int i = 0; i < n; ++i) {
        // the last piece takes the remainder, so the lengths sum to L up to one rounding
        const S len = i + 1 < n ? L * w[static_cast<std::size_t>(i)] / total : L - used;
        used += len;
        parts.push_back(BasicBeam<S>{len, EI, mu});
      }
      const auto split = roots_of(BasicChain<S>(parts, Boundary::clamped, Boundary::free), 20);
      INFO(n << (equal ? " equal" : " unequal") << " pieces: " << split.message);
      REQUIRE(split.certified);
      REQUIRE(split.roots.size() == whole.roots.size());
      for (std::size_t k = 0; k < whole.roots.size(); ++k) {
        const double err = static_cast<double>(std::abs(split.roots[k].value - whole.roots[k].value) / std::abs(whole.roots[k].value));
        INFO("root " << k << ": relative change " << err);
        CHECK(err <= bound);
        worst = std::max(worst, err);
      }
    }
  }
  INFO("worst relative change " << worst << ", bound " << bound);
  CHECK(worst <= bound);
}

TEST_CASE("roots of real chains come in conjugate pairs, and a full-circle count confirms them", "[chain][characteristic]") {
  for (Boundary right : {Boundary::free, Boundary::pinned}) {
    const auto chain = mixed_chain<double>(Boundary::clamped, right);
    const auto found = roots_of(chain, 12);
    INFO(found.message);
    REQUIRE(found.certified);
    // every reported root and its conjugate are zeros of D (checked independently of how the
    // search builds the list), by a scale-free test: |D| there is tiny against |D| a relative
    // distance 1e-6 away. For a simple root accurate to ~1e-14 the ratio is ~1e-8; 1e-5 still
    // rejects any point that is not a root to better than ~1e-11.
    auto abs_d = [&](const complex& s) { return std::abs(value_ld(characteristic(chain, s))); };
    for (const auto& r : found.roots) {
      for (const complex z : {r.value, std::conj(r.value)}) {
        const double h = 1e-6 * std::abs(z);
        const Real ratio = abs_d(z) / std::max(abs_d(z + complex(h, 0)), abs_d(z + complex(0, h)));
        INFO("root " << r.value << ", testing " << z << ": ratio " << static_cast<double>(ratio));
        CHECK(ratio <= 1e-5L);
      }
    }
    // the count over the whole circle, without assuming the symmetry the search exploits
    RootCountOptions<double> count_options;
    count_options.initial_samples = 256;
    const auto full = count_roots_in_disc<double>([&](const complex& s) { return characteristic(chain, s).value; },
                                                  complex(0), found.radius, false, count_options);
    REQUIRE(full.status == Status::converged);
    CHECK(full.count == found.found_in_disc);
    // and the reported list is closed under conjugation (pairs adjacent, -i first)
    for (std::size_t k = 0; k < found.roots.size();) {
      const complex a = found.roots[k].value;
      if (a.imag() == 0) {  // a real root stands alone
        ++k;
        continue;
      }
      REQUIRE(k + 1 < found.roots.size());
      const complex b = found.roots[k + 1].value;
      CHECK(a.imag() < 0);
      CHECK(std::abs(a - std::conj(b)) <= 1e-12 * std::abs(a));
      k += 2;
    }
  }
}

namespace {

// The same chain in other units: every numeric value of a length multiplied by a, of a mass by
// m, of a time by t. Each parameter scales by its dimension (EI: m a^3 / t^2, mu: m / a,
// torsional stiffness and gains: m a^2 / t^2, their damping: m a^2 / t, ground spring: m / t^2,
// its damper: m / t, rotary inertia: m a^2), and every eigenvalue s by 1 / t.
template <class S>
BasicChain<S> in_units(const BasicChain<S>& chain, S a, S m, S t) {
  std::vector<typename BasicChain<S>::element_type> out;
  for (const auto& e : chain.elements()) {
    if (const auto* b = std::get_if<BasicBeam<S>>(&e))
      out.push_back(BasicBeam<S>{b->length * a, b->EI * m * a * a * a / (t * t), b->mu * m / a});
    else if (const auto* j = std::get_if<BasicRotaryJoint<S>>(&e))
      out.push_back(BasicRotaryJoint<S>{j->stiffness * m * a * a / (t * t), j->damping * m * a * a / t,
                                        j->position_gain * m * a * a / (t * t), j->velocity_gain * m * a * a / t, j->actuated});
    else if (const auto* p = std::get_if<BasicPointMass<S>>(&e))
      out.push_back(BasicPointMass<S>{p->mass * m, p->inertia * m * a * a});
    else if (const auto* g = std::get_if<BasicTranslationalSpring<S>>(&e))
      out.push_back(BasicTranslationalSpring<S>{g->stiffness * m / (t * t), g->damping * m / t});
    else if (const auto* l = std::get_if<BasicRigidLink<S>>(&e))
      out.push_back(BasicRigidLink<S>{l->length * a});
    else if (const auto* r = std::get_if<BasicRigidBody<S>>(&e))
      out.push_back(BasicRigidBody<S>{r->mass * m, r->inertia * m * a * a, r->length * a, r->center_offset * a});
    else
      throw std::logic_error("in_units: an element type this test does not know");
  }
  return BasicChain<S>(out, chain.left(), chain.right());
}

}  // namespace

TEMPLATE_TEST_CASE("units: the same chain in other units has the same eigenvalues, scaled by 1 / time", "[chain][characteristic]",
                   double, long double) {
  using S = TestType;
  // both lists are accurate to a few eps of the scalar (the closed-form tests); the scaled
  // parameters carry one or two roundings each, which move a simple root by ~eps: 450 eps
  // (1e-13 in double, 4.9e-17 in long double) is a margin of ~100 over the measured worst
  const double bound = 450 * static_cast<double>(std::numeric_limits<S>::epsilon());
  // A change of units changes no physics: with lengths in mm (a = 1e3), masses in g, time in ms
  // or odd factors, the roots are those of the original divided by t. For beams alone this is
  // omega ~ sqrt(EI / mu) / L^2 (EI x m a^3 / t^2, mu x m / a, L x a: sqrt(a^4 / t^2) / a^2 = 1 / t);
  // the mixed chain checks that every lumped element scales with its dimension as well.
  double worst = 0;
  for (Boundary right : {Boundary::free, Boundary::pinned}) {
    const auto chain = mixed_chain<S>(Boundary::clamped, right);
    const auto reference = roots_of(chain, 12);
    REQUIRE(reference.certified);
    for (const auto& [ad, md, td] : {std::tuple{1e3, 1.0, 1.0}, std::tuple{1.0, 1e3, 1.0}, std::tuple{1.0, 1.0, 1e-3},
                                     std::tuple{1e-3, 1e4, 1e2}, std::tuple{0.0254, 0.4536, 7.3}}) {
      const S a = S(ad), m = S(md), t = S(td);
      const BasicChain<S> scaled = in_units(chain, a, m, t);
      const auto found = roots_of(scaled, 12);
      INFO("units a = " << a << ", m = " << m << ", t = " << t << ": " << found.message);
      REQUIRE(found.certified);
      REQUIRE(found.roots.size() == reference.roots.size());
      for (std::size_t k = 0; k < found.roots.size(); ++k) {
        const Complex<S> expected = reference.roots[k].value / t;
        const double err = static_cast<double>(std::abs(found.roots[k].value - expected) / std::abs(expected));
        INFO("root " << k << ": relative difference " << err);
        CHECK(err <= bound);
        worst = std::max(worst, err);
      }
    }
  }
  INFO("worst relative difference over all unit systems " << worst << ", bound " << bound);
  CHECK(worst <= bound);
}

namespace {

// The characteristic function as it was evaluated before the scaled coordinates (issue 13 item
// 3), kept as a reference: every element applied to the plain minors by its own compound
// (BasicBeam::apply_compound forms all the factors and both diagonal scalings C2(Q), C2(Q)^{-1}
// at every beam; no sharing between identical beams, no joint in scaled coordinates, no
// shortcut for the left end's unit vector), the vector normalised by its largest entry after
// every element, and D = y_out with the sum of the logarithms of the norms.
ScaledComplex<double> per_element_characteristic(const Chain& chain, const complex& s) {
  const auto left = unknown_states(chain.left());
  const auto right = constrained_states(chain.right());
  CompoundVector<double> y = CompoundVector<double>::Zero();
  y(detail::pair_index(left[0], left[1])) = 1.0;
  double log_scale = 0;
  for (const auto& e : chain.elements()) {
    log_scale += apply_compound(e, s, y);
    const double norm = y.cwiseAbs().maxCoeff();
    y /= norm;
    log_scale += std::log(norm);
  }
  return {y(detail::pair_index(right[0], right[1])), log_scale};
}

// Chains that take every path of the propagation: identical beams through joints (damped with
// feedback, undamped) and directly, a change of beam, a point mass between identical beams
// (the scaled coordinates are left and re-entered), a joint as the first element (no unit
// vector at the first beam), a beam as the last one and a lumped element as the last one.
template <class Scalar>
std::vector<BasicChain<Scalar>> scaled_path_chains(Boundary left, Boundary right) {
  using S = Scalar;
  const BasicBeam<S> a{S(0.3), S(1), S(1)}, b{S(0.25), S(2), S(1.5)};
  const BasicRotaryJoint<S> damped{S(5), S(0.3), S(0.5), S(0.1), true}, undamped{S(2), S(0), S(0), S(0), true};
  const BasicPointMass<S> mass{S(0.4), S(0.05)};
  return {BasicChain<S>({a, damped, a, undamped, a}, left, right),
          BasicChain<S>({a, a, b, undamped, b, mass, b}, left, right),
          BasicChain<S>({damped, a, undamped, b, damped}, left, right)};
}

}  // namespace

TEST_CASE("the scaled-coordinate propagation agrees with the per-element formulation and the long-double product",
          "[chain][characteristic]") {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  double worst_terms = 0, worst_plain = 0;
  for (Boundary left : kBoundaries) {
    for (Boundary right : kBoundaries) {
      const auto chains = scaled_path_chains<double>(left, right);
      const auto chains_ld = scaled_path_chains<Real>(left, right);
      for (std::size_t c = 0; c < chains.size(); ++c) {
        const Chain& chain = chains[c];
        const BasicChain<Real>& chain_ld = chains_ld[c];
        // |beta| of a beam from 1.2 to 40 (the exponential form throughout) at s near the axis,
        // off it and on the real axis
        for (double magnitude : {15.0, 40.0, 400.0, 3000.0, 18000.0}) {
          std::vector<complex> points = sample_s(magnitude);
          points.push_back(complex(0, magnitude));
          points.push_back(complex(-magnitude, 0));
          for (const complex s : points) {
            const auto d = characteristic(chain, s);
            const auto v = characteristic_value(chain, s);
            // the value alone is the same number bit for bit (documented)
            CHECK(v.mantissa == d.value.mantissa);
            CHECK(v.log_scale == d.value.log_scale);
            // against the per-element formulation, in units of the terms' magnitude D_terms =
            // |D| / eta (the residual's own scale): each evaluation rounds every term by a few
            // eps per element (<= 7 elements, 8 eps each: 56 eps), and the two log scales carry
            // |log_scale| eps of absolute error each (D = mantissa e^log_scale)
            const auto reference = per_element_characteristic(chain, s);
            const ComplexL diff = to_ld(d.value.mantissa) -
                                  to_ld(reference.mantissa) * std::exp(Real(reference.log_scale - d.value.log_scale));
            const double terms = std::abs(d.value.mantissa) / d.relative;  // D_terms e^-log_scale
            const double in_terms = static_cast<double>(std::abs(diff)) / terms;
            const double bound = (2 * 56 + 2 * std::abs(d.value.log_scale)) * eps;
            INFO(to_string(left) << "-" << to_string(right) << " chain " << c << " s = " << s << ": |dD| / D_terms = "
                                 << in_terms / eps << " eps, bound " << bound / eps << " eps, eta " << d.relative);
            CHECK(in_terms <= bound);
            worst_terms = std::max(worst_terms, in_terms / bound);
            // against the plain product in long double at moderate |s| (the sum of the beams'
            // |beta| <= 6.6 at |s| = 40: the product loses eps_ld e^(2 sum |beta|) ~ 6e-14 of
            // its own terms there); D = det P_h times k_eff of every joint
            if (magnitude <= 40.0) {
              ComplexL expected = plain_determinant(chain_ld, to_ld(s));
              for (const auto& e : chain_ld.elements())
                if (const auto* joint = std::get_if<BasicRotaryJoint<Real>>(&e)) expected *= joint->effective_stiffness(to_ld(s));
              // in units of D_terms e^log_scale (the samples on the axes may fall near a root,
              // where the error relative to |D| itself grows like 1 / eta)
              const double err = static_cast<double>(std::abs(value_ld(d) - expected) /
                                                     (Real(terms) * std::exp(Real(d.value.log_scale))));
              INFO("error against the long-double product, in units of D_terms: " << err);
              // as in the test above: ~1e-14 of rounding, 1e-12 with room
              CHECK(err <= 1e-12);
              worst_plain = std::max(worst_plain, err);
            }
          }
        }
      }
    }
  }
  INFO("worst difference from the per-element formulation, as a fraction of its bound: " << worst_terms
       << "; worst relative error against the long-double product: " << worst_plain);
  CHECK(worst_terms <= 1);
}
