// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_TRIANGULATION_3_DOMAIN_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_TRIANGULATION_3_DOMAIN_H

#include <CGAL/assertions.h>
#include <CGAL/property_map.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <type_traits>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

// Does the cell type carry surface patch indices (`surface_patch_index(i)` and
// `set_surface_patch_index(i, index)`, as `Tetrahedral_remeshing::Remeshing_cell_base_3` and
// Mesh_3's cells do)?
template <class Cell, class = void>
struct Has_surface_patch_index : std::false_type {};
template <class Cell>
struct Has_surface_patch_index<Cell, std::void_t<decltype(std::declval<Cell&>().set_surface_patch_index(
                                       0, std::declval<const Cell&>().surface_patch_index(0)))>> : std::true_type {};

// Does the vertex type carry a dimension and an index built from a subdomain index
// (`set_dimension(int)`, `set_index(Index)`, as `Tetrahedral_remeshing::Remeshing_vertex_base_3` and
// Mesh_3's vertices do)?
template <class Vertex, class Region_index, class = void>
struct Has_dimension_and_index : std::false_type {};
template <class Vertex, class Region_index>
struct Has_dimension_and_index<Vertex, Region_index,
                               std::void_t<typename Vertex::Index, decltype(std::declval<Vertex&>().set_dimension(3)),
                                           decltype(std::declval<Vertex&>().set_index(
                                             std::declval<const typename Vertex::Index&>()))>>
  : std::is_constructible<typename Vertex::Index, const Region_index&> {};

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
  What the cells of a plain `Triangulation_3` mean, for `Tetrahedra_adaptor`: cells carry a
  subdomain index (`subdomain_index()`, as `Tetrahedral_remeshing::Remeshing_cell_base_3` does). Cells of index `Subdomain_index()`
  (0) are outside the domain. Constrained facets: those the user's map marks (read once, as
  vertex triples, since cell handles change) and, always, facets between different subdomains
  and facets on the convex hull. When the cells carry surface patch indices, a new cell takes
  over the index of the old cell on each facet of the cavity's boundary (so both sides of a
  constrained facet keep their patch, which `CGAL::tetrahedral_isotropic_remeshing()` reads to
  find the surfaces); when the vertices carry a dimension and an index, a new vertex gets
  dimension 3 and the subdomain index of its region, as Mesh_3 gives a vertex inside a volume.
*/
template <class Tr, class CellSelector, class EdgeMap, class VertexMap>
class Triangulation_3_domain
{
public:
  typedef Tr Triangulation;
  typedef typename Tr::Cell_handle Cell_handle;
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Facet Facet;
  typedef typename Tr::Cell::Subdomain_index Region_index;
  typedef typename Tr::Cell Cell;
  typedef typename Tr::Vertex Vertex;
  typedef std::array<Vertex_handle, 3> Triple;

  template <class FacetMap>
  Triangulation_3_domain(Tr& tr, CellSelector selector, const FacetMap* facet_map, EdgeMap edges,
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
  bool is_inside(Cell_handle c) const { return !m_tr.is_infinite(c) && !(c->subdomain_index() == Region_index()); }
  // A vertex the user's map does not constrain (the engine also keeps the vertices of constrained
  // edges and those where facets of several patches meet).
  bool is_vertex_movable(Vertex_handle v) const { return !get(m_vertices, v); }

  // The surface patch indices of the cavity's cells on its boundary, each recorded as the facet
  // seen from the outside cell (which stays) with the index of the inside side.
  void before_remove(const std::vector<Cell_handle>& cells)
  {
    if constexpr(Has_surface_patch_index<Cell>::value) {
      m_patches.clear();
      for(Cell_handle c : cells)
        for(int i = 0; i < 4; ++i) {
          if(c->surface_patch_index(i) == Surface_patch_index()) continue; // a new cell's default
          Cell_handle n = c->neighbor(i);
          if(std::find(cells.begin(), cells.end(), n) != cells.end()) continue;
          m_patches.push_back(Patch_entry{n, n->index(c), c->surface_patch_index(i)});
        }
    }
  }

  void after_insert(Vertex_handle v, const std::vector<Cell_handle>& cells, const std::vector<Facet>& boundary,
                    const Region_index& r)
  {
    for(Cell_handle c : cells) c->set_subdomain_index(r);
    if constexpr(Has_surface_patch_index<Cell>::value) {
      for(const Patch_entry& e : m_patches) {
        Cell_handle nc = e.outside->neighbor(e.index);
        CGAL_assertion(std::find(boundary.begin(), boundary.end(), Facet(nc, nc->index(e.outside))) != boundary.end());
        nc->set_surface_patch_index(nc->index(e.outside), e.patch);
      }
      m_patches.clear();
    }
    (void)boundary;
    if constexpr(Has_dimension_and_index<Vertex, Region_index>::value) {
      if(v != Vertex_handle()) {
        v->set_dimension(3);
        v->set_index(typename Vertex::Index(r));
      }
    }
    (void)v;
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

  template <class C, bool = Has_surface_patch_index<C>::value>
  struct Patch_of { typedef int type; };
  template <class C>
  struct Patch_of<C, true> { typedef std::decay_t<decltype(std::declval<const C&>().surface_patch_index(0))> type; };
  typedef typename Patch_of<Cell>::type Surface_patch_index;

public:
  // The patch of a constrained facet: the subdomains on its two sides (in order), and its surface
  // patch index when the cells carry one.
  typedef std::pair<std::pair<Region_index, Region_index>, Surface_patch_index> Patch_key;
  Patch_key patch(Cell_handle c, int i) const
  {
    const Cell_handle n = c->neighbor(i);
    Region_index a = c->subdomain_index(), b = n->subdomain_index();
    if(b < a) std::swap(a, b);
    Surface_patch_index s{};
    if constexpr(Has_surface_patch_index<Cell>::value) s = c->surface_patch_index(i);
    return Patch_key(std::make_pair(a, b), s);
  }

private:
  struct Patch_entry
  {
    Cell_handle outside;
    int index;
    Surface_patch_index patch;
  };
  std::vector<Patch_entry> m_patches;
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_TRIANGULATION_3_DOMAIN_H
