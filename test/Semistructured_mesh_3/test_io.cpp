// Tests of the mesh writers (VTU, Gmsh, SU2, Medit) and of the Gmsh reader:
// exact round trips, outside readers (Gmsh's and meshio's Python modules) as
// judges of our vertex orders, files written by Gmsh and meshio, and malformed
// files, which must end in an Input_error naming the problem, never in a crash.
#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/IO/read_gmsh.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>

#include "io_test_support.h"

#include <gtest/gtest.h>

#ifdef CGAL_SSM3_USE_ZLIB
#include <zlib.h>
#endif

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <streambuf>
#include <string>
#include <tuple>
#include <vector>

#include <sys/wait.h>

namespace SSM = CGAL::Semistructured_mesh_3;
namespace SIO = CGAL::Semistructured_mesh_3::IO;
using Mesh = CGAL::Hybrid_mesh_3<>;
using Point = Mesh::Point_3;

using namespace io_test;

namespace {

// Test names and parameter values that print the same from build to build
// (ctest shows both), not as pointer values.
struct Format_pair
{
  const char* first;
  const char* second;
  friend void PrintTo(const Format_pair& p, std::ostream* os) { *os << p.first << ' ' << p.second; }
};
std::string name_of(const ::testing::TestParamInfo<SIO::Gmsh_version>& info)
{
  return info.param == SIO::Gmsh_version::v2_2 ? "v2_2" : "v4_1";
}
std::string identifier(std::string text)
{
  for(char& c : text)
    if(!std::isalnum(static_cast<unsigned char>(c)))
      c = '_';
  return text;
}
std::string name_of_pair(const ::testing::TestParamInfo<Format_pair>& info)
{
  return identifier(std::string(info.param.first) + "_" + info.param.second);
}
std::string name_of_text(const ::testing::TestParamInfo<const char*>& info)
{
  return identifier(info.param);
}


template <class Cells> std::multiset<std::vector<SSM::Vertex_index>> cell_set(const Cells& cells)
{
  std::multiset<std::vector<SSM::Vertex_index>> set;
  for(const auto& c : cells)
    set.insert(std::vector<SSM::Vertex_index>(c.vertices.begin(), c.vertices.end()));
  return set;
}

bool same_bits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// What a Gmsh file can hold of `expected`: everything but the cell regions and layers.
void expect_same_mesh(const Mesh& expected, const Mesh& read)
{
  ASSERT_EQ(read.number_of_vertices(), expected.number_of_vertices());
  for(std::size_t v = 0; v < expected.number_of_vertices(); ++v) {
    const Point &a = expected.point(SSM::Vertex_index(v)), &b = read.point(SSM::Vertex_index(v));
    EXPECT_TRUE(same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z()))
        << "vertex " << v << ": " << a << " read back as " << b;
  }
  EXPECT_EQ(cell_set(read.tetrahedra()), cell_set(expected.tetrahedra()));
  EXPECT_EQ(cell_set(read.pyramids()), cell_set(expected.pyramids()));
  EXPECT_EQ(cell_set(read.prisms()), cell_set(expected.prisms()));
  EXPECT_EQ(face_set(read, read.boundary_triangles()), face_set(expected, expected.boundary_triangles()));
  EXPECT_EQ(face_set(read, read.boundary_quadrilaterals()), face_set(expected, expected.boundary_quadrilaterals()));
  EXPECT_EQ(read.patch_names(), expected.patch_names());
  for(const auto& c : read.tetrahedra())
    EXPECT_EQ(c.region, SSM::Cell_region::interior);
  for(const auto& c : read.pyramids())
    EXPECT_EQ(c.region, SSM::Cell_region::transition);
  for(const auto& c : read.prisms()) {
    EXPECT_EQ(c.region, SSM::Cell_region::boundary_layer);
    EXPECT_EQ(c.layer, 0);
  }
}

Mesh read_gmsh_text(const std::string& text, const std::string& name = "<test>")
{
  std::istringstream is(text);
  Mesh mesh;
  SIO::read_gmsh(is, mesh, name);
  return mesh;
}


// Every volume cell of positive volume by the exact orientation predicate, in
// the Hybrid_mesh_3 convention (a prism by its three tetrahedra around (0,4)).
void expect_positive_cells(const Mesh& m)
{
  auto o = [&](SSM::Vertex_index a, SSM::Vertex_index b, SSM::Vertex_index c, SSM::Vertex_index d) {
    return CGAL::orientation(m.point(a), m.point(b), m.point(c), m.point(d));
  };
  for(const auto& t : m.tetrahedra())
    EXPECT_EQ(o(t.vertices[0], t.vertices[1], t.vertices[2], t.vertices[3]), CGAL::POSITIVE);
  for(const auto& p : m.pyramids()) {
    const auto& v = p.vertices;
    EXPECT_EQ(o(v[0], v[1], v[2], v[4]), CGAL::POSITIVE);
    EXPECT_EQ(o(v[0], v[2], v[3], v[4]), CGAL::POSITIVE);
  }
  for(const auto& p : m.prisms()) {
    const auto& v = p.vertices;
    EXPECT_EQ(o(v[0], v[1], v[2], v[5]), CGAL::POSITIVE);
    EXPECT_EQ(o(v[0], v[1], v[5], v[4]), CGAL::POSITIVE);
    EXPECT_EQ(o(v[0], v[4], v[5], v[3]), CGAL::POSITIVE);
  }
}


} // namespace

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
void PrintTo(Gmsh_version v, std::ostream* os)
{
  *os << (v == Gmsh_version::v2_2 ? "MSH 2.2" : "MSH 4.1");
}
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

// ---- round trips -------------------------------------------------------------

class GmshRoundTrip : public ::testing::TestWithParam<SIO::Gmsh_version>
{
};

TEST_P(GmshRoundTrip, StreamRoundTripIsExact)
{
  const Mesh mesh = make_mixed_mesh();
  expect_positive_cells(mesh);
  std::ostringstream os;
  SIO::write_gmsh(os, mesh, GetParam());
  expect_same_mesh(mesh, read_gmsh_text(os.str()));
}

