#!/bin/bash
# SPDX-License-Identifier: MIT
# The man page, ovaldem.1, made by help2man from the --help texts: the top
# level's (commands, global options, exit status) and each command's, so
# that it says what the binary it was made from parses. Run by the build
# (apps/CMakeLists.txt) where help2man is installed.
#   man_page.sh OVALDEM OUT
set -euo pipefail
ovaldem=$1
out=$2
include=$(mktemp)
trap 'rm -f "$include"' EXIT
# A --help text as roff: verbatim, with backslashes and leading dots escaped.
as_roff() { sed -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\&'/"; }
{
  echo "[COMMANDS]"
  for command in $("$ovaldem" --help | sed -n '/^Subcommands:/,/^$/p' | awk 'NR > 1 && NF { print $1 }'); do
    echo ".SS \"ovaldem $command\""
    echo ".nf"
    # Without the path it was called by, and without the top level's footer (above).
    "$ovaldem" "$command" --help | sed -e "s|$ovaldem|ovaldem|" -e '/^Exit status:/,$d' | as_roff
    echo ".fi"
  done
  echo "[SEE ALSO]"
  echo "The manual in docs/ of the source tree (bash build.sh docs builds it), and its README. \\fBovaldem completion\\fR prints the bash completion script."
} >"$include"
help2man --no-info --no-discard-stderr --section=1 --include="$include" \
  --version-string="$("$ovaldem" --version | awk 'NR == 1 { print $2 }')" \
  --name="2D distinct element analysis of sand with circular and oval elements" \
  --output="$out.tmp" "$ovaldem"
mv "$out.tmp" "$out"
