// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers
//
// The compiled part of the Python module `mesh_backtracking` (`mesh_backtracking._core`): numpy
// arrays in, numpy arrays out. The Python part (`__init__.py`) checks the options and the dtypes
// and calls these functions with C-contiguous float64 points and int64 indices; every check that
// keeps the C++ code away from undefined behaviour (shapes, index ranges, finite coordinates) is
// also made here, so that a direct call cannot crash the interpreter either.
//
// One translation unit; the optimizer is instantiated for each tetrahedron measure that the
// option `measure` names, and once in 2D and once on surfaces for the triangle measures (chosen at
// run time, `Triangle_measure`).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <CGAL/Mesh_backtracking/IO/medit.h>
#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/backtrack_optimize_mesh_2.h>
#include <CGAL/backtrack_optimize_mesh_3.h>
#include <CGAL/backtrack_optimize_surface_mesh.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace py = pybind11;
namespace MB = CGAL::Mesh_backtracking;
namespace MIO = CGAL::Mesh_backtracking::IO;
namespace params = CGAL::Mesh_backtracking::parameters;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef py::array_t<double, py::array::c_style> Double_array;
typedef py::array_t<std::int64_t, py::array::c_style> Index_array;

namespace {

const std::size_t none = (std::numeric_limits<std::size_t>::max)();

// ---------------------------------------------------------------------------------------------
// Input checks
// ---------------------------------------------------------------------------------------------

void check_shape(const py::array& a, const char* name, std::size_t columns)
{
  if(a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != columns)
    throw py::value_error(std::string(name) + " must have shape (n, " + std::to_string(columns) + ")");
}

std::vector<std::array<double, 3>> read_points(const Double_array& points, std::size_t columns)
{
  check_shape(points, "points", columns);
  const std::size_t n = static_cast<std::size_t>(points.shape(0));
  const double* d = points.data();
  std::vector<std::array<double, 3>> out(n, {0., 0., 0.});
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t k = 0; k < columns; ++k) {
      const double v = d[i * columns + k];
      if(!std::isfinite(v))
        throw py::value_error("points[" + std::to_string(i) + "] has a non-finite coordinate");
      out[i][k] = v;
    }
  return out;
}

template <std::size_t N>
std::vector<std::array<std::size_t, N>> read_elements(const Index_array& elements, const char* name,
                                                      std::size_t number_of_points)
{
  check_shape(elements, name, N);
  const std::size_t n = static_cast<std::size_t>(elements.shape(0));
  const std::int64_t* d = elements.data();
  std::vector<std::array<std::size_t, N>> out(n);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t k = 0; k < N; ++k) {
      const std::int64_t v = d[i * N + k];
      if(v < 0 || static_cast<std::uint64_t>(v) >= number_of_points)
        throw py::value_error(std::string(name) + "[" + std::to_string(i) + "] has the vertex index " +
                              std::to_string(v) + ", out of range [0, " + std::to_string(number_of_points) + ")");
      out[i][k] = static_cast<std::size_t>(v);
      for(std::size_t l = 0; l < k; ++l)
        if(out[i][l] == out[i][k])
          throw py::value_error(std::string(name) + "[" + std::to_string(i) + "] repeats the vertex " +
                                std::to_string(v));
    }
  return out;
}

std::vector<int> read_references(const std::optional<Index_array>& refs, const char* name, std::size_t n)
{
  std::vector<int> out(n, 1);
  if(!refs) return out;
  if(refs->ndim() != 1 || static_cast<std::size_t>(refs->shape(0)) != n)
    throw py::value_error(std::string(name) + " must have shape (" + std::to_string(n) + ",)");
  const std::int64_t* d = refs->data();
  for(std::size_t i = 0; i < n; ++i) {
    if(d[i] < (std::numeric_limits<int>::min)() || d[i] > (std::numeric_limits<int>::max)())
      throw py::value_error(std::string(name) + "[" + std::to_string(i) + "] does not fit in a 32-bit integer");
    out[i] = static_cast<int>(d[i]);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------------------------

py::array_t<double> points_array(const std::vector<std::array<double, 3>>& p, std::size_t columns)
{
  py::array_t<double> a({static_cast<py::ssize_t>(p.size()), static_cast<py::ssize_t>(columns)});
  double* d = a.mutable_data();
  for(std::size_t i = 0; i < p.size(); ++i)
    for(std::size_t k = 0; k < columns; ++k) d[i * columns + k] = p[i][k];
  return a;
}

template <std::size_t N>
py::array_t<std::int64_t> elements_array(const std::vector<std::array<std::size_t, N>>& e)
{
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(e.size()), static_cast<py::ssize_t>(N)});
  std::int64_t* d = a.mutable_data();
  for(std::size_t i = 0; i < e.size(); ++i)
    for(std::size_t k = 0; k < N; ++k) d[i * N + k] = static_cast<std::int64_t>(e[i][k]);
  return a;
}

