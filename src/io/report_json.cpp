// SPDX-License-Identifier: MIT
/// \file
/// \brief The analysis of a spec and its JSON report.
#include "flexarm/io/report.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

#include "flexarm/roots/root_order.hpp"
#include "json_values.hpp"

namespace flexarm {
namespace {

using io_detail::complex_json;
using io_detail::number;

template <class J>
J eigenvalue_json(const complex& s, double residual) {
  J j = J::object();
  j["re"] = number<J>(s.real());
  j["im"] = number<J>(s.imag());
  j["natural_frequency"] = number<J>(natural_frequency(s));
  const auto zeta = damping_ratio(s);
  j["damping_ratio"] = zeta ? number<J>(*zeta) : J(nullptr);
  j["residual"] = number<J>(residual);
  return j;
}

template <class J>
void write_roots(J& j, const RootSet<double>& roots) {
  J list = J::array();
  for (const auto& r : roots.roots) list.push_back(eigenvalue_json<J>(r.value, r.residual));
  J cert = J::object();
  // which count certifies: "argument_principle" (the contour) or "wittrick_williams"
  cert["method"] = to_string(roots.certificate);
  cert["found"] = roots.found_in_disc;
  cert["counted"] = roots.counted_in_disc ? J(*roots.counted_in_disc) : J(nullptr);
  cert["radius"] = number<J>(roots.radius);
  cert["certified"] = roots.certified;
  cert["status"] = to_string(roots.status);
  cert["message"] = roots.message;
  cert["evaluations"] = roots.evaluations;
  j = J::object();
  j["eigenvalues"] = std::move(list);
  j["certificate"] = std::move(cert);
}

template <class J>
void write_mode(J& j, const ModeShape<double>& mode) {
  j = J::object();
  j["eigenvalue"] = complex_json<J>(mode.eigenvalue);
  j["natural_frequency"] = number<J>(natural_frequency(mode.eigenvalue));
  j["residual"] = number<J>(mode.residual);
  // columns, one entry per sample: easy to plot; w is the deflection, the negated first state
  J element = J::array(), position = J::array(), z = J::array();
  J w = J::array(), psi = J::array(), moment = J::array(), shear = J::array();
  for (const auto& s : mode.samples) {
    element.push_back(s.element);
    position.push_back(number<J>(s.position));
    z.push_back(number<J>(s.z));
    w.push_back(complex_json<J>(-s.state(kMinusW)));
    psi.push_back(complex_json<J>(s.state(kPsi)));
    moment.push_back(complex_json<J>(s.state(kMoment)));
    shear.push_back(complex_json<J>(s.state(kShear)));
  }
  J samples = J::object();
  samples["element"] = std::move(element);
  samples["position"] = std::move(position);
  samples["z"] = std::move(z);
  samples["w"] = std::move(w);
  samples["psi"] = std::move(psi);
  samples["M"] = std::move(moment);
  samples["V"] = std::move(shear);
  j["samples"] = std::move(samples);
  // indexed like the chain's elements, [0, 0] for elements that are not joints
  J joints = J::array();
  for (const auto& theta : mode.joint_angles) joints.push_back(complex_json<J>(theta));
  j["joint_angles"] = std::move(joints);
}

template <class J>
void write_analysis(J& j, const AnalysisResult& result) {
  J roots;
  write_roots(roots, result.roots);
  j = J::object();
  j["spec"] = result.name;
  j["requested_eigenvalues"] = result.requested;
  j["eigenvalues"] = std::move(roots["eigenvalues"]);
  j["certificate"] = std::move(roots["certificate"]);
  if (!result.modes.empty()) {
    J modes = J::array();
    for (std::size_t m = 0; m < result.modes.size(); ++m) {
      J jm;
      write_mode(jm, result.modes[m]);
      J entry = J::object();
      entry["eigenvalue_index"] = result.mode_eigenvalue.at(m);
      for (auto it = jm.begin(); it != jm.end(); ++it) entry[it.key()] = std::move(it.value());
      modes.push_back(std::move(entry));
    }
    j["mode_shapes"] = std::move(modes);
  }
}

}  // namespace

double natural_frequency(const complex& s) { return std::abs(s); }

std::optional<double> damping_ratio(const complex& s) {
  const double w = std::abs(s);
  if (!(w > 0)) return std::nullopt;
  return -s.real() / w + 0.0;  // + 0.0 turns -0.0 (an undamped root with Re s = -0) into 0
}

std::string analysis_report_json(const AnalysisResult& result, int indent) {
  nlohmann::ordered_json j;
  write_analysis(j, result);
  return j.dump(indent) + "\n";
}

void to_json(nlohmann::json& j, const RootSet<double>& roots) { write_roots(j, roots); }
void to_json(nlohmann::ordered_json& j, const RootSet<double>& roots) { write_roots(j, roots); }
void to_json(nlohmann::json& j, const ModeShape<double>& mode) { write_mode(j, mode); }
void to_json(nlohmann::ordered_json& j, const ModeShape<double>& mode) { write_mode(j, mode); }
void to_json(nlohmann::json& j, const AnalysisResult& result) { write_analysis(j, result); }
void to_json(nlohmann::ordered_json& j, const AnalysisResult& result) { write_analysis(j, result); }

void eigenvalue_to_json(nlohmann::ordered_json& j, const complex& s, double residual) {
  j = eigenvalue_json<nlohmann::ordered_json>(s, residual);
}
void complex_to_json(nlohmann::ordered_json& j, const complex& z) { j = complex_json<nlohmann::ordered_json>(z); }

}  // namespace flexarm
