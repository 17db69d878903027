// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later

// Side B of compare_driver as the CMake build has it: this tree's headers on
// both sides (scripts/compare.sh compiles compare_side.cpp against another
// revision instead).
#define SMI_COMPARE_SIDE_B
#include "compare_side.cpp"
