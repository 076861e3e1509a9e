# Tests of Semistructured_mesh_3 (GoogleTest, run by ctest).
# One executable per file; keep them few: CGAL templates compile slowly.
find_package(GTest REQUIRED)
include(GoogleTest)

# Outside tools the tests use to read our files back (found, or the test skips).
find_program(SSM3_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SSM3_GMSH gmsh)
find_program(SSM3_GMSHTOFOAM gmshToFoam)
find_program(SSM3_CHECKMESH checkMesh)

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
    SSM3_CHECKMESH="${SSM3_CHECKMESH}")
  if(TARGET ssmesh)
    target_compile_definitions(${name} PRIVATE SSM3_SSMESH="$<TARGET_FILE:ssmesh>")
    add_dependencies(${name} ssmesh)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${T_LABELS}")
endfunction()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

ssm3_add_test(test_hybrid_mesh SANITIZE)
