// Tests of make_semistructured_mesh_3() end to end on the gallery's box with a
// cylinder (upright and leaned), coarse and with few layers: the mesh passes
// check_mesh, every boundary face lies on its input patch, every viscous wall
// face carries its column of prisms, the tets-only and tetrahedra-alone
// variants are valid too; the re-triangulated patches cover exactly the patch
// minus the layer strip and conform to it; per-patch numbers of layers
// (floor vs cylinder) end valid with each patch's count; bad options are
// refused by name; the final check on the patches names a lost one; the
// stages called one by one from public functions make the very same mesh, and
// named parameters chain as CGAL's do.
#include <CGAL/make_semistructured_mesh_3.h>

#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/fill_with_tetrahedra.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/inflate_layers.h>
#include <CGAL/Semistructured_mesh_3/interior_front.h>
#include <CGAL/Semistructured_mesh_3/make_sizing_field.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>
#include <CGAL/Semistructured_mesh_3/remove_invalid_prisms.h>
#include <CGAL/Semistructured_mesh_3/retriangulate_patches.h>
#include <CGAL/Semistructured_mesh_3/snap_to_exact_geometry.h>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <utility>

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
namespace P = SSM::parameters;

namespace {

const SSM::Brep<K>& brep_of(const std::string& spec)
{
  static std::map<std::string, std::unique_ptr<SSM::Brep<K>>> cache;
  auto& b = cache[spec];
  if(!b)
    b = std::make_unique<SSM::Brep<K>>(SSM::make_gallery_surface<K>(spec));
  return *b;
}

const double edge_length = 0.12;

template <class NP>
SSM::Semistructured_mesh_result<K> mesh_with_layers(const std::string& spec, const NP& np)
{
  return CGAL::make_semistructured_mesh_3(
    brep_of(spec), P::viscous_patches(std::vector<std::string>{"floor", "cylinder"},
                                      P::number_of_layers(3, P::first_layer_height(0.004, P::growth_ratio(1.3, np)))));
}

SSM::Semistructured_mesh_result<K> mesh_with_layers(const std::string& spec)
{
  return mesh_with_layers(spec, P::target_edge_length(edge_length));
}

double triangle_area(const Point& a, const Point& b, const Point& c)
{
  return std::sqrt(CGAL::to_double(CGAL::cross_product(b - a, c - a).squared_length())) / 2;
}

// Every boundary face on the reference surface of its patch, and the patch names those of the input.
void expect_faces_on_their_patches(const SSM::Brep<K>& brep, const CGAL::Hybrid_mesh_3<K>& mesh)
{
  ASSERT_EQ(mesh.patch_names().size(), brep.number_of_surfaces());
  for(std::size_t s = 0; s < brep.number_of_surfaces(); ++s)
    EXPECT_EQ(mesh.patch_names()[s], brep.surface(s).name);
  const double tolerance = 1e-9 * brep.bbox_diagonal();
  double worst = 0;
  const auto on_patch = [&](auto& face) {
    for(auto v : face.vertices) {
      const Point& p = mesh.point(v);
      worst = std::max(worst, std::sqrt(CGAL::squared_distance(p, brep.closest_point_on_surface(std::size_t(face.patch), p))));
    }
  };
  for(const auto& t : mesh.boundary_triangles())
    on_patch(t);
  for(const auto& q : mesh.boundary_quadrilaterals())
    on_patch(q);
  EXPECT_LE(worst, tolerance);
}

std::string message_of(const std::function<void()>& f)
{
  try {
    f();
  } catch(const SSM::Input_error& e) {
    return e.what();
  } catch(const std::exception& e) {
    return std::string("not an Input_error: ") + e.what();
  }
  return "no exception";
}

// `min_coverage`: the least fraction of the wall faces with all their layers.
void expect_valid_hybrid_mesh(const std::string& spec, double min_coverage)
{
  const auto result = mesh_with_layers(spec);
  const auto& mesh = result.mesh;
  EXPECT_TRUE(SSM::check_mesh(mesh).valid());
  EXPECT_TRUE(result.check.valid());
  EXPECT_GT(mesh.prisms().size(), 0u);
  EXPECT_GT(mesh.tetrahedra().size(), 0u);
  expect_faces_on_their_patches(brep_of(spec), mesh);
  EXPECT_EQ(mesh.find_patch("layer_top"), -1);

  // every viscous wall triangle carries its column: a face of a layer-1 cell, or one of the bare walls the
  // prism removal reports
  std::set<std::array<SSM::Vertex_index, 3>> layer_one_faces;
  const auto add_faces = [&](const auto& cells, const auto& table) {
    for(const auto& cell : cells)
      if(cell.region == SSM::Cell_region::boundary_layer && cell.layer == 1)
        for(int f = 0; f < table.number_of_faces; ++f)
          if(table.face[f][3] < 0) {
            std::array<SSM::Vertex_index, 3> t{{cell.vertices[std::size_t(table.face[f][0])],
                                                cell.vertices[std::size_t(table.face[f][1])],
                                                cell.vertices[std::size_t(table.face[f][2])]}};
            std::sort(t.begin(), t.end());
            layer_one_faces.insert(t);
          }
  };
  add_faces(mesh.prisms(), SSM::Cell_faces<6>());
  add_faces(mesh.pyramids(), SSM::Cell_faces<5>());
  add_faces(mesh.tetrahedra(), SSM::Cell_faces<4>());
  const SSM::Patch_id floor = mesh.find_patch("floor"), cylinder = mesh.find_patch("cylinder");
  std::size_t wall = 0, with_cells = 0;
  for(const auto& t : mesh.boundary_triangles())
    if(t.patch == floor || t.patch == cylinder) {
      ++wall;
      std::array<SSM::Vertex_index, 3> key = t.vertices;
      std::sort(key.begin(), key.end());
      with_cells += layer_one_faces.count(key);
    }
  EXPECT_EQ(wall, result.number_of_wall_faces);
  EXPECT_EQ(with_cells + result.layers.removed_columns.size(), wall);
  EXPECT_GE(result.coverage(), min_coverage);
  EXPECT_GT(result.layers.total().faces_with_some_layer, 0u);
  EXPECT_EQ(result.layers.total().faces_with_all_layers, result.number_of_complete_columns);
  // the side quads lie on the patches that are not inflated
  for(const auto& q : mesh.boundary_quadrilaterals())
    EXPECT_TRUE(q.patch != floor && q.patch != cylinder);
  EXPECT_GT(mesh.boundary_quadrilaterals().size(), 0u);
  EXPECT_FALSE(result.retriangulated_patches.empty());
}

} // namespace

