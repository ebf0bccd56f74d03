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
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>

#include <CGAL/backtrack_optimize_surface_mesh.h>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <set>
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

// ---------------------------------------------------------------------------------------------
// The cavity engine on small hand-built surface meshes, called directly (`Cavity_engine` on the
// `Face_graph_adaptor`, its region grower and `apply()`), with outcomes derived by hand.
// ---------------------------------------------------------------------------------------------

namespace MBI = CGAL::Mesh_backtracking::internal;
typedef SM::Property_map<SM::Vertex_index, Point> SM_points;
typedef SM::Property_map<SM::Face_index, int> SM_patches;
typedef CGAL::Constant_property_map<SM::Edge_index, bool> SM_no_edges;
typedef CGAL::Constant_property_map<SM::Vertex_index, bool> SM_no_vertices;
typedef MBI::Face_graph_adaptor<SM, SM_points, K, SM_no_edges, SM_no_vertices, SM_patches> SM_adaptor;
typedef MBI::Cavity_engine<SM_adaptor, MB::Triangle_radius_ratio> SM_engine;
typedef std::array<Point, 3> SM_face_key;

SM_face_key sm_face_key(const Point& a, const Point& b, const Point& c)
{
  SM_face_key k = {a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

SM_face_key sm_face_key(const SM& sm, SM::Face_index f)
{
  const SM::Halfedge_index h = sm.halfedge(f);
  return sm_face_key(sm.point(sm.source(h)), sm.point(sm.target(h)), sm.point(sm.target(sm.next(h))));
}

// A mesh of the points lifted by `z` and the triangles `tris` (indices, counter-clockwise seen from
// above), with a patch map (every face in patch 1).
template <class Lift>
SM lifted_mesh(const std::vector<K::Point_2>& pts, const std::vector<std::array<int, 3>>& tris, Lift z)
{
  SM sm;
  std::vector<SM::Vertex_index> v;
  for(const K::Point_2& p : pts) v.push_back(sm.add_vertex(Point(p.x(), p.y(), z(p.x(), p.y()))));
  for(const auto& t : tris) MB_CHECK(sm.add_face(v[t[0]], v[t[1]], v[t[2]]) != SM::null_face());
  SM_patches patches = sm.add_property_map<SM::Face_index, int>("f:engine_test_patch", 1).first;
  (void)patches;
  MB_CHECK(CGAL::is_valid_polygon_mesh(sm) && CGAL::is_triangle_mesh(sm));
  return sm;
}

SM_patches patches_of(SM& sm) { return sm.property_map<SM::Face_index, int>("f:engine_test_patch").first; }

SM::Face_index sm_face(const SM& sm, const SM_face_key& k)
{
  for(SM::Face_index f : sm.faces())
    if(sm_face_key(sm, f) == k) return f;
  return SM::null_face();
}

SM::Vertex_index sm_vertex(const SM& sm, const Point& p)
{
  for(SM::Vertex_index v : sm.vertices())
    if(sm.point(v) == p) return v;
  return SM::null_vertex();
}

std::set<SM_face_key> sm_region(const SM& sm, const SM_engine::Region_grower& g)
{
  std::set<SM_face_key> s;
  for(SM::Face_index f : g.cells()) s.insert(sm_face_key(sm, f));
  return s;
}

// The boundary edges of the last region, directed as the region sees them (vertex i + 1 to i + 2).
std::set<std::pair<Point, Point>> sm_boundary(const SM_adaptor& ad, const SM_engine::Region_grower& g)
{
  std::set<std::pair<Point, Point>> s;
  for(const auto& e : g.boundary())
    s.insert(std::make_pair(ad.point(ad.vertex(e.first, (e.second + 1) % 3)), ad.point(ad.vertex(e.first, (e.second + 2) % 3))));
  return s;
}

// The border edges, as point pairs.
std::set<std::pair<Point, Point>> border_edges(const SM& sm)
{
  std::set<std::pair<Point, Point>> s;
  for(SM::Halfedge_index h : sm.halfedges())
    if(sm.is_border(h)) s.insert(std::make_pair(sm.point(sm.source(h)), sm.point(sm.target(h))));
  return s;
}

// The mesh seen from above (every face counter-clockwise in the xy plane, exact) and its area
// there, exactly.
CGAL::Exact_rational xy_area(const SM& sm)
{
  typedef CGAL::Simple_cartesian<CGAL::Exact_rational>::Point_2 QP;
  CGAL::Exact_rational a = 0;
  for(SM::Face_index f : sm.faces()) {
    const SM::Halfedge_index h = sm.halfedge(f);
    const Point p = sm.point(sm.source(h)), q = sm.point(sm.target(h)), r = sm.point(sm.target(sm.next(h)));
    MB_CHECK(CGAL::orientation(K::Point_2(p.x(), p.y()), K::Point_2(q.x(), q.y()), K::Point_2(r.x(), r.y())) == CGAL::LEFT_TURN);
    a += CGAL::area(QP(p.x(), p.y()), QP(q.x(), q.y()), QP(r.x(), r.y()));
  }
  return a;
}

double sm_worst(const SM& sm, const SM_engine& engine)
{
  double w = (std::numeric_limits<double>::max)();
  for(SM::Face_index f : sm.faces()) w = (std::min)(w, engine.quality(f));
  return w;
}

// The one vertex whose point is not in `old`, or the null vertex.
SM::Vertex_index new_vertex(const SM& sm, const std::vector<Point>& old)
{
  SM::Vertex_index x = SM::null_vertex();
  for(SM::Vertex_index v : sm.vertices())
    if(std::find(old.begin(), old.end(), sm.point(v)) == old.end()) {
      MB_CHECK(x == SM::null_vertex());
      x = v;
    }
  return x;
}

// Applies the accepted region of `g`; returns the new faces.
std::vector<SM::Face_index> sm_apply(SM_engine& engine, SM_engine::Region_grower& g, MB::Region_info& info)
{
  std::vector<SM::Face_index> created;
  std::size_t removed = 0;
  const std::size_t expected_removed = g.cells().size();
  double worst = (std::numeric_limits<double>::max)();
  engine.apply(g, info, [&](SM::Face_index) { ++removed; }, [&](SM::Face_index f, double q) {
    created.push_back(f);
    worst = (std::min)(worst, q);
  });
  MB_CHECK_EQUAL(removed, expected_removed);
  MB_CHECK_EQUAL(worst, info.worst_new_quality);
  MB_CHECK(info.worst_new_quality > info.worst_old_quality);
  return created;
}

// The paper's options (no relocation), or the defaults (with or without relocation); a relocation
// without fans from boundary vertices moves the vertex instead of collapsing its star.
MBI::Cavity_options surface_options(bool paper, bool relocate, bool fans = true)
{
  MBI::Cavity_options o;
  o.threshold = 0.1;
  o.maximum_number_of_expansions = MB::Default_settings::maximum_number_of_expansions_triangles;
  if(paper) {
    o.maximum_number_of_expansions = 10;
    o.vertex_placement = MB::Vertex_placement::CENTROID;
    o.remesh_from_boundary_vertex = o.expand_when_not_better = o.retry_other_initial_regions = false;
  }
  o.relocate_vertices = relocate;
  if(!fans) o.remesh_from_boundary_vertex = false;
  return o;
}

SM_adaptor make_sm_adaptor(SM& sm)
{
  return SM_adaptor(sm, sm.points(), K(), SM_no_edges(false), SM_no_vertices(false), patches_of(sm), false,
                    MB::surface_maximum_normal_deviation, MB::surface_maximum_relative_deviation);
}

// The cap square of test_mesh_2 on a surface: the square [0, 4]^2, P = (1, 2), Q = (3, 2),
// R = (2, 2.0625) and the faces PAQ, RPQ (the cap), RQC, RCP, PCD, PDA, QAB, QBC.
const std::vector<K::Point_2> cap_points = {K::Point_2(0, 0), K::Point_2(4, 0), K::Point_2(4, 4), K::Point_2(0, 4),
                                            K::Point_2(1, 2), K::Point_2(3, 2), K::Point_2(2, 2.0625)};
enum { cA, cB, cC, cD, cP, cQ, cR };
const std::vector<std::array<int, 3>> cap_faces = {{cP, cA, cQ}, {cR, cP, cQ}, {cR, cQ, cC}, {cR, cC, cP},
                                                   {cP, cC, cD}, {cP, cD, cA}, {cQ, cA, cB}, {cQ, cB, cC}};

// The cap's region with the paper's options, on the plane z = 0 and on the tilted plane
// z = x/2 + y/4 (exact on these points): the parallelogram AQCP re-meshed from its area centroid,
// (2, 2) seen from above, a point of the input surface (z = 0 exactly on the first plane); the
// border, the area seen from above, the validity kept; 8 faces, 7 vertices.
void engine_surface_centroid()
{
  for(int tilted = 0; tilted < 2; ++tilted) {
    MB::test::failure_context() = std::string("engine surface: the cap's region, the paper's options, ") +
                                  (tilted ? "tilted plane" : "plane z = 0");
    auto z = [tilted](double x, double y) { return tilted ? x / 2 + y / 4 : 0.; };
    SM sm = lifted_mesh(cap_points, cap_faces, z);
    std::vector<Point> p;
    for(SM::Vertex_index v : sm.vertices()) p.push_back(sm.point(v));
    SM_adaptor ad = make_sm_adaptor(sm);
    SM_engine engine(ad, MB::Triangle_radius_ratio(), surface_options(true, false));
    const SM::Face_index cap = sm_face(sm, sm_face_key(p[cR], p[cP], p[cQ]));
    MB_CHECK(cap != SM::null_face());
    const double worst_before = sm_worst(sm, engine);
    MB_CHECK(worst_before == engine.quality(cap));
    const auto border_before = border_edges(sm);
    MB_CHECK_EQUAL(border_before.size(), std::size_t(4));

    SM_engine::Region_grower g = engine.make_grower();
    MB::Region_info info;
    MB_CHECK(g.grow(cap, info).first);
    MB_CHECK(g.cells().front() == cap);
    const std::set<SM_face_key> region = {sm_face_key(p[cR], p[cP], p[cQ]), sm_face_key(p[cP], p[cA], p[cQ]),
                                          sm_face_key(p[cR], p[cQ], p[cC]), sm_face_key(p[cR], p[cC], p[cP])};
    MB_CHECK(sm_region(sm, g) == region);
    const std::set<std::pair<Point, Point>> boundary = {{p[cA], p[cQ]}, {p[cQ], p[cC]}, {p[cC], p[cP]}, {p[cP], p[cA]}};
    MB_CHECK(sm_boundary(ad, g) == boundary);
    // A disk, R its only interior vertex.
    SM_adaptor::Topology disk;
    MB_CHECK(ad.check_topology(g.cells(), g.boundary(), disk) == MBI::Cavity_topology::BALL);
    MB_CHECK(disk.interior.size() == 1 && sm.point(disk.interior.front()) == p[cR]);
    const std::vector<SM::Face_index> created = sm_apply(engine, g, info);
    MB_CHECK_EQUAL(created.size(), std::size_t(4));
    MB_CHECK(CGAL::is_valid_polygon_mesh(sm) && CGAL::is_triangle_mesh(sm));
    MB_CHECK_EQUAL(sm.number_of_faces(), std::size_t(8));
    MB_CHECK_EQUAL(sm.number_of_vertices(), std::size_t(7));
    MB_CHECK(sm_vertex(sm, p[cR]) == SM::null_vertex());
    const SM::Vertex_index x = new_vertex(sm, p);
    MB_CHECK(x != SM::null_vertex());
    const Point px = sm.point(x);
    MB_CHECK_CLOSE(px.x(), 2., 1e-12);
    MB_CHECK_CLOSE(px.y(), 2., 1e-12);
    if(tilted) MB_CHECK_CLOSE(px.z(), px.x() / 2 + px.y() / 4, 1e-12);
    else MB_CHECK_EQUAL(px.z(), 0.);
    for(const auto& e : boundary)
      MB_CHECK(CGAL::orientation(K::Point_2(e.first.x(), e.first.y()), K::Point_2(e.second.x(), e.second.y()),
                                 K::Point_2(px.x(), px.y())) == CGAL::LEFT_TURN);
    MB_CHECK(border_edges(sm) == border_before);
    MB_CHECK(xy_area(sm) == 16);
    const double worst_after = sm_worst(sm, engine);
    MB_CHECK_MSG(worst_after > worst_before, worst_before << " -> " << worst_after);
    std::cout << "engine surface, centroid, " << (tilted ? "tilted plane" : "plane z = 0") << ": the cap's region re-meshed from ("
              << px << "), worst " << worst_before << " -> " << worst_after << std::endl;
  }
}

// The same region with the defaults, no relocation, on z = 0: the fan from P, PAQ and PQC (as in
// 2D). The fan keeps the boundary edges of P (PA, CP) and adds the diagonal PQ.
void engine_surface_fan()
{
  MB::test::failure_context() = "engine surface: the cap's region, the defaults";
  SM sm = lifted_mesh(cap_points, cap_faces, [](double, double) { return 0.; });
  std::vector<Point> p;
  for(SM::Vertex_index v : sm.vertices()) p.push_back(sm.point(v));
  SM_adaptor ad = make_sm_adaptor(sm);
  SM_engine engine(ad, MB::Triangle_radius_ratio(), surface_options(false, false));
  const SM::Face_index cap = sm_face(sm, sm_face_key(p[cR], p[cP], p[cQ]));
  const double worst_before = sm_worst(sm, engine);
  SM_engine::Region_grower g = engine.make_grower();
  MB::Region_info info;
  MB_CHECK(g.grow(cap, info).first);
  MB_CHECK_EQUAL(g.cells().size(), std::size_t(4));
  const std::vector<SM::Face_index> created = sm_apply(engine, g, info);
  MB_CHECK_EQUAL(created.size(), std::size_t(2));
  MB_CHECK_EQUAL(engine.number_of_regions_without_new_vertex(), std::size_t(1));
  MB_CHECK(CGAL::is_valid_polygon_mesh(sm));
  MB_CHECK_EQUAL(sm.number_of_faces(), std::size_t(6));
  MB_CHECK_EQUAL(sm.number_of_vertices(), std::size_t(6));
  MB_CHECK(sm_face(sm, sm_face_key(p[cP], p[cA], p[cQ])) != SM::null_face());
  MB_CHECK(sm_face(sm, sm_face_key(p[cP], p[cQ], p[cC])) != SM::null_face());
  MB_CHECK(xy_area(sm) == 16);
  MB_CHECK(sm_worst(sm, engine) > worst_before);
  std::cout << "engine surface, defaults: the cap's region replaced by the fan PAQ, PQC" << std::endl;
}

// A valley folded along PQ: z = k |y - 2|. The cap RPQ lies on the upper side (y >= 2), its
// neighbour PAQ on the lower one. With k = 2 (the two sides 127 degrees apart) the cap's region
// with the paper's options (the cap and its three neighbours, half of its area on each side) has
// normals too spread out for a plane: the resultant of its unit normals, weighted by area, is
// cos(63.4 degrees) = 0.45 of its area, under cos 30 degrees: refused, NOT_BETTER, and nothing
// changes. With k = 1/4 (28 degrees apart, 0.97 of the area) the same region is accepted and
// re-meshed from a point of the input surface. With k = 2 and relocation, the star of R (all on
// the upper side) is re-meshed from a point of the upper side, inside PQC (without fans from
// boundary vertices), or collapsed to the triangle PQC (with them: the fan from P, Q or C).
void engine_surface_tent()
{
  for(int run = 0; run < 4; ++run) {
    const double k = run == 1 ? 0.25 : 2.;
    MB::test::failure_context() = std::string("engine surface: a valley, ") +
                                  (run == 0   ? "steep, the paper's options"
                                   : run == 1 ? "gentle, the paper's options"
                                   : run == 2 ? "steep, relocation"
                                              : "steep, relocation with fans");
    const auto z = [k](double, double y) { return k * std::abs(y - 2); };
    SM sm = lifted_mesh(cap_points, cap_faces, z);
    std::vector<Point> p;
    for(SM::Vertex_index v : sm.vertices()) p.push_back(sm.point(v));
    SM_adaptor ad = make_sm_adaptor(sm);
    SM_engine engine(ad, MB::Triangle_radius_ratio(), surface_options(run < 2, run >= 2, run != 2));
    const SM::Face_index cap = sm_face(sm, sm_face_key(p[cR], p[cP], p[cQ]));
    const std::string before = dump(sm);
    const double worst_before = sm_worst(sm, engine);
    SM_engine::Region_grower g = engine.make_grower();
    MB::Region_info info;
    const std::pair<bool, MB::Refusal_reason> res = g.grow(cap, info);
    if(run == 0) {
      MB_CHECK(!res.first);
      MB_CHECK_MSG(res.second == MB::Refusal_reason::NOT_BETTER, MB::to_string(res.second));
      MB_CHECK_EQUAL(g.cells().size(), std::size_t(4));
      MB_CHECK(dump(sm) == before);
      std::cout << "engine surface, steep valley: the region across the fold refused" << std::endl;
      continue;
    }
    MB_CHECK(res.first);
    const std::set<SM_face_key> region =
      run == 1 ? std::set<SM_face_key>{sm_face_key(p[cR], p[cP], p[cQ]), sm_face_key(p[cP], p[cA], p[cQ]),
                                       sm_face_key(p[cR], p[cQ], p[cC]), sm_face_key(p[cR], p[cC], p[cP])}
               : std::set<SM_face_key>{sm_face_key(p[cR], p[cP], p[cQ]), sm_face_key(p[cR], p[cQ], p[cC]),
                                       sm_face_key(p[cR], p[cC], p[cP])};
    MB_CHECK(sm_region(sm, g) == region);
    sm_apply(engine, g, info);
    MB_CHECK_EQUAL(engine.number_of_relocations(), std::size_t(run >= 2));
    if(run == 3) {
      MB_CHECK_EQUAL(engine.number_of_regions_without_new_vertex(), std::size_t(1));
      MB_CHECK(CGAL::is_valid_polygon_mesh(sm));
      MB_CHECK_EQUAL(sm.number_of_vertices(), std::size_t(6));
      MB_CHECK_EQUAL(sm.number_of_faces(), std::size_t(6));
      MB_CHECK(sm_vertex(sm, p[cR]) == SM::null_vertex());
      MB_CHECK(sm_face(sm, sm_face_key(p[cP], p[cQ], p[cC])) != SM::null_face());
      MB_CHECK(xy_area(sm) == 16);
      MB_CHECK(sm_worst(sm, engine) > worst_before);
      std::cout << "engine surface, steep valley: the star of R collapsed to PQC" << std::endl;
      continue;
    }
    MB_CHECK(CGAL::is_valid_polygon_mesh(sm));
    MB_CHECK_EQUAL(sm.number_of_vertices(), std::size_t(7));
    MB_CHECK_EQUAL(sm.number_of_faces(), std::size_t(8));
    MB_CHECK(sm_vertex(sm, p[cR]) == SM::null_vertex());
    const SM::Vertex_index x = new_vertex(sm, p);
    MB_CHECK(x != SM::null_vertex());
    const Point px = sm.point(x);
    // On the input surface.
    MB_CHECK_CLOSE(px.z(), k * std::abs(px.y() - 2), 1e-12);
    if(run == 2) {
      // On the upper side, inside PQC seen from above.
      MB_CHECK(px.y() > 2);
      const std::array<int, 4> tri = {cP, cQ, cC, cP};
      for(int j = 0; j < 3; ++j)
        MB_CHECK(CGAL::orientation(K::Point_2(p[tri[j]].x(), p[tri[j]].y()), K::Point_2(p[tri[j + 1]].x(), p[tri[j + 1]].y()),
                                   K::Point_2(px.x(), px.y())) == CGAL::LEFT_TURN);
    }
    MB_CHECK(xy_area(sm) == 16);
    MB_CHECK(sm_worst(sm, engine) > worst_before);
    std::cout << "engine surface, " << (run == 1 ? "gentle valley: the region across the fold re-meshed from ("
                                                 : "steep valley: R relocated on its side to (")
              << px << ")" << std::endl;
  }
}

// Borders: the square [0, 4]^2 with O = (2, 2) joined to its corners, and R = (2, 0.0625) near the
// border edge AB in OAB: the cap RAB (on the border), RBO, ROA, OBC, OCD, ODA. The cap's region
// stops at the border: OAB, R inside, with the border edge AB on its boundary; with the paper's
// options it is re-meshed from the centroid of OAB, (2, 2/3, 0), and AB stays a border edge. With
// relocation (no fans from boundary vertices), the border vertices A and B (whose stars are open)
// stay in place and R moves inside OAB.
void engine_surface_border()
{
  const std::vector<K::Point_2> pts = {K::Point_2(0, 0), K::Point_2(4, 0), K::Point_2(4, 4),
                                      K::Point_2(0, 4), K::Point_2(2, 2), K::Point_2(2, 0.0625)};
  enum { A, B, C, D, O, R };
  const std::vector<std::array<int, 3>> tris = {{R, A, B}, {R, B, O}, {R, O, A}, {O, B, C}, {O, C, D}, {O, D, A}};
  for(int relocate = 0; relocate < 2; ++relocate) {
    MB::test::failure_context() = std::string("engine surface: border, ") + (relocate ? "relocation" : "the paper's options");
    SM sm = lifted_mesh(pts, tris, [](double, double) { return 0.; });
    std::vector<Point> p;
    for(SM::Vertex_index v : sm.vertices()) p.push_back(sm.point(v));
    SM_adaptor ad = make_sm_adaptor(sm);
    MBI::Cavity_options o = surface_options(!relocate, relocate != 0, false);
    SM_engine engine(ad, MB::Triangle_radius_ratio(), o);
    const SM::Face_index cap = sm_face(sm, sm_face_key(p[R], p[A], p[B]));
    const auto border_before = border_edges(sm);
    const double worst_before = sm_worst(sm, engine);
    SM_engine::Region_grower g = engine.make_grower();
    MB::Region_info info;
    MB_CHECK(g.grow(cap, info).first);
    const std::set<SM_face_key> region = {sm_face_key(p[R], p[A], p[B]), sm_face_key(p[R], p[B], p[O]),
                                          sm_face_key(p[R], p[O], p[A])};
    MB_CHECK(sm_region(sm, g) == region);
    const std::set<std::pair<Point, Point>> boundary = {{p[A], p[B]}, {p[B], p[O]}, {p[O], p[A]}};
    MB_CHECK(sm_boundary(ad, g) == boundary);
    sm_apply(engine, g, info);
    MB_CHECK_EQUAL(engine.number_of_relocations(), std::size_t(relocate));
    MB_CHECK(CGAL::is_valid_polygon_mesh(sm));
    MB_CHECK_EQUAL(sm.number_of_vertices(), std::size_t(6));
    MB_CHECK_EQUAL(sm.number_of_faces(), std::size_t(6));
    MB_CHECK(border_edges(sm) == border_before);
    for(int k : {A, B, C, D, O}) MB_CHECK(sm_vertex(sm, p[k]) != SM::null_vertex());
    MB_CHECK(sm_vertex(sm, p[R]) == SM::null_vertex());
    const SM::Vertex_index x = new_vertex(sm, p);
    MB_CHECK(x != SM::null_vertex());
    const Point px = sm.point(x);
    MB_CHECK_EQUAL(px.z(), 0.);
    if(!relocate) {
      MB_CHECK_CLOSE(px.x(), 2., 1e-12);
      MB_CHECK_CLOSE(px.y(), 2. / 3., 1e-12);
    }
    for(const auto& e : boundary)
      MB_CHECK(CGAL::orientation(K::Point_2(e.first.x(), e.first.y()), K::Point_2(e.second.x(), e.second.y()),
                                 K::Point_2(px.x(), px.y())) == CGAL::LEFT_TURN);
    MB_CHECK(xy_area(sm) == 16);
    MB_CHECK(sm_worst(sm, engine) > worst_before);
    std::cout << "engine surface, border" << (relocate ? ", relocation" : "") << ": the region stops at the border, new point ("
              << px << ")" << std::endl;
  }
}

// Patches: the cap square with PAQ and QAB in patch 2, the rest in patch 1. The cap's region may
// not take PAQ: it is PQC with R inside (RPQ, RQC, RCP), replaced by the triangle PQC (the fan
// from P) in patch 1; PAQ stays, in patch 2, and so does the patch boundary PQ.
void engine_surface_patches()
{
  MB::test::failure_context() = "engine surface: two patches";
  SM sm = lifted_mesh(cap_points, cap_faces, [](double, double) { return 0.; });
  std::vector<Point> p;
  for(SM::Vertex_index v : sm.vertices()) p.push_back(sm.point(v));
  SM_patches patches = patches_of(sm);
  const SM_face_key paq = sm_face_key(p[cP], p[cA], p[cQ]), qab = sm_face_key(p[cQ], p[cA], p[cB]);
  put(patches, sm_face(sm, paq), 2);
  put(patches, sm_face(sm, qab), 2);
  SM_adaptor ad = make_sm_adaptor(sm);
  SM_engine engine(ad, MB::Triangle_radius_ratio(), surface_options(false, false));
  const SM::Face_index cap = sm_face(sm, sm_face_key(p[cR], p[cP], p[cQ]));
  SM_engine::Region_grower g = engine.make_grower();
  MB::Region_info info;
  MB_CHECK(g.grow(cap, info).first);
  const std::set<SM_face_key> region = {sm_face_key(p[cR], p[cP], p[cQ]), sm_face_key(p[cR], p[cQ], p[cC]),
                                        sm_face_key(p[cR], p[cC], p[cP])};
  MB_CHECK(sm_region(sm, g) == region);
  const std::vector<SM::Face_index> created = sm_apply(engine, g, info);
  MB_CHECK_EQUAL(created.size(), std::size_t(1));
  MB_CHECK(CGAL::is_valid_polygon_mesh(sm));
  MB_CHECK_EQUAL(sm.number_of_faces(), std::size_t(6));
  MB_CHECK(sm_face_key(sm, created.front()) == sm_face_key(p[cP], p[cQ], p[cC]));
  MB_CHECK_EQUAL(get(patches, created.front()), 1);
  MB_CHECK(sm_face(sm, paq) != SM::null_face() && get(patches, sm_face(sm, paq)) == 2);
  MB_CHECK(sm_face(sm, qab) != SM::null_face() && get(patches, sm_face(sm, qab)) == 2);
  std::size_t in_1 = 0;
  for(SM::Face_index f : sm.faces()) in_1 += get(patches, f) == 1;
  MB_CHECK_EQUAL(in_1, std::size_t(4));
  MB_CHECK(xy_area(sm) == 16);
  std::cout << "engine surface, patches: the region stays in its patch" << std::endl;
}

void engine_tests_surface()
{
  engine_surface_centroid();
  engine_surface_fan();
  engine_surface_tent();
  engine_surface_border();
  engine_surface_patches();
  MB::test::failure_context().clear();
}

int main(int argc, char** argv)
{
  std::cout << "seed " << CGAL::get_default_random().get_seed() << std::endl;
  const double thr = MB::default_triangle_quality_threshold();
  // `small`: the same runs on fewer and smaller inputs, for the sanitizer build (man.off, whose
  // run takes the paths of cow.off on a surface six times larger, is left out; the planar grids
  // have 15 x 15 points instead of 25 x 25; the Hausdorff distance is sampled at fewer points).
  // `engine`: only the tests of the cavity engine on hand-built meshes (no data needed).
  if(argc == 2 && std::string(argv[1]) == "engine") {
    engine_tests_surface();
    return EXIT_SUCCESS;
  }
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
  // A CAD part with thin blades, its sharp edges kept: no self-intersection (relocated vertices,
  // moved onto the closest point of the input, landed on the other side of a blade, before the
  // input triangle there had to face the way the region does).
  run_file<SM>("rotor.off", thr, 60., false);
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
    typedef boost::graph_traits<SM>::face_descriptor Face;
    std::vector<MB::Remaining_ill_shaped_element<Face>> remaining;
    CGAL::backtrack_optimize_surface_mesh(tm, params::quality_measure(Constant_measure()).quality_threshold(0.5).statistics(&st)
                                                .remaining_ill_shaped_elements(std::back_inserter(remaining)));
    MB_CHECK(st.number_of_regions_tried > 0);
    MB_CHECK(st.number_of_regions_remeshed == 0);
    MB_CHECK_MSG(dump(tm) == before, "a run with every region refused changed the mesh");
    // Every face is left, each once, its region tried and refused.
    MB_CHECK(remaining.size() == num_faces(tm) && remaining.size() == st.number_of_ill_shaped_elements_after);
    std::set<Face> seen;
    std::size_t not_better = 0;
    for(const auto& e : remaining) {
      MB_CHECK(seen.insert(e.element).second && e.tried);
      not_better += e.reason == MB::Refusal_reason::NOT_BETTER;
      MB_CHECK(e.quality == Constant_measure()(tm.point(source(halfedge(e.element, tm), tm)),
                                               tm.point(target(halfedge(e.element, tm), tm)),
                                               tm.point(target(next(halfedge(e.element, tm), tm), tm))));
    }
    MB_CHECK(not_better <= st.number_of_regions_refused_not_better);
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
  engine_tests_surface();
  std::cout << "done" << std::endl;
  return EXIT_SUCCESS;
}
