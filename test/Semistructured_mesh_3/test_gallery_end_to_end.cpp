// Every gallery case meshed end to end by `ssmesh mesh` with its default
// options: hybrid and --tets-only in its own patch layout, hybrid with its
// patches merged by kind (merged=1: the side or periodic faces as one patch,
// the far field as one, ...), written as an OpenFOAM case: ssmesh's own
// exact check passes, every patch of the input is on the mesh's boundary,
// and OpenFOAM's checkMesh, an independent judge, says "Mesh OK." with the
// cell counts ssmesh reported. benchmark/gallery_end_to_end.py runs the same
// and tabulates the figures.
#include "run_command.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Gallery_run
{
  std::string gallery_case;
  bool merged;
  bool tets_only;
};

std::string spec_of(const Gallery_run& run) { return run.gallery_case + (run.merged ? "?merged=1" : ""); }
std::string name_of(const Gallery_run& run)
{
  return run.gallery_case + (run.merged ? "_merged" : "") + (run.tets_only ? "_tets_only" : "_hybrid");
}
std::string name_of(const testing::TestParamInfo<Gallery_run>& info) { return name_of(info.param); }
void PrintTo(const Gallery_run& run, std::ostream* out) { *out << name_of(run); }

// The count before `what` on the summary's "cells" line, or -1.
long cells_of(const std::string& summary, const std::string& what)
{
  std::smatch m;
  if(!std::regex_search(summary, m, std::regex("\n  cells +(\\d+) prisms, (\\d+) pyramids, (\\d+) tetrahedra")))
    return -1;
  const int group = what == "prisms" ? 1 : what == "pyramids" ? 2 : 3;
  return std::strtol(m[group].str().c_str(), nullptr, 10);
}

// The number after `label` on the line of checkMesh's output that starts with it.
long checkmesh_count(const std::string& text, const std::string& label)
{
  const std::size_t at = text.find("\n    " + label);
  if(at == std::string::npos)
    return -1;
  return std::strtol(text.c_str() + at + 5 + label.size(), nullptr, 10);
}

class GalleryEndToEnd : public testing::TestWithParam<Gallery_run>
{};

} // namespace

TEST_P(GalleryEndToEnd, ValidByOurCheckAndByCheckMesh)
{
  const Gallery_run& run = GetParam();
  const fs::path folder = fs::path(SSM3_TEST_OUTPUT_DIR) / ("end_to_end_" + name_of(run));
  fs::remove_all(folder);
  const auto meshed = ssm3_test::run_command(std::string(SSM3_SSMESH) + " mesh 'gallery:" + spec_of(run) + "' -o " +
                                             folder.string() + "/" + (run.tets_only ? " --tets-only" : ""));
  ASSERT_EQ(meshed.exit_code, 0) << meshed.text;
  EXPECT_NE(meshed.text.find("\n  check            valid (exact)"), std::string::npos) << meshed.text;
  const long prisms = cells_of(meshed.text, "prisms"), pyramids = cells_of(meshed.text, "pyramids"),
             tetrahedra = cells_of(meshed.text, "tetrahedra");
  ASSERT_GE(prisms, 0) << meshed.text;
  if(run.tets_only) {
    EXPECT_EQ(prisms, 0);
    EXPECT_EQ(pyramids, 0);
  } else {
    EXPECT_GT(prisms, 0) << "no prism layer survived:\n" << meshed.text;
  }
  EXPECT_GT(tetrahedra, 0);
  ASSERT_TRUE(fs::exists(folder / "constant" / "polyMesh" / "owner")) << meshed.text;

  if(std::string(SSM3_CHECKMESH).empty())
    GTEST_SKIP() << "OpenFOAM's checkMesh is not installed: scripts/install_dependencies.sh installs it";
  const std::string judged = ssm3_test::run_and_capture(std::string(SSM3_TEST_DATA_DIR) +
                                                        "/../scripts/openfoam_check_case.sh " + folder.string());
  EXPECT_NE(judged.find("\nMesh OK."), std::string::npos) << judged;
  EXPECT_EQ(checkmesh_count(judged, "prisms:"), prisms) << judged;
  EXPECT_EQ(checkmesh_count(judged, "pyramids:"), pyramids) << judged;
  EXPECT_EQ(checkmesh_count(judged, "tetrahedra:"), tetrahedra) << judged;
}

INSTANTIATE_TEST_SUITE_P(Gallery, GalleryEndToEnd, testing::ValuesIn([] {
                           std::vector<Gallery_run> runs;
                           for(const char* name : {"box_cylinder", "leaned_cylinder", "flat_plate", "cylinder_slab",
                                                   "annular_cascade", "turbine_vane", "half_nacelle", "transition_duct",
                                                   "lobed_mixer", "wing_pylon_nacelle", "pipe_bend", "two_spheres",
                                                   "cylinder_near_floor", "slotted_wing"})
                             for(bool merged : {false, true})
                               for(bool tets_only : {false, true})
                                 // the merged layout changes the patches the layers meet, not the split of
                                 // the prisms: its tetrahedra-only run is in benchmark/gallery_end_to_end.py
                                 if(!(merged && tets_only))
                                   runs.push_back({name, merged, tets_only});
                           return runs;
                         }()),
                         [](const testing::TestParamInfo<Gallery_run>& info) { return name_of(info); });

// gallery:cylinder_wake with the sizing it carries (user manual, "Sizing"): at most 150k cells, the fill's
// tetrahedra no worse than 10 degrees, valid by our check and by checkMesh, every layer kept.
TEST(GallerySizing, CylinderWakeMeshesWithinItsBudgetAndAngles)
{
  const fs::path folder = fs::path(SSM3_TEST_OUTPUT_DIR) / "sizing_cylinder_wake";
  fs::remove_all(folder);
  const auto meshed =
    ssm3_test::run_command(std::string(SSM3_SSMESH) + " mesh gallery:cylinder_wake -o " + folder.string() + "/");
  ASSERT_EQ(meshed.exit_code, 0) << meshed.text;
  EXPECT_NE(meshed.text.find("\n  check            valid (exact)"), std::string::npos) << meshed.text;
  EXPECT_TRUE(std::regex_search(meshed.text, std::regex("\n  coverage +100\\.0% of \\d+ wall faces have all their layers")))
    << meshed.text;
  const long prisms = cells_of(meshed.text, "prisms"), tetrahedra = cells_of(meshed.text, "tetrahedra");
  ASSERT_GT(prisms, 0) << meshed.text;
  EXPECT_LE(prisms + tetrahedra, 150000) << meshed.text;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(meshed.text, m, std::regex("\n    tetrahedron +dihedral ([0-9.]+) - ")))
    << meshed.text;
  EXPECT_GE(std::strtod(m[1].str().c_str(), nullptr), 10.0) << meshed.text;
  if(std::string(SSM3_CHECKMESH).empty())
    GTEST_SKIP() << "OpenFOAM's checkMesh is not installed: scripts/install_dependencies.sh installs it";
  const std::string judged = ssm3_test::run_and_capture(std::string(SSM3_TEST_DATA_DIR) +
                                                        "/../scripts/openfoam_check_case.sh " + folder.string());
  EXPECT_NE(judged.find("\nMesh OK."), std::string::npos) << judged;
}
