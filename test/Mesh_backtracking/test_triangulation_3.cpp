// Back-tracking on a plain CGAL::Triangulation_3 (Remeshing vertex and cell bases):
//  (a) converted from Mesh_3 output (convert_to_triangulation_3, implicit domain, two subdomains);
//  (b) read from MEDIT files with <CGAL/Mesh_backtracking/IO/medit.h>: a hand-written Gmsh-style
//      file, CGAL's own output_to_medit() of a Mesh_3 mesh, and the TetGen meshes given on the
//      command line (written at test time by `tetgen -pgYQ` and `tetgen -pq1.414gYQ`).
// For each: TDS valid, every finite cell positively oriented (exact), constrained facets (as vertex
// triples with coordinates), constrained edges and vertices unchanged, per-subdomain volume
// unchanged (relative 1e-12), worst quality not lower, no more ill-shaped cells, statistics that
// add up. The MEDIT writer is checked by a round trip.
//
// (c) An optimized C3T3: every way that copies or moves it with CGAL's copy or move constructors
//     (copy and move construction, copy and move assignment, a return without copy elision,
//     std::vector growth, std::swap, CGAL::convert_to_triangulation_3()) aborts in this build,
//     CGAL's assertions being on (each run in a child process); the safe ways give the same
//     complex: CGAL::Mesh_backtracking::copy_c3t3(), and the swap of the triangulation into a
//     Triangulation_3.
// (d) CGAL::tetrahedral_isotropic_remeshing() on a back-tracked Triangulation_3 converted from
//     Mesh_3 output (remeshing vertex and cell bases): the new cells keep the surface patch index of
//     each boundary facet they take over and the new vertices get dimension 3 and their subdomain
//     as index; the remeshing then leaves a valid mesh with the same boundary facets and patches.
//
// With `--tool FILE` (FILE holds the path of the backtrack_mesh program) the TetGen meshes also go
// through the program: read, optimize, write, read back, compare the boundary triangles, the
// edges, the corners and the volumes; two runs with the same options give the same bytes. Exits
// with 77 (skipped) when FILE or the program does not exist.
//
//   test_triangulation_3 [--tool FILE] [mesh.mesh ...]
#include "c3t3_invariants.h"
#include "triangulation_3_invariants.h"
#include "mesh_makers.h"
#include "test_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/tetrahedral_remeshing.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>

#include <CGAL/backtrack_optimize_mesh_3.h>
#include <CGAL/Mesh_backtracking/IO/medit.h>
#include <CGAL/Mesh_backtracking/copy_c3t3.h>

#if defined(__unix__) || defined(__APPLE__)
#  include <csignal>
#  include <sys/resource.h>
#  include <sys/wait.h>
#  include <unistd.h>
#  define MB_TEST_HAS_FORK 1
#endif

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

// AddressSanitizer reserves terabytes of address space: no limit on it then.
#if defined(__SANITIZE_ADDRESS__)
#define MB_TEST_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MB_TEST_ADDRESS_SANITIZER 1
#endif
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_3 Point;
typedef CGAL::Labeled_mesh_domain_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Mesh_tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Mesh_tr> C3t3;
typedef CGAL::Mesh_criteria_3<Mesh_tr> Mesh_criteria;

namespace MB = CGAL::Mesh_backtracking;
namespace MIO = CGAL::Mesh_backtracking::IO;
namespace params = CGAL::Mesh_backtracking::parameters;
typedef MIO::Medit_triangulation_3<K> Medit_tr;
using mb_test::P3;

// ---------------------------------------------------------------------------------------------
// Meshes
// ---------------------------------------------------------------------------------------------

// Two subdomains: a small ball off the centre (label 1) inside the unit ball (label 2). (With the
// small ball at the centre, Mesh_3's initial points, found from the centre outwards, would all
// lie on the small ball, and only it would be meshed.)
int two_balls_label(const Point& p)
{
  if(CGAL::squared_distance(p, Point(0.5, 0., 0.)) < 0.09) return 1;
  if(CGAL::squared_distance(p, Point(CGAL::ORIGIN)) < 1.) return 2;
  return 0;
}

C3t3 mesh_two_balls(double size)
{
  namespace p = CGAL::parameters;
  CGAL::get_default_random() = CGAL::Random(0);
  Mesh_domain domain(p::function = std::function<int(const Point&)>(two_balls_label),
                     p::bounding_object = K::Sphere_3(CGAL::ORIGIN, 4.), p::relative_error_bound = 1e-5);
  return mb_test::make_raw_mesh<C3t3>(domain, mb_test::make_criteria<Mesh_criteria>(25, size, size / 4, 3, size));
}

// The checks (TDS, snapshots before and after, statistics): triangulation_3_invariants.h.
using mb_test::check_tds;
using mb_test::boundary_is_a_sphere;
using mb_test::check_after;
using mb_test::optimize_medit;
using mb_test::No_listed;
using mb_test::No_list;
using mb_test::No_vertex_list;
template <class Tr, class Measure>
using Snapshot = mb_test::Snapshot<Tr, Measure>;


// The constrained facets of a Medit_triangulation_3 by coordinates, with the references under
// which the file lists them (empty for a facet not listed with a non-zero reference).
std::map<std::array<P3, 3>, std::multiset<int>> constrained_facets(const Medit_tr& mt)
{
  const auto& tr = mt.triangulation();
  std::map<std::array<P3, 3>, std::multiset<int>> r;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    for(int i = 0; i < 4; ++i) {
      if(!mt.is_constrained_facet(c, i)) continue;
      r[mb_test::facet_key(tr, c, i)];
    }
  const MIO::Medit_mesh& in = mt.input();
  for(std::size_t t = 0; t < in.triangles.size(); ++t) {
    if(in.triangle_references[t] == 0) continue;
    std::array<P3, 3> f;
    for(int k = 0; k < 3; ++k) f[k] = in.vertices[in.triangles[t][k]];
    std::sort(f.begin(), f.end());
    MB_CHECK(r.count(f) == 1);
    r[f].insert(in.triangle_references[t]);
  }
  return r;
}

std::set<std::array<P3, 2>> listed_edges(const MIO::Medit_mesh& m)
{
  std::set<std::array<P3, 2>> r;
  for(const auto& e : m.edges) {
    std::array<P3, 2> k = {m.vertices[e[0]], m.vertices[e[1]]};
    std::sort(k.begin(), k.end());
    r.insert(k);
  }
  return r;
}

std::set<P3> corner_points(const MIO::Medit_mesh& m)
{
  std::set<P3> r;
  for(std::size_t v : m.corners) r.insert(m.vertices[v]);
  for(std::size_t v : m.required_vertices) r.insert(m.vertices[v]);
  return r;
}

std::map<int, double> volumes_by_reference(const MIO::Medit_mesh& m)
{
  std::map<int, double> r;
  for(std::size_t t = 0; t < m.tetrahedra.size(); ++t) {
    const auto& a = m.tetrahedra[t];
    auto p = [&](int k) { return Point(m.vertices[a[k]][0], m.vertices[a[k]][1], m.vertices[a[k]][2]); };
    r[m.tetrahedron_references[t]] += CGAL::to_double(CGAL::volume(p(0), p(1), p(2), p(3)));
  }
  return r;
}

void check_same_volumes(const std::map<int, double>& a, const std::map<int, double>& b)
{
  MB_CHECK(a.size() == b.size());
  for(const auto& s : a) {
    MB_CHECK(b.count(s.first) == 1);
    MB_CHECK_MSG(std::abs(b.at(s.first) - s.second) <= 1e-12 * std::abs(s.second),
                 "volume of reference " << s.first << ": " << s.second << " -> " << b.at(s.first));
  }
}

