// SPDX-License-Identifier: MIT
// DesignSpec::seed_searches (issue 13, item 2): each root search of the design loop starts Muller
// from the previous iterate's certified roots. The reference is the same design with every
// search from scratch (seed_searches = false): seeds may change which Muller start converges to
// a root, never the roots themselves nor their certificate, so both runs must give the same
// iterates, and the seeded one must cost fewer characteristic evaluations (deterministic counts,
// not times).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flexarm/design/design_loop.hpp"
#include "flexarm/io/spec.hpp"

using namespace flexarm;

namespace {

ArmSpec shipped(const std::string& name) { return load_spec(std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/" + name + ".json"); }

/// Largest |a - b| / |b| over two lists of the same length (infinity when the lengths differ).
double largest_relative_difference(const std::vector<complex>& a, const std::vector<complex>& b) {
  if (a.size() != b.size()) return INFINITY;
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]) / std::abs(b[k]));
  return worst;
}

struct Run {
  DesignResult<double> result;
  DesignSearchLog log;
};

Run run(const ArmSpec& spec, bool seeded) {
  DesignSpec d = *spec.design;
  d.seed_searches = seeded;
  Run out;
  out.result = design(spec.plant, d, {}, &out.log);
  return out;
}

/// Every iteration 0..last has at least one search in the log, and every search is certified.
void check_certified_every_iteration(const Run& r) {
  const int last = static_cast<int>(r.result.iterations.size()) - 1;
  for (int i = 0; i <= last; ++i) {
    INFO("iteration " << i);
    const bool searched = std::any_of(r.log.searches.begin(), r.log.searches.end(),
                                      [i](const DesignSearchRecord& s) { return s.iteration == i; });
    CHECK(searched);
  }
  for (const auto& s : r.log.searches) {
    INFO("search of iteration " << s.iteration << ", " << s.evaluations << " evaluations");
    CHECK(s.certified);
  }
}

void compare_seeded_with_scratch(const std::string& name, double tolerance) {
  const ArmSpec spec = shipped(name);
  const Run scratch = run(spec, false), seeded = run(spec, true);
  INFO(name << ": " << seeded.result.message);
  REQUIRE(scratch.result.status == Status::converged);
  REQUIRE(seeded.result.status == Status::converged);
  check_certified_every_iteration(scratch);
  check_certified_every_iteration(seeded);
  // the switch works: from scratch no search is seeded; seeded, every search after iteration 0
  for (const auto& s : scratch.log.searches) CHECK_FALSE(s.seeded);
  for (const auto& s : seeded.log.searches) CHECK(s.seeded == (s.iteration != 0));
  // the same iterates, to `tolerance` relative (the callers say why): each root is polished to
  // Muller's stopping rule (1e-13 relative steps) from another start, so the roots agree to
  // their accuracy, not bit for bit, and the loop carries that into the next iterate's gains.
  REQUIRE(seeded.result.iterations.size() == scratch.result.iterations.size());
  for (std::size_t i = 0; i < seeded.result.iterations.size(); ++i) {
    INFO("iteration " << i);
    CHECK(largest_relative_difference(seeded.result.iterations[i].true_poles, scratch.result.iterations[i].true_poles) <= tolerance);
  }
  const auto& a = seeded.result.gains;
  const auto& b = scratch.result.gains;
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  CHECK((a - b).norm() <= tolerance * b.norm());
  // the verdict's closed-loop roots (the certified list after the loop)
  REQUIRE(seeded.result.higher_modes().size() == scratch.result.higher_modes().size());
  for (std::size_t k = 0; k < seeded.result.higher_modes().size(); ++k) {
    const complex x = seeded.result.higher_modes()[k].eigenvalue, y = scratch.result.higher_modes()[k].eigenvalue;
    CHECK(std::abs(x - y) <= tolerance * std::abs(y));
  }
  CHECK(seeded.result.higher_modes_certified());
  CHECK(seeded.result.higher_modes_found() == scratch.result.higher_modes_found());
  CHECK(seeded.result.higher_modes_counted() == scratch.result.higher_modes_counted());
  CHECK(seeded.result.specification_met() == scratch.result.specification_met());
  std::printf("seeding, %s: %ld evaluations from scratch, %ld seeded (%zu searches)\n", name.c_str(), scratch.log.evaluations(),
              seeded.log.evaluations(), seeded.log.searches.size());
  // cheaper: the seeded searches skip the axis sweeps (counts, deterministic)
  CHECK(seeded.log.evaluations() < scratch.log.evaluations());
}

}  // namespace

TEST_CASE("seeded design of case 2 gives the iterates of a design from scratch, cheaper", "[design][seeding]") {
  // the chain's own characteristic: roots to a few 1e-16, iterates measured within 5e-14 (the
  // issue's bound, 1e-12, leaves a margin of 20)
  compare_seeded_with_scratch("case2_flexible", 1e-12);
}

TEST_CASE("seeded design of the two-motor arm gives the iterates of a design from scratch, cheaper", "[design][seeding]") {
  // the bordered block determinant, two inputs (the robust placement): iterates measured within
  // 7.7e-13 after 7 iterations; the bound, 1e-12
  compare_seeded_with_scratch("two_link_two_motors", 1e-12);
}

TEST_CASE("seeded observer design gives the iterates of a design from scratch, cheaper", "[design][seeding]") {
  // the compensator's bordered determinant: its roots near the targets are accurate to ~3e-13
  // (measured against a search with Muller's tolerance at 1e-16), and the fixed-point iteration
  // adds each iterate's root error to the next request: measured 4.4e-12 after 16 iterations,
  // so 1e-11 here
  compare_seeded_with_scratch("observer_joint_angle", 1e-11);
}
