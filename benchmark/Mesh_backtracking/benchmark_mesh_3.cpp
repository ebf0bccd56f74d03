// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers
//
// The Mesh_3 part of the benchmark: builds an input with make_mesh_3 (no perturbation, no
// exudation, fixed seed), then runs every configuration (CGAL's optimizers, back-tracking and
// their chains) on a copy of that very mesh, each step in a child process of its own so that
// its time and peak memory are its alone; and the scaling run on an implicit sphere.
//
// Each configuration writes one line of JSON (see benchmark_common.h) to the file given by
// --out; run_benchmark.sh turns them into RESULTS.md, CSV, JSON and pictures.

#include "benchmark_common.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Image_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
// With TBB, CGAL 5.5's Slivers_exuder.h (exude_mesh_3.h) uses the worksharing data structures
// without including their header.
#include <CGAL/Mesh_3/Worksharing_data_structures.h>
#include <CGAL/IO/File_medit.h>
#include <CGAL/exude_mesh_3.h>
#include <CGAL/lloyd_optimize_mesh_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/odt_optimize_mesh_3.h>
#include <CGAL/perturb_mesh_3.h>
#include <CGAL/version.h>

#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/backtrack_optimize_mesh_3.h>

#include <mesh_makers.h>

#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace mb_bench;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_3 Point;

typedef CGAL::Mesh_polyhedron_3<K>::type Polyhedron;
typedef CGAL::Polyhedral_mesh_domain_with_features_3<K> Poly_domain;
typedef CGAL::Mesh_triangulation_3<Poly_domain>::type Poly_tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Poly_tr, Poly_domain::Corner_index, Poly_domain::Curve_index> Poly_c3t3;

typedef CGAL::Labeled_mesh_domain_3<K> Labeled_domain;
typedef CGAL::Mesh_triangulation_3<Labeled_domain>::type Labeled_tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Labeled_tr> Labeled_c3t3;

namespace params = CGAL::Mesh_backtracking::parameters;

// ---------------------------------------------------------------------------------------------
// Settings of CGAL's optimizers
// ---------------------------------------------------------------------------------------------

struct Optimizer_settings
{
  double lloyd_odt_time_limit = 60.;   // seconds; other parameters at CGAL's defaults
  double perturb_time_limit = 0.;      // 0: CGAL's default (none)
  double exude_time_limit = 0.;        // 0: CGAL's default (none)
};

std::string describe_step(const std::string& step, const Optimizer_settings& o)
{
  std::ostringstream os;
  if(step == "lloyd" || step == "odt")
    os << step << "_optimize_mesh_3(time_limit=" << o.lloyd_odt_time_limit
       << ", max_iteration_number=0, convergence=0.02, freeze_bound=0.01, do_freeze=true)";
  else if(step == "perturb")
    os << "perturb_mesh_3(time_limit=" << o.perturb_time_limit << ", sliver_bound=0)";
  else if(step == "exude")
    os << "exude_mesh_3(time_limit=" << o.exude_time_limit << ", sliver_bound=0)";
  else if(step == "bt_paper")
    os << "backtrack_optimize_mesh_3(paper_settings())";
  else if(step == "bt")
    os << "backtrack_optimize_mesh_3(default_values())";
  else if(step == "bt_parallel")
    os << "backtrack_optimize_mesh_3<CGAL::Parallel_tag>(default_values()), " << benchmark_threads() << " threads";
  else if(step == "bt_dihedral")
    os << "backtrack_optimize_mesh_3(quality_measure(Minimum_dihedral_angle_3()))";
  else if(step == "bt_raised")
    os << "backtrack_optimize_mesh_3(final_quality_threshold(0.4))";
  else if(step == "bt_targets")
    os << "backtrack_optimize_mesh_3(target_minimum_dihedral_angle(30).target_maximum_dihedral_angle(140))";
  else if(step == "bt_tolerance")
    os << "backtrack_optimize_mesh_3(final_quality_threshold(0.5).boundary_mode(Boundary_mode::TOLERANCE)"
          ".boundary_tolerance(1e-3))";
  else
    os << step;
  return os.str();
}

