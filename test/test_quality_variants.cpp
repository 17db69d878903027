// Issue 10: the variants of TD that let more good moves through (centroid
// fallback for every refused vertex, line search along the TD direction, with
// either acceptance rule, the candidate blended with the centroid, two widest
// partners per neighbour) never turn a sound face over, leave the paper's
// behaviour unchanged when off, and gain more mean quality than plain TD on a
// plane mesh of contour lines (the paper's Section 5.1 situation).
#include "test_support.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Random.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/parameters.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace SMI = CGAL::Surface_mesh_improvement;
namespace params = CGAL::parameters;
using namespace smi_test;

namespace {

// A plane mesh (z = 0) of points dense along wavy closed "contour lines" and
// sparse across them, Delaunay-triangulated: long thin triangles between lines.
Mesh contour_plane(double wave)
{
  std::vector<std::pair<double, double>> points;
  for(int j = 0; j < 6; ++j)
  {
    const double r = 0.06 + 0.07 * j;
    const int n = int(2 * M_PI * r / 0.008);
    for(int i = 0; i < n; ++i)
    {
      const double t = 2 * M_PI * i / n;
      const double rr = r + wave * std::sin(3 * t + j);
      points.push_back({0.5 + rr * std::cos(t), 0.5 + rr * std::sin(t)});
    }
  }
  for(int i = 0; i < 20; ++i)
  {
    const double t = i / 20.0;
    points.insert(points.end(), {{t, 0.0}, {1.0, t}, {1.0 - t, 1.0}, {0.0, 1.0 - t}});
  }
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Epick>;
  using DT = CGAL::Delaunay_triangulation_2<Epick, CGAL::Triangulation_data_structure_2<Vb>>;
  std::vector<std::pair<Epick::Point_2, std::size_t>> input;
  for(std::size_t i = 0; i < points.size(); ++i) input.push_back({Epick::Point_2(points[i].first, points[i].second), i});
  DT dt;
  dt.insert(input.begin(), input.end());
  Mesh m;
  std::vector<vertex_descriptor> vs(points.size(), Mesh::null_vertex());
  for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    vs[v->info()] = m.add_vertex(Point(v->point().x(), v->point().y(), 0));
  for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    m.add_face(vs[f->vertex(0)->info()], vs[f->vertex(1)->info()], vs[f->vertex(2)->info()]);
  for(auto v : m.vertices())
    if(m.is_isolated(v)) m.remove_vertex(v);
  m.collect_garbage();
  return m;
}

// Faces with k > 0 along the input's normals before, and k <= 0 after.
template <class Normals>
std::size_t turned_over(const Mesh& before, const Mesh& after, const Normals& normals)
{
  auto k = [&](const Mesh& m, face_descriptor f) {
    std::vector<Point> c;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) c.push_back(m.point(v));
    return SMI::triangle_signed_quality(c[0], c[1], c[2], normals.at(f));
  };
  std::size_t n = 0;
  for(auto f : faces(before)) n += k(before, f) > 0 && !(k(after, f) > 0);
  return n;
}

using Variant = std::function<SMI::Improvement_report(Mesh&, unsigned)>;

std::vector<std::pair<std::string, Variant>> variants()
{
  const SMI::Acceptance relaxed = SMI::Acceptance::RELAXED;
  return {
    {"centroid fallback",
     [](Mesh& m, unsigned p) { return SMI::trapezium_drawing(m, SMI::parameters::centroid_fallback(true, params::number_of_iterations(p))); }},
    {"line search",
     [](Mesh& m, unsigned p) {
       return SMI::trapezium_drawing(m, SMI::parameters::step_extensions(3u, SMI::parameters::step_halvings(3u, params::number_of_iterations(p))));
     }},
    {"relaxed + centroid fallback",
     [=](Mesh& m, unsigned p) {
       return SMI::trapezium_drawing(
         m, SMI::parameters::acceptance_rule(relaxed, SMI::parameters::centroid_fallback(true, params::number_of_iterations(p))));
     }},
    {"relaxed + centroid fallback + line search", [=](Mesh& m, unsigned p) {
       return SMI::trapezium_drawing(
         m, SMI::parameters::acceptance_rule(
              relaxed, SMI::parameters::centroid_fallback(true, SMI::parameters::step_extensions(3u, params::number_of_iterations(p)))));
     }},
    {"relaxed + centroid fallback + centroid blend 0.5", [=](Mesh& m, unsigned p) {
       return SMI::trapezium_drawing(
         m, SMI::parameters::acceptance_rule(
              relaxed, SMI::parameters::centroid_fallback(true, SMI::parameters::centroid_blend(0.5, params::number_of_iterations(p)))));
     }},
    {"relaxed + centroid fallback + two widest partners", [=](Mesh& m, unsigned p) {
       return SMI::trapezium_drawing(
         m, SMI::parameters::acceptance_rule(
              relaxed, SMI::parameters::centroid_fallback(true, SMI::parameters::widest_partners(2u, params::number_of_iterations(p)))));
     }},
    {"two widest partners", [](Mesh& m, unsigned p) {
       return SMI::trapezium_drawing(m, SMI::parameters::widest_partners(2u, params::number_of_iterations(p)));
     }}};
}

