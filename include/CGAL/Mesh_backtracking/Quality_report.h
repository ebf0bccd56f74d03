// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_QUALITY_REPORT_H
#define CGAL_MESH_BACKTRACKING_QUALITY_REPORT_H

#include <CGAL/Mesh_backtracking/quality_measures.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {

/*!
\ingroup PkgMeshBacktrackingQuality

The kind of the elements described by a `Quality_report`.
*/
enum class Element_kind
{
  TETRAHEDRA, ///< the report describes tetrahedra (volume meshes)
  TRIANGLES   ///< the report describes triangles (surface or planar meshes)
};

/*!
\ingroup PkgMeshBacktrackingQuality

Options of the functions that compute a `Quality_report`.
*/
struct Quality_report_options
{
  /// The report counts the elements whose radius ratio (`Radius_ratio_3` for tetrahedra,
  /// `Triangle_radius_ratio` for triangles) is strictly below each of these values.
  std::vector<double> alpha_thresholds = {0.1};

  /// The report counts the elements whose minimum angle in degrees (the dihedral angle for
  /// tetrahedra, the planar angle for triangles) is strictly below each of these values.
  /// Inverted and flat elements are counted below every threshold.
  std::vector<double> angle_thresholds = {5., 10., 15., 20.};
};

/*!
\ingroup PkgMeshBacktrackingQuality

The minimum, average and maximum of one quality measure over the elements of a
`Quality_report`. All three are 0 when the report has no element.
*/
struct Quality_measure_statistics
{
  /// The key of the measure, as written in CSV and JSON output, e.g. `"radius_ratio"`.
  std::string name;
  /// A human-readable name, e.g. `"radius ratio (alpha)"`.
  std::string label;
  double min = 0.; ///< smallest value
  double avg = 0.; ///< arithmetic mean
  double max = 0.; ///< largest value
};

/*!
\ingroup PkgMeshBacktrackingQuality

The number of elements of a `Quality_report` whose value is strictly below `threshold`.
*/
struct Threshold_count
{
  double threshold = 0.;   ///< the threshold
  std::size_t count = 0;   ///< the number of elements strictly below `threshold`
};

/*!
\ingroup PkgMeshBacktrackingQuality

A summary of the shape quality of the elements of a mesh: the tetrahedra of a 3D mesh or the
triangles of a surface mesh.

A report holds, for the set of elements it was computed on:
- the number of elements;
- the minimum, average and maximum of each quality measure: for tetrahedra
  `Normalized_gamma_3` (`"normalized_gamma"`), `Radius_ratio_3` (`"radius_ratio"`),
  `Minimum_dihedral_angle_3` (`"minimum_dihedral_angle"`, the angle divided by that of the
  regular tetrahedron) and `Mean_ratio_3` (`"mean_ratio"`); for triangles
  `Triangle_radius_ratio` (`"radius_ratio"`), `Triangle_minimum_angle` (`"minimum_angle"`,
  the angle divided by 60 degrees) and `Triangle_mean_ratio` (`"mean_ratio"`).
  Each measure is 1 for the regular element, 0 for a flat one, negative for an inverted one;
- the smallest and largest angle in degrees: dihedral angles for tetrahedra, planar angles for
  triangles (unsigned angles, whatever the orientation of the element);
- the number of inverted elements (negative orientation, or clockwise triangles given by 2D
  points) and of flat elements (zero volume or area, that is, a radius ratio of 0);
- the number of elements below each threshold of `Quality_report_options`;
- a histogram of the radius ratio in 10 bins of width 0.1: bin `i` holds the values of
  `[i/10, (i+1)/10)`; the values `<= 0` go into bin 0 and the value 1 into bin 9;
- the total signed volume (area for triangles) of the elements of each subdomain index.

Reports are computed by `compute_quality_report()`,
`compute_quality_report_triangulation_3()`, `compute_quality_report_face_graph()`,
`compute_quality_report_tetrahedra()` and `compute_quality_report_triangles()`. They are
written as a table, as CSV or as JSON, and compared side by side (for example before and after
an optimization), by the functions of `<CGAL/Mesh_backtracking/IO/report_output.h>`:
`IO::print_quality_report()`, `IO::write_quality_report_csv()`,
`IO::write_quality_report_json()` and `IO::print_side_by_side()`.
*/
struct Quality_report
{
  /// The number of bins of `alpha_histogram`.
  static constexpr std::size_t number_of_histogram_bins = 10;

