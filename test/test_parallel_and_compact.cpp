// The engine's working copy and its visit schedule: same result as a plain
// walk over the face graph, and the same for any number of threads.
#include "test_support.h"

#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Surface_mesh_improvement/internal/large_array.h>
#include <CGAL/Surface_mesh_improvement/internal/mesh_access.h>
#include <CGAL/Surface_mesh_improvement/internal/node_movement_engine.h>
#include <CGAL/Surface_mesh_improvement/internal/reference_normals.h>
#include <CGAL/Surface_mesh_improvement/internal/trapezium_rule.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <gtest/gtest.h>

#include <boost/property_map/property_map.hpp>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <algorithm>
#include <atomic>
#include <fstream>
#include <list>
#include <map>
#include <random>
#include <sstream>
#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace SMI = CGAL::Surface_mesh_improvement;
namespace params = CGAL::parameters;
using namespace smi_test;

namespace {

// TD with the quality check written directly over the face graph, with the
// generic helpers of mesh_access.h and no working copy: what the engine must
// reproduce bit for bit when it visits the vertices in the same order.
void plain_td(Mesh& m, const std::vector<vertex_descriptor>& order, std::size_t passes)
{
  const auto vpm = get(CGAL::vertex_point, m);
  const SMI::internal::Mesh_access<Mesh, decltype(vpm)> access(m, vpm);
  // The engine keeps its reference normals in single precision: so does this walk.
  const auto reference =
    SMI::internal::compute_reference_normals<SMI::internal::Vec3f>(m, vpm, get(CGAL::face_index, m)).normal_of_face;
  std::vector<vertex_descriptor> ring;
  std::vector<face_descriptor> star;
  for(std::size_t pass = 0; pass < passes; ++pass)
    for(vertex_descriptor v : order)
    {
      SMI::internal::face_neighbours(v, m, ring);
      std::vector<SMI::internal::Vec3> points;
      for(auto w : ring) points.push_back(access.position(w));
      SMI::internal::Vec3 candidate;
      const SMI::internal::Vec3 old = access.position(v);
      if(!SMI::internal::trapezium_position(old, points, candidate) || candidate == old) continue;
      SMI::internal::star_faces(v, m, star);
      std::vector<double> before;
      for(auto f : star) before.push_back(access.signed_quality(f, reference[std::size_t(f)]));
      m.point(v) = Point(candidate.x, candidate.y, candidate.z);
      bool ok = true;
      double old_min = 2, new_min = 2;
      for(std::size_t k = 0; k < star.size(); ++k)
      {
        const double q = access.signed_quality(star[k], reference[std::size_t(star[k])]);
        old_min = std::min(old_min, before[k]);
        new_min = std::min(new_min, q);
        if(before[k] > 0 && !(q > std::min(before[k], 1e-12))) ok = false; // the engine's margin against flat faces
      }
      if(!(ok && new_min > old_min)) m.point(v) = Point(old.x, old.y, old.z);
    }
}

} // namespace

TEST(CompactEngine, SameResultAsAPlainWalkOverTheFaceGraph)
{
  Mesh m;
  // No inverted face (jitter below 0.25): the engine's untangling fallback,
  // which the plain walk leaves out, never comes into play.
  SMI::make_height_field_grid(24, SMI::cubic_surface_height, 0.24, 13, m);
  Mesh plain = m;
  SMI::trapezium_drawing(m, params::number_of_iterations(4));

  // The engine's visiting order: round after round, tile after tile, class after class.
  using Compact = SMI::internal::Compact_mesh<Mesh, decltype(get(CGAL::vertex_point, plain)),
                                              decltype(get(CGAL::vertex_index, plain)),
                                              decltype(get(CGAL::face_index, plain))>;
  Compact cm(plain, get(CGAL::vertex_point, plain), get(CGAL::vertex_index, plain), get(CGAL::face_index, plain));
  for(auto v : vertices(plain))
    if(!plain.is_border(v)) cm.add_free_vertex(v);
  std::vector<std::vector<std::uint32_t>> nothing_apart;
  const auto schedule = SMI::internal::make_visit_schedule(cm, nothing_apart, [](const auto&) {});
  EXPECT_GT(schedule.classes, 1u);
  std::vector<vertex_descriptor> order;
  for(std::size_t t = 0; t < schedule.number_of_tiles(); ++t)
    schedule.for_each_in_tile(t, [&](std::uint32_t slot, std::uint16_t) { order.push_back(cm.free_vertex(slot)); });
  EXPECT_EQ(order.size(), cm.number_of_free_vertices());
  plain_td(plain, order, 4);
  EXPECT_EQ(positions(m), positions(plain));
}

// The TD rule answers from the positions of a vertex's patch (the engine's
// path with the quality check, see Has_patch_rule) with the candidate it gives
// by slot through the mesh, to the bit, also with its options of issue 10.
TEST(CompactEngine, TrapeziumRuleFromThePatchGivesTheRuleBySlot)
{
  Mesh m;
  SMI::make_height_field_grid(16, SMI::cubic_surface_height, 0.24, 7, m);
  using Compact = SMI::internal::Compact_mesh<Mesh, decltype(get(CGAL::vertex_point, m)),
                                              decltype(get(CGAL::vertex_index, m)), decltype(get(CGAL::face_index, m))>;
  Compact cm(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m), get(CGAL::face_index, m));
  for(auto v : vertices(m))
    if(!m.is_border(v)) cm.add_free_vertex(v);
  const auto reference =
    SMI::internal::compute_reference_normals_of_copy<SMI::internal::Vec3f>(m, cm, get(CGAL::face_index, m)).normal_of_face;
  cm.set_reference_normals(&reference); // for the blend's tangent plane
  static_assert(SMI::internal::Has_patch_rule<SMI::internal::Trapezium_rule, Compact>::value,
                "the engine hands TD the patch's positions");
  for(const auto& [partners, blend] : {std::pair<unsigned, double>{1, 0.}, {2, 0.}, {1, 0.3}})
  {
    SMI::internal::Trapezium_rule td;
    td.widest_partners = partners;
    td.centroid_blend = blend;
    std::size_t compared = 0;
    for(std::size_t slot = 0; slot < cm.number_of_free_vertices(); ++slot)
    {
      Compact::Patch_room room;
      const SMI::internal::Vec3* patch = cm.read_patch(slot, room);
      ASSERT_NE(patch, nullptr);
      SMI::internal::Vec3 by_slot, from_patch;
      const bool a = td.at_slot(slot, cm, by_slot), b = td.at_patch(slot, cm, patch, from_patch);
      ASSERT_EQ(a, b) << "slot " << slot;
      if(!a) continue;
      EXPECT_EQ(by_slot.x, from_patch.x);
      EXPECT_EQ(by_slot.y, from_patch.y);
      EXPECT_EQ(by_slot.z, from_patch.z);
      ++compared;
    }
    EXPECT_EQ(compared, cm.number_of_free_vertices()) << "every interior vertex of the grid has a candidate";
  }
}

