# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""python3 -m mesh_backtracking through meshio: test_cli.py TETGEN.mesh SURFACE.off WORK_DIR
A TetGen mesh through .vtu (meshio's default: base64, zlib), Gmsh .msh 4.1 (binary) and 2.2
(ASCII), back to MEDIT .mesh; a surface .off to .obj; bad inputs: exit status 1, a message, no
output written and an existing output left as it was; a bad command line: exit status 2."""

import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import check, worst  # noqa: E402

import meshio  # noqa: E402

import mesh_backtracking as mb  # noqa: E402


def cli(*args):
    p = subprocess.run([sys.executable, "-m", "mesh_backtracking"] + [str(a) for a in args],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    print("$ python3 -m mesh_backtracking " + " ".join(map(str, args)) + "   (exit %d)" % p.returncode)
    print(p.stdout + p.stderr, end="")
    return p


def tets_of(path):
    m = meshio.read(path)
    tets = m.get_cells_type("tetra")
    key = next(k for k in ("medit:ref", "gmsh:physical") if k in m.cell_data)
    refs = np.concatenate([m.cell_data[key][i] for i, c in enumerate(m.cells) if c.type == "tetra"])
    return np.asarray(m.points), tets, refs.astype(np.int64)


def main():
    tetgen_mesh, surface, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    j = lambda name: os.path.join(work, name)  # noqa: E731
    for name in os.listdir(work):
        os.remove(j(name))
    names = ("radius_ratio", "minimum_dihedral_angle")
    p0, t0, r0 = tets_of(tetgen_mesh)
    q0 = mb.quality_report(p0, t0, r0)

    p = cli(tetgen_mesh, j("a.vtu"))
    check(p.returncode == 0 and os.path.exists(j("a.vtu")), ".mesh -> .vtu")
    check(b"vtkZLibDataCompressor" in open(j("a.vtu"), "rb").read(2000), ".vtu written by meshio with zlib compression")
    p = cli(j("a.vtu"), j("b.msh"), "--threshold", "0.35", "--passes", "1", "--measure", "dihedral_alpha")
    check(p.returncode == 0 and open(j("b.msh"), "rb").read(20).startswith(b"$MeshFormat\n2.2 1"),
          ".vtu -> .msh (Gmsh 2.2, binary: meshio's default)")
    p = cli(j("b.msh"), j("c.vtu"), "--output-format", "vtu", "--no-relocate-vertices")
    check(p.returncode == 0, ".msh -> .vtu (--output-format vtu)")
    os.rename(j("c.vtu"), j("c.msh.vtu"))
    p = cli(j("c.msh.vtu"), j("d.mesh"), "--quiet")
    check(p.returncode == 0 and p.stdout == "", ".msh 2.2 -> .mesh, --quiet prints nothing")
    for f in ("a.vtu", "b.msh", "c.msh.vtu", "d.mesh"):
        pts, tets, refs = tets_of(j(f))
        q = mb.quality_report(pts, tets, refs)
        check(worst(q, names) >= worst(q0, names) and q["number_of_inverted"] == 0,
              "%s: worst dihedral-alpha %.4f -> %.4f, no inverted cell" % (f, worst(q0, names), worst(q, names)))
        v0, v1 = sum(q0["volume_per_reference"].values()), sum(q["volume_per_reference"].values())
        check(set(q["volume_per_reference"]) == set(q0["volume_per_reference"]) and abs(v1 - v0) <= 1e-9 * v0,
              "%s: the references and the volume kept" % f)
    q_last = mb.quality_report(*tets_of(j("d.mesh")))
    check(q_last["min_angle"] > q0["min_angle"] + 10, "the smallest dihedral angle went from %.2f to %.2f degrees"
          % (q0["min_angle"], q_last["min_angle"]))

    if len(sys.argv) > 4:  # a Gmsh 4.1 binary file written by Gmsh, two physical volumes
        p = cli(sys.argv[4], j("g.vtu"))
        g0, g1 = tets_of(sys.argv[4]), tets_of(j("g.vtu"))
        v0 = mb.quality_report(*g0)["volume_per_reference"]
        v1 = mb.quality_report(*g1)["volume_per_reference"]
        check(p.returncode == 0 and set(v0) == set(v1) and all(abs(v1[k] - v0[k]) <= 1e-9 * v0[k] for k in v0),
              "a Gmsh 4.1 binary mesh: optimized, its physical volumes kept (%s)" % sorted(v0))

    # A 2D mesh (z = 0) in a .vtu file: optimized in the plane.
    from test_triangles import grid_2d
    p2, t2, r2 = grid_2d()
    meshio.write(j("plane.vtu"), meshio.Mesh(np.column_stack([p2, np.zeros(len(p2))]), [("triangle", t2)],
                                           cell_data={"ref": [r2]}))
    p = cli(j("plane.vtu"), j("plane_out.vtu"))
    m = meshio.read(j("plane_out.vtu"))
    q2 = mb.quality_report(m.points[:, :2], m.get_cells_type("triangle"))
    check(p.returncode == 0 and np.all(m.points[:, 2] == 0) and q2["number_of_inverted"] == 0 and
          worst(q2, ["radius_ratio"]) > worst(mb.quality_report(p2, t2), ["radius_ratio"]) and
          set(np.unique(m.cell_data["ref"][0])) == {1, 2},
          "a 2D mesh in a .vtu file: optimized in the plane, its references kept")

    p = cli(surface, j("s.obj"))
    m = meshio.read(j("s.obj"))
    check(p.returncode == 0 and len(m.get_cells_type("triangle")) > 0, "a surface: .off -> .obj")
    p = cli(surface, j("s_angle.obj"), "--triangle-measure", "min_angle")
    check(p.returncode == 0 and os.path.exists(j("s_angle.obj")), "a surface with --triangle-measure min_angle")
    p = cli(tetgen_mesh, j("targets.vtu"), "--target-min-dihedral", "25", "--target-max-dihedral", "150")
    check(p.returncode == 0 and os.path.exists(j("targets.vtu")), "--target-min-dihedral 25 --target-max-dihedral 150")
    p = cli(tetgen_mesh, j("tm.vtu"), "--target-min-dihedral", "25", "--measure", "gamma")
    check(p.returncode == 2 and "--measure" in p.stderr and not os.path.exists(j("tm.vtu")),
          "targets with --measure: exit status 2, nothing written")
    p = cli(surface, j("ts.obj"), "--target-max-dihedral", "150")
    check(p.returncode == 1 and "for tetrahedra" in p.stderr and not os.path.exists(j("ts.obj")),
          "targets on triangles: exit 1, nothing written")
    p = cli(tetgen_mesh, j("t_angle.vtu"), "--triangle-measure", "min_angle")
    check(p.returncode == 1 and "--triangle-measure" in p.stderr and not os.path.exists(j("t_angle.vtu")),
          "--triangle-measure on tetrahedra: exit 1, nothing written")

    # Bad inputs: exit 1, a message, no output; an existing output is not touched.
    with open(j("garbage.vtu"), "w") as f:
        f.write("<VTKFile><UnstructuredGrid><Piece NumberOfPoints='3'")
    with open(j("inverted.mesh"), "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
                "Tetrahedra\n1\n1 3 2 4 1\nEnd\n")
    with open(j("keep.vtu"), "w") as f:
        f.write("old content")
    for bad, words in ((j("missing.vtu"), ["missing.vtu"]), (j("garbage.vtu"), ["garbage.vtu"]),
                       (j("inverted.mesh"), ["inverted", "--reorient"])):
        for out in (j("new.vtu"), j("keep.vtu")):
            p = cli(bad, out)
            check(p.returncode == 1 and all(w in p.stderr for w in words),
                  "%s: exit status 1 and a message naming %s" % (os.path.basename(bad), ", ".join(words)))
        check(not os.path.exists(j("new.vtu")) and open(j("keep.vtu")).read() == "old content",
              os.path.basename(bad) + ": no output written, the existing output unchanged")
    p = cli(j("inverted.mesh"), j("new.mesh"), "--reorient")
    check(p.returncode == 0 and os.path.exists(j("new.mesh")), "--reorient reorients the inverted tetrahedron")
    p = cli(tetgen_mesh, j("x.unknownformat"))
    check(p.returncode == 1 and not os.path.exists(j("x.unknownformat")), "an unknown output format: exit 1, no file")
    check(not [f for f in os.listdir(work) if f.startswith(".")], "no temporary file left")
    # Interrupted: exit status 130, nothing written.
    proc = subprocess.Popen([sys.executable, "-m", "mesh_backtracking", tetgen_mesh, j("int.vtu")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    import time
    time.sleep(1.)
    proc.send_signal(2)
    out, err = proc.communicate()
    print(out + err, end="")
    check(proc.returncode in (0, 130) and (proc.returncode == 0 or "interrupted" in err) and
          (proc.returncode == 0) == os.path.exists(j("int.vtu")),
          "SIGINT: exit status 130 and nothing written (or finished before it: %d)" % proc.returncode)
    p = cli(tetgen_mesh, j("y.vtu"), "--threshold", "abc")
    check(p.returncode == 2 and "--threshold" in p.stderr, "a bad option value: exit status 2")
    p = cli(tetgen_mesh)
    check(p.returncode == 2, "a missing argument: exit status 2")
    p = cli(tetgen_mesh, j("y.vtu"), "--threshold", "-1")
    check(p.returncode == 1 and "quality_threshold" in p.stderr and not os.path.exists(j("y.vtu")),
          "a negative threshold: exit status 1, no output")
    return 0


if __name__ == "__main__":
    sys.exit(main())
