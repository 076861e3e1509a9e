// Tests of inflate_layers() on the gallery's leaned cylinder (the paper's
// VII.A case) at 45 and 20 degrees: 10 layers, first height 1e-3 of the
// cylinder diameter, ratio 1.2. The prism region is closed and passes
// check_mesh at 45 degrees; junction columns lie on the patch they slide on;
// heights follow the ratio (1.0 and 5.0 too); the layers turn with the input
// (rotation invariance); bad options are refused by name. Per-patch numbers
// of layers (or total thickness): each patch gets its count, the lower one
// rising toward the higher by one layer per ring of nodes, the stack valid
// and its top closed, also through remove_invalid_prisms().
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>
#include <CGAL/Semistructured_mesh_3/remove_invalid_prisms.h>

#include "layer_test_cases.h"

#include <CGAL/Aff_transformation_3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <iostream>
#include <limits>
#include <map>
#include <set>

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
  for(double angle : {-1.0, 75.0, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_NE(message([&] { SSM::inflate_layers(*c.brep, c.surface, c.viscous, P::flat_junction_angle(angle)); })
                .find("flat_junction_angle"),
              std::string::npos)
      << angle;
  std::map<std::string, SSM::Layer_spec> specs{{"inlet", SSM::Layer_spec{1e-3, 1.1}}};
  EXPECT_NE(message([&] { SSM::inflate_layers(*c.brep, c.surface, c.viscous, P::patch_layer_specs(specs)); })
              .find("not viscous"),
            std::string::npos);
  const auto per_patch = [&](SSM::Layer_spec spec) {
    return message([&] {
      SSM::inflate_layers(*c.brep, c.surface, c.viscous,
                          P::patch_layer_specs(std::map<std::string, SSM::Layer_spec>{{"floor", spec}}));
    });
  };
  SSM::Layer_spec too_many, negative_thickness, both;
  too_many.number_of_layers = 1001;
  negative_thickness.total_thickness = -1;
  both.number_of_layers = 3;
  both.total_thickness = 0.01;
  EXPECT_NE(per_patch(too_many).find("number_of_layers of patch 'floor'"), std::string::npos);
  EXPECT_NE(per_patch(negative_thickness).find("total_thickness of patch 'floor'"), std::string::npos);
  EXPECT_NE(per_patch(both).find("not both"), std::string::npos);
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


namespace {

/// The node (stack numbering) of each corner of a column, in prism order, as inflate_layers() builds them.
std::array<std::size_t, 3> column_nodes(const layer_test::Case& c, const SSM::Layer_stack<K>& stack, std::size_t column)
{
  const auto& mesh = c.surface.mesh();
  const auto h = mesh.halfedge(SSM::Classified_surface_mesh<K>::face_descriptor(
    SSM::Classified_surface_mesh<K>::Mesh::size_type(stack.surface_face_of_column[column])));
  const auto node = [&](auto v) { return std::size_t(stack.node_of_surface_vertex[std::size_t(v)]); };
  return {{node(mesh.source(h)), node(mesh.target(mesh.next(h))), node(mesh.target(h))}};
}

/// The rule of Layer_stack, computed here by a breadth-first search: the
/// number of layers of a node is the largest of count(p) - (hops to a node
/// of patch p) over the viscous patches p.
std::vector<int> expected_node_layers(const layer_test::Case& c, const SSM::Layer_stack<K>& stack,
                                      const std::map<std::string, int>& count)
{
  const std::size_t n = stack.number_of_nodes();
  std::vector<std::vector<std::size_t>> neighbors(n);
  for(std::size_t col = 0; col < stack.surface_face_of_column.size(); ++col) {
    const auto t = column_nodes(c, stack, col);
    for(int a = 0; a < 3; ++a) {
      neighbors[t[std::size_t(a)]].push_back(t[std::size_t((a + 1) % 3)]);
      neighbors[t[std::size_t((a + 1) % 3)]].push_back(t[std::size_t(a)]);
    }
  }
  std::vector<int> expected(n, 0);
  for(const auto& [patch, layers] : count) {
    std::vector<int> hops(n, std::numeric_limits<int>::max());
    std::deque<std::size_t> queue;
    for(std::size_t col = 0; col < stack.surface_face_of_column.size(); ++col) {
      const auto f = SSM::Classified_surface_mesh<K>::face_descriptor(
        SSM::Classified_surface_mesh<K>::Mesh::size_type(stack.surface_face_of_column[col]));
      if(c.surface.patch_names()[std::size_t(c.surface.patch(f))] != patch)
        continue;
      for(std::size_t v : column_nodes(c, stack, col))
        if(hops[v] != 0) {
          hops[v] = 0;
          queue.push_back(v);
        }
    }
    while(!queue.empty()) {
      const std::size_t v = queue.front();
      queue.pop_front();
      for(std::size_t u : neighbors[v])
        if(hops[u] == std::numeric_limits<int>::max()) {
          hops[u] = hops[v] + 1;
          queue.push_back(u);
        }
    }
    for(std::size_t v = 0; v < n; ++v)
      if(hops[v] != std::numeric_limits<int>::max())
        expected[v] = std::max(expected[v], layers - hops[v]);
  }
  return expected;
}

/// Per column: its prisms (layer 1 up, all nodes below their top) and its other cells.
struct Column_cells
{
  int prisms = 0, collapsed = 0;
};

std::vector<Column_cells> cells_per_column(const layer_test::Case& c, const SSM::Layer_stack<K>& stack)
{
  std::set<std::array<SSM::Vertex_index, 6>> prisms;
  for(const auto& p : stack.mesh.prisms())
    prisms.insert(p.vertices);
  std::set<std::vector<SSM::Vertex_index>> others;
  const auto sorted = [](auto first, auto last) {
    std::vector<SSM::Vertex_index> v(first, last);
    std::sort(v.begin(), v.end());
    return v;
  };
  for(const auto& p : stack.mesh.pyramids())
    others.insert(sorted(p.vertices.begin(), p.vertices.end()));
  for(const auto& t : stack.mesh.tetrahedra())
    others.insert(sorted(t.vertices.begin(), t.vertices.end()));
  std::vector<Column_cells> result(stack.surface_face_of_column.size());
  for(std::size_t col = 0; col < result.size(); ++col) {
    const auto t = column_nodes(c, stack, col);
    for(int k = 1; k <= stack.number_of_layers; ++k) {
      const std::array<SSM::Vertex_index, 6> prism{{stack.vertex(t[0], k - 1), stack.vertex(t[1], k - 1),
                                                    stack.vertex(t[2], k - 1), stack.vertex(t[0], k),
                                                    stack.vertex(t[1], k), stack.vertex(t[2], k)}};
      if(prisms.count(prism))
        ++result[col].prisms;
      else {
        std::set<SSM::Vertex_index> distinct(prism.begin(), prism.end());
        if(distinct.size() >= 4 && others.count(std::vector<SSM::Vertex_index>(distinct.begin(), distinct.end())))
          ++result[col].collapsed;
      }
    }
  }
  return result;
}

} // namespace

TEST(InflateLayers, PerPatchNumbersOfLayersMeetInARampAndStayValid)
{
  const auto& c = layer_test::gallery_case(leaned_45);
  std::map<std::string, SSM::Layer_spec> specs;
  specs["floor"].number_of_layers = 3;
  specs["cylinder"].number_of_layers = 9;
  const auto stack = SSM::inflate_layers(
    *c.brep, c.surface, c.viscous,
    P::patch_layer_specs(specs, P::first_layer_height(1e-3 * c.cylinder_diameter, P::growth_ratio(1.2))));
  const SSM::Patch_id floor = SSM::Patch_id(std::find(c.surface.patch_names().begin(), c.surface.patch_names().end(),
                                                      "floor") - c.surface.patch_names().begin());
  const SSM::Patch_id cylinder = SSM::Patch_id(std::find(c.surface.patch_names().begin(),
                                                         c.surface.patch_names().end(), "cylinder") -
                                               c.surface.patch_names().begin());
  EXPECT_EQ(stack.number_of_layers, 9);
  EXPECT_EQ(stack.patch_number_of_layers[std::size_t(floor)], 3);
  EXPECT_EQ(stack.patch_number_of_layers[std::size_t(cylinder)], 9);
  const std::vector<int> expected = expected_node_layers(c, stack, {{"floor", 3}, {"cylinder", 9}});
  EXPECT_EQ(stack.node_layers, expected);

  // every column: prisms up to its lowest node, collapsed cells up to its highest; each patch gets its count,
  // the cylinder exactly, the floor away from the cylinder exactly
  const auto cells = cells_per_column(c, stack);
  std::size_t floor_exact = 0, floor_columns = 0, cells_in_columns = 0;
  for(std::size_t col = 0; col < cells.size(); ++col) {
    const auto t = column_nodes(c, stack, col);
    const int low = std::min({stack.node_layers[t[0]], stack.node_layers[t[1]], stack.node_layers[t[2]]});
    const int high = std::max({stack.node_layers[t[0]], stack.node_layers[t[1]], stack.node_layers[t[2]]});
    EXPECT_EQ(cells[col].prisms, low) << "column " << col;
    EXPECT_EQ(cells[col].collapsed, high - low) << "column " << col;
    EXPECT_LE(high - low, 1) << "column " << col;
    cells_in_columns += std::size_t(cells[col].prisms + cells[col].collapsed);
    const auto f = SSM::Classified_surface_mesh<K>::face_descriptor(
      SSM::Classified_surface_mesh<K>::Mesh::size_type(stack.surface_face_of_column[col]));
    if(c.surface.patch(f) == cylinder)
      EXPECT_EQ(cells[col].prisms, 9);
    else {
      EXPECT_GE(cells[col].prisms, 3);
      ++floor_columns;
      floor_exact += cells[col].prisms == 3 && high == 3;
    }
  }
  EXPECT_EQ(cells_in_columns, stack.mesh.number_of_cells()); // no cell outside the columns
  EXPECT_GT(stack.mesh.pyramids().size() + stack.mesh.tetrahedra().size(), 0u);
  EXPECT_GT(floor_exact, 0u);
  std::cout << "per-patch layers: " << stack.mesh.prisms().size() << " prisms, " << stack.mesh.pyramids().size()
            << " pyramids, " << stack.mesh.tetrahedra().size() << " tetrahedra; " << floor_exact << " of "
            << floor_columns << " floor columns with exactly 3 layers\n";

  // conforming, closed (wall, top and side faces bound the region) and valid; one top face per column
  const auto report = check(stack);
  if(!report.valid())
    SSM::print_report(std::cout, report);
  EXPECT_TRUE(report.valid());
  EXPECT_TRUE(report.warnings.empty());
  std::size_t side_triangles = 0;
  for(const auto& t : stack.mesh.boundary_triangles())
    side_triangles += t.patch != stack.top_patch && t.patch != floor && t.patch != cylinder;
  std::cout << "side triangles where a column collapses at a junction: " << side_triangles << "\n";
  std::set<std::array<SSM::Vertex_index, 3>> tops;
  for(auto t : stack.top_triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    EXPECT_TRUE(tops.insert(t).second);
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
  }
  EXPECT_EQ(tops.size(), stack.surface_face_of_column.size());
  // above its count a node's vertex is its top vertex (the collapse)
  for(std::size_t i = 0; i < stack.number_of_nodes(); ++i)
    EXPECT_EQ(stack.vertex(i, stack.node_layers[i]), stack.vertex(i, stack.number_of_layers));

  // the prism checks start from these counts: nothing crosses here at 45 degrees (the crossing checks alone,
  // without the bound on face skewness, remove nothing), the report gives each patch's count, and the front
  // they leave is valid and closed
  auto cleaned = stack;
  const auto layers = SSM::remove_invalid_prisms(cleaned, *c.brep, c.surface, P::max_face_skewness(1e9));
  ASSERT_EQ(layers.patches.size(), 2u);
  for(const auto& p : layers.patches) {
    EXPECT_EQ(p.number_of_layers, p.name == "floor" ? 3 : 9) << p.name;
    EXPECT_GE(p.prisms_inflated, std::size_t(p.number_of_layers) * p.wall_faces) << p.name;
  }
  EXPECT_EQ(layers.total().prisms_inflated, stack.mesh.prisms().size());
  EXPECT_EQ(layers.node_height, stack.node_layers);
  EXPECT_EQ(layers.total().faces_with_all_layers, stack.surface_face_of_column.size());
  EXPECT_EQ(cleaned.mesh.number_of_cells(), stack.mesh.number_of_cells());
  EXPECT_TRUE(SSM::check_mesh(cleaned.mesh).valid());
  SSM::print_report(std::cout, layers);
}

TEST(InflateLayers, PerPatchTotalThicknessPicksEachPatchsCount)
{
  const auto& c = layer_test::gallery_case(leaned_45);
  std::map<std::string, SSM::Layer_spec> specs;
  // 1e-3 * (1 + 1.2 + 1.44 + 1.728) = 5.368e-3: four layers are closest on the floor
  specs["floor"].total_thickness = 5.4e-3;
  specs["floor"].first_layer_height = 1e-3;
  const auto stack = SSM::inflate_layers(*c.brep, c.surface, c.viscous,
                                         P::number_of_layers(6, P::patch_layer_specs(specs, P::growth_ratio(1.2))));
  const SSM::Patch_id floor = SSM::Patch_id(std::find(c.surface.patch_names().begin(), c.surface.patch_names().end(),
                                                      "floor") - c.surface.patch_names().begin());
  EXPECT_EQ(stack.patch_number_of_layers[std::size_t(floor)], 4);
  EXPECT_EQ(stack.number_of_layers, 6);
  EXPECT_EQ(stack.node_layers, expected_node_layers(c, stack, {{"floor", 4}, {"cylinder", 6}}));
  EXPECT_TRUE(check(stack).valid());
}

// Close walls: a floor and a ceiling 0.1 apart, each asked for 5 layers from 0.01 (0.074 thick, more than the
// gap allows both). With the automatic thickness each stack takes at most gap_fraction of the free distance in
// front of it (0.4 by default): both walls keep every layer, thinned, and nothing crosses; the report gives the
// thinnest column, and a smaller fraction thins more. A fraction out of (0, 1) is refused naming it.
TEST(InflateLayers, CloseWallsBothKeepEveryLayerThinned)
{
  const auto& c =
    layer_test::gallery_case("box_cylinder?angle=90&height=0.1&length=1.5&width=0.8&radius=0.1&resolution=24", 0.06);
  const std::vector<std::string> walls{"floor", "ceiling"};
  const auto run = [&](double fraction) {
    auto stack = SSM::inflate_layers(*c.brep, c.surface, walls,
                                     P::number_of_layers(5, P::first_layer_height(0.01, P::gap_fraction(fraction))));
    const auto report = SSM::remove_invalid_prisms(stack, *c.brep, c.surface);
    EXPECT_TRUE(SSM::check_mesh(stack.mesh).valid()) << fraction;
    return report;
  };
  const auto by_default = run(0.4);
  SSM::print_report(std::cout, by_default);
  ASSERT_EQ(by_default.patches.size(), 2u);
  for(const auto& p : by_default.patches) {
    EXPECT_EQ(p.number_of_layers, 5) << p.name;
    EXPECT_GT(p.full_coverage(), 95.0) << p.name; // every layer on (almost) every face of both walls
    // thinned to fit: 0.4 of the gap of 0.1 is 0.04, 0.54 of the 0.074 asked
    EXPECT_LT(p.thickness_of_requested.min, 0.6) << p.name;
    EXPECT_GT(p.thickness_of_requested.min, 0.2) << p.name;
    EXPECT_EQ(p.thinnest_column[2] < 0.05, p.name == "floor") << p.name; // where it stands: on its own wall
  }
  EXPECT_EQ(by_default.total().removed(SSM::Prism_removal_reason::crossing_cell), 0u);
  const auto thinner = run(0.25);
  EXPECT_LT(thinner.total().thickness_of_requested.min, by_default.total().thickness_of_requested.min);
  for(double bad : {0.0, 1.0, -0.5, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(
      {
        try {
          SSM::inflate_layers(*c.brep, c.surface, walls, P::number_of_layers(5, P::gap_fraction(bad)));
        } catch(const SSM::Input_error& e) {
          EXPECT_NE(std::string(e.what()).find("gap_fraction"), std::string::npos) << e.what();
          throw;
        }
      },
      SSM::Input_error);
}

// A flat junction: the flat plate continues the symmetry plane ahead of it.
// The layers go on past the leading edge over an apron of the symmetry
// plane, up to the inlet (where the symmetry plane meets another patch at an
// angle): the leading-edge nodes rise straight up with their whole stack (no
// junction to slide on, except the two corners on the slab's faces), the
// apron's nodes thin linearly with their distance from the leading edge down
// to a quarter, and only its outer nodes slide, up the inlet. The apron's
// columns stand on symmetry faces; with flat_junction_angle 0 there is no
// apron and the leading-edge nodes slide upstream as the paper's junctions do.
TEST(InflateLayers, FlatJunctionGrowsAnApronThatTapersOff)
{
  const double h = 0.0125;
  const auto& c = layer_test::gallery_case("flat_plate?upstream=0.2", h);
  const std::vector<std::string> plate{"plate"};
  const auto layers = P::number_of_layers(14).first_layer_height(5e-4).growth_ratio(1.15);
  const SSM::Layer_stack<K> stack = SSM::inflate_layers(*c.brep, c.surface, plate, layers);
  const SSM::Layer_stack<K> sliding = SSM::inflate_layers(*c.brep, c.surface, plate, layers.flat_junction_angle(0.0));
  EXPECT_EQ(sliding.number_of_apron_faces, 0u);
  ASSERT_GT(stack.number_of_apron_faces, 10u);
  const auto& mesh = c.surface.mesh();
  const auto& names = c.surface.patch_names();
  const auto id = [&](const std::string& name) {
    return SSM::Patch_id(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const SSM::Patch_id symmetry = id("symmetry"), plate_id = id("plate");
  std::size_t plate_columns = 0, apron_columns = 0, symmetry_faces = 0;
  for(std::size_t f : stack.surface_face_of_column) {
    const SSM::Patch_id p = c.surface.patch(SSM::Classified_surface_mesh<K>::face_descriptor(
      SSM::Classified_surface_mesh<K>::Mesh::size_type(f)));
    plate_columns += p == plate_id;
    apron_columns += p == symmetry;
  }
  for(auto f : mesh.faces())
    symmetry_faces += c.surface.patch(f) == symmetry;
  EXPECT_EQ(apron_columns, stack.number_of_apron_faces);
  EXPECT_EQ(apron_columns, symmetry_faces); // the whole lead-in, up to the inlet
  EXPECT_EQ(plate_columns + apron_columns, stack.surface_face_of_column.size());
  EXPECT_EQ(plate_columns, sliding.surface_face_of_column.size());
  const double total = stack.nominal_thickness.front(); // one spec: every node asks the same
  std::size_t leading_edge = 0, on_inlet = 0, apron_nodes = 0;
  for(std::size_t i = 0; i < stack.number_of_nodes(); ++i) {
    const Point& p = mesh.point(SSM::Classified_surface_mesh<K>::vertex_descriptor(
      SSM::Classified_surface_mesh<K>::Mesh::size_type(stack.surface_vertex_of_node[i])));
    EXPECT_NEAR(stack.nominal_thickness[i], total, 1e-12 * total);
    const auto& j = stack.junctions[i];
    const bool on_slab_face = p.z() == 0 || p.z() == 0.05;
    if(p.x() == 0) { // the leading edge: straight up, the whole stack
      ++leading_edge;
      EXPECT_NEAR(stack.normals[i].y(), 1, 1e-9) << p;
      EXPECT_GE(stack.thickness[i], 0.95 * total) << p;
      EXPECT_EQ(j.kind, on_slab_face ? SSM::Junction_kind::surface : SSM::Junction_kind::none) << p;
    } else if(p.x() < 0) { // the apron: thinner the farther upstream, down to a quarter
      ++apron_nodes;
      EXPECT_LE(stack.thickness[i], total * std::max(0.25, 1 + 0.75 * p.x() / (6 * total)) * (1 + 1e-9)) << p;
      EXPECT_GE(stack.thickness[i], 0.2 * total) << p;
      EXPECT_NEAR(stack.normals[i].y(), 1, 1e-6) << p;
      if(p.x() == -0.2) { // the outer nodes slide up the inlet
        ++on_inlet;
        ASSERT_NE(j.kind, SSM::Junction_kind::none) << p;
        if(j.kind == SSM::Junction_kind::surface)
          EXPECT_EQ(c.brep->surface(std::size_t(j.entity)).name, "inlet") << p;
      }
    }
  }
  EXPECT_GE(leading_edge, 5u);
  EXPECT_GT(apron_nodes, 3 * leading_edge);
  EXPECT_GE(on_inlet, 2u);
  // the sliding variant: the leading-edge nodes slide upstream on the symmetry plane
  for(std::size_t i = 0; i < sliding.number_of_nodes(); ++i) {
    const Point& p = mesh.point(SSM::Classified_surface_mesh<K>::vertex_descriptor(
      SSM::Classified_surface_mesh<K>::Mesh::size_type(sliding.surface_vertex_of_node[i])));
    if(p.x() == 0)
      EXPECT_NEAR(sliding.normals[i].x(), -1, 1e-9) << p;
  }
  EXPECT_TRUE(check(stack).valid());
  EXPECT_FALSE(check(sliding).valid()); // its leading-edge prisms are flat
  EXPECT_LE(largest_junction_distance(c, stack), 1e-9 * c.brep->bbox_diagonal());
}
