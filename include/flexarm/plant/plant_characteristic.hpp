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

/// det of the dense bordered system [A(s) + B K C(s), B_u C_c; -B_c C(s), sI - A_c] (columns of
/// A in chain order, as banded()), `static_gain` = K: the compensator's closed loop where
/// sI - A_c is exactly singular and its H(s) cannot be formed (plant/compensator.hpp). Factorised
/// as a band matrix of full width (the same LU and scaled determinant as the band case):
/// O(size^3), a fallback only.
template <class Scalar>
ScaledComplex<Scalar> bordered_determinant(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s,
                                           const ComplexMatrix<Scalar>& static_gain) {
  using C = Complex<Scalar>;
  using Piece = typename BlockSystem<Scalar>::Piece;
  const auto sys = block_system(plant, s, true, &static_gain);
  const auto& comp = *plant.compensator();
  const int n = sys.size(), q = comp.states();
  BandMatrix<Scalar> m(n + q, n + q - 1, n + q - 1);
  const ComplexMatrix<Scalar> a = sys.matrix();
  for (int u = 0; u < n; ++u)
    for (int r = 0; r < n; ++r) m(r, sys.chain_column(u)) = a(r, u);
  for (int j = 0; j < plant.inputs(); ++j) {
    const auto& act = plant.actuators()[static_cast<std::size_t>(j)];
    const auto [row, b] = sys.input_entry(act.kind == ActuatorKind::joint_torque ? Piece::joint : Piece::load, act.element,
                                          act.position);
    for (int x = 0; x < q; ++x) m(row, n + x) += b * comp.C(j, x);  // A x + B u = 0 with u = -C_c x_c
  }
  for (int i = 0; i < plant.outputs(); ++i) {
    const auto [column, c] = output_entry(sys, plant.sensors()[static_cast<std::size_t>(i)]);
    for (int x = 0; x < q; ++x) m(n + x, sys.chain_column(column)) -= comp.B(x, i) * c;  // (sI - A_c) x_c - B_c y = 0
  }
  for (int x = 0; x < q; ++x)
    for (int y = 0; y < q; ++y) m(n + x, n + y) = (x == y ? s : C(0)) - comp.A(x, y);
  return BandedLU<Scalar>(std::move(m)).determinant();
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

/// det(A(s) + B H(s) C(s)) det(sI - A_c) of the plant's bordered block system (columns in chain
/// order, as banded()), H the feedback gain at s (feedback_gain), and, if `residual` is given,
/// closed_loop_residual of the same factorisation.
template <class Scalar>
ScaledComplex<Scalar> closed_loop_determinant(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s,
                                              Scalar* residual = nullptr) {
  const auto feedback = feedback_gain(plant, s);
  if (feedback.compensator_singular) {
    // at an eigenvalue of A_c exactly: the dense bordered system (its residual: not estimated,
    // reported as 1, the worst; a point of measure zero that a search does not converge to)
    if (residual) *residual = Scalar(1);
    return bordered_determinant(plant, s, feedback.gain);
  }
  const auto sys = block_system(plant, s, true, &feedback.gain);
  const auto lu = sys.factorize();  // one factorisation for the value and the residual
  ScaledComplex<Scalar> det = lu.determinant();
  det.mantissa *= feedback.compensator_determinant;
  if (residual) *residual = closed_loop_residual(sys, lu);
  return det;
}

/// The same at s, for the search's residual of each root.
template <class Scalar>
Scalar closed_loop_residual(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s) {
  Scalar residual = 0;
  closed_loop_determinant(plant, s, &residual);
  return residual;
}

}  // namespace detail

/// \brief The characteristic function of the plant's closed loop at s, zero exactly at its
/// eigenvalues.
///
/// Without feedback beyond the joints (BasicPlant::has_output_feedback) this is the chain's
/// characteristic (chain/characteristic.hpp); with it, the determinant of the block system
/// A(s) + B H(s) C(s) times det(sI - A_c) for a compensator (plant/compensator.hpp), and its
/// residual as detail::closed_loop_residual.
/// \param plant the plant, with any feedback closed around it (BasicPlant::with_output_feedback)
/// \param s the Laplace variable (1/time), finite
/// \return the value (scaled) and the dimensionless residual at s
template <class Scalar>
CharacteristicValue<Scalar> characteristic(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s) {
  if (!plant.has_output_feedback()) return characteristic(plant.chain(), s);
  Scalar residual = 0;
  const auto det = detail::closed_loop_determinant(plant, s, &residual);
  return {det, residual};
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
