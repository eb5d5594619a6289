# SPDX-License-Identifier: MIT
"""The numbers the docs quote are the files' that commands wrote.

A block of a page between

    <!-- generated from FILE: WHAT -->
    <!-- end generated -->

is made from FILE alone (no number typed by hand), and must equal what
this script makes of that file now: a changed result (a rerun paper, an
updated golden demo) fails until the pages are regenerated with --update.
The kinds of block:

- media/paper/summary.md: the over-seeds table -- the means and 95%
  intervals of `ovaldem paper --seeds N`, with the line naming its command
  and build;
- tests/data/golden-demo.json: the demo's numbers -- the demo's packing,
  friction angles and the commit the golden file was written at;
- media/study-first-points.md: the studies' first points -- written by
  apps/studies/first_points.py, which reruns each study table's first point;
- apps/cases/monotonic-oval.toml: Table 1 -- the paper's Table 1 beside the
  case's own values;
- media/rolling-sweep.md: the rolling study's means -- its means over the
  seeds with their 95% intervals, as `ovaldem sweep --collect` wrote them;
- media/rolling-liquefaction-sweep.csv (and media/liquefaction-sweep.csv):
  N_L of each run -- cycles to liquefaction per material, seed and stress
  ratio;
- media/preparation-scaling-sweep.csv: the preparation's stages -- the
  steps of each stage per element count, shape and cloud, and their growth;
  and the preparation's cost -- the fall against the cloud's height, the
  cost per element-step, the rebuilds and the free flight;
- media/settling-damping-sweep.csv: the damped settling -- each seed's
  packing, coordination and steps per damping; its sweep.md and
  media/band-large-strain-sweep.md: today's 1000 ovals and 4000 elements --
  the specimens' packing and coordination over the seeds;
- media/band-large-strain-steady.md and -compare.md: the band at large
  strain, circles against ovals -- written by apps/studies/band_large_strain.py
  from the band-large-strain study's runs.

    python3 doc_tables.py SOURCE_DIR [--update]
"""
import csv
import io
import json
import pathlib
import re
import sys

BLOCK = re.compile(r"(<!-- generated from (\S+): ([^>]+?) -->\n)(.*?)(<!-- end generated -->)", re.S)


def over_seeds_table(text):
    """From summary.md: the 'Written by' line to the table of means, inclusive."""
    start = text.index("Written by ")
    end = text.index("\nEach run:")
    return text[start:end].strip() + "\n"


def demo_numbers(text):
    d = json.loads(text)
    s = d["summary"]
    return (f"The demo's case (`ovaldem demo`, apps/cases/monotonic-oval.toml) gives a packing fraction of "
            f"{s['packing_fraction']} (void ratio {s['void_ratio']}), a peak mobilised friction angle of "
            f"{s['peak_friction_deg']} deg at gamma {s['peak_friction_gamma']} and "
            f"{s['large_strain_friction_deg']} deg over the last third of the shear (tests/data/golden-demo.json, "
            f"written by `bash tests/cli/golden_demo.sh ... --update` at commit {d['commit']} and checked bit "
            f"for bit by the test `cli.golden_demo`).\n")


def whole_file(text):
    return text


# The seed paper's Table 1, as it prints it (a citation, not a result).
PAPER_TABLE_1 = [
    ("normal stiffness k_n [N/m]", "material", "kn", "6.6e7"),
    ("tangential stiffness k_t [N/m]", "material", "kt", "6.6e7"),
    ("normal viscosity eta_n [N s/m]", "material", "eta_n", "200"),
    ("tangential viscosity eta_t [N s/m]", "material", "eta_t", "0.8"),
    ("inter-particle friction phi_mu [deg]", "material", "friction_deg", "27"),
    ("cohesion c", "material", "cohesion", "0 (its text)"),
    ("time increment [s]", "cell", "time_step", "2e-6"),
    ("elements", "elements", "count", "1000"),
]


