// The reading and checking of the triangle meshes of backtrack_mesh (triangle_meshes.h): a
// .off file (read_off()), a .obj, .ply or .stl file read with CGAL's readers, or the triangles of a .vtu, .msh or
// MEDIT file of triangles and no tetrahedron, into a Surface_mesh checked to be a valid manifold
// triangle mesh with finite coordinates and no degenerate triangle; a 2D mesh (z all 0) checked
// and made into a constrained triangulation by make_planar(). Any problem throws Input_error.
// The program and the fuzz target fuzz_medit_reader (test/Mesh_backtracking/fuzz) include it.

#ifndef BACKTRACK_MESH_TRIANGLE_MESH_READING_H
#define BACKTRACK_MESH_TRIANGLE_MESH_READING_H

#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_2.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Mesh_backtracking/IO/medit.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace backtrack_mesh {
namespace triangles {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface;
typedef boost::graph_traits<Surface>::vertex_descriptor Surface_vertex;
typedef boost::graph_traits<Surface>::halfedge_descriptor Surface_halfedge;
typedef boost::graph_traits<Surface>::edge_descriptor Surface_edge;
typedef boost::graph_traits<Surface>::face_descriptor Surface_face;

// The 2D mesh: a constrained triangulation whose faces in the domain are the input's triangles;
// the edges of the domain's boundary are its constrained edges. Constraints that cross are an error
// (No_constraint_intersection_tag), as for overlapping input triangles.
typedef CGAL::Triangulation_vertex_base_2<K> Vb2;
typedef CGAL::Delaunay_mesh_face_base_2<K> Fb2;
typedef CGAL::Triangulation_data_structure_2<Vb2, Fb2> Tds2;
typedef CGAL::Constrained_triangulation_2<K, Tds2, CGAL::No_constraint_intersection_tag> Planar;

// A bad input: the message says what is wrong with the file.
struct Input_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};


