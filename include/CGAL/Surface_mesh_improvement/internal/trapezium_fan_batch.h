// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_FAN_BATCH_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_FAN_BATCH_H

#include <CGAL/Surface_mesh_improvement/internal/trapezium_rule.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/assertions.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

// Define CGAL_SURFACE_MESH_IMPROVEMENT_NO_BATCHED_VISITS to visit one by one
// only, CGAL_SURFACE_MESH_IMPROVEMENT_NO_AVX512 to keep to four lanes (AVX2)
// on a processor with AVX-512.
#if(defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && \
  !defined(CGAL_SURFACE_MESH_IMPROVEMENT_NO_BATCHED_VISITS)
#define CGAL_SMI_FAN_BATCH_AVX2 1
#if !defined(CGAL_SURFACE_MESH_IMPROVEMENT_NO_AVX512)
#define CGAL_SMI_FAN_BATCH_AVX512 1
#endif
#include <immintrin.h>
#endif

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// Four or eight TD visits at once (issue 6): the default call of
// trapezium_drawing() spends most of its passes in the TD rule and the
// quality check of vertices whose star is a closed fan of triangles, and most
// of those have the same valence. The vertices of one colour class of a tile
// share no face and none is in another's ring (see Visit_schedule), so
// visiting them in any order, or together, gives the same result; vertices of
// one valence are visited here in the lanes of the vector registers: four
// with AVX2, eight with AVX-512 where the processor has it (fewer, at the end
// of a class).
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
// bits; the results are then still the same for every thread count. (The
// AVX-512 lanes take their products and sums through the intrinsics with a
// rounding argument, which GCC does not contract: AVX-512 has fused
// operations, and GCC contracted the plain ones into them.)

// The most valence a batch takes: a FAN star (see Compact_mesh::Star_layout).
constexpr std::size_t fan_batch_max_valence = 16;
// The most lanes of a batch (AVX-512).
constexpr std::size_t fan_batch_max_lanes = 8;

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

