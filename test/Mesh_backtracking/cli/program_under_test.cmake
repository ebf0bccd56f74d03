# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# What the command-line test scripts share (included with include()):
#
#   mb_cli_program(<var>)     sets <var> to the path of backtrack_mesh, read from TOOL_PATH_FILE;
#                             when the program was not built, prints "SKIPPED: ..." (the tests'
#                             SKIP_REGULAR_EXPRESSION) and ends the calling script. A macro, so
#                             that its return() leaves the script that calls it.
#   mb_cli_fresh_dir(<dir>)   makes <dir> an empty folder.

macro(mb_cli_program var)
  if(NOT EXISTS "${TOOL_PATH_FILE}")
    message("SKIPPED: backtrack_mesh was not built (${TOOL_PATH_FILE} not found)")
    return()
  endif()
  file(READ "${TOOL_PATH_FILE}" ${var})
  string(STRIP "${${var}}" ${var})
  if(NOT EXISTS "${${var}}")
    message("SKIPPED: backtrack_mesh was not built (${${var}} not found)")
    return()
  endif()
endmacro()

function(mb_cli_fresh_dir dir)
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}")
endfunction()
