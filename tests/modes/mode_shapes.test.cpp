// SPDX-License-Identifier: MIT
// Mode shapes at a repeated eigenvalue (sec. 3.3.3's rank-q step): mode_shapes returns an
// independent, normalised set, checked against the rigid-body motions each chain allows; at a
// simple root mode_readings' band-LU route against its SVD route.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "flexarm/analysis/analysis.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/roots/search.hpp"

using namespace flexarm;

namespace {

// Rounding bound for the shapes at s = 0: the block system's entries are O(1) polynomials in
// L, EI here, so the null vectors come out to a few hundred eps.
constexpr double kShapeTolerance = 1e-13;

/// Least-squares fit of a shape's deflection w(z) = a + b z over its samples: (a, b) and the
/// worst misfit. A rigid motion of straight links is exactly affine in z on each link.
struct AffineFit {
  double a, b, misfit;
};
AffineFit affine_fit(const ModeShape<double>& shape, double z_from = -1.0) {
  std::vector<std::pair<double, double>> zw;
  for (const auto& s : shape.samples)
    if (s.z >= z_from) zw.push_back({s.z, -s.state(kMinusW).real()});
  Eigen::MatrixXd x(static_cast<int>(zw.size()), 2);
  Eigen::VectorXd w(static_cast<int>(zw.size()));
  for (std::size_t i = 0; i < zw.size(); ++i) {
    x(static_cast<int>(i), 0) = 1;
    x(static_cast<int>(i), 1) = zw[i].first;
    w(static_cast<int>(i)) = zw[i].second;
  }
  const Eigen::Vector2d ab = x.colPivHouseholderQr().solve(w);
  return {ab(0), ab(1), (x * ab - w).cwiseAbs().maxCoeff()};
}

/// Largest |M|, |V| and |Im| of any state over the samples: 0 in a rigid motion at s = 0.
double largest_force_or_imaginary(const ModeShape<double>& shape) {
  double worst = 0;
  for (const auto& s : shape.samples) {
    worst = std::max({worst, std::abs(s.state(kMoment)), std::abs(s.state(kShear))});
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(s.state(c).imag()));
  }
  return worst;
}

}  // namespace

TEST_CASE("a free-free beam has two independent rigid-body shapes at s = 0: translation and rotation", "[modes][rigid]") {
  const Chain beam({Beam{1.5, 2.0, 3.0}}, Boundary::free, Boundary::free);
  const auto shapes = mode_shapes(beam, complex(0), 11);
  REQUIRE(shapes.size() == 2);
  Eigen::Matrix2d coefficients;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto fit = affine_fit(shapes[k]);
    CHECK(fit.misfit < kShapeTolerance);                            // a rigid motion: w affine in z
    CHECK(largest_force_or_imaginary(shapes[k]) < kShapeTolerance);  // no bending, no shear, real
    CHECK(shapes[k].residual < kShapeTolerance);
    // normalised: the largest |w| at the two ends is 1
    CHECK(std::max(std::abs(fit.a), std::abs(fit.a + 1.5 * fit.b)) == Approx(1.0).epsilon(kShapeTolerance));
    coefficients.row(static_cast<Eigen::Index>(k)) << fit.a, fit.b;
  }
  // independent: the two (a, b) rows span the plane (an SVD basis is far from degenerate)
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(coefficients);
  CHECK(svd.singularValues()(1) / svd.singularValues()(0) > 1e-2);
}

TEST_CASE("at a simple eigenvalue mode_shapes returns the one shape mode_shape does", "[modes][rigid]") {
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::free, Boundary::free);
  // first elastic free-free root: beta L = 4.730040744862704 (cos bL cosh bL = 1)
  const double bl = 4.730040744862704;
  const complex lambda(0, bl * bl);
  const auto shapes = mode_shapes(beam, lambda, 11);
  REQUIRE(shapes.size() == 1);
  const auto single = mode_shape(beam, lambda, 11);
  for (std::size_t i = 0; i < single.samples.size(); ++i)
    CHECK(std::abs(shapes[0].samples[i].state(kMinusW) - single.samples[i].state(kMinusW)) < 1e-12);  // two routes to one null vector
}

TEST_CASE("a pinned-free beam rotates about its pin at s = 0", "[modes][rigid]") {
  const Chain beam({Beam{2.0, 5.0, 0.5}}, Boundary::pinned, Boundary::free);
  const auto shapes = mode_shapes(beam, complex(0), 9);
  REQUIRE(shapes.size() == 1);
  const auto fit = affine_fit(shapes[0]);
  CHECK(fit.misfit < kShapeTolerance);
  CHECK(std::abs(fit.a) < kShapeTolerance);            // w(0) = 0 at the pin
  CHECK(std::abs(2.0 * fit.b) == Approx(1.0).epsilon(kShapeTolerance));  // tip deflection normalised to 1
}

TEST_CASE("a chain with a free joint has one rigid-body shape per free motion", "[modes][rigid]") {
  SECTION("clamped base, free elbow: the outer link turns about the joint") {
    const Chain arm({Beam{0.5, 1.0, 1.0}, RotaryJoint{0.0, 0.0, 0.0, 0.0, true}, Beam{0.5, 1.0, 1.0}}, Boundary::clamped,
                    Boundary::free);
    const auto shapes = mode_shapes(arm, complex(0), 9);
    REQUIRE(shapes.size() == 1);
    const auto& shape = shapes[0];
    for (const auto& s : shape.samples)
      if (s.element == 0) CHECK(std::abs(s.state(kMinusW)) < kShapeTolerance);  // the clamped link does not move
    const auto outer = affine_fit(shape, 0.5);
    CHECK(outer.misfit < kShapeTolerance);
    CHECK(std::abs(outer.a + 0.5 * outer.b) < kShapeTolerance);  // w = theta (z - 0.5): the hinge stays put
    CHECK(std::abs(shape.joint_angles[1]) == Approx(2.0).epsilon(kShapeTolerance));  // tip w = 0.5 theta = 1
  }
  SECTION("free-free, two links and a free joint: translation, rotation and the joint's turn") {
    const Chain arm({Beam{0.7, 1.0, 1.0}, RotaryJoint{0.0, 0.0, 0.0, 0.0, true}, Beam{0.4, 2.0, 1.5}}, Boundary::free,
                    Boundary::free);
    const auto shapes = mode_shapes(arm, complex(0), 9);
    REQUIRE(shapes.size() == 3);
    // each shape: affine on each link, continuous at the joint, no forces; together independent
    Eigen::Matrix3d coefficients;  // (a, b) of the first link and the joint's angle
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(largest_force_or_imaginary(shapes[k]) < kShapeTolerance);
      ModeShape<double> first = shapes[k], second = shapes[k];
      first.samples.erase(std::remove_if(first.samples.begin(), first.samples.end(), [](const auto& s) { return s.element != 0; }),
                          first.samples.end());
      second.samples.erase(std::remove_if(second.samples.begin(), second.samples.end(), [](const auto& s) { return s.element != 2; }),
                           second.samples.end());
      const auto f1 = affine_fit(first), f2 = affine_fit(second);
      CHECK(f1.misfit < kShapeTolerance);
      CHECK(f2.misfit < kShapeTolerance);
      CHECK(std::abs((f1.a + 0.7 * f1.b) - (f2.a + 0.7 * f2.b)) < kShapeTolerance);  // w continuous at the joint
      // theta = psi_right - psi_left, psi = -dw/dz: the joint's angle is the kink
      CHECK(std::abs(shapes[k].joint_angles[1].real() - (f1.b - f2.b)) < kShapeTolerance);
      coefficients.row(static_cast<Eigen::Index>(k)) << f1.a, f1.b, shapes[k].joint_angles[1].real();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(coefficients);
    CHECK(svd.singularValues()(2) / svd.singularValues()(0) > 1e-2);
  }
}