// The lanes of the widest batch this build and this processor run: 8 with
// AVX-512 (F), 4 with AVX2, 0 without batches. (On the 2-core AMD EPYC VM of
// the benchmark, eight lanes took the passes of a call from about 0.33 s to
// 0.275 s at 828,673 vertices, the same positions to the bit.)
inline std::size_t widest_fan_batch()
{
#ifdef CGAL_SMI_FAN_BATCH_AVX512
  static const bool wide = fan_batches_available() && __builtin_cpu_supports("avx512f");
  if(wide) return 8;
#endif
  return fan_batches_available() ? 4 : 0;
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

// The lane operations of each instruction set, for trapezium_fan_batch_kernel.h:
// a Vector of L doubles, a Mask of L lanes, and the operations of vec3.h lane
// by lane, in its order where it matters (dot3 as dot() takes it).
namespace fan_batch {
namespace avx2 {
#define CGAL_SMI_LANE_OPERATION __attribute__((target("avx2"), always_inline)) inline
constexpr std::size_t L = 4;
using Vector = __m256d;
using Mask = __m256d; // all bits set in a lane where it holds
CGAL_SMI_LANE_OPERATION Vector load(const double* a) { return _mm256_load_pd(a); }
CGAL_SMI_LANE_OPERATION void store(double* a, Vector v) { _mm256_store_pd(a, v); }
// The x, y and z of the lanes' vectors `v` into to[0], to[1] and to[2], a register each.
CGAL_SMI_LANE_OPERATION void store_by_coordinate(double (*to)[L], const Vec3* v)
{
  _mm256_store_pd(to[0], _mm256_set_pd(v[3].x, v[2].x, v[1].x, v[0].x));
  _mm256_store_pd(to[1], _mm256_set_pd(v[3].y, v[2].y, v[1].y, v[0].y));
  _mm256_store_pd(to[2], _mm256_set_pd(v[3].z, v[2].z, v[1].z, v[0].z));
}
// Lane l: table[rows[l][j]].
CGAL_SMI_LANE_OPERATION Vector entries_of_rows(const double* table, const std::uint32_t* const* rows, std::size_t j)
{
  return _mm256_set_pd(table[rows[3][j]], table[rows[2][j]], table[rows[1][j]], table[rows[0][j]]);
}
// Lane l: where the vertex stands among the corners of its face j (two bits of rotations[l]).
CGAL_SMI_LANE_OPERATION Vector rotation_of_face(const std::uint32_t* rotations, std::size_t j)
{
  return _mm256_set_pd(double((rotations[3] >> (2 * j)) & 3u), double((rotations[2] >> (2 * j)) & 3u),
                       double((rotations[1] >> (2 * j)) & 3u), double((rotations[0] >> (2 * j)) & 3u));
}
CGAL_SMI_LANE_OPERATION Vector set1(double a) { return _mm256_set1_pd(a); }
CGAL_SMI_LANE_OPERATION Vector add(Vector a, Vector b) { return _mm256_add_pd(a, b); }
CGAL_SMI_LANE_OPERATION Vector sub(Vector a, Vector b) { return _mm256_sub_pd(a, b); }
CGAL_SMI_LANE_OPERATION Vector mul(Vector a, Vector b) { return _mm256_mul_pd(a, b); }
CGAL_SMI_LANE_OPERATION Vector divide(Vector a, Vector b) { return _mm256_div_pd(a, b); }
CGAL_SMI_LANE_OPERATION Vector square_root(Vector a) { return _mm256_sqrt_pd(a); }
// a < b ? a : b, lane by lane (b where either is NaN)
CGAL_SMI_LANE_OPERATION Vector minimum(Vector a, Vector b) { return _mm256_min_pd(a, b); }
CGAL_SMI_LANE_OPERATION Vector dot3(Vector ax, Vector ay, Vector az, Vector bx, Vector by, Vector bz)
{
  return add(add(mul(ax, bx), mul(ay, by)), mul(az, bz));
}
CGAL_SMI_LANE_OPERATION Mask less(Vector a, Vector b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
CGAL_SMI_LANE_OPERATION Mask greater(Vector a, Vector b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
CGAL_SMI_LANE_OPERATION Mask equal(Vector a, Vector b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
CGAL_SMI_LANE_OPERATION Mask not_equal(Vector a, Vector b) { return _mm256_cmp_pd(a, b, _CMP_NEQ_OQ); }
// !(a > b), NaN included
CGAL_SMI_LANE_OPERATION Mask not_greater(Vector a, Vector b) { return _mm256_cmp_pd(a, b, _CMP_NGT_UQ); }
// m ? b : a, lane by lane
CGAL_SMI_LANE_OPERATION Vector select(Vector a, Vector b, Mask m) { return _mm256_blendv_pd(a, b, m); }
CGAL_SMI_LANE_OPERATION Mask both(Mask a, Mask b) { return _mm256_and_pd(a, b); }
CGAL_SMI_LANE_OPERATION Mask either(Mask a, Mask b) { return _mm256_or_pd(a, b); }
// a and not b
CGAL_SMI_LANE_OPERATION Mask but_not(Mask a, Mask b) { return _mm256_andnot_pd(b, a); }
// Neither infinite nor NaN.
CGAL_SMI_LANE_OPERATION Mask finite(Vector a)
{
  const Vector abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7FFFFFFFFFFFFFFFLL));
  return less(_mm256_and_pd(a, abs_mask), set1(HUGE_VAL));
}
// Lane l: patch[place_l * 3 * L + l], `patch` pointing at one coordinate of place 0 (see the kernel's P).
CGAL_SMI_LANE_OPERATION Vector at_places(const double* patch, Vector place)
{
  const __m128i lane = _mm_set_epi32(3, 2, 1, 0);
  const __m128i at = _mm_add_epi32(_mm_mullo_epi32(_mm256_cvttpd_epi32(place), _mm_set1_epi32(int(3 * L))), lane);
  return _mm256_i32gather_pd(patch, at, 8);
}
// Bit l set where lane l holds.
CGAL_SMI_LANE_OPERATION unsigned bits(Mask m) { return unsigned(_mm256_movemask_pd(m)); }
#undef CGAL_SMI_LANE_OPERATION
} // namespace avx2

#ifdef CGAL_SMI_FAN_BATCH_AVX512
namespace avx512 {
#define CGAL_SMI_LANE_OPERATION __attribute__((target("avx512f,avx2"), always_inline)) inline
// Products, sums, quotients and roots in the current rounding mode, through
// the intrinsics with a rounding argument: GCC contracts the plain ones
// into fused multiply-adds under AVX-512 (see above).
#define CGAL_SMI_AS_IS _MM_FROUND_CUR_DIRECTION
constexpr std::size_t L = 8;
using Vector = __m512d;
using Mask = __mmask8; // bit l for lane l
CGAL_SMI_LANE_OPERATION Vector load(const double* a) { return _mm512_load_pd(a); }
CGAL_SMI_LANE_OPERATION void store(double* a, Vector v) { _mm512_store_pd(a, v); }
CGAL_SMI_LANE_OPERATION void store_by_coordinate(double (*to)[L], const Vec3* v)
{
  _mm512_store_pd(to[0], _mm512_set_pd(v[7].x, v[6].x, v[5].x, v[4].x, v[3].x, v[2].x, v[1].x, v[0].x));
  _mm512_store_pd(to[1], _mm512_set_pd(v[7].y, v[6].y, v[5].y, v[4].y, v[3].y, v[2].y, v[1].y, v[0].y));
  _mm512_store_pd(to[2], _mm512_set_pd(v[7].z, v[6].z, v[5].z, v[4].z, v[3].z, v[2].z, v[1].z, v[0].z));
}
CGAL_SMI_LANE_OPERATION Vector entries_of_rows(const double* table, const std::uint32_t* const* rows, std::size_t j)
{
  return _mm512_set_pd(table[rows[7][j]], table[rows[6][j]], table[rows[5][j]], table[rows[4][j]], table[rows[3][j]],
                       table[rows[2][j]], table[rows[1][j]], table[rows[0][j]]);
}
CGAL_SMI_LANE_OPERATION Vector rotation_of_face(const std::uint32_t* rotations, std::size_t j)
{
  const unsigned shift = unsigned(2 * j);
  return _mm512_set_pd(double((rotations[7] >> shift) & 3u), double((rotations[6] >> shift) & 3u),
                       double((rotations[5] >> shift) & 3u), double((rotations[4] >> shift) & 3u),
                       double((rotations[3] >> shift) & 3u), double((rotations[2] >> shift) & 3u),
                       double((rotations[1] >> shift) & 3u), double((rotations[0] >> shift) & 3u));
}
CGAL_SMI_LANE_OPERATION Vector set1(double a) { return _mm512_set1_pd(a); }
CGAL_SMI_LANE_OPERATION Vector add(Vector a, Vector b) { return _mm512_add_round_pd(a, b, CGAL_SMI_AS_IS); }
CGAL_SMI_LANE_OPERATION Vector sub(Vector a, Vector b) { return _mm512_sub_round_pd(a, b, CGAL_SMI_AS_IS); }
CGAL_SMI_LANE_OPERATION Vector mul(Vector a, Vector b) { return _mm512_mul_round_pd(a, b, CGAL_SMI_AS_IS); }
CGAL_SMI_LANE_OPERATION Vector divide(Vector a, Vector b) { return _mm512_div_round_pd(a, b, CGAL_SMI_AS_IS); }
CGAL_SMI_LANE_OPERATION Vector square_root(Vector a) { return _mm512_sqrt_round_pd(a, CGAL_SMI_AS_IS); }
CGAL_SMI_LANE_OPERATION Vector minimum(Vector a, Vector b) { return _mm512_min_pd(a, b); }
CGAL_SMI_LANE_OPERATION Vector dot3(Vector ax, Vector ay, Vector az, Vector bx, Vector by, Vector bz)
{
  return add(add(mul(ax, bx), mul(ay, by)), mul(az, bz));
}
CGAL_SMI_LANE_OPERATION Mask less(Vector a, Vector b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
CGAL_SMI_LANE_OPERATION Mask greater(Vector a, Vector b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
CGAL_SMI_LANE_OPERATION Mask equal(Vector a, Vector b) { return _mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ); }
CGAL_SMI_LANE_OPERATION Mask not_equal(Vector a, Vector b) { return _mm512_cmp_pd_mask(a, b, _CMP_NEQ_OQ); }
CGAL_SMI_LANE_OPERATION Mask not_greater(Vector a, Vector b) { return _mm512_cmp_pd_mask(a, b, _CMP_NGT_UQ); }
CGAL_SMI_LANE_OPERATION Vector select(Vector a, Vector b, Mask m) { return _mm512_mask_blend_pd(m, a, b); }
CGAL_SMI_LANE_OPERATION Mask both(Mask a, Mask b) { return Mask(a & b); }
CGAL_SMI_LANE_OPERATION Mask either(Mask a, Mask b) { return Mask(a | b); }
CGAL_SMI_LANE_OPERATION Mask but_not(Mask a, Mask b) { return Mask(a & ~b); }
CGAL_SMI_LANE_OPERATION Mask finite(Vector a) { return less(_mm512_abs_pd(a), set1(HUGE_VAL)); }
CGAL_SMI_LANE_OPERATION Vector at_places(const double* patch, Vector place)
{
  const __m256i lane = _mm256_set_epi32(7, 6, 5, 4, 3, 2, 1, 0);
  const __m256i at = _mm256_add_epi32(_mm256_mullo_epi32(_mm512_cvttpd_epi32(place), _mm256_set1_epi32(int(3 * L))), lane);
  return _mm512_i32gather_pd(at, patch, 8);
}
CGAL_SMI_LANE_OPERATION unsigned bits(Mask m) { return unsigned(m); }
#undef CGAL_SMI_AS_IS
#undef CGAL_SMI_LANE_OPERATION
} // namespace avx512
#endif // CGAL_SMI_FAN_BATCH_AVX512
} // namespace fan_batch

#define CGAL_SMI_FAN_KERNEL_NAME visit_trapezium_fans_avx2
#define CGAL_SMI_FAN_KERNEL_TARGET "avx2"
#define CGAL_SMI_FAN_KERNEL_OPS fan_batch::avx2
#include <CGAL/Surface_mesh_improvement/internal/trapezium_fan_batch_kernel.h>
#undef CGAL_SMI_FAN_KERNEL_NAME
#undef CGAL_SMI_FAN_KERNEL_TARGET
#undef CGAL_SMI_FAN_KERNEL_OPS

#ifdef CGAL_SMI_FAN_BATCH_AVX512
#define CGAL_SMI_FAN_KERNEL_NAME visit_trapezium_fans_avx512
#define CGAL_SMI_FAN_KERNEL_TARGET "avx512f,avx2"
#define CGAL_SMI_FAN_KERNEL_OPS fan_batch::avx512
#include <CGAL/Surface_mesh_improvement/internal/trapezium_fan_batch_kernel.h>
#undef CGAL_SMI_FAN_KERNEL_NAME
#undef CGAL_SMI_FAN_KERNEL_TARGET
#undef CGAL_SMI_FAN_KERNEL_OPS
#endif

// A batch of `lanes` (4, or 8 where widest_fan_batch() says so): see the kernel.
template <class Compact>
void visit_trapezium_fans(std::size_t lanes, Compact& cm, const std::uint32_t* slots, std::size_t vertices,
                          std::size_t k, const Vec3f* reference, double* quality, int* outcome, double positive_margin)
{
#ifdef CGAL_SMI_FAN_BATCH_AVX512
  if(lanes == 8)
  {
    visit_trapezium_fans_avx512(cm, slots, vertices, k, reference, quality, outcome, positive_margin);
    return;
  }
#endif
  CGAL_precondition(lanes == 4);
  (void)lanes;
  visit_trapezium_fans_avx2(cm, slots, vertices, k, reference, quality, outcome, positive_margin);
}

#endif // CGAL_SMI_FAN_BATCH_AVX2

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_FAN_BATCH_H
