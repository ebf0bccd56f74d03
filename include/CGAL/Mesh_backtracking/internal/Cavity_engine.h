// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_CAVITY_ENGINE_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_CAVITY_ENGINE_H

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/internal/Boundary_surface.h>
#include <CGAL/Mesh_backtracking/internal/Element_set.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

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

// The options of the cavity procedure (filled from the named parameters by `run_backtracking()`).
struct Cavity_options
{
  std::size_t maximum_number_of_expansions = Default_settings::maximum_number_of_expansions_3;
  Initial_region initial_region = Default_settings::initial_region;
  Vertex_placement vertex_placement = Default_settings::vertex_placement;
  bool remesh_from_boundary_vertex = Default_settings::do_remesh_from_boundary_vertex;
  bool expand_when_not_better = Default_settings::do_expand_when_not_better;
  // When the region grown from `initial_region` is refused, grow it again from the other two
  // initial regions (the element alone, then the facet and ridge neighbours) before giving up.
  bool retry_other_initial_regions = Default_settings::do_retry_other_initial_regions;
  // Before growing a region, try to relocate each vertex of the ill-shaped element: the star of
  // the vertex re-meshed from a better point.
  bool relocate_vertices = Default_settings::do_relocate_vertices;
  // Before anything else (tetrahedra), try to remove each edge of the ill-shaped element: its ring
  // of cells re-meshed by the best triangulation of the ring (Klincsek's dynamic programming).
  bool remove_edges = Default_settings::do_remove_edges;
  // With them, the multi-face removals through each facet of the ill-shaped element (the 2-3 flip
  // for one face).
  bool remove_faces = Default_settings::do_remove_faces;
  // Tetrahedra: with `Boundary_mode::TOLERANCE`, the moves of boundary vertices on their patch,
  // when every other way to re-mesh around an ill-shaped element is refused.
  Boundary_mode boundary_mode = Default_settings::boundary_mode;
  double boundary_tolerance = Default_settings::boundary_tolerance;
  double threshold = 0.;
};

// The result of an adaptor's topology check of a cavity.
enum class Cavity_topology
{
  BALL,       // a ball (a disk for triangles): a star fills it
  REPAIRABLE, // pinched or holed: growing it may make it a ball
  NOT_A_BALL
};

// The keys of the vertices of a face of a star (sorted), to pair the faces up.
template <int D>
using Face_key = std::array<std::uint64_t, D>;

template <int D>
bool keys_pair_up(std::vector<Face_key<D>>& keys)
{
  std::sort(keys.begin(), keys.end());
  if(keys.size() % 2 != 0) return false;
  for(std::size_t k = 0; k < keys.size(); k += 2)
    if(keys[k] != keys[k + 1] || (k + 2 < keys.size() && keys[k + 2] == keys[k])) return false;
  return true;
}

// Whether the faces of the star of `apex` over the boundary facets `boundary` of a cavity pair up,
// as a rebuild wires them: each face of a new element that contains the apex (the apex and a ridge
// of a boundary facet not incident to the apex), and each boundary facet incident to the apex
// (which stays on the boundary, its outside element in the place of a new element), must be in
// exactly two entries. `apex` is the null vertex for a new vertex. The boundary of a ball always
// pairs up; the check is made in every build before the mesh is touched, so that a defect of the
// topology check refuses a region instead of wiring the mesh wrongly. `keys` is a buffer.
template <class Adaptor, class Facet, class Vertex>
bool star_faces_pair_up(const Adaptor& ad, const std::vector<Facet>& boundary, Vertex apex,
                        std::vector<Face_key<Adaptor::dimension>>& keys)
{
  constexpr int N = Adaptor::dimension + 1;
  keys.clear();
  const bool new_vertex = apex == ad.null_vertex();
  const std::uint64_t a = new_vertex ? 0 : Adaptor::vertex_key(apex);
  for(const Facet& f : boundary) {
    const int i = f.second;
    int ia = -1;
    if(!new_vertex)
      for(int k = 0; k < N; ++k)
        if(ad.vertex(f.first, k) == apex) ia = k;
    if(ia >= 0 && ia != i) {
      Face_key<Adaptor::dimension> key;
      int n = 0;
      for(int k = 0; k < N; ++k)
        if(k != i) key[n++] = Adaptor::vertex_key(ad.vertex(f.first, k));
      std::sort(key.begin(), key.end());
      keys.push_back(key);
      continue;
    }
    // The new element: the facet's element with vertex `i` replaced by the apex; its faces
    // opposite the facet's vertices contain the apex.
    for(int k = 0; k < N; ++k) {
      if(k == i) continue;
      Face_key<Adaptor::dimension> key;
      key[0] = a;
      int n = 1;
      for(int j = 0; j < N; ++j)
        if(j != i && j != k) key[n++] = Adaptor::vertex_key(ad.vertex(f.first, j));
      std::sort(key.begin(), key.end());
      keys.push_back(key);
    }
  }
  return keys_pair_up<Adaptor::dimension>(keys);
}

/*
  The back-tracking procedure on one region, for every kind of simplex mesh: growth of the cavity
  until its centre sees every boundary facet, the topology check, the search for the new point,
  the re-meshing from a boundary vertex, the relocation of a vertex and the decision. It is
  written once; what depends on the mesh is asked of the `Adaptor` (one per mesh kind):

    static constexpr int dimension;            // 3: tetrahedra, 2: triangles (2D or surfaces)
    static constexpr int number_of_ridges;     // 6 (the edges of a tetrahedron), 3 (the vertices of a triangle)
    typedef Element; Vertex; Point (the mesh's); Plane_point (where visibility is decided);
    typedef Region_index; Frame (a region's plane); Topology (the topology check's buffers);
    typedef Element_hash;
    static constexpr bool has_plane_map;       // false: Plane_point is Point, to_plane() the identity
    static constexpr bool checks_stars;        // is_star_valid()/is_star_close()/can_connect() matter
    Element null_element() const; Vertex null_vertex() const;
    static std::uint64_t element_key(Element); static std::uint64_t vertex_key(Vertex);  // not 0
    template <class F> void for_each_element(F) const;   // f(e) for every changeable element
    bool is_changeable(Element) const;         // false for the null and infinite elements
    Region_index region(Element) const;
    Vertex vertex(Element, int k) const;       // k in [0, dimension], positively oriented
    Element neighbor(Element, int i) const;    // across the facet opposite vertex i (maybe null)
    Point point(Vertex) const;
    CGAL::Comparison_result compare(const Point&, const Point&) const;   // lexicographic
    bool is_facet_constrained(Element, int i) const;
    bool has_vertex_constraints() const; bool is_vertex_removable(Vertex) const;
    bool has_ridge_constraints() const; bool is_ridge_constrained(Element, int r) const;
    void ring(Element, int r, std::vector<Element>&) const;  // elements around ridge r, cyclic,
        // from the element, null in a gap; ridges: the 6 edges of a tetrahedron (`ridge_vertices`),
        // the 3 vertices of a triangle
    bool set_frame(const std::vector<Element>& cells, Frame&) const;   // false: no plane
    Plane_point to_plane(const Frame&, const Point&) const;
    bool realize(const Frame&, const Plane_point&, Point&, Plane_point&) const;
        // the point a new vertex would have for a point of the plane, and its image
    CGAL::Orientation orientation(const std::array<Plane_point, dimension + 1>&) const;  // exact
    Cavity_topology check_topology(const std::vector<Element>& cells,
                                   const std::vector<std::pair<Element, int>>& boundary,
                                   Topology&) const;
        // fills `Topology::vertices` (the boundary vertices, each once) and, for a repairable
        // cavity, `Topology::pinched` (the vertices where it is pinched)
    template <class Star> bool is_star_valid(const Frame&, const Star&) const;  // cheap checks
    template <class Star> bool is_star_close(const Frame&, const Star&) const;  // costly checks
    bool can_connect(Vertex, Vertex, const std::vector<Element>& cells) const;
    std::size_t commit(const std::vector<Element>& cells, const std::vector<std::pair<Element, int>>& boundary,
                       const Topology&, Vertex apex_or_null, const Point& new_point,
                       std::vector<Element>& new_elements);
        // replaces the cavity by the star; returns the number of vertices removed

  A region is grown and decided by a `Region_grower`, which only reads the mesh (its cavity is a
  set of elements of its own): nothing is modified before the decision to accept a region, and
  several growers may work at the same time on regions of the same mesh. `apply()` then replaces
  an accepted region by its star; it must not run concurrently with anything else, and a grower's
  result is only valid while none of its elements has been deleted.
*/
template <class Adaptor, class QualityMeasure>
class Cavity_engine
{
public:
  static constexpr int D = Adaptor::dimension;
  static constexpr int N = D + 1; // vertices (and facets) of an element
  static constexpr int number_of_neighbors = N;
  typedef typename Adaptor::Element Element_handle;
  typedef typename Adaptor::Element Element;
  typedef typename Adaptor::Vertex Vertex;
  typedef typename Adaptor::Point Point;
  typedef typename Adaptor::Plane_point Plane_point;
  typedef typename Adaptor::Region_index Region_index;
  typedef typename Adaptor::Frame Frame;
  typedef typename Adaptor::Topology Topology;
  typedef typename Adaptor::Element_hash Element_hash;
  typedef std::pair<Element, int> Facet;
  typedef std::array<Point, N> Points;
  typedef std::array<Plane_point, N> Plane_points;

  Cavity_engine(Adaptor& adaptor, const QualityMeasure& measure, const Cavity_options& options)
    : m_ad(adaptor), m_q(measure), m_opt(options), m_thresholds(options.threshold), m_grower(*this)
  {
    if constexpr(D == 3)
      if(m_opt.boundary_mode == Boundary_mode::TOLERANCE) build_boundary_surface();
  }
  // The growers point to their engine.
  Cavity_engine(const Cavity_engine&) = delete;
  Cavity_engine& operator=(const Cavity_engine&) = delete;

  class Region_grower;

  // ------------------------------------------------------------------ driver interface
  template <class F>
  void for_each_element(F f)
  {
    m_ad.for_each_element([&](Element e) { f(e, quality(e)); });
  }

  // `f(e)` for every changeable element, without its quality (the parallel mode's scans).
  template <class F>
  void for_each_changeable_element(F f)
  {
    m_ad.for_each_element(f);
  }

  Element neighbor(Element e, int i) const { return m_ad.neighbor(e, i); }

  double quality(Element e) const
  {
    Points p;
    for(int k = 0; k < N; ++k) p[k] = m_ad.point(m_ad.vertex(e, k));
    return evaluate(p);
  }

