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
#include <CGAL/Semistructured_mesh_3/IO/CAD_tessellation.h>
#include <CGAL/Semistructured_mesh_3/Tagged_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/annular_cascade.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/box_cylinder.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/cylinder_near_floor.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/cylinder_slab.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/cylinder_wake.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/flat_plate.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/half_nacelle.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/lobed_mixer.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/parse_gallery_spec.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/pipe_bend.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/slotted_wing.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/sphere_farfield.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/transition_duct.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/turbine_vane.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/two_spheres.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/wing_pylon_nacelle.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Gallery
/// The built-in geometries, in a fixed order, with their parameters, their
/// patches and the patches that are viscous by default.
inline const std::vector<Gallery_case>& gallery_cases()
{
  // every case takes `merged`: its patches merged by kind
  const auto merged = [](Gallery_case c, std::map<std::string, std::string> kinds) {
    std::string what;
    std::map<std::string, std::vector<std::string>> parts;
    for(const auto& [patch, kind] : kinds)
      parts[kind].push_back(patch);
    for(const auto& [kind, patches] : parts) {
      what += std::string(what.empty() ? "" : "; ") + kind + " = ";
      for(std::size_t i = 0; i < patches.size(); ++i)
        what += (i == 0 ? "" : " + ") + patches[i];
    }
    c.parameters.push_back({"merged", 0, 0, 1, "1: patches merged by kind, as a CFD user names them (" + what + ")"});
    c.merged_by_kind = std::move(kinds);
    return c;
  };
  static const std::vector<Gallery_case> cases = {
    merged(internal::gallery::box_cylinder_case("box_cylinder", 90, 0),
           {{"side_left", "side"}, {"side_right", "side"}, {"ceiling", "side"}}),
    merged(internal::gallery::box_cylinder_case("leaned_cylinder", 45, 1),
           {{"symmetry", "side"}, {"side_right", "side"}, {"ceiling", "side"}}),
    merged(internal::gallery::flat_plate_case(), {{"back", "sides"}, {"front", "sides"}}),
    merged(internal::gallery::cylinder_slab_case(), {{"back", "sides"}, {"front", "sides"}}),
    merged(internal::gallery::annular_cascade_case(), {{"periodic_lower", "periodic"}, {"periodic_upper", "periodic"}}),
    merged(internal::gallery::turbine_vane_case(), {{"periodic_lower", "periodic"}, {"periodic_upper", "periodic"}}),
    merged(internal::gallery::half_nacelle_case(),
           {{"inlet", "farfield"}, {"outlet", "farfield"}, {"farfield", "farfield"}}),
    merged(internal::gallery::transition_duct_case(), {{"inlet", "ends"}, {"outlet", "ends"}}),
    merged(internal::gallery::lobed_mixer_case(), {{"inlet_core", "inlet"}, {"inlet_bypass", "inlet"}}),
    merged(internal::gallery::wing_pylon_nacelle_case(),
           {{"inlet", "farfield"}, {"outlet", "farfield"}, {"farfield", "farfield"}}),
    merged(internal::gallery::pipe_bend_case(), {{"inlet", "ends"}, {"outlet", "ends"}}),
    merged(internal::gallery::two_spheres_case(),
           {{"inlet", "farfield"}, {"outlet", "farfield"}, {"farfield", "farfield"}}),
    merged(internal::gallery::cylinder_near_floor_case(),
           {{"inlet", "farfield"}, {"outlet", "farfield"}, {"top", "farfield"}}),
    merged(internal::gallery::slotted_wing_case(),
           {{"inlet", "farfield"}, {"outlet", "farfield"}, {"farfield", "farfield"}}),
    merged(internal::gallery::cylinder_wake_case(), {{"top", "farfield"}, {"bottom", "farfield"}}),
    merged(internal::gallery::sphere_farfield_case(), {{"inlet", "farfield"}, {"outlet", "farfield"}}),
  };
  return cases;
}

namespace internal {
namespace gallery {

/// The patches of `surface` renamed by `names` (old name -> new name; the
/// others keep theirs): patches given the same name become one.
template <class GeomTraits>
void merge_patches(Tagged_surface_mesh<GeomTraits>& surface, const std::map<std::string, std::string>& names)
{
  std::vector<std::string> merged;
  std::vector<Patch_id> new_id;
  for(const std::string& name : surface.patch_names()) {
    const auto renamed = names.find(name);
    new_id.push_back(add_patch_name(merged, renamed == names.end() ? name : renamed->second));
  }
  auto patches = surface.patch_map();
  for(auto f : surface.mesh().faces())
    put(patches, f, new_id[std::size_t(get(patches, f))]);
  surface.patch_names() = merged;
}

/// `name` as the specification's surface names it.
inline std::string patch_name_in(const Parameter_values& values, const std::string& name)
{
  if(values.integer("merged") != 1)
    return name;
  const auto& kinds = values.gallery_case().merged_by_kind;
  const auto found = kinds.find(name);
  return found == kinds.end() ? name : found->second;
}

} // namespace gallery
} // namespace internal

