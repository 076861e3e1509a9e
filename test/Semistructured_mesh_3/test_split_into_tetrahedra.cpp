// Tests of split_into_tetrahedra() (paper section V): on many random
// triangulations, extruded into prisms with random vertex numbering, no
// prism gets one of the two forbidden (head-to-tail) orientations and every
// tetrahedron of a valid prism is positive; the split of hybrid meshes with
// prisms, pyramids and tetrahedra conforms across every shared quadrilateral
// (check_mesh finds the result valid, with the same volume).
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Cell_splits.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>
#include <CGAL/Semistructured_mesh_3/split_into_tetrahedra.h>

#include <CGAL/Random.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Hybrid_mesh_3<K>;
using SSM::Vertex_index;

namespace {

bool has_edge(const std::array<std::array<Vertex_index, 4>, 3>& tets, Vertex_index a, Vertex_index b)
{
  for(const auto& t : tets)
    if(std::count(t.begin(), t.end(), a) && std::count(t.begin(), t.end(), b))
      return true;
  return false;
}

bool all_admissible_tetrahedra_positive(const Mesh& mesh, const std::array<Vertex_index, 6>& v)
{
  using Splits = SSM::internal::Cell_splits<6>;
  for(const auto& t : Splits::tetrahedron)
    if(CGAL::orientation(mesh.point(v[std::size_t(t[0])]), mesh.point(v[std::size_t(t[1])]),
                         mesh.point(v[std::size_t(t[2])]), mesh.point(v[std::size_t(t[3])])) != CGAL::POSITIVE)
      return false;
  return true;
}

/// A random triangulation of a jittered n x n grid (random diagonals),
/// extruded into one layer of prisms with random heights and tilts, the
/// vertices numbered in a random order.
Mesh random_prism_layer(CGAL::Random& random, int n)
{
  const int nodes = (n + 1) * (n + 1);
  std::vector<Vertex_index> number(std::size_t(2 * nodes));
  std::iota(number.begin(), number.end(), Vertex_index(0));
  std::shuffle(number.begin(), number.end(), std::mt19937(unsigned(random.get_int(0, 1 << 30))));
  std::vector<Point> points(number.size());
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const int id = j * (n + 1) + i;
      const double x = i + random.get_double(-0.3, 0.3), y = j + random.get_double(-0.3, 0.3);
      points[number[std::size_t(id)]] = Point(x, y, 0);
      points[number[std::size_t(id + nodes)]] =
        Point(x + random.get_double(-0.6, 0.6), y + random.get_double(-0.6, 0.6), random.get_double(0.05, 1.0));
    }
  Mesh mesh;
  mesh.points() = points;
  const auto prism = [&](int a, int b, int c) { // (a, b, c) counterclockwise seen from above
    mesh.add_prism({number[std::size_t(a)], number[std::size_t(b)], number[std::size_t(c)],
                    number[std::size_t(a + nodes)], number[std::size_t(b + nodes)], number[std::size_t(c + nodes)]});
  };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if(random.get_bool()) {
        prism(a, b, c);
        prism(a, c, d);
      } else {
        prism(a, b, d);
        prism(b, c, d);
      }
    }
  return mesh;
}

} // namespace

TEST(SplitIntoTetrahedra, EdgeDirectionRuleNeverGivesAForbiddenPrismOnRandomTriangulations)
{
  CGAL::Random random(20261212);
  std::size_t prisms = 0, valid_prisms = 0, invalid_prisms = 0;
  for(int trial = 0; trial < 200; ++trial) {
    const Mesh mesh = random_prism_layer(random, 2 + trial % 6);
    for(const auto& prism : mesh.prisms()) {
      const auto& v = prism.vertices;
      const auto tets = SSM::internal::split_prism(v);
      ++prisms;
      // the diagonal of each side quadrilateral (i, j, j+3, i+3): from the bottom of i or of j
      const int quads[3][2] = {{0, 1}, {1, 2}, {2, 0}};
      int from_first = 0;
      for(const auto& q : quads) {
        const Vertex_index i0 = v[std::size_t(q[0])], j0 = v[std::size_t(q[1])], i1 = v[std::size_t(q[0] + 3)],
                           j1 = v[std::size_t(q[1] + 3)];
        const bool first = has_edge(tets, i0, j1), second = has_edge(tets, j0, i1);
        ASSERT_NE(first, second) << "each quadrilateral has exactly one diagonal";
        // the rule: the diagonal runs through the quadrilateral's smallest vertex
        const Vertex_index smallest = std::min({i0, j0, i1, j1});
        EXPECT_TRUE(first ? (smallest == i0 || smallest == j1) : (smallest == j0 || smallest == i1));
        from_first += first;
      }
      // head to tail around the prism: all three from the first vertex, or all from the second
      EXPECT_NE(from_first, 3);
      EXPECT_NE(from_first, 0);
      // the tetrahedra cover the prism's six vertices, and each is positive where the prism is valid
      std::set<Vertex_index> used;
      for(const auto& t : tets)
        used.insert(t.begin(), t.end());
      EXPECT_EQ(used.size(), 6u);
      if(all_admissible_tetrahedra_positive(mesh, v)) {
        ++valid_prisms;
        for(const auto& t : tets)
          EXPECT_EQ(CGAL::orientation(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3])),
                    CGAL::POSITIVE);
      } else {
        ++invalid_prisms;
      }
    }
  }
  EXPECT_GT(prisms, 5000u);
  EXPECT_GT(valid_prisms, 1000u); // the random tilts make both kinds
  EXPECT_GT(invalid_prisms, 100u);
}