TEST_CASE("analyze reports each rigid-body motion once, not the same shape per root at 0", "[modes][rigid][analysis]") {
  const Chain beam({Beam{1.0, 1.0, 1.0}}, Boundary::free, Boundary::free);
  AnalysisOptions options;
  options.eigenvalues = 6;
  options.mode_shapes = 3;
  options.points_per_element = 11;
  const auto result = analyze(beam, options);
  REQUIRE(result.roots.certified);
  for (int k = 0; k < 4; ++k) REQUIRE(result.roots.roots[static_cast<std::size_t>(k)].value == complex(0));  // two motions, two roots each
  REQUIRE(result.modes.size() == 3);
  CHECK(result.mode_eigenvalue == std::vector<std::size_t>{0, 1, 4});
  // the two at 0 are independent (translation and rotation span them), the third is elastic:
  // beta L = 4.730040744862704 (cos bL cosh bL = 1)
  const auto a = affine_fit(result.modes[0]), b = affine_fit(result.modes[1]);
  CHECK(std::abs(a.a * b.b - a.b * b.a) > 1e-2);
  CHECK(result.modes[2].eigenvalue.imag() == Approx(4.730040744862704 * 4.730040744862704).epsilon(1e-13));
}

TEST_CASE("at a simple root mode_readings' band-LU route gives the readings of the SVD route", "[modes][readings]") {
  // Two algorithms for one normalised null vector: inverse iteration on the band LU (simple)
  // and the dense SVD that counts the modes. A conservative chain on the imaginary axis (a real
  // block system) and a damped one off it (complex), with joint, deflection and rate sensors and
  // a torque and a point force. Bound: each route's vector is backward stable, so they agree to
  // about eps over the block system's second-smallest singular value (relative: 6e-3 to 0.14 at
  // the paper arm's first three modes), and a rate reading carries |s| on top: measured up to 5.1e-13 (5.7e-12 with
  // BDCSVD's vectors for the SVD route); 1e-10, while a wrong vector, sign or normalisation
  // differs by O(1).
  const Chain conservative({Beam{0.5, 1.0, 1.0}, RotaryJoint{1e-6, 0.0, 0.0, 0.0, true}, Beam{0.5, 1.0, 1.0}},
                           Boundary::clamped, Boundary::free);
  const Chain damped({Beam{0.5, 1.0, 1.0}, RotaryJoint{0.01, 0.05, 0.1, 0.1, true}, Beam{0.5, 1.0, 1.0}, PointMass{0.1, 0.001}},
                     Boundary::clamped, Boundary::free);
  for (const Chain* chain : {&conservative, &damped}) {
    const Plant plant(*chain,
                      {{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::joint_rate, 1, 0.0, "rate"},
                       {SensorKind::deflection, 2, 0.25, "mid"}, {SensorKind::slope, 2, 0.5, "tip slope"}},
                      {{ActuatorKind::joint_torque, 1, 0.0, "motor"}, {ActuatorKind::point_force, 2, 0.5, "tip force"}});
    RootSearchOptions<double> options;
    options.count = 8;
    const auto roots = find_eigenvalues(plant, options);
    REQUIRE(roots.certified);
    for (const auto& root : roots.roots) {
      const auto svd = mode_readings(plant, root.value);
      const auto band = mode_readings(plant, root.value, /*simple=*/true);
      REQUIRE(svd.outputs.cols() == 1);
      REQUIRE(band.outputs.cols() == 1);
      INFO("s = " << root.value);
      CHECK(band.residuals[0] < 1e-13);
      const auto difference = [](const ComplexMatrix<double>& a, const ComplexMatrix<double>& b) {
        return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
      };
      INFO("differences " << difference(band.outputs, svd.outputs) << " " << difference(band.displacements, svd.displacements)
                          << " " << difference(band.participation, svd.participation) << " "
                          << difference(band.observation, svd.observation));
      CHECK(difference(band.outputs, svd.outputs) < 1e-10);
      CHECK(difference(band.displacements, svd.displacements) < 1e-10);
      CHECK(difference(band.participation, svd.participation) < 1e-10);
      CHECK(difference(band.observation, svd.observation) < 1e-10);
    }
  }
}
