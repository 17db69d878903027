// CGAL's named parameters as the smoothers take them: `geom_traits`, the
// index maps, and the concurrency tag `Parallel_if_available_tag`.
#include "test_support.h"

#include <CGAL/Surface_mesh_improvement/angle_based_smoothing.h>
#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/measures.h>
#include <CGAL/Surface_mesh_improvement/parameters.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <type_traits>

namespace SMI = CGAL::Surface_mesh_improvement;
namespace params = CGAL::parameters;
using namespace smi_test;

namespace {

// A kernel whose point construction counts its calls: the engine builds the
// points it writes back with `geom_traits`' `construct_point_3_object()`, so a
// traits object given by the caller must be the one used.
struct Counting_kernel : Epick
{
  struct Construct_point_3
  {
    std::size_t* calls;
    Epick::Point_3 operator()(const Epick::FT& x, const Epick::FT& y, const Epick::FT& z) const
    {
      ++*calls;
      return Epick::Point_3(x, y, z);
    }
  };
  std::size_t* calls = nullptr;
  Construct_point_3 construct_point_3_object() const { return Construct_point_3{calls}; }
};

Mesh jittered_sphere(double jitter = 0.4, std::uint64_t seed = 7)
{
  Mesh m;
  SMI::make_jittered_sphere(3, 1.0, jitter, seed, m);
  return m;
}

std::size_t number_of_differing_points(const Mesh& a, const Mesh& b)
{
  std::size_t n = 0;
  for(vertex_descriptor v : vertices(a)) n += a.point(v) != b.point(v);
  return n;
}

// Index maps that number the vertices and the faces in a shuffled order.
struct Shuffled_indices
{
  Mesh::Property_map<vertex_descriptor, std::size_t> vertex;
  Mesh::Property_map<face_descriptor, std::size_t> face;
};

Shuffled_indices add_shuffled_indices(Mesh& m, unsigned seed)
{
  std::vector<std::size_t> pv(num_vertices(m)), pf(num_faces(m));
  std::iota(pv.begin(), pv.end(), std::size_t(0));
  std::iota(pf.begin(), pf.end(), std::size_t(0));
  std::mt19937 g(seed);
  std::shuffle(pv.begin(), pv.end(), g);
  std::shuffle(pf.begin(), pf.end(), g);
  Shuffled_indices s{m.add_property_map<vertex_descriptor, std::size_t>("v:shuffled").first,
                     m.add_property_map<face_descriptor, std::size_t>("f:shuffled").first};
  for(vertex_descriptor v : vertices(m)) s.vertex[v] = pv[v.idx()];
  for(face_descriptor f : faces(m)) s.face[f] = pf[f.idx()];
  return s;
}

} // namespace

TEST(NamedParameters, GeomTraitsBuildsThePointsWrittenBack)
{
  const Mesh start = jittered_sphere();
  Mesh plain = start, counted = start;
  const SMI::Improvement_report r = SMI::trapezium_drawing(plain, params::number_of_iterations(3));
  std::size_t calls = 0;
  Counting_kernel traits;
  traits.calls = &calls;
  const SMI::Improvement_report rc =
    SMI::trapezium_drawing(counted, params::number_of_iterations(3).geom_traits(traits));
  ASSERT_GT(r.number_of_moves(), 0u);
  EXPECT_EQ(rc.number_of_moves(), r.number_of_moves());
  EXPECT_EQ(number_of_differing_points(plain, counted), 0u);
  // Every vertex that moved got its point from the caller's traits; none more
  // than once per pass.
  const std::size_t moved = number_of_differing_points(start, counted);
  EXPECT_GE(calls, moved);
  EXPECT_LE(calls, 3 * num_vertices(start));

  // The baselines write back through the same engine.
  Mesh laplacian = start;
  calls = 0;
  SMI::laplacian_smoothing(laplacian, params::number_of_iterations(2).geom_traits(traits));
  EXPECT_GE(calls, number_of_differing_points(start, laplacian));
  EXPECT_GT(calls, 0u);
}

