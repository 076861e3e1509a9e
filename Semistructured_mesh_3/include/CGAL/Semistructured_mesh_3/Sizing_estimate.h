// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sizing_estimate: what a sizing field is expected to make on its B-rep
// (surface triangles, tetrahedra), computed before meshing so that long work
// is announced or refused with the estimate.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_SIZING_ESTIMATE_H
#define CGAL_SEMISTRUCTURED_MESH_3_SIZING_ESTIMATE_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Sizing_field.h>

#include <CGAL/Side_of_triangle_mesh.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Ref
/// An estimate of what a field makes on its B-rep: surface triangles, and
/// tetrahedra from the volume integral of 1 / (h^3 / (6 sqrt 2)) (the volume
/// of the regular tetrahedron of edge h) over a grid of the bounding box.
struct Sizing_estimate
{
  double surface_triangles = 0;
  double tetrahedra = 0;
  double cells(double prisms) const { return tetrahedra + surface_triangles + prisms; }
};

/// \ingroup PkgSemistructuredMesh3Ref
/// What `field` is expected to make on `brep` (see `Sizing_estimate`): what
/// `make_semistructured_mesh_3()` compares with `max_cells` before meshing,
/// for a caller to announce long work. O(24^3) point queries of the field.
template <class K>
Sizing_estimate estimate_sizing(const Brep<K>& brep, const Semistructured_mesh_3::Sizing_field<K>& field)
{
  Sizing_estimate e;
  e.surface_triangles = field.estimated_surface_triangles();
  const CGAL::Side_of_triangle_mesh<typename Brep<K>::Reference_mesh, K> inside(brep.reference_mesh());
  const CGAL::Bbox_3 box = brep.bbox();
  const int n = 24;
  double cell_volume = 1;
  for(int k = 0; k < 3; ++k)
    cell_volume *= (box.max(k) - box.min(k)) / n;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k) {
        const typename K::Point_3 p(box.xmin() + (i + 0.5) * (box.xmax() - box.xmin()) / n,
                                    box.ymin() + (j + 0.5) * (box.ymax() - box.ymin()) / n,
                                    box.zmin() + (k + 0.5) * (box.zmax() - box.zmin()) / n);
        if(inside(p) != CGAL::ON_BOUNDED_SIDE)
          continue;
        const double h = field(p);
        e.tetrahedra += cell_volume / (h * h * h / (6 * std::sqrt(2.0)));
      }
  return e;
}

/// \ingroup PkgSemistructuredMesh3Ref
/// `n` rounded to a whole number as text ("%.0f"), or in 3 significant digits from 1e12.
inline std::string approximate_count(double n)
{
  char text[32];
  if(n < 1e12)
    std::snprintf(text, sizeof text, "%.0f", n);
  else
    std::snprintf(text, sizeof text, "%.3g", n);
  return text;
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_SIZING_ESTIMATE_H
