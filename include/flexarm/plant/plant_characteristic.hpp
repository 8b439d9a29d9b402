// SPDX-License-Identifier: MIT
/// \file
/// \brief The characteristic function and the eigenvalues of a plant, with any static output
/// feedback closed around it.
///
/// Why a second characteristic function: feedback from a sensor to an actuator that is not its
/// own joint (a tip deflection to a joint torque, one joint's angle to another joint's motor, a
/// strain gauge) does not fold into the chain's elements, so the transfer-matrix product cannot
/// carry it. The closed loop is the block boundary-value system (detail/block_system.hpp) with
/// the feedback equations folded in, A(s) + B K C(s); its determinant is entire in s (every entry
/// is), and without feedback it equals the chain's D(s) = det P_h(s) prod k_eff(s) up to a sign
/// fixed by the boundary conditions (eliminating the inner nodes of the block system leaves
/// P_h; tests/plant/output_feedback.test.cpp checks this identity). It is well conditioned where
/// det(I + K G(s)) D(s) is not: at an open-loop eigenvalue that product is 0 x inf, the bordered
/// determinant is an ordinary number. Feedback that folds into a joint stays in the chain, so a
/// plant with only such feedback keeps the fast compound characteristic.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/detail/block_system.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

namespace detail {

/// det(A(s) + B K C(s)) of the plant's block system, columns in chain order (banded()).
template <class Scalar>
ScaledComplex<Scalar> closed_loop_determinant(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s) {
  return block_system(plant, s).factorize().determinant();
}

/// |e| / (max |A_ij| |A^-1 e|), e all ones, from a factorisation `lu` of `sys`: a lower estimate
/// of sigma_min(A) / |A| from one step of inverse iteration, in [0, ~1], 0 where A is exactly
/// singular. The residual of a root of the bordered determinant (it has no minors to compare
/// with, as the compound form does).
template <class Scalar>
Scalar closed_loop_residual(const BlockSystem<Scalar>& sys, const typename BlockSystem<Scalar>::Factorization& lu) {
  using std::sqrt;
  if (lu.first_zero_pivot() >= 0) return Scalar(0);
  const typename BlockSystem<Scalar>::Vector x = lu.solve(BlockSystem<Scalar>::Vector::Ones(sys.size()));
  const Scalar size = sqrt(x.cwiseAbs2().maxCoeff());
  if (!(size < std::numeric_limits<Scalar>::infinity())) return Scalar(0);
  return Scalar(1) / (sys.max_abs_entry() * size);
}

/// The same at s, for the search's residual of each root.
template <class Scalar>
Scalar closed_loop_residual(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s) {
  const auto sys = block_system(plant, s);
  return closed_loop_residual(sys, sys.factorize());
}

}  // namespace detail

/// \brief The characteristic function of the plant's closed loop at s, zero exactly at its
/// eigenvalues.
///
/// Without output feedback beyond the joints (BasicPlant::has_output_feedback) this is the
/// chain's characteristic (chain/characteristic.hpp); with it, the determinant of the block
/// system A(s) + B K C(s) and its residual as detail::closed_loop_residual.
/// \param plant the plant, with any feedback closed around it (BasicPlant::with_output_feedback)
/// \param s the Laplace variable (1/time), finite
/// \return the value (scaled) and the dimensionless residual at s
template <class Scalar>
CharacteristicValue<Scalar> characteristic(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s) {
  if (!plant.has_output_feedback()) return characteristic(plant.chain(), s);
  const auto sys = detail::block_system(plant, s);
  const auto lu = sys.factorize();  // one factorisation for the value and the residual
  return {lu.determinant(), detail::closed_loop_residual(sys, lu)};
}

/// \brief The first N eigenvalues of the plant's closed loop by magnitude, certified by an
/// argument-principle count (find_eigenvalues of the chain, on the closed loop's characteristic).
///
/// A plant without output feedback beyond its joints gives exactly find_eigenvalues(chain).
/// \param plant the plant, with any feedback closed around it
/// \param options N and the search's options (roots/search.hpp)
/// \return as find_eigenvalues: the roots by |s|, certified or with a message saying why not
/// \code
/// Eigen::MatrixXd k(1, 1);
/// k << 2.0;  // u = -2 w_tip
/// const auto roots = find_eigenvalues(plant.with_output_feedback(k), {});
/// \endcode
template <class Scalar>
RootSet<Scalar> find_eigenvalues(const BasicPlant<Scalar>& plant, const RootSearchOptions<Scalar>& options = {}) {
  if (!plant.has_output_feedback()) return find_eigenvalues(plant.chain(), options);
  return find_eigenvalues_of(
      plant.chain(), [&plant](const Complex<Scalar>& s) { return detail::closed_loop_determinant(plant, s); },
      [&plant](const Complex<Scalar>& s) { return detail::closed_loop_residual(plant, s); }, options);
}

}  // namespace flexarm
