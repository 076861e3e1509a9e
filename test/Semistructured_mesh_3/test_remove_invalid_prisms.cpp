// Tests of remove_invalid_prisms() on stress cases of the layers: the leaned
// cylinder at 20, 15 and 10 degrees (the acute wedge at the floor), two
// parallel walls closer than the stack, and the turbine vane's thin trailing
// edge at the endwalls. In each: every cell left passes check_mesh (which
// also finds any two cells of the layers crossing), the top front is a closed
// manifold surface over the viscous walls, no cell crosses a face of the
// domain, the report adds up, and the removal stays local. Bad options and
// a stack that was not inflated on the surface are refused by name.
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>
#include <CGAL/Semistructured_mesh_3/remove_invalid_prisms.h>

#include "layer_test_cases.h"

#include <CGAL/Side_of_triangle_mesh.h>

#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <set>
#include <utility>

namespace SSM = CGAL::Semistructured_mesh_3;
using layer_test::K;
namespace P = SSM::parameters;

namespace {

struct Result
{
  SSM::Layer_stack<K> stack;
  SSM::Layer_stack<K> inflated;
  SSM::Prism_layer_report report;
};

// Inflated without the automatic thickness field, so the crossings are there to find.
template <class NP>
Result layers_and_removal(const layer_test::Case& c, const std::vector<std::string>& viscous, int layers,
                          double first_height, const NP& removal_options)
{
  Result r;
  r.inflated = SSM::inflate_layers(*c.brep, c.surface, viscous,
                                   P::number_of_layers(layers, P::first_layer_height(first_height,
                                                                                     P::automatic_thickness(false))));
  r.stack = r.inflated;
  r.report = SSM::remove_invalid_prisms(r.stack, *c.brep, c.surface, removal_options);
  return r;
}

Result layers_and_removal(const layer_test::Case& c, const std::vector<std::string>& viscous, int layers,
                          double first_height)
{
  return layers_and_removal(c, viscous, layers, first_height, P::max_layer_step(1));
}

using Edge = std::pair<std::size_t, std::size_t>;
Edge make_edge(std::size_t a, std::size_t b) { return a < b ? Edge(a, b) : Edge(b, a); }

// What the pipeline relies on, asserted.
void expect_contract(const Result& r, const layer_test::Case& c, const std::string& label)
{
  const auto& stack = r.stack;
  const auto& mesh = stack.mesh;
  const auto check = SSM::check_mesh(mesh);
  if(!check.valid() || !check.warnings.empty())
    SSM::print_report(std::cout, check);
  EXPECT_TRUE(check.valid()) << label;
  EXPECT_TRUE(check.warnings.empty()) << label; // every boundary face oriented out of the layer region

  for(const auto& t : mesh.tetrahedra())
    EXPECT_EQ(t.region, SSM::Cell_region::boundary_layer);
  for(const auto& t : mesh.pyramids())
    EXPECT_EQ(t.region, SSM::Cell_region::boundary_layer);
  for(const auto& t : mesh.prisms())
    EXPECT_EQ(t.region, SSM::Cell_region::boundary_layer);

  // top_triangles are exactly the boundary triangles on the top patch
  std::multiset<std::array<SSM::Vertex_index, 3>> tops(stack.top_triangles.begin(), stack.top_triangles.end());
  std::size_t on_top = 0;
  for(const auto& t : mesh.boundary_triangles())
    if(t.patch == stack.top_patch) {
      ++on_top;
      EXPECT_EQ(tops.count(t.vertices), 1u) << label;
    }
  EXPECT_EQ(on_top, stack.top_triangles.size()) << label;
  for(const auto& q : mesh.boundary_quadrilaterals())
    EXPECT_NE(q.patch, stack.top_patch) << label; // the front has triangles only

  // The front (tops + the wall faces of emptied columns), in the numbering of the
  // inflated stack (node + layer * nodes): every edge is used twice, except those over
  // the border of the viscous walls, used once (the side faces continue there).
  std::vector<std::size_t> old_of_new(mesh.number_of_vertices());
  for(std::size_t v = 0; v < r.report.new_vertex_index.size(); ++v)
    if(r.report.new_vertex_index[v] >= 0)
      old_of_new[std::size_t(r.report.new_vertex_index[v])] = v;
  const std::size_t n = r.inflated.number_of_nodes();
  std::map<Edge, int> front_edges, wall_edges;
  auto add_triangle = [](std::map<Edge, int>& edges, const std::array<std::size_t, 3>& t) {
    for(int i = 0; i < 3; ++i)
      ++edges[make_edge(t[std::size_t(i)], t[std::size_t((i + 1) % 3)])];
  };
  for(const auto& t : stack.top_triangles)
    add_triangle(front_edges, {{old_of_new[t[0]] % n, old_of_new[t[1]] % n, old_of_new[t[2]] % n}});
  for(std::size_t col : r.report.removed_columns) {
    const auto& p = r.inflated.mesh.prisms()[col * std::size_t(r.inflated.number_of_layers)].vertices;
    add_triangle(front_edges, {{p[0] % n, p[1] % n, p[2] % n}});
  }
  for(std::size_t col = 0; col < r.inflated.surface_face_of_column.size(); ++col) {
    const auto& p = r.inflated.mesh.prisms()[col * std::size_t(r.inflated.number_of_layers)].vertices;
    add_triangle(wall_edges, {{p[0] % n, p[1] % n, p[2] % n}});
  }
  // same node pairs as the wall, each used as often as on the wall: the front is the wall lifted
  EXPECT_EQ(front_edges, wall_edges) << label;
  for(const auto& [e, uses] : front_edges)
    EXPECT_LE(uses, 2) << label;
  EXPECT_EQ(stack.top_triangles.size() + r.report.removed_columns.size(), r.inflated.surface_face_of_column.size())
    << label;
  // and the top triangles of the front are not degenerate
  EXPECT_LT(r.report.max_front_aspect_ratio, 1e6) << label;

  // An independent look at the domain's boundary (crossings between cells are
  // check_mesh's): every vertex of the layers above the wall whose node slides on
  // nothing lies strictly inside the domain the surface mesh bounds (exact).
  const CGAL::Side_of_triangle_mesh<SSM::Classified_surface_mesh<K>::Mesh, K> side(c.surface.mesh());
  std::size_t outside = 0, tested = 0;
  std::vector<char> used(mesh.number_of_vertices(), 0);
  for(const auto& cell : mesh.prisms())
    for(auto v : cell.vertices)
      used[v] = 1;
  for(const auto& cell : mesh.pyramids())
    for(auto v : cell.vertices)
      used[v] = 1;
  for(const auto& cell : mesh.tetrahedra())
    for(auto v : cell.vertices)
      used[v] = 1;
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v) {
    const std::size_t old = old_of_new[v];
    if(!used[v] || old < n || r.inflated.junctions[old % n].kind != SSM::Junction_kind::none)
      continue;
    ++tested;
    outside += side(mesh.point(SSM::Vertex_index(v))) != CGAL::ON_BOUNDED_SIDE;
  }
  EXPECT_GT(tested, 0u) << label;
  EXPECT_EQ(outside, 0u) << label;
}

