// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_PARAMETERS_H
#define CGAL_MESH_BACKTRACKING_PARAMETERS_H

#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Mesh_backtracking {

/// \ingroup PkgMeshBacktrackingRef
/// The initial region grown around an ill-shaped element (section 2.1 of the paper).
enum class Initial_region
{
  /// the element alone
  ELEMENT_ONLY,
  /// the element and the elements that share a facet (an edge in 2D) with it (the default for
  /// tetrahedra)
  FACET_NEIGHBORS,
  /// the element and the elements that share a facet or an edge (a vertex in 2D) with it
  /// (the paper's choice for tetrahedra, used by `paper_settings()`)
  FACET_AND_EDGE_NEIGHBORS
};

/// \ingroup PkgMeshBacktrackingRef
/// Where the new vertex of a star-shaped cavity is placed.
enum class Vertex_placement
{
  /// the volume (area) centroid of the cavity, as in the paper
  CENTROID,
  /// a point of the cavity's kernel that maximizes the worst new element (the default): a
  /// compass search from the centroid with a shrinking step, each accepted move checked with
  /// exact orientation predicates on its rounded coordinates
  OPTIMIZED
};

/// \ingroup PkgMeshBacktrackingRef
/// How much of the boundary of the domain a run of `CGAL::backtrack_optimize_mesh_3()` may change
/// (named parameter `boundary_mode`).
enum class Boundary_mode
{
  /// the boundary is kept exactly (the default): boundary and interface facets, feature edges and
  /// corners, with their points
  KEEP,
  /// the boundary facets, feature edges and corners are kept as facets, edges and vertices, and a
  /// vertex inside one surface patch (no feature edge or corner on it) may move on that patch of
  /// the input boundary: to the closest point of the input patch, with every facet around it
  /// within the tolerance (`boundary_tolerance`) of the input patch; each move is decided as a
  /// region is (exact orientation of every cell around the vertex, inside and outside the domain,
  /// the convex hull kept convex, every new cell better than the worst cell it replaces)
  TOLERANCE
};

/*!
\ingroup PkgMeshBacktrackingRef

The package's settings, in one table: `Default_settings` holds the defaults of the named
parameters, read by the entry points (`CGAL::backtrack_optimize_mesh_3()`,
`CGAL::backtrack_optimize_mesh_2()`, `CGAL::backtrack_optimize_surface_mesh()`) and by the
command-line program `backtrack_mesh`, which passes on only the options its user gave;
`Paper_settings` holds the paper's, read by `parameters::paper_settings()` and
`parameters::triangle_paper_settings()`. The quality thresholds that depend on the measure are
the measure's `default_threshold()`.
*/
struct Default_settings
{
  /// the step cap for tetrahedra
  static constexpr std::size_t maximum_number_of_expansions_3 = 40;
  /// the step cap for triangles (2D and surfaces)
  static constexpr std::size_t maximum_number_of_expansions_triangles = 20;
  static constexpr Initial_region initial_region = Initial_region::FACET_NEIGHBORS;
  static constexpr Vertex_placement vertex_placement = Vertex_placement::OPTIMIZED;
  /// the passes at each threshold
  static constexpr std::size_t number_of_iterations = 2;
  static constexpr bool do_requeue_new_elements = true;
  static constexpr bool do_remesh_from_boundary_vertex = true;
  static constexpr bool do_expand_when_not_better = true;
  static constexpr bool do_retry_other_initial_regions = true;
  static constexpr bool do_relocate_vertices = true;
  static constexpr bool do_remove_edges = true;
  static constexpr bool do_remove_faces = true;
  /// the vertex removals after the passes (tetrahedra)
  static constexpr bool do_remove_vertices = true;
  /// the refusals reused while nothing they read changed (the same result, faster)
  static constexpr bool do_reuse_refusals = true;
  /// the step between the thresholds of the raised rounds (`final_quality_threshold`,
  /// `initial_quality_threshold`)
  static constexpr double threshold_step = 0.05;
  /// the initial threshold with target dihedral angles: the threshold of the default measure, the
  /// smallest dihedral angle 0.3 of the regular tetrahedron's (21.16 degrees) where the minimum
  /// target is the one that binds
  static constexpr double target_initial_quality_threshold = 0.3;
  /// the threshold of a measure without `default_threshold()`
  static constexpr double quality_threshold = 0.1;
  /// the threshold of a triangle measure without `default_threshold()`
  static constexpr double triangle_quality_threshold = 0.3;
  /// no time limit
  static constexpr double maximum_running_time = 0.;
  /// the boundary kept exactly
  static constexpr Boundary_mode boundary_mode = Boundary_mode::KEEP;
  /// with `Boundary_mode::TOLERANCE`: how far the moved vertex, the edge midpoints and the
  /// centroid of each boundary facet at it may be from the input patch, as a fraction of the
  /// diagonal of the bounding box of the boundary's points
  static constexpr double boundary_tolerance = 1e-3;
};

