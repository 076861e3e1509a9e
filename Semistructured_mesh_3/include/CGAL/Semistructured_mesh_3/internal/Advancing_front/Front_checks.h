// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Checks that a front bounds a region the fill can work on, and says what is
// wrong if not: indices in range, no degenerate face, closed, manifold (edges
// and vertices), consistently oriented, no two vertices at one place, no
// self-intersection, and every shell oriented with its faces pointing out of
// the region (the outer shell outward, a body inside it inward, and so on by
// nesting depth). Every decision is exact: orientation predicates, exact ray
// parity for nesting, a filtered exact sign for shell volumes.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FRONT_CHECKS_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FRONT_CHECKS_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Front.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Tetrahedron_quality.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Simplex_contact.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Soup_topology.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// A checked front in local numbering.
template <class Point_3>
struct Checked_front
{
  std::vector<std::uint32_t> mesh_vertex;            // local vertex -> index in the mesh
  std::vector<Point_3> points;                       // local vertex -> point
  std::vector<std::array<Local_vertex, 3>> faces;    // same order as the input
  std::vector<std::size_t> shell_of_face;
  std::size_t number_of_shells = 0;
  double volume = 0;
};

template <class GT>
class Front_checks
{
public:
  using Point_3 = typename GT::Point_3;
  using Input_face = std::array<std::uint32_t, 3>;

  static Checked_front<Point_3> check(const std::vector<Point_3>& mesh_points, const std::vector<Input_face>& front)
  {
    Checked_front<Point_3> out;
    if(front.empty())
      throw Input_error("fill_with_tetrahedra: the front is empty");
    number_locally(mesh_points, front, out);
    check_faces_not_degenerate(front, out);
    check_edges_and_vertices(front, out);
    check_distinct_points(out);
    check_no_self_intersection(front, out);
    find_shells(out);
    check_shell_orientations(front, out);
    return out;
  }

private:
  static std::string face_name(const std::vector<Input_face>& front, std::size_t i)
  {
    std::ostringstream s;
    s << "front face #" << i << " (" << front[i][0] << ", " << front[i][1] << ", " << front[i][2] << ")";
    return s.str();
  }