namespace {

// A stream buffer that hands out a string a few bytes at a time and cannot seek (like a pipe):
// tellg() fails on a stream reading it.
class Unseekable_buffer : public std::streambuf
{
public:
  explicit Unseekable_buffer(std::string data) : data_(std::move(data)) {}

protected:
  int_type underflow() override
  {
    if(position_ >= data_.size())
      return traits_type::eof();
    const std::size_t n = (std::min)(std::size_t(7), data_.size() - position_);
    char* begin = &data_[position_];
    setg(begin, begin, begin + n);
    position_ += n;
    return traits_type::to_int_type(*begin);
  }

private:
  std::string data_;
  std::size_t position_ = 0;
};

} // namespace

// The reader takes what is left of the stream, whether the stream can tell its size or not.
TEST_P(GmshRoundTrip, StreamsThatCannotSeekOrStartLaterReadTheSame)
{
  const Mesh mesh = make_mixed_mesh();
  std::ostringstream os;
  SIO::write_gmsh(os, mesh, GetParam());
  {
    Unseekable_buffer buffer(os.str());
    std::istream is(&buffer);
    ASSERT_EQ(is.tellg(), std::streampos(-1));
    is.clear();
    Mesh read;
    SIO::read_gmsh(is, read, "pipe");
    expect_same_mesh(mesh, read);
  }
  {
    std::istringstream is("a prefix the caller has read\n" + os.str());
    std::string prefix;
    std::getline(is, prefix);
    Mesh read;
    SIO::read_gmsh(is, read, "after a prefix");
    expect_same_mesh(mesh, read);
  }
  {
    Unseekable_buffer buffer("");
    std::istream is(&buffer);
    Mesh read;
    EXPECT_THROW(SIO::read_gmsh(is, read, "empty pipe"), SSM::Input_error);
  }
}

TEST_P(GmshRoundTrip, FileRoundTripThroughWriteMesh)
{
  const Mesh mesh = make_mixed_mesh();
  SIO::Write_options options;
  options.gmsh_version = GetParam();
  const std::string file =
      output_dir + (GetParam() == SIO::Gmsh_version::v2_2 ? "/io_round_trip_2.2.MSH" : "/io_round_trip_4.1.msh");
  SIO::write_mesh(file, mesh, options);
  EXPECT_EQ(file_contents(file).substr(0, 19),
            GetParam() == SIO::Gmsh_version::v2_2 ? "$MeshFormat\n2.2 0 8" : "$MeshFormat\n4.1 0 8");
  expect_same_mesh(mesh, SIO::read_gmsh(file));
}

TEST_P(GmshRoundTrip, PatchesWithoutFacesKeepTheirIds)
{
  Mesh mesh = make_mixed_mesh();
  mesh.add_patch("unused wall");
  mesh.add_patch("outlet 2");
  std::ostringstream os;
  SIO::write_gmsh(os, mesh, GetParam());
  const Mesh read = read_gmsh_text(os.str());
  EXPECT_EQ(read.patch_names(), mesh.patch_names());
}

TEST_P(GmshRoundTrip, EmptyAndFacelessMeshesRoundTrip)
{
  const Mesh empty;
  std::ostringstream os;
  SIO::write_gmsh(os, empty, GetParam());
  const Mesh read = read_gmsh_text(os.str());
  EXPECT_EQ(read.number_of_vertices() + read.number_of_cells() + read.number_of_boundary_faces() +
                read.number_of_patches(),
            0u);
  // Cells only, no patch: the "fluid" physical volume still gets a tag no surface uses.
  Mesh cells_only;
  for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)})
    cells_only.add_vertex(p);
  cells_only.add_tetrahedron(0, 1, 2, 3);
  std::ostringstream os2;
  SIO::write_gmsh(os2, cells_only, GetParam());
  expect_same_mesh(cells_only, read_gmsh_text(os2.str()));
}

INSTANTIATE_TEST_SUITE_P(Versions, GmshRoundTrip, ::testing::Values(SIO::Gmsh_version::v4_1, SIO::Gmsh_version::v2_2),
                         name_of);

TEST(GmshReader, RenumbersSparseNodeTagsAndTurnsFacesOutward)
{
  // One tetrahedron; node tags 40, 7, 12, 3 in no order; its floor triangle
  // given inward (counterclockwise seen from the tetrahedron).
  const std::string text = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n40 0 0 0\n7 1 0 0\n12 0 1 0\n"
                           "3 0 0 1\n$EndNodes\n$Elements\n3\n1 15 2 0 1 40\n2 2 2 5 1 40 7 12\n"
                           "3 4 2 9 1 40 7 12 3\n$EndElements\n";
  const Mesh m = read_gmsh_text(text);
  ASSERT_EQ(m.number_of_vertices(), 4u);
  ASSERT_EQ(m.tetrahedra().size(), 1u);
  ASSERT_EQ(m.boundary_triangles().size(), 1u);
  EXPECT_EQ(m.point(m.tetrahedra()[0].vertices[1]), Point(1, 0, 0)); // node 7
  EXPECT_EQ(m.point(m.tetrahedra()[0].vertices[3]), Point(0, 0, 1)); // node 3
  const auto& f = m.boundary_triangles()[0].vertices;
  EXPECT_EQ(CGAL::orientation(m.point(f[0]), m.point(f[1]), m.point(f[2]), Point(0, 0, 1)), CGAL::NEGATIVE);
  EXPECT_EQ(m.patch_names(), std::vector<std::string>{"physical_5"});
  expect_positive_cells(m);
}

TEST(GmshReader, NamesUnnamedGroupsAfterTheirTags)
{
  // 4.1, no $PhysicalNames: surface 8 is in physical group 6, surface 9 in none.
  const std::string text = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 2 1\n"
                           "8 0 0 0 1 1 0 1 6 0\n9 0 0 0 1 0 1 0 0\n1 0 0 0 1 1 1 0 2 8 9\n$EndEntities\n"
                           "$Nodes\n2 4 1 4\n2 8 1 3\n1\n2\n3\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 1 0 1\n4\n0 0 1\n"
                           "$EndNodes\n$Elements\n3 3 1 3\n2 8 2 1\n1 1 3 2\n2 9 2 1\n2 1 2 4\n3 1 4 1\n3 1 2 3 4\n"
                           "$EndElements\n";
  const Mesh m = read_gmsh_text(text);
  EXPECT_EQ(m.patch_names(), (std::vector<std::string>{"physical_6", "surface_9"}));
  ASSERT_EQ(m.number_of_vertices(), 4u);
  EXPECT_EQ(m.point(2), Point(0, 1, 0)); // the parametric coordinates (u v) were skipped
  expect_positive_cells(m);
}

