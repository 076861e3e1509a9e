// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine of write_OpenFOAM(): where the files go (a case folder or a
// polyMesh folder), and the five ASCII files of a polyMesh (points, faces,
// owner, neighbour, boundary) with their FoamFile headers, plus minimal
// system/{controlDict, fvSchemes, fvSolution} when a case folder is named, so that OpenFOAM's tools
// (checkMesh, the solvers' mesh readers) accept the folder as it is.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_OPENFOAM_WRITER_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_OPENFOAM_WRITER_H

#include <CGAL/Hybrid_mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/OpenFOAM_face_addressing.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/Text_writer.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/check_mesh_for_writing.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/write_to_file.h>

#include <cctype>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

/// Where write_OpenFOAM() puts its files.
struct OpenFOAM_folders
{
  std::filesystem::path poly_mesh;
  /// Empty when the caller named a polyMesh folder: its case is left alone.
  std::filesystem::path new_case;
};

/// A path whose last component is `polyMesh` is the polyMesh folder itself;
/// any other path is a case folder, whose mesh goes in `constant/polyMesh`.
inline OpenFOAM_folders OpenFOAM_folders_of(const std::string& path)
{
  if(path.empty())
    throw Input_error("write_OpenFOAM: no folder given");
  std::string trimmed = path;
  while(trimmed.size() > 1 && (trimmed.back() == '/' || trimmed.back() == '\\'))
    trimmed.pop_back();
  const std::filesystem::path folder(trimmed);
  OpenFOAM_folders result;
  if(folder.filename() == "polyMesh") {
    result.poly_mesh = folder;
  } else {
    result.new_case = folder;
    result.poly_mesh = folder / "constant" / "polyMesh";
  }
  return result;
}

inline void create_folder(const std::filesystem::path& folder)
{
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if(error || !std::filesystem::is_directory(folder))
    throw Input_error("write_OpenFOAM: cannot create the folder '" + folder.string() + "'" +
                      (error ? ": " + error.message() : std::string(": a file of that name exists")));
}

inline void write_FoamFile_header(Text_writer& out, const char* class_name, const char* location, const char* object,
                                  const std::string& note = std::string())
{
  out << "/* Written by Semistructured_mesh_3 */\nFoamFile\n{\n    version     2.0;\n    format      ascii;\n"
      << "    class       " << class_name << ";\n";
  if(!note.empty())
    out << "    note        \"" << note << "\";\n";
  out << "    location    \"" << location << "\";\n    object      " << object << ";\n}\n\n";
}

