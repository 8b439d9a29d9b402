// SPDX-License-Identifier: MIT
// Agreement of two independent algorithms: the exact transfer-matrix eigenvalues against a
// finite-element model (support/fe_model.hpp) of the same chain under mesh refinement. The
// FE model shares no formula with the core (standard w/theta DOFs, Hermite cubics, consistent
// mass, lumped parts as matrix entries), so agreement checks the transfer matrices' signs of
// rotary inertia, damping, joint and spring terms from outside.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "flexarm/roots/search.hpp"
#include "support/fe_model.hpp"
#include "support/reference_roots.hpp"

using namespace flexarm;

namespace {

// Elements per beam. Hermite cubics converge as h^4, so each halving should divide the error
// by ~16; 32 per beam is where double-precision QZ starts to show its rounding floor (the FE
// matrices' condition grows like h^-4: ~2e-9 relative for the lowest mode at 32 per beam).
const std::vector<int> kMeshes{2, 4, 8, 16, 32};
// Errors below this are at (or near) the FE model's double-precision rounding floor, where
// the h^4 rate can no longer be observed.
constexpr double kFloor = 1e-8;

// The relative distance from r to the nearest of the FE eigenvalues.
double nearest_error(const std::vector<complex>& fe, const complex& r) {
  double best = std::numeric_limits<double>::infinity();
  for (const complex& z : fe) best = std::min(best, std::abs(z - r) / std::abs(r));
  return best;
}
complex nearest(const std::vector<complex>& fe, const complex& r) {
  return *std::min_element(fe.begin(), fe.end(), [&](const complex& a, const complex& b) { return std::abs(a - r) < std::abs(b - r); });
}

struct Convergence {
  std::vector<std::vector<double>> error;  // [mode][mesh]
  std::vector<std::vector<double>> rate;   // [mode][mesh pair] log2(e(N) / e(2N))
  std::vector<double> richardson;          // [mode] error of (16 s(2N) - s(N)) / 15 at the two finest meshes
};

// Runs the mesh sequence and checks the convergence of the first `modes` eigenvalues of
// find_eigenvalues toward flexarm's answer.
Convergence check_convergence(const Chain& chain, int modes, const std::string& name) {
  RootSearchOptions<double> options;
  options.count = modes;
  const auto exact = find_eigenvalues(chain, options);
  INFO(name << ": " << exact.message);
  REQUIRE(exact.certified);
  Convergence out;
  out.error.assign(static_cast<std::size_t>(modes), {});
  out.rate.assign(static_cast<std::size_t>(modes), {});
  std::vector<std::vector<complex>> fe_at(kMeshes.size());
  for (std::size_t m = 0; m < kMeshes.size(); ++m) {
    fe_at[m] = flexarm_test::fe_eigenvalues(flexarm_test::assemble_fe(chain, kMeshes[m]));
    for (int k = 0; k < modes; ++k)
      out.error[static_cast<std::size_t>(k)].push_back(nearest_error(fe_at[m], exact.roots[static_cast<std::size_t>(k)].value));
  }
  for (int k = 0; k < modes; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const complex r = exact.roots[kk].value;
    const auto& e = out.error[kk];
    INFO(name << " mode " << k << " s = " << r);
    for (std::size_t m = 0; m + 1 < e.size(); ++m) {
      const double rate = std::log2(e[m] / e[m + 1]);
      out.rate[kk].push_back(rate);
      INFO("mesh " << kMeshes[m] << " -> " << kMeshes[m + 1] << ": error " << e[m] << " -> " << e[m + 1] << ", rate " << rate);
      if (e[m] > kFloor) CHECK(e[m + 1] < e[m]);  // refinement moves the FE answer toward flexarm's
      // The h^4 rate, checked where both errors are well above the rounding floor and the
      // mesh resolves the mode (beta h < ~1.5: from 4 elements per beam on for these modes).
      // 3.5..4.5: the asymptotic 4 with the pre-asymptotic h^6 term and floor pollution.
      if (kMeshes[m] >= 4 && e[m + 1] > 10 * kFloor) {
        CHECK(rate >= 3.5);
        CHECK(rate <= 4.5);
      }
    }
    // the finest mesh is within 1e-6 relative of the exact eigenvalue
    CHECK(e.back() <= 1e-6);
    // Richardson extrapolation of the two finest meshes removes the h^4 term: closer still
    // (unless the finest mesh already sits at the rounding floor)
    const complex fine = nearest(fe_at.back(), r), coarse = nearest(fe_at[fe_at.size() - 2], r);
    const complex extrapolated = (16.0 * fine - coarse) / 15.0;
    out.richardson.push_back(std::abs(extrapolated - r) / std::abs(r));
    INFO("Richardson error " << out.richardson.back() << " vs finest mesh " << e.back());
    if (e.back() > kFloor) CHECK(out.richardson.back() <= e.back() / 4);
  }
  return out;
}

}  // namespace

