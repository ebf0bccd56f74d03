// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

// What the readers of vtu.h, gmsh.h and tetgen.h share: reading a whole file, a cursor over text
// and little-endian binary data that knows its line and offset, base64, zlib, and the final checks
// of a `Medit_mesh` read from a file (indices in range, no repeated vertex in an element).
// Included by medit.h (before the format dispatch) and by each format header.
#include <CGAL/Mesh_backtracking/IO/medit.h>

#ifndef CGAL_MESH_BACKTRACKING_IO_FORMAT_HELPERS_H
#define CGAL_MESH_BACKTRACKING_IO_FORMAT_HELPERS_H

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#if defined(CGAL_MESH_BACKTRACKING_HAS_ZLIB)
#  include <zlib.h>
#endif

namespace CGAL {
namespace Mesh_backtracking {
namespace IO {
namespace internal {

// The content of the file `filename`, whole; CANNOT_OPEN when it cannot be read.
inline std::string read_whole_file(const std::string& filename)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(fs::is_directory(fs::path(filename), ec))
    throw Medit_error(Medit_error::CANNOT_OPEN, filename, 0, "cannot read: is a directory");
  errno = 0;
  std::ifstream is(filename, std::ios::binary);
  if(!is) {
    const int e = errno;
    throw Medit_error(Medit_error::CANNOT_OPEN, filename, 0,
                      std::string("cannot open: ") + (e != 0 ? std::strerror(e) : "unknown error"));
  }
  std::ostringstream os;
  if(is.peek() != std::char_traits<char>::eof()) os << is.rdbuf();
  if(is.bad()) throw Medit_error(Medit_error::CANNOT_OPEN, filename, 0, "read error");
  return os.str();
}

// A cursor over the bytes of a file: whitespace-separated tokens (with their line) and
// little-endian binary values (with their offset). Every failure throws Medit_error.
class Byte_cursor
{
public:
  Byte_cursor(const std::string& data, const std::string& name) : m_data(data), m_name(name) {}

  std::size_t pos() const { return m_pos; }
  std::size_t size() const { return m_data.size(); }
  std::size_t remaining() const { return m_data.size() - m_pos; }
  std::size_t line() const { return m_line; }
  std::size_t token_line() const { return m_token_line; }
  bool at_end() const { return m_pos >= m_data.size(); }
  const std::string& name() const { return m_name; }
  const std::string& data() const { return m_data; }

  [[noreturn]] void fail(Medit_error::Kind kind, const std::string& problem) const
  {
    throw Medit_error(kind, m_name, m_token_line, problem);
  }
  [[noreturn]] void fail_at_offset(Medit_error::Kind kind, std::size_t offset, const std::string& problem) const
  {
    throw Medit_error(kind, m_name, 0, "byte offset " + std::to_string(offset) + ": " + problem);
  }

