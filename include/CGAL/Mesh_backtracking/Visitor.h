// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_VISITOR_H
#define CGAL_MESH_BACKTRACKING_VISITOR_H

#include <cstddef>

namespace CGAL {
namespace Mesh_backtracking {

/// \ingroup PkgMeshBacktrackingRef
/// Why a region was left as it was.
enum class Refusal_reason
{
  /// the cavity did not become star-shaped within the step cap
  STEP_CAP_REACHED,
  /// every element that could make the cavity star-shaped lies behind a constraint (a
  /// constrained facet or edge, a constrained vertex, another subdomain or outside the domain)
  BLOCKED_BY_CONSTRAINTS,
  /// the star-shaped cavity is not a topological ball (disk in 2D)
  NOT_A_BALL,
  /// some new element would not be strictly better than the worst element it replaces
  NOT_BETTER,
  /// the faces of the new tetrahedra would not pair up (each face shared by exactly two new
  /// tetrahedra, or by a new one and one outside the cavity): checked in every build before the
  /// mesh is touched, it guards the data structure against a defect of the ball test and is not
  /// expected to happen (tetrahedra only)
  FACES_NOT_PAIRED
};

/// \ingroup PkgMeshBacktrackingRef
/// A short name for a `Refusal_reason`.
inline const char* to_string(Refusal_reason r)
{
  switch(r) {
  case Refusal_reason::STEP_CAP_REACHED: return "step cap";
  case Refusal_reason::BLOCKED_BY_CONSTRAINTS: return "blocked by constraints";
  case Refusal_reason::NOT_A_BALL: return "not a ball";
  case Refusal_reason::NOT_BETTER: return "not better";
  case Refusal_reason::FACES_NOT_PAIRED: return "faces not paired";
  }
  return "unknown";
}

/*!
\ingroup PkgMeshBacktrackingRef

What a visitor is told about a region.
*/
struct Region_info
{
  /// the quality of the ill-shaped element the region was grown from
  double seed_quality = 0.;
  /// the worst quality among the elements of the region
  double worst_old_quality = 0.;
  /// the worst quality among the new elements (meaningful when a candidate was built)
  double worst_new_quality = 0.;
  /// the number of elements of the region (the cavity)
  std::size_t size = 0;
  /// expansions performed
  std::size_t expansions = 0;
  /// the pass the region belongs to (0 for the first)
  std::size_t pass = 0;
};

/*!
\ingroup PkgMeshBacktrackingRef

The default visitor: does nothing and never stops the run. A visitor models the concept
`BacktrackingVisitor`: the four member functions below; `region_attempted()`,
`region_accepted()` and `region_refused()` return `false` to stop the run (the mesh is then
valid, with every region already accepted kept). Pass a visitor with state through `std::ref`.
*/
struct Default_visitor
{
  /// called before a region is grown around an ill-shaped element
  bool region_attempted(const Region_info&) { return true; }
  /// called after a region was re-meshed
  bool region_accepted(const Region_info&) { return true; }
  /// called after a region was left as it was
  bool region_refused(const Region_info&, Refusal_reason) { return true; }
  /// called after each pass with the number of regions re-meshed in it
  bool pass_done(std::size_t /*pass*/, std::size_t /*remeshed*/) { return true; }
};

} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_VISITOR_H
