// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#include <CGAL/Mesh_backtracking/IO/medit.h>

#ifndef CGAL_MESH_BACKTRACKING_IO_VTU_H
#define CGAL_MESH_BACKTRACKING_IO_VTU_H

#include <CGAL/Mesh_backtracking/IO/format_helpers.h>

#include <map>
#include <string>
#include <vector>

/// \file vtu.h
/// Reading VTK XML unstructured grids (`.vtu`) of tetrahedra and triangles into a `Medit_mesh`,
/// and writing them with base64-encoded (optionally zlib-compressed) arrays.

namespace CGAL {
namespace Mesh_backtracking {
namespace IO {
namespace internal {

struct Vtu_array
{
  std::string section; // Points, Cells, CellData, PointData, FieldData, ...
  std::map<std::string, std::string> attributes;
  std::size_t content_begin = 0, content_end = 0, line = 0;
  std::string attribute(const std::string& key) const
  {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
};

// Numbers of an array, as integers or as reals.
struct Vtu_values
{
  bool real = false;
  std::vector<long long> integers;
  std::vector<double> reals;
  std::size_t size() const { return real ? reals.size() : integers.size(); }
};

class Vtu_reader
{
public:
  Vtu_reader(const std::string& text, const std::string& name) : m_text(text), m_name(name) {}

