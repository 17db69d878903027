// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

// The body of a batched TD visit (see trapezium_fan_batch.h), written once
// against the lane operations of one instruction set and compiled for each:
// trapezium_fan_batch.h includes this file once per set, with
//   CGAL_SMI_FAN_KERNEL_NAME    the name of the visit's function,
//   CGAL_SMI_FACE_KERNEL_NAME   that of the reference frames' (at the end),
//   CGAL_SMI_FAN_KERNEL_TARGET  its target attribute (the instruction set),
//   CGAL_SMI_FAN_KERNEL_OPS     the namespace of its lane operations.
// (No include guard, on purpose. A template cannot take its target attribute
// from a template parameter, and GCC does not inline a function compiled for
// one instruction set into one compiled for none: hence one definition per
// set, from one text.)

#if !defined(CGAL_SMI_FAN_KERNEL_NAME) || !defined(CGAL_SMI_FACE_KERNEL_NAME) || \
  !defined(CGAL_SMI_FAN_KERNEL_TARGET) || !defined(CGAL_SMI_FAN_KERNEL_OPS)
#error "trapezium_fan_batch_kernel.h is included by trapezium_fan_batch.h only"
#endif

// triangle_signed_quality(a, b, c, n), lane by lane, in its order of operations.
namespace CGAL_SMI_FAN_KERNEL_OPS {
__attribute__((target(CGAL_SMI_FAN_KERNEL_TARGET), always_inline)) inline Vector
triangle_quality(Vector ax, Vector ay, Vector az, Vector bx, Vector by, Vector bz, Vector qx, Vector qy, Vector qz,
                 Vector nx, Vector ny, Vector nz)
{
  const Vector ux = sub(bx, ax), uy = sub(by, ay), uz = sub(bz, az);
  const Vector cbx = sub(qx, bx), cby = sub(qy, by), cbz = sub(qz, bz);
  const Vector acx = sub(ax, qx), acy = sub(ay, qy), acz = sub(az, qz);
  const Vector sum_sq =
    add(add(dot3(ux, uy, uz, ux, uy, uz), dot3(cbx, cby, cbz, cbx, cby, cbz)), dot3(acx, acy, acz, acx, acy, acz));
  const Vector wx = sub(qx, ax), wy = sub(qy, ay), wz = sub(qz, az);
  const Vector mx = sub(mul(uy, wz), mul(uz, wy)), my = sub(mul(uz, wx), mul(ux, wz)), mz = sub(mul(ux, wy), mul(uy, wx));
  const Vector area = mul(set1(0.5), dot3(mx, my, mz, nx, ny, nz));
  const Vector ratio = divide(mul(set1(4. * std::sqrt(3.)), area), sum_sq);
  return select(set1(0.), ratio, both(greater(sum_sq, set1(0.)), finite(ratio)));
}
} // namespace CGAL_SMI_FAN_KERNEL_OPS

