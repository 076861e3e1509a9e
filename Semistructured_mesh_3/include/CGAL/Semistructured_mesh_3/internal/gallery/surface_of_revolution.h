// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Surfaces of revolution about an axis parallel to x, as structured grids:
// a closed profile (a nacelle wall) swept into a ring, or an open profile
// from the axis back to the axis (a centerbody) with a single vertex at each
// pole. The angle phi is measured from +z toward +y around the axis, so a half
// revolution phi in [0, pi] keeps y >= axis_y and its two end meridians lie
// exactly on the plane y = axis_y.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SURFACE_OF_REVOLUTION_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SURFACE_OF_REVOLUTION_H

#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/airfoil_sections.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

/// The axis (parallel to x through (0, axis_y, axis_z)) and the angles of a revolution.
struct Revolution
{
  double axis_y = 0, axis_z = 0;
  bool half = false; ///< phi in [0, pi] (else the full turn)
  int segments = 64; ///< steps of phi over the swept angle

  int number_of_angles() const { return half ? segments + 1 : segments; }
  /// cos and sin of the k-th angle, exact at 0 and pi.
  std::pair<double, double> cos_sin(int k) const
  {
    if(k == 0)
      return {1., 0.};
    if(half && k == segments)
      return {-1., 0.};
    const double phi = (half ? CGAL_PI : 2 * CGAL_PI) * k / segments;
    return {std::cos(phi), std::sin(phi)};
  }
  template <class GeomTraits>
  typename GeomTraits::Point_3 point(double x, double r, int k) const
  {
    const auto [c, s] = cos_sin(k);
    return typename GeomTraits::Point_3(x, axis_y + r * s, axis_z + r * c);
  }
};

/// Sweeps the closed profile `profile` (points (x, r), counterclockwise in
/// the (x, r) plane, r > 0) on patch `patch`, normals into the swept solid.
/// Returns the rings: `rings[k][i]` is profile point i at angle k.
template <class GeomTraits>
std::vector<Polyline> add_revolved_loop(Surface_builder<GeomTraits>& b, const Section& profile, const Revolution& rev,
                                        Patch_id patch)
{
  std::vector<Polyline> rings;
  for(int k = 0; k < rev.number_of_angles(); ++k) {
    Polyline ring;
    for(const Section_point& q : profile)
      ring.push_back(b.add_point(rev.point<GeomTraits>(q.x, q.y, k)));
    rings.push_back(ring);
  }
  std::vector<Polyline> grid = rings;
  if(!rev.half)
    grid.push_back(rings.front());
  // (d/ds) x (d/dphi) is the left normal of the profile: into a
  // counterclockwise profile's solid.
  b.add_grid(grid, true, false, patch);
  return rings;
}

/// Sweeps the open profile `profile` from a pole on the axis (first point,
/// r = 0) to a pole on the axis (last point), r > 0 between, the body below
/// it (toward the axis), normals into the body. Returns, for each profile
/// point, its row of vertices over the angles (one vertex at the poles).
template <class GeomTraits>
std::vector<Polyline> add_revolved_body(Surface_builder<GeomTraits>& b, const Section& profile, const Revolution& rev,
                                        Patch_id patch)
{
  std::vector<Polyline> rows;
  for(std::size_t i = 0; i < profile.size(); ++i) {
    Polyline row;
    if(i == 0 || i + 1 == profile.size()) {
      row.push_back(b.add_point(profile[i].x, rev.axis_y, rev.axis_z));
    } else {
      for(int k = 0; k < rev.number_of_angles(); ++k)
        row.push_back(b.add_point(rev.point<GeomTraits>(profile[i].x, profile[i].y, k)));
    }
    rows.push_back(row);
  }
  // (d/dphi) x (d/ds) is the right normal of the profile: toward the axis.
  b.add_grid(rows, !rev.half, false, patch);
  return rows;
}

/// The meridian loop of a revolved body on the plane of its end angles (half
/// revolution): pole, the phi = 0 meridian, pole, the phi = pi meridian back.
inline Polyline body_meridian_loop(const std::vector<Polyline>& rows)
{
  Polyline loop{rows.front()[0]};
  for(std::size_t i = 1; i + 1 < rows.size(); ++i)
    loop.push_back(rows[i].front());
  loop.push_back(rows.back()[0]);
  for(std::size_t i = rows.size() - 2; i >= 1; --i)
    loop.push_back(rows[i].back());
  return loop;
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_SURFACE_OF_REVOLUTION_H
