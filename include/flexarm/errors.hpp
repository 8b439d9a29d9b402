// SPDX-License-Identifier: MIT
/// \file
/// \brief The error type for bad input, a check macro, and Status for non-convergence.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace flexarm {

/// Thrown for malformed or non-physical input. The message names the offending field
/// (a JSON pointer such as "/chain/2/EI" when the input came from a spec).
class invalid_argument : public std::invalid_argument {
 public:
  explicit invalid_argument(const std::string& what) : std::invalid_argument(what) {}
};

/// Thrown where a function is asked for its value at one of its poles: the exact transfer
/// function G(s) at an eigenvalue of the chain (to working precision). A numerical fact about
/// the point, not malformed input, so it is not an invalid_argument; algorithms that sample G
/// use the non-throwing form and move the point instead.
class pole_error : public std::domain_error {
 public:
  explicit pole_error(const std::string& what) : std::domain_error(what) {}
};

/// Outcome of an iterative algorithm. Non-convergence is reported, never thrown.
enum class Status {
  converged,        ///< the stopping rule was met
  max_iterations,   ///< the iteration limit was reached first
  diverged,         ///< the iterates grew or left the region of validity
  stalled,          ///< no further progress was possible (e.g. a singular step)
  failed            ///< a numerical breakdown (non-finite values)
};

inline const char* to_string(Status s) {
  switch (s) {
    case Status::converged: return "converged";
    case Status::max_iterations: return "max_iterations";
    case Status::diverged: return "diverged";
    case Status::stalled: return "stalled";
    case Status::failed: return "failed";
  }
  return "unknown";
}

namespace detail {
template <class T>
bool is_finite(const T& x) {
  using std::isfinite;
  return isfinite(x);
}
}  // namespace detail

/// Throws flexarm::invalid_argument("<field>: <message>") unless cond holds.
#define FLEXARM_CHECK(cond, field, message)                                  \
  do {                                                                       \
    if (!(cond)) {                                                           \
      std::ostringstream flexarm_check_stream_;                              \
      flexarm_check_stream_ << (field) << ": " << message;                   \
      throw ::flexarm::invalid_argument(flexarm_check_stream_.str());        \
    }                                                                        \
  } while (false)

/// Checks that a parameter is finite and > 0.
template <class T>
void check_positive(const T& value, const std::string& field) {
  FLEXARM_CHECK(detail::is_finite(value), field, "must be a finite number");
  FLEXARM_CHECK(value > T(0), field, "must be positive");
}
/// Checks that a parameter is finite and >= 0.
template <class T>
void check_nonnegative(const T& value, const std::string& field) {
  FLEXARM_CHECK(detail::is_finite(value), field, "must be a finite number");
  FLEXARM_CHECK(value >= T(0), field, "must be non-negative");
}
/// Checks that a parameter is finite.
template <class T>
void check_finite(const T& value, const std::string& field) {
  FLEXARM_CHECK(detail::is_finite(value), field, "must be a finite number");
}

}  // namespace flexarm
