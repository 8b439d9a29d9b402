# flexarm_use_library(target [headers...]): the target's translation units see the `extern
# template` declarations of libflexarm (flexarm/design/extern_templates.hpp) whatever flexarm
# headers they include, so that they link the design loop, the placement, the modal fit and the
# root search from the library instead of instantiating them again. Done with a precompiled header
# (which the compiler includes first in every file of the target): `headers` (third-party
# headers the target's files include, such as pybind11's) go into it before flexarm's.
# Nothing is done when the library is not built (FLEXARM_BUILD_LIBRARY=OFF: header-only).
function(flexarm_use_library target)
  if(FLEXARM_BUILD_LIBRARY AND FLEXARM_LIBRARY_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN} <flexarm/design/extern_templates.hpp>)
  endif()
endfunction()
