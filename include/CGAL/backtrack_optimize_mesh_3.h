// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_BACKTRACK_OPTIMIZE_MESH_3_H
#define CGAL_BACKTRACK_OPTIMIZE_MESH_3_H

#include <CGAL/Mesh_backtracking/Statistics.h>
#include <CGAL/Mesh_backtracking/Visitor.h>
#include <CGAL/Mesh_backtracking/copy_c3t3.h>
#include <CGAL/Mesh_backtracking/internal/C3T3_domain.h>
#include <CGAL/Mesh_backtracking/internal/Tetrahedra_adaptor.h>
#include <CGAL/Mesh_backtracking/internal/Triangulation_3_domain.h>
#include <CGAL/Mesh_backtracking/internal/run_backtracking.h>
#include <CGAL/Mesh_backtracking/parameters.h>
#include <CGAL/Mesh_backtracking/quality_measures.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

template <class T, class = void>
struct Is_c3t3 : std::false_type {};
template <class T>
struct Is_c3t3<T, std::void_t<typename T::Subdomain_index, typename T::Triangulation,
                              decltype(std::declval<T&>().cells_in_complex_begin())>> : std::true_type {};

template <class T, class = void>
struct Is_triangulation_3 : std::false_type {};
template <class T>
struct Is_triangulation_3<T, std::void_t<typename T::Triangulation_data_structure, typename T::Cell_handle,
                                         decltype(std::declval<T&>().finite_cells_begin()),
                                         decltype(std::declval<T&>().tds())>>
  : std::bool_constant<!Is_c3t3<T>::value> {};

template <class ConcurrencyTag, class C3T3, class NamedParameters>
Mesh_optimization_return_code backtrack_c3t3(C3T3& c3t3, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename C3T3::Triangulation::Cell_handle Cell_handle;
  typedef CGAL::Constant_property_map<Cell_handle, bool> Default_selector;
  auto selector = choose_parameter(get_parameter(np, CGAL::internal_np::cell_selector), Default_selector(true));
  typedef C3T3_domain<C3T3, decltype(selector)> Domain;
  Domain domain(c3t3, selector);
  Tetrahedra_adaptor<Domain> adaptor(domain);
  return run_backtracking<ConcurrencyTag>(adaptor, np);
}

template <class ConcurrencyTag, class Tr, class NamedParameters>
Mesh_optimization_return_code backtrack_triangulation_3(Tr& tr, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace cnp = CGAL::internal_np;
  typedef typename Tr::Cell_handle Cell_handle;
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Facet Facet;

  auto selector = choose_parameter(get_parameter(np, cnp::cell_selector),
                                   CGAL::Constant_property_map<Cell_handle, bool>(true));
  auto edges = choose_parameter(get_parameter(np, cnp::edge_is_constrained),
                                CGAL::Constant_property_map<std::pair<Vertex_handle, Vertex_handle>, bool>(false));
  auto vertices = choose_parameter(get_parameter(np, cnp::vertex_is_constrained),
                                   CGAL::Constant_property_map<Vertex_handle, bool>(false));
  auto facets = choose_parameter(get_parameter(np, cnp::facet_is_constrained),
                                 CGAL::Constant_property_map<Facet, bool>(false));
  const bool has_facets = !is_default_parameter<NamedParameters, cnp::facet_is_constrained_t>::value;
  const bool has_edges = !is_default_parameter<NamedParameters, cnp::edge_is_constrained_t>::value;
  const bool has_vertices = !is_default_parameter<NamedParameters, cnp::vertex_is_constrained_t>::value;

  typedef Triangulation_3_domain<Tr, decltype(selector), decltype(edges), decltype(vertices)> Domain;
  Domain domain(tr, selector, has_facets ? &facets : nullptr, edges, vertices, has_edges, has_vertices);
  Tetrahedra_adaptor<Domain> adaptor(domain);
  return run_backtracking<ConcurrencyTag>(adaptor, np);
}

} // namespace internal
} // namespace Mesh_backtracking

