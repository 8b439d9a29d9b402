// SPDX-License-Identifier: MIT
#include "flexarm/roots/bracketed_root.hpp"  // first: the header compiles on its own

#include <catch2/catch.hpp>
#include <cmath>

using namespace flexarm;

TEST_CASE("bracketed_root finds the closed-form root of a convex function", "[roots][bracketed_root]") {
  // x^3 - 2 on [1, 2]: convex, the case where plain false position keeps one end for ever
  auto f = [](double x) { return x * x * x - 2.0; };
  const auto r = bracketed_root<double>(f, 1.0, 2.0, f(1.0), f(2.0), 1e-14, 200);
  REQUIRE(r.status == Status::converged);
  // 1e-13: the bracket is narrower than 1e-14 when it stops, and the root lies inside it
  CHECK(std::abs(r.root - std::cbrt(2.0)) <= 1e-13);
  // Illinois is superlinear: far fewer steps than the ~47 of bisection to 1e-14
  CHECK(r.iterations < 30);
  // the bracket may be given the other way round (f(lo) > 0 > f(hi))
  auto g = [&](double x) { return -f(x); };
  const auto s = bracketed_root<double>(g, 1.0, 2.0, g(1.0), g(2.0), 1e-14, 200);
  REQUIRE(s.status == Status::converged);
  CHECK(std::abs(s.root - std::cbrt(2.0)) <= 1e-13);
}

TEST_CASE("bracketed_root reports the iteration limit as a status", "[roots][bracketed_root]") {
  auto f = [](double x) { return std::exp(x) - 3.0; };
  const auto r = bracketed_root<double>(f, 0.0, 2.0, f(0.0), f(2.0), 1e-15, 2);
  CHECK(r.status == Status::max_iterations);
  CHECK(r.iterations == 2);
  CHECK(r.root > 0.0);
  CHECK(r.root < 2.0);  // still inside the bracket
}
