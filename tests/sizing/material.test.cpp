// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "flexarm/sizing/material.hpp"

using namespace flexarm;

TEST_CASE("built-in materials are valid and found by name", "[sizing][material]") {
  for (const auto& name : materials::builtin_names()) {
    const Material m = material_by_name(name, "/material");
    CHECK(m.name == name);
    CHECK_NOTHROW(m.validate("/material"));
  }
  CHECK(material_by_name("aluminum", "/m").name == "aluminium");
  const Material steel = materials::steel();
  CHECK(steel.youngs_modulus == 200e9);
  CHECK(steel.density == 7850);
  CHECK(steel.allowable_stress == 200e6);
  // steel and aluminium have nearly the same specific stiffness E / rho (2.5e7 m^2/s^2)
  CHECK(materials::aluminium().specific_stiffness() == Approx(steel.specific_stiffness()).epsilon(0.05));
}

TEST_CASE("unknown and non-physical materials are rejected with their field", "[sizing][material]") {
  CHECK_THROWS_WITH(material_by_name("unobtainium", "/arm/material"),
                    Catch::StartsWith("/arm/material: unknown material \"unobtainium\""));
  Material m = materials::steel();
  m.density = -1;
  CHECK_THROWS_WITH(m.validate("/m"), "/m/density: must be positive");
  m = materials::steel();
  m.allowable_stress = 3e11;
  CHECK_THROWS_WITH(m.validate("/m"), Catch::StartsWith("/m/allowable_stress: must be below youngs_modulus"));
}
