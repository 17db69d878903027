// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_VISIT_SCHEDULE_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_VISIT_SCHEDULE_H

#include <CGAL/Surface_mesh_improvement/internal/index_loop.h>
#include <CGAL/Surface_mesh_improvement/internal/large_array.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// How many free vertices a tile of the visit schedule holds at most, for `n`
// free vertices: 2048, so that the data a tile's visits touch (positions,
// rings, stars, reference normals and qualities: about 150 bytes a vertex)
// stays in a core's L2 cache while the tile's colour classes are swept one
// after the other (issue 6); fewer on a small mesh (about n / 64, at least
// 256), so that a round still holds enough tiles for the threads to share.
// It depends on the mesh only, never on the thread count.
inline std::size_t visit_tile_size(std::size_t n)
{
  return (std::min)(std::size_t(2048), (std::max)(std::size_t(256), n / 64));
}

// The order in which the engine visits the free vertices in a pass.
//
// The free vertices are cut into tiles, connected patches of at most
// `visit_tile_size(n)` vertices grown breadth-first from the smallest slot not
// yet taken. Tiles are coloured so that no two tiles of one colour (one
// *round*) hold neighbours: no vertex of one is in the ring (or in
// `also_apart`) of a vertex of the other. A pass runs the rounds in turn; in a
// round each tile sweeps its own colour classes (vertices of a class share no
// face) in turn, each class in slot order. Tiles of one round touch disjoint
// data, so they may run concurrently with the result of running them one by
// one, in any order: the result is the same for every thread count.
//
// The free vertices get new slots in this order (round by round, tile by tile,
// each tile in the order it grew), so a tile is a range of slots: its records
// are neighbours in memory, and the cache holds them from one class sweep to
// the next. Threads synchronise once per round (with a progress callback, once
// per block of tiles) rather than once per class.
// (Colour classes of the whole mesh, before, read every record of the mesh
// once per class, most of them a cache miss on a large mesh: issue 6.)
struct Visit_schedule
{
  // Tile t holds the slots tile_start[t] .. tile_start[t + 1] - 1.
  Large_array<std::uint32_t> tile_start{0};
  // Round r holds the tiles round_start[r] .. round_start[r + 1] - 1.
  Large_array<std::uint32_t> round_start{0};
  // The class of each slot within its tile. Below the tile size: a greedy
  // colour is at most the number of neighbours coloured before it.
  Large_array<std::uint16_t> colour;
  Large_array<std::uint16_t> classes_of_tile; // how many classes each tile has
  std::size_t classes = 0;                     // the most classes of a tile

  std::size_t number_of_tiles() const { return tile_start.size() - 1; }
  std::size_t number_of_rounds() const { return round_start.size() - 1; }

  // Calls visit(slot, c) for the slots of tile t, class c after class c.
  template <class Visit>
  void for_each_in_tile(std::size_t t, const Visit& visit) const
  {
    for(std::uint16_t c = 0; c < classes_of_tile[t]; ++c)
      for(std::uint32_t slot = tile_start[t]; slot != tile_start[t + 1]; ++slot)
        if(colour[slot] == c) visit(slot, c);
  }
};

// Per-slot rows (may be empty) in a new order of the slots: row i takes the
// row of old slot order[i]. For the per-slot lists that go with the records
// of a Compact_mesh when make_visit_schedule() gives them new slots.
inline void reorder_rows(std::vector<std::vector<std::uint32_t>>& rows, const Large_array<std::uint32_t>& order)
{
  if(rows.empty()) return;
  std::vector<std::vector<std::uint32_t>> to(order.size());
  for(std::size_t i = 0; i < order.size(); ++i) to[i].swap(rows[order[i]]);
  rows.swap(to);
}

// The free neighbours of `slot` in `cm`, as slots: its ring, and what its
// checks read beyond it (`also_apart`, per slot; may be empty).
template <class Compact, class Body>
void for_each_free_neighbour(const Compact& cm, const std::vector<std::vector<std::uint32_t>>& also_apart,
                             std::size_t slot, const Body& body)
{
  for(std::uint32_t w : cm.ring(slot))
  {
    const std::uint32_t other = cm.slot_of_index(w);
    if(other != Compact::no_slot) body(other);
  }
  if(!also_apart.empty())
    for(std::uint32_t w : also_apart[slot])
    {
      const std::uint32_t other = cm.slot_of_index(w);
      if(other != Compact::no_slot) body(other);
    }
}

