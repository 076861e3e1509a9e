// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sizing_field: the one target edge length of the whole pipeline (surface,
// fill, layers' outer edge), made of parts whose smallest value wins. See the
// user manual, "Sizing".

#ifndef CGAL_SEMISTRUCTURED_MESH_3_SIZING_FIELD_H
#define CGAL_SEMISTRUCTURED_MESH_3_SIZING_FIELD_H

#include <CGAL/Semistructured_mesh_3/Sizing_defaults.h>
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/Sizing_field.h>
#include <CGAL/Semistructured_mesh_3/internal/Sizing/surface_sizing.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {

/// \ingroup PkgSemistructuredMesh3Sizing
/// A refinement region of a `Sizing_field`: inside it the target edge length
/// is at most `size`, and outside it grows from `size` by the field's
/// `Sizing_field::growth_rate` with the distance to the region.
struct Refinement_region
{
  enum Kind {
    box,      ///< the axis-aligned box `from` - `to`
    sphere,   ///< the ball of centre `from` and radius `radius`
    cylinder, ///< the cylinder of axis `from` - `to` (flat ends) and radius `radius`
    wake      ///< the patch `patch` swept along `direction` over `length` past its downstream end
  };
  Kind kind = box;
  std::array<double, 3> from{{0, 0, 0}}, to{{0, 0, 0}};
  double radius = 0;
  double size = 0;                            ///< the target edge length inside (for a wake: at the body)
  std::string patch;                          ///< wake: the body's patch
  std::array<double, 3> direction{{1, 0, 0}}; ///< wake: the flow direction (need not be unit)
  double length = 0;                          ///< wake: how far past the body it reaches
  /// wake: the size grows downstream by `(rate - 1)` per unit length (1: uniform).
  double rate = 1;
};

/// \ingroup PkgSemistructuredMesh3Sizing
/// A grading from some patches: the target edge length grows from the
/// patches' size with the distance to them, `wall_size + (ratio - 1) d`,
/// capped by the global size.
struct Sizing_grading
{
  std::vector<std::string> patches; ///< empty: the viscous patches (in the pipeline)
  double ratio = 1.2;               ///< in (1, 3]
  double wall_size = 0;             ///< 0: the smallest size of the patches
};

