// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_LAPLACIAN_SMOOTHING_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_LAPLACIAN_SMOOTHING_H

#include <CGAL/Surface_mesh_improvement/Improvement_report.h>
#include <CGAL/Surface_mesh_improvement/internal/laplacian_rule.h>
#include <CGAL/Surface_mesh_improvement/internal/run_smoother.h>

namespace CGAL {
namespace Surface_mesh_improvement {

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * moves each vertex to the mean of its edge neighbours (on a quad mesh, the four
 * nodes joined to it by an edge, not the diagonal ones): classic Laplacian
 * smoothing (see D. A. Field, "Laplacian smoothing and Delaunay
 * triangulations", 1988), the first baseline of the paper.
 *
 * Without a check, as in the literature: faces can be inverted and curved
 * surfaces shrink. With `use_safety_constraints(true)` it becomes the smart
 * Laplacian of Canann et al., moves kept only when the local signed quality rises.
 *
 * Takes the named parameters of `trapezium_drawing()` but the TD-only
 * `projection`, `centroid_blend` and `widest_partners` (not read here), with
 * `use_safety_constraints` defaulting to `false`: without the check,
 * `acceptance_rule`, `step_extensions`, `centroid_fallback` and
 * `minimum_quality_gain` have no effect, while the bounds still apply.
 * Visiting order (\ref SMI_Order), concurrency, report, exceptions and
 * preconditions are those of `trapezium_drawing()` (the face-degree one with
 * the check on only).
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename VertexRange, typename PolygonMesh,
          typename CGAL_NP_TEMPLATE_PARAMETERS CGAL_SMI_NOT_A_PACK(PolygonMesh)>
Improvement_report laplacian_smoothing(const VertexRange& vertices, PolygonMesh& pmesh,
                                       const CGAL_NP_CLASS& np = parameters::default_values())
{
  return internal::run_smoother<ConcurrencyTag>(vertices, pmesh, internal::Laplacian_rule(), np,
                                                /*safety_by_default=*/false);
}

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 * `laplacian_smoothing(vertices(pmesh), pmesh, np)`.
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Improvement_report laplacian_smoothing(PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  return laplacian_smoothing<ConcurrencyTag>(vertices(pmesh), pmesh, np);
}

} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_LAPLACIAN_SMOOTHING_H
