// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Surface meshing with Mesh_3: a polyhedral domain with features on the
// reference mesh, surface facets only, the B-rep edges given as the feature
// polylines with their two incident patches, size fields per patch and per
// edge, manifold output (without Mesh_3's manifold refinement when the facets
// are manifold anyway: see below). The restricted Delaunay facets are then gathered
// into a surface mesh, oriented and checked like an input surface
// (consistent orientation, then orient_to_bound_a_volume: exact predicates)
// and classified from Mesh_3's vertex dimension and index.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_MESH_BREP_SURFACES_WITH_MESH_3_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_MESH_BREP_SURFACES_WITH_MESH_3_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/Surface_meshing/check_surface_sheets.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/surface_sizing.h>
#include <CGAL/Semistructured_mesh_3/internal/Surface_meshing/trace_brep_edges.h>
#include <CGAL/Semistructured_mesh_3/internal/IO/validate_tagged_surface.h>
#include <CGAL/Semistructured_mesh_3/internal/for_each_index.h>

#include <CGAL/Mesh_3/C3T3_helpers.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/refine_mesh_3.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// The steps of the Mesh_3 surface stage, one member function each:
/// the domain (reference mesh with patch ids, B-rep edges as features),
/// the lengths (per patch, per edge, per corner), the vertex budget, one
/// refinement (seeding the sheets the initialisation misses), and the
/// conversion of the restricted facets into a classified surface mesh.
template <class K>
class Mesh_3_surface_mesher
{
  using Point_3 = typename K::Point_3;
  using Polyhedron = CGAL::Surface_mesh<Point_3>;
  using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K, Polyhedron>;
  using Tr = typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
  using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, typename Domain::Corner_index, typename Domain::Curve_index>;
  using Criteria = CGAL::Mesh_criteria_3<Tr>;
  using Index = typename Domain::Index;
  using face_descriptor = typename Polyhedron::Face_index;
  using Helper = CGAL::Mesh_3::C3T3_helpers<C3t3, Domain>;

public:
  Mesh_3_surface_mesher(const Brep<K>& brep, const std::vector<double>& surface_lengths, const Surface_sizing& sizing,
                        const std::vector<bool>& seed_anyway, const Point_sizes<Point_3>& point_sizes)
    : brep_(brep), surface_lengths_(surface_lengths), sizing_(sizing), seed_anyway_(seed_anyway),
      point_sizes_(point_sizes), random_(0) // Mesh_3's initial points: a fixed seed makes the mesh reproducible
  {
  }

