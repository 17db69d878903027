// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_INDEX_LOOP_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_INDEX_LOOP_H

#include <algorithm>
#include <cstddef>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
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

// A range cut into blocks, for loops over its elements on the TBB threads:
// one forward scan keeps an iterator every `block` elements, and for_each()
// walks each block from its own. Any forward range serves, at the cost of
// one iterator per block instead of a list of all the elements (issue 6: the
// faces of a mesh, 4 to 8 bytes each at the peak of a call), and without
// assuming that `begin() + k` is cheap (a CGAL::Surface_mesh with removed
// elements walks to it one by one).
template <class Iterator>
class Blocked_walk
{
public:
  template <class Range>
  explicit Blocked_walk(const Range& range, std::size_t block = 4096) : block_((std::max)(block, std::size_t(1)))
  {
    for(Iterator it = range.begin(), end = range.end(); it != end; ++it, ++count_)
      if(count_ % block_ == 0) starts_.push_back(it);
  }
  std::size_t size() const { return count_; }
  // Calls body(x) for every element x, block by block, on all TBB threads when `parallel`.
  template <class Body>
  void for_each(bool parallel, const Body& body) const
  {
    for_each_index(starts_.size(), parallel, 1, [&](std::size_t b) {
      Iterator it = starts_[b];
      const std::size_t last = (std::min)(count_, (b + 1) * block_);
      for(std::size_t k = b * block_; k < last; ++k, ++it) body(*it);
    });
  }

private:
  std::size_t block_;
  std::size_t count_ = 0;
  std::vector<Iterator> starts_;
};

// Runs `a` and `b`, side by side on the TBB threads when `parallel` (each may
// run parallel loops of its own), else one after the other. They must not
// write what the other reads.
template <class A, class B>
void run_both(bool parallel, const A& a, const B& b)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel)
  {
    tbb::parallel_invoke(a, b);
    return;
  }
#endif
  (void)parallel;
  a();
  b();
}

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_INDEX_LOOP_H
