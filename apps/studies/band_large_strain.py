# SPDX-License-Identifier: MIT
"""The active band over the whole shear of the band-large-strain study.

It gathers the study's table (`ovaldem sweep --collect`: MEDIA gets
band-large-strain-sweep.csv and .md) and its circles-against-ovals
comparison over the last third of the shear (`--compare`, into
band-large-strain-compare.md). For every done point it measures the active band in each 2% window of its states (`ovaldem
band STATES --window 0.02`: a window ending at every 1% of strain) and the
mobilised friction over the same window (series.csv), then writes into
MEDIA:

- band-large-strain-windows.csv: a row per point and window (the sweep's
  keys, gamma at the window's end, the FWHM, 10-90%, erf and rotation
  widths and the centre in mean diameters, the centre over the height, the
  friction): `ovaldem plot` draws it with `--x gamma`;
- band-large-strain-blocks.csv: the same per block of 10% of strain (the
  means over the ten windows ending in (0, 10%], (10, 20%], ...), gamma at
  the block's middle;
- band-large-strain-steady.md: whether and from where each run's band is
  steady, its width and friction there, and the means over the seeds with
  their 95% intervals;
- band-large-strain-fwhm.png and band-large-strain-centre.png: the block
  means of the FWHM and of the centre over the height against gamma, a curve
  per size and shape (the mean over the seeds, bars their range; a 2% window
  alone wanders by several diameters from one to the next).

Steady, stated: the FWHM is steady from gamma_s, the least multiple of 10%
up to 70% (so that at least 30% of strain is left) for which the
least-squares line through the windows ending in (gamma_s, 100%] changes
over that span by less than the standard deviation of the windows about it:
no drift beyond the window-to-window spread. A run that never meets it is
"not steady by gamma 100%".

    python3 apps/studies/band_large_strain.py OVALDEM STUDY_DIR MEDIA_DIR
"""
import csv
import io
import json
import math
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]
STEM = "band-large-strain"
BLOCK = 0.10  # strain per block
# Student's t, two-sided 95%, by degrees of freedom (a table, not a result).
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}
# ovaldem band's columns and the windows CSV's (the sweep's names, which `ovaldem plot` labels).
WIDTHS = {"fwhm_d": "active_band_fwhm_d", "w10_90_d": "active_band_10_90_d", "erf_d": "active_band_erf_d",
          "rotation_d": "active_band_rotation_d"}
BLOCK_COLUMNS = list(WIDTHS.values()) + ["active_band_centre_d", "centre_over_height", "friction_deg"]