// A point map whose put() takes the map as non-const, as CGAL's converter
// map does: the caller's traits still build the points, through that map.
TEST(NamedParameters, GeomTraitsThroughAConverterPointMap)
{
  using Exact_mesh = CGAL::Surface_mesh<CGAL::Epeck::Point_3>;
  const Mesh start = jittered_sphere();
  Exact_mesh exact = copy_in_order<CGAL::Epeck::Point_3>(start);
  Exact_mesh counted = exact;
  using Converter = CGAL::Cartesian_converter_property_map<Epick::Point_3, std::decay_t<decltype(exact.points())>>;
  const SMI::Improvement_report plain =
    SMI::trapezium_drawing(exact, params::number_of_iterations(2).vertex_point_map(Converter(exact.points())));
  std::size_t calls = 0;
  Counting_kernel traits;
  traits.calls = &calls;
  const SMI::Improvement_report with_traits = SMI::trapezium_drawing(
    counted, params::number_of_iterations(2).vertex_point_map(Converter(counted.points())).geom_traits(traits));
  ASSERT_GT(plain.number_of_moves(), 0u);
  EXPECT_EQ(with_traits.number_of_moves(), plain.number_of_moves());
  EXPECT_GT(calls, 0u);
  for(auto v : vertices(exact)) EXPECT_EQ(exact.point(v), counted.point(v));
}

// The vertex and face indices only number the call's arrays: shuffled index
// maps give the positions of the mesh's own indices, on one thread and on all.
TEST(NamedParameters, ShuffledIndexMapsGiveTheResultOfTheMeshsOwn)
{
  const Mesh start = jittered_sphere();
  Mesh own = start;
  SMI::trapezium_drawing(own, params::number_of_iterations(3));
  Mesh own_angle = start;
  SMI::angle_based_smoothing(own_angle, params::number_of_iterations(2));

  for(unsigned seed : {1u, 2u})
  {
    Mesh m = start;
    const Shuffled_indices s = add_shuffled_indices(m, seed);
    Mesh parallel = m, angle = m;
    const auto np = params::number_of_iterations(3).vertex_index_map(s.vertex).face_index_map(s.face);
    SMI::trapezium_drawing(m, np);
    SMI::trapezium_drawing<CGAL::Parallel_if_available_tag>(parallel, np);
    SMI::angle_based_smoothing(angle,
                               params::number_of_iterations(2).vertex_index_map(s.vertex).face_index_map(s.face));
    EXPECT_EQ(number_of_differing_points(own, m), 0u) << "seed " << seed;
    EXPECT_EQ(number_of_differing_points(own, parallel), 0u) << "seed " << seed;
    EXPECT_EQ(number_of_differing_points(own_angle, angle), 0u) << "seed " << seed;

    // The measures take the face index map too.
    const SMI::Quality_statistics q_own = SMI::quality_statistics(own);
    const SMI::Quality_statistics q = SMI::quality_statistics(m, params::face_index_map(s.face));
    EXPECT_EQ(q.min_quality, q_own.min_quality);
    EXPECT_EQ(q.mean_quality, q_own.mean_quality);
  }
}

// `Parallel_if_available_tag` is `Parallel_tag` when TBB is linked and
// `Sequential_tag` otherwise: the result is the sequential one either way.
TEST(NamedParameters, ParallelIfAvailableGivesTheSequentialResult)
{
  for(double jitter : {0.3, 0.6})
  {
    const Mesh start = jittered_sphere(jitter, 11);
    Mesh sequential = start, available = start, laplacian_seq = start, laplacian_available = start;
    const auto rs = SMI::trapezium_drawing<CGAL::Sequential_tag>(sequential, params::number_of_iterations(4));
    const auto ra = SMI::trapezium_drawing<CGAL::Parallel_if_available_tag>(available, params::number_of_iterations(4));
    EXPECT_GT(rs.number_of_moves(), 0u);
    EXPECT_EQ(rs.moved_vertices_per_pass, ra.moved_vertices_per_pass);
    EXPECT_EQ(rs.rejected_moves_per_pass, ra.rejected_moves_per_pass);
    EXPECT_EQ(number_of_differing_points(sequential, available), 0u) << "jitter " << jitter;
    SMI::laplacian_smoothing<CGAL::Sequential_tag>(laplacian_seq, params::number_of_iterations(2));
    SMI::laplacian_smoothing<CGAL::Parallel_if_available_tag>(laplacian_available, params::number_of_iterations(2));
    EXPECT_EQ(number_of_differing_points(laplacian_seq, laplacian_available), 0u) << "jitter " << jitter;
  }
}
