// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_MESH_ACCESS_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_MESH_ACCESS_H

#include <CGAL/Surface_mesh_improvement/internal/signed_quality_kernels.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <boost/container/small_vector.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

using Corner_list = boost::container::small_vector<Vec3, 4>;

// Whether the engine moves `v` with the smoother's position rule: `v` is on a
// face, not constrained, not on the border, and on no feature edge. (A vertex
// on feature edges slides along its curve, or stays; a border vertex stays or
// slides along the border: neither asks the rule. See move_nodes().) The
// checks and preparations a rule needs before the engine runs, the triangle
// stars of the angle-based rules and the fits of the projections, are made
// for these vertices only.
template <class PolygonMesh, class VertexConstraintMap, class EdgeConstraintMap>
bool moved_by_the_rule(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pmesh,
                       VertexConstraintMap is_constrained, EdgeConstraintMap is_feature)
{
  if(halfedge(v, pmesh) == boost::graph_traits<PolygonMesh>::null_halfedge()) return false;
  if(get(is_constrained, v) || CGAL::is_border(v, pmesh)) return false;
  for(auto h : CGAL::halfedges_around_target(halfedge(v, pmesh), pmesh))
    if(get(is_feature, edge(h, pmesh))) return false;
  return true;
}

// Read access to the geometry of a face graph in double precision, the one
// place where the algorithms touch the point map.
template <class PolygonMesh, class VertexPointMap>
class Mesh_access
{
public:
  using GT = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;

  Mesh_access(const PolygonMesh& pmesh, VertexPointMap vpm) : pmesh_(pmesh), vpm_(vpm) {}

  const PolygonMesh& mesh() const { return pmesh_; }
  VertexPointMap point_map() const { return vpm_; }

  Vec3 position(vertex_descriptor v) const { return to_vec3(get(vpm_, v)); }

  std::size_t degree(face_descriptor f) const
  {
    return static_cast<std::size_t>(CGAL::halfedges_around_face(halfedge(f, pmesh_), pmesh_).size());
  }

  void corners(face_descriptor f, Corner_list& out) const
  {
    out.clear();
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pmesh_), pmesh_))
      out.push_back(position(target(h, pmesh_)));
  }

  // Twice the vector area of the face (Newell's formula): its direction is the
  // face normal, also for non-planar quads.
  Vec3 vector_area(face_descriptor f) const
  {
    Corner_list c;
    corners(f, c);
    Vec3 n;
    for(std::size_t i = 0; i < c.size(); ++i)
      n += cross(c[i], c[(i + 1) % c.size()]);
    return n;
  }

  // Signed quality of a face along the reference direction `n` (unit vector).
  // Faces of degree 3 and 4 only: callers check the degrees up front with
  // `check_face_degrees()`, so no mesh is left half processed.
  double signed_quality(face_descriptor f, const Vec3& n) const
  {
    Corner_list c;
    corners(f, c);
    if(c.size() == 3) return triangle_signed_quality(c[0], c[1], c[2], n);
    return quad_signed_quality(c[0], c[1], c[2], c[3], n);
  }

private:
  const PolygonMesh& pmesh_;
  VertexPointMap vpm_;
};

// One past the largest index of `range` under `index_map`: the size of a vector
// indexed by it (a Surface_mesh with removed elements has gaps in its indices).
template <class Range, class IndexMap>
std::size_t index_bound(const Range& range, IndexMap index_map)
{
  std::size_t bound = 0;
  for(auto x : range) bound = (std::max)(bound, static_cast<std::size_t>(get(index_map, x)) + 1);
  return bound;
}

// Throws std::invalid_argument naming the first face that is neither a triangle
// nor a quad: the signed quality, and so the quality check, is defined for those only.
template <class PolygonMesh, class FaceRange, class FaceIndexMap>
void check_face_degrees(const FaceRange& face_range, const PolygonMesh& pmesh, FaceIndexMap fim)
{
  for(auto f : face_range)
  {
    const std::size_t d = CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh).size();
    if(d != 3 && d != 4)
      throw std::invalid_argument("Surface_mesh_improvement: face " + std::to_string(get(fim, f)) + " has " +
                                  std::to_string(d) +
                                  " sides; only triangles and quadrilaterals have a signed quality");
  }
}

// The faces around `v` (border "faces" skipped), in circulation order.
template <class PolygonMesh, class OutputContainer>
void star_faces(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pmesh,
                OutputContainer& out)
{
  out.clear();
  const auto h = halfedge(v, pmesh);
  if(h == boost::graph_traits<PolygonMesh>::null_halfedge()) return;
  for(auto f : CGAL::faces_around_target(h, pmesh))
    if(f != boost::graph_traits<PolygonMesh>::null_face()) out.push_back(f);
}

// The vertices of the faces around `v`, `v` excluded, each once: the one-ring
// for triangles, the eight surrounding nodes of a regular quad vertex (paper, Figure 5a).
template <class PolygonMesh, class OutputContainer>
void face_neighbours(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pmesh,
                     OutputContainer& out)
{
  out.clear();
  const auto h0 = halfedge(v, pmesh);
  if(h0 == boost::graph_traits<PolygonMesh>::null_halfedge()) return;
  for(auto h : CGAL::halfedges_around_target(h0, pmesh))
  {
    if(is_border(h, pmesh)) continue;
    for(auto g : CGAL::halfedges_around_face(h, pmesh))
    {
      const auto w = target(g, pmesh);
      if(w != v && std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
    }
  }
}

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_MESH_ACCESS_H