def table_1(text):
    """The paper's Table 1 beside the values of a case file."""
    import tomllib
    case = tomllib.loads(text)
    rows = ["| Table 1 | the paper | the cases (apps/cases/*.toml) |", "|---|---|---|"]
    for what, section, key, paper in PAPER_TABLE_1:
        value = case[section][key]
        shown = f"{value:g}" if isinstance(value, float) else value
        rows.append(f"| {what} | {paper} | `{section}.{key} = {shown}` |")
    return "\n".join(rows) + "\n"


def mean_table(text):
    """The means table of a sweep.md: its header's names and, per row, the
    cells by name ("mean +- sd [lo, hi]" where there is a value)."""
    lines = text[text.index("Mean +- standard deviation"):].splitlines()
    rows = [line for line in lines if line.startswith("|")]
    names = [c.strip() for c in rows[0].strip("|").split("|")]
    return [dict(zip(names, (c.strip() for c in r.strip("|").split("|")))) for r in rows[2:]]


def mean_and_interval(cell):
    """'0.8177 ± 0.003539 [0.8089, 0.8265]' -> '0.8177 [0.8089, 0.8265]'; '' stays."""
    return re.sub(r" ± \S+", "", cell) if cell else "--"


def written_by(text):
    """The sweep.md's command, and the commits its runs were made at."""
    line = text[text.index("Written by "):].split("\n")[0]
    made = line[line.index(" The runs were made"):] if " The runs were made" in line else ""
    return line.split(";")[0] + "." + made


ROLLING_TABLES = [
    ("packing fraction", "packing_fraction"), ("coordination, start of shear", "initial_coordination"),
    ("coordination, gamma 20-30%", "large_strain_coordination"), ("peak friction [deg]", "peak_friction_deg"),
    ("friction, gamma 20-30% [deg]", "large_strain_friction_deg"),
    ("rolling share of the frictional dissipation", "rolling_dissipation_share"), None,
    ("active band FWHM [d]", "active_band_fwhm_d"), ("10-90% [d]", "active_band_10_90_d"),
    ("rotation [d]", "active_band_rotation_d"), ("centre [d]", "active_band_centre_d"),
    ("void ratio in the band", "band_void_ratio"), ("outside it", "outside_void_ratio"),
]


def rolling_tables(text):
    """The rolling study's means with their 95% intervals, in two tables:
    the specimen and its friction, then its active band and the voids."""
    rows = mean_table(text)
    out = [written_by(text) + " The mean over the seeds and its 95% interval (Student's t):", ""]
    parts, part = [], []
    for column in ROLLING_TABLES + [None]:
        if column is None:
            parts.append(part)
            part = []
        else:
            part.append(column)
    for columns in parts:
        out.append("| elements | n | " + " | ".join(what for what, _ in columns) + " |")
        out.append("|---|---|" + "---|" * len(columns))
        for r in rows:
            flatness, mu_r = r["elements.flatness"], r["material.rolling_friction"]
            name = f"disks, mu_r {mu_r}" if flatness == "1" else f"ovals {flatness}"
            cells = [mean_and_interval(r.get(key, "")) for _, key in columns]
            out.append(f"| {name} | {r['n']} | " + " | ".join(cells) + " |")
        out.append("")
    return "\n".join(out)


