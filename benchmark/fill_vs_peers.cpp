// The driver of fill_vs_peers.py: builds one test front, writes it for the
// other meshers (OFF, TetGen .smesh with hole points, one STL solid per shell
// for Gmsh), fills it with fill_with_tetrahedra() and prints one line of JSON
// with the tetrahedra, the time and the dihedral angles.
//
// usage: fill_vs_peers CASE OUTPUT_DIRECTORY [REPEATS]
//   CASE: sphere-3 | sphere-4 | sphere-5 | cube-N | sphere-in-box | graded |
//         layered-sphere | cylinder-channel
//   REPEATS: fill the front this many times and report the fastest (default 1)
// The time is the processor time of the fill (std::clock), so that other work on a
// shared machine does not count; the peers are timed the same way by fill_vs_peers.py.
// layered-sphere and cylinder-channel are the fronts the full pipeline hands over: the
// tops of 10 prism layers (first height 1e-3 diameters, ratio 1.2) on a sphere in a box,
// and on a cylinder spanning a channel with the floor and ceiling conforming to them.
#include <CGAL/Semistructured_mesh_3/fill_with_tetrahedra.h>

#include "fill_test_fronts.h"

#include <array>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
using fill_test::Front;
using fill_test::Mesh;
using fill_test::Point;

