// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

// Reference values of the element quality measures for the tests, computed with CGAL's own
// constructions (volume, squared area, circumcenter, approximate angles) and not with the
// formulas of <CGAL/Mesh_backtracking/quality_measures.h>. `Point_3` is the point type of a
// CGAL kernel.

#ifndef CGAL_MESH_BACKTRACKING_TEST_REFERENCE_QUALITY_H
#define CGAL_MESH_BACKTRACKING_TEST_REFERENCE_QUALITY_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace reference {

template <class Point_3>
using Tet = std::array<Point_3, 4>;

template <class Point_3>
double volume(const Tet<Point_3>& t)
{
  return CGAL::to_double(CGAL::volume(t[0], t[1], t[2], t[3]));
}

template <class Point_3>
double sum_squared_edges(const Tet<Point_3>& t)
{
  double s = 0.;
  for(int i = 0; i < 4; ++i)
    for(int j = i + 1; j < 4; ++j)
      s += CGAL::to_double(CGAL::squared_distance(t[i], t[j]));
  return s;
}

// 6*sqrt(2)*V / S_rms^3
template <class Point_3>
double gamma(const Tet<Point_3>& t)
{
  const double srms = std::sqrt(sum_squared_edges(t) / 6.);
  return 6. * std::sqrt(2.) * volume(t) / (srms * srms * srms);
}

// 3 * inradius / circumradius, signed by the orientation
template <class Point_3>
double alpha(const Tet<Point_3>& t)
{
  const double v = volume(t);
  const int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  double area = 0.;
  for(const auto& f : faces)
    area += std::sqrt(CGAL::to_double(CGAL::squared_area(t[f[0]], t[f[1]], t[f[2]])));
  const double inradius = 3. * std::abs(v) / area;
  const Point_3 c = CGAL::circumcenter(t[0], t[1], t[2], t[3]);
  const double circumradius = std::sqrt(CGAL::to_double(CGAL::squared_distance(c, t[0])));
  return (v > 0 ? 1. : -1.) * 3. * inradius / circumradius;
}

// smallest and largest unsigned dihedral angle, in degrees
template <class Point_3>
void dihedral_angles(const Tet<Point_3>& t, double& min_angle, double& max_angle)
{
  const int edges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                           {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  min_angle = 180.;
  max_angle = 0.;
  for(const auto& e : edges) {
    const double a = std::abs(CGAL::to_double(
      CGAL::approximate_dihedral_angle(t[e[0]], t[e[1]], t[e[2]], t[e[3]])));
    min_angle = (std::min)(min_angle, a);
    max_angle = (std::max)(max_angle, a);
  }
}

// smallest dihedral angle over that of the regular tetrahedron, signed by the orientation
template <class Point_3>
double min_dihedral_normalized(const Tet<Point_3>& t)
{
  double mn, mx;
  dihedral_angles(t, mn, mx);
  return (volume(t) > 0 ? 1. : -1.) * mn / (std::acos(1. / 3.) * 180. / CGAL_PI);
}

// 12 (3V)^(2/3) / sum of squared edge lengths, signed by the orientation
template <class Point_3>
double mean_ratio(const Tet<Point_3>& t)
{
  const double v = volume(t);
  return (v > 0 ? 1. : -1.) * 12. * std::pow(3. * std::abs(v), 2. / 3.) / sum_squared_edges(t);
}

template <class Point_3>
double triangle_area(const Point_3& p, const Point_3& q, const Point_3& r)
{
  return std::sqrt(CGAL::to_double(CGAL::squared_area(p, q, r)));
}

// 2 r / R, with r = area / half perimeter and R from CGAL::circumcenter
template <class Point_3>
double triangle_radius_ratio(const Point_3& p, const Point_3& q, const Point_3& r)
{
  const double a = std::sqrt(CGAL::to_double(CGAL::squared_distance(q, r)));
  const double b = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, r)));
  const double c = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
  const double inradius = triangle_area(p, q, r) / (0.5 * (a + b + c));
  const double circumradius =
    std::sqrt(CGAL::to_double(CGAL::squared_distance(CGAL::circumcenter(p, q, r), p)));
  return 2. * inradius / circumradius;
}

// smallest and largest angle, in degrees
template <class Point_3>
void triangle_angles(const Point_3& p, const Point_3& q, const Point_3& r, double& mn, double& mx)
{
  const double a[3] = {CGAL::to_double(CGAL::approximate_angle(q, p, r)),
                       CGAL::to_double(CGAL::approximate_angle(p, q, r)),
                       CGAL::to_double(CGAL::approximate_angle(p, r, q))};
  mn = (std::min)({a[0], a[1], a[2]});
  mx = (std::max)({a[0], a[1], a[2]});
}

// 4 sqrt(3) area / sum of squared edge lengths
template <class Point_3>
double triangle_mean_ratio(const Point_3& p, const Point_3& q, const Point_3& r)
{
  const double l2 = CGAL::to_double(CGAL::squared_distance(p, q) + CGAL::squared_distance(q, r) +
                                    CGAL::squared_distance(p, r));
  return 4. * std::sqrt(3.) * triangle_area(p, q, r) / l2;
}

} // namespace reference

#endif // CGAL_MESH_BACKTRACKING_TEST_REFERENCE_QUALITY_H
