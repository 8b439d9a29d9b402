// SPDX-License-Identifier: MIT
/// \file
/// \brief A square complex band matrix and its LU factorisation with partial pivoting.
///
/// Why: the block boundary-value system of a chain (chain/block_system.hpp) has a few hundred
/// unknowns at high frequency but only ~10 nonzero diagonals once its columns follow the chain.
/// A dense LU costs n^3/3; the band LU costs n kl (kl + ku) and picks the same pivots as dense
/// partial pivoting (the largest |entry| in the column below the diagonal, first one on ties),
/// so it has the same stability.
///
/// Storage is LAPACK's gbtrf layout: column j holds A(i, j) at row kl + ku + i - j of a
/// (2 kl + ku + 1) x n array. The top kl rows are room for the fill-in of the row interchanges,
/// which widen U to kl + ku super-diagonals; L's multipliers go below the diagonal row.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "flexarm/types.hpp"

namespace flexarm::detail {

template <class Scalar>
class BandedLU;

/// n x n complex matrix with kl sub- and ku super-diagonals (zero outside them).
template <class Scalar>
class BandMatrix {
 public:
  using C = Complex<Scalar>;
  using DenseMatrix = Eigen::Matrix<C, Eigen::Dynamic, Eigen::Dynamic>;

  /// The zero band matrix.
  BandMatrix(int n, int kl, int ku)
      : n_(n), kl_(kl), ku_(ku), storage_(DenseMatrix::Zero(2 * kl + ku + 1, n)) {}

  int size() const { return n_; }
  int sub_diagonals() const { return kl_; }
  int super_diagonals() const { return ku_; }
  /// Whether (i, j) lies inside the band, i.e. may be nonzero.
  bool in_band(int i, int j) const { return i >= 0 && j >= 0 && i < n_ && j < n_ && i - j <= kl_ && j - i <= ku_; }

  /// A(i, j) for (i, j) in the band.
  C& operator()(int i, int j) {
    eigen_assert(in_band(i, j));
    return storage_(kl_ + ku_ + i - j, j);
  }
  const C& operator()(int i, int j) const {
    eigen_assert(in_band(i, j));
    return storage_(kl_ + ku_ + i - j, j);
  }

  /// The full matrix (tests, and comparisons with a dense factorisation).
  DenseMatrix dense() const {
    DenseMatrix a = DenseMatrix::Zero(n_, n_);
    for (int j = 0; j < n_; ++j)
      for (int i = std::max(0, j - ku_); i <= std::min(n_ - 1, j + kl_); ++i) a(i, j) = (*this)(i, j);
    return a;
  }

 private:
  friend class BandedLU<Scalar>;
  int n_, kl_, ku_;
  DenseMatrix storage_;  // (2 kl + ku + 1) x n, gbtrf layout
};

/// P A = L U of a band matrix, factorised in place in its own storage (LAPACK gbtf2): no memory
/// beyond the band and one pivot index per column, none at all in solve_in_place.
template <class Scalar>
class BandedLU {
 public:
  using C = Complex<Scalar>;

  explicit BandedLU(BandMatrix<Scalar> a) : lu_(std::move(a)), pivot_(static_cast<std::size_t>(lu_.n_)) { factorize(); }

  int size() const { return lu_.n_; }
  /// The first column whose pivot is exactly zero (A singular), -1 if none. Elimination goes on
  /// past it, as in Eigen's PartialPivLU; a solve then divides by that zero (inf or nan).
  int first_zero_pivot() const { return first_zero_pivot_; }
  /// Row interchanged with row j at step j (j <= pivot(j) <= j + kl).
  int pivot(int j) const { return pivot_[static_cast<std::size_t>(j)]; }

  /// det A as mantissa x exp(log_scale): the product of U's diagonal and the sign of the row
  /// interchanges. The running product is rescaled by a power of two whenever its size leaves
  /// [2^-512, 2^512] (exact: no rounding is added), so no pivot's log is taken; a zero pivot gives
  /// an exact zero.
  ScaledComplex<Scalar> determinant() const {
    using std::abs;
    using std::frexp;
    using std::ldexp;
    using std::log;
    const int kv = lu_.kl_ + lu_.ku_;
    C product_so_far(1);
    long exponent = 0;  // of 2
    bool odd = false;
    for (int j = 0; j < lu_.n_; ++j) {
      odd ^= pivot_[static_cast<std::size_t>(j)] != j;
      product_so_far = product(product_so_far, lu_.storage_(kv, j));
      const Scalar size = abs(product_so_far.real()) + abs(product_so_far.imag());
      if (size == Scalar(0) || !std::isfinite(size)) return {size == Scalar(0) ? C(0) : product_so_far, Scalar(0)};
      if (size > kRescaleAbove || size < Scalar(1) / kRescaleAbove) {
        int e = 0;
        frexp(size, &e);
        product_so_far = C(ldexp(product_so_far.real(), -e), ldexp(product_so_far.imag(), -e));
        exponent += e;
      }
    }
    if (odd) product_so_far = -product_so_far;
    return {product_so_far, Scalar(exponent) * log(Scalar(2))};
  }