/// \ingroup PkgSemistructuredMesh3Sizing
///
/// The target edge length of the mesh, made of parts of which the smallest
/// wins at every point:
/// - the global size `global_size`;
/// - a size per patch (`patch_sizes`, on the surface only) and the curvature
///   bound (`curvature_tolerance`), as `mesh_surface()` takes them;
/// - gradings from chosen patches (`gradings`);
/// - refinement regions (`regions`): box, sphere, cylinder, and the wake of a
///   body;
/// - the gap part (`gap_cells`, on by default): where two walls face each
///   other across the fluid closer than `gap_cells` times the local size, the
///   size there is the gap over `gap_cells`;
/// - a user function (`user_function`).
///
/// The regions and the gap part grow away from where they are set by
/// `growth_rate`, so the field changes by at most that rate per unit length
/// there. The same field drives `mesh_surface()`, `fill_with_tetrahedra()`
/// and, with `layer_transition_ratio`, the outer edge of the layers; pass it
/// as the named parameter `sizing_field`.
///
/// A field is a description; the stages bind it to the B-rep
/// (`bind()`), which resolves the patch names and builds the distance
/// queries. Binding is shared by the copies of a field.
///
/// \tparam K a \cgal kernel (`Exact_predicates_inexact_constructions_kernel`)
template <class K> class Sizing_field
{
public:
  using Point_3 = typename K::Point_3;
  using User_function = std::function<double(const Point_3&)>;

  /// The size everywhere (0: the stage's default, a twentieth of the bounding box diagonal).
  double global_size = 0;
  /// Surface sizes by patch name (replace `global_size` on that patch).
  std::map<std::string, double> patch_sizes;
  /// The curvature bound of `mesh_surface()` (0: none).
  double curvature_tolerance = 0;
  /// The gradings (see `Sizing_grading`).
  std::vector<Sizing_grading> gradings;
  /// The refinement regions (see `Refinement_region`).
  std::vector<Refinement_region> regions;
  /// How fast the regions' and gaps' sizes grow outside them, in (1, 3].
  double growth_rate = 1.2;
  /// Cells across a gap between walls facing each other through the fluid (0: no gap part).
  double gap_cells = 3;
  /// The walls whose gaps count: a gap is refined when both its sides are on
  /// them (a wall facing an inlet, a far field, a symmetry or a periodic plane
  /// is no gap, nor are the two faces of a 2D case's slab). Empty: the viscous
  /// patches (`viscous_patches` of the pipeline or of `mesh_surface()`); with
  /// none either, the gap part does nothing.
  std::vector<std::string> gap_walls;
  /// The smallest size the gap part asks for, as a fraction of the size
  /// without it: a wedge between two walls (an opening below 30 degrees counts
  /// as facing) or a contact closes its gap to nothing.
  double gap_floor = 0.02;
  /// A size of the user's, positive and finite.
  User_function user_function;

  // ---- builders, for a short spelling ---------------------------------------
  static Refinement_region box_region(std::array<double, 3> lo, std::array<double, 3> hi, double size)
  {
    Refinement_region r;
    r.kind = Refinement_region::box;
    r.from = lo;
    r.to = hi;
    r.size = size;
    return r;
  }
  static Refinement_region sphere_region(std::array<double, 3> centre, double radius, double size)
  {
    Refinement_region r;
    r.kind = Refinement_region::sphere;
    r.from = centre;
    r.radius = radius;
    r.size = size;
    return r;
  }
  static Refinement_region cylinder_region(std::array<double, 3> a, std::array<double, 3> b, double radius, double size)
  {
    Refinement_region r;
    r.kind = Refinement_region::cylinder;
    r.from = a;
    r.to = b;
    r.radius = radius;
    r.size = size;
    return r;
  }
  static Refinement_region wake_region(const std::string& patch, std::array<double, 3> direction, double length,
                                       double size, double rate = 1)
  {
    Refinement_region r;
    r.kind = Refinement_region::wake;
    r.patch = patch;
    r.direction = direction;
    r.length = length;
    r.size = size;
    r.rate = rate;
    return r;
  }

  /// True if the field has a part beyond the global size, patch sizes and curvature
  /// (gradings, regions or a user function; the gap part is not counted).
  bool has_point_parts() const { return !gradings.empty() || !regions.empty() || bool(user_function); }

  /// Throws `Input_error` naming the first value out of range.
  void check() const
  {
    const auto bad = [](const std::string& what, double v, const std::string& need) {
      std::ostringstream m;
      m << "sizing_field: " << what << " must be " << need << ", not " << v;
      throw Input_error(m.str());
    };
    if(!(global_size >= 0) || !std::isfinite(global_size))
      bad("global_size", global_size, "positive and finite (or 0 for the default)");
    for(const auto& [name, s] : patch_sizes)
      if(!(s > 0) || !std::isfinite(s))
        bad("the size of patch '" + name + "'", s, "positive and finite");
    if(!(curvature_tolerance >= 0) || !std::isfinite(curvature_tolerance))
      bad("curvature_tolerance", curvature_tolerance, "finite and not negative");
    if(!(growth_rate > 1 && growth_rate <= 3))
      bad("growth_rate", growth_rate, "in (1, 3]");
    if(!(gap_cells == 0 || (gap_cells >= 0.5 && gap_cells <= 100)))
      bad("gap_cells", gap_cells, "0 (off) or in [0.5, 100]");
    if(!(gap_floor > 0 && gap_floor <= 1))
      bad("gap_floor", gap_floor, "in (0, 1]");
    for(const auto& g : gradings) {
      if(!(g.ratio > 1 && g.ratio <= 3))
        bad("a grading's ratio", g.ratio, "in (1, 3]");
      if(!(g.wall_size >= 0) || !std::isfinite(g.wall_size))
        bad("a grading's wall_size", g.wall_size, "positive and finite (or 0: the patches' size)");
    }
    for(std::size_t i = 0; i < regions.size(); ++i) {
      const Refinement_region& r = regions[i];
      const std::string what = "region " + std::to_string(i + 1) + " (" + kind_name(r.kind) + ")";
      if(!(r.size > 0) || !std::isfinite(r.size))
        bad(what + ": size", r.size, "positive and finite");
      for(int k = 0; k < 3; ++k)
        if(!std::isfinite(r.from[std::size_t(k)]) || !std::isfinite(r.to[std::size_t(k)]) ||
           !std::isfinite(r.direction[std::size_t(k)]))
          bad(what + ": a coordinate", r.from[std::size_t(k)], "finite");
      if(r.kind == Refinement_region::box)
        for(std::size_t k = 0; k < 3; ++k)
          if(!(r.from[k] <= r.to[k]))
            bad(what + ": the low corner's coordinate " + std::to_string(k), r.from[k], "at most the high corner's");
      if((r.kind == Refinement_region::sphere || r.kind == Refinement_region::cylinder) &&
         (!(r.radius > 0) || !std::isfinite(r.radius)))
        bad(what + ": radius", r.radius, "positive and finite");
      if(r.kind == Refinement_region::cylinder && r.from == r.to)
        bad(what + ": the axis length", 0, "positive (two different points)");
      if(r.kind == Refinement_region::wake) {
        if(r.patch.empty())
          throw Input_error("sizing_field: " + what + " needs the patch of the body");
        const double d2 =
          r.direction[0] * r.direction[0] + r.direction[1] * r.direction[1] + r.direction[2] * r.direction[2];
        if(!(d2 > 0))
          bad(what + ": the direction's length", std::sqrt(d2), "positive");
        if(!(r.length > 0) || !std::isfinite(r.length))
          bad(what + ": length", r.length, "positive and finite");
        if(!(r.rate >= 1 && r.rate <= 3))
          bad(what + ": rate", r.rate, "in [1, 3]");
      }
    }
  }

  static std::string kind_name(Refinement_region::Kind kind)
  {
    switch(kind) {
    case Refinement_region::box:
      return "box";
    case Refinement_region::sphere:
      return "sphere";
    case Refinement_region::cylinder:
      return "cylinder";
    default:
      return "wake";
    }
  }

  /// Binds the field to `brep` (which must outlive it): checks the values,
  /// resolves the patch names (an unknown one is an `Input_error`), builds
  /// the distance queries of the gradings and wakes, and casts the gap rays.
  /// Binding again to the same B-rep with the same values does nothing.
  /// `default_size` replaces a `global_size` of 0; `viscous` are the gap
  /// walls when `gap_walls` is empty, and the patches a grading naming none
  /// grades from.
  void bind(const Brep<K>& brep, double default_size = 0, const std::vector<std::string>& viscous = {});

  /// True once bound.
  bool is_bound() const { return bool(state_); }

  /// The size at `p` in the volume: the smallest of the global size, the
  /// gradings, the regions, the gap part and the user function (patch sizes
  /// and curvature are the surface's). Requires `bind()` if the field has
  /// gradings, wakes or a gap part; without binding, the box, sphere and
  /// cylinder regions, the global size and the user function are evaluated.
  double operator()(const Point_3& p) const;

  /// The size at `p` from the parts that vary in space (gradings, regions, gap,
  /// user function), infinite where none applies: what lowers the per-patch
  /// surface lengths. Requires `bind()`.
  double point_size(const Point_3& p) const;

  /// As `point_size()` without the gap part.
  double point_size_without_gap(const Point_3& p) const;

  /// The number of gap samples that lowered the size, and the smallest gap size
  /// they ask for (infinite if none): what the gap part refined.
  std::size_t number_of_gap_refinements() const { return state_ ? state_->gap_refinements : 0; }
  double smallest_gap_size() const
  {
    return state_ ? state_->smallest_gap_size : std::numeric_limits<double>::infinity();
  }
  /// The per-surface lengths (global, patch sizes, curvature: as `mesh_surface()` makes them).
  const std::vector<double>& surface_lengths() const { return state().surface_lengths; }
  /// The global size once bound.
  double bound_global_size() const { return state().global; }

  /// An estimate of the number of surface triangles this field makes on the
  /// bound B-rep: the integral of 1 / (sqrt(3)/4 h^2) over the surface.
  double estimated_surface_triangles() const;

private:
  // what a state was made from: binding again with the same is a no-op (the
  // user function is called as it is, it is not part of it)
  struct Description
  {
    double global_size, curvature_tolerance, growth_rate, gap_cells, gap_floor, default_size;
    std::map<std::string, double> patch_sizes;
    std::vector<std::tuple<std::vector<std::string>, double, double>> gradings;
    std::vector<std::vector<double>> regions;
    std::vector<std::string> region_patches, gap_walls, viscous;
    bool operator==(const Description& o) const
    {
      return std::tie(global_size, curvature_tolerance, growth_rate, gap_cells, gap_floor, default_size, patch_sizes,
                      gradings, regions, region_patches, gap_walls, viscous) ==
             std::tie(o.global_size, o.curvature_tolerance, o.growth_rate, o.gap_cells, o.gap_floor, o.default_size,
                      o.patch_sizes, o.gradings, o.regions, o.region_patches, o.gap_walls, o.viscous);
    }
  };
  Description description(double default_size, const std::vector<std::string>& viscous) const
  {
    Description d{global_size, curvature_tolerance, growth_rate, gap_cells, gap_floor, default_size,
                  patch_sizes, {}, {}, {}, gap_walls, viscous};
    for(const Sizing_grading& g : gradings)
      d.gradings.emplace_back(g.patches, g.ratio, g.wall_size);
    for(const Refinement_region& r : regions) {
      d.regions.push_back({double(r.kind), r.from[0], r.from[1], r.from[2], r.to[0], r.to[1], r.to[2], r.radius,
                           r.size, r.direction[0], r.direction[1], r.direction[2], r.length, r.rate});
      d.region_patches.push_back(r.patch);
    }
    return d;
  }
  struct State
  {
    const Brep<K>* brep = nullptr;
    Description made_from;
    double global = 0;
    std::vector<double> surface_lengths;
    struct Grading_state
    {
      std::vector<std::size_t> surfaces;
      double wall = 0, slope = 0;
    };
    std::vector<Grading_state> gradings;
    struct Wake_state
    {
      internal::Vector_3d d;   // unit direction
      double t0 = 0, t1 = 0; // the region's extent along d (from the body's upstream end)
      double body_end = 0;   // the body's downstream end along d
      std::vector<std::array<internal::Vector_3d, 3>> shadow; // the patch's faces flattened on the plane normal to d
      std::shared_ptr<void> tree;                           // an AABB tree over `shadow`
      std::function<double(const internal::Vector_3d&)> distance_to_shadow;
    };
    std::vector<Wake_state> wakes; // in the order of the wake regions
    internal::Sizing_field<Point_3> gap;
    bool has_gap = false;
    std::size_t gap_refinements = 0;
    double smallest_gap_size = std::numeric_limits<double>::infinity();
  };
  const State& state() const
  {
    if(!state_)
      throw Error("Sizing_field: not bound to a B-rep (call bind() first)");
    return *state_;
  }
  double region_size(std::size_t i, const internal::Vector_3d& x) const;
  double unbound_parts(const Point_3& p, bool& needs_binding) const;
  std::shared_ptr<State> state_;
};

