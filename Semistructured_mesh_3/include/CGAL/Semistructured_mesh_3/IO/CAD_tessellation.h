// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The compiled CAD component (library Semistructured_mesh_3_CAD, through
// OpenCASCADE where it was found at build time): a CAD file tessellated into
// points and triangles with a face id each, the face names the file carries,
// and the exact surfaces and curves behind them. IO/read_CAD.h turns this
// into a validated Tagged_surface_mesh. No CGAL header here: OpenCASCADE's
// macros (Handle) cannot meet CGAL's in one translation unit.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_IO_CAD_TESSELLATION_H
#define CGAL_SEMISTRUCTURED_MESH_3_IO_CAD_TESSELLATION_H

#include <CGAL/Semistructured_mesh_3/Exact_surface_geometry.h>

#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {
struct Box_with_cylinder;
} // namespace gallery
} // namespace internal

namespace IO {

/// \ingroup PkgSemistructuredMesh3IO
/// How a CAD file is read (see `read_cad()`).
struct CAD_options
{
  /// The largest distance between the tessellation and the CAD surfaces, as a
  /// fraction of the diagonal of the model's bounding box (OpenCASCADE's
  /// linear deflection). The tessellation is the reference geometry of the
  /// B-rep: keep it well below the sizes you mesh at.
  double chord_tolerance = 1e-4;
  /// The largest angle, in degrees, between the normals of neighbouring
  /// triangles of a curved face (OpenCASCADE's angular deflection).
  double angular_tolerance = 5;
  /// Patches made of several faces: patch name -> face ids (1-based, the
  /// order of the faces in the file, as `face_ID` names them). Faces not
  /// listed keep the name the file gives them, or `face_ID`.
  std::map<std::string, std::vector<int>> patches;
  /// The length unit of the coordinates: empty keeps the file's own unit
  /// (no conversion), else one of "mm", "cm", "m", "in", "ft" (STEP and IGES;
  /// a .brep file has no unit and is read as it is).
  std::string length_unit;
};

/// \ingroup PkgSemistructuredMesh3IO
/// What a CAD file held and how it was tessellated.
struct CAD_summary
{
  std::string format;                 ///< "STEP", "IGES" or "BREP"
  std::string length_unit;            ///< the unit of the coordinates ("" for BREP)
  std::size_t number_of_solids = 0, number_of_shells = 0, number_of_faces = 0, number_of_edges = 0;
  std::size_t number_of_named_faces = 0; ///< faces whose name (or colour) the file carries
  std::size_t number_of_triangles = 0;
  double chord_tolerance = 0;          ///< the absolute linear deflection used
  double bbox_diagonal = 0;
  /// Each CAD face (index = face id - 1), filled by `read_cad()`: the ids
  /// `CAD_options::patches` takes, with what tells them apart.
  struct Face
  {
    std::string name;  ///< in the file ("" if none)
    std::string patch; ///< the patch it went to
    std::size_t triangles = 0;
    double area = 0;
    std::array<double, 3> centroid{{0, 0, 0}}; ///< of its tessellation
  };
  std::vector<Face> faces;
};

/// \ingroup PkgSemistructuredMesh3IO
/// A CAD file tessellated: shared points (faces meet watertight along their
/// CAD edges, which are tessellated once), triangles oriented out of the
/// solid, the CAD face of each triangle, and the exact geometry.
struct CAD_tessellation
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<int> triangle_faces;     ///< CAD face id (1-based) of each triangle
  std::vector<std::string> face_names; ///< name of face id i+1 in the file ("" where it has none)
  std::shared_ptr<const Exact_surface_geometry> exact_geometry;
  CAD_summary summary;
};

/// \ingroup PkgSemistructuredMesh3IO
/// True if this build reads and writes CAD files (it was built with OpenCASCADE).
bool cad_support();

/// \ingroup PkgSemistructuredMesh3IO
/// True if `filename` has a CAD extension: .step, .stp, .iges, .igs, .brep, .brp (any case).
bool is_cad_file(const std::string& filename);

/// \ingroup PkgSemistructuredMesh3IO
/// Reads and tessellates the CAD file `filename` (see `read_cad()`, which
/// most users want instead). Throws `Input_error` for a file that cannot be
/// read, holds no face, or a face that cannot be tessellated, and when the
/// build has no CAD support.
CAD_tessellation tessellate_cad_file(const std::string& filename, const CAD_options& options = CAD_options());

namespace internal {
/// Writes the gallery's box with a cylinder as a CAD solid with named faces
/// (STEP, IGES or BREP by the extension of `filename`).
void write_box_with_cylinder_cad(const Semistructured_mesh_3::internal::gallery::Box_with_cylinder& shape,
                                 const std::string& filename);
} // namespace internal

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_IO_CAD_TESSELLATION_H
