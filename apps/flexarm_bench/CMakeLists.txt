# flexarm_bench: cost of the characteristic function, the eigenvalue search, G(s) and a design run.
add_executable(flexarm_bench main.cpp)
target_link_libraries(flexarm_bench PRIVATE flexarm::flexarm flexarm::io)
# the design figure runs the shipped spec examples/specs/case2_flexible.json
target_compile_definitions(flexarm_bench PRIVATE FLEXARM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
flexarm_project_warnings(flexarm_bench)
flexarm_use_library(flexarm_bench)
