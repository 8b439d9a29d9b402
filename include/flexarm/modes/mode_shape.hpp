// SPDX-License-Identifier: MIT
/// \file
/// \brief Mode shapes (sec. 3.3.3): the null vector of the chain's equations at an eigenvalue.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/detail/block_system.hpp"
#include "flexarm/plant/plant.hpp"

namespace flexarm {

template <class Scalar>
struct ModeSample {
  std::size_t element;  ///< element the sample lies in
  Scalar position;      ///< distance from that element's left end
  Scalar z;             ///< arc length from the left end of the chain
  State<Scalar> state;  ///< [-w, psi, M, V]
};

/// A mode shape, normalised so that the largest |w| at the element ends (the stations) is 1
/// and real positive there; a mode with no deflection at any station (e.g. a pinned-pinned beam)
/// is normalised by its largest |psi| at the stations instead.
template <class Scalar>
struct ModeShape {
  Complex<Scalar> eigenvalue;
  std::vector<ModeSample<Scalar>> samples;
  /// theta of every rotary joint (indexed like the chain's elements; 0 for other elements).
  std::vector<Complex<Scalar>> joint_angles;
  /// |A x| / (|A| |x|) of the normalised null vector: small when `eigenvalue` is a root.
  Scalar residual = 0;
};

namespace detail {

/// Null vector of the block system at an eigenvalue by inverse iteration (three solves with a
/// fixed start vector, one banded LU). Partial-pivoting LU of A(lambda) is accurate for this: the
/// error in the root only makes A nearly singular, and inverse iteration converges to the null
/// vector at the rate |sigma_min / sigma_next|. `residual` is |A x| / (|A|_F |x|).
template <class Scalar>
Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> null_vector(const BlockSystem<Scalar>& sys, Scalar& residual) {
  using V = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>;
  const int n = sys.size();
  V x(n);
  for (int i = 0; i < n; ++i) x(i) = Complex<Scalar>(Scalar(1) + Scalar(i % 7) / Scalar(7), Scalar(i % 3) / Scalar(5));
  const auto lu = sys.factorize();
  bool exactly_singular = lu.first_zero_pivot() >= 0;
  for (int it = 0; it < 3 && !exactly_singular; ++it) {
    V y = lu.solve(x);
    exactly_singular = !y.allFinite() || y.norm() == Scalar(0);
    if (!exactly_singular) x = y / y.norm();
  }
  if (exactly_singular) {
    // an exactly singular pivot: fall back to the SVD of the dense matrix (slower, same answer)
    Eigen::JacobiSVD<Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>> svd(sys.matrix(), Eigen::ComputeFullV);
    x = svd.matrixV().col(n - 1);
  }
  residual = sys.multiply(x).norm() / (sys.frobenius_norm() * x.norm());
  return x;
}

/// Scales x by the normalisation of ModeShape (largest |w| at the stations is 1, real; else psi).
template <class Scalar>
void normalize_mode(const BlockSystem<Scalar>& sys, Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& x) {
  using std::abs;
  const auto& nodes = sys.nodes();
  for (int component : {static_cast<int>(kMinusW), static_cast<int>(kPsi)}) {
    Scalar state_scale = 0, best = 0;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const Scalar v = abs(x(4 * static_cast<int>(n) + component));
      state_scale = std::max(state_scale, v);
      if (nodes[n].station) best = std::max(best, v);
    }
    // deflection unless it vanishes at every station (to rounding)
    if (!(best > Scalar(1e-8) * state_scale)) continue;
    // ties (symmetric modes) go to the leftmost station, so the sign is reproducible
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const Complex<Scalar> v = x(4 * static_cast<int>(n) + component);
      if (nodes[n].station && abs(v) >= best * (Scalar(1) - Scalar(1e-6))) {
        x /= component == kMinusW ? -v : v;  // w = -(-w)
        return;
      }
    }
  }
}

}  // namespace detail

/// The mode shape at eigenvalue `lambda`, sampled at `points_per_beam` equally spaced points
/// along each beam (ends included) and at both sides of every other element.
template <class Scalar>
ModeShape<Scalar> mode_shape(const BasicChain<Scalar>& chain, const Complex<Scalar>& lambda, int points_per_beam = 21) {
  using std::abs;
  FLEXARM_CHECK(points_per_beam >= 2, "points_per_beam", "must be at least 2");
  detail::BlockSystem<Scalar> sys(chain, lambda);
  ModeShape<Scalar> out;
  out.eigenvalue = lambda;
  auto x = detail::null_vector<Scalar>(sys, out.residual);

  detail::normalize_mode(sys, x);

  // samples: propagate from the nearest node at or before each point inside the beam; the
  // block mesh cuts beams into |beta| <= 1.5 spans, so these short products are accurate
  const auto& nodes = sys.nodes();
  for (std::size_t e = 0; e < chain.size(); ++e) {
    const auto* b = std::get_if<BasicBeam<Scalar>>(&chain.element(e));
    if (!b) continue;
    std::vector<std::pair<int, Scalar>> beam_nodes;  // (node, position in the beam)
    for (std::size_t p = 0; p < sys.pieces().size(); ++p)
      if (sys.pieces()[p].element == e) {
        beam_nodes.push_back({static_cast<int>(p), Scalar(0)});
        break;
      }
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (nodes[n].element == e) beam_nodes.push_back({static_cast<int>(n), nodes[n].position});
    const Scalar z0 = nodes[static_cast<std::size_t>(beam_nodes.front().first)].z;
    for (int k = 0; k < points_per_beam; ++k) {
      const Scalar pos = b->length * Scalar(k) / Scalar(points_per_beam - 1);
      auto from = beam_nodes.front();
      for (const auto& bn : beam_nodes)
        if (bn.second <= pos) from = bn;
      State<Scalar> v = x.template segment<4>(4 * from.first);
      if (pos > from.second) v = b->piece_transfer_matrix(lambda, pos - from.second) * v;
      out.samples.push_back({e, pos, z0 + pos, v});
    }
  }
  out.joint_angles.assign(chain.size(), Complex<Scalar>(0));
  for (std::size_t e = 0; e < chain.size(); ++e)
    if (std::holds_alternative<BasicRotaryJoint<Scalar>>(chain.element(e))) out.joint_angles[e] = x(sys.joint_unknown(e));
  return out;
}

/// \brief The readings of the plant's sensors in the normalised mode at `lambda` (sec. 3.3.3).
///
/// c_ij = w_j(z_i) of eq. (4): column j of the modal model's C. A rate sensor reads lambda
/// times its angle.
/// \param plant the chain and its p sensors
/// \param lambda an eigenvalue of the chain (1/time)
/// \param residual if given, receives |A x| / (|A| |x|) of the null vector (small at a root)
/// \return p values, in the plant's sensor order, for the mode normalised as ModeShape
template <class Scalar>
Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> mode_outputs(const BasicPlant<Scalar>& plant, const Complex<Scalar>& lambda,
                                                              Scalar* residual = nullptr) {
  const auto sys = detail::block_system(plant, lambda, /*with_loads=*/false);
  Scalar res = 0;
  auto x = detail::null_vector<Scalar>(sys, res);
  if (residual) *residual = res;
  detail::normalize_mode(sys, x);
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> c(plant.outputs());
  for (int i = 0; i < plant.outputs(); ++i) c(i) = detail::output(sys, plant.sensors()[static_cast<std::size_t>(i)], x);
  return c;
}

}  // namespace flexarm
