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
#include "flexarm/roots/search.hpp"
#include "flexarm/response/ports.hpp"
