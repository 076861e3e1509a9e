// Tests of the tagged surface readers (STL, OBJ, PLY, OFF) and of the
// validation every reader applies: good files keep their patches and come out
// closed and oriented out of the domain; each bad file under
// data/bad_surfaces/ is refused with an Input_error naming what is wrong.
#include <CGAL/Semistructured_mesh_3/IO/read_tagged_surface.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/validate_tagged_surface.h>

#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>

namespace SSM = CGAL::Semistructured_mesh_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface = SSM::Tagged_surface_mesh<K>;

namespace {

const std::string data_dir = SSM3_TEST_DATA_DIR;

std::map<std::string, int> faces_per_patch(const Surface& s)
{
  std::map<std::string, int> count;
  for(auto f : s.mesh().faces())
    ++count[s.patch_names().at(std::size_t(s.patch(f)))];
  return count;
}

// The message of the Input_error that reading `file` raises ("" if none).
std::string reading_error(const std::string& file, const SSM::Tagged_surface_requirements& requirements = {})
{
  try {
    SSM::IO::read_tagged_surface<K>(data_dir + "/bad_surfaces/" + file, requirements);
  } catch(const SSM::Input_error& e) {
    return e.what();
  }
  return "";
}

void expect_valid_box(const Surface& s, const std::string& what)
{
  EXPECT_EQ(s.number_of_faces(), 12u) << what;
  EXPECT_EQ(s.mesh().number_of_vertices(), 8u) << what;
  EXPECT_TRUE(CGAL::is_closed(s.mesh())) << what;
  EXPECT_NO_THROW(SSM::IO::internal::validate_tagged_surface(s, what)) << what;
}

} // namespace

TEST(TaggedSurfaceIO, MultiSolidAsciiStlKeepsOnePatchPerSolid)
{
  SSM::Tagged_surface_repairs repairs;
  const Surface s = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box_patches.stl", {}, &repairs);
  expect_valid_box(s, "box_patches.stl");
  const std::map<std::string, int> expected{{"floor", 2}, {"ceiling", 2}, {"front", 2},
                                            {"back", 2},  {"inlet", 2},   {"outlet", 2}};
  EXPECT_EQ(faces_per_patch(s), expected);
  // STL repeats every vertex per facet: 36 points merged into 8.
  EXPECT_EQ(repairs.merged_duplicate_points, 28u);
  EXPECT_EQ(repairs.flipped_triangles, 0u);
}

TEST(TaggedSurfaceIO, BinaryStlStartingWithSolidIsReadAsBinary)
{
  const Surface s = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box_binary.stl");
  expect_valid_box(s, "box_binary.stl");
  EXPECT_EQ(s.patch_names(), std::vector<std::string>{"box_binary"});
}

TEST(TaggedSurfaceIO, ObjGroupsBecomePatchesAndQuadsAreSplit)
{
  const Surface s = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box_groups.obj");
  expect_valid_box(s, "box_groups.obj");
  EXPECT_EQ(s.number_of_patches(), 6u);
  EXPECT_EQ(faces_per_patch(s).at("ceiling"), 2); // written with v/vt/vn and negative indices
  EXPECT_EQ(faces_per_patch(s).at("inlet"), 2);
}

TEST(TaggedSurfaceIO, PlyPatchPropertyAndNamesInAllEncodings)
{
  const Surface ascii = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box_patches.ply");
  expect_valid_box(ascii, "box_patches.ply");
  EXPECT_EQ(faces_per_patch(ascii).at("outlet"), 2); // named by `comment patch 15 outlet`

  const Surface binary = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box_binary.ply");
  expect_valid_box(binary, "box_binary.ply");
  EXPECT_EQ(binary.number_of_patches(), 6u);
  EXPECT_EQ(faces_per_patch(binary).at("patch_3"), 2);

  const Surface big_endian = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box_big_endian.ply");
  expect_valid_box(big_endian, "box_big_endian.ply");
  EXPECT_EQ(big_endian.number_of_patches(), 1u);
}

TEST(TaggedSurfaceIO, UntaggedOffIsOnePatchOrSplitAtSharpEdges)
{
  const Surface one = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box.off");
  expect_valid_box(one, "box.off");
  EXPECT_EQ(one.patch_names(), std::vector<std::string>{"box"});

  SSM::Tagged_surface_requirements split;
  split.sharp_angle_for_untagged_input = 45;
  const Surface six = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box.off", split);
  expect_valid_box(six, "box.off split");
  ASSERT_EQ(six.number_of_patches(), 6u);
  for(const auto& [name, count] : faces_per_patch(six))
    EXPECT_EQ(count, 2) << name;
  // Tagged input is never split: the solids of an STL stay as they are.
  const Surface stl = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box_patches.stl", split);
  EXPECT_EQ(stl.number_of_patches(), 6u);
}

TEST(TaggedSurfaceIO, GmshPhysicalSurfacesBecomePatches)
{
  const Surface s = SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box_physical.msh");
  EXPECT_TRUE(CGAL::is_closed(s.mesh()));
  EXPECT_NO_THROW(SSM::IO::internal::validate_tagged_surface(s, "box_physical.msh"));
  const auto count = faces_per_patch(s);
  ASSERT_EQ(count.size(), 6u);
  for(const char* name : {"floor", "ceiling", "front", "back", "inlet", "outlet"})
    EXPECT_GT(count.count(name) ? count.at(name) : 0, 2) << name;
}

