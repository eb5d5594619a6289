#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Install what ovaldem needs (Debian 12, as root), build it, and run it.
#   bash build.sh demo [ARGS...]   build, then run the built-in default case
#   bash build.sh test             build, then run the whole test suite (ctest),
#                                  the viewer's browser test included (installs
#                                  chromium and playwright-core for it)
#   bash build.sh sanitize         build with ASan and UBSan (build-asan) and run
#                                  the suite under them (a report fails its test)
#   bash build.sh fuzz [SECONDS]   build the readers' libFuzzer targets with clang
#                                  (build-fuzz) and run each SECONDS (default 60)
#   bash build.sh docs             build, then the manual (Sphinx) into build/docs/html,
#                                  warnings as errors; its notebook runs on the demo's
#                                  case (OVALDEM_RUN names a finished run, else one is made)
#   bash build.sh bench [ARGS...]  build, then run the solver benchmarks
#   bash build.sh paraview EXPORT_DIR OUT.png [STEM]
#                                  a figure of an exported state drawn by
#                                  ParaView's pvbatch (export/paraview_figure.py)
#   bash build.sh                  build only
# BUILD_DIR (default: build) and JOBS (default: nproc) may be set.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build_dir="${BUILD_DIR:-$here/build}"
jobs="${JOBS:-$(nproc)}"

packages=(build-essential cmake pkg-config libeigen3-dev libcli11-dev libtomlplusplus-dev
          libgtest-dev libbenchmark-dev libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core
          libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libcpp-httplib-dev nlohmann-json3-dev python3
          pybind11-dev python3-dev python3-numpy python3-pytest help2man man-db git ninja-build)