// Writes `mt` with to_medit(), reads it back and compares what must be kept.
void check_round_trip(const Medit_tr& mt, const std::string& name)
{
  const MIO::Medit_mesh out = mt.to_medit();
  std::ostringstream os;
  MIO::write_medit(os, out);
  const MIO::Medit_mesh back = MIO::read_medit_text(os.str(), name + " (written)");
  MB_CHECK_EQUAL(back.vertices.size(), out.vertices.size());
  MB_CHECK(back.vertices == out.vertices); // coordinates read back exactly
  MB_CHECK(back.tetrahedra == out.tetrahedra);
  MB_CHECK(back.tetrahedron_references == out.tetrahedron_references);
  MB_CHECK(back.triangles == out.triangles && back.triangle_references == out.triangle_references);
  MB_CHECK(back.edges == out.edges && back.corners == out.corners);
  const Medit_tr again(back);
  check_tds(again.triangulation());
  MB_CHECK(constrained_facets(again) == constrained_facets(mt));
  MB_CHECK(listed_edges(back) == listed_edges(mt.input()));
  MB_CHECK(corner_points(back) == corner_points(mt.input()));
  MB_CHECK_EQUAL(again.triangulation().number_of_finite_cells(), mt.triangulation().number_of_finite_cells());
  std::ostringstream vtu;
  MIO::write_vtu(vtu, out);
  MB_CHECK(vtu.str().find("NumberOfCells=\"" + std::to_string(out.tetrahedra.size() + out.triangles.size()) + "\"") !=
           std::string::npos);
  for(int encoding = 0; encoding < 3; ++encoding) { // ASCII, base64, base64 + zlib: tetrahedra and triangles back
    std::ostringstream v;
    if(encoding == 0) MIO::write_vtu(v, out);
    else MIO::write_vtu_binary(v, out, encoding == 2);
    const MIO::Medit_mesh w = MIO::read_vtu_text(v.str(), name + " (written as .vtu)");
    MB_CHECK(w.vertices == out.vertices && w.tetrahedra == out.tetrahedra);
    MB_CHECK(w.tetrahedron_references == out.tetrahedron_references);
    MB_CHECK(w.triangles == out.triangles && w.triangle_references == out.triangle_references);
  }
}

// ---------------------------------------------------------------------------------------------
// (a) Mesh_3 output converted to a Triangulation_3
// ---------------------------------------------------------------------------------------------

void test_converted_mesh_3()
{
  C3t3 c3t3 = mesh_two_balls(0.1);
  MB_CHECK(c3t3.number_of_cells_in_complex() > 0);
  auto tr = CGAL::convert_to_triangulation_3(std::move(c3t3));
  typedef decltype(tr) Tr;
  check_tds(tr);
  auto run = [&tr](auto measure, double threshold, auto np, const char* name) {
    typedef decltype(measure) Measure;
    Snapshot<Tr, Measure> before(tr, measure, threshold, No_listed(), No_list(), No_vertex_list());
    MB_CHECK_MSG(before.volumes.size() == 2, before.volumes.size() << " subdomains, " << before.cells << " cells of "
                                                                    << tr.number_of_finite_cells());
    MB::Backtracking_statistics st;
    CGAL::backtrack_optimize_mesh_3(tr, params::extend(np).quality_measure(measure).quality_threshold(threshold).statistics(&st));
    check_after(tr, before, measure, threshold, st, No_listed(), No_list(), No_vertex_list());
    std::cout << name << ": " << before.cells << " cells, ill " << st.number_of_ill_shaped_elements << " -> "
              << st.number_of_ill_shaped_elements_after << ", worst " << st.worst_quality_before << " -> "
              << st.worst_quality_after << ", " << st.number_of_regions_remeshed << "/" << st.number_of_regions_tried
              << " re-meshed" << std::endl;
    return st;
  };
  const MB::Backtracking_statistics st =
    run(MB::Normalized_gamma_3(), MB::default_gamma_threshold(), CGAL::parameters::number_of_iterations(1),
        "converted Mesh_3 (defaults)");
  MB_CHECK(st.number_of_ill_shaped_elements > 0);
  MB_CHECK(st.number_of_regions_remeshed > 0);
  run(MB::Radius_ratio_3(), 0.2,
      CGAL::parameters::number_of_iterations(3).maximum_running_time(120.),
      "converted Mesh_3 (alpha 0.2, 3 passes)");
  run(MB::Minimum_dihedral_angle_3(), 0.25, CGAL::parameters::number_of_iterations(2),
      "converted Mesh_3 (dihedral 0.25)");
}

// ---------------------------------------------------------------------------------------------
// (b) MEDIT files
// ---------------------------------------------------------------------------------------------

// The unit cube cut into 6 tetrahedra around the diagonal 1-7, two references, written as Gmsh
// does (lines start with a space, MeshVersionFormatted 2, the dimension on its own line, no
// Triangles section).
const char* const gmsh_cube =
  " MeshVersionFormatted 2\n Dimension\n 3\n Vertices\n 8\n"
  " 0 0 0 1\n 1 0 0 1\n 1 1 0 1\n 0 1 0 1\n 0 0 1 1\n 1 0 1 1\n 1 1 1 1\n 0 1 1 1\n"
  " Edges\n 1\n 1 2 4\n"
  " Tetrahedra\n 6\n 1 2 3 7 10\n 1 3 4 7 10\n 1 4 8 7 10\n 1 8 5 7 20\n 1 5 6 7 20\n 1 6 2 7 20\n End\n";

