// SPDX-License-Identifier: MIT
/// \file
/// \brief The modal state-space model (sec. 3.3): Lambda, C from mode shapes, B fitted by SVD
/// (eq. 9) or from the exact residues of G(s) (modal/residues.hpp).
#pragma once

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/modal/fit_options.hpp"
#include "flexarm/modal/residues.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/plant/plant_characteristic.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "flexarm/roots/argument_principle.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

/// The real form of a modal model: a 2x2 block [sigma, omega; -omega, sigma] per complex pair
/// (states q1 = Re x, q2 = -Im x of the pair's first member, which has omega > 0), 1x1 blocks for
/// real eigenvalues. The form other control tools (python-control, MATLAB) accept.
template <class Scalar>
struct RealModalModel {
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> A, B, C;
};

/// dx/dt = A x + B u, y = C x (eqs. 2-6), x the modal coordinates: A = Lambda, diagonal, except
/// for rigid-body modes (below).
///
/// Rigid-body modes: an undamped chain that can move without deforming (a free joint, a pinned
/// base, a free-free chain) has a double root at s = 0 per rigid-body motion, with one mode
/// shape each. Each such motion is a pair of states, its amplitude q and rate dq/dt, with the
/// Jordan block [0 1; 0 0] in A: the first 2 * rigid_modes eigenvalues are these zeros, and C
/// reads displacements from q and rates from dq/dt.
template <class Scalar>
struct ModalModel {
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> eigenvalues;  ///< the eigenvalues of A, in state order
  ComplexMatrix<Scalar> B;                                          ///< n x m, fitted (eq. 9)
  ComplexMatrix<Scalar> C;                                          ///< p x n, c_ij = w_j(z_i) (eq. 4)
  /// Rigid-body pairs (q, dq/dt) at the head of the states: states 2k, 2k+1 for k < rigid_modes.
  int rigid_modes = 0;
  /// Method svd: ||X b - g|| / ||g|| over all actuators, what the n modes cannot explain of the
  /// exact G(s) at the sample points (the residual modes' contribution). Method residue: the
  /// largest, over the contours, of what a lone pole at the modelled eigenvalue with the modelled
  /// readings C cannot explain of the contour's data: the rank misfit |R_j - C_j b_j^T| / |R_j|,
  /// the quadrature error estimate (full against half rule) and the first Laurent coefficient
  /// beyond the pole's order (another pole inside the circle, or an eigenvalue off centre), each
  /// relative to the residue (modal/residues.hpp).
  Scalar fit_residual = 0;
  std::vector<Complex<Scalar>> sample_points;  ///< where the exact G was evaluated
  int evaluations = 0;                         ///< exact G evaluations made (a turned point or contour counts again)

  /// Lambda, with a 1 above the diagonal in each rigid-body pair.
  ComplexMatrix<Scalar> A() const {
    ComplexMatrix<Scalar> a = eigenvalues.asDiagonal();
    for (int k = 0; k < rigid_modes; ++k) a(2 * k, 2 * k + 1) = Complex<Scalar>(1);
    return a;
  }

  /// 2-norm condition number of C (infinite when C is rank deficient): how well the sensors
  /// observe the modelled modes, and the error gain of the output gains K C^+.
  Scalar output_condition() const {
    Eigen::JacobiSVD<ComplexMatrix<Scalar>> svd(C);
    const auto& sv = svd.singularValues();
    return sv.size() > 0 && sv(sv.size() - 1) > Scalar(0) ? sv(0) / sv(sv.size() - 1)
                                                          : std::numeric_limits<Scalar>::infinity();
  }

  /// C (sI - A)^{-1}, p x n: column j is C_j / (s - lambda_j), and a rigid-body pair's rate
  /// column adds C_q / s^2 (the inverse of [s, -1; 0, s] is [1/s, 1/s^2; 0, 1/s]). The fit's
  /// rows at each sample point (eq. 9) and, times B, the model's G.
  ComplexMatrix<Scalar> output_resolvent(const Complex<Scalar>& s) const {
    ComplexMatrix<Scalar> x(C.rows(), C.cols());
    for (int j = 0; j < C.cols(); ++j) x.col(j) = C.col(j) / (s - eigenvalues(j));
    for (int q = 0; q < rigid_modes; ++q) x.col(2 * q + 1) += C.col(2 * q) / (s * s);
    return x;
  }

