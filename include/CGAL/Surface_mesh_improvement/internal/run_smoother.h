// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_RUN_SMOOTHER_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_RUN_SMOOTHER_H

#include <CGAL/Surface_mesh_improvement/Improvement_report.h>
#include <CGAL/Surface_mesh_improvement/internal/node_movement_engine.h>
#include <CGAL/Surface_mesh_improvement/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

// The last template parameter of the overloads f(vertices, pmesh, np) of the
// smoothers: see internal::is_named_parameters. (The reference manual, built
// with this macro empty, shows the signature a caller writes.)
#define CGAL_SMI_NOT_A_PACK(PolygonMesh)                                                                          \
  , typename = std::enable_if_t<!CGAL::Surface_mesh_improvement::internal::is_named_parameters<PolygonMesh>::value>

namespace CGAL {
namespace Surface_mesh_improvement {
namespace internal {

// Every point on a face must be finite: a NaN or an infinity went into the
// quality kernels as a quality of 0 (its neighbours then never moved, and no
// counter said why), and into the jet fits and the AABB trees of the bounds
// as a crash. Refused before anything moves; isolated vertices are no part of
// the surface and are not read. (x * 0 is 0 for a finite x and NaN otherwise,
// with no overflow: one test a point.)
template <class PolygonMesh, class VertexPointMap>
void check_finite_points(const PolygonMesh& pmesh, VertexPointMap vpm)
{
  std::size_t i = 0;
  for(auto v : vertices(pmesh))
  {
    if(halfedge(v, pmesh) != boost::graph_traits<PolygonMesh>::null_halfedge())
    {
      const Vec3 p = to_vec3(get(vpm, v));
      if(!(p.x * 0 + p.y * 0 + p.z * 0 == 0))
        throw std::invalid_argument("Surface_mesh_improvement: vertex " + std::to_string(i) +
                                    " (in the order of vertices(pmesh)) has a coordinate that is not finite");
    }
    ++i;
  }
}

// Whether `T` is a named-parameter pack. Every smoother has the overloads
// f(vertices, pmesh, np) and f(pmesh, np); with a pack held in a non-const
// variable, f(mesh, np) also matched the first (the mesh as the vertex range,
// the pack as the mesh) and the call was ambiguous. The first overload is
// left out for such a `PolygonMesh` (CGAL_SMI_NOT_A_PACK, above).
template <class T>
struct is_named_parameters : std::false_type
{
};
template <class T, class Tag, class Base>
struct is_named_parameters<CGAL::Named_function_parameters<T, Tag, Base>> : std::true_type
{
};

template <class PolygonMesh, class VertexPointMap>
double bounding_box_diagonal(const PolygonMesh& pmesh, VertexPointMap vpm)
{
  // Isolated vertices are no part of the surface (as in shape_change()).
  Vec3 lo(HUGE_VAL, HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
  for(auto v : vertices(pmesh))
  {
    if(halfedge(v, pmesh) == boost::graph_traits<PolygonMesh>::null_halfedge()) continue;
    const Vec3 p = to_vec3(get(vpm, v));
    lo = {(std::min)(lo.x, p.x), (std::min)(lo.y, p.y), (std::min)(lo.z, p.z)};
    hi = {(std::max)(hi.x, p.x), (std::max)(hi.y, p.y), (std::max)(hi.z, p.z)};
  }
  return lo.x <= hi.x ? length(hi - lo) : 0.;
}

// A count given as a named parameter, read in the caller's type: a negative
// `int` converted to an unsigned count became about 4e9 step halvings or 2^64
// passes, a call that never returned. Refuses a negative or fractional value,
// and one above `at_most`, naming the parameter.
template <class Count>
std::size_t checked_count(const Count& value, const char* name,
                          std::size_t at_most = (std::numeric_limits<std::size_t>::max)())
{
  static_assert(std::is_arithmetic<Count>::value, "Surface_mesh_improvement: a count must be a number");
  const auto refuse = [&](const char* why) {
    throw std::invalid_argument(std::string("Surface_mesh_improvement: ") + name + " must be " + why + ", not " +
                                std::to_string(value));
  };
  if constexpr(std::is_floating_point<Count>::value)
  {
    if(!(value >= 0 && value == std::floor(value))) refuse("a whole number of at least 0");
    if(!(value <= Count(at_most))) refuse(("at most " + std::to_string(at_most)).c_str());
  }
  else
  {
    if constexpr(std::is_signed<Count>::value)
      if(value < 0) refuse("at least 0");
    if(static_cast<std::uintmax_t>(value) > at_most) refuse(("at most " + std::to_string(at_most)).c_str());
  }
  return std::size_t(value);
}

// A refused step is halved at most this many times, and a kept one doubled at
// most this many times: 2^-64 of a step is below the resolution of a double
// coordinate, and 2^64 times a step is off any mesh.
constexpr std::size_t max_step_halvings = 64;
constexpr std::size_t max_step_extensions = 64;

// The counts every smoother reads (number_of_iterations, step_halvings,
// step_extensions), checked. TD with a projection reads them before its
// projections are prepared, so that a bad one costs no fit.
struct Checked_counts
{
  std::size_t passes = 1;
  unsigned int step_halvings = 0;
  unsigned int step_extensions = 0;
};

template <class NamedParameters>
Checked_counts checked_counts(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace smi_np = Surface_mesh_improvement::internal_np;
  Checked_counts c;
  c.passes = checked_count(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 1),
                           "number_of_iterations");
  c.step_halvings = static_cast<unsigned int>(checked_count(
    choose_parameter(get_parameter(np, smi_np::step_halvings_t()), 0u), "step_halvings", max_step_halvings));
  c.step_extensions = static_cast<unsigned int>(checked_count(
    choose_parameter(get_parameter(np, smi_np::step_extensions_t()), 0u), "step_extensions", max_step_extensions));
  return c;
}

// A point map that reads and writes through `base`. The engine gets it in
// place of the caller's point map when the caller chose a `geom_traits` other
// than the kernel of the points: being no Surface_mesh property map, it keeps
// the engine from working on a Surface_mesh's doubles in place (see
// Working_points), so that the moved points are written back with `put()`,
// each built by the caller's `Construct_point_3`. (`base` is mutable: some
// maps, CGAL's Cartesian_converter_property_map among them, take put() on a
// non-const map.)
template <class Base>
struct Point_map_through_traits
{
  using key_type = typename boost::property_traits<Base>::key_type;
  using value_type = typename boost::property_traits<Base>::value_type;
  using reference = value_type;
  using category = boost::read_write_property_map_tag;
  mutable Base base;