// A closed fan of triangles is recorded without the general walk's search of
// the ring (Compact_mesh::record_triangle_fan()): the same records as the
// general walk, vertex by vertex, on meshes with borders, inverted faces,
// quads and several valences.
TEST(CompactEngine, TriangleFansGiveTheRecordsOfTheGeneralWalk)
{
  Mesh sphere, grid, folded, quads, devil;
  SMI::make_jittered_sphere(3, 1, 0.6, 5, sphere);
  SMI::make_height_field_grid(12, SMI::cubic_surface_height, 0.24, 3, grid);
  SMI::make_height_field_grid(12, SMI::cubic_surface_height, 0.45, 8, folded);
  SMI::make_height_field_grid(12, SMI::cubic_surface_height, 0.2, 4, quads, SMI::Grid_cells::QUADS);
  std::vector<const Mesh*> meshes{&sphere, &grid, &folded, &quads};
  if(load_optional_mesh("mannequin-devil.off", devil)) meshes.push_back(&devil);
  for(const Mesh* m : meshes)
  {
    using Compact = SMI::internal::Compact_mesh<Mesh, decltype(get(CGAL::vertex_point, *m)),
                                                decltype(get(CGAL::vertex_index, *m)), decltype(get(CGAL::face_index, *m))>;
    Compact fast(*m, get(CGAL::vertex_point, *m), get(CGAL::vertex_index, *m), get(CGAL::face_index, *m));
    Compact general(*m, get(CGAL::vertex_point, *m), get(CGAL::vertex_index, *m), get(CGAL::face_index, *m));
    general.use_general_walks_only();
    std::size_t fans = 0;
    for(auto v : vertices(*m))
    {
      const std::size_t slot = fast.add_free_vertex(v);
      ASSERT_EQ(general.add_free_vertex(v), slot);
      const auto ring = fast.ring(slot), star = fast.star(slot);
      ASSERT_EQ(std::vector<std::uint32_t>(ring.begin(), ring.end()),
                std::vector<std::uint32_t>(general.ring(slot).begin(), general.ring(slot).end()));
      ASSERT_EQ(std::vector<std::uint32_t>(star.begin(), star.end()),
                std::vector<std::uint32_t>(general.star(slot).begin(), general.star(slot).end()));
      ASSERT_EQ(fast.has_star_places(slot), general.has_star_places(slot));
      for(std::size_t k = 0; k < ring.size(); ++k) EXPECT_EQ(fast.joined_by_edge(slot, k), general.joined_by_edge(slot, k));
      if(!fast.has_star_places(slot)) continue;
      const auto a = fast.star_places(slot), b = general.star_places(slot);
      EXPECT_EQ(a.stored == nullptr, b.stored == nullptr);
      fans += a.stored == nullptr;
      for(std::size_t j = 0; j < star.size(); ++j) EXPECT_EQ(a[j], b[j]) << "slot " << slot << ", face " << j;
    }
    if(m != &quads) EXPECT_GT(fans, num_vertices(*m) / 2);
  }
}

// The engine visits four TD vertices of a class at once where it can (closed
// fans of triangles of one valence; see trapezium_fan_batch.h), eight on a
// processor with AVX-512: the same positions, counts and qualities as one by
// one, to the bit, at both widths, on meshes of several valences, with a
// border, and with inverted faces (whose vertices the batch hands back to the
// one-by-one visit), on 1 and 2 threads.
TEST(CompactEngine, FanBatchesGiveTheOneByOneVisits)
{
  if(!SMI::internal::fan_batches_available()) GTEST_SKIP() << "no AVX2 on this processor or in this build";
  Mesh sphere, grid, folded, devil;
  SMI::make_jittered_sphere(4, 1, 0.6, 5, sphere);                        // valences 5 and 6
  SMI::make_height_field_grid(30, SMI::cubic_surface_height, 0.24, 3, grid); // a border
  SMI::make_height_field_grid(30, SMI::cubic_surface_height, 0.45, 8, folded);
  std::vector<const Mesh*> meshes{&sphere, &grid, &folded};
  if(load_optional_mesh("mannequin-devil.off", devil)) meshes.push_back(&devil);
  // The folded grid starts with inverted faces.
  EXPECT_LT(quality_along(folded, reference_normals(folded)).min, 0.);
  for(const Mesh* base : meshes)
  {
    using Compact = SMI::internal::Compact_mesh<Mesh, decltype(get(CGAL::vertex_point, *base)),
                                                decltype(get(CGAL::vertex_index, *base)),
                                                decltype(get(CGAL::face_index, *base))>;
    {
      // Most free vertices can be batched.
      Compact cm(*base, get(CGAL::vertex_point, *base), get(CGAL::vertex_index, *base), get(CGAL::face_index, *base));
      for(auto v : vertices(*base))
        if(!base->is_border(v)) cm.add_free_vertex(v);
      std::size_t batchable = 0;
      for(std::size_t slot = 0; slot < cm.number_of_free_vertices(); ++slot)
        batchable += SMI::internal::fan_batch_valence(cm, slot) != 0;
      EXPECT_GT(batchable, 3 * cm.number_of_free_vertices() / 4);
    }
    // Four lanes (AVX2), and the widest the processor runs (eight with AVX-512).
    std::vector<std::size_t> widths{4};
    if(SMI::internal::widest_fan_batch() != 4) widths.push_back(SMI::internal::widest_fan_batch());
    for(std::size_t lanes : widths)
      for(bool parallel : {false, true})
      {
        Mesh together = *base, one_by_one = *base;
        SMI::internal::Engine_settings settings;
        settings.number_of_iterations = 4;
        settings.parallel = parallel;
        settings.fan_batch_lanes = lanes;
        const auto run = [&](Mesh& m) {
          return SMI::internal::move_nodes(vertices(m), m, get(CGAL::vertex_point, m),
                                           CGAL::Constant_property_map<vertex_descriptor, bool>(false),
                                           CGAL::Constant_property_map<Mesh::Edge_index, bool>(false),
                                           get(CGAL::vertex_index, m), get(CGAL::face_index, m), Epick(),
                                           SMI::internal::Trapezium_rule(), settings);
        };
        const auto batched = run(together);
        settings.batch_fan_visits = false;
        const auto single = run(one_by_one);
        EXPECT_EQ(positions(together), positions(one_by_one)) << num_vertices(*base) << " vertices, " << lanes << " lanes";
        EXPECT_EQ(batched.moved_vertices_per_pass, single.moved_vertices_per_pass);
        EXPECT_EQ(batched.rejected_moves_per_pass, single.rejected_moves_per_pass);
        EXPECT_EQ(batched.mean_star_quality, single.mean_star_quality);
        EXPECT_GT(batched.moved_vertices_per_pass.front(), 0u);
      }
  }
}