namespace internal {

/// Distance from `x` to the box [lo, hi].
inline double distance_to_box(const Vector_3d& x, const std::array<double, 3>& lo, const std::array<double, 3>& hi)
{
  const double c[3] = {x.x, x.y, x.z};
  double d2 = 0;
  for(std::size_t k = 0; k < 3; ++k) {
    const double d = c[k] < lo[k] ? lo[k] - c[k] : (c[k] > hi[k] ? c[k] - hi[k] : 0.0);
    d2 += d * d;
  }
  return std::sqrt(d2);
}

/// Distance from `x` to the cylinder of axis a-b (flat ends) and radius r.
inline double distance_to_cylinder(const Vector_3d& x, const Vector_3d& a, const Vector_3d& b, double r)
{
  const Vector_3d axis = b - a;
  const double length = axis.length();
  const Vector_3d u = axis * (1 / length);
  const double t = (x - a).dot(u);
  const double radial = ((x - a) - u * t).length();
  const double out_r = (std::max)(0.0, radial - r);
  const double out_t = t < 0 ? -t : (t > length ? t - length : 0.0);
  return std::sqrt(out_r * out_r + out_t * out_t);
}

inline Vector_3d vec(const std::array<double, 3>& a)
{
  return Vector_3d(a[0], a[1], a[2]);
}

/// The sizes of a field checked positive and finite (a user function's value).
inline double checked_size(double value, const Vector_3d& x, const char* what)
{
  if(!(value > 0) || !std::isfinite(value)) {
    std::ostringstream m;
    m << "sizing_field: " << what << " returned " << value << " at (" << x.x << ", " << x.y << ", " << x.z
      << "); it must return a positive finite length";
    throw Input_error(m.str());
  }
  return value;
}

/// Visits the reference faces of `brep` cut into pieces (4 per split) while a
/// piece is larger than `target(centroid)` times `factor` and fewer than
/// `max_depth` splits deep; `visit(centroid, area, face, depth_left)` per piece.
template <class K, class Target, class Visit>
void sample_reference_faces(const Brep<K>& brep, const std::vector<typename Brep<K>::face_descriptor>& faces,
                            double factor, int max_depth, const Target& target, const Visit& visit)
{
  const auto& mesh = brep.reference_mesh();
  struct Piece
  {
    Vector_3d a, b, c;
    int depth;
  };
  std::vector<Piece> stack;
  for(auto f : faces) {
    const auto h = mesh.halfedge(f);
    stack.push_back({Vector_3d::from_point(mesh.point(mesh.source(h))), Vector_3d::from_point(mesh.point(mesh.target(h))),
                     Vector_3d::from_point(mesh.point(mesh.target(mesh.next(h)))), 0});
    while(!stack.empty()) {
      const Piece t = stack.back();
      stack.pop_back();
      const Vector_3d centroid = (t.a + t.b + t.c) * (1.0 / 3);
      const double area = 0.5 * (t.b - t.a).cross(t.c - t.a).length();
      const double diameter = (std::max)((t.b - t.a).length(), (std::max)((t.c - t.b).length(), (t.a - t.c).length()));
      const double h = target(centroid, f);
      if(t.depth < max_depth && diameter > factor * h) {
        const Vector_3d ab = (t.a + t.b) * 0.5, bc = (t.b + t.c) * 0.5, ca = (t.c + t.a) * 0.5;
        stack.push_back({t.a, ab, ca, t.depth + 1});
        stack.push_back({ab, t.b, bc, t.depth + 1});
        stack.push_back({ca, bc, t.c, t.depth + 1});
        stack.push_back({ab, bc, ca, t.depth + 1});
      } else
        visit(centroid, area, f, h);
    }
  }
}

} // namespace internal

