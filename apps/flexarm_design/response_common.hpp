// SPDX-License-Identifier: MIT
/// \file
/// \brief What `response` and `simulate` share: the plant of the chosen loop (the spec's, or the
/// closed loop of its design), port labels, and numbers in CSV.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "flexarm/design/design_loop.hpp"
#include "flexarm/io/response_spec.hpp"

namespace flexarm::cli {

/// The plant whose response is wanted and, for the designed loop, the design run that closed it.
struct LoopPlant {
  Plant plant;
  std::optional<DesignResult<double>> design;
};

/// "spec" or "designed" from --loop (fallback: the spec's choice).
ResponseLoop loop_option(const Arguments& a, ResponseLoop fallback);

/// The spec's plant, or (designed) the closed loop of the spec's design, run here; the design's
/// outcome is noted on stderr. Throws naming "/design" when the spec has none.
LoopPlant loop_plant(const ArmSpec& spec, ResponseLoop loop, const Arguments& a);

/// The JSON object of the design that closed the loop: status, specification_met, message, gains.
nlohmann::ordered_json design_summary(const DesignResult<double>& design);

/// A sensor's or actuator's label: its name, or "<kind> at element <e>" (and the position of a
/// point sensor or force when it is not 0), as in the design report.
std::string sensor_label(const Sensor& s);
std::string actuator_label(const Actuator& a);

/// A double in CSV: the shortest decimal that reads back exactly ("%.17g" trimmed), empty for a
/// value that is not finite (JSON writes null there).
std::string csv_number(double x);

}  // namespace flexarm::cli
