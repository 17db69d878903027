// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_SURFACE_DISTANCE_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_SURFACE_DISTANCE_H

#include <CGAL/Surface_mesh_improvement/internal/mesh_access.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <cstddef>
#include <mutex>
#include <vector>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// Where on a triangle its closest point to a query lies.
enum class Triangle_part : unsigned char { CORNER_A, CORNER_B, CORNER_C, SIDE_AB, SIDE_BC, SIDE_CA, INSIDE };

// The closest point of triangle (a, b, c) to `p`, and the part of the triangle
// it lies on: the query's projection onto the triangle's plane when it falls
// inside, else the closest point of the nearest side or corner (tested through
// the signs of the barycentric coordinates, corner regions first).
inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Triangle_part& part)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if(d1 <= 0 && d2 <= 0) return part = Triangle_part::CORNER_A, a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if(d3 >= 0 && d4 <= d3) return part = Triangle_part::CORNER_B, b;
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0 && d1 >= 0 && d3 <= 0) return part = Triangle_part::SIDE_AB, a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if(d6 >= 0 && d5 <= d6) return part = Triangle_part::CORNER_C, c;
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0 && d2 >= 0 && d6 <= 0) return part = Triangle_part::SIDE_CA, a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return part = Triangle_part::SIDE_BC, b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denominator = va + vb + vc;
  if(!(denominator > 0) || !std::isfinite(denominator)) return part = Triangle_part::CORNER_A, a; // degenerate
  part = Triangle_part::INSIDE;
  return a + ab * (vb / denominator) + ac * (vc / denominator);
}

// Closest points on a frozen copy of a polygon mesh: its faces, fan-triangulated,
// in a CGAL AABB tree. The copy is taken at construction, so the mesh may then move.
class Surface_distance
{
  using K = CGAL::Simple_cartesian<double>;
  using Triangle = K::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

public:
  template <class PolygonMesh, class VertexPointMap>
  Surface_distance(const PolygonMesh& pmesh, VertexPointMap vpm)
  {
    const Mesh_access<PolygonMesh, VertexPointMap> access(pmesh, vpm);
    Corner_list c;
    for(auto f : faces(pmesh))
    {
      access.corners(f, c);
      for(std::size_t i = 1; i + 1 < c.size(); ++i)
        triangles_.emplace_back(point(c[0]), point(c[i]), point(c[i + 1]));
    }
  }

  // Also records which triangles come from which face (by `fim`), for closest_point_near().
  template <class PolygonMesh, class VertexPointMap, class FaceIndexMap>
  Surface_distance(const PolygonMesh& pmesh, VertexPointMap vpm, FaceIndexMap fim) : Surface_distance(pmesh, vpm)
  {
    // The triangles of a face follow each other, faces in the order of faces(pmesh).
    first_triangle_.assign(index_bound(faces(pmesh), fim), 0);
    triangle_count_.assign(first_triangle_.size(), 0);
    std::size_t next = 0;
    for(auto f : faces(pmesh))
    {
      const std::size_t degree = halfedges_around_face(halfedge(f, pmesh), pmesh).size();
      const std::size_t i = std::size_t(get(fim, f));
      first_triangle_[i] = next;
      triangle_count_[i] = degree >= 3 ? degree - 2 : 0;
      next += triangle_count_[i];
    }
  }

  Surface_distance(const Surface_distance&) = delete; // the tree points into triangles_
  Surface_distance& operator=(const Surface_distance&) = delete;

  bool empty() const { return triangles_.empty(); }

  Vec3 closest_point(const Vec3& p) const
  {
    const K::Point_3 q = tree().closest_point(point(p));
    return {q.x(), q.y(), q.z()};
  }

  double distance(const Vec3& p) const { return length(closest_point(p) - p); }

  // The closest point to `p` of the input faces around a vertex (its input
  // star: `star`, by face index, needs the constructor with `fim`; `centre`,
  // the vertex's input position), as long as it lies inside the star: inside
  // one of its triangles, or on a side or corner through `centre`. When it
  // lies on the star's outline instead, `p` has left the star, and the
  // closest point of the whole input is returned. So a point that moves
  // within its star slides on the star's facets, even where another part of
  // the input (a neighbouring face tilted towards it, the far side of a thin
  // part) is closer; and a handful of triangles is read instead of a descent
  // of the tree for nearly every query.
  template <class FaceIndexRange>
  Vec3 closest_point_near(const Vec3& p, const Vec3& centre, const FaceIndexRange& star) const
  {
    double best = HUGE_VAL;
    Vec3 closest;
    bool inner = false;
    for(std::size_t f : star)
      for(std::size_t t = first_triangle_[f]; t < first_triangle_[f] + triangle_count_[f]; ++t)
      {
        const Triangle& tr = triangles_[t];
        const Vec3 a(tr[0].x(), tr[0].y(), tr[0].z()), b(tr[1].x(), tr[1].y(), tr[1].z()),
                   c(tr[2].x(), tr[2].y(), tr[2].z());
        Triangle_part part;
        const Vec3 q = closest_point_on_triangle(p, a, b, c, part);
        const double d = squared_length(q - p);
        if(!(d < best)) continue;
        best = d;
        closest = q;
        switch(part)
        {
          case Triangle_part::INSIDE: inner = true; break;
          case Triangle_part::CORNER_A: inner = a == centre; break;
          case Triangle_part::CORNER_B: inner = b == centre; break;
          case Triangle_part::CORNER_C: inner = c == centre; break;
          case Triangle_part::SIDE_AB: inner = a == centre || b == centre; break;
          case Triangle_part::SIDE_BC: inner = b == centre || c == centre; break;
          case Triangle_part::SIDE_CA: inner = c == centre || a == centre; break;
        }
      }
    return inner ? closest : closest_point(p);
  }

private:
  static K::Point_3 point(const Vec3& p) { return {p.x, p.y, p.z}; }

  // The tree is built at the first query that needs it (once, whatever the
  // number of threads asking): closest_point_near() seldom does. Deferring it
  // took the set-up of an input-surface TD call on the benchmark mesh (828,673
  // vertices) from 2.49 s to 1.63 s.
  const Tree& tree() const
  {
    std::call_once(tree_built_, [this] {
      tree_.insert(triangles_.begin(), triangles_.end());
      tree_.build();
      tree_.accelerate_distance_queries();
    });
    return tree_;
  }

  std::vector<Triangle> triangles_; // owned: the tree refers to them
  mutable std::once_flag tree_built_;
  mutable Tree tree_;
  std::vector<std::size_t> first_triangle_, triangle_count_; // by face index (constructor with fim)
};

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_SURFACE_DISTANCE_H