/// \ingroup PkgMeshBacktrackingRef
/// The paper's settings (see `parameters::paper_settings()`).
struct Paper_settings
{
  static constexpr std::size_t maximum_number_of_expansions = 10;
  /// for tetrahedra; for triangles, `Initial_region::FACET_NEIGHBORS`
  static constexpr Initial_region initial_region_3 = Initial_region::FACET_AND_EDGE_NEIGHBORS;
  static constexpr Initial_region initial_region_triangles = Initial_region::FACET_NEIGHBORS;
  static constexpr Vertex_placement vertex_placement = Vertex_placement::CENTROID;
  static constexpr std::size_t number_of_iterations = 1;
  static constexpr bool do_requeue_new_elements = false;
  static constexpr bool do_remesh_from_boundary_vertex = false;
  static constexpr bool do_expand_when_not_better = false;
  static constexpr bool do_retry_other_initial_regions = false;
  static constexpr bool do_relocate_vertices = false;
  static constexpr bool do_remove_edges = false;
  static constexpr bool do_remove_faces = false;
  static constexpr bool do_remove_vertices = false;
};

namespace internal_np {

// The package's own parameter tags. They live in the package's namespace, so they can never
// clash with a tag that a later CGAL release adds.
enum quality_measure_t { quality_measure };
enum quality_threshold_t { quality_threshold };
enum final_quality_threshold_t { final_quality_threshold };
enum initial_quality_threshold_t { initial_quality_threshold };
enum maximum_number_of_expansions_t { maximum_number_of_expansions };
enum initial_region_t { initial_region };
enum vertex_placement_t { vertex_placement };
enum statistics_t { statistics };
enum remaining_ill_shaped_elements_t { remaining_ill_shaped_elements };
enum target_minimum_dihedral_angle_t { target_minimum_dihedral_angle };
enum target_maximum_dihedral_angle_t { target_maximum_dihedral_angle };
enum do_requeue_new_elements_t { do_requeue_new_elements };
enum do_remesh_from_boundary_vertex_t { do_remesh_from_boundary_vertex };
enum do_expand_when_not_better_t { do_expand_when_not_better };
enum do_retry_other_initial_regions_t { do_retry_other_initial_regions };
enum do_relocate_vertices_t { do_relocate_vertices };
enum do_remove_edges_t { do_remove_edges };
enum do_remove_faces_t { do_remove_faces };
enum do_remove_vertices_t { do_remove_vertices };
enum do_reuse_refusals_t { do_reuse_refusals };
enum boundary_mode_t { boundary_mode };
enum boundary_tolerance_t { boundary_tolerance };

} // namespace internal_np

/*!
\ingroup PkgMeshBacktrackingRef

A named-parameter pack that accepts the package's own parameters and CGAL's, chained in any order.
It derives from `CGAL::Named_function_parameters`, so any CGAL function that takes named
parameters also accepts it.
*/
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_parameters;
  typedef Named_function_parameters<T, Tag, Base> self;

  Named_function_parameters() : Cgal_parameters() {}
  Named_function_parameters(const T& v) : Cgal_parameters(v) {}
  Named_function_parameters(const T& v, const Base& b) : Cgal_parameters(v, b) {}

