// Trapezium Drawing: what the paper claims of it, on generated and real meshes.
#include "test_support.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Surface_mesh_improvement/back_to_discrete_surface_smoothing.h>
#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>

#include <gtest/gtest.h>

#include <cmath>

namespace SMI = CGAL::Surface_mesh_improvement;
namespace params = CGAL::parameters;
using namespace smi_test;

namespace {

double max_radius_error(const Mesh& m, double radius)
{
  double e = 0;
  for(auto v : vertices(m)) e = std::max(e, std::abs(std::sqrt((m.point(v) - CGAL::ORIGIN).squared_length()) - radius));
  return e;
}

double mean_radius_error(const Mesh& m, double radius)
{
  double e = 0;
  for(auto v : vertices(m)) e += std::abs(std::sqrt((m.point(v) - CGAL::ORIGIN).squared_length()) - radius);
  return e / double(num_vertices(m));
}

} // namespace

TEST(TrapeziumDrawing, JitteredPlaneGridImprovesWithoutInversion)
{
  Mesh m;
  SMI::make_height_field_grid(20, [](double, double) { return 0.0; }, 0.24, 11, m);
  const auto normals = reference_normals(m);
  const Quality_summary before = quality_along(m, normals);
  ASSERT_EQ(before.inverted, 0u);
  const SMI::Improvement_report report = SMI::trapezium_drawing(m, params::number_of_iterations(5));
  const Quality_summary after = quality_along(m, normals);
  EXPECT_EQ(report.number_of_passes(), 5u);
  EXPECT_GT(report.moved_vertices_per_pass.front(), 0u);
  EXPECT_GT(after.min, before.min);
  EXPECT_GT(after.mean, before.mean);
  EXPECT_EQ(after.inverted, 0u);
  // A plane mesh stays in its plane: TD moves parallel to chords.
  for(auto v : vertices(m)) EXPECT_EQ(m.point(v).z(), 0.0);
}

TEST(TrapeziumDrawing, StaysOnTheSphereFarBetterThanLaplacian)
{
  Mesh td, lap;
  SMI::make_jittered_sphere(3, 1.0, 0.6, 5, td);
  ASSERT_TRUE(CGAL::is_closed(td));
  lap = td;
  const Quality_summary before = quality_along(td, reference_normals(td));
  ASSERT_LT(max_radius_error(td, 1.0), 1e-12);
  SMI::trapezium_drawing(td, params::number_of_iterations(5));
  SMI::laplacian_smoothing(lap, params::number_of_iterations(5));
  const double td_mean = mean_radius_error(td, 1.0), lap_mean = mean_radius_error(lap, 1.0);
  const double td_max = max_radius_error(td, 1.0), lap_max = max_radius_error(lap, 1.0);
  std::cout << "radius error after 5 passes, mean/max: TD " << td_mean << " / " << td_max << ", Laplacian "
            << lap_mean << " / " << lap_max << std::endl;
  EXPECT_LT(td_mean * 10, lap_mean);
  EXPECT_LT(td_max * 5, lap_max);
  // TD moves each vertex by a fraction of an edge along chords that tilt off
  // the tangent plane by about half an edge's angle: the error is a small
  // fraction of the edge length, while Laplacian shrinks the sphere by a
  // sizeable part of it.
  double edge = 0;
  for(auto e : edges(td)) edge += std::sqrt(CGAL::squared_distance(td.point(source(e, td)), td.point(target(e, td))));
  edge /= double(num_edges(td));
  EXPECT_LT(td_max, 0.1 * edge);
  EXPECT_GT(lap_mean, 0.3 * edge);
  EXPECT_GT(quality_along(td, reference_normals(td)).mean, before.mean);
}

TEST(TrapeziumDrawing, PyramidApexKeepsItsHeight)
{
  // Figure 1 of the paper: a pyramid on a square base, apex off-centre.
  Mesh m;
  const auto a = m.add_vertex(Point(-1, -1, 0)), b = m.add_vertex(Point(1, -1, 0)), c = m.add_vertex(Point(1, 1, 0)),
             d = m.add_vertex(Point(-1, 1, 0)), apex = m.add_vertex(Point(0.4, 0.2, 1));
  m.add_face(a, b, apex);
  m.add_face(b, c, apex);
  m.add_face(c, d, apex);
  m.add_face(d, a, apex);
  Mesh lap = m;
  const auto report = SMI::trapezium_drawing(m, params::number_of_iterations(5));
  EXPECT_GT(report.number_of_moves(), 0u);
  EXPECT_EQ(m.point(apex).z(), 1.0);
  EXPECT_LT(std::abs(m.point(apex).x()), 0.4);   // moved towards the axis
  SMI::laplacian_smoothing(lap, params::number_of_iterations(1));
  EXPECT_EQ(lap.point(apex).z(), 0.0); // Laplacian flattens it onto the base
}

