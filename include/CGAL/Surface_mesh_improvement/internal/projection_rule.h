// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_PROJECTION_RULE_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_PROJECTION_RULE_H

#include <CGAL/Surface_mesh_improvement/internal/mesh_access.h>
#include <CGAL/Surface_mesh_improvement/internal/surface_distance.h>
#include <CGAL/Surface_mesh_improvement/internal/tangent_plane.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <boost/container/small_vector.hpp>
#include <boost/graph/graph_traits.hpp>

#ifdef CGAL_EIGEN3_ENABLED
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>
#endif

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// Rule decorators that put the candidate of an inner position rule (TD) onto a
// surface built once per call from the input positions: the tangent plane of
// the input at the vertex, a jet fitted to its input 2-ring, or the input mesh
// itself. Each is a position rule like any other, and the data it reads is
// frozen before the first move, so it is safe to call concurrently; each also
// offers project(), which the engine applies to the other positions it tries
// (see Has_projection).

// What the decorator does at a vertex, decided once per call.
enum class Projection_kind : unsigned char
{
  NOT_PREPARED, // not a vertex the engine moves: the inner candidate as it is
  FLAT,         // the input 2-ring lies in one plane, to rounding: the candidate already does too
  FALLBACK,     // no usable surface: the inner candidate as it is
  PLANE,        // tangent plane of the input
  JET_2,        // jet of degree 2
  JET_3,        // jet of degree 3
  SURFACE       // the input mesh itself (closest point)
};

// Relative distance (to the radius of the neighbourhood) under which the input
// 2-ring of a vertex is taken to lie in its tangent plane. Such a neighbourhood
// is its own jet and its own tangent plane; leaving its candidates alone keeps a
// plane mesh bit-identical to plain TD instead of moving it by rounding errors.
constexpr double flat_neighbourhood_tolerance = 1e-12;

// A jet fit whose least-squares system is worse conditioned than this (after
// CGAL's preconditioning) is taken as ill-posed. The 2-rings of the test meshes
// stay below 1e5, steep parts of the cubic surface included.
constexpr double maximum_jet_condition_number = 1e10;

// A jet whose largest residual over its 2-ring is above this share of the
// radius R of the 2-ring is taken as not describing it. On a surface resolved
// by the mesh the residual of a cubic is of order k^3 R^4 (curvature k), far
// below (1e-3 R on the test sphere, less on the cubic surface); it reaches R
// where the 2-ring wraps around a tip or a thin limb (k R ~ 2 to 3). On a
// Loop-subdivided mannequin-devil.off, measured against the Loop limit
// surface, 0.02 put the vertices closest to it (0.01 and 0.05 were close
// behind, no threshold was clearly worse than plain TD in max deviation).
constexpr double maximum_jet_relative_residual = 0.02;

// The degree of the jets of `Projection::JET` (see trapezium_drawing()).
constexpr unsigned int jet_projection_degree = 3;

// Number of points a jet of degree `d` needs: its (d + 1)(d + 2) / 2 coefficients.
constexpr std::size_t jet_points_needed(unsigned int d) { return std::size_t(d + 1) * (d + 2) / 2; }

// The vertices the engine moves with a position rule (see moved_by_the_rule()),
// those of the range each once.
template <class VertexRange, class PolygonMesh, class VertexConstraintMap, class EdgeConstraintMap,
          class VertexIndexMap>
std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>
projection_vertices(const VertexRange& vertex_range, const PolygonMesh& pmesh, VertexConstraintMap is_constrained,
                    EdgeConstraintMap is_feature, VertexIndexMap vim)
{
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  std::vector<char> seen(index_bound(vertices(pmesh), vim), 0);
  std::vector<vertex_descriptor> result;
  for(vertex_descriptor v : vertex_range)
  {
    if(!moved_by_the_rule(v, pmesh, is_constrained, is_feature)) continue;
    char& s = seen[get(vim, v)];
    if(s) continue;
    s = 1;
    result.push_back(v);
  }
  return result;
}

