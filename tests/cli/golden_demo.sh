#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The demo as a golden run: the built-in case (apps/cases/monotonic-oval.toml,
# what `ovaldem demo` runs, without its movies) run by `ovaldem run`, its
# series.csv and final.state compared by SHA-256 and its summary's values one
# by one with tests/data/golden-demo.json. ovaldem gives the same bits on any
# number of threads and at every SIMD level, so a change that moves one bit
# of the demo fails here until the reference is made again with --update
# (and docs/CHANGES.md says why the bits moved); the docs quote the demo's
# numbers from that file.
#   golden_demo.sh OVALDEM CASE.toml WORKDIR REFERENCE.json [--update]
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3 reference=$4 update=${5:-}
rm -rf "$work" && mkdir -p "$work"
"$ovaldem" run "$case_file" --out "$work/run" --quiet > "$work/run.log"
commit=$("$ovaldem" --version | awk '$1 == "commit" { print $2 }')
python3 - "$work/run" "$reference" "$commit" "$update" <<'PY'
import hashlib, json, pathlib, sys
run, reference, commit, update = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3], sys.argv[4]
# What the build, the machine and the clock set, not the physics.
not_physics = {"prepare_wall_s", "prepare_wall_s_by_stage", "shear_wall_s", "run_segments", "solver_threads", "solver_threads_source",
               "ovaldem_version", "ovaldem_commit", "ovaldem_dirty"}
summary = json.loads((run / "summary.json").read_text())
got = {
    "command": "ovaldem run apps/cases/monotonic-oval.toml (bash tests/cli/golden_demo.sh ... --update)",
    "commit": commit,
    "series_csv_sha256": hashlib.sha256((run / "series.csv").read_bytes()).hexdigest(),
    "final_state_sha256": hashlib.sha256((run / "final.state").read_bytes()).hexdigest(),
    "summary": {k: v for k, v in summary.items() if k not in not_physics},
}
if update == "--update":
    reference.write_text(json.dumps(got, indent=2) + "\n")
    print(f"golden demo: wrote {reference} at commit {commit}")
    sys.exit(0)
want = json.loads(reference.read_text())
differ = [k for k in ("series_csv_sha256", "final_state_sha256") if got[k] != want[k]]
keys = sorted(set(want["summary"]) | set(got["summary"]))
values = [k for k in keys if want["summary"].get(k) != got["summary"].get(k)]
for k in values:
    print(f"  {k}: reference {want['summary'].get(k)!r} (commit {want['commit']}), now {got['summary'].get(k)!r}")
if differ or values:
    print(f"FAIL: the demo's bits moved ({', '.join(differ) or 'summary'}; {len(values)} summary values differ) "
          f"since the reference of commit {want['commit']}: if the change means to move them, make the reference "
          "again (bash tests/cli/golden_demo.sh OVALDEM apps/cases/monotonic-oval.toml WORKDIR "
          "tests/data/golden-demo.json --update), regenerate what quotes it and say why in docs/CHANGES.md")
    sys.exit(1)
print(f"golden demo: all checks passed (series.csv, final.state and {len(keys)} summary values equal the "
      f"reference of commit {want['commit']}; peak {got['summary']['peak_friction_deg']} deg)")
PY
