// The comparison baselines of the paper: Laplacian, smart Laplacian, angle-based,
// weighted angle-based and Back to the Discrete Surface. Each rule's defining
// property on a hand-made star, then the paper's qualitative findings measured
// on generated meshes (the numbers are printed so that they can be quoted).
#include "test_support.h"

#include <CGAL/Surface_mesh_improvement/angle_based_smoothing.h>
#include <CGAL/Surface_mesh_improvement/back_to_discrete_surface_smoothing.h>
#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/internal/laplacian_rule.h>
#include <CGAL/Surface_mesh_improvement/internal/node_movement_engine.h>
#include <CGAL/Surface_mesh_improvement/laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/smart_laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>
#include <CGAL/Surface_mesh_improvement/weighted_angle_based_smoothing.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polyhedron_3.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <utility>

namespace SMI = CGAL::Surface_mesh_improvement;
namespace params = CGAL::parameters;
using namespace smi_test;

namespace {

using P2 = std::array<double, 2>;

// A fan of triangles (centre, ring[i], ring[i+1]) in the plane z = 0, the ring
// counter-clockwise: the centre is the only vertex that can move.
vertex_descriptor make_star(const P2& centre, const std::vector<P2>& ring, Mesh& m)
{
  const vertex_descriptor c = m.add_vertex(Point(centre[0], centre[1], 0));
  std::vector<vertex_descriptor> r;
  for(const P2& p : ring) r.push_back(m.add_vertex(Point(p[0], p[1], 0)));
  for(std::size_t i = 0; i < r.size(); ++i) m.add_face(c, r[i], r[(i + 1) % r.size()]);
  return c;
}

std::vector<P2> regular_polygon(std::size_t k, double radius, const P2& centre, double phase)
{
  std::vector<P2> ring;
  for(std::size_t i = 0; i < k; ++i)
  {
    const double t = phase + 2 * M_PI * double(i) / double(k);
    ring.push_back({centre[0] + radius * std::cos(t), centre[1] + radius * std::sin(t)});
  }
  return ring;
}

// A star whose kernel holds its centre (0, 0) but not the centroid (0.46, 0) of
// its ring: the corner (0.3, 0) is reflex, and the centroid lies beyond it, so
// moving the centre there turns the two faces at that corner over.
const std::vector<P2> notched_ring = {{2, -2}, {0.3, 0}, {2, 2}, {-1, 1}, {-1, -1}};

// An irregular, convex star, for the comparisons with hand-written formulas.
const std::vector<P2> irregular_ring = {{1.3, -0.2}, {0.9, 1.1}, {-0.4, 0.8}, {-1.2, 0.1}, {-0.7, -0.9},
                                        {0.4, -1.4}};

// The angle-based position written out in two dimensions, with polar angles,
// independently of the library's vector formulation: at p_i, the angle from
// p_{i+1} to p_{i-1} counter-clockwise (reflex corners included), its
// bisector, the point of it at |p0 p_i|; mean weighted by `weight(alpha_i)`.
P2 reference_angle_based(const P2& p0, const std::vector<P2>& ring, const std::function<double(double)>& weight)
{
  const std::size_t k = ring.size();
  double sx = 0, sy = 0, sw = 0;
  for(std::size_t i = 0; i < k; ++i)
  {
    const P2 &p = ring[i], &next = ring[(i + 1) % k], &previous = ring[(i + k - 1) % k];
    const double to_next = std::atan2(next[1] - p[1], next[0] - p[0]);
    const double to_previous = std::atan2(previous[1] - p[1], previous[0] - p[0]);
    double alpha = to_previous - to_next;
    while(alpha < 0) alpha += 2 * M_PI;
    while(alpha >= 2 * M_PI) alpha -= 2 * M_PI;
    const double direction = to_next + alpha / 2;
    const double r = std::hypot(p0[0] - p[0], p0[1] - p[1]);
    const double w = weight(alpha);
    sx += w * (p[0] + r * std::cos(direction));
    sy += w * (p[1] + r * std::sin(direction));
    sw += w;
  }
  return {sx / sw, sy / sw};
}

double signed_area_2d(const Point& a, const Point& b, const Point& c)
{
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

std::size_t inverted_in_plane(const Mesh& m)
{
  std::size_t n = 0;
  for(auto f : faces(m))
  {
    std::vector<Point> c;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) c.push_back(m.point(v));
    n += signed_area_2d(c[0], c[1], c[2]) < 0;
  }
  return n;
}

using Smoother = std::function<SMI::Improvement_report(Mesh&, unsigned int)>;

struct Named_smoother
{
  const char* name;
  Smoother run;
};

// Every smoother of the package with its default settings.
const std::vector<Named_smoother>& all_smoothers()
{
  static const std::vector<Named_smoother> list = {
    {"Laplacian", [](Mesh& m, unsigned n) { return SMI::laplacian_smoothing(m, params::number_of_iterations(n)); }},
    {"smart Laplacian",
     [](Mesh& m, unsigned n) { return SMI::smart_laplacian_smoothing(m, params::number_of_iterations(n)); }},
    {"angle-based", [](Mesh& m, unsigned n) { return SMI::angle_based_smoothing(m, params::number_of_iterations(n)); }},
    {"weighted angle-based",
     [](Mesh& m, unsigned n) { return SMI::weighted_angle_based_smoothing(m, params::number_of_iterations(n)); }},
    {"BDS",
     [](Mesh& m, unsigned n) { return SMI::back_to_discrete_surface_smoothing(m, params::number_of_iterations(n)); }},
    {"TD", [](Mesh& m, unsigned n) { return SMI::trapezium_drawing(m, params::number_of_iterations(n)); }}};
  return list;
}

// Closest points on a frozen, triangulated copy of a mesh, built here the
// way the test wants it, to check BDS from outside.
class Input_surface
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Epick, Primitive>>;

public:
  explicit Input_surface(const Mesh& m) : copy_(m)
  {
    CGAL::Polygon_mesh_processing::triangulate_faces(copy_);
    tree_.insert(faces(copy_).first, faces(copy_).second, copy_);
    tree_.accelerate_distance_queries();
    const auto box = CGAL::bbox_3(copy_.points().begin(), copy_.points().end());
    diagonal_ = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                          CGAL::square(box.zmax() - box.zmin()));
  }
  double distance(const Point& p) const { return std::sqrt(tree_.squared_distance(p)); }
  double diagonal() const { return diagonal_; }

