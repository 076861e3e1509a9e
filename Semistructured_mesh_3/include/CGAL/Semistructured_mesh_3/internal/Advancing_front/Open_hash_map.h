// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Open_hash_map: a small open-addressing hash map (linear probing, deletion by
// backward shift, so no tombstones) for the front's face and edge tables. The
// front inserts and erases a few entries per tetrahedron, millions of times;
// std::unordered_map spends most of that time allocating nodes.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_OPEN_HASH_MAP_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_OPEN_HASH_MAP_H

#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// `Key` is trivially copyable with `==`; `Hash` maps it to 64 well-mixed bits.
/// `Value` is stored by value; `empty_value` marks a free slot and is never stored.
template <class Key, class Value, class Hash, Value empty_value>
class Open_hash_map
{
public:
  Open_hash_map() { rehash(16); }

  void clear()
  {
    for(Slot& s : slots_)
      s.value = empty_value;
    size_ = 0;
  }

  std::size_t size() const { return size_; }

  /// The value stored for `k`, or `empty_value`.
  Value find(const Key& k) const
  {
    for(std::size_t i = home(k);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if(s.value == empty_value)
        return empty_value;
      if(s.key == k)
        return s.value;
    }
  }

  /// Stores `v` for `k`, replacing any value there.
  void insert_or_assign(const Key& k, Value v)
  {
    if(2 * (size_ + 1) > slots_.size())
      rehash(2 * slots_.size());
    for(std::size_t i = home(k);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if(s.value == empty_value) {
        s.key = k;
        s.value = v;
        ++size_;
        return;
      }
      if(s.key == k) {
        s.value = v;
        return;
      }
    }
  }

  /// Removes `k` if present.
  void erase(const Key& k)
  {
    std::size_t i = home(k);
    for(;; i = (i + 1) & mask_) {
      if(slots_[i].value == empty_value)
        return;
      if(slots_[i].key == k)
        break;
    }
    // Backward shift: move later entries of the probe run into the hole when their
    // home position does not lie (cyclically) between the hole and them.
    std::size_t hole = i;
    for(std::size_t j = (i + 1) & mask_; slots_[j].value != empty_value; j = (j + 1) & mask_) {
      const std::size_t h = home(slots_[j].key);
      const bool stays = hole <= j ? (hole < h && h <= j) : (hole < h || h <= j);
      if(!stays) {
        slots_[hole] = slots_[j];
        hole = j;
      }
    }
    slots_[hole].value = empty_value;
    --size_;
  }

private:
  struct Slot
  {
    Key key{};
    Value value = empty_value;
  };

  std::size_t home(const Key& k) const { return std::size_t(Hash()(k)) & mask_; }

  void rehash(std::size_t capacity)
  {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(capacity, Slot());
    mask_ = capacity - 1;
    size_ = 0;
    for(const Slot& s : old)
      if(s.value != empty_value)
        insert_or_assign(s.key, s.value);
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_ADVANCING_FRONT_OPEN_HASH_MAP_H
