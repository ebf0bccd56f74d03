# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Mesh quality improvement by back-tracking (CGAL Mesh_backtracking), on numpy arrays.

    >>> import mesh_backtracking as mb
    >>> r = mb.optimize_tetrahedra(points, cells, cell_references)
    >>> r["points"], r["cells"], r["cell_references"], r["statistics"]

Functions:

- ``optimize_tetrahedra(points, cells, cell_references=None, boundary_triangles=None,
  triangle_references=None, **options)``: ``CGAL::backtrack_optimize_mesh_3()`` on a tetrahedral
  mesh. The boundary, the facets between different cell references, the listed
  ``boundary_triangles`` of non-zero reference are kept exactly.
- ``optimize_triangles(points, triangles, triangle_references=None, **options)``: 2D meshes
  (points of shape (n, 2), ``CGAL::backtrack_optimize_mesh_2()``) and triangle surfaces (points
  of shape (n, 3), ``CGAL::backtrack_optimize_surface_mesh()``). The border and the edges between
  different triangle references are kept exactly.
- ``quality_report(points, cells, cell_references=None)``: the quality report of tetrahedra
  (cells of shape (m, 4)) or triangles (shape (m, 3)).

Points are converted to float64, indices (0-based) must be integers. The results are dicts of
numpy arrays: the input points still used, in their order, then the new points; the elements with
their references; ``statistics`` (the library's ``Backtracking_statistics``) and ``result`` (the
``CGAL::Mesh_optimization_return_code``). Bad input raises ``TypeError`` (dtypes, unknown
options) or ``ValueError`` (shapes, indices, non-finite coordinates, flat, inverted, overlapping
or non-manifold elements), never leaves the interpreter in a bad state. The runs release the GIL;
Ctrl-C stops them (within 0.1 s) with ``KeyboardInterrupt`` and no result.

