// SPDX-License-Identifier: MIT
/// \file
/// \brief A JSON spec of an arm: chain, boundary conditions, sensors, actuators, options.
/// The schema is documented in docs/spec_schema.md. Only the compiled flexarm::io library
/// parses JSON; this header includes nlohmann/json_fwd.hpp only, never the parser.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexarm/analysis/analysis.hpp"
#include "flexarm/chain/chain.hpp"
#include "flexarm/design/design_spec.hpp"
#include "flexarm/plant/plant.hpp"

namespace flexarm {

/// Limits of the spec schema (sizes that keep a run bounded; see docs/spec_schema.md).
struct SpecLimits {
  static constexpr std::size_t max_file_bytes = std::size_t(16) << 20;  ///< 16 MiB
  static constexpr int max_nesting = 64;             ///< JSON nesting depth
  static constexpr int max_eigenvalues = 2000;
  static constexpr int max_mode_shapes = 1000;
  static constexpr int min_points_per_element = AnalysisOptions::min_points_per_element;
  static constexpr int max_points_per_element = 100000;
  static constexpr int max_model_order = 40;
  static constexpr int max_iterations = 10000;
  static constexpr int max_check_modes = 1000;
  static constexpr int max_fit_points = 1000;
};

/// A parsed, validated spec. Immutable description: the plant (chain, sensors, actuators) was
/// validated when it was built, the design section against it.
struct ArmSpec {
  std::string name;         ///< "name", or the file's stem when absent
  std::string description;  ///< free text ("description"), may be empty
  Plant plant;
  AnalysisOptions analysis;
  std::optional<DesignSpec> design;
};

/// Parses a spec from JSON text. Throws flexarm::invalid_argument with a JSON pointer to the
/// offending field ("/chain/2/EI: must be positive"), or "<origin>: ..." for text that is not
/// JSON or whose top level is not an object. `origin` names the source in messages (a file name).
ArmSpec parse_spec(const std::string& text, const std::string& origin = "spec");

/// Reads and parses a spec file ("-" reads standard input); unreadable paths, directories and
/// files over SpecLimits::max_file_bytes are rejected with invalid_argument naming the path.
/// Errors inside the document start with the JSON pointer, as for parse_spec.
ArmSpec load_spec(const std::string& path);

/// The spec as JSON text in the schema of docs/spec_schema.md, every field written out
/// (defaults included): parse_spec(spec_to_json(s)) reproduces s.
std::string spec_to_json(const ArmSpec& spec, int indent = 2);

/// ADL serializers: `nlohmann::json j = spec;` (include <nlohmann/json.hpp> to use them);
/// ordered_json keeps the schema's key order.
void to_json(nlohmann::json& j, const ArmSpec& spec);
void to_json(nlohmann::ordered_json& j, const ArmSpec& spec);

}  // namespace flexarm