// One optimization step on `c3t3`; fills `rec` with what the step tells.
template <class C3T3, class Domain>
void run_step(const std::string& step, C3T3& c3t3, const Domain& domain, const Optimizer_settings& o, Record& rec)
{
  CGAL::Mesh_optimization_return_code code = CGAL::BOUND_REACHED;
  bool has_code = true;
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
  namespace cp = CGAL::parameters;
  if(step == "lloyd")
    code = CGAL::lloyd_optimize_mesh_3(c3t3, domain, cp::time_limit(o.lloyd_odt_time_limit));
  else if(step == "odt")
    code = CGAL::odt_optimize_mesh_3(c3t3, domain, cp::time_limit(o.lloyd_odt_time_limit));
  else if(step == "perturb")
    code = CGAL::perturb_mesh_3(c3t3, domain, cp::time_limit(o.perturb_time_limit));
  else if(step == "exude")
    code = CGAL::exude_mesh_3(c3t3, cp::time_limit(o.exude_time_limit));
#else
  namespace cp = CGAL::parameters;
  if(step == "lloyd")
    code = CGAL::lloyd_optimize_mesh_3(c3t3, domain, cp::time_limit = o.lloyd_odt_time_limit);
  else if(step == "odt")
    code = CGAL::odt_optimize_mesh_3(c3t3, domain, cp::time_limit = o.lloyd_odt_time_limit);
  else if(step == "perturb")
    code = CGAL::perturb_mesh_3(c3t3, domain, cp::time_limit = o.perturb_time_limit);
  else if(step == "exude")
    code = CGAL::exude_mesh_3(c3t3, cp::time_limit = o.exude_time_limit);
#endif
  else if(step == "bt" || step == "bt_paper" || step == "bt_dihedral" || step == "bt_parallel" || step == "bt_raised" ||
          step == "bt_targets" || step == "bt_tolerance") {
    MB::Backtracking_statistics st;
    if(step == "bt")
      code = CGAL::backtrack_optimize_mesh_3(c3t3, domain, params::default_values().statistics(&st));
    else if(step == "bt_parallel")
      code = backtrack_in_parallel(c3t3, params::default_values().statistics(&st));
    else if(step == "bt_dihedral")
      code = CGAL::backtrack_optimize_mesh_3(
        c3t3, domain, params::quality_measure(MB::Minimum_dihedral_angle_3()).statistics(&st));
    else if(step == "bt_raised")
      code = CGAL::backtrack_optimize_mesh_3(c3t3, domain, params::final_quality_threshold(0.4).statistics(&st));
    else if(step == "bt_targets")
      code = CGAL::backtrack_optimize_mesh_3(
        c3t3, domain, params::target_minimum_dihedral_angle(30).target_maximum_dihedral_angle(140).statistics(&st));
    else if(step == "bt_tolerance")
      code = CGAL::backtrack_optimize_mesh_3(c3t3, domain,
                                             params::final_quality_threshold(0.5)
                                               .boundary_mode(MB::Boundary_mode::TOLERANCE)
                                               .boundary_tolerance(1e-3)
                                               .statistics(&st));
    else
      code = CGAL::backtrack_optimize_mesh_3(c3t3, domain, params::paper_settings().statistics(&st));
    add_statistics(rec, st);
  } else if(step == "none")
    has_code = false;
  else
    throw std::runtime_error("unknown step " + step);
  if(has_code) rec.add("return_code", MB::IO::return_code_name(code));
}

// The configurations, as a tree of steps: a node's configuration is the chain of steps from
// the root; each node runs in a child of its parent's process, on the parent's mesh.
struct Node
{
  std::string config; // name in the results
  std::string step;
  std::vector<Node> children;
};