def liquefaction_table(text):
    """From a liquefaction sweep.csv: N_L by sigma_v and by strain per
    material and seed, at each cyclic stress ratio (>N: not within N)."""
    rows = done_rows(text)
    csrs = sorted({float(r["shear.csr"]) for r in rows})
    groups = {}
    for r in rows:
        # A key that is no axis of the study has the base case's value:
        # apps/cases/cyclic-stress.toml's disks without rolling resistance.
        mu_r = float(r.get("material.rolling_friction") or 0.0)
        flatness = float(r.get("elements.flatness") or 1.0)
        name = f"disks, mu_r {mu_r:g}" if flatness == 1.0 else f"ovals {flatness:g}"
        groups.setdefault((name, r["seed"]), {})[float(r["shear.csr"])] = r

    def cycles(r, key):
        return f"{float(r[key]):.1f}" if r[key] else f">{float(r['max_cycles']):g}"

    out = ["| elements | seed | D_r | e | " + " | ".join(f"csr {c:g}" for c in csrs) + " |",
           "|---|---|---|---|" + "---|" * len(csrs)]
    for (name, seed), by_csr in groups.items():
        first = next(iter(by_csr.values()))
        cells = [f"{cycles(by_csr[c], 'n_liquefaction_sigma')} / {cycles(by_csr[c], 'n_liquefaction_strain')}"
                 if c in by_csr else "" for c in csrs]
        out.append(f"| {name} | {seed} | {float(first['relative_density']):.3f} | {float(first['void_ratio']):.4f} | "
                   + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


def step_cost(text):
    """From bench_solver's JSON (--benchmark_out): the SettledBed medians per
    kind and thread count, and each over the disks' on one thread."""
    d = json.loads(text)
    c = d["context"]
    medians = {}
    for b in d["benchmarks"]:
        if b.get("aggregate_name") == "median" and b["name"].startswith("BM_SettledBed/"):
            kind, threads = b["name"].split("/")[1], b["name"].split("threads:")[1].split("/")[0]
            medians[(kind, threads)] = b["real_time"]
    base = medians[("disks", "1")]
    out = [f"{c['ovaldem']} on {c['cpu']} ({c['simd']}, L2 {c['l2_per_core_KiB']} KiB per core, {c['num_cpus']} "
           f"CPUs), {c['date'][:10]}:", "",
           "| elements | threads | time per step [us] | over the disks' on 1 thread |", "|---|---|---|---|"]
    names = {"disks": "disks", "disks_rolling": "disks, mu_r 0.2", "ovals": "ovals 0.5"}
    for (kind, threads), t in sorted(medians.items(), key=lambda kv: (list(names).index(kv[0][0]), kv[0][1])):
        out.append(f"| {names.get(kind, kind)} | {threads} | {t:.1f} | {t / base:.2f} |")
    return "\n".join(out) + "\n"


# A preparation's stages, as sweep.csv's prepare_STAGE_steps name them.
STAGES = ["fall", "landing", "settling", "compression"]


def done_rows(text):
    """The rows of a sweep.csv whose runs are done."""
    return [r for r in csv.DictReader(io.StringIO(text)) if r["state"] == "done"]


def prepare_steps(row, stages=STAGES):
    """A sweep.csv row's preparation steps over `stages`."""
    return sum(float(row[f"prepare_{s}_steps"]) for s in stages)


def shape_of(row):
    return "disks" if float(row["elements.flatness"]) == 1.0 else f"ovals {float(row['elements.flatness']):g}"


def settling_damping(text):
    """From the settling-damping sweep.csv: per damping, each seed's packing
    fraction, coordination, settling steps and preparation steps."""
    rows = done_rows(text)
    out = ["| settling damping [1/s] | packing fraction, seeds 1 / 2 / 3 | coordination | settling [k steps] "
           "| preparation [k steps] |", "|---|---|---|---|---|"]
    for damping in dict.fromkeys(r["preparation.settling_damping"] for r in rows):
        rs = sorted((r for r in rows if r["preparation.settling_damping"] == damping), key=lambda r: int(r["seed"]))

        def cells(f):
            return " / ".join(f(r) for r in rs)
        packing = cells(lambda r: format(float(r["packing_fraction"]), ".4f"))
        coordination = cells(lambda r: format(float(r["initial_coordination"]), ".2f"))
        settling = cells(lambda r: format(float(r["prepare_settling_steps"]) / 1e3, ".0f"))
        total = cells(lambda r: format(prepare_steps(r) / 1e3, ".0f"))
        out.append(f"| {damping} | {packing} | {coordination} | {settling} | {total} |")
    return "\n".join(out) + "\n"


def preparation_stages(text):
    """From the preparation-scaling sweep.csv: each point's steps by stage
    (thousands), their total and its growth over the 1000 elements' of the
    same shape and cloud, the packing fraction, and the wall seconds and
    their growth likewise."""
    rows = done_rows(text)
    first = {(r["elements.flatness"], r["preparation.cloud"]): r for r in rows if r["elements.count"] == "1000"}
    base = {key: prepare_steps(r) for key, r in first.items()}
    wall = {key: float(r["prepare_wall_s"]) for key, r in first.items()}
    out = ["| elements | shape | cloud | " + " | ".join(f"{s} [k steps]" for s in STAGES)
           + " | total [k steps] | over 1000's | packing fraction | wall [s] | over 1000's |",
           "|---|---|---|" + "---|" * (len(STAGES) + 5)]
    for r in rows:
        shape = shape_of(r)
        key = (r["elements.flatness"], r["preparation.cloud"])
        growth = f"{prepare_steps(r) / base[key]:.2f}" if key in base else "--"
        wall_growth = f"{float(r['prepare_wall_s']) / wall[key]:.1f}" if key in wall else "--"
        cells = [f"{float(r[f'prepare_{s}_steps']) / 1e3:.0f}" for s in STAGES]
        out.append(f"| {r['elements.count']} | {shape} | {r['preparation.cloud']} | " + " | ".join(cells)
                   + f" | {prepare_steps(r) / 1e3:.0f} | {growth} | {float(r['packing_fraction']):.4f} | "
                   f"{float(r['prepare_wall_s']):.1f} | {wall_growth} |")
    return "\n".join(out) + "\n"


def specimen_intervals(label, keep):
    """A maker: from a sweep.md's means, the packing fraction and the
    coordination at the start of shear of the rows `keep` takes, each a
    mean over the seeds with its 95% interval, and the commit of the runs."""
    def make(text):
        made = written_by(text).split(" The runs were made by ovaldem at commit ")[-1].rstrip(".")
        cells = []
        for row in mean_table(text):
            name = keep(row)
            if name:
                cells.append(f"{name} (n = {row['n']}): packing fraction "
                             f"{mean_and_interval(row['packing_fraction'])}, coordination "
                             f"{mean_and_interval(row['initial_coordination'])}")
        return f"{label}, runs at {made}: " + "; ".join(cells) + ".\n"
    return make


def preparation_cost(text):
    """From the preparation-scaling sweep.csv: what a step of each
    preparation costs and why -- the cloud's height and the fall's steps
    over the 1000 elements', the square root of that height ratio (a fall
    from rest lasts as long), the wall nanoseconds per element-step, the
    steps per neighbour-list rebuild, the share of element-steps in free
    flight and the wall time's growth if those cost nothing; then, for the
    ovals from the lattice, the least steps the stages after the fall would
    have to take, the same at both sizes, for the preparation at 16,000
    elements to stay within 1.2 x 16 times that at 1000, and the most they
    could take at 16,000 as they are at 1000."""
    rows = done_rows(text)

    def height(r):  # the bed's height goes as the elements per cell width
        return float(r["elements.count"]) / float(r["cell.width"])

    def ns(r):
        return float(r["prepare_wall_s"]) / (prepare_steps(r) * float(r["elements.count"])) * 1e9

    def free_wall(r):
        return float(r["prepare_wall_s"]) * (1.0 - float(r["prepare_free_flight_share"]))

    first = {(r["elements.flatness"], r["preparation.cloud"]): r for r in rows if r["elements.count"] == "1000"}
    out = ["| elements | shape | cloud | height over 1000's | fall over 1000's | sqrt of the height's | "
           "ns per element-step | over 1000's | steps per rebuild | free flight [% of element-steps] | "
           "wall over 1000's, free flight free |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        shape = shape_of(r)
        b = first[(r["elements.flatness"], r["preparation.cloud"])]
        h = height(r) / height(b)
        out.append(f"| {r['elements.count']} | {shape} | {r['preparation.cloud']} | {h:.0f} | "
                   f"{float(r['prepare_fall_steps']) / float(b['prepare_fall_steps']):.2f} | {h ** 0.5:.2f} | "
                   f"{ns(r):.0f} | {ns(r) / ns(b):.2f} | {float(r['prepare_steps_per_rebuild']):.0f} | "
                   f"{100 * float(r['prepare_free_flight_share']):.1f} | {free_wall(r) / free_wall(b):.1f} |")
    small = first[("0.5", "lattice")]
    large = next(r for r in rows if (r["elements.flatness"], r["preparation.cloud"], r["elements.count"])
                 == ("0.5", "lattice", "16000"))
    # With the stages after the fall taking the same R steps at both sizes
    # (the best case: none grows) and the same cost per element-step, the
    # ratio (F_16000 + R) / (F_1000 + R) is within 1.2 only for R at least:
    fall_small, fall_large = prepare_steps(small, ["fall"]), prepare_steps(large, ["fall"])
    least = (fall_large - 1.2 * fall_small) / 0.2
    out.append("")
    out.append(f"From rest, the ovals' fall from the lattice takes {fall_small / 1e3:.0f}k steps at 1000 elements and "
               f"{fall_large / 1e3:.0f}k at 16,000. Were the stages after it to take the same steps at both sizes "
               f"(none of them growing) at the same cost per element-step, the preparation at 16,000 would be "
               f"within 1.2 x 16 times that at 1000 only if those stages took at least {least / 1e3:.0f}k steps, "
               f"more than the 1000 ovals' whole preparation takes now ({prepare_steps(small) / 1e3:.0f}k). "
               f"As they are at 1000 elements, those stages would have to take at most "
               f"{(1.2 * prepare_steps(small) - fall_large) / 1e3:.0f}k steps at 16,000, against the "
               f"{prepare_steps(small, STAGES[1:]) / 1e3:.0f}k they take at 1000 and the "
               f"{prepare_steps(large, STAGES[1:]) / 1e3:.0f}k at 16,000: fewer for a bed four times as tall.")
    return "\n".join(out) + "\n"


MAKERS = {
    ("media/settling-damping-sweep.csv", "the damped settling"): settling_damping,
    ("media/band-large-strain-steady.md", "the band at large strain"): whole_file,
    ("media/band-large-strain-compare.md", "circles against ovals"): whole_file,
    ("media/preparation-scaling-sweep.csv", "the preparation's stages"): preparation_stages,
    ("media/preparation-scaling-sweep.csv", "the preparation's cost"): preparation_cost,
    ("media/settling-damping-sweep.md", "today's 1000 ovals"): specimen_intervals(
        "1000 elements (settling-damping, undamped)",
        lambda r: "ovals 0.5" if r["preparation.settling_damping"] == "0" else None),
    ("media/band-large-strain-sweep.md", "today's 4000 elements"): specimen_intervals(
        "4000 elements (band-large-strain)", lambda r: shape_of(r) if r["elements.count"] == "4000" else None),
    ("media/rolling-step-cost.json", "the step's cost"): step_cost,
    ("media/liquefaction-sweep.csv", "N_L of each run"): liquefaction_table,
    ("media/rolling-sweep.md", "the rolling study's means"): rolling_tables,
    ("media/rolling-liquefaction-sweep.csv", "N_L of each run"): liquefaction_table,
    ("apps/cases/monotonic-oval.toml", "Table 1"): table_1,
    ("media/study-first-points.md", "the studies' first points"): whole_file,
    ("media/paper/summary.md", "the over-seeds table"): over_seeds_table,
    ("tests/data/golden-demo.json", "the demo's numbers"): demo_numbers,
}


def main():
    root, update = pathlib.Path(sys.argv[1]), "--update" in sys.argv[2:]
    pages = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    blocks, stale, unknown = 0, [], []

    def fill(page):
        def replace(m):
            nonlocal blocks
            head, source, what, body, tail = m.groups()
            maker = MAKERS.get((source, what))
            if not maker:
                unknown.append(f"{page.relative_to(root)}: no maker for '{source}: {what}'")
                return m.group(0)
            blocks += 1
            made = maker((root / source).read_text(encoding="utf-8"))
            if body != made:
                stale.append(f"{page.relative_to(root)}: the block from {source} ({what}) differs from the file")
            return head + made + tail
        return replace

    for page in pages:
        text = page.read_text(encoding="utf-8")
        new = BLOCK.sub(fill(page), text)
        if update and new != text:
            page.write_text(new, encoding="utf-8")
            print(f"doc tables: rewrote {page.relative_to(root)}")
    for line in unknown + ([] if update else stale):
        print(line)
    print(f"doc tables: {blocks} generated blocks")
    if blocks < 5:
        sys.exit("doc tables: fewer than 5 generated blocks: the README's and results' tables are gone")
    if unknown or (stale and not update):
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
