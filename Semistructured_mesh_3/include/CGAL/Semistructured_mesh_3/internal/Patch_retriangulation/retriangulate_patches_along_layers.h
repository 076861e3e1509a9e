// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Re-triangulation of the patches that are not inflated but touch the layers
// (user manual, "Re-triangulating the patches next to the layers"): the layer
// region's faces on such a patch cover strips along the walls; the patch's
// triangles near a strip are replaced by a constrained Delaunay triangulation
// of (region minus strip) whose boundary is the strip's outer chain, so the
// patch conforms to the prism side faces lying on it. The rest of the patch
// keeps its triangles. A patch is the user's boundary condition, not a face:
// it is re-triangulated piece by piece (a connected part of one sheet around
// the strips that touch it), each piece in its own chart (Region_chart.h).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PATCH_RETRIANGULATION_RETRIANGULATE_PATCHES_ALONG_LAYERS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_PATCH_RETRIANGULATION_RETRIANGULATE_PATCHES_ALONG_LAYERS_H

#include <CGAL/Semistructured_mesh_3/Patch_triangles.h>
#include <CGAL/Semistructured_mesh_3/Brep.h>
#include <CGAL/Semistructured_mesh_3/Classified_surface_mesh.h>
#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/Layer_stack.h>
#include <CGAL/Semistructured_mesh_3/Patch_retriangulation_report.h>
#include <CGAL/Semistructured_mesh_3/internal/Patch_retriangulation/Region_chart.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/describe_point.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/mark_nesting_levels.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <list>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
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
/// What the re-triangulation gives (public: Patch_triangles.h).
using Non_viscous_triangles = Semistructured_mesh_3::Patch_triangles;

template <class K>
double smallest_angle_degrees(const typename K::Point_3& a, const typename K::Point_3& b,
                              const typename K::Point_3& c)
{
  if(a == b || b == c || c == a)
    return 0;
  return CGAL::to_double((std::min)({CGAL::approximate_angle(b, a, c), CGAL::approximate_angle(c, b, a),
                                     CGAL::approximate_angle(a, c, b)}));
}