// gmsh writes the bounding box of a discrete entity (a classified STL's
// surfaces, their extruded layers) as -1.797693134862316e+308, the largest
// double rounded up to 16 digits, beyond the range of a double: the unused
// box is read, a coordinate that large is still refused.
TEST(GmshReader, ReadsTheBoundingBoxSentinelOfDiscreteEntities)
{
  const std::string big = "1.797693134862316e+308";
  const std::string box = "-" + big + " -" + big + " -" + big + " " + big + " " + big + " " + big;
  const auto file = [&](const std::string& x) {
    return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 2 1\n8 " + box + " 1 6 0\n9 " + box +
           " 0 0\n1 " + box + " 0 2 8 9\n$EndEntities\n$Nodes\n2 4 1 4\n2 8 1 3\n1\n2\n3\n0 0 0 0 0\n" + x +
           " 0 0 1 0\n0 1 0 0 1\n3 1 0 1\n4\n0 0 1\n$EndNodes\n$Elements\n3 3 1 3\n2 8 2 1\n1 1 3 2\n2 9 2 1\n2 1 2 "
           "4\n3 1 4 1\n3 1 2 3 4\n$EndElements\n";
  };
  const Mesh m = read_gmsh_text(file("1"));
  EXPECT_EQ(m.patch_names(), (std::vector<std::string>{"physical_6", "surface_9"}));
  ASSERT_EQ(m.tetrahedra().size(), 1u);
  expect_positive_cells(m);
  const std::string refused = input_error_of([&] { read_gmsh_text(file(big)); });
  EXPECT_NE(refused.find("(x coordinate) is out of range"), std::string::npos) << refused;
}

// ---- the other writers ---------------------------------------------------------

