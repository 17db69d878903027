// Trapezium Drawing with its candidate projected onto a surface fitted to the
// input (named parameter `projection`): tangent plane, jet and the input itself.
#include "test_support.h"

#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/internal/surface_distance.h>
#include <CGAL/Surface_mesh_improvement/measures.h>
#include <CGAL/Surface_mesh_improvement/projection.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace SMI = CGAL::Surface_mesh_improvement;
namespace params = CGAL::parameters;
using namespace smi_test;

namespace {

struct Error
{
  double mean = 0, max = 0;
};

// |distance to the axis (cylinder) or to the centre (sphere) - 1| over the vertices.
template <class Distance>
Error radius_error(const Mesh& m, const Distance& distance)
{
  Error e;
  for(auto v : vertices(m))
  {
    const double d = std::abs(distance(m.point(v)) - 1.0);
    e.mean += d;
    e.max = std::max(e.max, d);
  }
  e.mean /= double(num_vertices(m));
  return e;
}

double sphere_distance(const Point& p) { return std::sqrt((p - CGAL::ORIGIN).squared_length()); }
double axis_distance(const Point& p) { return std::sqrt(p.x() * p.x() + p.y() * p.y()); }

double mean_edge_length(const Mesh& m)
{
  double sum = 0;
  for(auto e : edges(m)) sum += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  return sum / double(num_edges(m));
}

// An open tube of radius 1 around the z axis: `around` columns, `rows` rows of
// cells of about square shape, every vertex of the interior rows moved by a
// uniform random offset of up to `jitter` cell in angle and in height (so
// exactly on the cylinder); the two border rows are not jittered (and are
// fixed by the smoother). Cells are split along alternating diagonals; faces
// are oriented outwards.
void make_jittered_cylinder(std::size_t around, std::size_t rows, double jitter, std::uint64_t seed, Mesh& m)
{
  SMI::Portable_random random(seed);
  const double dtheta = 2 * M_PI / double(around), dz = dtheta; // square cells
  std::vector<vertex_descriptor> grid;
  for(std::size_t j = 0; j <= rows; ++j)
    for(std::size_t i = 0; i < around; ++i)
    {
      double theta = dtheta * double(i), z = dz * double(j);
      if(j > 0 && j < rows)
      {
        theta += jitter * dtheta * random.uniform(-1, 1);
        z += jitter * dz * random.uniform(-1, 1);
      }
      grid.push_back(m.add_vertex(Point(std::cos(theta), std::sin(theta), z)));
    }
  for(std::size_t j = 0; j < rows; ++j)
    for(std::size_t i = 0; i < around; ++i)
    {
      const std::size_t i1 = (i + 1) % around;
      // Counter-clockwise seen from outside: theta grows to the right, z upwards.
      const vertex_descriptor a = grid[j * around + i], b = grid[j * around + i1], c = grid[(j + 1) * around + i1],
                              d = grid[(j + 1) * around + i];
      if((i + j) % 2 == 0)
      {
        ASSERT_NE(m.add_face(a, b, c), Mesh::null_face());
        ASSERT_NE(m.add_face(a, c, d), Mesh::null_face());
      }
      else
      {
        ASSERT_NE(m.add_face(a, b, d), Mesh::null_face());
        ASSERT_NE(m.add_face(b, c, d), Mesh::null_face());
      }
    }
}

struct Smoothed
{
  Mesh mesh;
  SMI::Improvement_report report;
};

Smoothed smooth(const Mesh& input, SMI::Projection projection, unsigned int passes = 5)
{
  Smoothed r{input, {}};
  r.report = SMI::trapezium_drawing(
    r.mesh, SMI::parameters::projection(projection, params::number_of_iterations(passes)));
  return r;
}

const char* name(SMI::Projection p)
{
  switch(p)
  {
    case SMI::Projection::NONE: return "TD";
    case SMI::Projection::TANGENT_PLANE: return "TD+tangent";
    case SMI::Projection::JET: return "TD+jet";
    case SMI::Projection::INPUT_SURFACE: return "TD+input";
  }
  return "?";
}

// meshimprove's TD: relaxed acceptance, centroid fallback and line search,
// the moves that go beyond TD's own candidate.
SMI::Improvement_report smooth_with_line_search(Mesh& m, SMI::Projection projection, unsigned int passes = 5)
{
  return SMI::trapezium_drawing(
    m, SMI::parameters::projection(
         projection, SMI::parameters::acceptance_rule(
                       SMI::Acceptance::RELAXED,
                       SMI::parameters::centroid_fallback(
                         true, SMI::parameters::step_halvings(
                                 3u, SMI::parameters::step_extensions(3u, params::number_of_iterations(passes)))))));
}

// Largest distance of the vertices of `m` to the faces of `input`.
double largest_distance_to(const Mesh& m, const Mesh& input)
{
  const SMI::internal::Surface_distance surface(input, get(CGAL::vertex_point, input));
  double d = 0;
  for(auto v : vertices(m))
    d = std::max(d, surface.distance(SMI::internal::to_vec3(m.point(v))));
  return d;
}

} // namespace

