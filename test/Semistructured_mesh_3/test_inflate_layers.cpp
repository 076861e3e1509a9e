// Tests of inflate_layers() on the gallery's leaned cylinder (the paper's
// VII.A case) at 45 and 20 degrees: 10 layers, first height 1e-3 of the
// cylinder diameter, ratio 1.2. The prism region is closed and passes
// check_mesh at 45 degrees; junction columns lie on the patch they slide on;
// heights follow the ratio (1.0 and 5.0 too); the layers turn with the input
// (rotation invariance); bad options are refused by name.
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>

#include "layer_test_cases.h"

#include <CGAL/Aff_transformation_3.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace SSM = CGAL::Semistructured_mesh_3;
using layer_test::K;
using Point = K::Point_3;
using Vector = K::Vector_3;
namespace P = SSM::parameters;

namespace {

const char* const leaned_45 = "leaned_cylinder?angle=45&resolution=64";
const char* const leaned_20 = "leaned_cylinder?angle=20&resolution=64";

SSM::Layer_stack<K> paper_layers(const layer_test::Case& c, double ratio = 1.2, int layers = 10)
{
  return SSM::inflate_layers(*c.brep, c.surface, c.viscous,
                             P::number_of_layers(layers, P::first_layer_height(1e-3 * c.cylinder_diameter,
                                                                              P::growth_ratio(ratio))));
}

SSM::Mesh_check_report check(const SSM::Layer_stack<K>& stack)
{
  return SSM::check_mesh(stack.mesh);
}

double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

/// Largest distance of a junction column point from the entity it slides on.
double largest_junction_distance(const layer_test::Case& c, const SSM::Layer_stack<K>& stack)
{
  double largest = 0;
  for(std::size_t i = 0; i < stack.number_of_nodes(); ++i) {
    const auto& j = stack.junctions[i];
    if(j.kind == SSM::Junction_kind::none)
      continue;
    for(int k = 0; k <= stack.number_of_layers; ++k) {
      const Point& p = stack.mesh.point(stack.vertex(i, k));
      const Point q = j.kind == SSM::Junction_kind::surface
                        ? c.brep->closest_point_on_surface(std::size_t(j.entity), p)
                        : c.brep->closest_point_on_edge(std::size_t(j.entity), p);
      largest = std::max(largest, distance(p, q));
    }
  }
  return largest;
}

} // namespace

TEST(InflateLayers, LeanedCylinder45PassesCheckMeshWithNothingRemoved)
{
  const auto& c = layer_test::gallery_case(leaned_45);
  const auto stack = paper_layers(c);
  const std::size_t viscous_faces = stack.surface_face_of_column.size();
  ASSERT_GT(viscous_faces, 100u);
  EXPECT_EQ(stack.mesh.prisms().size(), 10 * viscous_faces);
  EXPECT_EQ(stack.top_triangles.size(), viscous_faces);
  EXPECT_EQ(stack.mesh.number_of_vertices(), 11 * stack.number_of_nodes());
  for(const auto& prism : stack.mesh.prisms()) {
    EXPECT_EQ(prism.region, SSM::Cell_region::boundary_layer);
    EXPECT_GE(prism.layer, 1);
    EXPECT_LE(prism.layer, 10);
  }
  const auto report = check(stack);
  std::cout << "leaned 45: " << stack.mesh.prisms().size() << " prisms, inverted "
            << report.count(SSM::Defect_kind::inverted_cell) << ", invalid split "
            << report.count(SSM::Defect_kind::invalid_split) << ", thinned nodes " << stack.number_of_thinned_nodes
            << "\n";
  if(!report.valid())
    SSM::print_report(std::cout, report);
  EXPECT_TRUE(report.valid());
  EXPECT_EQ(report.count(SSM::Defect_kind::inverted_cell), 0u);
  EXPECT_EQ(report.count(SSM::Defect_kind::invalid_split), 0u);
  EXPECT_TRUE(report.warnings.empty()); // every boundary face oriented out of the prism region
}