/*!
\ingroup PkgMeshBacktrackingRef

Improves the quality of a tetrahedral mesh by back-tracking (Pirzadeh's and Ito's procedure):
every ill-shaped cell is deleted with its neighbours, the cavity is grown until its centre sees
every boundary facet (a star-shaped region, tested with exact orientation predicates on the very
coordinates of the new vertex), and the cavity is re-meshed by connecting the centre to its
boundary. A change is kept only if every new cell is strictly better than the worst cell it
replaces (and the new cells have no more ill-shaped cells than the old ones); otherwise the
region is left exactly as it was (nothing is modified before that decision).

The ill-shaped cells found by an initial scan are examined worst first; cells removed by an
earlier region are skipped. `CGAL::Mesh_backtracking::parameters::paper_settings()` gives the
paper's settings (each ill-shaped cell of the original mesh examined once, its measure,
threshold, step cap, initial region and centroid), though not its procedure exactly: the strict
facet visibility, the growth by one cell per step without a restart, the refusal of a region with
more ill-shaped cells or a boundary that is not a sphere, and the order worst first are the
package's own (see `paper_settings()`); the defaults are the package's recommended settings.

`Mesh` may be
- a `CGAL::Mesh_complex_3_in_triangulation_3` as produced by `CGAL::make_mesh_3`: the cells in
  the complex are optimized; facets in the complex (boundary, interfaces, internal surfaces),
  edges in the complex (features) and corners are never crossed or removed; a cavity never spans
  two subdomains; only free vertices of dimension 3 may disappear. The C3T3 bookkeeping (cells
  and subdomain indices, facets and surface patch indices, the new vertex's dimension and index)
  is kept.
- a `CGAL::Triangulation_3` whose cell type has `subdomain_index()` and `set_subdomain_index()`
  (e.g. `CGAL::Tetrahedral_remeshing::Remeshing_cell_base_3`): cells of index 0 are outside the
  domain; facets between different subdomains and on the convex hull are always constrained. When
  the cells also have surface patch indices (`surface_patch_index(i)`, `set_surface_patch_index(i, p)`,
  as the remeshing cell base and Mesh_3's cells), every new cell takes over the index of the cell it
  replaces on each facet of the region's boundary; when the vertices have a dimension and an index
  (`set_dimension()`, `set_index()`, as the remeshing vertex base and Mesh_3's vertices), a new vertex
  gets dimension 3 and the subdomain index of its region. `CGAL::tetrahedral_isotropic_remeshing()`
  can then run on the result, and finds the same surfaces with the same patches.

\warning After the run the triangulation is a valid `Triangulation_3` (combinatorially, every
finite cell positively oriented) but in general no longer a Delaunay or regular triangulation.
Writing it (`CGAL::IO::output_to_medit()`, `CGAL::IO::write_MEDIT()`, `output_to_vtu()`),
iterating over it, computing statistics, and calling this function again are fine. Operations that
rely on the empty-sphere property (`insert()`, `remove()`, `move()`, `nearest_power_vertex()`,
`Regular_triangulation_3::is_valid()`, which tests regularity, and therefore `refine_mesh_3()`,
`perturb_mesh_3()`, `exude_mesh_3()`, `lloyd_optimize_mesh_3()` and `odt_optimize_mesh_3()`) must
not be called afterwards: run those optimizers before back-tracking.

\warning <b>Do not copy or move an optimized C3T3 with CGAL's constructors in a build with CGAL's
assertions on</b> (no `NDEBUG`, as in a Debug build). The copy and move constructors of CGAL 5.5's
`Regular_triangulation_3` end with the postcondition `is_valid()`, which tests regularity; the
optimized triangulation is not regular, so the check fails and the program aborts (the failed
check throws `CGAL::Failure_exception`, which the move constructor, being `noexcept`, turns into
`std::terminate()`). `NDEBUG` compiles the check out. Each of these copies or moves the complex,
and aborts:
- the copy constructor and the move constructor (`C3t3 b(a);`, `C3t3 b(std::move(a));`);
- the assignments, copy or move: `Mesh_complex_3_in_triangulation_3::operator=` takes its argument
  by value (`b = a;`, `b = std::move(a);`);
- a `return` that copy elision does not apply to, e.g. a function that returns one of two named
  complexes (the complex is moved);
- the growth of a `std::vector` of complexes (`push_back()`, `emplace_back()`, `resize()`,
  `reserve()`; the move constructor is not `noexcept`, so the elements are copied) and any
  container or algorithm that copies or moves its elements;
- `std::swap(a, b)` (it moves);
- `CGAL::convert_to_triangulation_3(c3t3)` and `CGAL::convert_to_triangulation_3(std::move(c3t3))`,
  which take the complex by value.

The safe ways, in every build: `CGAL::Mesh_backtracking::copy_c3t3(a, b)` copies the data structure
and the complex without the check (cells, subdomain indices, facets and their surface patch
indices, vertices with their dimensions and indices, edges and corners of the complex with their
indices); the member `a.swap(b)` exchanges two complexes without a copy; and
`CGAL::Triangulation_3<Tr::Geom_traits, Tr::Triangulation_data_structure> tr; tr.swap(c3t3.triangulation()); c3t3.clear();`
turns the complex into a `Triangulation_3` with Mesh_3's (remeshing) bases, as
`CGAL::convert_to_triangulation_3()` does inside, which `CGAL::tetrahedral_isotropic_remeshing()`
and this function accept, and which copies and moves freely. Copying before back-tracking is fine
too.

@tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` (needs TBB: link
        `CGAL::TBB_support`) or `CGAL::Parallel_if_available_tag`. In parallel, the regions of up to 32
        ill-shaped cells are grown concurrently, then applied one at a time in the order of the queue;
        a region that an earlier one of its batch changed is put back in the queue. Every guarantee
        holds, and the result does not depend on the number of threads (see the user manual, section
        "The Parallel Mode"). The kernel, the measure and the property maps are called concurrently:
        the kernel must allow it, as `CGAL::Exact_predicates_inexact_constructions_kernel` does.
@tparam Mesh a C3T3 or a `Triangulation_3`, as above
@tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

@param mesh the mesh, modified in place
@param np an optional sequence of named parameters among the ones listed below; the package's own
          names are in `CGAL::Mesh_backtracking::parameters`, which also holds CGAL's names so that a
          chain can mix both in any order

\cgalNamedParamsBegin
  \cgalParamNBegin{quality_measure}
    \cgalParamDescription{the element quality measure, larger is better; it decides which cells are
                          ill-shaped and whether a new star is better than the cells it replaces}
    \cgalParamType{a model of `TetrahedronQualityMeasure_3`}
    \cgalParamDefault{`CGAL::Mesh_backtracking::Dihedral_and_radius_ratio_3()`, the smaller of the
                      normalized minimum dihedral angle and the radius ratio: slivers, caps and wedges
                      have a small dihedral angle, needles a small radius ratio, and some slivers
                      hide from the paper's gamma (see the user manual); `Normalized_gamma_3()` is
                      the paper's}
  \cgalParamNEnd
  \cgalParamNBegin{target_minimum_dihedral_angle}
    \cgalParamDescription{a target for the smallest dihedral angle of every cell, in degrees; with
                          `target_maximum_dihedral_angle` or alone, it selects the measure
                          `CGAL::Mesh_backtracking::Dihedral_angle_range_3` of the two targets (and
                          cannot be given with `quality_measure`), whose default threshold is met
                          by the cells that meet both targets. Without `quality_threshold`, the run
                          then starts with rounds at lower thresholds, as with that measure given
                          (see `initial_quality_threshold`)}
    \cgalParamType{`double`, in [0, 70.53)}
    \cgalParamDefault{none (0 when only `target_maximum_dihedral_angle` is given)}
  \cgalParamNEnd
  \cgalParamNBegin{target_maximum_dihedral_angle}
    \cgalParamDescription{a target for the largest dihedral angle of every cell, in degrees (see
                          `target_minimum_dihedral_angle`)}
    \cgalParamType{`double`, in (70.53, 180]}
    \cgalParamDefault{none (180 when only `target_minimum_dihedral_angle` is given)}
  \cgalParamNEnd
  \cgalParamNBegin{quality_threshold}
    \cgalParamDescription{a cell is ill-shaped when its quality is below this value}
    \cgalParamType{`double`}
    \cgalParamDefault{the measure's `default_threshold()` if it has one (0.3 for the default measure,
                      20 degrees for `Minimum_dihedral_angle_3`, the paper's `8.5*30` on raw gamma,
                      about 0.0333, for `Normalized_gamma_3`, 0.1 for `Radius_ratio_3`), else 0.1}
  \cgalParamNEnd
  \cgalParamNBegin{final_quality_threshold}
    \cgalParamDescription{when above `quality_threshold`, the passes at `quality_threshold` are
                          followed by rounds of passes at thresholds raised by 0.05 up to this value,
                          as long as each raised round re-meshes some cell. Every region still needs
                          new cells better than the worst cell it replaces, so the worst cell never
                          gets worse, and, at each threshold of the run so far (the base one, each
                          earlier round's and the current one), no more new cells below it than old
                          ones, so the number of cells below `quality_threshold` never grows; the
                          raised rounds lift the worst cells that the first round
                          left just above `quality_threshold`. The cells counted as ill-shaped in the
                          statistics and the return code are still those below `quality_threshold`}
    \cgalParamType{`double`}
    \cgalParamDefault{`quality_threshold` (no raised round); 0.4 with the default measure is the
                      recipe of the user manual for a minimum radius ratio of 0.35}
  \cgalParamNEnd
  \cgalParamNBegin{initial_quality_threshold}
    \cgalParamDescription{when below `quality_threshold`, the run starts with rounds of passes at
                          this threshold, raised by 0.05 up to `quality_threshold` (then on to
                          `final_quality_threshold`); every round below `quality_threshold` is run.
                          A region of these rounds is accepted at their own thresholds (every new
                          cell better than the worst one replaced, no more new cells below the
                          initial threshold nor below an earlier round's), so it may leave more
                          cells below `quality_threshold` than it replaced, for the later rounds to
                          work down; the worst cell never gets worse. The cells counted as
                          ill-shaped are those below `quality_threshold`. With the target dihedral
                          angles 30 and 140 degrees, starting at 0.3 (21.16 degrees, the defaults'
                          figure) gives a better smallest dihedral angle than a run at the targets
                          alone on 10 of 13 Mesh_3 and TetGen inputs, and fewer cells left outside
                          the targets on 8 (Mesh_3 `fandisk.off`: 27.7 degrees instead of 16.4, a
                          largest angle of 141.9 instead of 150.9; `pinion.off`: 25.7 instead of
                          17.4 degrees, 22 cells left instead of 59), in about the same time}
    \cgalParamType{`double`}
    \cgalParamDefault{0.3 with the measure `Dihedral_angle_range_3` (as the target dihedral angles
                      select it) and no `quality_threshold`, else `quality_threshold` (no initial
                      round)}
  \cgalParamNEnd
  \cgalParamNBegin{maximum_number_of_expansions}
    \cgalParamDescription{the step cap: the maximum number of cells added to a cavity after the
                          initial region before the region is given up}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{40 (the paper uses 10): with the growth of regions that are star-shaped but
                      not better, a larger cap repairs more cells, and on meshes full of slivers it is
                      also faster, fewer regions being given up and tried again. On TetGen meshes,
                      a cap of 20 left one cell below 15 degrees on the elephant and the fandisk,
                      40 leaves none. Where the boundary triangles bound the quality of most
                      ill-shaped cells, their regions grow to the cap before they are given up,
                      and a lower cap is faster for about the same result}
  \cgalParamNEnd
  \cgalParamNBegin{initial_region}
    \cgalParamDescription{the initial region around an ill-shaped cell}
    \cgalParamType{`CGAL::Mesh_backtracking::Initial_region`}
    \cgalParamDefault{`Initial_region::FACET_NEIGHBORS`: smaller cavities give stars of lower
                      valence, hence better cells; `FACET_AND_EDGE_NEIGHBORS` is the paper's}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_placement}
    \cgalParamDescription{where the new vertex goes inside the star-shaped cavity}
    \cgalParamType{`CGAL::Mesh_backtracking::Vertex_placement`}
    \cgalParamDefault{`Vertex_placement::OPTIMIZED`; `CENTROID` is the paper's}
  \cgalParamNEnd
  \cgalParamNBegin{do_remesh_from_boundary_vertex}
    \cgalParamDescription{also try to re-mesh each star-shaped cavity from one of its boundary
                          vertices (no new vertex), keeping the better star}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{do_expand_when_not_better}
    \cgalParamDescription{when a star-shaped cavity gives no better star, keep growing it (within
                          the step cap) behind the facet of its worst new cell instead of giving up}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{do_retry_other_initial_regions}
    \cgalParamDescription{when the region grown from `initial_region` is refused, grow the same ill-shaped
                          cell again from each of the two other initial regions (nothing is modified
                          before a region is accepted) and keep the first one accepted}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{do_relocate_vertices}
    \cgalParamDescription{before growing a region around an ill-shaped cell, try to relocate each
                          of its vertices: the region is then the star of the vertex, re-meshed from a
                          point searched from the vertex's own place (or from one of the star's
                          boundary vertices, which collapses an edge). The first relocation accepted
                          is kept. A relocation keeps the number of cells (or lowers it), where a new
                          vertex adds cells. Vertices on a constrained facet, edge or vertex, or on the
                          boundary of a subdomain, are never moved}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{do_remove_edges}
    \cgalParamDescription{before anything else, try to remove each edge of an ill-shaped cell: the
                          ring of cells around the edge (at most 10, all in the cell's subdomain, the
                          edge and the facets between them not constrained) is replaced by the best
                          triangulation of the polygon of its vertices, two cells on each triangle
                          (Klincsek's dynamic programming, which maximizes the worst new cell; every
                          new cell positively oriented with exact predicates, the faces checked to
                          pair up). The best removal among the six edges is kept when it passes the
                          same acceptance as a region. No vertex is added or moved, and the cells
                          are fewer (a ring of n cells becomes 2n - 4): on Mesh_3 output, half the
                          time of the run without it for the same worst cell and about as many
                          cells; on TetGen meshes, 1% to 6% fewer cells. A removal that lifts
                          every new cell to the threshold is kept at once; a lesser one only when
                          the relocations and the regions that follow are refused}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true` (`false` in `parameters::paper_settings()`)}
  \cgalParamNEnd
  \cgalParamNBegin{do_remove_faces}
    \cgalParamDescription{with the edge removals, also try the multi-face removal through each
                          facet of an ill-shaped cell, the inverse of an edge removal: with a and b
                          the two vertices opposite the facet, the faces sandwiched between them
                          (each the facet of a cell with a and of a cell with b, all changeable, in
                          the cell's subdomain, the facets and inner edges not constrained, at most
                          8, found from the facet through their edges) whose polygon gives the best
                          worst cell are replaced, with their 2k cells, by the k + 2 cells around
                          the new edge ab (dynamic programming on the tree of the faces found; the
                          2-3 flip is the case of one face). The new cells are checked as for an
                          edge removal, and the best removal of either kind is kept. No vertex is
                          added or moved and the cells are fewer}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true` (`false` in `parameters::paper_settings()`)}
  \cgalParamNEnd
  \cgalParamNBegin{do_remove_vertices}
    \cgalParamDescription{after the passes, try to remove each vertex of the cells the run created
                          whose star is made of changeable cells of one subdomain with no
                          constrained facet, edge or vertex inside it (interior vertices: never a
                          vertex of the boundary, of an interface or of a feature): the star is
                          re-meshed from one of the vertices of its boundary (the collapse of an
                          edge), kept only under the acceptance of a region, every new cell better
                          than the worst cell of the star and no more cells below any threshold of
                          the run. The vertices are tried in the lexicographic order of their
                          points, then those of the cells of each removal. The worst cell is never
                          worse and the cells are fewer: 4% to 11% on Mesh_3 output, 1.7% to 6% on
                          TetGen meshes. Not for triangles (ignored there)}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true` (`false` in `parameters::paper_settings()`)}
  \cgalParamNEnd
  \cgalParamNBegin{do_reuse_refusals}
    \cgalParamDescription{in the sequential mode, an ill-shaped cell whose last region was refused
                          and whose neighbourhood has not changed since (no cell that the refused
                          growth read, nor a neighbour of one, was deleted, and the thresholds are the
                          same) gets that refusal again without a new growth: the decision is a
                          function of these cells alone, so the mesh and the statistics are those of
                          growing it again (`false`), only faster (the statistics count the reuses)}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{boundary_mode}
    \cgalParamDescription{how much of the boundary may change. `Boundary_mode::KEEP`: nothing, the
                          facets, edges and vertices of the boundary, of the interfaces and of the
                          features stay with their points. `Boundary_mode::TOLERANCE`: they stay as
                          facets, edges and vertices (every cell keeps its subdomain, every facet
                          its surface patch), and a vertex of a surface patch (of dimension 2 in a
                          C3T3; in a `Triangulation_3`, one not constrained by
                          `vertex_is_constrained_map`, on no constrained edge and whose
                          constrained facets have one patch: the same subdomains on their two
                          sides and the same surface patch index, when the cells carry one) may
                          move on its patch of the input boundary (the boundary facets before the
                          run). A move is tried for each vertex of an ill-shaped cell when every
                          other way to re-mesh around the cell is refused: a compass search in
                          the plane of the vertex's facets, each candidate projected to the
                          closest point of the input patch, kept under the acceptance of a region
                          (every cell of the domain around the vertex better than the worst of
                          them, no more of them below any threshold of the run), with every cell
                          around it, inside and outside the domain, positively oriented (exact
                          predicates), a convex hull kept convex, and the point, the centroid and
                          the edge midpoints of each of its facets within `boundary_tolerance` of
                          the input patch. The volumes of the subdomains change (by at most the
                          tolerance times their boundary's area). Raised to 0.5
                          (`final_quality_threshold(0.5)`), with a tolerance of 1e-3, Mesh_3's
                          pinion and elephant reach a smallest dihedral angle of 32 and 34 degrees
                          and a radius ratio of 0.46 and 0.48, which the kept boundary does not
                          allow (25 degrees). Vertices on features do not move. Tetrahedra only}
    \cgalParamType{`CGAL::Mesh_backtracking::Boundary_mode`}
    \cgalParamDefault{`Boundary_mode::KEEP`}
  \cgalParamNEnd
  \cgalParamNBegin{boundary_tolerance}
    \cgalParamDescription{with `Boundary_mode::TOLERANCE`: the largest distance from a point of a
                          moved facet (its vertex, edge midpoints and centroid) to the input patch,
                          as a fraction of the diagonal of the bounding box of the boundary}
    \cgalParamType{`double`, in (0, 1)}
    \cgalParamDefault{`1e-3`}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the maximum number of passes at each threshold (see
                          `final_quality_threshold`); after the first, every cell still ill-shaped is
                          queued again, as long as the previous pass changed something}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{2 (the paper makes one)}
  \cgalParamNEnd
  \cgalParamNBegin{do_requeue_new_elements}
    \cgalParamDescription{queue again, within the same pass, the new cells that are still ill-shaped}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true` (the paper examines each ill-shaped cell of the original mesh once)}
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
                   `CGAL::Mesh_backtracking::Remaining_ill_shaped_element<H>`, with `H` the `Cell_handle` of the triangulation}
    \cgalParamDefault{none (nothing written, and no reason kept)}
  \cgalParamNEnd
  \cgalParamNBegin{verbose}
    \cgalParamDescription{print progress and statistics to `std::cerr`}
    \cgalParamType{`bool`}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{cell_is_selected_map}
    \cgalParamDescription{the cells that may be changed (others are constraints)}
    \cgalParamType{a model of `ReadablePropertyMap` with `Cell_handle` as key and `bool` as value}
    \cgalParamDefault{every cell of the domain}
  \cgalParamNEnd
  \cgalParamNBegin{facet_is_constrained_map}
    \cgalParamDescription{(`Triangulation_3` only) additional constrained facets, read once before the run}
    \cgalParamType{a model of `ReadablePropertyMap` with `Facet` as key and `bool` as value}
    \cgalParamDefault{none besides the facets between subdomains and on the hull}
  \cgalParamNEnd
  \cgalParamNBegin{edge_is_constrained_map}
    \cgalParamDescription{(`Triangulation_3` only) constrained edges, never made interior to a cavity}
    \cgalParamType{a model of `ReadablePropertyMap` with `std::pair<Vertex_handle, Vertex_handle>` as key and `bool` as value}
    \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_is_constrained_map}
    \cgalParamDescription{(`Triangulation_3` only) vertices that must not be removed (nor moved,
                          with `Boundary_mode::TOLERANCE`)}
    \cgalParamType{a model of `ReadablePropertyMap` with `Vertex_handle` as key and `bool` as value}
    \cgalParamDefault{none}
  \cgalParamNEnd
\cgalNamedParamsEnd

\return `CGAL::BOUND_REACHED` if no cell is left below the threshold;
        `CGAL::TIME_LIMIT_REACHED` if the time limit was reached or the visitor stopped the run;
        `CGAL::MAX_ITERATION_NUMBER_REACHED` if ill-shaped cells are left after `number_of_iterations`
        (greater than 1) passes; `CGAL::CANT_IMPROVE_ANYMORE` if ill-shaped cells are left and a
        pass could not change any more of them.

\throws CGAL::Mesh_backtracking::Non_finite_quality_error if the quality measure returns a value
        that is not finite (a NaN or an infinity) for some cell or candidate cell; the mesh is then
        valid and holds the regions accepted before.

\sa `CGAL::perturb_mesh_3()`, `CGAL::exude_mesh_3()`, `CGAL::odt_optimize_mesh_3()`,
    `CGAL::Mesh_backtracking::copy_c3t3()`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Mesh,
          class NamedParameters = Mesh_backtracking::parameters::Default_named_parameters>
std::enable_if_t<(Mesh_backtracking::internal::Is_c3t3<Mesh>::value ||
                  Mesh_backtracking::internal::Is_triangulation_3<Mesh>::value) &&
                   Mesh_backtracking::internal::Is_named_parameters<NamedParameters>::value,
                 Mesh_optimization_return_code>
backtrack_optimize_mesh_3(Mesh& mesh,
                          const NamedParameters& np = Mesh_backtracking::parameters::default_values())
{
  if constexpr(Mesh_backtracking::internal::Is_c3t3<Mesh>::value)
    return Mesh_backtracking::internal::backtrack_c3t3<ConcurrencyTag>(mesh, np);
  else
    return Mesh_backtracking::internal::backtrack_triangulation_3<ConcurrencyTag>(mesh, np);
}

/*!
\ingroup PkgMeshBacktrackingRef

The same as `backtrack_optimize_mesh_3(c3t3, np)`, with the signature of `CGAL::perturb_mesh_3()`
and `CGAL::exude_mesh_3()`. The domain is not needed by the procedure (constraints are read from
the complex); it is accepted so that the optimizers can be swapped in a pipeline.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class C3T3, class MeshDomain,
          class NamedParameters = Mesh_backtracking::parameters::Default_named_parameters>
std::enable_if_t<Mesh_backtracking::internal::Is_c3t3<C3T3>::value &&
                   !Mesh_backtracking::internal::Is_named_parameters<MeshDomain>::value,
                 Mesh_optimization_return_code>
backtrack_optimize_mesh_3(C3T3& c3t3, const MeshDomain& /*domain*/,
                          const NamedParameters& np = Mesh_backtracking::parameters::default_values())
{
  return Mesh_backtracking::internal::backtrack_c3t3<ConcurrencyTag>(c3t3, np);
}

} // namespace CGAL

#endif // CGAL_BACKTRACK_OPTIMIZE_MESH_3_H
