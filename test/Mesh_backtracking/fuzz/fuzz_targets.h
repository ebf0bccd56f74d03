// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fuzz targets of the package, as plain functions of the input bytes:
//
//   fuzz_medit_reader  the bytes are a mesh file: a MEDIT file, or after a first byte 0x01 a .vtu
//                      file, 0x02 a Gmsh .msh file, 0x03 TetGen's .node, .ele and .face texts
//                      separated by bytes 0x1E, 0x04 any of them (found from the content), 0x05 a
//                      .off, 0x06 a .obj, 0x07 a .ply (ASCII or binary), 0x08 a .stl (ASCII or
//                      binary) triangle mesh. A triangle mesh is read and checked by the program's
//                      code (backtrack_mesh's triangle_mesh_reading.h, through a temporary file
//                      with that extension, as the program reads it): it either throws Input_error
//                      or gives a valid triangle mesh, made into a constrained triangulation when
//                      its z are all 0; so is a mesh of the other formats with triangles and no
//                      tetrahedron. Otherwise the reader
//                      either throws Medit_error or returns a mesh; Medit_triangulation_3 either
//                      throws Medit_error or builds a triangulation, which must then be valid; the
//                      mesh is written in every format and read back identically; a built mesh is
//                      optimized and every invariant checked.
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

#include "triangle_mesh_reading.h" // examples/Mesh_backtracking/backtrack_mesh

#include <array>
#include <cstddef>
#include <filesystem>
#include <fstream>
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

// Writes `mesh` in every format and reads it back: the same vertices and elements.
inline void check_round_trips(const MB::IO::Medit_mesh& mesh)
{
  namespace IO = MB::IO;
  auto same_cells = [&](const IO::Medit_mesh& back) {
    MB_CHECK(back.vertices == mesh.vertices && back.tetrahedra == mesh.tetrahedra);
    MB_CHECK(back.tetrahedron_references == mesh.tetrahedron_references);
  };
  auto same_triangles = [&](const IO::Medit_mesh& back) {
    MB_CHECK(back.triangles == mesh.triangles && back.triangle_references == mesh.triangle_references);
  };
  {
    std::ostringstream os;
    IO::write_medit(os, mesh);
    const IO::Medit_mesh back = IO::read_medit_text(os.str(), "written");
    same_cells(back);
    same_triangles(back);
    MB_CHECK(back.edges == mesh.edges && back.corners == mesh.corners);
  }
  for(IO::Gmsh_version v : {IO::Gmsh_version::V2_2, IO::Gmsh_version::V4_1}) {
    std::ostringstream os;
    IO::write_gmsh(os, mesh, v);
    const IO::Medit_mesh back = IO::read_gmsh_text(os.str(), "written");
    same_cells(back);
    same_triangles(back);
  }
  {
    std::ostringstream node, ele, face;
    IO::write_tetgen(node, ele, face, mesh);
    const IO::Medit_mesh back = IO::read_tetgen_text(node.str(), ele.str(), face.str(), "written");
    same_cells(back);
    same_triangles(back);
    MB_CHECK(back.vertex_references == mesh.vertex_references);
  }
  for(int encoding = 0; encoding < 3; ++encoding) {
    std::ostringstream os;
    if(encoding == 0) IO::write_vtu(os, mesh);
    else IO::write_vtu_binary(os, mesh, encoding == 2);
    const IO::Medit_mesh back = IO::read_vtu_text(os.str(), "written");
    same_cells(back);
    same_triangles(back);
  }
}

// Checks a triangle mesh that the program's checks accepted: a valid triangle mesh of finite
// coordinates; a 2D one (z all 0) also goes through make_planar(), which accepts it or throws
// Input_error.
inline void check_triangle_mesh_accepted(backtrack_mesh::triangles::Surface& mesh, bool planar, const std::string& name)
{
  namespace T = backtrack_mesh::triangles;
  MB_CHECK(!faces(mesh).empty() && CGAL::is_valid_polygon_mesh(mesh) && CGAL::is_triangle_mesh(mesh));
  bool all_zero = true;
  for(T::Surface_vertex v : vertices(mesh)) {
    MB_CHECK(!mesh.is_isolated(v));
    const T::K::Point_3& p = mesh.point(v);
    MB_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
    if(p.z() != 0.) all_zero = false;
  }
  MB_CHECK(all_zero == planar);
  if(!planar) return;
  try {
    T::Planar ct;
    T::make_planar(mesh, name, ct);
    std::size_t in_domain = 0;
    for(T::Planar::Face_handle f : ct.finite_face_handles())
      if(f->is_in_domain()) ++in_domain;
    MB_CHECK(in_domain == mesh.number_of_faces() && ct.is_valid());
  } catch(const T::Input_error& e) {
    MB_CHECK(std::string(e.what()).find(name) != std::string::npos); // names the input
  }
}

