#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every C++ source as clang-format-14 writes it with .clang-format (the
# project's style, 120 columns): lists the files that differ and fails.
# `bash .ci/check_format.sh --fix` rewrites them.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
command -v clang-format-14 >/dev/null ||
  { apt-get update -qq && apt-get install -y -qq --no-install-recommends clang-format-14 >/dev/null; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
if [ "${1:-}" = --fix ]; then
  clang-format-14 -i "${files[@]}"
  exit 0
fi
if ! out=$(clang-format-14 --dry-run --Werror "${files[@]}" 2>&1); then
  echo "check_format: not as .clang-format writes it (bash .ci/check_format.sh --fix):"
  grep -o '^[^:]*:[0-9]*:[0-9]*: error' <<< "$out" | cut -d: -f1 | sort -u | sed 's/^/  /'
  exit 1
fi
echo "check_format: ${#files[@]} files as .clang-format writes them"
