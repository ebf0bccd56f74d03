// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers
//
// The TetGen part of the benchmark: TetGen tetrahedralizes a surface (`-pgYQ`: no quality, or
// `-pq1.414gYQ`), the mesh is read with the package's MEDIT reader, and each peer runs on it in a
// child process: TetGen's own optimizer on the existing mesh, Gmsh's optimizer (C++ API, when
// built with it), back-tracking with the paper's settings and with the defaults. Each result is
// checked for the boundary: the boundary triangles, as coordinate triples, before and after.

#include "benchmark_common.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Mesh_backtracking/IO/medit.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/backtrack_optimize_mesh_3.h>

#ifdef MESH_BACKTRACKING_BENCHMARK_HAS_GMSH
#include <gmsh.h>
#endif

#include <CGAL/Mesh_backtracking/quality_measures.h>

#include <filesystem>
#include <set>
#include <fstream>
#include <iostream>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

using namespace mb_bench;
namespace MIO = CGAL::Mesh_backtracking::IO;
namespace params = CGAL::Mesh_backtracking::parameters;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef MIO::Medit_triangulation_3<K> Medit_tr;

Tet_soup soup_of(const MIO::Medit_mesh& m)
{
  Tet_soup s;
  for(std::size_t t = 0; t < m.tetrahedra.size(); ++t) {
    Tet tet;
    for(int i = 0; i < 4; ++i) tet[i] = m.vertices[m.tetrahedra[t][i]];
    s.tets.push_back(tet);
    s.subdomains.push_back(t < m.tetrahedron_references.size() ? m.tetrahedron_references[t] : 1);
  }
  return s;
}

Tet_soup soup_of(const Medit_tr& mt)
{
  Tet_soup s;
  const auto& tr = mt.triangulation();
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    if(c->subdomain_index() == 0) continue;
    Tet tet;
    for(int i = 0; i < 4; ++i) {
      const Point& p = c->vertex(i)->point();
      tet[i] = {p.x(), p.y(), p.z()};
    }
    s.tets.push_back(tet);
    s.subdomains.push_back(mt.reference_of_subdomain(c->subdomain_index()));
  }
  return s;
}

// A MEDIT file for Gmsh: the vertices, the boundary triangles (reference 1) and the tetrahedra,
// without the interior faces that TetGen lists (Gmsh would take them as surfaces).
MIO::Medit_mesh gmsh_input(const MIO::Medit_mesh& m)
{
  MIO::Medit_mesh g;
  g.vertices = m.vertices;
  g.vertex_references.assign(m.vertices.size(), 0);
  g.tetrahedra = m.tetrahedra;
  g.tetrahedron_references.assign(m.tetrahedra.size(), 1);
  std::map<std::array<std::size_t, 3>, std::pair<int, std::array<std::size_t, 3>>> faces;
  static const int f[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}; // outward for positive tets
  for(const auto& t : m.tetrahedra)
    for(const auto& fi : f) {
      std::array<std::size_t, 3> o = {t[fi[0]], t[fi[1]], t[fi[2]]};
      std::array<std::size_t, 3> k = o;
      std::sort(k.begin(), k.end());
      auto it = faces.find(k);
      if(it == faces.end()) faces.emplace(k, std::make_pair(1, o));
      else ++it->second.first;
    }
  for(const auto& e : faces)
    if(e.second.first == 1) {
      g.triangles.push_back(e.second.second);
      g.triangle_references.push_back(1);
    }
  return g;
}

struct Context
{
  std::string input;   // e.g. "elephant (tetgen -pY)"
  std::string surface; // the OFF file
  std::string tetgen_command;
  double tetgen_time = 0.;
  std::string out;
  std::size_t input_cells = 0;
  std::vector<Tri_key> boundary;
  // What the boundary triangles allow (best_apex_value() in benchmark_common.h).
  double boundary_alpha_bound = 1., boundary_dihedral_bound = 180.;
  double boundary_wedge_bound = 180.; // boundary_wedge_bound() in benchmark_common.h
  std::size_t boundary_triangles_alpha_below_01 = 0, boundary_triangles_dihedral_below_15 = 0;
};

