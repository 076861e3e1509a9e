# Semistructured_mesh_3: hybrid prism/tetrahedral meshes for viscous CFD, on CGAL.
cmake_minimum_required(VERSION 3.16)
project(Semistructured_mesh_3 VERSION 0.1.0 LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(SSM3_BUILD_TESTING "Build the tests" ON)
option(SSM3_BUILD_EXAMPLES "Build the examples" ON)
option(SSM3_BUILD_TOOLS "Build the ssmesh command-line program" ON)
option(SSM3_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" OFF)
option(SSM3_SANITIZE "Build with AddressSanitizer and UBSan (tests: the sanitizer subset only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(SSM3_CCACHE ccache)
if(SSM3_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SSM3_CCACHE})
endif()

find_package(CGAL 5.5 REQUIRED)
if(CGAL_VERSION VERSION_LESS 5.5)
  message(FATAL_ERROR "Semistructured_mesh_3 needs CGAL 5.5 or newer (found ${CGAL_VERSION})")
endif()
# Eigen: CGAL's sparse solvers (the conformal charts of curved patches, Surface_mesh_parameterization)
find_package(Eigen3 3.1.0 REQUIRED)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

# ---- the package: header-only, like CGAL -------------------------------------
add_library(Semistructured_mesh_3 INTERFACE)
add_library(CGAL::Semistructured_mesh_3 ALIAS Semistructured_mesh_3)
target_include_directories(Semistructured_mesh_3 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Semistructured_mesh_3/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Semistructured_mesh_3 INTERFACE CGAL::CGAL CGAL::Eigen3_support)
target_compile_features(Semistructured_mesh_3 INTERFACE cxx_std_17)

# ---- CAD input (optional): a compiled component, Semistructured_mesh_3_CAD ----
# OpenCASCADE reads STEP, IGES and BREP files (Debian: libocct-data-exchange-dev,
# libocct-modeling-algorithms-dev, libocct-ocaf-dev). Its headers cannot share a
# translation unit with CGAL's, so it is a library of its own; built without
# OpenCASCADE, it says so by name when asked for a CAD file.
find_package(OpenCASCADE CONFIG QUIET)
add_library(Semistructured_mesh_3_CAD STATIC Semistructured_mesh_3/src/CAD/read_CAD.cpp)
add_library(CGAL::Semistructured_mesh_3_CAD ALIAS Semistructured_mesh_3_CAD)
target_include_directories(Semistructured_mesh_3_CAD PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Semistructured_mesh_3/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Semistructured_mesh_3_CAD PUBLIC cxx_std_17)
target_link_libraries(Semistructured_mesh_3_CAD PRIVATE $<BUILD_INTERFACE:ssm3_build_settings>)
set_target_properties(Semistructured_mesh_3_CAD PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(OpenCASCADE_FOUND)
  message(STATUS "OpenCASCADE ${OpenCASCADE_VERSION} found: STEP, IGES and BREP input")
  target_compile_definitions(Semistructured_mesh_3_CAD PRIVATE CGAL_SSM3_USE_OPENCASCADE)
  target_include_directories(Semistructured_mesh_3_CAD SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(Semistructured_mesh_3_CAD PRIVATE TKXDESTEP TKXDEIGES TKXCAF TKLCAF TKCAF TKSTEP TKIGES
                        TKXSBase TKMesh TKBO TKPrim TKTopAlgo TKShHealing TKBRep TKGeomAlgo TKGeomBase TKG3d TKG2d
                        TKMath TKernel)
  set(SSM3_HAS_OPENCASCADE ON)
else()
  message(STATUS "OpenCASCADE not found (Debian: libocct-data-exchange-dev libocct-modeling-algorithms-dev "
                 "libocct-ocaf-dev): no CAD input")
  set(SSM3_HAS_OPENCASCADE OFF)
endif()
install(TARGETS Semistructured_mesh_3_CAD EXPORT Semistructured_mesh_3Targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

install(DIRECTORY Semistructured_mesh_3/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Semistructured_mesh_3 EXPORT Semistructured_mesh_3Targets)
set(SSM3_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Semistructured_mesh_3)
install(EXPORT Semistructured_mesh_3Targets NAMESPACE CGAL:: DESTINATION ${SSM3_CMAKE_DIR})
configure_package_config_file(cmake/Semistructured_mesh_3Config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Semistructured_mesh_3Config.cmake INSTALL_DESTINATION ${SSM3_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Semistructured_mesh_3ConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Semistructured_mesh_3Config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Semistructured_mesh_3ConfigVersion.cmake
        DESTINATION ${SSM3_CMAKE_DIR})

# ---- settings for the programs built here (not for consumers) ---------------
add_library(ssm3_build_settings INTERFACE)
target_compile_options(ssm3_build_settings INTERFACE -Wall -Wextra)
if(SSM3_SANITIZE)
  target_compile_options(ssm3_build_settings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                       -fno-sanitize-recover=undefined)
  target_link_options(ssm3_build_settings INTERFACE -fsanitize=address,undefined)
endif()
if(TARGET CGAL::TBB_support)
  target_link_libraries(ssm3_build_settings INTERFACE CGAL::TBB_support)
endif()
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(ssm3_build_settings INTERFACE CGAL::Eigen3_support)
endif()
# CGNS output (optional): IO/write_CGNS.h needs the CGNS library (Debian: libcgns-dev);
# found, the programs built here define CGAL_SSM3_USE_CGNS and write .cgns.
find_path(SSM3_CGNS_INCLUDE_DIR cgnslib.h)
find_library(SSM3_CGNS_LIBRARY cgns)
if(SSM3_CGNS_INCLUDE_DIR AND SSM3_CGNS_LIBRARY)
  message(STATUS "CGNS found (${SSM3_CGNS_LIBRARY}): .cgns output")
  target_compile_definitions(ssm3_build_settings INTERFACE CGAL_SSM3_USE_CGNS)
  target_include_directories(ssm3_build_settings INTERFACE ${SSM3_CGNS_INCLUDE_DIR})
  target_link_libraries(ssm3_build_settings INTERFACE ${SSM3_CGNS_LIBRARY})
  set(SSM3_HAS_CGNS ON)
else()
  message(STATUS "CGNS not found (Debian: libcgns-dev): no .cgns output")
  set(SSM3_HAS_CGNS OFF)
endif()
# zlib (optional): compressed VTU (IO::VTU_encoding::compressed, the default for large meshes)
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  message(STATUS "zlib found: compressed VTU output")
  target_compile_definitions(ssm3_build_settings INTERFACE CGAL_SSM3_USE_ZLIB)
  target_link_libraries(ssm3_build_settings INTERFACE ZLIB::ZLIB)
else()
  message(STATUS "zlib not found (Debian: zlib1g-dev): binary VTU is not compressed")
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)


if(SSM3_BUILD_TESTING)
  enable_testing()
endif()
if(SSM3_BUILD_TOOLS)
  add_subdirectory(tools/ssmesh)
endif()
if(SSM3_BUILD_EXAMPLES AND NOT SSM3_SANITIZE)
  add_subdirectory(examples/Semistructured_mesh_3)
endif()
add_subdirectory(doc/Semistructured_mesh_3)
if(SSM3_BUILD_TESTING)
  add_subdirectory(test/Semistructured_mesh_3)
endif()
if(SSM3_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
