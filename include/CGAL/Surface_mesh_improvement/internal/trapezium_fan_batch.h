// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_FAN_BATCH_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_FAN_BATCH_H

#include <CGAL/Surface_mesh_improvement/internal/trapezium_rule.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

// Define CGAL_SURFACE_MESH_IMPROVEMENT_NO_BATCHED_VISITS to visit one by one only.
#if(defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && \
  !defined(CGAL_SURFACE_MESH_IMPROVEMENT_NO_BATCHED_VISITS)
#define CGAL_SMI_FAN_BATCH_AVX2 1
#include <immintrin.h>
#endif

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// Four TD visits at once (issue 6): the default call of trapezium_drawing()
// spends most of its passes in the TD rule and the quality check of vertices
// whose star is a closed fan of triangles, and most of those have the same
// valence. The vertices of one colour class of a tile share no face and
// none is in another's ring (see Visit_schedule), so visiting them in any
// order, or together, gives the same result; four of one valence are visited
// here in the four lanes of AVX2 registers (fewer, at the end of a class).
//
// Each lane repeats the one-by-one visit to the bit: the same operations in
// the same order (trapezium_position(), triangle_signed_quality(), the strict
// acceptance of the engine), with IEEE operations that round as the scalar
// ones do; selects stand for the branches. Two things differ in how, not in
// what: a pair of mutual partners computes its candidate twice rather than
// sharing it (the two are the same to the bit, see trapezium_position()),
// and every face of the star is measured rather than stopping at the first
// that fails (the decision does not depend on the order). A build that lets
// the compiler contract products and sums into fused operations (-mfma with
// GCC's default -ffp-contract=fast) may round the two paths apart in the last
// bits; the results are then still the same for every thread count.

// The most valence a batch takes: a FAN star (see Compact_mesh::Star_layout).
constexpr std::size_t fan_batch_max_valence = 16;
constexpr std::size_t fan_batch_lanes = 4;

// What a lane's visit did: moved, refused, no candidate, or left to the
// one-by-one visit (a star that already holds a non-positive face, which the
// engine may untangle).
enum Fan_visit_outcome : int
{
  FAN_VISIT_MOVED = 1,
  FAN_VISIT_REFUSED = -1,
  FAN_VISIT_NO_CANDIDATE = 0,
  FAN_VISIT_ONE_BY_ONE = 2
};

// Whether this build and this processor can visit fans in batches.
inline bool fan_batches_available()
{
#ifdef CGAL_SMI_FAN_BATCH_AVX2
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
#else
  return false;
#endif
}

// The valence of the free vertex of `slot` if a batch can visit it (a closed
// fan of at most fan_batch_max_valence triangles, not on a curve), else 0.
template <class Compact>
std::size_t fan_batch_valence(const Compact& cm, std::size_t slot)
{
  if(cm.on_curve(slot) || !cm.has_star_places(slot)) return 0;
  const typename Compact::Star_places places = cm.star_places(slot);
  const std::size_t k = cm.ring(slot).size();
  if(places.stored != nullptr || places.fan_size != k || k < 3 || k > fan_batch_max_valence) return 0;
  return k;
}

#ifdef CGAL_SMI_FAN_BATCH_AVX2

// Lane-by-lane helpers of the batch, in the order of vec3.h where it matters.
namespace fan_batch {
#define CGAL_SMI_AVX2_HELPER __attribute__((target("avx2"), always_inline)) inline
CGAL_SMI_AVX2_HELPER __m256d load(const double* a) { return _mm256_load_pd(a); }
// The x, y and z of the four lanes' vectors `v` into to[0], to[1] and to[2], a register each.
CGAL_SMI_AVX2_HELPER void store_by_coordinate(double (*to)[4], const Vec3* v)
{
  _mm256_store_pd(to[0], _mm256_set_pd(v[3].x, v[2].x, v[1].x, v[0].x));
  _mm256_store_pd(to[1], _mm256_set_pd(v[3].y, v[2].y, v[1].y, v[0].y));
  _mm256_store_pd(to[2], _mm256_set_pd(v[3].z, v[2].z, v[1].z, v[0].z));
}
CGAL_SMI_AVX2_HELPER __m256d add(__m256d a, __m256d b) { return _mm256_add_pd(a, b); }
CGAL_SMI_AVX2_HELPER __m256d sub(__m256d a, __m256d b) { return _mm256_sub_pd(a, b); }
CGAL_SMI_AVX2_HELPER __m256d mul(__m256d a, __m256d b) { return _mm256_mul_pd(a, b); }
CGAL_SMI_AVX2_HELPER __m256d less(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
CGAL_SMI_AVX2_HELPER __m256d greater(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
// m ? b : a, lane by lane
CGAL_SMI_AVX2_HELPER __m256d select(__m256d a, __m256d b, __m256d m) { return _mm256_blendv_pd(a, b, m); }
// a.b as dot() takes it: (ax bx + ay by) + az bz
CGAL_SMI_AVX2_HELPER __m256d dot3(__m256d ax, __m256d ay, __m256d az, __m256d bx, __m256d by, __m256d bz)
{
  return add(add(mul(ax, bx), mul(ay, by)), mul(az, bz));
}
// Neither infinite nor NaN.
CGAL_SMI_AVX2_HELPER __m256d finite(__m256d a)
{
  const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7FFFFFFFFFFFFFFFLL));
  return less(_mm256_and_pd(a, abs_mask), _mm256_set1_pd(HUGE_VAL));
}
#undef CGAL_SMI_AVX2_HELPER
} // namespace fan_batch