// On a Surface_mesh of double points with its own maps the engine moves the
// mesh's points in place (no working copy of them); elsewhere it works on a
// copy. Both give the same positions, with removed vertices in the index range
// too (their points are in the property array but in no ring).
TEST(CompactEngine, PointsInPlaceGiveTheCopysResult)
{
  using Compact = SMI::internal::Compact_mesh<Mesh, decltype(get(CGAL::vertex_point, std::declval<Mesh&>())),
                                              decltype(get(CGAL::vertex_index, std::declval<Mesh&>())),
                                              decltype(get(CGAL::face_index, std::declval<Mesh&>()))>;
  static_assert(Compact::works_in_place, "a Surface_mesh of Epick points with its own maps is worked on in place");
  Mesh m;
  SMI::make_height_field_grid(16, SMI::cubic_surface_height, 0.3, 5, m);
  // Isolated vertices before and among the grid's indices, some removed and not collected.
  Mesh with_garbage;
  std::vector<vertex_descriptor> extra;
  for(int i = 0; i < 5; ++i) extra.push_back(with_garbage.add_vertex(Point(9, 9, i)));
  CGAL::copy_face_graph(m, with_garbage);
  for(int i = 0; i < 3; ++i) extra.push_back(with_garbage.add_vertex(Point(-9, 9, i)));
  with_garbage.remove_vertex(extra[1]);
  with_garbage.remove_vertex(extra[6]);
  ASSERT_TRUE(with_garbage.has_garbage());
  const auto isolated_before = [&] {
    std::vector<Point> p;
    for(auto v : extra)
      if(!with_garbage.is_removed(v)) p.push_back(with_garbage.point(v));
    return p;
  }();

  // The copy path: the same points behind a point map that is not the mesh's own property.
  Mesh copied = with_garbage;
  std::map<vertex_descriptor, Point> points;
  for(auto v : vertices(copied)) points[v] = copied.point(v);
  auto vpm = boost::make_assoc_property_map(points);

  const auto in_place_report = SMI::trapezium_drawing(with_garbage, params::number_of_iterations(4));
  const auto copy_report = SMI::trapezium_drawing(copied, params::number_of_iterations(4).vertex_point_map(vpm));
  EXPECT_GT(in_place_report.number_of_moves(), 0u);
  EXPECT_EQ(in_place_report.number_of_moves(), copy_report.number_of_moves());
  std::size_t compared = 0;
  for(auto v : vertices(with_garbage))
  {
    EXPECT_EQ(with_garbage.point(v), points[v]) << std::size_t(v);
    ++compared;
  }
  EXPECT_EQ(compared, num_vertices(m) + extra.size() - 2);
  std::vector<Point> isolated_after;
  for(auto v : extra)
    if(!with_garbage.is_removed(v)) isolated_after.push_back(with_garbage.point(v));
  EXPECT_EQ(isolated_after, isolated_before);
}

namespace {

// The test meshes of the record tests: a triangle grid, a quad grid (whose
// diagonals are ring entries not joined by an edge), and a quad grid whose
// upper rows (the highest indices) are split into triangles.
void make_record_test_meshes(std::size_t n, Mesh& triangles, Mesh& quads, Mesh& mixed)
{
  SMI::make_height_field_grid(n, SMI::cubic_surface_height, 0.2, 5, triangles);
  SMI::make_height_field_grid(n, SMI::cubic_surface_height, 0.2, 5, quads, SMI::Grid_cells::QUADS);
  SMI::make_height_field_grid(n, SMI::cubic_surface_height, 0.2, 5, mixed, SMI::Grid_cells::QUADS);
  std::vector<Mesh::Face_index> upper;
  for(auto f : faces(mixed))
  {
    bool high = true;
    for(auto v : vertices_around_face(halfedge(f, mixed), mixed)) high = high && mixed.point(v).y() > 0;
    if(high) upper.push_back(f);
  }
  for(auto f : upper) CGAL::Euler::split_face(halfedge(f, mixed), next(next(halfedge(f, mixed), mixed), mixed), mixed);
}

} // namespace

// The schedule gives the free vertices new slots tile by tile: every record
// moves with its vertex (rings, stars, edge flags, curves, places, fans and
// stored ones), and what may run concurrently is apart: no face has corners in
// two tiles of one round, nor two corners of one class in one tile. The faces,
// numbered by the first star row that lists them, get the same numbers on two
// threads.
TEST(CompactEngine, VisitScheduleMovesTheRecordsAndKeepsConcurrentVisitsApart)
{
  Mesh triangles, quads, mixed;
  make_record_test_meshes(40, triangles, quads, mixed);
  Mesh sphere;
  if(!load_optional_mesh("elephant.off", sphere)) SMI::make_jittered_sphere(3, 1, 0.5, 2, sphere);
  for(Mesh* mp : {&triangles, &quads, &mixed, &sphere})
  {
    Mesh& m = *mp;
    const char* name = mp == &triangles ? "triangles" : mp == &quads ? "quads" : mp == &mixed ? "mixed" : "sphere";
    auto feature = m.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
    for(auto e : edges(m)) feature[e] = std::size_t(e) % 7 == 0;
    using Compact = SMI::internal::Compact_mesh<Mesh, decltype(get(CGAL::vertex_point, m)),
                                                decltype(get(CGAL::vertex_index, m)), decltype(get(CGAL::face_index, m))>;
    const auto is_curve_edge = [&](Mesh::Halfedge_index h) { return feature[edge(h, m)] || is_border_edge(h, m); };
    const auto keep = [&](vertex_descriptor, const Compact::Vertex_kind& kind, std::array<std::uint32_t, 2>& curve) {
      if(kind.curve_edges == 2) curve = {kind.curve[0], kind.curve[1]};
      return kind.curve_edges == 0 || kind.curve_edges == 2;
    };
    std::vector<vertex_descriptor> candidates(vertices(m).begin(), vertices(m).end());
    Compact before(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m), get(CGAL::face_index, m));
    Compact cm(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m), get(CGAL::face_index, m));
    before.add_free_vertices(candidates, is_curve_edge, keep, false, 7);
    cm.add_free_vertices(candidates, is_curve_edge, keep, false, 7);
    const std::size_t n = cm.number_of_free_vertices();
    // On the sphere, vertices to keep apart beyond the ring (as the crease check
    // asks): pairs of far slots, both ways, as vertex indices.
    std::vector<std::vector<std::uint32_t>> apart;
    if(mp == &sphere)
    {
      apart.resize(n);
      for(std::size_t a = 0; a < n; ++a)
      {
        const std::size_t b = (a * 7 + 13) % n;
        if(b == a) continue;
        apart[a].push_back(before.free_index(b));
        apart[b].push_back(before.free_index(a));
      }
    }
    const std::vector<std::vector<std::uint32_t>> apart_before = apart;
    std::vector<std::vector<std::uint32_t>> apart_in_parallel = apart;
    std::vector<std::uint32_t> order;
    constexpr std::size_t tile_size = 64; // many tiles and rounds on a small mesh
    const auto schedule = SMI::internal::make_visit_schedule(
      cm, apart, [&](const auto& o) { order.assign(o.begin(), o.end()); }, false, tile_size);
    ASSERT_EQ(order.size(), n) << name;
    ASSERT_EQ(cm.number_of_free_vertices(), n) << name;
#ifdef CGAL_LINKED_WITH_TBB
    {
      // On two threads: the same schedule and the same new slots.
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      Compact other(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m), get(CGAL::face_index, m));
      other.add_free_vertices(candidates, is_curve_edge, keep, false, 7);
      std::vector<std::uint32_t> other_order;
      const auto in_parallel = SMI::internal::make_visit_schedule(
        other, apart_in_parallel, [&](const auto& o) { other_order.assign(o.begin(), o.end()); }, true, tile_size);
      EXPECT_EQ(apart_in_parallel, apart) << name;
      EXPECT_EQ(other_order, order) << name;
      EXPECT_EQ(in_parallel.tile_start, schedule.tile_start) << name;
      EXPECT_EQ(in_parallel.round_start, schedule.round_start) << name;
      EXPECT_EQ(in_parallel.colour, schedule.colour) << name;
      EXPECT_EQ(in_parallel.classes_of_tile, schedule.classes_of_tile) << name;
      EXPECT_EQ(in_parallel.classes, schedule.classes) << name;
      EXPECT_EQ(in_parallel.later_start, schedule.later_start) << name;
      EXPECT_EQ(in_parallel.later_neighbour, schedule.later_neighbour) << name;
      EXPECT_EQ(in_parallel.earlier_neighbours, schedule.earlier_neighbours) << name;
      for(std::size_t slot = 0; slot < n; ++slot)
      {
        ASSERT_EQ(other.free_vertex(slot), cm.free_vertex(slot)) << name;
        ASSERT_EQ(std::vector<std::uint32_t>(other.ring(slot).begin(), other.ring(slot).end()),
                  std::vector<std::uint32_t>(cm.ring(slot).begin(), cm.ring(slot).end())) << name;
        ASSERT_EQ(std::vector<std::uint32_t>(other.star(slot).begin(), other.star(slot).end()),
                  std::vector<std::uint32_t>(cm.star(slot).begin(), cm.star(slot).end())) << name;
        if(cm.has_star_places(slot))
          for(std::size_t j = 0; j < cm.star(slot).size(); ++j)
            ASSERT_EQ(other.star_places(slot)[j], cm.star_places(slot)[j]) << name;
      }
    }