py::array_t<std::int32_t> references_array(const std::vector<int>& r)
{
  py::array_t<std::int32_t> a(static_cast<py::ssize_t>(r.size()));
  std::copy(r.begin(), r.end(), a.mutable_data());
  return a;
}

py::dict statistics_dict(const MB::Backtracking_statistics& s)
{
  py::dict d;
  MB::for_each_statistic(s, [&d](const char* name, auto value) { d[name] = value; });
  return d;
}

py::dict report_dict(const MB::Quality_report& r)
{
  py::dict d;
  d["element_kind"] = r.element_name();
  d["number_of_elements"] = r.number_of_elements;
  py::dict measures;
  for(const auto& m : r.measures) {
    py::dict x;
    x["min"] = m.min;
    x["avg"] = m.avg;
    x["max"] = m.max;
    measures[py::str(m.name)] = x;
  }
  d["measures"] = measures;
  d["min_angle"] = r.min_angle;
  d["max_angle"] = r.max_angle;
  d["number_of_inverted"] = r.number_of_inverted;
  d["number_of_flat"] = r.number_of_flat;
  py::dict alpha, angle;
  for(const auto& t : r.alpha_below) alpha[py::float_(t.threshold)] = t.count;
  for(const auto& t : r.angle_below) angle[py::float_(t.threshold)] = t.count;
  d["radius_ratio_below"] = alpha;
  d["min_angle_below"] = angle;
  d["radius_ratio_histogram"] = std::vector<std::size_t>(r.alpha_histogram.begin(), r.alpha_histogram.end());
  py::dict volumes;
  for(const auto& [s, v] : r.volume_per_subdomain) volumes[py::int_(s)] = v;
  d[r.element_kind == MB::Element_kind::TETRAHEDRA ? "volume_per_reference" : "area_per_reference"] = volumes;
  return d;
}

// ---------------------------------------------------------------------------------------------
// Options: what the Python part passes on (an empty optional keeps the library's default)
// ---------------------------------------------------------------------------------------------

struct Options
{
  std::optional<double> quality_threshold, final_quality_threshold, maximum_running_time;
  std::optional<std::size_t> maximum_number_of_expansions, number_of_iterations;
  std::optional<MB::Vertex_placement> vertex_placement;
  std::optional<MB::Initial_region> initial_region;
  std::optional<bool> do_requeue_new_elements, do_remesh_from_boundary_vertex, do_expand_when_not_better,
    do_retry_other_initial_regions, do_relocate_vertices, do_remove_edges, do_remove_faces,
    do_remove_vertices;
  std::optional<MB::Boundary_mode> boundary_mode; // tetrahedra
  std::optional<double> boundary_tolerance;
};

Options read_options(const py::dict& o)
{
  Options x;
  auto get = [&](const char* name, auto& field) {
    typedef typename std::decay_t<decltype(field)>::value_type T;
    if(o.contains(name) && !o[name].is_none()) field = o[name].cast<T>();
  };
  get("quality_threshold", x.quality_threshold);
  get("final_quality_threshold", x.final_quality_threshold);
  get("maximum_running_time", x.maximum_running_time);
  get("maximum_number_of_expansions", x.maximum_number_of_expansions);
  get("number_of_iterations", x.number_of_iterations);
  get("do_requeue_new_elements", x.do_requeue_new_elements);
  get("do_remesh_from_boundary_vertex", x.do_remesh_from_boundary_vertex);
  get("do_expand_when_not_better", x.do_expand_when_not_better);
  get("do_retry_other_initial_regions", x.do_retry_other_initial_regions);
  get("do_relocate_vertices", x.do_relocate_vertices);
  get("do_remove_edges", x.do_remove_edges);
  get("do_remove_faces", x.do_remove_faces);
  get("do_remove_vertices", x.do_remove_vertices);
  if(o.contains("boundary_mode") && !o["boundary_mode"].is_none()) {
    const std::string m = o["boundary_mode"].cast<std::string>();
    if(m == "keep") x.boundary_mode = MB::Boundary_mode::KEEP;
    else if(m == "tolerance") x.boundary_mode = MB::Boundary_mode::TOLERANCE;
    else throw py::value_error("boundary_mode: 'keep' or 'tolerance', not '" + m + "'");
  }
  get("boundary_tolerance", x.boundary_tolerance);
  if(x.boundary_tolerance && !(*x.boundary_tolerance > 0. && *x.boundary_tolerance < 1.))
    throw py::value_error("boundary_tolerance: expected a fraction in (0, 1), got " + std::to_string(*x.boundary_tolerance));
  if(o.contains("vertex_placement") && !o["vertex_placement"].is_none()) {
    const std::string p = o["vertex_placement"].cast<std::string>();
    if(p == "centroid") x.vertex_placement = MB::Vertex_placement::CENTROID;
    else if(p == "optimized") x.vertex_placement = MB::Vertex_placement::OPTIMIZED;
    else throw py::value_error("vertex_placement: 'centroid' or 'optimized', not '" + p + "'");
  }
  if(o.contains("initial_region") && !o["initial_region"].is_none()) {
    const std::string r = o["initial_region"].cast<std::string>();
    if(r == "element_only") x.initial_region = MB::Initial_region::ELEMENT_ONLY;
    else if(r == "facet_neighbors") x.initial_region = MB::Initial_region::FACET_NEIGHBORS;
    else if(r == "facet_and_edge_neighbors") x.initial_region = MB::Initial_region::FACET_AND_EDGE_NEIGHBORS;
    else
      throw py::value_error("initial_region: 'element_only', 'facet_neighbors' or 'facet_and_edge_neighbors', not '" +
                            r + "'");
  }
  return x;
}