def run_windows(ovaldem, point_dir):
    """The band CSV of a point's states (windows of 2%), less the first state's empty row."""
    out = subprocess.run([ovaldem, "--quiet", "band", str(point_dir / "states"), "--window", "0.02"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"{STEM}: ovaldem band {point_dir}/states failed: {out.stderr.strip()}")
    return [r for r in csv.DictReader(io.StringIO(out.stdout)) if r["fwhm_d"] != ""]


def window_friction(series, gamma0, gamma1):
    """The mean mobilised friction angle over the samples with gamma in (gamma0, gamma1]."""
    values = [f for g, f in series if gamma0 < g <= gamma1]
    return statistics.fmean(values) if values else math.nan


def drift_within_spread(values):
    """Whether the least-squares line through (gamma, width) changes over its span by less than
    the standard deviation of the widths about it."""
    gs, ws = [g for g, _ in values], [w for _, w in values]
    gm, wm = statistics.fmean(gs), statistics.fmean(ws)
    slope = sum((g - gm) * (w - wm) for g, w in values) / sum((g - gm) ** 2 for g in gs)
    residual = statistics.stdev([w - wm - slope * (g - gm) for g, w in values])
    return abs(slope) * (max(gs) - min(gs)) < residual


def steady_from(values):
    """The gamma the band is steady from under the module's test, or None. values: (gamma at the
    window's end, width)."""
    for k in range(8):
        if drift_within_spread([(g, w) for g, w in values if g > k * BLOCK + 1e-9]):
            return k * BLOCK
    return None


def block_rows(rows):
    """A row per block of 10%: the means of the windows' columns that end in it."""
    blocks = {}
    for r in rows:
        blocks.setdefault(min(int((float(r["gamma"]) - 1e-9) / BLOCK), 9), []).append(r)
    out = []
    for k, rs in sorted(blocks.items()):
        row = {key: rs[0][key] for key in ("elements.count", "elements.flatness", "seed")}
        row.update({"point": rs[0]["point"].split("@")[0] + f"@{k * 10}-{k * 10 + 10}%", "state": "done",
                    "gamma": f"{(k + 0.5) * BLOCK:.2f}", "windows": len(rs)})
        for key in BLOCK_COLUMNS:
            vals = [float(r[key]) for r in rs if r[key] != ""]
            row[key] = f"{statistics.fmean(vals):.4f}" if vals else ""
        out.append(row)
    return out


def interval(values, digits=1):
    """'mean [lo, hi]' of the seeds (Student's t), or the one value."""
    if len(values) == 1:
        return f"{values[0]:.{digits}f} (one seed)"
    m = statistics.fmean(values)
    h = T95[len(values) - 1] * statistics.stdev(values) / math.sqrt(len(values))
    return f"{m:.{digits}f} [{m - h:.{digits}f}, {m + h:.{digits}f}]"


def shape_name(flatness):
    return "circles" if float(flatness) == 1.0 else f"ovals {float(flatness):g}"


def measure_point(ovaldem, d, name):
    """A done point's windows, its blocks and its run record (the steady band's values where it has one)."""
    case = tomllib.loads((d / "case.toml").read_text(encoding="utf-8"))
    summary = json.loads((d / "summary.json").read_text(encoding="utf-8"))
    mean_d = (case["elements"]["diameter_min"] + case["elements"]["diameter_max"]) / 2
    height_d = summary["height_m"] / mean_d
    with open(d / "series.csv", encoding="utf-8") as f:
        series = [(float(r["gamma"]), float(r["friction_deg"])) for r in csv.DictReader(f)]
    keys = {"elements.count": case["elements"]["count"], "elements.flatness": case["elements"]["flatness"],
            "seed": case["seed"]}
    windows = run_windows(ovaldem, d)
    rows = [{"point": f"{name}@{float(w['gamma']):.2f}", "state": "done", **keys, "gamma": f"{float(w['gamma']):.4f}",
             **{column: w[k] for k, column in WIDTHS.items()}, "active_band_centre_d": w["centre_d"],
             "centre_over_height": f"{float(w['centre_d']) / height_d:.4f}",
             "friction_deg": f"{window_friction(series, float(w['gamma0']), float(w['gamma'])):.4f}"}
            for w in windows]
    start = steady_from([(float(w["gamma"]), float(w["fwhm_d"])) for w in windows])
    run = {**keys, "commit": summary["ovaldem_commit"][:7], "height_d": height_d, "steady_from": start,
           "max_energy_balance_error": summary["max_energy_balance_error"], "kappa_min": summary["kappa_min"]}
    if start is not None:
        steady = [w for w in windows if float(w["gamma"]) > start + 1e-9]
        for k in list(WIDTHS) + ["centre_d"]:
            vals = [float(w[k]) for w in steady if w[k] != ""]
            run[k] = (statistics.fmean(vals), statistics.stdev(vals))
        run["friction_deg"] = window_friction(series, start, math.inf)
    return rows, block_rows(rows), run


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__.strip().splitlines()[-1].strip())
    ovaldem, study, media = str(pathlib.Path(sys.argv[1]).resolve()), pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    manifest = json.loads((study / "manifest.json").read_text(encoding="utf-8"))
    points = manifest["points"]
    for p in points:  # the manifest's states are as of the sweep's start: a run is done once summarised
        p["state"] = "done" if (study / p["name"] / "summary.json").exists() else "not done"
    done = [p for p in points if p["state"] == "done"]
    rows, blocks, runs = [], [], []
    for p in done:
        point_rows, point_blocks, run = measure_point(ovaldem, study / p["name"], p["name"])
        rows += point_rows
        blocks += point_blocks
        runs.append(run)

    media.mkdir(parents=True, exist_ok=True)
    study_file = os.path.relpath(manifest["study_file"], ROOT)  # run from the repository's root, as the docs say
    sweep = [ovaldem, "--quiet", "sweep", study_file, "-o", str(study.resolve())]
    subprocess.run(sweep + ["--collect"], check=True, capture_output=True, cwd=ROOT)
    for ext in ("csv", "md"):
        shutil.copyfile(study / f"sweep.{ext}", media / f"{STEM}-sweep.{ext}")
    compare = subprocess.run(sweep + ["--compare"], check=True, capture_output=True, text=True, cwd=ROOT).stdout
    (media / f"{STEM}-compare.md").write_text(
        f"`ovaldem sweep apps/studies/{STEM}.toml --compare` (over the last third of the shear, gamma 67-100%):\n\n"
        f"```text\n{compare.strip()}\n```\n", encoding="utf-8")
    keys = ["point", "state", "elements.count", "elements.flatness", "seed", "gamma"]
    for name, table, extra in [("windows", rows, []), ("blocks", blocks, ["windows"])]:
        with open(media / f"{STEM}-{name}.csv", "w", newline="", encoding="utf-8") as f:
            out = csv.DictWriter(f, fieldnames=keys + extra + BLOCK_COLUMNS, lineterminator="\n")
            out.writeheader()
            out.writerows(table)
    (media / f"{STEM}-steady.md").write_text(steady_table(manifest, done, runs), encoding="utf-8")
    for column, what, y_label, title in [
            ("active_band_fwhm_d", "fwhm", "active band, FWHM [d]",
             "The active band's FWHM, mean of the 2% windows in each 10% of strain"),
            ("centre_over_height", "centre", "active band centre / specimen height",
             "The active band's centre, mean of the 2% windows in each 10% of strain")]:
        subprocess.run([ovaldem, "--quiet", "plot", str(media / f"{STEM}-blocks.csv"), "--x", "gamma", "--y", column,
                        "--by", "elements.count,elements.flatness", "--bars", "range", "--title", title,
                        "--x-label", "shear strain gamma (the middle of each 10%)", "--y-label", y_label,
                        "-o", str(media / f"{STEM}-{what}.png")], check=True)
    print(f"{STEM}: {len(done)} of {len(points)} points measured, {len(rows)} windows -> {media}")