// Appends to `out` the vertices of the faces around `v` that `out` does not hold yet.
template <class PolygonMesh, class Container>
void append_face_neighbours(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pmesh,
                            Container& out)
{
  for(auto h : CGAL::halfedges_around_target(halfedge(v, pmesh), pmesh))
  {
    if(CGAL::is_border(h, pmesh)) continue;
    for(auto g : CGAL::halfedges_around_face(h, pmesh))
    {
      const auto w = target(g, pmesh);
      if(std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
    }
  }
}

// The 2-ring of `v`: `v` first, then the vertices of the faces around it (its
// one-ring on a triangle mesh, the eight surrounding nodes on a regular quad
// mesh), then the vertices of the faces around those, each once.
// Returns the end of the one-ring in `out`.
template <class PolygonMesh, class Container>
std::size_t two_ring(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pmesh,
                     Container& out)
{
  out.clear();
  out.push_back(v);
  append_face_neighbours(v, pmesh, out);
  const std::size_t one_ring_end = out.size();
  for(std::size_t i = 1; i < one_ring_end; ++i) append_face_neighbours(out[i], pmesh, out);
  return one_ring_end;
}

// Whether all `points` lie in the plane through `p0` of unit normal `n`, to
// `flat_neighbourhood_tolerance` times the radius of the set around `p0`.
template <class PointRange>
bool is_flat_neighbourhood(const PointRange& points, const Vec3& p0, const Vec3& n)
{
  if(n == Vec3()) return false;
  double radius = 0, height = 0;
  for(const Vec3& p : points)
  {
    radius = (std::max)(radius, length(p - p0));
    height = (std::max)(height, std::abs(dot(p - p0, n)));
  }
  return height <= flat_neighbourhood_tolerance * radius;
}

// Runs `prepare(v, scratch)` for every vertex of `vs`, on all TBB threads when
// `parallel`; each thread gets its own `Scratch`.
template <class Scratch, class VertexList, class Prepare>
void prepare_all(const VertexList& vs, bool parallel, const Prepare& prepare)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vs.size(), 256), [&](const tbb::blocked_range<std::size_t>& r) {
      Scratch scratch;
      for(std::size_t i = r.begin(); i != r.end(); ++i) prepare(vs[i], scratch);
    });
    return;
  }
#endif
  (void)parallel;
  Scratch scratch;
  for(const auto& v : vs) prepare(v, scratch);
}

// The input vertex normal of `v` and its input 2-ring as points, `v` first.
template <class PolygonMesh, class VertexPointMap>
struct Input_neighbourhood
{
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  std::vector<vertex_descriptor> ring; // reused from vertex to vertex: no allocation after the first ones
  boost::container::small_vector<Vec3, 64> points;
  std::size_t one_ring_end = 0;
  Vec3 normal;

  void build(vertex_descriptor v, const PolygonMesh& pmesh, VertexPointMap vpm)
  {
    const Mesh_access<PolygonMesh, VertexPointMap> access(pmesh, vpm);
    normal = star_normal(v, access); // normalized sum of the input vector areas around v
    one_ring_end = two_ring(v, pmesh, ring);
    points.clear();
    for(vertex_descriptor w : ring) points.push_back(to_vec3(get(vpm, w)));
  }

  // Whether the input vertex normals of the 2-ring (see `star_normal()`) all
  // point to the same side of the plane of normal `n` (whose orientation does
  // not matter; null normals do not count). When they do not, the 2-ring wraps
  // around a part thinner than itself (a tip, a thin limb) and is no height
  // field over that plane: a jet cannot describe it. Vertex normals rather than
  // face normals, so that a single face folded in the input does not count.
  bool is_height_field_along(const Vec3& n, const PolygonMesh& pmesh, VertexPointMap vpm) const
  {
    const Mesh_access<PolygonMesh, VertexPointMap> access(pmesh, vpm);
    bool up = false, down = false;
    for(vertex_descriptor w : ring)
    {
      const double side = dot(star_normal(w, access), n);
      up = up || side > 0;
      down = down || side < 0;
    }
    return !(up && down);
  }
};

