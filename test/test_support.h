// Helpers shared by the test files: kernels, small meshes, measurements.
#ifndef SMI_TEST_SUPPORT_H
#define SMI_TEST_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_improvement/generators.h>
#include <CGAL/Surface_mesh_improvement/internal/node_movement_engine.h>
#include <CGAL/Surface_mesh_improvement/signed_quality.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace smi_test {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Epick::Point_3;
using Vector = Epick::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using vertex_descriptor = Mesh::Vertex_index;
using face_descriptor = Mesh::Face_index;

// Reference normals of a mesh, as the smoothers compute them at the start of a call.
template <class PolygonMesh>
std::map<typename boost::graph_traits<PolygonMesh>::face_descriptor, Vector> reference_normals(const PolygonMesh& m)
{
  std::map<typename boost::graph_traits<PolygonMesh>::face_descriptor, Vector> normals;
  CGAL::Surface_mesh_improvement::reference_face_normals(m, boost::make_assoc_property_map(normals));
  return normals;
}

struct Quality_summary
{
  double min = std::numeric_limits<double>::infinity();
  double mean = 0;
  std::size_t inverted = 0; // faces with k < 0
};

// Signed qualities measured along fixed references (those of the input), so
// that "inverted" means the same thing before and after a smoothing call.
template <class PolygonMesh, class Normals>
Quality_summary quality_along(const PolygonMesh& m, const Normals& normals)
{
  namespace SMI = CGAL::Surface_mesh_improvement;
  Quality_summary s;
  std::size_t n = 0;
  for(auto f : faces(m))
  {
    std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> c;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) c.push_back(v);
    const auto vpm = get(CGAL::vertex_point, m);
    const auto& nf = normals.at(f);
    const double k = c.size() == 3 ? SMI::triangle_signed_quality(get(vpm, c[0]), get(vpm, c[1]), get(vpm, c[2]), nf)
                                   : SMI::quad_signed_quality(get(vpm, c[0]), get(vpm, c[1]), get(vpm, c[2]),
                                                              get(vpm, c[3]), nf);
    s.min = std::min(s.min, k);
    s.mean += k;
    s.inverted += k < 0;
    ++n;
  }
  if(n) s.mean /= double(n);
  return s;
}

template <class PolygonMesh>
std::vector<typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type>
positions(const PolygonMesh& m)
{
  std::vector<typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type> p;
  for(auto v : vertices(m)) p.push_back(get(CGAL::vertex_point, m, v));
  return p;
}

// The face-vertex incidences, to check that connectivity is unchanged.
template <class PolygonMesh>
std::vector<std::vector<std::size_t>> connectivity(const PolygonMesh& m)
{
  std::map<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, std::size_t> id;
  for(auto v : vertices(m)) id.emplace(v, id.size());
  std::vector<std::vector<std::size_t>> faces_;
  for(auto f : faces(m))
  {
    faces_.emplace_back();
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) faces_.back().push_back(id[v]);
  }
  return faces_;
}

// A degraded copy of a mesh: each interior vertex pushed in a random direction
// by up to `amount` times its shortest incident edge (enough to fold some faces
// when above 0.5); border vertices stay.
inline void perturb(Mesh& m, double amount, std::uint64_t seed)
{
  CGAL::Surface_mesh_improvement::Portable_random random(seed);
  std::vector<Point> moved;
  for(auto v : vertices(m))
  {
    double shortest = std::numeric_limits<double>::infinity();
    for(auto w : CGAL::vertices_around_target(halfedge(v, m), m))
      shortest = std::min(shortest, std::sqrt(CGAL::squared_distance(m.point(v), m.point(w))));
    const Vector d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    moved.push_back(m.is_border(v) ? m.point(v) : m.point(v) + amount * shortest * d);
  }
  std::size_t i = 0;
  for(auto v : vertices(m)) m.point(v) = moved[i++];
}

