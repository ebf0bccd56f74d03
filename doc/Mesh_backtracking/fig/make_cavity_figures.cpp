// Writes the data of the user manual's figures of the back-tracking procedure in 2D (the paper's
// Figures 1 and 2): a cavity re-meshed at once, and a cavity that is not star-shaped from its
// centroid, grown by one triangle, then re-meshed. `cavity_figures.gp` draws them with gnuplot.
//
//   make_cavity_figures OUTPUT_DIR
//
// The mesh is the Delaunay triangulation of a jittered grid in which one vertex is dragged; the
// program tries the drags in a fixed order and keeps, for each figure, the first one whose worst
// triangle is re-meshed by CGAL::backtrack_optimize_mesh_2() with the wanted number of
// expansions. Everything drawn comes from the package's output: the cavity is the set of triangles
// the optimizer removed, the star the set it created, the new vertex the one it inserted (checked
// to be the area centroid of the cavity, the paper's placement). The initial region (the triangle
// and its edge neighbours) and its visibility test are recomputed here, with the same exact
// predicates, and checked against the optimizer: with a step cap of 0 it refuses the region
// (step cap reached) with the same size.

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Triangulation_2.h>

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/backtrack_optimize_mesh_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point;
typedef CGAL::Triangulation_2<K> Triangulation;
typedef Triangulation::Face_handle Face_handle;
typedef Triangulation::Vertex_handle Vertex_handle;

namespace MB = CGAL::Mesh_backtracking;
namespace params = CGAL::Mesh_backtracking::parameters;

typedef std::array<Point, 3> Triangle; // counter-clockwise

// A triangle with its points in a canonical order, to compare the triangles of two meshes.
std::array<Point, 3> key(const Triangle& t)
{
  std::array<Point, 3> k = t;
  std::sort(k.begin(), k.end());
  return k;
}

Triangle triangle(Face_handle f)
{
  return {f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()};
}

double quality(const Triangle& t) { return MB::Triangle_radius_ratio()(t[0], t[1], t[2]); }

std::vector<Triangle> triangles(const Triangulation& tr)
{
  std::vector<Triangle> out;
  for(auto f : tr.finite_face_handles())
    out.push_back(triangle(f));
  return out;
}

// Stops the run after the first region and remembers what happened to it.
struct First_region_visitor
{
  bool seen = false, accepted = false;
  MB::Refusal_reason reason = MB::Refusal_reason::NOT_BETTER;
  MB::Region_info info;

  bool region_attempted(const MB::Region_info&)
  {
    if(seen) return false;
    seen = true;
    return true;
  }
  bool region_accepted(const MB::Region_info& i) { accepted = true; info = i; return true; }
  bool region_refused(const MB::Region_info& i, MB::Refusal_reason r) { reason = r; info = i; return true; }
  bool pass_done(std::size_t, std::size_t) { return true; }
};

// The paper's procedure in 2D: the new vertex at the centroid, a region grown only to become
// star-shaped, with the given initial region and step cap.
First_region_visitor run_first_region(Triangulation& tr, std::size_t step_cap, MB::Initial_region initial)
{
  First_region_visitor visitor;
  CGAL::backtrack_optimize_mesh_2(tr, params::quality_measure(MB::Triangle_radius_ratio())
                                        .quality_threshold(0.3)
                                        .initial_region(initial)
                                        .vertex_placement(MB::Vertex_placement::CENTROID)
                                        .maximum_number_of_expansions(step_cap)
                                        .do_remesh_from_boundary_vertex(false)
                                        .do_expand_when_not_better(false)
                                        .number_of_iterations(1)
                                        .visitor(std::ref(visitor)));
  return visitor;
}

// The area centroid of a set of triangles.
Point centroid(const std::vector<Triangle>& ts)
{
  double sx = 0, sy = 0, sa = 0;
  for(const Triangle& t : ts) {
    const double a = CGAL::to_double(CGAL::area(t[0], t[1], t[2]));
    sx += a * (CGAL::to_double(t[0].x()) + CGAL::to_double(t[1].x()) + CGAL::to_double(t[2].x())) / 3;
    sy += a * (CGAL::to_double(t[0].y()) + CGAL::to_double(t[1].y()) + CGAL::to_double(t[2].y())) / 3;
    sa += a;
  }
  return Point(sx / sa, sy / sa);
}