TEST(TrapeziumDrawing, BorderAndConstrainedVerticesDoNotMove)
{
  Mesh m;
  SMI::make_height_field_grid(12, SMI::cubic_surface_height, 0.4, 2, m);
  auto constrained = m.add_property_map<vertex_descriptor, bool>("v:c", false).first;
  std::size_t i = 0;
  for(auto v : vertices(m)) constrained[v] = (i++ % 7 == 0);
  const auto before = positions(m);
  SMI::trapezium_drawing(m, params::number_of_iterations(3).vertex_is_constrained_map(constrained));
  i = 0;
  std::size_t moved = 0;
  for(auto v : vertices(m))
  {
    if(constrained[v] || m.is_border(v))
      EXPECT_EQ(m.point(v), before[i]);
    else
      moved += m.point(v) != before[i];
    ++i;
  }
  EXPECT_GT(moved, 0u);
}

TEST(TrapeziumDrawing, VertexRangeOverloadMovesOnlyTheRange)
{
  Mesh m;
  SMI::make_height_field_grid(10, SMI::cubic_surface_height, 0.4, 4, m);
  const auto before = positions(m);
  std::vector<vertex_descriptor> chosen;
  for(auto v : vertices(m))
    if(std::size_t(v) % 2 == 0) chosen.push_back(v);
  const auto report = SMI::trapezium_drawing(chosen, m, params::number_of_iterations(2));
  EXPECT_GT(report.number_of_moves(), 0u);
  for(auto v : vertices(m))
    if(std::size_t(v) % 2 == 1) EXPECT_EQ(m.point(v), before[std::size_t(v)]);
}

// A vertex given twice in the range is one free vertex, visited as once.
TEST(TrapeziumDrawing, AVertexListedTwiceCountsOnce)
{
  Mesh once;
  SMI::make_height_field_grid(10, SMI::cubic_surface_height, 0.4, 4, once);
  Mesh twice = once;
  std::vector<vertex_descriptor> all(vertices(once).begin(), vertices(once).end()), doubled = all;
  doubled.insert(doubled.end(), all.begin(), all.begin() + 40);
  const auto r1 = SMI::trapezium_drawing(all, once, params::number_of_iterations(2));
  const auto r2 = SMI::trapezium_drawing(doubled, twice, params::number_of_iterations(2));
  EXPECT_EQ(r2.number_of_free_vertices, r1.number_of_free_vertices);
  EXPECT_EQ(r2.moved_vertices_per_pass, r1.moved_vertices_per_pass);
  EXPECT_EQ(positions(twice), positions(once));
}

TEST(TrapeziumDrawing, CallbackCanStopTheRun)
{
  Mesh m;
  SMI::make_height_field_grid(10, SMI::cubic_surface_height, 0.4, 4, m);
  std::vector<double> progress;
  const auto report = SMI::trapezium_drawing(
    m, params::number_of_iterations(10).callback(std::function<bool(double)>([&](double p) {
      progress.push_back(p);
      return progress.size() < 3;
    })));
  EXPECT_TRUE(report.interrupted);
  EXPECT_EQ(report.number_of_passes(), 3u);
  ASSERT_EQ(progress.size(), 3u);
  EXPECT_DOUBLE_EQ(progress[0], 0.1);
  EXPECT_DOUBLE_EQ(progress[2], 0.3);
}

