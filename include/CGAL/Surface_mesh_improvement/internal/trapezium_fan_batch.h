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
// AVX-512 (F and VL), 4 with AVX2, 0 without batches. (On the 2-core AMD EPYC VM of
// the benchmark, eight lanes took the passes of a call from about 0.33 s to
// 0.275 s at 828,673 vertices, the same positions to the bit.)
inline std::size_t widest_fan_batch()
{
#ifdef CGAL_SMI_FAN_BATCH_AVX512
  static const bool wide =
    fan_batches_available() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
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
// The x, y and z of rows r[0 .. L-1] (x, y, z and a lane not read) into
// to[0], to[1] and to[2]: lane l of to[c] is r[l][c].
CGAL_SMI_LANE_OPERATION void store_by_coordinate(double (*to)[L], const __m256d* r)
{
  const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]), t1 = _mm256_unpackhi_pd(r[0], r[1]);
  const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]), t3 = _mm256_unpackhi_pd(r[2], r[3]);
  _mm256_store_pd(to[0], _mm256_permute2f128_pd(t0, t2, 0x20));
  _mm256_store_pd(to[1], _mm256_permute2f128_pd(t1, t3, 0x20));
  _mm256_store_pd(to[2], _mm256_permute2f128_pd(t0, t2, 0x31));
}
// The three coordinates at v[l] (doubles, or floats made doubles, exactly),
// lane l, into to[0], to[1] and to[2]. A masked load reads the three only:
// it neither faults nor reads past the last point of an array.
CGAL_SMI_LANE_OPERATION void load_by_coordinate(double (*to)[L], const double* const* v)
{
  const __m256i three = _mm256_set_epi64x(0, -1, -1, -1);
  __m256d r[L];
  for(std::size_t l = 0; l < L; ++l) r[l] = _mm256_maskload_pd(v[l], three);
  store_by_coordinate(to, r);
}
CGAL_SMI_LANE_OPERATION void load_by_coordinate(double (*to)[L], const float* const* v)
{
  const __m128i three = _mm_set_epi32(0, -1, -1, -1);
  __m256d r[L];
  for(std::size_t l = 0; l < L; ++l) r[l] = _mm256_cvtps_pd(_mm_maskload_ps(v[l], three));
  store_by_coordinate(to, r);
}
// Lane l: table[rows[l][j]].
CGAL_SMI_LANE_OPERATION Vector entries_of_rows(const double* table, const std::uint32_t* const* rows, std::size_t j)
{
  return _mm256_set_pd(table[rows[3][j]], table[rows[2][j]], table[rows[1][j]], table[rows[0][j]]);
}
// The lanes' Star_places::rotations, one 32-bit integer a lane.
using Rotations = __m128i;
CGAL_SMI_LANE_OPERATION Rotations load_rotations(const std::uint32_t* rotations)
{
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(rotations));
}
// Where lane l's vertex stands among the corners of its face j (two bits of
// its rotations) is `at`: in integers, the lanes' values at once.
CGAL_SMI_LANE_OPERATION Mask rotation_is(Rotations rotations, std::size_t j, int at)
{
  const __m128i two_bits = _mm_and_si128(_mm_srl_epi32(rotations, _mm_cvtsi32_si128(int(2 * j))), _mm_set1_epi32(3));
  return _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_cmpeq_epi32(two_bits, _mm_set1_epi32(at))));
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
// Rounded to single precision and back (as Vec3f(Vec3) then Vec3 do).
CGAL_SMI_LANE_OPERATION Vector as_float(Vector a) { return _mm256_cvtps_pd(_mm256_cvtpd_ps(a)); }
// a >= b
CGAL_SMI_LANE_OPERATION Mask at_least(Vector a, Vector b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
// Bit l set where lane l holds.
CGAL_SMI_LANE_OPERATION unsigned bits(Mask m) { return unsigned(_mm256_movemask_pd(m)); }
#undef CGAL_SMI_LANE_OPERATION
} // namespace avx2

