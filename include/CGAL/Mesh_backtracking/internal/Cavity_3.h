// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_CAVITY_3_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_CAVITY_3_H

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/assertions.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

/*
  A set of cells (by address), for the cells of one cavity: open addressing with linear probing,
  cleared in time proportional to its size. Each region grower has its own, so regions can be
  grown concurrently on the same triangulation without writing to it.
*/
class Cell_mark_set
{
public:
  Cell_mark_set() : m_table(64, nullptr), m_shift(64 - 6) {}

  bool contains(const void* p) const
  {
    for(std::size_t i = slot(p);; i = (i + 1) & (m_table.size() - 1)) {
      if(m_table[i] == p) return true;
      if(m_table[i] == nullptr) return false;
    }
  }

  // Inserts `p` (not in the set).
  void insert(const void* p)
  {
    if(2 * (m_used.size() + 1) > m_table.size()) rehash();
    place(p);
  }

  void clear()
  {
    for(std::size_t i : m_used) m_table[i] = nullptr;
    m_used.clear();
  }

private:
  std::size_t slot(const void* p) const
  {
    // Fibonacci hashing of the address (its low bits are alignment).
    return static_cast<std::size_t>((static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(p)) *
                                     UINT64_C(0x9E3779B97F4A7C15)) >> m_shift);
  }

  void place(const void* p)
  {
    std::size_t i = slot(p);
    while(m_table[i] != nullptr) i = (i + 1) & (m_table.size() - 1);
    m_table[i] = p;
    m_used.push_back(i);
  }

  void rehash()
  {
    std::vector<const void*> items;
    items.reserve(m_used.size());
    for(std::size_t i : m_used) items.push_back(m_table[i]);
    m_table.assign(2 * m_table.size(), nullptr);
    --m_shift;
    m_used.clear();
    for(const void* q : items) place(q);
  }

  std::vector<const void*> m_table;
  std::vector<std::size_t> m_used;
  int m_shift;
};

/*
  The thresholds of a run so far: the base threshold, then the threshold of each raised round up
  to the current one (ascending). A region is accepted only if, at each of them, its new elements
  are no more numerous below it than the elements they replace: a raised round may then not add
  elements below the base threshold or below the threshold of an earlier round (a region
  {0.25, 0.32, 0.32, 0.32} replaced by {0.26, 0.26, 0.36, ...} has one ill element fewer at 0.35
  but one more at 0.3). The counts are kept in vectors of one entry per threshold.
*/
class Run_thresholds
{
public:
  explicit Run_thresholds(double base) : m_t(1, base) {}

  // The threshold of the current round.
  double current() const { return m_t.back(); }
  const std::vector<double>& thresholds() const { return m_t; }

  // The next round's threshold: above the current one it is added; below, the thresholds above it
  // are forgotten (the driver goes back to the base threshold at the end of a run).
  void set(double t)
  {
    while(!m_t.empty() && m_t.back() > t) m_t.pop_back();
    if(m_t.empty() || m_t.back() < t) m_t.push_back(t);
  }

  void reset(std::vector<std::size_t>& counts) const { counts.assign(m_t.size(), 0); }

  // Counts `q` below each threshold it is below.
  void count(double q, std::vector<std::size_t>& counts) const
  {
    for(std::size_t k = m_t.size(); k-- > 0 && q < m_t[k];) ++counts[k];
  }

  // At no threshold more elements of `counts` than of `reference`.
  static bool not_more(const std::vector<std::size_t>& counts, const std::vector<std::size_t>& reference)
  {
    for(std::size_t k = 0; k < counts.size(); ++k)
      if(counts[k] > reference[k]) return false;
    return true;
  }

private:
  std::vector<double> m_t;
};

struct Cavity_options
{
  std::size_t maximum_number_of_expansions = 10;
  Initial_region initial_region = Initial_region::FACET_AND_EDGE_NEIGHBORS;
  Vertex_placement vertex_placement = Vertex_placement::CENTROID;
  bool remesh_from_boundary_vertex = false;
  bool expand_when_not_better = false;
  // When the region grown from `initial_region` is refused, grow it again from the other two
  // initial regions (the element alone, then the facet and edge neighbours) before giving up.
  bool retry_other_initial_regions = false;
  // Before growing a region, try to relocate each vertex of the ill-shaped element: the star of
  // the vertex re-meshed from a better point (tetrahedra only).
  bool relocate_vertices = false;
  double threshold = 0.;
};

// Grows and decides the region of one seed from `options.initial_region`, then, when it is
// refused and `retry_other_initial_regions` is set, from each of the two other initial regions
// (nothing is modified before a region is accepted, so every attempt starts from the same mesh: a
// smaller cavity has fewer boundary facets to see, a larger one a wider kernel). The first
// accepted attempt is kept; when every attempt is refused, the first refusal is returned.
// `grow(kind)` grows and decides the region from the initial region `kind`. Shared by the engines.
template <class Grow>
std::pair<bool, Refusal_reason> grow_from_initial_regions(const Cavity_options& options, Grow grow)
{
  const std::pair<bool, Refusal_reason> res = grow(options.initial_region);
  if(res.first || !options.retry_other_initial_regions) return res;
  for(Initial_region other : {Initial_region::ELEMENT_ONLY, Initial_region::FACET_NEIGHBORS,
                              Initial_region::FACET_AND_EDGE_NEIGHBORS}) {
    if(other == options.initial_region) continue;
    const std::pair<bool, Refusal_reason> again = grow(other);
    if(again.first) return again;
  }
  return res;
}

// The three vertices of a face (their addresses, sorted), to pair the faces of a star.
typedef std::array<const void*, 3> Face_key;

inline bool faces_pair_up(std::vector<Face_key>& keys)
{
  std::sort(keys.begin(), keys.end());
  if(keys.size() % 2 != 0) return false;
  for(std::size_t k = 0; k < keys.size(); k += 2)
    if(keys[k] != keys[k + 1] || (k + 2 < keys.size() && keys[k + 2] == keys[k])) return false;
  return true;
}

