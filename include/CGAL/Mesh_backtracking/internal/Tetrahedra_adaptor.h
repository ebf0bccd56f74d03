// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_TETRAHEDRA_ADAPTOR_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_TETRAHEDRA_ADAPTOR_H

#include <CGAL/Mesh_backtracking/internal/Cavity_engine.h>
#include <CGAL/Mesh_backtracking/internal/Element_set.h>
#include <CGAL/assertions.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

/*
  The adaptor of `Cavity_engine` for tetrahedra, on any CGAL `Triangulation_3` (the triangulation
  of a C3T3 or a plain one). It gives the engine the cells, their facets and neighbours, the exact
  `Orientation_3`, the ball check and the rebuild; what the cells mean (domain, subdomains,
  constraints, bookkeeping) is asked of the `Domain` (`C3T3_domain`, `Triangulation_3_domain`):

    typedef Triangulation; typedef Region_index;
    Triangulation& triangulation();
    bool is_changeable(Cell_handle) const;           // finite, inside the domain, selected
    Region_index region(Cell_handle) const;
    bool is_facet_constrained(Cell_handle, int) const;
    bool has_edge_constraints() const;
    bool is_edge_constrained(Vertex_handle, Vertex_handle) const;
    bool has_vertex_constraints() const;
    bool is_vertex_removable(Vertex_handle) const;   // may disappear inside a cavity
    bool is_inside(Cell_handle) const;               // in the domain (changeable or not)
    typedef Patch_key;                               // with operator<
    Patch_key patch(Cell_handle, int) const;         // the surface patch of a constrained facet
    bool is_vertex_movable(Vertex_handle) const;     // may move on its surface patch (not on a
                                                     // feature, not a corner; Boundary_mode::TOLERANCE)
    void before_remove(const std::vector<Cell_handle>& cavity);
    void after_insert(Vertex_handle new_vertex_or_null, const std::vector<Cell_handle>& cells,
                      const std::vector<Facet>& facets_on_boundary, const Region_index&);
        // `facets_on_boundary` are the facets of the new cells shared with cells outside the
        // cavity: they keep their meaning, which the domain copies from the outside side
*/
template <class Domain>
class Tetrahedra_adaptor
{
public:
  typedef typename Domain::Triangulation Tr;
  typedef typename Domain::Region_index Region_index;
  typedef typename Domain::Patch_key Patch_key;
  typedef typename Tr::Cell_handle Element;
  typedef typename Tr::Vertex_handle Vertex;
  typedef typename Tr::Facet Facet;
  typedef typename Tr::Geom_traits GT;
  typedef typename GT::Point_3 Point;
  typedef Point Plane_point;
  typedef typename Tr::Point Tr_point;
  typedef Key_hash<Tetrahedra_adaptor> Element_hash;

  static constexpr int dimension = 3;
  static constexpr int number_of_ridges = 6; // the edges
  static constexpr bool has_plane_map = false;
  static constexpr bool checks_stars = false;

  struct Frame {};
  // The ball check's buffers (one per region grower).
  struct Topology
  {
    std::vector<Vertex> pinched; // never filled: a cavity that is not a ball is refused
    std::vector<Vertex> vertices; // the boundary vertices, sorted
    std::vector<std::array<int, 3>> triangles, edges;
    std::vector<int> components;
    std::vector<std::pair<int, int>> link;
  };

  explicit Tetrahedra_adaptor(Domain& domain) : m_domain(domain), m_tr(domain.triangulation()) {}

  Domain& domain() { return m_domain; }
  Tr& triangulation() { return m_tr; }

  Element null_element() const { return Element(); }
  Vertex null_vertex() const { return Vertex(); }
  static std::uint64_t element_key(Element c) { return address_key(c); }
  static std::uint64_t vertex_key(Vertex v) { return address_key(v); }

  template <class F>
  void for_each_element(F f) const
  {
    for(auto cit = m_tr.finite_cells_begin(), end = m_tr.finite_cells_end(); cit != end; ++cit) {
      Element c = cit;
      if(m_domain.is_changeable(c)) f(c);
    }
  }

