// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Small tetrahedral meshes built from point sets (the Delaunay tetrahedralization of the points,
// its cells labelled into subdomains by planes, some of its edges, vertices and interior facets
// listed as constraints), and one optimizer run on such a mesh with every invariant checked.
// Shared by the robustness tests (test_robustness_3.cpp: near-degenerate geometry, random
// property tests, interruption) and the optimizer's fuzz target (fuzz/fuzz_optimizer.cpp).
#ifndef MESH_BACKTRACKING_TEST_ROBUSTNESS_3_H
#define MESH_BACKTRACKING_TEST_ROBUSTNESS_3_H

#include "triangulation_3_invariants.h"
#include "test_check.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <CGAL/backtrack_optimize_mesh_3.h>
#include <CGAL/Mesh_backtracking/IO/medit.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace mb_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Robust_kernel;
typedef CGAL::Mesh_backtracking::IO::Medit_triangulation_3<Robust_kernel> Robust_tr;

// What the mesh lists as constraints besides its boundary and the interfaces between subdomains.
struct Listed_constraints
{
  std::size_t edges = 0, corners = 0, triangles = 0;
};

// The Delaunay tetrahedralization of `points` as a MEDIT mesh: every finite cell is a tetrahedron
// (so the domain is the convex hull, a ball), of reference 1 + the number of the planes
// `planes[i]` (a, b, c, d: a x + b y + c z > d) its centroid lies above. `listed` edges, vertices
// (corners) and interior facets (triangles of reference 5) are drawn with `rng` among those of the
// mesh. Returns an empty mesh (no tetrahedra) when the points span less than three dimensions.
template <class Rng>
CGAL::Mesh_backtracking::IO::Medit_mesh delaunay_mesh(const std::vector<std::array<double, 3>>& points,
                                                      const std::vector<std::array<double, 4>>& planes,
                                                      const Listed_constraints& listed, Rng& rng,
                                                      const std::string& name)
{
  typedef Robust_kernel K;
  typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_3<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_3<K, Tds> Dt;

  CGAL::Mesh_backtracking::IO::Medit_mesh m;
  m.name = name;
  Dt dt;
  for(const auto& p : points) dt.insert(K::Point_3(p[0], p[1], p[2]));
  if(dt.dimension() < 3) return m;
  std::size_t n = 0;
  for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    v->info() = n++;
    m.vertices.push_back({v->point().x(), v->point().y(), v->point().z()});
    m.vertex_references.push_back(0);
  }
  // The items in an order that depends on the points only (not on the path of the insertions),
  // so that a scaled copy of the points gives the same file.
  auto key = [](auto a) {
    std::sort(a.begin(), a.end());
    return a;
  };
  auto by_key = [&](const auto& a, const auto& b) { return key(a) < key(b); };
  std::vector<std::array<std::size_t, 4>> tets;
  for(auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    tets.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
  std::sort(tets.begin(), tets.end(), by_key);
  for(const auto& t : tets) {
    std::array<double, 3> g = {0., 0., 0.};
    for(int k = 0; k < 4; ++k)
      for(int d = 0; d < 3; ++d) g[d] += m.vertices[t[k]][d] / 4.;
    int ref = 1;
    for(const auto& pl : planes)
      if(pl[0] * g[0] + pl[1] * g[1] + pl[2] * g[2] > pl[3]) ++ref;
    m.tetrahedra.push_back(t);
    m.tetrahedron_references.push_back(ref);
  }
  // Constraints drawn among the mesh's own edges, vertices and interior facets.
  std::vector<std::array<std::size_t, 2>> edges;
  for(auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e)
    edges.push_back({e->first->vertex(e->second)->info(), e->first->vertex(e->third)->info()});
  std::vector<std::array<std::size_t, 3>> facets;
  for(auto f = dt.finite_facets_begin(); f != dt.finite_facets_end(); ++f) {
    if(dt.is_infinite(f->first) || dt.is_infinite(dt.mirror_facet(*f).first)) continue;
    std::array<std::size_t, 3> t;
    int k = 0;
    for(int j = 0; j < 4; ++j)
      if(j != f->second) t[k++] = f->first->vertex(j)->info();
    facets.push_back(t);
  }
  for(auto& e : edges) e = key(e);
  for(auto& f : facets) f = key(f);
  std::sort(edges.begin(), edges.end());
  std::sort(facets.begin(), facets.end());
  std::shuffle(edges.begin(), edges.end(), rng);
  std::shuffle(facets.begin(), facets.end(), rng);
  for(std::size_t i = 0; i < (std::min)(listed.edges, edges.size()); ++i) {
    m.edges.push_back(edges[i]);
    m.edge_references.push_back(1);
  }
  for(std::size_t i = 0; i < (std::min)(listed.triangles, facets.size()); ++i) {
    m.triangles.push_back(facets[i]);
    m.triangle_references.push_back(5);
  }
  std::vector<std::size_t> vertices(n);
  for(std::size_t i = 0; i < n; ++i) vertices[i] = i;
  std::shuffle(vertices.begin(), vertices.end(), rng);
  for(std::size_t i = 0; i < (std::min)(listed.corners, n); ++i) m.corners.push_back(vertices[i]);
  return m;
}