void expect_report_adds_up(const Result& r, const std::string& label)
{
  const auto total = r.report.total();
  const int layers = r.inflated.number_of_layers;
  EXPECT_EQ(total.wall_faces, r.inflated.surface_face_of_column.size()) << label;
  EXPECT_EQ(total.prisms_inflated, std::size_t(layers) * total.wall_faces) << label;
  EXPECT_EQ(total.prisms_kept + total.total_removed(), total.prisms_inflated) << label;
  EXPECT_EQ(total.prisms_kept, r.stack.mesh.prisms().size()) << label;
  EXPECT_EQ(total.pyramids, r.stack.mesh.pyramids().size()) << label;
  EXPECT_EQ(total.tetrahedra, r.stack.mesh.tetrahedra().size()) << label;
  EXPECT_LE(total.faces_with_all_layers, total.faces_with_some_layer) << label;
  EXPECT_EQ(total.wall_faces - total.faces_with_some_layer, r.report.removed_columns.size()) << label;
  EXPECT_GE(total.thickness_fraction.min, 0) << label;
  EXPECT_LE(total.thickness_fraction.max, 1 + 1e-12) << label;
  EXPECT_GE(r.report.number_of_rounds, 1) << label;
}

void print(const Result& r, const std::string& label)
{
  std::cout << "---- " << label << "\n";
  SSM::print_report(std::cout, r.report);
}

} // namespace

