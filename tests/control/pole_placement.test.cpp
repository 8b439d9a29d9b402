// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "flexarm/control/pole_placement.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "flexarm/roots/search.hpp"
#include "support/paper_example.hpp"

using namespace flexarm;
using CM = Eigen::MatrixXcd;

namespace {

/// The test's own measure of a placement, independent of PolePlacement's error field: the
/// Hausdorff distance between eig(A - B K) (a fresh eigen-solve) and the requested poles, each
/// distance relative to max(|p|, 1e-3 max |p|) (the documented default scale). For requested
/// poles separated by more than twice this distance it equals the error of the one-to-one
/// matching.
double placement_error(const CM& a, const CM& b, const CM& k, const std::vector<complex>& poles) {
  Eigen::ComplexEigenSolver<CM> es(a - b * k, false);
  double largest = 0;
  for (const auto& p : poles) largest = std::max(largest, std::abs(p));
  const double floor = largest > 0 ? 1e-3 * largest : 1.0;
  double worst = 0;
  for (const auto& p : poles) {
    double best = 1e300;
    for (int i = 0; i < es.eigenvalues().size(); ++i) best = std::min(best, std::abs(es.eigenvalues()(i) - p));
    worst = std::max(worst, best / std::max(std::abs(p), floor));
  }
  for (int i = 0; i < es.eigenvalues().size(); ++i) {
    double best = 1e300;
    for (const auto& p : poles) best = std::min(best, std::abs(es.eigenvalues()(i) - p) / std::max(std::abs(p), floor));
    worst = std::max(worst, best);
  }
  return worst;
}

/// The smallest distance between two requested poles, relative as in placement_error.
double separation(const std::vector<complex>& poles) {
  double largest = 0;
  for (const auto& p : poles) largest = std::max(largest, std::abs(p));
  double smallest = 1e300;
  for (std::size_t j = 0; j < poles.size(); ++j)
    for (std::size_t k = j + 1; k < poles.size(); ++k)
      smallest = std::min(smallest, std::abs(poles[j] - poles[k]) / std::max(std::abs(poles[j]), 1e-3 * largest));
  return smallest;
}

/// A modal model as the design loop builds it: diagonal A of lightly damped conjugate pairs
/// (|s| log-uniform in [1, 100] rad/s, damping 0.001-0.05; odd n adds one real mode), random B
/// with conjugate rows for conjugate modes, the targets each pair moved to damping 0.1-0.7 at
/// the same |s| (the real mode to twice its rate).
struct Modal {
  CM a, b;
  std::vector<complex> poles;
};
Modal random_modal(std::mt19937& rng, int n, int m) {
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> n01;
  Modal s{CM::Zero(n, n), CM(n, m), {}};
  int i = 0;
  while (i + 1 < n) {
    const double w = std::pow(10.0, 2 * u01(rng)), z = 0.001 + 0.049 * u01(rng), zt = 0.1 + 0.6 * u01(rng);
    const complex l(-z * w, w * std::sqrt(1 - z * z)), p(-zt * w, w * std::sqrt(1 - zt * zt));
    s.a(i, i) = l;
    s.a(i + 1, i + 1) = std::conj(l);
    for (int k = 0; k < m; ++k) {
      const complex v(n01(rng), n01(rng));
      s.b(i, k) = v;
      s.b(i + 1, k) = std::conj(v);
    }
    s.poles.push_back(p);
    s.poles.push_back(std::conj(p));
    i += 2;
  }
  if (i < n) {
    const double w = 1 + 10 * u01(rng);
    s.a(i, i) = -w;
    for (int k = 0; k < m; ++k) s.b(i, k) = n01(rng);
    s.poles.push_back(-2 * w);
  }
  return s;
}

/// The 10-state model: five cantilever pairs (|s| = (beta_k L)^2 for a unit beam,
/// damping 0.005), the tip input (mode shape at the tip +-2), each pair moved to damping 0.1.
Modal cantilever(int pairs, double target_damping) {
  Modal s{CM::Zero(2 * pairs, 2 * pairs), CM(2 * pairs, 1), {}};
  for (int k = 0; k < pairs; ++k) {
    const double bl = k == 0 ? 1.87510407 : k == 1 ? 4.69409113 : k == 2 ? 7.85475744 : (k + 0.5) * M_PI;
    const double w = bl * bl, z = 0.005;
    const complex l(-z * w, w * std::sqrt(1 - z * z));
    const complex p(-target_damping * w, w * std::sqrt(1 - target_damping * target_damping));
    s.a(2 * k, 2 * k) = l;
    s.a(2 * k + 1, 2 * k + 1) = std::conj(l);
    s.b(2 * k, 0) = s.b(2 * k + 1, 0) = (k % 2 ? -2.0 : 2.0);
    s.poles.push_back(p);
    s.poles.push_back(std::conj(p));
  }
  return s;
}

/// A random unitary matrix (QR of a Gaussian matrix).
CM random_unitary(std::mt19937& rng, int n) {
  std::normal_distribution<double> n01;
  CM g(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g(i, j) = {n01(rng), n01(rng)};
  Eigen::HouseholderQR<CM> qr(g);
  return qr.householderQ() * CM::Identity(n, n);
}

}  // namespace

TEST_CASE("the Hessenberg method places the poles of random complex single-input systems", "[control][placement]") {
  std::mt19937 rng(42);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 2 + trial % 5;
    CM a(n, n), b(n, 1);
    for (int i = 0; i < n; ++i) {
      b(i, 0) = {n01(rng), n01(rng)};
      for (int j = 0; j < n; ++j) a(i, j) = {n01(rng), n01(rng)};
    }
    std::vector<complex> poles;
    for (int i = 0; i < n; ++i) poles.push_back({-1.0 - i, 0.5 * i});
    const auto r = place_poles_single_input<double>(a, b.col(0), poles);
    INFO("trial " << trial << ": " << r.warning);
    REQUIRE(r.status == Status::converged);
    CHECK(r.method == "Hessenberg eigenvectors");
    // a backward-stable placement moves pole j by about kappa_j eps |A - B K|; these small
    // systems stay below 1e-10
    const double error = placement_error(a, b, r.K, poles);
    CHECK(error <= 1e-13 * std::max(1.0, r.condition) * std::max(1.0, (a - b * r.K).norm()));
    CHECK(r.pole_error <= 1e-8);
    // one input: the gain is unique, so Ackermann's formula (accurate to cond(P) eps at this
    // order) must agree on K itself
    const auto ack = ackermann<double>(a, b.col(0), poles);
    CHECK((r.K - ack.K).norm() <= 1e-13 * std::max(1.0, ack.condition) * ack.K.norm());
  }
}