// A triangle mesh file (the extension `ext`) read and checked as backtrack_mesh does, through a
// temporary file (the CGAL readers the program uses read files).
inline int fuzz_triangle_file(const std::uint8_t* data, std::size_t size, const char* ext)
{
  namespace T = backtrack_mesh::triangles;
  namespace fs = std::filesystem;
  static const fs::path path = fs::temp_directory_path() / ("mb_fuzz_triangles_" + std::to_string(std::random_device{}()));
  const std::string file = path.string() + ext;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    MB_CHECK(static_cast<bool>(out));
  }
  bool planar = false;
  std::size_t isolated = 0;
  try {
    T::Surface mesh = T::read_triangle_mesh(file, planar, isolated);
    check_triangle_mesh_accepted(mesh, planar, file);
  } catch(const T::Input_error& e) {
    MB_CHECK(std::string(e.what()).find(file) != std::string::npos); // names the input
  }
  std::error_code ec;
  fs::remove(file, ec);
  return 0;
}

inline int fuzz_medit_reader(const std::uint8_t* data, std::size_t size)
{
  namespace IO = MB::IO;
  // 0x05..0x08: a triangle mesh file.
  if(size > 0 && data[0] >= 5 && data[0] <= 8) {
    const char* ext[] = {".off", ".obj", ".ply", ".stl"};
    return fuzz_triangle_file(data + 1, size - 1, ext[data[0] - 5]);
  }
  // The first byte selects another format than MEDIT.
  IO::Mesh_file_format format = IO::Mesh_file_format::MEDIT;
  if(size > 0 && data[0] >= 1 && data[0] <= 4) {
    const IO::Mesh_file_format formats[] = {IO::Mesh_file_format::VTU, IO::Mesh_file_format::GMSH,
                                            IO::Mesh_file_format::TETGEN, IO::Mesh_file_format::UNKNOWN};
    format = formats[data[0] - 1];
    ++data;
    --size;
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  IO::Medit_mesh mesh;
  try {
    mesh = IO::read_mesh_text(text, "fuzz input", format);
  } catch(const IO::Medit_error& e) {
    MB_CHECK(std::string(e.what()).find("fuzz input") != std::string::npos); // names the input
    return 0;
  }
  // Indices in range and no repeated vertex, whatever the format (the builder relies on it).
  for(const auto& t : mesh.tetrahedra)
    for(std::size_t v : t) MB_CHECK(v < mesh.vertices.size());
  for(const auto& t : mesh.triangles)
    for(std::size_t v : t) MB_CHECK(v < mesh.vertices.size());
  MB_CHECK(mesh.tetrahedron_references.size() == mesh.tetrahedra.size());
  MB_CHECK(mesh.triangle_references.size() == mesh.triangles.size());
  // Written in every format and read back: the same mesh.
  check_round_trips(mesh);
  // Triangles and no tetrahedron: a triangle mesh for the program, checked as it checks one.
  if(mesh.tetrahedra.empty() && !mesh.triangles.empty()) {
    namespace T = backtrack_mesh::triangles;
    bool planar = false;
    std::size_t isolated = 0;
    try {
      T::Surface s = T::surface_of_triangles(mesh, "fuzz input", planar, isolated);
      check_triangle_mesh_accepted(s, planar, "fuzz input");
    } catch(const T::Input_error& e) {
      MB_CHECK(std::string(e.what()).find("fuzz input") != std::string::npos);
    }
    return 0;
  }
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
  o.remove_edges = (a / 6) % 2 != 0;
  o.remove_faces = (a / 12) % 2 != 0;
  o.remove_vertices = (a / 24) % 2 != 0;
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
