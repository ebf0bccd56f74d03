// Invariants of the back-tracking optimizer on a triangle surface mesh (any model of
// MutableFaceGraph): a snapshot is taken before the run and compared with the mesh after it.
#ifndef MESH_BACKTRACKING_TEST_SURFACE_MESH_INVARIANTS_H
#define MESH_BACKTRACKING_TEST_SURFACE_MESH_INVARIANTS_H

#include "test_check.h"

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <iterator>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace mb_test {

// The quality of a triangle read from its lexicographically smallest vertex (keeping the
// orientation), as the optimizer evaluates it, so that a triangle has one value.
template <class Measure, class P>
double canonical_quality(const Measure& m, const P& a, const P& b, const P& c)
{
  auto less = [](const P& p, const P& q) {
    if(p.x() != q.x()) return p.x() < q.x();
    if(p.y() != q.y()) return p.y() < q.y();
    if constexpr(P::Ambient_dimension::value == 3) return p.z() < q.z();
    else return false;
  };
  if(less(b, a) && !less(c, b)) return m(b, c, a);
  if(less(c, a) && less(c, b)) return m(c, a, b);
  return m(a, b, c);
}


typedef std::array<double, 3> P3s;

inline std::string surface_data_dir()
{
  if(const char* d = std::getenv("MESH_BACKTRACKING_DATA_DIR"))
    if(*d) return d;
#ifdef MESH_BACKTRACKING_DATA_DIR
  return MESH_BACKTRACKING_DATA_DIR;
#else
  return "data";
#endif
}

template <class P>
P3s p3(const P& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

// The number of border cycles.
template <class TM>
std::size_t number_of_borders(const TM& tm)
{
  typedef typename boost::graph_traits<TM>::halfedge_descriptor halfedge_descriptor;
  std::set<halfedge_descriptor> seen;
  std::size_t n = 0;
  for(halfedge_descriptor h : halfedges(tm)) {
    if(!is_border(h, tm) || seen.count(h)) continue;
    ++n;
    for(halfedge_descriptor g : halfedges_around_face(h, tm)) seen.insert(g);
  }
  return n;
}

// The edges that must survive the run (border edges, edges of the constraint map, patch
// boundaries), as sorted point pairs; the positions of the vertices.
template <class TM, class Measure>
struct Surface_snapshot
{
  std::set<std::array<P3s, 2>> kept_edges;
  std::set<std::array<P3s, 3>> face_keys;
  std::set<P3s> positions;
  std::size_t n_faces = 0, n_vertices = 0, n_edges = 0, borders = 0, ill = 0, below_01 = 0, below_03 = 0;
  double worst = (std::numeric_limits<double>::max)(), min_angle = 180., area = 0.;
  bool self_intersects = false;
  // Every vertex with an incoming border halfedge has one as its halfedge (as `Surface_mesh`
  // expects: its `is_border(v)` reads the vertex's halfedge only).
  bool border_vertices_point_to_border = true;

  template <class EdgeMap, class PatchMap>
  Surface_snapshot(const TM& tm, const Measure& m, double threshold, const EdgeMap& ecm, const PatchMap& fpm,
                   bool check_self_intersections)
  {
    // Counted by iteration: `num_vertices()` and the like count the removed elements of a
    // `Surface_mesh` too.
    n_vertices = static_cast<std::size_t>(std::distance(vertices(tm).begin(), vertices(tm).end()));
    n_edges = static_cast<std::size_t>(std::distance(edges(tm).begin(), edges(tm).end()));
    n_faces = static_cast<std::size_t>(std::distance(faces(tm).begin(), faces(tm).end()));
    borders = number_of_borders(tm);
    auto vpm = get(CGAL::vertex_point, tm);
    for(auto v : vertices(tm)) {
      positions.insert(p3(get(vpm, v)));
      const auto h = halfedge(v, tm);
      if(h == boost::graph_traits<TM>::null_halfedge() || is_border(h, tm)) continue;
      for(auto g : halfedges_around_target(h, tm))
        if(is_border(g, tm)) border_vertices_point_to_border = false;
    }
    for(auto e : edges(tm)) {
      const auto h = halfedge(e, tm);
      const bool kept = is_border(e, tm) || get(ecm, e) ||
                        !(get(fpm, face(h, tm)) == get(fpm, face(opposite(h, tm), tm)));
      if(!kept) continue;
      std::array<P3s, 2> k = {p3(get(vpm, source(h, tm))), p3(get(vpm, target(h, tm)))};
      std::sort(k.begin(), k.end());
      kept_edges.insert(k);
    }
    for(auto f : faces(tm)) {
      const auto h = halfedge(f, tm);
      const auto &a = get(vpm, source(h, tm)), &b = get(vpm, target(h, tm)), &c = get(vpm, target(next(h, tm), tm));
      std::array<P3s, 3> key = {p3(a), p3(b), p3(c)};
      std::sort(key.begin(), key.end());
      face_keys.insert(key);
      const double q = canonical_quality(m, a, b, c);
      worst = (std::min)(worst, q);
      if(q < threshold) ++ill;
      const double rr = CGAL::Mesh_backtracking::Triangle_radius_ratio()(a, b, c);
      if(rr < 0.1) ++below_01;
      if(rr < 0.3) ++below_03;
      min_angle = (std::min)(min_angle, CGAL::Mesh_backtracking::Triangle_minimum_angle::degrees(a, b, c));
    }
    area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm));
    if(check_self_intersections) self_intersects = CGAL::Polygon_mesh_processing::does_self_intersect(tm);
  }

  long euler() const { return static_cast<long>(n_vertices) - static_cast<long>(n_edges) + static_cast<long>(n_faces); }

  std::string figures() const
  {
    std::ostringstream os;
    os << n_faces << " faces, min angle " << min_angle << " deg, radius ratio < 0.1: " << below_01 << " ("
       << (n_faces ? 100. * below_01 / n_faces : 0.) << "%), < 0.3: " << below_03 << " ("
       << (n_faces ? 100. * below_03 / n_faces : 0.) << "%)";
    return os.str();
  }
};

