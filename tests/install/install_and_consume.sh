#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# cmake --install into a temporary prefix, and a project outside the tree
# that finds it (find_package(ovaldem)), prepares and shears the tiny case
# through the libraries and writes the final state `ovaldem run` writes,
# byte for byte. Also: what the prefix holds, the installed binary runs from
# it, and a solver-only configure looks for none of the renderer's or the
# command line's dependencies. With PYTHON and SITE (the Python package is
# built), the package installed under prefix/SITE imports from there and
# runs the case to the same final state.
#   install_and_consume.sh BUILD_DIR SOURCE_DIR CASE.toml WORKDIR [PYTHON SITE]
set -euo pipefail
build=$1 source=$2 case_file=$3 work=$4 python=${5:-} site=${6:-}
rm -rf "$work" && mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$work/prefix" > install.log
for f in bin/ovaldem lib/libovaldem_solver.a lib/libovaldem_render.a include/ovaldem/solver/world.hpp \
         include/ovaldem/render/figure.hpp lib/cmake/ovaldem/ovaldemConfig.cmake \
         lib/cmake/ovaldem/ovaldemConfigVersion.cmake share/ovaldem/cases/monotonic-oval.toml \
         share/man/man1/ovaldem.1 share/bash-completion/completions/ovaldem; do
  [ -e "prefix/$f" ] || fail "the install has no $f"
done
[ ! -e prefix/include/solver ] || fail "headers installed at include/solver, not under include/ovaldem"
# The public API only: the step's pool, sums, kernels and schedule and the
# movie's encoder are not installed (install.cmake).
for f in solver/thread_pool.hpp solver/pair_sums.hpp solver/pair_forces.hpp solver/step_schedule.hpp \
         solver/leapfrog.hpp render/video_encoder.hpp run/toml_file.hpp; do
  [ ! -e "prefix/include/ovaldem/$f" ] || fail "the install has the internal header $f"
done
# Every installed header, in one file the consumer compiles from the prefix
# alone: an installed header that includes one left out fails here.
(cd prefix/include/ovaldem && find . -name '*.hpp' | sort | sed 's|^\./\(.*\)$|#include "\1"|') > all_headers.cpp
echo "consumer: $(wc -l < all_headers.cpp) installed headers"
prefix/bin/ovaldem --version | grep -q '^commit ' || fail "the installed ovaldem does not run"

# The consumer, configured and built against the prefix only.
cmake -S "$source/tests/install/consumer" -B consumer -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release -DOVALDEM_ALL_HEADERS="$work/all_headers.cpp" > consumer-configure.log || { cat consumer-configure.log; fail "find_package(ovaldem)"; }
cmake --build consumer -j 2 > consumer-build.log || { cat consumer-build.log; fail "the consumer does not build"; }
consumer/shear_case "$case_file" consumer.state
prefix/bin/ovaldem run "$case_file" --out run --quiet > run.log
cmp consumer.state run/final.state || fail "the consumer's final state differs from ovaldem run's"
echo "consumer: final state identical to ovaldem run's ($(stat -c %s consumer.state) bytes)"

# The Python package, from the prefix alone.
if [ -n "$python" ]; then
  for f in __init__.py _ovaldem.pyi py.typed; do
    [ -e "prefix/$site/ovaldem/$f" ] || fail "the install has no $site/ovaldem/$f"
  done
  ls prefix/"$site"/ovaldem/_ovaldem*.so > /dev/null || fail "the install has no $site/ovaldem/_ovaldem*.so"
  PYTHONPATH="$work/prefix/$site" "$python" -c "
import sys, ovaldem
assert ovaldem.__file__.startswith('$work/prefix/'), ovaldem.__file__
ovaldem.run(ovaldem.Case.from_file(sys.argv[1]), 'python-run', quiet=True)" "$case_file" || fail "the installed package"
  cmp python-run/final.state run/final.state || fail "the installed package's final state differs from ovaldem run's"
  echo "python: the package under prefix/$site runs the case to ovaldem run's final state"
fi

# The solver alone: configured without looking up OSMesa, FFmpeg, CLI11 or toml++.
cmake -S "$source" -B solver-only -DOVALDEM_SOLVER_ONLY=ON > solver-only.log || { cat solver-only.log; fail "solver-only configure"; }
! grep -Eq '^(OSMESA|FFMPEG)_FOUND|^CLI11_DIR|^tomlplusplus_DIR' solver-only/CMakeCache.txt ||
  fail "a solver-only configure looked up the renderer's or the command line's dependencies"
grep -q '^Eigen3_DIR' solver-only/CMakeCache.txt || fail "the solver-only configure found no Eigen"
echo "install: ok"
