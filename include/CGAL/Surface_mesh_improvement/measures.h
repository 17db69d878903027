// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_MEASURES_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_MEASURES_H

#include <CGAL/Surface_mesh_improvement/internal/discrete_geometry.h>
#include <CGAL/Surface_mesh_improvement/internal/mesh_access.h>
#include <CGAL/Surface_mesh_improvement/internal/surface_distance.h>
#include <CGAL/Surface_mesh_improvement/signed_quality.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_improvement {

/*!
 * \ingroup PkgSurfaceMeshImprovementMeasures
 * The element quality of a mesh (paper, Section 4.1).
 */
struct Quality_statistics
{
  std::size_t number_of_faces = 0;
  double min_quality = 0;          ///< smallest signed quality
  double mean_quality = 0;         ///< mean signed quality
  std::size_t inverted_faces = 0;  ///< faces with signed quality `k < 0`
  /// share of the faces, in percent, in the paper's bins:
  /// `k < 0`, `[0, 0.2)`, `[0.2, 0.4)`, `[0.4, 0.6)`, `[0.6, 0.8)`, `[0.8, 1]`.
  /// The paper's tables label the second bin `0 < k < 0.2` and leave `k = 0`
  /// out; here a degenerate face (`k = 0`) counts in `[0, 0.2)`, so that every
  /// face is in a bin
  std::array<double, 6> histogram_percent{};
  /// number of faces in each bin of `histogram_percent`
  std::array<std::size_t, 6> histogram_count{};
  /// names of the bins, as used in the JSON output of `meshimprove`
  static constexpr std::array<const char*, 6> bin_names{{"k<0", "0-0.2", "0.2-0.4", "0.4-0.6", "0.6-0.8", "0.8-1"}};
};