  bool is_changeable(Element c) const { return c != Element() && m_domain.is_changeable(c); }
  Region_index region(Element c) const { return m_domain.region(c); }
  Element incident_element(Vertex v) const { return v->cell(); }
  Vertex vertex(Element c, int k) const { return c->vertex(k); }
  Element neighbor(Element c, int i) const { return c->neighbor(i); }
  Point point(Vertex v) const { return m_tr.geom_traits().construct_point_3_object()(v->point()); }
  CGAL::Comparison_result compare(const Point& p, const Point& q) const
  {
    return m_tr.geom_traits().compare_xyz_3_object()(p, q);
  }
  CGAL::Orientation orientation(const std::array<Point, 4>& p) const
  {
    return m_tr.geom_traits().orientation_3_object()(p[0], p[1], p[2], p[3]);
  }

  bool is_facet_constrained(Element c, int i) const { return m_domain.is_facet_constrained(c, i); }

  // ---------------------------------------------------------------- boundary moves
  bool is_inside(Element c) const { return c != Element() && !m_tr.is_infinite(c) && m_domain.is_inside(c); }
  bool is_infinite(Element c) const { return m_tr.is_infinite(c); }
  bool is_vertex_movable(Vertex v) const { return !m_tr.is_infinite(v) && m_domain.is_vertex_movable(v); }
  Patch_key patch(Element c, int i) const { return m_domain.patch(c, i); }

  // `f(c, i)` for every constrained facet of the domain, once (seen from a cell of the domain).
  template <class F>
  void for_each_constrained_facet(F f) const
  {
    for(auto cit = m_tr.finite_cells_begin(), end = m_tr.finite_cells_end(); cit != end; ++cit) {
      const Element c = cit;
      if(!is_inside(c)) continue;
      for(int i = 0; i < 4; ++i) {
        if(!m_domain.is_facet_constrained(c, i)) continue;
        const Element n = c->neighbor(i);
        if(is_inside(n) && address_key(n) < address_key(c)) continue;
        f(c, i);
      }
    }
  }

  // Whether the infinite cells bound a convex hull (a Delaunay or regular triangulation, a C3T3):
  // locally convex at every hull edge. A mesh read from a file may instead put an infinite cell on
  // every boundary facet of a domain that is not convex: its infinite cells carry no geometry.
  bool is_hull_convex() const
  {
    for(auto cit = m_tr.all_cells_begin(), end = m_tr.all_cells_end(); cit != end; ++cit)
      if(m_tr.is_infinite(cit) && !keeps_hull_convex(cit, Vertex(), Point())) return false;
    return true;
  }

  // Moves `v` to `p` (its weight kept, on a weighted triangulation).
  void move_vertex(Vertex v, const Point& p)
  {
    if constexpr(std::is_same<Tr_point, Point>::value) v->set_point(p);
    else v->set_point(Tr_point(p, v->point().weight()));
  }

  // Whether the convex hull stays convex around the infinite cell `c` when its vertex `v` moves
  // to `p`: across each edge of its hull facet, the far vertex of the next hull facet is not
  // beyond the moved facet, and the moved vertex not beyond the next facet (a point beyond a hull
  // facet makes the infinite cell, with the point in the place of the infinite vertex, positive).
  bool keeps_hull_convex(Element c, Vertex v, const Point& p) const
  {
    const int inf = c->index(m_tr.infinite_vertex());
    auto at = [&](Element x, int k) { return x->vertex(k) == v ? p : point(x->vertex(k)); };
    for(int j = 0; j < 4; ++j) {
      if(j == inf) continue;
      const Element n = c->neighbor(j);
      const int nj = n->index(c);
      const int ninf = n->index(m_tr.infinite_vertex());
      std::array<Point, 4> q;
      for(int k = 0; k < 4; ++k) q[k] = k == inf ? at(n, nj) : at(c, k);
      if(orientation(q) == CGAL::POSITIVE) return false;
      for(int k = 0; k < 4; ++k) q[k] = k == ninf ? at(c, j) : at(n, k);
      if(orientation(q) == CGAL::POSITIVE) return false;
    }
    return true;
  }
  bool has_vertex_constraints() const { return m_domain.has_vertex_constraints(); }
  bool is_vertex_removable(Vertex v) const { return m_domain.is_vertex_removable(v); }
  bool has_ridge_constraints() const { return m_domain.has_edge_constraints(); }
  bool is_ridge_constrained(Element c, int r) const
  {
    return m_domain.is_edge_constrained(c->vertex(ridge_vertices(r)[0]), c->vertex(ridge_vertices(r)[1]));
  }

  // The local indices of the vertices of edge `r`.
  static const std::array<int, 2>& ridge_vertices(int r)
  {
    static const std::array<int, 2> e[6] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    return e[r];
  }

