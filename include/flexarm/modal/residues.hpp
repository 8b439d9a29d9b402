// SPDX-License-Identifier: MIT
/// \file
/// \brief The exact principal part of G(s) at a modelled eigenvalue by the trapezoid rule on a
/// small circle (sec. 3.3.4: "computing the transfer function's residues, perhaps by contour
/// integration"): the residue route to B of build_modal_model.
///
/// Method. Around an eigenvalue mu the exact G (response/transfer_function.hpp) is
///
///   G(s) = sum_{j=1..q} c_{-j} / (s - mu)^j  +  E(s),   E analytic in |s - mu| < D,
///
/// D the distance to the nearest other singularity of G, q the order of the pole (1 for a simple
/// eigenvalue, 2 for an undamped rigid-body motion at s = 0). On the circle s = mu + r w,
/// |w| = 1, r < D, c_{-j} = (1 / 2 pi i) int G (s - mu)^{j-1} ds is the mean of G (r w)^j, and
/// the trapezoid rule with N points is exact for the principal part and aliases only E's Taylor
/// terms of degree >= N - j: its error falls like (r / D)^N. The contour machinery is the one of
/// response/time_response.hpp's pole expansion (there 0.4 of the distance to a certified
/// neighbour); it is repeated here because the modal model knows only its modelled eigenvalues,
/// not a certified root set, and the model needs no remainder.
///
/// The assumption, stated: the contour around mu_j has the radius of the SVD fit's sample circle,
/// r = offset * |mu_j| (|mu_j| with the fit's floor; the chain's frequency scale at s = 0), capped
/// at 0.4 of the distance d_j to the nearest other modelled eigenvalue; its points are set for the
/// working precision as if no singularity of G were nearer to mu_j than D_j = min(d_j, |mu_j|)
/// (an unmodelled eigenvalue is not known to the model). Where that is wrong, it shows: the
/// half rule (every other point) gives a second value of each coefficient whose difference
/// estimates the quadrature error, and the first Laurent coefficient beyond the pole's order,
/// c_{-(q+1)}, is zero for a lone pole of order q at mu_j and equals R_k (lambda_k - mu_j) for
/// each other pole lambda_k inside the circle. Both enter the model's fit_residual.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/detail/tolerances.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "flexarm/roots/root_order.hpp"