  static void number_locally(const std::vector<Point_3>& mesh_points, const std::vector<Input_face>& front,
                             Checked_front<Point_3>& out)
  {
    std::vector<std::uint32_t> local(mesh_points.size(), std::uint32_t(-1));
    out.faces.reserve(front.size());
    for(std::size_t i = 0; i < front.size(); ++i) {
      const Input_face& f = front[i];
      std::array<Local_vertex, 3> l{};
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t v = f[std::size_t(k)];
        if(v >= mesh_points.size())
          throw Input_error("fill_with_tetrahedra: " + face_name(front, i) + " uses vertex " + std::to_string(v) +
                            ", but the mesh has " + std::to_string(mesh_points.size()) + " points");
        if(local[v] == std::uint32_t(-1)) {
          const Point_3& p = mesh_points[v];
          if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
             !std::isfinite(CGAL::to_double(p.z())))
            throw Input_error("fill_with_tetrahedra: vertex " + std::to_string(v) + " of " + face_name(front, i) +
                              " has a coordinate that is not finite");
          local[v] = std::uint32_t(out.mesh_vertex.size());
          out.mesh_vertex.push_back(v);
          out.points.push_back(p);
        }
        l[std::size_t(k)] = local[v];
      }
      if(l[0] == l[1] || l[1] == l[2] || l[2] == l[0])
        throw Input_error("fill_with_tetrahedra: " + face_name(front, i) + " repeats a vertex");
      out.faces.push_back(l);
    }
  }

  static void check_faces_not_degenerate(const std::vector<Input_face>& front, const Checked_front<Point_3>& out)
  {
    for(std::size_t i = 0; i < out.faces.size(); ++i) {
      const auto& f = out.faces[i];
      if(CGAL::collinear(out.points[f[0]], out.points[f[1]], out.points[f[2]]))
        throw Input_error("fill_with_tetrahedra: " + face_name(front, i) + " is degenerate (its vertices are collinear)");
    }
  }

  // Each edge must carry exactly two faces that run through it in opposite
  // directions, and the faces around each vertex must form one fan (no two
  // cones touching at a point).
  static void check_edges_and_vertices(const std::vector<Input_face>& front, const Checked_front<Point_3>& out)
  {
    const Soup_edge_uses<Local_vertex> edges(out.faces);
    edges.for_each_edge([&](const auto* use, const auto* end) {
      const std::string edge =
        "edge (" + std::to_string(out.mesh_vertex[use->low]) + ", " + std::to_string(out.mesh_vertex[use->high]) + ")";
      if(end - use == 1)
        throw Input_error("fill_with_tetrahedra: the front is not closed: " + edge + " of " +
                          face_name(front, use->face) + " has no neighbouring face");
      if(end - use > 2)
        throw Input_error("fill_with_tetrahedra: the front is not manifold: " + edge + " is shared by " +
                          std::to_string(end - use) + " faces, among them " + face_name(front, use->face));
      if(use[0].forward == use[1].forward)
        throw Input_error("fill_with_tetrahedra: the front is not consistently oriented: " +
                          face_name(front, use[0].face) + " and " + face_name(front, use[1].face) + " run through " +
                          edge + " in the same direction");
    });
    const std::vector<Pinched_vertex> pinched = pinched_vertices(out.faces, edges);
    if(!pinched.empty())
      throw Input_error("fill_with_tetrahedra: the front is not manifold at vertex " +
                        std::to_string(out.mesh_vertex[pinched.front().vertex]) + " (of " +
                        face_name(front, pinched.front().triangle) +
                        "): its faces form several fans that touch only there");
  }

  static void check_distinct_points(const Checked_front<Point_3>& out)
  {
    std::vector<Local_vertex> order(out.points.size());
    std::iota(order.begin(), order.end(), Local_vertex(0));
    std::sort(order.begin(), order.end(), [&](Local_vertex a, Local_vertex b) {
      return CGAL::compare_xyz(out.points[a], out.points[b]) == CGAL::SMALLER;
    });
    for(std::size_t i = 1; i < order.size(); ++i)
      if(out.points[order[i]] == out.points[order[i - 1]])
        throw Input_error("fill_with_tetrahedra: front vertices " + std::to_string(out.mesh_vertex[order[i - 1]]) +
                          " and " + std::to_string(out.mesh_vertex[order[i]]) + " are at the same point");
  }

  static void check_no_self_intersection(const std::vector<Input_face>& front, const Checked_front<Point_3>& out)
  {
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
    using Contact = Simplex_contact<GT>;
    std::vector<Box> boxes;
    boxes.reserve(out.faces.size());
    for(std::size_t i = 0; i < out.faces.size(); ++i) {
      const auto& f = out.faces[i];
      const Box_3 b = Box_3::around({&out.points[f[0]], &out.points[f[1]], &out.points[f[2]]});
      boxes.push_back(Box(Bbox_3(b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2]), i));
    }
    std::size_t first = 0, second = 0;
    bool found = false;
    auto simplex = [&](std::size_t i) {
      typename Contact::Simplex s;
      for(Local_vertex v : out.faces[i])
        s.push_back(v, &out.points[v]);
      return s;
    };
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
      if(found)
        return;
      if(!Contact::meet_properly(simplex(a.info()), simplex(b.info()))) {
        found = true;
        first = (std::min)(a.info(), b.info());
        second = (std::max)(a.info(), b.info());
      }
    });
    if(found)
      throw Input_error("fill_with_tetrahedra: the front intersects itself: " + face_name(front, first) + " and " +
                        face_name(front, second) + " meet in more than their shared vertices");
  }

  static void find_shells(Checked_front<Point_3>& out)
  {
    std::vector<std::size_t> parent(out.points.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t i) {
      while(parent[i] != i)
        i = parent[i] = parent[parent[i]];
      return i;
    };
    for(const auto& f : out.faces) {
      parent[find(f[1])] = find(f[0]);
      parent[find(f[2])] = find(f[0]);
    }
    std::vector<std::size_t> shell_of_root(out.points.size(), std::size_t(-1));
    out.shell_of_face.resize(out.faces.size());
    for(std::size_t i = 0; i < out.faces.size(); ++i) {
      const std::size_t root = find(out.faces[i][0]);
      if(shell_of_root[root] == std::size_t(-1))
        shell_of_root[root] = out.number_of_shells++;
      out.shell_of_face[i] = shell_of_root[root];
    }
  }

  // Sign of the volume enclosed by a shell: interval arithmetic, exact rationals if unsure.
  static CGAL::Sign volume_sign(const Checked_front<Point_3>& out, const std::vector<std::size_t>& faces,
                                double& volume)
  {
    const Point_3& o = out.points[out.faces[faces.front()][0]];
    volume = 0;
    {
      using I = CGAL::Interval_nt<true>;
      I sum = 0;
      for(std::size_t i : faces) {
        const auto& f = out.faces[i];
        I d[3][3];
        for(int k = 0; k < 3; ++k) {
          const Point_3& p = out.points[f[std::size_t(k)]];
          d[k][0] = I(CGAL::to_double(p.x())) - I(CGAL::to_double(o.x()));
          d[k][1] = I(CGAL::to_double(p.y())) - I(CGAL::to_double(o.y()));
          d[k][2] = I(CGAL::to_double(p.z())) - I(CGAL::to_double(o.z()));
        }
        sum += d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
               d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
      }
      volume = 0.5 * (sum.inf() + sum.sup()) / 6.0;
      if(sum.inf() > 0)
        return CGAL::POSITIVE;
      if(sum.sup() < 0)
        return CGAL::NEGATIVE;
    }
    using Q = CGAL::Exact_rational;
    Q sum = 0;
    for(std::size_t i : faces) {
      const auto& f = out.faces[i];
      Q d[3][3];
      for(int k = 0; k < 3; ++k) {
        const Point_3& p = out.points[f[std::size_t(k)]];
        d[k][0] = Q(CGAL::to_double(p.x())) - Q(CGAL::to_double(o.x()));
        d[k][1] = Q(CGAL::to_double(p.y())) - Q(CGAL::to_double(o.y()));
        d[k][2] = Q(CGAL::to_double(p.z())) - Q(CGAL::to_double(o.z()));
      }
      sum += d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
             d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
    }
    return CGAL::sign(sum);
  }

  // Whether point q lies inside the closed shell `faces` (exact ray parity; q not on the shell).
  static bool inside_shell(const Point_3& q, const Checked_front<Point_3>& out, const std::vector<std::size_t>& faces,
                           double reach)
  {
    for(int attempt = 0; attempt < 64; ++attempt) {
      // Directions spread by the golden angle, none along an axis.
      const double z = 1.0 - (2.0 * attempt + 1.0) / 128.0, r = std::sqrt(1.0 - z * z);
      const double phi = 2.399963229728653 * (attempt + 0.5);
      const Point_3 far(CGAL::to_double(q.x()) + reach * r * std::cos(phi),
                        CGAL::to_double(q.y()) + reach * r * std::sin(phi), CGAL::to_double(q.z()) + reach * z);
      const Box_3 ray = Box_3::around({&q, &far});
      bool degenerate = false;
      std::size_t crossings = 0;
      for(std::size_t i : faces) {
        const auto& f = out.faces[i];
        const Point_3 &a = out.points[f[0]], &b = out.points[f[1]], &c = out.points[f[2]];
        if(!Box_3::around({&a, &b, &c}).overlaps(ray))
          continue;
        const CGAL::Orientation oq = CGAL::orientation(a, b, c, q), of = CGAL::orientation(a, b, c, far);
        if(oq == CGAL::COPLANAR && of == CGAL::COPLANAR) {
          degenerate = true; // the ray runs in the plane of a face
          break;
        }
        if(oq == CGAL::COPLANAR || of == CGAL::COPLANAR || oq == of)
          continue; // touches the plane only at an end, which is off the face (or does not reach it)
        const CGAL::Orientation s1 = CGAL::orientation(q, far, a, b), s2 = CGAL::orientation(q, far, b, c),
                                s3 = CGAL::orientation(q, far, c, a);
        if(s1 == CGAL::COPLANAR || s2 == CGAL::COPLANAR || s3 == CGAL::COPLANAR) {
          if((s1 == s2 || s1 == CGAL::COPLANAR || s2 == CGAL::COPLANAR) &&
             (s2 == s3 || s2 == CGAL::COPLANAR || s3 == CGAL::COPLANAR) &&
             (s1 == s3 || s1 == CGAL::COPLANAR || s3 == CGAL::COPLANAR)) {
            degenerate = true; // through an edge or a vertex
            break;
          }
          continue;
        }
        if(s1 == s2 && s2 == s3)
          ++crossings;
      }
      if(!degenerate)
        return crossings % 2 == 1;
    }
    throw Meshing_error("fill_with_tetrahedra: could not decide which front shells are nested");
  }

  static void check_shell_orientations(const std::vector<Input_face>& front, Checked_front<Point_3>& out)
  {
    std::vector<std::vector<std::size_t>> shells(out.number_of_shells);
    for(std::size_t i = 0; i < out.faces.size(); ++i)
      shells[out.shell_of_face[i]].push_back(i);
    std::vector<Box_3> box(shells.size());
    Box_3 all;
    for(std::size_t s = 0; s < shells.size(); ++s) {
      bool first = true;
      for(std::size_t i : shells[s])
        for(Local_vertex v : out.faces[i]) {
          const Box_3 b = Box_3::around({&out.points[v]});
          if(first)
            box[s] = b;
          else
            box[s].extend(b);
          first = false;
        }
      if(s == 0)
        all = box[s];
      else
        all.extend(box[s]);
    }
    const double reach = 4.0 * (all.largest_side() + 1.0);
    out.volume = 0;
    for(std::size_t s = 0; s < shells.size(); ++s) {
      double volume = 0;
      const CGAL::Sign sign = volume_sign(out, shells[s], volume);
      const std::string which =
        shells.size() == 1 ? std::string("the front") : "the front shell of " + face_name(front, shells[s].front());
      if(sign == CGAL::ZERO)
        throw Input_error("fill_with_tetrahedra: " + which + " encloses no volume");
      const Point_3& q = out.points[out.faces[shells[s].front()][0]];
      std::size_t depth = 0;
      for(std::size_t t = 0; t < shells.size(); ++t)
        if(t != s && box[t].overlaps(Box_3::around({&q})) && inside_shell(q, out, shells[t], reach))
          ++depth;
      const CGAL::Sign expected = depth % 2 == 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
      if(sign != expected)
        throw Input_error("fill_with_tetrahedra: " + which + " is oriented the wrong way: faces must point out of " +
                          "the region to fill (an outer boundary outward, a body inside it inward)");
      out.volume += volume;
    }
  }
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_FRONT_CHECKS_H
