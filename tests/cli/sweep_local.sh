#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The local executor (issue 15): a point that fails is reported with its
# error and blocks nothing; running the study again skips what is done and
# leaves the failed point unless --retry-failed; sweep.csv, sweep.md,
# manifest.json and the sweep plot come out.
#   sweep_local.sh OVALDEM CASE.toml WORKDIR
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp "$case_file" base.toml
# Zipped: the first point cannot settle in 0.01 s and fails; the others run.
cat > study.toml <<'T'
name = "zipped"
base = "base.toml"
combine = "zip"
[axes]
"preparation.max_time" = [0.01, 3.0, 3.0]
seed = [1, 1, 2]
T
status=0; "$ovaldem" sweep study.toml --out s --jobs 2 > first.log 2>&1 || status=$?
cat first.log
[ $status -eq 1 ] || { echo "a study with a failed point exited $status"; exit 1; }
grep -q 'max_time-0.01_seed-1: failed: free fall did not settle within 0.01 s' first.log
grep -q '2/3 done, 0 running, 1 failed' first.log
python3 - s/manifest.json <<'PY'
import json, sys
points = json.load(open(sys.argv[1]))["points"]
failed = [p for p in points if p["state"] == "failed"]
assert len(failed) == 1 and failed[0]["error"].startswith("free fall did not settle"), failed
assert sum(p["state"] == "done" for p in points) == 2, points
PY
grep -q '^max_time-0.01_seed-1,0.01,1,failed,.*free fall did not settle' s/sweep.csv
grep -q '^max_time-3_seed-2,3,2,done,0\.[0-9]' s/sweep.csv
grep -q '| max_time-3_seed-1 | 3 | 1 | done |' s/sweep.md
# Again: nothing runs (done points skipped, the failed one left).
before=$(sha256sum s/max_time-3_seed-1/summary.json)
status=0; "$ovaldem" sweep study.toml --out s > second.log 2>&1 || status=$?
grep -q '3 points, 2 done, 0 to run' second.log
grep -q 'failed before (free fall did not settle' second.log
[ "$(sha256sum s/max_time-3_seed-1/summary.json)" = "$before" ] || { echo "a done point ran again"; exit 1; }
# --retry-failed runs it again (and it fails again, deterministically).
status=0; "$ovaldem" sweep study.toml --out s --retry-failed > third.log 2>&1 || status=$?
grep -q '3 points, 2 done, 1 to run' third.log
# An edited study does not take over the points of the old one.
printf '[set]\n"shear.final_strain" = 0.02\n' >> study.toml
if "$ovaldem" sweep study.toml --out s 2> edited.err; then echo "an edited study ran over the old points"; exit 1; fi
grep -q 'holds a run of another case than the study' edited.err
# Points that prepare alike share one specimen: one point prepares it
# (a density search of three or more preparations), the other copies it.
# Cyclic stress ratios at which the 200-disk specimen liquefies whatever its
# bits: at 0.25 and 0.35 one specimen did and another, its rebuild's pairs
# in another order, stayed at sigma_v 84-99 kPa for 20 cycles; at 0.5 and
# 0.7, four specimens (two seeds, two pair orders) took 0.5-14.5 cycles, and
# a run stops once it has liquefied, so 40 cycles cost only what they need.
sed -e 's/^deposition_friction_deg = .*/target_relative_density = 0.5/' -e 's/^loading = .*/loading = "cyclic-stress"\ncsr = 0.5\nfrequency = 2.0/' \
    -e 's/^sigma_v0 = .*/sigma_v0 = "1.0 kgf\/cm2"/' -e 's/^cycles = .*/cycles = 40/' -e 's/^count = 150/count = 200/' base.toml > stress.toml
cat > shared.toml <<'T'
name = "shared"
base = "stress.toml"
[axes]
"shear.csr" = [0.5, 0.7]
T
"$ovaldem" sweep shared.toml --out sh > shared.log
[ "$(ls sh/specimens | wc -l)" -eq 1 ] || { echo "not one shared specimen"; exit 1; }
[ "$(grep -l 'density: e_min' sh/csr-*/log.txt | wc -l)" -eq 1 ] || { echo "the density search ran more than once"; exit 1; }
grep -q 'shared with the study' sh/csr-0.7/log.txt sh/csr-0.5/log.txt
cmp sh/csr-0.5/specimen.state sh/csr-0.7/specimen.state
# N_L is in the table for both points. (That it falls with the stress
# ratio is StressControl.ALargerCyclicStressRatioLiquefiesSooner's: one
# 200-disk specimen's N_L is one sample of a wide spread, and these two
# points came out in either order on trajectories perturbed through the
# rebuild limit.)
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i }
         NR > 1 { n[$(col["shear.csr"])] = $(col["n_liquefaction_sigma"]) }
         END { if (!(n["0.5"] > 0 && n["0.7"] > 0)) { print "N_L " n["0.5"] " " n["0.7"]; exit 1 } }' sh/sweep.csv
"$ovaldem" plot sh/sweep.csv --x shear.csr --y n_liquefaction_sigma --swap --log-x -o csr.png | grep -q '1 curves from 2 rows'
"$ovaldem" plot s/sweep.csv --x seed --y peak_friction_deg,large_strain_friction_deg -o plot.png | grep -q '2 curves from 4 rows'
echo "local sweep: all checks passed"