  friend value_type get(const Point_map_through_traits& m, const key_type& k) { return get(m.base, k); }
  friend void put(const Point_map_through_traits& m, const key_type& k, const value_type& p) { put(m.base, k, p); }
};

// Reads the named parameters every smoother shares and runs `rule` in the
// engine. `safety_by_default` is the default of `use_safety_constraints`:
// true for the quality-checked smoothers, false for the plain baselines.
// `ConcurrencyTag` follows CGAL: `Parallel_tag` (or `Parallel_if_available_tag`
// when TBB is linked) runs the tiles of each round on all TBB threads, with the same
// result as `Sequential_tag`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class VertexRange, class PolygonMesh, class PositionRule,
          class NamedParameters>
Improvement_report run_smoother(const VertexRange& vertex_range, PolygonMesh& pmesh, const PositionRule& rule,
                                const NamedParameters& np, bool safety_by_default)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  using GeomTraits = typename GetGeomTraits<PolygonMesh, NamedParameters>::type;

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(vertex_point, pmesh));
  const GeomTraits gt = choose_parameter<GeomTraits>(get_parameter(np, internal_np::geom_traits));
  using edge_descriptor = typename boost::graph_traits<PolygonMesh>::edge_descriptor;
  auto is_constrained = choose_parameter(get_parameter(np, internal_np::vertex_is_constrained),
                                         Constant_property_map<vertex_descriptor, bool>(false));
  auto is_feature = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                                     Constant_property_map<edge_descriptor, bool>(false));
  auto fim = CGAL::get_initialized_face_index_map(pmesh, np);
  auto vim = CGAL::get_initialized_vertex_index_map(pmesh, np);

