// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>

#include "flexarm/detail/banded_lu.hpp"

using namespace flexarm;
using detail::BandedLU;
using detail::BandMatrix;

namespace {

template <class Scalar>
using DenseMatrix = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>;

/// A random band matrix, entries uniform in the unit square, with the diagonal and the last
/// sub-diagonal rescaled: a tiny diagonal makes nearly every step pivot, a large last
/// sub-diagonal makes it pivot the farthest row (the most fill-in).
struct BandCase {
  int n, kl, ku;
  double diagonal_scale = 1, last_sub_scale = 1;
  unsigned seed = 1;
};

template <class Scalar>
BandMatrix<Scalar> random_band(const BandCase& c) {
  std::mt19937 rng(c.seed);
  std::uniform_real_distribution<double> u(-1, 1);
  BandMatrix<Scalar> a(c.n, c.kl, c.ku);
  for (int j = 0; j < c.n; ++j)
    for (int i = std::max(0, j - c.ku); i <= std::min(c.n - 1, j + c.kl); ++i) {
      double scale = 1;
      if (i == j) scale = c.diagonal_scale;
      if (c.kl > 0 && i - j == c.kl) scale = c.last_sub_scale;
      a(i, j) = Complex<Scalar>(Scalar(u(rng) * scale), Scalar(u(rng) * scale));
    }
  return a;
}

template <class Scalar>
DenseMatrix<Scalar> random_rhs(int n, int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  DenseMatrix<Scalar> b(n, m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) b(i, j) = Complex<Scalar>(Scalar(u(rng)), Scalar(u(rng)));
  return b;
}

const BandCase kCases[] = {
    {1, 0, 0},
    {8, 0, 0, 1, 1, 2},              // diagonal
    {30, 1, 1, 1, 1, 3},             // tridiagonal
    {40, 0, 4, 1, 1, 4},             // upper band: no pivoting possible
    {40, 4, 0, 1, 1, 5},             // lower band
    {60, 5, 3, 1, 1, 6},             // the block system's shape
    {60, 3, 7, 1, 1, 7},             // ku > kl
    {25, 24, 24, 1, 1, 8},           // the band is the whole matrix: dense LU
    {80, 6, 2, 1e-8, 1, 9},          // tiny diagonal: a row interchange at nearly every step
    {80, 5, 3, 1, 1e3, 10},          // dominant last sub-diagonal: the farthest row, most fill-in
    {80, 7, 5, 0, 1, 11},            // zero diagonal: every step pivots
    {200, 5, 3, 1e-3, 10, 12},       // large, pivoting-heavy
};

}  // namespace

TEMPLATE_TEST_CASE("banded LU: the pivots and the solution of dense partial-pivoting LU", "[detail][banded_lu]", double,
                   long double) {
  using Scalar = TestType;
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  for (const BandCase& c : kCases) {
    INFO("n " << c.n << " kl " << c.kl << " ku " << c.ku << " seed " << c.seed);
    const BandMatrix<Scalar> band = random_band<Scalar>(c);
    const DenseMatrix<Scalar> a = band.dense();
    const DenseMatrix<Scalar> b = random_rhs<Scalar>(c.n, 3, 100 + c.seed);
    const BandedLU<Scalar> lu(band);
    REQUIRE(lu.first_zero_pivot() == -1);
    const Eigen::PartialPivLU<DenseMatrix<Scalar>> dense_lu(a);

    // the same row interchanges: the same elimination, hence the same stability. Random entries
    // leave no near-ties between candidates that rounding could decide differently.
    Eigen::Transpositions<Eigen::Dynamic> interchanges(c.n);
    for (int j = 0; j < c.n; ++j) interchanges.coeffRef(j) = lu.pivot(j);
    const Eigen::PermutationMatrix<Eigen::Dynamic> p(interchanges);
    CHECK(p.indices() == dense_lu.permutationP().indices());

    const DenseMatrix<Scalar> x = lu.solve(b), x_dense = dense_lu.solve(b);
    // both are backward stable with the same pivots and differ only in the order of rounding:
    // |x - x_dense| / |x| <~ n eps cond(A). A factor 10 covers the constants of the bound.
    const Eigen::JacobiSVD<DenseMatrix<Scalar>> svd(a);
    const Scalar cond = svd.singularValues()(0) / svd.singularValues()(c.n - 1);
    const Scalar difference = (x - x_dense).norm() / x_dense.norm();
    INFO("cond " << static_cast<double>(cond) << " difference " << static_cast<double>(difference));
    CHECK(difference <= Scalar(10) * Scalar(c.n) * eps * cond);
    // backward error: partial pivoting's growth is small for these matrices, so A x - b is
    // rounding of the size n eps |A| |x| (a factor 4 over the first-order bound)
    const Scalar residual = (a * x - b).norm() / (a.norm() * x.norm());
    INFO("residual " << static_cast<double>(residual));
    CHECK(residual <= Scalar(4) * Scalar(c.n) * eps);
  }
}