void compute_boundary_bounds(Context& ctx)
{
  for(const Tri_key& t : ctx.boundary) {
    const Point a(t[0][0], t[0][1], t[0][2]), b(t[1][0], t[1][1], t[1][2]), c(t[2][0], t[2][1], t[2][2]);
    const double alpha = best_radius_ratio_on(a, b, c), angle = best_dihedral_angle_on(a, b, c);
    ctx.boundary_alpha_bound = (std::min)(ctx.boundary_alpha_bound, alpha);
    ctx.boundary_dihedral_bound = (std::min)(ctx.boundary_dihedral_bound, angle);
    if(alpha < 0.1) ++ctx.boundary_triangles_alpha_below_01;
    if(angle < 15.) ++ctx.boundary_triangles_dihedral_below_15;
  }
}

// Cells with a minimum dihedral angle below `degrees`: how many have a facet on the boundary of
// the input, and how many have their four vertices on it (what the boundary may not allow to fix).
void add_boundary_figures(Record& rec, const Context& ctx, const Tet_soup& soup, double degrees)
{
  std::set<Coords> bverts;
  for(const Tri_key& t : ctx.boundary) bverts.insert(t.begin(), t.end());
  static const int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  std::size_t with_facet = 0, all_vertices = 0, total = 0;
  for(const Tet& t : soup.tets) {
    auto p = [&](int i) { return Point(t[i][0], t[i][1], t[i][2]); };
    if(MB::Minimum_dihedral_angle_3::degrees(p(0), p(1), p(2), p(3)) >= degrees) continue;
    ++total;
    bool facet = false;
    for(const auto& f : faces) {
      Tri_key k = {t[f[0]], t[f[1]], t[f[2]]};
      std::sort(k.begin(), k.end());
      if(std::binary_search(ctx.boundary.begin(), ctx.boundary.end(), k)) facet = true;
    }
    if(facet) ++with_facet;
    if(bverts.count(t[0]) && bverts.count(t[1]) && bverts.count(t[2]) && bverts.count(t[3])) ++all_vertices;
  }
  const std::string d = std::to_string(int(degrees));
  rec.add("dihedral_below_" + d + "_with_boundary_facet", with_facet)
    .add("dihedral_below_" + d + "_all_vertices_on_boundary", all_vertices);
  (void)total;
}

void finish_record(Record& rec, const Context& ctx, const Tet_soup& soup, double t, const Memory_probe* mem)
{
  const MB::Quality_report report = soup_report<Point>(soup);
  add_boundary_figures(rec, ctx, soup, 15.);
  const std::vector<Tri_key> b = boundary_triangles(soup);
  const std::size_t missing = missing_triangles(ctx.boundary, b);
  rec.add("ok", true).add("time_step", t).add("time_chain", t).add("boundary_triangles_before", ctx.boundary.size())
    .add("boundary_triangles_after", b.size()).add("boundary_triangles_missing", missing)
    .add("boundary_kept", missing == 0 && b.size() == ctx.boundary.size());
  if(mem != nullptr)
    rec.add("rss_before_kb", mem->rss_before_kb).add("peak_kb", mem->peak_kb).add("peak_delta_kb", mem->delta_kb())
      .add("peak_was_reset", mem->peak_was_reset);
  rec.raw("quality_report", report_json(report));
  rec.append_to(ctx.out);
  std::cerr << "    " << report.number_of_elements << " cells, alpha min " << report.measure("radius_ratio").min
            << ", min dihedral " << report.min_angle << " deg, " << t << " s, boundary "
            << (missing == 0 && b.size() == ctx.boundary.size() ? "kept" : "changed (" + std::to_string(missing) + " missing)")
            << std::endl;
}

