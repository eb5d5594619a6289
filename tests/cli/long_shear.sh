#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Shear far past the paper's 30% (issue 52): the tiny case to gamma 250%,
# where the top plate travels more than three cell widths, is sound (the
# energy balance closes, kappa is stated, the glued layers move with their
# plates, every element stays between the plates and inside the periodic
# cell), and the same run split over three invocations (SIGTERM, --resume,
# SIGTERM, --resume) writes the uninterrupted run's series and final state
# byte for byte. The strain rate is 2/s, ten times the paper's, to keep the
# million steps a few seconds: soundness, not quasi-static physics, is the
# point here.
#   long_shear.sh OVALDEM CASE.toml WORKDIR
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work"
sed -e 's/^final_strain = .*/final_strain = 2.5/' -e 's/^strain_rate = .*/strain_rate = 2.0/' \
    -e 's/^state_every_strain = .*/state_every_strain = 0.05/' -e 's/^name = .*/name = "tiny-250"/' \
    "$case_file" > long.toml
grep -q '^final_strain = 2.5$' long.toml && grep -q '^strain_rate = 2.0$' long.toml
printf 'checkpoint_minutes = 0.002\n' >> long.toml

"$ovaldem" run long.toml --out ref > ref.log 2>&1
for state in specimen final; do "$ovaldem" export "ref/$state.state" --format csv -o ref-csv > /dev/null; done
python3 - ref/summary.json ref-csv long.toml <<'EOF'
import csv, json, sys
s = json.load(open(sys.argv[1]))
width = 0.03  # tests/cases/tiny-shear.toml cell.width
assert s["final_gamma"] >= 2.5, s["final_gamma"]
travel = s["final_gamma"] * s["height_m"]
assert travel > 3 * width, f"the top plate travelled {travel} m, not three cell widths"
for key in ("energy_balance_error", "max_energy_balance_error"):
    assert abs(s[key]) < 5e-3, f"{key} {s[key]}"
assert s["kappa_min"] is not None and s["kappa_min"] > 0, s["kappa_min"]
assert s["max_contact_depth_ratio"] < 0.2, s["max_contact_depth_ratio"]

def rows(name):
    return list(csv.DictReader(open(f"{sys.argv[2]}/{name}.elements.csv")))
before, after = rows("specimen"), rows("final")
assert len(before) == len(after) == 150
bottom = min(float(r["y"]) - float(r["semi_major"]) for r in before)
top = max(float(r["y"]) + float(r["semi_major"]) for r in before)
top_travel, bottom_layer = None, 0
for b, a in zip(before, after):
    assert b["id"] == a["id"]
    x, y = float(a["x"]), float(a["y"])
    assert 0.0 <= x < width, f"element {a['id']} at x {x}, outside the periodic cell"
    assert bottom <= y <= top, f"element {a['id']} at y {y}, outside [{bottom}, {top}]"
    dx, dy = float(a["displacement_x"]), float(a["displacement_y"])
    if a["layer"] == "1":  # glued to the bottom plate: it never moves
        bottom_layer += 1
        assert dx == 0.0 and dy == 0.0, f"bottom layer element {a['id']} moved ({dx}, {dy})"
    elif a["layer"] == "2":  # glued to the top plate: it travels with it
        top_travel = dx if top_travel is None else top_travel
        assert abs(dx - top_travel) < 1e-12 and abs(dy) < 1e-12, f"top layer element {a['id']} ({dx}, {dy})"
assert bottom_layer > 0 and top_travel is not None and abs(top_travel - travel) < 1e-3 * travel, (top_travel, travel)
print(f"gamma {s['final_gamma']:.3f}: top plate travel {travel * 1e3:.1f} mm = {travel / width:.2f} cell widths, "
      f"energy balance {s['energy_balance_error']:.2e} (max {s['max_energy_balance_error']:.2e}), "
      f"kappa_min {s['kappa_min']:.1f}")
EOF

# The same run in three invocations: stopped by SIGTERM (a batch system's
# time limit) at gamma >= 50% and again at >= 150%, resumed each time.
wait_for() { for _ in $(seq 3000); do [ -e "$1" ] && return 0; sleep 0.02; done; echo "no $1"; exit 1; }
stop_at() {
  "$ovaldem" run long.toml --out split "${@:2}" > "split-$1.log" 2>&1 &
  local pid=$! status=0
  wait_for "split/states/state_$1.bin"
  kill -TERM $pid
  wait $pid || status=$?
  [ $status -eq 75 ] || { echo "stop at state $1: exit status $status, not 75"; cat "split-$1.log"; exit 1; }
}
stop_at 00010
stop_at 00030 --resume
"$ovaldem" run long.toml --out split --resume > split-last.log 2>&1
cmp ref/series.csv split/series.csv || { echo "the split run's series.csv differs"; exit 1; }
cmp ref/final.state split/final.state || { echo "the split run's final.state differs"; exit 1; }
grep -q '"run_segments": 3' split/summary.json || { echo "not run in three segments"; exit 1; }
echo "long shear: all checks passed"
