// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_surface(): the conforming surface triangulation of all the patches of
// a B-rep (stage 1 of the manual's pipeline page), every vertex classified on a B-rep
// vertex, edge or surface and lying on the reference geometry.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_MESH_SURFACE_H
#define CGAL_SEMISTRUCTURED_MESH_3_MESH_SURFACE_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Semistructured_mesh_default_visitor.h>
#include <CGAL/Semistructured_mesh_3/internal/Surface_meshing/check_surface_sheets.h>
#include <CGAL/Semistructured_mesh_3/internal/Surface_meshing/improve_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/internal/Surface_meshing/mesh_brep_surfaces_with_Mesh_3.h>
#include <CGAL/Semistructured_mesh_3/Sizing_field.h>
#include <CGAL/Semistructured_mesh_3/internal/named_parameters.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/sizing_parameters.h>
#include <CGAL/Semistructured_mesh_3/internal/Surface_meshing/remesh_brep_surfaces.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/surface_sizing.h>
#include <CGAL/Semistructured_mesh_3/surface_mesh_quality.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/exceptions.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <type_traits>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Brep
/// Selects Mesh_3 (polyhedral domain with features, surface facets only) as
/// the surface mesher of `mesh_surface()`: the default. Its size fields
/// follow per-patch lengths and curvature, and it gave a valid mesh on every
/// gallery case (see the user manual for the comparison). Mesh_3 takes about
/// a minute to compile: call `mesh_surface()` in few translation units.
struct Mesh_3_tag {};

/// \ingroup PkgSemistructuredMesh3Brep
/// Selects PMP isotropic remeshing of the reference mesh as the surface
/// mesher of `mesh_surface()`: compiles fast and keeps the topology of the
/// reference by construction, but follows only one length per patch and
/// folds where that length is too coarse for the curvature.
struct Isotropic_remeshing_tag {};

namespace internal {

/// What the field adds to the per-patch lengths of the surface, for Mesh_3's
/// size functors: nothing when it has no part that varies in space (the mesh
/// is then the one of the per-patch lengths alone), else the field's size at
/// a point with the surface's expected number of vertices.
template <class K>
Point_sizes<typename K::Point_3> point_sizes(const Semistructured_mesh_3::Sizing_field<K>& field)
{
  Point_sizes<typename K::Point_3> sizes;
  if(field.has_point_parts() || field.number_of_gap_refinements() > 0) {
    sizes.size = [&field](const typename K::Point_3& p) { return field.point_size(p); };
    sizes.expected_vertices = field.estimated_surface_triangles() / 2;
  }
  return sizes;
}

/// Isotropic remeshing follows one length per patch (CGAL 5.5): with a field
/// that varies, each patch takes the smallest size the field asks for on it
/// (sampled on the reference faces), finer than needed away from the
/// refinement but never coarser.
template <class K>
std::vector<double> remeshing_lengths(const Brep<K>& brep, std::vector<double> lengths,
                                      const Semistructured_mesh_3::Sizing_field<K>& field)
{
  if(!(field.has_point_parts() || field.number_of_gap_refinements() > 0))
    return lengths;
  for(std::size_t s = 0; s < brep.number_of_surfaces(); ++s)
    sample_reference_faces(
      brep, brep.surface(s).faces, 4.0, 5,
      [&](const Vector_3d& c, typename Brep<K>::face_descriptor) {
        return (std::min)(lengths[s], field.point_size(typename K::Point_3(c.x, c.y, c.z)));
      },
      [&](const Vector_3d&, double, typename Brep<K>::face_descriptor, double h) {
        lengths[s] = (std::min)(lengths[s], h);
      });
  return lengths;
}

/// The engine behind `mesh_surface()` for a mesher tag (specialized per tag).
template <class MesherTag, class K>
struct Surface_mesher_engine;

template <class K>
struct Surface_mesher_engine<Isotropic_remeshing_tag, K>
{
  static Classified_surface_mesh<K> run(const Brep<K>& brep, const std::vector<double>& surface_lengths,
                                        const Surface_sizing&, const Semistructured_mesh_3::Sizing_field<K>& field,
                                        unsigned int iterations)
  {
    return remesh_brep_surfaces(brep, remeshing_lengths(brep, surface_lengths, field), iterations);
  }
};

template <class K>
struct Surface_mesher_engine<Mesh_3_tag, K>
{
  static Classified_surface_mesh<K> run(const Brep<K>& brep, const std::vector<double>& surface_lengths,
                                        const Surface_sizing& sizing,
                                        const Semistructured_mesh_3::Sizing_field<K>& field, unsigned int)
  {
    return mesh_brep_surfaces_with_Mesh_3(brep, surface_lengths, sizing, {}, point_sizes(field));
  }
};

/// Throws `Meshing_error` naming the first defect of `out`: a border, a
/// non-manifold vertex, crossing faces (exact PMP test), or a B-rep edge that
/// is not one chain of mesh edges. Nothing invalid leaves `mesh_surface()`.
template <class K>
void check_surface_mesh(const Brep<K>& brep, const Classified_surface_mesh<K>& out)
{
  const auto& mesh = out.mesh();
  for(auto h : mesh.halfedges())
    if(mesh.is_border(h))
      throw Meshing_error("surface meshing: the mesh is not closed (a border edge at (" +
                          std::to_string(CGAL::to_double(mesh.point(mesh.target(h)).x())) + ", " +
                          std::to_string(CGAL::to_double(mesh.point(mesh.target(h)).y())) + ", " +
                          std::to_string(CGAL::to_double(mesh.point(mesh.target(h)).z())) + "))");
  if(const std::size_t n = number_of_non_manifold_vertices(mesh))
    throw Meshing_error("surface meshing: " + std::to_string(n) + " non-manifold vertices");
  if(CGAL::Polygon_mesh_processing::does_self_intersect<Semistructured_mesh_3::internal::Parallel_if_safe_tag<K>>(mesh))
    throw Meshing_error("surface meshing: faces cross each other (parts of the model thinner than the sizes?)");
  for(std::size_t e = 0; e < brep.number_of_edges(); ++e)
    if(!edge_is_one_chain(brep, out, e))
      throw Meshing_error("surface meshing: " + describe_brep_edge(brep, e) + " is not one chain of mesh edges");
}

// The faces of `out` turned against the reference: along the smooth normal of their surface at each of their
// vertices inside the surface (which lie on the reference, on their own side of a wall however thin), or at
// the centroid for a face with no such vertex.
template <class K>
std::size_t faces_against_the_reference(const Brep<K>& brep, const Classified_surface_mesh<K>& out)
{
  const auto& mesh = out.mesh();
  std::size_t against = 0;
  for(auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    const auto &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h)),
               &c = mesh.point(mesh.target(mesh.next(h)));
    const typename K::Vector_3 n = CGAL::cross_product(b - a, c - a);
    const std::size_t surface = std::size_t(out.patch(f));
    bool inner_vertex = false, agrees = true;
    for(auto v : CGAL::vertices_around_face(h, mesh))
      if(out.brep_dimension(v) == Brep_dimension::surface) {
        inner_vertex = true;
        agrees = agrees && n * brep.normal(surface, mesh.point(v)) > 0;
      }
    if(!inner_vertex)
      agrees = n * brep.normal(surface, CGAL::centroid(a, b, c)) > 0;
    against += agrees ? 0 : 1;
  }
  return against;
}

} // namespace internal

