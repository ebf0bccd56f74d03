// Back-tracking on CGAL Mesh_3 output of labeled domains: the implicit sphere, a two-subdomain
// implicit domain and a labeled image (liver.inr.gz from Debian's libcgal-demo).
// Checks every invariant (validity, orientation, complex facets/edges/corners, surface vertices,
// per-subdomain volumes, worst quality, statistics), the named-parameter chaining with CGAL's own
// names, a run where every region must be refused (mesh identical, cell for cell), a visitor that
// stops the run, the time limit, and a hand-made cavity whose centroid lies exactly on the plane of
// a boundary facet. With TBB, the parallel mode (CGAL::Parallel_tag) on the same meshes: every
// invariant, the same mesh on one thread as on two, the quality of the sequential run, a visitor
// that stops it.
#include "c3t3_invariants.h"
#include "mesh_makers.h"
#include "test_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/Image_3.h>
#include <CGAL/Random.h>

#include <CGAL/backtrack_optimize_mesh_3.h>

#include <CGAL/Triangulation_3.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_cell_base_3.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_vertex_base_3.h>

#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_3 Point;
typedef CGAL::Labeled_mesh_domain_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;

namespace MB = CGAL::Mesh_backtracking;
namespace params = CGAL::Mesh_backtracking::parameters;

FT sphere_function(const Point& p) { return CGAL::squared_distance(p, Point(CGAL::ORIGIN)) - 1; }

// Two subdomains: an inner ball off the centre (label 1) and the rest of the unit ball (label 2).
// (With both balls centred at the origin, Mesh_3's initial points all land on the inner sphere and
// only one subdomain gets meshed.)
int two_balls_label(const Point& p)
{
  if(CGAL::squared_distance(p, Point(0.4, 0.1, 0.05)) < 0.16) return 1;
  if(CGAL::squared_distance(p, Point(CGAL::ORIGIN)) < 1.) return 2;
  return 0;
}

// The input meshes, each made once by Mesh_3 and then copied for every test that needs it (the
// same mesh as a new run of Mesh_3 would make: each run starts from the same random state). Mesh_3
// is most of this program's time, several times more under the sanitizers.
const C3t3& made_once(const std::string& key, const std::function<C3t3()>& make)
{
  static std::map<std::string, std::unique_ptr<C3t3>> meshes;
  std::unique_ptr<C3t3>& m = meshes[key];
  if(!m) m = std::make_unique<C3t3>(make());
  return *m;
}

C3t3 mesh_sphere(double size)
{
  return made_once("sphere " + std::to_string(size), [size] {
    CGAL::get_default_random() = CGAL::Random(0);
    Mesh_domain domain = Mesh_domain::create_implicit_mesh_domain(
      std::function<FT(const Point&)>(sphere_function), K::Sphere_3(CGAL::ORIGIN, 4.));
    return mb_test::make_raw_mesh<C3t3>(domain, mb_test::make_criteria<Mesh_criteria>(25, size, size / 4, 3, size));
  });
}

C3t3 mesh_two_balls(double size)
{
  return made_once("two balls " + std::to_string(size), [size] {
    CGAL::get_default_random() = CGAL::Random(0);
    Mesh_domain domain(std::function<int(const Point&)>(two_balls_label), K::Sphere_3(CGAL::ORIGIN, 4.), 1e-5);
    return mb_test::make_raw_mesh<C3t3>(domain, mb_test::make_criteria<Mesh_criteria>(25, size, size / 4, 3, size));
  });
}

// A labeled image with several subdomains (Debian's libcgal-demo liver.inr.gz).
C3t3 mesh_liver()
{
  return made_once("liver", [] {
    CGAL::get_default_random() = CGAL::Random(0);
    CGAL::Image_3 image;
    const std::string path = mb_test::data_dir() + "/images/liver.inr.gz";
    MB_CHECK_MSG(image.read(path), "cannot read " << path);
    Mesh_domain domain = Mesh_domain::create_labeled_image_mesh_domain(image);
    return mb_test::make_raw_mesh<C3t3>(domain, mb_test::make_criteria<Mesh_criteria>(30, 6, 4, 3, 8));
  });
}

template <class ConcurrencyTag = CGAL::Sequential_tag, class Measure, class NP>
MB::Backtracking_statistics run_and_check(C3t3& c3t3, const Measure& m, double threshold, const NP& np,
                                          const char* name)
{
  mb_test::C3T3_snapshot<C3t3, Measure> before(c3t3, m, threshold);
  MB::Backtracking_statistics st;
  const CGAL::Mesh_optimization_return_code code =
    CGAL::backtrack_optimize_mesh_3<ConcurrencyTag>(c3t3, params::extend(np).statistics(&st));
  mb_test::check_after(c3t3, before, m, threshold, st);
  MB_CHECK(code == CGAL::BOUND_REACHED || code == CGAL::CANT_IMPROVE_ANYMORE ||
           code == CGAL::MAX_ITERATION_NUMBER_REACHED);
  MB_CHECK((code == CGAL::BOUND_REACHED) == (st.number_of_ill_shaped_elements_after == 0));
  std::cout << name << ": " << before.cells << " cells, ill " << st.number_of_ill_shaped_elements << " -> "
            << st.number_of_ill_shaped_elements_after << ", worst " << st.worst_quality_before << " -> "
            << st.worst_quality_after << ", regions " << st.number_of_regions_tried << " tried / "
            << st.number_of_regions_remeshed << " re-meshed, " << st.number_of_regions_postponed << " postponed, "
            << st.time << " s" << std::endl;
  return st;
}

