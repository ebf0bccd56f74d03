// Post-processing the output of CGAL's Mesh_3 with the back-tracking optimizer: a polyhedral
// surface is meshed with Delaunay refinement only (no perturbation, no exudation), the ill-shaped
// cells are removed with CGAL::backtrack_optimize_mesh_3() and its default settings, the quality
// before and after is printed side by side and the mesh is written in MEDIT format.
//
//   backtrack_mesh_3_example [surface.off] [output.mesh] [size]
//
// `size` is the facet and cell size bound (default 0.1, the elephant is about 1.5 units long).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/make_mesh_3.h>

#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/backtrack_optimize_mesh_3.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

// CGAL's data files (`meshes/*.off`): the build of the examples gives their folder.
#ifndef MESH_BACKTRACKING_DATA_DIR
#define MESH_BACKTRACKING_DATA_DIR "data"
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef CGAL::Polyhedral_mesh_domain_3<Polyhedron, K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;

namespace MB = CGAL::Mesh_backtracking;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : MESH_BACKTRACKING_DATA_DIR "/meshes/elephant.off";
  const std::string output = argc > 2 ? argv[2] : "backtrack_mesh_3_example.mesh";
  const double size = argc > 3 ? std::atof(argv[3]) : 0.1;

  Polyhedron polyhedron;
  if(!CGAL::IO::read_polygon_mesh(input, polyhedron) || !CGAL::is_triangle_mesh(polyhedron)) {
    std::cerr << "Cannot read a closed triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  Mesh_domain domain(polyhedron);

  //! [usage]
  // Delaunay refinement only (no perturbation, no exudation): the slivers are left to back-tracking.
  Mesh_criteria criteria(Mesh_criteria::Facet_criteria(25, size, size / 10), // angle, size, distance
                         Mesh_criteria::Cell_criteria(3, size));             // radius-edge ratio, size
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, CGAL::parameters::no_perturb(),
                                      CGAL::parameters::no_exude());

  const MB::Quality_report before = MB::compute_quality_report(c3t3);
  CGAL::backtrack_optimize_mesh_3(c3t3); // the recommended settings
  const MB::Quality_report after = MB::compute_quality_report(c3t3);
  MB::IO::print_side_by_side(std::cout, before, after);

  std::ofstream out(output);
  c3t3.output_to_medit(out);
  //! [usage]
  std::cout << "Wrote " << output << "\n";
  return out ? EXIT_SUCCESS : EXIT_FAILURE;
}