  Medit_mesh read()
  {
    parse_xml();
    Medit_mesh mesh;
    mesh.name = m_name;
    const Vtu_array* points = nullptr;
    const Vtu_array *connectivity = nullptr, *offsets = nullptr, *types = nullptr;
    std::vector<const Vtu_array*> cell_data;
    for(const Vtu_array& a : m_arrays) {
      const std::string n = a.attribute("Name");
      if(a.section == "Points" && points == nullptr) points = &a;
      else if(a.section == "Cells") {
        if(n == "connectivity") connectivity = &a;
        else if(n == "offsets") offsets = &a;
        else if(n == "types") types = &a;
      } else if(a.section == "CellData")
        cell_data.push_back(&a);
    }
    if(points == nullptr) fail(Medit_error::SYNTAX, m_piece_line, "no Points array in the Piece");
    if(connectivity == nullptr || offsets == nullptr || types == nullptr)
      fail(Medit_error::SYNTAX, m_piece_line, "the Cells of the Piece need the arrays connectivity, offsets and types");

    const Vtu_values p = decode(*points, 3);
    if(p.size() != 3 * m_number_of_points)
      fail(Medit_error::SYNTAX, points->line,
           "Points: " + std::to_string(p.size()) + " numbers for NumberOfPoints=\"" + std::to_string(m_number_of_points) + "\" (3 each)");
    mesh.vertices.resize(m_number_of_points);
    for(std::size_t i = 0; i < m_number_of_points; ++i)
      for(int k = 0; k < 3; ++k) {
        const double x = p.real ? p.reals[3 * i + k] : double(p.integers[3 * i + k]);
        if(!std::isfinite(x))
          fail(Medit_error::INVALID_GEOMETRY, points->line, "point " + std::to_string(i) + " has a non-finite coordinate");
        mesh.vertices[i][k] = x;
      }
    mesh.vertex_references.assign(m_number_of_points, 0);

    const Vtu_values c = integers(decode(*connectivity, 1), *connectivity);
    const Vtu_values o = integers(decode(*offsets, 1), *offsets);
    const Vtu_values t = integers(decode(*types, 1), *types);
    const std::size_t nc = m_number_of_cells;
    if(o.size() != nc || t.size() != nc)
      fail(Medit_error::SYNTAX, o.size() != nc ? offsets->line : types->line,
           std::string(o.size() != nc ? "offsets" : "types") + ": " + std::to_string(o.size() != nc ? o.size() : t.size()) +
             " values for NumberOfCells=\"" + std::to_string(nc) + "\"");
    // The reference of each cell: the first of the known names, else the only integer array.
    const Vtu_array* ref_array = nullptr;
    for(const char* known : {"medit:ref", "subdomain", "gmsh:physical", "CellEntityIds", "ref", "MaterialIds", "cell_labels"})
      for(const Vtu_array* a : cell_data)
        if(ref_array == nullptr && a->attribute("Name") == known) ref_array = a;
    std::vector<int> refs(nc, 0);
    if(ref_array != nullptr) {
      const Vtu_values r = decode(*ref_array, 1);
      if(r.size() != nc)
        fail(Medit_error::SYNTAX, ref_array->line,
             "cell data " + quote(ref_array->attribute("Name")) + ": " + std::to_string(r.size()) + " values for " +
               std::to_string(nc) + " cells");
      for(std::size_t i = 0; i < nc; ++i) {
        if(r.real) {
          if(!reference_of_double(r.reals[i], refs[i]))
            fail(Medit_error::SYNTAX, ref_array->line,
                 "cell data " + quote(ref_array->attribute("Name")) + ": value " + std::to_string(i) + " is not an integer reference");
        } else {
          if(r.integers[i] < (std::numeric_limits<int>::min)() || r.integers[i] > (std::numeric_limits<int>::max)())
            fail(Medit_error::SYNTAX, ref_array->line,
                 "cell data " + quote(ref_array->attribute("Name")) + ": value " + std::to_string(i) + " does not fit an int");
          refs[i] = static_cast<int>(r.integers[i]);
        }
      }
    }
    long long previous = 0;
    for(std::size_t i = 0; i < nc; ++i) {
      const long long end = o.integers[i];
      if(end < previous || end > static_cast<long long>(c.size()))
        fail(Medit_error::INVALID_INDEX, offsets->line,
             "offsets: cell " + std::to_string(i) + " ends at " + std::to_string(end) + ", out of range (previous end " +
               std::to_string(previous) + ", " + std::to_string(c.size()) + " connectivity entries)");
      const long long type = t.integers[i];
      const std::size_t n = static_cast<std::size_t>(end - previous);
      std::size_t expected = 0;
      switch(type) {
      case 1: expected = 1; break;  // vertex: ignored
      case 3: expected = 2; break;  // line: ignored
      case 2: case 4: expected = n; break; // poly-vertex, poly-line: ignored
      case 5: expected = 3; break;  // triangle
      case 10: expected = 4; break; // tetrahedron
      default:
        fail(Medit_error::UNKNOWN_FORMAT, types->line,
             "cell " + std::to_string(i) + " has VTK type " + std::to_string(type) + " (" + vtk_type_name(type) +
               "): only tetrahedra (10) and triangles (5) are supported (vertices and lines are ignored)");
      }
      if(n != expected)
        fail(Medit_error::SYNTAX, offsets->line,
             "cell " + std::to_string(i) + " of VTK type " + std::to_string(type) + " has " + std::to_string(n) +
               " vertices, not " + std::to_string(expected));
      auto vertex = [&](std::size_t k) -> std::size_t {
        const long long v = c.integers[static_cast<std::size_t>(previous) + k];
        if(v < 0 || static_cast<unsigned long long>(v) >= m_number_of_points)
          fail(Medit_error::INVALID_INDEX, connectivity->line,
               "cell " + std::to_string(i) + ": point index " + std::to_string(v) + " out of range (" +
                 std::to_string(m_number_of_points) + " points)");
        return static_cast<std::size_t>(v);
      };
      if(type == 10) {
        mesh.tetrahedra.push_back({vertex(0), vertex(1), vertex(2), vertex(3)});
        mesh.tetrahedron_references.push_back(refs[i]);
        m_tet_cells.push_back(i);
      } else if(type == 5) {
        mesh.triangles.push_back({vertex(0), vertex(1), vertex(2)});
        mesh.triangle_references.push_back(refs[i]);
        m_triangle_cells.push_back(i);
      } else {
        for(std::size_t k = 0; k < n; ++k) vertex(k);
      }
      previous = end;
    }
    const std::size_t cells_line = connectivity->line;
    check_elements(mesh, m_name, [&](int, std::size_t) { return cells_line; });
    mesh.end_line = m_last_line;
    return mesh;
  }

private:
  [[noreturn]] void fail(Medit_error::Kind kind, std::size_t line, const std::string& problem) const
  {
    throw Medit_error(kind, m_name, line, problem);
  }

