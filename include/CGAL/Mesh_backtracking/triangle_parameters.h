// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_TRIANGLE_PARAMETERS_H
#define CGAL_MESH_BACKTRACKING_TRIANGLE_PARAMETERS_H

#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>

namespace CGAL {
namespace Mesh_backtracking {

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
inline double default_triangle_quality_threshold() { return 0.3; }

namespace parameters {

/*!
\ingroup PkgMeshBacktrackingRef

The paper's settings for triangles (section 2.2), as close as the package's procedure allows: the
initial region made of the ill-shaped triangle and the triangles sharing an edge with it, a step cap
of 10, the new vertex at the centroid, one pass over the ill-shaped triangles of the original mesh,
each examined once, no re-meshing from a boundary vertex, no growth of a region that is star-shaped
but not better and no second try from another initial region. The paper gives no triangle measure;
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
  return default_values()
    .maximum_number_of_expansions(10)
    .initial_region(Initial_region::FACET_NEIGHBORS)
    .vertex_placement(Vertex_placement::CENTROID)
    .number_of_iterations(1)
    .do_requeue_new_elements(false)
    .do_expand_when_not_better(false)
    .do_retry_other_initial_regions(false)
    .do_remesh_from_boundary_vertex(false);
}

} // namespace parameters

} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_TRIANGLE_PARAMETERS_H