private:
  Mesh copy_;
  Tree tree_;
  double diagonal_ = 0;
};

double radius(const Point& p) { return std::sqrt((p - CGAL::ORIGIN).squared_length()); }

// Distance of `p` to the cubic surface z = 4x^3 + 6y^3: the closest point by a
// damped Newton method on the squared distance g(x, y) = |(x, y, f(x, y)) - p|^2,
// started below p (a gradient step where the Hessian is not positive, and
// steps halved until g decreases, so that a point far off the surface cannot
// send it astray).
double distance_to_cubic(const Point& p)
{
  const auto g = [&](double x, double y) {
    return CGAL::square(x - p.x()) + CGAL::square(y - p.y()) + CGAL::square(SMI::cubic_surface_height(x, y) - p.z());
  };
  double x = p.x(), y = p.y();
  for(int it = 0; it < 200; ++it)
  {
    const double r = SMI::cubic_surface_height(x, y) - p.z();
    const double fx = 12 * x * x, fy = 18 * y * y, fxx = 24 * x, fyy = 36 * y;
    const double gx = (x - p.x()) + r * fx, gy = (y - p.y()) + r * fy; // half the gradient of g
    const double hxx = 1 + fx * fx + r * fxx, hyy = 1 + fy * fy + r * fyy, hxy = fx * fy;
    const double det = hxx * hyy - hxy * hxy;
    double dx = gx, dy = gy;
    if(hxx > 0 && det > 0)
    {
      dx = (hyy * gx - hxy * gy) / det;
      dy = (hxx * gy - hxy * gx) / det;
    }
    const double current = g(x, y);
    double t = 1;
    while(t > 1e-20 && !(g(x - t * dx, y - t * dy) < current)) t /= 2;
    if(!(t > 1e-20)) break; // no descent left: a minimum to rounding
    x -= t * dx;
    y -= t * dy;
    if(t * (std::abs(dx) + std::abs(dy)) < 1e-17) break;
  }
  return std::sqrt(g(x, y));
}

// The first-order distance |z - f(x, y)| / sqrt(1 + |grad f|^2).
double first_order_distance_to_cubic(const Point& p)
{
  const double fx = 12 * p.x() * p.x(), fy = 18 * p.y() * p.y();
  return std::abs(p.z() - SMI::cubic_surface_height(p.x(), p.y())) / std::sqrt(1 + fx * fx + fy * fy);
}

Point as_point(const SMI::internal::Vec3& p) { return Point(p.x, p.y, p.z); }

} // namespace

// ---------------------------------------------------------------- Laplacian

TEST(Baselines, LaplacianLandsOnTheCentroidOfTheOneRing)
{
  Mesh m;
  const vertex_descriptor c = make_star({0.1, -0.2}, irregular_ring, m);
  double x = 0, y = 0;
  for(const P2& p : irregular_ring)
  {
    x += p[0];
    y += p[1];
  }
  x /= double(irregular_ring.size());
  y /= double(irregular_ring.size());
  const auto report = SMI::laplacian_smoothing(m);
  EXPECT_EQ(report.number_of_moves(), 1u);
  EXPECT_NEAR(m.point(c).x(), x, 1e-15);
  EXPECT_NEAR(m.point(c).y(), y, 1e-15);
  EXPECT_EQ(m.point(c).z(), 0.0);
}

TEST(Baselines, LaplacianInvertsTheNotchedStarAndSmartLaplacianRefuses)
{
  Mesh plain, smart;
  const vertex_descriptor c = make_star({0, 0}, notched_ring, plain);
  make_star({0, 0}, notched_ring, smart);
  ASSERT_EQ(inverted_in_plane(plain), 0u);

  SMI::laplacian_smoothing(plain);
  EXPECT_NEAR(plain.point(c).x(), 0.46, 1e-15);
  EXPECT_EQ(inverted_in_plane(plain), 2u); // the two faces at the reflex corner

  const auto report = SMI::smart_laplacian_smoothing(smart);
  EXPECT_EQ(report.number_of_moves(), 0u);
  EXPECT_EQ(report.rejected_moves_per_pass.front(), 1u);
  EXPECT_EQ(smart.point(c), Point(0, 0, 0));
  EXPECT_EQ(inverted_in_plane(smart), 0u);
}

// ---------------------------------------------------------- smart Laplacian

