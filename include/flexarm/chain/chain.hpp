// SPDX-License-Identifier: MIT
/// \file
/// \brief Chain: an immutable serial description of elements between two boundary conditions.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "flexarm/chain/boundary.hpp"
#include "flexarm/elements/element.hpp"
#include "flexarm/errors.hpp"

namespace flexarm {

/// Elements in order from the left (inboard) end to the right (outboard) end, and the two
/// boundary conditions. Validated on construction; immutable afterwards (variations such as
/// new joint gains are new chains: see with_joint_gains).
template <class Scalar>
class BasicChain {
 public:
  using element_type = BasicElement<Scalar>;

  BasicChain(std::vector<element_type> elements, Boundary left, Boundary right,
             const std::string& field = "/chain")
      : elements_(std::move(elements)), left_(left), right_(right) {
    FLEXARM_CHECK(!elements_.empty(), field, "a chain needs at least one element");
    for (std::size_t i = 0; i < elements_.size(); ++i)
      validate(elements_[i], field + "/" + std::to_string(i));
  }

  const std::vector<element_type>& elements() const { return elements_; }
  const element_type& element(std::size_t i) const { return elements_.at(i); }
  std::size_t size() const { return elements_.size(); }
  Boundary left() const { return left_; }
  Boundary right() const { return right_; }

  /// Total length along the arm (beams, links and rigid bodies).
  Scalar length() const {
    Scalar l = 0;
    for (const auto& e : elements_) l += element_length(e);
    return l;
  }

  /// Index of the element that is the rotary joint; throws if `index` is not a joint.
  const BasicRotaryJoint<Scalar>& joint(std::size_t index, const std::string& field = "joint") const {
    FLEXARM_CHECK(index < elements_.size(), field, "element " << index << " does not exist");
    const auto* j = std::get_if<BasicRotaryJoint<Scalar>>(&elements_[index]);
    FLEXARM_CHECK(j != nullptr, field, "element " << index << " is not a joint");
    return *j;
  }

  /// A copy with the feedback gains of joint `index` replaced.
  BasicChain with_joint_gains(std::size_t index, Scalar kp, Scalar kv) const {
    BasicChain c = *this;
    auto j = joint(index);
    j.position_gain = kp;
    j.velocity_gain = kv;
    c.elements_[index] = j;
    return c;
  }

  /// A copy with every rotary joint locked (removed): the clamped-actuator configuration.
  BasicChain with_joints_locked() const {
    std::vector<element_type> kept;
    for (const auto& e : elements_)
      if (!std::holds_alternative<BasicRotaryJoint<Scalar>>(e)) kept.push_back(e);
    FLEXARM_CHECK(!kept.empty(), "chain", "locking the joints leaves no element");
    return BasicChain(kept, left_, right_);
  }

 private:
  std::vector<element_type> elements_;
  Boundary left_, right_;
};

using Chain = BasicChain<double>;

}  // namespace flexarm
