// Tests of check_mesh(): valid meshes are accepted with no defect and no
// warning; meshes breaking one rule are reported with that defect, naming the
// element at fault; the quality figures match hand-computed values.
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Cell_splits.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Certified_separation.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Simplex_contact.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <iostream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
using Mesh = CGAL::Hybrid_mesh_3<>;
using K = Mesh::Geom_traits;
using Point = Mesh::Point_3;
using SSM::Defect_kind;
using SSM::Vertex_index;

namespace {

const double pi = std::acos(-1.0);

// Adds a boundary face, oriented like the cell face, on every cell face that no other cell shares.
void close_with_boundary(Mesh& mesh, const std::string& patch_name = "wall")
{
  const SSM::Patch_id patch = mesh.add_patch(patch_name);
  std::map<std::vector<Vertex_index>, std::pair<int, std::vector<Vertex_index>>> faces;
  auto collect = [&](const auto& cells, auto faces_tag) {
    using Faces = decltype(faces_tag);
    for(const auto& cell : cells)
      for(int f = 0; f < Faces::number_of_faces; ++f) {
        std::vector<Vertex_index> oriented;
        for(int k = 0; k < 4 && Faces::face[f][k] >= 0; ++k)
          oriented.push_back(cell.vertices[Faces::face[f][k]]);
        std::vector<Vertex_index> key = oriented;
        std::sort(key.begin(), key.end());
        faces[key].first++;
        faces[key].second = oriented;
      }
  };
  collect(mesh.tetrahedra(), SSM::Cell_faces<4>());
  collect(mesh.pyramids(), SSM::Cell_faces<5>());
  collect(mesh.prisms(), SSM::Cell_faces<6>());
  for(const auto& [key, entry] : faces) {
    if(entry.first != 1)
      continue;
    const auto& v = entry.second;
    if(v.size() == 3)
      mesh.add_boundary_triangle(v[0], v[1], v[2], patch);
    else
      mesh.add_boundary_quadrilateral(v[0], v[1], v[2], v[3], patch);
  }
}

std::string text_of(const SSM::Mesh_check_report& report)
{
  std::ostringstream out;
  SSM::print_report(out, report);
  return out.str();
}

// Some listed defect of kind `kind` mentions every one of `words`.
bool mentions(const SSM::Mesh_check_report& report, Defect_kind kind, const std::vector<std::string>& words)
{
  for(const SSM::Defect& d : report.defects) {
    if(d.kind != kind)
      continue;
    bool all = true;
    for(const std::string& w : words)
      all = all && d.message.find(w) != std::string::npos;
    if(all)
      return true;
  }
  return false;
}

void expect_valid_without_warnings(const Mesh& mesh)
{
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_TRUE(report.valid()) << text_of(report);
  EXPECT_TRUE(report.warnings.empty()) << text_of(report);
  EXPECT_TRUE(report.defects.empty());
}

// A stack of right prisms on the triangle (0,0,0) (1,0,0) (0,1,0), boundary faces written by hand.
Mesh prism_stack(int layers)
{
  Mesh mesh;
  for(int k = 0; k <= layers; ++k) {
    mesh.add_vertex(Point(0, 0, k));
    mesh.add_vertex(Point(1, 0, k));
    mesh.add_vertex(Point(0, 1, k));
  }
  const SSM::Patch_id wall = mesh.add_patch("wall"), top = mesh.add_patch("top"), side = mesh.add_patch("side");
  for(int k = 0; k < layers; ++k) {
    const Vertex_index b = Vertex_index(3 * k), t = Vertex_index(3 * k + 3);
    mesh.add_prism({b, b + 1, b + 2, t, t + 1, t + 2}, SSM::Cell_region::boundary_layer, k + 1);
    mesh.add_boundary_quadrilateral(b, b + 1, t + 1, t, side);
    mesh.add_boundary_quadrilateral(b + 1, b + 2, t + 2, t + 1, side);
    mesh.add_boundary_quadrilateral(b + 2, b, t, t + 2, side);
  }
  mesh.add_boundary_triangle(0, 2, 1, wall);
  const Vertex_index t = Vertex_index(3 * layers);
  mesh.add_boundary_triangle(t, t + 1, t + 2, top);
  return mesh;
}

// A prism, a pyramid on its quadrilateral x + y = 1, and a tetrahedron on a triangle of the pyramid.
Mesh transition_mesh()
{
  Mesh mesh;
  for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(1, 0, 1), Point(0, 1, 1),
                        Point(1, 1, 0.5), Point(0.9, 0.9, -0.4)})
    mesh.add_vertex(p);
  mesh.add_prism({0, 1, 2, 3, 4, 5});
  mesh.add_pyramid(4, 1, 2, 5, 6);
  mesh.add_tetrahedron(1, 2, 6, 7, SSM::Cell_region::transition);
  close_with_boundary(mesh);
  return mesh;
}

// The unit cube: two prisms below z = 0.5, six tetrahedra above.
Mesh cube_of_tetrahedra_and_prisms()
{
  Mesh mesh;
  auto v = [](int i, int j, int k) { return Vertex_index(4 * k + 2 * j + i); };
  for(int k = 0; k < 3; ++k)
    for(int j = 0; j < 2; ++j)
      for(int i = 0; i < 2; ++i)
        mesh.add_vertex(Point(i, j, 0.5 * k));
  mesh.add_prism({v(0, 0, 0), v(1, 0, 0), v(1, 1, 0), v(0, 0, 1), v(1, 0, 1), v(1, 1, 1)});
  mesh.add_prism({v(0, 0, 0), v(1, 1, 0), v(0, 1, 0), v(0, 0, 1), v(1, 1, 1), v(0, 1, 1)});
  int axes[3] = {0, 1, 2};
  do {
    int c[3] = {0, 0, 1};
    std::array<Vertex_index, 4> t;
    t[0] = v(0, 0, 1);
    for(int s = 0; s < 3; ++s) {
      c[axes[s]] += 1;
      t[s + 1] = v(c[0], c[1], c[2]);
    }
    if(CGAL::orientation(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3])) != CGAL::POSITIVE)
      std::swap(t[2], t[3]);
    mesh.add_tetrahedron(t[0], t[1], t[2], t[3]);
  } while(std::next_permutation(axes, axes + 3));
  close_with_boundary(mesh);
  return mesh;
}

// Appends `block` (its points moved by `shift`) to `mesh` as a separate set of vertices and cells.
void append(Mesh& mesh, const Mesh& block, const K::Vector_3& shift)
{
  const Vertex_index base = Vertex_index(mesh.number_of_vertices());
  for(const Point& p : block.points())
    mesh.add_vertex(p + shift);
  for(const auto& t : block.tetrahedra())
    mesh.add_tetrahedron(t.vertices[0] + base, t.vertices[1] + base, t.vertices[2] + base, t.vertices[3] + base);
  for(const auto& p : block.prisms()) {
    std::array<Vertex_index, 6> v = p.vertices;
    for(auto& x : v)
      x += base;
    mesh.add_prism(v);
  }
  const SSM::Patch_id patch = mesh.add_patch("block");
  for(const auto& f : block.boundary_triangles())
    mesh.add_boundary_triangle(f.vertices[0] + base, f.vertices[1] + base, f.vertices[2] + base, patch);
  for(const auto& f : block.boundary_quadrilaterals())
    mesh.add_boundary_quadrilateral(f.vertices[0] + base, f.vertices[1] + base, f.vertices[2] + base,
                                    f.vertices[3] + base, patch);
}

Mesh single_tetrahedron(const std::array<Point, 4>& p)
{
  Mesh mesh;
  for(const Point& q : p)
    mesh.add_vertex(q);
  mesh.add_tetrahedron(0, 1, 2, 3);
  close_with_boundary(mesh);
  return mesh;
}

SSM::Layered_box_options box_options(int cells_x, int cells_y, int cells_z, int layers, double first_layer_height)
{
  SSM::Layered_box_options o;
  o.cells_x = cells_x;
  o.cells_y = cells_y;
  o.cells_z = cells_z;
  o.layers = layers;
  o.first_layer_height = first_layer_height;
  return o;
}

// The layered box with a few cells, quick to check many times.
SSM::Layered_box_options small_box() { return box_options(4, 2, 2, 3, 0.05); }

