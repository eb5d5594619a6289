#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs each libFuzzer target for SECONDS, JOBS at a time, on its seeds
# (seeds.txt) and what earlier runs found (BUILD/corpus/TARGET), and fails if
# any target crashed, hung or ran out of memory; the input that did it is
# left in BUILD/artifacts/TARGET/ (keep it in tests/fuzz/regressions/TARGET/
# once fixed). Prints each target's executions.
#   run.sh BUILD SECONDS JOBS TARGET...
set -uo pipefail
build=$1 seconds=$2 jobs=$3
shift 3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
cd "$repo"
run_one() {
  local target=$1
  local seeds
  seeds=$(awk -v t="$target" '$1 == t { $1 = ""; print }' "$here/seeds.txt")
  local extra=""
  [ -d "$here/regressions/$target" ] && extra="$here/regressions/$target"
  mkdir -p "$build/corpus/$target" "$build/artifacts/$target"
  # shellcheck disable=SC2086
  "$build/bin/$target" "$build/corpus/$target" $seeds $extra -max_total_time="$seconds" -timeout=20 \
      -rss_limit_mb=2048 -max_len=131072 -print_final_stats=1 -artifact_prefix="$build/artifacts/$target/" \
      > "$build/$target.log" 2>&1
  local rc=$?
  local execs
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/$target.log" | grep -o '[0-9]*$')
  if [ $rc -eq 0 ]; then
    echo "fuzz: $target: ${execs:-?} executions in ${seconds} s, no finding (corpus $(ls "$build/corpus/$target" | wc -l) files)"
  else
    echo "fuzz: $target: FOUND A PROBLEM (exit $rc), input in $build/artifacts/$target/:"
    grep -E 'ERROR|SUMMARY|what\(\)|Test unit written' "$build/$target.log" | head -8
  fi
  return $rc
}
failed=0
pids=()
names=()
for target in "$@"; do
  run_one "$target" &
  pids+=($!)
  names+=("$target")
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
[ $failed -eq 0 ] || exit 1
echo "fuzz: all targets ran without a finding"
