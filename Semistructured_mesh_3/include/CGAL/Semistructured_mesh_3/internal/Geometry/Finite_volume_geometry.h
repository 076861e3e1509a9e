// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Face centres and area vectors, cell centres and volumes, non-orthogonality
// and skewness, computed the way OpenFOAM computes them
// (primitiveMeshFaceCentresAndAreas, primitiveMeshCellCentresAndVols,
// primitiveMeshTools), so that our quality numbers match `checkMesh`'s:
// - a triangle: centroid and half the cross product;
// - a polygon: a fan of triangles around the mean of its points, the centre
//   being the area-weighted mean of the fan's centroids;
// - a cell: an estimated centre (mean of its face centres), then a pyramid on
//   each face from it; centre and volume from the pyramids.
// These are measurements in doubles, never decisions.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_FINITE_VOLUME_GEOMETRY_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_FINITE_VOLUME_GEOMETRY_H

#include <CGAL/Semistructured_mesh_3/internal/Geometry/Vector_3d.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// OpenFOAM's ROOTVSMALL and VSMALL (double precision).
constexpr double root_very_small = 1.0e-150;
constexpr double very_small = 1.0e-300;

struct Face_centre_and_area
{
  Vector_3d centre, area; // area: the area vector, by the right-hand rule
};

/// The centre and area vector of the polygon `p[0..n-1]` (OpenFOAM's formula).
inline Face_centre_and_area face_centre_and_area(const Vector_3d* p, int n)
{
  Face_centre_and_area result;
  if(n == 3) {
    result.centre = (p[0] + p[1] + p[2]) * (1.0 / 3.0);
    result.area = (p[1] - p[0]).cross(p[2] - p[0]) * 0.5;
    return result;
  }
  Vector_3d mean = p[0];
  for(int i = 1; i < n; ++i)
    mean += p[i];
  mean = mean * (1.0 / n);
  Vector_3d sum_normals, sum_weighted_centres;
  double sum_areas = 0;
  for(int i = 0; i < n; ++i) {
    const Vector_3d& next = p[(i + 1) % n];
    const Vector_3d centre = p[i] + next + mean;
    const Vector_3d normal = (next - p[i]).cross(mean - p[i]);
    const double area = normal.length();
    sum_normals += normal;
    sum_areas += area;
    sum_weighted_centres += centre * area;
  }
  if(sum_areas < root_very_small) {
    result.centre = mean;
    return result;
  }
  result.centre = sum_weighted_centres * (1.0 / (3.0 * sum_areas));
  result.area = sum_normals * 0.5;
  return result;
}

/// The sum of the areas of the fan triangles of a polygon about its centre,
/// the denominator of OpenFOAM's face flatness.
inline double fan_area(const Vector_3d* p, int n, const Vector_3d& centre)
{
  double sum = 0;
  for(int i = 0; i < n; ++i)
    sum += ((p[(i + 1) % n] - p[i]).cross(centre - p[i]) * 0.5).length();
  return sum;
}

struct Cell_centre_and_volume
{
  Vector_3d centre;
  double volume = 0;
};

/// The centre and volume of a cell from its faces, each with its area vector
/// pointing out of the cell (OpenFOAM's formula).
inline Cell_centre_and_volume cell_centre_and_volume(const Face_centre_and_area* faces, int number_of_faces)
{
  Vector_3d estimate;
  for(int f = 0; f < number_of_faces; ++f)
    estimate += faces[f].centre;
  estimate = estimate * (1.0 / number_of_faces);
  Cell_centre_and_volume result;
  double volume3 = 0;
  for(int f = 0; f < number_of_faces; ++f) {
    const double pyramid_volume3 = faces[f].area.dot(faces[f].centre - estimate);
    const Vector_3d pyramid_centre = faces[f].centre * 0.75 + estimate * 0.25;
    result.centre += pyramid_centre * pyramid_volume3;
    volume3 += pyramid_volume3;
  }
  if(std::abs(volume3) > very_small)
    result.centre = result.centre * (1.0 / volume3);
  else
    result.centre = estimate;
  result.volume = volume3 / 3.0;
  return result;
}

/// Cosine of the non-orthogonality angle of a face with area vector `area`
/// pointing from the owner's centre to the neighbour's.
inline double face_orthogonality(const Vector_3d& owner_centre, const Vector_3d& neighbour_centre,
                                 const Vector_3d& area)
{
  const Vector_3d d = neighbour_centre - owner_centre;
  return d.dot(area) / (d.length() * area.length() + root_very_small);
}

// The normalised skewness of primitiveMeshTools::faceSkewness: the offset of
// the face centre from the line of the centres, over the distance from the
// face centre to the face's edge in that direction (at least `fraction` |d|).
inline double normalised_skewness(const Vector_3d& centre_to_face, const Vector_3d& d, const Face_centre_and_area& f,
                                  const Vector_3d* points, int n, double fraction)
{
  const Vector_3d offset = centre_to_face - d * (f.area.dot(centre_to_face) / (f.area.dot(d) + root_very_small));
  const Vector_3d direction = offset * (1.0 / (offset.length() + root_very_small));
  double extent = fraction * d.length() + root_very_small;
  for(int i = 0; i < n; ++i)
    extent = (std::max)(extent, std::abs(direction.dot(points[i] - f.centre)));
  return offset.length() / extent;
}

/// Skewness of an interior face (`f.area` from owner to neighbour).
inline double interior_face_skewness(const Vector_3d& owner_centre, const Vector_3d& neighbour_centre,
                                     const Face_centre_and_area& f, const Vector_3d* points, int n)
{
  return normalised_skewness(f.centre - owner_centre, neighbour_centre - owner_centre, f, points, n, 0.2);
}

/// Skewness of a boundary face: as if the cell were mirrored across it.
inline double boundary_face_skewness(const Vector_3d& owner_centre, const Face_centre_and_area& f,
                                     const Vector_3d* points, int n)
{
  const Vector_3d centre_to_face = f.centre - owner_centre;
  const Vector_3d normal = f.area * (1.0 / (f.area.length() + root_very_small));
  const Vector_3d d = normal * normal.dot(centre_to_face);
  return normalised_skewness(centre_to_face, d, f, points, n, 0.4);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GEOMETRY_FINITE_VOLUME_GEOMETRY_H
