// SPDX-License-Identifier: MIT
/// \file
/// \brief The templates that the compiled library (flexarm::flexarm, libflexarm) instantiates
/// for double (all of them) and long double (the chain, the root search and the responses),
/// declared `extern template` so that a user's translation unit links them instead of
/// instantiating them again.
///
/// The design loop, the placement, the modal fit and the root search are nearly all of a
/// user's compile time (Eigen's SVD and eigen-solvers for complex dynamic matrices, once per
/// translation unit). Linked against flexarm::flexarm (which defines FLEXARM_COMPILED_LIBRARY),
/// a file that calls `design` compiles in seconds. With flexarm::headers (header-only, no
/// FLEXARM_COMPILED_LIBRARY) or another scalar, nothing here is active and the templates are
/// instantiated as usual. Included at the end of flexarm/flexarm.hpp.
///
/// The lists are written once, as macros over the prefix (`extern template` here, `template`
/// in the library's sources src/instantiations/*.cpp) and the scalar, so the declarations and
/// the definitions cannot drift apart. Functions are named through decltype(f<S>): the
/// signature is the template's own. The lists are used inside namespace flexarm.
#pragma once

#include "flexarm/chain/chain.hpp"
#include "flexarm/chain/characteristic.hpp"
#include "flexarm/control/pole_placement.hpp"
#include "flexarm/design/design_loop.hpp"
#include "flexarm/design/exact_joint_gains.hpp"
#include "flexarm/design/verdict.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/plant/plant_characteristic.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "flexarm/roots/search.hpp"

#define FLEXARM_DETAIL_FUNCTION(prefix, name, S) prefix decltype(name<S>) name<S>;

/// The chain, its characteristic function and the eigenvalue search (overloaded names, for the
/// chain and the plant, are declared with their signatures).
#define FLEXARM_TEMPLATES_ROOTS(prefix, S)                                      \
  prefix class BasicChain<S>;                                                   \
  prefix class BasicPlant<S>;                                                   \
  FLEXARM_DETAIL_FUNCTION(prefix, chain_transfer_matrix, S)                     \
  prefix CharacteristicValue<S> characteristic<S>(const BasicChain<S>&, const Complex<S>&);              \
  prefix CharacteristicValue<S> characteristic<S>(const BasicPlant<S>&, const Complex<S>&);              \
  FLEXARM_DETAIL_FUNCTION(prefix, plain_determinant, S)                         \
  prefix RootSet<S> find_eigenvalues<S>(const BasicChain<S>&, const RootSearchOptions<S>&);              \
  prefix RootSet<S> find_eigenvalues<S>(const BasicPlant<S>&, const RootSearchOptions<S>&);

/// The exact responses: G(s), mode shapes and the sensors' mode readings.
#define FLEXARM_TEMPLATES_RESPONSE(prefix, S)                                   \
  FLEXARM_DETAIL_FUNCTION(prefix, detail::try_transfer_function, S)             \
  FLEXARM_DETAIL_FUNCTION(prefix, transfer_function, S)                         \
  FLEXARM_DETAIL_FUNCTION(prefix, mode_shape, S)                                \
  FLEXARM_DETAIL_FUNCTION(prefix, mode_outputs, S)

/// The modal model.
#define FLEXARM_TEMPLATES_MODAL(prefix, S)                                      \
  prefix struct ModalModel<S>;                                                  \
  FLEXARM_DETAIL_FUNCTION(prefix, build_modal_model, S)

/// Pole placement.
#define FLEXARM_TEMPLATES_PLACEMENT(prefix, S)                                  \
  FLEXARM_DETAIL_FUNCTION(prefix, place_poles_single_input, S)                  \
  FLEXARM_DETAIL_FUNCTION(prefix, place_poles, S)                               \
  FLEXARM_DETAIL_FUNCTION(prefix, ackermann, S)

/// The design loop, the exact one-joint design and the verdict.
#define FLEXARM_TEMPLATES_DESIGN(prefix, S)                                     \
  FLEXARM_DETAIL_FUNCTION(prefix, judge_closed_loop, S)                         \
  FLEXARM_DETAIL_FUNCTION(prefix, exact_joint_gains, S)                         \
  FLEXARM_DETAIL_FUNCTION(prefix, design, S)

/// Every list, for one scalar.
#define FLEXARM_TEMPLATES_ALL(prefix, S) \
  FLEXARM_TEMPLATES_ROOTS(prefix, S)     \
  FLEXARM_TEMPLATES_RESPONSE(prefix, S)  \
  FLEXARM_TEMPLATES_MODAL(prefix, S)     \
  FLEXARM_TEMPLATES_PLACEMENT(prefix, S) \
  FLEXARM_TEMPLATES_DESIGN(prefix, S)

// FLEXARM_NO_EXTERN_TEMPLATES: instantiate in this translation unit even when linked against
// the library (for example to let the optimiser inline across the library's functions).
#if defined(FLEXARM_COMPILED_LIBRARY) && !defined(FLEXARM_NO_EXTERN_TEMPLATES)
namespace flexarm {
FLEXARM_TEMPLATES_ALL(extern template, double)
// long double: the chain, the search and the responses only (src/instantiations/long_double.cpp)
FLEXARM_TEMPLATES_ROOTS(extern template, long double)
FLEXARM_TEMPLATES_RESPONSE(extern template, long double)
}  // namespace flexarm
#endif
