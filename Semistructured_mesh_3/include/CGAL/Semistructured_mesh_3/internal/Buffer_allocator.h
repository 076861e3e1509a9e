// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Buffer_allocator: the allocator of the large scratch arrays of the checks
// (millions of face records, cell boxes). Two things differ from std::allocator:
// - `resize()` leaves the new elements uninitialised (every slot is written
//   before it is read), so there is no serial pass zeroing hundreds of megabytes;
// - a buffer of `huge_page_threshold` bytes or more is aligned to 2 MiB and, on
//   Linux, advised for transparent huge pages (madvise), so that touching it
//   for the first time takes one page fault per 2 MiB instead of one per 4 KiB.
//   On a virtual machine a page fault costs microseconds: on a 1.9M-cell mesh
//   the 4 KiB faults of the face records alone took about a third of the face
//   conformity check. Where huge pages are not available the advice is ignored
//   and the buffer is an ordinary one.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BUFFER_ALLOCATOR_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BUFFER_ALLOCATOR_H

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

template <class T>
struct Buffer_allocator
{
  using value_type = T;

  static constexpr std::size_t huge_page = std::size_t(1) << 21;
  static constexpr std::size_t huge_page_threshold = 4 * huge_page;

  Buffer_allocator() = default;
  template <class U>
  Buffer_allocator(const Buffer_allocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
    if(n > std::size_t(-1) / sizeof(T))
      throw std::bad_alloc();
    const std::size_t bytes = n * sizeof(T);
    if(bytes < huge_page_threshold)
      return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
    void* p = std::aligned_alloc(huge_page, rounded);
    if(p == nullptr)
      throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    (void)::madvise(p, rounded, MADV_HUGEPAGE); // advice only: refused, the pages are ordinary ones
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept
  {
    if(n * sizeof(T) < huge_page_threshold)
      ::operator delete(p);
    else
      std::free(p);
  }

  template <class U>
  void construct(U* p) noexcept
  {
    ::new(static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new(static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <class U>
  bool operator==(const Buffer_allocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool operator!=(const Buffer_allocator<U>&) const noexcept
  {
    return false;
  }
};

/// A vector for large scratch arrays: uninitialised on resize(), on huge pages where it is large.
template <class T>
using Buffer = std::vector<T, Buffer_allocator<T>>;

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_BUFFER_ALLOCATOR_H
