// Tests of the CGNS writer: the CGNS library and, independently, an HDF5
// reader (h5py) read our files back (cells by type, positive in CGNS's vertex
// order, the domain's volume, a section, a boundary condition and a family
// per patch; cgnscheck passes them), and names CGNS cannot hold are refused.
#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>

#include "io_test_support.h"

#include <gtest/gtest.h>

#ifdef CGAL_SSM3_USE_CGNS
#include <cgnslib.h>
#endif

#include <array>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace SIO = CGAL::Semistructured_mesh_3::IO;
using namespace io_test;

// ---- CGNS ---------------------------------------------------------------------
#ifdef CGAL_SSM3_USE_CGNS
namespace {

/// Signed volume of the tetrahedron (a, b, c, d): positive when (a, b, c) is counterclockwise seen from d.
double signed_volume(const Point& a, const Point& b, const Point& c, const Point& d)
{
  return CGAL::to_double(CGAL::determinant(b - a, c - a, d - a)) / 6;
}

/// The volume of a cell read back from CGNS, in the CGNS (SIDS) vertex order, split into tetrahedra that are
/// all positive for a valid cell in that order; `all_positive` is cleared if one is not.
double cgns_cell_volume(CGNS_ENUMT(ElementType_t) type, const std::vector<Point>& p, bool& all_positive)
{
  std::vector<std::array<int, 4>> tets;
  if(type == CGNS_ENUMV(TETRA_4))
    tets = {{{0, 1, 2, 3}}};
  else if(type == CGNS_ENUMV(PYRA_5))
    tets = {{{0, 1, 2, 4}}, {{0, 2, 3, 4}}};
  else
    tets = {{{0, 1, 2, 3}}, {{1, 2, 3, 4}}, {{2, 3, 4, 5}}}; // PENTA_6: bottom (0,1,2) counterclockwise seen from the top
  double volume = 0;
  for(const auto& t : tets) {
    const double v = signed_volume(p[std::size_t(t[0])], p[std::size_t(t[1])], p[std::size_t(t[2])], p[std::size_t(t[3])]);
    all_positive = all_positive && v > 0;
    volume += v;
  }
  return volume;
}

} // namespace

