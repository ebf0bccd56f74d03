# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Locates the data files used by tests, examples and benchmarks and sets
# `MESH_BACKTRACKING_DATA_DIR` to a folder that holds `meshes/*.off`, `images/*.inr.gz`, ...
#
# By default, CGAL's data archive shipped by Debian's `libcgal-demo`
# (`MESH_BACKTRACKING_DATA_ARCHIVE`) is extracted once, at configure time, into
# `${CMAKE_BINARY_DIR}/cgal-data`. Set `MESH_BACKTRACKING_DATA_DIR` to an existing folder to
# use other data. When no data is found, `MESH_BACKTRACKING_DATA_DIR` is empty and the tests
# that need data are not registered.

set(MESH_BACKTRACKING_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
    CACHE FILEPATH "Archive of CGAL's data files (Debian package libcgal-demo)")
set(MESH_BACKTRACKING_DATA_DIR "" CACHE PATH
    "Folder with the data files (meshes/, images/); empty: extract MESH_BACKTRACKING_DATA_ARCHIVE")

if(NOT MESH_BACKTRACKING_DATA_DIR OR NOT IS_DIRECTORY "${MESH_BACKTRACKING_DATA_DIR}")
  set(_mb_data_root "${CMAKE_BINARY_DIR}/cgal-data")
  set(_mb_data_stamp "${_mb_data_root}/.extracted")
  if(EXISTS "${_mb_data_stamp}" AND IS_DIRECTORY "${_mb_data_root}/data")
    set(MESH_BACKTRACKING_DATA_DIR "${_mb_data_root}/data" CACHE PATH "" FORCE)
  elseif(EXISTS "${MESH_BACKTRACKING_DATA_ARCHIVE}")
    message(STATUS "Mesh_backtracking: extracting ${MESH_BACKTRACKING_DATA_ARCHIVE} into ${_mb_data_root}")
    file(REMOVE_RECURSE "${_mb_data_root}")
    file(ARCHIVE_EXTRACT INPUT "${MESH_BACKTRACKING_DATA_ARCHIVE}" DESTINATION "${_mb_data_root}")
    if(IS_DIRECTORY "${_mb_data_root}/data")
      file(TOUCH "${_mb_data_stamp}")
      set(MESH_BACKTRACKING_DATA_DIR "${_mb_data_root}/data" CACHE PATH "" FORCE)
    else()
      message(WARNING "Mesh_backtracking: ${MESH_BACKTRACKING_DATA_ARCHIVE} has no data/ folder")
      set(MESH_BACKTRACKING_DATA_DIR "" CACHE PATH "" FORCE)
    endif()
  else()
    message(WARNING "Mesh_backtracking: no data found (install the Debian package libcgal-demo or "
                    "set MESH_BACKTRACKING_DATA_DIR); tests that need data files are skipped")
    set(MESH_BACKTRACKING_DATA_DIR "" CACHE PATH "" FORCE)
  endif()
endif()

if(MESH_BACKTRACKING_DATA_DIR)
  message(STATUS "Mesh_backtracking: data files in ${MESH_BACKTRACKING_DATA_DIR}")
endif()
