// Tests of remove_invalid_prisms() on stress cases of the layers: the leaned
// cylinder at 20, 15 and 10 degrees (the acute wedge at the floor), two
// parallel walls closer than the stack, the turbine vane's thin trailing edge
// at the endwalls, a sharp concave V-groove deeper than the stack and a tight
// convex corner (the apex of a thin pyramid). In each: every cell left passes
// check_mesh (which also finds any two cells of the layers crossing), the top
// front is a closed manifold surface over the viscous walls, no cell crosses
// a face of the domain, the report adds up, and the removal stays local. Bad
// options and a stack that was not inflated on the surface are refused by
// name.
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>
#include <CGAL/Semistructured_mesh_3/remove_invalid_prisms.h>

#include <CGAL/Semistructured_mesh_3/internal/gallery/box_faces.h>
#include <CGAL/Semistructured_mesh_3/internal/Prism_checks/crossing_search.h>

#include "layer_test_cases.h"

#include <CGAL/Side_of_triangle_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  // per wall face: the prisms kept add up to the total, a reason exactly where one was lost, and the worst
  // place keeps the fewest
  ASSERT_EQ(r.report.columns.size(), total.wall_faces) << label;
  std::size_t whole = 0, complete = 0;
  int fewest = layers + 1;
  for(const SSM::Column_coverage& c : r.report.columns) {
    EXPECT_LE(c.prisms_kept, c.prisms_inflated) << label;
    EXPECT_EQ(c.prisms_inflated, layers) << label;
    EXPECT_GE(c.reason, -1) << label;
    EXPECT_LT(c.reason, int(SSM::number_of_prism_removal_reasons)) << label;
    if(c.prisms_kept < c.prisms_inflated) {
      EXPECT_GE(c.reason, 0) << label << ": a column lost a prism for no reason";
    }
    whole += std::size_t(c.prisms_kept);
    complete += c.reason < 0;
    fewest = (std::min)(fewest, c.prisms_kept);
  }
  EXPECT_EQ(whole, total.prisms_kept) << label;
  EXPECT_EQ(complete, total.faces_with_all_layers) << label;
  EXPECT_EQ(total.worst_column_prisms, fewest) << label;
  EXPECT_EQ(total.worst_column_reason < 0, fewest == layers) << label;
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
  // the crossing checks alone (no bound on the face skewness)
  r.report = SSM::remove_invalid_prisms(r.stack, *c.brep, c.surface, P::max_face_skewness(1e9));
  print(r, "leaned 45, automatic thickness");
  expect_contract(r, c, "leaned 45");
  expect_report_adds_up(r, "leaned 45");
  // nothing crosses: every prism stays, the mesh is the same
  EXPECT_EQ(r.stack.mesh.prisms().size(), r.inflated.mesh.prisms().size());
  EXPECT_EQ(r.report.total().total_removed(), 0u);
  EXPECT_EQ(r.report.number_of_rounds, 1);
  EXPECT_EQ(r.report.number_of_certified_rounds, 1); // no cell pair was needed to know it
  EXPECT_EQ(r.stack.mesh.number_of_vertices(), r.inflated.mesh.number_of_vertices());
  EXPECT_GT(r.report.number_of_exact_tests, r.inflated.mesh.prisms().size()); // the neighbours were tested

  // by default the skew faces of the 45-degree corner go (a quality removal, and the cells above and around
  // them), and nothing else: no cell is invalid or crossing
  Result bounded;
  bounded.inflated = r.inflated;
  bounded.stack = r.inflated;
  bounded.report = SSM::remove_invalid_prisms(bounded.stack, *c.brep, c.surface);
  print(bounded, "leaned 45, face skewness at most 3.9");
  expect_contract(bounded, c, "leaned 45, bounded");
  expect_report_adds_up(bounded, "leaned 45, bounded");
  const auto total = bounded.report.total();
  EXPECT_GT(r.report.max_face_skewness, bounded.report.max_face_skewness);
  EXPECT_LE(bounded.report.max_face_skewness, 3.9);
  EXPECT_EQ(total.removed(SSM::Prism_removal_reason::invalid_volume), 0u);
  EXPECT_EQ(total.removed(SSM::Prism_removal_reason::crossing_cell), 0u);
  EXPECT_EQ(total.removed(SSM::Prism_removal_reason::crossing_boundary), 0u);
  if(total.total_removed() > 0) {
    EXPECT_GT(total.removed(SSM::Prism_removal_reason::quality), 0u);
  }
  EXPECT_GT(total.full_coverage(), 95.0);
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
  // the rounds with crossings went to the front-ordered search; the last round, which kept every cell,
  // was certified (and check_mesh agrees: expect_contract)
  EXPECT_LT(r.report.number_of_certified_rounds, r.report.number_of_rounds);
  EXPECT_GE(r.report.number_of_certified_rounds, 1);
}