TEST_CASE("the paper's sign convention: A - b k' has the requested poles", "[control][placement]") {
  // a double integrator: k = [w^2, 2 zeta w] in phase-variable form
  CM a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const auto r = place_poles_single_input<double>(a, b.col(0), {{-1, 1}, {-1, -1}});
  REQUIRE(r.status == Status::converged);
  CHECK(std::abs(r.K(0, 0) - complex(2, 0)) < 1e-14);  // w^2 = 2 (a 2x2 solve: rounding only)
  CHECK(std::abs(r.K(0, 1) - complex(2, 0)) < 1e-14);  // 2 zeta w = 2
}

TEST_CASE("KNV places several-input poles of random real systems with a real gain", "[control][placement][knv]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 3 + trial % 4, m = 2 + trial % 2;
    CM a(n, n), b(n, m);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) b(i, j) = n01(rng);
      for (int j = 0; j < n; ++j) a(i, j) = n01(rng);
    }
    // real data, conjugate-closed poles: the gain must come out real
    std::vector<complex> poles{{-1, 2}, {-1, -2}, {-3, 0}};
    for (int i = 3; i < n; ++i) poles.push_back({-4.0 - i, 0});
    const auto r = place_poles<double>(a, b, poles);
    INFO("trial " << trial << ": " << r.warning);
    REQUIRE(r.status == Status::converged);
    CHECK(r.K.imag().cwiseAbs().maxCoeff() == 0.0);
    // KNV's eigenvectors are well conditioned: kappa eps |A - B K| bounds the error
    CHECK(placement_error(a, b, r.K, poles) <= 1e-13 * std::max(1.0, r.condition) * std::max(1.0, (a - b * r.K).norm()));
    // the reported poles are the achieved ones: each within 1e-8 of an eigenvalue of A - B K
    Eigen::ComplexEigenSolver<CM> es(a - b * r.K, false);
    REQUIRE(r.achieved_poles.size() == poles.size());
    for (const auto& q : r.achieved_poles) {
      double best = 1e300;
      for (int i = 0; i < n; ++i) best = std::min(best, std::abs(es.eigenvalues()(i) - q));
      CHECK(best <= 1e-8 * std::abs(q));
    }
    // one input: place_poles delegates to place_poles_single_input
    const auto single = place_poles<double>(a, b.leftCols(1), poles);
    const auto direct = place_poles_single_input<double>(a, b.col(0), poles);
    CHECK((single.K - direct.K).norm() <= 1e-14 * direct.K.norm());  // the same computation
  }
}

