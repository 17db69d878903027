// The paper's measures on cases with known answers.
#include "test_support.h"

#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/measures.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>
#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Polygon_mesh_processing/transform.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>

namespace SMI = CGAL::Surface_mesh_improvement;
namespace params = CGAL::parameters;
using namespace smi_test;

TEST(Measures, QualityStatisticsHistogram)
{
  Mesh m;
  SMI::make_height_field_grid(10, [](double, double) { return 0.0; }, 0.2, 4, m);
  const SMI::Quality_statistics s = SMI::quality_statistics(m);
  EXPECT_EQ(s.number_of_faces, num_faces(m));
  EXPECT_EQ(s.inverted_faces, 0u);
  double total = 0;
  for(double p : s.histogram_percent) total += p;
  EXPECT_NEAR(total, 100.0, 1e-9);
  EXPECT_EQ(s.histogram_percent[0], 0.0);
  EXPECT_GT(s.min_quality, 0.0);
  EXPECT_LE(s.min_quality, s.mean_quality);
  // Fold one face over: it is counted as inverted, in the first bin.
  const vertex_descriptor v(5 * 11 + 5);
  m.point(v) = Point(m.point(v).x() + 0.35, m.point(v).y(), 0);
  const SMI::Quality_statistics folded = SMI::quality_statistics(m);
  EXPECT_GT(folded.inverted_faces, 0u);
  EXPECT_NEAR(folded.histogram_percent[0], 100.0 * double(folded.inverted_faces) / double(num_faces(m)), 1e-12);
  EXPECT_LT(folded.min_quality, 0.0);
}

TEST(Measures, CubeVolumeAndScaledCopy)
{
  Mesh cube;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(2, 0, 0), Point(2, 2, 0), Point(0, 2, 0), Point(0, 2, 2), Point(0, 0, 2),
                        Point(2, 0, 2), Point(2, 2, 2), cube);
  Mesh scaled = cube;
  CGAL::Polygon_mesh_processing::transform(CGAL::Aff_transformation_3<Epick>(CGAL::SCALING, 1.1), scaled);
  const SMI::Shape_change c = SMI::shape_change(cube, scaled);
  // The volume is 8 with either orientation: the change is what must be right.
  EXPECT_NEAR(c.volume_change_percent, 100 * (1.331 - 1), 1e-9);
  EXPECT_NEAR(c.vertex_normal_degrees.max, 0.0, 1e-9);
  EXPECT_NEAR(c.dihedral_angle_degrees.max, 0.0, 1e-9);
  // A cube corner has angle defect pi/2.
  const auto g = SMI::internal::discrete_geometry(cube, get(CGAL::vertex_point, cube));
  EXPECT_NEAR(std::abs(g.volume), 8.0, 1e-12);
  for(double k : g.gaussian_curvature) EXPECT_NEAR(k, (M_PI / 2) / (3 * 4.0 / 4), 1e-12);
  // Its edges are convex, with dihedral angle 90 degrees.
  for(double b : g.dihedral_angle) EXPECT_NEAR(std::abs(b), M_PI / 2, 1e-12);
}

TEST(Measures, SphereCurvatures)
{
  Mesh m;
  SMI::make_jittered_sphere(4, 2.0, 0.0, 1, m);
  const auto g = SMI::internal::discrete_geometry(m, get(CGAL::vertex_point, m));
  double mean_k = 0, mean_h = 0;
  for(std::size_t i = 0; i < g.gaussian_curvature.size(); ++i)
  {
    mean_k += g.gaussian_curvature[i];
    mean_h += g.mean_curvature[i];
  }
  mean_k /= double(g.gaussian_curvature.size());
  mean_h /= double(g.mean_curvature.size());
  EXPECT_NEAR(mean_k, 0.25, 0.01); // 1 / R^2
  EXPECT_NEAR(mean_h, 0.5, 0.01);  // 1 / R, positive: convex with outward normals
  EXPECT_NEAR(g.volume, 4.0 / 3.0 * M_PI * 8, 0.02 * 4.0 / 3.0 * M_PI * 8);
}

