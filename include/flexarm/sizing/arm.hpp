// SPDX-License-Identifier: MIT
/// \file
/// \brief The example arm of Fig. 2-1: links, belt drive, payload; inertias and the clamped chain.
#pragma once

#include <string>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/sizing/material.hpp"
#include "flexarm/sizing/section.hpp"

namespace flexarm {

/// The inertias the two actuators of Fig. 2-1 see (kg m^2), arm straight (the largest reach).
/// Both actuators sit at the base: the shoulder actuator turns link 1 and everything on it; the
/// elbow actuator turns the elbow pulley through the belt. Link 1 itself is rigid and its
/// (R-independent) inertia is left out, as are the pulleys.
template <class Scalar>
struct BasicActuatorInertia {
  /// Elbow actuator: link 2 + payload about the elbow, plus the belt moving at R theta_dot
  /// (m_belt R^2, pulleys 1:1).
  Scalar elbow = 0;
  /// Shoulder actuator: link 2 (7 mu L^3 / 3) and payload (4 m L^2) about the base, plus the
  /// belt spans carried along link 1 (m_belt L^2 / 3).
  Scalar shoulder = 0;
  /// elbow + shoulder: what the material split minimises (sec. 2.1, design rule 2). Link 2's
  /// mass counts in both, the belt's mostly in the shoulder's: the paper's "greater penalty" on
  /// outboard inertia.
  Scalar total() const { return elbow + shoulder; }
};

/// The arm of Fig. 2-1 without its sizes: two links of length L (link 1 rigid, link 2 a hollow
/// tube of outer radius R, design rule 1), a belt drive from a clamped base pulley to an elbow
/// pulley of radius R (design rule 3), and a point payload at the tip. SI units.
///
/// The drive is `drive_spans` straight members of cross-section `area` each and length
/// L (the pulley centre distance), loaded in tension and compression: a pre-tensioned belt has
/// two spans that both stay taut, so an elbow rotation theta stretches one by R theta and
/// shortens the other by R theta, and the joint stiffness is
///   k = drive_spans E_drive area R^2 / L.
/// (A single push-pull rod is drive_spans = 1.)
template <class Scalar>
struct BasicArm {
  Scalar length = 0;            ///< L of each link (m)
  Scalar payload_mass = 0;      ///< end effector + payload at the tip (kg)
  Scalar payload_inertia = 0;   ///< its rotary inertia about the tip (kg m^2); 0 for a point mass
  Scalar inner_ratio = Scalar(0.9);  ///< r / R of link 2 (design rule 1)
  BasicMaterial<Scalar> link_material;
  BasicMaterial<Scalar> drive_material;
  int drive_spans = 2;

  void validate(const std::string& field) const {
    check_positive(length, field + "/length");
    check_nonnegative(payload_mass, field + "/payload_mass");
    check_nonnegative(payload_inertia, field + "/payload_inertia");
    check_nonnegative(inner_ratio, field + "/inner_ratio");
    FLEXARM_CHECK(inner_ratio < Scalar(1), field + "/inner_ratio", "must be below 1 (a tube needs a wall)");
    link_material.validate(field + "/link_material");
    drive_material.validate(field + "/drive_material");
    FLEXARM_CHECK(drive_spans >= 1, field + "/drive_spans", "must be at least 1");
  }

  BasicHollowSection<Scalar> section(Scalar R) const { return {R, inner_ratio}; }

  /// mu = rho A of link 2 (kg / m).
  Scalar mass_per_length(Scalar R) const { return section(R).mass_per_length(link_material.density); }
  Scalar link_mass(Scalar R) const { return mass_per_length(R) * length; }

  /// Link 2 as an exact Bernoulli-Euler beam: EI = E pi (R^4 - r^4) / 4, mu = rho A.
  BasicBeam<Scalar> link_beam(Scalar R) const {
    return {length, link_material.youngs_modulus * section(R).second_moment(), mass_per_length(R)};
  }

