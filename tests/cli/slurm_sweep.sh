#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The sweep on a real one-node Slurm cluster (issue 15): a 4-point tiny
# study submitted with --slurm gives the sweep.csv of the local executor,
# value for value; an array task sent SIGTERM mid-shear (as Slurm does at
# preemption and before a time limit) checkpoints, requeues itself and
# resumes to the same result. The daemons are stopped by their pid files.
#   slurm_sweep.sh OVALDEM STUDY.toml WORKDIR
set -euo pipefail
ovaldem=$1 study=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Daemons a killed earlier run left (no trap ran) are stopped by their pid
# files before the folder that holds them goes, and so is its study page's
# viewer (if that pid is still an ovaldem view: pids are reused).
[ -d "$work/cluster" ] && bash "$here/slurm_cluster.sh" stop "$work/cluster"
if stale=$(cat "$work/viewer.pid" 2>/dev/null) && tr '\0' ' ' < "/proc/$stale/cmdline" 2>/dev/null | grep -q 'ovaldem view'; then
  kill "$stale"
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
viewer=
trap '[ -n "$viewer" ] && kill "$viewer" 2>/dev/null; bash "$here/slurm_cluster.sh" stop "$work/cluster"' EXIT
SLURM_CONF=$(bash "$here/slurm_cluster.sh" start "$work/cluster")
export SLURM_CONF

"$ovaldem" sweep "$study" --out local > local.log
"$ovaldem" sweep "$study" --out slurm --slurm > submit.log
job=$(tail -n 1 slurm/slurm/jobs.txt | cut -d' ' -f1)
echo "submitted job array $job"
# Waits (at most $2 s) for a command to succeed.
wait_until() { for _ in $(seq $(($2 * 10))); do eval "$1" && return 0; sleep 0.1; done; echo "timed out: $1"; exit 1; }

# The study page over the Slurm study's folder (issue 31): /api/study,
# asked every 0.2 s while the array runs (beside the checks below, which it
# must not slow), shows the points as the tasks run them, from the folder alone.
"$ovaldem" view slurm --port 0 > view.log 2>&1 &
viewer=$!
echo "$viewer" > viewer.pid
wait_until "grep -q 'at http://' view.log" 20
base=$(grep -o 'http://127.0.0.1:[0-9]*/' view.log)
(while kill -0 "$viewer" 2>/dev/null; do curl -sf "${base}api/study" && echo; sleep 0.2; done > study-polls.jsonl) &

# SIGTERM to the first task mid-shear: a checkpoint, exit 75, requeue.
point=slurm/flatness-1_seed-1
wait_until "[ -e $point/states/state_00001.bin ]" 120
# To the task's step (the run), as Slurm signals ahead of a time limit:
# `scancel --signal=TERM JOB_0` reaches it too, but then retries for about
# 95 s to signal the batch step while the task is being requeued.
# The run may stop (exit 75) before scancel's own confirmation, which then
# fails with "Invalid job id specified" (seen once in CI): what counts is
# what the task's log says next, checked below.
scancel --signal=TERM "${job}_0.0" || echo "scancel: the step had ended before it confirmed"
log=slurm/slurm/${job}_0.log
wait_until "grep -q 'requeued' $log" 60
grep -q 'ovaldem: stopped: SIGTERM at shear step' $log
[ -f $point/checkpoint.state ]
# Slurm holds a requeued job for two minutes; make it eligible now.
wait_until "squeue -h -j ${job}_0 -o %T | grep -q PENDING" 30
scontrol update JobId="${job}_0" StartTime=now
wait_until "[ -z \"\$(squeue -h -j $job)\" ]" 300
cat $log

grep -q '(restart 1)' $log || { echo "the task did not run again after its requeue"; exit 1; }
grep -q 'resumed at step' $log || { echo "the requeued task did not resume from its checkpoint"; exit 1; }
grep -q '"run_segments": 2' $point/summary.json
"$ovaldem" sweep "$study" --out slurm --status
"$ovaldem" sweep "$study" --out slurm --collect
# The results value for value; wall times and segments are the runs' own.
results() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = $i !~ /wall_s|run_segments/ }
                      { line = ""; for (i = 1; i <= NF; i++) if (keep[i]) line = line $i ","; print line }' "$1"; }
diff <(results local/sweep.csv) <(results slurm/sweep.csv) || { echo "Slurm and local sweeps differ"; exit 1; }
[ "$(grep -c ',done,' slurm/sweep.csv)" -eq 4 ]
# The page while the array ran, and at the end: all done with their
# values; nothing left to submit.
curl -sf "${base}api/study" > study-done.json
python3 - study-polls.jsonl study-done.json <<'PY'
import json, sys
polls = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
seen = {(p["name"], p["where"]) for s in polls for p in s["points"] if p["state"] == "running" and " slurm " in p["where"]}
assert polls and all(len(s["points"]) == 4 and s["slurm"] for s in polls), "the page lost the study"
assert seen, "no poll saw a point running in a Slurm task"
print(f"study page while Slurm ran it: {len(polls)} polls, points seen running in tasks: {sorted(seen)}")
s = json.load(open(sys.argv[2]))
assert s["counts"]["done"] == 4, s["counts"]
assert all("peak_friction_deg" in p["values"] and p["frames"] for p in s["points"]), s["points"]
print("study page after the array:", s["counts"])
PY
[ "$(curl -s -o refused.json -w '%{http_code}' -X POST -H 'Content-Length: 0' "${base}api/study/run")" = 409 ]
grep -q 'no pending points' refused.json
# A point made pending again (its outputs gone) is submitted from the page
# to Slurm, as the study went there, and runs to done in a new array.
rm slurm/flatness-0.7_seed-2/{summary.json,final.state}
[ "$(curl -s -o submitted.json -w '%{http_code}' -X POST -H 'Content-Length: 0' "${base}api/study/run")" = 202 ]
grep -q 'submit the 1 pending points to Slurm' submitted.json
wait_until "[ \"\$(wc -l < slurm/slurm/jobs.txt)\" -eq 2 ]" 30
second=$(tail -n 1 slurm/slurm/jobs.txt | cut -d' ' -f1)
wait_until "[ -z \"\$(squeue -h -j $second)\" ] && [ -f slurm/flatness-0.7_seed-2/summary.json ]" 120
wait_until "curl -sf '${base}api/study' | grep -q '\"state\":\"done\",\"exit_status\":0'" 10
echo "the page submitted the pending point as job array $second, which ran it to done"
kill "$viewer" && viewer=
echo "slurm sweep: all checks passed"
