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
  case's own values.

    python3 doc_tables.py SOURCE_DIR [--update]
"""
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


MAKERS = {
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