// Under a constant measure no star can be strictly better: the C3T3 must stay identical.
struct Constant_measure
{
  template <class P>
  double operator()(const P&, const P&, const P&, const P&) const { return 0.; }
};

std::string dump(const C3t3& c3t3)
{
  std::ostringstream os;
  os.precision(17);
  c3t3.output_to_medit(os);
  return os.str();
}

// Stops after k regions.
struct Stopping_visitor : MB::Default_visitor
{
  std::size_t k, attempted = 0, accepted = 0, refused = 0;
  explicit Stopping_visitor(std::size_t k) : k(k) {}
  bool region_attempted(const MB::Region_info&) { return ++attempted < k; }
  bool region_accepted(const MB::Region_info&) { ++accepted; return true; }
  bool region_refused(const MB::Region_info&, MB::Refusal_reason) { ++refused; return true; }
};

#ifdef CGAL_LINKED_WITH_TBB
// The parallel mode on a copy of `input`, against the sequential mode on another copy: every
// invariant; the same mesh on one thread as on the machine's threads (the outcome depends on the
// mesh and the options only); no more cells left ill-shaped than the sequential run leaves, give or
// take 1% of the ill-shaped cells of the input, and a worst cell within 10% of the sequential run's.
template <class ConcurrencyTag = CGAL::Sequential_tag>
MB::Backtracking_statistics run_with_tolerance(C3t3& moved, const std::string& name);

template <class Measure, class NP>
void check_parallel(const C3t3& input, const Measure& m, double threshold, const NP& np, const std::string& name)
{
  C3t3 sequential = input, parallel = input, one_thread = input;
  const MB::Backtracking_statistics s =
    run_and_check(sequential, m, threshold, np, (name + ", sequential").c_str());
  const MB::Backtracking_statistics p =
    run_and_check<CGAL::Parallel_tag>(parallel, m, threshold, np, (name + ", parallel").c_str());
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    run_and_check<CGAL::Parallel_tag>(one_thread, m, threshold, np, (name + ", parallel on one thread").c_str());
  }
  MB_CHECK_MSG(dump(one_thread) == dump(parallel), name << ": the parallel mode's mesh depends on the number of threads");
  MB_CHECK(p.number_of_regions_remeshed > 0);
  MB_CHECK_MSG(p.number_of_ill_shaped_elements_after <=
                 s.number_of_ill_shaped_elements_after + s.number_of_ill_shaped_elements / 100,
               name << ": " << p.number_of_ill_shaped_elements_after << " cells left ill-shaped in parallel, "
                    << s.number_of_ill_shaped_elements_after << " sequentially");
  MB_CHECK_MSG(p.worst_quality_after >= 0.9 * s.worst_quality_after,
               name << ": worst quality " << p.worst_quality_after << " in parallel, " << s.worst_quality_after
                    << " sequentially");
}

void test_parallel()
{
  const double dthr = MB::Dihedral_and_radius_ratio_3::default_threshold();
  {
    const C3t3 sphere = mesh_sphere(0.12);
    check_parallel(sphere, MB::Dihedral_and_radius_ratio_3(), dthr, params::default_values(), "sphere (defaults)");
    check_parallel(sphere, MB::Normalized_gamma_3(), MB::default_gamma_threshold(), params::paper_settings(),
                   "sphere (paper settings)");
    // A visitor that stops the run: the mesh is valid, the regions already accepted are kept.
    C3t3 c3t3 = sphere;
    Stopping_visitor vis(40);
    mb_test::C3T3_snapshot<C3t3, MB::Dihedral_and_radius_ratio_3> before(c3t3, MB::Dihedral_and_radius_ratio_3(), dthr);
    MB::Backtracking_statistics st;
    const auto code = CGAL::backtrack_optimize_mesh_3<CGAL::Parallel_tag>(c3t3, params::visitor(std::ref(vis)).statistics(&st));
    MB_CHECK(code == CGAL::TIME_LIMIT_REACHED);
    MB_CHECK_EQUAL(vis.attempted, std::size_t(40));
    MB_CHECK_EQUAL(st.number_of_regions_tried, std::size_t(39));
    MB_CHECK_EQUAL(vis.accepted, st.number_of_regions_remeshed);
    MB_CHECK_EQUAL(vis.accepted + vis.refused, std::size_t(39));
    mb_test::check_after(c3t3, before, MB::Dihedral_and_radius_ratio_3(), dthr, st, false);
  }
  {
    const C3t3 two_balls = mesh_two_balls(0.1);
    check_parallel(two_balls, MB::Dihedral_and_radius_ratio_3(), dthr, params::default_values(),
                   "two subdomains (defaults)");
    check_parallel(two_balls, MB::Minimum_dihedral_angle_3(), MB::Minimum_dihedral_angle_3::from_degrees(25),
                   params::quality_measure(MB::Minimum_dihedral_angle_3())
                     .quality_threshold(MB::Minimum_dihedral_angle_3::from_degrees(25))
                     .initial_region(MB::Initial_region::FACET_AND_EDGE_NEIGHBORS),
                   "two subdomains (dihedral 25 degrees)");
  }
  {
    const C3t3 liver = mesh_liver();
    check_parallel(liver, MB::Dihedral_and_radius_ratio_3(), dthr, params::default_values(), "liver (defaults)");
  }
  {
    // The boundary moves in the parallel mode: every check of run_with_tolerance(), the same mesh
    // on one thread as on two, and on a copy of the input made elsewhere in memory.
    const C3t3 two_balls = mesh_two_balls(0.12);
    C3t3 parallel = two_balls, one_thread = two_balls;
    run_with_tolerance<CGAL::Parallel_tag>(parallel, "two subdomains (boundary tolerance), parallel");
    {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      run_with_tolerance<CGAL::Parallel_tag>(one_thread, "two subdomains (boundary tolerance), parallel on one thread");
    }
    MB_CHECK_MSG(dump(one_thread) == dump(parallel),
                 "boundary tolerance: the parallel mode's mesh depends on the number of threads");
    std::vector<C3t3> copies(3, two_balls); // other addresses
    run_with_tolerance<CGAL::Parallel_tag>(copies.back(), "two subdomains (boundary tolerance), parallel, a copy");
    MB_CHECK_MSG(dump(copies.back()) == dump(parallel), "boundary tolerance: the mesh depends on the memory layout");
  }
}
#endif

