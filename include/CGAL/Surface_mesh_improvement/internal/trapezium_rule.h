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
#include <limits>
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
  // Per neighbour: its position, its unit direction from p0, its candidate and
  // the cosines of its two widest partners.
  constexpr std::size_t stack_size = 32;
  constexpr std::size_t per_neighbour = 11;
  const std::size_t k = neighbours.size();
  double stack_scratch[per_neighbour * stack_size];
  std::uint32_t stack_partner[2 * stack_size];
  std::vector<double> heap_scratch;
  std::vector<std::uint32_t> heap_partner;
  double* scratch = stack_scratch;
  std::uint32_t* best = stack_partner;
  if(k > stack_size)
  {
    heap_scratch.resize(per_neighbour * k);
    heap_partner.resize(2 * k);
    scratch = heap_scratch.data();
    best = heap_partner.data();
  }
  double *px = scratch, *py = px + k, *pz = py + k, *dx = pz + k, *dy = dx + k, *dz = dy + k, *cx = dz + k,
         *cy = cx + k, *cz = cy + k, *best_cosine = cz + k, *second_cosine = best_cosine + k;
  std::uint32_t* second = best + k; // the second widest partner, with `partners` = 2
  const std::uint32_t none = std::uint32_t(k);
  // Unit directions from p0, once: the widest angle is the smallest cosine.
  // An unusable neighbour (at p0) gets a NaN direction: every comparison of a
  // cosine with it is false, so it has no partner and is nobody's, without a
  // test in the loops below (two opposite directions can give a cosine a
  // rounding below -1, so no finite sentinel would do).
  for(std::size_t i = 0; i < k; ++i)
  {
    const Vec3 q = neighbours[i];
    px[i] = q.x;
    py[i] = q.y;
    pz[i] = q.z;
    const Vec3 d = q - p0;
    const double l = length(d);
    const double inverse = l > 0 ? 1.0 / l : std::numeric_limits<double>::quiet_NaN();
    dx[i] = d.x * inverse;
    dy[i] = d.y * inverse;
    dz[i] = d.z * inverse;
    best_cosine[i] = second_cosine[i] = 2.;
    best[i] = second[i] = none;
  }
  // Widest partner of each neighbour. The cosine is symmetric, so each pair is
  // measured once; both partners see their candidates in increasing index order,
  // so ties go to the first, as a row-by-row search would. The updates are
  // selects rather than branches: which cosine wins is as good as random, so
  // a branch on it would often be mispredicted.
  for(std::size_t i = 0; i < k; ++i)
  {
    const double xi = dx[i], yi = dy[i], zi = dz[i];
    if(partners == 1)
    {
      double widest = best_cosine[i];
      std::uint32_t partner = best[i];
      for(std::size_t j = i + 1; j < k; ++j)
      {
        const double cosine = xi * dx[j] + yi * dy[j] + zi * dz[j];
        const bool for_i = cosine < widest, for_j = cosine < best_cosine[j];
        widest = for_i ? cosine : widest;
        partner = for_i ? std::uint32_t(j) : partner;
        best_cosine[j] = for_j ? cosine : best_cosine[j];
        best[j] = for_j ? std::uint32_t(i) : best[j];
      }
      best_cosine[i] = widest;
      best[i] = partner;
      continue;
    }
    for(std::size_t j = i + 1; j < k; ++j)
    {
      const double cosine = xi * dx[j] + yi * dy[j] + zi * dz[j];
      // The two widest, ties to the first seen.
      const auto offer = [&](std::size_t to, std::size_t other) {
        if(cosine < best_cosine[to])
        {
          second_cosine[to] = best_cosine[to];
          second[to] = best[to];
          best_cosine[to] = cosine;
          best[to] = std::uint32_t(other);
        }
        else if(cosine < second_cosine[to])
        {
          second_cosine[to] = cosine;
          second[to] = std::uint32_t(other);
        }
      };
      offer(i, j);
      offer(j, i);
    }
  }
  Vec3 sum;
  std::size_t count = 0;
  // p0 + u (u . (m - p0)) with u the unit chord p_j p_i and m its midpoint,
  // written without the square root; false when p_i and p_j coincide.
  const auto candidate = [&](std::size_t i, std::size_t j, Vec3& c) {
    const Vec3 a(px[i], py[i], pz[i]), b(px[j], py[j], pz[j]);
    const Vec3 chord = a - b;
    const double chord_sq = squared_length(chord);
    if(!(chord_sq > 0)) return false;
    const Vec3 midpoint = (a + b) * 0.5;
    c = p0 + chord * (dot(midpoint - p0, chord) / chord_sq);
    return true;
  };
  for(std::size_t i = 0; i < k; ++i)
  {
    const std::uint32_t j = best[i];
    if(j == none) continue;
    Vec3 c;
    if(j < i && best[j] == i && partners == 1)
    {
      // Mutual partners (the opposite corners of a regular ring) share their
      // candidate: the chord is negated exactly, and so is the step along it,
      // so it is the same to the bit, and only its sum is taken again.
      // NaN: the pair had no chord (or its candidate is NaN, and so is the sum already).
      if(std::isnan(cx[j])) continue;
      c = Vec3(cx[j], cy[j], cz[j]);
    }
    else if(!candidate(i, j, c))
    {
      cx[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    cx[i] = c.x;
    cy[i] = c.y;
    cz[i] = c.z;
    sum += c;
    ++count;
    if(partners == 2 && second[i] != none && candidate(i, second[i], c))
    {
      sum += c;
      ++count;
    }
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
    return at_slot(mesh.slot_of(v), mesh, candidate);
  }

  // The same, for the free vertex of `slot` (see Has_slot_rule in the engine).
  template <class Compact>
  bool at_slot(std::size_t slot, const Compact& mesh, Vec3& candidate) const
  {
    // The ring's positions are read in place, without a copy.
    struct Ring_points
    {
      const Compact& mesh;
      Index_span ring;
      std::size_t size() const { return ring.size(); }
      Vec3 operator[](std::size_t i) const { return mesh.point(ring[i]); }
    };
    return from_ring(slot, mesh, mesh.point(mesh.free_index(slot)), Ring_points{mesh, mesh.ring(slot)}, candidate);
  }

  // The same, from the positions of the vertex's patch, `patch[0]` the vertex
  // and `patch[1 + k]` its k-th ring vertex (see Has_patch_rule in the engine).
  template <class Compact>
  bool at_patch(std::size_t slot, const Compact& mesh, const Vec3* patch, Vec3& candidate) const
  {
    struct Patch_ring
    {
      const Vec3* ring;
      std::size_t n;
      std::size_t size() const { return n; }
      const Vec3& operator[](std::size_t i) const { return ring[i]; }
    };
    return from_ring(slot, mesh, patch[0], Patch_ring{patch + 1, mesh.ring(slot).size()}, candidate);
  }

private:
  template <class Compact, class PointRange>
  bool from_ring(std::size_t slot, const Compact& mesh, const Vec3& p0, const PointRange& ring, Vec3& candidate) const
  {
    if(!trapezium_position(p0, ring, candidate, widest_partners)) return false;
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
