# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The command-line program `backtrack_mesh` (added by ../CMakeLists.txt with add_subdirectory):
# reads a MEDIT .mesh file, improves it with CGAL::backtrack_optimize_mesh_3() and writes .mesh
# or .vtu. Installed into the `bin` folder of the prefix. atomic_output.h, its output files written
# whole or not at all, is the program's own (not installed with the library's headers).

if(COMMAND mesh_backtracking_add_example)
  mesh_backtracking_add_example(backtrack_mesh backtrack_mesh.cpp atomic_output.h triangle_meshes.h)
else()
  add_executable(backtrack_mesh backtrack_mesh.cpp atomic_output.h triangle_meshes.h)
  target_link_libraries(backtrack_mesh PRIVATE CGAL::Mesh_backtracking)
endif()

# The parallel mode (--threads) with TBB, when found.
if(TARGET CGAL::TBB_support)
  target_link_libraries(backtrack_mesh PRIVATE CGAL::TBB_support)
endif()

include(GNUInstallDirs)
# OPTIONAL: installing a build tree in which the program was not built is no error.
install(TARGETS backtrack_mesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" OPTIONAL)

# The tests (test/Mesh_backtracking/triangulation_3_tests.cmake) are registered before this folder
# is added and may run without it: they find the program through this file, and are skipped when
# it does not exist.
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/mesh_backtracking_tool_path_$<CONFIG>.txt"
     CONTENT "$<TARGET_FILE:backtrack_mesh>")
