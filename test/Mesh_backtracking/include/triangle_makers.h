// Deliberately bad 2D triangulations of jittered grid points, for the triangle tests.
#ifndef MESH_BACKTRACKING_TEST_TRIANGLE_MAKERS_H
#define MESH_BACKTRACKING_TEST_TRIANGLE_MAKERS_H

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Random.h>
#include <CGAL/Triangulation_2.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace mb_test {

// n x n points of the unit grid, each moved by up to `jitter` in x and y.
template <class Point_2>
std::vector<Point_2> jittered_grid(int n, double jitter, CGAL::Random& rnd)
{
  std::vector<Point_2> pts;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) pts.emplace_back(i + rnd.get_double(-jitter, jitter), j + rnd.get_double(-jitter, jitter));
  return pts;
}

// The Delaunay triangulation of the points, then, edge by edge, with probability `p`, the flip of
// the edge when the flip makes the worse of its two triangles worse (and the quadrilateral is
// convex): a valid, non-Delaunay triangulation whose bad triangles are spread among good ones.
template <class K>
CGAL::Triangulation_2<K> flipped_delaunay(const std::vector<typename K::Point_2>& pts, double p, CGAL::Random& rnd)
{
  typedef CGAL::Triangulation_2<K> T2;
  typedef CGAL::Delaunay_triangulation_2<K> DT;
  DT dt(pts.begin(), pts.end());
  T2 t(static_cast<const T2&>(dt));
  std::vector<std::pair<typename T2::Vertex_handle, typename T2::Vertex_handle>> edges;
  for(auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e)
    edges.emplace_back(e->first->vertex((e->second + 1) % 3), e->first->vertex((e->second + 2) % 3));
  const CGAL::Mesh_backtracking::Triangle_radius_ratio q;
  for(const auto& ab : edges) {
    if(rnd.get_double() >= p) continue;
    typename T2::Face_handle f;
    int i;
    if(!t.is_edge(ab.first, ab.second, f, i)) continue;
    const typename T2::Face_handle n = f->neighbor(i);
    if(t.is_infinite(f) || t.is_infinite(n)) continue;
    const auto& a = f->vertex(i)->point();
    const auto& b = f->vertex((i + 1) % 3)->point();
    const auto& d = f->vertex((i + 2) % 3)->point();
    const auto& c = n->vertex(t.mirror_index(f, i))->point();
    const typename K::Orientation_2 orientation;
    if(orientation(a, b, c) != CGAL::LEFT_TURN || orientation(a, c, d) != CGAL::LEFT_TURN) continue;
    if((std::min)(q(a, b, c), q(a, c, d)) >= (std::min)(q(a, b, d), q(b, c, d))) continue;
    t.flip(f, i);
  }
  return t;
}

} // namespace mb_test

#endif
