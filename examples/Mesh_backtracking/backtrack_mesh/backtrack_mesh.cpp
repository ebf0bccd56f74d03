// backtrack_mesh: improves the quality of a tetrahedral mesh read from a MEDIT .mesh, VTK .vtu,
// Gmsh .msh or TetGen .node/.ele/.face file with CGAL::backtrack_optimize_mesh_3(), and writes the
// result as .mesh, .vtu, .msh or .node/.ele/.face (by the extension of -o). The boundary, the interfaces between subdomains, the listed triangles of
// non-zero reference, the listed edges and the corners are kept exactly.
//
//   backtrack_mesh INPUT.mesh -o OUTPUT.mesh [options]     (backtrack_mesh --help lists them)
//   backtrack_mesh --demo -o demo.mesh                      (a built-in Mesh_3 mesh)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/version.h>

#include <CGAL/backtrack_optimize_mesh_3.h>
#include <CGAL/Mesh_backtracking/IO/medit.h>
#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/Mesh_backtracking/parameters.h>

#include "atomic_output.h"
#include "triangle_meshes.h"

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#  include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <optional>
#include <type_traits>
#include <string>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
extern char** environ;
#define BACKTRACK_MESH_POSIX 1
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace MB = CGAL::Mesh_backtracking;
namespace MIO = CGAL::Mesh_backtracking::IO;
namespace params = CGAL::Mesh_backtracking::parameters;
typedef MIO::Medit_triangulation_3<K> Medit_tr;
using backtrack_mesh::Atomic_output_file;

namespace {

const char* const program = "backtrack_mesh";

// ---------------------------------------------------------------------------------------------
// Options
// ---------------------------------------------------------------------------------------------

enum class Measure { DIHEDRAL_ALPHA, GAMMA, ALPHA, DIHEDRAL, MEAN_RATIO, DIHEDRAL_RANGE };

// The optimizer's settings. The two presets are read from the library's table of settings
// (parameters.h): Default_settings, the defaults of backtrack_optimize_mesh_3(), and
// Paper_settings, those of parameters::paper_settings(). They are printed (--help, the options
// of a run, the JSON report) and passed to the library for the options not given; the tests check
// that both presets give the same meshes as the library's own defaults and paper_settings().
struct Settings
{
  Measure measure;
  std::size_t max_expansions;
  std::size_t passes;
  MB::Vertex_placement placement;
  MB::Initial_region initial_region;
  bool requeue;
  bool from_boundary_vertex;
  bool expand_when_not_better;
  bool retry_other_regions;
  bool relocate_vertices;
  bool remove_edges;
  bool remove_faces;
  bool remove_vertices;
};

// The measure of each preset is the measure type the library uses: Dihedral_and_radius_ratio_3 by
// default (backtrack_optimize_mesh_3()), Normalized_gamma_3 in parameters::paper_settings().
Settings library_defaults()
{
  typedef MB::Default_settings D;
  return Settings{Measure::DIHEDRAL_ALPHA, D::maximum_number_of_expansions_3, D::number_of_iterations,
                  D::vertex_placement, D::initial_region, D::do_requeue_new_elements,
                  D::do_remesh_from_boundary_vertex, D::do_expand_when_not_better,
                  D::do_retry_other_initial_regions, D::do_relocate_vertices, D::do_remove_edges,
                  D::do_remove_faces, D::do_remove_vertices};
}

Settings paper_settings()
{
  typedef MB::Paper_settings P;
  return Settings{Measure::GAMMA, P::maximum_number_of_expansions, P::number_of_iterations,
                  P::vertex_placement, P::initial_region_3, P::do_requeue_new_elements,
                  P::do_remesh_from_boundary_vertex, P::do_expand_when_not_better,
                  P::do_retry_other_initial_regions, P::do_relocate_vertices, P::do_remove_edges,
                  P::do_remove_faces, P::do_remove_vertices};
}

// The default threshold of a measure: the library's (the measure's default_threshold()).
double default_threshold(Measure m)
{
  switch(m) {
  case Measure::DIHEDRAL_ALPHA: return MB::Dihedral_and_radius_ratio_3::default_threshold();
  case Measure::GAMMA: return MB::Normalized_gamma_3::default_threshold();
  case Measure::ALPHA: return MB::Radius_ratio_3::default_threshold();
  case Measure::DIHEDRAL: return MB::Minimum_dihedral_angle_3::default_threshold();
  case Measure::MEAN_RATIO: return MB::Mean_ratio_3::default_threshold();
  case Measure::DIHEDRAL_RANGE: return MB::Dihedral_angle_range_3().default_threshold(); // see Options
  }
  return 0.1;
}

// An option given on the command line, or not.
template <class T>
struct Given
{
  bool given = false;
  T value{};
  void set(const T& v) { given = true; value = v; }
  T or_default(const T& d) const { return given ? value : d; }
};

struct Options
{
  std::string input;
  bool demo = false;
  std::string output;
  bool paper = false;
  Given<Measure> measure;
  Given<double> threshold;
  Given<double> final_threshold; // not given: the threshold (no raise), with either preset
  Given<std::size_t> max_expansions, passes;
  Given<double> time_limit;
  Given<MB::Vertex_placement> placement;
  Given<MB::Initial_region> initial_region;
  Given<bool> requeue, from_boundary_vertex, expand_when_not_better, retry_other_regions, relocate_vertices,
    remove_edges, remove_faces, remove_vertices;
  bool reorient = false;
  bool quiet = false;
  std::size_t threads = 1; // 1: sequential; otherwise the parallel mode on that many threads (0: all)
  std::string report_json, report_csv, histogram, leftovers;
  Given<double> target_min, target_max; // --target-min-dihedral, --target-max-dihedral (degrees)
  Given<MB::Boundary_mode> boundary;     // --boundary
  Given<double> boundary_tolerance;      // --boundary-tolerance (a fraction of the diagonal)
  MIO::Mesh_write_options write_options; // --vtu-encoding, --msh-version
  backtrack_mesh::Triangle_options triangles; // surfaces and 2D meshes (triangle_meshes.h)

