// SPDX-License-Identifier: MIT
/// \file
/// \brief What the design loop is asked to achieve (sec. 4.1).
#pragma once

#include <vector>

#include "flexarm/modal/fit_options.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

template <class Scalar>
struct BasicDesignSpec {
  /// Desired poles of the modal model; a complex target stands for its conjugate too.
  std::vector<Complex<Scalar>> targets;
  int model_order = 2;           ///< states of the modal model (default: the dominant pair)
  Scalar tolerance = Scalar(1e-6);  ///< |true - target| for every dominant pole (the paper's 6 decimals)
  int max_iterations = 20;
  int check_modes = 8;           ///< closed-loop eigenvalues examined after convergence
  Scalar light_damping = Scalar(0.02);  ///< damping ratio below which a mode is flagged
  BasicFitOptions<Scalar> fit{};
};

using DesignSpec = BasicDesignSpec<double>;

}  // namespace flexarm