  /// G_n(s) = C (sI - A)^{-1} B, eq. (5).
  ComplexMatrix<Scalar> transfer_function(const Complex<Scalar>& s) const { return output_resolvent(s) * B; }

  /// See RealModalModel. Requires the eigenvalues to be real or in adjacent conjugate pairs
  /// (as find_eigenvalues orders them); throws otherwise.
  RealModalModel<Scalar> to_real_form() const {
    using std::abs;
    const int n = static_cast<int>(eigenvalues.size());
    ComplexMatrix<Scalar> t = ComplexMatrix<Scalar>::Zero(n, n);  // x = T q
    for (int j = 0; j < n;) {
      const Complex<Scalar> l = eigenvalues(j);
      if (RootOrder<Scalar>::is_real(l)) {
        t(j, j) = 1;
        j += 1;
        continue;
      }
      FLEXARM_CHECK(j + 1 < n && RootOrder<Scalar>::conjugates(l, eigenvalues(j + 1)), "eigenvalues",
                    "the real form needs complex eigenvalues in adjacent conjugate pairs");
      // the member with omega > 0 first: x = q1 - i q2, conj(x) = q1 + i q2
      const int up = l.imag() > 0 ? j : j + 1, down = l.imag() > 0 ? j + 1 : j;
      t(up, j) = 1;
      t(up, j + 1) = Complex<Scalar>(0, -1);
      t(down, j) = 1;
      t(down, j + 1) = Complex<Scalar>(0, 1);
      j += 2;
    }
    const ComplexMatrix<Scalar> t_inv = t.inverse();
    RealModalModel<Scalar> r;
    r.A = (t_inv * A() * t).real();
    r.B = (t_inv * B).real();
    r.C = (C * t).real();
    return r;
  }
};

