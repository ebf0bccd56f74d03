// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_TRIANGLE_CAVITY_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_TRIANGLE_CAVITY_H

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/internal/Cavity_3.h> // Cavity_options
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_backtracking/triangle_parameters.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/assertions.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {


namespace internal {

template <class P, class = void>
struct Point_dimension : std::integral_constant<int, 2> {};
template <class P>
struct Point_dimension<P, std::void_t<decltype(std::declval<const P&>().z())>> : std::integral_constant<int, 3> {};

/*
  The cavity machinery for triangles, shared by the 2D triangulations and the triangle surface
  meshes: the same procedure as `Cavity_engine_3`, one dimension lower. The cavity is a
  topological disk of faces around the ill-shaped one; it is grown (the face behind the most
  failing boundary edges first, or an internal alternative) until the new vertex sees every
  boundary edge, tested with the exact `Orientation_2` in the plane the adaptor gives (the plane
  itself in 2D, a local plane on a surface), on the very point the new vertex will be.
  Everything that depends on the kind of mesh is asked of the `Adaptor`:

    typedef Face; Edge; Vertex; Region_index; Point (the mesh's point type);
    typedef Point_2 (the plane point of the kernel); Element_handle (what the driver keeps);
    Face null_face() const;
    Element_handle element(Face) const;  Face face(Element_handle) const;
    template <class F> void for_each_face(F);  // every changeable face
    bool is_changeable(Face) const;            // not null, finite, in the domain
    Region_index region(Face) const;
    Vertex vertex(Face, int k) const;          // k = 0, 1, 2, counter-clockwise
    Edge edge(Face, int k) const;              // from vertex(k) to vertex(k+1), seen from the face
    Vertex source(Edge) const; Vertex target(Edge) const;
    Face face(Edge) const; Face opposite_face(Edge) const;   // null_face() on a border
    bool is_constrained(Edge) const;           // may not become interior to a cavity
    bool has_vertex_constraints() const; bool is_vertex_removable(Vertex) const;
    void ring(Vertex v, Face start, std::vector<Face>& out); // the faces around v, cyclic order,
                                               // from `start`, null_face() in a border gap
    Point point(Vertex) const;
    bool set_frame(const std::vector<Face>& cavity);  // the plane of the region; false: no plane
    Point_2 to_plane(const Point&) const;
    bool realize(const Point_2& in_plane, Point& p, Point_2& p_in_plane);
        // the point the new vertex would have for a point of the plane, and its image in the plane
    CGAL::Orientation orientation(const Point_2&, const Point_2&, const Point_2&) const; // exact
    bool is_star_valid(const Point& apex, const Point_2& apex_2, const std::vector<Point>& ring,
                       const std::vector<Point_2>& ring_2, const std::vector<int>& triangles);
        // further geometric checks of the star {apex, ring[j], ring[j+1]} (surface normals)
    bool is_star_close(const Point& apex, const std::vector<Point>& ring, const std::vector<int>& triangles);
        // the costly checks, made only on the star that would be kept (distance to the surface)
    bool can_connect(Vertex a, Vertex b, const std::vector<Face>& cavity);  // no other a-b edge
    void commit(const std::vector<Face>& cavity, const std::vector<Edge>& cycle,
                const std::vector<Vertex>& interior, const Point& new_point, int apex,
                std::vector<Face>& new_faces);
        // replaces the cavity by the star of `new_point` (apex < 0) or of the source of
        // cycle[apex]; interior vertices are removed

  Nothing is modified before the decision to accept a region.
*/
template <class Adaptor, class QualityMeasure>
class Triangle_cavity_engine
{
public:
  typedef typename Adaptor::Face Face;
  typedef typename Adaptor::Edge Edge;
  typedef typename Adaptor::Vertex Vertex;
  typedef typename Adaptor::Region_index Region_index;
  typedef typename Adaptor::Point Point;
  typedef typename Adaptor::Point_2 Point_2;
  typedef typename Adaptor::Element_handle Element_handle;

  Triangle_cavity_engine(Adaptor& adaptor, const QualityMeasure& measure, const Cavity_options& options)
    : m_ad(adaptor), m_q(measure), m_opt(options), m_thresholds(options.threshold)
  {}

  // ------------------------------------------------------------------ driver interface
  template <class F>
  void for_each_element(F f)
  {
    m_ad.for_each_face([&](Face fh) { f(m_ad.element(fh), face_quality(fh)); });
  }

  double quality(Element_handle h) const { return face_quality(m_ad.face(h)); }

  // The threshold of the options (the driver raises it between rounds of passes); the regions
  // are then decided at every threshold of the run up to it (see `Run_thresholds`).
  void set_threshold(double t)
  {
    m_opt.threshold = t;
    m_thresholds.set(t);
  }

  std::size_t number_of_elements_deleted() const { return m_faces_deleted; }
  std::size_t number_of_elements_created() const { return m_faces_created; }
  std::size_t number_of_vertices_created() const { return m_vertices_created; }
  std::size_t number_of_vertices_removed() const { return m_vertices_removed; }
  std::size_t number_of_regions_without_new_vertex() const { return m_regions_without_new_vertex; }
  std::size_t number_of_relocations() const { return 0; } // no relocation for triangles yet

  template <class OnRemoved, class OnCreated>
  std::pair<bool, Refusal_reason> try_region(Element_handle seed, Region_info& info,
                                             OnRemoved on_removed, OnCreated on_created)
  {
    const std::pair<bool, Refusal_reason> res = grow_from_initial_regions(
      m_opt, [&](Initial_region kind) { return grow_and_decide(m_ad.face(seed), info, kind); });
    if(!res.first) return res;
    for(Face f : m_faces) on_removed(m_ad.element(f));
    commit();
    for(Face f : m_new_faces) on_created(m_ad.element(f), face_quality(f));
    return res;
  }

  // ------------------------------------------------------------------ helpers
  double face_quality(Face f) const
  {
    return quality(m_ad.point(m_ad.vertex(f, 0)), m_ad.point(m_ad.vertex(f, 1)), m_ad.point(m_ad.vertex(f, 2)));
  }

  // The quality of the triangle (a, b, c), counter-clockwise, evaluated from its lexicographically
  // smallest vertex: a triangle gets the same value whatever vertex it is read from, so that a
  // star that rebuilds a triangle of the cavity is never "better" by a rounding error (two
  // triangulations of the same polygon would otherwise replace each other forever).
  double quality(const Point& a, const Point& b, const Point& c) const
  {
    if(less_point(b, a) && !less_point(c, b)) return checked_quality(m_q(b, c, a), b, c, a);
    if(less_point(c, a) && less_point(c, b)) return checked_quality(m_q(c, a, b), c, a, b);
    return checked_quality(m_q(a, b, c), a, b, c);
  }

  // Exposed for tests: the cavity of the last refused or accepted region.
  const std::vector<Face>& cavity() const { return m_faces; }

private:
  enum Shape { DISK, NOT_SIMPLE, NOT_DISK };

  static bool less_point(const Point& p, const Point& q)
  {
    const double px = CGAL::to_double(p.x()), qx = CGAL::to_double(q.x());
    if(px != qx) return px < qx;
    const double py = CGAL::to_double(p.y()), qy = CGAL::to_double(q.y());
    if(py != qy) return py < qy;
    if constexpr(Point_dimension<Point>::value == 3) return CGAL::to_double(p.z()) < CGAL::to_double(q.z());
    else return false;
  }

  bool in_cavity(Face f) const { return std::find(m_faces.begin(), m_faces.end(), f) != m_faces.end(); }
  void add(Face f) { m_faces.push_back(f); }

  // Would `v` become interior if `n` joined the cavity (every face around `v` in the cavity)?
  bool would_swallow_vertex(Vertex v, Face n)
  {
    m_ad.ring(v, n, m_ring);
    for(Face f : m_ring)
      if(f == m_ad.null_face() || (f != n && !in_cavity(f))) return false;
    return true;
  }

  bool is_addable(Face n, const Region_index& r)
  {
    if(n == m_ad.null_face() || in_cavity(n)) return false;
    if(!m_ad.is_changeable(n) || !(m_ad.region(n) == r)) return false;
    for(int k = 0; k < 3; ++k) {
      const Edge e = m_ad.edge(n, k);
      if(m_ad.is_constrained(e) && in_cavity(m_ad.opposite_face(e))) return false;
    }
    if(m_ad.has_vertex_constraints())
      for(int k = 0; k < 3; ++k) {
        const Vertex v = m_ad.vertex(n, k);
        if(!m_ad.is_vertex_removable(v) && would_swallow_vertex(v, n)) return false;
      }
    return true;
  }

  void initial_region(Face seed, const Region_index& r, Initial_region kind)
  {
    add(seed);
    if(kind == Initial_region::ELEMENT_ONLY) return;
    for(int k = 0; k < 3; ++k) {
      const Face n = m_ad.opposite_face(m_ad.edge(seed, k));
      if(is_addable(n, r)) add(n);
    }
    if(kind != Initial_region::FACET_AND_EDGE_NEIGHBORS) return;
    // The faces around each vertex of the seed, walked from the seed both ways through edges, so
    // the region stays connected through edges and never crosses a constraint.
    for(int k = 0; k < 3; ++k) {
      m_ad.ring(m_ad.vertex(seed, k), seed, m_ring_walk);
      const std::size_t n = m_ring_walk.size();
      for(std::size_t i = 1; i < n; ++i) {
        const Face f = m_ring_walk[i];
        if(in_cavity(f)) continue;
        if(!is_addable(f, r)) break;
        add(f);
      }
      for(std::size_t i = n - 1; i >= 1; --i) {
        const Face f = m_ring_walk[i];
        if(in_cavity(f)) continue;
        if(!is_addable(f, r)) break;
        add(f);
      }
    }
  }

  void compute_boundary()
  {
    m_boundary.clear();
    for(Face f : m_faces)
      for(int k = 0; k < 3; ++k) {
        const Edge e = m_ad.edge(f, k);
        if(!in_cavity(m_ad.opposite_face(e))) m_boundary.push_back(e);
      }
  }

  // Orders the boundary into a cycle; the cavity is a disk when its boundary is one simple cycle
  // and its Euler characteristic is 1 (on a surface, a cavity with a handle has one boundary
  // cycle too). Collects the interior vertices.
  Shape extract_cycle()
  {
    const std::size_t B = m_boundary.size();
    m_cycle.clear();
    m_pinched.clear();
    m_interior.clear();
    if(B < 3) return NOT_SIMPLE;
    for(std::size_t i = 0; i < B; ++i) {
      const Vertex s = m_ad.source(m_boundary[i]);
      for(std::size_t j = i + 1; j < B; ++j)
        if(m_ad.source(m_boundary[j]) == s) {
          if(std::find(m_pinched.begin(), m_pinched.end(), s) == m_pinched.end()) m_pinched.push_back(s);
          break;
        }
    }
    if(!m_pinched.empty()) return NOT_SIMPLE;
    std::size_t cur = 0;
    for(std::size_t steps = 0; steps < B; ++steps) {
      m_cycle.push_back(m_boundary[cur]);
      const Vertex t = m_ad.target(m_boundary[cur]);
      std::size_t next = B;
      for(std::size_t j = 0; j < B; ++j)
        if(m_ad.source(m_boundary[j]) == t) { next = j; break; }
      if(next == B) return NOT_SIMPLE;
      cur = next;
      if(cur == 0) break;
    }
    if(cur != 0 || m_cycle.size() != B) return NOT_SIMPLE; // several cycles
    m_cycle_vertices.resize(B);
    for(std::size_t j = 0; j < B; ++j) m_cycle_vertices[j] = m_ad.source(m_cycle[j]);
    for(Face f : m_faces)
      for(int k = 0; k < 3; ++k) {
        const Vertex v = m_ad.vertex(f, k);
        if(std::find(m_cycle_vertices.begin(), m_cycle_vertices.end(), v) == m_cycle_vertices.end() &&
           std::find(m_interior.begin(), m_interior.end(), v) == m_interior.end())
          m_interior.push_back(v);
      }
    const std::size_t F = m_faces.size();
    if((3 * F + B) % 2 != 0) return NOT_DISK;
    const std::size_t E = (3 * F + B) / 2, V = B + m_interior.size();
    if(V + F != E + 1) return NOT_DISK;
    for(Vertex v : m_interior)
      if(m_ad.has_vertex_constraints() && !m_ad.is_vertex_removable(v)) return NOT_DISK;
    return DISK;
  }

  // A face that makes a pinched or holed cavity closer to a disk: the one across the boundary
  // with the most edges on the cavity, preferring the faces around a pinched vertex.
  Face repair_candidate(const Region_index& r)
  {
    Face best = m_ad.null_face();
    int best_score = 0;
    for(const Edge& e : m_boundary) {
      const Face n = m_ad.opposite_face(e);
      if(!is_addable(n, r)) continue;
      int score = 0;
      for(int k = 0; k < 3; ++k) {
        if(in_cavity(m_ad.opposite_face(m_ad.edge(n, k)))) ++score;
        if(std::find(m_pinched.begin(), m_pinched.end(), m_ad.vertex(n, k)) != m_pinched.end()) score += 2;
      }
      if(score > best_score) { best_score = score; best = n; }
    }
    return best;
  }

  void compute_ring_points()
  {
    const std::size_t B = m_cycle.size();
    m_cpts.resize(B);
    m_cpts2.resize(B);
    for(std::size_t j = 0; j < B; ++j) {
      m_cpts[j] = m_ad.point(m_cycle_vertices[j]);
      m_cpts2[j] = m_ad.to_plane(m_cpts[j]);
    }
  }

  // Area centroid of the cavity in the plane (average of the boundary vertices if the cavity has
  // no area there). Coordinates are taken relative to a boundary vertex and divided by the
  // cavity's extent, for accuracy far from the origin and so that areas neither underflow nor
  // overflow (coordinates around 1e-200 or 1e+200).
  Point_2 centroid() const
  {
    const double ox = CGAL::to_double(m_cpts2[0].x()), oy = CGAL::to_double(m_cpts2[0].y());
    double extent = 0;
    for(const Point_2& p : m_cpts2)
      extent = (std::max)({extent, std::abs(CGAL::to_double(p.x()) - ox), std::abs(CGAL::to_double(p.y()) - oy)});
    if(extent > 0 && std::isfinite(extent)) {
      double sx = 0, sy = 0, sa = 0;
      for(Face f : m_faces) {
        double x[3], y[3];
        for(int k = 0; k < 3; ++k) {
          const Point_2 p = m_ad.to_plane(m_ad.point(m_ad.vertex(f, k)));
          x[k] = (CGAL::to_double(p.x()) - ox) / extent;
          y[k] = (CGAL::to_double(p.y()) - oy) / extent;
        }
        const double a = 0.5 * ((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
        sx += a * (x[0] + x[1] + x[2]) / 3.;
        sy += a * (y[0] + y[1] + y[2]) / 3.;
        sa += a;
      }
      if(sa > 0 && std::isfinite(sx / sa) && std::isfinite(sy / sa))
        return Point_2(ox + sx / sa * extent, oy + sy / sa * extent);
    }
    double sx = 0, sy = 0;
    for(const Point_2& p : m_cpts2) {
      sx += CGAL::to_double(p.x()) - ox;
      sy += CGAL::to_double(p.y()) - oy;
    }
    const double n = static_cast<double>(m_cpts2.size());
    return Point_2(ox + sx / n, oy + sy / n);
  }

  bool sees(std::size_t j, const Point_2& p) const
  {
    const std::size_t B = m_cpts2.size();
    return m_ad.orientation(m_cpts2[j], m_cpts2[(j + 1) % B], p) == CGAL::POSITIVE;
  }

  // Angle at `p` of the triangle (p, a, b), in (0, pi) for a counter-clockwise triangle.
  static double angle_at(const Point_2& p, const Point_2& a, const Point_2& b)
  {
    const double ax = CGAL::to_double(a.x()) - CGAL::to_double(p.x()), ay = CGAL::to_double(a.y()) - CGAL::to_double(p.y());
    const double bx = CGAL::to_double(b.x()) - CGAL::to_double(p.x()), by = CGAL::to_double(b.y()) - CGAL::to_double(p.y());
    return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  }

  // Evaluates the star of `p` (new vertex, apex < 0) or of the cycle vertex `apex`: every
  // triangle strictly counter-clockwise in the plane (exact), better than `bar`, winding once (the
  // fan of a boundary vertex turns by less than a full turn), no duplicated edge, and the
  // adaptor's own checks (the costly ones, last). Gives the worst quality and the number of
  // ill-shaped triangles.
  // The boundary edges of the star's triangles: all of them, or those not incident to `apex`.
  void star_triangles(int apex)
  {
    const std::size_t B = m_cycle.size();
    m_star.clear();
    for(std::size_t j = 0; j < B; ++j)
      if(apex < 0 || (j != static_cast<std::size_t>(apex) && (j + 1) % B != static_cast<std::size_t>(apex)))
        m_star.push_back(static_cast<int>(j));
  }

  bool is_close(const Point& p, int apex)
  {
    star_triangles(apex);
    return m_ad.is_star_close(p, m_cpts, m_star);
  }

  // The star of `p` (or of the cycle vertex `apex`), if valid and every triangle better than
  // `bar`: its worst triangle and its counts below each threshold of the run.
  bool evaluate_star(const Point& p, const Point_2& p2, int apex, double bar, double& worst,
                     std::vector<std::size_t>& ill)
  {
    const std::size_t B = m_cycle.size();
    star_triangles(apex);
    if(m_star.empty()) return false;
    for(int j : m_star)
      if(!sees(static_cast<std::size_t>(j), p2)) return false;
    worst = (std::numeric_limits<double>::max)();
    m_thresholds.reset(ill);
    for(int j : m_star) {
      const double q = quality(p, m_cpts[j], m_cpts[(j + 1) % B]);
      if(q <= bar) return false;
      worst = (std::min)(worst, q);
      m_thresholds.count(q, ill);
    }
    double turn = 0.;
    for(int j : m_star) turn += angle_at(p2, m_cpts2[j], m_cpts2[(j + 1) % B]);
    if(!(turn < (apex >= 0 ? 2. : 3.) * CGAL_PI)) return false;
    if(apex >= 0)
      for(std::size_t j = 0; j < B; ++j) {
        const std::size_t a = static_cast<std::size_t>(apex);
        if(j == a || j == (a + 1) % B || (j + 1) % B == a) continue;
        if(!m_ad.can_connect(m_cycle_vertices[a], m_cycle_vertices[j], m_faces)) return false;
      }
    return m_ad.is_star_valid(p, p2, m_cpts, m_cpts2, m_star);
  }

  // Local search in the plane for a valid point that maximizes the worst new triangle, from the
  // valid point `p`: a compass search over 8 directions with a shrinking step, as in 3D. Every
  // candidate is realized and checked like the first one.
  void optimize_point(Point& p, Point_2& p2, double& best, std::vector<std::size_t>& best_ill)
  {
    // A quarter of the distance to the nearest boundary vertex (std::hypot: no under- or
    // overflow at any scale).
    double h = (std::numeric_limits<double>::max)();
    for(const Point_2& q : m_cpts2)
      h = (std::min)(h, std::hypot(CGAL::to_double(q.x()) - CGAL::to_double(p2.x()),
                                   CGAL::to_double(q.y()) - CGAL::to_double(p2.y())));
    if(!(h > 0) || !std::isfinite(h)) return;
    h *= 0.25;
    const double h_min = h / 64;
    static const double a = 0.70710678118654752;
    static const double dirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {a, a}, {-a, -a}, {a, -a}, {-a, a}};
    int last = 0;
    for(int iter = 0; iter < 48 && h >= h_min; ++iter) {
      bool improved = false;
      for(int t = 0; t < 8; ++t) {
        const int d = (last + t) % 8;
        const Point_2 c(CGAL::to_double(p2.x()) + h * dirs[d][0], CGAL::to_double(p2.y()) + h * dirs[d][1]);
        Point cp;
        Point_2 cp2;
        if(!m_ad.realize(c, cp, cp2)) continue;
        double w;
        if(evaluate_star(cp, cp2, -1, best, w, m_ill_try)) {
          best = w;
          best_ill.swap(m_ill_try);
          p = cp;
          p2 = cp2;
          last = d;
          improved = true;
          break;
        }
      }
      if(!improved) h *= 0.5;
    }
  }

  std::pair<bool, Refusal_reason> grow_and_decide(Face seed, Region_info& info, Initial_region kind)
  {
    m_faces.clear();
    const Region_index r = m_ad.region(seed);
    initial_region(seed, r, kind);
    std::size_t expansions = 0;
    for(;;) {
      compute_boundary();
      info.size = m_faces.size();
      info.expansions = expansions;
      const Shape shape = extract_cycle();
      if(shape == NOT_DISK) return std::make_pair(false, Refusal_reason::NOT_A_BALL);
      if(shape == NOT_SIMPLE) {
        // Pinched or holed: fill the gap, as an expansion.
        if(expansions >= m_opt.maximum_number_of_expansions)
          return std::make_pair(false, Refusal_reason::NOT_A_BALL);
        const Face n = repair_candidate(r);
        if(n == m_ad.null_face()) return std::make_pair(false, Refusal_reason::NOT_A_BALL);
        add(n);
        ++expansions;
        continue;
      }
      if(!m_ad.set_frame(m_faces)) return std::make_pair(false, Refusal_reason::NOT_BETTER);
      compute_ring_points();
      const Point_2 c = centroid();
      Point p;
      Point_2 p2;
      if(!m_ad.realize(c, p, p2)) return std::make_pair(false, Refusal_reason::NOT_BETTER);

      m_failing.clear();
      for(std::size_t j = 0; j < m_cycle.size(); ++j)
        if(!sees(j, p2)) m_failing.push_back(j);
      if(m_failing.empty()) {
        const std::pair<bool, Refusal_reason> res = decide(p, p2, info);
        if(res.first || !m_opt.expand_when_not_better || expansions >= m_opt.maximum_number_of_expansions)
          return res;
        // Not better: grow behind the edges of the worst new triangles, worst first.
        m_order.clear();
        for(std::size_t j = 0; j < m_cycle.size(); ++j)
          m_order.emplace_back(quality(m_point, m_cpts[j], m_cpts[(j + 1) % m_cycle.size()]), j);
        std::sort(m_order.begin(), m_order.end());
        Face next = m_ad.null_face();
        for(const auto& e : m_order) {
          const Face n = m_ad.opposite_face(m_cycle[e.second]);
          if(is_addable(n, r)) { next = n; break; }
        }
        if(next == m_ad.null_face()) return res;
        add(next);
        ++expansions;
        continue;
      }
      if(expansions >= m_opt.maximum_number_of_expansions)
        return std::make_pair(false, Refusal_reason::STEP_CAP_REACHED);

      // The faces behind the failing edges, the one behind most failing edges first.
      m_behind.clear();
      for(std::size_t j : m_failing) {
        const Face n = m_ad.opposite_face(m_cycle[j]);
        auto it = std::find_if(m_behind.begin(), m_behind.end(), [&](const std::pair<Face, int>& e) { return e.first == n; });
        if(it == m_behind.end()) m_behind.emplace_back(n, 1);
        else ++it->second;
      }
      std::stable_sort(m_behind.begin(), m_behind.end(),
                       [](const std::pair<Face, int>& a, const std::pair<Face, int>& b) { return a.second > b.second; });
      Face next = m_ad.null_face();
      for(const auto& e : m_behind)
        if(is_addable(e.first, r)) { next = e.first; break; }
      if(next == m_ad.null_face()) {
        // Internal alternative elements: the faces behind the other edges of the cavity faces
        // that own a failing edge, which move the centre away from the blocking edge.
        for(std::size_t j : m_failing) {
          const Face f = m_ad.face(m_cycle[j]);
          for(int k = 0; k < 3 && next == m_ad.null_face(); ++k) {
            const Edge e = m_ad.edge(f, k);
            if(e == m_cycle[j]) continue;
            const Face n = m_ad.opposite_face(e);
            if(is_addable(n, r)) next = n;
          }
          if(next != m_ad.null_face()) break;
        }
      }
      if(next == m_ad.null_face()) return std::make_pair(false, Refusal_reason::BLOCKED_BY_CONSTRAINTS);
      add(next);
      ++expansions;
    }
  }

  std::pair<bool, Refusal_reason> decide(const Point& p0, const Point_2& p20, Region_info& info)
  {
    double worst_old = (std::numeric_limits<double>::max)();
    m_thresholds.reset(m_ill_old);
    for(Face f : m_faces) {
      const double q = face_quality(f);
      worst_old = (std::min)(worst_old, q);
      m_thresholds.count(q, m_ill_old);
    }
    info.worst_old_quality = worst_old;

    Point p = p0;
    Point_2 p2 = p20;
    double worst_new = 0.;
    bool valid = evaluate_star(p, p2, -1, -(std::numeric_limits<double>::max)(), worst_new, m_ill_new);
    if(valid && m_opt.vertex_placement == Vertex_placement::OPTIMIZED) {
      Point q = p;
      Point_2 q2 = p2;
      double wq = worst_new;
      m_ill_opt = m_ill_new;
      optimize_point(q, q2, wq, m_ill_opt);
      // The costly checks only on the point that would be kept: the optimized one, else the first.
      if(wq > worst_new && is_close(q, -1)) {
        p = q;
        p2 = q2;
        worst_new = wq;
        m_ill_new.swap(m_ill_opt);
      } else {
        valid = is_close(p, -1);
      }
    } else if(valid) {
      valid = is_close(p, -1);
    }
    m_apex = -1;
    m_point = p;
    bool ok = valid && worst_new > worst_old && Run_thresholds::not_more(m_ill_new, m_ill_old);

    if(m_opt.remesh_from_boundary_vertex) {
      // A fan from an existing boundary vertex that sees every edge not incident to it.
      int best_a = -1;
      double best_w = ok ? worst_new : worst_old;
      for(std::size_t a = 0; a < m_cycle.size(); ++a) {
        double w;
        if(!evaluate_star(m_cpts[a], m_cpts2[a], static_cast<int>(a), best_w, w, m_ill_try)) continue;
        if(Run_thresholds::not_more(m_ill_try, m_ill_old) && is_close(m_cpts[a], static_cast<int>(a))) { best_w = w; best_a = static_cast<int>(a); }
      }
      if(best_a >= 0) {
        m_apex = best_a;
        worst_new = best_w;
        ok = true;
      }
    }
    info.worst_new_quality = valid || m_apex >= 0 ? worst_new : 0.;
    if(!ok) return std::make_pair(false, Refusal_reason::NOT_BETTER);
    return std::make_pair(true, Refusal_reason::NOT_BETTER);
  }

  void commit()
  {
    m_new_faces.clear();
    m_ad.commit(m_faces, m_cycle, m_interior, m_point, m_apex, m_new_faces);
    m_faces_deleted += m_faces.size();
    m_faces_created += m_new_faces.size();
    m_vertices_removed += m_interior.size();
    if(m_apex < 0) ++m_vertices_created;
    else ++m_regions_without_new_vertex;
  }

  Adaptor& m_ad;
  QualityMeasure m_q;
  Cavity_options m_opt;
  Run_thresholds m_thresholds;

  // Buffers reused from one region to the next (no allocation in the steady state).
  std::vector<Face> m_faces, m_new_faces, m_ring, m_ring_walk;
  std::vector<Edge> m_boundary, m_cycle;
  std::vector<Vertex> m_cycle_vertices, m_interior, m_pinched;
  std::vector<Point> m_cpts;
  std::vector<Point_2> m_cpts2;
  std::vector<std::size_t> m_failing;
  std::vector<std::pair<Face, int>> m_behind;
  std::vector<int> m_star;
  std::vector<std::pair<double, std::size_t>> m_order;
  std::vector<std::size_t> m_ill_old, m_ill_new, m_ill_opt, m_ill_try; // counts below each threshold of the run
  int m_apex = -1;
  Point m_point;

  std::size_t m_faces_deleted = 0, m_faces_created = 0, m_vertices_created = 0, m_vertices_removed = 0,
              m_regions_without_new_vertex = 0;
};

// The engine factory of the triangle optimizers: `Triangle_radius_ratio` by default.
template <class Adaptor>
struct Engine_factory_triangles
{
  typedef Triangle_radius_ratio Default_measure;
  static constexpr std::size_t default_maximum_number_of_expansions = 20;
  Adaptor* adaptor;
  template <class Measure>
  std::unique_ptr<Triangle_cavity_engine<Adaptor, Measure>> operator()(const Measure& m, const Cavity_options& o) const
  {
    return std::make_unique<Triangle_cavity_engine<Adaptor, Measure>>(*adaptor, m, o);
  }
};

template <class Measure>
auto has_default_threshold_test(int) -> decltype(Measure::default_threshold(), std::true_type());
template <class Measure>
std::false_type has_default_threshold_test(long);

// The shared reader of the options (`run_backtracking()`) takes the measure's
// `default_threshold()`, or 0.1 if it has none; for the triangle measures that have none, the
// triangle optimizers put `default_triangle_quality_threshold()` in front of the pack.
template <class NamedParameters>
auto with_triangle_defaults(const NamedParameters& np)
{
  typedef typename CGAL::internal_np::Lookup_named_param_def<Mesh_backtracking::internal_np::quality_measure_t,
                                                             NamedParameters, Triangle_radius_ratio>::type Measure;
  if constexpr(CGAL::parameters::is_default_parameter<NamedParameters,
                                                      Mesh_backtracking::internal_np::quality_threshold_t>::value &&
               !decltype(has_default_threshold_test<Measure>(0))::value)
    return Mesh_backtracking::parameters::extend(np).quality_threshold(default_triangle_quality_threshold());
  else
    return np;
}

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_TRIANGLE_CAVITY_H
