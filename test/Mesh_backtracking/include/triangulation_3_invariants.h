// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Invariants of the back-tracking optimizer on a CGAL::Triangulation_3 whose cells have subdomain
// indices (a Medit_triangulation_3, or a Triangulation_3 converted from Mesh_3 output): a snapshot
// of what must not change is taken before the run and compared with the mesh after it, and the
// statistics must add up. Used by test_triangulation_3.cpp and test_robustness_3.cpp.
#ifndef MESH_BACKTRACKING_TEST_TRIANGULATION_3_INVARIANTS_H
#define MESH_BACKTRACKING_TEST_TRIANGULATION_3_INVARIANTS_H

#include "c3t3_invariants.h"
#include "test_check.h"

#include <CGAL/backtrack_optimize_mesh_3.h>
#include <CGAL/Mesh_backtracking/IO/medit.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace mb_test {

// ---------------------------------------------------------------------------------------------
// Checks
// ---------------------------------------------------------------------------------------------

// A local check of the TDS that does not need the boundary to be a sphere (TDS::is_valid() checks
// the Euler characteristic of the whole complex, which fails when the infinite vertex is linked
// to a surface of higher genus): neighbours are mutual and share the facet's vertices, every
// vertex knows a cell that has it, every finite cell is positively oriented (exact).
template <class Tr>
void check_tds_locally(const Tr& tr)
{
  MB_CHECK(tr.dimension() == 3);
  std::size_t cells = 0;
  for(auto c = tr.tds().cells_begin(); c != tr.tds().cells_end(); ++c) {
    ++cells;
    for(int i = 0; i < 4; ++i) {
      MB_CHECK(c->vertex(i) != typename Tr::Vertex_handle());
      const auto n = c->neighbor(i);
      MB_CHECK(n != typename Tr::Cell_handle());
      MB_CHECK(n->has_neighbor(c));
      const int j = n->index(c);
      MB_CHECK(n->neighbor(j) == c);
      MB_CHECK(!c->has_vertex(n->vertex(j)));
      for(int k = 0; k < 4; ++k)
        if(k != i) MB_CHECK(n->has_vertex(c->vertex(k)));
    }
  }
  MB_CHECK(cells == tr.tds().number_of_cells());
  for(auto v = tr.tds().vertices_begin(); v != tr.tds().vertices_end(); ++v) MB_CHECK(v->cell()->has_vertex(v));
  check_positive_orientation(tr);
}

// Is the boundary of the domain one sphere (V - E + F = 2, one piece)? Then the whole TDS,
// infinite vertex included, is a triangulated 3-sphere and TDS::is_valid() must hold.
template <class Tr>
bool boundary_is_a_sphere(const Tr& tr)
{
  std::set<std::array<P3, 3>> facets;
  std::set<std::array<P3, 2>> edges;
  std::set<P3> vertices;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    if(c->subdomain_index() == 0) continue;
    for(int i = 0; i < 4; ++i) {
      const auto n = c->neighbor(i);
      if(!tr.is_infinite(n) && n->subdomain_index() != 0) continue;
      const std::array<P3, 3> f = facet_key(tr, c, i);
      facets.insert(f);
      for(int a = 0; a < 3; ++a) {
        vertices.insert(f[a]);
        std::array<P3, 2> e = {f[a], f[(a + 1) % 3]};
        std::sort(e.begin(), e.end());
        edges.insert(e);
      }
    }
  }
  return static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) + static_cast<long>(facets.size()) == 2;
}

template <class Tr>
void check_tds(const Tr& tr)
{
  check_tds_locally(tr);
  // When the boundary is a sphere, the whole complex is a 3-sphere: the full check must hold.
  if(boundary_is_a_sphere(tr)) mb_test::check_triangulation(tr);
}

// Points in the optimizer's canonical order (sorted lexicographically, then an even permutation to
// keep the orientation), so that a measure gives the optimizer's value whatever the order of the
// vertices of a cell.
template <class Point>
std::array<Point, 4> canonical_order(std::array<Point, 4> p)
{
  bool odd = false;
  for(int i = 1; i < 4; ++i)
    for(int j = i; j > 0 && CGAL::compare_xyz(p[j], p[j - 1]) == CGAL::SMALLER; --j) {
      std::swap(p[j], p[j - 1]);
      odd = !odd;
    }
  if(odd) std::swap(p[2], p[3]);
  return p;
}