namespace {

struct Case
{
  Mesh mesh;
  Front front;
  std::vector<std::size_t> shell_begin; // first face of each shell
  std::vector<Point> holes;             // a point inside each body (not to be meshed)
};

bool make_case(const std::string& name, Case& c)
{
  auto shell = [&] { c.shell_begin.push_back(c.front.size()); };
  if(name.rfind("sphere-", 0) == 0 && name != "sphere-in-box") {
    shell();
    fill_test::add_sphere(c.mesh, c.front, Point(0, 0, 0), 1.0, std::atoi(name.c_str() + 7), true);
  } else if(name.rfind("cube-", 0) == 0) {
    const int n = std::atoi(name.c_str() + 5);
    shell();
    fill_test::add_box(c.mesh, c.front, {{0, 0, 0}}, {{1, 1, 1}}, {{n, n, n}});
  } else if(name == "sphere-in-box") {
    shell();
    fill_test::add_box(c.mesh, c.front, {{-2, -2, -2}}, {{2, 2, 2}}, {{10, 10, 10}});
    shell();
    fill_test::add_sphere(c.mesh, c.front, Point(0, 0, 0), 1.0, 3, false);
    c.holes.push_back(Point(0, 0, 0));
  } else if(name == "graded") {
    shell();
    fill_test::add_box(c.mesh, c.front, {{-5, -5, -5}}, {{5, 5, 5}}, {{5, 5, 5}});
    shell();
    fill_test::add_box(c.mesh, c.front, {{-0.05, -0.05, -0.05}}, {{0.05, 0.05, 0.05}}, {{5, 5, 5}}, false);
    c.holes.push_back(Point(0, 0, 0));
  } else if(name == "layered-sphere") {
    const double diameter = 1.0;
    const double thickness = fill_test::layer_stack_thickness(1e-3 * diameter, 1.2, 10);
    shell();
    fill_test::add_box(c.mesh, c.front, {{-5, -5, -5}}, {{5, 5, 5}}, {{4, 4, 4}});
    shell();
    fill_test::add_sphere(c.mesh, c.front, Point(0, 0, 0), 0.5 * diameter + thickness, 4, false);
    c.holes.push_back(Point(0, 0, 0));
  } else if(name == "cylinder-channel") {
    const double diameter = 1.0;
    shell();
    fill_test::add_layered_cylinder_in_channel(c.mesh, c.front, diameter,
                                               fill_test::layer_stack_thickness(1e-3 * diameter, 1.2, 10), 96, 4.0,
                                               2.0);
    c.holes.push_back(Point(0, 0, 1.0));
  } else
    return false;
  return true;
}

// The faces of every shell pointing outward of that shell (as STL and TetGen expect facets
// listed either way, but Gmsh's surface loops read best that way).
void write_files(const Case& c, const std::string& stem)
{
  {
    std::ofstream off(stem + ".off");
    off.precision(17);
    off << "OFF\n" << c.mesh.points().size() << ' ' << c.front.size() << " 0\n";
    for(const Point& p : c.mesh.points())
      off << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for(const auto& f : c.front)
      off << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  }
  {
    std::ofstream smesh(stem + ".smesh");
    smesh.precision(17);
    smesh << c.mesh.points().size() << " 3 0 0\n";
    for(std::size_t i = 0; i < c.mesh.points().size(); ++i)
      smesh << i << ' ' << c.mesh.points()[i].x() << ' ' << c.mesh.points()[i].y() << ' ' << c.mesh.points()[i].z()
            << '\n';
    smesh << c.front.size() << " 0\n";
    for(const auto& f : c.front)
      smesh << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    smesh << c.holes.size() << '\n';
    for(std::size_t i = 0; i < c.holes.size(); ++i)
      smesh << i << ' ' << c.holes[i].x() << ' ' << c.holes[i].y() << ' ' << c.holes[i].z() << '\n';
    smesh << "0\n";
  }
  {
    std::ofstream stl(stem + ".stl");
    stl.precision(17);
    for(std::size_t s = 0; s < c.shell_begin.size(); ++s) {
      const std::size_t end = s + 1 < c.shell_begin.size() ? c.shell_begin[s + 1] : c.front.size();
      stl << "solid shell" << s << '\n';
      for(std::size_t i = c.shell_begin[s]; i < end; ++i) {
        stl << "facet normal 0 0 0\nouter loop\n";
        for(auto v : c.front[i])
          stl << "vertex " << c.mesh.point(v).x() << ' ' << c.mesh.point(v).y() << ' ' << c.mesh.point(v).z() << '\n';
        stl << "endloop\nendfacet\n";
      }
      stl << "endsolid shell" << s << '\n';
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 3) {
    std::fprintf(stderr, "usage: %s CASE OUTPUT_DIRECTORY [REPEATS]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1], directory = argv[2];
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 1;
  Case c;
  if(!make_case(name, c)) {
    std::fprintf(stderr, "unknown case %s\n", name.c_str());
    return 2;
  }
  write_files(c, directory + "/" + name);
  SSM::Fill_report best;
  double best_seconds = 0;
  for(int r = 0; r < repeats; ++r) {
    Mesh mesh = c.mesh;
    try {
      const std::clock_t start = std::clock();
      const SSM::Fill_report report = SSM::fill_with_tetrahedra(mesh, c.front);
      const double seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
      if(r == 0 || seconds < best_seconds) {
        best = report;
        best_seconds = seconds;
      }
    } catch(const SSM::Error& e) {
      std::printf("{\"case\": \"%s\", \"error\": \"%s\"}\n", name.c_str(), e.what());
      return 1;
    }
  }
  const double below_20 = double(best.dihedral_angle_histogram[0] + best.dihedral_angle_histogram[1]) /
                          double(6 * best.number_of_tetrahedra);
  std::printf("{\"case\": \"%s\", \"front_faces\": %zu, \"shells\": %zu, \"tetrahedra\": %zu, \"seconds\": %.6f, "
              "\"seconds_front\": %.6f, \"seconds_closure\": %.6f, \"seconds_optimization\": %.6f, "
              "\"min_dihedral\": %.4f, \"mean_dihedral\": %.4f, \"below_20\": %.6f, \"retreats\": %zu, "
              "\"wall_seconds\": %.6f}\n",
              name.c_str(), best.number_of_front_faces, best.number_of_shells, best.number_of_tetrahedra, best_seconds,
              best.seconds_advancing_front, best.seconds_closure, best.seconds_optimization,
              best.minimum_dihedral_angle, best.mean_dihedral_angle, below_20, best.number_of_retreats, best.seconds_total);
  return 0;
}
