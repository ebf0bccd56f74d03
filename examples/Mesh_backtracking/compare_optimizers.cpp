// Compares the back-tracking optimizer with the optimizers of CGAL's Mesh_3 (Lloyd, ODT, perturb,
// exude) on one mesh of an implicit domain, a torus, generated once with Delaunay refinement only.
// Every configuration starts from a copy of that mesh with the same random seed, and one table
// gives the quality reached and the time taken by each.
//
//   compare_optimizers [cell_size] [time_limit]
//
// `cell_size` bounds the facets and cells (default 0.07: about 40,000 cells); `time_limit`, in
// seconds, is given to each of Mesh_3's optimizers (default 30).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/exude_mesh_3.h>
#include <CGAL/lloyd_optimize_mesh_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/odt_optimize_mesh_3.h>
#include <CGAL/perturb_mesh_3.h>
#include <CGAL/version.h>

#include <CGAL/Mesh_backtracking/Quality_report.h>
#include <CGAL/backtrack_optimize_mesh_3.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_3 Point;
typedef CGAL::Labeled_mesh_domain_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;

namespace MB = CGAL::Mesh_backtracking;

// Mesh_3's optimizers take Boost.Parameter keywords up to CGAL 5.5, named parameters since 5.6.
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(5, 6, 0)
#define TIME_LIMIT(t) CGAL::parameters::time_limit(t)
#else
#define TIME_LIMIT(t) CGAL::parameters::time_limit = (t)
#endif

// A torus of radii 1 and 0.4 around the z axis: negative inside.
FT torus(const Point& p)
{
  const FT d = std::sqrt(p.x() * p.x() + p.y() * p.y()) - 1.;
  return d * d + p.z() * p.z() - 0.16;
}

int main(int argc, char* argv[])
{
  const double size = argc > 1 ? std::atof(argv[1]) : 0.07;
  const double time_limit = argc > 2 ? std::atof(argv[2]) : 30.;

  // One mesh, Delaunay refinement only: every configuration below starts from a copy of it.
  CGAL::get_default_random() = CGAL::Random(0);
  Mesh_domain domain = Mesh_domain::create_implicit_mesh_domain(torus, K::Sphere_3(CGAL::ORIGIN, 4.));
  Mesh_criteria criteria(Mesh_criteria::Facet_criteria(25, size, size / 10),
                         Mesh_criteria::Cell_criteria(3, size));
  const C3t3 initial = CGAL::make_mesh_3<C3t3>(domain, criteria, CGAL::parameters::no_perturb(),
                                               CGAL::parameters::no_exude());

  auto lloyd = [&](C3t3& c) { CGAL::lloyd_optimize_mesh_3(c, domain, TIME_LIMIT(time_limit)); };
  auto odt = [&](C3t3& c) { CGAL::odt_optimize_mesh_3(c, domain, TIME_LIMIT(time_limit)); };
  auto perturb = [&](C3t3& c) { CGAL::perturb_mesh_3(c, domain, TIME_LIMIT(time_limit)); };
  auto exude = [&](C3t3& c) { CGAL::exude_mesh_3(c, TIME_LIMIT(time_limit)); };
  auto backtrack = [&](C3t3& c) { CGAL::backtrack_optimize_mesh_3(c); };

  struct Configuration
  {
    std::string name;
    std::vector<std::function<void(C3t3&)>> steps; // in this order
  };
  const std::vector<Configuration> configurations = {
    {"Delaunay refinement only", {}},
    {"Lloyd", {lloyd}},
    {"ODT", {odt}},
    {"perturb", {perturb}},
    {"exude", {exude}},
    {"perturb + exude (Mesh_3's default)", {perturb, exude}},
    {"back-tracking", {backtrack}},
    {"ODT + perturb + exude + back-tracking", {odt, perturb, exude, backtrack}}};

  MB::Quality_report_options options;
  options.alpha_thresholds = {0.1};
  options.angle_thresholds = {10.};

  std::cout << "torus, cell size " << size << ", time limit " << time_limit << " s per Mesh_3 optimizer\n\n"
            << std::left << std::setw(40) << "configuration" << std::right << std::setw(8) << "cells"
            << std::setw(10) << "min dih" << std::setw(10) << "max dih" << std::setw(11) << "min alpha"
            << std::setw(11) << "avg alpha" << std::setw(9) << "a<0.1" << std::setw(9) << "dih<10"
            << std::setw(10) << "time (s)" << "\n";
  for(const Configuration& configuration : configurations) {
    C3t3 c3t3 = initial;
    CGAL::get_default_random() = CGAL::Random(0);
    CGAL::Real_timer timer;
    timer.start();
    for(const auto& step : configuration.steps)
      step(c3t3);
    timer.stop();

    const MB::Quality_report r = MB::compute_quality_report(c3t3, options);
    const MB::Quality_measure_statistics& alpha = r.measure("radius_ratio");
    std::cout << std::left << std::setw(40) << configuration.name << std::right << std::setw(8)
              << r.number_of_elements << std::fixed << std::setprecision(2) << std::setw(10) << r.min_angle
              << std::setw(10) << r.max_angle << std::setprecision(3) << std::setw(11) << alpha.min
              << std::setw(11) << alpha.avg << std::setw(9) << r.alpha_below[0].count << std::setw(9)
              << r.angle_below[0].count << std::setprecision(2) << std::setw(10) << timer.time() << "\n";
    std::cout.unsetf(std::ios::floatfield);
  }
  std::cout << "\nmin dih, max dih: extreme dihedral angles (degrees); alpha: radius ratio;\n"
               "a<0.1, dih<10: cells with a radius ratio below 0.1, a dihedral angle below 10 degrees\n";
  return EXIT_SUCCESS;
}
