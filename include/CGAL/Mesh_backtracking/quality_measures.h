// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_QUALITY_MEASURES_H
#define CGAL_MESH_BACKTRACKING_QUALITY_MEASURES_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Mesh_backtracking {

/// \ingroup PkgMeshBacktrackingQuality
/// Dihedral angle of the regular tetrahedron, `acos(1/3)`, in degrees.
constexpr double regular_tetrahedron_dihedral_angle = 70.528779365509308630754000660038;

namespace internal {

struct Vec3 { double x, y, z; };

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

template <class Point_3>
Vec3 to_vec3(const Point_3& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

// Returns `v` if it is finite, 0 otherwise: measures must never return NaN or inf.
inline double finite_or_zero(double v) { return std::isfinite(v) ? v : 0.; }

// Translates the `n` points so that the first is at the origin and, when their extent is
// outside [2^-100, 2^100], multiplies them by the power of two that brings their largest absolute
// coordinate into [0.5, 1). Every measure is translation and scale invariant, and this keeps the
// products of the formulas (volumes, cross products, products of edge lengths) away from
// overflow and underflow, even at the ends of the range of `double`, and keeps the precision of
// small elements far from the origin. Multiplying by a power of two is exact. Non-finite
// coordinates make all points 0, that is, a flat element.
inline void normalize_scale(Vec3* v, int n)
{
  // Translate to the first point (every measure is translation invariant; this also keeps the
  // precision of small elements far from the origin), then scale by a power of two (exact).
  for(int i = 0; i < n; ++i)
    if(!std::isfinite(v[i].x) || !std::isfinite(v[i].y) || !std::isfinite(v[i].z)) {
      for(int j = 0; j < n; ++j) v[j] = Vec3{0., 0., 0.};
      return;
    }
  const Vec3 o = v[0];
  double m = 0.;
  for(int i = 0; i < n; ++i) {
    v[i] = Vec3{v[i].x - o.x, v[i].y - o.y, v[i].z - o.z};
    m = (std::max)(m, (std::max)(std::abs(v[i].x), (std::max)(std::abs(v[i].y), std::abs(v[i].z))));
  }
  if(!(m > 0.) || !std::isfinite(m)) return;
  // Only rescale when products of up to eight coordinates could over- or underflow.
  if(m > 0x1p-100 && m < 0x1p100) return;
  int e = 0;
  std::frexp(m, &e);
  const double f = std::ldexp(1., -e);
  for(int i = 0; i < n; ++i) v[i] = Vec3{v[i].x * f, v[i].y * f, v[i].z * f};
}

// The four points as `Vec3`, scaled by `normalize_scale()`.
template <class Point_3>
std::array<Vec3, 4> normalized_tetrahedron(const Point_3& p, const Point_3& q, const Point_3& r,
                                           const Point_3& s)
{
  std::array<Vec3, 4> v = {to_vec3(p), to_vec3(q), to_vec3(r), to_vec3(s)};
  normalize_scale(v.data(), 4);
  return v;
}

// Signed volume (positive for a tetrahedron with CGAL's positive orientation).
inline double signed_volume(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s)
{
  return dot(sub(q, p), cross(sub(r, p), sub(s, p))) / 6.;
}

inline double sum_squared_edge_lengths(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s)
{
  auto d = [](const Vec3& a, const Vec3& b) { Vec3 e = sub(a, b); return dot(e, e); };
  return d(p, q) + d(p, r) + d(p, s) + d(q, r) + d(q, s) + d(r, s);
}

// Largest and smallest cosine of the six dihedral angles (one acos is then enough).
// Returns false for a degenerate tetrahedron (a zero-area face).
// A face whose normal `n = (b - a) x (c - a)` is this short next to its edges is degenerate: the
// rounding error of `n` (about the machine epsilon times |b - a| |c - a|) is then no longer small
// against `n`, whose direction is noise. The tetrahedron on it is flat: its volume is the area of
// the face times a height over three.
inline bool is_degenerate_face(const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 u = sub(b, a), w = sub(c, a);
  const double nn = dot(n, n);
  return !(nn > 1e-18 * dot(u, u) * dot(w, w));
}

// Whether `(b - a) x (c - a)`, for the face (a, b, c) = (v[k+1], v[k+2], v[k+3]) (indices modulo
// 4) opposite to vertex k, points towards v[k], given `v6`, the signed volume times six of
// (v[0], v[1], v[2], v[3]): the test `dot((b - a) x (c - a), v[k] - a) > 0` is the determinant of
// the points in the order (k+1, k+2, k+3, k), which is `-v6` for even k and `v6` for odd k.
// Deciding all four faces from the one sign of the volume keeps them consistent on a nearly flat
// tetrahedron, where the four determinants, each rounded, may disagree and give a flat
// tetrahedron the dihedral angles of a good one.
inline bool outward_normal_flip(int k, double v6) { return (k % 2 == 1) == (v6 > 0); }

inline bool dihedral_cosine_range(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s,
                                  double& max_cos, double& min_cos)
{
  const std::array<Vec3, 4> v = {p, q, r, s};
  const double v6 = dot(sub(q, p), cross(sub(r, p), sub(s, p)));
  if(v6 == 0.) return false;
  // Unit normal of the face opposite to vertex k, oriented away from vertex k (see
  // `outward_normal_flip()`).
  std::array<Vec3, 4> n;
  for(int k = 0; k < 4; ++k) {
    const Vec3& a = v[(k + 1) % 4];
    const Vec3& b = v[(k + 2) % 4];
    const Vec3& c = v[(k + 3) % 4];
    Vec3 nk = cross(sub(b, a), sub(c, a));
    if(outward_normal_flip(k, v6)) nk = {-nk.x, -nk.y, -nk.z};
    const double l = norm(nk);
    if(!(l > 0) || is_degenerate_face(nk, a, b, c)) return false;
    n[k] = {nk.x / l, nk.y / l, nk.z / l};
  }
  max_cos = -1.;
  min_cos = 1.;
  for(int k = 0; k < 4; ++k)
    for(int l = k + 1; l < 4; ++l) {
      // The dihedral angle between two faces is pi minus the angle of their outward normals.
      const double c = -dot(n[k], n[l]);
      max_cos = (std::max)(max_cos, c);
      min_cos = (std::min)(min_cos, c);
    }
  max_cos = (std::max)(-1., (std::min)(1., max_cos));
  min_cos = (std::max)(-1., (std::min)(1., min_cos));
  return true;
}

// Unsigned minimum dihedral angle of the tetrahedron, in degrees.
inline double min_dihedral_angle_degrees(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s)
{
  double max_cos, min_cos;
  if(!dihedral_cosine_range(p, q, r, s, max_cos, min_cos)) return 0.;
  return std::acos(max_cos) * 180. / CGAL_PI;
}

// Unsigned maximum dihedral angle of the tetrahedron, in degrees.
inline double max_dihedral_angle_degrees(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s)
{
  double max_cos, min_cos;
  if(!dihedral_cosine_range(p, q, r, s, max_cos, min_cos)) return 180.;
  return std::acos(min_cos) * 180. / CGAL_PI;
}

inline double sign_of(double v) { return v > 0 ? 1. : (v < 0 ? -1. : 0.); }

// The signed radius ratio `3 R_i / R_c` of the tetrahedron `v` of signed volume `vol` (not 0) and
// total face area `area`: the inscribed radius from the volume and the area, the circumradius
// from the products of opposite edge lengths.
inline double radius_ratio_of(const std::array<Vec3, 4>& v, double vol, double area)
{
  const double av = std::abs(vol);
  const double ri = 3. * av / area;
  const double e1 = norm(sub(v[0], v[1])) * norm(sub(v[2], v[3]));
  const double e2 = norm(sub(v[0], v[2])) * norm(sub(v[1], v[3]));
  const double e3 = norm(sub(v[0], v[3])) * norm(sub(v[1], v[2]));
  const double prod = (e1 + e2 + e3) * (e1 + e2 - e3) * (e1 - e2 + e3) * (-e1 + e2 + e3);
  const double rc = std::sqrt((std::max)(0., prod)) / (24. * av);
  if(!(rc > 0)) return 0.;
  return sign_of(vol) * (std::min)(1., finite_or_zero(3. * ri / rc));
}

} // namespace internal

namespace internal {

// What the upper bounds of the measures on a triangle need: its area, perimeter, the product of
// its edge lengths and the sum of their squares (of the triangle scaled by `normalize_scale()`:
// the bounds are scale invariant).
struct Triangle_lengths
{
  double area = 0., perimeter = 0., product = 0., sum_of_squares = 0.;
};

template <class Point_3>
Triangle_lengths triangle_lengths(const Point_3& p, const Point_3& q, const Point_3& r)
{
  std::array<Vec3, 3> v = {to_vec3(p), to_vec3(q), to_vec3(r)};
  normalize_scale(v.data(), 3);
  Triangle_lengths t;
  t.area = 0.5 * norm(cross(sub(v[1], v[0]), sub(v[2], v[0])));
  t.product = 1.;
  for(int i = 0; i < 3; ++i) {
    const Vec3 e = sub(v[(i + 1) % 3], v[i]);
    t.perimeter += norm(e);
    t.product *= norm(e);
    t.sum_of_squares += dot(e, e);
  }
  return t;
}

// The error allowed for in a dihedral angle given to the bounds for a dihedral angle, in degrees:
// that of an angle computed with an arc cosine near 0 or 180 degrees.
constexpr double dihedral_angle_tolerance = 1e-5;

// A computed upper bound made safe against the rounding of its formula (a relative 1e-9), and
// kept within [0, 1].
inline double safe_upper_bound(double b)
{
  if(!std::isfinite(b)) return 1.;
  return (std::min)(1., (std::max)(0., b * (1. + 1e-9)));
}

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingQuality

The normalized gamma measure of a tetrahedron: `6*sqrt(2)*V / S_rms^3`, where `V` is the signed
volume and `S_rms` the root mean square of the six edge lengths (equations 1 and 2 of Pirzadeh's
and Ito's back-tracking paper use the inverse, `gamma = S_rms^3 / V`).

It is 1 for the regular tetrahedron, 0 for a flat one and negative for an inverted one
(orientation `NEGATIVE`). The paper's raw gamma is `to_paper_gamma(q) = 6*sqrt(2) / q`
(about 8.49 for the regular tetrahedron); the paper calls an element ill-shaped when its gamma
exceeds `8.5 * 30`, that is, when the normalized value is below `6*sqrt(2)/(8.5*30)`, about
`1/30` (see `default_gamma_threshold`).

\cgalModels `TetrahedronQualityMeasure_3`
*/
struct Normalized_gamma_3
{
  template <class Point_3>
  double operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    const std::array<internal::Vec3, 4> pts = internal::normalized_tetrahedron(p, q, r, s);
    const internal::Vec3 &a = pts[0], &b = pts[1], &c = pts[2], &d = pts[3];
    const double v = internal::signed_volume(a, b, c, d);
    const double srms2 = internal::sum_squared_edge_lengths(a, b, c, d) / 6.;
    if(!(srms2 > 0)) return 0.;
    const double srms3 = srms2 * std::sqrt(srms2);
    return (std::max)(-1., (std::min)(1., internal::finite_or_zero(6. * std::sqrt(2.) * v / srms3)));
  }

  /// The paper's threshold: raw gamma above `8.5*30`, about 0.0333 (see `default_gamma_threshold()`).
  static double default_threshold() { return 6. * std::sqrt(2.) / (8.5 * 30.); }

  /// Converts a normalized value to the paper's raw gamma (`S_rms^3/V`); infinite for `q <= 0`.
  static double to_paper_gamma(double q)
  {
    return q > 0 ? 6. * std::sqrt(2.) / q : std::numeric_limits<double>::infinity();
  }
  /// Converts the paper's raw gamma to a normalized value.
  static double from_paper_gamma(double gamma) { return gamma > 0 ? 6. * std::sqrt(2.) / gamma : 0.; }

  /// The largest value of the measure over the tetrahedra that have the triangle `(p, q, r)` as a
  /// face: `4*sqrt(3)*A / L`, where `A` is the area of the triangle and `L` the sum of the squares
  /// of its edge lengths (exact: reached by the apex above the centroid at the height
  /// `sqrt(2L/9)`; 1 for the equilateral triangle).
  template <class Point_3>
  static double upper_bound_on_triangle(const Point_3& p, const Point_3& q, const Point_3& r)
  {
    const internal::Triangle_lengths t = internal::triangle_lengths(p, q, r);
    if(!(t.sum_of_squares > 0)) return 0.;
    return internal::safe_upper_bound(4. * std::sqrt(3.) * t.area / t.sum_of_squares);
  }
};

/// \ingroup PkgMeshBacktrackingQuality
/// The paper's threshold `8.5*30` on raw gamma, as a normalized gamma (about 0.0333).
inline double default_gamma_threshold() { return Normalized_gamma_3::from_paper_gamma(8.5 * 30.); }

/*!
\ingroup PkgMeshBacktrackingQuality

The radius ratio `alpha = 3 * R_i / R_c` of a tetrahedron (equation 3 of the paper), where `R_i`
and `R_c` are the radii of the inscribed and circumscribed spheres. 1 for the regular
tetrahedron, 0 for a flat one, negative (the value of the mirrored tetrahedron, negated) for an
inverted one. Slivers have values below 0.1.

\cgalModels `TetrahedronQualityMeasure_3`
*/
struct Radius_ratio_3
{
  /// 0.1, the paper's bound for undesirable elements.
  static double default_threshold() { return 0.1; }