#endif
    EXPECT_GT(schedule.number_of_rounds(), 1u) << name;
    EXPECT_GT(schedule.classes, 1u) << name;

    // Every record moved with its vertex.
    std::vector<char> taken(n, 0);
    std::size_t stored = 0, fans = 0, sliding = 0;
    for(std::size_t slot = 0; slot < n; ++slot)
    {
      const std::size_t old = order[slot];
      ASSERT_LT(old, n);
      ASSERT_FALSE(taken[old]) << name;
      taken[old] = 1;
      ASSERT_EQ(cm.free_vertex(slot), before.free_vertex(old)) << name;
      ASSERT_EQ(cm.free_index(slot), before.free_index(old)) << name;
      ASSERT_EQ(cm.slot_of(cm.free_vertex(slot)), slot) << name;
      const auto ring = cm.ring(slot), star = cm.star(slot);
      ASSERT_EQ(std::vector<std::uint32_t>(ring.begin(), ring.end()),
                std::vector<std::uint32_t>(before.ring(old).begin(), before.ring(old).end())) << name << " " << slot;
      ASSERT_EQ(std::vector<std::uint32_t>(star.begin(), star.end()),
                std::vector<std::uint32_t>(before.star(old).begin(), before.star(old).end())) << name << " " << slot;
      for(std::size_t k = 0; k < ring.size(); ++k)
        ASSERT_EQ(cm.joined_by_edge(slot, k), before.joined_by_edge(old, k)) << name << " " << slot;
      ASSERT_EQ(cm.curve(slot), before.curve(old)) << name;
      ASSERT_EQ(cm.has_star_places(slot), before.has_star_places(old)) << name;
      if(cm.has_star_places(slot))
      {
        const auto a = cm.star_places(slot), b = before.star_places(old);
        for(std::size_t j = 0; j < star.size(); ++j) ASSERT_EQ(a[j], b[j]) << name << " " << slot << " face " << j;
        fans += a.fan_size != 0;
        stored += a.fan_size == 0;
      }
      sliding += cm.on_curve(slot);
    }
    EXPECT_EQ(fans > 0, mp != &quads) << name;
    if(mp != &sphere) EXPECT_GT(stored, 0u) << name; // quads, and the open fans of the border vertices
    EXPECT_GT(sliding, 0u) << name;

    // Tiles: ranges of slots, at most tile_size each, partitioned into rounds.
    ASSERT_EQ(schedule.tile_start.front(), 0u);
    ASSERT_EQ(schedule.tile_start.back(), n) << name;
    ASSERT_EQ(schedule.round_start.back(), schedule.number_of_tiles()) << name;
    std::vector<std::size_t> tile_of(n), round_of(n);
    for(std::size_t r = 0; r < schedule.number_of_rounds(); ++r)
      for(std::size_t t = schedule.round_start[r]; t < schedule.round_start[r + 1]; ++t)
      {
        ASSERT_LT(schedule.tile_start[t], schedule.tile_start[t + 1]) << name;
        ASSERT_LE(schedule.tile_start[t + 1] - schedule.tile_start[t], tile_size) << name;
        ASSERT_LE(schedule.classes_of_tile[t], schedule.classes) << name;
        for(std::size_t slot = schedule.tile_start[t]; slot < schedule.tile_start[t + 1]; ++slot)
        {
          tile_of[slot] = t;
          round_of[slot] = r;
          ASSERT_LT(schedule.colour[slot], schedule.classes_of_tile[t]);
          // A tile's slots go class by class: a class sweep is a range of slots.
          if(slot > schedule.tile_start[t]) ASSERT_LE(schedule.colour[slot - 1], schedule.colour[slot]) << name;
        }
        // Every class of the tile holds a vertex.
        ASSERT_EQ(schedule.colour[schedule.tile_start[t + 1] - 1] + 1u, schedule.classes_of_tile[t]) << name;
      }
    // The faces numbered by the first star row that lists them (TD's fast
    // path, once the face corners are given back).
    ASSERT_TRUE(cm.every_star_has_places()) << name;
    {
      SMI::internal::Large_array<std::uint32_t> expected(cm.number_of_face_indices(), Compact::no_slot);
      std::uint32_t next = 0;
      std::vector<std::vector<std::uint32_t>> stars(n);
      for(std::size_t slot = 0; slot < n; ++slot)
        for(std::uint32_t f : cm.star(slot))
        {
          stars[slot].push_back(f);
          if(expected[f] == Compact::no_slot) expected[f] = next++;
        }
      // Which star entries are the first listing of their face, by the
      // corners (before the corners go).
      std::vector<std::vector<char>> first(n);
      for(std::size_t slot = 0; slot < n; ++slot)
      {
        typename Compact::Local_corners buffer[Compact::max_fan];
        const typename Compact::Local_corners* places = cm.star_places(slot).all(buffer);
        for(std::size_t j = 0; j < stars[slot].size(); ++j)
        {
          first[slot].push_back(cm.lists_first(slot, j, places));
          ASSERT_EQ(bool(first[slot][j]), bool(cm.lists_first(slot, j, nullptr))) << name;
        }
      }
      Compact one = cm;
      one.release_face_corners();
      Compact by_blocks = one;
      SMI::internal::Large_array<std::uint32_t> numbered_before, every_third;
      EXPECT_EQ(one.renumber_star_faces(&numbered_before, 1), expected) << name;
      EXPECT_EQ(by_blocks.renumber_star_faces(&every_third, 3), expected) << name;
      ASSERT_EQ(every_third.size(), (n + 2) / 3 + 1) << name;
      for(std::size_t b = 0; b + 1 < every_third.size(); ++b) ASSERT_EQ(every_third[b], numbered_before[3 * b]) << name;
      ASSERT_EQ(every_third.back(), next) << name;
      ASSERT_EQ(one.number_of_face_indices(), next) << name;
      ASSERT_EQ(numbered_before.size(), n + 1) << name;
      ASSERT_EQ(numbered_before[n], next) << name;
      // A first listing from the numbers alone: at least the count of faces
      // numbered before the row; and, as the engine's quality cache finds it,
      // the next number in the row, the count carried along from a block start.
      std::uint32_t listed_before = 0;
      for(std::size_t slot = 0; slot < n; ++slot)
      {
        if(slot % 3 == 0) listed_before = every_third[slot / 3];
        std::uint32_t listed_here = 0;
        for(std::size_t j = 0; j < stars[slot].size(); ++j)
        {
          ASSERT_EQ(one.star(slot)[j], expected[stars[slot][j]]) << name;
          ASSERT_EQ(one.star(slot)[j] >= numbered_before[slot], bool(first[slot][j])) << name << " slot " << slot;
          const bool next_number = one.star(slot)[j] == listed_before + listed_here;
          ASSERT_EQ(next_number, bool(first[slot][j])) << name << " slot " << slot;
          listed_here += next_number;
        }
        listed_before += listed_here;
      }
    }

    // Apart: the vertices of `apart`, moved with their slots...
    ASSERT_EQ(apart.size(), apart_before.size()) << name;
    for(std::size_t slot = 0; slot < apart.size(); ++slot)
    {
      ASSERT_EQ(apart[slot], apart_before[order[slot]]) << name;
      for(std::uint32_t w : apart[slot])
      {
        const std::uint32_t other = cm.slot_of_index(w);
        if(round_of[slot] == round_of[other]) ASSERT_EQ(tile_of[slot], tile_of[other]) << name << ": apart, yet in two tiles of a round";
        if(tile_of[slot] == tile_of[other]) ASSERT_NE(schedule.colour[slot], schedule.colour[other]) << name << ": apart, yet in one class";
      }
    }
    // ... and the free corners of every face.
    for(auto f : faces(m))
    {
      std::vector<std::uint32_t> slots;
      for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
        if(cm.slot_of(v) != Compact::no_slot) slots.push_back(cm.slot_of(v));
      for(std::size_t i = 0; i < slots.size(); ++i)
        for(std::size_t j = i + 1; j < slots.size(); ++j)
        {
          const std::uint32_t a = slots[i], b = slots[j];
          if(round_of[a] == round_of[b]) ASSERT_EQ(tile_of[a], tile_of[b]) << name << ": two tiles of a round share a face";
          if(tile_of[a] == tile_of[b]) ASSERT_NE(schedule.colour[a], schedule.colour[b]) << name << ": one class shares a face";
        }
    }

    // The tiles' dependencies: each later neighbour is in a later round, is
    // listed once, and the counts of earlier neighbours agree with the lists...
    const std::size_t tiles = schedule.number_of_tiles();
    ASSERT_EQ(schedule.later_start.size(), tiles + 1) << name;
    ASSERT_EQ(schedule.earlier_neighbours.size(), tiles) << name;
    std::vector<std::vector<std::uint32_t>> later(tiles);
    std::vector<std::uint32_t> earlier_count(tiles, 0);
    std::size_t links = 0;
    for(std::size_t t = 0; t < tiles; ++t)
      for(std::uint32_t k = schedule.later_start[t]; k < schedule.later_start[t + 1]; ++k)
      {
        const std::uint32_t u = schedule.later_neighbour[k];
        ASSERT_LT(u, tiles) << name;
        ASSERT_GT(round_of[schedule.tile_start[u]], round_of[schedule.tile_start[t]]) << name;
        ASSERT_EQ(std::count(later[t].begin(), later[t].end(), u), 0) << name << ": a neighbour listed twice";
        later[t].push_back(u);
        ++earlier_count[u];
        ++links;
      }
    for(std::size_t t = 0; t < tiles; ++t) ASSERT_EQ(schedule.earlier_neighbours[t], earlier_count[t]) << name;
    // ... and every two tiles holding a vertex and one of its neighbours (its
    // ring, and what it reads beyond) are linked, so that the later one waits.
    std::size_t linked_pairs_seen = 0;
    for(std::size_t slot = 0; slot < n; ++slot)
    {
      std::vector<std::uint32_t> neighbours;
      for(std::uint32_t w : cm.ring(slot)) neighbours.push_back(cm.slot_of_index(w));
      if(!apart.empty())
        for(std::uint32_t w : apart[slot]) neighbours.push_back(cm.slot_of_index(w));
      for(std::uint32_t other : neighbours)
      {
        if(other == Compact::no_slot || tile_of[other] == tile_of[slot]) continue;
        const std::size_t a = tile_of[slot], b = tile_of[other];
        const std::size_t first = round_of[slot] < round_of[other] ? a : b, then = first == a ? b : a;
        ASSERT_EQ(std::count(later[first].begin(), later[first].end(), std::uint32_t(then)), 1)
          << name << ": neighbouring tiles " << first << " and " << then << " not linked";
        ++linked_pairs_seen;
      }
    }
    EXPECT_GT(links, 0u) << name;
    EXPECT_GT(linked_pairs_seen, 0u) << name;
  }
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(CompactEngine, ParallelRunsGiveTheSequentialResult)
{
  Mesh small, large;
  if(!load_optional_mesh("mannequin-devil.off", small)) SMI::make_jittered_sphere(5, 1, 0.6, 4, small);
  // The set-up runs on the threads at both sizes; the walks are cut into
  // chunks of 1024 candidates on the small mesh and of n / 16 on the large
  // one (40,962 vertices), which also has more tiles and rounds.
  SMI::make_jittered_sphere(6, 1, 0.6, 9, large);
  ASSERT_GT(num_vertices(small), 2 * 1024u);
  ASSERT_GT(num_vertices(large), 16 * 1024u);
  for(const Mesh* base : {&small, &large})
  {
    Mesh sequential = *base;
    const auto report = SMI::trapezium_drawing(sequential, params::number_of_iterations(3));
    for(int threads : {1, 2, 3})
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      Mesh parallel = *base;
      const auto parallel_report = SMI::trapezium_drawing<CGAL::Parallel_tag>(parallel, params::number_of_iterations(3));
      EXPECT_EQ(positions(parallel), positions(sequential)) << threads << " threads, " << num_vertices(*base);
      EXPECT_EQ(parallel_report.moved_vertices_per_pass, report.moved_vertices_per_pass);
    }
  }
}

