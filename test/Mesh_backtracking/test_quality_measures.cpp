// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

// Tests of the element quality measures of <CGAL/Mesh_backtracking/quality_measures.h>.
// The reference values are computed here with CGAL's own constructions (volume, squared area,
// circumsphere, approximate dihedral angles), not with the formulas of the header.
// Usage: test_quality_measures [seed]

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Random.h>

#include <reference_quality.h>
#include <test_check.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_3 Point_3;
typedef K::Point_2 Point_2;
typedef K::Vector_3 Vector_3;
typedef std::array<Point_3, 4> Tet;

namespace MB = CGAL::Mesh_backtracking;

// Independent reference values, with CGAL constructions (see reference_quality.h)
double ref_volume(const Tet& t) { return reference::volume(t); }
double ref_sum_squared_edges(const Tet& t) { return reference::sum_squared_edges(t); }
double ref_gamma(const Tet& t) { return reference::gamma(t); }
double ref_alpha(const Tet& t) { return reference::alpha(t); }
double ref_min_dihedral_normalized(const Tet& t) { return reference::min_dihedral_normalized(t); }
double ref_mean_ratio(const Tet& t) { return reference::mean_ratio(t); }
void ref_dihedral_angles(const Tet& t, double& mn, double& mx) { reference::dihedral_angles(t, mn, mx); }

// ------------------------------------------------------------------------------------------------
// The measures under test
// ------------------------------------------------------------------------------------------------

struct Tet_measure
{
  std::string name;
  std::function<double(const Tet&)> value;
};

std::vector<Tet_measure> tet_measures()
{
  return {
    {"normalized gamma", [](const Tet& t) { return MB::Normalized_gamma_3()(t[0], t[1], t[2], t[3]); }},
    {"radius ratio", [](const Tet& t) { return MB::Radius_ratio_3()(t[0], t[1], t[2], t[3]); }},
    {"min dihedral", [](const Tet& t) { return MB::Minimum_dihedral_angle_3()(t[0], t[1], t[2], t[3]); }},
    {"mean ratio", [](const Tet& t) { return MB::Mean_ratio_3()(t[0], t[1], t[2], t[3]); }}};
}

struct Triangle_measure
{
  std::string name;
  std::function<double(const Point_3&, const Point_3&, const Point_3&)> value;
};

std::vector<Triangle_measure> triangle_measures()
{
  return {{"triangle radius ratio",
           [](const Point_3& p, const Point_3& q, const Point_3& r) { return MB::Triangle_radius_ratio()(p, q, r); }},
          {"triangle min angle",
           [](const Point_3& p, const Point_3& q, const Point_3& r) { return MB::Triangle_minimum_angle()(p, q, r); }},
          {"triangle mean ratio",
           [](const Point_3& p, const Point_3& q, const Point_3& r) { return MB::Triangle_mean_ratio()(p, q, r); }}};
}

Tet positive(const Tet& t)
{
  if(CGAL::orientation(t[0], t[1], t[2], t[3]) == CGAL::NEGATIVE)
    return Tet{t[1], t[0], t[2], t[3]};
  return t;
}

Tet regular_tetrahedron()
{
  const double h = std::sqrt(2.) / 2.;
  return positive(Tet{Point_3(1, 0, -h), Point_3(-1, 0, -h), Point_3(0, 1, h), Point_3(0, -1, h)});
}

Tet right_corner_tetrahedron()
{
  return Tet{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1)};
}

Tet scaled(const Tet& t, double s)
{
  Tet r;
  for(int i = 0; i < 4; ++i)
    r[i] = Point_3(s * t[i].x(), s * t[i].y(), s * t[i].z());
  return r;
}

Tet translated(const Tet& t, const Vector_3& v)
{
  Tet r;
  for(int i = 0; i < 4; ++i)
    r[i] = t[i] + v;
  return r;
}

// A random rotation (from a random unit quaternion), a uniform scale and a translation.
struct Similarity
{
  double m[3][3];
  double scale;
  Vector_3 translation;

  explicit Similarity(CGAL::Random& rng)
  {
    double q[4], n2 = 0.;
    do {
      n2 = 0.;
      for(double& c : q) {
        c = rng.get_double(-1., 1.);
        n2 += c * c;
      }
    } while(n2 < 1e-3 || n2 > 1.);
    const double n = std::sqrt(n2);
    const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        m[i][j] = r[i][j];
    scale = std::pow(10., rng.get_double(-3., 3.));
    translation = Vector_3(rng.get_double(-10., 10.), rng.get_double(-10., 10.),
                           rng.get_double(-10., 10.));
  }

  Point_3 operator()(const Point_3& p) const
  {
    const double c[3] = {p.x(), p.y(), p.z()};
    double o[3];
    for(int i = 0; i < 3; ++i)
      o[i] = scale * (m[i][0] * c[0] + m[i][1] * c[1] + m[i][2] * c[2]);
    return Point_3(o[0], o[1], o[2]) + translation * scale;
  }

  Tet operator()(const Tet& t) const { return Tet{(*this)(t[0]), (*this)(t[1]), (*this)(t[2]), (*this)(t[3])}; }
};

Tet random_tetrahedron(CGAL::Random& rng)
{
  Tet t;
  for(Point_3& p : t)
    p = Point_3(rng.get_double(), rng.get_double(), rng.get_double());
  return t;
}

bool all_finite_in_unit_range(double v) { return std::isfinite(v) && v >= -1. && v <= 1.; }

// ------------------------------------------------------------------------------------------------

