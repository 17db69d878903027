// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_SIGNED_QUALITY_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_SIGNED_QUALITY_H

#include <CGAL/Surface_mesh_improvement/internal/mesh_access.h>
#include <CGAL/Surface_mesh_improvement/internal/reference_normals.h>
#include <CGAL/Surface_mesh_improvement/internal/signed_quality_kernels.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Surface_mesh_improvement {

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * returns the signed aspect ratio of the triangle `(p, q, r)` of the paper
 * (Section 2.1), `k = 4 sqrt(3) A / (l1^2 + l2^2 + l3^2)`, where `A` is the area
 * of the triangle signed along `reference_normal`: `k = 1` for an equilateral
 * triangle, `0` for a degenerate one, `k < 0` when `(p, q, r)` turns clockwise
 * seen from the tip of `reference_normal`. In `[-1, 1]`, to rounding (an
 * equilateral triangle may give `1` plus a few units in the last place).
 *
 * @tparam Point_3 a point type of a \cgal kernel
 * @tparam Vector_3 a vector type of a \cgal kernel
 * @param p, q, r the corners of the triangle, in the order of its orientation
 * @param reference_normal the direction the triangle must face, a non-null vector (normalized internally)
 */
template <typename Point_3, typename Vector_3>
double triangle_signed_quality(const Point_3& p, const Point_3& q, const Point_3& r, const Vector_3& reference_normal)
{
  return internal::triangle_signed_quality(internal::to_vec3(p), internal::to_vec3(q), internal::to_vec3(r),
                                           internal::normalized(internal::vector_to_vec3(reference_normal)));
}

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * returns the signed quality of the quadrilateral `(a, b, c, d)` of the paper
 * (Section 3.1), `k = 4 sqrt(2) min_i A_i / (sqrt(l1^2 + l2^2 + l3^2 + l4^2) h_max)`,
 * `h_max` the longest of the four sides and two diagonals, `A_i` the areas
 * signed along `reference_normal` of the four corner triangles
 * `(d, a, b)`, `(a, b, c)`, `(b, c, d)`, `(c, d, a)`.
 *
 * The paper splits the quad into one pair of triangles; taking the triangle at
 * each of the four corners (both diagonals) gives, on a convex quad, the
 * smaller of the paper's values for its two diagonals, and a non-positive one
 * on every non-convex quad, which one diagonal can miss. `k = 1` for a square, tends to `0` for a degenerate quad, is
 * negative for an inverted one.
 *
 * @param a, b, c, d the corners of the quadrilateral, in the order of its orientation
 * @param reference_normal the direction the quadrilateral must face, a non-null vector (normalized internally)
 */