TEST_CASE("placement property: random modal systems of 2-60 states, 1-3 inputs", "[control][placement][property]") {
  std::mt19937 rng(20261216);
  int converged[4] = {0, 0, 0, 0}, trials[4] = {0, 0, 0, 0}, small_single = 0, small_single_converged = 0;
  for (int n = 2; n <= 60; ++n)
    for (int m = 1; m <= 3; ++m) {
      if (m >= n) continue;
      const Modal s = random_modal(rng, n, m);
      const auto r = place_poles<double>(s.a, s.b, s.poles);
      const double error = placement_error(s.a, s.b, r.K, s.poles);
      INFO("n = " << n << ", m = " << m << ", " << r.method << ": status " << to_string(r.status) << ", error " << error
                  << ", own " << r.pole_error << ", condition " << r.condition << ", " << r.warning);
      ++trials[m];
      if (r.status == Status::converged) {
        ++converged[m];
        // the request's poles are at least 1e-4 apart (relative): the Hausdorff distance is
        // the matching error
        REQUIRE(separation(s.poles) > 1e-4);
        // the property: converged means within 1e-8 of the request, by an independent check
        CHECK(error <= 1e-8);
        CHECK(r.pole_error <= 1e-8);
      } else {
        CHECK_FALSE(r.warning.empty());  // a failure says why
      }
      if (m == 1 && n <= 20) {
        ++small_single;
        if (r.status == Status::converged) ++small_single_converged;
      }
    }
  // not a property that holds by failing everything: with two or three inputs KNV places every
  // one of these (measured: all), with one input every model up to 20 states (measured: 19 of
  // 19); beyond that a single input must move up to 30 pairs spread over two decades, and the
  // closed loop becomes so sensitive (condition 1e6-1e10) that no method places it to 1e-8
  CHECK(converged[2] == trials[2]);
  CHECK(converged[3] == trials[3]);
  CHECK(small_single_converged == small_single);
}

TEST_CASE("the issue's 10-state case: five cantilever pairs moved to damping 0.1", "[control][placement]") {
  const Modal s = cantilever(5, 0.1);
  const auto r = place_poles<double>(s.a, s.b, s.poles);
  INFO(r.warning);
  REQUIRE(r.status == Status::converged);
  CHECK(r.method == "modal closed form");
  // a well-conditioned placement (condition ~1): rounding level, 1e-12 leaves a margin of 1e3
  CHECK(placement_error(s.a, s.b, r.K, s.poles) <= 1e-12);
  CHECK(r.pole_error <= 1e-12);  // the certificate's bound
  // Ackermann on the same model (issue 11: 10 % off with status converged) is wrong and now
  // says so: cond of the controllability matrix ~1e20
  const auto ack = ackermann<double>(s.a, s.b.col(0), s.poles);
  CHECK(placement_error(s.a, s.b, ack.K, s.poles) > 1e-4);
  CHECK(ack.status != Status::converged);
  // an independent method on the same system in other coordinates: A' = T A T^H, b' = T b has
  // the gain K' = K T^H, found by the Hessenberg method (no diagonal A)
  std::mt19937 rng(3);
  const CM t = random_unitary(rng, 10);
  const CM a2 = t * s.a * t.adjoint(), b2 = t * s.b;
  const auto r2 = place_poles<double>(a2, b2, s.poles);
  REQUIRE(r2.status == Status::converged);
  CHECK(r2.method == "Hessenberg eigenvectors");
  // both gains agree to the problem's conditioning (kappa ~1, |K| ~ 100): 1e-10 relative
  CHECK((r2.K - r.K * t.adjoint()).norm() <= 1e-10 * r.K.norm());
}

TEST_CASE("modal closed form against the Hessenberg method on random modal models", "[control][placement]") {
  std::mt19937 rng(11);
  for (int n = 2; n <= 16; n += 2) {
    const Modal s = random_modal(rng, n, 1);
    const auto r = place_poles<double>(s.a, s.b, s.poles);
    const CM t = random_unitary(rng, n);
    const auto r2 = place_poles<double>(CM(t * s.a * t.adjoint()), CM(t * s.b), s.poles);
    INFO("n = " << n << ": " << r.warning << " / " << r2.warning);
    REQUIRE(r.status == Status::converged);
    REQUIRE(r2.status == Status::converged);
    // the unique gain, computed twice: they agree to about condition * eps (relative)
    CHECK((r2.K - r.K * t.adjoint()).norm() <= 1e-13 * std::max(1.0, r.condition) * r.K.norm());
  }
}

