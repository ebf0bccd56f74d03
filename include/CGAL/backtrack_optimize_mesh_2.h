// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_BACKTRACK_OPTIMIZE_MESH_2_H
#define CGAL_BACKTRACK_OPTIMIZE_MESH_2_H

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/Visitor.h>
#include <CGAL/Mesh_backtracking/internal/Triangulation_2_adaptor.h>
#include <CGAL/Mesh_backtracking/internal/run_backtracking.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/assertions.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <memory>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

template <class T, class = void>
struct Is_triangulation_2 : std::false_type {};
template <class T>
struct Is_triangulation_2<T, std::void_t<typename T::Triangulation_data_structure, typename T::Face_handle,
                                         typename T::Geom_traits::Point_2,
                                         decltype(std::declval<T&>().finite_faces_begin()),
                                         decltype(std::declval<T&>().tds())>> : std::true_type {};

template <class ConcurrencyTag, class Tr, class NamedParameters>
Mesh_optimization_return_code backtrack_triangulation_2(Tr& tr, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace cnp = CGAL::internal_np;
  typedef typename Tr::Vertex_handle Vertex_handle;

  auto vertices = choose_parameter(get_parameter(np, cnp::vertex_is_constrained),
                                   CGAL::Constant_property_map<Vertex_handle, bool>(false));
  const bool has_vertices = !is_default_parameter<NamedParameters, cnp::vertex_is_constrained_t>::value;
  typedef Triangulation_2_adaptor<Tr, decltype(vertices)> Adaptor;
  Adaptor adaptor(tr, vertices, has_vertices);
  if(tr.dimension() != 2) {
    // Nothing to optimize; still fill the statistics and return like a run without ill elements.
    Backtracking_statistics* st = choose_parameter<Backtracking_statistics*>(
      get_parameter(np, Mesh_backtracking::internal_np::statistics));
    if(st != nullptr) *st = Backtracking_statistics();
    return BOUND_REACHED;
  }
  return run_backtracking<ConcurrencyTag>(adaptor, np);
}

} // namespace internal
} // namespace Mesh_backtracking

