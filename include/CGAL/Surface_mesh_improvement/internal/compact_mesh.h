// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_COMPACT_MESH_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_COMPACT_MESH_H

#include <CGAL/Surface_mesh_improvement/internal/mesh_access.h>
#include <CGAL/Surface_mesh_improvement/internal/signed_quality_kernels.h>
#include <CGAL/Surface_mesh_improvement/internal/vec3.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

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
  std::vector<std::uint32_t> start{0};
  std::vector<std::uint32_t> values;

  void close_row() { start.push_back(std::uint32_t(values.size())); }
  Index_span row(std::size_t r) const { return {values.data() + start[r], values.data() + start[r + 1]}; }
};

// The working copy the engine moves vertices in: positions in one flat array,
// and the connectivity the smoothers need (neighbours, stars, face corners) as
// index arrays built once per call. Reading flat arrays instead of circulating
// the face graph is what makes a pass fast on any FaceGraph; the positions are
// written back through the point map at the end, for the moved vertices only.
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

  Compact_mesh(const PolygonMesh& pmesh, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim)
    : pmesh_(pmesh), vpm_(vpm), vim_(vim), fim_(fim)
  {
    position_.resize(index_bound(vertices(pmesh), vim));
    for(vertex_descriptor v : vertices(pmesh)) position_[get(vim, v)] = to_vec3(get(vpm, v));
    const std::size_t face_count = index_bound(faces(pmesh), fim);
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
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, pmesh), pmesh))
        corner_.push_back(std::uint32_t(get(vim, target(h, pmesh))));
      corner_start_.push_back(std::uint32_t(corner_.size()));
    }
    if(in_order && corner_start_.size() == face_count + 1) return;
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
  }

  // Adds `v` as a free vertex: records its neighbours (the vertices of the
  // faces around it, in link order, each once, flagged when joined to `v` by an
  // edge) and its star faces. Returns its slot, the row of these records.
  // A vertex on a curve (a feature line, or the border when it may slide) gives
  // its two neighbours along the curve: it will move along their chord only.
  std::size_t add_free_vertex(vertex_descriptor v, std::uint32_t curve_a = no_slot, std::uint32_t curve_b = no_slot)
  {
    Vertex_kind kind;
    const std::size_t slot = add_and_classify(v, [](halfedge_descriptor) { return false; }, kind);
    curve_[slot] = {curve_a, curve_b};
    return slot;
  }

  // What one walk around a vertex tells about its place on the surface.
  struct Vertex_kind
  {
    bool on_border = false;     // an incoming halfedge is a border halfedge
    int curve_edges = 0;        // incident edges for which the caller's predicate held
    std::uint32_t curve[2] = {no_slot, no_slot}; // the other ends (vertex indices) of the first two
  };

  // Adds `v` as add_free_vertex() does (not on a curve) and, in the same walk
  // around it, fills `kind`; `is_curve_edge(h)` is asked for each halfedge h
  // pointing to `v`. A caller that finds `v` should not move takes the record
  // back with drop_last_free_vertex(). One walk instead of two: at a million
  // vertices the walks over the face graph are most of the set-up.
  template <class IsCurveEdge>
  std::size_t add_and_classify(vertex_descriptor v, const IsCurveEdge& is_curve_edge, Vertex_kind& kind)
  {
    kind = Vertex_kind();
    curve_.push_back({no_slot, no_slot});
    const std::uint32_t self = std::uint32_t(get(vim_, v));
    const std::size_t first = ring_.values.size();
    bool local = true;
    for(halfedge_descriptor h : halfedges_around_target(halfedge(v, pmesh_), pmesh_))
    {
      if(is_curve_edge(h))
      {
        if(kind.curve_edges < 2) kind.curve[kind.curve_edges] = std::uint32_t(get(vim_, source(h, pmesh_)));
        ++kind.curve_edges;
      }
      if(is_border(h, pmesh_))
      {
        kind.on_border = true;
        continue;
      }
      const std::uint32_t f = std::uint32_t(get(fim_, face(h, pmesh_)));
      star_.values.push_back(f);
      // The face's corners as places in the patch (0: v itself, 1 + k: ring[k]),
      // in the order of corners_of(f).
      Local_corners lc;
      lc.fill(no_local_corner);
      const Index_span c = corners_of(f);
      local = local && c.size() <= lc.size();
      // Around the face from v, so that the ring is in link order.
      const std::size_t from = std::size_t(std::find(c.begin(), c.end(), self) - c.begin()) % c.size();
      for(std::size_t t = 0; t < c.size(); ++t)
      {
        const std::size_t i = (from + t) % c.size();
        const std::uint32_t w = c[i];
        std::size_t place = 0;
        if(w != self)
        {
          // w is an edge neighbour when it comes just before or after v around f.
          const bool edge = c[(i + 1) % c.size()] == self || c[(i + c.size() - 1) % c.size()] == self;
          const auto known = std::find(ring_.values.begin() + first, ring_.values.end(), w);
          place = std::size_t(known - ring_.values.begin()) - first + 1;
          if(known == ring_.values.end())
          {
            ring_.values.push_back(w);
            joined_by_edge_.push_back(edge);
          }
          else if(edge) // a diagonal of one quad can be an edge of another face
            joined_by_edge_[std::size_t(known - ring_.values.begin())] = 1;
        }
        if(place >= no_local_corner) local = false;
        if(i < lc.size() && local) lc[i] = std::uint8_t(place);
      }
      star_corner_.push_back(lc);
    }
    ring_.close_row();
    star_.close_row();
    has_local_star_.push_back(local);
    free_vertex_.push_back(v);
    free_index_.push_back(self);
    if(slot_of_index_.empty()) slot_of_index_.assign(position_.size(), no_slot);
    slot_of_index_[self] = std::uint32_t(free_vertex_.size() - 1);
    return free_vertex_.size() - 1;
  }

  // Takes back the record of the last free vertex added.
  void drop_last_free_vertex()
  {
    const std::size_t slot = free_vertex_.size() - 1;
    ring_.values.resize(ring_.start[slot]);
    joined_by_edge_.resize(ring_.start[slot]);
    ring_.start.pop_back();
    star_.values.resize(star_.start[slot]);
    star_corner_.resize(star_.start[slot]);
    star_.start.pop_back();
    has_local_star_.pop_back();
    slot_of_index_[free_index_[slot]] = no_slot;
    free_vertex_.pop_back();
    free_index_.pop_back();
    curve_.pop_back();
  }

  // Makes the vertex of `slot` slide along the curve through vertex indices `a` and `b`.
  void set_curve(std::size_t slot, std::uint32_t a, std::uint32_t b) { curve_[slot] = {a, b}; }

  // Room for about `free_vertices` free vertices with `ring_entries` ring (and star) entries in all.
  void reserve(std::size_t free_vertices, std::size_t ring_entries)
  {
    ring_.start.reserve(free_vertices + 1);
    star_.start.reserve(free_vertices + 1);
    ring_.values.reserve(ring_entries);
    star_.values.reserve(ring_entries);
    joined_by_edge_.reserve(ring_entries);
    star_corner_.reserve(ring_entries);
    free_vertex_.reserve(free_vertices);
    free_index_.reserve(free_vertices);
    curve_.reserve(free_vertices);
    has_local_star_.reserve(free_vertices);
  }

  static constexpr std::uint32_t no_slot = 0xFFFFFFFFu;

  // A star face's corners as places in its vertex's patch (see patch_point());
  // `no_local_corner` pads a triangle's fourth corner.
  using Local_corners = std::array<std::uint8_t, 4>;
  static constexpr std::uint8_t no_local_corner = 0xFF;

  // The slot of a free vertex, `no_slot` for the others.
  std::uint32_t slot_of(vertex_descriptor v) const
  {
    return slot_of_index_.empty() ? no_slot : slot_of_index_[get(vim_, v)];
  }
  std::uint32_t slot_of_index(std::uint32_t i) const { return slot_of_index_.empty() ? no_slot : slot_of_index_[i]; }

  // The two curve neighbours (vertex indices) of a sliding vertex; `no_slot` for a surface vertex.
  std::array<std::uint32_t, 2> curve(std::size_t slot) const { return curve_[slot]; }
  bool on_curve(std::size_t slot) const { return curve_[slot][0] != no_slot; }

  // --- the fast API, by indices ---
  std::size_t number_of_free_vertices() const { return free_vertex_.size(); }
  vertex_descriptor free_vertex(std::size_t slot) const { return free_vertex_[slot]; }
  std::uint32_t free_index(std::size_t slot) const { return free_index_[slot]; }
  Index_span ring(std::size_t slot) const { return ring_.row(slot); }
  bool joined_by_edge(std::size_t slot, std::size_t k) const { return joined_by_edge_[ring_.start[slot] + k] != 0; }
  Index_span star(std::size_t slot) const { return star_.row(slot); }
  Index_span corners_of(std::uint32_t f) const
  {
    return {corner_.data() + corner_start_[f], corner_.data() + corner_start_[f + 1]};
  }
  const Vec3& point(std::uint32_t i) const { return position_[i]; }
  void set_point(std::uint32_t i, const Vec3& p) { position_[i] = p; }

  // The patch of a free vertex: place 0 is the vertex, place 1 + k is ring(slot)[k].
  // Its star faces' corners are stored as places, so that the quality check of a
  // visit reads no face records: the hot loop of every quality-checked smoother.
  const Vec3& patch_point(std::size_t slot, std::size_t place) const
  {
    return position_[place == 0 ? free_index_[slot] : ring_.values[ring_.start[slot] + place - 1]];
  }
  // The star faces' corners of `slot` as places, or null when they do not fit (see Local_corners).
  const Local_corners* star_places(std::size_t slot) const
  {
    return has_local_star_[slot] ? star_corner_.data() + star_.start[slot] : nullptr;
  }
  // Signed quality along `n` of the `j`-th star face of `slot`, at the current positions.
  double star_face_quality(std::size_t slot, std::size_t j, const Vec3& n) const
  {
    if(!has_local_star_[slot]) return signed_quality_of(star_.values[star_.start[slot] + j], n);
    const Local_corners& lc = star_corner_[star_.start[slot] + j];
    const Vec3 &a = patch_point(slot, lc[0]), &b = patch_point(slot, lc[1]), &c = patch_point(slot, lc[2]);
    if(lc[3] == no_local_corner) return triangle_signed_quality(a, b, c, n);
    return quad_signed_quality(a, b, c, patch_point(slot, lc[3]), n);
  }

  // Vector area (twice the area times the unit normal, for a planar face) of face `f` by index.
  Vec3 vector_area_of(std::uint32_t f) const
  {
    const Index_span c = corners_of(f);
    Vec3 n;
    for(std::size_t i = 0; i < c.size(); ++i) n += cross(position_[c[i]], position_[c[(i + 1) % c.size()]]);
    return n;
  }
  std::size_t number_of_vertex_indices() const { return position_.size(); }
  std::size_t number_of_face_indices() const { return corner_start_.size() - 1; }

  // Signed quality of face `f` (by index) along the unit vector `n`.
  double signed_quality_of(std::uint32_t f, const Vec3& n) const
  {
    const Index_span c = corners_of(f);
    if(c.size() == 3) return triangle_signed_quality(position_[c[0]], position_[c[1]], position_[c[2]], n);
    return quad_signed_quality(position_[c[0]], position_[c[1]], position_[c[2]], position_[c[3]], n);
  }

  // --- the Mesh_access API, over the working positions ---
  const PolygonMesh& mesh() const { return pmesh_; }
  std::uint32_t index(vertex_descriptor v) const { return std::uint32_t(get(vim_, v)); }
  Vec3 position(vertex_descriptor v) const { return position_[get(vim_, v)]; }
  std::size_t degree(face_descriptor f) const { return corners_of(std::uint32_t(get(fim_, f))).size(); }
  void corners(face_descriptor f, Corner_list& out) const
  {
    out.clear();
    for(std::uint32_t i : corners_of(std::uint32_t(get(fim_, f)))) out.push_back(position_[i]);
  }
  Vec3 vector_area(face_descriptor f) const { return vector_area_of(std::uint32_t(get(fim_, f))); }

private:
  const PolygonMesh& pmesh_;
  VertexPointMap vpm_;
  VertexIndexMap vim_;
  FaceIndexMap fim_;
  std::vector<Vec3> position_;
  std::vector<std::uint32_t> corner_start_, corner_;
  Index_rows ring_, star_;
  std::vector<std::uint8_t> joined_by_edge_;
  std::vector<Local_corners> star_corner_; // per star entry
  std::vector<std::uint8_t> has_local_star_; // per slot: false when a star face or the ring is too large for places
  std::vector<vertex_descriptor> free_vertex_;
  std::vector<std::uint32_t> free_index_;
  std::vector<std::uint32_t> slot_of_index_;
  std::vector<std::array<std::uint32_t, 2>> curve_;
};

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_COMPACT_MESH_H