// The certificate of one round of checks on its own: two columns of one prism each, standing on walls that
// face each other; each prism is valid, crosses no face of the domain (there is none) and meets the bounds,
// so only the certificate can tell whether they overlap.
TEST(RemoveInvalidPrisms, CertificateSeesCrossingsThatNoCellShowsAlone)
{
  using Search = SSM::internal::Prism_checks::Crossing_search<K>;
  using SSM::internal::Prism_checks::Cell_verdict;
  const auto run = [](double floor_top, double ceiling_bottom, int& certified) {
    // nodes 0-2 on the floor z = 0 (their column up), 3-5 on the ceiling z = 1 (down); one layer
    std::vector<K::Point_3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 1}, {0.2, 1.2, 1}, {1.2, 0.2, 1}};
    for(int i = 0; i < 6; ++i) {
      const K::Point_3& p = points[std::size_t(i)];
      points.push_back(K::Point_3(p.x(), p.y(), i < 3 ? floor_top : ceiling_bottom));
    }
    const std::vector<int> height(6, 1);
    const SSM::internal::Stack_numbering numbering{6, &height};
    std::vector<SSM::internal::Layer_cell> cells = {
      SSM::internal::collapsed_cell(SSM::internal::Column{{{0, 1, 2}}}, 0, 1, numbering),
      SSM::internal::collapsed_cell(SSM::internal::Column{{{3, 4, 5}}}, 1, 1, numbering)};
    for(const auto& cell : cells)
      EXPECT_TRUE(SSM::internal::Prism_checks::is_valid_cell<K>(cell, points));
    Search search(points, 6, std::vector<std::array<SSM::Patch_id, 2>>(6, {{-1, -1}}), {}, false);
    const std::vector<Cell_verdict> verdict =
      search.run(cells, 2, SSM::internal::Prism_checks::Quality_bounds{});
    certified = search.number_of_certified_rounds();
    return verdict;
  };
  int certified = -1;
  // 0.4 apart: nothing to find, and the certificate says so
  std::vector<Cell_verdict> verdict = run(0.3, 0.7, certified);
  EXPECT_EQ(verdict[0], Cell_verdict::accepted);
  EXPECT_EQ(verdict[1], Cell_verdict::accepted);
  EXPECT_EQ(certified, 1);
  // overlapping by 0.2: the certificate fails, the front-ordered search rejects both (same layer)
  verdict = run(0.6, 0.4, certified);
  EXPECT_EQ(verdict[0], Cell_verdict::crossing_cell);
  EXPECT_EQ(verdict[1], Cell_verdict::crossing_cell);
  EXPECT_EQ(certified, 0);
  // touching along a plane (the floor's tops at the ceiling's bottom): a contact they do not share, a crossing
  verdict = run(0.5, 0.5, certified);
  EXPECT_EQ(verdict[0], Cell_verdict::crossing_cell);
  EXPECT_EQ(certified, 0);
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

