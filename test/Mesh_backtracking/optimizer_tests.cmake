# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Tests of the optimizer, included by CMakeLists.txt of this folder. Each test file is one
# translation unit that builds its meshes with CGAL Mesh_3 (from implicit functions or from
# Debian's libcgal-demo data) and checks the invariants after every run.

find_package(CGAL QUIET COMPONENTS ImageIO)

# Labeled domains: implicit sphere, two subdomains, liver.inr.gz; named parameters, refusals,
# visitor, time limit, the centroid-on-a-facet-plane cavity.
# With TBB, also the parallel mode on the same meshes: the invariants, the same outcome on one
# thread and on two, the quality of the sequential run.
set(_mb_tbb_library)
if(TARGET CGAL::TBB_support)
  set(_mb_tbb_library CGAL::TBB_support)
endif()
if(TARGET CGAL::CGAL_ImageIO)
  mesh_backtracking_add_test(test_c3t3_implicit LABELS optimizer NEEDS_DATA TIMEOUT 600
                             LIBRARIES CGAL::CGAL_ImageIO ${_mb_tbb_library})
else()
  mesh_backtracking_skip_tests(test_c3t3_implicit DEPENDENCY IMAGEIO LABELS optimizer
    REASON "CGAL's ImageIO component not found")
endif()
# Without TBB, test_c3t3_implicit leaves the parallel mode out: named in the summary as skipped.
if(NOT TARGET CGAL::TBB_support)
  mesh_backtracking_skip_tests(test_c3t3_implicit_parallel_mode DEPENDENCY TBB LABELS optimizer
    REASON "TBB not found: the parallel mode (CGAL::Parallel_tag) is not tested")
endif()

# Polyhedral domains: elephant, fandisk with features, horizons inside horizons-domain.
mesh_backtracking_add_test(test_c3t3_polyhedral LABELS optimizer NEEDS_DATA TIMEOUT 900)

# Other mesh kinds, registered by their own files.
include("${CMAKE_CURRENT_LIST_DIR}/triangulation_3_tests.cmake" OPTIONAL)
include("${CMAKE_CURRENT_LIST_DIR}/triangle_tests.cmake" OPTIONAL)
include("${CMAKE_CURRENT_LIST_DIR}/doc_and_example_tests.cmake" OPTIONAL)