// Ctrl-C during a run (the GIL is released): every 0.1 s, a visitor call takes the GIL and runs
// Python's signal handlers; an exception they raise (KeyboardInterrupt) stops the run and is
// raised again when the function returns, with no result.
struct Interrupt_visitor : MB::Default_visitor
{
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;

  bool poll()
  {
    if(type != nullptr) return false;
    const auto now = std::chrono::steady_clock::now();
    if(now - last < std::chrono::milliseconds(100)) return true;
    last = now;
    py::gil_scoped_acquire acquire;
    if(PyErr_CheckSignals() == 0) return true;
    PyErr_Fetch(&type, &value, &traceback);
    return type == nullptr;
  }
  bool region_attempted(const MB::Region_info&) { return poll(); }
  bool region_accepted(const MB::Region_info&) { return poll(); }
  bool region_refused(const MB::Region_info&, MB::Refusal_reason) { return poll(); }
  bool pass_done(std::size_t, std::size_t) { return poll(); }

  // With the GIL held, after the run.
  void raise_if_interrupted()
  {
    if(type == nullptr) return;
    PyErr_Restore(type, value, traceback);
    type = value = traceback = nullptr;
    throw py::error_already_set();
  }
};

// The triangle measure that the option `measure` names, chosen at run time (one instantiation of
// each triangle optimizer serves the three).
struct Triangle_measure
{
  enum Kind { RADIUS_RATIO, MIN_ANGLE, MEAN_RATIO } kind = RADIUS_RATIO;

  template <class Point>
  double operator()(const Point& p, const Point& q, const Point& r) const
  {
    switch(kind) {
    case MIN_ANGLE: return MB::Triangle_minimum_angle()(p, q, r);
    case MEAN_RATIO: return MB::Triangle_mean_ratio()(p, q, r);
    default: return MB::Triangle_radius_ratio()(p, q, r);
    }
  }
};

Triangle_measure triangle_measure(const std::string& name)
{
  Triangle_measure m;
  if(name == "radius_ratio") m.kind = Triangle_measure::RADIUS_RATIO;
  else if(name == "min_angle") m.kind = Triangle_measure::MIN_ANGLE;
  else if(name == "mean_ratio") m.kind = Triangle_measure::MEAN_RATIO;
  else throw std::invalid_argument("measure: unknown triangle measure '" + name + "'");
  return m;
}

// The named parameters of the options.
template <class Measure>
auto named_parameters(const Options& o, const Measure& measure, MB::Backtracking_statistics* st,
                      Interrupt_visitor& visitor)
{
  return params::quality_measure(measure)
    .visitor(std::ref(visitor))
    .quality_threshold(o.quality_threshold)
    .final_quality_threshold(o.final_quality_threshold)
    .maximum_number_of_expansions(o.maximum_number_of_expansions)
    .number_of_iterations(o.number_of_iterations)
    .maximum_running_time(o.maximum_running_time)
    .vertex_placement(o.vertex_placement)
    .initial_region(o.initial_region)
    .do_requeue_new_elements(o.do_requeue_new_elements)
    .do_remesh_from_boundary_vertex(o.do_remesh_from_boundary_vertex)
    .do_expand_when_not_better(o.do_expand_when_not_better)
    .do_retry_other_initial_regions(o.do_retry_other_initial_regions)
    .do_relocate_vertices(o.do_relocate_vertices)
    .do_remove_edges(o.do_remove_edges)
    .do_remove_faces(o.do_remove_faces)
    .do_remove_vertices(o.do_remove_vertices)
    .statistics(st);
}

