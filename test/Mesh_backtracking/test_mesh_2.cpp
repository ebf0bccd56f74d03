// Back-tracking on 2D triangulations: CGAL Mesh_2 output of a polygon with holes (seeds) and of a
// polygon with a constrained polyline inside, and deliberately bad triangulations (jittered grid
// points inserted into a plain Triangulation_2 and into a Constrained_triangulation_2, neither of
// them Delaunay). Checks validity, exact counter-clockwise faces, constrained edges, convex hull,
// domain area, worst quality, ill count and statistics; a run where every region must be refused
// (identical output), the named-parameter chaining, a visitor that stops the run, and grid points
// whose cavity centroids fall exactly on the lines of boundary edges.
#include "test_check.h"
#include "triangle_makers.h"
#include "triangulation_2_invariants.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/version.h>

#include <CGAL/backtrack_optimize_mesh_2.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <list>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <set>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point;
typedef CGAL::Triangulation_vertex_base_2<K> Vb;
typedef CGAL::Delaunay_mesh_face_base_2<K> Fb;
typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds> CDT;
typedef CGAL::Constrained_triangulation_2<K, Tds> CDT_base; // the validity test without Delaunay
typedef CGAL::Delaunay_mesh_size_criteria_2<CDT> Criteria;
typedef CGAL::Triangulation_2<K> T2;
typedef CGAL::Constrained_triangulation_2<K> CT; // constraint flags, no domain mark

namespace MB = CGAL::Mesh_backtracking;
namespace params = CGAL::Mesh_backtracking::parameters;

bool is_valid_2(const CDT& cdt) { return static_cast<const CDT_base&>(cdt).is_valid(); }
bool is_valid_2(const T2& t) { return t.is_valid(); }
bool is_valid_2(const CT& t) { return t.is_valid(); }

template <class Seeds>
void mesh_domain(CDT& cdt, const Seeds& seeds, double size)
{
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
  CGAL::refine_Delaunay_mesh_2(cdt, CGAL::parameters::seeds(seeds).criteria(Criteria(0.125, size)));
#else
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(0.125, size));
#endif
}

void insert_polygon(CDT& cdt, const std::vector<Point>& pts)
{
  for(std::size_t i = 0; i < pts.size(); ++i) cdt.insert_constraint(pts[i], pts[(i + 1) % pts.size()]);
}

// An outer polygon with a slit and a spike of 13 degrees (small angles of the input that Mesh_2
// keeps and the constraints protect) and two holes.
CDT polygon_with_holes()
{
  CDT cdt;
  insert_polygon(cdt, {Point(-4, -4), Point(4, -4), Point(4, 4), Point(2.4, 4), Point(2, 7.5), Point(1.6, 4),
                       Point(0.3, 4), Point(0, 0.5), Point(-0.3, 4), Point(-4, 4)});
  insert_polygon(cdt, {Point(-2.5, -2.5), Point(-1, -2.5), Point(-1, -1), Point(-2.5, -1)});
  insert_polygon(cdt, {Point(1, -3), Point(3, -2.2), Point(1.5, -0.5)});
  std::list<Point> seeds = {Point(-1.7, -1.7), Point(1.8, -2)};
  mesh_domain(cdt, seeds, 0.45);
  return cdt;
}

// A polygon with an open polyline constraint inside (the domain is on both sides of it).
CDT polygon_with_polyline()
{
  CDT cdt;
  insert_polygon(cdt, {Point(0, 0), Point(10, 0), Point(12, 5), Point(10, 10), Point(0, 10), Point(-2, 5)});
  const std::vector<Point> line = {Point(2, 2), Point(4, 7), Point(5, 3), Point(7, 8), Point(8.5, 2.5)};
  for(std::size_t i = 0; i + 1 < line.size(); ++i) cdt.insert_constraint(line[i], line[i + 1]);
  std::list<Point> seeds;
  mesh_domain(cdt, seeds, 0.6);
  return cdt;
}

std::vector<Point> jittered_grid(int n, double jitter)
{
  return mb_test::jittered_grid<Point>(n, jitter, CGAL::get_default_random());
}

template <class ConcurrencyTag = CGAL::Sequential_tag, class Tr, class Measure, class NP>
MB::Backtracking_statistics run_and_check(Tr& tr, const Measure& m, double threshold, const NP& np, const char* name)
{
  mb_test::check_triangulation_2(tr, is_valid_2(tr));
  mb_test::Triangulation_2_snapshot<Tr, Measure> before(tr, m, threshold);
  MB::Backtracking_statistics st;
  CGAL::Real_timer timer;
  timer.start();
  const CGAL::Mesh_optimization_return_code code =
    CGAL::backtrack_optimize_mesh_2<ConcurrencyTag>(tr, params::extend(np).statistics(&st));
  timer.stop();
  const auto after = mb_test::check_after_2(tr, is_valid_2(tr), before, m, threshold, st);
  MB_CHECK(code == CGAL::BOUND_REACHED || code == CGAL::CANT_IMPROVE_ANYMORE || code == CGAL::MAX_ITERATION_NUMBER_REACHED);
  MB_CHECK((code == CGAL::BOUND_REACHED) == (st.number_of_ill_shaped_elements_after == 0));
  std::cout << name << "\n  before: " << before.figures() << "\n  after:  " << after.figures() << "\n  ill "
            << st.number_of_ill_shaped_elements << " -> " << st.number_of_ill_shaped_elements_after << ", worst "
            << st.worst_quality_before << " -> " << st.worst_quality_after << ", regions "
            << st.number_of_regions_tried << " tried / " << st.number_of_regions_remeshed << " re-meshed, "
            << timer.time() << " s" << std::endl;
  return st;
}

// Under a constant measure no star can be strictly better: the triangulation must stay identical.
struct Constant_measure
{
  template <class P>
  double operator()(const P&, const P&, const P&) const { return 0.; }
};

struct Stopping_visitor : MB::Default_visitor
{
  std::size_t k, attempted = 0, accepted = 0, refused = 0;
  explicit Stopping_visitor(std::size_t k) : k(k) {}
  bool region_attempted(const MB::Region_info&) { return ++attempted < k; }
  bool region_accepted(const MB::Region_info&) { ++accepted; return true; }
  bool region_refused(const MB::Region_info&, MB::Refusal_reason) { ++refused; return true; }
};

