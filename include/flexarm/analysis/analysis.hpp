// SPDX-License-Identifier: MIT
/// \file
/// \brief The analysis of a chain: its first eigenvalues (certified) and mode shapes, as
/// `flexarm_design analyze` reports them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "flexarm/errors.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

/// What an analysis computes (the "analysis" section of a spec).
struct AnalysisOptions {
  static constexpr int min_points_per_element = 2;  ///< a mode shape needs both ends of a beam
  int eigenvalues = 10;          ///< the first N eigenvalues by magnitude
  /// mode shapes of the first this many modes (0: none); a mode is an eigenvalue with
  /// Im s >= 0, the conjugate member of a pair having the conjugate shape
  int mode_shapes = 0;
  int points_per_element = 21;   ///< samples along each beam for mode shapes
};

/// What analyze computes for a chain.
template <class Scalar>
struct BasicAnalysisResult {
  std::string name;          ///< a label carried into the report (the spec's name)
  int requested = 0;         ///< eigenvalues asked for (the search may return a few more)
  /// The eigenvalues by |s|; of a conjugate pair the member with Im s > 0 comes first (the
  /// paper's tables list that one). The certificate fields are those of find_eigenvalues.
  RootSet<Scalar> roots;
  /// Mode shapes of the first modes: eigenvalues with Im s >= 0, in the order of `roots`.
  std::vector<ModeShape<Scalar>> modes;
  std::vector<std::size_t> mode_eigenvalue;  ///< index into roots.roots of each mode
};

using AnalysisResult = BasicAnalysisResult<double>;

/// \brief Finds `options.eigenvalues` eigenvalues of the chain (more when `options.mode_shapes`
/// needs them) and the first `options.mode_shapes` mode shapes.
/// \param chain the arm
/// \param options how many eigenvalues and mode shapes, and the samples per beam
/// \param name a label for the report (the spec's name)
/// \return the certified eigenvalues (upper member of each pair first) and the mode shapes;
///   an uncertified search is reported in roots.status, not thrown
/// \throws invalid_argument naming the option that is out of range
template <class Scalar>
BasicAnalysisResult<Scalar> analyze(const BasicChain<Scalar>& chain, const AnalysisOptions& options, std::string name = {}) {
  FLEXARM_CHECK(options.eigenvalues >= 1, "eigenvalues", "must be at least 1");
  FLEXARM_CHECK(options.mode_shapes >= 0, "mode_shapes", "must not be negative");
  FLEXARM_CHECK(options.points_per_element >= AnalysisOptions::min_points_per_element, "points_per_element",
                "must be at least " << AnalysisOptions::min_points_per_element);
  BasicAnalysisResult<Scalar> out;
  out.name = std::move(name);
  out.requested = options.eigenvalues;
  RootSearchOptions<Scalar> search;
  // every mode could be a conjugate pair: 2 eigenvalues per requested mode shape
  search.count = std::max(options.eigenvalues, 2 * options.mode_shapes);
  out.roots = find_eigenvalues(chain, search);
  upper_member_first<Scalar>(out.roots.roots, [](const Root<Scalar>& r) { return r.value; });
  const auto& roots = out.roots.roots;
  for (std::size_t i = 0, run = 1; i < roots.size() && static_cast<int>(out.modes.size()) < options.mode_shapes; i += run) {
    const Complex<Scalar> s = roots[i].value;
    for (run = 1; i + run < roots.size() && roots[i + run].value == s;) ++run;
    if (s.imag() < 0) continue;  // the conjugate of the previous mode
    if (run == 1) {
      out.modes.push_back(mode_shape(chain, s, options.points_per_element));
      out.mode_eigenvalue.push_back(i);
      continue;
    }
    // a repeated root (s = 0 of rigid-body motions): its independent shapes, once each
    const auto shapes = mode_shapes(chain, s, options.points_per_element);
    for (std::size_t k = 0; k < shapes.size() && k < run && static_cast<int>(out.modes.size()) < options.mode_shapes; ++k) {
      out.modes.push_back(shapes[k]);
      out.mode_eigenvalue.push_back(i + k);
    }
  }
  return out;
}

}  // namespace flexarm