  /// The kind of the elements.
  Element_kind element_kind = Element_kind::TETRAHEDRA;
  /// The number of elements.
  std::size_t number_of_elements = 0;
  /// The statistics of each quality measure, in the order given in the class description.
  std::vector<Quality_measure_statistics> measures;
  /// The smallest angle of all elements, in degrees (0 when there is no element).
  double min_angle = 0.;
  /// The largest angle of all elements, in degrees (0 when there is no element).
  double max_angle = 0.;
  /// The number of inverted elements (negative orientation; clockwise 2D triangles).
  std::size_t number_of_inverted = 0;
  /// The number of flat elements (zero volume or area: radius ratio 0).
  std::size_t number_of_flat = 0;
  /// For each threshold of `Quality_report_options::alpha_thresholds`, the number of elements
  /// whose radius ratio is strictly below it.
  std::vector<Threshold_count> alpha_below;
  /// For each threshold of `Quality_report_options::angle_thresholds`, the number of elements
  /// whose minimum angle (degrees) is strictly below it, inverted and flat elements included.
  std::vector<Threshold_count> angle_below;
  /// The histogram of the radius ratio; the counts add up to `number_of_elements`.
  std::array<std::size_t, number_of_histogram_bins> alpha_histogram{};
  /// The sum of the signed volumes (areas for triangles) of the elements, per subdomain index.
  std::map<int, double> volume_per_subdomain;

  /// \name Access
  /// @{

  /// `"tetrahedra"` or `"triangles"`.
  std::string element_name() const
  {
    return element_kind == Element_kind::TETRAHEDRA ? "tetrahedra" : "triangles";
  }

  /// The statistics of the measure of key `name`, or `nullptr` if the report has none.
  const Quality_measure_statistics* find_measure(const std::string& name) const
  {
    for(const Quality_measure_statistics& m : measures)
      if(m.name == name)
        return &m;
    return nullptr;
  }

  /// The statistics of the measure of key `name`; throws `std::out_of_range` if there is none.
  const Quality_measure_statistics& measure(const std::string& name) const
  {
    const Quality_measure_statistics* m = find_measure(name);
    if(m == nullptr)
      throw std::out_of_range("Quality_report: no measure named '" + name + "'");
    return *m;
  }

  /// The sum of `volume_per_subdomain`: the total signed volume (area for triangles).
  double total_volume() const
  {
    double v = 0.;
    for(const auto& p : volume_per_subdomain)
      v += p.second;
    return v;
  }

  /// The interval of bin `i` of `alpha_histogram`, as text, e.g. `"[0.3, 0.4)"`.
  static std::string histogram_bin_label(std::size_t i)
  {
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << "[" << double(i) / number_of_histogram_bins
       << ", " << double(i + 1) / number_of_histogram_bins
       << (i + 1 == number_of_histogram_bins ? "]" : ")");
    return os.str();
  }

  /// The bin of `alpha_histogram` that holds the radius ratio `alpha`.
  static std::size_t histogram_bin(double alpha)
  {
    if(!(alpha > 0.)) // also catches NaN
      return 0;
    const double b = std::floor(alpha * double(number_of_histogram_bins));
    if(b >= double(number_of_histogram_bins - 1))
      return number_of_histogram_bins - 1;
    return static_cast<std::size_t>(b);
  }

  /// @}
};