  template <class Point_3>
  double operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    using namespace internal;
    const std::array<Vec3, 4> pts = normalized_tetrahedron(p, q, r, s);
    const Vec3 &a = pts[0], &b = pts[1], &c = pts[2], &d = pts[3];
    const double v = signed_volume(a, b, c, d);
    if(v == 0.) return 0.;
    const double area = 0.5 * (norm(cross(sub(b, a), sub(c, a))) + norm(cross(sub(b, a), sub(d, a))) +
                               norm(cross(sub(c, a), sub(d, a))) + norm(cross(sub(c, b), sub(d, b))));
    return radius_ratio_of(pts, v, area);
  }

  /// An upper bound of the measure over the tetrahedra that have the triangle `(p, q, r)` as a
  /// face: `3*r/R`, where `r` and `R` are the inscribed and circumscribed radii of the triangle
  /// (1.5 times its radius ratio `2*r/R`). Proof: for an apex at the height `h`, the volume is
  /// `A*h/3` and the area of the faces is at least `A + h*P/2` (`A` the area and `P` the perimeter
  /// of the triangle), so that the inscribed radius, `3V` over that area, is below `2A/P = r`; the
  /// circumscribed sphere passes through the triangle's circle, so its radius is at least `R`.
  template <class Point_3>
  static double upper_bound_on_triangle(const Point_3& p, const Point_3& q, const Point_3& r)
  {
    const internal::Triangle_lengths t = internal::triangle_lengths(p, q, r);
    if(!(t.perimeter > 0) || !(t.product > 0)) return 0.;
    // r = 2A/P and R = abc/(4A).
    return internal::safe_upper_bound(24. * t.area * t.area / (t.perimeter * t.product));
  }

