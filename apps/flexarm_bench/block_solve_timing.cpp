// SPDX-License-Identifier: MIT
/// \file
/// \brief Timing of the block boundary-value solve (not a test, not built by CMake): G(s) of the
/// Fig. 4-1 chain over 10 000 points and mode_shape for its first 10 modes, the median of
/// repeated sweeps. With a file argument it also writes G(s) (17 digits), so that two builds
/// (dense and banded LU) can be compared point by point.
///
///   nice g++ -std=c++17 -O2 -DNDEBUG -Iinclude -isystem /usr/include/eigen3
///       apps/flexarm_bench/block_solve_timing.cpp -o block_solve_timing && ./block_solve_timing [g.txt]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "flexarm/roots/search.hpp"

namespace {

using Clock = std::chrono::steady_clock;

template <class F>
double median_seconds(int repeats, F&& run) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    run();
    times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace flexarm;
  const Chain fig41({Beam{0.5, 1, 1}, RotaryJoint{1e-6, 0, 0, 0, true}, Beam{0.5, 1, 1}}, Boundary::clamped,
                    Boundary::free);
  const std::vector<Sensor> sensors{{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::joint_rate, 1, 0.0, "rate"}};
  const std::vector<Actuator> actuators{{ActuatorKind::joint_torque, 1, 0.0, "torque"}};
  constexpr int n = 10000;
  std::vector<complex> s(n);
  for (int k = 0; k < n; ++k)
    s[static_cast<std::size_t>(k)] = complex(0.0, std::pow(10.0, -2.0 + 5.0 * k / (n - 1)) * (1 + 1e-7));

  std::vector<ComplexMatrix<double>> g(n);
  const double g_seconds = median_seconds(7, [&] {
    for (std::size_t k = 0; k < s.size(); ++k) g[k] = transfer_function(fig41, sensors, actuators, s[k]);
  });
  std::printf("G(s), 10000 points: %.1f ms (%.2f us per point), median of 7 sweeps\n", 1e3 * g_seconds, 1e6 * g_seconds / n);

  RootSearchOptions<double> options;
  options.count = 20;
  const auto roots = find_eigenvalues(fig41, options);
  std::vector<complex> modes;
  for (const auto& r : roots.roots)
    if (r.value.imag() > 0 && modes.size() < 10) modes.push_back(r.value);
  double worst_residual = 0;
  constexpr int sweeps_per_sample = 50;
  const double mode_seconds = median_seconds(7, [&] {
    for (int r = 0; r < sweeps_per_sample; ++r)
      for (const complex& lambda : modes) worst_residual = std::max(worst_residual, mode_shape(fig41, lambda).residual);
  });
  const double sweep_us = 1e6 * mode_seconds / sweeps_per_sample;
  std::printf("mode_shape, first %zu modes: %.1f us per sweep (%.2f us per mode), median of 7; worst residual %.2e\n",
              modes.size(), sweep_us, sweep_us / static_cast<double>(modes.size()), worst_residual);

  if (argc > 1) {
    std::FILE* out = std::fopen(argv[1], "w");
    if (!out) return 1;
    for (const auto& gk : g)
      std::fprintf(out, "%.17g %.17g %.17g %.17g\n", gk(0, 0).real(), gk(0, 0).imag(), gk(1, 0).real(), gk(1, 0).imag());
    for (const complex& lambda : modes) {
      const auto shape = mode_shape(fig41, lambda);
      std::fprintf(out, "mode %.17g %.17g %.17g\n", shape.samples.back().state(kMinusW).real(),
                   shape.samples.back().state(kMinusW).imag(), shape.residual);
    }
    std::fclose(out);
  }
  return 0;
}