double signed_volume(const Point& a, const Point& b, const Point& c, const Point& d)
{
  return CGAL::to_double(CGAL::determinant(b - a, c - a, d - a)) / 6.0;
}

} // namespace

// ---- the split tables and the crossing predicate ---------------------------

TEST(IsValidCell, JudgesACellAsTheCheckDoes)
{
  // a right prism, bottom (0,1,2) counterclockwise seen from the top (3,4,5): valid
  std::array<Point, 6> prism{{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(1, 0, 1),
                              Point(0, 1, 1)}};
  const auto pointers = [](const std::array<Point, 6>& q) {
    std::array<const Point*, 6> p;
    for(std::size_t i = 0; i < 6; ++i)
      p[i] = &q[i];
    return p;
  };
  EXPECT_TRUE((SSM::is_valid_cell<6, K>(pointers(prism))));
  // its top turned by 120 degrees about the axis: some split has a negative tetrahedron
  std::array<Point, 6> twisted = prism;
  twisted[3] = Point(1, 0, 1);
  twisted[4] = Point(0, 1, 1);
  twisted[5] = Point(0, 0, 1);
  EXPECT_FALSE((SSM::is_valid_cell<6, K>(pointers(twisted))));
  // upside down: inverted
  std::array<Point, 6> inverted{{prism[3], prism[4], prism[5], prism[0], prism[1], prism[2]}};
  EXPECT_FALSE((SSM::is_valid_cell<6, K>(pointers(inverted))));
  // a flat prism (top on the bottom's plane)
  std::array<Point, 6> flat = prism;
  for(std::size_t i = 3; i < 6; ++i)
    flat[i] = Point(flat[i].x(), flat[i].y(), 0);
  EXPECT_FALSE((SSM::is_valid_cell<6, K>(pointers(flat))));
  // tetrahedra: positive and negative
  const Point a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);
  EXPECT_TRUE((SSM::is_valid_cell<4, K>({{&a, &b, &c, &d}})));
  EXPECT_FALSE((SSM::is_valid_cell<4, K>({{&a, &c, &b, &d}})));
  // the check agrees on every cell of a mesh, valid or broken
  Mesh mesh = SSM::make_layered_box_mesh();
  std::size_t judged_invalid = 0;
  for(const auto& cell : mesh.prisms()) {
    std::array<const Point*, 6> p;
    for(std::size_t i = 0; i < 6; ++i)
      p[i] = &mesh.point(cell.vertices[i]);
    judged_invalid += !SSM::is_valid_cell<6, K>(p);
  }
  EXPECT_EQ(judged_invalid, 0u);
  EXPECT_TRUE(SSM::check_mesh(mesh).valid());
}

TEST(CellSplits, PrismSplitsTileARightPrismAndAreTheSixAdmissibleDiagonalChoices)
{
  using Splits = SSM::internal::Cell_splits<6>;
  const std::array<Point, 6> p{
    {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(1, 0, 1), Point(0, 1, 1)}};
  for(int t = 0; t < Splits::number_of_tetrahedra; ++t) {
    const int* v = Splits::tetrahedron[t];
    EXPECT_EQ(CGAL::orientation(p[v[0]], p[v[1]], p[v[2]], p[v[3]]), CGAL::POSITIVE) << "tetrahedron " << t;
  }
  // Quadrilaterals (0,1,4,3), (1,2,5,4), (2,0,3,5); diagonal 0 joins their vertices 0 and 2.
  const int quads[3][4] = {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  std::set<std::array<int, 3>> choices;
  for(int s = 0; s < Splits::number_of_splits; ++s) {
    double volume = 0;
    std::array<int, 3> choice{{-1, -1, -1}};
    for(int k = 0; k < Splits::tetrahedra_per_split; ++k) {
      const int* v = Splits::tetrahedron[Splits::split[s][k]];
      volume += signed_volume(p[v[0]], p[v[1]], p[v[2]], p[v[3]]);
      auto has = [&](int a) { return std::count(v, v + 4, a) == 1; };
      for(int q = 0; q < 3; ++q)
        for(int d = 0; d < 2; ++d)
          if(has(quads[q][d]) && has(quads[q][d + 2])) {
            EXPECT_TRUE(choice[q] == -1 || choice[q] == d) << "split " << s << " uses both diagonals of quad " << q;
            choice[q] = d;
          }
    }
    EXPECT_NEAR(volume, 0.5, 1e-15) << "split " << s;
    EXPECT_NE(choice[0], -1);
    EXPECT_NE(choice[1], -1);
    EXPECT_NE(choice[2], -1);
    choices.insert(choice);
  }
  EXPECT_EQ(choices.size(), std::size_t(6));
  // The two diagonal choices running around the prism head to tail admit no split.
  EXPECT_EQ(choices.count({{0, 0, 0}}), std::size_t(0));
  EXPECT_EQ(choices.count({{1, 1, 1}}), std::size_t(0));
}

TEST(CellSplits, PyramidSplitsTileASquarePyramid)
{
  using Splits = SSM::internal::Cell_splits<5>;
  const std::array<Point, 5> p{{Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0.5, 0.5, 1)}};
  for(int s = 0; s < Splits::number_of_splits; ++s) {
    double volume = 0;
    for(int k = 0; k < Splits::tetrahedra_per_split; ++k) {
      const int* v = Splits::tetrahedron[Splits::split[s][k]];
      EXPECT_EQ(CGAL::orientation(p[v[0]], p[v[1]], p[v[2]], p[v[3]]), CGAL::POSITIVE);
      volume += signed_volume(p[v[0]], p[v[1]], p[v[2]], p[v[3]]);
    }
    EXPECT_NEAR(volume, 1.0 / 3.0, 1e-15);
  }
}

// The legal-contact predicate of check_mesh(), the fill and the prism checks:
// two simplices cross iff they meet anywhere but in the face their shared
// vertices span.
template <std::size_t M, std::size_t N>
bool simplices_cross(const std::array<int, M>& ia, const std::array<Point, M>& pa, const std::array<int, N>& ib,
           const std::array<Point, N>& pb)
{
  using Contact = SSM::internal::Simplex_contact<K>;
  const bool ab = Contact::meet_properly(Contact::simplex(ia, pa), Contact::simplex(ib, pb));
  const bool ba = Contact::meet_properly(Contact::simplex(ib, pb), Contact::simplex(ia, pa));
  EXPECT_EQ(ab, ba) << "the verdict depends on the order of the two simplices";
  return !ab;
}

TEST(SimplexContact, TrianglesTouchingOnlyWhereTheyShareAreLegal)
{
  using Ids = std::array<int, 3>;
  using Points = std::array<Point, 3>;
  const Points base{{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}};
  // no shared vertex
  EXPECT_FALSE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{3, 4, 5}},
                                     Points{{Point(0, 0, 1), Point(1, 0, 1), Point(0, 1, 1)}}));
  EXPECT_TRUE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{3, 4, 5}},
                                    Points{{Point(0.2, 0.2, -1), Point(0.2, 0.2, 1), Point(2, 2, 0)}}));
  // vertex-disjoint but touching at a point: a crossing (distinct vertices at one place)
  EXPECT_TRUE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{3, 4, 5}},
                                    Points{{Point(0, 0, 0), Point(-1, 0, 1), Point(0, -1, 1)}}));
  // one shared vertex (index 0)
  EXPECT_FALSE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{0, 4, 5}},
                                     Points{{Point(0, 0, 0), Point(-1, 0, 1), Point(0, -1, 1)}}));
  EXPECT_TRUE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{0, 4, 5}},
                                    Points{{Point(0, 0, 0), Point(0.3, 0.3, -1), Point(0.3, 0.3, 1)}}));
  EXPECT_TRUE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{0, 4, 5}}, // coplanar, overlapping
                                    Points{{Point(0, 0, 0), Point(0.5, 0.1, 0), Point(0.1, 0.5, 0)}}));
  EXPECT_FALSE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{0, 4, 5}}, // coplanar, apart
                                     Points{{Point(0, 0, 0), Point(-1, 0, 0), Point(0, -1, 0)}}));
  // a shared edge (0,1)
  EXPECT_FALSE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{1, 0, 5}},
                                     Points{{Point(1, 0, 0), Point(0, 0, 0), Point(0.5, -1, 0)}}));
  EXPECT_TRUE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{1, 0, 5}},
                                    Points{{Point(1, 0, 0), Point(0, 0, 0), Point(0.5, 0.2, 0)}}));
  EXPECT_FALSE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{1, 0, 5}},
                                     Points{{Point(1, 0, 0), Point(0, 0, 0), Point(0.5, 0.2, 0.1)}}));
  // the same face
  EXPECT_FALSE(simplices_cross(Ids{{0, 1, 2}}, base, Ids{{2, 1, 0}}, Points{{base[2], base[1], base[0]}}));
}