  static const char* vtk_type_name(long long t)
  {
    switch(t) {
    case 6: return "triangle strip";
    case 7: return "polygon";
    case 8: return "pixel";
    case 9: return "quadrilateral";
    case 11: return "voxel";
    case 12: return "hexahedron";
    case 13: return "wedge";
    case 14: return "pyramid";
    case 21: return "quadratic edge";
    case 22: return "quadratic triangle";
    case 23: return "quadratic quadrilateral";
    case 24: return "quadratic tetrahedron";
    case 42: return "polyhedron";
    default: return "unsupported";
    }
  }

  std::size_t line_at(std::size_t pos)
  {
    // Lines counted incrementally (positions only grow while parsing).
    while(m_line_pos < pos && m_line_pos < m_text.size()) {
      if(m_text[m_line_pos] == '\n') ++m_line;
      ++m_line_pos;
    }
    return m_line;
  }

  void parse_xml()
  {
    const std::string& s = m_text;
    if(s.find('\0') != std::string::npos && s.find('\0') < s.find("<AppendedData"))
      fail(Medit_error::SYNTAX, 1, "NUL byte before the appended data: not a VTK XML file");
    std::vector<std::string> stack;
    std::size_t pos = 0;
    bool seen_root = false, seen_piece = false, in_data_array = false;
    Vtu_array current;
    while(true) {
      const std::size_t lt = s.find('<', pos);
      if(lt == std::string::npos) break;
      const std::size_t line = line_at(lt);
      if(s.compare(lt, 4, "<!--") == 0) {
        const std::size_t e = s.find("-->", lt + 4);
        if(e == std::string::npos) fail(Medit_error::SYNTAX, line, "unterminated XML comment (truncated file?)");
        pos = e + 3;
        continue;
      }
      if(s.compare(lt, 2, "<?") == 0 || s.compare(lt, 2, "<!") == 0) {
        const std::size_t e = s.find('>', lt);
        if(e == std::string::npos) fail(Medit_error::SYNTAX, line, "unterminated XML declaration (truncated file?)");
        pos = e + 1;
        continue;
      }
      // A tag: <name attr="v" ...> or </name> or <name .../>
      std::size_t i = lt + 1;
      const bool closing = i < s.size() && s[i] == '/';
      if(closing) ++i;
      const std::size_t name_begin = i;
      while(i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_' || s[i] == ':' || s[i] == '-')) ++i;
      const std::string name = s.substr(name_begin, i - name_begin);
      if(name.empty()) fail(Medit_error::SYNTAX, line, "malformed XML tag");
      std::map<std::string, std::string> attributes;
      bool self_closing = false;
      for(;;) {
        while(i < s.size() && Byte_cursor::is_space(s[i])) ++i;
        if(i >= s.size()) fail(Medit_error::SYNTAX, line, "unterminated XML tag <" + name + "> (truncated file?)");
        if(s[i] == '>') { ++i; break; }
        if(s[i] == '/' && i + 1 < s.size() && s[i + 1] == '>') { self_closing = true; i += 2; break; }
        const std::size_t a = i;
        while(i < s.size() && s[i] != '=' && s[i] != '>' && !Byte_cursor::is_space(s[i])) ++i;
        const std::string key = s.substr(a, i - a);
        while(i < s.size() && Byte_cursor::is_space(s[i])) ++i;
        if(key.empty() || i >= s.size() || s[i] != '=') fail(Medit_error::SYNTAX, line, "malformed attribute in the XML tag <" + name + ">");
        ++i;
        while(i < s.size() && Byte_cursor::is_space(s[i])) ++i;
        if(i >= s.size() || (s[i] != '"' && s[i] != '\'')) fail(Medit_error::SYNTAX, line, "unquoted attribute " + quote(key) + " in <" + name + ">");
        const char q = s[i++];
        const std::size_t e = s.find(q, i);
        if(e == std::string::npos) fail(Medit_error::SYNTAX, line, "unterminated attribute " + quote(key) + " (truncated file?)");
        attributes[key] = s.substr(i, e - i);
        i = e + 1;
      }
      pos = i;
      if(!seen_root) {
        if(closing || name != "VTKFile") fail(Medit_error::UNKNOWN_FORMAT, line, "not a VTK XML file (the first element is <" + name + ">, not <VTKFile>)");
        seen_root = true;
        const std::string type = attributes["type"];
        if(type != "UnstructuredGrid")
          fail(Medit_error::UNKNOWN_FORMAT, line, "VTK XML file of type " + quote(type) + ": only UnstructuredGrid (.vtu) files are supported");
        const std::string order = attributes.count("byte_order") ? attributes["byte_order"] : std::string("LittleEndian");
        if(order != "LittleEndian") fail(Medit_error::UNKNOWN_FORMAT, line, "byte_order " + quote(order) + ": only LittleEndian is supported");
        const std::string header = attributes.count("header_type") ? attributes["header_type"] : std::string("UInt32");
        if(header == "UInt32") m_header_size = 4;
        else if(header == "UInt64") m_header_size = 8;
        else fail(Medit_error::UNKNOWN_FORMAT, line, "header_type " + quote(header) + ": UInt32 or UInt64 expected");
        const std::string compressor = attributes["compressor"];
        if(compressor == "vtkZLibDataCompressor") m_compressed = true;
        else if(!compressor.empty())
          fail(Medit_error::UNKNOWN_FORMAT, line, "compressor " + quote(compressor) + ": only vtkZLibDataCompressor is supported");
        stack.push_back(name);
        continue;
      }
      if(closing && name == "DataArray" && in_data_array) {
        current.content_end = lt;
        m_arrays.push_back(current);
        in_data_array = false;
        continue;
      }
      if(closing) {
        if(stack.empty() || stack.back() != name)
          fail(Medit_error::SYNTAX, line, "unexpected closing tag </" + name + ">" + (stack.empty() ? std::string() : " in <" + stack.back() + ">"));
        stack.pop_back();
        if(name == "VTKFile") { m_closed = true; break; }
        continue;
      }
      if(in_data_array) fail(Medit_error::SYNTAX, line, "<" + name + "> inside a DataArray");
      if(name == "Piece") {
        if(seen_piece) fail(Medit_error::UNKNOWN_FORMAT, line, "several Pieces: only one-piece .vtu files are supported");
        seen_piece = true;
        m_piece_line = line;
        m_number_of_points = count_attribute(attributes, "NumberOfPoints", line);
        m_number_of_cells = count_attribute(attributes, "NumberOfCells", line);
      }
      if(name == "AppendedData") {
        const std::string encoding = attributes["encoding"];
        if(encoding != "raw")
          fail(Medit_error::UNKNOWN_FORMAT, line, "AppendedData encoding " + quote(encoding) + ": only raw is supported");
        const std::size_t underscore = s.find('_', pos);
        if(underscore == std::string::npos) fail(Medit_error::SYNTAX, line, "AppendedData without its '_' marker (truncated file?)");
        for(std::size_t k = pos; k < underscore; ++k)
          if(!Byte_cursor::is_space(s[k])) fail(Medit_error::SYNTAX, line, "text before the '_' marker of AppendedData");
        m_appended_begin = underscore + 1;
        const std::size_t end = s.rfind("</AppendedData>");
        if(end == std::string::npos || end < m_appended_begin)
          fail(Medit_error::SYNTAX, line, "no </AppendedData> (truncated file?)");
        m_appended_end = end;
        m_has_appended = true;
        m_closed = s.find("</VTKFile>", end) != std::string::npos;
        break;
      }
      if(name == "DataArray") {
        current = Vtu_array();
        current.section = stack.empty() ? std::string() : stack.back();
        current.attributes = attributes;
        current.line = line;
        current.content_begin = current.content_end = pos;
        if(self_closing) m_arrays.push_back(current);
        else in_data_array = true;
        continue;
      }
      if(!self_closing) stack.push_back(name);
    }
    if(!seen_root) fail(Medit_error::UNKNOWN_FORMAT, 1, "not a VTK XML file (no <VTKFile> element)");
    if(!m_closed) fail(Medit_error::SYNTAX, line_at(s.size()), "no </VTKFile>: the file is truncated");
    if(!seen_piece) fail(Medit_error::SYNTAX, line_at(s.size()), "no Piece in the UnstructuredGrid");
    m_last_line = line_at(s.size());
  }

  std::size_t count_attribute(std::map<std::string, std::string>& attributes, const char* key, std::size_t line)
  {
    long long v = 0;
    if(!attributes.count(key) || !parse_integer(attributes[key], v) || v < 0)
      fail(Medit_error::SYNTAX, line, std::string("Piece: ") + key + " missing or not a non-negative integer");
    // zlib inflates at most about 1032 times: a count no file of this size can hold is a lie.
    if(static_cast<unsigned long long>(v) > 1100ull * (m_text.size() + 1))
      fail(Medit_error::SYNTAX, line, std::string("Piece: ") + key + "=\"" + std::to_string(v) + "\" cannot fit in the file");
    return static_cast<std::size_t>(v);
  }

  static std::size_t type_size(const std::string& type)
  {
    if(type == "Int8" || type == "UInt8" || type == "Char" || type == "UChar") return 1;
    if(type == "Int16" || type == "UInt16") return 2;
    if(type == "Int32" || type == "UInt32" || type == "Float32") return 4;
    if(type == "Int64" || type == "UInt64" || type == "Float64") return 8;
    return 0;
  }

  Vtu_values integers(const Vtu_values& v, const Vtu_array& a) const
  {
    if(!v.real) return v;
    Vtu_values r;
    r.integers.resize(v.reals.size());
    for(std::size_t i = 0; i < v.reals.size(); ++i) {
      const double x = v.reals[i];
      if(!std::isfinite(x) || x != std::floor(x) || std::abs(x) > 9e15)
        fail(Medit_error::SYNTAX, a.line, "DataArray " + quote(a.attribute("Name")) + ": value " + std::to_string(i) + " is not an integer");
      r.integers[i] = static_cast<long long>(x);
    }
    return r;
  }

  // Reads the header words and the (possibly compressed) data of one array at `p` (`n` bytes
  // there) into `out`; returns the bytes consumed.
  std::size_t unpack(const unsigned char* p, std::size_t n, std::string& out, const Vtu_array& a) const
  {
    const std::size_t hs = m_header_size;
    auto word = [&](std::size_t k) -> unsigned long long {
      if((k + 1) * hs > n) fail(Medit_error::SYNTAX, a.line, "DataArray " + quote(a.attribute("Name")) + ": truncated binary header");
      unsigned long long w = 0;
      if(hs == 4) {
        std::uint32_t x;
        std::memcpy(&x, p + k * hs, 4);
        w = x;
      } else {
        std::uint64_t x;
        std::memcpy(&x, p + k * hs, 8);
        w = x;
      }
      return w;
    };
    const std::string what = "DataArray " + quote(a.attribute("Name"));
    if(!m_compressed) {
      const unsigned long long bytes = word(0);
      if(bytes > n - hs)
        fail(Medit_error::SYNTAX, a.line, what + ": its header says " + std::to_string(bytes) + " bytes, only " + std::to_string(n - hs) + " follow (truncated file?)");
      out.assign(reinterpret_cast<const char*>(p + hs), static_cast<std::size_t>(bytes));
      return hs + static_cast<std::size_t>(bytes);
    }
    const unsigned long long nb = word(0), block = word(1), last = word(2);
    if(nb > n / hs) fail(Medit_error::SYNTAX, a.line, what + ": " + std::to_string(nb) + " compressed blocks cannot fit in the file");
    if(nb > 0 && (block == 0 || last > block))
      fail(Medit_error::SYNTAX, a.line, what + ": bad compression header (block size " + std::to_string(block) + ", last block " + std::to_string(last) + ")");
    std::size_t offset = static_cast<std::size_t>((3 + nb) * hs);
    if(offset > n) fail(Medit_error::SYNTAX, a.line, what + ": truncated compression header");
    out.clear();
    for(unsigned long long b = 0; b < nb; ++b) {
      const unsigned long long csize = word(3 + static_cast<std::size_t>(b));
      const unsigned long long usize = (b + 1 == nb && last != 0) ? last : block;
      if(csize > n - offset)
        fail(Medit_error::SYNTAX, a.line, what + ": compressed block " + std::to_string(b) + " of " + std::to_string(csize) + " bytes runs past the end of the data (truncated file?)");
      if(usize > 1100 * csize + 64)
        fail(Medit_error::SYNTAX, a.line, what + ": compressed block " + std::to_string(b) + " claims " + std::to_string(usize) + " bytes from " + std::to_string(csize) + " (zlib cannot inflate that much)");
      std::string message;
      if(!inflate_zlib(p + offset, static_cast<std::size_t>(csize), static_cast<std::size_t>(usize), out, message))
        fail(Medit_error::SYNTAX, a.line, what + ", block " + std::to_string(b) + ": " + message);
      offset += static_cast<std::size_t>(csize);
    }
    return offset;
  }

  Vtu_values decode(const Vtu_array& a, std::size_t components) const
  {
    const std::string type = a.attribute("type");
    const std::size_t ts = type_size(type);
    const std::string what = "DataArray " + quote(a.attribute("Name"));
    if(ts == 0) fail(Medit_error::UNKNOWN_FORMAT, a.line, what + ": unsupported type " + quote(type));
    const std::string nc_text = a.attribute("NumberOfComponents");
    long long nc = 1;
    if(!nc_text.empty() && (!parse_integer(nc_text, nc) || nc < 1))
      fail(Medit_error::SYNTAX, a.line, what + ": bad NumberOfComponents " + quote(nc_text));
    if(static_cast<std::size_t>(nc) != components)
      fail(Medit_error::SYNTAX, a.line, what + ": NumberOfComponents " + std::to_string(nc) + ", " + std::to_string(components) + " expected");
    const bool real = type.compare(0, 5, "Float") == 0;
    const bool is_unsigned = type[0] == 'U';
    const std::string format = a.attribute("format");
    Vtu_values v;
    v.real = real;
    if(format == "ascii") {
      const std::string_view content(m_text.data() + a.content_begin, a.content_end - a.content_begin);
      std::size_t k = 0;
      for(;;) {
        while(k < content.size() && Byte_cursor::is_space(content[k])) ++k;
        if(k >= content.size()) break;
        const std::size_t b = k;
        while(k < content.size() && !Byte_cursor::is_space(content[k])) ++k;
        const std::string_view t = content.substr(b, k - b);
        if(real) {
          double x = 0.;
          const int r = parse_double(t, x);
          if(r == 1) fail(Medit_error::SYNTAX, a.line + 0, what + ": expected a number, found " + quote(t));
          if(r == 2) x = std::numeric_limits<double>::infinity();
          v.reals.push_back(x);
        } else {
          long long x = 0;
          if(!parse_integer(t, x) || (is_unsigned && x < 0))
            fail(Medit_error::SYNTAX, a.line, what + ": expected an integer, found " + quote(t));
          v.integers.push_back(x);
        }
      }
      return v;
    }
    std::string bytes;
    if(format == "binary") {
      std::string raw;
      std::size_t bad = 0;
      if(!decode_base64(std::string_view(m_text.data() + a.content_begin, a.content_end - a.content_begin), raw, bad))
        fail(Medit_error::SYNTAX, a.line, what + ": bad base64 data (character " + std::to_string(bad) + ")");
      unpack(reinterpret_cast<const unsigned char*>(raw.data()), raw.size(), bytes, a);
    } else if(format == "appended") {
      if(!m_has_appended) fail(Medit_error::SYNTAX, a.line, what + ": format=\"appended\" but no AppendedData");
      long long off = 0;
      if(!parse_integer(a.attribute("offset"), off) || off < 0 ||
         static_cast<unsigned long long>(off) > m_appended_end - m_appended_begin)
        fail(Medit_error::SYNTAX, a.line, what + ": bad offset " + quote(a.attribute("offset")) + " into the appended data");
      const std::size_t start = m_appended_begin + static_cast<std::size_t>(off);
      unpack(reinterpret_cast<const unsigned char*>(m_text.data() + start), m_appended_end - start, bytes, a);
    } else {
      fail(Medit_error::UNKNOWN_FORMAT, a.line, what + ": unknown format " + quote(format) + " (ascii, binary or appended)");
    }
    if(bytes.size() % ts != 0)
      fail(Medit_error::SYNTAX, a.line, what + ": " + std::to_string(bytes.size()) + " bytes is not a whole number of " + type + " values");
    const std::size_t n = bytes.size() / ts;
    const char* d = bytes.data();
    if(real) v.reals.resize(n);
    else v.integers.resize(n);
    for(std::size_t i = 0; i < n; ++i) {
      const char* q = d + i * ts;
      if(type == "Float64") { double x; std::memcpy(&x, q, 8); v.reals[i] = x; }
      else if(type == "Float32") { float x; std::memcpy(&x, q, 4); v.reals[i] = x; }
      else if(type == "Int8" || type == "Char") { std::int8_t x; std::memcpy(&x, q, 1); v.integers[i] = x; }
      else if(type == "UInt8" || type == "UChar") { std::uint8_t x; std::memcpy(&x, q, 1); v.integers[i] = x; }
      else if(type == "Int16") { std::int16_t x; std::memcpy(&x, q, 2); v.integers[i] = x; }
      else if(type == "UInt16") { std::uint16_t x; std::memcpy(&x, q, 2); v.integers[i] = x; }
      else if(type == "Int32") { std::int32_t x; std::memcpy(&x, q, 4); v.integers[i] = x; }
      else if(type == "UInt32") { std::uint32_t x; std::memcpy(&x, q, 4); v.integers[i] = x; }
      else if(type == "Int64") { std::int64_t x; std::memcpy(&x, q, 8); v.integers[i] = x; }
      else {
        std::uint64_t x;
        std::memcpy(&x, q, 8);
        if(x > static_cast<std::uint64_t>((std::numeric_limits<long long>::max)()))
          fail(Medit_error::SYNTAX, a.line, what + ": value " + std::to_string(i) + " out of range");
        v.integers[i] = static_cast<long long>(x);
      }
    }
    return v;
  }

  const std::string& m_text;
  std::string m_name;
  std::vector<Vtu_array> m_arrays;
  std::size_t m_header_size = 4;
  bool m_compressed = false, m_has_appended = false, m_closed = false;
  std::size_t m_appended_begin = 0, m_appended_end = 0;
  std::size_t m_number_of_points = 0, m_number_of_cells = 0, m_piece_line = 0, m_last_line = 0;
  std::size_t m_line = 1, m_line_pos = 0;
  std::vector<std::size_t> m_tet_cells, m_triangle_cells;
};

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingIO

reads a VTK XML unstructured grid (`.vtu`) from its bytes `text`: its tetrahedra (VTK type 10)
and triangles (type 5), with the reference of each cell from the first cell data array named
`medit:ref`, `subdomain`, `gmsh:physical`, `CellEntityIds`, `ref`, `MaterialIds` or
`cell_labels` (0 without one). Vertices (type 1) and lines (types 3, 2, 4) are ignored, other
cell types refused. The arrays may be `ascii`, `binary` (base64, with the `UInt32` or `UInt64`
header of `header_type`) or `appended` (raw), uncompressed or compressed with
`vtkZLibDataCompressor` (when built with zlib, `CGAL_MESH_BACKTRACKING_HAS_ZLIB`), as meshio
and ParaView write them; little-endian only, one `Piece`.

\throws Medit_error on any problem, with the line of the offending array
*/
inline Medit_mesh read_vtu_text(const std::string& text, const std::string& name)
{
  internal::Vtu_reader reader(text, name);
  return reader.read();
}

/// \ingroup PkgMeshBacktrackingIO
/// reads the `.vtu` file `filename`; see `read_vtu_text()`.
inline Medit_mesh read_vtu_file(const std::string& filename)
{
  return read_vtu_text(internal::read_whole_file(filename), filename);
}

/*!
\ingroup PkgMeshBacktrackingIO

writes the tetrahedra of `mesh` (VTK type 10), then its triangles (type 5), as a VTK XML
unstructured grid whose arrays are base64-encoded binary (`header_type="UInt64"`),
zlib-compressed when `compress` is true (and zlib is available), with the same arrays as
`write_vtu()`: `subdomain` (the reference of each cell, tetrahedron or triangle) and
`radius_ratio` (3r/R of a tetrahedron, 2r/R of a triangle, 0 for a degenerate triangle).
`write_vtu()` writes them as ASCII.
*/
inline void write_vtu_binary(std::ostream& os, const Medit_mesh& mesh, bool compress = internal::has_zlib())
{
#if !defined(CGAL_MESH_BACKTRACKING_HAS_ZLIB)
  compress = false;
#endif
  const std::size_t nv = mesh.vertices.size(), nt = mesh.tetrahedra.size(), nf = mesh.triangles.size();
  const std::size_t nc = nt + nf;
  auto array = [&](std::string& out, const std::string& type, const std::string& name, int components,
                   const std::string& bytes) {
    out += "        <DataArray type=\"" + type + "\"";
    if(!name.empty()) out += " Name=\"" + name + "\"";
    if(components != 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    out += " format=\"binary\">\n          ";
    const unsigned char* data = reinterpret_cast<const unsigned char*>(bytes.data());
    if(!compress) {
      const std::uint64_t header = bytes.size();
      std::string block(reinterpret_cast<const char*>(&header), 8);
      block += bytes;
      internal::append_base64(out, reinterpret_cast<const unsigned char*>(block.data()), block.size());
    } else {
#if defined(CGAL_MESH_BACKTRACKING_HAS_ZLIB)
      const std::size_t block_size = std::size_t(1) << 15;
      const std::size_t nb = (bytes.size() + block_size - 1) / block_size;
      std::vector<std::uint64_t> header(3 + nb);
      header[0] = nb;
      header[1] = block_size;
      header[2] = bytes.size() % block_size;
      std::string compressed;
      for(std::size_t b = 0; b < nb; ++b) {
        const std::size_t n = (std::min)(block_size, bytes.size() - b * block_size);
        const std::string c = internal::deflate_zlib(data + b * block_size, n);
        header[3 + b] = c.size();
        compressed += c;
      }
      internal::append_base64(out, reinterpret_cast<const unsigned char*>(header.data()), 8 * header.size());
      internal::append_base64(out, reinterpret_cast<const unsigned char*>(compressed.data()), compressed.size());
#endif
    }
    (void)data;
    out += "\n        </DataArray>\n";
  };
  auto bytes_of = [](const auto& v) {
    return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]));
  };
  std::vector<double> points(3 * nv);
  for(std::size_t i = 0; i < nv; ++i)
    for(int k = 0; k < 3; ++k) points[3 * i + k] = mesh.vertices[i][k];
  std::vector<std::int64_t> connectivity(4 * nt + 3 * nf), offsets(nc);
  std::vector<std::uint8_t> types(nc, 10);
  std::vector<std::int32_t> subdomain(nc);
  std::vector<double> alpha(nc);
  const Radius_ratio_3 ratio;
  struct P { double a, b, c; double x() const { return a; } double y() const { return b; } double z() const { return c; } };
  for(std::size_t i = 0; i < nt; ++i) {
    P q[4];
    for(int k = 0; k < 4; ++k) {
      connectivity[4 * i + k] = static_cast<std::int64_t>(mesh.tetrahedra[i][k]);
      const auto& v = mesh.vertices[mesh.tetrahedra[i][k]];
      q[k] = P{v[0], v[1], v[2]};
    }
    offsets[i] = static_cast<std::int64_t>(4 * (i + 1));
    subdomain[i] = i < mesh.tetrahedron_references.size() ? mesh.tetrahedron_references[i] : 0;
    alpha[i] = ratio(q[0], q[1], q[2], q[3]);
  }
  for(std::size_t j = 0; j < nf; ++j) {
    const std::size_t i = nt + j;
    const auto& t = mesh.triangles[j];
    for(int k = 0; k < 3; ++k) connectivity[4 * nt + 3 * j + k] = static_cast<std::int64_t>(t[k]);
    offsets[i] = static_cast<std::int64_t>(4 * nt + 3 * (j + 1));
    types[i] = 5;
    subdomain[i] = j < mesh.triangle_references.size() ? mesh.triangle_references[j] : 0;
    alpha[i] = internal::triangle_radius_ratio(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
  }
  std::string out;
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\"";
  if(compress) out += " compressor=\"vtkZLibDataCompressor\"";
  out += ">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" + std::to_string(nv) + "\" NumberOfCells=\"" +
         std::to_string(nc) + "\">\n      <Points>\n";
  array(out, "Float64", "", 3, bytes_of(points));
  out += "      </Points>\n      <Cells>\n";
  array(out, "Int64", "connectivity", 1, bytes_of(connectivity));
  array(out, "Int64", "offsets", 1, bytes_of(offsets));
  array(out, "UInt8", "types", 1, bytes_of(types));
  out += "      </Cells>\n      <CellData Scalars=\"subdomain\">\n";
  array(out, "Int32", "subdomain", 1, bytes_of(subdomain));
  array(out, "Float64", "radius_ratio", 1, bytes_of(alpha));
  out += "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

} // namespace IO
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_IO_VTU_H