// ---------------------------------------------------------------------------------------------
// Tetrahedra
// ---------------------------------------------------------------------------------------------

typedef MIO::Medit_triangulation_3<K> Medit_tr;

template <class Measure>
CGAL::Mesh_optimization_return_code optimize_3(Medit_tr& mt, const Options& o, const Measure& measure,
                                               MB::Backtracking_statistics& st, Interrupt_visitor& visitor)
{
  return CGAL::backtrack_optimize_mesh_3(mt.triangulation(),
                                         named_parameters(o, measure, &st, visitor)
                                           .boundary_mode(o.boundary_mode)
                                           .boundary_tolerance(o.boundary_tolerance)
                                           .facet_is_constrained_map(mt.facet_is_constrained_map())
                                           .edge_is_constrained_map(mt.edge_is_constrained_map())
                                           .vertex_is_constrained_map(mt.vertex_is_constrained_map()));
}

py::dict optimize_tetrahedra(const Double_array& points, const Index_array& cells,
                             const std::optional<Index_array>& cell_references,
                             const std::optional<Index_array>& boundary_triangles,
                             const std::optional<Index_array>& triangle_references, const std::string& measure,
                             bool reorient, const py::dict& options)
{
  MIO::Medit_mesh mesh;
  mesh.name = "mesh";
  mesh.vertices = read_points(points, 3);
  mesh.vertex_references.assign(mesh.vertices.size(), 0);
  mesh.tetrahedra = read_elements<4>(cells, "cells", mesh.vertices.size());
  mesh.tetrahedron_references = read_references(cell_references, "cell_references", mesh.tetrahedra.size());
  if(boundary_triangles) {
    mesh.triangles = read_elements<3>(*boundary_triangles, "boundary_triangles", mesh.vertices.size());
    mesh.triangle_references = read_references(triangle_references, "triangle_references", mesh.triangles.size());
  } else if(triangle_references) {
    throw py::value_error("triangle_references without boundary_triangles");
  }
  const Options o = read_options(options);
  MIO::Medit_build_options bo;
  bo.reorient = reorient;
  // The target dihedral angles select Dihedral_angle_range_3 (its constructor refuses targets out
  // of range: ValueError), as the named parameters do.
  std::optional<double> target_min, target_max;
  if(options.contains("target_minimum_dihedral_angle") && !options["target_minimum_dihedral_angle"].is_none())
    target_min = options["target_minimum_dihedral_angle"].cast<double>();
  if(options.contains("target_maximum_dihedral_angle") && !options["target_maximum_dihedral_angle"].is_none())
    target_max = options["target_maximum_dihedral_angle"].cast<double>();
  std::optional<MB::Dihedral_angle_range_3> range;
  if(target_min || target_max) range.emplace(target_min.value_or(0.), target_max.value_or(180.));

  MB::Backtracking_statistics st;
  CGAL::Mesh_optimization_return_code code = CGAL::BOUND_REACHED;
  MIO::Medit_mesh out;
  std::size_t reoriented = 0, unused = 0;
  Interrupt_visitor visitor;
  {
    py::gil_scoped_release release;
    Medit_tr mt(mesh, bo);
    reoriented = mt.number_of_reoriented_tetrahedra();
    unused = mt.number_of_unused_vertices();
    if(range) code = optimize_3(mt, o, *range, st, visitor);
    else if(measure == "dihedral_alpha") code = optimize_3(mt, o, MB::Dihedral_and_radius_ratio_3(), st, visitor);
    else if(measure == "gamma") code = optimize_3(mt, o, MB::Normalized_gamma_3(), st, visitor);
#ifdef MESH_BACKTRACKING_PYTHON_ALL_MEASURES
    else if(measure == "alpha") code = optimize_3(mt, o, MB::Radius_ratio_3(), st, visitor);
    else if(measure == "dihedral") code = optimize_3(mt, o, MB::Minimum_dihedral_angle_3(), st, visitor);
    else if(measure == "mean_ratio") code = optimize_3(mt, o, MB::Mean_ratio_3(), st, visitor);
#endif
    else throw std::invalid_argument("measure: unknown measure '" + measure + "'");
    out = mt.to_medit();
  }
  visitor.raise_if_interrupted();
  py::dict d;
  d["points"] = points_array(out.vertices, 3);
  d["cells"] = elements_array(out.tetrahedra);
  d["cell_references"] = references_array(out.tetrahedron_references);
  d["boundary_triangles"] = elements_array(out.triangles);
  d["triangle_references"] = references_array(out.triangle_references);
  d["statistics"] = statistics_dict(st);
  d["result"] = MIO::return_code_name(code);
  d["number_of_reoriented_cells"] = reoriented;
  d["number_of_unused_points"] = unused;
  return d;
}