TEST_CASE("banded LU: entries near the ends of the exponent range keep the pivots of |z|", "[detail][banded_lu]") {
  // |z|^2 under- or overflows beyond ~1e+-154: the pivot search then compares |z| itself
  const BandCase c{60, 5, 3, 1e-3, 10, 51};
  const BandMatrix<double> unit = random_band<double>(c);
  const BandedLU<double> unit_lu(unit);
  const DenseMatrix<double> b = random_rhs<double>(c.n, 2, 52);
  const DenseMatrix<double> x_unit = unit_lu.solve(b);
  for (const double scale : {1e-155, 1e-170, 1e160, 1e170}) {  // |z|^2 subnormal, zero, huge, inf
    INFO("scale " << scale);
    BandMatrix<double> a = unit;
    for (int j = 0; j < c.n; ++j)
      for (int i = std::max(0, j - c.ku); i <= std::min(c.n - 1, j + c.kl); ++i) a(i, j) *= scale;
    const BandedLU<double> lu(a);
    REQUIRE(lu.first_zero_pivot() == -1);
    for (int j = 0; j < c.n; ++j) CHECK(lu.pivot(j) == unit_lu.pivot(j));
    // scaling by a power of ten rounds each entry once (1 ulp), amplified by the condition (~1e3)
    CHECK((lu.solve(b) * scale - x_unit).norm() <= 1e-11 * x_unit.norm());
  }
}

TEST_CASE("banded LU: one solve of several right-hand sides equals column-by-column solves", "[detail][banded_lu]") {
  const BandedLU<double> lu(random_band<double>({50, 5, 3, 1e-2, 1, 21}));
  const DenseMatrix<double> b = random_rhs<double>(50, 4, 22);
  const DenseMatrix<double> x = lu.solve(b);
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXcd column = lu.solve(Eigen::VectorXcd(b.col(k)));
    CHECK(column == x.col(k));  // the same operations in the same order: bit-identical
  }
}

TEST_CASE("banded LU: an exactly zero pivot is reported and its solve is not finite", "[detail][banded_lu]") {
  SECTION("a zero column") {
    BandMatrix<double> a = random_band<double>({20, 2, 2, 1, 1, 31});
    for (int i = 5; i <= 9; ++i) a(i, 7) = 0;  // column 7 within its band
    const BandedLU<double> lu(a);
    CHECK(lu.first_zero_pivot() == 7);
    CHECK_FALSE(lu.solve(random_rhs<double>(20, 1, 32)).allFinite());
  }
  SECTION("a zero that appears in the elimination") {
    // rows (1, 2) and (2, 4): after the interchange the second pivot is 2 - 0.5 * 4 = 0 exactly
    BandMatrix<double> a(2, 1, 1);
    a(0, 0) = 1;
    a(0, 1) = 2;
    a(1, 0) = 2;
    a(1, 1) = 4;
    const BandedLU<double> lu(a);
    CHECK(lu.pivot(0) == 1);
    CHECK(lu.first_zero_pivot() == 1);
    CHECK_FALSE(lu.solve(Eigen::VectorXcd::Ones(2)).allFinite());
  }
  SECTION("a nonsingular matrix has none") { CHECK(BandedLU<double>(random_band<double>({20, 2, 2, 1, 1, 33})).first_zero_pivot() == -1); }
}

TEST_CASE("band matrix: storage round trip and band membership", "[detail][banded_lu]") {
  const BandMatrix<double> a = random_band<double>({9, 2, 3, 1, 1, 41});
  const DenseMatrix<double> d = a.dense();
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) {
      CHECK(a.in_band(i, j) == (i - j <= 2 && j - i <= 3));
      if (a.in_band(i, j)) CHECK(d(i, j) == a(i, j));
      else CHECK(d(i, j) == complex(0));
    }
}