// Whether the faces of the star of `apex` over the boundary facets `boundary` of a cavity pair up,
// as the rebuild of the cavity wires them: each face of a new cell that contains the apex (the
// apex and an edge of a boundary facet not incident to the apex), and each boundary facet
// incident to the apex (which stays on the boundary, its outside cell in the place of a new cell),
// must be in exactly two entries. `apex` is the null handle for a new vertex. The boundary of a
// ball always pairs up; the check is made in every build before the mesh is touched, so that a
// defect of the ball test refuses a region instead of wiring the data structure wrongly. `keys`
// is a buffer.
template <class Facet, class Vertex_handle>
bool star_faces_pair_up(const std::vector<Facet>& boundary, Vertex_handle apex, std::vector<Face_key>& keys)
{
  keys.clear();
  const void* a = apex == Vertex_handle() ? nullptr : static_cast<const void*>(&*apex);
  for(const Facet& f : boundary) {
    const int i = f.second;
    if(a != nullptr && f.first->has_vertex(apex) && f.first->index(apex) != i) {
      Face_key key;
      int n = 0;
      for(int k = 0; k < 4; ++k)
        if(k != i) key[n++] = static_cast<const void*>(&*f.first->vertex(k));
      std::sort(key.begin(), key.end());
      keys.push_back(key);
      continue;
    }
    // The new cell: the facet's cell with vertex `i` replaced by the apex; its faces opposite the
    // facet's vertices contain the apex.
    for(int k = 0; k < 4; ++k) {
      if(k == i) continue;
      Face_key key;
      key[0] = a;
      int n = 1;
      for(int j = 0; j < 4; ++j)
        if(j != i && j != k) key[n++] = static_cast<const void*>(&*f.first->vertex(j));
      std::sort(key.begin(), key.end());
      keys.push_back(key);
    }
  }
  return faces_pair_up(keys);
}

/*
  The cavity machinery for tetrahedra, on any CGAL `Triangulation_3` (the triangulation of a
  C3T3 or a plain one). Everything that depends on what the cells mean (domain, subdomains,
  constraints, bookkeeping) is asked of the `Adaptor`:

    typedef Triangulation; typedef Region_index;
    Triangulation& triangulation();
    bool is_changeable(Cell_handle) const;           // finite, inside the domain, selected
    Region_index region(Cell_handle) const;
    bool is_facet_constrained(Cell_handle, int) const;
    bool has_edge_constraints() const;
    bool is_edge_constrained(Vertex_handle, Vertex_handle) const;
    bool has_vertex_constraints() const;
    bool is_vertex_removable(Vertex_handle) const;   // may disappear inside a cavity
    void before_remove(const std::vector<Cell_handle>& cavity);
    void after_insert(Vertex_handle new_vertex_or_null, const std::vector<Cell_handle>& cells,
                      const std::vector<Facet>& facets_on_boundary, const Region_index&);
        // `facets_on_boundary` are the facets of the new cells shared with cells outside the
        // cavity: they keep their meaning, which the adaptor copies from the outside side

  A region is grown and decided by a `Region_grower`, which only reads the triangulation (its
  cavity is a set of cells of its own, not a flag in the TDS): nothing is modified before the
  decision to accept a region, and several growers may work at the same time on regions of the
  same triangulation. `apply()` then replaces an accepted region by its star; it must not run
  concurrently with anything else, and a grower's result is only valid while none of its cells
  has been deleted.
*/
template <class Adaptor, class QualityMeasure>
class Cavity_engine_3
{
public:
  typedef typename Adaptor::Triangulation Tr;
  typedef typename Adaptor::Region_index Region_index;
  typedef typename Tr::Cell_handle Cell_handle;
  typedef Cell_handle Element_handle;
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Facet Facet;
  typedef typename Tr::Geom_traits GT;
  typedef typename GT::Point_3 Bare_point;
  typedef typename Tr::Point Tr_point;
  static constexpr int number_of_neighbors = 4;

  Cavity_engine_3(Adaptor& adaptor, const QualityMeasure& measure, const Cavity_options& options)
    : m_ad(adaptor), m_tr(adaptor.triangulation()), m_q(measure), m_opt(options),
      m_thresholds(options.threshold), m_grower(*this)
  {}
  // The growers point to their engine.
  Cavity_engine_3(const Cavity_engine_3&) = delete;
  Cavity_engine_3& operator=(const Cavity_engine_3&) = delete;

  class Region_grower;

  // ------------------------------------------------------------------ driver interface
  template <class F>
  void for_each_element(F f)
  {
    for_each_changeable_element([&](Cell_handle c) { f(c, quality(c)); });
  }

  // `f(c)` for every changeable cell, without its quality (the parallel mode's scans).
  template <class F>
  void for_each_changeable_element(F f)
  {
    for(auto cit = m_tr.finite_cells_begin(), end = m_tr.finite_cells_end(); cit != end; ++cit) {
      Cell_handle c = cit;
      if(m_ad.is_changeable(c)) f(c);
    }
  }

  double quality(Cell_handle c) const
  {
    std::array<Bare_point, 4> pts = {point(c->vertex(0)), point(c->vertex(1)), point(c->vertex(2)),
                                     point(c->vertex(3))};
    return evaluate(pts);
  }

  // The measure evaluated on the points in a canonical order (sorted, then an even permutation
  // so that the orientation is kept), so that a cell gets the same value whatever the order of
  // its vertices: a star and the cells it replaces are compared without rounding noise, and two
  // configurations can never replace each other back and forth.
  // With `bar`, the value is exact when the measure is above `bar`, and only known to be not above
  // `bar` otherwise (see `evaluate_bounded()`).
  double evaluate(std::array<Bare_point, 4> p,
                  double bar = -(std::numeric_limits<double>::max)()) const
  {
    const auto compare_xyz = m_tr.geom_traits().compare_xyz_3_object();
    bool odd = false;
    for(int i = 1; i < 4; ++i)
      for(int j = i; j > 0 && compare_xyz(p[j], p[j - 1]) == CGAL::SMALLER; --j) {
        std::swap(p[j], p[j - 1]);
        odd = !odd;
      }
    if(odd) std::swap(p[2], p[3]);
    return checked_quality(evaluate_bounded(m_q, p[0], p[1], p[2], p[3], bar, 0), p[0], p[1], p[2], p[3]);
  }

