// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_REFERENCE_NORMALS_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_REFERENCE_NORMALS_H

#include <CGAL/Surface_mesh_improvement/internal/compact_mesh.h>
#include <CGAL/Surface_mesh_improvement/internal/index_loop.h>
#include <CGAL/Surface_mesh_improvement/internal/large_array.h>
#include <CGAL/Surface_mesh_improvement/internal/trapezium_fan_batch.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// Below this unsigned quality an input face is treated as degenerate: its own
// normal is too unreliable to tell which side is up.
constexpr double sound_face_min_quality = 0.01;

// Relative distance (to the bounding-box diagonal) under which every vertex is
// taken to lie in one plane.
constexpr double planarity_tolerance = 1e-9;

// `Normal` is Vec3, or Vec3f where they are kept for a whole call (the
// smoothers, issue 6: one per face). The directions are those of unit vectors
// rounded to single precision either way (as Vec3, normalized again in double
// precision, which keeps the direction to the last bit of a double), so that
// the measures take the frame the quality check of the smoothers used: a face
// positive for one is positive for the other.
template <class Normal>
struct Reference_normals_of
{
  Large_array<Normal> normal_of_face; // unit vectors, indexed by the face index map
  bool plane_mesh = false;            // true when one plane normal serves every face
};
using Reference_normals = Reference_normals_of<Vec3>;

// The reference direction of the signed quality, computed once from the input
// positions (see the user manual, "The sign of the quality"):
//  - a plane mesh: the plane normal, oriented like the mesh's total vector area,
//    so a counter-clockwise mesh of the xy-plane gets the classic signed area;
//  - otherwise each sound face keeps its own input normal (a sound face can then
//    never turn over), and a folded or degenerate input face takes the
//    area-weighted normal of the sound faces sharing a vertex with it, so that it
//    reads as negative and can be untangled; with no sound face around, its own
//    normal (of all the faces around when it has none).
// With `lanes` 4 or 8 (see widest_fan_batch()), the first loop takes the
// triangles of a triangle mesh that many at once: the same normals to the bit.
template <class PolygonMesh, class Compact, class FaceIndexMap>
Reference_normals_of<Vec3f> compute_single_precision_reference_normals(const PolygonMesh& pmesh, const Compact& cm,
                                                                       FaceIndexMap fim, bool parallel,
                                                                       std::size_t lanes)
{
  using Normal = Vec3f;
  // Everything but the face adjacency is read from the flat arrays of `cm`.
  const std::size_t face_count = cm.number_of_face_indices();
  const auto stored = [](const Vec3& n) { return Vec3f(n); }; // rounded to single precision
  Reference_normals_of<Normal> result;
  // Grown unwritten (Vec3f is trivial): the loop by blocks below writes every
  // entry, on all threads, so that it also touches the fresh pages first
  // (issue 6: zeroing them first took about 10 ms of a 1-thread call at
  // 828,673 vertices, mostly page faults, which now fall in that loop).
  static_assert(std::is_trivially_default_constructible<Normal>::value, "grown unwritten");
  result.normal_of_face.resize(face_count);

  // The unit normals go straight into the result (a sound face keeps its own);
  // the vector areas are recomputed where needed, for the rare unsound faces:
  // at millions of faces, two more arrays of vectors would be most of the
  // memory a call needs. The total area is summed by blocks of faces, then
  // block after block, so that it does not depend on the thread count.
  // (Face indices that are no face have no corners: zero area.)
  Large_array<Normal>& unit = result.normal_of_face;
  // Per face: whether it is sound (below). Its first half, not degenerate
  // along its own normal, is settled here, while its corners are at hand:
  // read again face by face further down, they were cache misses of their
  // own on a large mesh (issue 6).
  Large_array<char> sound(face_count); // unwritten: the same loop writes every entry
  constexpr std::size_t block = 4096;
  Large_array<Vec3> block_area((face_count + block - 1) / block);
  // (Batches of triangles: issue 6, the loop took about 40 ms of a 1-thread
  // call at 828,673 vertices face by face.)
  const bool batches = (lanes == 4 || lanes == 8) && cm.all_triangles();
  for_each_index(block_area.size(), parallel, 1, [&](std::size_t b) {
    Vec3 sum;
    const std::size_t end = (std::min)(face_count, (b + 1) * block);
    std::size_t i = b * block;
#ifdef CGAL_SMI_FAN_BATCH_AVX2
    for(; batches && i + lanes <= end; i += lanes)
    {
      alignas(64) double area[3 * fan_batch_max_lanes], frame[3 * fan_batch_max_lanes];
      const unsigned sound_bits =
        measure_triangle_frames(lanes, cm, std::uint32_t(i), area, frame, sound_face_min_quality);
      for(std::size_t l = 0; l < lanes; ++l)
      {
        unit[i + l] = stored(Vec3(frame[l], frame[lanes + l], frame[2 * lanes + l]));
        sum += Vec3(area[l], area[lanes + l], area[2 * lanes + l]);
        sound[i + l] = char((sound_bits >> l) & 1u);
      }
    }
#else
    (void)batches;
#endif
    for(; i < end; ++i)
    {
      const Vec3 area = cm.vector_area_of(std::uint32_t(i));
      unit[i] = stored(normalized(area));
      sum += area;
      const Vec3 n = unit[i];
      sound[i] = n != Vec3() && cm.signed_quality_of(std::uint32_t(i), n) >= sound_face_min_quality;
    }
    block_area[b] = sum;
  });
  Vec3 total_area;
  for(const Vec3& a : block_area) total_area += a;

  // Plane test: every vertex within tolerance of the plane of the total vector area.
  const Vec3 plane_normal = normalized(total_area);
  if(plane_normal != Vec3() && !vertices(pmesh).empty())
  {
    Vec3 lo(HUGE_VAL, HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    for(auto v : vertices(pmesh))
    {
      const Vec3& p = cm.point(cm.index(v));
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const Vec3 origin = cm.point(cm.index(*vertices(pmesh).begin()));
    const double tolerance = planarity_tolerance * length(hi - lo);
    // A curved surface leaves the plane within its first few vertices.
    bool planar = true;
    for(auto v : vertices(pmesh))
      if(!(std::abs(dot(cm.point(cm.index(v)) - origin, plane_normal)) <= tolerance))
      {
        planar = false;
        break;
      }
    if(planar)
    {
      std::fill(result.normal_of_face.begin(), result.normal_of_face.end(), stored(plane_normal));
      result.plane_mesh = true;
      return result;
    }
  }

  // Sound faces: not degenerate, and not turned against their edge neighbours.
  // Face by face, on all TBB threads when `parallel`: each writes its own flag.
  using face_descriptor = typename boost::graph_traits<PolygonMesh>::face_descriptor;
  const Blocked_walk<typename boost::graph_traits<PolygonMesh>::face_iterator> face_walk(faces(pmesh));
  face_walk.for_each(parallel, [&](face_descriptor f) {
    const std::uint32_t i = std::uint32_t(get(fim, f));
    if(!sound[i]) return; // degenerate, or turned over, along its own normal
    const Vec3 n = unit[i];
    Vec3 neighbours;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh))
      if(!is_border(opposite(h, pmesh), pmesh))
        neighbours += Vec3(unit[get(fim, face(opposite(h, pmesh), pmesh))]);
    sound[i] = dot(n, neighbours) >= 0;
  });

  // An unsound face takes the area-weighted normal of the sound faces around
  // it; it reads the vector areas of sound faces only (recomputed), so
  // replacing the unit normals of unsound faces in place is safe, in any order.
  face_walk.for_each(parallel, [&](face_descriptor f) {
    const std::size_t i = get(fim, f);
    if(sound[i]) return;
    Vec3 from_sound, from_all;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh))
      for(auto g : CGAL::faces_around_target(h, pmesh))
      {
        if(g == boost::graph_traits<PolygonMesh>::null_face() || g == f) continue;
        const std::uint32_t j = std::uint32_t(get(fim, g));
        const Vec3 area = cm.vector_area_of(j);
        from_all += area;
        if(sound[j]) from_sound += area;
      }
    // With no sound face around it, nothing tells that the face is folded:
    // on a coarse closed mesh (a tetrahedron) every face points more than 90
    // degrees away from the sum of its neighbours, and the sum of all the faces
    // around it pointed inwards. It keeps its own normal then; only a
    // degenerate one takes that sum.
    Vec3 n = normalized(from_sound);
    if(n == Vec3()) n = normalized(cm.vector_area_of(std::uint32_t(i)));
    if(n == Vec3()) n = normalized(from_all);
    result.normal_of_face[i] = stored(n);
  });
  return result;
}

