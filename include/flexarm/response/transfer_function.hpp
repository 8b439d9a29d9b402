// SPDX-License-Identifier: MIT
/// \file
/// \brief The exact transfer function G(s) from actuators to sensors (sec. 3.3.4).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "flexarm/chain/block_system.hpp"
#include "flexarm/chain/characteristic.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/response/ports.hpp"

namespace flexarm {

template <class Scalar>
using ComplexMatrix = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>;

/// G(s): p x m, entry (i, k) the response of sensor i to a unit input of actuator k, from the
/// boundary-value problem of the whole chain (block form, see chain/block_system.hpp) — not a
/// modal sum. Throws invalid_argument if a sensor or actuator does not fit the chain, or if s is
/// an eigenvalue (to rounding), where G has a pole.
template <class Scalar>
ComplexMatrix<Scalar> transfer_function(const BasicChain<Scalar>& chain, const std::vector<BasicSensor<Scalar>>& sensors,
                                        const std::vector<BasicActuator<Scalar>>& actuators, const Complex<Scalar>& s) {
  FLEXARM_CHECK(!sensors.empty(), "sensors", "at least one sensor is needed");
  FLEXARM_CHECK(!actuators.empty(), "actuators", "at least one actuator is needed");
  for (std::size_t i = 0; i < sensors.size(); ++i) validate(sensors[i], chain, "sensors/" + std::to_string(i));
  for (std::size_t k = 0; k < actuators.size(); ++k) validate(actuators[k], chain, "actuators/" + std::to_string(k));
  std::vector<detail::ChainPoint<Scalar>> points, loads;
  for (const auto& x : sensors)
    if (x.kind == SensorKind::deflection || x.kind == SensorKind::slope) points.push_back({x.element, x.position});
  for (const auto& a : actuators)
    if (a.kind == ActuatorKind::point_force) loads.push_back({a.element, a.position});
  detail::BlockSystem<Scalar> sys(chain, s, points, loads);
  ComplexMatrix<Scalar> rhs(sys.size(), static_cast<int>(actuators.size()));
  for (std::size_t k = 0; k < actuators.size(); ++k) rhs.col(static_cast<int>(k)) = sys.input(actuators[k]);
  const auto lu = sys.factorize();  // banded LU: O(size) work instead of O(size^3)
  const ComplexMatrix<Scalar> x = lu.solve(rhs);
  // an eigenvalue makes A singular: the solution blows up or the pivots vanish
  // (max |.| from max |.|^2: one sqrt, not a hypot per entry)
  using std::sqrt;
  const Scalar growth =
      sqrt(x.cwiseAbs2().maxCoeff()) * sys.max_abs_entry() / std::max(sqrt(rhs.cwiseAbs2().maxCoeff()), Scalar(1e-300));
  FLEXARM_CHECK(lu.first_zero_pivot() < 0 && x.allFinite() &&
                    growth < Scalar(1) / (Scalar(16) * NumericTraits<Scalar>::epsilon()),
                "s",
                "G(s) is evaluated at an eigenvalue of the chain (s = " << s.real() << (s.imag() < 0 ? " - " : " + ")
                                                                          << std::abs(s.imag()) << "i)");
  ComplexMatrix<Scalar> g(static_cast<int>(sensors.size()), static_cast<int>(actuators.size()));
  for (std::size_t k = 0; k < actuators.size(); ++k) {
    const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> col = x.col(static_cast<int>(k));
    for (std::size_t i = 0; i < sensors.size(); ++i) g(static_cast<int>(i), static_cast<int>(k)) = sys.output(sensors[i], col);
  }
  return g;
}

}  // namespace flexarm
