// Uses the installed Mesh_backtracking headers: prints the radius ratio of a regular
// tetrahedron and checks a one-cell quality report.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;

int main()
{
  const double h = std::sqrt(2.) / 2.;
  const Point p(1, 0, -h), q(-1, 0, -h), r(0, 1, h), s(0, -1, h);
  const std::array<Point, 4> tet = CGAL::orientation(p, q, r, s) == CGAL::POSITIVE
                                     ? std::array<Point, 4>{p, q, r, s}
                                     : std::array<Point, 4>{q, p, r, s};

  const double alpha = CGAL::Mesh_backtracking::Radius_ratio_3()(tet[0], tet[1], tet[2], tet[3]);
  std::cout << "radius ratio of the regular tetrahedron: " << alpha << std::endl;

  const std::vector<std::array<Point, 4> > tets(1, tet);
  const CGAL::Mesh_backtracking::Quality_report report =
    CGAL::Mesh_backtracking::compute_quality_report_tetrahedra(tets);
  CGAL::Mesh_backtracking::IO::print_quality_report(std::cout, report);

  const bool ok = std::abs(alpha - 1.) < 1e-12 && report.number_of_elements == 1;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
