# Examples: one small, readable program per feature; each also runs as a test.
set(SSM3_EXAMPLES layered_box read_mesh_and_print_quality write_OpenFOAM_case mesh_gallery_case_with_tetrahedra
                 per_patch_layers mesh_stl_with_named_solids mesh_with_tetrahedra_only)
if(SSM3_HAS_CGNS)
  list(APPEND SSM3_EXAMPLES write_cgns)
endif()
# Command-line arguments of an example's test run, if it takes any.
set(SSM3_EXAMPLE_ARGUMENTS_read_mesh_and_print_quality ${CMAKE_CURRENT_SOURCE_DIR}/data/gmsh_hybrid_box.msh)
set(SSM3_EXAMPLE_ARGUMENTS_mesh_stl_with_named_solids ${CMAKE_CURRENT_SOURCE_DIR}/data/box_with_cylinder.stl)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
foreach(ex ${SSM3_EXAMPLES})
  add_executable(${ex} ${ex}.cpp)
  target_link_libraries(${ex} PRIVATE CGAL::Semistructured_mesh_3 ssm3_build_settings)
  if(SSM3_BUILD_TESTING)
    add_test(NAME example_${ex} COMMAND ${ex} ${SSM3_EXAMPLE_ARGUMENTS_${ex}} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
    set_tests_properties(example_${ex} PROPERTIES LABELS "example")
  endif()
endforeach()