TEST(TaggedSurfaceIO, ReadsFromAStream)
{
  std::istringstream in("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const Surface s = SSM::IO::read_tagged_surface<K>(in, SSM::IO::Surface_format::OFF, "tetrahedron.off");
  EXPECT_EQ(s.number_of_faces(), 4u);
  EXPECT_EQ(s.patch_names(), std::vector<std::string>{"tetrahedron"});
}

TEST(TaggedSurfaceIO, InconsistentOrientationIsRepaired)
{
  SSM::Tagged_surface_repairs repairs;
  const Surface s =
    SSM::IO::read_tagged_surface<K>(data_dir + "/bad_surfaces/inconsistent_orientation.obj", {}, &repairs);
  expect_valid_box(s, "inconsistent_orientation.obj");
  EXPECT_EQ(repairs.flipped_triangles, 2u); // the two triangles of the flipped 'inlet' quad

  SSM::Tagged_surface_requirements strict;
  strict.repair_orientation = false;
  EXPECT_NE(reading_error("inconsistent_orientation.obj", strict).find("inconsistent orientation"),
            std::string::npos);
}

TEST(TaggedSurfaceIO, InsideOutSurfaceIsTurnedOutward)
{
  SSM::Tagged_surface_repairs repairs;
  const Surface s = SSM::IO::read_tagged_surface<K>(data_dir + "/bad_surfaces/inside_out.off", {}, &repairs);
  EXPECT_EQ(repairs.flipped_triangles, 4u);
  EXPECT_NO_THROW(SSM::IO::internal::validate_tagged_surface(s, "inside_out.off"));
  SSM::Tagged_surface_requirements strict;
  strict.repair_orientation = false;
  EXPECT_NE(reading_error("inside_out.off", strict).find("point into the domain"), std::string::npos);
}

TEST(TaggedSurfaceIO, OpenSurfaceAcceptedOnlyWhenAllowed)
{
  SSM::Tagged_surface_requirements open;
  open.require_closed = false;
  const Surface s = SSM::IO::read_tagged_surface<K>(data_dir + "/bad_surfaces/open_box.stl", open);
  EXPECT_EQ(s.number_of_faces(), 10u);
  EXPECT_FALSE(CGAL::is_closed(s.mesh()));
}

struct Bad_file
{
  const char* file;
  std::vector<const char*> message_parts; // all must appear in the message
};

TEST(TaggedSurfaceIO, EveryBadFileIsRefusedWithAClearMessage)
{
  const std::vector<Bad_file> cases = {
    {"empty.stl", {"empty.stl", "empty"}},
    {"empty.obj", {"empty.obj", "no triangles"}},
    {"empty.ply", {"empty.ply", "empty"}},
    {"empty.off", {"empty.off", "empty"}},
    {"open_box.stl", {"open", "boundary edges", "patch '"}},
    {"non_manifold_edge.obj", {"non-manifold", "more than two triangles", "patch 'tets'"}},
    {"non_manifold_vertex.off", {"non-manifold", "vertex (0, 0, 0)"}},
    {"self_intersecting.off", {"intersects itself", "face"}},
    {"degenerate.stl", {"degenerate", "collinear", "patch 'degenerate'"}},
    {"duplicate_triangle.off", {"duplicate triangles", "triangle 0", "triangle 4"}},
    {"moebius.obj", {"non-orientable", "patch 'strip'"}},
    {"malformed_vertex.stl", {"malformed_vertex.stl:5", "vertex x y z"}},
    {"truncated.stl", {"ends inside a facet"}},
    {"bad_binary.stl", {"neither ASCII STL", "binary STL"}},
    {"nan.stl", {"non-finite", "line 5"}},
    {"bad_index.obj", {"bad_index.obj:4", "refers to vertex 4"}},
    {"bad_number.obj", {"bad_number.obj:2", "'abc'"}},
    {"nan.obj", {"non-finite", "vertex 2"}},
    {"truncated.ply", {"truncated binary PLY"}},
    {"bad_type.ply", {"unknown PLY type 'quaternion'"}},
    {"nan.ply", {"non-finite", "vertex 2"}},
    {"too_few_vertices.off", {"after 3 of 4 vertices"}},
    {"bad_header.off", {"bad_header.off:1", "OFF header"}},
    {"truncated.msh", {"truncated.msh"}},
  };
  for(const Bad_file& c : cases) {
    const std::string message = reading_error(c.file);
    ASSERT_FALSE(message.empty()) << c.file << " was accepted";
    for(const char* part : c.message_parts)
      EXPECT_NE(message.find(part), std::string::npos) << c.file << ": '" << part << "' not in: " << message;
  }
}

TEST(TaggedSurfaceIO, UnknownExtensionAndMissingFileAreInputErrors)
{
  EXPECT_THROW(SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/box.step"), SSM::Input_error);
  EXPECT_THROW(SSM::IO::read_tagged_surface<K>(data_dir + "/surfaces/no_such_file.stl"), SSM::Input_error);
}

TEST(TaggedSurfaceIO, ValidationOfSurfacesMadeInCode)
{
  Surface s;
  const auto wall = s.add_patch("wall");
  auto a = s.add_vertex({0, 0, 0}), b = s.add_vertex({1, 0, 0}), c = s.add_vertex({0, 1, 0}),
       d = s.add_vertex({0, 0, 1});
  s.add_face(a, c, b, wall);
  s.add_face(a, b, d, wall);
  s.add_face(b, c, d, wall);
  EXPECT_THROW(SSM::IO::internal::validate_tagged_surface(s, "three faces"), SSM::Input_error); // open
  s.add_face(a, d, c, wall);
  EXPECT_NO_THROW(SSM::IO::internal::validate_tagged_surface(s, "tetrahedron"));
  CGAL::Polygon_mesh_processing::reverse_face_orientations(s.mesh());
  try {
    SSM::IO::internal::validate_tagged_surface(s, "inverted tetrahedron");
    ADD_FAILURE() << "an inverted surface passed";
  } catch(const SSM::Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("point into the domain"), std::string::npos) << e.what();
  }
}