// The sphere of radius 1 against the same sphere scaled by 2: K goes from 1 to
// 1/4 and H from 1 to 1/2 at every vertex, up to the discretization.
TEST(Measures, CurvatureChangesOfAScaledSphere)
{
  Mesh unit, twice;
  SMI::make_jittered_sphere(4, 1.0, 0.0, 1, unit);
  SMI::make_jittered_sphere(4, 2.0, 0.0, 1, twice);
  const SMI::Shape_change c = SMI::shape_change(unit, twice);
  EXPECT_NEAR(c.gaussian_curvature.mean, 0.75, 0.03);
  EXPECT_NEAR(c.mean_curvature.mean, 0.5, 0.02);
  EXPECT_NEAR(c.volume_change_percent, 700, 1e-6);
  EXPECT_NEAR(c.vertex_normal_degrees.max, 0.0, 1e-9);
}

TEST(Measures, RotatedCopyChangesNothingButTheDeviation)
{
  Mesh m;
  SMI::make_jittered_sphere(2, 1.0, 0.3, 3, m);
  Mesh rotated = m;
  const double c = std::cos(0.3), s = std::sin(0.3);
  CGAL::Polygon_mesh_processing::transform(CGAL::Aff_transformation_3<Epick>(c, -s, 0, s, c, 0, 0, 0, 1), rotated);
  const SMI::Shape_change change = SMI::shape_change(m, rotated);
  EXPECT_NEAR(change.volume_change_percent, 0.0, 1e-9);
  EXPECT_NEAR(change.dihedral_angle_degrees.max, 0.0, 1e-7);
  EXPECT_NEAR(change.gaussian_curvature.max, 0.0, 1e-8);
  EXPECT_NEAR(change.mean_curvature.max, 0.0, 1e-8);
  // The vertex normals rotate with the mesh, by 0.3 rad about z at most.
  EXPECT_LE(change.vertex_normal_degrees.max, 0.3 * 180 / M_PI + 1e-9);
  // Identity: nothing at all.
  const SMI::Shape_change none = SMI::shape_change(m, m);
  EXPECT_EQ(none.deviation.max, 0.0);
  EXPECT_EQ(none.vertex_normal_degrees.max, 0.0);
  EXPECT_EQ(none.volume_change_percent, 0.0);
}

TEST(Measures, DeviationFromTheOriginalSurface)
{
  Mesh m;
  SMI::make_height_field_grid(8, [](double, double) { return 0.0; }, 0.2, 4, m);
  Mesh lifted = m;
  for(auto v : vertices(lifted)) lifted.point(v) = lifted.point(v) + Vector(0, 0, 0.01);
  const SMI::Shape_change change = SMI::shape_change(m, lifted);
  EXPECT_NEAR(change.deviation.max, 0.01, 1e-12);
  EXPECT_NEAR(change.deviation.mean, 0.01, 1e-12);
  EXPECT_NEAR(change.relative_deviation.max, 0.01 / std::sqrt(8.0), 1e-12);
  // The other way round, from the original's vertices to the lifted plane: the same.
  EXPECT_NEAR(change.input_deviation.max, 0.01, 1e-12);
  EXPECT_NEAR(change.input_deviation.mean, 0.01, 1e-12);
  EXPECT_NEAR(change.relative_input_deviation.max, 0.01 / std::sqrt(8.0), 1e-12);
  Mesh other;
  SMI::make_height_field_grid(7, [](double, double) { return 0.0; }, 0.2, 4, other);
  EXPECT_THROW(SMI::shape_change(m, other), std::invalid_argument);
}

