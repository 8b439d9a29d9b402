// SPDX-License-Identifier: MIT
/// \file
/// \brief libFuzzer target: the spec parser and, for specs it accepts, a small analysis.
/// Any input must end in a parsed spec or a flexarm::invalid_argument: never a crash, a
/// sanitizer report, an uncaught exception or a hang; and a certified root set must carry
/// finite roots and residuals (checked below, std::abort on a violation).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "flexarm/io/spec.hpp"
#include "flexarm/roots/search.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const flexarm::ArmSpec spec = flexarm::parse_spec(text, "fuzz");
    // keep each input's work bounded: small chains, few roots
    if (spec.plant.chain().size() > 6) return 0;
    flexarm::RootSearchOptions<double> options;
    options.count = 4;
    options.max_rounds = 2;
    const auto roots = flexarm::find_eigenvalues(spec.plant.chain(), options);
    // The invariant: a certified root set has finite roots with finite, non-negative
    // residuals (NaN residuals are allowed only in an uncertified set). A violation is a
    // crash for the fuzzer: abort, so that libFuzzer reports it and keeps the input.
    if (roots.certified)
      for (const auto& r : roots.roots)
        if (!(r.residual >= 0.0 && std::isfinite(r.residual)) || !std::isfinite(std::abs(r.value))) std::abort();
  } catch (const flexarm::invalid_argument&) {
  }
  return 0;
}
