// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_IO_MEDIT_H
#define CGAL_MESH_BACKTRACKING_IO_MEDIT_H

#include <CGAL/Mesh_backtracking/quality_measures.h>

#include <CGAL/Tetrahedral_remeshing/Remeshing_cell_base_3.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_vertex_base_3.h>
#include <CGAL/Triangulation_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/enum.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <istream>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

/// \file medit.h
/// Reading and writing MEDIT `.mesh` files (and writing VTK `.vtu` files) of tetrahedral meshes,
/// and building from them a `CGAL::Triangulation_3` that `CGAL::backtrack_optimize_mesh_3()`
/// accepts, with the constraints the file describes.

namespace CGAL {
namespace Mesh_backtracking {
namespace IO {

/*!
\ingroup PkgMeshBacktrackingIO

The error thrown by the functions of this file when a file cannot be read or written or when
its content is not a valid tetrahedral mesh. `what()` is a one-line message
`FILE:LINE: problem` (`FILE: problem` when no line applies).
*/
class Medit_error : public std::runtime_error
{
public:
  /// The kind of problem, for callers that add advice to the message.
  enum Kind
  {
    CANNOT_OPEN,        ///< the file cannot be opened or read
    CANNOT_WRITE,       ///< an output file cannot be written
    UNKNOWN_FORMAT,     ///< not a MEDIT `.mesh` file, or an unsupported output extension
    SYNTAX,             ///< a malformed, missing or truncated section or number
    INVALID_INDEX,      ///< an index out of range, or a repeated vertex in an element
    INVALID_GEOMETRY,   ///< non-finite coordinates, duplicate vertices, flat tetrahedra
    INVERTED,           ///< negatively oriented tetrahedra (fixed by `Medit_build_options::reorient`)
    NON_MANIFOLD,       ///< a facet shared by more than two tetrahedra, a non-manifold boundary
    EMPTY,              ///< no tetrahedron
    NOT_EMBEDDED        ///< a boundary that intersects itself, a vertex in a tetrahedron not its own
  };

  Medit_error(Kind kind, const std::string& file, std::size_t line, const std::string& problem)
    : std::runtime_error(format(file, line, problem)), m_kind(kind), m_file(file), m_line(line),
      m_problem(problem)
  {}

  Kind kind() const { return m_kind; }
  const std::string& file() const { return m_file; }
  /// 1-based; 0 when no line applies
  std::size_t line() const { return m_line; }
  const std::string& problem() const { return m_problem; }

private:
  static std::string format(const std::string& file, std::size_t line, const std::string& problem)
  {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + problem : file + ": " + problem;
  }

  Kind m_kind;
  std::string m_file;
  std::size_t m_line;
  std::string m_problem;
};

/*!
\ingroup PkgMeshBacktrackingIO

The content of a MEDIT `.mesh` file of a 3D tetrahedral mesh, as read (indices are 0-based here,
1-based in the file). The sections kept are `Vertices`, `Tetrahedra`, `Triangles`, `Edges`,
`Corners`, `RequiredVertices`, `Ridges` and `RequiredEdges`.
*/
struct Medit_mesh
{
  std::vector<std::array<double, 3>> vertices;
  std::vector<int> vertex_references;
  std::vector<std::array<std::size_t, 4>> tetrahedra;
  std::vector<int> tetrahedron_references;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<int> triangle_references;
  std::vector<std::array<std::size_t, 2>> edges;
  std::vector<int> edge_references;
  /// vertex indices
  std::vector<std::size_t> corners, required_vertices;
  /// indices into `edges`
  std::vector<std::size_t> ridges, required_edges;