/// \ingroup PkgSemistructuredMesh3Brep
///
/// Triangulates all the surfaces of `brep` into one conforming surface mesh:
/// nodes on the B-rep edges at the target spacing, shared by the surfaces on
/// both sides, then each surface. Every output vertex is classified on a
/// B-rep vertex, edge or surface (see `Classified_surface_mesh`) and moved
/// onto that entity of the reference geometry (closest point); every face
/// carries the patch of its surface. Each B-rep edge comes out as one chain
/// of mesh edges.
///
/// \param brep the B-rep of the input surface
/// \param np an optional sequence of named parameters among the ones below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{target_edge_length}
///     \cgalParamDescription{the edge length aimed at everywhere (`Semistructured_mesh_3::parameters::target_edge_length`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{a twentieth of the diagonal of the bounding box}
///   \cgalParamNEnd
///   \cgalParamNBegin{patch_edge_lengths}
///     \cgalParamDescription{edge lengths for some patches, by patch name; a B-rep edge takes the finer of
///                           its two surfaces}
///     \cgalParamType{`std::map<std::string, double>`}
///     \cgalParamDefault{empty}
///   \cgalParamNEnd
///   \cgalParamNBegin{curvature_tolerance}
///     \cgalParamDescription{the distance allowed between a triangle and a curved surface: a surface
///                           whose largest curvature is 1/r gets edges no longer than `sqrt(8 r tolerance)`
///                           (but not shorter than a tenth of its length without curvature)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0: no curvature bound}
///   \cgalParamNEnd
///   \cgalParamNBegin{sizing_field}
///     \cgalParamDescription{the sizing field (see `Sizing_field` and the user manual, "Sizing"): its
///                           gradings, regions, gaps and user function lower the per-patch lengths
///                           pointwise; the three parameters above fill in what it leaves at 0 or empty.
///                           Any other callable `double(const K::Point_3&)` is taken as its user function}
///     \cgalParamType{`Sizing_field<K>` or a callable}
///     \cgalParamDefault{a field of the parameters above, with its gap part between `viscous_patches`}
///   \cgalParamNEnd
///   \cgalParamNBegin{viscous_patches}
///     \cgalParamDescription{the walls whose gaps the field's gap part refines (unless it names its own)}
///     \cgalParamType{`std::vector<std::string>`} \cgalParamDefault{empty: no gap refinement}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_cells}
///     \cgalParamDescription{a field estimated to make more surface triangles than this is refused
///                           before meshing (`Input_error` with the estimate)}
///     \cgalParamType{`double`} \cgalParamDefault{5e7}
///   \cgalParamNEnd
///   \cgalParamNBegin{surface_mesher}
///     \cgalParamDescription{the mesher}
///     \cgalParamType{`Mesh_3_tag` or `Isotropic_remeshing_tag`}
///     \cgalParamDefault{`Mesh_3_tag()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{iterations of isotropic remeshing (CGAL's `CGAL::parameters::number_of_iterations`);
///                           ignored by Mesh_3}
///     \cgalParamType{`unsigned int`}
///     \cgalParamDefault{5}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{progress hooks (\cgal's `CGAL::parameters::visitor`): `on_phase_begin` and
///       `on_phase_end` around each phase ("Mesh_3 refinement", "crossing test", "missed sheets",
///       "isotropic remeshing", "angle improvement", "surface checks"), the phases that did not run left out}
///     \cgalParamType{a class with the member functions `on_phase_begin` and `on_phase_end` of
///       `Semistructured_mesh_default_visitor`; pass `std::ref(v)` to keep it}
///     \cgalParamDefault{`Semistructured_mesh_default_visitor()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Input_error for a length or tolerance that is not positive and
///         finite, a patch name that does not exist, a sizing field out of
///         range, or sizes estimated over `max_cells`.
/// \throws Meshing_error if the result is not closed and manifold, has
///         crossing faces, or a B-rep edge did not come out as one chain of
///         mesh edges, or a sheet of the B-rep (see `Brep`; a closed body
///         with no B-rep edge on it is one) is missing or has less than
///         1 - min(1/2, (kappa h)^2 / 4 + 1%) of its reference area, for the
///         largest curvature kappa of its surface and of the B-rep edges on
///         it and the surface's edge length h without curvature bound: the
///         message names the patch, the sheet's area, a point on it and,
///         where it can be told, why (the gap to another surface below the
///         size, with a size that resolves it). When Mesh_3's facets miss a
///         sheet, Mesh_3 runs once more with points of their own on it; when
///         they still do, or do not form a closed manifold surface, or cross
///         each other (parts of the model thinner than the sizes), or its
///         refinement needs far more vertices than the sizes ask for,
///         isotropic remeshing is used instead; the error is thrown only if
///         both fail, and names both failures.
template <class K, class NamedParameters = CGAL::parameters::Default_named_parameters>
Classified_surface_mesh<K> mesh_surface(const Brep<K>& brep,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  // the one sizing field (see the user manual, "Sizing"): the one given, completed by the lengths given
  const Semistructured_mesh_3::Sizing_field<K> field = internal::sizing_field_of(
    brep, np, choose_parameter(get_parameter(np, internal_np::viscous_patches), std::vector<std::string>()),
    "mesh_surface");
  internal::Surface_sizing sizing;
  sizing.target_edge_length = field.bound_global_size();
  sizing.patch_edge_lengths = field.patch_sizes;
  sizing.curvature_tolerance = field.curvature_tolerance;
  const double max_cells = choose_parameter(get_parameter(np, internal_np::max_cells), 5e7);
  internal::check_cell_budget(internal::Sizing_estimate{field.estimated_surface_triangles(), 0}, 0, max_cells,
                              "mesh_surface");
  const unsigned int iterations =
    choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 5u);
  using Mesher = std::decay_t<decltype(choose_parameter(get_parameter(np, internal_np::surface_mesher),
                                                        Mesh_3_tag()))>;
  const std::vector<double> surface_lengths = internal::surface_edge_lengths(brep, sizing);
  return internal::with_visitor<Semistructured_mesh_default_visitor>(np, [&](auto& visitor) {
    using internal::run_phase;
    Classified_surface_mesh<K> out;
    std::string mesh_3_failure; // why Mesh_3's mesh was not taken, if it was not
    if constexpr(std::is_same_v<Mesher, Mesh_3_tag>) {
      // Mesh_3 can make non-manifold or crossing facets where the model is thinner
      // than the sizes; remeshing the reference keeps its topology, so it takes over.
      // CGAL 5.5's Mesh_3 writes its triangulation to dump-bug.* in the working directory before it throws on a
      // failed check: files of its own, not the user's, removed if they were not there before
      const std::array<std::filesystem::path, 2> dumps{{"dump-bug.mesh", "dump-bug.binary.cgal"}};
      std::array<bool, 2> dump_was_there{};
      for(std::size_t i = 0; i < dumps.size(); ++i) {
        std::error_code ignored;
        dump_was_there[i] = std::filesystem::exists(dumps[i], ignored);
      }
      try {
        try {
          run_phase(visitor, "Mesh_3 refinement", [&] {
            out = internal::Surface_mesher_engine<Mesh_3_tag, K>::run(brep, surface_lengths, sizing, field, iterations);
          });
          // Its facets can cross where two sides of a wall are closer than the sizes
          // resolve; remeshing moves each vertex on its own side.
          const auto throw_if_crossing = [&] {
            bool crossing = false;
            run_phase(visitor, "crossing test", [&] {
              namespace PMP = CGAL::Polygon_mesh_processing;
              crossing = PMP::does_self_intersect<internal::Parallel_if_safe_tag<K>>(out.mesh());
            });
            if(crossing)
              throw Meshing_error(
                "surface meshing with Mesh_3: the facets cross each other (a wall thinner than the sizes)");
          };
          throw_if_crossing();
          // A sheet Mesh_3 met only through a facet of the initialisation that the
          // refinement destroyed: once more with points of its own on it (see the
          // user manual, "B-rep and surface meshing", section "Every sheet is meshed").
          const std::vector<bool> short_of_area = internal::short_sheets(brep, out, sizing);
          if(std::find(short_of_area.begin(), short_of_area.end(), true) != short_of_area.end()) {
            run_phase(visitor, "missed sheets", [&] {
              out = internal::mesh_brep_surfaces_with_Mesh_3(brep, surface_lengths, sizing, short_of_area,
                                                              internal::point_sizes(field));
            });
            throw_if_crossing();
          }
          // A sheet Mesh_3 did not mesh is still there for remeshing, which starts from the reference.
          internal::check_surface_sheets(brep, out, sizing, "surface meshing with Mesh_3");
        } catch(const CGAL::Failure_exception& e) {
          // one of Mesh_3's own checks failed (CGAL 5.5 stops, for example, when the refinement point of a
          // facet falls on a vertex already inserted): remeshing, which starts from the reference, takes over
          for(std::size_t i = 0; i < dumps.size(); ++i)
            if(!dump_was_there[i]) {
              std::error_code ignored;
              std::filesystem::remove(dumps[i], ignored);
            }
          std::string check = e.message();
          while(!check.empty() && std::isspace(static_cast<unsigned char>(check.back())))
            check.pop_back();
          throw Meshing_error("surface meshing with Mesh_3: Mesh_3 stopped on one of its checks (" + check + ")");
        }
      } catch(const Meshing_error& e) {
        mesh_3_failure = e.what();
        try {
          run_phase(visitor, "isotropic remeshing", [&] {
            out = internal::Surface_mesher_engine<Isotropic_remeshing_tag, K>::run(brep, surface_lengths, sizing,
                                                                                   field, iterations);
          });
        } catch(const Meshing_error& remeshing_failure) {
          throw Meshing_error(mesh_3_failure + "; isotropic remeshing failed too: " + remeshing_failure.what());
        }
      }
    } else {
      run_phase(visitor, std::is_same_v<Mesher, Isotropic_remeshing_tag> ? "isotropic remeshing" : "surface meshing",
                [&] { out = internal::Surface_mesher_engine<Mesher, K>::run(brep, surface_lengths, sizing, field, iterations); });
    }
    run_phase(visitor, "angle improvement", [&] { internal::improve_surface_mesh(brep, out, 10); });
    try {
      run_phase(visitor, "surface checks", [&] {
        internal::check_surface_mesh(brep, out);
        internal::check_surface_sheets(brep, out, sizing, "surface meshing");
        // where Mesh_3 gave up the sizes are often too coarse for the model: remeshing can then fold faces over
        // (closed, manifold, not crossing, yet turned against the reference)
        if(!mesh_3_failure.empty())
          if(const std::size_t folded = internal::faces_against_the_reference(brep, out))
            throw Meshing_error("surface meshing by isotropic remeshing: " + std::to_string(folded) +
                                " faces turned against the reference surface (the sizes are too coarse for the model "
                                "there: give smaller sizes)");
      });
    } catch(const Meshing_error& e) {
      if(mesh_3_failure.empty())
        throw;
      throw Meshing_error(mesh_3_failure + "; isotropic remeshing failed too: " + e.what());
    }
    return out;
  });
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_MESH_SURFACE_H
