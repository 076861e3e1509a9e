// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Box_with_cylinder: the sizes and patch names of the gallery's box with a
// (possibly leaned, possibly halved) circular cylinder between its floor and
// ceiling. Plain data, so that the CAD writer (which cannot include CGAL's
// headers next to OpenCASCADE's) builds the same shape as the triangulated case.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_WITH_CYLINDER_SHAPE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_WITH_CYLINDER_SHAPE_H

#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

/// Sizes and names of a box with a cylinder between its floor and ceiling.
struct Box_with_cylinder
{
  double x_min = 0, y_min = 0, z_min = 0; ///< corner of the (full) box
  double length = 4, width = 2, height = 1; ///< extents along x, y, z
  double radius = 0.25;
  double angle_degrees = 90;   ///< between the axis and the floor; the axis leans toward +x
  double floor_center_x = 1.5; ///< the axis meets the floor at (floor_center_x, center_y, z_min)
  double center_y = 1;
  bool half = false;           ///< keep only y >= center_y, with a symmetry plane through the axis
  int segments = 192;          ///< around the full cylinder
  double plane_spacing = 0.05; ///< along the box edges and inside the planar faces
  double axial_spacing = 0.1;  ///< between the cylinder's rows, along its axis
  std::string floor = "floor", ceiling = "ceiling", inlet = "inlet", outlet = "outlet";
  std::string side_low_y = "side_left", side_high_y = "side_right", symmetry = "symmetry", cylinder = "cylinder";
  std::string case_name = "box_cylinder"; ///< names the model in files and messages
};

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_BOX_WITH_CYLINDER_SHAPE_H
