// SPDX-License-Identifier: MIT
// RootSearchOptions::seeds: a search started from a neighbouring chain's roots returns the same
// certified roots as a search from scratch, in fewer evaluations (issue 15 item 3).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "flexarm/roots/search.hpp"

using namespace flexarm;

namespace {

/// The case-2 closed loop of Table 4-2 (kp, kv of its last iterate) with a tip payload.
Chain case2_with_payload(double mass) {
  return Chain({Beam{0.5, 1.0, 1.0}, RotaryJoint{1e-6, 0.0, 0.10478021726, 0.10499517454, true}, Beam{0.5, 1.0, 1.0},
                PointMass{mass, mass * 0.01}},
               Boundary::clamped, Boundary::free);
}

}  // namespace

TEST_CASE("a search seeded from a neighbour's roots certifies the same roots in fewer evaluations", "[roots][seeds]") {
  RootSearchOptions<double> options;
  options.count = 8;
  auto previous = find_eigenvalues(case2_with_payload(0.0), options);
  REQUIRE(previous.certified);
  int scratch_evaluations = 0, seeded_evaluations = 0;
  for (int k = 1; k <= 10; ++k) {
    const Chain chain = case2_with_payload(0.02 * k);
    const auto scratch = find_eigenvalues(chain, options);
    RootSearchOptions<double> seeded_options = options;
    for (const auto& r : previous.roots) seeded_options.seeds.push_back(r.value);
    const auto seeded = find_eigenvalues(chain, seeded_options);
    REQUIRE(scratch.certified);
    REQUIRE(seeded.certified);
    REQUIRE(seeded.roots.size() == scratch.roots.size());
    // the same roots: both routes polish each to Muller's stopping rule (a few eps relative),
    // so they agree to rounding, not bit for bit
    for (std::size_t i = 0; i < scratch.roots.size(); ++i)
      CHECK(std::abs(seeded.roots[i].value - scratch.roots[i].value) <= 1e-13 * std::abs(scratch.roots[i].value));
    scratch_evaluations += scratch.evaluations;
    seeded_evaluations += seeded.evaluations;
    previous = seeded;
  }
  std::printf("neighbour seeds: %d evaluations for 10 payloads from scratch, %d seeded\n", scratch_evaluations,
              seeded_evaluations);
  // the seeded search skips the sweeps of the axes; what is left is the seeds' Muller runs and
  // the certificate's contour, which every point pays (measured: 1982 against 3933, 0.50)
  CHECK(4 * seeded_evaluations < 3 * scratch_evaluations);
}

TEST_CASE("seeds far from any root change nothing but the cost", "[roots][seeds]") {
  const Chain chain = case2_with_payload(0.1);
  RootSearchOptions<double> options;
  options.count = 6;
  const auto scratch = find_eigenvalues(chain, options);
  options.seeds = {complex(0, 1e4), complex(-3, 0), complex(0), complex(5, -7)};
  const auto seeded = find_eigenvalues(chain, options);
  REQUIRE(seeded.certified);
  REQUIRE(seeded.roots.size() == scratch.roots.size());
  for (std::size_t i = 0; i < scratch.roots.size(); ++i)
    CHECK(std::abs(seeded.roots[i].value - scratch.roots[i].value) <= 1e-13 * std::abs(scratch.roots[i].value));
}