// ---------------------------------------------------------------------------------------------
// 2D: a constrained triangulation that holds exactly the input triangles, in the domain
// ---------------------------------------------------------------------------------------------

// The index of a vertex in the input; a vertex that the optimizer creates gets `none` (a plain
// std::size_t would be left uninitialized, and a vertex created in the memory of a removed one
// would look like it).
struct Input_index
{
  std::size_t i = none;
};
typedef CGAL::Triangulation_vertex_base_with_info_2<Input_index, K> Vb2;
typedef CGAL::Delaunay_mesh_face_base_2<K> Fb2;
typedef CGAL::Triangulation_data_structure_2<Vb2, Fb2> Tds2;
typedef CGAL::Constrained_triangulation_2<K, Tds2, CGAL::No_constraint_intersection_tag> CT;

struct Triple_hash
{
  std::size_t operator()(const std::array<std::size_t, 3>& t) const
  {
    return std::hash<std::size_t>()(t[0]) ^ (std::hash<std::size_t>()(t[1]) * 31) ^ (std::hash<std::size_t>()(t[2]) * 131);
  }
};
struct Pair_hash
{
  std::size_t operator()(const std::pair<std::size_t, std::size_t>& e) const
  {
    return std::hash<std::size_t>()(e.first) ^ (std::hash<std::size_t>()(e.second) * 131);
  }
};

std::array<std::size_t, 3> sorted(std::array<std::size_t, 3> t)
{
  std::sort(t.begin(), t.end());
  return t;
}

