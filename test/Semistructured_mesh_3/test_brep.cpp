// Tests of the discrete B-rep: topology found on simple shapes made in code
// (box, box with a cubic cavity, cylinder, box as one patch), edge shape
// (sharp, convex/concave, dihedral angle), and the geometric queries
// (closest points, smooth normals, tangents, arc length), also from several
// threads at once.
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/validate_tagged_surface.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Random.h>

#include "brep_test_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <thread>

namespace SSM = CGAL::Semistructured_mesh_3;
using brep_test::K;
using brep_test::Point;
using Vector = K::Vector_3;
using Brep = SSM::Brep<K>;

namespace {

double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }
double length(const Vector& v) { return std::sqrt(v.squared_length()); }

} // namespace

TEST(Brep, BoxHasSixSurfacesTwelveEdgesEightVertices)
{
  const auto surface = brep_test::box(4);
  SSM::IO::internal::validate_tagged_surface(surface, "box");
  const Brep brep(surface);
  ASSERT_EQ(brep.number_of_surfaces(), 6u);
  ASSERT_EQ(brep.number_of_edges(), 12u);
  ASSERT_EQ(brep.number_of_vertices(), 8u);
  double total_length = 0;
  for(const auto& e : brep.edges()) {
    EXPECT_NE(e.surfaces[0], e.surfaces[1]);
    EXPECT_FALSE(e.closed);
    EXPECT_GE(e.start_vertex, 0);
    EXPECT_GE(e.end_vertex, 0);
    EXPECT_NE(e.start_vertex, e.end_vertex);
    EXPECT_TRUE(e.sharp);
    EXPECT_EQ(e.convexity, SSM::Edge_convexity::concave); // the inside of a box: layers converge
    EXPECT_NEAR(e.min_dihedral_angle, 90, 1e-9);
    EXPECT_NEAR(e.max_dihedral_angle, 90, 1e-9);
    EXPECT_EQ(e.points.size(), 5u); // 4 grid segments per side
    EXPECT_EQ(e.points.front(), brep.vertex(std::size_t(e.start_vertex)).point);
    EXPECT_EQ(e.points.back(), brep.vertex(std::size_t(e.end_vertex)).point);
    total_length += e.length;
  }
  EXPECT_NEAR(total_length, 4 * (2 + 1 + 1), 1e-12);
  for(const auto& v : brep.vertices())
    EXPECT_EQ(v.edges.size(), 3u);
  for(const auto& s : brep.surfaces()) {
    EXPECT_EQ(s.edges.size(), 4u) << s.name;
    EXPECT_LT(s.max_curvature, 1e-9) << s.name;
  }
  EXPECT_NEAR(brep.surface(std::size_t(surface.find_patch("floor"))).area, 2.0, 1e-12);
  EXPECT_NEAR(brep.bbox_diagonal(), std::sqrt(6.0), 1e-12);
}

TEST(Brep, LeftAndRightSurfacesFollowThePolylineDirection)
{
  const auto surface = brep_test::box(2);
  const Brep brep(surface);
  for(std::size_t i = 0; i < brep.number_of_edges(); ++i) {
    const auto& e = brep.edge(i);
    // Seen from outside the box, the left surface's outward normal, the edge
    // direction and the direction into the left surface form a right-handed frame.
    const Point mid = CGAL::midpoint(e.points[0], e.points[1]);
    const Vector direction = e.points[1] - e.points[0];
    const Vector n_left = brep.normal(std::size_t(e.surfaces[0]), mid);
    const Point into_left = brep.closest_point_on_surface(std::size_t(e.surfaces[0]), mid + CGAL::cross_product(n_left, direction));
    EXPECT_GT(CGAL::cross_product(direction, into_left - mid) * n_left, 0) << "edge " << i;
  }
}

TEST(Brep, CavityEdgesAreConvex)
{
  const auto surface = brep_test::box_with_cavity(3);
  SSM::IO::internal::validate_tagged_surface(surface, "box with cavity");
  const Brep brep(surface);
  EXPECT_EQ(brep.number_of_surfaces(), 12u);
  EXPECT_EQ(brep.number_of_edges(), 24u);
  EXPECT_EQ(brep.number_of_vertices(), 16u);
  int convex = 0, concave = 0;
  for(const auto& e : brep.edges()) {
    const bool on_cube = brep.surface(std::size_t(e.surfaces[0])).name.rfind("cube_", 0) == 0;
    EXPECT_EQ(e.convexity, on_cube ? SSM::Edge_convexity::convex : SSM::Edge_convexity::concave);
    EXPECT_NEAR(e.max_dihedral_angle, on_cube ? 270 : 90, 1e-9);
    EXPECT_NEAR(brep.dihedral_angle(std::size_t(&e - &brep.edges()[0]), e.points[1]), on_cube ? 270 : 90, 1e-9);
    (on_cube ? convex : concave)++;
  }
  EXPECT_EQ(convex, 12);
  EXPECT_EQ(concave, 12);
}

