// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

// One side of scripts/compare.sh: a default call of trapezium_drawing() as
// the headers on the include path of this translation unit have it. The
// script compiles this file twice, against two revisions of include/; with
// SMI_COMPARE_SIDE_B, the package's namespace is renamed so that the two
// revisions' templates and inline functions do not meet at link time.
#ifdef SMI_COMPARE_SIDE_B
#define Surface_mesh_improvement Surface_mesh_improvement_side_b
#endif

#include "compare_mesh.h"

#include <CGAL/Surface_mesh_improvement/trapezium_drawing.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#ifdef SMI_COMPARE_SIDE_B
void run_side_b(Compare_mesh& mesh, unsigned passes, unsigned threads)
#else
void run_side_a(Compare_mesh& mesh, unsigned passes, unsigned threads)
#endif
{
  namespace SMI = CGAL::Surface_mesh_improvement;
  if(threads > 1)
  {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    SMI::trapezium_drawing<CGAL::Parallel_tag>(mesh, CGAL::parameters::number_of_iterations(passes));
    return;
#endif
  }
  SMI::trapezium_drawing(mesh, CGAL::parameters::number_of_iterations(passes));
}