// Mean, over the interior vertices, of the distance from a vertex to the
// centroid of its edge neighbours, in the plane normal to its vertex normal,
// in units of its mean edge length.
double mean_ring_offset(const Mesh& m)
{
  double sum = 0;
  std::size_t count = 0;
  for(auto v : m.vertices())
  {
    if(m.is_border(v) || m.is_isolated(v)) continue;
    Epick::Vector_3 normal(0, 0, 0), centroid(0, 0, 0);
    for(auto f : CGAL::faces_around_target(m.halfedge(v), m))
    {
      std::vector<Point> c;
      for(auto w : CGAL::vertices_around_face(m.halfedge(f), m)) c.push_back(m.point(w));
      normal = normal + CGAL::cross_product(c[1] - c[0], c[2] - c[0]);
    }
    double edges = 0;
    std::size_t degree = 0;
    for(auto w : CGAL::vertices_around_target(m.halfedge(v), m))
    {
      centroid = centroid + (m.point(w) - CGAL::ORIGIN);
      edges += std::sqrt(CGAL::squared_distance(m.point(w), m.point(v)));
      ++degree;
    }
    normal = normal / std::sqrt(normal.squared_length());
    Epick::Vector_3 d = (m.point(v) - CGAL::ORIGIN) - centroid / double(degree);
    d = d - (d * normal) * normal;
    sum += std::sqrt(d.squared_length()) / (edges / double(degree));
    ++count;
  }
  return sum / double(count);
}

double mean_k(const Mesh& m) { return quality_along(m, reference_normals(m)).mean; }

// `call` on a copy of `start` must throw std::invalid_argument and leave the
// copy as it was: a bad parameter is refused before anything moves.
template <class Call>
void expect_refused_before_any_move(const Mesh& start, const Call& call, const std::string& what)
{
  Mesh m = start;
  EXPECT_THROW(call(m), std::invalid_argument) << what;
  EXPECT_EQ(positions(m), positions(start)) << what << ": nothing moves before the parameters are checked";
}

} // namespace

TEST(QualityVariants, NoSoundFaceTurnsOverOnJitteredMeshes)
{
  for(std::uint64_t seed : {11u, 12u, 13u})
    for(double jitter : {0.3, 0.45})
    {
      Mesh start;
      SMI::make_height_field_grid(24, SMI::cubic_surface_height, jitter, seed, start);
      perturb(start, 0.2, seed + 100); // off the surface too
      const auto normals = reference_normals(start);
      for(const auto& v : variants())
      {
        Mesh m = start;
        const auto report = v.second(m, 5);
        EXPECT_GT(report.number_of_moves(), 0u) << v.first;
        EXPECT_EQ(turned_over(start, m, normals), 0u) << v.first << ", seed " << seed << ", jitter " << jitter;
        EXPECT_LE(quality_along(m, normals).inverted, quality_along(start, normals).inverted) << v.first;
      }
    }
  Mesh plane = contour_plane(0.02);
  const auto normals = reference_normals(plane);
  for(const auto& v : variants())
  {
    Mesh m = plane;
    v.second(m, 10);
    EXPECT_EQ(turned_over(plane, m, normals), 0u) << v.first;
  }
}