TEST(Brep, OnePatchBoxHasCreasesInsideItsSurface)
{
  const auto surface = brep_test::box(3, Point(1, 1, 1), "walls");
  const Brep brep(surface);
  ASSERT_EQ(brep.number_of_surfaces(), 1u);
  EXPECT_EQ(brep.number_of_edges(), 12u);
  EXPECT_EQ(brep.number_of_vertices(), 8u);
  for(const auto& e : brep.edges()) {
    EXPECT_EQ(e.surfaces[0], 0);
    EXPECT_EQ(e.surfaces[1], 0);
    EXPECT_TRUE(e.sharp);
  }
  // A sharp angle above 90 degrees sees no crease: one surface, no edge.
  SSM::Brep_options blunt;
  blunt.sharp_angle = 95;
  const Brep smooth(surface, blunt);
  EXPECT_EQ(smooth.number_of_edges(), 0u);
  EXPECT_EQ(smooth.number_of_vertices(), 0u);
}

// The lobed mixer's wall is one patch whose two sides meet at the sharp
// trailing edge: two sheets, each closest point taken on its own side, and a
// thin-wall length that grows with the wall's thickness; surfaces that do not
// face themselves have none.
TEST(Brep, ThinWallSidesAreSeparateSheets)
{
  const auto thin = SSM::make_gallery_surface<K>("lobed_mixer?resolution=96");
  const auto thick = SSM::make_gallery_surface<K>("lobed_mixer?resolution=96&mixer_thickness=0.08");
  const Brep brep(thin), thick_brep(thick);
  const std::size_t mixer = std::size_t(thin.find_patch("mixer"));
  std::set<std::size_t> mixer_sheets;
  for(auto f : brep.surface(mixer).faces) {
    mixer_sheets.insert(brep.sheet_of_reference_face(f));
    EXPECT_EQ(brep.surface_of_sheet(brep.sheet_of_reference_face(f)), mixer);
  }
  EXPECT_EQ(mixer_sheets.size(), 2u);
  EXPECT_EQ(brep.number_of_sheets(), brep.number_of_surfaces() + 1);
  // A point inside the wall (radius 0.63 at x = 0.5, on a lobe's crest, where
  // the sides are at 0.611 and 0.651): each sheet gives a point on its own side.
  const Point inside(0.5, 0, 0.63);
  std::set<double> radii;
  for(std::size_t k : mixer_sheets) {
    const Point p = brep.closest_point_on_sheet(k, inside);
    EXPECT_EQ(brep.sheet_at(mixer, p), k);
    radii.insert(std::hypot(p.y(), p.z()));
  }
  ASSERT_EQ(radii.size(), 2u);
  EXPECT_GT(*radii.rbegin() - *radii.begin(), 0.03); // the wall is 0.04 thick, lobes start flat
  const double thin_length = brep.surface(mixer).thin_wall_edge_length;
  const double thick_length = thick_brep.surface(mixer).thin_wall_edge_length;
  EXPECT_TRUE(std::isfinite(thin_length));
  EXPECT_GT(thick_length, 1.2 * thin_length);
  // The casing and the flat ends do not face themselves; the plug (a solid
  // of radius 0.25) is thicker than the wall.
  for(const char* name : {"casing", "inlet_core", "inlet_bypass", "outlet"})
    EXPECT_FALSE(std::isfinite(brep.surface(std::size_t(thin.find_patch(name))).thin_wall_edge_length)) << name;
  EXPECT_GT(brep.surface(std::size_t(thin.find_patch("plug"))).thin_wall_edge_length, 2 * thin_length);
  const Brep box(brep_test::box(2));
  for(const auto& s : box.surfaces())
    EXPECT_FALSE(std::isfinite(s.thin_wall_edge_length)) << s.name;
}

