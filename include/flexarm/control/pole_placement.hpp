// SPDX-License-Identifier: MIT
/// \file
/// \brief State-feedback pole placement (sec. 4.2): Ackermann/Bass-Gura for one input,
/// Kautsky-Nichols-Van Dooren (robust eigenvector assignment) for several.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <string>
#include <vector>

#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// Sign convention: u = -K x, so the closed loop is dx/dt = (A - B K) x and K places the
/// eigenvalues of A - B K. (The paper writes u = k' x; its k is -K.)
template <class Scalar>
struct PolePlacement {
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic> K;
  /// Single input: 2-norm condition number of the controllability matrix [b, Ab, ...]. Several
  /// inputs: condition number of the closed-loop eigenvector matrix X (what KNV minimises).
  Scalar condition = 0;
  Status status = Status::failed;
  int iterations = 0;
  std::string warning;  ///< set when the result should not be trusted
};

template <class Scalar>
struct PolePlacementOptions {
  /// Above this condition number the gains are reported with a warning: Ackermann's formula is
  /// known to lose accuracy (cond * eps ~ relative error of the placed poles) beyond order ~10.
  Scalar condition_warning = Scalar(1e8);
  int max_sweeps = 100;            ///< KNV sweeps over the eigenvectors
  Scalar sweep_tolerance = Scalar(1e-12);
};

namespace detail {
template <class Scalar>
Scalar condition_number(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& a) {
  Eigen::JacobiSVD<Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>> svd(a);
  const auto& sv = svd.singularValues();
  return sv(sv.size() - 1) > Scalar(0) ? sv(0) / sv(sv.size() - 1) : std::numeric_limits<Scalar>::infinity();
}
}  // namespace detail

/// Ackermann's formula, k' = e_n' P^{-1} phi(A) with P = [b, Ab, ..., A^{n-1} b] and phi the
/// desired characteristic polynomial — the Bass-Gura formula of sec. 4.2 in closed form.
template <class Scalar>
PolePlacement<Scalar> place_poles_single_input(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& a,
                                               const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& b,
                                               const std::vector<Complex<Scalar>>& poles,
                                               const PolePlacementOptions<Scalar>& options = {}) {
  using M = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>;
  const int n = static_cast<int>(a.rows());
  FLEXARM_CHECK(a.cols() == n && b.size() == n, "A, b", "A must be n x n and b of length n");
  FLEXARM_CHECK(static_cast<int>(poles.size()) == n, "poles", "need " << n << " poles, got " << poles.size());
  PolePlacement<Scalar> out;
  M p(n, n);
  p.col(0) = b;
  for (int k = 1; k < n; ++k) p.col(k) = a * p.col(k - 1);
  out.condition = detail::condition_number<Scalar>(p);
  if (!std::isfinite(static_cast<double>(out.condition))) {
    out.status = Status::failed;
    out.warning = "the model is not controllable from this input (singular controllability matrix)";
    return out;
  }
  M phi = M::Identity(n, n);
  for (const auto& pole : poles) phi = phi * (a - pole * M::Identity(n, n));
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> e = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>::Zero(n);
  e(n - 1) = 1;
  const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> q = p.transpose().fullPivLu().solve(e);
  out.K = (phi.transpose() * q).transpose();
  out.status = Status::converged;
  out.iterations = 1;
  if (out.condition > options.condition_warning)
    out.warning = "controllability matrix condition number " + std::to_string(static_cast<double>(out.condition)) +
                  " exceeds " + std::to_string(static_cast<double>(options.condition_warning)) +
                  ": the placed poles may be inaccurate";
  return out;
}