TEST_CASE("B square: any eigenvector basis, a real gain for real data", "[control][placement][knv]") {
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  for (int n : {1, 2, 5, 8}) {
    CM a(n, n), b(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        a(i, j) = n01(rng);
        b(i, j) = n01(rng);
      }
    std::vector<complex> poles;
    while (static_cast<int>(poles.size()) + 2 <= n) {
      const complex p(-1.0 - static_cast<double>(poles.size()), 1.0 + 0.5 * static_cast<double>(poles.size()));
      poles.push_back(p);
      poles.push_back(std::conj(p));
    }
    if (static_cast<int>(poles.size()) < n) poles.push_back(-7.0);
    const auto r = place_poles<double>(a, b, poles);
    INFO("n = " << n << ": " << r.warning);
    REQUIRE(r.status == Status::converged);
    CHECK(r.method == (n == 1 ? "modal closed form" : "square B"));
    CHECK(r.K.imag().cwiseAbs().maxCoeff() == 0.0);
    // a normal closed loop (kappa = 1): poles within rounding of |A - B K|
    CHECK(placement_error(a, b, r.K, poles) <= 1e-13 * std::max(1.0, (a - b * r.K).norm()));
    if (n > 1) {
      const CM closed = a - b * r.K;
      // the closed loop is normal (orthonormal eigenvectors), to the rounding of B^{-1}
      CHECK((closed * closed.adjoint() - closed.adjoint() * closed).norm() <= 1e-10 * closed.squaredNorm());
      CHECK(r.condition == 1.0);
    }
  }
  // a pole repeated n times is fine with n inputs: diag(p) has n eigenvectors
  CM a = CM::Random(4, 4), b = CM::Random(4, 4);
  const auto r = place_poles<double>(a, b, {-2.0, -2.0, -2.0, -2.0});
  REQUIRE(r.status == Status::converged);
  CHECK((a - b * r.K - CM::Identity(4, 4) * -2.0).norm() <= 1e-12 * std::max(1.0, r.K.norm() * b.norm()));
  // a singular square B (complex data: the complex SVD's combinations) is placed through its two
  // independent columns; the bound is the KNV one (kappa eps |A - B K|)
  CM singular = CM::Random(3, 3);
  singular.col(2) = singular.col(0);
  const CM a3 = CM::Random(3, 3);
  const std::vector<complex> three{-1.0, -2.0, -3.0};
  const auto s = place_poles<double>(a3, singular, three);
  INFO(s.method << " " << s.warning);
  REQUIRE(s.status == Status::converged);
  CHECK(s.method.find("2 independent combinations of the 3 inputs") != std::string::npos);
  CHECK(placement_error(a3, singular, s.K, three) <= 1e-12 * std::max(1.0, s.condition) * std::max(1.0, (a3 - singular * s.K).norm()));
}

TEST_CASE("a requested pole equal to an open-loop eigenvalue", "[control][placement]") {
  std::mt19937 rng(17);
  SECTION("diagonal A, one input: that mode keeps its eigenvalue, k_i = 0") {
    const Modal s0 = random_modal(rng, 6, 1);
    Modal s = s0;
    s.poles[2] = s.a(2, 2);  // the second pair keeps one of its members...
    s.poles[3] = s.a(3, 3);  // ...and its conjugate
    const auto r = place_poles<double>(s.a, s.b, s.poles);
    INFO(r.warning);
    REQUIRE(r.status == Status::converged);
    // r_i = prod_j (l_i - p_j) / ... has the factor l_i - p_j = 0 exactly
    CHECK(r.K(0, 2) == complex(0, 0));
    CHECK(r.K(0, 3) == complex(0, 0));
    CHECK(placement_error(s.a, s.b, r.K, s.poles) <= 1e-10);  // condition ~10: rounding level with margin
  }
  SECTION("general A, one input") {
    CM a(3, 3), b(3, 1);
    a << -1, 2, 0, 0, -2, 1, 1, 0, -3;
    b << 0, 0, 1;
    Eigen::ComplexEigenSolver<CM> es(a, false);
    const std::vector<complex> poles{es.eigenvalues()(0), {-4, 1}, {-4, -1}};
    const auto r = place_poles<double>(a, b, poles);
    INFO(r.warning);
    REQUIRE(r.status == Status::converged);
    CHECK(placement_error(a, b, r.K, poles) <= 1e-12);  // a 3-state well-scaled system
  }
  SECTION("diagonal A, two inputs: the eigenvector space comes from the null space") {
    const Modal s0 = random_modal(rng, 8, 2);
    Modal s = s0;
    s.poles[0] = s.a(0, 0);
    s.poles[1] = s.a(1, 1);
    const auto r = place_poles<double>(s.a, s.b, s.poles);
    INFO(r.warning);
    REQUIRE(r.status == Status::converged);
    CHECK(placement_error(s.a, s.b, r.K, s.poles) <= 1e-10);
  }
}

