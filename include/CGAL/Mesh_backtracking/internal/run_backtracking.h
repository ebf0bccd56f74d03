// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_RUN_BACKTRACKING_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_RUN_BACKTRACKING_H

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/Visitor.h>
#include <CGAL/Mesh_backtracking/internal/Cavity_engine.h>
#include <CGAL/Mesh_backtracking/internal/Driver.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>

#include <optional>
#include <type_traits>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

// The default threshold of a measure: its `default_threshold()` if it has one, else the table's
// (`Default_settings::quality_threshold` for tetrahedra, `triangle_quality_threshold` for
// triangles).
template <class Measure>
auto default_threshold_of_impl(const Measure& m, int, int) -> decltype(m.default_threshold())
{
  return m.default_threshold();
}
template <class Measure>
double default_threshold_of_impl(const Measure&, long, int dimension)
{
  return dimension == 3 ? Default_settings::quality_threshold : Default_settings::triangle_quality_threshold;
}
template <class Measure>
double default_threshold_of(const Measure& m, int dimension)
{
  return default_threshold_of_impl(m, 0, dimension);
}

// The default measure of a mesh kind.
template <int dimension>
struct Default_measure
{
  typedef Dihedral_and_radius_ratio_3 type;
};
template <>
struct Default_measure<2>
{
  typedef Triangle_radius_ratio type;
};

// The concurrency of a run: `Parallel_if_available_tag` is `Parallel_tag` when TBB is linked.
template <class ConcurrencyTag>
struct Run_concurrency
{
  typedef ConcurrencyTag type;
};
template <>
struct Run_concurrency<CGAL::Parallel_if_available_tag>
{
#ifdef CGAL_LINKED_WITH_TBB
  typedef CGAL::Parallel_tag type;
#else
  typedef CGAL::Sequential_tag type;
#endif
};

// The value of a named parameter, or `d` when it is not given. A parameter given as an empty
// `std::optional` is not given either: a caller that forwards options of its own (the
// command-line program) passes on only those its user gave, and the others take the defaults.
template <class D>
D value_or(CGAL::internal_np::Param_not_found, const D& d)
{
  return d;
}
template <class U, class D>
D value_or(const std::optional<U>& v, const D& d)
{
  return v ? static_cast<D>(*v) : d;
}
template <class T, class D>
D value_or(const T& v, const D&)
{
  return static_cast<D>(v);
}

// Whether a named parameter is given (an empty `std::optional` is not).
inline bool is_given(CGAL::internal_np::Param_not_found) { return false; }
template <class U>
bool is_given(const std::optional<U>& v)
{
  return static_cast<bool>(v);
}
template <class T>
bool is_given(const T&)
{
  return true;
}