  // The threshold of the options (the driver raises it between rounds of passes); the regions
  // are then decided at every threshold of the run up to it (see `Run_thresholds`).
  void set_threshold(double t)
  {
    m_opt.threshold = t;
    m_thresholds.set(t);
  }

  std::size_t number_of_elements_deleted() const { return m_cells_deleted; }
  std::size_t number_of_elements_created() const { return m_cells_created; }
  std::size_t number_of_vertices_created() const { return m_vertices_created; }
  std::size_t number_of_vertices_removed() const { return m_vertices_removed; }
  std::size_t number_of_regions_without_new_vertex() const { return m_regions_without_new_vertex; }
  std::size_t number_of_relocations() const { return m_relocations; }

  // The sequential step: grow and decide the region of `seed`, and apply it if it is accepted.
  template <class OnRemoved, class OnCreated>
  std::pair<bool, Refusal_reason> try_region(Cell_handle seed, Region_info& info,
                                             OnRemoved on_removed, OnCreated on_created)
  {
    const std::pair<bool, Refusal_reason> res = m_grower.grow(seed, info);
    if(res.first) apply(m_grower, info, on_removed, on_created);
    return res;
  }

  // ------------------------------------------------------------------ concurrent interface
  Region_grower make_grower() const { return Region_grower(*this); }

  // Replaces the accepted region of `g` by its star (sequential).
  template <class OnRemoved, class OnCreated>
  void apply(Region_grower& g, Region_info& info, OnRemoved on_removed, OnCreated on_created)
  {
    for(Cell_handle c : g.m_cells) on_removed(c);
    commit(g, info);
    for(Cell_handle c : m_new_cells) on_created(c, quality(c));
  }

  // ------------------------------------------------------------------ geometry helpers
  Bare_point point(Vertex_handle v) const
  {
    return m_tr.geom_traits().construct_point_3_object()(v->point());
  }

  // Orientation of the tetrahedron made of `c`'s vertices with vertex `i` replaced by `p`.
  CGAL::Orientation orientation_with(Cell_handle c, int i, const Bare_point& p) const
  {
    std::array<Bare_point, 4> pts;
    for(int k = 0; k < 4; ++k) pts[k] = (k == i) ? p : point(c->vertex(k));
    return m_tr.geom_traits().orientation_3_object()(pts[0], pts[1], pts[2], pts[3]);
  }


  /*
    The growth of one region and the decision on it. It reads the triangulation, the adaptor
    and the measure and writes only to its own buffers, which are reused from one region to the
    next (no allocation in the steady state).
  */
  class Region_grower
  {
  public:
    explicit Region_grower(const Cavity_engine_3& engine) : m_e(&engine) {}

    // Grows and decides the region of `seed`: with `relocate_vertices`, first the star of each of
    // its vertices (the first one accepted is kept), then the regions of
    // `grow_from_initial_regions()`.
    std::pair<bool, Refusal_reason> grow(Cell_handle seed, Region_info& info)
    {
      m_read.clear();
      m_relocation = m_e->m_opt.relocate_vertices;
      if(m_relocation)
        for(int k = 0; k < 4; ++k) {
          const std::pair<bool, Refusal_reason> res = grow_vertex_star(seed, seed->vertex(k), info);
          m_read.insert(m_read.end(), m_cells.begin(), m_cells.end());
          if(res.first) return res;
        }
      m_relocation = false;
      return grow_from_initial_regions(m_e->m_opt, [&](Initial_region kind) {
        const std::pair<bool, Refusal_reason> res = grow_and_decide(seed, info, kind);
        m_read.insert(m_read.end(), m_cells.begin(), m_cells.end());
        return res;
      });
    }

    // The cells of the last region grown (the one accepted, or the last one refused).
    const std::vector<Cell_handle>& cells() const { return m_cells; }

    // The cells of every region the last `grow()` grew (a seed makes up to seven attempts: the
    // stars of its four vertices, then up to three initial regions), possibly repeated. Each
    // attempt read its cells and their neighbours (the cells behind its boundary facets): its
    // decision holds as long as none of these cells changed.
    const std::vector<Cell_handle>& cells_read() const { return m_read; }

    // The boundary facets of the last region grown.
    const std::vector<Facet>& boundary() const { return m_boundary; }

  private:
    friend class Cavity_engine_3;

    bool in_cavity(Cell_handle c) const { return m_marks.contains(static_cast<const void*>(&*c)); }

    void add(Cell_handle c)
    {
      m_marks.insert(static_cast<const void*>(&*c));
      m_cells.push_back(c);
    }

    // Would `v` become interior if `n` joined the cavity (every cell around `v` in the cavity)?
    bool would_swallow_vertex(Vertex_handle v, Cell_handle n)
    {
      // Breadth-first walk over the cells around `v`, stopped at the first cell outside.
      m_walk.clear();
      m_walk.push_back(n);
      for(std::size_t k = 0; k < m_walk.size(); ++k) {
        Cell_handle c = m_walk[k];
        const int iv = c->index(v);
        for(int j = 0; j < 4; ++j) {
          if(j == iv) continue;
          Cell_handle m = c->neighbor(j);
          if(m != n && !in_cavity(m)) return false;
          if(std::find(m_walk.begin(), m_walk.end(), m) == m_walk.end()) m_walk.push_back(m);
        }
      }
      return true;
    }

