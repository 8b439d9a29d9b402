// SPDX-License-Identifier: MIT
/// \file
/// \brief The JSON report of an analysis (analysis/analysis.hpp: eigenvalues, certificate,
/// mode shapes). Includes nlohmann/json_fwd.hpp only; the report layout is documented in
/// docs/spec_schema.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexarm/analysis/analysis.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

/// Natural frequency |s| and damping ratio -Re(s)/|s| (nothing at s = 0, a rigid-body mode:
/// written as null).
double natural_frequency(const complex& s);
std::optional<double> damping_ratio(const complex& s);

/// The report as pretty JSON text (indent 2; doubles as the shortest decimal that reads back
/// to the same double, i.e. at most 17 significant digits; non-finite values as null).
std::string analysis_report_json(const AnalysisResult& result, int indent = 2);

/// ADL serializers for composing reports (include <nlohmann/json.hpp> to use them):
///   eigenvalue list + "certificate" of a RootSet, one mode shape, the whole analysis.
/// ordered_json keeps the documented key order.
void to_json(nlohmann::json& j, const RootSet<double>& roots);
void to_json(nlohmann::ordered_json& j, const RootSet<double>& roots);
void to_json(nlohmann::json& j, const ModeShape<double>& mode);
void to_json(nlohmann::ordered_json& j, const ModeShape<double>& mode);
void to_json(nlohmann::json& j, const AnalysisResult& result);
void to_json(nlohmann::ordered_json& j, const AnalysisResult& result);

/// One eigenvalue as {"re", "im", "natural_frequency", "damping_ratio", "residual"}.
void eigenvalue_to_json(nlohmann::ordered_json& j, const complex& s, double residual);
/// A complex number as [re, im].
void complex_to_json(nlohmann::ordered_json& j, const complex& z);

}  // namespace flexarm
