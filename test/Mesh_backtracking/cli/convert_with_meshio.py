# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Converts a mesh with meshio (Debian's python3-meshio, run by /usr/bin/python3) into the files
# the format tests read, in OUT_DIR:
#   b64z.vtu  meshio's default .vtu (base64, zlib)      b64.vtu  base64, uncompressed
#   ascii.vtu ASCII .vtu
#   m41b.msh  Gmsh 4.1 binary (meshio's default msh)    m41a.msh Gmsh 4.1 ASCII
#   m22b.msh  Gmsh 2.2 binary                            m22a.msh Gmsh 2.2 ASCII
#   nonzero.mesh  MEDIT, with the references of the tetrahedra made non-zero
#   raw.vtu, raw64z.vtu  appended raw data as ParaView writes it (UInt32 header, uncompressed;
#             UInt64 header, zlib), written here with numpy since meshio writes no appended data
# The MEDIT references (`medit:ref`) become the Gmsh physical groups (`gmsh:physical`).
#
#   /usr/bin/python3 convert_with_meshio.py IN OUT_DIR
#   /usr/bin/python3 convert_with_meshio.py --count FILE     prints "tetra N" of a file meshio reads
import os
import sys
import zlib

import meshio
import numpy as np

if sys.argv[1] == "--count":
    m = meshio.read(sys.argv[2])
    n = sum(len(c.data) for c in m.cells if c.type == "tetra")
    print("tetra", n)
    sys.exit(0)

src, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
m = meshio.read(src)
m.points = np.asarray(m.points, dtype=np.float64)
# Keep the tetrahedra and triangles only (meshio also reads TetGen's edges).
keep = [i for i, c in enumerate(m.cells) if c.type in ("tetra", "triangle")]
cells = [m.cells[i] for i in keep]
refs = [np.asarray(m.cell_data["medit:ref"][i], dtype=np.int32) for i in keep]
m = meshio.Mesh(m.points, cells, cell_data={"medit:ref": refs})
path = lambda name: os.path.join(out, name)

meshio.write(path("b64z.vtu"), m)
meshio.write(path("b64.vtu"), m, compression=None)
meshio.write(path("ascii.vtu"), m, binary=False)

g = meshio.Mesh(m.points, cells, cell_data={"gmsh:physical": refs, "gmsh:geometrical": refs},
                point_data={"gmsh:dim_tags": np.tile(np.array([[3, 1]], dtype=np.int32), (len(m.points), 1))})
meshio.write(path("m41b.msh"), g, file_format="gmsh")
meshio.write(path("m41a.msh"), g, file_format="gmsh", binary=False)
meshio.write(path("m22b.msh"), g, file_format="gmsh22")
meshio.write(path("m22a.msh"), g, file_format="gmsh22", binary=False)

# Appended raw data, ParaView style.
vtk_type = {"tetra": 10, "triangle": 5}
conn = np.concatenate([c.data.reshape(-1) for c in cells]).astype(np.int64)
sizes = np.concatenate([np.full(len(c.data), c.data.shape[1]) for c in cells])
offsets = np.cumsum(sizes).astype(np.int64)
types = np.concatenate([np.full(len(c.data), vtk_type[c.type]) for c in cells]).astype(np.uint8)
ref = np.concatenate(refs).astype(np.int32)


def appended(name, header, compress):
    arrays = [("Float64", None, 3, m.points), ("Int64", "connectivity", 1, conn), ("Int64", "offsets", 1, offsets),
              ("UInt8", "types", 1, types), ("Int32", "medit:ref", 1, ref)]
    blob, tags, where = b"", [], {}
    for t, n, k, a in arrays:
        raw = np.ascontiguousarray(a).tobytes()
        if compress:
            bs = 1 << 15
            blocks = [zlib.compress(raw[i:i + bs]) for i in range(0, len(raw), bs)]
            h = np.array([len(blocks), bs, len(raw) % bs] + [len(b) for b in blocks], dtype=header).tobytes()
            data = h + b"".join(blocks)
        else:
            data = np.array([len(raw)], dtype=header).tobytes() + raw
        attr = ' Name="%s"' % n if n else ""
        tags.append('<DataArray type="%s"%s NumberOfComponents="%d" format="appended" offset="%d"/>' % (t, attr, k, len(blob)))
        blob += data
    hname = "UInt32" if header == np.uint32 else "UInt64"
    comp = ' compressor="vtkZLibDataCompressor"' if compress else ""
    text = ('<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" '
            'header_type="%s"%s>\n<UnstructuredGrid>\n<Piece NumberOfPoints="%d" NumberOfCells="%d">\n'
            '<Points>\n%s\n</Points>\n<Cells>\n%s\n%s\n%s\n</Cells>\n<CellData Scalars="medit:ref">\n%s\n</CellData>\n'
            '</Piece>\n</UnstructuredGrid>\n<AppendedData encoding="raw">\n   _'
            % (hname, comp, len(m.points), len(types), tags[0], tags[1], tags[2], tags[3], tags[4]))
    with open(path(name), "wb") as f:
        f.write(text.encode() + blob + b"\n</AppendedData>\n</VTKFile>\n")


# The same mesh with the references of the tetrahedra moved to 1 and more (MEDIT): meshio 5.0's
# Gmsh 4.1 reader refuses a file in which some entities have no physical group, and the program
# writes an entity without one for the reference 0.
shifted = [r - r.min() + 1 if c.type == "tetra" else r for c, r in zip(cells, refs)]
meshio.write(path("nonzero.mesh"), meshio.Mesh(m.points, cells, cell_data={"medit:ref": shifted}))

appended("raw.vtu", np.uint32, False)
appended("raw64z.vtu", np.uint64, True)
print("meshio", meshio.__version__, "wrote", len(types), "cells")
