// Invariants of the back-tracking optimizer on a 2D triangulation (plain, constrained, or as
// refine_Delaunay_mesh_2 leaves it): a snapshot is taken before the run and compared with the
// triangulation after it.
#ifndef MESH_BACKTRACKING_TEST_TRIANGULATION_2_INVARIANTS_H
#define MESH_BACKTRACKING_TEST_TRIANGULATION_2_INVARIANTS_H

#include "test_check.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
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


typedef std::array<double, 2> P2;

template <class F, class = void>
struct Face_has_domain : std::false_type {};
template <class F>
struct Face_has_domain<F, std::void_t<decltype(std::declval<const F&>().is_in_domain())>> : std::true_type {};

template <class F, class = void>
struct Face_has_constraints : std::false_type {};
template <class F>
struct Face_has_constraints<F, std::void_t<decltype(std::declval<const F&>().is_constrained(0))>> : std::true_type {};

template <class Tr>
bool face_in_domain(const Tr& tr, typename Tr::Face_handle f)
{
  if(tr.is_infinite(f)) return false;
  if constexpr(Face_has_domain<typename Tr::Triangulation_data_structure::Face>::value)
    return f->is_in_domain();
  else
    return true;
}

template <class Tr>
bool edge_constrained(typename Tr::Face_handle f, int i)
{
  if constexpr(Face_has_constraints<typename Tr::Triangulation_data_structure::Face>::value)
    return f->is_constrained(i);
  else
    return false;
}

template <class VH>
P2 xy(VH v)
{
  return {CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y())};
}

template <class Tr>
std::array<P2, 2> edge_key(typename Tr::Face_handle f, int i)
{
  std::array<P2, 2> k = {xy(f->vertex((i + 1) % 3)), xy(f->vertex((i + 2) % 3))};
  std::sort(k.begin(), k.end());
  return k;
}

// Combinatorial validity (the caller passes the validity test that fits the type: the base
// Triangulation_2 or Constrained_triangulation_2 test, never a Delaunay one), every finite face
// counter-clockwise with an exact test on exact coordinates, vertices pointing to faces that hold
// them, constraint flags agreeing on both sides.
template <class Tr>
void check_triangulation_2(const Tr& tr, bool valid)
{
  MB_CHECK_MSG(valid, "is_valid() failed");
  MB_CHECK_MSG(tr.tds().is_valid(), "TDS_2 not valid");
  MB_CHECK(tr.dimension() == 2);
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  std::size_t bad = 0;
  for(auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
    std::array<EK::Point_2, 3> p;
    for(int k = 0; k < 3; ++k) p[k] = EK::Point_2(f->vertex(k)->point().x(), f->vertex(k)->point().y());
    if(CGAL::orientation(p[0], p[1], p[2]) != CGAL::LEFT_TURN) ++bad;
  }
  MB_CHECK_MSG(bad == 0, bad << " finite faces not counter-clockwise (exact test)");
  for(auto v = tr.all_vertices_begin(); v != tr.all_vertices_end(); ++v) MB_CHECK(v->face()->has_vertex(v));
  for(auto f = tr.all_faces_begin(); f != tr.all_faces_end(); ++f)
    for(int i = 0; i < 3; ++i) {
      auto n = f->neighbor(i);
      MB_CHECK(edge_constrained<Tr>(f, i) == edge_constrained<Tr>(n, tr.mirror_index(f, i)));
    }
}

template <class Tr, class Measure>
struct Triangulation_2_snapshot
{
  std::set<std::array<P2, 2>> constrained_edges, hull_edges;
  std::size_t faces = 0, vertices = 0, ill = 0;
  // Exact: a re-meshed region is tiled exactly by its new faces, so the area must be the same number.
  CGAL::Exact_rational area = 0;
  double worst = (std::numeric_limits<double>::max)(), min_angle = 180.;
  std::size_t below_01 = 0, below_03 = 0;

