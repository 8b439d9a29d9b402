// SPDX-License-Identifier: MIT
/// \file
/// \brief The modal state-space model (sec. 3.3): Lambda, C from mode shapes, B fitted by SVD.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/modal/fit_options.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "flexarm/roots/root_order.hpp"

namespace flexarm {

/// The real form of a modal model: a 2x2 block [sigma, omega; -omega, sigma] per complex pair
/// (states q1 = Re x, q2 = -Im x of the pair's first member, which has omega > 0), 1x1 blocks for
/// real eigenvalues. The form other control tools (python-control, MATLAB) accept.
template <class Scalar>
struct RealModalModel {
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> A, B, C;
};

/// dx/dt = Lambda x + B u, y = C x (eqs. 2-6), x the modal coordinates.
template <class Scalar>
struct ModalModel {
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> eigenvalues;  ///< diagonal of Lambda
  ComplexMatrix<Scalar> B;                                          ///< n x m, fitted (eq. 9)
  ComplexMatrix<Scalar> C;                                          ///< p x n, c_ij = w_j(z_i) (eq. 4)
  /// ||X b - g|| / ||g|| over all actuators: what the n modes cannot explain of the exact G(s)
  /// at the sample points (the residual modes' contribution).
  Scalar fit_residual = 0;
  std::vector<Complex<Scalar>> sample_points;

  ComplexMatrix<Scalar> A() const { return eigenvalues.asDiagonal(); }

  /// 2-norm condition number of C (infinite when C is rank deficient): how well the sensors
  /// observe the modelled modes, and the error gain of the output gains K C^+.
  Scalar output_condition() const {
    Eigen::JacobiSVD<ComplexMatrix<Scalar>> svd(C);
    const auto& sv = svd.singularValues();
    return sv.size() > 0 && sv(sv.size() - 1) > Scalar(0) ? sv(0) / sv(sv.size() - 1)
                                                          : std::numeric_limits<Scalar>::infinity();
  }

  /// G_n(s) = C (sI - Lambda)^{-1} B, eq. (5).
  ComplexMatrix<Scalar> transfer_function(const Complex<Scalar>& s) const {
    Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> d = (s - eigenvalues.array()).inverse().matrix();
    return C * d.asDiagonal() * B;
  }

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
/// Turns of a fit sample point about its eigenvalue (0.3 rad each) before giving up: more than
/// enough to step off an eigenvalue that a wandering design run put on the circle.
constexpr int kMaxFitPointTurns = 8;

/// Sample points on a circle of radius offset * max(|lambda|, floor) around each eigenvalue,
/// at angles (k + 1/2) 2 pi / K, so that points around conjugate eigenvalues are conjugate
/// and none lies on the real axis for real lambda (points never coincide with lambda itself).
template <class Scalar>
std::vector<Complex<Scalar>> fit_sample_points(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& lambdas,
                                               const BasicFitOptions<Scalar>& fit) {
  using std::abs;
  using std::cos;
  using std::sin;
  const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
  Scalar floor = 0;
  for (int j = 0; j < lambdas.size(); ++j) floor = std::max(floor, abs(lambdas(j)));
  floor *= Scalar(1e-3);
  std::vector<Complex<Scalar>> points;
  for (int j = 0; j < lambdas.size(); ++j) {
    const Complex<Scalar> l = lambdas(j);
    const Scalar radius = fit.offset * std::max(abs(l), floor);
    for (int k = 0; k < fit.points_per_eigenvalue; ++k) {
      // mirror the angles for the lower member of a pair so that the set is conjugate-symmetric
      Scalar angle = (Scalar(k) + Scalar(0.5)) * Scalar(2) * pi / Scalar(fit.points_per_eigenvalue);
      if (l.imag() < 0) angle = -angle;
      points.push_back(l + radius * Complex<Scalar>(cos(angle), sin(angle)));
    }
  }
  return points;
}
}  // namespace detail

/// \brief The modal model of the plant for the given exact eigenvalues (sec. 3.3, eqs. 2-9).
///
/// C from the normalised mode shapes at the sensors (eq. 4), B from the least-squares solution
/// of eq. (9) by SVD, with G(s) computed exactly at sample points around each eigenvalue.
/// \param plant the chain with its p sensors and m actuators
/// \param eigenvalues the n modelled eigenvalues (1/time), conjugates included
/// \param fit where G is sampled (FitOptions)
/// \return Lambda, B (n x m), C (p x n), the fit residual and the sample points used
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
  const int n = static_cast<int>(eigenvalues.size());
  const int p = plant.outputs();
  const int m = plant.inputs();
  ModalModel<Scalar> model;
  model.eigenvalues = eigenvalues;
  model.C.resize(p, n);
  for (int j = 0; j < n; ++j) model.C.col(j) = mode_outputs(plant, eigenvalues(j));
  model.sample_points = detail::fit_sample_points(eigenvalues, fit);
  const int r = static_cast<int>(model.sample_points.size());
  ComplexMatrix<Scalar> x(p * r, n), g(p * r, m);
  for (int k = 0; k < r; ++k) {
    Complex<Scalar>& s = model.sample_points[static_cast<std::size_t>(k)];
    // a sample point on another eigenvalue (a wandering design run can put one there) makes G
    // infinite: turn it about its eigenvalue until G is finite
    const Complex<Scalar> centre = eigenvalues(k / fit.points_per_eigenvalue);
    auto gk = detail::try_transfer_function(plant, s);
    for (int turn = 0; !gk && turn < detail::kMaxFitPointTurns; ++turn) {
      s = centre + (s - centre) * std::polar(Scalar(1), Scalar(0.3));
      gk = detail::try_transfer_function(plant, s);
    }
    if (!gk) throw pole_error("fit: every turn of the sample point about eigenvalue " + std::to_string(k / fit.points_per_eigenvalue) +
                              " met an eigenvalue of the chain");
    g.middleRows(k * p, p) = *gk;
    for (int j = 0; j < n; ++j) x.block(k * p, j, p, 1) = model.C.col(j) / (s - eigenvalues(j));
  }
  Eigen::BDCSVD<ComplexMatrix<Scalar>> svd(x, Eigen::ComputeThinU | Eigen::ComputeThinV);
  model.B = svd.solve(g);
  model.fit_residual = (x * model.B - g).norm() / g.norm();
  return model;
}

}  // namespace flexarm
