# Benchmarks: long runs that measure, kept out of the test suite. Every
# *.cpp here is one program (bin/<name>), run by hand; each prints a table.
file(GLOB SSM3_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${SSM3_BENCHMARK_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE CGAL::Semistructured_mesh_3 ssm3_build_settings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endforeach()
# fill_vs_peers (the driver of fill_vs_peers.py) builds the fronts of the fill tests.
if(TARGET fill_vs_peers)
  target_include_directories(fill_vs_peers PRIVATE ${PROJECT_SOURCE_DIR}/test/Semistructured_mesh_3/include)
endif()