namespace {

namespace G = CGAL::Semistructured_mesh_3::internal::gallery;
using Point_3 = K::Point_3;
using Vector_3 = K::Vector_3;

Vector_3 unit(const Vector_3& v)
{
  return v / std::sqrt(v.squared_length());
}

// A channel over a wall profile: the closed polygon `profile` in the (x, z)
// plane, counterclockwise, with the patch of each of its segments
// (`segment_patch[i]` from vertex i to i + 1), extruded along y over [0,
// width]; the two ends are on "symmetry". Faces point out of the domain.
SSM::Tagged_surface_mesh<K> extruded_profile(const std::vector<std::array<double, 2>>& profile,
                                             const std::vector<std::string>& segment_patch, double width,
                                             double spacing)
{
  G::Surface_builder<K> b("extruded_profile");
  const std::size_t m = profile.size();
  std::vector<std::size_t> low(m), high(m);
  std::vector<G::Polyline> along_y(m), at_low(m), at_high(m);
  for(std::size_t i = 0; i < m; ++i) {
    low[i] = b.add_point(profile[i][0], 0, profile[i][1]);
    high[i] = b.add_point(profile[i][0], width, profile[i][1]);
    along_y[i] = b.add_segment_with_spacing(low[i], high[i], spacing);
  }
  for(std::size_t i = 0; i < m; ++i) {
    at_low[i] = b.add_segment_with_spacing(low[i], low[(i + 1) % m], spacing);
    at_high[i] = b.add_segment_with_spacing(high[i], high[(i + 1) % m], spacing);
  }
  for(std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % m;
    const G::Polyline loop =
        G::join_loop({at_low[i], along_y[j], G::reversed(at_high[i]), G::reversed(along_y[i])}, "strip");
    // u x v is the inward normal of a counterclockwise profile; the origin is a copy (the face adds points
    // to the builder, which may move the ones it holds)
    const K::Point_3 origin = b.point(low[i]);
    G::add_planar_face(b, {loop}, origin, unit(b.point(low[j]) - origin), Vector_3(0, 1, 0), spacing, true,
                       b.patch(segment_patch[i]), segment_patch[i]);
  }
  const SSM::Patch_id symmetry = b.patch("symmetry");
  G::add_planar_face(b, {G::join_loop(at_low, "end y = 0")}, Point_3(0, 0, 0), Vector_3(1, 0, 0), Vector_3(0, 0, 1),
                     spacing, false, symmetry, "symmetry");
  G::add_planar_face(b, {G::join_loop(at_high, "end y = width")}, Point_3(0, width, 0), Vector_3(1, 0, 0),
                     Vector_3(0, 0, 1), spacing, true, symmetry, "symmetry");
  return b.build();
}

// The box [0, length] x [0, width] x [0, height] with a square pyramid on
// its floor (patch "spike"), base half-width `half_base` around (cx, cy),
// apex `apex_height` above the floor.
SSM::Tagged_surface_mesh<K> box_with_spike(double length, double width, double height, double cx, double cy,
                                           double half_base, double apex_height, double spacing)
{
  G::Surface_builder<K> b("box_with_spike");
  for(const char* name : {"inlet", "outlet", "symmetry", "floor", "farfield", "spike"})
    b.patch(name);
  // base counterclockwise seen from above
  const std::array<std::array<double, 2>, 4> corner{{{{cx - half_base, cy - half_base}},
                                                     {{cx + half_base, cy - half_base}},
                                                     {{cx + half_base, cy + half_base}},
                                                     {{cx - half_base, cy + half_base}}}};
  std::array<std::size_t, 4> base;
  for(int i = 0; i < 4; ++i)
    base[std::size_t(i)] = b.add_point(corner[std::size_t(i)][0], corner[std::size_t(i)][1], 0);
  const std::size_t apex = b.add_point(cx, cy, apex_height);
  std::array<G::Polyline, 4> edge, ridge;
  for(std::size_t i = 0; i < 4; ++i) {
    edge[i] = b.add_segment_with_spacing(base[i], base[(i + 1) % 4], spacing);
    ridge[i] = b.add_segment_with_spacing(base[i], apex, spacing);
  }
  for(std::size_t i = 0; i < 4; ++i) {
    const std::size_t j = (i + 1) % 4;
    const Point_3 origin = b.point(base[i]);
    const Vector_3 u = unit(b.point(base[j]) - origin);
    const Vector_3 up = b.point(apex) - origin;
    const Vector_3 v = unit(up - u * (up * u));
    // u x v points out of the pyramid, into the fluid
    G::add_planar_face(b, {G::join_loop({edge[i], ridge[j], G::reversed(ridge[i])}, "spike face")}, origin, u, v,
                       spacing, true, b.patch("spike"), "spike");
  }
  G::add_box_faces(b, {{0., 0., 0.}}, {{length, width, height}},
                   {{{"inlet", {}},
                     {"outlet", {}},
                     {"symmetry", {}},
                     {"symmetry", {}},
                     {"floor", {G::join_loop({edge[0], edge[1], edge[2], edge[3]}, "spike base")}},
                     {"farfield", {}}}},
                   spacing);
  return b.build();
}

layer_test::Case case_of(const SSM::Tagged_surface_mesh<K>& input, double edge_length,
                         const std::vector<std::string>& viscous)
{
  layer_test::Case c;
  c.brep = std::make_unique<SSM::Brep<K>>(input);
  c.surface = SSM::mesh_surface(*c.brep, P::target_edge_length(edge_length));
  c.viscous = viscous;
  return c;
}

// Per column of the inflated stack: the wall face's centroid and the layers
// it keeps everywhere (the least height of its nodes).
struct Column_geometry
{
  std::vector<Point_3> centroid;
  std::vector<int> layers_kept;
  std::vector<SSM::Patch_id> patch;
  double longest_wall_edge = 0;
  double thickest_stack = 0;
};

Column_geometry column_geometry(const Result& r, const layer_test::Case& c)
{
  Column_geometry g;
  const auto& mesh = r.inflated.mesh;
  const std::size_t n = r.inflated.number_of_nodes();
  const std::size_t layers = std::size_t(r.inflated.number_of_layers);
  EXPECT_EQ(r.report.node_height.size(), n);
  for(std::size_t col = 0; col < r.inflated.surface_face_of_column.size(); ++col) {
    const auto& p = mesh.prisms()[col * layers].vertices;
    std::array<Point_3, 3> q;
    int kept = int(layers);
    for(int i = 0; i < 3; ++i) {
      q[std::size_t(i)] = mesh.point(p[std::size_t(i)]);
      kept = (std::min)(kept, r.report.node_height[std::size_t(p[std::size_t(i)]) % n]);
    }
    for(int i = 0; i < 3; ++i)
      g.longest_wall_edge = (std::max)(
          g.longest_wall_edge, std::sqrt(CGAL::squared_distance(q[std::size_t(i)], q[std::size_t((i + 1) % 3)])));
    g.centroid.push_back(CGAL::centroid(q[0], q[1], q[2]));
    g.layers_kept.push_back(kept);
    g.patch.push_back(c.surface.patch(SSM::Classified_surface_mesh<K>::face_descriptor(
        static_cast<SSM::Classified_surface_mesh<K>::Mesh::size_type>(r.inflated.surface_face_of_column[col]))));
  }
  for(double t : r.inflated.thickness)
    g.thickest_stack = (std::max)(g.thickest_stack, t);
  return g;
}

} // namespace