namespace flexarm {

/// The circle and the trapezoid rule for the principal part at one distinct eigenvalue.
template <class Scalar>
struct ResidueContour {
  Complex<Scalar> centre;  ///< the modelled eigenvalue mu (1/time)
  Scalar radius = 0;       ///< r (1/time)
  /// D (1/time): no singularity of G other than mu is assumed nearer (see the file comment)
  Scalar clearance = 0;
  int points = 0;  ///< N, even
  int order = 1;   ///< q: Laurent coefficients c_{-1} .. c_{-q} wanted
};

/// The principal part on one contour, with what checks it.
template <class Scalar>
struct ContourLaurent {
  /// laurent[j - 1] = c_{-j}, p x m, j = 1..order (c_{-1} is the residue)
  std::vector<ComplexMatrix<Scalar>> laurent;
  /// the same from the half rule (every other point): |laurent - half| estimates the error
  std::vector<ComplexMatrix<Scalar>> half;
  /// c_{-(order+1)}: zero for a lone pole of the contour's order at the centre
  ComplexMatrix<Scalar> beyond;
  std::vector<Complex<Scalar>> points;  ///< where G was evaluated (the contour that succeeded)
  int evaluations = 0;                  ///< of G, with those of turned contours
};

namespace detail {

/// N for the working precision: (r / D)^N below 2^-digits, plus residue_extra_points, even, at
/// least residue_min_points (detail/tolerances.hpp).
template <class Scalar>
int residue_points(Scalar radius, Scalar clearance) {
  using std::ceil;
  using std::log2;
  using K = Tolerances<Scalar>;
  const Scalar ratio = radius / clearance;
  int n = K::residue_min_points();
  if (ratio > Scalar(0) && ratio < Scalar(1)) {
    const Scalar need = ceil(Scalar(std::numeric_limits<Scalar>::digits) / log2(Scalar(1) / ratio));
    n = std::max(n, static_cast<int>(need) + K::residue_extra_points());
  }
  return n + n % 2;
}

/// The contours of the residue route, one per distinct value of `eigenvalues` (equal values,
/// and the roots at s = 0, share one), in order of first appearance: group[k] lists the indices
/// of the eigenvalues contour k stands for. `jordan`: the zeros are undamped rigid-body pairs
/// (order 2), else simple poles.
template <class Scalar>
struct ResidueGeometry {
  std::vector<ResidueContour<Scalar>> contours;
  std::vector<std::vector<int>> groups;
  /// mirror[k] >= 0: contour k is the conjugate of contour mirror[k] (a real plant's G(conj s) =
  /// conj G(s)), and its coefficients are the conjugates of that one's, at no evaluation.
  std::vector<int> mirror;
  /// exact G evaluations the contours need (mirrors cost none; turns not counted)
  int evaluations() const {
    int e = 0;
    for (std::size_t k = 0; k < contours.size(); ++k)
      if (mirror[k] < 0) e += contours[k].points;
    return e;
  }
};

/// \param eigenvalues the modelled eigenvalues (zeros first, as find_eigenvalues orders them)
/// \param offset the radius as a fraction of |mu| (BasicFitOptions::offset)
/// \param points 0 for residue_points, else the trapezoid points of every contour
/// \param zero_scale the chain's frequency scale for the contour at s = 0 (1/time)
/// \param jordan the zeros are undamped rigid-body pairs (c_{-2} is wanted there)
template <class Scalar>
ResidueGeometry<Scalar> residue_geometry(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& eigenvalues, Scalar offset,
                                         int points, Scalar zero_scale, bool jordan) {
  using std::abs;
  using C = Complex<Scalar>;
  using K = Tolerances<Scalar>;
  ResidueGeometry<Scalar> out;
  const int n = static_cast<int>(eigenvalues.size());
  // the fit's floor for eigenvalues near 0 (fit_sample_points)
  Scalar floor = 0;
  for (int j = 0; j < n; ++j) floor = std::max(floor, abs(eigenvalues(j)));
  floor *= K::fit_radius_floor();
  std::vector<C> distinct;
  for (int j = 0; j < n; ++j) {
    const auto it = std::find(distinct.begin(), distinct.end(), eigenvalues(j));
    if (it != distinct.end()) {
      out.groups[static_cast<std::size_t>(it - distinct.begin())].push_back(j);
      continue;
    }
    distinct.push_back(eigenvalues(j));
    out.groups.push_back({j});
  }
  const Scalar infinity = std::numeric_limits<Scalar>::infinity();
  for (std::size_t k = 0; k < distinct.size(); ++k) {
    const C mu = distinct[k];
    Scalar d = infinity;  // to the nearest other modelled eigenvalue
    for (std::size_t i = 0; i < distinct.size(); ++i)
      if (i != k) d = std::min(d, abs(distinct[i] - mu));
    const Scalar scale = mu == C(0) ? std::max(zero_scale, floor) : std::max(abs(mu), floor);
    ResidueContour<Scalar> c;
    c.centre = mu;
    c.radius = std::min(offset * scale, K::residue_neighbour_ratio() * d);
    c.clearance = std::min(d, scale);
    c.points = points > 0 ? points : residue_points(c.radius, c.clearance);
    c.order = mu == C(0) && jordan ? 2 : 1;
    out.contours.push_back(c);
  }
  out.mirror.assign(distinct.size(), -1);
  for (std::size_t k = 0; k < distinct.size(); ++k) {
    if (!(distinct[k].imag() < Scalar(0))) continue;
    for (std::size_t i = 0; i < distinct.size(); ++i)
      if (distinct[i].imag() > Scalar(0) && RootOrder<Scalar>::conjugates(distinct[i], distinct[k]) &&
          out.groups[i].size() == out.groups[k].size() && out.mirror[i] < 0) {
        out.mirror[k] = static_cast<int>(i);
        // the mirrored circle is the conjugate of the upper one's
        out.contours[k].radius = out.contours[i].radius;
        out.contours[k].points = out.contours[i].points;
        break;
      }
  }
  return out;
}

/// c_{-1} .. c_{-(order+1)} of the plant's G at the contour's centre, by the trapezoid rule at
/// angles (k + 1/2 + turn) 2 pi / N (mirrored below the real axis, so that conjugate contours are
/// conjugate and none meets the real axis at N / 2 even); the half rule from the even k.
/// \throws pole_error when G is singular at a point of every turn of the contour
template <class Scalar>
ContourLaurent<Scalar> contour_laurent(const BasicPlant<Scalar>& plant, const ResidueContour<Scalar>& contour) {
  using std::cos;
  using std::sin;
  using C = Complex<Scalar>;
  using Matrix = ComplexMatrix<Scalar>;
  const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
  const int n = contour.points, q = contour.order;
  const int p = plant.outputs(), m = plant.inputs();
  int evaluations = 0;
  for (int turn = 0; turn <= Tolerances<Scalar>::residue_max_turns(); ++turn) {
    ContourLaurent<Scalar> out;
    out.laurent.assign(static_cast<std::size_t>(q), Matrix::Zero(p, m));
    out.half.assign(static_cast<std::size_t>(q), Matrix::Zero(p, m));
    out.beyond = Matrix::Zero(p, m);
    bool ok = true;
    for (int k = 0; k < n && ok; ++k) {
      Scalar angle = (Scalar(k) + Scalar(0.5) + Tolerances<Scalar>::residue_turn_step() * Scalar(turn)) * Scalar(2) * pi / Scalar(n);
      if (contour.centre.imag() < Scalar(0)) angle = -angle;
      const C offset = contour.radius * C(cos(angle), sin(angle));
      const C s = contour.centre + offset;
      out.points.push_back(s);
      const auto g = try_transfer_function(plant, s);
      ++evaluations;
      if (!g) {
        ok = false;
        break;
      }
      C power(1);
      for (int j = 1; j <= q + 1; ++j) {
        power *= offset;
        const Matrix term = *g * power;
        if (j <= q) {
          out.laurent[static_cast<std::size_t>(j - 1)] += term;
          if (k % 2 == 0) out.half[static_cast<std::size_t>(j - 1)] += term;
        } else {
          out.beyond += term;
        }
      }
    }
    if (!ok) continue;
    out.evaluations = evaluations;
    for (auto& c : out.laurent) c /= Scalar(n);
    for (auto& c : out.half) c /= Scalar(n / 2);
    out.beyond /= Scalar(n);
    if (contour.centre.imag() == Scalar(0)) {  // real on the real axis (a real plant)
      for (auto& c : out.laurent) c = c.real().template cast<C>();
      for (auto& c : out.half) c = c.real().template cast<C>();
      out.beyond = out.beyond.real().template cast<C>();
    }
    return out;
  }
  throw pole_error("fit/method: G is singular on every turn of the residue contour around s = " +
                   std::to_string(static_cast<double>(contour.centre.real())) + (contour.centre.imag() < Scalar(0) ? " - " : " + ") +
                   std::to_string(static_cast<double>(std::abs(contour.centre.imag()))) +
                   "i (another eigenvalue on the circle)");
}

/// The conjugate of a contour's coefficients (the mirrored contour of a real plant).
template <class Scalar>
ContourLaurent<Scalar> conjugate(const ContourLaurent<Scalar>& a) {
  ContourLaurent<Scalar> out;
  for (const auto& c : a.laurent) out.laurent.push_back(c.conjugate());
  for (const auto& c : a.half) out.half.push_back(c.conjugate());
  out.beyond = a.beyond.conjugate();
  return out;
}

}  // namespace detail

}  // namespace flexarm
