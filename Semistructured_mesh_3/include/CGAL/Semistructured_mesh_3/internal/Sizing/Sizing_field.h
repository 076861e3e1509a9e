// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The target edge length of the interior fill.
//
// Default: graded from the front, h(x) = min over front vertices v of
// (h_v + beta |x - v|), h_v the mean length of the front edges at v and beta =
// growth rate - 1. This is the smallest field that matches the front and grows
// by at most the growth rate per unit of its own length, so the jump from thin
// prism tops to a coarse far field is spread over several tetrahedra.
// A user field, if given, lowers it further: h(x) = min(user(x), graded(x)).
//
// The minimum is found in a kd-tree over the front vertices by branch and bound
// (a node cannot beat min h_v in it + beta * distance to its box).

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SIZING_SIZING_FIELD_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SIZING_SIZING_FIELD_H

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Vector_3d.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class Point_3>
class Sizing_field
{
public:
  using User_field = std::function<double(const Point_3&)>;

  /// `positions[i]` carries the local front size `sizes[i]`.
  void build(const std::vector<Vector_3d>& positions, const std::vector<double>& sizes, double growth_rate,
             User_field user_field)
  {
    slope_ = growth_rate - 1.0;
    user_ = std::move(user_field);
    samples_.clear();
    samples_.reserve(positions.size());
    for(std::size_t i = 0; i < positions.size(); ++i)
      samples_.push_back(Sample{positions[i], sizes[i]});
    nodes_.clear();
    if(!samples_.empty())
      build_node(0, samples_.size());
  }

  /// The target edge length at `p`.
  double operator()(const Point_3& p) const { return at(p, std::numeric_limits<double>::infinity()); }

  /// The graded field's slope, growth rate - 1.
  double slope() const { return slope_; }

  /// An estimate of the target length at `p` from `bound` = min over nearby vertices v of
  /// h(v) + slope |p - v|: the graded field is slope-Lipschitz, so it is within
  /// 2 slope |p - v| of the truth, and much cheaper than the search. The user field, if
  /// any, is evaluated at `p` itself.
  double estimate(const Point_3& p, double bound) const
  {
    if(!user_)
      return bound;
    return (std::min)(bound, checked_user_value(p));
  }

  /// The target edge length at `p`, knowing it is at most `bound` (for instance
  /// h(v) + slope |p - v| for a vertex v nearby): the search then prunes at once.
  double at(const Point_3& p, double bound) const
  {
    const Vector_3d x = Vector_3d::from_point(p);
    double best = bound;
    if(!nodes_.empty())
      search(0, x, best);
    if(user_)
      best = (std::min)(best, checked_user_value(p));
    return best;
  }

private:
  double checked_user_value(const Point_3& p) const
  {
    const double u = user_(p);
    if(!(u > 0) || !std::isfinite(u)) {
      const Vector_3d x = Vector_3d::from_point(p);
      std::ostringstream m;
      m << "fill_with_tetrahedra: option sizing_field returned " << u << " at (" << x.x << ", " << x.y << ", " << x.z
        << "); it must return a positive finite length";
      throw Input_error(m.str());
    }
    return u;
  }

  struct Sample
  {
    Vector_3d position;
    double size;
  };

  struct Node
  {
    double min[3], max[3];
    double smallest_size;
    std::size_t begin, end;
    std::size_t left = 0, right = 0; // children, 0 for a leaf (the root is never a child)
  };

  static constexpr std::size_t leaf_size = 8;

  std::size_t build_node(std::size_t begin, std::size_t end)
  {
    const std::size_t index = nodes_.size();
    nodes_.push_back(Node());
    Node node;
    node.begin = begin;
    node.end = end;
    node.smallest_size = std::numeric_limits<double>::infinity();
    for(int c = 0; c < 3; ++c) {
      node.min[c] = std::numeric_limits<double>::infinity();
      node.max[c] = -std::numeric_limits<double>::infinity();
    }
    for(std::size_t i = begin; i < end; ++i) {
      const double c[3] = {samples_[i].position.x, samples_[i].position.y, samples_[i].position.z};
      for(int k = 0; k < 3; ++k) {
        node.min[k] = (std::min)(node.min[k], c[k]);
        node.max[k] = (std::max)(node.max[k], c[k]);
      }
      node.smallest_size = (std::min)(node.smallest_size, samples_[i].size);
    }
    if(end - begin > leaf_size) {
      int axis = 0;
      for(int k = 1; k < 3; ++k)
        if(node.max[k] - node.min[k] > node.max[axis] - node.min[axis])
          axis = k;
      const std::size_t middle = begin + (end - begin) / 2;
      std::nth_element(samples_.begin() + std::ptrdiff_t(begin), samples_.begin() + std::ptrdiff_t(middle),
                       samples_.begin() + std::ptrdiff_t(end), [axis](const Sample& a, const Sample& b) {
                         const double ca = axis == 0 ? a.position.x : axis == 1 ? a.position.y : a.position.z;
                         const double cb = axis == 0 ? b.position.x : axis == 1 ? b.position.y : b.position.z;
                         return ca < cb;
                       });
      node.left = build_node(begin, middle);
      node.right = build_node(middle, end);
    }
    nodes_[index] = node;
    return index;
  }

  double lower_bound(const Node& n, const Vector_3d& x) const
  {
    const double c[3] = {x.x, x.y, x.z};
    double d2 = 0;
    for(int k = 0; k < 3; ++k) {
      const double d = c[k] < n.min[k] ? n.min[k] - c[k] : (c[k] > n.max[k] ? c[k] - n.max[k] : 0.0);
      d2 += d * d;
    }
    return n.smallest_size + slope_ * std::sqrt(d2);
  }

  void search(std::size_t index, const Vector_3d& x, double& best) const
  {
    const Node& n = nodes_[index];
    if(lower_bound(n, x) >= best)
      return;
    if(n.left == 0) {
      for(std::size_t i = n.begin; i < n.end; ++i)
        best = (std::min)(best, samples_[i].size + slope_ * (samples_[i].position - x).length());
      return;
    }
    const double l = lower_bound(nodes_[n.left], x), r = lower_bound(nodes_[n.right], x);
    if(l <= r) {
      search(n.left, x, best);
      search(n.right, x, best);
    } else {
      search(n.right, x, best);
      search(n.left, x, best);
    }
  }

  double slope_ = 0.25;
  User_field user_;
  std::vector<Sample> samples_;
  std::vector<Node> nodes_;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_SIZING_SIZING_FIELD_H
