// Tests of mesh_surface(): every gallery case and the simple shapes made in
// code mesh conformingly (closed, manifold, no self-intersection, every B-rep
// edge a chain of mesh edges, min angle >= 20 degrees away from B-rep
// vertices), vertices lie on the reference geometry and are classified on
// the right B-rep entity, faces keep their patch and orientation; sizing
// (global, per patch, curvature) is followed; both meshers work; bodies
// with no B-rep edge on them are meshed, and a sheet lost or shrunk is an
// error naming it; the ssmesh surface command writes its output and
// summary. This is the one test file that instantiates Mesh_3.
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/IO/read_tagged_surface.h>
#include <CGAL/Semistructured_mesh_3/IO/write_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/IO/write_tagged_stl.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>
#include <CGAL/Semistructured_mesh_3/surface_mesh_quality.h>

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include "brep_test_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace SSM = CGAL::Semistructured_mesh_3;
using brep_test::K;
using brep_test::Point;
using Brep = SSM::Brep<K>;
using Classified = SSM::Classified_surface_mesh<K>;

namespace {

const std::string output_dir = SSM3_TEST_OUTPUT_DIR;

double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// The invariants every surface mesh must hold; `what` names the case.
void expect_valid_surface_mesh(const Classified& out, const Brep& brep, const std::string& what,
                               double min_angle_off_corners = 20)
{
  const SSM::Surface_mesh_quality q = SSM::measure_surface_mesh_quality(out, brep);
  EXPECT_TRUE(q.closed) << what;
  EXPECT_TRUE(q.manifold) << what;
  EXPECT_FALSE(q.self_intersecting) << what;
  EXPECT_EQ(q.preserved_edges, brep.number_of_edges()) << what;
  EXPECT_EQ(q.misclassified_vertices, 0u) << what;
  EXPECT_LE(q.max_vertex_distance, 1e-9 * brep.bbox_diagonal()) << what;
  EXPECT_LE(q.max_vertex_distance_to_entity, 1e-9 * brep.bbox_diagonal()) << what;
  EXPECT_GE(q.min_angle_away_from_corners, min_angle_off_corners) << what;
  EXPECT_GT(q.triangles_per_patch_min, 0u) << what << ": a patch got no triangle";

  const auto& mesh = out.mesh();
  // Each B-rep vertex is exactly one mesh vertex, at the same point.
  std::map<int, int> copies;
  for(auto v : mesh.vertices())
    if(out.dimension(v) == 0) {
      ++copies[out.entity(v)];
      EXPECT_EQ(mesh.point(v), brep.vertex(std::size_t(out.entity(v))).point) << what;
    }
  EXPECT_EQ(copies.size(), brep.number_of_vertices()) << what;
  for(const auto& [vertex, count] : copies)
    EXPECT_EQ(count, 1) << what << ": B-rep vertex " << vertex;
  // Faces point out of the domain, like the reference: along the smooth normal
  // of their surface at each of their vertices inside the surface (which lie
  // on the reference, on their own side of a wall however thin: the centroid
  // of a face next to a sharp trailing edge can be nearer the other side).
  // A face with no such vertex is compared at its centroid.
  const std::size_t against = SSM::internal::faces_against_the_reference(brep, out);
  EXPECT_EQ(against, 0u) << what << ": faces against the reference orientation";
}

double mean_edge_length_on_patch(const Classified& out, SSM::Patch_id patch)
{
  const auto& mesh = out.mesh();
  double sum = 0;
  int n = 0;
  for(auto f : mesh.faces())
    if(out.patch(f) == patch)
      for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        sum += distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
        ++n;
      }
  return sum / n;
}

} // namespace

// One test per gallery case (ctest runs them in parallel).
class GalleryCase : public ::testing::TestWithParam<std::string>
{};