TEST(WriteMesh, DispatchesOnTheExtension)
{
  const Mesh mesh = make_mixed_mesh();
  const std::pair<const char*, const char*> cases[] = {{"io_dispatch.vtu", "<?xml"},
                                                       {"io_dispatch.MSH", "$MeshFormat\n4.1"},
                                                       {"io_dispatch.su2", "% Semistructured_mesh_3"},
                                                       {"io_dispatch.mesh", "MeshVersionFormatted 2"}};
  for(const auto& [name, start] : cases) {
    const std::string file = output_dir + "/" + name;
    std::remove(file.c_str());
    SIO::write_mesh(file, mesh);
    EXPECT_EQ(file_contents(file).substr(0, std::strlen(start)), start) << name;
  }
  const std::string unknown = input_error_of([&] { SIO::write_mesh(output_dir + "/io_mesh.xyz", mesh); });
  EXPECT_NE(unknown.find("'.xyz'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find(".vtu .msh .su2 .mesh"), std::string::npos) << unknown;
  // No extension: a folder, written as an OpenFOAM case (tested in test_write_OpenFOAM).
  SIO::write_mesh(output_dir + "/io_mesh", mesh);
  EXPECT_NE(file_contents(output_dir + "/io_mesh/constant/polyMesh/boundary").find("polyBoundaryMesh"), std::string::npos)
    << "no OpenFOAM case";
  const std::string missing_folder = output_dir + "/io_no_such_folder/mesh.vtu";
  const std::string unopenable = input_error_of([&] { SIO::write_mesh(missing_folder, mesh); });
  EXPECT_NE(unopenable.find(missing_folder), std::string::npos) << unopenable;
}

TEST(Writers, RefuseBrokenMeshesAndUnstorableNames)
{
  Mesh bad_patch = make_mixed_mesh();
  bad_patch.boundary_triangles()[3].patch = 99;
  Mesh bad_vertex = make_mixed_mesh();
  bad_vertex.prisms()[2].vertices[4] = SSM::Vertex_index(bad_vertex.number_of_vertices() + 5);
  Mesh bad_point = make_mixed_mesh();
  bad_point.point(7) = Point(std::nan(""), 0, 0);
  Mesh spaced = make_mixed_mesh();
  spaced.patch_names()[1] = "upper wall";
  Mesh quoted = make_mixed_mesh();
  quoted.patch_names()[1] = "the \"wall\"";
  std::ostringstream os;
  for(auto write : {+[](std::ostream&s, const Mesh&m) { SIO::write_VTU(s, m); },
                    +[](std::ostream&s, const Mesh&m) { SIO::write_gmsh(s, m); },
                    +[](std::ostream&s, const Mesh&m) { SIO::write_SU2(s, m); },
                    +[](std::ostream&s, const Mesh&m) { SIO::write_medit(s, m); }}) {
    EXPECT_NE(input_error_of([&] { write(os, bad_patch); }).find("boundary triangle 3 is on patch 99"),
              std::string::npos);
    EXPECT_NE(input_error_of([&] { write(os, bad_vertex); }).find("prism 2 uses vertex"), std::string::npos);
    EXPECT_NE(input_error_of([&] { write(os, bad_point); }).find("vertex 7 has a non-finite"), std::string::npos);
  }
  EXPECT_NE(input_error_of([&] { SIO::write_SU2(os, spaced); }).find("upper wall"), std::string::npos);
  EXPECT_NE(input_error_of([&] { SIO::write_gmsh(os, quoted); }).find("patch 1"), std::string::npos);
  // The names the other formats can store are written.
  SIO::write_gmsh(os, spaced);
  SIO::write_VTU(os, quoted);

  const Mesh mesh = make_mixed_mesh();
  SIO::Point_data short_data{"normal", 3, std::vector<double>(3 * mesh.number_of_vertices() - 1, 0.0)};
  EXPECT_NE(input_error_of([&] { SIO::write_VTU(os, mesh, {short_data}); }).find("'normal'"), std::string::npos);
  SIO::Point_data no_components{"height", 0, {}};
  EXPECT_NE(input_error_of([&] { SIO::write_VTU(os, mesh, {no_components}); }).find("'height'"), std::string::npos);
  // cell data: one value per cell and boundary face, finite, not under a name the writer uses
  const std::size_t elements = mesh.number_of_cells() + mesh.number_of_boundary_faces();
  SIO::Cell_data short_cells{"coverage", 1, std::vector<double>(elements - 1, 1.0)};
  EXPECT_NE(input_error_of([&] { SIO::write_VTU(os, mesh, {}, {short_cells}); }).find("'coverage'"),
            std::string::npos);
  SIO::Cell_data nan_cells{"coverage", 1, std::vector<double>(elements, 1.0)};
  nan_cells.values[2] = std::nan("");
  EXPECT_NE(input_error_of([&] { SIO::write_VTU(os, mesh, {}, {nan_cells}); }).find("cell 2"), std::string::npos);
  SIO::Cell_data taken{"patch", 1, std::vector<double>(elements, 1.0)};
  EXPECT_NE(input_error_of([&] { SIO::write_VTU(os, mesh, {}, {taken}); }).find("'patch'"), std::string::npos);
}

TEST(Writers, VtuCellDataFollowsTheCellOrder)
{
  const Mesh mesh = make_mixed_mesh();
  // each element's value: its rank in the writer's order (cells by type, then the faces)
  const std::size_t elements = mesh.number_of_cells() + mesh.number_of_boundary_faces();
  SIO::Cell_data rank{"rank", 1, {}};
  for(std::size_t e = 0; e < elements; ++e)
    rank.values.push_back(double(e));
  std::ostringstream os;
  SIO::write_VTU(os, mesh, {}, {rank});
  const std::string text = os.str();
  const std::size_t at = text.find("Name=\"rank\"");
  ASSERT_NE(at, std::string::npos);
  ASSERT_LT(at, text.find("</CellData>"));
  std::istringstream values(text.substr(text.find('>', at) + 1));
  for(std::size_t e = 0; e < elements; ++e) {
    double v = -1;
    values >> v;
    EXPECT_EQ(v, double(e));
  }
  std::string end;
  values >> end;
  EXPECT_EQ(end.substr(0, 12), "</DataArray>");
}

TEST(Writers, StreamFailureIsAnInputError)
{
  std::ostringstream os;
  os.setstate(std::ios::badbit);
  EXPECT_THROW(SIO::write_gmsh(os, make_mixed_mesh()), SSM::Input_error);
  EXPECT_THROW(SIO::write_VTU(os, make_mixed_mesh()), SSM::Input_error);
}

// ---- outside readers --------------------------------------------------------

class GmshReadsOurFiles : public ::testing::TestWithParam<SIO::Gmsh_version>
{
};

TEST_P(GmshReadsOurFiles, CountsNamesAndPositiveJacobians)
{
  SKIP_WITHOUT_PYTHON();
  const Mesh mesh = make_mixed_mesh();
  const bool v22 = GetParam() == SIO::Gmsh_version::v2_2;
  const std::string file = output_dir + (v22 ? "/io_for_gmsh_2.2.msh" : "/io_for_gmsh_4.1.msh");
  SIO::write_gmsh(file, mesh, GetParam());
  RUN_OR_SKIP(out, "read_with_gmsh.py", "\"" + file + "\"", v22 ? "gmsh_reads_2.2" : "gmsh_reads_4.1");
  const auto counts = facts(out, "count");
  EXPECT_EQ(count_of(counts, "4"), std::to_string(mesh.tetrahedra().size()));
  EXPECT_EQ(count_of(counts, "7"), std::to_string(mesh.pyramids().size()));
  EXPECT_EQ(count_of(counts, "6"), std::to_string(mesh.prisms().size()));
  EXPECT_EQ(count_of(counts, "2"), std::to_string(mesh.boundary_triangles().size()));
  EXPECT_EQ(count_of(counts, "3"), std::to_string(mesh.boundary_quadrilaterals().size()));
  const auto jacobians = facts(out, "min_jacobian");
  for(const char* type : {"4", "6", "7"}) {
    ASSERT_TRUE(jacobians.count(type)) << "no Jacobian for type " << type << ":\n" << out.text;
    EXPECT_GT(std::stod(jacobians.at(type)), 0.0) << "element type " << type << " is inverted for Gmsh";
  }
  const auto physicals = facts(out, "physical");
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p)
    EXPECT_EQ(physicals.count("2 " + std::to_string(p + 1)) ? physicals.at("2 " + std::to_string(p + 1)) : "",
              mesh.patch_names()[p]);
  EXPECT_EQ(physicals.at("3 " + std::to_string(mesh.number_of_patches() + 1)), "fluid");
}

INSTANTIATE_TEST_SUITE_P(Versions, GmshReadsOurFiles,
                         ::testing::Values(SIO::Gmsh_version::v4_1, SIO::Gmsh_version::v2_2), name_of);

class MeshioReadsOurFiles : public ::testing::TestWithParam<Format_pair>
{
};

TEST_P(MeshioReadsOurFiles, CountsAndPositiveVolumes)
{
  SKIP_WITHOUT_PYTHON();
  const auto [extension, format_asked] = GetParam();
  const Mesh mesh = make_mixed_mesh();
  const std::string file = output_dir + "/io_for_meshio_" + format_asked + "." + extension;
  SIO::Write_options options;
  // "vtu_binary": the arrays as bytes in an AppendedData block, read by meshio's vtu reader; "vtu_compressed":
  // the same compressed with zlib
  const bool binary = std::string(format_asked) == "vtu_binary", compressed = std::string(format_asked) == "vtu_compressed";
  const std::string format = binary || compressed ? "vtu" : format_asked;
  if(compressed && !SIO::vtu_compression_support())
    GTEST_SKIP() << "built without zlib: no compressed VTU";
  if(binary)
    options.vtu_encoding = SIO::VTU_encoding::binary;
  if(compressed)
    options.vtu_encoding = SIO::VTU_encoding::compressed;
  std::vector<double> heights;
  for(const auto& p : mesh.points())
    heights.push_back(p.z());
  options.point_data.push_back({"height", 1, heights});
  SIO::write_mesh(file, mesh, options);
  if(binary || compressed) {
    ASSERT_NE(file_contents(file).find("format=\"appended\""), std::string::npos);
  }
  ASSERT_EQ(file_contents(file).find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos, compressed);
  RUN_OR_SKIP(out, "read_with_meshio.py", "\"" + file + "\" " + format,
              std::string("meshio_reads_") + format_asked);
  const auto counts = facts(out, "count");
  EXPECT_EQ(count_of(counts, "tetra"), std::to_string(mesh.tetrahedra().size()));
  EXPECT_EQ(count_of(counts, "pyramid"), std::to_string(mesh.pyramids().size()));
  EXPECT_EQ(count_of(counts, "wedge"), std::to_string(mesh.prisms().size()));
  EXPECT_EQ(count_of(counts, "triangle"), std::to_string(mesh.boundary_triangles().size()));
  EXPECT_EQ(count_of(counts, "quad"), std::to_string(mesh.boundary_quadrilaterals().size()));
  const auto volumes = facts(out, "min_volume");
  for(const char* type : {"tetra", "pyramid", "wedge"}) {
    ASSERT_TRUE(volumes.count(type)) << out.text;
    EXPECT_GT(std::stod(volumes.at(type)), 0.0) << type << " cells are inverted in " << extension;
  }
  const auto total = facts(out, "total_volume");
  ASSERT_TRUE(total.count(""));
  EXPECT_NEAR(std::stod(total.at("")), domain_volume(), 1e-12 * domain_volume());
  if(std::string(extension) == "vtu") {
    std::set<std::string> fields, cell_data;
    for(const auto& w : out.lines) {
      if(w[0] == "field" && w.size() == 2)
        fields.insert(w[1]);
      if(w[0] == "cell_data" && w.size() == 2)
        cell_data.insert(w[1]);
    }
    EXPECT_EQ(fields, std::set<std::string>(mesh.patch_names().begin(), mesh.patch_names().end()));
    EXPECT_EQ(cell_data, (std::set<std::string>{"patch", "region", "layer", "dimension"}));
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshioReadsOurFiles,
                         ::testing::Values(Format_pair{"vtu", "vtu"}, Format_pair{"vtu", "vtu_binary"},
                                           Format_pair{"vtu", "vtu_compressed"},
                                           Format_pair{"su2", "su2"},
                                           Format_pair{"mesh", "medit"}, Format_pair{"msh", "gmsh"}),
                         name_of_pair);

// ---- files written by others -------------------------------------------------

namespace {

// Checks a mesh of the Gmsh-made unit cube: named patches, every cell type,
// positive cells, every boundary face pointing out of the (convex) cube.
void expect_gmsh_hybrid_box(const Mesh& m, const std::string& file)
{
  SCOPED_TRACE(file);
  EXPECT_EQ(m.patch_names(), (std::vector<std::string>{"wall", "top", "sides"}));
  EXPECT_GT(m.tetrahedra().size(), 0u);
  EXPECT_GT(m.pyramids().size(), 0u);
  EXPECT_GT(m.prisms().size(), 0u);
  EXPECT_GT(m.boundary_quadrilaterals().size(), 0u);
  expect_positive_cells(m);
  const Point centre(0.5, 0.5, 0.5);
  std::map<std::string, int> faces;
  for(const auto& f : m.boundary_triangles()) {
    EXPECT_EQ(CGAL::orientation(m.point(f.vertices[0]), m.point(f.vertices[1]), m.point(f.vertices[2]), centre),
              CGAL::NEGATIVE);
    ++faces[m.patch_name(f.patch)];
  }
  for(const auto& f : m.boundary_quadrilaterals()) {
    EXPECT_EQ(CGAL::orientation(m.point(f.vertices[0]), m.point(f.vertices[1]), m.point(f.vertices[2]), centre),
              CGAL::NEGATIVE);
    ++faces[m.patch_name(f.patch)];
  }
  EXPECT_GT(faces["wall"], 0);
  EXPECT_GT(faces["top"], 0);
  EXPECT_GT(faces["sides"], 0);
}

// Same cells and faces; coordinates equal up to the digits Gmsh prints in ASCII (%.16g).
void expect_same_up_to_ascii_digits(const Mesh& a, const Mesh& b)
{
  ASSERT_EQ(a.number_of_vertices(), b.number_of_vertices());
  for(std::size_t v = 0; v < a.number_of_vertices(); ++v)
    EXPECT_LE(CGAL::squared_distance(a.point(SSM::Vertex_index(v)), b.point(SSM::Vertex_index(v))), 1e-28);
  EXPECT_EQ(cell_set(a.tetrahedra()), cell_set(b.tetrahedra()));
  EXPECT_EQ(cell_set(a.pyramids()), cell_set(b.pyramids()));
  EXPECT_EQ(cell_set(a.prisms()), cell_set(b.prisms()));
  EXPECT_EQ(face_set(a, a.boundary_triangles()), face_set(b, b.boundary_triangles()));
  EXPECT_EQ(face_set(a, a.boundary_quadrilaterals()), face_set(b, b.boundary_quadrilaterals()));
}

} // namespace

TEST(GmshReader, ReadsCommittedGmshFiles)
{
  const std::string dir = data_dir + "/meshes/";
  const Mesh ascii_41 = SIO::read_gmsh(dir + "gmsh_hybrid_box_4.1.msh");
  const Mesh binary_41 = SIO::read_gmsh(dir + "gmsh_hybrid_box_4.1_binary.msh");
  const Mesh ascii_22 = SIO::read_gmsh(dir + "gmsh_hybrid_box_2.2.msh");
  const Mesh binary_22 = SIO::read_gmsh(dir + "gmsh_hybrid_box_2.2_binary.msh");
  expect_gmsh_hybrid_box(ascii_41, "4.1 ASCII");
  expect_gmsh_hybrid_box(binary_41, "4.1 binary");
  expect_gmsh_hybrid_box(ascii_22, "2.2 ASCII");
  expect_gmsh_hybrid_box(binary_22, "2.2 binary");
  expect_same_up_to_ascii_digits(ascii_41, binary_41);
  expect_same_up_to_ascii_digits(ascii_22, binary_22);
  EXPECT_EQ(binary_41.tetrahedra().size(), binary_22.tetrahedra().size());
}

class GmshWrites : public ::testing::TestWithParam<const char*>
{
};

TEST_P(GmshWrites, OurReaderSeesWhatGmshSees)
{
  SKIP_WITHOUT_PYTHON();
  std::string arguments = GetParam(), tag = arguments;
  for(char& c : tag)
    if(c == ' ' || c == '=')
      c = '_';
  const std::string file = output_dir + "/io_gmsh_made_" + tag + ".msh";
  std::remove(file.c_str());
  RUN_OR_SKIP(made, "make_gmsh_hybrid_box.py", "\"" + file + "\" " + arguments, "gmsh_makes_" + tag);
  RUN_OR_SKIP(seen, "read_with_gmsh.py", "\"" + file + "\"", "gmsh_reads_made_" + tag);
  const Mesh m = SIO::read_gmsh(file);
  const auto counts = facts(seen, "count");
  EXPECT_EQ(count_of(counts, "4"), std::to_string(m.tetrahedra().size()));
  EXPECT_EQ(count_of(counts, "7"), std::to_string(m.pyramids().size()));
  EXPECT_EQ(count_of(counts, "6"), std::to_string(m.prisms().size()));
  EXPECT_EQ(count_of(counts, "2"), std::to_string(m.boundary_triangles().size()));
  EXPECT_EQ(count_of(counts, "3"), std::to_string(m.boundary_quadrilaterals().size()));
  expect_positive_cells(m);
  if(arguments.find("SaveAll") == std::string::npos)
    expect_gmsh_hybrid_box(m, file);
  else
    // every entity saved: the unnamed ones become "surface_<tag>" patches
    EXPECT_GT(std::count_if(m.patch_names().begin(), m.patch_names().end(),
                            [](const std::string& n) { return n.rfind("surface_", 0) == 0; }),
              0);
}

INSTANTIATE_TEST_SUITE_P(Options, GmshWrites,
                         ::testing::Values("4.1 0", "4.1 1", "2.2 0", "2.2 1", "4.1 0 SaveParametric=1",
                                           "4.1 1 SaveParametric=1", "4.1 1 SaveAll=1", "2.2 0 SaveAll=1"),
                         name_of_text);

class MeshioWrites : public ::testing::TestWithParam<Format_pair>
{
};

TEST_P(MeshioWrites, OurReaderReadsMeshioFiles)
{
  SKIP_WITHOUT_PYTHON();
  const auto [format, binary] = GetParam();
  const Mesh mesh = make_mixed_mesh();
  const std::string tag = std::string(format) + "_" + binary;
  const std::string vtu = output_dir + "/io_for_meshio_" + tag + ".vtu";
  SIO::write_VTU(vtu, mesh);
  const std::string file = output_dir + "/io_meshio_made_" + tag + ".msh";
  RUN_OR_SKIP(out, "convert_with_meshio.py", "\"" + vtu + "\" \"" + file + "\" " + format + " " + binary,
              "meshio_makes_" + tag);
  const Mesh m = SIO::read_gmsh(file);
  EXPECT_EQ(cell_set(m.tetrahedra()), cell_set(mesh.tetrahedra()));
  EXPECT_EQ(cell_set(m.pyramids()), cell_set(mesh.pyramids()));
  EXPECT_EQ(cell_set(m.prisms()), cell_set(mesh.prisms()));
  if(std::string(format) == "gmsh22") {
    EXPECT_EQ(face_set(m, m.boundary_triangles()), face_set(mesh, mesh.boundary_triangles()));
    EXPECT_EQ(face_set(m, m.boundary_quadrilaterals()), face_set(mesh, mesh.boundary_quadrilaterals()));
  } else {
    // meshio's MSH 4.1 writer lists no surface entity in $Entities, so the
    // faces lose their physical group: they come back on "surface_<entity>".
    EXPECT_EQ(cell_set(m.boundary_triangles()), cell_set(mesh.boundary_triangles()));
    EXPECT_EQ(cell_set(m.boundary_quadrilaterals()), cell_set(mesh.boundary_quadrilaterals()));
  }
  expect_positive_cells(m);
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshioWrites,
                         ::testing::Values(Format_pair{"gmsh", "0"}, Format_pair{"gmsh", "1"},
                                           Format_pair{"gmsh22", "0"}, Format_pair{"gmsh22", "1"}),
                         name_of_pair);

// ---- malformed files ------------------------------------------------------------

TEST(GmshReader, MalformedFilesNameTheProblem)
{
  const std::map<std::string, std::string> expected = {
      {"bad_number.msh", "'1.5x' is not a valid x coordinate"},
      {"big_data_size.msh", "data size 4 is not supported"},
      {"duplicate_node_tag.msh", "node tag 2 is defined twice"},
      {"empty.msh", "empty file"},
      {"garbage_header.msh", "not a Gmsh mesh"},
      {"hexahedron.msh", "8-node hexahedron"},
      {"infinite_coordinate.msh", "'1e999' (y coordinate) is out of range"},
      {"missing_elements.msh", "no $Elements section"},
      {"missing_node.msh", "uses node 9, which is not in $Nodes"},
      {"missing_nodes.msh", "$Elements comes before $Nodes"},
      {"nan_coordinate.msh", "node 3 has a non-finite coordinate"},
      {"negative_count.msh", "'-1' is not a valid number of physical names"},
      {"second_order_tetrahedron.msh", "10-node second-order tetrahedron"},
      {"stray_end.msh", "$EndNodes closes no open section"},
      {"truncated.msh", "the file ends where"},
      {"truncated_2.2.msh", "the section holds 2 elements but announces 3"},
      {"unclosed_section.msh", "$Comments is not closed by $EndComments"},
      {"unknown_element_type.msh", "unknown element type 99"},
      {"unsupported_version.msh", "unsupported MSH version '3.0'"},
      {"unterminated_name.msh", "no closing double quote"},
      {"version_4_0.msh", "MSH 4.0 is not supported"},
      {"wrong_element_count.msh", "announces 3 elements but the blocks hold 2"},
      {"wrong_end_marker.msh", "expected $EndNodes but found '$EndNode'"},
      {"wrong_node_count.msh", "announces 5 nodes but the blocks hold 4"},
  };
  for(const auto& [name, substring] : expected) {
    const std::string file = data_dir + "/bad_msh/" + name;
    const std::string message = input_error_of([&] { SIO::read_gmsh(file); });
    EXPECT_NE(message.find(substring), std::string::npos) << name << ": " << message;
    EXPECT_NE(message.find(name), std::string::npos) << name << ": the message does not name the file";
  }
  // A line number where there is one to give.
  EXPECT_NE(input_error_of([&] { SIO::read_gmsh(data_dir + "/bad_msh/missing_node.msh"); }).find("line 30"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { SIO::read_gmsh(data_dir + "/no_such_file.msh"); }).find("cannot open"),
            std::string::npos);
  // The tiny file the bad ones are made from is fine.
  const Mesh tiny = SIO::read_gmsh(data_dir + "/meshes/tiny_tetrahedron_4.1.msh");
  EXPECT_EQ(tiny.tetrahedra().size(), 1u);
  EXPECT_EQ(tiny.patch_names(), std::vector<std::string>{"wall"});
}

TEST(GmshReader, BinaryDefectsAreNamed)
{
  const std::string binary = file_contents(data_dir + "/meshes/gmsh_hybrid_box_4.1_binary.msh");
  const std::size_t marker = binary.find("4.1 1 8\n") + 8;
  std::string big_endian = binary;
  const std::int32_t swapped = 0x01000000;
  std::memcpy(&big_endian[marker], &swapped, 4);
  EXPECT_NE(input_error_of([&] { read_gmsh_text(big_endian); }).find("big-endian"), std::string::npos);

  const std::size_t nodes = binary.find("$Nodes\n") + 7;
  std::string cut = binary.substr(0, nodes + 100);
  const std::string message = input_error_of([&] { read_gmsh_text(cut); });
  EXPECT_NE(message.find("the file ends inside binary data"), std::string::npos) << message;
  EXPECT_NE(message.find("$Nodes"), std::string::npos) << message;
  EXPECT_NE(message.find("byte"), std::string::npos) << message;
}

// Cut valid files at many places: each piece must be refused with an
// Input_error (no crash, no read past the end: this test runs under ASan).
TEST(GmshReader, TruncatedFilesAreRefusedCleanly)
{
  std::ostringstream ours_41, ours_22;
  SIO::write_gmsh(ours_41, make_mixed_mesh(), SIO::Gmsh_version::v4_1);
  SIO::write_gmsh(ours_22, make_mixed_mesh(), SIO::Gmsh_version::v2_2);
  const std::string files[] = {ours_41.str(), ours_22.str(),
                               file_contents(data_dir + "/meshes/gmsh_hybrid_box_4.1_binary.msh"),
                               file_contents(data_dir + "/meshes/gmsh_hybrid_box_2.2_binary.msh"),
                               file_contents(data_dir + "/meshes/gmsh_hybrid_box_4.1.msh")};
  for(const std::string& file : files) {
    ASSERT_GT(file.size(), 1000u);
    const std::size_t complete = file.rfind("$EndElements") + std::strlen("$EndElements");
    std::vector<std::size_t> cuts;
    for(std::size_t c = 0; c < 400; ++c)
      cuts.push_back(c);
    for(std::size_t c = 400; c < complete; c += std::max<std::size_t>(1, complete / 400))
      cuts.push_back(c);
    for(std::size_t c = complete - 30; c < complete; ++c)
      cuts.push_back(c);
    for(std::size_t c : cuts) {
      try {
        read_gmsh_text(file.substr(0, c));
        ADD_FAILURE() << "a file cut at byte " << c << " of " << file.size() << " was accepted";
      } catch(const SSM::Input_error&) {
      }
    }
    EXPECT_NO_THROW(read_gmsh_text(file.substr(0, complete)));
  }
}

// Overwrite bytes of valid files at random (a fixed seed): the reader either
// reads the result or refuses it with an Input_error, never anything else.
TEST(GmshReader, CorruptedBytesNeverCrash)
{
  const std::string files[] = {file_contents(data_dir + "/meshes/gmsh_hybrid_box_4.1_binary.msh"),
                               file_contents(data_dir + "/meshes/gmsh_hybrid_box_2.2_binary.msh"),
                               file_contents(data_dir + "/meshes/gmsh_hybrid_box_4.1.msh")};
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 33;
  };
  int refused = 0, read = 0;
  for(const std::string& file : files)
    for(int trial = 0; trial < 300; ++trial) {
      std::string corrupt = file;
      const int bytes = 1 + int(next() % 4);
      for(int b = 0; b < bytes; ++b)
        corrupt[next() % corrupt.size()] = char(next() % 256);
      try {
        read_gmsh_text(corrupt);
        ++read;
      } catch(const SSM::Input_error&) {
        ++refused;
      } catch(const std::exception& e) {
        ADD_FAILURE() << "trial " << trial << ": not an Input_error: " << e.what();
      }
    }
  EXPECT_GT(refused, 0);
  EXPECT_EQ(refused + read, 900);
}

TEST(Writers, VtuTurnsBinaryAboveTheSizeAsked)
{
  const Mesh mesh = make_mixed_mesh();
  const std::size_t elements = mesh.number_of_cells() + mesh.number_of_boundary_faces();
  const std::string file = output_dir + "/io_threshold.vtu";
  SIO::Write_options options;
  SIO::write_mesh(file, mesh, options); // far below the default threshold: text
  EXPECT_NE(file_contents(file).find("format=\"ascii\""), std::string::npos);
  EXPECT_EQ(file_contents(file).find("AppendedData"), std::string::npos);
  options.vtu_binary_above = elements - 1;
  SIO::write_mesh(file, mesh, options);
  const std::string binary = file_contents(file);
  EXPECT_NE(binary.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(binary.find("<AppendedData encoding=\"base64\">"), std::string::npos);
  EXPECT_EQ(binary.find("format=\"ascii\">\n"), std::string::npos) << "only the field data stays text";
  EXPECT_EQ(binary.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos, SIO::vtu_compression_support())
    << "compressed where the build has zlib";
  options.vtu_encoding = SIO::VTU_encoding::ascii; // asked: text whatever the size
  SIO::write_mesh(file, mesh, options);
  EXPECT_EQ(file_contents(file).find("AppendedData"), std::string::npos);
  // the appended block holds per array, in base64, its byte count then its bytes: the points come back exactly
  std::ostringstream os;
  SIO::write_VTU(os, mesh, {}, {}, SIO::VTU_encoding::binary);
  const std::string text = os.str();
  const std::size_t points = text.find("<Points>");
  ASSERT_NE(points, std::string::npos);
  const std::size_t offset_at = text.find("offset=\"", points) + 8;
  const std::size_t offset = std::stoul(text.substr(offset_at));
  const std::size_t start = text.find("_", text.find("<AppendedData")) + 1 + offset;
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes; // decoded up to the first padding or the end of the block
  unsigned group = 0;
  int bits = 0;
  for(std::size_t i = start; i < text.size() && alphabet.find(text[i]) != std::string::npos; ++i) {
    group = (group << 6) | unsigned(alphabet.find(text[i]));
    bits += 6;
    if(bits >= 8) {
      bits -= 8;
      bytes.push_back(char((group >> bits) & 0xFF));
    }
    if(bytes.size() >= sizeof(std::uint64_t) + 3 * sizeof(double) * mesh.number_of_vertices())
      break;
  }
  std::uint64_t count = 0;
  ASSERT_GE(bytes.size(), sizeof count);
  std::memcpy(&count, bytes.data(), sizeof count);
  ASSERT_EQ(count, 3 * sizeof(double) * mesh.number_of_vertices());
  ASSERT_EQ(bytes.size(), sizeof count + count);
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v) {
    double xyz[3];
    std::memcpy(xyz, bytes.data() + sizeof count + 3 * sizeof(double) * v, sizeof xyz);
    EXPECT_EQ(Point(xyz[0], xyz[1], xyz[2]), mesh.point(SSM::Vertex_index(v))) << "vertex " << v;
  }
}

#ifdef CGAL_SSM3_USE_ZLIB
TEST(Writers, CompressedVtuHoldsThePointsExactlyInVtkBlocks)
{
  // a mesh big enough for several blocks of 64 KiB in its points
  SSM::Layered_box_options box;
  box.cells_x = 40;
  box.cells_y = 20;
  box.cells_z = 10;
  const Mesh mesh = SSM::make_layered_box_mesh(box);
  std::ostringstream os;
  SIO::write_VTU(os, mesh, {}, {}, SIO::VTU_encoding::compressed);
  const std::string text = os.str();
  ASSERT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  const std::size_t points = text.find("<Points>");
  ASSERT_NE(points, std::string::npos);
  const std::size_t offset = std::stoul(text.substr(text.find("offset=\"", points) + 8));
  const std::size_t start = text.find("_", text.find("<AppendedData")) + 1 + offset;
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  // `length` characters of base64 from `at` (their padding included), decoded
  const auto decode = [&](std::size_t at, std::size_t length) {
    std::string bytes;
    unsigned group = 0;
    int bits = 0;
    for(std::size_t i = at; i < at + length && text[i] != '='; ++i) {
      group = (group << 6) | unsigned(alphabet.find(text[i]));
      bits += 6;
      if(bits >= 8) {
        bits -= 8;
        bytes.push_back(char((group >> bits) & 0xFF));
      }
    }
    return bytes;
  };
  const auto chars = [](std::size_t bytes) { return 4 * ((bytes + 2) / 3); };
  // the header: number of blocks, block size, last block's size, then each block's compressed size
  std::uint64_t first[3];
  const std::string first_bytes = decode(start, 32);
  ASSERT_EQ(first_bytes.size(), sizeof first);
  std::memcpy(first, first_bytes.data(), sizeof first);
  const std::size_t blocks = std::size_t(first[0]);
  const std::size_t raw_size = 3 * sizeof(double) * mesh.number_of_vertices();
  ASSERT_GT(blocks, 1u) << "the points fill several blocks";
  ASSERT_EQ(first[1], 65536u);
  EXPECT_EQ((blocks - 1) * first[1] + first[2], raw_size);
  const std::size_t header_chars = chars((3 + blocks) * sizeof(std::uint64_t));
  std::vector<std::uint64_t> header(3 + blocks);
  const std::string header_bytes = decode(start, header_chars);
  ASSERT_EQ(header_bytes.size(), header.size() * sizeof(std::uint64_t));
  std::memcpy(header.data(), header_bytes.data(), header_bytes.size());
  std::size_t compressed_size = 0;
  for(std::size_t b = 0; b < blocks; ++b)
    compressed_size += std::size_t(header[3 + b]);
  const std::string data = decode(start + header_chars, chars(compressed_size));
  ASSERT_EQ(data.size(), compressed_size);
  EXPECT_LT(compressed_size, raw_size) << "compression makes the points smaller";
  std::string raw;
  std::size_t at = 0;
  for(std::size_t b = 0; b < blocks; ++b) {
    std::vector<unsigned char> block(std::size_t(b + 1 == blocks ? first[2] : first[1]));
    uLongf length = uLongf(block.size());
    ASSERT_EQ(uncompress(block.data(), &length, reinterpret_cast<const Bytef*>(data.data() + at), uLong(header[3 + b])),
              Z_OK);
    ASSERT_EQ(std::size_t(length), block.size());
    raw.append(reinterpret_cast<const char*>(block.data()), block.size());
    at += std::size_t(header[3 + b]);
  }
  ASSERT_EQ(raw.size(), raw_size);
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v) {
    double xyz[3];
    std::memcpy(xyz, raw.data() + 3 * sizeof(double) * v, sizeof xyz);
    EXPECT_EQ(Point(xyz[0], xyz[1], xyz[2]), mesh.point(SSM::Vertex_index(v))) << "vertex " << v;
  }
}
#endif

