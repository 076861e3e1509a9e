// The fill's quality on gallery cases meshed end to end with the default
// options of `ssmesh mesh` (10 layers, first height 1e-3 of the bounding box
// diagonal, growth 1.2, target edge length 1/20 of it): the least dihedral
// angle of the fill's tetrahedra, measured again on the mesh, is above a bound
// the fill stayed below before its last pass (flips, general edge removal,
// smoothing and vertex insertion by the least dihedral angle); the mesh stays
// valid by the exact check, and the fill's counts are those of the mesh.
#include <CGAL/make_semistructured_mesh_3.h>

#include <CGAL/Semistructured_mesh_3/gallery.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace P = SSM::parameters;

namespace {

struct Case
{
  std::string name;
  double bound; // degrees: above the fill's least dihedral angle without the last pass
};

std::vector<std::string> viscous_patches_of(const std::string& name)
{
  for(const auto& c : SSM::gallery_cases())
    if(c.name == name)
      return c.viscous_patches;
  return {};
}

// The least dihedral angle of tetrahedron (a, b, c, d), in degrees, from the mesh's points.
double least_dihedral_angle(const K::Point_3& a, const K::Point_3& b, const K::Point_3& c, const K::Point_3& d)
{
  const K::Point_3* p[4] = {&a, &b, &c, &d};
  static const int edge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  double least = 180;
  for(const auto& e : edge) {
    const K::Vector_3 axis = *p[e[1]] - *p[e[0]];
    const K::Vector_3 n1 = CGAL::cross_product(axis, *p[e[2]] - *p[e[0]]);
    const K::Vector_3 n2 = CGAL::cross_product(axis, *p[e[3]] - *p[e[0]]);
    const double cosine = CGAL::to_double(n1 * n2) /
                          std::sqrt(CGAL::to_double(n1.squared_length()) * CGAL::to_double(n2.squared_length()));
    least = (std::min)(least, std::acos((std::max)(-1.0, (std::min)(1.0, cosine))) * 180.0 / 3.14159265358979323846);
  }
  return least;
}

class FillQuality : public ::testing::TestWithParam<Case>
{
};

} // namespace

TEST_P(FillQuality, LeastDihedralAngleOfTheFillRisesAndTheMeshStaysValid)
{
  const Case& c = GetParam();
  const SSM::Brep<K> brep(SSM::make_gallery_surface<K>(c.name));
  const double diagonal = brep.bbox_diagonal();
  const auto result = CGAL::make_semistructured_mesh_3(
    brep, P::viscous_patches(viscous_patches_of(c.name),
                             P::number_of_layers(10, P::first_layer_height(1e-3 * diagonal,
                                                                           P::growth_ratio(1.2, P::target_edge_length(diagonal / 20))))));
  const auto& mesh = result.mesh;
  EXPECT_TRUE(result.check.valid());
  EXPECT_TRUE(SSM::check_mesh(mesh).valid());

  std::size_t interior = 0;
  double least = 180;
  for(const auto& t : mesh.tetrahedra())
    if(t.region == SSM::Cell_region::interior) {
      ++interior;
      least = (std::min)(least, least_dihedral_angle(mesh.point(t.vertices[0]), mesh.point(t.vertices[1]),
                                                     mesh.point(t.vertices[2]), mesh.point(t.vertices[3])));
    }
  EXPECT_EQ(interior, result.fill.number_of_tetrahedra);
  EXPECT_GT(interior, 0u);
  EXPECT_GT(least, c.bound) << c.name << ": the fill's least dihedral angle";
  EXPECT_NEAR(least, result.fill.minimum_dihedral_angle, 1e-6);
  std::cout << c.name << ": fill " << interior << " tetrahedra, least dihedral angle " << least << " degrees ("
            << result.fill.number_of_vertex_insertions << " vertex insertions, " << result.fill.number_of_edge_removals
            << " edge removals)\n";
}

INSTANTIATE_TEST_SUITE_P(Gallery, FillQuality,
                         // without the last pass: 5.1, 8.9 and 5.6 degrees
                         ::testing::Values(Case{"leaned_cylinder", 9.0}, Case{"annular_cascade", 12.0},
                                           Case{"half_nacelle", 8.0}),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });
