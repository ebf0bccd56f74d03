// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#include <CGAL/Mesh_backtracking/IO/medit.h>

#ifndef CGAL_MESH_BACKTRACKING_IO_GMSH_H
#define CGAL_MESH_BACKTRACKING_IO_GMSH_H

#include <CGAL/Mesh_backtracking/IO/format_helpers.h>

#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

/// \file gmsh.h
/// Reading Gmsh `.msh` files (versions 2.2 and 4.1, ASCII and little-endian binary) of
/// tetrahedra and triangles into a `Medit_mesh`, and writing them (2.2 or 4.1, ASCII).

namespace CGAL {
namespace Mesh_backtracking {
namespace IO {
namespace internal {

// The number of nodes of a Gmsh element type, 0 for an unknown type.
inline std::size_t gmsh_nodes_of_type(long long type)
{
  static const unsigned char n[] = {0, 2, 3, 4, 4, 8, 6, 5, 3, 6, 9, 10, 27, 18, 14, 1, 8, 20, 15, 13, 9, 10, 12, 15, 15, 21, 4, 5, 6, 20, 35, 56};
  if(type >= 1 && type < static_cast<long long>(sizeof(n))) return n[type];
  return 0;
}

inline std::string gmsh_type_name(long long type)
{
  switch(type) {
  case 1: return "line";
  case 2: return "triangle";
  case 3: return "quadrangle";
  case 4: return "tetrahedron";
  case 5: return "hexahedron";
  case 6: return "prism";
  case 7: return "pyramid";
  case 8: return "second-order line";
  case 9: return "second-order triangle";
  case 11: return "second-order tetrahedron";
  case 15: return "point";
  default: return "element type " + std::to_string(type);
  }
}

class Gmsh_reader
{
public:
  Gmsh_reader(const std::string& text, const std::string& name) : m_cur(text, name), m_name(name) {}

