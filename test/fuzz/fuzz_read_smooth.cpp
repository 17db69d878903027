// libFuzzer target: bytes -> a mesh read by meshimprove's own reader
// (apps/meshimprove/mesh_io.h, the code behind every command of the tool) ->
// three passes of Trapezium Drawing -> the invariants of its quality check.
//
// The first byte chooses the format (its two low bits: 0 OFF, 1 OBJ, 2 PLY,
// 3 STL); the rest is the file. Input the reader refuses must be refused with a Cli_error of exit code
// 2 and a one-line message; anything else that escapes is a crash. Input it
// accepts is smoothed, and abort() is called when
//   - a face with positive signed quality before (along the input's reference
//     normals), above the flatness of rounding, has a non-positive one after,
//   - the smallest quality over all faces drops (strict acceptance: a move
//     raises the minimum of its star, and touches no other face),
//   - a coordinate is not finite, a vertex or face count changed, or a border
//     or isolated vertex moved,
//   - a mesh with faces other than triangles and quads around a free vertex
//     is not refused with std::invalid_argument, mesh untouched, as
//     trapezium_drawing() documents.
#include "mesh_io.h"

#include <CGAL/Surface_mesh_improvement/signed_quality.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace SMI = CGAL::Surface_mesh_improvement;
using meshimprove::Mesh;
using meshimprove::Point;

[[noreturn]] void violated(const char* what)
{
  std::fprintf(stderr, "fuzz_read_smooth: invariant violated: %s\n", what);
  std::abort();
}

// Signed quality of every face along `normals` (all triangles or quads).
std::vector<double> qualities(const Mesh& m, const Mesh::Property_map<Mesh::Face_index, meshimprove::Kernel::Vector_3>& normals)
{
  std::vector<double> q;
  std::vector<Point> c;
  for(Mesh::Face_index f : m.faces())
  {
    c.clear();
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) c.push_back(m.point(v));
    q.push_back(c.size() == 3 ? SMI::triangle_signed_quality(c[0], c[1], c[2], normals[f])
                              : SMI::quad_signed_quality(c[0], c[1], c[2], c[3], normals[f]));
  }
  return q;
}

// The smallest quality, NaN (of degenerate faces) left out.
double minimum(const std::vector<double>& q)
{
  double m = HUGE_VAL;
  for(double k : q)
    if(!std::isnan(k)) m = std::min(m, k);
  return m;
}

std::vector<Point> points_of(const Mesh& m)
{
  std::vector<Point> p;
  for(Mesh::Vertex_index v : m.vertices()) p.push_back(m.point(v));
  return p;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0) return 0;
  const meshimprove::Format formats[] = {meshimprove::Format::off, meshimprove::Format::obj, meshimprove::Format::ply,
                                         meshimprove::Format::stl};
  const meshimprove::Format format = formats[data[0] & 3];
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);

  Mesh mesh;
  try
  {
    const meshimprove::Polygon_soup soup = meshimprove::read_polygon_soup_from_bytes(bytes, format, "input");
    mesh = meshimprove::mesh_from_soup(soup, "input");
    if(mesh.number_of_vertices() != soup.points.size() || mesh.number_of_faces() != soup.polygons.size())
      violated("the mesh does not have the soup's vertices and faces");
  }
  catch(const meshimprove::Cli_error& e)
  {
    const std::string message = e.what();
    if(e.exit_code != meshimprove::exit_bad_input) violated("refused input with an exit code other than 2");
    if(message.empty() || message.find('\n') != std::string::npos) violated("the error message is not one line");
    return 0;
  }

  // The check needs triangles and quads around the free (interior) vertices
  // only; the signed quality exists for triangles and quads only.
  bool checkable = true, measurable = true;
  for(Mesh::Face_index f : mesh.faces())
  {
    const std::size_t d = mesh.degree(f);
    if(d == 3 || d == 4) continue;
    measurable = false;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      checkable = checkable && mesh.is_border(v);
  }
  const std::vector<Point> start = points_of(mesh);
  const std::size_t nv = mesh.number_of_vertices(), nf = mesh.number_of_faces();

  if(!checkable)
  {
    try
    {
      SMI::trapezium_drawing(mesh, CGAL::parameters::number_of_iterations(3));
    }
    catch(const std::invalid_argument&)
    {
      if(points_of(mesh) != start) violated("a refused mesh was modified");
      return 0;
    }
    violated("a face other than a triangle or a quad was accepted by the quality check");
  }

  auto normals = mesh.add_property_map<Mesh::Face_index, meshimprove::Kernel::Vector_3>("f:reference", CGAL::NULL_VECTOR).first;
  std::vector<double> before;
  if(measurable)
  {
    SMI::reference_face_normals(mesh, normals);
    before = qualities(mesh, normals);
  }

  SMI::trapezium_drawing(mesh, CGAL::parameters::number_of_iterations(3));

  if(mesh.number_of_vertices() != nv || mesh.number_of_faces() != nf) violated("the vertex or face count changed");
  if(measurable)
  {
    const std::vector<double> after = qualities(mesh, normals);
    // A face of the input whose quality is below the engine's margin
    // (positive_quality_margin, 1e-12) is flat to rounding: its sign depends
    // on the last bits of the reference normal, which the engine keeps in
    // single precision and this measure normalizes again in double. The
    // engine keeps such a face above its own quality in its frame, and this
    // frame can still read zero (seen: an input quad at 1.2e-19 moved to
    // 9.9e-19 by the engine, read 0 here; corpus obj_flat_quad_corner_in_the_input).
    // Every face above the margin must stay positive.
    for(std::size_t i = 0; i < before.size(); ++i)
      if(before[i] > SMI::internal::positive_quality_margin && !(after[i] > 0))
        violated("a face with positive quality became non-positive");
    if(minimum(after) < minimum(before)) violated("the smallest face quality dropped");
  }
  std::size_t i = 0;
  for(Mesh::Vertex_index v : mesh.vertices())
  {
    const Point& p = mesh.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) violated("a coordinate is not finite");
    if((mesh.is_border(v) || mesh.is_isolated(v)) && p != start[i]) violated("a border or isolated vertex moved");
    ++i;
  }
  return 0;
}