TEST_P(GalleryCase, MeshesConformingly)
{
  const Brep brep(SSM::make_gallery_surface<K>(GetParam()));
  // Fine enough for the thinnest part of the case (the flat plate's domain is
  // thinner than a twentieth of its diagonal) and for its curvature.
  double shortest_edge = brep.bbox_diagonal();
  for(const auto& e : brep.edges())
    shortest_edge = (std::min)(shortest_edge, e.length);
  const double size = (std::min)(brep.bbox_diagonal() / 20, shortest_edge);
  const Classified out = SSM::mesh_surface(
    brep, SSM::parameters::target_edge_length(size, SSM::parameters::curvature_tolerance(1e-3 * brep.bbox_diagonal())));
  expect_valid_surface_mesh(out, brep, GetParam());
  // for the doc's figures (--gtest_output=xml)
  const SSM::Surface_mesh_quality q = SSM::measure_surface_mesh_quality(out, brep);
  RecordProperty("triangles", int(q.triangles));
  RecordProperty("min_angle", std::to_string(q.min_angle));
  RecordProperty("min_angle_off_corners", std::to_string(q.min_angle_away_from_corners));
}

// Left out: at this test's uniform size wing_pylon_nacelle's surface stage
// runs for more than ten minutes, and slotted_wing's flap and trailing edges
// are coarser than Mesh_3 and remeshing can mesh (Mesh_3 stops on one of its
// checks, remeshing folds faces: mesh_surface() refuses that, see below).
// Both mesh with the sizing their gallery case carries, which
// test_gallery_end_to_end uses.
std::vector<std::string> gallery_case_names()
{
  std::vector<std::string> names;
  for(const SSM::Gallery_case& c : SSM::gallery_cases())
    if(c.name != "wing_pylon_nacelle" && c.name != "slotted_wing")
      names.push_back(c.name);
  return names;
}

// What mesh_surface() refuses after a Mesh_3 failure (the slotted wing at the
// uniform size above: Mesh_3 stops on one of its checks, remeshing folds 61
// faces, a run of minutes): faces turned against the
// reference. None on a valid mesh; all of them once the faces are reversed.
TEST(MeshSurface, FacesAgainstTheReferenceAreCounted)
{
  const Brep brep(brep_test::box_with_cavity(3));
  Classified out = SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.3));
  EXPECT_EQ(SSM::internal::faces_against_the_reference(brep, out), 0u);
  CGAL::Polygon_mesh_processing::reverse_face_orientations(out.mesh());
  EXPECT_EQ(SSM::internal::faces_against_the_reference(brep, out), out.mesh().number_of_faces());
}