void test_small_files()
{
  {
    const MIO::Medit_mesh m = MIO::read_medit_text(gmsh_cube, "gmsh_cube");
    MB_CHECK_EQUAL(m.vertices.size(), std::size_t(8));
    MB_CHECK_EQUAL(m.tetrahedra.size(), std::size_t(6));
    MB_CHECK(m.triangles.empty());
    Medit_tr mt(m);
    check_tds(mt.triangulation());
    MB_CHECK_EQUAL(mt.number_of_subdomains(), std::size_t(2));
    MB_CHECK_EQUAL(mt.reference_of_subdomain(1), 10);
    MB_CHECK_EQUAL(mt.reference_of_subdomain(2), 20);
    // 12 boundary triangles and 2 interface triangles (between references 10 and 20).
    MB_CHECK_EQUAL(constrained_facets(mt).size(), std::size_t(14));
    MB_CHECK_EQUAL(mt.triangulation().number_of_finite_cells(), std::size_t(6));
    MB_CHECK_EQUAL(mt.triangulation().number_of_cells(), std::size_t(6 + 12));
    MB_CHECK_EQUAL(mt.number_of_constrained_edges(), std::size_t(1));
    check_round_trip(mt, "gmsh_cube");
    // The written file lists the 14 constrained facets, with reference 0 (none was listed).
    const MIO::Medit_mesh out = mt.to_medit();
    MB_CHECK_EQUAL(out.triangles.size(), std::size_t(14));
    // Everything ill-shaped: every region is tried, the mesh stays valid.
    optimize_medit(mt, MB::Radius_ratio_3(), 2., params::number_of_iterations(2), "gmsh_cube (alpha < 2)");
    check_round_trip(mt, "gmsh_cube after");
  }
  {
    // CGAL's way: triangles listed twice (both orientations, one reference each), comments.
    const std::string text =
      "MeshVersionFormatted 1\nDimension 3\n# comment\nVertices\n8\n"
      "0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n0 0 1 1\n1 0 1 1\n1 1 1 1\n0 1 1 1\n"
      "Triangles\n4\n1 3 2 5\n1 2 3 0\n1 3 7 6\n1 7 3 6\n"
      "Tetrahedra\n6\n1 2 3 7 1\n1 3 4 7 1\n1 4 8 7 1\n1 8 5 7 1\n1 5 6 7 1\n1 6 2 7 1\nEnd\n";
    Medit_tr mt(MIO::read_medit_text(text, "cgal_cube"));
    check_tds(mt.triangulation());
    MB_CHECK_EQUAL(mt.number_of_listed_constrained_triangles(), std::size_t(2));
    // 12 boundary triangles and the interior triangle (1 3 7) listed with a non-zero reference.
    MB_CHECK_EQUAL(constrained_facets(mt).size(), std::size_t(13));
    const MIO::Medit_mesh out = mt.to_medit();
    // The 4 listings, in their order, then the 11 boundary triangles not listed.
    MB_CHECK_EQUAL(out.triangles.size(), std::size_t(4 + 11));
    MB_CHECK((out.triangles[0] == std::array<std::size_t, 3>{0, 2, 1}) && out.triangle_references[0] == 5);
    MB_CHECK((out.triangles[3] == std::array<std::size_t, 3>{0, 6, 2}) && out.triangle_references[3] == 6);
    check_round_trip(mt, "cgal_cube");
  }
  {
    // TetGen's way: every facet listed, interior ones with reference 0, which are no constraints.
    const std::string text =
      "MeshVersionFormatted 1\n\nDimension\n3\n\nVertices\n8\n"
      "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
      "Triangles\n2\n1 3 7 0\n1 2 3 1\n"
      "Tetrahedra\n6\n1 2 3 7 0\n1 3 4 7 0\n1 4 8 7 0\n1 8 5 7 0\n1 5 6 7 0\n1 6 2 7 0\n"
      "Corners\n8\n1\n2\n3\n4\n5\n6\n7\n8\nEnd\n";
    Medit_tr mt(MIO::read_medit_text(text, "tetgen_cube"));
    check_tds(mt.triangulation());
    MB_CHECK_EQUAL(constrained_facets(mt).size(), std::size_t(12));
    MB_CHECK_EQUAL(mt.number_of_constrained_vertices(), std::size_t(8));
    MB_CHECK_EQUAL(mt.number_of_subdomains(), std::size_t(1));
    MB_CHECK_EQUAL(mt.reference_of_subdomain(1), 0);
    const MIO::Medit_mesh out = mt.to_medit();
    MB_CHECK(out.tetrahedron_references == std::vector<int>(6, 0));
    MB_CHECK_EQUAL(out.triangles.size(), std::size_t(12)); // (1 3 7) dropped: interior, reference 0
    check_round_trip(mt, "tetgen_cube");
  }
  {
    // Reorientation.
    const std::string text =
      "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n"
      "0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n0 0 1 1\n1 0 1 1\n1 1 1 1\n0 1 1 1\n"
      "Tetrahedra\n6\n2 1 3 7 1\n1 3 4 7 1\n1 4 8 7 1\n8 1 5 7 1\n1 5 6 7 1\n1 6 2 7 1\nEnd\n";
    bool refused = false;
    try {
      Medit_tr mt(MIO::read_medit_text(text, "inverted"));
    } catch(const MIO::Medit_error& e) {
      refused = true;
      MB_CHECK(e.kind() == MIO::Medit_error::INVERTED);
      MB_CHECK_EQUAL(e.line(), std::size_t(15));
      MB_CHECK_EQUAL(std::string(e.what()), std::string("inverted:15: 2 inverted (negatively oriented) tetrahedra, the first is tetrahedron 1"));
    }
    MB_CHECK(refused);
    MIO::Medit_build_options o;
    o.reorient = true;
    Medit_tr mt(MIO::read_medit_text(text, "inverted"), o);
    MB_CHECK_EQUAL(mt.number_of_reoriented_tetrahedra(), std::size_t(2));
    check_tds(mt.triangulation());
  }
  {
    // Unused vertices are dropped, with their corners.
    const std::string text =
      "MeshVersionFormatted 1\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n5 5 5 0\n0 0 1 0\n"
      "Tetrahedra\n1\n1 2 3 5 1\nCorners\n2\n4\n5\nEnd\n";
    Medit_tr mt(MIO::read_medit_text(text, "unused"));
    MB_CHECK_EQUAL(mt.number_of_unused_vertices(), std::size_t(1));
    MB_CHECK_EQUAL(mt.triangulation().number_of_vertices(), std::size_t(4));
    check_tds(mt.triangulation());
    const MIO::Medit_mesh out = mt.to_medit();
    MB_CHECK_EQUAL(out.vertices.size(), std::size_t(4));
    MB_CHECK(out.corners == std::vector<std::size_t>{3});
  }
}

// CGAL's own MEDIT output of a Mesh_3 mesh (two subdomains), read back and optimized.
void test_cgal_medit_output()
{
  C3t3 c3t3 = mesh_two_balls(0.12);
  std::ostringstream os;
  c3t3.output_to_medit(os);
  Medit_tr mt(MIO::read_medit_text(os.str(), "two_balls"));
  check_tds(mt.triangulation());
  MB_CHECK_EQUAL(mt.triangulation().number_of_finite_cells(), c3t3.number_of_cells_in_complex());
  MB_CHECK_EQUAL(mt.number_of_subdomains(), std::size_t(2));
  // The constrained facets are the facets in the complex.
  MB_CHECK_EQUAL(constrained_facets(mt).size(), c3t3.number_of_facets_in_complex());
  check_round_trip(mt, "two_balls");
  optimize_medit(mt, MB::Normalized_gamma_3(), MB::default_gamma_threshold(), params::default_values(),
                 "two_balls MEDIT (defaults)");
  optimize_medit(mt, MB::Radius_ratio_3(), 0.15,
                 params::number_of_iterations(3).vertex_placement(MB::Vertex_placement::OPTIMIZED)
                   .do_requeue_new_elements(true).do_remesh_from_boundary_vertex(true),
                 "two_balls MEDIT (alpha 0.15, all options)");
  check_round_trip(mt, "two_balls after");
}

// The target dihedral angles: the named parameters select Dihedral_angle_range_3 and its initial
// rounds from 0.3 (the same mesh as with the measure, its threshold and the initial threshold
// given), every invariant holds with that measure, and its worst value does not decrease; without
// the initial rounds (the initial threshold at the threshold), the mesh is another one, and every
// invariant holds too.
void test_dihedral_targets(const MIO::Medit_mesh& m, const std::string& name)
{
  Medit_tr a(m), b(m), c(m);
  const MB::Dihedral_angle_range_3 range(30., 140.);
  const MB::Backtracking_statistics st =
    optimize_medit(a, range, range.default_threshold(),
                   params::maximum_number_of_expansions(20).initial_quality_threshold(0.3),
                   name + " (dihedral range 30-140, from 0.3)");
  const MB::Backtracking_statistics sc =
    optimize_medit(c, range, range.default_threshold(),
                   params::maximum_number_of_expansions(20).initial_quality_threshold(range.default_threshold()),
                   name + " (dihedral range 30-140, at the targets alone)");
  MB::Backtracking_statistics st2;
  CGAL::backtrack_optimize_mesh_3(b.triangulation(), params::target_minimum_dihedral_angle(30.)
                                                        .target_maximum_dihedral_angle(140.)
                                                        .maximum_number_of_expansions(20)
                                                        .statistics(&st2)
                                                        .facet_is_constrained_map(b.facet_is_constrained_map())
                                                        .edge_is_constrained_map(b.edge_is_constrained_map())
                                                        .vertex_is_constrained_map(b.vertex_is_constrained_map()));
  std::ostringstream x, y;
  MIO::write_medit(x, a.to_medit());
  MIO::write_medit(y, b.to_medit());
  MB_CHECK_MSG(x.str() == y.str(), "the target dihedral angles do not select Dihedral_angle_range_3(30, 140)");
  std::ostringstream z;
  MIO::write_medit(z, c.to_medit());
  MB_CHECK_MSG(z.str() != x.str(), "the initial rounds changed nothing");
  MB_CHECK(st.number_of_passes > sc.number_of_passes);
  std::cout << name << ": targets 30-140, worst " << sc.worst_quality_after << " at the targets alone, "
            << st.worst_quality_after << " from 0.3" << std::endl;
  MB_CHECK(st.worst_quality_after >= st.worst_quality_before);
  MB_CHECK(st2.number_of_ill_shaped_elements == st.number_of_ill_shaped_elements);
}

