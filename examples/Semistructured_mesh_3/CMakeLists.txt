# Examples: one small, readable program per feature.
set(SSM3_EXAMPLES layered_box)
foreach(ex ${SSM3_EXAMPLES})
  add_executable(${ex} ${ex}.cpp)
  target_link_libraries(${ex} PRIVATE CGAL::Semistructured_mesh_3 ssm3_build_settings)
endforeach()
