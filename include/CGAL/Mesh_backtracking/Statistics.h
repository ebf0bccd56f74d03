// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_STATISTICS_H
#define CGAL_MESH_BACKTRACKING_STATISTICS_H

#include <CGAL/Mesh_backtracking/Visitor.h>

#include <cmath>
#include <cstddef>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Mesh_backtracking {

/*!
\ingroup PkgMeshBacktrackingRef

Thrown by the optimizers when the quality measure returns a value that is not finite (a NaN or an
infinity): such a value compares false with everything, so it would pass the acceptance test of
a region and hide an element from the threshold. The measure concepts require a finite value for
any points (`TetrahedronQualityMeasure_3`, `TriangleQualityMeasure`). When it is thrown, the mesh
is valid and holds every region accepted before (the value is checked before any region is
applied, and the elements created by a region are evaluated after it is complete).
*/
class Non_finite_quality_error : public std::domain_error
{
public:
  /// `what()` names the value and the points of the element it was computed on.
  explicit Non_finite_quality_error(const std::string& what) : std::domain_error(what) {}
};

namespace internal {

// Throws a `Non_finite_quality_error` for the value `q` of the element of the points `pts...`.
template <class... Points>
[[noreturn]] void throw_non_finite_quality(double q, const Points&... pts)
{
  std::ostringstream os;
  os.precision(17);
  os << "CGAL::Mesh_backtracking: the quality measure returned " << q << " (not a finite number) for the element";
  ((os << " (" << pts << ")"), ...);
  os << "; a quality measure must return a finite value for any points";
  throw Non_finite_quality_error(os.str());
}

// `q`, checked to be finite.
template <class... Points>
double checked_quality(double q, const Points&... pts)
{
  if(!std::isfinite(q)) throw_non_finite_quality(q, pts...);
  return q;
}

} // namespace internal

/*!
\ingroup PkgMeshBacktrackingRef

An ill-shaped element left after a run, as the optimizers write it to the output iterator given
with the named parameter `remaining_ill_shaped_elements(out)`: every element below the quality
threshold when the run ends (the same elements as `number_of_ill_shaped_elements_after` counts), in
the order of the mesh, with what happened to the last region grown from it.
`ElementHandle` is the handle of an element of the mesh: `Cell_handle` of the triangulation for
tetrahedra, `Face_handle` in 2D, the face descriptor for a surface.
*/
template <class ElementHandle>
struct Remaining_ill_shaped_element
{
  /// the element, valid after the run
  ElementHandle element;
  /// its quality
  double quality = 0.;
  /// whether a region was grown from it since it was created; `false` when the run ended (the
  /// number of passes, the time limit, a visitor) before its turn came, or when it was below only
  /// the threshold of a raised round
  bool tried = false;
  /// why its last region was left as it was (when `tried`)
  Refusal_reason reason = Refusal_reason::NOT_BETTER;
};