// The relocation of vertices and the raised rounds of passes, each against a run without it on a
// copy of the same input: every invariant; relocations are made, and the mesh ends with no more
// cells than new vertices alone leave; the raised rounds start with the run at the threshold and
// may only lift its worst cell, so their worst cell is never below it (and the parallel mode
// follows them).
// A run with Boundary_mode::TOLERANCE (raised to 0.5, tolerance 1e-3 of the diagonal) on `moved`,
// checked: the facets of the complex are the same vertex triples with the same patches, the
// vertices of dimension below 3 the same vertices with the same dimensions, and only those of
// dimension 2 may have moved; each moved vertex, and the centroid and the edge midpoints of every
// facet of the complex at it, are within the tolerance of the input facets of that patch (the
// distance computed here by the kernel, triangle by triangle); the volume of each subdomain changes
// by at most the tolerance times the area of its boundary; the triangulation stays valid with
// every cell positive and its convex hull convex; the worst cell and the cells below the threshold
// are never worse; some vertices moved.
template <class ConcurrencyTag>
MB::Backtracking_statistics run_with_tolerance(C3t3& moved, const std::string& name)
{
  typedef Tr::Vertex_handle VH;
  typedef std::array<const void*, 3> Triple;
  const double dthr = MB::Dihedral_and_radius_ratio_3::default_threshold();
  const Tr& tr = moved.triangulation();
  auto triple = [](Tr::Cell_handle c, int i) {
    Triple t;
    int k = 0;
    for(int j = 0; j < 4; ++j)
      if(j != i) t[k++] = &*c->vertex(j);
    std::sort(t.begin(), t.end());
    return t;
  };
  // Before: the facets of the complex by vertex triple, their triangles by patch, the boundary
  // vertices with their dimension and point, the volumes, the bounding box of the boundary.
  std::map<Triple, C3t3::Surface_patch_index> facets;
  std::map<C3t3::Surface_patch_index, std::vector<K::Triangle_3>> triangles;
  std::map<const void*, std::pair<int, Point>> boundary_vertices;
  std::map<int, double> volumes, areas;
  CGAL::Bbox_3 box;
  for(auto f = moved.facets_in_complex_begin(); f != moved.facets_in_complex_end(); ++f) {
    facets[triple(f->first, f->second)] = moved.surface_patch_index(*f);
    const K::Triangle_3 t = tr.triangle(*f);
    triangles[moved.surface_patch_index(*f)].push_back(t);
    box += t.bbox();
    const double a = std::sqrt(CGAL::to_double(t.squared_area()));
    for(const Tr::Cell_handle c : {f->first, f->first->neighbor(f->second)})
      if(moved.is_in_complex(c)) areas[static_cast<int>(moved.subdomain_index(c))] += a;
  }
  for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    if(moved.in_dimension(v) < 3) boundary_vertices[&*v] = std::make_pair(moved.in_dimension(v), v->point().point());
  for(auto c = moved.cells_in_complex_begin(); c != moved.cells_in_complex_end(); ++c)
    volumes[static_cast<int>(moved.subdomain_index(c))] += mb_test::cell_volume(tr, c);
  const double fraction = 1e-3;
  const double tol = fraction * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                          CGAL::square(box.zmax() - box.zmin()));
  mb_test::C3T3_snapshot<C3t3, MB::Dihedral_and_radius_ratio_3> before(moved, MB::Dihedral_and_radius_ratio_3(), dthr);
  MB::Backtracking_statistics st;
  CGAL::backtrack_optimize_mesh_3<ConcurrencyTag>(moved, params::final_quality_threshold(0.5)
                                                           .boundary_mode(MB::Boundary_mode::TOLERANCE)
                                                           .boundary_tolerance(fraction).statistics(&st));
  mb_test::check_triangulation(tr);
  mb_test::check_convex_hull(tr);
  const mb_test::C3T3_snapshot<C3t3, MB::Dihedral_and_radius_ratio_3> after(moved, MB::Dihedral_and_radius_ratio_3(), dthr);
  MB_CHECK(after.edges == before.edges && after.corners == before.corners);
  MB_CHECK_MSG(after.worst >= before.worst, "worst quality lower: " << before.worst << " -> " << after.worst);
  MB_CHECK(after.ill <= before.ill);
  MB_CHECK(st.number_of_ill_shaped_elements_after == after.ill);
  MB_CHECK(st.number_of_vertices_created + st.number_of_regions_remeshed_without_new_vertex == st.number_of_regions_remeshed);
  std::map<Triple, C3t3::Surface_patch_index> facets_after;
  for(auto f = moved.facets_in_complex_begin(); f != moved.facets_in_complex_end(); ++f)
    facets_after[triple(f->first, f->second)] = moved.surface_patch_index(*f);
  MB_CHECK_MSG(facets_after == facets, "the facets of the complex changed (as vertex triples and patches)");
  auto distance = [&](const C3t3::Surface_patch_index& patch, const Point& p) {
    double d = (std::numeric_limits<double>::max)();
    for(const K::Triangle_3& t : triangles.at(patch)) d = (std::min)(d, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, t))));
    return d;
  };
  std::size_t moved_vertices = 0, checked_facets = 0;
  std::map<const void*, std::pair<int, Point>> boundary_after;
  for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    if(moved.in_dimension(v) < 3) boundary_after[&*v] = std::make_pair(moved.in_dimension(v), v->point().point());
  MB_CHECK(boundary_after.size() == boundary_vertices.size());
  for(const auto& bv : boundary_vertices) {
    const auto it = boundary_after.find(bv.first);
    MB_CHECK_MSG(it != boundary_after.end(), "a boundary vertex was removed");
    MB_CHECK(it->second.first == bv.second.first);
    if(it->second.second == bv.second.second) continue;
    ++moved_vertices;
    MB_CHECK_MSG(bv.second.first == 2, "a vertex of dimension " << bv.second.first << " moved");
  }
  for(auto f = moved.facets_in_complex_begin(); f != moved.facets_in_complex_end(); ++f) {
    bool at_moved = false;
    for(int j = 0; j < 4; ++j) {
      if(j == f->second) continue;
      const VH w = f->first->vertex(j);
      const auto bv = boundary_vertices.find(&*w);
      MB_CHECK(bv != boundary_vertices.end());
      if(bv->second.second != w->point().point()) {
        at_moved = true;
        MB_CHECK_MSG(distance(moved.surface_patch_index(*f), w->point().point()) <= tol,
                     "a moved vertex is " << distance(moved.surface_patch_index(*f), w->point().point()) << " from its patch");
        for(int k = 0; k < 4; ++k)
          if(k != f->second && k != j)
            MB_CHECK(distance(moved.surface_patch_index(*f), CGAL::midpoint(w->point().point(), f->first->vertex(k)->point().point())) <= tol * (1 + 1e-9));
      }
    }
    if(!at_moved) continue;
    ++checked_facets;
    const K::Triangle_3 t = tr.triangle(*f);
    MB_CHECK(distance(moved.surface_patch_index(*f), CGAL::centroid(t[0], t[1], t[2])) <= tol * (1 + 1e-9));
  }
  double largest_change = 0;
  for(const auto& sv : volumes) {
    const double change = std::abs(after.volumes.at(sv.first) - sv.second);
    largest_change = (std::max)(largest_change, change / sv.second);
    MB_CHECK_MSG(change <= tol * areas.at(sv.first), "subdomain " << sv.first << ": volume changed by " << change);
  }
  MB_CHECK(st.number_of_boundary_vertex_moves <= st.number_of_regions_remeshed_without_new_vertex);
  std::cout << name << ": " << st.number_of_boundary_vertex_moves << " moves of " << moved_vertices << " vertices, "
            << checked_facets << " facets checked against their patch; worst " << before.worst << " -> " << after.worst
            << ", ill " << before.ill << " -> " << after.ill << ", largest relative volume change " << largest_change
            << std::endl;
  MB_CHECK(st.number_of_boundary_vertex_moves > 0 && moved_vertices > 0);
  return st;
}