#define CGAL_MESH_BACKTRACKING_NP_MEMBER(TAG, NAME)                                               \
  template <typename K>                                                                          \
  Named_function_parameters<K, TAG, self> NAME(const K& k) const                                 \
  {                                                                                              \
    return Named_function_parameters<K, TAG, self>(k, *this);                                    \
  }

  // The package's own names.
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::quality_measure_t, quality_measure)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::quality_threshold_t, quality_threshold)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::final_quality_threshold_t, final_quality_threshold)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::initial_quality_threshold_t, initial_quality_threshold)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::maximum_number_of_expansions_t, maximum_number_of_expansions)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::initial_region_t, initial_region)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::vertex_placement_t, vertex_placement)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::statistics_t, statistics)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::remaining_ill_shaped_elements_t, remaining_ill_shaped_elements)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::target_minimum_dihedral_angle_t, target_minimum_dihedral_angle)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::target_maximum_dihedral_angle_t, target_maximum_dihedral_angle)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::do_requeue_new_elements_t, do_requeue_new_elements)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::do_remesh_from_boundary_vertex_t, do_remesh_from_boundary_vertex)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::do_expand_when_not_better_t, do_expand_when_not_better)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::do_retry_other_initial_regions_t, do_retry_other_initial_regions)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::do_relocate_vertices_t, do_relocate_vertices)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::do_remove_edges_t, do_remove_edges)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::do_remove_faces_t, do_remove_faces)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::do_remove_vertices_t, do_remove_vertices)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::do_reuse_refusals_t, do_reuse_refusals)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::boundary_mode_t, boundary_mode)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(internal_np::boundary_tolerance_t, boundary_tolerance)
  // CGAL's names that the package reads, so that a chain started with the package's
  // parameters stays a chain of this type.
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::number_of_iterations_t, number_of_iterations)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::maximum_running_time_t, maximum_running_time)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::visitor_t, visitor)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::verbose_t, verbose)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::geom_traits_t, geom_traits)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::cell_selector_t, cell_is_selected_map)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::facet_is_constrained_t, facet_is_constrained_map)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::edge_is_constrained_t, edge_is_constrained_map)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::vertex_is_constrained_t, vertex_is_constrained_map)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::face_patch_t, face_patch_map)
  CGAL_MESH_BACKTRACKING_NP_MEMBER(CGAL::internal_np::vertex_point_t, vertex_point_map)
#undef CGAL_MESH_BACKTRACKING_NP_MEMBER
};

/// \ingroup PkgMeshBacktrackingRef
/// The package's named-parameter functions: every CGAL name the package reads and the package's
/// own, each starting a chain of `CGAL::Mesh_backtracking::Named_function_parameters`.
namespace parameters {

typedef Named_function_parameters<bool, CGAL::internal_np::all_default_t> Default_named_parameters;

/// The empty pack.
inline Default_named_parameters default_values() { return Default_named_parameters(); }

/// Lifts a pack started with `CGAL::parameters` so that the package's names can follow it,
/// e.g. `extend(CGAL::parameters::verbose(true)).quality_threshold(0.2)`.
template <typename T, typename Tag, typename Base>
Named_function_parameters<bool, CGAL::internal_np::all_default_t, CGAL::Named_function_parameters<T, Tag, Base>>
extend(const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return Named_function_parameters<bool, CGAL::internal_np::all_default_t,
                                   CGAL::Named_function_parameters<T, Tag, Base>>(true, np);
}

#define CGAL_MESH_BACKTRACKING_NP_FREE(TAG, NAME)                                                 \
  template <typename K>                                                                          \
  Named_function_parameters<K, TAG> NAME(const K& k)                                             \
  {                                                                                              \
    return Named_function_parameters<K, TAG>(k);                                                 \
  }

CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::quality_measure_t, quality_measure)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::quality_threshold_t, quality_threshold)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::final_quality_threshold_t, final_quality_threshold)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::initial_quality_threshold_t, initial_quality_threshold)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::maximum_number_of_expansions_t, maximum_number_of_expansions)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::initial_region_t, initial_region)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::vertex_placement_t, vertex_placement)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::statistics_t, statistics)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::remaining_ill_shaped_elements_t, remaining_ill_shaped_elements)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::target_minimum_dihedral_angle_t, target_minimum_dihedral_angle)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::target_maximum_dihedral_angle_t, target_maximum_dihedral_angle)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::do_requeue_new_elements_t, do_requeue_new_elements)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::do_remesh_from_boundary_vertex_t, do_remesh_from_boundary_vertex)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::do_expand_when_not_better_t, do_expand_when_not_better)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::do_retry_other_initial_regions_t, do_retry_other_initial_regions)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::do_relocate_vertices_t, do_relocate_vertices)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::do_remove_edges_t, do_remove_edges)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::do_remove_faces_t, do_remove_faces)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::do_remove_vertices_t, do_remove_vertices)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::do_reuse_refusals_t, do_reuse_refusals)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::boundary_mode_t, boundary_mode)
CGAL_MESH_BACKTRACKING_NP_FREE(internal_np::boundary_tolerance_t, boundary_tolerance)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::number_of_iterations_t, number_of_iterations)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::maximum_running_time_t, maximum_running_time)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::visitor_t, visitor)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::verbose_t, verbose)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::geom_traits_t, geom_traits)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::cell_selector_t, cell_is_selected_map)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::facet_is_constrained_t, facet_is_constrained_map)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::edge_is_constrained_t, edge_is_constrained_map)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::vertex_is_constrained_t, vertex_is_constrained_map)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::face_patch_t, face_patch_map)
CGAL_MESH_BACKTRACKING_NP_FREE(CGAL::internal_np::vertex_point_t, vertex_point_map)
#undef CGAL_MESH_BACKTRACKING_NP_FREE

} // namespace parameters

