#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# No default deletes a finished run (issue 47). A fresh `ovaldem run`,
# `shear` or live `view` into a folder that holds a run refuses, with one
# line naming the folder, what it holds and the ways on, and leaves every
# byte; a bad case with --overwrite leaves it too (the case is checked
# first); --overwrite replaces it and says so, --resume leaves a complete
# one; a study point that is done is not run again. And the default solver
# threads count the CPUs the process may use: one under `taskset -c 0`.
#   no_silent_loss.sh OVALDEM CASE.toml WORKDIR
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3
bad_case="$(dirname "$case_file")/bad-key.toml"
rm -rf "$work" && mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
sums() { (cd "$1" && find . -type f | sort | xargs sha256sum); }
# A command that must fail with one line on stderr matching a pattern.
refused() {
  local what=$1 pattern=$2
  shift 2
  if "$@" > refused.out 2> refused.err; then fail "$what: exited 0"; fi
  [ "$(wc -l < refused.err)" -eq 1 ] || { cat refused.err; fail "$what: not one line on stderr"; }
  grep -Eq -- "$pattern" refused.err || { cat refused.err; fail "$what: the message does not match $pattern"; }
  echo "ok   $what: $(cat refused.err)"
}

"$ovaldem" run "$case_file" --out run > first.log
sums run > before.sha
refused "a second run" "^ovaldem: error: run holds a complete run \(summary.json\): --resume goes on from it, --overwrite replaces it$" \
  "$ovaldem" run "$case_file" --out run
refused "a shear into it" "^ovaldem: error: run holds a complete run \(summary.json\)" \
  "$ovaldem" shear "$case_file" --from run/specimen.state --out run
refused "a live view into it" "^ovaldem: error: run holds a complete run \(summary.json\): --out another folder, or --overwrite replaces it$" \
  "$ovaldem" view "$case_file" -o run --port 0
refused "a bad case with --overwrite" "bad-key.toml" "$ovaldem" run "$bad_case" --out run --overwrite
refused "--resume with --overwrite" "excludes" "$ovaldem" run "$case_file" --out run --resume --overwrite
sums run | cmp -s - before.sha || fail "a refused command changed the folder"
"$ovaldem" run "$case_file" --out run --resume > resume.log
grep -q "already complete" resume.log || fail "--resume did not leave the complete run"
sums run | cmp -s - before.sha || fail "--resume changed a complete run"
echo "ok   every byte of the run left"

# An interrupted run is named with its strain; a prepared specimen too.
mkdir -p part/states && cp run/specimen.state part/ && cp run/states/state_00001.bin part/states/
refused "a run into an interrupted one" "^ovaldem: error: part holds a run interrupted at gamma 0[.][0-9]{4} \(states/state_00001[.]bin\)" \
  "$ovaldem" run "$case_file" --out part
rm part/states/state_00001.bin
refused "a run into a prepared specimen" "^ovaldem: error: part holds a prepared specimen \(specimen.state\)" \
  "$ovaldem" run "$case_file" --out part
# Its own prepared specimen is what `ovaldem shear` is for.
"$ovaldem" shear "$case_file" --from part/specimen.state --out part > shear.log
cmp part/final.state run/final.state || fail "a shear of the folder's own specimen differs from the run"
echo "ok   a shear of the folder's own specimen is taken"

# --overwrite: the old outputs are gone (a stray state of the old run with
# them), the new run is complete, and the log says what it replaced.
printf 'an earlier run' > run/states/state_99999.bin
"$ovaldem" run "$case_file" --out run --overwrite > overwrite.log
grep -q "replacing a complete run (summary.json) in run$" overwrite.log || fail "--overwrite did not say so"
[ ! -e run/states/state_99999.bin ] || fail "--overwrite kept an earlier run's state"
for f in series.csv final.state specimen.state states/state_00001.bin; do
  grep -q " ./$f\$" before.sha && sums run | grep -F "./$f" | cmp -s - <(grep -F "./$f" before.sha) ||
    fail "the overwritten run's $f is not the same case's, byte for byte"
done
[ -f run/summary.json ] || fail "the overwritten run has no summary.json"
echo "ok   --overwrite replaced the run"

# A study point that is done is not run again.
mkdir -p study/point && cp "$case_file" study/point/case.toml
"$ovaldem" point study/point > point.log
sums study/point > point.sha
"$ovaldem" point study/point > point-again.log
grep -q "already complete" point-again.log || fail "a done point ran again"
sums study/point | cmp -s - point.sha || fail "a done point's files changed"
echo "ok   a done study point left"

# Threads from the CPUs this process may use.
grep -q '"solver_threads": 1,' run/summary.json && grep -q '"solver_threads_source": "one below 4000 disks' run/summary.json ||
  fail "summary.json does not say the tiny disks' one thread and why"
sed -e 's/^flatness = .*/flatness = 0.7/' "$case_file" > ovals.toml
grep -q '^flatness = 0.7$' ovals.toml || fail "no flatness key in the tiny case"
taskset -c 0 "$ovaldem" run ovals.toml --out one-cpu > one-cpu.log
grep -q '"solver_threads": 1,' one-cpu/summary.json &&
  grep -q '"solver_threads_source": "the 1 CPU this process may run on"' one-cpu/summary.json ||
  { grep solver_threads one-cpu/summary.json; fail "under taskset -c 0 the default is not one thread"; }
grep -q "solver threads: 1 (the 1 CPU this process may run on)" one-cpu.log || fail "the log does not say the threads"
if [ "$(nproc --all)" -ge 2 ]; then
  taskset -c 0,1 env SLURM_CPUS_PER_TASK=1 "$ovaldem" run ovals.toml --out slurm > slurm.log
  grep -q '"solver_threads_source": "SLURM_CPUS_PER_TASK=1"' slurm/summary.json || fail "SLURM_CPUS_PER_TASK did not cap"
  taskset -c 0,1 "$ovaldem" run ovals.toml --out two-cpus --threads 2 > two.log
  grep -q '"solver_threads": 2,' two-cpus/summary.json || fail "--threads did not win"
fi
echo "ok   threads from the CPUs the process may use"
echo "no silent loss: all checks passed"
