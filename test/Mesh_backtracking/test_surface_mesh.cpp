// Back-tracking on triangle surface meshes, on CGAL's data (Debian's libcgal-demo): a smooth
// closed surface (elephant), a CAD surface with sharp edges passed as constraints (fandisk), a
// surface with borders (elephant with holes), surfaces full of bad triangles (cow, man) and a
// planar jittered grid triangulation. Checks validity, Euler characteristic and borders, kept
// edges (borders, constraints, patch boundaries), unmoved vertices, the one-sided Hausdorff distance
// to the input, self-intersections, worst quality, ill count, the area of the planar mesh, the
// statistics; a run where every region must be refused (identical output), patches, constrained
// vertices, and a Polyhedron_3.
//
// Without arguments it runs the test (`test_surface_mesh small`: on fewer and smaller inputs, for
// the sanitizer build); `test_surface_mesh file.off [threshold [sharp_angle]]`
// prints the before/after figures of one file with the default options (sharp edges detected at
// `sharp_angle` degrees and constrained, if given and positive), with the same checks, the
// Hausdorff distance against the documented bound only.
#include "surface_mesh_invariants.h"
#include "triangle_makers.h"
#include "test_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Bbox_3.h>

#include <CGAL/backtrack_optimize_surface_mesh.h>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> SM;
typedef CGAL::Polyhedron_3<K> Polyhedron;

namespace MB = CGAL::Mesh_backtracking;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace params = CGAL::Mesh_backtracking::parameters;

template <class TM>
bool read_mesh(const std::string& name, TM& tm)
{
  const std::string path = name.find('/') == std::string::npos ? mb_test::surface_data_dir() + "/meshes/" + name : name;
  if(!PMP::IO::read_polygon_mesh(path, tm) || CGAL::is_empty(tm) || !CGAL::is_triangle_mesh(tm)) {
    std::cerr << "cannot read the triangle mesh " << path << std::endl;
    return false;
  }
  return true;
}

template <class TM>
double bbox_diagonal(const TM& tm)
{
  const CGAL::Bbox_3 b = PMP::bbox(tm);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
}

template <class TM>
double mean_edge_length(const TM& tm)
{
  double s = 0, n = 0;
  for(auto e : edges(tm)) {
    s += std::sqrt(CGAL::to_double(PMP::squared_edge_length(e, tm)));
    n += 1;
  }
  return s / n;
}

struct Result
{
  MB::Backtracking_statistics st;
  std::size_t below_01_before = 0, below_01_after = 0;
  double hausdorff = 0.;
};

// The Hausdorff bound of the test on its own inputs, besides the documented one (a fifth of the
// longest new edge, always checked): half the mean edge length of the input. Measured: below 0.4
// (man.off), half a percent of the bounding-box diagonal.
const double hausdorff_fraction_of_edge = 0.5;

// The sanitizer build's runs (`test_surface_mesh small`) sample the Hausdorff distance at 100,000
// points instead of 400,000 (several per triangle still).
bool small_inputs = false;