Options, under the library's names (``None`` or absent: the library's default):
``measure`` (tetrahedra: ``"dihedral_alpha"``, the default, ``"gamma"``, the paper's, and, in the
default build, ``"alpha"``, ``"dihedral"``, ``"mean_ratio"``; see ``MEASURES``; triangles always use
the radius ratio),
``quality_threshold``, ``final_quality_threshold``, ``maximum_number_of_expansions``,
``number_of_iterations``, ``maximum_running_time`` (seconds, 0: none), ``vertex_placement``
(``"optimized"`` or ``"centroid"``), ``initial_region`` (``"element_only"``,
``"facet_neighbors"``, ``"facet_and_edge_neighbors"``), ``do_requeue_new_elements``,
``do_remesh_from_boundary_vertex``, ``do_expand_when_not_better``,
``do_retry_other_initial_regions``, ``do_relocate_vertices``; for tetrahedra also
``do_remove_edges``, ``do_remove_faces``, ``do_remove_vertices``, ``reorient`` (reorient inverted input cells instead of refusing them),
``target_minimum_dihedral_angle`` and ``target_maximum_dihedral_angle`` (degrees, either or both:
the measure becomes ``Dihedral_angle_range_3``, whose default threshold is met exactly by the cells
whose dihedral angles all lie between the targets; not with ``measure``), ``boundary_mode``
(``"keep"``, the default, or ``"tolerance"``: a vertex inside one surface patch may move on that
patch of the input boundary) and ``boundary_tolerance`` (with ``"tolerance"``, a fraction of the
diagonal of the boundary's bounding box in (0, 1), 1e-3 by default).
"""

import numbers as _numbers

import numpy as _np

from . import _core

__all__ = ["optimize_tetrahedra", "optimize_triangles", "quality_report", "MEASURES", "OPTIONS"]

#: The tetrahedron measures of ``optimize_tetrahedra(..., measure=...)``.
MEASURES = tuple(_core.measures)

_REAL = "real"
_COUNT = "count"
_POSITIVE_COUNT = "positive count"
_BOOL = "bool"

#: The options of the optimizers and what they take.
OPTIONS = {
    "quality_threshold": _REAL,
    "final_quality_threshold": _REAL,
    "maximum_running_time": _REAL,
    "maximum_number_of_expansions": _COUNT,
    "number_of_iterations": _POSITIVE_COUNT,
    "vertex_placement": ("optimized", "centroid"),
    "initial_region": ("element_only", "facet_neighbors", "facet_and_edge_neighbors"),
    "do_requeue_new_elements": _BOOL,
    "do_remesh_from_boundary_vertex": _BOOL,
    "do_expand_when_not_better": _BOOL,
    "do_retry_other_initial_regions": _BOOL,
    "do_relocate_vertices": _BOOL,
}
_TETRAHEDRA_OPTIONS = dict(OPTIONS, measure=MEASURES, do_remove_edges=_BOOL, do_remove_faces=_BOOL,
                           do_remove_vertices=_BOOL, reorient=_BOOL, target_minimum_dihedral_angle=_REAL,
                           target_maximum_dihedral_angle=_REAL, boundary_mode=("keep", "tolerance"),
                           boundary_tolerance=_REAL)
# The triangle measures: Triangle_radius_ratio (the default), Triangle_minimum_angle,
# Triangle_mean_ratio.
TRIANGLE_MEASURES = ("radius_ratio", "min_angle", "mean_ratio")
_TRIANGLE_OPTIONS = dict(OPTIONS, measure=TRIANGLE_MEASURES)


def _check_options(function, options, known):
    checked = {}
    for name, value in options.items():
        if name not in known:
            raise TypeError(
                "%s() got an unknown option %r (options: %s)" % (function, name, ", ".join(sorted(known))))
        kind = known[name]
        if value is None:
            continue
        if kind == _BOOL:
            if not isinstance(value, (bool, _np.bool_)):
                raise TypeError("%s: expected True or False, got %r" % (name, value))
            value = bool(value)
        elif kind == _REAL:
            if isinstance(value, (bool, _np.bool_)) or not isinstance(value, _numbers.Real):
                raise TypeError("%s: expected a number, got %r" % (name, value))
            value = float(value)
            if not _np.isfinite(value) or value < 0:
                raise ValueError("%s: expected a finite number >= 0, got %r" % (name, value))
        elif kind in (_COUNT, _POSITIVE_COUNT):
            if isinstance(value, (bool, _np.bool_)) or not isinstance(value, _numbers.Integral):
                raise TypeError("%s: expected an integer, got %r" % (name, value))
            value = int(value)
            if value < (1 if kind == _POSITIVE_COUNT else 0):
                raise ValueError("%s: expected an integer >= %d, got %d"
                                 % (name, 1 if kind == _POSITIVE_COUNT else 0, value))
        else:
            if value not in kind:
                raise ValueError("%s: expected one of %s, got %r" % (name, ", ".join(map(repr, kind)), value))
        checked[name] = value
    t, f = checked.get("quality_threshold"), checked.get("final_quality_threshold")
    if t is not None and f is not None and f < t:
        raise ValueError("final_quality_threshold (%g) must not be below quality_threshold (%g)" % (f, t))
    return checked


def _points(points, columns, name="points"):
    a = _np.asarray(points)
    if a.dtype == object or not (_np.issubdtype(a.dtype, _np.floating) or _np.issubdtype(a.dtype, _np.integer)):
        raise TypeError("%s: expected an array of real numbers, got dtype %s" % (name, a.dtype))
    if a.ndim != 2 or a.shape[1] not in columns:
        raise ValueError("%s: expected shape (n, %s), got %s" % (name, " or ".join(map(str, columns)), a.shape))
    a = _np.ascontiguousarray(a, dtype=_np.float64)
    if not _np.all(_np.isfinite(a)):
        bad = int(_np.argwhere(~_np.isfinite(a))[0][0])
        raise ValueError("%s[%d] has a non-finite coordinate (NaN or infinity)" % (name, bad))
    return a


def _indices(array, columns, name, number_of_points):
    a = _np.asarray(array)
    if a.size == 0 and a.ndim == 1:
        a = a.reshape(0, columns)
    if not _np.issubdtype(a.dtype, _np.integer):
        raise TypeError("%s: expected an array of integers (vertex indices), got dtype %s" % (name, a.dtype))
    if a.ndim != 2 or a.shape[1] != columns:
        raise ValueError("%s: expected shape (m, %d), got %s" % (name, columns, a.shape))
    if a.size and (a.min() < 0 or a.max() >= number_of_points):
        i = int(_np.argwhere((a < 0) | (a >= number_of_points))[0][0])
        raise ValueError("%s[%d] = %s: vertex index out of range [0, %d)" % (name, i, a[i].tolist(), number_of_points))
    return _np.ascontiguousarray(a, dtype=_np.int64)


def _references(array, name, count):
    if array is None:
        return None
    a = _np.asarray(array)
    if not _np.issubdtype(a.dtype, _np.integer):
        raise TypeError("%s: expected an array of integers, got dtype %s" % (name, a.dtype))
    if a.shape != (count,):
        raise ValueError("%s: expected shape (%d,), got %s" % (name, count, a.shape))
    return _np.ascontiguousarray(a, dtype=_np.int64)


def optimize_tetrahedra(points, cells, cell_references=None, boundary_triangles=None, triangle_references=None,
                        **options):
    """Improves a tetrahedral mesh with ``CGAL::backtrack_optimize_mesh_3()``.

    points: (n, 3) coordinates; cells: (m, 4) vertex indices, positively oriented (or
    ``reorient=True``); cell_references: (m,) integers (default: all 1), the facets between
    different references are kept; boundary_triangles, triangle_references: (k, 3) and (k,)
    triangles that are kept when their reference is not 0 (default: 1; the boundary is always
    kept). Returns a dict: points, cells, cell_references, boundary_triangles (the kept
    triangles: boundary, interfaces, listed triangles), triangle_references, statistics,
    result, number_of_reoriented_cells, number_of_unused_points.
    """
    options = _check_options("optimize_tetrahedra", options, _TETRAHEDRA_OPTIONS)
    targets = [k for k in ("target_minimum_dihedral_angle", "target_maximum_dihedral_angle") if k in options]
    if targets and "measure" in options:
        raise ValueError("%s selects the measure (the range of dihedral angles): do not give measure with it"
                         % " and ".join(targets))
    measure = options.pop("measure", "dihedral_alpha")
    reorient = options.pop("reorient", False)
    p = _points(points, (3,))
    c = _indices(cells, 4, "cells", len(p))
    r = _references(cell_references, "cell_references", len(c))
    t = tr = None
    if boundary_triangles is not None:
        t = _indices(boundary_triangles, 3, "boundary_triangles", len(p))
        tr = _references(triangle_references, "triangle_references", len(t))
    elif triangle_references is not None:
        raise ValueError("triangle_references given without boundary_triangles")
    return _core.optimize_tetrahedra(p, c, r, t, tr, measure, reorient, options)


def optimize_triangles(points, triangles, triangle_references=None, **options):
    """Improves a triangle mesh: 2D (points of shape (n, 2)) with ``CGAL::backtrack_optimize_mesh_2()``,
    a surface (shape (n, 3)) with ``CGAL::backtrack_optimize_surface_mesh()``.

    triangles: (m, 3) vertex indices (2D: any orientation, the result is counter-clockwise;
    surfaces: consistently oriented, manifold); triangle_references: (m,) integers (default: all
    1), the edges between different references are kept, as is the border. The option measure is
    "radius_ratio" (the default), "min_angle" or "mean_ratio" (TRIANGLE_MEASURES). Returns a dict:
    points, triangles, triangle_references, statistics, result.
    """
    options = _check_options("optimize_triangles", options, _TRIANGLE_OPTIONS)
    measure = options.pop("measure", "radius_ratio")
    p = _points(points, (2, 3))
    t = _indices(triangles, 3, "triangles", len(p))
    if len(t) == 0:
        raise ValueError("triangles: no triangle")
    r = _references(triangle_references, "triangle_references", len(t))
    return _core.optimize_triangles(p, t, r, measure, options)


def quality_report(points, cells, cell_references=None):
    """The quality report (``CGAL::Mesh_backtracking::Quality_report``) of tetrahedra (cells of
    shape (m, 4), points (n, 3)) or triangles (cells (m, 3), points (n, 2) or (n, 3)), as a dict:
    number_of_elements, measures ({name: {min, avg, max}}), min_angle, max_angle (degrees),
    number_of_inverted, number_of_flat, radius_ratio_below, min_angle_below ({threshold: count}),
    radius_ratio_histogram (10 bins), volume_per_reference (tetrahedra) or area_per_reference
    (triangles: the whole area under reference 1; their cell_references are only checked).
    """
    p = _points(points, (2, 3))
    a = _np.asarray(cells)
    columns = a.shape[1] if a.ndim == 2 and a.shape[1] in (3, 4) else 4
    c = _indices(cells, columns, "cells", len(p))
    if columns == 4 and p.shape[1] != 3:
        raise ValueError("points: tetrahedra need points of shape (n, 3)")
    r = _references(cell_references, "cell_references", len(c))
    return _core.quality_report(p, c, r)