TEST(InflateLayers, LeanedCylinder20ReportsInvalidPrismsBeforeRemoval)
{
  const auto& c = layer_test::gallery_case(leaned_20);
  const auto stack = paper_layers(c);
  const auto report = check(stack);
  const std::size_t bad = report.count(SSM::Defect_kind::inverted_cell) + report.count(SSM::Defect_kind::invalid_split);
  std::cout << "leaned 20: " << stack.mesh.prisms().size() << " prisms, invalid before removal " << bad
            << " (inverted " << report.count(SSM::Defect_kind::inverted_cell) << "), overlapping pairs "
            << report.count(SSM::Defect_kind::overlapping_cells) << ", thinned nodes "
            << stack.number_of_thinned_nodes << "\n";
  // the region is closed and conforming whatever the prisms' shape
  EXPECT_EQ(report.count(SSM::Defect_kind::open_boundary), 0u);
  EXPECT_EQ(report.count(SSM::Defect_kind::open_face), 0u);
  EXPECT_EQ(report.count(SSM::Defect_kind::nonconforming_face), 0u);
  EXPECT_EQ(bad, 0u);
}

TEST(InflateLayers, JunctionColumnsLieOnTheirPatch)
{
  for(const char* spec : {leaned_45, leaned_20}) {
    const auto& c = layer_test::gallery_case(spec);
    const auto stack = paper_layers(c);
    std::size_t junctions = 0, on_edges = 0;
    for(const auto& j : stack.junctions) {
      junctions += j.kind != SSM::Junction_kind::none;
      on_edges += j.kind == SSM::Junction_kind::edge;
    }
    EXPECT_GT(junctions, 20u) << spec;
    EXPECT_GE(on_edges, 4u) << spec; // floor corners against inlet/outlet and the side walls
    EXPECT_LE(largest_junction_distance(c, stack), 1e-9 * c.brep->bbox_diagonal()) << spec;
    // and the side quads carry those patches: none of them is a viscous patch or the top
    for(const auto& q : stack.mesh.boundary_quadrilaterals()) {
      const std::string& name = stack.mesh.patch_name(q.patch);
      EXPECT_TRUE(name != "floor" && name != "cylinder" && name != "layer_top") << name;
    }
  }
}

TEST(InflateLayers, HeightsFollowTheGrowthRatioFromOneToFive)
{
  const auto& c = layer_test::gallery_case(leaned_45);
  for(const auto& [ratio, layers] : {std::pair<double, int>{1.0, 10}, {5.0, 4}}) {
    const auto stack = paper_layers(c, ratio, layers);
    std::size_t checked = 0;
    for(std::size_t i = 0; i < stack.number_of_nodes(); ++i) {
      if(stack.junctions[i].kind != SSM::Junction_kind::none)
        continue;
      const double scale = stack.thickness[i] / stack.nominal_thickness[i];
      EXPECT_GT(scale, 0);
      EXPECT_LE(scale, 1 + 1e-12);
      double expected = 1e-3 * c.cylinder_diameter * scale;
      for(int k = 1; k <= layers; ++k, expected *= ratio) {
        const double h = distance(stack.mesh.point(stack.vertex(i, k - 1)), stack.mesh.point(stack.vertex(i, k)));
        EXPECT_NEAR(h, expected, 1e-9 * expected);
      }
      ++checked;
    }
    EXPECT_GT(checked, 20u);
    const auto report = check(stack);
    std::cout << "ratio " << ratio << ": inverted " << report.count(SSM::Defect_kind::inverted_cell)
              << ", invalid split " << report.count(SSM::Defect_kind::invalid_split) << "\n";
    EXPECT_TRUE(report.valid()) << "ratio " << ratio;
  }
}

