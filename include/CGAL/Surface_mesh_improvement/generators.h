// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_GENERATORS_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_GENERATORS_H

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_improvement {

/*!
 * \ingroup PkgSurfaceMeshImprovementGenerators
 * A small, portable pseudo-random generator (SplitMix64), so that generated
 * meshes are the same on every platform and standard library.
 */
class Portable_random
{
public:
  explicit Portable_random(std::uint64_t seed) : state_(seed) {}
  /// next 64 random bits
  std::uint64_t next()
  {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// uniform in `[lo, hi)`
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1.0p-53; }

private:
  std::uint64_t state_;
};

namespace internal {

template <typename PolygonMesh, typename VertexRange>
void add_face_or_throw(const VertexRange& corners, PolygonMesh& pmesh)
{
  if(Euler::add_face(corners, pmesh) == boost::graph_traits<PolygonMesh>::null_face())
    throw std::logic_error("Surface_mesh_improvement generator: a face could not be added");
}

// The jittered, lifted grid vertices of `make_height_field_grid()`, row by row.
template <typename PolygonMesh>
std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>
add_height_field_grid_vertices(std::size_t n, const std::function<double(double, double)>& height, double jitter,
                               std::uint64_t seed, PolygonMesh& pmesh)
{
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  using Point = typename boost::property_traits<typename boost::property_map<PolygonMesh, vertex_point_t>::type>::value_type;
  if(n < 1) throw std::invalid_argument("height field grid: n must be at least 1");
  auto vpm = get(vertex_point, pmesh);
  Portable_random random(seed);
  const double step = 2.0 / double(n);
  std::vector<vertex_descriptor> grid;
  grid.reserve((n + 1) * (n + 1));
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i)
    {
      double x = -1.0 + step * double(i), y = -1.0 + step * double(j);
      if(i > 0 && i < n && j > 0 && j < n)
      {
        x += jitter * step * random.uniform(-1, 1);
        y += jitter * step * random.uniform(-1, 1);
      }
      grid.push_back(add_vertex(pmesh));
      put(vpm, grid.back(), Point(x, y, height(x, y)));
    }
  return grid;
}

} // namespace internal

/*!
 * \ingroup PkgSurfaceMeshImprovementGenerators
 * How `make_height_field_grid()` fills a grid cell.
 */
enum class Grid_cells
{
  TRIANGLES, ///< two triangles, split along diagonals of alternating direction
  QUADS      ///< one quadrilateral
};

/*!
 * \ingroup PkgSurfaceMeshImprovementGenerators
 * adds to `pmesh` (normally empty) an `n x n` grid of the square `[-1, 1]^2`
 * lifted onto the height field `z = height(x, y)`. Every interior grid vertex
 * is first moved in the plane by a uniform random offset of up to `jitter`
 * times the grid step in x and in y (the border stays straight), then lifted,
 * so every vertex lies exactly on the surface. Faces are counter-clockwise seen
 * from `+z`; vertices are added row by row from `(-1, -1)`.
 *
 * With `height` returning `4x^3 + 6y^3` this is the cubic surface of the
 * paper's Tables 7 and 8. With `jitter < 0.25` no face is inverted; larger
 * values fold some of them.
 *
 * @tparam PolygonMesh a model of `MutableFaceGraph` with an internal point property map
 *
 * @throws std::invalid_argument when `n` is 0
 * @throws std::logic_error when `pmesh` refuses a face (not expected: the faces use only the vertices just added)
 */
template <typename PolygonMesh>
void make_height_field_grid(std::size_t n, const std::function<double(double, double)>& height, double jitter,
                            std::uint64_t seed, PolygonMesh& pmesh, Grid_cells cells = Grid_cells::TRIANGLES)
{
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  const auto grid = internal::add_height_field_grid_vertices(n, height, jitter, seed, pmesh);
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      const vertex_descriptor a = grid[j * (n + 1) + i], b = grid[j * (n + 1) + i + 1],
                              c = grid[(j + 1) * (n + 1) + i + 1], d = grid[(j + 1) * (n + 1) + i];
      if(cells == Grid_cells::QUADS)
        internal::add_face_or_throw(std::vector<vertex_descriptor>{a, b, c, d}, pmesh);
      else if((i + j) % 2 == 0)
      {
        internal::add_face_or_throw(std::vector<vertex_descriptor>{a, b, c}, pmesh);
        internal::add_face_or_throw(std::vector<vertex_descriptor>{a, c, d}, pmesh);
      }
      else
      {
        internal::add_face_or_throw(std::vector<vertex_descriptor>{a, b, d}, pmesh);
        internal::add_face_or_throw(std::vector<vertex_descriptor>{b, c, d}, pmesh);
      }
    }
}