namespace internal {

// Accumulates the figures of a `Quality_report`, one element at a time.
class Quality_report_builder
{
public:
  Quality_report_builder(Element_kind kind, const Quality_report_options& options)
  {
    m_report.element_kind = kind;
    if(kind == Element_kind::TETRAHEDRA) {
      add_measure("normalized_gamma", "normalized gamma");
      add_measure("radius_ratio", "radius ratio (alpha)");
      add_measure("minimum_dihedral_angle", "min dihedral angle / 70.53");
      add_measure("mean_ratio", "mean ratio");
    } else {
      add_measure("radius_ratio", "radius ratio (alpha)");
      add_measure("minimum_angle", "min angle / 60");
      add_measure("mean_ratio", "mean ratio");
    }
    for(double t : options.alpha_thresholds)
      m_report.alpha_below.push_back(Threshold_count{t, 0});
    for(double t : options.angle_thresholds)
      m_report.angle_below.push_back(Threshold_count{t, 0});
    m_sums.assign(m_report.measures.size(), 0.);
  }

  template <class Point_3>
  void add_tetrahedron(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s,
                       int subdomain_index)
  {
    CGAL_precondition(m_report.element_kind == Element_kind::TETRAHEDRA);
    const double values[4] = {Normalized_gamma_3()(p, q, r, s), Radius_ratio_3()(p, q, r, s),
                              Minimum_dihedral_angle_3()(p, q, r, s), Mean_ratio_3()(p, q, r, s)};
    const double volume = signed_volume(to_vec3(p), to_vec3(q), to_vec3(r), to_vec3(s));
    add_element(values, values[1], Minimum_dihedral_angle_3::degrees(p, q, r, s),
                maximum_dihedral_angle_degrees(p, q, r, s), volume, subdomain_index);
  }

  template <class Point>
  void add_triangle(const Point& p, const Point& q, const Point& r, int subdomain_index)
  {
    CGAL_precondition(m_report.element_kind == Element_kind::TRIANGLES);
    const double values[3] = {Triangle_radius_ratio()(p, q, r), Triangle_minimum_angle()(p, q, r),
                              Triangle_mean_ratio()(p, q, r)};
    add_element(values, values[0], Triangle_minimum_angle::degrees(p, q, r),
                triangle_maximum_angle_degrees(p, q, r), triangle_area(p, q, r), subdomain_index);
  }

  Quality_report finish() const
  {
    Quality_report report = m_report;
    if(report.number_of_elements > 0)
      for(std::size_t i = 0; i < report.measures.size(); ++i)
        report.measures[i].avg = m_sums[i] / double(report.number_of_elements);
    return report;
  }

private:
  void add_measure(const char* name, const char* label)
  {
    Quality_measure_statistics m;
    m.name = name;
    m.label = label;
    m_report.measures.push_back(m);
  }

  void add_element(const double* values, double alpha, double min_angle, double max_angle,
                   double volume, int subdomain_index)
  {
    Quality_report& r = m_report;
    const bool first = (r.number_of_elements == 0);
    ++r.number_of_elements;
    for(std::size_t i = 0; i < r.measures.size(); ++i) {
      Quality_measure_statistics& m = r.measures[i];
      m.min = first ? values[i] : (std::min)(m.min, values[i]);
      m.max = first ? values[i] : (std::max)(m.max, values[i]);
      m_sums[i] += values[i];
    }
    r.min_angle = first ? min_angle : (std::min)(r.min_angle, min_angle);
    r.max_angle = first ? max_angle : (std::max)(r.max_angle, max_angle);

    // The sign of the radius ratio is the orientation, computed on scaled points, so that it
    // does not suffer from the underflow of the volume of a tiny element.
    const bool inverted = alpha < 0.;
    const bool flat = (alpha == 0.);
    if(inverted) ++r.number_of_inverted;
    if(flat) ++r.number_of_flat;

    for(Threshold_count& t : r.alpha_below)
      if(alpha < t.threshold) ++t.count;
    for(Threshold_count& t : r.angle_below)
      if(inverted || flat || min_angle < t.threshold) ++t.count;

    ++r.alpha_histogram[Quality_report::histogram_bin(alpha)];
    r.volume_per_subdomain[subdomain_index] += volume;
  }

  Quality_report m_report;
  std::vector<double> m_sums;
};

} // namespace internal

// ---------------------------------------------------------------------------------------------
// Computing reports
// ---------------------------------------------------------------------------------------------

