// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Re-triangulation of the patches that are not inflated but touch the layers
// (pipeline stage 5 of DESIGN.md): the layer region's faces on such a patch
// cover a strip along the wall; the patch's triangles near the strip are
// replaced by a constrained Delaunay triangulation of (region minus strip)
// whose boundary is the strip's outer chain, so the patch conforms to the
// prism side faces lying on it. The rest of the patch keeps its triangles.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PATCH_RETRIANGULATION_RETRIANGULATE_PATCHES_ALONG_LAYERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PATCH_RETRIANGULATION_RETRIANGULATE_PATCHES_ALONG_LAYERS_H

#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/Patch_retriangulation_report.h>
#include <CGAL/Semistructured_mesh_3/internal/describe_point.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <list>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {
namespace Patch_retriangulation {

/// The triangles of all the patches that are not inflated, over the points
/// of the layer stack's mesh (points appended as needed), oriented out of the
/// domain, with their patch.
struct Non_viscous_triangles
{
  std::vector<std::array<Vertex_index, 3>> triangles;
  std::vector<Patch_id> patches;
  std::vector<Patch_retriangulation_report> reports;
  /// The wall faces of the columns left with no cell, on their (viscous) patch.
  std::vector<std::array<Vertex_index, 3>> bare_wall_triangles;
  std::vector<Patch_id> bare_wall_patches;
};

template <class K>
double smallest_angle_degrees(const typename K::Point_3& a, const typename K::Point_3& b,
                              const typename K::Point_3& c)
{
  const std::array<typename K::Point_3, 3> p{{a, b, c}};
  double smallest = 180;
  for(int i = 0; i < 3; ++i) {
    const auto u = p[std::size_t((i + 1) % 3)] - p[std::size_t(i)];
    const auto v = p[std::size_t((i + 2) % 3)] - p[std::size_t(i)];
    const double nu = std::sqrt(CGAL::to_double(u.squared_length())),
                 nv = std::sqrt(CGAL::to_double(v.squared_length()));
    if(nu == 0 || nv == 0)
      return 0;
    const double c_angle = (std::max)(-1.0, (std::min)(1.0, CGAL::to_double(u * v) / (nu * nv)));
    smallest = (std::min)(smallest, std::acos(c_angle) * 180 / CGAL_PI);
  }
  return smallest;
}

// Thrown inside one attempt when the region is too small for the strip (the
// strip's chain leaves it, or crosses its boundary): the caller grows it.
struct Region_too_small
{};

template <class K>
class Patch_retriangulator
{
  using Point_3 = typename K::Point_3;
  using Vector_3 = typename K::Vector_3;
  using Point_2 = typename K::Point_2;
  using Surface = Classified_surface_mesh<K>;
  using Mesh = typename Surface::Mesh;
  using face_descriptor = typename Mesh::Face_index;
  using vertex_descriptor = typename Mesh::Vertex_index;

  static constexpr Vertex_index free_vertex = (std::numeric_limits<Vertex_index>::max)();
  struct Face_info
  {
    int nesting = -1;
  };
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<Vertex_index, K>;
  using Fb0 = CGAL::Triangulation_face_base_with_info_2<Face_info, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fb0>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
  using Edge_key = std::pair<Vertex_index, Vertex_index>;
  using Patch_tree = CGAL::AABB_tree<
    CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<typename Brep<K>::Reference_mesh>>>;

public:
  // `new_vertex_index` maps the inflated numbering `layer * n + node` to the
  // vertices of `stack.mesh` (-1: dropped), after the prism removal; empty: the same.
  Patch_retriangulator(const Brep<K>& brep, const Surface& surface, const std::vector<bool>& viscous,
                       Layer_stack<K>& stack, const std::vector<std::int64_t>& new_vertex_index)
    : brep_(brep), surface_(surface), viscous_(viscous), stack_(stack),
      hybrid_of_surface_vertex_(surface.mesh().num_vertices(), free_vertex)
  {
    const std::size_t n = stack.number_of_nodes(), count = n * std::size_t(stack.number_of_layers + 1);
    for(std::size_t old = 0; old < count; ++old)
      stack_vertex_.push_back(new_vertex_index.empty() ? std::int64_t(old) : new_vertex_index[old]);
    node_layer_.assign(stack.mesh.number_of_vertices(), {-1, -1});
    for(std::size_t old = 0; old < count; ++old)
      if(stack_vertex_[old] >= 0)
        node_layer_[std::size_t(stack_vertex_[old])] = {long(old % n), int(old / n)};
  }

