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
#include "robustness_3.h"
#include "test_check.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace MB = CGAL::Mesh_backtracking;
typedef std::array<double, 3> Pt;
typedef std::mt19937_64 Rng;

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
    const std::vector<std::pair<std::string, mb_test::Run_options>> runs = {
      {"defaults", mb_test::Run_options()}, {"paper", paper_like()}, {"dihedral 0.4", dihedral},
      {"all ill, centroid", all_ill}};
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

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  const std::size_t count = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 300;
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  if(mode == "degenerate") return test_degenerate();
  if(mode == "random") return test_random(count, seed, false);
  if(mode == "interrupt") return test_random(count, seed, true);
  std::cerr << "usage: test_robustness_3 degenerate | random [N] [SEED] | interrupt [N] [SEED]" << std::endl;
  return EXIT_FAILURE;
}
