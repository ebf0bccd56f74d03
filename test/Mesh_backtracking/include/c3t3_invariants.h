// Invariants of the back-tracking optimizer on a C3T3 or a Triangulation_3, checked on real meshes:
// a snapshot is taken before the run and compared with the mesh after it.
#ifndef MESH_BACKTRACKING_TEST_C3T3_INVARIANTS_H
#define MESH_BACKTRACKING_TEST_C3T3_INVARIANTS_H

#include "test_check.h"

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace mb_test {

typedef std::array<double, 3> P3;

template <class Tr, class VH>
P3 coords(const Tr& tr, VH v)
{
  const auto p = tr.geom_traits().construct_point_3_object()(v->point());
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

template <class Tr, class CH>
double cell_volume(const Tr& tr, CH c)
{
  auto cp = tr.geom_traits().construct_point_3_object();
  return CGAL::to_double(CGAL::volume(cp(c->vertex(0)->point()), cp(c->vertex(1)->point()),
                                      cp(c->vertex(2)->point()), cp(c->vertex(3)->point())));
}

// The facet (c, i) as the sorted coordinates of its three vertices: a key that does not depend on
// the cell or the vertex order, so that facets can be compared before and after a run.
template <class Tr, class CH>
std::array<P3, 3> facet_key(const Tr& tr, CH c, int i)
{
  std::array<P3, 3> f;
  int k = 0;
  for(int j = 0; j < 4; ++j)
    if(j != i) f[k++] = coords(tr, c->vertex(j));
  std::sort(f.begin(), f.end());
  return f;
}

// The volume of a cell, exactly (the coordinates are converted without rounding).
template <class Tr, class CH>
CGAL::Exact_rational exact_cell_volume(const Tr& tr, CH c)
{
  typedef CGAL::Simple_cartesian<CGAL::Exact_rational> QK;
  auto cp = tr.geom_traits().construct_point_3_object();
  std::array<QK::Point_3, 4> p;
  for(int k = 0; k < 4; ++k) {
    const auto q = cp(c->vertex(k)->point());
    p[k] = QK::Point_3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  }
  return CGAL::volume(p[0], p[1], p[2], p[3]);
}

template <class Tr, class CH, class Measure>
double cell_quality(const Tr& tr, CH c, const Measure& m)
{
  auto cp = tr.geom_traits().construct_point_3_object();
  return m(cp(c->vertex(0)->point()), cp(c->vertex(1)->point()), cp(c->vertex(2)->point()),
           cp(c->vertex(3)->point()));
}

// Every finite cell positively oriented, decided exactly (none inverted, none flat).
template <class Tr>
void check_positive_orientation(const Tr& tr)
{
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  auto cp = tr.geom_traits().construct_point_3_object();
  std::size_t bad = 0;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    std::array<EK::Point_3, 4> p;
    for(int k = 0; k < 4; ++k) {
      const auto q = cp(c->vertex(k)->point());
      p[k] = EK::Point_3(q.x(), q.y(), q.z());
    }
    if(CGAL::orientation(p[0], p[1], p[2], p[3]) != CGAL::POSITIVE) ++bad;
  }
  MB_CHECK_MSG(bad == 0, bad << " finite cells not positively oriented (exact test)");
}

// Exact check that every finite cell is positively oriented, and the TDS is valid.
template <class Tr>
void check_triangulation(const Tr& tr)
{
  MB_CHECK_MSG(tr.tds().is_valid(false), "TDS not valid");
  MB_CHECK(tr.dimension() == 3);
  check_positive_orientation(tr);
  // Every vertex is referenced by a cell that has it.
  for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    MB_CHECK(v->cell()->has_vertex(v));
}

// The convex hull is convex: no finite vertex beyond the plane of any hull facet (each infinite
// cell with a finite vertex in the place of its infinite vertex is not positively oriented).
template <class Tr>
void check_convex_hull(const Tr& tr)
{
  auto cp = tr.geom_traits().construct_point_3_object();
  auto orientation = tr.geom_traits().orientation_3_object();
  std::size_t beyond = 0;
  for(auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c) {
    if(!tr.is_infinite(c)) continue;
    const int inf = c->index(tr.infinite_vertex());
    std::array<typename Tr::Geom_traits::Point_3, 4> p;
    for(int k = 0; k < 4; ++k)
      if(k != inf) p[k] = cp(c->vertex(k)->point());
    for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) {
      p[inf] = cp(v->point());
      if(orientation(p[0], p[1], p[2], p[3]) == CGAL::POSITIVE) ++beyond;
    }
  }
  MB_CHECK_MSG(beyond == 0, beyond << " (hull facet, vertex) pairs with the vertex beyond the facet: the hull is not convex");
}

