// SPDX-License-Identifier: MIT
/// \file
/// \brief A real root of a real function on a sign-changing bracket (Illinois false position).
#pragma once

#include <algorithm>
#include <cmath>

#include "flexarm/errors.hpp"

namespace flexarm {

/// The result of bracketed_root: the root, how it ended, and the function evaluations spent.
template <class Scalar>
struct BracketedRoot {
  Scalar root = 0;
  /// converged: f(root) == 0 or the bracket is narrower than the tolerance;
  /// max_iterations: the iteration limit came first (root is the last iterate)
  Status status = Status::max_iterations;
  /// steps that narrowed the bracket (the evaluation that met the stopping rule is not counted)
  int iterations = 0;
};

/// \brief Illinois false position on a bracket [lo, hi] with f(lo) and f(hi) of opposite
/// signs (either way round).
///
/// Each step takes the false-position point (bisection when it is not strictly inside) and
/// halves the retained end's value when the same end is kept twice, so convergence is
/// superlinear even where f is convex over the bracket.
/// \param f a real function of a real variable, continuous on the bracket
/// \param lo, hi the bracket (units of x); flo = f(lo), fhi = f(hi) of opposite signs
/// \param tolerance the iteration stops when the bracket is narrower than this (absolute, in x)
/// \param max_iterations the most evaluations of f
/// \return the root with its Status and the steps spent
template <class Scalar, class F>
BracketedRoot<Scalar> bracketed_root(F&& f, Scalar lo, Scalar hi, Scalar flo, Scalar fhi, Scalar tolerance,
                                     int max_iterations) {
  using std::abs;
  BracketedRoot<Scalar> out;
  int side = 0;
  Scalar x = lo;
  for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations) {
    x = (lo * fhi - hi * flo) / (fhi - flo);
    // fall back to bisection if the false-position point is not strictly inside
    if (!(x > std::min(lo, hi) && x < std::max(lo, hi))) x = (lo + hi) / 2;
    const Scalar fx = f(x);
    if (fx == Scalar(0) || abs(hi - lo) <= tolerance) {
      out.root = x;
      out.status = Status::converged;
      return out;
    }
    if ((fx < 0) == (flo < 0)) {
      lo = x;
      flo = fx;
      if (side == -1) fhi /= 2;
      side = -1;
    } else {
      hi = x;
      fhi = fx;
      if (side == 1) flo /= 2;
      side = 1;
    }
  }
  out.root = x;
  return out;
}

}  // namespace flexarm