TEST(QualityVariants, OffMeansThePapersRule)
{
  Mesh start;
  SMI::make_height_field_grid(24, SMI::cubic_surface_height, 0.45, 5, start);
  Mesh paper = start, off = start;
  SMI::trapezium_drawing(paper, params::number_of_iterations(4));
  SMI::trapezium_drawing(
    off, SMI::parameters::centroid_fallback(
           false, SMI::parameters::step_extensions(
                    0u, SMI::parameters::centroid_blend(0.0, SMI::parameters::widest_partners(1u, params::number_of_iterations(4))))));
  EXPECT_EQ(positions(paper), positions(off));
  // and each variant, on, does something else
  for(const auto& v : variants())
  {
    Mesh m = start;
    v.second(m, 4);
    EXPECT_NE(positions(m), positions(paper)) << v.first;
  }
}

TEST(QualityVariants, GainMoreThanPlainTDOnAContourPlane)
{
  for(double wave : {0.0, 0.02})
  {
    const Mesh start = contour_plane(wave);
    const double before = mean_k(start);
    Mesh plain = start;
    SMI::trapezium_drawing(plain, params::number_of_iterations(10));
    const double plain_gain = mean_k(plain) - before;
    for(const auto& v : variants())
    {
      if(v.first == "line search") continue; // the line search alone follows TD's direction
      Mesh m = start;
      v.second(m, 10);
      const double gain = mean_k(m) - before;
      std::cout << "wave " << wave << ", " << v.first << ": gain " << gain << " (plain TD " << plain_gain << ")" << std::endl;
      // The fallback alone keeps the strict rule and helps a little; with the
      // relaxed rule it gains clearly more.
      EXPECT_GT(gain, plain_gain) << v.first;
      if(v.first.find("relaxed") != std::string::npos) EXPECT_GT(gain, plain_gain + 0.02) << v.first;
    }
  }
}

// A star holding an inverted face follows the strict rule under RELAXED too,
// so that folds are undone first: on folded grids the relaxed variants leave
// no more inverted faces than the paper's rule (with the relaxed rule applied
// to tangled stars as well, a move raising the mean could leave a fold).
TEST(QualityVariants, RelaxedVariantsUntangleAsTheStrictRuleDoes)
{
  for(std::uint64_t seed : {1u, 2u, 3u})
  {
    Mesh start;
    SMI::make_height_field_grid(32, SMI::cubic_surface_height, 0.45, seed, start);
    const auto normals = reference_normals(start);
    ASSERT_GT(quality_along(start, normals).inverted, 0u) << "the grid must be folded for the test to mean anything";
    Mesh strict = start;
    SMI::trapezium_drawing(strict, params::number_of_iterations(5));
    const std::size_t left = quality_along(strict, normals).inverted;
    for(const auto& v : variants())
    {
      Mesh m = start;
      v.second(m, 5);
      EXPECT_LE(quality_along(m, normals).inverted, left) << v.first << ", seed " << seed;
    }
  }
}

// The blend moves TD's candidate towards the tangential centroid of the edge
// neighbours: the rings come out more centred on their vertices than with TD's
// targets alone (what keeps the vertex normals in place), no sound face turns over,
// and the mean quality still rises.
TEST(QualityVariants, CentroidBlendCentresTheRings)
{
  // A bowl: curved, but gentle enough for the check to let the rings centre
  // (on the steep cubic grid the stretched cells limit every move).
  Mesh start;
  SMI::make_height_field_grid(32, [](double x, double y) { return 0.3 * (x * x + y * y); }, 0.4, 7, start);
  const auto normals = reference_normals(start);
  const auto relaxed_fallback = [](double blend) {
    return SMI::parameters::acceptance_rule(
      SMI::Acceptance::RELAXED,
      SMI::parameters::centroid_fallback(true, SMI::parameters::centroid_blend(blend, params::number_of_iterations(5))));
  };
  Mesh td = start, blended = start, centroid = start;
  SMI::trapezium_drawing(td, relaxed_fallback(0.0));
  SMI::trapezium_drawing(blended, relaxed_fallback(0.5));
  SMI::trapezium_drawing(centroid, relaxed_fallback(1.0));
  const double offset_td = mean_ring_offset(td), offset_blended = mean_ring_offset(blended),
               offset_centroid = mean_ring_offset(centroid);
  std::cout << "mean ring offset: start " << mean_ring_offset(start) << ", TD " << offset_td << ", blend 0.5 "
            << offset_blended << ", blend 1 " << offset_centroid << std::endl;
  EXPECT_LT(offset_blended, 0.5 * offset_td); // measured: 0.036 without the blend, 0.009 with it
  EXPECT_LT(offset_centroid, offset_blended);
  for(const Mesh* m : {&blended, &centroid})
  {
    EXPECT_EQ(turned_over(start, *m, normals), 0u);
    EXPECT_GT(quality_along(*m, normals).mean, quality_along(start, normals).mean);
  }
}

