// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_COPY_C3T3_H
#define CGAL_MESH_BACKTRACKING_COPY_C3T3_H

#include <CGAL/assertions.h>

#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

// The converters of `Triangulation_data_structure_3::copy_tds()` for a copy into the same type:
// vertices and cells are copied as they are (with their indices, dimensions and surface patch
// indices), and the new handle of every vertex is recorded.
template <class Tds>
struct Recording_vertex_copy
{
  typedef typename Tds::Vertex Vertex;
  typedef typename Tds::Vertex_handle Vertex_handle;
  std::unordered_map<const Vertex*, Vertex_handle>* map;

  const Vertex& operator()(const Vertex& v) const { return v; }
  void operator()(const Vertex& src, Vertex& tgt) const { (*map)[&src] = Tds::Vertex_range::s_iterator_to(tgt); }
};

template <class Tds>
struct Cell_copy
{
  typedef typename Tds::Cell Cell;
  const Cell& operator()(const Cell& c) const { return c; }
  void operator()(const Cell&, Cell&) const {}
};

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingRef

Copies a `CGAL::Mesh_complex_3_in_triangulation_3` into another one without the regularity check
of `CGAL::Regular_triangulation_3`, so that a complex optimized by
`CGAL::backtrack_optimize_mesh_3()` can be copied in a build with CGAL's assertions on.

The copy and move constructors of CGAL 5.5's `Regular_triangulation_3` end with the postcondition
`is_valid()`, which also tests that the triangulation is regular: after back-tracking it is not,
so in a build without `NDEBUG` (the usual Debug build) the copy or move of an optimized complex
fails that check, and the program aborts (the move constructor is `noexcept`). This function copies
the triangulation data structure as `CGAL::Triangulation_3`'s copy constructor does, without that
check, then the complex: the cells and their subdomain indices, the facets and their surface patch
indices, the vertices with their dimensions and indices (all stored in the triangulation), the
edges of the complex with their curve indices, the corners with their corner indices, and the far
vertices. `target` keeps its own geometric traits.

The copy is valid in the same sense as `source` (a valid `CGAL::Triangulation_3`, every finite
cell positively oriented), with the same cells in the same order of iteration.

\tparam C3T3 a `CGAL::Mesh_complex_3_in_triangulation_3`

\param source the complex to copy
\param target the complex that receives the copy; its previous content is cleared

\sa `CGAL::backtrack_optimize_mesh_3()`, whose documentation lists the operations that copy or
move a complex
*/
template <class C3T3>
void copy_c3t3(const C3T3& source, C3T3& target)
{
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Triangulation_data_structure Tds;
  typedef typename Tr::Vertex_handle Vertex_handle;
  if(&source == &target) return;

  target.clear();
  const Tr& s = source.triangulation();
  Tr& t = target.triangulation();
  std::unordered_map<const typename Tds::Vertex*, Vertex_handle> vertex_map;
  vertex_map.reserve(s.tds().number_of_vertices());
  const internal::Recording_vertex_copy<Tds> copy_vertex{&vertex_map};
  t.set_infinite_vertex(t.tds().copy_tds(s.tds(), s.infinite_vertex(), copy_vertex, internal::Cell_copy<Tds>()));
  auto image = [&vertex_map](Vertex_handle v) { return vertex_map.at(&*v); };

  // The numbers of cells and facets in the complex (the indices are stored in the cells). The
  // rescan also marks every vertex of dimension 0 as a corner of index 1: the corners are then
  // set again from the source, with their indices.
  target.rescan_after_load_of_triangulation();
  for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) {
    if(!target.is_in_complex(Vertex_handle(v))) continue;
    const int dimension = v->in_dimension();
    target.remove_from_complex(Vertex_handle(v));
    v->set_dimension(dimension);
  }
  for(auto v = s.finite_vertices_begin(); v != s.finite_vertices_end(); ++v)
    if(source.is_in_complex(Vertex_handle(v)))
      target.add_to_complex(image(v), source.corner_index(Vertex_handle(v)));
  for(auto e = source.edges_in_complex_begin(); e != source.edges_in_complex_end(); ++e)
    target.add_to_complex(image(e->first->vertex(e->second)), image(e->first->vertex(e->third)),
                          source.curve_index(*e));
  // Far vertices (none after `make_mesh_3()`), found as the copy constructor of the complex does.
  if(source.number_of_far_points() > 0)
    for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
      if(v->in_dimension() == -1) target.add_far_point(Vertex_handle(v));

  CGAL_postcondition(target.number_of_cells_in_complex() == source.number_of_cells_in_complex());
  CGAL_postcondition(target.number_of_facets_in_complex() == source.number_of_facets_in_complex());
  CGAL_postcondition(target.number_of_edges_in_complex() == source.number_of_edges_in_complex());
  CGAL_postcondition(target.number_of_vertices_in_complex() == source.number_of_vertices_in_complex());
  CGAL_postcondition(target.number_of_far_points() == source.number_of_far_points());
}

} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_COPY_C3T3_H
