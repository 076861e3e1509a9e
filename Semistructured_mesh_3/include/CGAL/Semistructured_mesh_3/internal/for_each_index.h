// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A loop over indices that runs on all cores where TBB is linked and the
// caller asks for it. The body must only write what belongs to its index,
// so the result does not depend on the number of threads.

#ifndef CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_FOR_EACH_INDEX_H
#define CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_FOR_EACH_INDEX_H

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#endif

#include <CGAL/tags.h>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Runs `f(i)` for i in [begin, end), on all cores if TBB is there and `parallel`, in chunks of about
/// `grain` indices (and on one thread when there are fewer than four chunks).
template <class F>
void for_each_index(std::size_t begin, std::size_t end, const F& f, bool parallel, std::size_t grain = 64)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel && end - begin > 4 * grain) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, grain), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i)
        f(i);
    });
    return;
  }
#endif
  (void)parallel;
  for(std::size_t i = begin; i < end; ++i)
    f(i);
}

/// Sorts [first, last) by `<`, on all cores if TBB is there and `parallel`. The order must be total
/// (no two elements equivalent), so the result is that of std::sort whatever the number of threads.
/// The number of chunks a loop over `n` items is cut into where each chunk's findings are kept apart and
/// then taken in chunk order: fixed, whatever the number of threads, so the result is that of one pass.
inline std::size_t number_of_chunks(std::size_t n) { return n < (std::size_t(1) << 16) ? 1 : 64; }
/// Where chunk `c` of `chunks` over `n` items begins.
inline std::size_t chunk_begin(std::size_t n, std::size_t chunks, std::size_t c) { return n * c / chunks; }

/// The indices `i` of [0, n) with `keep(i)`, in order: `resize(m)` once the `m` kept ones are counted, then
/// `write(i, k)` for the `k`-th of them. On all cores where TBB is, in fixed chunks: the same result always.
template <class Keep, class Resize, class Write>
void compact_in_order(std::size_t n, const Keep& keep, const Resize& resize, const Write& write)
{
  const std::size_t chunks = number_of_chunks(n);
  std::vector<std::size_t> offset(chunks + 1, 0);
  for_each_index(0, chunks, [&](std::size_t c) {
    std::size_t m = 0;
    for(std::size_t i = chunk_begin(n, chunks, c); i < chunk_begin(n, chunks, c + 1); ++i)
      m += keep(i) ? 1 : 0;
    offset[c + 1] = m;
  }, true, 1);
  for(std::size_t c = 0; c < chunks; ++c)
    offset[c + 1] += offset[c];
  resize(offset[chunks]);
  for_each_index(0, chunks, [&](std::size_t c) {
    std::size_t k = offset[c];
    for(std::size_t i = chunk_begin(n, chunks, c); i < chunk_begin(n, chunks, c + 1); ++i)
      if(keep(i))
        write(i, k++);
  }, true, 1);
}

/// The concurrency tag for CGAL's algorithms on the objects of kernel `K`: parallel where TBB is and the
/// kernel computes in doubles (the objects of a lazy exact kernel are not shared between threads here).
template <class K>
using Parallel_if_safe_tag =
  std::conditional_t<std::is_same_v<typename K::FT, double>, CGAL::Parallel_if_available_tag, CGAL::Sequential_tag>;

template <class RandomAccessIterator>
void sort_in_parallel(RandomAccessIterator first, RandomAccessIterator last, bool parallel)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel) {
    tbb::parallel_sort(first, last);
    return;
  }
#endif
  (void)parallel;
  std::sort(first, last);
}

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_FOR_EACH_INDEX_H