TEST(QualityVariants, CentroidBlendOutsideTheUnitIntervalIsRefused)
{
  Mesh start;
  SMI::make_height_field_grid(8, SMI::cubic_surface_height, 0.2, 7, start);
  for(double blend : {-0.1, 1.5, std::nan("")})
    expect_refused_before_any_move(
      start, [&](Mesh& m) { SMI::trapezium_drawing(m, SMI::parameters::centroid_blend(blend, params::number_of_iterations(2))); },
      "centroid_blend " + std::to_string(blend));
}

// TD's position is the mean of the p_0i of every neighbour with its widest
// partner (and, with widest_partners(2), its second widest), checked against a
// brute-force reading of that definition on random rings (ties have
// probability zero), small ones and some beyond the rule's 32-entry scratch.
TEST(QualityVariants, TwoWidestPartnersAverageBothPartnersCandidates)
{
  using SMI::internal::Vec3;
  CGAL::Random random(20261215);
  for(int trial = 0; trial < 200; ++trial)
  {
    const std::size_t k = trial % 20 == 0 ? 40 : 3 + std::size_t(random.get_int(0, 8));
    const Vec3 p0(random.get_double(-0.1, 0.1), random.get_double(-0.1, 0.1), random.get_double(-0.05, 0.05));
    std::vector<Vec3> ring;
    for(std::size_t i = 0; i < k; ++i)
    {
      const double t = 2 * M_PI * (double(i) + random.get_double(-0.3, 0.3)) / double(k);
      const double r = random.get_double(0.5, 1.5);
      ring.push_back(Vec3(r * std::cos(t), r * std::sin(t), random.get_double(-0.2, 0.2)));
    }
    Vec3 expected, expected_one;
    std::size_t count = 0;
    for(std::size_t i = 0; i < k; ++i)
    {
      std::vector<std::pair<double, std::size_t>> by_angle; // widest first
      for(std::size_t j = 0; j < k; ++j)
        if(j != i)
          by_angle.push_back({-std::acos(std::max(-1., std::min(1., SMI::internal::dot(SMI::internal::normalized(ring[i] - p0),
                                                                                      SMI::internal::normalized(ring[j] - p0))))),
                              j});
      std::sort(by_angle.begin(), by_angle.end());
      for(std::size_t t = 0; t < 2; ++t)
      {
        // The point of the line through p0 parallel to p_i p_j that is as far from p_i as from p_j.
        const Vec3 a = ring[i], b = ring[by_angle[t].second];
        const Vec3 u = SMI::internal::normalized(a - b);
        const Vec3 p0i = p0 + u * SMI::internal::dot((a + b) * 0.5 - p0, u);
        expected += p0i;
        if(t == 0) expected_one += p0i;
        ++count;
      }
    }
    expected_one = expected_one * (2.0 / double(count));
    expected = expected * (1.0 / double(count));
    Vec3 one, two;
    ASSERT_TRUE(SMI::internal::trapezium_position(p0, ring, one, 1));
    ASSERT_TRUE(SMI::internal::trapezium_position(p0, ring, two, 2));
    EXPECT_LT(SMI::internal::length(two - expected), 1e-9) << "trial " << trial;
    EXPECT_LT(SMI::internal::length(one - expected_one), 1e-9) << "trial " << trial << ": the paper's rule";
    if(k > 3) EXPECT_GT(SMI::internal::length(two - one), 1e-9) << "trial " << trial << ": the second partner changes the mean";
  }
}

