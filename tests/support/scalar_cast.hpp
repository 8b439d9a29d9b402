// SPDX-License-Identifier: MIT
/// \file
/// \brief A chain and a plant converted to another scalar, for tests that run one problem in
/// double and in long double.
#pragma once

#include <type_traits>
#include <variant>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/plant/plant.hpp"

namespace flexarm::testing {

/// Every element of the chain with each parameter converted to To (static_cast, exact from
/// double to long double).
template <class To, class From>
BasicChain<To> chain_cast(const BasicChain<From>& chain) {
  std::vector<BasicElement<To>> elements;
  for (const auto& e : chain.elements()) {
    elements.push_back(std::visit(
        [](const auto& x) -> BasicElement<To> {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, BasicBeam<From>>) {
            BasicBeam<To> b{To(x.length), To(x.EI), To(x.mu)};
            b.damping_time = To(x.damping_time);
            return b;
          } else if constexpr (std::is_same_v<T, BasicRotaryJoint<From>>) {
            return BasicRotaryJoint<To>{To(x.stiffness), To(x.damping), To(x.position_gain), To(x.velocity_gain), x.actuated};
          } else if constexpr (std::is_same_v<T, BasicPointMass<From>>) {
            return BasicPointMass<To>{To(x.mass), To(x.inertia)};
          } else if constexpr (std::is_same_v<T, BasicTranslationalSpring<From>>) {
            return BasicTranslationalSpring<To>{To(x.stiffness), To(x.damping)};
          } else if constexpr (std::is_same_v<T, BasicRigidLink<From>>) {
            return BasicRigidLink<To>{To(x.length)};
          } else {
            static_assert(std::is_same_v<T, BasicRigidBody<From>>, "an element type chain_cast does not know");
            return BasicRigidBody<To>{To(x.mass), To(x.inertia), To(x.length), To(x.center_offset)};
          }
        },
        e));
  }
  return BasicChain<To>(elements, chain.left(), chain.right());
}

/// The plant with its chain, sensors and actuators converted to To.
template <class To, class From>
BasicPlant<To> plant_cast(const BasicPlant<From>& plant) {
  std::vector<BasicSensor<To>> sensors;
  for (const auto& x : plant.sensors()) sensors.push_back({x.kind, x.element, To(x.position), x.name});
  std::vector<BasicActuator<To>> actuators;
  for (const auto& a : plant.actuators()) actuators.push_back({a.kind, a.element, To(a.position), a.name});
  return BasicPlant<To>(chain_cast<To>(plant.chain()), sensors, actuators);
}

}  // namespace flexarm::testing
