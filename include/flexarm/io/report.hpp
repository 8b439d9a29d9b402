// SPDX-License-Identifier: MIT
/// \file
/// \brief The analysis of a spec (eigenvalues, certificate, mode shapes) and its JSON report.
/// Includes nlohmann/json_fwd.hpp only; the report layout is documented in docs/spec_schema.md.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexarm/io/spec.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

/// What `flexarm_design analyze` computes for a spec.
struct AnalysisResult {
  std::string name;          ///< the spec's name
  int requested = 0;         ///< eigenvalues asked for (the search may return a few more)
  /// The eigenvalues by |s|; of a conjugate pair the member with Im s > 0 comes first (the
  /// paper's tables list that one). The certificate fields are those of find_eigenvalues.
  RootSet<double> roots;
  /// Mode shapes of the first modes: eigenvalues with Im s >= 0, in the order of `roots`.
  std::vector<ModeShape<double>> modes;
  std::vector<std::size_t> mode_eigenvalue;  ///< index into roots.roots of each mode
};

/// Finds `options.eigenvalues` eigenvalues of the spec's chain (more when `options.mode_shapes`
/// needs them) and the first `options.mode_shapes` mode shapes.
AnalysisResult analyze(const ArmSpec& spec, const AnalysisOptions& options);
/// analyze() with the spec's own "analysis" options.
AnalysisResult analyze(const ArmSpec& spec);

/// Natural frequency |s| and damping ratio -Re(s)/|s| (NaN at s = 0, written as null).
double natural_frequency(const complex& s);
double damping_ratio(const complex& s);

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
