// Scaling of the exact prism checks of remove_invalid_prisms(): a sphere
// wall of about N triangles (a subdivided cube projected on the unit sphere,
// the fluid outside) with 10 prism layers; the checks (validity, quality,
// crossings against the wall and the accepted cells, in front order, from a
// spatial index) are timed, and the time per prism printed. The layers are
// valid, so one round of checks runs; its cost is what the index makes
// O(n log n). Both the wall-clock time of the checks and the processor time
// of the whole call (all threads) are printed: on a loaded machine the
// processor time of the one-thread run is the figure that compares sizes.
//
// usage: prism_checks_scaling [N ...]   (default 10000 100000 1000000)
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/compute_quasinormals.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>
#include <CGAL/Semistructured_mesh_3/remove_invalid_prisms.h>

#include <CGAL/Timer.h>

#include "cube_sphere.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;

namespace {

using ssm3_benchmark::cube_sphere;

} // namespace

int main(int argc, char** argv)
{
  std::vector<long> sizes;
  for(int i = 1; i < argc; ++i)
    sizes.push_back(std::atol(argv[i]));
  if(sizes.empty())
    sizes = {10000, 100000, 1000000};
  namespace P = SSM::parameters;
  std::cout << std::setw(10) << "triangles" << std::setw(11) << "prisms" << std::setw(8) << "threads" << std::setw(12)
            << "checks s" << std::setw(16) << "us per prism" << std::setw(12) << "cpu s" << std::setw(18)
            << "cpu us per prism" << std::setw(15) << "exact tests" << std::setw(17) << "tests per prism"
            << std::setw(9) << "removed" << '\n';
  for(long target : sizes) {
    const int s = std::max(2, int(std::lround(std::sqrt(double(target) / 12))));
    const auto surface = cube_sphere(s);
    const SSM::Brep<K> brep(surface);
    SSM::Classified_surface_mesh<K> wall; // the wall is its own surface mesh
    wall.patch_names() = surface.patch_names();
    for(auto v : surface.mesh().vertices())
      wall.classify(wall.mesh().add_vertex(surface.mesh().point(v)), SSM::Brep_dimension::surface, 0);
    for(auto f : surface.mesh().faces()) {
      std::vector<SSM::Classified_surface_mesh<K>::vertex_descriptor> corners;
      for(auto v : CGAL::vertices_around_face(surface.mesh().halfedge(f), surface.mesh()))
        corners.push_back(v);
      put(wall.patch_map(), wall.mesh().add_face(corners[0], corners[1], corners[2]), 0);
    }
    const std::vector<std::string> viscous{"wall"};
    const auto inflated = SSM::inflate_layers(
        brep, wall, viscous,
        P::automatic_thickness(false, P::number_of_layers(10, P::first_layer_height(1e-4, P::growth_ratio(1.2)))));
    for(bool parallel : {false, true}) {
      auto stack = inflated;
      CGAL::Timer cpu; // processor time of this process, all threads
      cpu.start();
      const auto report = SSM::remove_invalid_prisms(stack, brep, wall, P::parallel_prism_checks(parallel));
      cpu.stop();
      const double prisms = double(inflated.mesh.prisms().size());
      std::cout << std::setw(10) << surface.number_of_faces() << std::setw(11) << inflated.mesh.prisms().size()
                << std::setw(8) << (parallel ? "all" : "1") << std::setw(12) << std::setprecision(4)
                << report.check_seconds << std::setw(16) << std::setprecision(4) << 1e6 * report.check_seconds / prisms
                << std::setw(12) << std::setprecision(4) << cpu.time() << std::setw(18) << std::setprecision(4)
                << 1e6 * cpu.time() / prisms << std::setw(15) << report.number_of_exact_tests << std::setw(17)
                << std::setprecision(4) << double(report.number_of_exact_tests) / prisms << std::setw(9)
                << report.total().total_removed() << std::endl;
    }
  }
  return 0;
}
