// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_TRAPEZIUM_DRAWING_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_TRAPEZIUM_DRAWING_H

#include <CGAL/Surface_mesh_improvement/Improvement_report.h>
#include <CGAL/Surface_mesh_improvement/projection.h>
#include <CGAL/Surface_mesh_improvement/internal/projection_rule.h>
#include <CGAL/Surface_mesh_improvement/internal/run_smoother.h>
#include <CGAL/Surface_mesh_improvement/internal/trapezium_rule.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// TD with its candidate projected (named parameter `projection`): the rule
// decorator of projection_rule.h, built from the input positions before the
// engine runs, around the plain TD rule.
template <class ConcurrencyTag, class VertexRange, class PolygonMesh, class NamedParameters>
Improvement_report trapezium_drawing_with_projection(const VertexRange& vertex_range, PolygonMesh& pmesh,
                                                     Projection projection, const Trapezium_rule& td,
                                                     const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;

#ifndef CGAL_EIGEN3_ENABLED
  if(projection == Projection::JET)
    throw std::invalid_argument("Surface_mesh_improvement: Projection::JET needs Eigen 3.3 or later "
                                "(link with CGAL::Eigen3_support)");
#endif
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, pmesh));
  auto is_constrained = choose_parameter(get_parameter(np, internal_np::vertex_is_constrained),
                                         Constant_property_map<vertex_descriptor, bool>(false));
  auto vim = CGAL::get_initialized_vertex_index_map(pmesh, np);
  using Vertex_index_map = decltype(vim);
  bool parallel = false;
#ifdef CGAL_LINKED_WITH_TBB
  parallel = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#endif
  // What run_smoother() refuses, refused before the fits rather than after them
  // (it checks again: a loop over the points, against seconds of fits).
  check_finite_points(pmesh, vpm);
  (void)checked_counts(np);
  // The vertices the rule will be asked about: one plane or one fit each.
  using edge_descriptor = typename boost::graph_traits<PolygonMesh>::edge_descriptor;
  auto is_feature = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                                     Constant_property_map<edge_descriptor, bool>(false));
  const std::vector<vertex_descriptor> prepared =
    projection_vertices(vertex_range, pmesh, is_constrained, is_feature, vim);

  Improvement_report report;
  if(projection == Projection::TANGENT_PLANE)
  {
    const Tangent_plane_projection_rule<Trapezium_rule, Vertex_index_map> rule(td, pmesh, vpm, vim,
                                                                               prepared, parallel);
    report = run_smoother<ConcurrencyTag>(vertex_range, pmesh, rule, np, /*safety_by_default=*/true);
    report.number_of_projection_fallbacks = rule.number_of_fallbacks();
    report.number_of_unprojected_vertices = rule.number_of_fallbacks();
  }
  else if(projection == Projection::INPUT_SURFACE)
  {
    auto fim = CGAL::get_initialized_face_index_map(pmesh, np);
    const Input_surface_projection_rule<Trapezium_rule, Vertex_index_map> rule(td, pmesh, vpm, vim, fim,
                                                                               prepared, parallel);
    report = run_smoother<ConcurrencyTag>(vertex_range, pmesh, rule, np, /*safety_by_default=*/true);
  }
#ifdef CGAL_EIGEN3_ENABLED
  else
  {
    const Jet_projection_rule<Trapezium_rule, Vertex_index_map> rule(td, pmesh, vpm, vim, prepared,
                                                                     parallel);
    report = run_smoother<ConcurrencyTag>(vertex_range, pmesh, rule, np, /*safety_by_default=*/true);
    report.number_of_projection_fallbacks = rule.number_of_fallbacks();
    report.number_of_unprojected_vertices = rule.number_of_unprojected();
  }