TEST_CASE("repeated targets with one input: a Jordan block, reported as sensitive", "[control][placement]") {
  // diagonal A: the closed form holds for any targets
  CM a = CM::Zero(3, 3), b(3, 1);
  a(0, 0) = -1;
  a(1, 1) = -2;
  a(2, 2) = -3;
  b << 1, 2, 3;
  const std::vector<complex> poles{-4.0, -4.0, -5.0};
  for (const bool rotate : {false, true}) {
    CM a2 = a, b2 = b;
    if (rotate) {  // the same system in other coordinates: the Hessenberg method and its Jordan chain
      std::mt19937 rng(23);
      const CM t = random_unitary(rng, 3);
      a2 = t * a * t.adjoint();
      b2 = t * b;
    }
    const auto r = place_poles<double>(a2, b2, poles);
    INFO((rotate ? "rotated: " : "diagonal: ") << r.warning);
    REQUIRE(r.K.size() == 3);
    // independent check: the closed-loop characteristic polynomial is (s + 4)^2 (s + 5), at
    // points away from the roots (relative 1e-12: a few roundings of 3x3 determinants)
    for (const complex z : {complex(0, 0), complex(1, 1), complex(-2, 3), complex(-6, -1)}) {
      const complex got = (z * CM::Identity(3, 3) - (a2 - b2 * r.K)).determinant();
      const complex want = (z + 4.0) * (z + 4.0) * (z + 5.0);
      CHECK(std::abs(got - want) <= 1e-12 * std::max(1.0, std::abs(want)) * std::max(1.0, r.K.norm()));
    }
    // a double pole splits by about sqrt(eps |A - b K|) under rounding: ~1e-8, so the verdict at
    // the default tolerance is the eigen-solve's; it must agree with the independent one
    const double error = placement_error(a2, b2, r.K, poles);
    CHECK((r.status == Status::converged) == (error <= 1e-8));
    CHECK(r.condition > 1e6);  // defective, or nearly so
    PolePlacementOptions<double> loose;
    loose.pole_tolerance = 1e-5;  // sqrt(eps) with a margin of 100
    CHECK(place_poles<double>(a2, b2, poles, loose).status == Status::converged);
  }
}

TEST_CASE("an uncontrollable mode is a status naming the mode, not a crash", "[control][placement][errors]") {
  CM a = CM::Zero(3, 3), b(3, 1);
  a(0, 0) = -1;
  a(1, 1) = -2;
  a(2, 2) = -3;
  b << 1, 0, 1;  // the second mode is not reachable
  const auto r = place_poles_single_input<double>(a, b.col(0), {{-3, 0}, {-4, 0}, {-5, 0}});
  CHECK(r.status == Status::failed);
  CHECK(r.warning.find("mode 1") != std::string::npos);
  CHECK(r.warning.find("not controllable") != std::string::npos);
  CHECK_THROWS_AS(place_poles_single_input<double>(a, b.col(0), {{-3, 0}}), invalid_argument);
  // a repeated eigenvalue of a diagonal A cannot be moved apart by one input
  CM a2 = a;
  a2(2, 2) = -1;
  const auto r2 = place_poles_single_input<double>(a2, CM::Ones(3, 1).col(0), {-3.0, -4.0, -5.0});
  CHECK(r2.status == Status::failed);
  CHECK(r2.warning.find("modes 0 and 2") != std::string::npos);
  // several inputs: a zero row of B
  CM b3(3, 2);
  b3 << 1, 0, 0, 1, 0, 0;
  const auto r3 = place_poles<double>(a, b3, {-3.0, -4.0, -5.0});
  CHECK(r3.status == Status::failed);
  CHECK(r3.warning.find("mode 2") != std::string::npos);
  // a general A: the controllable subspace's dimension is named
  std::mt19937 rng(29);
  const CM t = random_unitary(rng, 3);
  const auto r4 = place_poles<double>(CM(t * a * t.adjoint()), CM(t * b), {-3.0, -4.0, -5.0});
  CHECK(r4.status == Status::failed);
  CHECK(r4.warning.find("dimension 2 of 3") != std::string::npos);
  // bad input
  CM nan = a;
  nan(0, 1) = std::nan("");
  CHECK_THROWS_AS(place_poles<double>(nan, CM(b), {-3.0, -4.0, -5.0}), invalid_argument);
}