TEST(RemoveInvalidPrisms, SharpConcaveVGrooveDeeperThanTheStack)
{
  for(const double opening : {30.0, 45.0, 60.0}) {
    // A floor z = 0 with a groove along y, `opening` degrees between its flanks,
    // 0.6 deep: more than ten times the stack's thickness.
    const double depth = 0.6, groove_x = 0.5, length = 1.0, height = 0.5, width = 0.4;
    const double half_top = depth * std::tan(opening / 2 * CGAL_PI / 180);
    const auto c =
        case_of(extruded_profile({{{0, 0}},
                                  {{groove_x - half_top, 0}},
                                  {{groove_x, -depth}},
                                  {{groove_x + half_top, 0}},
                                  {{length, 0}},
                                  {{length, height}},
                                  {{0, height}}},
                                 {"wall", "wall", "wall", "wall", "outlet", "farfield", "inlet"}, width, 0.1),
                0.025, {"wall"});
    const int layers = 4;
    const Result r = layers_and_removal(c, c.viscous, layers, 0.0065); // 0.035 thick in all
    const std::string label = "V-groove " + std::to_string(int(opening));
    print(r, label);
    expect_contract(r, c, label);
    expect_report_adds_up(r, label);
    const auto total = r.report.total();
    // the stacks of the two flanks meet above the groove's bottom
    EXPECT_GT(total.removed(SSM::Prism_removal_reason::crossing_cell) +
                  total.removed(SSM::Prism_removal_reason::invalid_volume),
              0u)
        << label;

    // Local: a stack of thickness T on a flank reaches the bisector of the groove
    // T / tan(opening / 2) from the bottom (normals square to the flank; taken
    // twice, for the smoothing that tilts them); the stepped front then lowers
    // nodes at most `layers` edges farther. Every wall face beyond that keeps all
    // its layers (removing a failing layer everywhere would leave none with all).
    const Column_geometry g = column_geometry(r, c);
    const double reach =
        2 * g.thickest_stack / std::tan(opening / 2 * CGAL_PI / 180) + (layers + 1) * g.longest_wall_edge;
    std::size_t far = 0, far_on_flanks = 0, far_not_whole = 0, near_not_whole = 0;
    for(std::size_t col = 0; col < g.centroid.size(); ++col) {
      const Point_3& p = g.centroid[col];
      const double from_bottom = std::sqrt(CGAL::square(p.x() - groove_x) + CGAL::square(p.z() + depth));
      const bool whole = g.layers_kept[col] == layers;
      if(from_bottom > reach) {
        ++far;
        far_on_flanks += p.z() < -0.01 ? 1 : 0;
        far_not_whole += whole ? 0 : 1;
      } else
        near_not_whole += whole ? 0 : 1;
    }
    std::cout << label << ": reach " << reach << " (stack " << g.thickest_stack << ", wall edges up to "
              << g.longest_wall_edge << "), " << far << " faces beyond it (" << far_on_flanks << " on the flanks), "
              << near_not_whole << " faces within it lost layers\n";
    EXPECT_GT(far_on_flanks, 0u) << label; // the bound says something about the flanks too
    EXPECT_EQ(far_not_whole, 0u) << label;
    EXPECT_GT(near_not_whole, 0u) << label;
    EXPECT_GE(total.full_coverage(), 100.0 * double(far) / double(g.centroid.size())) << label;
    EXPECT_GT(total.partial_coverage(), 90.0) << label;
  }
}