// A corner of a cube slid along one of its faces: every vertex of the result
// is on the original surface, so only the input deviation sees that the
// corner was cut off. The original corner is at least as far from the result
// as from the plane of any triangle of the result's sides that now reach it,
// about 0.49 (the plane through (0.5, 0.5, 0), (0, 0, 2) and (0, 2, 2)).
TEST(Measures, InputDeviationSeesACornerCutOff)
{
  Mesh cube;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(2, 0, 0), Point(2, 2, 0), Point(0, 2, 0), Point(0, 2, 2), Point(0, 0, 2),
                        Point(2, 0, 2), Point(2, 2, 2), cube);
  Mesh cut = cube;
  for(auto v : vertices(cut))
    if(cut.point(v) == Point(0, 0, 0)) cut.point(v) = Point(0.5, 0.5, 0);
  const SMI::Shape_change c = SMI::shape_change(cube, cut);
  EXPECT_LT(c.deviation.max, 1e-12);
  EXPECT_GT(c.input_deviation.max, 0.1);
  EXPECT_GT(c.relative_input_deviation.max, 0.1 / std::sqrt(12.0));
  EXPECT_LT(c.volume_change_percent, 0);
  // Nothing moved: nothing either way.
  const SMI::Shape_change same = SMI::shape_change(cube, cube);
  EXPECT_EQ(same.input_deviation.max, 0.0);
}

TEST(Measures, AnalyticCubicSurface)
{
  const SMI::Height_field cubic = SMI::Height_field::cubic();
  // Closest foot of a point lifted along the normal comes back to the start.
  const auto n = cubic.normal(0.3, -0.2);
  const double x = 0.3 + 1e-3 * n[0], y = -0.2 + 1e-3 * n[1], z = cubic.f(0.3, -0.2) + 1e-3 * n[2];
  EXPECT_NEAR(cubic.distance(x, y, z), 1e-3, 1e-12);
  // Normals: orthogonal to the tangent (1, 0, fx) and (0, 1, fy).
  EXPECT_NEAR(n[0] + n[2] * cubic.fx(0.3, -0.2), 0.0, 1e-15);
  EXPECT_NEAR(n[1] + n[2] * cubic.fy(0.3, -0.2), 0.0, 1e-15);
  // A fine mesh sampled on the surface: small E, normals close to analytic.
  Mesh m;
  SMI::make_height_field_grid(64, SMI::cubic_surface_height, 0.2, 3, m);
  const SMI::Height_field_comparison c = SMI::compare_with_height_field(m, cubic);
  EXPECT_LT(c.deviation.max, 1e-12);
  EXPECT_LT(c.vertex_normal_degrees.mean, 1.0);
  // Pointwise discrete curvatures do not converge on meshes of mixed valence
  // (this grid alternates valences 4 and 8), so only their agreement is
  // checked: a wrong sign convention would make the error about twice |H|.
  double mean_abs_h = 0;
  for(auto v : vertices(m)) mean_abs_h += std::abs(cubic.mean_curvature(m.point(v).x(), m.point(v).y()));
  mean_abs_h /= double(num_vertices(m));
  EXPECT_LT(c.mean_curvature.mean, 0.5 * mean_abs_h);
  // An isolated vertex off the surface is no part of the mesh's surface: E does not see it.
  Mesh with_isolated = m;
  with_isolated.add_vertex(Point(0, 0, 100));
  const SMI::Height_field_comparison ci = SMI::compare_with_height_field(with_isolated, cubic);
  EXPECT_EQ(ci.deviation.max, c.deviation.max);
  EXPECT_EQ(ci.deviation.mean, c.deviation.mean);
}