TEST(SimplexContact, SegmentsTouchingOnlyWhereTheyShareAreLegal)
{
  using Ids2 = std::array<int, 2>;
  using Ids3 = std::array<int, 3>;
  using Segment = std::array<Point, 2>;
  const std::array<Point, 3> t{{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}};
  const Ids3 it{{0, 1, 2}};
  EXPECT_FALSE(simplices_cross(Ids2{{7, 8}}, Segment{{Point(0, 0, 1), Point(1, 1, 1)}}, it, t));
  EXPECT_TRUE(simplices_cross(Ids2{{7, 8}}, Segment{{Point(0.2, 0.2, -1), Point(0.2, 0.2, 1)}}, it, t));
  // shared vertex 0
  EXPECT_FALSE(simplices_cross(Ids2{{0, 8}}, Segment{{t[0], Point(0.2, 0.2, 1)}}, it, t));
  EXPECT_TRUE(simplices_cross(Ids2{{0, 8}}, Segment{{t[0], Point(0.2, 0.2, 0)}}, it, t));
  EXPECT_TRUE(simplices_cross(Ids2{{8, 0}}, Segment{{Point(2, 2, 0), t[0]}}, it, t));
  EXPECT_TRUE(simplices_cross(Ids2{{0, 8}}, Segment{{t[0], Point(0.5, 0, 0)}}, it, t)); // along an edge
  EXPECT_FALSE(simplices_cross(Ids2{{0, 8}}, Segment{{t[0], Point(-1, 0, 0)}}, it, t));
  EXPECT_FALSE(simplices_cross(Ids2{{0, 8}}, Segment{{t[0], Point(-1, -1, 0)}}, it, t));
  // an edge of the triangle
  EXPECT_FALSE(simplices_cross(Ids2{{1, 2}}, Segment{{t[1], t[2]}}, it, t));
}

TEST(SimplexContact, TrianglesAgainstATetrahedronMeetOnlyWhereTheyShare)
{
  using Ids3 = std::array<int, 3>;
  using Ids4 = std::array<int, 4>;
  using Points3 = std::array<Point, 3>;
  const std::array<Point, 4> tet{{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)}};
  const Ids4 it{{0, 1, 2, 3}};
  // apart, and vertex-disjoint but through the interior
  EXPECT_FALSE(simplices_cross(Ids3{{5, 6, 7}}, Points3{{Point(2, 0, 0), Point(3, 0, 0), Point(2, 1, 0)}}, it, tet));
  EXPECT_TRUE(simplices_cross(Ids3{{5, 6, 7}}, Points3{{Point(-1, -1, 0.2), Point(3, -1, 0.2), Point(-1, 3, 0.2)}}, it, tet));
  // a vertex strictly inside, the rest outside
  EXPECT_TRUE(simplices_cross(Ids3{{5, 6, 7}}, Points3{{Point(0.1, 0.1, 0.1), Point(3, 3, 3), Point(3, 2, 4)}}, it, tet));
  // one of its faces, and a face of a neighbour across that face
  EXPECT_FALSE(simplices_cross(Ids3{{0, 1, 2}}, Points3{{tet[0], tet[1], tet[2]}}, it, tet));
  EXPECT_FALSE(simplices_cross(Ids3{{0, 1, 9}}, Points3{{tet[0], tet[1], Point(0.3, 0.3, -1)}}, it, tet));
  // sharing an edge and folding into the tetrahedron
  EXPECT_TRUE(simplices_cross(Ids3{{0, 1, 9}}, Points3{{tet[0], tet[1], Point(0.2, 0.2, 0.2)}}, it, tet));
  // sharing a vertex: off to the side, then through the opposite face
  EXPECT_FALSE(simplices_cross(Ids3{{0, 8, 9}}, Points3{{tet[0], Point(-1, 0, 0), Point(0, -1, 0)}}, it, tet));
  EXPECT_TRUE(simplices_cross(Ids3{{0, 8, 9}}, Points3{{tet[0], Point(1, 1, 1), Point(1, 1, 2)}}, it, tet));
  // sharing a vertex and lying in a face plane, overlapping that face
  EXPECT_TRUE(simplices_cross(Ids3{{0, 8, 9}}, Points3{{tet[0], Point(0.5, 0.1, 0), Point(0.1, 0.5, 0)}}, it, tet));
  // a distinct vertex at the place of a tetrahedron's vertex touches it
  EXPECT_TRUE(simplices_cross(Ids3{{7, 8, 9}}, Points3{{tet[0], Point(-1, 0, 0), Point(0, -1, 0)}}, it, tet));
}

TEST(CertifiedSeparation, RoundingErrorsDoNotFoolTheFilter)
{
  using SSM::internal::Vector_3d;
  using SSM::internal::certainly_beyond_along;
  // Plain doubles put b ahead of a along n (5.6e-17); exactly, b is 1.7e-17 behind.
  const Vector_3d n(3.0, 0.9, 0.2);
  const Vector_3d a(-0.13247623494292174, 0.0, 0.0);
  const Vector_3d b(0.0707266523207577, -0.8228332770722411, 0.6547064378698932);
  EXPECT_FALSE(certainly_beyond_along(n, &a, 1, &b, 1));
  EXPECT_FALSE(certainly_beyond_along(n, &b, 1, &a, 1));
  // clearly apart: certain
  const Vector_3d c(1.0, 0.0, 0.0);
  EXPECT_TRUE(certainly_beyond_along(n, &a, 1, &c, 1));
  EXPECT_FALSE(certainly_beyond_along(n, &c, 1, &a, 1));
  // an overflow is never taken for a separation
  const Vector_3d huge(1e300, 1e300, 1e300);
  EXPECT_FALSE(certainly_beyond_along(huge, &a, 1, &huge, 1));
}

// ---- valid meshes -----------------------------------------------------------

TEST(CheckMesh, ValidMeshesHaveNoDefectAndNoWarning)
{
  {
    SCOPED_TRACE("prism stack");
    expect_valid_without_warnings(prism_stack(4));
  }
  {
    SCOPED_TRACE("prism, pyramid, tetrahedron");
    expect_valid_without_warnings(transition_mesh());
  }
  {
    SCOPED_TRACE("cube of tetrahedra and prisms");
    expect_valid_without_warnings(cube_of_tetrahedra_and_prisms());
  }
  {
    SCOPED_TRACE("layered box");
    expect_valid_without_warnings(SSM::make_layered_box_mesh());
  }
}

TEST(CheckMesh, InwardBoundaryFacesAreAWarningNotADefect)
{
  Mesh mesh = SSM::make_layered_box_mesh(small_box());
  for(auto& f : mesh.boundary_triangles())
    std::swap(f.vertices[1], f.vertices[2]);
  for(auto& f : mesh.boundary_quadrilaterals())
    std::swap(f.vertices[1], f.vertices[3]);
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_TRUE(report.valid()) << text_of(report);
  ASSERT_EQ(report.warnings.size(), std::size_t(1)) << text_of(report);
  EXPECT_NE(report.warnings[0].find(std::to_string(mesh.number_of_boundary_faces()) +
                                    " boundary faces are oriented into the domain"),
            std::string::npos)
    << report.warnings[0];
  EXPECT_NEAR(report.boundary_volume, report.cell_volume, 1e-12);
}

TEST(CheckMesh, EmptyMeshIsValidWithAWarning)
{
  Mesh mesh;
  SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_TRUE(report.valid());
  EXPECT_EQ(report.warnings.size(), std::size_t(1));
  EXPECT_FALSE(text_of(report).empty());
  mesh.add_vertex(Point(0, 0, 0));
  report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::unused_vertex), std::size_t(1));
}

