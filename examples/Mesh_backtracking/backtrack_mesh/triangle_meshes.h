// The triangle meshes of backtrack_mesh: surfaces and 2D meshes in the polygon-mesh formats of
// CGAL's readers and writers (.off, .obj, .ply, .stl), improved with
// CGAL::backtrack_optimize_surface_mesh() or CGAL::backtrack_optimize_mesh_2().
//
// The kind of mesh is found from the file: a triangle mesh whose z coordinates are all exactly 0
// is a 2D mesh (its faces are the triangles of a planar domain, its border the domain's
// boundary); any other triangle mesh is a surface. A .vtu, .msh or MEDIT .mesh file of triangles
// and no tetrahedron is a triangle mesh too: its triangle references are the surface's patches
// (face_patch_map: no cavity spans two of them, new triangles take their cavity's), or in a 2D
// mesh the regions whose interfaces stay constrained edges. The output is written in the format
// of the extension of -o (.off, .obj, .ply, .stl, or .vtu, .msh, .mesh with the triangles'
// references; a 2D mesh is written with z = 0).
//
// The program's main file calls three hooks: parse_triangle_option() for the options of this file,
// print_triangle_help() in --help, and run_triangle_mesh() at the start of run(), when the input
// or the output is one of these formats (is_triangle_mesh_file()).

#ifndef BACKTRACK_MESH_TRIANGLE_MESHES_H
#define BACKTRACK_MESH_TRIANGLE_MESHES_H

#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/version.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_2.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Mesh_backtracking/IO/medit.h>
#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/backtrack_optimize_mesh_2.h>
#include <CGAL/backtrack_optimize_surface_mesh.h>

#include "atomic_output.h"
#include "triangle_mesh_reading.h"

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#  include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace backtrack_mesh {

namespace triangles {

enum class Triangle_measure { RADIUS_RATIO, MINIMUM_ANGLE, MEAN_RATIO };

inline const char* measure_name(Triangle_measure m)
{
  switch(m) {
  case Triangle_measure::RADIUS_RATIO: return "radius-ratio";
  case Triangle_measure::MINIMUM_ANGLE: return "min-angle";
  case Triangle_measure::MEAN_RATIO: return "mean-ratio";
  }
  return "?";
}


} // namespace triangles

// The options of the triangle meshes (the other options are the program's).
struct Triangle_options
{
  std::optional<double> sharp_angle;                        // --sharp-angle
  std::optional<triangles::Triangle_measure> measure;       // --triangle-measure
};

// True if `path` names a file in one of the triangle-mesh formats (by its extension).
inline bool is_triangle_mesh_file(const std::string& path)
{
  const std::string e = triangles::lower_extension(path);
  return e == ".off" || e == ".obj" || e == ".ply" || e == ".stl";
}

// True if a triangle mesh can be written to `path`: a triangle-mesh format, or .vtu, .msh, .mesh
// (triangles with their references, no tetrahedron).
inline bool is_triangle_output_file(const std::string& path)
{
  const std::string e = triangles::lower_extension(path);
  return is_triangle_mesh_file(path) || e == ".vtu" || e == ".msh" || e == ".mesh";
}

// True if the run is this file's: the input or the output is a triangle mesh file, or an option of
// this file is given (which a tetrahedral run refuses, in run_triangle_mesh()).
template <class Options>
bool is_triangle_run(const Options& o)
{
  return is_triangle_mesh_file(o.input) || is_triangle_mesh_file(o.output) || o.triangles.sharp_angle.has_value() ||
         o.triangles.measure.has_value();
}