  // The wall faces of the given columns (indices into stack.surface_face_of_column).
  void add_bare_walls(const std::vector<std::size_t>& columns, Non_viscous_triangles& out)
  {
    const Mesh& mesh = surface_.mesh();
    for(std::size_t c : columns) {
      const face_descriptor f(typename Mesh::size_type(stack_.surface_face_of_column[c]));
      std::array<Vertex_index, 3> t;
      std::size_t k = 0;
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        t[k++] = hybrid(v);
      out.bare_wall_triangles.push_back(t);
      out.bare_wall_patches.push_back(surface_.patch(f));
    }
  }

  Non_viscous_triangles run()
  {
    const Mesh& mesh = surface_.mesh();
    const std::size_t number_of_patches = surface_.patch_names().size();
    // the layer region's faces on each patch that is not inflated
    std::vector<std::vector<std::vector<Vertex_index>>> strip(number_of_patches);
    for(const auto& t : stack_.mesh.boundary_triangles())
      if(is_plain_patch(t.patch))
        strip[std::size_t(t.patch)].push_back({t.vertices.begin(), t.vertices.end()});
    for(const auto& q : stack_.mesh.boundary_quadrilaterals())
      if(is_plain_patch(q.patch))
        strip[std::size_t(q.patch)].push_back({q.vertices.begin(), q.vertices.end()});

    Non_viscous_triangles out;
    std::vector<std::vector<face_descriptor>> patch_faces(number_of_patches);
    for(face_descriptor f : mesh.faces())
      patch_faces[std::size_t(surface_.patch(f))].push_back(f);
    for(std::size_t p = 0; p < number_of_patches; ++p) {
      if(viscous_[p])
        continue;
      std::vector<bool> replaced(mesh.num_faces(), false);
      if(!strip[p].empty())
        retriangulate(Patch_id(p), patch_faces[p], strip[p], replaced, out);
      for(face_descriptor f : patch_faces[p])
        if(!replaced[std::size_t(f)]) {
          std::array<Vertex_index, 3> t;
          std::size_t k = 0;
          for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            t[k++] = hybrid(v);
          out.triangles.push_back(t);
          out.patches.push_back(Patch_id(p));
        }
    }
    return out;
  }

private:
  bool is_plain_patch(Patch_id p) const
  {
    return p >= 0 && std::size_t(p) < viscous_.size() && !viscous_[std::size_t(p)];
  }

  // The stack's vertex of a surface vertex: a node's wall vertex, or a new copy.
  Vertex_index hybrid(vertex_descriptor v)
  {
    Vertex_index& h = hybrid_of_surface_vertex_[std::size_t(v)];
    if(h != free_vertex)
      return h;
    const long node = stack_.node_of_surface_vertex[std::size_t(v)];
    h = node >= 0 ? stack_vertex(std::size_t(node), 0) : stack_.mesh.add_vertex(surface_.mesh().point(v));
    return h;
  }

  // The vertex of `stack.mesh` of node `node` at `layer`; a wall vertex the
  // removal dropped (its columns have no cell left) is made again.
  Vertex_index stack_vertex(std::size_t node, int layer)
  {
    std::int64_t& v = stack_vertex_[std::size_t(layer) * stack_.number_of_nodes() + node];
    if(v < 0) {
      v = std::int64_t(stack_.mesh.add_vertex(surface_.mesh().point(
        vertex_descriptor(typename Mesh::size_type(stack_.surface_vertex_of_node[node])))));
      node_layer_.resize(stack_.mesh.number_of_vertices(), {-1, -1});
      node_layer_[std::size_t(v)] = {long(node), layer};
    }
    return Vertex_index(v);
  }

