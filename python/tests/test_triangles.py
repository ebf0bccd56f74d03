# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""optimize_triangles() in 2D (a jittered grid with a hole and two references) and on CGAL's
surfaces: test_triangles.py SURFACE.off [SURFACE.off ...]
The worst radius ratio is not worse, the 2D triangles are counter-clockwise, the area of each
reference, the border and the edges between references are kept exactly."""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import border_edges, check, signed_areas, worst  # noqa: E402

import mesh_backtracking as mb  # noqa: E402


def grid_2d(n=24, seed=1):
    """A square grid with a square hole, its vertices moved towards a neighbour (needles and caps),
    the left and right halves with references 1 and 2."""
    rng = np.random.default_rng(seed)
    h = 1. / n
    x, y = np.meshgrid(np.arange(n + 1) * h, np.arange(n + 1) * h, indexing="ij")
    points = np.column_stack([x.ravel(), y.ravel()])
    idx = lambda i, j: i * (n + 1) + j  # noqa: E731
    tris = []
    for i in range(n):
        for j in range(n):
            if n // 3 <= i < 2 * n // 3 and n // 3 <= j < 2 * n // 3 and not (i == n // 2 or i == n // 2 - 1):
                continue  # the hole (split in two by a column of squares)
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            tris += [(a, b, c), (a, c, d)] if (i + j) % 2 == 0 else [(a, b, d), (b, c, d)]
    tris = np.array(tris, dtype=np.int64)
    # Move interior vertices (not on the border, the hole or the interface x = 1/2) as far as the
    # triangles stay counter-clockwise and not too flat.
    on_border = set(border_edges_vertices(tris))
    fixed = {v for v in range(len(points)) if abs(points[v, 0] - 0.5) < 1e-12} | on_border
    for v in rng.permutation(len(points)):
        if v in fixed:
            continue
        for _ in range(5):
            old = points[v].copy()
            points[v] = old + rng.uniform(-0.48, 0.48, 2) * h
            around = tris[np.any(tris == v, axis=1)]
            if np.all(signed_areas(points, around) > 1e-4 * h * h):
                break
            points[v] = old
    refs = np.where(points[tris].mean(axis=1)[:, 0] < 0.5, 1, 2).astype(np.int64)
    return points, tris, refs


def border_edges_vertices(tris):
    count = {}
    for t in tris:
        for k in range(3):
            e = tuple(sorted((t[k], t[(k + 1) % 3])))
            count[e] = count.get(e, 0) + 1
    return [v for e, c in count.items() if c == 1 for v in e]


def test_2d():
    points, tris, refs = grid_2d()
    # Half of the triangles clockwise: accepted, the result is counter-clockwise.
    tris_mixed = tris.copy()
    tris_mixed[::2] = tris_mixed[::2][:, [0, 2, 1]]
    before = mb.quality_report(points, tris, refs)
    r = mb.optimize_triangles(points, tris_mixed, refs)
    after = mb.quality_report(r["points"], r["triangles"])
    print("2D: %d -> %d triangles, worst radius ratio %.4f -> %.4f, min angle %.2f -> %.2f deg, %s"
          % (len(tris), len(r["triangles"]), worst(before, ["radius_ratio"]), worst(after, ["radius_ratio"]),
             before["min_angle"], after["min_angle"], r["result"]))
    check(r["points"].shape[1] == 2 and r["triangles"].shape[1] == 3, "2D: points (n, 2), triangles (m, 3)")
    check(worst(after, ["radius_ratio"]) >= worst(before, ["radius_ratio"]), "2D: the worst radius ratio is not worse")
    check(r["statistics"]["number_of_regions_remeshed"] > 0, "2D: something was re-meshed")
    a = signed_areas(r["points"], r["triangles"])
    check(np.all(a > 0), "2D: every triangle counter-clockwise")
    for ref in (1, 2):
        a0 = signed_areas(points, tris[refs == ref]).sum()
        a1 = a[r["triangle_references"] == ref].sum()
        check(abs(a1 - a0) <= 1e-12 * len(tris), "2D: area of reference %d kept (%.15g, %.15g)" % (ref, a0, a1))
    e0 = border_edges(points, tris, refs)
    e1 = border_edges(r["points"], r["triangles"], r["triangle_references"])
    check(e0 == e1, "2D: the border, the hole and the interface kept (%d edges)" % len(e0))


def test_surface(path):
    import meshio
    name = os.path.basename(path)
    m = meshio.read(path)
    points = np.asarray(m.points, dtype=np.float64)
    tris = m.get_cells_type("triangle").astype(np.int64)
    refs = np.where(points[tris].mean(axis=1)[:, 2] < np.median(points[:, 2]), 4, 5).astype(np.int64)
    before = mb.quality_report(points, tris)
    r = mb.optimize_triangles(points, tris, refs)
    after = mb.quality_report(r["points"], r["triangles"])
    print("%s: %d -> %d triangles, worst radius ratio %.4f -> %.4f, min angle %.2f -> %.2f deg, %s"
          % (name, len(tris), len(r["triangles"]), worst(before, ["radius_ratio"]), worst(after, ["radius_ratio"]),
             before["min_angle"], after["min_angle"], r["result"]))
    check(r["points"].shape[1] == 3, name + ": points (n, 3)")
    check(worst(after, ["radius_ratio"]) >= worst(before, ["radius_ratio"]), name + ": the worst radius ratio is not worse")
    check(set(np.unique(r["triangle_references"])) <= {4, 5}, name + ": the references are the input's")
    e0 = border_edges(points, tris, refs)
    e1 = border_edges(r["points"], r["triangles"], r["triangle_references"])
    check(e0 == e1, "%s: the border and the edges between references kept (%d edges)" % (name, len(e0)))
    a0, a1 = before["area_per_reference"][1], after["area_per_reference"][1]
    check(abs(a1 - a0) <= 0.02 * a0, "%s: area within 2%% (%.6g, %.6g)" % (name, a0, a1))


def test_measures():
    # Each triangle measure drives the optimizer: its own worst value is not worse, in 2D and on a
    # surface; an unknown measure is refused.
    points, tris, refs = grid_2d()
    report_name = {"radius_ratio": "radius_ratio", "min_angle": "minimum_angle", "mean_ratio": "mean_ratio"}
    for measure in mb.TRIANGLE_MEASURES:
        before = mb.quality_report(points, tris)
        r = mb.optimize_triangles(points, tris, refs, measure=measure)
        after = mb.quality_report(r["points"], r["triangles"])
        name = report_name[measure]
        print("2D, measure %s: worst %.4f -> %.4f, %d regions re-meshed"
              % (measure, worst(before, [name]), worst(after, [name]), r["statistics"]["number_of_regions_remeshed"]))
        check(worst(after, [name]) >= worst(before, [name]), "2D, measure %s: its worst value is not worse" % measure)
        check(r["statistics"]["number_of_regions_remeshed"] > 0, "2D, measure %s: something was re-meshed" % measure)
    try:
        mb.optimize_triangles(points, tris, refs, measure="dihedral_alpha")
        check(False, "a tetrahedron measure on triangles is refused")
    except ValueError as e:
        check("measure" in str(e), "the refusal names the option: %s" % e)


def main():
    test_2d()
    test_measures()
    for path in sys.argv[1:]:
        test_surface(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