// Reads the option `arg` if it is one of this file's; `need_value()` returns its value (or throws
// the program's usage error). `usage_error(message)` throws the program's usage error.
template <class NeedValue, class UsageError>
bool parse_triangle_option(Triangle_options& t, const std::string& arg, NeedValue need_value,
                           UsageError usage_error)
{
  using triangles::Triangle_measure;
  if(arg == "--sharp-angle") {
    const std::string v = need_value();
    double a = 0.;
    std::istringstream in(v);
    if(!(in >> a) || !(in >> std::ws).eof() || !std::isfinite(a) || a < 0. || a > 180.)
      usage_error("--sharp-angle: not an angle in degrees between 0 and 180: '" + v + "'");
    t.sharp_angle = a;
    return true;
  }
  if(arg == "--triangle-measure") {
    const std::string m = need_value();
    if(m == "radius-ratio") t.measure = Triangle_measure::RADIUS_RATIO;
    else if(m == "min-angle") t.measure = Triangle_measure::MINIMUM_ANGLE;
    else if(m == "mean-ratio") t.measure = Triangle_measure::MEAN_RATIO;
    else usage_error("--triangle-measure: unknown measure '" + m + "' (radius-ratio, min-angle or mean-ratio)");
    return true;
  }
  return false;
}

inline constexpr double default_sharp_angle = 60.;

inline void print_triangle_help(std::ostream& os)
{
  os << "Triangle meshes (INPUT or OUTPUT ending with .off, .obj, .ply or .stl, read and written with\n"
     << "CGAL's readers and writers; the output takes the format of its extension):\n"
     << "  a surface              a triangle mesh, closed or with borders, manifold, is improved with\n"
     << "                         CGAL::backtrack_optimize_surface_mesh(): its borders, its sharp edges\n"
     << "                         and their vertices are kept, new vertices lie on the input surface\n"
     << "  a 2D mesh              a triangle mesh whose z coordinates are all exactly 0: the triangles\n"
     << "                         of a planar domain, improved with CGAL::backtrack_optimize_mesh_2();\n"
     << "                         the domain's boundary (the border edges) is kept; written with z = 0\n"
     << "  triangles only         a .vtu, .msh or .mesh file of triangles and no tetrahedron is a surface\n"
     << "                         or a 2D mesh too; its triangle references are kept: surface patches\n"
     << "                         (no change spans two), in 2D regions whose interfaces are kept\n"
     << "  OUTPUT .vtu/.msh/.mesh a triangle mesh written as triangles with their references\n"
     << "  --sharp-angle A        surfaces: keep the edges whose faces' normals differ by more than A\n"
     << "                         degrees (CGAL::Polygon_mesh_processing::detect_sharp_edges();\n"
     << "                         default: " << default_sharp_angle << "; 180 keeps none)\n"
     << "  --triangle-measure M   radius-ratio (2r/R), min-angle (minimum angle / 60 deg) or\n"
     << "                         mean-ratio (default: radius-ratio; default threshold "
     << CGAL::Mesh_backtracking::default_triangle_quality_threshold() << ")\n"
     << "  The optimizer options --threshold, --final-threshold, --max-expansions, --passes,\n"
     << "  --time-limit, --placement, --initial-region (cell: the triangle, facet: with its edge\n"
     << "  neighbours, edge: with its vertex neighbours), the on/off options, --paper (the library's\n"
     << "  triangle_paper_settings()), --threads, --report-json and --report-csv apply; their\n"
     << "  defaults are the triangle optimizers' (--max-expansions "
     << CGAL::Mesh_backtracking::Default_settings::maximum_number_of_expansions_triangles
     << ", --initial-region facet).\n"
     << "  --measure, --target-min/max-dihedral, --reorient, --demo, --histogram and --leftovers are for\n"
     << "  tetrahedral meshes.\n";
}

