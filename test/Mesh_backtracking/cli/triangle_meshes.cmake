# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Runs backtrack_mesh on a triangle mesh (CASE, listed in triangle_mesh_cases.cmake): a surface or a
# 2D mesh in .off, .obj, .ply or .stl (examples/Mesh_backtracking/backtrack_mesh/triangle_meshes.h).
#
# A good case improves a real surface of CGAL's data (DATA_DIR/meshes) or a 2D mesh written here,
# then runs the program again on its output, which it reads back as an input, and checks with the
# two JSON reports: exit status 0; the output is the mesh the first run reported (its number of
# triangles) and of the same kind (surface or 2D); its border is the input's, exactly (the same
# border edges and cycles, the same digest of their coordinates) and so is its Euler
# characteristic; its worst angle is not worse and it has no more triangles under a radius ratio of
# 0.1 than the input (for the cases that must improve: a better worst angle or fewer of them). A bad case checks that the program
# fails cleanly: a non-zero exit status (the expected one), a single line on the standard error
# matching the expected message, no output file and no temporary file left.
#
#   cmake -DTOOL_PATH_FILE=<file holding the program's path> -DDATA_DIR=<data folder>
#         -DWORK_DIR=<folder> -DCASE=<case> -P triangle_meshes.cmake
#
# When the program was not built or the data is missing, prints "SKIPPED: ..." (the test's
# SKIP_REGULAR_EXPRESSION).

cmake_minimum_required(VERSION 3.19) # string(JSON)

include("${CMAKE_CURRENT_LIST_DIR}/program_under_test.cmake")
mb_cli_program(tool)

set(dir "${WORK_DIR}/${CASE}")
mb_cli_fresh_dir("${dir}")

# data_mesh(<var> <name>): the path of CGAL's data file meshes/<name>, or SKIPPED.
macro(data_mesh var name)
  set(${var} "${DATA_DIR}/meshes/${name}")
  if(NOT DATA_DIR OR NOT EXISTS "${${var}}")
    message("SKIPPED: no data file meshes/${name} (Debian package libcgal-demo)")
    return()
  endif()
endmacro()

# write_planar_mesh(<path>): a 2D mesh (z = 0) of a 24 x 16 grid whose columns 3, 9, 15 and 21 and
# rows 2, 7 and 12 are squeezed to 8% of the others (needles and flat triangles), with a hole of
# three cells; the quadrilaterals are cut along either diagonal. .off or .obj by the extension.
function(write_planar_mesh path)
  set(nx 24)
  set(ny 16)
  set(xs "")
  set(x 0)
  foreach(i RANGE 0 23)
    list(APPEND xs ${x})
    math(EXPR r "${i} % 6")
    if(r EQUAL 2)
      math(EXPR x "${x} + 8")
    else()
      math(EXPR x "${x} + 100")
    endif()
  endforeach()
  set(ys "")
  set(y 0)
  foreach(j RANGE 0 15)
    list(APPEND ys ${y})
    math(EXPR r "${j} % 5")
    if(r EQUAL 1)
      math(EXPR y "${y} + 8")
    else()
      math(EXPR y "${y} + 100")
    endif()
  endforeach()
  set(vertices "")
  foreach(j RANGE 0 15)
    list(GET ys ${j} y)
    foreach(i RANGE 0 23)
      list(GET xs ${i} x)
      string(APPEND vertices "${x} ${y} 0\n")
    endforeach()
  endforeach()
  set(faces "")
  set(number_of_faces 0)
  foreach(j RANGE 0 14)
    foreach(i RANGE 0 22)
      if(j EQUAL 6 AND i GREATER_EQUAL 9 AND i LESS_EQUAL 11)
        continue() # the hole
      endif()
      math(EXPR a "${j} * ${nx} + ${i}")
      math(EXPR b "${a} + 1")
      math(EXPR c "${a} + ${nx} + 1")
      math(EXPR d "${a} + ${nx}")
      math(EXPR diagonal "(${i} * 7 + ${j} * 3) % 2")
      if(diagonal)
        list(APPEND faces "${a} ${b} ${c}" "${a} ${c} ${d}")
      else()
        list(APPEND faces "${a} ${b} ${d}" "${b} ${c} ${d}")
      endif()
      math(EXPR number_of_faces "${number_of_faces} + 2")
    endforeach()
  endforeach()
  math(EXPR number_of_vertices "${nx} * ${ny}")
  get_filename_component(ext "${path}" LAST_EXT)
  if(ext STREQUAL ".obj")
    string(REPLACE "\n" "\nv " text "v ${vertices}")
    string(REGEX REPLACE "v $" "" text "${text}")
    foreach(f IN LISTS faces)
      string(REPLACE " " ";" f "${f}")
      set(line "f")
      foreach(k IN LISTS f)
        math(EXPR k "${k} + 1")
        string(APPEND line " ${k}")
      endforeach()
      string(APPEND text "${line}\n")
    endforeach()
  else()
    set(text "OFF\n${number_of_vertices} ${number_of_faces} 0\n${vertices}")
    foreach(f IN LISTS faces)
      string(APPEND text "3 ${f}\n")
    endforeach()
  endif()
  file(WRITE "${path}" "${text}")