template <class K> double Sizing_field<K>::region_size(std::size_t i, const internal::Vector_3d& x) const
{
  const Refinement_region& r = regions[i];
  const double slope = growth_rate - 1;
  switch(r.kind) {
  case Refinement_region::box:
    return r.size + slope * internal::distance_to_box(x, r.from, r.to);
  case Refinement_region::sphere:
    return r.size + slope * (std::max)(0.0, (x - internal::vec(r.from)).length() - r.radius);
  case Refinement_region::cylinder:
    return r.size + slope * internal::distance_to_cylinder(x, internal::vec(r.from), internal::vec(r.to), r.radius);
  default: {
    std::size_t w = 0; // the wake's index among the wakes
    for(std::size_t j = 0; j < i; ++j)
      w += regions[j].kind == Refinement_region::wake;
    const auto& wake = state().wakes[w];
    const double t = x.dot(wake.d);
    const internal::Vector_3d across = x - wake.d * t;
    const double out_across = wake.distance_to_shadow(across);
    const double out_along = t < wake.t0 ? wake.t0 - t : (t > wake.t1 ? t - wake.t1 : 0.0);
    const double along = (std::min)((std::max)(t, wake.body_end), wake.t1) - wake.body_end; // past the body
    const double inside = r.size + (r.rate - 1) * along;
    return inside + slope * std::sqrt(out_across * out_across + out_along * out_along);
  }
  }
}

