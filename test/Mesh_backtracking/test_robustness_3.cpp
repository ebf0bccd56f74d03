// Copyright (c) 2026 The Mesh_backtracking project.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Robustness of back-tracking on tetrahedral meshes, where inexact predicates would fail. Every
// run is checked for every invariant (robustness_3.h, triangulation_3_invariants.h): TDS valid,
// every finite cell positively oriented by an exact test (none inverted, none flat), boundary,
// interfaces, listed triangles, edges and corners unchanged, the volume of every subdomain the
// same exact number, worst quality not lower, no more ill-shaped cells, statistics and visitor
// calls that add up.
//
//   test_robustness_3 degenerate             near-degenerate geometry: integer slivers, exact
//                                            lattices (cospherical and coplanar everywhere, centroids
//                                            on facet planes), exactly cospherical points, coplanar
//                                            layers, coordinates around 1e-200 and 1e+200, a mesh
//                                            of 1e-3 elements 1e6 away from the origin
//   test_robustness_3 random [N] [SEED]      N random meshes and option sets (default 300, from
//                                            seed 1); a failure prints the seed of its case
//   test_robustness_3 interrupt [N] [SEED]   runs stopped by the visitor at a random region and by
//                                            time limits leave a valid mesh
//   test_robustness_3 decisions              the acceptance of regions: raised rounds never add cells
//                                            below an earlier round's threshold, a measure that
//                                            returns NaN is refused with an exception
//   test_robustness_3 engine                 the cavity engine called directly on a hand-built mesh
//                                            (a sliver in a cube of points) and on hand-made
//                                            boundaries that are balls or not
#include "robustness_3.h"
#include <CGAL/Real_timer.h>
#include "test_check.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <type_traits>
#include <unordered_set>
#include <utility>
#include <vector>

namespace MB = CGAL::Mesh_backtracking;
typedef std::array<double, 3> Pt;
typedef std::mt19937_64 Rng;
typedef mb_test::Robust_kernel::Point_3 Robust_kernel_point;

// ---------------------------------------------------------------------------------------------
// Point sets
// ---------------------------------------------------------------------------------------------

// An n x n x n lattice of spacing `h`, every point moved by an integer in [-k, k] on each axis:
// integer coordinates, nearly cospherical quadruples everywhere, hence slivers.
std::vector<Pt> integer_slivers(Rng& rng, int n, int h, int k)
{
  std::uniform_int_distribution<int> d(-k, k);
  std::vector<Pt> r;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int l = 0; l < n; ++l) r.push_back({double(h * i + d(rng)), double(h * j + d(rng)), double(h * l + d(rng))});
  return r;
}

// An exact integer lattice of boxes 1 x 1 x `dz`: every box's 8 vertices are cospherical, every
// face's 4 coplanar; with dz > 1 the boxes' tetrahedra are ill-shaped.
std::vector<Pt> exact_lattice(int n, int dz)
{
  std::vector<Pt> r;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int l = 0; l < n; ++l) r.push_back({double(i), double(j), double(dz * l)});
  return r;
}

// Every integer point of the sphere x^2 + y^2 + z^2 = r2 (exactly cospherical), and integer
// points inside it.
std::vector<Pt> cospherical(Rng& rng, int r2, int inside)
{
  std::vector<Pt> r;
  const int m = static_cast<int>(std::sqrt(double(r2))) + 1;
  for(int x = -m; x <= m; ++x)
    for(int y = -m; y <= m; ++y)
      for(int z = -m; z <= m; ++z)
        if(x * x + y * y + z * z == r2) r.push_back({double(x), double(y), double(z)});
  std::uniform_int_distribution<int> d(-m, m);
  while(inside > 0) {
    const int x = d(rng), y = d(rng), z = d(rng);
    if(4 * (x * x + y * y + z * z) < r2) {
      r.push_back({double(x), double(y), double(z)});
      --inside;
    }
  }
  return r;
}

// Points with integer coordinates on a few planes z = 0, 1, 2, ...: coplanar sets and thin cells.
std::vector<Pt> coplanar_layers(Rng& rng, int layers, int per_layer, int size)
{
  std::uniform_int_distribution<int> d(0, size);
  std::vector<Pt> r;
  for(int z = 0; z < layers; ++z)
    for(int i = 0; i < per_layer; ++i) r.push_back({double(d(rng)), double(d(rng)), double(z)});
  return r;
}

// Uniform points in the unit cube.
std::vector<Pt> uniform_points(Rng& rng, int n)
{
  std::uniform_real_distribution<double> d(0., 1.);
  std::vector<Pt> r;
  for(int i = 0; i < n; ++i) r.push_back({d(rng), d(rng), d(rng)});
  return r;
}

// A lattice of spacing 1 with every point moved by up to `jitter` on each axis.
std::vector<Pt> jittered_lattice(Rng& rng, int n, double jitter)
{
  std::uniform_real_distribution<double> d(-jitter, jitter);
  std::vector<Pt> r;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int l = 0; l < n; ++l) r.push_back({i + d(rng), j + d(rng), l + d(rng)});
  return r;
}

std::vector<Pt> transformed(std::vector<Pt> pts, double scale, double offset)
{
  for(auto& p : pts)
    for(double& c : p) c = c * scale + offset;
  return pts;
}

