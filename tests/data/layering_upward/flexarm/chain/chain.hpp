// A chain header that includes the design loop: the upward edge check_layering.py must reject.
#pragma once
#include "flexarm/design/loop.hpp"
