// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_LARGE_ARRAY_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_LARGE_ARRAY_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__) && !defined(CGAL_SURFACE_MESH_IMPROVEMENT_NO_HUGE_PAGES)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// The arrays a call builds (the working copy's rows, the reference normals,
// the qualities, the schedule) are first written right after they are
// allocated, and a large one is often fresh memory from the kernel: every
// 4 KiB page of it costs a page fault at its first write. On the 2-core VM of
// the benchmark such a fault took about 7.6 us, so that touching the 100 MiB
// of a call at 828,673 vertices afresh took about 0.2 s, more than a pass
// (issue 6).
//
// On Linux, this asks for transparent huge pages (madvise(MADV_HUGEPAGE)) over
// the 2 MiB-aligned part of every block of at least 2 MiB: one fault then
// maps 2 MiB. It is only advice: with THP set to "never" nothing changes,
// and with "madvise" (the setting of that VM) or "always" the kernel may
// still fall back to small pages. The memory is the same std::allocator
// memory as before, so what a call allocates and frees, and when, does not
// change.
// Define CGAL_SURFACE_MESH_IMPROVEMENT_NO_HUGE_PAGES to leave the advice out.
inline void advise_huge_pages(void* p, std::size_t bytes) noexcept
{
#if defined(__linux__) && defined(MADV_HUGEPAGE) && !defined(CGAL_SURFACE_MESH_IMPROVEMENT_NO_HUGE_PAGES)
  constexpr std::uintptr_t huge_page = std::uintptr_t(1) << 21;
  if(bytes < huge_page) return;
  const std::uintptr_t first = (reinterpret_cast<std::uintptr_t>(p) + huge_page - 1) & ~(huge_page - 1);
  const std::uintptr_t last = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(huge_page - 1);
  if(first < last) (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// std::allocator, with the advice above for large blocks.
template <class T>
struct Huge_page_allocator
{
  using value_type = T;

  Huge_page_allocator() noexcept = default;
  template <class U>
  Huge_page_allocator(const Huge_page_allocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
    T* p = std::allocator<T>().allocate(n);
    advise_huge_pages(p, n * sizeof(T));
    return p;
  }
  void deallocate(T* p, std::size_t n) noexcept { std::allocator<T>().deallocate(p, n); }
  // Growing a Large_array (its constructor with a size, resize()) leaves
  // elements of a trivial type unwritten, as `new T[n]` does; give a value to
  // have them written. The loop that fills such an array then touches its
  // pages first, on the threads that run it (see Free_vertex_records::joined()).
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new(static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new(static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  friend bool operator==(const Huge_page_allocator&, const Huge_page_allocator&) noexcept { return true; }
  friend bool operator!=(const Huge_page_allocator&, const Huge_page_allocator&) noexcept { return false; }
};

// The vector of the per-vertex, per-face and per-entry arrays of a call.
template <class T>
using Large_array = std::vector<T, Huge_page_allocator<T>>;

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_LARGE_ARRAY_H