void test_tetgen_file(const std::string& path)
{
  const MIO::Medit_mesh m = MIO::read_medit_file(path);
  Medit_tr mt(m);
  check_tds(mt.triangulation());
  const std::string name = std::filesystem::path(path).filename().string();
  std::cout << name << ": " << m.vertices.size() << " vertices, " << m.tetrahedra.size() << " tetrahedra, "
            << m.triangles.size() << " triangles listed (" << mt.number_of_listed_constrained_triangles()
            << " of non-zero reference), boundary "
            << (boundary_is_a_sphere(mt.triangulation()) ? "a sphere" : "not a sphere (local TDS checks only)")
            << std::endl;
  check_round_trip(mt, name);
  const MB::Backtracking_statistics st =
    optimize_medit(mt, MB::Normalized_gamma_3(), MB::default_gamma_threshold(), params::default_values(), name + " (defaults)");
  optimize_medit(mt, MB::Radius_ratio_3(), 0.1,
                 params::number_of_iterations(3).do_requeue_new_elements(true).do_remesh_from_boundary_vertex(true)
                   .maximum_number_of_expansions(20),
                 name + " (alpha 0.1, 3 passes, requeue, boundary vertex, 20 expansions)");
  check_round_trip(mt, name + " after");
  (void)st;
  // The target dihedral angles on the quality meshes only (on a -pY mesh nearly every cell misses
  // them: minutes, more with the sanitizers).
  if(name.find("_q") != std::string::npos) test_dihedral_targets(m, name);
}

// ---------------------------------------------------------------------------------------------
// (c) Copying an optimized C3T3
// ---------------------------------------------------------------------------------------------

// Everything a complex holds, by coordinates: the cells with their subdomain indices, the facets
// in the complex with the surface patch index of each side, the edges in the complex with their
// curve indices, the corners with their indices, the dimension and index of every vertex; and
// the same as CGAL's MEDIT output, in the order of iteration.
struct C3t3_content
{
  std::map<std::array<P3, 4>, int> cells;
  std::map<std::array<P3, 3>, std::multiset<std::pair<int, int>>> facets;
  std::map<std::array<P3, 2>, int> edges;
  std::map<P3, int> corners;
  std::map<P3, std::pair<int, Mesh_tr::Vertex::Index>> vertices;
  std::string medit;
  std::size_t counts[4] = {0, 0, 0, 0};

  explicit C3t3_content(const C3t3& c3t3)
  {
    const Mesh_tr& tr = c3t3.triangulation();
    for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
      std::array<P3, 4> k;
      for(int i = 0; i < 4; ++i) k[i] = mb_test::coords(tr, c->vertex(i));
      std::sort(k.begin(), k.end());
      cells[k] = c3t3.subdomain_index(c);
    }
    for(auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c)
      for(int i = 0; i < 4; ++i)
        if(!tr.is_infinite(c, i) && c3t3.is_in_complex(c, i)) facets[mb_test::facet_key(tr, c, i)].insert(c->surface_patch_index(i));
    for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e) {
      std::array<P3, 2> k = {mb_test::coords(tr, e->first->vertex(e->second)), mb_test::coords(tr, e->first->vertex(e->third))};
      std::sort(k.begin(), k.end());
      edges[k] = c3t3.curve_index(*e);
    }
    for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) {
      vertices[mb_test::coords(tr, v)] = std::make_pair(v->in_dimension(), v->index());
      if(c3t3.is_in_complex(Mesh_tr::Vertex_handle(v))) corners[mb_test::coords(tr, v)] = c3t3.corner_index(Mesh_tr::Vertex_handle(v));
    }
    std::ostringstream os;
    os.precision(17);
    c3t3.output_to_medit(os);
    medit = os.str();
    counts[0] = c3t3.number_of_cells_in_complex();
    counts[1] = c3t3.number_of_facets_in_complex();
    counts[2] = c3t3.number_of_edges_in_complex();
    counts[3] = c3t3.number_of_vertices_in_complex();
  }

  bool operator==(const C3t3_content& o) const
  {
    return cells == o.cells && facets == o.facets && edges == o.edges && corners == o.corners &&
           vertices == o.vertices && medit == o.medit && std::equal(counts, counts + 4, o.counts);
  }
};

#ifdef MB_TEST_HAS_FORK
// Runs `f` in a child process: true if the child aborts (SIGABRT: a failed CGAL check, thrown as
// an exception that nothing catches, or thrown from a noexcept move constructor).
template <class F>
bool aborts_in_child(F f)
{
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  MB_CHECK(pid >= 0);
  if(pid == 0) {
    const rlimit no_core = {0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    std::freopen("/dev/null", "w", stderr); // std::terminate's message, expected
    f();
    std::_Exit(0);
  }
  int status = 0;
  MB_CHECK(waitpid(pid, &status, 0) == pid);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT;
}

// A return that copy elision cannot apply to (two named candidates): the complex is moved.
C3t3 return_one_of_two(C3t3& from, bool first)
{
  C3t3 a, b;
  (first ? a : b).swap(from);
  if(first) return a;
  return b;
}
#endif

void test_copy_of_optimized_c3t3()
{
  C3t3 c3t3 = mesh_two_balls(0.12);
  // Features, so that their copy is checked too: the edges of a few boundary facets become edges of
  // the complex (curves 1 to 3) and their vertices corners (indices 5 to 9); the optimizer keeps
  // them as it keeps Mesh_3's features.
  {
    const Mesh_tr& tr = c3t3.triangulation();
    std::size_t k = 0;
    for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end() && k < 12; ++f, ++k)
      for(int j = 0; j < 3; ++j) {
        const Mesh_tr::Vertex_handle a = f->first->vertex(Mesh_tr::vertex_triple_index(f->second, j));
        const Mesh_tr::Vertex_handle b = f->first->vertex(Mesh_tr::vertex_triple_index(f->second, (j + 1) % 3));
        if(!c3t3.is_in_complex(a, b)) c3t3.add_to_complex(a, b, static_cast<int>(1 + k % 3));
        if(!c3t3.is_in_complex(a)) c3t3.add_to_complex(a, static_cast<int>(5 + k % 5));
      }
    (void)tr;
  }
  MB_CHECK(c3t3.number_of_edges_in_complex() > 12 && c3t3.number_of_vertices_in_complex() > 6);
  MB::Backtracking_statistics st;
  CGAL::backtrack_optimize_mesh_3(c3t3, params::statistics(&st));
  MB_CHECK(st.number_of_regions_remeshed > 0);
  // The optimized triangulation is no longer regular: Regular_triangulation_3::is_valid() fails
  // (with an assertion inside it, in this build).
  bool regular = true;
  try {
    regular = c3t3.triangulation().is_valid();
  } catch(const CGAL::Failure_exception&) {
    regular = false;
  }
  MB_CHECK_MSG(!regular, "the optimized triangulation is still regular: the traps below cannot be shown");
  const C3t3_content before(c3t3);

#ifdef MB_TEST_HAS_FORK
  // Each trap aborts.
  struct Trap { const char* name; std::function<void()> f; };
  const std::vector<Trap> traps = {
    {"copy constructor", [&] { C3t3 copy(c3t3); }},
    {"move constructor", [&] { C3t3 moved(std::move(c3t3)); }},
    {"copy assignment", [&] { C3t3 other; other = c3t3; }},
    {"move assignment", [&] { C3t3 other; other = std::move(c3t3); }},
    {"return without copy elision", [&] { C3t3 r = return_one_of_two(c3t3, true); }},
    {"std::vector growth", [&] {
       std::vector<C3t3> v(1);
       v[0].swap(c3t3);
       v.emplace_back();
     }},
    {"std::swap", [&] { C3t3 other; std::swap(other, c3t3); }},
    {"CGAL::convert_to_triangulation_3(std::move(c3t3))", [&] { auto t = CGAL::convert_to_triangulation_3(std::move(c3t3)); }},
    {"CGAL::convert_to_triangulation_3(c3t3)", [&] { auto t = CGAL::convert_to_triangulation_3(c3t3); }}};
  for(const Trap& t : traps) {
    MB_CHECK_MSG(aborts_in_child(t.f), t.name << " of an optimized complex did not abort: CGAL's regularity check is off?");
    std::cout << "optimized C3T3: the " << t.name << " aborts, as documented" << std::endl;
  }
#else
  std::cout << "optimized C3T3: the traps are not tested (no fork())" << std::endl;
#endif

  // The safe copy: the same complex, valid, that can be optimized again.
  {
    C3t3 copy;
    MB::copy_c3t3(c3t3, copy);
    MB_CHECK_MSG(C3t3_content(copy) == before, "copy_c3t3() gave a different complex");
    MB_CHECK(C3t3_content(c3t3) == before);
    check_tds(copy.triangulation());
    // Into a complex that held something else, and into itself.
    C3t3 other = mesh_two_balls(0.2);
    MB::copy_c3t3(c3t3, other);
    MB_CHECK(C3t3_content(other) == before);
    MB::copy_c3t3(other, other);
    MB_CHECK(C3t3_content(other) == before);
    mb_test::C3T3_snapshot<C3t3, MB::Dihedral_and_radius_ratio_3> snap(copy, MB::Dihedral_and_radius_ratio_3(), 0.3);
    MB::Backtracking_statistics st2;
    CGAL::backtrack_optimize_mesh_3(copy, params::final_quality_threshold(0.35).statistics(&st2));
    mb_test::check_after(copy, snap, MB::Dihedral_and_radius_ratio_3(), 0.3, st2);
    MB_CHECK(C3t3_content(c3t3) == before); // the copy shares nothing with the source
    std::cout << "optimized C3T3: copy_c3t3() gives the same complex (" << before.counts[0] << " cells, "
              << before.counts[1] << " facets, " << before.counts[2] << " edges, " << before.counts[3]
              << " corners)" << std::endl;
  }
  // The safe conversion: the triangulation swapped into a Triangulation_3 (no copy, no check).
  {
    C3t3 copy;
    MB::copy_c3t3(c3t3, copy);
    std::map<std::array<P3, 4>, int> cells;
    CGAL::Triangulation_3<Mesh_tr::Geom_traits, Mesh_tr::Triangulation_data_structure> tr;
    tr.swap(copy.triangulation());
    copy.clear();
    check_tds(tr);
    for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
      if(c->subdomain_index() == 0) continue;
      std::array<P3, 4> k;
      for(int i = 0; i < 4; ++i) k[i] = mb_test::coords(tr, c->vertex(i));
      std::sort(k.begin(), k.end());
      cells[k] = c->subdomain_index();
    }
    MB_CHECK(cells == before.cells);
    MB_CHECK_EQUAL(copy.number_of_cells_in_complex(), std::size_t(0));
  }
}

