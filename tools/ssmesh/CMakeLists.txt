# ssmesh: the command-line program (DESIGN.md). Few translation units: each
# subcommand in its own file, so a change recompiles only what it touches.
add_executable(ssmesh ssmesh.cpp command_demo.cpp command_check.cpp)
target_link_libraries(ssmesh PRIVATE CGAL::Semistructured_mesh_3 ssm3_build_settings)
install(TARGETS ssmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