// TANGENT_PLANE: the displacement from the current position p0 to the inner
// candidate c, projected onto the tangent plane of the input at the vertex:
// c - n ((c - p0) . n), n the input vertex normal. Written so that a candidate
// already in the plane (c - p0 orthogonal to n exactly, as on a mesh of a plane
// z = const) is returned bit for bit.
template <class InnerRule, class VertexIndexMap>
class Tangent_plane_projection_rule
{
public:
  template <class PolygonMesh, class VertexPointMap, class VertexList>
  Tangent_plane_projection_rule(const InnerRule& inner, const PolygonMesh& pmesh, VertexPointMap vpm,
                                VertexIndexMap vim, const VertexList& vs, bool parallel)
    : inner_(inner), vim_(vim)
  {
    const std::size_t n = index_bound(vertices(pmesh), vim);
    normal_.assign(n, Vec3());
    kind_.assign(n, Projection_kind::NOT_PREPARED);
    using Scratch = Input_neighbourhood<PolygonMesh, VertexPointMap>;
    prepare_all<Scratch>(vs, parallel, [&](auto v, Scratch& s) {
      const std::size_t i = get(vim_, v);
      s.build(v, pmesh, vpm);
      if(s.normal == Vec3())
        kind_[i] = Projection_kind::FALLBACK; // no area around v: no plane
      else if(is_flat_neighbourhood(s.points, s.points[0], s.normal))
        kind_[i] = Projection_kind::FLAT;
      else
      {
        kind_[i] = Projection_kind::PLANE;
        normal_[i] = s.normal;
      }
    });
    fallbacks_ = std::size_t(std::count(kind_.begin(), kind_.end(), Projection_kind::FALLBACK));
  }

  template <class vertex_descriptor, class Compact>
  bool operator()(vertex_descriptor v, const Compact& mesh, Vec3& candidate) const
  {
    if(!inner_(v, mesh, candidate)) return false;
    const std::size_t i = get(vim_, v);
    if(i >= kind_.size() || kind_[i] != Projection_kind::PLANE) return true;
    const Vec3& n = normal_[i];
    candidate = candidate - n * dot(candidate - mesh.position(v), n);
    return true;
  }

  // `p`, a position tried at `v` from `from` (its position when the visit
  // began), moved along the input normal into the tangent plane through `from`:
  // the shortened steps stay there by themselves, but the untangling and
  // fallback centroids are built in the plane of the star's reference normals,
  // which is another plane.
  template <class vertex_descriptor, class Compact>
  void project(vertex_descriptor v, const Compact&, const Vec3& from, Vec3& p) const
  {
    const std::size_t i = get(vim_, v);
    if(i >= kind_.size() || kind_[i] != Projection_kind::PLANE) return;
    const Vec3& n = normal_[i];
    p = p - n * dot(p - from, n);
  }

  // Prepared vertices left without a plane (no face area around them).
  std::size_t number_of_fallbacks() const { return fallbacks_; }
  Projection_kind kind(std::size_t i) const { return kind_[i]; }

private:
  InnerRule inner_;
  VertexIndexMap vim_;
  std::vector<Vec3> normal_;          // by vertex index
  std::vector<Projection_kind> kind_; // by vertex index
  std::size_t fallbacks_ = 0;
};

// A jet in its Monge frame: z = J(x, y) over the plane (origin; d1, d2), z along n,
//   J = (k1 x^2 + k2 y^2) / 2 + (b0 x^3 + 3 b1 x^2 y + 3 b2 x y^2 + b3 y^3) / 6,
// the Monge form of CGAL::Monge_via_jet_fitting (b = 0 for degree 2).
struct Local_jet
{
  Vec3 origin, d1, d2, n;
  std::array<double, 6> c{}; // k1, k2, b0, b1, b2, b3

