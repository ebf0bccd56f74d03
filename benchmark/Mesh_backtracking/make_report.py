#!/usr/bin/env python3
# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Turns the records written by mesh_backtracking_benchmark (results/raw/*.jsonl, one JSON object
# per input and configuration, each with the Quality_report of the result) into RESULTS.md,
# results.csv, results.json, the alpha histograms (Figures 7 and 8 of the paper) and the scaling
# plot, drawn with gnuplot. Called by run_benchmark.sh.

import argparse
import csv
import json
import math
import os
import re
import subprocess

MESH3_ORDER = [
    "none", "lloyd", "odt", "perturb", "exude", "perturb+exude", "odt+perturb+exude",
    "backtrack (paper settings)", "backtrack (defaults)", "perturb+exude+backtrack",
    "odt+perturb+exude+backtrack", "backtrack+backtrack (dihedral)", "backtrack (final threshold 0.4)",
    "backtrack (targets 30/140)", "backtrack (final threshold 0.5, boundary tolerance 1e-3)",
    "backtrack (defaults, parallel)",
]
RECIPE = "backtrack (final threshold 0.4)"  # the user manual's recipe for a minimum radius ratio of 0.35
TARGETS = "backtrack (targets 30/140)"  # target_minimum_dihedral_angle(30).target_maximum_dihedral_angle(140)
# final_quality_threshold(0.5).boundary_mode(Boundary_mode::TOLERANCE).boundary_tolerance(1e-3)
TOLERANCE = "backtrack (final threshold 0.5, boundary tolerance 1e-3)"
MESH3_EXTRA = ["odt+perturb"]  # intermediate step of a chain: in the extra figures only
TETGEN_ORDER = ["none", "tetgen -rYq1000O9/7", "gmsh optimize", "backtrack (paper settings)", "backtrack (defaults)",
                "backtrack (defaults, parallel)", "backtrack+backtrack (dihedral)", TARGETS]
BT_CONFIGS = {"backtrack (paper settings)", "backtrack (defaults)", "perturb+exude+backtrack", "odt+perturb+exude+backtrack",
              "backtrack+backtrack (dihedral)", "backtrack (defaults, parallel)", RECIPE, TARGETS}


# The statistics of a record are `bt_` and the name of each field of Backtracking_statistics
# (CGAL::Mesh_backtracking::for_each_statistic()), and `bt_regions_refused`. Records written before
# the benchmark used that list had short names of their own: they are renamed when read.
OLD_STATISTICS_KEYS = {
    "bt_scanned": "bt_number_of_elements_scanned",
    "bt_ill_before": "bt_number_of_ill_shaped_elements",
    "bt_ill_after": "bt_number_of_ill_shaped_elements_after",
    "bt_already_removed": "bt_number_of_elements_already_removed",
    "bt_regions_tried": "bt_number_of_regions_tried",
    "bt_regions_postponed": "bt_number_of_regions_postponed",
    "bt_regions_accepted": "bt_number_of_regions_remeshed",
    "bt_regions_accepted_without_new_vertex": "bt_number_of_regions_remeshed_without_new_vertex",
    "bt_vertex_relocations": "bt_number_of_vertex_relocations",
    "bt_refused_step_cap": "bt_number_of_regions_refused_step_cap",
    "bt_refused_constraints": "bt_number_of_regions_refused_constraints",
    "bt_refused_not_a_ball": "bt_number_of_regions_refused_not_a_ball",
    "bt_refused_not_better": "bt_number_of_regions_refused_not_better",
    "bt_cells_deleted": "bt_number_of_elements_deleted",
    "bt_cells_created": "bt_number_of_elements_created",
    "bt_vertices_created": "bt_number_of_vertices_created",
    "bt_vertices_removed": "bt_number_of_vertices_removed",
    "bt_passes": "bt_number_of_passes",
    "bt_worst_before": "bt_worst_quality_before",
    "bt_worst_after": "bt_worst_quality_after",
}


def load(results):
    records = []
    for name in sorted(os.listdir(os.path.join(results, "raw"))):
        if name.endswith(".jsonl"):
            with open(os.path.join(results, "raw", name)) as f:
                for line in f:
                    line = line.strip()
                    if line:
                        r = json.loads(line)
                        records.append({OLD_STATISTICS_KEYS.get(k, k): v for k, v in r.items()})
    return records


def q(r, *path, default=None):
    v = r.get("quality_report")
    if v is None:
        return default
    for p in path:
        if isinstance(v, dict) and p in v:
            v = v[p]
        else:
            return default
    return v


def below(r, kind, threshold):
    for t in q(r, kind, default=[]) or []:
        if abs(t["threshold"] - threshold) < 1e-9:
            return t["count"]
    return None


def flat(r):
    """One CSV row: every figure of a record."""
    row = {k: v for k, v in r.items() if k != "quality_report"}
    if "quality_report" in r:
        row["cells"] = q(r, "number_of_elements")
        for m, s in q(r, "measures").items():
            for k in ("min", "avg", "max"):
                row[f"{m}_{k}"] = s[k]
        row["min_dihedral_deg"] = q(r, "angle_degrees", "min")
        row["max_dihedral_deg"] = q(r, "angle_degrees", "max")
        row["inverted"] = q(r, "number_of_inverted")
        row["flat"] = q(r, "number_of_flat")
        row["alpha_below_0.1"] = below(r, "alpha_below", 0.1)
        cells = row["cells"] or 0
        row["percent_alpha_below_0.1"] = 100.0 * row["alpha_below_0.1"] / cells if cells else None
        for t in (5, 10, 15, 20):
            row[f"dihedral_below_{t}"] = below(r, "angle_below", t)
        for i, n in enumerate(q(r, "alpha_histogram")):
            row[f"alpha_bin_{i}"] = n
        row["total_volume"] = q(r, "total_volume")
    return row


def fmt(v, digits=3):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if v != 0 and (abs(v) < 10 ** (-digits) or abs(v) >= 1e6):
            return f"{v:.{digits}g}"
        return f"{v:.{digits}f}"
    return str(v)


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for row in rows:
        out.append("| " + " | ".join(str(c) for c in row) + " |")
    return "\n".join(out) + "\n"