TEST(Projection, DefaultIsNoneAndReportsNoFallback)
{
  Mesh m;
  SMI::make_jittered_sphere(2, 1.0, 0.5, 3, m);
  Mesh plain = m;
  const SMI::Improvement_report with_none =
    SMI::trapezium_drawing(m, SMI::parameters::projection(SMI::Projection::NONE).number_of_iterations(2));
  SMI::trapezium_drawing(plain, params::number_of_iterations(2));
  EXPECT_EQ(with_none.number_of_projection_fallbacks, 0u);
  EXPECT_EQ(positions(m), positions(plain));
}

// The input normal of `v`: the normalized sum of the vector areas of the faces
// around it, as TANGENT_PLANE takes it.
Vector input_vertex_normal(const Mesh& m, Mesh::Vertex_index v)
{
  Vector sum(0, 0, 0);
  for(auto f : CGAL::faces_around_target(m.halfedge(v), m))
  {
    if(f == Mesh::null_face()) continue;
    for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m))
      sum = sum + 0.5 * CGAL::cross_product(m.point(m.source(h)) - CGAL::ORIGIN, m.point(m.target(h)) - CGAL::ORIGIN);
  }
  return sum / std::sqrt(sum.squared_length());
}

// Every position tried is put into the tangent plane, the centroids of
// untangling and of the fallback included (they are built in the plane of the
// star's reference normals, another plane): the plane's normal is frozen, so
// after any number of passes each vertex has moved within its input plane.
TEST(Projection, TangentPlaneMovesStayInTheTangentPlane)
{
  Mesh input;
  SMI::make_height_field_grid(24, SMI::cubic_surface_height, 0.45, 3, input); // some faces folded
  ASSERT_GT(SMI::quality_statistics(input).inverted_faces, 0u);
  for(bool fallback : {false, true})
  {
    Mesh m = input;
    SMI::trapezium_drawing(
      m, SMI::parameters::projection(SMI::Projection::TANGENT_PLANE,
                                     SMI::parameters::centroid_fallback(fallback, params::number_of_iterations(3))));
    double worst = 0, largest_move = 0;
    for(auto v : vertices(m))
    {
      const Vector move = m.point(v) - input.point(v);
      if(move == CGAL::NULL_VECTOR) continue;
      const double length = std::sqrt(move.squared_length());
      largest_move = std::max(largest_move, length);
      worst = std::max(worst, std::abs(move * input_vertex_normal(input, v)) / length);
    }
    EXPECT_GT(largest_move, 0.01) << "fallback " << fallback;
    EXPECT_LE(worst, 1e-9) << "fallback " << fallback; // |move . n| / |move|
  }
}