TEST(Brep, CylinderRimsAreClosedEdgesWithoutVertices)
{
  const double r = 1.5;
  const auto surface = brep_test::cylinder(64, 4, r, 2);
  SSM::IO::internal::validate_tagged_surface(surface, "cylinder");
  const Brep brep(surface);
  ASSERT_EQ(brep.number_of_surfaces(), 3u);
  ASSERT_EQ(brep.number_of_edges(), 2u);
  EXPECT_EQ(brep.number_of_vertices(), 0u);
  for(const auto& e : brep.edges()) {
    EXPECT_TRUE(e.closed);
    EXPECT_EQ(e.start_vertex, -1);
    EXPECT_EQ(e.points.front(), e.points.back());
    EXPECT_EQ(e.points.size(), 65u);
    EXPECT_NEAR(e.min_dihedral_angle, 90, 1e-9);
    EXPECT_EQ(e.convexity, SSM::Edge_convexity::concave);
    EXPECT_NEAR(e.max_curvature, 1 / r, 0.01 / r); // polygon of 64 sides
  }
  const auto& side = brep.surface(std::size_t(surface.find_patch("side")));
  EXPECT_NEAR(side.max_curvature, 1 / r, 0.01 / r);
  EXPECT_LT(brep.surface(std::size_t(surface.find_patch("top"))).max_curvature, 1e-9);
}

TEST(Brep, SmoothNormalsAreInterpolatedNotFlat)
{
  const double r = 1;
  const auto surface = brep_test::cylinder(16, 2, r, 2);
  const Brep brep(surface);
  const std::size_t side = std::size_t(surface.find_patch("side"));
  const std::size_t top = std::size_t(surface.find_patch("top"));
  // Halfway between two ring vertices the flat facet normal is radial at the
  // facet's middle angle; the interpolated normal follows the point's angle.
  CGAL::Random random(7);
  double worst_smooth = 0, worst_flat = 0;
  for(int i = 0; i < 50; ++i) {
    const double a = random.get_double(0, 2 * CGAL_PI), z = random.get_double(0.3, 1.7);
    const Point p(1.2 * std::cos(a), 1.2 * std::sin(a), z);
    const auto location = brep.locate_on_surface(side, p);
    const Vector radial(location.point.x(), location.point.y(), 0);
    const Vector expected = radial / length(radial);
    const Vector smooth = brep.normal(location);
    EXPECT_NEAR(length(smooth), 1, 1e-12);
    worst_smooth = (std::max)(worst_smooth, length(smooth - expected));
    worst_flat = (std::max)(worst_flat, length(brep.face_normal(location.face) - expected));
  }
  EXPECT_LT(worst_smooth, 0.03);
  EXPECT_GT(worst_flat, 0.15); // 16 facets: the flat normal is off by up to 11 degrees
  // The rim is sharp: the top's normal stays vertical up to the rim, the side's horizontal.
  const Point on_rim(r, 0, 2);
  EXPECT_LT(length(brep.normal(top, on_rim) - Vector(0, 0, 1)), 1e-12);
  EXPECT_LT(std::abs(brep.normal(side, on_rim).z()), 1e-12);
}

TEST(Brep, ClosestPointsLieOnTheReferenceGeometry)
{
  const auto surface = brep_test::cylinder(32, 3, 1, 2);
  const Brep brep(surface);
  CGAL::Random random(3);
  for(int i = 0; i < 100; ++i) {
    const Point p(random.get_double(-2, 2), random.get_double(-2, 2), random.get_double(-1, 3));
    const auto [s, q] = brep.closest_point_on_any_surface(p);
    EXPECT_LT(std::sqrt(brep.squared_distance_to_reference(q)), 1e-12 * brep.bbox_diagonal());
    const Point on_s = brep.closest_point_on_surface(s, p);
    EXPECT_NEAR(distance(on_s, p), distance(q, p), 1e-12);
    for(std::size_t e = 0; e < brep.number_of_edges(); ++e) {
      const Point on_e = brep.closest_point_on_edge(e, p);
      // no polyline vertex is closer than the closest point
      for(const Point& v : brep.edge(e).points)
        EXPECT_LE(distance(on_e, p), distance(v, p) + 1e-12);
      // arc length and point at arc length agree
      EXPECT_LT(distance(brep.point_on_edge(e, brep.arc_length_on_edge(e, p)), on_e), 1e-12);
      // the tangent is along the rim circle: horizontal and orthogonal to the radius
      const Vector t = brep.tangent(e, p);
      EXPECT_NEAR(length(t), 1, 1e-12);
      EXPECT_LT(std::abs(t.z()), 1e-12);
      EXPECT_LT(std::abs(t * Vector(on_e.x(), on_e.y(), 0)), 0.02);
    }
  }
}