// ---------------------------------------------------------------------------------------------
// (d) Tetrahedral remeshing after back-tracking a Triangulation_3
// ---------------------------------------------------------------------------------------------

template <class Tr>
struct Boundary_content
{
  typedef typename Tr::Cell::Surface_patch_index Patch;
  // The constrained facets (between different subdomains) with the patch index of each side.
  std::map<std::array<P3, 3>, std::pair<Patch, Patch>> facets;
  std::map<int, CGAL::Exact_rational> volumes;

  explicit Boundary_content(const Tr& tr)
  {
    for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
      if(c->subdomain_index() != 0) volumes[c->subdomain_index()] += mb_test::exact_cell_volume(tr, c);
      for(int i = 0; i < 4; ++i) {
        const auto n = c->neighbor(i);
        if(n->subdomain_index() == c->subdomain_index() || c->subdomain_index() == 0) continue;
        facets[mb_test::facet_key(tr, c, i)] = std::make_pair(c->surface_patch_index(i), n->surface_patch_index(n->index(c)));
      }
    }
  }
};

void test_tetrahedral_remeshing_after_backtracking()
{
  C3t3 c3t3 = mesh_two_balls(0.12);
  auto tr = CGAL::convert_to_triangulation_3(std::move(c3t3)); // before back-tracking: no trap
  typedef decltype(tr) Tr;
  // Patch indices that the remeshing's fallback for a facet without one (the ordered pair of its
  // subdomain indices) cannot give back: a facet that lost its patch is then seen.
  for(auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c)
    for(int i = 0; i < 4; ++i) {
      const auto p = c->surface_patch_index(i);
      if(p != Tr::Cell::Surface_patch_index()) c->set_surface_patch_index(i, std::make_pair(p.first + 10, p.second + 20));
    }
  const Boundary_content<Tr> before(tr);
  for(const auto& f : before.facets) MB_CHECK(f.second.first == f.second.second && f.second.first.first >= 10);
  MB_CHECK(before.volumes.size() == 2);
  std::set<P3> old_vertices;
  for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) old_vertices.insert(mb_test::coords(tr, v));

  MB::Backtracking_statistics st;
  // Without the removals, which leave no region to re-mesh from a new vertex on this input.
  CGAL::backtrack_optimize_mesh_3(tr, params::statistics(&st).do_remove_edges(false).do_remove_faces(false));
  MB_CHECK(st.number_of_regions_remeshed > 0);
  const Boundary_content<Tr> after(tr);
  std::size_t differ = 0;
  for(const auto& f : after.facets)
    if(before.facets.count(f.first) == 0 || before.facets.at(f.first) != f.second) ++differ;
  MB_CHECK_MSG(after.facets.size() == before.facets.size() && differ == 0,
               differ << " of " << after.facets.size() << " boundary facets lost their surface patch index on one side");
  MB_CHECK(after.volumes == before.volumes);
  std::size_t new_vertices = 0, wrong = 0;
  for(auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) {
    if(old_vertices.count(mb_test::coords(tr, v)) > 0) continue;
    ++new_vertices;
    const int s = v->cell()->subdomain_index();
    if(v->in_dimension() != 3 || !(v->index() == Tr::Vertex::Index(s))) ++wrong;
  }
  MB_CHECK(new_vertices > 0);
  MB_CHECK_MSG(wrong == 0, wrong << " of " << new_vertices << " new vertices without dimension 3 and their subdomain as index");

  // The remeshing, the boundary protected, at the mean edge length (it flips, collapses, splits and
  // smooths without refining much): valid, the same boundary facets and patches, the same volumes.
  double length = 0;
  std::size_t edges = 0;
  for(auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e, ++edges)
    length += std::sqrt(CGAL::to_double(tr.segment(*e).squared_length()));
  const std::size_t cells_before = tr.number_of_finite_cells();
  const auto start = std::chrono::steady_clock::now();
  CGAL::tetrahedral_isotropic_remeshing(tr, length / static_cast<double>(edges),
                                        CGAL::parameters::number_of_iterations(1).remesh_boundaries(false));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  check_tds(tr);
  const Boundary_content<Tr> remeshed(tr);
  differ = 0;
  for(const auto& f : remeshed.facets)
    if(before.facets.count(f.first) == 0 || before.facets.at(f.first) != f.second) ++differ;
  MB_CHECK_MSG(remeshed.facets.size() == before.facets.size() && differ == 0,
               "after tetrahedral remeshing, " << remeshed.facets.size() << " boundary facets ("
                 << before.facets.size() << " before), " << differ << " changed or with another patch");
  MB_CHECK(remeshed.volumes == before.volumes);
  std::cout << "tetrahedral remeshing after back-tracking: " << before.facets.size()
            << " boundary facets and their patches kept, " << new_vertices << " new vertices of dimension 3, "
            << cells_before << " -> " << tr.number_of_finite_cells() << " cells by the remeshing in " << seconds << " s"
            << std::endl;
}

