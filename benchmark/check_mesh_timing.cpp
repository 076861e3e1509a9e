// How long check_mesh() takes on layered boxes of growing size: 20 thin prism
// layers (first height 1e-4, ratio 1.2) under tetrahedra, axis-aligned and
// rotated off the axes (which makes the thin prisms' bounding boxes large and
// so the candidate pairs of the overlap tests many). Prints one row per mesh:
// cells, CPU and wall seconds with and without the overlap tests, then the wall
// seconds of each phase of the full check.
//
// Usage: check_mesh_timing [largest floor cells along x, default 120]
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace SSM = CGAL::Semistructured_mesh_3;
using Mesh = CGAL::Hybrid_mesh_3<>;

namespace {

void rotate_off_the_axes(Mesh& mesh)
{
  const double c = std::cos(0.6), s = std::sin(0.6), c2 = std::cos(0.4), s2 = std::sin(0.4);
  for(Mesh::Point_3& p : mesh.points()) {
    const double x = c * p.x() - s * p.y(), y = s * p.x() + c * p.y(), z = p.z();
    p = Mesh::Point_3(x, c2 * y - s2 * z, s2 * y + c2 * z);
  }
}

struct Timing
{
  double cpu = 0, wall = 0;
  bool valid = false;
  std::string phases; // "cells 0.05, face conformity 0.31, ..." (wall seconds)
};

Timing time_check(const Mesh& mesh, bool check_overlaps)
{
  SSM::Check_options options;
  options.check_overlaps = check_overlaps;
  std::ostringstream phases;
  options.on_phase_end = [&](const char* name, double seconds) {
    phases << (phases.tellp() > 0 ? ", " : "") << name << ' ' << std::fixed << std::setprecision(2) << seconds;
  };
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh, options);
  Timing t;
  t.cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  t.valid = report.valid();
  t.phases = phases.str();
  return t;
}

} // namespace

int main(int argc, char** argv)
{
  const int largest = argc > 1 ? std::atoi(argv[1]) : 120;
  std::cout << std::setw(10) << "cells" << std::setw(10) << "rotated" << std::setw(14) << "cpu (s)" << std::setw(14)
            << "wall (s)" << std::setw(22) << "cpu, no overlaps (s)" << std::setw(8) << "valid" << '\n';
  for(int cells_x = 30; cells_x <= largest; cells_x *= 2) {
    SSM::Layered_box_options o;
    o.cells_x = cells_x;
    o.cells_y = cells_x / 2;
    o.cells_z = cells_x / 6;
    o.layers = 20;
    o.first_layer_height = 1e-4;
    for(bool rotated : {false, true}) {
      Mesh mesh = SSM::make_layered_box_mesh(o);
      if(rotated)
        rotate_off_the_axes(mesh);
      const Timing full = time_check(mesh, true), quick = time_check(mesh, false);
      std::cout << std::setw(10) << mesh.number_of_cells() << std::setw(10) << (rotated ? "yes" : "no")
                << std::setw(14) << std::setprecision(3) << full.cpu << std::setw(14) << full.wall << std::setw(22)
                << quick.cpu << std::setw(8) << (full.valid && quick.valid ? "yes" : "NO") << '\n'
                << "          phases (wall s): " << full.phases << '\n';
    }
  }
  return 0;
}
