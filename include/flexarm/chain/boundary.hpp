// SPDX-License-Identifier: MIT
/// \file
/// \brief Boundary conditions at the ends of a chain.
#pragma once

#include <array>
#include <string>

#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// Each condition sets two of the four states [-w, psi, M, V] to zero at its end.
enum class Boundary {
  clamped,  ///< w = 0, psi = 0
  pinned,   ///< w = 0, M = 0
  free,     ///< M = 0, V = 0
  sliding   ///< psi = 0, V = 0 (guided)
};

/// The two state components that vanish at an end with this condition (ascending).
inline std::array<int, 2> constrained_states(Boundary b) {
  switch (b) {
    case Boundary::clamped: return {kMinusW, kPsi};
    case Boundary::pinned: return {kMinusW, kMoment};
    case Boundary::free: return {kMoment, kShear};
    case Boundary::sliding: return {kPsi, kShear};
  }
  return {0, 1};
}

/// The two components left unknown (ascending).
inline std::array<int, 2> unknown_states(Boundary b) {
  switch (b) {
    case Boundary::clamped: return {kMoment, kShear};
    case Boundary::pinned: return {kPsi, kShear};
    case Boundary::free: return {kMinusW, kPsi};
    case Boundary::sliding: return {kMinusW, kMoment};
  }
  return {2, 3};
}

inline const char* to_string(Boundary b) {
  switch (b) {
    case Boundary::clamped: return "clamped";
    case Boundary::pinned: return "pinned";
    case Boundary::free: return "free";
    case Boundary::sliding: return "sliding";
  }
  return "unknown";
}

/// Parses "clamped", "pinned", "free", "sliding" (also "guided"); throws naming `field`.
inline Boundary boundary_from_string(const std::string& name, const std::string& field) {
  if (name == "clamped") return Boundary::clamped;
  if (name == "pinned") return Boundary::pinned;
  if (name == "free") return Boundary::free;
  if (name == "sliding" || name == "guided") return Boundary::sliding;
  throw invalid_argument(field + ": unknown boundary condition \"" + name +
                         "\" (expected clamped, pinned, free or sliding)");
}

}  // namespace flexarm