TEST(CheckMesh, ValidMeshReportsItsVolume)
{
  const SSM::Mesh_check_report report = SSM::check_mesh(SSM::make_layered_box_mesh());
  EXPECT_NEAR(report.cell_volume, 2.0, 1e-12);
  EXPECT_NEAR(report.boundary_volume, 2.0, 1e-12);
}

// ---- one broken rule each ---------------------------------------------------

TEST(CheckMesh, InvertedTetrahedronIsTheOnlyDefect)
{
  Mesh mesh = single_tetrahedron({{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)}});
  std::swap(mesh.tetrahedra()[0].vertices[2], mesh.tetrahedra()[0].vertices[3]);
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::inverted_cell), std::size_t(1));
  EXPECT_EQ(report.number_of_defects(), std::size_t(1)) << text_of(report);
  EXPECT_TRUE(mentions(report, Defect_kind::inverted_cell, {"tetrahedron 0", "NEGATIVE"}));
  // its boundary faces now run against the reversed cell: a warning only
  EXPECT_FALSE(report.warnings.empty());
}

TEST(CheckMesh, FlatTetrahedronIsInverted)
{
  Mesh mesh;
  for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0.3, 0.3, 1), Point(0.3, 0.3, -1)})
    mesh.add_vertex(p);
  mesh.add_tetrahedron(0, 1, 2, 3);
  mesh.add_tetrahedron(0, 2, 1, 4);
  close_with_boundary(mesh);
  EXPECT_TRUE(SSM::check_mesh(mesh).valid());
  mesh.point(4) = Point(0.3, 0.3, 0); // into the plane of the shared face
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::inverted_cell), std::size_t(1));
  EXPECT_TRUE(mentions(report, Defect_kind::inverted_cell, {"tetrahedron 1", "COPLANAR"}));
}

TEST(CheckMesh, PrismPositiveForOneSplitAndNegativeForAnotherIsAnInvalidSplit)
{
  // An equilateral prism whose top triangle is turned by 90 degrees about the axis.
  Mesh mesh;
  for(int level = 0; level < 2; ++level)
    for(int k = 0; k < 3; ++k) {
      const double angle = pi / 2 + 2 * pi * k / 3 + (level == 1 ? pi / 2 : 0.0);
      mesh.add_vertex(Point(std::cos(angle), std::sin(angle), level));
    }
  mesh.add_prism({0, 1, 2, 3, 4, 5});
  close_with_boundary(mesh);

  // Independently of the checker: one split is all positive, another is not.
  using Splits = SSM::internal::Cell_splits<6>;
  bool some_split_positive = false, some_split_negative = false;
  for(int s = 0; s < Splits::number_of_splits; ++s) {
    double least = std::numeric_limits<double>::infinity();
    for(int k = 0; k < 3; ++k) {
      const int* v = Splits::tetrahedron[Splits::split[s][k]];
      least = std::min(least, signed_volume(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])));
    }
    some_split_positive = some_split_positive || least > 0.1;
    some_split_negative = some_split_negative || least < -0.1;
  }
  ASSERT_TRUE(some_split_positive);
  ASSERT_TRUE(some_split_negative);

  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::invalid_split), std::size_t(1)) << text_of(report);
  EXPECT_EQ(report.count(Defect_kind::inverted_cell), std::size_t(0));
  EXPECT_TRUE(mentions(report, Defect_kind::invalid_split, {"prism 0", "NEGATIVE", "is positive"}));
}

TEST(CheckMesh, PrismUpsideDownIsInverted)
{
  Mesh mesh = prism_stack(2);
  std::array<Vertex_index, 6>& v = mesh.prisms()[1].vertices;
  std::swap(v[0], v[3]);
  std::swap(v[1], v[4]);
  std::swap(v[2], v[5]);
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::inverted_cell), std::size_t(1));
  EXPECT_TRUE(mentions(report, Defect_kind::inverted_cell, {"prism 1", "no admissible split"}));
}

TEST(CheckMesh, HangingFacesAroundARemovedCell)
{
  SSM::Layered_box_options o = small_box();
  o.cells_x = o.cells_y = o.cells_z = 3;
  Mesh mesh = SSM::make_layered_box_mesh(o);
  // A tetrahedron of the middle hexahedron of the tetrahedral part touches no box side
  // and no prism.
  auto& tets = mesh.tetrahedra();
  std::size_t removed = tets.size();
  for(std::size_t i = 0; i < tets.size() && removed == tets.size(); ++i) {
    bool inner = true;
    for(Vertex_index v : tets[i].vertices) {
      const Point& p = mesh.point(v);
      inner = inner && p.x() > 0 && p.x() < 2 && p.y() > 0 && p.y() < 1 && p.z() > 0.2 && p.z() < 1;
    }
    if(inner)
      removed = i;
  }
  ASSERT_LT(removed, tets.size());
  const std::array<Vertex_index, 4> hole = tets[removed].vertices;
  tets.erase(tets.begin() + std::ptrdiff_t(removed));
  // The removed cell's neighbours: the cells with three of its vertices.
  std::set<std::string> neighbours;
  auto shares_a_face = [&](const auto& vertices) {
    int n = 0;
    for(Vertex_index v : vertices)
      n += int(std::count(hole.begin(), hole.end(), v));
    return n == 3;
  };
  for(std::size_t i = 0; i < tets.size(); ++i)
    if(shares_a_face(tets[i].vertices))
      neighbours.insert("tetrahedron " + std::to_string(i) + " ");
  ASSERT_EQ(neighbours.size(), std::size_t(4));

  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::open_face), std::size_t(4)) << text_of(report);
  EXPECT_EQ(report.count(Defect_kind::open_boundary), std::size_t(0));
  for(const std::string& name : neighbours)
    EXPECT_TRUE(mentions(report, Defect_kind::open_face, {name})) << name;
  // the hole is missing from the cells but not from the boundary
  EXPECT_EQ(report.count(Defect_kind::volume_mismatch), std::size_t(1));
}

TEST(CheckMesh, RemovedBoundaryFaceOpensTheBoundary)
{
  Mesh mesh = prism_stack(3);
  auto& quads = mesh.boundary_quadrilaterals();
  quads.erase(quads.begin() + 4); // a side of prism 1
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::open_boundary), std::size_t(4)) << text_of(report); // its four edges
  EXPECT_EQ(report.count(Defect_kind::open_face), std::size_t(1));
  EXPECT_TRUE(mentions(report, Defect_kind::open_face, {"prism 1"}));
  // the removed quadrilateral (4 5 8 7) leaves its four edges with one face each
  for(const std::string edge : {"4-5", "5-8", "7-8", "4-7"})
    EXPECT_TRUE(mentions(report, Defect_kind::open_boundary, {"boundary edge " + edge + " is used by 1 boundary face"}))
      << edge;
}

TEST(CheckMesh, SeparateBlocksOverlappingInSpaceOverlap)
{
  Mesh mesh = cube_of_tetrahedra_and_prisms();
  const std::size_t first_block_tetrahedra = mesh.tetrahedra().size();
  EXPECT_TRUE(SSM::check_mesh(mesh).valid());
  append(mesh, cube_of_tetrahedra_and_prisms(), K::Vector_3(0.4, 0.3, 0.2));
  // Cells crossing the other block's boundary faces are listed first; the
  // pairs of vertex-disjoint cells that meet follow (the first test having
  // faulted the mesh), so list them all.
  SSM::Check_options list_all;
  list_all.max_defects_listed = 100000;
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh, list_all);
  EXPECT_TRUE(mentions(report, Defect_kind::overlapping_cells, {"meets boundary"}));
  EXPECT_GT(report.count(Defect_kind::overlapping_cells), std::size_t(0));
  EXPECT_TRUE(mentions(report, Defect_kind::overlapping_cells, {"share no vertex"}));
  bool names_second_block = false;
  for(std::size_t i = first_block_tetrahedra; i < mesh.tetrahedra().size(); ++i)
    names_second_block =
      names_second_block || mentions(report, Defect_kind::overlapping_cells, {"tetrahedron " + std::to_string(i) + " "});
  EXPECT_TRUE(names_second_block) << text_of(report);
  EXPECT_EQ(report.count(Defect_kind::nonconforming_face), std::size_t(0));

  SSM::Check_options no_overlaps;
  no_overlaps.check_overlaps = false;
  EXPECT_EQ(SSM::check_mesh(mesh, no_overlaps).count(Defect_kind::overlapping_cells), std::size_t(0));
}

