# SPDX-License-Identifier: MIT
"""The LAMMPS dump as OVITO and LAMMPS read its ellipses (issue 30).

(a) OVITO: the dump's header mapped by OVITO 3's automatic column mapping,
    a copy of the table in its LAMMPS dump importer
    (src/ovito/particles/import/lammps/LAMMPSTextDumpImporter.cpp,
    generateAutomaticColumnMapping; docs/exports.md): every
    geometry column maps, the cell is 2D (no Position.Z), and the values
    OVITO takes (Orientation as X, Y, Z, W; Aspherical Shape as semi-axes)
    turn each element's long axis to its angle and size it as the CSV
    export's semi_major and semi_minor.
(b) LAMMPS (Debian's, ASPHERE): the same ellipses written from the CSV
    export as an `atom_style ellipsoid` data file, read by read_data and
    dumped by LAMMPS's own compute property/atom (shapex.. as diameters,
    quatw quati quatj quatk): LAMMPS's shape and quaternion equal the dump's
    columns element by element, after LAMMPS's conventions.

    dump_ellipses.py DUMP ELEMENTS_CSV WORKDIR
"""
import csv
import math
import pathlib
import subprocess
import sys

dump_path, csv_path, work = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])

# OVITO's automatic mapping, the part of its table that names geometry: a
# (lower-case) column name -> (property, component).
OVITO_MAPPING = {
    "x": ("Position", 0), "xu": ("Position", 0), "y": ("Position", 1), "yu": ("Position", 1),
    "z": ("Position", 2), "zu": ("Position", 2),
    "vx": ("Velocity", 0), "vy": ("Velocity", 1), "vz": ("Velocity", 2),
    "id": ("Particle Identifier", 0), "type": ("Particle Type", 0),
    "radius": ("Radius", 0), "diameter": ("Radius", 0),
    "c_orient[1]": ("Orientation", 0), "c_orient[2]": ("Orientation", 1),
    "c_orient[3]": ("Orientation", 2), "c_orient[4]": ("Orientation", 3),
    "c_shape[1]": ("Aspherical Shape", 0), "c_shape[2]": ("Aspherical Shape", 1),
    "c_shape[3]": ("Aspherical Shape", 2),
}
# OVITO's Orientation components are (X, Y, Z, W).
X, Y, Z, W = range(4)


def read_dump(path):
    lines = pathlib.Path(path).read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    names = lines[k].split()[2:]
    return names, [list(map(float, line.split())) for line in lines[k + 1:]]