INSTANTIATE_TEST_SUITE_P(MeshSurface, GalleryCase, ::testing::ValuesIn(gallery_case_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// The surface follows a graded Sizing_field: on the box [0,2]x[0,1]x[0,1]
// graded from its inlet (x = 0) at 0.03 + 0.5 x up to 0.4, each edge's length
// over the field at its midpoint lies within a factor 2.5 of the mean ratio
// for 95% of the edges, and the mean ratio within [0.5, 1.3] (Mesh_3's
// facet size bounds the circumradius, so edges come out a little short).
// Near the inlet the edges are several times shorter than at the outlet.
TEST(MeshSurface, FollowsAGradedSizingField)
{
  const brep_test::Surface surface = brep_test::box(4);
  const Brep brep(surface);
  SSM::Sizing_field<K> field;
  field.global_size = 0.4;
  field.gap_cells = 0;
  field.gradings.push_back({{"inlet"}, 1.5, 0.03});
  const Classified out = SSM::mesh_surface(brep, SSM::parameters::sizing_field(field));
  expect_valid_surface_mesh(out, brep, "graded box");
  const auto h = [](double x) { return (std::min)(0.4, 0.03 + 0.5 * x); };
  std::vector<double> ratios;
  double near_inlet = 0, near_outlet = 0;
  int n_inlet = 0, n_outlet = 0;
  const auto& mesh = out.mesh();
  for(auto e : mesh.edges()) {
    const auto& a = mesh.point(mesh.source(mesh.halfedge(e)));
    const auto& b = mesh.point(mesh.target(mesh.halfedge(e)));
    const double length = std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
    const double x = CGAL::to_double(a.x() + b.x()) / 2;
    ratios.push_back(length / h(x));
    if(x < 0.1) {
      near_inlet += length;
      ++n_inlet;
    } else if(x > 1.9) {
      near_outlet += length;
      ++n_outlet;
    }
  }
  double mean = 0;
  for(double r : ratios)
    mean += r / double(ratios.size());
  EXPECT_GT(mean, 0.5);
  EXPECT_LT(mean, 1.3);
  std::size_t within = 0;
  for(double r : ratios)
    within += r < 2.5 * mean && r > mean / 2.5;
  EXPECT_GT(double(within), 0.95 * double(ratios.size())) << "mean ratio " << mean;
  ASSERT_GT(n_inlet, 0);
  ASSERT_GT(n_outlet, 0);
  EXPECT_GT(near_outlet / n_outlet, 3 * near_inlet / n_inlet);
  // and the unbound field errors are named: a grading from a patch that does not exist
  SSM::Sizing_field<K> unknown = field;
  unknown.gradings = {{{"roof"}, 1.5, 0}};
  try {
    SSM::mesh_surface(brep, SSM::parameters::sizing_field(unknown));
    ADD_FAILURE() << "no error for an unknown patch";
  } catch(const SSM::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("'roof'"), std::string::npos) << e.what();
  }
  // a size making more triangles than the budget is refused before meshing
  EXPECT_THROW(SSM::mesh_surface(brep, SSM::parameters::target_edge_length(1e-6)), SSM::Input_error);
}

TEST(MeshSurface, BoxAndCavityAndCylinder)
{
  const std::vector<std::pair<std::string, brep_test::Surface>> shapes = {
    {"box", brep_test::box(3)}, {"box with cavity", brep_test::box_with_cavity(3)}, {"cylinder", brep_test::cylinder(64, 4)}};
  for(const auto& [name, surface] : shapes) {
    const Brep brep(surface);
    const Classified out = SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.25));
    expect_valid_surface_mesh(out, brep, name);
    EXPECT_EQ(out.patch_names(), surface.patch_names()) << name;
  }
}

TEST(MeshSurface, EdgeVerticesLieOnTheirEdgeAndSurfaceVerticesInsideTheirSurface)
{
  const auto surface = brep_test::box_with_cavity(2);
  const Brep brep(surface);
  const Classified out = SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.3));
  const auto& mesh = out.mesh();
  std::size_t on_edges = 0;
  for(auto v : mesh.vertices()) {
    std::set<SSM::Patch_id> patches;
    for(auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
      patches.insert(out.patch(f));
    const Point& p = mesh.point(v);
    switch(out.brep_dimension(v)) {
    case SSM::Brep_dimension::surface:
      EXPECT_EQ(patches, std::set<SSM::Patch_id>{out.entity(v)});
      break;
    case SSM::Brep_dimension::edge: {
      const auto& e = brep.edge(std::size_t(out.entity(v)));
      EXPECT_EQ(patches, (std::set<SSM::Patch_id>{e.surfaces[0], e.surfaces[1]}));
      EXPECT_LT(distance(brep.closest_point_on_edge(std::size_t(out.entity(v)), p), p), 1e-12);
      ++on_edges;
      break;
    }
    default:
      EXPECT_EQ(patches.size(), 3u); // a box corner joins three sides
    }
  }
  // Nodes on the 24 edges at the target spacing: about length / 0.3 - 1 inner nodes each.
  double expected = 0;
  for(const auto& e : brep.edges())
    expected += e.length / 0.3 - 1;
  EXPECT_GT(double(on_edges), 0.6 * expected);
  EXPECT_LT(double(on_edges), 1.6 * expected);
}

