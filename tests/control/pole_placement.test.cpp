// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>

#include "flexarm/control/pole_placement.hpp"

using namespace flexarm;
using CM = Eigen::MatrixXcd;

namespace {
// Largest distance from each requested pole to the nearest achieved eigenvalue (a matching
// that is exact for distinct, well separated poles).
double placement_error(const CM& a, const CM& b, const CM& k, const std::vector<complex>& poles) {
  Eigen::ComplexEigenSolver<CM> es(a - b * k);
  double worst = 0;
  for (const auto& p : poles) {
    double best = 1e300;
    for (int i = 0; i < es.eigenvalues().size(); ++i) best = std::min(best, std::abs(es.eigenvalues()(i) - p));
    worst = std::max(worst, best / std::max(1.0, std::abs(p)));
  }
  return worst;
}
}  // namespace

TEST_CASE("Ackermann places the poles of random complex single-input systems", "[control][ackermann]") {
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
    REQUIRE(r.status == Status::converged);
    // cond(P) * eps bounds the relative error of Ackermann; these small systems stay below 1e-8
    CHECK(placement_error(a, b, r.K, poles) <= 1e-12 * std::max(1.0, r.condition));
  }
}

TEST_CASE("the paper's sign convention: A - b k' has the requested poles", "[control][ackermann]") {
  // a double integrator: k = [w^2, 2 zeta w] in phase-variable form
  CM a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const auto r = place_poles_single_input<double>(a, b.col(0), {{-1, 1}, {-1, -1}});
  CHECK(std::abs(r.K(0, 0) - complex(2, 0)) < 1e-14);  // w^2 = 2
  CHECK(std::abs(r.K(0, 1) - complex(2, 0)) < 1e-14);  // 2 zeta w = 2
}

TEST_CASE("KNV agrees with Ackermann for one input and places several-input poles", "[control][knv]") {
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
    REQUIRE(r.status == Status::converged);
    CHECK(r.K.imag().cwiseAbs().maxCoeff() == 0.0);
    // KNV's eigenvectors are well conditioned: cond(X) * eps bounds the error
    CHECK(placement_error(a, b, r.K, poles) <= 1e-13 * std::max(1.0, r.condition));
    // one input: KNV's path delegates to Ackermann, the unique solution
    const auto single = place_poles<double>(a, b.leftCols(1), poles);
    const auto direct = place_poles_single_input<double>(a, b.col(0), poles);
    CHECK((single.K - direct.K).norm() <= 1e-12 * direct.K.norm());
  }
}

TEST_CASE("an uncontrollable model is a status, not a crash", "[control][errors]") {
  CM a = CM::Zero(2, 2), b(2, 1);
  a(0, 0) = -1;
  a(1, 1) = -2;
  b << 1, 0;  // the second mode is not reachable
  const auto r = place_poles_single_input<double>(a, b.col(0), {{-3, 0}, {-4, 0}});
  CHECK(r.status == Status::failed);
  CHECK_FALSE(r.warning.empty());
  CHECK_THROWS_AS(place_poles_single_input<double>(a, b.col(0), {{-3, 0}}), invalid_argument);
}