TEST(Baselines, SmartLaplacianNeverLowersTheLocalMinimumQuality)
{
  for(int surface = 0; surface < 2; ++surface)
  {
    Mesh m;
    if(surface == 0)
      SMI::make_height_field_grid(20, [](double, double) { return 0.0; }, 0.45, 13, m); // folds a few faces
    else
      SMI::make_height_field_grid(24, SMI::cubic_surface_height, 0.4, 14, m);
    const auto normals = reference_normals(m);
    const Quality_summary before = quality_along(m, normals);
    const auto start = positions(m);
    SMI::internal::Laplacian_rule rule;
    const auto log = run_checked(m, rule, 5);
    std::size_t accepted = 0, refused = 0;
    std::map<vertex_descriptor, Point> last_accepted;
    for(const auto& r : log)
    {
      if(r.decision.accepted)
      {
        ++accepted;
        ASSERT_GT(r.decision.new_min_quality, r.decision.old_min_quality);
        last_accepted[r.v] = as_point(r.decision.candidate);
      }
      else
        ++refused;
    }
    // Each vertex ends where its last accepted move took it; refused moves left no trace.
    for(auto v : vertices(m))
    {
      const auto it = last_accepted.find(v);
      EXPECT_EQ(m.point(v), it == last_accepted.end() ? start[std::size_t(v)] : it->second);
    }
    EXPECT_GT(accepted, 0u);
    EXPECT_GT(refused, 0u);
    const Quality_summary after = quality_along(m, normals);
    EXPECT_GE(after.min, before.min);
    EXPECT_LE(after.inverted, before.inverted);

    // The public function is that engine run.
    Mesh again;
    if(surface == 0)
      SMI::make_height_field_grid(20, [](double, double) { return 0.0; }, 0.45, 13, again);
    else
      SMI::make_height_field_grid(24, SMI::cubic_surface_height, 0.4, 14, again);
    const auto report = SMI::smart_laplacian_smoothing(again, params::number_of_iterations(5));
    EXPECT_EQ(report.number_of_moves(), accepted);
    EXPECT_EQ(positions(again), positions(m));
  }
}

// -------------------------------------------------------------- angle-based

TEST(Baselines, AngleBasedLeavesTheCentreOfRegularStarsWhereItIs)
{
  for(const bool weighted : {false, true})
    for(const std::size_t k : {std::size_t(6), std::size_t(5)})
    {
      const P2 centre = {0.3, -1.7};
      Mesh m;
      const vertex_descriptor c = make_star(centre, regular_polygon(k, 1.3, centre, 0.2), m);
      weighted ? SMI::weighted_angle_based_smoothing(m, params::number_of_iterations(3))
               : SMI::angle_based_smoothing(m, params::number_of_iterations(3));
      EXPECT_NEAR(m.point(c).x(), centre[0], 1e-12) << k << (weighted ? " weighted" : "");
      EXPECT_NEAR(m.point(c).y(), centre[1], 1e-12) << k << (weighted ? " weighted" : "");
      EXPECT_EQ(m.point(c).z(), 0.0);
    }
}

TEST(Baselines, AngleBasedBringsADisplacedCentreBack)
{
  for(const bool weighted : {false, true})
    for(const std::size_t k : {std::size_t(6), std::size_t(5)})
    {
      const P2 centre = {0.3, -1.7};
      Mesh m;
      const vertex_descriptor c = make_star(centre, regular_polygon(k, 1.3, centre, 0.2), m);
      m.point(c) = Point(centre[0] + 0.35, centre[1] - 0.25, 0);
      // First order: each pass halves the offset from the centre.
      weighted ? SMI::weighted_angle_based_smoothing(m) : SMI::angle_based_smoothing(m);
      const double after_one = std::hypot(m.point(c).x() - centre[0], m.point(c).y() - centre[1]);
      EXPECT_LT(after_one, 0.7 * std::hypot(0.35, 0.25));
      weighted ? SMI::weighted_angle_based_smoothing(m, params::number_of_iterations(80))
               : SMI::angle_based_smoothing(m, params::number_of_iterations(80));
      EXPECT_NEAR(m.point(c).x(), centre[0], 1e-12) << k;
      EXPECT_NEAR(m.point(c).y(), centre[1], 1e-12) << k;
    }
}

TEST(Baselines, AngleBasedMatchesTheTwoDimensionalFormulaIncludingReflexCorners)
{
  const auto uniform = [](double) { return 1.0; };
  const auto inverse_square = [](double alpha) { return 1.0 / (alpha * alpha); };
  for(const auto* ring : {&irregular_ring, &notched_ring})
  {
    const P2 p0 = ring == &irregular_ring ? P2{0.15, -0.1} : P2{0.0, 0.0};
    Mesh plain, weighted;
    const vertex_descriptor c = make_star(p0, *ring, plain);
    make_star(p0, *ring, weighted);
    SMI::angle_based_smoothing(plain);
    SMI::weighted_angle_based_smoothing(weighted);
    const P2 expected_plain = reference_angle_based(p0, *ring, uniform);
    const P2 expected_weighted = reference_angle_based(p0, *ring, inverse_square);
    EXPECT_NEAR(plain.point(c).x(), expected_plain[0], 1e-13);
    EXPECT_NEAR(plain.point(c).y(), expected_plain[1], 1e-13);
    EXPECT_NEAR(weighted.point(c).x(), expected_weighted[0], 1e-13);
    EXPECT_NEAR(weighted.point(c).y(), expected_weighted[1], 1e-13);
    // The weights matter on an irregular star.
    EXPECT_GT(std::hypot(expected_plain[0] - expected_weighted[0], expected_plain[1] - expected_weighted[1]), 1e-3);
  }
  // At the reflex corner (0.3, 0) of the notched star the bisector points back
  // into the star, to the centre: were the unsigned angle used, that candidate
  // would be (0.6, 0), outside. The signed angle gives a position inside the
  // kernel, left of the corner.
  const P2 notched = reference_angle_based({0, 0}, notched_ring, uniform);
  EXPECT_LT(notched[0], 0.3);
}