// Boundary_mode::TOLERANCE on the two balls (an outer boundary and an interface, two surface
// patches), checked by run_with_tolerance(). Raised to 0.5, where the kept boundary binds, the
// moves make the worst cell better than with the boundary kept, which moves nothing.
void test_boundary_tolerance()
{
  const double dthr = MB::Dihedral_and_radius_ratio_3::default_threshold();
  const C3t3 input = mesh_two_balls(0.12);
  C3t3 kept = input, moved = input;
  const MB::Backtracking_statistics sk =
    run_and_check(kept, MB::Dihedral_and_radius_ratio_3(), dthr, params::final_quality_threshold(0.5),
                  "two subdomains (raised to 0.5, boundary kept)");
  const MB::Backtracking_statistics st = run_with_tolerance(moved, "two subdomains (raised to 0.5, boundary tolerance)");
  MB_CHECK_MSG(st.worst_quality_after > sk.worst_quality_after,
               "the moves did not make the worst cell better than the boundary kept: " << st.worst_quality_after
                                                                                     << " against " << sk.worst_quality_after);
  MB_CHECK_EQUAL(sk.number_of_boundary_vertex_moves, std::size_t(0));
}

void test_relocation_and_raised_rounds()
{
  const double dthr = MB::Dihedral_and_radius_ratio_3::default_threshold();
  const C3t3 input = mesh_two_balls(0.12);
  C3t3 with = input, relocated = input, without = input, raised = input;
  const MB::Backtracking_statistics sw =
    run_and_check(with, MB::Dihedral_and_radius_ratio_3(), dthr, params::default_values(), "two subdomains (defaults)");
  // The relocations without the edge and multi-face removals (which leave few to do on this input).
  const MB::Backtracking_statistics sl =
    run_and_check(relocated, MB::Dihedral_and_radius_ratio_3(), dthr, params::do_remove_edges(false).do_remove_faces(false),
                  "two subdomains (relocation, no removal)");
  const MB::Backtracking_statistics so =
    run_and_check(without, MB::Dihedral_and_radius_ratio_3(), dthr,
                  params::do_relocate_vertices(false).do_remove_edges(false).do_remove_faces(false),
                  "two subdomains (no relocation, no removal)");
  std::cout << "relocations " << sl.number_of_vertex_relocations << " of " << sl.number_of_regions_remeshed
            << " regions; cells " << input.number_of_cells_in_complex() << " -> "
            << relocated.number_of_cells_in_complex() << " with relocation, " << without.number_of_cells_in_complex()
            << " without" << std::endl;
  MB_CHECK(sl.number_of_vertex_relocations > 0);
  MB_CHECK(sl.number_of_vertex_relocations <= sl.number_of_regions_remeshed);
  MB_CHECK_EQUAL(so.number_of_vertex_relocations, std::size_t(0));
  MB_CHECK(relocated.number_of_cells_in_complex() <= without.number_of_cells_in_complex());

  const MB::Backtracking_statistics sr =
    run_and_check(raised, MB::Dihedral_and_radius_ratio_3(), dthr, params::final_quality_threshold(0.4),
                  "two subdomains (raised to 0.4)");
  MB_CHECK(sr.number_of_passes > sw.number_of_passes);
  MB_CHECK(sr.number_of_regions_remeshed > sw.number_of_regions_remeshed);
  MB_CHECK_MSG(sr.worst_quality_after >= sw.worst_quality_after,
               "raised rounds: worst " << sr.worst_quality_after << ", below the run at the threshold ("
                                        << sw.worst_quality_after << ")");
  // Edge removal, tried first by default (the run `with`): every invariant (the interface between
  // the balls kept); removals are made, each a region without a new vertex; none when it is off;
  // the parallel mode follows them.
  C3t3 no_edges = input;
  const MB::Backtracking_statistics sn = run_and_check(no_edges, MB::Dihedral_and_radius_ratio_3(), dthr,
                                                       params::do_remove_edges(false), "two subdomains (no edge removal)");
  std::cout << "edge removals " << sw.number_of_edge_removals << " of " << sw.number_of_regions_remeshed
            << " regions; cells " << input.number_of_cells_in_complex() << " -> " << with.number_of_cells_in_complex()
            << ", " << no_edges.number_of_cells_in_complex() << " without" << std::endl;
  MB_CHECK(sw.number_of_edge_removals > 0);
  MB_CHECK(sw.number_of_edge_removals <= sw.number_of_regions_remeshed_without_new_vertex);
  MB_CHECK_EQUAL(sn.number_of_edge_removals, std::size_t(0));
  // Multi-face removal, tried with the edge removals by default: the same checks, alone (without
  // edge removal) and off.
  C3t3 faces_only = input, no_faces = input;
  const MB::Backtracking_statistics sfo =
    run_and_check(faces_only, MB::Dihedral_and_radius_ratio_3(), dthr, params::do_remove_edges(false),
                  "two subdomains (multi-face removal without edge removal)");
  const MB::Backtracking_statistics snf =
    run_and_check(no_faces, MB::Dihedral_and_radius_ratio_3(), dthr, params::do_remove_faces(false),
                  "two subdomains (no multi-face removal)");
  std::cout << "multi-face removals " << sw.number_of_multi_face_removals << " with edge removals, "
            << sfo.number_of_multi_face_removals << " without; cells " << with.number_of_cells_in_complex() << ", "
            << faces_only.number_of_cells_in_complex() << " without edge removal, "
            << no_faces.number_of_cells_in_complex() << " without multi-face removal" << std::endl;
  MB_CHECK(sw.number_of_multi_face_removals > 0);
  MB_CHECK(sfo.number_of_multi_face_removals > 0);
  MB_CHECK_EQUAL(sfo.number_of_edge_removals, std::size_t(0));
  MB_CHECK_EQUAL(snf.number_of_multi_face_removals, std::size_t(0));
  MB_CHECK(snf.number_of_edge_removals > 0);
  MB_CHECK(sw.number_of_edge_removals + sw.number_of_multi_face_removals <= sw.number_of_regions_remeshed_without_new_vertex);
  // Vertex removal, after the passes by default: every invariant (no vertex of the boundary or of
  // the interface removed); the same passes as without it, then each removal takes one vertex and
  // at least the 3 cells around the collapsed edge, and the worst cell and the cells left below
  // the threshold are never worse.
  {
    C3t3 kept = input;
    const MB::Backtracking_statistics sk = run_and_check(kept, MB::Dihedral_and_radius_ratio_3(), dthr,
                                                         params::do_remove_vertices(false), "two subdomains (no vertex removal)");
    const std::size_t removals = sw.number_of_vertex_removals;
    std::cout << "vertex removals " << removals << "; cells " << kept.number_of_cells_in_complex() << " -> "
              << with.number_of_cells_in_complex() << ", vertices " << kept.triangulation().number_of_vertices()
              << " -> " << with.triangulation().number_of_vertices() << std::endl;
    MB_CHECK(removals > 0);
    MB_CHECK_EQUAL(sk.number_of_vertex_removals, std::size_t(0));
    MB_CHECK_EQUAL(sw.number_of_regions_remeshed, sk.number_of_regions_remeshed);
    MB_CHECK_EQUAL(sw.number_of_regions_tried, sk.number_of_regions_tried);
    MB_CHECK_EQUAL(with.triangulation().number_of_vertices() + removals, kept.triangulation().number_of_vertices());
    MB_CHECK(with.number_of_cells_in_complex() + 3 * removals <= kept.number_of_cells_in_complex());
    MB_CHECK_EQUAL(sw.number_of_vertices_removed, sk.number_of_vertices_removed + removals);
    MB_CHECK(sw.worst_quality_after >= sk.worst_quality_after);
    MB_CHECK(sw.number_of_ill_shaped_elements_after <= sk.number_of_ill_shaped_elements_after);
  }
  // Refusals reused while nothing they read changed: the same mesh and the same decisions as
  // growing every refused region again, at a threshold that leaves refusals for the later passes.
  {
    C3t3 reused = input, regrown = input;
    const auto np = params::quality_threshold(0.5).number_of_iterations(4);
    const MB::Backtracking_statistics s1 =
      run_and_check(reused, MB::Dihedral_and_radius_ratio_3(), 0.5, np, "two subdomains (0.5, refusals reused)");
    const MB::Backtracking_statistics s2 = run_and_check(regrown, MB::Dihedral_and_radius_ratio_3(), 0.5,
                                                         np.do_reuse_refusals(false), "two subdomains (0.5, grown again)");
    std::cout << "refusals reused " << s1.number_of_refusals_reused << " of " << s1.number_of_regions_refused()
              << std::endl;
    MB_CHECK(s1.number_of_refusals_reused > 0);
    MB_CHECK_EQUAL(s2.number_of_refusals_reused, std::size_t(0));
    MB_CHECK_MSG(dump(reused) == dump(regrown), "reusing the refusals changed the mesh");
    MB_CHECK_EQUAL(s1.number_of_regions_tried, s2.number_of_regions_tried);
    MB_CHECK_EQUAL(s1.number_of_regions_remeshed, s2.number_of_regions_remeshed);
    MB_CHECK_EQUAL(s1.number_of_regions_refused_step_cap, s2.number_of_regions_refused_step_cap);
    MB_CHECK_EQUAL(s1.number_of_regions_refused_not_better, s2.number_of_regions_refused_not_better);
    MB_CHECK_EQUAL(s1.number_of_ill_shaped_elements_after, s2.number_of_ill_shaped_elements_after);
  }
#ifdef CGAL_LINKED_WITH_TBB
  check_parallel(input, MB::Dihedral_and_radius_ratio_3(), dthr, params::do_remove_edges(true),
                 "two subdomains (edge removal)");
#endif
  // A final threshold not above the threshold: no raised round, the same mesh as without it.
  C3t3 same = input;
  run_and_check(same, MB::Dihedral_and_radius_ratio_3(), dthr, params::final_quality_threshold(0.2),
                "two subdomains (final threshold below the threshold)");
  MB_CHECK_MSG(dump(same) == dump(with), "a final threshold below the threshold changed the run");
  // Raised rounds on the optimized mesh from a low threshold: the first rounds find no cell below
  // their thresholds (the worst is above 0.3), the raise goes on and the later rounds lift the
  // worst cell. (`with` is optimized in place: a copy of an optimized C3T3 would fail the copy
  // constructor's check that the triangulation is regular, in a build with assertions.)
  const MB::Backtracking_statistics sa =
    run_and_check(with, MB::Dihedral_and_radius_ratio_3(), 0.1,
                  params::quality_threshold(0.1).final_quality_threshold(0.4),
                  "two subdomains, optimized (threshold 0.1 raised to 0.4)");
  MB_CHECK(sa.worst_quality_before >= dthr);
  MB_CHECK(sa.number_of_regions_remeshed > 0);
  MB_CHECK(sa.worst_quality_after > sa.worst_quality_before);
#ifdef CGAL_LINKED_WITH_TBB
  check_parallel(input, MB::Dihedral_and_radius_ratio_3(), dthr, params::final_quality_threshold(0.4),
                 "two subdomains (raised to 0.4)");
#endif
}

