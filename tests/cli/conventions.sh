#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The command line's conventions (issue 30): --version names the build's
# commit and summary.json records it; progress goes to stderr, as plain
# lines when stderr is a file; --quiet silences it; usage errors exit 2
# naming the bad command or flag; the man page shows every command; the
# bash completion lists them and a command's flags; -o/--out and --width
# mean one thing on every command, old spellings kept (issue 47).
#   conventions.sh OVALDEM CASE.toml WORKDIR MAN_PAGE SOURCE_DIR
set -euo pipefail
ovaldem=$1 case_file=$2 work=$3 man_page=$4 source_dir=$5
rm -rf "$work" && mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

# Provenance: the commit git names, in --version and in the summary.
"$ovaldem" --version > version.txt
commit=$(awk '$1 == "commit" { print $2 }' version.txt)
[[ $commit =~ ^[0-9a-f]{12}$ ]] || fail "--version names no commit: $(cat version.txt)"
if want=$(git -C "$source_dir" rev-parse --short=12 HEAD 2>/dev/null); then
  [ "$commit" = "$want" ] || fail "--version says commit $commit, git says $want (built before the last commit? rebuild)"
fi
grep -Eq '^simd (baseline|avx2|avx512)$' version.txt || fail "--version names no SIMD level"
version=$(awk 'NR == 1 { print $2 }' version.txt)

# A run with stderr to a file: progress lines there, none on stdout; the
# summary names the build.
"$ovaldem" run "$case_file" --out run > out.txt 2> err.txt
grep -Eq '^  shear +[0-9.]+%  [0-9]+ s, ETA [0-9]+:[0-9]{2}$' err.txt || fail "no progress lines on stderr: $(cat err.txt)"
grep -Eq '^  (free fall|compression) +[0-9.]+%' err.txt || fail "no preparation progress on stderr"
! grep -q '%' out.txt || fail "progress on stdout"
grep -q 'peak mobilised friction angle' out.txt || fail "the results are not on stdout"
python3 - "$version" "$commit" run/summary.json <<'PY' || fail "summary.json does not name the build"
import json, sys
version, commit, path = sys.argv[1:]
s = json.load(open(path))
assert s["ovaldem_version"] == version, s["ovaldem_version"]
assert s["ovaldem_commit"] == commit, s["ovaldem_commit"]
assert isinstance(s["ovaldem_dirty"], bool)
PY
# A figure's PNG names the build in its Software text chunk.
"$ovaldem" render run/final.state -o figure.png --width 400 > /dev/null
python3 - "$version+$commit" figure.png <<'PY' || fail "the PNG does not name the build"
import struct, sys
want, path = sys.argv[1:]
data = open(path, "rb").read()
k, texts = 8, {}
while k < len(data):
    n, kind = struct.unpack(">I4s", data[k:k + 8])
    if kind in (b"tEXt", b"iTXt"):
        key, _, value = data[k + 8:k + 8 + n].partition(b"\0")
        texts[key.decode()] = value.decode("latin-1")
    k += 12 + n
software = texts.get("Software", "")
assert software.startswith("ovaldem " + want), texts
PY
"$ovaldem" run "$case_file" --out quiet --quiet > /dev/null 2> quiet.txt
[ ! -s quiet.txt ] || fail "--quiet still wrote: $(cat quiet.txt)"

# Usage errors: exit 2, one line naming the culprit.
status=0; "$ovaldem" frob 2> frob.txt || status=$?
[ "$status" = 2 ] || fail "ovaldem frob exited $status"
[ "$(wc -l < frob.txt)" = 1 ] && grep -q "unknown command 'frob'" frob.txt || fail "ovaldem frob said: $(cat frob.txt)"
status=0; "$ovaldem" run "$case_file" --frobnicate 2> flag.txt || status=$?
[ "$status" = 2 ] && grep -q -- '--frobnicate' flag.txt || fail "a bad flag exited $status: $(cat flag.txt)"

# The man page: every command of --help, each with its own section.
commands=$("$ovaldem" --help | sed -n '/^Subcommands:/,/^$/p' | awk 'NR > 1 && NF { print $1 }')
[ "$(echo "$commands" | wc -l)" -ge 10 ] || fail "--help lists too few commands: $commands"
MANWIDTH=200 man -l "$man_page" 2>/dev/null | col -b > man.txt
grep -q '^EXIT\|Exit status' man.txt || fail "the man page has no exit status"
for c in $commands; do
  grep -q "^ *ovaldem $c\$" man.txt || fail "the man page has no section for $c"
done

# The completion: the commands after `ovaldem `, a command's flags after `ovaldem run --`.
source <("$ovaldem" completion)
complete_words() { COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); COMPREPLY=(); _ovaldem; echo "${COMPREPLY[*]}"; }
got=" $(complete_words ovaldem '') "
for c in $commands; do [[ $got == *" $c "* ]] || fail "completion lacks $c: $got"; done
got=" $(complete_words ovaldem run x.toml --re) "
[[ $got == *" --resume "* ]] || fail "completion of run --re: $got"
got=" $(complete_words ovaldem render s.state --co) "
[[ $got == *" --color-by "* && $got == *" --colormap "* && $got != *" --resume "* ]] || fail "completion of render --co: $got"
got=" $(complete_words ovaldem run x.toml --ov) "
[[ $got == *" --overwrite "* ]] || fail "completion of run --ov: $got"

# One meaning per option: -o/--out a file for a command that writes one, a
# folder for one that writes a folder, on every command; --width for every
# figure or movie (--movie-width still taken); sweep --status --json.
"$ovaldem" run "$case_file" -o short-o --quiet --frames frames-w --width 320 > /dev/null
[ -s short-o/summary.json ] || fail "run -o DIR wrote no run there"
"$ovaldem" shear "$case_file" --from short-o/specimen.state -o short-shear --quiet --frames frames-mw --movie-width 288 > /dev/null
[ -s short-shear/summary.json ] || fail "shear -o DIR wrote no run there"
"$ovaldem" export short-o/final.state --format csv --out export-long > /dev/null
ls export-long/*.csv > /dev/null 2>&1 || fail "export --out DIR wrote nothing there"
python3 - frames-w 320 frames-mw 288 <<'PY' || fail "--width and --movie-width did not set the frames' width"
import pathlib, struct, sys
for folder, want in zip(sys.argv[1::2], sys.argv[2::2]):
    first = sorted(pathlib.Path(folder).glob("frame_*.png"))[0]
    width = struct.unpack(">I", first.read_bytes()[16:20])[0]
    assert width == int(want), (folder, width, want)
PY
study="$source_dir/tests/studies/tiny.toml"
"$ovaldem" sweep "$study" -o study --status --json > status.json
python3 - status.json <<'PY' || fail "sweep --status --json is not the study's state as JSON: $(head -c 300 status.json)"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["study"] == "tiny" and len(s["points"]) == 4, s
assert s["counts"] == {"done": 0, "running": 0, "failed": 0, "pending": 4}, s["counts"]
assert all(p["state"] == "pending" for p in s["points"])
PY
cmp <(python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))["points"]))' status.json) \
    <(python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))["points"]))' study/manifest.json) ||
  fail "sweep --status --json and manifest.json differ"
status=0; "$ovaldem" sweep "$study" -o study --json 2> json-alone.txt || status=$?
[ "$status" = 2 ] && grep -q -- '--json requires --status' json-alone.txt || fail "--json without --status: $(cat json-alone.txt)"
echo "conventions: ok (commit $commit, $(echo "$commands" | wc -l) commands)"