/*!
\ingroup PkgMeshBacktrackingRef

What a run of the back-tracking optimizer did. Pass a pointer to one with the named parameter
`statistics(&s)`; the run fills every field (the previous content is overwritten).

Invariants: `number_of_regions_tried == number_of_regions_remeshed + number_of_regions_refused()`;
the number of elements after the run is the number before plus `number_of_elements_created`
minus `number_of_elements_deleted`, and likewise for vertices.
*/
struct Backtracking_statistics
{
  /// elements whose quality was computed in the initial scan
  std::size_t number_of_elements_scanned = 0;
  /// ill-shaped elements found in the initial scan (below the threshold)
  std::size_t number_of_ill_shaped_elements = 0;
  /// ill-shaped elements left after the run
  std::size_t number_of_ill_shaped_elements_after = 0;
  /// ill-shaped elements skipped because an earlier region had already removed them
  std::size_t number_of_elements_already_removed = 0;
  /// regions grown concurrently and put back in the queue, because an earlier region of the same
  /// step changed them (parallel mode only; not counted in `number_of_regions_tried`)
  std::size_t number_of_regions_postponed = 0;
  /// regions grown around an ill-shaped element
  std::size_t number_of_regions_tried = 0;
  /// regions replaced by a better star
  std::size_t number_of_regions_remeshed = 0;
  /// of which re-meshed from an existing boundary vertex (no new vertex)
  std::size_t number_of_regions_remeshed_without_new_vertex = 0;
  /// of which the star of a vertex of the ill-shaped element, re-meshed from a point searched
  /// from the vertex (a relocation of the vertex, see `do_relocate_vertices`) or from a vertex of
  /// the star's boundary (then also counted above)
  std::size_t number_of_vertex_relocations = 0;
  /// of which the removal of an edge of the ill-shaped element (see `do_remove_edges`; also
  /// counted as without a new vertex)
  std::size_t number_of_edge_removals = 0;
  /// of which a multi-face removal through a facet of the ill-shaped element (see
  /// `do_remove_faces`; also counted as without a new vertex)
  std::size_t number_of_multi_face_removals = 0;
  /// of which a move of a boundary vertex on its surface patch (`Boundary_mode::TOLERANCE`; also
  /// counted as without a new vertex)
  std::size_t number_of_boundary_vertex_moves = 0;
  /// vertices removed after the passes (see `do_remove_vertices`; not counted as regions, their
  /// cells are counted in the elements deleted and created)
  std::size_t number_of_vertex_removals = 0;
  /// regions left as they were, by reason
  std::size_t number_of_regions_refused_step_cap = 0;
  std::size_t number_of_regions_refused_constraints = 0;
  std::size_t number_of_regions_refused_not_a_ball = 0;
  std::size_t number_of_regions_refused_not_better = 0;
  std::size_t number_of_regions_refused_faces_not_paired = 0;
  /// of the refusals, those that repeated the last refusal of their element without growing it
  /// again, since nothing it read had changed (see `do_reuse_refusals`)
  std::size_t number_of_refusals_reused = 0;
  /// elements deleted (the sum of the accepted cavities' sizes) and created
  std::size_t number_of_elements_deleted = 0;
  std::size_t number_of_elements_created = 0;
  /// vertices created (one per region re-meshed with a new vertex) and removed (free interior
  /// vertices swallowed by an accepted cavity)
  std::size_t number_of_vertices_created = 0;
  std::size_t number_of_vertices_removed = 0;
  /// passes over the queue of ill-shaped elements
  std::size_t number_of_passes = 0;
  /// the largest accepted cavity (elements)
  std::size_t largest_cavity = 0;
  /// worst quality of the elements that may be changed, before and after the run
  double worst_quality_before = 0.;
  double worst_quality_after = 0.;
  /// wall-clock time of the run, in seconds, and of its initial scan alone
  double time = 0.;
  double scan_time = 0.;

  std::size_t number_of_regions_refused() const
  {
    return number_of_regions_refused_step_cap + number_of_regions_refused_constraints +
           number_of_regions_refused_not_a_ball + number_of_regions_refused_not_better +
           number_of_regions_refused_faces_not_paired;
  }

  void count_refusal(Refusal_reason r)
  {
    switch(r) {
    case Refusal_reason::STEP_CAP_REACHED: ++number_of_regions_refused_step_cap; break;
    case Refusal_reason::BLOCKED_BY_CONSTRAINTS: ++number_of_regions_refused_constraints; break;
    case Refusal_reason::NOT_A_BALL: ++number_of_regions_refused_not_a_ball; break;
    case Refusal_reason::NOT_BETTER: ++number_of_regions_refused_not_better; break;
    case Refusal_reason::FACES_NOT_PAIRED: ++number_of_regions_refused_faces_not_paired; break;
    }
  }

