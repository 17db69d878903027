// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_VISIT_SCHEDULE_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_VISIT_SCHEDULE_H

#include <CGAL/Surface_mesh_improvement/internal/index_loop.h>
#include <CGAL/Surface_mesh_improvement/internal/large_array.h>

#include <CGAL/assertions.h>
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
// face) in turn, each class in the order the tile grew. Tiles of one round
// touch disjoint data, so they may run concurrently with the result of running
// them one by one, in any order: the result is the same for every thread count.
//
// The free vertices get new slots in this order (round by round, tile by tile,
// class by class, each class in the order the tile grew), so a tile is a range
// of slots and so is each of its classes: a tile's records are neighbours in
// memory, the cache holds them from one class sweep to the next, and a sweep
// reads its slots one after the other. (With the slots of a tile in the order
// it grew, every sweep scanned the colours of the whole tile for those of its
// class, a branch on the colour of every slot with no pattern to predict:
// issue 6.)
// Threads synchronise once per pass, a tile waiting only for its neighbouring
// tiles of earlier rounds (with a progress callback, once per block of tiles,
// the rounds in turn), rather than once per class.
// (Colour classes of the whole mesh, before, read every record of the mesh
// once per class, most of them a cache miss on a large mesh: issue 6.)
struct Visit_schedule
{
  // Tile t holds the slots tile_start[t] .. tile_start[t + 1] - 1.
  Large_array<std::uint32_t> tile_start{0};
  // Round r holds the tiles round_start[r] .. round_start[r + 1] - 1.
  Large_array<std::uint32_t> round_start{0};
  // The class of each slot within its tile, non-decreasing along a tile. Below
  // the tile size: a greedy colour is at most the number of neighbours
  // coloured before it.
  Large_array<std::uint16_t> colour;
  Large_array<std::uint16_t> classes_of_tile; // how many classes each tile has
  std::size_t classes = 0;                     // the most classes of a tile
  // The tiles next to each tile (a vertex of one in the ring, or in
  // `also_apart`, of a vertex of the other) in later rounds: tile t's are
  // later_neighbour[later_start[t] .. later_start[t + 1]). earlier_neighbours[t]
  // counts those in earlier rounds. Tiles of one round are never next to each
  // other. A tile may run as soon as its earlier neighbours have: the other
  // tiles touch none of its data (the engine's passes, move_nodes()).
  Large_array<std::uint32_t> later_start{0}, later_neighbour;
  Large_array<std::uint32_t> earlier_neighbours;

  std::size_t number_of_tiles() const { return tile_start.size() - 1; }
  std::size_t number_of_rounds() const { return round_start.size() - 1; }