TEST(CompactEngine, ParallelRunsOnAMeshWithRemovedFacesGiveTheSequentialResult)
{
  // Removed faces (garbage not collected): the face range skips them, and the
  // parallel set-up walks it in blocks (Blocked_walk) rather than by position.
  Mesh base;
  SMI::make_jittered_sphere(6, 1, 0.6, 9, base);
  std::vector<Mesh::Face_index> doomed;
  for(auto f : faces(base))
    if(std::size_t(f) % 997 == 0) doomed.push_back(f);
  for(auto f : doomed) CGAL::Euler::remove_face(halfedge(f, base), base);
  ASSERT_TRUE(base.has_garbage());
  Mesh sequential = base;
  const auto report = SMI::trapezium_drawing(sequential, params::number_of_iterations(3));
  EXPECT_GT(report.moved_vertices_per_pass.front(), 0u);
  for(int threads : {2, 3})
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    Mesh parallel = base;
    const auto parallel_report = SMI::trapezium_drawing<CGAL::Parallel_tag>(parallel, params::number_of_iterations(3));
    EXPECT_EQ(positions(parallel), positions(sequential)) << threads << " threads";
    EXPECT_EQ(parallel_report.moved_vertices_per_pass, report.moved_vertices_per_pass);
  }
}

TEST(CompactEngine, ParallelRunsWithCreaseBoundsGiveTheSequentialResult)
{
  // The crease check reads the corners of both faces of a feature edge, beyond
  // the ring: the visit schedule keeps those apart too.
  Mesh base;
  // Large enough for many chunks of walks, tiles and rounds: 40,962 vertices.
  SMI::make_jittered_sphere(6, 1, 0.6, 9, base);
  auto feature = base.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  std::size_t marked = 0;
  for(auto e : edges(base))
  {
    const double za = base.point(source(e, base)).z(), zb = base.point(target(e, base)).z();
    feature[e] = std::abs(za) < 0.3 && std::abs(zb) < 0.3 && (std::size_t(e) % 3 == 0);
    marked += feature[e];
  }
  ASSERT_GT(marked, 10u);
  const auto np = SMI::parameters::maximum_crease_change(0.5, params::number_of_iterations(3).edge_is_constrained_map(feature));
  Mesh sequential = base;
  const auto report = SMI::trapezium_drawing(sequential, np);
  EXPECT_GT(report.moves_refused_by_bounds, 0u); // the bound is active here
  for(int threads : {2, 3})
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    Mesh parallel = base;
    const auto parallel_report = SMI::trapezium_drawing<CGAL::Parallel_tag>(parallel, np);
    EXPECT_EQ(positions(parallel), positions(sequential)) << threads << " threads";
    EXPECT_EQ(parallel_report.moves_refused_by_bounds, report.moves_refused_by_bounds);
  }
}

