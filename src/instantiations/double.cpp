// SPDX-License-Identifier: MIT
// libflexarm: every template of flexarm/design/extern_templates.hpp for double, in one translation
// unit. One, not one per list: the lists share Eigen's SVD, eigen-solvers and LU for complex
// dynamic matrices, which each translation unit would instantiate again (split in five, the
// sources took 1.7 times the CPU time of this one).
#include "flexarm/flexarm.hpp"

#ifndef FLEXARM_COMPILED_LIBRARY
#error "libflexarm's sources are compiled with FLEXARM_COMPILED_LIBRARY (see CMakeLists.txt)"
#endif

namespace flexarm {
FLEXARM_TEMPLATES_ALL(template, double)
}  // namespace flexarm
