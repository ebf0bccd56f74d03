/*!
\ingroup PkgMeshBacktrackingConcepts
\cgalConcept

The concept `BacktrackingVisitor` describes the visitor of the back-tracking optimizers
(`CGAL::backtrack_optimize_mesh_3()`, `CGAL::backtrack_optimize_mesh_2()`,
`CGAL::backtrack_optimize_surface_mesh()`, named parameter `visitor`). The optimizer tells it of
every region it grows around an ill-shaped element, of the fate of the region (re-meshed or left
as it was, and why) and of the end of every pass. Each function returns `true` to go on and
`false` to stop the run: the optimizer then returns `CGAL::TIME_LIMIT_REACHED` at once, leaving a
valid mesh in which every region already re-meshed is kept and nothing else is changed.

The optimizer copies the visitor it is given; to keep the visitor's state (counts, progress)
after the run, pass it through `std::ref`: `visitor(std::ref(v))`.

The calls come in this order: for each region, `region_attempted()`, then either
`region_accepted()` or `region_refused()`; after each pass, `pass_done()`. When
`region_attempted()` returns `false`, the region is not grown and no other function is called.
The functions are called between the optimizer's operations, never during one: the mesh is valid
whenever a function is called, but the visitor must not modify it.

\cgalHasModel `CGAL::Mesh_backtracking::Default_visitor`

\sa `CGAL::Mesh_backtracking::Region_info`, `CGAL::Mesh_backtracking::Refusal_reason`,
    `CGAL::Mesh_backtracking::Backtracking_statistics`
*/
class BacktrackingVisitor
{
public:
  /// \name Operations
  /// @{

  /*!
  called before a region is grown around an ill-shaped element; `info.seed_quality` and
  `info.pass` are set, the other fields are not yet meaningful. Returns `false` to stop the run
  before this region.
  */
  bool region_attempted(const CGAL::Mesh_backtracking::Region_info& info);

  /*!
  called after a region was re-meshed; `info` describes the region: its size (the number of
  elements removed), the number of expansions, the worst quality of the removed and of the new
  elements.
  */
  bool region_accepted(const CGAL::Mesh_backtracking::Region_info& info);

  /*!
  called after a region was left as it was, for the reason `reason`; `info` describes the region
  as it was when the optimizer gave it up.
  */
  bool region_refused(const CGAL::Mesh_backtracking::Region_info& info,
                      CGAL::Mesh_backtracking::Refusal_reason reason);

  /*!
  called after each pass over the queue of ill-shaped elements, with the index of the pass (0 for
  the first) and the number of regions re-meshed in it.
  */
  bool pass_done(std::size_t pass, std::size_t number_of_regions_remeshed);

  /// @}
};