// The quality cache starts as the signed quality of every face around a free
// vertex: the report's first mean star quality is their mean. On the path
// where the engine numbers the star faces (a closed triangle mesh, default
// call) the first measure alone writes the cache, so a face it missed would
// keep whatever its memory held; with the normal bound the face records
// stay and the faces in no star keep a NaN that the mean skips.
TEST(CompactEngine, QualityCacheStartsAsTheSignedQualityOfTheStarFaces)
{
  Mesh base;
  SMI::make_jittered_sphere(5, 1, 0.6, 4, base);
  // A third of the vertices constrained: some faces then have no free corner.
  std::map<vertex_descriptor, bool> fixed;
  for(auto v : vertices(base)) fixed[v] = std::size_t(v) % 3 == 0;
  const auto constrained = boost::make_assoc_property_map(fixed);
  std::map<face_descriptor, double> quality_of;
  SMI::face_signed_qualities(base, boost::make_assoc_property_map(quality_of));
  double sum = 0;
  std::size_t count = 0, faces_without_free_corner = 0;
  for(auto f : faces(base))
  {
    bool free_corner = false;
    for(auto v : CGAL::vertices_around_face(halfedge(f, base), base)) free_corner = free_corner || !fixed[v];
    if(!free_corner)
    {
      ++faces_without_free_corner;
      continue;
    }
    sum += quality_of[f];
    ++count;
  }
  ASSERT_GT(faces_without_free_corner, 0u);
  const double expected = sum / double(count);
  const auto check = [&](const auto& np, const char* what) {
    for(int threads : {1, 2})
    {
      Mesh m = base;
      SMI::Improvement_report report;
#ifdef CGAL_LINKED_WITH_TBB
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      report = threads == 1 ? SMI::trapezium_drawing(m, np) : SMI::trapezium_drawing<CGAL::Parallel_tag>(m, np);
#else
      if(threads > 1) continue;
      report = SMI::trapezium_drawing(m, np);
#endif
      ASSERT_FALSE(report.mean_star_quality.empty()) << what;
      // Single-precision reference normals, and sums in another order: close, not equal.
      EXPECT_NEAR(report.mean_star_quality.front(), expected, 1e-6) << what << ", " << threads << " threads";
    }
  };
  check(params::number_of_iterations(1).vertex_is_constrained_map(constrained), "numbered star faces");
  check(SMI::parameters::maximum_normal_change(90., params::number_of_iterations(1).vertex_is_constrained_map(constrained)),
        "face records kept");
}

