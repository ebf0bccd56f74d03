// Meshes a built-in implicit domain with CGAL's Mesh_3 (Delaunay refinement only: no
// perturbation, no exudation) and prints the quality report of its tetrahedra.
//
// Usage: mesh_quality_report [torus|sphere|nested_spheres] [cell_size] [--csv file] [--json file]
//   torus           a torus of radii 1 and 0.4 (default; about 20k cells)
//   sphere          the unit ball
//   nested_spheres  the unit ball with a second subdomain inside radius 0.5
//   cell_size       the cell and facet size bound of the mesh criteria (default 0.09)
//   --csv / --json  also write the report to a file ("-" for the standard output)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Timer.h>
#include <CGAL/make_mesh_3.h>

#include <CGAL/Mesh_backtracking/IO/report_output.h>
#include <CGAL/Mesh_backtracking/Quality_report.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Labeled_mesh_domain_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;

namespace MB = CGAL::Mesh_backtracking;

// Labeling functions: the subdomain index of a point, 0 outside.
int torus(const Point& p)
{
  const double x = p.x(), y = p.y(), z = p.z();
  const double d = std::sqrt(x * x + y * y) - 1.;
  return d * d + z * z < 0.4 * 0.4 ? 1 : 0;
}

int sphere(const Point& p)
{
  return p.x() * p.x() + p.y() * p.y() + p.z() * p.z() < 1. ? 1 : 0;
}

int nested_spheres(const Point& p)
{
  const double r2 = p.x() * p.x() + p.y() * p.y() + p.z() * p.z();
  return r2 < 0.25 ? 2 : (r2 < 1. ? 1 : 0);
}

bool write_to(const std::string& file, const MB::Quality_report& report, bool json)
{
  if(file == "-") {
    json ? MB::IO::write_quality_report_json(std::cout, report) : MB::IO::write_quality_report_csv(std::cout, report);
    return true;
  }
  std::ofstream os(file);
  if(!os) {
    std::cerr << "Error: cannot write " << file << std::endl;
    return false;
  }
  json ? MB::IO::write_quality_report_json(os, report) : MB::IO::write_quality_report_csv(os, report);
  std::cout << "report written to " << file << std::endl;
  return true;
}

int main(int argc, char* argv[])
{
  std::string domain_name = "torus";
  double size = 0.09;
  std::string csv_file, json_file;
  int positional = 0;
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if((arg == "--csv" || arg == "--json") && i + 1 < argc)
      (arg == "--csv" ? csv_file : json_file) = argv[++i];
    else if(arg == "-h" || arg == "--help") {
      std::cout << "Usage: " << argv[0]
                << " [torus|sphere|nested_spheres] [cell_size] [--csv file] [--json file]\n";
      return EXIT_SUCCESS;
    } else if(positional == 0) {
      domain_name = arg;
      ++positional;
    } else if(positional == 1) {
      size = std::atof(arg.c_str());
      ++positional;
    } else {
      std::cerr << "Error: unexpected argument " << arg << std::endl;
      return EXIT_FAILURE;
    }
  }

  std::function<int(const Point&)> labeling;
  if(domain_name == "torus")
    labeling = torus;
  else if(domain_name == "sphere")
    labeling = sphere;
  else if(domain_name == "nested_spheres")
    labeling = nested_spheres;
  else {
    std::cerr << "Error: unknown domain " << domain_name << " (torus, sphere, nested_spheres)" << std::endl;
    return EXIT_FAILURE;
  }
  if(!(size > 0.)) {
    std::cerr << "Error: the cell size must be positive" << std::endl;
    return EXIT_FAILURE;
  }

  // A fresh domain and a reset random generator: the same mesh at every run.
  CGAL::get_default_random() = CGAL::Random(0);
  const Mesh_domain domain(labeling, K::Sphere_3(CGAL::ORIGIN, 2. * 2.));

  namespace params = CGAL::parameters;
  const Mesh_criteria criteria(params::facet_angle = 30, params::facet_size = size,
                               params::facet_distance = size / 8., params::cell_radius_edge_ratio = 2,
                               params::cell_size = size);

  std::cout << "Meshing the " << domain_name << " (cell size " << size
            << ", Delaunay refinement only: no perturbation, no exudation)" << std::endl;
  CGAL::Timer timer;
  timer.start();
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
  timer.stop();
  std::cout << c3t3.triangulation().number_of_vertices() << " vertices, "
            << c3t3.number_of_cells_in_complex() << " cells in the complex, meshed in "
            << timer.time() << " s\n"
            << std::endl;

  const MB::Quality_report report =
    MB::compute_quality_report(c3t3);
  MB::IO::print_quality_report(std::cout, report);

  bool ok = true;
  if(!csv_file.empty())
    ok = write_to(csv_file, report, false) && ok;
  if(!json_file.empty())
    ok = write_to(json_file, report, true) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