namespace internal {

// The settings of `Paper_settings` shared by both presets, from the initial region of the kind.
inline auto paper_procedure(Initial_region initial_region)
{
  return parameters::default_values()
    .maximum_number_of_expansions(Paper_settings::maximum_number_of_expansions)
    .initial_region(initial_region)
    .vertex_placement(Paper_settings::vertex_placement)
    .number_of_iterations(Paper_settings::number_of_iterations)
    .do_requeue_new_elements(Paper_settings::do_requeue_new_elements)
    .do_expand_when_not_better(Paper_settings::do_expand_when_not_better)
    .do_retry_other_initial_regions(Paper_settings::do_retry_other_initial_regions)
    .do_relocate_vertices(Paper_settings::do_relocate_vertices)
    .do_remove_edges(Paper_settings::do_remove_edges)
    .do_remove_faces(Paper_settings::do_remove_faces)
    .do_remove_vertices(Paper_settings::do_remove_vertices)
    .do_remesh_from_boundary_vertex(Paper_settings::do_remesh_from_boundary_vertex);
}

} // namespace internal

namespace parameters {

/*!
The paper's settings, as close as the package's procedure allows: the normalized gamma measure
with the threshold `8.5*30` on raw gamma, a step cap of 10, the initial region made of the element
and the elements sharing a facet or an edge with it, the new vertex at the centroid, one pass over
the ill-shaped elements of the original mesh, each examined once, and no re-meshing from a boundary
vertex, growth of a region that is star-shaped but not better, second try from another initial
region, relocation of a vertex, or raised threshold. Parameters chained after it override it, e.g.
`paper_settings().statistics(&s)`.

These settings do not make the procedure the paper's exactly. These parts of it are the
package's own, with no named parameter to turn them into the paper's:
- <b>Visibility.</b> The paper calls a region visible when lines from its centre to all of its
  vertices cross no element; here every boundary facet must be strictly visible from the centre
  (each new cell positively oriented, decided with the exact orientation predicate on the rounded
  coordinates of the new vertex). This is stricter: a region whose vertices are all seen may still
  be grown or refused, and no accepted region gives a flat or inverted cell.
- <b>Growth.</b> The paper removes the element with the most intersections "and its vicinity, if
  necessary"; here each step adds one cell, the cell behind the most failing facets, and the step
  cap counts these cells (a step of the paper may remove several elements).
- <b>Blocked growth.</b> When the cells behind the failing facets are constraints, the paper deletes
  internal alternative elements and restarts the process; here one alternative cell (behind another
  facet of a cavity cell that owns a failing facet) is added and the growth goes on from the current
  region, without a restart; the region is refused when no cell can be added.
- <b>Acceptance.</b> Besides the paper's rule (every new cell better than the worst cell replaced),
  a region is refused when its new cells have more ill-shaped cells than the old ones, and when its
  boundary is not a sphere (a closed, connected 2-manifold of Euler characteristic 2, the only
  cavity that a star fills); both checks are always on.
- <b>Order.</b> The ill-shaped cells are examined worst first (ties in the order of the scan); the
  paper gives no order.
- <b>Centroid and bounds.</b> The centre is the volume centroid of the region (the paper does not say
  which centroid). The paper's lower bound 5.0 on gamma is left out: no tetrahedron has a gamma
  below that of the regular one, 6&radic;2 &asymp; 8.49.
*/
inline auto paper_settings()
{
  return internal::paper_procedure(Paper_settings::initial_region_3)
    .quality_measure(Normalized_gamma_3())
    .quality_threshold(Normalized_gamma_3::default_threshold());
}

} // namespace parameters

