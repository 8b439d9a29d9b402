// SPDX-License-Identifier: MIT
/// \file
/// \brief The plant: a chain with its sensors and actuators, validated once (the model).
///
/// The algorithms above the chain (mode_outputs, transfer_function, build_modal_model, design)
/// take a plant, as pinocchio's algorithms take a model: an immutable description checked when
/// it is built, so that nothing re-validates inside a loop. What is computed at one s (the
/// block system and its factorisation) is data, built per call from the plant.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/detail/block_system.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/plant/ports.hpp"

namespace flexarm {

template <class Scalar>
class BasicPlant {
 public:
  using chain_type = BasicChain<Scalar>;
  using sensor_type = BasicSensor<Scalar>;
  using actuator_type = BasicActuator<Scalar>;

  /// Validates every sensor and actuator against the chain; throws invalid_argument naming
  /// the first that does not fit, as `<prefix>sensors/<i>/...` or `<prefix>actuators/<k>/...`
  /// (a spec passes prefix "/" so that the names are JSON pointers).
  /// \param chain the arm (lengths, stiffnesses and masses in one consistent set of units)
  /// \param sensors the outputs y, in order (may be empty: an arm to analyse only); each reads a
  ///   joint angle (rad) or rate (rad/time), or a deflection (length) or slope (rad) at a point
  /// \param actuators the inputs u, in order (may be empty): joint torques (force x length) or
  ///   point forces (force)
  /// \param prefix put before every field name in a message ("/" for a spec: JSON pointers)
  /// \return (constructor) the validated, immutable plant
  /// \throws invalid_argument naming the first sensor or actuator that does not fit the chain
  /// \code
  /// const Plant plant(arm, {{SensorKind::joint_angle, 1}, {SensorKind::joint_rate, 1}},
  ///                   {{ActuatorKind::joint_torque, 1}});
  /// \endcode
  explicit BasicPlant(chain_type chain, std::vector<sensor_type> sensors = {}, std::vector<actuator_type> actuators = {},
                      const std::string& prefix = "")
      : chain_(std::move(chain)), sensors_(std::move(sensors)), actuators_(std::move(actuators)) {
    for (std::size_t i = 0; i < sensors_.size(); ++i) validate(sensors_[i], chain_, prefix + "sensors/" + std::to_string(i));
    for (std::size_t k = 0; k < actuators_.size(); ++k)
      validate(actuators_[k], chain_, prefix + "actuators/" + std::to_string(k));
    for (const auto& x : sensors_)
      if (x.kind == SensorKind::deflection || x.kind == SensorKind::slope) points_.push_back({x.element, x.position});
    for (const auto& a : actuators_)
      if (a.kind == ActuatorKind::point_force) loads_.push_back({a.element, a.position});
  }

  const chain_type& chain() const { return chain_; }
  const std::vector<sensor_type>& sensors() const { return sensors_; }
  const std::vector<actuator_type>& actuators() const { return actuators_; }
  /// p, the number of outputs.
  int outputs() const { return static_cast<int>(sensors_.size()); }
  /// m, the number of inputs.
  int inputs() const { return static_cast<int>(actuators_.size()); }

  /// The same plant with the feedback gains of joint `index` replaced. The geometry and the
  /// joints' actuation are unchanged, so the ports stay valid and are not checked again.
  BasicPlant with_joint_gains(std::size_t index, Scalar kp, Scalar kv) const {
    BasicPlant p = *this;
    p.chain_ = chain_.with_joint_gains(index, kp, kv);
    return p;
  }

  /// The points of the chain where deflection and slope sensors read the state.
  const std::vector<detail::ChainPoint<Scalar>>& measurement_points() const { return points_; }
  /// The points where point forces act.
  const std::vector<detail::ChainPoint<Scalar>>& load_points() const { return loads_; }

 private:
  chain_type chain_;
  std::vector<sensor_type> sensors_;
  std::vector<actuator_type> actuators_;
  std::vector<detail::ChainPoint<Scalar>> points_, loads_;
};

using Plant = BasicPlant<double>;

namespace detail {

/// The block system of the plant's chain at s, cut at every measurement point and load.
template <class Scalar>
BlockSystem<Scalar> block_system(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s, bool with_loads = true) {
  return BlockSystem<Scalar>(plant.chain(), s, plant.measurement_points(),
                             with_loads ? plant.load_points() : std::vector<ChainPoint<Scalar>>{});
}

/// The right-hand side of a unit input of actuator `a`.
template <class Scalar>
typename BlockSystem<Scalar>::Vector input(const BlockSystem<Scalar>& sys, const BasicActuator<Scalar>& a) {
  return a.kind == ActuatorKind::joint_torque ? sys.joint_torque_input(a.element)
                                              : sys.point_force_input(a.element, a.position);
}

/// The reading of sensor `sensor` in a solution x of the block system.
template <class Scalar>
Complex<Scalar> output(const BlockSystem<Scalar>& sys, const BasicSensor<Scalar>& sensor,
                       const typename BlockSystem<Scalar>::Vector& x) {
  switch (sensor.kind) {
    case SensorKind::joint_angle: return sys.joint_angle(sensor.element, x);
    case SensorKind::joint_rate: return sys.s() * sys.joint_angle(sensor.element, x);
    case SensorKind::deflection: return -sys.state_at(sensor.element, sensor.position, kMinusW, x);  // w = -(-w)
    case SensorKind::slope: return sys.state_at(sensor.element, sensor.position, kPsi, x);
  }
  return Complex<Scalar>(0);
}

}  // namespace detail

}  // namespace flexarm