endfunction()

# with_meshio(<args>...): /usr/bin/python3 triangles_with_meshio.py <args> (PYTHON), or SKIPPED
# without meshio; its output in `meshio_out`.
macro(with_meshio)
  if(NOT PYTHON OR NOT EXISTS "${PYTHON}")
    message("SKIPPED: no Python interpreter for meshio (${PYTHON})")
    return()
  endif()
  execute_process(COMMAND "${PYTHON}" -c "import meshio, numpy" RESULT_VARIABLE meshio_status OUTPUT_QUIET ERROR_QUIET)
  if(NOT meshio_status EQUAL 0)
    message("SKIPPED: no meshio for ${PYTHON} (Debian: python3-meshio)")
    return()
  endif()
  execute_process(COMMAND "${PYTHON}" "${CMAKE_CURRENT_LIST_DIR}/triangles_with_meshio.py" ${ARGN}
                  RESULT_VARIABLE meshio_status OUTPUT_VARIABLE meshio_out ERROR_VARIABLE meshio_err)
  if(NOT meshio_status EQUAL 0)
    message(FATAL_ERROR "${CASE}: triangles_with_meshio.py ${ARGN} failed (${meshio_status}):\n${meshio_err}")
  endif()
endmacro()

# json_get(<var> <json> <member>...): the member, or a fatal error.
function(json_get var json)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  if(error)
    message(FATAL_ERROR "${CASE}: no ${ARGN} in the JSON report: ${error}")
  endif()
  set(${var} "${value}" PARENT_SCOPE)
endfunction()

set(good FALSE)
set(improves FALSE)  # a good case that must improve the worst angle or the triangles under 0.1
set(kind "surface")
set(expect "")
set(status_expected "1")
set(in "${dir}/in.off")
set(out "${dir}/out.off")
set(options "")
set(expect_refs "") # a good case: the references meshio must find in the output ("1 2")

# The valid meshes of the bad cases: the four faces of a tetrahedron, and two triangles.
set(tetrahedron "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")

# --- Real surfaces and 2D meshes, each output format ---
if(CASE STREQUAL "surface_cow_off")
  data_mesh(in cow.off)
  set(good TRUE)
  set(improves TRUE)
elseif(CASE STREQUAL "surface_hand_obj")
  data_mesh(in hand.off)
  set(out "${dir}/out.obj")
  set(good TRUE)
elseif(CASE STREQUAL "surface_elephant_holes_ply")
  # Borders (holes) kept exactly, no sharp edge kept, the paper's settings.
  data_mesh(in elephant-with-holes.off)
  set(out "${dir}/out.ply")
  set(options --sharp-angle 180 --paper)
  set(good TRUE)
elseif(CASE STREQUAL "surface_man_stl")
  data_mesh(in man.off)
  set(out "${dir}/out.stl")
  set(options --triangle-measure min-angle --threshold 0.25)
  set(good TRUE)
  set(improves TRUE)