// On the sphere, TD's chords tilt off the tangent plane and a vertex sinks a
// little at every move; the jet keeps it on the smooth surface.
TEST(Projection, JetKeepsTheSphere)
{
  Mesh input;
  SMI::make_jittered_sphere(3, 1.0, 0.4, 5, input); // smallest quality 0.058
  // No folded face, so that every move measured is a projected TD candidate
  // (the untangling step, for a star holding an inverted face, is projected
  // too, but it moves towards a centroid, not along TD's chords).
  ASSERT_EQ(SMI::quality_statistics(input).inverted_faces, 0u);
  const double edge = mean_edge_length(input);
  const double before = SMI::quality_statistics(input).mean_quality;
  Error e[3];
  double gain[3];
  for(SMI::Projection p : {SMI::Projection::NONE, SMI::Projection::TANGENT_PLANE, SMI::Projection::JET})
  {
    const Smoothed r = smooth(input, p);
    e[int(p)] = radius_error(r.mesh, sphere_distance);
    gain[int(p)] = SMI::quality_statistics(r.mesh).mean_quality - before;
    std::cout << "sphere (642 vertices, edge " << edge << "), 5 passes, radius error mean/max: " << name(p) << " "
              << e[int(p)].mean << " / " << e[int(p)].max << ", quality gain " << gain[int(p)] << ", fallbacks "
              << r.report.number_of_projection_fallbacks << std::endl;
    if(p == SMI::Projection::JET) EXPECT_EQ(r.report.number_of_projection_fallbacks, 0u); // 2-rings of 16 to 19 points
  }
  const Error td = e[0], jet = e[2];
  // TD sinks a vertex by a share of the sagitta of the chords it moves along,
  // of order edge^2 / 8 (3e-3 here) per move: its error is of that order.
  // The jet's error: a cubic jet fitted to a 2-ring of radius R on a surface of
  // curvature k (here 1) misses the quartic term k^3 r^4 / 8; the least-squares
  // fit takes it up in its lower terms, as k^3 (R^2 r^2 / 8 - R^4 / 48) for an
  // evenly covered disc, plus a tilt of order k^3 R^3 / 8 for an uneven one.
  // Moved to pass through the vertex, the jet is then off the surface by at
  // most k^3 (R^3 D + R^2 D^2) / 8 at the distance D from the input vertex.
  // With R ~ 2 edges and D below an edge: 1.5 edge^4 (9e-4 here), and in fact
  // far less, the tilt being a small share of its bound; so we assert that
  // bound, and a tenth of TD's error in mean and max.
  EXPECT_LT(jet.max, 1.5 * std::pow(edge, 4));
  EXPECT_LT(jet.max * 10, td.max);
  EXPECT_LT(jet.mean * 10, td.mean);
  EXPECT_GT(gain[2], 0.9 * gain[0]);
}

TEST(Projection, JetKeepsAnIrregularCylinder)
{
  Mesh input;
  make_jittered_cylinder(48, 24, 0.3, 7, input);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(input));
  ASSERT_LT(radius_error(input, axis_distance).max, 1e-15);
  ASSERT_EQ(SMI::quality_statistics(input).inverted_faces, 0u); // as on the sphere
  const double edge = mean_edge_length(input);
  Error e[3];
  std::size_t fallbacks[3];
  for(SMI::Projection p : {SMI::Projection::NONE, SMI::Projection::TANGENT_PLANE, SMI::Projection::JET})
  {
    const Smoothed r = smooth(input, p);
    e[int(p)] = radius_error(r.mesh, axis_distance);
    fallbacks[int(p)] = r.report.number_of_projection_fallbacks;
    std::cout << "cylinder (48 x 25 vertices, edge " << edge << "), 5 passes, radius error mean/max: " << name(p)
              << " " << e[int(p)].mean << " / " << e[int(p)].max << ", fallbacks " << fallbacks[int(p)] << std::endl;
    // The border rows do not move.
    for(auto v : vertices(input))
      if(CGAL::is_border(v, input)) EXPECT_EQ(r.mesh.point(v), input.point(v));
  }
  EXPECT_EQ(fallbacks[2], 0u);
  // The cylinder curves in one direction only, with curvature 1: the bound of
  // the sphere applies, k^3 (R^3 D + R^2 D^2) / 8 <= 1.5 edge^4 (8e-4 here),
  // and TD's error is of order edge^2 / 8 per move, as on the sphere.
  EXPECT_LT(e[2].max, 1.5 * std::pow(edge, 4));
  EXPECT_LT(e[2].max * 10, e[0].max);
  EXPECT_LT(e[2].mean * 10, e[0].mean);
}