/// \ingroup PkgSemistructuredMesh3Gallery
/// The gallery case `spec` names (see `make_gallery_surface()`), with its
/// patch names, viscous patches and patch sizes as the surface of that
/// specification names them (merged by kind with `merged=1`).
inline Gallery_case gallery_case_of_spec(const std::string& spec)
{
  namespace G = internal::gallery;
  const G::Parameter_values values = G::parse_gallery_spec(spec, gallery_cases());
  Gallery_case c = values.gallery_case();
  std::vector<std::string> names;
  for(const std::string& name : c.patch_names)
    internal::add_patch_name(names, G::patch_name_in(values, name));
  c.patch_names = names;
  std::vector<std::string> viscous;
  for(const std::string& name : c.viscous_patches)
    internal::add_patch_name(viscous, G::patch_name_in(values, name));
  c.viscous_patches = viscous;
  std::map<std::string, double> sizes;
  for(const auto& [name, length] : c.patch_edge_lengths) {
    auto [entry, added] = sizes.emplace(G::patch_name_in(values, name), length);
    if(!added)
      entry->second = (std::min)(entry->second, length);
  }
  c.patch_edge_lengths = sizes;
  return c;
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
  Tagged_surface_mesh<GeomTraits> surface;
  if(name == "box_cylinder" || name == "leaned_cylinder")
    surface = G::make_box_cylinder<GeomTraits>(values);
  else if(name == "flat_plate")
    surface = G::make_flat_plate<GeomTraits>(values);
  else if(name == "cylinder_slab")
    surface = G::make_cylinder_slab<GeomTraits>(values);
  else if(name == "annular_cascade")
    surface = G::make_annular_cascade<GeomTraits>(values);
  else if(name == "turbine_vane")
    surface = G::make_turbine_vane<GeomTraits>(values);
  else if(name == "half_nacelle")
    surface = G::make_half_nacelle<GeomTraits>(values);
  else if(name == "transition_duct")
    surface = G::make_transition_duct<GeomTraits>(values);
  else if(name == "lobed_mixer")
    surface = G::make_lobed_mixer<GeomTraits>(values);
  else if(name == "wing_pylon_nacelle")
    surface = G::make_wing_pylon_nacelle<GeomTraits>(values);
  else if(name == "pipe_bend")
    surface = G::make_pipe_bend<GeomTraits>(values);
  else if(name == "two_spheres")
    surface = G::make_two_spheres<GeomTraits>(values);
  else if(name == "cylinder_near_floor")
    surface = G::make_cylinder_near_floor<GeomTraits>(values);
  else if(name == "slotted_wing")
    surface = G::make_slotted_wing<GeomTraits>(values);
  else if(name == "cylinder_wake")
    surface = G::make_cylinder_wake<GeomTraits>(values);
  else if(name == "sphere_farfield")
    surface = G::make_sphere_farfield<GeomTraits>(values);
  else
    throw Error("gallery case " + name + " has no builder (internal error)");
  if(values.integer("merged") == 1)
    G::merge_patches(surface, values.gallery_case().merged_by_kind);
  return surface;
}

/// \ingroup PkgSemistructuredMesh3Gallery
/// The gallery cases that `write_gallery_cad()` can write: those made of CAD
/// primitives (a box, a cylinder and a boolean cut).
inline std::vector<std::string> gallery_cases_with_cad()
{
  return {"box_cylinder", "leaned_cylinder", "cylinder_slab", "cylinder_near_floor", "cylinder_wake"};
}

namespace internal {
namespace gallery {

/// The box and cylinder of a specification of one of `gallery_cases_with_cad()`,
/// its patch names as the specification names them (merged by kind with merged=1); none for another case.
inline std::optional<Box_with_cylinder> box_with_cylinder_of_spec(const std::string& spec)
{
  const Parameter_values values = parse_gallery_spec(spec, gallery_cases());
  const std::string& name = values.gallery_case().name;
  Box_with_cylinder g;
  if(name == "box_cylinder" || name == "leaned_cylinder")
    g = box_cylinder_geometry(values);
  else if(name == "cylinder_slab")
    g = cylinder_slab_geometry(values);
  else if(name == "cylinder_near_floor")
    g = cylinder_near_floor_geometry(values);
  else if(name == "cylinder_wake")
    g = cylinder_wake_geometry(values);
  else
    return std::nullopt;
  for(std::string* patch : {&g.floor, &g.ceiling, &g.inlet, &g.outlet, &g.side_low_y, &g.side_high_y, &g.symmetry,
                            &g.cylinder})
    *patch = patch_name_in(values, *patch);
  return g;
}

} // namespace gallery
} // namespace internal

/// \ingroup PkgSemistructuredMesh3Gallery
///
/// Writes the gallery case `spec` (see `make_gallery_surface()`) as a CAD
/// solid: STEP (.step, .stp) and IGES (.iges, .igs) with each face named
/// after its patch, OpenCASCADE BREP (.brep) without names. Only the cases of
/// `gallery_cases_with_cad()` have a CAD form; their faces are the exact
/// planes and cylinder that the triangulated case samples. Needs the compiled
/// component `CGAL::Semistructured_mesh_3_CAD` built with OpenCASCADE.
///
/// \throws Input_error for a case with no CAD form (naming those that have
///         one), an unknown extension, a build without OpenCASCADE, or a file
///         that cannot be written.
inline void write_gallery_cad(const std::string& spec, const std::string& filename)
{
  const std::optional<internal::gallery::Box_with_cylinder> shape = internal::gallery::box_with_cylinder_of_spec(spec);
  if(!shape) {
    std::string cases;
    for(const std::string& c : gallery_cases_with_cad())
      cases += (cases.empty() ? "" : ", ") + c;
    throw Input_error("gallery case '" + spec + "' has no CAD form (only " + cases +
                      " are made of CAD primitives); write it as a tagged surface (.stl) instead");
  }
  IO::internal::write_box_with_cylinder_cad(*shape, filename);
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_GALLERY_H