  /// An upper bound of the measure over the tetrahedra that have a dihedral angle of at most
  /// `degrees`: `6*s / (1 + s)` with `s = sin(degrees/2)`. Proof: the centre of the inscribed sphere
  /// is at the distance `r_i / s` from the line of that edge, and at most `2*R_c - r_i` from it,
  /// since the inscribed ball lies in the circumscribed one, through which the edge passes.
  static double upper_bound_for_dihedral_angle(double degrees)
  {
    const double s = std::sin((std::min)(180., degrees + internal::dihedral_angle_tolerance) * CGAL_PI / 360.);
    return internal::safe_upper_bound(6. * s / (1. + s));
  }
};

/*!
\ingroup PkgMeshBacktrackingQuality

The minimum dihedral angle of a tetrahedron divided by the dihedral angle of the regular
tetrahedron (`acos(1/3)`, about 70.53 degrees): 1 for the regular tetrahedron, 0 for a flat one,
negative for an inverted one. `degrees()` gives the angle itself.

\cgalModels `TetrahedronQualityMeasure_3`
*/
struct Minimum_dihedral_angle_3
{
  /// A minimum dihedral angle of 20 degrees, normalized.
  static double default_threshold() { return 20. / regular_tetrahedron_dihedral_angle; }

  /// Converts an angle in degrees to the normalized value of this measure.
  static double from_degrees(double degrees) { return degrees / regular_tetrahedron_dihedral_angle; }