// The tiles of a visit schedule (see Visit_schedule) and their rounds.
struct Visit_tiles
{
  Large_array<std::uint32_t> grown;         // the slots tile by tile, each tile in the order it was reached
  Large_array<std::uint32_t> tile_first{0}; // tile t is grown[tile_first[t] .. tile_first[t + 1])
  Large_array<std::uint32_t> round_of;      // per tile
  std::size_t rounds = 0;
};

// Grows the tiles breadth-first, on one thread: each step depends on the
// ones before. It only reads `cm`, so that the engine can run it beside the
// reference normals (issue 6: about 0.03 s at 828,673 vertices, on one thread
// in a set-up that otherwise runs on all). `tile_size` 0 stands for
// visit_tile_size(n).
//
// Each tile takes its round as soon as it is grown: the greedy colour, in
// tile order, apart from the rounds of the tiles grown before it that hold a
// neighbour of one of its vertices. When a tile is complete, every neighbour
// of its vertices is in it, in an earlier tile, or in none yet (then in a
// later one, which sees this one as earlier), so the neighbours met while it
// grows, and those of its last vertices, which it is full before reaching,
// are all it needs. (A separate scan of every ring for the earlier tiles,
// after the growth, read the rings and slots again, mostly from memory
// rather than from the cache: issue 6.)
template <class Compact>
Visit_tiles grow_visit_tiles(const Compact& cm, const std::vector<std::vector<std::uint32_t>>& also_apart,
                             std::size_t tile_size = 0)
{
  constexpr std::uint32_t none = 0xFFFFFFFFu;
  const std::size_t n = cm.number_of_free_vertices();
  if(tile_size == 0) tile_size = visit_tile_size(n);
  tile_size = (std::max)(std::min(tile_size, std::size_t(0xFFFF)), std::size_t(1)); // colours fit 16 bits
  Visit_tiles result;
  Large_array<std::uint32_t> tile_of(n, none);
  Large_array<std::uint32_t>& grown = result.grown;
  Large_array<std::uint32_t>& tile_first = result.tile_first;
  Large_array<std::uint32_t>& round_of = result.round_of;
  grown.reserve(n);
  boost::container::small_vector<char, 32> taken_round; // by the earlier neighbours of the tile growing
  for(std::size_t seed = 0; seed < n; ++seed)
  {
    if(tile_of[seed] != none) continue;
    const std::uint32_t tile = std::uint32_t(tile_first.size() - 1);
    const std::size_t first = grown.size();
    taken_round.assign(result.rounds + 1, 0);
    const auto note_earlier = [&](std::uint32_t other) {
      if(tile_of[other] != none && tile_of[other] != tile) taken_round[round_of[tile_of[other]]] = 1;
    };
    tile_of[seed] = tile;
    grown.push_back(std::uint32_t(seed));
    std::size_t next = first;
    for(; next < grown.size() && grown.size() - first < tile_size; ++next)
      for_each_free_neighbour(cm, also_apart, grown[next], [&](std::uint32_t other) {
        note_earlier(other);
        if(tile_of[other] != none || grown.size() - first >= tile_size) return;
        tile_of[other] = tile;
        grown.push_back(other);
      });
    for(; next < grown.size(); ++next) for_each_free_neighbour(cm, also_apart, grown[next], note_earlier);
    std::uint32_t r = 0;
    while(taken_round[r]) ++r;
    round_of.push_back(r);
    result.rounds = (std::max)(result.rounds, std::size_t(r) + 1);
    tile_first.push_back(std::uint32_t(grown.size()));
  }
  return result;
}

// The default of make_visit_schedule()'s `beside`: no step.
struct No_step_beside
{
  void operator()() const {}
};