/*
  The shared entry of the three entry points: reads the named parameters once (the defaults from
  `Default_settings`), builds the engine on the adaptor of the mesh kind, and runs it with the
  driver, sequentially or in the parallel mode.
*/
template <class ConcurrencyTag, class Adaptor, class NamedParameters>
Mesh_optimization_return_code run_backtracking(Adaptor& adaptor, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace cnp = CGAL::internal_np;
  namespace mnp = CGAL::Mesh_backtracking::internal_np;
  typedef Default_settings S;
  constexpr int dimension = Adaptor::dimension;
  typedef typename Default_measure<dimension>::type Default_measure_type;

  // The target dihedral angles select Dihedral_angle_range_3.
  constexpr bool has_targets =
    !std::is_same<decltype(get_parameter(np, mnp::target_minimum_dihedral_angle)), CGAL::internal_np::Param_not_found>::value ||
    !std::is_same<decltype(get_parameter(np, mnp::target_maximum_dihedral_angle)), CGAL::internal_np::Param_not_found>::value;
  constexpr bool has_measure =
    !std::is_same<decltype(get_parameter(np, mnp::quality_measure)), CGAL::internal_np::Param_not_found>::value;
  static_assert(!has_targets || (dimension == 3 && !has_measure),
                "the target dihedral angles are for tetrahedra, and select the measure (Dihedral_angle_range_3): "
                "do not give quality_measure with them");
  typedef std::conditional_t<has_targets, Dihedral_angle_range_3, Default_measure_type> Default_for_np;
  typedef typename CGAL::internal_np::Lookup_named_param_def<mnp::quality_measure_t, NamedParameters,
                                                             Default_for_np>::type Measure;
  const Measure measure = [&]() {
    if constexpr(has_targets)
      return Dihedral_angle_range_3(value_or(get_parameter(np, mnp::target_minimum_dihedral_angle), 0.),
                                    value_or(get_parameter(np, mnp::target_maximum_dihedral_angle), 180.));
    else
      return choose_parameter<Default_for_np>(get_parameter(np, mnp::quality_measure));
  }();

  Driver_options dopt;
  dopt.threshold = value_or(get_parameter(np, mnp::quality_threshold), default_threshold_of(measure, dimension));
  dopt.final_threshold = value_or(get_parameter(np, mnp::final_quality_threshold), dopt.threshold);
  // With the target dihedral angles (Dihedral_angle_range_3) at their own threshold, rounds from
  // the defaults' threshold up to the targets: measured, they reach better angles than a run at
  // the targets alone.
  constexpr bool is_range = std::is_same<Measure, Dihedral_angle_range_3>::value;
  const bool range_from_initial = is_range && !is_given(get_parameter(np, mnp::quality_threshold));
  dopt.initial_threshold =
    value_or(get_parameter(np, mnp::initial_quality_threshold),
             range_from_initial ? (std::min)(S::target_initial_quality_threshold, dopt.threshold) : dopt.threshold);
  dopt.threshold_step = S::threshold_step;
  dopt.maximum_number_of_passes = value_or(get_parameter(np, cnp::number_of_iterations), S::number_of_iterations);
  dopt.maximum_running_time = value_or(get_parameter(np, cnp::maximum_running_time), S::maximum_running_time);
  dopt.requeue_new_elements = value_or(get_parameter(np, mnp::do_requeue_new_elements), S::do_requeue_new_elements);
  dopt.reuse_refusals = value_or(get_parameter(np, mnp::do_reuse_refusals), S::do_reuse_refusals);
  dopt.remove_vertices = value_or(get_parameter(np, mnp::do_remove_vertices), S::do_remove_vertices);
  dopt.verbose = value_or(get_parameter(np, cnp::verbose), false);

  Cavity_options copt;
  copt.threshold = dopt.threshold;
  copt.maximum_number_of_expansions =
    value_or(get_parameter(np, mnp::maximum_number_of_expansions),
                     dimension == 3 ? S::maximum_number_of_expansions_3 : S::maximum_number_of_expansions_triangles);
  copt.initial_region = value_or(get_parameter(np, mnp::initial_region), S::initial_region);
  copt.vertex_placement = value_or(get_parameter(np, mnp::vertex_placement), S::vertex_placement);
  copt.remesh_from_boundary_vertex =
    value_or(get_parameter(np, mnp::do_remesh_from_boundary_vertex), S::do_remesh_from_boundary_vertex);
  copt.expand_when_not_better =
    value_or(get_parameter(np, mnp::do_expand_when_not_better), S::do_expand_when_not_better);
  copt.retry_other_initial_regions =
    value_or(get_parameter(np, mnp::do_retry_other_initial_regions), S::do_retry_other_initial_regions);
  copt.relocate_vertices = value_or(get_parameter(np, mnp::do_relocate_vertices), S::do_relocate_vertices);
  copt.remove_edges = value_or(get_parameter(np, mnp::do_remove_edges), S::do_remove_edges);
  copt.remove_faces = value_or(get_parameter(np, mnp::do_remove_faces), S::do_remove_faces);
  copt.boundary_mode = value_or(get_parameter(np, mnp::boundary_mode), S::boundary_mode);
  copt.boundary_tolerance = value_or(get_parameter(np, mnp::boundary_tolerance), S::boundary_tolerance);
  static_assert(dimension == 3 || std::is_same<decltype(get_parameter(np, mnp::boundary_mode)),
                                               CGAL::internal_np::Param_not_found>::value,
                "boundary_mode is for tetrahedra (backtrack_optimize_mesh_3())");

  typedef typename CGAL::internal_np::Lookup_named_param_def<cnp::visitor_t, NamedParameters, Default_visitor>::type
    Visitor_param;
  Visitor_param visitor_param = choose_parameter<Default_visitor>(get_parameter(np, cnp::visitor));
  auto& visitor = unwrap(visitor_param);

  Backtracking_statistics* stats_out = choose_parameter<Backtracking_statistics*>(get_parameter(np, mnp::statistics));

  typedef typename Run_concurrency<ConcurrencyTag>::type Concurrency;
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_same<Concurrency, CGAL::Parallel_tag>::value,
                "CGAL::Parallel_tag needs TBB (link CGAL::TBB_support, which defines CGAL_LINKED_WITH_TBB)");
#endif
  typedef Cavity_engine<Adaptor, Measure> Engine;
  Engine engine(adaptor, measure, copt);
  Driver<Engine, std::remove_reference_t<decltype(visitor)>, Concurrency> driver(engine, visitor, dopt);
  auto remaining = get_parameter(np, mnp::remaining_ill_shaped_elements);
  if constexpr(!std::is_same<decltype(remaining), CGAL::internal_np::Param_not_found>::value) {
    typedef typename Engine::Element_handle Element_handle;
    driver.set_remaining_output([&remaining](Element_handle h, double q, bool tried, Refusal_reason r) {
      Remaining_ill_shaped_element<Element_handle> e;
      e.element = h;
      e.quality = q;
      e.tried = tried;
      e.reason = r;
      *remaining++ = e;
    });
  }
  Backtracking_statistics stats;
  const Mesh_optimization_return_code code = driver.run(stats);
  if(stats_out != nullptr) *stats_out = stats;
  return code;
}

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_RUN_BACKTRACKING_H
