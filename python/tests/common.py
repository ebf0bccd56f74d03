# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers of the tests of the Python module mesh_backtracking."""

import sys

import numpy as np


def check(condition, message):
    if not condition:
        print("FAILED: " + message, file=sys.stderr)
        sys.exit(1)
    print("ok: " + message)


def expect_error(kind, words, function, *args, **kwargs):
    """function(*args, **kwargs) raises `kind` with every one of `words` in its message."""
    try:
        function(*args, **kwargs)
    except kind as e:
        message = str(e)
        missing = [w for w in words if w not in message]
        check(not missing, "%s(%s) -> %s(%r)%s" % (kind.__name__, ", ".join(words), type(e).__name__, message,
                                                 " lacks " + ", ".join(missing) if missing else ""))
        return message
    except Exception as e:  # noqa: BLE001
        check(False, "expected %s(%s), got %s: %s" % (kind.__name__, words, type(e).__name__, e))
    check(False, "expected %s(%s), nothing raised" % (kind.__name__, words))


def read_medit_tetrahedra(path):
    """points, tetrahedra, tetrahedron references, triangles, triangle references of a MEDIT file (meshio)."""
    import meshio
    m = meshio.read(path)
    def block(t):
        cells = [i for i, c in enumerate(m.cells) if c.type == t]
        data = np.concatenate([m.cells[i].data for i in cells])
        refs = np.concatenate([m.cell_data["medit:ref"][i] for i in cells]).astype(np.int64)
        return data.astype(np.int64), refs
    tets, tet_refs = block("tetra")
    tris, tri_refs = block("triangle")
    return np.asarray(m.points, dtype=np.float64), tets, tet_refs, tris, tri_refs


def signed_volumes(points, tets):
    a, b, c, d = (points[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6.


def signed_areas(points, tris):
    a, b, c = (points[tris[:, k]] for k in range(3))
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def key(points, indices):
    """A facet or an edge by the coordinates of its vertices, whatever their indices and order."""
    return tuple(sorted(tuple(points[i]) for i in indices))


def boundary_facets(points, tets, refs):
    """The facets of one tetrahedron and the facets between different references, by coordinates,
    each with the sorted pair of references on its sides (None outside)."""
    owner = {}
    for t, r in zip(tets, refs):
        for k in range(4):
            f = tuple(sorted(np.delete(t, k)))
            owner.setdefault(f, []).append(int(r))
    out = {}
    for f, rs in owner.items():
        if len(rs) == 1 or rs[0] != rs[1]:
            out[key(points, f)] = tuple(sorted(rs)) if len(rs) == 2 else (rs[0], None)
    return out


def border_edges(points, tris, refs):
    """The edges of one triangle and the edges between different references, by coordinates."""
    owner = {}
    for t, r in zip(tris, refs):
        for k in range(3):
            e = tuple(sorted((t[k], t[(k + 1) % 3])))
            owner.setdefault(e, []).append(int(r))
    return {key(points, e) for e, rs in owner.items() if len(rs) == 1 or len(set(rs)) > 1}


def worst(report, names):
    return min(report["measures"][n]["min"] for n in names)