template <class K> double Sizing_field<K>::unbound_parts(const Point_3& p, bool& needs_binding) const
{
  const internal::Vector_3d x = internal::Vector_3d::from_point(p);
  double h = std::numeric_limits<double>::infinity();
  needs_binding = !gradings.empty() || gap_cells > 0;
  for(std::size_t i = 0; i < regions.size(); ++i) {
    if(regions[i].kind == Refinement_region::wake) {
      needs_binding = true;
      continue;
    }
    h = (std::min)(h, region_size(i, x));
  }
  if(user_function)
    h = (std::min)(h, internal::checked_size(user_function(p), x, "the user function"));
  return h;
}

template <class K> double Sizing_field<K>::point_size_without_gap(const Point_3& p) const
{
  const State& s = state();
  const internal::Vector_3d x = internal::Vector_3d::from_point(p);
  double h = std::numeric_limits<double>::infinity();
  for(const auto& g : s.gradings) {
    double d2 = std::numeric_limits<double>::infinity();
    for(std::size_t surface : g.surfaces)
      d2 = (std::min)(d2, CGAL::to_double(CGAL::squared_distance(s.brep->closest_point_on_surface(surface, p), p)));
    h = (std::min)(h, (std::min)(s.global, g.wall + g.slope * std::sqrt(d2)));
  }
  for(std::size_t i = 0; i < regions.size(); ++i)
    h = (std::min)(h, region_size(i, x));
  if(user_function)
    h = (std::min)(h, internal::checked_size(user_function(p), x, "the user function"));
  return h;
}