  Medit_mesh read()
  {
    m_mesh.name = m_name;
    std::string_view t = m_cur.token();
    if(t.empty()) throw Medit_error(Medit_error::EMPTY, m_name, 1, "empty file");
    if(t != "$MeshFormat")
      m_cur.fail(Medit_error::UNKNOWN_FORMAT, "not a Gmsh .msh file (it starts with " + quote(t) + ", not '$MeshFormat')");
    const std::string_view version = m_cur.token("the version");
    if(version == "2.2" || version == "2.1" || version == "2") m_version = 2;
    else if(version == "4.1") m_version = 4;
    else m_cur.fail(Medit_error::UNKNOWN_FORMAT, "Gmsh format version " + quote(version) + ": only 2.2 and 4.1 are supported");
    const long long file_type = m_cur.integer("the file type (0 ASCII, 1 binary)");
    const long long data_size = m_cur.integer("the data size");
    if(file_type != 0 && file_type != 1) m_cur.fail(Medit_error::SYNTAX, "file type " + std::to_string(file_type) + " (0 or 1 expected)");
    m_binary = file_type == 1;
    if(data_size != 8) m_cur.fail(Medit_error::UNKNOWN_FORMAT, "data size " + std::to_string(data_size) + ": only 8 is supported");
    if(m_binary) {
      m_cur.rest_of_line();
      const std::size_t at = m_cur.pos();
      const std::int32_t one = m_cur.binary<std::int32_t>("the endianness check (1)");
      if(one != 1)
        m_cur.fail_at_offset(Medit_error::UNKNOWN_FORMAT, at, one == 0x01000000 ? "big-endian binary file: only little-endian is supported"
                                                                                : "bad endianness check (not 1)");
    }
    expect("$EndMeshFormat");
    bool seen_nodes = false, seen_elements = false;
    for(;;) {
      t = m_cur.token();
      if(t.empty()) break;
      if(t.size() < 2 || t[0] != '$') m_cur.fail(Medit_error::SYNTAX, "expected a section ($Name), found " + quote(t));
      const std::string section(t.substr(1));
      // Binary data starts on the line after the section's name.
      if(m_binary && m_version == 4 && (section == "Nodes" || section == "Elements" || section == "Entities")) end_ascii_line();
      if(section == "Nodes") {
        if(seen_nodes) m_cur.fail(Medit_error::SYNTAX, "second $Nodes section");
        seen_nodes = true;
        m_version == 2 ? nodes_2() : nodes_4();
      } else if(section == "Elements") {
        if(!seen_nodes) m_cur.fail(Medit_error::SYNTAX, "$Elements before $Nodes");
        if(seen_elements) m_cur.fail(Medit_error::SYNTAX, "second $Elements section");
        seen_elements = true;
        m_version == 2 ? elements_2() : elements_4();
      } else if(section == "Entities" && m_version == 4) {
        entities_4();
      } else if(section == "PartitionedEntities") {
        m_cur.fail(Medit_error::UNKNOWN_FORMAT, "partitioned meshes ($PartitionedEntities) are not supported");
      } else if(section.compare(0, 3, "End") == 0) {
        m_cur.fail(Medit_error::SYNTAX, "unexpected " + quote(t));
      } else {
        // Skipped: $PhysicalNames, $NodeData, $ElementData, $Periodic, $Comments, ...
        const std::string end = "$End" + section;
        const std::size_t e = m_cur.data().find(end, m_cur.pos());
        if(e == std::string::npos) m_cur.fail(Medit_error::SYNTAX, "no " + end + " (truncated file?)");
        m_cur.set_pos(e);
        expect(end);
      }
    }
    if(!seen_nodes) m_cur.fail(Medit_error::SYNTAX, "no $Nodes section");
    if(!seen_elements) m_cur.fail(Medit_error::SYNTAX, "no $Elements section");
    check_elements(m_mesh, m_name, [&](int kind, std::size_t i) {
      return kind == 0 ? m_mesh.tetrahedron_lines[i] : m_mesh.triangle_lines[i];
    });
    m_mesh.end_line = m_cur.line();
    return m_mesh;
  }

private:
  void expect(const std::string& keyword)
  {
    const std::string_view t = m_cur.token();
    if(t != keyword)
      m_cur.fail(Medit_error::SYNTAX, "expected " + keyword + ", found " + (t.empty() ? std::string("the end of the file (truncated file?)") : quote(t)));
  }
  // After an ASCII count in a binary file: the end of its line.
  void end_ascii_line()
  {
    const std::string_view r = m_cur.rest_of_line();
    for(char c : r)
      if(!Byte_cursor::is_space(c)) m_cur.fail(Medit_error::SYNTAX, "unexpected text " + quote(r) + " after the count");
  }
  std::size_t index_of_tag(long long tag, std::size_t element, std::size_t at)
  {
    const auto it = m_node_index.find(tag);
    if(it == m_node_index.end()) {
      const std::string problem = "element " + std::to_string(element) + ": node " + std::to_string(tag) + " is not in $Nodes";
      if(m_binary) m_cur.fail_at_offset(Medit_error::INVALID_INDEX, at, problem);
      m_cur.fail(Medit_error::INVALID_INDEX, problem);
    }
    return it->second;
  }
  void add_node(long long tag, const std::array<double, 3>& p, std::size_t at)
  {
    for(double x : p)
      if(!std::isfinite(x)) {
        const std::string problem = "node " + std::to_string(tag) + " has a non-finite coordinate";
        if(m_binary) m_cur.fail_at_offset(Medit_error::INVALID_GEOMETRY, at, problem);
        m_cur.fail(Medit_error::INVALID_GEOMETRY, problem);
      }
    if(!m_node_index.emplace(tag, m_mesh.vertices.size()).second) {
      const std::string problem = "node tag " + std::to_string(tag) + " appears twice";
      if(m_binary) m_cur.fail_at_offset(Medit_error::INVALID_INDEX, at, problem);
      m_cur.fail(Medit_error::INVALID_INDEX, problem);
    }
    m_mesh.vertices.push_back(p);
    m_mesh.vertex_references.push_back(0);
    m_mesh.vertex_lines.push_back(m_binary ? 0 : m_cur.token_line());
  }
  // Keeps a tetrahedron or a triangle; refuses volume and surface elements of other types.
  void add_element(long long type, const std::vector<long long>& tags, int reference, std::size_t element, std::size_t at)
  {
    if(type == 4 || type == 2) {
      const std::size_t line = m_binary ? 0 : m_cur.token_line();
      if(type == 4) {
        std::array<std::size_t, 4> e;
        for(int k = 0; k < 4; ++k) e[k] = index_of_tag(tags[k], element, at);
        m_mesh.tetrahedra.push_back(e);
        m_mesh.tetrahedron_references.push_back(reference);
        m_mesh.tetrahedron_lines.push_back(line);
      } else {
        std::array<std::size_t, 3> e;
        for(int k = 0; k < 3; ++k) e[k] = index_of_tag(tags[k], element, at);
        m_mesh.triangles.push_back(e);
        m_mesh.triangle_references.push_back(reference);
        m_mesh.triangle_lines.push_back(line);
      }
      return;
    }
    if(type == 1 || type == 15 || type == 8) return; // lines and points: ignored
    const std::string problem = "element " + std::to_string(element) + " is a " + gmsh_type_name(type) +
                                ": only tetrahedra (type 4) and triangles (type 2) are supported (points and lines are ignored)";
    if(m_binary) m_cur.fail_at_offset(Medit_error::UNKNOWN_FORMAT, at, problem);
    m_cur.fail(Medit_error::UNKNOWN_FORMAT, problem);
  }
  std::size_t nodes_of(long long type, std::size_t at)
  {
    const std::size_t n = gmsh_nodes_of_type(type);
    if(n == 0) {
      const std::string problem = "unknown element type " + std::to_string(type);
      if(m_binary) m_cur.fail_at_offset(Medit_error::UNKNOWN_FORMAT, at, problem);
      m_cur.fail(Medit_error::UNKNOWN_FORMAT, problem);
    }
    return n;
  }