  void skip_space()
  {
    while(m_pos < m_data.size() && is_space(m_data[m_pos])) {
      if(m_data[m_pos] == '\n') ++m_line;
      ++m_pos;
    }
  }
  // The next token, or an empty view at the end.
  std::string_view token()
  {
    skip_space();
    const std::size_t start = m_pos;
    while(m_pos < m_data.size() && !is_space(m_data[m_pos])) ++m_pos;
    m_token_line = m_line;
    return std::string_view(m_data.data() + start, m_pos - start);
  }
  std::string_view token(const std::string& what)
  {
    const std::string_view t = token();
    if(t.empty()) fail(Medit_error::SYNTAX, "unexpected end of file: " + what + " expected (truncated file?)");
    return t;
  }
  long long integer(const std::string& what)
  {
    const std::string_view t = token(what);
    long long v = 0;
    if(!parse_integer(t, v)) fail(Medit_error::SYNTAX, "expected " + what + ", found " + quote(t));
    return v;
  }
  // A count of items of at least `bytes_each` bytes each: bounded by what is left of the file.
  std::size_t count(const std::string& what, std::size_t bytes_each = 1)
  {
    const long long v = integer(what);
    if(v < 0) fail(Medit_error::SYNTAX, "negative " + what + ": " + std::to_string(v));
    check_count(static_cast<unsigned long long>(v), bytes_each, what);
    return static_cast<std::size_t>(v);
  }
  void check_count(unsigned long long n, std::size_t bytes_each, const std::string& what) const
  {
    if(bytes_each == 0) bytes_each = 1;
    if(n > remaining() / bytes_each)
      fail(Medit_error::SYNTAX, what + " " + std::to_string(n) + ": that many cannot fit in the rest of the file (truncated file?)");
  }
  double real(const std::string& what)
  {
    const std::string_view t = token(what);
    double v = 0.;
    const int r = parse_double(t, v);
    if(r == 1) fail(Medit_error::SYNTAX, "expected " + what + ", found " + quote(t));
    if(r == 2 || !std::isfinite(v)) fail(Medit_error::INVALID_GEOMETRY, "non-finite " + what + " " + quote(t));
    return v;
  }
  // The rest of the current line (without the end of line), and the cursor on the next one.
  std::string_view rest_of_line()
  {
    const std::size_t start = m_pos;
    while(m_pos < m_data.size() && m_data[m_pos] != '\n') ++m_pos;
    std::string_view r(m_data.data() + start, m_pos - start);
    if(m_pos < m_data.size()) {
      ++m_pos;
      ++m_line;
    }
    if(!r.empty() && r.back() == '\r') r.remove_suffix(1);
    return r;
  }
  // Binary values (little-endian, as on the machines this runs on; checked at compile time).
  template <class T>
  T binary(const std::string& what)
  {
    static_assert(std::is_trivially_copyable<T>::value, "binary value");
    if(remaining() < sizeof(T))
      fail_at_offset(Medit_error::SYNTAX, m_pos, "unexpected end of file in binary data: " + what + " expected (truncated file?)");
    T v;
    std::memcpy(&v, m_data.data() + m_pos, sizeof(T));
    for(std::size_t i = m_pos; i < m_pos + sizeof(T); ++i)
      if(m_data[i] == '\n') ++m_line;
    m_pos += sizeof(T);
    return v;
  }
  void skip_bytes(std::size_t n, const std::string& what)
  {
    if(remaining() < n)
      fail_at_offset(Medit_error::SYNTAX, m_pos, "unexpected end of file in binary data: " + what + " expected (truncated file?)");
    for(std::size_t i = m_pos; i < m_pos + n; ++i)
      if(m_data[i] == '\n') ++m_line;
    m_pos += n;
  }
  void set_pos(std::size_t p)
  {
    for(std::size_t i = m_pos; i < p && i < m_data.size(); ++i)
      if(m_data[i] == '\n') ++m_line;
    m_pos = p;
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

private:
  const std::string& m_data;
  std::string m_name;
  std::size_t m_pos = 0, m_line = 1, m_token_line = 1;
};

inline bool is_little_endian()
{
  const std::uint32_t one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  return c == 1;
}

// Decodes base64 text (whitespace ignored). A padded quadruple may be followed by more text:
// the concatenation of separately encoded streams (as VTK writes a header and its data) decodes to
// the concatenation of their bytes. Returns false on a character that is not base64.
inline bool decode_base64(std::string_view text, std::string& out, std::size_t& bad_offset)
{
  auto value = [](char c) -> int {
    if(c >= 'A' && c <= 'Z') return c - 'A';
    if(c >= 'a' && c <= 'z') return c - 'a' + 26;
    if(c >= '0' && c <= '9') return c - '0' + 52;
    if(c == '+') return 62;
    if(c == '/') return 63;
    if(c == '=') return -2;
    if(Byte_cursor::is_space(c)) return -3;
    return -1;
  };
  out.clear();
  out.reserve(text.size() / 4 * 3 + 3);
  int quad[4];
  int n = 0, pad = 0;
  for(std::size_t i = 0; i < text.size(); ++i) {
    const int v = value(text[i]);
    if(v == -3) continue;
    if(v == -1 || (v >= 0 && pad > 0)) {
      bad_offset = i;
      return false;
    }
    if(v == -2) {
      if(n < 2) {
        bad_offset = i;
        return false;
      }
      ++pad;
      quad[n++] = 0;
    } else {
      quad[n++] = v;
    }
    if(n == 4) {
      const unsigned w = (unsigned(quad[0]) << 18) | (unsigned(quad[1]) << 12) | (unsigned(quad[2]) << 6) | unsigned(quad[3]);
      out += static_cast<char>((w >> 16) & 0xff);
      if(pad < 2) out += static_cast<char>((w >> 8) & 0xff);
      if(pad < 1) out += static_cast<char>(w & 0xff);
      n = 0;
      pad = 0;
    }
  }
  if(n != 0) {
    // Unpadded tail (tolerated, as by Python's decoder with validate=False it is not; VTK writes
    // padded streams): 2 or 3 characters.
    if(n == 1) {
      bad_offset = text.size();
      return false;
    }
    const unsigned w = (unsigned(quad[0]) << 18) | (unsigned(quad[1]) << 12) | (n > 2 ? unsigned(quad[2]) << 6 : 0u);
    out += static_cast<char>((w >> 16) & 0xff);
    if(n == 3) out += static_cast<char>((w >> 8) & 0xff);
  }
  return true;
}

inline void append_base64(std::string& out, const unsigned char* data, std::size_t n)
{
  static const char* const table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for(std::size_t i = 0; i < n; i += 3) {
    const unsigned b0 = data[i], b1 = i + 1 < n ? data[i + 1] : 0u, b2 = i + 2 < n ? data[i + 2] : 0u;
    const unsigned w = (b0 << 16) | (b1 << 8) | b2;
    out += table[(w >> 18) & 63];
    out += table[(w >> 12) & 63];
    out += i + 1 < n ? table[(w >> 6) & 63] : '=';
    out += i + 2 < n ? table[w & 63] : '=';
  }
}

inline constexpr bool has_zlib()
{
#if defined(CGAL_MESH_BACKTRACKING_HAS_ZLIB)
  return true;
#else
  return false;
#endif
}

// Inflates the zlib stream `in` into exactly `expected` bytes appended to `out`; false (with a
// message) on a zlib error or another size.
inline bool inflate_zlib(const unsigned char* in, std::size_t n, std::size_t expected, std::string& out, std::string& message)
{
#if defined(CGAL_MESH_BACKTRACKING_HAS_ZLIB)
  // Inflated in steps of at most 1 MiB, so that the memory taken grows with the bytes the data
  // actually inflates to, not with the size a (possibly lying) header announces.
  const std::size_t start = out.size();
  z_stream z;
  std::memset(&z, 0, sizeof(z));
  if(::inflateInit(&z) != Z_OK) {
    message = "zlib: cannot initialize";
    return false;
  }
  z.next_in = const_cast<Bytef*>(reinterpret_cast<const Bytef*>(in));
  z.avail_in = static_cast<uInt>(n);
  int r = Z_OK;
  while(r == Z_OK) {
    const std::size_t done = out.size() - start;
    if(done >= expected) {
      // Room for one more byte: a stream longer than announced is an error.
      out.resize(out.size() + 1);
      z.next_out = reinterpret_cast<Bytef*>(&out[start + done]);
      z.avail_out = 1;
      r = ::inflate(&z, Z_NO_FLUSH);
      const bool more = z.avail_out == 0;
      out.resize(start + done);
      if(more || r != Z_STREAM_END) {
        ::inflateEnd(&z);
        message = more ? "zlib: the block inflates to more bytes than its header says ("
                           + std::to_string(expected) + ")"
                       : "zlib: corrupt compressed data";
        return false;
      }
      break;
    }
    const std::size_t step = (std::min)(expected - done, std::size_t(1) << 20);
    out.resize(out.size() + step);
    z.next_out = reinterpret_cast<Bytef*>(&out[start + done]);
    z.avail_out = static_cast<uInt>(step);
    r = ::inflate(&z, Z_NO_FLUSH);
    out.resize(start + done + (step - z.avail_out));
    if(r == Z_BUF_ERROR && z.avail_in == 0) {
      ::inflateEnd(&z);
      message = "zlib: truncated compressed data";
      return false;
    }
    if(r == Z_BUF_ERROR) r = Z_OK;
  }
  ::inflateEnd(&z);
  if(r != Z_OK && r != Z_STREAM_END) {
    out.resize(start);
    message = r == Z_DATA_ERROR ? "zlib: corrupt compressed data"
              : r == Z_MEM_ERROR ? "zlib: out of memory"
                                 : "zlib error " + std::to_string(r);
    return false;
  }
  if(out.size() - start != expected) {
    const std::size_t got = out.size() - start;
    out.resize(start);
    message = "zlib: the block inflates to " + std::to_string(got) + " bytes, its header says " + std::to_string(expected);
    return false;
  }
  return true;
#else
  (void)in;
  (void)n;
  (void)expected;
  (void)out;
  message = "zlib-compressed data, but this program was built without zlib (Debian: zlib1g-dev)";
  return false;
#endif
}

#if defined(CGAL_MESH_BACKTRACKING_HAS_ZLIB)
inline std::string deflate_zlib(const unsigned char* in, std::size_t n)
{
  uLongf len = ::compressBound(static_cast<uLong>(n));
  std::string out(len, '\0');
  if(::compress2(reinterpret_cast<Bytef*>(&out[0]), &len, reinterpret_cast<const Bytef*>(in), static_cast<uLong>(n), 6) != Z_OK)
    throw std::bad_alloc();
  out.resize(len);
  return out;
}
#endif

// The checks every reader ends with: at least the indices in range and no element that repeats a
// vertex. `where(kind, i)` gives the line of element i of a kind (0: tetrahedra, 1: triangles), or 0.
template <class Where>
void check_elements(const Medit_mesh& mesh, const std::string& name, const Where& where)
{
  const std::size_t nv = mesh.vertices.size();
  auto check = [&](const auto& elements, int kind, const char* what) {
    for(std::size_t i = 0; i < elements.size(); ++i) {
      const auto& e = elements[i];
      for(std::size_t k = 0; k < e.size(); ++k) {
        if(e[k] >= nv)
          throw Medit_error(Medit_error::INVALID_INDEX, name, where(kind, i),
                            std::string(what) + " " + std::to_string(i + 1) + ": vertex index out of range (" +
                              std::to_string(nv) + " vertices)");
        for(std::size_t l = 0; l < k; ++l)
          if(e[l] == e[k])
            throw Medit_error(Medit_error::INVALID_INDEX, name, where(kind, i),
                              std::string(what) + " " + std::to_string(i + 1) + " repeats a vertex");
      }
    }
  };
  check(mesh.tetrahedra, 0, "tetrahedron");
  check(mesh.triangles, 1, "triangle");
  for(const auto& p : mesh.vertices)
    for(double x : p)
      if(!std::isfinite(x)) throw Medit_error(Medit_error::INVALID_GEOMETRY, name, 0, "a vertex has a non-finite coordinate");
}

// A reference from a number read as a double (TetGen's attributes, VTK's float arrays): an
// integer that fits an int, or false.
inline bool reference_of_double(double v, int& ref)
{
  if(!std::isfinite(v) || v != std::floor(v) || v < double((std::numeric_limits<int>::min)()) ||
     v > double((std::numeric_limits<int>::max)()))
    return false;
  ref = static_cast<int>(v);
  return true;
}

} // namespace internal
} // namespace IO
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_IO_FORMAT_HELPERS_H
