// A visitor, passed to CGAL::backtrack_optimize_mesh_3() through `std::ref` so that it keeps its
// counts, that prints the progress of the run and stops it after a budget of regions. A stopped
// run leaves a valid mesh, with every region re-meshed so far kept.
//
// The mesh is the Delaunay tetrahedralization of a grid whose interior points are moved at random.
//
//   visitor_progress [n] [budget]     (a grid of n x n x n points, default 25; default budget 2000)

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_cell_base_3.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_vertex_base_3.h>
#include <CGAL/Triangulation_data_structure_3.h>

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/backtrack_optimize_mesh_3.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Tetrahedral_remeshing::Remeshing_vertex_base_3<K> Vb;
typedef CGAL::Tetrahedral_remeshing::Remeshing_cell_base_3<K> Cb;
typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
typedef CGAL::Delaunay_triangulation_3<K, Tds> Triangulation;

namespace MB = CGAL::Mesh_backtracking;
namespace params = CGAL::Mesh_backtracking::parameters;

// A model of the concept BacktrackingVisitor. Each function returns `false` to stop the run.
struct Progress_visitor
{
  std::size_t budget = 0;         // the number of regions to try
  std::size_t ill_shaped = 0;     // the ill-shaped cells before the run, for the percentages
  std::size_t tried = 0, accepted = 0, refused = 0;
  std::size_t refused_by_reason[5] = {0, 0, 0, 0, 0};

  bool region_attempted(const MB::Region_info&)
  {
    if(tried == budget) {
      std::cout << "budget of " << budget << " regions reached: stopping\n";
      return false;
    }
    ++tried;
    return true;
  }
  bool region_accepted(const MB::Region_info& info)
  {
    ++accepted;
    if(accepted % 250 == 0)
      std::cout << "  " << tried << " regions tried (" << 100 * tried / (std::max<std::size_t>)(ill_shaped, 1)
                << "% of the ill-shaped cells), " << accepted << " re-meshed, " << refused
                << " refused; the last one: " << info.size << " cells, quality " << info.worst_old_quality
                << " -> " << info.worst_new_quality << "\n";
    return true;
  }
  bool region_refused(const MB::Region_info&, MB::Refusal_reason reason)
  {
    ++refused;
    ++refused_by_reason[static_cast<int>(reason)];
    return true;
  }
  bool pass_done(std::size_t pass, std::size_t remeshed)
  {
    std::cout << "pass " << pass << " done: " << remeshed << " regions re-meshed\n";
    return true;
  }
};

int main(int argc, char* argv[])
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 25;
  const std::size_t budget = argc > 2 ? std::size_t(std::atol(argv[2])) : 2000;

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

  // The ill-shaped cells for the default measure and threshold.
  Progress_visitor visitor;
  visitor.budget = budget;
  const MB::Dihedral_and_radius_ratio_3 measure;
  for(auto c : tr.finite_cell_handles()) {
    c->set_subdomain_index(1);
    if(measure(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point()) <
       MB::Dihedral_and_radius_ratio_3::default_threshold())
      ++visitor.ill_shaped;
  }
  std::cout << tr.number_of_finite_cells() << " cells, " << visitor.ill_shaped << " ill-shaped\n";

  MB::Backtracking_statistics statistics;
  const CGAL::Mesh_optimization_return_code code =
    CGAL::backtrack_optimize_mesh_3(tr, params::visitor(std::ref(visitor)).statistics(&statistics));

  std::cout << (code == CGAL::TIME_LIMIT_REACHED ? "stopped by the visitor" : "finished") << ": "
            << visitor.tried << " regions tried, " << visitor.accepted << " re-meshed, " << visitor.refused
            << " refused (step cap " << visitor.refused_by_reason[int(MB::Refusal_reason::STEP_CAP_REACHED)]
            << ", not better " << visitor.refused_by_reason[int(MB::Refusal_reason::NOT_BETTER)] << ", other "
            << visitor.refused_by_reason[int(MB::Refusal_reason::BLOCKED_BY_CONSTRAINTS)] +
                 visitor.refused_by_reason[int(MB::Refusal_reason::NOT_A_BALL)] +
                 visitor.refused_by_reason[int(MB::Refusal_reason::FACES_NOT_PAIRED)]
            << ")\n"
            << "ill-shaped cells: " << statistics.number_of_ill_shaped_elements << " before, "
            << statistics.number_of_ill_shaped_elements_after << " after\n";
  return EXIT_SUCCESS;
}