py::dict optimize_triangles_2(const std::vector<std::array<double, 3>>& p,
                              const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<int>& refs,
                              const Options& o, const Triangle_measure& measure)
{
  std::unordered_map<std::array<std::size_t, 3>, std::size_t, Triple_hash> input; // sorted -> triangle
  for(std::size_t t = 0; t < triangles.size(); ++t)
    if(!input.emplace(sorted(triangles[t]), t).second)
      throw py::value_error("triangles[" + std::to_string(t) + "] repeats triangles[" +
                            std::to_string(input[sorted(triangles[t])]) + "]");
  std::vector<char> used(p.size(), 0);
  for(std::size_t t = 0; t < triangles.size(); ++t) {
    for(std::size_t v : triangles[t]) used[v] = 1;
    auto q = [&](int k) { return K::Point_2(p[triangles[t][k]][0], p[triangles[t][k]][1]); };
    if(CGAL::orientation(q(0), q(1), q(2)) == CGAL::COLLINEAR)
      throw py::value_error("triangles[" + std::to_string(t) + "] is flat (its vertices are collinear)");
  }

  MB::Backtracking_statistics st;
  CGAL::Mesh_optimization_return_code code = CGAL::BOUND_REACHED;
  std::vector<std::array<double, 3>> out_points;
  std::vector<std::array<std::size_t, 3>> out_triangles;
  std::vector<int> out_refs;
  Interrupt_visitor visitor;
  {
    py::gil_scoped_release release;
    CT ct;
    std::vector<CT::Vertex_handle> vh(p.size());
    CT::Face_handle hint;
    for(std::size_t i = 0; i < p.size(); ++i) {
      if(!used[i]) continue;
      const std::size_t before = ct.number_of_vertices();
      const CT::Vertex_handle v = ct.insert(K::Point_2(p[i][0], p[i][1]), hint);
      if(ct.number_of_vertices() == before)
        throw std::invalid_argument("points[" + std::to_string(i) + "] and points[" + std::to_string(v->info().i) +
                                    "] are the same point");
      v->info().i = i;
      vh[i] = v;
      hint = v->face();
    }
    // Every edge of the input, as a constraint: the triangulation then holds the input triangles.
    std::unordered_set<std::pair<std::size_t, std::size_t>, Pair_hash> edges;
    for(const auto& t : triangles)
      for(int k = 0; k < 3; ++k) {
        std::size_t a = t[k], b = t[(k + 1) % 3];
        if(a > b) std::swap(a, b);
        if(edges.insert({a, b}).second) {
          try {
            ct.insert_constraint(vh[a], vh[b]);
          } catch(const CT::Intersection_of_constraints_exception&) {
            throw std::invalid_argument("the edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                        ") crosses another edge: the triangles overlap");
          }
        }
      }
    // The faces of the input are the domain.
    std::size_t found = 0;
    for(auto f : ct.all_face_handles()) {
      bool in = false;
      if(!ct.is_infinite(f)) {
        const auto it = input.find(sorted({f->vertex(0)->info().i, f->vertex(1)->info().i, f->vertex(2)->info().i}));
        in = it != input.end();
      }
      f->set_in_domain(in);
      if(in) ++found;
    }
    if(found != triangles.size())
      throw std::invalid_argument("the triangles are not a valid planar mesh: they overlap, or a vertex lies on an "
                                  "edge it is not a vertex of (" + std::to_string(triangles.size() - found) +
                                  " triangles not found in their triangulation)");
    // The constraints: the boundary of the domain and the edges between different references.
    // Each constrained edge remembers the reference of the domain face on its left.
    std::unordered_map<std::pair<std::size_t, std::size_t>, int, Pair_hash> left_reference;
    auto reference_of = [&](CT::Face_handle f) {
      return refs[input.at(sorted({f->vertex(0)->info().i, f->vertex(1)->info().i, f->vertex(2)->info().i}))];
    };
    for(auto f : ct.all_face_handles())
      for(int i = 0; i < 3; ++i) {
        const CT::Face_handle n = f->neighbor(i);
        const bool fi = f->is_in_domain(), ni = n->is_in_domain();
        bool c = fi != ni;
        if(fi && ni) c = reference_of(f) != reference_of(n);
        f->set_constraint(i, c);
        if(c && fi)
          left_reference[{f->vertex(CT::ccw(i))->info().i, f->vertex(CT::cw(i))->info().i}] = reference_of(f);
      }

    code = CGAL::backtrack_optimize_mesh_2(ct, named_parameters(o, measure, &st, visitor));

    // Output: the input vertices still in a domain face, in their order, then the new ones.
    // A vertex of the input (the optimizer's new vertices have an unset info).
    auto is_input = [&](CT::Vertex_handle v) { return v->info().i < p.size() && vh[v->info().i] == v; };
    std::vector<CT::Vertex_handle> fresh;
    std::vector<std::size_t> index_of_input(p.size(), none);
    std::unordered_map<const void*, std::size_t> index_of_fresh;
    std::vector<CT::Face_handle> faces;
    for(auto f : ct.finite_face_handles())
      if(f->is_in_domain()) faces.push_back(f);
    for(auto f : faces)
      for(int k = 0; k < 3; ++k) {
        const CT::Vertex_handle v = f->vertex(k);
        if(is_input(v)) index_of_input[v->info().i] = 0;
        else if(index_of_fresh.emplace(&*v, 0).second) fresh.push_back(v);
      }
    // (A relocated vertex keeps its handle: its current point is written.)
    for(std::size_t i = 0; i < p.size(); ++i)
      if(index_of_input[i] != none) {
        index_of_input[i] = out_points.size();
        out_points.push_back({vh[i]->point().x(), vh[i]->point().y(), 0.});
      }
    for(auto v : fresh) {
      index_of_fresh[&*v] = out_points.size();
      out_points.push_back({v->point().x(), v->point().y(), 0.});
    }
    auto index = [&](CT::Vertex_handle v) {
      return is_input(v) ? index_of_input[v->info().i] : index_of_fresh.at(&*v);
    };
    // References: from the constrained edges, then across the free edges.
    std::unordered_map<const void*, std::size_t> face_index;
    for(std::size_t t = 0; t < faces.size(); ++t) face_index[&*faces[t]] = t;
    std::vector<int> ref(faces.size(), 0);
    std::vector<char> known(faces.size(), 0);
    std::vector<std::size_t> stack;
    for(std::size_t t = 0; t < faces.size(); ++t)
      for(int i = 0; i < 3 && !known[t]; ++i)
        if(faces[t]->is_constrained(i)) {
          const CT::Vertex_handle a = faces[t]->vertex(CT::ccw(i)), b = faces[t]->vertex(CT::cw(i));
          if(!is_input(a) || !is_input(b)) continue;
          const auto it = left_reference.find({a->info().i, b->info().i});
          if(it != left_reference.end()) {
            ref[t] = it->second;
            known[t] = 1;
            stack.push_back(t);
          }
        }
    while(!stack.empty()) {
      const std::size_t t = stack.back();
      stack.pop_back();
      for(int i = 0; i < 3; ++i) {
        if(faces[t]->is_constrained(i)) continue;
        const auto it = face_index.find(&*faces[t]->neighbor(i));
        if(it == face_index.end() || known[it->second]) continue;
        known[it->second] = 1;
        ref[it->second] = ref[t];
        stack.push_back(it->second);
      }
    }
    for(std::size_t t = 0; t < faces.size(); ++t) {
      out_triangles.push_back({index(faces[t]->vertex(0)), index(faces[t]->vertex(1)), index(faces[t]->vertex(2))});
      out_refs.push_back(ref[t]);
    }
  }
  visitor.raise_if_interrupted();
  py::dict d;
  d["points"] = points_array(out_points, 2);
  d["triangles"] = elements_array(out_triangles);
  d["triangle_references"] = references_array(out_refs);
  d["statistics"] = statistics_dict(st);
  d["result"] = MIO::return_code_name(code);
  return d;
}