// Compile-time chaining: the package's names after CGAL's and CGAL's after the package's.
void chaining_compiles(C3t3& c3t3)
{
  MB::Backtracking_statistics st;
  CGAL::backtrack_optimize_mesh_3(c3t3, params::number_of_iterations(2).quality_measure(MB::Radius_ratio_3())
                                          .quality_threshold(0.1).verbose(false).maximum_number_of_expansions(8)
                                          .maximum_running_time(100.).statistics(&st));
  CGAL::backtrack_optimize_mesh_3(c3t3, params::quality_threshold(0.05).number_of_iterations(1)
                                          .initial_region(MB::Initial_region::FACET_NEIGHBORS)
                                          .cell_is_selected_map(CGAL::Constant_property_map<Tr::Cell_handle, bool>(true))
                                          .visitor(MB::Default_visitor()));
  CGAL::backtrack_optimize_mesh_3(c3t3, params::extend(CGAL::parameters::verbose(false).number_of_iterations(1))
                                          .quality_threshold(0.02));
  CGAL::backtrack_optimize_mesh_3(c3t3, CGAL::parameters::number_of_iterations(1));
  CGAL::backtrack_optimize_mesh_3(c3t3);
  // The concurrency tags: Parallel_if_available_tag compiles with and without TBB.
  CGAL::backtrack_optimize_mesh_3<CGAL::Sequential_tag>(c3t3, params::number_of_iterations(1));
  CGAL::backtrack_optimize_mesh_3<CGAL::Parallel_if_available_tag>(c3t3, params::number_of_iterations(1));
  CGAL::backtrack_optimize_mesh_3<CGAL::Parallel_if_available_tag>(c3t3, Mesh_domain::create_implicit_mesh_domain(
    std::function<FT(const Point&)>(sphere_function), K::Sphere_3(CGAL::ORIGIN, 4.)));
}

