// SPDX-License-Identifier: MIT
/// \file
/// \brief How B of the modal model is obtained: the least-squares fit at sample points (eq. 9)
/// or the exact residues of G(s) (sec. 3.3.4's alternative).
#pragma once

namespace flexarm {

/// The route to B (sec. 3.3.4: "another would be to view the problem as one of computing the
/// transfer function's residues, perhaps by contour integration").
enum class FitMethod {
  /// least-squares solution of eq. (9) by SVD, G(s) sampled at points around each eigenvalue
  svd,
  /// the exact residue R_j of G(s) at each modelled eigenvalue by the trapezoid rule on a small
  /// circle, b_j^T = C_j^+ R_j (modal/residues.hpp)
  residue
};

inline const char* to_string(FitMethod method) { return method == FitMethod::residue ? "residue" : "svd"; }

/// Sample points for the least-squares fit of B (eq. 9): around each modelled eigenvalue
/// lambda, `points_per_eigenvalue` points on a circle of radius offset * |lambda| (with a floor
/// for eigenvalues near 0).
///
/// The default 1e-3 keeps the points close, where the modelled pole dominates G(s), so B
/// tends to the pole's exact residue and the residual modes barely bias it. Measured on the
/// Fig. 4-1 cases: with offset 1e-3 every iterate of Table 4-2 is reproduced within 4.2e-4
/// (floppy: 7.6e-6); with 0.05 the flexible case needs 5 iterations but its iterates differ by
/// 4e-3, and with 0.1 or more it takes extra iterations.
///
/// With method residue the same circle (radius offset * |lambda|, capped at 0.4 of the distance
/// to the nearest other modelled eigenvalue) is the contour of the residue, with enough points
/// for the working precision (points_per_eigenvalue is not used): modal/residues.hpp.
template <class Scalar>
struct BasicFitOptions {
  int points_per_eigenvalue = 4;
  Scalar offset = Scalar(1e-3);
  FitMethod method = FitMethod::svd;
  /// method residue: trapezoid points per contour; 0 (default) sets them for the working
  /// precision from the circle's geometry (ResidueContour::points), else an even number >= 4.
  int contour_points = 0;
};

using FitOptions = BasicFitOptions<double>;

}  // namespace flexarm