  Triangulation_2_snapshot(const Tr& tr, const Measure& m, double threshold)
  {
    vertices = tr.number_of_vertices();
    for(auto f = tr.all_faces_begin(); f != tr.all_faces_end(); ++f)
      for(int i = 0; i < 3; ++i) {
        if(tr.is_infinite(f) && f->vertex(i) == tr.infinite_vertex()) hull_edges.insert(edge_key<Tr>(f, i));
        if(!tr.is_infinite(f) && edge_constrained<Tr>(f, i)) constrained_edges.insert(edge_key<Tr>(f, i));
      }
    for(auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
      if(!face_in_domain(tr, f)) continue;
      ++faces;
      const auto &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &c = f->vertex(2)->point();
      typedef CGAL::Simple_cartesian<CGAL::Exact_rational>::Point_2 QP;
      area += CGAL::area(QP(CGAL::to_double(a.x()), CGAL::to_double(a.y())), QP(CGAL::to_double(b.x()), CGAL::to_double(b.y())),
                         QP(CGAL::to_double(c.x()), CGAL::to_double(c.y())));
      const double q = canonical_quality(m, a, b, c);
      worst = (std::min)(worst, q);
      if(q < threshold) ++ill;
      const double rr = CGAL::Mesh_backtracking::Triangle_radius_ratio()(a, b, c);
      if(rr < 0.1) ++below_01;
      if(rr < 0.3) ++below_03;
      min_angle = (std::min)(min_angle, CGAL::Mesh_backtracking::Triangle_minimum_angle::degrees(a, b, c));
    }
  }

  std::string figures() const
  {
    std::ostringstream os;
    os << faces << " faces, min angle " << min_angle << " deg, radius ratio < 0.1: "
       << (faces ? 100. * below_01 / faces : 0.) << "%, < 0.3: " << (faces ? 100. * below_03 / faces : 0.) << "%";
    return os.str();
  }
};

template <class Tr, class Measure>
Triangulation_2_snapshot<Tr, Measure> check_after_2(const Tr& tr, bool valid,
                                                    const Triangulation_2_snapshot<Tr, Measure>& before,
                                                    const Measure& m, double threshold,
                                                    const CGAL::Mesh_backtracking::Backtracking_statistics& st,
                                                    bool check_statistics = true)
{
  check_triangulation_2(tr, valid);
  Triangulation_2_snapshot<Tr, Measure> after(tr, m, threshold);
  MB_CHECK_MSG(after.constrained_edges == before.constrained_edges, "constrained edges changed");
  MB_CHECK_MSG(after.hull_edges == before.hull_edges, "convex hull changed");
  MB_CHECK_MSG(after.area == before.area, "domain area changed (exact): " << CGAL::to_double(before.area) << " -> "
                                                                         << CGAL::to_double(after.area));
  MB_CHECK_MSG(after.worst >= before.worst, "worst quality lower: " << before.worst << " -> " << after.worst);
  MB_CHECK_MSG(after.ill <= before.ill, "more ill-shaped faces: " << before.ill << " -> " << after.ill);
  // Every vertex of a constrained edge is still there (implied by the edges themselves).
  if(!check_statistics) return after;
  MB_CHECK_EQUAL(st.number_of_elements_scanned, before.faces);
  MB_CHECK_EQUAL(st.number_of_ill_shaped_elements, before.ill);
  MB_CHECK_EQUAL(st.number_of_ill_shaped_elements_after, after.ill);
  MB_CHECK_EQUAL(after.faces + st.number_of_elements_deleted, before.faces + st.number_of_elements_created);
  MB_CHECK_EQUAL(after.vertices + st.number_of_vertices_removed, before.vertices + st.number_of_vertices_created);
  MB_CHECK_EQUAL(st.number_of_regions_tried, st.number_of_regions_remeshed + st.number_of_regions_refused());
  MB_CHECK_EQUAL(st.number_of_vertices_created + st.number_of_regions_remeshed_without_new_vertex,
                 st.number_of_regions_remeshed);
  MB_CHECK(st.worst_quality_after >= st.worst_quality_before);
  MB_CHECK_CLOSE(st.worst_quality_before, before.worst, 0.);
  MB_CHECK_CLOSE(st.worst_quality_after, after.worst, 0.);
  return after;
}

// A text dump of the faces in the domain (sorted vertex triples), to compare runs.
template <class Tr>
std::string dump_faces(const Tr& tr)
{
  std::vector<std::array<P2, 3>> t;
  for(auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
    std::array<P2, 3> k = {xy(f->vertex(0)), xy(f->vertex(1)), xy(f->vertex(2))};
    // Keep the orientation: rotate so that the smallest point is first.
    while(!(k[0] <= k[1] && k[0] <= k[2])) std::rotate(k.begin(), k.begin() + 1, k.end());
    t.push_back(k);
  }
  std::sort(t.begin(), t.end());
  std::ostringstream os;
  os.precision(17);
  for(const auto& k : t) os << k[0][0] << " " << k[0][1] << " " << k[1][0] << " " << k[1][1] << " " << k[2][0] << " " << k[2][1] << "\n";
  return os.str();
}

} // namespace mb_test

#endif