  // The cells around edge `r` of `c`, from `c`, in the order of the triangulation's circulator.
  void ring(Element c, int r, std::vector<Element>& out) const
  {
    out.clear();
    auto start = m_tr.incident_cells(c, ridge_vertices(r)[0], ridge_vertices(r)[1]);
    auto cc = start;
    do {
      out.push_back(cc);
      ++cc;
    } while(cc != start);
  }

  // The boundary of the cavity is a closed, connected 2-manifold of Euler characteristic 2.
  Cavity_topology check_topology(const std::vector<Element>&, const std::vector<Facet>& boundary, Topology& t) const
  {
    return is_ball(boundary, t) ? Cavity_topology::BALL : Cavity_topology::NOT_A_BALL;
  }

  // Replaces the cavity by the star of the apex: a new vertex at `p` (with the TDS's
  // `insert_in_hole()`), or the boundary vertex `apex`. Returns the number of vertices removed.
  std::size_t commit(const std::vector<Element>& cells, const std::vector<Facet>& boundary, const Topology& t,
                     Vertex apex, const Point& p, std::vector<Element>& new_cells)
  {
    auto& tds = m_tr.tds();
    const Region_index r = m_domain.region(cells.front());

    // Interior vertices of the cavity: vertices of cavity cells not on a boundary facet (the ball
    // check sorted the boundary vertices).
    const std::vector<Vertex>& bverts = t.vertices;
    m_interior.clear();
    for(Element c : cells)
      for(int k = 0; k < 4; ++k) {
        Vertex v = c->vertex(k);
        if(!std::binary_search(bverts.begin(), bverts.end(), v) &&
           std::find(m_interior.begin(), m_interior.end(), v) == m_interior.end())
          m_interior.push_back(v);
      }

    m_domain.before_remove(cells);
    m_new_outside.clear();
    const bool new_vertex = (apex == Vertex());
    if(new_vertex) {
      // The cells outside must not carry a conflict mark (`insert_in_hole()` walks the marks).
      // The new cells are listed in the order of the boundary facets (the outside side of each,
      // read before the hole is made, finds its new cell), so that the driver sees them in the
      // same order whatever the order in which the TDS creates them.
      m_outside.clear();
      for(const Facet& f : boundary) {
        const Element n = f.first->neighbor(f.second);
        n->tds_data().clear();
        m_outside.emplace_back(n, n->index(f.first));
      }
      apex = tds.insert_in_hole(cells.begin(), cells.end(), boundary.front().first, boundary.front().second);
      apex->set_point(Tr_point(p));
      for(const auto& o : m_outside) {
        const Element nc = o.first->neighbor(o.second);
        new_cells.push_back(nc);
        m_new_outside.push_back(Facet(nc, nc->index(apex)));
      }
    } else {
      build_star_of_vertex(cells, boundary, apex, new_cells);
    }
    for(Vertex v : m_interior) tds.delete_vertex(v);
    m_domain.after_insert(new_vertex ? apex : Vertex(), new_cells, m_new_outside, r);
#ifdef CGAL_MESH_BACKTRACKING_CHECK_EXPENSIVE
    // Local checks of the new cells (a global `is_valid()` would also test the Euler relation
    // of the whole TDS, which fails on triangulations of domains that are not balls).
    for(Element nc : new_cells) {
      for(int k = 0; k < 4; ++k) {
        Element n = nc->neighbor(k);
        CGAL_assertion(n != Element() && n->has_neighbor(nc));
        CGAL_assertion(n->neighbor(n->index(nc)) == nc);
        CGAL_assertion(nc->vertex(k)->cell()->has_vertex(nc->vertex(k)));
      }
      CGAL_assertion(m_tr.is_infinite(nc) ||
                     orientation({point(nc->vertex(0)), point(nc->vertex(1)), point(nc->vertex(2)),
                                  point(nc->vertex(3))}) == CGAL::POSITIVE);
    }
#endif
    return m_interior.size();
  }