    bool would_swallow_edge(Cell_handle n, int i, int j) const
    {
      auto start = m_e->m_tr.incident_cells(n, i, j);
      auto cc = start;
      do {
        Cell_handle c = cc;
        if(c != n && !in_cavity(c)) return false;
        ++cc;
      } while(cc != start);
      return true;
    }

    bool is_addable(Cell_handle n, const Region_index& r)
    {
      if(m_e->m_tr.is_infinite(n) || in_cavity(n)) return false;
      if(!m_e->m_ad.is_changeable(n) || !(m_e->m_ad.region(n) == r)) return false;
      for(int i = 0; i < 4; ++i)
        if(in_cavity(n->neighbor(i)) && m_e->m_ad.is_facet_constrained(n, i)) return false;
      if(m_e->m_ad.has_vertex_constraints())
        for(int i = 0; i < 4; ++i)
          if(!m_e->m_ad.is_vertex_removable(n->vertex(i)) && would_swallow_vertex(n->vertex(i), n))
            return false;
      if(m_e->m_ad.has_edge_constraints())
        for(int i = 0; i < 3; ++i)
          for(int j = i + 1; j < 4; ++j)
            if(m_e->m_ad.is_edge_constrained(n->vertex(i), n->vertex(j)) && would_swallow_edge(n, i, j))
              return false;
      return true;
    }

    void initial_region(Cell_handle seed, const Region_index& r, Initial_region kind)
    {
      add(seed);
      if(kind == Initial_region::ELEMENT_ONLY) return;
      for(int i = 0; i < 4; ++i) {
        Cell_handle n = seed->neighbor(i);
        if(is_addable(n, r)) add(n);
      }
      if(kind != Initial_region::FACET_AND_EDGE_NEIGHBORS) return;
      // Cells around each edge of the seed, walked from the seed both ways through facets, so the
      // region stays connected through facets and never crosses a constraint.
      for(int i = 0; i < 3; ++i)
        for(int j = i + 1; j < 4; ++j) {
          auto start = m_e->m_tr.incident_cells(seed, i, j);
          for(int dir = 0; dir < 2; ++dir) {
            auto cc = start;
            for(;;) {
              if(dir == 0) ++cc; else --cc;
              Cell_handle c = cc;
              if(c == seed) break;
              if(in_cavity(c)) continue;
              if(!is_addable(c, r)) break;
              add(c);
            }
          }
        }
    }

    void compute_boundary()
    {
      m_boundary.clear();
      for(Cell_handle c : m_cells)
        for(int i = 0; i < 4; ++i)
          if(!in_cavity(c->neighbor(i))) m_boundary.push_back(Facet(c, i));
    }