  // The measure evaluated on the points in a canonical order (sorted, then an even permutation
  // so that the orientation is kept), so that an element gets the same value whatever the order
  // of its vertices: a star and the elements it replaces are compared without rounding noise, and
  // two configurations can never replace each other back and forth.
  // With `bar`, the value is exact when the measure is above `bar`, and only known to be not above
  // `bar` otherwise (see `evaluate_bounded()`).
  double evaluate(Points p, double bar = -(std::numeric_limits<double>::max)()) const
  {
    bool odd = false;
    for(int i = 1; i < N; ++i)
      for(int j = i; j > 0 && m_ad.compare(p[j], p[j - 1]) == CGAL::SMALLER; --j) {
        std::swap(p[j], p[j - 1]);
        odd = !odd;
      }
    if(odd) std::swap(p[N - 2], p[N - 1]);
    if constexpr(D == 3)
      return checked_quality(evaluate_bounded(m_q, p[0], p[1], p[2], p[3], bar, 0), p[0], p[1], p[2], p[3]);
    else {
      (void)bar;
      return checked_quality(m_q(p[0], p[1], p[2]), p[0], p[1], p[2]);
    }
  }

  // The threshold of the options (the driver raises it between rounds of passes); the regions
  // are then decided at every threshold of the run up to it (see `Run_thresholds`).
  void set_threshold(double t)
  {
    m_opt.threshold = t;
    m_thresholds.set(t);
  }

  std::size_t number_of_elements_deleted() const { return m_deleted; }
  std::size_t number_of_elements_created() const { return m_created; }
  std::size_t number_of_vertices_created() const { return m_vertices_created; }
  std::size_t number_of_vertices_removed() const { return m_vertices_removed; }
  std::size_t number_of_regions_without_new_vertex() const { return m_regions_without_new_vertex; }
  std::size_t number_of_relocations() const { return m_relocations; }
  std::size_t number_of_edge_removals() const { return m_edge_removals; }
  std::size_t number_of_multi_face_removals() const { return m_face_removals; }
  std::size_t number_of_vertex_removals() const { return m_vertex_removals; }
  std::size_t number_of_boundary_vertex_moves() const { return m_boundary_moves; }
  // With `Boundary_mode::TOLERANCE`: the input boundary the moves stay near (empty otherwise).
  const Boundary_surface& boundary_surface() const { return m_surface; }

  // Whether a refused decision depends only on the elements its growth read, their neighbours and
  // the thresholds (tetrahedra; on a surface, a star from a boundary vertex also looks at the edges
  // around that vertex): the driver may then reuse it while none of them changed.
  static constexpr bool has_local_decisions = (D == 3);
  // The elements the last sequential decision read (see `Region_grower::cells_read()`).
  const std::vector<Element>& last_cells_read() const { return m_grower.cells_read(); }

  // The sequential step: grow and decide the region of `seed`, and apply it if it is accepted.
  template <class OnRemoved, class OnCreated>
  std::pair<bool, Refusal_reason> try_region(Element seed, Region_info& info, OnRemoved on_removed,
                                             OnCreated on_created)
  {
    const std::pair<bool, Refusal_reason> res = m_grower.grow(seed, info);
    if(res.first) apply(m_grower, info, on_removed, on_created);
    return res;
  }

  // Vertex removal (tetrahedra), after the passes: a vertex of a cell of `around` whose star is
  // changeable, in one region and free of constraints is removed when its star, re-meshed from one
  // of its link vertices (the collapse of one of its edges), is accepted as a region is: every new
  // cell better than the worst cell of the star, and no more new cells below any threshold of the
  // run. The vertices go in the lexicographic order of their points; those of the new cells of a
  // removal are tried next. `stop()` is asked every 256 vertices (the time limit).
  static constexpr bool can_remove_vertices = (D == 3);

  template <class Stop, class OnRemoved, class OnCreated>
  void remove_vertices(const std::vector<Element>& around, Stop stop, OnRemoved on_removed, OnCreated on_created)
  {
    if constexpr(D == 3) {
      std::vector<Vertex> todo;
      for(Element c : around)
        for(int k = 0; k < N; ++k) todo.push_back(m_ad.vertex(c, k));
      const auto by_key = [](Vertex x, Vertex y) { return Adaptor::vertex_key(x) < Adaptor::vertex_key(y); };
      std::sort(todo.begin(), todo.end(), by_key);
      todo.erase(std::unique(todo.begin(), todo.end()), todo.end());
      std::sort(todo.begin(), todo.end(), [this](Vertex x, Vertex y) {
        return m_ad.compare(m_ad.point(x), m_ad.point(y)) == CGAL::SMALLER;
      });
      // Keys of the vertices waiting in `todo`, and of those removed (no vertex is created here,
      // so no key is reused).
      std::unordered_set<std::uint64_t> queued, removed;
      for(Vertex v : todo) queued.insert(Adaptor::vertex_key(v));
      for(std::size_t i = 0; i < todo.size(); ++i) {
        if(i % 256 == 0 && stop()) break;
        const Vertex v = todo[i];
        const std::uint64_t key = Adaptor::vertex_key(v);
        queued.erase(key);
        if(removed.count(key) != 0) continue;
        const Element seed = m_ad.incident_element(v);
        if(!m_ad.is_changeable(seed)) continue;
        Region_info info;
        if(!m_grower.remove_vertex(seed, v, info).first) continue;
        removed.insert(key);
        apply(m_grower, info, on_removed, on_created);
        for(Element c : m_new)
          for(int k = 0; k < N; ++k) {
            const Vertex w = m_ad.vertex(c, k);
            const std::uint64_t wk = Adaptor::vertex_key(w);
            if(removed.count(wk) == 0 && queued.insert(wk).second) todo.push_back(w);
          }
      }
    }
  }

  // ------------------------------------------------------------------ concurrent interface
  Region_grower make_grower() const { return Region_grower(*this); }

  // Replaces the accepted region of `g` by its star (sequential).
  template <class OnRemoved, class OnCreated>
  void apply(Region_grower& g, Region_info& /*info*/, OnRemoved on_removed, OnCreated on_created)
  {
    for(Element c : g.m_cells) on_removed(c);
    m_new.clear();
    if constexpr(D == 3)
      if(g.m_boundary_move) {
        // The same cells, their vertex moved: the cells of the domain are reported as new.
        m_ad.move_vertex(g.m_apex, g.m_point);
        ++m_boundary_moves;
        ++m_regions_without_new_vertex;
        m_new.assign(g.m_cells.begin(), g.m_cells.begin() + static_cast<std::ptrdiff_t>(g.m_star_inside));
        for(Element c : m_new) on_created(c, quality(c));
        return;
      }
    const bool new_vertex = g.m_apex == m_ad.null_vertex() && !g.m_explicit;
    m_vertices_removed += commit(g);
    if(g.m_explicit) ++(g.m_face_removal ? m_face_removals : m_edge_removals);
    m_deleted += g.m_cells.size();
    m_created += m_new.size();
    if(g.m_vertex_removal) ++m_vertex_removals;
    else if(new_vertex) ++m_vertices_created;
    else ++m_regions_without_new_vertex;
    if(g.m_relocation) ++m_relocations;
    for(Element c : m_new) on_created(c, quality(c));
  }

  // Replaces the accepted region of `g` by the star of its apex or point, or by its tetrahedra
  // (an edge removal). Returns the number of vertices removed.
  std::size_t commit(Region_grower& g)
  {
    if constexpr(D == 3)
      if(g.m_explicit) return m_ad.commit_cells(g.m_cells, g.m_boundary, g.m_tets, m_new);
    return m_ad.commit(g.m_cells, g.m_boundary, g.m_topology, g.m_apex, g.m_point, m_new);
  }

  const Adaptor& adaptor() const { return m_ad; }

  /*
    The growth of one region and the decision on it. It reads the mesh, the adaptor and the
    measure and writes only to its own buffers, which are reused from one region to the next (no
    allocation in the steady state).
  */
  class Region_grower
  {
  public:
    explicit Region_grower(const Cavity_engine& engine) : m_e(&engine), m_ad(&engine.m_ad) {}

    // Grows and decides the region of `seed`: with `relocate_vertices`, first the star of each of
    // its vertices (the first one accepted is kept), then the region grown from the initial
    // region, and, when it is refused and `retry_other_initial_regions` is set, from each of the
    // two other initial regions (nothing is modified before a region is accepted, so every
    // attempt starts from the same mesh: a smaller cavity has fewer boundary facets to see, a
    // larger one a wider kernel). The first accepted attempt is kept; when every attempt is
    // refused, the first refusal of the initial regions is returned.
    std::pair<bool, Refusal_reason> grow(Element seed, Region_info& info)
    {
      m_read.clear();
      m_explicit = false;
      m_face_removal = false;
      m_relocation = false;
      m_vertex_removal = false;
      m_boundary_move = false;
      // A removal whose new cells all reach the current threshold is kept at once; a lesser one
      // only when the relocations and the regions refuse the seed.
      bool removal = false;
      if constexpr(D == 3)
        if(m_e->m_opt.remove_edges || m_e->m_opt.remove_faces) {
          removal = remove_best_edge(seed, info);
          if(removal && (info.worst_new_quality >= m_e->m_thresholds.current()))
            return std::make_pair(true, Refusal_reason::NOT_BETTER);
          m_explicit = false;
          m_face_removal = false;
        }
      const std::pair<bool, Refusal_reason> res = grow_without_removal(seed, info);
      if constexpr(D == 3)
        if(!res.first && removal) {
          remove_best_edge(seed, info);
          return std::make_pair(true, Refusal_reason::NOT_BETTER);
        }
      return res;
    }

    // `grow()` after the removals.
    std::pair<bool, Refusal_reason> grow_without_removal(Element seed, Region_info& info)
    {
      m_relocation = m_e->m_opt.relocate_vertices;
      if(m_relocation)
        for(int k = 0; k < N; ++k) {
          const std::pair<bool, Refusal_reason> res = grow_vertex_star(seed, m_ad->vertex(seed, k), info);
          m_read.insert(m_read.end(), m_cells.begin(), m_cells.end());
          if(res.first) return res;
        }
      m_relocation = false;
      const Cavity_options& o = m_e->m_opt;
      m_seen_regions.clear();
      const std::pair<bool, Refusal_reason> res = attempt(seed, info, o.initial_region);
      if(res.first) return res;
      if(o.retry_other_initial_regions)
        for(Initial_region other : {Initial_region::ELEMENT_ONLY, Initial_region::FACET_NEIGHBORS,
                                    Initial_region::FACET_AND_EDGE_NEIGHBORS}) {
          if(other == o.initial_region) continue;
          const std::pair<bool, Refusal_reason> again = attempt(seed, info, other);
          if(again.first) return again;
        }
      // The boundary moves last: a region that keeps the boundary's points is preferred.
      if constexpr(D == 3)
        if(m_e->m_moves) {
          const Region_info first = info;
          for(int k = 0; k < N; ++k) {
            const std::pair<bool, Refusal_reason> moved = move_boundary_vertex(seed, m_ad->vertex(seed, k), info);
            m_read.insert(m_read.end(), m_cells.begin(), m_cells.end());
            if(moved.first) return moved;
          }
          m_boundary_move = false;
          info = first;
        }
      return res;
    }

    // The removal of the vertex `v` of `seed` (see `Cavity_engine::remove_vertices()`): its star,
    // re-meshed from one of its link vertices.
    std::pair<bool, Refusal_reason> remove_vertex(Element seed, Vertex v, Region_info& info)
    {
      m_read.clear();
      m_explicit = false;
      m_face_removal = false;
      m_relocation = false;
      m_vertex_removal = true;
      m_boundary_move = false;
      return grow_vertex_star(seed, v, info);
    }