  // Replaces the cavity (no vertex inside it) by the tetrahedra `tets`, each positively oriented,
  // whose faces pair up with one another and with the boundary facets (the engine checked it:
  // an edge removal). Returns the number of vertices removed (none).
  std::size_t commit_cells(const std::vector<Element>& cells, const std::vector<Facet>& boundary,
                           const std::vector<std::array<Vertex, 4>>& tets, std::vector<Element>& new_cells)
  {
    auto& tds = m_tr.tds();
    const Region_index r = m_domain.region(cells.front());
    m_domain.before_remove(cells);
    m_new_outside.clear();
    m_outside.clear();
    m_faces.clear();
    // The outside side of every boundary facet, read before anything is deleted.
    for(const Facet& f : boundary) {
      const Element n = f.first->neighbor(f.second);
      m_outside.emplace_back(n, n->index(f.first));
      register_face(n, n->index(f.first), f.first, f.second);
    }
    for(const std::array<Vertex, 4>& t : tets) {
      const Element nc = tds.create_cell(t[0], t[1], t[2], t[3]);
      new_cells.push_back(nc);
      for(int k = 0; k < 4; ++k) register_new_face(nc, k);
    }
    pair_faces(new_cells);
    for(const auto& o : m_outside) {
      const Element nc = o.first->neighbor(o.second);
      m_new_outside.push_back(Facet(nc, nc->index(o.first)));
    }
    for(Element c : cells) tds.delete_cell(c);
    m_domain.after_insert(Vertex(), new_cells, m_new_outside, r);
    return 0;
  }

private:
  // The boundary of the cavity is a ball's: see `check_topology()`.
  static bool is_ball(const std::vector<Facet>& boundary, Topology& t)
  {
    // Local indices of the boundary vertices.
    std::vector<Vertex>& bverts = t.vertices;
    bverts.clear();
    for(const Facet& f : boundary)
      for(int k = 0; k < 4; ++k)
        if(k != f.second) bverts.push_back(f.first->vertex(k));
    std::sort(bverts.begin(), bverts.end());
    bverts.erase(std::unique(bverts.begin(), bverts.end()), bverts.end());
    auto vid = [&](Vertex v) {
      return static_cast<int>(std::lower_bound(bverts.begin(), bverts.end(), v) - bverts.begin());
    };
    const int F = static_cast<int>(boundary.size());
    const int V = static_cast<int>(bverts.size());
    t.triangles.resize(F);
    for(int k = 0; k < F; ++k) {
      // Consistently oriented triples, so that vertex links can be walked.
      const Facet& f = boundary[k];
      for(int j = 0; j < 3; ++j) t.triangles[k][j] = vid(f.first->vertex(Tr::vertex_triple_index(f.second, j)));
    }
    // Edges: each must be shared by exactly two facets.
    t.edges.clear();
    for(int k = 0; k < F; ++k)
      for(int a = 0; a < 3; ++a) {
        int u = t.triangles[k][a], w = t.triangles[k][(a + 1) % 3];
        if(u > w) std::swap(u, w);
        t.edges.push_back({u, w, k});
      }
    std::sort(t.edges.begin(), t.edges.end());
    const int E2 = static_cast<int>(t.edges.size());
    if(E2 % 2 != 0) return false;
    for(int k = 0; k < E2; k += 2) {
      if(t.edges[k][0] != t.edges[k + 1][0] || t.edges[k][1] != t.edges[k + 1][1]) return false;
      if(k + 2 < E2 && t.edges[k + 2][0] == t.edges[k][0] && t.edges[k + 2][1] == t.edges[k][1]) return false;
    }
    const int E = E2 / 2;
    if(V - E + F != 2) return false;
    // Connected: union-find over facets through their edges.
    std::vector<int>& uf = t.components;
    uf.resize(F);
    for(int k = 0; k < F; ++k) uf[k] = k;
    auto find = [&](int x) {
      while(uf[x] != x) {
        uf[x] = uf[uf[x]];
        x = uf[x];
      }
      return x;
    };
    int components = F;
    for(int k = 0; k < E2; k += 2) {
      const int a = find(t.edges[k][2]), b = find(t.edges[k + 1][2]);
      if(a != b) {
        uf[a] = b;
        --components;
      }
    }
    if(components != 1) return false;
    // Vertex links are single cycles: around each vertex, count the facets (= link edges) and
    // walk the link; a pinched vertex has a link made of several cycles.
    for(int v = 0; v < V; ++v) {
      t.link.clear();
      for(int k = 0; k < F; ++k)
        for(int a = 0; a < 3; ++a)
          if(t.triangles[k][a] == v) t.link.push_back({t.triangles[k][(a + 1) % 3], t.triangles[k][(a + 2) % 3]});
      // Walk: the link is oriented (consistent orientation), follow next = entry starting at end.
      int start = t.link[0].first, cur = t.link[0].second, steps = 1;
      while(cur != start && steps <= static_cast<int>(t.link.size())) {
        bool found = false;
        for(const auto& e : t.link)
          if(e.first == cur) {
            cur = e.second;
            found = true;
            break;
          }
        if(!found) return false;
        ++steps;
      }
      if(cur != start || steps != static_cast<int>(t.link.size())) return false;
    }
    return true;
  }

