// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_INDEX_LOOP_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_INDEX_LOOP_H

#include <algorithm>
#include <cstddef>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// Calls body(i) for every i in [0, n): on all TBB threads when `parallel`
// (and TBB is linked), in ranges of at least `grain` indices, else in order.
// For loops whose iterations write disjoint data, so that the result does not
// depend on the thread count.
template <class Body>
void for_each_index(std::size_t n, bool parallel, std::size_t grain, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, (std::max)(grain, std::size_t(1))),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for(std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                      });
    return;
  }
#endif
  (void)parallel;
  (void)grain;
  for(std::size_t i = 0; i < n; ++i) body(i);
}

// The same, in ranges of at least 4096 indices: for cheap iterations.
template <class Body>
void for_each_index(std::size_t n, bool parallel, const Body& body)
{
  for_each_index(n, parallel, 4096, body);
}

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_INDEX_LOOP_H