def slug(s):
    return re.sub(r"[^A-Za-z0-9]+", "_", s).strip("_").lower()


def mb(kb):
    return None if kb is None or kb < 0 else kb / 1024.0


# ------------------------------------------------------------------------------------------------
# Pictures
# ------------------------------------------------------------------------------------------------

COLORS = ["#7f7f7f", "#bcbd22", "#17becf", "#ff7f0e", "#ffbb78", "#d62728", "#9467bd",
          "#8c564b", "#1f77b4", "#2ca02c", "#000000", "#e377c2"]
PALETTE = "\n".join(f'set linetype {i + 1} lc rgb "{c}"' for i, c in enumerate(COLORS))


def histogram_png(results, stem, title, recs, order):
    configs = [c for c in order if c in recs and recs[c].get("ok")]
    if not configs:
        return None
    dat = os.path.join(results, "work", stem + ".dat")
    with open(dat, "w") as f:
        f.write("bin " + " ".join('"%s"' % c for c in configs) + "\n")
        for i in range(10):
            label = f"{i/10:.1f}-{(i+1)/10:.1f}"
            f.write(label + " " + " ".join(str(q(recs[c], "alpha_histogram")[i]) for c in configs) + "\n")
    png = stem + ".png"
    cols = len(configs)
    gp = f"""
set terminal pngcairo size 1500,1000 font "DejaVu Sans,10" noenhanced
set output "{os.path.join(results, png)}"
{PALETTE}
set multiplot layout 2,1 title "{title}: number of tetrahedra per range of alpha (radius ratio)"
set style data histograms
set style histogram clustered gap 2
set style fill solid 0.9 border -1
set boxwidth 1
set key outside right top vertical font ",9"
set grid ytics
set xtics nomirror
set ylabel "tetrahedra"
set xlabel "alpha"
plot for [i=2:{cols + 1}] "{dat}" using i:xtic(1) title columnheader(i)
set logscale y
set yrange [0.8:*]
set ylabel "tetrahedra (log scale)"
plot for [i=2:{cols + 1}] "{dat}" using (column(i) > 0 ? column(i) : 1e-9):xtic(1) title columnheader(i)
unset multiplot
"""
    subprocess.run(["gnuplot"], input=gp, text=True, check=True)
    return png


def scaling_png(results, series):
    dat = os.path.join(results, "work", "scaling.dat")
    names = list(series.keys())
    with open(dat, "w") as f:
        for name in names:
            f.write(f'"{name}"\n')
            for cells, t in series[name]:
                f.write(f"{cells} {t}\n")
            f.write("\n\n")
    png = "scaling.png"
    gp = f"""
set terminal pngcairo size 1100,750 font "DejaVu Sans,11" noenhanced
set output "{os.path.join(results, png)}"
set logscale xy
set grid
set key top left
set xlabel "tetrahedra"
set ylabel "time (s)"
set title "Scaling on the implicit sphere: CPU time of the optimization step alone (floor: best of 3, wall-clock)"
plot for [i=0:{len(names) - 1}] "{dat}" index i using 1:2 with linespoints lw 2 pt 7 title columnheader(1)
"""
    subprocess.run(["gnuplot"], input=gp, text=True, check=True)
    return png


def fit_exponent(points):
    pts = [(math.log(c), math.log(t)) for c, t in points if c > 0 and t and t > 0]
    if len(pts) < 2:
        return None
    n = len(pts)
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


# ------------------------------------------------------------------------------------------------
# Profile
# ------------------------------------------------------------------------------------------------

def strip_templates(s):
    out, depth = [], 0
    i = 0
    while i < len(s):
        c = s[i]
        if s.startswith("operator<", i) and depth == 0:
            out.append("operator<")
            i += len("operator<")
            continue
        if c == "<":
            depth += 1
        elif c == ">":
            depth = max(0, depth - 1)
        elif depth == 0:
            out.append(c)
        i += 1
    return "".join(out)


def profile_top(path, n=15):
    if not os.path.exists(path):
        return []
    top = []
    with open(path, errors="replace") as f:
        for line in f:
            m = re.match(r"\s*([0-9.]+)%\s+(?:[0-9.]+%\s+)?(?:\S+\s+)?\[([.k])\]\s+(.*)$", line)
            if m:
                sym = re.split(r"\s{2,}", strip_templates(m.group(3)).strip())[0]
                top.append((float(m.group(1)), "kernel" if m.group(2) == "k" else "user", sym))
    return top[:n]


