// SPDX-License-Identifier: MIT
// Consumer of flexarm::headers (header-only, no libflexarm): every template is instantiated here,
// for a scalar the library is not needed for. The cantilever's first eigenvalue in long double.
#include <cmath>
#include <cstdio>
#include <flexarm/flexarm.hpp>

#ifdef FLEXARM_COMPILED_LIBRARY
#error "flexarm::headers must not turn on libflexarm's extern templates"
#endif

int main() {
  using namespace flexarm;
  using LD = long double;
  const BasicChain<LD> arm({BasicBeam<LD>{1.0L, 1.0L, 1.0L}}, Boundary::clamped, Boundary::free);
  RootSearchOptions<LD> options;
  options.count = 2;
  const auto roots = find_eigenvalues(arm, options);
  const LD omega = std::abs(roots.roots.at(0).value);
  const LD beta = 1.875104068711961166445308241078214L;  // first root of cos b cosh b = -1
  const LD expected = beta * beta;                         // (beta L)^2 sqrt(EI/mu)/L^2
  std::printf("first eigenvalue in long double %.15Lf (expected %.15Lf)\n", omega, expected);
  // 1e-13 relative, as tests/consumer/main.cpp in double: the long double search only has to
  // be at least as accurate (its own bound in tests/chain/characteristic.test.cpp is tighter)
  return std::abs(omega - expected) <= 1e-13L * expected ? 0 : 1;
}
