# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# backtrack_mesh on meshes written by the real programs, in every format it reads, and round trips
# through each of its writers. Every run uses `--threshold 0` (no cell is ill-shaped: the mesh is
# written back unchanged), so that the MEDIT outputs of two inputs are equal when the inputs hold
# the same mesh.
#
#   MODE=tetgen  TetGen's elephant_q.1.{mesh,node,ele,face} (the fixture of the TetGen meshes): read
#                from the .mesh, each of the three TetGen files and the base name, the same cell
#                count, references and Tetrahedra section; the output written as .mesh, .msh, .vtu
#                and .node/.ele/.face (and .vtu base64 and zlib, .msh 2.2) and read back: the same
#                mesh, triangles and their references included (exact, the .mesh files equal); TetGen reads the
#                .node/.ele written and its mesh has the same cells.
#   MODE=meshio  meshio (/usr/bin/python3, convert_with_meshio.py) converts elephant_q.1.mesh into
#                .vtu (base64+zlib, base64, ASCII, appended raw, appended raw zlib with a UInt64
#                header) and .msh (4.1 and 2.2, binary and ASCII): each read with the same cells
#                and references as the MEDIT file; meshio reads the .vtu, .msh and TetGen files
#                the program writes (.vtu in its three encodings, .msh 4.1 and 2.2), with the same
#                number of tetrahedra.
#   MODE=gmsh    Gmsh meshes a box holding a ball (two physical volumes, one physical surface) and
#                writes it as .msh 4.1 and 2.2, ASCII and binary, and as MEDIT: each read with the
#                same cells and references; Gmsh reads the .msh 4.1 and 2.2 the program writes.
#
#   cmake -DTOOL_PATH_FILE=<file> -DWORK_DIR=<folder> -DMODE=<mode> [-DTETGEN_DIR=<folder>]
#         [-DTETGEN=<tetgen>] [-DPYTHON=/usr/bin/python3] [-DGMSH=<gmsh>] -P formats.cmake

cmake_minimum_required(VERSION 3.18)

include("${CMAKE_CURRENT_LIST_DIR}/program_under_test.cmake")
mb_cli_program(tool)
set(dir "${WORK_DIR}/${MODE}")
mb_cli_fresh_dir("${dir}")