elseif(CASE STREQUAL "surface_cow_binary_off")
  # CGAL's cow.off written as a binary OFF file (big-endian) by /usr/bin/python3.
  data_mesh(cow cow.off)
  if(NOT PYTHON OR NOT EXISTS "${PYTHON}")
    message("SKIPPED: no Python interpreter (${PYTHON}) to write binary files")
    return()
  endif()
  set(in "${dir}/cow_binary.off")
  string(CONCAT script "import struct,sys\n"
         "w=[l.split('#')[0].split() for l in open(sys.argv[1])]\nw=[x for x in w if x][1:]\n"
         "nv,nf=int(w[0][0]),int(w[0][1])\n"
         "b=b'OFF BINARY\\n'+struct.pack('>3i',nv,nf,0)\n"
         "b+=b''.join(struct.pack('>3f',*map(float,l[:3])) for l in w[1:1+nv])\n"
         "b+=b''.join(struct.pack('>4i',3,*map(int,l[1:4]))+struct.pack('>i',0) for l in w[1+nv:1+nv+nf])\n"
         "open(sys.argv[2],'wb').write(b)\n")
  execute_process(COMMAND "${PYTHON}" -c "${script}" "${cow}" "${in}" RESULT_VARIABLE s ERROR_VARIABLE e)
  if(NOT s EQUAL 0)
    message(FATAL_ERROR "${CASE}: writing ${in} failed: ${e}")
  endif()
  set(good TRUE)
  set(improves TRUE)
elseif(CASE STREQUAL "surface_sphere_stl_input")
  data_mesh(in sphere.stl)
  set(out "${dir}/out.off")
  set(good TRUE)
elseif(CASE STREQUAL "surface_sphere_ply_input")
  data_mesh(in sphere.ply)
  set(out "${dir}/out.stl")
  set(good TRUE)
elseif(CASE STREQUAL "surface_cow_threads")
  # The parallel mode (registered when the program is built with TBB).
  data_mesh(in cow.off)
  set(options --threads 2)
  set(good TRUE)
  set(improves TRUE)
elseif(CASE STREQUAL "planar_off")
  write_planar_mesh("${in}")
  set(kind "2d")
  set(good TRUE)
  set(improves TRUE)
elseif(CASE STREQUAL "planar_obj_to_ply")
  set(in "${dir}/in.obj")
  write_planar_mesh("${in}")
  set(out "${dir}/out.ply")
  set(kind "2d")
  set(options --placement centroid --initial-region edge)
  set(good TRUE)
  set(improves TRUE)

# --- Triangle meshes written as .vtu, .msh and .mesh, and read from them (triangles only) ---
elseif(CASE STREQUAL "planar_off_to_vtu")
  # The program's .vtu of a 2D mesh: read back (triangles only) as a 2D mesh.
  write_planar_mesh("${in}")
  set(out "${dir}/out.vtu")
  set(kind "2d")
  set(good TRUE)
  set(improves TRUE)
elseif(CASE STREQUAL "surface_cow_to_msh")
  data_mesh(in cow.off)
  set(out "${dir}/out.msh")
  set(good TRUE)
  set(improves TRUE)
elseif(CASE STREQUAL "surface_hand_to_mesh")
  data_mesh(in hand.off)
  set(out "${dir}/out.mesh")
  set(good TRUE)
elseif(CASE STREQUAL "meshio_surface_vtu_references")
  # meshio's .vtu (base64, zlib) of cow.off with two references: two surface patches, kept.
  data_mesh(cow cow.off)
  set(in "${dir}/in.vtu")
  with_meshio(write "${cow}" "${in}")
  set(out "${dir}/out.vtu")
  set(expect_refs "1 2")
  set(good TRUE)
  set(improves TRUE)
elseif(CASE STREQUAL "meshio_planar_msh_references")
  # meshio's Gmsh 2.2 binary file of a 2D mesh with two references (physical groups): two
  # regions, whose interface is kept; written as MEDIT with the references.
  write_planar_mesh("${dir}/grid.off")
  set(in "${dir}/in.msh")
  with_meshio(write "${dir}/grid.off" "${in}")
  set(out "${dir}/out.mesh")
  set(kind "2d")
  set(expect_refs "1 2")
  set(good TRUE)
  set(improves TRUE)
