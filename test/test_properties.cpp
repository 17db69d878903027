// Property tests (issue 8): the invariants of the quality check, for every
// method that has it, over many random meshes (planar and curved, triangles
// and quads, jittered up to folding), and the scale invariance of the results.
#include "test_support.h"

#include <CGAL/Surface_mesh_improvement/angle_based_smoothing.h>
#include <CGAL/Surface_mesh_improvement/back_to_discrete_surface_smoothing.h>
#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/internal/laplacian_rule.h>
#include <CGAL/Surface_mesh_improvement/internal/trapezium_rule.h>
#include <CGAL/Surface_mesh_improvement/laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/smart_laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>
#include <CGAL/Surface_mesh_improvement/weighted_angle_based_smoothing.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace SMI = CGAL::Surface_mesh_improvement;
namespace params = CGAL::parameters;
using namespace smi_test;

namespace {

constexpr std::uint64_t number_of_seeds = 50;

// The kinds of random mesh: surface x cell type.
enum class Surface { PLANE, CUBIC, SADDLE_WAVE, SPHERE };
enum class Cells { TRIANGLES, QUADS };

std::string name_of(Surface s, Cells c)
{
  const char* surface[] = {"plane", "cubic", "saddle-wave", "sphere"};
  return std::string(surface[int(s)]) + (c == Cells::QUADS ? " quads" : " triangles");
}

// A random mesh of the given kind for `seed`: grid size, jitter (past 0.25
// some faces fold) and, for one seed in three, a push of the interior vertices
// by up to 0.6 of their shortest edge, which folds more.
Mesh random_mesh(Surface surface, Cells cells, std::uint64_t seed)
{
  SMI::Portable_random random(seed * 7919 + std::uint64_t(surface) * 31 + std::uint64_t(cells));
  Mesh m;
  const double jitter = random.uniform(0.05, 0.45);
  if(surface == Surface::SPHERE)
    SMI::make_jittered_sphere(1 + seed % 2, random.uniform(0.5, 2.0), jitter, seed, m);
  else
  {
    const std::size_t n = 5 + std::size_t(random.uniform(0, 10));
    std::function<double(double, double)> height = [](double, double) { return 0.0; };
    if(surface == Surface::CUBIC) height = SMI::cubic_surface_height;
    const double a = random.uniform(0.2, 1.0);
    if(surface == Surface::SADDLE_WAVE) height = [a](double x, double y) { return a * (x * x - y * y) + 0.1 * std::sin(5 * x * y); };
    SMI::make_height_field_grid(n, height, jitter, seed, m,
                                cells == Cells::QUADS ? SMI::Grid_cells::QUADS : SMI::Grid_cells::TRIANGLES);
  }
  if(seed % 3 == 0) perturb(m, 0.6, seed + 1);
  return m;
}

double min_quality(const Mesh& m, const std::map<face_descriptor, Vector>& normals) { return quality_along(m, normals).min; }

std::vector<double> face_qualities(const Mesh& m, const std::map<face_descriptor, Vector>& normals)
{
  std::vector<double> q;
  for(auto f : faces(m))
  {
    std::vector<Point> c;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) c.push_back(m.point(v));
    const Vector& n = normals.at(f);
    q.push_back(c.size() == 3 ? SMI::triangle_signed_quality(c[0], c[1], c[2], n)
                              : SMI::quad_signed_quality(c[0], c[1], c[2], c[3], n));
  }
  return q;
}

// A method under test: smooths `m` for `passes` passes with the quality check,
// the given constrained vertices and progress callback.
using Constrained_map = Mesh::Property_map<vertex_descriptor, bool>;
using Method = std::function<SMI::Improvement_report(Mesh&, std::size_t, Constrained_map, const std::function<bool(double)>&)>;

struct Checked_method
{
  std::string name;
  bool triangles_only;
  Method run;
};

std::vector<Checked_method> checked_methods()
{
  // The quality check is on by default for these three; the headers of the
  // others document use_safety_constraints(true) as adding the same check.
  return {
    {"td", false, [](Mesh& m, std::size_t n, Constrained_map c, const std::function<bool(double)>& cb) {
       return SMI::trapezium_drawing(m, params::number_of_iterations(n).vertex_is_constrained_map(c).callback(cb));
     }},
    {"smart-laplacian", false, [](Mesh& m, std::size_t n, Constrained_map c, const std::function<bool(double)>& cb) {
       return SMI::smart_laplacian_smoothing(m, params::number_of_iterations(n).vertex_is_constrained_map(c).callback(cb));
     }},
    {"bds", false, [](Mesh& m, std::size_t n, Constrained_map c, const std::function<bool(double)>& cb) {
       return SMI::back_to_discrete_surface_smoothing(m, params::number_of_iterations(n).vertex_is_constrained_map(c).callback(cb));
     }},
    {"laplacian+check", false, [](Mesh& m, std::size_t n, Constrained_map c, const std::function<bool(double)>& cb) {
       return SMI::laplacian_smoothing(
         m, params::number_of_iterations(n).vertex_is_constrained_map(c).callback(cb).use_safety_constraints(true));
     }},
    {"angle-based+check", true, [](Mesh& m, std::size_t n, Constrained_map c, const std::function<bool(double)>& cb) {
       return SMI::angle_based_smoothing(
         m, params::number_of_iterations(n).vertex_is_constrained_map(c).callback(cb).use_safety_constraints(true));
     }},
    {"weighted-angle-based+check", true, [](Mesh& m, std::size_t n, Constrained_map c, const std::function<bool(double)>& cb) {
       return SMI::weighted_angle_based_smoothing(
         m, params::number_of_iterations(n).vertex_is_constrained_map(c).callback(cb).use_safety_constraints(true));
     }},
  };
}

