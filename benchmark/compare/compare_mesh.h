// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

// The mesh type of scripts/compare.sh, shared by its driver and both sides.
#ifndef SMI_COMPARE_MESH_H
#define SMI_COMPARE_MESH_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

using Compare_mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

void run_side_a(Compare_mesh& mesh, unsigned passes, unsigned threads);
void run_side_b(Compare_mesh& mesh, unsigned passes, unsigned threads);

#endif