template <class ConcurrencyTag = CGAL::Sequential_tag, class TM, class Measure, class EdgeMap, class PatchMap, class NP>
Result run_and_check(TM& tm, const char* name, const Measure& m, double threshold, const EdgeMap& ecm,
                     const PatchMap& fpm, const NP& np, mb_test::Surface_check_options opt = mb_test::Surface_check_options())
{
  const TM input = tm;
  mb_test::Surface_snapshot<TM, Measure> before(tm, m, threshold, ecm, fpm, opt.check_self_intersections);
  if(opt.hausdorff_bound == 0.) opt.hausdorff_bound = hausdorff_fraction_of_edge * mean_edge_length(tm);
  if(opt.hausdorff_bound < 0.) opt.hausdorff_bound = 0.; // only the documented bound
  if(small_inputs) opt.hausdorff_samples = 1e5;
  Result res;
  CGAL::Real_timer timer;
  timer.start();
  const CGAL::Mesh_optimization_return_code code = CGAL::backtrack_optimize_surface_mesh<ConcurrencyTag>(
    tm, params::extend(np).statistics(&res.st).edge_is_constrained_map(ecm).face_patch_map(fpm));
  timer.stop();
  const auto after = mb_test::check_after_surface(tm, input, before, m, threshold, ecm, fpm, res.st, opt, &res.hausdorff);
  MB_CHECK(code == CGAL::BOUND_REACHED || code == CGAL::CANT_IMPROVE_ANYMORE || code == CGAL::MAX_ITERATION_NUMBER_REACHED);
  MB_CHECK((code == CGAL::BOUND_REACHED) == (res.st.number_of_ill_shaped_elements_after == 0));
  res.below_01_before = before.below_01;
  res.below_01_after = after.below_01;
  std::cout << name << "\n  before: " << before.figures() << "\n  after:  " << after.figures() << "\n  ill "
            << res.st.number_of_ill_shaped_elements << " -> " << res.st.number_of_ill_shaped_elements_after
            << ", worst " << res.st.worst_quality_before << " -> " << res.st.worst_quality_after << ", regions "
            << res.st.number_of_regions_tried << " tried / " << res.st.number_of_regions_remeshed
            << " re-meshed (refused: step cap " << res.st.number_of_regions_refused_step_cap << ", constraints "
            << res.st.number_of_regions_refused_constraints << ", not a disk " << res.st.number_of_regions_refused_not_a_ball
            << ", not better " << res.st.number_of_regions_refused_not_better << "), Hausdorff " << res.hausdorff
            << " (" << res.hausdorff / bbox_diagonal(input) << " of the diagonal, " << res.hausdorff / mean_edge_length(input)
            << " of the mean edge), " << timer.time() << " s" << std::endl;
  return res;
}

template <class TM>
typename boost::property_map<TM, CGAL::dynamic_edge_property_t<bool>>::type sharp_edges(TM& tm, double angle)
{
  auto ecm = get(CGAL::dynamic_edge_property_t<bool>(), tm);
  for(auto e : edges(tm)) put(ecm, e, false);
  if(angle > 0) PMP::detect_sharp_edges(tm, angle, ecm);
  return ecm;
}

template <class TM>
typename boost::property_map<TM, CGAL::dynamic_face_property_t<int>>::type single_patch(TM& tm)
{
  auto fpm = get(CGAL::dynamic_face_property_t<int>(), tm);
  for(auto f : faces(tm)) put(fpm, f, 0);
  return fpm;
}

// Runs the defaults on one file and checks that they repair at least half of the triangles under
// radius ratio 0.1.
template <class TM>
Result run_file(const std::string& file, double threshold, double sharp_angle, bool require_repair,
                bool mean_edge_bound = true)
{
  TM tm;
  MB_CHECK(read_mesh(file, tm));
  auto ecm = sharp_edges(tm, sharp_angle);
  auto fpm = single_patch(tm);
  std::ostringstream name;
  name << file << " (threshold " << threshold << (sharp_angle > 0 ? ", sharp edges constrained" : "") << ")";
  mb_test::Surface_check_options opt;
  if(!mean_edge_bound) opt.hausdorff_bound = -1.;
  const Result r = run_and_check(tm, name.str().c_str(), MB::Triangle_radius_ratio(), threshold, ecm, fpm,
                                 params::quality_threshold(threshold), opt);
  if(require_repair)
    MB_CHECK_MSG(2 * r.below_01_after <= r.below_01_before,
                 "fewer than half of the triangles under 0.1 repaired: " << r.below_01_before << " -> " << r.below_01_after);
  return r;
}

// A jittered grid in the plane z = 0, triangulated without Delaunay: by insertion only (fans of
// needles and caps across the grid) or as a Delaunay triangulation with edges flipped to worse.
SM planar_grid(int n, double jitter, bool flipped)
{
  typedef CGAL::Triangulation_2<K> T2;
  const std::vector<K::Point_2> pts = mb_test::jittered_grid<K::Point_2>(n, jitter, CGAL::get_default_random());
  T2 t;
  if(flipped) t = mb_test::flipped_delaunay<K>(pts, 0.35, CGAL::get_default_random());
  else t.insert(pts.begin(), pts.end());
  SM sm;
  std::map<T2::Vertex_handle, SM::Vertex_index> index;
  for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
    index[v] = sm.add_vertex(Point(v->point().x(), v->point().y(), 0));
  for(auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
    sm.add_face(index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)]);
  return sm;
}

struct Constant_measure
{
  template <class P>
  double operator()(const P&, const P&, const P&) const { return 0.; }
};