void test_regular_elements()
{
  std::cout << "regular tetrahedron and equilateral triangle" << std::endl;
  for(double s : {1., 1e-3, 1e3}) {
    const Tet t = scaled(regular_tetrahedron(), s);
    for(const Tet_measure& m : tet_measures())
      MB_CHECK_MSG(std::abs(m.value(t) - 1.) < 1e-12, m.name << " = " << m.value(t));
    MB_CHECK_CLOSE(MB::Minimum_dihedral_angle_3::degrees(t[0], t[1], t[2], t[3]),
                   MB::regular_tetrahedron_dihedral_angle, 1e-9);
    MB_CHECK_CLOSE(MB::maximum_dihedral_angle_degrees(t[0], t[1], t[2], t[3]),
                   MB::regular_tetrahedron_dihedral_angle, 1e-9);
  }
  MB_CHECK_CLOSE(MB::regular_tetrahedron_dihedral_angle, std::acos(1. / 3.) * 180. / CGAL_PI, 1e-12);

  const Point_3 a(0, 0, 0), b(2, 0, 0), c(1, std::sqrt(3.), 0);
  for(const Triangle_measure& m : triangle_measures())
    MB_CHECK_MSG(std::abs(m.value(a, b, c) - 1.) < 1e-12, m.name << " = " << m.value(a, b, c));
  MB_CHECK_CLOSE(MB::Triangle_minimum_angle::degrees(a, b, c), 60., 1e-9);
  MB_CHECK_CLOSE(MB::triangle_maximum_angle_degrees(a, b, c), 60., 1e-9);

  // 2D points: counter-clockwise = 1, clockwise = -1
  const Point_2 a2(0, 0), b2(2, 0), c2(1, std::sqrt(3.));
  MB_CHECK_CLOSE(MB::Triangle_radius_ratio()(a2, b2, c2), 1., 1e-12);
  MB_CHECK_CLOSE(MB::Triangle_minimum_angle()(a2, b2, c2), 1., 1e-12);
  MB_CHECK_CLOSE(MB::Triangle_mean_ratio()(a2, b2, c2), 1., 1e-12);
  MB_CHECK_CLOSE(MB::Triangle_radius_ratio()(b2, a2, c2), -1., 1e-12);
  MB_CHECK_CLOSE(MB::Triangle_minimum_angle()(b2, a2, c2), -1., 1e-12);
  MB_CHECK_CLOSE(MB::Triangle_mean_ratio()(b2, a2, c2), -1., 1e-12);
}

void test_right_corner_tetrahedron()
{
  std::cout << "right-corner tetrahedron against CGAL constructions" << std::endl;
  const Tet t = right_corner_tetrahedron();
  MB_CHECK(CGAL::orientation(t[0], t[1], t[2], t[3]) == CGAL::POSITIVE);

  const double gamma = MB::Normalized_gamma_3()(t[0], t[1], t[2], t[3]);
  const double alpha = MB::Radius_ratio_3()(t[0], t[1], t[2], t[3]);
  const double dihedral = MB::Minimum_dihedral_angle_3()(t[0], t[1], t[2], t[3]);
  const double mean = MB::Mean_ratio_3()(t[0], t[1], t[2], t[3]);
  std::cout << "  gamma " << gamma << ", alpha " << alpha << ", min dihedral " << dihedral
            << ", mean ratio " << mean << std::endl;

  MB_CHECK_CLOSE(gamma, ref_gamma(t), 1e-12);
  MB_CHECK_CLOSE(alpha, ref_alpha(t), 1e-12);
  MB_CHECK_CLOSE(dihedral, ref_min_dihedral_normalized(t), 1e-9);
  MB_CHECK_CLOSE(mean, ref_mean_ratio(t), 1e-12);

  // Closed forms: alpha = sqrt(3) - 1; dihedral angles 90 and acos(1/sqrt(3)) degrees;
  // V = 1/6, sum of squared edges 9: gamma = sqrt(2) / 1.5^1.5, mean ratio = 12 * 0.5^(2/3) / 9.
  MB_CHECK_CLOSE(alpha, std::sqrt(3.) - 1., 1e-12);
  MB_CHECK_CLOSE(gamma, std::sqrt(2.) / std::pow(1.5, 1.5), 1e-12);
  MB_CHECK_CLOSE(mean, 12. * std::pow(0.5, 2. / 3.) / 9., 1e-12);
  MB_CHECK_CLOSE(MB::Minimum_dihedral_angle_3::degrees(t[0], t[1], t[2], t[3]),
                 std::acos(1. / std::sqrt(3.)) * 180. / CGAL_PI, 1e-9);
  MB_CHECK_CLOSE(MB::maximum_dihedral_angle_degrees(t[0], t[1], t[2], t[3]), 90., 1e-9);

  // The same with exact constructions (EPECK): exact volume 1/6, exact circumcenter.
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  const std::array<EK::Point_3, 4> e = {EK::Point_3(0, 0, 0), EK::Point_3(1, 0, 0),
                                        EK::Point_3(0, 1, 0), EK::Point_3(0, 0, 1)};
  MB_CHECK(CGAL::volume(e[0], e[1], e[2], e[3]) == EK::FT(1) / 6);
  MB_CHECK(CGAL::circumcenter(e[0], e[1], e[2], e[3]) == EK::Point_3(0.5, 0.5, 0.5));
  MB_CHECK_CLOSE(MB::Normalized_gamma_3()(e[0], e[1], e[2], e[3]), reference::gamma(e), 1e-12);
  MB_CHECK_CLOSE(MB::Radius_ratio_3()(e[0], e[1], e[2], e[3]), reference::alpha(e), 1e-12);
  MB_CHECK_CLOSE(MB::Minimum_dihedral_angle_3()(e[0], e[1], e[2], e[3]),
                 reference::min_dihedral_normalized(e), 1e-9);
  MB_CHECK_CLOSE(MB::Mean_ratio_3()(e[0], e[1], e[2], e[3]), reference::mean_ratio(e), 1e-12);
  MB_CHECK_CLOSE(MB::Radius_ratio_3()(e[0], e[1], e[2], e[3]), alpha, 0.);

  // Its faces: three right isosceles triangles and one equilateral triangle.
  const Point_3 &o = t[0], &x = t[1], &y = t[2];
  MB_CHECK_CLOSE(MB::Triangle_radius_ratio()(o, x, y), reference::triangle_radius_ratio(o, x, y), 1e-12);
  MB_CHECK_CLOSE(MB::Triangle_radius_ratio()(o, x, y), 2. * (std::sqrt(2.) - 1.), 1e-12);
  MB_CHECK_CLOSE(MB::Triangle_mean_ratio()(o, x, y), reference::triangle_mean_ratio(o, x, y), 1e-12);
  double mn, mx;
  reference::triangle_angles(o, x, y, mn, mx);
  MB_CHECK_CLOSE(MB::Triangle_minimum_angle::degrees(o, x, y), mn, 1e-9);
  MB_CHECK_CLOSE(MB::Triangle_minimum_angle()(o, x, y), 45. / 60., 1e-9);
  MB_CHECK_CLOSE(MB::triangle_maximum_angle_degrees(o, x, y), mx, 1e-9);
  MB_CHECK_CLOSE(MB::triangle_maximum_angle_degrees(o, x, y), 90., 1e-9);
}

