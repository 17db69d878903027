// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_ANGLE_BASED_RULE_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_ANGLE_BASED_RULE_H

#include <CGAL/Surface_mesh_improvement/internal/mesh_access.h>
#include <CGAL/Surface_mesh_improvement/internal/tangent_plane.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <boost/container/small_vector.hpp>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// How the candidates p0_i of the angle-based rule are averaged.
enum class Angle_weighting
{
  UNIFORM,              // Zhou and Shimada (2000): plain mean
  INVERSE_SQUARED_ANGLE // weighted angle-based smoothing: w_i = 1 / alpha_i^2, a stand-in for the
                        // weights of Surazhsky and Gotsman (2002), see weighted_angle_based_smoothing.h
};

// The angle at `corner` from the direction towards `first` to the direction
// towards `second`, turning counter-clockwise about the unit normal `n`, in
// [0, 2 pi): above pi when the corner is reflex. Both directions are assumed
// to lie in the plane of normal `n`. Returns a negative value when a direction is null.
inline double counter_clockwise_angle(const Vec3& corner, const Vec3& first, const Vec3& second, const Vec3& n)
{
  const Vec3 a = first - corner, b = second - corner;
  if(!(squared_length(a) > 0) || !(squared_length(b) > 0)) return -1;
  double angle = std::atan2(dot(cross(a, b), n), dot(a, b));
  if(angle < 0) angle += 6.283185307179586476925286766559; // 2 pi
  return angle;
}

// The angle-based position of p0 (Zhou and Shimada, "An Angle-Based Approach to
// Two-Dimensional Mesh Smoothing", IMR 2000) in the plane through p0 of unit
// normal `n`. `link` holds the neighbours p_1 .. p_k of p0 in counter-clockwise
// order about `n`, the faces being (p0, p_i, p_{i+1}); they are first projected
// onto the plane. For each p_i, alpha_i is the angle of the link polygon at p_i,
// from p_{i+1} to p_{i-1} counter-clockwise (the side p0 is on, above pi at a
// reflex corner), and the candidate p0_i is the point of its bisector at the
// distance |p0 p_i| from p_i: moving p0 there makes the two angles that the
// edge p_i p0 cuts alpha_i into equal. The result is the mean of the p0_i,
// weighted as `weighting` says. Corners with a null side, or p_i on p0, are
// skipped. Returns false when no candidate is left or `n` is null.
template <class PointRange>
bool angle_based_position(const Vec3& p0, const Vec3& n, const PointRange& link, Angle_weighting weighting,
                          Vec3& result)
{
  const std::size_t k = link.size();
  if(k < 3 || n == Vec3()) return false;
  boost::container::small_vector<Vec3, 16> flat;
  for(const Vec3& p : link) flat.push_back(project_to_plane(p, p0, n));

  Vec3 offset_sum; // sum of w_i (p0_i - p0): offsets keep precision far from the origin
  double weight_sum = 0;
  for(std::size_t i = 0; i < k; ++i)
  {
    const Vec3& pi = flat[i];
    const Vec3& next = flat[(i + 1) % k];
    const Vec3& previous = flat[(i + k - 1) % k];
    const double radius = length(p0 - pi);
    const double alpha = counter_clockwise_angle(pi, next, previous, n);
    if(!(radius > 0) || !(alpha > 0)) continue;
    const Vec3 e = normalized(next - pi);
    const Vec3 bisector = e * std::cos(alpha / 2) + cross(n, e) * std::sin(alpha / 2);
    const double w = weighting == Angle_weighting::UNIFORM ? 1.0 : 1.0 / (alpha * alpha);
    offset_sum += (pi - p0 + bisector * radius) * w;
    weight_sum += w;
  }
  if(!(weight_sum > 0)) return false;
  result = p0 + offset_sum * (1.0 / weight_sum);
  return true;
}

// Angle-based smoothing as a position rule of the node-movement engine. The
// link is the ordered one-ring of a triangle mesh; the plane is the tangent
// plane of `star_normal()`, from the current positions.
struct Angle_based_rule
{
  Angle_weighting weighting = Angle_weighting::UNIFORM;

  template <class vertex_descriptor, class Access>
  bool operator()(vertex_descriptor v, const Access& access, Vec3& candidate) const
  {
    boost::container::small_vector<vertex_descriptor, 16> ring;
    ordered_edge_neighbours(v, access.mesh(), ring);
    boost::container::small_vector<Vec3, 16> points;
    for(vertex_descriptor w : ring) points.push_back(access.position(w));
    return angle_based_position(access.position(v), star_normal(v, access), points, weighting, candidate);
  }
};

// Throws std::invalid_argument naming the first face around a vertex of
// `vertex_range` that the rule moves (moved_by_the_rule(), with the constraints
// of `np`) that is not a triangle: the angle-based rules are defined on
// triangle stars only. Called before the engine runs, so the mesh is left
// untouched.
template <class VertexRange, class PolygonMesh, class NamedParameters>
void check_triangle_stars(const VertexRange& vertex_range, PolygonMesh& pmesh, const NamedParameters& np,
                          const char* method)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using GT = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  auto is_constrained = choose_parameter(get_parameter(np, internal_np::vertex_is_constrained),
                                         Constant_property_map<vertex_descriptor, bool>(false));
  auto is_feature = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                                     Constant_property_map<typename GT::edge_descriptor, bool>(false));
  auto fim = CGAL::get_initialized_face_index_map(pmesh, np);
  for(vertex_descriptor v : vertex_range)
  {
    if(!moved_by_the_rule(v, pmesh, is_constrained, is_feature)) continue;
    for(auto f : CGAL::faces_around_target(halfedge(v, pmesh), pmesh))
    {
      const std::size_t d = CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh).size();
      if(d != 3)
        throw std::invalid_argument(std::string("Surface_mesh_improvement: face ") + std::to_string(get(fim, f)) +
                                    " has " + std::to_string(d) + " sides; " + method +
                                    " is defined for triangle meshes only");
    }
  }
}

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_ANGLE_BASED_RULE_H