// The jet also takes the steps TD's candidate does not give: those of the
// line search and of the centroid fallback stay on the fitted surface, so the
// sphere's bound holds for meshimprove's TD too.
TEST(Projection, JetKeepsTheSphereThroughTheLineSearch)
{
  Mesh input;
  SMI::make_jittered_sphere(3, 1.0, 0.4, 5, input);
  const double edge = mean_edge_length(input);
  Mesh td = input, jet = input;
  const auto td_report = smooth_with_line_search(td, SMI::Projection::NONE);
  const auto jet_report = smooth_with_line_search(jet, SMI::Projection::JET);
  const Error e_td = radius_error(td, sphere_distance), e_jet = radius_error(jet, sphere_distance);
  std::cout << "sphere, line search, radius error mean/max: TD " << e_td.mean << " / " << e_td.max << ", TD+jet "
            << e_jet.mean << " / " << e_jet.max << std::endl;
  ASSERT_GT(jet_report.number_of_moves(), 0u);
  EXPECT_GT(td_report.number_of_moves(), 0u);
  EXPECT_LT(e_jet.max, 1.5 * std::pow(edge, 4)); // the bound of JetKeepsTheSphere
  EXPECT_LT(e_jet.max * 10, e_td.max);
  EXPECT_EQ(SMI::quality_statistics(jet).inverted_faces, 0u);
}

// INPUT_SURFACE: every vertex ends on the input's faces, to rounding, through
// the line search and the centroid fallback too, and the quality still rises.
TEST(Projection, InputSurfaceKeepsEveryVertexOnTheInput)
{
  Mesh input;
  SMI::make_jittered_sphere(3, 1.0, 0.4, 5, input);
  const double before = SMI::quality_statistics(input).mean_quality;
  Mesh td = input, on_input = input;
  smooth_with_line_search(td, SMI::Projection::NONE);
  const SMI::Improvement_report report = smooth_with_line_search(on_input, SMI::Projection::INPUT_SURFACE);
  const double td_distance = largest_distance_to(td, input), distance = largest_distance_to(on_input, input);
  const double gain = SMI::quality_statistics(on_input).mean_quality - before;
  std::cout << "sphere, line search, largest distance to the input: TD " << td_distance << ", TD+input " << distance
            << "; quality gain " << gain << " (TD " << SMI::quality_statistics(td).mean_quality - before << ")"
            << std::endl;
  EXPECT_GT(report.number_of_moves(), num_vertices(input)); // more than one move a vertex over the 5 passes
  EXPECT_GT(td_distance, 1e-4);  // without it the vertices leave the facets...
  EXPECT_LT(distance, 1e-12);    // ...with it they stay on them (radius 1: rounding is about 1e-16)
  EXPECT_GT(gain, 0.);
  EXPECT_EQ(SMI::quality_statistics(on_input).inverted_faces, 0u);
  EXPECT_EQ(report.number_of_projection_fallbacks, 0u);
}

// The point-triangle routine of the input-surface projection against CGAL's
// distance, on random triangles (thin ones included) and query points all around.
TEST(Projection, ClosestPointOnTriangleIsCGALsDistance)
{
  namespace I = SMI::internal;
  SMI::Portable_random random(17);
  const auto point = [&](double spread) {
    return I::Vec3(random.uniform(-spread, spread), random.uniform(-spread, spread), random.uniform(-spread, spread));
  };
  int parts[7] = {0, 0, 0, 0, 0, 0, 0};
  for(int k = 0; k < 20000; ++k)
  {
    const I::Vec3 a = point(1), b = point(1), c = k % 4 == 0 ? a + (b - a) * 0.3 + point(1e-3) : point(1);
    const I::Vec3 p = point(2);
    I::Triangle_part part;
    const I::Vec3 q = I::closest_point_on_triangle(p, a, b, c, part);
    ++parts[int(part)];
    const double expected = CGAL::squared_distance(Point(p.x, p.y, p.z), Epick::Triangle_3(Point(a.x, a.y, a.z),
                                                                                         Point(b.x, b.y, b.z),
                                                                                         Point(c.x, c.y, c.z)));
    ASSERT_NEAR(I::squared_length(q - p), expected, 1e-9 * (1 + expected)) << k;
    // q is on the triangle: its barycentric coordinates are in [0, 1] (to rounding).
    const I::Vec3 n = I::cross(b - a, c - a);
    const double area = I::squared_length(n);
    if(area < 1e-12) continue;
    const double u = I::dot(I::cross(c - b, q - b), n) / area, v = I::dot(I::cross(a - c, q - c), n) / area;
    ASSERT_GE(u, -1e-9) << k;
    ASSERT_GE(v, -1e-9) << k;
    ASSERT_LE(u + v, 1 + 1e-9) << k;
    if(part == I::Triangle_part::INSIDE) ASSERT_NEAR(I::length(I::cross(q - p, n)), 0., 1e-9 * std::sqrt(area)) << k;
  }
  for(int count : parts) EXPECT_GT(count, 0); // every corner, every side and the inside were hit
}

