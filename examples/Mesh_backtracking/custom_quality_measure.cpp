// A quality measure written by the user, passed to CGAL::backtrack_optimize_mesh_3() with the named
// parameter `quality_measure`, with its own threshold and step cap. The measure targets large
// dihedral angles only (they spoil the gradients of finite element solutions): a tetrahedron is
// ill-shaped when one of its dihedral angles exceeds 150 degrees.
//
// The mesh is the Delaunay tetrahedralization of a grid whose interior points are moved at random,
// full of slivers; its cells are given subdomain index 1, so that the cube is its boundary.
//
//   custom_quality_measure [n]        (a grid of n x n x n points, default 25)

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_cell_base_3.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_vertex_base_3.h>
#include <CGAL/Triangulation_data_structure_3.h>

#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/backtrack_optimize_mesh_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Tetrahedral_remeshing::Remeshing_vertex_base_3<K> Vb;
typedef CGAL::Tetrahedral_remeshing::Remeshing_cell_base_3<K> Cb;
typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
typedef CGAL::Delaunay_triangulation_3<K, Tds> Triangulation;

namespace MB = CGAL::Mesh_backtracking;
namespace params = CGAL::Mesh_backtracking::parameters;

// A model of the concept TetrahedronQualityMeasure_3: called on the four points of a tetrahedron,
// larger is better. Here 180 degrees minus the largest dihedral angle, divided by the same for the
// regular tetrahedron: 1 for the regular tetrahedron, 0 for a flat one; negated for an inverted
// one (the optimizer also calls the measure on candidate tetrahedra, which may be inverted).
struct Largest_dihedral_angle_measure
{
  template <class Point_3>
  double operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    const CGAL::Orientation orientation = CGAL::orientation(p, q, r, s);
    if(orientation == CGAL::COPLANAR)
      return 0.;
    // The dihedral angle at each edge (a, b), between the facets (a, b, c) and (a, b, d).
    const std::array<const Point_3*, 4> v = {&p, &q, &r, &s};
    const int edges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
    double largest = 0.;
    for(const auto& e : edges)
      largest = (std::max)(largest, std::abs(CGAL::to_double(
                                      CGAL::approximate_dihedral_angle(*v[e[0]], *v[e[1]], *v[e[2]], *v[e[3]]))));
    const double quality = (180. - largest) / (180. - MB::regular_tetrahedron_dihedral_angle);
    return orientation == CGAL::POSITIVE ? quality : -quality;
  }

  // Optional: the threshold used when `quality_threshold` is not given. A largest dihedral angle
  // of 150 degrees.
  static double default_threshold() { return (180. - 150.) / (180. - MB::regular_tetrahedron_dihedral_angle); }
};

int main(int argc, char* argv[])
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 25;

  // A grid in the unit cube, its interior points moved at random by up to 0.3 of the spacing,
  // and its Delaunay tetrahedralization: every finite cell in subdomain 1.
  CGAL::Random random(0);
  std::vector<K::Point_3> points;
  const double h = 1. / (n - 1);
  auto coordinate = [&](int i) { return (i == 0 || i == n - 1) ? i * h : (i + random.get_double(-0.3, 0.3)) * h; };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k) {
        const double x = coordinate(i), y = coordinate(j), z = coordinate(k); // in this order
        points.emplace_back(x, y, z);
      }
  Triangulation tr(points.begin(), points.end());
  for(auto c : tr.finite_cell_handles())
    c->set_subdomain_index(1);

  const MB::Quality_report before = MB::compute_quality_report_triangulation_3(tr);

  // Its own measure, its threshold (a largest dihedral angle of 160 degrees rather than the
  // default 150) and a larger step cap than the default 20.
  const Largest_dihedral_angle_measure measure;
  const double threshold = (180. - 160.) / (180. - MB::regular_tetrahedron_dihedral_angle);
  MB::Backtracking_statistics statistics;
  CGAL::backtrack_optimize_mesh_3(tr, params::quality_measure(measure)
                                        .quality_threshold(threshold)
                                        .maximum_number_of_expansions(30)
                                        .statistics(&statistics));
  // From now on `tr` is a valid triangulation but no longer a Delaunay one: no insert() or
  // remove() on it.

  const MB::Quality_report after = MB::compute_quality_report_triangulation_3(tr);
  MB::IO::print_side_by_side(std::cout, before, after);
  std::cout << "\ncells with a dihedral angle above 160 degrees: " << statistics.number_of_ill_shaped_elements
            << " before, " << statistics.number_of_ill_shaped_elements_after << " after\n";
  return EXIT_SUCCESS;
}
