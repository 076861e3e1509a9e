// Tests of fill_with_tetrahedra(): every fill is a valid complex of positive
// tetrahedra whose boundary is exactly the input front, with the volume of
// the region; bad fronts and options raise Input_error naming the defect.
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/Sizing_field.h>
#include <CGAL/Semistructured_mesh_3/fill_with_tetrahedra.h>

#include "fill_test_fronts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>
#include <string>

namespace SSM = CGAL::Semistructured_mesh_3;
using fill_test::Front;
using fill_test::Index;
using fill_test::Mesh;
using fill_test::Point;

namespace {

double signed_volume(const Mesh& m, Index a, Index b, Index c, Index d)
{
  const auto p = [&](Index i) { return m.point(i); };
  return CGAL::to_double(CGAL::determinant(p(b) - p(a), p(c) - p(a), p(d) - p(a))) / 6.0;
}

double front_volume(const Mesh& m, const Front& front)
{
  double v = 0;
  const Point o = m.point(front.front()[0]);
  for(const auto& f : front) {
    const auto p = [&](Index i) { return m.point(i) - o; };
    v += CGAL::to_double(CGAL::determinant(p(f[0]), p(f[1]), p(f[2]))) / 6.0;
  }
  return v;
}

std::array<Index, 3> sorted(std::array<Index, 3> t)
{
  std::sort(t.begin(), t.end());
  return t;
}

// Rotates (a,b,c) so the smallest index comes first: equal results = same oriented triangle.
std::array<Index, 3> canonical(const std::array<Index, 3>& t)
{
  const int k = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
  return {{t[std::size_t(k)], t[std::size_t((k + 1) % 3)], t[std::size_t((k + 2) % 3)]}};
}

// The fill's tetrahedra with the front as boundary (patch "front"), used vertices only,
// for the package's validator.
Mesh fill_as_mesh(const Mesh& after, const Front& front, std::size_t tets_before)
{
  Mesh m;
  std::vector<Index> index(after.points().size(), Index(-1));
  auto vertex = [&](Index v) {
    if(index[v] == Index(-1))
      index[v] = m.add_vertex(after.point(v));
    return index[v];
  };
  for(std::size_t t = tets_before; t < after.tetrahedra().size(); ++t) {
    const auto& v = after.tetrahedra()[t].vertices;
    m.add_tetrahedron(vertex(v[0]), vertex(v[1]), vertex(v[2]), vertex(v[3]));
  }
  const SSM::Patch_id patch = m.add_patch("front");
  for(const auto& f : front)
    m.add_boundary_triangle(vertex(f[0]), vertex(f[1]), vertex(f[2]), patch);
  return m;
}

// The invariants of a fill: check_mesh() finds no defect, and directly (they also
// imply no overlap: positive tetrahedra whose face chain closes on the front cover the
// region once):
// - tetrahedra appended after `tets_before`, all positive by exact orientation;
// - each face shared by two tetrahedra with opposite orientations, or by one
//   tetrahedron and a front face with the same orientation; every front face used once;
// - front points unchanged; the meshed volume is the region's.
void expect_valid_fill(const Mesh& before, const Mesh& after, const Front& front, const SSM::Fill_report& r,
                       std::size_t tets_before = 0)
{
  ASSERT_GE(after.tetrahedra().size(), tets_before);
  const SSM::Mesh_check_report check = SSM::check_mesh(fill_as_mesh(after, front, tets_before));
  std::ostringstream printed;
  SSM::print_report(printed, check);
  ASSERT_TRUE(check.valid()) << printed.str();
  for(std::size_t i = 0; i < before.points().size(); ++i)
    ASSERT_EQ(after.point(Index(i)), before.point(Index(i))) << "point " << i << " moved";
  std::map<std::array<Index, 3>, std::vector<std::array<Index, 3>>> faces; // key: sorted, value: oriented
  double volume = 0;
  std::size_t count = 0;
  for(std::size_t t = tets_before; t < after.tetrahedra().size(); ++t) {
    const auto& c = after.tetrahedra()[t];
    const auto& v = c.vertices;
    ASSERT_EQ(c.region, SSM::Cell_region::interior);
    for(Index u : v)
      ASSERT_LT(u, after.points().size());
    ASSERT_EQ(CGAL::orientation(after.point(v[0]), after.point(v[1]), after.point(v[2]), after.point(v[3])),
              CGAL::POSITIVE)
      << "tetrahedron " << t;
    volume += signed_volume(after, v[0], v[1], v[2], v[3]);
    ++count;
    for(const auto& f : SSM::Cell_faces<4>::face) {
      const std::array<Index, 3> tri{{v[std::size_t(f[0])], v[std::size_t(f[1])], v[std::size_t(f[2])]}};
      faces[sorted(tri)].push_back(canonical(tri));
    }
  }
  std::map<std::array<Index, 3>, std::array<Index, 3>> boundary;
  for(const auto& f : front)
    boundary[sorted(f)] = canonical(f);
  ASSERT_EQ(boundary.size(), front.size());
  std::size_t boundary_seen = 0;
  for(const auto& entry : faces) {
    const auto& uses = entry.second;
    const auto b = boundary.find(entry.first);
    if(b != boundary.end()) {
      ASSERT_EQ(uses.size(), 1u) << "front face used by " << uses.size() << " tetrahedra";
      ASSERT_EQ(uses[0], b->second) << "tetrahedron on the wrong side of a front face";
      ++boundary_seen;
    } else {
      ASSERT_EQ(uses.size(), 2u) << "interior face not shared by exactly two tetrahedra";
      const std::array<Index, 3> reversed{{uses[0][0], uses[0][2], uses[0][1]}};
      ASSERT_EQ(canonical(reversed), uses[1]) << "two tetrahedra on the same side of a face";
    }
  }
  ASSERT_EQ(boundary_seen, front.size()) << "a front face has no tetrahedron";
  const double expected = front_volume(before, front);
  EXPECT_NEAR(volume, expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(r.meshed_volume, expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(r.region_volume, expected, 1e-9 * std::abs(expected));
  EXPECT_EQ(r.number_of_tetrahedra, count);
  EXPECT_EQ(r.number_of_interior_vertices, after.points().size() - before.points().size());
  EXPECT_GT(r.minimum_dihedral_angle, 0.0);
  std::size_t histogram = 0;
  for(std::size_t c : r.dihedral_angle_histogram)
    histogram += c;
  EXPECT_EQ(histogram, 6 * count);
}

struct Filled
{
  Mesh before, after;
  Front front;
  SSM::Fill_report report;
};

template <class NP = CGAL::parameters::Default_named_parameters>
Filled fill(const Mesh& mesh, const Front& front, const NP& np = CGAL::parameters::default_values())
{
  Filled f;
  f.before = mesh;
  f.after = mesh;
  f.front = front;
  f.report = SSM::fill_with_tetrahedra(f.after, front, np);
  return f;
}

void expect_input_error(Mesh mesh, const Front& front, const std::string& words)
{
  try {
    SSM::fill_with_tetrahedra(mesh, front);
    ADD_FAILURE() << "no exception; expected one saying \"" << words << "\"";
  } catch(const SSM::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

} // namespace

TEST(FillWithTetrahedra, UnitCubeCoarse)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{2, 2, 2}});
  const Filled f = fill(m, front);
  expect_valid_fill(f.before, f.after, f.front, f.report);
  EXPECT_EQ(f.report.number_of_shells, 1u);
}

TEST(FillWithTetrahedra, UnitCubeFine)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{12, 12, 12}});
  const Filled f = fill(m, front);
  expect_valid_fill(f.before, f.after, f.front, f.report);
  // The interior needs points: a cube of 12^3 cells cannot be filled from its surface alone well.
  EXPECT_GT(f.report.number_of_interior_vertices, 100u);
  EXPECT_GT(f.report.minimum_dihedral_angle, 5.0);
}