namespace detail {

/// How many of the eigenvalues are exactly 0 at the head of the list (find_eigenvalues returns
/// the roots at the origin exactly, first); throws if a zero comes later.
template <class Scalar>
int leading_zeros(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& eigenvalues) {
  int zeros = 0;
  while (zeros < eigenvalues.size() && eigenvalues(zeros) == Complex<Scalar>(0)) ++zeros;
  for (int j = zeros; j < eigenvalues.size(); ++j)
    FLEXARM_CHECK(eigenvalues(j) != Complex<Scalar>(0), "eigenvalues",
                  "the roots at s = 0 must come first, as find_eigenvalues orders them (a zero at position " << j << ")");
  return zeros;
}

/// Roots of D(s) at s = 0 with multiplicity: the argument principle in the disc the search
/// counts them in (Tolerances::zero_disc of omega1, far inside the nearest elastic root).
template <class Scalar>
int zero_multiplicity(const BasicPlant<Scalar>& plant) {
  const auto d = [&plant](const Complex<Scalar>& s) { return characteristic(plant, s).value; };
  const Scalar omega1 = mode_count_frequency(beta_growth(plant.chain()), Scalar(0.5));
  const auto count = count_roots_in_disc<Scalar>(d, Complex<Scalar>(0), omega1 * Tolerances<Scalar>::zero_disc(), true);
  FLEXARM_CHECK(count.status == Status::converged, "eigenvalues", "the roots at s = 0 could not be counted (a root on the counting circle)");
  return count.count;
}

/// C and the structure of the states for the `zeros` roots at s = 0: with q independent mode
/// shapes there, 2q roots are q undamped rigid-body motions (pairs q, dq/dt: C reads
/// displacements from q, rates from dq/dt), q roots are q damped ones (a free joint with a
/// damper: the angle settles, simple poles; rates read 0).
template <class Scalar>
void rigid_body_states(const BasicPlant<Scalar>& plant, int zeros, ModalModel<Scalar>& model) {
  const int multiplicity = zero_multiplicity(plant);
  const auto at_zero = mode_readings(plant, Complex<Scalar>(0));
  const int shapes = static_cast<int>(at_zero.outputs.cols());
  FLEXARM_CHECK(zeros == multiplicity, "eigenvalues",
                "the chain has " << multiplicity << " roots at s = 0 (" << shapes << " rigid-body motion" << (shapes == 1 ? "" : "s")
                                 << "); a modal model takes all of them, not " << zeros);
  if (multiplicity == 2 * shapes) {
    model.rigid_modes = shapes;
    for (int q = 0; q < shapes; ++q) {
      model.C.col(2 * q) = at_zero.outputs.col(q);  // displacements; a rate reads 0 * angle
      model.C.col(2 * q + 1) = at_zero.displacements.col(q) - at_zero.outputs.col(q);  // rates only
    }
    return;
  }
  FLEXARM_CHECK(multiplicity == shapes, "eigenvalues",
                multiplicity << " roots at s = 0 with " << shapes
                             << " independent mode shapes: neither undamped rigid-body pairs (2 roots each) nor damped ones (1 each)");
  model.C.leftCols(shapes) = at_zero.outputs;
}

/// Sample points on a circle of radius offset * max(|lambda|, floor) around each eigenvalue,
/// at angles (k + 1/2) 2 pi / K, so that points around conjugate eigenvalues are conjugate
/// and none lies on the real axis for real lambda (points never coincide with lambda itself).
/// Around lambda = 0 the radius is offset * max(zero_scale, floor), zero_scale a frequency of
/// the chain (its first elastic mode's order of magnitude).
template <class Scalar>
std::vector<Complex<Scalar>> fit_sample_points(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& lambdas,
                                               const BasicFitOptions<Scalar>& fit, Scalar zero_scale = Scalar(1)) {
  using std::abs;
  using std::cos;
  using std::sin;
  const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
  Scalar floor = 0;
  for (int j = 0; j < lambdas.size(); ++j) floor = std::max(floor, abs(lambdas(j)));
  floor *= Tolerances<Scalar>::fit_radius_floor();
  std::vector<Complex<Scalar>> points;
  int zeros = 0;
  for (int j = 0; j < lambdas.size(); ++j) {
    const Complex<Scalar> l = lambdas(j);
    // around s = 0 (rigid-body modes) the circle takes the chain's own frequency scale
    const Scalar radius = fit.offset * (l == Complex<Scalar>(0) ? std::max(zero_scale, floor) : std::max(abs(l), floor));
    // every other root at 0 turns its points by half a step: a rigid-body pair samples the
    // circle at 2K distinct points, not K twice
    const Scalar turn = l == Complex<Scalar>(0) && zeros++ % 2 == 1 ? Scalar(0.5) : Scalar(0);
    for (int k = 0; k < fit.points_per_eigenvalue; ++k) {
      // mirror the angles for the lower member of a pair so that the set is conjugate-symmetric
      Scalar angle = (Scalar(k) + Scalar(0.5) + turn) * Scalar(2) * pi / Scalar(fit.points_per_eigenvalue);
      if (l.imag() < 0) angle = -angle;
      points.push_back(l + radius * Complex<Scalar>(cos(angle), sin(angle)));
    }
  }
  return points;
}

/// B by the least-squares solution of eq. (9) (SVD), G sampled on circles around each
/// eigenvalue (fit_sample_points); sets B, fit_residual, sample_points, evaluations.
template <class Scalar>
void fit_by_svd(const BasicPlant<Scalar>& plant, const BasicFitOptions<Scalar>& fit, Scalar zero_scale, ModalModel<Scalar>& model) {
  const int n = static_cast<int>(model.eigenvalues.size());
  const int p = plant.outputs();
  const int m = plant.inputs();
  model.sample_points = fit_sample_points(model.eigenvalues, fit, zero_scale);
  const int r = static_cast<int>(model.sample_points.size());
  ComplexMatrix<Scalar> x(p * r, n), g(p * r, m);
  for (int k = 0; k < r; ++k) {
    Complex<Scalar>& s = model.sample_points[static_cast<std::size_t>(k)];
    // a sample point on another eigenvalue (a wandering design run can put one there) makes G
    // infinite: turn it about its eigenvalue until G is finite
    const Complex<Scalar> centre = model.eigenvalues(k / fit.points_per_eigenvalue);
    auto gk = try_transfer_function(plant, s);
    ++model.evaluations;
    for (int turn = 0; !gk && turn < Tolerances<Scalar>::fit_max_turns(); ++turn) {
      s = centre + (s - centre) * std::polar(Scalar(1), Tolerances<Scalar>::fit_turn_angle());
      gk = try_transfer_function(plant, s);
      ++model.evaluations;
    }
    if (!gk) throw pole_error("fit: every turn of the sample point about eigenvalue " + std::to_string(k / fit.points_per_eigenvalue) +
                              " met an eigenvalue of the chain");
    g.middleRows(k * p, p) = *gk;
    x.middleRows(k * p, p) = model.output_resolvent(s);
  }
  Eigen::BDCSVD<ComplexMatrix<Scalar>> svd(x, Eigen::ComputeThinU | Eigen::ComputeThinV);
  model.B = svd.solve(g);
  model.fit_residual = (x * model.B - g).norm() / g.norm();
}

/// B from the exact principal parts of G at the modelled eigenvalues (modal/residues.hpp).
///
/// A simple eigenvalue lambda_j (or a group J of equal ones): R = c_{-1} = C_J B_J, so
/// B_J = C_J^+ R, least squares over the sensors (minimum norm for equal columns). The undamped
/// rigid-body pairs at s = 0 (Jordan blocks, output_resolvent): c_{-2} = C_q B_r and
/// c_{-1} = C_q B_q + C_r B_r, C_q / C_r the displacement / rate columns and B_q / B_r the rows
/// of the amplitude / rate states, solved together as
/// [c_{-1}; c_{-2} / r] = [C_q, C_r; 0, C_q / r] [B_q; B_r] (scaled by the contour radius r, so
/// that both blocks weigh as their terms do in G on the circle). Sets B, fit_residual (the
/// largest check of any contour, ModalModel::fit_residual), sample_points and evaluations.
template <class Scalar>
void fit_by_residues(const BasicPlant<Scalar>& plant, const BasicFitOptions<Scalar>& fit, Scalar zero_scale, ModalModel<Scalar>& model) {
  using Matrix = ComplexMatrix<Scalar>;
  const int n = static_cast<int>(model.eigenvalues.size());
  const int p = plant.outputs(), m = plant.inputs();
  const auto geometry = residue_geometry<Scalar>(model.eigenvalues, fit.offset, fit.contour_points, zero_scale, model.rigid_modes > 0);
  const std::size_t groups = geometry.contours.size();
  std::vector<ContourLaurent<Scalar>> laurent(groups);
  for (std::size_t k = 0; k < groups; ++k) {
    if (geometry.mirror[k] >= 0) continue;
    laurent[k] = contour_laurent(plant, geometry.contours[k]);
    model.sample_points.insert(model.sample_points.end(), laurent[k].points.begin(), laurent[k].points.end());
    model.evaluations += laurent[k].evaluations;
  }
  for (std::size_t k = 0; k < groups; ++k)
    if (geometry.mirror[k] >= 0) laurent[k] = conjugate(laurent[static_cast<std::size_t>(geometry.mirror[k])]);

  model.B = Matrix::Zero(n, m);
  std::vector<Scalar> misfit(groups), quadrature(groups), beyond(groups), size(groups);
  Scalar largest = 0;
  for (std::size_t k = 0; k < groups; ++k) {
    const auto& contour = geometry.contours[k];
    const auto& group = geometry.groups[k];
    const auto& l = laurent[k];
    const int states = static_cast<int>(group.size());
    const Scalar r = contour.radius;
    Matrix x, data, half;
    if (contour.order == 1) {
      data = l.laurent[0];
      half = l.half[0];
      beyond[k] = l.beyond.norm() / r;
      x.resize(p, states);
      for (int i = 0; i < states; ++i) x.col(i) = model.C.col(group[static_cast<std::size_t>(i)]);
    } else {
      // the rigid-body pairs: states 2i (amplitude) and 2i + 1 (rate), i < rigid_modes
      const int q = model.rigid_modes;
      FLEXARM_CHECK(states == 2 * q, "fit/method", "the residue route needs all " << 2 * q << " roots at s = 0 in the model");
      data.resize(2 * p, m);
      data << l.laurent[0], l.laurent[1] / r;
      half.resize(2 * p, m);
      half << l.half[0], l.half[1] / r;
      beyond[k] = l.beyond.norm() / (r * r);
      x = Matrix::Zero(2 * p, 2 * q);
      for (int i = 0; i < q; ++i) {
        x.block(0, i, p, 1) = model.C.col(2 * i);          // c_{-1} <- B_q
        x.block(0, q + i, p, 1) = model.C.col(2 * i + 1);  // c_{-1} <- B_r
        x.block(p, q + i, p, 1) = model.C.col(2 * i) / r;  // c_{-2} / r <- B_r
      }
    }
    Eigen::JacobiSVD<Matrix> svd(x, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Matrix b = svd.solve(data);
    if (contour.order == 1) {
      for (int i = 0; i < states; ++i) model.B.row(group[static_cast<std::size_t>(i)]) = b.row(i);
    } else {
      for (int i = 0; i < model.rigid_modes; ++i) {
        model.B.row(2 * i) = b.row(i);
        model.B.row(2 * i + 1) = b.row(model.rigid_modes + i);
      }
    }
    misfit[k] = (data - x * b).norm();
    quadrature[k] = (half - data).norm();
    size[k] = data.norm();
    largest = std::max(largest, size[k]);
  }
  // each relative to its contour's own principal part, with a floor for a mode the sensors or
  // the actuators do not see at all (its residue is rounding, and so is anything relative to it)
  model.fit_residual = 0;
  for (std::size_t k = 0; k < groups; ++k) {
    const Scalar scale = std::max(size[k], Tolerances<Scalar>::residue_unseen() * largest);
    if (scale > Scalar(0)) model.fit_residual = std::max({model.fit_residual, misfit[k] / scale, quadrature[k] / scale, beyond[k] / scale});
  }
  // no pole of G at any modelled eigenvalue: nothing is explained
  if (!(largest > Scalar(0))) model.fit_residual = std::numeric_limits<Scalar>::infinity();
}
}  // namespace detail

/// \brief The modal model of the plant for the given exact eigenvalues (sec. 3.3, eqs. 2-9).
///
/// C from the normalised mode shapes at the sensors (eq. 4). B by `fit.method`: svd (default),
/// the least-squares solution of eq. (9) by SVD with G(s) computed exactly at sample points
/// around each eigenvalue; residue, the exact residue of G(s) at each eigenvalue by contour
/// integration (modal/residues.hpp; at the rigid-body pairs at s = 0 the Laurent coefficients
/// c_{-1} and c_{-2}), b_j^T = C_j^+ R_j.
/// \param plant the chain with its p sensors and m actuators, and any output feedback closed
///   around it (then the model is the closed loop's, from the new inputs v to y)
/// \param eigenvalues the n modelled eigenvalues (1/time), conjugates included
/// \param fit the route to B and where G is sampled (FitOptions)
/// \return Lambda, B (n x m), C (p x n), the fit residual and the sample points used
/// \throws invalid_argument naming the field for bad options (fit/points_per_eigenvalue,
///   fit/offset, fit/method, fit/contour_points) or an empty model; pole_error when G is singular
///   on every turn of a sample point or contour
/// \code
/// const auto roots = find_eigenvalues(plant.chain(), {/*count=*/2});
/// const auto model = build_modal_model(plant, roots.values());
/// \endcode
template <class Scalar>
ModalModel<Scalar> build_modal_model(const BasicPlant<Scalar>& plant,
                                     const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& eigenvalues,
                                     const BasicFitOptions<Scalar>& fit = {}) {
  FLEXARM_CHECK(eigenvalues.size() >= 1, "model_order", "the model needs at least one eigenvalue");
  FLEXARM_CHECK(plant.outputs() > 0, "sensors", "at least one sensor is needed");
  FLEXARM_CHECK(plant.inputs() > 0, "actuators", "at least one actuator is needed");
  FLEXARM_CHECK(fit.points_per_eigenvalue >= 1, "fit/points_per_eigenvalue", "must be at least 1");
  FLEXARM_CHECK(fit.offset > Scalar(0) && fit.offset < Scalar(1), "fit/offset", "must lie in (0, 1)");
  FLEXARM_CHECK(fit.method == FitMethod::svd || fit.method == FitMethod::residue, "fit/method", "must be svd or residue");
  FLEXARM_CHECK(fit.contour_points == 0 || (fit.contour_points >= 4 && fit.contour_points % 2 == 0), "fit/contour_points",
                "must be 0 (automatic) or an even number of at least 4");
  const int n = static_cast<int>(eigenvalues.size());
  const int p = plant.outputs();
  ModalModel<Scalar> model;
  model.eigenvalues = eigenvalues;
  model.C.resize(p, n);
  const int zeros = detail::leading_zeros(eigenvalues);
  for (int j = zeros; j < n; ++j) model.C.col(j) = mode_outputs(plant, eigenvalues(j));
  if (zeros > 0) detail::rigid_body_states(plant, zeros, model);
  // around s = 0 the circle takes the frequency of the chain's first elastic mode in order of
  // magnitude (mode count 1)
  const Scalar zero_scale = detail::mode_count_frequency(detail::beta_growth(plant.chain()), Scalar(1));
  if (fit.method == FitMethod::residue) detail::fit_by_residues(plant, fit, zero_scale, model);
  else detail::fit_by_svd(plant, fit, zero_scale, model);
  return model;
}

}  // namespace flexarm