// A tetrahedron on the points a, b, c, d (d above the plane of a, b, c seen
// counter-clockwise), its faces oriented outwards. Returns a, b, c, d.
inline std::array<vertex_descriptor, 4> add_tetrahedron(Mesh& m, const Point& pa, const Point& pb, const Point& pc,
                                                        const Point& pd)
{
  const vertex_descriptor a = m.add_vertex(pa), b = m.add_vertex(pb), c = m.add_vertex(pc), d = m.add_vertex(pd);
  m.add_face(a, c, b);
  m.add_face(a, b, d);
  m.add_face(b, c, d);
  m.add_face(c, a, d);
  return {a, b, c, d};
}

// A copy of `from` into a fresh Surface_mesh of `TargetPoint`s, its live
// vertices and faces added in the order of vertices() and faces(): the same
// numbering without the garbage of removed elements (copy_face_graph() and
// collect_garbage() may both reorder). Throws if a face cannot be added.
template <class TargetPoint, class Point_>
CGAL::Surface_mesh<TargetPoint> copy_in_order(const CGAL::Surface_mesh<Point_>& from)
{
  using Target = CGAL::Surface_mesh<TargetPoint>;
  Target to;
  std::map<typename CGAL::Surface_mesh<Point_>::Vertex_index, typename Target::Vertex_index> image;
  for(auto v : vertices(from))
    image[v] = to.add_vertex(TargetPoint(CGAL::to_double(from.point(v).x()), CGAL::to_double(from.point(v).y()),
                                         CGAL::to_double(from.point(v).z())));
  for(auto f : faces(from))
  {
    std::vector<typename Target::Vertex_index> corners;
    for(auto v : CGAL::vertices_around_face(halfedge(f, from), from)) corners.push_back(image[v]);
    if(to.add_face(corners) == Target::null_face()) throw std::logic_error("copy_in_order: a face was refused");
  }
  return to;
}

// Runs `call` on a copy of `start`, left in `after`, which must throw
// std::invalid_argument (a test failure otherwise); returns its message.
template <class Call>
std::string refusal_message(const Mesh& start, const Call& call, Mesh& after)
{
  after = start;
  try
  {
    call(after);
  }
  catch(const std::invalid_argument& e)
  {
    return e.what();
  }
  ADD_FAILURE() << "not refused";
  return std::string();
}

struct Recorded_decision
{
  vertex_descriptor v;
  CGAL::Surface_mesh_improvement::internal::Move_decision decision;
};

// Runs a position rule through the engine directly (quality check on, all
// interior vertices free), recording each decision of the check.
template <class Rule>
std::vector<Recorded_decision> run_checked(Mesh& m, const Rule& rule, std::size_t passes)
{
  namespace SMI = CGAL::Surface_mesh_improvement;
  std::vector<Recorded_decision> log;
  SMI::internal::Engine_settings settings;
  settings.number_of_iterations = passes;
  settings.use_safety_constraints = true;
  auto observer = [&](vertex_descriptor v, const SMI::internal::Move_decision& d) { log.push_back({v, d}); };
  SMI::internal::move_nodes(vertices(m), m, get(CGAL::vertex_point, m),
                            CGAL::Constant_property_map<vertex_descriptor, bool>(false),
                            CGAL::Constant_property_map<Mesh::Edge_index, bool>(false), get(CGAL::vertex_index, m),
                            get(CGAL::face_index, m), Epick(), rule, settings, observer);
  return log;
}

// An optional real mesh: the Debian libcgal-demo copy or ../shared/data.
// Returns false (the caller then skips) when the file is not there.
inline bool load_optional_mesh(const std::string& name, Mesh& m)
{
  for(const std::string dir : {std::string(SMI_CGAL_DEMO_MESHES), std::string(SMI_SHARED_DATA)})
  {
    const std::filesystem::path p = std::filesystem::path(dir) / name;
    if(std::filesystem::exists(p)) return CGAL::IO::read_polygon_mesh(p.string(), m) && !is_empty(m);
  }
  return false;
}

} // namespace smi_test

#endif