TEST(FillWithTetrahedra, SphereInsideBoxTwoShells)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{-2, -2, -2}}, {{2, 2, 2}}, {{5, 5, 5}});
  fill_test::add_sphere(m, front, Point(0.1, -0.05, 0.02), 1.0, 2, /*outward*/ false);
  const Filled f = fill(m, front);
  expect_valid_fill(f.before, f.after, f.front, f.report);
  EXPECT_EQ(f.report.number_of_shells, 2u);
}

TEST(FillWithTetrahedra, StronglyGradedFront)
{
  // Tiny faces on a small body against a coarse far field: a size ratio of 100.
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{-5, -5, -5}}, {{5, 5, 5}}, {{5, 5, 5}});
  fill_test::add_box(m, front, {{-0.05, -0.05, -0.05}}, {{0.05, 0.05, 0.05}}, {{5, 5, 5}}, /*outward*/ false);
  const Filled f = fill(m, front);
  expect_valid_fill(f.before, f.after, f.front, f.report);
  EXPECT_GT(f.report.minimum_dihedral_angle, 1.0);
}

TEST(FillWithTetrahedra, PrismTopsAroundACylinderInAChannel)
{
  // The front the pipeline hands over: the tops of 10 prism layers (first height 1e-3
  // diameters, ratio 1.2) on a cylinder spanning a channel 6 diameters wide and one high,
  // and the floor, ceiling and side walls triangulated to conform to them. Faces of a
  // twentieth of a diameter at the layers meet faces ten times larger at the walls, and
  // the floor meets the prism tops at a right angle all around.
  Mesh m;
  Front front;
  const double diameter = 1.0;
  const double thickness = fill_test::layer_stack_thickness(1e-3 * diameter, 1.2, 10);
  fill_test::add_layered_cylinder_in_channel(m, front, diameter, thickness, 64, 3.0, 1.0);
  ASSERT_GT(front.size(), 5000u);
  const Filled f = fill(m, front);
  expect_valid_fill(f.before, f.after, f.front, f.report);
  EXPECT_EQ(f.report.number_of_shells, 1u);
  EXPECT_GT(f.report.minimum_dihedral_angle, 5.0);
}

