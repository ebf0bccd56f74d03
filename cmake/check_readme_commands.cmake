# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Checks the two set-up commands of README.md (run by ctest as test_readme_commands):
# each marker (<!-- run-command -->, <!-- test-command -->) is followed by a code block of one
# command line; the first one builds and runs the main program where the build puts it; the
# second one builds everything and runs ctest; .ci/run runs the second one.
# Variables: README, CI_SCRIPT, BUILD_DIR, MAIN_PROGRAM (path of the built main program).

cmake_minimum_required(VERSION 3.18)

file(STRINGS "${README}" lines)
function(command_after marker out)
  set(found OFF)
  set(inside OFF)
  set(block "")
  set(count 0)
  foreach(line IN LISTS lines)
    if(NOT found)
      if(line MATCHES "^<!-- ${marker} -->")
        set(found ON)
      endif()
    elseif(NOT inside)
      if(line MATCHES "^```")
        set(inside ON)
      endif()
    else()
      if(line MATCHES "^```")
        break()
      endif()
      if(NOT line STREQUAL "")
        set(block "${line}")
        math(EXPR count "${count} + 1")
      endif()
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "README.md has no <!-- ${marker} --> marker")
  endif()
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "README.md: the block after <!-- ${marker} --> must hold one command line, not ${count}")
  endif()
  set(${out} "${block}" PARENT_SCOPE)
endfunction()

command_after("run-command" run_command)
command_after("test-command" test_command)
message(STATUS "run command: ${run_command}")
message(STATUS "test command: ${test_command}")

foreach(c run_command test_command)
  foreach(part "apt-get update" "apt-get install -y" "libcgal-dev" "libcgal-demo"
               "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release")
    string(FIND "${${c}}" "${part}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "README.md: the ${c} does not contain '${part}'")
    endif()
  endforeach()
endforeach()

# The run command builds the main program and runs it from the path where the build puts it.
if(NOT run_command MATCHES "--target ([A-Za-z0-9_]+)")
  message(FATAL_ERROR "README.md: the run command builds no --target")
endif()
get_filename_component(program_name "${MAIN_PROGRAM}" NAME)
if(NOT CMAKE_MATCH_1 STREQUAL program_name)
  message(FATAL_ERROR "README.md builds --target ${CMAKE_MATCH_1}, the main program is ${program_name}")
endif()
file(RELATIVE_PATH relative "${BUILD_DIR}" "${MAIN_PROGRAM}")
string(FIND "${run_command}" "&& ./build/${relative}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md: the run command does not run ./build/${relative}")
endif()

# The test command builds everything and runs ctest on that build.
foreach(part "cmake --build build -j2" "ctest --test-dir build -j2 --output-on-failure")
  string(FIND "${test_command}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "README.md: the test command does not contain '${part}'")
  endif()
endforeach()

# .ci/run takes its command from the README.
file(READ "${CI_SCRIPT}" ci)
string(FIND "${ci}" "extract_command test-command" at)
if(at EQUAL -1)
  message(FATAL_ERROR ".ci/run does not run the test command of README.md")
endif()
message(STATUS "README.md commands: ok")