// Runs `method` on `m` and checks every invariant of the quality check.
void check_quality_invariants(const Checked_method& method, Mesh m, std::uint64_t seed, const std::string& what)
{
  SCOPED_TRACE(method.name + " on " + what + ", seed " + std::to_string(seed));
  const auto normals = reference_normals(m);
  const auto topology = connectivity(m);
  const auto start = positions(m);
  const std::vector<double> before = face_qualities(m, normals);

  // One vertex in five constrained, at random.
  Constrained_map constrained = m.add_property_map<vertex_descriptor, bool>("v:test_constrained", false).first;
  SMI::Portable_random random(seed ^ 0x9e3779b97f4a7c15ULL);
  for(auto v : vertices(m)) constrained[v] = random.uniform(0, 1) < 0.2;

  // The smallest quality at every pass end (the callback sees the mesh then):
  // with strict acceptance each kept move raises the minimum of its star and
  // changes no other face, so the minimum over the mesh never falls.
  std::vector<double> minimum_at_pass_end;
  double last_share = -1;
  const std::function<bool(double)> callback = [&](double share) {
    EXPECT_GE(share, last_share);
    last_share = share;
    minimum_at_pass_end.push_back(min_quality(m, normals));
    return true;
  };
  const std::size_t passes = 3;
  const SMI::Improvement_report report = method.run(m, passes, constrained, callback);

  EXPECT_EQ(report.number_of_passes(), passes);
  EXPECT_EQ(connectivity(m), topology);
  const std::vector<double> after = face_qualities(m, normals);
  for(std::size_t f = 0; f < before.size(); ++f)
    if(before[f] > 0) ASSERT_GT(after[f], 0) << "face " << f << " was " << before[f];
  double previous = *std::min_element(before.begin(), before.end());
  for(double m_pass : minimum_at_pass_end)
  {
    ASSERT_GE(m_pass, previous);
    previous = m_pass;
  }
  ASSERT_GE(*std::min_element(after.begin(), after.end()), *std::min_element(before.begin(), before.end()));

  std::size_t i = 0;
  for(auto v : vertices(m))
  {
    const Point& p = m.point(v);
    ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) << "vertex " << i;
    if(constrained[v] || m.is_border(v)) ASSERT_EQ(p, start[i]) << "fixed vertex " << i << " moved";
    ++i;
  }
}

void check_all_seeds(Surface surface, Cells cells)
{
  std::size_t moved = 0, folded_inputs = 0;
  for(const Checked_method& method : checked_methods())
  {
    if(method.triangles_only && cells == Cells::QUADS) continue;
    for(std::uint64_t seed = 1; seed <= number_of_seeds; ++seed)
    {
      const Mesh m = random_mesh(surface, cells, seed);
      folded_inputs += quality_along(m, reference_normals(m)).inverted > 0;
      Mesh copy = m;
      check_quality_invariants(method, copy, seed, name_of(surface, cells));
      if(::testing::Test::HasFatalFailure()) return;
      // That the inputs give the smoothers work: TD moves some vertex of most of them.
      moved += SMI::trapezium_drawing(copy).moved_vertices_per_pass.at(0) > 0;
    }
  }
  // The generator must produce some folded inputs and meshes TD can improve,
  // or the properties above were checked on nothing interesting.
  EXPECT_GT(folded_inputs, 0u);
  EXPECT_GT(moved, 0u);
}

// Each accepted move of the engine, one by one (the engine's own record of
// the star minimum before and after), for the TD and Laplacian rules.
template <class Rule>
void check_every_move_raises_its_star(const Rule& rule, Surface surface, Cells cells)
{
  std::size_t accepted = 0;
  for(std::uint64_t seed = 1; seed <= number_of_seeds; ++seed)
  {
    Mesh m = random_mesh(surface, cells, seed);
    for(const Recorded_decision& r : run_checked(m, rule, 2))
      if(r.decision.accepted)
      {
        ++accepted;
        ASSERT_GT(r.decision.new_min_quality, r.decision.old_min_quality) << name_of(surface, cells) << ", seed " << seed;
      }
  }
  EXPECT_GT(accepted, 0u);
}

} // namespace