// Visits the free vertices of `slots` (`vertices` of them, 1 to fan_batch_lanes,
// of valence `k`, pairwise apart as in one colour class) with TD and the
// strict quality check; `reference` and `quality` are the engine's reference
// normals and quality cache by face number. A moved vertex has its point and
// its star's qualities written; `outcome` receives a Fan_visit_outcome for
// each of them. The lanes beyond `vertices` repeat the first
// vertex and write nothing.
template <class Compact>
__attribute__((target("avx2"))) void visit_trapezium_fans(Compact& cm, const std::uint32_t* slots, std::size_t vertices,
                                                            std::size_t k, const Vec3f* reference, double* quality,
                                                            int* outcome, double positive_margin)
{
  using namespace fan_batch;
  constexpr std::size_t L = fan_batch_lanes;
  constexpr std::size_t K_max = fan_batch_max_valence;
  // The patch of each lane, place by place (0: the vertex, 1 + i: ring entry i),
  // coordinate by coordinate, lane by lane: one register per place and coordinate.
  alignas(32) double P[K_max + 1][3][L];
  alignas(32) double N[K_max][3][L]; // the reference normal of each star face
  alignas(32) double Q[K_max][L];    // the cached quality of each star face
  std::uint32_t self[L], rotations[L];
  const std::uint32_t* ring[L];
  const std::uint32_t* star[L];
  for(std::size_t l = 0; l < L; ++l)
  {
    const std::uint32_t slot = slots[l < vertices ? l : 0];
    self[l] = cm.free_index(slot);
    ring[l] = cm.ring(slot).begin();
    star[l] = cm.star(slot).begin();
    rotations[l] = cm.star_places(slot).rotations;
  }
  // Place by place, the four lanes' values go into a register each, then
  // into the arrays: written lane by lane, each vector read of the arrays
  // waited for four stores that it could not take its value from (issue 6:
  // `perf` put about a quarter of the batch on these first loads; a call
  // took about 3 % less at 828,673 vertices with the registers).
  {
    Vec3 v[L];
    for(std::size_t l = 0; l < L; ++l) v[l] = cm.point(self[l]);
    store_by_coordinate(P[0], v);
    for(std::size_t i = 0; i < k; ++i)
    {
      for(std::size_t l = 0; l < L; ++l) v[l] = cm.point(ring[l][i]);
      store_by_coordinate(P[i + 1], v);
    }
    for(std::size_t j = 0; j < k; ++j)
    {
      for(std::size_t l = 0; l < L; ++l) v[l] = Vec3(reference[star[l][j]]);
      store_by_coordinate(N[j], v);
      _mm256_store_pd(Q[j], _mm256_set_pd(quality[star[3][j]], quality[star[2][j]], quality[star[1][j]],
                                          quality[star[0][j]]));
    }
  }

  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), half = _mm256_set1_pd(0.5);
  const __m256d infinity = _mm256_set1_pd(HUGE_VAL);

  // --- trapezium_position(), lane by lane ---
  const __m256d p0x = load(P[0][0]), p0y = load(P[0][1]), p0z = load(P[0][2]);
  __m256d dx[K_max], dy[K_max], dz[K_max], best_cosine[K_max], best[K_max];
  const __m256d none = _mm256_set1_pd(double(k));
  for(std::size_t i = 0; i < k; ++i)
  {
    const __m256d ex = sub(load(P[i + 1][0]), p0x), ey = sub(load(P[i + 1][1]), p0y), ez = sub(load(P[i + 1][2]), p0z);
    const __m256d l = _mm256_sqrt_pd(dot3(ex, ey, ez, ex, ey, ez));
    const __m256d inverse = select(_mm256_set1_pd(std::nan("")), _mm256_div_pd(one, l), greater(l, zero));
    dx[i] = mul(ex, inverse);
    dy[i] = mul(ey, inverse);
    dz[i] = mul(ez, inverse);
    best_cosine[i] = _mm256_set1_pd(2.);
    best[i] = none;
  }
  for(std::size_t i = 0; i < k; ++i)
  {
    __m256d widest = best_cosine[i], partner = best[i];
    const __m256d at_i = _mm256_set1_pd(double(i));
    for(std::size_t j = i + 1; j < k; ++j)
    {
      const __m256d cosine = dot3(dx[i], dy[i], dz[i], dx[j], dy[j], dz[j]);
      const __m256d for_i = less(cosine, widest), for_j = less(cosine, best_cosine[j]);
      widest = select(widest, cosine, for_i);
      partner = select(partner, _mm256_set1_pd(double(j)), for_i);
      best_cosine[j] = select(best_cosine[j], cosine, for_j);
      best[j] = select(best[j], at_i, for_j);
    }
    best_cosine[i] = widest;
    best[i] = partner;
  }
  __m256d sx = zero, sy = zero, sz = zero, count = zero;
  const __m128i lane = _mm_set_epi32(3, 2, 1, 0);
  for(std::size_t i = 0; i < k; ++i)
  {
    const __m256d has = _mm256_cmp_pd(best[i], none, _CMP_NEQ_OQ);
    // The partner's place, 1 + j, as an index into P (place * 3 * L + coordinate * L + lane).
    const __m256d place = select(one, add(best[i], one), has);
    const __m128i at = _mm_add_epi32(_mm_mullo_epi32(_mm256_cvttpd_epi32(place), _mm_set1_epi32(int(3 * L))), lane);
    const __m256d bx = _mm256_i32gather_pd(&P[0][0][0], at, 8), by = _mm256_i32gather_pd(&P[0][1][0], at, 8),
                  bz = _mm256_i32gather_pd(&P[0][2][0], at, 8);
    const __m256d ax = load(P[i + 1][0]), ay = load(P[i + 1][1]), az = load(P[i + 1][2]);
    const __m256d chx = sub(ax, bx), chy = sub(ay, by), chz = sub(az, bz);
    const __m256d chord_sq = dot3(chx, chy, chz, chx, chy, chz);
    const __m256d ok = _mm256_and_pd(has, greater(chord_sq, zero));
    const __m256d mx = mul(add(ax, bx), half), my = mul(add(ay, by), half), mz = mul(add(az, bz), half);
    const __m256d t = _mm256_div_pd(dot3(sub(mx, p0x), sub(my, p0y), sub(mz, p0z), chx, chy, chz), chord_sq);
    sx = select(sx, add(sx, add(p0x, mul(chx, t))), ok);
    sy = select(sy, add(sy, add(p0y, mul(chy, t))), ok);
    sz = select(sz, add(sz, add(p0z, mul(chz, t))), ok);
    count = select(count, add(count, one), ok);
  }
  const __m256d inverse_count = _mm256_div_pd(one, count);
  const __m256d cx = mul(sx, inverse_count), cy = mul(sy, inverse_count), cz = mul(sz, inverse_count);
  // A candidate: one at least, finite, and not where the vertex is.
  const __m256d same = _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(cx, p0x, _CMP_EQ_OQ), _mm256_cmp_pd(cy, p0y, _CMP_EQ_OQ)),
                                     _mm256_cmp_pd(cz, p0z, _CMP_EQ_OQ));
  const __m256d moves = _mm256_andnot_pd(
    same, _mm256_and_pd(greater(count, zero), _mm256_and_pd(finite(cx), _mm256_and_pd(finite(cy), finite(cz)))));

  // --- the strict quality check ---
  __m256d least = infinity;
  for(std::size_t j = 0; j < k; ++j) least = _mm256_min_pd(load(Q[j]), least); // q < least ? q : least
  const __m256d checked = greater(least, zero); // else the one-by-one visit (untangling)
  const double K4 = 4. * std::sqrt(3.);
  const __m256d k4 = _mm256_set1_pd(K4), margin = _mm256_set1_pd(positive_margin);
  __m256d passes = _mm256_and_pd(moves, checked);
  alignas(32) double after[K_max][L];
  for(std::size_t j = 0; j < k; ++j)
  {
    const std::array<std::uint8_t, 2> p = Compact::fan_places(j, k);
    const __m256d v1x = load(P[p[0]][0]), v1y = load(P[p[0]][1]), v1z = load(P[p[0]][2]);
    const __m256d v2x = load(P[p[1]][0]), v2y = load(P[p[1]][1]), v2z = load(P[p[1]][2]);
    // Where the vertex stands among the face's corners (see Star_places).
    const __m256d at = _mm256_set_pd(double((rotations[3] >> (2 * j)) & 3u), double((rotations[2] >> (2 * j)) & 3u),
                                     double((rotations[1] >> (2 * j)) & 3u), double((rotations[0] >> (2 * j)) & 3u));
    const __m256d m0 = _mm256_cmp_pd(at, zero, _CMP_EQ_OQ), m1 = _mm256_cmp_pd(at, one, _CMP_EQ_OQ);
    // Corners a, b, c: at 0 (vertex, p0, p1), at 1 (p1, vertex, p0), at 2 (p0, p1, vertex).
    const __m256d ax = select(select(v1x, v2x, m1), cx, m0), ay = select(select(v1y, v2y, m1), cy, m0),
                  az = select(select(v1z, v2z, m1), cz, m0);
    const __m256d bx = select(select(v2x, cx, m1), v1x, m0), by = select(select(v2y, cy, m1), v1y, m0),
                  bz = select(select(v2z, cz, m1), v1z, m0);
    const __m256d qx = select(select(cx, v1x, m1), v2x, m0), qy = select(select(cy, v1y, m1), v2y, m0),
                  qz = select(select(cz, v1z, m1), v2z, m0);
    // triangle_signed_quality(a, b, c, n)
    const __m256d ux = sub(bx, ax), uy = sub(by, ay), uz = sub(bz, az);
    const __m256d cbx = sub(qx, bx), cby = sub(qy, by), cbz = sub(qz, bz);
    const __m256d acx = sub(ax, qx), acy = sub(ay, qy), acz = sub(az, qz);
    const __m256d sum_sq = add(add(dot3(ux, uy, uz, ux, uy, uz), dot3(cbx, cby, cbz, cbx, cby, cbz)),
                               dot3(acx, acy, acz, acx, acy, acz));
    const __m256d wx = sub(qx, ax), wy = sub(qy, ay), wz = sub(qz, az);
    const __m256d nx = sub(mul(uy, wz), mul(uz, wy)), ny = sub(mul(uz, wx), mul(ux, wz)),
                  nz = sub(mul(ux, wy), mul(uy, wx));
    const __m256d area = mul(half, dot3(nx, ny, nz, load(N[j][0]), load(N[j][1]), load(N[j][2])));
    const __m256d ratio = _mm256_div_pd(mul(k4, area), sum_sq);
    const __m256d q = select(zero, ratio, _mm256_and_pd(greater(sum_sq, zero), finite(ratio)));
    _mm256_store_pd(after[j], q);
    // A positive face stays above its own quality or the margin, whichever is less,
    // and every face rises above the star's old minimum.
    const __m256d old_q = load(Q[j]);
    const __m256d bar = _mm256_min_pd(margin, old_q); // std::min(old_q, margin)
    const __m256d falls = _mm256_andnot_pd(greater(q, bar), greater(old_q, zero));
    passes = _mm256_andnot_pd(_mm256_or_pd(falls, _mm256_cmp_pd(q, least, _CMP_NGT_UQ)), passes);
  }
  alignas(32) double candidate[3][L];
  _mm256_store_pd(candidate[0], cx);
  _mm256_store_pd(candidate[1], cy);
  _mm256_store_pd(candidate[2], cz);
  const int moves_mask = _mm256_movemask_pd(moves), checked_mask = _mm256_movemask_pd(checked),
            passes_mask = _mm256_movemask_pd(passes);
  for(std::size_t l = 0; l < vertices; ++l)
  {
    const int bit = 1 << l;
    if(!(moves_mask & bit))
      outcome[l] = FAN_VISIT_NO_CANDIDATE;
    else if(!(checked_mask & bit))
      outcome[l] = FAN_VISIT_ONE_BY_ONE;
    else if(!(passes_mask & bit))
      outcome[l] = FAN_VISIT_REFUSED;
    else
    {
      outcome[l] = FAN_VISIT_MOVED;
      cm.set_point(self[l], Vec3(candidate[0][l], candidate[1][l], candidate[2][l]));
      for(std::size_t j = 0; j < k; ++j) quality[star[l][j]] = after[j][l];
    }
  }
}

#endif // CGAL_SMI_FAN_BATCH_AVX2

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_FAN_BATCH_H
