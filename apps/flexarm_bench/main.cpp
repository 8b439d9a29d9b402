// SPDX-License-Identifier: MIT
/// \file
/// \brief flexarm_bench: the cost of the characteristic function and of the eigenvalue search,
/// stable compound formulation (sec. 3.2) against the plain 4x4 product; of the exact transfer
/// function G(s) over 10 000 points and of one design run (the C++ side of pyflexarm's
/// bindings/python/benchmark.py, which reads these figures by name); and of pole placement
/// (issue 11): 40 modal states with one and two inputs, the paper's 2-state case, and the plain
/// Ackermann formula on the same 40 states, each with its achieved error (eig(A - B K) against
/// the request, relative, by an eigen-solve here); and of the exact time responses (issue 14):
/// a 10 000-point step response of the case-2 design from 50 poles and the remainder (the pole
/// expansion and the evaluation timed separately), and the exact G(j omega) of a three-joint arm
/// at 10 000 frequencies, as evaluations per second on one core. The searches (search_*) run
/// find_eigenvalues as users call it (the default certificate: the Wittrick-Williams count on
/// these conservative chains) against the forced contour (search_*_argument_principle) in the
/// same run, and find_natural_frequencies (ww_*; issue 13, item 1). Each design
/// line comes with its characteristic evaluations and det-times, seeded and from scratch (issue
/// 13, items 2 and 5).
///
/// Prints one figure per line, `name: value unit`, each the median over repeated samples (the
/// repeat count is chosen so that a figure takes about 0.3 s; --quick: about 0.03 s, for CI
/// smoke runs); --json prints the same figures as one JSON object
/// {"name": {"value": v, "unit": "u"}, ...}.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/control/pole_placement.hpp"
#include "flexarm/design/design_loop.hpp"
#include "flexarm/io/spec.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/response/time_response.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "flexarm/roots/search.hpp"
#include "flexarm/roots/wittrick_williams.hpp"

namespace {

using flexarm::complex;
using Clock = std::chrono::steady_clock;

/// Keeps a value alive (and its computation) without a store the compiler could drop.
template <class T>
inline void do_not_optimize(const T& value) {
#if defined(__GNUC__) || defined(__clang__)
  asm volatile("" : : "g"(&value) : "memory");
#else
  static volatile const void* sink;
  sink = &value;
#endif
}

/// Hides a value's origin from the optimiser, so a loop cannot be hoisted or constant-folded.
template <class T>
inline void launder(T& value) {
#if defined(__GNUC__) || defined(__clang__)
  asm volatile("" : "+m"(value) : : "memory");
#else
  static volatile T sink;
  sink = value;
  value = sink;
#endif
}

struct Figure {
  std::string name;
  double value;
  std::string unit;
};

struct Settings {
  double seconds_per_figure = 0.3;
  int samples = 15;
};

/// Median seconds of one call of `run`: `samples` samples, each timing a batch of calls sized
/// so that all samples together take about seconds_per_figure (at least one call per sample, and
/// at least 3 samples, so a call longer than the budget makes its figure take ~4 calls).
double median_seconds(const Settings& settings, const std::function<void()>& run) {
  // calibrate: double the batch until it takes 10 ms or the figure's share of a sample
  const double per_sample = settings.seconds_per_figure / settings.samples;
  long batch = 1;
  double t = 0;
  for (;;) {
    const auto start = Clock::now();
    for (long i = 0; i < batch; ++i) run();
    t = std::chrono::duration<double>(Clock::now() - start).count();
    if (t >= std::min(0.01, per_sample) || batch >= (1L << 30)) break;
    batch *= 2;
  }
  batch = std::max(1L, static_cast<long>(static_cast<double>(batch) * per_sample / std::max(t, 1e-9)));
  // a call longer than a sample's share (the plain searches): fewer samples, but at least 3
  int samples = settings.samples;
  if (batch == 1 && t > per_sample)
    samples = std::max(3, std::min(samples, static_cast<int>(settings.seconds_per_figure / t)));
  std::vector<double> times;
  for (int k = 0; k < samples; ++k) {
    const auto start = Clock::now();
    for (long i = 0; i < batch; ++i) run();
    times.push_back(std::chrono::duration<double>(Clock::now() - start).count() / static_cast<double>(batch));
  }
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  return times[times.size() / 2];
}

/// n points s = omega (-damping + i), omega log-spaced in [omega_min, omega_max]: mostly just off
/// the imaginary axis (where a search evaluates), every fourth well off it. For the Fig. 4-1 chain
/// omega in [5, 1500] spans its first 10 modes with |beta| of each beam from about 1 to 20 (the
/// exponential branch, as in nearly all evaluations of a search).
std::vector<complex> sample_points(double omega_min, double omega_max, int n) {
  std::vector<complex> s;
  for (int k = 0; k < n; ++k) {
    const double omega = omega_min * std::pow(omega_max / omega_min, (k + 0.5) / n);
    const double damping = (k % 4 == 3) ? 0.3 : 1e-3;  // every fourth point well off the axis
    s.emplace_back(-damping * omega, omega);
  }
  return s;
}

/// Roots of `found` within `tolerance` relative of some root of `reference`.
int agreeing_roots(const flexarm::RootSet<double>& found, const flexarm::RootSet<double>& reference,
                   double tolerance) {
  int n = 0;
  for (const auto& r : found.roots) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& q : reference.roots)
      best = std::min(best, std::abs(r.value - q.value) / std::max(std::abs(q.value), 1e-300));
    if (best <= tolerance) ++n;
  }
  return n;
}