TEST(Baselines, AngleBasedWorksInTheTangentPlaneOnASurface)
{
  // A non-planar star: the centre moves within the plane through it whose
  // normal is the sum of the vector areas of its faces.
  Mesh m;
  const vertex_descriptor c = m.add_vertex(Point(0.05, 0.02, 0.3));
  std::vector<vertex_descriptor> ring;
  const std::vector<std::array<double, 3>> ring_points = {
    {1, 0, 0.1}, {0.6, 0.9, -0.2}, {-0.5, 0.8, 0.05}, {-1.1, -0.1, 0.2}, {-0.3, -0.9, -0.1}, {0.7, -0.8, 0.0}};
  for(const auto& p : ring_points) ring.push_back(m.add_vertex(Point(p[0], p[1], p[2])));
  for(std::size_t i = 0; i < ring.size(); ++i) m.add_face(c, ring[i], ring[(i + 1) % ring.size()]);
  Vector normal = CGAL::NULL_VECTOR;
  for(std::size_t i = 0; i < ring.size(); ++i)
    normal = normal + CGAL::cross_product(m.point(ring[i]) - m.point(c), m.point(ring[(i + 1) % ring.size()]) - m.point(c));
  normal = normal / std::sqrt(normal.squared_length());
  for(const bool weighted : {false, true})
  {
    Mesh copy = m;
    const Point before = copy.point(c);
    weighted ? SMI::weighted_angle_based_smoothing(copy) : SMI::angle_based_smoothing(copy);
    EXPECT_GT(std::sqrt(CGAL::squared_distance(before, copy.point(c))), 1e-3);
    EXPECT_NEAR((copy.point(c) - before) * normal, 0.0, 1e-14);
  }
}

TEST(Baselines, AngleBasedTakesEveryCandidateByDefault)
{
  Mesh m;
  SMI::make_height_field_grid(12, SMI::cubic_surface_height, 0.45, 4, m);
  Mesh w = m, checked = m;
  const auto a = SMI::angle_based_smoothing(m);
  const auto b = SMI::weighted_angle_based_smoothing(w);
  EXPECT_EQ(a.rejected_moves_per_pass.front(), 0u);
  EXPECT_EQ(a.moved_vertices_per_pass.front(), a.number_of_free_vertices);
  EXPECT_EQ(b.rejected_moves_per_pass.front(), 0u);
  EXPECT_EQ(b.moved_vertices_per_pass.front(), b.number_of_free_vertices);
  const auto normals = reference_normals(checked);
  const Quality_summary before = quality_along(checked, normals);
  const auto c = SMI::angle_based_smoothing(checked, params::number_of_iterations(3).use_safety_constraints(true));
  EXPECT_GT(c.rejected_moves_per_pass.front(), 0u);
  EXPECT_GE(quality_along(checked, normals).min, before.min);
}

TEST(Baselines, AngleBasedRefusesQuadsBeforeMovingAnything)
{
  Mesh m;
  SMI::make_height_field_grid(4, [](double, double) { return 0.0; }, 0.2, 1, m, SMI::Grid_cells::QUADS);
  const auto before = positions(m);
  for(const bool weighted : {false, true})
  {
    try
    {
      weighted ? SMI::weighted_angle_based_smoothing(m) : SMI::angle_based_smoothing(m);
      FAIL() << "quads are not supported";
    }
    catch(const std::invalid_argument& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("face "), std::string::npos) << what;
      EXPECT_NE(what.find("has 4 sides"), std::string::npos) << what;
      EXPECT_NE(what.find("triangle meshes only"), std::string::npos) << what;
    }
    EXPECT_EQ(positions(m), before);
  }
  // Only the stars of free vertices are checked: with every vertex constrained, nothing is refused.
  auto all_fixed = m.add_property_map<vertex_descriptor, bool>("v:fixed", true).first;
  EXPECT_NO_THROW(SMI::angle_based_smoothing(m, params::vertex_is_constrained_map(all_fixed)));
  EXPECT_EQ(positions(m), before);
  Mesh t;
  SMI::make_height_field_grid(4, [](double, double) { return 0.0; }, 0.2, 1, t);
  EXPECT_NO_THROW(SMI::angle_based_smoothing(t));
}

