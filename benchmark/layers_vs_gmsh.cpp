// Benchmark driver for benchmark/layers_vs_gmsh.py: a sphere wall of about
// N triangles (a subdivided cube projected on the unit sphere, the fluid
// outside), its quasinormals and 10 prism layers, timed. Writes the wall as
// STL for gmsh's boundary-layer extrusion on the same surface.
//
// usage: layers_vs_gmsh N OUT.stl     prints one line "key=value ..."
// (the times of the phases of the normals too, as normals_PHASE_s)
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/IO/write_tagged_stl.h>
#include <CGAL/Semistructured_mesh_3/compute_quasinormals.h>
#include <CGAL/Semistructured_mesh_3/Layer_inflation_default_visitor.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>

#include <CGAL/Real_timer.h>

#include "cube_sphere.h"

#include <cmath>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <iostream>
#include <map>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;

namespace {

using ssm3_benchmark::cube_sphere;

/// Sums the time of each phase.
struct Phase_times : SSM::Layer_inflation_default_visitor
{
  std::vector<std::pair<std::string, double>> seconds;
  void on_phase_end(const char* phase, double s)
  {
    std::string key = phase;
    std::replace(key.begin(), key.end(), ' ', '_');
    seconds.emplace_back(key, s);
  }
};

} // namespace

int main(int argc, char** argv)
{
  if(argc != 3) {
    std::cerr << "usage: layers_vs_gmsh N OUT.stl\n";
    return 2;
  }
  const long target = std::atol(argv[1]);
  const int s = std::max(2, int(std::lround(std::sqrt(double(target) / 12))));
  const auto surface = cube_sphere(s);
  SSM::write_tagged_stl(argv[2], surface);

  CGAL::Real_timer brep_timer, normals_timer, layers_timer, unchecked_timer;
  brep_timer.start();
  const SSM::Brep<K> brep(surface);
  brep_timer.stop();
  // the wall is its own surface mesh: every vertex inside surface 0
  // (copied element by element: assigning the Surface_mesh would replace the classification maps)
  SSM::Classified_surface_mesh<K> wall;
  wall.patch_names() = surface.patch_names();
  for(auto v : surface.mesh().vertices())
    wall.classify(wall.mesh().add_vertex(surface.mesh().point(v)), SSM::Brep_dimension::surface, 0);
  for(auto f : surface.mesh().faces()) {
    std::vector<SSM::Classified_surface_mesh<K>::vertex_descriptor> corners;
    for(auto v : CGAL::vertices_around_face(surface.mesh().halfedge(f), surface.mesh()))
      corners.push_back(v); // same indices: the vertices were added in order
    put(wall.patch_map(), wall.mesh().add_face(corners[0], corners[1], corners[2]), 0);
  }

  namespace P = SSM::parameters;
  const std::vector<std::string> viscous{"wall"};
  Phase_times phases;
  normals_timer.start();
  const auto field = SSM::compute_quasinormals(brep, wall, viscous, CGAL::parameters::visitor(std::ref(phases)));
  normals_timer.stop();
  const auto heights = P::number_of_layers(10, P::first_layer_height(1e-4, P::growth_ratio(1.2)));
  layers_timer.start();
  const auto stack = SSM::inflate_layers(brep, wall, viscous, P::quasinormals(field, heights));
  layers_timer.stop();
  unchecked_timer.start();
  const auto unchecked = SSM::inflate_layers(brep, wall, viscous, P::quasinormals(field, P::automatic_thickness(false, heights)));
  unchecked_timer.stop();
  std::cout << "triangles=" << surface.number_of_faces() << " brep_s=" << brep_timer.time()
            << " normals_s=" << normals_timer.time() << " layers_s=" << layers_timer.time()
            << " layers_unchecked_s=" << unchecked_timer.time() << " prisms=" << stack.mesh.prisms().size()
            << " thinned=" << stack.number_of_thinned_nodes << " unchecked_prisms=" << unchecked.mesh.prisms().size();
  for(const auto& [phase, seconds] : phases.seconds)
    std::cout << " normals_" << phase << "_s=" << seconds;
  std::cout << "\n";
  return 0;
}