TEST(RemoveInvalidPrisms, ValidLayersAreKeptWhole)
{
  const auto& c = layer_test::gallery_case("leaned_cylinder?angle=45&resolution=64");
  Result r;
  r.inflated = SSM::inflate_layers(*c.brep, c.surface, c.viscous,
                                   P::number_of_layers(4, P::first_layer_height(1e-3 * c.cylinder_diameter)));
  r.stack = r.inflated;
  ASSERT_TRUE(SSM::check_mesh(r.inflated.mesh).valid());
  r.report = SSM::remove_invalid_prisms(r.stack, *c.brep, c.surface);
  print(r, "leaned 45, automatic thickness");
  expect_contract(r, c, "leaned 45");
  expect_report_adds_up(r, "leaned 45");
  // nothing crosses: every prism stays, the mesh is the same
  EXPECT_EQ(r.stack.mesh.prisms().size(), r.inflated.mesh.prisms().size());
  EXPECT_EQ(r.report.total().total_removed(), 0u);
  EXPECT_EQ(r.report.number_of_rounds, 1);
  EXPECT_EQ(r.stack.mesh.number_of_vertices(), r.inflated.mesh.number_of_vertices());
  EXPECT_GT(r.report.number_of_exact_tests, r.inflated.mesh.prisms().size()); // the neighbours were tested
}

TEST(RemoveInvalidPrisms, LeanedCylinderAt20_15_10Degrees)
{
  for(const char* angle : {"20", "15", "10"}) {
    const std::string spec = std::string("leaned_cylinder?angle=") + angle + "&resolution=32";
    const auto& c = layer_test::gallery_case(spec, 0.12);
    // a thick stack: 4 layers of ratio 1.2 from 0.04 of the diameter, 0.21 diameters in all
    const Result r = layers_and_removal(c, c.viscous, 4, 0.04 * c.cylinder_diameter);
    const std::string label = "leaned " + std::string(angle);
    print(r, label);
    expect_contract(r, c, label);
    expect_report_adds_up(r, label);
    const auto total = r.report.total();
    EXPECT_GT(total.total_removed(), 0u) << label; // the wedge at the floor is too narrow for the stack
    // local: most of the walls keep all their layers, and almost all keep some
    EXPECT_GT(total.full_coverage(), 60.0) << label;
    EXPECT_GT(total.partial_coverage(), 90.0) << label;
  }
}

TEST(RemoveInvalidPrisms, ParallelWallsCloserThanTheStack)
{
  // the floor and the ceiling 0.1 apart, both inflated with a stack of 0.074 each; the
  // layers slide on the upright cylinder and the box's sides
  const auto& c =
    layer_test::gallery_case("box_cylinder?angle=90&height=0.1&length=1.5&width=0.8&radius=0.1&resolution=24", 0.06);
  const Result r = layers_and_removal(c, {"floor", "ceiling"}, 5, 0.01);
  print(r, "parallel walls");
  expect_contract(r, c, "parallel walls");
  expect_report_adds_up(r, "parallel walls");
  const auto total = r.report.total();
  EXPECT_GT(total.removed(SSM::Prism_removal_reason::crossing_cell) +
              total.removed(SSM::Prism_removal_reason::crossing_boundary),
            0u);
  EXPECT_LT(total.full_coverage(), 50.0); // the stacks cannot both be whole
  EXPECT_GT(total.partial_coverage(), 90.0); // but the first layers stay
}

