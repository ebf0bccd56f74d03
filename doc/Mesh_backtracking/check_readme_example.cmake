# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Checks that the usage example of README.md is the code of the example it comes from: the lines
# between the two `//! [usage]` markers of EXAMPLE (without their indentation of two spaces) must
# appear, unchanged and in one piece, in the ```cpp block that follows the marker
# <!-- usage-example --> in README. Prints "SKIPPED: ..." (the test's skip expression) when the
# README has no such marker.
#
#   cmake -DREADME=<README.md> -DEXAMPLE=<example.cpp> -P check_readme_example.cmake

cmake_minimum_required(VERSION 3.18)

file(READ "${EXAMPLE}" example)
set(marker "//! [usage]")
string(FIND "${example}" "${marker}" first)
if(first EQUAL -1)
  message(FATAL_ERROR "${EXAMPLE} has no ${marker} marker")
endif()
string(LENGTH "${marker}" marker_length)
math(EXPR start "${first} + ${marker_length} + 1")
string(SUBSTRING "${example}" ${start} -1 rest)
string(FIND "${rest}" "${marker}" second)
if(second EQUAL -1)
  message(FATAL_ERROR "${EXAMPLE} has a single ${marker} marker")
endif()
string(SUBSTRING "${rest}" 0 ${second} snippet)
string(REGEX REPLACE "[ ]+$" "" snippet "${snippet}")        # the indentation of the end marker
string(REPLACE "\n  " "\n" snippet "\n${snippet}")          # two spaces of indentation
string(SUBSTRING "${snippet}" 1 -1 snippet)
string(REGEX REPLACE "[ ]+\n" "\n" snippet "${snippet}")

file(READ "${README}" readme)
string(FIND "${readme}" "<!-- usage-example -->" at)
if(at EQUAL -1)
  message("SKIPPED: ${README} has no <!-- usage-example --> block")
  return()
endif()
string(SUBSTRING "${readme}" ${at} -1 readme)
string(FIND "${readme}" "```cpp\n" open)
if(open EQUAL -1)
  message(FATAL_ERROR "${README}: no ```cpp block after <!-- usage-example -->")
endif()
math(EXPR open "${open} + 7")
string(SUBSTRING "${readme}" ${open} -1 readme)
string(FIND "${readme}" "```" close)
string(SUBSTRING "${readme}" 0 ${close} block)
string(REGEX REPLACE "[ ]+\n" "\n" block "${block}")

string(FIND "${block}" "${snippet}" found)
if(found EQUAL -1)
  message(FATAL_ERROR "The usage example of ${README} is not the code of ${EXAMPLE} between its "
                      "${marker} markers, which is:\n${snippet}\nThe README block is:\n${block}")
endif()
message(STATUS "The usage example of README.md is the code of ${EXAMPLE}")