// The boundary edges of a set of triangles (edges of one triangle only), oriented as in it.
std::vector<std::array<Point, 2>> boundary(const std::vector<Triangle>& ts)
{
  std::map<std::pair<Point, Point>, int> count;
  for(const Triangle& t : ts)
    for(int k = 0; k < 3; ++k)
      ++count[std::minmax(t[k], t[(k + 1) % 3])];
  std::vector<std::array<Point, 2>> out;
  for(const Triangle& t : ts)
    for(int k = 0; k < 3; ++k)
      if(count[std::minmax(t[k], t[(k + 1) % 3])] == 1) out.push_back({t[k], t[(k + 1) % 3]});
  return out;
}

// The Delaunay triangulation of a jittered grid, as a plain triangulation (dragging a vertex then
// keeps it valid, not Delaunay).
Triangulation grid_mesh(std::vector<Point>& points)
{
  const int n = 10;
  CGAL::Random random(1);
  points.clear();
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      const bool border = i == 0 || j == 0 || i == n - 1 || j == n - 1;
      const double dx = border ? 0. : random.get_double(-0.2, 0.2);
      const double dy = border ? 0. : random.get_double(-0.2, 0.2);
      points.emplace_back(i + dx + 0.5 * (j % 2), j * 0.9 + dy);
    }
  CGAL::Delaunay_triangulation_2<K> dt(points.begin(), points.end());
  return Triangulation(dt);
}

// Drags the vertex at `points[vertex]` by the fraction `t` towards the `target`-th point of its
// link (the ends of its edges, then the midpoints of the opposite edges, in the order of its
// faces); false if there is no such point or if the drag inverts a triangle.
bool drag(Triangulation& tr, const std::vector<Point>& points, int vertex, int target, double t)
{
  Vertex_handle v;
  for(auto vh : tr.finite_vertex_handles())
    if(vh->point() == points[vertex]) v = vh;
  if(v == Vertex_handle()) return false;
  std::vector<Point> link, midpoints;
  auto fc = tr.incident_faces(v), done = fc;
  do {
    if(tr.is_infinite(fc)) return false; // keep the hull
    const int i = fc->index(v);
    const Point& a = fc->vertex(tr.ccw(i))->point();
    const Point& b = fc->vertex(tr.cw(i))->point();
    link.push_back(a);
    midpoints.push_back(CGAL::midpoint(a, b));
  } while(++fc != done);
  link.insert(link.end(), midpoints.begin(), midpoints.end());
  if(target >= int(link.size())) return false;
  v->set_point(v->point() + t * (link[target] - v->point()));
  do {
    if(CGAL::orientation(fc->vertex(0)->point(), fc->vertex(1)->point(), fc->vertex(2)->point()) != CGAL::LEFT_TURN)
      return false;
  } while(++fc != done);
  return tr.is_valid();
}

struct Case
{
  std::vector<Triangle> mesh;                // the mesh before the run
  Triangle seed;                             // the ill-shaped triangle
  std::vector<std::vector<Triangle>> stages; // the region after 0, 1, ... expansions
  std::vector<Triangle> cavity;              // the triangles the optimizer removed
  std::vector<Triangle> star;                // the triangles it created
  Point new_vertex;
};

// The region grown from `region` by the paper's rule, as the optimizer does it: while its centroid
// fails to see a boundary edge, the triangle behind the most failing edges is added. Returns false
// when a step is ambiguous (two triangles behind as many failing edges) or leaves the mesh.
bool grow(const Triangulation& tr, std::vector<Face_handle> region, std::size_t cap,
          std::vector<std::vector<Triangle>>& stages)
{
  stages.clear();
  for(;;) {
    std::vector<Triangle> ts;
    for(Face_handle f : region) ts.push_back(triangle(f));
    stages.push_back(ts);
    const Point g = centroid(ts);
    std::map<Face_handle, int> behind;
    for(Face_handle f : region)
      for(int i = 0; i < 3; ++i) {
        const Face_handle n = f->neighbor(i);
        if(std::find(region.begin(), region.end(), n) != region.end()) continue;
        // The edge opposite vertex i, counter-clockwise as seen from f.
        const Point& a = f->vertex(tr.ccw(i))->point();
        const Point& b = f->vertex(tr.cw(i))->point();
        if(CGAL::orientation(a, b, g) != CGAL::LEFT_TURN) ++behind[n];
      }
    if(behind.empty()) return true;
    if(stages.size() > cap) return false;
    Face_handle next;
    int best = 0, ties = 0;
    for(const auto& e : behind) {
      if(e.second > best) { best = e.second; next = e.first; ties = 1; }
      else if(e.second == best) ++ties;
    }
    if(ties > 1 || tr.is_infinite(next)) return false;
    region.push_back(next);
  }
}

