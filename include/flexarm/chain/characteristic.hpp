// SPDX-License-Identifier: MIT
/// \file
/// \brief P(s), P_h(s) and det P_h(s) (eqs. 7-8): the plain product and the stable compound form.
#pragma once

#include <Eigen/Dense>
#include <cmath>

#include "flexarm/chain/chain.hpp"
#include "flexarm/detail/compound.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// P(s) = T_n(s) ... T_1(s): the plain product, x_right = P(s) x_left. Loses all digits of
/// det P_h to cancellation at high frequency and overflows beyond |beta| ~ 700; kept as the
/// textbook baseline and for small problems.
template <class Scalar>
TransferMatrix<Scalar> chain_transfer_matrix(const BasicChain<Scalar>& chain, const Complex<Scalar>& s) {
  TransferMatrix<Scalar> p = TransferMatrix<Scalar>::Identity();
  for (const auto& e : chain.elements()) p = transfer_matrix(e, s) * p;
  return p;
}

/// P_h(s) of eq. (7): the rows of P that the right boundary condition sets to zero, and the
/// columns of the states the left boundary condition leaves unknown.
template <class Scalar>
Eigen::Matrix<Complex<Scalar>, 2, 2> homogeneous_matrix(const BasicChain<Scalar>& chain,
                                                       const Complex<Scalar>& s) {
  const TransferMatrix<Scalar> p = chain_transfer_matrix(chain, s);
  const auto rows = constrained_states(chain.right());
  const auto cols = unknown_states(chain.left());
  Eigen::Matrix<Complex<Scalar>, 2, 2> h;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) h(i, j) = p(rows[static_cast<std::size_t>(i)], cols[static_cast<std::size_t>(j)]);
  return h;
}

/// det P_h(s) of eq. (8) from the plain product (see chain_transfer_matrix for its limits).
template <class Scalar>
Complex<Scalar> plain_determinant(const BasicChain<Scalar>& chain, const Complex<Scalar>& s) {
  return homogeneous_matrix(chain, s).determinant();
}

/// The characteristic function at one s, with how close s is to a root.
template <class Scalar>
struct CharacteristicValue {
  /// D(s) = det P_h(s) * prod_joints k_eff(s): entire in s, zero exactly at the eigenvalues.
  ScaledComplex<Scalar> value;
  /// |D(s)| / |largest propagated minor|: the sine-like distance, in [0, 1], of the 2-plane of
  /// states propagated from the left end to the plane the right end demands; 0 at a root.
  /// Used as the dimensionless residual of a root.
  Scalar relative = 0;
};

/// D(s) by propagating the Plucker coordinates of the left end's admissible 2-plane through the
/// compound of each element (detail/compound.hpp explains why this keeps full precision).
/// Cost: one 6-vector update per element; beams use one complex sqrt and exps of (1 +- i) beta.
template <class Scalar>
CharacteristicValue<Scalar> characteristic(const BasicChain<Scalar>& chain, const Complex<Scalar>& s) {
  using std::abs;
  using std::log;
  const auto left = unknown_states(chain.left());
  const auto right = constrained_states(chain.right());
  CompoundVector<Scalar> y = CompoundVector<Scalar>::Zero();
  y(detail::pair_index(left[0], left[1])) = Scalar(1);
  Scalar log_scale = 0;
  for (const auto& e : chain.elements()) {
    log_scale += apply_compound(e, s, y);
    const Scalar norm = y.cwiseAbs().maxCoeff();
    if (!(norm > Scalar(0)) || !std::isfinite(static_cast<double>(norm))) {
      return {{y(detail::pair_index(right[0], right[1])), log_scale}, Scalar(norm > Scalar(0) ? 1 : 0)};
    }
    y /= norm;
    log_scale += log(norm);
  }
  const Complex<Scalar> d = y(detail::pair_index(right[0], right[1]));
  return {{d, log_scale}, abs(d)};
}

}  // namespace flexarm
