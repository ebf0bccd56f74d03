// Back-tracking on the output of CGAL's Mesh_2: a disk with a square hole, its circle sampled much
// more finely than the hole, is meshed by CGAL::refine_Delaunay_mesh_2() with a weak shape bound
// (B = 0.005, a smallest angle of about 4 degrees instead of the default 20.7, for few triangles)
// and no size bound; the ill-shaped triangles left are then removed by
// CGAL::backtrack_optimize_mesh_2(). Only the triangles in the domain are changed, and the
// constrained edges (the circle and the hole) are kept.
//
//   backtrack_mesh_2_example [shape_bound] [size]

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/version.h>

#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/backtrack_optimize_mesh_2.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point;
typedef CGAL::Triangulation_vertex_base_2<K> Vb;
typedef CGAL::Delaunay_mesh_face_base_2<K> Fb;
typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds> CDT;
typedef CGAL::Delaunay_mesh_size_criteria_2<CDT> Criteria;

namespace MB = CGAL::Mesh_backtracking;

// The quality report of the triangles in the domain.
MB::Quality_report report(const CDT& cdt)
{
  std::vector<std::array<Point, 3>> triangles;
  for(auto f : cdt.finite_face_handles())
    if(f->is_in_domain())
      triangles.push_back({f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()});
  return MB::compute_quality_report_triangles(triangles);
}

int main(int argc, char* argv[])
{
  const double shape_bound = argc > 1 ? std::atof(argv[1]) : 0.005;
  const double size = argc > 2 ? std::atof(argv[2]) : 0.;

  // A disk, its circle sampled by 200 points, with a square hole.
  CDT cdt;
  std::vector<Point> outer;
  for(int i = 0; i < 200; ++i) {
    const double a = 2 * CGAL_PI * i / 200;
    outer.emplace_back(std::cos(a), std::sin(a));
  }
  for(std::size_t i = 0; i < outer.size(); ++i)
    cdt.insert_constraint(outer[i], outer[(i + 1) % outer.size()]);
  const std::vector<Point> hole = {Point(-0.2, -0.2), Point(0.2, -0.2), Point(0.2, 0.2), Point(-0.2, 0.2)};
  for(std::size_t i = 0; i < hole.size(); ++i)
    cdt.insert_constraint(hole[i], hole[(i + 1) % hole.size()]);

  // Mesh_2, the seed marks the hole as outside the domain.
  const std::vector<Point> seeds = {Point(0., 0.)};
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
  CGAL::refine_Delaunay_mesh_2(cdt, CGAL::parameters::seeds(seeds).criteria(Criteria(shape_bound, size)));
#else
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(shape_bound, size));
#endif

  const MB::Quality_report before = report(cdt);
  MB::Backtracking_statistics statistics;
  CGAL::backtrack_optimize_mesh_2(cdt, CGAL::Mesh_backtracking::parameters::statistics(&statistics));
  // From now on `cdt` is a valid constrained triangulation, no longer a Delaunay one: no insert(),
  // no refine_Delaunay_mesh_2() on it.
  const MB::Quality_report after = report(cdt);

  MB::IO::print_side_by_side(std::cout, before, after);
  std::cout << "\n";
  statistics.print(std::cout);
  return EXIT_SUCCESS;
}
