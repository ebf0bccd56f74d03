# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""optimize_tetrahedra() and quality_report() on TetGen meshes of CGAL's surfaces:
   test_tetrahedra.py MESH.mesh [MESH.mesh ...]
The worst quality is not worse, every cell is positively oriented, the volume of each reference,
the boundary, the interfaces between references and the listed triangles are kept exactly."""

import os
import signal
import sys
import threading
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import (boundary_facets, check, key, read_medit_tetrahedra, signed_volumes,  # noqa: E402
                    worst)

import mesh_backtracking as mb  # noqa: E402

DIHEDRAL_ALPHA = ("radius_ratio", "minimum_dihedral_angle")


def dihedral_angles(points, cells):
    """The six dihedral angles (degrees) of each cell, shape (m, 6)."""
    p = np.asarray(points, dtype=np.float64)[np.asarray(cells)]
    out = []
    for i, j, k, l in ((0, 1, 2, 3), (0, 2, 1, 3), (0, 3, 1, 2), (1, 2, 0, 3), (1, 3, 0, 2), (2, 3, 0, 1)):
        e = p[:, j] - p[:, i]
        n1 = np.cross(e, p[:, k] - p[:, i])
        n2 = np.cross(e, p[:, l] - p[:, i])
        c = np.einsum("ij,ij->i", n1, n2) / (np.linalg.norm(n1, axis=1) * np.linalg.norm(n2, axis=1))
        out.append(np.degrees(np.arccos(np.clip(c, -1, 1))))
    return np.stack(out, axis=1)


def run(path):
    name = os.path.basename(path)
    points, tets, _, tris, tri_refs = read_medit_tetrahedra(path)
    # Two references: the cells whose centroid is left of the median, and the others; the
    # interface between them must stay.
    cx = points[tets].mean(axis=1)[:, 0]
    refs = np.where(cx < np.median(cx), 3, 7).astype(np.int64)
    # TetGen lists every facet, the interior ones with reference 0 (not kept); give 40 interior
    # facets the reference 9: they must stay too.
    interior = np.flatnonzero(tri_refs == 0)
    tri_refs = tri_refs.copy()
    chosen = interior[:: max(1, len(interior) // 40)][:40]
    tri_refs[chosen] = 9
    points0, tets0 = points.copy(), tets.copy()

    before = mb.quality_report(points, tets, refs)
    start = time.time()
    r = mb.optimize_tetrahedra(points, tets, refs, tris, tri_refs)
    seconds = time.time() - start
    after = mb.quality_report(r["points"], r["cells"], r["cell_references"])
    s = r["statistics"]
    print("%s: %d -> %d cells, worst dihedral-alpha %.4f -> %.4f, min angle %.2f -> %.2f deg, %.2f s, %s"
          % (name, len(tets), len(r["cells"]), worst(before, DIHEDRAL_ALPHA), worst(after, DIHEDRAL_ALPHA),
             before["min_angle"], after["min_angle"], seconds, r["result"]))

    check(np.array_equal(points, points0) and np.array_equal(tets, tets0), name + ": the input arrays are unchanged")
    check(r["points"].dtype == np.float64 and r["points"].shape[1] == 3, name + ": points (n, 3) float64")
    check(r["cells"].dtype == np.int64 and r["cells"].shape[1] == 4, name + ": cells (m, 4) int64")
    check(len(r["cell_references"]) == len(r["cells"]), name + ": a reference per cell")
    check(r["cells"].min() >= 0 and r["cells"].max() < len(r["points"]), name + ": indices in range")
    index = {tuple(p): i for i, p in enumerate(points)}
    old = [index.get(tuple(p), -1) for p in r["points"]]
    k = sum(1 for i in old if i >= 0)
    check(min(old[:k], default=0) >= 0 and max(old[k:], default=-1) == -1 and all(np.diff(old[:k]) > 0),
          "%s: the input points still used first, unchanged, in their order (%d of %d), then %d new"
          % (name, k, len(points), len(old) - k))
    check(worst(after, DIHEDRAL_ALPHA) >= worst(before, DIHEDRAL_ALPHA),
          name + ": the worst quality is not worse")
    check(s["worst_quality_after"] >= s["worst_quality_before"], name + ": statistics: worst quality not worse")
    check(s["number_of_regions_remeshed"] > 0, name + ": something was re-meshed")
    check(after["number_of_inverted"] == 0 and after["number_of_flat"] == 0 and
          np.all(signed_volumes(r["points"], r["cells"]) > 0), name + ": every cell positively oriented")
    check(set(np.unique(r["cell_references"])) == {3, 7}, name + ": the references are the input's")
    for ref in (3, 7):
        v0, v1 = before["volume_per_reference"][ref], after["volume_per_reference"][ref]
        check(abs(v1 - v0) <= 1e-9 * abs(v0), "%s: volume of reference %d kept (%.12g, %.12g)" % (name, ref, v0, v1))
    b0 = boundary_facets(points, tets, refs)
    b1 = boundary_facets(r["points"], r["cells"], r["cell_references"])
    check(b0 == b1, "%s: the boundary and the interface kept (%d facets, %d on the interface)"
          % (name, len(b0), sum(1 for v in b0.values() if v[1] is not None)))
    out_tris = {key(r["points"], t): int(x) for t, x in zip(r["boundary_triangles"], r["triangle_references"])}
    listed = {key(points, tris[i]) for i in chosen}
    check(all(out_tris.get(k) == 9 for k in listed), name + ": the listed interior triangles of reference 9 kept")
    check(set(out_tris) >= set(b0), name + ": boundary_triangles holds the boundary and the interface")

    # Ctrl-C during a run: KeyboardInterrupt, soon (the run took `seconds` in full).
    if seconds > 1.:
        timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
        start = time.time()
        timer.start()
        try:
            mb.optimize_tetrahedra(points, tets, refs, tris, tri_refs)
            interrupted = False
        except KeyboardInterrupt:
            interrupted = True
        stopped = time.time() - start
        timer.join()
        check(interrupted and stopped < 0.2 + 0.5 * seconds,
              "%s: Ctrl-C 0.2 s into a run of %.1f s: KeyboardInterrupt after %.2f s" % (name, seconds, stopped))

    # Options reach the library.
    q = mb.optimize_tetrahedra(points, tets, refs, measure="gamma", quality_threshold=0.05, number_of_iterations=1,
                               maximum_number_of_expansions=5, vertex_placement="centroid",
                               initial_region="facet_and_edge_neighbors", do_relocate_vertices=False)
    check(q["statistics"]["number_of_passes"] <= 1 and q["statistics"]["number_of_vertex_relocations"] == 0,
          name + ": options passed on (one pass, no relocation)")
    s0 = mb.optimize_tetrahedra(points, tets, refs, do_remove_edges=False, do_remove_faces=False)["statistics"]
    s1 = mb.optimize_tetrahedra(points, tets, refs)["statistics"]
    e0, e1 = s0["number_of_edge_removals"], s1["number_of_edge_removals"]
    check(e0 == 0 and e1 > 0, "%s: do_remove_edges reaches the library (%d removals without, %d by default)"
          % (name, e0, e1))
    f0, f1 = s0["number_of_multi_face_removals"], s1["number_of_multi_face_removals"]
    check(f0 == 0 and f1 > 0, "%s: do_remove_faces reaches the library (%d multi-face removals without, %d by default)"
          % (name, f0, f1))
    # Vertex removal after the passes: the same passes without it, then one point and at least three
    # cells fewer for each removal.
    r1 = mb.optimize_tetrahedra(points, tets, refs)
    r2 = mb.optimize_tetrahedra(points, tets, refs, do_remove_vertices=False)
    v1, v2 = r1["statistics"]["number_of_vertex_removals"], r2["statistics"]["number_of_vertex_removals"]
    check(v2 == 0 and v1 > 0 and len(r1["points"]) + v1 == len(r2["points"])
          and len(r1["cells"]) + 3 * v1 <= len(r2["cells"]),
          "%s: do_remove_vertices reaches the library (%d vertex removals, %d points and %d cells against %d and %d)"
          % (name, v1, len(r1["points"]), len(r1["cells"]), len(r2["points"]), len(r2["cells"])))
    # The boundary within a tolerance: raised to 0.5, boundary vertices move (the option reaches the
    # library), every cell stays positive and the volumes change by little (bad values: below).
    m = mb.optimize_tetrahedra(points, tets, refs, final_quality_threshold=0.5, boundary_mode="tolerance",
                               boundary_tolerance=1e-3)
    moves = m["statistics"]["number_of_boundary_vertex_moves"]
    mv = mb.quality_report(m["points"], m["cells"], m["cell_references"])["volume_per_reference"]
    check(moves > 0 and np.all(signed_volumes(m["points"], m["cells"]) > 0) and
          all(abs(mv[ref] - before["volume_per_reference"][ref]) <= 1e-2 * abs(before["volume_per_reference"][ref])
              for ref in (3, 7)),
          "%s: boundary_mode='tolerance' moves boundary vertices (%d moves)" % (name, moves))
    # The target dihedral angles: the cells counted ill-shaped before and after are those with a
    # dihedral angle outside [25, 150], computed here from the points.
    t = mb.optimize_tetrahedra(points, tets, refs, target_minimum_dihedral_angle=25, target_maximum_dihedral_angle=150)
    ts = t["statistics"]
    for label, pts, cs, count in (("before", points, tets, ts["number_of_ill_shaped_elements"]),
                                  ("after", t["points"], t["cells"], ts["number_of_ill_shaped_elements_after"])):
        d = dihedral_angles(pts, cs)
        strict = int(np.count_nonzero((d.min(axis=1) < 25 - 1e-7) | (d.max(axis=1) > 150 + 1e-7)))
        loose = int(np.count_nonzero((d.min(axis=1) < 25 + 1e-7) | (d.max(axis=1) > 150 - 1e-7)))
        check(strict <= count <= loose, "%s: targets 25-150 degrees: %d cells outside them %s (%d-%d computed here)"
              % (name, count, label, strict, loose))
    check(ts["number_of_ill_shaped_elements_after"] < ts["number_of_ill_shaped_elements"],
          "%s: targets 25-150 degrees: %d -> %d cells outside them" % (name, ts["number_of_ill_shaped_elements"],
                                                                        ts["number_of_ill_shaped_elements_after"]))
    for bad, why in (({"target_minimum_dihedral_angle": 25, "measure": "gamma"}, "targets with measure"),
                     ({"target_minimum_dihedral_angle": 80}, "targets above the regular tetrahedron's angle"),
                     ({"boundary_mode": "geometry"}, "an unknown boundary mode"),
                     ({"boundary_mode": "tolerance", "boundary_tolerance": 2.0}, "a tolerance above 1")):
        try:
            mb.optimize_tetrahedra(points, tets, refs, **bad)
            refused = False
        except ValueError:
            refused = True
        check(refused, "%s: %s refused with ValueError" % (name, why))
    g0 = before["measures"]["normalized_gamma"]["min"]
    g1 = mb.quality_report(q["points"], q["cells"])["measures"]["normalized_gamma"]["min"]
    check(g1 >= g0, "%s: measure='gamma': worst gamma not worse (%.4f -> %.4f)" % (name, g0, g1))
    report_names = {"dihedral_alpha": DIHEDRAL_ALPHA, "gamma": ("normalized_gamma",), "alpha": ("radius_ratio",),
                    "dihedral": ("minimum_dihedral_angle",), "mean_ratio": ("mean_ratio",)}
    for measure in mb.MEASURES:
        q = mb.optimize_tetrahedra(points, tets, measure=measure, number_of_iterations=1)
        w0, w1 = worst(before, report_names[measure]), worst(mb.quality_report(q["points"], q["cells"]),
                                                             report_names[measure])
        check(w1 >= w0 and q["statistics"]["worst_quality_after"] >= q["statistics"]["worst_quality_before"],
              "%s: measure=%r: its worst value not worse (%.4f -> %.4f)" % (name, measure, w0, w1))
    z = mb.optimize_tetrahedra(points, tets, quality_threshold=0.0)
    check(len(z["cells"]) == len(tets) and z["statistics"]["number_of_regions_remeshed"] == 0,
          name + ": quality_threshold=0 changes nothing")


def main():
    for path in sys.argv[1:]:
        run(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