// The options of one run (`measure`: 0 the default Dihedral_and_radius_ratio_3, 1 normalized
// gamma, 2 the minimum dihedral angle).
struct Run_options
{
  int measure = 0;
  double threshold = -1.; // below 0: the measure's default
  std::size_t max_expansions = 20;
  CGAL::Mesh_backtracking::Vertex_placement placement = CGAL::Mesh_backtracking::Vertex_placement::OPTIMIZED;
  CGAL::Mesh_backtracking::Initial_region region = CGAL::Mesh_backtracking::Initial_region::FACET_NEIGHBORS;
  bool requeue = true, from_boundary_vertex = true, expand_when_not_better = true, retry_other_regions = true;
  bool parallel = false; // CGAL::Parallel_tag (when the program is linked with TBB)
  bool relocate = true;
  bool remove_edges = false;
  bool remove_faces = false;
  bool remove_vertices = false;
  bool reuse_refusals = true;
  double final_threshold = -1.; // below 0: the threshold (no raised round)
  std::size_t passes = 2;
  std::size_t stop_after = (std::numeric_limits<std::size_t>::max)(); // the visitor stops the run at this region
  double time_limit = 0.;

  std::string describe() const
  {
    std::ostringstream os;
    os << "measure " << measure << ", threshold " << threshold << ", cap " << max_expansions << ", placement "
       << static_cast<int>(placement) << ", region " << static_cast<int>(region) << ", requeue " << requeue
       << ", boundary vertex " << from_boundary_vertex << ", expand " << expand_when_not_better << ", retry " << retry_other_regions << ", parallel " << parallel
       << ", relocate " << relocate << ", remove edges " << remove_edges << ", remove faces " << remove_faces << ", remove vertices " << remove_vertices << ", reuse refusals " << reuse_refusals << ", final threshold " << final_threshold << ", passes "
       << passes << ", stop after " << stop_after << ", time limit " << time_limit;
    return os.str();
  }
};

