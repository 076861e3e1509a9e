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
#endif

#include <cstddef>

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace internal {

/// Runs `f(i)` for i in [begin, end), on all cores if TBB is there and `parallel`.
template <class F>
void for_each_index(std::size_t begin, std::size_t end, const F& f, bool parallel)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel && end - begin > 256) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 64), [&](const tbb::blocked_range<std::size_t>& r) {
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

} // namespace internal
} // namespace Semistructured_mesh_3
} // namespace CGAL

#endif // CGAL_SEMISTRUCTURED_MESH_3_INTERNAL_FOR_EACH_INDEX_H