TEST_CASE("real data and conjugate-closed targets give a real K", "[control][placement]") {
  std::mt19937 rng(31);
  std::normal_distribution<double> n01;
  for (int m : {1, 2, 3}) {
    const int n = 7;
    CM a(n, n), b(n, m);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) a(i, j) = n01(rng);
      for (int j = 0; j < m; ++j) b(i, j) = n01(rng);
    }
    const std::vector<complex> poles{{-1, 1}, {-1, -1}, {-2, 0.5}, {-2, -0.5}, {-3, 2}, {-3, -2}, -1.5};
    const auto r = place_poles<double>(a, b, poles);
    INFO("m = " << m << ": " << r.warning);
    REQUIRE(r.status == Status::converged);
    CHECK(r.K.imag().cwiseAbs().maxCoeff() == 0.0);
    CHECK(placement_error(a, b, r.K, poles) <= 1e-13 * std::max(1.0, r.condition) * std::max(1.0, (a - b * r.K).norm()));
  }
}

TEST_CASE("the paper's 2-state case: the Fig. 4-1 arm's modal model, one joint torque", "[control][placement][paper]") {
  // the first iteration of Table 4-2's flexible case: the open-loop dominant pair and its
  // fitted B (one input), moved to -1.36 +- 1.36i
  RootSearchOptions<double> search;
  search.count = 2;
  const auto roots = find_eigenvalues(testing::paper_arm(), search);
  REQUIRE(roots.roots.size() >= 2);
  Eigen::VectorXcd lambda(2);
  lambda << roots.roots[0].value, roots.roots[1].value;
  const auto model = build_modal_model(Plant(testing::paper_arm(), testing::paper_sensors(), testing::paper_actuators()), lambda);
  const std::vector<complex> poles{{-1.36, 1.36}, {-1.36, -1.36}};
  const auto r = place_poles<double>(model.A(), model.B, poles);
  INFO(r.warning);
  REQUIRE(r.status == Status::converged);
  CHECK(r.method == "modal closed form");
  // independent: for 2 x 2 the trace and determinant of A - b k are the characteristic
  // polynomial's coefficients, s^2 + 2.72 s + 3.6992 (1e-12: a few roundings)
  const CM closed = model.A() - model.B * r.K;
  const double size = closed.cwiseAbs().maxCoeff();
  INFO("trace " << closed.trace() << ", determinant " << closed.determinant() << ", largest entry " << size);
  // the entries of A - b k are ~|b k| = `size`, so the 2x2 determinant carries rounding of
  // ~size^2 eps: 10 eps size^2 (and 10 eps size for the trace)
  CHECK(std::abs(closed.trace() - complex(-2.72, 0)) <= 10 * 2.2e-16 * std::max(2.72, size));
  CHECK(std::abs(closed.determinant() - complex(3.6992, 0)) <= 10 * 2.2e-16 * std::max(3.6992, size * size));
  // and Ackermann's formula, exact enough at order 2, gives the same unique gain
  const auto ack = ackermann<double>(model.A(), model.B.col(0), poles);
  CHECK((ack.K - r.K).norm() <= 1e-12 * std::max(1.0, ack.condition) * r.K.norm());
}