// The test of vertex-disjoint cells runs only on a mesh the other tests
// fault, because the degree argument (check_mesh.h) says it cannot fault a
// mesh they pass. Hundreds of meshes broken at random, by moved vertices
// (inverted, overlapping, folded cells) and by blocks laid over each other,
// get the same verdict with it forced on and with it left to the rule.
TEST(CheckMesh, TheTestOfVertexDisjointCellsNeverChangesTheVerdict)
{
  SSM::Check_options always;
  always.always_test_cell_pairs = true;
  always.compute_quality = false;
  always.max_defects_listed = 1000000; // so that every pair found is listed
  SSM::Check_options by_rule = always;
  by_rule.always_test_cell_pairs = false;
  std::mt19937 random(7);
  std::size_t broken = 0, faulted_by_pairs = 0;
  const Mesh base = SSM::make_layered_box_mesh(small_box());
  for(int trial = 0; trial < 900; ++trial) {
    Mesh mesh = base;
    if(trial % 3 == 2) // a second block overlapping the first somewhere
      append(mesh, SSM::make_layered_box_mesh(small_box()),
             K::Vector_3(std::uniform_real_distribution<double>(-1.5, 1.5)(random),
                         std::uniform_real_distribution<double>(-1, 1)(random),
                         std::uniform_real_distribution<double>(-1, 1)(random)));
    const int moves = 1 + trial % 4;
    std::uniform_int_distribution<std::size_t> vertex(0, mesh.points().size() - 1);
    std::uniform_real_distribution<double> step(-0.6, 0.6);
    for(int m = 0; m < moves; ++m) {
      Point& p = mesh.points()[vertex(random)];
      p = Point(p.x() + step(random), p.y() + step(random), p.z() + 0.3 * step(random));
    }
    const SSM::Mesh_check_report forced = SSM::check_mesh(mesh, always);
    const SSM::Mesh_check_report ruled = SSM::check_mesh(mesh, by_rule);
    ASSERT_EQ(forced.valid(), ruled.valid()) << "trial " << trial << ":\n" << text_of(forced);
    broken += forced.valid() ? 0 : 1;
    faulted_by_pairs += mentions(forced, Defect_kind::overlapping_cells, {"share no vertex"}) ? 1 : 0;
  }
  std::cout << broken << " of 900 meshes broken, " << faulted_by_pairs
            << " of them with vertex-disjoint cells that meet\n";
  // the trials are not trivial: most meshes are broken, many with overlapping vertex-disjoint cells
  EXPECT_GT(broken, std::size_t(700));
  EXPECT_GT(faulted_by_pairs, std::size_t(500));
}

TEST(CheckMesh, CellNestedInsideACellItSharesAVertexWithIsAnOverlap)
{
  // Faces, boundary and volumes all agree here; only a cell reaching across
  // another cell's boundary face shows the doubly covered space.
  Mesh mesh = single_tetrahedron({{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)}});
  append(mesh, single_tetrahedron({{Point(0, 0, 0), Point(0.6, 0.1, 0.1), Point(0.1, 0.6, 0.1), Point(0.1, 0.1, 0.6)}}),
         K::Vector_3(0, 0, 0));
  // share vertex 0: glue the second block's first vertex onto the first's
  for(auto& t : mesh.tetrahedra())
    for(auto& v : t.vertices)
      if(v == 4)
        v = 0;
  for(auto& f : mesh.boundary_triangles())
    for(auto& v : f.vertices)
      if(v == 4)
        v = 0;
  mesh.points().erase(mesh.points().begin() + 4);
  for(auto& t : mesh.tetrahedra())
    for(auto& v : t.vertices)
      if(v > 4)
        --v;
  for(auto& f : mesh.boundary_triangles())
    for(auto& v : f.vertices)
      if(v > 4)
        --v;

  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::boundary_self_intersection), std::size_t(0));
  EXPECT_EQ(report.count(Defect_kind::nonconforming_face), std::size_t(0));
  EXPECT_EQ(report.count(Defect_kind::open_boundary), std::size_t(0));
  EXPECT_EQ(report.count(Defect_kind::volume_mismatch), std::size_t(0));
  EXPECT_GT(report.count(Defect_kind::overlapping_cells), std::size_t(0)) << text_of(report);
  EXPECT_TRUE(mentions(report, Defect_kind::overlapping_cells, {"tetrahedron 0", "meets boundary triangle", "of tetrahedron 1"}));
}

TEST(CheckMesh, CellTouchingABoundaryFaceFromOutsideIsReported)
{
  // Tetrahedron 0 stands on the floor z = 0, whose triangle is a boundary face.
  // Tetrahedron 1 hangs below it, sharing a vertex or an edge with it, and
  // touches the floor triangle where they share nothing.
  const std::array<Point, 4> upper{{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0.2, 0.2, 1)}};
  {
    SCOPED_TRACE("a vertex on the face");
    Mesh mesh;
    for(const Point& p : upper)
      mesh.add_vertex(p);
    mesh.add_tetrahedron(0, 1, 2, 3);
    for(const Point& p : {Point(0.3, 0.3, 0), Point(-0.5, 0.2, -1), Point(0.2, -0.5, -1)})
      mesh.add_vertex(p);
    std::array<Vertex_index, 4> t{{0, 4, 5, 6}};
    if(CGAL::orientation(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3])) != CGAL::POSITIVE)
      std::swap(t[2], t[3]);
    mesh.add_tetrahedron(t[0], t[1], t[2], t[3]);
    close_with_boundary(mesh);
    const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
    EXPECT_TRUE(mentions(report, Defect_kind::overlapping_cells, {"tetrahedron 1", "meets boundary triangle",
                                                                 "of tetrahedron 0"}))
      << text_of(report);
  }
  {
    SCOPED_TRACE("a face on the face");
    Mesh mesh;
    for(const Point& p : upper)
      mesh.add_vertex(p);
    mesh.add_tetrahedron(0, 1, 2, 3);
    for(const Point& p : {Point(0.3, 0.3, 0), Point(0.4, 0.1, -1)})
      mesh.add_vertex(p);
    std::array<Vertex_index, 4> t{{0, 1, 4, 5}};
    if(CGAL::orientation(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3])) != CGAL::POSITIVE)
      std::swap(t[2], t[3]);
    mesh.add_tetrahedron(t[0], t[1], t[2], t[3]);
    close_with_boundary(mesh);
    const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
    EXPECT_TRUE(mentions(report, Defect_kind::overlapping_cells, {"tetrahedron 1", "meets boundary triangle",
                                                                 "of tetrahedron 0"}))
      << text_of(report);
    EXPECT_GT(report.count(Defect_kind::boundary_self_intersection), std::size_t(0));
  }
}

TEST(CheckMesh, BoundaryFaceWithoutPatchIsUntagged)
{
  Mesh mesh = SSM::make_layered_box_mesh(small_box());
  mesh.boundary_triangles()[3].patch = 99;
  mesh.boundary_quadrilaterals()[2].patch = -1;
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::untagged_boundary_face), std::size_t(2));
  EXPECT_EQ(report.number_of_defects(), std::size_t(2)) << text_of(report);
  EXPECT_TRUE(mentions(report, Defect_kind::untagged_boundary_face, {"boundary triangle 3", "patch id 99"}));
  EXPECT_TRUE(mentions(report, Defect_kind::untagged_boundary_face, {"boundary quadrilateral 2", "patch id -1"}));
}

TEST(CheckMesh, TriangleOnHalfAQuadrilateralIsNonconforming)
{
  Mesh mesh;
  for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(1, 0, 1), Point(0, 1, 1),
                        Point(0.5, -0.5, 0.3)})
    mesh.add_vertex(p);
  mesh.add_prism({0, 1, 2, 3, 4, 5});
  mesh.add_tetrahedron(0, 1, 4, 6); // its face (0,4,1) lies on the prism's quadrilateral (0,1,4,3)
  close_with_boundary(mesh);
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_GT(report.count(Defect_kind::nonconforming_face), std::size_t(0));
  EXPECT_TRUE(mentions(report, Defect_kind::nonconforming_face, {"tetrahedron 0", "lies on half of", "prism 0"}))
    << text_of(report);
  EXPECT_EQ(report.count(Defect_kind::open_face), std::size_t(0));
}

