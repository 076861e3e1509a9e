# ssmesh: the command-line program (the manual's pipeline page). Few translation units: each
# subcommand in its own file, so a change recompiles only what it touches.
file(GLOB SSMESH_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/command_*.cpp)
add_executable(ssmesh ssmesh.cpp input_surface.cpp ${SSMESH_COMMANDS})
target_link_libraries(ssmesh PRIVATE CGAL::Semistructured_mesh_3 CGAL::Semistructured_mesh_3_CAD ssm3_build_settings)
install(TARGETS ssmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
