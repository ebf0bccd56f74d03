# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The triangle meshes of the CLI triangle tests written and read by meshio (Debian's
# python3-meshio, run by /usr/bin/python3):
#   /usr/bin/python3 triangles_with_meshio.py write IN OUT   reads the triangle mesh IN (.off), gives
#       its triangles the reference 1 (centroid left of the middle x) or 2 (the others) and writes
#       OUT in the format of its extension: .vtu (meshio's default: base64, zlib), .msh (Gmsh 2.2
#       binary, references as physical groups) or .mesh (MEDIT, medit:ref)
#   /usr/bin/python3 triangles_with_meshio.py refs FILE      prints "triangles N tetra M refs R1 R2 ..."
#       (the distinct references of the triangles) of a file meshio reads
import sys

import meshio
import numpy as np

REF_NAMES = ("medit:ref", "gmsh:physical", "subdomain")

if sys.argv[1] == "refs":
    m = meshio.read(sys.argv[2])
    triangles = sum(len(c.data) for c in m.cells if c.type == "triangle")
    tetra = sum(len(c.data) for c in m.cells if c.type == "tetra")
    refs = set()
    for name in REF_NAMES:
        if name in m.cell_data:
            for c, d in zip(m.cells, m.cell_data[name]):
                if c.type == "triangle":
                    refs.update(int(x) for x in np.asarray(d).reshape(-1))
            break
    print("triangles", triangles, "tetra", tetra, "refs", " ".join(str(r) for r in sorted(refs)))
    sys.exit(0)

src, out = sys.argv[2], sys.argv[3]
m = meshio.read(src)
points = np.asarray(m.points, dtype=np.float64)
if points.shape[1] == 2:
    points = np.hstack([points, np.zeros((len(points), 1))])
tri = np.concatenate([c.data for c in m.cells if c.type == "triangle"]).astype(np.int64)
cx = points[tri].mean(axis=1)[:, 0]
middle = 0.5 * (points[:, 0].min() + points[:, 0].max())
ref = np.where(cx < middle, 1, 2).astype(np.int32)
cells = [meshio.CellBlock("triangle", tri)]
if out.endswith(".vtu"):
    meshio.write(out, meshio.Mesh(points, cells, cell_data={"medit:ref": [ref]}))
elif out.endswith(".msh"):
    meshio.write(out, meshio.Mesh(points, cells, cell_data={"gmsh:physical": [ref], "gmsh:geometrical": [ref]}),
                 file_format="gmsh22")
else:
    meshio.write(out, meshio.Mesh(points, cells, cell_data={"medit:ref": [ref]}))
print("wrote", out, "triangles", len(tri), "refs 1 2")
