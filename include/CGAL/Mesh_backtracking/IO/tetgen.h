// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#include <CGAL/Mesh_backtracking/IO/medit.h>

#ifndef CGAL_MESH_BACKTRACKING_IO_TETGEN_H
#define CGAL_MESH_BACKTRACKING_IO_TETGEN_H

#include <CGAL/Mesh_backtracking/IO/format_helpers.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

/// \file tetgen.h
/// Reading and writing TetGen's `.node`, `.ele` and `.face` files of tetrahedral meshes.

namespace CGAL {
namespace Mesh_backtracking {
namespace IO {
namespace internal {

// The records of a TetGen file: one per non-empty line, `#` starting a comment.
class Tetgen_lines
{
public:
  Tetgen_lines(const std::string& text, const std::string& name) : m_text(text), m_name(name)
  {
    if(text.find('\0') != std::string::npos) fail(Medit_error::UNKNOWN_FORMAT, 1, "binary file: not a TetGen file");
  }
  // The tokens of the next record; false at the end.
  bool next(std::vector<std::string_view>& tokens)
  {
    tokens.clear();
    while(m_pos < m_text.size()) {
      std::size_t e = m_text.find('\n', m_pos);
      if(e == std::string::npos) e = m_text.size();
      std::string_view line(m_text.data() + m_pos, e - m_pos);
      m_pos = e + 1;
      m_line = m_next_line++;
      const std::size_t hash = line.find('#');
      if(hash != std::string_view::npos) line = line.substr(0, hash);
      std::size_t i = 0;
      while(i < line.size()) {
        while(i < line.size() && (Byte_cursor::is_space(line[i]) || line[i] == ',')) ++i;
        const std::size_t b = i;
        while(i < line.size() && !Byte_cursor::is_space(line[i]) && line[i] != ',') ++i;
        if(i > b) tokens.push_back(line.substr(b, i - b));
      }
      if(!tokens.empty()) return true;
    }
    m_line = m_next_line;
    return false;
  }
  std::size_t line() const { return m_line; }
  std::size_t size() const { return m_text.size(); }
  [[noreturn]] void fail(Medit_error::Kind kind, std::size_t line, const std::string& problem) const
  {
    throw Medit_error(kind, m_name, line, problem);
  }
  long long integer(std::string_view t, const std::string& what) const
  {
    long long v = 0;
    if(!parse_integer(t, v)) fail(Medit_error::SYNTAX, m_line, "expected " + what + ", found " + quote(t));
    return v;
  }
  double real(std::string_view t, const std::string& what) const
  {
    double v = 0.;
    const int r = parse_double(t, v);
    if(r == 1) fail(Medit_error::SYNTAX, m_line, "expected " + what + ", found " + quote(t));
    if(r == 2 || !std::isfinite(v)) fail(Medit_error::INVALID_GEOMETRY, m_line, "non-finite " + what + " " + quote(t));
    return v;
  }
  int reference(std::string_view t, const std::string& what) const
  {
    int r = 0;
    if(!reference_of_double(real(t, what), r)) fail(Medit_error::SYNTAX, m_line, what + " " + quote(t) + " is not an integer reference");
    return r;
  }
  std::size_t count(std::string_view t, const std::string& what) const
  {
    const long long v = integer(t, what);
    if(v < 0) fail(Medit_error::SYNTAX, m_line, "negative " + what + ": " + std::to_string(v));
    if(static_cast<unsigned long long>(v) > m_text.size() / 2)
      fail(Medit_error::SYNTAX, m_line, what + " " + std::to_string(v) + ": that many cannot fit in the file (truncated file?)");
    return static_cast<std::size_t>(v);
  }
  const std::string& name() const { return m_name; }

private:
  const std::string& m_text;
  std::string m_name;
  std::size_t m_pos = 0, m_line = 0, m_next_line = 1;
};

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingIO

reads a TetGen mesh from the texts of its `.node`, `.ele` and (optional, empty when absent)
`.face` files, named `base` + `.node`, ... in messages. The indexing (0- or 1-based) is that of
the first point of `.node`; the numbers of each file must run consecutively from it. The first
attribute of a tetrahedron (`-A` region attributes) is its reference, the boundary marker of a
face or of a point is its reference; other attributes are ignored. Second-order tetrahedra
(10 nodes per tetrahedron) are read as their four corners.

\throws Medit_error on any problem, with the file and line
*/
inline Medit_mesh read_tetgen_text(const std::string& node_text, const std::string& ele_text, const std::string& face_text,
                                   const std::string& base)
{
  Medit_mesh mesh;
  mesh.name = base + ".node";
  std::vector<std::string_view> t;
  long long first = 0;
  {
    internal::Tetgen_lines in(node_text, base + ".node");
    if(!in.next(t)) throw Medit_error(Medit_error::EMPTY, in.name(), 1, "empty file");
    if(t.size() != 4)
      in.fail(Medit_error::SYNTAX, in.line(), "the first line of a .node file is '<points> <dimension> <attributes> <boundary markers>' (4 numbers, found " + std::to_string(t.size()) + ")");
    const std::size_t n = in.count(t[0], "number of points");
    const long long dim = in.integer(t[1], "the dimension");
    if(dim != 3) in.fail(Medit_error::UNKNOWN_FORMAT, in.line(), "dimension " + std::to_string(dim) + ": only 3D meshes are supported");
    const std::size_t attributes = in.count(t[2], "number of attributes");
    const long long markers = in.integer(t[3], "the boundary marker flag (0 or 1)");
    if(markers != 0 && markers != 1) in.fail(Medit_error::SYNTAX, in.line(), "boundary marker flag " + std::to_string(markers) + " (0 or 1 expected)");
    const std::size_t fields = 4 + attributes + static_cast<std::size_t>(markers);
    mesh.vertices.reserve((std::min)(n, std::size_t(1) << 16));
    for(std::size_t i = 0; i < n; ++i) {
      if(!in.next(t))
        in.fail(Medit_error::SYNTAX, in.line(), "truncated file: " + std::to_string(i) + " of " + std::to_string(n) + " points read");
      if(t.size() != fields)
        in.fail(Medit_error::SYNTAX, in.line(), "point line with " + std::to_string(t.size()) + " numbers, " + std::to_string(fields) + " expected");
      const long long id = in.integer(t[0], "a point number");
      if(i == 0) {
        if(id != 0 && id != 1) in.fail(Medit_error::INVALID_INDEX, in.line(), "the first point is numbered " + std::to_string(id) + " (0 or 1 expected)");
        first = id;
      } else if(id != first + static_cast<long long>(i))
        in.fail(Medit_error::INVALID_INDEX, in.line(), "point number " + std::to_string(id) + ", " + std::to_string(first + static_cast<long long>(i)) + " expected (consecutive numbers)");
      std::array<double, 3> p;
      for(int k = 0; k < 3; ++k) p[k] = in.real(t[1 + k], "coordinate");
      mesh.vertices.push_back(p);
      mesh.vertex_references.push_back(markers ? in.reference(t.back(), "boundary marker") : 0);
      mesh.vertex_lines.push_back(in.line());
    }
    if(in.next(t)) in.fail(Medit_error::SYNTAX, in.line(), "more points than the " + std::to_string(n) + " announced");
  }
  auto index = [&](internal::Tetgen_lines& in, std::string_view s) -> std::size_t {
    const long long v = in.integer(s, "a point number");
    if(v < first || v - first >= static_cast<long long>(mesh.vertices.size()))
      in.fail(Medit_error::INVALID_INDEX, in.line(),
              "point number " + std::to_string(v) + " out of range (" + std::to_string(first) + " to " +
                std::to_string(first + static_cast<long long>(mesh.vertices.size()) - 1) + ")");
    return static_cast<std::size_t>(v - first);
  };
  {
    internal::Tetgen_lines in(ele_text, base + ".ele");
    if(!in.next(t)) throw Medit_error(Medit_error::EMPTY, in.name(), 1, "empty file");
    if(t.size() != 3)
      in.fail(Medit_error::SYNTAX, in.line(), "the first line of a .ele file is '<tetrahedra> <nodes per tetrahedron> <attributes>' (3 numbers, found " + std::to_string(t.size()) + ")");
    const std::size_t n = in.count(t[0], "number of tetrahedra");
    const long long nodes = in.integer(t[1], "the number of nodes per tetrahedron");
    if(nodes != 4 && nodes != 10) in.fail(Medit_error::UNKNOWN_FORMAT, in.line(), std::to_string(nodes) + " nodes per tetrahedron (4 or 10 expected)");
    const std::size_t attributes = in.count(t[2], "number of attributes");
    const std::size_t fields = 1 + static_cast<std::size_t>(nodes) + attributes;
    for(std::size_t i = 0; i < n; ++i) {
      if(!in.next(t))
        in.fail(Medit_error::SYNTAX, in.line(), "truncated file: " + std::to_string(i) + " of " + std::to_string(n) + " tetrahedra read");
      if(t.size() != fields)
        in.fail(Medit_error::SYNTAX, in.line(), "tetrahedron line with " + std::to_string(t.size()) + " numbers, " + std::to_string(fields) + " expected");
      const long long id = in.integer(t[0], "a tetrahedron number");
      if(id != first + static_cast<long long>(i))
        in.fail(Medit_error::INVALID_INDEX, in.line(), "tetrahedron number " + std::to_string(id) + ", " + std::to_string(first + static_cast<long long>(i)) + " expected (consecutive numbers from the first point's)");
      mesh.tetrahedra.push_back({index(in, t[1]), index(in, t[2]), index(in, t[3]), index(in, t[4])});
      for(long long k = 4; k < nodes; ++k) index(in, t[1 + k]);
      mesh.tetrahedron_references.push_back(attributes > 0 ? in.reference(t[1 + nodes], "region attribute") : 0);
      mesh.tetrahedron_lines.push_back(in.line());
    }
    if(in.next(t)) in.fail(Medit_error::SYNTAX, in.line(), "more tetrahedra than the " + std::to_string(n) + " announced");
  }
  if(!face_text.empty()) {
    internal::Tetgen_lines in(face_text, base + ".face");
    if(in.next(t)) {
      if(t.size() != 2)
        in.fail(Medit_error::SYNTAX, in.line(), "the first line of a .face file is '<faces> <boundary markers>' (2 numbers, found " + std::to_string(t.size()) + ")");
      const std::size_t n = in.count(t[0], "number of faces");
      const long long markers = in.integer(t[1], "the boundary marker flag (0 or 1)");
      if(markers != 0 && markers != 1) in.fail(Medit_error::SYNTAX, in.line(), "boundary marker flag " + std::to_string(markers) + " (0 or 1 expected)");
      const std::size_t fields = 4 + static_cast<std::size_t>(markers);
      for(std::size_t i = 0; i < n; ++i) {
        if(!in.next(t))
          in.fail(Medit_error::SYNTAX, in.line(), "truncated file: " + std::to_string(i) + " of " + std::to_string(n) + " faces read");
        // -nn adds the two adjacent tetrahedra.
        if(t.size() != fields && t.size() != fields + 2)
          in.fail(Medit_error::SYNTAX, in.line(), "face line with " + std::to_string(t.size()) + " numbers, " + std::to_string(fields) + " expected");
        const long long id = in.integer(t[0], "a face number");
        if(id != first + static_cast<long long>(i))
          in.fail(Medit_error::INVALID_INDEX, in.line(), "face number " + std::to_string(id) + ", " + std::to_string(first + static_cast<long long>(i)) + " expected");
        mesh.triangles.push_back({index(in, t[1]), index(in, t[2]), index(in, t[3])});
        mesh.triangle_references.push_back(markers ? in.reference(t[4], "boundary marker") : 0);
        mesh.triangle_lines.push_back(in.line());
      }
      if(in.next(t)) in.fail(Medit_error::SYNTAX, in.line(), "more faces than the " + std::to_string(n) + " announced");
    }
  }
  internal::check_elements(mesh, base + (mesh.tetrahedra.empty() ? ".face" : ".ele"), [&](int kind, std::size_t i) {
    return kind == 0 ? mesh.tetrahedron_lines[i] : mesh.triangle_lines[i];
  });
  return mesh;
}

/// \ingroup PkgMeshBacktrackingIO
/// The base name of a TetGen file name: `path` without its extension when that is `.node`,
/// `.ele` or `.face`, `path` itself otherwise.
inline std::string tetgen_base_name(const std::string& path)
{
  const std::string ext = internal::lower(std::filesystem::path(path).extension().string());
  if(ext == ".node" || ext == ".ele" || ext == ".face") return path.substr(0, path.size() - ext.size());
  return path;
}

/*!
\ingroup PkgMeshBacktrackingIO

reads the TetGen mesh `base.node`, `base.ele` and, when it exists, `base.face`, where `base` is
`tetgen_base_name(path)`: `path` may name any of the three files or their base name. See
`read_tetgen_text()`.
*/
inline Medit_mesh read_tetgen_files(const std::string& path)
{
  const std::string base = tetgen_base_name(path);
  const std::string node = internal::read_whole_file(base + ".node");
  const std::string ele = internal::read_whole_file(base + ".ele");
  std::string face;
  std::error_code ec;
  if(std::filesystem::exists(base + ".face", ec)) face = internal::read_whole_file(base + ".face");
  return read_tetgen_text(node, ele, face, base);
}

/*!
\ingroup PkgMeshBacktrackingIO

writes `mesh` as TetGen files, 1-based: the points with their references as boundary markers
(`node`), the tetrahedra with their references as region attributes (`ele`) and the triangles
with their references as boundary markers (`face`, an empty list when there are none).
*/
inline void write_tetgen(std::ostream& node, std::ostream& ele, std::ostream& face, const Medit_mesh& mesh)
{
  auto ref = [](const std::vector<int>& refs, std::size_t i) { return i < refs.size() ? refs[i] : 0; };
  std::string out;
  out += std::to_string(mesh.vertices.size()) + " 3 0 1\n";
  for(std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    internal::append_integer(out, static_cast<long long>(i + 1));
    for(int k = 0; k < 3; ++k) {
      out += ' ';
      internal::append_double(out, mesh.vertices[i][k]);
    }
    out += ' ';
    internal::append_integer(out, ref(mesh.vertex_references, i));
    out += '\n';
  }
  node.write(out.data(), static_cast<std::streamsize>(out.size()));
  auto elements = [&](std::ostream& os, const std::string& header, const auto& es, const std::vector<int>& refs) {
    out = header;
    for(std::size_t i = 0; i < es.size(); ++i) {
      internal::append_integer(out, static_cast<long long>(i + 1));
      for(std::size_t v : es[i]) {
        out += ' ';
        internal::append_integer(out, static_cast<long long>(v + 1));
      }
      out += ' ';
      internal::append_integer(out, ref(refs, i));
      out += '\n';
    }
    os.write(out.data(), static_cast<std::streamsize>(out.size()));
  };
  elements(ele, std::to_string(mesh.tetrahedra.size()) + " 4 1\n", mesh.tetrahedra, mesh.tetrahedron_references);
  elements(face, std::to_string(mesh.triangles.size()) + " 1\n", mesh.triangles, mesh.triangle_references);
}

} // namespace IO
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_IO_TETGEN_H
