// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The state every step of the fill works on: the vertices (the front's first,
// then the ones added inside), the front, the tetrahedra and the sizing field,
// and the two operations that keep front and tetrahedra consistent.
//
// Adding a positive tetrahedron: each of its outward faces either is on the
// front with that orientation (the tetrahedron closes it) or becomes a front
// face, reversed (it now bounds the empty part). Removing one is the mirror
// image. So at every moment the front is exactly the boundary between filled
// and empty, and the input faces reappear on it whenever their tetrahedron is
// removed: the given boundary can never be lost.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FILL_STATE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FILL_STATE_H

#include <CGAL/Semistructured_mesh_3/Fill_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Front.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/Sizing_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Tetrahedron_store.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// The mean ratio under which a tetrahedron is flat to the precision of its
/// coordinates (height below about 1e-9 of its size): exactly positive maybe,
/// but its face normals are rounding noise, and OpenFOAM's checkMesh finds such
/// a cell open. No stage of the fill makes one, not even to close a fold.
constexpr double numerically_flat_quality = 1e-6;

/// Settings of the fill (from the named parameters, plus tuned constants).
struct Fill_settings
{
  double growth_rate = 1.25;
  int max_retreat_rounds = 8;
  int optimization_passes = 3;
  // Minimum mean ratio accepted for a candidate, by number of previous failures of its face.
  std::array<double, 4> quality_floor{{0.25, 0.12, 0.03, numerically_flat_quality}};
  // Smallest dihedral angle (degrees) accepted, by number of failures: the mean ratio
  // alone lets some caps and needles through.
  std::array<double, 4> dihedral_floor{{12.0, 8.0, 3.0, 1.0}};
  // Search radius around the ideal point, in target lengths, by number of failures.
  std::array<double, 4> search_radius{{0.9, 1.4, 2.5, 3.5}};
};

template <class GT>
struct Fill_state
{
  using Point_3 = typename GT::Point_3;

  std::vector<Point_3> points;        // local vertices
  std::vector<double> target_size;    // sizing field at each vertex
  std::size_t number_of_front_vertices = 0; // local ids below this are input vertices: never moved
  Front<Point_3> front{points};
  Tetrahedron_store tetrahedra;
  Sizing_field<Point_3> sizing;
  Fill_settings settings;
  Fill_report report;

  bool is_input_vertex(Local_vertex v) const { return v < number_of_front_vertices; }

  Local_vertex add_vertex(const Point_3& p)
  {
    points.push_back(p);
    target_size.push_back(sizing(p));
    return Local_vertex(points.size() - 1);
  }

  /// Adds the positive tetrahedron `v` and updates the front around it.
  Tetrahedron_id add_tetrahedron(const std::array<Local_vertex, 4>& v)
  {
    for(const auto& f : Tetrahedron_store::face) {
      const Local_vertex a = v[std::size_t(f[0])], b = v[std::size_t(f[1])], c = v[std::size_t(f[2])];
      const Face_id closed = front.find_oriented(a, b, c);
      if(closed != no_face)
        front.remove(closed);
      else
        front.add(a, c, b);
    }
    return tetrahedra.add(v);
  }

  /// Removes tetrahedron `t`; its faces that bounded filled space return to the front.
  void remove_tetrahedron(Tetrahedron_id t)
  {
    const std::array<Local_vertex, 4> v = tetrahedra[t].v;
    for(const auto& f : Tetrahedron_store::face) {
      const Local_vertex a = v[std::size_t(f[0])], b = v[std::size_t(f[1])], c = v[std::size_t(f[2])];
      const Face_id opened = front.find_oriented(a, c, b);
      if(opened != no_face)
        front.remove(opened);
      else
        front.add(a, b, c);
    }
    tetrahedra.remove(t);
  }
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FILL_STATE_H