  template <class Point_3>
  double operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    using namespace internal;
    const std::array<Vec3, 4> pts = normalized_tetrahedron(p, q, r, s);
    const Vec3 &a = pts[0], &b = pts[1], &c = pts[2], &d = pts[3];
    const double v = signed_volume(a, b, c, d);
    if(v == 0.) return 0.;
    return sign_of(v) * (std::min)(1., min_dihedral_angle_degrees(a, b, c, d) /
                                           regular_tetrahedron_dihedral_angle);
  }

  /// The unsigned minimum dihedral angle, in degrees.
  template <class Point_3>
  static double degrees(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s)
  {
    using namespace internal;
    const std::array<Vec3, 4> v = normalized_tetrahedron(p, q, r, s);
    return min_dihedral_angle_degrees(v[0], v[1], v[2], v[3]);
  }

  /// The largest value of the measure over the tetrahedra that have a dihedral angle of at most
  /// `degrees` (the measure of that angle). There is no bound on a triangle below 1: some
  /// tetrahedron on any triangle has all its dihedral angles above 50 degrees.
  static double upper_bound_for_dihedral_angle(double degrees)
  {
    return internal::safe_upper_bound((degrees + internal::dihedral_angle_tolerance) / regular_tetrahedron_dihedral_angle);
  }
};

