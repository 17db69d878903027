// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smoothers `meshimprove smooth --method` can run. The table is the only
// place that knows them: the option parser, the help text and the error
// message for an unknown method all read it, so a new method is one line here.

#ifndef MESHIMPROVE_SMOOTHING_METHODS_H
#define MESHIMPROVE_SMOOTHING_METHODS_H

#include "mesh_io.h"

#include <CGAL/Surface_mesh_improvement/Improvement_report.h>
#include <CGAL/Surface_mesh_improvement/angle_based_smoothing.h>
#include <CGAL/Surface_mesh_improvement/back_to_discrete_surface_smoothing.h>
#include <CGAL/Surface_mesh_improvement/laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/parameters.h>
#include <CGAL/Surface_mesh_improvement/projection.h>
#include <CGAL/Surface_mesh_improvement/smart_laplacian_smoothing.h>
#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>
#include <CGAL/Surface_mesh_improvement/weighted_angle_based_smoothing.h>

#include <CGAL/tags.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace meshimprove {

namespace SMI = CGAL::Surface_mesh_improvement;

// What `meshimprove smooth` hands to every method, beyond the method itself.
// Each field holds the library's own default when its option is not given, so
// every method always gets the same full pack of named parameters.
struct Smoothing_options
{
  unsigned int iterations = 1;                       // --iterations
  SMI::Acceptance acceptance = SMI::Acceptance::STRICT; // --acceptance
  unsigned int step_halvings = 0;                    // --step-halvings
  bool centroid_fallback = false;                    // --acceptance search (issue 10)
  unsigned int step_extensions = 0;                  // --acceptance search: the line search's longer steps
  double centroid_blend = 0;                         // --acceptance blend, --centroid-blend (issue 10)
  unsigned int widest_partners = 1;                  // --widest-partners (issue 10); only trapezium_drawing() reads it
  double maximum_relative_deviation = HUGE_VAL;      // --max-deviation, relative to the bounding-box diagonal
  // --max-deviation again, made absolute with the diagonal of the vertices on a
  // face (the box `compare` divides by); HUGE_VAL unless the input has isolated
  // vertices, which the library's own diagonal counts (see run_smooth()).
  double maximum_deviation = HUGE_VAL;
  double maximum_normal_change = HUGE_VAL;           // --max-normal-change, in degrees
  double minimum_quality_gain = -HUGE_VAL;           // --min-gain
  bool slide_border = false;                         // --slide-border
  double maximum_crease_change = 1.0;                // --max-crease-change, in degrees (the library's default)
  Mesh::Property_map<Mesh::Edge_index, bool> feature_edges; // --sharp-angle; must be a valid map of the mesh
  SMI::Projection projection = SMI::Projection::NONE; // --project; only trapezium_drawing() reads it
  std::function<bool(double)> callback;              // the progress bar; empty when there is none
};

using Smoother = SMI::Improvement_report (*)(Mesh& mesh, const Smoothing_options& options);

struct Smoothing_method
{
  const char* name;        // the value of --method
  const char* description; // one line of --help
  bool quality_check;      // whether it runs with the quality check (--acceptance and --min-gain need it)
  Smoother run;
};

// Every smoother runs with CGAL::Parallel_if_available_tag: on TBB threads when
// the tool is linked with TBB (as many as the caller's tbb::global_control
// allows), sequentially otherwise; the library gives the same result either way.
using Concurrency = CGAL::Parallel_if_available_tag;

// Calls `smoother(mesh, np)` with the options as named parameters: the
// package's own (SMI::parameters) added onto CGAL's.
template <typename F>
SMI::Improvement_report run_with_options(Mesh& mesh, const Smoothing_options& o, const F& smoother)
{
  namespace P = SMI::parameters;
  const auto cgal_parameters =
    CGAL::parameters::number_of_iterations(o.iterations).edge_is_constrained_map(o.feature_edges).callback(o.callback);
  const auto np = P::acceptance_rule(
    o.acceptance,
    P::centroid_fallback(
      o.centroid_fallback,
    P::centroid_blend(
      o.centroid_blend,
    P::widest_partners(
      o.widest_partners,
    P::step_extensions(
      o.step_extensions,
    P::step_halvings(
      o.step_halvings,
      P::maximum_relative_deviation(
        o.maximum_relative_deviation,
        P::maximum_deviation(
          o.maximum_deviation,
          P::maximum_normal_change(
            o.maximum_normal_change,
            P::minimum_quality_gain(
              o.minimum_quality_gain,
              P::slide_border(
                o.slide_border,
                P::maximum_crease_change(o.maximum_crease_change, P::projection(o.projection, cgal_parameters)))))))))))));
  return smoother(mesh, np);
}

inline const std::vector<Smoothing_method>& smoothing_methods()
{
  static const std::vector<Smoothing_method> table = {
    {"td", "Trapezium Drawing, with the quality check (the paper's method; never inverts a face)", true,
     [](Mesh& m, const Smoothing_options& o) {
       return run_with_options(m, o, [](Mesh& mesh, const auto& np) { return SMI::trapezium_drawing<Concurrency>(mesh, np); });
     }},
    {"laplacian", "plain Laplacian smoothing, no quality check (may invert faces, shrinks curved surfaces)", false,
     [](Mesh& m, const Smoothing_options& o) {
       return run_with_options(m, o, [](Mesh& mesh, const auto& np) { return SMI::laplacian_smoothing<Concurrency>(mesh, np); });
     }},
    {"smart-laplacian", "smart Laplacian (Canann et al.): Laplacian moves, with the quality check", true,
     [](Mesh& m, const Smoothing_options& o) {
       return run_with_options(m, o, [](Mesh& mesh, const auto& np) { return SMI::smart_laplacian_smoothing<Concurrency>(mesh, np); });
     }},
    {"angle-based", "angle-based smoothing (Zhou and Shimada), no quality check; triangle meshes only", false,
     [](Mesh& m, const Smoothing_options& o) {
       return run_with_options(m, o, [](Mesh& mesh, const auto& np) { return SMI::angle_based_smoothing<Concurrency>(mesh, np); });
     }},
    {"weighted-angle-based", "angle-based with weights 1/angle^2, no quality check; triangle meshes only", false,
     [](Mesh& m, const Smoothing_options& o) {
       return run_with_options(m, o, [](Mesh& mesh, const auto& np) {
         return SMI::weighted_angle_based_smoothing<Concurrency>(mesh, np);
       });
     }},
    {"bds", "Back to the Discrete Surface: tangent-plane Laplacian projected onto the input, with the quality check", true,
     [](Mesh& m, const Smoothing_options& o) {
       return run_with_options(m, o, [](Mesh& mesh, const auto& np) {
         return SMI::back_to_discrete_surface_smoothing<Concurrency>(mesh, np);
       });
     }},
  };
  return table;
}

inline const Smoothing_method* find_smoothing_method(const std::string& name)
{
  for(const Smoothing_method& m : smoothing_methods())
    if(name == m.name) return &m;
  return nullptr;
}

inline std::string smoothing_method_names(const char* separator)
{
  std::string names;
  for(const Smoothing_method& m : smoothing_methods()) names += (names.empty() ? "" : separator) + std::string(m.name);
  return names;
}

} // namespace meshimprove

#endif // MESHIMPROVE_SMOOTHING_METHODS_H
