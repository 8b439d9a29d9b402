// SPDX-License-Identifier: MIT
/// \file
/// \brief Where the exact G(s) is sampled for the least-squares fit of B (eq. 9).
#pragma once

namespace flexarm {

/// Sample points for the least-squares fit of B (eq. 9): around each modelled eigenvalue
/// lambda, `points_per_eigenvalue` points on a circle of radius offset * |lambda| (with a floor
/// for eigenvalues near 0).
///
/// The default 1e-3 keeps the points close, where the modelled pole dominates G(s), so B
/// tends to the pole's exact residue and the residual modes barely bias it. Measured on the
/// Fig. 4-1 cases: with offset 1e-3 every iterate of Table 4-2 is reproduced within 4.2e-4
/// (floppy: 7.6e-6); with 0.05 the flexible case needs 5 iterations but its iterates differ by
/// 4e-3, and with 0.1 or more it takes extra iterations.
template <class Scalar>
struct BasicFitOptions {
  int points_per_eigenvalue = 4;
  Scalar offset = Scalar(1e-3);
};

using FitOptions = BasicFitOptions<double>;

}  // namespace flexarm
