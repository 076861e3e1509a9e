// Tests of Sizing_field: the value of each part alone at chosen points, the
// smallest of several parts, the gap part (through the fluid only, never
// across a solid wall), the estimate the cell budget is judged on, and the
// refinement regions of ssmesh's --refine syntax. No Mesh_3 here: the
// meshes that follow the field are tested with the stages that make them.
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Sizing_field.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/internal/Layer_inflation/layer_heights.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/sizing_parameters.h>

#include "brep_test_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Field = SSM::Sizing_field<K>;
using Brep = SSM::Brep<K>;

namespace {

const double inf = std::numeric_limits<double>::infinity();

// The unit box [0,2]x[0,1]x[0,1] of brep_test, six patches.
const Brep& box_brep()
{
  static const brep_test::Surface surface = brep_test::box(4);
  static const Brep brep(surface);
  return brep;
}

} // namespace

TEST(SizingField, GlobalSizeAlone)
{
  Field f;
  f.global_size = 0.3;
  f.gap_cells = 0;
  EXPECT_DOUBLE_EQ(f(Point(5, 5, 5)), 0.3); // unbound: the global size and the regions
  f.bind(box_brep());
  EXPECT_DOUBLE_EQ(f(Point(1, 0.5, 0.5)), 0.3);
  EXPECT_EQ(f.point_size(Point(1, 0.5, 0.5)), inf);
  Field d; // default: a twentieth of the bounding box diagonal
  d.gap_cells = 0;
  d.bind(box_brep());
  EXPECT_DOUBLE_EQ(d(Point(1, 0.5, 0.5)), box_brep().bbox_diagonal() / 20);
}

TEST(SizingField, PatchSizesAreTheSurfaceLengths)
{
  Field f;
  f.global_size = 0.3;
  f.patch_sizes["ceiling"] = 0.1;
  f.bind(box_brep());
  for(std::size_t s = 0; s < box_brep().number_of_surfaces(); ++s)
    EXPECT_DOUBLE_EQ(f.surface_lengths()[s], box_brep().surface(s).name == "ceiling" ? 0.1 : 0.3)
      << box_brep().surface(s).name;
  EXPECT_DOUBLE_EQ(f(Point(1, 0.5, 0.5)), 0.3); // patch sizes are the surface's, not the volume's
  Field unknown;
  unknown.patch_sizes["roof"] = 0.1;
  try {
    unknown.bind(box_brep());
    ADD_FAILURE() << "no error for an unknown patch";
  } catch(const SSM::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("'roof'"), std::string::npos) << e.what();
  }
}

TEST(SizingField, EachRegionAlone)
{
  Field f;
  f.global_size = 1;
  f.growth_rate = 1.5; // slope 0.5 outside the regions
  f.regions.push_back(Field::box_region({{0, 0, 0}}, {{1, 1, 1}}, 0.1));
  EXPECT_DOUBLE_EQ(f(Point(0.5, 0.5, 0.5)), 0.1);
  EXPECT_DOUBLE_EQ(f(Point(1.4, 0.5, 0.5)), 0.1 + 0.5 * 0.4);
  EXPECT_DOUBLE_EQ(f(Point(1.3, 1.4, 0.5)), 0.1 + 0.5 * 0.5); // 0.3, 0.4: distance 0.5 to the corner edge
  EXPECT_DOUBLE_EQ(f(Point(10, 0, 0)), 1);                    // capped by the global size

  f.regions = {Field::sphere_region({{0, 0, 0}}, 0.5, 0.05)};
  EXPECT_DOUBLE_EQ(f(Point(0.3, 0, 0)), 0.05);
  EXPECT_DOUBLE_EQ(f(Point(0, 0.9, 0)), 0.05 + 0.5 * 0.4);

  f.regions = {Field::cylinder_region({{0, 0, 0}}, {{2, 0, 0}}, 0.5, 0.02)};
  EXPECT_DOUBLE_EQ(f(Point(1, 0.4, 0)), 0.02);
  EXPECT_DOUBLE_EQ(f(Point(1, 0, 0.9)), 0.02 + 0.5 * 0.4);      // radially outside
  EXPECT_DOUBLE_EQ(f(Point(2.3, 0.2, 0)), 0.02 + 0.5 * 0.3);    // past the flat end
  EXPECT_NEAR(f(Point(-0.3, 0, 0.9)), 0.02 + 0.5 * 0.5, 1e-12); // off the end's rim: 0.3, 0.4

  Field user;
  user.global_size = 1;
  user.user_function = [](const Point& p) { return 0.1 + CGAL::to_double(p.x()); };
  EXPECT_DOUBLE_EQ(user(Point(0.2, 0, 0)), 0.3);
  EXPECT_DOUBLE_EQ(user(Point(3, 0, 0)), 1);
  user.user_function = [](const Point&) { return -1.0; };
  EXPECT_THROW(user(Point(0, 0, 0)), SSM::Input_error);
}

