// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_COMPACT_MESH_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_COMPACT_MESH_H

#include <CGAL/Surface_mesh_improvement/internal/index_loop.h>
#include <CGAL/Surface_mesh_improvement/internal/large_array.h>
#include <CGAL/Surface_mesh_improvement/internal/mesh_access.h>
#include <CGAL/Surface_mesh_improvement/internal/signed_quality_kernels.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <boost/container/small_vector.hpp>
#include <boost/graph/graph_traits.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <vector>

namespace CGAL {
template <typename P>
class Surface_mesh; // (see Working_points)

namespace Surface_mesh_improvement {
namespace internal {

// A hint to the processor that the cache line at `p` will be read soon.
inline void prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

// A read-only view on a contiguous slice of an index array.
struct Index_span
{
  const std::uint32_t* first = nullptr;
  const std::uint32_t* last = nullptr;
  const std::uint32_t* begin() const { return first; }
  const std::uint32_t* end() const { return last; }
  std::size_t size() const { return std::size_t(last - first); }
  std::uint32_t operator[](std::size_t i) const { return first[i]; }
};

// Compressed rows: row r is values[start[r] .. start[r + 1]).
struct Index_rows
{
  Large_array<std::uint32_t> start{0};
  Large_array<std::uint32_t> values;

  void close_row() { start.push_back(std::uint32_t(values.size())); }
  Index_span row(std::size_t r) const { return {values.data() + start[r], values.data() + start[r + 1]}; }
};

// Where the working positions of a Compact_mesh live, by vertex index.
// In general: a copy, in one flat array, written back by the caller at the end.
template <class PolygonMesh, class VertexPointMap, class VertexIndexMap, class = void>
class Working_points
{
public:
  static constexpr bool in_place = false;
  Working_points(const PolygonMesh& pmesh, VertexPointMap vpm, VertexIndexMap vim)
    : p_(index_bound(vertices(pmesh), vim))
  {
    for(auto v : vertices(pmesh)) p_[get(vim, v)] = to_vec3(get(vpm, v));
  }
  Vec3 read(std::size_t i) const { return p_[i]; }
  // The three doubles of point i, x first, side by side (for the vector loads of trapezium_fan_batch.h).
  const double* coordinates(std::size_t i) const { return &p_[i].x; }
  void write(std::size_t i, const Vec3& q) { p_[i] = q; }
  std::size_t size() const { return p_.size(); }

private:
  Large_array<Vec3> p_;
};

// A Surface_mesh point property of double coordinates, with the mesh's own
// vertex indices, already is such an array: the positions are worked on in
// place, which spares a copy of every point (issue 6: 24 bytes a vertex).
// Reading a point gives the same doubles as the copy would hold; a vertex's
// point changes only when the engine sets it, and a refused candidate puts
// the old doubles back.
template <class P, class VertexPointMap, class VertexIndexMap>
class Working_points<
  CGAL::Surface_mesh<P>, VertexPointMap, VertexIndexMap,
  std::enable_if_t<std::is_same<VertexPointMap, typename CGAL::Surface_mesh<P>::template Property_map<
                                                  typename CGAL::Surface_mesh<P>::Vertex_index, P>>::value &&
                   std::is_same<VertexIndexMap, typename boost::property_map<CGAL::Surface_mesh<P>,
                                                                             boost::vertex_index_t>::const_type>::value &&
                   std::is_same<decltype(std::declval<const P&>().x()), const double&>::value &&
                   sizeof(P) == 3 * sizeof(double)>>
{
public:
  static constexpr bool in_place = true;
  Working_points(const CGAL::Surface_mesh<P>& pmesh, VertexPointMap vpm, VertexIndexMap)
    : n_(pmesh.number_of_vertices() + pmesh.number_of_removed_vertices())
  {
    // Property arrays are std::vectors indexed by the vertex index: removed vertices included.
    if(n_ > 0) p_ = &vpm[typename CGAL::Surface_mesh<P>::Vertex_index(0)];
  }
  Vec3 read(std::size_t i) const { return Vec3(p_[i].x(), p_[i].y(), p_[i].z()); }
  // Such a point is its three doubles, x first (a Cartesian point of doubles: see the condition above).
  const double* coordinates(std::size_t i) const { return &p_[i].x(); }
  void write(std::size_t i, const Vec3& q) { p_[i] = P(q.x, q.y, q.z); }
  std::size_t size() const { return n_; }

private:
  P* p_ = nullptr;
  std::size_t n_;
};

// Whether a vertex's descriptor follows from its index: a Surface_mesh and its
// own index map. The working copy then keeps no descriptor per free vertex
// (issue 6: 4 bytes a vertex, written, joined and reordered by every call).
template <class PolygonMesh, class VertexIndexMap>
struct Descriptor_from_index : std::false_type
{
};
template <class P, class VertexIndexMap>
struct Descriptor_from_index<CGAL::Surface_mesh<P>, VertexIndexMap>
  : std::is_same<VertexIndexMap, typename boost::property_map<CGAL::Surface_mesh<P>, boost::vertex_index_t>::const_type>
{
};

// The working copy the engine moves vertices in: positions in one flat array
// (or the mesh's own, see Working_points), and the connectivity the smoothers
// need (neighbours, stars, face corners) as index arrays built once per call.
// Reading flat arrays instead of circulating the face graph is what makes a
// pass fast on any FaceGraph; copied positions are written back through the
// point map at the end, for the moved vertices only.
//
// It also offers the read API of Mesh_access (mesh(), position(v),
// vector_area(f), ...) over the working positions, so that a position rule
// written against that API runs on either.
template <class PolygonMesh, class VertexPointMap, class VertexIndexMap, class FaceIndexMap>
class Compact_mesh
{
public:
  using GT = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  // Whether free_vertex(slot) is made from the slot's index (see Descriptor_from_index).
  static constexpr bool descriptor_from_index = Descriptor_from_index<PolygonMesh, VertexIndexMap>::value;