// A quad whose corners all stay (the corners of a feature curve around it)
// is in no star the rule is asked about: it is not refused, and the vertices
// around it move.
TEST(Baselines, AngleBasedAcceptsAQuadAroundNoVertexItMoves)
{
  // 6 x 6 vertices, 5 x 5 cells; the middle cell is a quad, the others two triangles each.
  Mesh m;
  std::vector<vertex_descriptor> v;
  SMI::Portable_random random(3);
  for(int j = 0; j < 6; ++j)
    for(int i = 0; i < 6; ++i)
    {
      const bool interior = i > 0 && i < 5 && j > 0 && j < 5;
      const bool quad_corner = (i == 2 || i == 3) && (j == 2 || j == 3);
      const double dx = interior && !quad_corner ? 0.25 * random.uniform(-1, 1) : 0.0;
      const double dy = interior && !quad_corner ? 0.25 * random.uniform(-1, 1) : 0.0;
      v.push_back(m.add_vertex(Point(i + dx, j + dy, 0)));
    }
  face_descriptor quad;
  for(int j = 0; j < 5; ++j)
    for(int i = 0; i < 5; ++i)
    {
      const vertex_descriptor a = v[j * 6 + i], b = v[j * 6 + i + 1], c = v[(j + 1) * 6 + i + 1], d = v[(j + 1) * 6 + i];
      if(i == 2 && j == 2)
        quad = m.add_face(a, b, c, d);
      else
      {
        ASSERT_NE(m.add_face(a, b, c), Mesh::null_face());
        ASSERT_NE(m.add_face(a, c, d), Mesh::null_face());
      }
    }
  ASSERT_NE(quad, Mesh::null_face());
  auto feature = m.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  for(auto h : CGAL::halfedges_around_face(halfedge(quad, m), m)) feature[edge(h, m)] = true;
  const auto before = positions(m);
  for(const bool weighted : {false, true})
  {
    Mesh copy = m;
    auto copy_feature = copy.property_map<Mesh::Edge_index, bool>("e:feature").first;
    const auto np = params::number_of_iterations(2).edge_is_constrained_map(copy_feature);
    SMI::Improvement_report r;
    ASSERT_NO_THROW(r = weighted ? SMI::weighted_angle_based_smoothing(copy, np) : SMI::angle_based_smoothing(copy, np))
      << "weighted " << weighted;
    EXPECT_GT(r.number_of_moves(), 0u) << "weighted " << weighted;
    for(auto h : CGAL::halfedges_around_face(halfedge(quad, copy), copy))
      EXPECT_EQ(copy.point(target(h, copy)), before[target(h, copy).idx()]) << "weighted " << weighted;
  }
  // Without the feature curve the quad's corners move with the rule: refused.
  Mesh plain = m;
  EXPECT_THROW(SMI::angle_based_smoothing(plain), std::invalid_argument);
  EXPECT_EQ(positions(plain), before);
}

// ---------------------------------------------------------------------- BDS

// Also with the options under which the engine tries positions other than the
// rule's candidate (shorter steps, the centroids of untangling and of the
// fallback): each goes onto the input surface too.
TEST(Baselines, BdsKeepsEveryVertexOnTheInputSurface)
{
  struct Case
  {
    const char* name;
    Mesh mesh;
    bool check = true;
    unsigned int halvings = 0, extensions = 0;
    bool fallback = false;
  };
  std::vector<Case> inputs(4);
  inputs[0].name = "jittered sphere";
  SMI::make_jittered_sphere(3, 1.0, 0.6, 5, inputs[0].mesh);
  inputs[1].name = "cubic surface";
  SMI::make_height_field_grid(24, SMI::cubic_surface_height, 0.4, 3, inputs[1].mesh);
  inputs[2].name = "cubic surface, quads";
  SMI::make_height_field_grid(16, SMI::cubic_surface_height, 0.2, 3, inputs[2].mesh, SMI::Grid_cells::QUADS);
  inputs[3].name = "cubic surface, quads, no check";
  inputs[3].mesh = inputs[2].mesh;
  inputs[3].check = false;
  // The sphere again, with each option that makes the engine try other positions.
  for(unsigned int option = 0; option < 3; ++option)
  {
    Case c;
    c.name = option == 0 ? "jittered sphere, step halvings"
                         : option == 1 ? "jittered sphere, step extensions" : "jittered sphere, centroid fallback";
    c.mesh = inputs[0].mesh;
    c.halvings = option == 0 ? 3 : 0;
    c.extensions = option == 1 ? 3 : 0;
    c.fallback = option == 2;
    inputs.push_back(std::move(c));
  }
  for(Case& c : inputs)
  {
    Mesh& m = c.mesh;
    const Input_surface surface(m);
    const auto before = positions(m);
    const auto report = SMI::back_to_discrete_surface_smoothing(
      m, SMI::parameters::step_halvings(
           c.halvings, SMI::parameters::step_extensions(
                         c.extensions, SMI::parameters::centroid_fallback(
                                         c.fallback, params::number_of_iterations(5).use_safety_constraints(c.check)))));
    EXPECT_GT(report.number_of_moves(), 0u) << c.name;
    if(c.halvings > 0) EXPECT_GT(report.moves_after_step_halving, 0u) << c.name;
    double worst = 0, moved = 0;
    std::size_t j = 0;
    for(auto v : vertices(m))
    {
      worst = std::max(worst, surface.distance(m.point(v)));
      moved = std::max(moved, std::sqrt(CGAL::squared_distance(m.point(v), before[j++])));
    }
    std::cout << "BDS, " << c.name << ": largest distance to the input surface " << worst
              << " (bounding-box diagonal " << surface.diagonal() << "), largest move " << moved << std::endl;
    EXPECT_LE(worst, 1e-9 * surface.diagonal()) << c.name;
    EXPECT_GT(moved, 1e-3 * surface.diagonal()) << c.name;
  }
}

