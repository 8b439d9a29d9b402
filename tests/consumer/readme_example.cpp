// SPDX-License-Identifier: MIT
// The README's C++ snippet, verbatim between the markers (tests/python/test_readme.py checks
// that the README shows exactly these lines), compiled against the installed flexarm and run:
// it must design case 2 of Table 4-1 and meet its target.
#include <cmath>
#include <cstdio>
// README snippet begin
#include <flexarm/flexarm.hpp>
using namespace flexarm;

const Plant arm(Chain({Beam{0.5, 1.0, 1.0}, RotaryJoint{1e-6, 0.0, 0.0, 0.0, /*actuated=*/true}, Beam{0.5, 1.0, 1.0}},
                      Boundary::clamped, Boundary::free),
                {{SensorKind::joint_angle, 1}, {SensorKind::joint_rate, 1}}, {{ActuatorKind::joint_torque, 1}});
const auto roots = find_eigenvalues(arm.chain(), {/*count=*/10});  // 0.004899j, 9.8696j, ... certified
const auto result = design(arm, {/*targets=*/{{-1.36, 1.36}}});     // Table 4-1, case 2: 5 iterations
// README snippet end

int main() {
  const complex dominant = result.iterations.back().true_poles.back();
  std::printf("%s after %zu iterations: dominant pole %.6f%+.6fj, roots certified: %d\n", to_string(result.status),
              result.iterations.size() - 1, dominant.real(), dominant.imag(), roots.certified ? 1 : 0);
  // the paper's case 2 converges in 5 iterations to -1.36 + 1.36j (Table 4-2); 1e-6 is the
  // default DesignSpec::tolerance the loop stops at
  const bool ok = roots.certified && result.status == Status::converged && result.iterations.size() == 6 &&
                  std::abs(dominant - complex(-1.36, 1.36)) <= 1e-6;
  return ok ? 0 : 1;
}