TEST(CompactEngine, ParallelSetUpGivesTheSequentialRecords)
{
  // A grid with a border and feature lines, of about 20,000 vertices, which
  // the parallel set-up splits into 16 chunks: every record, slot by slot, is the
  // sequential one, sliding curves and dropped vertices included. Triangles,
  // quads (whose diagonals are ring entries not joined by an edge), and a mix
  // whose first chunks are all triangles and the later ones quads: the records
  // that are only kept once needed are joined right whatever each chunk holds.
  Mesh triangles, quads, mixed;
  // In the mixed mesh the upper rows (the highest indices: the first candidates, below) are triangles.
  make_record_test_meshes(140, triangles, quads, mixed);
  // And triangles whose only curves are two short feature lines, at the lowest
  // and the highest indices (in the last and the first chunk), and border
  // vertices kept only among the lowest indices (the last chunk): the middle
  // chunks have no sliding vertex and no vertex whose star and ring differ in
  // size, so those arrays are lazy there and not in the others.
  Mesh sparse = triangles;
  for(Mesh* mp : {&triangles, &quads, &mixed, &sparse})
  {
    Mesh& m = *mp;
    const bool is_sparse = mp == &sparse;
    const char* name = mp == &triangles ? "triangles" : mp == &quads ? "quads" : mp == &mixed ? "mixed" : "sparse";
    ASSERT_GT(num_vertices(m), 16 * 1024u);
    auto feature = m.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
    const std::size_t n_vertices = num_vertices(m);
    for(auto e : edges(m))
    {
      const std::size_t a = source(halfedge(e, m), m), b = target(halfedge(e, m), m);
      feature[e] = is_sparse ? (a < 300 && b < 300 && a + 1 == b) || (a + 300 > n_vertices && b == a + 1)
                             : std::size_t(e) % 7 == 0;
    }
    using Compact = SMI::internal::Compact_mesh<Mesh, decltype(get(CGAL::vertex_point, m)),
                                                decltype(get(CGAL::vertex_index, m)), decltype(get(CGAL::face_index, m))>;
    const auto is_curve_edge = [&](Mesh::Halfedge_index h) {
      return feature[edge(h, m)] || (!is_sparse && is_border_edge(h, m));
    };
    // Keeps surface vertices and the vertices of exactly two curve edges, sliding
    // (the sparse mesh: only its border vertices of the lowest indices).
    const auto keep = [&](vertex_descriptor v, const Compact::Vertex_kind& kind, std::array<std::uint32_t, 2>& curve) {
      if(is_sparse && kind.on_border && std::size_t(v) >= 300) return false;
      if(kind.curve_edges == 2) curve = {kind.curve[0], kind.curve[1]};
      return kind.curve_edges == 0 || kind.curve_edges == 2;
    };
    std::vector<vertex_descriptor> candidates(vertices(m).begin(), vertices(m).end());
    std::reverse(candidates.begin(), candidates.end()); // the caller's order, not the index order
    Compact sequential(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m), get(CGAL::face_index, m));
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    // The face corners read in parallel (a mesh of one face degree) or, for the mixed one, one by one.
    Compact parallel(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m), get(CGAL::face_index, m), true);
    ASSERT_EQ(parallel.number_of_face_indices(), sequential.number_of_face_indices()) << name;
    for(std::uint32_t f = 0; f < sequential.number_of_face_indices(); ++f)
      ASSERT_EQ(std::vector<std::uint32_t>(parallel.corners_of(f).begin(), parallel.corners_of(f).end()),
                std::vector<std::uint32_t>(sequential.corners_of(f).begin(), sequential.corners_of(f).end()))
        << name << " face " << f;
    // The reference normals too, with folded faces (their sound neighbours give them their normal).
    {
      Mesh folded = m;
      for(auto v : vertices(folded))
        if(std::size_t(v) % 11 == 0 && !folded.is_border(v))
          folded.point(v) = folded.point(v) + Vector(0.04 * std::cos(double(v)), 0.04 * std::sin(double(v)), 0);
      const Compact one(folded, get(CGAL::vertex_point, folded), get(CGAL::vertex_index, folded),
                        get(CGAL::face_index, folded));
      const auto a = SMI::internal::compute_reference_normals_of_copy<SMI::internal::Vec3f>(
        folded, one, get(CGAL::face_index, folded), false);
      const auto b = SMI::internal::compute_reference_normals_of_copy<SMI::internal::Vec3f>(
        folded, one, get(CGAL::face_index, folded), true);
      // Face by face, without the batches of triangles (see measure_triangle_frames()),
      // and in batches of four (AVX2) where the default is eight.
      const auto c = SMI::internal::compute_reference_normals_of_copy<SMI::internal::Vec3f>(
        folded, one, get(CGAL::face_index, folded), false, 0);
      const auto d = SMI::internal::compute_reference_normals_of_copy<SMI::internal::Vec3f>(
        folded, one, get(CGAL::face_index, folded), false, SMI::internal::fan_batches_available() ? 4 : 0);
      ASSERT_EQ(a.normal_of_face.size(), b.normal_of_face.size()) << name;
      ASSERT_EQ(a.normal_of_face.size(), c.normal_of_face.size()) << name;
      ASSERT_EQ(a.normal_of_face.size(), d.normal_of_face.size()) << name;
      std::size_t unsound = 0; // faces that do not keep their own normal
      for(std::size_t f = 0; f < a.normal_of_face.size(); ++f)
      {
        ASSERT_TRUE(a.normal_of_face[f].x == b.normal_of_face[f].x && a.normal_of_face[f].y == b.normal_of_face[f].y &&
                    a.normal_of_face[f].z == b.normal_of_face[f].z) << name << " face " << f;
        ASSERT_TRUE(a.normal_of_face[f].x == c.normal_of_face[f].x && a.normal_of_face[f].y == c.normal_of_face[f].y &&
                    a.normal_of_face[f].z == c.normal_of_face[f].z) << name << " face " << f << ", face by face";
        ASSERT_TRUE(c.normal_of_face[f].x == d.normal_of_face[f].x && c.normal_of_face[f].y == d.normal_of_face[f].y &&
                    c.normal_of_face[f].z == d.normal_of_face[f].z) << name << " face " << f << ", four at once";
        const SMI::internal::Vec3f own(SMI::internal::normalized(one.vector_area_of(std::uint32_t(f))));
        unsound += own.x != a.normal_of_face[f].x || own.y != a.normal_of_face[f].y || own.z != a.normal_of_face[f].z;
      }
      EXPECT_GT(unsound, 0u) << name;
    }
    sequential.add_free_vertices(candidates, is_curve_edge, keep, false, 7);
    parallel.add_free_vertices(candidates, is_curve_edge, keep, true, 7);
    const std::size_t n = sequential.number_of_free_vertices();
    ASSERT_EQ(parallel.number_of_free_vertices(), n) << name;
    ASSERT_LT(n, num_vertices(m)) << name; // some vertices were dropped
    std::size_t sliding = 0, diagonals = 0, fans = 0;
    for(std::size_t slot = 0; slot < n; ++slot)
    {
      ASSERT_EQ(parallel.free_vertex(slot), sequential.free_vertex(slot)) << name << " " << slot;
      ASSERT_EQ(parallel.slot_of(sequential.free_vertex(slot)), slot);
      const auto ring = sequential.ring(slot), star = sequential.star(slot);
      ASSERT_EQ(std::vector<std::uint32_t>(parallel.ring(slot).begin(), parallel.ring(slot).end()),
                std::vector<std::uint32_t>(ring.begin(), ring.end())) << name << " " << slot;
      ASSERT_EQ(std::vector<std::uint32_t>(parallel.star(slot).begin(), parallel.star(slot).end()),
                std::vector<std::uint32_t>(star.begin(), star.end())) << name << " " << slot;
      for(std::size_t k = 0; k < ring.size(); ++k)
      {
        ASSERT_EQ(parallel.joined_by_edge(slot, k), sequential.joined_by_edge(slot, k)) << name << " " << slot;
        // Whether ring[k] is an edge neighbour, read from the mesh.
        const auto v = sequential.free_vertex(slot);
        bool edge_neighbour = false;
        for(auto w : vertices_around_target(halfedge(v, m), m)) edge_neighbour = edge_neighbour || get(CGAL::vertex_index, m, w) == ring[k];
        ASSERT_EQ(sequential.joined_by_edge(slot, k), edge_neighbour) << name << " " << slot;
        diagonals += !edge_neighbour;
      }
      ASSERT_EQ(parallel.curve(slot), sequential.curve(slot)) << name << " " << slot;
      ASSERT_EQ(parallel.has_star_places(slot), sequential.has_star_places(slot)) << name << " " << slot;
      if(sequential.has_star_places(slot))
      {
        const auto a = parallel.star_places(slot), b = sequential.star_places(slot);
        for(std::size_t j = 0; j < star.size(); ++j)
        {
          ASSERT_EQ(a[j], b[j]) << name << " " << slot;
          // The places name the face's corners, in their order (stored or implied by a fan).
          const auto corners = sequential.corners_of(star[j]);
          for(std::size_t i = 0; i < 4; ++i)
          {
            if(i >= corners.size())
            {
              EXPECT_EQ(b[j][i], Compact::no_local_corner) << name << " " << slot;
              continue;
            }
            const auto place = b[j][i];
            const std::uint32_t at = place == 0 ? sequential.free_index(slot) : ring[place - 1];
            ASSERT_EQ(at, corners[i]) << name << " " << slot << " face " << j << " corner " << i;
          }
        }
        fans += sequential.star_places(slot).fan_size != 0;
      }
      sliding += sequential.on_curve(slot);
    }
    EXPECT_GT(sliding, 0u) << name;
    // Interior triangle vertices are fans, no quad vertex is one.
    EXPECT_EQ(fans > 0, mp != &quads) << name;
    EXPECT_EQ(diagonals > 0, mp == &quads || mp == &mixed) << name;
  }
}

#endif

// Border vertices walked and then dropped, some of them before the first
// one kept: the star rows (which differ from the ring rows in size only at
// such vertices) are the faces around each kept vertex, read from the mesh,
// and the rings the other corners of those faces, on one thread and on two,
// and again after the rows are rearranged. (The star row starts are kept only
// from the first unlike row on while the walks run.)
TEST(CompactEngine, DroppedBorderVerticesLeaveTheStarRowsOfTheKeptOnes)
{
  Mesh triangles, quads, mixed;
  make_record_test_meshes(140, triangles, quads, mixed);
  for(Mesh* mp : {&triangles, &quads})
    for(const int kept_border : {0, 1}) // no border vertex kept, or one in three
    {
      Mesh& m = *mp;
      const std::string name = std::string(mp == &triangles ? "triangles" : "quads") + (kept_border ? ", some border" : "");
      using Compact = SMI::internal::Compact_mesh<Mesh, decltype(get(CGAL::vertex_point, m)),
                                                  decltype(get(CGAL::vertex_index, m)), decltype(get(CGAL::face_index, m))>;
      const auto border_vertex_kept = [&](vertex_descriptor v) { return kept_border && std::size_t(v) % 3 == 0; };
      const auto keep = [&](vertex_descriptor v, const Compact::Vertex_kind& kind, std::array<std::uint32_t, 2>&) {
        return !kind.on_border || border_vertex_kept(v);
      };
      // Shuffled, so that border vertices, dropped and kept, come between
      // interior ones, and the first kept one long after the first candidate.
      std::vector<vertex_descriptor> candidates(vertices(m).begin(), vertices(m).end());
      std::shuffle(candidates.begin(), candidates.end(), std::mt19937(7));
      std::size_t dropped = 0, border_kept = 0, first_kept_border = candidates.size();
      for(std::size_t i = 0; i < candidates.size(); ++i)
      {
        if(!m.is_border(candidates[i])) continue;
        if(!border_vertex_kept(candidates[i])) ++dropped;
        else if(border_kept++ == 0) first_kept_border = i;
      }
      if(kept_border) ASSERT_GT(first_kept_border, 50u) << name;
      ASSERT_GT(dropped, 0u) << name;
      ASSERT_EQ(border_kept > 0, kept_border == 1) << name;
      const auto check = [&](const Compact& c, const std::string& what) {
        for(std::size_t slot = 0; slot < c.number_of_free_vertices(); ++slot)
        {
          const vertex_descriptor v = c.free_vertex(slot);
          std::vector<std::uint32_t> faces_of_v, corners, star(c.star(slot).begin(), c.star(slot).end()),
            ring(c.ring(slot).begin(), c.ring(slot).end());
          for(auto f : faces_around_target(halfedge(v, m), m))
            if(f != boost::graph_traits<Mesh>::null_face())
            {
              faces_of_v.push_back(std::uint32_t(get(CGAL::face_index, m, f)));
              for(auto w : vertices_around_face(halfedge(f, m), m))
                if(w != v) corners.push_back(std::uint32_t(get(CGAL::vertex_index, m, w)));
            }
          std::sort(faces_of_v.begin(), faces_of_v.end());
          std::sort(star.begin(), star.end());
          ASSERT_EQ(star, faces_of_v) << name << ", " << what << ", slot " << slot;
          std::sort(corners.begin(), corners.end());
          corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
          std::sort(ring.begin(), ring.end());
          ASSERT_EQ(ring, corners) << name << ", " << what << ", slot " << slot;
        }
      };
      for(const bool parallel : {false, true})
      {
#ifdef CGAL_LINKED_WITH_TBB
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, parallel ? 2 : 1);
#endif
        const std::string what = parallel ? "2 threads" : "1 thread";
        Compact c(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m), get(CGAL::face_index, m), parallel);
        c.add_free_vertices(candidates, [](Mesh::Halfedge_index) { return false; }, keep, parallel, 7);
        ASSERT_EQ(c.number_of_free_vertices(), num_vertices(m) - dropped) << name << ", " << what;
        check(c, what);
        SMI::internal::Large_array<std::uint32_t> order(c.number_of_free_vertices());
        for(std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(order.size() - 1 - i);
        const vertex_descriptor last = c.free_vertex(order.size() - 1);
        c.reorder_free_vertices(order, parallel);
        ASSERT_EQ(c.free_vertex(0), last) << name << ", " << what;
        check(c, what + ", reversed");
      }
    }
}