action="${1:-build}"
[ $# -gt 0 ] && shift
# The browser test of `ovaldem view`: Debian's chromium, driven from Node;
# the sweep's Slurm test: a one-node cluster (slurm-wlm, munge) and curl for its study page; the
# exports' readers: VTK's (python3-vtk9) and LAMMPS's; movies made by
# another program for `ovaldem band`: FFmpeg's own command line (ffmpeg); the
# notebook's run in the Python tests: nbclient, ipykernel, matplotlib; pandas for the
# tables as DataFrames; the package's types (mypy, its stubtest), its progress bars
# (tqdm) and its install into a venv (venv, pip, setuptools, wheel).
# The manual's build (docs.manual): Sphinx, its Markdown (MyST) and notebook
# (nbsphinx, with pandoc) readers, the Read the Docs theme.
docs_packages=(python3-sphinx python3-myst-parser python3-nbsphinx python3-sphinx-rtd-theme pandoc python3-ipykernel
               python3-matplotlib)
if [ "$action" = test ]; then
  packages+=(chromium slurm-wlm munge curl python3-vtk9 lammps ffmpeg python3-nbclient python3-nbformat python3-pandas
             python3-mypy python3-tqdm python3-venv python3-pip python3-setuptools python3-wheel "${docs_packages[@]}")
  command -v npm >/dev/null || packages+=(nodejs npm)
fi
[ "$action" = sanitize ] && packages+=(slurm-wlm munge curl python3-vtk9 lammps ffmpeg)
[ "$action" = fuzz ] && packages+=(clang libclang-rt-14-dev)
[ "$action" = docs ] && packages+=("${docs_packages[@]}")
# ParaView's Python (python3-paraview) conflicts with python3-vtk9, which the
# tests read exports with: it is unpacked into the build folder, not installed.
if [ "$action" = paraview ]; then
  packages+=(paraview xvfb xauth)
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
# The browser the tests drive at Debian's current version, as a new machine
# gets it: a machine that kept an older chromium would pass what a new one fails.
# Offline, the one installed is tested, and the line says so.
if [ "$action" = test ] && [ "$(id -u)" -eq 0 ]; then
  { { [ ${#missing[@]} -gt 0 ] || apt-get update -qq; } &&
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --only-upgrade chromium chromium-common >/dev/null; } ||
    echo "build.sh: chromium could not be brought to Debian's current version: testing the one installed" >&2
fi

# A new build folder is made for Ninja (its schedule keeps both cores busy
# to the end); one configured before keeps the generator it was made with.
generator() { [ -f "$1/CMakeCache.txt" ] || echo "-GNinja"; }
# Builds BUILD_DIR [TARGET...] and says how long it took (CI's phases).
build() {
  local dir=$1 t0=$SECONDS
  shift
  cmake --build "$dir" -j "$jobs" ${1:+--target "$@"}
  echo "build.sh: built $(basename "$dir") in $((SECONDS - t0)) s"
}

browser_test=AUTO
if [ "$action" = test ]; then
  browser_test=ON
  browser="$here/tests/browser"
  if [ ! -d "$browser/node_modules/playwright-core" ]; then
    echo "build.sh: installing playwright-core (tests/browser/package-lock.json)"
    (cd "$browser" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  fi
fi

case "$action" in
  sanitize)
    # The suite but what is slow under ASan and adds no code path of its
    # own (the golden demo, a full-size run; long repeats of the tiny case:
    # resume after kill, the long shear split in three, four movies of one command, no silent loss (its claims are RunDirectory.*'s
    # under the sanitizers), the exports' readers, the local and Slurm sweeps, paper --quick; bit-identity over
    # threads and SIMD levels; the longest physics runs; the slow-client
    # test, whose 1 s answers ASan's slowdown would miss, while the viewer's
    # unit tests take its server through ASan; the docs' hundred command
    # lines, which parse as the other tests' do; the two movie round trips of
    # band accuracy at crf 20 and 30, whose encoder, decoder and frame band
    # test_video's cases and cli.band_of_a_movie take through ASan), the browser test
    # (chromium under ASan's slowdown) and the benchmarks. LeakSanitizer's
    # reports of allocations a library keeps on purpose are suppressed by
    # name in tests/sanitizer/lsan.supp; ours are not.
    # A unity build (each target's sources compiled in batches of 8): the
    # same code under the sanitizers in half the time (at 4988cdf on 2
    # cores 251 s, one file at a time 505 s: the header-only CLI11, JSON and
    # httplib are compiled once a batch), and no two files of a target may
    # give one name to two things in their anonymous namespaces. The suite's
    # build keeps one file at a time: it shows a file that lacks an include.
    build_dir="${BUILD_DIR:-$here/build-asan}"
    cmake -S "$here" -B "$build_dir" $(generator "$build_dir") -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" \
          -DCMAKE_UNITY_BUILD=ON -DOVALDEM_SANITIZE=ON -DOVALDEM_BUILD_BENCHMARKS=OFF -DOVALDEM_BROWSER_TEST=OFF >/dev/null
    build "$build_dir"
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    export LSAN_OPTIONS="suppressions=$here/tests/sanitizer/lsan.supp:print_suppressions=0"
    slow='^(cli[.]golden_demo|cli[.]resume_after_kill|cli[.]long_shear_split_in_three|cli[.]movie_is_reproducible|cli[.]no_silent_loss|cli[.]exports_read_by_vtk_and_lammps'
    slow+='|sweep[.]local_executor|sweep[.]slurm_cluster|cli[.]view_slow_clients|cli[.]doc_commands'
    slow+='|cli[.]paper_quick|cli[.]paper_refuses_to_replace_a_paper|PaperQuick[.].*|Simd[.]LevelsGiveTheSameBits|Threads[.]ShearedOvalsAreBitIdentical.*'
    slow+='|Determinism[.]SameInputGivesBitIdenticalState|StressControl[.]ALargerCyclicStressRatioLiquefiesSooner'
    slow+='|Shear[.]StrainGoesIntoTheSpecimen|Shear[.]RoughDepositionGivesALooserSpecimen|Shear[.]TinyStrainIsElastic'
    slow+='|ShearZone[.]ErfProfilesComeBackFromMoviesAtCrf20And30|ActiveBand[.]DriftingWideningErfBandComesBackFromPngsAndMovieOfDux)$'
    cd "$build_dir" && exec ctest --output-on-failure -j "$jobs" --timeout 900 -E "$slow" "$@" ;;
  fuzz)
    seconds="${1:-60}"
    build_dir="${BUILD_DIR:-$here/build-fuzz}"
    # (A unity build too, as the sanitizer's: 97 s one file at a time.)
    CXX=clang++ cmake -S "$here" -B "$build_dir" $(generator "$build_dir") -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
          -DCMAKE_UNITY_BUILD=ON -DOVALDEM_FUZZ=ON \
          -DOVALDEM_BUILD_BENCHMARKS=OFF -DOVALDEM_BROWSER_TEST=OFF >/dev/null
    mapfile -t targets < <(awk '/^fuzz_/ {print $1}' "$here/tests/fuzz/seeds.txt")
    build "$build_dir" "${targets[@]}"
    exec bash "$here/tests/fuzz/run.sh" "$build_dir" "$seconds" "$jobs" "${targets[@]}" ;;
esac

# The test action sets what the suite needs; another action on a configured
# folder keeps its settings (the docs after the tests rebuild nothing).
options=(-DCMAKE_BUILD_TYPE=Release)
if [ "$action" = test ]; then
  options+=(-DOVALDEM_BROWSER_TEST=ON -DOVALDEM_REQUIRE_TEST_DEPS=ON)
elif [ ! -f "$build_dir/CMakeCache.txt" ]; then
  options+=(-DOVALDEM_BROWSER_TEST="$browser_test" -DOVALDEM_REQUIRE_TEST_DEPS=OFF)
fi
cmake -S "$here" -B "$build_dir" $(generator "$build_dir") "${options[@]}" >/dev/null
build "$build_dir"
# `import ovaldem`: build/python on PYTHONPATH, `pip install --no-build-isolation .` into a venv, or
# `cmake --install` (docs/python.md). Nothing is written outside the build folder.
if [ "$action" = build ] && [ -d "$build_dir/python/ovaldem" ]; then
  echo "build.sh: for import ovaldem: export PYTHONPATH=$build_dir/python (or pip install: docs/python.md)" >&2
fi

case "$action" in
  build) ;;
  demo)  exec "$build_dir/bin/ovaldem" demo "$@" ;;
  test)  bash "$here/tests/versions.sh"
         cd "$build_dir" && exec ctest --output-on-failure -j "$jobs" "$@" ;;
  bench) exec "$build_dir/bin/bench_solver" "$@" ;;
  docs)
    run="${OVALDEM_RUN:-$build_dir/docs/demo-run}"
    if [ ! -f "$run/summary.json" ]; then
      echo "build.sh: running the demo's case for the manual's notebook into $run"
      "$build_dir/bin/ovaldem" run "$here/apps/cases/monotonic-oval.toml" --out "$run" --overwrite --quiet
    fi
    rm -rf "$build_dir/docs/html" "$build_dir/docs/doctrees"
    OVALDEM_BIN="$build_dir/bin/ovaldem" OVALDEM_PYTHONPATH="$build_dir/python" OVALDEM_RUN="$run" \
      exec /usr/bin/python3 -m sphinx -W --keep-going -q -b html -d "$build_dir/docs/doctrees" "$here/docs" "$build_dir/docs/html" ;;
  paraview)
    pv="$build_dir/python3-paraview"
    if [ ! -d "$pv/usr/lib/python3/dist-packages/paraview" ]; then
      rm -rf "$pv" && mkdir -p "$pv"
      (cd "$pv" && apt-get download -qq python3-paraview 2>/dev/null && dpkg -x python3-paraview_*.deb . && rm python3-paraview_*.deb)
    fi
    PYTHONPATH="$pv/usr/lib/python3/dist-packages" exec xvfb-run -a pvbatch "$here/export/paraview_figure.py" "$@" ;;
  *) echo "build.sh: unknown action '$action' (use demo, test, docs, sanitize, fuzz, bench, paraview or nothing)" >&2; exit 2 ;;
esac
