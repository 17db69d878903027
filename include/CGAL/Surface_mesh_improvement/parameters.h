// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_IMPROVEMENT_PARAMETERS_H
#define CGAL_SURFACE_MESH_IMPROVEMENT_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Surface_mesh_improvement {

/// \ingroup PkgSurfaceMeshImprovementRef
/// Named parameters of this package that CGAL does not have. They chain with
/// CGAL's in both directions; for a parameter `p` of this package:
/// \code
/// namespace SMI = CGAL::Surface_mesh_improvement;
/// SMI::parameters::p(value).number_of_iterations(5);                        // then CGAL's
/// SMI::parameters::p(value, CGAL::parameters::number_of_iterations(5));     // onto CGAL's
/// \endcode
/// All of CGAL's named parameters are reachable from this namespace too.
namespace parameters {
using namespace CGAL::parameters;
} // namespace parameters

// The tags of the package's named parameters; CGAL's are reachable from here too.
namespace internal_np {
using namespace CGAL::internal_np;
} // namespace internal_np

} // namespace Surface_mesh_improvement
} // namespace CGAL

// Declares the named parameter NAME with the tag type internal_np::NAME##_t:
// `parameters::NAME(value)` starts a pack, `parameters::NAME(value, np)` adds to one.
#define CGAL_SMI_ADD_NAMED_PARAMETER(NAME)                                                                      \
  namespace CGAL {                                                                                              \
  namespace Surface_mesh_improvement {                                                                          \
  namespace internal_np {                                                                                       \
  struct NAME##_t {};                                                                                           \
  }                                                                                                             \
  namespace parameters {                                                                                        \
  template <typename T>                                                                                         \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value)                                \
  {                                                                                                             \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);                                    \
  }                                                                                                             \
  template <typename T, typename NP_T, typename NP_Tag, typename NP_Base>                                      \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t, CGAL::Named_function_parameters<NP_T, NP_Tag, NP_Base>> \
  NAME(const T& value, const CGAL::Named_function_parameters<NP_T, NP_Tag, NP_Base>& np)                        \
  {                                                                                                             \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t,                                            \
                                           CGAL::Named_function_parameters<NP_T, NP_Tag, NP_Base>>(value, np);  \
  }                                                                                                             \
  }                                                                                                             \
  }                                                                                                             \
  }

namespace CGAL {
namespace Surface_mesh_improvement {

/// \ingroup PkgSurfaceMeshImprovementRef
/// When the quality check keeps a move (named parameter `acceptance_rule`).
enum class Acceptance
{
  /// the paper's rule: the smallest signed quality of the faces around the
  /// vertex strictly rises (and no positive face becomes non-positive)
  STRICT,
  /// no positive face becomes non-positive, the smallest quality of the star
  /// stays at least `min(old smallest, 0.1)`, and the mean quality of the star
  /// strictly rises: more moves are let through, none inverts a face. A star
  /// that holds a non-positive face follows `STRICT`, so that folds are undone
  /// first (with this rule alone, a move raising the mean could leave them)
  RELAXED
};

} // namespace Surface_mesh_improvement
} // namespace CGAL

// The package's own named parameters (see the reference of each smoother).
CGAL_SMI_ADD_NAMED_PARAMETER(acceptance_rule)
CGAL_SMI_ADD_NAMED_PARAMETER(step_halvings)
CGAL_SMI_ADD_NAMED_PARAMETER(maximum_deviation)
CGAL_SMI_ADD_NAMED_PARAMETER(maximum_relative_deviation)
CGAL_SMI_ADD_NAMED_PARAMETER(maximum_normal_change)
CGAL_SMI_ADD_NAMED_PARAMETER(minimum_quality_gain)
CGAL_SMI_ADD_NAMED_PARAMETER(slide_border)
CGAL_SMI_ADD_NAMED_PARAMETER(maximum_crease_change)
CGAL_SMI_ADD_NAMED_PARAMETER(centroid_fallback)
CGAL_SMI_ADD_NAMED_PARAMETER(step_extensions)
CGAL_SMI_ADD_NAMED_PARAMETER(centroid_blend)
CGAL_SMI_ADD_NAMED_PARAMETER(widest_partners)

#endif // CGAL_SURFACE_MESH_IMPROVEMENT_PARAMETERS_H
