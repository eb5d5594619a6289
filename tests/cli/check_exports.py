# SPDX-License-Identifier: MIT
"""The VTK exports as VTK's own reader sees them (vtkXMLPolyDataReader of
Debian's python3-vtk9; VTK has no .pvd reader, ParaView's is not packaged
beside it, so the collections are read as the XML they are).
  check_exports.py VTK_DIR CSV_DIR [STREAMED_DIR]
Checks: every collection entry is read, with its time and strain; counts,
fields and values equal the CSV export of the same states (CSV in shortest
exact form, VTK raw Float64: equal to the bit); the shape tensor's
eigenvalues are the semi-axes; the contact forces summed per element are
its net contact force; periodic contacts end at the image; the element
stresses weighted by volume sum to the contacts' Love-Weber sum; the states
exported during the run equal those exported from its saved states."""
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

import vtk

vtk_dir, csv_dir = sys.argv[1:3]
streamed_dir = sys.argv[3] if len(sys.argv) > 3 else None


def read_vtp(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode() != 0:
        raise SystemExit(f"VTK cannot read {path}")
    return r.GetOutput()


def tuples(array):
    return [array.GetTuple(k) for k in range(array.GetNumberOfTuples())]


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    assert a is not None and a.GetNumberOfTuples() == 1, f"field data {name}"
    return a.GetTuple(0)[0]


def collection(path):
    return [(float(d.get("timestep")), d.get("file")) for d in ET.parse(path).getroot().iter("DataSet")]


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def check_against_csv(vtp_array, csv_rows, name, kind):
    """kind: 1 scalar, 3 vector (x, y in the CSV), 9 tensor (xx, yy, xy)."""
    values = tuples(vtp_array)
    assert len(values) == len(csv_rows), f"{name}: {len(values)} tuples, CSV {len(csv_rows)} rows"
    for k, (v, r) in enumerate(zip(values, csv_rows)):
        if kind == 1:
            want = (float(r[name]),)
            got = (v[0],)
        elif kind == 3:
            want = (float(r[name + "_x"]), float(r[name + "_y"]), 0.0)
            got = v
        else:
            xx, yy, xy = float(r[name + "_xx"]), float(r[name + "_yy"]), float(r[name + "_xy"])
            want = (xx, xy, 0.0, xy, yy, 0.0, 0.0, 0.0)
            got = v[:8]
        assert got == want, f"{name} of row {k}: VTK {got}, CSV {want}"


checked_states = 0
elements_pvd = collection(os.path.join(vtk_dir, "elements.pvd"))
gamma_pvd = collection(os.path.join(vtk_dir, "elements.gamma.pvd"))
assert len(elements_pvd) == len(gamma_pvd) >= 2, "the collections list the states"
for part in ("contacts", "plates"):
    assert [f.replace(part, "elements") for _, f in collection(os.path.join(vtk_dir, part + ".pvd"))] == [
        f for _, f in elements_pvd], f"{part}.pvd lists other states"
for (t, file), (g, _) in zip(elements_pvd, gamma_pvd):
    stem = file[: -len(".elements.vtp")]
    oriented = 0
    e = read_vtp(os.path.join(vtk_dir, file))
    assert field(e, "TimeValue") == t, f"{file}: time {field(e, 'TimeValue')} vs the collection's {t}"
    assert field(e, "gamma") == g, f"{file}: gamma vs the collection's"
    er = rows(os.path.join(csv_dir, stem + ".elements.csv"))
    n = len(er)
    assert e.GetNumberOfPoints() == n and e.GetNumberOfVerts() == n, f"{file}: {e.GetNumberOfPoints()} points, {n} elements"
    pts = [e.GetPoint(k) for k in range(n)]
    assert all(p == (float(r["x"]), float(r["y"]), 0.0) for p, r in zip(pts, er)), f"{file}: positions"
    pd = e.GetPointData()
    for name, kind in [("id", 1), ("layer", 1), ("semi_major", 1), ("semi_minor", 1), ("angle", 1), ("shape", 9),
                       ("velocity", 3), ("angular_velocity", 1), ("displacement", 3), ("rotation", 1),
                       ("coordination", 1), ("contact_force", 3), ("force", 1), ("stress", 9), ("mean_stress", 1),
                       ("deviatoric_stress", 1)]:
        a = pd.GetArray(name)
        assert a is not None, f"{file}: no point array {name}"
        assert a.GetNumberOfComponents() == kind, f"{file}: {name} has {a.GetNumberOfComponents()} components"
        check_against_csv(a, er, name, kind)
    # The shape tensor draws the element: eigenvalues a, b in plane, zz = b,
    # and the major axis along the element's angle (mod pi) where a > b.
    for (xx, xy, _, _, yy, _, _, _, zz), r in zip(tuples(pd.GetArray("shape")), er):
        a, b = float(r["semi_major"]), float(r["semi_minor"])
        mean, radius = 0.5 * (xx + yy), math.hypot(0.5 * (xx - yy), xy)
        assert abs(mean + radius - a) < 1e-12 * a and abs(mean - radius - b) < 1e-12 * a and zz == b, "shape tensor"
        if a > 1.01 * b:
            turn = 0.5 * math.atan2(2 * xy, xx - yy) - float(r["angle"])
            assert abs(math.remainder(turn, math.pi)) < 1e-9, f"{file}: shape tensor's axis off the angle by {turn}"
            oriented += 1

    c = read_vtp(os.path.join(vtk_dir, stem + ".contacts.vtp"))
    cr = rows(os.path.join(csv_dir, stem + ".contacts.csv"))
    m = len(cr)
    assert c.GetNumberOfLines() == m and c.GetNumberOfPoints() == 2 * m, f"{stem}: {c.GetNumberOfLines()} lines, {m} contacts"
    cd = c.GetCellData()
    for name, kind in [("i", 1), ("j", 1), ("periodic", 1), ("normal_force", 1), ("tangential_force", 1),
                       ("force", 3), ("normal", 3), ("point", 3), ("overlap", 1)]:
        check_against_csv(cd.GetArray(name), cr, name, kind)
    # Net contact force per element, from the lines' forces.
    net = [[0.0, 0.0] for _ in range(n)]
    ids = [int(v[0]) for v in tuples(pd.GetArray("id"))]
    slot = {i: k for k, i in enumerate(ids)}
    big = 0.0
    thickness = field(e, "thickness")
    lw = [0.0, 0.0, 0.0]  # -(1/t) sum f (x) l: xx, yy, xy (symmetric part)
    periodic = 0
    for k in range(m):
        i, j = int(cd.GetArray("i").GetTuple(k)[0]), int(cd.GetArray("j").GetTuple(k)[0])
        fx, fy, _ = cd.GetArray("force").GetTuple(k)
        big = max(big, math.hypot(fx, fy))
        net[slot[i]][0] += fx
        net[slot[i]][1] += fy
        p0, p1 = c.GetPoint(2 * k), c.GetPoint(2 * k + 1)
        assert p0 == pts[slot[i]], f"{stem}: contact {k} does not start at element {i}"
        if j >= 0:
            net[slot[j]][0] -= fx
            net[slot[j]][1] -= fy
        lx, ly = p1[0] - p0[0], p1[1] - p0[1]  # branch vector, or the arm to the plate
        lw[0] -= fx * lx / thickness
        lw[1] -= fy * ly / thickness
        lw[2] -= 0.5 * (fx * ly + fy * lx) / thickness
        if cd.GetArray("periodic").GetTuple(k)[0]:
            periodic += 1
            jx = pts[slot[j]][0]
            assert abs(p1[0] - jx) > 0.5 * abs(p1[0] - p0[0]) and abs(p1[1] - pts[slot[j]][1]) < 1e-15, \
                f"{stem}: periodic contact {k} does not end at j's image"
    for k, (want, got) in enumerate(zip(net, tuples(pd.GetArray("contact_force")))):
        assert abs(want[0] - got[0]) <= 1e-9 * big and abs(want[1] - got[1]) <= 1e-9 * big, \
            f"{stem}: element {ids[k]}: contacts sum to {want}, its net contact force is {got[:2]}"
    volume_sum = [0.0, 0.0, 0.0]
    for (xx, xy, _, _, yy, _, _, _, _), r in zip(tuples(pd.GetArray("stress")), er):
        area = math.pi * float(r["semi_major"]) * float(r["semi_minor"])
        volume_sum[0] += area * xx
        volume_sum[1] += area * yy
        volume_sum[2] += area * xy
    scale = abs(lw[0]) + abs(lw[1])
    for q in range(3):
        assert abs(volume_sum[q] - lw[q]) <= 1e-9 * scale, f"{stem}: element stresses {volume_sum} vs contacts {lw}"
    pl = read_vtp(os.path.join(vtk_dir, stem + ".plates.vtp"))
    assert pl.GetNumberOfLines() == 2, f"{stem}: {pl.GetNumberOfLines()} plates"
    checked_states += 1
    last = (stem, n, m, periodic)
print(f"VTK: {checked_states} states read back; the last ({last[0]}): {last[1]} elements, {last[2]} contacts, "
      f"{last[3]} periodic, {oriented} oval axes along their angle")
if streamed_dir is None:
    sys.exit(0)

# The run's own exports: the same files as the export of its saved states
# where a step is in both (nothing is simulated twice).
index = rows(os.path.join(streamed_dir, "index.csv"))
streamed = {int(r["step"]): r["stem"] for r in index}
saved = {}
for t, file in elements_pvd:
    stem = file[: -len(".elements.vtp")]
    saved[int(field(read_vtp(os.path.join(vtk_dir, file)), "step"))] = stem
common = sorted(set(streamed) & set(saved))
assert collection(os.path.join(streamed_dir, "elements.pvd")), "the run wrote no collection"
assert common, f"no step in both: streamed {sorted(streamed)[:4]}, saved {sorted(saved)[:4]}"
for step in common:
    for part in ("elements", "contacts", "plates"):
        a = open(os.path.join(streamed_dir, f"{streamed[step]}.{part}.vtp"), "rb").read()
        b = open(os.path.join(vtk_dir, f"{saved[step]}.{part}.vtp"), "rb").read()
        assert a == b, f"step {step}: the run's {part} export differs from its saved state's"
print(f"streamed exports: {len(streamed)} states, {len(common)} at saved states' steps, byte-identical")