  /// A run without Mesh_3's manifold refinement first; its facets are taken
  /// if they form a closed manifold surface without crossings. Else the
  /// manifold run follows.
  Classified_surface_mesh<K> run()
  {
    make_domain();
    make_lengths();
    map_corners();
    const std::size_t vertex_budget = estimated_vertex_budget();
    // Mesh_3's manifold refinement updates, at every insertion, the status of
    // the facets around the vertices involved (about half of the time on the
    // gallery cases), and where sharp wedges meet at a corner (a trailing edge
    // at a wing tip or at a pylon's foot) it does not converge: it inserts
    // points until the budget. So the manifold run comes second, with a budget
    // of twice the vertices of the first run: resolving a few non-manifold
    // edges takes far fewer points.
    std::size_t first_run_vertices = 0;
    bool out_of_budget = false;
    try {
      Classified_surface_mesh<K> out = surface_of(refine(false, vertex_budget, first_run_vertices, out_of_budget));
      if(!CGAL::Polygon_mesh_processing::does_self_intersect<Parallel_if_safe_tag<K>>(out.mesh()))
        return out;
    } catch(const Meshing_error&) {
      if(out_of_budget)
        throw; // out of budget without the manifold refinement: with it too
    }
    const std::size_t budget = (std::min)(vertex_budget, 2 * first_run_vertices + 1000);
    return surface_of(refine(true, budget, first_run_vertices, out_of_budget));
  }

private:
  // The reference mesh with Mesh_3's patch ids (1-based: 0 means no patch
  // there), and the B-rep edges as the feature polylines with their patches.
  void make_domain()
  {
    const auto& reference = brep_.reference_mesh();
    for(auto v : reference.vertices())
      polyhedron_.add_vertex(reference.point(v));
    const auto reference_patches = reference.template property_map<face_descriptor, Patch_id>("f:patch").first;
    auto patch_ids = polyhedron_.template add_property_map<face_descriptor, int>("f:patch_id", 0).first;
    for(auto f : reference.faces()) {
      std::vector<typename Polyhedron::Vertex_index> vs;
      for(auto v : CGAL::vertices_around_face(reference.halfedge(f), reference))
        vs.push_back(typename Polyhedron::Vertex_index(std::size_t(v)));
      put(patch_ids, polyhedron_.add_face(vs), int(get(reference_patches, f)) + 1);
    }
    std::vector<const Polyhedron*> polyhedra{&polyhedron_};
    domain_ = std::make_unique<Domain>(polyhedra.begin(), polyhedra.end(), &random_);

    std::vector<std::vector<Point_3>> polylines;
    std::vector<std::vector<int>> incidences;
    for(const auto& e : brep_.edges()) {
      polylines.push_back(e.points);
      std::vector<int> patches;
      for(Patch_id s : e.surfaces)
        if(s >= 0)
          patches.push_back(int(s) + 1);
      incidences.push_back(patches);
    }
    std::vector<std::size_t> order(polylines.size());
    for(std::size_t i = 0; i < order.size(); ++i)
      order[i] = i;
    std::vector<typename Domain::Curve_index> curve_of_edge;
    domain_->add_features_and_incidences(order.begin(), order.end(), CGAL::make_property_map(polylines),
                                         CGAL::make_property_map(incidences), std::back_inserter(curve_of_edge));
    for(std::size_t i = 0; i < curve_of_edge.size(); ++i)
      edge_of_curve_[curve_of_edge[i]] = int(i);
  }

  // Curvature is followed pointwise by Mesh_3's facet distance criterion, so
  // the surfaces keep their lengths without curvature bound, but each B-rep
  // edge is spaced for the curvature of its polyline and of the surfaces
  // along it (Mesh_3 5.5 has no distance criterion on edges).
  void make_lengths()
  {
    Surface_sizing plain = sizing_;
    plain.curvature_tolerance = 0;
    facet_lengths_ = surface_edge_lengths(brep_, plain);
    edge_lengths_.assign(brep_.number_of_edges(), 0);
    for(std::size_t e = 0; e < brep_.number_of_edges(); ++e) {
      const double length = edge_target_length(brep_, e, facet_lengths_);
      double kappa = brep_.edge(e).max_curvature;
      for(Patch_id s : brep_.edge(e).surfaces)
        if(s >= 0)
          kappa = (std::max)(kappa, brep_.surface(std::size_t(s)).max_curvature);
      const double bound = curvature_edge_length(kappa, sizing_.curvature_tolerance);
      edge_lengths_[e] = (std::min)(length, (std::max)(bound, sizing_.smallest_curvature_fraction * length));
    }
    smallest_ = std::numeric_limits<double>::infinity();
    for(double l : facet_lengths_)
      smallest_ = (std::min)(smallest_, l);
  }