  // The stack's vertex of a surface vertex if it has one already, else an
  // index from first_provisional on that stands for it (no point made).
  static constexpr Vertex_index first_provisional = Vertex_index(1) << 31;
  Vertex_index provisional(vertex_descriptor v)
  {
    const Vertex_index h = hybrid_of_surface_vertex_[std::size_t(v)];
    if(h != free_vertex)
      return h;
    const long node = stack_.node_of_surface_vertex[std::size_t(v)];
    return node >= 0 ? stack_vertex(std::size_t(node), 0) : first_provisional + Vertex_index(std::size_t(v));
  }

  const Point_3& position(Vertex_index v) const
  {
    return v >= first_provisional ? surface_.mesh().point(vertex_descriptor(v - first_provisional))
                                  : stack_.mesh.point(v);
  }

  bool is_stack_vertex(Vertex_index v) const { return std::size_t(v) < node_layer_.size() && node_layer_[v].first >= 0; }
  std::size_t node_of(Vertex_index v) const { return std::size_t(node_layer_[v].first); }
  int layer_of(Vertex_index v) const { return node_layer_[v].second; }

  void retriangulate(Patch_id p, const std::vector<face_descriptor>& faces,
                     const std::vector<std::vector<Vertex_index>>& strip, std::vector<bool>& replaced,
                     Non_viscous_triangles& out)
  {
    const Mesh& mesh = surface_.mesh();
    const std::string& name = surface_.patch_names()[std::size_t(p)];
    // seed: the faces of the patch with a node vertex; then grow ring by ring
    std::vector<bool> in_region(mesh.num_faces(), false);
    for(face_descriptor f : faces)
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        if(stack_.node_of_surface_vertex[std::size_t(v)] >= 0)
          in_region[std::size_t(f)] = true;
    const std::size_t max_rings = 8;
    for(std::size_t rings = 1; rings <= max_rings; ++rings) {
      // grow one ring: faces of the patch sharing a vertex with the region
      std::vector<bool> touched(mesh.num_vertices(), false);
      for(face_descriptor f : faces)
        if(in_region[std::size_t(f)])
          for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            touched[std::size_t(v)] = true;
      std::size_t region_size = 0;
      for(face_descriptor f : faces) {
        for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
          if(touched[std::size_t(v)])
            in_region[std::size_t(f)] = true;
        region_size += in_region[std::size_t(f)];
      }
      std::vector<face_descriptor> region;
      for(face_descriptor f : faces)
        if(in_region[std::size_t(f)])
          region.push_back(f);
      try {
        Patch_retriangulation_report report = triangulate_region(p, region, strip, out);
        report.rings = rings;
        for(face_descriptor f : region)
          replaced[std::size_t(f)] = true;
        out.reports.push_back(report);
        return;
      } catch(const Region_too_small&) {
        if(region_size == faces.size())
          break;
      }
    }
    throw Meshing_error("re-triangulating patch " + name +
                        " along the layers: the layer side faces on it do not fit in the patch (their outer "
                        "chain crosses the patch boundary, or the patch is too curved to be flattened around them)");
  }