/// Robust pole placement for several inputs: Kautsky, Nichols & Van Dooren (1985), method 0.
/// B = [U0 U1][Z; 0]; each closed-loop eigenvector x_j must lie in S_j = null(U1^H (A - p_j I));
/// sweeps replace x_j by the projection onto S_j of the direction orthogonal to the other
/// eigenvectors, which drives X towards orthogonality (small cond X: poles insensitive to
/// perturbation). Then K = Z^{-1} U0^H (A - X diag(p) X^{-1}).
/// If A, B are real and the poles closed under conjugation, conjugate poles get conjugate
/// eigenvectors, so K is real to rounding.
template <class Scalar>
PolePlacement<Scalar> place_poles(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& a,
                                  const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& b,
                                  const std::vector<Complex<Scalar>>& poles,
                                  const PolePlacementOptions<Scalar>& options = {}) {
  using std::abs;
  using M = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>;
  using V = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>;
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(b.cols());
  FLEXARM_CHECK(a.cols() == n && b.rows() == n, "A, B", "A must be n x n and B n x m");
  FLEXARM_CHECK(m >= 1 && m <= n, "B", "needs between 1 and n columns");
  FLEXARM_CHECK(static_cast<int>(poles.size()) == n, "poles", "need " << n << " poles, got " << poles.size());
  if (m == 1) return place_poles_single_input<Scalar>(a, b.col(0), poles, options);

  PolePlacement<Scalar> out;
  Eigen::HouseholderQR<M> qr(b);
  const M q = qr.householderQ() * M::Identity(n, n);
  const M z = qr.matrixQR().topRows(m).template triangularView<Eigen::Upper>();
  const M u0 = q.leftCols(m), u1 = q.rightCols(n - m);
  if (detail::condition_number<Scalar>(z) > Scalar(1) / NumericTraits<Scalar>::epsilon()) {
    out.warning = "B does not have full column rank";
    return out;
  }
  const bool real_data = a.imag().cwiseAbs().maxCoeff() == Scalar(0) && b.imag().cwiseAbs().maxCoeff() == Scalar(0);
  // partner[j]: index of the conjugate pole when the data are real, else -1
  std::vector<int> partner(static_cast<std::size_t>(n), -1);
  if (real_data)
    for (int j = 0; j < n; ++j) {
      if (poles[static_cast<std::size_t>(j)].imag() == Scalar(0) || partner[static_cast<std::size_t>(j)] >= 0) continue;
      for (int k = j + 1; k < n; ++k)
        if (partner[static_cast<std::size_t>(k)] < 0 &&
            abs(poles[static_cast<std::size_t>(k)] - std::conj(poles[static_cast<std::size_t>(j)])) <=
                Scalar(1e-12) * abs(poles[static_cast<std::size_t>(j)])) {
          partner[static_cast<std::size_t>(j)] = k;
          partner[static_cast<std::size_t>(k)] = j;
          break;
        }
    }
  std::vector<M> basis(static_cast<std::size_t>(n));  // S_j, n x m, orthonormal
  M x(n, n);
  for (int j = 0; j < n; ++j) {
    const M mj = u1.adjoint() * (a - poles[static_cast<std::size_t>(j)] * M::Identity(n, n));
    Eigen::JacobiSVD<M> svd(mj, Eigen::ComputeFullV);
    basis[static_cast<std::size_t>(j)] = svd.matrixV().rightCols(m);
    x.col(j) = basis[static_cast<std::size_t>(j)].col(j % m);
  }
  for (int j = 0; j < n; ++j)
    if (partner[static_cast<std::size_t>(j)] >= 0 && partner[static_cast<std::size_t>(j)] < j)
      x.col(j) = x.col(partner[static_cast<std::size_t>(j)]).conjugate();
  Scalar previous = detail::condition_number<Scalar>(x);
  for (int sweep = 1; sweep <= options.max_sweeps; ++sweep) {
    out.iterations = sweep;
    for (int j = 0; j < n; ++j) {
      const int pj = partner[static_cast<std::size_t>(j)];
      if (pj >= 0 && pj < j) continue;  // set from its partner
      M others(n, n - 1);
      for (int k = 0, c = 0; k < n; ++k)
        if (k != j) others.col(c++) = x.col(k);
      Eigen::HouseholderQR<M> oq(others);
      const V y = (oq.householderQ() * M::Identity(n, n)).col(n - 1);
      const M& s = basis[static_cast<std::size_t>(j)];
      V xj = s * (s.adjoint() * y);
      if (xj.norm() <= NumericTraits<Scalar>::epsilon()) continue;
      x.col(j) = xj / xj.norm();
      if (pj >= 0) x.col(pj) = x.col(j).conjugate();
    }
    const Scalar cond = detail::condition_number<Scalar>(x);
    const bool done = abs(previous - cond) <= options.sweep_tolerance * cond;
    previous = cond;
    if (done) break;
  }
  out.condition = previous;
  if (!std::isfinite(static_cast<double>(out.condition)) || out.condition > Scalar(1) / NumericTraits<Scalar>::epsilon()) {
    out.status = Status::failed;
    out.warning = "no independent set of closed-loop eigenvectors: the poles cannot be placed (uncontrollable model, or a pole repeated more often than there are inputs)";
    return out;
  }
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> d(n);
  for (int j = 0; j < n; ++j) d(j) = poles[static_cast<std::size_t>(j)];
  const M closed = x * d.asDiagonal() * x.inverse();
  out.K = z.template triangularView<Eigen::Upper>().solve(u0.adjoint() * (a - closed));
  if (real_data) {
    bool conj_closed = true;
    for (int j = 0; j < n; ++j)
      if (poles[static_cast<std::size_t>(j)].imag() != Scalar(0) && partner[static_cast<std::size_t>(j)] < 0) conj_closed = false;
    if (conj_closed) out.K = out.K.real().template cast<Complex<Scalar>>();
  }
  out.status = Status::converged;
  if (out.condition > options.condition_warning)
    out.warning = "closed-loop eigenvector condition number " + std::to_string(static_cast<double>(out.condition)) +
                  ": the placed poles are sensitive to model errors";
  return out;
}

}  // namespace flexarm
