// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_TRIANGULATION_2_ADAPTOR_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_TRIANGULATION_2_ADAPTOR_H

#include <CGAL/Mesh_backtracking/internal/Cavity_engine.h>
#include <CGAL/Mesh_backtracking/internal/Disk_topology.h>
#include <CGAL/Mesh_backtracking/internal/Element_set.h>
#include <CGAL/assertions.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cstdint>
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
  The adaptor of `Cavity_engine` for a CGAL 2D triangulation (`Triangulation_2`,
  `Constrained_triangulation_2`, `Constrained_Delaunay_triangulation_2`, ...). The changeable faces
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
  typedef typename Tr::Face_handle Element;
  typedef typename Tr::Vertex_handle Vertex;
  typedef std::pair<Element, int> Edge;
  typedef int Region_index;
  typedef typename Tr::Geom_traits GT;
  typedef typename Tr::Point Point;
  typedef Point Plane_point;
  typedef typename Tr::Triangulation_data_structure::Face Face_type;
  typedef Key_hash<Triangulation_2_adaptor> Element_hash;
  typedef Disk_topology<Element, Vertex> Topology;
  struct Frame {};

  static constexpr int dimension = 2;
  static constexpr int number_of_ridges = 3; // the vertices
  static constexpr bool has_plane_map = false;
  static constexpr bool checks_stars = false;
  static constexpr bool has_constraints = Has_constraint_flags<Face_type>::value;
  static constexpr bool has_domain = Has_domain_mark<Face_type>::value;

  Triangulation_2_adaptor(Tr& tr, VertexMap vertices, bool has_vertices)
    : m_tr(tr), m_vertices(vertices), m_has_vertices(has_vertices)
  {}

  Triangulation& triangulation() { return m_tr; }

  Element null_element() const { return Element(); }
  Vertex null_vertex() const { return Vertex(); }
  static std::uint64_t element_key(Element f) { return address_key(f); }
  static std::uint64_t vertex_key(Vertex v) { return address_key(v); }

  template <class F>
  void for_each_element(F f) const
  {
    for(auto fit = m_tr.finite_faces_begin(), end = m_tr.finite_faces_end(); fit != end; ++fit) {
      Element fh = fit;
      if(in_domain(fh)) f(fh);
    }
  }

  bool is_changeable(Element f) const { return f != Element() && !m_tr.is_infinite(f) && in_domain(f); }
  Region_index region(Element) const { return 0; }
  Vertex vertex(Element f, int k) const { return f->vertex(k); }
  Element neighbor(Element f, int i) const { return f->neighbor(i); }
  Point point(Vertex v) const { return v->point(); }
  CGAL::Comparison_result compare(const Point& p, const Point& q) const
  {
    return m_tr.geom_traits().compare_xy_2_object()(p, q);
  }
  CGAL::Orientation orientation(const std::array<Point, 3>& p) const
  {
    return m_tr.geom_traits().orientation_2_object()(p[0], p[1], p[2]);
  }

  bool is_facet_constrained(Element f, int i) const
  {
    if constexpr(has_constraints)
      return f->is_constrained(i);
    else {
      (void)f, (void)i;
      return false;
    }
  }
  bool has_vertex_constraints() const { return m_has_vertices; }
  bool is_vertex_removable(Vertex v) const { return !m_has_vertices || !get(m_vertices, v); }
  // The ridges of a triangle are its vertices: their constraints are the vertex constraints.
  bool has_ridge_constraints() const { return false; }
  bool is_ridge_constrained(Element, int) const { return false; }

  // The faces around vertex `k` of `f`, counter-clockwise from `f`.
  void ring(Element f, int k, std::vector<Element>& out) const
  {
    out.clear();
    auto fc = m_tr.incident_faces(f->vertex(k), f), done = fc;
    do {
      out.push_back(fc);
      ++fc;
    } while(fc != done);
  }

  Cavity_topology check_topology(const std::vector<Element>& cells, const std::vector<Edge>& boundary,
                                 Topology& t) const
  {
    return check_disk(*this, cells, boundary, t);
  }

  // Replaces the cavity by the star of `new_point` (apex null) or of the cycle vertex `apex`,
  // with the TDS_2 API; the interior vertices are removed. Returns their number.
  std::size_t commit(const std::vector<Element>& cavity, const std::vector<Edge>&, const Topology& t, Vertex apex,
                     const Point& new_point, std::vector<Element>& new_faces)
  {
    auto& tds = m_tr.tds();
    const std::vector<Edge>& cycle = t.cycle;
    const std::size_t B = cycle.size();
    auto source = [](const Edge& e) { return e.first->vertex((e.second + 1) % 3); };
    auto target = [](const Edge& e) { return e.first->vertex((e.second + 2) % 3); };

    // The outside side of every boundary edge, read before anything is deleted.
    m_outside.clear();
    for(const Edge& e : cycle) {
      const Element n = e.first->neighbor(e.second);
      m_outside.push_back(Outside{n, m_tr.mirror_index(e.first, e.second), is_facet_constrained(e.first, e.second)});
    }

    if(apex == Vertex()) {
      apex = tds.create_vertex();
      apex->set_point(new_point);
    }

    m_entries.clear();
    for(std::size_t b = 0; b < B; ++b) {
      const Vertex s = source(cycle[b]), e = target(cycle[b]);
      if(s == apex || e == apex) {
        // An edge incident to the apex stays on the boundary: the new face containing it is
        // matched with the outside face below.
        m_entries.push_back(Entry{key(s, e), m_outside[b].face, m_outside[b].index, true, m_outside[b].constrained});
        continue;
      }
      Element nf = tds.create_face(apex, s, e);
      nf->set_neighbor(0, m_outside[b].face);
      m_outside[b].face->set_neighbor(m_outside[b].index, nf);
      if constexpr(has_constraints) nf->set_constraint(0, m_outside[b].constrained);
      if constexpr(has_domain) nf->set_in_domain(true);
      new_faces.push_back(nf);
      m_entries.push_back(Entry{key(e, apex), nf, 1, false, false});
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
    for(Element nf : new_faces)
      for(int k = 0; k < 3; ++k) nf->vertex(k)->set_face(nf);
    for(Element f : cavity) tds.delete_face(f);
    for(Vertex v : t.interior) tds.delete_vertex(v);
    return t.interior.size();
  }

private:
  bool in_domain(Element f) const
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
    Element face;
    int index;
    bool constrained;
  };
  struct Entry
  {
    Key key;
    Element face;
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

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_TRIANGULATION_2_ADAPTOR_H