TEST(InflateLayers, RotatedInputGivesRotatedLayers)
{
  const auto& c = layer_test::gallery_case(leaned_45);
  // an arbitrary rotation (unit quaternion), far from the axes
  const double qw = 0.8, qx = 0.3, qy = -0.4, qz = 0.1;
  const double s = 1 / std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
  const double w = qw * s, x = qx * s, y = qy * s, z = qz * s;
  const CGAL::Aff_transformation_3<K> rotation(
    1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), 2 * (x * y + z * w), 1 - 2 * (x * x + z * z),
    2 * (y * z - x * w), 2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y));
  auto reference = SSM::make_gallery_surface<K>(leaned_45);
  for(auto v : reference.mesh().vertices())
    reference.mesh().point(v) = rotation(reference.mesh().point(v));
  const SSM::Brep<K> rotated_brep(reference);
  SSM::Classified_surface_mesh<K> rotated_surface = c.surface;
  for(auto v : rotated_surface.mesh().vertices())
    rotated_surface.mesh().point(v) = rotation(rotated_surface.mesh().point(v));
  ASSERT_EQ(rotated_brep.number_of_edges(), c.brep->number_of_edges());

  const auto original = paper_layers(c);
  const auto turned = SSM::inflate_layers(
    rotated_brep, rotated_surface, c.viscous,
    P::number_of_layers(10, P::first_layer_height(1e-3 * c.cylinder_diameter, P::growth_ratio(1.2))));
  ASSERT_EQ(turned.mesh.number_of_vertices(), original.mesh.number_of_vertices());
  ASSERT_EQ(turned.mesh.prisms().size(), original.mesh.prisms().size());
  for(std::size_t i = 0; i < original.mesh.prisms().size(); ++i)
    ASSERT_EQ(turned.mesh.prisms()[i].vertices, original.mesh.prisms()[i].vertices);
  ASSERT_EQ(turned.mesh.boundary_quadrilaterals().size(), original.mesh.boundary_quadrilaterals().size());
  for(std::size_t i = 0; i < original.junctions.size(); ++i)
    EXPECT_EQ(int(turned.junctions[i].kind), int(original.junctions[i].kind));
  double largest = 0;
  for(std::size_t v = 0; v < original.mesh.number_of_vertices(); ++v)
    largest = std::max(largest, distance(rotation(original.mesh.point(SSM::Vertex_index(v))),
                                         turned.mesh.point(SSM::Vertex_index(v))));
  std::cout << "rotation: largest distance to the rotated original point " << largest << "\n";
  EXPECT_LE(largest, 1e-9 * c.brep->bbox_diagonal());
}

TEST(InflateLayers, ThicknessFactorsScaleTheStack)
{
  const auto& c = layer_test::gallery_case(leaned_45);
  std::vector<double> half(c.surface.number_of_vertices(), 0.5);
  const auto stack = SSM::inflate_layers(
    *c.brep, c.surface, c.viscous,
    P::thickness_factors(half, P::automatic_thickness(false, P::first_layer_height(5e-4))));
  for(std::size_t i = 0; i < stack.number_of_nodes(); ++i)
    EXPECT_NEAR(stack.thickness[i], 0.5 * stack.nominal_thickness[i], 1e-15);
  EXPECT_EQ(stack.number_of_thinned_nodes, 0u);
}

TEST(InflateLayers, BadOptionsAreRefusedByName)
{
  const auto& c = layer_test::gallery_case(leaned_45);
  const auto message = [&](auto&& run) -> std::string {
    try {
      run();
    } catch(const SSM::Input_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message([&] { SSM::inflate_layers(*c.brep, c.surface, {"wing"}); }).find("wing"), std::string::npos);
  EXPECT_NE(message([&] { SSM::inflate_layers(*c.brep, c.surface, c.viscous, P::growth_ratio(6.0)); })
              .find("growth_ratio"),
            std::string::npos);
  EXPECT_NE(message([&] { SSM::inflate_layers(*c.brep, c.surface, c.viscous, P::growth_ratio(0.9)); })
              .find("growth_ratio"),
            std::string::npos);
  EXPECT_NE(message([&] { SSM::inflate_layers(*c.brep, c.surface, c.viscous, P::first_layer_height(-1.0)); })
              .find("first_layer_height"),
            std::string::npos);
  EXPECT_NE(message([&] { SSM::inflate_layers(*c.brep, c.surface, c.viscous, P::number_of_layers(0)); })
              .find("number_of_layers"),
            std::string::npos);
  EXPECT_NE(message([&] {
              SSM::inflate_layers(*c.brep, c.surface, c.viscous, P::thickness_factors(std::vector<double>(3, 1.0)));
            }).find("thickness_factors"),
            std::string::npos);
  std::map<std::string, SSM::Layer_spec> specs{{"inlet", SSM::Layer_spec{1e-3, 1.1}}};
  EXPECT_NE(message([&] { SSM::inflate_layers(*c.brep, c.surface, c.viscous, P::patch_layer_specs(specs)); })
              .find("not viscous"),
            std::string::npos);
}

TEST(InflateLayers, TotalThicknessPicksTheNumberOfLayers)
{
  const auto& c = layer_test::gallery_case(leaned_45);
  // 1e-3 * (1 + 1.2 + 1.44) = 3.64e-3: three layers are closest
  const auto stack = SSM::inflate_layers(
    *c.brep, c.surface, c.viscous, P::total_thickness(3.7e-3, P::first_layer_height(1e-3, P::growth_ratio(1.2))));
  EXPECT_EQ(stack.number_of_layers, 3);
  EXPECT_EQ(stack.mesh.prisms().size(), 3 * stack.surface_face_of_column.size());
}

