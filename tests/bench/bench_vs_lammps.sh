#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ovaldem's solver beside its performance peer, LAMMPS (tests/peers/lammps,
# gran/hooke/history), on the same 1000-disk deposition and constant-volume
# shear stages, one after the other on this machine, on 1 and 2 cores; then
# the oval/disk ratio of a settled bed. Prints a Markdown table of both and
# their ratios. Not part of CI (about 5 minutes on 2 cores).
#   bash tests/bench/bench_vs_lammps.sh [PEER_DIR]    default PEER_DIR: tests/peers/lammps
# REPS (default 1) repeats each run; medians are reported. WORK (default
# /tmp/ovaldem_vs_lammps) keeps the logs.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"  # the repository
peer="$(cd "${1:-$here/tests/peers/lammps}" && pwd)"
work="${WORK:-/tmp/ovaldem_vs_lammps}"
reps="${REPS:-1}"
mkdir -p "$work"

bash "$here/build.sh" >/dev/null
echo "bench_vs_lammps: LAMMPS peer ($peer), $reps repetition(s), 1 and 2 MPI ranks" >&2
WORK="$work/lammps" REPS="$reps" MODELS=hooke NPS="1 2" bash "$peer/run.sh" >"$work/lammps.out" 2>&1
echo "bench_vs_lammps: ovaldem bench_solver" >&2
"$here/build/bin/bench_solver" \
  --benchmark_filter='BM_(Deposition|Shear)/disks|BM_SettledBed' \
  --benchmark_repetitions="$reps" --benchmark_format=json --benchmark_out="$work/ovaldem.json" \
  --benchmark_out_format=json >/dev/null

python3 - "$work" <<'PY'
import glob, json, os, re, statistics, sys
work = sys.argv[1]
loop = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
lammps = {}
for path in glob.glob(os.path.join(work, "lammps", "log.*.hooke.np*.r*")):
    stage, _, ranks, _ = os.path.basename(path)[4:].split(".")
    rate = None
    for line in open(path):
        m = loop.match(line)
        if m and int(m.group(3)) > 0:  # the timed run (setup excluded)
            t, steps, atoms = float(m.group(1)), int(m.group(3)), int(m.group(4))
            rate = atoms * steps / t / 1e6
    if rate:
        lammps.setdefault((stage, int(ranks[2:])), []).append(rate)
ours = {}
for b in json.load(open(os.path.join(work, "ovaldem.json")))["benchmarks"]:
    if b.get("run_type") != "iteration":
        continue
    m = re.match(r"BM_(\w+)/(\w+)/threads:(\d+)", b["name"])
    ours.setdefault((m.group(1), m.group(2), int(m.group(3))), []).append(b["items_per_second"] / 1e6)
med = lambda v: statistics.median(v) if v else float("nan")
print("| stage (1000 disks, Table 1) | ovaldem 1 thread | LAMMPS 1 rank | ratio | ovaldem 2 threads | LAMMPS 2 ranks | ratio |")
print("|---|---|---|---|---|---|---|")
for stage, bench, label in (("deposit", "Deposition", "free-fall deposition, 200k steps"),
                            ("shear", "Shear", "constant-volume shear, 50 kPa, 1 /s")):
    row = [label]
    for n in (1, 2):
        o, l = med(ours.get((bench, "disks", n), [])), med(lammps.get((stage, n), []))
        row += ["%.1f M/s" % o, "%.1f M/s" % l, "%.2fx" % (o / l)]
    print("| " + " | ".join(row) + " |")
print()
print("| settled bed, 1000 elements | 1 thread | 2 threads |")
print("|---|---|---|")
for shape in ("disks", "ovals"):
    print("| %s | %.1f M/s | %.1f M/s |" % (shape, med(ours.get(("SettledBed", shape, 1), [])),
                                         med(ours.get(("SettledBed", shape, 2), []))))
for n in (1, 2):
    d, o = med(ours.get(("SettledBed", "disks", n), [])), med(ours.get(("SettledBed", "ovals", n), []))
    print("\nOvals cost %.2fx disks per step on %d thread%s." % (d / o, n, "s" if n > 1 else ""), end="")
print()
PY