  // With `parallel`, the corners of a mesh whose faces all have as many
  // corners are read on all TBB threads.
  Compact_mesh(const PolygonMesh& pmesh, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim,
               bool parallel = false)
    : pmesh_(pmesh), vpm_(vpm), vim_(vim), fim_(fim), points_(pmesh, vpm, vim)
  {
    const std::size_t face_count = index_bound(faces(pmesh), fim);
    if(parallel && read_uniform_corners_in_parallel(face_count)) return;
    // One walk when the faces come in index order (Surface_mesh, and every
    // index map CGAL initialises); otherwise count first, then fill.
    corner_start_.clear();
    corner_start_.reserve(face_count + 1);
    corner_start_.push_back(0);
    corner_.reserve(3 * face_count);
    bool in_order = true;
    for(face_descriptor f : faces(pmesh))
    {
      if(std::size_t(get(fim, f)) != corner_start_.size() - 1)
      {
        in_order = false;
        break;
      }
      // A triangle's or a quad's corners in one insert: push_back was not
      // inlined here, a call per corner (issue 6).
      std::uint32_t few[4];
      std::size_t degree = 0;
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, pmesh), pmesh))
      {
        if(degree < 4) few[degree] = std::uint32_t(get(vim, target(h, pmesh)));
        ++degree;
      }
      if(degree <= 4)
        corner_.insert(corner_.end(), few, few + degree);
      else
        for(halfedge_descriptor h : halfedges_around_face(halfedge(f, pmesh), pmesh))
          corner_.push_back(std::uint32_t(get(vim, target(h, pmesh))));
      corner_start_.push_back(std::uint32_t(corner_.size()));
    }
    if(in_order && corner_start_.size() == face_count + 1)
    {
      drop_corner_starts_if_uniform();
      return;
    }
    corner_.clear();
    corner_start_.assign(face_count + 1, 0);
    for(face_descriptor f : faces(pmesh))
      corner_start_[get(fim, f) + 1] = std::uint32_t(halfedges_around_face(halfedge(f, pmesh), pmesh).size());
    for(std::size_t i = 0; i < face_count; ++i) corner_start_[i + 1] += corner_start_[i];
    corner_.resize(corner_start_.back());
    for(face_descriptor f : faces(pmesh))
    {
      std::uint32_t k = corner_start_[get(fim, f)];
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, pmesh), pmesh))
        corner_[k++] = std::uint32_t(get(vim, target(h, pmesh)));
    }
    drop_corner_starts_if_uniform();
  }

  static constexpr std::uint32_t no_slot = 0xFFFFFFFFu;

  // A star face's corners as places in its vertex's patch (see patch_point());
  // `no_local_corner` pads a triangle's fourth corner.
  using Local_corners = std::array<std::uint8_t, 4>;
  static constexpr std::uint8_t no_local_corner = 0xFF;

  // How the places of a vertex's star faces are known (issue 6: memory).
  enum Star_layout : std::uint8_t
  {
    FACE_RECORDS = 0, // not as places (a face of more than four corners, or a ring too large): read the faces
    STORED = 1,       // one Local_corners per star entry
    // A closed fan of at most `max_fan` triangles, in the order the walk around
    // the vertex finds them: face j's places follow from j alone (fan_places()),
    // and only where the vertex stands among the face's corners is stored, two
    // bits per face. A closed triangle mesh then keeps no Local_corners at all.
    FAN = 2
  };
  static constexpr std::size_t max_fan = 16;

  // The places of the j-th face of a closed fan of n triangles, from the vertex
  // on: walking around the vertex, face 0 finds ring entries 1 and 2, every
  // later face one more, before the last face closes on entry 2.
  static std::array<std::uint8_t, 2> fan_places(std::size_t j, std::size_t n)
  {
    if(j == 0) return {1, 2};
    if(j + 1 == n) return {2, std::uint8_t(n)};
    return {std::uint8_t(j + 2), std::uint8_t(j == 1 ? 1 : j + 1)};
  }

  // The places of the star faces of one vertex, stored or implied by its fan.
  struct Star_places
  {
    const Local_corners* stored = nullptr; // STORED: one per star face
    std::uint32_t rotations = 0;           // FAN: two bits per face, the vertex's index among its corners
    std::uint32_t fan_size = 0;            // FAN: the number of faces; 0 otherwise

    Local_corners operator[](std::size_t j) const
    {
      if(stored) return stored[j];
      const std::array<std::uint8_t, 2> p = fan_places(j, fan_size);
      const unsigned at = (rotations >> (2 * j)) & 3u;
      // The vertex (place 0) at corner `at`, p[0] after it, p[1] before it.
      // Each corner is chosen in a register and the four are written at fixed
      // indices, which the compiler joins into one store: written one by one
      // at computed indices, the bytes were read back as one word before they
      // had reached the cache (a store-forwarding stall of every face of every
      // visit; issue 6).
      const std::uint8_t c0 = at == 0 ? 0 : at == 1 ? p[1] : p[0];
      const std::uint8_t c1 = at == 0 ? p[0] : at == 1 ? 0 : p[1];
      const std::uint8_t c2 = at == 0 ? p[1] : at == 1 ? p[0] : 0;
      return Local_corners{{c0, c1, c2, no_local_corner}};
    }
    // All of them: the stored ones, or those of the fan written to `buffer` (room for max_fan).
    const Local_corners* all(Local_corners* buffer) const
    {
      if(stored) return stored;
      for(std::size_t j = 0; j < fan_size; ++j) buffer[j] = (*this)[j];
      return buffer;
    }
  };

  // What one walk around a vertex tells about its place on the surface.
  struct Vertex_kind
  {
    bool on_border = false;     // an incoming halfedge is a border halfedge
    int curve_edges = 0;        // incident edges for which the caller's predicate held
    std::uint32_t curve[2] = {no_slot, no_slot}; // the other ends (vertex indices) of the first two
  };

  // The records of free vertices, row `slot` for each, in slot order. A chunk
  // of vertices can fill records of its own, to be joined in order.
  struct Free_vertex_records
  {
    Index_rows ring;
    // star.start is empty while every row has as many star entries as ring
    // entries (a closed fan, or an interior quad-free vertex): ring.start then
    // serves both (issue 6: memory). `unlike_rows` counts the rows that differ.
    // While the walks of add_free_vertices() run, star.start[k] is where star
    // row star_rows_from + k starts: the rows before the first unlike one
    // start where their ring rows do, and their starts are copied in once,
    // when the walks are done (full_star_starts()). A border vertex recorded,
    // then found fixed and dropped, used to copy every row start before it,
    // then give the copy back (issue 6: at 828,673 vertices, about 1.3 GB
    // copied in the walks). Out of the walks, star.start is empty or has an
    // entry for every row, and star_begin() needs no test of star_rows_from
    // (a visit reads it several times).
    Index_rows star;
    std::size_t star_rows_from = 0;
    std::size_t unlike_rows = 0;
    Free_vertex_records() { star.start.clear(); }

    std::uint32_t star_begin(std::size_t slot) const { return star.start.empty() ? ring.start[slot] : star.start[slot]; }
    // star_begin() while the walks run.
    std::uint32_t star_begin_in_walks(std::size_t slot) const
    {
      return slot < star_rows_from || star.start.empty() ? ring.start[slot] : star.start[slot - star_rows_from];
    }
    // star.start with an entry for every row (star_rows_from 0), unless empty.
    void full_star_starts()
    {
      if(star_rows_from == 0) return;
      star.start.insert(star.start.begin(), ring.start.begin(), ring.start.begin() + star_rows_from);
      star_rows_from = 0;
    }
    Index_span star_row(std::size_t slot) const
    {
      return {star.values.data() + star_begin(slot), star.values.data() + star_begin(slot + 1)};
    }
    // Per ring entry; empty while every ring entry so far is joined by an edge
    // (a triangle mesh), since then it would hold only ones (issue 6: memory).
    Large_array<std::uint8_t> joined_by_edge;
    // Per star entry from entry star_corner_first on (where the first STORED
    // vertex begins); empty while every vertex so far is a FAN or FACE_RECORDS one.
    Large_array<Local_corners> star_corner;
    std::size_t star_corner_first = 0;
    Large_array<std::uint8_t> layout;          // per slot, a Star_layout
    std::size_t stored_vertices = 0;           // slots of layout STORED
    // Per slot, for FAN vertices (see Star_layout); empty while there is none.
    Large_array<std::uint32_t> fan_rotation;
    // Per slot; empty when descriptor_from_index.
    Large_array<vertex_descriptor> free_vertex;
    Large_array<std::uint32_t> free_index;
    // Per slot; empty while no vertex so far slides on a curve, for the same reason.
    Large_array<std::array<std::uint32_t, 2>> curve;

    bool joined(std::size_t entry) const { return joined_by_edge.empty() || joined_by_edge[entry] != 0; }
    // Records a new ring entry (the last of ring.values) and whether it is joined by an edge.
    void push_joined(bool edge)
    {
      if(!joined_by_edge.empty())
        joined_by_edge.push_back(edge);
      else if(!edge)
      {
        joined_by_edge.assign(ring.values.size(), 1);
        joined_by_edge.back() = 0;
      }
    }
    // The same for the last `n` ring entries, all joined by an edge.
    void push_joined_edges(std::size_t n)
    {
      if(!joined_by_edge.empty()) joined_by_edge.insert(joined_by_edge.end(), n, std::uint8_t(1));
    }
    std::array<std::uint32_t, 2> curve_of(std::size_t slot) const
    {
      return curve.empty() ? std::array<std::uint32_t, 2>{no_slot, no_slot} : curve[slot];
    }
    void set_curve(std::size_t slot, std::uint32_t a, std::uint32_t b)
    {
      if(curve.empty())
      {
        if(a == no_slot) return;
        curve.assign(free_index.size(), {no_slot, no_slot});
      }
      curve[slot] = {a, b};
    }

    // Room for about `free_vertices` vertices with `ring_entries` ring (and star) entries in all.
    void reserve(std::size_t free_vertices, std::size_t ring_entries)
    {
      ring.start.reserve(free_vertices + 1);
      ring.values.reserve(ring_entries);
      star.values.reserve(ring_entries);
      if(!descriptor_from_index) free_vertex.reserve(free_vertices);
      free_index.reserve(free_vertices);
      layout.reserve(free_vertices);
    }

    // Gives back the room reserved beyond the records (the reservation is an
    // estimate), array by array where it is more than a 64th of what the
    // array holds. Giving it back copies the array into a new block: on a
    // closed triangle mesh the estimate of the ring and star entries is
    // nearly exact, and the copies were 40 MB of writes to fresh memory at
    // 828,673 vertices to give back a few kilobytes (issue 6).
    void shrink_to_fit()
    {
      const auto shrink = [](auto& v) {
        if(v.capacity() - v.size() > v.size() / 64) v.shrink_to_fit();
      };
      for(auto* v : {&ring.start, &ring.values, &star.start, &star.values, &free_index}) shrink(*v);
      shrink(joined_by_edge);
      shrink(star_corner);
      shrink(layout);
      shrink(fan_rotation);
      shrink(free_vertex);
      shrink(curve);
    }

    void drop_last()
    {
      const std::size_t slot = free_index.size() - 1;
      const std::uint32_t star_first = star_begin_in_walks(slot);
      // Back to shared row starts, and to no stored places, when the last
      // vertex that needed them goes (a border vertex recorded, then found
      // fixed, must not cost every later one).
      if(!star.start.empty())
      {
        const bool unlike =
          star_begin_in_walks(slot + 1) - star_begin_in_walks(slot) != ring.start[slot + 1] - ring.start[slot];
        star.start.pop_back();
        if(unlike && --unlike_rows == 0)
        {
          Large_array<std::uint32_t>().swap(star.start);
          star_rows_from = 0;
        }
      }
      ring.values.resize(ring.start[slot]);
      if(!joined_by_edge.empty()) joined_by_edge.resize(ring.start[slot]);
      ring.start.pop_back();
      star.values.resize(star_first);
      if(layout.back() == STORED && --stored_vertices == 0) Large_array<Local_corners>().swap(star_corner);
      if(!star_corner.empty()) star_corner.resize(star_first - star_corner_first);
      layout.pop_back();
      if(!fan_rotation.empty()) fan_rotation.pop_back();
      if(!free_vertex.empty()) free_vertex.pop_back();
      free_index.pop_back();
      if(!curve.empty()) curve.pop_back();
    }

    // The same records with row i holding what row order[i] held (`order` a
    // permutation of the slots). Array by array, each given back once copied,
    // as in joined(): at no moment are all the records held twice. With
    // `parallel`, each array is copied on all TBB threads.
    void reorder(const Large_array<std::uint32_t>& order, bool parallel)
    {
      const std::size_t n = order.size();
      // Per-slot arrays (lazy ones stay empty).
      const auto per_slot = [&](auto& values) {
        if(values.empty()) return;
        std::decay_t<decltype(values)> to(n);
        for_each_index(n, parallel, [&](std::size_t i) { to[i] = values[order[i]]; });
        values.swap(to);
      };
      // The row starts in the new order, from the old ones.
      // (Written by index: push_back was a call per slot here, not inlined.)
      const auto new_starts = [&](const Large_array<std::uint32_t>& starts) {
        Large_array<std::uint32_t> to(n + 1);
        to[0] = 0;
        for(std::size_t i = 0; i < n; ++i) to[i + 1] = to[i] + starts[order[i] + 1] - starts[order[i]];
        return to;
      };
      // Per-entry arrays, of rows at `from` (the old starts) going to `to` (the new ones).
      const auto per_entry = [&](auto& values, const Large_array<std::uint32_t>& from,
                                 const Large_array<std::uint32_t>& to) {
        if(values.empty()) return;
        std::decay_t<decltype(values)> moved(values.size());
        for_each_index(n, parallel, [&](std::size_t i) {
          std::copy(values.begin() + from[order[i]], values.begin() + from[order[i] + 1], moved.begin() + to[i]);
        });
        values.swap(moved);
      };
      const Large_array<std::uint32_t> ring_start = new_starts(ring.start);
      const bool shared = star.start.empty();
      const Large_array<std::uint32_t> star_start = shared ? Large_array<std::uint32_t>() : new_starts(star.start);
      const Large_array<std::uint32_t>& old_star = shared ? ring.start : star.start;
      const Large_array<std::uint32_t>& new_star = shared ? ring_start : star_start;
      // Stored places: from the first STORED vertex of the new order on; the
      // entries of the other vertices after it are never read.
      if(!star_corner.empty())
      {
        std::size_t i = 0;
        while(i < n && layout[order[i]] != STORED) ++i;
        const std::size_t first = new_star[i];
        Large_array<Local_corners> to(star.values.size() - first);
        for_each_index(n - i, parallel, [&](std::size_t k) {
          const std::uint32_t slot = order[i + k];
          // Only STORED vertices' entries are read; one with no star face may
          // come before the old star_corner_first.
          if(layout[slot] != STORED || old_star[slot + 1] == old_star[slot]) return;
          // A STORED vertex's entries are at or after the old star_corner_first.
          std::copy(star_corner.begin() + (old_star[slot] - star_corner_first),
                    star_corner.begin() + (old_star[slot + 1] - star_corner_first),
                    to.begin() + (new_star[i + k] - first));
        });
        star_corner.swap(to);
        star_corner_first = first;
      }
      per_entry(joined_by_edge, ring.start, ring_start);
      per_entry(star.values, old_star, new_star);
      per_entry(ring.values, ring.start, ring_start);
      ring.start = ring_start;
      if(!shared) star.start = star_start;
      per_slot(layout);
      per_slot(fan_rotation);
      per_slot(free_vertex);
      per_slot(free_index);
      per_slot(curve);
    }

    // The rows of `parts`, one after the other, which are emptied. The arrays
    // are joined one at a time, each part's given back once copied: at no
    // moment are all the records held twice (issue 6: the peak memory of a
    // parallel set-up). With `parallel`, the parts of an array are copied on
    // all TBB threads: the joined array is grown without writing it (see
    // Huge_page_allocator::construct()), so that its fresh pages are first
    // touched by the threads that copy into them (issue 6: on one thread,
    // the faults of this join were most of it).
    static Free_vertex_records joined(Large_array<Free_vertex_records>& parts, bool parallel)
    {
      Free_vertex_records r;
      const std::size_t m = parts.size();
      // Where the slots and entries of each part go, taken before any of its arrays is given back.
      Large_array<std::size_t> vertex_at(m + 1, 0), ring_at(m + 1, 0), star_at(m + 1, 0);
      for(std::size_t c = 0; c < m; ++c)
      {
        vertex_at[c + 1] = vertex_at[c] + parts[c].free_index.size();
        ring_at[c + 1] = ring_at[c] + parts[c].ring.values.size();
        star_at[c + 1] = star_at[c] + parts[c].star.values.size();
      }
      const auto release = [](auto& v) { std::decay_t<decltype(v)>().swap(v); };
      const auto each_part = [&](const auto& body) { for_each_index(m, parallel, 1, body); };
      const auto join_rows = [&](Index_rows Free_vertex_records::*rows, const Large_array<std::size_t>& at) {
        Index_rows& to = r.*rows; // to.start is {0}
        to.start.resize(vertex_at[m] + 1);
        to.values.resize(at[m]);
        each_part([&](std::size_t c) {
          Index_rows& from = parts[c].*rows;
          std::copy(from.values.begin(), from.values.end(), to.values.begin() + at[c]);
          // The row starts after the first, shifted.
          for(std::size_t k = 0; k + 1 < from.start.size(); ++k)
            to.start[vertex_at[c] + 1 + k] = std::uint32_t(at[c] + from.start[k + 1]);
          release(from.start);
          release(from.values);
        });
      };
      // The array of_part(c) of every part c into `to`, from at[c] on, each
      // given back once copied; an empty one (a lazy array the part did not
      // need) is filled with `fill` there.
      const auto join_into = [&](auto& to, const Large_array<std::size_t>& at, const auto& of_part, auto fill) {
        to.resize(at[m]);
        each_part([&](std::size_t c) {
          auto& from = of_part(c);
          if(from.empty()) std::fill(to.begin() + at[c], to.begin() + at[c + 1], fill);
          else std::copy(from.begin(), from.end(), to.begin() + at[c]);
          release(from);
        });
      };
      // The same for a per-slot or per-entry field, left empty when every part's is.
      const auto join = [&](auto Free_vertex_records::*field, const Large_array<std::size_t>& at, auto fill) {
        bool any = false;
        for(const Free_vertex_records& p : parts) any = any || !(p.*field).empty();
        if(any) join_into(r.*field, at, [&](std::size_t c) -> auto& { return parts[c].*field; }, fill);
      };
      join(&Free_vertex_records::joined_by_edge, ring_at, std::uint8_t(1));
      // Stored places from the first part that has any on; the entries before a
      // part's first stored one, and those of a part with none, are never read.
      std::size_t star_before = 0;
      for(Free_vertex_records& p : parts)
      {
        if(!p.star_corner.empty())
        {
          if(r.star_corner.empty())
          {
            r.star_corner_first = star_before + p.star_corner_first;
            r.star_corner.reserve(star_at[m] - r.star_corner_first);
          }
          r.star_corner.resize(star_before + p.star_corner_first - r.star_corner_first);
          r.star_corner.insert(r.star_corner.end(), p.star_corner.begin(), p.star_corner.end());
        }
        else if(!r.star_corner.empty())
          r.star_corner.resize(star_before + p.star.values.size() - r.star_corner_first);
        star_before += p.star.values.size();
        release(p.star_corner);
        r.stored_vertices += p.stored_vertices;
      }
      // Star rows before ring rows: a part with shared row starts lends its ring's.
      bool shared = true;
      for(const Free_vertex_records& p : parts)
      {
        shared = shared && p.star.start.empty();
        r.unlike_rows += p.unlike_rows;
      }
      if(shared)
      {
        join_into(r.star.values, star_at, [&](std::size_t c) -> auto& { return parts[c].star.values; }, std::uint32_t(0));
      }
      else
      {
        for(Free_vertex_records& p : parts)
          if(p.star.start.empty()) p.star.start = p.ring.start;
        r.star.start.assign(1, 0);
        join_rows(&Free_vertex_records::star, star_at);
      }
      join_rows(&Free_vertex_records::ring, ring_at);
      join(&Free_vertex_records::layout, vertex_at, std::uint8_t(FACE_RECORDS));
      join(&Free_vertex_records::fan_rotation, vertex_at, std::uint32_t(0));
      join(&Free_vertex_records::free_vertex, vertex_at, vertex_descriptor());
      join(&Free_vertex_records::free_index, vertex_at, std::uint32_t(0));
      join(&Free_vertex_records::curve, vertex_at, std::array<std::uint32_t, 2>{no_slot, no_slot});
      return r;
    }
  };

  // Adds `v` as a free vertex: records its neighbours (the vertices of the
  // faces around it, in link order, each once, flagged when joined to `v` by an
  // edge) and its star faces. Returns its slot, the row of these records.
  // A vertex on a curve (a feature line, or the border when it may slide) gives
  // its two neighbours along the curve: it will move along their chord only.
  std::size_t add_free_vertex(vertex_descriptor v, std::uint32_t curve_a = no_slot, std::uint32_t curve_b = no_slot)
  {
    Vertex_kind kind;
    const std::size_t slot = add_and_classify(v, [](halfedge_descriptor) { return false; }, kind);
    r_.set_curve(slot, curve_a, curve_b);
    return slot;
  }

  // Adds `v` as add_free_vertex() does (not on a curve) and, in the same walk
  // around it, fills `kind`; `is_curve_edge(h)` is asked for each halfedge h
  // pointing to `v`. A caller that finds `v` should not move takes the record
  // back with drop_last_free_vertex().
  template <class IsCurveEdge>
  std::size_t add_and_classify(vertex_descriptor v, const IsCurveEdge& is_curve_edge, Vertex_kind& kind)
  {
    Halfedges_in around;
    gather_halfedges_in(&v, 1, &around);
    record(r_, v, around, is_curve_edge, kind);
    // The records of one vertex at a time are read at once (star_begin()):
    // here a dropped unlike vertex still costs a copy of the row starts.
    r_.full_star_starts();
    if(slot_of_index_.empty()) slot_of_index_.assign(points_.size(), no_slot);
    slot_of_index_[r_.free_index.back()] = std::uint32_t(r_.free_index.size() - 1);
    return r_.free_index.size() - 1;
  }

  // Takes back the record of the last free vertex added.
  void drop_last_free_vertex()
  {
    slot_of_index_[r_.free_index.back()] = no_slot;
    r_.drop_last();
  }

  // Adds the vertices of `candidates` (distinct, each with a halfedge) that
  // `keep` lets move, in their order: each is walked around as by
  // add_and_classify(), then `keep(v, kind, curve)` decides, and sets `curve`
  // to the two curve neighbours of a vertex that slides. One walk per vertex:
  // at a million vertices these walks over the face graph are most of the
  // set-up. With `parallel`, chunks of candidates are walked on all TBB
  // threads and their records joined in order: the same records as one by
  // one. `ring_entries_per_vertex` sizes the arrays. `candidates` is a
  // contiguous array of vertex descriptors (a std::vector or a Large_array).
  template <class VertexArray, class IsCurveEdge, class Keep>
  void add_free_vertices(const VertexArray& candidates, const IsCurveEdge& is_curve_edge,
                         const Keep& keep, bool parallel, std::size_t ring_entries_per_vertex)
  {
    const auto add_range = [&](Free_vertex_records& r, std::size_t first, std::size_t last) {
      Vertex_kind kind;
      std::array<Halfedges_in, walks_at_once> around;
      for(std::size_t i = first; i < last; i += walks_at_once)
      {
        const std::size_t group = (std::min)(walks_at_once, last - i);
        gather_halfedges_in(&candidates[i], group, around.data());
        for(std::size_t k = 0; k < group; ++k)
        {
          const vertex_descriptor v = candidates[i + k];
          record(r, v, around[k], is_curve_edge, kind);
          std::array<std::uint32_t, 2> curve{no_slot, no_slot};
          if(!keep(v, kind, curve))
            r.drop_last();
          else
            r.set_curve(r.free_index.size() - 1, curve[0], curve[1]);
        }
      }
      r.full_star_starts();
    };
    const std::size_t n = candidates.size();
    // About 16 chunks, of at least 1024 candidates, so that the threads get
    // even shares (the records do not depend on it). Not more on a large
    // mesh: the parts are then blocks of megabytes, which take huge pages
    // (see advise_huge_pages()), where chunks of at most 8192 candidates made
    // hundreds of small ones, fresh memory in the worker threads' heaps at
    // every call (issue 6: at 3,314,177 vertices on 2 threads, 33,000 to
    // 36,000 page faults a call instead of 46,000 to 51,000).
    const std::size_t chunk = (std::max)(std::size_t(1024), n / 16);
#ifdef CGAL_LINKED_WITH_TBB
    if(parallel && n > chunk)
    {
      Large_array<Free_vertex_records> parts((n + chunk - 1) / chunk);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, parts.size(), 1), [&](const tbb::blocked_range<std::size_t>& b) {
        for(std::size_t c = b.begin(); c != b.end(); ++c)
        {
          const std::size_t first = c * chunk, last = (std::min)(n, first + chunk);
          parts[c].reserve(last - first, (last - first) * ring_entries_per_vertex);
          add_range(parts[c], first, last);
          parts[c].shrink_to_fit(); // the slack of every part would be alive at once
        }
      });
      // Records added before this call come first.
      if(!r_.free_index.empty()) parts.insert(parts.begin(), std::move(r_));
      r_ = Free_vertex_records::joined(parts, true);
    }
    else