  // The star of the boundary vertex `apex`: one new cell per boundary facet not incident to it;
  // the facets incident to it stay on the boundary, matched with the faces of the new cells.
  void build_star_of_vertex(const std::vector<Element>& cells, const std::vector<Facet>& boundary, Vertex apex,
                            std::vector<Element>& new_cells)
  {
    auto& tds = m_tr.tds();
    // The outside side of every boundary facet, read before anything is deleted.
    m_outside.clear();
    for(const Facet& f : boundary) {
      Element n = f.first->neighbor(f.second);
      m_outside.emplace_back(n, n->index(f.first));
    }
    m_faces.clear();
    m_outside_faces.clear();
    for(std::size_t b = 0; b < boundary.size(); ++b) {
      const Facet& f = boundary[b];
      const Element c = f.first;
      const int i = f.second;
      if(c->has_vertex(apex) && c->index(apex) != i) {
        register_face(m_outside[b].first, m_outside[b].second, c, i);
        m_outside_faces.push_back(Facet(m_outside[b].first, m_outside[b].second));
        continue;
      }
      std::array<Vertex, 4> vs;
      for(int k = 0; k < 4; ++k) vs[k] = (k == i) ? apex : c->vertex(k);
      Element nc = tds.create_cell(vs[0], vs[1], vs[2], vs[3]);
      new_cells.push_back(nc);
      tds.set_adjacency(nc, i, m_outside[b].first, m_outside[b].second);
      m_new_outside.push_back(Facet(nc, i));
      for(int k = 0; k < 4; ++k)
        if(k != i) register_new_face(nc, k);
    }
    // Match the faces that contain the apex (they pair up: `star_faces_pair_up()` accepted the
    // region).
    pair_faces(new_cells);
    // The faces of new cells matched with an outside cell (boundary facets incident to the apex).
    for(const Facet& of : m_outside_faces) {
      Element nc = of.first->neighbor(of.second);
      m_new_outside.push_back(Facet(nc, nc->index(of.first)));
    }
    for(Element c : cells) tds.delete_cell(c);
  }

  // Makes the faces registered in `m_faces` neighbours, two by two (each key twice), and points
  // the vertices of the new cells to them.
  void pair_faces(const std::vector<Element>& new_cells)
  {
    auto& tds = m_tr.tds();
    std::sort(m_faces.begin(), m_faces.end(), [](const Face_entry& a, const Face_entry& b) { return a.key < b.key; });
    CGAL_assertion(m_faces.size() % 2 == 0);
    for(std::size_t k = 0; k + 1 < m_faces.size(); k += 2) {
      CGAL_assertion(m_faces[k].key == m_faces[k + 1].key);
      tds.set_adjacency(m_faces[k].cell, m_faces[k].index, m_faces[k + 1].cell, m_faces[k + 1].index);
    }
    for(Element nc : new_cells)
      for(int k = 0; k < 4; ++k) nc->vertex(k)->set_cell(nc);
  }

  struct Face_entry
  {
    std::array<std::uint64_t, 3> key;
    Element cell;
    int index;
  };

  void register_new_face(Element nc, int k)
  {
    Face_entry e;
    int idx = 0;
    for(int j = 0; j < 4; ++j)
      if(j != k) e.key[idx++] = vertex_key(nc->vertex(j));
    std::sort(e.key.begin(), e.key.end());
    e.cell = nc;
    e.index = k;
    m_faces.push_back(e);
  }

  // The outside cell `n` (facet `j`) of a boundary facet (c, i) incident to the apex.
  void register_face(Element n, int j, Element c, int i)
  {
    Face_entry e;
    int idx = 0;
    for(int k = 0; k < 4; ++k)
      if(k != i) e.key[idx++] = vertex_key(c->vertex(k));
    std::sort(e.key.begin(), e.key.end());
    e.cell = n;
    e.index = j;
    m_faces.push_back(e);
  }

  Domain& m_domain;
  Tr& m_tr;

  // Buffers of `commit()`, reused from one region to the next.
  std::vector<Vertex> m_interior;
  std::vector<Facet> m_new_outside, m_outside_faces;
  std::vector<std::pair<Element, int>> m_outside;
  std::vector<Face_entry> m_faces;
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_TETRAHEDRA_ADAPTOR_H
