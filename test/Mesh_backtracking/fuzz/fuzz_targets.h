// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fuzz targets of the package, as plain functions of the input bytes:
//
//   fuzz_medit_reader  the bytes are a MEDIT file: read_medit_text() either throws Medit_error or
//                      returns a mesh; Medit_triangulation_3 either throws Medit_error or builds a
//                      triangulation, which must then be valid; the mesh is written and read back
//                      identically; a built mesh is optimized and every invariant checked.
//   fuzz_optimizer     the bytes are decoded into a small mesh (the Delaunay tetrahedralization of
//                      perturbed lattice points, subdomains, listed constraints) and a set of
//                      options; the mesh is optimized and every invariant checked.
//
// Any other exception, a failed check, a crash or a sanitizer report is a bug. The functions are
// called by libFuzzer (fuzz_medit_reader.cpp, fuzz_optimizer.cpp, built with Clang and
// MESH_BACKTRACKING_BUILD_FUZZERS) and by fuzz_replay.cpp, which runs the committed corpus and
// regression inputs in the test suite.
#ifndef MESH_BACKTRACKING_FUZZ_TARGETS_H
#define MESH_BACKTRACKING_FUZZ_TARGETS_H

#include "robustness_3.h"
#include "test_check.h"

#include <CGAL/Mesh_backtracking/IO/medit.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace mb_fuzz {

namespace MB = CGAL::Mesh_backtracking;

// Reads the bytes from the front; zeros once they are used up.
struct Byte_reader
{
  const std::uint8_t* data;
  std::size_t size, pos = 0;
  Byte_reader(const std::uint8_t* d, std::size_t n) : data(d), size(n) {}
  std::uint8_t byte() { return pos < size ? data[pos++] : 0; }
  bool empty() const { return pos >= size; }
};

inline int fuzz_medit_reader(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  MB::IO::Medit_mesh mesh;
  try {
    mesh = MB::IO::read_medit_text(text, "fuzz input");
  } catch(const MB::IO::Medit_error& e) {
    MB_CHECK(std::string(e.what()).find("fuzz input") != std::string::npos); // names the input
    return 0;
  }
  // Written and read back: the same mesh.
  std::ostringstream os;
  MB::IO::write_medit(os, mesh);
  const MB::IO::Medit_mesh back = MB::IO::read_medit_text(os.str(), "written");
  MB_CHECK(back.vertices == mesh.vertices && back.tetrahedra == mesh.tetrahedra);
  MB_CHECK(back.tetrahedron_references == mesh.tetrahedron_references);
  MB_CHECK(back.triangles == mesh.triangles && back.edges == mesh.edges && back.corners == mesh.corners);
  // Built (or refused with Medit_error), then optimized with every invariant checked. Only small
  // meshes are optimized, to keep each input fast.
  if(mesh.tetrahedra.size() > 2000) return 0;
  mb_test::Run_options o;
  o.max_expansions = 8;
  mb_test::optimize_and_check(mesh, o);
  return 0;
}

inline int fuzz_optimizer(const std::uint8_t* data, std::size_t size)
{
  Byte_reader in(data, size);
  // Options.
  mb_test::Run_options o;
  const std::uint8_t a = in.byte(), b = in.byte(), c = in.byte(), d = in.byte();
  o.measure = a % 3;
  o.threshold = (a / 3) % 2 ? -1. : 0.05 + 0.6 * b / 255.;
  o.max_expansions = c % 32;
  o.placement = (c & 32) ? MB::Vertex_placement::CENTROID : MB::Vertex_placement::OPTIMIZED;
  o.region = (c >> 6) == 0 ? MB::Initial_region::ELEMENT_ONLY
                           : ((c >> 6) == 1 ? MB::Initial_region::FACET_AND_EDGE_NEIGHBORS
                                            : MB::Initial_region::FACET_NEIGHBORS);
  o.requeue = (d & 1) != 0;
  o.from_boundary_vertex = (d & 2) != 0;
  o.expand_when_not_better = (d & 4) != 0;
  o.passes = 1 + (d >> 3) % 3;
  if(d & 128) o.stop_after = 1 + in.byte() % 32;
  // The mesh: an n x n x n lattice (n = 2..5) of spacing 16; each point moved by the next three
  // bytes (signed, so the lattice becomes slivers or nearly flat cells), then scaled by a power
  // of ten and moved; subdomains by up to two planes; listed constraints.
  const std::uint8_t g = in.byte(), s = in.byte(), l = in.byte();
  const int n = 2 + g % 4;
  std::vector<std::array<double, 3>> points;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k) {
        const double dx = static_cast<std::int8_t>(in.byte()) / 8., dy = static_cast<std::int8_t>(in.byte()) / 8.,
                     dz = static_cast<std::int8_t>(in.byte()) / 8.;
        points.push_back({16. * i + dx, 16. * j + dy, 16. * k + dz});
      }
  const double scale = std::pow(10., static_cast<int>(s % 16) * 25 - 200); // 1e-200 .. 1e+175
  const double offset = (s & 16) ? 1e6 * scale * 1e3 : 0.;
  for(auto& p : points)
    for(double& x : p) x = x * scale + offset;
  std::vector<std::array<double, 4>> planes;
  if(g & 4) planes.push_back({1., 0., 0., (8. * n) * scale + offset});
  if(g & 8) planes.push_back({1., 1., 1., (24. * n) * scale + 3 * offset});
  const mb_test::Listed_constraints listed{static_cast<std::size_t>(l % 8), static_cast<std::size_t>((l >> 3) % 4),
                                           static_cast<std::size_t>(l >> 5)};
  std::mt19937_64 rng(g * 65536u + s * 256u + l);
  const MB::IO::Medit_mesh mesh = mb_test::delaunay_mesh(points, planes, listed, rng, "fuzz mesh");
  if(mesh.tetrahedra.empty()) return 0;
  const mb_test::Run_result r = mb_test::optimize_and_check(mesh, o);
  MB_CHECK_MSG(r.built, "a Delaunay mesh was refused by the builder");
  return 0;
}

} // namespace mb_fuzz

#endif
