#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The versions of the Debian packages the tests drive (the browser, LAMMPS,
# Slurm, FFmpeg, VTK, the compilers), one line each. `bash build.sh test`
# prints them before the suite (and so CI, first of its output after the
# installs), so that a failure names what changed.
for p in chromium lammps slurm-wlm munge ffmpeg libavcodec59 python3-vtk9 nodejs g++ clang libosmesa6 python3; do
  v="$(dpkg-query -W -f='${Version}' "$p" 2>/dev/null || true)"
  printf 'versions: %-14s %s\n' "$p" "${v:-not installed}"
done