// ---------------------------------------------------------------------------------------------
// The program
// ---------------------------------------------------------------------------------------------

std::string read_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  MB_CHECK_MSG(in, "cannot read " << path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

int run_tool(const std::string& tool, const std::vector<std::string>& args)
{
  std::string command = "\"" + tool + "\"";
  for(const std::string& a : args) command += " \"" + a + "\"";
  std::cout << "$ " << command << std::endl;
  const int status = std::system(command.c_str());
  return status;
}

// The values of the cell data array `name` of a .vtu file written by write_vtu() (ASCII).
std::vector<double> vtu_cell_data(const std::string& text, const std::string& name)
{
  const std::size_t at = text.find("Name=\"" + name + "\"");
  MB_CHECK_MSG(at != std::string::npos, "no cell data '" << name << "'");
  const std::size_t begin = text.find('>', at) + 1, end = text.find("</DataArray>", begin);
  std::istringstream in(text.substr(begin, end - begin));
  std::vector<double> values;
  for(double x; in >> x;) values.push_back(x);
  return values;
}

// --leftovers: the cells left below the threshold, each with a reason; those said to be bound by
// a boundary triangle stand on a triangle of the output's boundary whose bound, computed here
// again, is the one written and is below the threshold. The program's defaults (`measure`, the
// default measure) or --paper (the normalized gamma).
template <class Measure>
void check_leftovers(const std::string& tool, const std::string& path, const std::string& work, const std::string& name,
                     const Measure& gamma, double threshold)
{
  const bool paper = std::is_same<Measure, MB::Normalized_gamma_3>::value;
  const std::string out = work + "/" + name + ".left.mesh", left = work + "/" + name + ".left.vtu";
  std::vector<std::string> args = {path, "-o", out, "--quiet", "--leftovers", left};
  if(paper) args.push_back("--paper");
  MB_CHECK(run_tool(tool, args) == 0);
  const MIO::Medit_mesh m = MIO::read_medit_file(out);
  const Medit_tr after(m);
  std::multiset<std::array<P3, 4>> below;
  for(auto c = after.triangulation().finite_cells_begin(); c != after.triangulation().finite_cells_end(); ++c)
    if(c->subdomain_index() != 0 &&
       gamma(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point()) < threshold) {
      std::array<P3, 4> k;
      for(int i = 0; i < 4; ++i) k[i] = mb_test::coords(after.triangulation(), c->vertex(i));
      std::sort(k.begin(), k.end());
      below.insert(k);
    }
  // The boundary triangles of the output, by their points.
  std::set<std::array<P3, 3>> boundary;
  for(auto c = after.triangulation().all_cells_begin(); c != after.triangulation().all_cells_end(); ++c)
    for(int i = 0; i < 4; ++i) {
      if(after.triangulation().is_infinite(c, i)) continue;
      const auto n = c->neighbor(i);
      if(after.triangulation().is_infinite(n) || n->subdomain_index() != c->subdomain_index() ||
         after.is_constrained_facet(c, i))
        boundary.insert(mb_test::facet_key(after.triangulation(), c, i));
    }
  const std::string text = read_bytes(left);
  const MIO::Medit_mesh lo = MIO::read_vtu_file(left);
  const std::vector<double> quality = vtu_cell_data(text, "quality"), reason = vtu_cell_data(text, "reason"),
                            bound = vtu_cell_data(text, "bound");
  MB_CHECK(lo.tetrahedra.size() == below.size() && quality.size() == below.size() && reason.size() == below.size() &&
           bound.size() == below.size());
  std::multiset<std::array<P3, 4>> written;
  std::size_t on_triangle = 0;
  for(std::size_t i = 0; i < lo.tetrahedra.size(); ++i) {
    std::array<P3, 4> k;
    std::array<Point, 4> p;
    for(int j = 0; j < 4; ++j) {
      const auto& v = lo.vertices[lo.tetrahedra[i][j]];
      k[j] = P3{v[0], v[1], v[2]};
      p[j] = Point(v[0], v[1], v[2]);
    }
    MB_CHECK(std::abs(quality[i] - gamma(p[0], p[1], p[2], p[3])) <= 1e-12 && quality[i] < threshold);
    MB_CHECK(reason[i] >= 1 && reason[i] <= 8);
    if(reason[i] == 1) {
      ++on_triangle;
      double best = std::numeric_limits<double>::infinity();
      for(int f = 0; f < 4; ++f) {
        std::array<P3, 3> t = {k[(f + 1) % 4], k[(f + 2) % 4], k[(f + 3) % 4]};
        std::sort(t.begin(), t.end());
        if(boundary.count(t) > 0)
          best = (std::min)(best, MB::quality_upper_bound_on_triangle(gamma, p[(f + 1) % 4], p[(f + 2) % 4], p[(f + 3) % 4]));
      }
      MB_CHECK_MSG(best == bound[i] && bound[i] < threshold, "leftover " << i << ": bound " << bound[i] << ", recomputed " << best);
    } else if(reason[i] != 2) {
      MB_CHECK(bound[i] == -1.);
    }
    std::sort(k.begin(), k.end());
    written.insert(k);
  }
  MB_CHECK_MSG(written == below, "the leftovers of " << left << " are not the cells of " << out << " below the threshold");
  std::cout << name << (paper ? " (--paper)" : " (defaults)") << ": " << below.size()
            << " cells left below the threshold, " << on_triangle << " bound by a boundary triangle" << std::endl;
}

// The two reasons proven by the boundary, on one tetrahedron each (every face on the boundary):
// one standing on a flat triangle (bound by the triangle: no tetrahedron on it reaches 0.3), one
// with a dihedral angle of 10 degrees along a boundary edge and no bad face (bound by the edge:
// 10 degrees is 0.142 of the regular tetrahedron's angle).
void test_leftover_reasons(const std::string& tool, const std::string& work)
{
  const double c = std::cos(10. * CGAL_PI / 180.), s = std::sin(10. * CGAL_PI / 180.);
  const std::vector<std::pair<std::array<Point, 4>, int>> cases = {
    {{Point(0, 0, 0), Point(1, 0, 0), Point(0.5, 0.02, 0), Point(0.5, 0.3, 0.5)}, 1},
    {{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, c, s)}, 2}};
  const MB::Dihedral_and_radius_ratio_3 measure;
  for(const auto& k : cases) {
    std::array<Point, 4> p = k.first;
    if(CGAL::orientation(p[0], p[1], p[2], p[3]) != CGAL::POSITIVE) std::swap(p[0], p[1]);
    std::ostringstream os;
    os.precision(17);
    os << "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n";
    for(const Point& q : p) os << q.x() << " " << q.y() << " " << q.z() << " 0\n";
    os << "Tetrahedra\n1\n1 2 3 4 1\nEnd\n";
    const std::string in = work + "/reason" + std::to_string(k.second) + ".mesh";
    const std::string left = work + "/reason" + std::to_string(k.second) + ".vtu";
    std::ofstream(in) << os.str();
    MB_CHECK(run_tool(tool, {in, "--quiet", "--leftovers", left}) == 0);
    const std::string text = read_bytes(left);
    const std::vector<double> reason = vtu_cell_data(text, "reason"), bound = vtu_cell_data(text, "bound");
    MB_CHECK(reason.size() == 1 && bound.size() == 1);
    double expected = std::numeric_limits<double>::infinity();
    if(k.second == 1) {
      for(int f = 0; f < 4; ++f)
        expected = (std::min)(expected, MB::quality_upper_bound_on_triangle(measure, p[(f + 1) % 4], p[(f + 2) % 4], p[(f + 3) % 4]));
    } else {
      expected = MB::quality_upper_bound_for_dihedral_angle(measure, 10.);
    }
    std::cout << "leftover reason " << reason[0] << ", bound " << bound[0] << " (expected reason " << k.second
              << ", bound " << expected << ")" << std::endl;
    MB_CHECK(reason[0] == k.second);
    MB_CHECK(expected < 0.3 && std::abs(bound[0] - expected) < 1e-6);
  }
}