TEST(FillWithTetrahedra, ReportPrintsTheDihedralAngleHistogram)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{4, 4, 4}});
  const Filled f = fill(m, front);
  std::ostringstream printed;
  SSM::print_report(printed, f.report);
  const std::string text = printed.str();
  // One row per 10 degree bin, each with its count; the counts add up to six per tetrahedron.
  std::size_t rows = 0, sum = 0;
  std::istringstream lines(text);
  for(std::string line; std::getline(lines, line);) {
    unsigned low = 0, high = 0;
    std::size_t count = 0;
    char dash = 0;
    std::istringstream row(line);
    if(row >> low >> dash >> high >> count && dash == '-' && high == low + 10) {
      EXPECT_EQ(count, f.report.dihedral_angle_histogram[low / 10]) << line;
      ++rows;
      sum += count;
    }
  }
  EXPECT_EQ(rows, 18u) << text;
  EXPECT_EQ(sum, 6 * f.report.number_of_tetrahedra) << text;
  EXPECT_NE(text.find("dihedral angles: min"), std::string::npos) << text;
  std::ostringstream streamed;
  streamed << f.report;
  EXPECT_EQ(streamed.str(), text);
}

TEST(FillWithTetrahedra, SchoenhardtPrismNeedsAnInteriorPoint)
{
  for(double twist : {10.0, 30.0, 50.0}) {
    Mesh m;
    Front front;
    fill_test::add_schoenhardt_prism(m, front, twist);
    const Filled f = fill(m, front);
    expect_valid_fill(f.before, f.after, f.front, f.report);
    EXPECT_GE(f.report.number_of_interior_vertices, 1u) << "twist " << twist;
  }
}

TEST(FillWithTetrahedra, RandomStarShapedPolyhedra)
{
  for(std::uint64_t seed = 1; seed <= 12; ++seed) {
    Mesh m;
    Front front;
    fill_test::add_random_star_polyhedron(m, front, seed, seed % 3 == 0 ? 2 : 1, seed % 2 == 0 ? 0.3 : 0.6);
    const Filled f = fill(m, front);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_valid_fill(f.before, f.after, f.front, f.report);
  }
}

