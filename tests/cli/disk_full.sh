#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Outputs under failure (issue 18): a file-size limit (ulimit -f, as a full
# disk would: the write fails, here with EFBIG) stops the run with one line
# naming the file and leaves nothing incomplete under a final name; the run
# then resumes from its newest complete state; an output that cannot be
# written is refused before any work.
#   disk_full.sh OVALDEM CASE.toml WORKDIR
# (A small tmpfs would need mount privileges CI may lack; the size limit
# reaches the same write paths.)
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work"

# limited NAME KBYTES ARGS...: the run under the limit must fail with one
# line on stderr naming EXPECTED (the last argument).
limited() {
  local name=$1 kb=$2; shift 2
  local expected=${*: -1}
  local args=("${@:1:$#-1}")
  local rc=0
  # --quiet: the progress lines would stand beside the one error line.
  (ulimit -f "$kb"; exec "$ovaldem" --quiet run "$case_file" --out "$name" "${args[@]}") > "$name.out" 2> "$name.err" || rc=$?
  [ "$rc" -eq 1 ] || { echo "$name: exit status $rc, not 1"; cat "$name.err"; exit 1; }
  [ "$(wc -l < "$name.err")" -eq 1 ] || { echo "$name: not one line:"; cat "$name.err"; exit 1; }
  grep -q "^ovaldem: error: cannot write $expected: File too large$" "$name.err" ||
    { echo "$name: the error does not name $expected:"; cat "$name.err"; exit 1; }
  for final in summary.json series.csv final.state; do
    [ ! -e "$name/$final" ] || { echo "$name: an incomplete run left $final"; exit 1; }
  done
  # Every state under a final name is complete (checksummed: a cut one is refused).
  if [ -d "$name/states" ]; then "$ovaldem" export "$name/states" --format csv -o "$name-check" > /dev/null; fi
  echo "$name: $(cat "$name.err")"
}

# The specimen's state (about 54 kB) under a 20 kB limit.
limited specimen 20 "specimen/specimen.state"
[ ! -e specimen/specimen.state ] && [ ! -e specimen/specimen.state.part ] || { echo "specimen: a partial state is left"; exit 1; }
# The movie under 150 kB: the fragmented .part stays (playable up to its
# last fragment), no file has the movie's name.
limited movie 150 --movie movie/m.mp4 "movie/m.mp4.part"
[ ! -e movie/m.mp4 ] && [ -s movie/m.mp4.part ] || { echo "movie: the movie's name exists, or no .part"; exit 1; }
# The frames: a PNG of 1280 px is larger than 100 kB.
limited frames 100 --frames frames/png "frames/png/frame_00000.png"
[ -z "$(ls frames/png)" ] || { echo "frames: files left: $(ls frames/png)"; exit 1; }

# Resumed without the limit, the movie run completes.
"$ovaldem" run "$case_file" --out movie --movie movie/m.mp4 --resume > resume.log
grep -q 'resum' resume.log && [ -s movie/summary.json ] && [ -s movie/m.mp4 ] && [ ! -e movie/m.mp4.part ] ||
  { echo "the limited run did not resume to completion"; cat resume.log; exit 1; }

# Unusable outputs are refused before the preparation (no 'specimen:' line).
touch a-file
for arg in "--out early --movie a-file/m.mp4" "--out early --frames a-file/png" "--out early --export a-file/vtk" \
           "--out a-file/run"; do
  rc=0
  # shellcheck disable=SC2086
  "$ovaldem" run "$case_file" $arg > early.out 2> early.err || rc=$?
  [ "$rc" -eq 1 ] && grep -q "a-file.*Not a directory" early.err && ! grep -q specimen early.out ||
    { echo "$arg: not refused before the run"; cat early.out early.err; exit 1; }
done
echo "disk full: all checks passed"