// The upright cylinder keeps (nearly) all its layers; the leaned one loses
// columns to the prism checks where the cylinder meets the floor at 45 degrees.
TEST(MakeSemistructuredMesh3, BoxCylinderEndToEndIsValid) { expect_valid_hybrid_mesh("box_cylinder", 0.9); }

TEST(MakeSemistructuredMesh3, LeanedCylinderEndToEndIsValid) { expect_valid_hybrid_mesh("leaned_cylinder", 0.0); }

// Two viscous patches with different numbers of layers meet along the
// cylinder's foot: the floor's stack rises to the cylinder's count there.
// The fill closes the front the layers leave (it is checked closed and
// manifold before), the result is valid, the cylinder is inflated with 5
// layers and the floor with 2 (more near the cylinder), nearly all kept.
TEST(MakeSemistructuredMesh3, PerPatchNumbersOfLayersEndToEnd)
{
  std::map<std::string, SSM::Layer_spec> specs;
  specs["floor"].number_of_layers = 2;
  specs["cylinder"].number_of_layers = 5;
  const auto result = mesh_with_layers("box_cylinder", P::patch_layer_specs(specs, P::target_edge_length(edge_length)));
  EXPECT_TRUE(result.check.valid());
  EXPECT_TRUE(SSM::check_mesh(result.mesh).valid());
  expect_faces_on_their_patches(brep_of("box_cylinder"), result.mesh);
  EXPECT_EQ(result.number_of_layers, 5);
  ASSERT_EQ(result.layers.patches.size(), 2u);
  std::map<std::string, SSM::Patch_layer_report> by_name;
  for(const auto& p : result.layers.patches)
    by_name[p.name] = p;
  const auto& floor = by_name["floor"];
  const auto& cylinder = by_name["cylinder"];
  EXPECT_EQ(floor.number_of_layers, 2);
  EXPECT_EQ(cylinder.number_of_layers, 5);
  EXPECT_EQ(cylinder.prisms_inflated, 5 * cylinder.wall_faces);
  EXPECT_GE(floor.prisms_inflated, 2 * floor.wall_faces);
  EXPECT_LT(floor.prisms_inflated, 5 * floor.wall_faces); // the rise stays near the cylinder
  // the upright cylinder keeps (nearly) all its layers, as with one count
  EXPECT_GE(double(cylinder.faces_with_all_layers), 0.9 * double(cylinder.wall_faces));
  EXPECT_GE(double(floor.faces_with_all_layers), 0.9 * double(floor.wall_faces));
  // the layers of the mesh: 5 at most, the highest only next to the cylinder
  int highest = 0;
  std::size_t prisms_above_two = 0;
  for(const auto& p : result.mesh.prisms())
    if(p.region == SSM::Cell_region::boundary_layer) {
      highest = std::max(highest, p.layer);
      prisms_above_two += p.layer > 2;
    }
  EXPECT_EQ(highest, 5);
  EXPECT_GE(prisms_above_two, 3 * cylinder.wall_faces);
  std::cout << "per-patch layers end to end: " << result.mesh.prisms().size() << " prisms, "
            << result.mesh.pyramids().size() << " pyramids, " << result.mesh.tetrahedra().size() << " tetrahedra\n";
  SSM::print_report(std::cout, result.layers);
}

TEST(MakeSemistructuredMesh3, TetsOnlyVariantIsValid)
{
  const auto result = mesh_with_layers("box_cylinder", P::target_edge_length(edge_length, P::tetrahedra_only(true)));
  EXPECT_TRUE(result.check.valid());
  EXPECT_TRUE(result.mesh.prisms().empty());
  EXPECT_TRUE(result.mesh.pyramids().empty());
  EXPECT_TRUE(result.mesh.boundary_quadrilaterals().empty());
  std::size_t layer_tetrahedra = 0;
  for(const auto& t : result.mesh.tetrahedra())
    layer_tetrahedra += t.region == SSM::Cell_region::boundary_layer;
  const auto& cells = result.layers.total();
  EXPECT_EQ(layer_tetrahedra, 3 * cells.prisms_kept + 2 * cells.pyramids + cells.tetrahedra);
  expect_faces_on_their_patches(brep_of("box_cylinder"), result.mesh);
}

