// Feature preservation, step control and untangling of Trapezium Drawing on
// public meshes (issue 7). Writes CSV tables and RESULTS.md; see
// scripts/features.sh, which builds this driver, extracts the meshes from
// Debian's libcgal-demo and runs it.
//
//   feature_experiments --data DIR --out DIR [--command TEXT]
//
//   --data DIR      folder with fandisk.off, rotor_small.off, couplingdown.off,
//                   mannequin-devil.off and elephant.off (libcgal-demo data/meshes/)
//   --out DIR       where the CSV files and RESULTS.md go
//   --command TEXT  the command quoted in RESULTS.md (default: scripts/features.sh)
//
// 1. Features: sharp edges of the CAD meshes detected with
//    CGAL::Polygon_mesh_processing::detect_sharp_edges() at 60 degrees; TD, 5
//    passes, with them as edge_is_constrained_map and without; change of the
//    signed dihedral angle on the feature edges and on all edges, quality,
//    deviation from the input. Two diagnostic runs split the cause of the
//    crease change: only the curve vertices may move, or only the others.
// 2. Step control: TD, 5 passes, step_halvings 0, 2, 4 on mannequin-devil (as
//    is and degraded) and on a jittered cubic grid.
// 3. Untangling: elephant and mannequin-devil with every vertex pushed past its
//    neighbours; inverted faces per pass over 10 passes.
//
// All randomness comes from SMI::Portable_random with fixed seeds.

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/measures.h>
#include <CGAL/Surface_mesh_improvement/parameters.h>
#include <CGAL/Surface_mesh_improvement/signed_quality.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace SMI = CGAL::Surface_mesh_improvement;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using vertex_descriptor = Mesh::Vertex_index;
using edge_descriptor = Mesh::Edge_index;
using face_descriptor = Mesh::Face_index;
using halfedge_descriptor = Mesh::Halfedge_index;

