# SPDX-License-Identifier: MIT
"""Does today's build reproduce each study's table? Its first point, rerun.

The docs quote the studies' tables from media/STUDY-sweep.csv, each made by
an earlier build. For each such study this runs the table's first point
again through the sweep (`ovaldem sweep STUDY --points FIRST`) and compares
every number the table gives for it with what the rerun gives, to the
table's own digits (sweep.csv keeps eight significant ones), then writes
media/study-first-points.md: the study, the commit its table was made at,
and whether the rerun gives its first row bit for bit or which numbers
moved, and how far.

    python3 apps/studies/first_points.py OVALDEM WORKDIR [--jobs N]

Studies and the commits of their tables: TABLES below (a table rerun at a
new commit changes its entry there).
"""
import csv
import json
import pathlib
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = pathlib.Path(__file__).resolve().parents[2]
# The studies whose tables (media/STUDY-sweep.csv) the docs quote; the commit
# each was made at is the last that changed the file (git log).
TABLES = ["shape", "stiffness", "band-size", "liquefaction", "rolling", "rolling-liquefaction", "settling-damping",
          "band-large-strain"]
# Not results: the point's name, state and wall times, its keys (the axes,
# dotted, and the seed) and the cycles it was allowed.
SKIP = {"point", "state", "wall_s", "prepare_wall_s", "shear_wall_s", "error", "seed", "max_cycles"}


def table_commit(study):
    out = subprocess.run(["git", "log", "-1", "--format=%h", "--", f"media/{study}-sweep.csv"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout.strip()
    return out or "uncommitted"


def rerun(ovaldem, work, study):
    """The table's first row and the rerun's row of sweep.csv."""
    rows = list(csv.DictReader(open(ROOT / "media" / f"{study}-sweep.csv", encoding="utf-8")))
    first = rows[0]
    out = pathlib.Path(work) / study
    done = subprocess.run([ovaldem, "--quiet", "sweep", str(ROOT / "apps" / "studies" / f"{study}.toml"), "-o", str(out),
                           "--points", first["point"], "--jobs", "1"], capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"first_points: {study}: the sweep failed ({done.returncode}): {done.stderr.strip()}")
    new = {r["point"]: r for r in csv.DictReader(open(out / "sweep.csv", encoding="utf-8"))}[first["point"]]
    return first, new


def compare(first, new):
    """(same, moved): the numbers equal to the table's digits, and those that moved (key, table, now)."""
    same, moved = 0, []
    for key, old in first.items():
        if key in SKIP or "." in key or key not in new or old == "":
            continue
        try:
            float(old)
        except ValueError:
            continue
        if old == new[key]:
            same += 1
        else:
            moved.append((key, old, new[key]))
    return same, moved


def main():
    ovaldem, work = sys.argv[1], sys.argv[2]
    jobs = int(sys.argv[sys.argv.index("--jobs") + 1]) if "--jobs" in sys.argv else 2
    commit = subprocess.run([ovaldem, "--version"], capture_output=True, text=True).stdout.split("commit")[1].split()[0]
    with ThreadPoolExecutor(jobs) as pool:
        results = dict(zip(TABLES, pool.map(lambda s: rerun(ovaldem, work, s), TABLES)))
    lines = [f"Each study table's first point rerun by `python3 apps/studies/first_points.py` with ovaldem at commit "
             f"{commit}, against the table (media/STUDY-sweep.csv, eight significant digits):", "",
             "| study | table made at | first point | rerun | the first results that moved (table -> now) |",
             "|---|---|---|---|---|"]
    report = {"commit": commit, "studies": {}}
    for study, (first, new) in results.items():
        same, moved = compare(first, new)
        verdict = f"all {same} results the same" if not moved else f"{len(moved)} of {same + len(moved)} results moved"
        shown = ", ".join(f"{k} {a} -> {b}" for k, a, b in moved[:4]) + (", ..." if len(moved) > 4 else "")
        lines.append(f"| {study} | {table_commit(study)} | {first['point']} | {verdict} | {shown or '-'} |")
        report["studies"][study] = {"table_commit": table_commit(study), "point": first["point"], "same": same,
                                    "moved": [{"key": k, "table": a, "now": b} for k, a, b in moved]}
    (ROOT / "media" / "study-first-points.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    (ROOT / "media" / "study-first-points.json").write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