TEST(MakeSemistructuredMesh3, NoViscousPatchGivesTetrahedraAlone)
{
  const auto& brep = brep_of("box_cylinder");
  const auto result = CGAL::make_semistructured_mesh_3(brep, P::target_edge_length(edge_length));
  EXPECT_TRUE(result.check.valid());
  EXPECT_TRUE(result.mesh.prisms().empty());
  EXPECT_EQ(result.mesh.boundary_triangles().size(), result.number_of_surface_triangles);
  expect_faces_on_their_patches(brep, result.mesh);
  // and so does --layers 0 with viscous patches
  const auto zero = CGAL::make_semistructured_mesh_3(
    brep, P::viscous_patches(std::vector<std::string>{"floor"}, P::number_of_layers(0, P::target_edge_length(edge_length))));
  EXPECT_TRUE(zero.mesh.prisms().empty());
  EXPECT_TRUE(zero.check.valid());
}

namespace {

// The patches re-triangulated along the layers of `spec` (its gallery case's
// viscous patches): the new triangles and the strips' faces cover each
// patch's area (within `tolerance`, relative: exactly for plane patches with
// straight edges; where new points go back onto a curved patch, or a column
// sliding along a curved edge drops a vertex of it, nearly), and the new
// triangulation closes the front; returns the reports. `flat_junction_angle`:
// inflate_layers()' option (aprons past flat junctions, whose faces are no
// patch's to re-triangulate).
std::vector<SSM::Patch_retriangulation_report> expect_retriangulated_patches_conform(const std::string& spec,
                                                                                   double tolerance = 1e-9,
                                                                                   double flat_junction_angle = 30)
{
  SCOPED_TRACE(spec);
  const auto& brep = brep_of(spec);
  const std::vector<std::string> walls = SSM::gallery_case_of_spec(spec).viscous_patches;
  const auto surface = SSM::mesh_surface(brep, P::target_edge_length(edge_length));
  auto stack = SSM::inflate_layers(brep, surface, walls,
                                   P::number_of_layers(3, P::first_layer_height(0.004, P::growth_ratio(1.3)))
                                     .flat_junction_angle(flat_junction_angle));
  std::vector<bool> viscous(surface.patch_names().size(), false);
  for(std::size_t p = 0; p < viscous.size(); ++p)
    viscous[p] = std::find(walls.begin(), walls.end(), surface.patch_names()[p]) != walls.end();
  const auto plain = SSM::internal::Patch_retriangulation::retriangulate_patches_along_layers(brep, surface, viscous, stack);
  EXPECT_FALSE(plain.reports.empty());
  std::map<SSM::Patch_id, double> original, remade, strip;
  for(auto f : surface.mesh().faces()) {
    std::vector<Point> p;
    for(auto v : CGAL::vertices_around_face(surface.mesh().halfedge(f), surface.mesh()))
      p.push_back(surface.mesh().point(v));
    original[surface.patch(f)] += triangle_area(p[0], p[1], p[2]);
  }
  const auto& points = stack.mesh.points();
  for(std::size_t t = 0; t < plain.triangles.size(); ++t)
    remade[plain.patches[t]] +=
      triangle_area(points[plain.triangles[t][0]], points[plain.triangles[t][1]], points[plain.triangles[t][2]]);
  for(const auto& q : stack.mesh.boundary_quadrilaterals())
    strip[q.patch] += triangle_area(points[q.vertices[0]], points[q.vertices[1]], points[q.vertices[2]]) +
                      triangle_area(points[q.vertices[0]], points[q.vertices[2]], points[q.vertices[3]]);
  std::set<std::string> touched;
  for(const auto& r : plain.reports) {
    touched.insert(r.patch);
    EXPECT_GT(r.new_triangles, 0u);
    EXPECT_GT(r.strip_faces, 0u);
    // quality: no worse than half the smallest angle of the triangles replaced
    EXPECT_GE(r.min_angle_after, 0.5 * r.min_angle_before) << r.patch;
  }
  for(const std::string& name : SSM::gallery_case_of_spec(spec).patch_names) {
    if(std::find(walls.begin(), walls.end(), name) == walls.end()) {
      EXPECT_TRUE(touched.count(name)) << name;
    }
  }
  for(const auto& entry : original) {
    const SSM::Patch_id p = entry.first;
    if(viscous[std::size_t(p)])
      continue;
    EXPECT_NEAR(remade[p] + strip[p], entry.second, tolerance * entry.second) << surface.patch_names()[std::size_t(p)];
  }
  // conformity: tops + non-viscous triangles form a closed manifold front
  std::vector<std::array<SSM::Vertex_index, 3>> front;
  for(const auto& t : stack.top_triangles)
    front.push_back({{t[0], t[2], t[1]}});
  front.insert(front.end(), plain.triangles.begin(), plain.triangles.end());
  EXPECT_NO_THROW(SSM::internal::Pipeline::check_interior_front(stack.mesh, front, [](std::size_t) { return std::string("front"); }));
  // and a front with one triangle less is refused, naming an edge
  front.pop_back();
  try {
    SSM::internal::Pipeline::check_interior_front(stack.mesh, front, [](std::size_t) { return std::string("front"); });
    ADD_FAILURE() << "an open front was accepted";
  } catch(const SSM::Meshing_error& e) {
    EXPECT_NE(std::string(e.what()).find("edge"), std::string::npos);
  }
  return plain.reports;
}

} // namespace

