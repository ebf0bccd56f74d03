// Back-tracking on a triangle surface mesh with sharp edges: the edges where the normals of the two
// faces differ by more than 60 degrees are found by CGAL::Polygon_mesh_processing::detect_sharp_edges()
// and kept (named parameter `edge_is_constrained_map`), then the ill-shaped triangles are removed by
// CGAL::backtrack_optimize_surface_mesh(). New vertices are placed on the input surface. The
// default input, CGAL's rotor.off, is a CAD part with many needles and caps.
//
//   backtrack_surface_mesh_example [surface.off] [output.off] [angle]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/backtrack_optimize_surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <string>

// CGAL's data files (`meshes/*.off`): the build of the examples gives their folder.
#ifndef MESH_BACKTRACKING_DATA_DIR
#define MESH_BACKTRACKING_DATA_DIR "data"
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;

namespace MB = CGAL::Mesh_backtracking;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : MESH_BACKTRACKING_DATA_DIR "/meshes/rotor.off";
  const std::string output = argc > 2 ? argv[2] : "backtrack_surface_mesh_example.off";
  const double angle = argc > 3 ? std::atof(argv[3]) : 60.;

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  // The sharp edges, in a property map of the mesh (new edges read as not constrained).
  auto sharp = mesh.add_property_map<edge_descriptor, bool>("e:is_sharp", false).first;
  PMP::detect_sharp_edges(mesh, angle, sharp);
  std::size_t number_of_sharp_edges = 0;
  for(edge_descriptor e : edges(mesh))
    if(get(sharp, e)) ++number_of_sharp_edges;

  const MB::Quality_report before = MB::compute_quality_report_face_graph(mesh);
  MB::Backtracking_statistics statistics;
  CGAL::backtrack_optimize_surface_mesh(mesh, MB::parameters::edge_is_constrained_map(sharp)
                                                .statistics(&statistics));
  mesh.collect_garbage(); // the removed elements were only marked as removed
  const MB::Quality_report after = MB::compute_quality_report_face_graph(mesh);

  MB::IO::print_side_by_side(std::cout, before, after);
  std::cout << "\n" << number_of_sharp_edges << " sharp edges kept\n";
  statistics.print(std::cout);

  if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "Cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "Wrote " << output << "\n";
  return EXIT_SUCCESS;
}