/*!
\ingroup PkgMeshBacktrackingRef

Improves the quality of a 2D triangulation by back-tracking (Pirzadeh's and Ito's procedure, in
two dimensions): every ill-shaped face is deleted with its neighbours, the cavity (a topological
disk: its boundary is a single simple cycle) is grown until its centre sees every boundary edge
(tested with the exact `Orientation_2` of the traits on the very coordinates the new vertex will
have), and the cavity is re-meshed by connecting the centre to its boundary. A change is kept
only if every new face is strictly better than the worst face it replaces (and the new faces have
no more ill-shaped faces than the old ones); otherwise the region is left exactly as it was
(nothing is modified before that decision). The interior vertices of an accepted cavity are
removed, so a triangulation full of bad faces loses vertices (a third of them for a Delaunay
triangulation of jittered grid points with a third of its edges flipped to bad ones). A vertex moves
only when it is relocated (`do_relocate_vertices`): the star of an ill-shaped face's vertex is then
re-meshed from a better point, which keeps the number of faces.

The ill-shaped faces found by an initial scan are examined worst first; faces removed by an earlier
region are skipped. The defaults are the package's recommended settings (the same as
`CGAL::backtrack_optimize_mesh_3()`'s); `CGAL::Mesh_backtracking::parameters::triangle_paper_settings()`
gives the paper's settings (each ill-shaped face of the original mesh examined once, the region
of the face and its edge neighbours, the centroid), though not its procedure exactly (see
`triangle_paper_settings()`).

`Triangulation` may be
- a `CGAL::Constrained_Delaunay_triangulation_2` (or `Constrained_triangulation_2`) as
  `CGAL::refine_Delaunay_mesh_2()` leaves it, with `CGAL::Delaunay_mesh_face_base_2` faces: only the
  faces marked `is_in_domain()` are changed, and new faces are marked in the domain;
- any 2D triangulation (`CGAL::Triangulation_2`, `Delaunay_triangulation_2`, a constrained
  triangulation without a domain mark): every finite face is in the domain.

Constrained edges (when the face base has constraint flags) are never crossed or removed, and so
neither are their vertices; the new faces keep the constraint flag of each boundary edge. The
convex hull and the boundary of the domain are never changed. The area of the domain is kept
exactly (up to the rounding of the area computation).

\warning After the run the triangulation is a valid (constrained) triangulation: its
combinatorial structure is valid, every finite face is counter-clockwise, the constraint flags
agree on both sides of every edge (`Constrained_triangulation_2::is_valid()` holds) and every
constrained edge is still there. It is in general no longer a Delaunay or constrained Delaunay
triangulation, so `Delaunay_triangulation_2::is_valid()` and
`Constrained_Delaunay_triangulation_2::is_valid()`, which test the empty-circle property, may fail.
Iterating over it, writing it, computing statistics and calling this function again are fine.
Operations that rely on the empty-circle property (`insert()`, `insert_constraint()`, `remove()`,
`move()`, `nearest_vertex()`, point location with a Delaunay walk and therefore
`refine_Delaunay_mesh_2()` and `lloyd_optimize_mesh_2()`) must not be called afterwards: run them
before back-tracking.

@tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` (needs TBB: link
        `CGAL::TBB_support`) or `CGAL::Parallel_if_available_tag`: the parallel mode of
        `CGAL::backtrack_optimize_mesh_3()` (see the user manual, section "The Parallel Mode"), with
        the same guarantees and a result that does not depend on the number of threads
@tparam Triangulation a CGAL 2D triangulation, as above, with an exact `Orientation_2` (for
        example on `CGAL::Exact_predicates_inexact_constructions_kernel`)
@tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

@param triangulation the triangulation, modified in place
@param np an optional sequence of named parameters among the ones listed below; the package's own
          names are in `CGAL::Mesh_backtracking::parameters`, which also holds CGAL's names so that a
          chain can mix both in any order

A triangulation of dimension lower than 2 is left as it is.

\cgalNamedParamsBegin
  \cgalParamNBegin{quality_measure}
    \cgalParamDescription{the face quality measure, larger is better; it is evaluated on the
                          points in counter-clockwise order}
    \cgalParamType{a model of `TriangleQualityMeasure`}
    \cgalParamDefault{`CGAL::Mesh_backtracking::Triangle_radius_ratio()`}
  \cgalParamNEnd
  \cgalParamNBegin{quality_threshold}
    \cgalParamDescription{a face is ill-shaped when its quality is below this value}
    \cgalParamType{`double`}
    \cgalParamDefault{the measure's `default_threshold()` if it has one, else
                      `CGAL::Mesh_backtracking::default_triangle_quality_threshold()`, 0.3 (with the
                      default measure: needles under about 9 degrees, caps over about 133 degrees)}
  \cgalParamNEnd
  \cgalParamNBegin{final_quality_threshold}
    \cgalParamDescription{when above `quality_threshold`, the passes at `quality_threshold` are
                          followed by rounds of passes at thresholds raised by 0.05 up to this value,
                          as long as each raised round re-meshes some face; a region must have, at
                          each threshold of the run so far, no more new faces below it than old
                          ones; the faces counted as
                          ill-shaped in the statistics and the return code are still those below
                          `quality_threshold`}
    \cgalParamType{`double`}
    \cgalParamDefault{`quality_threshold` (no raised round)}
  \cgalParamNEnd
  \cgalParamNBegin{maximum_number_of_expansions}
    \cgalParamDescription{the step cap: the maximum number of faces added to a cavity after the
                          initial region before the region is given up}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{20 (the paper uses 10; `backtrack_optimize_mesh_3()` uses 40)}
  \cgalParamNEnd
  \cgalParamNBegin{initial_region}
    \cgalParamDescription{the initial region around an ill-shaped face: the face alone, with the
                          faces sharing an edge with it, or with the faces sharing a vertex with it}
    \cgalParamType{`CGAL::Mesh_backtracking::Initial_region`}
    \cgalParamDefault{`Initial_region::FACET_NEIGHBORS` (the faces sharing an edge, as in the paper's 2D
                      procedure): smaller cavities, stars of lower valence}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_placement}
    \cgalParamDescription{where the new vertex goes inside the star-shaped cavity}
    \cgalParamType{`CGAL::Mesh_backtracking::Vertex_placement`}
    \cgalParamDefault{`Vertex_placement::OPTIMIZED`; `CENTROID` (the area centroid) is the paper's}
  \cgalParamNEnd
  \cgalParamNBegin{do_remesh_from_boundary_vertex}
    \cgalParamDescription{also try to re-mesh each star-shaped cavity as a fan from one of its
                          boundary vertices (no new vertex), keeping the better one}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{do_expand_when_not_better}
    \cgalParamDescription{when a star-shaped cavity gives no better star, keep growing it (within
                          the step cap) behind the edge of its worst new face instead of giving up}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{do_retry_other_initial_regions}
    \cgalParamDescription{when the region grown from `initial_region` is refused, grow the same ill-shaped
                          face again from each of the two other initial regions (nothing is modified
                          before a region is accepted) and keep the first one accepted}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{do_relocate_vertices}
    \cgalParamDescription{before growing a region around an ill-shaped face, try to relocate each of its
                          vertices: the region is then the star of the vertex, re-meshed from a point
                          searched from the vertex's own place (or from one of the star's boundary
                          vertices, which collapses an edge); the first relocation accepted is kept. A
                          relocation keeps the number of faces (or lowers it). Vertices on a constrained edge, on the convex hull or on the
                          border of the domain, and vertices of `vertex_is_constrained_map`, are never moved}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the maximum number of passes at each threshold; after the first, every face still
                          ill-shaped is queued again, as long as the previous pass changed something}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{2 (the paper makes one)}
  \cgalParamNEnd
  \cgalParamNBegin{do_requeue_new_elements}
    \cgalParamDescription{queue again, within the same pass, the new faces that are still ill-shaped}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true` (the paper examines each ill-shaped face of the original mesh once)}
  \cgalParamNEnd
  \cgalParamNBegin{maximum_running_time}
    \cgalParamDescription{a time limit in seconds; 0 means none}
    \cgalParamType{`double`}
    \cgalParamDefault{0}
  \cgalParamNEnd
  \cgalParamNBegin{visitor}
    \cgalParamDescription{told of every attempted, accepted and refused region; can stop the run}
    \cgalParamType{a model of `BacktrackingVisitor`, possibly through `std::ref`}
    \cgalParamDefault{`CGAL::Mesh_backtracking::Default_visitor()`}
  \cgalParamNEnd
  \cgalParamNBegin{statistics}
    \cgalParamDescription{where the run's statistics are written}
    \cgalParamType{`CGAL::Mesh_backtracking::Backtracking_statistics*`}
    \cgalParamDefault{`nullptr` (none written)}
  \cgalParamNEnd
  \cgalParamNBegin{remaining_ill_shaped_elements}
    \cgalParamDescription{an output iterator to which the run writes every element still below the
                          quality threshold when it ends, with its quality and the reason of the
                          last refusal of a region grown from it}
    \cgalParamType{an output iterator accepting
                   `CGAL::Mesh_backtracking::Remaining_ill_shaped_element<H>`, with `H` `Triangulation::Face_handle`}
    \cgalParamDefault{none (nothing written, and no reason kept)}
  \cgalParamNEnd
  \cgalParamNBegin{verbose}
    \cgalParamDescription{print progress and statistics to `std::cerr`}
    \cgalParamType{`bool`}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_is_constrained_map}
    \cgalParamDescription{vertices that must not be removed}
    \cgalParamType{a model of `ReadablePropertyMap` with `Triangulation::Vertex_handle` as key and
                   `bool` as value}
    \cgalParamDefault{none besides the vertices of constrained edges, of the convex hull and of
                      the boundary of the domain, which are never removed}
  \cgalParamNEnd
\cgalNamedParamsEnd

\return `CGAL::BOUND_REACHED` if no face is left below the threshold;
        `CGAL::TIME_LIMIT_REACHED` if the time limit was reached or the visitor stopped the run;
        `CGAL::MAX_ITERATION_NUMBER_REACHED` if ill-shaped faces are left after `number_of_iterations`
        (greater than 1) passes; `CGAL::CANT_IMPROVE_ANYMORE` if ill-shaped faces are left and a
        pass could not change any more of them.

\throws CGAL::Mesh_backtracking::Non_finite_quality_error if the quality measure returns a value
        that is not finite (a NaN or an infinity) for some face or candidate face; the mesh is then
        valid and holds the regions accepted before.

\sa `CGAL::backtrack_optimize_mesh_3()`, `CGAL::backtrack_optimize_surface_mesh()`,
    `CGAL::refine_Delaunay_mesh_2()`, `CGAL::lloyd_optimize_mesh_2()`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Triangulation,
          class NamedParameters = Mesh_backtracking::parameters::Default_named_parameters>
std::enable_if_t<Mesh_backtracking::internal::Is_triangulation_2<Triangulation>::value, Mesh_optimization_return_code>
backtrack_optimize_mesh_2(Triangulation& triangulation,
                          const NamedParameters& np = Mesh_backtracking::parameters::default_values())
{
  return Mesh_backtracking::internal::backtrack_triangulation_2<ConcurrencyTag>(triangulation, np);
}

} // namespace CGAL

#endif // CGAL_BACKTRACK_OPTIMIZE_MESH_2_H
