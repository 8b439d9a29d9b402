// SPDX-License-Identifier: MIT
// The sizing spec header compiles on its own and pulls in json_fwd.hpp only (this file includes
// nothing before it, so the parser's include guard tells).
#include "flexarm/io/sizing_spec.hpp"

#ifdef INCLUDE_NLOHMANN_JSON_HPP_
#error "flexarm/io/sizing_spec.hpp includes <nlohmann/json.hpp>; include <nlohmann/json_fwd.hpp> instead"
#endif

#include <catch2/catch.hpp>

TEST_CASE("the sizing spec header includes only json_fwd.hpp", "[sizing][io][headers]") {
#ifdef INCLUDE_NLOHMANN_JSON_FWD_HPP_
  SUCCEED("json_fwd.hpp only");
#else
  FAIL("json_fwd.hpp was expected (the header declares to_json overloads)");
#endif
}