/// Worst relative distance between eig(A - B K) and the requested poles (both ways, so a missed
/// pole counts), each relative to max(|p|, 1e-3 max |p|): an eigen-solve independent of the
/// placement's own error field.
double placement_error(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, const Eigen::MatrixXcd& k,
                       const std::vector<complex>& poles) {
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(a - b * k, false);
  double largest = 0;
  for (const auto& p : poles) largest = std::max(largest, std::abs(p));
  const double floor = 1e-3 * largest;
  double worst = 0;
  for (const auto& p : poles) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) best = std::min(best, std::abs(es.eigenvalues()(i) - p));
    worst = std::max(worst, best / std::max(std::abs(p), floor));
  }
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : poles) best = std::min(best, std::abs(es.eigenvalues()(i) - p) / std::max(std::abs(p), floor));
    worst = std::max(worst, best);
  }
  return worst;
}

/// The clamped-free unit beam's mode shape k (0-based) at x in [0, 1], written without the
/// cancellation of cosh - sinh at large beta: sigma = (cosh + cos) / (sinh + sin) at beta L, and
/// cosh(bx) - sigma sinh(bx) = ((1 + sigma) e^{-bx} + (1 - sigma) e^{bx}) / 2.
double cantilever_shape(double beta, double x) {
  const double one_minus_sigma = (std::sin(beta) - std::cos(beta) - std::exp(-beta)) / (std::sinh(beta) + std::sin(beta));
  const double sigma = 1 - one_minus_sigma;
  const double bx = beta * x;
  return 0.5 * ((1 + sigma) * std::exp(-bx) + one_minus_sigma * std::exp(bx)) - std::cos(bx) + sigma * std::sin(bx);
}

