// SPDX-License-Identifier: MIT
/// \file
/// \brief Structural materials for the sizing study: E, density, allowable stress; built-ins.
#pragma once

#include <string>
#include <vector>

#include "flexarm/errors.hpp"

namespace flexarm {

/// An isotropic, linearly elastic material. SI units throughout.
template <class Scalar>
struct BasicMaterial {
  std::string name;
  Scalar youngs_modulus = 0;    ///< E (Pa)
  Scalar density = 0;           ///< rho (kg / m^3)
  /// Largest bending (or belt) stress allowed under the bang-bang load (Pa): the strength
  /// constraint of sec. 2.2.1. The built-ins use yield / 2 (see docs/sizing.md).
  Scalar allowable_stress = 0;

  void validate(const std::string& field) const {
    check_positive(youngs_modulus, field + "/youngs_modulus");
    check_positive(density, field + "/density");
    check_positive(allowable_stress, field + "/allowable_stress");
    FLEXARM_CHECK(allowable_stress < youngs_modulus, field + "/allowable_stress",
                  "must be below youngs_modulus (a strain above 1 is not an elastic design)");
  }

  /// E / rho (m^2 / s^2): the squared bar wave speed; a beam's frequency at fixed geometry
  /// scales with its square root.
  Scalar specific_stiffness() const { return youngs_modulus / density; }
};

using Material = BasicMaterial<double>;

/// Built-in materials. Allowable stresses are yield / 2: the bang-bang move loads the link
/// root fully reversed once per move, and half the yield is about the endurance limit of
/// these alloys (docs/sizing.md gives the sources and the sensitivity).
namespace materials {

/// Medium-carbon steel tube (AISI 1040-class): E 200 GPa, 7850 kg/m^3, yield 400 MPa.
template <class Scalar = double>
BasicMaterial<Scalar> steel() { return {"steel", Scalar(200e9), Scalar(7850), Scalar(200e6)}; }

/// Aluminium 6061-T6: E 69 GPa, 2700 kg/m^3, yield 276 MPa.
template <class Scalar = double>
BasicMaterial<Scalar> aluminium() { return {"aluminium", Scalar(69e9), Scalar(2700), Scalar(138e6)}; }

/// Titanium Ti-6Al-4V (annealed): E 114 GPa, 4430 kg/m^3, yield 880 MPa.
template <class Scalar = double>
BasicMaterial<Scalar> titanium() { return {"titanium", Scalar(114e9), Scalar(4430), Scalar(440e6)}; }

/// Magnesium AZ31B: E 45 GPa, 1770 kg/m^3, yield 200 MPa.
template <class Scalar = double>
BasicMaterial<Scalar> magnesium() { return {"magnesium", Scalar(45e9), Scalar(1770), Scalar(100e6)}; }

inline std::vector<std::string> builtin_names() { return {"steel", "aluminium", "titanium", "magnesium"}; }

}  // namespace materials

/// A built-in material by name ("aluminum" is accepted for "aluminium"); throws naming `field`.
template <class Scalar = double>
BasicMaterial<Scalar> material_by_name(const std::string& name, const std::string& field) {
  if (name == "steel") return materials::steel<Scalar>();
  if (name == "aluminium" || name == "aluminum") return materials::aluminium<Scalar>();
  if (name == "titanium") return materials::titanium<Scalar>();
  if (name == "magnesium") return materials::magnesium<Scalar>();
  std::string known;
  for (const auto& n : materials::builtin_names()) known += (known.empty() ? "" : ", ") + n;
  throw invalid_argument(field + ": unknown material \"" + name + "\" (built-ins: " + known + ")");
}

}  // namespace flexarm
