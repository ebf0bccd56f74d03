# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input to the Python module: a clear TypeError or ValueError, never a crash, and the module
still works afterwards: test_bad_input.py"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import check, expect_error  # noqa: E402

import mesh_backtracking as mb  # noqa: E402
from mesh_backtracking import _core  # noqa: E402

# Two positively oriented tetrahedra sharing the facet (0, 1, 2).
P = np.array([[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.], [0.3, 0.3, -1.]])
C = np.array([[0, 1, 2, 3], [0, 2, 1, 4]])
# A flat tetrahedron (four coplanar points) and an inverted one.
FLAT_P = np.array([[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [1., 1., 0.]])
INVERTED = np.array([[0, 2, 1, 3], [0, 1, 2, 4]])
# 2D: two triangles.
P2 = np.array([[0., 0.], [1., 0.], [0., 1.], [1., 1.]])
T2 = np.array([[0, 1, 2], [1, 3, 2]])


def main():
    E = expect_error
    opt, tri, rep = mb.optimize_tetrahedra, mb.optimize_triangles, mb.quality_report
    r = opt(P, C)
    check(len(r["cells"]) == 2, "a valid call works")

    # Shapes and dtypes.
    E(ValueError, ["points", "shape"], opt, P[:, :2], C)
    E(ValueError, ["points", "shape"], opt, P.ravel(), C)
    E(ValueError, ["cells", "shape"], opt, P, C[:, :3])
    E(TypeError, ["cells", "integers", "float64"], opt, P, C.astype(float))
    E(TypeError, ["points", "real numbers"], opt, P.astype(str), C)
    E(TypeError, ["points"], opt, [[0, 0, "a"]] * 4, [[0, 1, 2, 3]])
    E(ValueError, ["cell_references", "shape"], opt, P, C, [1, 2, 3])
    E(TypeError, ["cell_references", "integers"], opt, P, C, [1.5, 2.])
    E(ValueError, ["triangle_references", "without boundary_triangles"], opt, P, C, None, None, [1])
    E(ValueError, ["boundary_triangles", "shape"], opt, P, C, None, [[0, 1, 2, 3]])
    E(ValueError, ["cell_references", "32-bit"], opt, P, C, [1, 2 ** 40])
    # Indices and coordinates.
    E(ValueError, ["cells[1]", "out of range"], opt, P, [[0, 1, 2, 3], [0, 2, 1, 5]])
    E(ValueError, ["cells[0]", "out of range"], opt, P, [[-1, 1, 2, 3]])
    E(ValueError, ["boundary_triangles[0]", "out of range"], opt, P, C, None, [[0, 1, 9]])
    E(ValueError, ["repeats"], opt, P, [[0, 1, 1, 3]])
    for bad in (np.nan, np.inf):
        Q = P.copy()
        Q[3, 2] = bad
        E(ValueError, ["points[3]", "non-finite"], opt, Q, C)
        E(ValueError, ["points[3]", "non-finite"], rep, Q, C)
        E(ValueError, ["points[3]", "non-finite"], tri, Q, [[0, 1, 3]])
    # Invalid meshes (the library's checks, as ValueError).
    E(ValueError, ["invalid mesh", "flat"], opt, FLAT_P, [[0, 1, 2, 3]])
    E(ValueError, ["invalid mesh", "reorient=True"], opt, P, INVERTED)
    r = opt(P, INVERTED, reorient=True)
    check(r["number_of_reoriented_cells"] == 2, "reorient=True reorients the inverted cells")
    E(ValueError, ["invalid mesh"], opt, P, [[0, 1, 2, 3], [0, 1, 2, 3]])
    E(ValueError, ["invalid mesh"], opt, np.vstack([P, P[:1]]), [[0, 1, 2, 3], [5, 2, 1, 4]])
    E(ValueError, ["invalid mesh"], opt, P, C, None, [[1, 3, 4]])
    E(ValueError, ["invalid mesh", "no tetrahedra"], opt, P, np.zeros((0, 4), dtype=np.int64))
    # Options.
    E(TypeError, ["unknown option", "'treshold'"], opt, P, C, treshold=0.3)
    E(ValueError, ["measure", "'radius_ratio'"], tri, P2, T2, measure="gamma")
    E(ValueError, ["measure", "'dihedral_alpha'"], opt, P, C, measure="nonsense")
    E(ValueError, ["quality_threshold", ">= 0"], opt, P, C, quality_threshold=-1)
    E(ValueError, ["quality_threshold", ">= 0"], opt, P, C, quality_threshold=float("nan"))
    E(TypeError, ["quality_threshold", "number"], opt, P, C, quality_threshold="0.3")
    E(ValueError, ["final_quality_threshold", "below"], opt, P, C, quality_threshold=0.3, final_quality_threshold=0.2)
    E(ValueError, ["number_of_iterations", ">= 1"], opt, P, C, number_of_iterations=0)
    E(TypeError, ["maximum_number_of_expansions", "integer"], opt, P, C, maximum_number_of_expansions=2.5)
    E(TypeError, ["do_relocate_vertices", "True or False"], opt, P, C, do_relocate_vertices=1)
    E(ValueError, ["vertex_placement", "'centroid'"], opt, P, C, vertex_placement="center")
    E(ValueError, ["initial_region", "'element_only'"], tri, P2, T2, initial_region="cell")
    # Triangles.
    E(ValueError, ["points", "shape"], tri, np.zeros((4, 4)), T2)
    E(ValueError, ["triangles[1]", "out of range"], tri, P2, [[0, 1, 2], [1, 4, 2]])
    E(ValueError, ["no triangle"], tri, P2, np.zeros((0, 3), dtype=np.int64))
    E(ValueError, ["repeats triangles[0]"], tri, P2, [[0, 1, 2], [2, 1, 0]])
    E(ValueError, ["same point"], tri, np.vstack([P2, P2[:1]]), [[0, 1, 2], [1, 3, 2], [4, 1, 3]])
    E(ValueError, ["overlap"], tri, P2, [[0, 1, 2], [0, 1, 3]])
    E(ValueError, ["triangles[1]", "flat"], tri, [[0., 0.], [1., 0.], [2., 0.], [1., 1.]], [[0, 1, 3], [0, 1, 2]])
    E(ValueError, ["overlap"], tri, np.array([[0., 0.], [2., 0.], [0., 2.], [1., 1.], [2., 2.]]),
      [[0, 1, 2], [1, 4, 2]] + [[0, 1, 3]])
    E(ValueError, ["triangles["], tri, np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]]),
      [[0, 1, 2], [0, 1, 3], [0, 1, 4]])  # an edge in three triangles
    E(ValueError, ["triangles["], tri, np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]),
      [[0, 1, 2], [0, 1, 3]])  # inconsistent orientation
    E(ValueError, ["non-manifold"], tri, np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 1]]),
      [[0, 1, 2], [0, 3, 4]])  # two fans at vertex 0
    # Quality report.
    E(ValueError, ["cells", "shape"], rep, P, np.zeros((2, 5), dtype=np.int64))
    E(ValueError, ["tetrahedra need points of shape (n, 3)"], rep, P2, [[0, 1, 2, 3]])
    # The compiled functions called directly with wrong arrays.
    E(TypeError, [], _core.optimize_tetrahedra, P, C.astype(float), None, None, None, "dihedral_alpha", False, {})
    E(TypeError, [], _core.optimize_tetrahedra, P.astype(complex), C, None, None, None, "dihedral_alpha", False, {})
    E(ValueError, ["cells[1]", "out of range"], _core.optimize_tetrahedra, P, np.array([[0, 1, 2, 3], [0, 1, 2, 7]]),
      None, None, None, "dihedral_alpha", False, {})
    E(ValueError, ["points", "shape"], _core.quality_report, np.zeros((3, 5)), np.zeros((1, 3), dtype=np.int64), None)
    E(ValueError, ["measure"], _core.optimize_tetrahedra, P, C, None, None, None, "nonsense", False, {})

    # Still working.
    r = opt(P, C, np.array([1, 2]))
    check(sorted(r["cell_references"].tolist()) == [1, 2] and len(r["boundary_triangles"]) == 7,
          "the module still works: 2 cells, 6 boundary triangles and the interface")
    q = rep(P2, T2)
    check(q["number_of_elements"] == 2 and q["number_of_inverted"] == 0, "quality_report of 2D triangles")
    return 0


if __name__ == "__main__":
    sys.exit(main())