TEST(Measures, HistogramBinEdgesAndIsolatedVertices)
{
  using SMI::internal::quality_bin;
  EXPECT_EQ(quality_bin(-1e-300), 0u);
  EXPECT_EQ(quality_bin(0.0), 1u);
  EXPECT_EQ(quality_bin(0.2), 2u);
  EXPECT_EQ(quality_bin(0.4), 3u);
  EXPECT_EQ(quality_bin(0.6), 4u); // 0.6 / 0.2 is 2.9999999999999996 in doubles
  EXPECT_EQ(quality_bin(0.8), 5u);
  EXPECT_EQ(quality_bin(1.0), 5u);
  EXPECT_EQ(quality_bin(std::nextafter(0.6, 0.0)), 3u);
  // An isolated vertex far away changes neither the deviation nor the diagonal.
  Mesh m;
  m.add_face(m.add_vertex(Point(0, 0, 0)), m.add_vertex(Point(1, 0, 0)), m.add_vertex(Point(0, 1, 0)));
  Mesh with_isolated = m;
  with_isolated.add_vertex(Point(100, 100, 100));
  EXPECT_EQ(SMI::shape_change(with_isolated, with_isolated).deviation.max, 0.0);
  Mesh lifted = m;
  for(auto v : vertices(lifted)) lifted.point(v) = lifted.point(v) + Vector(0, 0, 0.1);
  Mesh lifted_isolated = lifted;
  lifted_isolated.add_vertex(Point(100, 100, 100));
  EXPECT_DOUBLE_EQ(SMI::shape_change(with_isolated, lifted_isolated).relative_deviation.max,
                   SMI::shape_change(m, lifted).relative_deviation.max);
}

TEST(Measures, FarPointsFindTheirClosestFootAndDihedralChangeWraps)
{
  const SMI::Height_field cubic = SMI::Height_field::cubic();
  // A point well below the steep part: Newton from straight below can run off.
  for(const auto& p : std::vector<std::array<double, 3>>{{0.9, 0.8, -3.0}, {-0.7, 0.9, 1.0}, {0.5, -0.95, 2.0}})
  {
    const double d = cubic.distance(p[0], p[1], p[2]);
    double brute = HUGE_VAL;
    for(int i = -400; i <= 400; ++i)
      for(int j = -400; j <= 400; ++j)
      {
        const double x = p[0] + 3.0 * i / 400, y = p[1] + 3.0 * j / 400, z = cubic.f(x, y);
        brute = std::min(brute, std::sqrt((x - p[0]) * (x - p[0]) + (y - p[1]) * (y - p[1]) + (z - p[2]) * (z - p[2])));
      }
    // The brute-force grid (step 0.0075) is an upper bound a little above the true distance.
    EXPECT_LE(d, brute + 1e-9);
    EXPECT_GE(d, brute - 0.05);
  }
  // Two faces folded back to back: a tiny move flips the signed dihedral angle
  // from about +180 to about -180 degrees; the change is tiny too.
  Mesh m;
  const auto a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)), c = m.add_vertex(Point(0.5, 1, 0)),
             d = m.add_vertex(Point(0.5, 1, 0.001));
  m.add_face(a, b, c);
  m.add_face(b, a, d);
  Mesh moved = m;
  moved.point(d) = Point(0.5, 1, -0.001);
  EXPECT_LT(SMI::shape_change(m, moved).dihedral_angle_degrees.max, 1.0);
}