#ifdef CGAL_SMI_FAN_BATCH_AVX512
namespace avx512 {
#define CGAL_SMI_LANE_OPERATION __attribute__((target("avx512f,avx512vl,avx2"), always_inline)) inline
// Products, sums, quotients and roots in the current rounding mode, through
// the intrinsics with a rounding argument: GCC contracts the plain ones
// into fused multiply-adds under AVX-512 (see above).
#define CGAL_SMI_AS_IS _MM_FROUND_CUR_DIRECTION
constexpr std::size_t L = 8;
using Vector = __m512d;
using Mask = __mmask8; // bit l for lane l
CGAL_SMI_LANE_OPERATION Vector load(const double* a) { return _mm512_load_pd(a); }
CGAL_SMI_LANE_OPERATION void store(double* a, Vector v) { _mm512_store_pd(a, v); }
CGAL_SMI_LANE_OPERATION void store_by_coordinate(double (*to)[L], const __m256d* r)
{
  // Rows l and l + 4 side by side, then the 4 x 4 transposition of AVX2 in both halves at once.
  const __m512d z0 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[0]), r[4], 1);
  const __m512d z1 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[1]), r[5], 1);
  const __m512d z2 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[2]), r[6], 1);
  const __m512d z3 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[3]), r[7], 1);
  const __m512d t0 = _mm512_unpacklo_pd(z0, z1), t1 = _mm512_unpackhi_pd(z0, z1);
  const __m512d t2 = _mm512_unpacklo_pd(z2, z3), t3 = _mm512_unpackhi_pd(z2, z3);
  const __m512i first = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
  const __m512i second = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  _mm512_store_pd(to[0], _mm512_permutex2var_pd(t0, first, t2));
  _mm512_store_pd(to[1], _mm512_permutex2var_pd(t1, first, t3));
  _mm512_store_pd(to[2], _mm512_permutex2var_pd(t0, second, t2));
}
CGAL_SMI_LANE_OPERATION void load_by_coordinate(double (*to)[L], const double* const* v)
{
  __m256d r[L];
  for(std::size_t l = 0; l < L; ++l) r[l] = _mm256_maskz_loadu_pd(0x7, v[l]);
  store_by_coordinate(to, r);
}
CGAL_SMI_LANE_OPERATION void load_by_coordinate(double (*to)[L], const float* const* v)
{
  __m256d r[L];
  for(std::size_t l = 0; l < L; ++l) r[l] = _mm256_cvtps_pd(_mm_maskz_loadu_ps(0x7, v[l]));
  store_by_coordinate(to, r);
}
CGAL_SMI_LANE_OPERATION Vector entries_of_rows(const double* table, const std::uint32_t* const* rows, std::size_t j)
{
  return _mm512_set_pd(table[rows[7][j]], table[rows[6][j]], table[rows[5][j]], table[rows[4][j]], table[rows[3][j]],
                       table[rows[2][j]], table[rows[1][j]], table[rows[0][j]]);
}
using Rotations = __m256i;
CGAL_SMI_LANE_OPERATION Rotations load_rotations(const std::uint32_t* rotations)
{
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(rotations));
}
CGAL_SMI_LANE_OPERATION Mask rotation_is(Rotations rotations, std::size_t j, int at)
{
  const __m256i two_bits =
    _mm256_and_si256(_mm256_srl_epi32(rotations, _mm_cvtsi32_si128(int(2 * j))), _mm256_set1_epi32(3));
  return _mm256_cmpeq_epi32_mask(two_bits, _mm256_set1_epi32(at));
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
CGAL_SMI_LANE_OPERATION Vector as_float(Vector a) { return _mm512_cvtps_pd(_mm512_cvtpd_ps(a)); }
CGAL_SMI_LANE_OPERATION Mask at_least(Vector a, Vector b) { return _mm512_cmp_pd_mask(a, b, _CMP_GE_OQ); }
CGAL_SMI_LANE_OPERATION unsigned bits(Mask m) { return unsigned(m); }
#undef CGAL_SMI_AS_IS
#undef CGAL_SMI_LANE_OPERATION
} // namespace avx512
#endif // CGAL_SMI_FAN_BATCH_AVX512
} // namespace fan_batch

#define CGAL_SMI_FAN_KERNEL_NAME visit_trapezium_fans_avx2
#define CGAL_SMI_FACE_KERNEL_NAME measure_triangle_frames_avx2
#define CGAL_SMI_FAN_KERNEL_TARGET "avx2"
#define CGAL_SMI_FAN_KERNEL_OPS fan_batch::avx2
#include <CGAL/Surface_mesh_improvement/internal/trapezium_fan_batch_kernel.h>
#undef CGAL_SMI_FAN_KERNEL_NAME
#undef CGAL_SMI_FACE_KERNEL_NAME
#undef CGAL_SMI_FAN_KERNEL_TARGET
#undef CGAL_SMI_FAN_KERNEL_OPS

