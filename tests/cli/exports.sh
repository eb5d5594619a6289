#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Exports read back by other programs' own readers (issue 17): VTK's
# vtkXMLPolyDataReader (Debian's python3-vtk9) and LAMMPS's read_dump, and
# bad arguments refused with one line and nothing passed off as complete.
#   exports.sh OVALDEM CASE.toml WORKDIR
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cd "$work"

# A run exporting as it goes, and its saved states exported afterwards.
"$ovaldem" run "$case_file" --out run --export streamed --export-every-strain 0.005 > run.log
"$ovaldem" export run/states --format vtk -o vtk > vtk.log
"$ovaldem" export run/states --format csv -o csv > csv.log
"$ovaldem" export run/final.state --format dump -o dump > dump.log
/usr/bin/python3 "$here/check_exports.py" vtk csv streamed

# Ovals: the shape tensor's major axis lies along each element's angle (the
# disks above leave it undefined), so that ParaView's Tensor Glyph draws them
# as they are. 40 of them: 150 ovals take 25 s to prepare (2.5 min under
# ASan), 40 take 1 s, and every one is checked all the same.
sed -E 's/^flatness = 1.0 /flatness = 0.5 /; s/^final_strain = 0.01/final_strain = 0.002/;
        s/^state_every_strain = 0.005/state_every_strain = 0.001/; s/^count = 150( |$)/count = 40\1/' "$case_file" > oval.toml
grep -q '^count = 40' oval.toml
"$ovaldem" run oval.toml --out oval > oval.log
"$ovaldem" export oval/states --format vtk -o oval-vtk > /dev/null
"$ovaldem" export oval/states --format csv -o oval-csv > /dev/null
/usr/bin/python3 "$here/check_exports.py" oval-vtk oval-csv | tee oval-check.log
grep -q ', 40 oval axes along their angle' oval-check.log || { echo "ovals: not every axis was checked"; exit 1; }

# LAMMPS reads the dump back: the same ids and positions, to the last bit
# (both sides print 17 significant digits).
cat > in.read_dump <<'LMP'
units si
dimension 2
boundary p f p
atom_style atomic
read_dump dump/final.dump STEP x y box yes add yes
write_dump all custom lammps.txt id x y modify sort id format float %.17g
LMP
step=$(sed -n 2p dump/final.dump)
sed -i "s/STEP/$step/" in.read_dump
# A fresh LAMMPS needs the box before read_dump: made from the dump's bounds.
read -r xlo xhi < <(sed -n 6p dump/final.dump)
read -r ylo yhi < <(sed -n 7p dump/final.dump)
read -r zlo zhi < <(sed -n 8p dump/final.dump)
sed -i "s/^read_dump/region cell block $xlo $xhi $ylo $yhi $zlo $zhi\ncreate_box 3 cell\nmass * 1.0\nread_dump/" in.read_dump
lmp -in in.read_dump -log none -echo none -screen none
/usr/bin/python3 - dump/final.dump lammps.txt <<'PY'
import sys
def atoms(path, id_col, cols):
    rows = {}
    lines = open(path).read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    for l in lines[start:]:
        f = l.split()
        rows[int(f[id_col])] = tuple(float(f[c]) for c in cols)
    return rows
ours = atoms(sys.argv[1], 0, (2, 3))
theirs = atoms(sys.argv[2], 0, (1, 2))
assert len(ours) == len(theirs) > 0, (len(ours), len(theirs))
bad = [i for i in ours if ours[i] != theirs[i]]
assert not bad, f"LAMMPS read other positions for {len(bad)} atoms, e.g. {bad[0]}: {ours[bad[0]]} vs {theirs[bad[0]]}"
print(f"LAMMPS read_dump: {len(ours)} atoms at the same positions")
PY

# Bad arguments: one line, non-zero, nothing written.
refused() {  # refused NAME EXPECTED-TEXT COMMAND...
  local name=$1 text=$2; shift 2
  local rc=0
  "$@" > "$name.out" 2> "$name.err" || rc=$?
  [ "$rc" -ne 0 ] || { echo "$name: exit status 0"; exit 1; }
  [ "$(wc -l < "$name.err")" -eq 1 ] || { echo "$name: not one line:"; cat "$name.err"; exit 1; }
  grep -q -- "$text" "$name.err" || { echo "$name: '$text' not in: $(cat "$name.err")"; exit 1; }
}
refused format "format" "$ovaldem" export run/final.state --format vtu -o bad-format
[ ! -e bad-format ] || { echo "an unknown format wrote bad-format"; exit 1; }
mkdir -p empty
refused no-states "empty" "$ovaldem" export empty --format vtk -o bad-empty
[ ! -e bad-empty ] || { echo "a directory without states wrote bad-empty"; exit 1; }
touch a-file
refused unwritable "a-file/out" "$ovaldem" export run/final.state --format vtk -o a-file/out
refused run-unwritable "a-file/out" "$ovaldem" run "$case_file" --out bad-run --export a-file/out
[ ! -e bad-run ] || { echo "a run with an unwritable export directory started"; exit 1; }
# A damaged state in the middle of a directory: the export stops naming it,
# and no collection lists what was written before it.
mkdir -p damaged
cp run/states/state_00000.bin run/states/state_00002.bin damaged/
head -c 1000 run/states/state_00001.bin > damaged/state_00001.bin
refused damaged "state_00001.bin" "$ovaldem" export damaged --format vtk -o bad-damaged
[ ! -e bad-damaged/elements.pvd ] || { echo "a failed export wrote its collection"; exit 1; }
[ -z "$(find bad-damaged -name '*.part')" ] || { echo "a failed export left .part files"; exit 1; }
echo "exports: all checks passed"