  // The settings of the run: the preset, then the options given.
  Settings settings() const
  {
    const Settings base = paper ? paper_settings() : library_defaults();
    const Measure m = target_min.given || target_max.given ? Measure::DIHEDRAL_RANGE : measure.or_default(base.measure);
    return Settings{m, max_expansions.or_default(base.max_expansions),
                    passes.or_default(base.passes), placement.or_default(base.placement),
                    initial_region.or_default(base.initial_region), requeue.or_default(base.requeue),
                    from_boundary_vertex.or_default(base.from_boundary_vertex),
                    expand_when_not_better.or_default(base.expand_when_not_better),
                    retry_other_regions.or_default(base.retry_other_regions),
                    relocate_vertices.or_default(base.relocate_vertices),
                    remove_edges.or_default(base.remove_edges), remove_faces.or_default(base.remove_faces),
                    remove_vertices.or_default(base.remove_vertices)};
  }
  // The measure of the target dihedral angles.
  MB::Dihedral_angle_range_3 range_measure() const
  {
    return MB::Dihedral_angle_range_3(target_min.or_default(0.), target_max.or_default(180.));
  }
  double run_threshold() const
  {
    const Measure m = settings().measure;
    return threshold.or_default(m == Measure::DIHEDRAL_RANGE ? range_measure().default_threshold() : default_threshold(m));
  }
  double run_final_threshold() const { return final_threshold.or_default(run_threshold()); }
  double run_time_limit() const { return time_limit.or_default(MB::Default_settings::maximum_running_time); }
};

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

const char* measure_name(Measure m)
{
  switch(m) {
  case Measure::DIHEDRAL_ALPHA: return "dihedral-alpha";
  case Measure::GAMMA: return "gamma";
  case Measure::ALPHA: return "alpha";
  case Measure::DIHEDRAL: return "dihedral";
  case Measure::MEAN_RATIO: return "mean-ratio";
  case Measure::DIHEDRAL_RANGE: return "dihedral-range";
  }
  return "?";
}
const char* placement_name(MB::Vertex_placement p)
{
  return p == MB::Vertex_placement::CENTROID ? "centroid" : "optimized";
}
const char* region_name(MB::Initial_region r)
{
  switch(r) {
  case MB::Initial_region::ELEMENT_ONLY: return "cell";
  case MB::Initial_region::FACET_NEIGHBORS: return "facet";
  case MB::Initial_region::FACET_AND_EDGE_NEIGHBORS: return "edge";
  }
  return "?";
}

std::string on_off(bool b) { return b ? "on" : "off"; }

void print_help(std::ostream& os)
{
  const Settings d = library_defaults(), p = paper_settings();
  auto both = [&](const std::string& a, const std::string& b) { return "(default: " + a + "; --paper: " + b + ")"; };
  std::ostringstream thresholds;
  for(Measure m : {Measure::DIHEDRAL_ALPHA, Measure::GAMMA, Measure::ALPHA, Measure::DIHEDRAL, Measure::MEAN_RATIO})
    thresholds << (m == Measure::DIHEDRAL_ALPHA ? "" : ", ") << measure_name(m) << " " << default_threshold(m);
  os << "Usage: " << program << " INPUT [-o OUTPUT] [options]\n"
     << "       " << program << " --demo [-o OUTPUT] [options]\n"
     << "\n"
     << "Improves the quality of a tetrahedral mesh by back-tracking (CGAL::backtrack_optimize_mesh_3):\n"
     << "every ill-shaped tetrahedron is removed with its neighbours, the cavity is grown until it is\n"
     << "star-shaped from its centre and re-meshed from it; a change is kept only if every new\n"
     << "tetrahedron is better than the worst old one. The boundary, the interfaces between\n"
     << "references, the listed triangles of non-zero reference, the listed edges and the corners\n"
     << "are kept exactly. INPUT is a MEDIT .mesh (CGAL, TetGen -g, Gmsh), VTK .vtu (ASCII, base64 or\n"
     << "appended raw, zlib-compressed or not: meshio, ParaView), Gmsh .msh (2.2 or 4.1, ASCII or binary,\n"
     << "physical groups as references) or TetGen .node/.ele/.face file (any of the three or their\n"
     << "base name; the attributes as references); the format is found from the content, else the\n"
     << "extension.\n"
     << "\n"
     << "Input and output:\n"
     << "  INPUT                  the mesh to improve (.mesh, .vtu, .msh, .node/.ele/.face)\n"
     << "  --demo                 instead of INPUT, mesh a built-in implicit domain with CGAL Mesh_3\n"
     << "                         (a ball holding a torus, two subdomains, no perturbation or\n"
     << "                         exudation, fixed seed, about 35k tetrahedra)\n"
     << "  -o, --output FILE      write the improved mesh: .mesh (MEDIT, with the input's\n"
     << "                         references), .vtu (VTK, subdomain as cell data), .msh (Gmsh 4.1\n"
     << "                         ASCII, references as physical groups) or .node/.ele (TetGen:\n"
     << "                         FILE's .node, .ele and .face);\n"
     << "                         without it nothing is written\n"
     << "  --vtu-encoding E       how a .vtu output is written: ascii (the default), base64 or\n"
     << "                         zlib (base64 of zlib-compressed arrays, as meshio writes)\n"
     << "  --msh-version V        the version of a .msh output: 4.1 (the default) or 2.2\n"
     << "  --reorient             reorient the inverted (negatively oriented) input tetrahedra\n"
     << "                         instead of refusing the input\n"
     << "  --report-json FILE     write the quality reports before and after and the statistics (JSON)\n"
     << "  --report-csv FILE      the same as CSV\n"
     << "  --histogram FILE       draw the radius ratio histograms before and after with gnuplot\n"
     << "                         (FILE ends with .png or .svg)\n"
     << "  --target-min-dihedral DEG, --target-max-dihedral DEG\n"
     << "                         aim at dihedral angles in [DEG, DEG] (either or both): the measure\n"
     << "                         becomes dihedral-range (both ends of the range; instead of\n"
     << "                         --measure) and the default threshold is met by the cells that\n"
     << "                         meet the targets; the report says how far the run got\n"
     << "  --boundary MODE        how much of the boundary may change: keep (default: its facets,\n"
     << "                         feature edges and corners, with their points) or tolerance (the\n"
     << "                         same facets, edges and corners, and a vertex inside one surface\n"
     << "                         patch may move on that patch of the input boundary, every facet\n"
     << "                         at it within --boundary-tolerance of the patch; the report gives\n"
     << "                         the volume of each subdomain before and after)\n"
     << "  --boundary-tolerance T with --boundary tolerance: the largest distance from the moved\n"
     << "                         vertex, the edge midpoints and the centroid of each facet at it to\n"
     << "                         the input patch, a fraction of the diagonal of the bounding box\n"
     << "                         of the boundary, 0 < T < 1 (default: " << MB::Default_settings::boundary_tolerance << ")\n"
     << "  --leftovers FILE.vtu   write the cells left below the threshold, with their quality,\n"
     << "                         the reason they are left (cell data 'reason', numbered as in\n"
     << "                         the report) and the bound that proves it ('bound', else -1)\n"
     << "  --quiet                print nothing but errors\n"
     << "  -h, --help             print this help\n"
     << "\n"
     << "Optimizer (the defaults are the library's; --paper starts from the paper's settings,\n"
     << "parameters::paper_settings(), and the options below override either):\n"
     << "  --paper                the settings of Pirzadeh's and Ito's paper\n"
     << "  --measure M            quality measure: dihedral-alpha (the smaller of the minimum dihedral\n"
     << "                         angle / 70.53 deg and the radius ratio), gamma (normalized gamma),\n"
     << "                         alpha (radius ratio), dihedral (minimum dihedral angle / 70.53 deg),\n"
     << "                         mean-ratio " << both(measure_name(d.measure), measure_name(p.measure)) << "\n"
     << "  --threshold T          a tetrahedron is ill-shaped when its quality is below T, T >= 0\n"
     << "                         (default: the measure's: " << thresholds.str() << ")\n"
     << "  --final-threshold T    after the passes at the threshold, run further rounds of passes (up\n"
     << "                         to --passes each) at thresholds raised by " << MB::Default_settings::threshold_step
     << " up to T, as long as\n"
     << "                         each raised round re-meshes something; T must not be below the\n"
     << "                         threshold (default, and with --paper: the threshold, no raise)\n"
     << "  --max-expansions N     step cap: cells added to a cavity before it is given up\n"
     << "                         " << both(std::to_string(d.max_expansions), std::to_string(p.max_expansions)) << "\n"
     << "  --passes N             maximum number of passes (in each round of --final-threshold),\n"
     << "                         N >= 1 " << both(std::to_string(d.passes), std::to_string(p.passes)) << "\n"
     << "  --time-limit S         stop after S seconds, 0 for none (default: "
     << MB::Default_settings::maximum_running_time << ")\n"
     << "  --placement P          new vertex: centroid or optimized "
     << both(placement_name(d.placement), placement_name(p.placement)) << "\n"
     << "  --initial-region R     cell, facet (and its facet neighbours) or edge (and its facet and\n"
     << "                         edge neighbours) " << both(region_name(d.initial_region), region_name(p.initial_region)) << "\n"
     << "  --requeue, --no-requeue\n"
     << "                         queue again the new cells still ill-shaped "
     << both(on_off(d.requeue), on_off(p.requeue)) << "\n"
     << "  --from-boundary-vertex, --no-from-boundary-vertex\n"
     << "                         also try to re-mesh each cavity from one of its boundary vertices,\n"
     << "                         without a new vertex " << both(on_off(d.from_boundary_vertex), on_off(p.from_boundary_vertex)) << "\n"
     << "  --expand-when-not-better, --no-expand-when-not-better\n"
     << "                         keep growing a star-shaped cavity whose star is not better\n"
     << "                         " << both(on_off(d.expand_when_not_better), on_off(p.expand_when_not_better)) << "\n"
     << "  --retry-other-regions, --no-retry-other-regions\n"
     << "                         when a region is refused, grow it again from the two other initial\n"
     << "                         regions " << both(on_off(d.retry_other_regions), on_off(p.retry_other_regions)) << "\n"
     << "  --relocate-vertices, --no-relocate-vertices\n"
     << "                         before growing a region around an ill-shaped tetrahedron, try moving\n"
     << "                         each of its vertices: the star of the vertex re-meshed from an\n"
     << "                         optimized point " << both(on_off(d.relocate_vertices), on_off(p.relocate_vertices)) << "\n"
     << "  --remove-edges, --no-remove-edges\n"
     << "                         first try removing each edge of an ill-shaped tetrahedron: its ring\n"
     << "                         of cells re-meshed by the best triangulation of the ring\n"
     << "                         " << both(on_off(d.remove_edges), on_off(p.remove_edges)) << "\n"
     << "  --remove-faces, --no-remove-faces\n"
     << "                         also try the multi-face removal through each facet of an\n"
     << "                         ill-shaped tetrahedron: the faces sandwiched between its two\n"
     << "                         apices replaced by the ring of a new edge (the 2-3 flip for one)\n"
     << "                         " << both(on_off(d.remove_faces), on_off(p.remove_faces)) << "\n"
     << "  --remove-vertices, --no-remove-vertices\n"
     << "                         after the passes, try removing each interior vertex: its star\n"
     << "                         re-meshed from a vertex of its boundary, kept when better (fewer\n"
     << "                         cells, the worst never worse) " << both(on_off(d.remove_vertices), on_off(p.remove_vertices)) << "\n"
     << "  --threads N            1 for the sequential mode (default); N >= 2 for the parallel mode\n"
     << "                         (CGAL::Parallel_tag) on N threads, 0 on every core; the parallel\n"
     << "                         mode gives the same mesh whatever the number of threads"
#ifndef CGAL_LINKED_WITH_TBB
     << " (not in\n                         this build: it needs TBB)"
#endif
     << "\n"
     << "\n";
  backtrack_mesh::print_triangle_help(os);
  os << "\n"
     << "Exit status: 0 on success, 1 on a bad input or a failed output, 2 on a bad command line,\n"
     << "128 + the signal number when interrupted (130 for SIGINT, 143 for SIGTERM). A failure or an\n"
     << "interruption never leaves a partial output file.\n";
}

double parse_number(const std::string& option, const std::string& value)
{
  double v = 0.;
  const char* b = value.data();
  const char* e = value.data() + value.size();
  if(b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  if(value.empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
    throw Usage_error(option + ": not a number: '" + value + "'");
  return v;
}

std::size_t parse_count(const std::string& option, const std::string& value)
{
  unsigned long long v = 0;
  const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
  if(!value.empty() && value[0] == '-')
    throw Usage_error(option + ": negative value '" + value + "'");
  if(value.empty() || r.ec != std::errc() || r.ptr != value.data() + value.size())
    throw Usage_error(option + ": not a non-negative integer: '" + value + "'");
  return static_cast<std::size_t>(v);
}

std::string lower_extension(const std::string& path)
{
  std::string e = std::filesystem::path(path).extension().string();
  for(char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

bool program_on_path(const std::string& name)
{
#ifdef BACKTRACK_MESH_POSIX
  const char* path = std::getenv("PATH");
  if(path == nullptr) return false;
  std::string p(path);
  std::size_t start = 0;
  for(;;) {
    const std::size_t end = p.find(':', start);
    std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if(dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + name;
    if(::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) return true;
    if(end == std::string::npos) return false;
    start = end + 1;
  }
#else
  return std::system(("where " + name + " >NUL 2>NUL").c_str()) == 0;
#endif
}

// The options --NAME and --no-NAME: the setting they set, or nullptr; `on` tells which form it is.
Given<bool>* on_off_option(Options& o, const std::string& arg, bool& on)
{
  static const std::pair<const char*, Given<bool> Options::*> options[] = {
    {"requeue", &Options::requeue},
    {"from-boundary-vertex", &Options::from_boundary_vertex},
    {"expand-when-not-better", &Options::expand_when_not_better},
    {"retry-other-regions", &Options::retry_other_regions},
    {"relocate-vertices", &Options::relocate_vertices},
    {"remove-edges", &Options::remove_edges},
    {"remove-faces", &Options::remove_faces},
    {"remove-vertices", &Options::remove_vertices}};
  for(const auto& option : options) {
    const std::string name = option.first;
    if(arg == "--" + name || arg == "--no-" + name) {
      on = arg == "--" + name;
      return &(o.*option.second);
    }
  }
  return nullptr;
}

Options parse_options(int argc, char** argv, bool& help)
{
  Options o;
  help = false;
  std::vector<std::string> inputs;
  for(int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    bool has_value = false;
    if(arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      const std::size_t eq = arg.find('=');
      if(eq != std::string::npos) {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        has_value = true;
      }
    }
    auto need_value = [&]() -> std::string {
      if(has_value) return value;
      if(i + 1 >= argc) throw Usage_error("option " + arg + " needs a value");
      return argv[++i];
    };
    auto no_value = [&]() {
      if(has_value) throw Usage_error("option " + arg + " takes no value");
    };
    bool on = false;

    if(arg == "-h" || arg == "--help") { no_value(); help = true; return o; }
    else if(arg == "--demo") { no_value(); o.demo = true; }
    else if(arg == "-o" || arg == "--output") {
      o.output = need_value();
      if(o.output.empty()) throw Usage_error(arg + ": empty file name");
    }
    else if(arg == "--paper") { no_value(); o.paper = true; }
    else if(arg == "--measure") {
      const std::string m = need_value();
      if(m == "dihedral-alpha") o.measure.set(Measure::DIHEDRAL_ALPHA);
      else if(m == "gamma") o.measure.set(Measure::GAMMA);
      else if(m == "alpha") o.measure.set(Measure::ALPHA);
      else if(m == "dihedral") o.measure.set(Measure::DIHEDRAL);
      else if(m == "mean-ratio") o.measure.set(Measure::MEAN_RATIO);
      else throw Usage_error("--measure: unknown measure '" + m + "' (dihedral-alpha, gamma, alpha, dihedral or mean-ratio)");
    }
    else if(arg == "--threshold" || arg == "--final-threshold") {
      const std::string v = need_value();
      Given<double>& t = arg == "--threshold" ? o.threshold : o.final_threshold;
      t.set(parse_number(arg, v));
      if(t.value < 0.) throw Usage_error(arg + ": negative value '" + v + "'");
    }
    else if(arg == "--max-expansions") o.max_expansions.set(parse_count(arg, need_value()));
    else if(arg == "--passes") {
      o.passes.set(parse_count(arg, need_value()));
      if(o.passes.value == 0) throw Usage_error("--passes: must be at least 1");
    }
    else if(arg == "--time-limit") {
      o.time_limit.set(parse_number(arg, need_value()));
      if(o.time_limit.value < 0.) throw Usage_error("--time-limit: negative value");
    }
    else if(arg == "--placement") {
      const std::string p = need_value();
      if(p == "centroid") o.placement.set(MB::Vertex_placement::CENTROID);
      else if(p == "optimized") o.placement.set(MB::Vertex_placement::OPTIMIZED);
      else throw Usage_error("--placement: unknown placement '" + p + "' (centroid or optimized)");
    }
    else if(arg == "--initial-region") {
      const std::string r = need_value();
      if(r == "cell") o.initial_region.set(MB::Initial_region::ELEMENT_ONLY);
      else if(r == "facet") o.initial_region.set(MB::Initial_region::FACET_NEIGHBORS);
      else if(r == "edge") o.initial_region.set(MB::Initial_region::FACET_AND_EDGE_NEIGHBORS);
      else throw Usage_error("--initial-region: unknown region '" + r + "' (cell, facet or edge)");
    }
    else if(Given<bool>* flag = on_off_option(o, arg, on)) { no_value(); flag->set(on); }
    else if(arg == "--threads") {
      o.threads = parse_count(arg, need_value());
#ifndef CGAL_LINKED_WITH_TBB
      if(o.threads != 1)
        throw Usage_error("--threads: this program was built without TBB (the parallel mode needs it; Debian: "
                          "libtbb-dev), only --threads 1 is possible");
#endif
    }
    else if(arg == "--reorient") { no_value(); o.reorient = true; }
    else if(arg == "--quiet") { no_value(); o.quiet = true; }
    else if(arg == "--report-json") o.report_json = need_value();
    else if(arg == "--report-csv") o.report_csv = need_value();
    else if(arg == "--histogram") o.histogram = need_value();
    else if(arg == "--leftovers") o.leftovers = need_value();
    else if(arg == "--boundary") {
      const std::string m = need_value();
      if(m == "keep") o.boundary.set(MB::Boundary_mode::KEEP);
      else if(m == "tolerance") o.boundary.set(MB::Boundary_mode::TOLERANCE);
      else throw Usage_error("--boundary: unknown mode '" + m + "' (keep or tolerance)");
    }
    else if(arg == "--boundary-tolerance") {
      const std::string v = need_value();
      const double t = parse_number(arg, v);
      if(!(t > 0. && t < 1.)) throw Usage_error(arg + ": '" + v + "' is not a fraction in (0, 1)");
      o.boundary_tolerance.set(t);
    }
    else if(arg == "--target-min-dihedral" || arg == "--target-max-dihedral") {
      const std::string v = need_value();
      const double d = parse_number(arg, v);
      if(arg == "--target-min-dihedral") {
        if(!(d >= 0. && d < MB::regular_tetrahedron_dihedral_angle))
          throw Usage_error(arg + ": '" + v + "' is not an angle in [0, 70.53) degrees");
        o.target_min.set(d);
      } else {
        if(!(d > MB::regular_tetrahedron_dihedral_angle && d <= 180.))
          throw Usage_error(arg + ": '" + v + "' is not an angle in (70.53, 180] degrees");
        o.target_max.set(d);
      }
    }
    else if(arg == "--vtu-encoding") {
      const std::string e = need_value();
      typedef MIO::Mesh_write_options::Vtu_encoding E;
      if(e == "ascii") o.write_options.vtu_encoding = E::ASCII;
      else if(e == "base64") o.write_options.vtu_encoding = E::BASE64;
      else if(e == "zlib") {
        if(!MIO::internal::has_zlib())
          throw Usage_error("--vtu-encoding zlib: this build has no zlib (ascii or base64)");
        o.write_options.vtu_encoding = E::BASE64_ZLIB;
      } else throw Usage_error("--vtu-encoding: unknown encoding '" + e + "' (ascii, base64 or zlib)");
    }
    else if(arg == "--msh-version") {
      const std::string v = need_value();
      if(v == "4.1") o.write_options.gmsh_version = MIO::Gmsh_version::V4_1;
      else if(v == "2.2") o.write_options.gmsh_version = MIO::Gmsh_version::V2_2;
      else throw Usage_error("--msh-version: unknown version '" + v + "' (4.1 or 2.2)");
    }
    else if(backtrack_mesh::parse_triangle_option(o.triangles, arg, need_value,
                                                  [](const std::string& m) { throw Usage_error(m); })) {}
    else if(arg.size() > 1 && arg[0] == '-') throw Usage_error("unknown option " + arg);
    else inputs.push_back(arg);
  }
  if(o.demo && !inputs.empty()) throw Usage_error("--demo and an input file '" + inputs[0] + "' given");
  if(inputs.size() > 1) throw Usage_error("more than one input file ('" + inputs[0] + "', '" + inputs[1] + "')");
  if(!o.demo && inputs.empty()) throw Usage_error("no input file (give INPUT.mesh or --demo; see --help)");
  if(!inputs.empty()) o.input = inputs[0];
  // The threshold is known once every option is read (--threshold, or the default of the measure
  // of --measure or of the preset), whatever their order.
  if(o.final_threshold.given && o.final_threshold.value < o.run_threshold()) {
    // The shortest text that reads back as the value: the two never print the same.
    auto text = [](double v) {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof(buf), v);
      return std::string(buf, r.ptr);
    };
    std::string m = "--final-threshold must not be below --threshold (" + text(o.final_threshold.value) + " < " +
                    text(o.run_threshold());
    if(!o.threshold.given) m += std::string(", the default threshold of --measure ") + measure_name(o.settings().measure);
    throw Usage_error(m + ")");
  }
  if(!o.output.empty() && MIO::mesh_file_format(o.output) == MIO::Mesh_file_format::UNKNOWN &&
     !backtrack_mesh::is_triangle_mesh_file(o.output))
    throw Usage_error(o.output + ": unknown output format '" + lower_extension(o.output) +
                      "' (expected .mesh, .vtu, .msh, .node or .ele; .off, .obj, .ply or .stl for triangle meshes)");
  if(!o.histogram.empty()) {
    const std::string e = lower_extension(o.histogram);
    if(e != ".png" && e != ".svg")
      throw Usage_error("--histogram: " + o.histogram + ": expected a .png or .svg file name");
  }
  if((o.target_min.given || o.target_max.given) && o.measure.given)
    throw Usage_error("--target-min-dihedral and --target-max-dihedral select the measure (dihedral-range): "
                      "drop --measure");
  if((o.target_min.given || o.target_max.given) && o.target_min.or_default(0.) == 0. &&
     o.target_max.or_default(180.) == 180.)
    throw Usage_error("--target-min-dihedral 0 and --target-max-dihedral 180 are no target");
  if(!o.leftovers.empty() && lower_extension(o.leftovers) != ".vtu")
    throw Usage_error("--leftovers: " + o.leftovers + ": expected a .vtu file name");
  if(o.boundary_tolerance.given && o.boundary.or_default(MB::Boundary_mode::KEEP) != MB::Boundary_mode::TOLERANCE)
    throw Usage_error("--boundary-tolerance is for --boundary tolerance");
  return o;
}

// ---------------------------------------------------------------------------------------------
// The built-in domain
// ---------------------------------------------------------------------------------------------

typedef CGAL::Labeled_mesh_domain_3<K> Demo_domain;
typedef CGAL::Mesh_triangulation_3<Demo_domain>::type Demo_tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Demo_tr> Demo_c3t3;
typedef CGAL::Mesh_criteria_3<Demo_tr> Demo_criteria;

// A ball of radius 1 (label 1) holding a torus of radii 0.5 and 0.2 (label 2).
int demo_label(const Point& p)
{
  const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
  if(x * x + y * y + z * z >= 1.) return 0;
  const double q = std::sqrt(x * x + y * y) - 0.5;
  return q * q + z * z < 0.04 ? 2 : 1;
}

std::string demo_mesh_medit()
{
  namespace p = CGAL::parameters;
  CGAL::get_default_random() = CGAL::Random(0);
  CGAL::Random rng(0);
  Demo_domain domain(p::function = std::function<int(const Point&)>(demo_label),
                     p::bounding_object = K::Sphere_3(CGAL::ORIGIN, 4.), p::relative_error_bound = 1e-6,
                     p::p_rng = &rng);
  const double size = 0.08;
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
  Demo_criteria criteria(p::facet_angle(25).facet_size(size).facet_distance(size / 10)
                           .cell_radius_edge_ratio(3).cell_size(size));
  Demo_c3t3 c3t3 = CGAL::make_mesh_3<Demo_c3t3>(domain, criteria, p::no_features().no_perturb().no_exude());
#else
  Demo_criteria criteria(p::facet_angle = 25, p::facet_size = size, p::facet_distance = size / 10,
                         p::cell_radius_edge_ratio = 3, p::cell_size = size);
  Demo_c3t3 c3t3 = CGAL::make_mesh_3<Demo_c3t3>(domain, criteria, p::no_features(), p::no_perturb(), p::no_exude());
#endif
  std::ostringstream os;
  c3t3.output_to_medit(os);
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// Reports
// ---------------------------------------------------------------------------------------------

MB::Quality_report report_of(const Medit_tr& mt)
{
  std::vector<std::array<Point, 4>> tets;
  std::vector<int> refs;
  const auto& tr = mt.triangulation();
  tets.reserve(tr.number_of_finite_cells());
  refs.reserve(tr.number_of_finite_cells());
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    if(c->subdomain_index() == 0) continue;
    tets.push_back({c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point()});
    refs.push_back(mt.reference_of_subdomain(c->subdomain_index()));
  }
  return MB::compute_quality_report_tetrahedra(tets, refs);
}

std::string short_number(double v)
{
  std::ostringstream os;
  os << v;
  return os.str();
}

// The JSON report: the input, the options of the run, its result, the statistics and the quality
// reports before and after.
void write_json(std::ostream& os, const Options& o, const std::string& input_name, const char* result,
                const MB::Quality_report& before, const MB::Quality_report& after,
                const MB::Backtracking_statistics& st)
{
  using MIO::json_number;
  using MIO::json_string;
  auto indent = [](const MB::Quality_report& r) {
    std::ostringstream s;
    MIO::write_quality_report_json(s, r);
    std::string text = s.str(), out;
    while(!text.empty() && text.back() == '\n') text.pop_back();
    for(char c : text) {
      out += c;
      if(c == '\n') out += "  ";
    }
    return out;
  };
  auto boolean = [](bool b) { return b ? "true" : "false"; };
  const Settings x = o.settings();
  os << "{\n"
     << "  \"input\": " << json_string(input_name) << ",\n"
     << "  \"output\": " << (o.output.empty() ? std::string("null") : json_string(o.output)) << ",\n"
     << "  \"options\": {\"paper\": " << boolean(o.paper)
     << ", \"measure\": " << json_string(measure_name(x.measure));
  if(x.measure == Measure::DIHEDRAL_RANGE)
    os << ", \"target_min_dihedral\": " << json_number(o.target_min.or_default(0.))
       << ", \"target_max_dihedral\": " << json_number(o.target_max.or_default(180.));
  os << ", \"threshold\": " << json_number(o.run_threshold())
     << ", \"final_threshold\": " << json_number(o.run_final_threshold()) << ", \"max_expansions\": " << x.max_expansions
     << ", \"passes\": " << x.passes << ", \"time_limit\": " << json_number(o.run_time_limit())
     << ", \"placement\": " << json_string(placement_name(x.placement))
     << ", \"initial_region\": " << json_string(region_name(x.initial_region))
     << ", \"requeue\": " << boolean(x.requeue)
     << ", \"from_boundary_vertex\": " << boolean(x.from_boundary_vertex)
     << ", \"expand_when_not_better\": " << boolean(x.expand_when_not_better)
     << ", \"retry_other_regions\": " << boolean(x.retry_other_regions)
     << ", \"relocate_vertices\": " << boolean(x.relocate_vertices)
     << ", \"remove_edges\": " << boolean(x.remove_edges)
     << ", \"remove_faces\": " << boolean(x.remove_faces)
     << ", \"remove_vertices\": " << boolean(x.remove_vertices)
     << ", \"boundary\": "
     << json_string(o.boundary.or_default(MB::Boundary_mode::KEEP) == MB::Boundary_mode::TOLERANCE ? "tolerance" : "keep")
     << ", \"boundary_tolerance\": "
     << json_number(o.boundary_tolerance.or_default(MB::Default_settings::boundary_tolerance))
     << ", \"threads\": " << o.threads
     << ", \"reorient\": " << boolean(o.reorient) << "},\n"
     << "  \"result\": " << json_string(result) << ",\n"
     << "  \"statistics\": ";
  MIO::write_statistics_json(os, st, 2);
  os << ",\n"
     << "  \"before\": " << indent(before) << ",\n"
     << "  \"after\": " << indent(after) << "\n"
     << "}\n";
}

// ---------------------------------------------------------------------------------------------
// Histogram with gnuplot
// ---------------------------------------------------------------------------------------------

std::string gnuplot_string(const std::string& s)
{
  std::string r = "'";
  for(char c : s) {
    if(c == '\'') r += "''";
    else if(c != '\n' && c != '\r') r += c;
  }
  return r + "'";
}

// Runs gnuplot on `script`; returns its exit status (or -1) and its messages in `log_text`.
int run_gnuplot(const std::string& script, const std::string& log, std::string& log_text)
{
  int status = -1;
#ifdef BACKTRACK_MESH_POSIX
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  char a0[] = "gnuplot";
  std::vector<char> a1(script.c_str(), script.c_str() + script.size() + 1);
  char* args[] = {a0, a1.data(), nullptr};
  pid_t pid = 0;
  if(posix_spawnp(&pid, "gnuplot", &actions, nullptr, args, environ) == 0) {
    int ws = 0;
    while(waitpid(pid, &ws, 0) < 0 && errno == EINTR) {}
    status = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
  }
  posix_spawn_file_actions_destroy(&actions);
#else
  status = std::system(("gnuplot \"" + script + "\" > \"" + log + "\" 2>&1").c_str());
#endif
  std::ifstream in(log);
  std::getline(in, log_text);
  return status;
}

void draw_histogram(Atomic_output_file& out, const std::string& title, const MB::Quality_report& before,
                    const MB::Quality_report& after)
{
  out.close_stream();
  const bool png = lower_extension(out.path()) == ".png";
  Atomic_output_file script_file(out.path() + ".gp");
  std::ostream& gp = script_file.stream();
  if(png)
    gp << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
       << "  set terminal pngcairo size 900,540 noenhanced font 'sans,10'\n"
       << "} else {\n"
       << "  set terminal png size 900,540 noenhanced\n"
       << "}\n";
  else
    gp << "set terminal svg size 900,540 noenhanced font 'sans,12'\n";
  gp << "set output " << gnuplot_string(out.temporary_path()) << "\n"
     << "set title " << gnuplot_string(title) << "\n"
     << "set style data histograms\n"
     << "set style histogram clustered gap 1\n"
     << "set style fill solid 0.85 border -1\n"
     << "set boxwidth 0.9\n"
     << "set logscale y\n"
     << "set yrange [0.8:*]\n"
     << "set grid ytics\n"
     << "set ylabel 'tetrahedra (log scale)'\n"
     << "set xlabel 'radius ratio (alpha)'\n"
     << "set key top left\n"
     << "$data << EOD\n";
  for(std::size_t i = 0; i < MB::Quality_report::number_of_histogram_bins; ++i) {
    auto v = [](std::size_t c) { return c == 0 ? std::string("NaN") : std::to_string(c); };
    gp << "\"" << MB::Quality_report::histogram_bin_label(i) << "\" " << v(before.alpha_histogram[i]) << " "
       << v(after.alpha_histogram[i]) << "\n";
  }
  gp << "EOD\n"
     << "plot $data using 2:xtic(1) title 'before (" << before.number_of_elements << " tetrahedra)' lc rgb '#c0392b', \\\n"
     << "     '' using 3 title 'after (" << after.number_of_elements << " tetrahedra)' lc rgb '#2471a3'\n";
  script_file.close_stream();
  Atomic_output_file log_file(out.path() + ".log");
  log_file.close_stream();
  std::string message;
  const int status = run_gnuplot(script_file.temporary_path(), log_file.temporary_path(), message);
  std::error_code ec;
  if(status != 0 || std::filesystem::file_size(out.temporary_path(), ec) == 0)
    throw backtrack_mesh::Output_file_error(out.path(), "gnuplot failed" + (message.empty() ? std::string() : ": " + message));
}

// ---------------------------------------------------------------------------------------------
// Progress and interruption
// ---------------------------------------------------------------------------------------------

volatile std::sig_atomic_t g_optimizing = 0;
volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void on_signal(int sig)
{
  if(g_optimizing) {
    g_interrupted = sig; // the visitor stops the run; nothing is written
    return;
  }
  backtrack_mesh::remove_temporary_files();
  std::_Exit(128 + sig);
}

bool stderr_is_terminal()
{
#ifdef BACKTRACK_MESH_POSIX
  return ::isatty(2) != 0;
#else
  return false;
#endif
}

struct Progress_visitor : MB::Default_visitor
{
  bool draw = false;
  std::size_t total = 0, attempted = 0, accepted = 0, refused = 0, pass = 0;
  std::chrono::steady_clock::time_point last;
  bool drawn = false;

  bool update(bool force = false)
  {
    if(g_interrupted) return false;
    if(!draw) return true;
    const auto now = std::chrono::steady_clock::now();
    if(!force && drawn && now - last < std::chrono::milliseconds(200)) return true;
    last = now;
    drawn = true;
    const std::size_t width = 30;
    const double f = total == 0 ? 1. : (std::min)(1., double(attempted) / double(total));
    const std::size_t filled = static_cast<std::size_t>(f * width);
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] pass " << pass + 1
              << ": " << attempted << "/" << total << " regions, " << accepted << " re-meshed, " << refused
              << " refused   " << std::flush;
    return true;
  }
  void finish()
  {
    if(draw && drawn) std::cerr << "\r" << std::string(100, ' ') << "\r" << std::flush;
  }

  bool region_attempted(const MB::Region_info& info)
  {
    ++attempted;
    pass = info.pass;
    return update();
  }
  bool region_accepted(const MB::Region_info&) { ++accepted; return update(); }
  bool region_refused(const MB::Region_info&, MB::Refusal_reason) { ++refused; return update(); }
  bool pass_done(std::size_t p, std::size_t) { pass = p + 1; return update(true); }
};

// Why a cell is left below the threshold after the run: proven by the boundary (no cell on that
// triangle, or in that wedge along a boundary edge, can reach the threshold: the bound says how
// far one can get), or the reason its last region was refused, or not tried.
enum class Leftover_reason { BOUNDARY_TRIANGLE = 1, BOUNDARY_EDGE, STEP_CAP, CONSTRAINTS, NOT_A_BALL, NOT_BETTER,
                             FACES_NOT_PAIRED, NOT_TRIED };
constexpr int number_of_leftover_reasons = 8;

const char* leftover_reason_name(Leftover_reason r)
{
  switch(r) {
  case Leftover_reason::BOUNDARY_TRIANGLE: return "bound by a boundary triangle";
  case Leftover_reason::BOUNDARY_EDGE: return "bound by a boundary edge";
  case Leftover_reason::STEP_CAP: return "refused: step cap";
  case Leftover_reason::CONSTRAINTS: return "refused: blocked by constraints";
  case Leftover_reason::NOT_A_BALL: return "refused: not a ball";
  case Leftover_reason::NOT_BETTER: return "refused: not better";
  case Leftover_reason::FACES_NOT_PAIRED: return "refused: faces not paired";
  case Leftover_reason::NOT_TRIED: return "not tried (pass or time limit)";
  }
  return "unknown";
}

struct Leftover
{
  std::array<Point, 4> points;
  int subdomain = 0;
  double quality = 0.;
  Leftover_reason reason = Leftover_reason::NOT_TRIED;
  double bound = -1.; // the proven bound, for the two boundary reasons
};

typedef Medit_tr::Triangulation::Cell_handle Cell_handle;

// Whether the facet `(c, i)` must stay: on the boundary of the subdomain of `c` or listed.
bool is_kept_facet(const Medit_tr& mt, Cell_handle c, int i)
{
  const Cell_handle n = c->neighbor(i);
  return mt.triangulation().is_infinite(n) || n->subdomain_index() != c->subdomain_index() ||
         mt.is_constrained_facet(c, i);
}

// The dihedral angle (degrees) of the cell `c` at its edge `(c->vertex(i), c->vertex(j))`.
double dihedral_at(Cell_handle c, int i, int j)
{
  int k = 0;
  while(k == i || k == j) ++k;
  const int l = 6 - i - j - k;
  return std::abs(CGAL::approximate_dihedral_angle(c->vertex(i)->point(), c->vertex(j)->point(),
                                                   c->vertex(k)->point(), c->vertex(l)->point()));
}

// The angle (degrees) of the wedge of the subdomain of `c` along its edge `(i, j)`: the sum of the
// dihedral angles at the edge of the cells around it, from `c` both ways up to a facet that must
// stay. None (false) when the cells go all around the edge without meeting one.
bool wedge_angle(const Medit_tr& mt, Cell_handle c, int i, int j, double& angle)
{
  const auto u = c->vertex(i), v = c->vertex(j);
  int k = 0;
  while(k == i || k == j) ++k;
  const int l = 6 - i - j - k;
  angle = dihedral_at(c, i, j);
  for(int side = 0; side < 2; ++side) {
    Cell_handle cur = c;
    auto w = c->vertex(side == 0 ? k : l), x = c->vertex(side == 0 ? l : k);
    for(;;) {
      const int iw = cur->index(w);
      if(is_kept_facet(mt, cur, iw)) break;
      const Cell_handle n = cur->neighbor(iw);
      if(n == c) return false; // all around the edge
      const int nu = n->index(u), nv = n->index(v), nx = n->index(x);
      const int nm = 6 - nu - nv - nx;
      angle += dihedral_at(n, nu, nv);
      cur = n;
      w = x;
      x = n->vertex(nm);
    }
  }
  return true;
}

// The leftovers of a run, each with its reason.
template <class Measure_type>
std::vector<Leftover> classify_leftovers(const Medit_tr& mt, const Measure_type& measure, double threshold,
                                         const std::vector<MB::Remaining_ill_shaped_element<Cell_handle>>& remaining)
{
  std::vector<Leftover> out;
  out.reserve(remaining.size());
  for(const auto& e : remaining) {
    const Cell_handle c = e.element;
    Leftover lo;
    for(int k = 0; k < 4; ++k) lo.points[k] = c->vertex(k)->point();
    lo.subdomain = static_cast<int>(c->subdomain_index());
    lo.quality = e.quality;
    double triangle_bound = std::numeric_limits<double>::infinity();
    for(int f = 0; f < 4; ++f)
      if(is_kept_facet(mt, c, f))
        triangle_bound = (std::min)(triangle_bound,
                                    MB::quality_upper_bound_on_triangle(measure, lo.points[(f + 1) % 4],
                                                                        lo.points[(f + 2) % 4], lo.points[(f + 3) % 4]));
    double edge_bound = std::numeric_limits<double>::infinity();
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) {
        double angle = 0.;
        // (The bound allows for the rounding of the arc cosines that computed the angle.)
        if(wedge_angle(mt, c, i, j, angle))
          edge_bound = (std::min)(edge_bound, MB::quality_upper_bound_for_dihedral_angle(measure, angle));
      }
    if(triangle_bound < threshold) {
      lo.reason = Leftover_reason::BOUNDARY_TRIANGLE;
      lo.bound = triangle_bound;
    } else if(edge_bound < threshold) {
      lo.reason = Leftover_reason::BOUNDARY_EDGE;
      lo.bound = edge_bound;
    } else if(!e.tried) {
      lo.reason = Leftover_reason::NOT_TRIED;
    } else {
      switch(e.reason) {
      case MB::Refusal_reason::STEP_CAP_REACHED: lo.reason = Leftover_reason::STEP_CAP; break;
      case MB::Refusal_reason::BLOCKED_BY_CONSTRAINTS: lo.reason = Leftover_reason::CONSTRAINTS; break;
      case MB::Refusal_reason::NOT_A_BALL: lo.reason = Leftover_reason::NOT_A_BALL; break;
      case MB::Refusal_reason::NOT_BETTER: lo.reason = Leftover_reason::NOT_BETTER; break;
      case MB::Refusal_reason::FACES_NOT_PAIRED: lo.reason = Leftover_reason::FACES_NOT_PAIRED; break;
      }
    }
    out.push_back(lo);
  }
  return out;
}

// The report's lines on the leftovers: how many, and why.
void print_leftovers(std::ostream& os, const std::vector<Leftover>& leftovers, double threshold)
{
  std::array<std::size_t, number_of_leftover_reasons + 1> count{};
  for(const Leftover& lo : leftovers) ++count[static_cast<int>(lo.reason)];
  os << "\n" << leftovers.size() << " cells left below the threshold " << threshold << (leftovers.empty() ? "" : ":")
     << "\n";
  for(int r = 1; r <= number_of_leftover_reasons; ++r)
    if(count[r] > 0)
      os << "  " << std::setw(8) << count[r] << "  " << r << " " << leftover_reason_name(Leftover_reason(r)) << "\n";
}

// The narrowest wedge of a subdomain along an edge of its boundary (degrees; 180 without one): no
// mesh that keeps the boundary has a smallest dihedral angle above it.
double narrowest_wedge(const Medit_tr& mt)
{
  double narrowest = 180.;
  const auto& tr = mt.triangulation();
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    if(c->subdomain_index() == 0) continue;
    for(int f = 0; f < 4; ++f) {
      if(!is_kept_facet(mt, c, f)) continue;
      for(int i = 0; i < 4; ++i)
        for(int j = i + 1; j < 4; ++j) {
          if(i == f || j == f) continue;
          double angle = 0.;
          if(wedge_angle(mt, c, i, j, angle)) narrowest = (std::min)(narrowest, angle);
        }
    }
  }
  return narrowest;
}

// How far the run got toward the target dihedral angles.
void print_targets(std::ostream& os, const Options& o, const Medit_tr& mt, const MB::Quality_report& before,
                   const MB::Quality_report& after)
{
  os << "\ntargets:\n";
  if(o.target_min.given) {
    const double wedge = narrowest_wedge(mt);
    os << "  smallest dihedral angle >= " << o.target_min.value << ": " << before.min_angle << " -> " << after.min_angle
       << (after.min_angle >= o.target_min.value ? " (reached)" : " (not reached)")
       << "; the boundary allows at most " << wedge << " (its narrowest wedge along an edge)\n";
  }
  if(o.target_max.given)
    os << "  largest dihedral angle <= " << o.target_max.value << ": " << before.max_angle << " -> " << after.max_angle
       << (after.max_angle <= o.target_max.value ? " (reached)" : " (not reached)") << "\n";
}

// The leftovers as a .vtu file: the cells, with the cell data quality, reason and bound.
void write_leftovers(std::ostream& os, const std::vector<Leftover>& leftovers)
{
  MIO::Medit_mesh m;
  std::vector<double> quality, reason, bound;
  for(const Leftover& lo : leftovers) {
    std::array<std::size_t, 4> t;
    for(int k = 0; k < 4; ++k) {
      t[k] = m.vertices.size();
      m.vertices.push_back({CGAL::to_double(lo.points[k].x()), CGAL::to_double(lo.points[k].y()),
                            CGAL::to_double(lo.points[k].z())});
    }
    m.tetrahedra.push_back(t);
    m.tetrahedron_references.push_back(lo.subdomain);
    quality.push_back(lo.quality);
    reason.push_back(static_cast<int>(lo.reason));
    bound.push_back(lo.bound);
  }
  MIO::write_vtu(os, m, {{"quality", quality}, {"reason", reason}, {"bound", bound}});
}

template <class Measure_type>
CGAL::Mesh_optimization_return_code optimize_run(Medit_tr& mt, const Options& o, const Measure_type& measure,
                                                 MB::Backtracking_statistics& st, Progress_visitor& visitor,
                                                 std::vector<MB::Remaining_ill_shaped_element<Cell_handle>>& remaining)
{
  const Settings x = o.settings();
  const double threshold = o.run_threshold();
  // The ill-shaped cells of the first pass, for the progress bar.
  visitor.total = 0;
  for(auto c = mt.triangulation().finite_cells_begin(); c != mt.triangulation().finite_cells_end(); ++c)
    if(c->subdomain_index() != 0 &&
       measure(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point()) < threshold)
      ++visitor.total;
  // Only what the user gave (and, with --paper, the preset) is passed on: an empty optional leaves
  // the option to the library's default.
  auto passed = [&](const auto& given, const auto& value) {
    typedef std::decay_t<decltype(value)> T;
    return given.given || o.paper ? std::optional<T>(value) : std::optional<T>();
  };
  const auto np =
    params::quality_measure(measure)
      .quality_threshold(o.threshold.given ? std::optional<double>(threshold) : std::optional<double>())
      .final_quality_threshold(o.final_threshold.given ? std::optional<double>(o.run_final_threshold())
                                                       : std::optional<double>())
      .maximum_number_of_expansions(passed(o.max_expansions, x.max_expansions))
      .number_of_iterations(passed(o.passes, x.passes))
      .maximum_running_time(o.time_limit.given ? std::optional<double>(o.run_time_limit()) : std::optional<double>())
      .vertex_placement(passed(o.placement, x.placement))
      .initial_region(passed(o.initial_region, x.initial_region))
      .do_requeue_new_elements(passed(o.requeue, x.requeue))
      .do_remesh_from_boundary_vertex(passed(o.from_boundary_vertex, x.from_boundary_vertex))
      .do_expand_when_not_better(passed(o.expand_when_not_better, x.expand_when_not_better))
      .do_retry_other_initial_regions(passed(o.retry_other_regions, x.retry_other_regions))
      .do_relocate_vertices(passed(o.relocate_vertices, x.relocate_vertices))
      .do_remove_edges(passed(o.remove_edges, x.remove_edges))
      .do_remove_faces(passed(o.remove_faces, x.remove_faces))
      .do_remove_vertices(passed(o.remove_vertices, x.remove_vertices))
      .boundary_mode(o.boundary.given ? std::optional<MB::Boundary_mode>(o.boundary.value) : std::optional<MB::Boundary_mode>())
      .boundary_tolerance(o.boundary_tolerance.given ? std::optional<double>(o.boundary_tolerance.value)
                                                     : std::optional<double>())
      .visitor(std::ref(visitor))
      .statistics(&st)
      .remaining_ill_shaped_elements(std::back_inserter(remaining))
      .facet_is_constrained_map(mt.facet_is_constrained_map())
      .edge_is_constrained_map(mt.edge_is_constrained_map())
      .vertex_is_constrained_map(mt.vertex_is_constrained_map());
#ifdef CGAL_LINKED_WITH_TBB
  if(o.threads != 1) {
    const std::size_t n = o.threads == 0 ? static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()) : o.threads;
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, n);
    return CGAL::backtrack_optimize_mesh_3<CGAL::Parallel_tag>(mt.triangulation(), np);
  }
#endif
  return CGAL::backtrack_optimize_mesh_3(mt.triangulation(), np);
}

