// SPDX-License-Identifier: MIT
/// \file
/// \brief A JSON spec of an arm: chain, boundary conditions, sensors, actuators, options.
/// The schema is documented in docs/spec_schema.md. Only the compiled flexarm::io library
/// parses JSON; this header does not include the JSON parser.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/design/design_spec.hpp"
#include "flexarm/response/ports.hpp"

namespace flexarm {

/// What `flexarm_design analyze` reports.
struct AnalysisOptions {
  int eigenvalues = 10;          ///< the first N eigenvalues by magnitude
  int mode_shapes = 0;           ///< mode shapes of the first this many eigenvalues (0: none)
  int points_per_element = 21;   ///< samples along each beam for mode shapes
};

struct ArmSpec {
  std::string name;
  Chain chain;
  std::vector<Sensor> sensors;
  std::vector<Actuator> actuators;
  AnalysisOptions analysis;
  std::optional<DesignSpec> design;
};

/// Parses a spec from JSON text. Throws flexarm::invalid_argument with a JSON pointer to the
/// offending field ("/chain/2/EI: must be positive"), or "<origin>: ..." for text that is not
/// JSON. `origin` names the source in messages (a file name).
ArmSpec parse_spec(const std::string& text, const std::string& origin = "spec");

/// Reads and parses a spec file; unreadable paths, directories and oversized files are
/// rejected with invalid_argument naming the path.
ArmSpec load_spec(const std::string& path);

}  // namespace flexarm