  /// Prints the statistics, one figure a line.
  void print(std::ostream& os) const
  {
    os << "elements scanned          " << number_of_elements_scanned << "\n"
       << "ill-shaped before/after   " << number_of_ill_shaped_elements << " / "
       << number_of_ill_shaped_elements_after << "\n"
       << "already removed           " << number_of_elements_already_removed << "\n"
       << "regions tried             " << number_of_regions_tried << "\n"
       << "regions postponed         " << number_of_regions_postponed << "\n"
       << "regions re-meshed         " << number_of_regions_remeshed << " ("
       << number_of_regions_remeshed_without_new_vertex << " without a new vertex, "
       << number_of_vertex_relocations << " vertex relocations, " << number_of_edge_removals
       << " edge removals, " << number_of_multi_face_removals << " multi-face removals, "
       << number_of_boundary_vertex_moves << " boundary vertex moves)\n"
       << "vertex removals           " << number_of_vertex_removals << "\n"
       << "regions refused           " << number_of_regions_refused()
       << " (step cap " << number_of_regions_refused_step_cap
       << ", constraints " << number_of_regions_refused_constraints
       << ", not a ball " << number_of_regions_refused_not_a_ball
       << ", not better " << number_of_regions_refused_not_better
       << ", faces not paired " << number_of_regions_refused_faces_not_paired << "; "
       << number_of_refusals_reused << " reused)\n"
       << "elements deleted/created  " << number_of_elements_deleted << " / "
       << number_of_elements_created << "\n"
       << "vertices created/removed  " << number_of_vertices_created << " / "
       << number_of_vertices_removed << "\n"
       << "passes                    " << number_of_passes << "\n"
       << "largest cavity            " << largest_cavity << "\n"
       << "worst quality before/after " << worst_quality_before << " / " << worst_quality_after << "\n"
       << "time (s)                  " << time << " (scan " << scan_time << ")\n";
  }
};

} // namespace Mesh_backtracking
} // namespace CGAL

namespace CGAL {
namespace Mesh_backtracking {

/*!
\ingroup PkgMeshBacktrackingRef

calls `f(name, value)` for each figure of `s`, in the order of the declaration of
`Backtracking_statistics`, with the name of its field (e.g. `"number_of_regions_tried"`) as a
`const char*` and its value: a `std::size_t` for the counts, a `double` for the qualities and
times. The one list of the statistics, which the writers of
`<CGAL/Mesh_backtracking/IO/report_output.h>` and the program `backtrack_mesh` read; the derived
`number_of_regions_refused()` is not in it.

@tparam F a function object callable as `f(const char*, std::size_t)` and
        `f(const char*, double)`, e.g. a generic lambda
*/
template <class F>
void for_each_statistic(const Backtracking_statistics& s, F&& f)
{
  f("number_of_elements_scanned", s.number_of_elements_scanned);
  f("number_of_ill_shaped_elements", s.number_of_ill_shaped_elements);
  f("number_of_ill_shaped_elements_after", s.number_of_ill_shaped_elements_after);
  f("number_of_elements_already_removed", s.number_of_elements_already_removed);
  f("number_of_regions_postponed", s.number_of_regions_postponed);
  f("number_of_regions_tried", s.number_of_regions_tried);
  f("number_of_regions_remeshed", s.number_of_regions_remeshed);
  f("number_of_regions_remeshed_without_new_vertex", s.number_of_regions_remeshed_without_new_vertex);
  f("number_of_vertex_relocations", s.number_of_vertex_relocations);
  f("number_of_edge_removals", s.number_of_edge_removals);
  f("number_of_multi_face_removals", s.number_of_multi_face_removals);
  f("number_of_boundary_vertex_moves", s.number_of_boundary_vertex_moves);
  f("number_of_vertex_removals", s.number_of_vertex_removals);
  f("number_of_refusals_reused", s.number_of_refusals_reused);
  f("number_of_regions_refused_step_cap", s.number_of_regions_refused_step_cap);
  f("number_of_regions_refused_constraints", s.number_of_regions_refused_constraints);
  f("number_of_regions_refused_not_a_ball", s.number_of_regions_refused_not_a_ball);
  f("number_of_regions_refused_not_better", s.number_of_regions_refused_not_better);
  f("number_of_regions_refused_faces_not_paired", s.number_of_regions_refused_faces_not_paired);
  f("number_of_elements_deleted", s.number_of_elements_deleted);
  f("number_of_elements_created", s.number_of_elements_created);
  f("number_of_vertices_created", s.number_of_vertices_created);
  f("number_of_vertices_removed", s.number_of_vertices_removed);
  f("number_of_passes", s.number_of_passes);
  f("largest_cavity", s.largest_cavity);
  f("worst_quality_before", s.worst_quality_before);
  f("worst_quality_after", s.worst_quality_after);
  f("time", s.time);
  f("scan_time", s.scan_time);
}

} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_STATISTICS_H
