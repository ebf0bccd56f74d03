// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_BACKTRACK_OPTIMIZE_SURFACE_MESH_H
#define CGAL_BACKTRACK_OPTIMIZE_SURFACE_MESH_H

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/Visitor.h>
#include <CGAL/Mesh_backtracking/internal/Face_graph_adaptor.h>
#include <CGAL/Mesh_backtracking/internal/run_backtracking.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <boost/graph/graph_traits.hpp>

#include <type_traits>

namespace CGAL {
namespace Mesh_backtracking {

/// \ingroup PkgMeshBacktrackingRef
/// The largest angle, in degrees, between the normal of a new triangle and the normals of the
/// surface it replaces in `backtrack_optimize_surface_mesh()`: 30.
constexpr double surface_maximum_normal_deviation = 30.;

/// \ingroup PkgMeshBacktrackingRef
/// The largest distance from the input surface, relative to its size, of a new triangle in
/// `backtrack_optimize_surface_mesh()`: 0.1 (its centroid within 10% of its longest edge, the
/// midpoint of each new edge within 10% of the edge's length). It stops the new triangles from
/// cutting across creases and curved parts; on CGAL's surfaces full of bad triangles it costs
/// little: with no bound, 3 triangles under radius ratio 0.1 are left on cow.off (5 with 0.1, 11
/// with 0.05), 159 on man.off (164 with 0.1, 212 with 0.05).
constexpr double surface_maximum_relative_deviation = 0.1;

namespace internal {

template <class ConcurrencyTag, class TriangleMesh, class NamedParameters>
Mesh_optimization_return_code backtrack_surface_mesh(TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace cnp = CGAL::internal_np;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;

  CGAL_precondition(CGAL::is_triangle_mesh(tm));

  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::type VPM;
  VPM vpm = choose_parameter(get_parameter(np, cnp::vertex_point), get_property_map(CGAL::vertex_point, tm));
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  GT gt = choose_parameter<GT>(get_parameter(np, cnp::geom_traits));

  auto edges = choose_parameter(get_parameter(np, cnp::edge_is_constrained),
                                CGAL::Constant_property_map<edge_descriptor, bool>(false));
  auto vertices = choose_parameter(get_parameter(np, cnp::vertex_is_constrained),
                                   CGAL::Constant_property_map<vertex_descriptor, bool>(false));
  auto patches = choose_parameter(get_parameter(np, cnp::face_patch),
                                  CGAL::Constant_property_map<face_descriptor, int>(0));
  const bool has_vertices = !is_default_parameter<NamedParameters, cnp::vertex_is_constrained_t>::value;

  typedef Face_graph_adaptor<TriangleMesh, VPM, GT, decltype(edges), decltype(vertices), decltype(patches)> Adaptor;
  Adaptor adaptor(tm, vpm, gt, edges, vertices, patches, has_vertices, surface_maximum_normal_deviation,
                  surface_maximum_relative_deviation);
  return run_backtracking<ConcurrencyTag>(adaptor, np);
}

} // namespace internal
} // namespace Mesh_backtracking

/*!
\ingroup PkgMeshBacktrackingRef

Improves the quality of a triangle surface mesh by back-tracking (Pirzadeh's and Ito's procedure
on a surface): every ill-shaped triangle is deleted with its neighbours, the cavity (a topological
disk around the triangle) is grown until its centre sees every boundary edge, and the cavity is
re-meshed by connecting the centre to its boundary. A change is kept only if every new triangle is
strictly better than the worst triangle it replaces (and the new triangles have no more
ill-shaped triangles than the old ones); otherwise the region is left exactly as it was (nothing
is modified before that decision). The defaults are the package's recommended settings (the same
as `CGAL::backtrack_optimize_mesh_3()`'s); `CGAL::Mesh_backtracking::parameters::triangle_paper_settings()`
gives the paper's settings, though not its procedure exactly (see `triangle_paper_settings()`).
The name reads next to `backtrack_optimize_mesh_3()` and `backtrack_optimize_mesh_2()`: the
argument is a surface mesh rather than a triangulation, as in `CGAL::Polygon_mesh_processing`,
whose functions it can follow (e.g. after `isotropic_remeshing()` or on a mesh read from a file).

On a surface, visibility is decided in a local plane: the plane through the average of the
cavity's vertices orthogonal to its area-weighted average normal. The points are projected onto
it in double precision and the exact `Orientation_2` of the traits decides on the projected
coordinates. The new vertex is the area centroid of the projected cavity (or, with the default
`Vertex_placement::OPTIMIZED`, the best point of a compass search from it), lifted back to 3D and
moved to the closest point of the input surface (an AABB tree of a copy of the input), which is
used only where the input triangle faces the way the cavity does (within the angle below: the
closest point may be on the other side of a thin part); it is tested again after the move, on the
projection of its final coordinates. Moreover the normal of
every new triangle must be within `CGAL::Mesh_backtracking::surface_maximum_normal_deviation` (30
degrees) of the local plane's normal and of the average normal of the replaced triangles it
overlaps in the plane (weighted by the overlapping area), and a cavity whose normals are too spread
out for a plane (the area-weighted average of its unit normals is shorter than the cosine of that
angle) is left alone: no fold-over, no flipped triangle, no flattened feature.

Distance to the input: every new vertex (a relocated vertex too) lies on the input surface; the
centroid of every new triangle and the midpoint of every new edge are within
`CGAL::Mesh_backtracking::surface_maximum_relative_deviation` (10%) of the triangle's longest edge
(of the edge's length) of the input surface. So the one-sided Hausdorff distance from the result
to the input is about a tenth of the longest edge of the new triangles at most (the deviation is
only sampled at those points; the test checks a fifth). A planar region stays in its plane and
keeps its area. On CGAL's test surfaces (cow, man, elephant, fandisk, elephant with holes) the
one-sided Hausdorff distance measured with
`CGAL::Polygon_mesh_processing::approximate_Hausdorff_distance()` is below 0.4 times the mean
edge length of the input (man.off) and about 0.5% of the bounding-box diagonal (cow.off).

Border edges, the edges of `edge_is_constrained_map`, the edges between faces of different
`face_patch_map` values, and their vertices, are never removed or moved; a cavity never spans two
patches; the vertices of `vertex_is_constrained_map` are never removed. The interior vertices of
an accepted cavity are removed. The genus and the borders of the mesh are kept. The mesh is
modified with CGAL's Euler operations (`CGAL::Euler::remove_center_vertex()`, `join_face()`,
`add_center_vertex()` and `split_face()`); the faces, edges and vertices of a `Surface_mesh` are
only marked as removed (call `collect_garbage()` to compact it; until then `num_vertices()` and
the like count the removed elements too).
Property maps other than the ones below are not updated for new elements.

@tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` (needs TBB: link
        `CGAL::TBB_support`) or `CGAL::Parallel_if_available_tag`: the parallel mode of
        `CGAL::backtrack_optimize_mesh_3()` (see the user manual, section "The Parallel Mode"), with
        the same guarantees and a result that does not depend on the number of threads
@tparam TriangleMesh a model of `MutableFaceGraph` whose faces are triangles, for example
        `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`
@tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

@param tm the triangle mesh, modified in place
@param np an optional sequence of named parameters among the ones listed below; the package's own
          names are in `CGAL::Mesh_backtracking::parameters`, which also holds CGAL's names so that a
          chain can mix both in any order

@pre `CGAL::is_triangle_mesh(tm)`, and `tm` has no non-manifold vertex

\cgalNamedParamsBegin
  \cgalParamNBegin{quality_measure}
    \cgalParamDescription{the triangle quality measure, larger is better}
    \cgalParamType{a model of `TriangleQualityMeasure` on 3D points}
    \cgalParamDefault{`CGAL::Mesh_backtracking::Triangle_radius_ratio()`}
  \cgalParamNEnd
  \cgalParamNBegin{quality_threshold}
    \cgalParamDescription{a triangle is ill-shaped when its quality is below this value}
    \cgalParamType{`double`}
    \cgalParamDefault{the measure's `default_threshold()` if it has one, else
                      `CGAL::Mesh_backtracking::default_triangle_quality_threshold()`, 0.3}
  \cgalParamNEnd
  \cgalParamNBegin{final_quality_threshold}
    \cgalParamDescription{when above `quality_threshold`, the passes at `quality_threshold` are
                          followed by rounds of passes at thresholds raised by 0.05 up to this value,
                          as long as each raised round re-meshes some triangle; a region must have,
                          at each threshold of the run so far, no more new triangles below it than
                          old ones; the triangles counted as
                          ill-shaped in the statistics and the return code are still those below
                          `quality_threshold`}
    \cgalParamType{`double`}
    \cgalParamDefault{`quality_threshold` (no raised round)}
  \cgalParamNEnd
  \cgalParamNBegin{maximum_number_of_expansions}
    \cgalParamDescription{the step cap: the maximum number of triangles added to a cavity after
                          the initial region before the region is given up}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{20 (the paper uses 10; `backtrack_optimize_mesh_3()` uses 40)}
  \cgalParamNEnd
  \cgalParamNBegin{initial_region}
    \cgalParamDescription{the initial region around an ill-shaped triangle: the triangle alone,
                          with the triangles sharing an edge with it, or with the triangles
                          sharing a vertex with it}
    \cgalParamType{`CGAL::Mesh_backtracking::Initial_region`}
    \cgalParamDefault{`Initial_region::FACET_NEIGHBORS` (the triangles sharing an edge, as in the paper's 2D
                      procedure): smaller cavities, stars of lower valence}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_placement}
    \cgalParamDescription{where the new vertex goes inside the star-shaped cavity, in the local
                          plane (then moved onto the input surface)}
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
                          the step cap) behind the edge of its worst new triangle instead of giving up}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{do_retry_other_initial_regions}
    \cgalParamDescription{when the region grown from `initial_region` is refused, grow the same ill-shaped
                          triangle again from each of the two other initial regions (nothing is modified
                          before a region is accepted) and keep the first one accepted}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{do_relocate_vertices}
    \cgalParamDescription{before growing a region around an ill-shaped triangle, try to relocate each of its
                          vertices: the region is then the star of the vertex, re-meshed from a point
                          searched from the vertex's own place (or from one of the star's boundary
                          vertices, which collapses an edge); the first relocation accepted is kept. A
                          relocation keeps the number of triangles (or lowers it). Vertices on a border, on a constrained edge or on the border of
                          a surface patch, and vertices of `vertex_is_constrained_map`, are never moved; a
                          moved vertex is put on the closest point of the input surface, where the input
                          triangle faces the way the region does (within
                          `CGAL::Mesh_backtracking::surface_maximum_normal_deviation`)}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the maximum number of passes at each threshold; after the first, every triangle still
                          ill-shaped is queued again, as long as the previous pass changed something}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{2 (the paper makes one)}
  \cgalParamNEnd
  \cgalParamNBegin{do_requeue_new_elements}
    \cgalParamDescription{queue again, within the same pass, the new triangles that are still ill-shaped}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true` (the paper examines each ill-shaped triangle of the original mesh once)}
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
                   `CGAL::Mesh_backtracking::Remaining_ill_shaped_element<H>`, with `H` `boost::graph_traits<TriangleMesh>::face_descriptor`}
    \cgalParamDefault{none (nothing written, and no reason kept)}
  \cgalParamNEnd
  \cgalParamNBegin{verbose}
    \cgalParamDescription{print progress and statistics to `std::cerr`}
    \cgalParamType{`bool`}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a class model of `ReadWritePropertyMap` with
                   `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and
                   `%Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamExtra{new vertices get their point through it}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a CGAL kernel (it must provide `Point_2`, an exact `Orientation_2`, `Point_3`,
                   `Triangle_3` and what `CGAL::AABB_tree` needs)}
    \cgalParamDefault{a \cgal kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
  \cgalParamNBegin{edge_is_constrained_map}
    \cgalParamDescription{the constrained edges (e.g. the sharp edges found by
                          `CGAL::Polygon_mesh_processing::detect_sharp_edges()`): never removed,
                          never interior to a cavity}
    \cgalParamType{a class model of `ReadablePropertyMap` with
                   `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as
                   value type}
    \cgalParamDefault{no edge is constrained besides the border edges and the patch boundaries}
    \cgalParamExtra{the map is read during the run and not written; the new edges must read as
                    not constrained (which is the default value of the dynamic and `Surface_mesh`
                    property maps; a new edge may reuse the descriptor of a removed edge, and
                    the removed edges are never constrained)}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_is_constrained_map}
    \cgalParamDescription{vertices that must not be removed}
    \cgalParamType{a class model of `ReadablePropertyMap` with
                   `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `bool`
                   as value type}
    \cgalParamDefault{none besides the vertices of border edges, constrained edges and patch
                      boundaries, which are never removed}
  \cgalParamNEnd
  \cgalParamNBegin{face_patch_map}
    \cgalParamDescription{a property map with the patch id of each face; a cavity never spans two
                          patches and the new faces get the patch id of their cavity}
    \cgalParamType{a class model of `ReadWritePropertyMap` with
                   `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and the
                   patch id (equality comparable) as value type}
    \cgalParamDefault{every face in the same patch}
  \cgalParamNEnd
\cgalNamedParamsEnd

\return `CGAL::BOUND_REACHED` if no triangle is left below the threshold;
        `CGAL::TIME_LIMIT_REACHED` if the time limit was reached or the visitor stopped the run;
        `CGAL::MAX_ITERATION_NUMBER_REACHED` if ill-shaped triangles are left after
        `number_of_iterations` (greater than 1) passes; `CGAL::CANT_IMPROVE_ANYMORE` if ill-shaped
        triangles are left and a pass could not change any more of them.

\throws CGAL::Mesh_backtracking::Non_finite_quality_error if the quality measure returns a value
        that is not finite (a NaN or an infinity) for some triangle or candidate triangle; the mesh
        is then valid and holds the regions accepted before.

\sa `CGAL::backtrack_optimize_mesh_2()`, `CGAL::backtrack_optimize_mesh_3()`,
    `CGAL::Polygon_mesh_processing::isotropic_remeshing()`,
    `CGAL::Polygon_mesh_processing::detect_sharp_edges()`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh,
          class NamedParameters = Mesh_backtracking::parameters::Default_named_parameters>
Mesh_optimization_return_code
backtrack_optimize_surface_mesh(TriangleMesh& tm,
                                const NamedParameters& np = Mesh_backtracking::parameters::default_values())
{
  return Mesh_backtracking::internal::backtrack_surface_mesh<ConcurrencyTag>(tm, np);
}

} // namespace CGAL

#endif // CGAL_BACKTRACK_OPTIMIZE_SURFACE_MESH_H
