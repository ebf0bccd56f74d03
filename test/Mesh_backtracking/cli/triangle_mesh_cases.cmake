# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The cases of triangle_meshes.cmake, one ctest test each (see triangle_tests.cmake).
# Real surfaces of CGAL's data and 2D meshes, improved and read back (each output format).
set(MB_CLI_TRIANGLE_GOOD_CASES surface_cow_off surface_hand_obj surface_elephant_holes_ply
  surface_man_stl surface_cow_binary_off surface_sphere_stl_input surface_sphere_ply_input planar_off planar_obj_to_ply
  # written as .vtu, .msh, .mesh (by the program, then read back; by meshio, with references)
  planar_off_to_vtu surface_cow_to_msh surface_hand_to_mesh meshio_surface_vtu_references
  meshio_planar_msh_references meshio_surface_medit_references)
# The parallel mode, when the program is built with TBB.
if(TARGET CGAL::TBB_support)
  list(APPEND MB_CLI_TRIANGLE_GOOD_CASES surface_cow_threads)
endif()
# Bad files and bad command lines.
set(MB_CLI_TRIANGLE_BAD_CASES missing_file not_a_mesh empty_mesh quadrilaterals nan_coordinate
  degenerate_triangle non_manifold_edge off_index_out_of_range off_negative_index off_keyword_glued off_truncated binary_off_truncated
  obj_index_out_of_range ply_index_out_of_range non_manifold_vertex real_non_manifold_stl planar_overlap planar_same_point
  output_directory_missing tetrahedra_to_off sharp_angle_on_tetrahedra surface_to_node medit_triangles_to_node
  vtu_triangles_non_manifold msh_triangles_degenerate truncated_binary_stl truncated_binary_ply ply_property_before_element ply_integer_coordinate tetrahedron_measure
  remove_edges_on_triangles remove_faces_on_triangles remove_vertices_on_triangles boundary_on_triangles unknown_triangle_measure bad_sharp_angle sharp_angle_on_2d final_threshold_below_threshold)