/// OpenFOAM reads a patch name as a `word`: no blank, quote, slash, semicolon
/// or brace; parentheses, `#` and `$` would be read as syntax in `boundary`,
/// and a leading digit or sign as a number.
template <class GT> void check_OpenFOAM_patch_names(const Hybrid_mesh_3<GT>& mesh)
{
  check_patch_names(mesh, "write_OpenFOAM", " \t\"'/\\;{}()#$");
  for(std::size_t p = 0; p < mesh.number_of_patches(); ++p) {
    const char first = mesh.patch_names()[p][0];
    if(std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' || first == '.')
      throw Input_error("write_OpenFOAM: the name of patch " + std::to_string(p) + " ('" + mesh.patch_names()[p] +
                        "') starts with a digit, sign or dot, which OpenFOAM would read as a number");
  }
}

/// The dictionaries every OpenFOAM application reads when it builds a mesh
/// (checkMesh included): a controlDict, and minimal fvSchemes and
/// fvSolution. Files the user already has are theirs: they are kept.
inline void write_minimal_case_files(const std::filesystem::path& system)
{
  const char* writer = "write_OpenFOAM";
  create_folder(system);
  auto dictionary = [&](const char* name, const char* body) {
    if(std::filesystem::exists(system / name))
      return;
    write_to_file((system / name).string(), writer, [&](std::ostream& os) {
      Text_writer out(os);
      write_FoamFile_header(out, "dictionary", "system", name);
      out << body;
    });
  };
  dictionary("controlDict", "application     none;\nstartFrom       startTime;\nstartTime       0;\n"
                            "stopAt          endTime;\nendTime         1;\ndeltaT          1;\n"
                            "writeControl    timeStep;\nwriteInterval   1;\n");
  dictionary("fvSchemes", "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
                          "divSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\n"
                          "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n");
  dictionary("fvSolution", "solvers {}\n");
}

template <class GT>
void write_OpenFOAM(const std::string& path, const Hybrid_mesh_3<GT>& mesh,
                    const std::vector<std::string>& wall_patches)
{
  const char* writer = "write_OpenFOAM";
  check_mesh_for_writing(mesh, writer);
  check_OpenFOAM_patch_names(mesh);
  std::vector<bool> is_wall(mesh.number_of_patches(), false);
  for(const std::string& name : wall_patches) {
    const Patch_id id = mesh.find_patch(name);
    if(id < 0) {
      std::string known;
      for(const std::string& patch : mesh.patch_names())
        known += (known.empty() ? "" : ", ") + patch;
      throw Input_error("write_OpenFOAM: the wall patch '" + name + "' is not a patch of the mesh (patches: " +
                        (known.empty() ? std::string("none") : known) + ")");
    }
    is_wall[std::size_t(id)] = true;
  }
  if(mesh.number_of_cells() == 0)
    throw Input_error("write_OpenFOAM: the mesh has no cells");
  // Everything that can fail on the mesh fails before a file is touched.
  const OpenFOAM_face_addressing addressing = make_OpenFOAM_face_addressing(mesh);

  const OpenFOAM_folders folders = OpenFOAM_folders_of(path);
  create_folder(folders.poly_mesh);
  // Zones left by an earlier mesh in this folder would name cells and faces
  // that no longer exist; OpenFOAM reads them whenever they are there.
  for(const char* stale : {"cellZones", "faceZones", "pointZones", "cellZones.gz", "faceZones.gz", "pointZones.gz"}) {
    std::error_code error;
    std::filesystem::remove(folders.poly_mesh / stale, error);
    if(error)
      throw Input_error("write_OpenFOAM: cannot remove the stale '" + (folders.poly_mesh / stale).string() +
                        "': " + error.message());
  }
  const char* location = "constant/polyMesh";
  auto file = [&](const char* name) { return (folders.poly_mesh / name).string(); };
  const std::string note = "nPoints:" + std::to_string(mesh.number_of_vertices()) +
                           "  nCells:" + std::to_string(addressing.number_of_cells) +
                           "  nFaces:" + std::to_string(addressing.faces.size()) +
                           "  nInternalFaces:" + std::to_string(addressing.number_of_internal_faces());

  write_to_file(file("points"), writer, [&](std::ostream& os) {
    Text_writer out(os);
    write_FoamFile_header(out, "vectorField", location, "points");
    out << mesh.number_of_vertices() << "\n(\n";
    for(const auto& p : mesh.points())
      out << '(' << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z())
          << ")\n";
    out << ")\n";
  });
  write_to_file(file("faces"), writer, [&](std::ostream& os) {
    Text_writer out(os);
    write_FoamFile_header(out, "faceList", location, "faces");
    out << addressing.faces.size() << "\n(\n";
    for(const auto& f : addressing.faces) {
      out << f.size << '(';
      for(int i = 0; i < f.size; ++i)
        out << (i ? " " : "") << f.vertices[std::size_t(i)];
      out << ")\n";
    }
    out << ")\n";
  });
  auto write_labels = [&](const char* name, const std::vector<std::size_t>& labels) {
    write_to_file(file(name), writer, [&](std::ostream& os) {
      Text_writer out(os);
      write_FoamFile_header(out, "labelList", location, name, note);
      out << labels.size() << "\n(\n";
      for(std::size_t label : labels)
        out << label << '\n';
      out << ")\n";
    });
  };
  write_labels("owner", addressing.owner);
  write_labels("neighbour", addressing.neighbour);
  write_to_file(file("boundary"), writer, [&](std::ostream& os) {
    Text_writer out(os);
    write_FoamFile_header(out, "polyBoundaryMesh", location, "boundary");
    std::size_t patches = 0;
    for(std::size_t size : addressing.patch_size)
      patches += std::size_t(size > 0);
    out << patches << "\n(\n";
    for(std::size_t p = 0; p < mesh.number_of_patches(); ++p) {
      if(addressing.patch_size[p] == 0)
        continue; // OpenFOAM has no use for a patch without faces
      out << "    " << mesh.patch_names()[p] << "\n    {\n";
      if(is_wall[p])
        out << "        type            wall;\n        inGroups        List<word> 1(wall);\n";
      else
        out << "        type            patch;\n";
      out << "        nFaces          " << addressing.patch_size[p] << ";\n        startFace       "
          << addressing.patch_start[p] << ";\n    }\n";
    }
    out << ")\n";
  });

  if(!folders.new_case.empty())
    write_minimal_case_files(folders.new_case / "system");
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_OPENFOAM_WRITER_H