  Patch_retriangulation_report triangulate_region(Patch_id p, const std::vector<face_descriptor>& region,
                                                  const std::vector<std::vector<Vertex_index>>& strip,
                                                  Non_viscous_triangles& out)
  {
    const Mesh& mesh = surface_.mesh();
    Patch_retriangulation_report report;
    report.patch = surface_.patch_names()[std::size_t(p)];
    report.replaced_triangles = region.size();
    report.strip_faces = strip.size();

    // directed boundary edges of the region and of the strip (both oriented out of the domain)
    std::set<Edge_key> region_edges, strip_edges;
    Vector_3 normal(0, 0, 0);
    Point_3 origin;
    for(face_descriptor f : region) {
      std::array<Vertex_index, 3> t;
      std::array<Point_3, 3> q;
      std::size_t k = 0;
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        q[k] = mesh.point(v);
        t[k++] = provisional(v);
      }
      for(std::size_t i = 0; i < 3; ++i)
        region_edges.insert({t[i], t[(i + 1) % 3]});
      origin = q[0];
      normal = normal + CGAL::cross_product(q[1] - q[0], q[2] - q[0]);
      report.min_angle_before = (std::min)(report.min_angle_before, smallest_angle_degrees<K>(q[0], q[1], q[2]));
    }
    for(const auto& face : strip)
      for(std::size_t i = 0; i < face.size(); ++i)
        strip_edges.insert({face[i], face[(i + 1) % face.size()]});
    const auto boundary_of = [](const std::set<Edge_key>& edges) {
      std::set<Edge_key> boundary;
      for(const Edge_key& e : edges)
        if(!edges.count({e.second, e.first}))
          boundary.insert(e);
      return boundary;
    };
    const std::set<Edge_key> region_boundary = boundary_of(region_edges), strip_boundary = boundary_of(strip_edges);
    std::set<Vertex_index> strip_vertices;
    for(const auto& face : strip)
      strip_vertices.insert(face.begin(), face.end());
    // the strip must lie in the region: its wall edges are region boundary edges
    std::size_t wall_edges = 0;
    for(const Edge_key& e : strip_boundary)
      wall_edges += region_boundary.count(e);
    if(wall_edges == 0)
      throw Region_too_small();

    // the top of each column on the patch: the highest layer of the node among the strip's vertices
    std::map<std::size_t, int> column_top;
    for(Vertex_index v : strip_vertices)
      if(is_stack_vertex(v)) {
        int& top = column_top[node_of(v)];
        top = (std::max)(top, layer_of(v));
      }
    std::set<std::size_t> column_ends; // nodes whose column is a side of the strip (it runs along a B-rep edge)
    std::vector<Edge_key> constraints;
    for(const Edge_key& e : strip_boundary) {
      if(region_boundary.count(e))
        continue; // on the wall: the strip and the region share it
      if(is_stack_vertex(e.first) && is_stack_vertex(e.second) && node_of(e.first) == node_of(e.second)) {
        column_ends.insert(node_of(e.first));
        continue;
      }
      constraints.push_back({e.second, e.first});
    }
    const auto lifted = [&](Vertex_index v) {
      if(is_stack_vertex(v) && layer_of(v) == 0 && column_ends.count(node_of(v)))
        return stack_vertex(node_of(v), column_top[node_of(v)]);
      return v;
    };
    for(const Edge_key& e : region_boundary) {
      if(strip_boundary.count(e))
        continue;
      const Edge_key c{lifted(e.first), lifted(e.second)};
      if(c.first == c.second)
        throw Region_too_small();
      constraints.push_back(c);
    }
    skip_vertices_covered_by_columns(p, region, column_ends, column_top, constraints);
    // the boundary is a set of closed loops
    std::map<Vertex_index, int> balance;
    for(const Edge_key& c : constraints) {
      ++balance[c.first];
      --balance[c.second];
    }
    for(const auto& b : balance)
      if(b.second != 0)
        throw Region_too_small();