def steady_table(manifest, done, runs):
    points = manifest["points"]
    commit = subprocess.run(["git", "log", "-1", "--format=%h"], capture_output=True, text=True, cwd=ROOT).stdout.strip()
    lines = [f"Written by `python3 apps/studies/band_large_strain.py` at {commit} from {len(done)} of "
             f"{len(points)} points of `ovaldem sweep apps/studies/band-large-strain.toml`, whose runs were made "
             f"at {', '.join(sorted({r['commit'] for r in runs}))}"
             + ("" if len(done) == len(points) else
                f" (not yet done: {', '.join(p['name'] for p in points if p['state'] != 'done')})") + ".",
             "", "Each run (widths and centre in mean diameters, mean +- sd over the steady windows; "
             "friction over the steady strain):", "",
             "| elements | shape | seed | height [d] | steady from gamma | FWHM | 10-90% | rotation s | centre | "
             "centre / height | friction [deg] | energy balance (max) | kappa_min |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in sorted(runs, key=lambda r: (r["elements.count"], -r["elements.flatness"], r["seed"])):
        head = f"| {r['elements.count']} | {shape_name(r['elements.flatness'])} | {r['seed']} | {r['height_d']:.0f} | "
        tail = f" | {r['max_energy_balance_error']:.1e} | {r['kappa_min']:.0f} |"
        if r["steady_from"] is None:
            lines.append(head + "not steady by 100% | -- | -- | -- | -- | -- | --" + tail)
            continue
        cells = [f"{r[k][0]:.1f} +- {r[k][1]:.1f}" for k in ("fwhm_d", "w10_90_d", "rotation_d", "centre_d")]
        lines.append(head + f"{r['steady_from']:.0%} | " + " | ".join(cells)
                     + f" | {r['centre_d'][0] / r['height_d']:.2f} | {r['friction_deg']:.1f}" + tail)
    lines += ["", "Over the seeds whose band is steady (mean [95% interval], Student's t):", "",
              "| elements | shape | steady | FWHM | 10-90% | rotation s | centre / height | friction [deg] |",
              "|---|---|---|---|---|---|---|---|"]
    groups = {}
    for r in runs:
        groups.setdefault((r["elements.count"], -r["elements.flatness"]), []).append(r)
    for (count, flat), rs in sorted(groups.items()):
        steady = [r for r in rs if r["steady_from"] is not None]
        cells = ["--"] * 5
        if steady:
            cells = [interval([r[k][0] for r in steady]) for k in ("fwhm_d", "w10_90_d", "rotation_d")]
            cells.append(interval([r["centre_d"][0] / r["height_d"] for r in steady], 2))
            cells.append(interval([r["friction_deg"] for r in steady]))
        lines.append(f"| {count} | {shape_name(-flat)} | {len(steady)} of {len(rs)} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