TEST(Brep, ReferenceVerticesAreClassified)
{
  const auto surface = brep_test::box(4);
  const Brep brep(surface);
  const auto& mesh = brep.reference_mesh();
  int counts[3] = {0, 0, 0};
  for(auto v : mesh.vertices()) {
    const int dimension = brep.reference_vertex_dimension(v);
    const int entity = brep.reference_vertex_entity(v);
    ASSERT_GE(dimension, 0);
    ASSERT_LE(dimension, 2);
    ++counts[dimension];
    const Point& p = mesh.point(v);
    if(dimension == 0)
      EXPECT_EQ(brep.vertex(std::size_t(entity)).point, p);
    else if(dimension == 1)
      EXPECT_EQ(brep.closest_point_on_edge(std::size_t(entity), p), p);
    else
      EXPECT_EQ(brep.closest_point_on_surface(std::size_t(entity), p), p);
  }
  EXPECT_EQ(counts[0], 8);
  EXPECT_EQ(counts[1], 12 * 3);          // 3 inner grid points on each of the 12 edges
  EXPECT_EQ(counts[2], 2 * (9 + 9 + 9)); // 3x3 inner grid points on each side
}

TEST(Brep, RotatedInputGivesTheSameBrep)
{
  auto surface = brep_test::box_with_cavity(2);
  const Brep before(surface);
  const double c = std::cos(0.7), s = std::sin(0.7);
  const CGAL::Aff_transformation_3<K> rotation(c, -s, 0, s * 0.6, c * 0.6, -0.8, s * 0.8, c * 0.8, 0.6);
  for(auto v : surface.mesh().vertices())
    surface.mesh().point(v) = rotation(surface.mesh().point(v));
  const Brep after(surface);
  ASSERT_EQ(after.number_of_edges(), before.number_of_edges());
  EXPECT_EQ(after.number_of_vertices(), before.number_of_vertices());
  for(std::size_t i = 0; i < after.number_of_edges(); ++i) {
    EXPECT_EQ(after.edge(i).convexity, before.edge(i).convexity);
    EXPECT_NEAR(after.edge(i).max_dihedral_angle, before.edge(i).max_dihedral_angle, 1e-6);
    EXPECT_NEAR(after.edge(i).length, before.edge(i).length, 1e-12);
  }
}

TEST(Brep, QueriesFromSeveralThreadsAgreeWithSerialOnes)
{
  const auto surface = brep_test::cylinder(64, 8, 1, 2);
  const Brep brep(surface);
  std::vector<Point> queries;
  CGAL::Random random(11);
  for(int i = 0; i < 2000; ++i)
    queries.emplace_back(random.get_double(-2, 2), random.get_double(-2, 2), random.get_double(-1, 3));
  std::vector<Point> serial;
  for(const Point& p : queries)
    serial.push_back(brep.closest_point_on_surface(0, p));
  std::vector<Point> parallel(queries.size());
  std::vector<std::thread> threads;
  for(int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      for(std::size_t i = std::size_t(t); i < queries.size(); i += 2) {
        parallel[i] = brep.closest_point_on_surface(0, queries[i]);
        (void)brep.normal(0, queries[i]);
        (void)brep.closest_point_on_edge(i % 2, queries[i]);
      }
    });
  for(auto& t : threads)
    t.join();
  EXPECT_EQ(parallel, serial);
}

TEST(Brep, BadInputIsAnInputError)
{
  EXPECT_THROW(Brep(brep_test::Surface()), SSM::Input_error);
  auto surface = brep_test::box(1);
  put(surface.patch_map(), *surface.mesh().faces().begin(), SSM::Patch_id(17));
  try {
    Brep brep(surface);
    ADD_FAILURE() << "a face with an unnamed patch was accepted";
  } catch(const SSM::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("patch 17"), std::string::npos) << e.what();
  }
  const Brep brep(brep_test::box(1));
  EXPECT_THROW(brep.closest_point_on_surface(6, Point(0, 0, 0)), SSM::Error);
  EXPECT_THROW(brep.closest_point_on_edge(12, Point(0, 0, 0)), SSM::Error);
}