#endif
    {
      (void)parallel;
      r_.reserve(n, n * ring_entries_per_vertex);
      add_range(r_, 0, n);
      // The reservation counts every halfedge plus one per vertex; the slack
      // would stay allocated for the whole call, at its peak (issue 6).
      r_.shrink_to_fit();
    }
    slot_of_index_.assign(points_.size(), no_slot);
    index_the_slots(parallel);
  }

  // Gives the free vertices new slots: slot i is the vertex that had slot
  // order[i] (`order` a permutation of the slots). The engine visits its
  // vertices tile by tile (see Visit_schedule); with the records in that order,
  // a tile's rows are neighbours in memory (issue 6: cache misses).
  void reorder_free_vertices(const Large_array<std::uint32_t>& order, bool parallel = false)
  {
    CGAL_precondition(order.size() == r_.free_index.size());
    r_.reorder(order, parallel);
    index_the_slots(parallel);
  }

  // Makes the vertex of `slot` slide along the curve through vertex indices `a` and `b`.
  void set_curve(std::size_t slot, std::uint32_t a, std::uint32_t b) { r_.set_curve(slot, a, b); }

  // Room for about `free_vertices` free vertices with `ring_entries` ring (and star) entries in all.
  void reserve(std::size_t free_vertices, std::size_t ring_entries) { r_.reserve(free_vertices, ring_entries); }

  // The slot of a free vertex, `no_slot` for the others.
  std::uint32_t slot_of(vertex_descriptor v) const
  {
    return slot_of_index_.empty() ? no_slot : slot_of_index_[get(vim_, v)];
  }
  std::uint32_t slot_of_index(std::uint32_t i) const { return slot_of_index_.empty() ? no_slot : slot_of_index_[i]; }

  // The two curve neighbours (vertex indices) of a sliding vertex; `no_slot` for a surface vertex.
  std::array<std::uint32_t, 2> curve(std::size_t slot) const { return r_.curve_of(slot); }
  bool on_curve(std::size_t slot) const { return r_.curve_of(slot)[0] != no_slot; }

  // --- the fast API, by indices ---
  std::size_t number_of_free_vertices() const { return r_.free_index.size(); }
  vertex_descriptor free_vertex(std::size_t slot) const
  {
    if constexpr(descriptor_from_index)
      return vertex_descriptor(typename PolygonMesh::size_type(r_.free_index[slot]));
    else
      return r_.free_vertex[slot];
  }
  std::uint32_t free_index(std::size_t slot) const { return r_.free_index[slot]; }
  Index_span ring(std::size_t slot) const { return r_.ring.row(slot); }
  bool joined_by_edge(std::size_t slot, std::size_t k) const { return r_.joined(r_.ring.start[slot] + k); }
  Index_span star(std::size_t slot) const { return r_.star_row(slot); }
  Index_span corners_of(std::uint32_t f) const
  {
    CGAL_precondition(!face_corners_released_);
    if(uniform_degree_ != 0)
    {
      const std::uint32_t* first = corner_.data() + std::size_t(uniform_degree_) * f;
      return {first, first + uniform_degree_};
    }
    return {corner_.data() + corner_start_[f], corner_.data() + corner_start_[f + 1]};
  }
  // Whether every face is a triangle, its corners read (not released).
  bool all_triangles() const { return uniform_degree_ == 3 && !face_corners_released_; }
  // Whether every face index is a face of three or four corners (a face
  // index that is no face has none), from the corner counts alone.
  bool every_face_is_a_triangle_or_quad() const
  {
    CGAL_precondition(!face_corners_released_);
    if(uniform_degree_ != 0) return uniform_degree_ == 3 || uniform_degree_ == 4;
    for(std::size_t f = 0; f + 1 < corner_start_.size(); ++f)
    {
      const std::uint32_t d = corner_start_[f + 1] - corner_start_[f];
      if(d != 3 && d != 4) return false;
    }
    return true;
  }
  // A hint to the processor that corners_of(f) will be read soon.
  void prefetch_corners_of(std::uint32_t f) const
  {
    prefetch(uniform_degree_ != 0 ? corner_.data() + std::size_t(uniform_degree_) * f
                                  : static_cast<const std::uint32_t*>(corner_start_.data() + f));
  }
  // Hints for a walk over the rings in an order of their own (the growth of
  // the visiting tiles, breadth-first): a few slots ahead, the start of the
  // row of ring(slot); nearer, once that start has arrived, the row; nearer
  // still, once the row has, the slots of its vertices (slot_of_index()).
  // Each is the address of the next, so that hints given all at once for one
  // slot would wait for one another (issue 6: on a large mesh the growth
  // waited on these loads, one after the other).
  void prefetch_ring_start(std::uint32_t slot) const { prefetch(r_.ring.start.data() + slot); }
  void prefetch_ring(std::uint32_t slot) const { prefetch(r_.ring.values.data() + r_.ring.start[slot]); }
  void prefetch_slots_of_ring(std::uint32_t slot) const
  {
    if(slot_of_index_.empty()) return;
    for(std::uint32_t w : ring(slot)) prefetch(slot_of_index_.data() + w);
  }
  Vec3 point(std::uint32_t i) const { return points_.read(i); }
  // The three doubles of point(i), side by side.
  const double* coordinates(std::uint32_t i) const { return points_.coordinates(i); }
  void set_point(std::uint32_t i, const Vec3& p) { points_.write(i, p); }
  // Whether set_point() changes the mesh's own points (see Working_points).
  static constexpr bool works_in_place = Working_points<PolygonMesh, VertexPointMap, VertexIndexMap>::in_place;

  // The patch of a free vertex: place 0 is the vertex, place 1 + k is ring(slot)[k].
  // Its star faces' corners are stored as places, so that the quality check of a
  // visit reads no face records: the hot loop of every quality-checked smoother.
  Vec3 patch_point(std::size_t slot, std::size_t place) const
  {
    return point(place == 0 ? r_.free_index[slot] : r_.ring.values[r_.ring.start[slot] + place - 1]);
  }
  // Whether the star faces' corners of `slot` are known as places (see Star_layout).
  bool has_star_places(std::size_t slot) const { return r_.layout[slot] != FACE_RECORDS; }
  // The star faces' corners of `slot` as places; only when has_star_places(slot).
  Star_places star_places(std::size_t slot) const
  {
    Star_places places;
    if(r_.layout[slot] == FAN)
    {
      places.rotations = r_.fan_rotation[slot];
      places.fan_size = r_.star_begin(slot + 1) - r_.star_begin(slot);
    }
    else if(r_.star_begin(slot + 1) > r_.star_begin(slot)) // (a star of no face may come before star_corner_first)
      places.stored = r_.star_corner.data() + (r_.star_begin(slot) - r_.star_corner_first);
    return places;
  }
  // Room on the stack for the positions of a usual patch, its ring of at most
  // `capacity` vertices, so that a loop over the slots reads each position once.
  struct Patch_room
  {
    static constexpr std::size_t capacity = 32;
    alignas(Vec3) unsigned char bytes[sizeof(Vec3) * (capacity + 1)]; // uninitialised
  };
  // The positions of the patch of `slot` (place by place, see patch_point()),
  // read into `room`; null when its ring does not fit.
  Vec3* read_patch(std::size_t slot, Patch_room& room) const
  {
    const Index_span ring = this->ring(slot);
    if(ring.size() > Patch_room::capacity) return nullptr;
    Vec3* patch = new(room.bytes) Vec3(point(r_.free_index[slot]));
    for(std::size_t k = 0; k < ring.size(); ++k) new(patch + k + 1) Vec3(point(ring[k]));
    return patch;
  }
  // Signed quality along `n` of the face with corners at places `c`, the
  // position of place p being point_of(p).
  template <class PointOfPlace>
  static double quality_at_places(const Local_corners& c, const Vec3& n, const PointOfPlace& point_of)
  {
    if(c[3] == no_local_corner) return triangle_signed_quality(point_of(c[0]), point_of(c[1]), point_of(c[2]), n);
    return quad_signed_quality(point_of(c[0]), point_of(c[1]), point_of(c[2]), point_of(c[3]), n);
  }
  // The same, for a patch whose positions are `patch` (see read_patch()).
  static double patch_face_quality(const Vec3* patch, const Local_corners& c, const Vec3& n)
  {
    return quality_at_places(c, n, [patch](std::uint8_t place) -> const Vec3& { return patch[place]; });
  }
  // Signed quality along `n` of the `j`-th star face of `slot`, at the current positions.
  double star_face_quality(std::size_t slot, std::size_t j, const Vec3& n) const
  {
    if(!has_star_places(slot)) return signed_quality_of(r_.star.values[r_.star_begin(slot) + j], n);
    return quality_at_places(star_places(slot)[j], n, [&](std::uint8_t place) { return patch_point(slot, place); });
  }

  // The reference normals of the quality check (unit, by face index), once the
  // engine has computed them; none without the check. star_normal() measures
  // in their frame, so that a rule's tangent plane is the one the check uses.
  void set_reference_normals(const Large_array<Vec3f>* normals) { reference_normals_ = normals; }
  // The unit normal of the star of `slot`: its mean reference normal (robust
  // to a folded face), or the direction of its vector area without them.
  Vec3 star_normal(std::size_t slot) const
  {
    Vec3 n;
    for(std::uint32_t f : star(slot)) n += reference_normals_ ? Vec3((*reference_normals_)[f]) : vector_area_of(f);
    return normalized(n);
  }

  // Vector area (twice the area times the unit normal, for a planar face) of face `f` by index.
  Vec3 vector_area_of(std::uint32_t f) const
  {
    const Index_span c = corners_of(f);
    Vec3 n;
    // (No `%` for the next corner: a division per corner, in a loop over every face.)
    for(std::size_t i = 0; i < c.size(); ++i) n += cross(point(c[i]), point(c[i + 1 == c.size() ? 0 : i + 1]));
    return n;
  }
  std::size_t number_of_vertex_indices() const { return points_.size(); }
  std::size_t number_of_face_indices() const
  {
    if(face_corners_released_) return face_count_after_release_;
    return uniform_degree_ != 0 ? corner_.size() / uniform_degree_ : corner_start_.size() - 1;
  }

  // Whether every free vertex's star faces are known as places (see Star_layout).
  bool every_star_has_places() const
  {
    return std::find(r_.layout.begin(), r_.layout.end(), std::uint8_t(FACE_RECORDS)) == r_.layout.end();
  }
  // Gives back the corners of the faces (issue 6: memory). Afterwards only what
  // reads rings, places and positions may be asked: not corners_of(),
  // signed_quality_of(), vector_area_of(), nor star_normal() without reference
  // normals. For a caller that has found every_star_has_places() and needs no
  // face record any more (the engine, once the reference normals are known).
  void release_face_corners()
  {
    CGAL_precondition(every_star_has_places());
    face_count_after_release_ = number_of_face_indices();
    Large_array<std::uint32_t>().swap(corner_);
    Large_array<std::uint32_t>().swap(corner_start_);
    face_corners_released_ = true;
  }

  // Numbers the star faces 0, 1, ... in the order the star rows first list
  // them, slot after slot, and writes the new numbers into the rows; a face in
  // no star gets none. The engine visits the slots about in order, so the
  // per-face state of its passes (reference normals, qualities), kept by the
  // new numbers, is then read about in order too, rather than scattered by the
  // mesh's face indices (issue 6: cache misses). Returns the new number of
  // each face by its old index, `no_slot` for none. Only once the face
  // records, kept by the old indices, are released (release_face_corners()).
  //
  // The faces a row lists first then have consecutive numbers, from the count
  // of those numbered before it: the j-th star face of `slot` is listed first
  // there exactly when its number is at least that count (see lists_first(),
  // which finds the same from the corners, at the price of a look-up per
  // corner). With `numbered_before` given, it receives that count for every
  // `block`-th slot (and the total after the last): a loop over a block of
  // slots can then carry the count along, row after row, and the per-slot
  // counts would be an array as long as the free vertices (issue 6: memory).
  //
  // One scan on one thread: a parallel version (each face numbered by its free
  // corner of smallest slot, from prefix sums of the counts of the slots) gave
  // the same numbers but took two to four times as long on 2 threads, from
  // 12,977 to 828,673 vertices, for its three passes over the rows.
  Large_array<std::uint32_t> renumber_star_faces(Large_array<std::uint32_t>* numbered_before = nullptr,
                                                 std::size_t block = 1)
  {
    CGAL_precondition(face_corners_released_ && block > 0);
    Large_array<std::uint32_t> new_number(face_count_after_release_, no_slot);
    const std::size_t n = number_of_free_vertices();
    if(numbered_before) numbered_before->assign((n + block - 1) / block + 1, 0);
    std::uint32_t next = 0;
    for(std::size_t slot = 0; slot < n; ++slot)
    {
      if(numbered_before && slot % block == 0) (*numbered_before)[slot / block] = next;
      std::uint32_t* const row = r_.star.values.data() + r_.star_begin(slot);
      for(std::uint32_t* f = row, *end = r_.star.values.data() + r_.star_begin(slot + 1); f != end; ++f)
      {
        std::uint32_t& number = new_number[*f];
        if(number == no_slot) number = next++;
        *f = number;
      }
    }
    if(numbered_before) numbered_before->back() = next;
    face_count_after_release_ = next;
    return new_number;
  }

  // Whether the j-th star face of `slot` has no free corner of a smaller slot,
  // so that this row is the first to list it. `places` are the star's places
  // (star_places(slot).all()), or null to read the face's corners.
  bool lists_first(std::size_t slot, std::size_t j, const Local_corners* places) const
  {
    const auto smaller = [&](std::uint32_t w) {
      const std::uint32_t other = slot_of_index(w);
      return w != r_.free_index[slot] && other != no_slot && other < slot;
    };
    if(places)
    {
      const Index_span ring = this->ring(slot);
      for(std::uint8_t place : places[j])
        if(place != no_local_corner && place != 0 && smaller(ring[place - 1])) return false;
      return true;
    }
    for(std::uint32_t w : corners_of(r_.star.values[r_.star_begin(slot) + j]))
      if(smaller(w)) return false;
    return true;
  }

  bool face_corners_released() const { return face_corners_released_; }

  // Signed quality of face `f` (by index) along the unit vector `n`.
  double signed_quality_of(std::uint32_t f, const Vec3& n) const
  {
    const Index_span c = corners_of(f);
    if(c.size() == 3) return triangle_signed_quality(point(c[0]), point(c[1]), point(c[2]), n);
    return quad_signed_quality(point(c[0]), point(c[1]), point(c[2]), point(c[3]), n);
  }

  // --- the Mesh_access API, over the working positions ---
  const PolygonMesh& mesh() const { return pmesh_; }
  std::uint32_t index(vertex_descriptor v) const { return std::uint32_t(get(vim_, v)); }
  Vec3 position(vertex_descriptor v) const { return point(std::uint32_t(get(vim_, v))); }
  std::size_t degree(face_descriptor f) const { return corners_of(std::uint32_t(get(fim_, f))).size(); }
  void corners(face_descriptor f, Corner_list& out) const
  {
    out.clear();
    for(std::uint32_t i : corners_of(std::uint32_t(get(fim_, f)))) out.push_back(point(i));
  }
  Vec3 vector_area(face_descriptor f) const { return vector_area_of(std::uint32_t(get(fim_, f))); }

