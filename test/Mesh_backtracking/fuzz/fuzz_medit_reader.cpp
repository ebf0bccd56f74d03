// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: the mesh file readers (MEDIT, .vtu, Gmsh, TetGen: the first byte selects one),
// their writers, the triangulation builder and the optimizer on what they
// accept (see fuzz_targets.h).
//
// The triangle mesh files (first bytes 0x05..0x08: .off, .obj, .ply, .stl through the program's
// reading code) are not fuzzed here yet: CGAL 5.5's readers, which that code calls, have undefined
// behaviour on some malformed files (the PLY reader on a property before any element, which the
// program now checks itself; the face graph builder on a face index out of range, which it does
// not check yet). The replay of the corpus and the regressions in the test suite reads them.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return mb_fuzz::fuzz_medit_reader(data, size, false);
}