std::vector<Node> configuration_tree()
{
  Node bt_after_pe{"perturb+exude+backtrack", "bt", {}};
  Node pe{"perturb+exude", "exude", {bt_after_pe}};
  Node p{"perturb", "perturb", {pe}};
  Node ope_bt{"odt+perturb+exude+backtrack", "bt", {}};
  Node ope{"odt+perturb+exude", "exude", {ope_bt}};
  Node op{"odt+perturb", "perturb", {ope}};
  Node odt{"odt", "odt", {op}};
  std::vector<Node> nodes = {Node{"none", "none", {}},
                             Node{"lloyd", "lloyd", {}},
                             odt,
                             p,
                             Node{"exude", "exude", {}},
                             Node{"backtrack (paper settings)", "bt_paper", {}},
                             Node{"backtrack (defaults)", "bt", {Node{"backtrack+backtrack (dihedral)", "bt_dihedral", {}}}},
                             Node{"backtrack (final threshold 0.4)", "bt_raised", {}},
                             Node{"backtrack (targets 30/140)", "bt_targets", {}},
                             Node{"backtrack (final threshold 0.5, boundary tolerance 1e-3)", "bt_tolerance", {}}};
  if(benchmark_has_parallel_mode()) nodes.push_back(Node{"backtrack (defaults, parallel)", "bt_parallel", {}});
  return nodes;
}

struct Context
{
  std::string group;    // "mesh3" or "scaling"
  std::string input;
  std::string criteria; // as text
  std::string out;      // the JSON-lines file
  Optimizer_settings optimizer;
  std::size_t input_cells = 0;
  double generation_time = 0.;
  // What the boundary allows: the smallest, over the facets in the complex, of the largest radius
  // ratio of a tetrahedron standing on the facet, and the number of facets below 0.35 (negative:
  // not computed).
  double boundary_alpha_bound = -1.;
  std::size_t boundary_triangles_below_035 = 0;
  // The same for the smallest dihedral angle (degrees), and the sharpest wedge of the boundary
  // (boundary_wedge_bound() in benchmark_common.h).
  double boundary_dihedral_bound = 180., boundary_wedge_bound = 180.;
};

template <class C3T3>
void compute_boundary_alpha_bound(const C3T3& c3t3, Context& ctx)
{
  const auto cp = c3t3.triangulation().geom_traits().construct_point_3_object();
  double bound = 1.;
  std::size_t below = 0;
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const auto cell = f->first;
    const int i = f->second;
    const auto a = cp(cell->vertex((i + 1) & 3)->point()), b = cp(cell->vertex((i + 2) & 3)->point()),
               c = cp(cell->vertex((i + 3) & 3)->point());
    const double r = best_radius_ratio_on(a, b, c);
    bound = (std::min)(bound, r);
    if(r < 0.35) ++below;
    ctx.boundary_dihedral_bound = (std::min)(ctx.boundary_dihedral_bound, best_dihedral_angle_on(a, b, c));
  }
  ctx.boundary_alpha_bound = bound;
  ctx.boundary_triangles_below_035 = below;
  Tet_soup soup;
  for(auto cell = c3t3.cells_in_complex_begin(); cell != c3t3.cells_in_complex_end(); ++cell) {
    Tet t;
    for(int k = 0; k < 4; ++k) {
      const auto p = cp(cell->vertex(k)->point());
      t[k] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    }
    soup.tets.push_back(t);
    soup.subdomains.push_back(static_cast<int>(c3t3.subdomain_index(cell)));
  }
  ctx.boundary_wedge_bound = boundary_wedge_bound(soup);
}

template <class C3T3>
std::string subdomain_count(const C3T3& c3t3)
{
  std::set<int> s;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    s.insert(static_cast<int>(c3t3.subdomain_index(c)));
  return std::to_string(s.size());
}

template <class C3T3>
void add_mesh_figures(Record& rec, const C3T3& c3t3)
{
  rec.add("vertices", std::size_t(c3t3.triangulation().number_of_vertices()))
    .add("facets_in_complex", std::size_t(c3t3.number_of_facets_in_complex()))
    .add("edges_in_complex", std::size_t(c3t3.number_of_edges_in_complex()))
    .add("corners", std::size_t(c3t3.number_of_vertices_in_complex()))
    .add("subdomains", subdomain_count(c3t3));
}

