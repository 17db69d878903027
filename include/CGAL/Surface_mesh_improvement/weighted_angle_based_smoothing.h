// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_WEIGHTED_ANGLE_BASED_SMOOTHING_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_WEIGHTED_ANGLE_BASED_SMOOTHING_H

#include <CGAL/Surface_mesh_improvement/Improvement_report.h>
#include <CGAL/Surface_mesh_improvement/internal/angle_based_rule.h>
#include <CGAL/Surface_mesh_improvement/internal/run_smoother.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Surface_mesh_improvement {

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * smooths the given vertices by weighted angle-based smoothing, after
 * V. Surazhsky and C. Gotsman, "High Quality Compatible Triangulations",
 * 11th International Meshing Roundtable, 2002 (reference [22] of the paper), a
 * baseline of the paper's Section 5.1.
 *
 * The candidates `p0_i` are those of `angle_based_smoothing()` (the point of
 * the bisector of the angle `alpha_i` of the link polygon at the neighbour
 * `p_i`, at the distance `|p0 p_i|` from it, built in the tangent plane at
 * `p0`), but their mean is weighted so that small angles count more. As the
 * paper recalls (Section 5.1), [22] observed that the plain angle-based mean
 * does well mostly on meshes of regular connectivity and can fail on very
 * distorted elements, and proposed weights to lower that risk, without
 * removing it.
 *
 * The weights are `w_i = 1 / alpha_i^2`, with `alpha_i` the angle of the link
 * polygon at `p_i` in radians (signed in the tangent plane, in `(0, 2 pi)`,
 * above `pi` at a reflex corner). The text of reference [22] could not be
 * consulted when this was written (searches of the sources available did not
 * turn up its weights), so `1 / alpha_i^2` is a stand-in chosen for that
 * reason: a weight favouring small angles, which is what the weighting of [22]
 * is for, not a transcription of [22]'s formula.
 *
 * On a plane mesh this is the two-dimensional method and the mesh stays in
 * its plane; on a curved surface the new position lies in the tangent plane
 * at `p0`. At a regular star all `alpha_i` are equal and the result is that of
 * `angle_based_smoothing()`.
 *
 * As in the paper's comparison, no check is made by default (it counts 1449 inverted
 * triangles on its terrain mesh); `use_safety_constraints(true)` adds the
 * quality check of `trapezium_drawing()`.
 *
 * Visiting order, concurrency and report are those of `trapezium_drawing()`:
 * in place, tile after tile of neighbouring vertices grown from `vertices`,
 * and within a tile class after class of vertices sharing no face, each class
 * in the order the tile grew (\ref SMI_Order), with the same result whatever
 * the concurrency tag.
 * Border vertices (unless `slide_border`), isolated vertices, constrained
 * vertices and the ends, junctions and corners of feature curves never move
 * (\ref SMI_Free); the connectivity is never changed; computations are carried
 * out in double precision.
 *
 * Defined for triangle meshes only, like `angle_based_smoothing()`.
 *
 * @tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` or
 *         `CGAL::Parallel_if_available_tag`, as for `trapezium_drawing()`
 * @tparam VertexRange a model of `Range` whose value type is `boost::graph_traits<PolygonMesh>::%vertex_descriptor`
 * @tparam PolygonMesh a model of `MutableFaceGraph` and `VertexListGraph`, whose faces around the free vertices on no feature edge are triangles
 * @tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * @param vertices the vertices allowed to move; their order decides where the tiles start (\ref SMI_Order),
 *        not the order of the visits
 * @param pmesh the mesh the vertices belong to
 * @param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{number_of_iterations}
 *     \cgalParamDescription{the number of passes over `vertices`, as for `trapezium_drawing()`}
 *     \cgalParamDefault{`1`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{the points of the vertices, as for `trapezium_drawing()`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{the kernel, as for `trapezium_drawing()`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_is_constrained_map}
 *     \cgalParamDescription{the vertices that must not move, as for `trapezium_drawing()`}
 *     \cgalParamDefault{a constant map returning `false`: no vertex is constrained (border vertices and the
 *                     ends and corners of feature curves stay all the same, see \ref SMI_Free)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{callback}
 *     \cgalParamDescription{progress report and stop request, as for `trapezium_drawing()`}
 *     \cgalParamDefault{unused}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_index_map}
 *     \cgalParamDescription{the vertex indices, as for `trapezium_drawing()`}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_index_map}
 *     \cgalParamDescription{the face indices, as for `trapezium_drawing()`}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{use_safety_constraints}
 *     \cgalParamDescription{whether a move is kept only when it improves the local signed quality}
 *     \cgalParamType{Boolean}
 *     \cgalParamDefault{`false`, as published}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{the feature edges, as for `trapezium_drawing()`: a vertex on exactly two of them slides
 *                           along their curve by TD in one dimension instead of this smoother's rule; the ends,
 *                           junctions and corners of the curves stay}
 *     \cgalParamDefault{a constant map returning `false`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{package parameters}
 *     \cgalParamDescription{`acceptance_rule`, `step_halvings`, `step_extensions`, `centroid_fallback`,
 *                           `maximum_deviation`, `maximum_relative_deviation`, `maximum_normal_change`,
 *                           `minimum_quality_gain`, `slide_border` and `maximum_crease_change`, given with
 *                           `CGAL::Surface_mesh_improvement::parameters`: as in the table of `trapezium_drawing()`,
 *                           with the same defaults. The TD-only `projection`, `centroid_blend` and `widest_partners`
 *                           are not read.}
 *     \cgalParamExtra{`acceptance_rule`, `step_extensions`, `centroid_fallback` and `minimum_quality_gain` act
 *                     through the quality check and have no effect without it; the bounds (and the shorter steps
 *                     of `step_halvings` when a bound refuses a position) act with the check on or off.}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * @returns an `Improvement_report`: the number of free vertices, and per pass the
 *          vertices moved and those left in place because every position tried was
 *          refused (by the quality check or a bound).
 *
 * @throws std::invalid_argument naming the first face that is not a triangle around a
 *         free vertex on no feature edge (the vertices the rule moves; one on a feature
 *         edge slides along its curve or stays); the mesh is then left untouched.
 *         The same, naming the parameter, when `number_of_iterations`, `step_halvings` or
 *         `step_extensions` is negative or not a whole number, or one of the last two is above 64.
 *         The same when a vertex on a face has a coordinate that is not finite (NaN or infinite).
 *
 * @pre `pmesh` is a valid face graph.
 * @pre Its edge lengths lie between about `1e-75` and `1e75`, as for `trapezium_drawing()`.
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename VertexRange, typename PolygonMesh,
          typename CGAL_NP_TEMPLATE_PARAMETERS CGAL_SMI_NOT_A_PACK(PolygonMesh)>
Improvement_report weighted_angle_based_smoothing(const VertexRange& vertices, PolygonMesh& pmesh,
                                                  const CGAL_NP_CLASS& np = parameters::default_values())
{
  internal::check_triangle_stars(vertices, pmesh, np, "weighted angle-based smoothing");
  internal::Angle_based_rule rule;
  rule.weighting = internal::Angle_weighting::INVERSE_SQUARED_ANGLE;
  return internal::run_smoother<ConcurrencyTag>(vertices, pmesh, rule, np, /*safety_by_default=*/false);
}

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * smooths the whole mesh by weighted angle-based smoothing: same as
 * `weighted_angle_based_smoothing(vertices(pmesh), pmesh, np)`.
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Improvement_report weighted_angle_based_smoothing(PolygonMesh& pmesh,
                                                  const CGAL_NP_CLASS& np = parameters::default_values())
{
  return weighted_angle_based_smoothing<ConcurrencyTag>(vertices(pmesh), pmesh, np);
}

} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_WEIGHTED_ANGLE_BASED_SMOOTHING_H
