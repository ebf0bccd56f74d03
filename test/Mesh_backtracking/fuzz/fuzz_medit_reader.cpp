// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: the mesh file readers (MEDIT, .vtu, Gmsh, TetGen: the first byte selects one),
// their writers, the triangulation builder and the optimizer on what they
// accept (see fuzz_targets.h).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return mb_fuzz::fuzz_medit_reader(data, size);
}