// face_normal_map: the qualities are measured along the given directions
// (normalized), not along the reference normals recomputed from the mesh.
TEST(Measures, FaceNormalMapGivesTheDirectionsToMeasureAlong)
{
  Mesh m;
  SMI::make_height_field_grid(6, [](double x, double y) { return 0.3 * x * x - 0.2 * y * y * y; }, 0.2, 11, m);
  const auto fim = get(CGAL::face_index, m);
  std::vector<Vector> reference(num_faces(m));
  SMI::reference_face_normals(m, boost::make_iterator_property_map(reference.begin(), fim));
  std::vector<double> by_default(num_faces(m)), along(num_faces(m));
  SMI::face_signed_qualities(m, boost::make_iterator_property_map(by_default.begin(), fim));

  // The references themselves, scaled: the same values (the directions are normalized).
  std::vector<Vector> given(reference);
  for(Vector& n : given) n = 7.5 * n;
  auto given_map = boost::make_iterator_property_map(given.begin(), fim);
  SMI::face_signed_qualities(m, boost::make_iterator_property_map(along.begin(), fim), params::face_normal_map(given_map));
  for(std::size_t i = 0; i < along.size(); ++i) EXPECT_NEAR(along[i], by_default[i], 1e-12) << "face " << i;

  // Three faces measured along their reversed reference: exactly they read negative, with the opposite value.
  const std::size_t flipped[3] = {0, 7, num_faces(m) - 1};
  for(std::size_t i : flipped) given[i] = -given[i];
  SMI::face_signed_qualities(m, boost::make_iterator_property_map(along.begin(), fim), params::face_normal_map(given_map));
  std::size_t negative = 0;
  for(std::size_t i = 0; i < along.size(); ++i)
  {
    const bool is_flipped = i == flipped[0] || i == flipped[1] || i == flipped[2];
    ASSERT_GT(by_default[i], 0) << "face " << i;
    EXPECT_NEAR(along[i], is_flipped ? -by_default[i] : by_default[i], 1e-12) << "face " << i;
    negative += along[i] < 0;
  }
  EXPECT_EQ(negative, 3u);

  const SMI::Quality_statistics s0 = SMI::quality_statistics(m);
  const SMI::Quality_statistics s = SMI::quality_statistics(m, params::face_normal_map(given_map));
  EXPECT_EQ(s0.inverted_faces, 0u);
  EXPECT_EQ(s.inverted_faces, 3u);
  EXPECT_EQ(s.histogram_count[0], 3u);
  EXPECT_NEAR(s.min_quality, -(std::max)({by_default[0], by_default[7], by_default[num_faces(m) - 1]}), 1e-12);
}

// A Surface_mesh with removed elements not yet collected: shape_change()
// compares the elements its ranges walk, not num_vertices() and the like
// (which count the removed ones too).
TEST(Measures, ShapeChangeCountsTheLiveElementsOfAMeshWithGarbage)
{
  Mesh holed;
  SMI::make_jittered_sphere(3, 1.0, 0.4, 7, holed);
  CGAL::Euler::make_hole(CGAL::Euler::remove_center_vertex(halfedge(vertex_descriptor(100), holed), holed), holed);
  ASSERT_TRUE(holed.has_garbage());
  // The same live elements in the same order, without garbage.
  const auto live_copy = [](const Mesh& from) { return copy_in_order<Point>(from); };
  Mesh smoothed_with_garbage = holed;
  SMI::trapezium_drawing(smoothed_with_garbage);
  Mesh smoothed_live = live_copy(holed);
  SMI::trapezium_drawing(smoothed_live);
  const SMI::Shape_change with_garbage = SMI::shape_change(holed, smoothed_with_garbage);
  const SMI::Shape_change mixed = SMI::shape_change(holed, smoothed_live); // was refused
  const SMI::Shape_change live = SMI::shape_change(live_copy(holed), smoothed_live);
  EXPECT_NE(with_garbage.volume_change_percent, 0.0);
  EXPECT_EQ(mixed.volume_change_percent, with_garbage.volume_change_percent);
  EXPECT_EQ(live.volume_change_percent, with_garbage.volume_change_percent);
  EXPECT_EQ(mixed.dihedral_angle_degrees.max, live.dihedral_angle_degrees.max);
  // Same num_vertices(), num_edges() and num_faces() as the whole sphere, one vertex fewer: refused
  // (it was accepted, and read past the end of the result's arrays).
  Mesh whole;
  SMI::make_jittered_sphere(3, 1.0, 0.4, 7, whole);
  ASSERT_EQ(num_vertices(whole), num_vertices(holed));
  EXPECT_THROW(SMI::shape_change(whole, holed), std::invalid_argument);
}