    // The elements of the last region grown (the one accepted, or the last one refused).
    const std::vector<Element>& cells() const { return m_cells; }

    // The elements of every region the last `grow()` grew (up to N + 3 attempts: the stars of the
    // seed's vertices, then the initial regions), possibly repeated. Each attempt read its
    // elements and their neighbours (behind its boundary facets): its decision holds as long as
    // none of these elements changed.
    const std::vector<Element>& cells_read() const { return m_read; }

    // The boundary facets of the last region grown.
    const std::vector<Facet>& boundary() const { return m_boundary; }

  private:
    friend class Cavity_engine;

    std::pair<bool, Refusal_reason> attempt(Element seed, Region_info& info, Initial_region kind)
    {
      const std::pair<bool, Refusal_reason> res = grow_and_decide(seed, info, kind);
      m_read.insert(m_read.end(), m_cells.begin(), m_cells.end());
      return res;
    }

    // ---------------------------------------------------------------- membership and growth
    bool in_cavity(Element e) const
    {
      return e != m_ad->null_element() && m_marks.contains(Adaptor::element_key(e));
    }

    void add(Element e)
    {
      m_marks.insert(Adaptor::element_key(e));
      m_cells.push_back(e);
      m_set_hash += mix(Adaptor::element_key(e));
    }

    // A hash of a key (splitmix64's finalizer); their sum identifies a set of elements whatever
    // the order they were added in.
    static std::uint64_t mix(std::uint64_t x)
    {
      x += 0x9e3779b97f4a7c15ULL;
      x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
      x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
      return x ^ (x >> 31);
    }

    static int index_of(const Adaptor& ad, Element e, Vertex v)
    {
      for(int k = 0; k < N; ++k)
        if(ad.vertex(e, k) == v) return k;
      return -1;
    }

    // Would `v` become interior if `n` joined the cavity (every element around `v` in it)?
    bool would_swallow_vertex(Vertex v, Element n)
    {
      // Breadth-first walk over the elements around `v`, stopped at the first one outside.
      m_walk.clear();
      m_walk.push_back(n);
      for(std::size_t k = 0; k < m_walk.size(); ++k) {
        const Element c = m_walk[k];
        const int iv = index_of(*m_ad, c, v);
        for(int j = 0; j < N; ++j) {
          if(j == iv) continue;
          const Element m = m_ad->neighbor(c, j);
          if(m != n && !in_cavity(m)) return false;
          if(std::find(m_walk.begin(), m_walk.end(), m) == m_walk.end()) m_walk.push_back(m);
        }
      }
      return true;
    }

    bool would_swallow_ridge(Element n, int r)
    {
      m_ad->ring(n, r, m_ring);
      for(Element c : m_ring)
        if(c != n && !in_cavity(c)) return false;
      return true;
    }

    bool is_addable(Element n, const Region_index& r)
    {
      if(!m_ad->is_changeable(n) || in_cavity(n) || !(m_ad->region(n) == r)) return false;
      for(int i = 0; i < N; ++i)
        if(in_cavity(m_ad->neighbor(n, i)) && m_ad->is_facet_constrained(n, i)) return false;
      if(m_ad->has_vertex_constraints())
        for(int i = 0; i < N; ++i) {
          const Vertex v = m_ad->vertex(n, i);
          if(!m_ad->is_vertex_removable(v) && would_swallow_vertex(v, n)) return false;
        }
      if(m_ad->has_ridge_constraints())
        for(int k = 0; k < Adaptor::number_of_ridges; ++k)
          if(m_ad->is_ridge_constrained(n, k) && would_swallow_ridge(n, k)) return false;
      return true;
    }

    void initial_region(Element seed, const Region_index& r, Initial_region kind)
    {
      add(seed);
      if(kind == Initial_region::ELEMENT_ONLY) return;
      for(int i = 0; i < N; ++i) {
        const Element n = m_ad->neighbor(seed, i);
        if(is_addable(n, r)) add(n);
      }
      if(kind != Initial_region::FACET_AND_EDGE_NEIGHBORS) return;
      // The elements around each ridge of the seed (edges of a tetrahedron, vertices of a
      // triangle), walked from the seed both ways through facets, so that the region stays
      // connected through facets and never crosses a constraint.
      // (`m_ring_walk`: `is_addable()` uses `m_ring`.)
      for(int k = 0; k < Adaptor::number_of_ridges; ++k) {
        m_ad->ring(seed, k, m_ring_walk);
        const std::size_t n = m_ring_walk.size();
        for(std::size_t i = 1; i < n; ++i) {
          const Element c = m_ring_walk[i];
          if(in_cavity(c)) continue;
          if(!is_addable(c, r)) break;
          add(c);
        }
        for(std::size_t i = n - 1; i >= 1; --i) {
          const Element c = m_ring_walk[i];
          if(in_cavity(c)) continue;
          if(!is_addable(c, r)) break;
          add(c);
        }
      }
    }

    void compute_boundary()
    {
      m_boundary.clear();
      for(Element c : m_cells)
        for(int i = 0; i < N; ++i)
          if(!in_cavity(m_ad->neighbor(c, i))) m_boundary.push_back(Facet(c, i));
    }

    // A neighbour that makes a pinched or holed cavity closer to a ball: the one across the
    // boundary with the most facets on the cavity, preferring the ones that touch the vertices
    // the topology check reported.
    Element repair_candidate(const Region_index& r)
    {
      Element best = m_ad->null_element();
      int best_score = 0;
      for(const Facet& f : m_boundary) {
        const Element n = m_ad->neighbor(f.first, f.second);
        if(!is_addable(n, r)) continue;
        int score = 0;
        for(int k = 0; k < N; ++k) {
          if(in_cavity(m_ad->neighbor(n, k))) ++score;
          if(std::find(m_topology.pinched.begin(), m_topology.pinched.end(), m_ad->vertex(n, k)) !=
             m_topology.pinched.end())
            score += 2;
        }
        if(score > best_score) {
          best_score = score;
          best = n;
        }
      }
      return best;
    }

    // ---------------------------------------------------------------- geometry
    Plane_point plane(const Point& p) const
    {
      if constexpr(Adaptor::has_plane_map) return m_ad->to_plane(m_frame, p);
      else return p;
    }

    static Plane_point make_plane_point(const std::array<double, D>& x)
    {
      if constexpr(D == 3) return Plane_point(x[0], x[1], x[2]);
      else return Plane_point(x[0], x[1]);
    }

    static std::array<double, D> coordinates(const Plane_point& p)
    {
      if constexpr(D == 3) return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      else return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
    }

    // Orientation of the element of facet `f` with the vertex opposite the facet replaced by `p`
    // (read from the mesh).
    CGAL::Orientation orientation_with(const Facet& f, const Plane_point& p) const
    {
      Plane_points pts;
      for(int k = 0; k < N; ++k) pts[k] = (k == f.second) ? p : plane(m_ad->point(m_ad->vertex(f.first, k)));
      return m_ad->orientation(pts);
    }