// A hand-made cavity whose centroid lies exactly on the plane of a boundary facet.
// x=(0,0,0), y=(4,0,0), z=(0,4,0), a=(0,0,6), b=(0,-12,-3): cells T1=(x,y,z,a) (volume 16) and
// T2=(x,y,z,b) (volume 8) in the domain, T3=(x,y,a,b) outside. The volume centroid of T1+T2 is
// (1, 0, 0.75), exactly on the plane y=0 of the boundary facet (x,y,a). The region must be expanded
// (here impossible: T3 is outside the domain, the rest is infinite), never re-meshed into a flat
// cell.
void centroid_on_facet_plane()
{
  typedef CGAL::Tetrahedral_remeshing::Remeshing_vertex_base_3<K> Vb;
  typedef CGAL::Tetrahedral_remeshing::Remeshing_cell_base_3<K> Cb;
  typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
  typedef CGAL::Triangulation_3<K, Tds> T3;
  const Point x(0, 0, 0), y(4, 0, 0), z(0, 4, 0), a(0, 0, 6), b(0, -12, -3);
  T3 t3;
  for(const Point& p : {x, y, z, a, b}) t3.insert(p); // no flips: b sees facets xyz and xya
  MB_CHECK(t3.number_of_finite_cells() == 3);
  std::size_t inside = 0;
  for(auto c = t3.finite_cells_begin(); c != t3.finite_cells_end(); ++c) {
    bool has_z = false;
    for(int i = 0; i < 4; ++i) has_z = has_z || c->vertex(i)->point() == z;
    c->set_subdomain_index(has_z ? 1 : 0);
    inside += has_z;
  }
  MB_CHECK(inside == 2);
  // The configuration really is the one described: the centroid as the engine computes it
  // (volume-weighted, in double) is exactly on the plane of (x,y,a).
  const double v1 = std::abs(CGAL::volume(x, y, z, a)), v2 = std::abs(CGAL::volume(x, y, z, b));
  MB_CHECK(v1 == 16 && v2 == 8);
  const Point centroid((v1 * (x.x() + y.x() + z.x() + a.x()) / 4 + v2 * (x.x() + y.x() + z.x() + b.x()) / 4) / (v1 + v2),
                       (v1 * (x.y() + y.y() + z.y() + a.y()) / 4 + v2 * (x.y() + y.y() + z.y() + b.y()) / 4) / (v1 + v2),
                       (v1 * (x.z() + y.z() + z.z() + a.z()) / 4 + v2 * (x.z() + y.z() + z.z() + b.z()) / 4) / (v1 + v2));
  MB_CHECK(CGAL::orientation(x, y, a, centroid) == CGAL::COPLANAR);
  for(auto settings : {0, 1}) {
    MB::Backtracking_statistics st;
    if(settings == 0)
      CGAL::backtrack_optimize_mesh_3(t3, params::paper_settings().quality_threshold(1.01).statistics(&st));
    else
      CGAL::backtrack_optimize_mesh_3(t3, params::quality_threshold(1.01).statistics(&st));
    mb_test::check_triangulation(t3);
    MB_CHECK(t3.number_of_finite_cells() == 3);
    MB_CHECK(st.number_of_regions_remeshed == 0);
    MB_CHECK(st.number_of_regions_refused_constraints >= 1);
  }
  std::cout << "centroid on a facet plane: expanded, then refused (blocked), no flat cell" << std::endl;
}

