// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_LAPLACIAN_RULE_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_LAPLACIAN_RULE_H

#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <cstdint>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// Classic Laplacian position: the mean of the vertices joined to p0 by an edge.
struct Laplacian_rule
{
  template <class vertex_descriptor, class Compact>
  bool operator()(vertex_descriptor v, const Compact& mesh, Vec3& candidate) const
  {
    return at_slot(mesh.slot_of(v), mesh, candidate);
  }

  // The same, for the free vertex of `slot` (see Has_slot_rule in the engine).
  template <class Compact>
  bool at_slot(std::size_t slot, const Compact& mesh, Vec3& candidate) const
  {
    Vec3 sum;
    std::size_t count = 0;
    const auto ring = mesh.ring(slot);
    for(std::size_t k = 0; k < ring.size(); ++k)
      if(mesh.joined_by_edge(slot, k))
      {
        sum += mesh.point(ring[k]);
        ++count;
      }
    if(count == 0) return false;
    candidate = sum * (1.0 / double(count));
    return true;
  }
};

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_LAPLACIAN_RULE_H
