// SPDX-License-Identifier: MIT
/// \file
/// \brief Scalar types, the transfer-matrix state and its sign conventions, defined once.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <limits>

namespace flexarm {

/// The Laplace variable and every frequency-domain quantity is complex over the real scalar.
template <class Scalar>
using Complex = std::complex<Scalar>;

/// The transfer-matrix state at a station of the chain, in the order of the paper (sec. 3.2):
///
///   x = [ -w, psi, M, V ]
///
///   w    lateral deflection of the neutral axis (length)
///   psi  slope state, psi = -dw/dz (radians); with this sign d(-w)/dz = psi
///   M    bending moment, M = EI dpsi/dz = -EI w''   (force x length)
///   V    shear force,    V = dM/dz                (force)
///
/// z runs from the left (inboard, first) end of the chain to the right (outboard) end.
/// The equations of a Bernoulli-Euler beam in this state are
///   d(-w)/dz = psi,  dpsi/dz = M/EI,  dM/dz = V,  dV/dz = -mu s^2 (-w),
/// so external loads work as +V dw and +M dpsi at a right-hand end (virtual work).
/// Consequences used throughout: a point mass m makes V jump by m s^2 w, a rotary inertia J
/// makes M jump by J s^2 psi, and a rotary joint makes psi jump by its angle theta.
enum StateIndex : int { kMinusW = 0, kPsi = 1, kMoment = 2, kShear = 3 };

/// A dynamic complex matrix (transfer functions, modal models, feedback gains at one s).
template <class Scalar>
using ComplexMatrix = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>;

template <class Scalar>
using State = Eigen::Matrix<Complex<Scalar>, 4, 1>;

/// 4x4 transfer matrix: x_right = T(s) x_left.
template <class Scalar>
using TransferMatrix = Eigen::Matrix<Complex<Scalar>, 4, 4>;

/// The second compound (matrix of 2x2 minors) of a transfer matrix, over the index pairs
/// (0,1) (0,2) (0,3) (1,2) (1,3) (2,3) of the state; see detail/compound.hpp.
template <class Scalar>
using Compound = Eigen::Matrix<Complex<Scalar>, 6, 6>;
template <class Scalar>
using CompoundVector = Eigen::Matrix<Complex<Scalar>, 6, 1>;

/// A complex number stored as mantissa * exp(log_scale), so that characteristic functions of
/// long or high-frequency chains (which grow like exp|beta|) neither overflow nor underflow.
template <class Scalar>
struct ScaledComplex {
  Complex<Scalar> mantissa{0};
  Scalar log_scale{0};

  /// The plain value; may overflow to inf for large log_scale.
  Complex<Scalar> value() const {
    using std::exp;
    return mantissa * exp(log_scale);
  }
  /// log |value|, finite even where value() would overflow (-inf for an exact zero).
  Scalar log_abs() const {
    using std::abs;
    using std::log;
    return log(abs(mantissa)) + log_scale;
  }
};

/// Numerical constants that are not user options, gathered so that none is a bare literal.
template <class Scalar>
struct NumericTraits {
  static constexpr Scalar epsilon() { return std::numeric_limits<Scalar>::epsilon(); }
  /// Beam pieces with |beta| below this use the power series of C0..C3 (closed forms lose
  /// digits to cancellation there); above it the exponential form of the compound is exact.
  static constexpr Scalar series_beta_limit() { return Scalar(1); }
  /// Largest |beta| of one piece in the block (multi-segment) boundary-value system used for
  /// mode shapes and forced responses: entries of a piece's T stay below cosh(1.5) ~ 2.4.
  static constexpr Scalar segment_beta_limit() { return Scalar(1.5); }
};

using complex = Complex<double>;

}  // namespace flexarm