#ifdef CGAL_SMI_FAN_BATCH_AVX512
#define CGAL_SMI_FAN_KERNEL_NAME visit_trapezium_fans_avx512
#define CGAL_SMI_FACE_KERNEL_NAME measure_triangle_frames_avx512
#define CGAL_SMI_FAN_KERNEL_TARGET "avx512f,avx512vl,avx2"
#define CGAL_SMI_FAN_KERNEL_OPS fan_batch::avx512
#include <CGAL/Surface_mesh_improvement/internal/trapezium_fan_batch_kernel.h>
#undef CGAL_SMI_FAN_KERNEL_NAME
#undef CGAL_SMI_FACE_KERNEL_NAME
#undef CGAL_SMI_FAN_KERNEL_TARGET
#undef CGAL_SMI_FAN_KERNEL_OPS
#endif

// The kernel for `lanes` (4, or 8 where widest_fan_batch() says so) and valence k.
// Valence 6, that of every vertex a Loop subdivision adds and of most of a
// regular triangle mesh, has a kernel of its own, its loops unrolled at
// compile time (issue 6: with the loads by vector and the partners' positions
// kept as they are chosen, the passes of a 1-thread call at 828,673 vertices
// went from 55-56 ms to 46-48 ms each, the same positions to the bit).
template <bool Measure_only, class Compact>
void run_fan_kernel(std::size_t lanes, Compact& cm, const std::uint32_t* slots, std::size_t vertices, std::size_t k,
                    const Vec3f* reference, double* quality, int* outcome, double positive_margin)
{
#ifdef CGAL_SMI_FAN_BATCH_AVX512
  if(lanes == 8)
  {
    if(k == 6)
      visit_trapezium_fans_avx512<6, Measure_only>(cm, slots, vertices, k, reference, quality, outcome, positive_margin);
    else
      visit_trapezium_fans_avx512<0, Measure_only>(cm, slots, vertices, k, reference, quality, outcome, positive_margin);
    return;
  }
#endif
  CGAL_precondition(lanes == 4);
  (void)lanes;
  if(k == 6)
    visit_trapezium_fans_avx2<6, Measure_only>(cm, slots, vertices, k, reference, quality, outcome, positive_margin);
  else
    visit_trapezium_fans_avx2<0, Measure_only>(cm, slots, vertices, k, reference, quality, outcome, positive_margin);
}

// A batch of TD visits: see the kernel.
template <class Compact>
void visit_trapezium_fans(std::size_t lanes, Compact& cm, const std::uint32_t* slots, std::size_t vertices,
                          std::size_t k, const Vec3f* reference, double* quality, int* outcome, double positive_margin)
{
  run_fan_kernel<false>(lanes, cm, slots, vertices, k, reference, quality, outcome, positive_margin);
}

// The qualities of the faces of a batch's stars at the current positions,
// into `quality` by face number: lane l writes its faces j whose bit j is set
// in faces_to_measure[l], each the value star_face_quality() gives.
template <class Compact>
void measure_fan_stars(std::size_t lanes, const Compact& cm, const std::uint32_t* slots, std::size_t vertices,
                       std::size_t k, const Vec3f* reference, double* quality, int* faces_to_measure)
{
  run_fan_kernel<true>(lanes, cm, slots, vertices, k, reference, quality, faces_to_measure, 0.);
}

// The first loop of the reference normals for `lanes` triangles from
// `first_face` (see the kernel): `area` and `frame` hold 3 `lanes` doubles
// each, 64-byte aligned, coordinate by coordinate.
template <class Compact>
unsigned measure_triangle_frames(std::size_t lanes, const Compact& cm, std::uint32_t first_face, double* area,
                                 double* frame, double min_quality)
{
#ifdef CGAL_SMI_FAN_BATCH_AVX512
  if(lanes == 8) return measure_triangle_frames_avx512(cm, first_face, area, frame, min_quality);
#endif
  CGAL_precondition(lanes == 4);
  (void)lanes;
  return measure_triangle_frames_avx2(cm, first_face, area, frame, min_quality);
}

#endif // CGAL_SMI_FAN_BATCH_AVX2

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_TRAPEZIUM_FAN_BATCH_H
