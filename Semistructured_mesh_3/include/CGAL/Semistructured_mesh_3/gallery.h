// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The geometry gallery: the paper's test cases (§VII), built in code as fine,
// closed, tagged reference surfaces with named patches. Each case is in its
// own file under internal/gallery/.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_GALLERY_H
#define CGAL_SEMISTRUCTURED_MESH_3_GALLERY_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Gallery_case.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/annular_cascade.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/box_cylinder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/cylinder_slab.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/flat_plate.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/half_nacelle.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/lobed_mixer.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/transition_duct.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/turbine_vane.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/wing_pylon_nacelle.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Gallery
/// The built-in geometries, in a fixed order, with their parameters, their
/// patches and the patches that are viscous by default.
inline const std::vector<Gallery_case>& gallery_cases()
{
  static const std::vector<Gallery_case> cases = {
    internal::gallery::box_cylinder_case("box_cylinder", 90, 0),
    internal::gallery::box_cylinder_case("leaned_cylinder", 45, 1),
    internal::gallery::flat_plate_case(),
    internal::gallery::cylinder_slab_case(),
    internal::gallery::annular_cascade_case(),
    internal::gallery::turbine_vane_case(),
    internal::gallery::half_nacelle_case(),
    internal::gallery::transition_duct_case(),
    internal::gallery::lobed_mixer_case(),
    internal::gallery::wing_pylon_nacelle_case(),
  };
  return cases;
}

/// \ingroup PkgSemistructuredMesh3Gallery
/// Builds the reference surface of a gallery case.
///
/// `spec` is `NAME` or `NAME?p1=v1&p2=v2...`, with or without a leading
/// `gallery:`, where `NAME` is one of `gallery_cases()` and each `p` one of
/// its parameters (the others keep their default).
///
/// The surface bounds the fluid domain: it is closed, 2-manifold, oriented
/// with its normals out of the fluid, free of self-intersections and of
/// degenerate triangles; every face carries one of the case's named patches.
/// Curved surfaces are tessellated finely (parameter `resolution`) with their
/// vertices on the analytic surface; sharp features (box edges, sharp leading
/// and trailing edges) are edges of the mesh.
///
/// \throws Input_error for an unknown case or parameter, a value that is not a
///         finite number or lies outside the parameter's range, or a
///         combination of values that makes no valid geometry; the message
///         names the fault and lists what is accepted.
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
Tagged_surface_mesh<GeomTraits> make_gallery_surface(const std::string& spec)
{
  namespace G = internal::gallery;
  const G::Parameter_values values = G::parse_gallery_spec(spec, gallery_cases());
  const std::string& name = values.gallery_case().name;
  if(name == "box_cylinder" || name == "leaned_cylinder")
    return G::make_box_cylinder<GeomTraits>(values);
  if(name == "flat_plate")
    return G::make_flat_plate<GeomTraits>(values);
  if(name == "cylinder_slab")
    return G::make_cylinder_slab<GeomTraits>(values);
  if(name == "annular_cascade")
    return G::make_annular_cascade<GeomTraits>(values);
  if(name == "turbine_vane")
    return G::make_turbine_vane<GeomTraits>(values);
  if(name == "half_nacelle")
    return G::make_half_nacelle<GeomTraits>(values);
  if(name == "transition_duct")
    return G::make_transition_duct<GeomTraits>(values);
  if(name == "lobed_mixer")
    return G::make_lobed_mixer<GeomTraits>(values);
  if(name == "wing_pylon_nacelle")
    return G::make_wing_pylon_nacelle<GeomTraits>(values);
  throw Error("gallery case " + name + " has no builder (internal error)");
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_GALLERY_H