void test_tool_on(const std::string& tool, const std::string& path, const std::string& work, bool heavy)
{
  const std::string name = std::filesystem::path(path).stem().string();
  const MIO::Medit_mesh in = MIO::read_medit_file(path);
  const Medit_tr before(in);
  const auto facets_before = constrained_facets(before);

  // The library's defaults take a minute or two on the larger TetGen meshes: they are run on the
  // first (small) mesh, the paper's settings on the others.
  std::vector<std::vector<std::string>> option_sets = {{}};
  if(!heavy) option_sets[0] = {"--paper"};
  if(heavy) {
    option_sets.push_back({"--paper"});
    option_sets.push_back({"--measure", "alpha", "--threshold", "0.1", "--passes", "3", "--max-expansions", "20",
                           "--placement", "centroid", "--initial-region", "edge", "--no-requeue",
                           "--no-from-boundary-vertex", "--no-expand-when-not-better"});
  }
  // What the library itself writes with its defaults and with paper_settings(): the program
  // must write the same bytes without options and with --paper.
  auto library_output = [&in](const auto& np) {
    Medit_tr t(in);
    CGAL::backtrack_optimize_mesh_3(t.triangulation(), np.facet_is_constrained_map(t.facet_is_constrained_map())
                                                         .edge_is_constrained_map(t.edge_is_constrained_map())
                                                         .vertex_is_constrained_map(t.vertex_is_constrained_map()));
    std::ostringstream os;
    MIO::write_medit(os, t.to_medit());
    return os.str();
  };
  std::vector<std::string> expected(option_sets.size());
  if(heavy) {
    expected[0] = library_output(params::default_values());
    expected[1] = library_output(params::paper_settings());
  } else {
    expected[0] = library_output(params::paper_settings());
  }
  for(std::size_t k = 0; k < option_sets.size(); ++k) {
    const std::string out1 = work + "/" + name + ".out" + std::to_string(k) + "a.mesh";
    const std::string out2 = work + "/" + name + ".out" + std::to_string(k) + "b.mesh";
    std::vector<std::string> args = {path, "-o", out1, "--quiet"};
    args.insert(args.end(), option_sets[k].begin(), option_sets[k].end());
    MB_CHECK(run_tool(tool, args) == 0);
    args[2] = out2;
    MB_CHECK(run_tool(tool, args) == 0);
    MB_CHECK_MSG(read_bytes(out1) == read_bytes(out2), "two runs with the same options differ: " << out1 << " " << out2);
    if(!expected[k].empty())
      MB_CHECK_MSG(read_bytes(out1) == expected[k],
                   out1 << " differs from the library's output with "
                        << (option_sets[k].empty() ? "its default parameters: the program's defaults are not the library's"
                                                   : "paper_settings(): the program's --paper is not the library's"));

    const MIO::Medit_mesh out = MIO::read_medit_file(out1);
    const Medit_tr after(out);
    check_tds(after.triangulation());
    // The boundary triangles (and interfaces, listed triangles of non-zero reference) with their
    // references, the edges and the corners are those of the input.
    MB_CHECK_MSG(constrained_facets(after) == facets_before, "the constrained facets of " << out1 << " differ from the input's");
    MB_CHECK(listed_edges(out) == listed_edges(in));
    MB_CHECK(corner_points(out) == corner_points(in));
    check_same_volumes(volumes_by_reference(in), volumes_by_reference(out));
    std::cout << name << " through the program (options set " << k << "): " << in.tetrahedra.size()
              << " -> " << out.tetrahedra.size() << " tetrahedra, boundary kept" << std::endl;
  }
  // VTU output and reports.
  const std::string vtu = work + "/" + name + ".vtu";
  MB_CHECK(run_tool(tool, {path, "-o", vtu, "--quiet", "--paper", "--report-json", work + "/" + name + ".json"}) == 0);
  const std::string text = read_bytes(vtu);
  MB_CHECK(text.compare(0, 5, "<?xml") == 0);
  MB_CHECK(text.find("</VTKFile>") != std::string::npos);
  MB_CHECK(read_bytes(work + "/" + name + ".json").find("\"statistics\"") != std::string::npos);
  if(heavy) check_leftovers(tool, path, work, name, MB::Dihedral_and_radius_ratio_3(), 0.3);
  else check_leftovers(tool, path, work, name, MB::Normalized_gamma_3(), MB::default_gamma_threshold());
}

// ---------------------------------------------------------------------------------------------
// Global checks of the MEDIT input: the mesh must be embedded
// ---------------------------------------------------------------------------------------------

// `m` with a copy of its tetrahedra appended, the copy's points mapped by `f` (references + 100).
template <class F>
MIO::Medit_mesh with_copy(const MIO::Medit_mesh& m, const F& f)
{
  MIO::Medit_mesh r = m;
  const std::size_t nv = m.vertices.size();
  for(std::size_t i = 0; i < nv; ++i) {
    r.vertices.push_back(f(m.vertices[i]));
    r.vertex_references.push_back(m.vertex_references[i]);
  }
  for(std::size_t t = 0; t < m.tetrahedra.size(); ++t) {
    auto a = m.tetrahedra[t];
    for(std::size_t& v : a) v += nv;
    r.tetrahedra.push_back(a);
    r.tetrahedron_references.push_back(m.tetrahedron_references[t] + 100);
  }
  r.triangles.clear();
  r.triangle_references.clear();
  r.edges.clear();
  r.edge_references.clear();
  r.corners.clear();
  r.vertex_lines.clear();
  r.tetrahedron_lines.clear();
  r.triangle_lines.clear();
  r.edge_lines.clear();
  r.corner_lines.clear();
  return r;
}

// The error of building `m`, or "" if it is accepted.
std::string build_error(const MIO::Medit_mesh& m, MIO::Medit_error::Kind* kind = nullptr)
{
  try {
    Medit_tr mt(m);
  } catch(const MIO::Medit_error& e) {
    if(kind) *kind = e.kind();
    return e.what();
  }
  return "";
}

