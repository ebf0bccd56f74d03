// Back-tracking on a `CGAL::Triangulation_3` read from a MEDIT `.mesh` file, for example a mesh
// made by TetGen (`tetgen -pgYQ surface.off` writes `surface.1.mesh`) or Gmsh. The file's
// boundary, the interfaces between its subdomains (tetrahedron references), its listed triangles
// of non-zero reference, its edges and its corners are kept exactly; the improved mesh is written
// back with the same references.
//
//   triangulation_3_from_medit input.mesh [output.mesh]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Mesh_backtracking/IO/medit.h>
#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/backtrack_optimize_mesh_3.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

namespace MB = CGAL::Mesh_backtracking;
namespace params = CGAL::Mesh_backtracking::parameters;

int main(int argc, char* argv[])
{
  if(argc < 2) {
    std::cerr << "usage: " << argv[0] << " input.mesh [output.mesh]\n";
    return EXIT_FAILURE;
  }
  const std::string output = argc > 2 ? argv[2] : "triangulation_3_from_medit.mesh";

  try {
    // The file, checked, as a triangulation whose cells carry their subdomain index (0 outside).
    const MB::IO::Medit_mesh input = MB::IO::read_medit_file(argv[1]);
    MB::IO::Medit_triangulation_3<K> mesh(input);
    auto& tr = mesh.triangulation();

    const MB::Quality_report before = MB::compute_quality_report_triangulation_3(tr);

    // The facets between subdomains and on the hull are always kept; the maps add the
    // constraints listed in the file.
    MB::Backtracking_statistics statistics;
    CGAL::backtrack_optimize_mesh_3(tr, params::facet_is_constrained_map(mesh.facet_is_constrained_map())
                                          .edge_is_constrained_map(mesh.edge_is_constrained_map())
                                          .vertex_is_constrained_map(mesh.vertex_is_constrained_map())
                                          .statistics(&statistics));

    const MB::Quality_report after = MB::compute_quality_report_triangulation_3(tr);
    MB::IO::print_side_by_side(std::cout, before, after);
    std::cout << "\n";
    statistics.print(std::cout);

    // The current mesh with the file's references (removed if it cannot be written whole).
    MB::IO::write_mesh_file(output, mesh.to_medit());
    std::cout << "Wrote " << output << "\n";
  } catch(const MB::IO::Medit_error& e) {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