// Visits the free vertices of `slots` (`vertices` of them, 1 to the set's
// lanes, of valence `any_k`, pairwise apart as in one colour class) with TD and
// the strict quality check; `reference` and `quality` are the engine's
// reference normals and quality cache by face number. A moved vertex has its
// point and its star's qualities written; `outcome` receives a
// Fan_visit_outcome for each of them. The lanes beyond `vertices` repeat the
// first vertex and write nothing.
// With `Measure_only`, the same kernel measures the stars at the current
// positions instead (the engine's first measure of its quality cache): it
// writes quality[star[l][j]] for the faces j whose bit is set in outcome[l],
// and nothing else; `quality` is not read.
// `Fixed_k`, when not 0, is `any_k` known at compile time: every loop below
// then unrolls, and the rows of the patch stay in registers (see
// run_fan_kernel()).
template <std::size_t Fixed_k, bool Measure_only, class Compact>
__attribute__((target(CGAL_SMI_FAN_KERNEL_TARGET))) void
CGAL_SMI_FAN_KERNEL_NAME(Compact& cm, const std::uint32_t* slots, std::size_t vertices, std::size_t any_k,
                         const Vec3f* reference, double* quality, int* outcome, double positive_margin)
{
  using namespace CGAL_SMI_FAN_KERNEL_OPS;
  static_assert(Fixed_k <= fan_batch_max_valence, "a FAN star");
  constexpr std::size_t K_max = Fixed_k != 0 ? Fixed_k : fan_batch_max_valence;
  const std::size_t k = Fixed_k != 0 ? Fixed_k : any_k;
  // The patch of each lane, place by place (0: the vertex, 1 + i: ring entry i),
  // coordinate by coordinate, lane by lane: one register per place and coordinate.
  alignas(64) double P[K_max + 1][3][L];
  alignas(64) double N[K_max][3][L]; // the reference normal of each star face
  alignas(64) double Q[K_max][L];    // the cached quality of each star face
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
  // Place by place, each lane's point is read whole, in one vector load, and
  // the lanes' rows are turned into a register per coordinate (see
  // load_by_coordinate()): coordinate by coordinate, a load and an insert
  // each, these reads were about half of the batch in `perf` (issue 6).
  // Written lane by lane instead, each vector read of the arrays waited for
  // the stores that it could not take its value from.
  {
    const double* point_at[L];
    for(std::size_t l = 0; l < L; ++l) point_at[l] = cm.coordinates(self[l]);
    load_by_coordinate(P[0], point_at);
    for(std::size_t i = 0; i < k; ++i)
    {
      for(std::size_t l = 0; l < L; ++l) point_at[l] = cm.coordinates(ring[l][i]);
      load_by_coordinate(P[i + 1], point_at);
    }
    for(std::size_t j = 0; j < k; ++j)
    {
      const float* normal_at[L];
      for(std::size_t l = 0; l < L; ++l) normal_at[l] = &reference[star[l][j]].x;
      load_by_coordinate(N[j], normal_at);
      if constexpr(!Measure_only) store(Q[j], entries_of_rows(quality, star, j));
    }
  }

  const Vector zero = set1(0.), one = set1(1.0), half = set1(0.5);
  const Vector infinity = set1(HUGE_VAL);

  // --- trapezium_position(), lane by lane ---
  const Vector p0x = load(P[0][0]), p0y = load(P[0][1]), p0z = load(P[0][2]);
  // The candidate (the vertex itself when measuring), and the lanes that have one.
  Vector cx = p0x, cy = p0y, cz = p0z;
  Mask moves{};
  if constexpr(!Measure_only)
  {
    Vector dx[K_max], dy[K_max], dz[K_max], best_cosine[K_max], best[K_max];
    // The position of each ring entry's widest partner so far, chosen by the
    // same selects as `best` (read at the partner's place afterwards, a gather
    // per coordinate, it took longer: issue 6). Place 1 stands for no partner
    // yet; a lane without one never uses it.
    Vector partner_x[K_max], partner_y[K_max], partner_z[K_max];
    const Vector none = set1(double(k));
    const Vector p1x = load(P[1][0]), p1y = load(P[1][1]), p1z = load(P[1][2]);
    for(std::size_t i = 0; i < k; ++i)
    {
      const Vector ex = sub(load(P[i + 1][0]), p0x), ey = sub(load(P[i + 1][1]), p0y), ez = sub(load(P[i + 1][2]), p0z);
      const Vector l = square_root(dot3(ex, ey, ez, ex, ey, ez));
      const Vector inverse = select(set1(std::nan("")), divide(one, l), greater(l, zero));
      dx[i] = mul(ex, inverse);
      dy[i] = mul(ey, inverse);
      dz[i] = mul(ez, inverse);
      best_cosine[i] = set1(2.);
      best[i] = none;
      partner_x[i] = p1x;
      partner_y[i] = p1y;
      partner_z[i] = p1z;
    }
    for(std::size_t i = 0; i < k; ++i)
    {
      Vector widest = best_cosine[i], partner = best[i];
      Vector wx = partner_x[i], wy = partner_y[i], wz = partner_z[i];
      const Vector at_i = set1(double(i));
      const Vector ix = load(P[i + 1][0]), iy = load(P[i + 1][1]), iz = load(P[i + 1][2]);
      for(std::size_t j = i + 1; j < k; ++j)
      {
        const Vector cosine = dot3(dx[i], dy[i], dz[i], dx[j], dy[j], dz[j]);
        const Mask for_i = less(cosine, widest), for_j = less(cosine, best_cosine[j]);
        widest = select(widest, cosine, for_i);
        partner = select(partner, set1(double(j)), for_i);
        wx = select(wx, load(P[j + 1][0]), for_i);
        wy = select(wy, load(P[j + 1][1]), for_i);
        wz = select(wz, load(P[j + 1][2]), for_i);
        best_cosine[j] = select(best_cosine[j], cosine, for_j);
        best[j] = select(best[j], at_i, for_j);
        partner_x[j] = select(partner_x[j], ix, for_j);
        partner_y[j] = select(partner_y[j], iy, for_j);
        partner_z[j] = select(partner_z[j], iz, for_j);
      }
      best_cosine[i] = widest;
      best[i] = partner;
      partner_x[i] = wx;
      partner_y[i] = wy;
      partner_z[i] = wz;
    }
    Vector sx = zero, sy = zero, sz = zero, count = zero;
    for(std::size_t i = 0; i < k; ++i)
    {
      const Mask has = not_equal(best[i], none);
      const Vector ax = load(P[i + 1][0]), ay = load(P[i + 1][1]), az = load(P[i + 1][2]);
      const Vector chx = sub(ax, partner_x[i]), chy = sub(ay, partner_y[i]), chz = sub(az, partner_z[i]);
      const Vector chord_sq = dot3(chx, chy, chz, chx, chy, chz);
      const Mask ok = both(has, greater(chord_sq, zero));
      const Vector mx = mul(add(ax, partner_x[i]), half), my = mul(add(ay, partner_y[i]), half),
                   mz = mul(add(az, partner_z[i]), half);
      const Vector t = divide(dot3(sub(mx, p0x), sub(my, p0y), sub(mz, p0z), chx, chy, chz), chord_sq);
      sx = select(sx, add(sx, add(p0x, mul(chx, t))), ok);
      sy = select(sy, add(sy, add(p0y, mul(chy, t))), ok);
      sz = select(sz, add(sz, add(p0z, mul(chz, t))), ok);
      count = select(count, add(count, one), ok);
    }
    const Vector inverse_count = divide(one, count);
    cx = mul(sx, inverse_count);
    cy = mul(sy, inverse_count);
    cz = mul(sz, inverse_count);
    // A candidate: one at least, finite, and not where the vertex is.
    const Mask same = both(both(equal(cx, p0x), equal(cy, p0y)), equal(cz, p0z));
    moves = but_not(both(greater(count, zero), both(finite(cx), both(finite(cy), finite(cz)))), same);
  }

  // --- the strict quality check ---
  Vector least = infinity;
  if constexpr(!Measure_only)
    for(std::size_t j = 0; j < k; ++j) least = minimum(load(Q[j]), least); // q < least ? q : least
  const Mask checked = greater(least, zero); // else the one-by-one visit (untangling)
  const Vector margin = set1(positive_margin);
  Mask passes = both(moves, checked);
  const Rotations lane_rotations = load_rotations(rotations);
  alignas(64) double after[K_max][L];
  for(std::size_t j = 0; j < k; ++j)
  {
    const std::array<std::uint8_t, 2> p = Compact::fan_places(j, k);
    const Vector v1x = load(P[p[0]][0]), v1y = load(P[p[0]][1]), v1z = load(P[p[0]][2]);
    const Vector v2x = load(P[p[1]][0]), v2y = load(P[p[1]][1]), v2z = load(P[p[1]][2]);
    // Where the vertex stands among the face's corners (see Star_places).
    const Mask m0 = rotation_is(lane_rotations, j, 0), m1 = rotation_is(lane_rotations, j, 1);
    // Corners a, b, c: at 0 (vertex, p0, p1), at 1 (p1, vertex, p0), at 2 (p0, p1, vertex).
    const Vector ax = select(select(v1x, v2x, m1), cx, m0), ay = select(select(v1y, v2y, m1), cy, m0),
                 az = select(select(v1z, v2z, m1), cz, m0);
    const Vector bx = select(select(v2x, cx, m1), v1x, m0), by = select(select(v2y, cy, m1), v1y, m0),
                 bz = select(select(v2z, cz, m1), v1z, m0);
    const Vector qx = select(select(cx, v1x, m1), v2x, m0), qy = select(select(cy, v1y, m1), v2y, m0),
                 qz = select(select(cz, v1z, m1), v2z, m0);
    const Vector q =
      triangle_quality(ax, ay, az, bx, by, bz, qx, qy, qz, load(N[j][0]), load(N[j][1]), load(N[j][2]));
    store(after[j], q);
    if constexpr(Measure_only) continue;
    // A positive face stays above its own quality or the margin, whichever is less,
    // and every face rises above the star's old minimum.
    const Vector old_q = load(Q[j]);
    const Vector bar = minimum(margin, old_q); // std::min(old_q, margin)
    const Mask falls = but_not(greater(old_q, zero), greater(q, bar));
    passes = but_not(passes, either(falls, not_greater(q, least)));
  }
  if constexpr(Measure_only)
  {
    for(std::size_t l = 0; l < vertices; ++l)
      for(std::size_t j = 0; j < k; ++j)
        if((unsigned(outcome[l]) >> j) & 1u) quality[star[l][j]] = after[j][l];
  }
  else // (a branch of its own: it sets points, which a measure of a const mesh cannot)
  {
    alignas(64) double candidate[3][L];
    store(candidate[0], cx);
    store(candidate[1], cy);
    store(candidate[2], cz);
    const unsigned moves_bits = bits(moves), checked_bits = bits(checked), passes_bits = bits(passes);
    for(std::size_t l = 0; l < vertices; ++l)
    {
      const unsigned bit = 1u << l;
      if(!(moves_bits & bit))
        outcome[l] = FAN_VISIT_NO_CANDIDATE;
      else if(!(checked_bits & bit))
        outcome[l] = FAN_VISIT_ONE_BY_ONE;
      else if(!(passes_bits & bit))
        outcome[l] = FAN_VISIT_REFUSED;
      else
      {
        outcome[l] = FAN_VISIT_MOVED;
        cm.set_point(self[l], Vec3(candidate[0][l], candidate[1][l], candidate[2][l]));
        for(std::size_t j = 0; j < k; ++j) quality[star[l][j]] = after[j][l];
      }
    }
  }
}