  // Calls visit(slot, c) for the slots of tile t, class c after class c.
  template <class Visit>
  void for_each_in_tile(std::size_t t, const Visit& visit) const
  {
    for(std::uint32_t slot = tile_start[t]; slot != tile_start[t + 1]; ++slot) visit(slot, colour[slot]);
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

// The tiles of a visit schedule (see Visit_schedule), their rounds and their
// colour classes, by the slots the vertices have before the schedule.
struct Visit_tiles
{
  Large_array<std::uint32_t> grown;           // the slots tile by tile, each tile in the order it was reached
  Large_array<std::uint32_t> tile_first{0};   // tile t is grown[tile_first[t] .. tile_first[t + 1])
  Large_array<std::uint32_t> round_of;        // per tile
  Large_array<std::uint16_t> colour;          // per slot: its class within its tile
  Large_array<std::uint16_t> classes_of_tile; // per tile
  // Tile t is next to the tiles grown before it of earlier[earlier_start[t] .. earlier_start[t + 1]).
  Large_array<std::uint32_t> earlier_start{0}, earlier;
};

// Grows the tiles breadth-first, on one thread: each step depends on the
// ones before. It only reads `cm`, so that the engine can run it beside the
// reference normals (issue 6: the growth alone took 0.04 to 0.05 s at 828,673
// vertices, on one thread in a set-up that otherwise runs on all).
// `tile_size` 0 stands for visit_tile_size(n).
//
// Each tile takes its round as soon as it is grown: the greedy colour, in
// tile order, apart from the rounds of the tiles grown before it that hold a
// neighbour of one of its vertices. When a tile is complete, every neighbour
// of its vertices is in it, in an earlier tile, or in none yet (then in a
// later one, which sees this one as earlier), so the neighbours met while it
// grows, and those of its last vertices, which it is full before reaching,
// are all it needs. Each vertex takes its class in the same scan of its
// neighbours: the greedy colour, in the order the tile grew, apart from the
// vertices of the tile reached and coloured before it (those reached after
// it have no colour yet). (Separate scans of every ring for the earlier
// tiles and for the classes, after the growth, read the rings and slots
// again, mostly from memory rather than from the cache: issue 6.)
template <class Compact>
Visit_tiles grow_visit_tiles(const Compact& cm, const std::vector<std::vector<std::uint32_t>>& also_apart,
                             std::size_t tile_size = 0)
{
  constexpr std::uint32_t none = 0xFFFFFFFFu;
  const std::size_t n = cm.number_of_free_vertices();
  if(tile_size == 0) tile_size = visit_tile_size(n);
  tile_size = (std::max)(std::min(tile_size, std::size_t(0xFFFF)), std::size_t(1)); // colours fit 16 bits
  constexpr std::uint16_t no_colour = 0xFFFFu;
  Visit_tiles result;
  Large_array<std::uint32_t> tile_of(n, none);
  Large_array<std::uint32_t>& grown = result.grown;
  Large_array<std::uint32_t>& tile_first = result.tile_first;
  Large_array<std::uint32_t>& round_of = result.round_of;
  Large_array<std::uint16_t>& colour = result.colour;
  colour.assign(n, no_colour);
  // Every free vertex joins one tile: `grown` is written by index up to
  // grown_end (push_back was a call per vertex here, not inlined).
  grown.assign(n, 0);
  std::size_t grown_end = 0;
  boost::container::small_vector<char, 32> taken_round; // by the earlier neighbours of the tile growing
  boost::container::small_vector<char, 32> taken_colour; // by the neighbours of the vertex being coloured
  Large_array<std::uint32_t> listed_by; // per tile: the last tile that listed it as an earlier neighbour
  std::size_t rounds = 0;
  for(std::size_t seed = 0; seed < n; ++seed)
  {
    if(tile_of[seed] != none) continue;
    const std::uint32_t tile = std::uint32_t(tile_first.size() - 1);
    listed_by.push_back(none);
    const std::size_t first = grown_end;
    taken_round.assign(rounds + 1, 0);
    std::size_t classes = 1;
    tile_of[seed] = tile;
    grown[grown_end++] = std::uint32_t(seed);
    for(std::size_t next = first; next < grown_end; ++next)
    {
      // The rings of the vertices waiting in line are read soon: their loads
      // start now, in steps (see Compact_mesh::prefetch_ring_start()), while
      // this one's neighbours are taken. (At 828,673 vertices on one thread
      // the growth took 0.043 s without, 0.030 to 0.032 s with them.)
      if(next + 16 < grown_end) cm.prefetch_ring_start(grown[next + 16]);
      if(next + 8 < grown_end) cm.prefetch_ring(grown[next + 8]);
      if(next + 4 < grown_end) cm.prefetch_slots_of_ring(grown[next + 4]);
      taken_colour.assign(classes + 1, 0);
      for_each_free_neighbour(cm, also_apart, grown[next], [&](std::uint32_t other) {
        const std::uint32_t other_tile = tile_of[other];
        if(other_tile == tile)
        {
          if(colour[other] != no_colour) taken_colour[colour[other]] = 1;
        }
        else if(other_tile != none)
        {
          taken_round[round_of[other_tile]] = 1;
          if(listed_by[other_tile] != tile)
          {
            listed_by[other_tile] = tile;
            result.earlier.push_back(other_tile);
          }
        }
        else if(grown_end - first < tile_size)
        {
          tile_of[other] = tile;
          grown[grown_end++] = other;
        }
      });
      std::uint16_t c = 0;
      while(taken_colour[c]) ++c;
      colour[grown[next]] = c;
      classes = (std::max)(classes, std::size_t(c) + 1);
    }
    std::uint32_t r = 0;
    while(taken_round[r]) ++r;
    round_of.push_back(r);
    rounds = (std::max)(rounds, std::size_t(r) + 1);
    result.classes_of_tile.push_back(std::uint16_t(classes));
    tile_first.push_back(std::uint32_t(grown_end));
    result.earlier_start.push_back(std::uint32_t(result.earlier.size()));
  }
  CGAL_assertion(grown_end == n);
  return result;
}

// Builds the schedule of the free vertices of `cm` from `grown_tiles`, the
// tiles, rounds and classes grow_visit_tiles() gave for the same records and
// `also_apart`, and gives the vertices their new slots (see Visit_schedule):
// `cm`'s records and `also_apart` (per slot; may be empty) are reordered, and
// `reorder(order)` is called for the caller's own per-slot data, new slot i
// being old slot order[i]. Deterministic: it depends on the records of `cm`
// only, not on `parallel` (whether the steps that allow it run on all TBB
// threads).
template <class Compact, class Reorder>
Visit_schedule make_visit_schedule(Compact& cm, std::vector<std::vector<std::uint32_t>>& also_apart, Visit_tiles grown_tiles,
                                   const Reorder& reorder, bool parallel = false)
{
  const std::size_t n = cm.number_of_free_vertices();
  const Large_array<std::uint32_t>& grown = grown_tiles.grown;
  const Large_array<std::uint32_t>& tile_first = grown_tiles.tile_first;
  const Large_array<std::uint32_t>& round_of = grown_tiles.round_of;
  const Large_array<std::uint16_t>& colour_of = grown_tiles.colour;
  const std::size_t tiles = tile_first.size() - 1;

  // The new slots: round by round, tiles in tile order within a round, and
  // within a tile class by class, each class in the order the tile grew.
  Visit_schedule schedule;
  Large_array<std::uint32_t> by_round(tiles);
  for(std::size_t t = 0; t < tiles; ++t) by_round[t] = std::uint32_t(t);
  std::stable_sort(by_round.begin(), by_round.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return round_of[a] < round_of[b]; });
  schedule.classes_of_tile.assign(tiles, 0);
  // Where each tile goes, and where its class sizes go in `class_size`: the
  // slots of every class, tile after tile in the new order (a few per tile).
  // The colours by new slot follow from them once the records are copied, so
  // that they are not held while the copies are (issue 6: the peak memory of
  // a call).
  Large_array<std::uint32_t> class_size_first(1, 0);
  for(std::size_t i = 0; i < tiles; ++i)
  {
    const std::uint32_t t = by_round[i];
    schedule.tile_start.push_back(schedule.tile_start.back() + (tile_first[t + 1] - tile_first[t]));
    schedule.classes_of_tile[i] = grown_tiles.classes_of_tile[t];
    schedule.classes = (std::max)(schedule.classes, std::size_t(schedule.classes_of_tile[i]));
    class_size_first.push_back(class_size_first.back() + schedule.classes_of_tile[i]);
    if(i + 1 == tiles || round_of[by_round[i + 1]] != round_of[t]) schedule.round_start.push_back(std::uint32_t(i + 1));
  }
  // The neighbouring tiles in the new order of the tiles, from the earlier
  // ones each tile met while it grew: of two neighbours, the one of the later
  // round waits for the other.
  {
    Large_array<std::uint32_t> new_of(tiles);
    for(std::size_t i = 0; i < tiles; ++i) new_of[by_round[i]] = std::uint32_t(i);
    schedule.earlier_neighbours.assign(tiles, 0);
    Large_array<std::uint32_t> later_count(tiles + 1, 0);
    const auto for_each_pair = [&](const auto& body) { // body(first, then), by new index
      for(std::size_t t = 0; t < tiles; ++t)
        for(std::uint32_t k = grown_tiles.earlier_start[t]; k < grown_tiles.earlier_start[t + 1]; ++k)
        {
          const std::uint32_t e = grown_tiles.earlier[k];
          if(round_of[e] < round_of[t])
            body(new_of[e], new_of[t]);
          else
            body(new_of[t], new_of[e]);
        }
    };
    for_each_pair([&](std::uint32_t first, std::uint32_t then) {
      ++later_count[first + 1];
      ++schedule.earlier_neighbours[then];
    });
    for(std::size_t i = 0; i < tiles; ++i) later_count[i + 1] += later_count[i];
    schedule.later_start = later_count;
    schedule.later_neighbour.resize(later_count[tiles]);
    for_each_pair([&](std::uint32_t first, std::uint32_t then) { schedule.later_neighbour[later_count[first]++] = then; });
  }
  // Each tile's slots, class by class (a counting sort), tile by tile in
  // parallel: a tile writes its own ranges only.
  Large_array<std::uint32_t> order(n), class_size(class_size_first.back());
  for_each_index(tiles, parallel, 1, [&](std::size_t i) {
    const std::uint32_t t = by_round[i];
    const std::size_t classes = schedule.classes_of_tile[i];
    boost::container::small_vector<std::uint32_t, 32> class_next(classes + 1, 0); // where the next slot of each class goes
    for(std::size_t k = tile_first[t]; k < tile_first[t + 1]; ++k) ++class_next[colour_of[grown[k]] + 1];
    std::copy(class_next.begin() + 1, class_next.end(), class_size.begin() + class_size_first[i]);
    class_next[0] = schedule.tile_start[i];
    for(std::size_t c = 0; c < classes; ++c) class_next[c + 1] += class_next[c];
    for(std::size_t k = tile_first[t]; k < tile_first[t + 1]; ++k) order[class_next[colour_of[grown[k]]]++] = grown[k];
  });
  grown_tiles = Visit_tiles(); // given back before the records are copied
  cm.reorder_free_vertices(order, parallel);
  reorder_rows(also_apart, order);
  reorder(order);
  Large_array<std::uint32_t>().swap(order);
  schedule.colour.reserve(n);
  std::size_t next_class = 0;
  for(std::size_t i = 0; i < tiles; ++i)
    for(std::uint16_t c = 0; c < schedule.classes_of_tile[i]; ++c)
      schedule.colour.insert(schedule.colour.end(), class_size[next_class++], c);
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