TEST(MeshSurface, GlobalAndPerPatchEdgeLengths)
{
  const auto surface = brep_test::box(2, Point(2, 2, 2));
  const Brep brep(surface);
  const Classified coarse = SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.4));
  const SSM::Patch_id floor = surface.find_patch("floor"), ceiling = surface.find_patch("ceiling");
  EXPECT_GT(mean_edge_length_on_patch(coarse, ceiling), 0.6 * 0.4);
  EXPECT_LT(mean_edge_length_on_patch(coarse, ceiling), 1.2 * 0.4);

  const std::map<std::string, double> fine_floor{{"floor", 0.1}};
  const Classified graded =
    SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.4, SSM::parameters::patch_edge_lengths(fine_floor)));
  expect_valid_surface_mesh(graded, brep, "graded box", 15);
  EXPECT_LT(mean_edge_length_on_patch(graded, floor), 1.2 * 0.1);
  EXPECT_GT(mean_edge_length_on_patch(graded, ceiling), 2 * mean_edge_length_on_patch(graded, floor));
  EXPECT_GT(graded.number_of_faces(), 3 * coarse.number_of_faces());
}

// Mesh_3 spaces a curve's protecting balls between the sizes at its two corners: a corner takes the finest
// length of the B-rep edges at it, not the model's finest (which spaced every edge of a model at the length of
// its finest patch: the slab of gallery:cylinder_wake had all its edges at the cylinder's length).
TEST(MeshSurface, EdgesAwayFromAFinePatchKeepTheirLength)
{
  const auto surface = brep_test::box(2, Point(8, 1, 1));
  const Brep brep(surface);
  const std::map<std::string, double> fine_inlet{{"inlet", 0.05}};
  const Classified out =
    SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.5, SSM::parameters::patch_edge_lengths(fine_inlet)));
  expect_valid_surface_mesh(out, brep, "box with a fine inlet", 15);
  const SSM::Patch_id inlet = surface.find_patch("inlet"), outlet = surface.find_patch("outlet");
  const auto& mesh = out.mesh();
  double outlet_border = 0, inlet_border = 0;
  std::size_t n_outlet = 0, n_inlet = 0, along_x = 0;
  for(auto e : mesh.edges()) {
    const auto h = mesh.halfedge(e);
    const SSM::Patch_id p = out.patch(mesh.face(h)), q = out.patch(mesh.face(mesh.opposite(h)));
    if(p == q)
      continue; // not on a B-rep edge
    const auto &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h));
    const double length = std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
    if(p == outlet || q == outlet) {
      outlet_border += length;
      ++n_outlet;
    } else if(p == inlet || q == inlet) {
      inlet_border += length;
      ++n_inlet;
    } else
      ++along_x;
  }
  ASSERT_GT(n_outlet, 0u);
  ASSERT_GT(n_inlet, 0u);
  EXPECT_GT(outlet_border / double(n_outlet), 0.6 * 0.5);
  EXPECT_LT(inlet_border / double(n_inlet), 1.2 * 0.05);
  // the four edges along x, 8 long, grade from 0.05 at the inlet (Mesh_3 grows its balls slowly along a
  // curve): under half the 4 x 8 / 0.05 segments of edges spaced at the finest length all along
  EXPECT_LT(double(along_x), 4 * 8 / 0.05 / 2);
  EXPECT_GT(double(along_x), 4 * 8 / 0.5);
}