// The first loop of the reference normals (see reference_normals.h) for the
// triangles `first_face` .. `first_face` + L - 1 of `cm` (all_triangles()),
// lane by lane, each as vector_area_of(), normalized(), the rounding to
// single precision and signed_quality_of() along it give it, to the bit:
// `area` and `frame` (64-byte aligned, 3 L doubles, coordinate by
// coordinate, lane by lane) receive the vector areas and the unit normals as
// rounded; the result has bit l set where face l is sound along its own
// normal (a normal, and a quality of `min_quality` at least).
template <class Compact>
__attribute__((target(CGAL_SMI_FAN_KERNEL_TARGET))) unsigned
CGAL_SMI_FACE_KERNEL_NAME(const Compact& cm, std::uint32_t first_face, double* area, double* frame, double min_quality)
{
  using namespace CGAL_SMI_FAN_KERNEL_OPS;
  alignas(64) double C[3][3][L]; // corner, coordinate, lane
  for(std::size_t corner = 0; corner < 3; ++corner)
  {
    const double* point_at[L];
    for(std::size_t l = 0; l < L; ++l)
      point_at[l] = cm.coordinates(cm.corners_of(first_face + std::uint32_t(l))[corner]);
    load_by_coordinate(C[corner], point_at);
  }
  const Vector ax = load(C[0][0]), ay = load(C[0][1]), az = load(C[0][2]);
  const Vector bx = load(C[1][0]), by = load(C[1][1]), bz = load(C[1][2]);
  const Vector qx = load(C[2][0]), qy = load(C[2][1]), qz = load(C[2][2]);
  const Vector zero = set1(0.), one = set1(1.0);
  // vector_area_of(): from the zero vector, cross(a, b), then cross(b, c), then cross(c, a).
  // (A lambda would not take the target of this function.)
  const Vector sx = add(add(add(zero, sub(mul(ay, bz), mul(az, by))), sub(mul(by, qz), mul(bz, qy))),
                        sub(mul(qy, az), mul(qz, ay)));
  const Vector sy = add(add(add(zero, sub(mul(az, bx), mul(ax, bz))), sub(mul(bz, qx), mul(bx, qz))),
                        sub(mul(qz, ax), mul(qx, az)));
  const Vector sz = add(add(add(zero, sub(mul(ax, by), mul(ay, bx))), sub(mul(bx, qy), mul(by, qx))),
                        sub(mul(qx, ay), mul(qy, ax)));
  store(area + 0 * L, sx);
  store(area + 1 * L, sy);
  store(area + 2 * L, sz);
  // normalized(), then single precision.
  const Vector l = square_root(dot3(sx, sy, sz, sx, sy, sz));
  const Mask has_length = both(greater(l, zero), finite(l));
  const Vector inverse = divide(one, l);
  const Vector nx = as_float(select(zero, mul(sx, inverse), has_length)),
               ny = as_float(select(zero, mul(sy, inverse), has_length)),
               nz = as_float(select(zero, mul(sz, inverse), has_length));
  store(frame + 0 * L, nx);
  store(frame + 1 * L, ny);
  store(frame + 2 * L, nz);
  const Vector q = triangle_quality(ax, ay, az, bx, by, bz, qx, qy, qz, nx, ny, nz);
  const Mask has_normal = either(either(not_equal(nx, zero), not_equal(ny, zero)), not_equal(nz, zero));
  return bits(both(has_normal, at_least(q, set1(min_quality))));
}
