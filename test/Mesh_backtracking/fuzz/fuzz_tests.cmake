# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The fuzz targets (fuzz_targets.h). Included from test/Mesh_backtracking/CMakeLists.txt after
# mesh_backtracking_add_test() is defined.
#
# - Always: `fuzz_replay` runs the committed corpus and the regression inputs of each target as
#   tests of the suite (fuzz_regressions_medit_reader, fuzz_regressions_optimizer).
# - With MESH_BACKTRACKING_BUILD_FUZZERS=ON and Clang: the libFuzzer programs fuzz_medit_reader
#   and fuzz_optimizer (with AddressSanitizer and UndefinedBehaviorSanitizer), run by
#   fuzz/run_fuzzers.sh.

set(_mb_fuzz_dir "${CMAKE_CURRENT_LIST_DIR}")

mesh_backtracking_add_test(fuzz_replay
  SOURCES "${_mb_fuzz_dir}/fuzz_replay.cpp"
  TEST_NAME fuzz_regressions_medit_reader
  ARGS medit_reader "${_mb_fuzz_dir}/corpus/medit_reader" "${_mb_fuzz_dir}/regressions/medit_reader"
  LABELS fuzz
  TIMEOUT 600)
# triangle_mesh_reading.h: the program's reading and checking of triangle meshes.
set(_mb_fuzz_program_dir "${_mb_fuzz_dir}/../../../examples/Mesh_backtracking/backtrack_mesh")
target_include_directories(fuzz_replay PRIVATE "${_mb_fuzz_dir}" "${_mb_fuzz_program_dir}")
add_test(NAME fuzz_regressions_optimizer
  COMMAND fuzz_replay optimizer "${_mb_fuzz_dir}/corpus/optimizer" "${_mb_fuzz_dir}/regressions/optimizer")
set_tests_properties(fuzz_regressions_optimizer PROPERTIES TIMEOUT 600 LABELS "Mesh_backtracking;fuzz")
# Not vacuous: each replays at least one input.
foreach(target medit_reader optimizer)
  set_tests_properties(fuzz_regressions_${target} PROPERTIES
    PASS_REGULAR_EXPRESSION "[1-9][0-9]* inputs of ${target} replayed")
endforeach()

if(MESH_BACKTRACKING_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MESH_BACKTRACKING_BUILD_FUZZERS needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  foreach(target medit_reader optimizer)
    add_executable(fuzz_${target} "${_mb_fuzz_dir}/fuzz_${target}.cpp")
    target_link_libraries(fuzz_${target} PRIVATE CGAL::Mesh_backtracking)
    target_include_directories(fuzz_${target} PRIVATE "${_mb_fuzz_dir}" "${MESH_BACKTRACKING_TEST_INCLUDE_DIR}"
                                                        "${_mb_fuzz_program_dir}")
    target_compile_options(fuzz_${target} PRIVATE -O1 -g -UNDEBUG -fsanitize=fuzzer,address,undefined
                                                  -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