namespace triangles {

// The triangles of the domain of `ct` as a surface mesh with z = 0 (counter-clockwise faces).
// With `before` and `region` (the 2D mesh before the run and the reference of each of its faces),
// each face gets in the face property reference_property() the reference of the face of `before`
// that holds its centroid (the interfaces are constrained, so each face is in one region).
inline Surface planar_to_surface(const Planar& ct, const Planar* before = nullptr,
                                 const std::map<Planar::Face_handle, int>* region = nullptr)
{
  Surface mesh;
  std::optional<Surface::Property_map<Surface_face, int>> ref;
  if(before && region) ref = mesh.add_property_map<Surface_face, int>(reference_property(), 0).first;
  std::map<Planar::Vertex_handle, Surface_vertex> v;
  for(Planar::Face_handle f : ct.finite_face_handles()) {
    if(!f->is_in_domain()) continue;
    std::array<Surface_vertex, 3> t;
    for(int i = 0; i < 3; ++i) {
      const Planar::Vertex_handle h = f->vertex(i);
      auto it = v.find(h);
      if(it == v.end()) it = v.emplace(h, mesh.add_vertex(K::Point_3(h->point().x(), h->point().y(), 0.))).first;
      t[i] = it->second;
    }
    const Surface_face sf = mesh.add_face(t[0], t[1], t[2]);
    if(sf == Surface::null_face())
      throw std::runtime_error("internal error: the 2D mesh cannot be written as a polygon mesh");
    if(ref) {
      const K::Point_2 c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      const auto it = region->find(before->locate(c));
      put(*ref, sf, it == region->end() ? 0 : it->second);
    }
  }
  return mesh;
}

// ------------------------------------------------------------------------------------------------
// Reports: the quality report and the border (kept exactly by the optimizers)
// ------------------------------------------------------------------------------------------------

inline CGAL::Mesh_backtracking::Quality_report report_of(const Planar& ct)
{
  std::vector<std::array<K::Point_2, 3>> t;
  for(Planar::Face_handle f : ct.finite_face_handles())
    if(f->is_in_domain()) t.push_back({f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()});
  return CGAL::Mesh_backtracking::compute_quality_report_triangles(t);
}

// The border of a triangle mesh: its edges, cycles and length, the Euler characteristic and an
// order-independent digest of the border edges' exact coordinates (a border kept exactly has the
// same digest, whatever the order of the vertices in the file).
struct Border
{
  std::size_t vertices = 0, edges = 0, faces = 0, border_edges = 0, border_cycles = 0;
  long long euler_characteristic = 0;
  double length = 0.;
  std::string digest;
};

inline Border border_of(const Surface& mesh)
{
  Border b;
  b.vertices = mesh.number_of_vertices();
  b.edges = mesh.number_of_edges();
  b.faces = mesh.number_of_faces();
  b.euler_characteristic = static_cast<long long>(b.vertices) - static_cast<long long>(b.edges) +
                           static_cast<long long>(b.faces);
  std::vector<std::array<double, 6>> border;
  for(Surface_halfedge h : halfedges(mesh)) {
    if(!is_border(h, mesh)) continue;
    K::Point_3 p = mesh.point(source(h, mesh)), q = mesh.point(target(h, mesh));
    if(q < p) std::swap(p, q);
    border.push_back({p.x(), p.y(), p.z(), q.x(), q.y(), q.z()});
  }
  std::vector<bool> seen(mesh.number_of_halfedges(), false);
  for(Surface_halfedge h : halfedges(mesh)) {
    if(!is_border(h, mesh) || seen[std::size_t(h)]) continue;
    ++b.border_cycles;
    for(Surface_halfedge g : CGAL::halfedges_around_face(h, mesh)) seen[std::size_t(g)] = true;
  }
  std::sort(border.begin(), border.end());
  b.border_edges = border.size();
  std::uint64_t hash = 14695981039346656037ull; // FNV-1a on the bits of the sorted coordinates
  for(const auto& e : border) {
    b.length += std::sqrt((e[3] - e[0]) * (e[3] - e[0]) + (e[4] - e[1]) * (e[4] - e[1]) + (e[5] - e[2]) * (e[5] - e[2]));
    for(double c : e) {
      std::uint64_t bits = 0;
      static_assert(sizeof bits == sizeof c, "64-bit doubles");
      std::memcpy(&bits, &c, sizeof c);
      for(int i = 0; i < 8; ++i) {
        hash ^= (bits >> (8 * i)) & 0xffu;
        hash *= 1099511628211ull;
      }
    }
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  b.digest = text;
  return b;
}

inline void write_border_json(std::ostream& os, const Border& b)
{
  os << "{\"vertices\": " << b.vertices << ", \"edges\": " << b.edges << ", \"faces\": " << b.faces
     << ", \"euler_characteristic\": " << b.euler_characteristic << ", \"border_edges\": " << b.border_edges
     << ", \"border_cycles\": " << b.border_cycles
     << ", \"border_length\": " << CGAL::Mesh_backtracking::IO::json_number(b.length)
     << ", \"border_digest\": \"" << b.digest << "\"}";
}

// ------------------------------------------------------------------------------------------------
// Writing
// ------------------------------------------------------------------------------------------------

// Writes `mesh` in the format of the extension of `file.path()` to its temporary file.
inline void write_triangle_mesh(Atomic_output_file& file, const Surface& mesh,
                                const CGAL::Mesh_backtracking::IO::Mesh_write_options& options)
{
  const std::string e = lower_extension(file.path());
  std::ostream& os = file.stream();
  if(e == ".vtu" || e == ".msh" || e == ".mesh") {
    // The triangles, with their references (0 without them), and no tetrahedron.
    CGAL::Mesh_backtracking::IO::Medit_mesh m;
    std::map<Surface_vertex, std::size_t> index;
    for(Surface_vertex v : vertices(mesh)) {
      const K::Point_3& p = mesh.point(v);
      index[v] = m.vertices.size();
      m.vertices.push_back({p.x(), p.y(), p.z()});
      m.vertex_references.push_back(0);
    }
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
    const auto ref = mesh.property_map<Surface_face, int>(reference_property()); // std::optional
    const bool has_ref = ref.has_value();
    auto reference = [&](Surface_face f) { return has_ref ? get(*ref, f) : 0; };
#else
    const auto ref = mesh.property_map<Surface_face, int>(reference_property()); // (map, found)
    auto reference = [&](Surface_face f) { return ref.second ? get(ref.first, f) : 0; };
#endif
    for(Surface_face f : faces(mesh)) {
      const Surface_halfedge h = halfedge(f, mesh);
      m.triangles.push_back({index[source(h, mesh)], index[target(h, mesh)], index[target(next(h, mesh), mesh)]});
      m.triangle_references.push_back(reference(f));
    }
    CGAL::Mesh_backtracking::IO::write_mesh(os, file.path(), m, options);
    if(!os) throw Output_file_error(file.path(), "cannot be written");
    file.close_stream();
    return;
  }
  const auto np = CGAL::parameters::stream_precision(17);
  bool ok = false;
  if(e == ".off") ok = CGAL::IO::write_OFF(os, mesh, np);
  else if(e == ".obj") ok = CGAL::IO::write_OBJ(os, mesh, np);
  else if(e == ".ply") ok = CGAL::IO::write_PLY(os, mesh, np);
  else if(e == ".stl") ok = CGAL::IO::write_STL(os, mesh, np);
  if(!ok) throw Output_file_error(file.path(), "cannot be written");
  file.close_stream();
}

// ------------------------------------------------------------------------------------------------
// The run
// ------------------------------------------------------------------------------------------------

// The settings of a triangle run: the preset's values (the library's defaults, or with --paper
// triangle_paper_settings()'s) with the options given. `passed()` tells whether a value goes to
// the library (given, or --paper); otherwise the library takes its own default, the same value.
template <class Options>
struct Triangle_run
{
  typedef CGAL::Mesh_backtracking::Default_settings D;
  typedef CGAL::Mesh_backtracking::Paper_settings P;
  const Options& o;
  bool surface;

  template <class G, class T>
  std::optional<T> passed(const G& given, const T& value) const
  {
    return given.given || o.paper ? std::optional<T>(value) : std::optional<T>();
  }
  std::size_t max_expansions() const
  {
    return o.max_expansions.or_default(o.paper ? P::maximum_number_of_expansions : D::maximum_number_of_expansions_triangles);
  }
  std::size_t passes() const { return o.passes.or_default(o.paper ? P::number_of_iterations : D::number_of_iterations); }
  CGAL::Mesh_backtracking::Vertex_placement placement() const
  {
    return o.placement.or_default(o.paper ? P::vertex_placement : D::vertex_placement);
  }
  CGAL::Mesh_backtracking::Initial_region initial_region() const
  {
    return o.initial_region.or_default(o.paper ? P::initial_region_triangles : D::initial_region);
  }
  bool requeue() const { return o.requeue.or_default(o.paper ? P::do_requeue_new_elements : D::do_requeue_new_elements); }
  bool from_boundary_vertex() const
  {
    return o.from_boundary_vertex.or_default(o.paper ? P::do_remesh_from_boundary_vertex : D::do_remesh_from_boundary_vertex);
  }
  bool expand_when_not_better() const
  {
    return o.expand_when_not_better.or_default(o.paper ? P::do_expand_when_not_better : D::do_expand_when_not_better);
  }
  bool retry_other_regions() const
  {
    return o.retry_other_regions.or_default(o.paper ? P::do_retry_other_initial_regions : D::do_retry_other_initial_regions);
  }
  bool relocate_vertices() const
  {
    return o.relocate_vertices.or_default(o.paper ? P::do_relocate_vertices : D::do_relocate_vertices);
  }
  double threshold() const { return o.threshold.or_default(D::triangle_quality_threshold); }
  double final_threshold() const { return o.final_threshold.or_default(threshold()); }
  double time_limit() const { return o.time_limit.or_default(D::maximum_running_time); }
  Triangle_measure measure() const { return o.triangles.measure.value_or(Triangle_measure::RADIUS_RATIO); }
  double sharp_angle() const { return o.triangles.sharp_angle.value_or(default_sharp_angle); }

  // The named parameters of the run (CGAL's and the package's), without the mesh-specific ones.
  template <class Measure, class Visitor>
  auto parameters(const Measure& measure, Visitor& visitor, CGAL::Mesh_backtracking::Backtracking_statistics& st) const
  {
    namespace params = CGAL::Mesh_backtracking::parameters;
    return params::quality_measure(measure)
      .quality_threshold(o.threshold.given ? std::optional<double>(threshold()) : std::optional<double>())
      .final_quality_threshold(o.final_threshold.given ? std::optional<double>(final_threshold()) : std::optional<double>())
      .maximum_number_of_expansions(passed(o.max_expansions, max_expansions()))
      .number_of_iterations(passed(o.passes, passes()))
      .maximum_running_time(o.time_limit.given ? std::optional<double>(time_limit()) : std::optional<double>())
      .vertex_placement(passed(o.placement, placement()))
      .initial_region(passed(o.initial_region, initial_region()))
      .do_requeue_new_elements(passed(o.requeue, requeue()))
      .do_remesh_from_boundary_vertex(passed(o.from_boundary_vertex, from_boundary_vertex()))
      .do_expand_when_not_better(passed(o.expand_when_not_better, expand_when_not_better()))
      .do_retry_other_initial_regions(passed(o.retry_other_regions, retry_other_regions()))
      .do_relocate_vertices(passed(o.relocate_vertices, relocate_vertices()))
      .visitor(std::ref(visitor))
      .statistics(&st);
  }

  std::string line() const
  {
    typedef CGAL::Mesh_backtracking::Vertex_placement VP;
    typedef CGAL::Mesh_backtracking::Initial_region IR;
    auto region = [](IR r) {
      return r == IR::ELEMENT_ONLY ? "cell" : r == IR::FACET_NEIGHBORS ? "facet" : "edge";
    };
    std::ostringstream os;
    os << "--triangle-measure " << measure_name(measure()) << " --threshold " << threshold() << " --final-threshold "
       << final_threshold() << " --max-expansions " << max_expansions() << " --passes " << passes()
       << " --time-limit " << time_limit() << " --placement "
       << (placement() == VP::CENTROID ? "centroid" : "optimized") << " --initial-region " << region(initial_region())
       << (requeue() ? " --requeue" : " --no-requeue")
       << (from_boundary_vertex() ? " --from-boundary-vertex" : " --no-from-boundary-vertex")
       << (expand_when_not_better() ? " --expand-when-not-better" : " --no-expand-when-not-better")
       << (retry_other_regions() ? " --retry-other-regions" : " --no-retry-other-regions")
       << (relocate_vertices() ? " --relocate-vertices" : " --no-relocate-vertices");
    if(surface) os << " --sharp-angle " << sharp_angle();
    os << " --threads " << o.threads;
    return os.str();
  }
};

// Calls `f(measure)` with the measure object of `m`.
template <class F>
auto with_measure(Triangle_measure m, F f)
{
  namespace MB = CGAL::Mesh_backtracking;
  switch(m) {
  case Triangle_measure::MINIMUM_ANGLE: return f(MB::Triangle_minimum_angle());
  case Triangle_measure::MEAN_RATIO: return f(MB::Triangle_mean_ratio());
  case Triangle_measure::RADIUS_RATIO: break;
  }
  return f(MB::Triangle_radius_ratio());
}

// Runs `optimize(Concurrency_tag)`, sequentially or in the parallel mode on --threads threads.
template <class Options, class F>
CGAL::Mesh_optimization_return_code with_concurrency(const Options& o, F optimize)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(o.threads != 1) {
    const std::size_t n = o.threads == 0 ? static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()) : o.threads;
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, n);
    return optimize(CGAL::Parallel_tag());
  }