template <class C3T3, class Measure>
struct C3T3_snapshot
{
  typedef typename C3T3::Triangulation Tr;
  std::map<std::array<P3, 3>, typename C3T3::Surface_patch_index> facets;
  std::set<std::array<P3, 2>> edges;
  std::set<P3> corners;
  std::map<P3, int> surface_vertices; // position -> dimension, for vertices of dimension < 3
  std::map<int, double> volumes;
  std::size_t cells = 0, vertices = 0, ill = 0;
  double worst = (std::numeric_limits<double>::max)();

  C3T3_snapshot(const C3T3& c3t3, const Measure& m, double threshold)
  {
    const Tr& tr = c3t3.triangulation();
    for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
      const std::array<P3, 3> key = facet_key(tr, f->first, f->second);
      MB_CHECK_MSG(facets.emplace(key, c3t3.surface_patch_index(*f)).second, "duplicate facet in complex");
      // Both sides agree.
      auto mf = tr.mirror_facet(*f);
      MB_CHECK(c3t3.is_in_complex(mf));
    }
    for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e) {
      std::array<P3, 2> key = {coords(tr, e->first->vertex(e->second)), coords(tr, e->first->vertex(e->third))};
      std::sort(key.begin(), key.end());
      edges.insert(key);
    }
    for(auto v = c3t3.vertices_in_complex_begin(); v != c3t3.vertices_in_complex_end(); ++v)
      corners.insert(coords(tr, v));
    for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) {
      ++vertices;
      if(c3t3.in_dimension(v) < 3) surface_vertices[coords(tr, v)] = c3t3.in_dimension(v);
    }
    for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
      ++cells;
      volumes[static_cast<int>(c3t3.subdomain_index(c))] += cell_volume(tr, c);
      const double q = cell_quality(tr, c, m);
      worst = (std::min)(worst, q);
      if(q < threshold) ++ill;
    }
    // The complex's own counters agree with the iteration.
    MB_CHECK(c3t3.number_of_cells_in_complex() == cells);
    MB_CHECK(c3t3.number_of_facets_in_complex() == facets.size());
  }
};

// Compares the mesh after the run with the snapshot taken before; checks the statistics.
template <class C3T3, class Measure>
void check_after(const C3T3& c3t3, const C3T3_snapshot<C3T3, Measure>& before, const Measure& m,
                 double threshold, const CGAL::Mesh_backtracking::Backtracking_statistics& st,
                 bool check_statistics = true)
{
  typedef typename C3T3::Triangulation Tr;
  const Tr& tr = c3t3.triangulation();
  check_triangulation(tr);
  C3T3_snapshot<C3T3, Measure> after(c3t3, m, threshold);
  MB_CHECK_MSG(after.facets == before.facets, "facets in complex changed");
  MB_CHECK_MSG(after.edges == before.edges, "edges in complex changed");
  MB_CHECK_MSG(after.corners == before.corners, "corners changed");
  MB_CHECK_MSG(after.surface_vertices == before.surface_vertices, "surface vertices changed");
  MB_CHECK(after.volumes.size() == before.volumes.size());
  for(const auto& sv : before.volumes) {
    MB_CHECK(after.volumes.count(sv.first) == 1);
    const double a = after.volumes.at(sv.first), b = sv.second;
    MB_CHECK_MSG(std::abs(a - b) <= 1e-12 * std::abs(b),
                 "volume of subdomain " << sv.first << " changed: " << b << " -> " << a);
  }
  MB_CHECK_MSG(after.worst >= before.worst, "worst quality lower: " << before.worst << " -> " << after.worst);
  MB_CHECK_MSG(after.ill <= before.ill, "more ill-shaped cells: " << before.ill << " -> " << after.ill);
  // Every cell in the complex positively oriented; every new vertex correctly classified.
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    MB_CHECK(cell_volume(tr, c) > 0);
  for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    MB_CHECK(c3t3.in_dimension(v) >= 0 && c3t3.in_dimension(v) <= 3);
  if(!check_statistics) return;
  MB_CHECK(st.number_of_ill_shaped_elements == before.ill);
  MB_CHECK(st.number_of_ill_shaped_elements_after == after.ill);
  MB_CHECK(st.number_of_elements_scanned == before.cells);
  MB_CHECK(after.cells + st.number_of_elements_deleted == before.cells + st.number_of_elements_created);
  MB_CHECK(after.vertices + st.number_of_vertices_removed == before.vertices + st.number_of_vertices_created);
  MB_CHECK(st.number_of_regions_tried == st.number_of_regions_remeshed + st.number_of_regions_refused());
  MB_CHECK(st.number_of_vertices_created + st.number_of_regions_remeshed_without_new_vertex ==
           st.number_of_regions_remeshed);
  MB_CHECK(st.worst_quality_after >= st.worst_quality_before);
}

} // namespace mb_test

#endif
