#!/usr/bin/env bash
# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The benchmark of the Mesh_backtracking package, in one command:
#
#   benchmark/Mesh_backtracking/run_benchmark.sh [--quick] [--with-4m] [--build-dir DIR] [--results DIR]
#
# configures and builds the benchmark program (CMake, Release, -O3,
# -DMESH_BACKTRACKING_BUILD_BENCHMARK=ON, one job), makes every input itself (make_mesh_3 on
# CGAL's data, TetGen on the same surfaces), runs every configuration and peer, and writes
# RESULTS.md, results.csv, results.json, the pictures and the raw records into the results
# folder: benchmark/Mesh_backtracking/results/ (the committed one), or results-quick/ with
# --quick (smaller meshes and time limits, a few minutes, for smoke runs).
#
# Needs: cmake, g++, libcgal-dev and libcgal-demo (data), tetgen, gnuplot (gnuplot-nox), python3;
# optional: libgmsh-dev (Gmsh peer), linux-perf (profile).

set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
quick=0
with_4m=0
build_dir="$root/build-benchmark"
results=""
for arg in "$@"; do
  case "$arg" in
    --quick) quick=1 ;;
    --with-4m) with_4m=1 ;;
    --build-dir=*) build_dir="${arg#*=}" ;;
    --results=*) results="${arg#*=}" ;;
    -h|--help) sed -n '4,17p' "$0"; exit 0 ;;
    *) echo "unknown option $arg (see --help)" >&2; exit 2 ;;
  esac
done
if [ -z "$results" ]; then
  if [ $quick = 1 ]; then results="$here/results-quick"; else results="$here/results"; fi
fi
command_line="benchmark/Mesh_backtracking/run_benchmark.sh${*:+ $*}"

for tool in cmake g++ tetgen gnuplot python3; do
  command -v "$tool" >/dev/null || { echo "run_benchmark.sh: '$tool' is missing (see the header of this script)" >&2; exit 1; }
done

start=$(date +%s)
echo "== build ($build_dir)"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DMESH_BACKTRACKING_BUILD_BENCHMARK=ON \
  -DMESH_BACKTRACKING_BUILD_TESTS=OFF -DMESH_BACKTRACKING_BUILD_EXAMPLES=OFF -DBUILD_TESTING=OFF >/dev/null
cmake --build "$build_dir" --target mesh_backtracking_benchmark -j1
bench="$build_dir/benchmark/Mesh_backtracking/mesh_backtracking_benchmark"
data="$(sed -n 's/^MESH_BACKTRACKING_DATA_DIR:PATH=//p' "$build_dir/CMakeCache.txt")"
[ -d "$data/meshes" ] || { echo "run_benchmark.sh: no data folder ($data); install libcgal-demo" >&2; exit 1; }
build_time=$(( $(date +%s) - start ))

rm -rf "$results"
mkdir -p "$results/raw" "$results/work"
raw="$results/raw"

# --- Machine -----------------------------------------------------------------------------------
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "command: $command_line"
  echo "commit: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$root" diff --quiet HEAD -- include 2>/dev/null || echo ' (include/ modified)')"
  echo "CGAL: $(sed -n 's/^#define CGAL_VERSION \(.*\)$/\1/p' "$(sed -n 's/^CGAL_DIR:PATH=//p' "$build_dir/CMakeCache.txt")/../../../include/CGAL/version.h" 2>/dev/null || true)"
  echo "packages: $(dpkg-query -W -f='${Package} ${Version}; ' libcgal-dev tetgen libgmsh-dev gmsh 2>/dev/null || true)"
  echo "compiler: $(g++ --version | head -1), flags -O3 -DNDEBUG (CMAKE_BUILD_TYPE=Release)"
  echo "kernel: $(uname -sr)"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "memory: $(free -g | awk '/Mem:/ {print $2 " GiB"}')"
  echo "build time: ${build_time} s"
  echo "--- lscpu"
  lscpu
} > "$results/machine.txt"
# The CGAL version from the headers the build uses.
cgal_version="$(printf '#include <CGAL/version.h>\nCGAL_VERSION_STR\n' | g++ -E -P -x c++ - 2>/dev/null | tail -1 | tr -d '"')"
sed -i "s/^CGAL: .*/CGAL: ${cgal_version}/" "$results/machine.txt"