#endif
  return optimize(CGAL::Sequential_tag());
}

} // namespace triangles

// Reads, improves and writes a triangle mesh (the input or the output is a .off, .obj, .ply or
// .stl file); returns the exit status. `visitor` is the program's progress visitor (its `total` is
// set here); `optimizing` and `interrupted` are the flags of its signal handler;
// `usage_error(message)` throws the program's usage error (an option that does not apply, an output
// format that does not fit the input). Bad inputs throw std::exception. Nothing is written then.
//
// `input`, if given, is the content of o.input, a .vtu, .msh or .mesh file of triangles and no
// tetrahedron (read by the program): its triangle references are kept (see the top of this file).
template <class Options, class Visitor, class UsageError>
int run_triangle_mesh(const Options& o, Visitor& visitor, volatile std::sig_atomic_t& optimizing,
                      volatile std::sig_atomic_t& interrupted, UsageError usage_error,
                      const CGAL::Mesh_backtracking::IO::Medit_mesh* input = nullptr)
{
  using namespace triangles;
  namespace MB = CGAL::Mesh_backtracking;
  namespace MIO = CGAL::Mesh_backtracking::IO;
  std::ostream& out = std::cout;
  const bool verbose = !o.quiet;
  const std::string kinds = input ? std::string("a triangle mesh (triangles and no tetrahedron)")
                                  : std::string("a triangle mesh (.off, .obj, .ply, .stl)");
  const bool triangle_input = input != nullptr || (!o.demo && is_triangle_mesh_file(o.input));

  if(!triangle_input && !is_triangle_mesh_file(o.output))
    usage_error(std::string(o.triangles.sharp_angle ? "--sharp-angle" : "--triangle-measure") +
                " is for triangle meshes (" + (o.demo ? std::string("--demo") : o.input) + " is a tetrahedral mesh)");
  if(!triangle_input)
    usage_error((o.demo ? std::string("--demo") : o.input) +
                             ": a tetrahedral mesh cannot be written as " + lower_extension(o.output) +
                             " (write .mesh or .vtu, or give " + kinds + " as the input)");
  if(!o.output.empty() && !is_triangle_output_file(o.output))
    usage_error(o.output + ": " + o.input + " is " + kinds +
                ", written as .off, .obj, .ply, .stl, .vtu, .msh or .mesh (TetGen files hold tetrahedra)");
  if(o.measure.given)
    usage_error("--measure is a tetrahedron measure; for triangles give --triangle-measure");
  if(o.reorient) usage_error("--reorient is for tetrahedral meshes");
  if(o.remove_edges.given) usage_error("--remove-edges and --no-remove-edges are for tetrahedral meshes");
  if(o.remove_faces.given) usage_error("--remove-faces and --no-remove-faces are for tetrahedral meshes");
  if(o.remove_vertices.given) usage_error("--remove-vertices and --no-remove-vertices are for tetrahedral meshes");
  if(o.boundary.given || o.boundary_tolerance.given)
    usage_error("--boundary and --boundary-tolerance are for tetrahedral meshes");
  if(!o.histogram.empty()) usage_error("--histogram is for tetrahedral meshes");
  if(!o.leftovers.empty()) usage_error("--leftovers is for tetrahedral meshes");
  if(o.target_min.given || o.target_max.given)
    usage_error("--target-min-dihedral and --target-max-dihedral are for tetrahedral meshes");

  // The output files, created first (as temporary files) so that an unwritable one is found
  // before the work.
  std::unique_ptr<Atomic_output_file> mesh_file, json_file, csv_file;
  if(!o.output.empty()) mesh_file = std::make_unique<Atomic_output_file>(o.output);
  if(!o.report_json.empty()) json_file = std::make_unique<Atomic_output_file>(o.report_json);
  if(!o.report_csv.empty()) csv_file = std::make_unique<Atomic_output_file>(o.report_csv);

  {
    const Triangle_run<Options> r{o, true};
    if(r.final_threshold() < r.threshold()) {
      std::ostringstream m;
      m << "--final-threshold must not be below the threshold (" << r.final_threshold() << " < " << r.threshold()
        << (o.threshold.given ? ")" : ", the default threshold of the triangle optimizers)");
      usage_error(m.str());
    }
  }

  bool planar = false;
  std::size_t isolated = 0;
  Surface mesh = input ? surface_of_triangles(*input, o.input, planar, isolated)
                       : read_triangle_mesh(o.input, planar, isolated);
  const auto found_references = mesh.property_map<Surface_face, int>(reference_property());
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
  const std::optional<Surface::Property_map<Surface_face, int>> references = found_references;
#else
  const std::optional<Surface::Property_map<Surface_face, int>> references =
    found_references.second ? std::optional<Surface::Property_map<Surface_face, int>>(found_references.first)
                            : std::nullopt;
#endif
  if(verbose && isolated > 0)
    std::cerr << "backtrack_mesh: warning: " << o.input << ": " << isolated
              << " vertices in no triangle were ignored" << std::endl;
  Triangle_run<Options> run{o, !planar};
  if(planar && o.triangles.sharp_angle)
    usage_error("--sharp-angle is for surfaces; " + o.input + " is a 2D mesh (its z are all 0)");
  const Border border_before = border_of(mesh);

  MB::Quality_report before, after;
  MB::Backtracking_statistics st;
  CGAL::Mesh_optimization_return_code code = CGAL::BOUND_REACHED;
  Surface result;
  std::size_t number_of_sharp_edges = 0;
  const double threshold = run.threshold();

  auto count_ill = [&](const auto& measure, const auto& triangles) {
    std::size_t n = 0;
    for(const auto& t : triangles)
      if(measure(t[0], t[1], t[2]) < threshold) ++n;
    return n;
  };

  if(planar) {
    Planar ct, before_run;
    std::map<Planar::Face_handle, int> region;
    make_planar(mesh, o.input, before_run, references, references ? &region : nullptr);
    ct = before_run;
    // The faces of the copy `ct` are found in `before_run` by their centroids after the run.
    if(verbose)
      out << o.input << ": a 2D mesh (z = 0): " << mesh.number_of_vertices() << " vertices, " << mesh.number_of_faces()
          << " triangles, " << border_before.border_edges << " boundary edges in " << border_before.border_cycles
          << " cycle(s), kept\n"
          << "options" << (o.paper ? " (--paper)" : "") << ": " << run.line() << "\n"
          << std::endl;
    before = report_of(ct);
    std::vector<std::array<K::Point_2, 3>> t;
    for(Planar::Face_handle f : ct.finite_face_handles())
      if(f->is_in_domain()) t.push_back({f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()});
    with_measure(run.measure(), [&](const auto& m) { visitor.total = count_ill(m, t); return 0; });
    optimizing = 1;
    code = with_measure(run.measure(), [&](const auto& m) {
      return with_concurrency(o, [&](auto tag) {
        return CGAL::backtrack_optimize_mesh_2<decltype(tag)>(ct, run.parameters(m, visitor, st));
      });
    });
    after = report_of(ct);
    result = references ? planar_to_surface(ct, &before_run, &region) : planar_to_surface(ct);
  } else {
    auto sharp = mesh.add_property_map<Surface_edge, bool>("e:backtrack_mesh_sharp", false).first;
    if(run.sharp_angle() < 180.) CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, run.sharp_angle(), sharp);
    for(Surface_edge e : edges(mesh))
      if(get(sharp, e)) ++number_of_sharp_edges;
    if(verbose)
      out << o.input << ": a surface: " << mesh.number_of_vertices() << " vertices, " << mesh.number_of_faces()
          << " triangles, Euler characteristic " << border_before.euler_characteristic << ", "
          << border_before.border_edges << " border edges in " << border_before.border_cycles << " cycle(s); kept: "
          << "the borders and " << number_of_sharp_edges << " sharp edges\n"
          << "options" << (o.paper ? " (--paper)" : "") << ": " << run.line() << "\n"
          << std::endl;
    before = MB::compute_quality_report_face_graph(mesh);
    std::vector<std::array<K::Point_3, 3>> t;
    for(Surface_face f : faces(mesh)) {
      const Surface_halfedge h = halfedge(f, mesh);
      t.push_back({mesh.point(source(h, mesh)), mesh.point(target(h, mesh)), mesh.point(target(next(h, mesh), mesh))});
    }
    with_measure(run.measure(), [&](const auto& m) { visitor.total = count_ill(m, t); return 0; });
    optimizing = 1;
    code = with_measure(run.measure(), [&](const auto& m) {
      return with_concurrency(o, [&](auto tag) {
        if(references)
          return CGAL::backtrack_optimize_surface_mesh<decltype(tag)>(
            mesh, run.parameters(m, visitor, st).edge_is_constrained_map(sharp).face_patch_map(*references));
        return CGAL::backtrack_optimize_surface_mesh<decltype(tag)>(
          mesh, run.parameters(m, visitor, st).edge_is_constrained_map(sharp));
      });
    });
    mesh.collect_garbage();
    mesh.remove_property_map(sharp);
    after = MB::compute_quality_report_face_graph(mesh);
    result = std::move(mesh);
  }
  visitor.finish();
  optimizing = 0;
  if(interrupted) {
    std::cerr << "backtrack_mesh: interrupted; nothing written" << std::endl;
    return 128 + static_cast<int>(interrupted);
  }
  const Border border_after = border_of(result);
  if(border_after.digest != border_before.digest || border_after.border_cycles != border_before.border_cycles)
    throw std::runtime_error("internal error: the border of the mesh changed; nothing written");

  if(verbose) {
    MIO::print_side_by_side(out, before, after, "before", "after");
    out << "\nback-tracking (" << MIO::return_code_name(code) << "):\n";
    st.print(out);
    out << std::flush;
  }

  if(mesh_file) write_triangle_mesh(*mesh_file, result, o.write_options);
  if(json_file) {
    std::ostream& os = json_file->stream();
    auto indent = [](const MB::Quality_report& r) {
      std::ostringstream s;
      MIO::write_quality_report_json(s, r);
      std::string text = s.str(), res;
      while(!text.empty() && text.back() == '\n') text.pop_back();
      for(char c : text) {
        res += c;
        if(c == '\n') res += "  ";
      }
      return res;
    };
    os << "{\n"
       << "  \"input\": " << MIO::json_string(o.input) << ",\n"
       << "  \"output\": " << (o.output.empty() ? std::string("null") : MIO::json_string(o.output)) << ",\n"
       << "  \"kind\": \"" << (planar ? "2d" : "surface") << "\",\n"
       << "  \"options\": " << MIO::json_string(run.line()) << ",\n"
       << "  \"sharp_edges\": " << number_of_sharp_edges << ",\n"
       << "  \"result\": " << MIO::json_string(MIO::return_code_name(code)) << ",\n"
       << "  \"mesh_before\": ";
    write_border_json(os, border_before);
    os << ",\n  \"mesh_after\": ";
    write_border_json(os, border_after);
    os << ",\n  \"statistics\": ";
    MIO::write_statistics_json(os, st, 2);
    os << ",\n"
       << "  \"before\": " << indent(before) << ",\n"
       << "  \"after\": " << indent(after) << "\n"
       << "}\n";
    json_file->close_stream();
  }
  if(csv_file) {
    MIO::write_run_csv(csv_file->stream(), before, after, st);
    csv_file->close_stream();
  }
  for(Atomic_output_file* f : {mesh_file.get(), json_file.get(), csv_file.get()})
    if(f != nullptr) {
      f->commit();
      if(verbose) out << "wrote " << f->path() << "\n";
    }
  out << std::flush;
  return 0;
}

} // namespace backtrack_mesh

#endif // BACKTRACK_MESH_TRIANGLE_MESHES_H