// In a sharp concave corner the stacks of the two flanks meet on faces along
// the bisector, as short as a layer is thick, between cells that reach a
// wall spacing along their flanks: OpenFOAM's skewness of those faces is
// about 2.5 cot(opening / 2) whatever the sizes (9.3 at 30 degrees), above
// checkMesh's 4. The checks remove the cells on them (max_face_skewness,
// 3.9 by default), and only near the corner.
TEST(RemoveInvalidPrisms, SkewFacesOfASharpConcaveCornerAreRemoved)
{
  const double opening = 30, depth = 0.6, groove_x = 0.5, length = 1.0, height = 0.5, width = 0.4;
  const double half_top = depth * std::tan(opening / 2 * CGAL_PI / 180);
  const auto c = case_of(extruded_profile({{{0, 0}},
                                           {{groove_x - half_top, 0}},
                                           {{groove_x, -depth}},
                                           {{groove_x + half_top, 0}},
                                           {{length, 0}},
                                           {{length, height}},
                                           {{0, height}}},
                                          {"wall", "wall", "wall", "wall", "outlet", "farfield", "inlet"}, width, 0.1),
                         0.025, {"wall"});
  const int layers = 4;
  const double first_height = 0.001; // layers far thinner than the wall spacing
  const Result unlimited = layers_and_removal(c, c.viscous, layers, first_height, P::max_face_skewness(1e9));
  const Result bounded = layers_and_removal(c, c.viscous, layers, first_height, P::max_face_skewness(3.9));
  const Result by_default = layers_and_removal(c, c.viscous, layers, first_height, CGAL::parameters::default_values());
  std::cout << "V-groove 30, layers 0.001 to 0.0017: worst face skewness " << unlimited.report.max_face_skewness
            << " without the bound, " << bounded.report.max_face_skewness << " with it ("
            << bounded.report.total().full_coverage() << "% of the wall faces with all their layers, "
            << unlimited.report.total().full_coverage() << "% without)\n";
  EXPECT_GT(unlimited.report.max_face_skewness, 4.0);
  EXPECT_LE(bounded.report.max_face_skewness, 3.9);
  EXPECT_EQ(by_default.report.max_face_skewness, bounded.report.max_face_skewness);
  expect_contract(bounded, c, "V-groove 30, skewness bounded");
  expect_report_adds_up(bounded, "V-groove 30, skewness bounded");
  EXPECT_GT(bounded.report.total().removed(SSM::Prism_removal_reason::quality), 0u);
  // what it costs: the faces near the groove's bottom, no others
  const Column_geometry g = column_geometry(bounded, c);
  const double reach = 4 * g.longest_wall_edge;
  for(std::size_t col = 0; col < g.centroid.size(); ++col) {
    const Point_3& p = g.centroid[col];
    if(std::sqrt(CGAL::square(p.x() - groove_x) + CGAL::square(p.z() + depth)) > reach) {
      EXPECT_EQ(g.layers_kept[col], layers) << "a face far from the corner at " << p << " lost layers";
    }
  }
  EXPECT_THROW(layers_and_removal(c, c.viscous, layers, first_height, P::max_face_skewness(0)), SSM::Input_error);
}