/*!
\ingroup PkgMeshBacktrackingQuality

computes the quality report of the cells of a 3D mesh complex, that is, of the cells
`c3t3.cells_in_complex_begin()` to `c3t3.cells_in_complex_end()`. The volumes are summed per
`c3t3.subdomain_index(c)`.

@tparam C3T3 a model of `MeshComplex_3InTriangulation_3`, e.g. a
        `CGAL::Mesh_complex_3_in_triangulation_3` built by `CGAL::make_mesh_3()`, whose
        `Subdomain_index` converts to `int`. The points of its triangulation (weighted points for
        Mesh_3) are turned into bare points by the `Construct_point_3` functor of its
        geometric traits.
@param c3t3 the mesh
@param options the thresholds of the report

\sa `compute_quality_report_triangulation_3()`
*/
template <class C3T3>
Quality_report compute_quality_report(const C3T3& c3t3,
                                      const Quality_report_options& options = Quality_report_options())
{
  const auto& tr = c3t3.triangulation();
  const auto cp = tr.geom_traits().construct_point_3_object();
  internal::Quality_report_builder builder(Element_kind::TETRAHEDRA, options);
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    builder.add_tetrahedron(cp(c->vertex(0)->point()), cp(c->vertex(1)->point()),
                            cp(c->vertex(2)->point()), cp(c->vertex(3)->point()),
                            static_cast<int>(c3t3.subdomain_index(c)));
  return builder.finish();
}

/*!
\ingroup PkgMeshBacktrackingQuality

computes the quality report of the finite cells of a triangulation whose subdomain index,
`c->subdomain_index()`, is not 0 (0 stands for the outside), as in
`CGAL::tetrahedral_isotropic_remeshing()`.

@tparam Triangulation a `CGAL::Triangulation_3` whose cell base is a model of
        `RemeshingCellBase_3` (for example `CGAL::Tetrahedral_remeshing::Remeshing_cell_base_3`,
        or the triangulation returned by `CGAL::convert_to_triangulation_3()`), whose
        `Subdomain_index` converts to `int`. Points, bare or weighted, are turned into bare points
        by the `Construct_point_3` functor of its geometric traits.
@param tr the triangulation
@param options the thresholds of the report

\sa `compute_quality_report()`
*/
template <class Triangulation>
Quality_report
compute_quality_report_triangulation_3(const Triangulation& tr,
                                       const Quality_report_options& options = Quality_report_options())
{
  const auto cp = tr.geom_traits().construct_point_3_object();
  internal::Quality_report_builder builder(Element_kind::TETRAHEDRA, options);
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    const int subdomain = static_cast<int>(c->subdomain_index());
    if(subdomain == 0)
      continue;
    builder.add_tetrahedron(cp(c->vertex(0)->point()), cp(c->vertex(1)->point()),
                            cp(c->vertex(2)->point()), cp(c->vertex(3)->point()), subdomain);
  }
  return builder.finish();
}

/*!
\ingroup PkgMeshBacktrackingQuality

computes the quality report of the faces of a triangle mesh, with the points of the vertex
point map `vpm`. All the area is given to subdomain 1.

@tparam TriangleMesh a model of `FaceListGraph`, e.g. `CGAL::Surface_mesh` or
        `CGAL::Polyhedron_3`
@tparam VertexPointMap a model of `ReadablePropertyMap` whose key type is
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and whose value type is a 3D
        (or 2D) point type
@param tm the mesh
@param vpm the vertex point map
@param options the thresholds of the report
@pre every face of `tm` is a triangle (`CGAL::is_triangle_mesh(tm)`)
*/
template <class TriangleMesh, class VertexPointMap>
Quality_report compute_quality_report_face_graph(const TriangleMesh& tm, const VertexPointMap& vpm,
                                                 const Quality_report_options& options)
{
  internal::Quality_report_builder builder(Element_kind::TRIANGLES, options);
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    CGAL_precondition(CGAL::is_triangle(h, tm));
    builder.add_triangle(get(vpm, source(h, tm)), get(vpm, target(h, tm)),
                         get(vpm, target(next(h, tm), tm)), 1);
  }
  return builder.finish();
}

