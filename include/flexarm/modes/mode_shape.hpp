// SPDX-License-Identifier: MIT
/// \file
/// \brief Mode shapes (sec. 3.3.3): the null vector of the chain's equations at an eigenvalue.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/detail/block_system.hpp"
#include "flexarm/detail/tolerances.hpp"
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
    if (!(best > Tolerances<Scalar>::vanishing_component() * state_scale)) continue;
    // ties (symmetric modes) go to the leftmost station, so the sign is reproducible
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const Complex<Scalar> v = x(4 * static_cast<int>(n) + component);
      if (nodes[n].station && abs(v) >= best * (Scalar(1) - Tolerances<Scalar>::normalisation_tie())) {
        x /= component == kMinusW ? -v : v;  // w = -(-w)
        return;
      }
    }
  }
}

}  // namespace detail

namespace detail {

/// Samples the normalised null vector x of the block system (see mode_shape).
template <class Scalar>
ModeShape<Scalar> sample_mode(const BasicChain<Scalar>& chain, const BlockSystem<Scalar>& sys,
                              const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& x, const Complex<Scalar>& lambda,
                              int points_per_beam, Scalar residual) {
  ModeShape<Scalar> out;
  out.eigenvalue = lambda;
  out.residual = residual;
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


/// Independent null vectors of the block system at its s (the rank-q step of sec. 3.3.3:
/// where P_h has rank 4 - q, q independent mode shapes exist, e.g. translation and rotation of a
/// free-free chain at s = 0). From the SVD of A(s) equilibrated by powers of two, rows then
/// columns (exact, and it removes the units of the states and equations from the rank); at
/// least one vector, the smallest singular direction. Each is normalised as ModeShape;
/// `residuals` receives |A x| / (|A|_F |x|) of each.
template <class Scalar>
Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic> null_space(const BlockSystem<Scalar>& sys,
                                                                          std::vector<Scalar>& residuals) {
  using std::abs;
  using std::frexp;
  using std::ldexp;
  using Matrix = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>;
  Matrix a = sys.matrix();
  const int n = static_cast<int>(a.cols());
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> column_scale = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Ones(n);
  const auto power_of_two_below = [](Scalar v) {
    int e = 0;
    frexp(v, &e);
    return ldexp(Scalar(1), -e);  // 1/2 <= v * result < 1
  };
  for (int i = 0; i < a.rows(); ++i) {
    const Scalar big = a.row(i).cwiseAbs().maxCoeff();
    if (big > Scalar(0)) a.row(i) *= power_of_two_below(big);
  }
  for (int j = 0; j < n; ++j) {
    const Scalar big = a.col(j).cwiseAbs().maxCoeff();
    if (big > Scalar(0)) {
      column_scale(j) = power_of_two_below(big);
      a.col(j) *= column_scale(j);
    }
  }
  // a real matrix takes the real SVD: at a real s for a real chain, and on the imaginary axis
  // for a conservative one (there A depends on s^2 only). At a real s it gives a real basis of a
  // repeated mode's null space (a complex one would mix real motions with arbitrary phases, and
  // a modal model built on it would not be conjugate-symmetric, so its gains would not be real);
  // on the axis it is the same subspace as the complex SVD's, at less cost.
  // Jacobi, not BDCSVD, although BDCSVD is 1.5 to 4.7 times faster here (17 to 43 unknowns):
  // at a repeated mode the basis is the SVD's choice, and the multi-input placement follows the
  // basis; with BDCSVD's the two-motor arm's design with complex targets no longer met its
  // specification (tests/design/several_inputs.test.cpp). The design's checks take the simple
  // route of mode_readings instead, which needs no SVD.
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> sv;
  Matrix v_all;
  if (a.imag().isZero(Scalar(0))) {
    Eigen::JacobiSVD<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> svd(a.real(), Eigen::ComputeFullV);
    sv = svd.singularValues();
    v_all = svd.matrixV().template cast<Complex<Scalar>>();
  } else {
    Eigen::JacobiSVD<Matrix> svd(a, Eigen::ComputeFullV);
    sv = svd.singularValues();
    v_all = svd.matrixV();
  }
  int q = 1;
  while (q < n && sv(n - 1 - q) <= Tolerances<Scalar>::nullity() * sv(0)) ++q;
  Matrix x(n, q);
  residuals.assign(static_cast<std::size_t>(q), Scalar(0));
  const Scalar norm = sys.frobenius_norm();
  for (int j = 0; j < q; ++j) {
    Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> v = column_scale.asDiagonal() * v_all.col(n - 1 - j);
    normalize_mode(sys, v);
    residuals[static_cast<std::size_t>(j)] = sys.multiply(v).norm() / (norm * v.norm());
    x.col(j) = v;
  }
  return x;
}

}  // namespace detail

/// The mode shape at eigenvalue `lambda`, sampled at `points_per_beam` equally spaced points
/// along each beam (ends included) and at both sides of every other element.
/// At a repeated eigenvalue with several independent shapes this is one of them; mode_shapes
/// gives them all.
template <class Scalar>
ModeShape<Scalar> mode_shape(const BasicChain<Scalar>& chain, const Complex<Scalar>& lambda, int points_per_beam = 21) {
  FLEXARM_CHECK(points_per_beam >= 2, "points_per_beam", "must be at least 2");
  detail::BlockSystem<Scalar> sys(chain, lambda);
  Scalar residual = 0;
  auto x = detail::null_vector<Scalar>(sys, residual);
  detail::normalize_mode(sys, x);
  return detail::sample_mode(chain, sys, x, lambda, points_per_beam, residual);
}

/// \brief Every independent mode shape at `lambda` (sec. 3.3.3: q of them where P_h(lambda) has
/// rank 4 - q), each normalised and sampled as mode_shape.
///
/// One shape at a simple eigenvalue; at s = 0 one per rigid-body motion the chain allows (a free
/// joint: its rotation; a pinned base: the rotation about the pin; a free-free chain:
/// translation and rotation). The set is a basis of the null space (from an SVD), not a
/// particular one: any other basis is a combination of these.
/// \param chain the chain
/// \param lambda an eigenvalue (1/time)
/// \param points_per_beam samples along each beam, ends included
/// \return q >= 1 shapes, each with its residual |A x| / (|A| |x|)
/// \code
/// const auto shapes = mode_shapes(free_free_chain, Complex<double>(0));  // translation, rotation
/// \endcode
template <class Scalar>
std::vector<ModeShape<Scalar>> mode_shapes(const BasicChain<Scalar>& chain, const Complex<Scalar>& lambda,
                                           int points_per_beam = 21) {
  FLEXARM_CHECK(points_per_beam >= 2, "points_per_beam", "must be at least 2");
  detail::BlockSystem<Scalar> sys(chain, lambda);
  std::vector<Scalar> residuals;
  const auto x = detail::null_space(sys, residuals);
  std::vector<ModeShape<Scalar>> out;
  for (int j = 0; j < x.cols(); ++j)
    out.push_back(detail::sample_mode<Scalar>(chain, sys, x.col(j), lambda, points_per_beam,
                                              residuals[static_cast<std::size_t>(j)]));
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

/// What the plant's ports read in the independent modes at one eigenvalue (mode_readings).
template <class Scalar>
struct ModeReadings {
  /// p x q: the sensors' readings of each mode, as mode_outputs (a rate sensor reads lambda
  /// times its angle).
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic> outputs;
  /// p x q: the same, but each rate sensor reads the displacement it differentiates (a joint
  /// rate reads the joint angle): the column of C for the rate state of a rigid-body pair.
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic> displacements;
  /// m x q: how much each actuator moves each mode, relative: the joint angle over the mode's
  /// largest |psi| under a joint torque, the deflection at the point over the largest |w| under
  /// a point force (0 where the mode has no slope or no deflection at all; signed, so that the
  /// rank of the matrix says which combinations of repeated modes the actuators can move). The chain's
  /// equations are symmetric, so an actuator's column of B for the mode is proportional to this
  /// collocated reading: 0 means the actuator does no work on the mode and cannot move it.
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic> participation;
  /// p x q: how much each sensor sees each mode, relative: its displacement reading over the
  /// mode's largest value of the same quantity along the chain (|w| for a deflection, |psi| for a
  /// slope or a joint angle, |M| for a moment, |V| for a shear). 0 means the sensor sits at a
  /// node of the mode: no estimator can see the mode through it.
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic> observation;
  std::vector<Scalar> residuals;  ///< |A x| / (|A| |x|) of each mode's null vector
};

namespace detail {
/// The displacement a sensor kind differentiates (itself for a displacement kind).
inline SensorKind displacement_kind(SensorKind kind) {
  switch (kind) {
    case SensorKind::joint_rate: return SensorKind::joint_angle;
    case SensorKind::deflection_rate: return SensorKind::deflection;
    case SensorKind::slope_rate: return SensorKind::slope;
    default: return kind;
  }
}
}  // namespace detail

namespace detail {
/// mode_readings of the null vectors x (columns) of the plant's block system `sys`.
template <class Scalar>
ModeReadings<Scalar> readings_of(const BasicPlant<Scalar>& plant, const BlockSystem<Scalar>& sys,
                                 const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& x,
                                 std::vector<Scalar> residuals) {
  using std::abs;
  ModeReadings<Scalar> out;
  out.residuals = std::move(residuals);
  const int q = static_cast<int>(x.cols()), p = plant.outputs(), m = plant.inputs();
  out.outputs.resize(p, q);
  out.displacements.resize(p, q);
  out.participation.resize(m, q);
  out.observation.resize(p, q);
  const auto& nodes = sys.nodes();
  for (int j = 0; j < q; ++j) {
    const typename detail::BlockSystem<Scalar>::Vector v = x.col(j);
    for (int i = 0; i < p; ++i) {
      auto sensor = plant.sensors()[static_cast<std::size_t>(i)];
      out.outputs(i, j) = detail::output(sys, sensor, v);
      sensor.kind = detail::displacement_kind(sensor.kind);
      out.displacements(i, j) = detail::output(sys, sensor, v);
    }
    Scalar largest[4] = {0, 0, 0, 0};  // of each state component over the nodes
    for (std::size_t n = 0; n < nodes.size(); ++n)
      for (int c = 0; c < 4; ++c) largest[c] = std::max(largest[c], abs(v(4 * static_cast<int>(n) + c)));
    const Scalar largest_w = largest[kMinusW], largest_psi = largest[kPsi];
    for (int i = 0; i < p; ++i) {
      const SensorKind kind = detail::displacement_kind(plant.sensors()[static_cast<std::size_t>(i)].kind);
      const int component = kind == SensorKind::deflection ? kMinusW
                            : kind == SensorKind::moment   ? kMoment
                            : kind == SensorKind::shear    ? kShear
                                                           : kPsi;  // slope, joint angle
      const Scalar scale = largest[component];
      out.observation(i, j) = scale > Scalar(0) ? out.displacements(i, j) / scale : Complex<Scalar>(0);
    }
    for (int a = 0; a < m; ++a) {
      const auto& act = plant.actuators()[static_cast<std::size_t>(a)];
      const bool torque = act.kind == ActuatorKind::joint_torque;
      const Complex<Scalar> reading = torque ? sys.joint_angle(act.element, v) : sys.state_at(act.element, act.position, kMinusW, v);
      const Scalar scale = torque ? largest_psi : largest_w;
      out.participation(a, j) = scale > Scalar(0) ? reading / scale : Complex<Scalar>(0);
    }
  }
  return out;
}
}  // namespace detail

/// \brief The readings of the plant's sensors and the participation of its actuators in every
/// independent mode at `lambda` (mode_shapes' basis; one mode at a simple eigenvalue).
/// \param plant the chain with its p sensors and m actuators
/// \param lambda an eigenvalue of the chain (1/time)
/// \param simple true if lambda is known to be a simple root of the characteristic (it appears
///        once in a certified root set): then exactly one mode exists there (the independent
///        modes at a root are at most its multiplicity), and it is found by inverse iteration on
///        the block system's band LU, as mode_outputs does, instead of the dense SVD that counts
///        the modes (O(n) against O(n^3) in the n unknowns: at the paper's arm's first mode, 17
///        unknowns, the SVD costs 400 to 700 characteristic evaluations, this route 25 to 30:
///        flexarm_bench's readings_case2 lines)
/// \return see ModeReadings
template <class Scalar>
ModeReadings<Scalar> mode_readings(const BasicPlant<Scalar>& plant, const Complex<Scalar>& lambda, bool simple = false) {
  const auto sys = detail::block_system(plant, lambda, /*with_loads=*/true);
  std::vector<Scalar> residuals;
  if (!simple) {
    const auto x = detail::null_space(sys, residuals);
    return detail::readings_of(plant, sys, x, std::move(residuals));
  }
  residuals.assign(1, Scalar(0));
  auto v = detail::null_vector<Scalar>(sys, residuals[0]);
  detail::normalize_mode(sys, v);
  return detail::readings_of(plant, sys, Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>(v), std::move(residuals));
}

}  // namespace flexarm