// Thrown inside one attempt when the region is too small for the strip (the
// strip's chain leaves it, or crosses its boundary): the caller grows it.
struct Region_too_small
{
  const char* reason = "the strip's outer chain crosses the region's boundary";
};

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
      hybrid_of_surface_vertex_(surface.mesh().num_vertices(), free_vertex),
      sheet_of_face_(surface.mesh().num_faces(), -1), inflated_face_(surface.mesh().num_faces(), false)
  {
    // the faces under columns: the viscous patches' and the aprons' (see flat_junction_aprons.h)
    for(std::size_t f : stack.surface_face_of_column)
      inflated_face_[f] = true;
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
    const auto on_wall = [&](Vertex_index v) { return is_stack_vertex(v) && layer_of(v) == 0; };
    for(const auto& t : stack_.mesh.boundary_triangles())
      if(is_plain_patch(t.patch) && !(on_wall(t.vertices[0]) && on_wall(t.vertices[1]) && on_wall(t.vertices[2])))
        strip[std::size_t(t.patch)].push_back({t.vertices.begin(), t.vertices.end()}); // an apron's wall: no strip
    for(const auto& q : stack_.mesh.boundary_quadrilaterals())
      if(is_plain_patch(q.patch))
        strip[std::size_t(q.patch)].push_back({q.vertices.begin(), q.vertices.end()});

    Non_viscous_triangles out;
    std::vector<std::vector<face_descriptor>> patch_faces(number_of_patches);
    for(face_descriptor f : mesh.faces())
      if(!inflated_face_[std::size_t(f)])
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

  // What the triangulation of a piece makes, before anything is added to the
  // stack's mesh (a piece may still be merged with another one and redone).
  struct Piece_triangulation
  {
    // corners: a vertex of the stack's mesh or a provisional one (>= 0), or new point -1 - k
    std::vector<std::array<std::int64_t, 3>> triangles;
    std::vector<Point_3> new_points;
    Chart_kind chart = Chart_kind::plane;
    double min_angle_before = 180, min_angle_after = 180;
  };

  // A piece of a patch: connected faces of one sheet around the strip faces on them.
  struct Piece
  {
    std::size_t sheet = 0;
    std::vector<face_descriptor> faces; // the region: the faces with a node, then the rings grown around them
    std::vector<std::size_t> strip;     // indices into the patch's strip faces
    std::size_t rings = 0;
    bool alive = true;
    std::optional<Piece_triangulation> result;
  };

  template <class Range>
  Point_3 centroid_of(const Range& points) const
  {
    double x = 0, y = 0, z = 0, count = 0;
    for(const Point_3& q : points) {
      x += CGAL::to_double(q.x());
      y += CGAL::to_double(q.y());
      z += CGAL::to_double(q.z());
      ++count;
    }
    return Point_3(x / count, y / count, z / count);
  }

  // The pieces of patch `p`: its faces with a node vertex and its strip faces,
  // joined where they share an edge and lie on the same sheet; a group with no
  // strip face is no piece (its faces keep their triangles).
  std::vector<Piece> find_pieces(Patch_id p, const std::vector<face_descriptor>& faces,
                                 const std::vector<std::vector<Vertex_index>>& strip)
  {
    const Mesh& mesh = surface_.mesh();
    for(face_descriptor f : faces) {
      std::vector<Point_3> corners;
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        corners.push_back(mesh.point(v));
      sheet_of_face_[std::size_t(f)] = long(brep_.sheet_at(std::size_t(p), centroid_of(corners)));
    }
    std::vector<face_descriptor> seeds;
    for(face_descriptor f : faces)
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        if(stack_.node_of_surface_vertex[std::size_t(v)] >= 0) {
          seeds.push_back(f);
          break;
        }
    // items: the seed faces, then the strip faces
    const std::size_t n = seeds.size() + strip.size();
    std::vector<std::size_t> sheet(n), parent(n);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    const auto find = [&](std::size_t i) {
      while(parent[i] != i)
        i = parent[i] = parent[parent[i]];
      return i;
    };
    std::map<Edge_key, std::vector<std::size_t>> items_of_edge;
    const auto add_edges = [&](std::size_t item, const std::vector<Vertex_index>& corners) {
      for(std::size_t k = 0; k < corners.size(); ++k) {
        const Vertex_index a = corners[k], b = corners[(k + 1) % corners.size()];
        items_of_edge[{(std::min)(a, b), (std::max)(a, b)}].push_back(item);
      }
    };
    for(std::size_t i = 0; i < seeds.size(); ++i) {
      sheet[i] = std::size_t(sheet_of_face_[std::size_t(seeds[i])]);
      std::vector<Vertex_index> corners;
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(seeds[i]), mesh))
        corners.push_back(provisional(v));
      add_edges(i, corners);
    }
    for(std::size_t k = 0; k < strip.size(); ++k) {
      std::vector<Point_3> corners;
      for(Vertex_index v : strip[k])
        corners.push_back(position(v));
      sheet[seeds.size() + k] = brep_.sheet_at(std::size_t(p), centroid_of(corners));
      add_edges(seeds.size() + k, strip[k]);
    }
    for(const auto& entry : items_of_edge)
      for(std::size_t i = 0; i < entry.second.size(); ++i)
        for(std::size_t j = i + 1; j < entry.second.size(); ++j)
          if(sheet[entry.second[i]] == sheet[entry.second[j]])
            parent[find(entry.second[i])] = find(entry.second[j]);
    std::map<std::size_t, std::size_t> piece_of_root; // in the order of the first seed face: deterministic
    std::vector<Piece> pieces;
    for(std::size_t i = 0; i < seeds.size(); ++i) {
      auto found = piece_of_root.emplace(find(i), pieces.size());
      if(found.second) {
        pieces.emplace_back();
        pieces.back().sheet = sheet[i];
      }
      pieces[found.first->second].faces.push_back(seeds[i]);
    }
    for(std::size_t k = 0; k < strip.size(); ++k) {
      const auto found = piece_of_root.find(find(seeds.size() + k));
      if(found == piece_of_root.end())
        throw Meshing_error("re-triangulating patch " + surface_.patch_names()[std::size_t(p)] +
                            ": a layer side face at " + describe_point(position(strip[k][0])) +
                            " does not stand on a wall edge of the patch (internal error)");
      pieces[found->second].strip.push_back(k);
    }
    pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [](const Piece& piece) { return piece.strip.empty(); }),
                 pieces.end());
    return pieces;
  }

  // Grows piece `i` by one ring: the faces of its patch and sheet that share a
  // vertex with it. A piece met on the way is merged into it. Returns the
  // number of faces added.
  std::size_t grow(Patch_id p, std::vector<Piece>& pieces, std::size_t i, std::vector<long>& owner)
  {
    const Mesh& mesh = surface_.mesh();
    std::set<vertex_descriptor> touched;
    for(face_descriptor f : pieces[i].faces)
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        touched.insert(v);
    std::vector<face_descriptor> ring;
    for(vertex_descriptor v : touched)
      for(face_descriptor f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
        if(f != Mesh::null_face() && surface_.patch(f) == p && !inflated_face_[std::size_t(f)] &&
           sheet_of_face_[std::size_t(f)] == long(pieces[i].sheet) && owner[std::size_t(f)] != long(i))
          ring.push_back(f);
    std::size_t added = 0;
    for(face_descriptor f : ring) {
      const long other = owner[std::size_t(f)];
      if(other == long(i))
        continue;
      if(other >= 0) { // another piece: the two become one
        Piece& merged = pieces[std::size_t(other)];
        for(face_descriptor g : merged.faces)
          owner[std::size_t(g)] = long(i);
        pieces[i].faces.insert(pieces[i].faces.end(), merged.faces.begin(), merged.faces.end());
        pieces[i].strip.insert(pieces[i].strip.end(), merged.strip.begin(), merged.strip.end());
        added += merged.faces.size();
        merged = Piece();
        merged.alive = false;
        continue;
      }
      owner[std::size_t(f)] = long(i);
      pieces[i].faces.push_back(f);
      ++added;
    }
    return added;
  }

  void retriangulate(Patch_id p, const std::vector<face_descriptor>& faces,
                     const std::vector<std::vector<Vertex_index>>& strip, std::vector<bool>& replaced,
                     Non_viscous_triangles& out)
  {
    const std::string& name = surface_.patch_names()[std::size_t(p)];
    std::vector<Piece> pieces = find_pieces(p, faces, strip);
    std::vector<long> owner(surface_.mesh().num_faces(), -1);
    for(std::size_t i = 0; i < pieces.size(); ++i)
      for(face_descriptor f : pieces[i].faces)
        owner[std::size_t(f)] = long(i);
    const std::size_t max_rings = 8;
    for(std::size_t i = 0; i < pieces.size(); ++i) {
      if(!pieces[i].alive)
        continue;
      const std::size_t count = pieces.size();
      for(std::size_t rings = 1;; ++rings) {
        const std::size_t added = grow(p, pieces, i, owner);
        std::vector<std::vector<Vertex_index>> piece_strip;
        for(std::size_t k : pieces[i].strip)
          piece_strip.push_back(strip[k]);
        try {
          pieces[i].result = triangulate_region(p, pieces[i].sheet, pieces[i].faces, piece_strip);
          pieces[i].rings = rings;
          break;
        } catch(const Region_too_small& failure) {
          if(added == 0 || rings == max_rings)
            throw Meshing_error("re-triangulating patch " + name + " along the layers: piece " +
                                std::to_string(i + 1) + " of " + std::to_string(count) + " (the layer strip at " +
                                describe_point(position(piece_strip.front().front())) +
                                ") cannot be re-triangulated within " + std::to_string(rings) +
                                " rings of triangles of its sheet: " + failure.reason +
                                (added == 0 ? std::string(" (the strip leaves its patch, or the patch folds too much "
                                                          "around it)")
                                            : std::string(" (the strip leaves its patch, the patch folds too much "
                                                          "around it, or the layers are many times thicker than "
                                                          "the patch's triangles there: thinner layers, fewer of "
                                                          "them, or larger triangles on " + name + " help)")));
        }
      }
    }

    // the pieces' triangles, in piece order (deterministic numbering of the new vertices)
    Patch_retriangulation_report report;
    report.patch = name;
    for(const Piece& piece : pieces) {
      if(!piece.alive)
        continue;
      const Piece_triangulation& result = *piece.result;
      ++report.pieces;
      report.parameterised_pieces += result.chart == Chart_kind::parameterised;
      report.rings = (std::max)(report.rings, piece.rings);
      report.replaced_triangles += piece.faces.size();
      report.strip_faces += piece.strip.size();
      report.new_triangles += result.triangles.size();
      report.min_angle_before = (std::min)(report.min_angle_before, result.min_angle_before);
      report.min_angle_after = (std::min)(report.min_angle_after, result.min_angle_after);
      std::vector<Vertex_index> new_vertex;
      for(const Point_3& q : result.new_points)
        new_vertex.push_back(stack_.mesh.add_vertex(q));
      for(const auto& t : result.triangles) {
        std::array<Vertex_index, 3> triangle;
        for(std::size_t k = 0; k < 3; ++k) {
          const std::int64_t c = t[k];
          triangle[k] = c < 0                                  ? new_vertex[std::size_t(-1 - c)]
                        : Vertex_index(c) >= first_provisional ? hybrid(vertex_descriptor(Vertex_index(c) - first_provisional))
                                                               : Vertex_index(c);
        }
        out.triangles.push_back(triangle);
        out.patches.push_back(p);
      }
      for(face_descriptor f : piece.faces)
        replaced[std::size_t(f)] = true;
    }
    out.reports.push_back(report);
  }

  // The boundaries of a region and of the layer strip in it.
  struct Region_boundary
  {
    std::set<Edge_key> region, strip; // directed edges, both oriented out of the domain
    std::set<Vertex_index> strip_vertices;
  };

  // The boundary chain of what is left of a region once the strip is cut out
  // of it, in the chart.
  struct Boundary_chain
  {
    std::vector<Edge_key> constraints;
    std::map<Vertex_index, Point_2> flat_of;
  };

  using Chart = Region_chart<K, Mesh>;

  // Re-triangulates the region of patch `p` on sheet `sheet` minus the layer
  // strip standing on it: the boundary chain (step 1), a chart (2), the inner
  // points kept (3), a constrained Delaunay triangulation smoothed (4), and
  // its triangles put back on the surface (5).
  Piece_triangulation triangulate_region(Patch_id p, std::size_t sheet, const std::vector<face_descriptor>& region,
                                         const std::vector<std::vector<Vertex_index>>& strip)
  {
    Piece_triangulation report;
    const Region_boundary boundary = boundaries_of(region, strip, report);
    Boundary_chain chain{constraints_of(p, sheet, region, boundary), {}};
    const Chart chart = chart_of(region, strip);
    report.chart = chart.kind();
    for(const Edge_key& c : chain.constraints)
      for(Vertex_index v : {c.first, c.second})
        chain.flat_of.emplace(v, chart_point(chart, v));
    CDT cdt;
    triangulate_and_smooth(cdt, chain, inner_points(region, chart, chain, boundary.strip_vertices));
    lift_triangles(p, sheet, chart, cdt, report);
    return report;
  }

  // Step 1: the directed boundary edges of the region and of the strip; the
  // strip must stand on the region's boundary.
  Region_boundary boundaries_of(const std::vector<face_descriptor>& region,
                                const std::vector<std::vector<Vertex_index>>& strip, Piece_triangulation& report)
  {
    const Mesh& mesh = surface_.mesh();
    std::set<Edge_key> region_edges, strip_edges;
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
    Region_boundary b{boundary_of(region_edges), boundary_of(strip_edges), {}};
    for(const auto& face : strip)
      b.strip_vertices.insert(face.begin(), face.end());
    // the strip must lie in the region: its wall edges are region boundary edges
    std::size_t wall_edges = 0;
    for(const Edge_key& e : b.strip)
      wall_edges += b.region.count(e);
    if(wall_edges == 0)
      throw Region_too_small{"the strip does not stand on the region's boundary"};
    return b;
  }

  // Step 1, continued: the constraint edges, a set of closed loops. The
  // strip's edges that are not on the wall, reversed; the region's boundary
  // edges off the strip, lifted to the top of a column that runs along a
  // B-rep edge on the strip's side.
  std::vector<Edge_key> constraints_of(Patch_id p, std::size_t sheet, const std::vector<face_descriptor>& region,
                                       const Region_boundary& boundary)
  {
    // the top of each column on the patch: the highest layer of the node among the strip's vertices
    std::map<std::size_t, int> column_top;
    for(Vertex_index v : boundary.strip_vertices)
      if(is_stack_vertex(v)) {
        int& top = column_top[node_of(v)];
        top = (std::max)(top, layer_of(v));
      }
    std::set<std::size_t> column_ends; // nodes whose column is a side of the strip (it runs along a B-rep edge)
    std::vector<Edge_key> constraints;
    for(const Edge_key& e : boundary.strip) {
      if(boundary.region.count(e))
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
    for(const Edge_key& e : boundary.region) {
      if(boundary.strip.count(e))
        continue;
      const Edge_key c{lifted(e.first), lifted(e.second)};
      if(c.first == c.second)
        throw Region_too_small{"a boundary edge of the region collapses onto a column"};
      constraints.push_back(c);
    }
    skip_vertices_covered_by_columns(p, sheet, region, column_ends, column_top, constraints);
    std::map<Vertex_index, int> balance;
    for(const Edge_key& c : constraints) {
      ++balance[c.first];
      --balance[c.second];
    }
    for(const auto& b : balance)
      if(b.second != 0)
        throw Region_too_small{"the boundary of the region minus the strip is not a set of closed loops"};
    return constraints;
  }

  // Step 2: the chart, the region's plane where it is nearly flat, else its
  // conformal parameterisation; counterclockwise in it is out of the domain
  // in 3D, and every layer side face on the region must stay so.
  Chart chart_of(const std::vector<face_descriptor>& region, const std::vector<std::vector<Vertex_index>>& strip) const
  {
    const Mesh& mesh = surface_.mesh();
    const auto strip_fits = [&](const Chart& chart) {
      for(const auto& face : strip)
        for(std::size_t i = 1; i + 1 < face.size(); ++i)
          if(CGAL::orientation(chart(position(face[0])), chart(position(face[i])), chart(position(face[i + 1]))) !=
             CGAL::LEFT_TURN)
            return false;
      return true;
    };
    // a plane chart shortens the lengths of a face turned by more than 60 degrees from it by half and more
    std::optional<Chart> chart = Chart::plane(mesh, region, 0.5);
    if(!chart || !strip_fits(*chart)) {
      chart = Chart::parameterised(mesh, region);
      if(!chart)
        throw Region_too_small{"the region has no chart in which all its triangles keep their orientation"};
      if(!strip_fits(*chart))
        throw Region_too_small{"a layer side face flips in the region's chart"};
    }
    return *chart;
  }

  // The chart point of a vertex of the boundary: a parameterised chart knows the region's own vertices.
  Point_2 chart_point(const Chart& chart, Vertex_index v) const
  {
    const Mesh& mesh = surface_.mesh();
    if(chart.kind() == Chart_kind::plane)
      return chart(position(v));
    if(v >= first_provisional)
      return chart(mesh, vertex_descriptor(v - first_provisional));
    if(is_stack_vertex(v) && layer_of(v) == 0)
      return chart(mesh, vertex_descriptor(typename Mesh::size_type(stack_.surface_vertex_of_node[node_of(v)])));
    return chart(position(v));
  }

  // Step 3: the inner points kept, the original vertices strictly inside
  // (region minus strip) and not too close to the chain.
  std::vector<Point_2> inner_points(const std::vector<face_descriptor>& region, const Chart& chart,
                                    const Boundary_chain& chain, const std::set<Vertex_index>& strip_vertices)
  {
    const Mesh& mesh = surface_.mesh();
    CDT boundary_only;
    insert_constraints(boundary_only, chain.constraints, chain.flat_of);
    std::vector<Point_2> inner;
    std::set<Vertex_index> seen;
    for(face_descriptor f : region)
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        const Vertex_index h = provisional(v);
        if(h < first_provisional || !seen.insert(h).second)
          continue; // a node, or a vertex of the boundary
        const Point_2 q = chart(mesh, v);
        typename CDT::Locate_type type;
        int li;
        const auto located = boundary_only.locate(q, type, li);
        if(type != CDT::FACE || located->info().nesting % 2 != 1)
          continue;
        if(distance_to_chain(q, chain.constraints, chain.flat_of, strip_vertices) < 0.5 * spacing_at(v))
          continue;
        inner.push_back(q);
      }
    return inner;
  }

  // Step 4: the constrained Delaunay triangulation of the chain and the
  // inner points, then three passes of smoothing of the inner points, each
  // move kept only if every triangle around stays counterclockwise (exact).
  void triangulate_and_smooth(CDT& cdt, const Boundary_chain& chain, std::vector<Point_2> inner) const
  {
    for(int pass = 0;; ++pass) {
      cdt.clear();
      insert_constraints(cdt, chain.constraints, chain.flat_of);
      for(const Point_2& q : inner) {
        const auto v = cdt.insert(q);
        v->info() = free_vertex;
      }
      if(cdt.number_of_vertices() != chain.flat_of.size() + inner.size() ||
         number_of_constrained_edges(cdt) != chain.constraints.size())
        throw Region_too_small{"an inner point falls on the boundary"};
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
  }

  // Step 5: the triangles inside, inner points lifted back onto the
  // reference surface (of the piece's sheet); each must still face out of
  // the domain after the lift.
  void lift_triangles(Patch_id p, std::size_t sheet, const Chart& chart, const CDT& cdt,
                      Piece_triangulation& report)
  {
    std::map<typename CDT::Vertex_handle, std::int64_t> new_vertex;
    const auto vertex_of = [&](typename CDT::Vertex_handle v) -> std::int64_t {
      if(v->info() != free_vertex) // a vertex of the boundary
        return std::int64_t(v->info());
      auto found = new_vertex.find(v);
      if(found != new_vertex.end())
        return found->second;
      const Point_3 on_chart = chart.point(v->point());
      report.new_points.push_back(chart.kind() == Chart_kind::plane ? lift(p, sheet, on_chart, chart.normal())
                                                                    : brep_.closest_point_on_sheet(sheet, on_chart));
      const std::int64_t id = -std::int64_t(report.new_points.size());
      new_vertex.emplace(v, id);
      return id;
    };
    const auto point_of = [&](std::int64_t c) -> const Point_3& {
      return c < 0 ? report.new_points[std::size_t(-1 - c)] : position(Vertex_index(c));
    };
    for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if(f->info().nesting % 2 != 1)
        continue;
      const std::array<std::int64_t, 3> t{{vertex_of(f->vertex(0)), vertex_of(f->vertex(1)), vertex_of(f->vertex(2))}};
      const Point_3 &a = point_of(t[0]), &b = point_of(t[1]), &c = point_of(t[2]);
      // still out of the domain after the lift: on the side of the patch's normal at its centroid (exact on
      // the constructed points)
      const Point_3 centroid = CGAL::centroid(a, b, c);
      if(CGAL::orientation(a, b, c, a + brep_.normal(std::size_t(p), centroid)) != CGAL::POSITIVE)
        throw Meshing_error("re-triangulating patch " + surface_.patch_names()[std::size_t(p)] +
                            ": a new triangle at " + describe_point(a) + " folds over when put back on the surface");
      report.min_angle_after = (std::min)(report.min_angle_after, smallest_angle_degrees<K>(a, b, c));
      report.triangles.push_back(t);
    }
  }

  // A column sliding along a B-rep edge passes the vertices of the patch's
  // border on that edge when the stack is thicker than the spacing there
  // (a flat plate's leading edge sliding upstream): such a vertex, between the
  // column's foot and top (exact angle and distance comparisons), is dropped
  // and the border runs from the column's top to the first vertex beyond. The
  // patch across the edge slides the same column and drops it too.
  // The mean length of the surface mesh's edges at `v`.
  double spacing_at(vertex_descriptor v) const
  {
    const Mesh& mesh = surface_.mesh();
    double spacing = 0;
    std::size_t count = 0;
    for(auto w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
      spacing += std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(v), mesh.point(w))));
      ++count;
    }
    return count == 0 ? 0 : spacing / double(count);
  }

  void skip_vertices_covered_by_columns(Patch_id p, std::size_t sheet, const std::vector<face_descriptor>& region,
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
          if(CGAL::angle(q, foot_point, top_point) != CGAL::ACUTE)
            continue;
          const auto v = surface_vertex.find(x);
          if(CGAL::compare_distance_to_point(foot_point, q, top_point) == CGAL::LARGER) {
            // beyond the top: skipped too when it is within half the local spacing of it, else the edge from
            // the top to it would make a sliver (the other side of the B-rep edge decides alike: the same
            // column, the same vertex and its spacing in the surface mesh)
            if(v == surface_vertex.end() || surface_.dimension(v->second) == 0 ||
               !(std::sqrt(CGAL::to_double(CGAL::squared_distance(q, top_point))) < 0.5 * spacing_at(v->second)))
              continue;
          }
          if(v == surface_vertex.end())
            throw Region_too_small{"a column passes a vertex outside the region"};
          if(surface_.dimension(v->second) == 0)
            throw Meshing_error("re-triangulating patch " + surface_.patch_names()[std::size_t(p)] +
                                ": the layers sliding from " + describe_point(foot_point) +
                                " pass the B-rep corner at " + describe_point(q) +
                                " (the stack is thicker than the edge is long there): use a thinner stack");
          for(face_descriptor f : CGAL::faces_around_target(mesh.halfedge(v->second), mesh))
            if(f != mesh.null_face() && surface_.patch(f) == p && !inflated_face_[std::size_t(f)] &&
               sheet_of_face_[std::size_t(f)] == long(sheet) && !in_region.count(f))
              throw Region_too_small{"a column passes a vertex of triangles outside the region"};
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
            throw Region_too_small{"a column passes a vertex the region's boundary does not continue from"};
        }
      }
    }
  }

  // The point of the reference surface of sheet `sheet` (of patch `p`) on the
  // line through `q` along the plane's normal `n` nearest to `q`: a lift along
  // the normal keeps the flat triangulation's orientation, where the closest
  // point could shift a point of a curved patch sideways; the closest point if
  // the line misses.
  Point_3 lift(Patch_id p, std::size_t sheet, const Point_3& q, const Vector_3& n)
  {
    using Line_3 = typename K::Line_3;
    if(!patch_tree_ || patch_tree_sheet_ != long(sheet)) {
      patch_tree_faces_.clear();
      for(auto f : brep_.surface(std::size_t(p)).faces)
        if(brep_.sheet_of_reference_face(f) == sheet)
          patch_tree_faces_.push_back(f);
      patch_tree_ = std::make_unique<Patch_tree>(patch_tree_faces_.begin(), patch_tree_faces_.end(),
                                                 brep_.reference_mesh());
      patch_tree_sheet_ = long(sheet);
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
    return found ? best : brep_.closest_point_on_sheet(sheet, q);
  }

  static std::size_t number_of_constrained_edges(const CDT& cdt)
  {
    std::size_t count = 0;
    for(auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e)
      count += cdt.is_constrained(*e);
    return count;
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
        throw Region_too_small{"two boundary points at one place in the chart"};
      v->info() = entry.first;
      handle[entry.first] = v;
    }
    try {
      for(const Edge_key& c : constraints)
        cdt.insert_constraint(handle[c.first], handle[c.second]);
    } catch(const typename CDT::Intersection_of_constraints_exception&) {
      throw Region_too_small{"the strip's outer chain crosses the region's boundary"};
    }
    // no constraint went through another boundary point
    for(const Edge_key& c : constraints)
      if(!cdt.is_edge(handle[c.first], handle[c.second]))
        throw Region_too_small{"a boundary edge passes through another boundary point"};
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
        throw Region_too_small{"the region minus the strip does not lie on the left of its boundary"};
    }
  }

  // nesting level of each face: 0 outside, +1 across each constraint
  static void mark_domain(CDT& cdt)
  {
    mark_nesting_levels(cdt, [](auto f) -> int& { return f->info().nesting; });
  }

  const Brep<K>& brep_;
  const Surface& surface_;
  const std::vector<bool>& viscous_;
  Layer_stack<K>& stack_;
  std::vector<Vertex_index> hybrid_of_surface_vertex_;
  std::vector<std::int64_t> stack_vertex_;               // inflated numbering -> stack.mesh, -1 if dropped
  std::vector<std::pair<long, int>> node_layer_;        // stack.mesh vertex -> (node, layer), or -1
  std::vector<long> sheet_of_face_;                     // per surface face of the patch at work: its sheet
  std::vector<bool> inflated_face_;                     // per surface face: under a column
  std::vector<typename Brep<K>::face_descriptor> patch_tree_faces_;
  std::unique_ptr<Patch_tree> patch_tree_; // the AABB tree of the sheet being lifted onto
  long patch_tree_sheet_ = -1;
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