template <class K> double Sizing_field<K>::point_size(const Point_3& p) const
{
  const State& s = state();
  double h = point_size_without_gap(p);
  if(s.has_gap)
    h = (std::min)(h, s.gap(p));
  return h;
}

template <class K> double Sizing_field<K>::operator()(const Point_3& p) const
{
  if(state_)
    return (std::min)(state_->global, point_size(p));
  bool needs_binding = false;
  const double h = unbound_parts(p, needs_binding);
  const bool gap_only =
    gradings.empty() && std::none_of(regions.begin(), regions.end(),
                                     [](const Refinement_region& r) { return r.kind == Refinement_region::wake; });
  if(needs_binding && !gap_only)
    throw Error("Sizing_field: gradings and wakes need the field bound to a B-rep (call bind() first)");
  // unbound, the gap part is ignored: there is no surface to measure gaps on
  return global_size > 0 ? (std::min)(global_size, h) : h;
}

template <class K> double Sizing_field<K>::estimated_surface_triangles() const
{
  const State& s = state();
  const Brep<K>& brep = *s.brep;
  double total = 0;
  std::vector<typename Brep<K>::face_descriptor> all;
  for(auto f : brep.reference_mesh().faces())
    all.push_back(f);
  const auto patches =
    brep.reference_mesh().template property_map<typename Brep<K>::face_descriptor, Patch_id>("f:patch").first;
  internal::sample_reference_faces(
    brep, all, 8.0, 5,
    [&](const internal::Vector_3d& c, typename Brep<K>::face_descriptor f) {
      const Point_3 p(c.x, c.y, c.z);
      return (std::min)(s.surface_lengths[std::size_t(get(patches, f))], point_size(p));
    },
    [&](const internal::Vector_3d&, double area, typename Brep<K>::face_descriptor, double h) {
      total += area / (std::sqrt(3.0) / 4 * h * h);
    });
  return total;
}