inline std::string lower_extension(const std::string& path)
{
  std::string e = std::filesystem::path(path).extension().string();
  for(char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// ------------------------------------------------------------------------------------------------
// Reading and checking
// ------------------------------------------------------------------------------------------------

// Reads a triangle mesh with CGAL's reader of the file's format and checks it: a valid manifold
// triangle mesh with finite coordinates and no degenerate triangle. Any problem throws
// Input_error. `planar` tells whether its z coordinates are all 0. Isolated vertices (in no
// face) are removed; `isolated` is their number.
inline void check_triangle_mesh(Surface& mesh, const std::string& path, bool& planar, std::size_t& isolated);

// The header of a .ply file, checked before CGAL's reader sees it: that reader takes a `property`
// line before any `element` line as a property of an element that does not exist (undefined
// behaviour), and fails an assertion (a null pointer dereference where assertions are off) on a
// coordinate or normal of a vertex that is not a floating-point property. The header must start
// with `ply`, give its `format`, declare each property after an element, give the coordinates and
// normals of the vertices as float or double and end with `end_header`. That reader also takes the
// count of an element as it is (a count of 4e10 in a file of 600 bytes is an allocation of 3 GiB):
// the elements must fit in the rest of the file, each element of a binary file in at least the
// bytes of its scalar properties and of the counts of its lists (one at least), each of an ASCII
// file in at least one byte; the types of the properties must be PLY's.
inline void check_ply_header(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::size_t n = 0;
  bool format = false, element = false, binary = false;
  std::string element_name;
  // The count of each element and the fewest bytes one of it takes in a binary file.
  std::vector<std::pair<double, double>> elements;
  auto type_size = [](const std::string& t) -> double {
    if(t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if(t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if(t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
    if(t == "double" || t == "float64") return 8;
    return 0;
  };
  auto fail = [&](const std::string& why) {
    throw Input_error(path + ": line " + std::to_string(n) + " of the PLY header: " + why);
  };
  while(n < 100000 && std::getline(in, line)) {
    ++n;
    if(!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string w;
    words >> w;
    if(n == 1) {
      if(w != "ply") fail("a PLY file starts with 'ply'");
      continue;
    }
    if(w == "end_header") {
      if(!format) fail("no 'format' line before 'end_header'");
      const std::streamoff here = in.tellg();
      in.seekg(0, std::ios::end);
      const double rest = here < 0 ? 0. : static_cast<double>(in.tellg() - here);
      double needed = 0;
      for(const auto& e : elements) needed += e.first * (binary ? (std::max)(1., e.second) : 1.);
      if(needed > rest)
        fail("its elements take at least " + std::to_string(static_cast<long long>((std::min)(needed, 9e18))) +
             " bytes, and the file has " + std::to_string(static_cast<long long>(rest)) + " after the header");
      return;
    }
    if(w == "format") {
      std::string kind, version;
      words >> kind >> version;
      if(kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian")
        fail("unknown format '" + kind + "'");
      format = true;
      binary = kind != "ascii";
    } else if(w == "element") {
      long long count = -1;
      if(!(words >> element_name >> count) || count < 0) fail("'element' takes a name and a count");
      element = true;
      elements.emplace_back(static_cast<double>(count), 0.);
    } else if(w == "property") {
      if(!element) fail("a property before any element");
      std::string type, name;
      words >> type >> name;
      if(type == "list") {
        // property list COUNT_TYPE ITEM_TYPE NAME: at least the count.
        const std::string count_type = name;
        std::string item;
        words >> item >> name;
        if(type_size(count_type) == 0 || type_size(item) == 0)
          fail("the list property '" + name + "' has an unknown type ('" + count_type + "', '" + item + "')");
        elements.back().second += type_size(count_type);
      } else {
        if(type_size(type) == 0) fail("unknown property type '" + type + "'");
        elements.back().second += type_size(type);
      }
      if(element_name == "vertex" && (name == "x" || name == "y" || name == "z" || name == "nx" || name == "ny" ||
                                      name == "nz") &&
         type != "float" && type != "double" && type != "float32" && type != "float64")
        fail("the vertex property '" + name + "' is of type '" + type + "' (float or double expected)");
    } else if(w != "comment" && w != "obj_info" && !w.empty()) {
      fail("unknown keyword '" + w + "'");
    }
  }
  fail("no 'end_header'");
}

// Reads a .off file into `points` and `polygons` (indices from 0), in the layout CGAL reads and
// writes, more strictly than CGAL's reader: that reader converts each face size and index, read as
// a floating-point number, to an unsigned integer (undefined behaviour for a negative, too large or
// non-finite value), reads texture coordinates past the end of a short line, and takes a count from
// a binary header as it is (a face of 2^31 vertices is an allocation of 16 GiB). Here:
// - the keyword is [ST][C][N][4][n]OFF, followed by a blank, or `BINARY`;
// - ASCII: then the counts (of vertices, faces and edges; a dimension of 3 first for nOFF), one line
//   a vertex (its x y z, and w for 4OFF, then normals, colours or texture coordinates, ignored), one
//   line a face (its size k, k vertex indices, then a colour, ignored); `#` starts a comment; every
//   word of these lines is a finite number, each size and index a whole number, each index in
//   [0, number of vertices);
// - binary (big-endian 32-bit integers and floats): OFF and 4OFF only (the colours, normals and
//   texture coordinates of the other kinds are not read), the counts, the coordinates of each
//   vertex, then of each face its size, its indices, and the number (0 to 4) of its colour values
//   and these values; the counts must fit in the file.
// Any problem throws Input_error naming the line (ASCII) or the vertex or face.
inline void read_off(const std::string& path, std::vector<K::Point_3>& points,
                     std::vector<std::vector<std::size_t>>& polygons)
{
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Input_error(path + ": cannot be opened");
  std::string line;
  std::size_t line_number = 0;
  auto fail = [&](const std::string& why) {
    throw Input_error(path + ":" + std::to_string(line_number) + ": " + why);
  };
  // The words of the next line that has one (comments removed); false at the end of the file.
  std::vector<std::string> words;
  auto next_line = [&]() {
    words.clear();
    while(words.empty() && std::getline(in, line)) {
      ++line_number;
      const std::size_t hash = line.find('#');
      if(hash != std::string::npos) line.erase(hash);
      std::istringstream split(line);
      for(std::string w; split >> w;) words.push_back(w);
    }
    return !words.empty();
  };
  auto number = [&](const std::string& w, const std::string& what) {
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    if(end == w.c_str() || *end != '\0' || !std::isfinite(x))
      fail(what + " '" + w + "' is not a finite number");
    return x;
  };
  // A whole number in [0, bound).
  auto whole = [&](const std::string& w, double bound, const std::string& what) {
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    if(end == w.c_str() || *end != '\0' || !(x >= 0) || !(x < bound) || x != std::floor(x))
      fail(what + " '" + w + "' is not a whole number in [0, " +
           (bound > 1e18 ? std::string("inf") : std::to_string(static_cast<long long>(bound))) + ")");
    return static_cast<std::size_t>(x);
  };
  if(!next_line()) throw Input_error(path + ": empty, not an OFF file");
  const std::string keyword = words.front();
  std::size_t j = 0;
  if(keyword.compare(0, 2, "ST") == 0) j += 2;
  if(j < keyword.size() && keyword[j] == 'C') ++j;
  if(j < keyword.size() && keyword[j] == 'N') ++j;
  const bool homogeneous = j < keyword.size() && keyword[j] == '4';
  if(homogeneous) ++j;
  const bool dimensional = j < keyword.size() && keyword[j] == 'n';
  if(dimensional) ++j;
  if(keyword.substr(j) != "OFF")
    fail("'" + keyword + "' is not an OFF keyword ([ST][C][N][4][n]OFF followed by a blank)");
  std::size_t w = 1;
  // The next word of the header, on this line or the next ones.
  auto header_word = [&]() {
    while(w == words.size()) {
      if(!next_line()) throw Input_error(path + ": the file ends in the OFF header");
      w = 0;
    }
    return words[w++];
  };
  if(w < words.size() && words[w] == "BINARY") {
    if(w + 1 != words.size()) fail("'BINARY' ends the line of the keyword");
    if(keyword != "OFF" && keyword != "4OFF")
      fail("a binary " + keyword + " file (its colours, normals or texture coordinates) is not read: "
           "write it as ASCII, or as OFF BINARY");
    // The rest of the file, big-endian.
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t at = 0;
    auto int32 = [&](const char* what) {
      if(data.size() - at < 4) throw Input_error(path + ": binary OFF: the file ends in " + std::string(what));
      std::uint32_t u = 0;
      for(int b = 0; b < 4; ++b) u = (u << 8) | static_cast<unsigned char>(data[at++]);
      return static_cast<std::int32_t>(u);
    };
    auto float32 = [&](const char* what) {
      const std::int32_t i = int32(what);
      float f;
      std::memcpy(&f, &i, 4);
      return double(f);
    };
    const std::int32_t nv = int32("the header"), nf = int32("the header");
    int32("the header");
    const std::size_t per_vertex = homogeneous ? 16 : 12;
    if(nv < 0 || nf < 0 || std::size_t(nv) > (data.size() - at) / per_vertex ||
       std::size_t(nf) > (data.size() - at - std::size_t(nv) * per_vertex) / 8)
      throw Input_error(path + ": binary OFF: " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                        " faces do not fit in the file");
    points.clear();
    points.reserve(std::size_t(nv));
    for(std::int32_t v = 0; v < nv; ++v) {
      const double x = float32("a vertex"), y = float32("a vertex"), z = float32("a vertex");
      const double h = homogeneous ? float32("a vertex") : 1.;
      if(h == 0 || !std::isfinite(x / h) || !std::isfinite(y / h) || !std::isfinite(z / h))
        throw Input_error(path + ": binary OFF: vertex " + std::to_string(v + 1) + " is not a finite point");
      points.emplace_back(x / h, y / h, z / h);
    }
    polygons.assign(std::size_t(nf), {});
    for(std::int32_t f = 0; f < nf; ++f) {
      const std::string name = path + ": binary OFF: face " + std::to_string(f + 1);
      const std::int32_t k = int32("a face");
      if(k < 0 || std::size_t(k) > (data.size() - at) / 4)
        throw Input_error(name + " has " + std::to_string(k) + " vertices, more than the file holds");
      for(std::int32_t i = 0; i < k; ++i) {
        const std::int32_t index = int32("a face");
        if(index < 0 || index >= nv)
          throw Input_error(name + ": vertex index " + std::to_string(index) + " is not in [0, " +
                            std::to_string(nv) + ")");
        polygons[std::size_t(f)].push_back(std::size_t(index));
      }
      const std::int32_t colours = int32("a face");
      if(colours < 0 || colours > 4)
        throw Input_error(name + ": " + std::to_string(colours) + " colour values (0 to 4 expected)");
      for(std::int32_t c = 0; c < colours; ++c) float32("a face");
    }
    return;
  }
  if(dimensional && whole(header_word(), 1e18, "the dimension") != 3)
    fail("only the dimension 3 is read");
  const double nv = double(whole(header_word(), 1e15, "the number of vertices"));
  const double nf = double(whole(header_word(), 1e15, "the number of faces"));
  whole(header_word(), 1e15, "the number of edges");
  if(w != words.size()) fail("'" + words[w] + "' after the three counts of the header");
  points.clear();
  polygons.clear();
  const std::size_t coordinates = homogeneous ? 4 : 3;
  for(std::size_t v = 1; double(v) <= nv; ++v) {
    if(!next_line())
      throw Input_error(path + ": the file ends after " + std::to_string(v - 1) + " of " +
                        std::to_string(static_cast<long long>(nv)) + " vertices");
    const std::string name = "vertex " + std::to_string(v);
    if(words.size() < coordinates)
      fail(name + ": " + std::to_string(words.size()) + " numbers, " + std::to_string(coordinates) + " coordinates expected");
    double c[4] = {0, 0, 0, 1};
    for(std::size_t i = 0; i < words.size(); ++i) {
      const double x = number(words[i], name + ": the value");
      if(i < coordinates) c[i] = x;
    }
    if(c[3] == 0 || !std::isfinite(c[0] / c[3]) || !std::isfinite(c[1] / c[3]) || !std::isfinite(c[2] / c[3]))
      fail(name + " is not a finite point (homogeneous coordinate 0)");
    points.emplace_back(c[0] / c[3], c[1] / c[3], c[2] / c[3]);
  }
  for(std::size_t f = 1; double(f) <= nf; ++f) {
    if(!next_line())
      throw Input_error(path + ": the file ends after " + std::to_string(f - 1) + " of " +
                        std::to_string(static_cast<long long>(nf)) + " faces");
    const std::string name = "face " + std::to_string(f);
    const std::size_t k = whole(words[0], 1e15, name + ": the number of its vertices");
    if(words.size() - 1 < k)
      fail(name + ": " + words[0] + " vertices announced, " + std::to_string(words.size() - 1) + " given");
    std::vector<std::size_t> face;
    face.reserve(k);
    for(std::size_t i = 1; i <= k; ++i) face.push_back(whole(words[i], nv, name + ": vertex index"));
    for(std::size_t i = k + 1; i < words.size(); ++i) number(words[i], name + ": the colour value");
    polygons.push_back(std::move(face));
  }
}

// The faces `polygons` (indices into `points`, from 0) as a surface mesh, added one by one with
// CGAL::Euler::add_face(): an index out of range, a face of fewer than three vertices or with a
// repeated vertex, and a face that does not fit the faces before it into an oriented manifold
// surface throw Input_error naming the face (`what` and its number from 1). `reference`, when
// given, gets reference(i) for the face of polygons[i].
template <typename Polygons, typename Reference>
Surface surface_of_polygons(const std::vector<K::Point_3>& points, const Polygons& polygons, const std::string& path,
                            const char* what, const Reference& reference)
{
  Surface mesh;
  std::vector<Surface_vertex> v;
  v.reserve(points.size());
  for(const K::Point_3& p : points) v.push_back(mesh.add_vertex(p));
  std::vector<Surface_vertex> face;
  for(std::size_t i = 0; i < polygons.size(); ++i) {
    const std::string name = path + ": " + what + " " + std::to_string(i + 1);
    face.clear();
    for(const auto k : polygons[i]) {
      if(std::size_t(k) >= v.size())
        throw Input_error(name + " has a vertex out of range (index " + std::to_string(k) + ", " +
                          std::to_string(v.size()) + " vertices)");
      face.push_back(v[std::size_t(k)]);
    }
    if(face.size() < 3)
      throw Input_error(name + " has " + std::to_string(face.size()) + " vertices");
    for(std::size_t a = 0; a < face.size(); ++a)
      for(std::size_t b = a + 1; b < face.size(); ++b)
        if(face[a] == face[b])
          throw Input_error(name + " has a repeated vertex (index " + std::to_string(std::size_t(face[a])) + ")");
    const Surface_face f = CGAL::Euler::add_face(face, mesh);
    if(f == Surface::null_face())
      throw Input_error(name + " does not fit the others into an oriented manifold surface (an edge in more "
                        "than two faces, or neighbouring faces of opposite orientations)");
    reference(f, i);
  }
  return mesh;
}

// Reads the file with CGAL's polygon soup reader of its format (CGAL's polygon mesh readers do not
// check that face indices are in range), then builds the mesh with surface_of_polygons() and checks
// it with check_triangle_mesh().
inline Surface read_triangle_mesh(const std::string& path, bool& planar, std::size_t& isolated)
{
  std::error_code ec;
  if(!std::filesystem::exists(path, ec))
    throw Input_error(path + ": no such file");
  if(std::filesystem::is_directory(path, ec))
    throw Input_error(path + ": a folder, not a mesh file");
  {
    std::ifstream probe(path, std::ios::binary);
    if(!probe) throw Input_error(path + ": cannot be opened");
  }
  if(lower_extension(path) == ".ply") check_ply_header(path);
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    if(lower_extension(path) == ".off") {
      read_off(path, points, polygons);
      ok = true;
    } else {
      ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
    }
  } catch(const Input_error&) {
    throw;
  } catch(const std::exception& e) {
    throw Input_error(path + ": cannot be read as " + lower_extension(path) + ": " + e.what());
  }
  if(!ok)
    throw Input_error(path + ": cannot be read as a " + lower_extension(path) + " file of polygons");
  Surface mesh = surface_of_polygons(points, polygons, path, "face", [](Surface_face, std::size_t) {});
  check_triangle_mesh(mesh, path, planar, isolated);
  return mesh;
}

// The checks of read_triangle_mesh() on a mesh read from `path`: a valid manifold triangle mesh
// with finite coordinates and no degenerate triangle, else Input_error. Removes the isolated
// vertices (`isolated` is their number); `planar` tells whether the z coordinates are all 0.
inline void check_triangle_mesh(Surface& mesh, const std::string& path, bool& planar, std::size_t& isolated)
{
  if(faces(mesh).empty())
    throw Input_error(path + ": no faces");
  isolated = 0;
  for(Surface_vertex v : vertices(mesh))
    if(mesh.is_isolated(v)) {
      mesh.remove_vertex(v);
      ++isolated;
    }
  if(isolated > 0) mesh.collect_garbage();
  if(!CGAL::is_valid_polygon_mesh(mesh))
    throw Input_error(path + ": not a valid polygon mesh");
  std::size_t non_triangles = 0;
  for(Surface_face f : faces(mesh))
    if(!CGAL::is_triangle(halfedge(f, mesh), mesh)) ++non_triangles;
  if(non_triangles > 0)
    throw Input_error(path + ": " + std::to_string(non_triangles) + " of " + std::to_string(mesh.number_of_faces()) +
                      " faces are not triangles (triangulate them first, e.g. with "
                      "CGAL::Polygon_mesh_processing::triangulate_faces())");
  planar = true;
  for(Surface_vertex v : vertices(mesh)) {
    const K::Point_3& p = mesh.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Input_error(path + ": vertex " + std::to_string(std::size_t(v)) + " has a coordinate that is not finite");
    if(p.z() != 0.) planar = false;
  }
  std::vector<Surface_halfedge> pinched;
  CGAL::Polygon_mesh_processing::non_manifold_vertices(mesh, std::back_inserter(pinched));
  if(!pinched.empty())
    throw Input_error(path + ": " + std::to_string(pinched.size()) +
                      " non-manifold vertices (where separate fans of faces meet), e.g. vertex " +
                      std::to_string(std::size_t(target(pinched.front(), mesh))));
  std::size_t degenerate = 0, first = 0;
  for(Surface_face f : faces(mesh)) {
    const Surface_halfedge h = halfedge(f, mesh);
    const K::Point_3 &p = mesh.point(source(h, mesh)), &q = mesh.point(target(h, mesh)),
                     &r = mesh.point(target(next(h, mesh), mesh));
    if(CGAL::collinear(p, q, r)) {
      if(degenerate++ == 0) first = std::size_t(f);
    }
  }
  if(degenerate > 0)
    throw Input_error(path + ": " + std::to_string(degenerate) + " degenerate triangles (zero area: "
                      "collinear or repeated points), e.g. face " + std::to_string(first));
}

// The name of the face property of the triangle references (of a .vtu, .msh or .mesh input).
inline const char* reference_property() { return "f:backtrack_mesh_reference"; }

// The triangles of `m` (a .vtu, .msh or .mesh file of triangles and no tetrahedron) as a surface
// mesh, with the reference of each triangle in the face property reference_property(); checked
// as read_triangle_mesh() checks a mesh.
inline Surface surface_of_triangles(const CGAL::Mesh_backtracking::IO::Medit_mesh& m, const std::string& path,
                                    bool& planar, std::size_t& isolated)
{
  std::vector<K::Point_3> points;
  points.reserve(m.vertices.size());
  for(const auto& p : m.vertices) points.emplace_back(p[0], p[1], p[2]);
  // The mesh is built first, its property after: surface_of_polygons() makes the mesh.
  std::vector<Surface_face> faces_of_triangles(m.triangles.size());
  Surface mesh = surface_of_polygons(points, m.triangles, path, "triangle",
                                     [&](Surface_face f, std::size_t i) { faces_of_triangles[i] = f; });
  auto ref = mesh.add_property_map<Surface_face, int>(reference_property(), 0).first;
  for(std::size_t i = 0; i < m.triangles.size(); ++i)
    put(ref, faces_of_triangles[i], i < m.triangle_references.size() ? m.triangle_references[i] : 0);
  check_triangle_mesh(mesh, path, planar, isolated);
  return mesh;
}

// The 2D mesh of a planar triangle mesh: every vertex and every edge is inserted in a constrained
// triangulation; the faces of the input are then exactly the triangulation's faces that they
// cover, marked in the domain, and only the border edges stay constrained.
// With `references` (a face property of `mesh`), the edges between faces of different references
// stay constrained too, and `region` gets the reference of each face of the domain.
inline void make_planar(const Surface& mesh, const std::string& path, Planar& ct,
                        const std::optional<Surface::Property_map<Surface_face, int>>& references = std::nullopt,
                        std::map<Planar::Face_handle, int>* region = nullptr)
{
  std::vector<Planar::Vertex_handle> vh(mesh.number_of_vertices());
  std::map<Surface_vertex, std::size_t> index;
  std::size_t n = 0;
  Planar::Face_handle hint;
  for(Surface_vertex v : vertices(mesh)) {
    const K::Point_3& p = mesh.point(v);
    const std::size_t before = ct.number_of_vertices();
    Planar::Vertex_handle h = ct.insert(K::Point_2(p.x(), p.y()), hint);
    if(ct.number_of_vertices() == before) {
      std::ostringstream at;
      at.precision(17);
      at << "(" << p.x() << ", " << p.y() << ")";
      throw Input_error(path + ": two vertices at the same point " + at.str());
    }
    hint = h->face();
    index[v] = n;
    vh[n++] = h;
  }
  try {
    for(Surface_edge e : edges(mesh))
      ct.insert_constraint(vh[index[source(e, mesh)]], vh[index[target(e, mesh)]]);
  } catch(const Planar::Intersection_of_constraints_exception&) {
    throw Input_error(path + ": the triangles overlap in the plane (two edges cross)");
  }
  if(ct.number_of_vertices() != mesh.number_of_vertices())
    throw Input_error(path + ": the triangles overlap in the plane (an edge passes through a vertex)");
  for(Planar::Face_handle f : ct.all_face_handles()) f->set_in_domain(false);
  for(Surface_face f : faces(mesh)) {
    const Surface_halfedge h = halfedge(f, mesh);
    Planar::Face_handle cf;
    if(!ct.is_face(vh[index[source(h, mesh)]], vh[index[target(h, mesh)]],
                   vh[index[target(next(h, mesh), mesh)]], cf) || cf->is_in_domain())
      throw Input_error(path + ": the triangles overlap in the plane (face " + std::to_string(std::size_t(f)) +
                        " is not a triangle of the planar subdivision)");
    cf->set_in_domain(true);
    if(references && region) (*region)[cf] = get(*references, f);
  }
  // Only the domain's boundary (and the interfaces between references) stays constrained.
  std::vector<std::pair<Planar::Face_handle, int>> interior;
  for(auto e = ct.finite_edges_begin(); e != ct.finite_edges_end(); ++e) {
    const Planar::Face_handle f = e->first, g = f->neighbor(e->second);
    if(f->is_in_domain() && !ct.is_infinite(g) && g->is_in_domain() && f->is_constrained(e->second) &&
       (!region || (*region)[f] == (*region)[g]))
      interior.emplace_back(f, e->second);
  }
  for(const auto& e : interior) ct.remove_constrained_edge(e.first, e.second);
}

} // namespace triangles
} // namespace backtrack_mesh

#endif // BACKTRACK_MESH_TRIANGLE_MESH_READING_H