// The quality of a cell as the optimizer evaluates it: on its points in the canonical order, so
// that a tetrahedron has one value. On a nearly flat cell, the stored vertex order and the
// canonical one may give values that differ in the 12th digit (measured: 1.3e-12 for a minimum
// dihedral angle of 1.1e-4 with Clang at -O1).
template <class Tr, class CH, class Measure>
double canonical_cell_quality(const Tr& tr, CH c, const Measure& m)
{
  auto cp = tr.geom_traits().construct_point_3_object();
  typedef typename Tr::Geom_traits::Point_3 Point;
  const std::array<Point, 4> p = canonical_order(std::array<Point, 4>{
    cp(c->vertex(0)->point()), cp(c->vertex(1)->point()), cp(c->vertex(2)->point()), cp(c->vertex(3)->point())});
  return m(p[0], p[1], p[2], p[3]);
}

// What must not change, of a Triangulation_3 with subdomain indices; `constrained(c, i)` tells
// the constrained facets besides those between subdomains and on the hull.
template <class Tr, class Measure>
struct Snapshot
{
  std::set<std::array<P3, 3>> facets;
  std::set<std::array<P3, 2>> edges;
  std::set<P3> vertices;
  // Exact: the cells of a re-meshed region tile it exactly, whatever the rounding of the new
  // vertex, so the volume of every subdomain must be the same number after the run.
  std::map<int, CGAL::Exact_rational> volumes;
  std::size_t cells = 0, finite_vertices = 0, ill = 0;
  double worst = (std::numeric_limits<double>::max)();

  template <class Listed, class EdgeList, class VertexList>
  Snapshot(const Tr& tr, const Measure& m, double threshold, const Listed& listed, const EdgeList& edge_list,
           const VertexList& vertex_list)
  {
    for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
      if(c->subdomain_index() == 0) continue;
      ++cells;
      volumes[static_cast<int>(c->subdomain_index())] += mb_test::exact_cell_volume(tr, c);
      const double q = canonical_cell_quality(tr, c, m);
      worst = (std::min)(worst, q);
      if(q < threshold) ++ill;
      for(int i = 0; i < 4; ++i) {
        const auto n = c->neighbor(i);
        const bool constrained = tr.is_infinite(n) || n->subdomain_index() != c->subdomain_index() || listed(c, i);
        if(!constrained) continue;
        facets.insert(facet_key(tr, c, i));
      }
    }
    for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) ++finite_vertices;
    for(const auto& e : edge_list(tr)) edges.insert(e);
    for(const auto& v : vertex_list(tr)) vertices.insert(v);
  }
};

