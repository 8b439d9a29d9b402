// SPDX-License-Identifier: MIT
// libflexarm: every template of flexarm/design/extern_templates.hpp for double, in one translation
// unit. One, not one per list: the lists share Eigen's SVD, eigen-solvers and LU for complex
// dynamic matrices, which each translation unit would instantiate again (at -O2: 156 s of CPU
// for this file; the modal model, the placement and the design loop in three files, 204 s).
#include "flexarm/flexarm.hpp"

#ifndef FLEXARM_COMPILED_LIBRARY
#error "libflexarm's sources are compiled with FLEXARM_COMPILED_LIBRARY (see CMakeLists.txt)"
#endif

namespace flexarm {
FLEXARM_TEMPLATES_ALL(template, double)
}  // namespace flexarm