/*!
\ingroup PkgMeshBacktrackingQuality

The default quality threshold of the triangle optimizers (`CGAL::backtrack_optimize_mesh_2()`,
`CGAL::backtrack_optimize_surface_mesh()`) for a measure without its own `default_threshold()`:
0.3. On `Triangle_radius_ratio` (the default measure) a triangle is then ill-shaped when it is a
needle whose smallest angle is below about 9.3 degrees (isosceles) or a cap whose largest angle is
above about 133 degrees (isosceles). Every triangle that `CGAL::refine_Delaunay_mesh_2()`
guarantees with its default angle bound (20.7 degrees) is above 0.24, almost all above 0.5.

Like the paper's threshold on tetrahedra (30 times the optimal gamma), it singles out the elements
that really are ill-shaped; it is also the bound under which a new triangle counts as ill-shaped in
the acceptance rule (no more ill-shaped triangles than the cavity had), so a higher threshold
also protects the fair triangles around a bad one, at the cost of more regions tried and more
vertices removed: on CGAL's surfaces full of bad triangles (cow.off, man.off), 0.5 repairs a few
more of the triangles under 0.1 than 0.3 does, in about three times the time, and removes about
three times as many triangles.
*/
inline double default_triangle_quality_threshold() { return Default_settings::triangle_quality_threshold; }

namespace parameters {

/*!
\ingroup PkgMeshBacktrackingRef

The paper's settings for triangles (section 2.2), as close as the package's procedure allows: the
initial region made of the ill-shaped triangle and the triangles sharing an edge with it, a step cap
of 10, the new vertex at the centroid, one pass over the ill-shaped triangles of the original mesh,
each examined once, no relocation of a vertex, no re-meshing from a boundary vertex, no growth of a
region that is star-shaped but not better and no second try from another initial region. The paper gives no triangle measure;
the measure stays `Triangle_radius_ratio` with `default_triangle_quality_threshold()`. Parameters
chained after it override it, e.g. `triangle_paper_settings().statistics(&s)`.
(`paper_settings()` sets a tetrahedron measure and is for `CGAL::backtrack_optimize_mesh_3()`.)

These settings do not make the procedure the paper's exactly; as for tetrahedra (see
`paper_settings()`), these parts are the package's own, with no named parameter to change them:
- <b>Visibility.</b> Every boundary edge of the region must be strictly visible from the centre
  (each new triangle counter-clockwise, decided with the exact orientation predicate on the rounded
  coordinates of the new vertex, in the plane in 2D and in a local plane on a surface), where the
  paper asks that lines from the centre to the region's vertices cross no element.
- <b>Growth.</b> Each step adds one triangle, the one behind the most failing edges (the paper removes
  the element with the most intersections and its vicinity, if necessary).
- <b>Blocked growth.</b> An alternative triangle of the region's neighbourhood is added and the growth
  goes on, where the paper deletes alternative elements and restarts the process.
- <b>Acceptance.</b> Besides every new triangle better than the worst one replaced, the new triangles
  may not have more ill-shaped triangles than the old ones, and the region must be a topological
  disk (a pinched or holed region is first filled by growing it); both checks are always on.
- <b>Order and centroid.</b> The ill-shaped triangles are examined worst first (the paper gives no
  order), and the centre is the area centroid of the region.
*/
inline auto triangle_paper_settings()
{
  return internal::paper_procedure(Paper_settings::initial_region_triangles);
}

} // namespace parameters

namespace internal {

// True for any CGAL named-parameter pack (and so for the package's own, which derive from it).
template <typename T, typename Tag, typename Base>
std::true_type is_np_test(const CGAL::Named_function_parameters<T, Tag, Base>*);
std::false_type is_np_test(...);

template <typename T>
struct Is_named_parameters : decltype(is_np_test(static_cast<const T*>(nullptr))) {};

// Unwraps a parameter passed through std::ref.
template <typename T>
T& unwrap(T& t) { return t; }
template <typename T>
T& unwrap(std::reference_wrapper<T>& t) { return t.get(); }
template <typename T>
T& unwrap(const std::reference_wrapper<T>& t) { return t.get(); }

} // namespace internal

} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_PARAMETERS_H