// Near a vertex, closest_point_near() gives the closest point of its input
// star while that lies inside the star, else the closest point of the whole
// input: checked against CGAL's distances to the star's triangles and against
// the AABB tree, for points all around the vertices of a jittered sphere.
TEST(Projection, ClosestPointNearAVertexIsThatOfItsStarOrOfTheInput)
{
  namespace I = SMI::internal;
  Mesh input;
  SMI::make_jittered_sphere(3, 1.0, 0.4, 5, input);
  const auto vpm = get(CGAL::vertex_point, input);
  const I::Surface_distance surface(input, vpm, get(CGAL::face_index, input));
  const double edge = mean_edge_length(input);
  SMI::Portable_random random(3);
  std::size_t from_star = 0, from_input = 0;
  for(auto v : vertices(input))
  {
    std::vector<std::size_t> star;
    double star_distance = HUGE_VAL;
    const I::Vec3 centre = I::to_vec3(input.point(v));
    for(int k = 0; k < 8; ++k)
    {
      const I::Vec3 offset(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
      const I::Vec3 p = centre + offset * (0.4 * edge);
      const Point pp(p.x, p.y, p.z);
      star.clear();
      star_distance = HUGE_VAL;
      for(auto f : CGAL::faces_around_target(halfedge(v, input), input))
      {
        star.push_back(std::size_t(f));
        std::vector<Point> c;
        for(auto w : CGAL::vertices_around_face(halfedge(f, input), input)) c.push_back(input.point(w));
        star_distance = std::min(star_distance, std::sqrt(CGAL::squared_distance(pp, Epick::Triangle_3(c[0], c[1], c[2]))));
      }
      const I::Vec3 local = surface.closest_point_near(p, centre, star), global = surface.closest_point(p);
      const double d = I::length(local - p);
      ASSERT_LT(surface.distance(local), 1e-15) << std::size_t(v) << " " << k; // on the input
      ASSERT_GE(d, I::length(global - p) - 1e-15);                              // never closer than the closest
      const bool star_point = std::abs(d - star_distance) <= 1e-12;
      ASSERT_TRUE(star_point || std::abs(d - I::length(global - p)) <= 1e-12) << std::size_t(v) << " " << k;
      from_star += star_point;
      from_input += !star_point;
    }
  }
  std::cout << "closest points near a vertex: " << from_star << " from its star, " << from_input
            << " from the whole input" << std::endl;
  EXPECT_GT(from_star, 8 * num_vertices(input) / 2); // most queries stay in their star
}

// A plane is its own tangent plane, jet and input surface: the options leave TD's result bit for bit.
TEST(Projection, PlaneMeshesAreUnaffected)
{
  const std::function<double(double, double)> planes[] = {[](double, double) { return 0.0; },
                                                          [](double x, double y) { return 0.3 * x - 0.7 * y + 0.2; }};
  for(const auto& plane : planes)
  {
    Mesh input;
    SMI::make_height_field_grid(20, plane, 0.24, 11, input);
    const Smoothed td = smooth(input, SMI::Projection::NONE);
    ASSERT_GT(td.report.number_of_moves(), 0u);
    for(SMI::Projection p : {SMI::Projection::TANGENT_PLANE, SMI::Projection::JET, SMI::Projection::INPUT_SURFACE})
    {
      const Smoothed r = smooth(input, p);
      EXPECT_EQ(positions(r.mesh), positions(td.mesh)) << name(p);
      EXPECT_EQ(r.report.moved_vertices_per_pass, td.report.moved_vertices_per_pass) << name(p);
      EXPECT_EQ(r.report.number_of_projection_fallbacks, 0u) << name(p);
    }
  }
}

// The paper's cubic surface, z = 4x^3 + 6y^3 on [-1, 1]^2, 64 x 64 cells jittered by 0.35 cell.
TEST(Projection, CubicSurfaceJetIsClosestThenTangentThenPlainTD)
{
  Mesh input;
  SMI::make_height_field_grid(64, SMI::cubic_surface_height, 0.35, 2026, input);
  const SMI::Height_field cubic = SMI::Height_field::cubic();
  const double before = SMI::quality_statistics(input).mean_quality;
  SMI::Height_field_comparison c[3];
  double gain[3];
  for(SMI::Projection p : {SMI::Projection::NONE, SMI::Projection::TANGENT_PLANE, SMI::Projection::JET})
  {
    const Smoothed r = smooth(input, p);
    c[int(p)] = SMI::compare_with_height_field(r.mesh, cubic);
    gain[int(p)] = SMI::quality_statistics(r.mesh).mean_quality - before;
    std::cout << "cubic 64x64 jitter 0.35, 5 passes: " << name(p) << " E mean " << c[int(p)].deviation.mean
              << " max " << c[int(p)].deviation.max << ", mean quality " << before << " -> " << before + gain[int(p)]
              << " (gain " << gain[int(p)] << "), moves " << r.report.number_of_moves() << ", fallbacks "
              << r.report.number_of_projection_fallbacks << std::endl;
  }
  EXPECT_LT(c[2].deviation.mean, c[1].deviation.mean);
  EXPECT_LT(c[1].deviation.mean, c[0].deviation.mean);
  EXPECT_LT(c[2].deviation.max, c[1].deviation.max);
  EXPECT_LT(c[1].deviation.max, c[0].deviation.max);
  EXPECT_GE(gain[2], 0.9 * gain[0]);
}

// Too small a neighbourhood for any jet: every vertex keeps TD's candidate, and says so.
TEST(Projection, JetFallsBackToPlainTDOnTinyNeighbourhoods)
{
  Mesh input;
  add_tetrahedron(input, Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0.2, 0.3, 1));
  ASSERT_TRUE(CGAL::is_closed(input));
  const Smoothed td = smooth(input, SMI::Projection::NONE, 2);
  const Smoothed jet = smooth(input, SMI::Projection::JET, 2);
  EXPECT_EQ(jet.report.number_of_projection_fallbacks, 4u); // 2-rings of 4 points, a quadric needs 6
  EXPECT_EQ(jet.report.number_of_unprojected_vertices, 4u);
  EXPECT_EQ(positions(jet.mesh), positions(td.mesh));
  // With every edge a feature edge no vertex moves on the surface: none is
  // fitted, none counts as fallen back.
  Mesh featured = input;
  auto feature = featured.add_property_map<Mesh::Edge_index, bool>("e:feature", true).first;
  const SMI::Improvement_report r = SMI::trapezium_drawing(
    featured, SMI::parameters::projection(SMI::Projection::JET).number_of_iterations(2).edge_is_constrained_map(feature));
  EXPECT_EQ(r.number_of_free_vertices, 0u);
  EXPECT_EQ(r.number_of_projection_fallbacks, 0u);
  EXPECT_EQ(r.number_of_unprojected_vertices, 0u);
}

