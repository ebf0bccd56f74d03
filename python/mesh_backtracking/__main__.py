# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""python3 -m mesh_backtracking IN OUT [options]: improves a mesh in any format meshio reads.

A mesh with tetrahedra is optimized with optimize_tetrahedra() (its triangles, if any, are the
kept boundary triangles); a mesh of triangles with 2D points (or all z equal to 0) with
optimize_triangles() in 2D, otherwise as a surface. References are read from the cell data
medit:ref, gmsh:physical, subdomain, cell_references or ref (the first present). OUT's format
follows its extension (or --output-format); the file is written atomically (a temporary file
renamed), never partially. Exit status: 0 on success, 1 on a bad input or a failed output, 2 on
a bad command line.
"""

import argparse
import os
import sys
import tempfile

import numpy as np

import mesh_backtracking as mb

REFERENCE_KEYS = ("medit:ref", "gmsh:physical", "subdomain", "cell_references", "ref")


def _parser():
    p = argparse.ArgumentParser(
        prog="python3 -m mesh_backtracking",
        description="Improves the quality of a tetrahedral, 2D triangle or surface mesh by back-tracking "
                    "(CGAL Mesh_backtracking). Reads and writes every format meshio knows.")
    p.add_argument("input", metavar="IN", help="the input mesh (.mesh, .vtu, .msh, .vtk, .off, .obj, .ply, .stl, ...)")
    p.add_argument("output", metavar="OUT", help="the output mesh; its format follows its extension")
    p.add_argument("--input-format", help="meshio's name of the input format (default: from the extension)")
    p.add_argument("--output-format", help="meshio's name of the output format, e.g. vtu, gmsh22, medit "
                   "(default: from the extension; .msh: gmsh22, Gmsh 2.2 binary)")
    p.add_argument("--measure", choices=mb.MEASURES, help="tetrahedron quality measure (default: dihedral_alpha)")
    p.add_argument("--triangle-measure", choices=mb.TRIANGLE_MEASURES,
                   help="triangle quality measure (default: radius_ratio)")
    p.add_argument("--threshold", type=float, help="quality_threshold: an element is ill-shaped below it")
    p.add_argument("--final-threshold", type=float, help="final_quality_threshold: raise the threshold up to it")
    p.add_argument("--max-expansions", type=int, help="maximum_number_of_expansions (the step cap)")
    p.add_argument("--passes", type=int, help="number_of_iterations (passes at each threshold)")
    p.add_argument("--time-limit", type=float, help="maximum_running_time in seconds (0: none)")
    p.add_argument("--placement", choices=mb.OPTIONS["vertex_placement"], help="vertex_placement")
    p.add_argument("--initial-region", choices=mb.OPTIONS["initial_region"], help="initial_region")
    p.add_argument("--target-min-dihedral", type=float, metavar="DEG",
                   help="target_minimum_dihedral_angle (tetrahedra; selects the range of dihedral angles as the measure)")
    p.add_argument("--target-max-dihedral", type=float, metavar="DEG",
                   help="target_maximum_dihedral_angle (tetrahedra; likewise)")
    for name, option in (("requeue", "do_requeue_new_elements"),
                         ("from-boundary-vertex", "do_remesh_from_boundary_vertex"),
                         ("expand-when-not-better", "do_expand_when_not_better"),
                         ("retry-other-regions", "do_retry_other_initial_regions"),
                         ("relocate-vertices", "do_relocate_vertices"),
                         ("remove-edges", "do_remove_edges"),
                         ("remove-faces", "do_remove_faces"),
                         ("remove-vertices", "do_remove_vertices")):
        g = p.add_mutually_exclusive_group()
        g.add_argument("--" + name, dest=option, action="store_const", const=True, help=option + "=True")
        g.add_argument("--no-" + name, dest=option, action="store_const", const=False, help=option + "=False")
    p.add_argument("--reorient", action="store_true", help="reorient inverted input tetrahedra instead of refusing them")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    return p


def _options(a):
    o = {"quality_threshold": a.threshold, "final_quality_threshold": a.final_threshold,
         "maximum_number_of_expansions": a.max_expansions, "number_of_iterations": a.passes,
         "maximum_running_time": a.time_limit, "vertex_placement": a.placement,
         "initial_region": a.initial_region, "target_minimum_dihedral_angle": a.target_min_dihedral,
         "target_maximum_dihedral_angle": a.target_max_dihedral}
    for name in ("do_requeue_new_elements", "do_remesh_from_boundary_vertex", "do_expand_when_not_better",
                 "do_retry_other_initial_regions", "do_relocate_vertices", "do_remove_edges",
                 "do_remove_faces", "do_remove_vertices"):
        o[name] = getattr(a, name)
    return {k: v for k, v in o.items() if v is not None}


def _cells_and_references(mesh, cell_type):
    """The cells of a type (all blocks) and their references (None if the file has none)."""
    blocks = [i for i, c in enumerate(mesh.cells) if c.type == cell_type]
    if not blocks:
        return None, None, None
    cells = np.concatenate([mesh.cells[i].data for i in blocks])
    for key in REFERENCE_KEYS:
        if key in mesh.cell_data:
            refs = np.concatenate([np.asarray(mesh.cell_data[key][i]).reshape(-1) for i in blocks])
            if np.issubdtype(refs.dtype, np.floating):
                if not np.all(np.isfinite(refs)) or not np.all(refs == np.round(refs)):
                    raise ValueError("cell data %s: the references must be integers" % key)
            return cells, refs.astype(np.int64), key
    return cells, None, None


def _write_atomically(mesh, path, file_format):
    import meshio
    directory = os.path.dirname(os.path.abspath(path))
    base = os.path.basename(path)
    # The same extension, so that meshio picks the same format.
    suffix = "".join(s for s in (os.path.splitext(base)[1],) if s)
    fd, temporary = tempfile.mkstemp(prefix="." + base + ".", suffix=suffix, dir=directory)
    os.close(fd)
    try:
        try:
            meshio.write(temporary, mesh, file_format=file_format)
        except SystemExit:  # meshio 5 exits on some writing errors
            raise ValueError("meshio cannot write %s" % path) from None
        os.chmod(temporary, 0o666 & ~_umask())
        os.replace(temporary, path)
    except BaseException:
        try:
            os.remove(temporary)
        except OSError:
            pass
        raise


def _umask():
    m = os.umask(0)
    os.umask(m)
    return m


def _is_gmsh(path, file_format):
    return (file_format or "").startswith("gmsh") or path.lower().endswith(".msh")


def _summary(name, before, after):
    def worst(r):
        return r["measures"]["radius_ratio"]["min"]
    return ("%s: %d -> %d %s, smallest angle %.3f -> %.3f degrees, largest %.3f -> %.3f, "
            "worst radius ratio %.4f -> %.4f"
            % (name, before["number_of_elements"], after["number_of_elements"], before["element_kind"],
               before["min_angle"], after["min_angle"], before["max_angle"], after["max_angle"],
               worst(before), worst(after)))


def run(a):
    import meshio
    options = _options(a)
    # The options are checked before the mesh is read.
    mb._check_options("python3 -m mesh_backtracking", dict(options, measure=a.measure), mb._TETRAHEDRA_OPTIONS)
    try:
        mesh = meshio.read(a.input, file_format=a.input_format)
    except SystemExit:  # meshio 5 exits when no reader accepts the file
        raise ValueError("meshio cannot read it%s" % (" as " + a.input_format if a.input_format else "")) from None
    points = np.asarray(mesh.points)
    tets, tet_refs, key = _cells_and_references(mesh, "tetra")
    log = (lambda *x: None) if a.quiet else (lambda *x: print(*x))
    gmsh = _is_gmsh(a.output, a.output_format)
    if tets is not None:
        if a.triangle_measure:
            raise ValueError("--triangle-measure is for triangle meshes; this mesh has tetrahedra")
        if a.measure:
            options["measure"] = a.measure
        if a.reorient:
            options["reorient"] = True
        tris, tri_refs, tri_key = _cells_and_references(mesh, "triangle")
        if tri_refs is None and tris is not None:
            tri_refs = np.ones(len(tris), dtype=np.int64)
        others = sorted({c.type for c in mesh.cells} - {"tetra", "triangle"})
        if others:
            log("%s: ignored cells: %s" % (a.input, ", ".join(others)))
        before = mb.quality_report(points, tets, tet_refs)
        r = mb.optimize_tetrahedra(points, tets, tet_refs, tris, tri_refs, **options)
        after = mb.quality_report(r["points"], r["cells"], r["cell_references"])
        cells = [("tetra", r["cells"]), ("triangle", r["boundary_triangles"])]
        refs = [r["cell_references"], r["triangle_references"]]
        out_points = r["points"]
    else:
        tris, tri_refs, key = _cells_and_references(mesh, "triangle")
        if tris is None:
            raise ValueError("no tetrahedra and no triangles in the mesh (cells: %s)"
                             % (", ".join(sorted({c.type for c in mesh.cells})) or "none"))
        if a.measure or a.reorient:
            raise ValueError("--measure and --reorient are for tetrahedra; this mesh has triangles only"
                             " (--triangle-measure for triangles)")
        if a.target_min_dihedral is not None or a.target_max_dihedral is not None:
            raise ValueError("--target-min-dihedral and --target-max-dihedral are for tetrahedra; this mesh has"
                             " triangles only")
        if a.triangle_measure:
            options["measure"] = a.triangle_measure
        others = sorted({c.type for c in mesh.cells} - {"triangle"})
        if others:
            log("%s: ignored cells: %s" % (a.input, ", ".join(others)))
        planar = points.shape[1] == 2 or (points.shape[1] == 3 and np.all(points[:, 2] == 0))
        p = points[:, :2] if planar else points
        before = mb.quality_report(p, tris)
        r = mb.optimize_triangles(p, tris, tri_refs, **options)
        after = mb.quality_report(r["points"], r["triangles"])
        cells = [("triangle", r["triangles"])]
        refs = [r["triangle_references"]]
        out_points = r["points"]
        if planar and points.shape[1] == 3:
            out_points = np.column_stack([out_points, np.zeros(len(out_points))])
    cell_data = {key or "medit:ref": refs}
    if gmsh:
        cell_data = {"gmsh:physical": refs, "gmsh:geometrical": refs}
    elif a.output.lower().endswith(".mesh") or (a.output_format or "") == "medit":
        cell_data = {"medit:ref": refs}
    # 32-bit indices where they fit (PLY, for one, has no 64-bit integers).
    cells = [(t, c.astype(np.int32) if len(out_points) < 2 ** 31 else c) for t, c in cells]
    out = meshio.Mesh(out_points, cells, cell_data=cell_data)
    output_format = a.output_format
    if output_format is None and a.output.lower().endswith(".msh"):
        # Gmsh 2.2 (binary, meshio's default): meshio also gives .msh to ANSYS, and Debian's meshio 5 writes Gmsh
        # 4.1 files of tetrahedra and triangles only with entity tags for every node, and cannot
        # read its own 4.1 files then (it reads those of Gmsh itself).
        output_format = "gmsh22"
    _write_atomically(out, a.output, output_format)
    log(_summary(a.input, before, after))
    s = r["statistics"]
    log("back-tracking (%s): %d ill-shaped elements, %d regions re-meshed, %d refused, %d left, %.2f s"
        % (r["result"], s["number_of_ill_shaped_elements"], s["number_of_regions_remeshed"],
           s["number_of_regions_tried"] - s["number_of_regions_remeshed"], s["number_of_ill_shaped_elements_after"],
           s["time"]))
    log("wrote %s" % a.output)
    return 0


def main(argv=None):
    parser = _parser()
    a = parser.parse_args(argv)
    if a.measure and (a.target_min_dihedral is not None or a.target_max_dihedral is not None):
        parser.error("--target-min-dihedral and --target-max-dihedral select the measure: do not give --measure")
    prog = "python3 -m mesh_backtracking"
    try:
        import meshio  # noqa: F401
    except ImportError:
        print("%s: meshio is needed (Debian: apt-get install python3-meshio)" % prog, file=sys.stderr)
        return 1
    try:
        return run(a)
    except (TypeError, ValueError) as e:
        print("%s: %s: %s" % (prog, a.input, str(e).replace("reorient=True", "--reorient")), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("%s: interrupted; nothing written" % prog, file=sys.stderr)
        return 130
    except Exception as e:  # meshio's reading errors have many types
        print("%s: %s: %s" % (prog, a.input, str(e) or type(e).__name__), file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