// Within a pass the callback is called every 16384 vertices: a false there
// stops the pass where it is, keeps the moves made so far, and sets
// `interrupted`; a false after the last pass stops nothing, and does not.
TEST(TrapeziumDrawing, CallbackCanStopWithinAPassAndAfterTheLastDoesNothing)
{
  Mesh input;
  SMI::make_jittered_sphere(6, 1.0, 0.3, 3, input); // 40,962 vertices: two calls within a pass
  Mesh stopped = input;
  std::vector<double> progress;
  const auto report = SMI::trapezium_drawing(
    stopped, params::number_of_iterations(3).callback(std::function<bool(double)>([&](double p) {
      progress.push_back(p);
      return false;
    })));
  ASSERT_EQ(progress.size(), 1u);
  EXPECT_GT(progress[0], 0.0);
  EXPECT_LT(progress[0], 1.0 / 3.0); // within the first pass
  EXPECT_TRUE(report.interrupted);
  ASSERT_EQ(report.number_of_passes(), 1u);
  EXPECT_GT(report.moved_vertices_per_pass[0], 0u);
  EXPECT_LT(report.moved_vertices_per_pass[0] + report.rejected_moves_per_pass[0], report.number_of_free_vertices);
  std::size_t moved = 0;
  for(auto v : vertices(stopped)) moved += stopped.point(v) != input.point(v);
  EXPECT_EQ(moved, report.moved_vertices_per_pass[0]);

  Mesh full = input, reference = input;
  const auto last = SMI::trapezium_drawing(
    full, params::number_of_iterations(2).callback(std::function<bool(double)>([](double p) { return p < 1; })));
  SMI::trapezium_drawing(reference, params::number_of_iterations(2));
  EXPECT_FALSE(last.interrupted);
  EXPECT_EQ(last.number_of_passes(), 2u);
  EXPECT_EQ(positions(full), positions(reference));
}

TEST(TrapeziumDrawing, WithoutTheQualityCheckEveryCandidateIsTaken)
{
  Mesh m;
  SMI::make_height_field_grid(10, [](double, double) { return 0.0; }, 0.45, 9, m);
  const auto report = SMI::trapezium_drawing(m, params::use_safety_constraints(false));
  EXPECT_EQ(report.rejected_moves_per_pass.front(), 0u);
  EXPECT_EQ(report.moved_vertices_per_pass.front(), report.number_of_free_vertices);
}

TEST(TrapeziumDrawing, RejectsFacesOfOtherDegreesAndLeavesTheMeshAlone)
{
  // A closed pentagonal prism: every vertex is free and touches a pentagon.
  Mesh m;
  std::vector<vertex_descriptor> bottom, top;
  for(int i = 0; i < 5; ++i)
  {
    bottom.push_back(m.add_vertex(Point(std::cos(2 * M_PI * i / 5), std::sin(2 * M_PI * i / 5), 0)));
    top.push_back(m.add_vertex(Point(std::cos(2 * M_PI * i / 5), std::sin(2 * M_PI * i / 5), 1.3)));
  }
  m.add_face(std::vector<vertex_descriptor>(bottom.rbegin(), bottom.rend()));
  m.add_face(top);
  for(int i = 0; i < 5; ++i) m.add_face(bottom[i], bottom[(i + 1) % 5], top[(i + 1) % 5], top[i]);
  ASSERT_TRUE(CGAL::is_closed(m));
  const auto before = positions(m);
  try
  {
    SMI::trapezium_drawing(m);
    FAIL() << "pentagons have no signed quality";
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("has 5 sides"), std::string::npos) << e.what();
  }
  EXPECT_EQ(positions(m), before);
}

// The four instantiations the package promises.
template <class MeshType>
class TrapeziumDrawingGeneric : public ::testing::Test {};
using Mesh_types = ::testing::Types<CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>,
                                    CGAL::Surface_mesh<Epick::Point_3>,
                                    CGAL::Polyhedron_3<CGAL::Simple_cartesian<double>>, CGAL::Polyhedron_3<Epick>>;
TYPED_TEST_SUITE(TrapeziumDrawingGeneric, Mesh_types);

TYPED_TEST(TrapeziumDrawingGeneric, SameResultOnEveryMeshAndKernel)
{
  TypeParam m;
  SMI::make_height_field_grid(12, SMI::cubic_surface_height, 0.4, 8, m);
  const auto report = SMI::trapezium_drawing(m, params::number_of_iterations(3));
  EXPECT_GT(report.number_of_moves(), 0u);

  // Reference: the same run on Surface_mesh with Epick.
  Mesh reference;
  SMI::make_height_field_grid(12, SMI::cubic_surface_height, 0.4, 8, reference);
  SMI::trapezium_drawing(reference, params::number_of_iterations(3));
  const auto p = positions(m);
  const auto q = positions(reference);
  ASSERT_EQ(p.size(), q.size());
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    EXPECT_EQ(p[i].x(), q[i].x());
    EXPECT_EQ(p[i].y(), q[i].y());
    EXPECT_EQ(p[i].z(), q[i].z());
  }
}