TEST(MakeSemistructuredMesh3, RetriangulatedPatchesCoverTheirAreaAndConform)
{
  for(const auto& r : expect_retriangulated_patches_conform("box_cylinder"))
    EXPECT_EQ(r.pieces, 1u) << r.patch;
}

// A curved patch whose strips no plane flattens: the outer half of a U-bend,
// along the seams in the bend plane (the normal turns by 180 degrees along
// them), is re-triangulated in a conformal chart, its new points on the
// torus, and the mesh ends valid. The layers slide along the seams here
// (flat_junction_angle 0): by default they go on over the whole outer half
// (an apron: the seams are flat junctions) and no strip is left on it.
TEST(MakeSemistructuredMesh3, CurvedPatchIsRetriangulatedInAConformalChart)
{
  const std::string spec = "pipe_bend?roll=90&angle=180&resolution=32";
  const auto reports = expect_retriangulated_patches_conform(spec, 0.01, 0.0);
  const auto outer = std::find_if(reports.begin(), reports.end(), [](const auto& r) { return r.patch == "wall_outer"; });
  ASSERT_NE(outer, reports.end());
  EXPECT_GT(outer->parameterised_pieces, 0u);
  EXPECT_GE(outer->min_angle_after, 10.0);
  const auto result = CGAL::make_semistructured_mesh_3(
    brep_of(spec), P::viscous_patches(std::vector<std::string>{"wall_inner"},
                                      P::number_of_layers(3, P::first_layer_height(0.004, P::target_edge_length(edge_length))))
                     .flat_junction_angle(0.0));
  EXPECT_TRUE(result.check.valid());
  expect_faces_on_their_patches(brep_of(spec), result.mesh);
  // with the aprons (the default) the whole outer half carries layers, every inner face all of them
  const auto apron = CGAL::make_semistructured_mesh_3(
    brep_of(spec), P::viscous_patches(std::vector<std::string>{"wall_inner"},
                                      P::number_of_layers(3, P::first_layer_height(0.004, P::target_edge_length(edge_length)))));
  EXPECT_TRUE(apron.check.valid());
  expect_faces_on_their_patches(brep_of(spec), apron.mesh);
  ASSERT_EQ(apron.layers.aprons.size(), 1u);
  EXPECT_EQ(apron.layers.aprons.front().name, "wall_outer");
  EXPECT_GE(apron.coverage(), result.coverage());
}

// The chart of a band all around a cylinder: no plane keeps its triangles'
// orientation; the conformal map does, and goes back and forth.
TEST(MakeSemistructuredMesh3, RegionChartUnrollsABandAroundAnAxis)
{
  using Mesh = SSM::Classified_surface_mesh<K>::Mesh;
  using Chart = SSM::internal::Patch_retriangulation::Region_chart<K, Mesh>;
  Mesh band;
  const int around = 24, rows = 3;
  std::vector<std::vector<Mesh::Vertex_index>> v(rows + 1);
  for(int j = 0; j <= rows; ++j)
    for(int i = 0; i < around; ++i) {
      const double a = 2 * CGAL_PI * i / around;
      v[std::size_t(j)].push_back(band.add_vertex(Point(std::cos(a), std::sin(a), 0.2 * j)));
    }
  std::vector<Mesh::Face_index> region;
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < around; ++i) { // outward normals
      const auto a = v[std::size_t(j)][std::size_t(i)], b = v[std::size_t(j)][std::size_t((i + 1) % around)],
                 c = v[std::size_t(j + 1)][std::size_t((i + 1) % around)], d = v[std::size_t(j + 1)][std::size_t(i)];
      region.push_back(band.add_face(a, b, c));
      region.push_back(band.add_face(a, c, d));
    }
  EXPECT_FALSE(Chart::plane(band, region, 0.5));
  EXPECT_FALSE(Chart::plane(band, region, -1)); // not even with any turn allowed
  const auto chart = Chart::parameterised(band, region);
  ASSERT_TRUE(chart);
  EXPECT_EQ(chart->kind(), SSM::internal::Patch_retriangulation::Chart_kind::parameterised);
  double area_2 = 0;
  for(auto f : region) {
    std::vector<K::Point_2> q;
    for(auto x : CGAL::vertices_around_face(band.halfedge(f), band))
      q.push_back((*chart)(band, x));
    EXPECT_EQ(CGAL::orientation(q[0], q[1], q[2]), CGAL::LEFT_TURN);
    area_2 += CGAL::to_double(CGAL::area(q[0], q[1], q[2]));
  }
  const double area_3 = 2 * around * 0.2 * rows * std::sin(CGAL_PI / around); // the faces' exact area
  EXPECT_NEAR(area_2, area_3, 1e-9 * area_3);
  // a point of the band's triangles goes to the chart and back to itself
  for(const Point& p : {band.point(v[1][5]), CGAL::midpoint(band.point(v[1][7]), band.point(v[2][8]))})
    EXPECT_LT(std::sqrt(CGAL::squared_distance(chart->point((*chart)(p)), p)), 1e-9) << p;
}