/*!
 * \ingroup PkgSurfaceMeshImprovementGenerators
 * the cubic surface `z = 4x^3 + 6y^3` of the paper's Section 5.2.
 */
inline double cubic_surface_height(double x, double y) { return 4.0 * x * x * x + 6.0 * y * y * y; }

/*!
 * \ingroup PkgSurfaceMeshImprovementGenerators
 * adds to `pmesh` (normally empty) a closed triangle mesh of the sphere of
 * radius `radius` centred at the origin: an icosahedron split `levels` times
 * (each triangle into four, new points pushed onto the sphere), then every
 * vertex moved tangentially and put back on the sphere. The move is the
 * tangential part of a random vector uniform in `[-1, 1]^3`, times `jitter`
 * times `1.1 / 2^levels` (about the mean edge length of the unit sphere's
 * mesh; the move is made on the unit sphere, before the scaling by `radius`),
 * so its length is at most `sqrt(3)` times `jitter` times that. All vertices lie on
 * the sphere to rounding; faces are oriented outwards as in the unjittered mesh (a large
 * jitter can fold some of them). The mesh is closed. `levels = 3` gives 642 vertices.
 */
template <typename PolygonMesh>
void make_jittered_sphere(std::size_t levels, double radius, double jitter, std::uint64_t seed,
                          PolygonMesh& pmesh)
{
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  using Point = typename boost::property_traits<typename boost::property_map<PolygonMesh, vertex_point_t>::type>::value_type;
  using P = std::array<double, 3>;
  auto unit = [](const P& p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return P{p[0] / l, p[1] / l, p[2] / l};
  };
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<P> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for(P& p : points) p = unit(p);
  std::vector<std::array<std::size_t, 3>> triangles = {
    {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
    {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for(std::size_t level = 0; level < levels; ++level)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoint_of;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint_of.find(key);
      if(it != midpoint_of.end()) return it->second;
      points.push_back(unit(P{points[a][0] + points[b][0], points[a][1] + points[b][1], points[a][2] + points[b][2]}));
      midpoint_of.emplace(key, points.size() - 1);
      return points.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> finer;
    for(const auto& tri : triangles)
    {
      const std::size_t ab = midpoint(tri[0], tri[1]), bc = midpoint(tri[1], tri[2]), ca = midpoint(tri[2], tri[0]);
      finer.push_back({tri[0], ab, ca});
      finer.push_back({ab, tri[1], bc});
      finer.push_back({ca, bc, tri[2]});
      finer.push_back({ab, bc, ca});
    }
    triangles.swap(finer);
  }
  // Orient every triangle outwards now, while the lattice is regular: after
  // the jitter a triangle may be folded, and would then look inward.
  for(auto& tri : triangles)
  {
    const P &a = points[tri[0]], &b = points[tri[1]], &c = points[tri[2]];
    const P u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const P n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    if(n[0] * (a[0] + b[0] + c[0]) + n[1] * (a[1] + b[1] + c[1]) + n[2] * (a[2] + b[2] + c[2]) < 0)
      std::swap(tri[1], tri[2]);
  }
  // Tangential jitter, then back on the sphere.
  Portable_random random(seed);
  const double edge = 1.1 / double(std::size_t(1) << levels); // about the mean edge on the unit sphere
  for(P& p : points)
  {
    const P d{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
    const double along = d[0] * p[0] + d[1] * p[1] + d[2] * p[2];
    p = unit(P{p[0] + jitter * edge * (d[0] - along * p[0]), p[1] + jitter * edge * (d[1] - along * p[1]),
               p[2] + jitter * edge * (d[2] - along * p[2])});
  }
  auto vpm = get(vertex_point, pmesh);
  std::vector<vertex_descriptor> vs;
  for(const P& p : points)
  {
    vs.push_back(add_vertex(pmesh));
    put(vpm, vs.back(), Point(radius * p[0], radius * p[1], radius * p[2]));
  }
  for(const auto& tri : triangles)
    internal::add_face_or_throw(std::vector<vertex_descriptor>{vs[tri[0]], vs[tri[1]], vs[tri[2]]}, pmesh);
}

} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_GENERATORS_H
