// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_BOUNDARY_SURFACE_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_BOUNDARY_SURFACE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

typedef std::array<double, 3> Xyz;

inline Xyz operator-(const Xyz& a, const Xyz& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Xyz operator+(const Xyz& a, const Xyz& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Xyz operator*(double s, const Xyz& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Xyz& a, const Xyz& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Xyz cross(const Xyz& a, const Xyz& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The point of the triangle `t` closest to `q` (by the regions of the triangle's plane: a vertex,
// an edge or the inside).
inline Xyz closest_point_on_triangle(const Xyz& q, const std::array<Xyz, 3>& t)
{
  const Xyz &a = t[0], &b = t[1], &c = t[2];
  const Xyz ab = b - a, ac = c - a, aq = q - a;
  const double d1 = dot(ab, aq), d2 = dot(ac, aq);
  if(d1 <= 0 && d2 <= 0) return a;
  const Xyz bq = q - b;
  const double d3 = dot(ab, bq), d4 = dot(ac, bq);
  if(d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Xyz cq = q - c;
  const double d5 = dot(ab, cq), d6 = dot(ac, cq);
  if(d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double den = 1. / (va + vb + vc);
  return a + (vb * den) * ab + (vc * den) * ac;
}

/*
  The input boundary of a mesh, kept for `Boundary_mode::TOLERANCE`: the triangles of its boundary
  facets before the run, each with the index of its surface patch, in a uniform grid. It answers
  the closest point of a patch to a point and the distance from a point to a patch, within a
  search radius; it is read-only once built, so region growers may query it concurrently.
*/
class Boundary_surface
{
public:
  void add(int patch, const std::array<Xyz, 3>& t)
  {
    m_triangles.push_back(t);
    m_patches.push_back(patch);
  }

  // Indexes the triangles added; `fraction` of the diagonal of their bounding box is the tolerance.
  void build(double fraction)
  {
    m_grid.clear();
    if(m_triangles.empty()) return;
    Xyz lo = m_triangles.front()[0], hi = lo;
    double edges = 0.;
    for(const auto& t : m_triangles)
      for(int k = 0; k < 3; ++k) {
        for(int j = 0; j < 3; ++j) {
          lo[j] = (std::min)(lo[j], t[k][j]);
          hi[j] = (std::max)(hi[j], t[k][j]);
        }
        const Xyz e = t[(k + 1) % 3] - t[k];
        edges += std::sqrt(dot(e, e));
      }
    m_lo = lo;
    const Xyz d = hi - lo;
    m_diagonal = std::sqrt(dot(d, d));
    m_tolerance = fraction * m_diagonal;
    // Cells about twice the mean edge: a triangle spans a few cells, a cell holds a few triangles.
    m_cell = 2. * edges / (3. * static_cast<double>(m_triangles.size()));
    if(!(m_cell > 0) || !std::isfinite(m_cell)) m_cell = m_diagonal > 0 ? m_diagonal : 1.;
    for(std::size_t k = 0; k < m_triangles.size(); ++k) {
      const auto& t = m_triangles[k];
      std::array<long, 3> a, b;
      for(int j = 0; j < 3; ++j) {
        const double mn = (std::min)({t[0][j], t[1][j], t[2][j]}), mx = (std::max)({t[0][j], t[1][j], t[2][j]});
        a[j] = index(mn, j);
        b[j] = index(mx, j);
      }
      for(long x = a[0]; x <= b[0]; ++x)
        for(long y = a[1]; y <= b[1]; ++y)
          for(long z = a[2]; z <= b[2]; ++z) m_grid[key(x, y, z)].push_back(static_cast<std::uint32_t>(k));
    }
  }

  bool empty() const { return m_triangles.empty(); }
  double tolerance() const { return m_tolerance; }
  double diagonal() const { return m_diagonal; }

  // The point of patch `patch` closest to `q` among the triangles within `radius` of it (the
  // search looks at the grid cells that the cube of half-side `radius` around `q` meets); false
  // when there is none.
  bool closest(int patch, const Xyz& q, double radius, Xyz& out, double& squared_distance) const
  {
    squared_distance = (std::numeric_limits<double>::max)();
    if(m_grid.empty() || !(radius >= 0)) return false;
    const double r2 = radius * radius;
    std::array<long, 3> a, b;
    for(int j = 0; j < 3; ++j) {
      a[j] = index(q[j] - radius, j);
      b[j] = index(q[j] + radius, j);
      if(b[j] - a[j] > 64) return false; // a radius far larger than the cells: not a local query
    }
    bool found = false;
    for(long x = a[0]; x <= b[0]; ++x)
      for(long y = a[1]; y <= b[1]; ++y)
        for(long z = a[2]; z <= b[2]; ++z) {
          const auto it = m_grid.find(key(x, y, z));
          if(it == m_grid.end()) continue;
          for(std::uint32_t k : it->second) {
            if(m_patches[k] != patch) continue;
            const Xyz c = closest_point_on_triangle(q, m_triangles[k]);
            const Xyz e = c - q;
            const double d2 = dot(e, e);
            if(d2 <= r2 && d2 < squared_distance) {
              squared_distance = d2;
              out = c;
              found = true;
            }
          }
        }
    return found;
  }

  // Whether `q` is within the tolerance of patch `patch`.
  bool is_near(int patch, const Xyz& q) const
  {
    Xyz c;
    double d2;
    return closest(patch, q, m_tolerance, c, d2);
  }

private:
  long index(double x, int j) const
  {
    const double t = std::floor((x - m_lo[j]) / m_cell);
    const double bound = 1099511627776.; // 2^40: far outside any grid, and a long
    return static_cast<long>(t < -bound ? -bound : (t > bound ? bound : (t == t ? t : 0.)));
  }
  static std::uint64_t key(long x, long y, long z)
  {
    // 21 bits per axis (the cells of any mesh this package handles fit).
    const std::uint64_t m = (1u << 21) - 1;
    return ((static_cast<std::uint64_t>(x) & m) << 42) | ((static_cast<std::uint64_t>(y) & m) << 21) |
           (static_cast<std::uint64_t>(z) & m);
  }

  std::vector<std::array<Xyz, 3>> m_triangles;
  std::vector<int> m_patches;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> m_grid;
  Xyz m_lo = {0., 0., 0.};
  double m_cell = 1., m_diagonal = 0., m_tolerance = 0.;
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_BOUNDARY_SURFACE_H