// A stack many times thicker than the triangles of the patches it slides on (4 layers, 0.31 in all, on
// side walls of edges 0.03): its strips span more than the eight rings of triangles the re-triangulation
// grows a region by. Refused (grown further, the new triangles next to such tall strips are too poor for
// checkMesh), the message naming the patch and what helps.
TEST(MakeSemistructuredMesh3, StripsThickerThanEightRingsOfTheirPatchAreRefusedWithAHint)
{
  const std::string spec = "box_cylinder?length=1.5&width=1&height=1&radius=0.1&resolution=48";
  const auto& brep = brep_of(spec);
  const std::vector<std::string> walls = SSM::gallery_case_of_spec(spec).viscous_patches;
  const auto surface = SSM::mesh_surface(brep, P::target_edge_length(0.03));
  auto stack =
    SSM::inflate_layers(brep, surface, walls, P::number_of_layers(4, P::first_layer_height(0.05, P::growth_ratio(1.3))));
  std::vector<bool> viscous(surface.patch_names().size(), false);
  for(std::size_t p = 0; p < viscous.size(); ++p)
    viscous[p] = std::find(walls.begin(), walls.end(), surface.patch_names()[p]) != walls.end();
  const std::string message = message_of(
    [&] { SSM::internal::Patch_retriangulation::retriangulate_patches_along_layers(brep, surface, viscous, stack); });
  EXPECT_NE(message.find("within 8 rings"), std::string::npos) << message;
  EXPECT_NE(message.find("many times thicker than the patch's triangles there"), std::string::npos) << message;
  // the same layers on triangles four times larger fit
  const auto coarse = SSM::mesh_surface(brep, P::target_edge_length(0.12));
  auto fitting =
    SSM::inflate_layers(brep, coarse, walls, P::number_of_layers(4, P::first_layer_height(0.05, P::growth_ratio(1.3))));
  EXPECT_NO_THROW(SSM::internal::Patch_retriangulation::retriangulate_patches_along_layers(brep, coarse, viscous, fitting));
}

// A patch of several faces (the two side walls and the ceiling as one patch
// `side`, as a CFD user names them): each piece, on its own sheet, is
// re-triangulated on its own, and the mesh ends valid.
TEST(MakeSemistructuredMesh3, PatchInSeveralPiecesIsRetriangulatedPieceByPiece)
{
  const auto reports = expect_retriangulated_patches_conform("box_cylinder?merged=1");
  const auto side = std::find_if(reports.begin(), reports.end(), [](const auto& r) { return r.patch == "side"; });
  ASSERT_NE(side, reports.end());
  EXPECT_EQ(side->pieces, 3u); // the floor's strips on both side walls, the cylinder's on the ceiling
  const auto result = mesh_with_layers("box_cylinder?merged=1");
  EXPECT_TRUE(result.check.valid());
  expect_faces_on_their_patches(brep_of("box_cylinder?merged=1"), result.mesh);
}

TEST(MakeSemistructuredMesh3, BadOptionsAreRefusedByName)
{
  const auto& brep = brep_of("box_cylinder");
  EXPECT_NE(message_of([&] {
              CGAL::make_semistructured_mesh_3(
                brep, P::viscous_patches(std::vector<std::string>{"floor"}, P::growth_ratio(7.0)));
            }).find("growth_ratio"),
            std::string::npos);
  const std::string unknown = message_of([&] {
    CGAL::make_semistructured_mesh_3(brep, P::viscous_patches(std::vector<std::string>{"floor", "wing"}));
  });
  EXPECT_NE(unknown.find("'wing' does not exist"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("cylinder"), std::string::npos) << unknown; // the patches there are
  EXPECT_NE(message_of([&] {
              CGAL::make_semistructured_mesh_3(
                brep, P::viscous_patches(std::vector<std::string>{"floor"}, P::number_of_layers(-1)));
            }).find("number_of_layers"),
            std::string::npos);
  // per-patch settings are refused by name too (before the surface is meshed)
  std::map<std::string, SSM::Layer_spec> ceiling, too_many;
  ceiling["ceiling"].number_of_layers = 3;
  too_many["floor"].number_of_layers = 2000;
  EXPECT_NE(message_of([&] {
              CGAL::make_semistructured_mesh_3(
                brep, P::viscous_patches(std::vector<std::string>{"floor"}, P::patch_layer_specs(ceiling)));
            }).find("'ceiling', which is not viscous"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              CGAL::make_semistructured_mesh_3(
                brep, P::viscous_patches(std::vector<std::string>{"floor"}, P::patch_layer_specs(too_many)));
            }).find("number_of_layers of patch 'floor'"),
            std::string::npos);
}

