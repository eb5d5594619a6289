#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs that survive being killed (issue 15): two identical runs write
# byte-identical files; a run killed with SIGKILL mid-shear, or stopped with
# SIGTERM or SIGINT (exit 75, a checkpoint), and then resumed writes the series and the
# final state of the uninterrupted run, byte for byte, and the same summary
# values (wall times and segments aside).
#   resume.sh OVALDEM CASE.toml WORKDIR
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work"
# The tiny case sheared to 10% (250,000 steps, a few seconds) with a
# checkpoint every 0.1 s of wall time, so that a kill lands mid-shear.
sed -e 's/^final_strain = .*/final_strain = 0.1/' -e 's/^name = .*/name = "tiny-long"/' "$case_file" > long.toml
printf 'checkpoint_minutes = 0.002\n' >> long.toml
grep -q '^final_strain = 0.1$' long.toml

"$ovaldem" run long.toml --out ref > ref.log
"$ovaldem" run long.toml --out ref2 > ref2.log
for f in series.csv final.state specimen.state states/state_00010.bin; do
  cmp "ref/$f" "ref2/$f" || { echo "identical runs differ in $f"; exit 1; }
done

# The summary less what the clock says (wall seconds, and the segments).
values() {
  python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
for k in ("prepare_wall_s", "prepare_wall_s_by_stage", "shear_wall_s", "run_segments"):
    s.pop(k, None)
print(json.dumps(s, indent=1, sort_keys=True))' "$1"
}
same_as_ref() {
  cmp ref/series.csv "$1/series.csv" || { echo "$1: series.csv differs from the uninterrupted run's"; exit 1; }
  cmp ref/final.state "$1/final.state" || { echo "$1: final.state differs"; exit 1; }
  diff <(values ref/summary.json) <(values "$1/summary.json") || { echo "$1: summary differs"; exit 1; }
  grep -q '"run_segments": 2' "$1/summary.json" || { echo "$1: not resumed once"; exit 1; }
}
# Waits for a file (mid-shear), at most 60 s.
wait_for() { for _ in $(seq 3000); do [ -e "$1" ] && return 0; sleep 0.02; done; echo "no $1"; exit 1; }

# SIGKILL: nothing to clean up with; the newest complete state is taken.
"$ovaldem" run long.toml --out kill > kill.log 2>&1 &
pid=$!
wait_for kill/states/state_00008.bin
kill -KILL $pid
wait $pid 2>/dev/null && { echo "the killed run exited 0"; exit 1; }
[ ! -e kill/summary.json ] && [ ! -e kill/series.csv ] || { echo "a killed run left final names"; exit 1; }
"$ovaldem" run long.toml --out kill --resume > kill-resume.log
grep -q 'resumed at step' kill-resume.log
same_as_ref kill

# SIGTERM (a batch system) and SIGINT (Ctrl-C): a checkpoint at the step it
# arrived, exit status 75, the same resumable state either way.
for sig in TERM INT; do
  dir=$(echo "$sig" | tr 'A-Z' 'a-z')
  "$ovaldem" run long.toml --out "$dir" > "$dir.log" 2>&1 &
  pid=$!
  wait_for "$dir/states/state_00004.bin"
  kill -"$sig" $pid
  status=0; wait $pid || status=$?
  [ $status -eq 75 ] || { echo "SIG$sig: exit status $status, not 75"; cat "$dir.log"; exit 1; }
  grep -q "SIG$sig at shear step .*checkpoint written" "$dir.log" && [ -f "$dir/checkpoint.state" ] ||
    { echo "SIG$sig: no checkpoint"; cat "$dir.log"; exit 1; }
  "$ovaldem" run long.toml --out "$dir" --resume > "$dir-resume.log"
  grep -q "resuming from $dir/checkpoint.state" "$dir-resume.log"
  same_as_ref "$dir"
  [ ! -e "$dir/checkpoint.state" ] || { echo "a complete run kept its checkpoint"; exit 1; }
done

# Stress control resumes as exactly: the servo's integral and the
# liquefaction trackers are in the state.
sed -e 's/^loading = .*/loading = "cyclic-stress"\ncsr = 0.35\nfrequency = 2.0/' -e 's/^cycles = .*/cycles = 20/' \
    -e 's/^sigma_v0 = .*/sigma_v0 = "1.0 kgf\/cm2"/' -e 's/^deposition_friction_deg = .*/deposition_friction_deg = 27.0/' \
    -e 's/^state_every_strain = .*/state_every_strain = 0.001/' "$case_file" > stress.toml
"$ovaldem" run stress.toml --out stress-ref > stress-ref.log
grep -q 'liquefaction: sigma_v <= 0.05 sigma_v0 after [0-9.]* cycles' stress-ref.log
"$ovaldem" run stress.toml --out stress > stress.log 2>&1 &
pid=$!
wait_for stress/states/state_00008.bin
kill -KILL $pid
wait $pid 2>/dev/null && { echo "the killed run exited 0"; exit 1; }
"$ovaldem" run stress.toml --out stress --resume > stress-resume.log
grep -q "resumed at step" stress-resume.log
cmp stress-ref/series.csv stress/series.csv && cmp stress-ref/final.state stress/final.state ||
  { echo "a resumed stress-controlled run differs"; exit 1; }
diff <(values stress-ref/summary.json) <(values stress/summary.json)

# A complete run is left as it is; another case's directory is refused.
"$ovaldem" run long.toml --out term --resume > complete.log
grep -q 'already complete' complete.log
sed 's/^seed = .*/seed = 2/' long.toml > other.toml
if "$ovaldem" run other.toml --out term --resume 2> other.err; then echo "another case resumed"; exit 1; fi
grep -q 'holds a run of another case' other.err
echo "resume: all checks passed"