void test_random_against_reference(CGAL::Random& rng)
{
  std::cout << "random tetrahedra and triangles against CGAL constructions" << std::endl;
  int n = 0;
  for(int i = 0; i < 2000; ++i) {
    const Tet t = random_tetrahedron(rng);
    if(std::abs(ref_alpha(t)) < 1e-3)
      continue; // nearly flat: the reference itself is ill-conditioned
    ++n;
    MB_CHECK_CLOSE(MB::Normalized_gamma_3()(t[0], t[1], t[2], t[3]), ref_gamma(t), 1e-9);
    MB_CHECK_CLOSE(MB::Radius_ratio_3()(t[0], t[1], t[2], t[3]), ref_alpha(t), 1e-9);
    MB_CHECK_CLOSE(MB::Minimum_dihedral_angle_3()(t[0], t[1], t[2], t[3]), ref_min_dihedral_normalized(t), 1e-7);
    MB_CHECK_CLOSE(MB::Mean_ratio_3()(t[0], t[1], t[2], t[3]), ref_mean_ratio(t), 1e-9);
    // The combined measure, computed in one go: the smaller of the two references; its bounded
    // evaluation is the measure above the bar and not above the bar otherwise.
    const double combined = MB::Dihedral_and_radius_ratio_3()(t[0], t[1], t[2], t[3]);
    MB_CHECK_CLOSE(combined, (std::min)(ref_alpha(t), ref_min_dihedral_normalized(t)), 1e-7);
    for(double bar : {-0.5, 0., 0.1, 0.3, 0.6, rng.get_double(-1, 1)}) {
      const double b = MB::Dihedral_and_radius_ratio_3().bounded(t[0], t[1], t[2], t[3], bar);
      if(combined > bar) MB_CHECK_EQUAL(b, combined);
      else MB_CHECK(b <= bar);
    }
    double mn, mx;
    ref_dihedral_angles(t, mn, mx);
    MB_CHECK_CLOSE(MB::Minimum_dihedral_angle_3::degrees(t[0], t[1], t[2], t[3]), mn, 1e-6);
    MB_CHECK_CLOSE(MB::maximum_dihedral_angle_degrees(t[0], t[1], t[2], t[3]), mx, 1e-6);

    const Point_3 &p = t[0], &q = t[1], &r = t[2];
    if(reference::triangle_radius_ratio(p, q, r) < 1e-3)
      continue;
    MB_CHECK_CLOSE(MB::Triangle_radius_ratio()(p, q, r), reference::triangle_radius_ratio(p, q, r), 1e-9);
    MB_CHECK_CLOSE(MB::Triangle_mean_ratio()(p, q, r), reference::triangle_mean_ratio(p, q, r), 1e-9);
    reference::triangle_angles(p, q, r, mn, mx);
    MB_CHECK_CLOSE(MB::Triangle_minimum_angle::degrees(p, q, r), mn, 1e-6);
    MB_CHECK_CLOSE(MB::Triangle_minimum_angle()(p, q, r), mn / 60., 1e-7);
    MB_CHECK_CLOSE(MB::triangle_maximum_angle_degrees(p, q, r), mx, 1e-6);
  }
  std::cout << "  " << n << " tetrahedra compared" << std::endl;
  MB_CHECK(n > 1000);
}

void test_flat_and_inverted()
{
  std::cout << "flat and inverted elements" << std::endl;
  const std::vector<Tet> flats = {
    Tet{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(1, 1, 0)},       // square
    Tet{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(2, 0, 0), Point_3(0, 1, 0)},       // 3 collinear
    Tet{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(2, 0, 0), Point_3(3, 0, 0)},       // 4 collinear
    Tet{Point_3(1, 2, 3), Point_3(1, 2, 3), Point_3(0, 1, 0), Point_3(0, 0, 1)},       // repeated point
    Tet{Point_3(1, 2, 3), Point_3(1, 2, 3), Point_3(1, 2, 3), Point_3(1, 2, 3)}};      // one point
  for(const Tet& t : flats) {
    MB_CHECK(CGAL::orientation(t[0], t[1], t[2], t[3]) == CGAL::COPLANAR);
    for(const Tet_measure& m : tet_measures())
      MB_CHECK_MSG(m.value(t) == 0., m.name << " of a flat tetrahedron: " << m.value(t));
  }

  const Point_3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  for(const Triangle_measure& m : triangle_measures()) {
    MB_CHECK(m.value(a, b, c) == 0.);
    MB_CHECK(m.value(a, a, b) == 0.);
    MB_CHECK(m.value(a, a, a) == 0.);
  }

  // Inverted: the value of the mirrored tetrahedron, negated.
  for(const Tet& good : {regular_tetrahedron(), right_corner_tetrahedron()}) {
    const Tet inverted{good[1], good[0], good[2], good[3]};
    MB_CHECK(CGAL::orientation(inverted[0], inverted[1], inverted[2], inverted[3]) == CGAL::NEGATIVE);
    for(const Tet_measure& m : tet_measures()) {
      MB_CHECK_MSG(m.value(inverted) < 0., m.name);
      MB_CHECK_CLOSE(m.value(inverted), -m.value(good), 1e-12);
    }
    // unsigned angles do not depend on the orientation
    MB_CHECK_CLOSE(MB::Minimum_dihedral_angle_3::degrees(inverted[0], inverted[1], inverted[2], inverted[3]),
                   MB::Minimum_dihedral_angle_3::degrees(good[0], good[1], good[2], good[3]), 1e-12);
  }
  // Triangles given by 3D points have no orientation: never negative.
  const Point_3 p(0, 0, 0), q(1, 0, 0), r(0.3, 0.8, 0.1);
  for(const Triangle_measure& m : triangle_measures()) {
    MB_CHECK(m.value(p, q, r) > 0.);
    MB_CHECK_CLOSE(m.value(q, p, r), m.value(p, q, r), 1e-15);
  }
}