  // --- version 2.2 ---
  void nodes_2()
  {
    const std::size_t n = m_cur.count("the number of nodes", m_binary ? 28 : 8);
    if(m_binary) end_ascii_line();
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t at = m_cur.pos();
      long long tag = 0;
      std::array<double, 3> p;
      if(m_binary) {
        tag = m_cur.binary<std::int32_t>("a node tag");
        for(double& x : p) x = m_cur.binary<double>("a coordinate");
      } else {
        tag = m_cur.integer("a node tag");
        for(double& x : p) x = m_cur.real("a coordinate");
      }
      add_node(tag, p, at);
    }
    expect("$EndNodes");
  }
  void elements_2()
  {
    const std::size_t n = m_cur.count("the number of elements", m_binary ? 16 : 8);
    std::vector<long long> tags;
    if(m_binary) {
      end_ascii_line();
      std::size_t read = 0;
      while(read < n) {
        const std::size_t at = m_cur.pos();
        const std::int32_t type = m_cur.binary<std::int32_t>("an element type");
        const std::int32_t count = m_cur.binary<std::int32_t>("a number of elements");
        const std::int32_t ntags = m_cur.binary<std::int32_t>("a number of tags");
        if(count < 1 || static_cast<std::size_t>(count) > n - read || ntags < 0 || ntags > 64)
          m_cur.fail_at_offset(Medit_error::SYNTAX, at, "bad element block header (" + std::to_string(count) + " elements of " + std::to_string(ntags) + " tags)");
        const std::size_t nodes = nodes_of(type, at);
        m_cur.check_count(static_cast<unsigned long long>(count), 4 * (1 + ntags + nodes), "elements");
        for(std::int32_t e = 0; e < count; ++e) {
          const std::size_t eat = m_cur.pos();
          const long long id = m_cur.binary<std::int32_t>("an element tag");
          int physical = 0;
          for(std::int32_t k = 0; k < ntags; ++k) {
            const std::int32_t v = m_cur.binary<std::int32_t>("an element's tag");
            if(k == 0) physical = v;
          }
          tags.resize(nodes);
          for(std::size_t k = 0; k < nodes; ++k) tags[k] = m_cur.binary<std::int32_t>("a node tag");
          add_element(type, tags, physical, static_cast<std::size_t>(id), eat);
        }
        read += static_cast<std::size_t>(count);
      }
    } else {
      for(std::size_t i = 0; i < n; ++i) {
        const long long id = m_cur.integer("an element tag");
        const long long type = m_cur.integer("an element type");
        const long long ntags = m_cur.integer("the number of tags");
        if(ntags < 0 || ntags > 64) m_cur.fail(Medit_error::SYNTAX, "element " + std::to_string(id) + ": bad number of tags " + std::to_string(ntags));
        const std::size_t nodes = nodes_of(type, 0);
        long long physical = 0;
        for(long long k = 0; k < ntags; ++k) {
          const long long v = m_cur.integer("an element's tag");
          if(k == 0) physical = v;
        }
        if(physical < (std::numeric_limits<int>::min)() || physical > (std::numeric_limits<int>::max)())
          m_cur.fail(Medit_error::SYNTAX, "element " + std::to_string(id) + ": physical tag out of range");
        tags.resize(nodes);
        for(std::size_t k = 0; k < nodes; ++k) tags[k] = m_cur.integer("a node tag");
        add_element(type, tags, static_cast<int>(physical), static_cast<std::size_t>(id), 0);
      }
    }
    expect("$EndElements");
  }