  /// k = drive_spans E area R^2 / L (torque per radian) for a drive of `area` per member.
  Scalar drive_stiffness(Scalar area, Scalar R) const {
    return Scalar(drive_spans) * drive_material.youngs_modulus * area * R * R / length;
  }
  /// The area per member that gives joint stiffness k.
  Scalar drive_area_for_stiffness(Scalar k, Scalar R) const {
    return k * length / (Scalar(drive_spans) * drive_material.youngs_modulus * R * R);
  }
  /// The area per member that carries torque M at the allowable stress: the tight span carries
  /// M / R (two spans: pre-tension M / (2R) keeps the slack span from going slack).
  Scalar drive_area_for_torque(Scalar torque, Scalar R) const {
    return torque / (R * drive_material.allowable_stress);
  }
  Scalar drive_mass(Scalar area) const { return Scalar(drive_spans) * drive_material.density * area * length; }

  /// Rotary inertia the belt adds at the elbow with the base pulley clamped: each span's
  /// velocity grows linearly from 0 at the base to R theta_dot, so it counts a third of its mass
  /// (the spring-mass correction): m_belt R^2 / 3. Equal to k rho L^2 / (3 E) of the drive.
  Scalar drive_clamped_inertia(Scalar area, Scalar R) const { return drive_mass(area) * R * R / Scalar(3); }

  /// J of sec. 2.3: link 2 and payload about the elbow joint, mu L^3 / 3 + m L^2 + J_payload.
  Scalar joint_inertia(Scalar R) const {
    return mass_per_length(R) * length * length * length / Scalar(3) + payload_mass * length * length +
           payload_inertia;
  }

  /// The inertias both actuators move for link radius R and drive area (per member) `area`.
  BasicActuatorInertia<Scalar> actuator_inertia(Scalar R, Scalar area) const {
    const Scalar L = length;
    const Scalar mu = mass_per_length(R);
    const Scalar mb = drive_mass(area);
    BasicActuatorInertia<Scalar> j;
    j.elbow = joint_inertia(R) + mb * R * R;
    j.shoulder = Scalar(7) * mu * L * L * L / Scalar(3) + Scalar(4) * payload_mass * L * L + payload_inertia +
                 mb * L * L / Scalar(3);
    return j;
  }

  /// The clamped-actuator chain (sec. 2.2.2) for a given joint stiffness and rotary inertia at
  /// the elbow: clamped base (both actuators clamped make rigid link 1 motionless, so its far
  /// end is a clamped root), rotary spring k, the drive inertia, link 2, the payload; free tip.
  BasicChain<Scalar> clamped_chain_with_stiffness(Scalar R, Scalar k, Scalar elbow_inertia = 0) const {
    std::vector<BasicElement<Scalar>> e;
    BasicRotaryJoint<Scalar> joint;
    joint.stiffness = k;
    e.push_back(joint);
    if (elbow_inertia > Scalar(0)) e.push_back(BasicPointMass<Scalar>{Scalar(0), elbow_inertia});
    e.push_back(link_beam(R));
    if (payload_mass > Scalar(0) || payload_inertia > Scalar(0))
      e.push_back(BasicPointMass<Scalar>{payload_mass, payload_inertia});
    return BasicChain<Scalar>(e, Boundary::clamped, Boundary::free, "/arm/clamped_chain");
  }

  /// The clamped-actuator chain for a drive of `area` per member: k and the belt's inertia.
  BasicChain<Scalar> clamped_chain(Scalar R, Scalar area) const {
    return clamped_chain_with_stiffness(R, drive_stiffness(area, R), drive_clamped_inertia(area, R));
  }

  /// The limit of an infinitely stiff drive: link 2 clamped at the elbow (cantilever + payload).
  BasicChain<Scalar> rigid_drive_chain(Scalar R) const {
    std::vector<BasicElement<Scalar>> e;
    e.push_back(link_beam(R));
    if (payload_mass > Scalar(0) || payload_inertia > Scalar(0))
      e.push_back(BasicPointMass<Scalar>{payload_mass, payload_inertia});
    return BasicChain<Scalar>(e, Boundary::clamped, Boundary::free, "/arm/rigid_drive_chain");
  }
};

using ActuatorInertia = BasicActuatorInertia<double>;
using Arm = BasicArm<double>;

}  // namespace flexarm