// The per-vertex and per-face arrays of a call ask the kernel for huge pages
// (large_array.h, issue 6): the mapping that holds a large one carries the
// advice ("hg" among its VmFlags), so that its first writes fault once per
// 2 MiB rather than once per 4 KiB. Linux only, and only where transparent
// huge pages are not switched off.
TEST(LargeArray, LargeBlocksCarryTheHugePageAdvice)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE) && !defined(CGAL_SURFACE_MESH_IMPROVEMENT_NO_HUGE_PAGES)
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(thp, mode);
  if(mode.empty() || mode.find("[never]") != std::string::npos) GTEST_SKIP() << "transparent huge pages are off";
  // The VmFlags of the mapping that holds `address`, from /proc/self/smaps.
  const auto flags_at = [](const void* address) {
    std::ifstream smaps("/proc/self/smaps");
    const auto at = reinterpret_cast<std::uintptr_t>(address);
    bool inside = false;
    for(std::string line; std::getline(smaps, line);)
    {
      unsigned long long first = 0, last = 0;
      char dash = 0;
      std::istringstream head(line);
      if(head >> std::hex >> first >> dash >> last && dash == '-' && line.find(':') > line.find(' '))
        inside = first <= at && at < last;
      else if(inside && line.rfind("VmFlags:", 0) == 0)
        return line;
    }
    return std::string();
  };
  SMI::internal::Large_array<std::uint32_t> large(std::size_t(3) << 20, 7); // 12 MiB
  const std::string flags = flags_at(large.data() + large.size() / 2);
  ASSERT_FALSE(flags.empty()) << "no mapping found in /proc/self/smaps";
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
  EXPECT_EQ(large[large.size() / 2], 7u);
#else
  GTEST_SKIP() << "huge-page advice is for Linux";
#endif
}

// Growing a Large_array leaves elements of a trivial type unwritten (its
// pages untouched, so that the loop that fills it touches them first, on the
// threads that run it: issue 6), and still writes a value that is given and
// constructs elements of a type with a constructor of its own.
TEST(LargeArray, GrowsTrivialElementsUnwrittenAndOthersAsStdVector)
{
  SMI::internal::Large_array<std::uint32_t> given(1000, 7u);
  given.resize(3000, 9u);
  EXPECT_EQ(std::count(given.begin(), given.begin() + 1000, 7u), 1000);
  EXPECT_EQ(std::count(given.begin() + 1000, given.end(), 9u), 2000);
  SMI::internal::Large_array<SMI::internal::Vec3> points(1000, SMI::internal::Vec3(1, 2, 3));
  points.resize(3000); // Vec3() is (0, 0, 0)
  EXPECT_TRUE(points[999].x == 1 && points[999].y == 2 && points[999].z == 3);
  for(std::size_t i = 1000; i < points.size(); ++i)
    ASSERT_TRUE(points[i].x == 0 && points[i].y == 0 && points[i].z == 0) << i;
  SMI::internal::Large_array<Mesh::Vertex_index> descriptors(100);
  for(const auto v : descriptors) ASSERT_EQ(v, Mesh::Vertex_index()); // the null vertex
#if defined(__linux__)
  // 64 MiB, beyond glibc's largest mmap threshold: fresh pages from the
  // kernel, of which mincore() tells which are resident (written).
  const std::size_t page = std::size_t(::sysconf(_SC_PAGESIZE));
  SMI::internal::Large_array<std::uint32_t> unwritten(std::size_t(16) << 20);
  const auto resident_pages = [&](const void* first, std::size_t bytes) {
    const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(first) / page * page;
    const std::size_t pages = (reinterpret_cast<std::uintptr_t>(first) + bytes - begin + page - 1) / page;
    std::vector<unsigned char> in(pages);
    EXPECT_EQ(::mincore(reinterpret_cast<void*>(begin), pages * page, in.data()), 0);
    return std::size_t(std::count_if(in.begin(), in.end(), [](unsigned char c) { return (c & 1) != 0; }));
  };
  const std::size_t bytes = unwritten.size() * sizeof(std::uint32_t), pages = bytes / page;
  // At most the first page or two (the allocator's header) and, where a huge
  // page was given, one 2 MiB page.
  EXPECT_LT(resident_pages(unwritten.data(), bytes), pages / 8);
  std::fill(unwritten.begin(), unwritten.end(), 1u);
  EXPECT_GE(resident_pages(unwritten.data(), bytes), pages);
#endif
}

// Blocked_walk visits every element of a forward range once, in blocks, on any
// number of threads, and counts them.
TEST(IndexLoop, BlockedWalkVisitsEveryElementOnce)
{
  std::list<std::size_t> values;
  for(std::size_t i = 0; i < 10001; ++i) values.push_back(i);
  const SMI::internal::Blocked_walk<std::list<std::size_t>::const_iterator> walk(values, 1000);
  EXPECT_EQ(walk.size(), values.size());
  for(bool parallel : {false, true})
  {
    std::vector<std::atomic<int>> seen(values.size());
    walk.for_each(parallel, [&](std::size_t v) { ++seen[v]; });
    for(std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i].load(), 1) << i << (parallel ? " parallel" : "");
  }
  const std::list<std::size_t> none;
  const SMI::internal::Blocked_walk<std::list<std::size_t>::const_iterator> empty(none);
  EXPECT_EQ(empty.size(), 0u);
  empty.for_each(true, [&](std::size_t) { ADD_FAILURE() << "an empty range has no element"; });
}