// Compile-time chaining: the package's names after CGAL's and CGAL's after the package's.
void chaining_compiles(CDT& cdt)
{
  MB::Backtracking_statistics st;
  CGAL::backtrack_optimize_mesh_2(cdt, params::number_of_iterations(2).quality_measure(MB::Triangle_minimum_angle())
                                         .quality_threshold(0.3).verbose(false).maximum_number_of_expansions(8)
                                         .maximum_running_time(100.).statistics(&st));
  CGAL::backtrack_optimize_mesh_2(cdt, params::quality_threshold(0.2).number_of_iterations(1)
                                         .initial_region(MB::Initial_region::FACET_NEIGHBORS)
                                         .vertex_is_constrained_map(CGAL::Constant_property_map<CDT::Vertex_handle, bool>(false))
                                         .visitor(MB::Default_visitor()));
  CGAL::backtrack_optimize_mesh_2(cdt, params::extend(CGAL::parameters::verbose(false).number_of_iterations(1))
                                         .quality_threshold(0.25));
  CGAL::backtrack_optimize_mesh_2(cdt, CGAL::parameters::number_of_iterations(1));
  CGAL::backtrack_optimize_mesh_2(cdt);
  // The faces left below the threshold: those the statistics count, in the domain, below it.
  std::vector<MB::Remaining_ill_shaped_element<CDT::Face_handle>> remaining;
  CGAL::backtrack_optimize_mesh_2(cdt, params::quality_threshold(0.9).number_of_iterations(1).statistics(&st)
                                         .remaining_ill_shaped_elements(std::back_inserter(remaining)));
  MB_CHECK(remaining.size() == st.number_of_ill_shaped_elements_after);
  for(const auto& e : remaining) MB_CHECK(!cdt.is_infinite(e.element) && e.quality < 0.9);
}

// Grid points: centroids of cavities fall on grid lines, that is, on the lines of boundary edges.
void grid_degeneracies()
{
  T2 t;
  for(int x = 0; x <= 6; ++x)
    for(int y = 0; y <= 6; ++y) t.insert(Point(x, y));
  for(MB::Initial_region ir : {MB::Initial_region::ELEMENT_ONLY, MB::Initial_region::FACET_NEIGHBORS,
                               MB::Initial_region::FACET_AND_EDGE_NEIGHBORS}) {
    T2 g = t;
    const MB::Backtracking_statistics st = run_and_check(g, MB::Triangle_radius_ratio(), 1.01,
                  params::quality_threshold(1.01).initial_region(ir).do_remesh_from_boundary_vertex(true),
                  "grid, every face ill");
    MB_CHECK(g.number_of_faces() > 0);
    MB_CHECK(st.number_of_regions_tried > 0);
  }
  // The square split by one diagonal, plus its centre: four faces; the centre is the centroid of
  // the two-face cavity of every face and lies exactly on the diagonals.
  T2 s;
  for(const Point& p : {Point(0, 0), Point(2, 0), Point(2, 2), Point(0, 2), Point(1, 1)}) s.insert(p);
  run_and_check(s, MB::Triangle_radius_ratio(), 1.01, params::quality_threshold(1.01), "square and centre");
  // The same with the centre moved by one unit in the last place, off the diagonals.
  T2 e;
  for(const Point& p : {Point(0, 0), Point(2, 0), Point(2, 2), Point(0, 2), Point(1, std::nextafter(1., 2.))}) e.insert(p);
  run_and_check(e, MB::Triangle_radius_ratio(), 1.01, params::quality_threshold(1.01), "square and centre moved by one ulp");
}

// Vertices of a vertex_is_constrained_map are never removed.
void pinned_vertices()
{
  T2 t = mb_test::flipped_delaunay<K>(jittered_grid(20, 0.3), 0.35, CGAL::get_default_random());
  std::set<T2::Vertex_handle> pinned;
  std::vector<Point> pinned_points;
  CGAL::Random rnd(11);
  for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
    if(rnd.get_double() < 0.3) {
      pinned.insert(v);
      pinned_points.push_back(v->point());
    }
  auto is_pinned = [&pinned](T2::Vertex_handle v) { return pinned.count(v) > 0; };
  auto map = boost::make_function_property_map<T2::Vertex_handle>(is_pinned);
  const MB::Backtracking_statistics st = run_and_check(t, MB::Triangle_radius_ratio(), MB::default_triangle_quality_threshold(),
                                                       params::vertex_is_constrained_map(map), "flipped Delaunay grid, pinned vertices");
  MB_CHECK(st.number_of_vertices_removed > 0);
  std::set<std::pair<double, double>> left;
  for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) left.emplace(v->point().x(), v->point().y());
  for(const Point& p : pinned_points) MB_CHECK_MSG(left.count(std::make_pair(p.x(), p.y())) == 1, "a pinned vertex was removed");
}

// Random property tests: random bad triangulations (jittered grids with flipped edges, or
// inserted into a plain triangulation; constrained polylines; any scale from 1e-200 to 1e+200,
// far from the origin or not) and random option sets, every invariant checked; a failure prints
// the seed that replays the case (`test_mesh_2 random 1 SEED`).
struct Random_visitor : MB::Default_visitor
{
  std::size_t stop_after, attempted = 0, accepted = 0, refused = 0;
  explicit Random_visitor(std::size_t k) : stop_after(k) {}
  bool region_attempted(const MB::Region_info&) { return ++attempted < stop_after; }
  bool region_accepted(const MB::Region_info& info)
  {
    ++accepted;
    MB_CHECK(info.worst_new_quality > info.worst_old_quality);
    return true;
  }
  bool region_refused(const MB::Region_info&, MB::Refusal_reason) { ++refused; return true; }
};

template <class Tr, class Measure>
std::pair<std::size_t, std::size_t> random_run(Tr& tr, const Measure& m, double threshold, std::mt19937_64& rng)
{
  std::uniform_int_distribution<int> coin(0, 1), three(0, 2);
  const int r = three(rng);
  const MB::Initial_region region = r == 0 ? MB::Initial_region::ELEMENT_ONLY
                                           : (r == 1 ? MB::Initial_region::FACET_NEIGHBORS
                                                     : MB::Initial_region::FACET_AND_EDGE_NEIGHBORS);
  const std::size_t stop = coin(rng) && coin(rng) ? std::uniform_int_distribution<std::size_t>(1, 30)(rng)
                                                  : (std::numeric_limits<std::size_t>::max)();
  Random_visitor vis(stop);
  mb_test::check_triangulation_2(tr, is_valid_2(tr));
  mb_test::Triangulation_2_snapshot<Tr, Measure> before(tr, m, threshold);
  MB::Backtracking_statistics st;
  CGAL::backtrack_optimize_mesh_2(
    tr, params::quality_measure(m)
          .quality_threshold(threshold)
          .maximum_number_of_expansions(std::uniform_int_distribution<std::size_t>(0, 25)(rng))
          .vertex_placement(coin(rng) ? MB::Vertex_placement::OPTIMIZED : MB::Vertex_placement::CENTROID)
          .initial_region(region)
          .do_requeue_new_elements(coin(rng) != 0)
          .do_remesh_from_boundary_vertex(coin(rng) != 0)
          .do_expand_when_not_better(coin(rng) != 0)
          .do_retry_other_initial_regions(coin(rng) != 0)
          .number_of_iterations(std::uniform_int_distribution<std::size_t>(1, 3)(rng))
          .visitor(std::ref(vis))
          .statistics(&st));
  mb_test::check_after_2(tr, is_valid_2(tr), before, m, threshold, st);
  MB_CHECK_EQUAL(vis.accepted, st.number_of_regions_remeshed);
  MB_CHECK_EQUAL(vis.refused, st.number_of_regions_refused());
  return std::make_pair(st.number_of_regions_remeshed, st.number_of_ill_shaped_elements - st.number_of_ill_shaped_elements_after);
}

