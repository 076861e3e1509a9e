// An outside judge: our Gmsh 2.2 output converted by OpenFOAM's gmshToFoam
// and checked by its checkMesh must be "Mesh OK" for the default checks, with
// our patch names. (-allGeometry flags thin layer cells by their determinant:
// that is expected for boundary layers and only reported.)
#include <CGAL/Semistructured_mesh_3/IO/write_gmsh.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include <gtest/gtest.h>

#include "run_command.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace SSM = CGAL::Semistructured_mesh_3;

namespace {

using ssm3_test::run_and_capture;

// The text between "#### NAME" and the next "####" marker of openfoam_check.sh.
std::string section(const std::string& text, const std::string& name)
{
  const std::string marker = "#### " + name + "\n";
  const std::size_t begin = text.find(marker);
  if(begin == std::string::npos)
    return "";
  const std::size_t end = text.find("#### ", begin + marker.size());
  return text.substr(begin + marker.size(), end == std::string::npos ? std::string::npos : end - begin - marker.size());
}

// Runs the conversion and both checkMesh passes; returns the default checks' text.
std::string judge(const CGAL::Hybrid_mesh_3<>& mesh, const std::string& name, bool expect_ok = true)
{
  if(std::string(SSM3_GMSHTOFOAM).empty() || std::string(SSM3_CHECKMESH).empty())
    return "skip";
  const std::string dir = std::string(SSM3_TEST_OUTPUT_DIR) + "/openfoam_" + name;
  const std::string msh = dir + ".msh";
  SSM::IO::write_gmsh(msh, mesh, SSM::IO::Gmsh_version::v2_2);
  const std::string out = run_and_capture(std::string(SSM3_TEST_DATA_DIR) + "/../scripts/openfoam_check.sh " + msh +
                                          " " + dir);
  const std::string conversion = section(out, "gmshToFoam");
  const std::string default_checks = section(out, "checkMesh");
  const std::string all_checks = section(out, "checkMesh -allGeometry -allTopology");
  EXPECT_FALSE(default_checks.empty()) << out;
  if(!expect_ok)
    return default_checks;
  EXPECT_NE(default_checks.find("Mesh OK."), std::string::npos) << default_checks;
  // gmshToFoam first puts every boundary face in defaultFaces, then moves them to
  // their patches: a defaultFaces patch left in the mesh means faces without a patch.
  EXPECT_EQ(default_checks.find("defaultFaces"), std::string::npos) << "faces without a patch:\n" << conversion;
  // Every patch of ours reaches OpenFOAM under its name, with its face count.
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p)
    EXPECT_NE(default_checks.find(" " + mesh.patch_name(SSM::Patch_id(p)) + " "), std::string::npos)
      << "patch " << mesh.patch_name(SSM::Patch_id(p)) << " missing:\n" << default_checks;
  const std::size_t cells_at = default_checks.find("cells:");
  EXPECT_NE(cells_at, std::string::npos) << default_checks;
  if(cells_at != std::string::npos) {
    EXPECT_EQ(std::stoul(default_checks.substr(cells_at + 6)), mesh.number_of_cells()) << default_checks;
  }
  // Report (not assert) what the stricter checks say.
  std::istringstream lines(all_checks);
  for(std::string line; std::getline(lines, line);)
    if(line.find("***") != std::string::npos || line.find("Failed") != std::string::npos ||
       line.find("Mesh OK") != std::string::npos)
      std::cout << "[checkMesh -allGeometry -allTopology] " << line << "\n";
  return default_checks;
}

bool openfoam_missing() { return std::string(SSM3_GMSHTOFOAM).empty() || std::string(SSM3_CHECKMESH).empty(); }

} // namespace

#define SKIP_WITHOUT_OPENFOAM()                                                                                  \
  if(openfoam_missing())                                                                                         \
  GTEST_SKIP() << "OpenFOAM (gmshToFoam, checkMesh) is not installed: scripts/install_dependencies.sh installs it"

TEST(OpenFoamJudge, LayeredBoxIsMeshOk)
{
  SKIP_WITHOUT_OPENFOAM();
  SSM::Layered_box_options o;
  o.layers = 5;
  judge(SSM::make_layered_box_mesh(o), "layered_box");
}

TEST(OpenFoamJudge, ThinGradedLayersAreMeshOk)
{
  SKIP_WITHOUT_OPENFOAM();
  SSM::Layered_box_options o;
  o.cells_x = 12;
  o.cells_y = 6;
  o.layers = 10;
  o.first_layer_height = 1e-4;
  o.growth_ratio = 1.5;
  judge(SSM::make_layered_box_mesh(o), "thin_layers");
}

// The judge is alive: the same box with its prisms turned inside out fails.
TEST(OpenFoamJudge, InvertedPrismsAreRejected)
{
  SKIP_WITHOUT_OPENFOAM();
  CGAL::Hybrid_mesh_3<> mesh = SSM::make_layered_box_mesh();
  for(auto& prism : mesh.prisms())
    std::swap(prism.vertices[1], prism.vertices[2]), std::swap(prism.vertices[4], prism.vertices[5]);
  const std::string checks = judge(mesh, "inverted", false);
  EXPECT_EQ(checks.find("Mesh OK."), std::string::npos) << checks;
}