// The longest edge of the faces of `tm` that are not faces of the snapshot.
template <class TM, class Snapshot>
double longest_new_edge(const TM& tm, const Snapshot& before)
{
  auto vpm = get(CGAL::vertex_point, tm);
  double longest = 0.;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const P3s a = p3(get(vpm, source(h, tm))), b = p3(get(vpm, target(h, tm))), c = p3(get(vpm, target(next(h, tm), tm)));
    std::array<P3s, 3> key = {a, b, c};
    std::sort(key.begin(), key.end());
    if(before.face_keys.count(key)) continue;
    auto d2 = [](const P3s& p, const P3s& q) {
      return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
    };
    longest = (std::max)(longest, std::sqrt((std::max)(d2(a, b), (std::max)(d2(b, c), d2(a, c)))));
  }
  return longest;
}

struct Surface_check_options
{
  double hausdorff_bound = 0.; // absolute; 0: not checked
  bool planar = false;         // the area must be kept
  bool check_statistics = true;
  bool check_self_intersections = true;
  double hausdorff_samples = 4e5; // points sampled on the optimized mesh for the Hausdorff distance
};

template <class TM, class Measure, class EdgeMap, class PatchMap>
Surface_snapshot<TM, Measure> check_after_surface(const TM& tm, const TM& input, const Surface_snapshot<TM, Measure>& before,
                                                  const Measure& m, double threshold, const EdgeMap& ecm, const PatchMap& fpm,
                                                  const CGAL::Mesh_backtracking::Backtracking_statistics& st,
                                                  const Surface_check_options& opt, double* hausdorff = nullptr)
{
  MB_CHECK_MSG(CGAL::is_valid_polygon_mesh(tm), "not a valid polygon mesh");
  MB_CHECK(CGAL::is_triangle_mesh(tm));
  Surface_snapshot<TM, Measure> after(tm, m, threshold, ecm, fpm, opt.check_self_intersections && !before.self_intersects);
  MB_CHECK_MSG(after.euler() == before.euler(), "Euler characteristic changed: " << before.euler() << " -> " << after.euler());
  MB_CHECK_EQUAL(after.borders, before.borders);
  MB_CHECK_MSG(after.kept_edges == before.kept_edges, "border, constrained or patch boundary edges changed");
  if(before.border_vertices_point_to_border)
    MB_CHECK_MSG(after.border_vertices_point_to_border, "a border vertex whose halfedge is not a border halfedge");
  MB_CHECK_MSG(after.worst >= before.worst, "worst quality lower: " << before.worst << " -> " << after.worst);
  MB_CHECK_MSG(after.ill <= before.ill, "more ill-shaped triangles: " << before.ill << " -> " << after.ill);
  if(opt.check_self_intersections && !before.self_intersects)
    MB_CHECK_MSG(!after.self_intersects, "self-intersection introduced");
  // No vertex moved: every vertex of the result that is not new is at a position of the input (a
  // new vertex may land exactly on the position of a removed one: the closest point of a convex
  // corner is the corner).
  std::size_t kept = 0;
  for(auto v : vertices(tm)) kept += before.positions.count(p3(get(CGAL::vertex_point, tm, v)));
  MB_CHECK_MSG(kept + st.number_of_vertices_created >= after.n_vertices,
               after.n_vertices - kept << " vertices off the input positions, " << st.number_of_vertices_created << " new");
  if(opt.planar)
    MB_CHECK_MSG(std::abs(after.area - before.area) <= 1e-12 * before.area,
                 "area changed: " << before.area << " -> " << after.area);
  {
    // The documented bound: a tenth of the longest edge of the new triangles (sampled at their
    // centroids and new edge midpoints), checked with a margin: a fifth. Plus the caller's bound.
    const double d = CGAL::Polygon_mesh_processing::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
      tm, input, CGAL::parameters::number_of_points_per_area_unit(opt.hausdorff_samples / (std::max)(after.area, 1e-300)));
    if(hausdorff) *hausdorff = d;
    const double longest = longest_new_edge(tm, before);
    MB_CHECK_MSG(d <= 0.2 * longest + 1e-12 * (1. + longest),
                 "Hausdorff distance to the input " << d << " > a fifth of the longest new edge " << longest);
    if(opt.hausdorff_bound > 0)
      MB_CHECK_MSG(d <= opt.hausdorff_bound, "Hausdorff distance to the input " << d << " > " << opt.hausdorff_bound);
  }
  if(!opt.check_statistics) return after;
  MB_CHECK_EQUAL(st.number_of_elements_scanned, before.n_faces);
  MB_CHECK_EQUAL(st.number_of_ill_shaped_elements, before.ill);
  MB_CHECK_EQUAL(st.number_of_ill_shaped_elements_after, after.ill);
  MB_CHECK_EQUAL(after.n_faces + st.number_of_elements_deleted, before.n_faces + st.number_of_elements_created);
  MB_CHECK_EQUAL(after.n_vertices + st.number_of_vertices_removed, before.n_vertices + st.number_of_vertices_created);
  MB_CHECK_EQUAL(st.number_of_regions_tried, st.number_of_regions_remeshed + st.number_of_regions_refused());
  MB_CHECK_EQUAL(st.number_of_vertices_created + st.number_of_regions_remeshed_without_new_vertex,
                 st.number_of_regions_remeshed);
  MB_CHECK(st.worst_quality_after >= st.worst_quality_before);
  MB_CHECK_CLOSE(st.worst_quality_before, before.worst, 0.);
  MB_CHECK_CLOSE(st.worst_quality_after, after.worst, 0.);
  return after;
}

} // namespace mb_test

#endif