TEST(MeshSurface, CurvatureToleranceRefinesCurvedSurfaces)
{
  const auto surface = brep_test::cylinder(128, 4, 1, 2);
  const Brep brep(surface);
  const double size = 0.6;
  const Classified plain = SSM::mesh_surface(brep, SSM::parameters::target_edge_length(size));
  const double tolerance = 2e-3;
  const Classified curved =
    SSM::mesh_surface(brep, SSM::parameters::target_edge_length(size, SSM::parameters::curvature_tolerance(tolerance)));
  expect_valid_surface_mesh(curved, brep, "cylinder with curvature tolerance");
  const auto side = surface.find_patch("side");
  EXPECT_LT(mean_edge_length_on_patch(curved, side), 0.6 * mean_edge_length_on_patch(plain, side));
  const auto q_plain = SSM::measure_surface_mesh_quality(plain, brep);
  const auto q_curved = SSM::measure_surface_mesh_quality(curved, brep);
  EXPECT_LT(q_curved.max_face_deviation, 0.5 * q_plain.max_face_deviation);
  EXPECT_LT(q_curved.max_face_deviation, 4 * tolerance);
}

TEST(MeshSurface, IsotropicRemeshingIsAnOption)
{
  for(const auto& surface : {brep_test::box_with_cavity(3), brep_test::cylinder(64, 4)}) {
    const Brep brep(surface);
    const Classified out = SSM::mesh_surface(
      brep, SSM::parameters::surface_mesher(SSM::Isotropic_remeshing_tag(), SSM::parameters::target_edge_length(0.25)));
    expect_valid_surface_mesh(out, brep, "isotropic remeshing");
  }
}

TEST(MeshSurface, SameInputSameMesh)
{
  const Brep brep(brep_test::box_with_cavity(2));
  const Classified a = SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.3));
  const Classified b = SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.3));
  ASSERT_EQ(a.number_of_vertices(), b.number_of_vertices());
  auto vb = b.mesh().vertices().begin();
  for(auto va : a.mesh().vertices())
    EXPECT_EQ(a.mesh().point(va), b.mesh().point(*vb++));
}

TEST(MeshSurface, BadOptionsAreInputErrors)
{
  const Brep brep(brep_test::box(1));
  EXPECT_THROW(SSM::mesh_surface(brep, SSM::parameters::target_edge_length(-1.0)), SSM::Input_error);
  EXPECT_THROW(SSM::mesh_surface(brep, SSM::parameters::target_edge_length(std::nan(""))), SSM::Input_error);
  EXPECT_THROW(SSM::mesh_surface(brep, SSM::parameters::curvature_tolerance(-1.0)), SSM::Input_error);
  const std::map<std::string, double> unknown{{"roof", 0.1}};
  try {
    SSM::mesh_surface(brep, SSM::parameters::patch_edge_lengths(unknown));
    ADD_FAILURE() << "an unknown patch name was accepted";
  } catch(const SSM::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("'roof'"), std::string::npos) << e.what();
  }
  const std::map<std::string, double> zero{{"floor", 0.0}};
  EXPECT_THROW(SSM::mesh_surface(brep, SSM::parameters::patch_edge_lengths(zero)), SSM::Input_error);
}

// The last check of mesh_surface() names what is wrong with a surface mesh
// instead of returning it.
TEST(MeshSurface, DefectsOfTheResultAreMeshingErrors)
{
  const Brep brep(brep_test::box(2));
  const Classified good = SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.4));
  EXPECT_NO_THROW(SSM::internal::check_surface_mesh(brep, good));

  Classified open = good;
  CGAL::Euler::remove_face(open.mesh().halfedge(*open.mesh().faces().begin()), open.mesh());
  try {
    SSM::internal::check_surface_mesh(brep, open);
    ADD_FAILURE() << "a mesh with a hole was accepted";
  } catch(const SSM::Meshing_error& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }

  // A vertex of a B-rep edge taken for a surface vertex breaks the edge's chain.
  Classified broken = good;
  for(auto v : broken.mesh().vertices())
    if(broken.dimension(v) == 1) {
      broken.classify(v, SSM::Brep_dimension::surface, brep.edge(std::size_t(broken.entity(v))).surfaces[0]);
      break;
    }
  try {
    SSM::internal::check_surface_mesh(brep, broken);
    ADD_FAILURE() << "a broken edge chain was accepted";
  } catch(const SSM::Meshing_error& e) {
    EXPECT_NE(std::string(e.what()).find("not one chain"), std::string::npos) << e.what();
  }
}

