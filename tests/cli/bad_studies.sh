#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Bad study files are refused before anything runs, naming the file, the
# line and the key (issue 15).
#   bad_studies.sh OVALDEM CASE.toml WORKDIR
set -uo pipefail
ovaldem=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
cp "$case_file" base.toml
failures=0
# expect NAME 'REGEX' < study text: the sweep fails with REGEX on stderr and writes nothing.
expect() {
  local name=$1 regex=$2
  cat > "$name.toml"
  if "$ovaldem" sweep "$name.toml" --out "out-$name" 2> "$name.err" > /dev/null; then
    echo "FAIL $name: accepted"; failures=$((failures + 1)); return
  fi
  if ! grep -qE "$regex" "$name.err"; then
    echo "FAIL $name: message '$(cat "$name.err")' does not match '$regex'"; failures=$((failures + 1)); return
  fi
  [ "$(wc -l < "$name.err")" -eq 1 ] || { echo "FAIL $name: not one line"; failures=$((failures + 1)); }
  [ ! -e "out-$name" ] || { echo "FAIL $name: wrote out-$name"; failures=$((failures + 1)); }
  echo "ok   $name: $(cat "$name.err")"
}
expect unknown-key '^ovaldem: error: unknown-key\.toml:5: elements\.flatnes: unknown key' <<'T'
name = "s"
base = "base.toml"
[axes]
seed = [1, 2]
"elements.flatnes" = [0.5]
T
expect empty-axis '^ovaldem: error: empty-axis\.toml:4: seed: empty' <<'T'
name = "s"
base = "base.toml"
[axes]
seed = []
T
expect out-of-range '^ovaldem: error: out-of-range\.toml:5: elements\.flatness: = 1\.5 is out of range' <<'T'
name = "s"
base = "base.toml"
[axes]
elements.flatness = [0.5,
  1.5]
T
expect no-base '^ovaldem: error: no-base\.toml:2: base: no case file .*nothing\.toml' <<'T'
name = "s"
base = "nothing.toml"
[axes]
seed = [1]
T
expect bad-set '^ovaldem: error: bad-set\.toml:4: shear\.loading: must be "monotonic", "cyclic" or "cyclic-stress"' <<'T'
name = "s"
base = "monotonic-oval"
[set]
"shear.loading" = "sideways"
[axes]
seed = [1]
T
expect zip-lengths '^ovaldem: error: zip-lengths\.toml:6: seed: has 1 values and elements\.flatness 2' <<'T'
name = "s"
base = "base.toml"
combine = "zip"
[axes]
"elements.flatness" = [0.5, 0.7]
seed = [1]
T
expect unknown-study-key '^ovaldem: error: unknown-study-key\.toml:3: axis: unknown key' <<'T'
name = "s"
base = "base.toml"
axis = 1
[axes]
seed = [1]
T
[ $failures -eq 0 ] && echo "bad studies: all refused" || exit 1
