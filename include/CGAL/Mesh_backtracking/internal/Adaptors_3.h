// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_ADAPTORS_3_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_ADAPTORS_3_H

#include <CGAL/property_map.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

/*
  Adaptor of a `Mesh_complex_3_in_triangulation_3`: the changeable cells are the cells in the
  complex (and selected); a region is a subdomain; facets in the complex (boundary, interfaces and
  internal surfaces), edges in the complex (features) are constraints; a vertex may be removed
  only if it lies in a volume (dimension 3) and is not a corner.
*/
template <class C3T3, class CellSelector>
class C3T3_adaptor
{
public:
  typedef typename C3T3::Triangulation Triangulation;
  typedef typename C3T3::Subdomain_index Region_index;
  typedef typename Triangulation::Cell_handle Cell_handle;
  typedef typename Triangulation::Vertex_handle Vertex_handle;
  typedef typename Triangulation::Facet Facet;

  C3T3_adaptor(C3T3& c3t3, CellSelector selector) : m_c3t3(c3t3), m_selector(selector) {}

  Triangulation& triangulation() { return m_c3t3.triangulation(); }

  bool is_changeable(Cell_handle c) const { return m_c3t3.is_in_complex(c) && get(m_selector, c); }
  Region_index region(Cell_handle c) const { return m_c3t3.subdomain_index(c); }
  bool is_facet_constrained(Cell_handle c, int i) const { return m_c3t3.is_in_complex(c, i); }
  bool has_edge_constraints() const { return m_c3t3.number_of_edges_in_complex() > 0; }
  bool is_edge_constrained(Vertex_handle a, Vertex_handle b) const { return m_c3t3.is_in_complex(a, b); }
  bool has_vertex_constraints() const { return true; }
  bool is_vertex_removable(Vertex_handle v) const
  {
    return m_c3t3.in_dimension(v) == 3 && !m_c3t3.is_in_complex(v);
  }

  void before_remove(const std::vector<Cell_handle>& cells)
  {
    for(Cell_handle c : cells) m_c3t3.remove_from_complex(c);
  }

  void after_insert(Vertex_handle v, const std::vector<Cell_handle>& cells,
                    const std::vector<Facet>& boundary, const Region_index& r)
  {
    for(Cell_handle c : cells) m_c3t3.add_to_complex(c, r);
    // Facets of the complex on the cavity's boundary: the outside side still carries its surface
    // patch index; the new side takes it (the complex's facet count is unchanged, as the facet
    // itself, a vertex triple, is unchanged).
    for(const Facet& f : boundary) {
      Cell_handle n = f.first->neighbor(f.second);
      const int j = n->index(f.first);
      if(m_c3t3.is_in_complex(n, j)) f.first->set_surface_patch_index(f.second, n->surface_patch_index(j));
    }
    if(v != Vertex_handle()) {
      m_c3t3.set_dimension(v, 3);
      m_c3t3.set_index(v, typename C3T3::Index(r));
    }
  }

private:
  C3T3& m_c3t3;
  CellSelector m_selector;
};

template <class VH>
struct Vertex_triple_hash
{
  std::size_t operator()(const std::array<VH, 3>& t) const
  {
    std::size_t h = 0;
    for(const VH& v : t) h = h * 1000003u ^ std::hash<const void*>()(static_cast<const void*>(&*v));
    return h;
  }
};

/*
  Adaptor of a plain `Triangulation_3` whose cells carry a subdomain index (`subdomain_index()`,
  as `Tetrahedral_remeshing::Remeshing_cell_base_3` does). Cells of index `Subdomain_index()`
  (0) are outside the domain. Constrained facets: those the user's map marks (read once, as
  vertex triples, since cell handles change) and, always, facets between different subdomains
  and facets on the convex hull.
*/
template <class Tr, class CellSelector, class EdgeMap, class VertexMap>
class Triangulation_3_adaptor
{
public:
  typedef Tr Triangulation;
  typedef typename Tr::Cell_handle Cell_handle;
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Facet Facet;
  typedef typename Tr::Cell::Subdomain_index Region_index;
  typedef std::array<Vertex_handle, 3> Triple;

  template <class FacetMap>
  Triangulation_3_adaptor(Tr& tr, CellSelector selector, const FacetMap* facet_map, EdgeMap edges,
                          VertexMap vertices, bool has_edges, bool has_vertices)
    : m_tr(tr), m_selector(selector), m_edges(edges), m_vertices(vertices),
      m_has_edges(has_edges), m_has_vertices(has_vertices)
  {
    if(facet_map != nullptr)
      for(auto fit = tr.finite_facets_begin(); fit != tr.finite_facets_end(); ++fit)
        if(get(*facet_map, *fit) || get(*facet_map, tr.mirror_facet(*fit)))
          m_constrained_facets.insert(triple(fit->first, fit->second));
  }

  Triangulation& triangulation() { return m_tr; }

  bool is_changeable(Cell_handle c) const
  {
    return !m_tr.is_infinite(c) && !(c->subdomain_index() == Region_index()) && get(m_selector, c);
  }
  Region_index region(Cell_handle c) const { return c->subdomain_index(); }

  bool is_facet_constrained(Cell_handle c, int i) const
  {
    Cell_handle n = c->neighbor(i);
    if(m_tr.is_infinite(c) || m_tr.is_infinite(n)) return true;
    if(!(c->subdomain_index() == n->subdomain_index())) return true;
    return !m_constrained_facets.empty() && m_constrained_facets.count(triple(c, i)) > 0;
  }
  bool has_edge_constraints() const { return m_has_edges; }
  bool is_edge_constrained(Vertex_handle a, Vertex_handle b) const
  {
    return get(m_edges, std::make_pair(a, b)) || get(m_edges, std::make_pair(b, a));
  }
  bool has_vertex_constraints() const { return m_has_vertices; }
  bool is_vertex_removable(Vertex_handle v) const { return !get(m_vertices, v); }

  void before_remove(const std::vector<Cell_handle>&) {}

  void after_insert(Vertex_handle, const std::vector<Cell_handle>& cells, const std::vector<Facet>&,
                    const Region_index& r)
  {
    for(Cell_handle c : cells) c->set_subdomain_index(r);
  }

private:
  static Triple triple(Cell_handle c, int i)
  {
    Triple t;
    int k = 0;
    for(int j = 0; j < 4; ++j)
      if(j != i) t[k++] = c->vertex(j);
    std::sort(t.begin(), t.end());
    return t;
  }

  Tr& m_tr;
  CellSelector m_selector;
  EdgeMap m_edges;
  VertexMap m_vertices;
  bool m_has_edges, m_has_vertices;
  std::unordered_set<Triple, Vertex_triple_hash<Vertex_handle>> m_constrained_facets;
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_ADAPTORS_3_H