std::string dump(const SM& sm)
{
  std::ostringstream os;
  os.precision(17);
  CGAL::IO::write_OFF(os, sm);
  return os.str();
}

int main(int argc, char** argv)
{
  std::cout << "seed " << CGAL::get_default_random().get_seed() << std::endl;
  const double thr = MB::default_triangle_quality_threshold();
  // `small`: the same runs on fewer and smaller inputs, for the sanitizer build (man.off, whose
  // run takes the paths of cow.off on a surface six times larger, is left out; the planar grids
  // have 15 x 15 points instead of 25 x 25; the Hausdorff distance is sampled at fewer points).
  const bool small = argc == 2 && std::string(argv[1]) == "small";
  small_inputs = small;
  if(argc > 1 && !small) {
    const double threshold = argc > 2 ? std::atof(argv[2]) : thr;
    const double angle = argc > 3 ? std::atof(argv[3]) : 0.;
    run_file<SM>(argv[1], threshold, angle, false, false);
    return EXIT_SUCCESS;
  }

  // Surfaces full of bad triangles: the defaults repair at least half of those under 0.1.
  run_file<SM>("cow.off", thr, 0., true);
  if(!small) run_file<SM>("man.off", thr, 0., true);
  if(!small) run_file<SM>("hand.off", thr, 0., true);
  run_file<Polyhedron>("cow.off", thr, 0., true);
#ifdef CGAL_LINKED_WITH_TBB
  {
    // The parallel mode: the invariants, at least half of the triangles under 0.1 repaired, and
    // the same mesh on one thread as on all of them.
    SM all, one;
    MB_CHECK(read_mesh("cow.off", all));
    MB_CHECK(read_mesh("cow.off", one));
    auto ecm_all = sharp_edges(all, 0.);
    auto fpm_all = single_patch(all);
    const Result r = run_and_check<CGAL::Parallel_tag>(all, "cow.off (parallel)", MB::Triangle_radius_ratio(), thr,
                                                       ecm_all, fpm_all, params::default_values());
    MB_CHECK(2 * r.below_01_after <= r.below_01_before);
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      auto ecm_one = sharp_edges(one, 0.);
      auto fpm_one = single_patch(one);
      run_and_check<CGAL::Parallel_tag>(one, "cow.off (parallel, one thread)", MB::Triangle_radius_ratio(), thr, ecm_one,
                                        fpm_one, params::default_values());
    }
    MB_CHECK_MSG(dump(all) == dump(one), "the parallel mode gave another mesh on one thread than on all");
  }
#else
  std::cout << "parallel mode not tested: built without TBB" << std::endl;