namespace {

// The area of `out` on each patch.
std::vector<double> patch_areas(const Classified& out)
{
  std::vector<double> areas(out.patch_names().size(), 0.);
  for(auto f : out.mesh().faces())
    areas[std::size_t(out.patch(f))] += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, out.mesh()));
  return areas;
}

std::size_t patch_of(const Brep& brep, const std::string& name)
{
  for(std::size_t s = 0; s < brep.number_of_surfaces(); ++s)
    if(brep.surface(s).name == name)
      return s;
  return std::size_t(-1);
}

const std::map<std::string, double> sphere_sizes{{"sphere1", 0.08}, {"sphere2", 0.08}};

std::string meshing_error_of(const std::function<void()>& f)
{
  try {
    f();
  } catch(const SSM::Meshing_error& e) {
    return e.what();
  } catch(const std::exception& e) {
    return std::string("not a Meshing_error: ") + e.what();
  }
  return "no exception";
}

} // namespace

// Bodies with no B-rep edge on them: with features, Mesh_3's initialisation
// protects the feature edges only, and these two spheres (radius 0.2, 0.01
// apart, in a box meshed at 0.4) were left out of the surface mesh without a
// word: the box alone came out, closed and manifold. mesh_surface() seeds the
// sheets the initialisation leaves without a facet of their own; both spheres
// come out with their patch and nearly their area (inscribed triangles of
// edge 0.08 on a radius of 0.2: 2% less).
TEST(MeshSurface, BodiesWithNoBrepEdgeOnThemAreMeshed)
{
  const Brep brep(brep_test::two_spheres_in_box(0.01));
  const Classified out = SSM::mesh_surface(
    brep, SSM::parameters::target_edge_length(0.4, SSM::parameters::patch_edge_lengths(sphere_sizes)));
  expect_valid_surface_mesh(out, brep, "two spheres");
  const std::vector<double> areas = patch_areas(out);
  for(const std::string name : {"sphere1", "sphere2"}) {
    const std::size_t s = patch_of(brep, name);
    ASSERT_LT(s, areas.size()) << name;
    EXPECT_GT(areas[s], 0.97 * brep.surface(s).area) << name;
    EXPECT_LT(areas[s], brep.surface(s).area) << name << ": inscribed in a convex body";
  }
}

// A facet of Mesh_3's initialisation on a body is no hold: this sphere (radius
// 0.2 around (1.2, 0.6, 0.6), at 0.08 in the box at 0.4) gets facets from the
// protection of the box's edges, which the refinement elsewhere destroys, so
// Mesh_3 run once leaves it out. mesh_surface() finds it short and runs
// Mesh_3 once more with points of its own on it.
TEST(MeshSurface, ABodyMetOnlyByChanceIsMeshedOnceMore)
{
  brep_test::Surface input;
  brep_test::add_box(input, Point(-2, -1.2, -1.2), Point(2, 1.2, 1.2), 4, false, "");
  brep_test::add_icosphere(input, Point(1.2, 0.6, 0.6), 0.2, 3, "sphere");
  const Brep brep(input);
  const std::size_t sphere = patch_of(brep, "sphere");
  SSM::internal::Surface_sizing sizing;
  sizing.target_edge_length = 0.4;
  sizing.patch_edge_lengths = {{"sphere", 0.08}};
  const std::vector<double> lengths = SSM::internal::surface_edge_lengths(brep, sizing);
  const Classified once = SSM::internal::mesh_brep_surfaces_with_Mesh_3(brep, lengths, sizing);
  EXPECT_EQ(patch_areas(once)[sphere], 0.) << "Mesh_3 run once meshed the sphere: this test no longer shows the case";
  const std::vector<bool> short_of_area = SSM::internal::short_sheets(brep, once, sizing);
  for(std::size_t k = 0; k < brep.number_of_sheets(); ++k)
    EXPECT_EQ(short_of_area[k], brep.surface_of_sheet(k) == sphere) << "sheet " << k;
  const Classified twice = SSM::internal::mesh_brep_surfaces_with_Mesh_3(brep, lengths, sizing, short_of_area);
  EXPECT_GT(patch_areas(twice)[sphere], 0.97 * brep.surface(sphere).area);

  const Classified out = SSM::mesh_surface(
    brep, SSM::parameters::target_edge_length(0.4, SSM::parameters::patch_edge_lengths(sizing.patch_edge_lengths)));
  expect_valid_surface_mesh(out, brep, "a sphere met by chance");
  EXPECT_GT(patch_areas(out)[sphere], 0.97 * brep.surface(sphere).area);
}