TEST(SizingField, GradingFromAPatch)
{
  Field f;
  f.global_size = 0.5;
  f.patch_sizes["inlet"] = 0.02; // x = 0
  f.gradings.push_back({{"inlet"}, 1.2, 0});
  f.gap_cells = 0;
  f.bind(box_brep());
  // wall size 0.02 (the patch's) + 0.2 * distance to the face x = 0, capped at 0.5
  EXPECT_NEAR(f(Point(0.5, 0.5, 0.5)), 0.02 + 0.2 * 0.5, 1e-12);
  EXPECT_NEAR(f(Point(1.5, 0.5, 0.5)), 0.02 + 0.2 * 1.5, 1e-12);
  EXPECT_NEAR(f(Point(0.1, 0.2, 0.9)), 0.02 + 0.2 * 0.1, 1e-12);
  Field far = f;
  far.global_size = 0.1;
  far.gradings = {{{"inlet"}, 1.2, 0.05}}; // its own wall size; the global size caps it
  Field bound = far;
  bound.bind(box_brep());
  EXPECT_NEAR(bound(Point(0.1, 0.5, 0.5)), 0.05 + 0.2 * 0.1, 1e-12);
  EXPECT_NEAR(bound(Point(1.5, 0.5, 0.5)), 0.1, 1e-12);
  Field graded_unbound;
  graded_unbound.gradings = {{{"inlet"}, 1.2, 0}};
  EXPECT_THROW(graded_unbound(Point(0, 0, 0)), SSM::Error);
}

TEST(SizingField, TheSmallestPartWins)
{
  Field f;
  f.global_size = 0.5;
  f.patch_sizes["inlet"] = 0.05;
  f.gradings.push_back({{"inlet"}, 1.5, 0});                                // 0.05 + 0.5 x
  f.regions.push_back(Field::box_region({{1.5, 0, 0}}, {{2, 1, 1}}, 0.08)); // 0.08 in x > 1.5
  f.user_function = [](const Point& p) { return CGAL::to_double(p.z()) > 0.9 ? 0.03 : 10.0; };
  f.gap_cells = 0;
  f.bind(box_brep());
  EXPECT_NEAR(f(Point(0.2, 0.5, 0.5)), 0.15, 1e-12);             // the grading
  EXPECT_NEAR(f(Point(1.0, 5, 0.5)), 0.5, 1e-12);                 // the global size, far from every part
  EXPECT_NEAR(f(Point(0.9, 0.5, 0.5)), 0.08 + 0.2 * 0.6, 1e-12); // the box's transition, 0.2 per unit
  EXPECT_NEAR(f(Point(1.8, 0.5, 0.5)), 0.08, 1e-12);             // inside the box
  EXPECT_NEAR(f(Point(1.8, 0.5, 0.95)), 0.03, 1e-12);            // the user function
  // point_size: the parts that vary, without the global size
  EXPECT_NEAR(f.point_size(Point(1.0, 5, 0.5)), 0.5, 1e-12); // the grading is capped by the global size
}

TEST(SizingField, WakeBehindACylinder)
{
  const auto surface = SSM::make_gallery_surface<K>("cylinder_wake?resolution=48");
  const Brep brep(surface);
  Field f;
  f.global_size = 1;
  f.gap_cells = 0;
  f.regions.push_back(Field::wake_region("cylinder", {{1, 0, 0}}, 4.5, 0.07, 1.01));
  f.bind(brep);
  // inside the shadow (|y| <= 0.5), between the cylinder and x = 5: 0.07 growing by 0.01 per unit past x = 0.5
  EXPECT_NEAR(f(Point(0.8, 0.2, 0.1)), 0.07 + 0.01 * 0.3, 1e-9);
  EXPECT_NEAR(f(Point(4.5, -0.45, 0.1)), 0.07 + 0.01 * 4.0, 1e-9);
  EXPECT_NEAR(f(Point(-0.4, 0.45, 0.1)), 0.07, 1e-9); // beside the body, in its shadow
  // outside: growing at the field's rate (0.2 per unit) from the region
  EXPECT_NEAR(f(Point(3, 1.5, 0.1)), 0.07 + 0.01 * 2.5 + 0.2 * 1.0, 2e-3);
  EXPECT_NEAR(f(Point(6, 0, 0.1)), 0.07 + 0.01 * 4.5 + 0.2 * 1.0, 1e-9);
  EXPECT_NEAR(f(Point(-3, 0, 0.1)), 0.07 + 0.2 * 2.5, 1e-9); // upstream of the body too
  EXPECT_NEAR(f(Point(-8, 0, 0.1)), 1, 1e-9);
  Field no_patch;
  no_patch.regions.push_back(Field::wake_region("tail", {{1, 0, 0}}, 4.5, 0.07));
  EXPECT_THROW(no_patch.bind(brep), SSM::Input_error);
}