  // --- version 4.1 ---
  std::size_t size_value(const std::string& what, std::size_t bytes_each)
  {
    if(m_binary) {
      const std::size_t at = m_cur.pos();
      const std::uint64_t v = m_cur.binary<std::uint64_t>(what);
      if(bytes_each > 0 && v > m_cur.remaining() / bytes_each)
        m_cur.fail_at_offset(Medit_error::SYNTAX, at, what + " " + std::to_string(v) + ": that many cannot fit in the rest of the file (truncated file?)");
      return static_cast<std::size_t>(v);
    }
    if(bytes_each == 0) {
      const long long v = m_cur.integer(what);
      if(v < 0) m_cur.fail(Medit_error::SYNTAX, "negative " + what + ": " + std::to_string(v));
      return static_cast<std::size_t>(v);
    }
    return m_cur.count(what, bytes_each);
  }
  long long int_value(const std::string& what)
  {
    return m_binary ? static_cast<long long>(m_cur.binary<std::int32_t>(what)) : m_cur.integer(what);
  }
  double real_value(const std::string& what)
  {
    return m_binary ? m_cur.binary<double>(what) : m_cur.real(what);
  }
  void entities_4()
  {
    std::size_t count[4];
    for(int d = 0; d < 4; ++d) count[d] = size_value("a number of entities", m_binary ? 20 : 4);
    for(int d = 0; d < 4; ++d)
      for(std::size_t i = 0; i < count[d]; ++i) {
        const long long tag = int_value("an entity tag");
        for(int k = 0; k < (d == 0 ? 3 : 6); ++k) {
          if(m_binary) m_cur.binary<double>("a bounding box coordinate");
          else m_cur.token("a bounding box coordinate");
        }
        const std::size_t nphys = size_value("a number of physical tags", m_binary ? 4 : 2);
        long long first = 0;
        for(std::size_t k = 0; k < nphys; ++k) {
          const long long p = int_value("a physical tag");
          if(k == 0) first = p;
        }
        if(first < (std::numeric_limits<int>::min)() || first > (std::numeric_limits<int>::max)())
          m_cur.fail(Medit_error::SYNTAX, "physical tag out of range");
        m_physical[{d, tag}] = static_cast<int>(first);
        if(d > 0) {
          const std::size_t nb = size_value("a number of bounding entities", m_binary ? 4 : 2);
          for(std::size_t k = 0; k < nb; ++k) int_value("a bounding entity");
        }
      }
    expect("$EndEntities");
  }
  void nodes_4()
  {
    const std::size_t blocks = size_value("the number of node blocks", m_binary ? 20 : 8);
    const std::size_t total = size_value("the number of nodes", m_binary ? 32 : 8);
    size_value("the smallest node tag", 0);
    size_value("the largest node tag", 0);
    std::size_t read = 0;
    std::vector<long long> tags;
    for(std::size_t b = 0; b < blocks; ++b) {
      const long long dim = int_value("an entity dimension");
      int_value("an entity tag");
      const long long parametric = int_value("the parametric flag");
      const std::size_t n = size_value("the number of nodes of a block", m_binary ? 32 : 8);
      if(dim < 0 || dim > 3 || (parametric != 0 && parametric != 1))
        m_cur.fail(Medit_error::SYNTAX, "bad node block (dimension " + std::to_string(dim) + ", parametric " + std::to_string(parametric) + ")");
      if(n > total - read) m_cur.fail(Medit_error::SYNTAX, "the node blocks hold more nodes than the " + std::to_string(total) + " announced");
      tags.resize(n);
      for(std::size_t i = 0; i < n; ++i) {
        const std::size_t at = m_cur.pos();
        const std::uint64_t tag = m_binary ? m_cur.binary<std::uint64_t>("a node tag") : static_cast<std::uint64_t>(size_value("a node tag", 0));
        if(tag > static_cast<std::uint64_t>((std::numeric_limits<long long>::max)()))
          m_cur.fail_at_offset(Medit_error::SYNTAX, at, "node tag out of range");
        tags[i] = static_cast<long long>(tag);
      }
      for(std::size_t i = 0; i < n; ++i) {
        const std::size_t at = m_cur.pos();
        std::array<double, 3> p;
        for(double& x : p) x = real_value("a coordinate");
        if(parametric)
          for(long long k = 0; k < dim; ++k) real_value("a parametric coordinate");
        add_node(tags[i], p, at);
      }
      read += n;
    }
    if(read != total) m_cur.fail(Medit_error::SYNTAX, std::to_string(read) + " nodes in the blocks, " + std::to_string(total) + " announced");
    expect("$EndNodes");
  }
  void elements_4()
  {
    const std::size_t blocks = size_value("the number of element blocks", m_binary ? 20 : 8);
    const std::size_t total = size_value("the number of elements", m_binary ? 16 : 4);
    size_value("the smallest element tag", 0);
    size_value("the largest element tag", 0);
    std::size_t read = 0;
    std::vector<long long> tags;
    for(std::size_t b = 0; b < blocks; ++b) {
      const std::size_t at = m_cur.pos();
      const long long dim = int_value("an entity dimension");
      const long long entity = int_value("an entity tag");
      const long long type = int_value("an element type");
      const std::size_t nodes = nodes_of(type, at);
      const std::size_t n = size_value("the number of elements of a block", m_binary ? 8 * (1 + nodes) : 2 * (1 + nodes));
      if(n > total - read) m_cur.fail(Medit_error::SYNTAX, "the element blocks hold more elements than the " + std::to_string(total) + " announced");
      const auto it = m_physical.find({static_cast<int>(dim), entity});
      const int reference = it == m_physical.end() ? 0 : it->second;
      tags.resize(nodes);
      for(std::size_t i = 0; i < n; ++i) {
        const std::size_t eat = m_cur.pos();
        const std::size_t id = m_binary ? static_cast<std::size_t>(m_cur.binary<std::uint64_t>("an element tag")) : size_value("an element tag", 0);
        for(std::size_t k = 0; k < nodes; ++k) {
          const std::uint64_t v = m_binary ? m_cur.binary<std::uint64_t>("a node tag") : static_cast<std::uint64_t>(size_value("a node tag", 0));
          tags[k] = v > static_cast<std::uint64_t>((std::numeric_limits<long long>::max)()) ? -1 : static_cast<long long>(v);
        }
        add_element(type, tags, reference, id, eat);
      }
      read += n;
    }
    if(read != total) m_cur.fail(Medit_error::SYNTAX, std::to_string(read) + " elements in the blocks, " + std::to_string(total) + " announced");
    expect("$EndElements");
  }

