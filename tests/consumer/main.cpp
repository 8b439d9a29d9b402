// SPDX-License-Identifier: MIT
// Consumer of an installed flexarm: the cantilever's first eigenvalue, beta L = 1.87510407.
#include <cmath>
#include <cstdio>
#include <flexarm/flexarm.hpp>

int main() {
  using namespace flexarm;
  const Chain arm({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free);
  RootSearchOptions<double> options;
  options.count = 2;
  const auto roots = find_eigenvalues(arm, options);
  const double omega = std::abs(roots.roots.at(0).value);
  const double expected = 1.8751040687119611 * 1.8751040687119611;  // (beta L)^2 sqrt(EI/mu)/L^2
  std::printf("first eigenvalue %.12f (expected %.12f)\n", omega, expected);
  // 1e-13: the closed-form bound of the suite (a simple root is accurate to a few eps, from the
  // conditioning of D; tests/chain/closed_forms.test.cpp), a margin of ~100 over what is reached
  return std::abs(omega - expected) <= 1e-13 * expected ? 0 : 1;
}