// Random options: every combination the named parameters allow.
template <class Rng>
Run_options random_run_options(Rng& rng)
{
  namespace MB = CGAL::Mesh_backtracking;
  std::uniform_int_distribution<int> coin(0, 1), three(0, 2);
  Run_options o;
  o.measure = three(rng);
  o.threshold = coin(rng) ? -1. : std::uniform_real_distribution<double>(0.05, 0.6)(rng);
  o.max_expansions = std::uniform_int_distribution<std::size_t>(0, 30)(rng);
  o.placement = coin(rng) ? MB::Vertex_placement::OPTIMIZED : MB::Vertex_placement::CENTROID;
  const int r = three(rng);
  o.region = r == 0 ? MB::Initial_region::ELEMENT_ONLY
                    : (r == 1 ? MB::Initial_region::FACET_NEIGHBORS : MB::Initial_region::FACET_AND_EDGE_NEIGHBORS);
  o.requeue = coin(rng) != 0;
  o.from_boundary_vertex = coin(rng) != 0;
  o.expand_when_not_better = coin(rng) != 0;
  o.retry_other_regions = coin(rng) != 0;
#ifdef CGAL_LINKED_WITH_TBB
  o.parallel = coin(rng) != 0;
#endif
  o.relocate = coin(rng) != 0;
  // A raised final threshold in a quarter of the runs (a threshold above it means no raise).
  if(coin(rng) && coin(rng)) o.final_threshold = std::uniform_real_distribution<double>(0.1, 0.7)(rng);
  o.passes = std::uniform_int_distribution<std::size_t>(1, 3)(rng);
  o.remove_edges = coin(rng) != 0;
  o.remove_faces = coin(rng) != 0;
  o.remove_vertices = coin(rng) != 0;
  o.reuse_refusals = coin(rng) != 0;
  return o;
}

// A visitor that checks each decision against the mesh itself and stops the run at the
// `stop_after`-th region. It keeps a copy of the cells of the domain (their address and their
// points); after each decision it compares the mesh with that copy: an accepted region must have
// replaced some cells (the old cells, with their points before the commit) by new ones, and the
// worst quality of the new cells, recomputed with the measure from their points, must be above the
// worst quality of the old cells, recomputed the same way (and, when the threshold is not raised,
// no more new cells below it than old ones); a refused region must have left the mesh as it was.
// The numbers the optimizer reports in `Region_info` are only compared with these.
template <class Tr, class Measure>
struct Checking_visitor : CGAL::Mesh_backtracking::Default_visitor
{
  // A cell of the domain: its address and its points in its own (positive) order.
  struct Cell_record
  {
    const void* address;
    std::array<std::array<double, 3>, 4> points;
    bool operator<(const Cell_record& o) const { return address < o.address || (address == o.address && points < o.points); }
    bool operator==(const Cell_record& o) const { return address == o.address && points == o.points; }
  };

  const Tr* tr;
  const Measure* measure;
  double threshold;
  bool raised; // raised rounds: the threshold of a decision is not `threshold`
  std::size_t stop_after, attempted = 0, accepted = 0, refused = 0, passes = 0;
  std::vector<Cell_record> cells, current, removed, created;

  Checking_visitor(const Tr& t, const Measure& m, double th, bool raise, std::size_t k)
    : tr(&t), measure(&m), threshold(th), raised(raise), stop_after(k)
  {
    snapshot(cells);
  }

  void snapshot(std::vector<Cell_record>& out) const
  {
    out.clear();
    for(auto c = tr->finite_cells_begin(); c != tr->finite_cells_end(); ++c) {
      if(c->subdomain_index() == 0) continue;
      Cell_record r;
      r.address = &*c;
      for(int k = 0; k < 4; ++k) r.points[k] = mb_test::coords(*tr, c->vertex(k));
      out.push_back(r);
    }
    std::sort(out.begin(), out.end());
  }

  // The measure on the points in the canonical order of the optimizer (sorted, then an even
  // permutation), so that the same tetrahedron always gets the same number.
  double quality(std::array<std::array<double, 3>, 4> p) const
  {
    bool odd = false;
    for(int i = 1; i < 4; ++i)
      for(int j = i; j > 0 && p[j] < p[j - 1]; --j) {
        std::swap(p[j], p[j - 1]);
        odd = !odd;
      }
    if(odd) std::swap(p[2], p[3]);
    typedef typename Tr::Geom_traits::Point_3 Point;
    std::array<Point, 4> q;
    for(int k = 0; k < 4; ++k) q[k] = Point(p[k][0], p[k][1], p[k][2]);
    return (*measure)(q[0], q[1], q[2], q[3]);
  }

