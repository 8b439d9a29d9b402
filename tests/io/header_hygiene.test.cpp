// SPDX-License-Identifier: MIT
// The public I/O headers must not pull in the JSON parser (json_fwd.hpp only): this file
// includes nothing else, so the parser's include guard tells whether they did.
#include "flexarm/io/report.hpp"
#include "flexarm/io/spec.hpp"

#ifdef INCLUDE_NLOHMANN_JSON_HPP_
#error "flexarm/io headers include <nlohmann/json.hpp>; include <nlohmann/json_fwd.hpp> instead"
#endif

#include <catch2/catch.hpp>

TEST_CASE("the public I/O headers include only json_fwd.hpp", "[io][headers]") {
#ifdef INCLUDE_NLOHMANN_JSON_FWD_HPP_
  SUCCEED("json_fwd.hpp only");
#else
  FAIL("json_fwd.hpp was expected (the headers declare to_json overloads)");
#endif
}