// The region around `seed`: with its edge neighbours, or with every triangle that shares a vertex
// with it.
std::vector<Face_handle> initial_region(const Triangulation& tr, Face_handle seed, bool vertex_neighbors)
{
  std::vector<Face_handle> region(1, seed);
  auto add = [&](Face_handle f) {
    if(!tr.is_infinite(f) && std::find(region.begin(), region.end(), f) == region.end()) region.push_back(f);
  };
  for(int k = 0; k < 3; ++k) add(seed->neighbor(k));
  if(vertex_neighbors)
    for(int k = 0; k < 3; ++k) {
      auto fc = tr.incident_faces(seed->vertex(k)), done = fc;
      do add(fc); while(++fc != done);
    }
  return region;
}

// Figure 1 (`expansions == 0`): the region of the triangles sharing a vertex with the worst one is
// star-shaped at once. Figure 2 (`expansions > 0`): the triangle and its edge neighbours, grown
// `expansions` times.
bool find_case(std::size_t expansions, Case& out)
{
  const bool vertex_neighbors = expansions == 0;
  const MB::Initial_region initial = vertex_neighbors ? MB::Initial_region::FACET_AND_EDGE_NEIGHBORS
                                                      : MB::Initial_region::FACET_NEIGHBORS;
  std::vector<Point> points;
  const Triangulation grid = grid_mesh(points);
  for(int vertex = 0; vertex < int(points.size()); ++vertex)
    for(int target = 0; target < 16; ++target)
      for(double t : {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}) {
        Triangulation tr = grid;
        if(!drag(tr, points, vertex, target, t)) continue;
        Case c;
        c.mesh = triangles(tr);
        // The worst triangle, examined first.
        Face_handle seed;
        for(auto f : tr.finite_face_handles())
          if(seed == Face_handle() || quality(triangle(f)) < quality(triangle(seed))) seed = f;
        c.seed = triangle(seed);
        if(quality(c.seed) >= 0.3) continue;
        const std::vector<Face_handle> region = initial_region(tr, seed, vertex_neighbors);
        if(!grow(tr, region, 10, c.stages) || c.stages.size() != expansions + 1) continue;
        // Away from the hull, for the picture: no triangle of the last stage or next to it on the hull.
        std::set<std::array<Point, 3>> last;
        for(const Triangle& x : c.stages.back()) last.insert(key(x));
        bool inside = true;
        for(auto f : tr.finite_face_handles())
          if(last.count(key(triangle(f))))
            for(int k = 0; k < 3; ++k)
              for(int l = 0; l < 3; ++l)
                if(tr.is_infinite(f->neighbor(k)) || tr.is_infinite(f->neighbor(k)->neighbor(l))) inside = false;
        if(!inside) continue;

        // The optimizer agrees on every stage: with a step cap of k < expansions it refuses the
        // region (step cap reached) after k expansions, with the size of our stage k.
        bool agree = true;
        for(std::size_t k = 0; k < expansions && agree; ++k) {
          Triangulation capped = tr;
          const First_region_visitor v = run_first_region(capped, k, initial);
          agree = !v.accepted && v.reason == MB::Refusal_reason::STEP_CAP_REACHED && v.info.expansions == k &&
                  v.info.size == c.stages[k].size();
        }
        if(!agree) continue;
        const First_region_visitor v = run_first_region(tr, 10, initial);
        if(!v.accepted || v.info.expansions != expansions) continue;

        // The difference of the meshes: the cavity, the star and the new vertex.
        const std::vector<Triangle> after = triangles(tr);
        std::set<std::array<Point, 3>> before_keys, after_keys, last_keys;
        for(const Triangle& x : c.mesh) before_keys.insert(key(x));
        for(const Triangle& x : after) after_keys.insert(key(x));
        for(const Triangle& x : c.stages.back()) last_keys.insert(key(x));
        for(const Triangle& x : c.mesh)
          if(!after_keys.count(key(x))) c.cavity.push_back(x);
        for(const Triangle& x : after)
          if(!before_keys.count(key(x))) c.star.push_back(x);
        std::set<std::array<Point, 3>> cavity_keys;
        for(const Triangle& x : c.cavity) cavity_keys.insert(key(x));
        if(cavity_keys != last_keys) continue; // the optimizer removed our last stage
        std::set<Point> old_points;
        for(const Triangle& x : c.mesh) old_points.insert(x.begin(), x.end());
        int new_points = 0;
        for(const Triangle& x : c.star)
          for(const Point& p : x)
            if(!old_points.count(p)) { c.new_vertex = p; ++new_points; }
        if(new_points != int(c.star.size())) continue; // one new vertex, in every new triangle
        // The new vertex is the centroid of the cavity (to rounding).
        const Point g = centroid(c.cavity);
        if(std::abs(CGAL::to_double(g.x() - c.new_vertex.x())) + std::abs(CGAL::to_double(g.y() - c.new_vertex.y())) > 1e-9)
          continue;
        std::cout << "figure with " << expansions << " expansion(s): vertex " << vertex << " dragged by " << t
                  << " towards its link point " << target << "; seed radius ratio " << quality(c.seed)
                  << ", cavity of " << c.cavity.size() << " triangles, worst radius ratio " << v.info.worst_old_quality
                  << " -> " << v.info.worst_new_quality << "\n";
        out = c;
        return true;
      }
  return false;
}

