// CAD input through OpenCASCADE: gallery cases written as STEP, IGES and BREP
// and read back with their patches, areas and B-rep; faces grouped into
// patches by id; the surface mesh's nodes moved onto the exact CAD surfaces;
// bad files refused by name. Built without OpenCASCADE, only the message
// that says so is tested.
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/IO/read_CAD.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/mesh_surface.h>
#include <CGAL/Semistructured_mesh_3/snap_to_exact_geometry.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

std::string output_file(const std::string& name) { return std::string(SSM3_TEST_OUTPUT_DIR) + "/cad_" + name; }

/// The message of the Input_error `f` throws ("" if it throws none).
template <class F> std::string input_error_of(F&& f)
{
  try {
    f();
  } catch(const SSM::Input_error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace

TEST(Cad, TheBuildSaysWhetherItReadsCad)
{
  EXPECT_EQ(SSM::IO::cad_support(), bool(SSM3_TEST_HAS_OPENCASCADE));
  EXPECT_TRUE(SSM::IO::is_cad_file("wing.STEP"));
  EXPECT_TRUE(SSM::IO::is_cad_file("wing.igs"));
  EXPECT_TRUE(SSM::IO::is_cad_file("wing.brep"));
  EXPECT_FALSE(SSM::IO::is_cad_file("wing.stl"));
  const std::string unknown = input_error_of([] { SSM::IO::tessellate_cad_file("wing.dwg"); });
  EXPECT_TRUE(contains(unknown, "unknown CAD format '.dwg'")) << unknown;
  if(!SSM::IO::cad_support()) {
    const std::string message = input_error_of([] { SSM::IO::read_cad<K>(output_file("any.step")); });
    EXPECT_TRUE(contains(message, "made without it")) << message;
  }
}

#if SSM3_TEST_HAS_OPENCASCADE

namespace {

/// Area of each patch, by name.
std::map<std::string, double> patch_areas(const SSM::Tagged_surface_mesh<K>& surface)
{
  std::map<std::string, double> areas;
  for(auto f : surface.mesh().faces())
    areas[surface.patch_names()[std::size_t(surface.patch(f))]] +=
      CGAL::Polygon_mesh_processing::face_area(f, surface.mesh());
  return areas;
}

/// Distance from `p` to the axis of the gallery cylinder `g` (through its floor centre, leaned by its angle).
double distance_to_axis(const SSM::internal::gallery::Box_with_cylinder& g, const K::Point_3& p)
{
  const double a = g.angle_degrees * CGAL_PI / 180;
  const K::Vector_3 axis(g.angle_degrees == 90 ? 0 : std::cos(a), 0, g.angle_degrees == 90 ? 1 : std::sin(a));
  const K::Vector_3 d = p - K::Point_3(g.floor_center_x, g.center_y, g.z_min);
  return std::sqrt(CGAL::to_double((d - (d * axis) * axis).squared_length()));
}

std::string text_of(const std::string& file)
{
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST(Cad, GalleryStepReadsBackWithTheCasePatchesAreasAndBrep)
{
  const std::string file = output_file("box_cylinder.step");
  SSM::write_gallery_cad("box_cylinder", file);
  SSM::IO::CAD_summary summary;
  const SSM::Tagged_surface_mesh<K> surface = SSM::IO::read_cad<K>(file, {}, {}, nullptr, &summary);
  EXPECT_EQ(summary.format, "STEP");
  EXPECT_EQ(summary.number_of_solids, 1u);
  EXPECT_EQ(summary.number_of_faces, 7u);
  EXPECT_EQ(summary.number_of_named_faces, 7u);
  EXPECT_EQ(summary.number_of_triangles, surface.number_of_faces());
  EXPECT_TRUE(CGAL::is_closed(surface.mesh()));
  EXPECT_NE(surface.exact_geometry(), nullptr);
  const SSM::Gallery_case c = SSM::gallery_case_of_spec("box_cylinder");
  EXPECT_EQ(std::set<std::string>(surface.patch_names().begin(), surface.patch_names().end()),
            std::set<std::string>(c.patch_names.begin(), c.patch_names.end()));

  // each patch has the area of its exact face, to the tessellation's chord
  const auto g = *SSM::internal::gallery::box_with_cylinder_of_spec("box_cylinder");
  const double r = g.radius, L = g.length, W = g.width, H = g.height;
  const std::map<std::string, double> exact = {{"floor", L * W - CGAL_PI * r * r},
                                               {"ceiling", L * W - CGAL_PI * r * r},
                                               {"inlet", W * H},
                                               {"outlet", W * H},
                                               {"side_left", L * H},
                                               {"side_right", L * H},
                                               {"cylinder", 2 * CGAL_PI * r * H}};
  for(const auto& [patch, area] : patch_areas(surface))
    EXPECT_NEAR(area, exact.at(patch), 2e-3 * exact.at(patch)) << patch;

  // the CAD edges are the B-rep edges: the same B-rep as the triangulated case's
  const SSM::Brep<K> from_cad(surface);
  const SSM::Brep<K> from_gallery(SSM::make_gallery_surface<K>("box_cylinder"));
  EXPECT_EQ(from_cad.number_of_surfaces(), from_gallery.number_of_surfaces());
  EXPECT_EQ(from_cad.number_of_edges(), from_gallery.number_of_edges());
  EXPECT_EQ(from_cad.number_of_vertices(), from_gallery.number_of_vertices());
  EXPECT_NE(from_cad.exact_geometry(), nullptr);

  // a case with no CAD form is refused by name
  const std::string none = input_error_of([] { SSM::write_gallery_cad("flat_plate", output_file("plate.step")); });
  EXPECT_TRUE(contains(none, "has no CAD form") && contains(none, "box_cylinder")) << none;
}

TEST(Cad, IgesAndBrepHoldTheSameSolid)
{
  const std::string step = output_file("solid.step"), iges = output_file("solid.iges"), brep = output_file("solid.brep");
  for(const std::string& f : {step, iges, brep})
    SSM::write_gallery_cad("cylinder_slab", f);
  const auto from_step = patch_areas(SSM::IO::read_cad<K>(step));
  SSM::IO::CAD_summary iges_summary, brep_summary;
  const SSM::Tagged_surface_mesh<K> from_iges = SSM::IO::read_cad<K>(iges, {}, {}, nullptr, &iges_summary);
  const SSM::Tagged_surface_mesh<K> from_brep = SSM::IO::read_cad<K>(brep, {}, {}, nullptr, &brep_summary);
  // IGES holds faces without shared edges: sewn, closed, the names kept
  EXPECT_TRUE(CGAL::is_closed(from_iges.mesh()));
  EXPECT_EQ(iges_summary.number_of_faces, brep_summary.number_of_faces);
  EXPECT_EQ(iges_summary.number_of_named_faces, iges_summary.number_of_faces);
  EXPECT_EQ(patch_areas(from_iges).size(), from_step.size());
  for(const auto& [patch, area] : patch_areas(from_iges))
    EXPECT_NEAR(area, from_step.at(patch), 1e-3 * area) << patch;
  // BREP has no names: a patch per face, face_1, face_2, ...
  EXPECT_TRUE(CGAL::is_closed(from_brep.mesh()));
  EXPECT_EQ(brep_summary.number_of_named_faces, 0u);
  ASSERT_EQ(from_brep.number_of_patches(), brep_summary.number_of_faces);
  for(std::size_t i = 0; i < from_brep.number_of_patches(); ++i)
    EXPECT_TRUE(std::regex_match(from_brep.patch_names()[i], std::regex("face_[0-9]+"))) << from_brep.patch_names()[i];
}

TEST(Cad, PatchMapGroupsFacesById)
{
  const std::string step = output_file("grouped.step"), brep = output_file("grouped.brep");
  SSM::write_gallery_cad("box_cylinder", step);
  SSM::write_gallery_cad("box_cylinder", brep);
  // the ids of the box's faces (all but the cylinder), from the named file: the same order in both
  const SSM::IO::CAD_tessellation named = SSM::IO::tessellate_cad_file(step);
  SSM::IO::CAD_options options;
  int cylinder = 0;
  for(std::size_t i = 0; i < named.face_names.size(); ++i)
    if(named.face_names[i] == "cylinder")
      cylinder = int(i + 1);
    else
      options.patches["box"].push_back(int(i + 1));
  ASSERT_GT(cylinder, 0);
  const SSM::Tagged_surface_mesh<K> grouped = SSM::IO::read_cad<K>(brep, options);
  ASSERT_EQ(grouped.number_of_patches(), 2u);
  EXPECT_GE(grouped.find_patch("box"), 0);
  EXPECT_GE(grouped.find_patch("face_" + std::to_string(cylinder)), 0);
  // the map renames faces the file names too
  options.patches["walls"] = {cylinder};
  const SSM::Tagged_surface_mesh<K> renamed = SSM::IO::read_cad<K>(step, options);
  EXPECT_GE(renamed.find_patch("walls"), 0);
  EXPECT_LT(renamed.find_patch("cylinder"), 0);
  // ids the file does not have, and a face in two patches, are refused by name
  SSM::IO::CAD_options bad;
  bad.patches["wall"] = {8};
  std::string message = input_error_of([&] { SSM::IO::read_cad<K>(brep, bad); });
  EXPECT_TRUE(contains(message, "face 8") && contains(message, "7 faces")) << message;
  bad.patches["wall"] = {0};
  message = input_error_of([&] { SSM::IO::read_cad<K>(brep, bad); });
  EXPECT_TRUE(contains(message, "face 0")) << message;
  bad.patches["wall"] = {1, 2};
  bad.patches["floor"] = {2};
  message = input_error_of([&] { SSM::IO::read_cad<K>(brep, bad); });
  EXPECT_TRUE(contains(message, "face 2 is in two patches")) << message;
}

TEST(Cad, SurfaceNodesAreMovedOntoTheExactCylinder)
{
  // upright, and leaned with its patches merged by kind (a geometry the writer was not first made for)
  for(const std::string spec : {"box_cylinder", "leaned_cylinder?merged=1&angle=60"}) {
    SCOPED_TRACE(spec);
    const std::string file = output_file("nodes.step");
    SSM::write_gallery_cad(spec, file);
    const auto g = *SSM::internal::gallery::box_with_cylinder_of_spec(spec);
    const SSM::Brep<K> brep(SSM::IO::read_cad<K>(file));
    SSM::Classified_surface_mesh<K> surface = SSM::mesh_surface(
      brep, SSM::parameters::target_edge_length(0.08, SSM::parameters::surface_mesher(SSM::Isotropic_remeshing_tag())));
    const auto on = [&](const std::string& name) {
      return SSM::Patch_id(std::find(surface.patch_names().begin(), surface.patch_names().end(), name) -
                           surface.patch_names().begin());
    };
    const SSM::Patch_id cylinder = on(g.cylinder), floor = on(g.floor);
    ASSERT_LT(std::size_t(cylinder), surface.patch_names().size());
    ASSERT_LT(std::size_t(floor), surface.patch_names().size());
    // the worst distance of a node of the cylinder from it, and of the floor from its plane
    const auto worst = [&](SSM::Patch_id patch) {
      double w = 0;
      for(auto f : surface.mesh().faces())
        if(surface.patch(f) == patch)
          for(auto v : CGAL::vertices_around_face(surface.mesh().halfedge(f), surface.mesh())) {
            const K::Point_3& p = surface.mesh().point(v);
            w = std::max(w, patch == cylinder ? std::abs(distance_to_axis(g, p) - g.radius) : std::abs(p.z() - g.z_min));
          }
      return w;
    };
    const double before = worst(cylinder);
    EXPECT_GT(before, 1e-7) << "the nodes of the tessellation are off the cylinder";
    const SSM::Exact_geometry_report report = SSM::snap_to_exact_geometry(brep, surface);
    EXPECT_TRUE(report.applied);
    EXPECT_GT(report.nodes_on_surfaces, 0u);
    EXPECT_GT(report.nodes_on_curves, 0u);
    EXPECT_EQ(report.nodes_kept, 0u);
    EXPECT_GE(report.max_distance_before, 0.999 * before);
    EXPECT_LE(report.max_distance_after, 1e-12);
    EXPECT_LE(worst(cylinder), 1e-12) << "was " << before;
    EXPECT_LE(worst(floor), 1e-12);
    EXPECT_TRUE(CGAL::is_closed(surface.mesh()));
    EXPECT_FALSE(CGAL::Polygon_mesh_processing::does_self_intersect(surface.mesh()));
  }
  // a tessellated input has no exact geometry: nothing moves
  const SSM::Brep<K> tessellated(SSM::make_gallery_surface<K>("box_cylinder"));
  SSM::Classified_surface_mesh<K> surface = SSM::mesh_surface(
    tessellated, SSM::parameters::target_edge_length(0.1, SSM::parameters::surface_mesher(SSM::Isotropic_remeshing_tag())));
  EXPECT_FALSE(SSM::snap_to_exact_geometry(tessellated, surface).applied);
}

TEST(Cad, BadFilesAreRefusedByName)
{
  EXPECT_TRUE(contains(input_error_of([] { SSM::IO::read_cad<K>(output_file("missing.step")); }), "cannot open"));
  const std::string garbage = output_file("garbage.step");
  std::ofstream(garbage) << "this is not a STEP file\n";
  std::string message = input_error_of([&] { SSM::IO::read_cad<K>(garbage); });
  EXPECT_TRUE(contains(message, "not a readable STEP file")) << message;
  SSM::IO::CAD_options coarse;
  coarse.chord_tolerance = 0;
  message = input_error_of([&] { SSM::IO::read_cad<K>(garbage, coarse); });
  EXPECT_TRUE(contains(message, "chord tolerance")) << message;
  SSM::IO::CAD_options unit;
  unit.length_unit = "furlong";
  const std::string good = output_file("good.step");
  SSM::write_gallery_cad("box_cylinder", good);
  message = input_error_of([&] { SSM::IO::read_cad<K>(good, unit); });
  EXPECT_TRUE(contains(message, "unknown length unit 'furlong'")) << message;

  // a shell with a face left out: open, refused with the triangle, its CAD face, its patch and a point
  const std::string text = text_of(good);
  const std::smatch shell = [&] {
    std::smatch m;
    static const std::regex closed_shell("CLOSED_SHELL\\('[^']*',\\((#[0-9]+),");
    std::regex_search(text, m, closed_shell);
    return m;
  }();
  ASSERT_FALSE(shell.empty());
  std::string open_text = text;
  open_text.replace(std::size_t(shell.position(1)), std::size_t(shell.length(1)) + 1, "");
  const std::string open = output_file("open.step");
  std::ofstream(open) << open_text;
  message = input_error_of([&] { SSM::IO::read_cad<K>(open); });
  EXPECT_TRUE(contains(message, "open") && contains(message, "(CAD face ") && contains(message, "patch '"))
    << message;

  // the solid twice in one file (a body exported twice): coincident faces, refused by name
  const std::size_t data = text.find("DATA;") + 5, end = text.find("ENDSEC;", data);
  std::string copy = text.substr(data, end - data);
  const std::regex reference("#([0-9]+)");
  int largest = 0;
  for(std::sregex_iterator it(copy.begin(), copy.end(), reference), stop; it != stop; ++it)
    largest = std::max(largest, std::stoi((*it)[1].str()));
  std::string shifted;
  std::size_t last = 0;
  for(std::sregex_iterator it(copy.begin(), copy.end(), reference), stop; it != stop; ++it) {
    shifted += copy.substr(last, std::size_t(it->position(0)) - last) + "#" +
               std::to_string(std::stoi((*it)[1].str()) + largest);
    last = std::size_t(it->position(0) + it->length(0));
  }
  shifted += copy.substr(last);
  const std::string twice = output_file("twice.step");
  std::ofstream(twice) << text.substr(0, end) << shifted << text.substr(end);
  message = input_error_of([&] { SSM::IO::read_cad<K>(twice); });
  EXPECT_TRUE(contains(message, "non-manifold") || contains(message, "duplicate") || contains(message, "intersect"))
    << message;
  EXPECT_TRUE(contains(message, "(CAD face ") && contains(message, "patch '")) << message;
}

#endif // SSM3_TEST_HAS_OPENCASCADE
