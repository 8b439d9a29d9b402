// SPDX-License-Identifier: MIT
// The Wittrick-Williams count and the natural frequencies it brackets, against closed forms,
// the argument principle and find_eigenvalues (independent algorithms on the same chains).
#include "flexarm/roots/wittrick_williams.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "flexarm/roots/argument_principle.hpp"
#include "flexarm/roots/search.hpp"

using namespace flexarm;

namespace {

const long double kPiL = 3.141592653589793238462643383279502884L;

/// The k-th root (k = 1, 2, ...) of cos b cosh b = sign, in long double by Newton from the
/// asymptotic value (cos b = -sign sech b: b near (k - 1/2) pi, the first ones set by hand).
long double beam_root(int k, int sign) {
  using std::cos;
  using std::cosh;
  using std::sin;
  using std::sinh;
  long double b;
  if (sign < 0) {
    b = k == 1 ? 1.8751040687L : k == 2 ? 4.6940911330L : (k - 0.5L) * kPiL;
  } else {
    b = k == 1 ? 4.7300407449L : (k + 0.5L) * kPiL;
  }
  for (int it = 0; it < 100; ++it) {
    // f = cos b - sign sech b (no overflow), f' = -sin b + sign sech b tanh b
    const long double sech = 1 / cosh(b), f = cos(b) - sign * sech, fp = -sin(b) + sign * sech * std::tanh(b);
    const long double step = f / fp;
    b -= step;
    if (std::fabs(step) < 1e-19L * b) break;
  }
  return b;
}

/// The roots of tan b = tanh b (clamped-pinned, pinned-free), k = 1, 2, ...: near (k + 1/4) pi.
long double tan_tanh_root(int k) {
  long double b = (k + 0.25L) * kPiL;
  for (int it = 0; it < 100; ++it) {
    // f = sin b cosh b - cos b sinh b, divided by cosh b: sin b - cos b tanh b
    const long double t = std::tanh(b), f = std::sin(b) - std::cos(b) * t,
                      fp = std::cos(b) + std::sin(b) * t - std::cos(b) * (1 - t * t);
    const long double step = f / fp;
    b -= step;
    if (std::fabs(step) < 1e-19L * b) break;
  }
  return b;
}

/// Roots counted by the argument principle in |s| < omega (conjugate-symmetric contour), the
/// same sampling rule as the search's certification (4 samples per pi of beta_total on the arc).
int argument_principle_count(const Chain& chain, double omega) {
  RootCountOptions<double> options;
  options.initial_samples = 64 + static_cast<int>(8.0 * detail::beta_growth(chain) * std::sqrt(omega));
  const auto counted = count_roots_in_disc<double>([&chain](const complex& s) { return characteristic(chain, s).value; },
                                                   complex(0), omega, true, options);
  INFO("argument principle status " << to_string(counted.status) << " at omega = " << omega);
  REQUIRE(counted.status == Status::converged);
  return counted.count;
}

/// The conservative test chains: name, chain, and the number of natural frequencies to check.
struct TestChain {
  std::string name;
  Chain chain;
  int modes;
};

std::vector<TestChain> conservative_chains() {
  const Beam half{0.5, 1, 1};
  return {
      {"Fig. 4-1 arm without dampers", Chain({half, RotaryJoint{1e-6, 0, 0, 0, true}, half}, Boundary::clamped, Boundary::free), 12},
      {"Fig. 4-1 arm with case-2 joint gain (kp)", Chain({half, RotaryJoint{1e-6, 0, 2.5, 0, true}, half}, Boundary::clamped, Boundary::free), 12},
      {"clamped-pinned beam", Chain({Beam{1, 1, 1}}, Boundary::clamped, Boundary::pinned), 12},
      {"free-free beam with masses", Chain({PointMass{0.3, 0.01}, Beam{0.6, 2, 1}, PointMass{0.2, 0.0}, Beam{0.4, 2, 1}, PointMass{0.5, 0.02}},
                                           Boundary::free, Boundary::free), 12},
      {"joints, rigid links and a rigid body",
       Chain({Beam{0.3, 2, 0.5}, PointMass{0.2, 0.01}, RigidLink{0.1}, RotaryJoint{5, 0, 0, 0, false}, Beam{0.7, 1, 1.5},
              TranslationalSpring{3, 0}, RigidBody{0.3, 0.02, 0.2, 0.05}, Beam{0.4, 0.5, 1}},
             Boundary::pinned, Boundary::free),
       12},
      {"several beams of different properties, sliding end",
       Chain({Beam{0.2, 5, 0.3}, Beam{0.9, 0.4, 2}, RotaryJoint{2, 0, 0, 0, false}, Beam{0.35, 1.5, 0.7}}, Boundary::sliding, Boundary::clamped),
       12},
      {"free joint (a hinge), pinned-free", Chain({Beam{0.6, 1, 1}, RotaryJoint{0, 0, 0, 0, true}, Beam{0.4, 1, 2}, PointMass{0.1, 0.001}},
                                                  Boundary::pinned, Boundary::free), 10},
      {"ground springs on a free-free beam, rigid link at the end",
       Chain({TranslationalSpring{50, 0}, Beam{1, 1, 1}, TranslationalSpring{20, 0}, RigidLink{0.25}, PointMass{0.4, 0.05}},
             Boundary::free, Boundary::free),
       10},
  };
}

}  // namespace

