# Tests of Semistructured_mesh_3 (GoogleTest, run by ctest).
# One executable per file; keep them few: CGAL templates compile slowly.
# Without GoogleTest (scripts/run_demo.sh installs only what the mesher needs)
# the tests are left out and said so; scripts/run_tests.sh installs it.
find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(STATUS "GoogleTest not found (Debian: libgtest-dev): the tests are not built")
  return()
endif()
include(GoogleTest)

# Outside tools the tests use to read our files back (found, or the test skips).
find_program(SSM3_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SSM3_GMSH gmsh)
find_program(SSM3_GMSHTOFOAM gmshToFoam)
find_program(SSM3_CHECKMESH checkMesh)
find_program(SSM3_CGNSCHECK cgnscheck)

# ssm3_add_test(NAME [SANITIZE] [LABELS l...]): test/Semistructured_mesh_3/NAME.cpp.
# SANITIZE marks the focused subset that also runs under AddressSanitizer + UBSan.
function(ssm3_add_test name)
  cmake_parse_arguments(T "SANITIZE" "" "LABELS" ${ARGN})
  if(SSM3_SANITIZE AND NOT T_SANITIZE)
    return()
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Semistructured_mesh_3 ssm3_build_settings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_definitions(${name} PRIVATE
    SSM3_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SSM3_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
    SSM3_PYTHON="${SSM3_PYTHON}"
    SSM3_GMSH="${SSM3_GMSH}"
    SSM3_GMSHTOFOAM="${SSM3_GMSHTOFOAM}"
    SSM3_CHECKMESH="${SSM3_CHECKMESH}"
    SSM3_CGNSCHECK="${SSM3_CGNSCHECK}")
  # whether the CAD component reads CAD (built with OpenCASCADE); test_cad links it
  if(SSM3_HAS_OPENCASCADE)
    target_compile_definitions(${name} PRIVATE SSM3_TEST_HAS_OPENCASCADE=1)
  else()
    target_compile_definitions(${name} PRIVATE SSM3_TEST_HAS_OPENCASCADE=0)
  endif()
  if(name STREQUAL "test_cad")
    target_link_libraries(${name} PRIVATE CGAL::Semistructured_mesh_3_CAD)
  endif()
  if(TARGET ssmesh)
    target_compile_definitions(${name} PRIVATE SSM3_SSMESH="$<TARGET_FILE:ssmesh>")
    add_dependencies(${name} ssmesh)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${T_LABELS}")
endfunction()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# Every test_*.cpp here is a test executable. The names in SSM3_SANITIZER_SUBSET
# also run under AddressSanitizer + UBSan (CI runs them in a second build).
set(SSM3_SANITIZER_SUBSET test_hybrid_mesh test_io test_cgns test_check_mesh)
file(GLOB SSM3_TEST_SOURCES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS test_*.cpp)
foreach(source ${SSM3_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  if(name IN_LIST SSM3_SANITIZER_SUBSET)
    ssm3_add_test(${name} SANITIZE)
  else()
    ssm3_add_test(${name})
  endif()
endforeach()

# The installed package, used from a project outside this tree.
if(NOT SSM3_SANITIZE)
  add_test(NAME downstream_project_links_installed_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream.cmake)
  set_tests_properties(downstream_project_links_installed_package PROPERTIES LABELS "install" TIMEOUT 600)
endif()

# The user manual builds with Debian's doxygen, without warnings about our pages.
if(TARGET doc AND NOT SSM3_SANITIZE)
  add_test(NAME user_manual_builds
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
                   -DDOXYFILE=${PROJECT_BINARY_DIR}/doc/Semistructured_mesh_3/Doxyfile
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/doc/Semistructured_mesh_3
                   -P ${PROJECT_SOURCE_DIR}/doc/Semistructured_mesh_3/build_manual.cmake)
  set_tests_properties(user_manual_builds PROPERTIES LABELS "doc" TIMEOUT 600)
endif()

# The layout: no stage includes another stage's internals, no cycle between folders.
if(SSM3_PYTHON AND NOT SSM3_SANITIZE)
  add_test(NAME layout_no_stage_includes_another_stages_internals
           COMMAND ${SSM3_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/include_graph.py --check)
  set_tests_properties(layout_no_stage_includes_another_stages_internals PROPERTIES LABELS "layout")
endif()