// An n x n x n grid of cubes, each cut into the 6 tetrahedra around its diagonal, the points moved
// by up to 0.05 (of a spacing of 1) by a fixed sequence: 6 n^3 well-shaped cells.
MIO::Medit_mesh grid_mesh(int n)
{
  MIO::Medit_mesh m;
  m.name = "grid";
  const int s = n + 1;
  for(int k = 0; k <= n; ++k)
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i) {
        const int h = (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
        auto jitter = [](int x) { return 0.05 * (static_cast<double>(((x % 1000) + 1000) % 1000) / 500. - 1.); };
        m.vertices.push_back({i + jitter(h), j + jitter(h / 7), k + jitter(h / 49)});
        m.vertex_references.push_back(0);
      }
  auto id = [s](int i, int j, int k) { return static_cast<std::size_t>(i + s * (j + s * k)); };
  for(int k = 0; k < n; ++k)
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i) {
        const std::size_t c[8] = {id(i, j, k),         id(i + 1, j, k),         id(i + 1, j + 1, k),
                                  id(i, j + 1, k),     id(i, j, k + 1),         id(i + 1, j, k + 1),
                                  id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        // The six tetrahedra of the cube around the diagonal 0-6 (as the cube of the small files).
        const int t[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
        for(const auto& q : t) {
          m.tetrahedra.push_back({c[q[0]], c[q[1]], c[q[2]], c[q[3]]});
          m.tetrahedron_references.push_back(1);
        }
      }
  return m;
}

// Accepted by every local check, refused by the global ones: two copies of a Mesh_3 mesh that
// overlap and share no vertex, a small copy inside it, tetrahedra that wind twice around an edge.
// Also: no Dimension, a count that claims more entries than memory holds; the cost on 48,000 cells.
void test_embedding_checks()
{
  C3t3 c3t3 = mesh_two_balls(0.15);
  std::ostringstream os;
  c3t3.output_to_medit(os);
  const MIO::Medit_mesh m = MIO::read_medit_text(os.str(), "two_balls");
  MB_CHECK_EQUAL(build_error(m), std::string());
  auto refused = [](const MIO::Medit_mesh& mesh, const std::string& what, const char* name) {
    MIO::Medit_error::Kind kind = MIO::Medit_error::EMPTY;
    const std::string e = build_error(mesh, &kind);
    std::cout << name << " (" << mesh.tetrahedra.size() << " tetrahedra): " << (e.empty() ? "accepted" : e) << std::endl;
    MB_CHECK_MSG(e.find(what) != std::string::npos, name << ": '" << what << "' expected, got '" << e << "'");
    MB_CHECK(kind == MIO::Medit_error::NOT_EMBEDDED);
  };
  // The copy moved by a third of the radius: the two spheres cross.
  refused(with_copy(m, [](const P3& p) { return P3{p[0] + 0.3137, p[1] + 0.2113, p[2] + 0.1171}; }),
          "the boundary intersects itself: boundary triangles", "two overlapping copies");
  // The copy scaled by 0.2 around a point of the big ball: inside it, boundaries apart.
  refused(with_copy(m, [](const P3& p) { return P3{-0.4 + 0.2 * p[0], 0.1 + 0.2 * p[1], 0.05 + 0.2 * p[2]}; }),
          "the tetrahedra overlap: vertex ", "a copy inside");
  // n tetrahedra around the edge from (0, 0, -1) to (0, 0, 1), each turning by 4 pi / n.
  {
    MIO::Medit_mesh w;
    w.name = "winding";
    const int n = 7;
    w.vertices = {{0., 0., -1.}, {0., 0., 1.}};
    for(int k = 0; k < n; ++k) {
      const double a = 4. * CGAL_PI * k / n;
      w.vertices.push_back({std::cos(a), std::sin(a), 0.});
    }
    w.vertex_references.assign(w.vertices.size(), 0);
    for(int k = 0; k < n; ++k) {
      w.tetrahedra.push_back({1, 0, std::size_t(2 + k), std::size_t(2 + (k + 1) % n)});
      w.tetrahedron_references.push_back(1);
    }
    MIO::Medit_build_options o;
    o.reorient = true; // whatever the orientation of the first cell
    bool refused_twice = false;
    try {
      Medit_tr mt(w, o);
    } catch(const MIO::Medit_error& e) {
      std::cout << "winding twice: " << e.what() << std::endl;
      refused_twice = e.kind() == MIO::Medit_error::NOT_EMBEDDED &&
                      std::string(e.what()).find("the boundary intersects itself") != std::string::npos;
    }
    MB_CHECK_MSG(refused_twice, "tetrahedra winding twice around an edge accepted");
    // Once around (the same construction, 2 pi / n): accepted.
    for(int k = 0; k < n; ++k) {
      const double a = 2. * CGAL_PI * k / n;
      w.vertices[std::size_t(2 + k)] = {std::cos(a), std::sin(a), 0.};
    }
    Medit_tr once(w, o);
    check_tds(once.triangulation());
  }
  // No Dimension: refused.
  {
    std::string text = os.str();
    const std::size_t at = text.find("Dimension 3\n");
    MB_CHECK(at != std::string::npos);
    text.erase(at, std::string("Dimension 3\n").size());
    bool refused_dimension = false;
    try {
      MIO::read_medit_text(text, "no_dimension");
    } catch(const MIO::Medit_error& e) {
      refused_dimension = e.kind() == MIO::Medit_error::SYNTAX && e.line() == 1 &&
                          std::string(e.what()).find("no Dimension section") != std::string::npos;
      std::cout << "no Dimension: " << e.what() << std::endl;
    }
    MB_CHECK_MSG(refused_dimension, "a file without Dimension accepted");
  }
#if defined(MB_TEST_HAS_FORK) && !defined(MB_TEST_ADDRESS_SANITIZER)
  // A count that the file's length allows (a long comment) but memory does not: the reader's
  // error, not std::bad_alloc, with the address space limited to 512 MB more than in use.
  {
    const std::size_t n = std::size_t(48) << 20;
    std::string text = "MeshVersionFormatted 1\nDimension 3\nVertices\n" + std::to_string(n) + "\n#";
    text.append(n, 'x');
    text += "\n0 0 0 0\n";
    struct rlimit old_limit;
    MB_CHECK(getrlimit(RLIMIT_AS, &old_limit) == 0);
    std::size_t pages = 0;
    {
      std::ifstream statm("/proc/self/statm");
      statm >> pages;
    }
    if(pages > 0) {
      struct rlimit limit = old_limit;
      limit.rlim_cur = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + (rlim_t(512) << 20);
      if(old_limit.rlim_cur == RLIM_INFINITY || limit.rlim_cur < old_limit.rlim_cur) {
        MB_CHECK(setrlimit(RLIMIT_AS, &limit) == 0);
        std::string error;
        try {
          MIO::read_medit_text(text, "huge_count");
        } catch(const MIO::Medit_error& e) {
          error = e.what();
        } catch(const std::bad_alloc&) {
          error = "std::bad_alloc";
        }
        MB_CHECK(setrlimit(RLIMIT_AS, &old_limit) == 0);
        std::cout << "a count of " << n << " vertices in a file of " << text.size() << " bytes: " << error << std::endl;
        MB_CHECK_MSG(error.find("truncated Vertices section: 1 of") != std::string::npos, error);
      }
    }
  }
#endif
  // The cost of the checks on 48,000 cells, and two copies of it refused.
  {
    const MIO::Medit_mesh g = grid_mesh(20);
    CGAL::Real_timer timer;
    timer.start();
    Medit_tr mt(g);
    timer.stop();
    MB_CHECK_EQUAL(mt.triangulation().number_of_finite_cells(), std::size_t(48000));
    std::cout << "grid of " << g.tetrahedra.size() << " tetrahedra built and checked in " << timer.time() << " s" << std::endl;
    refused(with_copy(g, [](const P3& p) { return P3{p[0] + 10.25, p[1] + 0.5, p[2] + 0.5}; }),
            "the boundary intersects itself", "two overlapping grids");
    refused(with_copy(g, [](const P3& p) { return P3{5.1 + 0.25 * p[0], 5.2 + 0.25 * p[1], 5.3 + 0.25 * p[2]}; }),
            "the tetrahedra overlap", "a grid inside a grid");
  }
}

int main(int argc, char** argv)
{
  std::cout << "seed " << CGAL::get_default_random().get_seed() << std::endl;
  std::string tool_file;
  std::vector<std::string> meshes;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--tool" && i + 1 < argc) tool_file = argv[++i];
    else meshes.push_back(a);
  }

  if(!tool_file.empty()) {
    std::ifstream in(tool_file);
    std::string tool;
    std::getline(in, tool);
    if(!in.good() && tool.empty()) {
      std::cout << "SKIPPED: " << tool_file << " not found (backtrack_mesh not built)" << std::endl;
      return 77;
    }
    if(!std::filesystem::exists(tool)) {
      std::cout << "SKIPPED: " << tool << " not found (backtrack_mesh not built)" << std::endl;
      return 77;
    }
    const std::string work = "triangulation_3_tool";
    std::filesystem::create_directories(work);
    test_leftover_reasons(tool, work);
    for(std::size_t i = 0; i < meshes.size(); ++i) test_tool_on(tool, meshes[i], work, i == 0);
    std::cout << "done" << std::endl;
    return EXIT_SUCCESS;
  }

  test_small_files();
  test_embedding_checks();
  test_converted_mesh_3();
  test_cgal_medit_output();
  test_copy_of_optimized_c3t3();
  test_tetrahedral_remeshing_after_backtracking();
  for(const std::string& m : meshes) test_tetgen_file(m);
  std::cout << "done" << std::endl;
  return EXIT_SUCCESS;
}