    // Volume centroid of the cavity (vertex average if the cavity has no volume). It is computed
    // in coordinates relative to a vertex of the cavity and divided by the cavity's extent, so
    // that volumes neither underflow (coordinates around 1e-200) nor overflow (around 1e+200) and
    // keep their precision far from the origin.
    Bare_point centroid() const
    {
      const Bare_point o = m_e->point(m_cells.front()->vertex(0));
      const double ox = CGAL::to_double(o.x()), oy = CGAL::to_double(o.y()), oz = CGAL::to_double(o.z());
      double extent = 0;
      for(Cell_handle c : m_cells)
        for(int k = 0; k < 4; ++k) {
          const Bare_point q = m_e->point(c->vertex(k));
          extent = (std::max)({extent, std::abs(CGAL::to_double(q.x()) - ox), std::abs(CGAL::to_double(q.y()) - oy),
                               std::abs(CGAL::to_double(q.z()) - oz)});
        }
      if(extent > 0 && std::isfinite(extent)) {
        double sx = 0, sy = 0, sz = 0, sv = 0;
        for(Cell_handle c : m_cells) {
          std::array<std::array<double, 3>, 4> u;
          for(int k = 0; k < 4; ++k) {
            const Bare_point q = m_e->point(c->vertex(k));
            u[k] = {(CGAL::to_double(q.x()) - ox) / extent, (CGAL::to_double(q.y()) - oy) / extent,
                    (CGAL::to_double(q.z()) - oz) / extent};
          }
          double e[3][3];
          for(int k = 0; k < 3; ++k)
            for(int d = 0; d < 3; ++d) e[k][d] = u[k + 1][d] - u[0][d];
          const double v = std::abs(e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                                    e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                                    e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]));
          sx += v * (u[0][0] + u[1][0] + u[2][0] + u[3][0]) / 4;
          sy += v * (u[0][1] + u[1][1] + u[2][1] + u[3][1]) / 4;
          sz += v * (u[0][2] + u[1][2] + u[2][2] + u[3][2]) / 4;
          sv += v;
        }
        if(sv > 0) return Bare_point(ox + sx / sv * extent, oy + sy / sv * extent, oz + sz / sv * extent);
      }
      // Degenerate cavity: average of the vertices of the boundary (relative to `o`, as above).
      double n = 0, sx = 0, sy = 0, sz = 0;
      for(const Facet& f : m_boundary)
        for(int k = 0; k < 4; ++k)
          if(k != f.second) {
            const Bare_point p = m_e->point(f.first->vertex(k));
            sx += CGAL::to_double(p.x()) - ox; sy += CGAL::to_double(p.y()) - oy; sz += CGAL::to_double(p.z()) - oz;
            n += 1;
          }
      return Bare_point(ox + sx / n, oy + sy / n, oz + sz / n);
    }

    // Every boundary facet strictly visible from `p` (positive orientation of the new cell).
    bool sees_all(const Bare_point& p)
    {
      for(const Facet& f : m_boundary)
        if(m_e->orientation_with(f.first, f.second, p) != CGAL::POSITIVE) return false;
      return true;
    }

    // The points of every boundary facet's cell, read once per candidate star.
    void cache_boundary_points()
    {
      m_worst_facet = 0;
      m_fpts.resize(m_boundary.size());
      for(std::size_t b = 0; b < m_boundary.size(); ++b)
        for(int k = 0; k < 4; ++k) m_fpts[b][k] = m_e->point(m_boundary[b].first->vertex(k));
    }

    // The quality of the new cell on boundary facet `b` with apex `p` (exact above `bar`, see
    // `evaluate()`).
    double new_quality(std::size_t b, const Bare_point& p,
                       double bar = -(std::numeric_limits<double>::max)()) const
    {
      std::array<Bare_point, 4> pts = m_fpts[b];
      pts[m_boundary[b].second] = p;
      return m_e->evaluate(pts, bar);
    }

    // The worst new cell of the star of `p`; stops as soon as a cell is not better than `bar`.
    // The facets are visited from the one whose cell was the worst at the previous call, which
    // is most often the worst again for a nearby point: the early exit then comes at once. The
    // order changes nothing else (a minimum, or some value not above `bar`).
    double worst_new_quality(const Bare_point& p,
                             double bar = -(std::numeric_limits<double>::max)()) const
    {
      double w = (std::numeric_limits<double>::max)();
      const std::size_t n = m_boundary.size();
      const std::size_t start = m_worst_facet < n ? m_worst_facet : 0;
      std::size_t worst = start;
      for(std::size_t k = 0; k < n; ++k) {
        const std::size_t b = start + k < n ? start + k : start + k - n;
        const double q = new_quality(b, p, bar);
        if(q < w) {
          w = q;
          worst = b;
        }
        if(w <= bar) break;
      }
      m_worst_facet = worst;
      return w;
    }

    // At no threshold of the run more new cells of the star of `p` below it than old cells.
    bool has_no_more_ill_new(const Bare_point& p)
    {
      const Run_thresholds& th = m_e->m_thresholds;
      th.reset(m_ill_new);
      for(std::size_t b = 0; b < m_boundary.size(); ++b) th.count(new_quality(b, p), m_ill_new);
      return Run_thresholds::not_more(m_ill_new, m_ill_old);
    }

    // Local search for a point of the kernel that maximizes the worst new cell, starting from `p`
    // (which sees every boundary facet): a compass search over 14 directions with a shrinking
    // step. Every accepted move is checked with exact predicates.
    Bare_point optimize_point(const Bare_point& p0, double& best)
    {
      Bare_point p = p0;
      best = worst_new_quality(p);
      // The initial step: a quarter of the distance to the nearest boundary vertex (std::hypot
      // neither underflows nor overflows, whatever the scale of the coordinates).
      double h = (std::numeric_limits<double>::max)();
      for(Vertex_handle v : m_bverts) {
        const Bare_point q = m_e->point(v);
        h = (std::min)(h, std::hypot(CGAL::to_double(q.x()) - CGAL::to_double(p.x()),
                                     CGAL::to_double(q.y()) - CGAL::to_double(p.y()),
                                     CGAL::to_double(q.z()) - CGAL::to_double(p.z())));
      }
      if(!(h > 0) || !std::isfinite(h)) return p;
      h *= 0.25;
      // A relocation starts from a vertex the mesh generator placed, most often near a good
      // place: a shorter search (the steps down to h/16, 16 moves at most) finds it for half the
      // cost of a new vertex's search (down to h/64, 48 moves), and as good a mesh.
      const double h_min = m_relocation ? h / 16 : h / 64;
      const int iters = m_relocation ? 16 : 48;
      static const double a = 0.57735026918962573;
      static const double dirs[14][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1},
                                         {0, 0, -1}, {a, a, a}, {-a, -a, -a}, {a, -a, a}, {-a, a, -a},
                                         {a, a, -a}, {-a, -a, a}, {-a, a, a}, {a, -a, -a}};
      int last = 0;
      for(int iter = 0; iter < iters && h >= h_min; ++iter) {
        bool improved = false;
        for(int t = 0; t < 14; ++t) {
          const int d = (last + t) % 14;
          const Bare_point c(CGAL::to_double(p.x()) + h * dirs[d][0], CGAL::to_double(p.y()) + h * dirs[d][1],
                             CGAL::to_double(p.z()) + h * dirs[d][2]);
          const double w = worst_new_quality(c, best);
          if(w > best && sees_all(c)) {
            best = w;
            p = c;
            last = d;
            improved = true;
            break;
          }
        }
        if(!improved) h *= 0.5;
      }
      return p;
    }

    // The boundary of the cavity is a closed, connected 2-manifold of Euler characteristic 2.
    bool is_ball()
    {
      // Local indices of the boundary vertices.
      m_bverts.clear();
      for(const Facet& f : m_boundary)
        for(int k = 0; k < 4; ++k)
          if(k != f.second) m_bverts.push_back(f.first->vertex(k));
      std::sort(m_bverts.begin(), m_bverts.end());
      m_bverts.erase(std::unique(m_bverts.begin(), m_bverts.end()), m_bverts.end());
      auto vid = [&](Vertex_handle v) {
        return static_cast<int>(std::lower_bound(m_bverts.begin(), m_bverts.end(), v) - m_bverts.begin());
      };
      const int F = static_cast<int>(m_boundary.size());
      const int V = static_cast<int>(m_bverts.size());
      m_tris.resize(F);
      for(int t = 0; t < F; ++t) {
        // Consistently oriented triples, so that vertex links can be walked.
        const Facet& f = m_boundary[t];
        for(int j = 0; j < 3; ++j) m_tris[t][j] = vid(f.first->vertex(Tr::vertex_triple_index(f.second, j)));
      }
      // Edges: each must be shared by exactly two facets.
      m_edges.clear();
      for(int t = 0; t < F; ++t)
        for(int a = 0; a < 3; ++a) {
          int u = m_tris[t][a], w = m_tris[t][(a + 1) % 3];
          if(u > w) std::swap(u, w);
          m_edges.push_back({u, w, t});
        }
      std::sort(m_edges.begin(), m_edges.end());
      const int E2 = static_cast<int>(m_edges.size());
      if(E2 % 2 != 0) return false;
      for(int k = 0; k < E2; k += 2) {
        if(m_edges[k][0] != m_edges[k + 1][0] || m_edges[k][1] != m_edges[k + 1][1]) return false;
        if(k + 2 < E2 && m_edges[k + 2][0] == m_edges[k][0] && m_edges[k + 2][1] == m_edges[k][1]) return false;
      }
      const int E = E2 / 2;
      if(V - E + F != 2) return false;
      // Connected: union-find over facets through their edges.
      m_uf.resize(F);
      for(int t = 0; t < F; ++t) m_uf[t] = t;
      auto find = [&](int x) {
        while(m_uf[x] != x) { m_uf[x] = m_uf[m_uf[x]]; x = m_uf[x]; }
        return x;
      };
      int components = F;
      for(int k = 0; k < E2; k += 2) {
        const int a = find(m_edges[k][2]), b = find(m_edges[k + 1][2]);
        if(a != b) { m_uf[a] = b; --components; }
      }
      if(components != 1) return false;
      // Vertex links are single cycles: around each vertex, count the facets (= link edges) and
      // walk the link; a pinched vertex has a link made of several cycles.
      for(int v = 0; v < V; ++v) {
        m_link.clear();
        for(int t = 0; t < F; ++t)
          for(int a = 0; a < 3; ++a)
            if(m_tris[t][a] == v) m_link.push_back({m_tris[t][(a + 1) % 3], m_tris[t][(a + 2) % 3]});
        // Walk: the link is oriented (consistent orientation), follow next = entry starting at end.
        int start = m_link[0].first, cur = m_link[0].second, steps = 1;
        while(cur != start && steps <= static_cast<int>(m_link.size())) {
          bool found = false;
          for(const auto& e : m_link)
            if(e.first == cur) { cur = e.second; found = true; break; }
          if(!found) return false;
          ++steps;
        }
        if(cur != start || steps != static_cast<int>(m_link.size())) return false;
      }
      return true;
    }

    std::pair<bool, Refusal_reason> grow_and_decide(Cell_handle seed, Region_info& info, Initial_region kind)
    {
      m_cells.clear();
      m_marks.clear();
      const Region_index r = m_e->m_ad.region(seed);
      initial_region(seed, r, kind);
      std::size_t expansions = 0;
      for(;;) {
        compute_boundary();
        info.size = m_cells.size();
        info.expansions = expansions;
        const Bare_point c = centroid();
        m_failing.clear();
        for(const Facet& f : m_boundary)
          if(m_e->orientation_with(f.first, f.second, c) != CGAL::POSITIVE) m_failing.push_back(f);

        if(m_failing.empty()) {
          if(!is_ball()) return std::make_pair(false, Refusal_reason::NOT_A_BALL);
          std::pair<bool, Refusal_reason> res = decide(c, info);
          if(res.first || !m_e->m_opt.expand_when_not_better || expansions >= m_e->m_opt.maximum_number_of_expansions)
            return res;
          // Not better: grow behind the facets of the worst new cells, worst first.
          m_order.clear();
          for(std::size_t b = 0; b < m_boundary.size(); ++b) m_order.emplace_back(new_quality(b, m_point), b);
          std::sort(m_order.begin(), m_order.end());
          Cell_handle next;
          for(const auto& e : m_order) {
            Cell_handle n = m_boundary[e.second].first->neighbor(m_boundary[e.second].second);
            if(is_addable(n, r)) { next = n; break; }
          }
          if(next == Cell_handle()) return res;
          add(next);
          ++expansions;
          continue;
        }
        if(expansions >= m_e->m_opt.maximum_number_of_expansions)
          return std::make_pair(false, Refusal_reason::STEP_CAP_REACHED);

        // The cells behind the failing facets, the one behind most failing facets first.
        m_behind.clear();
        for(const Facet& f : m_failing) {
          Cell_handle n = f.first->neighbor(f.second);
          auto it = std::find_if(m_behind.begin(), m_behind.end(), [&](const auto& e) { return e.first == n; });
          if(it == m_behind.end()) m_behind.emplace_back(n, 1);
          else ++it->second;
        }
        std::stable_sort(m_behind.begin(), m_behind.end(),
                         [](const auto& a, const auto& b) { return a.second > b.second; });
        Cell_handle next;
        for(const auto& e : m_behind)
          if(is_addable(e.first, r)) { next = e.first; break; }
        if(next == Cell_handle()) {
          // Internal alternative elements: the cells behind the other facets of the cavity cells
          // that own a failing facet, which move the centre away from the blocking facet.
          for(const Facet& f : m_failing) {
            for(int j = 0; j < 4 && next == Cell_handle(); ++j) {
              if(j == f.second) continue;
              Cell_handle n = f.first->neighbor(j);
              if(is_addable(n, r)) next = n;
            }
            if(next != Cell_handle()) break;
          }
        }
        if(next == Cell_handle()) return std::make_pair(false, Refusal_reason::BLOCKED_BY_CONSTRAINTS);
        add(next);
        ++expansions;
      }
    }

    // The relocation of a vertex `v` of the seed: the region is the star of `v` (every cell
    // around it), and its search starts from `v` itself, which sees every boundary facet (the
    // cells around it are positive). Refused when a cell of the star may not change (a
    // constraint, another subdomain, the outside, a vertex that must stay).
    std::pair<bool, Refusal_reason> grow_vertex_star(Cell_handle seed, Vertex_handle v, Region_info& info)
    {
      m_cells.clear();
      m_marks.clear();
      if(m_e->m_ad.has_vertex_constraints() && !m_e->m_ad.is_vertex_removable(v))
        return std::make_pair(false, Refusal_reason::BLOCKED_BY_CONSTRAINTS);
      const Region_index r = m_e->m_ad.region(seed);
      add(seed);
      for(std::size_t k = 0; k < m_cells.size(); ++k) {
        Cell_handle c = m_cells[k];
        const int iv = c->index(v);
        for(int j = 0; j < 4; ++j) {
          if(j == iv) continue;
          Cell_handle n = c->neighbor(j);
          if(in_cavity(n)) continue;
          if(!is_addable(n, r)) return std::make_pair(false, Refusal_reason::BLOCKED_BY_CONSTRAINTS);
          add(n);
        }
      }
      compute_boundary();
      info.size = m_cells.size();
      info.expansions = 0;
      const Bare_point c = m_e->point(v);
      if(!sees_all(c) || !is_ball()) return std::make_pair(false, Refusal_reason::NOT_A_BALL);
      return decide(c, info);
    }

    std::pair<bool, Refusal_reason> decide(const Bare_point& c, Region_info& info)
    {
      const Run_thresholds& th = m_e->m_thresholds;
      double worst_old = (std::numeric_limits<double>::max)();
      th.reset(m_ill_old);
      for(Cell_handle cell : m_cells) {
        const double q = m_e->quality(cell);
        worst_old = (std::min)(worst_old, q);
        th.count(q, m_ill_old);
      }
      info.worst_old_quality = worst_old;

      cache_boundary_points();
      Bare_point p = c;
      double worst_new = worst_new_quality(p);
      if(m_e->m_opt.vertex_placement == Vertex_placement::OPTIMIZED) p = optimize_point(c, worst_new);
      m_apex = Vertex_handle();
      m_point = p;
      bool ok = worst_new > worst_old && has_no_more_ill_new(p);

      if(m_e->m_opt.remesh_from_boundary_vertex) {
        // A star from an existing boundary vertex that sees every facet not incident to it.
        Vertex_handle best_v;
        double best_w = ok ? worst_new : worst_old;
        // Candidates in the lexicographic order of their points, not of their addresses, so that
        // ties are broken the same way whatever the memory layout of the triangulation.
        m_candidates.assign(m_bverts.begin(), m_bverts.end());
        std::sort(m_candidates.begin(), m_candidates.end(), [this](Vertex_handle a, Vertex_handle b) {
          return m_e->m_tr.geom_traits().compare_xyz_3_object()(m_e->point(a), m_e->point(b)) == CGAL::SMALLER;
        });
        for(Vertex_handle v : m_candidates) {
          const Bare_point pv = m_e->point(v);
          double w = (std::numeric_limits<double>::max)();
          th.reset(m_ill_new);
          bool valid = true;
          for(std::size_t b = 0; b < m_boundary.size(); ++b) {
            const Facet& f = m_boundary[b];
            if(f.first->has_vertex(v) && f.first->index(v) != f.second) continue; // incident facet
            const double q = new_quality(b, pv, best_w);
            if(q <= best_w) { valid = false; break; }
            if(m_e->orientation_with(f.first, f.second, pv) != CGAL::POSITIVE) { valid = false; break; }
            th.count(q, m_ill_new);
            w = (std::min)(w, q);
            if(w <= best_w) { valid = false; break; }
          }
          if(valid && w > best_w && Run_thresholds::not_more(m_ill_new, m_ill_old)) { best_w = w; best_v = v; }
        }
        if(best_v != Vertex_handle()) {
          m_apex = best_v;
          worst_new = best_w;
          ok = true;
        }
      }
      info.worst_new_quality = worst_new;
      if(!ok) return std::make_pair(false, Refusal_reason::NOT_BETTER);
      if(!star_faces_pair_up(m_boundary, m_apex, m_face_keys))
        return std::make_pair(false, Refusal_reason::FACES_NOT_PAIRED);
      return std::make_pair(true, Refusal_reason::NOT_BETTER);
    }


    const Cavity_engine_3* m_e;
    Cell_mark_set m_marks;
    std::vector<Cell_handle> m_cells, m_walk, m_read;
    std::vector<Face_key> m_face_keys;
    std::vector<Facet> m_boundary, m_failing;
    std::vector<std::pair<Cell_handle, int>> m_behind;
    std::vector<Vertex_handle> m_bverts, m_candidates;
    std::vector<std::array<int, 3>> m_tris, m_edges;
    std::vector<int> m_uf;
    std::vector<std::pair<int, int>> m_link;
    std::vector<std::array<Bare_point, 4>> m_fpts;
    std::vector<std::pair<double, std::size_t>> m_order;
    std::vector<std::size_t> m_ill_old, m_ill_new; // counts below each threshold of the run
    mutable std::size_t m_worst_facet = 0; // where worst_new_quality() starts (a hint)
    Vertex_handle m_apex;
    Bare_point m_point;
    bool m_relocation = false; // the region accepted is the star of a vertex of the seed
  };