// The pipeline's last check on the patches: every patch of the surface mesh
// is on the boundary of the finished mesh with nearly its area. A mesh
// whose cylinder was lost (its wall faces dropped, the cells left) is
// refused naming the patch; so is one whose floor lost a part.
TEST(MakeSemistructuredMesh3, FinalPatchCheckNamesALostPatch)
{
  const auto result = mesh_with_layers("box_cylinder");
  const auto& mesh = result.mesh;
  const std::vector<double> areas = SSM::internal::Pipeline::boundary_patch_areas(mesh);
  std::vector<std::pair<std::string, double>> expected;
  for(std::size_t p = 0; p < mesh.patch_names().size(); ++p) {
    EXPECT_GT(areas[p], 0) << mesh.patch_names()[p];
    expected.emplace_back(mesh.patch_names()[p], areas[p]);
  }
  EXPECT_NO_THROW(SSM::internal::Pipeline::check_boundary_patches(mesh, expected));

  const auto message = [&](const CGAL::Hybrid_mesh_3<K>& broken) {
    try {
      SSM::internal::Pipeline::check_boundary_patches(broken, expected);
    } catch(const SSM::Meshing_error& e) {
      return std::string(e.what());
    }
    return std::string("no Meshing_error");
  };
  CGAL::Hybrid_mesh_3<K> lost = mesh;
  const SSM::Patch_id cylinder = lost.find_patch("cylinder");
  auto& triangles = lost.boundary_triangles();
  triangles.erase(
    std::remove_if(triangles.begin(), triangles.end(), [&](const auto& t) { return t.patch == cylinder; }),
    triangles.end());
  const std::string lost_message = message(lost);
  EXPECT_NE(lost_message.find("patch 'cylinder' is not on the boundary of the finished mesh"), std::string::npos)
    << lost_message;
  EXPECT_EQ(lost_message.find("'floor'"), std::string::npos) << lost_message;

  // a tenth of the floor's triangles given to the ceiling: both patches named, with their areas
  CGAL::Hybrid_mesh_3<K> moved = mesh;
  const SSM::Patch_id floor = moved.find_patch("floor"), ceiling = moved.find_patch("ceiling");
  std::size_t count = 0, floor_triangles = 0;
  for(const auto& t : moved.boundary_triangles())
    floor_triangles += t.patch == floor;
  for(auto& t : moved.boundary_triangles())
    if(t.patch == floor && 10 * count++ < floor_triangles)
      t.patch = ceiling;
  const std::string moved_message = message(moved);
  EXPECT_NE(moved_message.find("patch 'floor' has the area"), std::string::npos) << moved_message;
  EXPECT_NE(moved_message.find("patch 'ceiling' has the area"), std::string::npos) << moved_message;
}

// ---- the stages composed by hand ---------------------------------------------

namespace {

void expect_same_mesh(const CGAL::Hybrid_mesh_3<K>& a, const CGAL::Hybrid_mesh_3<K>& b)
{
  EXPECT_EQ(a.patch_names(), b.patch_names());
  ASSERT_EQ(a.number_of_vertices(), b.number_of_vertices());
  EXPECT_TRUE(a.points() == b.points()); // exactly: the same constructions in the same order
  EXPECT_TRUE(a.prisms() == b.prisms());
  EXPECT_TRUE(a.pyramids() == b.pyramids());
  EXPECT_TRUE(a.tetrahedra() == b.tetrahedra());
  EXPECT_TRUE(a.boundary_triangles() == b.boundary_triangles());
  EXPECT_TRUE(a.boundary_quadrilaterals() == b.boundary_quadrilaterals());
}

struct Stage_counter : SSM::Semistructured_mesh_default_visitor
{
  std::vector<std::string> stages;
  std::vector<std::pair<std::string, std::string>> phases; // (stage, phase), from on_phase_end
  void on_stage_begin(const char* stage) { stages.push_back(stage); }
  void on_phase_end(const char* phase, double seconds)
  {
    EXPECT_GE(seconds, 0.0) << phase;
    phases.emplace_back(stages.empty() ? std::string() : stages.back(), phase);
  }
  bool has_phase(const std::string& stage, const std::string& prefix) const
  {
    for(const auto& p : phases)
      if(p.first == stage && p.second.compare(0, prefix.size(), prefix) == 0)
        return true;
    return false;
  }
};

} // namespace

// Every stage make_semistructured_mesh_3() runs is a public function: called one
// by one with the same parameters they make the very same mesh (the leaned
// cylinder: removed and collapsed columns, bare walls, re-triangulated patches).
TEST(MakeSemistructuredMesh3, StagesComposedByHandGiveTheSameMesh)
{
  const SSM::Brep<K>& brep = brep_of("gallery:leaned_cylinder");
  const std::vector<std::string> viscous{"floor", "cylinder"};
  const auto whole = CGAL::make_semistructured_mesh_3(brep, P::viscous_patches(viscous).number_of_layers(6));

  const SSM::Sizing_field<K> field = SSM::make_sizing_field(brep, viscous);
  SSM::Classified_surface_mesh<K> surface = SSM::mesh_surface(brep, P::sizing_field(field).viscous_patches(viscous));
  SSM::snap_to_exact_geometry(brep, surface);
  SSM::Layer_stack<K> stack = SSM::inflate_layers(brep, surface, viscous, P::sizing_field(field).number_of_layers(6));
  const SSM::Prism_layer_report layers = SSM::remove_invalid_prisms(stack, brep, surface);
  const SSM::Patch_triangles patches = SSM::retriangulate_patches(brep, surface, viscous, stack, layers);
  const auto front = SSM::interior_front(stack, patches, surface.patch_names());
  CGAL::Hybrid_mesh_3<K> mesh = std::move(stack.mesh);
  SSM::fill_with_tetrahedra(mesh, front, P::sizing_field(field));
  SSM::replace_layer_tops(mesh, stack.top_patch, patches);

  EXPECT_LT(layers.total().faces_with_all_layers, layers.total().wall_faces); // the removal path was taken
  EXPECT_FALSE(patches.triangles.empty());
  EXPECT_TRUE(SSM::check_mesh(mesh).valid());
  expect_same_mesh(mesh, whole.mesh);
}