namespace internal {

// The bin of the paper's histogram a quality falls in. Thresholds are compared
// directly: q / 0.2 would put 0.6 (which is 2.9999... times 0.2) in [0.4, 0.6).
inline std::size_t quality_bin(double q)
{
  return q < 0 ? 0 : q < 0.2 ? 1 : q < 0.4 ? 2 : q < 0.6 ? 3 : q < 0.8 ? 4 : 5;
}

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshImprovementMeasures
 * the signed quality statistics of `pmesh`: every face measured with
 * `face_signed_qualities()` (the same reference normals as the smoothers,
 * unless `face_normal_map` gives others).
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{face_normal_map}
 *     \cgalParamDescription{a property map associating to each face the direction along which its signed quality is
 *                           measured (non-null, normalized internally), for instance the reference normals of
 *                           `reference_face_normals()` computed on the mesh before smoothing: the frame of the quality
 *                           check, in which a smoother never inverts a valid face}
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
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Quality_statistics quality_statistics(const PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  auto fim = CGAL::get_initialized_face_index_map(pmesh, np);
  std::vector<double> k(internal::index_bound(faces(pmesh), fim), 0.);
  face_signed_qualities(pmesh, boost::make_iterator_property_map(k.begin(), fim), np.face_index_map(fim));
  Quality_statistics s;
  std::array<std::size_t, 6> counts{};
  double sum = 0;
  s.min_quality = std::numeric_limits<double>::infinity();
  for(auto f : faces(pmesh))
  {
    const double q = k[get(fim, f)];
    ++s.number_of_faces;
    sum += q;
    s.min_quality = (std::min)(s.min_quality, q);
    ++counts[internal::quality_bin(q)];
  }
  s.inverted_faces = counts[0];
  s.histogram_count = counts;
  if(s.number_of_faces == 0)
  {
    s.min_quality = 0;
    return s;
  }
  s.mean_quality = sum / double(s.number_of_faces);
  for(std::size_t i = 0; i < 6; ++i) s.histogram_percent[i] = 100.0 * double(counts[i]) / double(s.number_of_faces);
  return s;
}

/*!
 * \ingroup PkgSurfaceMeshImprovementMeasures
 * Maximum and mean of a per-element change.
 */
struct Change
{
  double max = 0;
  double mean = 0;
};

/*!
 * \ingroup PkgSurfaceMeshImprovementMeasures
 * How much a smoothed mesh differs from its original (paper, Sections 4.2 to 4.4).
 * Angles are in degrees. See `shape_change()` for the formulas.
 */
struct Shape_change
{
  double volume_change_percent = 0;  ///< `100 (V_result - V_original) / |V_original|`
  Change vertex_normal_degrees;      ///< angle between the vertex normals
  Change dihedral_angle_degrees;     ///< change of the signed dihedral angle of each interior edge
  Change gaussian_curvature;         ///< change of the discrete Gaussian curvature of each interior vertex
  Change mean_curvature;             ///< change of the discrete mean curvature of each interior vertex
  Change deviation;                  ///< distance of each result vertex to the original surface
  Change relative_deviation;         ///< the same divided by the bounding-box diagonal of the original
  /// distance of each original vertex to the result surface: the other way round, which sees a
  /// corner or a crease that the result cut off while its vertices stayed on the original's faces
  Change input_deviation;
  Change relative_input_deviation;   ///< the same divided by the bounding-box diagonal of the original
};

namespace internal {

inline void accumulate(Change& c, double value, std::size_t& count)
{
  if(std::isnan(value)) return;
  c.max = (std::max)(c.max, value);
  c.mean += value;
  ++count;
}

inline void finish(Change& c, std::size_t count) { c.mean = count ? c.mean / double(count) : 0.; }

constexpr double degrees_per_radian = 180.0 / M_PI;

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshImprovementMeasures
 * compares `result` with `original`, which must have the same connectivity with
 * vertices, edges and faces enumerated in the same order (a copy made with the
 * copy constructor or `copy_face_graph()`, or two files with the same faces).
 *
 * - volume: the sum over the faces of the signed volumes of the pyramids from
 *   the origin (fan triangulation of quads); meaningful for closed meshes;
 * - vertex normal: the normalized sum of the vector areas of the faces around the vertex;
 * - dihedral angle of an interior edge: the angle between the normals of its two
 *   faces, positive when the edge is convex, negative when concave;
 * - Gaussian curvature of an interior vertex: its angle defect `2 pi - sum of angles` divided by
 *   `A_v`, where each face gives `1/degree` of its area to each of its corners;
 * - mean curvature of an interior vertex: `sum_e |e| beta_e / (4 A_v)` over its edges, `beta_e`
 *   the signed dihedral angle (positive on a sphere with outward normals);
 * - deviation: distance from each vertex of `result` (isolated vertices left out)
 *   to the surface of `original` (closest point with an AABB tree), also divided by
 *   the bounding-box diagonal of the vertices of `original` that are on a face;
 * - input deviation: the same the other way round, from each vertex of `original`
 *   to the surface of `result`. Vertices that slide on the original's faces keep
 *   the deviation at rounding level even where they leave a corner or a crease,
 *   and the surface between them cuts it off; the original's vertex there is then
 *   off the result surface.
 *
 * @param original the mesh before smoothing
 * @param result the mesh after smoothing
 * @param np_original an optional sequence of \ref bgl_namedparameters "Named Parameters" for `original`
 *        among the ones listed below
 * @param np_result an optional sequence of \ref bgl_namedparameters "Named Parameters" for `result`,
 *        the same as for `np_original`
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of the mesh (`original` for
 *                           `np_original`, `result` for `np_result`)}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh1>::%vertex_descriptor`
 *                    (`PolygonMesh2` for `np_result`) as key type and `%Point_3` as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, original)`, or `result` for `np_result`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * @throws std::invalid_argument when the two meshes do not have the same numbers of
 *         vertices, edges and faces (removed elements not counted).
 */
template <typename PolygonMesh1, typename PolygonMesh2, typename CGAL_NP_TEMPLATE_PARAMETERS_1,
          typename CGAL_NP_TEMPLATE_PARAMETERS_2>
Shape_change shape_change(const PolygonMesh1& original, const PolygonMesh2& result,
                          const CGAL_NP_CLASS_1& np_original = parameters::default_values(),
                          const CGAL_NP_CLASS_2& np_result = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  // The elements the ranges walk: num_vertices() and the like also count the
  // removed elements of a Surface_mesh not yet collected.
  const auto size = [](const auto& range) { return std::size_t(std::distance(range.begin(), range.end())); };
  if(size(vertices(original)) != size(vertices(result)) || size(faces(original)) != size(faces(result)) ||
     size(edges(original)) != size(edges(result)))
    throw std::invalid_argument("shape_change: the two meshes do not have the same connectivity");
  auto vpm_o = choose_parameter(get_parameter(np_original, internal_np::vertex_point),
                                get_const_property_map(vertex_point, original));
  auto vpm_r = choose_parameter(get_parameter(np_result, internal_np::vertex_point),
                                get_const_property_map(vertex_point, result));
  const internal::Discrete_geometry go = internal::discrete_geometry(original, vpm_o);
  const internal::Discrete_geometry gr = internal::discrete_geometry(result, vpm_r);

  Shape_change s;
  s.volume_change_percent = go.volume != 0 ? 100.0 * (gr.volume - go.volume) / std::abs(go.volume) : 0.0;

  std::size_t n_normal = 0, n_gauss = 0, n_mean = 0;
  for(std::size_t i = 0; i < go.vertex_normal.size(); ++i)
  {
    if(go.vertex_normal[i] != internal::Vec3() && gr.vertex_normal[i] != internal::Vec3())
      internal::accumulate(s.vertex_normal_degrees,
                           internal::degrees_per_radian * internal::angle_between(go.vertex_normal[i], gr.vertex_normal[i]),
                           n_normal);
    internal::accumulate(s.gaussian_curvature, std::abs(gr.gaussian_curvature[i] - go.gaussian_curvature[i]), n_gauss);
    internal::accumulate(s.mean_curvature, std::abs(gr.mean_curvature[i] - go.mean_curvature[i]), n_mean);
  }
  internal::finish(s.vertex_normal_degrees, n_normal);
  internal::finish(s.gaussian_curvature, n_gauss);
  internal::finish(s.mean_curvature, n_mean);

  std::size_t n_dihedral = 0;
  for(std::size_t i = 0; i < go.dihedral_angle.size(); ++i)
  {
    // Signed angles live on a circle: +179 and -179 degrees are 2 degrees apart.
    const double change = std::abs(gr.dihedral_angle[i] - go.dihedral_angle[i]);
    internal::accumulate(s.dihedral_angle_degrees,
                         internal::degrees_per_radian * (std::min)(change, 2 * M_PI - change), n_dihedral);
  }
  internal::finish(s.dihedral_angle_degrees, n_dihedral);

  std::size_t n_deviation = 0;
  const internal::Surface_distance surface(original, vpm_o);
  if(!surface.empty())
    for(auto v : vertices(result))
      if(halfedge(v, result) != boost::graph_traits<PolygonMesh2>::null_halfedge()) // isolated vertices are no surface
        internal::accumulate(s.deviation, surface.distance(internal::to_vec3(get(vpm_r, v))), n_deviation);
  internal::finish(s.deviation, n_deviation);

  std::size_t n_input_deviation = 0;
  const internal::Surface_distance result_surface(result, vpm_r);
  if(!result_surface.empty())
    for(auto v : vertices(original))
      if(halfedge(v, original) != boost::graph_traits<PolygonMesh1>::null_halfedge())
        internal::accumulate(s.input_deviation, result_surface.distance(internal::to_vec3(get(vpm_o, v))),
                             n_input_deviation);
  internal::finish(s.input_deviation, n_input_deviation);

  if(go.bounding_box_diagonal > 0)
  {
    s.relative_deviation.max = s.deviation.max / go.bounding_box_diagonal;
    s.relative_deviation.mean = s.deviation.mean / go.bounding_box_diagonal;
    s.relative_input_deviation.max = s.input_deviation.max / go.bounding_box_diagonal;
    s.relative_input_deviation.mean = s.input_deviation.mean / go.bounding_box_diagonal;
  }
  return s;
}

/*!
 * \ingroup PkgSurfaceMeshImprovementMeasures
 * A smooth height field `z = f(x, y)` with its derivatives, the analytic
 * surface of the paper's Section 5.2.
 */
struct Height_field
{
  std::function<double(double, double)> f, fx, fy, fxx, fxy, fyy;