  double height(double x, double y) const
  {
    return 0.5 * (c[0] * x * x + c[1] * y * y) +
           (c[2] * x * x * x + 3 * c[3] * x * x * y + 3 * c[4] * x * y * y + c[5] * y * y * y) / 6.0;
  }

  // `p` moved along n onto the jet, from its (x, y) in the frame.
  Vec3 project(const Vec3& p) const
  {
    const Vec3 r = p - origin;
    return p + n * (height(dot(r, d1), dot(r, d2)) - dot(r, n));
  }
};

#ifdef CGAL_EIGEN3_ENABLED

// Fits a jet of degree `degree` (2 or 3; Monge form of the same degree) to
// `points`, the first of which is the vertex, and moves it along its normal to
// pass through the vertex; false when the fit is ill-posed: too few points, a
// non-finite frame or coefficient, a condition number above
// `maximum_jet_condition_number`, a Monge origin farther from the vertex than
// the farthest point (the fitted surface does not pass near the vertex), or a
// residual above `maximum_jet_relative_residual` times the radius of `points`.
template <class PointRange>
bool fit_local_jet(const PointRange& points, unsigned int degree, Local_jet& jet)
{
  using K = CGAL::Simple_cartesian<double>;
  using Fitting = CGAL::Monge_via_jet_fitting<K>;
  if(points.size() < jet_points_needed(degree)) return false;
  boost::container::small_vector<K::Point_3, 64> input;
  double radius = 0;
  for(const Vec3& p : points)
  {
    input.push_back(K::Point_3(p.x, p.y, p.z));
    radius = (std::max)(radius, length(p - points[0]));
  }
  if(!(radius > 0)) return false;
  Fitting fitting;
  const Fitting::Monge_form form = fitting(input.begin(), input.end(), degree, degree);
  const double condition = fitting.condition_number();
  if(!std::isfinite(condition) || !(condition <= maximum_jet_condition_number)) return false;
  jet.origin = to_vec3(form.origin());
  jet.d1 = vector_to_vec3(form.maximal_principal_direction());
  jet.d2 = vector_to_vec3(form.minimal_principal_direction());
  jet.n = vector_to_vec3(form.normal_direction());
  const std::vector<double> c = form.coefficients();
  if(c.size() < (degree >= 3 ? 6u : 2u)) return false;
  jet.c.fill(0.);
  for(std::size_t k = 0; k < (degree >= 3 ? 6u : 2u); ++k)
  {
    if(!std::isfinite(c[k])) return false;
    jet.c[k] = c[k];
  }
  if(!is_finite(jet.origin) || !is_finite(jet.d1) || !is_finite(jet.d2) || !is_finite(jet.n)) return false;
  if(!(std::abs(length(jet.n) - 1) < 1e-6) || !(length(jet.origin - points[0]) <= radius)) return false;
  // Through the vertex: the least-squares jet misses it by the part of the
  // higher-order terms its constant term absorbs (on a sphere of curvature k,
  // about k^3 R^4 / 48 over a 2-ring of radius R evenly covered: 2.6e-4 on the
  // test sphere, where it was all the error left, ten times less than TD's drift
  // but growing as R^4).
  // The input vertex is on the surface, so the jet is moved along its normal to
  // pass through it; its shape, and so its curvatures, stay those of the fit.
  const Vec3 r0 = points[0] - jet.origin;
  jet.origin = jet.origin + jet.n * (dot(r0, jet.n) - jet.height(dot(r0, jet.d1), dot(r0, jet.d2)));
  if(!is_finite(jet.origin)) return false;
  // A jet that misses its own points by a sizeable share of the 2-ring does not
  // describe it (a tip, a thin limb or a crease inside the 2-ring).
  double residual = 0;
  for(const Vec3& p : points)
  {
    const Vec3 r = p - jet.origin;
    residual = (std::max)(residual, std::abs(dot(r, jet.n) - jet.height(dot(r, jet.d1), dot(r, jet.d2))));
  }
  return residual <= maximum_jet_relative_residual * radius;
}