#endif
  return report;
}

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * improves the shape of the faces around the given vertices by Trapezium
 * Drawing (TD), the node-movement method of the paper "Improvement of
 * Triangular and Quadrilateral Surface Meshes" (also published by I. Semenova,
 * V. Savchenko and I. Hagiwara as "Optimization of Mesh Quality with Preserving
 * Surface Characteristics", Computer Graphics & Geometry, 2004).
 *
 * Each vertex `p0` is moved towards the mean of the positions `p_0i` that make
 * the triangles `p_i p_0i p_j` isosceles, where `p_j` is the neighbour making
 * the widest angle with `p_i` at `p0`; each `p_0i` is reached by moving parallel
 * to the chord `p_j p_i`, so the vertex stays close to the smooth surface the
 * mesh approximates instead of sinking onto its facets. The neighbours are the
 * vertices of the faces around `p0` (its one-ring on a triangle mesh, the eight
 * surrounding nodes on a regular quad mesh).
 *
 * With the quality check on (the default), a move is kept only when the
 * smallest signed quality of the faces around the vertex strictly rises and no
 * positive face becomes non-positive: a face that was not inverted is never
 * inverted. The signed quality is the one of `signed_quality.h`, taken along
 * reference normals computed from the input positions at the start of the call
 * (the plane normal for a plane mesh).
 *
 * Vertices are processed in place, so that a vertex sees the moves made before
 * it in the same pass. The free vertices are cut into tiles of neighbouring
 * vertices, each grown breadth-first from the first free vertex of `vertices`
 * that no tile holds yet; a pass runs the tiles round by round (no two tiles
 * of a round are neighbours), and each tile visits its colour classes (vertices that share no
 * face) one after the other, the vertices of a class in the order the tile
 * grew (see the manual, \ref SMI_Order). The result is deterministic, and the
 * same whatever the concurrency tag and the number of threads.
 * Border vertices (unless `slide_border`), isolated vertices, constrained
 * vertices and the ends, junctions and corners of feature curves never move
 * (\ref SMI_Free).
 * The connectivity is never changed. Computations are carried out in double
 * precision.
 *
 * @tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` or
 *         `CGAL::Parallel_if_available_tag`: with TBB (`CGAL::TBB_support`), the tiles of a round
 *         are run concurrently (sequentially with `maximum_normal_change`). The property maps given are
 *         then read from several threads at once, so their `get()` must not write: a
 *         `boost::associative_property_map` over a `std::map` inserts the keys it lacks (give every key a
 *         value first, or use `CGAL::Boolean_property_map` over a `std::set`, or a property of the mesh)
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
 *     \cgalParamDescription{the number of passes over `vertices`}
 *     \cgalParamType{unsigned int}
 *     \cgalParamDefault{`1`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamType{a model of `ReadWritePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor`
 *                    as key type and `%Point_3` as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class}
 *     \cgalParamType{a model of `Kernel` whose `Point_3` is the value type of the vertex point map and whose `FT`
 *                    converts to and from `double` (`CGAL::to_double()`, `FT(double)`)}
 *     \cgalParamDefault{a \cgal Kernel deduced from the `Point_3` type, using `CGAL::Kernel_traits`}
 *     \cgalParamExtra{The smoother computes in `double`; the new point of every vertex it moves is built with
 *                     the traits' `Construct_point_3` from three `FT(double)`, except where the points are worked
 *                     on in place (see `callback`), whose doubles are set directly: the same points.}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_is_constrained_map}
 *     \cgalParamDescription{a property map telling which vertices must not move}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor`
 *                    as key type and `bool` as value type}
 *     \cgalParamDefault{a constant map returning `false`: no vertex is constrained (border vertices and the
 *                     ends and corners of feature curves stay all the same, see \ref SMI_Free)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{use_safety_constraints}
 *     \cgalParamDescription{whether a move is kept only when it improves the local signed quality (the paper's quality check)}
 *     \cgalParamType{Boolean}
 *     \cgalParamDefault{`true`}
 *     \cgalParamExtra{Without it every candidate is taken unless a bound refuses it (the bounds below apply
 *                   either way, `maximum_crease_change` by default as soon as a feature edge lies between two
 *                   faces), and faces can be inverted.}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{a property map marking feature edges: a vertex on exactly two of them slides along the
 *                           chord of its two neighbours on that curve (TD in one dimension) unless the curve turns
 *                           there by more than 45 degrees; a vertex on one or on three or more stays}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%edge_descriptor`
 *                    as key type and `bool` as value type}
 *     \cgalParamDefault{a constant map returning `false`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{acceptance_rule}
 *     \cgalParamDescription{(package parameter, `SMI::parameters::acceptance_rule`) when the quality check keeps a move}
 *     \cgalParamType{`Acceptance`: `STRICT` (the paper's) or `RELAXED`, see `parameters.h`}
 *     \cgalParamDefault{`Acceptance::STRICT`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{step_halvings}
 *     \cgalParamDescription{(package parameter) how many times a refused step is halved and tried again}
 *     \cgalParamType{unsigned int, at most 64}
 *     \cgalParamDefault{`0`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{step_extensions}
 *     \cgalParamDescription{(package parameter) line search: once a step is kept, how many times it is doubled and
 *                           tried again; a longer step replaces the kept one while it passes the quality check and
 *                           the bounds and raises the mean quality of the faces around the vertex further}
 *     \cgalParamType{unsigned int, at most 64}
 *     \cgalParamDefault{`0` (the paper's behaviour)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{centroid_fallback}
 *     \cgalParamDescription{(package parameter) whether a vertex whose TD candidate (and its shorter steps) is
 *                           refused tries the centroid of its edge neighbours, moved in the tangent plane of its star,
 *                           through the same check; without it only a star holding a non-positive face does (untangling)}
 *     \cgalParamType{Boolean}
 *     \cgalParamDefault{`false` (the paper's behaviour)}
 *     \cgalParamExtra{The fallback is judged like any candidate, so no face that was positive becomes non-positive.}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{centroid_blend}
 *     \cgalParamDescription{(package parameter) a weight `w` in [0, 1]: the TD candidate of a surface vertex is moved
 *                           to `(1 - w) TD + w C`, `C` the centroid of the vertex's edge neighbours moved into the
 *                           tangent plane of its star, before the projection (if any) and the quality check. TD's
 *                           targets make the faces isosceles; the centroid keeps the ring centred on the vertex, which
 *                           keeps the vertex normals closer to those of the input for the same quality gain
 *                           (`benchmark/paper/RESULTS.md`, issue 10). Vertices on a curve keep TD's chord rule.}
 *     \cgalParamType{double}
 *     \cgalParamDefault{`0` (the paper's TD)}
 *     \cgalParamExtra{The blended candidate is judged like any candidate. Throws `std::invalid_argument` when `w`
 *                     is outside [0, 1].}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{widest_partners}
 *     \cgalParamDescription{(package parameter) with how many partners each neighbour `p_i` of a surface vertex makes a
 *                           candidate `p_0i`: `1`, the paper's rule (the neighbour making the widest angle with `p_i`),
 *                           or `2` (also the second widest), TD's position then being the mean of twice as many
 *                           `p_0i`. In `benchmark/paper/RESULTS.md` (issue 10), with the relaxed rule and the centroid
 *                           fallback, the second partner raised the gain in mean quality by 44 % on the plane contour
 *                           terrain and by 25 % on `fandisk.off`, and lowered it by 0.3 to 6 % on the four other inputs.}
 *     \cgalParamType{unsigned int}
 *     \cgalParamDefault{`1` (the paper's TD)}
 *     \cgalParamExtra{Throws `std::invalid_argument` for any other value than 1 or 2.}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_deviation}
 *     \cgalParamDescription{(package parameters `maximum_deviation`, `maximum_relative_deviation`) a bound on the
 *                           distance of every vertex to the input surface, absolute or relative to the bounding-box
 *                           diagonal of the input; a move that would break it is not made}
 *     \cgalParamType{double}
 *     \cgalParamDefault{no bound}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_normal_change}
 *     \cgalParamDescription{(package parameter) a bound, in degrees, on the change of every vertex normal from the
 *                           input; a move that would break it is not made (the check runs sequentially)}
 *     \cgalParamType{double}
 *     \cgalParamDefault{no bound}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{minimum_quality_gain}
 *     \cgalParamDescription{(package parameter) iteration stops after a pass that raises the mean signed quality of
 *                           the faces around the free vertices by less than this}
 *     \cgalParamType{double}
 *     \cgalParamDefault{no stop before `number_of_iterations`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{slide_border}
 *     \cgalParamDescription{(package parameter) whether border vertices slide along the border, like feature vertices}
 *     \cgalParamType{Boolean}
 *     \cgalParamDefault{`false`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{maximum_crease_change}
 *     \cgalParamDescription{(package parameter) a bound, in degrees, on the change of the angle between the two
 *                           faces of every feature edge (`edge_is_constrained_map`) from the input; a move that would
 *                           break it is not made. Sliding keeps a crease's vertices on it, this keeps its faces from
 *                           tilting when the vertices next to it move. `HUGE_VAL` turns it off.}
 *     \cgalParamType{double}
 *     \cgalParamDefault{`1` (degree)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{projection}
 *     \cgalParamDescription{where the candidate of TD is put before the quality check, so that the vertices stay on
 *                           the smooth surface the input approximates, not only near it (plain TD drifts off a
 *                           curved surface by a small fraction of an edge over a few passes)}
 *     \cgalParamType{`CGAL::Surface_mesh_improvement::Projection`, given with
 *                    `CGAL::Surface_mesh_improvement::parameters::projection()` (header `projection.h`)}
 *     \cgalParamDefault{`Projection::NONE`: the candidate as the paper defines it}
 *     \cgalParamExtra{The surfaces are built once per call from the input positions, for every free vertex,
 *                     before anything moves, and stay frozen while the vertices move. With `p0` the current
 *                     position and `c` the TD candidate:
 *                     - `Projection::TANGENT_PLANE`: the displacement `c - p0` is projected onto the tangent plane
 *                       of the input at the vertex, whose normal is the normalized sum of the vector areas of the
 *                       input faces around the vertex. Costs one normal per free vertex and call. A vertex without
 *                       face area keeps `c` (a fallback).
 *                     - `Projection::JET`: `c` is projected onto a jet (osculating polynomial) fitted with
 *                       `CGAL::Monge_via_jet_fitting` to the input 2-ring of the vertex (the vertex, the vertices of
 *                       its faces and those of their faces: 19 points at a regular triangle-mesh vertex, 25 on a
 *                       regular quad mesh): `c` is expressed in the jet's Monge frame, its height replaced by the
 *                       jet's value at its `(x, y)`, and brought back to world coordinates. The jet and its Monge
 *                       form have degree 3, which follows the change of curvature across the 2-ring and measured
 *                       closer to the surface than degree 2 on the jittered cubic surface. A vertex whose 2-ring has
 *                       fewer than the 10 points a cubic needs, or whose cubic fit is ill-posed, gets degree 2
 *                       (6 points); when that is ill-posed too it keeps `c`, as with plain TD. Ill-posed: fewer
 *                       than 6 points; a degenerate fit (a non-finite frame or coefficient, a condition number
 *                       above `1e10`, a Monge origin outside the 2-ring); a jet that misses a point of the 2-ring
 *                       by more than 2% of the 2-ring's radius, or a 2-ring whose input vertex normals point to
 *                       both sides of the jet's tangent plane (the 2-ring wraps around a tip, a thin limb or a
 *                       crease, which no jet describes). Both kinds of fallback count in
 *                       `Improvement_report::number_of_projection_fallbacks`. Each jet is moved along its
 *                       normal to pass through the input vertex: the least-squares jet misses it by about
 *                       `k^3 R^4 / 48` on a surface of curvature `k` over a 2-ring of radius `R`, which was
 *                       nearly all of the error left on a jittered sphere. Costs one small least-squares fit
 *                       (an SVD) per free vertex and call, before the first pass, on all TBB threads with
 *                       `CGAL::Parallel_tag`: some 30 microseconds a vertex, the time of tens of TD passes
 *                       (see the manual for measurements). Needs Eigen 3.3 or later: link with `CGAL::Eigen3_support`
 *                       (`find_package(Eigen3 3.3 REQUIRED NO_MODULE)` and `include(CGAL_Eigen3_support)` in CMake);
 *                       without it, `Projection::JET` throws `std::invalid_argument`.
 *
 *                     - `Projection::INPUT_SURFACE`: `c` is moved onto the input mesh (its faces as they were
 *                       before the call, fan-triangulated), as BDS keeps its vertices: to the closest point of
 *                       the vertex's input star while that point lies inside the star (inside one of its
 *                       faces, or on an edge through the vertex), else, once `c` has left the star, to the
 *                       closest point of the whole input (a `CGAL::AABB_tree`, built at the first such query).
 *                       The vertices slide on the input facets, so that the distance to the input stays at
 *                       rounding level; `benchmark/RESULTS.md` gives the cost. Use it when the
 *                       input's facets are the shape to keep (a tessellated CAD model, a mesh before a
 *                       simulation), with its corners and creases given as feature edges
 *                       (`edge_is_constrained_map`): a vertex at an unmarked crease slides onto one of its
 *                       faces and the crease is cut off, though every vertex stays on the input
 *                       (`Shape_change::input_deviation` sees it); `JET` when the input approximates a smooth
 *                       surface.
 *
 *                     With any option, a vertex whose input 2-ring lies in one plane (to `1e-12` times its
 *                     radius) keeps `c`: the plane is its own jet, tangent plane and input surface and `c` lies in
 *                     it already, so a plane mesh is smoothed bit for bit as with `Projection::NONE`. Every other
 *                     position the smoother tries at a surface vertex is projected the same way: the shortened
 *                     steps of `step_halvings`, the lengthened steps of `step_extensions`, and the centroid of
 *                     `centroid_fallback` and of the untangling step (built in the plane of the star's reference
 *                     normals, which is not the input's tangent plane), so that every move of a surface vertex
 *                     ends on the surface; with `TANGENT_PLANE`, in the tangent plane through the position the
 *                     vertex had when its visit began. The moves along feature and border curves are not
 *                     projected: they follow the chord of their curve neighbours.}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{callback}
 *     \cgalParamDescription{a mechanism to follow the progress of the algorithm and to stop it}
 *     \cgalParamType{an instance of `std::function<bool(double)>`}
 *     \cgalParamDefault{unused}
 *     \cgalParamExtra{It is called with the share of the work done, in `[0, 1]`, after every 16384 vertices
 *                     and after every pass, but for a pass after which `minimum_quality_gain` stops the smoother.
 *                     If it returns `false`, the smoother stops; the moves already made stay.}
 *     \cgalParamExtra{At the end of a pass the mesh holds the positions of that pass, so the callback may
 *                     read it (without modifying it). Calls within a pass see the mesh as of the last pass end,
 *                     or, where the points are worked on in place (a `Surface_mesh` of `double` points, with
 *                     a point property of the mesh, its own vertex indices and the points' own kernel as
 *                     `geom_traits`), with the moves of the pass so far. An exception thrown by the
 *                     callback reaches the caller; the mesh then holds the moves made before it, for any
 *                     point map.}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_index_map}
 *     \cgalParamDescription{a property map associating to each vertex of `pmesh` a unique index between `0` and `num_vertices(pmesh) - 1`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor`
 *                    as key type and `std::size_t` as value type}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_index_map}
 *     \cgalParamDescription{a property map associating to each face of `pmesh` a unique index between `0` and `num_faces(pmesh) - 1`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *                    as key type and `std::size_t` as value type}
 *     \cgalParamDefault{an automatically indexed internal map}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * @returns an `Improvement_report`: the number of free vertices, per pass the
 *          vertices moved and those left in place because every position tried was
 *          refused (by the quality check or a bound), and with a `projection` the
 *          number of vertices whose projection fell back.
 *
 * @throws std::invalid_argument when the quality check is on, `number_of_iterations` is not 0 and a face
 *         around a free vertex is neither a triangle nor a quadrilateral, or when `projection` is
 *         `Projection::JET` without Eigen, when `centroid_blend` is outside [0, 1] or `widest_partners` is not 1 or 2,
 *         or when `number_of_iterations`, `step_halvings` or `step_extensions` is negative or not a
 *         whole number, or `step_halvings` or `step_extensions` is above 64, or when a vertex on a face has a coordinate
 *         that is not finite (NaN or infinite); the mesh is then left untouched.
 *
 * @pre `pmesh` is a valid face graph.
 * @pre Its edge lengths lie between about `1e-75` and `1e75`: the normals are
 *      normalized from squared face areas, which overflow or underflow a double
 *      beyond, and the faces then read as degenerate (quality 0, nothing moves).
 *      Scale such a mesh first.
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename VertexRange, typename PolygonMesh,
          typename CGAL_NP_TEMPLATE_PARAMETERS CGAL_SMI_NOT_A_PACK(PolygonMesh)>
Improvement_report trapezium_drawing(const VertexRange& vertices, PolygonMesh& pmesh,
                                     const CGAL_NP_CLASS& np = parameters::default_values())
{
  const Projection projection =
    parameters::choose_parameter(parameters::get_parameter(np, internal_np::projection_t()), Projection::NONE);
  internal::Trapezium_rule td;
  td.centroid_blend = parameters::choose_parameter(parameters::get_parameter(np, internal_np::centroid_blend_t()), 0.);
  if(!(td.centroid_blend >= 0 && td.centroid_blend <= 1))
    throw std::invalid_argument("Surface_mesh_improvement: centroid_blend must lie in [0, 1], not " +
                                std::to_string(td.centroid_blend));
  // Read in the caller's type, so that -1 is named as -1.
  const auto widest = parameters::choose_parameter(parameters::get_parameter(np, internal_np::widest_partners_t()), 1u);
  if(!(widest == 1 || widest == 2))
    throw std::invalid_argument("Surface_mesh_improvement: widest_partners must be 1 or 2, not " +
                                std::to_string(widest));
  td.widest_partners = static_cast<unsigned int>(widest);
  if(projection != Projection::NONE)
    return internal::trapezium_drawing_with_projection<ConcurrencyTag>(vertices, pmesh, projection, td, np);
  return internal::run_smoother<ConcurrencyTag>(vertices, pmesh, td, np, /*safety_by_default=*/true);
}

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * improves the whole mesh by Trapezium Drawing: same as
 * `trapezium_drawing(vertices(pmesh), pmesh, np)`.
 */
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Improvement_report trapezium_drawing(PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  return trapezium_drawing<ConcurrencyTag>(vertices(pmesh), pmesh, np);
}

} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_TRAPEZIUM_DRAWING_H