void test_bad_shapes()
{
  std::cout << "needle, cap, sliver, wedge, spindle against good elements" << std::endl;
  const double h = 0.05;
  const std::vector<std::pair<std::string, Tet> > bad = {
    {"needle", positive(Tet{Point_3(0, 0, 0), Point_3(0.1, 0, 0), Point_3(0, 0.1, 0), Point_3(0.03, 0.03, 10)})},
    {"cap", positive(Tet{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0.5, std::sqrt(3.) / 2, 0),
                         Point_3(0.5, std::sqrt(3.) / 6, h)})},
    {"sliver", positive(Tet{Point_3(1, 0, 0), Point_3(-1, 0, 0), Point_3(0, 1, h), Point_3(0, -1, h)})},
    {"wedge", positive(Tet{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 1, h)})},
    {"spindle", positive(Tet{Point_3(0, 0, 0), Point_3(10, 0, 0), Point_3(5, 0.1, 0), Point_3(5, 0, 0.1)})}};
  const std::vector<Tet> good = {regular_tetrahedron(), right_corner_tetrahedron()};

  for(const auto& b : bad) {
    std::cout << "  " << b.first << ":";
    for(const Tet_measure& m : tet_measures()) {
      const double v = m.value(b.second);
      std::cout << " " << m.name << " " << v << ";";
      MB_CHECK_MSG(v > 0., b.first << ", " << m.name);
      for(const Tet& g : good)
        MB_CHECK_MSG(v < m.value(g), b.first << ", " << m.name << ": " << v << " vs " << m.value(g));
      // The dihedral angles of needles and spindles are all large: the minimum dihedral angle
      // is the one measure that does not see them (it is still below the good elements).
      if(!((b.first == "needle" || b.first == "spindle") && m.name == "min dihedral"))
        MB_CHECK_MSG(v < 0.5, b.first << ", " << m.name << ": " << v);
    }
    std::cout << std::endl;
    // the sliver and the cap are the classic cases where gamma and alpha are both small
  }
  const Tet& sliver = bad[2].second;
  MB_CHECK(MB::Radius_ratio_3()(sliver[0], sliver[1], sliver[2], sliver[3]) < 0.1);
  MB_CHECK(MB::Minimum_dihedral_angle_3::degrees(sliver[0], sliver[1], sliver[2], sliver[3]) < 10.);
  MB_CHECK(MB::maximum_dihedral_angle_degrees(sliver[0], sliver[1], sliver[2], sliver[3]) > 170.);

  // Triangles: needle and cap
  const Point_3 a(0, 0, 0), b(1, 0, 0), c(0.5, std::sqrt(3.) / 2, 0);
  const Point_3 needle_tip(10, 0.05, 0), cap_apex(0.5, 0.02, 0);
  for(const Triangle_measure& m : triangle_measures()) {
    const double good_value = m.value(a, b, c);
    MB_CHECK_MSG(m.value(a, b, needle_tip) < 0.5 * good_value, m.name << " needle");
    MB_CHECK_MSG(m.value(a, b, cap_apex) < 0.5 * good_value, m.name << " cap");
    MB_CHECK(m.value(a, b, needle_tip) > 0. && m.value(a, b, cap_apex) > 0.);
  }
  MB_CHECK(MB::triangle_maximum_angle_degrees(a, b, cap_apex) > 170.);
}