template <class C3T3, class Domain>
void run_tree(C3T3& c3t3, const Domain& domain, const std::vector<Node>& nodes, const std::string& chain,
              const std::string& chain_parameters, double chain_time, const Context& ctx)
{
  for(const Node& node : nodes) {
    const std::string steps = chain.empty() ? node.step : chain + "," + node.step;
    const std::string parameters = (chain_parameters.empty() ? "" : chain_parameters + "; ") + describe_step(node.step, ctx.optimizer);
    std::cerr << "  " << ctx.input << ": " << node.config << std::endl;
    const std::string error = run_in_child([&] {
      Record rec;
      rec.add("group", ctx.group).add("input", ctx.input).add("config", node.config).add("steps", steps)
        .add("parameters", parameters).add("criteria", ctx.criteria).add("input_cells", ctx.input_cells)
        .add("generation_time", ctx.generation_time);
      if(ctx.boundary_alpha_bound >= 0.)
        rec.add("boundary_alpha_bound", ctx.boundary_alpha_bound).add("boundary_triangles_below_035", ctx.boundary_triangles_below_035)
          .add("boundary_dihedral_bound", ctx.boundary_dihedral_bound).add("boundary_wedge_bound", ctx.boundary_wedge_bound);
      own_all_pages();
      Memory_probe mem;
      mem.start();
      const double c0 = cpu_time();
      const double t0 = now();
      run_step(node.step, c3t3, domain, ctx.optimizer, rec);
      const double t = now() - t0;
      const double cpu = cpu_time() - c0;
      mem.stop();
      rec.add("cpu_step", cpu);
      const MB::Quality_report report = MB::compute_quality_report(c3t3);
      rec.add("ok", true).add("time_step", t).add("time_chain", chain_time + t)
        .add("rss_before_kb", mem.rss_before_kb).add("peak_kb", mem.peak_kb).add("peak_delta_kb", mem.delta_kb())
        .add("peak_was_reset", mem.peak_was_reset);
      add_mesh_figures(rec, c3t3);
      rec.raw("quality_report", report_json(report));
      rec.append_to(ctx.out);
      std::cerr << "    " << report.number_of_elements << " cells, alpha min "
                << report.measure("radius_ratio").min << ", min dihedral " << report.min_angle << " deg, "
                << t << " s" << std::endl;
      run_tree(c3t3, domain, node.children, steps, parameters, chain_time + t, ctx);
    });
    if(!error.empty()) {
      std::cerr << "  " << ctx.input << ": " << node.config << " FAILED: " << error << std::endl;
      Record rec;
      rec.add("group", ctx.group).add("input", ctx.input).add("config", node.config).add("steps", steps)
        .add("parameters", parameters).add("criteria", ctx.criteria).add("ok", false).add("error", error);
      rec.append_to(ctx.out);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------------------------

struct Criteria_values
{
  double facet_angle = 25, facet_size = 0.1, facet_distance = 0.01, ratio = 3, cell_size = 0.1, edge_size = 0;
  std::string str() const
  {
    std::ostringstream os;
    os << "facet_angle=" << facet_angle << ", facet_size=" << facet_size << ", facet_distance=" << facet_distance
       << ", cell_radius_edge_ratio=" << ratio << ", cell_size=" << cell_size;
    if(edge_size > 0) os << ", edge_size=" << edge_size;
    return os.str();
  }
};

Criteria_values read_criteria(const Arguments& args)
{
  Criteria_values c;
  const std::vector<double> v = args.numbers("criteria");
  if(v.size() < 5) throw std::runtime_error("--criteria facet_angle,facet_size,facet_distance,ratio,cell_size[,edge_size]");
  c.facet_angle = v[0];
  c.facet_size = v[1];
  c.facet_distance = v[2];
  c.ratio = v[3];
  c.cell_size = v[4];
  if(v.size() > 5) c.edge_size = v[5];
  return c;
}

template <class C3T3, class Domain>
C3T3 generate(const Domain& domain, const Criteria_values& c, bool features, double& seconds)
{
  typedef CGAL::Mesh_criteria_3<typename C3T3::Triangulation> Criteria;
  CGAL::get_default_random() = CGAL::Random(0);
  const double t0 = now();
  C3T3 c3t3 = mb_test::make_raw_mesh<C3T3>(
    domain, mb_test::make_criteria<Criteria>(c.facet_angle, c.facet_size, c.facet_distance, c.ratio, c.cell_size, c.edge_size),
    features);
  seconds = now() - t0;
  return c3t3;
}

Polyhedron read_polyhedron(const std::string& path)
{
  Polyhedron p;
  std::ifstream in(path);
  if(!in || !(in >> p) || p.empty()) throw std::runtime_error("cannot read " + path);
  return p;
}

// Writes the boundary of the complex (facets in the complex) as OFF, for TetGen.
template <class C3T3>
void write_boundary_off(const C3T3& c3t3, const std::string& path)
{
  const auto cp = c3t3.triangulation().geom_traits().construct_point_3_object();
  std::map<typename C3T3::Vertex_handle, std::size_t> index;
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> tris;
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    auto c = f->first;
    int i = f->second;
    if(!c3t3.is_in_complex(c)) { const auto m = c3t3.triangulation().mirror_facet(*f); c = m.first; i = m.second; }
    std::array<std::size_t, 3> t;
    int k = 0;
    // Outward orientation from the inside cell c: vertices (i+1, i+2, i+3) with the usual parity.
    const int idx[3] = {(i + 1) & 3, (i + 2) & 3, (i + 3) & 3};
    for(int j : idx) {
      auto v = c->vertex(j);
      auto it = index.find(v);
      if(it == index.end()) { it = index.emplace(v, points.size()).first; points.push_back(cp(v->point())); }
      t[k++] = it->second;
    }
    if(i % 2 == 0) std::swap(t[0], t[1]);
    tris.push_back(t);
  }
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << points.size() << " " << tris.size() << " 0\n";
  for(const Point& p : points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  for(const auto& t : tris) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

template <class C3T3, class Domain>
int run_input(const Domain& domain, const Criteria_values& crit, bool features, const Arguments& args, Context ctx)
{
  double gen = 0.;
  C3T3 c3t3 = generate<C3T3>(domain, crit, features, gen);
  ctx.input_cells = c3t3.number_of_cells_in_complex();
  ctx.generation_time = gen;
  std::cerr << ctx.input << ": " << ctx.input_cells << " cells in " << gen << " s (" << ctx.criteria << ")" << std::endl;
  if(args.has("write-boundary-off")) write_boundary_off(c3t3, args.get("write-boundary-off"));
  compute_boundary_alpha_bound(c3t3, ctx);
  std::cerr << "  the boundary allows a radius ratio of at most " << ctx.boundary_alpha_bound << " ("
            << ctx.boundary_triangles_below_035 << " boundary triangles below 0.35), a minimum dihedral angle of at most "
            << ctx.boundary_dihedral_bound << " deg on its triangles; its sharpest wedge " << ctx.boundary_wedge_bound
            << " deg" << std::endl;
  if(args.has("write-medit")) {
    // The input, for runs of the command-line program on it (compare_versions.sh).
    std::ofstream out(args.get("write-medit"));
    out.precision(17);
    CGAL::IO::output_to_medit(out, c3t3);
    if(!out) throw std::runtime_error("cannot write " + args.get("write-medit"));
  }
  if(args.has("generate-only")) {
    const MB::Quality_report r = MB::compute_quality_report(c3t3);
    std::cout << ctx.input << " cells " << r.number_of_elements << " min dihedral " << r.min_angle
              << " alpha<0.1 " << r.alpha_below[0].count << std::endl;
    return 0;
  }
  run_tree(c3t3, domain, configuration_tree(), "", "", 0., ctx);
  return 0;
}

FT sphere_function(const Point& p) { return CGAL::squared_distance(p, Point(CGAL::ORIGIN)) - 1; }

Optimizer_settings read_optimizer_settings(const Arguments& args)
{
  Optimizer_settings o;
  o.lloyd_odt_time_limit = args.number("lloyd-odt-time-limit", o.lloyd_odt_time_limit);
  o.perturb_time_limit = args.number("perturb-time-limit", o.perturb_time_limit);
  o.exude_time_limit = args.number("exude-time-limit", o.exude_time_limit);
  return o;
}

} // namespace

int run_mesh_3_benchmark(const Arguments& args)
{
  Context ctx;
  ctx.group = "mesh3";
  ctx.input = args.get("input");
  ctx.out = args.get("out", "results.jsonl");
  ctx.optimizer = read_optimizer_settings(args);
  const Criteria_values crit = read_criteria(args);
  ctx.criteria = crit.str();
  const std::string data = args.get("data", mb_test::data_dir());

  if(ctx.input == "elephant" || ctx.input == "pinion" || ctx.input == "fandisk") {
    Polyhedron poly = read_polyhedron(data + "/meshes/" + ctx.input + ".off");
    Poly_domain domain(poly);
    const bool features = (ctx.input == "fandisk");
    if(features) {
      domain.detect_features();
      ctx.criteria += ", detect_features()";
    }
    return run_input<Poly_c3t3>(domain, crit, features, args, ctx);
  }
  if(ctx.input == "horizons") {
    Polyhedron inside = read_polyhedron(data + "/meshes/horizons.off");
    Polyhedron bounding = read_polyhedron(data + "/meshes/horizons-domain.off");
    Poly_domain domain(inside, bounding);
    domain.detect_features();
    ctx.criteria += ", horizons.off inside horizons-domain.off, detect_features()";
    return run_input<Poly_c3t3>(domain, crit, true, args, ctx);
  }
  if(ctx.input == "liver") {
    CGAL::Image_3 image;
    const std::string path = data + "/images/liver.inr.gz";
    if(!image.read(path)) throw std::runtime_error("cannot read " + path);
    CGAL::get_default_random() = CGAL::Random(0);
    Labeled_domain domain = Labeled_domain::create_labeled_image_mesh_domain(image);
    ctx.criteria += ", labeled image liver.inr.gz";
    return run_input<Labeled_c3t3>(domain, crit, false, args, ctx);
  }
  if(ctx.input == "sphere") {
    CGAL::get_default_random() = CGAL::Random(0);
    Labeled_domain domain = Labeled_domain::create_implicit_mesh_domain(
      std::function<FT(const Point&)>(sphere_function), K::Sphere_3(CGAL::ORIGIN, 4.));
    ctx.criteria += ", implicit unit sphere x^2+y^2+z^2-1, bounding sphere of radius 2";
    return run_input<Labeled_c3t3>(domain, crit, false, args, ctx);
  }
  // Any other closed surface, given as the path of an .off file (a domain no other row uses):
  // its inside, with its sharp edges protected when --detect-features is given.
  if(ctx.input.size() > 4 && ctx.input.compare(ctx.input.size() - 4, 4, ".off") == 0) {
    Polyhedron poly = read_polyhedron(ctx.input);
    Poly_domain domain(poly);
    const bool features = args.has("detect-features");
    if(features) {
      domain.detect_features();
      ctx.criteria += ", detect_features()";
    }
    return run_input<Poly_c3t3>(domain, crit, features, args, ctx);
  }
  throw std::runtime_error("unknown input " + ctx.input + " (a name of the benchmark, or the path of an .off file)");
}

// ---------------------------------------------------------------------------------------------
// Scaling: one sphere mesh; the floor (quality of every cell), back-tracking, exude, perturb
// ---------------------------------------------------------------------------------------------

int run_scaling_benchmark(const Arguments& args)
{
  Context ctx;
  ctx.group = "scaling";
  ctx.out = args.get("out", "scaling.jsonl");
  ctx.optimizer = read_optimizer_settings(args);
  const double h = args.number("cell-size", 0.1);
  Criteria_values crit;
  crit.facet_angle = 25;
  crit.facet_size = h;
  crit.facet_distance = h / 10.;
  crit.ratio = 3;
  crit.cell_size = h;
  ctx.criteria = crit.str() + ", implicit unit sphere";

  CGAL::get_default_random() = CGAL::Random(0);
  Labeled_domain domain = Labeled_domain::create_implicit_mesh_domain(
    std::function<FT(const Point&)>(sphere_function), K::Sphere_3(CGAL::ORIGIN, 4.));
  double gen = 0.;
  Labeled_c3t3 c3t3 = generate<Labeled_c3t3>(domain, crit, false, gen);
  ctx.input_cells = c3t3.number_of_cells_in_complex();
  ctx.generation_time = gen;
  ctx.input = "sphere-" + std::to_string(ctx.input_cells);
  std::cerr << "scaling: " << ctx.input_cells << " cells in " << gen << " s" << std::endl;
  const long mesh_rss = proc_status_kb("VmRSS");

  // The floor: one pass computing the quality of every cell in the complex, as the initial scan
  // of back-tracking does, with the default measure (and with the paper's measure, for the paper
  // settings); best of three.
  const std::string floor_error = run_in_child([&] {
    const auto cp = c3t3.triangulation().geom_traits().construct_point_3_object();
    auto scan = [&](auto measure, double threshold, std::size_t& below) {
      double best = 1e300;
      for(int rep = 0; rep < 3; ++rep) {
        const double t0 = now();
        below = 0;
        for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
          const double q = measure(cp(c->vertex(0)->point()), cp(c->vertex(1)->point()), cp(c->vertex(2)->point()),
                                   cp(c->vertex(3)->point()));
          if(q < threshold) ++below;
        }
        best = (std::min)(best, now() - t0);
      }
      return best;
    };
    own_all_pages();
    std::size_t below = 0, below_gamma = 0, below_dihedral = 0;
    const double t = scan(MB::Dihedral_and_radius_ratio_3(), MB::Dihedral_and_radius_ratio_3::default_threshold(), below);
    const double t_gamma = scan(MB::Normalized_gamma_3(), MB::Normalized_gamma_3::default_threshold(), below_gamma);
    const double t_dihedral = scan(MB::Minimum_dihedral_angle_3(), MB::Minimum_dihedral_angle_3::default_threshold(), below_dihedral);
    Record rec;
    rec.add("group", "scaling").add("input", ctx.input).add("config", "floor").add("steps", "floor")
      .add("parameters", "one pass of Dihedral_and_radius_ratio_3 (the default measure) over the cells in the complex, best of 3; "
                         "also Normalized_gamma_3 (paper) and Minimum_dihedral_angle_3")
      .add("criteria", ctx.criteria).add("input_cells", ctx.input_cells).add("generation_time", gen)
      .add("ok", true).add("time_step", t).add("time_chain", t).add("floor_ill", below)
      .add("floor_gamma_time", t_gamma).add("floor_gamma_ill", below_gamma)
      .add("floor_dihedral_time", t_dihedral).add("floor_dihedral_ill", below_dihedral)
      .add("mesh_rss_kb", mesh_rss);
    rec.append_to(ctx.out);
    std::cerr << "  floor " << t << " s (" << below << " below the threshold), gamma " << t_gamma << " s" << std::endl;
  });
  if(!floor_error.empty()) std::cerr << "floor failed: " << floor_error << std::endl;

  std::vector<Node> nodes = {Node{"backtrack (defaults)", "bt", {}}, Node{"backtrack (paper settings)", "bt_paper", {}},
                             Node{"perturb", "perturb", {}}, Node{"exude", "exude", {}}};
  if(benchmark_has_parallel_mode()) nodes.push_back(Node{"backtrack (defaults, parallel)", "bt_parallel", {}});
  run_tree(c3t3, domain, nodes, "", "", 0., ctx);

  // Profile of the hot path: back-tracking with the defaults under `perf record -g`.
  if(args.has("perf-output")) {
    const std::string perf_error = run_in_child([&] {
      MB::Backtracking_statistics st;
      own_all_pages();
      Perf_session perf(args.get("perf-output"));
      CGAL::backtrack_optimize_mesh_3(c3t3, params::default_values().statistics(&st));
      std::cerr << "  profiled back-tracking: " << st.time << " s" << std::endl;
    });
    if(!perf_error.empty()) std::cerr << "profile failed: " << perf_error << std::endl;
  }
  return 0;
}

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: " << argv[0] << " mesh3|scaling|tetgen --option value ...\n"
              << "  (run benchmark/Mesh_backtracking/run_benchmark.sh rather than this program)\n";
    return EXIT_FAILURE;
  }
  try {
    const std::string mode = argv[1];
    const Arguments args(argc, argv, 2);
    if(mode == "mesh3") return run_mesh_3_benchmark(args);
    if(mode == "scaling") return run_scaling_benchmark(args);
    if(mode == "tetgen") return run_tetgen_benchmark(args);
    std::cerr << "unknown mode " << mode << std::endl;
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
  }
  return EXIT_FAILURE;
}