int random_tests(std::size_t count, std::uint64_t first_seed)
{
  std::size_t remeshed = 0, repaired = 0;
  for(std::uint64_t seed = first_seed; seed < first_seed + count; ++seed) {
    std::mt19937_64 rng(seed);
    CGAL::Random rnd(static_cast<unsigned int>(seed));
    const int n = std::uniform_int_distribution<int>(3, 14)(rng);
    const double jitter = std::uniform_real_distribution<double>(0., 0.45)(rng);
    const double scale = std::pow(10., 50 * std::uniform_int_distribution<int>(-4, 4)(rng));
    const double offset = std::uniform_int_distribution<int>(0, 2)(rng) == 0 ? 1e4 * scale : 0.;
    std::vector<Point> pts;
    for(const Point& p : jittered_grid(n, jitter)) pts.push_back(Point(p.x() * scale + offset, p.y() * scale + offset));
    const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
    const bool angle = std::uniform_int_distribution<int>(0, 1)(rng) != 0;
    const double threshold = std::uniform_real_distribution<double>(0.1, 0.7)(rng);
    CGAL::Mesh_backtracking::test::failure_context() =
      "2D random case, seed " + std::to_string(seed) + " (rerun: test_mesh_2 random 1 " + std::to_string(seed) +
      "): kind " + std::to_string(kind) + ", n " + std::to_string(n) + ", scale " + std::to_string(std::log10(scale)) +
      ", measure " + (angle ? "minimum angle" : "radius ratio") + ", threshold " + std::to_string(threshold);
    std::pair<std::size_t, std::size_t> r;
    if(kind == 0) {
      T2 t = mb_test::flipped_delaunay<K>(pts, 0.35, rnd);
      r = angle ? random_run(t, MB::Triangle_minimum_angle(), threshold, rng) : random_run(t, MB::Triangle_radius_ratio(), threshold, rng);
    } else if(kind == 1) {
      T2 t;
      for(const Point& p : pts) t.insert(p);
      if(t.dimension() < 2) continue;
      r = angle ? random_run(t, MB::Triangle_minimum_angle(), threshold, rng) : random_run(t, MB::Triangle_radius_ratio(), threshold, rng);
    } else {
      CT ct;
      for(const Point& p : pts) ct.insert(p);
      if(ct.dimension() < 2) continue;
      // Two columns of the grid as constrained polylines (they never cross: the jitter is below 1/2).
      for(int i : {1, n - 2})
        for(int j = 0; j + 1 < n; ++j) ct.insert_constraint(pts[i * n + j], pts[i * n + j + 1]);
      r = angle ? random_run(ct, MB::Triangle_minimum_angle(), threshold, rng) : random_run(ct, MB::Triangle_radius_ratio(), threshold, rng);
    }
    remeshed += r.first;
    repaired += r.second;
  }
  CGAL::Mesh_backtracking::test::failure_context().clear();
  std::cout << count << " random triangulations checked, " << remeshed << " regions re-meshed, " << repaired
            << " ill triangles repaired" << std::endl;
  MB_CHECK(count < 20 || (remeshed > 0 && repaired > 0));
  return EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
// The cavity engine on small hand-built triangulations, called directly (`Cavity_engine`, its
// region grower and `apply()`), with outcomes derived by hand on each configuration.
// ---------------------------------------------------------------------------------------------

namespace MBI = CGAL::Mesh_backtracking::internal;
typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
typedef CGAL::Constant_property_map<T2::Vertex_handle, bool> T2_no_vertices;

EK::Point_2 exact_point(const Point& p) { return EK::Point_2(p.x(), p.y()); }

// The vertex at `p`, or the null handle.
template <class Tr>
typename Tr::Vertex_handle vertex_at(const Tr& t, const Point& p)
{
  for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
    if(v->point() == p) return v;
  return typename Tr::Vertex_handle();
}

// The vertices of a face, as a sorted triple of points (a key that survives the handles).
template <class F>
std::array<Point, 3> face_key(F f)
{
  std::array<Point, 3> k = {f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()};
  std::sort(k.begin(), k.end());
  return k;
}

std::array<Point, 3> face_key(const Point& a, const Point& b, const Point& c)
{
  std::array<Point, 3> k = {a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

// The cells of the last region grown, as keys.
template <class Grower>
std::set<std::array<Point, 3>> region_keys(const Grower& g)
{
  std::set<std::array<Point, 3>> s;
  for(auto f : g.cells()) s.insert(face_key(f));
  return s;
}

// The boundary edges of the last region grown, directed as the region sees them
// (counter-clockwise): from vertex i + 1 to vertex i + 2 of the face.
template <class Grower>
std::set<std::pair<Point, Point>> boundary_edges(const Grower& g)
{
  std::set<std::pair<Point, Point>> s;
  for(const auto& e : g.boundary())
    s.insert(std::make_pair(e.first->vertex((e.second + 1) % 3)->point(), e.first->vertex((e.second + 2) % 3)->point()));
  return s;
}

// The square [0, 4]^2 with P = (1, 2) and Q = (3, 2) joined by an edge (flipped from the diagonal
// AC, or inserted as a constraint), and R = (2, 2.0625), 1/16 above the middle of PQ, inserted in
// triangle PQC: the cap RPQ (radius ratio 0.0078, an angle of 173 degrees at R) among
//   PAQ, RQC, RCP, PCD, PDA, QAB, QBC (8 faces, 7 vertices).
// Its edge neighbours PAQ, RQC and RCP make with it the parallelogram AQCP, R inside, whose area
// centroid is (2, 2).
const Point cap_A(0, 0), cap_B(4, 0), cap_C(4, 4), cap_D(0, 4), cap_P(1, 2), cap_Q(3, 2), cap_R(2, 2.0625);

template <class Tr>
typename Tr::Face_handle build_cap_square(Tr& t, bool constrain_pq)
{
  for(const Point& p : {cap_A, cap_B, cap_C, cap_D, cap_P, cap_Q}) t.insert(p);
  if constexpr(std::is_same<Tr, CT>::value) {
    if(constrain_pq) t.insert_constraint(vertex_at(t, cap_P), vertex_at(t, cap_Q));
  }
  if(!t.is_edge(vertex_at(t, cap_P), vertex_at(t, cap_Q))) {
    MB_CHECK(!constrain_pq);
    typename Tr::Face_handle f;
    int i;
    MB_CHECK(t.is_edge(vertex_at(t, cap_A), vertex_at(t, cap_C), f, i));
    t.flip(f, i);
  }
  MB_CHECK(t.is_edge(vertex_at(t, cap_P), vertex_at(t, cap_Q)));
  t.insert(cap_R);
  typename Tr::Face_handle cap;
  MB_CHECK(t.is_face(vertex_at(t, cap_R), vertex_at(t, cap_P), vertex_at(t, cap_Q), cap));
  MB_CHECK_EQUAL(t.number_of_faces(), std::size_t(8));
  MB_CHECK_EQUAL(t.number_of_vertices(), std::size_t(7));
  return cap;
}

// The options of the paper (section 2.2): the face and its edge neighbours, the centroid, no
// fan from a boundary vertex, no growth when not better, one initial region, no relocation.
MBI::Cavity_options paper_like_options(double threshold)
{
  MBI::Cavity_options o;
  o.threshold = threshold;
  o.maximum_number_of_expansions = 10;
  o.initial_region = MB::Initial_region::FACET_NEIGHBORS;
  o.vertex_placement = MB::Vertex_placement::CENTROID;
  o.remesh_from_boundary_vertex = o.expand_when_not_better = o.retry_other_initial_regions = false;
  o.relocate_vertices = false;
  return o;
}

// The defaults of the entry point, without relocation unless asked.
MBI::Cavity_options default_options(double threshold, bool relocate)
{
  MBI::Cavity_options o;
  o.threshold = threshold;
  o.maximum_number_of_expansions = MB::Default_settings::maximum_number_of_expansions_triangles;
  o.relocate_vertices = relocate;
  return o;
}

// Applies the accepted region of `g`; returns the new faces (checked against the engine's
// quality and the region's worst new quality).
template <class Engine, class Grower>
std::vector<typename Engine::Element> apply_region(Engine& engine, Grower& g, MB::Region_info& info)
{
  std::vector<typename Engine::Element> created;
  std::size_t removed = 0;
  double worst = (std::numeric_limits<double>::max)();
  const std::size_t expected_removed = g.cells().size();
  engine.apply(g, info, [&](typename Engine::Element) { ++removed; },
               [&](typename Engine::Element f, double q) {
                 created.push_back(f);
                 MB_CHECK_EQUAL(q, engine.quality(f));
                 worst = (std::min)(worst, q);
               });
  MB_CHECK_EQUAL(removed, expected_removed);
  MB_CHECK(!created.empty());
  // The worst new quality the decision saw is the worst of the faces made.
  MB_CHECK_EQUAL(worst, info.worst_new_quality);
  MB_CHECK(info.worst_new_quality > info.worst_old_quality);
  return created;
}

// The cap's region with the paper's options: the parallelogram AQCP, re-meshed from its area
// centroid (2, 2): R removed, one vertex at (2, 2), 4 faces for 4 (the star of the 4 boundary
// edges), the area, the hull and the validity kept, the worst quality raised from the cap's.
void engine_2_centroid()
{
  MB::test::failure_context() = "engine 2D: the cap's region, the paper's options";
  T2 t;
  const T2::Face_handle cap = build_cap_square(t, false);
  typedef MBI::Triangulation_2_adaptor<T2, T2_no_vertices> Adaptor;
  typedef MBI::Cavity_engine<Adaptor, MB::Triangle_radius_ratio> Engine;
  Adaptor adaptor(t, T2_no_vertices(false), false);
  Engine engine(adaptor, MB::Triangle_radius_ratio(), paper_like_options(0.1));
  const mb_test::Triangulation_2_snapshot<T2, MB::Triangle_radius_ratio> before(t, MB::Triangle_radius_ratio(), 0.1);
  MB_CHECK(before.worst == engine.quality(cap) && before.worst < 0.01); // the cap is the worst face

  Engine::Region_grower g = engine.make_grower();
  MB::Region_info info;
  const std::pair<bool, MB::Refusal_reason> res = g.grow(cap, info);
  MB_CHECK(res.first);
  MB_CHECK(g.cells().front() == cap);
  const std::set<std::array<Point, 3>> expected_region = {
    face_key(cap_R, cap_P, cap_Q), face_key(cap_P, cap_A, cap_Q), face_key(cap_R, cap_Q, cap_C),
    face_key(cap_R, cap_C, cap_P)};
  MB_CHECK(region_keys(g) == expected_region);
  MB_CHECK_EQUAL(g.cells().size(), std::size_t(4));
  const std::set<std::pair<Point, Point>> expected_boundary = {
    {cap_A, cap_Q}, {cap_Q, cap_C}, {cap_C, cap_P}, {cap_P, cap_A}};
  MB_CHECK(boundary_edges(g) == expected_boundary);
  MB_CHECK_EQUAL(info.size, std::size_t(4));
  MB_CHECK_EQUAL(info.expansions, std::size_t(0));
  MB_CHECK_EQUAL(info.worst_old_quality, engine.quality(cap));
  // A disk: one boundary cycle of 4 edges, R its only interior vertex; the faces of its star pair up.
  Adaptor::Topology disk;
  MB_CHECK(adaptor.check_topology(g.cells(), g.boundary(), disk) == MBI::Cavity_topology::BALL);
  MB_CHECK_EQUAL(disk.cycle.size(), std::size_t(4));
  MB_CHECK(disk.interior.size() == 1 && disk.interior.front()->point() == cap_R);
  std::vector<MBI::Face_key<2>> keys;
  MB_CHECK(MBI::star_faces_pair_up(adaptor, g.boundary(), T2::Vertex_handle(), keys));
  MB_CHECK(MBI::star_faces_pair_up(adaptor, g.boundary(), vertex_at(t, cap_P), keys));
  // Not a disk: PAQ and RCP, which share only P (the boundary passes twice through P: pinched,
  // REPAIRABLE), and the boundary without one of its edges (the faces of a star do not pair up).
  {
    std::vector<T2::Face_handle> pinched;
    for(T2::Face_handle f : g.cells())
      if(face_key(f) == face_key(cap_P, cap_A, cap_Q) || face_key(f) == face_key(cap_R, cap_C, cap_P)) pinched.push_back(f);
    MB_CHECK_EQUAL(pinched.size(), std::size_t(2));
    std::vector<std::pair<T2::Face_handle, int>> b;
    for(T2::Face_handle f : pinched)
      for(int i = 0; i < 3; ++i)
        if(std::find(pinched.begin(), pinched.end(), f->neighbor(i)) == pinched.end()) b.emplace_back(f, i);
    MB_CHECK(adaptor.check_topology(pinched, b, disk) == MBI::Cavity_topology::REPAIRABLE);
    MB_CHECK(disk.pinched.size() == 1 && disk.pinched.front()->point() == cap_P);
    std::vector<std::pair<T2::Face_handle, int>> open(g.boundary().begin() + 1, g.boundary().end());
    MB_CHECK(!MBI::star_faces_pair_up(adaptor, open, T2::Vertex_handle(), keys));
  }
  // Every region the grower read is in `cells_read()`: here the one region.
  for(T2::Face_handle f : g.cells())
    MB_CHECK(std::find(g.cells_read().begin(), g.cells_read().end(), f) != g.cells_read().end());
  // The area centroid of the region, exactly: (2, 2).
  EK::FT area = 0, cx = 0, cy = 0;
  for(T2::Face_handle f : g.cells()) {
    const EK::Point_2 a = exact_point(f->vertex(0)->point()), b = exact_point(f->vertex(1)->point()),
                      c = exact_point(f->vertex(2)->point());
    const EK::FT ar = CGAL::area(a, b, c);
    area += ar;
    cx += ar * (a.x() + b.x() + c.x()) / 3;
    cy += ar * (a.y() + b.y() + c.y()) / 3;
  }
  MB_CHECK(cx / area == 2 && cy / area == 2);

  const std::vector<T2::Face_handle> created = apply_region(engine, g, info);
  MB_CHECK_EQUAL(created.size(), std::size_t(4));
  MB_CHECK_EQUAL(engine.number_of_vertices_created(), std::size_t(1));
  MB_CHECK_EQUAL(engine.number_of_vertices_removed(), std::size_t(1));
  MB_CHECK_EQUAL(engine.number_of_elements_deleted(), std::size_t(4));
  MB_CHECK_EQUAL(engine.number_of_elements_created(), std::size_t(4));
  MB_CHECK_EQUAL(t.number_of_vertices(), std::size_t(7));
  MB_CHECK_EQUAL(t.number_of_faces(), std::size_t(8));
  MB_CHECK(vertex_at(t, cap_R) == T2::Vertex_handle());
  // The new vertex: the one vertex that is not an input point; at the centroid (up to the
  // rounding of the centroid's computation in double).
  T2::Vertex_handle x;
  for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) {
    const Point& p = v->point();
    if(p != cap_A && p != cap_B && p != cap_C && p != cap_D && p != cap_P && p != cap_Q) {
      MB_CHECK(x == T2::Vertex_handle());
      x = v;
    }
  }
  MB_CHECK(x != T2::Vertex_handle());
  MB_CHECK_CLOSE(x->point().x(), 2., 1e-14);
  MB_CHECK_CLOSE(x->point().y(), 2., 1e-14);
  // Every boundary edge strictly visible from it (exact), and each new face is the star of one.
  for(const auto& e : expected_boundary)
    MB_CHECK(CGAL::orientation(exact_point(e.first), exact_point(e.second), exact_point(x->point())) == CGAL::LEFT_TURN);
  for(T2::Face_handle f : created) {
    MB_CHECK(f->has_vertex(x));
    const int i = f->index(x);
    MB_CHECK(expected_boundary.count(std::make_pair(f->vertex((i + 1) % 3)->point(), f->vertex((i + 2) % 3)->point())) == 1);
  }
  mb_test::check_triangulation_2(t, t.is_valid());
  const mb_test::Triangulation_2_snapshot<T2, MB::Triangle_radius_ratio> after(t, MB::Triangle_radius_ratio(), 0.1);
  MB_CHECK(after.area == before.area && after.area == 16);
  MB_CHECK(after.hull_edges == before.hull_edges);
  MB_CHECK_MSG(after.worst > before.worst, before.worst << " -> " << after.worst);
  std::cout << "engine 2D, centroid: the cap's region (4 faces) re-meshed from (" << x->point() << "), worst "
            << before.worst << " -> " << after.worst << std::endl;
}

// The same region with the defaults (optimized point, fans from boundary vertices), without
// relocation: no star of a point inside the parallelogram AQCP beats the fan from P (or Q), the
// two triangles PAQ and PQC (radius ratio 0.506 each): a new triangle on AQ or on CP has a height
// of at most the width of the parallelogram, 1.1, split between the two. R is removed and no
// vertex is made: 6 faces, 6 vertices.
void engine_2_fan()
{
  MB::test::failure_context() = "engine 2D: the cap's region, the defaults";
  T2 t;
  const T2::Face_handle cap = build_cap_square(t, false);
  typedef MBI::Triangulation_2_adaptor<T2, T2_no_vertices> Adaptor;
  typedef MBI::Cavity_engine<Adaptor, MB::Triangle_radius_ratio> Engine;
  Adaptor adaptor(t, T2_no_vertices(false), false);
  Engine engine(adaptor, MB::Triangle_radius_ratio(), default_options(0.1, false));
  const mb_test::Triangulation_2_snapshot<T2, MB::Triangle_radius_ratio> before(t, MB::Triangle_radius_ratio(), 0.1);
  Engine::Region_grower g = engine.make_grower();
  MB::Region_info info;
  MB_CHECK(g.grow(cap, info).first);
  MB_CHECK_EQUAL(g.cells().size(), std::size_t(4));
  const std::vector<T2::Face_handle> created = apply_region(engine, g, info);
  MB_CHECK_EQUAL(created.size(), std::size_t(2));
  MB_CHECK_EQUAL(engine.number_of_vertices_created(), std::size_t(0));
  MB_CHECK_EQUAL(engine.number_of_regions_without_new_vertex(), std::size_t(1));
  MB_CHECK_EQUAL(t.number_of_vertices(), std::size_t(6));
  MB_CHECK_EQUAL(t.number_of_faces(), std::size_t(6));
  MB_CHECK(vertex_at(t, cap_R) == T2::Vertex_handle());
  MB_CHECK(t.is_face(vertex_at(t, cap_P), vertex_at(t, cap_A), vertex_at(t, cap_Q)));
  MB_CHECK(t.is_face(vertex_at(t, cap_P), vertex_at(t, cap_Q), vertex_at(t, cap_C)));
  mb_test::check_triangulation_2(t, t.is_valid());
  const mb_test::Triangulation_2_snapshot<T2, MB::Triangle_radius_ratio> after(t, MB::Triangle_radius_ratio(), 0.1);
  MB_CHECK(after.area == before.area);
  MB_CHECK_MSG(after.worst > before.worst, before.worst << " -> " << after.worst);
  MB_CHECK_CLOSE(info.worst_new_quality, MB::Triangle_radius_ratio()(cap_P, cap_A, cap_Q), 1e-15);
  std::cout << "engine 2D, defaults: the cap's region replaced by the fan PAQ, PQC, worst " << before.worst << " -> "
            << after.worst << std::endl;
}

// PQ a constrained edge (Constrained_triangulation_2): the cap's region may not cross it. It is
// the triangle PQC with R inside (RPQ, RQC, RCP; PAQ is behind the constraint), whose best
// re-meshing is the triangle PQC itself (the fan from P). The constrained edge is still there.
void engine_2_constrained_edge()
{
  MB::test::failure_context() = "engine 2D: a constrained edge along the cap";
  CT t;
  const CT::Face_handle cap = build_cap_square(t, true);
  typedef CGAL::Constant_property_map<CT::Vertex_handle, bool> No_vertices;
  typedef MBI::Triangulation_2_adaptor<CT, No_vertices> Adaptor;
  typedef MBI::Cavity_engine<Adaptor, MB::Triangle_radius_ratio> Engine;
  Adaptor adaptor(t, No_vertices(false), false);
  Engine engine(adaptor, MB::Triangle_radius_ratio(), default_options(0.1, false));
  const mb_test::Triangulation_2_snapshot<CT, MB::Triangle_radius_ratio> before(t, MB::Triangle_radius_ratio(), 0.1);
  MB_CHECK_EQUAL(before.constrained_edges.size(), std::size_t(1));
  Engine::Region_grower g = engine.make_grower();
  MB::Region_info info;
  MB_CHECK(g.grow(cap, info).first);
  const std::set<std::array<Point, 3>> expected_region = {
    face_key(cap_R, cap_P, cap_Q), face_key(cap_R, cap_Q, cap_C), face_key(cap_R, cap_C, cap_P)};
  MB_CHECK(region_keys(g) == expected_region);
  const std::set<std::pair<Point, Point>> expected_boundary = {{cap_P, cap_Q}, {cap_Q, cap_C}, {cap_C, cap_P}};
  MB_CHECK(boundary_edges(g) == expected_boundary);
  const std::vector<CT::Face_handle> created = apply_region(engine, g, info);
  MB_CHECK_EQUAL(created.size(), std::size_t(1));
  MB_CHECK_EQUAL(t.number_of_vertices(), std::size_t(6));
  MB_CHECK_EQUAL(t.number_of_faces(), std::size_t(6));
  CT::Face_handle f;
  int i;
  MB_CHECK(t.is_edge(vertex_at(t, cap_P), vertex_at(t, cap_Q), f, i));
  MB_CHECK(f->is_constrained(i));
  MB_CHECK(t.is_face(vertex_at(t, cap_P), vertex_at(t, cap_Q), vertex_at(t, cap_C)));
  MB_CHECK(t.is_face(vertex_at(t, cap_P), vertex_at(t, cap_A), vertex_at(t, cap_Q)));
  mb_test::check_triangulation_2(t, t.is_valid());
  const mb_test::Triangulation_2_snapshot<CT, MB::Triangle_radius_ratio> after(t, MB::Triangle_radius_ratio(), 0.1);
  MB_CHECK(after.constrained_edges == before.constrained_edges);
  MB_CHECK(after.area == before.area);
  MB_CHECK(after.worst > before.worst);
  std::cout << "engine 2D, constrained edge PQ: the region stops at it and is replaced by PQC" << std::endl;
}

// A region walled in by constraints: the pentagon P(-2, 0), Q(2, 0), X2(3, 2), U(0, 3), X1(-3, 2)
// (its convex hull) with R = (0, 0.1) joined to every corner, the edges RX1, RU and RX2
// constrained. The cap RPQ with its neighbours RQX2 and RX1P is a V whose area centroid,
// (0, 0.67), is above R and sees neither X2R nor RX1; the faces behind them are behind
// constraints, and the other faces around are outside the hull: the region is refused,
// BLOCKED_BY_CONSTRAINTS, whatever the retries, and nothing changes.
void engine_2_blocked()
{
  const Point p(-2, 0), q(2, 0), x2(3, 2), u(0, 3), x1(-3, 2), r(0, 0.1);
  for(int retry = 0; retry < 2; ++retry) {
    MB::test::failure_context() = std::string("engine 2D: a region walled in by constraints, ") +
                                  (retry ? "the defaults" : "one initial region, no relocation");
    CT t;
    for(const Point& a : {p, q, x2, u, x1, r}) t.insert(a);
    for(const Point& a : {u, x1, x2}) t.insert_constraint(vertex_at(t, r), vertex_at(t, a));
    const CT::Vertex_handle vr = vertex_at(t, r);
    MB_CHECK_EQUAL(t.number_of_faces(), std::size_t(5));
    CT::Face_handle cap;
    MB_CHECK(t.is_face(vr, vertex_at(t, p), vertex_at(t, q), cap));
    for(const auto& e : {std::make_pair(q, x2), std::make_pair(x2, u), std::make_pair(u, x1), std::make_pair(x1, p)})
      MB_CHECK(t.is_face(vr, vertex_at(t, e.first), vertex_at(t, e.second)));
    typedef CGAL::Constant_property_map<CT::Vertex_handle, bool> No_vertices;
    typedef MBI::Triangulation_2_adaptor<CT, No_vertices> Adaptor;
    typedef MBI::Cavity_engine<Adaptor, MB::Triangle_radius_ratio> Engine;
    Adaptor adaptor(t, No_vertices(false), false);
    MBI::Cavity_options o = default_options(0.3, retry != 0);
    o.retry_other_initial_regions = retry != 0;
    Engine engine(adaptor, MB::Triangle_radius_ratio(), o);
    const std::string faces_before = mb_test::dump_faces(t);
    Engine::Region_grower g = engine.make_grower();
    MB::Region_info info;
    const std::pair<bool, MB::Refusal_reason> res = g.grow(cap, info);
    MB_CHECK(!res.first);
    MB_CHECK_MSG(res.second == MB::Refusal_reason::BLOCKED_BY_CONSTRAINTS, MB::to_string(res.second));
    if(!retry) {
      const std::set<std::array<Point, 3>> expected_region = {face_key(r, p, q), face_key(r, q, x2), face_key(r, x1, p)};
      MB_CHECK(region_keys(g) == expected_region);
    }
    MB_CHECK(mb_test::dump_faces(t) == faces_before);
  }
  std::cout << "engine 2D: a region walled in by constraints refused (BLOCKED_BY_CONSTRAINTS)" << std::endl;
}

// Relocation: the square [0, 4]^2 with V = (0.2, 2) joined to its corners (VAB, VBC, VCD, VDA):
// V is 0.2 from the hull edge DA, the cap VDA has a radius ratio of 0.02. The star of V is
// re-meshed from a better point of its kernel (the square): the vertex count stays 5, V's point is
// gone, the new point is strictly inside the square. With V in `vertex_is_constrained`, V may not
// move nor disappear: every region of VDA is refused (the square less VBC, the largest one that
// keeps V, is not star-shaped from its centroid and cannot grow) and nothing changes.
void engine_2_relocation()
{
  const Point a(0, 0), b(4, 0), c(4, 4), d(0, 4), v(0.2, 2);
  for(int pinned = 0; pinned < 2; ++pinned) {
    MB::test::failure_context() = std::string("engine 2D: relocation of a vertex") + (pinned ? ", pinned" : "");
    T2 t;
    for(const Point& x : {a, b, c, d, v}) t.insert(x);
    T2::Face_handle f;
    int i;
    if(!t.is_face(vertex_at(t, v), vertex_at(t, a), vertex_at(t, b))) {
      MB_CHECK(t.is_edge(vertex_at(t, a), vertex_at(t, c), f, i));
      t.flip(f, i);
    }
    const T2::Vertex_handle vv = vertex_at(t, v);
    T2::Face_handle seed;
    MB_CHECK(t.is_face(vv, vertex_at(t, d), vertex_at(t, a), seed));
    MB_CHECK(t.is_face(vv, vertex_at(t, a), vertex_at(t, b)) && t.is_face(vv, vertex_at(t, b), vertex_at(t, c)) &&
             t.is_face(vv, vertex_at(t, c), vertex_at(t, d)));
    auto is_pinned = [vv, pinned](T2::Vertex_handle w) { return pinned != 0 && w == vv; };
    auto map = boost::make_function_property_map<T2::Vertex_handle>(is_pinned);
    typedef MBI::Triangulation_2_adaptor<T2, decltype(map)> Adaptor;
    typedef MBI::Cavity_engine<Adaptor, MB::Triangle_radius_ratio> Engine;
    Adaptor adaptor(t, map, pinned != 0);
    MBI::Cavity_options o = default_options(0.1, true);
    o.remesh_from_boundary_vertex = false; // the fan ABC, ACD would remove V
    Engine engine(adaptor, MB::Triangle_radius_ratio(), o);
    const mb_test::Triangulation_2_snapshot<T2, MB::Triangle_radius_ratio> before(t, MB::Triangle_radius_ratio(), 0.1);
    const std::string faces_before = mb_test::dump_faces(t);
    Engine::Region_grower g = engine.make_grower();
    MB::Region_info info;
    const std::pair<bool, MB::Refusal_reason> res = g.grow(seed, info);
    if(pinned) {
      MB_CHECK(!res.first);
      MB_CHECK(mb_test::dump_faces(t) == faces_before);
      // With one initial region: the square less VBC, blocked by the vertex.
      o.retry_other_initial_regions = false;
      Engine one(adaptor, MB::Triangle_radius_ratio(), o);
      Engine::Region_grower g1 = one.make_grower();
      const std::pair<bool, MB::Refusal_reason> r1 = g1.grow(seed, info);
      MB_CHECK(!r1.first);
      MB_CHECK_MSG(r1.second == MB::Refusal_reason::BLOCKED_BY_CONSTRAINTS, MB::to_string(r1.second));
      const std::set<std::array<Point, 3>> expected_region = {face_key(v, d, a), face_key(v, a, b), face_key(v, c, d)};
      MB_CHECK(region_keys(g1) == expected_region);
      MB_CHECK(vertex_at(t, v) == vv);
      continue;
    }
    MB_CHECK(res.first);
    const std::set<std::array<Point, 3>> star = {face_key(v, a, b), face_key(v, b, c), face_key(v, c, d), face_key(v, d, a)};
    MB_CHECK(region_keys(g) == star);
    const std::set<std::pair<Point, Point>> square = {{a, b}, {b, c}, {c, d}, {d, a}};
    MB_CHECK(boundary_edges(g) == square);
    const std::vector<T2::Face_handle> created = apply_region(engine, g, info);
    MB_CHECK_EQUAL(created.size(), std::size_t(4));
    MB_CHECK_EQUAL(engine.number_of_relocations(), std::size_t(1));
    MB_CHECK_EQUAL(t.number_of_vertices(), std::size_t(5));
    MB_CHECK_EQUAL(t.number_of_faces(), std::size_t(4));
    MB_CHECK(vertex_at(t, v) == T2::Vertex_handle());
    T2::Vertex_handle x;
    for(auto w = t.finite_vertices_begin(); w != t.finite_vertices_end(); ++w)
      if(w->point() != a && w->point() != b && w->point() != c && w->point() != d) x = w;
    MB_CHECK(x != T2::Vertex_handle());
    for(const auto& e : square)
      MB_CHECK(CGAL::orientation(exact_point(e.first), exact_point(e.second), exact_point(x->point())) == CGAL::LEFT_TURN);
    mb_test::check_triangulation_2(t, t.is_valid());
    const mb_test::Triangulation_2_snapshot<T2, MB::Triangle_radius_ratio> after(t, MB::Triangle_radius_ratio(), 0.1);
    MB_CHECK(after.area == before.area);
    MB_CHECK_MSG(after.worst > before.worst, before.worst << " -> " << after.worst);
    std::cout << "engine 2D, relocation: V moved from (" << v << ") to (" << x->point() << "), worst " << before.worst
              << " -> " << after.worst << std::endl;
  }
  std::cout << "engine 2D: a pinned vertex is neither moved nor removed" << std::endl;
}

void engine_tests_2()
{
  engine_2_centroid();
  engine_2_fan();
  engine_2_constrained_edge();
  engine_2_blocked();
  engine_2_relocation();
  MB::test::failure_context().clear();
}

int main(int argc, char** argv)
{
  if(argc > 1 && std::string(argv[1]) == "random")
    return random_tests(argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 200,
                        argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1);
  std::cout << "seed " << CGAL::get_default_random().get_seed() << std::endl;
  const double thr = MB::default_triangle_quality_threshold();
  {
    CDT cdt = polygon_with_holes();
    run_and_check(cdt, MB::Triangle_radius_ratio(), thr, params::default_values(), "Mesh_2, polygon with holes (defaults)");
    run_and_check(cdt, MB::Triangle_radius_ratio(), 0.6,
                  params::quality_threshold(0.6).number_of_iterations(3)
                    .vertex_placement(MB::Vertex_placement::OPTIMIZED).do_remesh_from_boundary_vertex(true)
                    .do_requeue_new_elements(true),
                  "Mesh_2, polygon with holes (0.6, optimized)");
    chaining_compiles(cdt);
    mb_test::check_triangulation_2(cdt, is_valid_2(cdt));
  }
  {
    CDT cdt = polygon_with_polyline();
    run_and_check(cdt, MB::Triangle_radius_ratio(), thr, params::default_values(), "Mesh_2, polygon with polyline (defaults)");
    run_and_check(cdt, MB::Triangle_minimum_angle(), 0.6,
                  params::quality_measure(MB::Triangle_minimum_angle()).quality_threshold(0.6)
                    .initial_region(MB::Initial_region::FACET_NEIGHBORS).number_of_iterations(2),
                  "Mesh_2, polygon with polyline (min angle 36 deg, edge neighbours)");
  }
  {
    // Jittered grid into a plain (non-Delaunay) triangulation: fans of needles and caps.
    T2 t;
    for(const Point& p : jittered_grid(30, 0.3)) t.insert(p);
    MB::Backtracking_statistics st =
      run_and_check(t, MB::Triangle_radius_ratio(), thr, params::default_values(), "jittered grid, Triangulation_2 (defaults)");
    MB_CHECK(st.number_of_ill_shaped_elements > 0);
    MB_CHECK(st.number_of_regions_remeshed > 0);
    MB_CHECK(st.number_of_ill_shaped_elements_after < st.number_of_ill_shaped_elements);
    run_and_check(t, MB::Triangle_radius_ratio(), thr,
                  params::number_of_iterations(5).vertex_placement(MB::Vertex_placement::OPTIMIZED)
                    .do_remesh_from_boundary_vertex(true),
                  "jittered grid, Triangulation_2 (5 passes, optimized, fans)");
  }
  {
    // A Delaunay triangulation of jittered grid points with a third of its edges flipped to worse
    // triangles: bad triangles spread among good ones.
    T2 t = mb_test::flipped_delaunay<K>(jittered_grid(30, 0.3), 0.35, CGAL::get_default_random());
    MB::Backtracking_statistics st =
      run_and_check(t, MB::Triangle_radius_ratio(), thr, params::default_values(), "flipped Delaunay grid (defaults)");
    MB_CHECK(st.number_of_ill_shaped_elements > 0);
    MB_CHECK(2 * st.number_of_ill_shaped_elements_after <= st.number_of_ill_shaped_elements);
    T2 t2 = mb_test::flipped_delaunay<K>(jittered_grid(30, 0.3), 0.35, CGAL::get_default_random());
    run_and_check(t2, MB::Triangle_radius_ratio(), thr, MB::parameters::triangle_paper_settings(),
                  "flipped Delaunay grid (the paper's settings)");
  }
  {
    // Constraint flags without a domain mark, not Delaunay: every finite face is in the domain.
    CT ct;
    for(const Point& p : jittered_grid(20, 0.3)) ct.insert(p);
    ct.insert_constraint(Point(2.5, 2.5), Point(16.5, 9.5));
    ct.insert_constraint(Point(16.5, 9.5), Point(4.5, 16.5));
    MB::Backtracking_statistics st =
      run_and_check(ct, MB::Triangle_radius_ratio(), thr, params::number_of_iterations(3),
                    "jittered grid with constraints, Constrained_triangulation_2");
    MB_CHECK(st.number_of_regions_remeshed > 0);
  }
  {
    // Every region refused: identical output.
    T2 t;
    for(const Point& p : jittered_grid(12, 0.3)) t.insert(p);
    const std::string before = mb_test::dump_faces(t);
    MB::Backtracking_statistics st;
    CGAL::backtrack_optimize_mesh_2(t, params::quality_measure(Constant_measure()).quality_threshold(0.5).statistics(&st));
    MB_CHECK(st.number_of_regions_tried > 0);
    MB_CHECK(st.number_of_regions_remeshed == 0);
    MB_CHECK(st.number_of_regions_refused() == st.number_of_regions_tried);
    MB_CHECK_MSG(mb_test::dump_faces(t) == before, "a run with every region refused changed the triangulation");
  }
  {
    // A visitor that stops after k regions leaves a valid triangulation; the time limit too.
    T2 t;
    for(const Point& p : jittered_grid(15, 0.3)) t.insert(p);
    Stopping_visitor vis(5);
    mb_test::Triangulation_2_snapshot<T2, MB::Triangle_radius_ratio> before(t, MB::Triangle_radius_ratio(), thr);
    MB::Backtracking_statistics st;
    const auto code = CGAL::backtrack_optimize_mesh_2(t, params::visitor(std::ref(vis)).statistics(&st));
    MB_CHECK(code == CGAL::TIME_LIMIT_REACHED);
    MB_CHECK(vis.attempted == 5);
    MB_CHECK(st.number_of_regions_tried == 4);
    MB_CHECK(vis.accepted + vis.refused == 4);
    mb_test::check_after_2(t, is_valid_2(t), before, MB::Triangle_radius_ratio(), thr, st, false);
    const auto code2 = CGAL::backtrack_optimize_mesh_2(t, params::maximum_running_time(1e-9));
    MB_CHECK(code2 == CGAL::TIME_LIMIT_REACHED || code2 == CGAL::BOUND_REACHED);
    mb_test::check_triangulation_2(t, is_valid_2(t));
  }
  {
    // Lower dimensions are left alone.
    T2 t;
    t.insert(Point(0, 0));
    t.insert(Point(1, 0));
    MB::Backtracking_statistics st;
    MB_CHECK(CGAL::backtrack_optimize_mesh_2(t, params::statistics(&st)) == CGAL::BOUND_REACHED);
    MB_CHECK(t.number_of_vertices() == 2);
  }
#ifdef CGAL_LINKED_WITH_TBB
  {
    // The parallel mode: the invariants, and the same triangulation on one thread as on all.
    T2 all = mb_test::flipped_delaunay<K>(jittered_grid(30, 0.3), 0.35, CGAL::get_default_random());
    T2 one = all;
    const MB::Backtracking_statistics st =
      run_and_check<CGAL::Parallel_tag>(all, MB::Triangle_radius_ratio(), thr, params::default_values(),
                                        "flipped Delaunay grid (parallel)");
    MB_CHECK(2 * st.number_of_ill_shaped_elements_after <= st.number_of_ill_shaped_elements);
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      run_and_check<CGAL::Parallel_tag>(one, MB::Triangle_radius_ratio(), thr, params::default_values(),
                                        "flipped Delaunay grid (parallel, one thread)");
    }
    MB_CHECK_MSG(mb_test::dump_faces(all) == mb_test::dump_faces(one),
                 "the parallel mode gave another triangulation on one thread than on all");
  }
#else
  std::cout << "parallel mode not tested: built without TBB" << std::endl;
#endif
  grid_degeneracies();
  pinned_vertices();
  engine_tests_2();
  std::cout << "done" << std::endl;
  return EXIT_SUCCESS;
}
