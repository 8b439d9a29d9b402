add_executable(flexarm_design
  flexarm_design/main.cpp)
target_link_libraries(flexarm_design PRIVATE flexarm::io)
flexarm_project_warnings(flexarm_design)
install(TARGETS flexarm_design RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