private:
  const PolygonMesh& pmesh_;
  VertexPointMap vpm_;
  VertexIndexMap vim_;
  FaceIndexMap fim_;
  Working_points<PolygonMesh, VertexPointMap, VertexIndexMap> points_;
  // Face f's corners are corner_[corner_start_[f] .. corner_start_[f + 1]), or,
  // when every face index has the same number of corners, corner_[d f .. d f + d)
  // with d = uniform_degree_ and no corner_start_ (4 bytes a face less at the
  // peak of a call, issue 6).
  Large_array<std::uint32_t> corner_start_, corner_;
  std::uint32_t uniform_degree_ = 0;
  bool face_corners_released_ = false;
  std::size_t face_count_after_release_ = 0;
  const Large_array<Vec3f>* reference_normals_ = nullptr;

  // The corners of every face, on all TBB threads, when the face indices are
  // 0 .. face_count - 1 and every face has as many corners as the first (a
  // triangle or a quad mesh); false, with nothing kept, otherwise.
  bool read_uniform_corners_in_parallel(std::size_t face_count)
  {
#ifdef CGAL_LINKED_WITH_TBB
    const Blocked_walk<typename GT::face_iterator> face_walk(faces(pmesh_));
    if(face_walk.size() != face_count || face_count == 0) return false;
    const std::size_t d = halfedges_around_face(halfedge(*faces(pmesh_).begin(), pmesh_), pmesh_).size();
    if(d == 0 || d > 0xFFFF) return false;
    corner_.assign(d * face_count, 0);
    std::atomic<bool> uniform(true);
    face_walk.for_each(true, [&](face_descriptor face) {
      const std::size_t f = get(fim_, face);
      if(f >= face_count)
      {
        uniform = false;
        return;
      }
      std::size_t k = 0;
      for(halfedge_descriptor h : halfedges_around_face(halfedge(face, pmesh_), pmesh_))
      {
        if(k < d) corner_[d * f + k] = std::uint32_t(get(vim_, target(h, pmesh_)));
        ++k;
      }
      if(k != d) uniform = false;
    });
    if(!uniform)
    {
      Large_array<std::uint32_t>().swap(corner_);
      return false;
    }
    uniform_degree_ = std::uint32_t(d);
    Large_array<std::uint32_t>().swap(corner_start_);
    return true;
#else
    (void)face_count;
    return false;
#endif
  }
  // The slot of every free vertex's index (the others keep theirs, `no_slot`).
  // The free vertices are distinct, so each slot writes an entry of its own.
  void index_the_slots(bool parallel)
  {
    for_each_index(r_.free_index.size(), parallel,
                   [&](std::size_t slot) { slot_of_index_[r_.free_index[slot]] = std::uint32_t(slot); });
  }
  void drop_corner_starts_if_uniform()
  {
    corner_.shrink_to_fit(); // reserved for triangles: quads overran it
    const std::size_t faces = corner_start_.size() - 1;
    if(faces == 0) return;
    const std::uint32_t d = corner_start_[1] - corner_start_[0];
    if(d == 0 || std::size_t(d) * faces != corner_.size()) return;
    for(std::size_t f = 0; f < faces; ++f)
      if(corner_start_[f] != d * f) return;
    uniform_degree_ = d;
    Large_array<std::uint32_t>().swap(corner_start_);
  }
  // The halfedges pointing to one vertex, in the order halfedges_around_target() gives them.
  using Halfedges_in = boost::container::small_vector<halfedge_descriptor, 16>;
  // How many walks around vertices gather_halfedges_in() interleaves.
  static constexpr std::size_t walks_at_once = 8;

  // The halfedges pointing to each of `vertices[0 .. count - 1]` (count at most
  // walks_at_once), into `around[k]`, in the order of halfedges_around_target().
  // A walk around a vertex is a chain of dependent loads, each step the next
  // halfedge of the last one, and on a large mesh most steps miss the caches:
  // one walk at a time waits for every miss in turn. Taking one step of each of
  // several walks in turn lets their misses overlap, and so do the loads of
  // the faces' corners, started here (issue 6: at a million vertices, the walks
  // one at a time were about half of the set-up).
  void gather_halfedges_in(const vertex_descriptor* vertices, std::size_t count, Halfedges_in* around) const
  {
    std::array<halfedge_descriptor, walks_at_once> first, at;
    std::size_t open = 0;
    for(std::size_t k = 0; k < count; ++k)
    {
      around[k].clear();
      first[k] = at[k] = halfedge(vertices[k], pmesh_);
      ++open;
    }
    std::array<bool, walks_at_once> closed{};
    while(open != 0)
      for(std::size_t k = 0; k < count; ++k)
      {
        if(closed[k]) continue;
        around[k].push_back(at[k]);
        // record() reads the corners of this face next: their load starts now.
        if(!is_border(at[k], pmesh_)) prefetch_corners_of(std::uint32_t(get(fim_, face(at[k], pmesh_))));
        at[k] = opposite(next(at[k], pmesh_), pmesh_);
        if(at[k] == first[k])
        {
          closed[k] = true;
          --open;
        }
      }
  }

  // Counts h, a halfedge pointing to the walked vertex, in `kind` when it is a
  // curve edge (see Vertex_kind).
  template <class IsCurveEdge>
  void note_curve_edge(halfedge_descriptor h, const IsCurveEdge& is_curve_edge, Vertex_kind& kind) const
  {
    if(!is_curve_edge(h)) return;
    if(kind.curve_edges < 2) kind.curve[kind.curve_edges] = std::uint32_t(get(vim_, source(h, pmesh_)));
    ++kind.curve_edges;
  }
  // Closes the records of the walked vertex `v` (index `self`), of layout `layout`.
  static void close_vertex_record(Free_vertex_records& r, vertex_descriptor v, std::uint32_t self, Star_layout layout)
  {
    r.layout.push_back(layout);
    r.stored_vertices += layout == STORED;
    if constexpr(!descriptor_from_index) r.free_vertex.push_back(v);
    else (void)v;
    r.free_index.push_back(self);
    if(!r.curve.empty()) r.curve.push_back({no_slot, no_slot});
  }

  // The records of `v` when its faces are a closed fan of at most max_fan
  // triangles, each holding `v` once, around a ring of distinct vertices: the
  // usual interior vertex of a triangle mesh. They are those record() makes
  // (a FAN layout), found without its search of the ring for every corner:
  // in such a fan the corner before `v` in each face is the one after it in
  // the face before, so the ring is the corner after `v` in each face but the
  // last, with the corner before it in the first face second (see
  // fan_places()); only its distinctness is checked (issue 6: the walks are
  // the largest part of the set-up). Returns false, with nothing recorded
  // and `kind` as it was, for any other vertex.
  template <class IsCurveEdge>
  bool record_triangle_fan(Free_vertex_records& r, vertex_descriptor v, std::uint32_t self, const Halfedges_in& around,
                           const IsCurveEdge& is_curve_edge, Vertex_kind& kind) const
  {
    const std::size_t n = around.size();
    if(uniform_degree_ != 3 || n < 3 || n > max_fan) return false;
    std::uint32_t face_of[max_fan], after[max_fan], before[max_fan];
    std::uint32_t rotations = 0;
    for(std::size_t j = 0; j < n; ++j)
    {
      const halfedge_descriptor h = around[j];
      if(is_border(h, pmesh_)) return false;
      const std::uint32_t f = std::uint32_t(get(fim_, face(h, pmesh_)));
      const Index_span c = corners_of(f);
      // Where `v` stands among the corners; it must stand there once.
      const unsigned at = c[0] == self ? 0u : c[1] == self ? 1u : 2u;
      const std::uint32_t next = c[at == 2 ? 0 : at + 1], previous = c[at == 0 ? 2 : at - 1];
      if(c[at] != self || next == self || previous == self) return false;
      face_of[j] = f;
      after[j] = next;
      before[j] = previous;
      rotations |= std::uint32_t(at) << (2 * j);
    }
    // The fan closes: each face begins where the one before ends.
    for(std::size_t j = 1; j < n; ++j)
      if(before[j] != after[j - 1]) return false;
    if(after[n - 1] != before[0]) return false;
    // Its ring, in link order, holds each vertex once.
    std::uint32_t ring[max_fan];
    ring[0] = after[0];
    ring[1] = before[0];
    for(std::size_t j = 1; j + 1 < n; ++j) ring[j + 1] = after[j];
    for(std::size_t a = 0; a < n; ++a)
      for(std::size_t b = a + 1; b < n; ++b)
        if(ring[a] == ring[b]) return false;

    for(halfedge_descriptor h : around) note_curve_edge(h, is_curve_edge, kind);
    // Row by row rather than entry by entry: push_back was not inlined here,
    // a call per entry (issue 6).
    r.ring.values.insert(r.ring.values.end(), ring, ring + n);
    r.push_joined_edges(n); // the ring of a triangle fan is its edge neighbours
    r.star.values.insert(r.star.values.end(), face_of, face_of + n);
    r.ring.close_row();
    if(!r.star.start.empty()) r.star.start.push_back(std::uint32_t(r.star.values.size()));
    const std::size_t slot = r.free_index.size();
    if(r.fan_rotation.empty()) r.fan_rotation.assign(slot, 0);
    r.fan_rotation.push_back(rotations);
    if(!r.star_corner.empty())
    {
      // Stored places are kept for every entry from the first STORED vertex on.
      const Star_places implied{nullptr, rotations, std::uint32_t(n)};
      for(std::size_t j = 0; j < n; ++j) r.star_corner.push_back(implied[j]);
    }
    close_vertex_record(r, v, self, FAN);
    return true;
  }

  // One walk around `v`, whose incoming halfedges are `around` (see
  // gather_halfedges_in()): appends its records to `r` (see add_and_classify()).
  template <class IsCurveEdge>
  void record(Free_vertex_records& r, vertex_descriptor v, const Halfedges_in& around, const IsCurveEdge& is_curve_edge,
              Vertex_kind& kind) const
  {
    kind = Vertex_kind();
    const std::uint32_t self = std::uint32_t(get(vim_, v));
    if(!general_walks_only_ && record_triangle_fan(r, v, self, around, is_curve_edge, kind)) return;
    const std::size_t first = r.ring.values.size();
    bool local = true;
    // This vertex's places, kept here until its layout is known.
    boost::container::small_vector<Local_corners, max_fan> places;
    std::uint32_t rotations = 0;
    bool fan = true; // so far, a fan of triangles (see Star_layout)
    for(halfedge_descriptor h : around)
    {
      note_curve_edge(h, is_curve_edge, kind);
      if(is_border(h, pmesh_))
      {
        kind.on_border = true;
        continue;
      }
      const std::uint32_t f = std::uint32_t(get(fim_, face(h, pmesh_)));
      r.star.values.push_back(f);
      // The face's corners as places in the patch (0: v itself, 1 + k: ring[k]),
      // in the order of corners_of(f).
      // Built in a word, byte i for corner i, and written out once (see Star_places::operator[]).
      std::uint32_t lc_word = 0xFFFFFFFFu;
      const Index_span c = corners_of(f);
      local = local && c.size() <= 4;
      // Around the face from v, so that the ring is in link order.
      // The corner indices wrap around by comparison, not by `%`: a division
      // (tens of cycles) per use, a dozen uses per face, the walks of every
      // vertex. A triangle takes the same steps with its degree known at
      // compile time, unrolled (issue 6: the walks of a triangle mesh).
      std::size_t from = 0;
      const auto walk_corners = [&](auto degree) {
        const std::size_t d = decltype(degree)::value != 0 ? std::size_t(decltype(degree)::value) : c.size();
        from = 0;
        while(from != d && c[from] != self) ++from;
        if(from == d) from = 0;
        for(std::size_t t = 0, i = from; t < d; ++t, i = i + 1 == d ? 0 : i + 1)
        {
          const std::uint32_t w = c[i];
          std::size_t place = 0;
          if(w != self)
          {
            // w is an edge neighbour when it comes just before or after v around f.
            const bool edge = c[i + 1 == d ? 0 : i + 1] == self || c[i == 0 ? d - 1 : i - 1] == self;
            // Its place: where the ring so far holds it (a short loop, inlined).
            std::size_t k = first;
            const std::size_t ring_end = r.ring.values.size();
            while(k != ring_end && r.ring.values[k] != w) ++k;
            place = k - first + 1;
            if(k == ring_end)
            {
              r.ring.values.push_back(w);
              r.push_joined(edge);
            }
            else if(edge) // a diagonal of one quad can be an edge of another face
            {
              if(!r.joined_by_edge.empty()) r.joined_by_edge[k] = 1;
            }
          }
          if(place >= no_local_corner) local = false;
          if(i < 4 && local) lc_word = (lc_word & ~(0xFFu << (8 * i))) | (std::uint32_t(place) << (8 * i));
        }
      };
      if(c.size() == 3)
        walk_corners(std::integral_constant<std::size_t, 3>());
      else
        walk_corners(std::integral_constant<std::size_t, 0>());
      const std::size_t j = places.size();
      places.push_back(Local_corners{{std::uint8_t(lc_word), std::uint8_t(lc_word >> 8), std::uint8_t(lc_word >> 16),
                                      std::uint8_t(lc_word >> 24)}});
      fan = fan && c.size() == 3 && j < max_fan;
      if(fan) rotations |= std::uint32_t(from) << (2 * j);
    }
    r.ring.close_row();
    // A fan closes: n faces, n ring entries, and the places it implies (the
    // decoding of Star_places) are the ones just recorded.
    const std::size_t n = places.size(); // the star entries of this vertex
    const bool unlike = n != r.ring.values.size() - first;
    if(!r.star.start.empty())
      r.star.start.push_back(std::uint32_t(r.star.values.size()));
    else if(unlike)
    {
      // The rows so far are alike: this one starts where its ring row does.
      r.star_rows_from = r.free_index.size();
      r.star.start.push_back(r.ring.start[r.star_rows_from]);
      r.star.start.push_back(std::uint32_t(r.star.values.size()));
    }
    r.unlike_rows += unlike;
    fan = fan && local && n >= 3 && !unlike;
    const Star_places implied{nullptr, rotations, std::uint32_t(n)};
    for(std::size_t j = 0; fan && j < n; ++j) fan = implied[j] == places[j];
    const std::size_t slot = r.free_index.size();
    if(fan)
    {
      if(r.fan_rotation.empty()) r.fan_rotation.assign(slot, 0);
      r.fan_rotation.push_back(rotations);
    }
    else if(!r.fan_rotation.empty())
      r.fan_rotation.push_back(0);
    if(!fan && local && r.star_corner.empty()) r.star_corner_first = r.star.values.size() - n;
    if(!r.star_corner.empty() || (!fan && local)) r.star_corner.insert(r.star_corner.end(), places.begin(), places.end());
    close_vertex_record(r, v, self, fan ? FAN : local ? STORED : FACE_RECORDS);
  }

  Free_vertex_records r_;
  Large_array<std::uint32_t> slot_of_index_;
  bool general_walks_only_ = false;

public:
  // Records every vertex added from now on with the general walk of record(),
  // also a closed fan of triangles (for the test that both give the same records).
  void use_general_walks_only() { general_walks_only_ = true; }
};

// The centroid of the edge neighbours of the free vertex of `slot`, moved into
// the plane through `p` normal to the unit vector `normal`; false when the
// vertex has no edge neighbour. The untangling step and the centroid fallback
// go there, and centroid_blend() (trapezium_rule.h) part of the way.
template <class Compact>
bool tangential_centroid_of(const Compact& cm, std::size_t slot, const Vec3& p, const Vec3& normal, Vec3& target)
{
  const Index_span ring = cm.ring(slot);
  Vec3 centroid;
  std::size_t count = 0;
  for(std::size_t k = 0; k < ring.size(); ++k)
    if(cm.joined_by_edge(slot, k))
    {
      centroid += cm.point(ring[k]);
      ++count;
    }
  if(count == 0) return false;
  const Vec3 move = centroid * (1.0 / double(count)) - p;
  target = p + move - normal * dot(move, normal);
  return true;
}

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_COMPACT_MESH_H
