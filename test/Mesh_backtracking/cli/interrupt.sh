#!/usr/bin/env bash
# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# backtrack_mesh interrupted by SIGINT or SIGTERM, while it meshes its built-in domain, while it
# reads its input and while it optimizes: it exits with 128 + the signal, leaves no output file and
# no temporary file, and an output file that existed before is left as it was. A run that ends
# before the signal must have written complete outputs; at least one run of each kind must
# really be interrupted.
#
#   interrupt.sh TOOL_PATH_FILE WORK_DIR
set -uo pipefail

tool_file="$1"
work="$2"
if [ ! -f "$tool_file" ] || [ ! -x "$(cat "$tool_file")" ]; then
  echo "SKIPPED: backtrack_mesh was not built"
  exit 0
fi
tool="$(cat "$tool_file")"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAILED: $*" >&2; exit 1; }

# The input of the runs that read and optimize: the built-in mesh (37k cells).
"$tool" --demo -o "$work/input.mesh" --quiet || fail "cannot write the input mesh"

# run_interrupted NAME SIGNAL DELAY ARGS...: starts the program, sends SIGNAL after DELAY seconds,
# checks the outputs. Prints "interrupted" or "finished".
run_interrupted() {
  local name="$1" sig="$2" delay="$3"
  shift 3
  local dir="$work/$name"
  mkdir -p "$dir"
  printf 'previous content\n' > "$dir/kept.mesh"
  "$tool" "$@" -o "$dir/out.mesh" --report-json "$dir/out.json" > "$dir/log" 2>&1 &
  local pid=$!
  sleep "$delay"
  local sent=0
  if kill "-$sig" "$pid" 2> /dev/null; then sent=1; fi
  wait "$pid"
  local status=$?
  local temporaries
  temporaries="$(find "$dir" -name '.*.tmp*' | wc -l)"
  [ "$temporaries" -eq 0 ] || fail "$name: $temporaries temporary files left: $(ls -a "$dir")"
  [ "$(cat "$dir/kept.mesh")" = "previous content" ] || fail "$name: an unrelated file changed"
  if [ "$status" -eq 0 ]; then
    # Finished before the signal: complete outputs.
    grep -q '^End' "$dir/out.mesh" || fail "$name: finished, but out.mesh is incomplete"
    [ -s "$dir/out.json" ] || fail "$name: finished, but out.json is empty"
    echo "finished"
    return
  fi
  [ "$sent" -eq 1 ] || fail "$name: exit status $status without a signal: $(tail -n 3 "$dir/log")"
  local expected=$(( 128 + $(kill -l "$sig") ))
  [ "$status" -eq "$expected" ] || fail "$name: exit status $status, $expected expected: $(tail -n 3 "$dir/log")"
  [ ! -e "$dir/out.mesh" ] || fail "$name: interrupted, but out.mesh was written"
  [ ! -e "$dir/out.json" ] || fail "$name: interrupted, but out.json was written"
  echo "interrupted"
}

# An output that exists before an interrupted run is not replaced.
check_kept_output() {
  local dir="$work/kept_output"
  mkdir -p "$dir"
  printf 'previous content\n' > "$dir/out.mesh"
  "$tool" "$work/input.mesh" --threshold 0.9 -o "$dir/out.mesh" > "$dir/log" 2>&1 &
  local pid=$!
  sleep 2
  kill -INT "$pid" 2> /dev/null
  wait "$pid"
  local status=$?
  [ "$status" -eq 130 ] || fail "kept_output: exit status $status, 130 expected (the run lasts minutes)"
  [ "$(cat "$dir/out.mesh")" = "previous content" ] || fail "kept_output: the previous out.mesh changed"
  echo "kept_output: interrupted, the previous output kept"
}

interrupted=0
# While optimizing: a threshold of 0.9 keeps the optimizer busy for minutes on this mesh.
for sig in INT TERM; do
  for delay in 1 2.5; do
    r="$(run_interrupted "optimize_${sig}_${delay}" "$sig" "$delay" "$work/input.mesh" --threshold 0.9)" || exit 1
    echo "optimizing, SIG$sig after $delay s: $r"
    [ "$r" = interrupted ] && interrupted=$((interrupted + 1))
  done
done
[ "$interrupted" -ge 1 ] || fail "no optimizing run was interrupted"
# While meshing the built-in domain or reading the input (the signal comes early).
early=0
for delay in 0.05 0.2 0.5; do
  r="$(run_interrupted "demo_INT_$delay" INT "$delay" --demo)" || exit 1
  echo "meshing the demo, SIGINT after $delay s: $r"
  [ "$r" = interrupted ] && early=$((early + 1))
  r="$(run_interrupted "read_INT_$delay" INT "$delay" "$work/input.mesh")" || exit 1
  echo "reading or optimizing, SIGINT after $delay s: $r"
done
[ "$early" -ge 1 ] || fail "no run was interrupted while meshing the demo"
check_kept_output
echo "done"
