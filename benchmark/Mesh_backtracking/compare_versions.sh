#!/usr/bin/env bash
# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Two versions of the package side by side, on the same inputs, in one run:
#
#   benchmark/Mesh_backtracking/compare_versions.sh OLD_COMMIT [NEW_COMMIT] [--rounds N] [--quick]
#
# builds the command-line program `backtrack_mesh` at both commits (NEW_COMMIT: the working tree
# when not given), writes the inputs once (the Mesh_3 meshes of the benchmark, written by
# `mesh_backtracking_benchmark mesh3 --generate-only --write-medit`, and TetGen's `-pY` and
# `-pq1.414Y` meshes), then runs the two programs in turn, OLD then NEW, N times on each input
# (default 3), with the defaults. It prints, per input, the CPU time of each (the median of its
# runs), their ratio NEW/OLD, and the quality each leaves (cells, minimum dihedral angle, minimum
# radius ratio). Only ratios taken in one run mean something: the machine's speed varies.
# Needs what run_benchmark.sh needs (tetgen, libcgal-demo's data).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
old=""
new=""
rounds=3
quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --quick) quick=1; shift ;;
    -h|--help) sed -n '4,17p' "$0"; exit 0 ;;
    -*) echo "unknown option $1" >&2; exit 2 ;;
    *) if [ -z "$old" ]; then old="$1"; elif [ -z "$new" ]; then new="$1"; else echo "too many arguments" >&2; exit 2; fi; shift ;;
  esac
done
[ -n "$old" ] || { sed -n '4,17p' "$0" >&2; exit 2; }

work="$root/build-compare"
mkdir -p "$work"
data="$work/data"
if [ ! -d "$data/meshes" ]; then
  mkdir -p "$data"
  tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$data" --strip-components=1
fi

# A tree and a build of `backtrack_mesh` (and of the benchmark for NEW) per version.
build_version() { # name commit-or-empty
  local name="$1" commit="$2" src
  if [ -z "$commit" ]; then
    src="$root"
  else
    src="$work/src-$name"
    rm -rf "$src"
    mkdir -p "$src"
    git -C "$root" archive "$commit" | tar -x -C "$src"
  fi
  cmake -S "$src" -B "$work/build-$name" -DCMAKE_BUILD_TYPE=Release -DMESH_BACKTRACKING_BUILD_TESTS=OFF \
    -DMESH_BACKTRACKING_BUILD_BENCHMARK=$([ "$name" = new ] && echo ON || echo OFF) > "$work/configure-$name.log"
  cmake --build "$work/build-$name" -j2 --target backtrack_mesh > "$work/build-$name.log"
  find "$work/build-$name" -name backtrack_mesh -type f -perm -u+x | head -1
}
old_bin="$(build_version old "$old")"
new_bin="$(build_version new "$new")"
cmake --build "$work/build-new" -j2 --target mesh_backtracking_benchmark >> "$work/build-new.log"
bench="$(find "$work/build-new" -name mesh_backtracking_benchmark -type f -perm -u+x | head -1)"

# Inputs: the benchmark's Mesh_3 criteria (run_benchmark.sh), and TetGen.
inputs="$work/inputs"
mkdir -p "$inputs"
if [ $quick = 1 ]; then
  mesh3=("elephant 25,0.035,0.004,3,0.035" "pinion 25,0.09,0.009,3,0.09" "fandisk 25,0.05,0.006,3,0.05,0.04"
         "sphere 25,0.14,0.014,3,0.14")
  tetgen_inputs=(elephant)
else
  mesh3=("elephant 25,0.018,0.002,3,0.018" "pinion 25,0.045,0.0045,3,0.045" "fandisk 25,0.025,0.004,3,0.025,0.02"
         "horizons 25,0.06,0.006,3,0.06,0.045" "liver 30,5.5,2.5,3,5.5" "sphere 25,0.075,0.0075,3,0.075")
  tetgen_inputs=(elephant pinion fandisk)
fi
files=()
for entry in "${mesh3[@]}"; do
  set -- $entry
  f="$inputs/mesh3_$1.mesh"
  [ -f "$f" ] || "$bench" mesh3 --input "$1" --criteria "$2" --data "$data" --generate-only --write-medit "$f" > /dev/null
  files+=("$f")
done
for name in "${tetgen_inputs[@]}"; do
  for switches in pY pq1.414Y; do
    f="$inputs/tetgen_${name}_$switches.mesh"
    if [ ! -f "$f" ]; then
      cp "$data/meshes/$name.off" "$inputs/$name.off"
      tetgen -"${switches}gQ" "$inputs/$name.off" > /dev/null
      mv "$inputs/$name.1.mesh" "$f"
      rm -f "$inputs/$name".1.*
    fi
    files+=("$f")
  done
done

# The runs: OLD then NEW, `rounds` times; CPU seconds from /usr/bin/time, quality from the report.
quality() { # report.csv -> "cells min_dihedral min_alpha"
  /usr/bin/python3 - "$1" <<'EOF'
import csv, sys
rows = [r for r in csv.reader(open(sys.argv[1])) if r and r[0] == "after"]
get = lambda q, k: next(r[3] for r in rows if r[1] == q and r[2] == k)
print(get("number_of_elements", ""), "%.2f" % float(get("angle_degrees", "min")),
      "%.4f" % float(get("radius_ratio", "min")))
EOF
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
printf '%-28s %9s %9s %7s   %-32s %-32s\n' input old_cpu_s new_cpu_s ratio "old: cells min_dih min_alpha" "new: cells min_dih min_alpha"
for f in "${files[@]}"; do
  t_old=() t_new=()
  for r in $(seq "$rounds"); do
    for v in old new; do
      bin="$old_bin"; [ $v = new ] && bin="$new_bin"
      /usr/bin/time -f '%U %S' -o "$work/time.txt" "$bin" "$f" -o "$work/out-$v.mesh" --quiet \
        --report-csv "$work/report-$v.csv" > /dev/null 2>&1
      t=$(awk '{print $1 + $2}' "$work/time.txt")
      if [ $v = old ]; then t_old+=("$t"); else t_new+=("$t"); fi
    done
  done
  mo=$(median "${t_old[@]}"); mn=$(median "${t_new[@]}")
  printf '%-28s %9.2f %9.2f %7.3f   %-32s %-32s\n' "$(basename "$f" .mesh)" "$mo" "$mn" \
    "$(awk -v a="$mn" -v b="$mo" 'BEGIN {print (b > 0 ? a / b : 0)}')" \
    "$(quality "$work/report-old.csv")" "$(quality "$work/report-new.csv")"
done
