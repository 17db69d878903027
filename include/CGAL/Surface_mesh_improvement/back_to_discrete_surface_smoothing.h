// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_BACK_TO_DISCRETE_SURFACE_SMOOTHING_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_BACK_TO_DISCRETE_SURFACE_SMOOTHING_H

#include <CGAL/Surface_mesh_improvement/Improvement_report.h>
#include <CGAL/Surface_mesh_improvement/internal/back_to_discrete_surface_rule.h>
#include <CGAL/Surface_mesh_improvement/internal/run_smoother.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Surface_mesh_improvement {

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * smooths the given vertices by "Back to the Discrete Surface" (BDS), the
 * surface baseline of the paper's Section 5.2, which stands for the methods
 * that reposition a node in a local tangent plane and project it back onto
 * the surface (references [14] and [15] of the paper).
 *
 * For each vertex `p0`: the tangent plane at `p0` has for normal the
 * normalized sum of the vector areas of the faces around `p0` (current
 * positions); the edge neighbours of `p0` are projected onto it and their mean
 * is taken there (the Laplacian position in that plane); that point is then
 * projected back onto the *input* surface, i.e. replaced by its closest point
 * on a copy of `pmesh` taken once, at the start of the call (the closest point
 * of the whole copy: where two parts of the mesh come closer than a move, a
 * vertex can land on the other part). The copy's faces
 * are triangulated (quadrilaterals with
 * `CGAL::Polygon_mesh_processing::triangulate_faces()`, whose choice of
 * diagonal then defines the surface of a non-planar quadrilateral) and stored
 * in a `CGAL::AABB_tree`. The other positions the smoother may try at the
 * vertex (the shorter and longer steps of `step_halvings` and `step_extensions`,
 * the centroids of the untangling step and of `centroid_fallback`) are put onto
 * that surface the same way. Every vertex that moves on the surface therefore
 * stays on the input surface, and the mesh cannot drift off it however many
 * passes are run; but the input facets are kept, so the vertices sit on the
 * chords of the smooth surface the mesh approximates rather than on it. A
 * vertex that slides along a feature or border curve (`edge_is_constrained_map`,
 * `slide_border`) follows the chord of its two curve neighbours instead, as
 * with every smoother, and leaves the input where the curve is curved.
 *
 * As in the paper ("smart" Laplacian in the tangent plane), the quality check
 * of `trapezium_drawing()` is on by default: a move is kept only when the
 * smallest signed quality of the faces around `p0` strictly rises and no
 * positive face becomes non-positive.
 *
 * Visiting order, concurrency and report are those of `trapezium_drawing()`:
 * in place, tile after tile of neighbouring vertices grown from `vertices`,
 * and within a tile class after class of vertices sharing no face, each class
 * in the order the tile grew (\ref SMI_Order), with the same result whatever
 * the concurrency tag (the tree is built before the first move and only read
 * afterwards). Isolated and constrained vertices never move, nor do border
 * vertices unless `slide_border` is `true`; the connectivity is never changed.
 * The tangent-plane construction is carried out in double precision; the
 * closest-point query uses the kernel type of `geom_traits` (an object of it
 * made by the AABB tree's traits; the object passed is not used there).
 *
 * Defined for triangle and quadrilateral meshes, and mixed ones (the faces
 * the quality check is defined for). With the check off, faces of any degree
 * are accepted: they are triangulated in the copy.
 *
 * @tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` or
 *         `CGAL::Parallel_if_available_tag`, as for `trapezium_drawing()`
 * @tparam VertexRange a model of `Range` whose value type is `boost::graph_traits<PolygonMesh>::%vertex_descriptor`
 * @tparam PolygonMesh a model of `MutableFaceGraph` and `VertexListGraph`, whose faces are triangles or quadrilaterals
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
 *     \cgalParamDefault{`true`}
 *     \cgalParamExtra{Without it every candidate is taken (still on the input surface) unless a bound refuses it
 *                   (the bounds below apply either way, `maximum_crease_change` by default as soon as a feature
 *                   edge lies between two faces), and faces can be inverted.}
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
 * @throws std::invalid_argument when the quality check is on, `number_of_iterations` is not 0 and a face
 *         around a free vertex is neither a triangle nor a quadrilateral; the mesh is then
 *         left untouched.
 *         The same, naming the parameter, when `number_of_iterations`, `step_halvings` or
 *         `step_extensions` is negative or not a whole number, or one of the last two is above 64.
 *         The same when a vertex on a face has a coordinate that is not finite (NaN or infinite).
 *
 * @pre `pmesh` is a valid face graph.
 * @pre Its edge lengths lie between about `1e-75` and `1e75`, as for `trapezium_drawing()`.
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename VertexRange, typename PolygonMesh,
          typename CGAL_NP_TEMPLATE_PARAMETERS CGAL_SMI_NOT_A_PACK(PolygonMesh)>
Improvement_report back_to_discrete_surface_smoothing(const VertexRange& vertices, PolygonMesh& pmesh,
                                                      const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using GeomTraits = typename GetGeomTraits<PolygonMesh, CGAL_NP_CLASS>::type;
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(vertex_point, pmesh));
  // Before the copy and its tree: a NaN there trips CGAL's assertions rather
  // than the refusal run_smoother() makes.
  internal::check_finite_points(pmesh, vpm);
  internal::Back_to_discrete_surface_rule<GeomTraits> rule(pmesh, vpm);
  return internal::run_smoother<ConcurrencyTag>(vertices, pmesh, rule, np, /*safety_by_default=*/true);
}

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * smooths the whole mesh by Back to the Discrete Surface: same as
 * `back_to_discrete_surface_smoothing(vertices(pmesh), pmesh, np)`.
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Improvement_report back_to_discrete_surface_smoothing(PolygonMesh& pmesh,
                                                      const CGAL_NP_CLASS& np = parameters::default_values())
{
  return back_to_discrete_surface_smoothing<ConcurrencyTag>(vertices(pmesh), pmesh, np);
}

} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_BACK_TO_DISCRETE_SURFACE_SMOOTHING_H
