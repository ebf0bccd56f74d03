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

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <list>
#include <random>
#include <string>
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
  std::cout << "done" << std::endl;
  return EXIT_SUCCESS;
}
