// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_C3T3_DOMAIN_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_C3T3_DOMAIN_H

#include <CGAL/property_map.h>

#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {


/*
  What the cells of a `Mesh_complex_3_in_triangulation_3` mean, for `Tetrahedra_adaptor`: the
  changeable cells are the cells in the complex (and selected); a region is a subdomain; facets
  in the complex (boundary, interfaces and internal surfaces), edges in the complex (features)
  are constraints; a vertex may be removed only if it lies in a volume (dimension 3) and is not a
  corner. It also keeps the complex's bookkeeping when a cavity is rebuilt.
*/
template <class C3T3, class CellSelector>
class C3T3_domain
{
public:
  typedef typename C3T3::Triangulation Triangulation;
  typedef typename C3T3::Subdomain_index Region_index;
  typedef typename C3T3::Surface_patch_index Patch_key;
  typedef typename Triangulation::Cell_handle Cell_handle;
  typedef typename Triangulation::Vertex_handle Vertex_handle;
  typedef typename Triangulation::Facet Facet;

  C3T3_domain(C3T3& c3t3, CellSelector selector) : m_c3t3(c3t3), m_selector(selector) {}

  Triangulation& triangulation() { return m_c3t3.triangulation(); }

  bool is_changeable(Cell_handle c) const { return m_c3t3.is_in_complex(c) && get(m_selector, c); }
  Region_index region(Cell_handle c) const { return m_c3t3.subdomain_index(c); }
  bool is_facet_constrained(Cell_handle c, int i) const { return m_c3t3.is_in_complex(c, i); }
  bool has_edge_constraints() const { return m_c3t3.number_of_edges_in_complex() > 0; }
  bool is_edge_constrained(Vertex_handle a, Vertex_handle b) const { return m_c3t3.is_in_complex(a, b); }
  bool has_vertex_constraints() const { return true; }
  bool is_inside(Cell_handle c) const { return m_c3t3.is_in_complex(c); }
  Patch_key patch(Cell_handle c, int i) const { return m_c3t3.surface_patch_index(c, i); }
  // A vertex of a surface patch (dimension 2), not a corner.
  bool is_vertex_movable(Vertex_handle v) const { return m_c3t3.in_dimension(v) == 2 && !m_c3t3.is_in_complex(v); }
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

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_C3T3_DOMAIN_H