// The reference normals (see above), computed from the working positions of `cm`.
// `lanes`: see compute_single_precision_reference_normals() (0: face by face).
template <class Normal = Vec3, class PolygonMesh, class Compact, class FaceIndexMap>
Reference_normals_of<Normal> compute_reference_normals_of_copy(const PolygonMesh& pmesh, const Compact& cm,
                                                               FaceIndexMap fim, bool parallel = false,
                                                               std::size_t lanes = widest_fan_batch())
{
  Reference_normals_of<Vec3f> single = compute_single_precision_reference_normals(pmesh, cm, fim, parallel, lanes);
  if constexpr(std::is_same<Normal, Vec3f>::value)
    return single;
  else
  {
    Reference_normals_of<Vec3> result;
    result.plane_mesh = single.plane_mesh;
    result.normal_of_face.reserve(single.normal_of_face.size());
    for(const Vec3f& n : single.normal_of_face) result.normal_of_face.push_back(normalized(Vec3(n)));
    return result;
  }
}

// The same, for a mesh without a working copy: builds the flat arrays first.
// (One thread: the callers outside the engine are measures, not hot loops.)
template <class Normal = Vec3, class PolygonMesh, class VertexPointMap, class FaceIndexMap>
Reference_normals_of<Normal> compute_reference_normals(const PolygonMesh& pmesh, VertexPointMap vpm, FaceIndexMap fim)
{
  auto vim = CGAL::get_initialized_vertex_index_map(pmesh, CGAL::parameters::default_values());
  const Compact_mesh<PolygonMesh, VertexPointMap, decltype(vim), FaceIndexMap> cm(pmesh, vpm, vim, fim);
  return compute_reference_normals_of_copy<Normal>(pmesh, cm, fim);
}

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_REFERENCE_NORMALS_H