/// A modal model of `pairs` cantilever modes (|s| = (beta_k L)^2, damping 0.005, the issue's
/// 10-state model extended), inputs: a tip force and (if m = 2) a mid-span force, complex modal
/// coordinates (conjugate rows); targets: every pair moved to damping 0.1 at the same |s|.
void cantilever_model(int pairs, int m, Eigen::MatrixXcd& a, Eigen::MatrixXcd& b, std::vector<complex>& poles) {
  a = Eigen::MatrixXcd::Zero(2 * pairs, 2 * pairs);
  b = Eigen::MatrixXcd(2 * pairs, m);
  poles.clear();
  const double bl[] = {1.87510407, 4.69409113, 7.85475744, 10.99554073, 14.13716839};
  for (int k = 0; k < pairs; ++k) {
    const double beta = k < 5 ? bl[k] : (k + 0.5) * M_PI;
    const double w = beta * beta, z = 0.005, zt = 0.1;
    const complex l(-z * w, w * std::sqrt(1 - z * z)), p(-zt * w, w * std::sqrt(1 - zt * zt));
    a(2 * k, 2 * k) = l;
    a(2 * k + 1, 2 * k + 1) = std::conj(l);
    for (int j = 0; j < m; ++j) b(2 * k, j) = b(2 * k + 1, j) = cantilever_shape(beta, j == 0 ? 1.0 : 0.5);
    poles.push_back(p);
    poles.push_back(std::conj(p));
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace flexarm;
  Settings settings;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) {
      json = true;
    } else if (std::strcmp(argv[i], "--quick") == 0) {
      settings.seconds_per_figure = 0.03;
      settings.samples = 5;
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--json]\n", argv[0]);
      return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
    }
  }
  std::vector<Figure> figures;
  auto add = [&](std::string name, double value, std::string unit) {
    figures.push_back({std::move(name), value, std::move(unit)});
  };

  // ---- one evaluation of the characteristic function of the Fig. 4-1 chain
  const Chain fig41({Beam{0.5, 1, 1}, RotaryJoint{1e-6, 0, 0, 0, true}, Beam{0.5, 1, 1}}, Boundary::clamped,
                    Boundary::free);
  const auto elements = static_cast<double>(fig41.size());
  const std::vector<complex> points = sample_points(5.0, 1500.0, 64);
  // the median time of one call f(s), each call on the next of the points in turn (laundered, so
  // that the call is neither hoisted nor folded)
  const auto per_call_ns = [&settings](const std::vector<complex>& at, auto&& f) {
    std::size_t next = 0;
    return 1e9 * median_seconds(settings, [&] {
      complex s = at[next];
      next = (next + 1) % at.size();
      launder(s);
      const auto v = f(s);
      do_not_optimize(v);
    });
  };
  // the value alone, as the root search evaluates it (characteristic_value); with the sums of
  // the terms' magnitudes for the residual (characteristic, once per accepted root) below
  const double stable_ns = per_call_ns(points, [&](const complex& s) { return characteristic_value(fig41, s); });
  const double with_residual_ns = per_call_ns(points, [&](const complex& s) { return characteristic(fig41, s); });
  const double plain_ns = per_call_ns(points, [&](const complex& s) { return plain_determinant(fig41, s); });
  // small |s| (|beta| < 1 in both beams): the power-series branch, a few % of a search's points
  const std::vector<complex> small_points = sample_points(0.01, 3.0, 64);
  const double small_ns = per_call_ns(small_points, [&](const complex& s) { return characteristic_value(fig41, s); });
  add("characteristic_fig41", stable_ns, "ns");
  add("characteristic_fig41_with_residual", with_residual_ns, "ns");
  add("characteristic_fig41_per_element", stable_ns / elements, "ns/element");
  add("characteristic_fig41_series_branch", small_ns, "ns");
  add("plain_determinant_fig41", plain_ns, "ns");
  add("plain_determinant_fig41_per_element", plain_ns / elements, "ns/element");
  add("characteristic_to_plain_ratio", stable_ns / plain_ns, "x");
  // the same per element on a chain of distinct elements in SI units (issue 13's three-joint
  // arm: two different links, damped joints, a 14.5 t payload): no identical beams to share
  // factors, the scaled coordinates left and re-entered at every change of beam and at the mass
  const Chain si_arm({RotaryJoint{1.5e6, 2e4, 0, 0, true}, Beam{6.4, 3e6, 12}, RotaryJoint{8e5, 1e4, 0, 0, true},
                      Beam{7.0, 4e6, 16}, RotaryJoint{4e5, 5e3, 0, 0, true}, PointMass{14500, 2e5}},
                     Boundary::clamped, Boundary::free);
  const auto si_elements = static_cast<double>(si_arm.size());
  // |beta| of the links from about 1 to 20 (the exponential branch), as for Fig. 4-1
  const std::vector<complex> si_points = sample_points(15.0, 5000.0, 64);
  const double si_stable_ns = per_call_ns(si_points, [&](const complex& s) { return characteristic_value(si_arm, s); });
  const double si_plain_ns = per_call_ns(si_points, [&](const complex& s) { return plain_determinant(si_arm, s); });
  add("characteristic_si_arm", si_stable_ns, "ns");
  add("characteristic_si_arm_per_element", si_stable_ns / si_elements, "ns/element");
  add("plain_determinant_si_arm", si_plain_ns, "ns");
  add("plain_determinant_si_arm_per_element", si_plain_ns / si_elements, "ns/element");
  add("characteristic_si_arm_to_plain_ratio", si_stable_ns / si_plain_ns, "x");
  // one Wittrick-Williams sweep (the count of find_natural_frequencies, without the one-off
  // kinematic analysis of count_natural_frequencies_below) at the same frequencies
  const double sweep_ns = per_call_ns(points, [&](const complex& s) {
    int members = 0, negatives = 0;
    const bool ok = detail::wittrick_williams_count(fig41, s.imag(), members, negatives);
    return ok ? members + negatives : -1;
  });
  add("ww_count_fig41", sweep_ns, "ns");
  add("ww_count_to_characteristic_ratio", sweep_ns / stable_ns, "x");

  // ---- eigenvalue searches: the default (the Wittrick-Williams count on these conservative
  // chains, RootSearchOptions::certificate = automatic) against the forced contour
  // (argument_principle), both stable; the contour path also with the plain product.
  // "N eigenvalues" are N modes, i.e. 2N roots counted with their conjugates (the convention of
  // tests/roots/search.test.cpp); Muller stops at 1e-13 relative (MullerOptions), i.e. 1e-12.
  const Chain cantilever({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  struct Search {
    std::string name;
    const Chain* chain;
    int modes;
    std::string counted_name;  ///< find_natural_frequencies on the same modes ("": not measured)
    bool plain;                ///< also the plain product and the replay of the contour's points
  };
  const Search searches[] = {{"search_fig41_10", &fig41, 10, "ww_fig41_10_modes", true},
                             {"search_beam_100", &cantilever, 100, "ww_cantilever_100_modes", true},
                             {"search_beam_1000", &cantilever, 1000, "", false}};
  for (const auto& search : searches) {
    RootSearchOptions<double> options;
    options.count = 2 * search.modes;
    RootSearchOptions<double> contour_options = options;
    contour_options.certificate = Certificate::argument_principle;
    const Chain& chain = *search.chain;
    auto plain = [&chain](const complex& s) { return ScaledComplex<double>{plain_determinant(chain, s), 0.0}; };

    RootSet<double> default_roots, contour_roots, plain_roots;
    // a search takes milliseconds: fewer, longer samples
    Settings search_settings = settings;
    search_settings.samples = std::max(3, settings.samples / 2);
    const double default_us = 1e6 * median_seconds(search_settings, [&] {
      default_roots = find_eigenvalues(chain, options);
      do_not_optimize(default_roots);
    });
    const double contour_us = 1e6 * median_seconds(search_settings, [&] {
      contour_roots = find_eigenvalues(chain, contour_options);
      do_not_optimize(contour_roots);
    });
    double largest_difference = 0;  // default against contour roots, relative (zeros are exact on both)
    for (std::size_t k = 0; k < std::min(default_roots.roots.size(), contour_roots.roots.size()); ++k) {
      const complex a = default_roots.roots[k].value, b = contour_roots.roots[k].value;
      if (b != complex(0)) largest_difference = std::max(largest_difference, std::abs(a - b) / std::abs(b));
    }
    const double found = static_cast<double>(default_roots.roots.size());
    const double evaluations = static_cast<double>(default_roots.evaluations);
    const double contour_evaluations = static_cast<double>(contour_roots.evaluations);
    const std::string ap = search.name + "_argument_principle";
    add(search.name, default_us, "us");
    add(search.name + "_certified", default_roots.certified ? 1 : 0, "bool");
    add(search.name + "_wittrick_williams", default_roots.certificate == Certificate::wittrick_williams ? 1 : 0, "bool");
    add(search.name + "_evaluations", evaluations, "evaluations");
    add(search.name + "_evaluations_per_root", evaluations / std::max(found, 1.0), "evaluations/root");
    add(search.name + "_det_times", 1e3 * default_us / stable_ns, "det-times");
    add(ap, contour_us, "us");
    add(ap + "_certified", contour_roots.certified ? 1 : 0, "bool");
    add(ap + "_evaluations", contour_evaluations, "evaluations");
    add(ap + "_evaluations_per_root",
        contour_evaluations / std::max(static_cast<double>(contour_roots.roots.size()), 1.0), "evaluations/root");
    add(ap + "_det_times", 1e3 * contour_us / stable_ns, "det-times");
    add(search.name + "_to_argument_principle_time", default_us / contour_us, "x");
    add(search.name + "_to_argument_principle_evaluations", evaluations / std::max(contour_evaluations, 1.0), "x");
    add(search.name + "_largest_difference", largest_difference, "relative");
    if (!search.plain) continue;
    const double plain_us = 1e6 * median_seconds(search_settings, [&] {
      plain_roots = find_eigenvalues_of(chain, plain, options);
      do_not_optimize(plain_roots);
    });
    // where the contour path spends its time: replay the points it evaluates
    std::vector<complex> evaluated;
    const auto replayed = find_eigenvalues_of(
        chain,
        [&](const complex& s) {
          evaluated.push_back(s);
          return characteristic_value(chain, s);
        },
        contour_options);
    int on_contour = 0, series = 0;
    for (const complex& s : evaluated) {
      if (std::abs(std::abs(s) - replayed.radius) <= 1e-9 * replayed.radius) ++on_contour;
      for (const auto& e : chain.elements())
        if (const auto* b = std::get_if<Beam>(&e))
          if (std::abs(b->beta(s)) < NumericTraits<double>::series_beta_limit()) {
            ++series;
            break;
          }
    }
    const double evaluating_us = 1e6 * median_seconds(search_settings, [&] {
      for (const complex& s : evaluated) {
        const auto v = characteristic_value(chain, s);
        do_not_optimize(v);
      }
    });
    add(ap + "_contour_evaluations", on_contour, "evaluations");
    add(ap + "_series_branch_evaluations", series, "evaluations");
    add(ap + "_characteristic_time", evaluating_us, "us");
    add(ap + "_characteristic_share", 100.0 * evaluating_us / contour_us, "%");
    // the same modes by find_natural_frequencies (roots/wittrick_williams.hpp), the count's own
    // API: bracketed by the count, solved on the axis; evaluations = count sweeps + characteristic
    // evaluations (the default search above adds the check of D(0), one more frequency for the
    // radius between the N-th root and the next, and the count there)
    NaturalFrequencySet<double> counted;
    const double counted_us = 1e6 * median_seconds(search_settings, [&] {
      counted = find_natural_frequencies(chain, search.modes);
      do_not_optimize(counted);
    });
    double counted_difference = 0;  // against the contour-certified roots, relative
    for (std::size_t k = 0; k < std::min(counted.roots.roots.size(), contour_roots.roots.size()); ++k) {
      const complex a = counted.roots.roots[k].value, b = contour_roots.roots[k].value;
      if (b != complex(0)) counted_difference = std::max(counted_difference, std::abs(a - b) / std::abs(b));
    }
    const double counted_evaluations = static_cast<double>(counted.roots.evaluations);
    add(search.counted_name, counted_us, "us");
    add(search.counted_name + "_certified", counted.roots.certified ? 1 : 0, "bool");
    add(search.counted_name + "_evaluations", counted_evaluations, "evaluations");
    add(search.counted_name + "_count_evaluations", counted.count_evaluations, "evaluations");
    add(search.counted_name + "_characteristic_evaluations", counted.characteristic_evaluations, "evaluations");
    add(search.counted_name + "_evaluations_per_root",
        counted_evaluations / std::max(static_cast<double>(counted.roots.roots.size()), 1.0), "evaluations/root");
    add(search.counted_name + "_to_argument_principle_ratio", counted_us / contour_us, "x");
    add(search.counted_name + "_largest_difference", counted_difference, "relative");
    // the plain product on the contour path: against the stable contour path (the same algorithm)
    add(search.name + "_plain", plain_us, "us");
    add(search.name + "_plain_certified", plain_roots.certified ? 1 : 0, "bool");
    add(search.name + "_stable_to_plain_ratio", contour_us / plain_us, "x");
    add(search.name + "_plain_roots_found", static_cast<double>(plain_roots.roots.size()), "roots");
    add(search.name + "_plain_roots_within_1e-10", agreeing_roots(plain_roots, contour_roots, 1e-10), "roots");
  }

  // ---- G(s) of the Fig. 4-1 arm over 10 000 points s = j omega, omega log-spaced in [0.01, 1000]
  // rad/s and nudged off the undamped eigenvalues: the work of benchmark.py's vectorised call
  {
    const std::vector<Sensor> sensors{{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::joint_rate, 1, 0.0, "rate"}};
    const std::vector<Actuator> actuators{{ActuatorKind::joint_torque, 1, 0.0, "torque"}};
    const Plant plant(fig41, sensors, actuators);
    constexpr int n = 10000;
    std::vector<complex> s(n);
    for (int k = 0; k < n; ++k)
      s[static_cast<std::size_t>(k)] = complex(0.0, std::pow(10.0, -2.0 + 5.0 * k / (n - 1)) * (1 + 1e-7));
    Settings g_settings = settings;
    g_settings.samples = std::max(3, settings.samples / 3);
    const double g_ms = 1e3 * median_seconds(g_settings, [&] {
      for (const complex& sk : s) {
        const auto g = transfer_function(plant, sk);
        do_not_optimize(g);
      }
    });
    add("g_fig41_10000_points", g_ms, "ms");
    add("g_fig41_per_point", 1e3 * g_ms / n, "us");
  }

  // ---- one design run of a shipped spec: time and iterations; the characteristic evaluations
  // of all its root searches (DesignSearchLog) and its time in det-times (the design's time over
  // one `det` of the Fig. 4-1 chain, characteristic_fig41, measured above in the same run: a
  // figure that does not depend on the machine), each with the searches seeded from the previous
  // iterate's roots (DesignSpec::seed_searches, the default) and from scratch; returns the spec
  // and the (seeded) result
  const auto time_design = [&](const std::string& name, const std::string& file, DesignResult<double>& result) {
    ArmSpec spec = load_spec(std::string(FLEXARM_EXAMPLES_DIR) + "/specs/" + file);
    Settings design_settings = settings;
    design_settings.samples = std::max(3, settings.samples / 3);
    DesignSpec unseeded = *spec.design;
    unseeded.seed_searches = false;
    DesignResult<double> scratch;
    const double design_ms = 1e3 * median_seconds(design_settings, [&] {
      result = design(spec.plant, *spec.design);
      do_not_optimize(result);
    });
    const double unseeded_ms = 1e3 * median_seconds(design_settings, [&] {
      scratch = design(spec.plant, unseeded);
      do_not_optimize(scratch);
    });
    DesignSearchLog seeded_log, unseeded_log;
    design(spec.plant, *spec.design, {}, &seeded_log);
    design(spec.plant, unseeded, {}, &unseeded_log);
    add(name, design_ms, "ms");
    add(name + "_iterations", static_cast<double>(result.iterations.size() - 1), "iterations");  // [0]: the start
    add(name + "_det_times", 1e6 * design_ms / stable_ns, "det-times");
    add(name + "_evaluations", static_cast<double>(seeded_log.evaluations()), "evaluations");
    add(name + "_searches", static_cast<double>(seeded_log.searches.size()), "searches");
    add(name + "_searches_certified", seeded_log.all_certified() ? 1 : 0, "bool");
    add(name + "_unseeded", unseeded_ms, "ms");
    add(name + "_unseeded_det_times", 1e6 * unseeded_ms / stable_ns, "det-times");
    add(name + "_unseeded_evaluations", static_cast<double>(unseeded_log.evaluations()), "evaluations");
    add(name + "_seeded_to_unseeded_evaluations", static_cast<double>(seeded_log.evaluations()) /
                                                      static_cast<double>(std::max(1L, unseeded_log.evaluations())),
        "x");
    return spec;
  };
  // a design line that reports a spec it cannot run and goes on with the others
  const auto design_line = [&](const std::string& name, const std::string& file) {
    try {
      DesignResult<double> result;
      time_design(name, file, result);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "flexarm_bench: %s skipped: %s\n", name.c_str(), e.what());
    }
  };

  // ---- Table 4-1 case 2 (flexible: 5 iterations)
  design_line("design_case2", "case2_flexible.json");

  // ---- the modes' readings (mode_readings) that the design loop checks before it iterates, at
  // the first root of case 2 (17 unknowns) and at the three-joint SI arm's fourth (35, complex):
  // the dense SVD that counts the modes against the band LU's inverse iteration of a root known
  // to be simple, and their largest difference (relative to the largest participation)
  {
    struct Readings {
      std::string name, file;
      std::size_t root;
    };
    for (const Readings& r : {Readings{"readings_case2", "case2_flexible.json", 1},
                              Readings{"readings_three_joint", "three_joint_space_arm.json", 3}}) {
      const ArmSpec spec = load_spec(std::string(FLEXARM_EXAMPLES_DIR) + "/specs/" + r.file);
      RootSearchOptions<double> options;
      options.count = static_cast<int>(r.root) + 2;
      const auto roots = find_eigenvalues(spec.plant, options);
      if (roots.roots.size() <= r.root) {
        std::fprintf(stderr, "flexarm_bench: %s skipped: %zu roots\n", r.name.c_str(), roots.roots.size());
        continue;
      }
      const complex l = roots.roots[r.root].value;
      ModeReadings<double> svd, band;
      const double svd_us = 1e6 * median_seconds(settings, [&] {
        svd = mode_readings(spec.plant, l);
        do_not_optimize(svd);
      });
      const double band_us = 1e6 * median_seconds(settings, [&] {
        band = mode_readings(spec.plant, l, /*simple=*/true);
        do_not_optimize(band);
      });
      if (svd.participation.cols() != 1) {  // not a simple root: the two routes do not compare
        std::fprintf(stderr, "flexarm_bench: %s skipped: %d modes at s\n", r.name.c_str(),
                     static_cast<int>(svd.participation.cols()));
        continue;
      }
      const double scale = std::max(svd.participation.cwiseAbs().maxCoeff(), 1e-300);
      add(r.name + "_svd", svd_us, "us");
      add(r.name + "_simple", band_us, "us");
      add(r.name + "_svd_det_times", 1e3 * svd_us / stable_ns, "det-times");
      add(r.name + "_simple_det_times", 1e3 * band_us / stable_ns, "det-times");
      add(r.name + "_simple_to_svd", band_us / svd_us, "x");
      add(r.name + "_difference", (svd.participation - band.participation).cwiseAbs().maxCoeff() / scale, "relative");
    }
  }

  // ---- exact time responses (issue 14): the case-2 design's closed loop (joint gains folded
  // into the chain) with the joint angle, the joint rate, the tip deflection and the root
  // bending moment as sensors, a unit torque step at the joint, 10 000 times over [0, 20] s;
  // 50 poles (25 pairs) and the remainder to order 2. The expansion (root search + contours)
  // and the evaluation on the grid are timed separately.
  try {
    const ArmSpec spec = load_spec(std::string(FLEXARM_EXAMPLES_DIR) + "/specs/case2_flexible.json");
    const DesignResult<double> result = design(spec.plant, *spec.design);
    if (!result.closed_loop) throw std::runtime_error("the design gave no closed loop: " + result.message);
    const Chain& loop = *result.closed_loop;
    const Plant plant(loop,
                      {{SensorKind::joint_angle, 1, 0.0, "angle"},
                       {SensorKind::joint_rate, 1, 0.0, "rate"},
                       {SensorKind::deflection, 2, 0.5, "tip"},
                       {SensorKind::moment, 0, 0.0, "root moment"}},
                      {{ActuatorKind::joint_torque, 1, 0.0, "torque"}});
    PoleExpansionOptions<double> options;
    options.count = 50;
    constexpr int n = 10000;
    std::vector<double> times(n);
    for (int k = 0; k < n; ++k) times[static_cast<std::size_t>(k)] = 20.0 * k / (n - 1);
    Settings slow = settings;
    slow.samples = std::max(3, settings.samples / 3);
    PoleExpansion<double> expansion;
    const double expansion_ms = 1e3 * median_seconds(slow, [&] {
      expansion = pole_expansion(plant, options);
      do_not_optimize(expansion);
    });
    const auto input = step_input<double>(0);
    TimeResponse<double> response;
    const double evaluation_ms = 1e3 * median_seconds(slow, [&] {
      response = time_response(expansion, input, times);
      do_not_optimize(response);
    });
    add("step_case2_50_poles_expansion", expansion_ms, "ms");
    add("step_case2_50_poles_expansion_evaluations", expansion.evaluations, "evaluations");
    add("step_case2_50_poles_poles_used", expansion.poles_used, "poles");
    add("step_case2_50_poles_certified", expansion.certified ? 1 : 0, "bool");
    add("step_case2_50_poles_10000_points", evaluation_ms, "ms");
    add("step_case2_50_poles_per_point", 1e3 * evaluation_ms / n, "us");
    add("step_case2_50_poles_angle_error_estimate", response.error_estimate(0), "rad");
    // the static value is 1 / (k + kp) of the joint (t = 20 s is 27 time constants of the -1.36 pair)
    const auto& j = loop.joint(1, "joint");
    add("step_case2_50_poles_angle_final_over_static", response.outputs(0, n - 1) * (j.stiffness + j.position_gain), "x");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flexarm_bench: step_case2_50_poles skipped: %s\n", e.what());
  }

  // ---- exact G(j omega) of a three-joint arm (issue 9): four 0.5 links, three actuated joints
  // with kp = 2, kv = 1 (damped: no pole on the axis), the three angles and the tip deflection
  // as sensors, the three torques as actuators (G is 4 x 3), 10 000 frequencies log-spaced in
  // [0.01, 1000] rad/s; one core, evaluations of the whole matrix per second
  {
    const RotaryJoint joint{0.0, 0.0, 2.0, 1.0, true};
    const Beam link{0.5, 1, 1};
    const Chain arm({link, joint, link, joint, link, joint, link}, Boundary::clamped, Boundary::free);
    const Plant plant(arm,
                      {{SensorKind::joint_angle, 1, 0.0, "angle 1"},
                       {SensorKind::joint_angle, 3, 0.0, "angle 2"},
                       {SensorKind::joint_angle, 5, 0.0, "angle 3"},
                       {SensorKind::deflection, 6, 0.5, "tip"}},
                      {{ActuatorKind::joint_torque, 1, 0.0, "torque 1"},
                       {ActuatorKind::joint_torque, 3, 0.0, "torque 2"},
                       {ActuatorKind::joint_torque, 5, 0.0, "torque 3"}});
    constexpr int n = 10000;
    std::vector<complex> s(n);
    for (int k = 0; k < n; ++k) s[static_cast<std::size_t>(k)] = complex(0.0, std::pow(10.0, -2.0 + 5.0 * k / (n - 1)));
    Settings g_settings = settings;
    g_settings.samples = std::max(3, settings.samples / 3);
    const double g_ms = 1e3 * median_seconds(g_settings, [&] {
      for (const complex& sk : s) {
        const auto g = transfer_function(plant, sk);
        do_not_optimize(g);
      }
    });
    add("g_three_joint_10000_frequencies", g_ms, "ms");
    add("g_three_joint_per_frequency", 1e3 * g_ms / n, "us");
    add("g_three_joint_evaluations_per_second", n / (1e-3 * g_ms), "1/s");
  }

  // ---- several inputs (issue 12): the shipped two-motor arm, whose gains cross the joints, so
  // every root search of its design runs on the bordered block determinant; one evaluation of
  // that determinant against the chain's compound characteristic at the same s
  {
    try {
      DesignResult<double> result;
      const ArmSpec spec = time_design("design_two_link", "two_link_two_motors.json", result);
      const Plant closed = spec.plant.with_output_feedback(result.gains);
      const complex s0(-0.3, 2.0);
      const double bordered_us = 1e6 * median_seconds(settings, [&] {
        const auto v = detail::closed_loop_determinant(closed, s0);
        do_not_optimize(v);
      });
      const double compound_us = 1e6 * median_seconds(settings, [&] {
        const auto v = characteristic_value(closed.chain(), s0);
        do_not_optimize(v);
      });
      add("characteristic_bordered_two_link", bordered_us, "us");
      add("characteristic_compound_two_link", compound_us, "us");
      add("characteristic_bordered_to_compound_ratio", bordered_us / compound_us, "x");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "flexarm_bench: design_two_link skipped: %s\n", e.what());
    }
  }

  // ---- fewer measurements than modes (issue 12): the shipped observer design on the joint angle
  // alone (model order 4), every root search on the compensator's bordered determinant
  design_line("design_observer_joint_angle", "observer_joint_angle.json");

  // ---- static output feedback from fewer sensors than states (issue 12, item 3b): the shipped
  // two-link design with three sensors for four states, the exact pole conditions solved by Newton
  design_line("design_static_three_sensors", "two_link_three_sensors.json");

  // ---- arms that look like real ones (issue 12, item 5): the three-joint space manipulator in SI
  // units (three motors and their rates: the exact pole conditions, m p = 9 >= n = 4) and the
  // two-link arm with root strain gauges (the observer route through rank-2 outputs)
  design_line("design_three_joint_space_arm", "three_joint_space_arm.json");
  design_line("design_two_link_strain_gauges", "two_link_strain_gauges.json");

  // ---- pole placement (issue 11): 40 modal states (20 cantilever pairs moved to damping 0.1)
  // with one input (closed form, certified without an eigen-solve) and two (KNV), the paper's
  // 2-state case, and Ackermann's formula on the 40 states; each with the achieved error by an
  // eigen-solve here and whether the placement says `converged`
  {
    struct Case {
      std::string name;
      Eigen::MatrixXcd a, b;
      std::vector<complex> poles;
    };
    std::vector<Case> cases(3);
    cases[0].name = "placement_modal_40x1";
    cantilever_model(20, 1, cases[0].a, cases[0].b, cases[0].poles);
    cases[1].name = "placement_modal_40x2";
    cantilever_model(20, 2, cases[1].a, cases[1].b, cases[1].poles);
    // the paper's 2-state case: the Fig. 4-1 arm's open-loop dominant pair, B fitted for the
    // joint torque (the first iteration of Table 4-2's flexible case), moved to -1.36 +- 1.36i
    cases[2].name = "placement_paper_2x1";
    {
      const std::vector<Sensor> sensors{{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::joint_rate, 1, 0.0, "rate"}};
      const std::vector<Actuator> actuators{{ActuatorKind::joint_torque, 1, 0.0, "torque"}};
      RootSearchOptions<double> options;
      options.count = 4;
      const auto roots = find_eigenvalues(fig41, options);
      Eigen::VectorXcd lambda(2);
      lambda << roots.roots.at(0).value, roots.roots.at(1).value;
      const auto model = build_modal_model(Plant(fig41, sensors, actuators), lambda);
      cases[2].a = model.A();
      cases[2].b = model.B;
      cases[2].poles = {{-1.36, 1.36}, {-1.36, -1.36}};
    }
    for (const auto& c : cases) {
      PolePlacement<double> result;
      const double us = 1e6 * median_seconds(settings, [&] {
        result = place_poles<double>(c.a, c.b, c.poles);
        do_not_optimize(result);
      });
      add(c.name, us, "us");
      add(c.name + "_error", placement_error(c.a, c.b, result.K, c.poles), "relative");
      add(c.name + "_own_error", result.pole_error, "relative");
      add(c.name + "_converged", result.status == Status::converged ? 1 : 0, "bool");
      add(c.name + "_sweeps", result.iterations, "sweeps");
      add(c.name + "_condition", result.condition, "x");
    }
    const Case& c = cases[0];
    PolePlacement<double> plain;
    const double us = 1e6 * median_seconds(settings, [&] {
      plain = ackermann<double>(c.a, Eigen::VectorXcd(c.b.col(0)), c.poles);
      do_not_optimize(plain);
    });
    add("ackermann_modal_40x1", us, "us");
    add("ackermann_modal_40x1_error", placement_error(c.a, c.b, plain.K, c.poles), "relative");
    add("ackermann_modal_40x1_converged", plain.status == Status::converged ? 1 : 0, "bool");
    add("ackermann_modal_40x1_controllability_condition", plain.condition, "x");
  }

  if (json) {
    std::printf("{\n");
    for (std::size_t i = 0; i < figures.size(); ++i)
      std::printf("  \"%s\": {\"value\": %.6g, \"unit\": \"%s\"}%s\n", figures[i].name.c_str(), figures[i].value,
                  figures[i].unit.c_str(), i + 1 < figures.size() ? "," : "");
    std::printf("}\n");
  } else {
    for (const auto& f : figures) std::printf("%s: %.6g %s\n", f.name.c_str(), f.value, f.unit.c_str());
  }
  return 0;
}