  /// the cubic surface `z = 4x^3 + 6y^3` of the paper
  static Height_field cubic()
  {
    return {[](double x, double y) { return 4 * x * x * x + 6 * y * y * y; },
            [](double x, double) { return 12 * x * x; },
            [](double, double y) { return 18 * y * y; },
            [](double x, double) { return 24 * x; },
            [](double, double) { return 0.0; },
            [](double, double y) { return 36 * y; }};
  }

  /// the foot `(x, y)` of the closest point of the surface to `(px, py, pz)`.
  /// Newton's method on the squared distance, started from `(px, py)`, may stop
  /// at a far local minimum: its distance is an upper bound, within which a grid
  /// of feet is searched, the best of them refined by Newton again, and the
  /// nearest result kept.
  std::array<double, 2> closest_foot(double px, double py, double pz) const
  {
    auto squared_distance_at = [&](double x, double y) {
      const double dz = f(x, y) - pz;
      return (x - px) * (x - px) + (y - py) * (y - py) + dz * dz;
    };
    auto newton = [&](double x, double y) {
      for(int it = 0; it < 50; ++it)
      {
        const double r = f(x, y) - pz, gx = fx(x, y), gy = fy(x, y);
        const double g1 = (x - px) + r * gx, g2 = (y - py) + r * gy;
        const double h11 = 1 + gx * gx + r * fxx(x, y), h12 = gx * gy + r * fxy(x, y), h22 = 1 + gy * gy + r * fyy(x, y);
        const double det = h11 * h22 - h12 * h12;
        if(!(std::abs(det) > 1e-300)) break;
        const double dx = (h22 * g1 - h12 * g2) / det, dy = (h11 * g2 - h12 * g1) / det;
        x -= dx;
        y -= dy;
        if(std::abs(dx) + std::abs(dy) < 1e-15 * (1 + std::abs(x) + std::abs(y))) break;
      }
      return std::array<double, 2>{x, y};
    };
    std::array<double, 2> best = newton(px, py);
    const double bound = (std::min)(squared_distance_at(px, py), squared_distance_at(best[0], best[1]));
    if(bound > 0)
    {
      const double radius = std::sqrt(bound);
      double sx = px, sy = py, sd = squared_distance_at(px, py);
      const int n = 16;
      for(int i = -n; i <= n; ++i)
        for(int j = -n; j <= n; ++j)
        {
          const double x = px + radius * i / n, y = py + radius * j / n, d = squared_distance_at(x, y);
          if(d < sd)
          {
            sd = d;
            sx = x;
            sy = y;
          }
        }
      const std::array<double, 2> refined = newton(sx, sy);
      if(squared_distance_at(refined[0], refined[1]) < squared_distance_at(best[0], best[1])) best = refined;
      if(sd < squared_distance_at(best[0], best[1])) best = {sx, sy};
    }
    return best;
  }