TEST_CASE("KNV in real arithmetic (8+ states with the conjugate structure): real data and modal models",
          "[control][placement][knv]") {
  // the closed loop's eigenvalue condition number by an eigen-solve, kappa_j = |x_j| |y_j| (y_j
  // the rows of X^{-1}): independent of the sweeps' updated inverse that PolePlacement::condition
  // comes from
  const auto eigen_condition = [](const CM& closed) {
    Eigen::ComplexEigenSolver<CM> es(closed, true);
    const CM left = es.eigenvectors().inverse();
    double worst = 0;
    for (int j = 0; j < closed.rows(); ++j) worst = std::max(worst, es.eigenvectors().col(j).norm() * left.row(j).norm());
    return worst;
  };
  SECTION("real data (Hessenberg coordinates)") {
    std::mt19937 rng(11);
    std::normal_distribution<double> n01;
    for (int trial = 0; trial < 6; ++trial) {
      const int n = 8 + 2 * trial, m = 2 + trial % 2;
      CM a(n, n), b(n, m);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) b(i, j) = n01(rng);
        for (int j = 0; j < n; ++j) a(i, j) = n01(rng);
      }
      std::vector<complex> poles;
      for (int i = 0; i < n / 2; ++i) {
        poles.push_back({-1.0 - i, 1.0 + 0.5 * i});
        poles.push_back({-1.0 - i, -1.0 - 0.5 * i});
      }
      if (trial % 2) poles[0] = -20.0, poles[1] = -21.0;  // real poles too (a rank-one step)
      const auto r = place_poles<double>(a, b, poles);
      INFO("n = " << n << ", m = " << m << ": " << r.warning);
      REQUIRE(r.status == Status::converged);
      CHECK(r.K.imag().cwiseAbs().maxCoeff() == 0.0);
      // as for the smaller real systems: kappa eps |A - B K| bounds the error
      CHECK(placement_error(a, b, r.K, poles) <= 1e-13 * std::max(1.0, r.condition) * std::max(1.0, (a - b * r.K).norm()));
      // the condition number from the rank-two updated Y^{-1} against the eigen-solve's: both are
      // first-order exact, the updates add rounding of about sweeps * n * eps * cond(X)^2, far
      // below 1e-6 for these cond < 1e3
      const double reference = eigen_condition(a - b * r.K);
      CHECK(std::abs(r.condition - reference) <= 1e-6 * reference);
    }
  }
  SECTION("modal model: conjugate rows, a gain with the same structure") {
    std::mt19937 rng(12);
    for (int n : {8, 9, 20, 41})
      for (int m : {2, 3}) {
        const Modal s = random_modal(rng, n, m);
        const auto r = place_poles<double>(s.a, s.b, s.poles);
        INFO("n = " << n << ", m = " << m << ": " << r.warning);
        REQUIRE(r.status == Status::converged);
        CHECK(placement_error(s.a, s.b, r.K, s.poles) <= 1e-8);
        // conjugate states (i, i + 1) and conjugate poles with conjugate eigenvectors (the
        // follower x_k = P conj x_j) make K's column i + 1 the conjugate of column i, i.e. a
        // real gain in real coordinates; only the final solve K X = W rounds it, by about
        // eps cond(X) |K| (cond(X) < 1e3 here, so 1e-10 leaves a margin of 1e3)
        for (int i = 0; i + 1 < n; i += 2) CHECK((r.K.col(i + 1) - r.K.col(i).conjugate()).norm() <= 1e-10 * r.K.norm());
        const double reference = eigen_condition(s.a - s.b * r.K);
        CHECK(std::abs(r.condition - reference) <= 1e-6 * reference);
      }
  }
}

TEST_CASE("a diagonal A: -0 off the diagonal is still diagonal, a non-finite entry anywhere is refused",
          "[control][placement][errors]") {
  CM a = CM::Zero(3, 3), b(3, 1);
  a(0, 0) = complex(-1, 2);
  a(1, 1) = complex(-1, -2);
  a(2, 2) = -3.0;
  b << 1.0, 1.0, 1.0;
  const std::vector<complex> poles{{-2, 2}, {-2, -2}, -4.0};
  a(1, 0) = complex(-0.0, -0.0);  // compares equal to 0
  CHECK(place_poles<double>(a, b, poles).method == "modal closed form");
  a(1, 0) = complex(0, 1e-300);  // not 0: the general method
  CHECK(place_poles<double>(a, b, poles).method == "Hessenberg eigenvectors");
  a(1, 0) = complex(std::nan(""), 0);
  CHECK_THROWS_AS(place_poles<double>(a, b, poles), invalid_argument);
  a(1, 0) = 0;
  a(2, 0) = complex(0, std::numeric_limits<double>::infinity());
  CHECK_THROWS_AS(place_poles<double>(a, b, poles), invalid_argument);
  a(2, 0) = 0;
  a(2, 2) = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(place_poles<double>(a, b, poles), invalid_argument);
}

