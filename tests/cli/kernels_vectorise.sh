#!/bin/bash
# SPDX-License-Identifier: MIT
# Every SIMD kernel of the solver (OVALDEM_SIMD_KERNEL, solver/simd.hpp) has
# AVX2 and AVX-512 clones, name_v3 and name_v4, that use vector registers.
# GCC falls back to scalar code without a word when a loop stops
# vectorising (a bool from a ?: with a bool operand did it to the ellipse
# pass: 2x slower, every test still passing), so the clones are read back
# from the library: a clone with no ymm or zmm register is a loop that no
# longer vectorises. Usage: kernels_vectorise.sh LIBRARY SOLVER_SOURCE_DIR
set -euo pipefail
lib=$1 src=$2
expected=$(grep -ho 'OVALDEM_SIMD_KERNEL([^,]*, *[a-z_0-9]*' "$src"/*.cpp | sed 's/.*, *//' | sort -u)
[ -n "$expected" ] || { echo "no OVALDEM_SIMD_KERNEL in $src"; exit 1; }
counts=$(objdump -d --no-show-raw-insn -C "$lib" | awk '
  /^[0-9a-f]+ <.*>:$/ {
    name = $0; gsub(/\(anonymous namespace\)/, "anon", name); sub(/^[0-9a-f]+ </, "", name)
    sub(/[(>].*/, "", name); sub(/.*::/, "", name); cur = name; seen[cur] = 1; next }
  /[yz]mm/ { vec[cur]++ }
  END { for (k in seen) if (k ~ /_v[34]$/) print k, vec[k] + 0 }')
failed=0
for kernel in $expected; do
  for level in v3 v4; do
    n=$(awk -v k="${kernel}_$level" '$1 == k { print $2 }' <<< "$counts")
    if [ -z "$n" ]; then echo "FAIL: ${kernel}_$level is not in $lib"; failed=1
    elif [ "$n" -eq 0 ]; then echo "FAIL: ${kernel}_$level uses no vector register: its loop no longer vectorises"; failed=1
    else echo "ok: ${kernel}_$level ($n vector-register instructions)"; fi
  done
done
exit $failed