// The parallel parts (the prism checks' search and certificate, their face
// skewness and cell measures, check_mesh()) give
// the same mesh and the same report with one thread as with all of them.
TEST(MakeSemistructuredMesh3, OneThreadAndAllThreadsGiveTheSameMeshAndReport)
{
#ifdef CGAL_LINKED_WITH_TBB
  const SSM::Brep<K>& brep = brep_of("gallery:leaned_cylinder");
  const auto params = P::viscous_patches(std::vector<std::string>{"floor", "cylinder"}).number_of_layers(6);
  const auto all = CGAL::make_semistructured_mesh_3(brep, params);
  EXPECT_TRUE(SSM::check_mesh(all.mesh).valid());
  // a faulty mesh too, whose defects are all listed
  CGAL::Hybrid_mesh_3<K> broken = all.mesh;
  for(std::size_t i = 0; i < broken.points().size(); i += 7)
    broken.points()[i] = broken.points()[i] + K::Vector_3(0.05, -0.03, 0.04);
  SSM::Check_options list_all;
  list_all.max_defects_listed = 100000;
  const SSM::Mesh_check_report all_broken = SSM::check_mesh(broken, list_all);
  EXPECT_FALSE(all_broken.valid());

  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const auto one = CGAL::make_semistructured_mesh_3(brep, params);
  expect_same_mesh(one.mesh, all.mesh);
  EXPECT_EQ(one.layers.total().prisms_kept, all.layers.total().prisms_kept);
  // the report's figures measured on all cores: the faces' skewness, the cells' shapes, the certified rounds
  EXPECT_EQ(one.layers.max_face_skewness, all.layers.max_face_skewness);
  EXPECT_EQ(one.layers.total().min_split_dihedral_angle, all.layers.total().min_split_dihedral_angle);
  EXPECT_EQ(one.layers.total().max_prism_skew_angle, all.layers.total().max_prism_skew_angle);
  EXPECT_EQ(one.layers.number_of_rounds, all.layers.number_of_rounds);
  EXPECT_EQ(one.layers.number_of_certified_rounds, all.layers.number_of_certified_rounds);
  const SSM::Mesh_check_report one_broken = SSM::check_mesh(broken, list_all);
  ASSERT_EQ(one_broken.defects.size(), all_broken.defects.size());
  for(std::size_t i = 0; i < all_broken.defects.size(); ++i)
    EXPECT_EQ(one_broken.defects[i].message, all_broken.defects[i].message) << i;
  EXPECT_EQ(one_broken.quality.max_skewness, all_broken.quality.max_skewness);
  EXPECT_EQ(one_broken.quality.max_non_orthogonality, all_broken.quality.max_non_orthogonality);
#else
  GTEST_SKIP() << "built without TBB";
#endif
}

TEST(MakeSemistructuredMesh3, TetrahedraAloneComposedByHandGiveTheSameMesh)
{
  const SSM::Brep<K>& brep = brep_of("gallery:box_cylinder");
  const auto whole = CGAL::make_semistructured_mesh_3(brep, P::target_edge_length(edge_length));

  const SSM::Sizing_field<K> field = SSM::make_sizing_field(brep, {}, P::target_edge_length(edge_length));
  const SSM::Classified_surface_mesh<K> surface = SSM::mesh_surface(brep, P::sizing_field(field));
  CGAL::Hybrid_mesh_3<K> mesh;
  const auto front = SSM::surface_front(surface, mesh);
  EXPECT_EQ(front.size(), surface.number_of_faces());
  SSM::fill_with_tetrahedra(mesh, front, P::sizing_field(field));
  expect_same_mesh(mesh, whole.mesh);
  EXPECT_THROW(SSM::surface_front(surface, mesh), SSM::Input_error); // into a mesh that is not empty
}