private:
  // Replaces the cavity by the star of the apex (the new point, or an existing boundary vertex).
  void commit(Region_grower& g, Region_info& /*info*/)
  {
    auto& tds = m_tr.tds();
    const Region_index r = m_ad.region(g.m_cells.front());

    // Interior vertices of the cavity: vertices of cavity cells not on a boundary facet.
    g.m_bverts.clear();
    for(const Facet& f : g.m_boundary)
      for(int k = 0; k < 4; ++k)
        if(k != f.second) g.m_bverts.push_back(f.first->vertex(k));
    std::sort(g.m_bverts.begin(), g.m_bverts.end());
    g.m_bverts.erase(std::unique(g.m_bverts.begin(), g.m_bverts.end()), g.m_bverts.end());
    m_interior.clear();
    for(Cell_handle c : g.m_cells)
      for(int k = 0; k < 4; ++k) {
        Vertex_handle v = c->vertex(k);
        if(!std::binary_search(g.m_bverts.begin(), g.m_bverts.end(), v) &&
           std::find(m_interior.begin(), m_interior.end(), v) == m_interior.end())
          m_interior.push_back(v);
      }

    // The outside side of every boundary facet, read before anything is deleted.
    m_outside.clear();
    for(const Facet& f : g.m_boundary) {
      Cell_handle n = f.first->neighbor(f.second);
      m_outside.emplace_back(n, n->index(f.first));
    }

    m_ad.before_remove(g.m_cells);

    const bool new_vertex = (g.m_apex == Vertex_handle());
    if(g.m_relocation) ++m_relocations;
    Vertex_handle apex = g.m_apex;
    if(new_vertex) {
      apex = tds.create_vertex();
      apex->set_point(Tr_point(g.m_point));
      ++m_vertices_created;
    } else {
      ++m_regions_without_new_vertex;
    }

    // Create the new cells: one per boundary facet not incident to the apex.
    m_new_cells.clear();
    m_faces.clear();
    m_new_outside.clear();
    m_outside_faces.clear();
    for(std::size_t b = 0; b < g.m_boundary.size(); ++b) {
      const Facet& f = g.m_boundary[b];
      const Cell_handle c = f.first;
      const int i = f.second;
      if(!new_vertex && c->has_vertex(apex) && c->index(apex) != i) {
        // A facet incident to the apex stays on the boundary: it will be matched by the faces of
        // the new cells that contain it.
        register_face(m_outside[b].first, m_outside[b].second, c, i);
        m_outside_faces.push_back(Facet(m_outside[b].first, m_outside[b].second));
        continue;
      }
      std::array<Vertex_handle, 4> vs;
      for(int k = 0; k < 4; ++k) vs[k] = (k == i) ? apex : c->vertex(k);
      Cell_handle nc = tds.create_cell(vs[0], vs[1], vs[2], vs[3]);
      m_new_cells.push_back(nc);
      tds.set_adjacency(nc, i, m_outside[b].first, m_outside[b].second);
      m_new_outside.push_back(Facet(nc, i));
      for(int k = 0; k < 4; ++k)
        if(k != i) register_new_face(nc, k);
    }
    // Match the faces that contain the apex (they pair up: `star_faces_pair_up()` accepted the
    // region).
    std::sort(m_faces.begin(), m_faces.end(),
              [](const Face_entry& a, const Face_entry& b) { return a.key < b.key; });
    CGAL_assertion(m_faces.size() % 2 == 0);
    for(std::size_t k = 0; k + 1 < m_faces.size(); k += 2) {
      CGAL_assertion(m_faces[k].key == m_faces[k + 1].key);
      tds.set_adjacency(m_faces[k].cell, m_faces[k].index, m_faces[k + 1].cell, m_faces[k + 1].index);
    }
    for(Cell_handle nc : m_new_cells)
      for(int k = 0; k < 4; ++k) nc->vertex(k)->set_cell(nc);
    // The faces of new cells matched with an outside cell (boundary facets incident to the apex).
    for(const Facet& of : m_outside_faces) {
      Cell_handle nc = of.first->neighbor(of.second);
      m_new_outside.push_back(Facet(nc, nc->index(of.first)));
    }

    m_cells_deleted += g.m_cells.size();
    m_cells_created += m_new_cells.size();
    for(Cell_handle c : g.m_cells) tds.delete_cell(c);
    for(Vertex_handle v : m_interior) {
      tds.delete_vertex(v);
      ++m_vertices_removed;
    }
    m_ad.after_insert(new_vertex ? apex : Vertex_handle(), m_new_cells, m_new_outside, r);
#ifdef CGAL_MESH_BACKTRACKING_CHECK_EXPENSIVE
    // Local checks of the new cells (a global `is_valid()` would also test the Euler relation
    // of the whole TDS, which fails on triangulations of domains that are not balls).
    for(Cell_handle nc : m_new_cells) {
      for(int k = 0; k < 4; ++k) {
        Cell_handle n = nc->neighbor(k);
        CGAL_assertion(n != Cell_handle() && n->has_neighbor(nc));
        CGAL_assertion(n->neighbor(n->index(nc)) == nc);
        CGAL_assertion(nc->vertex(k)->cell()->has_vertex(nc->vertex(k)));
      }
      CGAL_assertion(m_tr.is_infinite(nc) || orientation_with(nc, 0, point(nc->vertex(0))) == CGAL::POSITIVE);
    }
#endif
  }

  struct Face_entry
  {
    std::array<const void*, 3> key;
    Cell_handle cell;
    int index;
  };

  void register_new_face(Cell_handle nc, int k)
  {
    Face_entry e;
    int idx = 0;
    for(int j = 0; j < 4; ++j)
      if(j != k) e.key[idx++] = static_cast<const void*>(&*nc->vertex(j));
    std::sort(e.key.begin(), e.key.end());
    e.cell = nc;
    e.index = k;
    m_faces.push_back(e);
  }

  // The outside cell `n` (facet `j`) of a boundary facet (c, i) incident to the apex.
  void register_face(Cell_handle n, int j, Cell_handle c, int i)
  {
    Face_entry e;
    int idx = 0;
    for(int k = 0; k < 4; ++k)
      if(k != i) e.key[idx++] = static_cast<const void*>(&*c->vertex(k));
    std::sort(e.key.begin(), e.key.end());
    e.cell = n;
    e.index = j;
    m_faces.push_back(e);
  }


  Adaptor& m_ad;
  Tr& m_tr;
  QualityMeasure m_q;
  Cavity_options m_opt;
  Run_thresholds m_thresholds;
  Region_grower m_grower; // the sequential steps' grower

  // Buffers of `commit()`, reused from one region to the next.
  std::vector<Cell_handle> m_new_cells;
  std::vector<Facet> m_new_outside, m_outside_faces;
  std::vector<std::pair<Cell_handle, int>> m_outside;
  std::vector<Vertex_handle> m_interior;
  std::vector<Face_entry> m_faces;

  std::size_t m_cells_deleted = 0, m_cells_created = 0, m_vertices_created = 0, m_vertices_removed = 0,
              m_regions_without_new_vertex = 0, m_relocations = 0;
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_CAVITY_3_H