// JET: the inner candidate projected onto the jet fitted, once per call, to the
// input 2-ring of the vertex: expressed in the jet's Monge frame, given the
// jet's height at its (x, y), and brought back to world coordinates.
// Degree `degree` (3 by default); degree 2 when the 2-ring has fewer points than
// a degree-3 fit needs (10) or that fit is ill-posed; the inner candidate as it
// is when the degree-2 fit is ill-posed too (fewer than 6 points, degenerate,
// too large a residual). A jet is also refused when the 2-ring is no height
// field over its tangent plane (`is_height_field_along()`).
template <class InnerRule, class VertexIndexMap>
class Jet_projection_rule
{
public:
  template <class PolygonMesh, class VertexPointMap, class VertexList>
  Jet_projection_rule(const InnerRule& inner, const PolygonMesh& pmesh, VertexPointMap vpm, VertexIndexMap vim,
                      const VertexList& vs, bool parallel, unsigned int degree = jet_projection_degree)
    : inner_(inner), vim_(vim)
  {
    const std::size_t n = index_bound(vertices(pmesh), vim);
    jet_.assign(n, Local_jet());
    kind_.assign(n, Projection_kind::NOT_PREPARED);
    const Projection_kind wanted = degree >= 3 ? Projection_kind::JET_3 : Projection_kind::JET_2;
    using Scratch = Input_neighbourhood<PolygonMesh, VertexPointMap>;
    prepare_all<Scratch>(vs, parallel, [&](auto v, Scratch& s) {
      const std::size_t i = get(vim_, v);
      s.build(v, pmesh, vpm);
      if(is_flat_neighbourhood(s.points, s.points[0], s.normal))
        kind_[i] = Projection_kind::FLAT;
      else if(degree >= 3 && fit_local_jet(s.points, 3, jet_[i]) && s.is_height_field_along(jet_[i].n, pmesh, vpm))
        kind_[i] = Projection_kind::JET_3;
      else if(fit_local_jet(s.points, 2, jet_[i]) && s.is_height_field_along(jet_[i].n, pmesh, vpm))
        kind_[i] = Projection_kind::JET_2;
      else
        kind_[i] = Projection_kind::FALLBACK;
    });
    for(Projection_kind k : kind_)
    {
      fallbacks_ += k != Projection_kind::NOT_PREPARED && k != Projection_kind::FLAT && k != wanted;
      unprojected_ += k == Projection_kind::FALLBACK;
    }
  }

  template <class vertex_descriptor, class Compact>
  bool operator()(vertex_descriptor v, const Compact& mesh, Vec3& candidate) const
  {
    if(!inner_(v, mesh, candidate)) return false;
    project(v, mesh, mesh.position(v), candidate);
    return true;
  }

  // `p` onto the jet of `v` (when it has one): the engine asks this for the
  // other positions it tries at `v` (shortened and lengthened steps, the
  // centroid fallback), so that every move ends on the fitted surface.
  template <class vertex_descriptor, class Compact>
  void project(vertex_descriptor v, const Compact&, const Vec3& /*from*/, Vec3& p) const
  {
    const std::size_t i = get(vim_, v);
    if(i < kind_.size() && (kind_[i] == Projection_kind::JET_3 || kind_[i] == Projection_kind::JET_2))
      p = jet_[i].project(p);
  }

