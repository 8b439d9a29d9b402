// SPDX-License-Identifier: MIT
// The finite-element reference model of fe_model.hpp, compiled once for the whole test
// executable: the instantiations that the header declares `extern template`.
#include "support/fe_model.hpp"

namespace flexarm_test {
FLEXARM_TEST_FE_ASSEMBLY(template, double)
FLEXARM_TEST_FE_ASSEMBLY(template, long double)
FLEXARM_TEST_FE_EIGENVALUES(template, double)
}  // namespace flexarm_test