TEST(FillWithTetrahedra, RandomBumpyTori)
{
  for(std::uint64_t seed = 1; seed <= 3; ++seed) {
    Mesh m;
    Front front;
    fill_test::add_random_torus(m, front, seed, 24, 8, 0.35);
    const Filled f = fill(m, front);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_valid_fill(f.before, f.after, f.front, f.report);
  }
}

TEST(FillWithTetrahedra, KeepsWhatTheMeshAlreadyHolds)
{
  Mesh m;
  const Index lonely = m.add_vertex(Point(7, 7, 7));
  m.add_tetrahedron(lonely, lonely, lonely, lonely, SSM::Cell_region::transition);
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{3, 3, 3}});
  const Filled f = fill(m, front);
  expect_valid_fill(f.before, f.after, f.front, f.report, 1);
  EXPECT_EQ(f.after.tetrahedra()[0].region, SSM::Cell_region::transition);
  EXPECT_EQ(f.after.point(lonely), Point(7, 7, 7));
}

TEST(FillWithTetrahedra, Deterministic)
{
  Mesh m;
  Front front;
  fill_test::add_random_star_polyhedron(m, front, 99, 2, 0.5);
  const Filled a = fill(m, front), b = fill(m, front);
  ASSERT_EQ(a.after.points(), b.after.points());
  ASSERT_EQ(a.after.tetrahedra().size(), b.after.tetrahedra().size());
  for(std::size_t t = 0; t < a.after.tetrahedra().size(); ++t)
    ASSERT_EQ(a.after.tetrahedra()[t].vertices, b.after.tetrahedra()[t].vertices);
}

// The fill follows a Sizing_field (the package's one field, here a box region
// of size 0.1 in a box front of squares 0.5 wide, growing at 1.2 outside it):
// the tetrahedra's mean edge inside the region is within a factor 1.6 of
// 0.1, and they are coarser away from it.
TEST(FillWithTetrahedra, FollowsTheSizingField)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{2, 2, 2}}, {{4, 4, 4}});
  SSM::Sizing_field<CGAL::Exact_predicates_inexact_constructions_kernel> field;
  field.global_size = 0.5;
  field.gap_cells = 0;
  field.regions.push_back(SSM::Sizing_field<CGAL::Exact_predicates_inexact_constructions_kernel>::box_region({{0.6, 0.6, 0.6}}, {{1.4, 1.4, 1.4}}, 0.1));
  const Filled f = fill(m, front, SSM::parameters::sizing_field(field));
  expect_valid_fill(f.before, f.after, f.front, f.report);
  double inside = 0, outside = 0;
  std::size_t n_inside = 0, n_outside = 0;
  for(const auto& t : f.after.tetrahedra()) {
    double x = 0, y = 0, z = 0, edge = 0;
    for(int i = 0; i < 4; ++i) {
      const Point& p = f.after.point(t.vertices[std::size_t(i)]);
      x += CGAL::to_double(p.x()) / 4;
      y += CGAL::to_double(p.y()) / 4;
      z += CGAL::to_double(p.z()) / 4;
      for(int j = i + 1; j < 4; ++j)
        edge += std::sqrt(CGAL::to_double(CGAL::squared_distance(p, f.after.point(t.vertices[std::size_t(j)])))) / 6;
    }
    const auto in = [](double c, double lo, double hi) { return c > lo && c < hi; };
    if(in(x, 0.7, 1.3) && in(y, 0.7, 1.3) && in(z, 0.7, 1.3)) {
      inside += edge;
      ++n_inside;
    } else if(!in(x, 0.2, 1.8) || !in(y, 0.2, 1.8) || !in(z, 0.2, 1.8)) {
      outside += edge;
      ++n_outside;
    }
  }
  ASSERT_GT(n_inside, 100u);
  ASSERT_GT(n_outside, 0u);
  EXPECT_LT(inside / double(n_inside), 1.6 * 0.1);
  EXPECT_GT(inside / double(n_inside), 0.1 / 1.6);
  EXPECT_GT(outside / double(n_outside), 2 * inside / double(n_inside));
}

