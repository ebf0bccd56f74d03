# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Runs `backtrack_mesh --demo` twice with every output (.mesh, .vtu, JSON and CSV reports, and the
# histogram when gnuplot is installed) and checks that the outputs exist, that the printed report
# has the before/after table and the statistics, and that the two meshes are the same bytes.
#
#   cmake -DTOOL_PATH_FILE=<file holding the program's path> -DWORK_DIR=<folder> -P demo.cmake

cmake_minimum_required(VERSION 3.18)
include("${CMAKE_CURRENT_LIST_DIR}/program_under_test.cmake")
mb_cli_program(tool)
mb_cli_fresh_dir("${WORK_DIR}")
find_program(gnuplot gnuplot)

foreach(run 1 2)
  set(args --demo -o "${WORK_DIR}/demo${run}.mesh" --report-json "${WORK_DIR}/demo${run}.json"
           --report-csv "${WORK_DIR}/demo${run}.csv")
  if(gnuplot)
    list(APPEND args --histogram "${WORK_DIR}/demo${run}.svg")
  endif()
  execute_process(COMMAND "${tool}" ${args} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 500)
  message("${out}${err}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "backtrack_mesh --demo failed: ${status}")
  endif()
  foreach(pattern "before +after +change" "number of tetrahedra" "alpha < 0\\.1" "regions re-meshed"
                  "ill-shaped before/after" "wrote .*demo${run}\\.mesh")
    if(NOT out MATCHES "${pattern}")
      message(FATAL_ERROR "the output does not match '${pattern}'")
    endif()
  endforeach()
  foreach(f demo${run}.mesh demo${run}.json demo${run}.csv)
    if(NOT EXISTS "${WORK_DIR}/${f}")
      message(FATAL_ERROR "no ${f}")
    endif()
  endforeach()
  if(gnuplot AND NOT EXISTS "${WORK_DIR}/demo${run}.svg")
    message(FATAL_ERROR "no histogram")
  endif()
endforeach()
file(SHA256 "${WORK_DIR}/demo1.mesh" h1)
file(SHA256 "${WORK_DIR}/demo2.mesh" h2)
if(NOT h1 STREQUAL h2)
  message(FATAL_ERROR "two runs of --demo wrote different meshes")
endif()
# The .vtu output of the same run.
execute_process(COMMAND "${tool}" --demo -o "${WORK_DIR}/demo.vtu" --quiet RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 500)
if(NOT status EQUAL 0 OR NOT EXISTS "${WORK_DIR}/demo.vtu" OR NOT out STREQUAL "" OR NOT err STREQUAL "")
  message(FATAL_ERROR "backtrack_mesh --demo -o demo.vtu --quiet: status ${status}, output '${out}${err}'")
endif()
file(GLOB left "${WORK_DIR}/.*")
if(left)
  message(FATAL_ERROR "temporary files left: ${left}")
endif()