namespace {

constexpr double feature_angle_degrees = 60.0;
constexpr unsigned int feature_passes = 5;
constexpr unsigned int step_passes = 5;
constexpr unsigned int untangle_passes = 10;
constexpr double pi = 3.14159265358979323846;
constexpr double degrees = 180.0 / pi;

// ---------------------------------------------------------------------------
// Formatting and tables

std::string fixed(double v, int digits)
{
  if(std::isnan(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string sci(double v)
{
  char b[64];
  std::snprintf(b, sizeof b, "%.2e", v);
  return b;
}

std::string count(std::size_t n) { return std::to_string(n); }

struct Table
{
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  void add(std::vector<std::string> row) { rows.push_back(std::move(row)); }

  std::string markdown() const
  {
    std::ostringstream s;
    auto line = [&](const std::vector<std::string>& r) {
      s << "|";
      for(const std::string& c : r) s << " " << c << " |";
      s << "\n";
    };
    line(header);
    s << "|";
    for(std::size_t i = 0; i < header.size(); ++i) s << (i == 0 ? " --- |" : " ---: |");
    s << "\n";
    for(const auto& r : rows) line(r);
    return s.str();
  }

  void write_csv(const std::string& path) const
  {
    std::ofstream out(path);
    if(!out) throw std::runtime_error("cannot write " + path);
    auto line = [&](const std::vector<std::string>& r) {
      for(std::size_t i = 0; i < r.size(); ++i)
      {
        std::string c = r[i];
        // Markdown decorations are not data.
        c.erase(std::remove(c.begin(), c.end(), '*'), c.end());
        if(c.find_first_of(",\"") != std::string::npos)
        {
          std::string q = "\"";
          for(char ch : c) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
          c = q + "\"";
        }
        out << (i ? "," : "") << c;
      }
      out << "\n";
    };
    line(header);
    for(const auto& r : rows) line(r);
  }
};

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// ---------------------------------------------------------------------------
// Meshes and small geometry

Mesh read_mesh(const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m) || is_empty(m)) throw std::runtime_error("cannot read " + path);
  if(!CGAL::is_triangle_mesh(m)) throw std::runtime_error(path + " is not a triangle mesh");
  return m;
}

std::size_t border_edges(const Mesh& m)
{
  std::size_t n = 0;
  for(edge_descriptor e : edges(m)) n += m.is_border(e);
  return n;
}

double mean_edge_length(const Mesh& m)
{
  double sum = 0;
  for(edge_descriptor e : edges(m))
    sum += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  return sum / double(num_edges(m));
}

// For each vertex (by index), the length of its shortest edge.
std::vector<double> shortest_edges(const Mesh& m)
{
  std::vector<double> s(num_vertices(m), std::numeric_limits<double>::infinity());
  for(edge_descriptor e : edges(m))
  {
    const vertex_descriptor a = source(e, m), b = target(e, m);
    const double l = std::sqrt(CGAL::squared_distance(m.point(a), m.point(b)));
    s[a.idx()] = (std::min)(s[a.idx()], l);
    s[b.idx()] = (std::min)(s[b.idx()], l);
  }
  return s;
}

Vector unit(const Vector& v)
{
  const double l = std::sqrt(v.squared_length());
  return l > 0 ? v / l : v;
}

// Signed dihedral angle (radians) of a triangle-mesh edge with the vertex
// positions given by `pos`, the convention of SMI::shape_change(): the angle
// between the two face normals, positive when the edge is convex. NaN on the border.
template <class Position>
double dihedral(const Mesh& m, edge_descriptor e, const Position& pos)
{
  const halfedge_descriptor h = halfedge(e, m), o = opposite(h, m);
  if(is_border(h, m) || is_border(o, m)) return std::numeric_limits<double>::quiet_NaN();
  auto normal = [&](halfedge_descriptor g) {
    const Point a = pos(source(g, m)), b = pos(target(g, m)), c = pos(target(next(g, m), m));
    return CGAL::cross_product(b - a, c - a);
  };
  const Vector n1 = normal(h), n2 = normal(o);
  const double angle = std::atan2(std::sqrt(CGAL::cross_product(n1, n2).squared_length()), n1 * n2);
  const Point a = pos(target(h, m)), far_corner = pos(target(next(o, m), m));
  return (far_corner - a) * n1 <= 0 ? angle : -angle;
}

// The change between two signed dihedral angles (radians), in degrees. Signed
// angles live on a circle: +179 and -179 degrees are 2 degrees apart (as in
// SMI::shape_change()).
double dihedral_change(double before, double after)
{
  const double change = std::abs(after - before);
  return degrees * (std::min)(change, 2 * pi - change);
}

// Quality statistics in table cells: min, mean, inverted, histogram (percent).
std::vector<std::string> quality_cells(const SMI::Quality_statistics& q)
{
  std::string h;
  for(std::size_t i = 0; i < 6; ++i) h += (i ? " / " : "") + fixed(q.histogram_percent[i], 1);
  return {fixed(q.min_quality, 3), fixed(q.mean_quality, 4), count(q.inverted_faces), h};
}
const std::vector<std::string> quality_header = {"min k", "mean k", "inverted",
                                                 "histogram % (k<0 / 0-0.2 / 0.2-0.4 / 0.4-0.6 / 0.6-0.8 / 0.8-1)"};

// Closest points on a frozen mesh, with CGAL's AABB tree over its faces.
class Closest_point
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

public:
  explicit Closest_point(const Mesh& m) : tree_(faces(m).first, faces(m).second, m)
  {
    tree_.accelerate_distance_queries();
  }
  Point operator()(const Point& p) const { return tree_.closest_point(p); }

private:
  Tree tree_;
};

// A unit vector uniformly distributed on the sphere (rejection from the cube).
Vector random_direction(SMI::Portable_random& random)
{
  for(;;)
  {
    const Vector v(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    const double l2 = v.squared_length();
    if(l2 > 1e-4 && l2 <= 1) return v / std::sqrt(l2);
  }
}

// Number of faces whose signed quality along `normal` (by face index) is negative.
std::size_t inverted_along(const Mesh& m, const std::vector<Vector>& normal);

// SMI::reference_face_normals() of `m`, by face index.
std::vector<Vector> reference_normals(const Mesh& m)
{
  std::vector<Vector> n(num_faces(m));
  SMI::reference_face_normals(m, boost::make_iterator_property_map(n.begin(), get(CGAL::face_index, m)));
  return n;
}

// ---------------------------------------------------------------------------
// Experiment 1: features

// How the engine treats a vertex of a feature curve (node_movement_engine.h):
// on two feature edges it slides along their chord unless the curve turns there
// by more than 45 degrees; on one or more than two it stays.
enum class Curve_role
{
  NONE,        // on no feature edge: moves freely on the surface
  END,         // on one feature edge: stays
  SLIDES,      // on two, turning by at most 45 degrees: slides
  TURN_CORNER, // on two, turning by more than 45 degrees: stays
  JUNCTION     // on three or more: stays
};

const char* role_name(Curve_role r)
{
  switch(r)
  {
  case Curve_role::NONE: return "free";
  case Curve_role::END: return "end (1 feature edge)";
  case Curve_role::SLIDES: return "slides";
  case Curve_role::TURN_CORNER: return "corner (turn > 45)";
  default: return "junction (3+)";
  }
}

bool role_moves(Curve_role r) { return r == Curve_role::NONE || r == Curve_role::SLIDES; }

struct Feature_mesh
{
  std::string name;
  Mesh mesh;
  std::vector<char> is_feature;  // by edge index
  std::vector<Curve_role> role;  // by vertex index
  std::size_t feature_edges = 0;
  std::array<std::size_t, 5> role_count{};
};

Feature_mesh detect_features(const std::string& name, const Mesh& input, double angle_degrees)
{
  Feature_mesh fm;
  fm.name = name;
  fm.mesh = input;
  Mesh& m = fm.mesh;
  auto fmap = m.add_property_map<edge_descriptor, bool>("e:feature", false).first;
  PMP::detect_sharp_edges(m, angle_degrees, fmap);
  fm.is_feature.assign(num_edges(m), 0);
  for(edge_descriptor e : edges(m))
    if(get(fmap, e))
    {
      fm.is_feature[e.idx()] = 1;
      ++fm.feature_edges;
    }
  fm.role.assign(num_vertices(m), Curve_role::NONE);
  const double corner_cosine = std::cos(45.0 / degrees);
  for(vertex_descriptor v : vertices(m))
  {
    std::vector<vertex_descriptor> curve;
    for(halfedge_descriptor h : halfedges_around_target(halfedge(v, m), m))
      if(fm.is_feature[edge(h, m).idx()]) curve.push_back(source(h, m));
    Curve_role r = Curve_role::NONE;
    if(curve.size() == 1)
      r = Curve_role::END;
    else if(curve.size() == 2)
    {
      const Vector in = unit(m.point(v) - m.point(curve[0])), out = unit(m.point(curve[1]) - m.point(v));
      r = in * out >= corner_cosine ? Curve_role::SLIDES : Curve_role::TURN_CORNER;
    }
    else if(curve.size() > 2)
      r = Curve_role::JUNCTION;
    fm.role[v.idx()] = r;
    ++fm.role_count[std::size_t(r)];
  }
  return fm;
}

struct Feature_case
{
  std::string name;
  Mesh result;
  SMI::Improvement_report report;
  SMI::Change feature_dihedral;     // degrees
  std::size_t feature_edges_over_1 = 0;
  SMI::Shape_change shape;
  SMI::Quality_statistics quality;
  std::size_t inverted_along_input_reference = 0; // along the reference normals of the input (the quality check's)
  double largest_move = 0;                        // largest vertex displacement, in mean input edge lengths
  double seconds = 0;
};

// The change of the signed dihedral angle on the feature edges (degrees), taken
// from SMI's discrete geometry (per edge, in the order of edges(mesh)).
void measure_feature_case(const Feature_mesh& fm, Feature_case& c)
{
  const auto g0 = SMI::internal::discrete_geometry(fm.mesh, get(CGAL::vertex_point, fm.mesh));
  const auto g1 = SMI::internal::discrete_geometry(c.result, get(CGAL::vertex_point, c.result));
  std::size_t n = 0, i = 0;
  for(edge_descriptor e : edges(fm.mesh))
  {
    const std::size_t k = i++;
    if(!fm.is_feature[e.idx()] || std::isnan(g0.dihedral_angle[k]) || std::isnan(g1.dihedral_angle[k])) continue;
    const double d = dihedral_change(g0.dihedral_angle[k], g1.dihedral_angle[k]);
    c.feature_dihedral.max = (std::max)(c.feature_dihedral.max, d);
    c.feature_dihedral.mean += d;
    c.feature_edges_over_1 += d > 1.0;
    ++n;
  }
  if(n) c.feature_dihedral.mean /= double(n);
  c.shape = SMI::shape_change(fm.mesh, c.result);
  c.quality = SMI::quality_statistics(c.result);
  c.inverted_along_input_reference = inverted_along(c.result, reference_normals(fm.mesh));
  const double h = mean_edge_length(fm.mesh);
  for(vertex_descriptor v : vertices(fm.mesh))
    c.largest_move = (std::max)(c.largest_move, std::sqrt(CGAL::squared_distance(fm.mesh.point(v), c.result.point(v))) / h);
}

// Why the creases changed in the run with features: for every feature edge, the
// change with only its two end vertices at their new positions, and with only
// the two opposite corners of its faces moved.
struct Crease_attribution
{
  std::size_t over_1 = 0;           // feature edges whose dihedral angle changed by more than 1 degree
  std::size_t ends_over_1 = 0;      // ... of these, changed by more than 1 degree with only the ends moved
  std::size_t opposite_over_1 = 0;  // ... with only the opposite corners moved
  std::size_t ends_sliding[3] = {0, 0, 0}; // ... of these, with 0, 1, 2 ends that slide
  std::size_t opposite_on_curve = 0;       // ... of these, with an opposite corner that is itself a curve vertex
  // For the opposite corner whose move alone changes the edge most:
  std::size_t corner_on_soft_crease = 0;   // ... it is on a non-feature edge of |dihedral| >= soft_crease_degrees
  std::size_t corner_face_is_sliver = 0;   // ... its face is thinner than sliver_height times h across the feature edge
  std::size_t soft_crease_edges = 0;       // non-feature edges of the input with |dihedral| in [soft, feature angle)
  double corner_soft_max = 0, corner_move_max = 0, corner_normal_move_max = 0; // over those edges (degrees, h, h)
  double max_check = 0;             // |own dihedral - SMI's| over the feature edges, degrees (a self-check)
  Table worst;
};

constexpr double soft_crease_degrees = 20.0;
constexpr double sliver_height = 0.25;

Crease_attribution attribute_crease_change(const Feature_mesh& fm, const Feature_case& c)
{
  const Mesh& m0 = fm.mesh;
  const Mesh& m1 = c.result;
  const double h = mean_edge_length(m0);
  const auto g1 = SMI::internal::discrete_geometry(m1, get(CGAL::vertex_point, m1));
  Crease_attribution a;
  const auto g0 = SMI::internal::discrete_geometry(m0, get(CGAL::vertex_point, m0));
  // The largest |dihedral| (degrees) over the non-feature edges at each vertex: a crease the detection left out.
  std::vector<double> soft(num_vertices(m0), 0.);
  {
    std::size_t i = 0;
    for(edge_descriptor e : edges(m0))
    {
      const double d = degrees * std::abs(g0.dihedral_angle[i++]);
      if(fm.is_feature[e.idx()] || std::isnan(d)) continue;
      for(vertex_descriptor v : {source(e, m0), target(e, m0)}) soft[v.idx()] = (std::max)(soft[v.idx()], d);
      a.soft_crease_edges += d >= soft_crease_degrees && d < feature_angle_degrees;
    }
  }
  a.worst.header = {"edge", "input dihedral", "change", "only ends moved", "only opposite corners moved",
                    "end roles", "opposite corner roles", "end move / h", "opposite move / h",
                    "main corner: max non-feature dihedral at it (deg)", "its face's height / h",
                    "its move normal to its face / h", "atan(normal move / height) (deg)"};
  struct Row
  {
    double change;
    std::vector<std::string> cells;
  };
  std::vector<Row> rows;
  std::size_t k = 0;
  for(edge_descriptor e : edges(m0))
  {
    const std::size_t index = k++;
    if(!fm.is_feature[e.idx()] || m0.is_border(e)) continue;
    const halfedge_descriptor he = halfedge(e, m0);
    const vertex_descriptor ends[2] = {source(he, m0), target(he, m0)};
    const vertex_descriptor opp[2] = {target(next(he, m0), m0), target(next(opposite(he, m0), m0), m0)};
    auto moved_if = [&](std::array<vertex_descriptor, 2> which) {
      return [&m0, &m1, which](vertex_descriptor v) {
        for(vertex_descriptor w : which)
          if(w == v) return m1.point(v);
        return m0.point(v);
      };
    };
    auto original = [&](vertex_descriptor v) { return m0.point(v); };
    auto result = [&](vertex_descriptor v) { return m1.point(v); };
    const double d0 = dihedral(m0, e, original);
    const double d1 = dihedral(m0, e, result);
    a.max_check = (std::max)(a.max_check, dihedral_change(g1.dihedral_angle[index], d1));
    const double change = dihedral_change(d0, d1);
    if(!(change > 1.0)) continue;
    ++a.over_1;
    const double ends_only = dihedral_change(d0, dihedral(m0, e, moved_if({{ends[0], ends[1]}})));
    const double opposite_only = dihedral_change(d0, dihedral(m0, e, moved_if({{opp[0], opp[1]}})));
    a.ends_over_1 += ends_only > 1.0;
    a.opposite_over_1 += opposite_only > 1.0;
    const int sliding = int(fm.role[ends[0].idx()] == Curve_role::SLIDES) + int(fm.role[ends[1].idx()] == Curve_role::SLIDES);
    ++a.ends_sliding[sliding];
    a.opposite_on_curve += fm.role[opp[0].idx()] != Curve_role::NONE || fm.role[opp[1].idx()] != Curve_role::NONE;
    auto move = [&](vertex_descriptor v) { return std::sqrt(CGAL::squared_distance(m0.point(v), m1.point(v))) / h; };
    // The opposite corner that matters most, its face (with the feature edge), and its move.
    const double effect0 = dihedral_change(d0, dihedral(m0, e, moved_if({{opp[0], opp[0]}})));
    const double effect1 = dihedral_change(d0, dihedral(m0, e, moved_if({{opp[1], opp[1]}})));
    const vertex_descriptor corner = effect0 >= effect1 ? opp[0] : opp[1];
    const Point pa = m0.point(ends[0]), pb = m0.point(ends[1]), pc = m0.point(corner);
    const Vector ab = pb - pa, ac = pc - pa;
    const Vector face_normal = unit(CGAL::cross_product(ab, ac));
    const double height = std::sqrt(CGAL::cross_product(ab, ac).squared_length() / ab.squared_length()) / h;
    const double normal_move = std::abs((m1.point(corner) - pc) * face_normal) / h;
    a.corner_on_soft_crease += soft[corner.idx()] >= soft_crease_degrees;
    a.corner_face_is_sliver += height < sliver_height;
    a.corner_soft_max = (std::max)(a.corner_soft_max, soft[corner.idx()]);
    a.corner_move_max = (std::max)(a.corner_move_max, move(corner));
    a.corner_normal_move_max = (std::max)(a.corner_normal_move_max, normal_move);
    rows.push_back({change,
                    {count(e.idx()), fixed(degrees * d0, 1), fixed(change, 2), fixed(ends_only, 2),
                     fixed(opposite_only, 2),
                     std::string(role_name(fm.role[ends[0].idx()])) + ", " + role_name(fm.role[ends[1].idx()]),
                     std::string(role_name(fm.role[opp[0].idx()])) + ", " + role_name(fm.role[opp[1].idx()]),
                     fixed((std::max)(move(ends[0]), move(ends[1])), 3),
                     fixed((std::max)(move(opp[0]), move(opp[1])), 3), fixed(soft[corner.idx()], 1), fixed(height, 3),
                     fixed(normal_move, 3), fixed(degrees * std::atan(normal_move / height), 2)}});
  }
  std::sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) { return x.change > y.change; });
  for(std::size_t i = 0; i < rows.size() && i < 6; ++i) a.worst.add(rows[i].cells);
  return a;
}

