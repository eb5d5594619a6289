#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One `ovaldem movie` command writes the same bytes every time
# (render/video_encoder.cpp: x264 without its AVX-512 code, which made
# three different files in eight runs of this command on an AVX-512 CPU).
# The tiny case to 4% (nine states) with the stress panel at 400 px (824 x
# 532 frames), made four times into folders of their own: every file equal
# to the first. (A CPU without AVX-512 passed before the fix too.)
#   movie_reproducible.sh OVALDEM CASE.toml WORKDIR
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work"
sed -e 's/^final_strain = .*/final_strain = 0.04/' -e 's/^name = .*/name = "tiny-movie"/' "$case_file" > case.toml
grep -q '^final_strain = 0.04$' case.toml
"$ovaldem" run case.toml --out run --quiet > run.log
states=$(ls run/states | wc -l)
[ "$states" -eq 9 ] || { echo "FAIL: the run wrote $states states, not 9"; exit 1; }
for k in 1 2 3 4; do
  mkdir -p "m$k"
  "$ovaldem" movie run/states -o "m$k/movie.mp4" --width 400 --crf 30 --stress-panel > "m$k.log"
  cmp -s m1/movie.mp4 "m$k/movie.mp4" || { echo "FAIL: movie $k differs from movie 1: $(cmp m1/movie.mp4 "m$k/movie.mp4")"; exit 1; }
done
echo "movie: four runs of one command, one file ($(stat -c %s m1/movie.mp4) bytes)"
