#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The LAMMPS dump of ovals as OVITO's importer and LAMMPS's read_data take
# its ellipses (tests/cli/dump_ellipses.py).
#   dump_ellipses.sh OVALDEM CASE.toml WORKDIR
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cd "$work"
# 40 ovals (150 take 25 s to prepare, 40 take 1 s; every one is checked).
sed -E 's/^flatness = 1.0 /flatness = 0.5 /; s/^final_strain = 0.01/final_strain = 0.002/; s/^count = 150( |$)/count = 40\1/' \
    "$case_file" > oval.toml
grep -q '^flatness = 0.5 ' oval.toml && grep -q '^count = 40' oval.toml || { echo "the tiny case's keys moved: oval.toml is not 40 ovals"; exit 1; }
"$ovaldem" run oval.toml --out oval --quiet > /dev/null
"$ovaldem" export oval/final.state --format dump -o dump > /dev/null
"$ovaldem" export oval/final.state --format csv -o csv > /dev/null
/usr/bin/python3 "$here/dump_ellipses.py" dump/final.dump csv/final.elements.csv .

# The checks can fail: the same dump with its quaternion in LAMMPS's order
# (W first), or its shape in diameters, is refused.
/usr/bin/python3 - dump/final.dump <<'PY'
import pathlib, sys
lines = pathlib.Path(sys.argv[1]).read_text().splitlines()
k = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
names = lines[k].split()[2:]
orient = [names.index(f"c_orient[{c}]") for c in (1, 2, 3, 4)]
shape = [names.index(f"c_shape[{c}]") for c in (1, 2, 3)]
def wrong(path, change):
    out = lines[:k + 1]
    for line in lines[k + 1:]:
        f = line.split()
        change(f)
        out.append(" ".join(f))
    pathlib.Path(path).write_text("\n".join(out) + "\n")
def w_first(f):
    q = [f[i] for i in orient]
    for i, v in zip(orient, [q[3], q[0], q[1], q[2]]):
        f[i] = v
def diameters(f):
    for i in shape:
        f[i] = repr(2 * float(f[i]))
wrong("w-first.dump", w_first)
wrong("diameters.dump", diameters)
PY
for wrong in w-first diameters; do
  if /usr/bin/python3 "$here/dump_ellipses.py" "$wrong.dump" csv/final.elements.csv . > "$wrong.log" 2>&1; then
    echo "a dump with its $wrong passed the checks"; exit 1
  fi
  grep -q AssertionError "$wrong.log" || { echo "$wrong: failed, but not on a check:"; cat "$wrong.log"; exit 1; }
done
echo "dump ellipses: all checks passed, and a quaternion in LAMMPS's order or a shape in diameters fails them"
