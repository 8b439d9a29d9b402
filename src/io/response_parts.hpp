// SPDX-License-Identifier: MIT
/// \file
/// \brief The parsers of the "response" and "simulate" objects (response_json.cpp), shared with
/// the spec parser (spec_json.cpp), which validates both objects with the rest of a spec, and
/// the sensor parser they share (private to src/io).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "flexarm/io/response_spec.hpp"
#include "flexarm/io/simulate_spec.hpp"
#include "flexarm/io/spec.hpp"

namespace flexarm::io_detail {

/// A sensor object as in the spec's "sensors" (spec_json.cpp), not yet checked against a chain.
Sensor parse_sensor_object(const nlohmann::json& j, const std::string& pointer);

/// The "response" object at `pointer` of a spec whose other parts are `spec`.
ResponseSpec parse_response(const nlohmann::json& j, const std::string& pointer, const ArmSpec& spec);

/// The "simulate" object at `pointer`: the actuator and the outputs checked against the plant.
SimulateSpec parse_simulate(const nlohmann::json& j, const std::string& pointer, const ArmSpec& spec);

}  // namespace flexarm::io_detail