  /// The name used in error messages (the file name, or a name given to `read_medit()`).
  std::string name;
  /// The line of each item in the file (1-based), for error messages; empty if the mesh was not
  /// read from a file.
  std::vector<std::size_t> vertex_lines, tetrahedron_lines, triangle_lines, edge_lines, corner_lines,
    required_vertex_lines, ridge_lines, required_edge_lines;
  /// The line of `End` (or the last line).
  std::size_t end_line = 0;
};

namespace internal {

inline std::string lower(std::string_view s)
{
  std::string r(s);
  for(char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

inline std::string quote(std::string_view s)
{
  std::string r = "'";
  for(char c : s.substr(0, 40)) r += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if(s.size() > 40) r += "...";
  return r + "'";
}

// Whitespace-separated tokens; `#` starts a comment that runs to the end of the line.
class Medit_tokenizer
{
public:
  explicit Medit_tokenizer(const std::string& text) : m_text(text) {}

  bool next(std::string_view& token)
  {
    const std::size_t n = m_text.size();
    for(;;) {
      while(m_pos < n && is_space(m_text[m_pos])) {
        if(m_text[m_pos] == '\n') ++m_line;
        ++m_pos;
      }
      if(m_pos < n && m_text[m_pos] == '#') {
        while(m_pos < n && m_text[m_pos] != '\n') ++m_pos;
        continue;
      }
      break;
    }
    if(m_pos >= n) return false;
    const std::size_t start = m_pos;
    while(m_pos < n && !is_space(m_text[m_pos])) ++m_pos;
    token = std::string_view(m_text.data() + start, m_pos - start);
    m_token_line = m_line;
    return true;
  }

  /// the line of the last token
  std::size_t token_line() const { return m_token_line; }
  /// the current line (the last line at the end of the text)
  std::size_t line() const { return m_line; }

private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

  const std::string& m_text;
  std::size_t m_pos = 0;
  std::size_t m_line = 1;
  std::size_t m_token_line = 1;
};

inline bool parse_integer(std::string_view s, long long& v)
{
  if(!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// 0: ok, 1: not a number, 2: out of range
inline int parse_double(std::string_view s, double& v)
{
  if(!s.empty() && s.front() == '+') s.remove_prefix(1);
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if(r.ptr != s.data() + s.size() || s.empty()) return 1;
  if(r.ec == std::errc::result_out_of_range) return 2;
  return r.ec == std::errc() ? 0 : 1;
#else
  const std::string str(s);
  char* end = nullptr;
  errno = 0;
  v = std::strtod(str.c_str(), &end);
  if(str.empty() || end != str.c_str() + str.size()) return 1;
  if(errno == ERANGE && std::abs(v) > 1.) return 2;
  return 0;
#endif
}

inline void append_double(std::string& out, double v)
{
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
#else
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(17) << v;
  out += os.str();
#endif
}

inline void append_integer(std::string& out, long long v)
{
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

// Do the triangles `a` and `b` of the points `p` (vertex indices) intersect other than at their
// common vertices and their common edge? Exact with a kernel of exact predicates. The cases of
// the shared vertices are those of Polygon_mesh_processing's self-intersection test: no common
// vertex: the triangles; one: the edge of each opposite to it against the other triangle; two:
// the triangles overlap when they are coplanar and on the same side of the common edge.
template <class K>
bool triangles_intersect(const std::vector<typename K::Point_3>& p, const std::array<std::size_t, 3>& a,
                         const std::array<std::size_t, 3>& b)
{
  typedef typename K::Triangle_3 Triangle;
  typedef typename K::Segment_3 Segment;
  std::array<bool, 3> in_b = {false, false, false}, in_a = {false, false, false};
  int shared = 0;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      if(a[i] == b[j]) {
        in_b[i] = in_a[j] = true;
        ++shared;
      }
  const Triangle ta(p[a[0]], p[a[1]], p[a[2]]), tb(p[b[0]], p[b[1]], p[b[2]]);
  if(shared == 0) return CGAL::do_intersect(ta, tb);
  if(shared == 1) {
    std::array<std::size_t, 2> ea, eb;
    int ka = 0, kb = 0;
    for(int i = 0; i < 3; ++i) {
      if(!in_b[i]) ea[ka++] = a[i];
      if(!in_a[i]) eb[kb++] = b[i];
    }
    return CGAL::do_intersect(Segment(p[ea[0]], p[ea[1]]), tb) || CGAL::do_intersect(Segment(p[eb[0]], p[eb[1]]), ta);
  }
  if(shared == 2) {
    std::size_t u = 0, v = 0, r = 0, s = 0;
    int k = 0;
    for(int i = 0; i < 3; ++i) {
      if(in_b[i]) (k++ == 0 ? u : v) = a[i];
      else r = a[i];
      if(!in_a[i]) s = b[i];
    }
    const K k3;
    if(k3.orientation_3_object()(p[u], p[v], p[r], p[s]) != CGAL::COPLANAR) return false;
    return k3.coplanar_orientation_3_object()(p[u], p[v], p[r], p[s]) == CGAL::POSITIVE;
  }
  return true; // the same triangle twice
}

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingIO

reads a MEDIT `.mesh` file (ASCII) of a tetrahedral mesh from the text `text`, as written by
CGAL (`output_to_medit()`), TetGen (`-g`) or Gmsh: keywords in any case, possibly indented, a
value on the same line as its keyword or on the next ones, `#` comments. The sections kept are
listed in `Medit_mesh`; sections of other elements (quadrilaterals, hexahedra, ...) are refused
unless empty. The file must have a `Dimension` (3) and end with `End`.

Checks that every section is complete, every number is well formed, every coordinate is
finite and every index is in range, and that no element repeats a vertex; the geometric and
topological checks are done by `Medit_triangulation_3`.

\param text the content of the file
\param name the name of the file, used in error messages
\throws Medit_error on any problem
*/
inline Medit_mesh read_medit_text(const std::string& text, const std::string& name)
{
  using internal::quote;
  Medit_mesh mesh;
  mesh.name = name;
  internal::Medit_tokenizer tk(text);
  std::string_view tok;

  auto fail = [&](Medit_error::Kind kind, std::size_t line, const std::string& problem) {
    throw Medit_error(kind, name, line, problem);
  };

  if(text.find('\0') != std::string::npos && text.find('\0') < 4096)
    fail(Medit_error::UNKNOWN_FORMAT, 1, "binary file (binary MEDIT .meshb files are not supported)");
  if(!tk.next(tok)) fail(Medit_error::EMPTY, tk.line(), "empty file");
  if(internal::lower(tok) != "meshversionformatted")
    fail(Medit_error::UNKNOWN_FORMAT, tk.token_line(),
         "not a MEDIT .mesh file (it starts with " + quote(tok) + ", not 'MeshVersionFormatted')");

  // A section's name for messages.
  std::string section = "MeshVersionFormatted";
  auto next_token = [&](const char* what) -> std::string_view {
    if(!tk.next(tok))
      fail(Medit_error::SYNTAX, tk.line(), "unexpected end of file in " + section + ": " + what + " expected");
    return tok;
  };
  auto read_integer = [&](const char* what) -> long long {
    next_token(what);
    long long v = 0;
    if(!internal::parse_integer(tok, v))
      fail(Medit_error::SYNTAX, tk.token_line(), std::string("expected ") + what + " in " + section + ", found " + quote(tok));
    return v;
  };
  auto read_count = [&]() -> std::size_t {
    const long long v = read_integer("the number of entries");
    if(v < 0) fail(Medit_error::SYNTAX, tk.token_line(), "negative number of entries in " + section + ": " + std::to_string(v));
    if(static_cast<unsigned long long>(v) > text.size())
      fail(Medit_error::SYNTAX, tk.token_line(), section + ": " + std::to_string(v) + " entries cannot fit in the file (truncated file?)");
    return static_cast<std::size_t>(v);
  };
  // What is reserved for a section before it is read: at most this many entries, so that the memory
  // taken grows with the entries actually read, not with the count the file claims.
  auto reserved = [](std::size_t n) { return (std::min)(n, std::size_t(1) << 16); };
  auto truncated = [&](std::size_t got, std::size_t expected) {
    fail(Medit_error::SYNTAX, tk.line(),
         "truncated " + section + " section: " + std::to_string(got) + " of " + std::to_string(expected) +
           " entries read before the end of the file");
  };

  const std::size_t version_line = tk.token_line();
  const long long version = read_integer("the version (integer)");
  if(version < 1 || version > 4)
    fail(Medit_error::SYNTAX, tk.token_line(), "unsupported MeshVersionFormatted " + std::to_string(version) + " (1 to 4 expected)");

  bool seen_dimension = false, seen_end = false;
  std::map<std::string, std::size_t> seen; // section -> line
  while(tk.next(tok)) {
    const std::string key = internal::lower(tok);
    const std::size_t key_line = tk.token_line();
    if(key == "end") {
      seen_end = true;
      mesh.end_line = key_line;
      break;
    }
    section = std::string(tok);
    if(seen.count(key))
      fail(Medit_error::SYNTAX, key_line, "second " + section + " section (the first is at line " + std::to_string(seen[key]) + ")");
    seen[key] = key_line;

    if(key == "dimension") {
      const long long d = read_integer("the dimension (integer)");
      if(d != 3)
        fail(Medit_error::UNKNOWN_FORMAT, tk.token_line(), "Dimension " + std::to_string(d) + ": only 3D meshes are supported");
      seen_dimension = true;
      continue;
    }
    if(key == "vertices") {
      const std::size_t n = read_count();
      mesh.vertices.reserve(reserved(n));
      mesh.vertex_references.reserve(reserved(n));
      mesh.vertex_lines.reserve(reserved(n));
      for(std::size_t i = 0; i < n; ++i) {
        std::array<double, 3> p;
        std::size_t line = 0;
        for(int k = 0; k < 3; ++k) {
          if(!tk.next(tok)) truncated(i, n);
          if(k == 0) line = tk.token_line();
          const int r = internal::parse_double(tok, p[k]);
          if(r == 1) fail(Medit_error::SYNTAX, tk.token_line(), "expected a coordinate in Vertices, found " + quote(tok));
          if(r == 2 || !std::isfinite(p[k]))
            fail(Medit_error::INVALID_GEOMETRY, tk.token_line(), "vertex " + std::to_string(i + 1) + " has a non-finite coordinate " + quote(tok));
        }
        if(!tk.next(tok)) truncated(i, n);
        long long ref = 0;
        if(!internal::parse_integer(tok, ref) || ref < (std::numeric_limits<int>::min)() || ref > (std::numeric_limits<int>::max)())
          fail(Medit_error::SYNTAX, tk.token_line(), "expected the reference (integer) of vertex " + std::to_string(i + 1) + ", found " + quote(tok));
        mesh.vertices.push_back(p);
        mesh.vertex_references.push_back(static_cast<int>(ref));
        mesh.vertex_lines.push_back(line);
      }
      continue;
    }
    // Elements given by vertex indices and a reference.
    auto read_elements = [&](auto& elements, std::vector<int>& refs, std::vector<std::size_t>& lines) {
      typedef typename std::decay_t<decltype(elements)>::value_type Element;
      const std::size_t n = read_count();
      elements.reserve(reserved(n));
      refs.reserve(reserved(n));
      lines.reserve(reserved(n));
      for(std::size_t i = 0; i < n; ++i) {
        Element e;
        std::size_t line = 0;
        for(std::size_t k = 0; k < e.size(); ++k) {
          std::string_view t;
          if(!tk.next(t)) truncated(i, n);
          tok = t;
          if(k == 0) line = tk.token_line();
          long long v = 0;
          if(!internal::parse_integer(tok, v))
            fail(Medit_error::SYNTAX, tk.token_line(), "expected a vertex index in " + section + ", found " + quote(tok));
          if(v < 1)
            fail(Medit_error::INVALID_INDEX, tk.token_line(), section + " entry " + std::to_string(i + 1) + ": vertex index " + std::to_string(v) + " out of range (indices start at 1)");
          e[k] = static_cast<std::size_t>(v - 1);
        }
        if(!tk.next(tok)) truncated(i, n);
        long long ref = 0;
        if(!internal::parse_integer(tok, ref) || ref < (std::numeric_limits<int>::min)() || ref > (std::numeric_limits<int>::max)())
          fail(Medit_error::SYNTAX, tk.token_line(), "expected the reference (integer) of " + section + " entry " + std::to_string(i + 1) + ", found " + quote(tok));
        elements.push_back(e);
        refs.push_back(static_cast<int>(ref));
        lines.push_back(line);
      }
    };
    auto read_indices = [&](std::vector<std::size_t>& indices, std::vector<std::size_t>& lines) {
      const std::size_t n = read_count();
      indices.reserve(reserved(n));
      lines.reserve(reserved(n));
      for(std::size_t i = 0; i < n; ++i) {
        std::string_view t;
        if(!tk.next(t)) truncated(i, n);
        tok = t;
        long long v = 0;
        if(!internal::parse_integer(tok, v))
          fail(Medit_error::SYNTAX, tk.token_line(), "expected an index in " + section + ", found " + quote(tok));
        if(v < 1)
          fail(Medit_error::INVALID_INDEX, tk.token_line(), section + " entry " + std::to_string(i + 1) + ": index " + std::to_string(v) + " out of range (indices start at 1)");
        indices.push_back(static_cast<std::size_t>(v - 1));
        lines.push_back(tk.token_line());
      }
    };
    if(key == "tetrahedra") { read_elements(mesh.tetrahedra, mesh.tetrahedron_references, mesh.tetrahedron_lines); continue; }
    if(key == "triangles") { read_elements(mesh.triangles, mesh.triangle_references, mesh.triangle_lines); continue; }
    if(key == "edges") { read_elements(mesh.edges, mesh.edge_references, mesh.edge_lines); continue; }
    if(key == "corners") { read_indices(mesh.corners, mesh.corner_lines); continue; }
    if(key == "requiredvertices") { read_indices(mesh.required_vertices, mesh.required_vertex_lines); continue; }
    if(key == "ridges") { read_indices(mesh.ridges, mesh.ridge_lines); continue; }
    if(key == "requirededges") { read_indices(mesh.required_edges, mesh.required_edge_lines); continue; }

    // Other element kinds: accepted only when empty.
    static const char* const others[] = {
      "quadrilaterals", "hexahedra", "prisms", "pyramids", "edgesp2", "trianglesp2", "tetrahedrap2",
      "tetrahedrap3", "tetrahedrap4", "quadrilateralsq2", "hexahedraq2", "requiredtriangles",
      "requiredquadrilaterals", "requiredtetrahedra", "normals", "normalatvertices", "tangents",
      "tangentatvertices", "identifier", "geometry"};
    if(std::find(std::begin(others), std::end(others), key) != std::end(others)) {
      const std::size_t n = read_count();
      if(n != 0)
        fail(Medit_error::UNKNOWN_FORMAT, key_line, section + " (" + std::to_string(n) + " entries) are not supported: only tetrahedral meshes are");
      continue;
    }
    fail(Medit_error::SYNTAX, key_line, "unknown keyword " + quote(tok));
  }
  if(!seen_end)
    fail(Medit_error::SYNTAX, tk.line(), "no End keyword: the file is truncated");
  if(!seen_dimension)
    fail(Medit_error::SYNTAX, version_line, "no Dimension section (a 3D mesh says Dimension 3)");

  // Ranges.
  const std::size_t nv = mesh.vertices.size();
  if(!seen.count("vertices")) fail(Medit_error::SYNTAX, mesh.end_line, "no Vertices section");
  auto check_range = [&](std::size_t index, std::size_t limit, std::size_t line, const std::string& what,
                         const std::string& target) {
    if(index >= limit)
      fail(Medit_error::INVALID_INDEX, line,
           what + ": index " + std::to_string(index + 1) + " out of range (" + std::to_string(limit) + " " + target + ")");
  };
  auto check_elements = [&](const auto& elements, const std::vector<std::size_t>& lines, const char* what) {
    for(std::size_t i = 0; i < elements.size(); ++i) {
      const auto& e = elements[i];
      for(std::size_t k = 0; k < e.size(); ++k) {
        check_range(e[k], nv, lines[i], std::string(what) + " " + std::to_string(i + 1), "vertices");
        for(std::size_t l = 0; l < k; ++l)
          if(e[l] == e[k])
            fail(Medit_error::INVALID_INDEX, lines[i],
                 std::string(what) + " " + std::to_string(i + 1) + " repeats vertex " + std::to_string(e[k] + 1));
      }
    }
  };
  check_elements(mesh.tetrahedra, mesh.tetrahedron_lines, "tetrahedron");
  check_elements(mesh.triangles, mesh.triangle_lines, "triangle");
  check_elements(mesh.edges, mesh.edge_lines, "edge");
  for(std::size_t i = 0; i < mesh.corners.size(); ++i)
    check_range(mesh.corners[i], nv, mesh.corner_lines[i], "corner " + std::to_string(i + 1), "vertices");
  for(std::size_t i = 0; i < mesh.required_vertices.size(); ++i)
    check_range(mesh.required_vertices[i], nv, mesh.required_vertex_lines[i], "required vertex " + std::to_string(i + 1), "vertices");
  for(std::size_t i = 0; i < mesh.ridges.size(); ++i)
    check_range(mesh.ridges[i], mesh.edges.size(), mesh.ridge_lines[i], "ridge " + std::to_string(i + 1), "edges");
  for(std::size_t i = 0; i < mesh.required_edges.size(); ++i)
    check_range(mesh.required_edges[i], mesh.edges.size(), mesh.required_edge_lines[i], "required edge " + std::to_string(i + 1), "edges");
  return mesh;
}

/*!
\ingroup PkgMeshBacktrackingIO
reads a MEDIT `.mesh` file from a stream; see `read_medit_text()`.
*/
inline Medit_mesh read_medit(std::istream& is, const std::string& name)
{
  std::ostringstream os;
  if(is.peek() != std::char_traits<char>::eof()) os << is.rdbuf();
  if(is.bad()) throw Medit_error(Medit_error::CANNOT_OPEN, name, 0, "read error");
  return read_medit_text(os.str(), name);
}

/*!
\ingroup PkgMeshBacktrackingIO
reads the MEDIT `.mesh` file `filename`; see `read_medit_text()`. Binary `.meshb` files are
refused. Whatever its extension, the file must start with `MeshVersionFormatted`.
*/
inline Medit_mesh read_medit_file(const std::string& filename)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(fs::is_directory(fs::path(filename), ec))
    throw Medit_error(Medit_error::CANNOT_OPEN, filename, 0, "cannot read: is a directory");
  if(internal::lower(fs::path(filename).extension().string()) == ".meshb")
    throw Medit_error(Medit_error::UNKNOWN_FORMAT, filename, 0, "binary MEDIT files (.meshb) are not supported");
  errno = 0;
  std::ifstream is(filename, std::ios::binary);
  if(!is) {
    const int e = errno;
    throw Medit_error(Medit_error::CANNOT_OPEN, filename, 0,
                      std::string("cannot open: ") + (e != 0 ? std::strerror(e) : "unknown error"));
  }
  std::string text;
  {
    std::ostringstream os;
    if(is.peek() != std::char_traits<char>::eof()) os << is.rdbuf();
    if(is.bad()) throw Medit_error(Medit_error::CANNOT_OPEN, filename, 0, "read error");
    text = os.str();
  }
  return read_medit_text(text, filename);
}

// ---------------------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------------------

/*!
\ingroup PkgMeshBacktrackingIO
writes `mesh` as a MEDIT `.mesh` file (`MeshVersionFormatted 2`, coordinates with the shortest
decimal form that reads back to the same `double`). Empty sections are omitted.
*/
inline void write_medit(std::ostream& os, const Medit_mesh& mesh)
{
  std::string out;
  out.reserve(64 * (mesh.vertices.size() + mesh.tetrahedra.size()) + 64 * mesh.triangles.size() + 256);
  out += "MeshVersionFormatted 2\nDimension 3\n";
  out += "Vertices\n";
  internal::append_integer(out, static_cast<long long>(mesh.vertices.size()));
  out += '\n';
  for(std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for(int k = 0; k < 3; ++k) {
      internal::append_double(out, mesh.vertices[i][k]);
      out += ' ';
    }
    internal::append_integer(out, i < mesh.vertex_references.size() ? mesh.vertex_references[i] : 0);
    out += '\n';
  }
  auto elements = [&](const char* keyword, const auto& es, const std::vector<int>& refs) {
    if(es.empty()) return;
    out += keyword;
    out += '\n';
    internal::append_integer(out, static_cast<long long>(es.size()));
    out += '\n';
    for(std::size_t i = 0; i < es.size(); ++i) {
      for(std::size_t v : es[i]) {
        internal::append_integer(out, static_cast<long long>(v + 1));
        out += ' ';
      }
      internal::append_integer(out, i < refs.size() ? refs[i] : 0);
      out += '\n';
    }
  };
  auto indices = [&](const char* keyword, const std::vector<std::size_t>& is) {
    if(is.empty()) return;
    out += keyword;
    out += '\n';
    internal::append_integer(out, static_cast<long long>(is.size()));
    out += '\n';
    for(std::size_t v : is) {
      internal::append_integer(out, static_cast<long long>(v + 1));
      out += '\n';
    }
  };
  elements("Edges", mesh.edges, mesh.edge_references);
  elements("Triangles", mesh.triangles, mesh.triangle_references);
  elements("Tetrahedra", mesh.tetrahedra, mesh.tetrahedron_references);
  indices("Corners", mesh.corners);
  indices("RequiredVertices", mesh.required_vertices);
  indices("Ridges", mesh.ridges);
  indices("RequiredEdges", mesh.required_edges);
  out += "End\n";
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

namespace internal {

// The radius ratio 2r/R of the triangle (a, b, c) (1 for the equilateral triangle), 0 for a
// degenerate one: the `radius_ratio` of a triangle in the `.vtu` writers.
inline double triangle_radius_ratio(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                    const std::array<double, 3>& c)
{
  auto length = [](const std::array<double, 3>& p, const std::array<double, 3>& q) {
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  };
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double area2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]; // (2A)^2
  const double la = length(b, c), lb = length(a, c), lc = length(a, b);
  const double s = 0.5 * (la + lb + lc), den = s * la * lb * lc;
  if(!(area2 > 0.) || !(den > 0.)) return 0.;
  // r = A/s, R = la lb lc/(4A): 2r/R = 8 A^2/(s la lb lc) = 2 (2A)^2/(s la lb lc)
  const double q = 2. * area2 / den;
  return std::isfinite(q) ? (std::min)(1., q) : 0.;
}

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingIO
writes the tetrahedra of `mesh` (VTK type 10), then its triangles (type 5), as a VTK XML
unstructured grid (`.vtu`, ASCII), with two cell data arrays: `subdomain` (the MEDIT reference of
each cell, tetrahedron or triangle) and `radius_ratio` (of a tetrahedron 3r/R, `Radius_ratio_3`; of a
triangle 2r/R, as `Triangle_radius_ratio` on 3D points, 0 for a degenerate one). `read_vtu_file()`
reads back the same tetrahedra, triangles and references. `extra` adds cell data arrays (each a
name of letters, digits and `_`, and one value a cell, tetrahedra first, then triangles), written
as Float64.
*/
inline void write_vtu(std::ostream& os, const Medit_mesh& mesh,
                      const std::vector<std::pair<std::string, std::vector<double>>>& extra = {})
{
  std::string out;
  const std::size_t nv = mesh.vertices.size(), nt = mesh.tetrahedra.size(), nf = mesh.triangles.size();
  const std::size_t nc = nt + nf;
  out.reserve(64 * nv + 96 * nc + 1024);
  out += "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <UnstructuredGrid>\n"
         "    <Piece NumberOfPoints=\"";
  internal::append_integer(out, static_cast<long long>(nv));
  out += "\" NumberOfCells=\"";
  internal::append_integer(out, static_cast<long long>(nc));
  out += "\">\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(const auto& p : mesh.vertices) {
    out += "          ";
    for(int k = 0; k < 3; ++k) {
      internal::append_double(out, p[k]);
      out += k < 2 ? ' ' : '\n';
    }
  }
  out += "        </DataArray>\n      </Points>\n      <Cells>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for(const auto& t : mesh.tetrahedra) {
    out += "          ";
    for(int k = 0; k < 4; ++k) {
      internal::append_integer(out, static_cast<long long>(t[k]));
      out += k < 3 ? ' ' : '\n';
    }
  }
  for(const auto& t : mesh.triangles) {
    out += "          ";
    for(int k = 0; k < 3; ++k) {
      internal::append_integer(out, static_cast<long long>(t[k]));
      out += k < 2 ? ' ' : '\n';
    }
  }
  out += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for(std::size_t i = 0; i < nc; ++i) {
    out += (i % 16 == 0) ? "          " : " ";
    internal::append_integer(out, static_cast<long long>(i < nt ? 4 * (i + 1) : 4 * nt + 3 * (i - nt + 1)));
    if(i % 16 == 15 || i + 1 == nc) out += '\n';
  }
  out += "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for(std::size_t i = 0; i < nc; ++i) {
    out += (i % 32 == 0) ? "          " : " ";
    out += i < nt ? "10" : "5";
    if(i % 32 == 31 || i + 1 == nc) out += '\n';
  }
  out += "        </DataArray>\n      </Cells>\n      <CellData Scalars=\"subdomain\">\n"
         "        <DataArray type=\"Int32\" Name=\"subdomain\" format=\"ascii\">\n";
  for(std::size_t i = 0; i < nc; ++i) {
    out += (i % 16 == 0) ? "          " : " ";
    if(i < nt) internal::append_integer(out, i < mesh.tetrahedron_references.size() ? mesh.tetrahedron_references[i] : 0);
    else internal::append_integer(out, i - nt < mesh.triangle_references.size() ? mesh.triangle_references[i - nt] : 0);
    if(i % 16 == 15 || i + 1 == nc) out += '\n';
  }
  out += "        </DataArray>\n        <DataArray type=\"Float64\" Name=\"radius_ratio\" format=\"ascii\">\n";
  const Radius_ratio_3 alpha;
  for(std::size_t i = 0; i < nt; ++i) {
    const auto& t = mesh.tetrahedra[i];
    const std::array<double, 3>* p[4] = {&mesh.vertices[t[0]], &mesh.vertices[t[1]], &mesh.vertices[t[2]],
                                         &mesh.vertices[t[3]]};
    struct P { double a, b, c; double x() const { return a; } double y() const { return b; } double z() const { return c; } };
    P q[4];
    for(int k = 0; k < 4; ++k) q[k] = P{(*p[k])[0], (*p[k])[1], (*p[k])[2]};
    out += (i % 8 == 0) ? "          " : " ";
    internal::append_double(out, alpha(q[0], q[1], q[2], q[3]));
    if(i % 8 == 7 || i + 1 == nc) out += '\n';
  }
  for(std::size_t i = nt; i < nc; ++i) {
    const auto& t = mesh.triangles[i - nt];
    out += (i % 8 == 0) ? "          " : " ";
    internal::append_double(out, internal::triangle_radius_ratio(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
    if(i % 8 == 7 || i + 1 == nc) out += '\n';
  }
  out += "        </DataArray>\n";
  for(const auto& a : extra) {
    if(a.second.size() != nc)
      throw std::invalid_argument("write_vtu: the cell data '" + a.first + "' has " + std::to_string(a.second.size()) +
                                  " values for " + std::to_string(nc) + " cells");
    out += "        <DataArray type=\"Float64\" Name=\"";
    for(char ch : a.first)
      if(!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_')
        throw std::invalid_argument("write_vtu: the cell data name '" + a.first + "' is not made of letters, digits and _");
    out += a.first;
    out += "\" format=\"ascii\">\n";
    for(std::size_t i = 0; i < nc; ++i) {
      out += (i % 8 == 0) ? "          " : " ";
      internal::append_double(out, a.second[i]);
      if(i % 8 == 7 || i + 1 == nc) out += '\n';
    }
    out += "        </DataArray>\n";
  }
  out += "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

} // namespace IO
} // namespace Mesh_backtracking
} // namespace CGAL

// The other formats (each includes this file first, and finds the above declared).
#include <CGAL/Mesh_backtracking/IO/format_helpers.h>
#include <CGAL/Mesh_backtracking/IO/gmsh.h>
#include <CGAL/Mesh_backtracking/IO/tetgen.h>
#include <CGAL/Mesh_backtracking/IO/vtu.h>

namespace CGAL {
namespace Mesh_backtracking {
namespace IO {

/// \ingroup PkgMeshBacktrackingIO
/// The mesh file formats: MEDIT `.mesh`, VTK XML `.vtu`, Gmsh `.msh`, TetGen `.node`/`.ele`/`.face`.
enum class Mesh_file_format { MEDIT, VTU, GMSH, TETGEN, UNKNOWN };

/// \ingroup PkgMeshBacktrackingIO
/// The format of a file name's extension (case-insensitive): `.mesh`, `.vtu`, `.msh`, or
/// `.node`, `.ele` and `.face` (TetGen); `UNKNOWN` for another.
inline Mesh_file_format mesh_file_format(const std::string& path)
{
  const std::string ext = internal::lower(std::filesystem::path(path).extension().string());
  if(ext == ".mesh") return Mesh_file_format::MEDIT;
  if(ext == ".vtu") return Mesh_file_format::VTU;
  if(ext == ".msh") return Mesh_file_format::GMSH;
  if(ext == ".node" || ext == ".ele" || ext == ".face") return Mesh_file_format::TETGEN;
  return Mesh_file_format::UNKNOWN;
}

/// \ingroup PkgMeshBacktrackingIO
/// The format of a file from the start of its content: `MeshVersionFormatted` (MEDIT), `<?xml`
/// or `<VTKFile` (VTK), `$MeshFormat` (Gmsh); `UNKNOWN` otherwise (TetGen files have no
/// signature).
inline Mesh_file_format mesh_content_format(std::string_view text)
{
  std::size_t i = 0;
  if(text.substr(0, 3) == "\xEF\xBB\xBF") i = 3; // UTF-8 byte order mark
  while(i < text.size() && internal::Byte_cursor::is_space(text[i])) ++i;
  text.remove_prefix(i);
  auto starts = [&](std::string_view s) {
    return text.size() >= s.size() && internal::lower(text.substr(0, s.size())) == internal::lower(s);
  };
  if(starts("MeshVersionFormatted")) return Mesh_file_format::MEDIT;
  if(starts("$MeshFormat")) return Mesh_file_format::GMSH;
  if(starts("<?xml") || starts("<VTKFile")) return Mesh_file_format::VTU;
  return Mesh_file_format::UNKNOWN;
}

/*!
\ingroup PkgMeshBacktrackingIO

reads a mesh of any of the formats of `Mesh_file_format` from its bytes, in the format `format`
(`UNKNOWN`: the content's, `mesh_content_format()`, else MEDIT). A TetGen mesh is given as its
`.node`, `.ele` and `.face` texts separated by a byte 0x1E (record separator), `name` being its
base name.
\throws Medit_error on any problem
*/
inline Medit_mesh read_mesh_text(const std::string& text, const std::string& name,
                                 Mesh_file_format format = Mesh_file_format::UNKNOWN)
{
  if(format == Mesh_file_format::UNKNOWN) format = mesh_content_format(text);
  switch(format) {
  case Mesh_file_format::VTU: return read_vtu_text(text, name);
  case Mesh_file_format::GMSH: return read_gmsh_text(text, name);
  case Mesh_file_format::TETGEN: {
    const std::size_t a = text.find('\x1e');
    const std::size_t b = a == std::string::npos ? std::string::npos : text.find('\x1e', a + 1);
    const std::string node = text.substr(0, a);
    const std::string ele = a == std::string::npos ? std::string() : text.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
    const std::string face = b == std::string::npos ? std::string() : text.substr(b + 1);
    return read_tetgen_text(node, ele, face, name);
  }
  default: return read_medit_text(text, name);
  }
}

/*!
\ingroup PkgMeshBacktrackingIO

reads the mesh file `path` of any format of `Mesh_file_format`: the format the content says
(`mesh_content_format()`), else the extension's (`mesh_file_format()`), else TetGen when
`path.node` exists, else MEDIT (whose reader then says what the file starts with). A TetGen mesh
may be named by any of its files or by its base name.
\throws Medit_error on any problem
*/
inline Medit_mesh read_mesh_file(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  Mesh_file_format by_name = mesh_file_format(path);
  if(by_name == Mesh_file_format::UNKNOWN && !fs::exists(path, ec) && fs::exists(path + ".node", ec))
    by_name = Mesh_file_format::TETGEN;
  if(by_name == Mesh_file_format::TETGEN) return read_tetgen_files(path);
  if(internal::lower(fs::path(path).extension().string()) == ".meshb")
    throw Medit_error(Medit_error::UNKNOWN_FORMAT, path, 0, "binary MEDIT files (.meshb) are not supported");
  const std::string text = internal::read_whole_file(path);
  Mesh_file_format format = mesh_content_format(text);
  if(format == Mesh_file_format::UNKNOWN) format = by_name;
  return read_mesh_text(text, path, format == Mesh_file_format::UNKNOWN ? Mesh_file_format::MEDIT : format);
}

namespace internal {

inline Medit_error unknown_output_format(const std::string& path)
{
  return Medit_error(Medit_error::UNKNOWN_FORMAT, path, 0,
                     "unknown output format '" + std::filesystem::path(path).extension().string() +
                       "' (expected .mesh, .vtu, .msh, .node or .ele)");
}

} // namespace internal

/// \ingroup PkgMeshBacktrackingIO
/// The files a mesh written to `path` takes: `path` itself, or for TetGen the `.node`, `.ele`
/// and `.face` files of its base name.
inline std::vector<std::string> mesh_output_files(const std::string& path)
{
  if(mesh_file_format(path) != Mesh_file_format::TETGEN) return {path};
  const std::string base = tetgen_base_name(path);
  return {base + ".node", base + ".ele", base + ".face"};
}

/// \ingroup PkgMeshBacktrackingIO
/// How `write_mesh()` and `write_mesh_file()` write a `.vtu` and a `.msh` file.
struct Mesh_write_options
{
  /// the encoding of a `.vtu` file
  enum class Vtu_encoding {
    ASCII,      ///< `write_vtu()`
    BASE64,     ///< `write_vtu_binary()`, uncompressed
    BASE64_ZLIB ///< `write_vtu_binary()`, zlib-compressed (where zlib is available, else uncompressed)
  };
  Vtu_encoding vtu_encoding = Vtu_encoding::ASCII;
  /// the version of a `.msh` file (`write_gmsh()`)
  Gmsh_version gmsh_version = Gmsh_version::V4_1;
};

/// \ingroup PkgMeshBacktrackingIO
/// Writes `mesh` to `os` as `.mesh` (`write_medit()`), `.vtu` (`write_vtu()`, ASCII, or
/// `write_vtu_binary()`, as `options` say) or `.msh` (`write_gmsh()`, 4.1 or 2.2 ASCII), the format
/// that the extension of `path`, the name of the file `os` writes to, selects
/// (`mesh_file_format()`). TetGen meshes are three files:
/// `write_tetgen()` or `write_mesh_file()` write them.
/// \throws Medit_error (`UNKNOWN_FORMAT`) for another extension, and for TetGen's
inline void write_mesh(std::ostream& os, const std::string& path, const Medit_mesh& mesh,
                       const Mesh_write_options& options = Mesh_write_options())
{
  switch(mesh_file_format(path)) {
  case Mesh_file_format::MEDIT: write_medit(os, mesh); break;
  case Mesh_file_format::VTU:
    if(options.vtu_encoding == Mesh_write_options::Vtu_encoding::ASCII) write_vtu(os, mesh);
    else write_vtu_binary(os, mesh, options.vtu_encoding == Mesh_write_options::Vtu_encoding::BASE64_ZLIB);
    break;
  case Mesh_file_format::GMSH: write_gmsh(os, mesh, options.gmsh_version); break;
  case Mesh_file_format::TETGEN:
    throw Medit_error(Medit_error::UNKNOWN_FORMAT, path, 0, "a TetGen mesh is three files: write_tetgen() writes them");
  default: throw internal::unknown_output_format(path);
  }
}

/// \ingroup PkgMeshBacktrackingIO
/// Writes `mesh` to the file `path` in the format its extension selects (see `write_mesh()`);
/// for `.node` or `.ele`, to the TetGen files `mesh_output_files(path)`. When the files cannot be
/// written whole, they are removed.
/// \throws Medit_error (`UNKNOWN_FORMAT` for another extension, before any file is created;
/// `CANNOT_WRITE` when a file cannot be created or written)
inline void write_mesh_file(const std::string& path, const Medit_mesh& mesh,
                            const Mesh_write_options& options = Mesh_write_options())
{
  const Mesh_file_format format = mesh_file_format(path);
  if(format == Mesh_file_format::UNKNOWN) throw internal::unknown_output_format(path);
  const std::vector<std::string> paths = mesh_output_files(path);
  std::vector<std::ofstream> streams(paths.size());
  auto remove_all = [&]() {
    for(std::size_t i = 0; i < paths.size(); ++i) {
      streams[i].close();
      std::error_code ec;
      std::filesystem::remove(paths[i], ec);
    }
  };
  for(std::size_t i = 0; i < paths.size(); ++i) {
    errno = 0;
    streams[i].open(paths[i], std::ios::binary | std::ios::trunc);
    if(!streams[i]) {
      const int e = errno;
      for(std::size_t j = 0; j < i; ++j) {
        streams[j].close();
        std::error_code ec;
        std::filesystem::remove(paths[j], ec);
      }
      throw Medit_error(Medit_error::CANNOT_WRITE, paths[i], 0,
                        std::string("cannot open for writing: ") + (e != 0 ? std::strerror(e) : "unknown error"));
    }
  }
  if(format == Mesh_file_format::TETGEN) write_tetgen(streams[0], streams[1], streams[2], mesh);
  else write_mesh(streams[0], path, mesh, options);
  for(std::size_t i = 0; i < paths.size(); ++i) {
    streams[i].flush();
    const bool ok = static_cast<bool>(streams[i]);
    streams[i].close();
    if(!ok || streams[i].fail()) {
      remove_all();
      throw Medit_error(Medit_error::CANNOT_WRITE, paths[i], 0, "write error (disk full?)");
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The triangulation
// ---------------------------------------------------------------------------------------------

/// \ingroup PkgMeshBacktrackingIO
/// What a vertex of a `Medit_triangulation_3` knows of the file: its index there (0-based), or
/// `no_index` for a vertex created later (by the optimizer).
struct Medit_vertex_info
{
  static constexpr std::size_t no_index = (std::numeric_limits<std::size_t>::max)();
  std::size_t input_index = no_index;
};

/// \ingroup PkgMeshBacktrackingIO
/// Options of `Medit_triangulation_3`.
struct Medit_build_options
{
  /// reorient the negatively oriented tetrahedra (swap two vertices) instead of refusing them
  bool reorient = false;
};

/*!
\ingroup PkgMeshBacktrackingIO

A `CGAL::Triangulation_3` built from the tetrahedra of a `Medit_mesh`, with the constraints the
file describes, ready for `CGAL::backtrack_optimize_mesh_3()`:

- every tetrahedron becomes a finite cell, positively oriented; its subdomain index is `1..n`,
  the rank of its MEDIT reference among the distinct references of the file (`0` is kept for
  the outside): `reference_of_subdomain()` maps it back;
- an infinite cell is created on every boundary facet (a facet of one tetrahedron), connected
  to its neighbours around the boundary edges: the link of the infinite vertex is the boundary
  surface. (The combinatorial Euler characteristic that `is_valid()` checks holds when that
  surface is one sphere, as for a ball-like domain; other topologies are built the same way
  and are fine for the optimizer, whose operations are local.)
- constraints (`facet_is_constrained_map()`, `edge_is_constrained_map()`,
  `vertex_is_constrained_map()`): the boundary facets and the facets between different
  references (always constrained by the optimizer), the listed triangles whose reference is
  not 0, every listed edge, every corner and required vertex. Listed triangles of reference 0
  that are interior facets are not constraints (TetGen lists every facet with reference 0).

The input is checked: no duplicate vertices (same coordinates), no flat tetrahedron and no
negatively oriented one (exact predicates; `Medit_build_options::reorient` reorients them), no
tetrahedron repeated, no facet shared by more than two tetrahedra, no two tetrahedra on the
same side of their common facet, a manifold boundary (every boundary edge in exactly two
boundary triangles, every vertex with a connected star), every listed triangle a facet and every
listed edge an edge of the mesh, at least one tetrahedron. These local checks do not see two
copies of a mesh that overlap without sharing a vertex, one inside the other, or tetrahedra that
turn twice around an edge, and the optimizer assumes an embedded mesh: the boundary triangles
must not intersect each other except at their common vertices and edges, and no vertex may lie in
a (closed) tetrahedron it is not a vertex of (`Medit_error::NOT_EMBEDDED`; exact predicates, CGAL's
box intersection, O(n log n) time on a mesh of bounded element overlaps). Vertices used by no tetrahedron are
dropped (`number_of_unused_vertices()`), with the corners and required vertices there.

`to_medit()` gives back the current mesh with the references of the file.

@tparam K a CGAL kernel with exact predicates, e.g. `CGAL::Exact_predicates_inexact_constructions_kernel`
*/
template <class K>
class Medit_triangulation_3
{
public:
  typedef CGAL::Triangulation_vertex_base_with_info_3<Medit_vertex_info, K> Info_vb;
  typedef CGAL::Tetrahedral_remeshing::Remeshing_vertex_base_3<K, Info_vb> Vb;
  typedef CGAL::Tetrahedral_remeshing::Remeshing_cell_base_3<K> Cb;
  typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
  typedef CGAL::Triangulation_3<K, Tds> Triangulation;
  typedef typename Triangulation::Vertex_handle Vertex_handle;
  typedef typename Triangulation::Cell_handle Cell_handle;
  typedef typename Triangulation::Facet Facet;
  typedef typename K::Point_3 Point;
  typedef std::array<std::size_t, 3> Triple;
  typedef std::array<std::size_t, 2> Pair;

  /// Reads the property maps for the optimizer: listed triangles of non-zero reference.
  struct Facet_constraint_map
  {
    typedef Facet key_type;
    typedef bool value_type;
    typedef bool reference;
    typedef boost::readable_property_map_tag category;
    const Medit_triangulation_3* m = nullptr;
    friend bool get(const Facet_constraint_map& map, const Facet& f) { return map.m->is_listed_constraint(f); }
  };
  /// Listed edges.
  struct Edge_constraint_map
  {
    typedef std::pair<Vertex_handle, Vertex_handle> key_type;
    typedef bool value_type;
    typedef bool reference;
    typedef boost::readable_property_map_tag category;
    const Medit_triangulation_3* m = nullptr;
    friend bool get(const Edge_constraint_map& map, const key_type& e)
    {
      return map.m->is_constrained_edge(e.first, e.second);
    }
  };
  /// Corners and required vertices.
  struct Vertex_constraint_map
  {
    typedef Vertex_handle key_type;
    typedef bool value_type;
    typedef bool reference;
    typedef boost::readable_property_map_tag category;
    const Medit_triangulation_3* m = nullptr;
    friend bool get(const Vertex_constraint_map& map, const Vertex_handle& v) { return map.m->is_constrained_vertex(v); }
  };

  /// Builds the triangulation; throws `Medit_error` when the input is not a valid mesh.
  explicit Medit_triangulation_3(const Medit_mesh& mesh, const Medit_build_options& options = Medit_build_options())
    : m_mesh(mesh)
  {
    build(options);
  }

  Medit_triangulation_3(const Medit_triangulation_3&) = delete;
  Medit_triangulation_3& operator=(const Medit_triangulation_3&) = delete;

  Triangulation& triangulation() { return m_tr; }
  const Triangulation& triangulation() const { return m_tr; }
  /// the mesh it was built from
  const Medit_mesh& input() const { return m_mesh; }

  Facet_constraint_map facet_is_constrained_map() const { return Facet_constraint_map{this}; }
  Edge_constraint_map edge_is_constrained_map() const { return Edge_constraint_map{this}; }
  Vertex_constraint_map vertex_is_constrained_map() const { return Vertex_constraint_map{this}; }

  std::size_t number_of_reoriented_tetrahedra() const { return m_reoriented; }
  std::size_t number_of_unused_vertices() const { return m_unused; }
  std::size_t number_of_subdomains() const { return m_references.size(); }
  std::size_t number_of_constrained_edges() const { return m_edges.size(); }
  std::size_t number_of_constrained_vertices() const
  {
    return static_cast<std::size_t>(std::count(m_constrained_vertex.begin(), m_constrained_vertex.end(), char(1)));
  }
  std::size_t number_of_listed_constrained_triangles() const { return m_listed.size(); }

  /// the MEDIT reference of subdomain `s` (`1..number_of_subdomains()`)
  int reference_of_subdomain(int s) const
  {
    if(s < 1 || static_cast<std::size_t>(s) > m_references.size()) return 0;
    return m_references[static_cast<std::size_t>(s - 1)];
  }

  /// the file index of `v`, or `Medit_vertex_info::no_index` for a new vertex
  static std::size_t input_index(Vertex_handle v) { return v->info().input_index; }

  /// a listed triangle of non-zero reference
  bool is_listed_constraint(const Facet& f) const
  {
    Triple t;
    int k = 0;
    for(int j = 0; j < 4; ++j)
      if(j != f.second) {
        if(m_tr.is_infinite(f.first->vertex(j))) return false;
        t[k++] = input_index(f.first->vertex(j));
      }
    if(t[0] == Medit_vertex_info::no_index || t[1] == Medit_vertex_info::no_index || t[2] == Medit_vertex_info::no_index)
      return false;
    std::sort(t.begin(), t.end());
    return std::binary_search(m_listed.begin(), m_listed.end(), t);
  }
  bool is_constrained_edge(Vertex_handle a, Vertex_handle b) const
  {
    if(m_edges.empty() || m_tr.is_infinite(a) || m_tr.is_infinite(b)) return false;
    Pair e = {input_index(a), input_index(b)};
    if(e[0] == Medit_vertex_info::no_index || e[1] == Medit_vertex_info::no_index) return false;
    if(e[0] > e[1]) std::swap(e[0], e[1]);
    return std::binary_search(m_edges.begin(), m_edges.end(), e);
  }
  bool is_constrained_vertex(Vertex_handle v) const
  {
    if(m_tr.is_infinite(v)) return true;
    const std::size_t i = input_index(v);
    return i != Medit_vertex_info::no_index && m_constrained_vertex[i] != 0;
  }
  /// boundary facets, facets between subdomains, listed triangles of non-zero reference
  bool is_constrained_facet(Cell_handle c, int i) const
  {
    const Cell_handle n = c->neighbor(i);
    if(m_tr.is_infinite(c) || m_tr.is_infinite(n)) return true;
    if(c->subdomain_index() != n->subdomain_index()) return true;
    return is_listed_constraint(Facet(c, i));
  }

  /*!
  The current mesh, with the references of the input: the input vertices still present, in
  their order, then the new vertices (reference 0); every finite cell with the reference of its
  subdomain; as triangles, the constrained facets (boundary, interfaces, listed triangles of
  non-zero reference): each as listed in the input (orientation and reference, several times if
  listed several times), the ones not listed last with reference 0 (boundary facets oriented
  outwards); the listed edges, corners, required vertices, ridges and required edges, unchanged.
  Listed triangles of reference 0 inside a subdomain are dropped: they may no longer exist.
  */
  Medit_mesh to_medit() const
  {
    Medit_mesh out;
    out.name = m_mesh.name;
    const std::size_t none = Medit_vertex_info::no_index;
    // Vertices.
    std::vector<std::size_t> output_of_input(m_mesh.vertices.size(), none);
    std::vector<Vertex_handle> fresh;
    for(auto v = m_tr.finite_vertices_begin(); v != m_tr.finite_vertices_end(); ++v) {
      const std::size_t i = input_index(v);
      if(i == none) fresh.push_back(v);
      else output_of_input[i] = 0; // present
    }
    for(std::size_t i = 0; i < output_of_input.size(); ++i)
      if(output_of_input[i] != none) {
        output_of_input[i] = out.vertices.size();
        out.vertices.push_back(m_mesh.vertices[i]);
        out.vertex_references.push_back(m_mesh.vertex_references[i]);
      }
    std::unordered_map<const void*, std::size_t> output_of_fresh;
    for(Vertex_handle v : fresh) {
      output_of_fresh[&*v] = out.vertices.size();
      const Point& p = v->point();
      out.vertices.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
      out.vertex_references.push_back(0);
    }
    auto index_of = [&](Vertex_handle v) {
      const std::size_t i = input_index(v);
      return i == none ? output_of_fresh.at(&*v) : output_of_input[i];
    };
    // Tetrahedra.
    for(auto c = m_tr.finite_cells_begin(); c != m_tr.finite_cells_end(); ++c) {
      if(c->subdomain_index() == 0) continue;
      out.tetrahedra.push_back({index_of(c->vertex(0)), index_of(c->vertex(1)), index_of(c->vertex(2)), index_of(c->vertex(3))});
      out.tetrahedron_references.push_back(reference_of_subdomain(c->subdomain_index()));
    }
    // Constrained facets of the current mesh, as sorted output index triples, with an outward
    // orientation.
    std::vector<std::pair<Triple, Triple>> constrained; // (sorted, oriented)
    for(auto c = m_tr.finite_cells_begin(); c != m_tr.finite_cells_end(); ++c) {
      if(c->subdomain_index() == 0) continue;
      for(int i = 0; i < 4; ++i) {
        const Cell_handle n = c->neighbor(i);
        const bool outside = m_tr.is_infinite(n) || n->subdomain_index() == 0;
        if(!outside && n->subdomain_index() < c->subdomain_index()) continue; // seen from n
        if(!outside && n->subdomain_index() == c->subdomain_index() &&
           (!is_listed_constraint(Facet(c, i)) || &*n < &*c))
          continue;
        Triple o;
        int k = 0;
        for(int j = 0; j < 4; ++j)
          if(j != i) o[k++] = index_of(c->vertex(j));
        if(i == 1 || i == 3) std::swap(o[0], o[1]); // outward normal
        Triple s = o;
        std::sort(s.begin(), s.end());
        constrained.emplace_back(s, o);
      }
    }
    std::sort(constrained.begin(), constrained.end());
    std::vector<char> listed(constrained.size(), 0);
    for(std::size_t t = 0; t < m_mesh.triangles.size(); ++t) {
      Triple s;
      bool present = true;
      for(int k = 0; k < 3; ++k) {
        s[k] = output_of_input[m_mesh.triangles[t][k]];
        if(s[k] == none) present = false;
      }
      if(!present) continue;
      const Triple o = s;
      std::sort(s.begin(), s.end());
      auto it = std::lower_bound(constrained.begin(), constrained.end(), std::make_pair(s, Triple{0, 0, 0}));
      if(it == constrained.end() || it->first != s) continue; // no longer a constrained facet
      listed[static_cast<std::size_t>(it - constrained.begin())] = 1;
      out.triangles.push_back(o);
      out.triangle_references.push_back(m_mesh.triangle_references[t]);
    }
    // Unlisted constrained facets, in the order of the cells.
    for(std::size_t k = 0; k < constrained.size(); ++k)
      if(!listed[k]) {
        out.triangles.push_back(constrained[k].second);
        out.triangle_references.push_back(0);
      }
    // Edges, corners: unchanged (constrained, so still there).
    auto map_vertex = [&](std::size_t i) {
      const std::size_t o = output_of_input[i];
      if(o == none) throw std::logic_error("Medit_triangulation_3::to_medit(): a constrained vertex was removed");
      return o;
    };
    for(std::size_t e = 0; e < m_mesh.edges.size(); ++e) {
      out.edges.push_back({map_vertex(m_mesh.edges[e][0]), map_vertex(m_mesh.edges[e][1])});
      out.edge_references.push_back(m_mesh.edge_references[e]);
    }
    for(std::size_t v : m_mesh.corners)
      if(!m_unused_vertex[v]) out.corners.push_back(map_vertex(v));
    for(std::size_t v : m_mesh.required_vertices)
      if(!m_unused_vertex[v]) out.required_vertices.push_back(map_vertex(v));
    out.ridges = m_mesh.ridges;
    out.required_edges = m_mesh.required_edges;
    return out;
  }

private:
  [[noreturn]] void fail(Medit_error::Kind kind, std::size_t line, const std::string& problem) const
  {
    throw Medit_error(kind, m_mesh.name, line, problem);
  }
  std::size_t line_of(const std::vector<std::size_t>& lines, std::size_t i) const
  {
    return i < lines.size() ? lines[i] : 0;
  }
  std::size_t tet_line(std::size_t t) const { return line_of(m_mesh.tetrahedron_lines, t); }
  static std::string tet_name(std::size_t t) { return "tetrahedron " + std::to_string(t + 1); }

  void build(const Medit_build_options& options)
  {
    typedef typename K::Point_3 P;
    const Medit_mesh& m = m_mesh;
    const std::size_t nv = m.vertices.size(), nt = m.tetrahedra.size();
    if(nt == 0) fail(Medit_error::EMPTY, m.end_line, "empty mesh: no tetrahedra");

    // Duplicate vertices.
    {
      std::vector<std::size_t> order(nv);
      for(std::size_t i = 0; i < nv; ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return m.vertices[a] < m.vertices[b] || (m.vertices[a] == m.vertices[b] && a < b);
      });
      for(std::size_t k = 1; k < nv; ++k)
        if(m.vertices[order[k]] == m.vertices[order[k - 1]])
          fail(Medit_error::INVALID_GEOMETRY, line_of(m.vertex_lines, order[k]),
               "vertex " + std::to_string(order[k] + 1) + " has the same coordinates as vertex " +
                 std::to_string(order[k - 1] + 1));
    }
    std::vector<P> points(nv);
    for(std::size_t i = 0; i < nv; ++i) points[i] = P(m.vertices[i][0], m.vertices[i][1], m.vertices[i][2]);

    // Orientation (exact).
    m_tets = m.tetrahedra;
    {
      std::size_t flat = 0, inverted = 0, first_flat = nt, first_inverted = nt;
      for(std::size_t t = 0; t < nt; ++t) {
        const auto& a = m_tets[t];
        const CGAL::Orientation o = CGAL::orientation(points[a[0]], points[a[1]], points[a[2]], points[a[3]]);
        if(o == CGAL::COPLANAR) {
          if(flat++ == 0) first_flat = t;
        } else if(o == CGAL::NEGATIVE) {
          if(inverted++ == 0) first_inverted = t;
          if(options.reorient) std::swap(m_tets[t][0], m_tets[t][1]);
        }
      }
      if(flat > 0)
        fail(Medit_error::INVALID_GEOMETRY, tet_line(first_flat),
             tet_name(first_flat) + " has zero volume (" + std::to_string(flat) + " flat tetrahedr" +
               (flat == 1 ? "on" : "a") + " in all)");
      if(inverted > 0 && !options.reorient)
        fail(Medit_error::INVERTED, tet_line(first_inverted),
             std::to_string(inverted) + " inverted (negatively oriented) tetrahedr" + (inverted == 1 ? "on" : "a") +
               ", the first is " + tet_name(first_inverted));
      m_reoriented = options.reorient ? inverted : 0;
    }

    // Repeated tetrahedra.
    {
      std::vector<std::pair<std::array<std::size_t, 4>, std::size_t>> sorted(nt);
      for(std::size_t t = 0; t < nt; ++t) {
        sorted[t].first = m_tets[t];
        std::sort(sorted[t].first.begin(), sorted[t].first.end());
        sorted[t].second = t;
      }
      std::sort(sorted.begin(), sorted.end());
      for(std::size_t k = 1; k < nt; ++k)
        if(sorted[k].first == sorted[k - 1].first)
          fail(Medit_error::NON_MANIFOLD, tet_line(sorted[k].second),
               tet_name(sorted[k].second) + " has the same vertices as " + tet_name(sorted[k - 1].second));
    }

    // Subdomains: distinct references -> 1..n.
    m_references = m.tetrahedron_references;
    std::sort(m_references.begin(), m_references.end());
    m_references.erase(std::unique(m_references.begin(), m_references.end()), m_references.end());

    // Facets: sorted vertex triples.
    struct Facet_entry
    {
      Triple key;
      std::size_t tet;
      int local;
      bool operator<(const Facet_entry& o) const
      {
        return key < o.key || (key == o.key && (tet < o.tet || (tet == o.tet && local < o.local)));
      }
    };
    std::vector<Facet_entry> facets;
    facets.reserve(4 * nt);
    for(std::size_t t = 0; t < nt; ++t)
      for(int i = 0; i < 4; ++i) {
        Facet_entry e;
        int k = 0;
        for(int j = 0; j < 4; ++j)
          if(j != i) e.key[k++] = m_tets[t][j];
        std::sort(e.key.begin(), e.key.end());
        e.tet = t;
        e.local = i;
        facets.push_back(e);
      }
    std::sort(facets.begin(), facets.end());
    auto triple_name = [](const Triple& k) {
      return "(" + std::to_string(k[0] + 1) + " " + std::to_string(k[1] + 1) + " " + std::to_string(k[2] + 1) + ")";
    };

    // Vertices used by the tetrahedra.
    m_unused_vertex.assign(nv, 1);
    for(const auto& t : m_tets)
      for(std::size_t v : t) m_unused_vertex[v] = 0;
    m_unused = static_cast<std::size_t>(std::count(m_unused_vertex.begin(), m_unused_vertex.end(), char(1)));

    // The TDS.
    auto& tds = m_tr.tds();
    // The empty triangulation has the infinite vertex and one cell (dimension -1): keep the vertex.
    tds.cells().clear();
    tds.set_dimension(3);
    const Vertex_handle inf = m_tr.infinite_vertex();
    std::vector<Vertex_handle> vh(nv);
    for(std::size_t i = 0; i < nv; ++i) {
      if(m_unused_vertex[i]) continue;
      vh[i] = tds.create_vertex();
      vh[i]->set_point(points[i]);
      vh[i]->info().input_index = i;
    }
    std::vector<Cell_handle> cells(nt);
    for(std::size_t t = 0; t < nt; ++t) {
      const auto& a = m_tets[t];
      cells[t] = tds.create_cell(vh[a[0]], vh[a[1]], vh[a[2]], vh[a[3]]);
      const std::size_t s = static_cast<std::size_t>(
        std::lower_bound(m_references.begin(), m_references.end(), m.tetrahedron_references[t]) - m_references.begin());
      cells[t]->set_subdomain_index(static_cast<int>(s + 1));
    }

    // Interior facets: two tetrahedra on both sides; boundary facets: infinite cells.
    struct Boundary_edge
    {
      Pair key;
      Cell_handle cell;
      int index;
      bool operator<(const Boundary_edge& o) const { return key < o.key; }
    };
    std::vector<Boundary_edge> boundary_edges;
    std::vector<Cell_handle> infinite_cells;
    std::vector<std::pair<Triple, std::size_t>> boundary; // (vertices, tetrahedron)
    for(std::size_t k = 0; k < facets.size();) {
      std::size_t l = k + 1;
      while(l < facets.size() && facets[l].key == facets[k].key) ++l;
      if(l - k > 2)
        fail(Medit_error::NON_MANIFOLD, tet_line(facets[k + 2].tet),
             "non-manifold mesh: facet " + triple_name(facets[k].key) + " is shared by " + std::to_string(l - k) +
               " tetrahedra (" + std::to_string(facets[k].tet + 1) + ", " + std::to_string(facets[k + 1].tet + 1) +
               ", " + std::to_string(facets[k + 2].tet + 1) + (l - k > 3 ? ", ...)" : ")"));
      if(l - k == 2) {
        const Facet_entry &f = facets[k], &g = facets[k + 1];
        const Triple& key = f.key;
        const std::size_t df = m_tets[f.tet][f.local], dg = m_tets[g.tet][g.local];
        if(CGAL::orientation(points[key[0]], points[key[1]], points[key[2]], points[df]) ==
           CGAL::orientation(points[key[0]], points[key[1]], points[key[2]], points[dg]))
          fail(Medit_error::NON_MANIFOLD, tet_line(g.tet),
               "tetrahedra " + std::to_string(f.tet + 1) + " and " + std::to_string(g.tet + 1) +
                 " overlap: they are on the same side of their common facet " + triple_name(key));
        tds.set_adjacency(cells[f.tet], f.local, cells[g.tet], g.local);
      } else {
        const Facet_entry& f = facets[k];
        boundary.emplace_back(f.key, f.tet);
        const Cell_handle c = cells[f.tet];
        std::array<Vertex_handle, 4> w = {c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)};
        w[f.local] = inf;
        std::swap(w[(f.local + 1) & 3], w[(f.local + 2) & 3]);
        const Cell_handle ic = tds.create_cell(w[0], w[1], w[2], w[3]);
        ic->set_subdomain_index(0);
        tds.set_adjacency(c, f.local, ic, f.local);
        infinite_cells.push_back(ic);
        for(int j = 0; j < 4; ++j) {
          if(j == f.local) continue;
          Boundary_edge e;
          int q = 0;
          for(int i = 0; i < 4; ++i)
            if(i != j && i != f.local) e.key[q++] = input_index(w[i]);
          if(e.key[0] > e.key[1]) std::swap(e.key[0], e.key[1]);
          e.cell = ic;
          e.index = j;
          boundary_edges.push_back(e);
        }
      }
      k = l;
    }
    std::stable_sort(boundary_edges.begin(), boundary_edges.end());
    for(std::size_t k = 0; k < boundary_edges.size();) {
      std::size_t l = k + 1;
      while(l < boundary_edges.size() && boundary_edges[l].key == boundary_edges[k].key) ++l;
      if(l - k != 2) {
        // The line of a tetrahedron that has the edge.
        std::size_t line = m.end_line;
        const Cell_handle ic = boundary_edges[k].cell;
        const Cell_handle c = ic->neighbor(ic->index(inf));
        for(std::size_t t = 0; t < nt; ++t)
          if(cells[t] == c) { line = tet_line(t); break; }
        fail(Medit_error::NON_MANIFOLD, line,
             "the boundary is not a manifold at edge (" + std::to_string(boundary_edges[k].key[0] + 1) + " " +
               std::to_string(boundary_edges[k].key[1] + 1) + "): it is in " + std::to_string(l - k) +
               " boundary triangles");
      }
      tds.set_adjacency(boundary_edges[k].cell, boundary_edges[k].index, boundary_edges[k + 1].cell,
                        boundary_edges[k + 1].index);
      k = l;
    }
    if(!infinite_cells.empty()) inf->set_cell(infinite_cells.front());

    // Stars: every finite vertex's cells (finite and infinite) connected through facets.
    std::vector<std::size_t> degree(nv, 0);
    for(const Cell_handle& c : cells)
      for(int i = 0; i < 4; ++i) ++degree[input_index(c->vertex(i))];
    for(const Cell_handle& c : infinite_cells)
      for(int i = 0; i < 4; ++i)
        if(c->vertex(i) != inf) ++degree[input_index(c->vertex(i))];
    for(std::size_t t = 0; t < nt; ++t)
      for(int i = 0; i < 4; ++i) cells[t]->vertex(i)->set_cell(cells[t]);
    std::vector<Cell_handle> stack, seen;
    for(std::size_t i = 0; i < nv; ++i) {
      if(m_unused_vertex[i]) continue;
      const Vertex_handle v = vh[i];
      stack.assign(1, v->cell());
      seen.assign(1, v->cell());
      v->cell()->tds_data().mark_in_conflict();
      while(!stack.empty()) {
        const Cell_handle c = stack.back();
        stack.pop_back();
        const int iv = c->index(v);
        for(int j = 0; j < 4; ++j) {
          if(j == iv) continue;
          const Cell_handle n = c->neighbor(j);
          if(n->tds_data().is_in_conflict()) continue;
          n->tds_data().mark_in_conflict();
          stack.push_back(n);
          seen.push_back(n);
        }
      }
      for(const Cell_handle& c : seen) c->tds_data().clear();
      if(seen.size() != degree[i]) {
        bool on_boundary = false;
        for(const Cell_handle& c : seen)
          if(c->has_vertex(inf)) on_boundary = true;
        fail(Medit_error::NON_MANIFOLD, line_of(m.vertex_lines, i),
             std::string(on_boundary ? "the boundary is" : "the mesh is") + " not a manifold at vertex " +
               std::to_string(i + 1) + " (its tetrahedra form several pieces joined at the vertex)");
      }
    }

    check_embedding(points, boundary);

    // Listed triangles: facets of the mesh; those of non-zero reference are constraints.
    for(std::size_t t = 0; t < m.triangles.size(); ++t) {
      Triple key = m.triangles[t];
      std::sort(key.begin(), key.end());
      Facet_entry probe;
      probe.key = key;
      probe.tet = 0;
      probe.local = -1;
      auto it = std::lower_bound(facets.begin(), facets.end(), probe);
      if(it == facets.end() || it->key != key)
        fail(Medit_error::INVALID_INDEX, line_of(m.triangle_lines, t),
             "triangle " + std::to_string(t + 1) + " " + triple_name(key) + " is not a facet of any tetrahedron");
      if(m.triangle_references[t] != 0) m_listed.push_back(key);
    }
    std::sort(m_listed.begin(), m_listed.end());
    m_listed.erase(std::unique(m_listed.begin(), m_listed.end()), m_listed.end());

    // Listed edges: edges of the mesh.
    for(std::size_t e = 0; e < m.edges.size(); ++e) {
      const Pair& a = m.edges[e];
      Cell_handle c;
      int i = 0, j = 0;
      if(m_unused_vertex[a[0]] || m_unused_vertex[a[1]] || !m_tr.is_edge(vh[a[0]], vh[a[1]], c, i, j))
        fail(Medit_error::INVALID_INDEX, line_of(m.edge_lines, e),
             "edge " + std::to_string(e + 1) + " (" + std::to_string(a[0] + 1) + " " + std::to_string(a[1] + 1) +
               ") is not an edge of any tetrahedron");
      m_edges.push_back({(std::min)(a[0], a[1]), (std::max)(a[0], a[1])});
    }
    std::sort(m_edges.begin(), m_edges.end());
    m_edges.erase(std::unique(m_edges.begin(), m_edges.end()), m_edges.end());

    m_constrained_vertex.assign(nv, 0);
    for(std::size_t v : m.corners) m_constrained_vertex[v] = 1;
    for(std::size_t v : m.required_vertices) m_constrained_vertex[v] = 1;
  }

  // The checks of the whole mesh, after the local ones (each facet in at most two tetrahedra, on
  // both sides of it, a manifold boundary, connected stars), which do not see two copies of a mesh
  // that overlap, one inside the other, or tetrahedra that wind twice around an edge: the boundary
  // triangles must not intersect each other except at common vertices and edges, and no vertex
  // may lie in a tetrahedron (closed) it is not a vertex of. Both are exact, and take
  // O(n log n) time (CGAL's box intersection) for meshes whose elements have bounded overlaps.
  void check_embedding(const std::vector<Point>& points, const std::vector<std::pair<Triple, std::size_t>>& boundary) const
  {
    typedef CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t> Box;
    struct Found
    {
      std::size_t a, b;
    };
    auto triple_name = [](const Triple& k) {
      return "(" + std::to_string(k[0] + 1) + " " + std::to_string(k[1] + 1) + " " + std::to_string(k[2] + 1) + ")";
    };
    // Boundary triangles.
    {
      std::vector<Box> boxes;
      boxes.reserve(boundary.size());
      for(std::size_t i = 0; i < boundary.size(); ++i) {
        const Triple& t = boundary[i].first;
        boxes.emplace_back(points[t[0]].bbox() + points[t[1]].bbox() + points[t[2]].bbox(), i);
      }
      try {
        CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
          if(internal::triangles_intersect<K>(points, boundary[x.info()].first, boundary[y.info()].first))
            throw Found{(std::min)(x.info(), y.info()), (std::max)(x.info(), y.info())};
        });
      } catch(const Found& f) {
        fail(Medit_error::NOT_EMBEDDED, tet_line(boundary[f.b].second),
             "the boundary intersects itself: boundary triangles " + triple_name(boundary[f.a].first) + " (of " +
               tet_name(boundary[f.a].second) + ") and " + triple_name(boundary[f.b].first) + " (of " +
               tet_name(boundary[f.b].second) + ") meet elsewhere than at a common vertex or edge " +
               "(overlapping or self-intersecting mesh)");
      }
    }
    // Vertices in the tetrahedra of others.
    {
      std::vector<Box> vertex_boxes, tet_boxes;
      for(std::size_t i = 0; i < points.size(); ++i)
        if(!m_unused_vertex[i]) vertex_boxes.emplace_back(points[i].bbox(), i);
      tet_boxes.reserve(m_tets.size());
      for(std::size_t t = 0; t < m_tets.size(); ++t) {
        const auto& a = m_tets[t];
        tet_boxes.emplace_back(points[a[0]].bbox() + points[a[1]].bbox() + points[a[2]].bbox() + points[a[3]].bbox(), t);
      }
      const auto orientation = K().orientation_3_object();
      try {
        CGAL::box_intersection_d(vertex_boxes.begin(), vertex_boxes.end(), tet_boxes.begin(), tet_boxes.end(),
                                 [&](const Box& vb, const Box& tb) {
          const std::size_t v = vb.info();
          const auto& a = m_tets[tb.info()];
          if(a[0] == v || a[1] == v || a[2] == v || a[3] == v) return;
          // The tetrahedron is positively oriented: the point is in it (closed) when none of the
          // four tetrahedra with a vertex replaced by it is negative.
          const Point& q = points[v];
          for(int k = 0; k < 4; ++k) {
            std::array<const Point*, 4> r = {&points[a[0]], &points[a[1]], &points[a[2]], &points[a[3]]};
            r[k] = &q;
            if(orientation(*r[0], *r[1], *r[2], *r[3]) == CGAL::NEGATIVE) return;
          }
          throw Found{v, tb.info()};
        });
      } catch(const Found& f) {
        fail(Medit_error::NOT_EMBEDDED, line_of(m_mesh.vertex_lines, f.a),
             "the tetrahedra overlap: vertex " + std::to_string(f.a + 1) + " lies in " + tet_name(f.b) +
               ", which it is not a vertex of (the mesh covers some region more than once)");
      }
    }
  }

  Medit_mesh m_mesh;
  Triangulation m_tr;
  std::vector<std::array<std::size_t, 4>> m_tets;
  std::vector<int> m_references;
  std::vector<Triple> m_listed;
  std::vector<Pair> m_edges;
  std::vector<char> m_constrained_vertex, m_unused_vertex;
  std::size_t m_reoriented = 0, m_unused = 0;
};

} // namespace IO
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_IO_MEDIT_H
