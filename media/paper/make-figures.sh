#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The paper's figures in media/ from a run of `ovaldem paper` (its cases' own
# seed, the folders <paper>/<case>): what docs/results.md, docs/shear-band.md
# and the README show. Each PNG names the build that drew it (its Software
# tag); summary.md and summary.json beside this script are that paper's.
#   bash media/paper/make-figures.sh OVALDEM PAPER_DIR
set -euo pipefail
ovaldem=$1 paper=$2
media="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ovaldem" plot "$paper"/monotonic-circle/series.csv "$paper"/monotonic-oval/series.csv --kind stress-strain \
  --width 900 --height 650 --title "Fig. 5(a) monotonic, stress-strain" -o "$media/fig5a-stress-strain.png"
"$ovaldem" plot "$paper"/monotonic-circle/series.csv "$paper"/monotonic-oval/series.csv --kind stress-path \
  --width 900 --height 650 --title "Fig. 5(b) monotonic, stress path" -o "$media/fig5b-stress-path.png"
"$ovaldem" plot "$paper"/cyclic-dense-circle/series.csv "$paper"/cyclic-dense-oval/series.csv --kind stress-path \
  --width 900 --height 650 --title "Figs. 8-9(b) cyclic dense, stress paths" -o "$media/fig8-9b-cyclic-dense-path.png"
"$ovaldem" plot "$paper"/cyclic-loose-circle/series.csv "$paper"/cyclic-loose-oval/series.csv --kind stress-path \
  --width 900 --height 650 --title "Figs. 10-11(b) cyclic loose, stress paths" -o "$media/fig10-11b-cyclic-loose-path.png"
for shape in circle oval; do
  run="$paper/monotonic-$shape"
  "$ovaldem" render "$run/final.state" --width 700 --title "monotonic-$shape" -o "$media/monotonic-$shape-gamma30-ux.png"
  "$ovaldem" render "$(ls "$run"/states/state_*.bin | tail -1)" --color-by dux --window 0.02 --width 700 \
    --title "monotonic-$shape" -o "$media/monotonic-$shape-gamma28-30-dux.png"
done
"$ovaldem" movie "$paper/monotonic-oval/states" --stress-panel --width 552 --crf 24 -o "$media/monotonic-oval-shear.mp4"