// TD with the features detected at another angle, measured on the edges of
// that detection and on those of the 60-degree one.
struct Threshold_run
{
  double angle = 0;
  std::size_t feature_edges = 0;
  std::size_t off_curves = 0; // vertices on no feature edge
  Feature_case own;          // dihedral change on its own feature edges
  SMI::Change on_main;       // dihedral change on the 60-degree feature edges
  std::size_t on_main_over_1 = 0;
};

struct Feature_results
{
  std::vector<Threshold_run> thresholds;
  Feature_mesh fm;
  SMI::Quality_statistics before;
  // with features (crease bound on, the default), without, and with features but no crease bound:
  // only curve vertices, only the others, all
  std::vector<Feature_case> cases;
  Crease_attribution attribution; // of the run with features and no crease bound
};

Feature_results run_feature_mesh(const std::string& name, const std::string& path)
{
  Feature_results r;
  const Mesh input = read_mesh(path);
  r.fm = detect_features(name, input, feature_angle_degrees);
  const Mesh& m = r.fm.mesh;
  r.before = SMI::quality_statistics(m);
  std::vector<vertex_descriptor> curve_vertices, other_vertices;
  for(vertex_descriptor v : vertices(m))
    (r.fm.role[v.idx()] == Curve_role::NONE ? other_vertices : curve_vertices).push_back(v);

  auto run = [&](const std::string& label, auto&& smooth) {
    Feature_case c;
    c.name = label;
    c.result = m;
    auto fmap = c.result.property_map<edge_descriptor, bool>("e:feature").first;
    const auto t = std::chrono::steady_clock::now();
    c.report = smooth(c.result, fmap);
    c.seconds = seconds_since(t);
    measure_feature_case(r.fm, c);
    r.cases.push_back(std::move(c));
  };
  const auto np = CGAL::parameters::number_of_iterations(feature_passes);
  // The diagnostic runs (cases 2 to 4) turn the crease bound off, to show what
  // sliding alone leaves to it.
  auto unbounded = [&](auto fmap) {
    return SMI::parameters::maximum_crease_change(
      HUGE_VAL, CGAL::parameters::number_of_iterations(feature_passes).edge_is_constrained_map(fmap));
  };
  run("features constrained", [&](Mesh& mesh, auto fmap) {
    return SMI::trapezium_drawing(mesh, CGAL::parameters::number_of_iterations(feature_passes).edge_is_constrained_map(fmap));
  });
  run("no features", [&](Mesh& mesh, auto) { return SMI::trapezium_drawing(mesh, np); });
  run("features, no crease bound; only curve vertices move", [&](Mesh& mesh, auto fmap) {
    return SMI::trapezium_drawing(curve_vertices, mesh, unbounded(fmap));
  });
  run("features, no crease bound; only non-curve vertices move", [&](Mesh& mesh, auto fmap) {
    return SMI::trapezium_drawing(other_vertices, mesh, unbounded(fmap));
  });
  run("features, no crease bound", [&](Mesh& mesh, auto fmap) { return SMI::trapezium_drawing(mesh, unbounded(fmap)); });
  r.attribution = attribute_crease_change(r.fm, r.cases[4]);

  for(double angle : {40.0, 30.0, 20.0})
  {
    Threshold_run t;
    t.angle = angle;
    const Feature_mesh other = detect_features(name, input, angle);
    t.feature_edges = other.feature_edges;
    t.off_curves = other.role_count[0];
    t.own.result = other.mesh;
    auto fmap = t.own.result.property_map<edge_descriptor, bool>("e:feature").first;
    t.own.report = SMI::trapezium_drawing(t.own.result, unbounded(fmap));
    measure_feature_case(other, t.own);
    Feature_case main_set;
    main_set.result = t.own.result;
    measure_feature_case(r.fm, main_set);
    t.on_main = main_set.feature_dihedral;
    t.on_main_over_1 = main_set.feature_edges_over_1;
    r.thresholds.push_back(std::move(t));
  }
  return r;
}