// ---------------------------------------------------------------------------------------------
// Surfaces
// ---------------------------------------------------------------------------------------------

typedef CGAL::Surface_mesh<K::Point_3> Surface;

py::dict optimize_surface(const std::vector<std::array<double, 3>>& p,
                          const std::vector<std::array<std::size_t, 3>>& triangles, const std::vector<int>& refs,
                          const Options& o, const Triangle_measure& measure)
{
  typedef Surface::Vertex_index V;
  typedef Surface::Face_index F;
  MB::Backtracking_statistics st;
  CGAL::Mesh_optimization_return_code code = CGAL::BOUND_REACHED;
  std::vector<std::array<double, 3>> out_points;
  std::vector<std::array<std::size_t, 3>> out_triangles;
  std::vector<int> out_refs;
  Interrupt_visitor visitor;
  {
    py::gil_scoped_release release;
    Surface sm;
    sm.set_recycle_garbage(false); // new elements come after the old ones
    std::vector<V> vh(p.size(), Surface::null_vertex());
    std::vector<std::size_t> input_of; // surface vertex index -> input index
    for(const auto& t : triangles)
      for(std::size_t v : t)
        if(vh[v] == Surface::null_vertex()) {
          vh[v] = sm.add_vertex(K::Point_3(p[v][0], p[v][1], p[v][2]));
          input_of.push_back(v);
        }
    auto patch = sm.add_property_map<F, int>("f:patch", 0).first;
    for(std::size_t t = 0; t < triangles.size(); ++t) {
      const F f = sm.add_face(vh[triangles[t][0]], vh[triangles[t][1]], vh[triangles[t][2]]);
      if(f == Surface::null_face())
        throw std::invalid_argument("triangles[" + std::to_string(t) +
                                    "] cannot be added: an edge in more than two triangles, triangles "
                                    "oriented inconsistently, or a non-manifold vertex");
      put(patch, f, refs[t]);
    }
    for(V v : sm.vertices())
      if(CGAL::Polygon_mesh_processing::is_non_manifold_vertex(v, sm))
        throw std::invalid_argument("points[" + std::to_string(input_of[v]) + "] is a non-manifold vertex");

    code = CGAL::backtrack_optimize_surface_mesh(sm, named_parameters(o, measure, &st, visitor)
                                                       .face_patch_map(patch));

    // The vertices in surface order: the input ones first (in the order of their first use),
    // then the new ones. Back to the input order:
    std::vector<std::size_t> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), none);
    std::vector<std::pair<std::size_t, V>> old_vertices;
    std::vector<V> fresh;
    for(V v : sm.vertices()) {
      if(static_cast<std::size_t>(v) < input_of.size()) old_vertices.push_back({input_of[v], v});
      else fresh.push_back(v);
    }
    std::sort(old_vertices.begin(), old_vertices.end());
    for(const auto& iv : old_vertices) {
      index[iv.second] = out_points.size();
      const K::Point_3& q = sm.point(iv.second); // moved if relocated
      out_points.push_back({q.x(), q.y(), q.z()});
    }
    for(V v : fresh) {
      index[v] = out_points.size();
      const K::Point_3& q = sm.point(v);
      out_points.push_back({q.x(), q.y(), q.z()});
    }
    for(F f : sm.faces()) {
      std::array<std::size_t, 3> t;
      int k = 0;
      for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm))
        if(k < 3) t[k++] = index[v];
      out_triangles.push_back(t);
      out_refs.push_back(get(patch, f));
    }
  }
  visitor.raise_if_interrupted();
  py::dict d;
  d["points"] = points_array(out_points, 3);
  d["triangles"] = elements_array(out_triangles);
  d["triangle_references"] = references_array(out_refs);
  d["statistics"] = statistics_dict(st);
  d["result"] = MIO::return_code_name(code);
  return d;
}

py::dict optimize_triangles(const Double_array& points, const Index_array& triangles,
                            const std::optional<Index_array>& triangle_references, const std::string& measure,
                            const py::dict& options)
{
  if(points.ndim() != 2 || (points.shape(1) != 2 && points.shape(1) != 3))
    throw py::value_error("points must have shape (n, 2) or (n, 3)");
  const std::size_t columns = static_cast<std::size_t>(points.shape(1));
  const auto p = read_points(points, columns);
  const auto t = read_elements<3>(triangles, "triangles", p.size());
  if(t.empty()) throw py::value_error("no triangles");
  const auto r = read_references(triangle_references, "triangle_references", t.size());
  const Options o = read_options(options);
  const Triangle_measure m = triangle_measure(measure);
  return columns == 2 ? optimize_triangles_2(p, t, r, o, m) : optimize_surface(p, t, r, o, m);
}

