/*!
\ingroup PkgMeshBacktrackingConcepts
\cgalConcept

The concept `TetrahedronQualityMeasure_3` describes the shape quality measure of tetrahedra used by
`CGAL::backtrack_optimize_mesh_3()` (named parameter `quality_measure`). It is called on the four
points of a tetrahedron and returns a number, larger being better.

The optimizer uses the measure for everything it decides: a cell is ill-shaped when its quality is
below the threshold (named parameter `quality_threshold`); ill-shaped cells are examined from the
worst; a re-meshed region is accepted only if every new cell has a quality strictly greater than
the worst quality of the cells it replaces, and if no more of the new cells than of the old ones are
below the threshold (below each threshold of the run, with `final_quality_threshold`); the new vertex of a cavity is placed to maximize the worst quality of its star
(`CGAL::Mesh_backtracking::Vertex_placement::OPTIMIZED`). The validity of the mesh never depends on
the measure: orientations are decided with the exact predicates of the triangulation's traits.

Requirements beyond the operations below:
- the measure is `CopyConstructible` (the optimizer keeps a copy), and its call operator has no
  side effect on the result of later calls;
- it returns a finite value (never a NaN or an infinity) for any four points, including flat and
  negatively oriented tetrahedra, on which the optimizer evaluates candidate positions of a new
  vertex. Returning a value no larger than 0 for them, as the measures of the package do, keeps
  them from ever looking better than a valid cell. The optimizer checks every value it computes
  and throws `CGAL::Mesh_backtracking::Non_finite_quality_error` on one that is not finite;
- it depends on the tetrahedron only, not on the order of its vertices: the same four points in
  any even permutation should give the same value, as for the measures of the package. (The
  optimizer itself always passes the points of a tetrahedron in one canonical order, sorted
  lexicographically up to an even permutation, so that a cell and a candidate star are compared
  without rounding noise; quality reports and user code pass them in the order of the cell.)

The measure does not need to be scale invariant, but a threshold is easier to choose for one that
is (1 for the regular tetrahedron, as for every measure of the package).

\cgalHasModel `CGAL::Mesh_backtracking::Dihedral_and_radius_ratio_3` (the default)
\cgalHasModel `CGAL::Mesh_backtracking::Normalized_gamma_3` (the paper's)
\cgalHasModel `CGAL::Mesh_backtracking::Radius_ratio_3`
\cgalHasModel `CGAL::Mesh_backtracking::Minimum_dihedral_angle_3`
\cgalHasModel `CGAL::Mesh_backtracking::Mean_ratio_3`

\sa `TriangleQualityMeasure`
\sa \ref MeshBacktracking_custom_measure "A user-written measure" (user manual)
*/
class TetrahedronQualityMeasure_3
{
public:
  /// \name Operations
  /// @{

  /*!
  returns the quality of the tetrahedron `(p, q, r, s)`, larger being better. `Point_3` is the
  point type of the traits of the triangulation (`Geom_traits::Point_3`: a bare point, even for
  the weighted points of a Mesh_3 triangulation); the tetrahedra of the mesh are passed positively
  oriented in CGAL's sense (`CGAL::orientation(p, q, r, s) == CGAL::POSITIVE`). The measure may be
  a template on `Point_3`.
  */
  double operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const;

  /// @}

  /// \name Optional
  /// @{

  /*!
  the threshold used when the named parameter `quality_threshold` is not given. Without this
  static member function, the threshold defaults to 0.1.
  */
  static double default_threshold();

  /// @}
};