TEST(SplitIntoTetrahedra, LayeredBoxSplitConformsAcrossSharedQuadrilaterals)
{
  SSM::Layered_box_options options;
  options.cells_x = 5;
  options.cells_y = 3;
  options.cells_z = 2;
  options.layers = 3;
  const Mesh hybrid = SSM::make_layered_box_mesh(options);
  ASSERT_TRUE(SSM::check_mesh(hybrid).valid());
  const Mesh tets = SSM::split_into_tetrahedra(hybrid);
  EXPECT_TRUE(tets.prisms().empty());
  EXPECT_TRUE(tets.boundary_quadrilaterals().empty());
  EXPECT_EQ(tets.tetrahedra().size(), hybrid.tetrahedra().size() + 3 * hybrid.prisms().size());
  EXPECT_EQ(tets.boundary_triangles().size(),
            hybrid.boundary_triangles().size() + 2 * hybrid.boundary_quadrilaterals().size());
  const auto report = SSM::check_mesh(tets);
  if(!report.valid())
    SSM::print_report(std::cout, report);
  EXPECT_TRUE(report.valid());
  for(std::size_t t = hybrid.tetrahedra().size(); t < tets.tetrahedra().size(); ++t) {
    EXPECT_EQ(tets.tetrahedra()[t].region, SSM::Cell_region::boundary_layer);
    EXPECT_GE(tets.tetrahedra()[t].layer, 1);
  }
}

TEST(SplitIntoTetrahedra, PyramidAndPrismSharingAQuadrilateralSplitAlikeForAnyNumbering)
{
  // a prism over the triangle (0,0,0) (1,0,0) (0,1,0), height 1, and a pyramid
  // on its side x = 0 with the apex at x = -0.5
  const std::vector<Point> shape = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1),
                                    Point(1, 0, 1), Point(0, 1, 1), Point(-0.5, 0.5, 0.5)};
  CGAL::Random random(7);
  std::set<std::vector<std::array<Vertex_index, 3>>> distinct_splits_of_the_shared_face;
  for(int trial = 0; trial < 60; ++trial) {
    std::vector<Vertex_index> number(7);
    std::iota(number.begin(), number.end(), Vertex_index(0));
    std::shuffle(number.begin(), number.end(), std::mt19937(unsigned(random.get_int(0, 1 << 30))));
    Mesh mesh;
    mesh.points().resize(7);
    for(std::size_t i = 0; i < 7; ++i)
      mesh.points()[number[i]] = shape[i];
    const auto N = [&](int i) { return number[std::size_t(i)]; };
    mesh.add_prism({N(0), N(1), N(2), N(3), N(4), N(5)});
    // the prism's face (2,0,3,5) points to -x; the pyramid's base sees the apex counterclockwise
    mesh.add_pyramid(N(2), N(0), N(3), N(5), N(6));
    const auto patch = mesh.add_patch("wall");
    mesh.add_boundary_triangle(N(0), N(2), N(1), patch);
    mesh.add_boundary_triangle(N(3), N(4), N(5), patch);
    mesh.add_boundary_quadrilateral(N(0), N(1), N(4), N(3), patch);
    mesh.add_boundary_quadrilateral(N(1), N(2), N(5), N(4), patch);
    mesh.add_boundary_triangle(N(2), N(0), N(6), patch);
    mesh.add_boundary_triangle(N(5), N(2), N(6), patch);
    mesh.add_boundary_triangle(N(3), N(5), N(6), patch);
    mesh.add_boundary_triangle(N(0), N(3), N(6), patch);
    ASSERT_TRUE(SSM::check_mesh(mesh).valid()) << "trial " << trial;
    const Mesh tets = SSM::split_into_tetrahedra(mesh);
    ASSERT_EQ(tets.tetrahedra().size(), 5u);
    const auto report = SSM::check_mesh(tets);
    EXPECT_TRUE(report.valid()) << "trial " << trial;
    // which diagonal of the shared face (in shape numbering) the pyramid took
    const auto pyramid_tets = SSM::internal::split_pyramid(mesh.pyramids()[0].vertices);
    const bool diagonal_0_5 = std::count(pyramid_tets[0].begin(), pyramid_tets[0].end(), N(0)) &&
                              std::count(pyramid_tets[0].begin(), pyramid_tets[0].end(), N(5));
    distinct_splits_of_the_shared_face.insert({{{Vertex_index(diagonal_0_5), 0, 0}}});
  }
  EXPECT_EQ(distinct_splits_of_the_shared_face.size(), 2u); // both diagonals were exercised
}