TEST(RemoveInvalidPrisms, TightConvexCornerAtTheApexOfAThinPyramid)
{
  // A square pyramid on the floor, 0.3 high on a base 0.12 wide: opposite faces
  // meet at 22.6 degrees at the apex, the ridges at 31.6; stacks 0.035 and 0.07
  // thick (more than half the base's width).
  const double cx = 0.5, cy = 0.4, half_base = 0.06, apex_height = 0.3;
  const auto c = case_of(box_with_spike(1.0, 0.8, 0.6, cx, cy, half_base, apex_height, 0.1), 0.025, {"floor", "spike"});
  const int layers = 4;
  std::size_t kept_at_thickest = 0;
  for(const double first_height : {0.0065, 0.013}) {
    const std::string label = "convex corner, first height " + std::to_string(first_height);
    const Result r = layers_and_removal(c, c.viscous, layers, first_height);
    print(r, label);
    expect_contract(r, c, label);
    expect_report_adds_up(r, label);
    const auto total = r.report.total();
    // the fan at the apex and the ridges: the kept prisms meet the default bounds,
    // and every kept cell has a positive least dihedral angle
    const SSM::Patch_layer_report* spike = nullptr;
    for(const auto& p : r.report.patches)
      if(p.name == "spike")
        spike = &p;
    ASSERT_NE(spike, nullptr);
    EXPECT_GT(spike->faces_with_some_layer, 0u);
    EXPECT_LE(total.max_prism_twist_angle, 60.0);
    EXPECT_LE(total.max_prism_skew_angle, 80.0);
    EXPECT_GT(total.min_split_dihedral_angle, 0.0);
    std::cout << label << ": worst kept cells: twist " << total.max_prism_twist_angle << ", skew "
              << total.max_prism_skew_angle << ", least split dihedral " << total.min_split_dihedral_angle
              << " degrees; spike all layers " << spike->full_coverage() << " %, some " << spike->partial_coverage()
              << " %\n";

    // Local: only the spike and the floor around its foot can lose layers; every
    // floor face farther from the spike's axis than its base's half-diagonal, the
    // stack's thickness and the stepped front's reach keeps them all.
    const Column_geometry g = column_geometry(r, c);
    const double reach = half_base * std::sqrt(2.0) + g.thickest_stack + (layers + 1) * g.longest_wall_edge;
    std::size_t far = 0, far_not_whole = 0;
    for(std::size_t col = 0; col < g.centroid.size(); ++col) {
      const Point_3& p = g.centroid[col];
      if(std::hypot(p.x() - cx, p.y() - cy) > reach) {
        ++far;
        far_not_whole += g.layers_kept[col] == layers ? 0 : 1;
      }
    }
    EXPECT_GT(far, g.centroid.size() / 3); // the bound covers a good part of the floor
    EXPECT_EQ(far_not_whole, 0u);
    EXPECT_GT(total.partial_coverage(), 90.0);
    kept_at_thickest = total.prisms_kept;
  }

  // A bound on the split tetrahedra's dihedral angles removes more and holds on what is kept.
  auto strict =
      SSM::inflate_layers(*c.brep, c.surface, c.viscous,
                          P::number_of_layers(layers, P::first_layer_height(0.013, P::automatic_thickness(false))));
  const auto bounded = SSM::remove_invalid_prisms(strict, *c.brep, c.surface, P::min_split_dihedral_angle(5.0));
  EXPECT_TRUE(SSM::check_mesh(strict.mesh).valid());
  EXPECT_GE(bounded.total().min_split_dihedral_angle, 5.0);
  EXPECT_GT(bounded.total().removed(SSM::Prism_removal_reason::quality), 0u);
  EXPECT_LT(bounded.total().prisms_kept, kept_at_thickest);
}