  /// distance from `(px, py, pz)` to the surface
  double distance(double px, double py, double pz) const
  {
    const auto foot = closest_foot(px, py, pz);
    const double dx = foot[0] - px, dy = foot[1] - py, dz = f(foot[0], foot[1]) - pz;
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }

  /// unit normal at `(x, y)`, pointing to `+z`
  std::array<double, 3> normal(double x, double y) const
  {
    const double gx = fx(x, y), gy = fy(x, y), l = std::sqrt(1 + gx * gx + gy * gy);
    return {-gx / l, -gy / l, 1 / l};
  }

  /// Gaussian curvature at `(x, y)`
  double gaussian_curvature(double x, double y) const
  {
    const double gx = fx(x, y), gy = fy(x, y), w = 1 + gx * gx + gy * gy;
    return (fxx(x, y) * fyy(x, y) - fxy(x, y) * fxy(x, y)) / (w * w);
  }

  /// mean curvature at `(x, y)` with the sign convention of the discrete one of
  /// `shape_change()` for a mesh oriented counter-clockwise from `+z`:
  /// positive where the surface bends away from its normal (convex)
  double mean_curvature(double x, double y) const
  {
    const double gx = fx(x, y), gy = fy(x, y), w = 1 + gx * gx + gy * gy;
    return -((1 + gy * gy) * fxx(x, y) - 2 * gx * gy * fxy(x, y) + (1 + gx * gx) * fyy(x, y)) /
           (2 * std::pow(w, 1.5));
  }
};

/*!
 * \ingroup PkgSurfaceMeshImprovementMeasures
 * How far a mesh is from the analytic surface it samples (paper, Table 7).
 */
struct Height_field_comparison
{
  Change gaussian_curvature;     ///< |discrete - analytic| at interior vertices
  Change mean_curvature;         ///< |discrete - analytic| at interior vertices
  Change vertex_normal_degrees;  ///< angle between the vertex normal and the analytic normal
  Change deviation;              ///< `E`: distance of the vertices to the surface
};

/*!
 * \ingroup PkgSurfaceMeshImprovementMeasures
 * compares the vertices of `pmesh` (those on a face) with the height field `surface`: distance to
 * the surface (`E` of the paper), and the discrete normals and curvatures of
 * `shape_change()` against the analytic ones at the closest point of the surface.
 * The mesh must be oriented counter-clockwise seen from `+z`.
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor`
 *                    as key type and `%Point_3` as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Height_field_comparison compare_with_height_field(const PolygonMesh& pmesh, const Height_field& surface,
                                                  const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, pmesh));
  const internal::Discrete_geometry g = internal::discrete_geometry(pmesh, vpm);
  Height_field_comparison c;
  std::size_t n_e = 0, n_normal = 0, n_gauss = 0, n_mean = 0, i = 0;
  for(auto v : vertices(pmesh))
  {
    // An isolated vertex is no part of the surface (as in shape_change()).
    if(halfedge(v, pmesh) == boost::graph_traits<PolygonMesh>::null_halfedge())
    {
      ++i;
      continue;
    }
    const internal::Vec3 p = internal::to_vec3(get(vpm, v));
    const auto foot = surface.closest_foot(p.x, p.y, p.z);
    const internal::Vec3 q(foot[0], foot[1], surface.f(foot[0], foot[1]));
    internal::accumulate(c.deviation, internal::length(q - p), n_e);
    const auto n = surface.normal(foot[0], foot[1]);
    if(g.vertex_normal[i] != internal::Vec3())
      internal::accumulate(c.vertex_normal_degrees,
                           internal::degrees_per_radian *
                             internal::angle_between(g.vertex_normal[i], internal::Vec3(n[0], n[1], n[2])),
                           n_normal);
    internal::accumulate(c.gaussian_curvature,
                         std::abs(g.gaussian_curvature[i] - surface.gaussian_curvature(foot[0], foot[1])), n_gauss);
    internal::accumulate(c.mean_curvature, std::abs(g.mean_curvature[i] - surface.mean_curvature(foot[0], foot[1])),
                         n_mean);
    ++i;
  }
  internal::finish(c.deviation, n_e);
  internal::finish(c.vertex_normal_degrees, n_normal);
  internal::finish(c.gaussian_curvature, n_gauss);
  internal::finish(c.mean_curvature, n_mean);
  return c;
}

} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_MEASURES_H
