/*!
\ingroup PkgMeshBacktrackingConcepts
\cgalConcept

The concept `TriangleQualityMeasure` describes the shape quality measure of triangles used by
`CGAL::backtrack_optimize_mesh_2()` and `CGAL::backtrack_optimize_surface_mesh()` (named parameter
`quality_measure`): it is called on the three points of a triangle and returns a number, larger
being better. The optimizers use it as `backtrack_optimize_mesh_3()` uses a
`TetrahedronQualityMeasure_3`: to find the ill-shaped triangles (below `quality_threshold`), to
order them (worst first) and to accept a re-meshed region (every new triangle strictly better than
the worst one it replaces, and no more new triangles than old ones below the threshold). The
validity of the mesh never depends on the measure: orientations are decided with exact predicates.

The points are 2D points (`Point_2`) for `backtrack_optimize_mesh_2()`, given counter-clockwise,
and 3D points (`Point_3`) for `backtrack_optimize_surface_mesh()`, given in the order of the face's
halfedges. A measure usable by both is a template on the point type, as the measures of the package
are.

Requirements beyond the operations below: the measure is `CopyConstructible`; it returns a finite
value for any three points, including degenerate triangles and, in 2D, clockwise ones (for which a
value no larger than 0 is recommended; the optimizers throw
`CGAL::Mesh_backtracking::Non_finite_quality_error` on a value that is not finite); the same three
points in a cyclic permutation give the same value.

\cgalHasModel `CGAL::Mesh_backtracking::Triangle_radius_ratio` (the default)
\cgalHasModel `CGAL::Mesh_backtracking::Triangle_minimum_angle`
\cgalHasModel `CGAL::Mesh_backtracking::Triangle_mean_ratio`

\sa `TetrahedronQualityMeasure_3`
*/
class TriangleQualityMeasure
{
public:
  /// \name Operations
  /// @{

  /*!
  returns the quality of the triangle `(p, q, r)`, larger being better. `Point` is the point type
  of the mesh (2D or 3D); the measure may be a template on it.
  */
  double operator()(const Point& p, const Point& q, const Point& r) const;

  /// @}

  /// \name Optional
  /// @{

  /*!
  the threshold used when the named parameter `quality_threshold` is not given. Without this
  static member function, the threshold of the triangle optimizers defaults to
  `CGAL::Mesh_backtracking::default_triangle_quality_threshold()`.
  */
  static double default_threshold();

  /// @}
};