  /// Overwrites B (n x m, any m) with A^-1 B.
  template <class Derived>
  void solve_in_place(Eigen::MatrixBase<Derived>& b) const {
    eigen_assert(b.rows() == lu_.n_);
    const int n = lu_.n_, kl = lu_.kl_, kv = lu_.kl_ + lu_.ku_;
    const auto& ab = lu_.storage_;
    for (Eigen::Index col = 0; col < b.cols(); ++col) {
      // L: the interchanges and multipliers in the order they were made
      for (int j = 0; j + 1 < n; ++j) {
        const int p = pivot_[static_cast<std::size_t>(j)];
        if (p != j) std::swap(b(p, col), b(j, col));
        const C bj = b(j, col);
        if (bj == C(0)) continue;
        const int last = std::min(kl, n - 1 - j);
        for (int i = 1; i <= last; ++i) b(j + i, col) -= product(ab(kv + i, j), bj);
      }
      // U: kl + ku super-diagonals, column by column from the right
      for (int j = n - 1; j >= 0; --j) {
        b(j, col) = product(b(j, col), reciprocal(ab(kv, j)));
        const C bj = b(j, col);
        if (bj == C(0)) continue;
        for (int i = std::max(0, j - kv); i < j; ++i) b(i, col) -= product(ab(kv + i - j, j), bj);
      }
    }
  }

  /// A^-1 B.
  template <class Derived>
  typename Derived::PlainObject solve(const Eigen::MatrixBase<Derived>& b) const {
    typename Derived::PlainObject x = b;
    solve_in_place(x);
    return x;
  }

 private:
  // |z|^2 orders the candidates as |z| does (Eigen's score) without a hypot per entry
  static Scalar score(const C& z) { return z.real() * z.real() + z.imag() * z.imag(); }
  // whether |z|^2 left the normal range (|z| beyond ~1e+-154 in double), where its rounding or
  // overflow could order the candidates differently from |z|
  static bool score_out_of_range(const C& z, Scalar sq) {
    return sq < std::numeric_limits<Scalar>::min() ? z != C(0) : !(sq <= std::numeric_limits<Scalar>::max());
  }
  // 1/z as conj(z)/|z|^2, a real division, where C(1)/z calls the libgcc routine that guards
  // against overflow (kept for the rare |z| where |z|^2 leaves the normal range; z = 0: inf/nan)
  static C reciprocal(const C& z) {
    const Scalar sq = score(z);
    if (sq >= std::numeric_limits<Scalar>::min() && sq <= std::numeric_limits<Scalar>::max()) return std::conj(z) / sq;
    return C(1) / z;
  }
  // a b without the inf/nan recovery of std::complex's operator* (C99 Annex G), which only
  // matters once a result is non-finite anyway, and whose branch slows the inner loops
  static C product(const C& a, const C& b) {
    return C(a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real());
  }

  // Offset (0..below) of the largest |entry| on and below the diagonal of column j, the first
  // on ties, as dense partial pivoting chooses.
  int pivot_offset(int j, int below) const {
    const int kv = lu_.kl_ + lu_.ku_;
    const auto& ab = lu_.storage_;
    int offset = 0;
    Scalar best = score(ab(kv, j));
    bool in_range = !score_out_of_range(ab(kv, j), best);
    for (int i = 1; i <= below; ++i) {
      const Scalar sq = score(ab(kv + i, j));
      in_range = in_range && !score_out_of_range(ab(kv + i, j), sq);
      if (sq > best) {
        best = sq;
        offset = i;
      }
    }
    if (in_range) return offset;
    using std::abs;  // extreme magnitudes: compare |z| itself
    offset = 0;
    Scalar best_abs = abs(ab(kv, j));
    for (int i = 1; i <= below; ++i)
      if (abs(ab(kv + i, j)) > best_abs) {
        best_abs = abs(ab(kv + i, j));
        offset = i;
      }
    return offset;
  }

  void factorize() {
    const int n = lu_.n_, kl = lu_.kl_, ku = lu_.ku_, kv = kl + ku;
    auto& ab = lu_.storage_;
    int last_touched = 0;  // the rightmost column reached by the interchanges so far (U's fill-in)
    for (int j = 0; j < n; ++j) {
      const int below = std::min(kl, n - 1 - j);
      const int offset = pivot_offset(j, below);
      pivot_[static_cast<std::size_t>(j)] = j + offset;
      if (ab(kv + offset, j) == C(0)) {
        // the column is zero on and below the diagonal: nothing to eliminate
        if (first_zero_pivot_ < 0) first_zero_pivot_ = j;
        continue;
      }
      last_touched = std::max(last_touched, std::min(j + ku + offset, n - 1));
      // element (r, c) lives at ab(kv + r - c, c): swap rows j and j + offset over the columns they span
      if (offset != 0)
        for (int c = j; c <= last_touched; ++c) std::swap(ab(kv + j + offset - c, c), ab(kv + j - c, c));
      const C inverse_pivot = reciprocal(ab(kv, j));
      for (int i = 1; i <= below; ++i) ab(kv + i, j) = product(ab(kv + i, j), inverse_pivot);
      for (int c = j + 1; c <= last_touched; ++c) {
        const C u = ab(kv + j - c, c);
        if (u == C(0)) continue;
        for (int i = 1; i <= below; ++i) ab(kv + j + i - c, c) -= product(ab(kv + i, j), u);
      }
    }
  }

  // 2^512: a product of pivots this large times one more pivot (|u| < 2^512 for any matrix this
  // library builds) stays finite in double and long double
  static constexpr Scalar kRescaleAbove = Scalar(1.3407807929942596e154L);

  BandMatrix<Scalar> lu_;
  std::vector<int> pivot_;
  int first_zero_pivot_ = -1;
};

}  // namespace flexarm::detail