TEST(SizingField, BadValuesAreRefusedNamingThem)
{
  const auto refused = [](Field f, const std::string& word) {
    try {
      f.check();
      ADD_FAILURE() << "no error, expected one naming " << word;
    } catch(const SSM::Input_error& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  Field f;
  f.global_size = -1;
  refused(f, "global_size");
  f = Field();
  f.growth_rate = 1;
  refused(f, "growth_rate");
  f = Field();
  f.gap_cells = 0.1;
  refused(f, "gap_cells");
  f = Field();
  f.gradings.push_back({{"x"}, 5, 0});
  refused(f, "ratio");
  f = Field();
  f.regions.push_back(Field::box_region({{1, 0, 0}}, {{0, 1, 1}}, 0.1));
  refused(f, "low corner");
  f = Field();
  f.regions.push_back(Field::sphere_region({{0, 0, 0}}, 0, 0.1));
  refused(f, "radius");
  f = Field();
  f.regions.push_back(Field::sphere_region({{0, 0, 0}}, 1, 0));
  refused(f, "size");
  f = Field();
  f.regions.push_back(Field::wake_region("cylinder", {{0, 0, 0}}, 1, 0.1));
  refused(f, "direction");
}

// Two spheres of radius 0.5 with a gap of 0.005 in a box: the gap part asks
// for the gap over gap_cells between them, the Lipschitz growth spreads it,
// and nothing is refined where no two walls face each other closely.
TEST(SizingField, GapBetweenTwoSpheres)
{
  const brep_test::Surface surface = brep_test::two_spheres_in_box(0.005, 0.5, Point(0, 0, 0), 3, 4);
  const Brep brep(surface);
  Field f;
  f.global_size = 0.1;
  f.bind(brep, 0, {"sphere1", "sphere2"});
  ASSERT_GT(f.number_of_gap_refinements(), 0u);
  // the reference spheres are icospheres (facets sag by about 0.002): the gap
  // is 0.005 to 0.009, three cells across it about 0.002 to 0.003
  EXPECT_LT(f.smallest_gap_size(), 0.009 / 3);
  EXPECT_GE(f.smallest_gap_size(), 0.02 * 0.1 - 1e-12); // never below gap_floor times the size
  EXPECT_LT(f(Point(0, 0, 0)), 0.0035);
  EXPECT_DOUBLE_EQ(f(Point(0, 1.1, 1.1)), 0.1); // far from the gap
  // the growth away from the gap is at most the field's rate
  const double near = f(Point(0, 0.1, 0)), farther = f(Point(0, 0.3, 0));
  EXPECT_LE(farther - near, 0.2 * 0.2 + 1e-9);
  EXPECT_GT(farther, near);
  // the box is no wall here: the spheres' gaps to it are not counted
  Field walls_only_box = Field();
  walls_only_box.global_size = 0.3;
  walls_only_box.bind(brep, 0, {"floor", "ceiling"});
  EXPECT_EQ(walls_only_box.number_of_gap_refinements(), 0u); // the box's 2.4 high is not closer than 3 x 0.3
  Field off;
  off.global_size = 0.1;
  off.gap_cells = 0;
  off.bind(brep, 0, {"sphere1", "sphere2"});
  EXPECT_EQ(off.number_of_gap_refinements(), 0u);
}

// A thin solid wall (the lobed mixer's splitter, 0.04 thick): its two sides
// face each other through the solid, which is no gap; the fluid gaps of the
// case (the ducts between splitter, plug and casing) are measured as such.
TEST(SizingField, ThinSolidWallIsNoGap)
{
  const auto surface = SSM::make_gallery_surface<K>("lobed_mixer?resolution=96");
  const Brep brep(surface);
  Field f;
  f.global_size = 0.2;
  f.bind(brep, 0, {"mixer"});
  // only the mixer is a wall: a gap needs the mixer on both sides, which it has only through
  // its own solid (and where two lobes face each other across the fluid, far more than 0.6 apart)
  EXPECT_EQ(f.number_of_gap_refinements(), 0u) << "smallest " << f.smallest_gap_size();
}

// A cylinder 0.1 D (0.05) above a floor, both walls: the gap gets gap_cells cells.
TEST(SizingField, CylinderCloseAboveAFloor)
{
  // a horizontal cylinder (axis along y, D = 0.5) 0.05 above the floor of a box
  brep_test::Surface s;
  brep_test::add_box(s, Point(-2, -1, 0), Point(2, 1, 1), 4, false, "");
  const double r = 0.25, gap = 0.05, zc = r + gap;
  const int n = 48, m = 8;
  std::vector<std::vector<brep_test::Surface::vertex_descriptor>> ring(m + 1);
  const brep_test::Patch_id cylinder = s.add_patch("cylinder");
  for(int j = 0; j <= m; ++j)
    for(int i = 0; i < n; ++i) {
      const double a = 2 * CGAL_PI * i / n;
      ring[std::size_t(j)].push_back(s.add_vertex(Point(r * std::cos(a), -0.5 + double(j) / m, zc + r * std::sin(a))));
    }
  for(int j = 0; j < m; ++j)
    for(int i = 0; i < n; ++i) {
      const auto a = ring[std::size_t(j)][std::size_t(i)], b = ring[std::size_t(j)][std::size_t((i + 1) % n)];
      const auto c = ring[std::size_t(j + 1)][std::size_t((i + 1) % n)], d = ring[std::size_t(j + 1)][std::size_t(i)];
      s.add_face(a, b, c, cylinder);
      s.add_face(a, c, d, cylinder);
    }
  // caps (normals into the body)
  for(int j : {0, m}) {
    const auto centre = s.add_vertex(Point(0, -0.5 + double(j) / m, zc));
    for(int i = 0; i < n; ++i) {
      const auto a = ring[std::size_t(j)][std::size_t(i)], b = ring[std::size_t(j)][std::size_t((i + 1) % n)];
      if(j == 0)
        s.add_face(centre, b, a, cylinder);
      else
        s.add_face(centre, a, b, cylinder);
    }
  }
  const Brep brep(s);
  Field f;
  f.global_size = 0.2;
  f.bind(brep, 0, {"cylinder", "floor"});
  ASSERT_GT(f.number_of_gap_refinements(), 0u);
  // under the cylinder the gap is 0.05 (plus the facets' sag): 3 cells across
  EXPECT_NEAR(f(Point(0, 0, gap / 2)), gap / 3, 0.01);
  EXPECT_DOUBLE_EQ(f(Point(1.8, 0, 0.9)), 0.2);
}

TEST(SizingField, SurfaceEstimate)
{
  Field f;
  f.global_size = 0.1;
  f.gap_cells = 0;
  f.bind(box_brep());
  // area 10 / (sqrt(3)/4 0.01)
  EXPECT_NEAR(f.estimated_surface_triangles(), 10 / (std::sqrt(3.0) / 4 * 0.01), 1);
  Field tiny;
  tiny.global_size = 1e-9;
  tiny.gap_cells = 0;
  tiny.bind(box_brep());
  const auto e = SSM::internal::estimate_sizing(box_brep(), tiny);
  EXPECT_GT(e.surface_triangles, 1e18);
  try {
    SSM::internal::check_cell_budget(e, 0, 5e7, "test");
    ADD_FAILURE() << "no refusal";
  } catch(const SSM::Input_error& error) {
    EXPECT_NE(std::string(error.what()).find("max_cells"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("cells"), std::string::npos) << error.what();
  }
}

TEST(SizingField, LayersForTheLastHeight)
{
  SSM::Layer_spec spec;
  spec.first_layer_height = 0.005;
  spec.growth_ratio = 1.15;
  // 0.005 * 1.15^(n-1) closest to 0.5 * 0.04 = 0.02: n - 1 = log(4) / log(1.15) = 9.9
  EXPECT_EQ(SSM::internal::Layer_inflation::layers_for_last_height(spec, 0.02, 10), 11);
  EXPECT_EQ(SSM::internal::Layer_inflation::layers_for_last_height(spec, 0.001, 10), 1);
  spec.growth_ratio = 1;
  EXPECT_EQ(SSM::internal::Layer_inflation::layers_for_last_height(spec, 0.02, 10), 10);
}
