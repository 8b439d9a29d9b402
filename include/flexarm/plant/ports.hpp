// SPDX-License-Identifier: MIT
/// \file
/// \brief Sensors (outputs) and actuators (inputs) attached to a chain; the plant (plant.hpp)
/// holds them with the chain.
#pragma once

#include <string>

#include "flexarm/chain/chain.hpp"
#include "flexarm/errors.hpp"

namespace flexarm {

enum class SensorKind {
  joint_angle,  ///< theta = psi_right - psi_left of a rotary joint (radians)
  joint_rate,   ///< s theta (radians / time)
  deflection,   ///< w at a point (length); note w, not the state's -w
  slope,        ///< the state psi = -dw/dz at a point (radians)
  deflection_rate,  ///< s w at a point (length / time)
  slope_rate,       ///< s psi at a point (radians / time)
  moment,       ///< the bending moment M of the state at a point (force x length): a strain gauge
  shear         ///< the shear force V of the state at a point (force)
};

/// Whether the sensor reads a joint (angle or rate) rather than a point of the chain.
inline bool is_joint_sensor(SensorKind k) { return k == SensorKind::joint_angle || k == SensorKind::joint_rate; }
/// Whether the sensor reads s times a displacement.
inline bool is_rate_sensor(SensorKind k) {
  return k == SensorKind::joint_rate || k == SensorKind::deflection_rate || k == SensorKind::slope_rate;
}

enum class ActuatorKind {
  joint_torque,  ///< torque across an actuated rotary joint, positive in the sense of theta
  point_force    ///< lateral force at a point, positive in the sense of w
};

/// Where a sensor or actuator sits: an element of the chain and, for deflection, slope and
/// point force, the distance from that element's left end (0 for lumped elements: the station).
template <class Scalar>
struct BasicSensor {
  SensorKind kind = SensorKind::joint_angle;
  std::size_t element = 0;
  Scalar position = 0;
  std::string name;
};

template <class Scalar>
struct BasicActuator {
  ActuatorKind kind = ActuatorKind::joint_torque;
  std::size_t element = 0;
  Scalar position = 0;
  std::string name;
};

using Sensor = BasicSensor<double>;
using Actuator = BasicActuator<double>;

inline const char* to_string(SensorKind k) {
  switch (k) {
    case SensorKind::joint_angle: return "joint_angle";
    case SensorKind::joint_rate: return "joint_rate";
    case SensorKind::deflection: return "deflection";
    case SensorKind::slope: return "slope";
    case SensorKind::deflection_rate: return "deflection_rate";
    case SensorKind::slope_rate: return "slope_rate";
    case SensorKind::moment: return "moment";
    case SensorKind::shear: return "shear";
  }
  return "unknown";
}
inline const char* to_string(ActuatorKind k) {
  switch (k) {
    case ActuatorKind::joint_torque: return "joint_torque";
    case ActuatorKind::point_force: return "point_force";
  }
  return "unknown";
}

namespace detail {
template <class Scalar>
void check_point(const BasicChain<Scalar>& chain, std::size_t element, Scalar position, const std::string& field) {
  FLEXARM_CHECK(element < chain.size(), field + "/element",
                "element " << element << " does not exist (the chain has " << chain.size() << ")");
  check_nonnegative(position, field + "/position");
  FLEXARM_CHECK(position <= element_length(chain.element(element)), field + "/position",
                "must not exceed the element's length " << element_length(chain.element(element)));
}
}  // namespace detail

/// Throws invalid_argument naming `field` if the sensor does not fit the chain.
template <class Scalar>
void validate(const BasicSensor<Scalar>& s, const BasicChain<Scalar>& chain, const std::string& field) {
  if (is_joint_sensor(s.kind)) {
    chain.joint(s.element, field + "/element");
    FLEXARM_CHECK(s.position == Scalar(0), field + "/position", "a joint sensor has no position");
  } else {
    detail::check_point(chain, s.element, s.position, field);
  }
}

template <class Scalar>
void validate(const BasicActuator<Scalar>& a, const BasicChain<Scalar>& chain, const std::string& field) {
  if (a.kind == ActuatorKind::joint_torque) {
    FLEXARM_CHECK(chain.joint(a.element, field + "/element").actuated, field + "/element",
                  "joint " << a.element << " is not actuated");
  } else {
    detail::check_point(chain, a.element, a.position, field);
  }
}

}  // namespace flexarm