// A vertex on a face with a coordinate that is NaN or infinite is refused,
// naming the vertex, before anything moves: on every path (plain, projected,
// bounded, a baseline without the quality check). It once crashed the jet fits
// and the AABB trees of the bounds, and froze its neighbours silently.
TEST(TrapeziumDrawing, NonFinitePointsAreRefusedBeforeAnythingMoves)
{
  for(const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL})
  {
    Mesh start;
    SMI::make_height_field_grid(8, SMI::cubic_surface_height, 0.3, 4, start);
    const vertex_descriptor v(30);
    start.point(v) = Point(start.point(v).x(), bad, start.point(v).z());
    const auto refused = [&](const std::string& what, const auto& call) {
      Mesh m;
      const std::string message = refusal_message(start, call, m);
      EXPECT_NE(message.find("vertex 30 "), std::string::npos) << what << ": " << message;
      const auto p = positions(m), q = positions(start);
      ASSERT_EQ(p.size(), q.size());
      for(std::size_t i = 0; i < p.size(); ++i)
        if(i != 30) EXPECT_EQ(p[i], q[i]) << what << ", vertex " << i;
    };
    refused("td", [](Mesh& m) { SMI::trapezium_drawing(m); });
    refused("td, jet", [](Mesh& m) { SMI::trapezium_drawing(m, SMI::parameters::projection(SMI::Projection::JET)); });
    refused("td, bound", [](Mesh& m) { SMI::trapezium_drawing(m, SMI::parameters::maximum_relative_deviation(0.01)); });
    refused("laplacian", [](Mesh& m) { SMI::laplacian_smoothing(m); });
    // BDS builds a copy and a tree of the input first: the refusal comes before
    // them (a NaN there tripped a CGAL assertion first, in builds with assertions on).
    refused("bds", [](Mesh& m) { SMI::back_to_discrete_surface_smoothing(m); });
  }
  // An isolated vertex is no part of the surface: its coordinates are not read.
  Mesh m;
  SMI::make_height_field_grid(8, SMI::cubic_surface_height, 0.3, 4, m);
  m.add_vertex(Point(std::nan(""), 0, 0));
  EXPECT_GT(SMI::trapezium_drawing(m).number_of_moves(), 0u);
}

// An exception from the callback reaches the caller, and the mesh holds the
// moves made before it whatever the point map: worked on in place (a
// Surface_mesh of doubles) or through a copy written back (a Polyhedron_3).
TEST(TrapeziumDrawing, AnExceptionFromTheCallbackLeavesTheMovesMadeSoFar)
{
  struct Stop
  {
  };
  Mesh grid;
  SMI::make_height_field_grid(200, SMI::cubic_surface_height, 0.3, 6, grid); // 39,601 free vertices
  const auto normals = reference_normals(grid);
  // Thrown at the first call within pass 1 (after 16384 visits), on both paths.
  const auto throw_mid_pass = [](double share) -> bool {
    if(share > 0 && share < 1) throw Stop();
    return true;
  };
  Mesh in_place = grid;
  EXPECT_THROW(SMI::trapezium_drawing(in_place, CGAL::parameters::callback(throw_mid_pass)), Stop);
  EXPECT_NE(positions(in_place), positions(grid));
  EXPECT_LE(quality_along(in_place, normals).inverted, quality_along(grid, normals).inverted);

  CGAL::Polyhedron_3<Epick> copied;
  CGAL::copy_face_graph(grid, copied);
  const auto start = [&] {
    std::vector<Point> p;
    for(auto v : vertices(copied)) p.push_back(v->point());
    return p;
  }();
  EXPECT_THROW(SMI::trapezium_drawing(copied, CGAL::parameters::callback(throw_mid_pass)), Stop);
  std::vector<Point> after;
  for(auto v : vertices(copied)) after.push_back(v->point());
  EXPECT_NE(after, start) << "the moves made before the exception are written back";
}
