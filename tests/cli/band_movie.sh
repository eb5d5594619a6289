#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `ovaldem band MOVIE.mp4` (issue 19). A movie of the tiny case's states at
# the demo's size (1280 px, crf 20) is measured frame by frame from its own
# calibration (container tags and the frame table); every width and the
# centre of every frame with a band must be within 0.5 d of the PNG of the
# same frame (`movie --frames`: the same state, size and colour range). The
# particles' widths (`ovaldem band STATES_DIR`) are printed beside them.
# Then the movies a user may bring: one made by another program (FFmpeg's
# own test pattern), one without ovaldem's metadata (as an older ovaldem
# wrote them), one moved without its frame table, and a cut .part.
#   band_movie.sh OVALDEM STATES_DIR WORKDIR
set -euo pipefail
ovaldem=$1 states=$2 work=$3
command -v ffmpeg > /dev/null || { echo "ffmpeg (Debian's, FFmpeg's command line) is needed: bash build.sh test installs it"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
cd "$work"
"$ovaldem" movie "$states" -o m.mp4 --frames fr > movie.log
[ -s m.mp4.frames.csv ] || { echo "no frame table beside the movie"; exit 1; }
"$ovaldem" band m.mp4 > band.csv
"$ovaldem" band "$states" > particles.csv
cat band.csv
header="frame,step,gamma,centre_d,fwhm_d,w10_90_d,erf_d,jump_d,gamma0,rotation_d"
[ "$(head -1 band.csv)" = "$header" ] && [ "$(head -1 particles.csv)" = "$header" ] || { echo "bad header"; exit 1; }
[ "$(wc -l < band.csv)" -eq 4 ] && [ "$(wc -l < particles.csv)" -eq 4 ] || { echo "not one row per frame and state"; exit 1; }
grep -q '^0,[0-9]*,[0-9.e-]*,,,,,,,$' band.csv || { echo "the unsheared frame 0 was given a band"; exit 1; }
grep -q '^0,[0-9]*,[0-9.e-]*,,,,,,,$' particles.csv || { echo "the unsheared state 0 was given a band"; exit 1; }
for k in 1 2; do "$ovaldem" band "fr/frame_0000$k.png" --json | tr -d '\n' > "png$k.json"; done
python3 - <<'PY'
import csv, json
movie = list(csv.DictReader(open("band.csv")))
particles = list(csv.DictReader(open("particles.csv")))
meta = list(csv.DictReader(open("m.mp4.frames.csv")))
keys = ["centre_d", "fwhm_d", "w10_90_d", "erf_d"]
for k in (1, 2):
    assert abs(float(movie[k]["jump_d"]) - float(particles[k]["jump_d"])) <= 0.02, f"frame {k}: the jump differs"
for k in (1, 2):
    png = json.load(open(f"png{k}.json"))
    d = float(meta[k]["MeanDiameter"])
    frame = {"centre_d": (png["centre_m"] - float(meta[k]["PlateBottom"])) / d,
             "fwhm_d": png["fwhm_d"], "w10_90_d": png["w10_90_d"], "erf_d": png["erf_d"]}
    print(f"frame {k}:", "; ".join(f"{key[:-2]} movie {float(movie[k][key]):.2f} png {frame[key]:.2f} "
                                  f"particles {float(particles[k][key]):.2f} d" for key in keys))
    assert movie[k]["gamma"] == particles[k]["gamma"], "frame and state strains differ"
    for key in keys:
        assert abs(float(movie[k][key]) - frame[key]) <= 0.5, f"frame {k}: {key} of the movie off its PNG by more than 0.5 d"
PY
"$ovaldem" band m.mp4 --frame 2 > frame2.csv
[ "$(wc -l < frame2.csv)" -eq 2 ] && grep -q '^2,' frame2.csv || { echo "--frame 2 did not give frame 2 alone: $(cat frame2.csv)"; exit 1; }
"$ovaldem" band m.mp4 --gamma 0.005 | grep -q '^1,' || { echo "--gamma 0.005 did not pick frame 1"; exit 1; }
if "$ovaldem" band m.mp4 --frame 9 2> nine.err; then echo "frame 9 of 3 accepted"; exit 1; fi
grep -q 'has 3 frames, not frame 9' nine.err
"$ovaldem" band m.mp4 --plot evolution.png > /dev/null 2> plot.log
"$ovaldem" band "$states" --plot states.png > /dev/null 2>> plot.log
[ -s evolution.png ] && [ -s states.png ] || { echo "band --plot wrote no figure"; exit 1; }

# With the stress and band panels beside the particles (fixed axes over
# the states) the frames are wider, and the band read from them the same:
# the calibration's cell keeps the panels out (within 0.05 d: the encoder
# spends its bits over a wider frame).
"$ovaldem" movie "$states" -o panels.mp4 --stress-panel --band-panel > /dev/null
"$ovaldem" band panels.mp4 > panels.csv
python3 - <<'PY'
import csv
a, b = list(csv.DictReader(open("band.csv"))), list(csv.DictReader(open("panels.csv")))
assert len(a) == len(b) == 3
for r, s in zip(a, b):
    for key in ("centre_d", "fwhm_d", "w10_90_d", "erf_d"):
        assert (r[key] == "") == (s[key] == ""), "a band with the panels, none without (or the reverse)"
        assert r[key] == "" or abs(float(r[key]) - float(s[key])) <= 0.05, f"frame {r['frame']}: {key} moved with the panels"
PY

# A colour range twenty times the last state's jump leaves the frames a few
# of its colours: said, with the strain up to which it holds.
"$ovaldem" movie "$states" -o wide.mp4 --range 0:5 > /dev/null
"$ovaldem" band wide.mp4 > /dev/null 2> wide.err
grep -q 'wide.mp4: 2 frames (up to gamma 1%) have a displacement jump under 10% of the colour range' wide.err
if grep -q 'under 10%' plot.log; then echo "the demo-sized movie was said to be coarse"; exit 1; fi

# Another program's movie: every calibration flag is asked for, and only
# those still missing once some are given.
ffmpeg -v error -f lavfi -i testsrc=size=320x240:rate=30 -t 1 -pix_fmt yuv420p foreign.mp4
if "$ovaldem" band foreign.mp4 > /dev/null 2> foreign.err; then echo "a movie without calibration was measured"; exit 1; fi
grep -q 'foreign.mp4: no calibration in the movie .*give --colormap, --range, --metres-per-pixel, --origin-y and --mean-diameter$' foreign.err
if "$ovaldem" band foreign.mp4 --colormap viridis --range 0:1 > /dev/null 2> foreign2.err; then echo "half a calibration accepted"; exit 1; fi
grep -q 'give --metres-per-pixel, --origin-y and --mean-diameter$' foreign2.err

# An ovaldem movie without its metadata (stripped by FFmpeg: what an ovaldem
# before issue 19 wrote) asks the same, and to re-render it from its states;
# given the five numbers it measures (the whole frame, as it knows no plates
# or cell: not the tagged movie's numbers, so only that it measures).
ffmpeg -v error -i m.mp4 -map_metadata -1 -c copy old.mp4
if "$ovaldem" band old.mp4 > /dev/null 2> old.err; then echo "a movie without metadata was measured"; exit 1; fi
grep -q 'old.mp4: no calibration in the movie .*ovaldem movie STATES' old.err
calibration=$(python3 - <<'PY'
import csv
m = list(csv.DictReader(open("m.mp4.frames.csv")))[0]
print(f"--colormap {m['Colormap']} --range {m['RangeLow']}:{m['RangeHigh']} --metres-per-pixel {m['MetresPerPixel']}"
      f" --origin-y {m['OriginY']} --mean-diameter {1e3 * float(m['MeanDiameter'])!r}")
PY
)
# shellcheck disable=SC2086  # the flags are words
"$ovaldem" band old.mp4 $calibration > old.csv
[ "$(wc -l < old.csv)" -eq 4 ] && grep -q '^2,,,[0-9.]*,[0-9.]*,[0-9.]*,[0-9.]*,[0-9.]*,,$' old.csv || { echo "the stripped movie was not measured"; exit 1; }

# Moved without its frame table: the movie's own calibration, strains unknown.
mkdir lone
cp m.mp4 lone/
"$ovaldem" band lone/m.mp4 > lone.csv 2> lone.err
grep -q 'its frame table m.mp4.frames.csv is not beside it' lone.err
diff <(cut -d, -f1,4- band.csv) <(cut -d, -f1,4- lone.csv) || { echo "the movie alone measured otherwise"; exit 1; }
grep -q '^1,,,' lone.csv || { echo "strains given without the frame table"; exit 1; }

# A cut movie: a run that stops at a broken state leaves its .part and the
# table's .part (one fragment per frame at 1 fps); cut into its last
# fragment, the frames before it are measured, and the cut is said.
mkdir -p cut/states && cp "$states"/* cut/states/
last=$(ls cut/states | tail -1)
head -c 100 "cut/states/$last" > cut/states/state_99999.bin
if "$ovaldem" movie cut/states -o cut/m.mp4 --fps 1 --range 0:0.5 > /dev/null 2> cut.err; then echo "a broken state was accepted"; exit 1; fi
[ -s cut/m.mp4.part ] && [ -s cut/m.mp4.frames.csv.part ] && [ ! -e cut/m.mp4 ] || { echo "no .part left by the stopped movie"; exit 1; }
truncate -s -1000 cut/m.mp4.part
"$ovaldem" band cut/m.mp4.part > cut.csv 2> cut.err
cat cut.err
[ "$(wc -l < cut.csv)" -eq 3 ] || { echo "the cut movie did not give its first two frames"; exit 1; }
grep -q 'cut short .*: 2 of the 3 frames in its table decode' cut.err
# An incremental field (issue 27): the movie of dux over a window of 0.5%
# (one state back), read frame by frame, within one bin of the profile
# (1 d) of the particles' active band (`band STATES --window`) in every
# frame with a band, and each frame's window named in the table; averaged
# over a strain range. Centre, 10-90 and erf widths: the tiny case is 15 d
# tall, and a window's strain may spread over most of it (erf width 7 d,
# frames and particles 0.5 d apart where the band is 3 d wide and they
# agree to 0.1 d). Not the FWHM: in such a window du_x/dy can have a second
# peak just above half its maximum, or a dip just below, and the FWHM is
# then 3.9 d or 10.7 d as one bin's value falls (the same window's PNG and
# movie frame gave both).
"$ovaldem" movie "$states" -o dux.mp4 --color-by dux --window 0.005 > /dev/null
"$ovaldem" band dux.mp4 > dux.csv
"$ovaldem" band "$states" --window 0.005 > dux-particles.csv
python3 - <<'PY'
import csv
movie, particles = list(csv.DictReader(open("dux.csv"))), list(csv.DictReader(open("dux-particles.csv")))
table = list(csv.DictReader(open("dux.mp4.frames.csv")))
assert len(movie) == len(table) == 3 and len(particles) == 3, "not a frame per sheared state"
assert table[2]["WindowStartState"] == "state_00001.bin" and table[2]["WindowEndState"] == "state_00002.bin", table[2]
assert table[0]["RangeLow"] == "0" and table[0]["RangeHigh"] == "1", "dux's range is not 0..1"
measured = 0
for m, p in zip(movie, particles):
    if p["erf_d"] == "": continue
    measured += 1
    assert m["gamma0"] == p["gamma0"], "frame and state windows differ"
    for key in ("centre_d", "w10_90_d", "erf_d"):
        assert abs(float(m[key]) - float(p[key])) <= 1.0, f"frame {m['frame']}: {key} {m[key]} vs particles {p[key]}"
    print(f"dux frame {m['frame']}:", "; ".join(f"{k[:-2]} movie {m[k]} particles {p[k]}" for k in ("centre_d", "fwhm_d", "w10_90_d", "erf_d")))
assert measured == 2, f"{measured} windows with a band, not 2"
PY
"$ovaldem" band "$states" --window 0.005 --from-gamma 0 --to-gamma 0.01 --json > avg.json
"$ovaldem" band dux.mp4 --from-gamma 0 --to-gamma 0.01 --json > avg-movie.json
python3 - <<'PY'
import json
a, m = json.load(open("avg.json")), json.load(open("avg-movie.json"))
assert a["windows"] == 2 and m["windows"] == 2, (a, m)
for key in ("centre_d", "10_90_d", "erf_d"):
    assert abs(a[key] - m[key]) <= 1.0, (key, a[key], m[key])
print("averaged:", a)
PY
if "$ovaldem" band m.mp4 --from-gamma 0 --to-gamma 0.01 2> acc.err; then echo "an accumulated movie was averaged as windows"; exit 1; fi
grep -q 'needs a movie of an incremental field' acc.err

echo "band movie: all checks passed"