namespace {

// The largest angle (degrees) between a column's wall face and its top, over
// the columns whose nodes stand at different heights (the steps of the front),
// measured as the removal measures it; and the number of such columns.
std::pair<double, std::size_t> largest_step_tilt(const Result& r)
{
  namespace PC = SSM::internal::Prism_checks;
  const auto& mesh = r.inflated.mesh;
  const std::size_t n = r.inflated.number_of_nodes();
  const std::size_t layers = std::size_t(r.inflated.number_of_layers);
  double largest = 0;
  std::size_t stepped = 0;
  for(std::size_t col = 0; col < r.inflated.surface_face_of_column.size(); ++col) {
    const auto& p = mesh.prisms()[col * layers].vertices;
    std::array<SSM::internal::Vector_3d, 3> wall, top;
    std::array<int, 3> height;
    for(std::size_t i = 0; i < 3; ++i) {
      const std::size_t node = std::size_t(p[i]) % n;
      height[i] = r.report.node_height[node];
      wall[i] = SSM::internal::Vector_3d::from_point(mesh.point(SSM::Vertex_index(node)));
      // the top where the checks left it (they may have thinned the column): the final mesh's vertex
      const std::int64_t now = r.report.new_vertex_index[std::size_t(height[i]) * n + node];
      top[i] = now >= 0 ? SSM::internal::Vector_3d::from_point(r.stack.mesh.point(SSM::Vertex_index(now))) : wall[i];
    }
    if(height[0] == height[1] && height[1] == height[2])
      continue;
    ++stepped;
    largest = (std::max)(largest, PC::angle_between((wall[1] - wall[0]).cross(wall[2] - wall[0]),
                                                    (top[1] - top[0]).cross(top[2] - top[0])));
  }
  return {largest, stepped};
}

} // namespace

TEST(RemoveInvalidPrisms, TheFrontStepsOnlyWhereItMust)
{
  // The turbine vane: a few cells fail at the trailing edge and the endwalls.
  // Stepping the front everywhere (one layer per ring of nodes, as the paper)
  // takes most of the layers around them; by default the front steps only
  // where a column's top would turn by more than the twist bound.
  const auto& c = layer_test::gallery_case("turbine_vane?resolution=24&upstream=0.2&downstream=0.3", 0.1);
  const std::vector<std::string> viscous{"vane", "hub", "shroud"};
  const Result everywhere = layers_and_removal(c, viscous, 5, 0.006, P::max_layer_step(1));
  const Result by_default = layers_and_removal(c, viscous, 5, 0.006, CGAL::parameters::default_values());
  print(by_default, "turbine vane, default steps");
  expect_contract(by_default, c, "turbine vane, default steps");
  expect_report_adds_up(by_default, "turbine vane, default steps");
  const auto a = everywhere.report.total(), b = by_default.report.total();
  EXPECT_GT(b.prisms_kept, a.prisms_kept);
  EXPECT_GT(b.full_coverage(), a.full_coverage());
  EXPECT_LT(b.removed(SSM::Prism_removal_reason::stepped_front), a.removed(SSM::Prism_removal_reason::stepped_front));
  const auto [tilt, stepped] = largest_step_tilt(by_default);
  std::cout << "steps everywhere: " << a.prisms_kept << " prisms kept, " << a.full_coverage()
            << " % all layers; by default: " << b.prisms_kept << ", " << b.full_coverage() << " %; " << stepped
            << " stepped columns, tops turned by " << tilt << " degrees at most\n";
  EXPECT_GT(stepped, 0u);
  EXPECT_LE(tilt, 60.0);

  // A thick stack on the leaned cylinder with a tight twist bound: the tops of
  // the stepped columns keep within it.
  const auto& leaned = layer_test::gallery_case("leaned_cylinder?angle=20&resolution=32", 0.12);
  const Result tight =
      layers_and_removal(leaned, leaned.viscous, 4, 0.04 * leaned.cylinder_diameter, P::max_prism_twist_angle(8.0));
  expect_contract(tight, leaned, "leaned 20, twist 8");
  const auto [tight_tilt, tight_stepped] = largest_step_tilt(tight);
  std::cout << "leaned 20, twist 8: " << tight_stepped << " stepped columns, tops turned by " << tight_tilt
            << " degrees at most\n";
  EXPECT_GT(tight_stepped, 0u);
  EXPECT_LE(tight_tilt, 8.0);
}