  // The worst quality of `rs` and the number of them below the threshold.
  std::pair<double, std::size_t> worst(const std::vector<Cell_record>& rs) const
  {
    double w = (std::numeric_limits<double>::max)();
    std::size_t ill = 0;
    for(const Cell_record& r : rs) {
      const double q = quality(r.points);
      w = (std::min)(w, q);
      if(q < threshold) ++ill;
    }
    return std::make_pair(w, ill);
  }

  bool region_attempted(const CGAL::Mesh_backtracking::Region_info&) { return ++attempted < stop_after; }
  bool region_accepted(const CGAL::Mesh_backtracking::Region_info& info)
  {
    ++accepted;
    snapshot(current);
    removed.clear();
    created.clear();
    std::set_difference(cells.begin(), cells.end(), current.begin(), current.end(), std::back_inserter(removed));
    std::set_difference(current.begin(), current.end(), cells.begin(), cells.end(), std::back_inserter(created));
    std::swap(cells, current);
    MB_CHECK_MSG(!removed.empty() && !created.empty(),
                 "accepted region: " << removed.size() << " cells removed, " << created.size() << " created");
    MB_CHECK_MSG(removed.size() <= info.size,
                 "accepted region of " << info.size << " cells: " << removed.size() << " cells changed");
    // A kept region: every new cell better than the worst old one, in the mesh.
    const std::pair<double, std::size_t> old_cells = worst(removed), new_cells = worst(created);
    MB_CHECK_MSG(new_cells.first > old_cells.first,
                 "accepted region: the worst new cell (" << new_cells.first << ", of " << created.size()
                   << ") is not better than the worst old one (" << old_cells.first << ", of " << removed.size()
                   << "); the optimizer reported " << info.worst_new_quality << " and " << info.worst_old_quality);
    if(!raised)
      MB_CHECK_MSG(new_cells.second <= old_cells.second,
                   "accepted region: " << new_cells.second << " new cells below " << threshold << ", "
                                       << old_cells.second << " old ones");
    MB_CHECK(old_cells.first <= info.seed_quality);
    MB_CHECK(info.size >= 1);
    return true;
  }
  bool region_refused(const CGAL::Mesh_backtracking::Region_info&, CGAL::Mesh_backtracking::Refusal_reason)
  {
    ++refused;
    snapshot(current);
    MB_CHECK_MSG(current == cells, "refused region: the mesh changed");
    return true;
  }
  bool pass_done(std::size_t, std::size_t)
  {
    ++passes;
    return true;
  }
};

// What a checked run tells.
struct Run_result
{
  bool built = false; // false: the mesh was refused by Medit_triangulation_3 (bad input)
  std::size_t cells = 0, ill_before = 0, ill_after = 0, remeshed = 0;
  double worst_before = 0., worst_after = 0.;
};

