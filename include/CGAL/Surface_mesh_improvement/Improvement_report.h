// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_IMPROVEMENT_REPORT_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_IMPROVEMENT_REPORT_H

#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Surface_mesh_improvement {

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 * What a call of a node-movement smoother did. Every smoother of the package
 * (`trapezium_drawing()` and the baselines) returns one.
 */
struct Improvement_report
{
  /// number of vertices the smoother was allowed to move: those of the input
  /// range that are neither on the border, nor constrained, nor isolated
  std::size_t number_of_free_vertices = 0;

  /// for each pass that was run, in order, the number of vertices that moved
  std::vector<std::size_t> moved_vertices_per_pass;

  /// for each pass that was run, the number of candidate positions the quality
  /// check refused (always 0 when `use_safety_constraints` is `false`)
  std::vector<std::size_t> rejected_moves_per_pass;

  /// `true` when the `callback` asked to stop before `number_of_iterations` passes
  bool interrupted = false;

  /// number of free vertices whose `projection` (of `trapezium_drawing()`) fell
  /// back: with `Projection::JET`, a jet of degree 2 instead of 3, or no jet and
  /// the plain candidate; with `Projection::TANGENT_PLANE`, no tangent plane (no
  /// face area). Counted once per call, when the surfaces are built; 0 without projection
  std::size_t number_of_projection_fallbacks = 0;

  /// of `number_of_projection_fallbacks`, those with no surface at all (the
  /// plain candidate is used); with `Projection::JET` the rest got a jet of degree 2
  std::size_t number_of_unprojected_vertices = 0;

  /// `true` when a pass gained less mean quality than `minimum_quality_gain` and the smoother stopped
  bool stopped_by_minimum_gain = false;

  /// number of moves kept at a shortened step (`step_halvings`), over all passes;
  /// without step control these moves would have been refused
  std::size_t moves_after_step_halving = 0;

  /// number of candidate positions refused because they would break `maximum_deviation`
  /// or `maximum_normal_change`, over all passes
  std::size_t moves_refused_by_bounds = 0;

  /// mean signed quality of the faces around the free vertices before the first
  /// pass and after each pass (empty when the quality check is off)
  std::vector<double> mean_star_quality;

  /// number of passes run; the last one may be partial when `interrupted` is `true`
  std::size_t number_of_passes() const { return moved_vertices_per_pass.size(); }

  /// total number of vertex moves over all passes
  std::size_t number_of_moves() const
  {
    return std::accumulate(moved_vertices_per_pass.begin(), moved_vertices_per_pass.end(), std::size_t(0));
  }
};

} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_IMPROVEMENT_REPORT_H