// Planes through the middle of the points' box, scaled and moved with them.
std::vector<std::array<double, 4>> middle_planes(const std::vector<Pt>& pts, int count, Rng& rng)
{
  Pt lo = pts[0], hi = pts[0];
  for(const auto& p : pts)
    for(int d = 0; d < 3; ++d) {
      lo[d] = (std::min)(lo[d], p[d]);
      hi[d] = (std::max)(hi[d], p[d]);
    }
  std::normal_distribution<double> nd(0., 1.);
  std::uniform_real_distribution<double> t(0.3, 0.7);
  std::vector<std::array<double, 4>> r;
  for(int i = 0; i < count; ++i) {
    const Pt n = {nd(rng), nd(rng), nd(rng)};
    const double s = t(rng);
    double dd = 0.;
    for(int d = 0; d < 3; ++d) dd += n[d] * (lo[d] + s * (hi[d] - lo[d]));
    // The plane in the points' own scale: normal components divided by the extent.
    std::array<double, 4> pl = {n[0], n[1], n[2], dd};
    r.push_back(pl);
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Near-degenerate geometry
// ---------------------------------------------------------------------------------------------

MB::IO::Medit_mesh degenerate_case(const std::string& name, Rng& rng)
{
  mb_test::Listed_constraints listed{6, 6, 4};
  auto make = [&](const std::vector<Pt>& pts) {
    return mb_test::delaunay_mesh(pts, middle_planes(pts, 2, rng), listed, rng, name);
  };
  if(name == "integer_slivers") return make(integer_slivers(rng, 6, 10, 3));
  if(name == "exact_lattice") {
    // Planes through lattice points: centroids of the cavities' cells fall on them.
    const auto pts = exact_lattice(6, 3);
    return mb_test::delaunay_mesh(pts, {{1., 0., 0., 2.5}, {0., 1., 1., 7.}}, listed, rng, name);
  }
  if(name == "cospherical") return make(cospherical(rng, 169, 60));
  if(name == "coplanar_layers") return make(coplanar_layers(rng, 5, 40, 12));
  if(name == "tiny_1e-200") return make(transformed(integer_slivers(rng, 5, 10, 3), 1e-201, 0.));
  if(name == "huge_1e+200") return make(transformed(integer_slivers(rng, 5, 10, 3), 1e199, 0.));
  if(name == "offset_1e6") return make(transformed(jittered_lattice(rng, 6, 0.4), 1e-3, 1e6));
  if(name == "lattice_offset_1e6") return make(transformed(integer_slivers(rng, 5, 10, 3), 1e-4, 1e6));
  MB_CHECK_MSG(false, "unknown case " << name);
  return MB::IO::Medit_mesh();
}

mb_test::Run_options paper_like()
{
  mb_test::Run_options o;
  o.measure = 1;
  o.max_expansions = 10;
  o.placement = MB::Vertex_placement::CENTROID;
  o.region = MB::Initial_region::FACET_AND_EDGE_NEIGHBORS;
  o.requeue = o.from_boundary_vertex = o.expand_when_not_better = false;
  o.passes = 1;
  return o;
}

int test_degenerate()
{
  const std::vector<std::string> cases = {"integer_slivers", "exact_lattice",      "cospherical", "coplanar_layers",
                                          "tiny_1e-200",     "huge_1e+200",        "offset_1e6",  "lattice_offset_1e6"};
  std::size_t passed = 0;
  for(const std::string& name : cases) {
    Rng rng(7);
    const MB::IO::Medit_mesh mesh = degenerate_case(name, rng);
    MB_CHECK_MSG(!mesh.tetrahedra.empty(), name << ": no tetrahedra");
    // The defaults, the paper's settings, and the minimum dihedral angle with a high target.
    mb_test::Run_options dihedral;
    dihedral.measure = 2;
    dihedral.threshold = 0.4;
    // Every cell ill-shaped, centroid placement: the cavities of the exact lattice are symmetric,
    // so their centroids lie exactly on planes of boundary facets.
    mb_test::Run_options all_ill;
    all_ill.threshold = 0.95;
    all_ill.placement = MB::Vertex_placement::CENTROID;
    all_ill.from_boundary_vertex = false;
    // The edge and multi-face removals first, and the vertex removals after the passes, at a
    // high threshold.
    mb_test::Run_options edges;
    edges.remove_edges = true;
    edges.remove_faces = true;
    edges.remove_vertices = true;
    edges.threshold = 0.4;
    const std::vector<std::pair<std::string, mb_test::Run_options>> runs = {
      {"defaults", mb_test::Run_options()}, {"paper", paper_like()}, {"dihedral 0.4", dihedral},
      {"all ill, centroid", all_ill}, {"edge, face and vertex removal 0.4", edges}};
    std::size_t remeshed = 0, ill = 0;
    for(const auto& run : runs) {
      CGAL::Mesh_backtracking::test::failure_context() = name + ", " + run.first + ": " + run.second.describe();
      const mb_test::Run_result r = mb_test::optimize_and_check(mesh, run.second);
      MB_CHECK_MSG(r.built, name << ": the mesh was refused");
      std::cout << name << " (" << run.first << "): " << r.cells << " cells, ill " << r.ill_before << " -> "
                << r.ill_after << ", worst " << r.worst_before << " -> " << r.worst_after << ", " << r.remeshed
                << " regions re-meshed" << std::endl;
      remeshed += r.remeshed;
      ill += r.ill_before;
    }
    // Each case is bad enough to make the optimizer work: the checks above saw real changes.
    MB_CHECK_MSG(ill > 0 && remeshed > 0, name << ": nothing to do (" << ill << " ill cells, " << remeshed
                                               << " regions re-meshed)");
    ++passed;
  }
  // Scale invariance: the same mesh scaled by 2^-664 (about 1e-200) and 2^664 (about 1e+200), an
  // exact scaling, gives the same run: the same regions, the same counts, the same qualities.
  {
    Rng rng(11);
    const std::vector<Pt> pts = integer_slivers(rng, 5, 10, 3);
    const auto planes = middle_planes(pts, 2, rng);
    std::vector<mb_test::Run_result> results;
    for(int e : {0, -664, 664}) {
      const double f = std::ldexp(1., e);
      std::vector<std::array<double, 4>> pl = planes;
      for(auto& q : pl) q[3] *= f;
      Rng crng(12);
      const MB::IO::Medit_mesh mesh =
        mb_test::delaunay_mesh(transformed(pts, f, 0.), pl, mb_test::Listed_constraints{6, 6, 4}, crng, "scaled");
      for(const mb_test::Run_options& o : {mb_test::Run_options(), paper_like()}) {
        CGAL::Mesh_backtracking::test::failure_context() = "scale 2^" + std::to_string(e) + ": " + o.describe();
        results.push_back(mb_test::optimize_and_check(mesh, o));
      }
    }
    for(std::size_t i = 2; i < results.size(); ++i) {
      const mb_test::Run_result &a = results[i % 2], &b = results[i];
      CGAL::Mesh_backtracking::test::failure_context() = "scale invariance, run " + std::to_string(i);
      MB_CHECK_EQUAL(a.cells, b.cells);
      MB_CHECK_EQUAL(a.ill_before, b.ill_before);
      MB_CHECK_EQUAL(a.ill_after, b.ill_after);
      MB_CHECK_EQUAL(a.remeshed, b.remeshed);
      MB_CHECK_EQUAL(a.worst_before, b.worst_before);
      MB_CHECK_EQUAL(a.worst_after, b.worst_after);
    }
    std::cout << "scale 2^-664, 1, 2^664: the same runs (defaults: ill " << results[0].ill_before << " -> "
              << results[0].ill_after << ", " << results[0].remeshed << " regions re-meshed)" << std::endl;
    ++passed;
  }
  std::cout << passed << " degenerate cases passed" << std::endl;
  return EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
// Random property tests
// ---------------------------------------------------------------------------------------------

// A random mesh: the kind of point set, its size, scale and offset, the subdomains and the listed
// constraints are drawn from the seed.
MB::IO::Medit_mesh random_mesh(Rng& rng, std::string& kind)
{
  std::uniform_int_distribution<int> kinds(0, 4);
  std::vector<Pt> pts;
  switch(kinds(rng)) {
  case 0:
    kind = "uniform";
    pts = uniform_points(rng, std::uniform_int_distribution<int>(8, 250)(rng));
    break;
  case 1:
    kind = "jittered lattice";
    pts = jittered_lattice(rng, std::uniform_int_distribution<int>(2, 6)(rng),
                           std::uniform_real_distribution<double>(0., 0.45)(rng));
    break;
  case 2:
    kind = "integer slivers";
    pts = integer_slivers(rng, std::uniform_int_distribution<int>(3, 5)(rng), 10, 3);
    break;
  case 3:
    kind = "coplanar layers";
    pts = coplanar_layers(rng, std::uniform_int_distribution<int>(2, 5)(rng), 25, 10);
    break;
  default:
    kind = "cospherical";
    pts = cospherical(rng, 81, std::uniform_int_distribution<int>(0, 30)(rng));
    break;
  }
  const int e = std::uniform_int_distribution<int>(-3, 3)(rng);
  const double offset = std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? 1e3 : 0.;
  pts = transformed(pts, std::pow(10., 2 * e), offset);
  const int planes = std::uniform_int_distribution<int>(0, 2)(rng);
  mb_test::Listed_constraints listed{std::uniform_int_distribution<std::size_t>(0, 10)(rng),
                                     std::uniform_int_distribution<std::size_t>(0, 8)(rng),
                                     std::uniform_int_distribution<std::size_t>(0, 6)(rng)};
  kind += ", scale 1e" + std::to_string(2 * e) + (offset > 0 ? ", offset 1e3" : "");
  return mb_test::delaunay_mesh(pts, middle_planes(pts, planes, rng), listed, rng, kind);
}

int test_random(std::size_t count, std::uint64_t first_seed, bool interrupt)
{
  std::size_t checked = 0, flat = 0, cells = 0, remeshed = 0, ill_before = 0, ill_after = 0, stopped = 0;
  for(std::uint64_t seed = first_seed; seed < first_seed + count; ++seed) {
    Rng rng(seed);
    std::string kind;
    const MB::IO::Medit_mesh mesh = random_mesh(rng, kind);
    mb_test::Run_options o = mb_test::random_run_options(rng);
    if(interrupt) {
      // Stopped by the visitor at a random region, or by a short time limit.
      if(std::uniform_int_distribution<int>(0, 1)(rng)) o.stop_after = std::uniform_int_distribution<std::size_t>(1, 40)(rng);
      else o.time_limit = std::pow(10., std::uniform_real_distribution<double>(-6., -2.)(rng));
    } else if(std::uniform_int_distribution<int>(0, 4)(rng) == 0) {
      o.stop_after = std::uniform_int_distribution<std::size_t>(1, 20)(rng);
    }
    CGAL::Mesh_backtracking::test::failure_context() =
      "random case, seed " + std::to_string(seed) + " (rerun: test_robustness_3 " +
      (interrupt ? "interrupt" : "random") + " 1 " + std::to_string(seed) + "): " + kind + "; " + o.describe();
    if(mesh.tetrahedra.empty()) {
      ++flat; // the points span less than three dimensions
      continue;
    }
    const mb_test::Run_result r = mb_test::optimize_and_check(mesh, o);
    MB_CHECK_MSG(r.built, "a Delaunay mesh was refused by the builder");
    ++checked;
    cells += r.cells;
    remeshed += r.remeshed;
    ill_before += r.ill_before;
    ill_after += r.ill_after;
    if(o.stop_after != (std::numeric_limits<std::size_t>::max)() || o.time_limit > 0) ++stopped;
  }
  CGAL::Mesh_backtracking::test::failure_context().clear();
  std::cout << checked << " random meshes checked (" << flat << " flat point sets skipped, " << stopped
            << " runs interrupted), " << cells << " cells, " << remeshed << " regions re-meshed, ill cells "
            << ill_before << " -> " << ill_after << std::endl;
  // Not vacuous: the runs did change the meshes they checked.
  MB_CHECK(count < 20 || (checked > count / 2 && remeshed > 0 && ill_after < ill_before));
  return EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
// Decisions
// ---------------------------------------------------------------------------------------------

// The default measure on the canonical order: the test recounts the cells below a threshold
// with exactly the values the optimizer compared.
struct Canonical_measure
{
  static double default_threshold() { return 0.3; }
  double operator()(const Robust_kernel_point& p, const Robust_kernel_point& q, const Robust_kernel_point& r,
                    const Robust_kernel_point& s) const
  {
    const auto c = mb_test::canonical_order(std::array<Robust_kernel_point, 4>{p, q, r, s});
    return MB::Dihedral_and_radius_ratio_3()(c[0], c[1], c[2], c[3]);
  }
};

// The cells in the domain below `t`.
std::size_t cells_below(const mb_test::Robust_tr::Triangulation& tr, double t)
{
  std::size_t n = 0;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    if(c->subdomain_index() != 0 &&
       Canonical_measure()(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                           c->vertex(3)->point()) < t)
      ++n;
  return n;
}

// After each region, recounts the cells below the base threshold: never more than before it.
struct Base_count_visitor : MB::Default_visitor
{
  const mb_test::Robust_tr::Triangulation* tr;
  double base;
  std::size_t count, accepted = 0, raised = 0, violations = 0;
  bool region_accepted(const MB::Region_info& info)
  {
    ++accepted;
    if(info.seed_quality >= base) ++raised; // a region of a raised round (the others may be too)
    const std::size_t n = cells_below(*tr, base);
    if(n > count) {
      ++violations;
      std::cout << "  a region grown from a cell of quality " << info.seed_quality << " (worst old "
                << info.worst_old_quality << ", worst new " << info.worst_new_quality << ") took the cells below "
                << base << " from " << count << " to " << n << std::endl;
    }
    count = n;
    return true;
  }
};

// Raised rounds (final_quality_threshold) decide each region at every threshold of the run: a
// round at 0.35 that lifts a region's worst cell may not add a cell below 0.3. The meshes are
// Delaunay meshes of a jittered lattice and of integer slivers (many regions in the raised rounds).
int test_raised_rounds()
{
  std::size_t regions = 0, raised = 0, violations = 0;
  // A jittered lattice in the sequential mode, integer slivers in the parallel mode (each run
  // re-meshed some 190 regions, of which 8 to 11 added cells below 0.3, before every threshold of
  // the run was counted).
  for(int parallel = 0; parallel < 2; ++parallel) {
#ifndef CGAL_LINKED_WITH_TBB
    if(parallel) break;
#endif
    {
      const std::uint64_t seed = 1 + parallel;
      Rng rng(seed);
      const std::vector<Pt> pts = seed % 2 ? jittered_lattice(rng, 5, 0.3) : integer_slivers(rng, 5, 10, 3);
      const MB::IO::Medit_mesh mesh = mb_test::delaunay_mesh(pts, middle_planes(pts, 1, rng),
                                                             mb_test::Listed_constraints(), rng, "raised");
      mb_test::Robust_tr mt(mesh);
      for(double base : {0.3}) {
        Base_count_visitor vis;
        vis.tr = &mt.triangulation();
        vis.base = base;
        vis.count = cells_below(mt.triangulation(), base);
        const std::size_t before = vis.count;
        CGAL::Real_timer timer;
        timer.start();
        const auto np = MB::parameters::quality_measure(Canonical_measure())
                          .quality_threshold(base)
                          .final_quality_threshold(0.4)
                          .maximum_number_of_expansions(10)
                          .visitor(std::ref(vis));
#ifdef CGAL_LINKED_WITH_TBB
        if(parallel) CGAL::backtrack_optimize_mesh_3<CGAL::Parallel_tag>(mt.triangulation(), np);
        else
#endif
          CGAL::backtrack_optimize_mesh_3(mt.triangulation(), np);
        mb_test::check_tds(mt.triangulation());
        std::cout << "  seed " << seed << (parallel ? " parallel" : "") << ": " << mt.triangulation().number_of_finite_cells()
                  << " cells, " << vis.accepted << " regions, " << timer.time() << " s" << std::endl;
        MB_CHECK(cells_below(mt.triangulation(), base) <= before);
        regions += vis.accepted;
        raised += vis.raised;
        violations += vis.violations;
      }
    }
  }
  std::cout << "raised rounds: " << regions << " regions re-meshed (" << raised << " in raised rounds), "
            << violations << " added a cell below the base threshold" << std::endl;
  MB_CHECK_MSG(violations == 0, violations << " regions of raised rounds added cells below the base threshold");
  MB_CHECK(raised > 10); // not vacuous
  return EXIT_SUCCESS;
}

// A measure that returns NaN for the cells whose default quality is below `nan_below` (the
// ill-shaped ones, which NaN would hide from the threshold) or for every cell.
struct Nan_measure
{
  double nan_below;
  static double default_threshold() { return 0.3; }
  double operator()(const Robust_kernel_point& p, const Robust_kernel_point& q, const Robust_kernel_point& r,
                    const Robust_kernel_point& s) const
  {
    const double v = MB::Dihedral_and_radius_ratio_3()(p, q, r, s);
    return v < nan_below ? std::numeric_limits<double>::quiet_NaN() : v;
  }
};

// A measure that returns NaN makes the optimizer throw `Non_finite_quality_error` and leaves a
// valid mesh.
int test_nan_measure()
{
  std::size_t thrown = 0;
  for(double nan_below : {0.1, 2.}) {
    for(int parallel = 0; parallel < 2; ++parallel) {
#ifndef CGAL_LINKED_WITH_TBB
      if(parallel) break;
#endif
      Rng rng(5);
      const std::vector<Pt> pts = integer_slivers(rng, 5, 10, 3);
      mb_test::Robust_tr mt(mb_test::delaunay_mesh(pts, {}, mb_test::Listed_constraints(), rng, "nan"));
      const std::size_t cells = mt.triangulation().number_of_finite_cells();
      const auto np = MB::parameters::quality_measure(Nan_measure{nan_below});
      bool caught = false;
      try {
#ifdef CGAL_LINKED_WITH_TBB
        if(parallel) CGAL::backtrack_optimize_mesh_3<CGAL::Parallel_tag>(mt.triangulation(), np);
        else
#endif
          CGAL::backtrack_optimize_mesh_3(mt.triangulation(), np);
      } catch(const MB::Non_finite_quality_error& e) {
        caught = true;
        std::cout << "NaN below " << nan_below << (parallel ? ", parallel: " : ": ") << e.what() << std::endl;
        MB_CHECK(std::string(e.what()).find("nan") != std::string::npos);
      }
      MB_CHECK_MSG(caught, "a measure returning NaN below " << nan_below << " was accepted");
      mb_test::check_tds(mt.triangulation());
      MB_CHECK(cells > 0);
      thrown += caught;
    }
  }
  std::cout << thrown << " runs with a NaN measure refused" << std::endl;
  return EXIT_SUCCESS;
}

namespace MBI = CGAL::Mesh_backtracking::internal;
typedef mb_test::Robust_tr::Triangulation Robust_triangulation;
typedef Robust_triangulation::Cell_handle Robust_cell;
typedef Robust_triangulation::Vertex_handle Robust_vertex;
typedef Robust_triangulation::Facet Robust_facet;

bool is_interior(const Robust_triangulation& tr, Robust_vertex v)
{
  std::vector<Robust_cell> star;
  tr.incident_cells(v, std::back_inserter(star));
  for(Robust_cell c : star)
    if(tr.is_infinite(c)) return false;
  return true;
}

// The parallel mode keeps the refusal of a region only if no attempt of its seed read a cell that
// an earlier region of the batch changed (`is_stale_region()`). A seed makes up to seven attempts
// (the stars of its four vertices, then the initial regions): a cell of the star of its first
// vertex that its last attempt neither contains nor touches must make the refusal stale when
// it is deleted, and a cell that no attempt read must not.
int test_parallel_staleness()
{
  typedef CGAL::Constant_property_map<Robust_cell, bool> Selector;
  typedef CGAL::Constant_property_map<std::pair<Robust_vertex, Robust_vertex>, bool> Edges;
  typedef CGAL::Constant_property_map<Robust_vertex, bool> Vertices;
  typedef CGAL::Constant_property_map<Robust_facet, bool> Facets;
  typedef MBI::Triangulation_3_domain<Robust_triangulation, Selector, Edges, Vertices> Domain;
  typedef MBI::Tetrahedra_adaptor<Domain> Adaptor;
  typedef MBI::Cavity_engine<Adaptor, MB::Dihedral_and_radius_ratio_3> Engine;
  typedef std::unordered_set<Robust_cell, Engine::Element_hash> Set;

  Rng rng(3);
  mb_test::Robust_tr mt(
    mb_test::delaunay_mesh(integer_slivers(rng, 6, 10, 3), {}, mb_test::Listed_constraints(), rng, "staleness"));
  Robust_triangulation& tr = mt.triangulation();
  // Optimized first: the cells left ill-shaped are those whose every attempt is refused.
  CGAL::backtrack_optimize_mesh_3(tr, MB::parameters::quality_threshold(0.5).maximum_number_of_expansions(2));
  Domain domain(tr, Selector(true), static_cast<const Facets*>(nullptr), Edges(false), Vertices(false), false, false);
  Adaptor adaptor(domain);
  // The defaults of the entry point but a threshold of 0.5 and a step cap of 2: many refusals.
  MBI::Cavity_options o;
  o.threshold = 0.5;
  o.maximum_number_of_expansions = 2;
  o.initial_region = MB::Initial_region::FACET_NEIGHBORS;
  o.vertex_placement = MB::Vertex_placement::OPTIMIZED;
  o.remesh_from_boundary_vertex = o.expand_when_not_better = o.retry_other_initial_regions = true;
  o.relocate_vertices = true;
  Engine engine(adaptor, MB::Dihedral_and_radius_ratio_3(), o);
  Engine::Region_grower grower = engine.make_grower();

  std::vector<Robust_cell> cells;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) cells.push_back(c);
  std::size_t ill = 0, refused = 0, stale = 0, kept = 0;
  const Set none;
  for(Robust_cell seed : cells) {
    if(!(engine.quality(seed) < o.threshold)) continue;
    bool interior = true;
    for(int k = 0; k < 4; ++k) interior = interior && is_interior(tr, seed->vertex(k));
    if(!interior) continue; // every star is then read whole
    ++ill;
    MB::Region_info info;
    if(grower.grow(seed, info).first) continue;
    ++refused;
    // The cells of the last attempt and their neighbours.
    Set last, touched;
    for(Robust_cell c : grower.cells()) {
      last.insert(c);
      touched.insert(c);
      for(int j = 0; j < 4; ++j) touched.insert(c->neighbor(j));
    }
    // A cell of the first attempt (the star of the seed's first vertex) out of reach of the last.
    std::vector<Robust_cell> star;
    tr.incident_cells(seed->vertex(0), std::back_inserter(star));
    for(Robust_cell x : star) {
      if(touched.count(x) > 0) continue;
      const Set deleted = {x};
      MB_CHECK_MSG((MBI::is_stale_region(engine, grower, false, deleted, none)),
                   "the refusal of a region stands after a cell of its first attempt was deleted");
      ++stale;
      break;
    }
    // A cell that no attempt read nor touched.
    Set read;
    for(Robust_cell c : grower.cells_read()) {
      read.insert(c);
      for(int j = 0; j < 4; ++j) read.insert(c->neighbor(j));
    }
    for(Robust_cell y : cells)
      if(read.count(y) == 0) {
        const Set deleted = {y};
        MB_CHECK(!(MBI::is_stale_region(engine, grower, false, deleted, none)));
        ++kept;
        break;
      }
    if(stale >= 5 && kept >= 5) break;
  }
  std::cout << "parallel staleness: " << ill << " interior ill-shaped cells, " << refused << " refused regions grown, " << stale
            << " made stale by a cell of their first attempt, " << kept << " kept after a change elsewhere"
            << std::endl;
  MB_CHECK(stale > 0 && kept > 0); // not vacuous
  return EXIT_SUCCESS;
}

// The faces of a rebuilt cavity pair up (`star_faces_pair_up()`, checked in every build before a
// region is applied): on the boundaries of vertex stars of a real mesh, from a new vertex, from
// the star's own vertex and from a vertex of the boundary, they do; without a facet, with a
// facet twice, or on two boundaries that share an edge, they do not, and the region is refused.
int test_face_pairing()
{
  Rng rng(4);
  mb_test::Robust_tr mt(
    mb_test::delaunay_mesh(jittered_lattice(rng, 5, 0.3), {}, mb_test::Listed_constraints(), rng, "pairing"));
  Robust_triangulation& tr = mt.triangulation();
  typedef CGAL::Constant_property_map<Robust_cell, bool> Selector;
  typedef CGAL::Constant_property_map<std::pair<Robust_vertex, Robust_vertex>, bool> Edges;
  typedef CGAL::Constant_property_map<Robust_vertex, bool> Vertices;
  typedef CGAL::Constant_property_map<Robust_facet, bool> Facets;
  typedef MBI::Triangulation_3_domain<Robust_triangulation, Selector, Edges, Vertices> Domain;
  Domain domain(tr, Selector(true), static_cast<const Facets*>(nullptr), Edges(false), Vertices(false), false, false);
  const MBI::Tetrahedra_adaptor<Domain> adaptor(domain);
  std::vector<MBI::Face_key<3>> keys;
  std::size_t stars = 0, shared_edges = 0;
  auto boundary_of_star = [&](Robust_vertex v) {
    std::vector<Robust_cell> star;
    tr.incident_cells(v, std::back_inserter(star));
    std::vector<Robust_facet> b;
    for(Robust_cell c : star) b.push_back(Robust_facet(c, c->index(v)));
    return b;
  };
  std::vector<Robust_vertex> interior;
  for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    if(is_interior(tr, v)) interior.push_back(v);
  for(Robust_vertex v : interior) {
    const std::vector<Robust_facet> b = boundary_of_star(v);
    MB_CHECK(MBI::star_faces_pair_up(adaptor, b, Robust_vertex(), keys));
    MB_CHECK(MBI::star_faces_pair_up(adaptor, b, v, keys));
    const Robust_vertex w = b.front().first->vertex((b.front().second + 1) % 4); // on the boundary
    MB_CHECK(MBI::star_faces_pair_up(adaptor, b, w, keys));
    std::vector<Robust_facet> broken(b.begin() + 1, b.end());
    MB_CHECK(!MBI::star_faces_pair_up(adaptor, broken, Robust_vertex(), keys));
    MB_CHECK(!MBI::star_faces_pair_up(adaptor, broken, w, keys));
    broken = b;
    broken.push_back(b.front());
    MB_CHECK(!MBI::star_faces_pair_up(adaptor, broken, Robust_vertex(), keys));
    // Two stars whose boundaries share an edge but no facet (a boundary pinched along an edge).
    for(Robust_vertex u : interior) {
      Robust_cell ec;
      int ei, ej;
      if(u == v || tr.is_edge(u, v, ec, ei, ej)) continue;
      const std::vector<Robust_facet> bu = boundary_of_star(u);
      bool shares_edge = false, shares_facet = false;
      for(const Robust_facet& f : b)
        for(const Robust_facet& g : bu) {
          int common = 0;
          for(int i = 0; i < 4; ++i)
            if(i != f.second && g.first->has_vertex(f.first->vertex(i)) &&
               g.first->index(f.first->vertex(i)) != g.second)
              ++common;
          shares_edge = shares_edge || common == 2;
          shares_facet = shares_facet || common == 3;
        }
      if(!shares_edge || shares_facet) continue;
      broken = b;
      broken.insert(broken.end(), bu.begin(), bu.end());
      MB_CHECK(!MBI::star_faces_pair_up(adaptor, broken, Robust_vertex(), keys));
      ++shared_edges;
      break;
    }
    ++stars;
  }
  std::cout << "face pairing: " << stars << " vertex stars checked, " << shared_edges
            << " pairs of stars sharing an edge refused" << std::endl;
  MB_CHECK(stars > 10 && shared_edges > 0);
  return EXIT_SUCCESS;
}

// `random_seed` is not one of the package's names (nothing in the optimizers is random: ties are
// broken by the order of the scan and by the coordinates of points): the package's packs inherit
// CGAL's member, which ends the chain of the package's names like any other CGAL name the
// package does not read.
template <class T>
struct Is_package_pack : std::false_type {};
template <class T, class Tag, class Base>
struct Is_package_pack<MB::Named_function_parameters<T, Tag, Base>> : std::true_type {};
static_assert(Is_package_pack<decltype(MB::parameters::quality_threshold(0.3).verbose(true))>::value,
              "the package's names chain");
static_assert(!Is_package_pack<decltype(MB::parameters::quality_threshold(0.3).random_seed(1))>::value,
              "random_seed is read by nothing: it is not one of the package's named parameters");

int test_decisions()
{
  if(test_raised_rounds() != EXIT_SUCCESS) return EXIT_FAILURE;
  if(test_nan_measure() != EXIT_SUCCESS) return EXIT_FAILURE;
  if(test_parallel_staleness() != EXIT_SUCCESS) return EXIT_FAILURE;
  if(test_face_pairing() != EXIT_SUCCESS) return EXIT_FAILURE;
  return EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
// The cavity engine on a small hand-built tetrahedral mesh, called directly
// ---------------------------------------------------------------------------------------------

typedef CGAL::Constant_property_map<Robust_cell, bool> Engine_selector;
typedef CGAL::Constant_property_map<std::pair<Robust_vertex, Robust_vertex>, bool> Engine_edges;
typedef CGAL::Constant_property_map<Robust_vertex, bool> Engine_vertices;
typedef CGAL::Constant_property_map<Robust_facet, bool> Engine_facets;
typedef MBI::Triangulation_3_domain<Robust_triangulation, Engine_selector, Engine_edges, Engine_vertices> Engine_domain;
typedef MBI::Tetrahedra_adaptor<Engine_domain> Engine_adaptor;
typedef MBI::Cavity_engine<Engine_adaptor, MB::Dihedral_and_radius_ratio_3> Engine_3;

// The corners of the cube [0, 4]^3 and a sliver at its centre: S1 = (1, 2, 2 - e), S2 = (3, 2, 2 - e),
// S3 = (2, 1, 2 + e), S4 = (2, 3, 2 + e), e = 1/64, on the sphere of radius sqrt(1 + e^2) around
// (2, 2, 2), whose inside holds no other point: the sliver is a cell of the Delaunay
// tetrahedralization, with dihedral angles of 2 atan(2 e) = 3.6 degrees at S1S2 and S3S4 (0.051 of
// the regular tetrahedron's).
std::vector<Pt> cube_and_sliver()
{
  std::vector<Pt> pts;
  for(int i = 0; i < 8; ++i) pts.push_back({4. * (i & 1), 4. * ((i >> 1) & 1), 4. * ((i >> 2) & 1)});
  const double e = 1. / 64;
  for(const Pt& s : std::vector<Pt>{{1, 2, 2 - e}, {3, 2, 2 - e}, {2, 1, 2 + e}, {2, 3, 2 + e}}) pts.push_back(s);
  return pts;
}

bool has_point(Robust_cell c, const Pt& p)
{
  for(int k = 0; k < 4; ++k) {
    const auto& q = c->vertex(k)->point();
    if(q.x() == p[0] && q.y() == p[1] && q.z() == p[2]) return true;
  }
  return false;
}

CGAL::Exact_rational exact_volume(const Robust_triangulation& tr)
{
  CGAL::Exact_rational v = 0;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) v += mb_test::exact_cell_volume(tr, c);
  return v;
}

double worst_cell(const Robust_triangulation& tr, const Engine_3& engine)
{
  double w = (std::numeric_limits<double>::max)();
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) w = (std::min)(w, engine.quality(c));
  return w;
}

// The sliver's region, with the paper's options (a new vertex at the centroid) and with the
// defaults but the edge removal (relocation and fans included; no edge removal is accepted on this
// sliver, and the removals are checked by test_c3t3_implicit and the random runs): accepted; the new cells are the star of the apex over
// the region's boundary, every one positive (each boundary facet strictly visible from the apex,
// exact), better than the worst old cell; the triangulation is valid, every cell positive, the
// volume the same exact number (64); the counts of cells and vertices add up.
int test_engine_sliver()
{
  for(int defaults = 0; defaults < 2; ++defaults) {
    MB::test::failure_context() =
      std::string("engine 3D: the sliver, ") + (defaults ? "the defaults but the edge removal" : "the paper's options");
    Rng rng(1);
    mb_test::Robust_tr mt(mb_test::delaunay_mesh(cube_and_sliver(), {}, mb_test::Listed_constraints(), rng, "sliver"));
    Robust_triangulation& tr = mt.triangulation();
    MB_CHECK_EQUAL(tr.number_of_vertices(), std::size_t(12));
    Engine_domain domain(tr, Engine_selector(true), static_cast<const Engine_facets*>(nullptr), Engine_edges(false),
                         Engine_vertices(false), false, false);
    Engine_adaptor adaptor(domain);
    MBI::Cavity_options o;
    // The paper's run at 0.06, just above the sliver: at 0.3, the star of the centroid of its
    // region (17 cells) has a worst cell of 0.092 but more cells below 0.3 than the region had,
    // and is refused (NOT_BETTER).
    o.threshold = defaults ? 0.3 : 0.06;
    o.remove_edges = false;
    o.remove_faces = false;
    if(!defaults) {
      o.maximum_number_of_expansions = 10;
      o.initial_region = MB::Initial_region::FACET_AND_EDGE_NEIGHBORS;
      o.vertex_placement = MB::Vertex_placement::CENTROID;
      o.remesh_from_boundary_vertex = o.expand_when_not_better = o.retry_other_initial_regions = false;
      o.relocate_vertices = false;
    }
    Engine_3 engine(adaptor, MB::Dihedral_and_radius_ratio_3(), o);
    const std::vector<Pt> pts = cube_and_sliver();
    Robust_cell sliver;
    for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
      if(has_point(c, pts[8]) && has_point(c, pts[9]) && has_point(c, pts[10]) && has_point(c, pts[11])) sliver = c;
    MB_CHECK_MSG(sliver != Robust_cell(), "the sliver is not a cell of the Delaunay tetrahedralization");
    const double worst_before = worst_cell(tr, engine);
    MB_CHECK_EQUAL(worst_before, engine.quality(sliver));
    MB_CHECK_MSG(worst_before < 0.06, worst_before);
    const CGAL::Exact_rational volume_before = exact_volume(tr);
    MB_CHECK(volume_before == 64);
    const std::size_t cells_before = tr.number_of_finite_cells(), vertices_before = tr.number_of_vertices();

    Engine_3::Region_grower g = engine.make_grower();
    MB::Region_info info;
    const std::pair<bool, MB::Refusal_reason> res = g.grow(sliver, info);
    MB_CHECK_MSG(res.first, "refused: " << MB::to_string(res.second) << ", region of " << info.size << " cells after "
                                         << info.expansions << " expansions, worst old " << info.worst_old_quality
                                         << ", worst new " << info.worst_new_quality);
    MB_CHECK(std::find(g.cells().begin(), g.cells().end(), sliver) != g.cells().end());
    for(Robust_cell c : g.cells()) {
      MB_CHECK(!tr.is_infinite(c));
      MB_CHECK(std::find(g.cells_read().begin(), g.cells_read().end(), c) != g.cells_read().end());
    }
    const std::vector<Robust_facet> boundary = g.boundary();
    MB_CHECK(boundary.size() >= 4);
    // The boundary of the region is a ball's: its faces pair up, and the adaptor finds a ball.
    std::vector<MBI::Face_key<3>> keys;
    MB_CHECK(MBI::star_faces_pair_up(adaptor, boundary, Robust_vertex(), keys));
    Engine_adaptor::Topology topology;
    MB_CHECK(adaptor.check_topology(g.cells(), boundary, topology) == MBI::Cavity_topology::BALL);
    // Each boundary facet, its vertices in the order of its cell (the apex at index i).
    std::vector<std::array<Robust_vertex, 4>> facets;
    for(const Robust_facet& f : boundary) {
      std::array<Robust_vertex, 4> v;
      for(int k = 0; k < 4; ++k) v[k] = k == f.second ? Robust_vertex() : f.first->vertex(k);
      facets.push_back(v);
    }
    const std::size_t region_size = g.cells().size();

    std::vector<Robust_cell> created;
    std::size_t removed = 0;
    double worst_new = (std::numeric_limits<double>::max)();
    engine.apply(g, info, [&](Robust_cell) { ++removed; }, [&](Robust_cell c, double q) {
      created.push_back(c);
      worst_new = (std::min)(worst_new, q);
    });
    MB_CHECK_EQUAL(removed, region_size);
    MB_CHECK_EQUAL(worst_new, info.worst_new_quality);
    MB_CHECK(info.worst_new_quality > info.worst_old_quality);
    MB_CHECK_EQUAL(info.worst_old_quality, worst_before);
    MB_CHECK_EQUAL(engine.number_of_edge_removals(), std::size_t(0));
    // The apex: the vertex common to every new cell.
    Robust_vertex apex;
    for(int k = 0; k < 4; ++k) {
      const Robust_vertex v = created.front()->vertex(k);
      bool all = true;
      for(Robust_cell c : created) all = all && c->has_vertex(v);
      if(all) apex = v;
    }
    MB_CHECK(apex != Robust_vertex());
    const bool new_vertex = engine.number_of_vertices_created() == 1;
    MB_CHECK_EQUAL(engine.number_of_vertices_created() + engine.number_of_regions_without_new_vertex(), std::size_t(1));
    if(!defaults) MB_CHECK(new_vertex);
    std::size_t stars = 0;
    for(auto& v : facets) {
      if(std::find(v.begin(), v.end(), apex) != v.end()) continue; // stays on the boundary (a fan)
      ++stars;
      for(int k = 0; k < 4; ++k)
        if(v[k] == Robust_vertex()) v[k] = apex;
      MB_CHECK(CGAL::orientation(v[0]->point(), v[1]->point(), v[2]->point(), v[3]->point()) == CGAL::POSITIVE);
      bool found = false;
      for(Robust_cell c : created) {
        bool same = true;
        for(int k = 0; k < 4; ++k) same = same && c->has_vertex(v[k]);
        found = found || same;
      }
      MB_CHECK(found);
    }
    MB_CHECK_EQUAL(created.size(), stars);
    if(new_vertex) MB_CHECK_EQUAL(stars, boundary.size());
    std::vector<Robust_cell> around;
    tr.incident_cells(apex, std::back_inserter(around));
    if(new_vertex) MB_CHECK_EQUAL(around.size(), created.size());
    MB_CHECK(tr.is_valid());
    mb_test::check_triangulation(tr);
    MB_CHECK(exact_volume(tr) == volume_before);
    MB_CHECK_EQUAL(tr.number_of_finite_cells() + region_size, cells_before + created.size());
    MB_CHECK_EQUAL(tr.number_of_vertices() + engine.number_of_vertices_removed(),
                   vertices_before + engine.number_of_vertices_created());
    const double worst_after = worst_cell(tr, engine);
    MB_CHECK_MSG(worst_after > worst_before, worst_before << " -> " << worst_after);
    std::cout << "engine 3D, the sliver (" << (defaults ? "defaults" : "paper") << "): a region of " << region_size
              << " cells, " << boundary.size() << " boundary facets, " << info.expansions << " expansions, "
              << (new_vertex ? "a new vertex" : "a boundary vertex") << (engine.number_of_relocations() ? " (relocation)" : "")
              << ", " << engine.number_of_vertices_removed() << " vertices removed, worst " << worst_before << " -> "
              << worst_after << std::endl;
  }
  return EXIT_SUCCESS;
}

// Hand-made boundaries from the cells of the same mesh: the boundary of one cell and of two cells
// sharing a facet are balls (the faces of a star pair up, the adaptor finds a ball); one cell
// without one facet, two cells sharing only an edge (pinched along it: the edge is in four
// facets) are not, and their faces do not pair up; two cells sharing only a vertex (pinched at
// it, V - E + F = 7 - 12 + 8 = 3) are not a ball for the adaptor.
int test_engine_boundaries()
{
  MB::test::failure_context() = "engine 3D: hand-made boundaries";
  Rng rng(1);
  mb_test::Robust_tr mt(mb_test::delaunay_mesh(cube_and_sliver(), {}, mb_test::Listed_constraints(), rng, "boundaries"));
  Robust_triangulation& tr = mt.triangulation();
  Engine_domain domain(tr, Engine_selector(true), static_cast<const Engine_facets*>(nullptr), Engine_edges(false),
                       Engine_vertices(false), false, false);
  const Engine_adaptor adaptor(domain);
  std::vector<MBI::Face_key<3>> keys;
  Engine_adaptor::Topology topology;
  auto all_facets = [](Robust_cell c, std::vector<Robust_facet>& b) {
    for(int i = 0; i < 4; ++i) b.push_back(Robust_facet(c, i));
  };
  auto shared = [](Robust_cell a, Robust_cell b) {
    int n = 0;
    for(int k = 0; k < 4; ++k) n += b->has_vertex(a->vertex(k));
    return n;
  };
  std::vector<Robust_cell> cells;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) cells.push_back(c);
  std::size_t found[4] = {0, 0, 0, 0};
  for(Robust_cell a : cells) {
    std::vector<Robust_facet> one;
    all_facets(a, one);
    MB_CHECK(MBI::star_faces_pair_up(adaptor, one, Robust_vertex(), keys));
    MB_CHECK(adaptor.check_topology({a}, one, topology) == MBI::Cavity_topology::BALL);
    const std::vector<Robust_facet> open(one.begin() + 1, one.end());
    MB_CHECK(!MBI::star_faces_pair_up(adaptor, open, Robust_vertex(), keys));
    MB_CHECK(adaptor.check_topology({a}, open, topology) == MBI::Cavity_topology::NOT_A_BALL);
    for(Robust_cell b : cells) {
      if(b == a) continue;
      const int n = shared(a, b);
      if(n == 0) continue;
      std::vector<Robust_facet> two;
      if(n == 3) {
        // The boundary of the union: the six facets other than the shared one.
        for(int i = 0; i < 4; ++i) {
          if(a->neighbor(i) != b) two.push_back(Robust_facet(a, i));
          if(b->neighbor(i) != a) two.push_back(Robust_facet(b, i));
        }
        MB_CHECK_EQUAL(two.size(), std::size_t(6));
        MB_CHECK(MBI::star_faces_pair_up(adaptor, two, Robust_vertex(), keys));
        MB_CHECK(adaptor.check_topology({a, b}, two, topology) == MBI::Cavity_topology::BALL);
      } else {
        all_facets(a, two);
        all_facets(b, two);
        if(n == 2) MB_CHECK(!MBI::star_faces_pair_up(adaptor, two, Robust_vertex(), keys));
        MB_CHECK(adaptor.check_topology({a, b}, two, topology) == MBI::Cavity_topology::NOT_A_BALL);
      }
      ++found[n];
    }
  }
  std::cout << "engine 3D, boundaries of " << cells.size() << " cells: pairs of cells sharing a vertex " << found[1]
            << ", an edge " << found[2] << ", a facet " << found[3] << std::endl;
  MB_CHECK(found[1] > 0 && found[2] > 0 && found[3] > 0); // not vacuous
  return EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
// The driver's queue when the mesh reuses the handle of a deleted element
// ---------------------------------------------------------------------------------------------

// A scripted engine: elements are slots (handles are slot numbers, reused as a compact container
// reuses its free cells), each with a quality; a region grown from a seed deletes the elements the
// script names and creates elements in the freed slots, with the qualities the script gives.
struct Scripted_engine
{
  typedef int Element_handle;
  typedef std::hash<int> Element_hash;
  static constexpr int number_of_neighbors = 1;
  static constexpr bool has_local_decisions = false;
  struct Region_grower {};
  struct Step
  {
    int seed;
    std::vector<int> deleted;                      // besides the seed
    std::vector<std::pair<int, double>> created;   // slot, quality
  };

  std::vector<double> quality_of; // < 0: free slot
  std::vector<Step> script;
  std::vector<int> tried;         // the seeds, in the order the driver tried them
  std::size_t deleted = 0, created = 0;

  template <class F> void for_each_element(F f)
  {
    for(int i = 0; i < int(quality_of.size()); ++i)
      if(quality_of[i] >= 0) f(i, quality_of[i]);
  }
  template <class F> void for_each_changeable_element(F f)
  {
    for(int i = 0; i < int(quality_of.size()); ++i)
      if(quality_of[i] >= 0) f(i);
  }
  double quality(int h) const { return quality_of[h]; }
  int neighbor(int h, int) const { return h; }
  void set_threshold(double) {}
  template <class OnRemoved, class OnCreated>
  std::pair<bool, MB::Refusal_reason> try_region(int seed, MB::Region_info&, OnRemoved on_removed, OnCreated on_created)
  {
    tried.push_back(seed);
    for(const Step& s : script)
      if(s.seed == seed && quality_of[seed] >= 0) {
        std::vector<int> gone = s.deleted;
        gone.push_back(seed);
        for(int h : gone) {
          on_removed(h);
          quality_of[h] = -1;
          ++deleted;
        }
        for(const auto& c : s.created) {
          quality_of[c.first] = c.second;
          ++created;
          on_created(c.first, c.second);
        }
        return std::make_pair(true, MB::Refusal_reason::NOT_BETTER);
      }
    return std::make_pair(false, MB::Refusal_reason::NOT_BETTER);
  }
  std::size_t number_of_elements_deleted() const { return deleted; }
  std::size_t number_of_elements_created() const { return created; }
  std::size_t number_of_vertices_created() const { return 0; }
  std::size_t number_of_vertices_removed() const { return 0; }
  std::size_t number_of_regions_without_new_vertex() const { return 0; }
  std::size_t number_of_relocations() const { return 0; }
  std::size_t number_of_edge_removals() const { return 0; }
  std::size_t number_of_multi_face_removals() const { return 0; }
  std::size_t number_of_vertex_removals() const { return 0; }
  std::size_t number_of_boundary_vertex_moves() const { return 0; }
  static constexpr bool can_remove_vertices = false;
};

// Worst first, whatever the memory layout: the region of element 0 (0.01) deletes element 1
// (0.02) and creates, in the freed slots 0 and 1, a good element and an ill-shaped one (0.2). The
// driver must then take element 2 (0.05) before the new element 1 (0.2): the entry queued for the
// deleted element 1, at 0.02, is stale. (It took the new element first, at the place of the one
// it replaced, before the entries were numbered.)
int test_driver_reused_handles()
{
  MB::test::failure_context() = "driver: reused handles";
  Scripted_engine engine;
  engine.quality_of = {0.01, 0.02, 0.05, 0.9};
  engine.script.push_back(Scripted_engine::Step{0, {1}, {{0, 0.8}, {1, 0.2}}});
  MB::Default_visitor visitor;
  MBI::Driver_options o;
  o.threshold = 0.3;
  o.maximum_number_of_passes = 1;
  MBI::Driver<Scripted_engine, MB::Default_visitor> driver(engine, visitor, o);
  MB::Backtracking_statistics st;
  driver.run(st);
  const std::vector<int> expected = {0, 2, 1};
  MB_CHECK_MSG(engine.tried == expected, "the driver tried " << engine.tried.size() << " regions, in the order "
                                            << (engine.tried.size() > 1 ? engine.tried[1] : -1) << " second");
  MB_CHECK_EQUAL(st.number_of_regions_tried, std::size_t(3));
  MB_CHECK_EQUAL(st.number_of_elements_already_removed, std::size_t(1));
  std::cout << "driver: a reused handle is taken at its own quality (regions tried in the order 0, 2, 1)" << std::endl;
  return EXIT_SUCCESS;
}

int test_engine()
{
  if(test_engine_sliver() != EXIT_SUCCESS) return EXIT_FAILURE;
  if(test_engine_boundaries() != EXIT_SUCCESS) return EXIT_FAILURE;
  if(test_driver_reused_handles() != EXIT_SUCCESS) return EXIT_FAILURE;
  MB::test::failure_context().clear();
  return EXIT_SUCCESS;
}

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  const std::size_t count = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 300;
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  if(mode == "degenerate") return test_degenerate();
  if(mode == "random") return test_random(count, seed, false);
  if(mode == "interrupt") return test_random(count, seed, true);
  if(mode == "decisions") return test_decisions();
  if(mode == "engine") return test_engine();
  std::cerr << "usage: test_robustness_3 degenerate | random [N] [SEED] | interrupt [N] [SEED] | decisions | engine" << std::endl;
  return EXIT_FAILURE;
}
