#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A command-line test that checks both the exit status and the output (a
# ctest PASS_REGULAR_EXPRESSION alone would ignore the status).
#   expect.sh [--fresh DIR] STATUS REGEX COMMAND...
# --fresh removes DIR first, so that a test never passes on an earlier run's
# files. REGEX is an extended regular expression over stdout and stderr
# together, newlines included ('.' matches them).
set -uo pipefail
if [ "${1:-}" = --fresh ]; then rm -rf "$2"; shift 2; fi
want=$1 pattern=$2
shift 2
output=$("$@" 2>&1)
status=$?
printf '%s\n' "$output"
[ "$status" -eq "$want" ] || { echo "expect.sh: exit status $status, expected $want"; exit 1; }
printf '%s' "$output" | grep -Ezq -- "$pattern" || { echo "expect.sh: the output does not match: $pattern"; exit 1; }