/*!
\ingroup PkgMeshBacktrackingQuality

The smaller of the normalized minimum dihedral angle (`Minimum_dihedral_angle_3`) and the radius
ratio (`Radius_ratio_3`) of a tetrahedron: 1 for the regular tetrahedron, 0 for a flat one,
negative for an inverted one. It is small for every kind of bad tetrahedron: slivers, caps and
wedges have a small dihedral angle, needles and wedges a small radius ratio, and no sliver can hide
from it (some do from the normalized gamma). This is the default measure of the optimizer, with
the threshold 0.3 (a minimum dihedral angle of about 21.2 degrees, or a radius ratio of 0.3).

\cgalModels `TetrahedronQualityMeasure_3`
*/
struct Dihedral_and_radius_ratio_3
{
  /// 0.3.
  static double default_threshold() { return 0.3; }

  template <class Point_3>
  double operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    return bounded(p, q, r, s, -(std::numeric_limits<double>::max)());
  }

  /// The measure, computed once for both parts (the face normals serve the dihedral angles and
  /// the inscribed radius). When the radius ratio alone is not above `bar`, returns it without
  /// computing the dihedral angles: the result is then some value not above `bar`, which is all
  /// that a caller comparing with `bar` needs to know.
  template <class Point_3>
  double bounded(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s, double bar) const
  {
    using namespace internal;
    const std::array<Vec3, 4> v = normalized_tetrahedron(p, q, r, s);
    const double vol = signed_volume(v[0], v[1], v[2], v[3]);
    if(vol == 0.) return 0.;
    const double sgn = sign_of(vol);
    // Normals of the faces, the one opposite to vertex k oriented away from it, and their lengths
    // (twice the areas of the faces).
    std::array<Vec3, 4> n;
    std::array<double, 4> len;
    for(int k = 0; k < 4; ++k) {
      const Vec3& a = v[(k + 1) % 4];
      const Vec3& b = v[(k + 2) % 4];
      const Vec3& c = v[(k + 3) % 4];
      n[k] = cross(sub(b, a), sub(c, a));
      if(outward_normal_flip(k, vol)) n[k] = {-n[k].x, -n[k].y, -n[k].z};
      len[k] = norm(n[k]);
    }
    const double rr = radius_ratio_of(v, vol, 0.5 * (len[0] + len[1] + len[2] + len[3]));
    if(rr <= bar) return rr;
    // Minimum dihedral angle, normalized, as `Minimum_dihedral_angle_3` computes it.
    double max_cos = -1.;
    for(int k = 0; k < 4; ++k)
      if(!(len[k] > 0) || is_degenerate_face(n[k], v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4]))
        return (std::min)(0., rr);
    for(int k = 0; k < 4; ++k)
      for(int l = k + 1; l < 4; ++l)
        max_cos = (std::max)(max_cos, -dot(n[k], n[l]) / (len[k] * len[l]));
    max_cos = (std::max)(-1., (std::min)(1., max_cos));
    const double dihedral = sgn * (std::min)(1., std::acos(max_cos) * 180. / CGAL_PI / regular_tetrahedron_dihedral_angle);
    return (std::min)(dihedral, rr);
  }

  /// An upper bound on a triangle: that of `Radius_ratio_3`.
  template <class Point_3>
  static double upper_bound_on_triangle(const Point_3& p, const Point_3& q, const Point_3& r)
  {
    return Radius_ratio_3::upper_bound_on_triangle(p, q, r);
  }

  /// An upper bound for a dihedral angle: the smaller of those of `Minimum_dihedral_angle_3` and
  /// `Radius_ratio_3`.
  static double upper_bound_for_dihedral_angle(double degrees)
  {
    return (std::min)(Minimum_dihedral_angle_3::upper_bound_for_dihedral_angle(degrees),
                      Radius_ratio_3::upper_bound_for_dihedral_angle(degrees));
  }
};

namespace internal {

// `m.bounded(p, q, r, s, bar)` for a measure that has it (a value that is the measure when the
// measure is above `bar`, and not above `bar` otherwise), else the measure itself.
template <class Measure, class Point_3>
auto evaluate_bounded(const Measure& m, const Point_3& p, const Point_3& q, const Point_3& r,
                      const Point_3& s, double bar, int) -> decltype(m.bounded(p, q, r, s, bar))
{
  return m.bounded(p, q, r, s, bar);
}
template <class Measure, class Point_3>
double evaluate_bounded(const Measure& m, const Point_3& p, const Point_3& q, const Point_3& r,
                        const Point_3& s, double, long)
{
  return m(p, q, r, s);
}

} // namespace internal

/// \ingroup PkgMeshBacktrackingQuality
/// The unsigned maximum dihedral angle of a tetrahedron, in degrees.
template <class Point_3>
double maximum_dihedral_angle_degrees(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s)
{
  using namespace internal;
  const std::array<Vec3, 4> v = normalized_tetrahedron(p, q, r, s);
  return max_dihedral_angle_degrees(v[0], v[1], v[2], v[3]);
}