TEST(CheckMesh, TwoCellsOnTheSameSideOfAFaceAreNonconforming)
{
  Mesh mesh;
  for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0.2, 0.2, 1), Point(0.3, 0.3, 2)})
    mesh.add_vertex(p);
  mesh.add_tetrahedron(0, 1, 2, 3);
  mesh.add_tetrahedron(0, 1, 2, 4);
  close_with_boundary(mesh);
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_TRUE(mentions(report, Defect_kind::nonconforming_face, {"tetrahedron 0", "tetrahedron 1", "same orientation"}))
    << text_of(report);
}

TEST(CheckMesh, DuplicateAndUnusedVertices)
{
  Mesh mesh = SSM::make_layered_box_mesh(small_box());
  const Vertex_index copy = mesh.add_vertex(mesh.point(7));
  SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::duplicate_vertex), std::size_t(1));
  EXPECT_TRUE(mentions(report, Defect_kind::duplicate_vertex,
                       {"vertex " + std::to_string(copy) + " has the same coordinates as vertex 7"}))
    << text_of(report);
  EXPECT_EQ(report.count(Defect_kind::unused_vertex), std::size_t(1));

  mesh.point(copy) = Point(10, 10, 10);
  report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::duplicate_vertex), std::size_t(0));
  EXPECT_EQ(report.count(Defect_kind::unused_vertex), std::size_t(1));
  EXPECT_EQ(report.number_of_defects(), std::size_t(1));
  EXPECT_TRUE(mentions(report, Defect_kind::unused_vertex, {"vertex " + std::to_string(copy) + " "}));
}

TEST(CheckMesh, IndexOutOfRangeAndRepeatedVertexAreReportedWithoutCrashing)
{
  Mesh mesh = SSM::make_layered_box_mesh(small_box());
  mesh.tetrahedra()[5].vertices[2] = 999999;
  mesh.boundary_quadrilaterals()[1].vertices[0] = 888888;
  mesh.prisms()[2].vertices[4] = mesh.prisms()[2].vertices[0];
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::index_out_of_range), std::size_t(2));
  EXPECT_TRUE(mentions(report, Defect_kind::index_out_of_range, {"tetrahedron 5", "refers to vertex 999999"}));
  EXPECT_TRUE(mentions(report, Defect_kind::index_out_of_range, {"boundary quadrilateral 1", "888888"}));
  EXPECT_EQ(report.count(Defect_kind::repeated_vertex_in_cell), std::size_t(1));
  EXPECT_TRUE(mentions(report, Defect_kind::repeated_vertex_in_cell, {"prism 2", "twice"}));
}

TEST(CheckMesh, NonFiniteCoordinatesAreReportedWithoutCrashing)
{
  Mesh mesh = SSM::make_layered_box_mesh(small_box());
  mesh.point(10) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  mesh.point(20) = Point(0, std::numeric_limits<double>::infinity(), 0);
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_EQ(report.count(Defect_kind::non_finite_coordinate), std::size_t(2));
  EXPECT_TRUE(mentions(report, Defect_kind::non_finite_coordinate, {"vertex 10 ", "nan"}));
  EXPECT_TRUE(mentions(report, Defect_kind::non_finite_coordinate, {"vertex 20 ", "inf"}));
  EXPECT_TRUE(report.quality.computed);
}

TEST(CheckMesh, CrossingBoundariesSelfIntersect)
{
  // Two tetrahedra sharing vertex 0; the second pokes through a face of the first.
  Mesh mesh;
  for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(0.8, 0.8, 0.8),
                        Point(0.1, 0.5, 0.2), Point(0.5, 0.1, 0.2)})
    mesh.add_vertex(p);
  mesh.add_tetrahedron(0, 1, 2, 3);
  std::array<Vertex_index, 4> t{{0, 4, 5, 6}};
  if(CGAL::orientation(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3])) != CGAL::POSITIVE)
    std::swap(t[2], t[3]);
  mesh.add_tetrahedron(t[0], t[1], t[2], t[3]);
  close_with_boundary(mesh);
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  EXPECT_GT(report.count(Defect_kind::boundary_self_intersection), std::size_t(0)) << text_of(report);
  // The second tetrahedron's apex (0.8, 0.8, 0.8) pokes through the first's face (1 2 3).
  std::size_t pierced = mesh.boundary_triangles().size();
  for(std::size_t i = 0; i < mesh.boundary_triangles().size(); ++i) {
    std::array<Vertex_index, 3> v = mesh.boundary_triangles()[i].vertices;
    std::sort(v.begin(), v.end());
    if(v == std::array<Vertex_index, 3>{{1, 2, 3}})
      pierced = i;
  }
  ASSERT_LT(pierced, mesh.boundary_triangles().size());
  EXPECT_TRUE(mentions(report, Defect_kind::boundary_self_intersection,
                       {"boundary triangle " + std::to_string(pierced) + " ", "intersect"}))
    << text_of(report);
  EXPECT_EQ(report.count(Defect_kind::nonconforming_face), std::size_t(0));
}

TEST(CheckMesh, DefectsAreAllCountedButOnlyTheFirstListed)
{
  Mesh mesh = SSM::make_layered_box_mesh(small_box());
  for(auto& f : mesh.boundary_triangles())
    f.patch = 42;
  SSM::Check_options options;
  options.max_defects_listed = 3;
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh, options);
  EXPECT_EQ(report.count(Defect_kind::untagged_boundary_face), mesh.boundary_triangles().size());
  EXPECT_EQ(report.defects.size(), std::size_t(3));
  EXPECT_NE(text_of(report).find("more not listed"), std::string::npos);
}

// ---- properties -------------------------------------------------------------

TEST(CheckMeshProperty, RigidMotionsKeepTheLayeredBoxValid)
{
  const Mesh original = SSM::make_layered_box_mesh(small_box());
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> unit(-1, 1);
  for(int trial = 0; trial < 8; ++trial) {
    // a random rotation (unit quaternion) and translation
    double q[4];
    double norm = 0;
    do {
      norm = 0;
      for(double& c : q) {
        c = unit(random);
        norm += c * c;
      }
    } while(norm < 1e-3 || norm > 1);
    for(double& c : q)
      c /= std::sqrt(norm);
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    const double shift[3] = {100 * unit(random), 100 * unit(random), 100 * unit(random)};
    Mesh moved = original;
    for(Point& p : moved.points()) {
      const double v[3] = {p.x(), p.y(), p.z()};
      double out[3];
      for(int i = 0; i < 3; ++i)
        out[i] = r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2] + shift[i];
      p = Point(out[0], out[1], out[2]);
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_valid_without_warnings(moved);
  }
}