  // Corners of Mesh_3 -> B-rep vertices (the same points: the polyline ends).
  // Mesh_3 asks the edge size at its corners too (dimension 0), and spaces the
  // protecting balls of a curve between the sizes at its two ends: a corner
  // takes the finest length of the B-rep edges at it, not the finest of the
  // model, or every edge between two corners would be spaced at the model's
  // finest length.
  void map_corners()
  {
    std::vector<std::pair<typename Domain::Corner_index, Point_3>> corners;
    domain_->get_corners(std::back_inserter(corners));
    for(const auto& [index, point] : corners)
      for(std::size_t i = 0; i < brep_.number_of_vertices(); ++i)
        if(brep_.vertex(i).point == point)
          vertex_of_corner_[index] = int(i);
    for(const auto& [index, point] : corners) {
      double length = std::numeric_limits<double>::infinity();
      const auto vertex = vertex_of_corner_.find(index);
      if(vertex != vertex_of_corner_.end())
        for(std::size_t e : brep_.vertex(std::size_t(vertex->second)).edges)
          length = (std::min)(length, edge_lengths_[e]);
      else // a corner Mesh_3 put on a loop
        for(std::size_t e = 0; e < brep_.number_of_edges(); ++e) {
          const auto& points = brep_.edge(e).points;
          if(brep_.edge(e).closed && std::find(points.begin(), points.end(), point) != points.end())
            length = (std::min)(length, edge_lengths_[e]);
        }
      if(length < std::numeric_limits<double>::infinity())
        corner_length_[index] = length;
    }
  }

  // Mesh_3's facet size bounds the radius of the surface Delaunay balls: an
  // equilateral triangle of edge length h has circumradius h / sqrt(3).
  // A sizing field's parts that vary in space (gradings, regions, gaps: see
  // the user manual, "Sizing") lower these lengths pointwise.
  double facet_size(const Point_3& p, const int dimension, const Index& index) const
  {
    double length = smallest_;
    if(dimension == 2) {
      const int patch = domain_->surface_patch_index(index) - 1;
      if(patch >= 0 && std::size_t(patch) < facet_lengths_.size())
        length = facet_lengths_[std::size_t(patch)];
    }
    if(point_sizes_.size)
      length = (std::min)(length, point_sizes_.size(p));
    return length / std::sqrt(3.0);
  }

  double edge_size(const Point_3& p, const int dimension, const Index& index) const
  {
    double length = smallest_;
    if(dimension == 1) {
      const auto found = edge_of_curve_.find(domain_->curve_index(index));
      if(found != edge_of_curve_.end())
        length = edge_lengths_[std::size_t(found->second)];
    } else if(dimension == 0) {
      const auto found = corner_length_.find(domain_->corner_index(index));
      if(found != corner_length_.end())
        length = found->second;
    }
    if(point_sizes_.size)
      length = (std::min)(length, point_sizes_.size(p));
    return length;
  }

  // Where the model is thinner than the sizes, Mesh_3's manifold refinement
  // can insert points without end. Its vertex budget, a generous multiple of
  // what the sizes ask for, stops it then (deterministically: no clock), and
  // the caller remeshes instead.
  std::size_t estimated_vertex_budget() const
  {
    double expected_vertices = 0;
    for(std::size_t s = 0; s < brep_.number_of_surfaces(); ++s) {
      const double l = (std::min)(facet_lengths_[s], surface_lengths_[s]);
      expected_vertices += brep_.surface(s).area / (std::sqrt(3.0) / 4 * l * l) / 2;
    }
    for(std::size_t e = 0; e < brep_.number_of_edges(); ++e)
      expected_vertices += brep_.edge(e).length / edge_lengths_[e];
    if(point_sizes_.size)
      expected_vertices = (std::max)(expected_vertices, point_sizes_.expected_vertices);
    return std::size_t(20 * expected_vertices) + 10000;
  }