    // Volume (area) centroid of the cavity in the plane, or the average of its boundary vertices
    // if the cavity has no volume there. It is computed in coordinates relative to a vertex of the
    // cavity and divided by the cavity's extent, so that volumes neither underflow (coordinates
    // around 1e-200) nor overflow (around 1e+200) and keep their precision far from the origin.
    Plane_point centroid() const
    {
      const std::array<double, D> o = coordinates(plane(m_ad->point(m_ad->vertex(m_cells.front(), 0))));
      double extent = 0;
      for(Element c : m_cells)
        for(int k = 0; k < N; ++k) {
          const std::array<double, D> q = coordinates(plane(m_ad->point(m_ad->vertex(c, k))));
          for(int d = 0; d < D; ++d) extent = (std::max)(extent, std::abs(q[d] - o[d]));
        }
      if(extent > 0 && std::isfinite(extent)) {
        std::array<double, D> s;
        s.fill(0.);
        double sv = 0;
        for(Element c : m_cells) {
          std::array<std::array<double, D>, N> u;
          for(int k = 0; k < N; ++k) {
            const std::array<double, D> q = coordinates(plane(m_ad->point(m_ad->vertex(c, k))));
            for(int d = 0; d < D; ++d) u[k][d] = (q[d] - o[d]) / extent;
          }
          double e[D][D];
          for(int k = 0; k < D; ++k)
            for(int d = 0; d < D; ++d) e[k][d] = u[k + 1][d] - u[0][d];
          double v;
          if constexpr(D == 3)
            v = std::abs(e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                         e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]));
          else
            v = std::abs(e[0][0] * e[1][1] - e[0][1] * e[1][0]);
          for(int d = 0; d < D; ++d) {
            double t = u[0][d];
            for(int k = 1; k < N; ++k) t += u[k][d];
            s[d] += v * t / N;
          }
          sv += v;
        }
        if(sv > 0) {
          std::array<double, D> x;
          bool finite = true;
          for(int d = 0; d < D; ++d) {
            x[d] = o[d] + s[d] / sv * extent;
            finite = finite && std::isfinite(x[d]);
          }
          if(finite) return make_plane_point(x);
        }
      }
      // Degenerate cavity (or coordinates so far apart that their differences overflow): the
      // average of the vertices of the boundary facets, summed as q / n so that it stays finite.
      double n = 0;
      for(const Facet& f : m_boundary)
        for(int k = 0; k < N; ++k)
          if(k != f.second) n += 1;
      std::array<double, D> x;
      x.fill(0.);
      for(const Facet& f : m_boundary)
        for(int k = 0; k < N; ++k)
          if(k != f.second) {
            const std::array<double, D> q = coordinates(plane(m_ad->point(m_ad->vertex(f.first, k))));
            for(int d = 0; d < D; ++d) x[d] += q[d] / n;
          }
      return make_plane_point(x);
    }

    // Whether every coordinate of `p` is finite (the exact predicates need it).
    bool is_finite(const Plane_point& p) const
    {
      for(double x : coordinates(p))
        if(!std::isfinite(x)) return false;
      return true;
    }

    // Every boundary facet strictly visible from `p` (positive orientation of the new element).
    bool sees_all(const Plane_point& p) const
    {
      for(std::size_t b = 0; b < m_boundary.size(); ++b)
        if(orientation_cached(b, p) != CGAL::POSITIVE) return false;
      return true;
    }

    // The points of every boundary facet's element, read once per decision.
    void cache_boundary_points()
    {
      m_worst_facet = 0;
      m_fpts.resize(m_boundary.size());
      if constexpr(Adaptor::has_plane_map) m_fppts.resize(m_boundary.size());
      for(std::size_t b = 0; b < m_boundary.size(); ++b)
        for(int k = 0; k < N; ++k) {
          m_fpts[b][k] = m_ad->point(m_ad->vertex(m_boundary[b].first, k));
          if constexpr(Adaptor::has_plane_map) m_fppts[b][k] = plane(m_fpts[b][k]);
        }
    }

    const Plane_points& cached_plane_points(std::size_t b) const
    {
      if constexpr(Adaptor::has_plane_map) return m_fppts[b];
      else return m_fpts[b];
    }

    CGAL::Orientation orientation_cached(std::size_t b, const Plane_point& p) const
    {
      Plane_points pts = cached_plane_points(b);
      pts[m_boundary[b].second] = p;
      return m_ad->orientation(pts);
    }

    // The quality of the new element on boundary facet `b` with apex `p` (exact above `bar`, see
    // `evaluate()`).
    double new_quality(std::size_t b, const Point& p, double bar = -(std::numeric_limits<double>::max)()) const
    {
      Points pts = m_fpts[b];
      pts[m_boundary[b].second] = p;
      return m_e->evaluate(pts, bar);
    }

    // Whether boundary facet `b` is incident to the vertex `v` (which then stays on the boundary
    // of a star of `v`).
    bool is_incident(std::size_t b, Vertex v) const
    {
      const int k = index_of(*m_ad, m_boundary[b].first, v);
      return k >= 0 && k != m_boundary[b].second;
    }

    // The worst new element of the star of `p`; stops as soon as an element is not better than
    // `bar`. The facets are visited from the one whose element was the worst at the previous
    // call, which is most often the worst again for a nearby point: the early exit then comes at
    // once. The order changes nothing else (a minimum, or some value not above `bar`).
    double worst_new_quality(const Point& p, double bar = -(std::numeric_limits<double>::max)()) const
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

    // At no threshold of the run more new elements of the star of the new point `p` below it
    // than old elements.
    bool has_no_more_ill_new(const Point& p)
    {
      const Run_thresholds& th = m_e->m_thresholds;
      th.reset(m_ill_new);
      for(std::size_t b = 0; b < m_boundary.size(); ++b) th.count(new_quality(b, p), m_ill_new);
      return Run_thresholds::not_more(m_ill_new, m_ill_old);
    }

  public:
    // The new elements of a candidate star, for the adaptor's checks: `size()` elements, each
    // with its points (`points(k)`, in the mesh; `plane_points(k)`, in the plane) and the index
    // of the apex among them (`apex_index(k)`).
    class Star
    {
    public:
      // (The facets are listed in a buffer of the grower, reused from one candidate to the next.)
      Star(const Region_grower& g, const Point& p, const Plane_point& pp, Vertex apex)
        : m_g(g), m_p(p), m_pp(pp), m_facets(g.m_star_facets)
      {
        m_facets.clear();
        const bool any = apex == g.m_ad->null_vertex();
        for(std::size_t b = 0; b < g.m_boundary.size(); ++b)
          if(any || !g.is_incident(b, apex)) m_facets.push_back(b);
      }
      std::size_t size() const { return m_facets.size(); }
      int apex_index(std::size_t k) const { return m_g.m_boundary[m_facets[k]].second; }
      Points points(std::size_t k) const
      {
        Points pts = m_g.m_fpts[m_facets[k]];
        pts[apex_index(k)] = m_p;
        return pts;
      }
      Plane_points plane_points(std::size_t k) const
      {
        Plane_points pts = m_g.cached_plane_points(m_facets[k]);
        pts[apex_index(k)] = m_pp;
        return pts;
      }
      const Point& apex() const { return m_p; }
      const Plane_point& plane_apex() const { return m_pp; }
      bool is_new_vertex() const { return m_facets.size() == m_g.m_boundary.size(); }

    private:
      const Region_grower& m_g;
      Point m_p;
      Plane_point m_pp;
      std::vector<std::size_t>& m_facets;
    };

  private:
    bool is_star_valid(const Point& p, const Plane_point& pp, Vertex apex) const
    {
      if constexpr(Adaptor::checks_stars) return m_ad->is_star_valid(m_frame, Star(*this, p, pp, apex));
      else {
        (void)p, (void)pp, (void)apex;
        return true;
      }
    }

    bool is_star_close(const Point& p, const Plane_point& pp, Vertex apex) const
    {
      if constexpr(Adaptor::checks_stars) return m_ad->is_star_close(m_frame, Star(*this, p, pp, apex));
      else {
        (void)p, (void)pp, (void)apex;
        return true;
      }
    }

    // A star from the boundary vertex `v` must not make an edge that already exists outside the
    // cavity (on a surface; in the plane and in space, a diagonal of a star-shaped region cannot
    // be an edge outside of it).
    bool connects(Vertex v) const
    {
      if constexpr(Adaptor::checks_stars) {
        for(Vertex w : m_topology.vertices) {
          if(w == v) continue;
          // `v` and `w` on one boundary facet: their edge is kept, not made.
          bool kept = false;
          for(std::size_t b = 0; b < m_boundary.size() && !kept; ++b)
            kept = is_incident(b, v) && is_incident(b, w);
          if(!kept && !m_ad->can_connect(v, w, m_cells)) return false;
        }
      }
      (void)v;
      return true;
    }

    // Local search for a point of the kernel that maximizes the worst new element, from `p` (whose
    // star is valid): a compass search over 14 directions in space, 8 in the plane, with a
    // shrinking step. Every candidate is realized and checked with exact predicates like the
    // first one.
    double optimize_point(Point& p, Plane_point& pp)
    {
      double best = worst_new_quality(p);
      // The initial step: a quarter of the distance to the nearest boundary vertex (std::hypot
      // neither underflows nor overflows, whatever the scale of the coordinates).
      const std::array<double, D> x0 = coordinates(pp);
      double h = (std::numeric_limits<double>::max)();
      for(Vertex v : m_topology.vertices) {
        const std::array<double, D> q = coordinates(plane(m_ad->point(v)));
        if constexpr(D == 3) h = (std::min)(h, std::hypot(q[0] - x0[0], q[1] - x0[1], q[2] - x0[2]));
        else h = (std::min)(h, std::hypot(q[0] - x0[0], q[1] - x0[1]));
      }
      if(!(h > 0) || !std::isfinite(h)) return best;
      h *= 0.25;
      // A relocation starts from a vertex the mesh generator placed, most often near a good
      // place: a shorter search (the steps down to h/16, 16 moves at most) finds it for half the
      // cost of a new vertex's search (down to h/64, 48 moves), and as good a mesh.
      const double h_min = m_relocation ? h / 16 : h / 64;
      const int iters = m_relocation ? 16 : 48;
      static const double a = 0.57735026918962573;
      static const double dirs3[14][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1},
                                          {0, 0, -1}, {a, a, a}, {-a, -a, -a}, {a, -a, a}, {-a, a, -a},
                                          {a, a, -a}, {-a, -a, a}, {-a, a, a}, {a, -a, -a}};
      constexpr int ndirs = D == 3 ? 14 : 8;
      int last = 0;
      for(int iter = 0; iter < iters && h >= h_min; ++iter) {
        bool improved = false;
        const std::array<double, D> x = coordinates(pp);
        for(int t = 0; t < ndirs; ++t) {
          const int d = (last + t) % ndirs;
          std::array<double, D> y;
          bool finite = true;
          for(int k = 0; k < D; ++k) {
            y[k] = x[k] + h * (D == 3 ? dirs3[d][k] : compass_2[d][k % 2]);
            finite = finite && std::isfinite(y[k]);
          }
          if(!finite) continue;
          Point cp;
          Plane_point cpp;
          if constexpr(Adaptor::has_plane_map) {
            if(!m_ad->realize(m_frame, make_plane_point(y), cp, cpp)) continue;
          } else {
            cp = make_plane_point(y);
            cpp = cp;
          }
          const double w = worst_new_quality(cp, best);
          if(w > best && sees_all(cpp) && is_star_valid(cp, cpp, m_ad->null_vertex())) {
            best = w;
            p = cp;
            pp = cpp;
            last = d;
            improved = true;
            break;
          }
        }
        if(!improved) h *= 0.5;
      }
      return best;
    }

    // ---------------------------------------------------------------- edge removal
    // A face of a tetrahedron, for fills_ring(): a new tetrahedron's, or an old cell's on the
    // boundary of the cavity (`old`).
    struct Oriented_face
    {
      std::array<std::uint64_t, 3> key;
      int side; // which side of the face the tetrahedron lies on (see `oriented_face()`)
      bool old;
      bool operator<(const Oriented_face& o) const
      {
        return key < o.key || (key == o.key && (side < o.side || (side == o.side && old < o.old)));
      }
    };

    // The largest ring of an edge removal (Klincsek's dynamic programming is cubic in it).
    static constexpr std::size_t maximum_ring = 10;

    // Tries the removal of each edge of `seed` and, with `remove_faces`, the multi-face removal
    // through each of its facets, and keeps the best acceptable one (its cells in `m_cells`, its
    // boundary in `m_boundary`, its tetrahedra in `m_tets`, `m_explicit` set).
    bool remove_best_edge(Element seed, Region_info& info)
    {
      constexpr double refused = -(std::numeric_limits<double>::max)();
      double best = refused;
      int best_op = -1; // 0..5: an edge; 6..9: a facet
      const int ops = Adaptor::number_of_ridges + (m_e->m_opt.remove_faces ? N : 0);
      const int first = m_e->m_opt.remove_edges ? 0 : Adaptor::number_of_ridges;
      for(int op = first; op < ops; ++op) {
        const double q = op < Adaptor::number_of_ridges ? remove_edge(seed, op)
                                                       : remove_faces(seed, op - Adaptor::number_of_ridges);
        m_read.insert(m_read.end(), m_cells.begin(), m_cells.end());
        if(q > best) {
          best = q;
          best_op = op;
          m_best_tets = m_tets;
        }
      }
      if(best_op < 0) return false;
      // Its cells and boundary again.
      const double again = best_op < Adaptor::number_of_ridges ? remove_edge(seed, best_op)
                                                               : remove_faces(seed, best_op - Adaptor::number_of_ridges);
      CGAL_assertion(again == best);
      CGAL_USE(again);
      m_tets = m_best_tets;
      m_explicit = true;
      m_face_removal = best_op >= Adaptor::number_of_ridges;
      m_apex = m_ad->null_vertex();
      info.size = m_cells.size();
      info.expansions = 0;
      info.worst_old_quality = m_ring_worst;
      info.worst_new_quality = best;
      return true;
    }

    // The face of the tetrahedron `t` (positively oriented) opposite to its vertex `k`: its vertex
    // keys sorted, and 0 or 1 by the side of the face, in that order, the tetrahedron lies on. Two
    // tetrahedra on a face lie on opposite sides of it exactly when their sides differ.
    template <class Vertices>
    Oriented_face oriented_face(const Vertices& t, int k, bool old) const
    {
      Oriented_face f;
      int idx = 0;
      for(int j = 0; j < 4; ++j)
        if(j != k) f.key[idx++] = Adaptor::vertex_key(t[j]);
      int parity = 0; // of the sort of the three keys
      for(int i = 0; i < 3; ++i)
        for(int j = i + 1; j < 3; ++j)
          if(f.key[j] < f.key[i]) parity ^= 1;
      std::sort(f.key.begin(), f.key.end());
      // The orientation of (the other vertices in order, t[k]) is that of t times (-1)^(3-k).
      f.side = (k + 1 + parity) % 2;
      f.old = old;
      return f;
    }

    // The removal of the edge `r` of `seed`: its ring of cells (all changeable, of the seed's
    // region, the edge and the facets between them not constrained, at most `maximum_ring`) is
    // replaced by two tetrahedra on each triangle of the best triangulation of the polygon of the
    // ring's vertices, one towards each end of the edge (Klincsek's dynamic programming, which
    // maximizes the worst new tetrahedron). Every new tetrahedron is positively oriented (exact
    // predicates), and their faces pair up with one another and with the ring's boundary facets
    // from the right sides (fills_ring()): the new cells fill the ring exactly. Returns the worst
    // new quality when the removal is acceptable (better than the worst cell of the ring, and no
    // more cells below any threshold of the run), else minus the largest double. The new
    // tetrahedra are in `m_tets`.
    double remove_edge(Element seed, int r)
    {
      constexpr double refused = -(std::numeric_limits<double>::max)();
      m_cells.clear();
      m_marks.clear();
      m_tets.clear();
      if(m_ad->has_ridge_constraints() && m_ad->is_ridge_constrained(seed, r)) return refused;
      m_ad->ring(seed, r, m_ring);
      const std::size_t n = m_ring.size();
      if(n < 3 || n > maximum_ring) return refused;
      const Region_index reg = m_ad->region(seed);
      const Vertex a = m_ad->vertex(seed, Adaptor::ridge_vertices(r)[0]);
      const Vertex b = m_ad->vertex(seed, Adaptor::ridge_vertices(r)[1]);
      for(Element c : m_ring) {
        if(!m_ad->is_changeable(c) || !(m_ad->region(c) == reg) || in_cavity(c)) return refused;
        add(c);
      }
      if(has_constrained_inner_facet()) return refused;
      compute_boundary();
      // The ring polygon: each cell (a, b, x, y), positively oriented, links x to y.
      m_links.clear();
      for(Element c : m_cells) {
        Vertex x = m_ad->null_vertex(), y = m_ad->null_vertex();
        for(int k = 0; k < N; ++k) {
          const Vertex v = m_ad->vertex(c, k);
          if(v == a || v == b) continue;
          (x == m_ad->null_vertex() ? x : y) = v;
        }
        if(m_ad->orientation({m_ad->point(a), m_ad->point(b), m_ad->point(x), m_ad->point(y)}) != CGAL::POSITIVE)
          std::swap(x, y);
        m_links.emplace_back(x, y);
      }
      m_polygon.clear();
      Vertex v = m_links.front().first;
      for(std::size_t k = 0; k < n; ++k) {
        m_polygon.push_back(v);
        auto it = std::find_if(m_links.begin(), m_links.end(), [v](const std::pair<Vertex, Vertex>& l) { return l.first == v; });
        if(it == m_links.end()) return refused;
        v = it->second;
      }
      if(v != m_polygon.front()) return refused;
      const double worst_old = scan_old_cells();
      m_ring_worst = worst_old;
      // The two tetrahedra on the triangle (i, j, k) of the polygon: (vi, vj, vk, b) and
      // (vj, vi, vk, a), or their mirror images for `flip`; their worst quality, or `refused` when
      // one is not positively oriented.
      std::array<Vertex, 4> t1, t2;
      auto pair_of = [&](std::size_t i, std::size_t j, std::size_t k, bool flip) {
        const Vertex vi = m_polygon[i], vj = m_polygon[j], vk = m_polygon[k];
        t1 = {vi, vj, vk, flip ? a : b};
        t2 = {vj, vi, vk, flip ? b : a};
        Points p1, p2;
        for(int q = 0; q < 4; ++q) {
          p1[q] = m_ad->point(t1[q]);
          p2[q] = m_ad->point(t2[q]);
        }
        if(m_ad->orientation(p1) != CGAL::POSITIVE || m_ad->orientation(p2) != CGAL::POSITIVE) return refused;
        return (std::min)(m_e->evaluate(p1), m_e->evaluate(p2));
      };
      double best = refused;
      for(bool flip : {false, true}) {
        // m_dp[i*n + j]: the best worst tetrahedron over the triangulations of the sub-polygon
        // i..j (i < j); m_split[i*n + j]: the apex of the triangle on (i, j) that reaches it.
        m_dp.assign(n * n, (std::numeric_limits<double>::max)());
        m_split.assign(n * n, -1);
        for(std::size_t len = 2; len < n; ++len)
          for(std::size_t i = 0; i + len < n; ++i) {
            const std::size_t j = i + len;
            double bij = refused;
            for(std::size_t k = i + 1; k < j; ++k) {
              const double sub = (std::min)(m_dp[i * n + k], m_dp[k * n + j]);
              if(!(sub > bij) || !(sub > worst_old)) continue;
              const double w = (std::min)(sub, pair_of(i, k, j, flip));
              if(w > bij) {
                bij = w;
                m_split[i * n + j] = static_cast<int>(k);
              }
            }
            m_dp[i * n + j] = bij;
          }
        const double w = m_dp[n - 1];
        if(!(w > worst_old) || !(w > best)) continue;
        // The triangulation, from the splits.
        m_tets.clear();
        m_stack.assign(1, std::make_pair(std::size_t(0), n - 1));
        bool complete = true;
        while(!m_stack.empty()) {
          const std::pair<std::size_t, std::size_t> e = m_stack.back();
          m_stack.pop_back();
          if(e.second - e.first < 2) continue;
          const int k = m_split[e.first * n + e.second];
          if(k < 0) {
            complete = false;
            break;
          }
          pair_of(e.first, std::size_t(k), e.second, flip);
          m_tets.push_back(t1);
          m_tets.push_back(t2);
          m_stack.emplace_back(e.first, std::size_t(k));
          m_stack.emplace_back(std::size_t(k), e.second);
        }
        if(!complete || !fills_ring()) continue;
        if(!tets_have_no_more_ill()) continue;
        best = w;
        m_best_flip_tets = m_tets;
      }
      m_tets.clear();
      if(best == refused) return refused;
      m_tets = m_best_flip_tets;
      return best;
    }

    // ---------------------------------------------------------------- multi-face removal
    // A face sandwiched between the two apices `a` and `b` of a multi-face removal: the cells
    // (a, face) and (b, face), its vertices (`ca`'s other three), the face of the search tree it
    // was reached from (and through which of its edges), and, per edge (opposite `v[k]`), the next
    // sandwiched face (-1: none) and the best worst cell of the removal below it.
    struct Sandwiched_face
    {
      Element ca, cb;
      std::array<Vertex, 3> v;
      int parent, parent_edge;
      std::array<int, 3> child;
      std::array<bool, 3> go;
      double value;
    };

    static int ridge_of(int i, int j)
    {
      for(int r = 0; r < Adaptor::number_of_ridges; ++r) {
        const std::array<int, 2>& e = Adaptor::ridge_vertices(r);
        if((e[0] == i && e[1] == j) || (e[0] == j && e[1] == i)) return r;
      }
      return -1;
    }

    // The cell across the facet of `c` opposite its vertex `w`, when it may join a removal of the
    // seed's region: changeable, of region `reg`, the facet between them not constrained, not yet
    // in the removal.
    Element joinable_neighbor(Element c, Vertex w, const Region_index& reg) const
    {
      const int iw = index_of(*m_ad, c, w);
      const Element n = m_ad->neighbor(c, iw);
      if(n == m_ad->null_element() || !m_ad->is_changeable(n) || !(m_ad->region(n) == reg) ||
         m_ad->is_facet_constrained(c, iw))
        return m_ad->null_element();
      return n;
    }

    // The vertex of `c` that is none of `x`, `y` and `z`.
    Vertex other_vertex(Element c, Vertex x, Vertex y, Vertex z) const
    {
      for(int k = 0; k < N; ++k) {
        const Vertex v = m_ad->vertex(c, k);
        if(v != x && v != y && v != z) return v;
      }
      return m_ad->null_vertex();
    }

    // The multi-face removal through the facet `i` of `seed` (the inverse of an edge removal, the
    // 2-3 flip for a single face): `a` is the seed's vertex `i`, `b` the vertex across the facet.
    // The faces sandwiched between them (each face of two cells (a, face) and (b, face)) are found
    // from the facet through their edges, at most `maximum_ring` - 2 of them; the cells on a
    // connected set of them are replaced by one tetrahedron (a, b, e) per edge e of the set's
    // polygon, all around the new edge ab. The set is the one whose worst new tetrahedron is best
    // (dynamic programming on the tree of the search, after Shewchuk): below every face, each of
    // its edges is either an edge of the polygon or leads to the next face. Every new tetrahedron
    // is positively oriented (exact predicates), their faces pair up with one another and with the
    // boundary facets (fills_ring()), and every vertex of the cells replaced is a vertex of a new
    // one. Returns the worst new quality when the removal is acceptable, as `remove_edge()`.
    double remove_faces(Element seed, int i)
    {
      constexpr double refused = -(std::numeric_limits<double>::max)();
      m_cells.clear();
      m_marks.clear();
      m_tets.clear();
      const Region_index reg = m_ad->region(seed);
      const Vertex a = m_ad->vertex(seed, i);
      const Element cb0 = joinable_neighbor(seed, a, reg);
      if(cb0 == m_ad->null_element()) return refused;
      std::vector<Sandwiched_face>& F = m_sandwich;
      F.clear();
      Sandwiched_face root;
      root.ca = seed;
      root.cb = cb0;
      for(int k = 0, idx = 0; k < N; ++k)
        if(k != i) root.v[idx++] = m_ad->vertex(seed, k);
      root.parent = -1;
      root.parent_edge = -1;
      root.child = {-1, -1, -1};
      const Vertex b = other_vertex(cb0, root.v[0], root.v[1], root.v[2]);
      if(b == m_ad->null_vertex()) return refused;
      F.push_back(root);
      m_sandwich_keys.clear();
      m_sandwich_keys.push_back(face_key3(root.v[0], root.v[1], root.v[2]));
      // Breadth first: children after their parents.
      for(std::size_t f = 0; f < F.size() && F.size() < maximum_ring - 2; ++f)
        for(int k = 0; k < 3 && F.size() < maximum_ring - 2; ++k) {
          if(static_cast<int>(k) == F[f].parent_edge) continue;
          const Vertex w = F[f].v[k], u = F[f].v[(k + 1) % 3], x = F[f].v[(k + 2) % 3];
          if(m_ad->has_ridge_constraints() &&
             m_ad->is_ridge_constrained(F[f].ca, ridge_of(index_of(*m_ad, F[f].ca, u), index_of(*m_ad, F[f].ca, x))))
            continue;
          const Element na = joinable_neighbor(F[f].ca, w, reg);
          const Element nb = joinable_neighbor(F[f].cb, w, reg);
          if(na == m_ad->null_element() || nb == m_ad->null_element() || na == nb) continue;
          const Vertex y = other_vertex(na, a, u, x);
          if(y == m_ad->null_vertex() || y == b || y != other_vertex(nb, b, u, x)) continue;
          if(m_ad->is_facet_constrained(na, index_of(*m_ad, na, a))) continue;
          const std::array<std::uint64_t, 3> key = face_key3(u, x, y);
          if(std::find(m_sandwich_keys.begin(), m_sandwich_keys.end(), key) != m_sandwich_keys.end()) continue;
          m_sandwich_keys.push_back(key);
          Sandwiched_face c;
          c.ca = na;
          c.cb = nb;
          for(int q = 0, idx = 0; q < N; ++q) {
            const Vertex v = m_ad->vertex(na, q);
            if(v != a) c.v[idx++] = v;
          }
          c.parent = static_cast<int>(f);
          c.parent_edge = (c.v[0] == y) ? 0 : (c.v[1] == y ? 1 : 2); // the edge (u, x) is opposite y
          c.child = {-1, -1, -1};
          F[f].child[k] = static_cast<int>(F.size());
          F.push_back(c);
        }
      for(const Sandwiched_face& f : F) {
        m_read.push_back(f.ca);
        m_read.push_back(f.cb);
      }
      // The new tetrahedron on the edge opposite `v[k]` of face `f`: `ca` with that vertex replaced
      // by `b`; its quality, or `refused` when it is not positively oriented.
      auto stop = [&](const Sandwiched_face& f, int k, std::array<Vertex, 4>* out) {
        std::array<Vertex, 4> t;
        Points p;
        for(int q = 0; q < N; ++q) {
          const Vertex v = m_ad->vertex(f.ca, q);
          t[q] = (v == f.v[k]) ? b : v;
          p[q] = m_ad->point(t[q]);
        }
        if(out) *out = t;
        if(m_ad->orientation(p) != CGAL::POSITIVE) return refused;
        return m_e->evaluate(p);
      };
      for(std::size_t j = F.size(); j-- > 0;) {
        Sandwiched_face& f = F[j];
        f.value = (std::numeric_limits<double>::max)();
        for(int k = 0; k < 3; ++k) {
          if(k == f.parent_edge) continue;
          const double s = stop(f, k, nullptr);
          const double c = f.child[k] >= 0 ? F[f.child[k]].value : refused;
          f.go[k] = c > s;
          f.value = (std::min)(f.value, (std::max)(s, c));
        }
      }
      const double w = F.front().value;
      if(!(w > refused)) return refused;
      // The chosen faces, their cells and the new tetrahedra.
      m_stack.assign(1, std::make_pair(std::size_t(0), std::size_t(0)));
      while(!m_stack.empty()) {
        const Sandwiched_face& f = F[m_stack.back().first];
        m_stack.pop_back();
        if(in_cavity(f.ca) || in_cavity(f.cb)) return refused;
        add(f.ca);
        add(f.cb);
        for(int k = 0; k < 3; ++k) {
          if(k == f.parent_edge) continue;
          if(f.go[k]) {
            m_stack.emplace_back(std::size_t(f.child[k]), std::size_t(0));
          } else {
            std::array<Vertex, 4> t;
            stop(f, k, &t);
            m_tets.push_back(t);
          }
        }
      }
      if(has_constrained_inner_facet()) return refused;
      compute_boundary();
      const double worst_old = scan_old_cells();
      m_ring_worst = worst_old;
      if(!(w > worst_old) || !fills_ring() || !keeps_vertices()) {
        m_tets.clear();
        return refused;
      }
      if(!tets_have_no_more_ill()) {
        m_tets.clear();
        return refused;
      }
      return w;
    }

    // Whether a facet between two cells of the cavity is constrained (it would disappear).
    bool has_constrained_inner_facet() const
    {
      for(Element c : m_cells)
        for(int j = 0; j < N; ++j)
          if(in_cavity(m_ad->neighbor(c, j)) && m_ad->is_facet_constrained(c, j)) return true;
      return false;
    }

    // At no threshold of the run more tetrahedra of `m_tets` below it than cells of the cavity
    // (`m_ill_old`, from scan_old_cells()).
    bool tets_have_no_more_ill()
    {
      const Run_thresholds& th = m_e->m_thresholds;
      th.reset(m_ill_new);
      for(const std::array<Vertex, 4>& t : m_tets) {
        Points p;
        for(int q = 0; q < 4; ++q) p[q] = m_ad->point(t[q]);
        th.count(m_e->evaluate(p), m_ill_new);
      }
      return Run_thresholds::not_more(m_ill_new, m_ill_old);
    }

    std::array<std::uint64_t, 3> face_key3(Vertex x, Vertex y, Vertex z) const
    {
      std::array<std::uint64_t, 3> k = {Adaptor::vertex_key(x), Adaptor::vertex_key(y), Adaptor::vertex_key(z)};
      std::sort(k.begin(), k.end());
      return k;
    }

    // Whether every vertex of the cells of the cavity is a vertex of a tetrahedron of `m_tets`
    // (none would be left without a cell).
    bool keeps_vertices()
    {
      m_candidates.clear();
      for(const std::array<Vertex, 4>& t : m_tets) m_candidates.insert(m_candidates.end(), t.begin(), t.end());
      std::sort(m_candidates.begin(), m_candidates.end());
      for(Element c : m_cells)
        for(int k = 0; k < N; ++k)
          if(!std::binary_search(m_candidates.begin(), m_candidates.end(), m_ad->vertex(c, k))) return false;
      return true;
    }

    // Whether the faces of `m_tets` pair up, each exactly once: two new tetrahedra on opposite
    // sides of a face, or a new tetrahedron and a boundary facet of the cavity on the side of the
    // cell it replaces.
    bool fills_ring()
    {
      m_oriented.clear();
      for(const std::array<Vertex, 4>& t : m_tets)
        for(int k = 0; k < 4; ++k) m_oriented.push_back(oriented_face(t, k, false));
      for(const Facet& f : m_boundary) {
        std::array<Vertex, 4> t;
        for(int k = 0; k < 4; ++k) t[k] = m_ad->vertex(f.first, k);
        m_oriented.push_back(oriented_face(t, f.second, true));
      }
      if(m_oriented.size() % 2 != 0) return false;
      std::sort(m_oriented.begin(), m_oriented.end());
      for(std::size_t k = 0; k < m_oriented.size(); k += 2) {
        const Oriented_face &x = m_oriented[k], &y = m_oriented[k + 1];
        if(x.key != y.key || (k + 2 < m_oriented.size() && m_oriented[k + 2].key == x.key)) return false;
        if(x.old && y.old) return false;
        if((x.old || y.old) ? x.side != y.side : x.side == y.side) return false;
      }
      return true;
    }

    // ---------------------------------------------------------------- the procedure
    std::pair<bool, Refusal_reason> grow_and_decide(Element seed, Region_info& info, Initial_region kind)
    {
      m_cells.clear();
      m_marks.clear();
      m_set_hash = 0;
      const Cavity_options& o = m_e->m_opt;
      const Region_index r = m_ad->region(seed);
      initial_region(seed, r, kind);
      std::size_t expansions = 0;
      const bool first_attempt = m_seen_regions.empty();
      for(;;) {
        // A retry that reaches a region that an earlier attempt of the seed reached with no fewer
        // expansions left would grow as that one did, which was refused.
        // (A hash collision only ends a retry early.)
        const std::uint64_t h = m_set_hash ^ (std::uint64_t(m_cells.size()) << 48);
        auto seen = std::find_if(m_seen_regions.begin(), m_seen_regions.end(),
                                 [h](const std::pair<std::uint64_t, std::size_t>& x) { return x.first == h; });
        if(!first_attempt && seen != m_seen_regions.end() && seen->second <= expansions)
          return std::make_pair(false, Refusal_reason::STEP_CAP_REACHED);
        if(seen == m_seen_regions.end()) m_seen_regions.emplace_back(h, expansions);
        compute_boundary();
        info.size = m_cells.size();
        info.expansions = expansions;
        if constexpr(Adaptor::has_plane_map)
          if(!m_ad->set_frame(m_cells, m_frame)) return std::make_pair(false, Refusal_reason::NOT_BETTER);
        const Plane_point c0 = centroid();
        if(!is_finite(c0)) return std::make_pair(false, Refusal_reason::NOT_BETTER);
        Point p;
        Plane_point pp;
        if constexpr(Adaptor::has_plane_map) {
          if(!m_ad->realize(m_frame, c0, p, pp)) return std::make_pair(false, Refusal_reason::NOT_BETTER);
        } else {
          p = c0;
          pp = c0;
        }
        m_failing.clear();
        for(const Facet& f : m_boundary)
          if(orientation_with(f, pp) != CGAL::POSITIVE) m_failing.push_back(f);

        if(m_failing.empty()) {
          const Cavity_topology t = m_ad->check_topology(m_cells, m_boundary, m_topology);
          if(t == Cavity_topology::REPAIRABLE) {
            // Pinched or holed: fill the gap, as an expansion.
            if(expansions >= o.maximum_number_of_expansions) return std::make_pair(false, Refusal_reason::NOT_A_BALL);
            const Element n = repair_candidate(r);
            if(n == m_ad->null_element()) return std::make_pair(false, Refusal_reason::NOT_A_BALL);
            add(n);
            ++expansions;
            continue;
          }
          if(t == Cavity_topology::NOT_A_BALL) return std::make_pair(false, Refusal_reason::NOT_A_BALL);
          std::pair<bool, Refusal_reason> res = decide(p, pp, info);
          if(res.first || !o.expand_when_not_better || expansions >= o.maximum_number_of_expansions) return res;
          // Not better: grow behind the facets of the worst new elements, worst first.
          m_order.clear();
          for(std::size_t b = 0; b < m_boundary.size(); ++b) m_order.emplace_back(new_quality(b, m_point), b);
          std::sort(m_order.begin(), m_order.end());
          Element next = m_ad->null_element();
          for(const auto& e : m_order) {
            const Element n = m_ad->neighbor(m_boundary[e.second].first, m_boundary[e.second].second);
            if(is_addable(n, r)) {
              next = n;
              break;
            }
          }
          if(next == m_ad->null_element()) return res;
          add(next);
          ++expansions;
          continue;
        }
        if(expansions >= o.maximum_number_of_expansions) return std::make_pair(false, Refusal_reason::STEP_CAP_REACHED);

        // The elements behind the failing facets, the one behind most failing facets first.
        m_behind.clear();
        for(const Facet& f : m_failing) {
          const Element n = m_ad->neighbor(f.first, f.second);
          auto it = std::find_if(m_behind.begin(), m_behind.end(), [&](const auto& e) { return e.first == n; });
          if(it == m_behind.end()) m_behind.emplace_back(n, 1);
          else ++it->second;
        }
        std::stable_sort(m_behind.begin(), m_behind.end(),
                         [](const auto& x, const auto& y) { return x.second > y.second; });
        Element next = m_ad->null_element();
        for(const auto& e : m_behind)
          if(is_addable(e.first, r)) {
            next = e.first;
            break;
          }
        if(next == m_ad->null_element()) {
          // Internal alternative elements: the elements behind the other facets of the cavity
          // elements that own a failing facet, which move the centre away from the blocking facet.
          for(const Facet& f : m_failing) {
            for(int j = 0; j < N && next == m_ad->null_element(); ++j) {
              if(j == f.second) continue;
              const Element n = m_ad->neighbor(f.first, j);
              if(is_addable(n, r)) next = n;
            }
            if(next != m_ad->null_element()) break;
          }
        }
        if(next == m_ad->null_element()) return std::make_pair(false, Refusal_reason::BLOCKED_BY_CONSTRAINTS);
        add(next);
        ++expansions;
      }
    }

    // The relocation of a vertex `v` of the seed: the region is the star of `v` (every element
    // around it), and its search starts from `v` itself, which sees every boundary facet (the
    // elements around it are positive). Refused when an element of the star may not change (a
    // constraint, another region, the outside, a vertex that must stay).
    std::pair<bool, Refusal_reason> grow_vertex_star(Element seed, Vertex v, Region_info& info)
    {
      m_cells.clear();
      m_marks.clear();
      if(m_ad->has_vertex_constraints() && !m_ad->is_vertex_removable(v))
        return std::make_pair(false, Refusal_reason::BLOCKED_BY_CONSTRAINTS);
      const Region_index r = m_ad->region(seed);
      add(seed);
      for(std::size_t k = 0; k < m_cells.size(); ++k) {
        const Element c = m_cells[k];
        const int iv = index_of(*m_ad, c, v);
        for(int j = 0; j < N; ++j) {
          if(j == iv) continue;
          const Element n = m_ad->neighbor(c, j);
          if(in_cavity(n)) continue;
          if(!is_addable(n, r)) return std::make_pair(false, Refusal_reason::BLOCKED_BY_CONSTRAINTS);
          add(n);
        }
      }
      compute_boundary();
      info.size = m_cells.size();
      info.expansions = 0;
      if constexpr(Adaptor::has_plane_map)
        if(!m_ad->set_frame(m_cells, m_frame)) return std::make_pair(false, Refusal_reason::NOT_BETTER);
      const Point p = m_ad->point(v);
      const Plane_point pp = plane(p);
      for(const Facet& f : m_boundary)
        if(orientation_with(f, pp) != CGAL::POSITIVE) return std::make_pair(false, Refusal_reason::NOT_A_BALL);
      if(m_ad->check_topology(m_cells, m_boundary, m_topology) != Cavity_topology::BALL)
        return std::make_pair(false, Refusal_reason::NOT_A_BALL);
      return decide(p, pp, info);
    }

    // ---------------------------------------------------------------- boundary vertex moves
    // With `Boundary_mode::TOLERANCE`, the move of the vertex `v` of `seed` on the input boundary.
    // `v` must be movable (the domain says: on a surface, not on a feature or a corner), with no
    // constrained edge at it and its constrained facets on one patch of the input boundary; its star
    // is every cell around it (inside and outside the domain), the cells of the domain first
    // (`m_star_inside` of them, all changeable). The candidates are points of a compass search in
    // the plane of its facets, each projected to the closest point of its patch; a candidate is
    // kept when every cell of the star stays positively oriented (exact predicates; the convex hull
    // convex), every facet around it stays within the tolerance of the patch, and the worst cell of
    // the domain around it gets better, with no more cells below any threshold of the run.
    std::pair<bool, Refusal_reason> move_boundary_vertex(Element seed, Vertex v, Region_info& info)
    {
      m_cells.clear();
      m_marks.clear();
      m_relocation = false;
      m_boundary_move = false;
      const std::pair<bool, Refusal_reason> blocked(false, Refusal_reason::BLOCKED_BY_CONSTRAINTS);
      if(!m_ad->is_vertex_movable(v)) return blocked;
      // The star, by facets around `v`.
      m_walk.clear();
      m_walk.push_back(seed);
      m_marks.insert(Adaptor::element_key(seed));
      for(std::size_t k = 0; k < m_walk.size(); ++k) {
        const Element c = m_walk[k];
        const int iv = index_of(*m_ad, c, v);
        for(int j = 0; j < N; ++j) {
          if(j == iv) continue;
          const Element n = m_ad->neighbor(c, j);
          if(!m_marks.contains(Adaptor::element_key(n))) {
            m_marks.insert(Adaptor::element_key(n));
            m_walk.push_back(n);
          }
        }
      }
      for(Element c : m_walk)
        if(m_ad->is_inside(c)) {
          if(!m_ad->is_changeable(c)) return blocked;
          m_cells.push_back(c);
        }
      m_star_inside = m_cells.size();
      for(Element c : m_walk)
        if(!m_ad->is_inside(c)) m_cells.push_back(c);
      m_star_size = m_cells.size();
      info.size = m_star_size;
      info.expansions = 0;
      // The convexity of the hull at the edges of the hull facets at `v` also depends on the far
      // vertex of the next hull facet: its infinite cell is read too (listed after the star), so
      // that a move of that vertex in the same batch of the parallel mode, or since a refusal was
      // remembered, is seen as a change of what this move read.
      if(m_e->m_hull_convex)
        for(std::size_t k = m_star_inside; k < m_star_size; ++k) {
          const Element c = m_cells[k];
          if(!m_ad->is_infinite(c)) continue;
          for(int j = 0; j < N; ++j) {
            const Element n = m_ad->neighbor(c, j);
            if(!m_ad->is_infinite(n) || m_marks.contains(Adaptor::element_key(n))) continue;
            m_marks.insert(Adaptor::element_key(n));
            m_cells.push_back(n);
          }
        }
      // The constrained facets at `v`, their patch (one), and no constrained edge at `v`.
      m_move_facets.clear();
      m_move_patch = -1;
      for(std::size_t k = 0; k < m_star_inside; ++k) {
        const Element c = m_cells[k];
        const int iv = index_of(*m_ad, c, v);
        if(m_ad->has_ridge_constraints())
          for(int r = 0; r < Adaptor::number_of_ridges; ++r) {
            const auto& rv = Adaptor::ridge_vertices(r);
            if((rv[0] == iv || rv[1] == iv) && m_ad->is_ridge_constrained(c, r)) return blocked;
          }
        for(int i = 0; i < N; ++i) {
          if(i == iv || !m_ad->is_facet_constrained(c, i)) continue;
          std::array<std::uint64_t, 3> key;
          std::array<Vertex, 2> others;
          int a = 0, o = 0;
          for(int j = 0; j < N; ++j)
            if(j != i) {
              key[a++] = Adaptor::vertex_key(m_ad->vertex(c, j));
              if(j != iv) others[o++] = m_ad->vertex(c, j);
            }
          std::sort(key.begin(), key.end());
          const auto it = m_e->m_facet_patch.find(key);
          if(it == m_e->m_facet_patch.end()) return blocked;
          if(m_move_patch >= 0 && it->second != m_move_patch) return blocked;
          m_move_patch = it->second;
          const Move_facet f{key, m_ad->point(others[0]), m_ad->point(others[1])};
          if(std::find_if(m_move_facets.begin(), m_move_facets.end(),
                          [&](const Move_facet& g) { return g.key == key; }) == m_move_facets.end())
            m_move_facets.push_back(f);
        }
      }
      if(m_move_patch < 0 || m_star_inside == 0) return blocked;

      const Run_thresholds& th = m_e->m_thresholds;
      double worst_old = (std::numeric_limits<double>::max)();
      th.reset(m_ill_old);
      for(std::size_t k = 0; k < m_star_inside; ++k) {
        const double q = m_e->quality(m_cells[k]);
        worst_old = (std::min)(worst_old, q);
        th.count(q, m_ill_old);
      }
      info.worst_old_quality = worst_old;
      info.worst_new_quality = worst_old;

      // The plane of the search: the mean normal of the facets at `v` (each oriented like the first).
      const Point pv = m_ad->point(v);
      const Xyz x0 = to_vec(pv);
      Xyz normal = {0., 0., 0.}, first = {0., 0., 0.};
      double h = (std::numeric_limits<double>::max)();
      for(const Move_facet& f : m_move_facets) {
        const Xyz a = to_vec(f.a), b = to_vec(f.b);
        Xyz nf = cross(a - x0, b - x0);
        if(dot(first, first) == 0.) first = nf;
        if(dot(nf, first) < 0) nf = -1. * nf;
        normal = normal + nf;
        for(const Xyz& w : {a, b}) {
          const Xyz e = w - x0;
          h = (std::min)(h, std::sqrt(dot(e, e)));
        }
      }
      const double nn = std::sqrt(dot(normal, normal));
      if(!(nn > 0) || !(h > 0) || !std::isfinite(h)) return std::make_pair(false, Refusal_reason::NOT_BETTER);
      normal = (1. / nn) * normal;
      const Xyz axis = std::abs(normal[0]) < 0.6 ? Xyz{1., 0., 0.} : Xyz{0., 1., 0.};
      Xyz t1 = cross(normal, axis);
      t1 = (1. / std::sqrt(dot(t1, t1))) * t1;
      const Xyz t2 = cross(normal, t1);

      double best = worst_old;
      bool found = false;
      Point best_p = pv;
      Xyz x = x0;
      h *= 0.25;
      const double h_min = h / 16;
      const double tol = m_e->m_surface.tolerance();
      int last = 0;
      for(int iter = 0; iter < 16 && h >= h_min; ++iter) {
        bool improved = false;
        for(int t = 0; t < 8; ++t) {
          const int d = (last + t) % 8;
          const Xyz y = x + (h * compass_2[d][0]) * t1 + (h * compass_2[d][1]) * t2;
          if(!std::isfinite(y[0]) || !std::isfinite(y[1]) || !std::isfinite(y[2])) continue;
          Xyz z;
          double d2;
          if(!m_e->m_surface.closest(m_move_patch, y, 2 * h + tol, z, d2)) continue;
          const Point p(z[0], z[1], z[2]);
          if(m_ad->compare(p, pv) == CGAL::EQUAL) continue;
          // Above `best`, every cell was evaluated exactly: the counts are those of the move.
          th.reset(m_ill_new);
          const double w = moved_quality(v, p, best, &m_ill_new);
          if(w > best && is_move_near(p)) {
            if(!Run_thresholds::not_more(m_ill_new, m_ill_old)) continue;
            best = w;
            best_p = p;
            x = z;
            found = true;
            improved = true;
            last = d;
            break;
          }
        }
        if(!improved) h *= 0.5;
      }
      if(!found) return std::make_pair(false, Refusal_reason::NOT_BETTER);
      info.worst_new_quality = best;
      m_apex = v;
      m_point = best_p;
      m_boundary_move = true;
      return std::make_pair(true, Refusal_reason::NOT_BETTER);
    }

    // The 8 directions of the compass searches in a plane (optimize_point() in 2D and on surfaces,
    // the boundary moves in the plane of the moved vertex's facets).
    static constexpr double compass_2[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                               {0.70710678118654752, 0.70710678118654752},
                                               {-0.70710678118654752, -0.70710678118654752},
                                               {0.70710678118654752, -0.70710678118654752},
                                               {-0.70710678118654752, 0.70710678118654752}};

    static Xyz to_vec(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; }

    // The worst cell of the domain around `v` moved to `p` (only known to be not above `bar` when it
    // is not), or the lowest double when a cell of the star is not positively oriented (or the hull
    // not convex); with `counts`, the counts of those cells below each threshold of the run.
    double moved_quality(Vertex v, const Point& p, double bar, std::vector<std::size_t>* counts = nullptr) const
    {
      constexpr double invalid = -(std::numeric_limits<double>::max)();
      double w = (std::numeric_limits<double>::max)();
      for(std::size_t k = 0; k < m_star_size; ++k) {
        const Element c = m_cells[k];
        if(k >= m_star_inside && m_ad->is_infinite(c)) {
          if(m_e->m_hull_convex && !m_ad->keeps_hull_convex(c, v, p)) return invalid;
          continue;
        }
        Points q;
        for(int j = 0; j < N; ++j) {
          const Vertex u = m_ad->vertex(c, j);
          q[j] = u == v ? p : m_ad->point(u);
        }
        if(m_ad->orientation(q) != CGAL::POSITIVE) return invalid;
        if(k >= m_star_inside) continue;
        const double e = m_e->evaluate(q, bar);
        if(e <= bar) return invalid;
        if(counts != nullptr) m_e->m_thresholds.count(e, *counts);
        w = (std::min)(w, e);
      }
      return w;
    }

    // Whether the facets at the moved vertex, at `p`, are within the tolerance of its patch: the
    // point, the midpoints of the edges at it and the centroids of the facets.
    bool is_move_near(const Point& p) const
    {
      const Boundary_surface& s = m_e->m_surface;
      const Xyz x = to_vec(p);
      if(!s.is_near(m_move_patch, x)) return false;
      for(const Move_facet& f : m_move_facets) {
        const Xyz a = to_vec(f.a), b = to_vec(f.b);
        if(!s.is_near(m_move_patch, 0.5 * (x + a)) || !s.is_near(m_move_patch, 0.5 * (x + b)) ||
           !s.is_near(m_move_patch, (1. / 3.) * (x + a + b)))
          return false;
      }
      return true;
    }

    // The worst quality of the cells of the cavity; their counts below each threshold of the run
    // in `m_ill_old`.
    double scan_old_cells()
    {
      const Run_thresholds& th = m_e->m_thresholds;
      double worst_old = (std::numeric_limits<double>::max)();
      th.reset(m_ill_old);
      for(Element c : m_cells) {
        const double q = m_e->quality(c);
        worst_old = (std::min)(worst_old, q);
        th.count(q, m_ill_old);
      }
      return worst_old;
    }

    std::pair<bool, Refusal_reason> decide(const Point& p0, const Plane_point& pp0, Region_info& info)
    {
      const Run_thresholds& th = m_e->m_thresholds;
      const double worst_old = scan_old_cells();
      info.worst_old_quality = worst_old;

      cache_boundary_points();
      const Vertex none = m_ad->null_vertex();
      Point p = p0;
      Plane_point pp = pp0;
      // A vertex removal tries the link vertices alone (below).
      double worst_new = m_vertex_removal ? worst_old : worst_new_quality(p);
      bool valid = !m_vertex_removal && is_star_valid(p, pp, none);
      bool moved = false;
      const double worst_first = worst_new;
      if(valid && m_e->m_opt.vertex_placement == Vertex_placement::OPTIMIZED) {
        Point q = p;
        Plane_point qq = pp;
        const double wq = optimize_point(q, qq);
        // The costly checks only on the point that would be kept: the optimized one, else the first.
        if(wq > worst_new && is_star_close(q, qq, none)) {
          p = q;
          pp = qq;
          worst_new = wq;
          moved = true;
        } else {
          valid = is_star_close(p, pp, none);
        }
      } else if(valid) {
        valid = is_star_close(p, pp, none);
      }
      m_apex = none;
      m_point = p;
      bool ok = valid && worst_new > worst_old && has_no_more_ill_new(p);
      // The search maximizes the worst new element, not the counts below the thresholds: when the
      // point it found has more of them than the region, the first point may still pass.
      if(!ok && moved && worst_first > worst_old && has_no_more_ill_new(p0) && is_star_close(p0, pp0, none)) {
        p = p0;
        pp = pp0;
        worst_new = worst_first;
        m_point = p;
        ok = true;
      }

      if(m_e->m_opt.remesh_from_boundary_vertex || m_vertex_removal) {
        // A star from an existing boundary vertex that sees every facet not incident to it.
        Vertex best_v = none;
        double best_w = ok ? worst_new : worst_old;
        // Candidates in the lexicographic order of their points, not of their keys, so that ties
        // are broken the same way whatever the memory layout of the mesh.
        m_candidates.assign(m_topology.vertices.begin(), m_topology.vertices.end());
        std::sort(m_candidates.begin(), m_candidates.end(), [this](Vertex x, Vertex y) {
          return m_ad->compare(m_ad->point(x), m_ad->point(y)) == CGAL::SMALLER;
        });
        for(Vertex v : m_candidates) {
          const Point pv = m_ad->point(v);
          const Plane_point ppv = plane(pv);
          double w = (std::numeric_limits<double>::max)();
          bool candidate = true, any = false;
          th.reset(m_ill_new);
          for(std::size_t b = 0; b < m_boundary.size(); ++b) {
            if(is_incident(b, v)) continue;
            any = true;
            // Exact when above `best_w` (see `evaluate()`), and the candidate fails otherwise.
            const double q = new_quality(b, pv, best_w);
            if(q <= best_w || orientation_cached(b, ppv) != CGAL::POSITIVE) {
              candidate = false;
              break;
            }
            th.count(q, m_ill_new);
            w = (std::min)(w, q);
          }
          if(!candidate || !any || !(w > best_w) || !Run_thresholds::not_more(m_ill_new, m_ill_old)) continue;
          if(!connects(v) || !is_star_valid(pv, ppv, v) || !is_star_close(pv, ppv, v)) continue;
          best_w = w;
          best_v = v;
        }
        if(best_v != none) {
          m_apex = best_v;
          m_point = m_ad->point(best_v);
          worst_new = best_w;
          ok = true;
        }
      }
      info.worst_new_quality = worst_new;
      if(!ok) return std::make_pair(false, Refusal_reason::NOT_BETTER);
      if(!star_faces_pair_up(*m_ad, m_boundary, m_apex, m_face_keys))
        return std::make_pair(false, Refusal_reason::FACES_NOT_PAIRED);
      return std::make_pair(true, Refusal_reason::NOT_BETTER);
    }

    const Cavity_engine* m_e;
    const Adaptor* m_ad;
    Element_set m_marks;
    std::vector<Element> m_cells, m_walk, m_ring, m_ring_walk, m_read;
    std::vector<Face_key<D>> m_face_keys;
    std::vector<Facet> m_boundary, m_failing;
    std::vector<std::pair<Element, int>> m_behind;
    std::vector<Vertex> m_candidates;
    std::vector<Points> m_fpts;
    std::vector<Plane_points> m_fppts;
    std::vector<std::pair<double, std::size_t>> m_order;
    std::vector<std::size_t> m_ill_old, m_ill_new; // counts below each threshold of the run
    mutable std::size_t m_worst_facet = 0;         // where worst_new_quality() starts (a hint)
    mutable std::vector<std::size_t> m_star_facets; // the buffer of `Star`
    Frame m_frame;
    Topology m_topology;
    Vertex m_apex = Vertex();
    Point m_point;
    bool m_relocation = false; // the region accepted is the star of a vertex of the seed
    bool m_explicit = false;   // the region accepted is re-meshed by `m_tets` (an edge or multi-face removal)
    bool m_face_removal = false; // ... a multi-face removal
    bool m_vertex_removal = false; // the region is the star of a vertex to remove (`remove_vertex()`)
    bool m_boundary_move = false;  // the region is the star of `m_apex`, moved to `m_point`
    std::size_t m_star_inside = 0; // ... whose first `m_star_inside` cells are in the domain,
    std::size_t m_star_size = 0;   // the first `m_star_size` around the vertex (then cells read)
    struct Move_facet
    {
      std::array<std::uint64_t, 3> key;
      Point a, b; // its vertices other than the moved one
    };
    std::vector<Move_facet> m_move_facets;
    int m_move_patch = -1;
    std::vector<Sandwiched_face> m_sandwich;
    std::uint64_t m_set_hash = 0; // of `m_cells` (see `add()`)
    std::vector<std::pair<std::uint64_t, std::size_t>> m_seen_regions; // (hash, expansions) of the attempts of a seed
    std::vector<std::array<std::uint64_t, 3>> m_sandwich_keys;
    std::vector<std::array<Vertex, 4>> m_tets, m_best_tets, m_best_flip_tets;
    std::vector<Vertex> m_polygon;
    std::vector<std::pair<Vertex, Vertex>> m_links;
    std::vector<std::pair<std::size_t, std::size_t>> m_stack;
    std::vector<double> m_dp;
    std::vector<int> m_split;
    double m_ring_worst = 0.; // the worst cell of the last ring of remove_edge()
    std::vector<Oriented_face> m_oriented;
  };

