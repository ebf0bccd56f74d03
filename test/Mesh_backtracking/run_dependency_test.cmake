# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The tests whose dependency is missing (cmake/MeshBacktrackingTesting.cmake): configures the
# test folder on its own (no build) with CGAL's data archive, then TBB, made unfindable, and checks
#  - where the Debian package is installed (its file exists), that the configuration fails and
#    names the package;
#  - where it is not (its file set to nothing), or with MESH_BACKTRACKING_ALLOW_SKIPPED_TESTS, that
#    the configuration succeeds and ctest reports the tests that need it as not run, by name.
#
#   cmake -DSOURCE_DIR=<test/Mesh_backtracking> -DWORK_DIR=<folder> -DDATA_DIR=<data folder>
#         -DGENERATOR=<generator> -DCXX_COMPILER=<compiler> -DCGAL_DIR=<dir> -P run_dependency_test.cmake

cmake_minimum_required(VERSION 3.18)

set(common -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCGAL_DIR=${CGAL_DIR}")

# configure(<name> <expect success> <ctest regex or ""> <expected output regex> <options>...)
function(configure name succeed tests expect)
  set(dir "${WORK_DIR}/${name}")
  file(REMOVE_RECURSE "${dir}")
  execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${dir}" ${common} ${ARGN}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  if(succeed AND NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: the configuration failed:\n${out}\n${err}")
  elseif(NOT succeed AND status EQUAL 0)
    message(FATAL_ERROR "${name}: the configuration succeeded; it must fail where the package is installed:\n${err}")
  endif()
  string(REGEX REPLACE "[ \t\r\n]+" " " text "${out} ${err}") # messages are wrapped
  if(NOT text MATCHES "${expect}")
    message(FATAL_ERROR "${name}: the output does not match '${expect}':\n${out}\n${err}")
  endif()
  message(STATUS "${name}: configuration ${status}, as expected")
  if(tests)
    execute_process(COMMAND "${CMAKE_CTEST_COMMAND}" --test-dir "${dir}" -R "${tests}"
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
    # Each placeholder is reported as skipped, and the summary lists it among the tests not run.
    string(REGEX MATCHALL "[^\n]*\\*\\*\\*Skipped[^\n]*" skipped "${out}")
    list(LENGTH skipped n)
    if(n EQUAL 0 OR NOT out MATCHES "The following tests did not run:")
      message(FATAL_ERROR "${name}: ctest does not report the tests '${tests}' as not run:\n${out}\n${err}")
    endif()
    message(STATUS "${name}: ${n} tests reported as skipped:\n${skipped}")
  endif()
endfunction()

set(no_data "-DMESH_BACKTRACKING_DATA_ARCHIVE=${WORK_DIR}/no-such-archive.tar.gz" "-DMESH_BACKTRACKING_DATA_DIR=")
set(data "-DMESH_BACKTRACKING_DATA_DIR=${DATA_DIR}")
set(no_tbb -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON)
if(NOT DATA_DIR) # no data here either: the TBB cases must not stop at the data
  set(data ${no_data} -DMESH_BACKTRACKING_DEBIAN_FILE_DATA=)
endif()

if(EXISTS /usr/share/doc/libcgal-dev/data.tar.gz)
  configure(data_missing FALSE "" "although the Debian package libcgal-demo is installed .*the tests test_c3t3_implicit cannot run" ${no_data})
else()
  message(STATUS "data_missing: libcgal-demo is not installed here, not checked")
endif()
configure(data_missing_not_debian TRUE "^(test_c3t3_polyhedral|test_c3t3_implicit|test_surface_mesh)$"
          "no data files .*registered as skipped" ${no_data} -DMESH_BACKTRACKING_DEBIAN_FILE_DATA=)
if(EXISTS /usr/include/tbb/tbb.h)
  configure(tbb_missing FALSE "" "although the Debian package libtbb-dev is installed .*test_c3t3_implicit_parallel_mode"
            ${data} ${no_tbb})
endif()
configure(tbb_missing_allowed TRUE "^(test_c3t3_implicit_parallel_mode|backtrack_mesh_cli_threads)$"
          "TBB not found.*registered as skipped" ${data} ${no_tbb} -DMESH_BACKTRACKING_ALLOW_SKIPPED_TESTS=ON)
