// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_CAVITY_2_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_CAVITY_2_H

#include <CGAL/Mesh_backtracking/internal/Triangle_cavity.h>
#include <CGAL/assertions.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

// Face bases with constrained edges (`Constrained_triangulation_face_base_2` and those derived
// from it) and with a domain mark (`Delaunay_mesh_face_base_2`).
template <class F, class = void>
struct Has_constraint_flags : std::false_type {};
template <class F>
struct Has_constraint_flags<F, std::void_t<decltype(std::declval<const F&>().is_constrained(0)),
                                           decltype(std::declval<F&>().set_constraint(0, true))>>
  : std::true_type {};

template <class F, class = void>
struct Has_domain_mark : std::false_type {};
template <class F>
struct Has_domain_mark<F, std::void_t<decltype(std::declval<const F&>().is_in_domain()),
                                      decltype(std::declval<F&>().set_in_domain(true))>> : std::true_type {};

/*
  Adaptor of a CGAL 2D triangulation (`Triangulation_2`, `Constrained_triangulation_2`,
  `Constrained_Delaunay_triangulation_2`, ...) for `Triangle_cavity_engine`. The changeable faces
  are the finite faces in the domain: those marked `is_in_domain()` when the face base has the
  mark (`Delaunay_mesh_face_base_2`, as `refine_Delaunay_mesh_2()` leaves it), every finite face
  otherwise. Constrained edges (when the face base has constraint flags) are never crossed;
  vertices of `VertexMap` are never removed. The star is built with the TDS_2 API; the new faces
  keep the constraint flags of their boundary edges (copied from the outside side) and are
  marked in the domain.
*/
template <class Tr, class VertexMap>
class Triangulation_2_adaptor
{
public:
  typedef Tr Triangulation;
  typedef typename Tr::Face_handle Face;
  typedef typename Tr::Vertex_handle Vertex;
  typedef std::pair<Face, int> Edge;
  typedef int Region_index;
  typedef typename Tr::Geom_traits GT;
  typedef typename GT::Point_2 Point_2;
  typedef typename Tr::Point Point;
  typedef Face Element_handle;
  typedef typename Tr::Triangulation_data_structure::Face Face_type;

  static constexpr bool has_constraints = Has_constraint_flags<Face_type>::value;
  static constexpr bool has_domain = Has_domain_mark<Face_type>::value;

  Triangulation_2_adaptor(Tr& tr, VertexMap vertices, bool has_vertices)
    : m_tr(tr), m_vertices(vertices), m_has_vertices(has_vertices)
  {}

  Triangulation& triangulation() { return m_tr; }

  Face null_face() const { return Face(); }
  Element_handle element(Face f) const { return f; }
  Face face(Element_handle h) const { return h; }

  template <class F>
  void for_each_face(F f)
  {
    for(auto fit = m_tr.finite_faces_begin(), end = m_tr.finite_faces_end(); fit != end; ++fit) {
      Face fh = fit;
      if(in_domain(fh)) f(fh);
    }
  }

  bool is_changeable(Face f) const { return f != Face() && !m_tr.is_infinite(f) && in_domain(f); }
  Region_index region(Face) const { return 0; }

  Vertex vertex(Face f, int k) const { return f->vertex(k); }
  // The edge from vertex(k) to vertex(k+1): the TDS edge opposite vertex k+2.
  Edge edge(Face f, int k) const { return Edge(f, (k + 2) % 3); }
  Vertex source(const Edge& e) const { return e.first->vertex((e.second + 1) % 3); }
  Vertex target(const Edge& e) const { return e.first->vertex((e.second + 2) % 3); }
  Face face(const Edge& e) const { return e.first; }
  Face opposite_face(const Edge& e) const { return e.first->neighbor(e.second); }

  bool is_constrained(const Edge& e) const
  {
    if constexpr(has_constraints)
      return e.first->is_constrained(e.second);
    else
      return false;
  }

  bool has_vertex_constraints() const { return m_has_vertices; }
  bool is_vertex_removable(Vertex v) const { return !m_has_vertices || !get(m_vertices, v); }

  void ring(Vertex v, Face start, std::vector<Face>& out) const
  {
    out.clear();
    auto fc = m_tr.incident_faces(v, start), done = fc;
    do {
      out.push_back(fc);
      ++fc;
    } while(fc != done);
  }

  Point point(Vertex v) const { return v->point(); }

  bool set_frame(const std::vector<Face>&) { return true; }
  Point_2 to_plane(const Point& p) const { return p; }

  bool realize(const Point_2& c, Point& p, Point_2& c2) const
  {
    p = Point(c);
    c2 = c;
    return true;
  }