// The interior front of a stack whose patch triangles are left out is open: refused, the edge named.
TEST(MakeSemistructuredMesh3, AnOpenInteriorFrontIsRefusedWithItsPlace)
{
  const SSM::Brep<K>& brep = brep_of("gallery:box_cylinder");
  const std::vector<std::string> viscous{"floor", "cylinder"};
  const SSM::Classified_surface_mesh<K> surface = SSM::mesh_surface(brep, P::target_edge_length(edge_length));
  SSM::Layer_stack<K> stack = SSM::inflate_layers(brep, surface, viscous, P::number_of_layers(2));
  SSM::Patch_triangles patches = SSM::retriangulate_patches(brep, surface, viscous, stack);
  ASSERT_NO_THROW(SSM::interior_front(stack, patches, surface.patch_names()));
  patches.triangles.pop_back();
  patches.patches.pop_back();
  try {
    SSM::interior_front(stack, patches, surface.patch_names());
    ADD_FAILURE() << "an open front was accepted";
  } catch(const SSM::Meshing_error& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("edge"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SSM::retriangulate_patches(brep, surface, {"no_such_patch"}, stack), SSM::Input_error);
}

// Named parameters chain as CGAL's do (CGAL's visitor among them), and mean what the nested form means.
TEST(MakeSemistructuredMesh3, ChainedParametersAreTheNestedOnes)
{
  const SSM::Brep<K>& brep = brep_of("gallery:box_cylinder");
  const std::vector<std::string> viscous{"floor", "cylinder"};
  const auto nested = CGAL::make_semistructured_mesh_3(
    brep, P::viscous_patches(viscous, P::number_of_layers(3, P::first_layer_height(0.004, P::growth_ratio(1.3,
                                        P::target_edge_length(edge_length))))));
  Stage_counter counter;
  const auto chained = CGAL::make_semistructured_mesh_3(brep, P::viscous_patches(viscous)
                                                                .number_of_layers(3)
                                                                .visitor(std::ref(counter))
                                                                .first_layer_height(0.004)
                                                                .growth_ratio(1.3)
                                                                .target_edge_length(edge_length));
  expect_same_mesh(chained.mesh, nested.mesh);
  EXPECT_EQ(chained.number_of_layers, 3);
  const std::vector<std::string> expected{"surface", "layers", "prism checks", "patches", "front", "fill", "check"};
  EXPECT_EQ(counter.stages, expected);
  // the phases of the long stages reach the visitor, each under its stage (the progress lines of ssmesh)
  for(const char* phase : {"Mesh_3 refinement", "crossing test", "angle improvement", "surface checks"})
    EXPECT_TRUE(counter.has_phase("surface", phase)) << phase;
  EXPECT_TRUE(counter.has_phase("prism checks", "round 1: "));
  EXPECT_TRUE(counter.has_phase("fill", "advancing front"));
  for(const char* phase : {"cells", "face conformity", "boundary", "overlaps", "vertices", "volume", "quality"})
    EXPECT_TRUE(counter.has_phase("check", phase)) << phase;
  EXPECT_FALSE(counter.has_phase("check", "cell pairs")); // only on a faulty mesh or when asked for
}

// A flat plate on the symmetry plane ahead of it, only the plate inflated, 14
// layers from 5e-4 at 1.15 (the flat junction issue's case): with the apron
// past the leading edge every plate face keeps all its layers at the full
// thickness, the apron's cells stand on the symmetry plane, every boundary
// face lies on its patch and the mesh is valid. With flat_junction_angle 0
// the junction slides and the leading edge loses layers (the apron is what
// keeps them).
TEST(MakeSemistructuredMesh3, FlatJunctionKeepsEveryLayerOverAnApron)
{
  const std::string spec = "flat_plate?upstream=0.2";
  const auto mesh_plate = [&](double angle) {
    return CGAL::make_semistructured_mesh_3(brep_of(spec), P::viscous_patches(std::vector<std::string>{"plate"})
                                                             .number_of_layers(14)
                                                             .first_layer_height(5e-4)
                                                             .growth_ratio(1.15)
                                                             .flat_junction_angle(angle));
  };
  const auto result = mesh_plate(30);
  EXPECT_TRUE(result.check.valid());
  EXPECT_TRUE(SSM::check_mesh(result.mesh).valid());
  expect_faces_on_their_patches(brep_of(spec), result.mesh);
  ASSERT_EQ(result.layers.patches.size(), 1u);
  const SSM::Patch_layer_report& plate = result.layers.patches.front();
  EXPECT_EQ(plate.name, "plate");
  EXPECT_EQ(plate.faces_with_all_layers, plate.wall_faces);
  EXPECT_EQ(result.number_of_wall_faces, plate.wall_faces);
  EXPECT_DOUBLE_EQ(result.coverage(), 1.0);
  EXPECT_EQ(plate.total_removed(), 0u);
  EXPECT_GE(plate.thickness_of_requested.min, 0.95);
  ASSERT_EQ(result.layers.aprons.size(), 1u);
  EXPECT_EQ(result.layers.aprons.front().name, "symmetry");
  EXPECT_EQ(result.layers.aprons.front().wall_faces, result.number_of_apron_faces);
  EXPECT_GT(result.number_of_apron_faces, 0u);
  // the apron's cells: boundary-layer cells with a face on the symmetry plane
  const SSM::Patch_id symmetry = result.mesh.find_patch("symmetry");
  std::size_t symmetry_prisms = 0;
  std::set<std::array<SSM::Vertex_index, 3>> symmetry_faces;
  for(const auto& t : result.mesh.boundary_triangles())
    if(t.patch == symmetry) {
      std::array<SSM::Vertex_index, 3> key = t.vertices;
      std::sort(key.begin(), key.end());
      symmetry_faces.insert(key);
    }
  for(const auto& prism : result.mesh.prisms()) {
    std::array<SSM::Vertex_index, 3> bottom{{prism.vertices[0], prism.vertices[1], prism.vertices[2]}};
    std::sort(bottom.begin(), bottom.end());
    symmetry_prisms += prism.layer == 1 && symmetry_faces.count(bottom) > 0;
  }
  EXPECT_GT(symmetry_prisms, result.number_of_apron_faces / 2);

  const auto sliding = mesh_plate(0);
  EXPECT_TRUE(sliding.check.valid());
  EXPECT_TRUE(sliding.layers.aprons.empty());
  EXPECT_EQ(sliding.number_of_apron_faces, 0u);
  EXPECT_LT(sliding.layers.patches.front().faces_with_all_layers, sliding.layers.patches.front().wall_faces);

  // with the inlet viscous too, an apron over the symmetry plane would meet the inlet's junction and end
  // inside the plane (its outer prisms flat): there is none, the leading edge slides as without aprons
  const auto with_inlet = CGAL::make_semistructured_mesh_3(
    brep_of(spec), P::viscous_patches(std::vector<std::string>{"plate", "inlet"})
                     .number_of_layers(14)
                     .first_layer_height(5e-4)
                     .growth_ratio(1.15));
  EXPECT_TRUE(with_inlet.check.valid());
  EXPECT_TRUE(with_inlet.layers.aprons.empty());
  expect_faces_on_their_patches(brep_of(spec), with_inlet.mesh);
}
