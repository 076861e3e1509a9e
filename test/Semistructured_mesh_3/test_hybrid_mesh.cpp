// Tests of the Hybrid_mesh_3 type: vertex-order conventions and the layered box.
#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <gtest/gtest.h>

#include <map>

namespace SSM = CGAL::Semistructured_mesh_3;
using Mesh = CGAL::Hybrid_mesh_3<>;
using K = Mesh::Geom_traits;
using Point = Mesh::Point_3;

// Every local face of the reference cells must point away from the cell centroid:
// the centroid lies on the negative side of each face.
template <int N>
void expect_faces_outward(const std::array<Point, N>& p)
{
  using Faces = SSM::Cell_faces<N>;
  K::Vector_3 c(0, 0, 0);
  for(const auto& q : p)
    c = c + (q - CGAL::ORIGIN) / N;
  const Point centroid = CGAL::ORIGIN + c;
  for(int f = 0; f < Faces::number_of_faces; ++f) {
    const Point& a = p[Faces::face[f][0]];
    const Point& b = p[Faces::face[f][1]];
    const Point& d = p[Faces::face[f][2]];
    EXPECT_EQ(CGAL::orientation(a, b, d, centroid), CGAL::NEGATIVE) << "cell of " << N << " vertices, face " << f;
  }
}

TEST(HybridMesh, LocalFacesPointOutward)
{
  expect_faces_outward<4>({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)});
  expect_faces_outward<5>({Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0.5, 0.5, 1)});
  expect_faces_outward<6>(
    {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(1, 0, 1), Point(0, 1, 1)});
}

TEST(HybridMesh, PatchesAreNamedOnce)
{
  Mesh m;
  EXPECT_EQ(m.add_patch("wall"), 0);
  EXPECT_EQ(m.add_patch("inlet"), 1);
  EXPECT_EQ(m.add_patch("wall"), 0);
  EXPECT_EQ(m.find_patch("outlet"), -1);
  EXPECT_EQ(m.patch_name(1), "inlet");
  EXPECT_THROW(m.patch_name(7), SSM::Input_error);
}

TEST(HybridMesh, LayeredBoxCountsAndOrientation)
{
  SSM::Layered_box_options o;
  o.cells_x = 3;
  o.cells_y = 2;
  o.cells_z = 2;
  o.layers = 4;
  const Mesh m = SSM::make_layered_box_mesh(o);
  EXPECT_EQ(m.prisms().size(), std::size_t(2 * 3 * 2 * 4));
  EXPECT_EQ(m.tetrahedra().size(), std::size_t(6 * 3 * 2 * 2));
  EXPECT_EQ(m.number_of_vertices(), std::size_t(4 * 3 * (4 + 2 + 1)));
  for(const auto& t : m.tetrahedra())
    EXPECT_EQ(CGAL::orientation(m.point(t.vertices[0]), m.point(t.vertices[1]), m.point(t.vertices[2]),
                                m.point(t.vertices[3])),
              CGAL::POSITIVE);
  for(const auto& p : m.prisms()) {
    EXPECT_EQ(CGAL::orientation(m.point(p.vertices[0]), m.point(p.vertices[1]), m.point(p.vertices[2]),
                                m.point(p.vertices[3])),
              CGAL::POSITIVE);
    EXPECT_GE(p.layer, 1);
    EXPECT_LE(p.layer, 4);
  }
  // Boundary: floor = 2*3*2 triangles; side quads = 4 layers * 2*(3+2) columns.
  std::map<std::string, int> per_patch;
  for(const auto& f : m.boundary_triangles())
    per_patch[m.patch_name(f.patch)]++;
  for(const auto& f : m.boundary_quadrilaterals())
    per_patch[m.patch_name(f.patch)]++;
  EXPECT_EQ(per_patch["floor"], 12);
  EXPECT_EQ(per_patch["ceiling"], 12);
  EXPECT_EQ(m.boundary_quadrilaterals().size(), std::size_t(4 * 2 * (3 + 2)));
  EXPECT_EQ(per_patch["inlet"], 4 * 2 + 2 * 2 * 2); // 4 layers x 2 quads + 2x2 squares x 2 triangles
}

TEST(HybridMesh, LayeredBoxRejectsNonsense)
{
  SSM::Layered_box_options o;
  o.growth_ratio = 7;
  EXPECT_THROW(SSM::make_layered_box_mesh(o), SSM::Input_error);
  o = SSM::Layered_box_options();
  o.first_layer_height = 0.5; // 5 layers of 0.5 * 1.2^k exceed the box height 1
  EXPECT_THROW(SSM::make_layered_box_mesh(o), SSM::Input_error);
  o = SSM::Layered_box_options();
  o.cells_x = 0;
  EXPECT_THROW(SSM::make_layered_box_mesh(o), SSM::Input_error);
}

#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>

TEST(TaggedSurfaceMesh, FacesKeepTheirPatchAndCopiesStayIndependent)
{
  SSM::Tagged_surface_mesh<> s;
  const auto wall = s.add_patch("wall"), inlet = s.add_patch("inlet");
  auto a = s.add_vertex(Point(0, 0, 0)), b = s.add_vertex(Point(1, 0, 0)), c = s.add_vertex(Point(0, 1, 0)),
       d = s.add_vertex(Point(0, 0, 1));
  const auto f0 = s.add_face(a, c, b, wall);
  const auto f1 = s.add_face(a, b, d, inlet);
  EXPECT_EQ(s.patch(f0), wall);
  EXPECT_EQ(s.patch(f1), inlet);
  SSM::Tagged_surface_mesh<> copy = s;
  put(copy.patch_map(), f0, inlet);
  EXPECT_EQ(s.patch(f0), wall);
  EXPECT_EQ(copy.patch(f0), inlet);
  // a third face on edge (a,b) in the same direction is non-manifold
  EXPECT_THROW(s.add_face(a, b, c, wall), SSM::Input_error);
}
