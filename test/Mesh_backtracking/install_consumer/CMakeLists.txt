# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# An outside project that uses the installed Mesh_backtracking package
# (configured and built by the test `test_install_consumer`).

cmake_minimum_required(VERSION 3.18)
project(Mesh_backtracking_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(CGAL_Mesh_backtracking 0.1 REQUIRED)
message(STATUS "CGAL_Mesh_backtracking found in ${CGAL_Mesh_backtracking_DIR}")
message(STATUS "CGAL_Mesh_backtracking version ${CGAL_Mesh_backtracking_VERSION}")

add_executable(mesh_backtracking_consumer main.cpp)
target_link_libraries(mesh_backtracking_consumer PRIVATE CGAL::Mesh_backtracking)