// ---------------------------------------------------------------------------
// Experiment 2: step control

// Every vertex that is not on the border moved by `fraction` of its shortest
// edge in a random direction of its tangent plane (the plane of its vertex
// normal), then put back on the input at the closest point (AABB tree over the
// input faces).
Mesh degrade_tangentially(const Mesh& input, double fraction, std::uint64_t seed)
{
  Mesh out = input;
  const Closest_point closest(input);
  const std::vector<double> shortest = shortest_edges(input);
  SMI::Portable_random random(seed);
  for(vertex_descriptor v : vertices(input))
  {
    if(CGAL::is_border(v, input) || halfedge(v, input) == Mesh::null_halfedge()) continue;
    const Vector n = unit(PMP::compute_vertex_normal(v, input));
    const Vector axis = std::abs(n.x()) < 0.6 ? Vector(1, 0, 0) : Vector(0, 1, 0);
    const Vector t1 = unit(CGAL::cross_product(n, axis)), t2 = CGAL::cross_product(n, t1);
    const double angle = random.uniform(0, 2 * pi);
    const Vector d = std::cos(angle) * t1 + std::sin(angle) * t2;
    out.point(v) = closest(input.point(v) + fraction * shortest[v.idx()] * d);
  }
  return out;
}

struct Step_run
{
  unsigned int halvings = 0;
  SMI::Improvement_report report;
  SMI::Quality_statistics after;
  double seconds = 0;
};

struct Step_results
{
  std::string name;
  std::size_t vertices = 0, faces = 0;
  SMI::Quality_statistics before;
  std::vector<Step_run> runs;
};

Step_results run_step_control(const std::string& name, const Mesh& start)
{
  Step_results s;
  s.name = name;
  s.vertices = num_vertices(start);
  s.faces = num_faces(start);
  s.before = SMI::quality_statistics(start);
  for(unsigned int h : {0u, 2u, 4u})
  {
    Step_run r;
    r.halvings = h;
    Mesh m = start;
    const auto t = std::chrono::steady_clock::now();
    r.report = SMI::trapezium_drawing(m, SMI::parameters::step_halvings(h, CGAL::parameters::number_of_iterations(step_passes)));
    r.seconds = seconds_since(t);
    r.after = SMI::quality_statistics(m);
    s.runs.push_back(std::move(r));
  }
  return s;
}

double accepted_share(const SMI::Improvement_report& r, std::size_t pass)
{
  const double moved = double(r.moved_vertices_per_pass[pass]), rejected = double(r.rejected_moves_per_pass[pass]);
  return moved + rejected > 0 ? 100.0 * moved / (moved + rejected) : std::numeric_limits<double>::quiet_NaN();
}

// ---------------------------------------------------------------------------
// Experiment 3: untangling

// Every vertex moved by `fraction` of its shortest edge (in the input) in a
// random direction of space.
Mesh push_vertices(const Mesh& input, double fraction, std::uint64_t seed)
{
  Mesh out = input;
  const std::vector<double> shortest = shortest_edges(input);
  SMI::Portable_random random(seed);
  for(vertex_descriptor v : vertices(input))
    if(std::isfinite(shortest[v.idx()])) out.point(v) = input.point(v) + fraction * shortest[v.idx()] * random_direction(random);
  return out;
}

std::size_t inverted_along(const Mesh& m, const std::vector<Vector>& normal)
{
  std::size_t n = 0;
  for(face_descriptor f : faces(m))
  {
    const halfedge_descriptor h = halfedge(f, m);
    const double k = SMI::triangle_signed_quality(m.point(source(h, m)), m.point(target(h, m)),
                                                  m.point(target(next(h, m), m)), normal[f.idx()]);
    n += k < 0;
  }
  return n;
}

struct Untangle_results
{
  std::string name;
  double fraction = 0;
  std::uint64_t seed = 0;
  // index p: after p passes (p = 0: the pushed mesh)
  std::vector<std::size_t> inverted_by_callback;  // measured on the mesh inside the callback of one 10-pass call
  std::vector<std::size_t> inverted_fresh;        // one call with number_of_iterations(p) on a fresh copy
  std::vector<std::size_t> inverted_input_normals; // the same meshes, along the unpushed input's face normals
  std::vector<std::size_t> inverted_input_only;    // inverted along the input's normals, not along the references
  SMI::Improvement_report report;                 // of the 10-pass call
  std::size_t callback_calls = 0;
  bool ten_pass_call_equals_fresh = false;
  double seconds = 0;
};

Untangle_results run_untangling(const std::string& name, const Mesh& input, double fraction, std::uint64_t seed)
{
  Untangle_results u;
  u.name = name;
  u.fraction = fraction;
  u.seed = seed;
  const auto t = std::chrono::steady_clock::now();
  const Mesh start = push_vertices(input, fraction, seed);
  // The reference normals of the pushed mesh, before smoothing (those the smoother uses).
  const std::vector<Vector> reference = reference_normals(start);
  std::vector<Vector> input_normal(num_faces(input));
  for(face_descriptor f : faces(input)) input_normal[f.idx()] = PMP::compute_face_normal(f, input);

  // One call, measured from its callback after each pass.
  Mesh work = start;
  u.inverted_by_callback.push_back(inverted_along(work, reference));
  std::function<bool(double)> callback = [&](double progress) {
    ++u.callback_calls;
    const double tenths = progress * untangle_passes;
    if(std::abs(tenths - std::round(tenths)) < 1e-9 && std::round(tenths) >= 1)
      u.inverted_by_callback.push_back(inverted_along(work, reference));
    return true;
  };
  u.report = SMI::trapezium_drawing(work, CGAL::parameters::number_of_iterations(untangle_passes).callback(callback));

  // A fresh call for each number of passes.
  for(unsigned int p = 0; p <= untangle_passes; ++p)
  {
    Mesh m = start;
    if(p > 0) SMI::trapezium_drawing(m, CGAL::parameters::number_of_iterations(p));
    u.inverted_fresh.push_back(inverted_along(m, reference));
    u.inverted_input_normals.push_back(inverted_along(m, input_normal));
    std::size_t only = 0;
    for(face_descriptor f : faces(m))
    {
      const halfedge_descriptor h = halfedge(f, m);
      const Point &p = m.point(source(h, m)), &q = m.point(target(h, m)), &r = m.point(target(next(h, m), m));
      only += SMI::triangle_signed_quality(p, q, r, input_normal[f.idx()]) < 0 &&
              !(SMI::triangle_signed_quality(p, q, r, reference[f.idx()]) < 0);
    }
    u.inverted_input_only.push_back(only);
    if(p == untangle_passes)
    {
      u.ten_pass_call_equals_fresh = true;
      for(vertex_descriptor v : vertices(m)) u.ten_pass_call_equals_fresh &= m.point(v) == work.point(v);
    }
  }
  u.seconds = seconds_since(t);
  return u;
}

// ---------------------------------------------------------------------------
// RESULTS.md

std::string histogram_words(const SMI::Quality_statistics& q)
{
  return fixed(q.histogram_percent[4] + q.histogram_percent[5], 1) + " % of the faces at k >= 0.6";
}