// Compares the triangulation after the run with the snapshot taken before; checks the statistics
// unless `check_statistics` is false.
template <class Tr, class Measure, class Listed, class EdgeList, class VertexList>
void check_after(const Tr& tr, const Snapshot<Tr, Measure>& before, const Measure& m, double threshold,
                 const CGAL::Mesh_backtracking::Backtracking_statistics& st, const Listed& listed, const EdgeList& edge_list,
                 const VertexList& vertex_list, bool check_statistics = true)
{
  check_tds(tr);
  Snapshot<Tr, Measure> after(tr, m, threshold, listed, edge_list, vertex_list);
  MB_CHECK_MSG(after.facets == before.facets, "constrained facets changed: " << before.facets.size() << " -> "
                                                                            << after.facets.size());
  MB_CHECK_MSG(after.edges == before.edges, "constrained edges changed");
  MB_CHECK_MSG(after.vertices == before.vertices, "constrained vertices changed");
  // Edges are still edges of the mesh and constrained vertices are still vertices.
  std::set<std::array<P3, 2>> mesh_edges;
  std::set<P3> mesh_vertices;
  for(auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e) {
    std::array<P3, 2> k = {mb_test::coords(tr, e->first->vertex(e->second)), mb_test::coords(tr, e->first->vertex(e->third))};
    std::sort(k.begin(), k.end());
    mesh_edges.insert(k);
  }
  for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) mesh_vertices.insert(mb_test::coords(tr, v));
  for(const auto& e : before.edges) MB_CHECK_MSG(mesh_edges.count(e) == 1, "a constrained edge is no longer an edge");
  for(const auto& v : before.vertices) MB_CHECK_MSG(mesh_vertices.count(v) == 1, "a constrained vertex disappeared");
  MB_CHECK(after.volumes.size() == before.volumes.size());
  for(const auto& sv : before.volumes) {
    MB_CHECK(after.volumes.count(sv.first) == 1);
    MB_CHECK_MSG(after.volumes.at(sv.first) == sv.second,
                 "volume of subdomain " << sv.first << " changed (exact): " << CGAL::to_double(sv.second) << " -> "
                                        << CGAL::to_double(after.volumes.at(sv.first)));
  }
  MB_CHECK_MSG(after.worst >= before.worst, "worst quality lower: " << before.worst << " -> " << after.worst);
  MB_CHECK_MSG(after.ill <= before.ill, "more ill-shaped cells: " << before.ill << " -> " << after.ill);
  if(!check_statistics) return; // a run stopped by its visitor does not count the ill cells left
  MB_CHECK_EQUAL(st.number_of_elements_scanned, before.cells);
  MB_CHECK_EQUAL(st.number_of_ill_shaped_elements, before.ill);
  MB_CHECK_EQUAL(st.number_of_ill_shaped_elements_after, after.ill);
  MB_CHECK_EQUAL(after.cells + st.number_of_elements_deleted, before.cells + st.number_of_elements_created);
  MB_CHECK_EQUAL(after.finite_vertices + st.number_of_vertices_removed,
                 before.finite_vertices + st.number_of_vertices_created);
  MB_CHECK_EQUAL(st.number_of_regions_tried, st.number_of_regions_remeshed + st.number_of_regions_refused());
  MB_CHECK_EQUAL(st.number_of_vertices_created + st.number_of_regions_remeshed_without_new_vertex,
                 st.number_of_regions_remeshed);
  MB_CHECK(st.worst_quality_after >= st.worst_quality_before);
  MB_CHECK_CLOSE(st.worst_quality_before, before.worst, 1e-12); // the optimizer evaluates cells in a canonical vertex order
  MB_CHECK_CLOSE(st.worst_quality_after, after.worst, 1e-12);
}

struct No_listed
{
  template <class CH>
  bool operator()(CH, int) const { return false; }
};
struct No_list
{
  template <class Tr>
  std::vector<std::array<P3, 2>> operator()(const Tr&) const { return {}; }
};
struct No_vertex_list
{
  template <class Tr>
  std::vector<P3> operator()(const Tr&) const { return {}; }
};

// The constraints of a Medit_triangulation_3, for the snapshots.
template <class Medit_tr>
struct Medit_listed
{
  const Medit_tr* mt;
  bool operator()(typename Medit_tr::Cell_handle c, int i) const
  {
    return mt->is_listed_constraint(typename Medit_tr::Facet(c, i));
  }
};
template <class Medit_tr>
struct Medit_edges
{
  const Medit_tr* mt;
  std::vector<std::array<P3, 2>> operator()(const typename Medit_tr::Triangulation& tr) const
  {
    // The listed edges, found by their file indices among the current vertices.
    std::map<std::size_t, P3> by_index;
    for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
      if(Medit_tr::input_index(v) != CGAL::Mesh_backtracking::IO::Medit_vertex_info::no_index) by_index[Medit_tr::input_index(v)] = mb_test::coords(tr, v);
    std::vector<std::array<P3, 2>> r;
    for(const auto& e : mt->input().edges) {
      MB_CHECK(by_index.count(e[0]) == 1 && by_index.count(e[1]) == 1);
      std::array<P3, 2> k = {by_index[e[0]], by_index[e[1]]};
      std::sort(k.begin(), k.end());
      r.push_back(k);
    }
    return r;
  }
};
template <class Medit_tr>
struct Medit_vertices
{
  const Medit_tr* mt;
  std::vector<P3> operator()(const typename Medit_tr::Triangulation& tr) const
  {
    std::vector<P3> r;
    for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
      if(mt->is_constrained_vertex(v)) r.push_back(mb_test::coords(tr, v));
    return r;
  }
};

