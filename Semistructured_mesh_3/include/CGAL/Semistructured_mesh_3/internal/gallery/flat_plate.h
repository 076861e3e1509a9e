// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gallery case `flat_plate`: the paper's laminar flat plate (§VII.H, Fig. 19),
// a two-dimensional boundary layer modelled in three dimensions: a thin slab
// whose floor is a symmetry plane ahead of the leading edge (x < 0) and the
// viscous plate behind it.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_FLAT_PLATE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_FLAT_PLATE_H

#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Surface_builder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/triangulate_face_with_holes.h>

#include <string>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace gallery {

inline Gallery_case flat_plate_case()
{
  Gallery_case c;
  c.name = "flat_plate";
  c.description = "The laminar flat plate (VII.H): a slab x in [-upstream, plate_length], y in [0, height], z in "
                  "[0, thickness]; its floor y = 0 is a symmetry plane for x < 0 and the viscous plate for x > 0 "
                  "(leading edge at the origin). A 2D case modelled in 3D: front and back are the slab's faces.";
  c.parameters = {{"plate_length", 1, 0.01, 1000, "length of the plate, from the leading edge to the outlet"},
                  {"upstream", 0.5, 0.01, 1000, "length of the symmetry floor ahead of the leading edge"},
                  {"height", 0.5, 0.01, 1000, "height of the domain above the plate (y)"},
                  {"thickness", 0.05, 0.001, 100, "slab thickness (z)"},
                  {"resolution", 80, 4, 2000, "segments along the plate (the step used everywhere)"}};
  c.viscous_patches = {"plate"};
  c.patch_names = {"back", "front", "inlet", "outlet", "symmetry", "plate", "farfield"};
  return c;
}

template <class GeomTraits>
Tagged_surface_mesh<GeomTraits> make_flat_plate(const Parameter_values& p)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  Surface_builder<GeomTraits> b("flat_plate");
  const double x0 = -p["upstream"], x1 = p["plate_length"], y1 = p["height"], z1 = p["thickness"];
  const double h = x1 / p.integer("resolution");
  const Patch_id back = b.patch("back"), front = b.patch("front"), inlet = b.patch("inlet"),
                 outlet = b.patch("outlet"), symmetry = b.patch("symmetry"), plate = b.patch("plate"),
                 farfield = b.patch("farfield");

  // corners c[ix][iy][iz] (ix: 0 inlet, 1 leading edge, 2 outlet; iy: floor, top; iz: back, front)
  std::size_t c[3][2][2];
  const double xs[3] = {x0, 0., x1};
  for(int ix = 0; ix < 3; ++ix)
    for(int iy = 0; iy < 2; ++iy)
      for(int iz = 0; iz < 2; ++iz)
        c[ix][iy][iz] = (ix == 1 && iy == 1) ? std::size_t(-1) /* no corner above the leading edge */ : b.add_point(xs[ix], iy ? y1 : 0., iz ? z1 : 0.);
  auto edge = [&](std::size_t from, std::size_t to) { return b.add_segment_with_spacing(from, to, h); };
  Polyline floor_upstream[2], floor_plate[2], top[2], inlet_vertical[2], outlet_vertical[2];
  for(int iz = 0; iz < 2; ++iz) {
    floor_upstream[iz] = edge(c[0][0][iz], c[1][0][iz]);
    floor_plate[iz] = edge(c[1][0][iz], c[2][0][iz]);
    top[iz] = edge(c[0][1][iz], c[2][1][iz]);
    inlet_vertical[iz] = edge(c[0][0][iz], c[0][1][iz]);
    outlet_vertical[iz] = edge(c[2][0][iz], c[2][1][iz]);
  }
  Polyline across[3][2]; // along z at (x, y): inlet floor/top, leading edge, outlet floor/top
  for(int ix = 0; ix < 3; ++ix)
    for(int iy = 0; iy < 2; ++iy)
      if(!(ix == 1 && iy == 1))
        across[ix][iy] = edge(c[ix][iy][0], c[ix][iy][1]);

  const Vector_3 ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  const std::string where = "gallery case flat_plate";
  // back (z = 0, normal -z) and front (z = thickness, normal +z)
  for(int iz = 0; iz < 2; ++iz) {
    const Polyline loop = join_loop(
      {floor_upstream[iz], floor_plate[iz], outlet_vertical[iz], reversed(top[iz]), reversed(inlet_vertical[iz])},
      where);
    add_planar_face(b, {loop}, Point_3(0, 0, iz ? z1 : 0.), ex, ey, h, iz == 0, iz ? front : back,
                    iz ? "front" : "back");
  }
  // floor (y = 0, normal -y = ex x ez): symmetry, then plate
  add_planar_face(b, {join_loop({floor_upstream[0], across[1][0], reversed(floor_upstream[1]), reversed(across[0][0])}, where)},
                  Point_3(0, 0, 0), ex, ez, h, false, symmetry, "symmetry");
  add_planar_face(b, {join_loop({floor_plate[0], across[2][0], reversed(floor_plate[1]), reversed(across[1][0])}, where)},
                  Point_3(0, 0, 0), ex, ez, h, false, plate, "plate");
  // top (y = height, normal +y)
  add_planar_face(b, {join_loop({top[0], across[2][1], reversed(top[1]), reversed(across[0][1])}, where)},
                  Point_3(0, y1, 0), ex, ez, h, true, farfield, "farfield");
  // inlet (x = -upstream, normal -x = -(ey x ez)) and outlet (normal +x)
  add_planar_face(b, {join_loop({inlet_vertical[0], across[0][1], reversed(inlet_vertical[1]), reversed(across[0][0])}, where)},
                  Point_3(x0, 0, 0), ey, ez, h, true, inlet, "inlet");
  add_planar_face(b, {join_loop({outlet_vertical[0], across[2][1], reversed(outlet_vertical[1]), reversed(across[2][0])}, where)},
                  Point_3(x1, 0, 0), ey, ez, h, false, outlet, "outlet");
  return b.build();
}

} // namespace gallery
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_GALLERY_FLAT_PLATE_H