// Builds the schedule of the free vertices of `cm` from `grown_tiles`, the
// tiles and rounds grow_visit_tiles() gave for the same records and
// `also_apart`, and gives
// the vertices their new slots (see Visit_schedule): `cm`'s records and
// `also_apart` (per slot; may be empty) are reordered, and `reorder(order)`
// is called for the caller's own per-slot data, new slot i being old slot
// order[i]. Deterministic: it depends on the records of `cm` only, not on
// `parallel` (whether the steps that allow it run on all TBB threads).
// `beside()`, if given, runs once the records have their new slots, at the
// same time as the colour classes (with `parallel`): a caller's step that
// needs the new slots but neither the classes nor the ring rows, which the
// classes read (the engine numbers the star faces there: a sequential scan
// that would otherwise hold up the other threads; issue 6).
template <class Compact, class Reorder, class Beside = No_step_beside>
Visit_schedule make_visit_schedule(Compact& cm, std::vector<std::vector<std::uint32_t>>& also_apart, Visit_tiles grown_tiles,
                                   const Reorder& reorder, bool parallel = false, const Beside& beside = Beside())
{
  const std::size_t n = cm.number_of_free_vertices();
  const auto for_each_free_neighbour = [&](std::size_t slot, auto&& body) {
    internal::for_each_free_neighbour(cm, also_apart, slot, body);
  };
  Large_array<std::uint32_t>& grown = grown_tiles.grown;
  const Large_array<std::uint32_t>& tile_first = grown_tiles.tile_first;
  const Large_array<std::uint32_t>& round_of = grown_tiles.round_of;
  const std::size_t tiles = tile_first.size() - 1;

  // The new slots: round by round, tiles in tile order within a round.
  Visit_schedule schedule;
  Large_array<std::uint32_t> by_round(tiles);
  for(std::size_t t = 0; t < tiles; ++t) by_round[t] = std::uint32_t(t);
  std::stable_sort(by_round.begin(), by_round.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return round_of[a] < round_of[b]; });
  Large_array<std::uint32_t> order;
  order.reserve(n);
  for(std::size_t i = 0; i < tiles; ++i)
  {
    const std::uint32_t t = by_round[i];
    order.insert(order.end(), grown.begin() + tile_first[t], grown.begin() + tile_first[t + 1]);
    schedule.tile_start.push_back(std::uint32_t(order.size()));
    if(i + 1 == tiles || round_of[by_round[i + 1]] != round_of[t]) schedule.round_start.push_back(std::uint32_t(i + 1));
  }
  Large_array<std::uint32_t>().swap(grown);
  cm.reorder_free_vertices(order, parallel);
  reorder_rows(also_apart, order);
  reorder(order);
  Large_array<std::uint32_t>().swap(order);

  // Classes within each tile, now a range of slots: greedy in slot order,
  // apart from the neighbours of the same tile coloured before. Tile by tile,
  // in parallel: a tile reads and writes the colours of its own slots only.
  schedule.colour.assign(n, 0);
  Large_array<std::uint16_t>& classes_of_tile = schedule.classes_of_tile;
  classes_of_tile.assign(schedule.number_of_tiles(), 0);
  const auto colour_classes = [&]() {
    for_each_index(schedule.number_of_tiles(), parallel, 1, [&](std::size_t t) {
      const std::uint32_t first = schedule.tile_start[t];
      boost::container::small_vector<char, 32> used;
      std::size_t classes = 1;
      for(std::uint32_t slot = first; slot != schedule.tile_start[t + 1]; ++slot)
      {
        used.assign(classes + 1, 0);
        for_each_free_neighbour(slot, [&](std::uint32_t other) {
          if(other >= first && other < slot) used[schedule.colour[other]] = 1;
        });
        std::size_t c = 0;
        while(used[c]) ++c;
        schedule.colour[slot] = std::uint16_t(c);
        classes = (std::max)(classes, c + 1);
      }
      classes_of_tile[t] = std::uint16_t(classes);
    });
  };
  run_both(parallel, colour_classes, beside);
  schedule.classes = 0;
  for(std::uint16_t c : classes_of_tile) schedule.classes = (std::max)(schedule.classes, std::size_t(c));
  return schedule;
}

// The same, tiles grown first (see grow_visit_tiles(); `tile_size` 0 stands
// for visit_tile_size(n)).
template <class Compact, class Reorder>
Visit_schedule make_visit_schedule(Compact& cm, std::vector<std::vector<std::uint32_t>>& also_apart,
                                   const Reorder& reorder, bool parallel = false, std::size_t tile_size = 0)
{
  Visit_tiles tiles = grow_visit_tiles(cm, also_apart, tile_size);
  return make_visit_schedule(cm, also_apart, std::move(tiles), reorder, parallel);
}

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_VISIT_SCHEDULE_H