Record base_record(const Context& ctx, const std::string& config, const std::string& parameters)
{
  Record rec;
  rec.add("group", "tetgen").add("input", ctx.input).add("config", config).add("steps", config)
    .add("parameters", parameters).add("criteria", ctx.tetgen_command + " " + ctx.surface)
    .add("input_cells", ctx.input_cells).add("generation_time", ctx.tetgen_time)
    .add("boundary_alpha_bound", ctx.boundary_alpha_bound)
    .add("boundary_triangles_alpha_below_01", ctx.boundary_triangles_alpha_below_01)
    .add("boundary_dihedral_bound", ctx.boundary_dihedral_bound)
    .add("boundary_wedge_bound", ctx.boundary_wedge_bound)
    .add("boundary_triangles_dihedral_below_15", ctx.boundary_triangles_dihedral_below_15);
  return rec;
}

void report_failure(const Context& ctx, const std::string& config, const std::string& parameters, const std::string& error)
{
  std::cerr << "  " << ctx.input << ": " << config << " FAILED: " << error << std::endl;
  Record rec = base_record(ctx, config, parameters);
  rec.add("ok", false).add("error", error);
  rec.append_to(ctx.out);
}

// `mode`: 0 the paper's settings, 1 the defaults, 2 the defaults in parallel (CGAL::Parallel_tag),
// 3 the angle-only recipe (the defaults, then a second run with Minimum_dihedral_angle_3), 4 the
// target dihedral angles 30 and 140 degrees.
void run_backtracking(Medit_tr& mt, const Context& ctx, int mode)
{
  const bool paper = mode == 0;
  static const char* const configs[] = {"backtrack (paper settings)", "backtrack (defaults)",
                                        "backtrack (defaults, parallel)", "backtrack+backtrack (dihedral)",
                                        "backtrack (targets 30/140)"};
  const std::string config = configs[mode];
  const std::string constraints = " + the reader's constraint maps)";
  const std::string parameters =
    mode == 0   ? "backtrack_optimize_mesh_3(tr, paper_settings()" + constraints
    : mode == 1 ? "backtrack_optimize_mesh_3(tr, default_values()" + constraints
    : mode == 2 ? "backtrack_optimize_mesh_3<CGAL::Parallel_tag>(tr, default_values()" + constraints + ", " +
                    std::to_string(benchmark_threads()) + " threads"
    : mode == 4 ? "backtrack_optimize_mesh_3(tr, target_minimum_dihedral_angle(30).target_maximum_dihedral_angle(140)" +
                    constraints
                : "backtrack_optimize_mesh_3(tr, default_values()" + constraints +
                    ", then backtrack_optimize_mesh_3(tr, quality_measure(Minimum_dihedral_angle_3())" + constraints +
                    " (the statistics are the second run's)";
  std::cerr << "  " << ctx.input << ": " << config << std::endl;
  const std::string error = run_in_child([&] {
    Record rec = base_record(ctx, config, parameters);
    MB::Backtracking_statistics st;
    own_all_pages();
    Memory_probe mem;
    mem.start();
    const double c0 = cpu_time();
    const double t0 = now();
    CGAL::Mesh_optimization_return_code code;
    const auto with_constraints = [&](const auto& np) {
      return np.statistics(&st)
        .facet_is_constrained_map(mt.facet_is_constrained_map())
        .edge_is_constrained_map(mt.edge_is_constrained_map())
        .vertex_is_constrained_map(mt.vertex_is_constrained_map());
    };
    if(paper)
      code = CGAL::backtrack_optimize_mesh_3(mt.triangulation(), with_constraints(params::paper_settings()));
    else if(mode == 1)
      code = CGAL::backtrack_optimize_mesh_3(mt.triangulation(), with_constraints(params::default_values()));
    else if(mode == 2)
      code = backtrack_in_parallel(mt.triangulation(), with_constraints(params::default_values()));
    else if(mode == 4)
      code = CGAL::backtrack_optimize_mesh_3(
        mt.triangulation(), with_constraints(params::target_minimum_dihedral_angle(30).target_maximum_dihedral_angle(140)));
    else {
      CGAL::backtrack_optimize_mesh_3(mt.triangulation(), with_constraints(params::default_values()));
      code = CGAL::backtrack_optimize_mesh_3(mt.triangulation(),
                                             with_constraints(params::quality_measure(MB::Minimum_dihedral_angle_3())));
    }
    const double t = now() - t0;
    rec.add("cpu_step", cpu_time() - c0);
    mem.stop();
    rec.add("return_code", MB::IO::return_code_name(code));
    add_statistics(rec, st);
    rec.add("valid", mt.triangulation().is_valid());
    finish_record(rec, ctx, soup_of(mt), t, &mem);
  });
  if(!error.empty()) report_failure(ctx, config, parameters, error);
}

