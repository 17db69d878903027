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
  /// number of free vertices, those the smoother may move (see the manual,
  /// \ref SMI_Free): the vertices of the input range, each counted once, that
  /// are not isolated, not marked in `vertex_is_constrained_map`, not on the
  /// border (unless `slide_border`), and not an end, a junction or a corner of
  /// a feature curve, which never move
  std::size_t number_of_free_vertices = 0;

  /// for each pass that was run, in order, the number of vertices that moved
  std::vector<std::size_t> moved_vertices_per_pass;

  /// for each pass that was run, the number of free vertices that had a
  /// candidate position but did not move: every position tried (the candidate,
  /// its shorter steps, the centroid of the untangling step or of
  /// `centroid_fallback`) was refused, by the quality check or by a bound
  /// (`maximum_deviation`, `maximum_relative_deviation`, `maximum_normal_change`,
  /// `maximum_crease_change`). A vertex with no usable candidate (none, not
  /// finite, or its current position) counts in neither this nor
  /// `moved_vertices_per_pass`. Always 0 when `use_safety_constraints` is
  /// `false` and no bound applies (`maximum_crease_change` applies by default as
  /// soon as `edge_is_constrained_map` marks an edge between two faces)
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

  /// number of positions tried (candidates, their shorter steps, untangling or
  /// fallback centroids) that were refused because they would break
  /// `maximum_deviation`, `maximum_relative_deviation`, `maximum_normal_change`
  /// or `maximum_crease_change`, over all passes; a vertex may add several per
  /// pass. A longer step of `step_extensions` that breaks a bound ends the line
  /// search and is not counted
  std::size_t moves_refused_by_bounds = 0;

  /// mean signed quality of the faces around the free vertices before the first
  /// pass and after each pass (empty when the quality check is off, when there
  /// is no free vertex, and when `number_of_iterations` is 0)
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