// The run, then the classification of its leftovers.
template <class Measure_type>
CGAL::Mesh_optimization_return_code optimize(Medit_tr& mt, const Options& o, const Measure_type& measure,
                                             MB::Backtracking_statistics& st, Progress_visitor& visitor,
                                             std::vector<Leftover>& leftovers)
{
  std::vector<MB::Remaining_ill_shaped_element<Cell_handle>> remaining;
  const CGAL::Mesh_optimization_return_code code = optimize_run(mt, o, measure, st, visitor, remaining);
  leftovers = classify_leftovers(mt, measure, o.run_threshold(), remaining);
  return code;
}

// The options of a run, as a command line.
std::string settings_line(const Options& o)
{
  const Settings x = o.settings();
  std::ostringstream os;
  if(x.measure == Measure::DIHEDRAL_RANGE)
    os << "--target-min-dihedral " << o.target_min.or_default(0.) << " --target-max-dihedral "
       << o.target_max.or_default(180.);
  else
    os << "--measure " << measure_name(x.measure);
  os << " --threshold " << o.run_threshold() << " --final-threshold "
     << o.run_final_threshold() << " --max-expansions "
     << x.max_expansions << " --passes " << x.passes << " --time-limit " << o.run_time_limit() << " --placement "
     << placement_name(x.placement) << " --initial-region " << region_name(x.initial_region)
     << (x.requeue ? " --requeue" : " --no-requeue")
     << (x.from_boundary_vertex ? " --from-boundary-vertex" : " --no-from-boundary-vertex")
     << (x.expand_when_not_better ? " --expand-when-not-better" : " --no-expand-when-not-better")
     << (x.retry_other_regions ? " --retry-other-regions" : " --no-retry-other-regions")
     << (x.relocate_vertices ? " --relocate-vertices" : " --no-relocate-vertices")
     << (x.remove_edges ? " --remove-edges" : " --no-remove-edges")
     << (x.remove_faces ? " --remove-faces" : " --no-remove-faces")
     << (x.remove_vertices ? " --remove-vertices" : " --no-remove-vertices") << " --threads " << o.threads;
  if(o.boundary.or_default(MB::Boundary_mode::KEEP) == MB::Boundary_mode::TOLERANCE)
    os << " --boundary tolerance --boundary-tolerance "
       << o.boundary_tolerance.or_default(MB::Default_settings::boundary_tolerance);
  return os.str();
}

