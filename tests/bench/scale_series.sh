#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The cost at scale with its spread: BM_Scale (bench_solver) in ROUNDS
# rounds, each round running every binary once in turn, so that the host's
# drift (20-30% over minutes on shared virtual cores) falls on all of them
# alike. Prints, per binary, the median ns per particle-step of each size
# and thread count with its range over the rounds, then the ratios a change
# at scale is judged by (each computed within a round, then the median and
# range of those): a size's cost over the 1000-element column's, and two
# threads' speed over one's. Not part of CI (about 1.5 minutes a round at
# the default sizes, 3 with 10^6).
#   bash tests/bench/scale_series.sh [ROUNDS]    default 5
# BINS (default build/bin/bench_solver) lists the binaries to alternate;
# SIZES (default "1000 100000") the element counts (1000 is always run:
# the ratios divide by it); SHAPE disks (default) or ovals; THREADS "1 2"
# by default. OVALDEM_SIMD passes through (e.g. avx2). WORK (default
# /tmp/ovaldem_scale_series) keeps each run's JSON.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
rounds="${1:-5}"
bins="${BINS:-$here/build/bin/bench_solver}"
sizes="${SIZES:-1000 100000}"
shape="${SHAPE:-disks}"
threads="${THREADS:-1 2}"
work="${WORK:-/tmp/ovaldem_scale_series}"
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "scale_series: ROUNDS must be a positive integer, not '$rounds'" >&2; exit 2; }
[[ "$shape" == disks || "$shape" == ovals ]] || { echo "scale_series: SHAPE must be disks or ovals, not '$shape'" >&2; exit 2; }
for b in $bins; do [[ -x "$b" ]] || { echo "scale_series: no benchmark binary at $b (bash build.sh first)" >&2; exit 2; }; done
sizes_re="$(echo 1000 $sizes | tr ' ' '\n' | sort -un | paste -sd'|')"
threads_re="$(echo $threads | tr ' ' '|')"
rm -rf "$work" && mkdir -p "$work"

for r in $(seq "$rounds"); do
  k=0
  for b in $bins; do
    echo "scale_series: round $r of $rounds, $b" >&2
    "$b" --benchmark_filter="BM_Scale/$shape/elements:($sizes_re)/threads:($threads_re)/" \
      --benchmark_format=json --benchmark_out="$work/round$r.bin$k.json" --benchmark_out_format=json >/dev/null
    k=$((k + 1))
  done
done

python3 - "$work" "$rounds" $bins <<'PY'
import json, re, statistics, sys
work, rounds, bins = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
# ns[k][r][(elements, threads)]: binary k's ns per particle-step in round r
ns = [[{} for _ in range(rounds)] for _ in bins]
for k in range(len(bins)):
    for r in range(rounds):
        for b in json.load(open(f"{work}/round{r + 1}.bin{k}.json"))["benchmarks"]:
            m = re.match(r"BM_Scale/\w+/elements:(\d+)/threads:(\d+)", b["name"])
            ns[k][r][(int(m.group(1)), int(m.group(2)))] = 1e9 / b["particle_steps_per_s"]
def spread(values):
    v = sorted(values)
    return "%.2f (%.2f-%.2f)" % (statistics.median(v), v[0], v[-1])
keys = sorted(ns[0][0])
print("ns per particle-step, median (range) over %d rounds" % rounds)
print("| binary | " + " | ".join("%d, %d thread%s" % (e, t, "s" if t > 1 else "") for e, t in keys) + " |")
print("|---|" + "---|" * len(keys))
for k, b in enumerate(bins):
    print("| %s | " % b + " | ".join(spread([ns[k][r][key] for r in range(rounds)]) for key in keys) + " |")
print()
print("ratios within a round, median (range)")
for k, b in enumerate(bins):
    for e, t in keys:
        if e != 1000 and (1000, t) in ns[k][0]:
            print("%s: %d / 1000 elements, %d thread%s: %s" % (b, e, t, "s" if t > 1 else "",
                  spread([ns[k][r][(e, t)] / ns[k][r][(1000, t)] for r in range(rounds)])))
        if t != 1 and (e, 1) in ns[k][0]:
            print("%s: %d threads over 1 at %d elements: %s" % (b, t, e,
                  spread([ns[k][r][(e, 1)] / ns[k][r][(e, t)] for r in range(rounds)])))
PY