/*!
\ingroup PkgMeshBacktrackingQuality

The mean ratio of a tetrahedron, `12 * (3V)^(2/3) / sum of squared edge lengths`: 1 for the
regular tetrahedron, 0 for a flat one, negative for an inverted one.

\cgalModels `TetrahedronQualityMeasure_3`
*/
struct Mean_ratio_3
{
  /// 0.3.
  static double default_threshold() { return 0.3; }

  template <class Point_3>
  double operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    using namespace internal;
    const std::array<Vec3, 4> pts = normalized_tetrahedron(p, q, r, s);
    const Vec3 &a = pts[0], &b = pts[1], &c = pts[2], &d = pts[3];
    const double v = signed_volume(a, b, c, d);
    const double l2 = sum_squared_edge_lengths(a, b, c, d);
    if(v == 0. || !(l2 > 0)) return 0.;
    return sign_of(v) * (std::min)(1., finite_or_zero(12. * std::cbrt(9. * v * v) / l2));
  }

  /// The largest value of the measure over the tetrahedra that have the triangle `(p, q, r)` as a
  /// face: `8 * (A*h)^(2/3) / c` with `c = 4L/3` and `h = sqrt(c/6)`, where `A` is the area of the
  /// triangle and `L` the sum of the squares of its edge lengths (exact: reached by the apex above
  /// the centroid at the height `h`; 1 for the equilateral triangle).
  template <class Point_3>
  static double upper_bound_on_triangle(const Point_3& p, const Point_3& q, const Point_3& r)
  {
    const internal::Triangle_lengths t = internal::triangle_lengths(p, q, r);
    const double c = 4. * t.sum_of_squares / 3.;
    if(!(c > 0)) return 0.;
    return internal::safe_upper_bound(8. * std::cbrt(t.area * t.area * c / 6.) / c);
  }
};

/*!
\ingroup PkgMeshBacktrackingQuality

A measure of both ends of the range of the dihedral angles of a tetrahedron, for target angles
`min_degrees` and `max_degrees` (finite-element solvers care about both: small angles spoil the
interpolation, large ones the conditioning of the stiffness matrix). With `t_min` and `t_max` the
smallest and largest dihedral angles, the raw value is the smaller of `t_min / min_degrees` and
`(180 - t_max) / (180 - max_degrees)` (the first alone when `max_degrees` is 180, the second alone
when `min_degrees` is 0): at least 1 exactly when the tetrahedron meets both targets. The measure is
that raw value divided by the regular tetrahedron's (so that the regular tetrahedron has 1), at most
1, 0 for a flat tetrahedron and negative for an inverted one; `default_threshold()` is the value at
the targets, so that the cells below it are those that miss a target.

`parameters::target_minimum_dihedral_angle()` and `parameters::target_maximum_dihedral_angle()`
select this measure.

\cgalModels `TetrahedronQualityMeasure_3`
*/
class Dihedral_angle_range_3
{
public:
  /// The targets: `0 <= min_degrees < 70.53` (the regular tetrahedron's angle) `< max_degrees <= 180`,
  /// and not both `0` and `180`; throws `std::invalid_argument` otherwise.
  explicit Dihedral_angle_range_3(double min_degrees = 30., double max_degrees = 140.)
    : m_min(min_degrees), m_max(max_degrees)
  {
    if(!(min_degrees >= 0. && min_degrees < regular_tetrahedron_dihedral_angle &&
         max_degrees > regular_tetrahedron_dihedral_angle && max_degrees <= 180.) ||
       (min_degrees == 0. && max_degrees == 180.))
      throw std::invalid_argument("Dihedral_angle_range_3: the targets must satisfy 0 <= min < 70.53 < max <= 180, "
                                  "not both 0 and 180");
    m_regular = raw(regular_tetrahedron_dihedral_angle, regular_tetrahedron_dihedral_angle);
  }

  double target_minimum_dihedral_angle() const { return m_min; }
  double target_maximum_dihedral_angle() const { return m_max; }

  /// The value of a tetrahedron whose smallest and largest dihedral angles are the targets.
  double default_threshold() const { return 1. / m_regular; }

