#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The suite against deliberate breaks (issue 47): each patch of breaks.txt
# applied alone to a scratch copy of the work tree, what it touches rebuilt,
# and the tests it names run; a break whose tests all pass is one the suite
# cannot see. The same tests are run first on the unbroken copy, where they
# must pass. Not part of CI (it rebuilds for each break): run it by hand.
#   bash tests/mutations/run.sh [SCRATCH_DIR]   (default /tmp/ovaldem-mutations)
# Exit status 0 when every break is caught.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
scratch="${1:-/tmp/ovaldem-mutations}"
src="$scratch/src" build="$scratch/build"
jobs="$(nproc)"

mkdir -p "$scratch"
rm -rf "$src"
mkdir -p "$src"
# The work tree as it is (tracked and new files, no build outputs).
(cd "$repo" && git ls-files -co --exclude-standard -z | tar --null -T - -cf -) | tar -xf - -C "$src"
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DOVALDEM_REQUIRE_TEST_DEPS=ON -DOVALDEM_BROWSER_TEST=OFF \
      -DOVALDEM_BUILD_BENCHMARKS=OFF > "$scratch/configure.log"

breaks=()
while read -r patch targets tests; do
  [[ -z "$patch" || "$patch" == \#* ]] || breaks+=("$patch $targets $tests")
done < "$here/breaks.txt"

# Builds the comma-separated targets; runs the tests; their exit status.
build_and_test() {
  local targets=$1 tests=$2 log=$3
  cmake --build "$build" -j "$jobs" --target ${targets//,/ } > "$log" 2>&1 || { echo "    build failed: $log"; return 2; }
  (cd "$build" && ctest -j "$jobs" -R "$tests" --timeout 600 --output-on-failure >> "$log" 2>&1)
}

missed=0
for entry in "${breaks[@]}"; do
  read -r patch targets tests <<< "$entry"
  name="${patch%.patch}"
  if ! build_and_test "$targets" "$tests" "$scratch/$name.clean.log"; then
    echo "unbroken: $tests fail without the break ($scratch/$name.clean.log)"
    missed=$((missed + 1))
    continue
  fi
  (cd "$src" && patch -p1 -s < "$here/$patch")
  status=0
  build_and_test "$targets" "$tests" "$scratch/$name.log" || status=$?
  (cd "$src" && patch -R -p1 -s < "$here/$patch")
  if [ "$status" -eq 0 ]; then
    echo "NOT CAUGHT  $name: $tests all pass"
    missed=$((missed + 1))
  elif [ "$status" -eq 2 ]; then
    missed=$((missed + 1))
  else
    failing=$(grep -E '^\s+[0-9]+ - ' "$scratch/$name.log" | sed -E 's/^\s+[0-9]+ - //; s/ \(.*//' | paste -sd ' ' -)
    echo "caught      $name: $(grep -Eo '[0-9]+ tests failed out of [0-9]+' "$scratch/$name.log"): $failing"
  fi
done
# Leave the scratch build as the unbroken tree.
cmake --build "$build" -j "$jobs" > /dev/null 2>&1 || true
echo "mutations: $(( ${#breaks[@]} - missed )) of ${#breaks[@]} breaks caught"
[ "$missed" -eq 0 ]
