// The command-line program as users and scripts call it: exit codes, messages,
// files written, and `ssmesh check` judging our files and another mesher's.
#include <CGAL/Semistructured_mesh_3/IO/read_gmsh.h>
#include <CGAL/Semistructured_mesh_3/IO/write_gmsh.h>
#include <CGAL/Semistructured_mesh_3/gallery.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;

namespace {

struct Cli_run
{
  int exit_code = -1;
  std::string output; // stdout and stderr
};

Cli_run ssmesh(const std::string& arguments)
{
  Cli_run run;
  FILE* pipe = popen((std::string(SSM3_SSMESH) + " " + arguments + " 2>&1").c_str(), "r");
  if(!pipe)
    return run;
  char buffer[4096];
  while(std::fgets(buffer, sizeof buffer, pipe))
    run.output += buffer;
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string output_file(const std::string& name) { return std::string(SSM3_TEST_OUTPUT_DIR) + "/cli_" + name; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// The numbers of the DataArray named `name` in a VTU file's text (empty if there is none).
std::vector<double> vtu_array(const std::string& text, const std::string& name)
{
  std::vector<double> values;
  const std::size_t at = text.find("Name=\"" + name + "\"");
  if(at == std::string::npos)
    return values;
  const std::size_t begin = text.find('>', at) + 1, end = text.find("</DataArray>", begin);
  std::istringstream numbers(text.substr(begin, end - begin));
  for(double v; numbers >> v;)
    values.push_back(v);
  return values;
}

/// The whitespace-separated words of the line of `text` that starts with `start`.
std::vector<std::string> line_words(const std::string& text, const std::string& start)
{
  std::vector<std::string> words;
  const std::size_t at = text.find("\n" + start);
  if(at == std::string::npos)
    return words;
  std::istringstream line(text.substr(at + 1, text.find('\n', at + 1) - at - 1));
  for(std::string w; line >> w;)
    words.push_back(w);
  return words;
}

} // namespace

TEST(SsmeshCli, HelpAndUsageErrors)
{
  const Cli_run help = ssmesh("help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(contains(help.output, "check MESH")) << help.output;
  EXPECT_TRUE(contains(help.output, "demo")) << help.output;
  const Cli_run none = ssmesh("");
  EXPECT_EQ(none.exit_code, 2);
  const Cli_run unknown = ssmesh("frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(contains(unknown.output, "unknown command 'frobnicate'")) << unknown.output;
}

// Every command reads its arguments with the one reader: an unknown option, an
// option without its value and a second input are refused alike, named, with
// exit code 2, before any work.
TEST(SsmeshCli, EveryCommandNamesABadArgument)
{
  const auto expect_refused = [](const std::string& command, const std::string& message) {
    const Cli_run run = ssmesh(command);
    EXPECT_EQ(run.exit_code, 2) << command << "\n" << run.output;
    EXPECT_TRUE(contains(run.output, message)) << command << "\n" << run.output;
  };
  expect_refused("mesh gallery:box_cylinder -o x.vtu --frobnicate", "unknown option '--frobnicate' (mesh takes");
  expect_refused("mesh gallery:box_cylinder -o x.vtu --layers", "option --layers needs a value");
  expect_refused("mesh a.stl b.stl -o x.vtu", "more than one input given: 'a.stl' and 'b.stl'");
  expect_refused("surface gallery:box_cylinder -o x.vtp --size", "option --size needs a value");
  expect_refused("surface gallery:box_cylinder -o x.vtp --frobnicate", "unknown option '--frobnicate' (surface takes");
  expect_refused("check a.msh b.msh", "more than one mesh file given: 'a.msh' and 'b.msh'");
  expect_refused("check a.msh --fast", "unknown option '--fast' (check takes");
  expect_refused("gallery box_cylinder leaned_cylinder", "more than one case given: 'box_cylinder' and 'leaned_cylinder'");
  expect_refused("gallery box_cylinder -o", "option -o needs a value");
  expect_refused("demo extra", "unexpected argument 'extra' (demo takes");
  expect_refused("demo --layers", "option --layers needs a value");
  expect_refused("demo --growth fast", "option --growth: 'fast' is not a number");
}

TEST(SsmeshCli, DemoWritesEveryFormatAndTheCheckAcceptsIt)
{
  std::vector<std::string> extensions{".vtu", ".msh", ".su2", ".mesh"};
#ifdef CGAL_SSM3_USE_CGNS
  extensions.push_back(".cgns");
#endif
  for(const std::string& extension : extensions) {
    const std::string file = output_file("demo" + extension);
    std::remove(file.c_str());
    const Cli_run demo = ssmesh("demo --layers 6 --first-height 0.002 --growth 1.3 -o " + file);
    EXPECT_EQ(demo.exit_code, 0) << demo.output;
    EXPECT_TRUE(contains(demo.output, "VALID")) << demo.output;
    EXPECT_TRUE(std::ifstream(file).good()) << file;
  }
  // The .msh file reads back with the announced layers.
  const CGAL::Hybrid_mesh_3<> mesh = SSM::IO::read_gmsh(output_file("demo.msh"));
  EXPECT_EQ(mesh.prisms().size(), std::size_t(8 * 4 * 2 * 6));
  const Cli_run check = ssmesh("check " + output_file("demo.msh"));
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_TRUE(contains(check.output, "VALID")) << check.output;
  // the redundant test of every pair of vertex-disjoint cells agrees
  const Cli_run all_pairs = ssmesh("check " + output_file("demo.msh") + " --all-cell-pairs");
  EXPECT_EQ(all_pairs.exit_code, 0) << all_pairs.output;
  EXPECT_TRUE(contains(all_pairs.output, "VALID")) << all_pairs.output;
}

TEST(SsmeshCli, DemoRefusesNonsenseOptions)
{
  const Cli_run growth = ssmesh("demo --growth 9 -o " + output_file("never.vtu"));
  EXPECT_EQ(growth.exit_code, 2);
  EXPECT_TRUE(contains(growth.output, "growth")) << growth.output;
  const Cli_run layers = ssmesh("demo --layers abc");
  EXPECT_EQ(layers.exit_code, 2);
  EXPECT_TRUE(contains(layers.output, "'abc' is not a number")) << layers.output;
  const Cli_run format = ssmesh("demo -o " + output_file("mesh.xyz"));
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_TRUE(contains(format.output, ".xyz")) << format.output;
  const Cli_run option = ssmesh("demo --colour red");
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_TRUE(contains(option.output, "--colour")) << option.output;
}

TEST(SsmeshCli, CheckRejectsAnInvalidMeshWithExitCodeOne)
{
  CGAL::Hybrid_mesh_3<> mesh = SSM::make_layered_box_mesh();
  // Turn one tetrahedron inside out.
  std::swap(mesh.tetrahedra()[7].vertices[0], mesh.tetrahedra()[7].vertices[1]);
  const std::string file = output_file("inverted.msh");
  SSM::IO::write_gmsh(file, mesh, SSM::IO::Gmsh_version::v2_2);
  const Cli_run check = ssmesh("check " + file);
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_TRUE(contains(check.output, "INVALID")) << check.output;
  EXPECT_TRUE(contains(check.output, "inverted")) << check.output;
}

TEST(SsmeshCli, CheckNamesBadInputWithExitCodeTwo)
{
  const Cli_run missing = ssmesh("check " + output_file("does_not_exist.msh"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(contains(missing.output, "does_not_exist.msh")) << missing.output;
  const std::string garbage = output_file("garbage.msh");
  std::ofstream(garbage) << "$MeshFormat\nthis is not a mesh\n";
  const Cli_run bad = ssmesh("check " + garbage);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(contains(bad.output, "garbage.msh")) << bad.output;
  const Cli_run none = ssmesh("check");
  EXPECT_EQ(none.exit_code, 2);
}

// Another mesher's output: gmsh meshes a box with named walls; our check judges it.
TEST(SsmeshCli, CheckJudgesAGmshMesh)
{
  if(std::string(SSM3_GMSH).empty())
    GTEST_SKIP() << "gmsh is not installed: scripts/install_dependencies.sh installs it";
  const std::string geo = output_file("gmsh_box.geo"), msh = output_file("gmsh_box.msh");
  std::ofstream(geo) << "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 0.5, 0.25};\n"
                        "Physical Surface(\"walls\") = {1, 2, 3, 4, 5, 6};\nPhysical Volume(\"fluid\") = {1};\n"
                        "Mesh.CharacteristicLengthMax = 0.1;\n";
  std::remove(msh.c_str());
  ASSERT_EQ(std::system((std::string(SSM3_GMSH) + " -3 -v 0 " + geo + " -o " + msh + " > /dev/null 2>&1").c_str()), 0);
  const Cli_run check = ssmesh("check " + msh);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_TRUE(contains(check.output, "VALID")) << check.output;
}

TEST(SsmeshCli, MeshRunsTheWholePipelineOnAGalleryCase)
{
  const std::string config = output_file("mesh_config.json");
  std::ofstream(config) << "{\"layers\": 3, \"first_height\": 0.004, \"growth\": 1.3, \"size\": 0.12,\n"
                           " \"patches\": {\"cylinder\": {\"first_height\": 0.003, \"layers\": 5}}}\n";
  const std::string file = output_file("box_cylinder.msh");
  std::remove(file.c_str());
  const Cli_run mesh = ssmesh("mesh gallery:box_cylinder --config " + config + " -o " + file);
  ASSERT_EQ(mesh.exit_code, 0) << mesh.output;
  EXPECT_TRUE(contains(mesh.output, "summary")) << mesh.output;
  EXPECT_TRUE(contains(mesh.output, "valid (exact)")) << mesh.output;
  // the cylinder's own number of layers, the largest, and the floor's in the summary and the layer table
  EXPECT_TRUE(contains(mesh.output, "5 on floor, cylinder (floor 3)")) << mesh.output;
  // what the layers achieved, per patch: the removal by reason, with a row for each viscous patch
  EXPECT_TRUE(contains(mesh.output, "Prisms removed, by reason")) << mesh.output;
  EXPECT_TRUE(contains(mesh.output, "\n  cylinder ")) << mesh.output;
  EXPECT_TRUE(contains(mesh.output, "\n  floor ")) << mesh.output;
  // the wall faces of each viscous patch, and how many no layer cell stands on
  const std::size_t walls = mesh.output.find("\n  wall faces ");
  ASSERT_NE(walls, std::string::npos) << mesh.output;
  const std::string walls_row = mesh.output.substr(walls, mesh.output.find('\n', walls + 1) - walls);
  EXPECT_TRUE(contains(walls_row, " floor ") && contains(walls_row, ", cylinder ") && contains(walls_row, " bare)"))
    << walls_row;
  const CGAL::Hybrid_mesh_3<> read = SSM::IO::read_gmsh(file);
  EXPECT_GT(read.prisms().size(), 0u);
  EXPECT_GT(read.tetrahedra().size(), 0u);
  const Cli_run check = ssmesh("check " + file);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  // --layers 0: tetrahedra alone
  const Cli_run tets = ssmesh("mesh gallery:box_cylinder --layers 0 --size 0.15 -o " + output_file("tets.msh"));
  ASSERT_EQ(tets.exit_code, 0) << tets.output;
  EXPECT_TRUE(SSM::IO::read_gmsh(output_file("tets.msh")).prisms().empty());
  EXPECT_FALSE(contains(tets.output, "Prisms removed")) << "a mesh with no layers has no layer report";
}

TEST(SsmeshCli, StopAfterLayersWritesWhatEachWallFaceKept)
{
  // the vane's sharp trailing edge costs layers: faces with all, some and none of their prisms
  const std::string file = output_file("vane_layers.vtu");
  std::remove(file.c_str());
  const Cli_run run = ssmesh("mesh gallery:turbine_vane --stop-after layers -o " + file);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::vector<double> kept = vtu_array(text, "wall_prisms_kept"), coverage = vtu_array(text, "wall_coverage"),
                            loss = vtu_array(text, "first_loss"), patch = vtu_array(text, "patch"),
                            dimension = vtu_array(text, "dimension");
  ASSERT_FALSE(kept.empty()) << "no cell data wall_prisms_kept in " << file;
  ASSERT_EQ(kept.size(), dimension.size());
  ASSERT_EQ(coverage.size(), dimension.size());
  ASSERT_EQ(loss.size(), dimension.size());
  ASSERT_EQ(patch.size(), dimension.size());
  // the patch ids of the viscous patches, from the FieldData
  std::map<int, std::string> viscous;
  for(const std::string name : {"vane", "hub", "shroud"}) {
    const std::vector<double> id = vtu_array(text, name);
    ASSERT_EQ(id.size(), 1u) << name;
    viscous[int(id[0])] = name;
  }
  std::size_t walls = 0, full = 0;
  std::map<std::string, double> fewest;
  for(std::size_t i = 0; i < dimension.size(); ++i) {
    if(dimension[i] != 2)
      continue;
    const auto it = viscous.find(int(patch[i]));
    if(it == viscous.end()) {
      // a face of a patch the layers slide on, or a top face: no wall data
      EXPECT_EQ(coverage[i], -1) << "face " << i << " on patch " << patch[i];
      continue;
    }
    ++walls;
    EXPECT_GE(coverage[i], 0) << "wall face " << i;
    EXPECT_LE(coverage[i], 1) << "wall face " << i;
    EXPECT_EQ(loss[i] == -1, coverage[i] == 1) << "wall face " << i << ": a reason exactly where a prism was lost";
    EXPECT_GE(loss[i], -1);
    EXPECT_LE(loss[i], 6);
    full += coverage[i] == 1;
    fewest[it->second] = fewest.count(it->second) ? std::min(fewest[it->second], kept[i]) : kept[i];
  }
  // the file has every wall face, the bare ones too, and the report's coverage
  const std::vector<std::string> all = line_words(run.output, "  all ");
  ASSERT_GE(all.size(), 8u) << run.output;
  EXPECT_EQ(std::to_string(walls), all[2]) << run.output;
  EXPECT_NEAR(100.0 * double(full) / double(walls), std::stod(all[7]), 0.051) << run.output;
  EXPECT_LT(full, walls) << "turbine_vane is expected to lose layers at its trailing edge";
  // the worst place of each patch keeps the fewest prisms of its wall faces
  ASSERT_TRUE(contains(run.output, "Worst place")) << run.output;
  const std::string worst = run.output.substr(run.output.find("Worst place"));
  for(const auto& entry : fewest) {
    const std::vector<std::string> row = line_words(worst, "  " + entry.first + " ");
    ASSERT_GE(row.size(), 4u) << worst;
    EXPECT_EQ(row[1], std::to_string(int(entry.second))) << worst;
  }
  // the whole job: the summary names the worst place and the coverage of each patch
  const Cli_run mesh = ssmesh("mesh gallery:turbine_vane -o " + output_file("vane.vtu"));
  ASSERT_EQ(mesh.exit_code, 0) << mesh.output;
  const std::vector<std::string> place = line_words(mesh.output, "  worst place ");
  ASSERT_FALSE(place.empty()) << mesh.output;
  EXPECT_TRUE(contains(mesh.output, "prisms kept, first lost to ")) << mesh.output;
  const std::size_t walls_row = mesh.output.find("\n  wall faces ");
  ASSERT_NE(walls_row, std::string::npos) << mesh.output;
  EXPECT_TRUE(contains(mesh.output.substr(walls_row, mesh.output.find('\n', walls_row + 1) - walls_row),
                       " vane ")) << mesh.output;
  EXPECT_TRUE(contains(mesh.output.substr(walls_row, mesh.output.find('\n', walls_row + 1) - walls_row),
                       "% all layers, ")) << mesh.output;
}

#ifdef CGAL_SSM3_USE_CGNS
TEST(SsmeshCli, MeshWritesACgnsFileTheCheckerPasses)
{
  const std::string file = output_file("box_cylinder.cgns");
  std::remove(file.c_str());
  const Cli_run mesh = ssmesh("mesh gallery:box_cylinder -o " + file);
  ASSERT_EQ(mesh.exit_code, 0) << mesh.output;
  ASSERT_TRUE(std::ifstream(file).good()) << file;
  if(std::string(SSM3_CGNSCHECK).empty())
    GTEST_SKIP() << "cgnscheck not found (Debian: cgns-convert)";
  FILE* pipe = popen(("\"" + std::string(SSM3_CGNSCHECK) + "\" \"" + file + "\" 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buffer[4096];
  while(std::fgets(buffer, sizeof buffer, pipe))
    text += buffer;
  const int status = pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;
  EXPECT_FALSE(contains(text, "ERROR")) << text;
  // every patch of the case is a boundary condition the checker went through
  for(const std::string patch : {"floor", "cylinder", "inlet", "outlet"})
    EXPECT_TRUE(contains(text, "checking BC \"" + patch + "\"")) << patch << "\n" << text;
}
#endif

#if SSM3_TEST_HAS_OPENCASCADE
namespace {

/// The largest distance of the nodes of patch `patch` of `mesh` from the
/// upright cylinder of radius `r` whose axis is the vertical through (x, y).
double off_cylinder(const CGAL::Hybrid_mesh_3<>& mesh, const std::string& patch, double x, double y, double r)
{
  const auto id = std::find(mesh.patch_names().begin(), mesh.patch_names().end(), patch) - mesh.patch_names().begin();
  double worst = -1;
  const auto visit = [&](const auto& faces) {
    for(const auto& f : faces)
      if(f.patch == id)
        for(auto v : f.vertices) {
          const auto& p = mesh.point(v);
          worst = std::max(worst, std::abs(std::hypot(p.x() - x, p.y() - y) - r));
        }
  };
  visit(mesh.boundary_faces<3>());
  visit(mesh.boundary_faces<4>());
  return worst;
}

/// The "NN.N%" of the coverage row of a summary.
std::string coverage_of(const std::string& output)
{
  const std::vector<std::string> words = line_words(output, "  coverage");
  return words.size() > 1 ? words[1] : "";
}

} // namespace

TEST(SsmeshCli, StepFileOfAGalleryCaseMeshesLikeItsStlWithNodesOnTheCylinder)
{
  const std::string step = output_file("box_cylinder.step"), stl = output_file("box_cylinder_for_step.stl");
  const Cli_run write_step = ssmesh("gallery box_cylinder -o " + step);
  ASSERT_EQ(write_step.exit_code, 0) << write_step.output;
  ASSERT_EQ(ssmesh("gallery box_cylinder -o " + stl).exit_code, 0);
  const std::string options = " --viscous floor,cylinder --layers 5 --size 0.12 --patch-size cylinder=0.06";
  const Cli_run from_step = ssmesh("mesh " + step + options + " -o " + output_file("from_step.msh"));
  const Cli_run from_stl = ssmesh("mesh " + stl + options + " -o " + output_file("from_stl.msh"));
  ASSERT_EQ(from_step.exit_code, 0) << from_step.output;
  ASSERT_EQ(from_stl.exit_code, 0) << from_stl.output;
  // what the file held, each face with its id, and the nodes moved onto the CAD surfaces
  EXPECT_TRUE(contains(from_step.output, "STEP in mm, 1 solid, 7 faces (7 named), 15 edges")) << from_step.output;
  EXPECT_TRUE(contains(from_step.output, "CAD face")) << from_step.output;
  EXPECT_TRUE(contains(from_step.output, "\n  CAD geometry ")) << from_step.output;
  // the same validity and coverage as the STL
  EXPECT_TRUE(contains(from_step.output, "valid (exact)")) << from_step.output;
  EXPECT_TRUE(contains(from_stl.output, "valid (exact)")) << from_stl.output;
  EXPECT_EQ(coverage_of(from_step.output), coverage_of(from_stl.output)) << from_step.output << from_stl.output;
  EXPECT_EQ(coverage_of(from_step.output), "100.0%");
  // the wall's nodes on the exact cylinder (the STL's on its chords)
  const auto g = *SSM::internal::gallery::box_with_cylinder_of_spec("box_cylinder");
  const double on_step = off_cylinder(SSM::IO::read_gmsh(output_file("from_step.msh")), "cylinder", g.floor_center_x,
                                      g.center_y, g.radius);
  const double on_stl = off_cylinder(SSM::IO::read_gmsh(output_file("from_stl.msh")), "cylinder", g.floor_center_x,
                                     g.center_y, g.radius);
  EXPECT_GE(on_step, 0);
  EXPECT_LE(on_step, 1e-12);
  EXPECT_GT(on_stl, 1e-7);
  EXPECT_EQ(ssmesh("check " + output_file("from_step.msh")).exit_code, 0);
}

TEST(SsmeshCli, CadFacesAreGroupedIntoPatchesById)
{
  const std::string step = output_file("grouped.step"), brep = output_file("grouped.brep");
  ASSERT_EQ(ssmesh("gallery box_cylinder -o " + step).exit_code, 0);
  ASSERT_EQ(ssmesh("gallery box_cylinder -o " + brep).exit_code, 0);
  // the face table of the named file gives the ids of the floor and the cylinder
  const Cli_run listed = ssmesh("surface " + step + " --size 0.2 -o " + output_file("grouped.vtp"));
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  std::map<std::string, std::string> id_of;
  std::istringstream lines(listed.output);
  for(std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string id, name;
    if(words >> id >> name && !id.empty() && std::isdigit(static_cast<unsigned char>(id[0])))
      id_of[name] = id;
  }
  ASSERT_TRUE(id_of.count("floor") && id_of.count("cylinder")) << listed.output;
  // BREP has no names: the walls are grouped by id, on the command line or in the config
  const std::string walls = id_of["floor"] + "," + id_of["cylinder"];
  const Cli_run grouped = ssmesh("mesh " + brep + " --patch walls=" + walls +
                                 " --viscous walls --layers 3 --size 0.15 -o " + output_file("grouped.msh"));
  ASSERT_EQ(grouped.exit_code, 0) << grouped.output;
  EXPECT_TRUE(contains(grouped.output, "valid (exact)")) << grouped.output;
  const CGAL::Hybrid_mesh_3<> mesh = SSM::IO::read_gmsh(output_file("grouped.msh"));
  const std::set<std::string> names(mesh.patch_names().begin(), mesh.patch_names().end());
  EXPECT_EQ(names.size(), 6u);
  EXPECT_TRUE(names.count("walls"));
  EXPECT_FALSE(names.count("face_" + id_of["floor"]));
  const std::string config = output_file("grouped.json");
  std::ofstream(config) << "{\"viscous\": [\"walls\"], \"layers\": 3, \"size\": 0.15,\n"
                           " \"patches\": {\"walls\": [" + walls + "]}, \"cad\": {\"chord_tolerance\": 2e-4}}\n";
  const Cli_run configured = ssmesh("mesh " + brep + " --config " + config + " -o " + output_file("grouped2.msh"));
  ASSERT_EQ(configured.exit_code, 0) << configured.output;
  EXPECT_TRUE(contains(configured.output, "layers           3 on walls")) << configured.output;
  // nonsense is refused by name
  const Cli_run not_cad = ssmesh("mesh " + output_file("box_cylinder_for_step.stl") + " --patch walls=1 -o " +
                                 output_file("x.msh"));
  EXPECT_EQ(not_cad.exit_code, 2);
  EXPECT_TRUE(contains(not_cad.output, "--patch groups the faces of a CAD file")) << not_cad.output;
  const Cli_run bad_id = ssmesh("mesh " + brep + " --patch walls=1,x -o " + output_file("x.msh"));
  EXPECT_EQ(bad_id.exit_code, 2);
  EXPECT_TRUE(contains(bad_id.output, "--patch walls needs a number, not 'x'")) << bad_id.output;
  const Cli_run no_such_face = ssmesh("mesh " + brep + " --patch walls=99 -o " + output_file("x.msh"));
  EXPECT_EQ(no_such_face.exit_code, 2);
  EXPECT_TRUE(contains(no_such_face.output, "face 99")) << no_such_face.output;
  const Cli_run no_cad_form = ssmesh("gallery flat_plate -o " + output_file("plate.step"));
  EXPECT_EQ(no_cad_form.exit_code, 2);
  EXPECT_TRUE(contains(no_cad_form.output, "has no CAD form")) << no_cad_form.output;
}
#endif

TEST(SsmeshCli, MeshNamesBadOptionsWithExitCodeTwo)
{
  const std::string config = output_file("bad_config.json");
  const std::string never = output_file("never.msh");
  // `ssmesh mesh gallery:box_cylinder ARGUMENTS` exits 2 naming `named`, with `config_text` in the config
  auto expect_refused = [&](const std::string& config_text, const std::string& arguments, const std::string& named) {
    if(!config_text.empty())
      std::ofstream(config) << config_text << "\n";
    const Cli_run run = ssmesh("mesh gallery:box_cylinder " + arguments + " -o " + never);
    EXPECT_EQ(run.exit_code, 2) << arguments << ": " << run.output;
    EXPECT_TRUE(contains(run.output, named)) << arguments << ": " << run.output;
  };
  const std::string with_config = "--config " + config;
  expect_refused("{\"layers\": 3, \"patches\": {\"cylinder\": {\"height\": 0.1}}}", with_config,
                 "patches.cylinder.height");
  expect_refused("{\"patches\": {\"cylinder\": {\"layers\": 4, \"thickness\": 0.1}}}", with_config,
                 "both layers and thickness");
  expect_refused("{\"patches\": {\"floor\": {\"layers\": 2.5}}}", with_config, "patches.floor.layers");
  expect_refused("{\"patch_sizes\": {\"floor\": -1}}", with_config, "patch_sizes.floor");
  expect_refused("", "--viscous floor,wing", "wing");
  expect_refused("", "--growth 7", "--growth");
  expect_refused("", "--vtu hex", "--vtu");
  expect_refused("", "--patch-size floor", "NAME=SIZE");
  expect_refused("", "--patch-size wing=0.1", "wing");
  // the sizing options
  expect_refused("", "--grading 5", "--grading");
  expect_refused("", "--grading 1.2 --grading-from floor,wing", "wing");
  expect_refused("", "--refine box:0,0,0,1,1:0.1", "X0,Y0,Z0,X1,Y1,Z1");
  expect_refused("", "--refine ball:0,0,0,1:0.1", "--refine");
  expect_refused("", "--refine sphere:0,0,0,1:-0.1", "SIZE");
  expect_refused("", "--refine box:1,0,0,0,1,1:0.1", "low corner");
  expect_refused("", "--refine wake:wing:1,0,0,2:0.05", "wing");
  expect_refused("", "--refine wake:cylinder:0,0,0,2:0.05", "direction");
  expect_refused("", "--gap-cells 0.1", "--gap-cells");
  expect_refused("", "--max-cells -5", "--max-cells");
  expect_refused("", "--transition-ratio 50", "--transition-ratio");
  expect_refused("", "--flat-junction-angle 75", "--flat-junction-angle");
  expect_refused("{\"flat_junction_angle\": -1}", with_config, "flat_junction_angle");
  expect_refused("{\"refinements\": [\"sphere:0,0,0:0.1\"]}", with_config, "refinements");
  expect_refused("{\"grading\": {\"ratio\": 4}}", with_config, "grading.ratio");
  expect_refused("{\"grading\": {\"rate\": 1.2}}", with_config, "grading.rate");
  expect_refused("{\"gap_cells\": -2}", with_config, "gap_cells");
  EXPECT_FALSE(std::ifstream(never).good());
}

// A size that would make more cells than the budget is refused before any
// meshing, with the estimate (it ran for minutes without a word before).
TEST(SsmeshCli, MeshRefusesASizeOverTheCellBudget)
{
  const std::string never = output_file("over_budget.msh");
  std::remove(never.c_str());
  const auto start = std::chrono::steady_clock::now();
  const Cli_run run = ssmesh("mesh gallery:box_cylinder --size 1e-9 -o " + never);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(contains(run.output, "max_cells")) << run.output;
  EXPECT_TRUE(contains(run.output, "cells, more than the budget of 50000000")) << run.output;
  EXPECT_LT(seconds, 60) << run.output;
  EXPECT_FALSE(std::ifstream(never).good());
  // a smaller budget refuses a sizing the default one takes
  const Cli_run small = ssmesh("mesh gallery:box_cylinder --max-cells 1000 -o " + never);
  EXPECT_EQ(small.exit_code, 2) << small.output;
  EXPECT_TRUE(contains(small.output, "budget of 1000 cells")) << small.output;
  const Cli_run surface = ssmesh("surface gallery:box_cylinder --size 1e-9 -o " + output_file("over_budget.vtp"));
  EXPECT_EQ(surface.exit_code, 2) << surface.output;
  EXPECT_TRUE(contains(surface.output, "max_cells")) << surface.output;
}

// A refinement region and a grading make the surface finer; the summary line names them.
TEST(SsmeshCli, SurfaceTakesRefinementsAndGrading)
{
  auto triangles = [](const std::string& text) {
    const std::string row = "triangles                       ";
    const std::size_t at = text.find(row);
    return at == std::string::npos ? -1L : std::stol(text.substr(at + row.size()));
  };
  const std::string out = output_file("refined_surface.vtp");
  const Cli_run plain = ssmesh("surface gallery:box_cylinder -o " + out);
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const Cli_run boxed = ssmesh("surface gallery:box_cylinder --refine box:1,0,0,3,2,0.2:0.05 -o " + out);
  ASSERT_EQ(boxed.exit_code, 0) << boxed.output;
  EXPECT_GT(triangles(boxed.output), triangles(plain.output)) << boxed.output;
  EXPECT_TRUE(contains(boxed.output, "sizing: global")) << boxed.output;
  EXPECT_TRUE(contains(boxed.output, "box region at 0.05")) << boxed.output;
  const Cli_run graded = ssmesh("surface gallery:box_cylinder --size 0.3 --patch-size cylinder=0.04 --grading 1.3 "
                                "--grading-from cylinder -o " + out);
  ASSERT_EQ(graded.exit_code, 0) << graded.output;
  const Cli_run ungraded = ssmesh("surface gallery:box_cylinder --size 0.3 --patch-size cylinder=0.04 -o " + out);
  ASSERT_EQ(ungraded.exit_code, 0) << ungraded.output;
  EXPECT_GT(triangles(graded.output), triangles(ungraded.output)) << graded.output << ungraded.output;
}

// A patch size from the command line or the config changes that patch only.
TEST(SsmeshCli, MeshTakesPatchSizes)
{
  auto triangles = [](const std::string& text) {
    const std::size_t at = text.find(" surface triangles");
    const std::size_t start = text.rfind(' ', at - 1);
    return at == std::string::npos ? -1L : std::stol(text.substr(start + 1, at - start - 1));
  };
  const std::string out = output_file("patch_size_surface.vtp");
  const Cli_run plain = ssmesh("mesh gallery:box_cylinder --stop-after surface -o " + out);
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const Cli_run finer = ssmesh("mesh gallery:box_cylinder --stop-after surface --patch-size cylinder=0.05 -o " + out);
  ASSERT_EQ(finer.exit_code, 0) << finer.output;
  EXPECT_GT(triangles(finer.output), triangles(plain.output)) << plain.output << finer.output;
  const std::string config = output_file("patch_sizes.json");
  std::ofstream(config) << "{\"patch_sizes\": {\"cylinder\": 0.05}}\n";
  const Cli_run configured = ssmesh("mesh gallery:box_cylinder --stop-after surface --config " + config + " -o " + out);
  ASSERT_EQ(configured.exit_code, 0) << configured.output;
  EXPECT_EQ(triangles(configured.output), triangles(finer.output)) << configured.output;
}

// wing_pylon_nacelle's bodies are a tenth of its farfield box: with the
// bounding-box size the surface cannot be meshed; the case carries its own
// sizing, which `ssmesh surface` takes when none is given.
TEST(SsmeshCli, SurfaceUsesTheGalleryCaseSizing)
{
  const std::string out = output_file("wing_pylon_nacelle.vtp");
  std::remove(out.c_str());
  const Cli_run run = ssmesh("surface gallery:wing_pylon_nacelle -o " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "closed / manifold               yes / yes")) << run.output;
  EXPECT_TRUE(contains(run.output, "self-intersections              none")) << run.output;
  EXPECT_TRUE(contains(run.output, "B-rep edges kept as chains      19 of 19")) << run.output;
  // issue's bound: 20 degrees except at input corners sharper than that
  const std::string row = "min angle off corners (deg)     ";
  const std::size_t at = run.output.find(row);
  ASSERT_NE(at, std::string::npos) << run.output;
  EXPECT_GE(std::stod(run.output.substr(at + row.size())), 20.0) << run.output;
  EXPECT_TRUE(std::ifstream(out).good());
}

// A surface mesh that cannot be made valid is an error naming the defect, never a file.
TEST(SsmeshCli, SurfaceDoesNotWriteAnInvalidMesh)
{
  const std::string out = output_file("invalid_surface.vtp");
  std::remove(out.c_str());
  // the bounding-box size everywhere: remeshing folds the wing (chord 1) at edges of 0.65
  std::string sizes;
  for(const char* patch : {"wing", "pylon", "nacelle", "centerbody", "symmetry"})
    sizes += std::string(" --patch-size ") + patch + "=0.65";
  // (no gap refinement: the sizes stay these everywhere)
  const Cli_run run =
    ssmesh("surface gallery:wing_pylon_nacelle --mesher remesh --gap-cells 0 --size 0.65" + sizes + " -o " + out);
  // mesh_surface() refuses it naming the defect (ssmesh surface would also refuse to write one it returned)
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(contains(run.output, "faces cross each other")) << run.output;
  EXPECT_FALSE(std::ifstream(out).good());
}
