// SPDX-License-Identifier: MIT
#include "flexarm/io/report.hpp"
#include "flexarm/io/spec.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

// a namespace of its own for the unity group (tests/CMakeLists.txt): no name of this file
// meets a name of another file of the group
namespace report_test {

using namespace flexarm;

namespace {
const std::string kSpecs = std::string(FLEXARM_SOURCE_DIR) + "/examples/specs/";
}

TEST_CASE("analysis of the Fig. 4-1 arm: the paper's iteration-0 pole, pairs upper member first", "[io][report]") {
  const ArmSpec spec = load_spec(kSpecs + "book_majette_fig4_1.json");
  const AnalysisResult r = analyze(spec.plant.chain(), spec.analysis, spec.name);
  REQUIRE(r.roots.certified);
  REQUIRE(r.roots.roots.size() >= 10);
  CHECK(r.requested == 10);
  // The outboard beam swinging rigidly on the joint spring: omega = sqrt(k / J) with
  // J = mu L^3 / 3 about the joint. Coupling to the flexible modes (omega ~ 10 and up) moves it
  // by ~ (omega / 10)^2 ~ 1e-6 relative, hence the 1e-5 tolerance.
  const double k = 1e-6, inertia = 1.0 * 0.5 * 0.5 * 0.5 / 3.0;
  const double rigid = std::sqrt(k / inertia);
  const complex s0 = r.roots.roots[0].value;
  CHECK(std::abs(s0.real()) <= 1e-12);
  CHECK(s0.imag() == Approx(rigid).epsilon(1e-5));
  CHECK(s0.imag() == Approx(0.004899).epsilon(1e-4));  // Table 4-2, iteration 0, to the paper's 4 digits
  for (std::size_t i = 0; i + 1 < r.roots.roots.size(); i += 2) {
    INFO(i);
    CHECK(r.roots.roots[i].value.imag() > 0);
    CHECK(r.roots.roots[i + 1].value == std::conj(r.roots.roots[i].value));
  }
  REQUIRE(r.modes.size() == 4);
  for (std::size_t m = 0; m < r.modes.size(); ++m) {
    CHECK(r.mode_eigenvalue[m] == 2 * m);  // every root here is a complex pair
    CHECK(r.modes[m].eigenvalue == r.roots.roots[2 * m].value);
    CHECK(r.modes[m].samples.size() == 2 * 21);
  }
}

TEST_CASE("the analysis report JSON has every documented field at full precision", "[io][report]") {
  const ArmSpec spec = load_spec(kSpecs + "book_majette_fig4_1.json");
  AnalysisOptions options = spec.analysis;
  options.eigenvalues = 4;
  options.mode_shapes = 1;
  options.points_per_element = 5;
  const AnalysisResult r = analyze(spec.plant.chain(), options, spec.name);
  const auto j = nlohmann::json::parse(analysis_report_json(r));
  CHECK(j.at("spec") == "book_majette_fig4_1");
  CHECK(j.at("requested_eigenvalues") == 4);
  const auto& ev = j.at("eigenvalues");
  REQUIRE(ev.size() == r.roots.roots.size());
  for (std::size_t i = 0; i < ev.size(); ++i) {
    const complex s = r.roots.roots[i].value;
    // shortest round-trip decimals: the numbers read back bit for bit
    CHECK(ev[i].at("re").get<double>() == s.real());
    CHECK(ev[i].at("im").get<double>() == s.imag());
    CHECK(ev[i].at("natural_frequency").get<double>() == std::abs(s));
    if (const auto zeta = damping_ratio(s))
      CHECK(ev[i].at("damping_ratio").get<double>() == *zeta);
    else
      CHECK(ev[i].at("damping_ratio").is_null());
    CHECK(ev[i].at("residual").get<double>() == r.roots.roots[i].residual);
  }
  const auto& c = j.at("certificate");
  CHECK(c.at("certified") == true);
  CHECK(c.at("status") == "converged");
  CHECK(c.at("found") == r.roots.found_in_disc);
  REQUIRE(r.roots.counted_in_disc.has_value());
  CHECK(c.at("counted") == *r.roots.counted_in_disc);
  CHECK(c.at("radius").get<double>() == r.roots.radius);
  CHECK(c.at("message") == r.roots.message);
  const auto& modes = j.at("mode_shapes");
  REQUIRE(modes.size() == 1);
  const auto& m = modes[0];
  CHECK(m.at("eigenvalue_index") == 0);
  CHECK(m.at("eigenvalue")[1].get<double>() == r.roots.roots[0].value.imag());
  const auto& samples = m.at("samples");
  for (const char* column : {"element", "position", "z", "w", "psi", "M", "V"}) {
    INFO(column);
    CHECK(samples.at(column).size() == 10);
  }
  CHECK(samples.at("element")[9] == 2);
  CHECK(samples.at("z")[9].get<double>() == Approx(1.0));
  // w is the deflection (the negated first state); the normalisation makes the largest |w| at
  // a station 1 and real, here the free tip of the swinging outboard beam
  CHECK(samples.at("w")[9][0].get<double>() == Approx(1.0));
  CHECK(m.at("joint_angles").size() == 3);
}

TEST_CASE("natural frequency and damping ratio", "[io][report]") {
  // The poles of s^2 + 2 zeta omega s + omega^2 = 0, by the quadratic formula (not the polar
  // form these functions use), give back omega and zeta. A few roundings: 4e-15 relative for
  // omega, 1e-14 for zeta (near zeta = 1, 4c - b^2 cancels and Im s carries ~eps / (1 - zeta^2),
  // which moves |s| and zeta by only (1 - zeta^2) times that)
  for (const auto& [omega, zeta] : {std::pair{5.0, 0.6}, std::pair{0.0049, 0.05}, std::pair{150.0, 0.7071067811865476},
                                    std::pair{3.0, 0.999}}) {
    const double b = 2 * zeta * omega, c = omega * omega;
    const complex s(-b / 2, std::sqrt(4 * c - b * b) / 2);
    INFO("omega " << omega << " zeta " << zeta << ": s = " << s);
    CHECK(std::abs(natural_frequency(s) - omega) <= 4e-15 * omega);
    REQUIRE(damping_ratio(s).has_value());
    REQUIRE(damping_ratio(std::conj(s)).has_value());
    CHECK(std::abs(*damping_ratio(s) - zeta) <= 1e-14 * zeta);
    CHECK(std::abs(*damping_ratio(std::conj(s)) - zeta) <= 1e-14 * zeta);  // either member of the pair
  }
  CHECK(damping_ratio({2, 0}) == -1.0);  // a genuine unstable real root, not a sentinel
  REQUIRE(damping_ratio({-0.0, 1}).has_value());
  CHECK(std::signbit(*damping_ratio({-0.0, 1})) == false);  // undamped: 0, not -0
  CHECK_FALSE(damping_ratio({0, 0}).has_value());            // s = 0: no damping ratio
  nlohmann::ordered_json e;
  eigenvalue_to_json(e, complex(0, 0), 0.0);
  CHECK(e.at("damping_ratio").is_null());  // undefined at s = 0: null, not NaN
  nlohmann::ordered_json z;
  complex_to_json(z, complex(1.5, -2.5));
  CHECK(z.dump() == "[1.5,-2.5]");
}

}  // namespace report_test