TEST(Baselines, BdsChecksQualityByDefault)
{
  Mesh m;
  SMI::make_height_field_grid(20, [](double, double) { return 0.0; }, 0.45, 13, m);
  const auto normals = reference_normals(m);
  const Quality_summary before = quality_along(m, normals);
  ASSERT_GT(before.inverted, 0u);
  const auto report = SMI::back_to_discrete_surface_smoothing(m, params::number_of_iterations(5));
  EXPECT_GT(report.rejected_moves_per_pass.front(), 0u);
  const Quality_summary after = quality_along(m, normals);
  EXPECT_LE(after.inverted, before.inverted);
  EXPECT_GE(after.min, before.min);
  EXPECT_GT(after.mean, before.mean);
}

TEST(Baselines, BdsOnTheNotchedStarIsTheSmartLaplacianOfThePlane)
{
  // On a plane the tangent plane is the plane and the closest point is the
  // point itself: BDS is smart Laplacian, and refuses the inverting move.
  Mesh m, free_moves;
  const vertex_descriptor c = make_star({0, 0}, notched_ring, m);
  make_star({0, 0}, notched_ring, free_moves);
  EXPECT_EQ(SMI::back_to_discrete_surface_smoothing(m).number_of_moves(), 0u);
  EXPECT_EQ(m.point(c), Point(0, 0, 0));
  // Without the check the centroid (0.46, 0), which lies in the notch, outside
  // the input star, is replaced by its closest point on the input: the foot of
  // its perpendicular on one of the two sides of the notch (they tie).
  SMI::back_to_discrete_surface_smoothing(free_moves, params::use_safety_constraints(false));
  const double t = 0.16 * 1.7 / (1.7 * 1.7 + 2 * 2); // along (1.7, +-2) from the corner (0.3, 0)
  EXPECT_NEAR(free_moves.point(c).x(), 0.3 + 1.7 * t, 1e-12);
  EXPECT_NEAR(std::abs(free_moves.point(c).y()), 2 * t, 1e-12);
  EXPECT_EQ(free_moves.point(c).z(), 0.0);
}

// ------------------------------------------------------- every method at once

TEST(Baselines, PlaneMeshesStayInTheirPlane)
{
  for(const auto& smoother : all_smoothers())
  {
    Mesh m;
    SMI::make_height_field_grid(16, [](double, double) { return 0.0; }, 0.3, 7, m);
    const auto report = smoother.run(m, 3);
    EXPECT_GT(report.number_of_moves(), 0u) << smoother.name;
    for(auto v : vertices(m)) ASSERT_EQ(m.point(v).z(), 0.0) << smoother.name;
  }
  // A tilted plane: to rounding.
  const Vector n = Vector(0.3, -0.5, 0.8) / std::sqrt(0.98);
  for(const auto& smoother : all_smoothers())
  {
    Mesh m;
    SMI::make_height_field_grid(16, [](double x, double y) { return (-0.3 * x + 0.5 * y) / 0.8; }, 0.3, 7, m);
    const Point origin = m.point(*vertices(m).begin());
    smoother.run(m, 3);
    double worst = 0;
    for(auto v : vertices(m)) worst = std::max(worst, std::abs((m.point(v) - origin) * n));
    EXPECT_LT(worst, 1e-13) << smoother.name;
  }
}

TEST(Baselines, OnTheSphereLaplacianShrinksAndTdDoesNot)
{
  Mesh input;
  SMI::make_jittered_sphere(3, 1.0, 0.6, 5, input);
  double edge = 0;
  for(auto e : edges(input))
    edge += std::sqrt(CGAL::squared_distance(input.point(source(e, input)), input.point(target(e, input))));
  edge /= double(num_edges(input));
  std::cout << "unit sphere, " << num_vertices(input) << " vertices, mean edge " << edge
            << "; mean radius / largest |radius - 1| after 5 passes:" << std::endl;
  std::map<std::string, double> mean_radius;
  for(const auto& smoother : all_smoothers())
  {
    Mesh m = input;
    smoother.run(m, 5);
    double sum = 0, worst = 0;
    for(auto v : vertices(m))
    {
      sum += radius(m.point(v));
      worst = std::max(worst, std::abs(radius(m.point(v)) - 1));
    }
    mean_radius[smoother.name] = sum / double(num_vertices(m));
    std::cout << "  " << std::setw(22) << std::left << smoother.name << std::setprecision(6) << mean_radius[smoother.name]
              << " / " << worst << std::endl;
  }
  EXPECT_LT(mean_radius["Laplacian"], 1 - 0.3 * edge);  // shrinks by a sizeable part of an edge
  EXPECT_GT(mean_radius["TD"], 1 - 0.03 * edge);         // does not
  EXPECT_LT(mean_radius["TD"], 1 + 0.03 * edge);
  // BDS stays on the input facets: inside the sphere, by less than their sagitta.
  EXPECT_LT(mean_radius["BDS"], 1.0);
  EXPECT_GT(mean_radius["BDS"], 1 - 0.1 * edge);
}