void write_triangles(const std::string& name, const std::vector<Triangle>& ts)
{
  std::ofstream os(name);
  os.precision(17);
  for(const Triangle& t : ts) {
    for(int k = 0; k < 4; ++k) os << t[k % 3].x() << " " << t[k % 3].y() << "\n";
    os << "\n";
  }
}

void write_points(const std::string& name, const std::vector<Point>& ps)
{
  std::ofstream os(name);
  os.precision(17);
  for(const Point& p : ps) os << p.x() << " " << p.y() << "\n";
}

// Segments from `c` to the ends of `edges`, and the edges themselves.
void write_segments(const std::string& name, const std::vector<std::array<Point, 2>>& edges)
{
  std::ofstream os(name);
  os.precision(17);
  for(const auto& e : edges) os << e[0].x() << " " << e[0].y() << "\n" << e[1].x() << " " << e[1].y() << "\n\n";
}

void write_case(const std::string& dir, const std::string& prefix, const Case& c)
{
  write_triangles(dir + "/" + prefix + "_mesh.dat", c.mesh);
  write_triangles(dir + "/" + prefix + "_seed.dat", {c.seed});
  write_triangles(dir + "/" + prefix + "_star.dat", c.star);
  write_points(dir + "/" + prefix + "_new_vertex.dat", {c.new_vertex});

  // Each stage of the region with its centroid, the boundary edges its centroid sees and the ones
  // it does not, and the sight lines from the centroid to their ends.
  for(std::size_t stage = 0; stage < c.stages.size(); ++stage) {
    const std::vector<Triangle>& region = c.stages[stage];
    const Point g = centroid(region);
    std::vector<std::array<Point, 2>> seen, hidden, sight_seen, sight_hidden;
    for(const auto& e : boundary(region)) {
      const bool sees = CGAL::orientation(e[0], e[1], g) == CGAL::LEFT_TURN;
      (sees ? seen : hidden).push_back(e);
      (sees ? sight_seen : sight_hidden).push_back({g, e[0]});
      (sees ? sight_seen : sight_hidden).push_back({g, e[1]});
    }
    const std::string s = dir + "/" + prefix + "_stage" + std::to_string(stage);
    write_triangles(s + "_region.dat", region);
    write_points(s + "_centroid.dat", {g});
    write_segments(s + "_seen.dat", seen);
    write_segments(s + "_hidden.dat", hidden);
    write_segments(s + "_sight_seen.dat", sight_seen);
    write_segments(s + "_sight_hidden.dat", sight_hidden);
  }
  // The window: a square around the cavity, with a margin, and the number of stages.
  double xmin = 1e30, xmax = -1e30, ymin = 1e30, ymax = -1e30;
  for(const Triangle& t : c.cavity)
    for(const Point& p : t) {
      xmin = (std::min)(xmin, CGAL::to_double(p.x()));
      xmax = (std::max)(xmax, CGAL::to_double(p.x()));
      ymin = (std::min)(ymin, CGAL::to_double(p.y()));
      ymax = (std::max)(ymax, CGAL::to_double(p.y()));
    }
  const double r = 0.5 * (std::max)(xmax - xmin, ymax - ymin) * 1.4;
  const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
  std::ofstream os(dir + "/" + prefix + "_window.gp");
  os << "set xrange [" << cx - r << ":" << cx + r << "]\nset yrange [" << cy - r << ":" << cy + r << "]\n"
     << "stages = " << c.stages.size() << "\n";
}

int main(int argc, char* argv[])
{
  if(argc < 2) {
    std::cerr << "usage: " << argv[0] << " OUTPUT_DIR\n";
    return EXIT_FAILURE;
  }
  const std::string dir = argv[1];
  // Figure 2: the fewest expansions (at least 2) found away from the hull.
  Case one, two;
  if(!find_case(0, one) || !(find_case(2, two) || find_case(3, two))) {
    std::cerr << "no suitable configuration found\n";
    return EXIT_FAILURE;
  }
  write_case(dir, "fig1", one);
  write_case(dir, "fig2", two);
  return EXIT_SUCCESS;
}