TEST(FillWithTetrahedra, SizingFieldAndOptions)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{4, 4, 4}});
  const Filled graded = fill(m, front);
  const Filled fine = fill(m, front, SSM::parameters::sizing_field([](const Point&) { return 0.1; }));
  expect_valid_fill(fine.before, fine.after, fine.front, fine.report);
  EXPECT_GT(fine.report.number_of_tetrahedra, 3 * graded.report.number_of_tetrahedra);

  // The growth rate matters away from the front: a box of 8^3 squares of side 1/4.
  Mesh big;
  Front big_front;
  fill_test::add_box(big, big_front, {{0, 0, 0}}, {{2, 2, 2}}, {{8, 8, 8}});
  const Filled fast_growth = fill(big, big_front, SSM::parameters::sizing_growth_rate(2.0));
  const Filled slow_growth = fill(big, big_front, SSM::parameters::sizing_growth_rate(1.05));
  expect_valid_fill(fast_growth.before, fast_growth.after, fast_growth.front, fast_growth.report);
  EXPECT_LT(fast_growth.report.number_of_tetrahedra, slow_growth.report.number_of_tetrahedra * 4 / 5);

  // Optimisation never lowers the worst angle, and it does flip or move something here.
  const Filled raw = fill(m, front, SSM::parameters::number_of_optimization_passes(0));
  expect_valid_fill(raw.before, raw.after, raw.front, raw.report);
  EXPECT_EQ(raw.report.number_of_flips_2_3 + raw.report.number_of_flips_3_2 + raw.report.number_of_flips_4_4 +
              raw.report.number_of_edge_removals + raw.report.number_of_vertex_insertions +
              raw.report.number_of_smoothing_moves,
            0u);
  EXPECT_GT(graded.report.number_of_flips_2_3 + graded.report.number_of_flips_3_2 +
              graded.report.number_of_flips_4_4 + graded.report.number_of_smoothing_moves,
            0u);
}

namespace {
struct Counting_visitor : SSM::Fill_default_visitor
{
  int phases = 0;
  std::vector<std::string> names;
  void on_phase_begin(const char* name) { names.push_back(name); }
  void on_phase_end(const char*, double seconds)
  {
    EXPECT_GE(seconds, 0.0);
    ++phases;
  }
};
} // namespace

TEST(FillWithTetrahedra, VisitorSeesEveryPhase)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{2, 2, 2}});
  Counting_visitor visitor;
  const Filled f = fill(m, front, SSM::parameters::max_retreat_rounds(3).visitor(std::ref(visitor)));
  expect_valid_fill(f.before, f.after, f.front, f.report);
  EXPECT_EQ(visitor.phases, 5);
  ASSERT_EQ(visitor.names.size(), 5u);
  EXPECT_EQ(visitor.names.front(), "input checks");
  EXPECT_EQ(visitor.names.back(), "optimization");
}

// ---- bad input --------------------------------------------------------------

TEST(FillWithTetrahedraInput, EmptyFront) { expect_input_error(Mesh(), Front(), "empty"); }

TEST(FillWithTetrahedraInput, IndexOutOfRange)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{1, 1, 1}});
  front[3][1] = 999;
  expect_input_error(m, front, "uses vertex 999");
}

TEST(FillWithTetrahedraInput, OpenFront)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{2, 2, 2}});
  front.pop_back();
  expect_input_error(m, front, "not closed");
}

TEST(FillWithTetrahedraInput, InconsistentOrientation)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{2, 2, 2}});
  std::swap(front[5][1], front[5][2]);
  expect_input_error(m, front, "not consistently oriented");
}

TEST(FillWithTetrahedraInput, NonManifoldEdge)
{
  // Two cubes sharing an edge, as one front: the edge has four faces.
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{1, 1, 1}});
  Front second;
  fill_test::add_box(m, second, {{1, 1, 0}}, {{2, 2, 1}}, {{1, 1, 1}});
  // Merge the second cube's vertices on x = 1, y = 1 into the first cube's.
  std::map<std::array<double, 3>, Index> by_position;
  for(Index i = 0; i < 8; ++i)
    by_position[{{m.point(i).x(), m.point(i).y(), m.point(i).z()}}] = i;
  for(auto f : second) {
    for(Index& v : f) {
      const auto it = by_position.find({{m.point(v).x(), m.point(v).y(), m.point(v).z()}});
      if(it != by_position.end())
        v = it->second;
    }
    front.push_back(f);
  }
  expect_input_error(m, front, "not manifold");
}

