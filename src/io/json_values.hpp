// SPDX-License-Identifier: MIT
/// \file
/// \brief How numbers and complex values are written in every JSON document of flexarm::io
/// (private to src/io): one definition for specs and reports.
#pragma once

#include <cmath>

#include "flexarm/types.hpp"

namespace flexarm::io_detail {

/// A double, or null when it is not finite (nlohmann would write null anyway; explicit so that
/// the schema can say so).
template <class J>
J number(double x) {
  return std::isfinite(x) ? J(x) : J(nullptr);
}

/// A complex value as the array [re, im].
template <class J>
J complex_json(const complex& z) {
  J j = J::array();
  j.push_back(number<J>(z.real()));
  j.push_back(number<J>(z.imag()));
  return j;
}

}  // namespace flexarm::io_detail