void test_invariance(CGAL::Random& rng)
{
  std::cout << "invariance under similarities and vertex permutations" << std::endl;
  // permutations of (0,1,2,3) with their parity
  std::array<int, 4> perm = {0, 1, 2, 3};
  std::vector<std::pair<std::array<int, 4>, int> > perms;
  do {
    int inversions = 0;
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        if(perm[i] > perm[j]) ++inversions;
    perms.push_back(std::make_pair(perm, inversions % 2 == 0 ? 1 : -1));
  } while(std::next_permutation(perm.begin(), perm.end()));
  MB_CHECK(perms.size() == 24);

  const std::vector<Tet_measure> measures = tet_measures();
  for(int i = 0; i < 300; ++i) {
    Tet t = random_tetrahedron(rng);
    if(i == 0) t = regular_tetrahedron();
    if(i == 1) t = right_corner_tetrahedron();
    const Similarity sim(rng);
    const Tet u = sim(t);
    for(const Tet_measure& m : measures) {
      const double v = m.value(t);
      MB_CHECK_MSG(std::abs(m.value(u) - v) < 1e-7,
                   m.name << ": " << v << " vs " << m.value(u) << " (scale " << sim.scale << ")");
      for(const auto& pp : perms) {
        const std::array<int, 4>& p = pp.first;
        const Tet w{t[p[0]], t[p[1]], t[p[2]], t[p[3]]};
        MB_CHECK_MSG(std::abs(m.value(w) - pp.second * v) < 1e-9,
                     m.name << ": permutation " << p[0] << p[1] << p[2] << p[3]);
      }
    }
    const double d0 = MB::Minimum_dihedral_angle_3::degrees(t[0], t[1], t[2], t[3]);
    MB_CHECK(std::abs(MB::Minimum_dihedral_angle_3::degrees(u[0], u[1], u[2], u[3]) - d0) < 1e-5);
    const double d1 = MB::maximum_dihedral_angle_degrees(t[0], t[1], t[2], t[3]);
    MB_CHECK(std::abs(MB::maximum_dihedral_angle_degrees(u[0], u[1], u[2], u[3]) - d1) < 1e-5);

    // triangles: the first face, under the same similarity and its 6 permutations
    for(const Triangle_measure& m : triangle_measures()) {
      const double v = m.value(t[0], t[1], t[2]);
      MB_CHECK(std::abs(m.value(u[0], u[1], u[2]) - v) < 1e-7);
      MB_CHECK(std::abs(m.value(t[1], t[2], t[0]) - v) < 1e-9);
      MB_CHECK(std::abs(m.value(t[2], t[1], t[0]) - v) < 1e-9);
      MB_CHECK(std::abs(m.value(t[0], t[2], t[1]) - v) < 1e-9);
    }
  }

  // 2D triangles: even permutations keep the value, odd ones flip its sign
  for(int i = 0; i < 100; ++i) {
    const Point_2 a(rng.get_double(), rng.get_double()), b(rng.get_double(), rng.get_double()),
      c(rng.get_double(), rng.get_double());
    const double v[3] = {MB::Triangle_radius_ratio()(a, b, c), MB::Triangle_minimum_angle()(a, b, c),
                         MB::Triangle_mean_ratio()(a, b, c)};
    const double w[3] = {MB::Triangle_radius_ratio()(b, c, a), MB::Triangle_minimum_angle()(b, c, a),
                         MB::Triangle_mean_ratio()(b, c, a)};
    const double x[3] = {MB::Triangle_radius_ratio()(b, a, c), MB::Triangle_minimum_angle()(b, a, c),
                         MB::Triangle_mean_ratio()(b, a, c)};
    const double sign = CGAL::orientation(a, b, c) == CGAL::LEFT_TURN ? 1. : -1.;
    for(int k = 0; k < 3; ++k) {
      MB_CHECK(v[k] * sign >= 0.);
      MB_CHECK(std::abs(w[k] - v[k]) < 1e-9);
      MB_CHECK(std::abs(x[k] + v[k]) < 1e-9);
    }
  }
}

void test_extreme_coordinates()
{
  std::cout << "degenerate, huge and tiny coordinates" << std::endl;
  const double big = (std::numeric_limits<double>::max)();
  const double tiny = (std::numeric_limits<double>::denorm_min)();
  std::vector<Tet> tets;
  for(double s : {1e-300, 1e-200, 1e-150, 1e-100, 1e-30, 1e30, 1e100, 1e150, 1e200, 1e300}) {
    tets.push_back(scaled(regular_tetrahedron(), s));
    tets.push_back(scaled(right_corner_tetrahedron(), s));
  }
  tets.push_back(Tet{Point_3(0, 0, 0), Point_3(tiny, 0, 0), Point_3(0, tiny, 0), Point_3(0, 0, tiny)});
  tets.push_back(Tet{Point_3(0, 0, 0), Point_3(big, 0, 0), Point_3(0, big, 0), Point_3(0, 0, big)});
  tets.push_back(Tet{Point_3(-big, -big, -big), Point_3(big, -big, -big), Point_3(-big, big, -big),
                     Point_3(-big, -big, big)});
  tets.push_back(Tet{Point_3(0, 0, 0), Point_3(1e300, 0, 0), Point_3(0, 1e-300, 0), Point_3(0, 0, 1)});
  tets.push_back(Tet{Point_3(1e15, 1e15, 1e15), Point_3(1e15 + 1, 1e15, 1e15),
                     Point_3(1e15, 1e15 + 1, 1e15), Point_3(1e15, 1e15, 1e15 + 1)});
  tets.push_back(translated(right_corner_tetrahedron(), Vector_3(1e300, -1e300, 1e300)));
  tets.push_back(Tet{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(1e-300, 0, 1e-300)});
  tets.push_back(Tet{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0.5, 0.5, 1e-17)});

  for(const Tet& t : tets) {
    for(const Tet_measure& m : tet_measures())
      MB_CHECK_MSG(all_finite_in_unit_range(m.value(t)),
                   m.name << " = " << m.value(t) << " at " << t[0] << " " << t[1] << " " << t[2] << " " << t[3]);
    const double mn = MB::Minimum_dihedral_angle_3::degrees(t[0], t[1], t[2], t[3]);
    const double mx = MB::maximum_dihedral_angle_degrees(t[0], t[1], t[2], t[3]);
    MB_CHECK(std::isfinite(mn) && mn >= 0. && mn <= 180.);
    MB_CHECK(std::isfinite(mx) && mx >= 0. && mx <= 180.);
    MB_CHECK(std::isfinite(MB::Normalized_gamma_3::to_paper_gamma(1.)));
    for(const Triangle_measure& m : triangle_measures())
      MB_CHECK(all_finite_in_unit_range(m.value(t[0], t[1], t[2])));
    const double tn = MB::Triangle_minimum_angle::degrees(t[0], t[1], t[2]);
    const double tx = MB::triangle_maximum_angle_degrees(t[0], t[1], t[2]);
    MB_CHECK(std::isfinite(tn) && tn >= 0. && tn <= 180.);
    MB_CHECK(std::isfinite(tx) && tx >= 0. && tx <= 180.);
  }

  // Scale does not matter, even at the ends of the range of double.
  for(double s : {1e-300, 1e-150, 1e-100, 1e100, 1e150, 1e300}) {
    const Tet t = scaled(regular_tetrahedron(), s);
    for(const Tet_measure& m : tet_measures())
      MB_CHECK_MSG(std::abs(m.value(t) - 1.) < 1e-9, m.name << " at scale " << s << ": " << m.value(t));
    const Tet r = scaled(right_corner_tetrahedron(), s);
    MB_CHECK_CLOSE(MB::Radius_ratio_3()(r[0], r[1], r[2], r[3]), std::sqrt(3.) - 1., 1e-9);
    const Point_3 a(0, 0, 0), b(2 * s, 0, 0), c(s, std::sqrt(3.) * s, 0);
    for(const Triangle_measure& m : triangle_measures())
      MB_CHECK_MSG(std::abs(m.value(a, b, c) - 1.) < 1e-9, m.name << " at scale " << s << ": " << m.value(a, b, c));
  }
}