  CGAL::Orientation orientation(const Point_2& a, const Point_2& b, const Point_2& c) const
  {
    return m_tr.geom_traits().orientation_2_object()(a, b, c);
  }

  bool is_star_valid(const Point&, const Point_2&, const std::vector<Point>&, const std::vector<Point_2>&,
                     const std::vector<int>&) const
  {
    return true;
  }

  bool is_star_close(const Point&, const std::vector<Point>&, const std::vector<int>&) const { return true; }

  // In the plane, a diagonal of a simple polygon cannot already be an edge outside of it.
  bool can_connect(Vertex, Vertex, const std::vector<Face>&) const { return true; }

  void commit(const std::vector<Face>& cavity, const std::vector<Edge>& cycle, const std::vector<Vertex>& interior,
              const Point& new_point, int apex_index, std::vector<Face>& new_faces)
  {
    auto& tds = m_tr.tds();
    const std::size_t B = cycle.size();

    // The outside side of every boundary edge, read before anything is deleted.
    m_outside.clear();
    for(const Edge& e : cycle) {
      const Face n = e.first->neighbor(e.second);
      m_outside.push_back(Outside{n, m_tr.mirror_index(e.first, e.second), is_constrained(e)});
    }

    Vertex apex;
    if(apex_index < 0) {
      apex = tds.create_vertex();
      apex->set_point(new_point);
    } else {
      apex = source(cycle[apex_index]);
    }

    m_entries.clear();
    for(std::size_t b = 0; b < B; ++b) {
      const Vertex s = source(cycle[b]), t = target(cycle[b]);
      if(s == apex || t == apex) {
        // An edge incident to the apex stays on the boundary: the new face containing it is
        // matched with the outside face below.
        m_entries.push_back(Entry{key(s, t), m_outside[b].face, m_outside[b].index, true, m_outside[b].constrained});
        continue;
      }
      Face nf = tds.create_face(apex, s, t);
      nf->set_neighbor(0, m_outside[b].face);
      m_outside[b].face->set_neighbor(m_outside[b].index, nf);
      if constexpr(has_constraints) nf->set_constraint(0, m_outside[b].constrained);
      if constexpr(has_domain) nf->set_in_domain(true);
      new_faces.push_back(nf);
      m_entries.push_back(Entry{key(t, apex), nf, 1, false, false});
      m_entries.push_back(Entry{key(apex, s), nf, 2, false, false});
    }
    std::sort(m_entries.begin(), m_entries.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
    CGAL_assertion(m_entries.size() % 2 == 0);
    for(std::size_t k = 0; k + 1 < m_entries.size(); k += 2) {
      Entry& a = m_entries[k];
      Entry& b = m_entries[k + 1];
      CGAL_assertion(a.key == b.key);
      CGAL_assertion(!(a.outside && b.outside));
      a.face->set_neighbor(a.index, b.face);
      b.face->set_neighbor(b.index, a.face);
      if constexpr(has_constraints) {
        if(a.outside) b.face->set_constraint(b.index, a.constrained);
        if(b.outside) a.face->set_constraint(a.index, b.constrained);
      }
    }
    for(Face nf : new_faces)
      for(int k = 0; k < 3; ++k) nf->vertex(k)->set_face(nf);
    for(Face f : cavity) tds.delete_face(f);
    for(Vertex v : interior) tds.delete_vertex(v);
  }

private:
  bool in_domain(Face f) const
  {
    if constexpr(has_domain)
      return f->is_in_domain();
    else
      return true;
  }

  typedef std::pair<const void*, const void*> Key;
  static Key key(Vertex a, Vertex b)
  {
    const void* pa = static_cast<const void*>(&*a);
    const void* pb = static_cast<const void*>(&*b);
    return std::less<const void*>()(pa, pb) ? Key(pa, pb) : Key(pb, pa);
  }

  struct Outside
  {
    Face face;
    int index;
    bool constrained;
  };
  struct Entry
  {
    Key key;
    Face face;
    int index;
    bool outside;
    bool constrained;
  };

  Tr& m_tr;
  VertexMap m_vertices;
  bool m_has_vertices;
  std::vector<Outside> m_outside;
  std::vector<Entry> m_entries;
};

/// The 2D engine: the triangle cavity machinery on a 2D triangulation.
template <class Tr, class VertexMap, class QualityMeasure>
using Cavity_engine_2 = Triangle_cavity_engine<Triangulation_2_adaptor<Tr, VertexMap>, QualityMeasure>;

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_CAVITY_2_H