TEST(Cgns, ACgnsReaderFindsTheCellsThePatchesAndTheVolume)
{
  const Mesh mesh = make_mixed_mesh();
  const std::string file = output_dir + "/io_mixed.cgns";
  std::remove(file.c_str());
  SIO::write_mesh(file, mesh);
  // read back with the CGNS library
  int fn = -1;
  ASSERT_EQ(cg_open(file.c_str(), CG_MODE_READ, &fn), CG_OK) << cg_get_error();
  int bases = 0, zones = 0, sections = 0, bocos = 0;
  ASSERT_EQ(cg_nbases(fn, &bases), CG_OK);
  ASSERT_EQ(bases, 1);
  ASSERT_EQ(cg_nzones(fn, 1, &zones), CG_OK);
  ASSERT_EQ(zones, 1);
  char name[33];
  cgsize_t size[3];
  ASSERT_EQ(cg_zone_read(fn, 1, 1, name, size), CG_OK);
  EXPECT_EQ(std::size_t(size[0]), mesh.number_of_vertices());
  EXPECT_EQ(std::size_t(size[1]), mesh.number_of_cells());
  // the coordinates, exactly
  std::vector<double> xyz[3];
  const char* axes[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for(int a = 0; a < 3; ++a) {
    xyz[a].resize(mesh.number_of_vertices());
    cgsize_t first = 1, last = size[0];
    ASSERT_EQ(cg_coord_read(fn, 1, 1, axes[a], CGNS_ENUMV(RealDouble), &first, &last, xyz[a].data()), CG_OK);
  }
  for(std::size_t v = 0; v < mesh.number_of_vertices(); ++v)
    EXPECT_EQ(Point(xyz[0][v], xyz[1][v], xyz[2][v]), mesh.point(SSM::Vertex_index(v))) << "vertex " << v;
  // the sections: the cells by type, every one positive in CGNS's order, the domain's volume; the faces by patch
  ASSERT_EQ(cg_nsections(fn, 1, 1, &sections), CG_OK);
  std::map<int, std::size_t> cells_of_type;
  std::map<std::string, std::size_t> faces_of_section;
  std::map<std::string, std::pair<cgsize_t, cgsize_t>> range_of_section;
  double volume = 0;
  bool all_positive = true;
  std::size_t mixed_sections = 0;
  std::multiset<std::pair<std::vector<SSM::Vertex_index>, std::string>> faces_read;
  for(int s = 1; s <= sections; ++s) {
    CGNS_ENUMT(ElementType_t) type;
    cgsize_t start = 0, end = 0, data_size = 0;
    int boundary = 0, parent = 0;
    ASSERT_EQ(cg_section_read(fn, 1, 1, s, name, &type, &start, &end, &boundary, &parent), CG_OK);
    const std::size_t count = std::size_t(end - start + 1);
    ASSERT_EQ(cg_ElementDataSize(fn, 1, 1, s, &data_size), CG_OK);
    std::vector<cgsize_t> connectivity(static_cast<std::size_t>(data_size)), offsets(count + 1);
    if(type == CGNS_ENUMV(MIXED))
      ASSERT_EQ(cg_poly_elements_read(fn, 1, 1, s, connectivity.data(), offsets.data(), nullptr), CG_OK);
    else
      ASSERT_EQ(cg_elements_read(fn, 1, 1, s, connectivity.data(), nullptr), CG_OK);
    if(type == CGNS_ENUMV(TETRA_4) || type == CGNS_ENUMV(PYRA_5) || type == CGNS_ENUMV(PENTA_6)) {
      cells_of_type[int(type)] += count;
      const std::size_t nodes = type == CGNS_ENUMV(TETRA_4) ? 4 : type == CGNS_ENUMV(PYRA_5) ? 5 : 6;
      ASSERT_EQ(connectivity.size(), count * nodes);
      for(std::size_t c = 0; c < count; ++c) {
        std::vector<Point> p;
        for(std::size_t i = 0; i < nodes; ++i) {
          const std::size_t v = std::size_t(connectivity[c * nodes + i] - 1);
          p.push_back(Point(xyz[0][v], xyz[1][v], xyz[2][v]));
        }
        volume += cgns_cell_volume(type, p, all_positive);
      }
    } else {
      faces_of_section[name] += count;
      range_of_section[name] = {start, end};
      mixed_sections += type == CGNS_ENUMV(MIXED);
      // the faces themselves, vertex after vertex (a MIXED section gives each element's type first)
      for(std::size_t f = 0; f < count; ++f) {
        std::size_t begin = 0, end_of_face = 0;
        if(type == CGNS_ENUMV(MIXED))
          begin = std::size_t(offsets[f]) + 1, end_of_face = std::size_t(offsets[f + 1]);
        else {
          const std::size_t nodes = type == CGNS_ENUMV(TRI_3) ? 3 : 4;
          begin = f * nodes, end_of_face = begin + nodes;
        }
        std::vector<SSM::Vertex_index> face;
        for(std::size_t i = begin; i < end_of_face; ++i)
          face.push_back(SSM::Vertex_index(connectivity[i] - 1));
        faces_read.insert({face, std::string(name)});
      }
    }
  }
  EXPECT_TRUE(all_positive) << "a cell is not positive in CGNS's vertex order";
  EXPECT_NEAR(volume, domain_volume(), 1e-12);
  EXPECT_EQ(cells_of_type[int(CGNS_ENUMV(TETRA_4))], mesh.tetrahedra().size());
  EXPECT_EQ(cells_of_type[int(CGNS_ENUMV(PYRA_5))], mesh.pyramids().size());
  EXPECT_EQ(cells_of_type[int(CGNS_ENUMV(PENTA_6))], mesh.prisms().size());
  std::map<std::string, std::size_t> faces_of_patch;
  for(const auto& f : mesh.boundary_triangles())
    ++faces_of_patch[mesh.patch_names()[std::size_t(f.patch)]];
  for(const auto& f : mesh.boundary_quadrilaterals())
    ++faces_of_patch[mesh.patch_names()[std::size_t(f.patch)]];
  EXPECT_EQ(faces_of_section, faces_of_patch);
  auto faces_written = face_set(mesh, mesh.boundary_triangles());
  for(const auto& f : face_set(mesh, mesh.boundary_quadrilaterals()))
    faces_written.insert(f);
  EXPECT_EQ(faces_read, faces_written);
  EXPECT_GT(mixed_sections, 0u) << "the mixed mesh has a patch with triangles and quadrilaterals";
  // one boundary condition per patch, over its section's elements, in a family of its name
  ASSERT_EQ(cg_nbocos(fn, 1, 1, &bocos), CG_OK);
  EXPECT_EQ(std::size_t(bocos), faces_of_patch.size());
  for(int b = 1; b <= bocos; ++b) {
    CGNS_ENUMT(BCType_t) type;
    CGNS_ENUMT(PointSetType_t) set;
    CGNS_ENUMT(DataType_t) normal_type;
    cgsize_t points = 0, normals = 0;
    int normal_index[3], datasets = 0;
    ASSERT_EQ(cg_boco_info(fn, 1, 1, b, name, &type, &set, &points, normal_index, &normals, &normal_type, &datasets),
              CG_OK);
    EXPECT_EQ(type, CGNS_ENUMV(FamilySpecified)) << name;
    ASSERT_EQ(set, CGNS_ENUMV(PointRange)) << name;
    cgsize_t range[2];
    ASSERT_EQ(cg_boco_read(fn, 1, 1, b, range, nullptr), CG_OK);
    ASSERT_TRUE(range_of_section.count(name)) << name;
    EXPECT_EQ(range[0], range_of_section[name].first) << name;
    EXPECT_EQ(range[1], range_of_section[name].second) << name;
    char family[33];
    ASSERT_EQ(cg_goto(fn, 1, "Zone_t", 1, "ZoneBC_t", 1, "BC_t", b, "end"), CG_OK);
    ASSERT_EQ(cg_famname_read(family), CG_OK);
    EXPECT_EQ(std::string(family), std::string(name));
  }
  cg_close(fn);
  // and the CGNS checker passes it
  if(std::string(SSM3_CGNSCHECK).empty())
    GTEST_SKIP() << "cgnscheck not found (Debian: cgns-convert)";
  const std::string log = output_dir + "/io_cgnscheck.log";
  const int status = std::system(("\"" + std::string(SSM3_CGNSCHECK) + "\" \"" + file + "\" > \"" + log + "\" 2>&1").c_str());
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;
  // no error and no warning, but the one cgnscheck before CGNS 4.2 gives on every boundary condition over a
  // MIXED section (CGNS issue 629: it counts one element of such a section as no boundary element; the
  // elements read back above are the mesh's faces)
  std::istringstream lines(text);
  std::size_t known = 0;
  for(std::string line; std::getline(lines, line);) {
    std::string lower = line;
    for(char& c : lower)
      c = char(std::tolower(static_cast<unsigned char>(c)));
    if(lower.find("1 elements are not boundary elements") != std::string::npos) {
      ++known;
      continue;
    }
    EXPECT_EQ(lower.find("error"), std::string::npos) << line;
    if(lower.find("warnings (") == std::string::npos) {
      EXPECT_EQ(lower.find("warning"), std::string::npos) << line;
    }
  }
  EXPECT_LE(known, mixed_sections) << text;
}

TEST(Cgns, AReaderOfItsHdf5TreeAloneFindsTheSameMesh)
{
  // h5py reads the file as HDF5, without the CGNS library: a reader that shares no code with the writer
  SKIP_WITHOUT_PYTHON();
  const Mesh mesh = make_mixed_mesh();
  const std::string file = output_dir + "/io_h5py.cgns";
  std::remove(file.c_str());
  SIO::write_mesh(file, mesh);
  RUN_OR_SKIP(read, "read_cgns_with_h5py.py", "\"" + file + "\"", "cgns_h5py");
  const auto zone = facts(read, "zone");
  ASSERT_EQ(zone.size(), 1u) << read.text;
  EXPECT_EQ(zone.begin()->first, std::to_string(mesh.number_of_vertices())) << read.text;
  EXPECT_EQ(zone.begin()->second, std::to_string(mesh.number_of_cells())) << read.text;
  const auto cells = facts(read, "cells");
  EXPECT_EQ(count_of(cells, "TETRA_4"), std::to_string(mesh.tetrahedra().size()));
  EXPECT_EQ(count_of(cells, "PYRA_5"), std::to_string(mesh.pyramids().size()));
  EXPECT_EQ(count_of(cells, "PENTA_6"), std::to_string(mesh.prisms().size()));
  for(const auto& [type, volume] : facts(read, "min_volume"))
    EXPECT_GT(std::stod(volume), 0) << type << " is not positive in CGNS's vertex order";
  const auto total = facts(read, "total_volume");
  ASSERT_EQ(total.size(), 1u);
  EXPECT_NEAR(std::stod(total.begin()->second), domain_volume(), 1e-12);
  // a face section, a boundary condition and a family per patch, each of the patch's name and size
  std::map<std::string, std::size_t> faces_of_patch;
  for(const auto& f : mesh.boundary_triangles())
    ++faces_of_patch[mesh.patch_names()[std::size_t(f.patch)]];
  for(const auto& f : mesh.boundary_quadrilaterals())
    ++faces_of_patch[mesh.patch_names()[std::size_t(f.patch)]];
  std::map<std::string, std::size_t> sections, conditions;
  for(const auto& [name, count] : facts(read, "faces"))
    sections[name] = std::stoul(count);
  EXPECT_EQ(sections, faces_of_patch);
  std::set<std::string> families;
  for(const auto& w : read.lines) {
    if(w.size() == 6 && w[0] == "bc") {
      EXPECT_EQ(w[2], "FamilySpecified") << w[1];
      EXPECT_EQ(w[3], w[1]) << "the family of a boundary condition is named after its patch";
      conditions[w[1]] = std::stoul(w[5]) - std::stoul(w[4]) + 1;
    }
    if(w.size() == 2 && w[0] == "family")
      families.insert(w[1]);
  }
  EXPECT_EQ(conditions, faces_of_patch);
  std::set<std::string> patches;
  for(const auto& [name, count] : faces_of_patch)
    patches.insert(name);
  EXPECT_EQ(families, patches);
}

TEST(Cgns, NamesThatCgnsCannotHoldAreRefused)
{
  const std::string file = output_dir + "/io_refused.cgns";
  Mesh long_name = make_mixed_mesh();
  long_name.patch_names()[0] = std::string(33, 'w');
  EXPECT_NE(input_error_of([&] { SIO::write_CGNS(file, long_name); }).find("at most 32"), std::string::npos);
  Mesh twice = make_mixed_mesh();
  twice.patch_names()[1] = twice.patch_names()[0];
  EXPECT_NE(input_error_of([&] { SIO::write_CGNS(file, twice); }).find("both named"), std::string::npos);
  Mesh slash = make_mixed_mesh();
  slash.patch_names()[0] = "a/b";
  EXPECT_NE(input_error_of([&] { SIO::write_CGNS(file, slash); }).find("patch 0"), std::string::npos);
  Mesh section = make_mixed_mesh();
  section.patch_names()[0] = "Prisms";
  EXPECT_NE(input_error_of([&] { SIO::write_CGNS(file, section); }).find("'Prisms'"), std::string::npos);
  EXPECT_NE(input_error_of([&] { SIO::write_CGNS("/nonexistent/folder/x.cgns", make_mixed_mesh()); }).find("x.cgns"),
            std::string::npos);
}
#endif // CGAL_SSM3_USE_CGNS
