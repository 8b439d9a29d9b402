# A downstream project: proves that an installed flexarm is found and usable.
cmake_minimum_required(VERSION 3.16)
project(flexarm_consumer LANGUAGES CXX)
find_package(flexarm 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE flexarm::flexarm flexarm::io)
add_executable(readme_example readme_example.cpp)
target_link_libraries(readme_example PRIVATE flexarm::flexarm)