    // a plane frame (e1, e2, normal): counterclockwise in 2D is out of the domain in 3D
    const double length = std::sqrt(CGAL::to_double(normal.squared_length()));
    if(!(length > 0))
      throw Region_too_small();
    const Vector_3 n = normal / length;
    Vector_3 axis = std::abs(CGAL::to_double(n.x())) < 0.6 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0);
    Vector_3 e1 = axis - (axis * n) * n;
    e1 = e1 / std::sqrt(CGAL::to_double(e1.squared_length()));
    const Vector_3 e2 = CGAL::cross_product(n, e1);
    const auto flat = [&](const Point_3& q) { return Point_2((q - origin) * e1, (q - origin) * e2); };
    std::map<Vertex_index, Point_2> flat_of;
    for(const Edge_key& c : constraints)
      for(Vertex_index v : {c.first, c.second})
        flat_of.emplace(v, flat(position(v)));
    // the flattening must keep every face of the region and of the strip counterclockwise
    for(face_descriptor f : region) {
      std::array<Point_2, 3> q;
      std::size_t k = 0;
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        q[k++] = flat(mesh.point(v));
      if(CGAL::orientation(q[0], q[1], q[2]) != CGAL::LEFT_TURN)
        throw_not_flat(report.patch);
    }
    for(const auto& face : strip)
      for(std::size_t i = 1; i + 1 < face.size(); ++i)
        if(CGAL::orientation(flat(position(face[0])), flat(position(face[i])), flat(position(face[i + 1]))) !=
           CGAL::LEFT_TURN)
          throw_not_flat(report.patch);