// Two cases of the rule that random rings do not reach: on a regular hexagon
// every neighbour's widest partner is the opposite corner, both ways (the
// pair's candidate is taken once and counted twice), and each p_0i is p0
// projected onto the line through the centre across the chord, so that their
// mean is p0 / 2; a neighbour at p0 has no partner and is nobody's, so the
// position is, to the bit, that of the ring without it.
TEST(QualityVariants, TrapeziumPositionOfAHexagonAndOfANeighbourAtTheVertex)
{
  using SMI::internal::Vec3;
  const Vec3 p0(0.2, -0.1, 0.);
  std::vector<Vec3> hexagon;
  for(int i = 0; i < 6; ++i) hexagon.push_back(Vec3(std::cos(M_PI * i / 3), std::sin(M_PI * i / 3), 0.));
  Vec3 position;
  ASSERT_TRUE(SMI::internal::trapezium_position(p0, hexagon, position));
  EXPECT_LT(SMI::internal::length(position - p0 * 0.5), 1e-12);

  CGAL::Random random(20261216);
  for(int trial = 0; trial < 50; ++trial)
  {
    std::vector<Vec3> ring;
    const std::size_t k = 3 + std::size_t(random.get_int(0, 8));
    for(std::size_t i = 0; i < k; ++i)
    {
      const double t = 2 * M_PI * (double(i) + random.get_double(-0.3, 0.3)) / double(k);
      ring.push_back(Vec3(std::cos(t), std::sin(t), random.get_double(-0.2, 0.2)));
    }
    std::vector<Vec3> with_p0 = ring;
    with_p0.insert(with_p0.begin() + std::ptrdiff_t(random.get_int(0, int(k) + 1)), p0);
    Vec3 without, with;
    ASSERT_TRUE(SMI::internal::trapezium_position(p0, ring, without));
    ASSERT_TRUE(SMI::internal::trapezium_position(p0, with_p0, with));
    EXPECT_TRUE(with.x == without.x && with.y == without.y && with.z == without.z) << "trial " << trial;
  }
  // Every neighbour at p0: no direction, no position.
  EXPECT_FALSE(SMI::internal::trapezium_position(p0, std::vector<Vec3>(4, p0), position));
}

// On the contour plane the widest partner of a vertex is often its neighbour
// along the same line: the second partner pulls across the row of thin faces.
TEST(QualityVariants, TwoWidestPartnersGainMoreOnAContourPlane)
{
  for(double wave : {0.0, 0.02})
  {
    const Mesh start = contour_plane(wave);
    const auto normals = reference_normals(start);
    const auto run = [&](unsigned partners) {
      Mesh m = start;
      SMI::trapezium_drawing(m, SMI::parameters::acceptance_rule(
                                  SMI::Acceptance::RELAXED,
                                  SMI::parameters::centroid_fallback(
                                    true, SMI::parameters::widest_partners(partners, params::number_of_iterations(10)))));
      EXPECT_EQ(turned_over(start, m, normals), 0u) << partners;
      return mean_k(m) - mean_k(start);
    };
    const double one = run(1), two = run(2);
    std::cout << "wave " << wave << ": gain with one partner " << one << ", with two " << two << std::endl;
    EXPECT_GT(two, one) << "wave " << wave;
  }
}

TEST(QualityVariants, WidestPartnersOtherThanOneOrTwoIsRefused)
{
  Mesh start;
  SMI::make_height_field_grid(8, SMI::cubic_surface_height, 0.2, 7, start);
  for(unsigned partners : {0u, 3u})
    expect_refused_before_any_move(
      start, [&](Mesh& m) { SMI::trapezium_drawing(m, SMI::parameters::widest_partners(partners, params::number_of_iterations(2))); },
      "widest_partners " + std::to_string(partners));
}

// On a quad mesh the ring holds the diagonal corners too: the second partner
// works the same way there, and the check still turns no sound quad over.
TEST(QualityVariants, TwoWidestPartnersOnAQuadMesh)
{
  Mesh start;
  SMI::make_height_field_grid(16, SMI::cubic_surface_height, 0.2, 3, start, SMI::Grid_cells::QUADS);
  const auto normals = reference_normals(start);
  const auto before = quality_along(start, normals);
  for(unsigned partners : {1u, 2u})
  {
    Mesh m = start;
    const auto report = SMI::trapezium_drawing(
      m, SMI::parameters::acceptance_rule(
           SMI::Acceptance::RELAXED,
           SMI::parameters::centroid_fallback(true, SMI::parameters::widest_partners(partners, params::number_of_iterations(5)))));
    const auto after = quality_along(m, normals);
    EXPECT_GT(report.number_of_moves(), 0u) << partners;
    EXPECT_EQ(after.inverted, 0u) << partners;
    EXPECT_GT(after.mean, before.mean) << partners;
    EXPECT_GT(after.min, 0.0) << partners << ": no quad ends degenerate or folded";
  }
}
