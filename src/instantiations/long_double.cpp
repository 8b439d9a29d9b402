// SPDX-License-Identifier: MIT
// libflexarm: the chain, the root search and the exact responses for long double (the lists
// FLEXARM_TEMPLATES_ROOTS and FLEXARM_TEMPLATES_RESPONSE of flexarm/design/extern_templates.hpp).
// The modal model, the placement and the design loop are not instantiated for long double:
// they would add about 200 s of CPU time to every build of the library for a scalar that the
// design is not run in; they stay header-only (instantiated where used) for long double.
#include "flexarm/flexarm.hpp"

#ifndef FLEXARM_COMPILED_LIBRARY
#error "libflexarm's sources are compiled with FLEXARM_COMPILED_LIBRARY (see CMakeLists.txt)"
#endif

namespace flexarm {
FLEXARM_TEMPLATES_ROOTS(template, long double)
FLEXARM_TEMPLATES_RESPONSE(template, long double)
}  // namespace flexarm