TEST_CASE("FE model alone: cantilever, pinned-pinned and free-free beams converge to the closed forms at h^4",
          "[chain][fe_comparison]") {
  // Validates the FE model itself against the frequency equations, without flexarm's roots.
  namespace feq = flexarm_test::frequency_equation;
  struct Case {
    Boundary left, right;
    std::vector<flexarm_test::Real> betas;
    int zeros;
  };
  std::vector<flexarm_test::Real> pi_multiples;
  for (int n = 1; n <= 4; ++n) pi_multiples.push_back(n * flexarm_test::kPi);
  const std::vector<Case> cases{{Boundary::clamped, Boundary::free, flexarm_test::positive_roots(feq::clamped_free, 4), 0},
                                {Boundary::pinned, Boundary::pinned, pi_multiples, 0},
                                {Boundary::free, Boundary::free, flexarm_test::positive_roots(feq::free_free, 4), 4}};
  for (const auto& c : cases) {
    const Chain beam({Beam{1.0, 1.0, 1.0}}, c.left, c.right);
    std::vector<double> previous(4, 1.0);
    for (int n : {4, 8, 16, 32}) {
      auto fe = flexarm_test::fe_eigenvalues(flexarm_test::assemble_fe(beam, n));
      // rigid-body modes come out as tiny rounding-sized eigenvalues: drop them
      fe.erase(fe.begin(), fe.begin() + c.zeros);
      for (std::size_t k = 0; k < 4; ++k) {
        const double omega = static_cast<double>(c.betas[k] * c.betas[k]);
        const double err = nearest_error(fe, complex(0, omega));
        INFO(to_string(c.left) << "-" << to_string(c.right) << " mode " << k << " with " << n << " elements: " << err);
        // consistent-mass Hermite cubics overestimate omega by ~(beta h)^4 / 1440; 1/400 bounds
        // that constant with margin for the pre-asymptotic range
        CHECK(err <= std::pow(static_cast<double>(c.betas[k]) / n, 4) / 400 + 1e-9);
        if (previous[k] > kFloor) CHECK(err < previous[k]);
        previous[k] = err;
      }
    }
  }
}

TEST_CASE("flexarm vs FE: damped chain with a joint, a point mass with inertia and a damped ground spring",
          "[chain][fe_comparison]") {
  // The chain: beam, joint (k = 5, c = 0.3), beam, point mass with inertia, ground
  // spring with damping, clamped-free. Roots are complex (damped) and include nothing real
  // among the first 6.
  const Chain chain({Beam{1.0, 1.0, 1.0}, RotaryJoint{5.0, 0.3}, Beam{0.8, 2.0, 1.5}, PointMass{0.4, 0.05},
                     TranslationalSpring{3.0, 0.2}},
                    Boundary::clamped, Boundary::free);
  const auto c = check_convergence(chain, 6, "joint-mass-spring chain");
  // Observed when written (all three chains of this file, run with -s to see them): rates
  // 3.95..4.01 from 4 elements per beam on and 4.00..4.17 for 16 -> 32 (2 -> 4 is
  // pre-asymptotic: 2.98..4.00); finest-mesh errors 1.7e-9 (at the rounding floor) .. 1.0e-7;
  // Richardson-extrapolated errors 6.5e-11 .. 2.3e-9.
  for (std::size_t k = 0; k < c.error.size(); ++k) {
    INFO("mode " << k << ": errors " << c.error[k][0] << " " << c.error[k][1] << " " << c.error[k][2] << " " << c.error[k][3]
                 << " " << c.error[k][4] << "; Richardson " << c.richardson[k]);
    CHECK(c.error[k].back() <= 1e-6);
  }
}

TEST_CASE("flexarm vs FE: pinned-sliding chain with a rigid body, an actuated joint with feedback and a rigid link",
          "[chain][fe_comparison]") {
  // Exercises the rigid-body offset, the joint gains kp, kv (added spring and damper), the
  // rigid link's lever arm and the pinned and sliding boundary conditions.
  const Chain chain({Beam{1.2, 1.5, 0.9}, RigidBody{0.5, 0.03, 0.3, 0.1}, RotaryJoint{8.0, 0.2, 1.0, 0.05, true},
                     Beam{0.6, 1.0, 1.2}, RigidLink{0.15}, PointMass{0.2, 0.01}},
                    Boundary::pinned, Boundary::sliding);
  const auto c = check_convergence(chain, 6, "pinned-sliding chain");
  for (std::size_t k = 0; k < c.error.size(); ++k) CHECK(c.error[k].back() <= 1e-6);
}

TEST_CASE("flexarm vs FE: free-free beam on two damped ground springs", "[chain][fe_comparison]") {
  // Free ends on both sides; the springs remove the rigid-body modes (no roots at 0).
  const Chain chain({TranslationalSpring{4.0, 0.5}, Beam{1.5, 2.0, 1.0}, PointMass{0.3, 0.02}, TranslationalSpring{2.0, 0.1}},
                    Boundary::free, Boundary::free);
  const auto c = check_convergence(chain, 6, "free-free on springs");
  for (std::size_t k = 0; k < c.error.size(); ++k) CHECK(c.error[k].back() <= 1e-6);
}
