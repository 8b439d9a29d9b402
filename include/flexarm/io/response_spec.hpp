// SPDX-License-Identifier: MIT
/// \file
/// \brief The "response" object of a spec: the frequency grid and the loop of
/// `flexarm_design response` (the exact G(j omega) beside the modal model's), documented in
/// docs/spec_schema.md. Includes nlohmann/json_fwd.hpp only.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flexarm/io/spec.hpp"
#include "flexarm/modal/fit_options.hpp"

namespace flexarm {

/// Limits of the "response" and "simulate" objects (sizes that keep a run bounded).
struct ResponseSpecLimits {
  static constexpr int max_frequencies = 100000;
  static constexpr int max_times = 1000000;
  static constexpr int max_poles = SpecLimits::max_eigenvalues;
  static constexpr int max_remainder_order = 8;  ///< BasicInputSignal::kMaxInputOrder
};

/// Which plant a response is of: the spec's (its joint gains as written) or the closed loop of
/// the spec's design (the design is run first; DesignResult::closed_loop_plant).
enum class ResponseLoop { spec, designed };
/// "spec" or "designed".
const char* to_string(ResponseLoop loop);

/// A frequency grid (rad/time): `points` values from `start` to `stop`, log or linearly spaced,
/// or an explicit list.
struct FrequencyGrid {
  enum class Spacing { log, linear };
  double start = 0, stop = 0;
  int points = 200;
  Spacing spacing = Spacing::log;
  std::vector<double> list;  ///< when not empty, the grid itself (start, stop, points unused)

  /// The frequencies, in order: start * (stop / start)^(k / (points - 1)) (log) or
  /// start + (stop - start) k / (points - 1) (linear), the ends exact; or `list`.
  std::vector<double> values() const;
};

/// The spec's "response" object, defaults filled in.
struct ResponseSpec {
  std::optional<FrequencyGrid> frequencies;  ///< absent: the command line must give the grid
  /// States of the modal model beside the exact G: the object's `model_order`, else the design
  /// section's, else 2.
  int model_order = 2;
  /// Sample points of the modal model's fit of B: the design section's `fit`, else the defaults.
  FitOptions fit{};
  ResponseLoop loop = ResponseLoop::spec;
};

/// A spec with its "response" object (absent: the defaults above).
struct ResponseStudy {
  ArmSpec spec;
  ResponseSpec response;
};

/// Parses a spec and its optional "response" object from JSON text. Bad fields are refused with
/// their JSON pointer ("/response/frequencies/points: must be at least 2").
ResponseStudy parse_response_study(const std::string& text, const std::string& origin = "spec");

/// Reads a spec file ("-": standard input) and parses it as parse_response_study does.
ResponseStudy load_response_study(const std::string& path);

/// Checks a grid built outside a spec (the command line's options) as the spec's would be:
/// finite, start > 0 for log spacing, stop > start, 2 <= points <= max; `field` prefixes messages.
void validate(const FrequencyGrid& grid, const std::string& field);

}  // namespace flexarm