  // Prepared vertices that did not get a jet of the wanted degree: degree 2
  // instead of 3, or no jet at all.
  std::size_t number_of_fallbacks() const { return fallbacks_; }
  // Of those, the vertices with no jet at all.
  std::size_t number_of_unprojected() const { return unprojected_; }
  Projection_kind kind(std::size_t i) const { return kind_[i]; }
  const Local_jet& jet(std::size_t i) const { return jet_[i]; }

private:
  InnerRule inner_;
  VertexIndexMap vim_;
  std::vector<Local_jet> jet_;        // by vertex index
  std::vector<Projection_kind> kind_; // by vertex index
  std::size_t fallbacks_ = 0;
  std::size_t unprojected_ = 0;
};

#endif // CGAL_EIGEN3_ENABLED

// INPUT_SURFACE: the inner candidate moved to the closest point of the input
// mesh (its faces, fan-triangulated, frozen before the first move), as BDS
// keeps its vertices: the vertices then slide on the input facets and the
// shape of the input is kept exactly, to rounding. The candidate goes to the
// closest point of the vertex's input star while that lies inside the star,
// else to the closest point of the whole input (Surface_distance::
// closest_point_near()): with one descent of the AABB tree per query, the
// passes took about 15 times as long as plain TD's on the benchmark mesh. The engine asks project() for the other positions it tries
// too (see Has_projection). A vertex whose input 2-ring lies in one plane keeps
// the candidate, which lies in that plane already (flat_neighbourhood_tolerance).
template <class InnerRule, class VertexIndexMap>
class Input_surface_projection_rule
{
public:
  template <class PolygonMesh, class VertexPointMap, class FaceIndexMap, class VertexList>
  Input_surface_projection_rule(const InnerRule& inner, const PolygonMesh& pmesh, VertexPointMap vpm,
                                VertexIndexMap vim, FaceIndexMap fim, const VertexList& vs, bool parallel)
    : inner_(inner), vim_(vim), surface_(std::make_shared<const Surface_distance>(pmesh, vpm, fim))
  {
    const std::size_t n = index_bound(vertices(pmesh), vim);
    kind_.assign(n, Projection_kind::NOT_PREPARED);
    input_position_.assign(n, Vec3());
    using Scratch = Input_neighbourhood<PolygonMesh, VertexPointMap>;
    prepare_all<Scratch>(vs, parallel, [&](auto v, Scratch& s) {
      const std::size_t i = get(vim_, v);
      s.build(v, pmesh, vpm);
      input_position_[i] = s.points[0];
      kind_[i] = is_flat_neighbourhood(s.points, s.points[0], s.normal) ? Projection_kind::FLAT
                                                                         : Projection_kind::SURFACE;
    });
  }

  template <class vertex_descriptor, class Compact>
  bool operator()(vertex_descriptor v, const Compact& mesh, Vec3& candidate) const
  {
    if(!inner_(v, mesh, candidate)) return false;
    project(v, mesh, mesh.position(v), candidate);
    return true;
  }

  // The star of `v` is read from the engine's working copy, which numbers the
  // faces as the face index map does as long as the rule reads face corners
  // (see Reads_face_corners in node_movement_engine.h): this wrapper must not
  // state `reads_face_corners = false`.
  template <class vertex_descriptor, class Compact>
  void project(vertex_descriptor v, const Compact& mesh, const Vec3& /*from*/, Vec3& p) const
  {
    const std::size_t i = get(vim_, v);
    if(i >= kind_.size() || kind_[i] != Projection_kind::SURFACE) return;
    p = surface_->closest_point_near(p, input_position_[i], mesh.star(mesh.slot_of(v)));
  }

  Projection_kind kind(std::size_t i) const { return kind_[i]; }

private:
  InnerRule inner_;
  VertexIndexMap vim_;
  std::shared_ptr<const Surface_distance> surface_; // shared: the tree cannot be copied, the rule can
  std::vector<Projection_kind> kind_;               // by vertex index
  std::vector<Vec3> input_position_;                // by vertex index
};

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_PROJECTION_RULE_H
