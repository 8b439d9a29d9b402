// SPDX-License-Identifier: MIT
/// \file
/// \brief A sizing study: the headline design and the Fig. 2-2 sweep over lengths, payloads
/// and link materials (what `flexarm_design sizing` runs; the spec and report are in io/).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "flexarm/sizing/material.hpp"
#include "flexarm/sizing/sizing.hpp"

namespace flexarm {

/// The Fig. 2-2 sweep: every (length, payload) pair, for each material.
template <class Scalar>
struct BasicSizingSweep {
  std::vector<Scalar> lengths;         ///< m
  std::vector<Scalar> payload_masses;  ///< kg
  std::vector<BasicMaterial<Scalar>> materials;  ///< link material of each family of curves
};

/// What a study computes: the headline design and, for each sweep material, its points
/// (lengths outer, payloads inner).
template <class Scalar>
struct BasicSizingStudyResult {
  BasicSizingResult<Scalar> design;
  std::vector<std::vector<BasicSweepPoint<Scalar>>> sweep;
  /// Every design converged and was verified by the root search.
  bool ok() const {
    if (design.status != Status::converged) return false;
    for (const auto& family : sweep)
      for (const auto& point : family)
        if (point.result.status != Status::converged) return false;
    return true;
  }
};

using SizingSweep = BasicSizingSweep<double>;
using SizingStudyResult = BasicSizingStudyResult<double>;

/// The problem of one sweep point: the headline problem with the sweep's link material (and
/// drive material, when the drive follows the link), length and payload.
template <class Scalar>
BasicSizingProblem<Scalar> sweep_problem(const BasicSizingProblem<Scalar>& problem, bool drive_follows_link,
                                         const BasicMaterial<Scalar>& material, Scalar length, Scalar payload_mass) {
  BasicSizingProblem<Scalar> p = problem;
  p.arm.link_material = material;
  if (drive_follows_link) p.arm.drive_material = material;
  p.arm.length = length;
  p.arm.payload_mass = payload_mass;
  return p;
}

/// The headline design of `problem` and, if given, the sweep (sweep_problem for each point).
template <class Scalar>
BasicSizingStudyResult<Scalar> sizing_study(const BasicSizingProblem<Scalar>& problem,
                                            const std::optional<BasicSizingSweep<Scalar>>& sweep, bool drive_follows_link,
                                            const BasicSizingOptions<Scalar>& options = {}) {
  BasicSizingStudyResult<Scalar> study;
  study.design = size_arm(problem, options);
  if (sweep) {
    for (const auto& m : sweep->materials) {
      std::vector<BasicSweepPoint<Scalar>> family;
      for (Scalar L : sweep->lengths)
        for (Scalar mass : sweep->payload_masses)
          family.push_back({m.name, L, mass, size_arm(sweep_problem(problem, drive_follows_link, m, L, mass), options)});
      study.sweep.push_back(std::move(family));
    }
  }
  return study;
}

}  // namespace flexarm
