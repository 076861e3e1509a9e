// Tests of write_OpenFOAM(): the polyMesh files are read back by a small
// parser here (face counts, owner/neighbour ranges, upper-triangular order,
// contiguous patches, every face oriented out of its owner by an exact
// orientation test, points bit for bit), and OpenFOAM's own checkMesh judges
// them: "Mesh OK" with our patches, face and cell counts, and not OK for a
// mesh with an inverted cell. Bad meshes and folders end in an Input_error.
#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/IO/read_gmsh.h>
#include <CGAL/Semistructured_mesh_3/IO/write_OpenFOAM.h>
#include <CGAL/Semistructured_mesh_3/IO/write_mesh.h>
#include <CGAL/Semistructured_mesh_3/check_mesh.h>
#include <CGAL/Semistructured_mesh_3/make_layered_box_mesh.h>
#include <CGAL/Semistructured_mesh_3/split_into_tetrahedra.h>

#include <gtest/gtest.h>

#include "run_command.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace SSM = CGAL::Semistructured_mesh_3;
namespace SIO = CGAL::Semistructured_mesh_3::IO;
namespace fs = std::filesystem;
using Mesh = CGAL::Hybrid_mesh_3<>;
using Point = Mesh::Point_3;

namespace {

const std::string output_dir = SSM3_TEST_OUTPUT_DIR;

std::string file_contents(const fs::path& file)
{
  std::ifstream is(file, std::ios::binary);
  std::ostringstream text;
  text << is.rdbuf();
  return text.str();
}

using ssm3_test::run_and_capture;

// ---- a reader of the polyMesh files, independent of the writer ---------------

// The text of an OpenFOAM file without comments, and its FoamFile header entries.
struct Foam_file
{
  std::map<std::string, std::string> header;
  std::string body;
};

Foam_file read_foam_file(const fs::path& file)
{
  const std::string text = file_contents(file);
  std::string clean;
  for(std::size_t i = 0; i < text.size(); ++i) {
    if(text.compare(i, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", i + 2);
      i = end == std::string::npos ? text.size() : end + 1;
    } else if(text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if(i == std::string::npos)
        break;
      clean += '\n';
    } else
      clean += text[i];
  }
  Foam_file result;
  const std::size_t header_at = clean.find("FoamFile");
  const std::size_t open = clean.find('{', header_at);
  const std::size_t close = clean.find('}', open);
  if(header_at == std::string::npos || open == std::string::npos || close == std::string::npos) {
    ADD_FAILURE() << file << " has no FoamFile header";
    return result;
  }
  std::istringstream entries(clean.substr(open + 1, close - open - 1));
  for(std::string entry; std::getline(entries, entry, ';');) {
    std::istringstream words(entry);
    std::string key, value;
    words >> key;
    std::getline(words >> std::ws, value);
    if(!key.empty())
      result.header[key] = value;
  }
  result.body = clean.substr(close + 1);
  return result;
}

// The body with list parentheses turned into blanks: "3(0 1 2)" reads "3 0 1 2".
std::istringstream list_stream(const std::string& body)
{
  std::string text = body;
  std::replace(text.begin(), text.end(), '(', ' ');
  std::replace(text.begin(), text.end(), ')', ' ');
  return std::istringstream(text);
}

struct Foam_patch
{
  std::string name, type;
  std::size_t faces = 0, start = 0;
};

struct Poly_mesh
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<std::size_t> owner, neighbour;
  std::vector<Foam_patch> patches;
  std::map<std::string, std::string> classes; // file -> FoamFile class
};

Poly_mesh read_poly_mesh(const fs::path& folder)
{
  Poly_mesh mesh;
  for(const char* name : {"points", "faces", "owner", "neighbour", "boundary"}) {
    EXPECT_TRUE(fs::is_regular_file(folder / name)) << folder / name;
    mesh.classes[name] = read_foam_file(folder / name).header["class"];
  }
  {
    std::istringstream in = list_stream(read_foam_file(folder / "points").body);
    std::size_t n = 0;
    in >> n;
    for(std::size_t i = 0; i < n; ++i) {
      std::string x, y, z;
      in >> x >> y >> z;
      mesh.points.emplace_back(std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
                               std::strtod(z.c_str(), nullptr));
    }
    EXPECT_TRUE(in) << "points: fewer than " << n << " points";
  }
  {
    std::istringstream in = list_stream(read_foam_file(folder / "faces").body);
    std::size_t n = 0;
    in >> n;
    for(std::size_t i = 0; i < n && in; ++i) {
      std::size_t size = 0;
      in >> size;
      std::vector<std::size_t> face(size);
      for(std::size_t& v : face)
        in >> v;
      mesh.faces.push_back(face);
    }
    EXPECT_TRUE(in) << "faces: fewer than " << n << " faces";
  }
  for(auto [name, labels] : {std::pair{"owner", &mesh.owner}, std::pair{"neighbour", &mesh.neighbour}}) {
    std::istringstream in = list_stream(read_foam_file(folder / name).body);
    std::size_t n = 0;
    in >> n;
    labels->resize(n);
    for(std::size_t& label : *labels)
      in >> label;
    EXPECT_TRUE(in) << name << ": fewer than " << n << " labels";
  }
  {
    // "N ( name { key value; ... } ... )": each patch is a name and a brace block.
    const std::string body = read_foam_file(folder / "boundary").body;
    std::size_t count = 0;
    std::istringstream(body) >> count;
    std::size_t at = body.find('(');
    for(std::size_t open; (open = body.find('{', at)) != std::string::npos;) {
      const std::size_t close = body.find('}', open);
      Foam_patch patch;
      std::istringstream(body.substr(at + 1, open - at - 1)) >> patch.name;
      std::istringstream entries(body.substr(open + 1, close - open - 1));
      for(std::string entry; std::getline(entries, entry, ';');) {
        std::istringstream words(entry);
        std::string key, value;
        words >> key >> value;
        if(key == "type")
          patch.type = value;
        else if(key == "nFaces")
          patch.faces = std::stoul(value);
        else if(key == "startFace")
          patch.start = std::stoul(value);
      }
      mesh.patches.push_back(patch);
      at = close;
    }
    EXPECT_EQ(mesh.patches.size(), count) << "boundary: the count does not match the patches listed";
  }
  return mesh;
}

// ---- the structure every polyMesh must have ------------------------------------

struct Expected_patch
{
  std::string name;
  std::size_t faces;
};

// The patches of `mesh` that have faces, in id order, with their face counts.
std::vector<Expected_patch> non_empty_patches(const Mesh& mesh)
{
  std::vector<std::size_t> count(mesh.number_of_patches(), 0);
  for(const auto& f : mesh.boundary_triangles())
    ++count[std::size_t(f.patch)];
  for(const auto& f : mesh.boundary_quadrilaterals())
    ++count[std::size_t(f.patch)];
  std::vector<Expected_patch> result;
  for(std::size_t p = 0; p < count.size(); ++p)
    if(count[p] > 0)
      result.push_back({mesh.patch_names()[p], count[p]});
  return result;
}

// The vertices of OpenFOAM cell `c` (tetrahedra, then pyramids, then prisms).
std::vector<SSM::Vertex_index> cell_vertices(const Mesh& mesh, std::size_t c)
{
  auto of = [](const auto& cell) { return std::vector<SSM::Vertex_index>(cell.vertices.begin(), cell.vertices.end()); };
  if(c < mesh.tetrahedra().size())
    return of(mesh.tetrahedra()[c]);
  c -= mesh.tetrahedra().size();
  if(c < mesh.pyramids().size())
    return of(mesh.pyramids()[c]);
  return of(mesh.prisms()[c - mesh.pyramids().size()]);
}

std::size_t total_cell_faces(const Mesh& mesh)
{
  return 4 * mesh.tetrahedra().size() + 5 * (mesh.pyramids().size() + mesh.prisms().size());
}

// Reads the polyMesh in `folder` and checks it describes `mesh`.
void check_poly_mesh(const fs::path& folder, const Mesh& mesh, const std::vector<std::string>& walls = {})
{
  const Poly_mesh foam = read_poly_mesh(folder);
  EXPECT_EQ(foam.classes.at("points"), "vectorField");
  EXPECT_EQ(foam.classes.at("faces"), "faceList");
  EXPECT_EQ(foam.classes.at("owner"), "labelList");
  EXPECT_EQ(foam.classes.at("neighbour"), "labelList");
  EXPECT_EQ(foam.classes.at("boundary"), "polyBoundaryMesh");

  // The points, bit for bit.
  EXPECT_EQ(foam.points, mesh.points());

  // Face counts: every cell face once, an internal face shared by two cells.
  const std::size_t boundary = mesh.number_of_boundary_faces();
  const std::size_t internal = (total_cell_faces(mesh) - boundary) / 2;
  EXPECT_EQ(foam.faces.size(), internal + boundary);
  EXPECT_EQ(foam.owner.size(), foam.faces.size());
  EXPECT_EQ(foam.neighbour.size(), internal);
  if(foam.owner.size() != foam.faces.size() || foam.neighbour.size() > foam.faces.size())
    return;

  // Owner and neighbour in range; owner < neighbour; upper-triangular order.
  const std::size_t cells = mesh.number_of_cells();
  std::vector<std::size_t> faces_of_cell(cells, 0);
  for(std::size_t f = 0; f < foam.owner.size(); ++f) {
    ASSERT_LT(foam.owner[f], cells) << "face " << f;
    ++faces_of_cell[foam.owner[f]];
  }
  for(std::size_t f = 0; f < foam.neighbour.size(); ++f) {
    ASSERT_LT(foam.neighbour[f], cells) << "face " << f;
    ++faces_of_cell[foam.neighbour[f]];
    EXPECT_LT(foam.owner[f], foam.neighbour[f]) << "face " << f;
    if(f > 0) {
      EXPECT_LE(std::tie(foam.owner[f - 1], foam.neighbour[f - 1]), std::tie(foam.owner[f], foam.neighbour[f]))
        << "internal faces " << f - 1 << " and " << f << " are not in upper-triangular order";
    }
  }
  for(std::size_t c = 0; c < cells; ++c)
    EXPECT_EQ(faces_of_cell[c], cell_vertices(mesh, c).size() == 4 ? 4u : 5u) << "cell " << c;

  // Each face has vertices of its owner (and of its neighbour), and its normal
  // points out of the owner: the owner's centroid is strictly on the negative
  // side of every triangle of the face's fan, the neighbour's on the positive.
  auto centroid = [&](std::size_t c) {
    double x = 0, y = 0, z = 0;
    const auto vertices = cell_vertices(mesh, c);
    for(SSM::Vertex_index v : vertices)
      x += mesh.point(v).x(), y += mesh.point(v).y(), z += mesh.point(v).z();
    const double n = double(vertices.size());
    return Point(x / n, y / n, z / n);
  };
  for(std::size_t f = 0; f < foam.faces.size(); ++f) {
    const auto& face = foam.faces[f];
    ASSERT_TRUE(face.size() == 3 || face.size() == 4) << "face " << f;
    for(std::size_t v : face)
      ASSERT_LT(v, mesh.number_of_vertices()) << "face " << f;
    const Point owner_centre = centroid(foam.owner[f]);
    for(std::size_t i = 1; i + 1 < face.size(); ++i)
      EXPECT_EQ(CGAL::orientation(mesh.point(SSM::Vertex_index(face[0])), mesh.point(SSM::Vertex_index(face[i])),
                                  mesh.point(SSM::Vertex_index(face[i + 1])), owner_centre),
                CGAL::NEGATIVE)
        << "face " << f << " does not point out of its owner " << foam.owner[f];
    if(f < foam.neighbour.size()) {
      EXPECT_EQ(CGAL::orientation(mesh.point(SSM::Vertex_index(face[0])), mesh.point(SSM::Vertex_index(face[1])),
                                  mesh.point(SSM::Vertex_index(face[2])), centroid(foam.neighbour[f])),
                CGAL::POSITIVE)
        << "face " << f << " does not point into its neighbour " << foam.neighbour[f];
    }
  }

  // Patches: the non-empty ones, in order, contiguous blocks after the internal faces.
  const std::vector<Expected_patch> expected = non_empty_patches(mesh);
  EXPECT_EQ(foam.patches.size(), expected.size());
  std::size_t next = internal;
  for(std::size_t p = 0; p < std::min(foam.patches.size(), expected.size()); ++p) {
    EXPECT_EQ(foam.patches[p].name, expected[p].name);
    EXPECT_EQ(foam.patches[p].faces, expected[p].faces) << expected[p].name;
    EXPECT_EQ(foam.patches[p].start, next) << expected[p].name;
    next = foam.patches[p].start + foam.patches[p].faces;
    const bool wall = std::find(walls.begin(), walls.end(), expected[p].name) != walls.end();
    EXPECT_EQ(foam.patches[p].type, wall ? "wall" : "patch") << expected[p].name;
  }
  EXPECT_EQ(next, foam.faces.size()) << "the patches do not end at the last face";
}

// ---- OpenFOAM's checkMesh as the outside judge ---------------------------------

bool openfoam_missing() { return std::string(SSM3_CHECKMESH).empty(); }

#define SKIP_WITHOUT_CHECKMESH()                                                                                 \
  if(openfoam_missing())                                                                                         \
  GTEST_SKIP() << "OpenFOAM's checkMesh is not installed: scripts/install_dependencies.sh installs it"

std::string check_mesh_output(const fs::path& case_folder)
{
  return run_and_capture(std::string(SSM3_TEST_DATA_DIR) + "/../scripts/openfoam_check_case.sh " +
                         case_folder.string());
}

// The number after `label` on the line of checkMesh's output that starts with it.
long count_after(const std::string& text, const std::string& label)
{
  const std::size_t at = text.find("\n    " + label);
  if(at == std::string::npos)
    return -1;
  return std::strtol(text.c_str() + at + 5 + label.size(), nullptr, 10);
}

// checkMesh says "Mesh OK." and counts what `mesh` holds.
void expect_check_mesh_ok(const fs::path& case_folder, const Mesh& mesh)
{
  const std::string out = check_mesh_output(case_folder);
  EXPECT_NE(out.find("\nMesh OK."), std::string::npos) << out;
  const std::size_t boundary = mesh.number_of_boundary_faces();
  const std::size_t internal = (total_cell_faces(mesh) - boundary) / 2;
  EXPECT_EQ(count_after(out, "points:"), long(mesh.number_of_vertices())) << out;
  EXPECT_EQ(count_after(out, "cells:"), long(mesh.number_of_cells())) << out;
  EXPECT_EQ(count_after(out, "faces:"), long(internal + boundary)) << out;
  EXPECT_EQ(count_after(out, "internal faces:"), long(internal)) << out;
  EXPECT_EQ(count_after(out, "prisms:"), long(mesh.prisms().size())) << out;
  EXPECT_EQ(count_after(out, "pyramids:"), long(mesh.pyramids().size())) << out;
  EXPECT_EQ(count_after(out, "tetrahedra:"), long(mesh.tetrahedra().size())) << out;
  // The patch table: "    name    faces    points    topology".
  for(const Expected_patch& patch : non_empty_patches(mesh)) {
    const std::size_t at = out.find("\n    " + patch.name + " ");
    ASSERT_NE(at, std::string::npos) << "patch " << patch.name << " missing:\n" << out;
    std::istringstream row(out.substr(at + 5, out.find('\n', at + 1) - at - 5));
    std::string name;
    std::size_t faces = 0;
    row >> name >> faces;
    EXPECT_EQ(faces, patch.faces) << patch.name << "\n" << out;
  }
}

// ---- meshes --------------------------------------------------------------------

// A unit cube of six pyramids meeting at its centre, the bottom one split into
// two tetrahedra, standing on a slab of two prisms whose tops are the
// tetrahedra's bases: every cell type, conforming triangles and quadrilaterals.
Mesh make_hybrid_cube()
{
  Mesh mesh;
  std::array<SSM::Vertex_index, 8> corner; // corner[x + 2y + 4z]
  for(int i = 0; i < 8; ++i)
    corner[std::size_t(i)] = mesh.add_vertex(Point(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  const SSM::Vertex_index centre = mesh.add_vertex(Point(0.5, 0.5, 0.5));
  // Below corners 0, 1, 3, 2 (counterclockwise seen from above).
  const SSM::Vertex_index b0 = mesh.add_vertex(Point(0, 0, -0.5)), b1 = mesh.add_vertex(Point(1, 0, -0.5)),
                          b3 = mesh.add_vertex(Point(1, 1, -0.5)), b2 = mesh.add_vertex(Point(0, 1, -0.5));
  const auto c = [&](int i) { return corner[std::size_t(i)]; };
  const SSM::Patch_id walls = mesh.add_patch("walls"), ceiling = mesh.add_patch("ceiling");
  mesh.add_patch("unused"); // a patch without faces: left out of the polyMesh
  const SSM::Patch_id slab_sides = mesh.add_patch("slab_sides"), floor = mesh.add_patch("floor");
  // Cube faces seen from outside (counterclockwise); a pyramid's base is listed
  // counterclockwise seen from its apex, i.e. the other way round.
  const std::array<std::array<int, 4>, 5> outer = {{{4, 5, 7, 6}, {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}}};
  for(std::size_t f = 0; f < outer.size(); ++f) {
    const auto& q = outer[f];
    mesh.add_pyramid(c(q[0]), c(q[3]), c(q[2]), c(q[1]), centre);
    mesh.add_boundary_quadrilateral(c(q[0]), c(q[1]), c(q[2]), c(q[3]), f == 0 ? ceiling : walls);
  }
  // The bottom pyramid (base 0 2 3 1 seen from below) as two tetrahedra cut along 0-3.
  mesh.add_tetrahedron(c(0), c(3), c(2), centre);
  mesh.add_tetrahedron(c(0), c(1), c(3), centre);
  mesh.add_prism({b0, b1, b3, c(0), c(1), c(3)});
  mesh.add_prism({b0, b3, b2, c(0), c(3), c(2)});
  mesh.add_boundary_triangle(b0, b3, b1, floor);
  mesh.add_boundary_triangle(b0, b2, b3, floor);
  mesh.add_boundary_quadrilateral(b0, b1, c(1), c(0), slab_sides);
  mesh.add_boundary_quadrilateral(b1, b3, c(3), c(1), slab_sides);
  mesh.add_boundary_quadrilateral(b3, b2, c(2), c(3), slab_sides);
  mesh.add_boundary_quadrilateral(b2, b0, c(0), c(2), slab_sides);
  return mesh;
}

fs::path fresh_folder(const std::string& name)
{
  const fs::path folder = fs::path(output_dir) / name;
  fs::remove_all(folder);
  return folder;
}

std::string input_error_of(const std::function<void()>& write)
{
  try {
    write();
  } catch(const SSM::Input_error& e) {
    return e.what();
  } catch(const std::exception& e) {
    return std::string("not an Input_error: ") + e.what();
  }
  return "no exception";
}

} // namespace

// ---- the file structure (no OpenFOAM needed) -------------------------------------

TEST(WriteOpenFOAM, LayeredBoxStructure)
{
  SSM::Layered_box_options options;
  options.layers = 4;
  const Mesh mesh = SSM::make_layered_box_mesh(options);
  const fs::path folder = fresh_folder("openfoam_structure_box");
  SIO::OpenFOAM_options foam;
  foam.wall_patches = {"floor", "ceiling"};
  SIO::write_OpenFOAM(folder.string(), mesh, foam);
  check_poly_mesh(folder / "constant" / "polyMesh", mesh, foam.wall_patches);
  for(const char* name : {"controlDict", "fvSchemes", "fvSolution"})
    EXPECT_TRUE(fs::is_regular_file(folder / "system" / name)) << name;
}

TEST(WriteOpenFOAM, PureTetrahedraStructure)
{
  const Mesh mesh = SSM::split_into_tetrahedra(SSM::make_layered_box_mesh());
  ASSERT_TRUE(mesh.prisms().empty() && mesh.pyramids().empty() && !mesh.tetrahedra().empty());
  const fs::path folder = fresh_folder("openfoam_structure_tets");
  SIO::write_OpenFOAM(folder.string(), mesh);
  check_poly_mesh(folder / "constant" / "polyMesh", mesh);
}

TEST(WriteOpenFOAM, EveryCellTypeStructure)
{
  const Mesh mesh = make_hybrid_cube();
  ASSERT_TRUE(SSM::check_mesh(mesh).valid()) << "the hand-made mesh itself is wrong";
  const fs::path folder = fresh_folder("openfoam_structure_hybrid");
  SIO::write_OpenFOAM(folder.string(), mesh);
  check_poly_mesh(folder / "constant" / "polyMesh", mesh);
  for(const Foam_patch& patch : read_poly_mesh(folder / "constant" / "polyMesh").patches)
    EXPECT_NE(patch.name, "unused");
}

// The same mesh and options give the same bytes.
TEST(WriteOpenFOAM, Deterministic)
{
  const Mesh mesh = make_hybrid_cube();
  const fs::path first = fresh_folder("openfoam_deterministic_1"), second = fresh_folder("openfoam_deterministic_2");
  SIO::write_OpenFOAM(first.string(), mesh);
  SIO::write_OpenFOAM(second.string(), mesh);
  for(const char* name : {"points", "faces", "owner", "neighbour", "boundary"})
    EXPECT_EQ(file_contents(first / "constant/polyMesh" / name), file_contents(second / "constant/polyMesh" / name))
      << name;
}

// ---- folders ---------------------------------------------------------------------

TEST(WriteOpenFOAM, PolyMeshFolderGetsOnlyTheMesh)
{
  const Mesh mesh = make_hybrid_cube();
  const fs::path case_folder = fresh_folder("openfoam_polymesh_folder");
  SIO::write_OpenFOAM((case_folder / "constant" / "polyMesh").string() + "/", mesh);
  check_poly_mesh(case_folder / "constant" / "polyMesh", mesh);
  EXPECT_FALSE(fs::exists(case_folder / "system"));
}

TEST(WriteOpenFOAM, KeepsTheUsersDictionariesAndRemovesStaleZones)
{
  const Mesh mesh = make_hybrid_cube();
  const fs::path folder = fresh_folder("openfoam_existing_case");
  fs::create_directories(folder / "system");
  fs::create_directories(folder / "constant" / "polyMesh");
  std::ofstream(folder / "system" / "controlDict") << "// mine\n";
  std::ofstream(folder / "constant" / "polyMesh" / "cellZones") << "stale\n";
  SIO::write_OpenFOAM(folder.string(), mesh);
  EXPECT_EQ(file_contents(folder / "system" / "controlDict"), "// mine\n");
  EXPECT_FALSE(fs::exists(folder / "constant" / "polyMesh" / "cellZones"));
  EXPECT_TRUE(fs::is_regular_file(folder / "system" / "fvSchemes"));
}

TEST(WriteOpenFOAM, WriteMeshPicksOpenFOAMForFolders)
{
  const Mesh mesh = make_hybrid_cube();
  const fs::path plain = fresh_folder("openfoam_dispatch_plain"), slash = fresh_folder("openfoam_dispatch.slash"),
                 poly = fresh_folder("openfoam_dispatch_poly");
  SIO::write_mesh(plain.string(), mesh);
  SIO::write_mesh(slash.string() + "/", mesh);
  SIO::write_mesh((poly / "constant" / "polyMesh").string(), mesh);
  for(const fs::path& mesh_folder : {plain / "constant/polyMesh", slash / "constant/polyMesh", poly / "constant/polyMesh"})
    EXPECT_TRUE(fs::is_regular_file(mesh_folder / "owner")) << mesh_folder;
}

// ---- bad input -------------------------------------------------------------------

TEST(WriteOpenFOAM, UnassignedBoundaryFaceIsAnErrorAndWritesNothing)
{
  Mesh mesh = make_hybrid_cube();
  mesh.boundary_triangles().pop_back();
  const fs::path folder = fresh_folder("openfoam_unassigned");
  const std::string message = input_error_of([&] { SIO::write_OpenFOAM(folder.string(), mesh); });
  EXPECT_NE(message.find("unassigned boundary face"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(folder));
}

TEST(WriteOpenFOAM, NonConformingOrMisplacedFacesAreErrors)
{
  const fs::path folder = fresh_folder("openfoam_bad_faces");
  {
    Mesh mesh = make_hybrid_cube(); // a tetrahedron given twice: its faces have three cells
    mesh.tetrahedra().push_back(mesh.tetrahedra().front());
    const std::string message = input_error_of([&] { SIO::write_OpenFOAM(folder.string(), mesh); });
    EXPECT_NE(message.find("shared by 3 cells"), std::string::npos) << message;
  }
  {
    Mesh mesh = make_hybrid_cube(); // the face between the two tetrahedra as a boundary face
    mesh.add_boundary_triangle(mesh.tetrahedra()[0].vertices[0], mesh.tetrahedra()[0].vertices[1],
                               mesh.tetrahedra()[0].vertices[3], 0);
    const std::string message = input_error_of([&] { SIO::write_OpenFOAM(folder.string(), mesh); });
    EXPECT_NE(message.find("lies between cells"), std::string::npos) << message;
  }
  {
    Mesh mesh = make_hybrid_cube(); // a boundary face twice
    mesh.boundary_quadrilaterals().push_back(mesh.boundary_quadrilaterals().back());
    const std::string message = input_error_of([&] { SIO::write_OpenFOAM(folder.string(), mesh); });
    EXPECT_NE(message.find("repeats"), std::string::npos) << message;
  }
  {
    Mesh mesh = make_hybrid_cube(); // a boundary face on no cell
    mesh.add_boundary_triangle(0, 1, 2, 0);
    const std::string message = input_error_of([&] { SIO::write_OpenFOAM(folder.string(), mesh); });
    EXPECT_NE(message.find("is not a face of any cell"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(folder));
}

TEST(WriteOpenFOAM, BadNamesOptionsAndFoldersAreErrors)
{
  const Mesh mesh = make_hybrid_cube();
  SIO::OpenFOAM_options options;
  options.wall_patches = {"no_such_patch"};
  const std::string unknown_wall =
    input_error_of([&] { SIO::write_OpenFOAM(fresh_folder("openfoam_bad").string(), mesh, options); });
  EXPECT_NE(unknown_wall.find("'no_such_patch'"), std::string::npos) << unknown_wall;
  EXPECT_NE(unknown_wall.find("walls, ceiling, unused, slab_sides, floor"), std::string::npos) << unknown_wall;

  for(const std::string name : {"two words", "semi;colon", "brace{", "7th"}) {
    Mesh renamed = mesh;
    renamed.patch_names()[1] = name;
    const std::string message =
      input_error_of([&] { SIO::write_OpenFOAM(fresh_folder("openfoam_bad").string(), renamed); });
    EXPECT_NE(message.find("'" + name + "'"), std::string::npos) << message;
  }

  // A folder that cannot be made: its parent is a file.
  const fs::path file = fs::path(output_dir) / "openfoam_not_a_folder";
  std::ofstream(file) << "a file\n";
  const std::string unwritable = input_error_of([&] { SIO::write_OpenFOAM((file / "case").string(), mesh); });
  EXPECT_NE(unwritable.find("cannot create the folder"), std::string::npos) << unwritable;
  EXPECT_NE(unwritable.find((file / "case").string()), std::string::npos) << unwritable;
  EXPECT_NE(input_error_of([&] { SIO::write_OpenFOAM("", mesh); }).find("no folder"), std::string::npos);
  EXPECT_NE(input_error_of([&] { SIO::write_OpenFOAM(fresh_folder("openfoam_bad").string(), Mesh()); }).find("no cells"),
            std::string::npos);
}

// ---- OpenFOAM's checkMesh --------------------------------------------------------

TEST(WriteOpenFOAM, CheckMeshAcceptsTheLayeredBox)
{
  SKIP_WITHOUT_CHECKMESH();
  SSM::Layered_box_options options;
  // Graded layers, but not so thin that checkMesh's aspect-ratio limit (1000) trips.
  options.layers = 10;
  options.first_layer_height = 1e-3;
  options.growth_ratio = 1.3;
  const Mesh mesh = SSM::make_layered_box_mesh(options);
  const fs::path folder = fresh_folder("openfoam_checkmesh_box");
  SIO::OpenFOAM_options foam;
  foam.wall_patches = {"floor"};
  SIO::write_OpenFOAM(folder.string(), mesh, foam);
  expect_check_mesh_ok(folder, mesh);
}

TEST(WriteOpenFOAM, CheckMeshAcceptsPureTetrahedra)
{
  SKIP_WITHOUT_CHECKMESH();
  const Mesh mesh = SSM::split_into_tetrahedra(SSM::make_layered_box_mesh());
  const fs::path folder = fresh_folder("openfoam_checkmesh_tets");
  SIO::write_OpenFOAM(folder.string(), mesh);
  expect_check_mesh_ok(folder, mesh);
}

TEST(WriteOpenFOAM, CheckMeshAcceptsEveryCellType)
{
  SKIP_WITHOUT_CHECKMESH();
  const Mesh mesh = make_hybrid_cube();
  const fs::path folder = fresh_folder("openfoam_checkmesh_hybrid");
  SIO::write_OpenFOAM(folder.string(), mesh);
  expect_check_mesh_ok(folder, mesh);
}

// A mesh Gmsh made (prisms, pyramids and tetrahedra), read and written again.
TEST(WriteOpenFOAM, CheckMeshAcceptsAGmshHybridMesh)
{
  const Mesh mesh = SIO::read_gmsh(std::string(SSM3_TEST_DATA_DIR) + "/meshes/gmsh_hybrid_box_4.1.msh");
  ASSERT_TRUE(!mesh.prisms().empty() && !mesh.pyramids().empty() && !mesh.tetrahedra().empty());
  const fs::path folder = fresh_folder("openfoam_checkmesh_gmsh");
  SIO::write_OpenFOAM(folder.string(), mesh);
  check_poly_mesh(folder / "constant" / "polyMesh", mesh);
  SKIP_WITHOUT_CHECKMESH();
  expect_check_mesh_ok(folder, mesh);
}

#ifdef SSM3_SSMESH
// The command-line program picks OpenFOAM for an output folder.
TEST(WriteOpenFOAM, SsmeshDemoWritesACase)
{
  const fs::path folder = fresh_folder("openfoam_ssmesh_demo");
  const std::string out = run_and_capture(std::string(SSM3_SSMESH) + " demo --layers 3 -o " + folder.string() + "/");
  EXPECT_NE(out.find("VALID"), std::string::npos) << out;
  SSM::Layered_box_options options;
  options.layers = 3;
  check_poly_mesh(folder / "constant" / "polyMesh", SSM::make_layered_box_mesh(options));
  SKIP_WITHOUT_CHECKMESH();
  expect_check_mesh_ok(folder, SSM::make_layered_box_mesh(options));
}
#endif

// The judge is alive: one prism turned inside out is not "Mesh OK".
TEST(WriteOpenFOAM, CheckMeshRejectsAnInvertedCell)
{
  SKIP_WITHOUT_CHECKMESH();
  Mesh mesh = SSM::make_layered_box_mesh();
  auto& prism = mesh.prisms()[mesh.prisms().size() / 2];
  std::swap(prism.vertices[1], prism.vertices[2]);
  std::swap(prism.vertices[4], prism.vertices[5]);
  ASSERT_FALSE(SSM::check_mesh(mesh).valid());
  const fs::path folder = fresh_folder("openfoam_checkmesh_inverted");
  SIO::write_OpenFOAM(folder.string(), mesh);
  const std::string out = check_mesh_output(folder);
  EXPECT_NE(out.find("cells:"), std::string::npos) << "checkMesh did not read the mesh:\n" << out;
  EXPECT_EQ(out.find("\nMesh OK."), std::string::npos) << out;
}
