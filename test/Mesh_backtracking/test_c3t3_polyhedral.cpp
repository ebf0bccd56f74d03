// Back-tracking on CGAL Mesh_3 output of polyhedral domains from Debian's libcgal-demo data:
// elephant.off (no features), fandisk.off (sharp features detected, edges and corners in the
// complex) and horizons.off inside horizons-domain.off (an internal surface with the same
// subdomain on both sides: the paper's crack case). Every invariant is checked after each run,
// with the paper's defaults and with the optimized settings.
#include "c3t3_invariants.h"
#include "mesh_makers.h"
#include "test_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_polyhedron_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Random.h>

#include <CGAL/backtrack_optimize_mesh_3.h>

#include <fstream>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Mesh_polyhedron_3<K>::type Polyhedron;
typedef CGAL::Polyhedral_mesh_domain_with_features_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr, Mesh_domain::Corner_index, Mesh_domain::Curve_index> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;

namespace MB = CGAL::Mesh_backtracking;
namespace params = CGAL::Mesh_backtracking::parameters;

Polyhedron read_off(const std::string& name)
{
  const std::string path = mb_test::data_dir() + "/meshes/" + name;
  std::ifstream in(path);
  Polyhedron p;
  in >> p;
  MB_CHECK_MSG(in && p.size_of_facets() > 0, "cannot read " << path);
  return p;
}

template <class Measure, class NP>
void run_and_check(C3t3& c3t3, const Measure& m, double threshold, const NP& np, const std::string& name)
{
  mb_test::C3T3_snapshot<C3t3, Measure> before(c3t3, m, threshold);
  MB::Backtracking_statistics st;
  CGAL::backtrack_optimize_mesh_3(c3t3, params::extend(np).statistics(&st));
  mb_test::check_after(c3t3, before, m, threshold, st);
  std::cout << name << ": " << before.cells << " cells (" << before.facets.size() << " facets, "
            << before.edges.size() << " edges, " << before.corners.size() << " corners in complex), ill "
            << st.number_of_ill_shaped_elements << " -> " << st.number_of_ill_shaped_elements_after << ", worst "
            << st.worst_quality_before << " -> " << st.worst_quality_after << ", regions "
            << st.number_of_regions_tried << " tried / " << st.number_of_regions_remeshed << " re-meshed, "
            << st.time << " s" << std::endl;
}

void run_all(C3t3& c3t3, const std::string& name)
{
  MB_CHECK(c3t3.number_of_cells_in_complex() > 1000);
  run_and_check(c3t3, MB::Normalized_gamma_3(), MB::default_gamma_threshold(), params::paper_settings(),
                name + " (paper settings)");
  run_and_check(c3t3, MB::Dihedral_and_radius_ratio_3(), MB::Dihedral_and_radius_ratio_3::default_threshold(),
                params::default_values(), name + " (defaults)");
}

int main()
{
  std::cout << "seed " << CGAL::get_default_random().get_seed() << std::endl;
  {
    CGAL::get_default_random() = CGAL::Random(0);
    Polyhedron poly = read_off("elephant.off");
    Mesh_domain domain(poly);
    C3t3 c3t3 = mb_test::make_raw_mesh<C3t3>(domain, mb_test::make_criteria<Mesh_criteria>(25, 0.03, 0.005, 3, 0.04));
    run_all(c3t3, "elephant");
  }
  {
    CGAL::get_default_random() = CGAL::Random(0);
    Polyhedron poly = read_off("fandisk.off");
    Mesh_domain domain(poly);
    domain.detect_features();
    C3t3 c3t3 =
      mb_test::make_raw_mesh<C3t3>(domain, mb_test::make_criteria<Mesh_criteria>(25, 0.08, 0.01, 3, 0.08, 0.06), true);
    MB_CHECK(c3t3.number_of_edges_in_complex() > 0);
    MB_CHECK(c3t3.number_of_vertices_in_complex() > 0);
    run_all(c3t3, "fandisk (features)");
  }
  {
    CGAL::get_default_random() = CGAL::Random(0);
    Polyhedron inside = read_off("horizons.off");
    Polyhedron bounding = read_off("horizons-domain.off");
    Mesh_domain domain(inside, bounding);
    domain.detect_features();
    C3t3 c3t3 = mb_test::make_raw_mesh<C3t3>(
      domain, mb_test::make_criteria<Mesh_criteria>(25, 0.08, 0.01, 3, 0.08, 0.05), true);
    // The internal surface: facets in the complex with the same subdomain on both sides.
    std::size_t crack = 0;
    for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
      auto mf = c3t3.triangulation().mirror_facet(*f);
      if(c3t3.is_in_complex(f->first) && c3t3.is_in_complex(mf.first) &&
         c3t3.subdomain_index(f->first) == c3t3.subdomain_index(mf.first))
        ++crack;
    }
    std::cout << "surface inside: " << crack << " facets with the same subdomain on both sides" << std::endl;
    MB_CHECK(crack > 0);
    run_all(c3t3, "horizons (surface inside)");
  }
  std::cout << "done" << std::endl;
  return EXIT_SUCCESS;
}
