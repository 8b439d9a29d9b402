# A downstream project: proves that an installed flexarm is found and usable, through each of
# its targets: flexarm::flexarm (libflexarm, static), flexarm::shared (libflexarm.so) and
# flexarm::headers (header-only).
cmake_minimum_required(VERSION 3.16)
project(flexarm_consumer LANGUAGES CXX)
find_package(flexarm 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE flexarm::flexarm flexarm::io)
# the README's snippet against the compiled library: its design() and find_eigenvalues() are
# linked, not instantiated (run_consumer_test.cmake checks the object file)
add_executable(readme_example readme_example.cpp)
target_link_libraries(readme_example PRIVATE flexarm::flexarm)
if(TARGET flexarm::shared)  # not when flexarm was built with FLEXARM_BUILD_LIBRARY=OFF
  add_executable(readme_example_shared readme_example.cpp)
  target_link_libraries(readme_example_shared PRIVATE flexarm::shared)
endif()
# header-only, in a scalar of its own
add_executable(headers_only headers_only.cpp)
target_link_libraries(headers_only PRIVATE flexarm::headers)