template <typename Point_3, typename Vector_3>
double quad_signed_quality(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d,
                           const Vector_3& reference_normal)
{
  return internal::quad_signed_quality(internal::to_vec3(a), internal::to_vec3(b), internal::to_vec3(c),
                                       internal::to_vec3(d),
                                       internal::normalized(internal::vector_to_vec3(reference_normal)));
}

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * computes, for every face of `pmesh`, the direction along which its signed
 * quality is measured, the one the smoothers of this package use:
 * - when all vertices lie in one plane (up to `1e-9` times the bounding-box
 *   diagonal): the unit normal of that plane, oriented like the total vector
 *   area of the mesh. A counter-clockwise mesh of the xy-plane thus gets the
 *   reference `(0, 0, 1)` and the classic counter-clockwise signed area;
 * - otherwise, for a sound face (signed quality along its own normal at least
 *   `0.01`, and its normal not turned against the sum of the normals of its edge
 *   neighbours): its own unit normal. A sound face then reads negative exactly
 *   when it has turned over by more than 90 degrees;
 * - for a folded or degenerate face: the normalized sum of the vector areas of
 *   the sound faces sharing a vertex with it, so that a face folded over its
 *   neighbourhood reads negative; with no sound face around, its own unit normal
 *   (a tetrahedron's faces all point away from their neighbours' sum), and for a
 *   degenerate face the normalized sum of all the faces around it.
 *
 * @tparam PolygonMesh a model of `FaceListGraph` whose faces are triangles or quadrilaterals
 * @tparam FaceNormalMap a model of `WritablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *         as key type and the kernel's `Vector_3` as value type
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class, a model of `Kernel`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_index_map}
 *     \cgalParamDescription{a property map associating to each face a unique index}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * @returns `true` when `pmesh` was recognized as a plane mesh.
 *
 * @throws std::invalid_argument naming the first face that is neither a triangle nor a quadrilateral;
 *         no normal is then written.
 */
template <typename PolygonMesh, typename FaceNormalMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
bool reference_face_normals(const PolygonMesh& pmesh, FaceNormalMap normals,
                            const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using GeomTraits = typename GetGeomTraits<PolygonMesh, CGAL_NP_CLASS>::type;
  const GeomTraits gt = choose_parameter<GeomTraits>(get_parameter(np, internal_np::geom_traits));
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, pmesh));
  auto fim = CGAL::get_initialized_face_index_map(pmesh, np);
  internal::check_face_degrees(faces(pmesh), pmesh, fim);
  const internal::Reference_normals reference = internal::compute_reference_normals(pmesh, vpm, fim);
  for(auto f : faces(pmesh))
  {
    const internal::Vec3& n = reference.normal_of_face[get(fim, f)];
    using FT = typename GeomTraits::FT; // (a float kernel has no constructor from doubles)
    put(normals, f, gt.construct_vector_3_object()(FT(n.x), FT(n.y), FT(n.z)));
  }
  return reference.plane_mesh;
}

/*!
 * \ingroup PkgSurfaceMeshImprovementRef
 *
 * computes the signed quality of every face of `pmesh` (triangles with
 * `triangle_signed_quality()`, quadrilaterals with `quad_signed_quality()`),
 * along the reference normals of `reference_face_normals()`, or along the
 * directions of `face_normal_map` when it is given.
 *
 * @tparam FaceQualityMap a model of `WritablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *         as key type and `double` as value type
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{face_normal_map}
 *     \cgalParamDescription{a property map associating to each face the direction it must face, along which its
 *                           signed quality is measured: for instance the reference normals of
 *                           `reference_face_normals()` computed once on the mesh before smoothing, to measure a result
 *                           in the frame of the quality check of the smoothers (which keeps the reference normals of
 *                           its input). Each value must be a non-null vector; it is normalized internally.}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor` as key
 *                    type and the kernel's `Vector_3` as value type}
 *     \cgalParamDefault{the reference normals of `reference_face_normals()`, computed from `pmesh` as it is}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{face_index_map}
 *     \cgalParamDescription{a property map associating to each face a unique index}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * @throws std::invalid_argument naming the first face that is neither a triangle nor a quadrilateral.
 */
template <typename PolygonMesh, typename FaceQualityMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
void face_signed_qualities(const PolygonMesh& pmesh, FaceQualityMap qualities,
                           const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, pmesh));
  auto fim = CGAL::get_initialized_face_index_map(pmesh, np);
  internal::check_face_degrees(faces(pmesh), pmesh, fim);
  const internal::Mesh_access<PolygonMesh, decltype(vpm)> access(pmesh, vpm);
  if constexpr(parameters::is_default_parameter<CGAL_NP_CLASS, internal_np::face_normal_t>::value)
  {
    const internal::Reference_normals reference = internal::compute_reference_normals(pmesh, vpm, fim);
    for(auto f : faces(pmesh))
      put(qualities, f, access.signed_quality(f, reference.normal_of_face[get(fim, f)]));
  }
  else
  {
    const auto normals = get_parameter(np, internal_np::face_normal);
    for(auto f : faces(pmesh))
      put(qualities, f, access.signed_quality(f, internal::normalized(internal::vector_to_vec3(get(normals, f)))));
  }
}

} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_SIGNED_QUALITY_H