# ------------------------------------------------------------------------------------------------
# Report
# ------------------------------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--results", required=True)
    ap.add_argument("--command", default="benchmark/Mesh_backtracking/run_benchmark.sh")
    a = ap.parse_args()
    results = a.results
    os.makedirs(os.path.join(results, "work"), exist_ok=True)
    records = load(results)

    # CSV and JSON with every figure.
    rows = [flat(r) for r in records]
    keys = []
    for row in rows:
        for k in row:
            if k not in keys:
                keys.append(k)
    with open(os.path.join(results, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for row in rows:
            w.writerow(row)
    machine = open(os.path.join(results, "machine.txt")).read() if os.path.exists(os.path.join(results, "machine.txt")) else ""
    with open(os.path.join(results, "results.json"), "w") as f:
        json.dump({"command": a.command, "machine": machine, "records": records}, f, indent=1)

    by = {}
    for r in records:
        by.setdefault((r["group"], r["input"]), {})[r["config"]] = r

    md = []
    md.append("# Benchmark of Mesh_backtracking\n")
    md.append("Produced by one command, from a clean clone:\n\n```\n" + a.command + "\n```\n")
    md.append("Every figure below comes from `CGAL::Mesh_backtracking::Quality_report` (the report of the "
              "cells in the complex, or of the finite cells of the triangulation), and from "
              "`Backtracking_statistics` for the regions. Every configuration starts from the very same "
              "mesh: each step runs in a child process (`fork()`) of the process holding its input, so "
              "its time and its peak memory (VmHWM reset through `/proc/self/clear_refs`, minus VmRSS "
              "before the step) are its own. Times are wall-clock seconds of the optimization step "
              "alone; *chain* is the sum over a chain of steps; CPU is user+system time of the step. "
              "Every figure is in `results.csv` and `results.json`; the raw records are in `raw/`.\n")
    header, _, lscpu = machine.partition("--- lscpu\n")
    md.append("## Machine\n\n```\n" + header.strip() + "\n```\n")
    keep = ("Architecture", "Model name", "CPU(s)", "Thread(s) per core", "Core(s) per socket", "Socket(s)",
            "CPU max MHz", "L1d cache", "L2 cache", "L3 cache", "Hypervisor vendor", "NUMA node(s)")
    lines = [l for l in lscpu.splitlines() if l.split(":")[0].strip() in keep]
    md.append("`lscpu` (excerpt; in full in `machine.txt`):\n\n```\n" + "\n".join(lines) + "\n```\n")
    md.append("The machine is shared with other engineers' builds: wall-clock times can be inflated "
              "when the load average exceeds the 2 cores; the CPU column is less sensitive to that.\n")

    verdicts = []  # (target, met, figure); met None: not applicable
    tolerance_rows = []  # the rows of the boundary tolerance's table
    target_rows = []  # the rows of the dihedral targets' table

    def target_row(inp, bt, peer_name, peer_cpu):
        """The row of `bt` (the targets 30/140) in the targets' table, and its verdicts."""
        f = flat(bt)
        tri, wedge = bt.get("boundary_dihedral_bound"), bt.get("boundary_wedge_bound")
        allows = min(x for x in (tri, wedge, 180.0) if x is not None)
        growth = 100.0 * (f["cells"] - bt["input_cells"]) / bt["input_cells"]
        cpu_bt = bt.get("cpu_step") if bt.get("cpu_step") is not None else bt.get("time_step")
        ratio = cpu_bt / peer_cpu if peer_cpu else None
        tag = lambda t: f"{t} [targets 30/140]"
        bound_text = (f"the boundary allows at most {fmt(allows, 2)}° (its triangles {fmt(tri, 2)}°, "
                      f"its sharpest wedge {fmt(wedge, 2)}°)")
        verdicts.append((inp, tag("min dihedral ≥ 30° (where the boundary allows)"),
                         f["min_dihedral_deg"] >= 30.0 if allows >= 30.0 else None,
                         f"min dihedral {fmt(f['min_dihedral_deg'], 2)}°; {bound_text}"))
        verdicts.append((inp, tag("max dihedral ≤ 140°"), f["max_dihedral_deg"] <= 140.0,
                         f"max dihedral {fmt(f['max_dihedral_deg'], 2)}°"))
        verdicts.append((inp, tag("≤ 5% more cells than the input"), growth <= 5.0,
                         f"{growth:+.1f}% ({bt['input_cells']} → {f['cells']})"))
        if ratio is not None:
            verdicts.append((inp, tag(f"time < {peer_name} (CPU)"), ratio < 1.0,
                             f"CPU {fmt(cpu_bt, 2)} s vs {fmt(peer_cpu, 2)} s"))
        left = bt.get("bt_number_of_ill_shaped_elements_after", "-")
        return [inp, fmt(f["min_dihedral_deg"], 2), fmt(f["max_dihedral_deg"], 2), fmt(f["radius_ratio_min"], 4),
                f"{growth:+.1f}%", left, fmt(cpu_bt, 2), (fmt(ratio, 2) + f" ({peer_name})") if ratio is not None else "-",
                fmt(allows, 2)]
    volume_checks = []  # (input, back-tracking configuration, relative change of the subdomain volumes)

    # --- Mesh_3 inputs ---------------------------------------------------------------------------
    mesh3_inputs = [k[1] for k in by if k[0] == "mesh3"]
    md.append("## Mesh_3 inputs\n")
    md.append("Inputs made by `make_mesh_3` without perturbation and exudation (fixed seed `CGAL::Random(0)`), "
              "criteria below. Configurations: `none` is the input; `lloyd`, `odt`, `perturb`, `exude` are "
              "CGAL's optimizers (`*_optimize_mesh_3`, `perturb_mesh_3`, `exude_mesh_3`); `+` chains steps "
              "on the output of the previous one; `backtrack (paper settings)` is "
              "`backtrack_optimize_mesh_3(c3t3, domain, paper_settings())`, the procedure as published; "
              "`backtrack (defaults)` and the chains ending in `backtrack` use the package's defaults; "
              "`backtrack+backtrack (dihedral)` follows the defaults with a second run whose measure is "
              "`Minimum_dihedral_angle_3` (threshold 20 degrees); `backtrack (final threshold 0.4)` is the "
              "defaults with `final_quality_threshold(0.4)` (rounds of passes at thresholds raised from 0.3 "
              "to 0.4, the user manual's recipe for a minimum radius ratio of 0.35); `backtrack (targets 30/140)` is "
              "`target_minimum_dihedral_angle(30).target_maximum_dihedral_angle(140)` (the measure "
              "`Dihedral_angle_range_3`, see the section on the dihedral targets); "
              "`backtrack (defaults, parallel)` is the "
              "defaults with `CGAL::Parallel_tag` (see the section on the parallel mode).\n")
    for inp in mesh3_inputs:
        recs = by[("mesh3", inp)]
        base = recs.get("none", {})
        md.append(f"### {inp}\n")
        md.append(f"Criteria: `{base.get('criteria', '-')}`; input: {base.get('input_cells', '-')} cells, "
                  f"made in {fmt(base.get('generation_time'), 2)} s.\n")
        params = []
        for c in MESH3_ORDER:
            if c in recs and recs[c].get("parameters"):
                params.append(f"- `{c}`: {recs[c]['parameters']}")
        md.append("<details><summary>Parameters of each configuration</summary>\n\n" + "\n".join(params) + "\n\n</details>\n")
        t1 = []
        for c in MESH3_ORDER:
            r = recs.get(c)
            if r is None:
                continue
            if not r.get("ok"):
                t1.append([c, "failed: " + r.get("error", "?"), "", "", ""])
                continue
            s = q(r, "measures", "radius_ratio")
            t1.append([c, q(r, "number_of_elements"), fmt(s["avg"], 4), fmt(s["min"], 4), fmt(s["max"], 4)])
        md.append(f"Table I ({inp}): statistics of alpha\n\n" + md_table(["Configuration", "# Elements", "α avg", "α min", "α max"], t1))
        t2 = []
        for c in MESH3_ORDER:
            r = recs.get(c)
            if r is None or not r.get("ok") or c == "none":
                continue
            if "bt_number_of_regions_tried" in r:
                ent = f"{r['bt_number_of_regions_tried']} regions tried ({r['bt_number_of_elements_deleted']} tetrahedra deleted)"
            else:
                ent = "-"
            t2.append([c, ent, fmt(r.get("time_step"), 3), fmt(r.get("time_chain"), 3)])
        md.append(f"Table II ({inp}): entities and time\n\n" + md_table(["Procedure", "# Entities", "Time (s)", "Chain time (s)"], t2))
        def volume_change(r):
            v0 = q(base, "volume_per_subdomain") or {}
            v1 = q(r, "volume_per_subdomain") or {}
            total = sum(abs(v) for v in v0.values()) or 1.0
            keys_ = set(v0) | set(v1)
            return max((abs(v1.get(k, 0.0) - v0.get(k, 0.0)) for k in keys_), default=0.0) / total

        t3 = []
        for c in MESH3_ORDER + MESH3_EXTRA:
            r = recs.get(c)
            if r is None or not r.get("ok"):
                continue
            f = flat(r)
            reg = "-"
            if "bt_number_of_regions_tried" in r:
                reg = f"{r['bt_number_of_regions_tried']} / {r['bt_number_of_regions_remeshed']} / {r['bt_regions_refused']}"
            t3.append([c + (" (intermediate)" if c in MESH3_EXTRA else ""), f["cells"],
                       fmt(f["percent_alpha_below_0.1"], 3), fmt(f["min_dihedral_deg"], 2), fmt(f["max_dihedral_deg"], 2),
                       f["dihedral_below_10"], f["dihedral_below_15"], f["dihedral_below_20"], reg,
                       fmt(r.get("time_step"), 3), fmt(r.get("cpu_step"), 3), fmt(mb(r.get("peak_delta_kb")), 1),
                       f"{volume_change(r):.1e}", r.get("return_code", "-")])
            if c in BT_CONFIGS:
                prev = {"backtrack (paper settings)": "none", "backtrack (defaults)": "none",
                        "perturb+exude+backtrack": "perturb+exude", "odt+perturb+exude+backtrack": "odt+perturb+exude",
                        "backtrack+backtrack (dihedral)": "backtrack (defaults)",
                        "backtrack (defaults, parallel)": "none", RECIPE: "none", TARGETS: "none"}[c]
                if prev in recs and recs[prev].get("ok"):
                    v0 = q(recs[prev], "volume_per_subdomain") or {}
                    v1 = q(r, "volume_per_subdomain") or {}
                    tot = sum(abs(v) for v in v0.values()) or 1.0
                    d = max((abs(v1.get(k, 0.0) - v0.get(k, 0.0)) for k in set(v0) | set(v1)), default=0.0) / tot
                    volume_checks.append((inp, c, d))
        md.append(f"Extra figures ({inp})\n\n" + md_table(
            ["Configuration", "cells", "% α<0.1", "min dih (°)", "max dih (°)", "<10°", "<15°", "<20°",
             "regions tried / accepted / refused", "time (s)", "CPU (s)", "peak Δ (MB)",
             "volume change per subdomain (of the total)", "return code"], t3))
        png = histogram_png(results, "histogram_" + slug(inp), inp, recs, MESH3_ORDER)
        if png:
            md.append(f"![alpha histogram of {inp}]({png})\n")

        # Targets, for the defaults and for the recipe (the defaults with raised rounds).
        ope = recs.get("odt+perturb+exude")
        for cfg_name, bt in (("defaults", recs.get("backtrack (defaults)")), ("recipe", recs.get(RECIPE))):
          tag = lambda t: f"{t} [{cfg_name}]"
          if bt and bt.get("ok") and ope and ope.get("ok"):
              fb, fo = flat(bt), flat(ope)
              verdicts.append((inp, tag("no cell under 15° (aim 20°)"), fb["dihedral_below_15"] == 0,
                               f"min dihedral {fmt(fb['min_dihedral_deg'], 2)}°, {fb['dihedral_below_15']} cells < 15°, {fb['dihedral_below_20']} < 20°"))
              allowed = ""
              if bt.get("boundary_alpha_bound") is not None:
                  allowed = (f" (the boundary triangles allow at most {fmt(bt['boundary_alpha_bound'], 4)}; "
                             f"{bt['boundary_triangles_below_035']} boundary triangles allow less than 0.35)")
              verdicts.append((inp, tag("min α ≥ 0.35"), fb["radius_ratio_min"] >= 0.35, f"min α {fmt(fb['radius_ratio_min'], 4)}{allowed}"))
              verdicts.append((inp, tag("fewer cells < 20° than ODT+perturb+exude"), fb["dihedral_below_20"] < fo["dihedral_below_20"],
                               f"{fb['dihedral_below_20']} vs {fo['dihedral_below_20']}"))
              growth = 100.0 * (fb["cells"] - bt["input_cells"]) / bt["input_cells"]
              verdicts.append((inp, tag("≤ 10% more cells than the input"), growth <= 10.0, f"{growth:+.1f}% ({bt['input_cells']} → {fb['cells']})"))
              cpu = lambda r: r.get("cpu_step") if r.get("cpu_step") is not None else r.get("time_step")
              ope_cpu = sum(cpu(recs[c]) or 0 for c in ("odt", "odt+perturb", "odt+perturb+exude") if c in recs)
              verdicts.append((inp, tag("time ≤ ODT+perturb+exude (CPU)"), cpu(bt) <= ope_cpu,
                               f"CPU {fmt(cpu(bt), 2)} s vs {fmt(ope_cpu, 2)} s (wall {fmt(bt['time_step'], 2)} s vs {fmt(ope['time_chain'], 2)} s)"))
              for peer in (("perturb", "exude") if cfg_name == "defaults" else ()):
                  p = recs.get(peer)
                  if p and p.get("ok"):
                      fp = flat(p)
                      ok = cpu(bt) < cpu(p) and fb["alpha_below_0.1"] <= fp["alpha_below_0.1"]
                      tie = " (a tie at 0 counts as met)" if fb["alpha_below_0.1"] == fp["alpha_below_0.1"] == 0 else ""
                      verdicts.append((inp, tag(f"faster than {peer} with fewer cells α<0.1"), ok,
                                       f"CPU {fmt(cpu(bt), 2)} s vs {fmt(cpu(p), 2)} s (wall {fmt(bt['time_step'], 2)} vs {fmt(p['time_step'], 2)}); "
                                       f"α<0.1: {fb['alpha_below_0.1']} vs {fp['alpha_below_0.1']}{tie}"))
              if bt.get("bt_number_of_regions_tried") and cfg_name == "defaults":
                  per = cpu(bt) / bt["bt_number_of_regions_tried"]
                  verdicts.append((inp, tag("≤ 80 µs per region (1000× faster than the paper's 80 ms)"), per <= 80e-6,
                                   f"{per * 1e6:.0f} µs CPU per region tried ({bt['time_step'] / bt['bt_number_of_regions_tried'] * 1e6:.0f} µs wall)"))

        tol = recs.get(TOLERANCE)
        if tol and tol.get("ok"):
            f = flat(tol)
            cpu_t = tol.get("cpu_step") if tol.get("cpu_step") is not None else tol.get("time_step")
            growth = 100.0 * (f["cells"] - tol["input_cells"]) / tol["input_cells"]
            v0 = q(recs["none"], "volume_per_subdomain") or {} if "none" in recs else {}
            v1 = q(tol, "volume_per_subdomain") or {}
            dv = max((abs(v1.get(k, 0.0) - v0.get(k, 0.0)) / (abs(v0.get(k, 0.0)) or 1.0) for k in set(v0) | set(v1)),
                     default=0.0)
            kept = recs.get(RECIPE)
            kept_text = (f"{fmt(flat(kept)['min_dihedral_deg'], 2)}° / {fmt(flat(kept)['radius_ratio_min'], 3)}"
                         if kept and kept.get("ok") else "-")
            tag = lambda t: f"{t} [boundary tolerance 1e-3, raised to 0.5]"
            verdicts.append((inp, tag("min dihedral ≥ 30° and min radius ratio ≥ 0.40"),
                             f["min_dihedral_deg"] >= 30.0 and f["radius_ratio_min"] >= 0.40,
                             f"min dihedral {fmt(f['min_dihedral_deg'], 2)}°, min radius ratio {fmt(f['radius_ratio_min'], 3)}"))
            tolerance_rows.append([inp, fmt(f["min_dihedral_deg"], 2), fmt(f["max_dihedral_deg"], 2),
                                   fmt(f["radius_ratio_min"], 3), f"{growth:+.1f}%",
                                   tol.get("bt_number_of_boundary_vertex_moves", "-"), f"{dv:.1e}", fmt(cpu_t, 2),
                                   kept_text])

        bt = recs.get(TARGETS)
        if bt and bt.get("ok") and ope and ope.get("ok"):
            cpu = lambda r: r.get("cpu_step") if r.get("cpu_step") is not None else r.get("time_step")
            ope_cpu = sum(cpu(recs[c]) or 0 for c in ("odt", "odt+perturb", "odt+perturb+exude") if c in recs)
            target_rows.append(target_row(inp, bt, "ODT+perturb+exude", ope_cpu))

    if volume_checks:
        worst = max(volume_checks, key=lambda x: x[2])
        verdicts.append(("all Mesh_3 inputs", "back-tracking keeps the volume of every subdomain", worst[2] < 1e-9,
                         f"largest relative change {worst[2]:.1e} ({worst[0]}, {worst[1]})"))

    # --- TetGen meshes ---------------------------------------------------------------------------
    tg_inputs = [k[1] for k in by if k[0] == "tetgen"]
    if tg_inputs:
        md.append("## TetGen meshes\n")
        md.append("TetGen 1.5 tetrahedralizes CGAL's surfaces (`-pgYQ`: no quality, many slivers; `-pq1.414gYQ`: "
                  "a quality mesh); the `.mesh` file is read by the package's MEDIT reader "
                  "(`CGAL::Mesh_backtracking::IO::read_medit_file()` and `Medit_triangulation_3`, whose constraint "
                  "maps are passed to the optimizer). Peers: TetGen's optimizer on the existing mesh "
                  "(`tetgen -rYq1000O9/7gQ` on `.node/.ele/.face`; the time is the whole program with its I/O and "
                  "its memory is the whole process), Gmsh 4.8.4's optimizer through its C++ API "
                  "(`gmsh::model::mesh::optimize(\"\", true, 1)` after `gmsh::open()` of the mesh with its boundary "
                  "triangles). *Boundary kept*: the boundary triangles, as coordinate triples, are exactly those of "
                  "the input.\n")
        for inp in tg_inputs:
            recs = by[("tetgen", inp)]
            base = recs.get("none", {})
            md.append(f"### {inp}\n")
            md.append(f"`{base.get('criteria', '-')}`: {base.get('input_cells', '-')} cells, "
                      f"{base.get('boundary_triangles_before', '-')} boundary triangles.\n")
            rows_ = []
            for c in TETGEN_ORDER:
                r = recs.get(c)
                if r is None:
                    continue
                if not r.get("ok"):
                    rows_.append([c, "failed: " + r.get("error", "?")] + [""] * 11)
                    continue
                f = flat(r)
                reg = "-"
                if "bt_number_of_regions_tried" in r:
                    reg = f"{r['bt_number_of_regions_tried']} / {r['bt_number_of_regions_remeshed']} / {r['bt_regions_refused']}"
                rows_.append([c, f["cells"], fmt(f["radius_ratio_avg"], 4), fmt(f["radius_ratio_min"], 4), fmt(f["radius_ratio_max"], 4),
                              fmt(f["percent_alpha_below_0.1"], 2), fmt(f["min_dihedral_deg"], 2), fmt(f["max_dihedral_deg"], 2),
                              f"{f['dihedral_below_15']} ({r.get('dihedral_below_15_with_boundary_facet', '-')} / {r.get('dihedral_below_15_all_vertices_on_boundary', '-')})",
                              f["dihedral_below_20"], reg, fmt(r.get("time_step"), 3),
                              fmt(mb(r.get("peak_delta_kb") if "peak_delta_kb" in r else r.get("peak_kb")), 1)
                              + (" (process)" if r.get("peak_is_whole_process") else ""),
                              "yes" if r.get("boundary_kept") else f"no ({r.get('boundary_triangles_missing')} missing)"])
            md.append(md_table(["Procedure", "# Elements", "α avg", "α min", "α max", "% α<0.1", "min dih (°)", "max dih (°)",
                                "<15° (with a boundary facet / 4 boundary vertices)", "<20°", "regions tried / accepted / refused",
                                "time (s)", "peak Δ (MB)", "boundary kept"], rows_))
            png = histogram_png(results, "histogram_" + slug(inp), inp, recs, TETGEN_ORDER)
            if png:
                md.append(f"![alpha histogram of {inp}]({png})\n")
            bt = recs.get("backtrack (defaults)")
            if bt and bt.get("ok") and "pY" in inp and "q" not in inp.split("tetgen")[-1]:
                f = flat(bt)
                allows_alpha = allows_angle = ""
                if bt.get("boundary_alpha_bound") is not None:
                    allows_alpha = (f"; {bt['boundary_triangles_alpha_below_01']} of the {bt.get('boundary_triangles_before')} boundary "
                                    f"triangles carry no tetrahedron with α ≥ 0.1 (the boundary allows at most α "
                                    f"{fmt(bt['boundary_alpha_bound'], 4)})")
                    allows_angle = (f"; {bt['boundary_triangles_dihedral_below_15']} boundary triangles carry no tetrahedron "
                                    f"with a minimum dihedral angle ≥ 15° (the boundary allows at most "
                                    f"{fmt(bt['boundary_dihedral_bound'], 2)}°)")
                verdicts.append((inp, "< 0.5% cells with α < 0.1", f["percent_alpha_below_0.1"] < 0.5,
                                 f"{fmt(f['percent_alpha_below_0.1'], 2)}% ({f['alpha_below_0.1']} cells){allows_alpha}"))
                nb = bt.get("dihedral_below_15_all_vertices_on_boundary")
                nf = bt.get("dihedral_below_15_with_boundary_facet")
                verdicts.append((inp, "min dihedral ≥ 15° (where the boundary allows)", f["dihedral_below_15"] == 0,
                                 f"min dihedral {fmt(f['min_dihedral_deg'], 2)}°, {f['dihedral_below_15']} cells < 15° "
                                 f"({nf} with a boundary facet, {nb} with 4 boundary vertices){allows_angle}"))
            bt = recs.get(TARGETS)
            peer = recs.get("tetgen -rYq1000O9/7")
            if bt and bt.get("ok"):
                peer_cpu = (peer.get("cpu_step") or peer.get("time_step")) if peer and peer.get("ok") else None
                target_rows.append(target_row(inp, bt, "TetGen's optimizer", peer_cpu))
            bt = recs.get("backtrack (defaults)")
            if bt and bt.get("ok") and "pY" in inp and "q" not in inp.split("tetgen")[-1]:
                rc = recs.get("backtrack+backtrack (dihedral)")
                if rc and rc.get("ok"):
                    fr = flat(rc)
                    verdicts.append((inp, "angle-only recipe: < 0.5% α < 0.1 and min dihedral ≥ 15°",
                                     fr["percent_alpha_below_0.1"] < 0.5 and fr["dihedral_below_15"] == 0,
                                     f"{fmt(fr['percent_alpha_below_0.1'], 3)}% α<0.1 ({fr['alpha_below_0.1']} cells), min dihedral "
                                     f"{fmt(fr['min_dihedral_deg'], 2)}°, {fr['dihedral_below_15']} cells < 15°, {fr['cells']} cells, "
                                     f"{fmt(rc.get('time_step'), 2)} s"))

    # --- Scaling ---------------------------------------------------------------------------------
    sc = sorted((k[1] for k in by if k[0] == "scaling"), key=lambda s: by[("scaling", s)].get("floor", {}).get("input_cells", 0))
    if sc:
        md.append("## Scaling (implicit sphere)\n")
        md.append("The unit sphere meshed by `make_mesh_3` (no perturbation, no exudation) at several sizes. *Floor*: one "
                  "pass computing the default quality measure (`Dihedral_and_radius_ratio_3`) of every cell in the complex "
                  "(best of 3). *Bound*: 2 × floor + 20 µs per region tried. *µs/region*: (wall time − initial scan) / regions "
                  "tried; the CPU time is in its own column. perturb and exude are time-limited (see the parameters in `results.csv`).\n")
        rows_ = []
        series = {"floor (quality of every cell)": [], "backtrack (defaults)": [], "backtrack (paper settings)": [],
                  "perturb_mesh_3": [], "exude_mesh_3": []}
        mem_rows = []
        for inp in sc:
            recs = by[("scaling", inp)]
            fl = recs.get("floor", {})
            bt = recs.get("backtrack (defaults)", {})
            bp = recs.get("backtrack (paper settings)", {})
            pe = recs.get("perturb", {})
            ex = recs.get("exude", {})
            cells = fl.get("input_cells") or bt.get("input_cells")
            ft = fl.get("time_step")
            tried = bt.get("bt_number_of_regions_tried") or 0
            bound = 2 * ft + 20e-6 * tried if ft is not None else None
            per_region = (bt["time_step"] - bt.get("bt_scan_time", 0)) / tried if tried else None
            rows_.append([cells, fmt(fl.get("generation_time"), 1), fmt(ft, 4), fmt(cells / ft if ft else None, 0),
                          fmt(bt.get("time_step"), 3), fmt(bt.get("cpu_step"), 3), fmt(bt.get("bt_scan_time"), 4), tried,
                          fmt(per_region * 1e6 if per_region else None, 0), fmt(tried / bt["time_step"] if tried else None, 0),
                          fmt(bound, 3), "yes" if bound is not None and bt.get("cpu_step", bt.get("time_step", 1e9)) <= bound else "no",
                          fmt(mb(bt.get("peak_delta_kb")), 1), bt.get("bt_largest_cavity", "-"),
                          fmt(bp.get("time_step"), 3),
                          fmt(pe.get("time_step"), 2) + (" (limit)" if pe.get("return_code") == "TIME_LIMIT_REACHED" else ""),
                          fmt(ex.get("time_step"), 2) + (" (limit)" if ex.get("return_code") == "TIME_LIMIT_REACHED" else "")])
            for name, r in (("floor (quality of every cell)", fl), ("backtrack (defaults)", bt), ("backtrack (paper settings)", bp),
                            ("perturb_mesh_3", pe), ("exude_mesh_3", ex)):
                if r.get("ok") and r.get("time_step"):
                    series[name].append((cells, r.get("cpu_step") or r["time_step"]))
            grown = (q(bt, "number_of_elements") or 0) - (bt.get("input_cells") or 0)
            mem_rows.append((cells, bt.get("peak_delta_kb"), bt.get("bt_largest_cavity"), fl.get("mesh_rss_kb"),
                             grown, bt.get("bt_number_of_ill_shaped_elements")))
            if bound is not None and bt.get("ok"):
                btc = bt.get("cpu_step", bt["time_step"])
                verdicts.append((inp, "back-tracking ≤ 2 × floor + 20 µs/region (CPU)", btc <= bound,
                                 f"CPU {fmt(btc, 3)} s (wall {fmt(bt['time_step'], 3)} s) vs bound {fmt(bound, 3)} s "
                                 f"(floor {fmt(ft, 4)} s, {tried} regions): {btc / bound:.1f}× the bound"))
        md.append(md_table(["cells", "meshing (s)", "floor (s)", "cells/s scanned", "backtrack (s)", "backtrack CPU (s)", "its scan (s)", "regions tried",
                            "µs/region (wall)", "regions/s (wall)", "bound (s)", "CPU within bound", "peak Δ (MB)", "largest cavity",
                            "backtrack paper (s)", "perturb (s)", "exude (s)"], rows_))
        exps = []
        for name, pts in series.items():
            e = fit_exponent(pts)
            exps.append([name, fmt(e, 2) if e is not None else "-", len(pts)])
        md.append("Exponent of CPU time vs cells (least squares on log-log; floor: wall-clock, best of 3):\n\n" + md_table(["step", "exponent", "points"], exps))
        png = scaling_png(results, {k: v for k, v in series.items() if v})
        md.append(f"![scaling]({png})\n")
        # Memory target: compare the smallest and largest runs.
        mem_rows = [m for m in mem_rows if m[1] is not None]
        if len(mem_rows) >= 2:
            lines_ = []
            for c, m, l, r, g, ill in mem_rows:
                per = f", {m * 1024 / g:.0f} bytes per net new cell" if g and g > 0 else ""
                lines_.append(f"- {c} cells (mesh {fmt(mb(r), 0)} MB): peak Δ {fmt(mb(m), 1)} MB; largest cavity {l} cells; "
                              f"{ill} ill-shaped cells queued; {g:+d} cells{per}")
            md.append("Extra memory of back-tracking (peak Δ includes the new cells, which Compact_container allocates in "
                      "blocks that grow with the container):\n\n" + "\n".join(lines_) + "\n")
            (c0, m0, l0, r0, g0, i0), (c1, m1, l1, r1, g1, i1) = mem_rows[0], mem_rows[-1]
            verdicts.append(("scaling", "extra memory bounded by the largest cavity (smallest vs largest run)",
                             m1 is not None and m0 is not None and m1 <= max(4 * m0, m0 + 4096),
                             f"{fmt(mb(m0), 1)} MB → {fmt(mb(m1), 1)} MB for {c1 / c0:.0f}× the cells (largest cavity {l0} → {l1}; "
                             f"the growth follows the {i1} queued cells and {g1:+d} new cells)"))

    # --- Parallel mode -----------------------------------------------------------------------------
    par_rows = []
    for key in by:
        group, inp = key
        recs = by[key]
        seq, par = recs.get("backtrack (defaults)"), recs.get("backtrack (defaults, parallel)")
        if not (seq and seq.get("ok") and par and par.get("ok")):
            continue
        fs_, fp_ = flat(seq), flat(par)
        threads = re.search(r"(\d+) threads", par.get("parameters", ""))
        speedup = seq["time_step"] / par["time_step"] if par.get("time_step") else None
        par_rows.append([group, inp, threads.group(1) if threads else "-",
                         fmt(seq.get("time_step"), 3), fmt(par.get("time_step"), 3), f"{speedup:.2f}×" if speedup else "-",
                         fmt(seq.get("cpu_step"), 3), fmt(par.get("cpu_step"), 3), par.get("bt_number_of_regions_postponed", "-"),
                         f"{seq.get('bt_number_of_regions_tried', '-')} / {par.get('bt_number_of_regions_tried', '-')}",
                         f"{fs_['cells']} / {fp_['cells']}",
                         f"{fmt(fs_['min_dihedral_deg'], 2)} / {fmt(fp_['min_dihedral_deg'], 2)}",
                         f"{fs_['dihedral_below_20']} / {fp_['dihedral_below_20']}",
                         f"{fmt(fs_['radius_ratio_min'], 4)} / {fmt(fp_['radius_ratio_min'], 4)}",
                         f"{fmt(fs_['percent_alpha_below_0.1'], 2)} / {fmt(fp_['percent_alpha_below_0.1'], 2)}"])
        if speedup:
            # The same quality: a minimum dihedral angle within 1 degree of the sequential run's (or
            # better), and no more cells with α < 0.1 or under 15° than it leaves, give or take 5%
            # and one cell.
            same = (fp_["min_dihedral_deg"] >= fs_["min_dihedral_deg"] - 1.0
                    and fp_["alpha_below_0.1"] <= 1.05 * fs_["alpha_below_0.1"] + 1
                    and fp_["dihedral_below_15"] <= 1.05 * fs_["dihedral_below_15"] + 1)
            verdicts.append((f"{inp} ({group})", "parallel mode: the quality of the sequential run", same,
                             f"min dihedral {fmt(fp_['min_dihedral_deg'], 2)}° vs {fmt(fs_['min_dihedral_deg'], 2)}°, "
                             f"cells α<0.1 {fp_['alpha_below_0.1']} vs {fs_['alpha_below_0.1']}, "
                             f"cells < 15° {fp_['dihedral_below_15']} vs {fs_['dihedral_below_15']}, "
                             f"cells < 20° {fp_['dihedral_below_20']} vs {fs_['dihedral_below_20']}"))
            verdicts.append((f"{inp} ({group})", "parallel mode: faster than the sequential run (wall)", speedup > 1.0,
                             f"{speedup:.2f}× on {threads.group(1) if threads else '?'} threads "
                             f"({fmt(par['time_step'], 3)} s vs {fmt(seq['time_step'], 3)} s)"))
    if par_rows:
        md.append("## Parallel mode\n")
        md.append("`backtrack_optimize_mesh_3<CGAL::Parallel_tag>()` with the defaults, against the sequential run with "
                  "the defaults, each on a copy of the same input in its own process, one after the other. Each figure "
                  "pair is sequential / parallel. *Postponed*: regions grown concurrently and put back in the queue because "
                  "an earlier region of their batch changed them. The quality target: a minimum dihedral angle within 1° of "
                  "the sequential run's (or better), and no more cells with α < 0.1 or under 15°, give or take 5% and one "
                  "cell.\n")
        md.append(md_table(["group", "input", "threads", "wall seq. (s)", "wall par. (s)", "speed-up", "CPU seq. (s)",
                            "CPU par. (s)", "postponed", "regions tried", "cells", "min dih (°)", "cells < 20°", "α min",
                            "% α<0.1"], par_rows))

    # --- Profile ---------------------------------------------------------------------------------
    top = profile_top(os.path.join(results, "perf-report.txt"))
    if top:
        with open(os.path.join(results, "profile.txt"), "w") as f:
            for p, kind, s in top:
                f.write(f"{p:6.2f}%  {kind:6s}  {s}\n")
        md.append("## Profile of the hot path\n")
        md.append("`perf record -g` attached to back-tracking (defaults) on the profiled scaling mesh; self time "
                  "(`perf report --no-children --sort symbol`), template arguments removed:\n")
        md.append(md_table(["self %", "where", "function"], [[f"{p:.2f}", k, "`" + s.replace("|", "\\|") + "`"] for p, k, s in top]))
        md.append("(The program is built without frame pointers, so inclusive times are not reliable and are not shown.)\n")

    # --- Targets ---------------------------------------------------------------------------------
    if tolerance_rows:
        md.insert(4, "## The boundary within a tolerance\n\n"
                     "`final_quality_threshold(0.5).boundary_mode(Boundary_mode::TOLERANCE).boundary_tolerance(1e-3)` "
                     "on every Mesh_3 input: the vertices inside a surface patch may move on the input patch, every "
                     "facet at a moved vertex within 1e-3 of the diagonal of the input patch (features and corners "
                     "stay). The smallest and largest dihedral angles, the smallest radius ratio, the change in "
                     "cells, the boundary vertex moves, the largest relative change of a subdomain's volume, the "
                     "CPU time, and, for comparison, the smallest dihedral angle and radius ratio of the recipe "
                     "with the boundary kept (`final_quality_threshold(0.4)`).\n\n" +
                  md_table(["input", "min dih (°)", "max dih (°)", "min α", "cells", "moves", "volume change",
                            "CPU (s)", "kept, raised to 0.4"], tolerance_rows))
    if target_rows:
        md.insert(4, "## The dihedral targets, 30° and 140°, with the boundary kept\n\n"
                     "`target_minimum_dihedral_angle(30).target_maximum_dihedral_angle(140)` on every Mesh_3 and "
                     "TetGen input: the smallest and largest dihedral angles, the smallest radius ratio, the change "
                     "in cells from the input, the cells left outside the targets, the CPU time and its ratio to "
                     "CGAL's ODT+perturb+exude on the same mesh in the same run (TetGen's optimizer for the TetGen "
                     "meshes, for which CGAL's optimizers have no domain), and the smallest dihedral angle the kept "
                     "boundary allows (the smaller of the best minimum dihedral angle of a tetrahedron on each "
                     "boundary triangle and of the sharpest wedge in which a subdomain meets itself along a "
                     "boundary edge).\n\n" +
                  md_table(["input", "min dih (°)", "max dih (°)", "min α", "cells", "left", "CPU (s)", "CPU ratio",
                            "boundary allows (°)"], target_rows))
    if verdicts:
        md.insert(4, "## Targets\n\n" + md_table(["input", "target", "met", "figure"],
                                                 [[i, t, "n/a" if m is None else ("yes" if m else "**no**"), f]
                                                  for i, t, m, f in verdicts]))

    with open(os.path.join(results, "RESULTS.md"), "w") as f:
        f.write("\n".join(md))


if __name__ == "__main__":
    main()