  // The B-rep edge nearest to `p` (a Mesh_3 corner that is no B-rep vertex lies on a loop).
  int nearest_edge(const Point_3& p) const
  {
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t e = 0; e < brep_.number_of_edges(); ++e) {
      const double d = CGAL::to_double(CGAL::squared_distance(brep_.closest_point_on_edge(e, p), p));
      if(d < best) {
        best = d;
        nearest = int(e);
      }
    }
    return nearest;
  }

  // With features, Mesh_3 5.5 starts from the protecting balls of the
  // feature edges alone, and adds points on the surfaces only if these give
  // no restricted facet at all: a sheet with no B-rep edge on it (a sphere)
  // is found only if a Voronoi edge of the protection happens to cross it,
  // and is otherwise left out without a word. So a sheet with no restricted
  // facet after the initialisation gets a few points of its own, exactly on
  // it (reference vertices, spread out, always the same); the sheets that
  // have facets get none, so that their meshes are Mesh_3's. A facet whose
  // vertices all lie elsewhere is no hold, though: the refinement elsewhere
  // can destroy it before refining it (a sphere of radius 0.2 in a box
  // meshed at 0.3 had facets after the protection and none at the end).
  // mesh_surface() then runs Mesh_3 again with such sheets in `seed_anyway`.
  // See the user manual, "B-rep and surface meshing", section "Every sheet
  // is meshed".
  void seed_sheets_without_facets(C3t3& c3t3, Helper& helper) const
  {
    std::vector<bool> has_facet(brep_.number_of_sheets(), false);
    std::vector<typename Tr::Facet> facets;
    for(auto it = c3t3.facets_in_complex_begin(); it != c3t3.facets_in_complex_end(); ++it) {
      facets.push_back(*it);
      const int patch = int(c3t3.surface_patch_index(*it)) - 1;
      if(patch >= 0 && std::size_t(patch) < brep_.number_of_surfaces())
        has_facet[brep_.sheet_at(std::size_t(patch), it->first->get_facet_surface_center(it->second))] = true;
    }
    bool seeded = false;
    const auto cwp = c3t3.triangulation().geom_traits().construct_weighted_point_3_object();
    for(std::size_t k = 0; k < brep_.number_of_sheets(); ++k) {
      if(has_facet[k] && !(k < seed_anyway_.size() && seed_anyway_[k]))
        continue;
      if(!seeded) // the points inserted change cells: the restricted facets are found anew below
        for(const auto& f : facets)
          c3t3.remove_from_complex(f);
      seeded = true;
      const Index index = domain_->index_from_surface_patch_index(
        typename Domain::Surface_patch_index(int(brep_.surface_of_sheet(k)) + 1));
      for(const Point_3& p : spread_points_on_sheet(brep_, k, 8)) {
        const auto v = c3t3.triangulation().insert(cwp(p));
        if(v != typename Tr::Vertex_handle()) { // null if hidden by a protecting ball
          c3t3.set_dimension(v, 2);
          c3t3.set_index(v, index);
        }
      }
    }
    if(seeded)
      helper.update_restricted_facets();
  }

  // One Mesh_3 run, with or without its manifold refinement: what make_mesh_3
  // does (CGAL 5.5), with the sheets the initialisation misses seeded before
  // the refinement; see the user manual, "B-rep and surface meshing", section
  // "Every sheet is meshed". Throws when the vertex budget is reached.
  C3t3 refine(const bool manifold, const std::size_t budget, std::size_t& vertices, bool& out_of_budget) const
  {
    CGAL::Mesh_error_code error_code = CGAL::CGAL_MESH_3_NO_ERROR;
    const auto options = CGAL::parameters::mesh_3_options(CGAL::parameters::maximal_number_of_vertices = budget,
                                                          CGAL::parameters::pointer_to_error_code = &error_code);
    C3t3 c3t3;
    const auto manifold_option = manifold ? CGAL::parameters::manifold() : CGAL::parameters::non_manifold();
    const Domain& domain = *domain_;
    const auto mesh_3 = [&](const Criteria& criteria) {
      CGAL::Mesh_3::internal::init_c3t3_with_features(c3t3, domain, criteria, false, budget, &error_code);
      Helper helper(c3t3, domain);
      bool need_more_init = c3t3.triangulation().dimension() != 3;
      if(!need_more_init) {
        helper.update_restricted_facets();
        need_more_init = c3t3.number_of_facets() == 0;
      }
      if(need_more_init) { // Mesh_3's own surface points, as make_mesh_3 adds them
        CGAL::Mesh_3::internal::init_c3t3(c3t3, domain, criteria, -1);
        if(c3t3.triangulation().dimension() == 3)
          helper.update_restricted_facets();
      }
      if(c3t3.triangulation().dimension() == 3)
        seed_sheets_without_facets(c3t3, helper);
      CGAL::refine_mesh_3(c3t3, domain, criteria, CGAL::parameters::no_perturb(), CGAL::parameters::no_exude(),
                          CGAL::parameters::no_reset_c3t3(), manifold_option, options);
    };
    using Field = std::function<double(const Point_3&, const int, const Index&)>;
    const Field facet_field = [this](const Point_3& p, const int d, const Index& i) { return facet_size(p, d, i); };
    const Field edge_field = [this](const Point_3& p, const int d, const Index& i) { return edge_size(p, d, i); };
    const double facet_angle = 25; // degrees: Mesh_3's bound for surface facets (30 at most)
    const auto topology = CGAL::FACET_VERTICES_ON_SAME_SURFACE_PATCH_WITH_ADJACENCY_CHECK;
    if(sizing_.curvature_tolerance > 0) {
      const Criteria criteria(CGAL::parameters::edge_size = edge_field, CGAL::parameters::facet_angle = facet_angle,
                              CGAL::parameters::facet_size = facet_field,
                              CGAL::parameters::facet_distance = sizing_.curvature_tolerance,
                              CGAL::parameters::facet_topology = topology);
      mesh_3(criteria);
    } else {
      const Criteria criteria(CGAL::parameters::edge_size = edge_field, CGAL::parameters::facet_angle = facet_angle,
                              CGAL::parameters::facet_size = facet_field, CGAL::parameters::facet_topology = topology);
      mesh_3(criteria);
    }
    vertices = c3t3.triangulation().number_of_vertices();
    out_of_budget = error_code != CGAL::CGAL_MESH_3_NO_ERROR;
    if(out_of_budget)
      throw Meshing_error("surface meshing with Mesh_3: refinement stopped at its budget of " + std::to_string(budget) +
                          " vertices (parts of the model thinner than the sizes, or sharp wedges meeting at a corner?)");
    return c3t3;
  }

  // Mesh_3's classification of a vertex: (dimension, B-rep entity), the
  // entity -1 where Mesh_3's index names none of ours.
  std::pair<int, int> classification_of(const C3t3& c3t3, typename Tr::Vertex_handle vh) const
  {
    const int dimension = c3t3.in_dimension(vh);
    const Index index = c3t3.index(vh);
    if(dimension == 0) {
      const auto v = vertex_of_corner_.find(domain_->corner_index(index));
      return v != vertex_of_corner_.end() ? std::make_pair(0, v->second) : std::make_pair(1, -1);
    }
    if(dimension == 1) {
      const auto e = edge_of_curve_.find(domain_->curve_index(index));
      return {1, e != edge_of_curve_.end() ? e->second : -1};
    }
    if(dimension == 2)
      return {2, domain_->surface_patch_index(index) - 1};
    return {2, -1};
  }

  // The restricted facets as a classified surface mesh: gathered into a
  // soup, oriented and checked with the readers' validation (consistent
  // orientation, then bounding a volume; non-manifold output is refused,
  // the order of points and triangles kept), each vertex classified.
  Classified_surface_mesh<K> surface_of(const C3t3& c3t3) const
  {
    std::map<typename Tr::Vertex_handle, std::size_t> point_of;
    std::vector<std::pair<int, int>> classification;
    IO::internal::Tagged_triangle_soup<Point_3> soup;
    soup.source = "the Mesh_3 surface";
    soup.patch_names.clear();
    for(const auto& s : brep_.surfaces())
      soup.patch_names.push_back(s.name);
    std::size_t t = 0;
    for(auto it = c3t3.facets_in_complex_begin(); it != c3t3.facets_in_complex_end(); ++it, ++t) {
      std::vector<std::size_t> triangle;
      for(int k = 1; k < 4; ++k) {
        const auto vh = it->first->vertex((it->second + k) & 3);
        auto found = point_of.find(vh);
        if(found == point_of.end()) {
          found = point_of.emplace(vh, soup.points.size()).first;
          soup.points.push_back(vh->point().point());
          classification.push_back(classification_of(c3t3, vh));
        }
        triangle.push_back(found->second);
      }
      soup.add_polygon(triangle, Patch_id(c3t3.surface_patch_index(*it) - 1), t, "facet " + std::to_string(t));
    }
    if(t == 0)
      throw Meshing_error("surface meshing with Mesh_3: no surface facet was made (sizes too coarse for the model?)");
    Tagged_surface_requirements requirements;
    requirements.refuse_self_intersections = false; // measured by the caller
    Tagged_surface_mesh<K> oriented;
    try {
      oriented = IO::internal::make_validated_tagged_surface<K>(soup, requirements);
    } catch(const Input_error& e) {
      throw Meshing_error(std::string("surface meshing with Mesh_3: ") + e.what());
    }
    if(oriented.mesh().number_of_vertices() != soup.points.size())
      throw Meshing_error("surface meshing with Mesh_3: the facets left isolated points");
    Classified_surface_mesh<K> out;
    out.patch_names() = soup.patch_names;
    auto& mesh = out.mesh();
    for(auto v : oriented.mesh().vertices())
      mesh.add_vertex(oriented.mesh().point(v));
    for(auto f : oriented.mesh().faces()) {
      std::vector<typename Classified_surface_mesh<K>::vertex_descriptor> vs;
      for(auto v : CGAL::vertices_around_face(oriented.mesh().halfedge(f), oriented.mesh()))
        vs.push_back(typename Classified_surface_mesh<K>::vertex_descriptor(std::size_t(v)));
      put(out.patch_map(), mesh.add_face(vs), oriented.patch(f));
    }
    for(auto v : mesh.vertices()) { // vertices are created in point order
      auto [dimension, entity] = classification[std::size_t(v)];
      const auto& p = mesh.point(v);
      if(dimension == 1 && entity < 0) // a Mesh_3 corner on a loop: the nearest loop edge
        entity = nearest_edge(p);
      if(dimension > 2 || entity < 0) {
        dimension = 2;
        entity = int(brep_.closest_point_on_any_surface(p).first);
      }
      out.classify(v, Brep_dimension(dimension), entity);
    }
    project_on_brep(brep_, out);
    return out;
  }

  const Brep<K>& brep_;
  const std::vector<double>& surface_lengths_;
  const Surface_sizing& sizing_;
  const std::vector<bool>& seed_anyway_;
  const Point_sizes<Point_3>& point_sizes_;
  CGAL::Random random_;
  Polyhedron polyhedron_;
  std::unique_ptr<Domain> domain_;
  std::map<typename Domain::Curve_index, int> edge_of_curve_;
  std::map<typename Domain::Corner_index, int> vertex_of_corner_;
  std::map<typename Domain::Corner_index, double> corner_length_;
  std::vector<double> facet_lengths_, edge_lengths_;
  double smallest_ = 0;
};

/// The surface mesh of `brep` by Mesh_3 (see Mesh_3_surface_mesher).
/// `seed_anyway`: the sheets (by index, may be empty) that get points of
/// their own even if the initialisation gives them restricted facets.
template <class K>
Classified_surface_mesh<K> mesh_brep_surfaces_with_Mesh_3(const Brep<K>& brep,
                                                          const std::vector<double>& surface_lengths,
                                                          const Surface_sizing& sizing,
                                                          const std::vector<bool>& seed_anyway = {},
                                                          const Point_sizes<typename K::Point_3>& point_sizes = {})
{
  return Mesh_3_surface_mesher<K>(brep, surface_lengths, sizing, seed_anyway, point_sizes).run();
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SURFACE_MESHING_MESH_BREP_SURFACES_WITH_MESH_3_H