TEST_CASE("several inputs, real data, complex pairs: a dependent first start is retried, and K is real",
          "[placement]") {
  // Two double integrators (the rigid-body pairs of a two-link arm's modal model) driven by two
  // inputs on their rate states: the start from one basis vector per pole is dependent here (an
  // eigenvector and its conjugate parallel), which once ended in "no independent set". The
  // placement must succeed; checked by an independent eigen-solve of A - B K (1e-10 relative:
  // the closed loop is well conditioned, cond X ~ 10) and K must be real (conjugate eigenvectors).
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(4, 4);
  a(0, 1) = 1.0;
  a(2, 3) = 1.0;
  Eigen::MatrixXcd b(4, 2);
  b << 0.0, 0.0, -1.15492, 2.94706, 0.0, 0.0, -0.477009, 0.164167;
  const std::vector<complex> poles{{-1, 1}, {-1, -1}, {-2, 2}, {-2, -2}};
  const auto placed = place_poles<double>(a, b, poles);
  INFO(placed.warning);
  REQUIRE(placed.status == Status::converged);
  CHECK(placed.K.imag().cwiseAbs().maxCoeff() <= 1e-12 * placed.K.cwiseAbs().maxCoeff());
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> closed(a - b * placed.K);
  for (const complex& p : poles) {
    double nearest = 1e300;
    for (int k = 0; k < 4; ++k) nearest = std::min(nearest, std::abs(closed.eigenvalues()(k) - p));
    CHECK(nearest <= 1e-10 * std::abs(p));
  }
}

TEST_CASE("dependent inputs: B of rank r < m is placed through r independent combinations", "[control][placement][knv]") {
  // B = [B0, B0 T] has rank r = columns of B0 whatever m (two sensors reading the same modes, in
  // an observer's dual; more sensors than states). The gains must place the poles of A - B K
  // (a fresh eigen-solve, bound as in the KNV test above), be real for real data, and have no
  // part in B's null space (the smallest gains that do it): N^T K = 0 for N spanning null(B),
  // to rounding of the SVD (1e-12 |K|: the null space is found to n eps relative).
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  struct Shape {
    int n, r, m;
  };
  for (const Shape shape : {Shape{4, 2, 4}, Shape{5, 1, 3}, Shape{6, 2, 5}, Shape{3, 2, 6}, Shape{6, 3, 4}}) {
    for (int trial = 0; trial < 5; ++trial) {
      const int n = shape.n, r = shape.r, m = shape.m;
      Eigen::MatrixXd a(n, n), b0(n, r), t(r, m - r);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) a(i, j) = n01(rng);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < r; ++j) b0(i, j) = n01(rng);
      for (int i = 0; i < r; ++i)
        for (int j = 0; j < m - r; ++j) t(i, j) = n01(rng);
      Eigen::MatrixXd b(n, m);
      b << b0, b0 * t;
      std::vector<complex> poles{{-1, 1.5}, {-1, -1.5}};
      for (int i = 2; i < n; ++i) poles.push_back({-2.0 - i, 0});
      const CM ac = a.cast<complex>(), bc = b.cast<complex>();
      const auto placed = place_poles<double>(ac, bc, poles);
      INFO("n " << n << ", rank " << r << ", m " << m << ", trial " << trial << ": " << placed.method << " " << placed.warning);
      REQUIRE(placed.status == Status::converged);
      REQUIRE(placed.K.rows() == m);
      REQUIRE(placed.K.cols() == n);
      CHECK(placed.method.find("independent combination") != std::string::npos);
      CHECK(placed.K.imag().cwiseAbs().maxCoeff() <= 1e-12 * placed.K.norm());
      CHECK(placement_error(ac, bc, placed.K, poles) <=
            1e-12 * std::max(1.0, placed.condition) * std::max(1.0, (ac - bc * placed.K).norm()));
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(b, Eigen::ComputeFullV);
      const Eigen::MatrixXd null_space = svd.matrixV().rightCols(m - r);
      CHECK((null_space.transpose() * placed.K.real()).norm() <= 1e-12 * placed.K.norm());
    }
  }
  // a zero B places nothing, for any number of columns, and says why
  for (const int m : {2, 5}) {
    const auto none = place_poles<double>(CM::Identity(3, 3), CM::Zero(3, m), {{-1, 0}, {-2, 0}, {-3, 0}});
    CHECK(none.status != Status::converged);
    CHECK_FALSE(none.warning.empty());
  }
}