# run(INPUT OUTPUT VAR [OPTION...]): backtrack_mesh INPUT --threshold 0 -o OUTPUT [OPTION...]; VAR
# gets "V T S L" from its summary line (vertices, tetrahedra, subdomains, listed triangles of
# non-zero reference).
function(run input output var)
  execute_process(COMMAND "${tool}" "${input}" --threshold 0 -o "${output}" ${ARGN} RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  if(NOT status EQUAL 0 OR NOT EXISTS "${output}")
    message(FATAL_ERROR "backtrack_mesh ${input} -o ${output} failed (${status}):\n${err}")
  endif()
  if(NOT out MATCHES ": ([0-9]+) vertices, ([0-9]+) tetrahedra, ([0-9]+) subdomain\\(s\\); kept: ([0-9]+) listed")
    message(FATAL_ERROR "no summary line in the output of backtrack_mesh ${input}:\n${out}")
  endif()
  set(${var} "${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} ${CMAKE_MATCH_4}" PARENT_SCOPE)
  message(STATUS "${input}: ${CMAKE_MATCH_1} vertices, ${CMAKE_MATCH_2} tetrahedra, ${CMAKE_MATCH_3} subdomains, ${CMAKE_MATCH_4} listed triangles")
endfunction()

# section(FILE NAME VAR): the section NAME (its keyword to the next keyword) of the MEDIT file FILE.
function(section file name var)
  file(READ "${file}" text)
  string(FIND "${text}" "\n${name}\n" begin)
  if(begin LESS 0)
    message(FATAL_ERROR "${file}: no ${name} section")
  endif()
  string(SUBSTRING "${text}" ${begin} -1 rest)
  string(SUBSTRING "${rest}" 1 -1 rest)
  string(REGEX MATCH "^${name}\n[^A-Za-z]*" body "${rest}")
  set(${var} "${body}" PARENT_SCOPE)
endfunction()

function(expect_equal a b what)
  if(NOT "${a}" STREQUAL "${b}")
    string(LENGTH "${a}" la)
    string(LENGTH "${b}" lb)
    message(FATAL_ERROR "${what}: they differ (${la} and ${lb} characters)")
  endif()
endfunction()

# same_counts(A B WHAT [NO_LISTED]): the summaries A and B agree (without the listed triangles).
function(same_counts a b what)
  if(ARGN STREQUAL "NO_LISTED")
    string(REGEX REPLACE " [0-9]+$" "" a "${a}")
    string(REGEX REPLACE " [0-9]+$" "" b "${b}")
  endif()
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${what}: '${a}' instead of '${b}' (vertices, tetrahedra, subdomains, listed triangles)")
  endif()
endfunction()

if(MODE STREQUAL "tetgen" OR MODE STREQUAL "meshio")
  set(base "${TETGEN_DIR}/elephant_q.1")
  foreach(ext mesh node ele)
    if(NOT EXISTS "${base}.${ext}")
      message(FATAL_ERROR "no ${base}.${ext} (the fixture triangulation_3_tetgen_meshes writes it)")
    endif()
  endforeach()
  run("${base}.mesh" "${dir}/from_medit.mesh" medit_counts)
  section("${dir}/from_medit.mesh" Tetrahedra medit_tets)
endif()

if(MODE STREQUAL "tetgen")
  # The same mesh from each name of the TetGen files.
  foreach(input "${base}.node" "${base}.ele" "${base}.face" "${base}")
    get_filename_component(n "${input}" NAME)
    run("${input}" "${dir}/from_${n}.mesh" counts)
    same_counts("${counts}" "${medit_counts}" "${n} against the MEDIT file")
    section("${dir}/from_${n}.mesh" Tetrahedra tets)
    expect_equal("${tets}" "${medit_tets}" "the Tetrahedra of ${n} and of the MEDIT file")
  endforeach()
  # Round trips through each writer, from the TetGen files.
  run("${base}.node" "${dir}/out.mesh" ref_counts)
  file(READ "${dir}/out.mesh" ref_text)
  section("${dir}/out.mesh" Vertices ref_vertices)
  section("${dir}/out.mesh" Tetrahedra ref_tets)
  foreach(ext msh node vtu)
    run("${base}.node" "${dir}/out.${ext}" counts)
    run("${dir}/out.${ext}" "${dir}/back_${ext}.mesh" back_counts)
    # Each writer keeps the tetrahedra, the triangles and their references.
    same_counts("${back_counts}" "${ref_counts}" "out.${ext} read back")
    file(READ "${dir}/back_${ext}.mesh" text)
    expect_equal("${text}" "${ref_text}" "out.${ext} read back and out.mesh")
  endforeach()
  # The other encodings of .vtu and the other version of .msh.
  foreach(variant "base64;vtu;--vtu-encoding;base64" "zlib;vtu;--vtu-encoding;zlib" "v22;msh;--msh-version;2.2")
    list(GET variant 0 name)
    list(GET variant 1 ext)
    list(SUBLIST variant 2 2 options)
    run("${base}.node" "${dir}/out_${name}.${ext}" counts ${options})
    run("${dir}/out_${name}.${ext}" "${dir}/back_${name}.mesh" back_counts)
    same_counts("${back_counts}" "${ref_counts}" "out_${name}.${ext} read back")
    file(READ "${dir}/back_${name}.mesh" text)
    expect_equal("${text}" "${ref_text}" "out_${name}.${ext} read back and out.mesh")
  endforeach()
  file(READ "${dir}/out_zlib.vtu" text)
  if(NOT text MATCHES "compressor=\"vtkZLibDataCompressor\"" OR NOT text MATCHES "format=\"binary\"")
    message(FATAL_ERROR "out_zlib.vtu: not base64 of zlib-compressed arrays")
  endif()
  file(STRINGS "${dir}/out_v22.msh" version LIMIT_COUNT 2)
  if(NOT version MATCHES "2\\.2 0 8")
    message(FATAL_ERROR "out_v22.msh: not a Gmsh 2.2 ASCII file: ${version}")
  endif()
  foreach(ext node ele face)
    if(NOT EXISTS "${dir}/out.${ext}")
      message(FATAL_ERROR "-o out.node wrote no out.${ext}")
    endif()
  endforeach()
  # TetGen reads the files written (-r: reconstruct the mesh from out.node and out.ele).
  if(TETGEN)
    execute_process(COMMAND "${TETGEN}" -rQ out WORKING_DIRECTORY "${dir}" RESULT_VARIABLE status
                    OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
    if(NOT status EQUAL 0 OR NOT EXISTS "${dir}/out.1.ele")
      message(FATAL_ERROR "tetgen -rQ out failed (${status}):\n${out}\n${err}")
    endif()
    run("${dir}/out.1" "${dir}/back_tetgen.mesh" counts)
    same_counts("${counts}" "${ref_counts}" "TetGen's out.1 (from out.node, out.ele)" NO_LISTED)
  endif()
  message(STATUS "formats: TetGen files read and round trips exact")
elseif(MODE STREQUAL "meshio")
  execute_process(COMMAND "${PYTHON}" "${CMAKE_CURRENT_LIST_DIR}/convert_with_meshio.py" "${base}.mesh" "${dir}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "meshio conversion failed (${status}):\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
  foreach(f b64z.vtu b64.vtu ascii.vtu raw.vtu raw64z.vtu m41b.msh m41a.msh m22b.msh m22a.msh)
    run("${dir}/${f}" "${dir}/from_${f}.mesh" counts)
    if(f MATCHES "^m41")
      # meshio's Gmsh 4.1 writer keeps the physical groups of the volume entities only.
      same_counts("${counts}" "${medit_counts}" "${f} against the MEDIT file" NO_LISTED)
    else()
      same_counts("${counts}" "${medit_counts}" "${f} against the MEDIT file")
    endif()
    section("${dir}/from_${f}.mesh" Tetrahedra tets)
    expect_equal("${tets}" "${medit_tets}" "the Tetrahedra of ${f} and of the MEDIT file")
  endforeach()
  # meshio reads what the program writes.
  string(REGEX MATCH "^[0-9]+ ([0-9]+)" m "${medit_counts}")
  set(tets "${CMAKE_MATCH_1}")
  foreach(variant "vtu" "msh" "node" "vtu;--vtu-encoding;zlib" "vtu;--vtu-encoding;base64" "msh;--msh-version;2.2")
    list(GET variant 0 ext)
    list(LENGTH variant n)
    set(options "")
    if(n GREATER 1)
      list(SUBLIST variant 1 2 options)
    endif()
    string(REPLACE ";" "" name "${variant}")
    run("${dir}/nonzero.mesh" "${dir}/out_${name}.${ext}" counts ${options})
    set(arg "${dir}/out_${name}.${ext}")
    execute_process(COMMAND "${PYTHON}" "${CMAKE_CURRENT_LIST_DIR}/convert_with_meshio.py" --count "${arg}"
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
    if(NOT status EQUAL 0 OR NOT out MATCHES "tetra ${tets}\n")
      message(FATAL_ERROR "meshio read ${arg}: ${status} '${out}' (expected tetra ${tets})\n${err}")
    endif()
  endforeach()
  message(STATUS "formats: meshio's files read, meshio reads the program's")
elseif(MODE STREQUAL "gmsh")
  file(WRITE "${dir}/two.geo" "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n"
       "Sphere(2) = {0.5, 0.5, 0.5, 0.25};\nBooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; }\n"
       "Physical Volume(10) = {2};\nPhysical Volume(20) = {3};\nPhysical Surface(7) = {Surface{:}};\n"
       "Mesh.MeshSizeMax = 0.15;\n")
  foreach(name msh41 msh41b msh22 msh22b medit)
    if(name STREQUAL "medit")
      set(args -format mesh)
      set(file "${dir}/${name}.mesh")
    else()
      string(SUBSTRING "${name}" 0 5 format)
      set(args -format ${format})
      if(name MATCHES "b$")
        list(APPEND args -bin)
      endif()
      set(file "${dir}/${name}.msh")
    endif()
    execute_process(COMMAND "${GMSH}" two.geo -3 ${args} -o "${file}" WORKING_DIRECTORY "${dir}"
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
    if(NOT status EQUAL 0 OR NOT EXISTS "${file}")
      message(FATAL_ERROR "gmsh two.geo -3 ${args} failed (${status}):\n${out}\n${err}")
    endif()
    run("${file}" "${dir}/from_${name}.mesh" counts)
    section("${dir}/from_${name}.mesh" Tetrahedra t)
    if(name STREQUAL "msh41")
      set(ref_counts "${counts}")
      set(ref_tets "${t}")
      if(NOT counts MATCHES "^[0-9]+ [0-9]+ 2 [1-9]")
        message(FATAL_ERROR "${name}: '${counts}': two subdomains and listed triangles expected")
      endif()
    elseif(name STREQUAL "medit")
      # Gmsh's MEDIT output has the elementary tags as references: the same counts.
      same_counts("${counts}" "${ref_counts}" "Gmsh's MEDIT output against its .msh 4.1" NO_LISTED)
    else()
      same_counts("${counts}" "${ref_counts}" "${name} against .msh 4.1")
      expect_equal("${t}" "${ref_tets}" "the Tetrahedra of ${name} and .msh 4.1")
    endif()
  endforeach()
  # Gmsh reads the program's .msh, 4.1 (the default) and 2.2 (--msh-version 2.2), and saves it in
  # the other version: the same mesh.
  foreach(variant "out;msh22;" "out22;msh41;--msh-version;2.2")
    list(GET variant 0 name)
    list(GET variant 1 format)
    list(SUBLIST variant 2 -1 options)
    list(FILTER options EXCLUDE REGEX "^$")
    run("${dir}/msh41b.msh" "${dir}/${name}.msh" counts ${options})
    execute_process(COMMAND "${GMSH}" "${dir}/${name}.msh" -0 -format ${format} -o "${dir}/${name}_resaved.msh"
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
    if(NOT status EQUAL 0 OR NOT EXISTS "${dir}/${name}_resaved.msh")
      message(FATAL_ERROR "gmsh could not read ${name}.msh (${status}):\n${out}\n${err}")
    endif()
    run("${dir}/${name}_resaved.msh" "${dir}/from_${name}_resaved.mesh" counts)
    same_counts("${counts}" "${ref_counts}" "${name}.msh read by Gmsh and saved as ${format}")
    section("${dir}/from_${name}_resaved.mesh" Tetrahedra t)
    expect_equal("${t}" "${ref_tets}" "the Tetrahedra of ${name}.msh resaved by Gmsh")
  endforeach()
  message(STATUS "formats: Gmsh's files read, Gmsh reads the program's")
else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