  Byte_cursor m_cur;
  std::string m_name;
  Medit_mesh m_mesh;
  int m_version = 2;
  bool m_binary = false;
  std::unordered_map<long long, std::size_t> m_node_index;
  std::map<std::pair<int, long long>, int> m_physical;
};

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingIO

reads a Gmsh `.msh` file from its bytes `text`: format 2.2 or 4.1, ASCII or binary
(little-endian, data size 8). Its tetrahedra (type 4) and triangles (type 2) are kept, with the
physical group as reference (2.2: the first tag of an element; 4.1: the first physical tag of
its entity in `$Entities`; 0 without one); points and lines are ignored and other elements
refused. Node tags may be any distinct positive integers.

\throws Medit_error on any problem, with the line (ASCII) or the byte offset (binary)
*/
inline Medit_mesh read_gmsh_text(const std::string& text, const std::string& name)
{
  internal::Gmsh_reader reader(text, name);
  return reader.read();
}

/// \ingroup PkgMeshBacktrackingIO
/// reads the Gmsh file `filename`; see `read_gmsh_text()`.
inline Medit_mesh read_gmsh_file(const std::string& filename)
{
  return read_gmsh_text(internal::read_whole_file(filename), filename);
}

/// \ingroup PkgMeshBacktrackingIO
/// The versions `write_gmsh()` writes.
enum class Gmsh_version { V2_2, V4_1 };

/*!
\ingroup PkgMeshBacktrackingIO

writes the vertices, triangles and tetrahedra of `mesh` as an ASCII Gmsh `.msh` file of version
2.2 or 4.1, the references as physical groups (in 4.1, one entity per reference and element
dimension; a reference 0 gives an entity without a physical group). The elements keep their
order, so that `read_gmsh_text()` gives back the same mesh.
*/
inline void write_gmsh(std::ostream& os, const Medit_mesh& mesh, Gmsh_version version = Gmsh_version::V4_1)
{
  std::string out;
  const std::size_t nv = mesh.vertices.size(), nt = mesh.tetrahedra.size(), nf = mesh.triangles.size();
  out.reserve(64 * nv + 48 * (nt + nf) + 256);
  auto ref = [](const std::vector<int>& refs, std::size_t i) { return i < refs.size() ? refs[i] : 0; };
  auto point = [&](std::size_t i) {
    for(int k = 0; k < 3; ++k) {
      out += ' ';
      internal::append_double(out, mesh.vertices[i][k]);
    }
    out += '\n';
  };
  if(version == Gmsh_version::V2_2) {
    out += "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + std::to_string(nv) + "\n";
    for(std::size_t i = 0; i < nv; ++i) {
      internal::append_integer(out, static_cast<long long>(i + 1));
      point(i);
    }
    out += "$EndNodes\n$Elements\n" + std::to_string(nf + nt) + "\n";
    std::size_t id = 0;
    auto element = [&](int type, const auto& e, int r) {
      out += std::to_string(++id) + " " + std::to_string(type) + " 2 " + std::to_string(r) + " " + std::to_string(r);
      for(std::size_t v : e) out += " " + std::to_string(v + 1);
      out += '\n';
    };
    for(std::size_t i = 0; i < nf; ++i) element(2, mesh.triangles[i], ref(mesh.triangle_references, i));
    for(std::size_t i = 0; i < nt; ++i) element(4, mesh.tetrahedra[i], ref(mesh.tetrahedron_references, i));
    out += "$EndElements\n";
    os.write(out.data(), static_cast<std::streamsize>(out.size()));
    return;
  }
  // 4.1: an entity (tag 1, 2, ...) per distinct reference of each dimension.
  std::map<int, int> surface_of, volume_of;
  for(std::size_t i = 0; i < nf; ++i) surface_of.emplace(ref(mesh.triangle_references, i), 0);
  for(std::size_t i = 0; i < nt; ++i) volume_of.emplace(ref(mesh.tetrahedron_references, i), 0);
  int k = 0;
  for(auto& s : surface_of) s.second = ++k;
  k = 0;
  for(auto& v : volume_of) v.second = ++k;
  std::array<double, 6> box = {0., 0., 0., 0., 0., 0.};
  for(std::size_t i = 0; i < nv; ++i)
    for(int c = 0; c < 3; ++c) {
      if(i == 0 || mesh.vertices[i][c] < box[c]) box[c] = mesh.vertices[i][c];
      if(i == 0 || mesh.vertices[i][c] > box[3 + c]) box[3 + c] = mesh.vertices[i][c];
    }
  std::string box_text;
  for(double x : box) {
    box_text += ' ';
    internal::append_double(box_text, x);
  }
  out += "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 " + std::to_string(surface_of.size()) + " " +
         std::to_string(volume_of.size()) + "\n";
  for(const auto& s : surface_of)
    out += std::to_string(s.second) + box_text + (s.first != 0 ? " 1 " + std::to_string(s.first) : std::string(" 0")) + " 0\n";
  for(const auto& v : volume_of)
    out += std::to_string(v.second) + box_text + (v.first != 0 ? " 1 " + std::to_string(v.first) : std::string(" 0")) + " 0\n";
  out += "$EndEntities\n$Nodes\n";
  const int node_dim = volume_of.empty() ? 2 : 3;
  const int node_entity = 1;
  if(nv == 0) out += "0 0 0 0\n";
  else {
    out += "1 " + std::to_string(nv) + " 1 " + std::to_string(nv) + "\n" + std::to_string(node_dim) + " " +
           std::to_string(node_entity) + " 0 " + std::to_string(nv) + "\n";
    for(std::size_t i = 0; i < nv; ++i) out += std::to_string(i + 1) + "\n";
    for(std::size_t i = 0; i < nv; ++i) point(i);
  }
  out += "$EndNodes\n$Elements\n";
  // Blocks: runs of consecutive elements of the same reference, in order.
  std::string blocks;
  std::size_t number_of_blocks = 0, id = 0;
  auto runs = [&](const auto& elements, const std::vector<int>& refs, int dim, int type, const std::map<int, int>& entity_of) {
    for(std::size_t i = 0; i < elements.size();) {
      std::size_t j = i + 1;
      while(j < elements.size() && ref(refs, j) == ref(refs, i)) ++j;
      ++number_of_blocks;
      blocks += std::to_string(dim) + " " + std::to_string(entity_of.at(ref(refs, i))) + " " + std::to_string(type) + " " +
                std::to_string(j - i) + "\n";
      for(std::size_t e = i; e < j; ++e) {
        blocks += std::to_string(++id);
        for(std::size_t v : elements[e]) blocks += " " + std::to_string(v + 1);
        blocks += '\n';
      }
      i = j;
    }
  };
  runs(mesh.triangles, mesh.triangle_references, 2, 2, surface_of);
  runs(mesh.tetrahedra, mesh.tetrahedron_references, 3, 4, volume_of);
  out += std::to_string(number_of_blocks) + " " + std::to_string(nf + nt) + " " + (nf + nt > 0 ? "1 " : "0 ") +
         std::to_string(nf + nt) + "\n" + blocks + "$EndElements\n";
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

} // namespace IO
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_IO_GMSH_H
