#!/usr/bin/env bash
# The LAMMPS dump of ovals as OVITO's importer and LAMMPS's read_data take
# its ellipses (tests/cli/dump_ellipses.py).
#   dump_ellipses.sh OVALDEM CASE.toml WORKDIR
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cd "$work"
sed 's/^flatness = 1.0 /flatness = 0.5 /; s/^final_strain = 0.01/final_strain = 0.002/' "$case_file" > oval.toml
grep -q '^flatness = 0.5 ' oval.toml
"$ovaldem" run oval.toml --out oval --quiet > /dev/null
"$ovaldem" export oval/final.state --format dump -o dump > /dev/null
"$ovaldem" export oval/final.state --format csv -o csv > /dev/null
/usr/bin/python3 "$here/dump_ellipses.py" dump/final.dump csv/final.elements.csv .