TEST(FillWithTetrahedraInput, NonManifoldVertex)
{
  // Two tetrahedra touching at one vertex.
  Mesh m;
  const Index o = m.add_vertex(Point(0, 0, 0));
  const Index a = m.add_vertex(Point(1, 0, 0)), b = m.add_vertex(Point(0, 1, 0)), c = m.add_vertex(Point(0, 0, 1));
  const Index d = m.add_vertex(Point(-1, 0, 0)), e = m.add_vertex(Point(0, -1, 0)), g = m.add_vertex(Point(0, 0, -1));
  Front front = {{{o, b, a}}, {{o, a, c}}, {{o, c, b}}, {{a, b, c}}, {{o, e, d}}, {{o, d, g}}, {{o, g, e}}, {{d, e, g}}};
  expect_input_error(m, front, "not manifold at vertex 0");
}

TEST(FillWithTetrahedraInput, SelfIntersecting)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{2, 2, 2}});
  fill_test::add_box(m, front, {{0.5, 0.3, 0.2}}, {{1.5, 1.3, 1.2}}, {{2, 2, 2}});
  expect_input_error(m, front, "intersects itself");
}

TEST(FillWithTetrahedraInput, WrongOrientation)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{2, 2, 2}}, /*outward*/ false);
  expect_input_error(m, front, "oriented the wrong way");

  // A body inside a far field must point into the body.
  Mesh n;
  Front nested;
  fill_test::add_box(n, nested, {{-2, -2, -2}}, {{2, 2, 2}}, {{2, 2, 2}});
  fill_test::add_box(n, nested, {{-1, -1, -1}}, {{1, 1, 1}}, {{2, 2, 2}}, /*outward*/ true);
  expect_input_error(n, nested, "oriented the wrong way");
}

TEST(FillWithTetrahedraInput, DegenerateFaceAndCoincidentPoints)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{2, 2, 2}});
  Mesh flat = m;
  const auto f = front[0];
  flat.point(f[2]) = CGAL::midpoint(flat.point(f[0]), flat.point(f[1]));
  try {
    Mesh copy = flat;
    SSM::fill_with_tetrahedra(copy, front);
    ADD_FAILURE() << "no exception for a flattened face";
  } catch(const SSM::Input_error& e) {
    // Flattening a vertex makes a face degenerate, or its neighbours cross.
    const std::string w = e.what();
    EXPECT_TRUE(w.find("degenerate") != std::string::npos || w.find("intersects itself") != std::string::npos) << w;
  }
  Mesh twin = m;
  twin.point(front[0][0]) = twin.point(front.back()[1]);
  EXPECT_THROW(
    {
      Mesh copy = twin;
      SSM::fill_with_tetrahedra(copy, front);
    },
    SSM::Input_error);
}

TEST(FillWithTetrahedraInput, BadOptions)
{
  Mesh m;
  Front front;
  fill_test::add_box(m, front, {{0, 0, 0}}, {{1, 1, 1}}, {{1, 1, 1}});
  Mesh copy = m;
  EXPECT_THROW(SSM::fill_with_tetrahedra(copy, front, SSM::parameters::sizing_growth_rate(0.5)), SSM::Input_error);
  EXPECT_THROW(SSM::fill_with_tetrahedra(copy, front, SSM::parameters::max_retreat_rounds(-1)), SSM::Input_error);
  try {
    SSM::fill_with_tetrahedra(copy, front, SSM::parameters::sizing_field([](const Point&) { return -1.0; }));
    ADD_FAILURE() << "no exception for a negative sizing field";
  } catch(const SSM::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("sizing_field"), std::string::npos) << e.what();
  }
  EXPECT_EQ(copy.points().size(), m.points().size()) << "a failed fill must leave the mesh as it was";
  EXPECT_TRUE(copy.tetrahedra().empty());
}
