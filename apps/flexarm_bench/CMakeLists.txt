# flexarm_bench: cost of the characteristic function and of the eigenvalue search.
add_executable(flexarm_bench main.cpp)
target_link_libraries(flexarm_bench PRIVATE flexarm::flexarm)
flexarm_project_warnings(flexarm_bench)