// The check at the end of mesh_surface(): a sheet missing from the result, or
// with much less than its area, is a Meshing_error naming the patch, its
// area, a point on it, and the gap to the nearest surface when that is below
// the size, with a size that would resolve it.
TEST(MeshSurface, ALostOrShrunkenSheetIsAMeshingErrorNamingIt)
{
  const Brep brep(brep_test::two_spheres_in_box(0.01));
  SSM::internal::Surface_sizing sizing;
  sizing.target_edge_length = 0.4;
  sizing.patch_edge_lengths = sphere_sizes;
  const Classified good = SSM::mesh_surface(
    brep, SSM::parameters::target_edge_length(0.4, SSM::parameters::patch_edge_lengths(sphere_sizes)));
  EXPECT_NO_THROW(SSM::internal::check_surface_sheets(brep, good, sizing, "test"));
  const SSM::Patch_id sphere2 = SSM::Patch_id(patch_of(brep, "sphere2"));

  // sphere2 removed whole: the mesh is still closed and manifold
  Classified lost = good;
  for(auto f : good.mesh().faces())
    if(good.patch(f) == sphere2)
      CGAL::Euler::remove_face(lost.mesh().halfedge(f), lost.mesh());
  const std::string lost_message =
    meshing_error_of([&] { SSM::internal::check_surface_sheets(brep, lost, sizing, "test"); });
  for(const char* part : {"test: a sheet of patch 'sphere2' is missing (its area is 0.5",
                          "the gap between 'sphere2' and 'sphere1' is 0.01, below the surface size 0.08 there: give a "
                          "size below 0.0033 near it"})
    EXPECT_NE(lost_message.find(part), std::string::npos) << part << " not in: " << lost_message;
  EXPECT_EQ(lost_message.find("'sphere1' is missing"), std::string::npos) << lost_message;

  // half of sphere2 removed: it shrank
  Classified half = good;
  for(auto f : good.mesh().faces())
    if(good.patch(f) == sphere2 && good.mesh().point(good.mesh().target(good.mesh().halfedge(f))).y() > 0.6)
      CGAL::Euler::remove_face(half.mesh().halfedge(f), half.mesh());
  const std::string half_message =
    meshing_error_of([&] { SSM::internal::check_surface_sheets(brep, half, sizing, "test"); });
  EXPECT_NE(half_message.find("test: a sheet of patch 'sphere2' shrank to 0.2"), std::string::npos) << half_message;
}