void test_gamma_and_alpha_agree(CGAL::Random& rng)
{
  std::cout << "gamma and alpha rank elements alike" << std::endl;
  // Every cell with alpha < 0.1 has a normalized gamma below 0.3, on random tetrahedra and on
  // slivers built on purpose.
  std::vector<Tet> tets;
  for(int i = 0; i < 20000; ++i)
    tets.push_back(positive(random_tetrahedron(rng)));
  for(int i = 0; i < 2000; ++i) {
    // random slivers: a slightly folded quadrilateral
    const double hh = rng.get_double(1e-4, 0.1);
    const Similarity sim(rng);
    tets.push_back(positive(sim(Tet{Point_3(1, 0, 0), Point_3(-1, 0, 0),
                                    Point_3(rng.get_double(-0.5, 0.5), 1, hh),
                                    Point_3(rng.get_double(-0.5, 0.5), -1, hh)})));
  }
  std::size_t low_alpha = 0;
  std::vector<double> g, a;
  for(const Tet& t : tets) {
    const double gamma = MB::Normalized_gamma_3()(t[0], t[1], t[2], t[3]);
    const double alpha = MB::Radius_ratio_3()(t[0], t[1], t[2], t[3]);
    MB_CHECK(gamma >= 0. && alpha >= 0.);
    if(alpha < 0.1) {
      ++low_alpha;
      MB_CHECK_MSG(gamma < 0.3, "alpha " << alpha << " but gamma " << gamma);
    }
    g.push_back(gamma);
    a.push_back(alpha);
  }
  std::cout << "  " << low_alpha << " of " << tets.size() << " tetrahedra have alpha < 0.1" << std::endl;
  MB_CHECK(low_alpha > 100);

  // Spearman rank correlation of gamma and alpha
  auto ranks = [](const std::vector<double>& v) {
    std::vector<std::size_t> idx(v.size());
    for(std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&v](std::size_t i, std::size_t j) { return v[i] < v[j]; });
    std::vector<double> r(v.size());
    for(std::size_t i = 0; i < idx.size(); ++i) r[idx[i]] = double(i);
    return r;
  };
  const std::vector<double> rg = ranks(g), ra = ranks(a);
  double d2 = 0.;
  for(std::size_t i = 0; i < rg.size(); ++i)
    d2 += (rg[i] - ra[i]) * (rg[i] - ra[i]);
  const double n = double(rg.size());
  const double rho = 1. - 6. * d2 / (n * (n * n - 1.));
  std::cout << "  Spearman rank correlation of gamma and alpha: " << rho << std::endl;
  MB_CHECK(rho > 0.9);
}

void test_paper_gamma()
{
  std::cout << "paper gamma and default threshold" << std::endl;
  const Tet t = regular_tetrahedron();
  const double q = MB::Normalized_gamma_3()(t[0], t[1], t[2], t[3]);
  MB_CHECK_CLOSE(MB::Normalized_gamma_3::to_paper_gamma(q), 6. * std::sqrt(2.), 1e-9);
  MB_CHECK_CLOSE(MB::Normalized_gamma_3::to_paper_gamma(q), 8.485, 1e-3);
  MB_CHECK_CLOSE(MB::Normalized_gamma_3::from_paper_gamma(6. * std::sqrt(2.)), 1., 1e-12);
  MB_CHECK(std::isinf(MB::Normalized_gamma_3::to_paper_gamma(0.)));
  MB_CHECK(std::isinf(MB::Normalized_gamma_3::to_paper_gamma(-0.5)));
  MB_CHECK(MB::Normalized_gamma_3::from_paper_gamma(0.) == 0.);
  MB_CHECK_CLOSE(MB::default_gamma_threshold(), 6. * std::sqrt(2.) / 255., 1e-12);

  // paper gamma of the right-corner tetrahedron: S_rms^3 / V, with CGAL's volume
  const Tet r = right_corner_tetrahedron();
  const double srms = std::sqrt(ref_sum_squared_edges(r) / 6.);
  MB_CHECK_CLOSE(MB::Normalized_gamma_3::to_paper_gamma(MB::Normalized_gamma_3()(r[0], r[1], r[2], r[3])),
                 srms * srms * srms / ref_volume(r), 1e-9);
}

