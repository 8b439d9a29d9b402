// SPDX-License-Identifier: MIT
/// \file
/// \brief Umbrella header of the numerical core.
#pragma once

#include "flexarm/types.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/elements/element.hpp"
#include "flexarm/chain/boundary.hpp"
#include "flexarm/chain/chain.hpp"
#include "flexarm/chain/characteristic.hpp"
#include "flexarm/roots/muller.hpp"
#include "flexarm/roots/argument_principle.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/search.hpp"
#include "flexarm/plant/ports.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/plant/plant_characteristic.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "flexarm/response/time_response.hpp"
#include "flexarm/modes/mode_shape.hpp"
#include "flexarm/modal/fit_options.hpp"
#include "flexarm/modal/modal_model.hpp"
#include "flexarm/control/pole_placement.hpp"
#include "flexarm/design/design_spec.hpp"
#include "flexarm/design/design_loop.hpp"
#include "flexarm/design/design_summary.hpp"
#include "flexarm/design/robustness.hpp"
#include "flexarm/analysis/analysis.hpp"

// Linked against the compiled library (flexarm::flexarm): the heavy templates for double and
// long double come from libflexarm, not from this translation unit.
#include "flexarm/design/extern_templates.hpp"