TEST(Properties, PlaneTriangles) { check_all_seeds(Surface::PLANE, Cells::TRIANGLES); }
TEST(Properties, PlaneQuads) { check_all_seeds(Surface::PLANE, Cells::QUADS); }
TEST(Properties, CubicTriangles) { check_all_seeds(Surface::CUBIC, Cells::TRIANGLES); }
TEST(Properties, CubicQuads) { check_all_seeds(Surface::CUBIC, Cells::QUADS); }
TEST(Properties, SaddleWaveTriangles) { check_all_seeds(Surface::SADDLE_WAVE, Cells::TRIANGLES); }
TEST(Properties, SaddleWaveQuads) { check_all_seeds(Surface::SADDLE_WAVE, Cells::QUADS); }
TEST(Properties, SphereTriangles) { check_all_seeds(Surface::SPHERE, Cells::TRIANGLES); }

TEST(Properties, EveryAcceptedMoveRaisesItsStarMinimum)
{
  check_every_move_raises_its_star(SMI::internal::Trapezium_rule(), Surface::CUBIC, Cells::TRIANGLES);
  check_every_move_raises_its_star(SMI::internal::Trapezium_rule(), Surface::SADDLE_WAVE, Cells::QUADS);
  check_every_move_raises_its_star(SMI::internal::Laplacian_rule(), Surface::SPHERE, Cells::TRIANGLES);
}

// Scale invariance: smoothing a copy scaled by s and scaling the result back
// gives the same mesh. Every quantity the smoothers compare is a ratio of
// lengths or a dot product of unit vectors, so only rounding differs:
// - s a power of two (2^20, 2^-20) scales every double exactly, and any
//   absolute threshold in the code would show as a difference: the results
//   must be identical, bit for bit.
// - s = 1e6 or 1e-6 is not exact: the scaled input differs by up to half an
//   ulp per coordinate (1.1e-16 relative), and each of the 5 passes
//   recomputes every position from its neighbours with a few tens of
//   operations, so the results may drift apart by some 1e-14 of the mesh
//   size. 1e-9 of the bounding-box diagonal leaves room for that while a
//   decision flipped by a scale-dependent threshold would move a vertex by a
//   sizeable fraction of an edge (about 1e-1 of the diagonal here).
namespace {

Mesh scaled(const Mesh& m, double s)
{
  Mesh r = m;
  for(auto v : vertices(r))
  {
    const Point& p = r.point(v);
    r.point(v) = Point(p.x() * s, p.y() * s, p.z() * s);
  }
  return r;
}

double diagonal_of(const Mesh& m)
{
  const auto box = CGAL::bbox_3(m.points().begin(), m.points().end());
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

void check_scale_invariance(const std::function<void(Mesh&)>& smooth, const Mesh& input, const std::string& what)
{
  Mesh reference = input;
  smooth(reference);
  const double diagonal = diagonal_of(input);
  ASSERT_NE(positions(reference), positions(input)) << what << ": nothing moved, the test would prove nothing";
  for(double s : {std::ldexp(1.0, 20), std::ldexp(1.0, -20), 1e6, 1e-6})
  {
    SCOPED_TRACE(what + ", scale " + std::to_string(s));
    Mesh big = scaled(input, s);
    smooth(big);
    const Mesh back = scaled(big, 1.0 / s);
    const auto a = positions(reference), b = positions(back);
    int exponent = 0;
    const bool exact = std::frexp(s, &exponent) == 0.5; // a power of two
    double worst = 0;
    for(std::size_t i = 0; i < a.size(); ++i)
    {
      if(exact) ASSERT_EQ(a[i], b[i]) << "vertex " << i;
      worst = std::max(worst, std::sqrt(CGAL::squared_distance(a[i], b[i])));
    }
    EXPECT_LE(worst, 1e-9 * diagonal);
  }
}

} // namespace

TEST(Properties, ScaleInvarianceTD)
{
  for(Cells cells : {Cells::TRIANGLES, Cells::QUADS})
  {
    const Mesh m = random_mesh(Surface::CUBIC, cells, 5);
    check_scale_invariance([](Mesh& x) { SMI::trapezium_drawing(x, params::number_of_iterations(5)); }, m,
                           "td, " + name_of(Surface::CUBIC, cells));
  }
  Mesh sphere = random_mesh(Surface::SPHERE, Cells::TRIANGLES, 4);
  check_scale_invariance([](Mesh& x) { SMI::trapezium_drawing(x, params::number_of_iterations(5)); }, sphere,
                         "td, sphere");
}

TEST(Properties, ScaleInvarianceSmartLaplacian)
{
  const Mesh m = random_mesh(Surface::SADDLE_WAVE, Cells::TRIANGLES, 6);
  check_scale_invariance([](Mesh& x) { SMI::smart_laplacian_smoothing(x, params::number_of_iterations(5)); }, m,
                         "smart-laplacian, saddle-wave triangles");
}