TEST(CheckMeshProperty, MovedInteriorVertexIsValidOrReportedAsTheOrientationsSay)
{
  const Mesh original = SSM::make_layered_box_mesh(small_box());
  std::vector<char> on_boundary(original.number_of_vertices(), 0);
  for(const auto& f : original.boundary_triangles())
    for(Vertex_index v : f.vertices)
      on_boundary[v] = 1;
  for(const auto& f : original.boundary_quadrilaterals())
    for(Vertex_index v : f.vertices)
      on_boundary[v] = 1;
  std::vector<Vertex_index> interior;
  for(std::size_t v = 0; v < on_boundary.size(); ++v)
    if(!on_boundary[v])
      interior.push_back(Vertex_index(v));
  ASSERT_FALSE(interior.empty());

  std::mt19937 random(2026);
  std::uniform_real_distribution<double> unit(-1, 1);
  int number_valid = 0, number_invalid = 0;
  for(int trial = 0; trial < 40; ++trial) {
    Mesh mesh = original;
    const Vertex_index moved = interior[std::size_t(random() % interior.size())];
    // shortest edge at the vertex: the scale of the move
    double shortest = std::numeric_limits<double>::infinity();
    auto edges_of = [&](const auto& cells) {
      for(const auto& c : cells)
        if(std::count(c.vertices.begin(), c.vertices.end(), moved))
          for(Vertex_index v : c.vertices)
            if(v != moved)
              shortest = std::min(shortest, std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(v),
                                                                                             mesh.point(moved)))));
    };
    edges_of(mesh.tetrahedra());
    edges_of(mesh.prisms());
    const double scale = 1.5 * shortest * std::abs(unit(random));
    mesh.point(moved) = mesh.point(moved) + K::Vector_3(scale * unit(random), scale * unit(random), scale * unit(random));

    // brute force: the orientation of every tetrahedron of every admissible split
    std::size_t expected_inverted = 0, expected_invalid_split = 0;
    auto classify = [&](const auto& cells, auto splits_tag) {
      using Splits = decltype(splits_tag);
      for(const auto& c : cells) {
        int positive_splits = 0;
        for(int s = 0; s < Splits::number_of_splits; ++s) {
          bool positive = true;
          for(int k = 0; k < Splits::tetrahedra_per_split; ++k) {
            const int* t = Splits::tetrahedron[Splits::split[s][k]];
            positive = positive && CGAL::orientation(mesh.point(c.vertices[t[0]]), mesh.point(c.vertices[t[1]]),
                                                     mesh.point(c.vertices[t[2]]),
                                                     mesh.point(c.vertices[t[3]])) == CGAL::POSITIVE;
          }
          positive_splits += positive;
        }
        if(positive_splits == 0)
          ++expected_inverted;
        else if(positive_splits < Splits::number_of_splits)
          ++expected_invalid_split;
      }
    };
    classify(mesh.tetrahedra(), SSM::internal::Cell_splits<4>());
    classify(mesh.prisms(), SSM::internal::Cell_splits<6>());

    const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", vertex " + std::to_string(moved));
    EXPECT_EQ(report.count(Defect_kind::inverted_cell), expected_inverted);
    EXPECT_EQ(report.count(Defect_kind::invalid_split), expected_invalid_split);
    if(expected_inverted + expected_invalid_split == 0) {
      ++number_valid;
      EXPECT_TRUE(report.valid()) << text_of(report);
    } else {
      ++number_invalid;
      EXPECT_FALSE(report.valid());
    }
  }
  // the moves are large enough to break some cells and small enough to spare others
  EXPECT_GT(number_valid, 0);
  EXPECT_GT(number_invalid, 0);
}

// ---- quality figures --------------------------------------------------------

TEST(MeshQuality, RegularTetrahedron)
{
  Mesh mesh = single_tetrahedron({{Point(1, 1, 1), Point(1, -1, -1), Point(-1, 1, -1), Point(-1, -1, 1)}});
  if(CGAL::orientation(mesh.point(0), mesh.point(1), mesh.point(2), mesh.point(3)) != CGAL::POSITIVE) {
    mesh = single_tetrahedron({{Point(1, 1, 1), Point(1, -1, -1), Point(-1, -1, 1), Point(-1, 1, -1)}});
  }
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  ASSERT_TRUE(report.valid()) << text_of(report);
  const SSM::Quality_report& q = report.quality;
  const SSM::Cell_type_quality& tet = q.of(SSM::Cell_type::tetrahedron);
  const double dihedral = std::acos(1.0 / 3.0) * 180 / pi; // 70.528779...
  EXPECT_EQ(tet.count, std::size_t(1));
  EXPECT_EQ(tet.count_by_region[std::size_t(SSM::Cell_region::interior)], std::size_t(1));
  EXPECT_NEAR(tet.dihedral_angle.min, dihedral, 1e-9);
  EXPECT_NEAR(tet.dihedral_angle.max, dihedral, 1e-9);
  EXPECT_NEAR(dihedral, 70.5288, 1e-4);
  EXPECT_NEAR(tet.aspect_ratio.max, 1.0, 1e-12);
  EXPECT_NEAR(tet.volume.min, 8.0 / 3.0, 1e-12); // edge 2 sqrt(2)
  EXPECT_EQ(q.tetrahedron_dihedral_histogram[8], std::size_t(6)); // the bin 70-80
  EXPECT_EQ(q.number_of_interior_faces, std::size_t(0));
  EXPECT_EQ(q.number_of_boundary_faces, std::size_t(4));
  EXPECT_NEAR(q.max_boundary_skewness, 0.0, 1e-12);
  EXPECT_EQ(q.of(SSM::Cell_type::prism).count, std::size_t(0));
}

TEST(MeshQuality, RightPrism)
{
  // equilateral base of side 1, height 2
  Mesh mesh;
  const double h = std::sqrt(3.0) / 2;
  for(double z : {0.0, 2.0}) {
    mesh.add_vertex(Point(0, 0, z));
    mesh.add_vertex(Point(1, 0, z));
    mesh.add_vertex(Point(0.5, h, z));
  }
  mesh.add_prism({0, 1, 2, 3, 4, 5}, SSM::Cell_region::boundary_layer, 1);
  close_with_boundary(mesh);
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  ASSERT_TRUE(report.valid()) << text_of(report);
  const SSM::Cell_type_quality& prism = report.quality.of(SSM::Cell_type::prism);
  EXPECT_EQ(prism.count, std::size_t(1));
  EXPECT_NEAR(prism.volume.min, std::sqrt(3.0) / 4 * 2, 1e-12);
  EXPECT_NEAR(prism.dihedral_angle.min, 60.0, 1e-9);
  EXPECT_NEAR(prism.dihedral_angle.max, 90.0, 1e-9);
  EXPECT_NEAR(prism.aspect_ratio.max, 2.0, 1e-12);
  EXPECT_NEAR(report.quality.min_face_flatness, 1.0, 1e-12);
  ASSERT_EQ(report.quality.layers.size(), std::size_t(1));
  EXPECT_EQ(report.quality.layers[0].layer, 1);
  EXPECT_NEAR(report.quality.layers[0].height.mean(), 2.0, 1e-12);
}

TEST(MeshQuality, ShearedPrismStackNonOrthogonalityAndSkewness)
{
  // A right prism of height 1 below a prism sheared by 1 along x (height 1).
  // Cell centres (exact centroids: all faces are plane) differ by d = (0.5, 0, 1),
  // so the shared face is atan(0.5) = 26.565 degrees non-orthogonal. The line of
  // centres crosses it 0.25 from its centroid, and the face reaches 0.5 from its
  // centroid in that direction: skewness 0.25 / 0.5 = 0.5.
  Mesh mesh;
  const double h = std::sqrt(3.0) / 2;
  const double shift[3] = {0, 0, 1};
  for(int level = 0; level < 3; ++level) {
    mesh.add_vertex(Point(shift[level], 0, level));
    mesh.add_vertex(Point(1 + shift[level], 0, level));
    mesh.add_vertex(Point(0.5 + shift[level], h, level));
  }
  mesh.add_prism({0, 1, 2, 3, 4, 5}, SSM::Cell_region::boundary_layer, 1);
  mesh.add_prism({3, 4, 5, 6, 7, 8}, SSM::Cell_region::boundary_layer, 2);
  close_with_boundary(mesh);
  const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
  ASSERT_TRUE(report.valid()) << text_of(report);
  const SSM::Quality_report& q = report.quality;
  EXPECT_EQ(q.number_of_interior_faces, std::size_t(1));
  EXPECT_NEAR(q.max_non_orthogonality, std::atan(0.5) * 180 / pi, 1e-9);
  EXPECT_NEAR(q.average_non_orthogonality, std::atan(0.5) * 180 / pi, 1e-9);
  EXPECT_NEAR(q.max_interior_skewness, 0.5, 1e-12);
  EXPECT_NEAR(q.max_neighbour_volume_ratio, 1.0, 1e-12);
  ASSERT_EQ(q.layers.size(), std::size_t(2));
  EXPECT_NEAR(q.layers[0].height.max, 1.0, 1e-12);
  EXPECT_NEAR(q.layers[1].height.max, std::sqrt(2.0), 1e-12); // lateral edges of the sheared prism
}