  template <class Point_3>
  double operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    using namespace internal;
    const std::array<Vec3, 4> v = normalized_tetrahedron(p, q, r, s);
    const double vol = signed_volume(v[0], v[1], v[2], v[3]);
    if(vol == 0.) return 0.;
    double max_cos, min_cos;
    if(!dihedral_cosine_range(v[0], v[1], v[2], v[3], max_cos, min_cos)) return 0.;
    const double smallest = std::acos(max_cos) * 180. / CGAL_PI, largest = std::acos(min_cos) * 180. / CGAL_PI;
    return sign_of(vol) * (std::min)(1., finite_or_zero(raw(smallest, largest) / m_regular));
  }

  /// An upper bound for a dihedral angle of at most `degrees`: the smallest angle is at most
  /// `degrees` (the largest may be anything), so the value is at most `degrees / min_degrees`, and
  /// there is no bound without a minimum target.
  double upper_bound_for_dihedral_angle(double degrees) const
  {
    if(!(m_min > 0)) return 1.;
    return internal::safe_upper_bound((degrees + internal::dihedral_angle_tolerance) / m_min / m_regular);
  }

private:
  double raw(double smallest, double largest) const
  {
    double r = std::numeric_limits<double>::infinity();
    if(m_min > 0) r = smallest / m_min;
    if(m_max < 180) r = (std::min)(r, (180. - largest) / (180. - m_max));
    return r;
  }

  double m_min, m_max, m_regular = 1.;
};

namespace internal {

template <class Measure, class Point_3>
auto upper_bound_on_triangle(const Measure& m, const Point_3& p, const Point_3& q, const Point_3& r, int)
  -> decltype(m.upper_bound_on_triangle(p, q, r))
{
  return m.upper_bound_on_triangle(p, q, r);
}
template <class Measure, class Point_3>
double upper_bound_on_triangle(const Measure&, const Point_3&, const Point_3&, const Point_3&, long)
{
  return std::numeric_limits<double>::infinity();
}
template <class Measure>
auto upper_bound_for_dihedral_angle(const Measure& m, double degrees, int)
  -> decltype(m.upper_bound_for_dihedral_angle(degrees))
{
  return m.upper_bound_for_dihedral_angle(degrees);
}
template <class Measure>
double upper_bound_for_dihedral_angle(const Measure&, double, long)
{
  return std::numeric_limits<double>::infinity();
}

} // namespace internal

/// \ingroup PkgMeshBacktrackingQuality
/// An upper bound of `measure` over every tetrahedron that has the triangle `(p, q, r)` as a face,
/// whatever its fourth vertex: `measure.upper_bound_on_triangle(p, q, r)` where the measure has
/// it (the measures of this package but `Minimum_dihedral_angle_3`), else infinity (no bound).
/// A cell on a boundary triangle that must stay cannot be made better than this bound.
template <class Measure, class Point_3>
double quality_upper_bound_on_triangle(const Measure& measure, const Point_3& p, const Point_3& q, const Point_3& r)
{
  return internal::upper_bound_on_triangle(measure, p, q, r, 0);
}

/// \ingroup PkgMeshBacktrackingQuality
/// An upper bound of `measure` over every tetrahedron that has a dihedral angle of at most
/// `degrees` (computed within 1e-5 degrees):
/// `measure.upper_bound_for_dihedral_angle(degrees)` where the measure has it
/// (`Minimum_dihedral_angle_3`, `Dihedral_and_radius_ratio_3`, `Radius_ratio_3`,
/// `Dihedral_angle_range_3`), else infinity.
/// Where the boundary meets itself along an edge that must stay at the angle `degrees` inside the
/// domain, some cell in that wedge has a dihedral angle of at most `degrees` at the edge.
template <class Measure>
double quality_upper_bound_for_dihedral_angle(const Measure& measure, double degrees)
{
  return internal::upper_bound_for_dihedral_angle(measure, degrees, 0);
}

// ---------------------------------------------------------------------------------------------
// Triangles
// ---------------------------------------------------------------------------------------------

namespace internal {

template <class P>
auto to_vec3_any(const P& p) -> decltype(p.z(), Vec3())
{
  return to_vec3(p);
}
template <class P, class = void>
struct Is_2d : std::true_type {};
template <class P>
struct Is_2d<P, std::void_t<decltype(std::declval<const P&>().z())>> : std::false_type {};

template <class P>
Vec3 lift(const P& p)
{
  if constexpr(Is_2d<P>::value)
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), 0.};
  else
    return to_vec3(p);
}

// Signed area for 2D points (positive counter-clockwise), unsigned area for 3D points.
template <class P>
double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 n = cross(sub(b, a), sub(c, a));
  if constexpr(Is_2d<P>::value)
    return 0.5 * n.z;
  else
    return 0.5 * norm(n);
}

template <class P>
double triangle_area(const P& p, const P& q, const P& r)
{
  return triangle_area<P>(lift(p), lift(q), lift(r));
}