private:
  // The input boundary of `Boundary_mode::TOLERANCE`: the constrained facets of the domain, each
  // once, with the patch of each (its vertex keys: the facets on the boundary never change as
  // vertex triples, and their vertices stay).
  void build_boundary_surface()
  {
    if constexpr(D == 3) {
      std::map<typename Adaptor::Patch_key, int> ids;
      m_ad.for_each_constrained_facet([&](Element c, int i) {
        const int id = ids.emplace(m_ad.patch(c, i), static_cast<int>(ids.size())).first->second;
        std::array<Xyz, 3> t;
        std::array<std::uint64_t, 3> key;
        int k = 0;
        for(int j = 0; j < N; ++j)
          if(j != i) {
            const Vertex w = m_ad.vertex(c, j);
            t[k] = Region_grower::to_vec(m_ad.point(w));
            key[k++] = Adaptor::vertex_key(w);
          }
        std::sort(key.begin(), key.end());
        m_facet_patch.emplace(key, id);
        // The vertices in the order of their points, so that a facet gives the same triangle (and
        // the same closest points, to the last bit) from either side, whatever the memory layout.
        std::sort(t.begin(), t.end());
        m_surface.add(id, t);
      });
      m_surface.build(m_opt.boundary_tolerance);
      m_moves = !m_surface.empty() && m_opt.boundary_tolerance > 0;
      m_hull_convex = m_ad.is_hull_convex();
    }
  }

  struct Triple_hash
  {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const
    {
      return static_cast<std::size_t>(k[0] * 0x9e3779b97f4a7c15ULL ^ (k[1] * 0xbf58476d1ce4e5b9ULL) ^ (k[2] >> 3));
    }
  };

  Adaptor& m_ad;
  QualityMeasure m_q;
  Cavity_options m_opt;
  Run_thresholds m_thresholds;
  Region_grower m_grower; // the sequential steps' grower
  std::vector<Element> m_new;

  std::size_t m_deleted = 0, m_created = 0, m_vertices_created = 0, m_vertices_removed = 0,
              m_regions_without_new_vertex = 0, m_relocations = 0, m_edge_removals = 0, m_face_removals = 0,
              m_vertex_removals = 0, m_boundary_moves = 0;
  Boundary_surface m_surface;
  std::unordered_map<std::array<std::uint64_t, 3>, int, Triple_hash> m_facet_patch;
  bool m_moves = false;
  bool m_hull_convex = true; // the infinite cells bound a convex hull, which the moves keep convex
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_CAVITY_ENGINE_H