namespace {

// A 3 x 3 grid of vertices at (x, y, z(x, y)), x and y in {0, 1, 2}, the
// centre's x moved by 0.2 so that TD moves it; quads, or triangles when
// `triangles`. Only the centre is free.
template <class Height>
Mesh three_by_three(const Height& z, bool triangles)
{
  Mesh m;
  std::vector<vertex_descriptor> v;
  for(int j = 0; j < 3; ++j)
    for(int i = 0; i < 3; ++i)
    {
      const double x = i + (i == 1 && j == 1 ? 0.2 : 0.0), y = j;
      v.push_back(m.add_vertex(z(x, y)));
    }
  for(int j = 0; j < 2; ++j)
    for(int i = 0; i < 2; ++i)
    {
      const vertex_descriptor a = v[j * 3 + i], b = v[j * 3 + i + 1], c = v[(j + 1) * 3 + i + 1], d = v[(j + 1) * 3 + i];
      if(triangles)
      {
        m.add_face(a, b, c);
        m.add_face(a, c, d);
      }
      else
        m.add_face(a, b, c, d);
    }
  return m;
}

} // namespace

// The two counts of the report: a jet of degree 2 instead of 3 is a fallback
// but still a projection; no surface at all (no jet, or no tangent plane) is
// both a fallback and an unprojected vertex.
TEST(Projection, FallbacksAndUnprojectedVerticesAreCountedApart)
{
  const auto paraboloid = [](double x, double y) { return Point(x, y, 0.1 * x * x + 0.05 * y * y); };
  // Every face flat in the line y = z = 0: no face has an area.
  const auto line = [](double x, double y) { return Point(x + 0.3 * y, 0, 0); };
  const auto jet = [](Mesh& m) {
    return SMI::trapezium_drawing(m, SMI::parameters::projection(SMI::Projection::JET).number_of_iterations(2));
  };
  for(const bool triangles : {false, true})
  {
    // The centre's 2-ring is the 9 vertices: enough for a quadric, not for a
    // cubic (10). The centre moves onto the quadric fitted to them (in the
    // fit's own frame, so not the paraboloid exactly): 5.5 times closer to
    // the paraboloid than TD's own candidate, when this was written.
    Mesh m = three_by_three(paraboloid, triangles), plain = m;
    const SMI::Improvement_report r = jet(m);
    EXPECT_EQ(r.number_of_projection_fallbacks, 1u) << "triangles " << triangles;
    EXPECT_EQ(r.number_of_unprojected_vertices, 0u) << "triangles " << triangles;
    ASSERT_GT(r.number_of_moves(), 0u);
    SMI::trapezium_drawing(plain, params::number_of_iterations(2));
    const auto off_paraboloid = [&](const Mesh& mesh) {
      const Point c = mesh.point(vertex_descriptor(4));
      return std::abs(c.z() - paraboloid(c.x(), c.y()).z());
    };
    EXPECT_LT(off_paraboloid(m), off_paraboloid(plain) / 3) << "triangles " << triangles;

    Mesh flat_line = three_by_three(line, triangles);
    const SMI::Improvement_report rl = jet(flat_line);
    EXPECT_EQ(rl.number_of_projection_fallbacks, 1u);
    EXPECT_EQ(rl.number_of_unprojected_vertices, 1u);

    Mesh tangent_line = three_by_three(line, triangles);
    const SMI::Improvement_report rt = SMI::trapezium_drawing(
      tangent_line, SMI::parameters::projection(SMI::Projection::TANGENT_PLANE).number_of_iterations(2));
    EXPECT_EQ(rt.number_of_projection_fallbacks, 1u);
    EXPECT_EQ(rt.number_of_unprojected_vertices, 1u);

    // A plane: no fit is needed, nothing falls back.
    Mesh plane = three_by_three([](double x, double y) { return Point(x, y, 0); }, triangles);
    const SMI::Improvement_report rp = jet(plane);
    EXPECT_EQ(rp.number_of_projection_fallbacks, 0u);
    EXPECT_EQ(rp.number_of_unprojected_vertices, 0u);
    EXPECT_GT(rp.number_of_moves(), 0u);
  }
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(Projection, ParallelFitsGiveTheSameResult)
{
  Mesh input;
  SMI::make_height_field_grid(40, SMI::cubic_surface_height, 0.35, 9, input);
  Mesh sequential = input, parallel = input;
  const auto np = SMI::parameters::projection(SMI::Projection::JET).number_of_iterations(3);
  const SMI::Improvement_report rs = SMI::trapezium_drawing(sequential, np);
  const SMI::Improvement_report rp = SMI::trapezium_drawing<CGAL::Parallel_tag>(parallel, np);
  EXPECT_EQ(positions(sequential), positions(parallel));
  EXPECT_EQ(rs.number_of_projection_fallbacks, rp.number_of_projection_fallbacks);
}
#endif
