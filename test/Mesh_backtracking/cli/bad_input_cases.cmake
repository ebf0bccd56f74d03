# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The cases of bad_input.cmake, one ctest test each (see triangulation_3_tests.cmake).
set(MB_CLI_BAD_INPUT_CASES
  # files
  missing_file directory unknown_format meshb_extension binary_content empty_file
  # sections
  no_version_number bad_version no_vertices no_tetrahedra zero_tetrahedra truncated_tetrahedra
  truncated_vertices no_end dimension_2 hexahedra unknown_keyword second_section negative_count
  # numbers and indices
  bad_coordinate nan_coordinate inf_coordinate overflow_coordinate bad_reference
  index_out_of_range index_zero edge_index_out_of_range corner_out_of_range repeated_vertex
  # geometry
  duplicate_vertices inverted flat_tetrahedron repeated_tetrahedron
  # topology
  facet_of_three non_manifold_edge non_manifold_vertex overlapping triangle_not_a_facet
  edge_not_an_edge
  # embedding (global checks)
  overlapping_copies nested_copies winding_twice no_dimension
  # command line
  negative_threshold unknown_measure missing_argument bad_number unknown_option no_input
  two_inputs demo_and_input zero_passes bad_threads unknown_placement unknown_output_format bad_histogram_format
  no_gnuplot output_directory_missing
  final_threshold_negative final_threshold_not_a_number final_threshold_nan final_threshold_below_threshold
  target_min_out_of_range target_none target_with_measure unknown_vtu_encoding unknown_msh_version leftovers_not_vtu
  unknown_boundary_mode boundary_tolerance_out_of_range boundary_tolerance_without_mode
  # other formats: .vtu, Gmsh .msh, TetGen
  vtu_truncated vtu_bad_number vtu_nan vtu_index_out_of_range vtu_wrong_count vtu_lying_count vtu_hexahedron
  vtu_big_endian vtu_bad_base64 vtu_zlib_error
  msh_truncated msh_bad_number msh_inf msh_unknown_node msh_hexahedron msh_version msh_lying_count msh41_wrong_count
  tetgen_no_ele tetgen_index_out_of_range tetgen_numbering tetgen_truncated tetgen_nan tetgen_bad_output)
# Runs that must succeed.
set(MB_CLI_GOOD_CASES valid_cube control_characters reorient gmsh_style cgal_style help
  final_threshold final_threshold_demo no_relocate_vertices remove_edges paper_relocate_vertices write_formats tetgen_zero_based
  vtu_triangles_only dihedral_targets boundary_tolerance)
# The parallel mode, when the program is built with TBB (without it, --threads 2 is refused).
if(TARGET CGAL::TBB_support)
  list(APPEND MB_CLI_GOOD_CASES threads)
endif()