TEST(RemoveInvalidPrisms, TurbineVaneTrailingEdgeAtTheEndwalls)
{
  const auto& c = layer_test::gallery_case("turbine_vane?resolution=24&upstream=0.2&downstream=0.3", 0.1);
  const Result r = layers_and_removal(c, {"vane", "hub", "shroud"}, 5, 0.006);
  print(r, "turbine vane");
  expect_contract(r, c, "turbine vane");
  expect_report_adds_up(r, "turbine vane");
  const auto total = r.report.total();
  // a global shrink would leave no face with all layers; here the removal is local
  EXPECT_GT(total.full_coverage(), 40.0);
  EXPECT_GT(total.partial_coverage(), 85.0);
}

TEST(RemoveInvalidPrisms, NeighbourRingsRemoveMore)
{
  const auto& c = layer_test::gallery_case("leaned_cylinder?angle=20&resolution=32", 0.12);
  const Result plain = layers_and_removal(c, c.viscous, 4, 0.04 * c.cylinder_diameter);
  const Result ringed = layers_and_removal(c, c.viscous, 4, 0.04 * c.cylinder_diameter, P::neighbour_rings(2));
  expect_contract(ringed, c, "two rings");
  EXPECT_EQ(plain.report.total().removed(SSM::Prism_removal_reason::neighbour_rings), 0u);
  EXPECT_GT(ringed.report.total().removed(SSM::Prism_removal_reason::neighbour_rings), 0u);
  EXPECT_LT(ringed.report.total().prisms_kept, plain.report.total().prisms_kept);
}

TEST(RemoveInvalidPrisms, QualityBoundsRemoveMoreAndAreReported)
{
  const auto& c = layer_test::gallery_case("leaned_cylinder?angle=45&resolution=64");
  const auto inflated = SSM::inflate_layers(*c.brep, c.surface, c.viscous,
                                            P::number_of_layers(3, P::first_layer_height(1e-3 * c.cylinder_diameter)));
  auto strict = inflated;
  // a skew bound below the skew of the junction columns, which lean to slide on their patch
  const auto report = SSM::remove_invalid_prisms(strict, *c.brep, c.surface, P::max_prism_skew_angle(20.0));
  EXPECT_GT(report.total().removed(SSM::Prism_removal_reason::quality), 0u);
  EXPECT_TRUE(SSM::check_mesh(strict.mesh).valid());
  for(const auto& p : report.patches) {
    if(p.prisms_kept > 0) {
      EXPECT_LE(p.max_prism_skew_angle, 20.0) << p.name;
    }
  }
}

TEST(RemoveInvalidPrisms, BadOptionsAndForeignStacksAreRefusedByName)
{
  const auto& c = layer_test::gallery_case("leaned_cylinder?angle=45&resolution=64");
  const auto inflated =
    SSM::inflate_layers(*c.brep, c.surface, c.viscous, P::number_of_layers(2, P::first_layer_height(1e-3)));
  auto expect_refused = [&](auto call, const std::string& name) {
    try {
      call();
      ADD_FAILURE() << "no exception for " << name;
    } catch(const SSM::Input_error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  auto stack = inflated;
  expect_refused([&] { SSM::remove_invalid_prisms(stack, *c.brep, c.surface, P::neighbour_rings(-1)); },
                 "neighbour_rings");
  expect_refused([&] { SSM::remove_invalid_prisms(stack, *c.brep, c.surface, P::max_layer_step(0)); },
                 "max_layer_step");
  expect_refused([&] { SSM::remove_invalid_prisms(stack, *c.brep, c.surface, P::max_prism_twist_angle(200.0)); },
                 "max_prism_twist_angle");
  // a stack cleaned once is not the inflated one any more
  auto cleaned = inflated;
  cleaned.mesh.prisms().pop_back();
  expect_refused([&] { SSM::remove_invalid_prisms(cleaned, *c.brep, c.surface); }, "layer stack");
  // another surface mesh
  const auto& other = layer_test::gallery_case("leaned_cylinder?angle=45&resolution=64", 0.2);
  auto foreign = inflated;
  expect_refused([&] { SSM::remove_invalid_prisms(foreign, *c.brep, other.surface); }, "another surface");
}
