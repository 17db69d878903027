// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_VEC3_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_VEC3_H

#include <CGAL/number_utils.h>

#include <cmath>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// The algorithms compute in double precision whatever the kernel: the quality
// measure needs square roots, and one arithmetic for every kernel makes
// `Simple_cartesian<double>` and `Epick` give bit-identical results.
struct Vec3
{
  double x = 0, y = 0, z = 0;

  Vec3() = default;
  Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}

  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  bool operator==(const Vec3& o) const { return x == o.x && y == o.y && z == o.z; }
  bool operator!=(const Vec3& o) const { return !(*this == o); }
};

// A unit vector kept for a whole call in single precision (the reference
// normals of the quality check: one per face, issue 6). It is read as a Vec3.
// Trivial, so that a Large_array of them grows unwritten (see
// Huge_page_allocator::construct()) where a loop writes every entry next:
// `Vec3f()` is still the zero vector, `Vec3f v;` is not.
struct Vec3f
{
  float x, y, z;

  Vec3f() = default;
  explicit Vec3f(const Vec3& v) : x(float(v.x)), y(float(v.y)), z(float(v.z)) {}
  operator Vec3() const { return {double(x), double(y), double(z)}; }
};

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline double squared_length(const Vec3& a) { return dot(a, a); }
inline double length(const Vec3& a) { return std::sqrt(dot(a, a)); }

inline bool is_finite(const Vec3& a)
{
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// Unit vector along `a`, or the null vector when `a` has no direction.
inline Vec3 normalized(const Vec3& a)
{
  const double l = length(a);
  return (l > 0 && std::isfinite(l)) ? a * (1.0 / l) : Vec3();
}

template <class Point_3>
Vec3 to_vec3(const Point_3& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

template <class Vector_3>
Vec3 vector_to_vec3(const Vector_3& v)
{
  return {CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())};
}

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_VEC3_H
