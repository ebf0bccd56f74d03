#!/usr/bin/env bash
# Copyright (c) 2026 The Mesh_backtracking project.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Runs each libFuzzer program of the package for a bounded time, the targets side by side, on a
# copy of the committed corpus and regression inputs (the repository is not modified), and prints
# the number of executions of each. Exits non-zero when a target fails: the failing input is then in
# BUILD_DIR/fuzz-run/<target>/artifacts/ and belongs in regressions/<target>/.
#
#   run_fuzzers.sh BUILD_DIR [SECONDS_PER_TARGET [SEED]]     (default 60 s, seed 0)
#
# SEED is libFuzzer's -seed: 0 lets libFuzzer pick one (each run explores anew); any other value
# makes the inputs tried in the given time the first ones of a fixed sequence (for a given build), so
# that a run is repeatable and a longer run with the same seed tries every input a shorter one does.
#
# BUILD_DIR is a build configured with Clang and -DMESH_BACKTRACKING_BUILD_FUZZERS=ON, where
# the targets fuzz_medit_reader and fuzz_optimizer were built.
set -euo pipefail

build="${1:?usage: run_fuzzers.sh BUILD_DIR [SECONDS_PER_TARGET]}"
seconds="${2:-60}"
seed="${3:-0}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$build/fuzz-run"
rm -rf "$work"

# run_target TARGET: one bounded libFuzzer run; its status is the target's.
run_target() {
  local target="$1" exe dir
  exe="$(find "$build" -type f -name "fuzz_$target" -perm -u+x | head -n 1)"
  if [ -z "$exe" ]; then
    echo "run_fuzzers: fuzz_$target not found in $build" >&2
    return 2
  fi
  dir="$work/$target"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  find "$here/corpus/$target" "$here/regressions/$target" -type f ! -name README.md -exec cp {} "$dir/corpus/" \;
  local dict=()
  if [ "$target" = medit_reader ]; then dict=(-dict="$here/medit.dict"); fi
  "$exe" -max_total_time="$seconds" -seed="$seed" -print_final_stats=1 -rss_limit_mb=4096 -timeout=60 \
    -artifact_prefix="$dir/artifacts/" "${dict[@]}" "$dir/corpus" > "$dir/log" 2>&1
}

# The targets run side by side (one core each), then their outcomes are reported in turn.
targets=(medit_reader optimizer)
pids=()
for target in "${targets[@]}"; do
  run_target "$target" &
  pids+=($!)
done
status=0
for i in "${!targets[@]}"; do
  target="${targets[$i]}"
  dir="$work/$target"
  if wait "${pids[$i]}"; then
    runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log")"
    added="$(sed -n 's/^stat::new_units_added: *//p' "$dir/log")"
    echo "fuzz_$target: ${runs:-?} executions in $seconds s (seed $seed), ${added:-?} new inputs, no failure"
  else
    status=1
    echo "fuzz_$target: FAILED; the input is in $dir/artifacts/; the end of the log:" >&2
    [ -f "$dir/log" ] && tail -n 60 "$dir/log" >&2
  fi
done
exit "$status"