int run(const Options& o)
{
  std::ostream& out = std::cout;
  const bool verbose = !o.quiet;

  // A tetrahedral mesh file (.mesh, .vtu, .msh, TetGen) is read first: one of triangles and no
  // tetrahedron is a surface or a 2D mesh.
  MIO::Medit_mesh input;
  const std::string input_name = o.demo ? std::string("demo") : o.input;
  const bool read_first = !o.demo && !backtrack_mesh::is_triangle_mesh_file(o.input);
  if(read_first) input = MIO::read_mesh_file(o.input);
  const bool triangles_only = read_first && input.tetrahedra.empty() && !input.triangles.empty();

  // Surfaces and 2D meshes (.off, .obj, .ply, .stl, or triangles only): triangle_meshes.h.
  if(triangles_only || backtrack_mesh::is_triangle_run(o)) {
    Progress_visitor visitor;
    visitor.draw = verbose && stderr_is_terminal();
    return backtrack_mesh::run_triangle_mesh(o, visitor, g_optimizing, g_interrupted,
                                             [](const std::string& m) { throw Usage_error(m); },
                                             triangles_only ? &input : nullptr);
  }

  // Read (or make) the mesh; every check happens before anything is written.
  if(!o.histogram.empty() && !program_on_path("gnuplot"))
    throw std::runtime_error("--histogram: gnuplot not found on the PATH (install gnuplot, e.g. the Debian "
                             "package gnuplot-nox, or drop --histogram)");
  // The output files are created first (as temporary files), so that a file that cannot be
  // written is found before the work; they are renamed at the end, all together.
  std::unique_ptr<Atomic_output_file> json_file, csv_file, histogram_file;
  std::vector<std::unique_ptr<Atomic_output_file>> mesh_files; // one, or TetGen's three
  if(!o.output.empty())
    for(const std::string& path : MIO::mesh_output_files(o.output)) mesh_files.push_back(std::make_unique<Atomic_output_file>(path));
  if(!o.report_json.empty()) json_file = std::make_unique<Atomic_output_file>(o.report_json);
  if(!o.report_csv.empty()) csv_file = std::make_unique<Atomic_output_file>(o.report_csv);
  if(!o.histogram.empty()) histogram_file = std::make_unique<Atomic_output_file>(o.histogram);
  std::unique_ptr<Atomic_output_file> leftovers_file;
  if(!o.leftovers.empty()) leftovers_file = std::make_unique<Atomic_output_file>(o.leftovers);

  if(o.demo) {
    if(verbose) out << "meshing the built-in domain with CGAL Mesh_3 (no perturbation, no exudation)..." << std::endl;
    input = MIO::read_medit_text(demo_mesh_medit(), input_name);
  }
  MIO::Medit_build_options bo;
  bo.reorient = o.reorient;
  Medit_tr mt(input, bo);
  if(verbose) {
    if(mt.number_of_unused_vertices() > 0)
      std::cerr << program << ": warning: " << input_name << ": " << mt.number_of_unused_vertices()
                << " vertices in no tetrahedron were ignored" << std::endl;
    if(mt.number_of_reoriented_tetrahedra() > 0)
      std::cerr << program << ": " << input_name << ": " << mt.number_of_reoriented_tetrahedra()
                << " inverted tetrahedra reoriented" << std::endl;
    out << input_name << ": " << mt.triangulation().number_of_vertices() << " vertices, "
        << input.tetrahedra.size() << " tetrahedra, " << mt.number_of_subdomains() << " subdomain(s); kept: "
        << mt.number_of_listed_constrained_triangles() << " listed triangles of non-zero reference, "
        << mt.number_of_constrained_edges() << " edges, " << mt.number_of_constrained_vertices()
        << " corners (besides the boundary and the interfaces)\n"
        << "options" << (o.paper ? " (--paper)" : "") << ": " << settings_line(o) << "\n"
        << std::endl;
  }

  const MB::Quality_report before = report_of(mt);
  MB::Backtracking_statistics st;
  Progress_visitor visitor;
  visitor.draw = verbose && stderr_is_terminal();
  g_optimizing = 1;
  std::vector<Leftover> leftovers;
  CGAL::Mesh_optimization_return_code code = CGAL::BOUND_REACHED;
  switch(o.settings().measure) {
  case Measure::DIHEDRAL_ALPHA: code = optimize(mt, o, MB::Dihedral_and_radius_ratio_3(), st, visitor, leftovers); break;
  case Measure::GAMMA: code = optimize(mt, o, MB::Normalized_gamma_3(), st, visitor, leftovers); break;
  case Measure::ALPHA: code = optimize(mt, o, MB::Radius_ratio_3(), st, visitor, leftovers); break;
  case Measure::DIHEDRAL: code = optimize(mt, o, MB::Minimum_dihedral_angle_3(), st, visitor, leftovers); break;
  case Measure::MEAN_RATIO: code = optimize(mt, o, MB::Mean_ratio_3(), st, visitor, leftovers); break;
  case Measure::DIHEDRAL_RANGE: code = optimize(mt, o, o.range_measure(), st, visitor, leftovers); break;
  }
  visitor.finish();
  g_optimizing = 0;
  if(g_interrupted) {
    std::cerr << program << ": interrupted; nothing written" << std::endl;
    return 128 + static_cast<int>(g_interrupted);
  }
  const MB::Quality_report after = report_of(mt);

  if(verbose) {
    MIO::print_side_by_side(out, before, after, "before", "after");
    out << "\nback-tracking (" << MIO::return_code_name(code) << "):\n";
    st.print(out);
    print_leftovers(out, leftovers, o.run_threshold());
    if(o.boundary.or_default(MB::Boundary_mode::KEEP) == MB::Boundary_mode::TOLERANCE) {
      out << "\nboundary tolerance " << o.boundary_tolerance.or_default(MB::Default_settings::boundary_tolerance)
          << " of the diagonal: " << st.number_of_boundary_vertex_moves << " boundary vertex moves; volume change";
      for(const auto& v : before.volume_per_subdomain) {
        const auto a = after.volume_per_subdomain.find(v.first);
        const double change = (a == after.volume_per_subdomain.end() ? 0. : a->second) - v.second;
        out << ", subdomain " << v.first << " " << change << " (" << (v.second != 0 ? change / v.second : 0.) << ")";
      }
      out << "\n";
    }
    if(o.settings().measure == Measure::DIHEDRAL_RANGE) print_targets(out, o, mt, before, after);
    out << std::flush;
  }

  if(!mesh_files.empty()) backtrack_mesh::write_mesh_files(mesh_files, mt.to_medit(), o.write_options);
  if(json_file) {
    write_json(json_file->stream(), o, input_name, MIO::return_code_name(code), before, after, st);
    json_file->close_stream();
  }
  if(csv_file) {
    MIO::write_run_csv(csv_file->stream(), before, after, st);
    csv_file->close_stream();
  }
  if(leftovers_file) {
    write_leftovers(leftovers_file->stream(), leftovers);
    leftovers_file->close_stream();
  }
  if(histogram_file)
    draw_histogram(*histogram_file, "radius ratio (alpha) of the tetrahedra of " +
                                      std::filesystem::path(input_name).filename().string() + ", --measure " +
                                      measure_name(o.settings().measure) + " --threshold " +
                                      short_number(o.run_threshold()),
                   before, after);
  std::vector<Atomic_output_file*> outputs;
  for(const auto& f : mesh_files) outputs.push_back(f.get());
  for(Atomic_output_file* f : {json_file.get(), csv_file.get(), histogram_file.get(), leftovers_file.get()})
    outputs.push_back(f);
  for(Atomic_output_file* f : outputs)
    if(f != nullptr) {
      f->commit();
      if(verbose) out << "wrote " << f->path() << "\n";
    }
  out << std::flush;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    bool help = false;
    const Options o = parse_options(argc, argv, help);
    if(help) {
      print_help(std::cout);
      return EXIT_SUCCESS;
    }
    return run(o);
  } catch(const Usage_error& e) {
    std::cerr << program << ": " << e.what() << std::endl;
    return 2;
  } catch(const MIO::Medit_error& e) {
    std::cerr << program << ": " << e.what()
              << (e.kind() == MIO::Medit_error::INVERTED ? " (--reorient reorients them)" : "") << std::endl;
    return 1;
  } catch(const std::bad_alloc&) {
    std::cerr << program << ": out of memory" << std::endl;
    return 1;
  } catch(const std::exception& e) {
    std::cerr << program << ": " << e.what() << std::endl;
    return 1;
  }
}
