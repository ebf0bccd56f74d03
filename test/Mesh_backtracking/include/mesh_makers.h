// Helpers that build Mesh_3 inputs with the API of CGAL 5.5 (Boost.Parameter keywords) and 6.x
// (named function parameters), always without perturbation and exudation.
#ifndef MESH_BACKTRACKING_TEST_MESH_MAKERS_H
#define MESH_BACKTRACKING_TEST_MESH_MAKERS_H

#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/version.h>

#include <cstdlib>
#include <string>

namespace mb_test {

// Mesh criteria: facet angle, facet size, facet distance, cell radius-edge ratio, cell size, and
// (for domains with features) edge size.
template <class Criteria>
Criteria make_criteria(double facet_angle, double facet_size, double facet_distance, double ratio,
                       double cell_size, double edge_size = 0.)
{
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
  if(edge_size > 0)
    return Criteria(CGAL::parameters::edge_size(edge_size).facet_angle(facet_angle).facet_size(facet_size)
                      .facet_distance(facet_distance).cell_radius_edge_ratio(ratio).cell_size(cell_size));
  return Criteria(CGAL::parameters::facet_angle(facet_angle).facet_size(facet_size)
                    .facet_distance(facet_distance).cell_radius_edge_ratio(ratio).cell_size(cell_size));
#else
  namespace p = CGAL::parameters;
  if(edge_size > 0)
    return Criteria(p::edge_size = edge_size, p::facet_angle = facet_angle, p::facet_size = facet_size,
                    p::facet_distance = facet_distance, p::cell_radius_edge_ratio = ratio,
                    p::cell_size = cell_size);
  return Criteria(p::facet_angle = facet_angle, p::facet_size = facet_size, p::facet_distance = facet_distance,
                  p::cell_radius_edge_ratio = ratio, p::cell_size = cell_size);
#endif
}

// make_mesh_3 without perturbation and exudation.
template <class C3T3, class Domain, class Criteria>
C3T3 make_raw_mesh(const Domain& domain, const Criteria& criteria, bool features = false)
{
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
  if(features) return CGAL::make_mesh_3<C3T3>(domain, criteria, CGAL::parameters::features(domain).no_perturb().no_exude());
  return CGAL::make_mesh_3<C3T3>(domain, criteria, CGAL::parameters::no_features().no_perturb().no_exude());
#else
  if(features)
    return CGAL::make_mesh_3<C3T3>(domain, criteria, CGAL::parameters::features(domain), CGAL::parameters::no_perturb(),
                                   CGAL::parameters::no_exude());
  return CGAL::make_mesh_3<C3T3>(domain, criteria, CGAL::parameters::no_features(), CGAL::parameters::no_perturb(),
                                 CGAL::parameters::no_exude());
#endif
}

inline std::string data_dir()
{
  if(const char* d = std::getenv("MESH_BACKTRACKING_DATA_DIR")) return d;
#ifdef MESH_BACKTRACKING_DATA_DIR
  return MESH_BACKTRACKING_DATA_DIR;
#else
  return "data";
#endif
}

} // namespace mb_test

#endif