// The three points as `Vec3` (z = 0 for 2D points), scaled by `normalize_scale()`.
template <class P>
std::array<Vec3, 3> normalized_triangle(const P& p, const P& q, const P& r)
{
  std::array<Vec3, 3> v = {lift(p), lift(q), lift(r)};
  normalize_scale(v.data(), 3);
  return v;
}

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingQuality

The radius ratio `2*r/R` of a triangle (inscribed over circumscribed radius): 1 for the
equilateral triangle, 0 for a degenerate one. For 2D points it is negative for a clockwise
triangle; for 3D points it is never negative.

\cgalModels `TriangleQualityMeasure`
*/
struct Triangle_radius_ratio
{
  template <class Point>
  double operator()(const Point& p, const Point& q, const Point& r) const
  {
    using namespace internal;
    const std::array<Vec3, 3> v = normalized_triangle(p, q, r);
    const Vec3 &a = v[0], &b = v[1], &c = v[2];
    const double area = triangle_area<Point>(a, b, c);
    if(area == 0.) return 0.;
    const double la = norm(sub(b, c)), lb = norm(sub(a, c)), lc = norm(sub(a, b));
    const double s = 0.5 * (la + lb + lc);
    const double A = std::abs(area);
    // r = A/s, R = la*lb*lc/(4A): 2r/R = 8 A^2 / (s la lb lc)
    return sign_of(area) * (std::min)(1., finite_or_zero(8. * A * A / (s * la * lb * lc)));
  }
};

/*!
\ingroup PkgMeshBacktrackingQuality

The minimum angle of a triangle divided by 60 degrees (negative for a clockwise 2D triangle).
`degrees()` gives the angle itself.

\cgalModels `TriangleQualityMeasure`
*/
struct Triangle_minimum_angle
{
  template <class Point>
  static double degrees(const Point& p, const Point& q, const Point& r)
  {
    using namespace internal;
    const std::array<Vec3, 3> v = normalized_triangle(p, q, r);
    double m = 180.;
    for(int i = 0; i < 3; ++i) {
      const Vec3 e1 = sub(v[(i + 1) % 3], v[i]), e2 = sub(v[(i + 2) % 3], v[i]);
      const double den = norm(e1) * norm(e2);
      if(!(den > 0)) return 0.;
      const double c = (std::max)(-1., (std::min)(1., dot(e1, e2) / den));
      m = (std::min)(m, std::acos(c) * 180. / CGAL_PI);
    }
    return m;
  }
  template <class Point>
  double operator()(const Point& p, const Point& q, const Point& r) const
  {
    const std::array<internal::Vec3, 3> v = internal::normalized_triangle(p, q, r);
    const double area = internal::triangle_area<Point>(v[0], v[1], v[2]);
    if(area == 0.) return 0.;
    return internal::sign_of(area) * (std::min)(1., degrees(p, q, r) / 60.);
  }
};

/// \ingroup PkgMeshBacktrackingQuality
/// The unsigned maximum angle of a triangle, in degrees.
template <class Point>
double triangle_maximum_angle_degrees(const Point& p, const Point& q, const Point& r)
{
  using namespace internal;
  const std::array<Vec3, 3> v = normalized_triangle(p, q, r);
  double m = 0.;
  for(int i = 0; i < 3; ++i) {
    const Vec3 e1 = sub(v[(i + 1) % 3], v[i]), e2 = sub(v[(i + 2) % 3], v[i]);
    const double den = norm(e1) * norm(e2);
    if(!(den > 0)) return 180.;
    const double c = (std::max)(-1., (std::min)(1., dot(e1, e2) / den));
    m = (std::max)(m, std::acos(c) * 180. / CGAL_PI);
  }
  return m;
}

/*!
\ingroup PkgMeshBacktrackingQuality

The mean ratio of a triangle, `4*sqrt(3)*A / (a^2+b^2+c^2)`: 1 for the equilateral triangle,
0 for a degenerate one (negative for a clockwise 2D triangle).

\cgalModels `TriangleQualityMeasure`
*/
struct Triangle_mean_ratio
{
  template <class Point>
  double operator()(const Point& p, const Point& q, const Point& r) const
  {
    using namespace internal;
    const std::array<Vec3, 3> v = normalized_triangle(p, q, r);
    const Vec3 &a = v[0], &b = v[1], &c = v[2];
    const double area = triangle_area<Point>(a, b, c);
    const double l2 = dot(sub(a, b), sub(a, b)) + dot(sub(b, c), sub(b, c)) + dot(sub(a, c), sub(a, c));
    if(area == 0. || !(l2 > 0)) return 0.;
    return (std::max)(-1., (std::min)(1., finite_or_zero(4. * std::sqrt(3.) * area / l2)));
  }
};

} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_QUALITY_MEASURES_H