int run(const std::string& data, const std::string& out, const std::string& command)
{
  const auto t_all = std::chrono::steady_clock::now();
  mkdir(out.c_str(), 0755);
  std::ostringstream md;
  md << "# Features, step control and untangling of Trapezium Drawing (issue 7)\n\n"
     << "Produced by `" << command << "` (driver `benchmark/features/feature_experiments.cpp`, Release build). "
     << "Every number below is measured by that run; the CSV files are in `out/features/`. "
     << "Meshes from Debian's `libcgal-demo` (`/usr/share/doc/libcgal-demo/data.tar.gz`, `data/meshes/`). "
     << "Quality `k` is the signed quality of the package (`SMI::quality_statistics()`: 1 for an equilateral "
     << "triangle, < 0 inverted); `h` is the mean edge length of the input. TD is "
     << "`SMI::trapezium_drawing()` with its defaults (quality check on, strict acceptance, no projection).\n\n";

  // ---- 1. Features
  std::cerr << "== 1. features\n";
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<Feature_results> feature_results;
  for(const std::string name : {"fandisk", "rotor_small", "couplingdown"})
  {
    feature_results.push_back(run_feature_mesh(name, data + "/" + name + ".off"));
    std::cerr << "   " << name << " done\n";
  }
  const double s1 = seconds_since(t1);

  Table meshes;
  meshes.header = {"mesh", "vertices", "faces", "border edges", "feature edges", "vertices off the curves (move freely)",
                   "curve vertices that slide", "ends (1 feature edge)", "corners (turn > 45)", "junctions (3+)"};
  Table summary;
  summary.header = {"mesh", "TD 5 passes", "feature dihedral change max (deg)", "mean (deg)",
                    "feature edges changed > 1 deg", "all-edge dihedral change max (deg)", "mean (deg)",
                    "relative deviation max", "mean"};
  for(const auto& h : quality_header) summary.header.push_back(h);
  summary.header.push_back("inverted along the input's reference normals");
  summary.header.push_back("moves");
  summary.header.push_back("largest move / h");
  for(const Feature_results& r : feature_results)
  {
    const Mesh& m = r.fm.mesh;
    meshes.add({r.fm.name, count(num_vertices(m)), count(num_faces(m)), count(border_edges(m)), count(r.fm.feature_edges),
                count(r.fm.role_count[0]), count(r.fm.role_count[2]), count(r.fm.role_count[1]),
                count(r.fm.role_count[3]), count(r.fm.role_count[4])});
    std::vector<std::string> row = {r.fm.name, "input", "", "", "", "", "", "", ""};
    for(const auto& c : quality_cells(r.before)) row.push_back(c);
    row.push_back(count(inverted_along(m, reference_normals(m))));
    row.push_back("");
    row.push_back("");
    summary.add(row);
    for(const Feature_case& c : r.cases)
    {
      row = {r.fm.name,
             c.name,
             fixed(c.feature_dihedral.max, 3),
             fixed(c.feature_dihedral.mean, 4),
             count(c.feature_edges_over_1),
             fixed(c.shape.dihedral_angle_degrees.max, 3),
             fixed(c.shape.dihedral_angle_degrees.mean, 4),
             sci(c.shape.relative_deviation.max),
             sci(c.shape.relative_deviation.mean)};
      for(const auto& q : quality_cells(c.quality)) row.push_back(q);
      row.push_back(count(c.inverted_along_input_reference));
      row.push_back(count(c.report.number_of_moves()));
      row.push_back(fixed(c.largest_move, 3));
      summary.add(row);
    }
  }
  meshes.write_csv(out + "/features_meshes.csv");
  summary.write_csv(out + "/features_summary.csv");

  Table attribution;
  attribution.header = {"mesh", "feature edges changed > 1 deg (features on, bound off)", "with 0 / 1 / 2 sliding ends",
                        "> 1 deg with only the ends moved", "> 1 deg with only the opposite corners moved",
                        "with an opposite corner on a curve", "main corner on a soft crease",
                        "main corner's face a sliver", "soft-crease edges in the mesh",
                        "self-check: max abs(own - SMI dihedral) (deg)"};
  for(const Feature_results& r : feature_results)
  {
    const Crease_attribution& a = r.attribution;
    attribution.add({r.fm.name, count(a.over_1),
                     count(a.ends_sliding[0]) + " / " + count(a.ends_sliding[1]) + " / " + count(a.ends_sliding[2]),
                     count(a.ends_over_1), count(a.opposite_over_1), count(a.opposite_on_curve),
                     count(a.corner_on_soft_crease), count(a.corner_face_is_sliver), count(a.soft_crease_edges),
                     sci(a.max_check)});
  }
  Table thresholds;
  thresholds.header = {"mesh", "detection angle (deg)", "feature edges", "change on its feature edges max (deg)",
                       "mean (deg)", "its edges > 1 deg", "change on the 60-degree feature edges max (deg)",
                       "mean (deg)", "60-degree edges > 1 deg", "vertices off the curves", "free vertices (with sliding)",
                       "moves", "largest move / h", "mean k", "inverted",
                       "relative deviation max"};
  for(const Feature_results& r : feature_results)
  {
    const Feature_case& on = r.cases[4];
    thresholds.add({r.fm.name, fixed(feature_angle_degrees, 0), count(r.fm.feature_edges), fixed(on.feature_dihedral.max, 3),
                    fixed(on.feature_dihedral.mean, 4), count(on.feature_edges_over_1), fixed(on.feature_dihedral.max, 3),
                    fixed(on.feature_dihedral.mean, 4), count(on.feature_edges_over_1), count(r.fm.role_count[0]),
                    count(on.report.number_of_free_vertices), count(on.report.number_of_moves()), fixed(on.largest_move, 3),
                    fixed(on.quality.mean_quality, 4),
                    count(on.quality.inverted_faces), sci(on.shape.relative_deviation.max)});
    for(const Threshold_run& t : r.thresholds)
      thresholds.add({r.fm.name, fixed(t.angle, 0), count(t.feature_edges), fixed(t.own.feature_dihedral.max, 3),
                      fixed(t.own.feature_dihedral.mean, 4), count(t.own.feature_edges_over_1), fixed(t.on_main.max, 3),
                      fixed(t.on_main.mean, 4), count(t.on_main_over_1), count(t.off_curves),
                      count(t.own.report.number_of_free_vertices),
                      count(t.own.report.number_of_moves()), fixed(t.own.largest_move, 3), fixed(t.own.quality.mean_quality, 4),
                      count(t.own.quality.inverted_faces), sci(t.own.shape.relative_deviation.max)});
  }
  thresholds.write_csv(out + "/features_thresholds.csv");
  attribution.write_csv(out + "/features_attribution.csv");
  for(const Feature_results& r : feature_results) r.attribution.worst.write_csv(out + "/features_worst_edges_" + r.fm.name + ".csv");

  md << "## 1. Feature edges on CAD meshes\n\n"
     << "Feature edges: `CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, " << fixed(feature_angle_degrees, 0)
     << ", edge_map)`, i.e. the edges whose faces' normals differ by more than " << fixed(feature_angle_degrees, 0)
     << " degrees. TD runs 5 passes (one call, `number_of_iterations(5)`) with the features given as "
     << "`edge_is_constrained_map` (with the package's default crease bound, `maximum_crease_change` = 1 degree: "
     << "a move that would change the angle between the two faces of a feature edge by more is not made) and "
     << "without them. Three diagnostic runs keep the features but turn the crease bound off "
     << "(`maximum_crease_change(HUGE_VAL)`), so that only sliding protects the creases: all vertices move, or "
     << "only some (the vertex range of `trapezium_drawing(vertices, mesh, np)`): only the curve vertices "
     << "(those on a feature edge; in effect only the sliding ones), or only the others. The dihedral change is "
     << "`|after - before|` of the signed dihedral angle of each edge (`SMI::internal::discrete_geometry`, "
     << "the per-edge values behind `SMI::shape_change()`; taken on the circle, so +179 to -179 degrees is a change "
     << "of 2), on the feature edges and on all edges; the "
     << "deviation is `shape_change().relative_deviation` (distance to the input surface over its bounding-box "
     << "diagonal). Time for the whole experiment: " << fixed(s1, 1) << " s.\n\n"
     << "How the engine treats the vertices (`internal/node_movement_engine.h`): a vertex on two feature edges "
     << "slides along the chord of its two curve neighbours unless the curve turns there by more than 45 "
     << "degrees; a vertex on one or on three or more feature edges stays; the others move freely.\n\n"
     << meshes.markdown() << "\n"
     << summary.markdown() << "\n";

  // Plain words.
  md << "What holds and what does not:\n\n";
  for(const Feature_results& r : feature_results)
  {
    const Feature_case& on = r.cases[0];
    const Feature_case& off = r.cases[1];
    const Feature_case& curve_only = r.cases[2];
    const Feature_case& others_only = r.cases[3];
    const Feature_case& no_bound = r.cases[4];
    md << "- **" << r.fm.name << "** (" << r.fm.feature_edges << " feature edges): with features the largest "
       << "change on a feature edge is " << fixed(on.feature_dihedral.max, 3) << " deg (mean "
       << fixed(on.feature_dihedral.mean, 4) << " deg, " << on.feature_edges_over_1 << " edges above 1 deg): the "
       << "< 1 degree target " << (on.feature_dihedral.max < 1.0 ? "**holds**" : "**fails**")
       << ". With features but without the crease bound: max " << fixed(no_bound.feature_dihedral.max, 3)
       << " deg (" << no_bound.feature_edges_over_1 << " edges above 1 deg, mean quality "
       << fixed(no_bound.quality.mean_quality, 4) << "). Without "
       << "features TD rounds the creases by up to " << fixed(off.feature_dihedral.max, 2) << " deg (mean "
       << fixed(off.feature_dihedral.mean, 3) << " deg, " << off.feature_edges_over_1 << " edges above 1 deg). "
       << "Only the curve vertices moving: max " << fixed(curve_only.feature_dihedral.max, 3)
       << " deg; only the non-curve vertices moving: max " << fixed(others_only.feature_dihedral.max, 3)
       << " deg. Mean quality " << fixed(r.before.mean_quality, 4) << " -> " << fixed(on.quality.mean_quality, 4)
       << " with features, " << fixed(off.quality.mean_quality, 4) << " without; inverted faces "
       << r.before.inverted_faces << " -> " << on.quality.inverted_faces << " / " << off.quality.inverted_faces
       << " as `quality_statistics()` counts them on the result (reference normals recomputed from the smoothed mesh), "
       << on.inverted_along_input_reference << " / " << off.inverted_along_input_reference
       << " along the reference normals of the input, the frame of the quality check.\n";
  }
  md << "\nWhere the creases that change without the crease bound come from (run with features, bound off; a "
     << "feature edge's dihedral angle "
     << "depends on its two end vertices and on the opposite corners of its two faces; each is recomputed with "
     << "only the ends, or only the opposite corners, at their new positions):\n\n"
     << attribution.markdown() << "\n";
  md << "The main corner of a feature edge is the opposite corner whose move alone changes its dihedral angle "
     << "most. A soft crease is a non-feature edge whose |dihedral| is at least " << fixed(soft_crease_degrees, 0)
     << " degrees (a crease the " << fixed(feature_angle_degrees, 0) << "-degree detection leaves out: "
     << "soft-crease edges in the mesh counts those below " << fixed(feature_angle_degrees, 0)
     << " degrees); a sliver is a face less than " << fixed(sliver_height, 2) << " h high across the feature edge. "
     << "The self-check compares this driver's dihedral angles with the package's.\n\n";
  for(const Feature_results& r : feature_results)
    if(r.attribution.worst.rows.size())
      md << "Largest crease changes on " << r.fm.name << " (features on, crease bound off; moves in units of h):\n\n"
         << r.attribution.worst.markdown() << "\n";
  md << "The same runs (features on, crease bound off) with the features detected at lower angles, so that softer "
     << "creases are "
     << "constrained too; the change is measured on the edges of each detection and on the 60-degree ones:\n\n"
     << thresholds.markdown() << "\n"
     << "Why sliding alone does not keep the creases (features on, crease bound off), which is what the crease "
     << "bound is for:\n\n";
  for(const Feature_results& r : feature_results)
  {
    const Crease_attribution& a = r.attribution;
    const Feature_case& on = r.cases[4];
    if(on.feature_dihedral.max < 1.0)
    {
      md << "- " << r.fm.name << ": sliding alone keeps every crease within 1 degree; nothing to explain.\n";
      continue;
    }
    md << "- **" << r.fm.name << "**: of the " << a.over_1 << " feature edges changed by more than 1 degree, "
       << a.opposite_over_1 << " still are when only the opposite corners of their faces move, " << a.ends_over_1
       << " when only their own end vertices move (" << a.ends_sliding[2] << " have two sliding ends, "
       << a.ends_sliding[1] << " one, " << a.ends_sliding[0] << " none). ";
    if(a.opposite_over_1 * 2 > a.over_1)
    {
      md << "So the creases bend mostly because free vertices next to them move (only the non-curve vertices moving: "
         << "max " << fixed(r.cases[3].feature_dihedral.max, 3) << " deg), ";
      if(r.cases[2].feature_dihedral.max < 1.0)
        md << "not because the curve vertices slide (only the curve vertices moving: max "
           << fixed(r.cases[2].feature_dihedral.max, 3) << " deg). ";
      else
        md << "though sliding alone changes some creases by more than 1 degree too (only the curve vertices moving: "
           << "max " << fixed(r.cases[2].feature_dihedral.max, 3) << " deg, " << r.cases[2].feature_edges_over_1
           << " edges above 1 deg). ";
    }
    else
      md << "So the sliding curve vertices themselves account for most of it (only the curve vertices moving: max "
         << fixed(r.cases[2].feature_dihedral.max, 3) << " deg). ";
    md << "For " << a.corner_on_soft_crease << " of them the main corner lies on a soft crease (the mesh has "
       << a.soft_crease_edges << " non-feature edges with |dihedral| between " << fixed(soft_crease_degrees, 0) << " and "
       << fixed(feature_angle_degrees, 0) << " degrees), and for " << a.corner_face_is_sliver
       << " its face is a sliver. ";
    if(a.corner_on_soft_crease * 2 > a.over_1)
      md << "These corners sit on creases the detection left out; TD moves them as free vertices and rounds those "
         << "creases as it rounds the detected ones without features (up to " << fixed(a.corner_normal_move_max, 3)
         << " h normal to the face they form with the feature edge), and that face turns by about "
         << "atan(normal move / face height), most where it is thin across the feature edge: see the last columns "
         << "of the table above. ";
    else
      md << "The main corners are on curved parts (largest non-feature dihedral at them " << fixed(a.corner_soft_max, 1)
         << " deg, below the " << fixed(soft_crease_degrees, 0) << "-degree soft-crease mark). TD moves them by up to "
         << fixed(a.corner_move_max, 3) << " h; where the surface bends, such a move has a component normal to the "
         << "face the corner forms with the feature edge (up to " << fixed(a.corner_normal_move_max, 3)
         << " h), and that face tilts by about atan(normal move / face height) (last column of the tables of largest "
         << "crease changes), which is the change of the crease. ";
    const Threshold_run* best = nullptr;
    for(const Threshold_run& t : r.thresholds)
      if(!best || t.on_main.max < best->on_main.max) best = &t;
    if(best)
      md << "Detecting at " << fixed(best->angle, 0) << " degrees instead (" << best->feature_edges << " feature edges) "
         << "gives a largest change of " << fixed(best->on_main.max, 3) << " deg on the 60-degree feature edges and "
         << fixed(best->own.feature_dihedral.max, 3) << " deg on its own: the target "
         << (best->own.feature_dihedral.max < 1.0 ? "then holds" : "still fails") << ", with "
         << best->off_curves << " vertices off the curves (" << r.fm.role_count[0] << " at 60 degrees), "
         << best->own.report.number_of_moves() << " moves, a largest vertex move of " << fixed(best->own.largest_move, 3)
         << " h (" << fixed(on.largest_move, 3) << " h at 60 degrees) and a mean quality of "
         << fixed(best->own.quality.mean_quality, 4) << " (input " << fixed(r.before.mean_quality, 4) << ", "
         << fixed(on.quality.mean_quality, 4) << " at 60 degrees).";
      if(best->own.feature_dihedral.max < 1.0 && best->own.quality.mean_quality - r.before.mean_quality < 0.001)
        md << " But TD then hardly moves and does not improve this mesh: the creases are kept because almost "
           << "nothing is left free to move, not because the free vertices move better.";
    md << "\n";
  }
  md << "\n";
  {
    bool corners_matter = false;
    for(const Feature_results& r : feature_results) corners_matter |= r.attribution.ends_over_1 * 2 > r.attribution.over_1;
    std::string per_mesh;
    for(std::size_t i = 0; i < feature_results.size(); ++i)
      per_mesh += (i ? (i + 1 == feature_results.size() ? " and " : ", ") : "") +
                  count(feature_results[i].attribution.ends_over_1) + " on " + feature_results[i].fm.name;
    md << (corners_matter ? "On some mesh the end vertices of the feature edges (sliding or corners) cause most of the change: "
                          : "Corners, ends and junctions of the curves do not move, and the ends of the feature edges are "
                            "not the main cause: ")
       << "of the feature edges that changed by more than 1 degree, moving only their two end vertices still "
       << "changes by more than 1 degree " << per_mesh << ".\n\n";
  }

  // ---- 2. Step control
  std::cerr << "== 2. step control\n";
  const auto t2 = std::chrono::steady_clock::now();
  const Mesh mannequin = read_mesh(data + "/mannequin-devil.off");
  std::vector<Step_results> step_results;
  step_results.push_back(run_step_control("mannequin-devil", mannequin));
  step_results.push_back(run_step_control("mannequin-devil degraded", degrade_tangentially(mannequin, 0.5, 7)));
  {
    Mesh grid;
    SMI::make_height_field_grid(64, SMI::cubic_surface_height, 0.45, 1, grid);
    step_results.push_back(run_step_control("cubic grid 64, jitter 0.45", grid));
  }
  const double s2 = seconds_since(t2);
  Table steps;
  steps.header = {"mesh", "step_halvings"};
  for(unsigned int p = 1; p <= step_passes; ++p) steps.header.push_back("accepted % pass " + std::to_string(p));
  steps.header.push_back("moves");
  steps.header.push_back("moves_after_step_halving");
  for(const auto& h : quality_header) steps.header.push_back(h);
  Table per_pass;
  per_pass.header = {"mesh", "step_halvings", "pass", "moved", "rejected", "accepted_percent"};
  for(const Step_results& s : step_results)
  {
    std::vector<std::string> row = {s.name, "input"};
    for(unsigned int p = 0; p < step_passes + 2; ++p) row.push_back("");
    for(const auto& q : quality_cells(s.before)) row.push_back(q);
    steps.add(row);
    for(const Step_run& r : s.runs)
    {
      row = {s.name, std::to_string(r.halvings)};
      for(std::size_t p = 0; p < step_passes; ++p)
      {
        row.push_back(p < r.report.number_of_passes() ? fixed(accepted_share(r.report, p), 1) : "-");
        if(p < r.report.number_of_passes())
          per_pass.add({s.name, std::to_string(r.halvings), std::to_string(p + 1), count(r.report.moved_vertices_per_pass[p]),
                        count(r.report.rejected_moves_per_pass[p]), fixed(accepted_share(r.report, p), 2)});
      }
      row.push_back(count(r.report.number_of_moves()));
      row.push_back(count(r.report.moves_after_step_halving));
      for(const auto& q : quality_cells(r.after)) row.push_back(q);
      steps.add(row);
    }
  }
  steps.write_csv(out + "/step_control.csv");
  per_pass.write_csv(out + "/step_control_per_pass.csv");
  md << "## 2. Step control\n\n"
     << "TD, 5 passes (one call), with `SMI::parameters::step_halvings(n, CGAL::parameters::number_of_iterations(5))`, "
     << "n = 0, 2, 4: a refused candidate is retried at 1/2, 1/4, ... of its step, n times at most. Accepted share "
     << "of a pass = moved / (moved + rejected) from the `Improvement_report`. Meshes: mannequin-devil.off as is "
     << "(" << step_results[0].vertices << " vertices, " << step_results[0].faces << " faces); degraded (every "
     << "vertex moved by 0.5 of its shortest edge in a random tangent direction, seed 7, and put back on the input "
     << "at its closest point, CGAL AABB tree over the input faces); and "
     << "`SMI::make_height_field_grid(64, SMI::cubic_surface_height, 0.45, 1, mesh)` (" << step_results[2].vertices
     << " vertices, " << step_results[2].faces << " faces). Time: " << fixed(s2, 1) << " s.\n\n"
     << steps.markdown() << "\n"
     << "What holds and what does not:\n\n";
  for(const Step_results& s : step_results)
  {
    const Step_run& a = s.runs[0];
    const Step_run& c = s.runs[2];
    md << "- **" << s.name << "**: accepted share in pass 1 " << fixed(accepted_share(a.report, 0), 1) << " % with 0 "
       << "halvings, " << fixed(accepted_share(s.runs[1].report, 0), 1) << " % with 2, "
       << fixed(accepted_share(c.report, 0), 1) << " % with 4; " << c.report.moves_after_step_halving << " moves kept "
       << "at a shortened step with 4 halvings (" << s.runs[1].report.moves_after_step_halving << " with 2). Mean "
       << "quality after 5 passes " << fixed(a.after.mean_quality, 4) << " / " << fixed(s.runs[1].after.mean_quality, 4)
       << " / " << fixed(c.after.mean_quality, 4) << ", min " << fixed(a.after.min_quality, 3) << " / "
       << fixed(s.runs[1].after.min_quality, 3) << " / " << fixed(c.after.min_quality, 3) << ", inverted "
       << a.after.inverted_faces << " / " << s.runs[1].after.inverted_faces << " / " << c.after.inverted_faces << " (input "
       << s.before.inverted_faces << "); " << histogram_words(a.after) << " / " << histogram_words(s.runs[1].after)
       << " / " << histogram_words(c.after) << ".\n";
  }
  {
    double share_gain_min = HUGE_VAL, share_gain_max = -HUGE_VAL, mean_change = 0;
    bool share_up_everywhere = true, inverted_monotone = true;
    for(const Step_results& s : step_results)
    {
      for(std::size_t p = 0; p < step_passes; ++p)
      {
        const double g = accepted_share(s.runs[2].report, p) - accepted_share(s.runs[0].report, p);
        share_gain_min = (std::min)(share_gain_min, g);
        share_gain_max = (std::max)(share_gain_max, g);
        share_up_everywhere &= accepted_share(s.runs[1].report, p) >= accepted_share(s.runs[0].report, p) &&
                               accepted_share(s.runs[2].report, p) >= accepted_share(s.runs[1].report, p);
      }
      mean_change = (std::max)(mean_change, std::abs(s.runs[2].after.mean_quality - s.runs[0].after.mean_quality));
      inverted_monotone &= s.runs[1].after.inverted_faces <= s.runs[0].after.inverted_faces &&
                           s.runs[2].after.inverted_faces <= s.runs[1].after.inverted_faces;
    }
    md << "\nIn every pass of every mesh the accepted share " << (share_up_everywhere ? "rises" : "does **not** always rise")
       << " from 0 to 2 to 4 halvings (4 against 0: +" << fixed(share_gain_min, 1) << " to +" << fixed(share_gain_max, 1)
       << " points). The final mean quality changes by at most " << fixed(mean_change, 4)
       << " between 0 and 4 halvings: the extra moves are short and add little quality. The inverted count "
       << (inverted_monotone ? "falls or stays with more halvings on every mesh."
                             : "does **not** fall steadily with more halvings on every mesh (see the table).")
       << "\n\n";
  }

  // ---- 3. Untangling
  std::cerr << "== 3. untangling\n";
  const auto t3 = std::chrono::steady_clock::now();
  const Mesh elephant = read_mesh(data + "/elephant.off");
  std::vector<Untangle_results> untangle;
  untangle.push_back(run_untangling("elephant", elephant, 0.5, 11));
  untangle.push_back(run_untangling("elephant", elephant, 0.7, 12));
  untangle.push_back(run_untangling("mannequin-devil", mannequin, 0.5, 13));
  untangle.push_back(run_untangling("mannequin-devil", mannequin, 0.7, 14));
  const double s3 = seconds_since(t3);
  Table inverted;
  inverted.header = {"passes"};
  for(const Untangle_results& u : untangle)
    inverted.header.push_back(u.name + " " + fixed(u.fraction, 1) + " (" + count(num_faces(u.name == "elephant" ? elephant : mannequin)) + " faces)");
  Table inverted_input = inverted, inverted_callback = inverted;
  Table untangle_csv;
  untangle_csv.header = {"mesh", "push", "seed", "passes", "inverted_reference_fresh_call", "inverted_reference_in_callback",
                         "inverted_input_normals", "inverted_input_normals_only", "moved_in_pass", "rejected_in_pass"};
  for(unsigned int p = 0; p <= untangle_passes; ++p)
  {
    std::vector<std::string> a = {std::to_string(p)}, b = a, c = a;
    for(const Untangle_results& u : untangle)
    {
      a.push_back(count(u.inverted_fresh[p]));
      b.push_back(count(u.inverted_input_normals[p]));
      c.push_back(p < u.inverted_by_callback.size() ? count(u.inverted_by_callback[p]) : "-");
      untangle_csv.add({u.name, fixed(u.fraction, 1), std::to_string(u.seed), std::to_string(p), count(u.inverted_fresh[p]),
                        p < u.inverted_by_callback.size() ? count(u.inverted_by_callback[p]) : "",
                        count(u.inverted_input_normals[p]), count(u.inverted_input_only[p]),
                        p > 0 && p <= u.report.number_of_passes() ? count(u.report.moved_vertices_per_pass[p - 1]) : "",
                        p > 0 && p <= u.report.number_of_passes() ? count(u.report.rejected_moves_per_pass[p - 1]) : ""});
    }
    inverted.add(a);
    inverted_input.add(b);
    inverted_callback.add(c);
  }
  untangle_csv.write_csv(out + "/untangling.csv");
  md << "## 3. Untangling\n\n"
     << "Every vertex of elephant.off and mannequin-devil.off moved by 0.5 or 0.7 of its shortest edge in a random "
     << "direction of space (uniform on the sphere; seeds 11, 12, 13, 14 in the order of the columns), which pushes "
     << "many vertices past their neighbours. Inverted faces: `SMI::triangle_signed_quality(p, q, r, n_f) < 0` "
     << "with `n_f` from `SMI::reference_face_normals()` of the pushed mesh, computed once before smoothing (the "
     << "normals the smoother's quality check uses). TD with its defaults, 10 passes. Time: " << fixed(s3, 1)
     << " s.\n\n";
  bool callback_stale = true, all_equal = true;
  for(const Untangle_results& u : untangle)
  {
    for(std::size_t p = 1; p < u.inverted_by_callback.size(); ++p)
      callback_stale &= u.inverted_by_callback[p] == u.inverted_by_callback[0];
    all_equal &= u.ten_pass_call_equals_fresh;
  }
  md << "Measuring from the `callback` of one `number_of_iterations(10)` call (recorded at progress 0.1, 0.2, ..., "
     << "1.0) gives:\n\n"
     << inverted_callback.markdown() << "\n";
  if(callback_stale)
    md << "These numbers never change: the engine moves the vertices on an internal copy of the positions and "
       << "writes them back to the mesh only when the call returns, so inside the callback the mesh still holds "
       << "the pushed positions. The callback can follow progress and stop the call, not measure the mesh between "
       << "passes. The per-pass numbers below are therefore taken from one fresh call with "
       << "`number_of_iterations(p)` for each p on a copy of the pushed mesh; the engine is deterministic and its "
       << "reference normals come from the start mesh, so this is the state after pass p of the 10-pass call "
       << "(checked at p = 10: the 10-pass call and the fresh 10-pass call give "
       << (all_equal ? "bit-identical" : "**different**") << " positions).\n\n";
  else
    md << "The callback sees the mesh change between passes; the fresh calls below agree "
       << (all_equal ? "(bit-identical at p = 10)" : "(**not** bit-identical at p = 10)") << ".\n\n";
  md << "Inverted faces along the reference normals of the pushed mesh, after p passes:\n\n"
     << inverted.markdown() << "\n"
     << "The same meshes measured along the face normals of the unpushed input (whether a face faces the way the "
     << "original surface does):\n\n"
     << inverted_input.markdown() << "\n"
     << "Moved / refused vertices per pass of the 10-pass call:\n\n";
  Table moves;
  moves.header = {"pass"};
  for(const Untangle_results& u : untangle) moves.header.push_back(u.name + " " + fixed(u.fraction, 1));
  for(unsigned int p = 0; p < untangle_passes; ++p)
  {
    std::vector<std::string> row = {std::to_string(p + 1)};
    for(const Untangle_results& u : untangle)
      row.push_back(p < u.report.number_of_passes() ? count(u.report.moved_vertices_per_pass[p]) + " / " +
                                                        count(u.report.rejected_moves_per_pass[p])
                                                    : "-");
    moves.add(row);
  }
  md << moves.markdown() << "\n"
     << "What holds and what does not:\n\n";
  for(const Untangle_results& u : untangle)
  {
    const std::size_t first = u.inverted_fresh.front(), last = u.inverted_fresh.back();
    std::size_t never_up = 1;
    for(std::size_t p = 1; p < u.inverted_fresh.size(); ++p) never_up &= u.inverted_fresh[p] <= u.inverted_fresh[p - 1];
    md << "- **" << u.name << ", push " << fixed(u.fraction, 1) << "**: " << first << " -> " << last
       << " inverted faces along the reference normals after 10 passes ("
       << (first ? fixed(100.0 * double(first - std::min(first, last)) / double(first), 1) : std::string("0"))
       << " % untangled" << (last == 0 ? ", none left" : "") << "); the count "
       << (never_up ? "never rises from one pass to the next" : "**rises** in some pass") << ". Along the input's "
       << "normals: " << u.inverted_input_normals.front() << " -> " << u.inverted_input_normals.back();
    const auto lowest = std::min_element(u.inverted_input_normals.begin(), u.inverted_input_normals.end());
    if(*lowest < u.inverted_input_normals.back())
      md << " (lowest " << *lowest << " after " << (lowest - u.inverted_input_normals.begin()) << " passes, then rising)";
    md << "; of those, " << u.inverted_input_only.front() << " before and " << u.inverted_input_only.back()
       << " after are not inverted along the reference normals.\n";
  }
  bool input_count_rises = false;
  for(const Untangle_results& u : untangle)
    for(std::size_t p = 1; p < u.inverted_input_normals.size(); ++p)
      input_count_rises |= u.inverted_input_normals[p] > u.inverted_input_normals[p - 1];
  md << "\nThe quality check works in the frame of the reference normals of its own input, the pushed mesh. A "
     << "pushed face that passes `reference_face_normals()`'s soundness test (quality at least 0.01 along its "
     << "own normal, normal not against its neighbours') gets its own pushed normal as reference, even when it "
     << "faces against the original surface: it reads as positive, and nothing asks TD to turn it back. Those are "
     << "the faces inverted along the input's normals but not along the references (last figures of each line "
     << "above); they are what remains, beyond the inverted count of the smoother's own frame.";
  if(input_count_rises)
    md << " Along the input's normals the count also rises in some passes (see the table), so there TD turned "
       << "more faces against the original surface than it turned back, while the count in its own frame kept falling.";
  md << "\n\n";
  const double total = seconds_since(t_all);
  md << "Total run time of the driver: " << fixed(total, 1) << " s (" << fixed(s1, 1) << " + " << fixed(s2, 1) << " + "
     << fixed(s3, 1) << ").\n";

  std::ofstream results(out + "/RESULTS.md");
  results << md.str();
  std::cerr << "== done in " << fixed(total, 1) << " s: " << out << "/RESULTS.md\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  std::string data, out, command = "scripts/features.sh";
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try
    {
      if(a == "--data")
        data = value();
      else if(a == "--out")
        out = value();
      else if(a == "--command")
        command = value();
      else
        throw std::invalid_argument("unknown option " + a);
    }
    catch(const std::exception& e)
    {
      std::cerr << "feature_experiments: " << e.what() << "\n";
      return 2;
    }
  }
  if(data.empty() || out.empty())
  {
    std::cerr << "usage: feature_experiments --data DIR --out DIR [--command TEXT]\n";
    return 2;
  }
  try
  {
    return run(data, out, command);
  }
  catch(const std::exception& e)
  {
    std::cerr << "feature_experiments: " << e.what() << "\n";
    return 1;
  }
}
