// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gmsh .msh surfaces: the file is parsed by `IO::read_gmsh()` (MSH 2.2 and
// 4.1); its triangles and quadrangles, named after their physical surfaces,
// become the soup (quadrangles split in two). Volume cells, if any, are
// ignored: only the surface is kept.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_MSH_SOUP_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_MSH_SOUP_H

#include <CGAL/Semistructured_mesh_3/internal/IO/Tagged_triangle_soup.h>
#include <CGAL/Semistructured_mesh_3/IO/read_gmsh.h>

#include <istream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {
namespace internal {

template <class K>
void read_MSH_soup(std::istream& in, Tagged_triangle_soup<typename K::Point_3>& soup)
{
  Hybrid_mesh_3<K> volume;
  IO::read_gmsh(in, volume, soup.source);
  soup.patch_names = volume.patch_names();
  for(std::size_t i = 0; i < volume.number_of_vertices(); ++i) {
    const auto& p = volume.point(Vertex_index(i));
    soup.add_point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()),
                   "node " + std::to_string(i));
  }
  std::size_t face = 0;
  for(const auto& t : volume.boundary_triangles()) {
    soup.add_polygon({t.vertices[0], t.vertices[1], t.vertices[2]}, t.patch, face,
                     "triangle " + std::to_string(face));
    ++face;
  }
  for(const auto& q : volume.boundary_quadrilaterals()) {
    soup.add_polygon({q.vertices[0], q.vertices[1], q.vertices[2], q.vertices[3]}, q.patch, face,
                     "quadrangle " + std::to_string(face));
    ++face;
  }
}

} // namespace internal
} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_IO_READ_MSH_SOUP_H