/*!
\ingroup PkgMeshBacktrackingQuality

computes the quality report of the faces of a triangle mesh, with the points of its internal
vertex point map, `get(CGAL::vertex_point, tm)`. All the area is given to subdomain 1.

@tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map, e.g.
        `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`
@param tm the mesh
@param options the thresholds of the report
@pre every face of `tm` is a triangle (`CGAL::is_triangle_mesh(tm)`)
*/
template <class TriangleMesh>
Quality_report
compute_quality_report_face_graph(const TriangleMesh& tm,
                                  const Quality_report_options& options = Quality_report_options())
{
  return compute_quality_report_face_graph(tm, get(CGAL::vertex_point, tm), options);
}

/*!
\ingroup PkgMeshBacktrackingQuality

computes the quality report of a range of tetrahedra, each given by its four points, with the
subdomain index of each tetrahedron.

@tparam TetrahedronRange a range whose value type `T` gives its points with `t[0]` to `t[3]`,
        e.g. `std::vector<std::array<Point_3, 4> >`
@tparam SubdomainIndexRange a range of values that convert to `int`
@param tetrahedra the tetrahedra (positively oriented ones have positive measures)
@param subdomain_indices the subdomain index of each tetrahedron
@param options the thresholds of the report
@pre `subdomain_indices` has as many elements as `tetrahedra`
*/
template <class TetrahedronRange, class SubdomainIndexRange>
Quality_report
compute_quality_report_tetrahedra(const TetrahedronRange& tetrahedra,
                                  const SubdomainIndexRange& subdomain_indices,
                                  const Quality_report_options& options = Quality_report_options()
#ifndef DOXYGEN_RUNNING
                                  , std::enable_if_t<!std::is_convertible<SubdomainIndexRange,
                                                       Quality_report_options>::value>* = nullptr
#endif
                                  )
{
  internal::Quality_report_builder builder(Element_kind::TETRAHEDRA, options);
  auto id = std::begin(subdomain_indices);
  const auto id_end = std::end(subdomain_indices);
  for(const auto& t : tetrahedra) {
    CGAL_precondition(id != id_end);
    if(id == id_end)
      throw std::invalid_argument("compute_quality_report_tetrahedra: too few subdomain indices");
    builder.add_tetrahedron(t[0], t[1], t[2], t[3], static_cast<int>(*id));
    ++id;
  }
  CGAL_precondition(id == id_end);
  return builder.finish();
}

/*!
\ingroup PkgMeshBacktrackingQuality

computes the quality report of a range of tetrahedra, each given by its four points; all the
volume is given to subdomain 1.

@tparam TetrahedronRange a range whose value type `T` gives its points with `t[0]` to `t[3]`,
        e.g. `std::vector<std::array<Point_3, 4> >`
@param tetrahedra the tetrahedra (positively oriented ones have positive measures)
@param options the thresholds of the report
*/
template <class TetrahedronRange>
Quality_report
compute_quality_report_tetrahedra(const TetrahedronRange& tetrahedra,
                                  const Quality_report_options& options = Quality_report_options())
{
  internal::Quality_report_builder builder(Element_kind::TETRAHEDRA, options);
  for(const auto& t : tetrahedra)
    builder.add_tetrahedron(t[0], t[1], t[2], t[3], 1);
  return builder.finish();
}

/*!
\ingroup PkgMeshBacktrackingQuality

computes the quality report of a range of triangles, each given by its three points; all the
area is given to subdomain 1. With 2D points, clockwise triangles count as inverted.

@tparam TriangleRange a range whose value type `T` gives its points with `t[0]` to `t[2]`,
        e.g. `std::vector<std::array<Point_3, 3> >` or `std::vector<std::array<Point_2, 3> >`
@param triangles the triangles
@param options the thresholds of the report
*/
template <class TriangleRange>
Quality_report
compute_quality_report_triangles(const TriangleRange& triangles,
                                 const Quality_report_options& options = Quality_report_options())
{
  internal::Quality_report_builder builder(Element_kind::TRIANGLES, options);
  for(const auto& t : triangles)
    builder.add_triangle(t[0], t[1], t[2], 1);
  return builder.finish();
}

} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_QUALITY_REPORT_H
