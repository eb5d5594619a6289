#!/usr/bin/env bash
# Install what ovaldem needs (Debian 12, as root), build it, and run it.
#   bash build.sh demo [ARGS...]   build, then run the built-in default case
#   bash build.sh test             build, then run the whole test suite (ctest),
#                                  the viewer's browser test included (installs
#                                  chromium and playwright-core for it)
#   bash build.sh bench [ARGS...]  build, then run the solver benchmarks
#   bash build.sh                  build only
# BUILD_DIR (default: build) and JOBS (default: nproc) may be set.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build_dir="${BUILD_DIR:-$here/build}"
jobs="${JOBS:-$(nproc)}"

packages=(build-essential cmake pkg-config libeigen3-dev libcli11-dev libtomlplusplus-dev
          libgtest-dev libbenchmark-dev libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core
          libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libcpp-httplib-dev python3)
action="${1:-build}"
[ $# -gt 0 ] && shift
# The browser test of `ovaldem view`: Debian's chromium, driven from Node;
# the sweep's Slurm test: a one-node cluster (slurm-wlm, munge); the
# exports' readers: VTK's (python3-vtk9) and LAMMPS's.
if [ "$action" = test ]; then
  packages+=(chromium slurm-wlm munge python3-vtk9 lammps)
  command -v npm >/dev/null || packages+=(nodejs npm)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "build.sh: missing Debian packages: ${missing[*]} (run as root, or apt-get install them)" >&2
    exit 1
  fi
  echo "build.sh: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

browser_test=AUTO
if [ "$action" = test ]; then
  browser_test=ON
  browser="$here/tests/browser"
  if [ ! -d "$browser/node_modules/playwright-core" ]; then
    echo "build.sh: installing playwright-core (tests/browser/package-lock.json)"
    (cd "$browser" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  fi
fi

cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DOVALDEM_BROWSER_TEST="$browser_test" >/dev/null
cmake --build "$build_dir" -j "$jobs" -- --no-print-directory

case "$action" in
  build) ;;
  demo)  exec "$build_dir/bin/ovaldem" demo "$@" ;;
  test)  cd "$build_dir" && exec ctest --output-on-failure -j "$jobs" "$@" ;;
  bench) exec "$build_dir/bin/bench_solver" "$@" ;;
  *) echo "build.sh: unknown action '$action' (use demo, test, bench or nothing)" >&2; exit 2 ;;
esac
