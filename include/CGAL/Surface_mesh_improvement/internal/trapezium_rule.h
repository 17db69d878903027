// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_RULE_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_RULE_H

#include <CGAL/Surface_mesh_improvement/internal/compact_mesh.h>
#include <CGAL/Surface_mesh_improvement/internal/mesh_access.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <boost/container/small_vector.hpp>

#include <cstddef>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// The Trapezium Drawing position of p0 given its neighbours p_1..p_k
// (paper, Section 2). For each p_i, p_j is the neighbour making the widest
// angle with p_i at p0. The candidate p_0i slides from p0 parallel to the chord
// p_j p_i until it reaches the plane bisecting p_i p_j, which makes
// p_i p_0i p_j isosceles:
//   p_0i = p0 + ((p_m - p0) . u) u,  u = (p_i - p_j) / |p_i - p_j|,  p_m the midpoint.
// (The paper's printed formula divides by |p_j p_i| once more, which is not a
// length; this is its geometric definition.) The result is the mean of the p_0i.
// Moving along chords rather than towards the discrete surface is what keeps
// the node near the smooth surface the mesh approximates.
// With `partners` = 2 (issue 10), each p_i also gets a p_0i with its second
// widest partner, and the result is the mean of twice as many p_0i: where the
// widest partner is a neighbour along the same thin row of faces (a vertex
// between two contour lines), the second one pulls across the row.
// Returns false when no p_i has a usable partner.
template <class PointRange>
bool trapezium_position(const Vec3& p0, const PointRange& neighbours, Vec3& result, unsigned partners = 1)
{
  // Fixed-size scratch on the stack: no allocation, no initialisation; larger
  // rings (rare: valence above 32) take the same steps on the heap.
  constexpr std::size_t stack_size = 32;
  const std::size_t k = neighbours.size();
  double stack_scratch[5 * stack_size];
  std::vector<double> heap_scratch;
  double* scratch = stack_scratch;
  if(k > stack_size)
  {
    heap_scratch.resize(5 * k);
    scratch = heap_scratch.data();
  }
  double *dx = scratch, *dy = scratch + k, *dz = scratch + 2 * k, *best_cosine = scratch + 3 * k,
         *second_cosine = scratch + 4 * k;
  std::size_t stack_best[2 * stack_size];
  std::vector<std::size_t> heap_best;
  std::size_t* best = stack_best;
  if(k > stack_size)
  {
    heap_best.resize(2 * k);
    best = heap_best.data();
  }
  std::size_t* second = best + k; // the second widest partner, with `partners` = 2
  // Unit directions from p0, once: the widest angle is the smallest cosine.
  // An unusable neighbour (at p0) gets the null direction and no partner.
  for(std::size_t i = 0; i < k; ++i)
  {
    const Vec3 d = neighbours[i] - p0;
    const double l = length(d);
    const double inverse = l > 0 ? 1.0 / l : 0.;
    dx[i] = d.x * inverse;
    dy[i] = d.y * inverse;
    dz[i] = d.z * inverse;
    best_cosine[i] = second_cosine[i] = l > 0 ? 2. : -HUGE_VAL;
    best[i] = second[i] = k;
  }
  // Widest partner of each neighbour. The cosine is symmetric, so each pair is
  // measured once; both partners see their candidates in increasing index order,
  // so ties go to the first, as a row-by-row search would.
  for(std::size_t i = 0; i < k; ++i)
  {
    // -HUGE_VAL marks an unusable neighbour: no cosine reaches it, while two
    // opposite directions can give a cosine a rounding below -1.
    if(best_cosine[i] == -HUGE_VAL) continue;
    for(std::size_t j = i + 1; j < k; ++j)
    {
      if(best_cosine[j] == -HUGE_VAL) continue;
      const double cosine = dx[i] * dx[j] + dy[i] * dy[j] + dz[i] * dz[j];
      if(partners == 1)
      {
        if(cosine < best_cosine[i])
        {
          best_cosine[i] = cosine;
          best[i] = j;
        }
        if(cosine < best_cosine[j])
        {
          best_cosine[j] = cosine;
          best[j] = i;
        }
        continue;
      }
      // The two widest, ties to the first seen.
      const auto offer = [&](std::size_t to, std::size_t other) {
        if(cosine < best_cosine[to])
        {
          second_cosine[to] = best_cosine[to];
          second[to] = best[to];
          best_cosine[to] = cosine;
          best[to] = other;
        }
        else if(cosine < second_cosine[to])
        {
          second_cosine[to] = cosine;
          second[to] = other;
        }
      };
      offer(i, j);
      offer(j, i);
    }
  }
  Vec3 sum;
  std::size_t count = 0;
  const auto add_candidate = [&](std::size_t i, std::size_t j) {
    if(j == k) return;
    const Vec3 a = neighbours[i];
    const Vec3 b = neighbours[j];
    const Vec3 chord = a - b;
    const double chord_sq = squared_length(chord);
    if(!(chord_sq > 0)) return; // p_i and p_j coincide: no direction
    const Vec3 midpoint = (a + b) * 0.5;
    // p0 + u (u . (m - p0)) with u the unit chord, written without the square root.
    sum += p0 + chord * (dot(midpoint - p0, chord) / chord_sq);
    ++count;
  };
  for(std::size_t i = 0; i < k; ++i)
  {
    add_candidate(i, best[i]);
    if(partners == 2) add_candidate(i, second[i]);
  }
  if(count == 0) return false;
  result = sum * (1.0 / double(count));
  return true;
}

// Trapezium Drawing as a position rule of the node-movement engine. The
// neighbours are the vertices of the faces around p0: the one-ring of a
// triangle mesh, all surrounding nodes of a quad mesh (paper, Figure 5a).
//
// With `centroid_blend` w > 0 (issue 10) the candidate is moved the fraction w
// of the way to the centroid of the edge neighbours, taken in the tangent plane
// of the star (its mean reference normal). TD's targets make the faces
// isosceles; the centroid centres the ring on the vertex, and the vertex
// normal (the vector area of the ring polygon) moves less. The projection rules
// wrap this rule, so a blended candidate is projected like TD's own.
struct Trapezium_rule
{
  double centroid_blend = 0;
  unsigned widest_partners = 1; // 1: the paper's rule; 2: see trapezium_position()
  // It reads the ring's positions and the star normal, no face record (see Reads_face_corners).
  static constexpr bool reads_face_corners = false;

  template <class vertex_descriptor, class Compact>
  bool operator()(vertex_descriptor v, const Compact& mesh, Vec3& candidate) const
  {
    // The ring's positions are read in place, without a copy.
    struct Ring_points
    {
      const Compact& mesh;
      Index_span ring;
      std::size_t size() const { return ring.size(); }
      Vec3 operator[](std::size_t i) const { return mesh.point(ring[i]); }
    };
    const std::size_t slot = mesh.slot_of(v);
    const Vec3 p0 = mesh.position(v);
    if(!trapezium_position(p0, Ring_points{mesh, mesh.ring(slot)}, candidate, widest_partners)) return false;
    if(centroid_blend > 0)
    {
      // In the star's tangent plane, as the engine's centroid fallback takes it.
      Vec3 centroid;
      if(tangential_centroid_of(mesh, slot, p0, mesh.star_normal(slot), centroid))
        candidate = candidate * (1 - centroid_blend) + centroid * centroid_blend;
    }
    return true;
  }
};

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_RULE_H
