# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Writes the TetGen meshes of the Triangulation_3 tests: copies libcgal-demo surfaces into OUT_DIR
# and runs TetGen on them (TetGen writes next to its input), as
#   NAME_pY.1.mesh  from `tetgen -pgYQ NAME_pY.off`        (no quality: full of slivers)
#   NAME_q.1.mesh   from `tetgen -pq1.414gYQ NAME_q.off`    (a quality mesh)
# for NAME in SURFACES (a comma-separated list, e.g. elephant,fandisk).
#
#   cmake -DTETGEN=<tetgen> -DDATA_DIR=<folder with meshes/> -DOUT_DIR=<folder>
#         -DSURFACES=elephant,fandisk -P make_tetgen_meshes.cmake

cmake_minimum_required(VERSION 3.18)
file(MAKE_DIRECTORY "${OUT_DIR}")
string(REPLACE "," ";" surfaces "${SURFACES}")
foreach(name IN LISTS surfaces)
  set(surface "${DATA_DIR}/meshes/${name}.off")
  if(NOT EXISTS "${surface}")
    message(FATAL_ERROR "no surface ${surface}")
  endif()
  foreach(kind pY q)
    if(kind STREQUAL "pY")
      set(switches -pgYQ)
    else()
      set(switches -pq1.414gYQ)
    endif()
    set(off "${OUT_DIR}/${name}_${kind}.off")
    file(REMOVE "${OUT_DIR}/${name}_${kind}.1.mesh")
    configure_file("${surface}" "${off}" COPYONLY)
    execute_process(COMMAND "${TETGEN}" ${switches} "${off}" WORKING_DIRECTORY "${OUT_DIR}"
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
    if(NOT status EQUAL 0 OR NOT EXISTS "${OUT_DIR}/${name}_${kind}.1.mesh")
      message(FATAL_ERROR "tetgen ${switches} ${off} failed (${status}):\n${out}\n${err}")
    endif()
    message(STATUS "tetgen ${switches} ${name}_${kind}.off -> ${name}_${kind}.1.mesh")
  endforeach()
endforeach()