template <class Measure>
Run_result optimize_and_check_with(Robust_tr& mt, const Measure& m, const Run_options& o)
{
  namespace MB = CGAL::Mesh_backtracking;
  namespace params = CGAL::Mesh_backtracking::parameters;
  const double threshold = o.threshold < 0 ? Measure::default_threshold() : o.threshold;
  const Medit_listed<Robust_tr> listed{&mt};
  const Medit_edges<Robust_tr> edges{&mt};
  const Medit_vertices<Robust_tr> vertices{&mt};
  Snapshot<Robust_tr::Triangulation, Measure> before(mt.triangulation(), m, threshold, listed, edges, vertices);
  MB::Backtracking_statistics st;
  const double final_threshold = o.final_threshold < 0 ? threshold : (std::max)(threshold, o.final_threshold);
  Checking_visitor<Robust_tr::Triangulation, Measure> vis(mt.triangulation(), m, threshold, final_threshold > threshold,
                                                          o.stop_after);
  const auto np = params::quality_measure(m)
                    .quality_threshold(threshold)
                    .maximum_number_of_expansions(o.max_expansions)
                    .vertex_placement(o.placement)
                    .initial_region(o.region)
                    .do_requeue_new_elements(o.requeue)
                    .do_remesh_from_boundary_vertex(o.from_boundary_vertex)
                    .do_expand_when_not_better(o.expand_when_not_better)
                    .do_retry_other_initial_regions(o.retry_other_regions)
                    .do_relocate_vertices(o.relocate)
                    .do_remove_edges(o.remove_edges)
                    .do_remove_faces(o.remove_faces)
                    .do_remove_vertices(o.remove_vertices)
                    .do_reuse_refusals(o.reuse_refusals)
                    .final_quality_threshold(o.final_threshold < 0 ? threshold : o.final_threshold)
                    .number_of_iterations(o.passes)
                    .maximum_running_time(o.time_limit)
                    .visitor(std::ref(vis))
                    .statistics(&st)
                    .facet_is_constrained_map(mt.facet_is_constrained_map())
                    .edge_is_constrained_map(mt.edge_is_constrained_map())
                    .vertex_is_constrained_map(mt.vertex_is_constrained_map());
#ifdef CGAL_LINKED_WITH_TBB
  const auto code = o.parallel ? CGAL::backtrack_optimize_mesh_3<CGAL::Parallel_tag>(mt.triangulation(), np)
                               : CGAL::backtrack_optimize_mesh_3(mt.triangulation(), np);
#else
  const auto code = CGAL::backtrack_optimize_mesh_3(mt.triangulation(), np);
#endif
  check_after(mt.triangulation(), before, m, threshold, st, listed, edges, vertices);
  // The visitor saw what the statistics count; a stopped run says so.
  MB_CHECK_EQUAL(vis.accepted, st.number_of_regions_remeshed);
  MB_CHECK_EQUAL(vis.refused, st.number_of_regions_refused());
  // At most `passes` passes at each threshold: the threshold, then up to the final threshold by
  // steps of 0.05.
  const std::size_t rounds = 1 + static_cast<std::size_t>(std::ceil((final_threshold - threshold) / 0.05 - 1e-9));
  MB_CHECK(st.number_of_passes <= (std::max<std::size_t>)(1, o.passes) * rounds);
  if(vis.attempted >= o.stop_after) {
    MB_CHECK(code == CGAL::TIME_LIMIT_REACHED);
    MB_CHECK_EQUAL(st.number_of_regions_tried + 1, vis.attempted);
  } else {
    MB_CHECK_EQUAL(st.number_of_regions_tried, vis.attempted);
    if(o.time_limit == 0.)
      MB_CHECK((code == CGAL::BOUND_REACHED) == (st.number_of_ill_shaped_elements_after == 0));
  }
  Run_result r;
  r.built = true;
  r.cells = before.cells;
  r.ill_before = st.number_of_ill_shaped_elements;
  r.ill_after = st.number_of_ill_shaped_elements_after;
  r.remeshed = st.number_of_regions_remeshed;
  r.worst_before = st.worst_quality_before;
  r.worst_after = st.worst_quality_after;
  return r;
}

// Builds the triangulation of `mesh` (a mesh the builder refuses gives `built == false`), runs
// the optimizer with `o` and checks every invariant; a failed check ends the program.
inline Run_result optimize_and_check(const CGAL::Mesh_backtracking::IO::Medit_mesh& mesh, const Run_options& o)
{
  namespace MB = CGAL::Mesh_backtracking;
  std::unique_ptr<Robust_tr> mt;
  try {
    mt.reset(new Robust_tr(mesh));
  } catch(const MB::IO::Medit_error&) {
    return Run_result();
  }
  check_tds(mt->triangulation());
  switch(o.measure) {
  case 1: return optimize_and_check_with(*mt, MB::Normalized_gamma_3(), o);
  case 2: return optimize_and_check_with(*mt, MB::Minimum_dihedral_angle_3(), o);
  default: return optimize_and_check_with(*mt, MB::Dihedral_and_radius_ratio_3(), o);
  }
}

} // namespace mb_test

#endif
