# flexarm_design: one executable, one source file per subcommand.
add_executable(flexarm_design
  flexarm_design/main.cpp
  flexarm_design/cli_common.cpp
  flexarm_design/analyze_command.cpp
  flexarm_design/design_command.cpp
  flexarm_design/sizing_command.cpp
  flexarm_design/robustness_command.cpp
  flexarm_design/response_common.cpp
  flexarm_design/response_command.cpp
  flexarm_design/simulate_command.cpp)
target_link_libraries(flexarm_design PRIVATE flexarm::io)
target_compile_definitions(flexarm_design PRIVATE FLEXARM_VERSION="${PROJECT_VERSION}")
flexarm_project_warnings(flexarm_design)
# the design loop and the analysis come from libflexarm (through flexarm::io), not from each file
flexarm_use_library(flexarm_design <nlohmann/json.hpp>)
install(TARGETS flexarm_design RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_subdirectory(flexarm_bench)
