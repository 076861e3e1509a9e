// Tests of compute_quasinormals(): unit normals into the domain on the
// gallery's box with a cylinder (upright and leaned), junction nodes tangent
// to the patch or edge they slide on, the bisector at a concave edge,
// smoothness, and bad input.
#include <CGAL/Semistructured_mesh_3/compute_quasinormals.h>

#include "layer_test_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace SSM = CGAL::Semistructured_mesh_3;
namespace P = SSM::parameters;
using layer_test::K;
using Vector = K::Vector_3;
using Point = K::Point_3;

namespace {

double length(const Vector& v) { return std::sqrt(v.squared_length()); }

template <class Run>
std::string input_error_message(Run&& run)
{
  try {
    run();
  } catch(const SSM::Input_error& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(Quasinormals, LeanedCylinderNormalsAreUnitVisibleAndSmooth)
{
  for(const char* spec : {"leaned_cylinder?angle=45&resolution=64", "leaned_cylinder?angle=20&resolution=64"}) {
    const auto& c = layer_test::gallery_case(spec);
    const auto field = SSM::compute_quasinormals(*c.brep, c.surface, c.viscous);
    ASSERT_EQ(field.normals.size(), c.surface.number_of_vertices());
    EXPECT_GT(field.number_of_nodes, 50u);
    EXPECT_GT(field.number_of_junction_nodes, 10u);
    for(std::size_t v = 0; v < field.normals.size(); ++v) {
      if(field.is_node[v])
        EXPECT_NEAR(field.normals[v].squared_length(), 1, 1e-12);
      else
        EXPECT_EQ(field.normals[v], CGAL::NULL_VECTOR);
    }
    EXPECT_EQ(field.number_of_invisible_normals, 0u) << spec;
    std::cout << spec << ": largest angle between neighbouring normals " << field.max_neighbor_angle
              << " degrees, normals moved into their faces' cone " << field.number_of_corrected_normals << "\n";
    // the corner where the cylinder meets the floor and the symmetry plane turns
    // the normals by tens of degrees over one edge on this coarse mesh
    EXPECT_LT(field.max_neighbor_angle, 45) << spec;
  }
}

TEST(Quasinormals, JunctionNormalsAreTangentToWhatTheySlideOn)
{
  const auto& c = layer_test::gallery_case("leaned_cylinder?angle=45&resolution=64");
  const auto field = SSM::compute_quasinormals(*c.brep, c.surface, c.viscous);
  std::size_t on_surfaces = 0, on_edges = 0;
  for(auto v : c.surface.mesh().vertices()) {
    const auto& j = field.constraints[std::size_t(v)];
    const Vector& n = field.normals[std::size_t(v)];
    const Point& p = c.surface.mesh().point(v);
    if(j.kind == SSM::Junction_kind::surface) {
      ++on_surfaces;
      EXPECT_LT(std::abs(n * c.brep->normal(std::size_t(j.entity), p)), 1e-12);
      const std::string& name = c.brep->surface(std::size_t(j.entity)).name;
      EXPECT_TRUE(name != "floor" && name != "cylinder") << name;
    } else if(j.kind == SSM::Junction_kind::edge) {
      ++on_edges;
      EXPECT_LT(length(CGAL::cross_product(n, c.brep->tangent(std::size_t(j.entity), p))), 1e-12);
    }
  }
  EXPECT_GT(on_surfaces, 20u);
  EXPECT_GE(on_edges, 4u); // the floor's corners, the cylinder's ends on the symmetry plane
}

TEST(Quasinormals, UprightCylinderFloorEdgeGetsTheBisectorAndTheFloorStaysFlat)
{
  const auto& c = layer_test::gallery_case("box_cylinder?resolution=64");
  const auto field = SSM::compute_quasinormals(*c.brep, c.surface, c.viscous);
  const auto& mesh = c.surface.mesh();
  std::size_t edge_nodes = 0, far_floor_nodes = 0;
  // the cylinder axis is vertical through (axis_x, 1); find it from the B-rep edge on the floor
  double axis_x = 0;
  std::size_t count = 0;
  for(auto v : mesh.vertices())
    if(c.surface.dimension(v) == 1) {
      const auto& e = c.brep->edge(std::size_t(c.surface.entity(v)));
      const std::string a = c.brep->surface(std::size_t(e.surfaces[0])).name,
                        b = c.brep->surface(std::size_t(e.surfaces[1])).name;
      if((a == "floor" && b == "cylinder") || (a == "cylinder" && b == "floor")) {
        axis_x += mesh.point(v).x();
        ++count;
      }
    }
  ASSERT_GT(count, 8u);
  axis_x /= double(count);
  for(auto v : mesh.vertices()) {
    if(!field.is_node[std::size_t(v)])
      continue;
    const Point& p = mesh.point(v);
    const Vector& n = field.normals[std::size_t(v)];
    const double r = std::hypot(p.x() - axis_x, p.y() - 1);
    if(p.z() == 0 && r < 0.25 + 1e-6) { // on the concave floor-cylinder edge (90 degrees)
      ++edge_nodes;
      EXPECT_NEAR(n.z(), std::sqrt(0.5), 0.02);
      EXPECT_NEAR(((p.x() - axis_x) * n.x() + (p.y() - 1) * n.y()) / r, std::sqrt(0.5), 0.02);
    } else if(p.z() == 0 && r > 1.0) { // the floor away from the cylinder: straight up
      ++far_floor_nodes;
      EXPECT_GT(n.z(), 1 - 1e-9);
    }
  }
  EXPECT_GT(edge_nodes, 16u);
  EXPECT_GT(far_floor_nodes, 20u);
}

TEST(Quasinormals, BadInputIsRefusedByName)
{
  const auto& c = layer_test::gallery_case("leaned_cylinder?angle=45&resolution=64");
  EXPECT_NE(input_error_message([&] { SSM::compute_quasinormals(*c.brep, c.surface, {"floor", "wing"}); })
              .find("'wing'"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { SSM::compute_quasinormals(*c.brep, c.surface, {}); }).find("no viscous"),
            std::string::npos);
  EXPECT_NE(input_error_message(
              [&] { SSM::compute_quasinormals(*c.brep, c.surface, c.viscous, P::smoothing_weight(0.0)); })
              .find("smoothing_weight"),
            std::string::npos);
  EXPECT_NE(input_error_message(
              [&] { SSM::compute_quasinormals(*c.brep, c.surface, c.viscous, P::edge_smoothing_iterations(-1)); })
              .find("iterations"),
            std::string::npos);
  // a surface mesh whose vertex is not classified on the B-rep
  SSM::Classified_surface_mesh<K> broken = c.surface;
  broken.classify(*broken.mesh().vertices().begin(), SSM::Brep_dimension::edge, 100000);
  EXPECT_NE(input_error_message([&] { SSM::compute_quasinormals(*c.brep, broken, c.viscous); }).find("classified"),
            std::string::npos);
}

// The vane's sharp trailing edge is a crease inside the patch "vane" (both
// sides are one patch). Along it the normal is the mean of the two sides'
// normals (the bisector, pointing downstream), and where it meets the hub the
// rule of the paper's Fig. 7 applies: the mean of the hub normal (n1) and of
// that bisector (n2), about 45 degrees from each. Taking the patch's normals
// as one surface would give the hub normal there (the two sides cancel).
TEST(Quasinormals, KnifeTrailingEdgeInsideOnePatchFollowsFigure7AtTheEndwall)
{
  const auto& c = layer_test::gallery_case("turbine_vane?resolution=32", 0.1);
  const auto& brep = *c.brep;
  const auto field = SSM::compute_quasinormals(brep, c.surface, {"vane", "hub", "shroud"});
  const auto& mesh = c.surface.mesh();
  const auto vane = SSM::Patch_id(std::find(c.surface.patch_names().begin(), c.surface.patch_names().end(), "vane") -
                                  c.surface.patch_names().begin());
  const auto hub = SSM::Patch_id(std::find(c.surface.patch_names().begin(), c.surface.patch_names().end(), "hub") -
                                 c.surface.patch_names().begin());
  // the trailing edge: the sharp crease of the vane with itself
  int trailing_edge = -1;
  for(std::size_t e = 0; e < brep.number_of_edges(); ++e)
    if(brep.edge(e).surfaces[0] == vane && brep.edge(e).surfaces[1] == vane && brep.edge(e).sharp)
      trailing_edge = int(e);
  ASSERT_GE(trailing_edge, 0) << "the vane has no sharp crease";
  const auto& te = brep.edge(std::size_t(trailing_edge));
  const auto angle = [](const Vector& a, const Vector& b) {
    return std::acos((std::max)(-1.0, (std::min)(1.0, a * b / (length(a) * length(b))))) * 180 / 3.14159265358979323846;
  };
  std::size_t edge_nodes = 0, corner_nodes = 0;
  for(auto v : mesh.vertices()) {
    const Vector& n = field.normals[std::size_t(v)];
    const Point& p = mesh.point(v);
    // the two sides' normals next to p: sampled a little away from the crease on each face along it
    std::vector<Vector> sides;
    for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
      if(c.surface.patch(mesh.face(h)) == vane) {
        const Point q = CGAL::centroid(mesh.point(mesh.source(h)), p, mesh.point(mesh.target(mesh.next(h))));
        sides.push_back(-brep.normal(std::size_t(vane), p + (q - p) * 0.05));
      }
    if(c.surface.brep_dimension(v) == SSM::Brep_dimension::edge && c.surface.entity(v) == trailing_edge) {
      ++edge_nodes;
      // as far from the pressure side as from the suction side: find the two most different side normals
      double widest = 0;
      Vector a, b;
      for(const Vector& x : sides)
        for(const Vector& y : sides)
          if(angle(x, y) > widest) {
            widest = angle(x, y);
            a = x;
            b = y;
          }
      ASSERT_GT(widest, 90) << "the sides of the trailing edge at " << p;
      EXPECT_NEAR(angle(n, a), angle(n, b), 10) << "trailing-edge node at " << p;
    }
    if(c.surface.brep_dimension(v) == SSM::Brep_dimension::vertex &&
       (c.surface.entity(v) == te.start_vertex || c.surface.entity(v) == te.end_vertex)) {
      bool on_hub = false;
      for(auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
        on_hub = on_hub || c.surface.patch(f) == hub;
      if(!on_hub)
        continue;
      ++corner_nodes;
      const Vector hub_normal = -brep.normal(std::size_t(hub), p);
      EXPECT_GT(angle(n, hub_normal), 25) << "the trailing edge meets the hub at " << p;
      EXPECT_LT(angle(n, hub_normal), 65) << "the trailing edge meets the hub at " << p;
    }
  }
  EXPECT_GT(edge_nodes, 3u);
  EXPECT_EQ(corner_nodes, 1u);
}

// The flat plate's leading edge: the plate continues the symmetry plane ahead
// of it flat, so the plate normal projected onto the symmetry plane is zero.
// The leading-edge nodes slide upstream on the symmetry plane instead (and the
// corners along the symmetry plane's edges, upstream too).
TEST(Quasinormals, FlatJunctionSlidesUpstreamOnTheSymmetryPlane)
{
  const auto& c = layer_test::gallery_case("flat_plate", 0.05);
  const auto field = SSM::compute_quasinormals(*c.brep, c.surface, std::vector<std::string>{"plate"});
  const auto& mesh = c.surface.mesh();
  std::size_t leading_edge_nodes = 0, leading_edge_corners = 0;
  for(auto v : mesh.vertices()) {
    if(!field.is_node[std::size_t(v)])
      continue;
    const Point& p = mesh.point(v);
    const auto& j = field.constraints[std::size_t(v)];
    const Vector& n = field.normals[std::size_t(v)];
    EXPECT_NEAR(n.squared_length(), 1, 1e-12);
    if(p.x() != 0) {
      EXPECT_GT(p.x(), 0);
      continue;
    }
    ASSERT_NE(j.kind, SSM::Junction_kind::none) << p;
    // on the leading edge (x = 0, y = 0): straight upstream, in the symmetry plane
    EXPECT_NEAR(n.x(), -1, 1e-9) << p;
    const bool corner = j.kind == SSM::Junction_kind::edge;
    leading_edge_corners += corner;
    leading_edge_nodes += !corner;
    if(!corner) {
      EXPECT_EQ(c.brep->surface(std::size_t(j.entity)).name, "symmetry");
      EXPECT_NE(j.slide_direction[0], 0);
    }
  }
  EXPECT_GE(leading_edge_nodes, 1u);
  EXPECT_EQ(leading_edge_corners, 2u); // on the front and back faces
  // away from the leading edge the plate's junctions are concave: no slide direction
  for(auto v : mesh.vertices()) {
    if(field.is_node[std::size_t(v)] && mesh.point(v).x() > 0.2) {
      EXPECT_EQ(field.constraints[std::size_t(v)].slide_direction[0], 0);
    }
  }
  // exactly the leading-edge nodes' normals lie in the plane of their faces
  // (the first layer there is flat; the prism checks remove it): no other
  EXPECT_EQ(field.number_of_invisible_normals, leading_edge_nodes + leading_edge_corners);
}