TEST(Baselines, CubicSurfaceDeviationFollowsTable7)
{
  Mesh input;
  SMI::make_height_field_grid(32, SMI::cubic_surface_height, 0.35, 1, input);
  std::cout << "cubic surface z = 4x^3 + 6y^3 on [-1, 1]^2, 32 x 32 cells, jitter 0.35, 5 passes;"
            << " distance of the vertices to the analytic surface, mean / max (first-order mean):" << std::endl;
  std::map<std::string, double> mean_deviation;
  for(const auto& smoother : all_smoothers())
  {
    Mesh m = input;
    smoother.run(m, 5);
    double sum = 0, worst = 0, first_order = 0;
    for(auto v : vertices(m))
    {
      const double d = distance_to_cubic(m.point(v));
      sum += d;
      worst = std::max(worst, d);
      first_order += first_order_distance_to_cubic(m.point(v));
    }
    mean_deviation[smoother.name] = sum / double(num_vertices(m));
    std::cout << "  " << std::setw(22) << std::left << smoother.name << std::setprecision(4) << std::scientific
              << mean_deviation[smoother.name] << " / " << worst << "  (" << first_order / double(num_vertices(m))
              << ")" << std::defaultfloat << std::endl;
  }
  // Table 7's order: TD < BDS < Laplacian.
  EXPECT_LT(mean_deviation["TD"], mean_deviation["BDS"]);
  EXPECT_LT(mean_deviation["BDS"], mean_deviation["Laplacian"]);
}

TEST(Baselines, InvertedTrianglesOnAStretchedPlaneMeshFollowSection5_1)
{
  // Section 5.1: on a plane mesh with distorted elements the angle-based
  // methods invert triangles (terrain mesh of the paper: angle-based 3673,
  // weighted angle-based 1449), the weights reducing the count without
  // removing it, while TD inverts none. Stand-in: a jittered grid stretched
  // tenfold in y, with no inverted triangle to start with, 10 passes.
  Mesh input;
  SMI::make_height_field_grid(32, [](double, double) { return 0.0; }, 0.3, 1, input);
  for(auto v : vertices(input)) input.point(v) = Point(input.point(v).x(), 10 * input.point(v).y(), 0);
  ASSERT_EQ(inverted_in_plane(input), 0u);
  std::cout << "plane grid 32 x 32 stretched 10 times in y, jitter 0.3, " << num_faces(input)
            << " triangles; inverted triangles after 10 passes (most at the end of a pass):" << std::endl;
  std::map<std::string, std::size_t> inverted;
  for(const auto& smoother : all_smoothers())
  {
    Mesh m = input;
    std::size_t most = 0;
    for(int pass = 0; pass < 10; ++pass)
    {
      smoother.run(m, 1);
      most = std::max(most, inverted_in_plane(m));
    }
    inverted[smoother.name] = inverted_in_plane(m);
    std::cout << "  " << std::setw(22) << std::left << smoother.name << inverted[smoother.name] << " (" << most << ")"
              << std::endl;
  }
  EXPECT_GT(inverted["angle-based"], inverted["weighted angle-based"]);
  EXPECT_GT(inverted["weighted angle-based"], 0u);
  EXPECT_EQ(inverted["TD"], 0u);
  EXPECT_EQ(inverted["smart Laplacian"], 0u);
  EXPECT_EQ(inverted["BDS"], 0u);
}

// ----------------------------------------------------- kernels and mesh types

template <class MeshType>
class BaselinesGeneric : public ::testing::Test {};
using Baseline_mesh_types = ::testing::Types<CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>,
                                             CGAL::Surface_mesh<Epick::Point_3>,
                                             CGAL::Polyhedron_3<CGAL::Simple_cartesian<double>>, CGAL::Polyhedron_3<Epick>>;
TYPED_TEST_SUITE(BaselinesGeneric, Baseline_mesh_types);