template <class K>
void Sizing_field<K>::bind(const Brep<K>& brep, double default_size, const std::vector<std::string>& viscous)
{
  const std::vector<std::string> walls = gap_walls.empty() ? viscous : gap_walls;
  if(state_ && state_->brep == &brep && state_->made_from == description(default_size, viscous))
    return;
  check();
  using Vector_3d = internal::Vector_3d;
  auto s = std::make_shared<State>();
  s->brep = &brep;
  s->made_from = description(default_size, viscous);
  s->global = global_size > 0    ? global_size
              : default_size > 0 ? default_size
                                 : brep.bbox_diagonal() / Sizing_defaults::edges_per_diagonal;
  const auto surface_of = [&](const std::string& name, const std::string& what) {
    for(std::size_t i = 0; i < brep.number_of_surfaces(); ++i)
      if(brep.surface(i).name == name)
        return i;
    std::string names;
    for(const auto& surface : brep.surfaces())
      names += (names.empty() ? "" : ", ") + surface.name;
    throw Input_error("sizing_field: " + what + " names patch '" + name + "', which does not exist (patches: " + names +
                      ")");
  };
  internal::Surface_sizing sizing;
  sizing.target_edge_length = s->global;
  sizing.patch_edge_lengths = patch_sizes;
  sizing.curvature_tolerance = curvature_tolerance;
  s->surface_lengths = internal::surface_edge_lengths(brep, sizing);
  // gradings
  for(const Sizing_grading& g : gradings) {
    typename State::Grading_state gs;
    const std::vector<std::string>& names = g.patches.empty() ? viscous : g.patches;
    if(names.empty())
      throw Input_error("sizing_field: a grading names no patch (and there is no viscous patch to grade from)");
    double wall = std::numeric_limits<double>::infinity();
    for(const std::string& name : names) {
      const std::size_t i = surface_of(name, "a grading");
      gs.surfaces.push_back(i);
      wall = (std::min)(wall, s->surface_lengths[i]);
    }
    gs.wall = g.wall_size > 0 ? g.wall_size : wall;
    gs.slope = g.ratio - 1;
    s->gradings.push_back(gs);
  }
  // wakes: the body's faces flattened on the plane normal to the direction
  using Triangle_3 = typename K::Triangle_3;
  using Triangle_iterator = typename std::vector<Triangle_3>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Triangle_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  struct Shadow
  {
    std::vector<Triangle_3> triangles;
    Tree tree;
  };
  for(const Refinement_region& r : regions) {
    if(r.kind != Refinement_region::wake)
      continue;
    typename State::Wake_state w;
    const Vector_3d d = internal::vec(r.direction);
    w.d = d * (1 / d.length());
    const std::size_t body = surface_of(r.patch, "a wake region");
    const auto& mesh = brep.reference_mesh();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    auto shadow = std::make_shared<Shadow>();
    for(auto f : brep.surface(body).faces) {
      std::array<Vector_3d, 3> t;
      std::size_t k = 0;
      for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        const Vector_3d x = Vector_3d::from_point(mesh.point(v));
        const double along = x.dot(w.d);
        lo = (std::min)(lo, along);
        hi = (std::max)(hi, along);
        t[k++] = x - w.d * along;
      }
      const double area = (t[1] - t[0]).cross(t[2] - t[0]).length();
      const double scale = (std::max)((t[1] - t[0]).squared_length(), (t[2] - t[0]).squared_length());
      if(!(area > 1e-9 * scale))
        continue; // seen edge-on: its neighbours cover its shadow
      shadow->triangles.emplace_back(Point_3(t[0].x, t[0].y, t[0].z), Point_3(t[1].x, t[1].y, t[1].z),
                                     Point_3(t[2].x, t[2].y, t[2].z));
    }
    if(shadow->triangles.empty())
      throw Input_error("sizing_field: the wake region's patch '" + r.patch + "' casts no shadow along its direction");
    shadow->tree.insert(shadow->triangles.begin(), shadow->triangles.end());
    shadow->tree.accelerate_distance_queries();
    w.t0 = lo;
    w.body_end = hi;
    w.t1 = hi + r.length;
    w.tree = shadow;
    const Shadow* raw = shadow.get();
    w.distance_to_shadow = [raw](const Vector_3d& x) {
      return std::sqrt(CGAL::to_double(raw->tree.squared_distance(Point_3(x.x, x.y, x.z))));
    };
    s->wakes.push_back(std::move(w));
  }
  state_ = s; // the gap rays below evaluate the other parts
  // the gap part: rays into the fluid from the reference faces
  if(gap_cells > 0 && !walls.empty()) {
    const std::vector<std::string>& wall_names = walls;
    std::vector<bool> is_wall(brep.number_of_surfaces(), false);
    for(const std::string& name : wall_names)
      is_wall[surface_of(name, "gap_walls")] = true;
    using Face_primitive = CGAL::AABB_face_graph_triangle_primitive<typename Brep<K>::Reference_mesh>;
    using Face_tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Face_primitive>>;
    const auto& mesh = brep.reference_mesh();
    Face_tree tree(faces(mesh).first, faces(mesh).second, mesh);
    const auto patches = mesh.template property_map<typename Brep<K>::face_descriptor, Patch_id>("f:patch").first;
    const double facing = std::cos(30 * CGAL_PI / 180); // walls within 30 degrees of facing each other
    std::vector<Vector_3d> positions;
    std::vector<double> sizes;
    std::vector<typename Brep<K>::face_descriptor> all;
    for(auto f : mesh.faces())
      all.push_back(f);
    // the gap seen from a point of face f: along the face's normal into the fluid to the first face hit
    const auto gap_at = [&](const Vector_3d& c, typename Brep<K>::face_descriptor f) {
      const auto n = brep.face_normal(f);
      const typename K::Ray_3 ray(Point_3(c.x, c.y, c.z), -n);
      const auto skip = [f](typename Brep<K>::face_descriptor g) { return g == f; };
      const auto hit = tree.first_intersection(ray, skip);
      if(!hit)
        return std::numeric_limits<double>::infinity();
      const Point_3* q = boost::get<Point_3>(&hit->first);
      if(q == nullptr)
        return std::numeric_limits<double>::infinity(); // along a face: no gap across
      const auto g = hit->second;
      if(!is_wall[std::size_t(get(patches, f))] || !is_wall[std::size_t(get(patches, g))])
        return std::numeric_limits<double>::infinity(); // a gap is between two walls
      const auto m = brep.face_normal(g);
      if(!(CGAL::to_double(-(n * m)) >= facing))
        return std::numeric_limits<double>::infinity(); // not facing: a corner, not a gap
      return std::sqrt(CGAL::to_double(CGAL::squared_distance(*q, ray.source())));
    };
    const State& bound = *s;
    // one ray per piece of a reference face the size of the local surface size
    // (or of the gap's), about 200000 at most away from gaps: a finer sizing
    // is sampled more coarsely (and one over the cell budget is refused fast)
    const double spacing = (std::max)(1.0, std::sqrt(estimated_surface_triangles() / 2e5));
    std::size_t budget = 4000000; // rays at most
    internal::sample_reference_faces(
      brep, all, spacing, 12,
      [&](const Vector_3d& c, typename Brep<K>::face_descriptor f) {
        const Point_3 p(c.x, c.y, c.z);
        const double h0 = (std::min)(bound.surface_lengths[std::size_t(get(patches, f))], point_size_without_gap(p));
        if(budget == 0)
          return std::numeric_limits<double>::infinity();
        --budget;
        const double g = gap_at(c, f);
        // the gap asks for g / cells, never below gap_floor times the size
        return (std::max)(gap_floor * h0, (std::min)(h0, g / gap_cells));
      },
      [&](const Vector_3d& c, double, typename Brep<K>::face_descriptor f, double h) {
        const Point_3 p(c.x, c.y, c.z);
        const double h0 = (std::min)(bound.surface_lengths[std::size_t(get(patches, f))], point_size_without_gap(p));
        if(h < h0) {
          positions.push_back(c);
          sizes.push_back(h);
        }
      });
    if(!positions.empty()) {
      s->gap.build(positions, sizes, growth_rate, nullptr);
      s->has_gap = true;
      s->gap_refinements = positions.size();
      s->smallest_gap_size = *std::min_element(sizes.begin(), sizes.end());
    }
  }
}

} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_SIZING_FIELD_H