TEST_CASE("wittrick-williams: the cantilever's count equals the closed-form roots of cos b cosh b = -1 below omega",
          "[wittrick]") {
  // unit beam: omega = b^2. Points just below and just above each of the first 1000 roots
  // (relative 1e-9 in b: 1e-9 b is ~1e6 times the root's rounding, so the closed-form count
  // there is exact), and midway between roots. b reaches 3140: cosh b overflows beyond 710, so
  // this also checks the scaled dynamic stiffness.
  const Chain cantilever({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  int checked = 0;
  for (int k = 1; k <= 1000; k += (k < 50 ? 1 : 7)) {
    const long double b = beam_root(k, -1);
    const double below = static_cast<double>(b * (1 - 1e-9L)), above = static_cast<double>(b * (1 + 1e-9L));
    const double middle = static_cast<double>((b + beam_root(k + 1, -1)) / 2);
    for (const auto& [x, expected] : {std::pair<double, int>{below, k - 1}, {above, k}, {middle, k}}) {
      const auto c = count_natural_frequencies_below(cantilever, x * x);
      INFO("k = " << k << ", b = " << x << ": " << c.message);
      REQUIRE(c.status == Status::converged);
      REQUIRE(c.zero_modes == 0);
      REQUIRE(c.count == expected);
      ++checked;
    }
  }
  CHECK(checked > 300);
  // nothing below 0, and at 0 the count is 0 by definition
  CHECK(count_natural_frequencies_below(cantilever, 0.0).count == 0);
  CHECK_THROWS_AS(count_natural_frequencies_below(cantilever, -1.0), invalid_argument);
}

TEST_CASE("wittrick-williams: the count equals the argument principle's on every conservative test chain", "[wittrick]") {
  // the independent check of issue 13: the argument principle counts the roots of D(s) in
  // |s| < omega, 2 per natural frequency below omega (+-i omega_k; a double root at 0 per
  // rigid-body motion). omega: midway between consecutive eigenvalues found by find_eigenvalues
  // (no root near the contour, so the winding is unambiguous), and a fixed log-spaced set.
  for (const auto& t : conservative_chains()) {
    INFO(t.name);
    REQUIRE(is_conservative(t.chain));
    RootSearchOptions<double> options;
    options.count = 2 * t.modes;
    options.certificate = Certificate::argument_principle;  // the contour's roots: independent of the count
    const auto roots = find_eigenvalues(t.chain, options);
    REQUIRE(roots.certified);
    std::vector<double> omegas;
    for (std::size_t k = 0; k + 2 < roots.roots.size(); k += 2) {
      const double a = std::abs(roots.roots[k].value), b = std::abs(roots.roots[k + 2].value);
      if (b > a * (1 + 1e-6)) omegas.push_back((a + b) / 2);
    }
    for (double omega = 0.05; omega < 2e4; omega *= 3.7) omegas.push_back(omega);
    for (const double omega : omegas) {
      const auto c = count_natural_frequencies_below(t.chain, omega);
      INFO("omega = " << omega << ": " << c.message);
      REQUIRE(c.status == Status::converged);
      CHECK(2 * c.count == argument_principle_count(t.chain, omega));
    }
  }
}

TEST_CASE("wittrick-williams: rigid-body motions from the kinematics agree with the search's zero roots", "[wittrick]") {
  // find_eigenvalues counts the roots at s = 0 by the argument principle in a tiny disc: a
  // double root per rigid motion. The zero modes here come from the kinematics alone.
  struct Case {
    Chain chain;
    int zero_modes;
  };
  const Beam beam{1, 1, 1};
  const RotaryJoint hinge{0, 0, 0, 0, true};
  const std::vector<Case> cases{
      {Chain({beam}, Boundary::free, Boundary::free), 2},
      {Chain({beam}, Boundary::pinned, Boundary::free), 1},
      {Chain({beam}, Boundary::sliding, Boundary::free), 1},
      {Chain({beam}, Boundary::sliding, Boundary::sliding), 1},
      {Chain({beam}, Boundary::pinned, Boundary::pinned), 0},
      {Chain({beam}, Boundary::clamped, Boundary::free), 0},
      {Chain({beam, hinge, beam}, Boundary::clamped, Boundary::free), 1},
      {Chain({beam, hinge, beam}, Boundary::free, Boundary::free), 3},
      {Chain({beam, hinge, beam}, Boundary::pinned, Boundary::pinned), 1},
      {Chain({beam, TranslationalSpring{4, 0}, beam}, Boundary::free, Boundary::free), 1},
      {Chain({TranslationalSpring{4, 0}, beam, TranslationalSpring{4, 0}}, Boundary::free, Boundary::free), 0},
      {Chain({beam, RotaryJoint{0, 0, 3, 0, true}, beam}, Boundary::clamped, Boundary::free), 0},  // kp holds the hinge
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    INFO("case " << i);
    const auto& c = cases[i];
    const auto count = count_natural_frequencies_below(c.chain, 1.0);
    CHECK(count.zero_modes == c.zero_modes);
    RootSearchOptions<double> options;
    options.count = 2 * c.zero_modes + 2;
    options.certificate = Certificate::argument_principle;  // the tiny disc's count, not the kinematics again
    const auto roots = find_eigenvalues(c.chain, options);
    REQUIRE(roots.certified);
    int zeros = 0;
    for (const auto& r : roots.roots) zeros += r.value == complex(0);
    CHECK(zeros == 2 * c.zero_modes);
    // just above the resolution floor (1e-6 omega1) the count sees exactly the rigid motions,
    // as the argument principle does in the same disc
    const double floor = 1.01e-6 * detail::count_frequency_scale(c.chain);
    if (c.zero_modes > 0) {
      const auto low = count_natural_frequencies_below(c.chain, floor);
      INFO(low.message);
      REQUIRE(low.status == Status::converged);
      CHECK(low.count == c.zero_modes);
      CHECK(argument_principle_count(c.chain, floor) == 2 * c.zero_modes);
      // and below it the count refuses rather than guess
      CHECK(count_natural_frequencies_below(c.chain, 0.5 * floor).status == Status::failed);
    }
  }
}

TEST_CASE("wittrick-williams: splitting a beam into pieces does not change the count", "[wittrick]") {
  // J0 and the sign count move between the two terms (a piece is shorter, so its own
  // clamped-clamped frequencies are higher), their sum must not move
  const Beam whole{1.3, 2.0, 0.7};
  auto pieces = [&](std::vector<double> fractions) {
    std::vector<Element> e;
    for (double f : fractions) e.push_back(Beam{whole.length * f, whole.EI, whole.mu});
    return e;
  };
  for (const auto& [left, right] : {std::pair<Boundary, Boundary>{Boundary::clamped, Boundary::free},
                                    {Boundary::free, Boundary::free},
                                    {Boundary::pinned, Boundary::sliding}}) {
    const Chain one({whole}, left, right);
    const std::vector<Chain> split{Chain(pieces({0.5, 0.5}), left, right), Chain(pieces({0.2, 0.3, 0.5}), left, right),
                                   Chain(pieces({0.05, 0.15, 0.1, 0.2, 0.12, 0.18, 0.2}), left, right)};
    int differing_terms = 0;
    for (double omega = 0.7; omega < 3e6; omega *= 1.37) {
      const auto reference = count_natural_frequencies_below(one, omega);
      REQUIRE(reference.status == Status::converged);
      for (const auto& chain : split) {
        const auto c = count_natural_frequencies_below(chain, omega);
        INFO("omega = " << omega << " " << to_string(left) << "-" << to_string(right));
        REQUIRE(c.status == Status::converged);
        CHECK(c.count == reference.count);
        differing_terms += c.member_count != reference.member_count;
      }
    }
    CHECK(differing_terms > 0);  // the identity is not trivial: the split moves counts between the terms
  }
}

TEST_CASE("wittrick-williams: the beam's dynamic stiffness equals the one from its transfer matrix", "[wittrick]") {
  // Independent of the closed form: from T(s) at s = i omega (x = [-w, psi, M, V], psi = -dw/dz),
  // d = (-w, psi) = -(w, theta), F = (M, V); F_0 = T12^-1 (d_L - T11 d_0), F_L = T21 d_0 + T22 F_0;
  // the end loads conjugate to (w_0, theta_0, w_L, theta_L) are (-V_0, M_0, V_L, -M_L) (types.hpp:
  // loads work as +V dw and +M dpsi at a right-hand end, the opposite at a left-hand end).
  const Beam beam{0.8, 1.7, 0.6};
  for (const double b : {1e-3, 0.5, 0.999999, 1.000001, 2.0, 4.0, 7.0}) {
    const double omega = std::pow(b / (beam.length * beam.wavenumber_scale()), 2);
    const auto t = beam.transfer_matrix(complex(0, omega));
    const Eigen::Matrix2cd t11 = t.topLeftCorner<2, 2>(), t12 = t.topRightCorner<2, 2>(), t21 = t.bottomLeftCorner<2, 2>(),
                           t22 = t.bottomRightCorner<2, 2>();
    Eigen::Matrix4d from_t;
    for (int j = 0; j < 4; ++j) {
      Eigen::Vector4d q = Eigen::Vector4d::Zero();
      q(j) = 1;
      const Eigen::Vector2cd d0 = -q.head<2>().cast<complex>(), dl = -q.tail<2>().cast<complex>();
      const Eigen::Vector2cd f0 = t12.inverse() * (dl - t11 * d0), fl = t21 * d0 + t22 * f0;
      from_t.col(j) << -f0(1).real(), f0(0).real(), fl(1).real(), -fl(0).real();
    }
    Eigen::Matrix4d k;
    int j0 = 0;
    REQUIRE(detail::beam_dynamic_stiffness(beam, omega, k, j0));
    // T12^-1 loses up to cond(T12) ~ cosh^2 b digits: at b = 7, ~3e5 eps ~ 1e-10 of the largest entry
    INFO("b = " << b << "\n" << k << "\n" << from_t);
    CHECK((k - from_t).cwiseAbs().maxCoeff() <= 1e-9 * from_t.cwiseAbs().maxCoeff());
    CHECK(j0 == (b > 4.7300407448627 ? 1 : 0));
  }
  // large b: finite (cosh b overflows from b = 710 on)
  Eigen::Matrix4d k;
  int j0 = 0;
  const double omega = std::pow(2e4 / (beam.length * beam.wavenumber_scale()), 2);
  REQUIRE(detail::beam_dynamic_stiffness(beam, omega, k, j0));
  CHECK(k.allFinite());
  // clamped-clamped roots b_n = (n + 1/2) pi to within e^-b_n: those below 2e4 are n <= floor(2e4 / pi - 1/2)
  CHECK(j0 == static_cast<int>(std::floor(2e4 / static_cast<double>(kPiL) - 0.5)));
}

TEST_CASE("wittrick-williams: find_natural_frequencies against closed forms", "[wittrick]") {
  // omega = (b_k / L)^2 sqrt(EI / mu) with b_k from long-double Newton on the frequency
  // equations. 1e-13 relative: the roots of the stable characteristic are within ~1e-15 of the
  // frequency equation (README), the bracket is closed to 4 eps; 1e-13 leaves a factor 100
  struct Case {
    std::string name;
    Chain chain;
    int zero_modes;
    std::function<long double(int)> b;  // k-th flexible root
  };
  const std::vector<Case> cases{
      {"clamped-free", Chain({Beam{1, 1, 1}}, Boundary::clamped, Boundary::free), 0, [](int k) { return beam_root(k, -1); }},
      {"free-free", Chain({Beam{1, 1, 1}}, Boundary::free, Boundary::free), 2, [](int k) { return beam_root(k, 1); }},
      {"clamped-clamped", Chain({Beam{1, 1, 1}}, Boundary::clamped, Boundary::clamped), 0, [](int k) { return beam_root(k, 1); }},
      {"clamped-pinned", Chain({Beam{1, 1, 1}}, Boundary::clamped, Boundary::pinned), 0, [](int k) { return tan_tanh_root(k); }},
      {"pinned-free", Chain({Beam{1, 1, 1}}, Boundary::pinned, Boundary::free), 1, [](int k) { return tan_tanh_root(k); }},
      {"pinned-pinned", Chain({Beam{1, 1, 1}}, Boundary::pinned, Boundary::pinned), 0, [](int k) { return k * kPiL; }},
      {"sliding-sliding", Chain({Beam{1, 1, 1}}, Boundary::sliding, Boundary::sliding), 1, [](int k) { return k * kPiL; }},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const int n = 100;
    const auto set = find_natural_frequencies(c.chain, n);
    INFO(set.roots.message);
    REQUIRE(set.roots.status == Status::converged);
    REQUIRE(set.roots.certified);
    REQUIRE(static_cast<int>(set.frequencies.size()) == n);
    CHECK(set.zero_modes == c.zero_modes);
    CHECK(set.roots.roots.size() == static_cast<std::size_t>(2 * n));
    CHECK(*set.roots.counted_in_disc == 2 * n);
    double worst = 0;
    for (int k = 0; k < n; ++k) {
      if (k < c.zero_modes) {
        CHECK(set.frequencies[static_cast<std::size_t>(k)] == 0.0);
        continue;
      }
      const long double b = c.b(k - c.zero_modes + 1);
      const double exact = static_cast<double>(b * b);
      worst = std::max(worst, std::abs(set.frequencies[static_cast<std::size_t>(k)] - exact) / exact);
    }
    CHECK(worst <= 1e-13);
    // roots are +-i omega, conjugates adjacent, ordered
    for (std::size_t k = 2 * static_cast<std::size_t>(c.zero_modes); k < set.roots.roots.size(); k += 2) {
      CHECK(set.roots.roots[k].value == std::conj(set.roots.roots[k + 1].value));
      CHECK(set.roots.roots[k + 1].value.imag() == set.frequencies[k / 2]);
    }
  }
}

TEST_CASE("wittrick-williams: find_natural_frequencies agrees with find_eigenvalues' contour on every conservative test chain",
          "[wittrick]") {
  // two independent searches on the same D(s): Muller stops at 1e-13 relative (MullerOptions),
  // the bracket here at 4 eps, so 1e-12 relative covers both stopping rules with a factor of ten
  for (const auto& t : conservative_chains()) {
    INFO(t.name);
    const auto set = find_natural_frequencies(t.chain, t.modes);
    INFO(set.roots.message);
    REQUIRE(set.roots.certified);
    RootSearchOptions<double> options;
    options.count = 2 * t.modes;
    options.certificate = Certificate::argument_principle;  // the contour search, independent of the count
    const auto roots = find_eigenvalues(t.chain, options);
    REQUIRE(roots.certified);
    REQUIRE(set.roots.roots.size() == roots.roots.size());
    for (std::size_t k = 0; k < roots.roots.size(); ++k) {
      const complex a = set.roots.roots[k].value, b = roots.roots[k].value;
      INFO("root " << k << ": " << a << " against " << b);
      if (b == complex(0)) {
        CHECK(a == complex(0));
      } else {
        CHECK(std::abs(b.real()) <= 1e-12 * std::abs(b));  // conservative: the search finds them on the axis too
        CHECK(std::abs(a - b) <= 1e-12 * std::abs(b));
        // the reported residual is the characteristic's at the root, for both conjugates
        CHECK(set.roots.roots[k].residual == characteristic(t.chain, a).relative);
      }
    }
    // fewer evaluations than the contour-certified search (the point of the count)
    CHECK(set.roots.evaluations < roots.evaluations);
  }
}

TEST_CASE("wittrick-williams: a chain without beams has a finite spectrum, found whole", "[wittrick]") {
  // a rigid body on two ground springs (free ends): the 2 x 2 problem K - omega^2 M, solved here
  // by Eigen's generalised symmetric eigen-solver (independent); plus a mass on one spring
  const double k1 = 3.0, k2 = 5.0, m = 2.0, j = 0.4, l = 1.2, e = 0.5;
  const Chain body({TranslationalSpring{k1, 0}, RigidBody{m, j, l, e}, TranslationalSpring{k2, 0}}, Boundary::free, Boundary::free);
  // DOFs (w, theta) of the centre: the springs at -e and l - e
  Eigen::Matrix2d kk, mm;
  kk << k1 + k2, -k1 * e + k2 * (l - e), -k1 * e + k2 * (l - e), k1 * e * e + k2 * (l - e) * (l - e);
  mm << m, 0, 0, j;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(kk, mm);
  const auto set = find_natural_frequencies(body, 5);
  INFO(set.roots.message);
  REQUIRE(set.roots.certified);
  REQUIRE(set.frequencies.size() == 2u);
  // 1e-13: the sign change of a polynomial D, closed to 4 eps; the eigen-solver's own error ~1e-15
  for (int i = 0; i < 2; ++i)
    CHECK(std::abs(set.frequencies[static_cast<std::size_t>(i)] - std::sqrt(es.eigenvalues()(i))) <= 1e-13 * std::sqrt(es.eigenvalues()(i)));
  // a mass with rotary inertia on one spring: the rotation is a rigid motion, the bounce sqrt(k/m)
  const Chain bounce({TranslationalSpring{k1, 0}, PointMass{m, j}}, Boundary::free, Boundary::free);
  const auto b = find_natural_frequencies(bounce, 3);
  REQUIRE(b.roots.certified);
  REQUIRE(b.frequencies.size() == 2u);
  CHECK(b.zero_modes == 1);
  CHECK(b.frequencies[0] == 0.0);
  CHECK(std::abs(b.frequencies[1] - std::sqrt(k1 / m)) <= 1e-13 * std::sqrt(k1 / m));
}

TEST_CASE("wittrick-williams: a damped chain or a negative joint spring is refused with its reason", "[wittrick]") {
  const Beam half{0.5, 1, 1};
  const Chain damped({half, RotaryJoint{1e-6, 0.05, 0, 0, true}, half}, Boundary::clamped, Boundary::free);
  const auto check = is_conservative(damped);
  CHECK_FALSE(check);
  CHECK_THAT(check.reason, Catch::Contains("/chain/1/damping") && Catch::Contains("find_eigenvalues"));
  const auto count = count_natural_frequencies_below(damped, 10.0);
  CHECK(count.status == Status::failed);
  CHECK_THAT(count.message, Catch::Contains("not a conservative chain"));
  const auto set = find_natural_frequencies(damped, 5);
  CHECK(set.roots.status == Status::failed);
  CHECK_FALSE(set.roots.certified);
  CHECK(set.roots.roots.empty());
  CHECK_THAT(set.roots.message, Catch::Contains("damping"));
  // velocity feedback alone, a damped ground spring, and a negative effective joint stiffness
  CHECK_FALSE(is_conservative(Chain({half, RotaryJoint{1, 0, 0, 0.3, true}, half}, Boundary::clamped, Boundary::free)));
  CHECK_FALSE(is_conservative(Chain({half, TranslationalSpring{1, 0.1}}, Boundary::clamped, Boundary::free)));
  const auto negative = is_conservative(Chain({half, RotaryJoint{1, 0, -2, 0, true}, half}, Boundary::clamped, Boundary::free));
  CHECK_FALSE(negative);
  CHECK_THAT(negative.reason, Catch::Contains("stiffness + position_gain"));
  // a damper cancelled exactly by a negative velocity gain leaves a conservative joint
  CHECK(is_conservative(Chain({half, RotaryJoint{1, 0.2, 0, -0.2, true}, half}, Boundary::clamped, Boundary::free)));
  CHECK_THROWS_AS(find_natural_frequencies(Chain({half}, Boundary::clamped, Boundary::free), 0), invalid_argument);
}

TEST_CASE("wittrick-williams: a massless mechanism is reported, not counted", "[wittrick]") {
  // a hinge followed by a massless link at a free end: the link turns with no stiffness and no
  // inertia, the stiffness is singular at every omega (D vanishes identically)
  const Chain chain({Beam{1, 1, 1}, RotaryJoint{0, 0, 0, 0, false}, RigidLink{0.3}}, Boundary::clamped, Boundary::free);
  const auto c = count_natural_frequencies_below(chain, 5.0);
  CHECK(c.status == Status::failed);
  CHECK_THAT(c.message, Catch::Contains("without inertia"));
  const auto set = find_natural_frequencies(chain, 3);
  CHECK(set.roots.status == Status::failed);
}
