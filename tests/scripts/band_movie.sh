#!/usr/bin/env bash
# `ovaldem band MOVIE.mp4` (issue 19): a movie made from the tiny case's
# states is measured frame by frame from its own calibration (container tags
# and the frame table), one CSV row per frame; --frame and --gamma pick one.
# The FWHM of each sheared frame is within 0.5 d of the PNG of the same state
# at the movie's width. (The 10-90 and erf widths of the less sheared frame
# are not yet within that: issue 19 item 3; printed, not asserted.)
#   band_movie.sh OVALDEM STATES_DIR WORKDIR
set -euo pipefail
ovaldem=$1 states=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work"
"$ovaldem" movie "$states" -o m.mp4 --width 400 > movie.log
[ -s m.mp4.frames.csv ] || { echo "no frame table beside the movie"; exit 1; }
"$ovaldem" band m.mp4 > band.csv
cat band.csv
[ "$(head -1 band.csv)" = "frame,step,gamma,centre_d,fwhm_d,w10_90_d,erf_d" ] || { echo "bad header"; exit 1; }
[ "$(wc -l < band.csv)" -eq 4 ] || { echo "not one row per frame"; exit 1; }
grep -q '^0,[0-9]*,[0-9.e-]*,,,,$' band.csv || { echo "the unsheared frame 0 was given a band"; exit 1; }
for k in 1 2; do
  "$ovaldem" render "$states/state_0000$k.bin" -o "s$k.png" --width 400 > /dev/null
  png=$("$ovaldem" band "s$k.png" --json | tr -d '\n')
  row=$(sed -n "$((k + 2))p" band.csv)
  python3 - "$png" "$row" <<'PY'
import json, sys
png = json.loads(sys.argv[1]); row = sys.argv[2].split(",")
movie = {"fwhm": float(row[4]), "10-90": float(row[5]), "erf": float(row[6])}
state = {"fwhm": png["fwhm_d"], "10-90": png["w10_90_d"], "erf": png["erf_d"]}
print("frame", row[0], " ".join(f"{k} {movie[k]:.2f} vs {state[k]:.2f} d" for k in movie))
assert abs(movie["fwhm"] - state["fwhm"]) <= 0.5, "FWHM of the movie frame off by more than 0.5 d"
PY
done
[ "$("$ovaldem" band m.mp4 --frame 2 | wc -l)" -eq 2 ] && "$ovaldem" band m.mp4 --frame 2 | grep -q '^2,'
"$ovaldem" band m.mp4 --gamma 0.005 | grep -q '^1,' || { echo "--gamma 0.005 did not pick frame 1"; exit 1; }
if "$ovaldem" band m.mp4 --frame 9 2> nine.err; then echo "frame 9 of 3 accepted"; exit 1; fi
grep -q 'has 3 frames, not frame 9' nine.err
"$ovaldem" band m.mp4 --plot evolution.png > /dev/null 2> plot.log
[ -s evolution.png ]
echo "band movie: all checks passed"
