// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: the mesh file readers (MEDIT, .vtu, Gmsh, TetGen: the first byte selects one),
// their writers, the triangulation builder and the optimizer on what they
// accept (see fuzz_targets.h).
//
// The triangle mesh files (first bytes 0x05..0x08: .off, .obj, .ply, .stl) go through the program's
// reading code (triangle_mesh_reading.h), which checks what CGAL 5.5's readers do not: the header
// of a .ply file, and the face indices, before a mesh is built.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return mb_fuzz::fuzz_medit_reader(data, size);
}