void run_tetgen_optimizer(const std::string& workdir, const std::string& prefix, const Context& ctx,
                          const std::string& options)
{
  const std::string config = "tetgen -r" + options;
  const std::string parameters = "tetgen -" + std::string("r") + options + "gQ on the .node/.ele/.face of the mesh (time of the whole program, with its I/O)";
  std::cerr << "  " << ctx.input << ": " << config << std::endl;
  namespace fs = std::filesystem;
  const std::string opt = prefix + "_opt";
  for(const char* ext : {".node", ".ele", ".face"})
    fs::copy_file(workdir + "/" + prefix + ".1" + ext, workdir + "/" + opt + ext, fs::copy_options::overwrite_existing);
  double t = 0., cpu = 0.;
  long rss = 0;
  const int status = run_program({"tetgen", "-r" + options + "gQ", opt}, t, rss, workdir, &cpu);
  if(status != 0) {
    report_failure(ctx, config, parameters, "tetgen exit status " + std::to_string(status));
    return;
  }
  try {
    const MIO::Medit_mesh m = MIO::read_medit_file(workdir + "/" + opt + ".1.mesh");
    Record rec = base_record(ctx, config, parameters);
    rec.add("peak_kb", rss).add("peak_is_whole_process", true).add("cpu_step", cpu);
    finish_record(rec, ctx, soup_of(m), t, nullptr);
  } catch(const std::exception& e) {
    report_failure(ctx, config, parameters, e.what());
  }
}

#ifdef MESH_BACKTRACKING_BENCHMARK_HAS_GMSH
void run_gmsh(const MIO::Medit_mesh& input, const std::string& workdir, const std::string& prefix, const Context& ctx,
              int niter)
{
  const std::string config = "gmsh optimize";
  const std::string parameters = "gmsh::model::mesh::optimize(\"\", force=true, niter=" + std::to_string(niter) +
                                 ") after gmsh::open() of the mesh (boundary triangles and tetrahedra)";
  std::cerr << "  " << ctx.input << ": " << config << std::endl;
  const std::string file = workdir + "/" + prefix + ".gmsh-input.mesh";
  MIO::write_mesh_file(file, gmsh_input(input));
  const std::string error = run_in_child([&] {
    Record rec = base_record(ctx, config, parameters);
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    gmsh::open(file);
    Memory_probe mem;
    mem.start();
    const double c0 = cpu_time();
    const double t0 = now();
    gmsh::model::mesh::optimize("", true, niter);
    const double t = now() - t0;
    rec.add("cpu_step", cpu_time() - c0);
    mem.stop();
    std::vector<std::size_t> node_tags;
    std::vector<double> coords, parametric;
    gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, true, false);
    std::unordered_map<std::size_t, Coords> nodes;
    for(std::size_t i = 0; i < node_tags.size(); ++i)
      nodes[node_tags[i]] = {coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]};
    std::vector<std::size_t> element_tags, element_nodes;
    gmsh::model::mesh::getElementsByType(4, element_tags, element_nodes);
    Tet_soup soup;
    for(std::size_t e = 0; e < element_tags.size(); ++e) {
      Tet tet;
      for(int i = 0; i < 4; ++i) tet[i] = nodes.at(element_nodes[4 * e + i]);
      soup.tets.push_back(tet);
    }
    gmsh::finalize();
    finish_record(rec, ctx, soup, t, &mem);
  });
  if(!error.empty()) report_failure(ctx, config, parameters, error);
}
#endif

} // namespace