int main()
{
  std::cout << "seed " << CGAL::get_default_random().get_seed() << std::endl;
  const double thr = MB::default_gamma_threshold();
  {
    C3t3 c3t3 = mesh_sphere(0.12);
    MB::Backtracking_statistics st =
      run_and_check(c3t3, MB::Normalized_gamma_3(), thr, params::paper_settings(), "sphere (paper settings)");
    MB_CHECK(st.number_of_ill_shaped_elements > 0);
    MB_CHECK(st.number_of_regions_remeshed > 0);
    // Each ill-shaped cell of the original mesh examined once, worst first.
    MB_CHECK(st.number_of_regions_tried + st.number_of_elements_already_removed == st.number_of_ill_shaped_elements);
    MB_CHECK_EQUAL(st.number_of_vertex_relocations, std::size_t(0)); // not in the paper
    MB_CHECK_EQUAL(st.number_of_edge_removals, std::size_t(0));
    MB_CHECK_EQUAL(st.number_of_multi_face_removals, std::size_t(0));
    // The defaults (minimum dihedral angle and radius ratio, 0.3).
    st = run_and_check(c3t3, MB::Dihedral_and_radius_ratio_3(), MB::Dihedral_and_radius_ratio_3::default_threshold(),
                       params::default_values(), "sphere (defaults)");
    MB_CHECK(st.number_of_regions_remeshed > 0);
    // The minimum dihedral angle with a target of 25 degrees.
    run_and_check(c3t3, MB::Minimum_dihedral_angle_3(), MB::Minimum_dihedral_angle_3::from_degrees(25),
                  params::quality_measure(MB::Minimum_dihedral_angle_3())
                    .quality_threshold(MB::Minimum_dihedral_angle_3::from_degrees(25)),
                  "sphere (dihedral 25 degrees)");
    // Alpha with a higher threshold, more passes, centroid placement.
    run_and_check(c3t3, MB::Radius_ratio_3(), 0.3,
                  params::quality_measure(MB::Radius_ratio_3()).quality_threshold(0.3).number_of_iterations(3)
                    .vertex_placement(MB::Vertex_placement::CENTROID),
                  "sphere (alpha 0.3, centroid)");
    chaining_compiles(c3t3);
    mb_test::check_triangulation(c3t3.triangulation());
  }
  {
    C3t3 c3t3 = mesh_two_balls(0.12);
    std::set<int> labels;
    for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
      labels.insert(static_cast<int>(c3t3.subdomain_index(c)));
    std::cout << "two subdomains: " << labels.size() << " subdomains meshed" << std::endl;
    MB_CHECK(labels.size() == 2);
    run_and_check(c3t3, MB::Normalized_gamma_3(), thr, params::paper_settings(), "two subdomains (paper settings)");
    run_and_check(c3t3, MB::Dihedral_and_radius_ratio_3(), MB::Dihedral_and_radius_ratio_3::default_threshold(),
                  params::default_values(), "two subdomains (defaults)");
  }
  {
    C3t3 c3t3 = mesh_liver();
    std::set<int> subdomains;
    for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
      subdomains.insert(static_cast<int>(c3t3.subdomain_index(c)));
    std::cout << "liver: " << subdomains.size() << " subdomains" << std::endl;
    MB_CHECK(subdomains.size() >= 1);
    run_and_check(c3t3, MB::Normalized_gamma_3(), thr, params::paper_settings(), "liver (paper settings)");
    run_and_check(c3t3, MB::Dihedral_and_radius_ratio_3(), MB::Dihedral_and_radius_ratio_3::default_threshold(),
                  params::default_values(), "liver (defaults)");
  }
  {
    // Every region refused: identical output.
    C3t3 c3t3 = mesh_sphere(0.15);
    const std::string before = dump(c3t3);
    MB::Backtracking_statistics st;
    CGAL::backtrack_optimize_mesh_3(c3t3, params::quality_measure(Constant_measure()).quality_threshold(0.5)
                                            .statistics(&st));
    MB_CHECK(st.number_of_regions_tried > 0);
    MB_CHECK(st.number_of_regions_remeshed == 0);
    MB_CHECK(st.number_of_regions_refused() == st.number_of_regions_tried);
    MB_CHECK_MSG(dump(c3t3) == before, "a run with every region refused changed the mesh");
  }
  {
    // A visitor that stops after k regions leaves a valid mesh; the time limit too.
    C3t3 c3t3 = mesh_sphere(0.12);
    Stopping_visitor vis(5);
    const double dthr = MB::Dihedral_and_radius_ratio_3::default_threshold();
    mb_test::C3T3_snapshot<C3t3, MB::Dihedral_and_radius_ratio_3> before(c3t3, MB::Dihedral_and_radius_ratio_3(), dthr);
    MB::Backtracking_statistics st;
    const auto code = CGAL::backtrack_optimize_mesh_3(c3t3, params::visitor(std::ref(vis)).statistics(&st));
    MB_CHECK(code == CGAL::TIME_LIMIT_REACHED);
    MB_CHECK(vis.attempted == 5);
    MB_CHECK(st.number_of_regions_tried == 4);
    MB_CHECK(vis.accepted + vis.refused == 4);
    mb_test::check_after(c3t3, before, MB::Dihedral_and_radius_ratio_3(), dthr, st, false);
    const auto code2 = CGAL::backtrack_optimize_mesh_3(c3t3, params::maximum_running_time(1e-9));
    MB_CHECK(code2 == CGAL::TIME_LIMIT_REACHED || code2 == CGAL::BOUND_REACHED);
    mb_test::check_triangulation(c3t3.triangulation());
  }
  centroid_on_facet_plane();
  test_relocation_and_raised_rounds();
  test_boundary_tolerance();
#ifdef CGAL_LINKED_WITH_TBB
  test_parallel();
#else
  std::cout << "parallel mode not tested: built without TBB" << std::endl;
#endif
  std::cout << "done" << std::endl;
  return EXIT_SUCCESS;
}