# --- Settings ----------------------------------------------------------------------------------
# Mesh_3 inputs: name and criteria facet_angle,facet_size,facet_distance,cell_radius_edge_ratio,
# cell_size[,edge_size] (about 40-50k cells each; --quick: about 6-10k).
if [ $quick = 1 ]; then
  inputs=(
    "elephant 25,0.035,0.004,3,0.035"
    "pinion 25,0.09,0.009,3,0.09"
    "fandisk 25,0.05,0.006,3,0.05,0.04"
    "horizons 25,0.12,0.012,3,0.12,0.09"
    "liver 30,10,4,3,10"
    "sphere 25,0.14,0.014,3,0.14")
  optimizer_limits=(--lloyd-odt-time-limit 10 --perturb-time-limit 10 --exude-time-limit 10)
  scaling_sizes=(0.123 0.0572)
  scaling_limits=(--perturb-time-limit 10 --exude-time-limit 10)
  profile_size=0.0572
  tetgen_inputs=(elephant pinion)
else
  inputs=(
    "elephant 25,0.018,0.002,3,0.018"
    "pinion 25,0.045,0.0045,3,0.045"
    "fandisk 25,0.025,0.004,3,0.025,0.02"
    "horizons 25,0.06,0.006,3,0.06,0.045"
    "liver 30,5.5,2.5,3,5.5"
    "sphere 25,0.075,0.0075,3,0.075")
  # Lloyd and ODT: CGAL's defaults but a time limit of 60 s; perturb and exude: CGAL's defaults.
  optimizer_limits=(--lloyd-odt-time-limit 60 --perturb-time-limit 0 --exude-time-limit 0)
  scaling_sizes=(0.123 0.0572 0.0266)
  [ $with_4m = 1 ] && scaling_sizes+=(0.0168)
  scaling_limits=(--perturb-time-limit 60 --exude-time-limit 60)
  profile_size=0.0572
  tetgen_inputs=(elephant pinion fandisk)
fi

# --- Mesh_3 inputs -----------------------------------------------------------------------------
for entry in "${inputs[@]}"; do
  set -- $entry
  echo "== Mesh_3 input $1 ($2)"
  "$bench" mesh3 --input "$1" --criteria "$2" --data "$data" --out "$raw/mesh3.jsonl" "${optimizer_limits[@]}" \
    2>&1 | tee -a "$results/log.txt"
done

# --- TetGen meshes and their peers -------------------------------------------------------------
for name in "${tetgen_inputs[@]}"; do
  for variant in "pY pgYQ" "pq1.414Y pq1.414gYQ"; do
    set -- $variant
    echo "== TetGen $name -$2"
    "$bench" tetgen --name "$name" --surface "$data/meshes/$name.off" --switches "$2" --label "$1" \
      --workdir "$results/work" --out "$raw/tetgen.jsonl" --tetgen-optimizer "Yq1000O9/7" --gmsh-niter 1 \
      2>&1 | tee -a "$results/log.txt"
  done
done

# --- Scaling run on the implicit sphere, with the profile of back-tracking -------------------
for h in "${scaling_sizes[@]}"; do
  echo "== scaling, cell size $h"
  perf_args=()
  if [ "$h" = "$profile_size" ] && command -v perf >/dev/null; then
    perf_args=(--perf-output "$results/work/perf.data")
  fi
  "$bench" scaling --cell-size "$h" --out "$raw/scaling.jsonl" "${scaling_limits[@]}" "${perf_args[@]}" \
    2>&1 | tee -a "$results/log.txt"
done
if [ -f "$results/work/perf.data" ]; then
  # The first entries only (template names are long).
  { perf report -i "$results/work/perf.data" --no-children --sort symbol -g none --stdio 2>/dev/null || true; } \
    | head -n 80 > "$results/perf-report.txt"
fi

# --- Report ------------------------------------------------------------------------------------
echo "total time: $(( $(date +%s) - start )) s" >> "$results/machine.txt"
python3 "$here/make_report.py" --results "$results" --command "$command_line"
rm -rf "$results/work"
echo "== done in $(( $(date +%s) - start )) s: $results/RESULTS.md"
