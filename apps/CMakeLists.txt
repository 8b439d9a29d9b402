# flexarm_design: one executable, one source file per subcommand. The design and sizing
# subcommands are added when their sources exist; a missing one answers "not available".
set(FLEXARM_DESIGN_SOURCES
  flexarm_design/main.cpp
  flexarm_design/cli_common.cpp
  flexarm_design/analyze_command.cpp)
set(FLEXARM_DESIGN_DEFINITIONS FLEXARM_VERSION="${PROJECT_VERSION}")
foreach(command design sizing)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/flexarm_design/${command}_command.cpp)
    list(APPEND FLEXARM_DESIGN_SOURCES flexarm_design/${command}_command.cpp)
    string(TOUPPER ${command} upper)
    list(APPEND FLEXARM_DESIGN_DEFINITIONS FLEXARM_HAVE_${upper}_COMMAND=1)
  endif()
endforeach()
# re-run the configure step when a command source appears (the directory's time stamp changes)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flexarm_design)

add_executable(flexarm_design ${FLEXARM_DESIGN_SOURCES})
target_link_libraries(flexarm_design PRIVATE flexarm::io)
target_compile_definitions(flexarm_design PRIVATE ${FLEXARM_DESIGN_DEFINITIONS})
flexarm_project_warnings(flexarm_design)
install(TARGETS flexarm_design RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/flexarm_bench/CMakeLists.txt)
  add_subdirectory(flexarm_bench)
endif()