// Nearly flat tetrahedra, in every vertex order that keeps the orientation: the dihedral measures
// must find the small angle in each. Deciding the side of each face's normal on its own gave, in
// some orders, the angles of a good tetrahedron (on one cell that back-tracking made of a TetGen
// pinion with the dihedral measure, 70.5 degrees instead of 0, so that it was kept as a good cell).
void test_nearly_flat(CGAL::Random& rng)
{
  std::cout << "nearly flat tetrahedra in every order" << std::endl;
  static const int even[12][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2}, {1, 2, 0, 3}, {1, 3, 2, 0},
                                  {2, 0, 1, 3}, {2, 1, 3, 0}, {2, 3, 0, 1}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 2, 1, 0}};
  auto check = [&](const Tet& t) {
    for(const auto& e : even) {
      const Point_3 &a = t[e[0]], &b = t[e[1]], &c = t[e[2]], &d = t[e[3]];
      MB_CHECK_MSG(MB::Minimum_dihedral_angle_3::degrees(a, b, c, d) < 1e-3,
                   "nearly flat tetrahedron with a minimum dihedral angle of "
                     << MB::Minimum_dihedral_angle_3::degrees(a, b, c, d) << " degrees");
      MB_CHECK(std::abs(MB::Minimum_dihedral_angle_3()(a, b, c, d)) < 1e-4);
      MB_CHECK(std::abs(MB::Dihedral_and_radius_ratio_3()(a, b, c, d)) < 1e-4);
      MB_CHECK(MB::maximum_dihedral_angle_degrees(a, b, c, d) > 179.);
    }
  };
  // The cell of the TetGen pinion (its four points are nearly coplanar; CGAL's orientation is
  // positive).
  check(Tet{Point_3(0.225618, 0.229957, -0.518352), Point_3(-0.602124, -0.084093, -0.053362),
            Point_3(0.184094, 0.270504, -0.564884), Point_3(-0.643648, -0.043546, -0.099894)});
  // Random points of a plane, one lifted off it by a tiny height.
  int n = 0;
  for(int i = 0; i < 2000; ++i) {
    const Vector_3 u(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    const Vector_3 w(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    const Vector_3 nrm = CGAL::cross_product(u, w);
    if(nrm.squared_length() < 1e-2) continue;
    const Point_3 o(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    Tet t;
    for(int k = 0; k < 4; ++k) t[k] = o + rng.get_double(-1, 1) * u + rng.get_double(-1, 1) * w;
    t[3] = t[3] + (1e-12 / std::sqrt(nrm.squared_length())) * nrm;
    // A face with a tiny angle is a needle, not a flat tetrahedron: keep well-shaped faces.
    bool faces_ok = true;
    for(int k = 0; k < 4 && faces_ok; ++k)
      faces_ok = reference::triangle_radius_ratio(t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]) > 0.05;
    if(!faces_ok) continue;
    ++n;
    check(t);
  }
  std::cout << "  " << n << " random nearly flat tetrahedra" << std::endl;
  MB_CHECK(n > 200);
}

// The upper bounds on a triangle and for a dihedral angle: no tetrahedron is above them (random
// tetrahedra of every shape, each face and each dihedral angle); the exact ones (gamma, mean
// ratio) are reached by the apex above the centroid at the height sqrt(2L/9); the equilateral
// triangle allows 1.
void test_upper_bounds(CGAL::Random& rng)
{
  std::cout << "upper bounds on a triangle and for a dihedral angle" << std::endl;
  const MB::Normalized_gamma_3 gamma;
  const MB::Radius_ratio_3 alpha;
  const MB::Minimum_dihedral_angle_3 dihedral;
  const MB::Dihedral_and_radius_ratio_3 both;
  const MB::Mean_ratio_3 mean_ratio;
  double tightest[4] = {0., 0., 0., 0.}; // the largest ratio value/bound seen: alpha on a triangle, on an angle; both on an angle
  int n = 0;
  for(int i = 0; i < 20000; ++i) {
    Tet t;
    for(int k = 0; k < 4; ++k) t[k] = Point_3(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    const double s = std::pow(10., rng.get_double(-4, 0));
    if(i % 3 == 1) t[3] = CGAL::centroid(t[0], t[1], t[2]) + s * Vector_3(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    if(i % 3 == 2) t[1] = t[0] + s * Vector_3(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    t = positive(t);
    if(CGAL::orientation(t[0], t[1], t[2], t[3]) != CGAL::POSITIVE) continue;
    ++n;
    const double values[5] = {gamma(t[0], t[1], t[2], t[3]), alpha(t[0], t[1], t[2], t[3]),
                              dihedral(t[0], t[1], t[2], t[3]), both(t[0], t[1], t[2], t[3]),
                              mean_ratio(t[0], t[1], t[2], t[3])};
    for(int f = 0; f < 4; ++f) {
      const Point_3 &a = t[(f + 1) % 4], &b = t[(f + 2) % 4], &c = t[(f + 3) % 4];
      MB_CHECK_MSG(values[0] <= MB::quality_upper_bound_on_triangle(gamma, a, b, c), "gamma above its bound on a face");
      MB_CHECK_MSG(values[1] <= MB::quality_upper_bound_on_triangle(alpha, a, b, c), "alpha above its bound on a face");
      MB_CHECK(MB::quality_upper_bound_on_triangle(dihedral, a, b, c) == std::numeric_limits<double>::infinity());
      MB_CHECK_MSG(values[3] <= MB::quality_upper_bound_on_triangle(both, a, b, c), "dihedral+alpha above its bound on a face");
      MB_CHECK_MSG(values[4] <= MB::quality_upper_bound_on_triangle(mean_ratio, a, b, c), "mean ratio above its bound on a face");
      tightest[0] = (std::max)(tightest[0], values[1] / MB::quality_upper_bound_on_triangle(alpha, a, b, c));
    }
    for(int u = 0; u < 4; ++u)
      for(int v = u + 1; v < 4; ++v) {
        int w = 0;
        while(w == u || w == v) ++w;
        const int x = 6 - u - v - w;
        // CGAL's angle (the bounds allow for the rounding of an arc cosine near 0 or 180 degrees).
        const double angle = std::abs(CGAL::approximate_dihedral_angle(t[u], t[v], t[w], t[x]));
        MB_CHECK_MSG(values[1] <= MB::quality_upper_bound_for_dihedral_angle(alpha, angle), "alpha above its bound for an angle of " << angle);
        MB_CHECK_MSG(values[2] <= MB::quality_upper_bound_for_dihedral_angle(dihedral, angle), "min dihedral above its bound");
        MB_CHECK_MSG(values[3] <= MB::quality_upper_bound_for_dihedral_angle(both, angle), "dihedral+alpha above its bound");
        MB_CHECK(MB::quality_upper_bound_for_dihedral_angle(gamma, angle) == std::numeric_limits<double>::infinity());
        tightest[1] = (std::max)(tightest[1], values[1] / MB::quality_upper_bound_for_dihedral_angle(alpha, angle));
      }
  }
  MB_CHECK(n > 15000);
  // The bounds of alpha are not far from what is reached.
  MB_CHECK_MSG(tightest[0] > 0.9 && tightest[1] > 0.8, "alpha's bounds: " << tightest[0] << " " << tightest[1]);
  // Reached: gamma and the mean ratio on random triangles, the apex above the centroid.
  for(int i = 0; i < 1000; ++i) {
    const Point_3 a(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    const Point_3 b(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    const Point_3 c(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
    const Vector_3 nrm = CGAL::cross_product(b - a, c - a);
    if(nrm.squared_length() < 1e-6) continue;
    const double L = CGAL::squared_distance(a, b) + CGAL::squared_distance(b, c) + CGAL::squared_distance(c, a);
    const Point_3 d = CGAL::centroid(a, b, c) + (std::sqrt(2. * L / 9.) / std::sqrt(nrm.squared_length())) * nrm;
    MB_CHECK(std::abs(gamma(a, b, c, d) - MB::quality_upper_bound_on_triangle(gamma, a, b, c)) < 1e-8);
    MB_CHECK(std::abs(mean_ratio(a, b, c, d) - MB::quality_upper_bound_on_triangle(mean_ratio, a, b, c)) < 1e-8);
  }
  const Point_3 a(0, 0, 0), b(1, 0, 0), c(0.5, std::sqrt(3.) / 2, 0);
  MB_CHECK(std::abs(MB::quality_upper_bound_on_triangle(gamma, a, b, c) - 1.) < 1e-8);
  MB_CHECK(std::abs(MB::quality_upper_bound_on_triangle(mean_ratio, a, b, c) - 1.) < 1e-8);
  MB_CHECK(MB::quality_upper_bound_on_triangle(alpha, a, b, Point_3(2, 0, 0)) == 0.); // flat: only flat tetrahedra
  std::cout << "  " << n << " tetrahedra; alpha reaches " << tightest[0] << " of its bound on a face, " << tightest[1]
            << " of its bound for an angle" << std::endl;
}

// The measure of the two ends of the dihedral angle range: 1 for the regular tetrahedron, its
// threshold met exactly by the tetrahedra that meet both targets, its bound for an angle.
void test_dihedral_angle_range(CGAL::Random& rng)
{
  std::cout << "dihedral angle range" << std::endl;
  const Tet reg = regular_tetrahedron();
  for(const auto& targets : std::vector<std::pair<double, double>>{{30., 140.}, {20., 180.}, {0., 150.}, {45., 100.}}) {
    const MB::Dihedral_angle_range_3 m(targets.first, targets.second);
    MB_CHECK(std::abs(m(reg[0], reg[1], reg[2], reg[3]) - 1.) < 1e-12);
    MB_CHECK(m.default_threshold() > 0. && m.default_threshold() < 1.);
    int n = 0, meeting = 0;
    for(int i = 0; i < 5000; ++i) {
      Tet t;
      for(int k = 0; k < 4; ++k) t[k] = Point_3(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
      t = positive(t);
      if(CGAL::orientation(t[0], t[1], t[2], t[3]) != CGAL::POSITIVE) continue;
      ++n;
      double mn, mx;
      ref_dihedral_angles(t, mn, mx);
      const double v = m(t[0], t[1], t[2], t[3]);
      const bool meets = mn >= targets.first && mx <= targets.second;
      // Away from the targets by more than the rounding of the angles, the threshold decides.
      const double margin = 1e-7;
      if(mn >= targets.first + margin && mx <= targets.second - margin) MB_CHECK(v >= m.default_threshold());
      if(mn <= targets.first - margin || mx >= targets.second + margin) MB_CHECK(v < m.default_threshold());
      meeting += meets;
      MB_CHECK(v <= 1. && v > 0.);
      // Mirrored: negative.
      MB_CHECK(std::abs(m(t[1], t[0], t[2], t[3]) + v) < 1e-6); // the arc cosines near 0 or 180 degrees
      // It has an angle of at most mn (and of at most mx).
      for(double a : {mn, mx}) MB_CHECK(v <= MB::quality_upper_bound_for_dihedral_angle(m, a));
    }
    std::cout << "  targets " << targets.first << ", " << targets.second << ": " << meeting << " of " << n
              << " random tetrahedra meet them, threshold " << m.default_threshold() << std::endl;
  }
  const Tet flat{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(1, 1, 0)};
  MB_CHECK(MB::Dihedral_angle_range_3()(flat[0], flat[1], flat[2], flat[3]) == 0.);
  for(const auto& bad : std::vector<std::pair<double, double>>{{-1., 140.}, {75., 140.}, {30., 60.}, {30., 181.}, {0., 180.}}) {
    bool thrown = false;
    try {
      MB::Dihedral_angle_range_3 m(bad.first, bad.second);
      (void)m;
    } catch(const std::invalid_argument&) {
      thrown = true;
    }
    MB_CHECK_MSG(thrown, "targets " << bad.first << ", " << bad.second << " accepted");
  }
}

int main(int argc, char* argv[])
{
  const unsigned int seed = (argc > 1) ? static_cast<unsigned int>(std::strtoul(argv[1], nullptr, 10))
                                       : static_cast<unsigned int>(std::time(nullptr));
  std::cout << "random seed: " << seed << " (rerun with: test_quality_measures " << seed << ")"
            << std::endl;
  CGAL::Random rng(seed);

  test_regular_elements();
  test_right_corner_tetrahedron();
  test_random_against_reference(rng);
  test_flat_and_inverted();
  test_bad_shapes();
  test_invariance(rng);
  test_extreme_coordinates();
  test_gamma_and_alpha_agree(rng);
  test_paper_gamma();
  test_nearly_flat(rng);
  test_upper_bounds(rng);
  test_dihedral_angle_range(rng);

  std::cout << "test_quality_measures: all checks passed" << std::endl;
  return EXIT_SUCCESS;
}