// A pebble of radius 0.05 as close to the floor and to the front of the box
// as its radius, at the box's size 0.4: Mesh_3 runs out of its budget there
// and remeshing shrinks the pebble to a third of its area. mesh_surface()
// refuses it naming both failures, the pebble, the gap and a size that
// resolves it; ssmesh surface and ssmesh mesh exit with 1 and write nothing.
TEST(MeshSurface, AnUnresolvedSmallBodyIsAMeshingErrorNamingIt)
{
  const auto input = brep_test::pebble_in_box();
  const Brep brep(input);
  const std::string message =
    meshing_error_of([&] { SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.4)); });
  for(const char* part : {"surface meshing with Mesh_3: ", "isotropic remeshing failed too",
                          "a sheet of patch 'pebble' shrank to", "the gap between 'pebble' and",
                          "is 0.05, below the surface size 0.4 there: give a size below 0.017 near it"})
    EXPECT_NE(message.find(part), std::string::npos) << part << " not in: " << message;
#ifdef SSM3_SSMESH
  const std::string stl = output_dir + "/pebble_in_box.stl";
  SSM::write_tagged_stl(stl, input);
  for(const std::string command : {"surface", "mesh"}) {
    const std::string out = output_dir + "/pebble_in_box_" + command + (command == "mesh" ? ".vtu" : ".vtp");
    const std::string log = output_dir + "/pebble_in_box_" + command + ".log";
    std::remove(out.c_str());
    const std::string run =
      std::string(SSM3_SSMESH) + " " + command + " " + stl + " --size 0.4 -o " + out + " > " + log + " 2>&1";
    const int status = std::system(run.c_str());
    EXPECT_EQ(WEXITSTATUS(status), 1) << run;
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("a sheet of patch 'pebble' shrank to"), std::string::npos) << text.str();
    EXPECT_FALSE(std::ifstream(out).good()) << out;
  }
#endif
}

TEST(MeshSurface, WrittenFilesReadBack)
{
  const auto surface = brep_test::box_with_cavity(2);
  const Brep brep(surface);
  const Classified out = SSM::mesh_surface(brep, SSM::parameters::target_edge_length(0.4));
  for(const std::string extension : {"stl", "msh"}) {
    const std::string file = output_dir + "/surface_cavity." + extension;
    SSM::IO::write_surface_mesh(file, out);
    const auto back = SSM::IO::read_tagged_surface<K>(file);
    EXPECT_EQ(back.number_of_faces(), out.number_of_faces()) << extension;
    EXPECT_EQ(back.mesh().number_of_vertices(), out.number_of_vertices()) << extension;
    EXPECT_EQ(back.patch_names(), out.patch_names()) << extension;
  }
  const std::string vtp = output_dir + "/surface_cavity.vtp";
  SSM::IO::write_surface_mesh(vtp, out);
  std::ifstream in(vtp);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("NumberOfPolys=\"" + std::to_string(out.number_of_faces()) + "\""), std::string::npos);
  EXPECT_NE(text.str().find("Name=\"brep_dimension\""), std::string::npos);
  EXPECT_THROW(SSM::IO::write_surface_mesh(output_dir + "/surface.obj", out), SSM::Input_error);
}

#ifdef SSM3_SSMESH
TEST(MeshSurface, SsmeshSurfaceCommand)
{
  const std::string out = output_dir + "/ssmesh_surface_box_cylinder.vtp";
  const std::string log = output_dir + "/ssmesh_surface.log";
  std::remove(out.c_str());
  const std::string command = std::string(SSM3_SSMESH) + " surface gallery:box_cylinder -o " + out + " > " + log + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_TRUE(std::ifstream(out).good());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  for(const char* row : {"patches / edges / corners", "triangles", "min angle", "max vertex distance"})
    EXPECT_NE(text.str().find(row), std::string::npos) << row << " missing from:\n" << text.str();
  // A bad input file: exit code 2 and the file named.
  const std::string bad = std::string(SSM3_SSMESH) + " surface " + SSM3_TEST_DATA_DIR +
                          "/bad_surfaces/open_box.stl -o " + out + " > " + log + " 2>&1";
  const int status = std::system(bad.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in2(log);
  std::stringstream text2;
  text2 << in2.rdbuf();
  EXPECT_NE(text2.str().find("open_box.stl"), std::string::npos) << text2.str();
}
#endif