TEST(RemoveInvalidPrisms, TiltedTopsAreThinnedBeforeTheyLoseLayers)
{
  // The turbine vane's trailing edge loses columns; around them the tops would
  // tilt past the twist bound. By default the nodes there are thinned (every
  // layer kept) before they lose a layer; with min_thinning_fraction 1 they
  // lose layers at once.
  const auto& c = layer_test::gallery_case("turbine_vane?resolution=24&upstream=0.2&downstream=0.3", 0.1);
  const std::vector<std::string> viscous{"vane", "hub", "shroud"};
  const Result never = layers_and_removal(c, viscous, 5, 0.006, P::min_thinning_fraction(1.0));
  const Result thinned = layers_and_removal(c, viscous, 5, 0.006, CGAL::parameters::default_values());
  expect_contract(thinned, c, "turbine vane, thinned");
  expect_report_adds_up(thinned, "turbine vane, thinned");
  expect_contract(never, c, "turbine vane, never thinned");
  const auto a = never.report.total(), b = thinned.report.total();
  std::cout << "never thinned: " << a.full_coverage() << " % all layers, " << a.prisms_kept
            << " prisms; thinned: " << b.full_coverage() << " %, " << b.prisms_kept << " prisms, "
            << thinned.report.number_of_thinned_nodes << " nodes down to " << thinned.report.min_node_thinning << "\n";
  EXPECT_EQ(never.report.number_of_thinned_nodes, 0u);
  EXPECT_GT(thinned.report.number_of_thinned_nodes, 0u);
  EXPECT_GT(b.full_coverage(), a.full_coverage());
  EXPECT_GT(b.prisms_kept, a.prisms_kept);
  EXPECT_LT(b.removed(SSM::Prism_removal_reason::stepped_front), a.removed(SSM::Prism_removal_reason::stepped_front));
  const double least = 0.3; // the default min_thinning_fraction
  EXPECT_GE(thinned.report.min_node_thinning, least - 1e-12);
  // a node thinned above the least fraction kept all its layers, and its top moved towards its wall by its
  // fraction (a node that slides on nothing: along a straight column)
  const std::size_t n = thinned.inflated.number_of_nodes();
  const int layers = thinned.inflated.number_of_layers;
  std::size_t measured = 0;
  for(std::size_t v = 0; v < n; ++v) {
    const double s = thinned.report.node_thinning[v];
    if(s >= 1 || s <= least + 1e-12)
      continue;
    EXPECT_EQ(thinned.report.node_height[v], layers) << "node " << v;
    if(thinned.inflated.junctions[v].kind != SSM::Junction_kind::none || thinned.report.node_height[v] != layers)
      continue;
    const auto& wall = thinned.inflated.mesh.point(SSM::Vertex_index(v));
    const auto& top = thinned.inflated.mesh.point(SSM::Vertex_index(std::size_t(layers) * n + v));
    const std::int64_t now = thinned.report.new_vertex_index[std::size_t(layers) * n + v];
    ASSERT_GE(now, 0);
    const double inflated = std::sqrt(CGAL::to_double(CGAL::squared_distance(wall, top)));
    const double kept = std::sqrt(CGAL::to_double(CGAL::squared_distance(wall, thinned.stack.mesh.point(SSM::Vertex_index(now)))));
    EXPECT_NEAR(kept, s * inflated, 1e-9 * inflated) << "node " << v;
    ++measured;
  }
  EXPECT_GT(measured, 0u);
  // the thinned tops keep within the twist bound
  const auto [tilt, stepped] = largest_step_tilt(thinned);
  EXPECT_GT(stepped, 0u);
  EXPECT_LE(tilt, 60.0);
  // the fraction is checked
  for(double bad : {0.0, -0.5, 1.5, std::nan("")}) {
    SSM::Layer_stack<K> stack = never.inflated;
    try {
      SSM::remove_invalid_prisms(stack, *c.brep, c.surface, P::min_thinning_fraction(bad));
      ADD_FAILURE() << "min_thinning_fraction " << bad << " was taken";
    } catch(const SSM::Input_error& e) {
      EXPECT_NE(std::string(e.what()).find("min_thinning_fraction"), std::string::npos) << e.what();
    }
  }
}
