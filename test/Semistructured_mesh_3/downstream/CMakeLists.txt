# A project outside the package: finds the INSTALLED Semistructured_mesh_3 and links it.
cmake_minimum_required(VERSION 3.16)
project(ssm3_downstream LANGUAGES CXX)
find_package(Semistructured_mesh_3 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE CGAL::Semistructured_mesh_3)
