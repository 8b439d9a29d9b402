// SPDX-License-Identifier: MIT
/// \file
/// \brief Element: the closed set of element types a chain is made of.
#pragma once

#include <string>
#include <variant>

#include "flexarm/elements/beam.hpp"
#include "flexarm/elements/ground_spring.hpp"
#include "flexarm/elements/point_mass.hpp"
#include "flexarm/elements/rigid_link.hpp"
#include "flexarm/elements/rotary_joint.hpp"

namespace flexarm {

template <class Scalar>
using BasicElement = std::variant<BasicBeam<Scalar>, BasicRotaryJoint<Scalar>, BasicPointMass<Scalar>,
                                  BasicTranslationalSpring<Scalar>, BasicRigidLink<Scalar>,
                                  BasicRigidBody<Scalar>>;
using Element = BasicElement<double>;

/// The element's name as used in specs.
template <class Scalar>
const char* element_type_name(const BasicElement<Scalar>& e) {
  static constexpr const char* names[] = {"beam", "joint", "mass", "spring", "link", "rigid_body"};
  return names[e.index()];
}

/// Length along the arm covered by the element (0 for lumped elements).
template <class Scalar>
Scalar element_length(const BasicElement<Scalar>& e) {
  if (auto b = std::get_if<BasicBeam<Scalar>>(&e)) return b->length;
  if (auto l = std::get_if<BasicRigidLink<Scalar>>(&e)) return l->length;
  if (auto r = std::get_if<BasicRigidBody<Scalar>>(&e)) return r->length;
  return Scalar(0);
}

template <class Scalar>
TransferMatrix<Scalar> transfer_matrix(const BasicElement<Scalar>& e, const Complex<Scalar>& s) {
  return std::visit([&](const auto& x) { return x.transfer_matrix(s); }, e);
}

template <class Scalar>
Scalar apply_compound(const BasicElement<Scalar>& e, const Complex<Scalar>& s, CompoundVector<Scalar>& y) {
  return std::visit([&](const auto& x) { return x.apply_compound(s, y); }, e);
}

template <class Scalar>
void validate(const BasicElement<Scalar>& e, const std::string& field) {
  std::visit([&](const auto& x) { x.validate(field); }, e);
}

}  // namespace flexarm