#endif

  {
    // Smooth and clean: nothing under the default threshold; a high threshold exercises it.
    SM tm;
    MB_CHECK(read_mesh("elephant.off", tm));
    auto ecm = sharp_edges(tm, 0.);
    auto fpm = single_patch(tm);
    Result r = run_and_check(tm, "elephant.off (defaults)", MB::Triangle_radius_ratio(), thr, ecm, fpm, params::default_values());
    MB_CHECK(r.st.number_of_ill_shaped_elements == 0);
    r = run_and_check(tm, "elephant.off (0.7, optimized, fans, 3 passes)", MB::Triangle_radius_ratio(), 0.7, ecm, fpm,
                      params::quality_threshold(0.7).vertex_placement(MB::Vertex_placement::OPTIMIZED)
                        .do_remesh_from_boundary_vertex(true).number_of_iterations(3));
    MB_CHECK(r.st.number_of_regions_remeshed > 0);
  }
  {
    // Sharp edges as constraints.
    SM tm;
    MB_CHECK(read_mesh("fandisk.off", tm));
    auto ecm = sharp_edges(tm, 60.);
    auto fpm = single_patch(tm);
    run_and_check(tm, "fandisk.off (sharp edges, defaults)", MB::Triangle_radius_ratio(), thr, ecm, fpm, params::default_values());
    const Result r = run_and_check(tm, "fandisk.off (sharp edges, min angle 0.6)", MB::Triangle_minimum_angle(), 0.6, ecm, fpm,
                                   params::quality_measure(MB::Triangle_minimum_angle()).quality_threshold(0.6)
                                     .initial_region(MB::Initial_region::FACET_NEIGHBORS));
    MB_CHECK(r.st.number_of_regions_remeshed > 0);
  }
  {
    // Borders; two patches split by a plane, and constrained vertices.
    SM tm;
    MB_CHECK(read_mesh("elephant-with-holes.off", tm));
    auto ecm = sharp_edges(tm, 0.);
    auto fpm = single_patch(tm);
    const CGAL::Bbox_3 b = PMP::bbox(tm);
    for(auto f : faces(tm))
      put(fpm, f, tm.point(target(halfedge(f, tm), tm)).x() < 0.5 * (b.xmin() + b.xmax()) ? 1 : 2);
    auto vcm = get(CGAL::dynamic_vertex_property_t<bool>(), tm);
    std::vector<Point> pinned;
    CGAL::Random rnd(7);
    for(auto v : vertices(tm)) {
      const bool c = rnd.get_double() < 0.1;
      put(vcm, v, c);
      if(c) pinned.push_back(tm.point(v));
    }
    const Result r = run_and_check(tm, "elephant-with-holes.off (0.7, two patches, pinned vertices)", MB::Triangle_radius_ratio(),
                                   0.7, ecm, fpm, params::quality_threshold(0.7).vertex_is_constrained_map(vcm));
    MB_CHECK(r.st.number_of_regions_remeshed > 0);
    std::set<mb_test::P3s> left;
    for(auto v : vertices(tm)) left.insert(mb_test::p3(tm.point(v)));
    for(const Point& p : pinned) MB_CHECK_MSG(left.count(mb_test::p3(p)) == 1, "a constrained vertex was removed");
    // The new faces carry their patch.
    for(auto f : faces(tm)) MB_CHECK(get(fpm, f) == 1 || get(fpm, f) == 2);
  }
  for(bool flipped : {true, false}) {
    // A planar mesh: the area is kept exactly (up to rounding), every vertex stays in the plane.
    SM tm = planar_grid(small ? 15 : 25, 0.3, flipped);
    auto ecm = sharp_edges(tm, 0.);
    auto fpm = single_patch(tm);
    mb_test::Surface_check_options opt;
    opt.planar = true;
    const Result r = run_and_check(tm, flipped ? "planar flipped Delaunay grid (defaults)" : "planar grid by insertion (defaults)",
                                   MB::Triangle_radius_ratio(), thr, ecm, fpm, params::default_values(), opt);
    MB_CHECK(r.st.number_of_regions_remeshed > 0);
    MB_CHECK(2 * r.below_01_after <= r.below_01_before);
    for(auto v : vertices(tm)) MB_CHECK(tm.point(v).z() == 0);
    run_and_check(tm, "  again, 5 passes", MB::Triangle_radius_ratio(), thr, ecm, fpm, params::number_of_iterations(5), opt);
    for(auto v : vertices(tm)) MB_CHECK(tm.point(v).z() == 0);
  }
  {
    // Every region refused: identical output.
    SM tm;
    MB_CHECK(read_mesh("cow.off", tm));
    const std::string before = dump(tm);
    MB::Backtracking_statistics st;
    CGAL::backtrack_optimize_surface_mesh(tm, params::quality_measure(Constant_measure()).quality_threshold(0.5).statistics(&st));
    MB_CHECK(st.number_of_regions_tried > 0);
    MB_CHECK(st.number_of_regions_remeshed == 0);
    MB_CHECK_MSG(dump(tm) == before, "a run with every region refused changed the mesh");
  }
  {
    // Chaining with CGAL's names and a Surface_mesh after collect_garbage().
    SM tm;
    MB_CHECK(read_mesh("cow.off", tm));
    CGAL::backtrack_optimize_surface_mesh(tm, params::vertex_point_map(get(CGAL::vertex_point, tm)).geom_traits(K())
                                                .quality_threshold(0.2).number_of_iterations(2).verbose(false));
    CGAL::backtrack_optimize_surface_mesh(tm, CGAL::parameters::number_of_iterations(1));
    tm.collect_garbage();
    MB_CHECK(CGAL::is_valid_polygon_mesh(tm));
    CGAL::backtrack_optimize_surface_mesh(tm);
    MB_CHECK(CGAL::is_valid_polygon_mesh(tm));
  }
  std::cout << "done" << std::endl;
  return EXIT_SUCCESS;
}