TYPED_TEST(BaselinesGeneric, SameResultOnEveryMeshAndKernel)
{
  using Run = std::function<void(TypeParam&)>;
  using Run_reference = std::function<void(Mesh&)>;
  const auto passes = params::number_of_iterations(2);
  const std::vector<std::pair<Run, Run_reference>> methods = {
    {[&](TypeParam& m) { SMI::smart_laplacian_smoothing(m, passes); },
     [&](Mesh& m) { SMI::smart_laplacian_smoothing(m, passes); }},
    {[&](TypeParam& m) { SMI::angle_based_smoothing(m, passes); },
     [&](Mesh& m) { SMI::angle_based_smoothing(m, passes); }},
    {[&](TypeParam& m) { SMI::weighted_angle_based_smoothing(m, passes); },
     [&](Mesh& m) { SMI::weighted_angle_based_smoothing(m, passes); }},
    {[&](TypeParam& m) { SMI::back_to_discrete_surface_smoothing(m, passes); },
     [&](Mesh& m) { SMI::back_to_discrete_surface_smoothing(m, passes); }}};
  for(std::size_t k = 0; k < methods.size(); ++k)
  {
    TypeParam m;
    SMI::make_height_field_grid(10, SMI::cubic_surface_height, 0.4, 8, m);
    methods[k].first(m);
    Mesh reference;
    SMI::make_height_field_grid(10, SMI::cubic_surface_height, 0.4, 8, reference);
    methods[k].second(reference);
    const auto p = positions(m);
    const auto q = positions(reference);
    ASSERT_EQ(p.size(), q.size());
    double worst = 0;
    for(std::size_t i = 0; i < p.size(); ++i)
      worst = std::max({worst, std::abs(p[i].x() - q[i].x()), std::abs(p[i].y() - q[i].y()),
                        std::abs(p[i].z() - q[i].z())});
    EXPECT_LT(worst, 1e-12) << "method " << k;
  }
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(Baselines, ParallelRunsGiveTheSequentialResult)
{
  const auto passes = params::number_of_iterations(3);
  const std::vector<std::pair<Smoother, Smoother>> methods = {
    {[&](Mesh& m, unsigned) { return SMI::smart_laplacian_smoothing(m, passes); },
     [&](Mesh& m, unsigned) { return SMI::smart_laplacian_smoothing<CGAL::Parallel_tag>(m, passes); }},
    {[&](Mesh& m, unsigned) { return SMI::angle_based_smoothing(m, passes); },
     [&](Mesh& m, unsigned) { return SMI::angle_based_smoothing<CGAL::Parallel_tag>(m, passes); }},
    {[&](Mesh& m, unsigned) { return SMI::weighted_angle_based_smoothing(m, passes); },
     [&](Mesh& m, unsigned) { return SMI::weighted_angle_based_smoothing<CGAL::Parallel_tag>(m, passes); }},
    {[&](Mesh& m, unsigned) { return SMI::back_to_discrete_surface_smoothing(m, passes); },
     [&](Mesh& m, unsigned) { return SMI::back_to_discrete_surface_smoothing<CGAL::Parallel_tag>(m, passes); }}};
  for(std::size_t k = 0; k < methods.size(); ++k)
  {
    Mesh sequential;
    SMI::make_height_field_grid(120, SMI::cubic_surface_height, 0.3, 5, sequential);
    Mesh parallel = sequential;
    const auto a = methods[k].first(sequential, 0);
    const auto b = methods[k].second(parallel, 0);
    EXPECT_EQ(a.moved_vertices_per_pass, b.moved_vertices_per_pass) << "method " << k;
    EXPECT_EQ(positions(sequential), positions(parallel)) << "method " << k;
  }
}
#endif

// Every smoother, called as f(pmesh, np) and as f(vertices, pmesh, np), with
// the named parameters in a variable of its own. Not const: such a pack once
// also matched the overload with a vertex range (the mesh as the range, the
// pack as the mesh), and the call did not compile.
template <class Smoother>
void expect_a_stored_pack_works(const std::string& name, const Smoother& smoother)
{
  Mesh start;
  SMI::make_height_field_grid(10, SMI::cubic_surface_height, 0.3, 5, start);
  auto np = params::number_of_iterations(2);
  Mesh whole = start, ranged = start, inline_np = start;
  smoother(whole, np);
  smoother(vertices(ranged), ranged, np);
  smoother(inline_np, params::number_of_iterations(2));
  EXPECT_NE(positions(whole), positions(start)) << name << ": the call moved nothing";
  EXPECT_EQ(positions(whole), positions(inline_np)) << name;
  EXPECT_EQ(positions(ranged), positions(inline_np)) << name;
}

#define SMI_TEST_SMOOTHER(f)                                                                               \
  expect_a_stored_pack_works(#f, [](auto&&... args) { return SMI::f(std::forward<decltype(args)>(args)...); })

TEST(Baselines, NamedParametersHeldInAVariable)
{
  SMI_TEST_SMOOTHER(trapezium_drawing);
  SMI_TEST_SMOOTHER(laplacian_smoothing);
  SMI_TEST_SMOOTHER(smart_laplacian_smoothing);
  SMI_TEST_SMOOTHER(angle_based_smoothing);
  SMI_TEST_SMOOTHER(weighted_angle_based_smoothing);
  SMI_TEST_SMOOTHER(back_to_discrete_surface_smoothing);
}

// A count of passes or of step trials that is negative, fractional or absurd
// is refused, naming the parameter, before anything moves: a negative int once
// became billions of step halvings or 2^64 passes, a call that never returned.
TEST(Baselines, BadCountsAreRefusedBeforeAnythingMoves)
{
  Mesh start;
  SMI::make_height_field_grid(8, SMI::cubic_surface_height, 0.3, 9, start);
  const auto refused = [&](const std::string& what, const auto& call) {
    Mesh m;
    const std::string message = refusal_message(start, call, m);
    EXPECT_NE(message.find(what.substr(0, what.find('('))), std::string::npos) << what << ": " << message;
    EXPECT_EQ(positions(m), positions(start)) << what;
  };
  refused("number_of_iterations(-1)", [](Mesh& m) { SMI::trapezium_drawing(m, params::number_of_iterations(-1)); });
  refused("number_of_iterations(2.5)", [](Mesh& m) { SMI::laplacian_smoothing(m, params::number_of_iterations(2.5)); });
  refused("step_halvings(-1)", [](Mesh& m) { SMI::trapezium_drawing(m, SMI::parameters::step_halvings(-1)); });
  refused("step_halvings(65)", [](Mesh& m) { SMI::smart_laplacian_smoothing(m, SMI::parameters::step_halvings(65)); });
  refused("step_extensions(-2)", [](Mesh& m) { SMI::trapezium_drawing(m, SMI::parameters::step_extensions(-2)); });
  refused("step_extensions(65)", [](Mesh& m) { SMI::trapezium_drawing(m, SMI::parameters::step_extensions(65u)); });
  // The largest accepted values run.
  Mesh m = start;
  const auto report =
    SMI::trapezium_drawing(m, SMI::parameters::step_halvings(64, SMI::parameters::step_extensions(64)));
  EXPECT_GT(report.number_of_moves(), 0u);
}
