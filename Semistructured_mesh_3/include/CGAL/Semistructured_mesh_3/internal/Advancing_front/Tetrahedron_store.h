// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tetrahedra made so far, each positively oriented, with the list of
// tetrahedra at every vertex. Retreat (delete around stuck faces) and the
// optimisation (flips, smoothing) need "the tetrahedra around this vertex /
// edge / face"; vertex lists answer all three and stay cheap to update.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_TETRAHEDRON_STORE_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_TETRAHEDRON_STORE_H

#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Front.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

using Tetrahedron_id = std::uint32_t;

class Tetrahedron_store
{
public:
  struct Tetrahedron
  {
    std::array<Local_vertex, 4> v{};
    bool alive = false;
  };

  /// Local faces oriented outward (as `Cell_faces<4>`).
  static constexpr int face[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

  void reserve_vertices(std::size_t n)
  {
    if(at_vertex_.size() < n)
      at_vertex_.resize(n);
  }

  Tetrahedron_id add(const std::array<Local_vertex, 4>& v)
  {
    const Tetrahedron_id t = Tetrahedron_id(tetrahedra_.size());
    tetrahedra_.push_back(Tetrahedron{v, true});
    for(Local_vertex u : v) {
      if(at_vertex_.size() <= u)
        at_vertex_.resize(std::size_t(u) + 1);
      at_vertex_[u].push_back(t);
    }
    ++alive_;
    return t;
  }

  void remove(Tetrahedron_id t)
  {
    Tetrahedron& tet = tetrahedra_[t];
    for(Local_vertex u : tet.v) {
      auto& list = at_vertex_[u];
      const auto it = std::find(list.begin(), list.end(), t);
      *it = list.back();
      list.pop_back();
    }
    tet.alive = false;
    --alive_;
  }

  const Tetrahedron& operator[](Tetrahedron_id t) const { return tetrahedra_[t]; }
  std::size_t number_of_slots() const { return tetrahedra_.size(); }
  std::size_t size() const { return alive_; }

  /// The live tetrahedra with vertex `u`.
  const std::vector<Tetrahedron_id>& around(Local_vertex u) const
  {
    static const std::vector<Tetrahedron_id> none;
    return u < at_vertex_.size() ? at_vertex_[u] : none;
  }

  bool has_vertex(Tetrahedron_id t, Local_vertex u) const
  {
    const auto& v = tetrahedra_[t].v;
    return v[0] == u || v[1] == u || v[2] == u || v[3] == u;
  }

  /// Drops the dead slots; `remap[old] = new id` (or -1).
  void compact()
  {
    std::vector<Tetrahedron> kept;
    kept.reserve(alive_);
    for(const Tetrahedron& t : tetrahedra_)
      if(t.alive)
        kept.push_back(t);
    tetrahedra_.swap(kept);
    for(auto& list : at_vertex_)
      list.clear();
    for(Tetrahedron_id t = 0; t < Tetrahedron_id(tetrahedra_.size()); ++t)
      for(Local_vertex u : tetrahedra_[t].v)
        at_vertex_[u].push_back(t);
  }

private:
  std::vector<Tetrahedron> tetrahedra_;
  std::vector<std::vector<Tetrahedron_id>> at_vertex_;
  std::size_t alive_ = 0;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_TETRAHEDRON_STORE_H