elseif(CASE STREQUAL "meshio_surface_medit_references")
  # meshio's MEDIT file of man.off with two references, written as .msh.
  data_mesh(man man.off)
  set(in "${dir}/in.mesh")
  with_meshio(write "${man}" "${in}")
  set(out "${dir}/out.msh")
  set(expect_refs "1 2")
  set(good TRUE)

# --- Bad files ---
elseif(CASE STREQUAL "missing_file")
  set(expect "in\\.off: no such file$")
elseif(CASE STREQUAL "not_a_mesh")
  file(WRITE "${in}" "hello\n")
  set(expect "in\\.off:1: 'hello' is not an OFF keyword \\(\\[ST\\]\\[C\\]\\[N\\]\\[4\\]\\[n\\]OFF followed by a blank\\)$")
elseif(CASE STREQUAL "empty_mesh")
  file(WRITE "${in}" "OFF\n0 0 0\n")
  set(expect "in\\.off: (no faces|cannot be read)")
elseif(CASE STREQUAL "ply_property_before_element")
  # CGAL's PLY reader takes such a property for one of an element that does not exist (undefined
  # behaviour: found by the reader fuzz target).
  set(in "${dir}/in.ply")
  file(WRITE "${in}" "ply\nformat ascii 1.0\nproperty double x\nproperty double y\nproperty double z\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
  set(expect "in\\.ply: line 3 of the PLY header: a property before any element")
elseif(CASE STREQUAL "ply_integer_coordinate")
  # CGAL's PLY reader asserts that a coordinate is a float or a double (and dereferences a null
  # pointer where assertions are off: found by the reader fuzz target).
  set(in "${dir}/in.ply")
  file(WRITE "${in}" "ply\nformat ascii 1.0\nelement vertex 3\nproperty int x\nproperty double y\nproperty double z\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
  set(expect "in\\.ply: line 4 of the PLY header: the vertex property 'x' is of type 'int' \\(float or double expected\\)$")
elseif(CASE STREQUAL "quadrilaterals")
  file(WRITE "${in}" "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                     "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
  set(expect "in\\.off: 6 of 6 faces are not triangles")
elseif(CASE STREQUAL "nan_coordinate")
  file(WRITE "${in}" "OFF\n4 4 0\n0 0 0\n1 0 0\nnan 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
  set(expect "in\\.off:5: vertex 3: the value 'nan' is not a finite number$")
elseif(CASE STREQUAL "degenerate_triangle")
  file(WRITE "${in}" "OFF\n4 2 0\n0 0 1\n1 0 1\n2 0 1\n0 1 1\n3 0 1 2\n3 0 3 1\n")
  set(expect "in\\.off: 1 degenerate triangles \\(zero area")
elseif(CASE STREQUAL "non_manifold_edge")
  file(WRITE "${in}" "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n")
  set(expect "in\\.off: face 3 does not fit the others into an oriented manifold surface")
elseif(CASE STREQUAL "off_index_out_of_range" OR CASE STREQUAL "obj_index_out_of_range" OR CASE STREQUAL "off_negative_index"
       OR CASE STREQUAL "ply_index_out_of_range")
  # CGAL's polygon mesh readers take such an index as it is (found by the reader fuzz target).
  if(CASE STREQUAL "off_index_out_of_range")
    file(WRITE "${in}" "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 9\n3 1 2 3\n")
    set(expect "in\\.off:9: face 3: vertex index '9' is not a whole number in \\[0, 4\\)$")
  elseif(CASE STREQUAL "off_negative_index")
    # CGAL's reader converts the index -2 to an unsigned integer (undefined behaviour: found by
    # the reader fuzz target).
    file(WRITE "${in}" "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 -2 3 # x\n")
    set(expect "in\\.off:10: face 4: vertex index '-2' is not a whole number in \\[0, 4\\)$")
  elseif(CASE STREQUAL "obj_index_out_of_range")
    set(in "${dir}/in.obj")
    file(WRITE "${in}" "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 70000\n")
    set(expect "in\\.obj: (face 4 has a vertex out of range \\(index 69999, 4 vertices\\)|cannot be read)")
  else()
    set(in "${dir}/in.ply")
    file(WRITE "${in}" "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                       "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                       "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 -5\n")
    set(expect "in\\.ply: face 4 has a vertex out of range \\(index [0-9]+, 4 vertices\\)$")
  endif()
elseif(CASE STREQUAL "off_keyword_glued")
  # "OFF" then a control character: CGAL's reader takes the keyword and goes on (found by the
  # reader fuzz target, with a negative index further on).
  string(ASCII 14 so)
  file(WRITE "${in}" "OFF${so}4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 -2 3\n")
  set(expect "in\\.off:1: 'OFF${so}4' is not an OFF keyword")
elseif(CASE STREQUAL "off_truncated" OR CASE STREQUAL "binary_off_truncated")
  if(CASE STREQUAL "off_truncated")
    file(WRITE "${in}" "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n")
    set(expect "in\\.off: the file ends after 2 of 4 faces$")
  else()
    if(NOT PYTHON OR NOT EXISTS "${PYTHON}")
      message("SKIPPED: no Python interpreter (${PYTHON}) to write binary files")
      return()
    endif()
    # The tetrahedron's four faces announced, two given; then a face of 2^31 - 1 vertices announced.
    string(CONCAT script "import struct,sys\np=[(0,0,0),(1,0,0),(0,1,0),(0,0,1)]\nt=[(0,2,1),(0,1,3)]\n"
               "b=b'OFF BINARY\\n'+struct.pack('>3i',4,4,0)+b''.join(struct.pack('>3f',*v) for v in p)\n"
               "b+=b''.join(struct.pack('>4i',3,*f)+struct.pack('>i',0) for f in t)\n"
               "open(sys.argv[1],'wb').write(b+struct.pack('>i',2**31-1))\n")
    execute_process(COMMAND "${PYTHON}" -c "${script}" "${in}" RESULT_VARIABLE s ERROR_VARIABLE e)
    if(NOT s EQUAL 0)
      message(FATAL_ERROR "${CASE}: writing ${in} failed: ${e}")
    endif()
    set(expect "in\\.off: binary OFF: face 3 has 2147483647 vertices, more than the file holds$")
  endif()
elseif(CASE STREQUAL "non_manifold_vertex")
  file(WRITE "${in}" "OFF\n5 2 0\n0 0 1\n1 0 1\n0 1 1\n-1 0 1\n0 -1 1\n3 0 1 2\n3 0 3 4\n")
  set(expect "in\\.off: (1 non-manifold vertices|cannot be read)")
elseif(CASE STREQUAL "real_non_manifold_stl")
  # CGAL's pig.stl: its triangles, their points merged, meet at pinched vertices.
  data_mesh(in pig.stl)
  set(expect "pig\\.stl: 421 non-manifold vertices \\(where separate fans of faces meet\\)")
elseif(CASE STREQUAL "planar_overlap")
  file(WRITE "${in}" "OFF\n6 2 0\n0 0 0\n4 0 0\n0 4 0\n1 1 0\n5 1 0\n1 5 0\n3 0 1 2\n3 3 4 5\n")
  set(expect "in\\.off: the triangles overlap in the plane")
elseif(CASE STREQUAL "planar_same_point")
  file(WRITE "${in}" "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 3 4 5\n")
  set(expect "in\\.off: two vertices at the same point")
elseif(CASE STREQUAL "output_directory_missing")
  file(WRITE "${in}" "${tetrahedron}")
  set(out "${dir}/no/such/folder/out.off")
  set(expect "out\\.off")

# --- Bad command lines (exit status 2) ---
elseif(CASE STREQUAL "tetrahedra_to_off")
  set(in "${dir}/in.mesh")
  file(WRITE "${in}" "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
                     "Tetrahedra\n1\n1 2 3 4 1\nEnd\n")
  set(expect "in\\.mesh: a tetrahedral mesh cannot be written as \\.off \\(write \\.mesh or \\.vtu")
  set(status_expected 2)
elseif(CASE STREQUAL "sharp_angle_on_tetrahedra")
  set(in "${dir}/in.mesh")
  file(WRITE "${in}" "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
                     "Tetrahedra\n1\n1 2 3 4 1\nEnd\n")
  set(out "${dir}/out.mesh")
  set(options --sharp-angle 30)
  set(expect "--sharp-angle is for triangle meshes \\(.*in\\.mesh is a tetrahedral mesh\\)$")
  set(status_expected 2)
elseif(CASE STREQUAL "surface_to_node")
  file(WRITE "${in}" "${tetrahedron}")
  set(out "${dir}/out.node")
  set(expect "out\\.node: .*in\\.off is a triangle mesh \\(\\.off, \\.obj, \\.ply, \\.stl\\), written as \\.off, \\.obj, \\.ply, \\.stl, \\.vtu, \\.msh or \\.mesh \\(TetGen files hold tetrahedra\\)$")
  set(status_expected 2)
elseif(CASE STREQUAL "medit_triangles_to_node")
  # MEDIT triangles and no tetrahedron: a triangle mesh, which TetGen files cannot hold.
  set(in "${dir}/in.mesh")
  file(WRITE "${in}" "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                     "Triangles\n4\n1 3 2 1\n1 2 4 1\n1 4 3 1\n2 3 4 1\nEnd\n")
  set(out "${dir}/out.node")
  set(expect "out\\.node: .*in\\.mesh is a triangle mesh \\(triangles and no tetrahedron\\), written as")
  set(status_expected 2)
elseif(CASE STREQUAL "vtu_triangles_non_manifold")
  # Three triangles on the edge 0-1.
  set(in "${dir}/in.vtu")
  file(WRITE "${in}" "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       "<UnstructuredGrid>\n<Piece NumberOfPoints=\"5\" NumberOfCells=\"3\">\n<Points>\n"
       "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n0 0 0 1 0 0 0 1 0 0 -1 0 0 0 1\n</DataArray>\n"
       "</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n0 1 2 1 0 3 0 1 4\n</DataArray>\n"
       "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n3 6 9\n</DataArray>\n"
       "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n5 5 5\n</DataArray>\n</Cells>\n"
       "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")
  set(expect "in\\.vtu: triangle 3 does not fit the others into an oriented manifold surface")
elseif(CASE STREQUAL "truncated_binary_stl" OR CASE STREQUAL "truncated_binary_ply")
  # Binary files of the tetrahedron's four faces cut after two faces (written by /usr/bin/python3:
  # CMake's file(WRITE) cannot write zero bytes).
  if(NOT PYTHON OR NOT EXISTS "${PYTHON}")
    message("SKIPPED: no Python interpreter (${PYTHON}) to write binary files")
    return()
  endif()
  if(CASE STREQUAL "truncated_binary_stl")
    set(in "${dir}/in.stl")
    string(CONCAT script "import struct,sys\np=[(0,0,0),(1,0,0),(0,1,0),(0,0,1)]\nt=[(0,2,1),(0,1,3)]\n"
               "b=b'binary'.ljust(80,b' ')+struct.pack('<I',4)+b''.join(struct.pack('<3f',0,0,0)+b''.join(struct.pack('<3f',*p[i]) for i in f)+b'\\0\\0' for f in t)\n"
               "open(sys.argv[1],'wb').write(b)\n")
    set(expect "in\\.stl: cannot be read as a \\.stl file of polygons")
  else()
    set(in "${dir}/in.ply")
    string(CONCAT script "import struct,sys\np=[(0,0,0),(1,0,0),(0,1,0),(0,0,1)]\nt=[(0,2,1),(0,1,3)]\n"
               "h=b'ply\\nformat binary_little_endian 1.0\\nelement vertex 4\\nproperty double x\\nproperty double y\\nproperty double z\\nelement face 4\\nproperty list uchar int vertex_indices\\nend_header\\n'\n"
               "b=h+b''.join(struct.pack('<3d',*v) for v in p)+b''.join(struct.pack('<B3i',3,*f) for f in t)\n"
               "open(sys.argv[1],'wb').write(b)\n")
    set(expect "in\\.ply: cannot be read as a \\.ply file of polygons")
  endif()
  execute_process(COMMAND "${PYTHON}" -c "${script}" "${in}" RESULT_VARIABLE s ERROR_VARIABLE e)
  if(NOT s EQUAL 0)
    message(FATAL_ERROR "${CASE}: writing ${in} failed: ${e}")
  endif()
elseif(CASE STREQUAL "msh_triangles_degenerate")
  # Gmsh 2.2: a triangle and a flat one (three points on a line).
  set(in "${dir}/in.msh")
  file(WRITE "${in}" "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 1\n2 1 0 1\n3 2 0 1\n4 0 1 1\n$EndNodes\n"
                     "$Elements\n2\n1 2 2 5 5 1 2 4\n2 2 2 5 5 1 3 2\n$EndElements\n")
  set(expect "in\\.msh: 1 degenerate triangles \\(zero area")
elseif(CASE STREQUAL "tetrahedron_measure")
  file(WRITE "${in}" "${tetrahedron}")
  set(options --measure gamma)
  set(expect "--measure is a tetrahedron measure; for triangles give --triangle-measure$")
  set(status_expected 2)
elseif(CASE STREQUAL "remove_edges_on_triangles")
  file(WRITE "${in}" "${tetrahedron}")
  set(options --no-remove-edges)
  set(expect "--remove-edges and --no-remove-edges are for tetrahedral meshes$")
  set(status_expected 2)
elseif(CASE STREQUAL "unknown_triangle_measure")
  file(WRITE "${in}" "${tetrahedron}")
  set(options --triangle-measure best)
  set(expect "--triangle-measure: unknown measure 'best' \\(radius-ratio, min-angle or mean-ratio\\)$")
  set(status_expected 2)
elseif(CASE STREQUAL "bad_sharp_angle")
  file(WRITE "${in}" "${tetrahedron}")
  set(options --sharp-angle 200)
  set(expect "--sharp-angle: not an angle in degrees between 0 and 180: '200'$")
  set(status_expected 2)
elseif(CASE STREQUAL "final_threshold_below_threshold")
  # With --paper the tetrahedron measure's default threshold is lower; the triangles' is 0.3.
  file(WRITE "${in}" "${tetrahedron}")
  set(options --paper --final-threshold 0.2)
  set(expect "--final-threshold must not be below the threshold \\(0\\.2 < 0\\.3, the default threshold of the triangle optimizers\\)$")
  set(status_expected 2)
elseif(CASE STREQUAL "sharp_angle_on_2d")
  write_planar_mesh("${in}")
  set(options --sharp-angle 30)
  set(expect "--sharp-angle is for surfaces; .*in\\.off is a 2D mesh")
  set(status_expected 2)
else()
  message(FATAL_ERROR "unknown case ${CASE}")
endif()

set(report "${dir}/r.json")
execute_process(COMMAND "${tool}" "${in}" -o "${out}" --report-json "${report}" ${options}
                RESULT_VARIABLE status OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)

if(good)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${CASE}: the run failed (${status}):\n${stdout}\n${stderr}")
  endif()
  message("${stdout}")
  foreach(f "${out}" "${report}")
    if(NOT EXISTS "${f}")
      message(FATAL_ERROR "${CASE}: no ${f}")
    endif()
  endforeach()
  # The output read back as an input: a second run without output, stopped at once (its report
  # "before" is the output's).
  set(report2 "${dir}/r2.json")
  execute_process(COMMAND "${tool}" "${out}" --report-json "${report2}" --passes 1 --time-limit 1e-6 --quiet
                  RESULT_VARIABLE status2 OUTPUT_VARIABLE stdout2 ERROR_VARIABLE stderr2)
  if(NOT status2 EQUAL 0)
    message(FATAL_ERROR "${CASE}: the output cannot be read back (${status2}):\n${stderr2}")
  endif()
  file(READ "${report}" r1)
  file(READ "${report2}" r2)
  json_get(kind1 "${r1}" kind)
  json_get(kind2 "${r2}" kind)
  if(NOT kind1 STREQUAL kind OR NOT kind2 STREQUAL kind)
    message(FATAL_ERROR "${CASE}: read as '${kind1}', its output as '${kind2}'; expected '${kind}'")
  endif()
  json_get(faces_reported "${r1}" after number_of_elements)
  json_get(faces_read "${r2}" mesh_before faces)
  if(NOT faces_reported EQUAL faces_read)
    message(FATAL_ERROR "${CASE}: ${faces_reported} triangles reported, ${faces_read} written")
  endif()
  foreach(field border_edges border_cycles border_digest euler_characteristic)
    json_get(v1 "${r1}" mesh_before ${field})
    json_get(v2 "${r2}" mesh_before ${field})
    if(NOT v1 STREQUAL v2)
      message(FATAL_ERROR "${CASE}: ${field} of the input ${v1}, of the output ${v2}")
    endif()
  endforeach()
  json_get(border_edges "${r1}" mesh_before border_edges)
  json_get(angle1 "${r1}" before angle_degrees min)
  json_get(angle2 "${r2}" before angle_degrees min)
  json_get(ill1 "${r1}" before alpha_below 0 count)
  json_get(ill2 "${r2}" before alpha_below 0 count)
  # CMake compares decimal numbers as floating-point values (LESS on non-integers).
  if(angle2 LESS angle1)
    message(FATAL_ERROR "${CASE}: the worst angle got worse: ${angle1} -> ${angle2} degrees")
  endif()
  if(ill2 GREATER ill1)
    message(FATAL_ERROR "${CASE}: triangles under a radius ratio of 0.1: ${ill1} -> ${ill2}")
  endif()
  if(improves AND NOT ill2 LESS ill1 AND NOT angle2 GREATER angle1)
    message(FATAL_ERROR "${CASE}: no improvement: worst angle ${angle1} -> ${angle2} degrees, "
                        "triangles under a radius ratio of 0.1: ${ill1} -> ${ill2}")
  endif()
  if(kind STREQUAL "2d" AND border_edges EQUAL 0)
    message(FATAL_ERROR "${CASE}: a 2D mesh without boundary")
  endif()
  if(expect_refs)
    with_meshio(refs "${out}")
    if(NOT meshio_out MATCHES "(^|\n)triangles ${faces_read} tetra 0 refs ${expect_refs}\n")
      message(FATAL_ERROR "${CASE}: meshio reads in ${out}: '${meshio_out}' (expected ${faces_read} triangles, "
                          "no tetrahedron, the references ${expect_refs})")
    endif()
  endif()
  message("${CASE}: ${faces_read} triangles written, ${border_edges} border edges kept, "
          "worst angle ${angle1} -> ${angle2} degrees, radius ratio < 0.1: ${ill1} -> ${ill2}")
  return()
endif()

if(NOT status MATCHES "^[0-9]+$")
  message(FATAL_ERROR "${CASE}: the program did not exit normally: ${status}")
endif()
if(NOT status EQUAL status_expected)
  message(FATAL_ERROR "${CASE}: exit status ${status}, expected ${status_expected}:\n${stdout}\n${stderr}")
endif()
string(REGEX REPLACE "\n$" "" message_line "${stderr}")
if(message_line MATCHES "\n")
  message(FATAL_ERROR "${CASE}: the error message is not a single line:\n${stderr}")
endif()
if(NOT message_line MATCHES "^backtrack_mesh: ")
  message(FATAL_ERROR "${CASE}: the error message does not start with 'backtrack_mesh: ':\n${stderr}")
endif()
if(NOT message_line MATCHES "${expect}")
  message(FATAL_ERROR "${CASE}: the error message does not match '${expect}':\n${stderr}")
endif()
if(EXISTS "${out}" OR EXISTS "${report}")
  message(FATAL_ERROR "${CASE}: an output file was left")
endif()
file(GLOB_RECURSE left "${dir}/*" "${dir}/.*")
list(FILTER left EXCLUDE REGEX "/in\\.(off|obj|mesh|vtu|msh|stl|ply)$")
if(left)
  message(FATAL_ERROR "${CASE}: files left in the folder: ${left}")
endif()
message("${CASE}: ${message_line}")