TEST(MeshQuality, LayeredBoxLayersAndCounts)
{
  const SSM::Layered_box_options o;
  const SSM::Mesh_check_report report = SSM::check_mesh(SSM::make_layered_box_mesh(o));
  ASSERT_TRUE(report.valid());
  const SSM::Quality_report& q = report.quality;
  EXPECT_EQ(q.of(SSM::Cell_type::prism).count, std::size_t(2 * o.cells_x * o.cells_y * o.layers));
  EXPECT_EQ(q.of(SSM::Cell_type::prism).count_by_region[std::size_t(SSM::Cell_region::boundary_layer)],
            std::size_t(2 * o.cells_x * o.cells_y * o.layers));
  EXPECT_EQ(q.of(SSM::Cell_type::tetrahedron).count, std::size_t(6 * o.cells_x * o.cells_y * o.cells_z));
  ASSERT_EQ(q.layers.size(), std::size_t(o.layers));
  double height = o.first_layer_height;
  for(int k = 0; k < o.layers; ++k, height *= o.growth_ratio) {
    EXPECT_EQ(q.layers[k].layer, k + 1);
    EXPECT_EQ(q.layers[k].number_of_cells, std::size_t(2 * o.cells_x * o.cells_y));
    EXPECT_NEAR(q.layers[k].height.min, height, 1e-12);
    EXPECT_NEAR(q.layers[k].height.max, height, 1e-12);
    // edge ratio: the diagonal of a floor square over the layer height
    EXPECT_NEAR(q.layers[k].aspect_ratio.max, std::hypot(0.25, 0.25) / height, 1e-9);
  }
  // prisms on the floor grid are right prisms: orthogonal to each other
  EXPECT_GT(q.number_of_interior_faces, std::size_t(0));
  std::size_t histogram_total = 0;
  for(std::size_t c : q.tetrahedron_dihedral_histogram)
    histogram_total += c;
  EXPECT_EQ(histogram_total, 6 * q.of(SSM::Cell_type::tetrahedron).count);
}

TEST(MeshQuality, ReportIsPrintedAsAlignedTables)
{
  const SSM::Mesh_check_report report = SSM::check_mesh(SSM::make_layered_box_mesh(small_box()));
  const std::string text = text_of(report);
  EXPECT_NE(text.find("Mesh check: VALID"), std::string::npos);
  EXPECT_NE(text.find("Boundary layers"), std::string::npos);
  EXPECT_NE(text.find("max non-orthogonality"), std::string::npos);
  // The rows of the cell table have the same width.
  std::istringstream lines(text);
  std::string line;
  std::vector<std::size_t> widths;
  bool in_cells = false;
  while(std::getline(lines, line)) {
    if(line == "Cells") {
      in_cells = true;
      continue;
    }
    if(in_cells && line.rfind("  ", 0) != 0)
      break;
    if(in_cells)
      widths.push_back(line.size());
  }
  ASSERT_EQ(widths.size(), std::size_t(5)); // header, three types, total
  for(std::size_t w : widths)
    EXPECT_EQ(w, widths[0]);
}

// The face checks compare quadrilaterals by their cycles: a rotation is the same face, the reversed
// cycle is the face turned over, and the two other cycles through the same four vertices are other
// polygons.
TEST(CheckMesh, QuadrilateralsOnTheSameFourVerticesMatchOnlyAsTheSameCycle)
{
  const Mesh base = SSM::make_layered_box_mesh(small_box());
  ASSERT_FALSE(base.boundary_quadrilaterals().empty());
  const auto q = base.boundary_quadrilaterals()[0].vertices;
  for(int shift = 1; shift < 4; ++shift) {
    Mesh mesh = base;
    for(int k = 0; k < 4; ++k)
      mesh.boundary_quadrilaterals()[0].vertices[std::size_t(k)] = q[std::size_t((k + shift) % 4)];
    const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
    EXPECT_TRUE(report.valid()) << "rotated by " << shift << ": " << text_of(report);
    EXPECT_TRUE(report.warnings.empty()) << "rotated by " << shift << ": " << text_of(report);
  }
  {
    Mesh mesh = base;
    mesh.boundary_quadrilaterals()[0].vertices = {{q[0], q[3], q[2], q[1]}};
    const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
    EXPECT_TRUE(report.valid()) << text_of(report); // turned over: a warning (its edges run against its neighbours')
    EXPECT_TRUE(std::any_of(report.warnings.begin(), report.warnings.end(), [](const std::string& w) {
      return w.find("1 boundary faces are oriented into the domain") != std::string::npos;
    })) << text_of(report);
  }
  for(const std::array<Vertex_index, 4>& other : {std::array<Vertex_index, 4>{{q[0], q[2], q[1], q[3]}},
                                                  std::array<Vertex_index, 4>{{q[0], q[1], q[3], q[2]}},
                                                  std::array<Vertex_index, 4>{{q[1], q[0], q[2], q[3]}}}) {
    Mesh mesh = base;
    mesh.boundary_quadrilaterals()[0].vertices = other;
    const SSM::Mesh_check_report report = SSM::check_mesh(mesh);
    EXPECT_TRUE(mentions(report, Defect_kind::nonconforming_face,
                         {"boundary quadrilateral 0", "different quadrilaterals on the same four vertices"}))
      << text_of(report);
  }
}

// The face records, their groups and the cells' boxes and classes are made on all cores in chunks
// once a mesh has more than 65536 of them: a mesh that large, broken in several ways spread over
// it, gets the same report, defect by defect, with one thread and with all.
TEST(CheckMesh, OneThreadAndAllThreadsGiveTheSameReportOnALargeBrokenMesh)
{
#ifdef CGAL_LINKED_WITH_TBB
  Mesh mesh = SSM::make_layered_box_mesh(box_options(48, 24, 10, 6, 0.01));
  ASSERT_GT(mesh.number_of_cells(), std::size_t(1) << 16);
  auto& tetrahedra = mesh.tetrahedra();
  auto& prisms = mesh.prisms();
  ASSERT_GT(tetrahedra.size(), std::size_t(1000));
  ASSERT_GT(prisms.size(), std::size_t(1000));
  for(std::size_t i = 17; i < tetrahedra.size(); i += tetrahedra.size() / 7) // inverted
    std::swap(tetrahedra[i].vertices[0], tetrahedra[i].vertices[1]);
  tetrahedra.push_back(tetrahedra[tetrahedra.size() / 2]); // a face on three cells
  tetrahedra.erase(tetrahedra.begin() + std::ptrdiff_t(tetrahedra.size() / 3)); // open faces
  std::swap(prisms[prisms.size() / 4].vertices[3], prisms[prisms.size() / 4].vertices[4]);
  auto& quadrilaterals = mesh.boundary_quadrilaterals();
  for(std::size_t i = 5; i < quadrilaterals.size(); i += quadrilaterals.size() / 5) // other polygons
    std::swap(quadrilaterals[i].vertices[1], quadrilaterals[i].vertices[2]);
  auto& triangles = mesh.boundary_triangles();
  for(std::size_t i = 3; i < triangles.size(); i += triangles.size() / 9) // turned into the domain
    std::swap(triangles[i].vertices[1], triangles[i].vertices[2]);

  SSM::Check_options list_all;
  list_all.max_defects_listed = 100000;
  list_all.always_test_cell_pairs = true;
  const SSM::Mesh_check_report all = SSM::check_mesh(mesh, list_all);
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const SSM::Mesh_check_report one = SSM::check_mesh(mesh, list_all);
  EXPECT_FALSE(all.valid());
  for(Defect_kind kind : {Defect_kind::inverted_cell, Defect_kind::nonconforming_face, Defect_kind::open_face})
    EXPECT_GT(all.count(kind), std::size_t(0)) << text_of(all);
  EXPECT_EQ(all.defect_counts, one.defect_counts);
  ASSERT_EQ(all.defects.size(), one.defects.size());
  for(std::size_t i = 0; i < all.defects.size(); ++i) {
    EXPECT_EQ(all.defects[i].kind, one.defects[i].kind) << i;
    EXPECT_EQ(all.defects[i].message, one.defects[i].message) << i;
  }
  EXPECT_EQ(all.warnings, one.warnings);
  EXPECT_EQ(all.quality.max_skewness, one.quality.max_skewness);
  EXPECT_EQ(all.quality.max_non_orthogonality, one.quality.max_non_orthogonality);
  EXPECT_EQ(all.cell_volume, one.cell_volume);
#else
  GTEST_SKIP() << "built without TBB: one thread only";
#endif
}