  check_finite_points(pmesh, vpm);
  Engine_settings settings;
  const Checked_counts counts = checked_counts(np);
  settings.number_of_iterations = counts.passes;
  settings.use_safety_constraints =
    choose_parameter(get_parameter(np, internal_np::use_safety_constraints), safety_by_default);
  settings.callback = choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>());
  // (CGAL's Parallel_tag derives from Sequential_tag: test for the parallel one.)
#ifdef CGAL_LINKED_WITH_TBB
  settings.parallel = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#else
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag needs TBB: link with CGAL::TBB_support");
#endif

  namespace smi_np = Surface_mesh_improvement::internal_np;
  settings.acceptance = choose_parameter(get_parameter(np, smi_np::acceptance_rule_t()), Acceptance::STRICT);
  settings.step_halvings = counts.step_halvings;
  settings.maximum_deviation = choose_parameter(get_parameter(np, smi_np::maximum_deviation_t()), HUGE_VAL);
  const double relative = choose_parameter(get_parameter(np, smi_np::maximum_relative_deviation_t()), HUGE_VAL);
  if(relative < HUGE_VAL)
    settings.maximum_deviation = (std::min)(settings.maximum_deviation, relative * bounding_box_diagonal(pmesh, vpm));
  settings.maximum_normal_change_degrees =
    choose_parameter(get_parameter(np, smi_np::maximum_normal_change_t()), HUGE_VAL);
  settings.minimum_quality_gain = choose_parameter(get_parameter(np, smi_np::minimum_quality_gain_t()), -HUGE_VAL);
  settings.slide_border = choose_parameter(get_parameter(np, smi_np::slide_border_t()), false);
  settings.maximum_crease_change_degrees =
    choose_parameter(get_parameter(np, smi_np::maximum_crease_change_t()), 1.0);
  settings.centroid_fallback = choose_parameter(get_parameter(np, smi_np::centroid_fallback_t()), false);
  settings.step_extensions = counts.step_extensions;

  // A map that is only readable (a function_property_map, say) takes put() into
  // a temporary: the moves would be counted and lost.
  static_assert(std::is_convertible<typename boost::property_traits<decltype(vpm)>::category,
                                    boost::writable_property_map_tag>::value,
                "Surface_mesh_improvement: the vertex point map must be writable (a ReadWritePropertyMap)");
  static_assert(std::is_convertible<typename GeomTraits::Point_3,
                                    typename boost::property_traits<decltype(vpm)>::value_type>::value,
                "Surface_mesh_improvement: the Point_3 of geom_traits must be the value type of the vertex point map "
                "(the moved points are built with the traits)");
  using Kernel_of_the_points =
    typename GetGeomTraits<PolygonMesh, parameters::Default_named_parameters, NamedParameters>::type;
  if constexpr(std::is_same<GeomTraits, Kernel_of_the_points>::value)
    return move_nodes(vertex_range, pmesh, vpm, is_constrained, is_feature, vim, fim, gt, rule, settings);
  else
    return move_nodes(vertex_range, pmesh, Point_map_through_traits<decltype(vpm)>{vpm}, is_constrained, is_feature,
                      vim, fim, gt, rule, settings);
}

} // namespace internal
} // namespace Surface_mesh_improvement
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_INTERNAL_RUN_SMOOTHER_H