// ---------------------------------------------------------------------------------------------
// Quality report
// ---------------------------------------------------------------------------------------------

py::dict quality_report(const Double_array& points, const Index_array& cells,
                        const std::optional<Index_array>& cell_references)
{
  if(points.ndim() != 2 || (points.shape(1) != 2 && points.shape(1) != 3))
    throw py::value_error("points must have shape (n, 2) or (n, 3)");
  if(cells.ndim() != 2 || (cells.shape(1) != 3 && cells.shape(1) != 4))
    throw py::value_error("cells must have shape (m, 4) (tetrahedra) or (m, 3) (triangles)");
  const std::size_t columns = static_cast<std::size_t>(points.shape(1));
  const auto p = read_points(points, columns);
  if(cells.shape(1) == 4) {
    if(columns != 3) throw py::value_error("tetrahedra need points of shape (n, 3)");
    const auto c = read_elements<4>(cells, "cells", p.size());
    const auto r = read_references(cell_references, "cell_references", c.size());
    std::vector<std::array<K::Point_3, 4>> tets;
    tets.reserve(c.size());
    for(const auto& e : c) {
      std::array<K::Point_3, 4> t;
      for(int k = 0; k < 4; ++k) t[k] = K::Point_3(p[e[k]][0], p[e[k]][1], p[e[k]][2]);
      tets.push_back(t);
    }
    return report_dict(MB::compute_quality_report_tetrahedra(tets, r));
  }
  const auto c = read_elements<3>(cells, "cells", p.size());
  if(cell_references) (void)read_references(cell_references, "cell_references", c.size());
  if(columns == 2) {
    std::vector<std::array<K::Point_2, 3>> tris;
    for(const auto& e : c)
      tris.push_back({K::Point_2(p[e[0]][0], p[e[0]][1]), K::Point_2(p[e[1]][0], p[e[1]][1]),
                      K::Point_2(p[e[2]][0], p[e[2]][1])});
    return report_dict(MB::compute_quality_report_triangles(tris));
  }
  std::vector<std::array<K::Point_3, 3>> tris;
  for(const auto& e : c) {
    std::array<K::Point_3, 3> t;
    for(int k = 0; k < 3; ++k) t[k] = K::Point_3(p[e[k]][0], p[e[k]][1], p[e[k]][2]);
    tris.push_back(t);
  }
  return report_dict(MB::compute_quality_report_triangles(tris));
}

py::dict default_settings()
{
  typedef MB::Default_settings D;
  py::dict d;
  d["maximum_number_of_expansions_3"] = D::maximum_number_of_expansions_3;
  d["maximum_number_of_expansions_triangles"] = D::maximum_number_of_expansions_triangles;
  d["number_of_iterations"] = D::number_of_iterations;
  d["quality_threshold_dihedral_alpha"] = MB::Dihedral_and_radius_ratio_3::default_threshold();
  d["quality_threshold_gamma"] = MB::Normalized_gamma_3::default_threshold();
  d["quality_threshold_triangles"] = MB::default_triangle_quality_threshold();
  return d;
}

} // namespace

PYBIND11_MODULE(_core, m)
{
  m.doc() = "The compiled part of mesh_backtracking; use the functions of the package mesh_backtracking.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if(p) std::rethrow_exception(p);
    } catch(const MIO::Medit_error& e) {
      PyErr_SetString(PyExc_ValueError, ("invalid mesh: " + e.problem() +
                                         " (numbered from 1 in this message)" +
                                         (e.kind() == MIO::Medit_error::INVERTED ? "; reorient=True reorients them" : ""))
                                          .c_str());
    }
  });
  m.def("optimize_tetrahedra", &optimize_tetrahedra, py::arg("points"), py::arg("cells"),
        py::arg("cell_references"), py::arg("boundary_triangles"), py::arg("triangle_references"),
        py::arg("measure"), py::arg("reorient"), py::arg("options"));
  m.def("optimize_triangles", &optimize_triangles, py::arg("points"), py::arg("triangles"),
        py::arg("triangle_references"), py::arg("measure"), py::arg("options"));
  m.def("quality_report", &quality_report, py::arg("points"), py::arg("cells"), py::arg("cell_references"));
  m.def("default_settings", &default_settings);
#ifdef MESH_BACKTRACKING_PYTHON_ALL_MEASURES
  m.attr("measures") = py::make_tuple("dihedral_alpha", "gamma", "alpha", "dihedral", "mean_ratio");
#else
  m.attr("measures") = py::make_tuple("dihedral_alpha", "gamma");
#endif
}