// The remaining ill-shaped elements a run wrote: exactly the live cells of a subdomain below the
// threshold, each once, with its quality; the reasons of those tried are reasons the statistics
// counted.
template <class Tr, class Measure, class Remaining>
void check_remaining(const Tr& tr, const Measure& m, double threshold,
                     const CGAL::Mesh_backtracking::Backtracking_statistics& st, const Remaining& remaining)
{
  MB_CHECK_MSG(remaining.size() == st.number_of_ill_shaped_elements_after,
               remaining.size() << " remaining elements written, " << st.number_of_ill_shaped_elements_after << " counted");
  std::set<typename Tr::Cell_handle> seen;
  std::size_t below = 0;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    if(c->subdomain_index() != 0 &&
       m(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point()) < threshold)
      ++below;
  MB_CHECK_MSG(below == remaining.size(), below << " cells below the threshold, " << remaining.size() << " remaining written");
  std::size_t by_reason[5] = {0, 0, 0, 0, 0};
  for(const auto& e : remaining) {
    MB_CHECK(tr.tds().is_cell(e.element) && !tr.is_infinite(e.element) && e.element->subdomain_index() != 0);
    MB_CHECK(seen.insert(e.element).second);
    const auto& c = e.element;
    // The optimizer evaluates the points in a canonical order: the last bits may differ.
    MB_CHECK(std::abs(e.quality - m(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                                    c->vertex(3)->point())) <= 1e-12);
    MB_CHECK(e.quality < threshold);
    if(e.tried) ++by_reason[static_cast<int>(e.reason)];
  }
  MB_CHECK(by_reason[0] <= st.number_of_regions_refused_step_cap);
  MB_CHECK(by_reason[1] <= st.number_of_regions_refused_constraints);
  MB_CHECK(by_reason[2] <= st.number_of_regions_refused_not_a_ball);
  MB_CHECK(by_reason[3] <= st.number_of_regions_refused_not_better);
  MB_CHECK(by_reason[4] <= st.number_of_regions_refused_faces_not_paired);
}

template <class Medit_tr, class Measure, class NP>
CGAL::Mesh_backtracking::Backtracking_statistics optimize_medit(Medit_tr& mt, const Measure& m, double threshold, const NP& np,
                                           const std::string& name)
{
  const Medit_listed<Medit_tr> listed{&mt};
  const Medit_edges<Medit_tr> edges{&mt};
  const Medit_vertices<Medit_tr> vertices{&mt};
  Snapshot<typename Medit_tr::Triangulation, Measure> before(mt.triangulation(), m, threshold, listed, edges, vertices);
  CGAL::Mesh_backtracking::Backtracking_statistics st;
  typedef typename Medit_tr::Triangulation::Cell_handle Cell_handle;
  std::vector<CGAL::Mesh_backtracking::Remaining_ill_shaped_element<Cell_handle>> remaining;
  const auto code = CGAL::backtrack_optimize_mesh_3(
    mt.triangulation(), CGAL::Mesh_backtracking::parameters::extend(np)
                          .quality_measure(m)
                          .quality_threshold(threshold)
                          .statistics(&st)
                          .remaining_ill_shaped_elements(std::back_inserter(remaining))
                          .facet_is_constrained_map(mt.facet_is_constrained_map())
                          .edge_is_constrained_map(mt.edge_is_constrained_map())
                          .vertex_is_constrained_map(mt.vertex_is_constrained_map()));
  check_after(mt.triangulation(), before, m, threshold, st, listed, edges, vertices);
  MB_CHECK((code == CGAL::BOUND_REACHED) == (st.number_of_ill_shaped_elements_after == 0));
  check_remaining(mt.triangulation(), m, threshold, st, remaining);
  std::cout << name << ": " << before.cells << " cells, " << before.facets.size() << " constrained facets, "
            << before.edges.size() << " edges, " << before.vertices.size() << " corners; ill "
            << st.number_of_ill_shaped_elements << " -> " << st.number_of_ill_shaped_elements_after << ", worst "
            << st.worst_quality_before << " -> " << st.worst_quality_after << ", " << st.number_of_regions_remeshed
            << "/" << st.number_of_regions_tried << " regions re-meshed, " << st.time << " s" << std::endl;
  return st;
}

} // namespace mb_test

#endif
