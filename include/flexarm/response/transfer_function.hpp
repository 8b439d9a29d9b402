// SPDX-License-Identifier: MIT
/// \file
/// \brief The exact transfer function G(s) from actuators to sensors (sec. 3.3.4).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "flexarm/detail/block_system.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/plant/plant.hpp"

namespace flexarm {

namespace detail {

/// G(s), or nothing when s is an eigenvalue of the chain to working precision (the block
/// system is singular: a zero pivot, a non-finite solution, or a solution grown past
/// Tolerances::pole_growth, 1 / (16 eps), relative to the data). The numerical fact is an
/// empty optional, not an exception: build_modal_model moves its sample point instead.
template <class Scalar>
std::optional<ComplexMatrix<Scalar>> try_transfer_function(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s) {
  using std::sqrt;
  const auto sys = block_system(plant, s);
  ComplexMatrix<Scalar> rhs(sys.size(), plant.inputs());
  for (int k = 0; k < plant.inputs(); ++k) rhs.col(k) = input(sys, plant.actuators()[static_cast<std::size_t>(k)]);
  const auto lu = sys.factorize();  // banded LU: O(size) work instead of O(size^3)
  const ComplexMatrix<Scalar> x = lu.solve(rhs);
  // max |.| from max |.|^2: one sqrt, not a hypot per entry
  const Scalar growth = sqrt(x.cwiseAbs2().maxCoeff()) * sys.max_abs_entry() /
                        std::max(sqrt(rhs.cwiseAbs2().maxCoeff()), std::numeric_limits<Scalar>::min());
  if (lu.first_zero_pivot() >= 0 || !x.allFinite() || !(growth < Tolerances<Scalar>::pole_growth()))
    return std::nullopt;
  ComplexMatrix<Scalar> g(plant.outputs(), plant.inputs());
  for (int k = 0; k < plant.inputs(); ++k) {
    const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> col = x.col(k);
    for (int i = 0; i < plant.outputs(); ++i) g(i, k) = output(sys, plant.sensors()[static_cast<std::size_t>(i)], col);
  }
  return g;
}

}  // namespace detail

/// \brief The exact transfer function G(s) of the plant (sec. 3.3.4).
///
/// Solved from the boundary-value problem of the whole chain (detail/block_system.hpp), not a
/// modal sum.
/// \param plant the chain with its p sensors and m actuators (at least one of each)
/// \param s the Laplace variable (1/time); s = j omega gives the frequency response
/// \return p x m; entry (i, k) is sensor i's response to a unit input of actuator k (units of
///   sensor i per unit of actuator k)
/// \throws invalid_argument if the plant has no sensor or no actuator, or s is not finite
/// \throws pole_error if s is an eigenvalue of the chain to working precision (G has a pole)
/// \code
/// const Plant plant(arm, {{SensorKind::joint_angle, 1}}, {{ActuatorKind::joint_torque, 1}});
/// const complex g = transfer_function(plant, complex(0, 2.0))(0, 0);  // theta / tau at 2 rad/s
/// \endcode
template <class Scalar>
ComplexMatrix<Scalar> transfer_function(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s) {
  using std::abs;
  FLEXARM_CHECK(plant.outputs() > 0, "sensors", "at least one sensor is needed");
  FLEXARM_CHECK(plant.inputs() > 0, "actuators", "at least one actuator is needed");
  auto g = detail::try_transfer_function(plant, s);
  if (!g) {
    std::ostringstream message;
    message << "s: G(s) is evaluated at an eigenvalue of the chain (s = " << s.real() << (s.imag() < 0 ? " - " : " + ")
            << abs(s.imag()) << "i)";
    throw pole_error(message.str());
  }
  return *std::move(g);
}

}  // namespace flexarm