def rotate(q, v):
    """v turned by the unit quaternion q = (X, Y, Z, W)."""
    x, y, z, w = q
    # v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    u = (x, y, z)
    cross = lambda a, b: (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    t = cross(u, v)
    t2 = cross(u, t)
    return tuple(v[i] + 2 * w * t[i] + 2 * t2[i] for i in range(3))


names, rows = read_dump(dump_path)
with open(csv_path, newline="") as f:
    elements = {int(r["id"]): r for r in csv.DictReader(f)}

# (a) What OVITO maps, and what it then shows.
mapped = {}
for col, name in enumerate(names):
    if name.lower() in OVITO_MAPPING:
        mapped[OVITO_MAPPING[name.lower()]] = col
for prop, n in (("Position", 2), ("Orientation", 4), ("Aspherical Shape", 3), ("Radius", 1), ("Velocity", 2)):
    for c in range(n):
        assert (prop, c) in mapped, f"OVITO maps no column to {prop}[{c}]: header {names}"
assert ("Position", 2) not in mapped, "a z column: OVITO would take the cell as 3D"
worst_axis = worst_size = 0.0
for row in rows:
    e = elements[int(row[mapped[("Particle Identifier", 0)]]) - 1]  # LAMMPS ids count from 1
    q = [row[mapped[("Orientation", c)]] for c in range(4)]
    assert abs(sum(c * c for c in q) - 1.0) < 1e-12, q
    theta = float(e["angle"])
    axis = rotate(q, (1.0, 0.0, 0.0))
    worst_axis = max(worst_axis, math.hypot(axis[0] - math.cos(theta), axis[1] - math.sin(theta)), abs(axis[2]))
    a, b = float(e["semi_major"]), float(e["semi_minor"])
    shape = [row[mapped[("Aspherical Shape", c)]] for c in range(3)]
    worst_size = max(worst_size, abs(shape[0] - a) / a, abs(shape[1] - b) / b, abs(shape[2] - b) / b)
    assert abs(row[mapped[("Radius", 0)]] - math.sqrt(a * b)) <= 1e-15 * a
assert worst_axis < 1e-12, f"OVITO would turn a long axis {worst_axis:.3g} off its angle"
assert worst_size < 1e-15, f"OVITO would size an ellipse {worst_size:.3g} off its semi-axes"
flat = sum(float(e["semi_minor"]) < 0.9 * float(e["semi_major"]) for e in elements.values())
assert flat > len(elements) // 2, f"only {flat} ovals: the axis check needs ellipses"
print(f"OVITO mapping: {len(rows)} ellipses ({flat} ovals), long axes within {worst_axis:.1e} of their angle")

# (b) LAMMPS: the ellipses from the CSV as a data file, dumped by LAMMPS.
xs = [float(e["x"]) for e in elements.values()]
ys = [float(e["y"]) for e in elements.values()]
reach = max(float(e["semi_major"]) for e in elements.values())
with open(work / "ellipses.data", "w") as f:
    f.write("ovaldem ellipses, written from the CSV export\n\n")
    f.write(f"{len(elements)} atoms\n{len(elements)} ellipsoids\n1 atom types\n\n")
    f.write(f"{min(xs) - reach:.17g} {max(xs) + reach:.17g} xlo xhi\n")
    f.write(f"{min(ys) - reach:.17g} {max(ys) + reach:.17g} ylo yhi\n")
    f.write(f"{-reach:.17g} {reach:.17g} zlo zhi\n\nAtoms # ellipsoid\n\n")
    for i, e in sorted(elements.items()):
        f.write(f"{i + 1} 1 1 2650 {float(e['x']):.17g} {float(e['y']):.17g} 0\n")
    f.write("\nEllipsoids\n\n")
    for i, e in sorted(elements.items()):
        a, b, t = float(e["semi_major"]), float(e["semi_minor"]), float(e["angle"])
        # LAMMPS: three diameters, and the quaternion as w i j k.
        f.write(f"{i + 1} {2 * a:.17g} {2 * b:.17g} {2 * b:.17g} {math.cos(t / 2):.17g} 0 0 {math.sin(t / 2):.17g}\n")
(work / "in.ellipses").write_text(
    "units si\ndimension 2\nboundary f f p\natom_style ellipsoid\n"
    "read_data ellipses.data\n"
    "compute p all property/atom shapex shapey shapez quatw quati quatj quatk\n"
    "dump d all custom 1 lammps-ellipses.dump id c_p[1] c_p[2] c_p[3] c_p[4] c_p[5] c_p[6] c_p[7]\n"
    "dump_modify d sort id format float %.17g\nrun 0\n")
subprocess.run(["lmp", "-in", "in.ellipses", "-log", "none", "-echo", "none", "-screen", "none"], cwd=work, check=True)
_, theirs = read_dump(work / "lammps-ellipses.dump")
assert len(theirs) == len(rows), (len(theirs), len(rows))
ours = {int(r[names.index("id")]): r for r in rows}
col = {n: names.index(n) for n in names}
worst_q = worst_d = 0.0
for t in theirs:
    r = ours[int(t[0])]
    shape = [2 * r[col[f"c_shape[{c}]"]] for c in (1, 2, 3)]  # LAMMPS's diameters
    # LAMMPS's (w, i, j, k) against the dump's (X, Y, Z, W); a quaternion and its negative are one turn.
    q = [r[col["c_orient[4]"]], r[col["c_orient[1]"]], r[col["c_orient[2]"]], r[col["c_orient[3]"]]]
    sign = 1.0 if sum(q[c] * t[4 + c] for c in range(4)) >= 0 else -1.0
    worst_q = max(worst_q, max(abs(sign * q[c] - t[4 + c]) for c in range(4)))
    worst_d = max(worst_d, max(abs(shape[c] - t[1 + c]) / t[1 + c] for c in range(3)))
assert worst_q < 1e-12, f"LAMMPS's quaternion differs from the dump's by {worst_q:.3g}"
assert worst_d < 1e-12, f"LAMMPS's shape differs from the dump's by {worst_d:.3g} (relative)"
print(f"LAMMPS read_data (ellipsoid): {len(theirs)} ellipses, quaternions within {worst_q:.1e}, "
      f"shapes within {worst_d:.1e} of the dump's")