    // the inner points kept: original vertices strictly inside (region minus strip), not too close to the chain
    CDT boundary_only;
    insert_constraints(boundary_only, constraints, flat_of);
    std::vector<Point_2> inner;
    std::set<Vertex_index> seen;
    for(face_descriptor f : region)
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        const Vertex_index h = provisional(v);
        if(h < first_provisional || !seen.insert(h).second)
          continue; // a node, or a vertex of the boundary
        const Point_2 q = flat(mesh.point(v));
        typename CDT::Locate_type type;
        int li;
        const auto located = boundary_only.locate(q, type, li);
        if(type != CDT::FACE || located->info().nesting % 2 != 1)
          continue;
        // local spacing: the mean length of the surface edges at v
        double spacing = 0;
        std::size_t count = 0;
        for(auto w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
          spacing += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(v), mesh.point(w))));
          ++count;
        }
        spacing /= double(count);
        if(distance_to_chain(q, constraints, flat_of, strip_vertices) < 0.5 * spacing)
          continue;
        inner.push_back(q);
      }

    // Delaunay triangulation of the domain, then a few passes of smoothing of its inner points
    CDT cdt;
    for(int pass = 0;; ++pass) {
      cdt.clear();
      insert_constraints(cdt, constraints, flat_of);
      for(const Point_2& q : inner) {
        const auto v = cdt.insert(q);
        v->info() = free_vertex;
      }
      if(cdt.number_of_vertices() != flat_of.size() + inner.size() ||
         number_of_constrained_edges(cdt) != constraints.size())
        throw Region_too_small(); // an inner point on the boundary
      mark_domain(cdt);
      if(pass == 3)
        break;
      inner.clear();
      for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
        if(v->info() != free_vertex)
          continue;
        double x = 0, y = 0;
        std::size_t count = 0;
        auto c = cdt.incident_vertices(v), done = c;
        do {
          x += CGAL::to_double(c->point().x());
          y += CGAL::to_double(c->point().y());
          ++count;
        } while(++c != done);
        const Point_2 target(x / double(count), y / double(count));
        // keep the move only if every triangle around stays counterclockwise (exact)
        bool valid = true;
        auto f = cdt.incident_faces(v), first = f;
        do {
          const int i = f->index(v);
          valid = valid && CGAL::orientation(target, f->vertex(cdt.ccw(i))->point(),
                                             f->vertex(cdt.cw(i))->point()) == CGAL::LEFT_TURN;
        } while(++f != first);
        if(valid)
          v->set_point(target);
        inner.push_back(v->point());
      }
    }

    // the triangles, inner points lifted back onto the reference surface
    std::map<typename CDT::Vertex_handle, Vertex_index> new_vertex;
    const auto vertex_of = [&](typename CDT::Vertex_handle v) {
      if(v->info() != free_vertex) // a vertex of the boundary: now a vertex of the mesh
        return v->info() >= first_provisional ? hybrid(vertex_descriptor(v->info() - first_provisional)) : v->info();
      auto found = new_vertex.find(v);
      if(found != new_vertex.end())
        return found->second;
      const double x = CGAL::to_double(v->point().x()), y = CGAL::to_double(v->point().y());
      const Point_3 in_plane = origin + x * e1 + y * e2;
      const Vertex_index id = stack_.mesh.add_vertex(lift(p, in_plane, n));
      new_vertex.emplace(v, id);
      return id;
    };
    for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if(f->info().nesting % 2 != 1)
        continue;
      const std::array<Vertex_index, 3> t{{vertex_of(f->vertex(0)), vertex_of(f->vertex(1)), vertex_of(f->vertex(2))}};
      const auto& q = stack_.mesh.points();
      // still out of the domain after the lift: on the side of the patch's normal at its centroid (exact on
      // the constructed points)
      const Point_3 centroid = CGAL::centroid(q[t[0]], q[t[1]], q[t[2]]);
      if(CGAL::orientation(q[t[0]], q[t[1]], q[t[2]], q[t[0]] + brep_.normal(std::size_t(p), centroid)) !=
         CGAL::POSITIVE)
        throw Meshing_error("re-triangulating patch " + report.patch + ": a new triangle at " +
                            describe_point(q[t[0]]) + " folds over when put back on the surface");
      report.min_angle_after = (std::min)(report.min_angle_after, smallest_angle_degrees<K>(q[t[0]], q[t[1]], q[t[2]]));
      out.triangles.push_back(t);
      out.patches.push_back(p);
      ++report.new_triangles;
    }
    return report;
  }

  // A column sliding along a B-rep edge passes the vertices of the patch's
  // border on that edge when the stack is thicker than the spacing there
  // (a flat plate's leading edge sliding upstream): such a vertex, between the
  // column's foot and top (exact angle and distance comparisons), is dropped
  // and the border runs from the column's top to the first vertex beyond. The
  // patch across the edge slides the same column and drops it too.
  void skip_vertices_covered_by_columns(Patch_id p, const std::vector<face_descriptor>& region,
                                        const std::set<std::size_t>& column_ends,
                                        const std::map<std::size_t, int>& column_top,
                                        std::vector<Edge_key>& constraints)
  {
    const Mesh& mesh = surface_.mesh();
    std::map<Vertex_index, vertex_descriptor> surface_vertex;
    std::set<face_descriptor> in_region(region.begin(), region.end());
    for(face_descriptor f : region)
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        surface_vertex.emplace(provisional(v), v);
    for(std::size_t c : column_ends) {
      const auto top_layer = column_top.find(c);
      if(top_layer == column_top.end() || top_layer->second == 0)
        continue;
      const Vertex_index foot = stack_vertex(c, 0), top = stack_vertex(c, top_layer->second);
      const Point_3 &foot_point = position(foot), &top_point = position(top);
      for(bool merged = true; merged;) {
        merged = false;
        for(std::size_t i = 0; i < constraints.size() && !merged; ++i) {
          const bool outgoing = constraints[i].first == top;
          const Vertex_index x = outgoing ? constraints[i].second : constraints[i].first;
          if((!outgoing && constraints[i].second != top) || is_stack_vertex(x))
            continue;
          const Point_3& q = position(x);
          if(CGAL::angle(q, foot_point, top_point) != CGAL::ACUTE ||
             CGAL::compare_distance_to_point(foot_point, q, top_point) == CGAL::LARGER)
            continue;
          const auto v = surface_vertex.find(x);
          if(v == surface_vertex.end())
            throw Region_too_small();
          if(surface_.dimension(v->second) == 0)
            throw Meshing_error("re-triangulating patch " + surface_.patch_names()[std::size_t(p)] +
                                ": the layers sliding from " + describe_point(foot_point) +
                                " pass the B-rep corner at " + describe_point(q) +
                                " (the stack is thicker than the edge is long there): use a thinner stack");
          for(face_descriptor f : CGAL::faces_around_target(mesh.halfedge(v->second), mesh))
            if(f != mesh.null_face() && surface_.patch(f) == p && !in_region.count(f))
              throw Region_too_small();
          for(std::size_t j = 0; j < constraints.size(); ++j)
            if(j != i && (outgoing ? constraints[j].first == x : constraints[j].second == x)) {
              if(outgoing)
                constraints[i].second = constraints[j].second;
              else
                constraints[i].first = constraints[j].first;
              constraints.erase(constraints.begin() + std::ptrdiff_t(j));
              merged = true;
              break;
            }
          if(!merged)
            throw Region_too_small();
        }
      }
    }
  }

  // The point of the reference surface of patch `p` on the line through `q`
  // along the plane's normal `n` nearest to `q`: a lift along the normal keeps
  // the flat triangulation's orientation, where the closest point could shift
  // a point of a curved patch sideways; the closest point if the line misses.
  Point_3 lift(Patch_id p, const Point_3& q, const Vector_3& n)
  {
    using Line_3 = typename K::Line_3;
    if(!patch_tree_ || patch_tree_patch_ != p) {
      const auto& faces = brep_.surface(std::size_t(p)).faces;
      patch_tree_ = std::make_unique<Patch_tree>(faces.begin(), faces.end(), brep_.reference_mesh());
      patch_tree_patch_ = p;
    }
    std::vector<typename Patch_tree::template Intersection_and_primitive_id<Line_3>::Type> hits;
    patch_tree_->all_intersections(Line_3(q, n), std::back_inserter(hits));
    bool found = false;
    Point_3 best = q;
    double best_distance = 0;
    for(const auto& hit : hits)
      if(const Point_3* point = boost::get<Point_3>(&hit.first)) {
        const double d = CGAL::to_double(CGAL::squared_distance(*point, q));
        if(!found || d < best_distance) {
          found = true;
          best = *point;
          best_distance = d;
        }
      }
    return found ? best : brep_.closest_point_on_surface(std::size_t(p), q);
  }

  static std::size_t number_of_constrained_edges(const CDT& cdt)
  {
    std::size_t count = 0;
    for(auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e)
      count += cdt.is_constrained(*e);
    return count;
  }

  [[noreturn]] static void throw_not_flat(const std::string& patch)
  {
    (void)patch;
    throw Region_too_small();
  }

  double distance_to_chain(const Point_2& q, const std::vector<Edge_key>& constraints,
                           const std::map<Vertex_index, Point_2>& flat_of,
                           const std::set<Vertex_index>& strip_vertices) const
  {
    double best = std::numeric_limits<double>::infinity();
    for(const Edge_key& c : constraints) {
      if(!strip_vertices.count(c.first) && !strip_vertices.count(c.second))
        continue;
      const typename K::Segment_2 s(flat_of.at(c.first), flat_of.at(c.second));
      best = (std::min)(best, std::sqrt(CGAL::to_double(CGAL::squared_distance(q, s))));
    }
    return best;
  }

  void insert_constraints(CDT& cdt, const std::vector<Edge_key>& constraints,
                          const std::map<Vertex_index, Point_2>& flat_of) const
  {
    std::map<Vertex_index, typename CDT::Vertex_handle> handle;
    for(const auto& entry : flat_of) {
      const std::size_t before = cdt.number_of_vertices();
      const auto v = cdt.insert(entry.second);
      if(cdt.number_of_vertices() == before)
        throw Region_too_small(); // two boundary points at one place in the plane
      v->info() = entry.first;
      handle[entry.first] = v;
    }
    try {
      for(const Edge_key& c : constraints)
        cdt.insert_constraint(handle[c.first], handle[c.second]);
    } catch(const typename CDT::Intersection_of_constraints_exception&) {
      throw Region_too_small();
    }
    // no constraint went through another boundary point
    for(const Edge_key& c : constraints)
      if(!cdt.is_edge(handle[c.first], handle[c.second]))
        throw Region_too_small();
    mark_domain(cdt);
    // the domain lies on the left of each boundary edge, and only there
    for(const Edge_key& c : constraints) {
      typename CDT::Face_handle f;
      int i = 0;
      cdt.is_edge(handle[c.first], handle[c.second], f, i);
      // f has the edge opposite to vertex i; it is on the left of (first, second) iff first = ccw(i)
      const bool left_is_f = f->vertex(cdt.ccw(i)) == handle[c.first];
      const auto left = left_is_f ? f : f->neighbor(i);
      const auto right = left_is_f ? f->neighbor(i) : f;
      if(cdt.is_infinite(left) || left->info().nesting % 2 != 1 ||
         (!cdt.is_infinite(right) && right->info().nesting % 2 == 1))
        throw Region_too_small();
    }
  }

  // nesting level of each face: 0 outside, +1 across each constraint
  static void mark_domain(CDT& cdt)
  {
    for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
      f->info().nesting = -1;
    std::list<typename CDT::Edge> border;
    const auto flood = [&](typename CDT::Face_handle start, int level) {
      if(start->info().nesting != -1)
        return;
      std::list<typename CDT::Face_handle> queue{start};
      while(!queue.empty()) {
        auto f = queue.front();
        queue.pop_front();
        if(f->info().nesting != -1)
          continue;
        f->info().nesting = level;
        for(int i = 0; i < 3; ++i) {
          auto g = f->neighbor(i);
          if(g->info().nesting != -1)
            continue;
          if(f->is_constrained(i))
            border.push_back(typename CDT::Edge(f, i));
          else
            queue.push_back(g);
        }
      }
    };
    flood(cdt.infinite_face(), 0);
    while(!border.empty()) {
      const auto e = border.front();
      border.pop_front();
      const auto g = e.first->neighbor(e.second);
      if(g->info().nesting == -1)
        flood(g, e.first->info().nesting + 1);
    }
  }

  const Brep<K>& brep_;
  const Surface& surface_;
  const std::vector<bool>& viscous_;
  Layer_stack<K>& stack_;
  std::vector<Vertex_index> hybrid_of_surface_vertex_;
  std::vector<std::int64_t> stack_vertex_;               // inflated numbering -> stack.mesh, -1 if dropped
  std::vector<std::pair<long, int>> node_layer_;        // stack.mesh vertex -> (node, layer), or -1
  std::unique_ptr<Patch_tree> patch_tree_;              // the AABB tree of the patch being lifted onto
  Patch_id patch_tree_patch_ = -1;
};

/// The triangles of the patches that are not inflated, those touching the
/// layers re-triangulated (see the file comment), and the wall faces of the
/// columns left with no cell; new points are appended to `stack.mesh`.
/// `new_vertex_index` and `removed_columns` are those of the prism removal's
/// report (empty if the stack is as inflated).
template <class K>
Non_viscous_triangles retriangulate_patches_along_layers(const Brep<K>& brep, const Classified_surface_mesh<K>& surface,
                                                         const std::vector<bool>& is_viscous_patch, Layer_stack<K>& stack,
                                                         const std::vector<std::int64_t>& new_vertex_index = {},
                                                         const std::vector<std::size_t>& removed_columns = {})
{
  Patch_retriangulator<K> retriangulator(brep, surface, is_viscous_patch, stack, new_vertex_index);
  Non_viscous_triangles out = retriangulator.run();
  retriangulator.add_bare_walls(removed_columns, out);
  return out;
}

} // namespace Patch_retriangulation
} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PATCH_RETRIANGULATION_RETRIANGULATE_PATCHES_ALONG_LAYERS_H
