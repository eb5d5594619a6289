#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `pip install --no-build-isolation .` from the checkout into a fresh venv
# (Debian's python3 with its site packages, for numpy): the venv imports
# the package from its own site directory, runs the tiny case to the final
# state `ovaldem run` writes, has the stubs, and pip wrote no path file
# outside the venv. CMake builds in BUILD_DIR (OVALDEM_BUILD_DIR), so only
# what changed is rebuilt.
#   pip_install.sh PYTHON SOURCE_DIR BUILD_DIR OVALDEM CASE.toml WORKDIR
set -euo pipefail
python=$1 source=$2 build=$3 ovaldem=$4 case_file=$5 work=$6
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"

"$python" -m venv --system-site-packages venv
OVALDEM_BUILD_DIR="$build" venv/bin/pip install --quiet --no-build-isolation --no-index "$source" > pip.log 2>&1 ||
  { cat pip.log; fail "pip install"; }
site=$(venv/bin/python -c 'import sysconfig; print(sysconfig.get_path("purelib"))')
[[ $site == "$work"/venv/* ]] || fail "the venv's site directory is $site"
for f in __init__.py _ovaldem.pyi py.typed; do [ -e "$site/ovaldem/$f" ] || fail "the venv has no ovaldem/$f"; done
env -u PYTHONPATH venv/bin/python -c "
import sys, ovaldem
assert ovaldem.__file__.startswith(sys.argv[2]), ovaldem.__file__
ovaldem.run(ovaldem.Case.from_file(sys.argv[1]), 'venv-run', quiet=True)" "$case_file" "$site" || fail "import ovaldem in the venv"
"$ovaldem" --quiet run "$case_file" --out cli-run > /dev/null
cmp venv-run/final.state cli-run/final.state || fail "the venv's final state differs from ovaldem run's"
# No side door: nothing outside the venv names the package.
for dir in $("$python" -c 'import site; print(" ".join(site.getsitepackages()))'); do
  [ ! -e "$dir/ovaldem.pth" ] || fail "$dir/ovaldem.pth exists"
  [ ! -e "$dir/ovaldem" ] || fail "$dir/ovaldem exists outside the venv"
done
echo "pip install: the venv imports ovaldem from $site and runs the case to ovaldem run's final state"