int run_tetgen_benchmark(const Arguments& args)
{
  namespace fs = std::filesystem;
  Context ctx;
  ctx.out = args.get("out", "tetgen.jsonl");
  const std::string name = args.get("name");           // e.g. elephant
  const std::string surface = args.get("surface");     // the OFF file
  const std::string switches = args.get("switches", "pgYQ"); // TetGen's switches
  const std::string workdir = args.get("workdir", ".");
  const std::string label = args.get("label", switches);
  const std::string tetgen_optimizer = args.get("tetgen-optimizer", "Yq1000O9/7");
  const int gmsh_niter = int(args.number("gmsh-niter", 1));
  fs::create_directories(workdir);
  std::string prefix = name + "_" + label;
  std::replace(prefix.begin(), prefix.end(), '.', '_'); // TetGen reads a dot as an iteration number
  fs::copy_file(surface, workdir + "/" + prefix + ".off", fs::copy_options::overwrite_existing);
  ctx.input = name + " (tetgen " + label + ")";
  ctx.surface = fs::path(surface).filename().string();
  ctx.tetgen_command = "tetgen -" + switches;

  long rss = 0;
  const int status = run_program({"tetgen", "-" + switches, prefix + ".off"}, ctx.tetgen_time, rss, workdir);
  if(status != 0) throw std::runtime_error("tetgen failed on " + surface + " (status " + std::to_string(status) + ")");

  // Read with the package's MEDIT reader (CGAL::Mesh_backtracking::IO).
  const MIO::Medit_mesh input = MIO::read_medit_file(workdir + "/" + prefix + ".1.mesh");
  const Tet_soup soup = soup_of(input);
  ctx.input_cells = soup.tets.size();
  ctx.boundary = boundary_triangles(soup);
  compute_boundary_bounds(ctx);
  ctx.boundary_wedge_bound = boundary_wedge_bound(soup);
  std::cerr << ctx.input << ": " << ctx.input_cells << " cells, " << ctx.boundary.size() << " boundary triangles; they allow"
            << " alpha " << ctx.boundary_alpha_bound << " (" << ctx.boundary_triangles_alpha_below_01 << " below 0.1), min dihedral "
            << ctx.boundary_dihedral_bound << " deg (" << ctx.boundary_triangles_dihedral_below_15 << " below 15); the sharpest"
            << " wedge of the boundary " << ctx.boundary_wedge_bound << " deg" << std::endl;

  Medit_tr mt(input);
  {
    Record rec = base_record(ctx, "none", "the mesh as read by CGAL::Mesh_backtracking::IO::read_medit_file() and Medit_triangulation_3");
    rec.add("reader_constrained_edges", mt.number_of_constrained_edges())
      .add("reader_constrained_vertices", mt.number_of_constrained_vertices())
      .add("reader_listed_constrained_triangles", mt.number_of_listed_constrained_triangles());
    finish_record(rec, ctx, soup_of(mt), 0., nullptr);
  }
  run_tetgen_optimizer(workdir, prefix, ctx, tetgen_optimizer);
#ifdef MESH_BACKTRACKING_BENCHMARK_HAS_GMSH
  run_gmsh(input, workdir, prefix, ctx, gmsh_niter);
#else
  report_failure(ctx, "gmsh optimize", "", "not built with Gmsh (apt-get install libgmsh-dev)");
#endif
  run_backtracking(mt, ctx, 0);
  run_backtracking(mt, ctx, 1);
  if(benchmark_has_parallel_mode()) run_backtracking(mt, ctx, 2);
  run_backtracking(mt, ctx, 3);
  run_backtracking(mt, ctx, 4);
  return 0;
}
