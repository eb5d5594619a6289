# SPDX-License-Identifier: MIT
"""Every `ovaldem ...` command line of the README and docs/*.md parses.

Each command line in a code block or a code span (`ovaldem ...`, also as
build/bin/ovaldem) is given to `ovaldem --parse-only`, which checks it
against the real option tables and runs nothing (the checks that named
files exist are off there: a line reads what an earlier one writes). A
renamed or removed option, a misspelt command or a bad value fails here.
Placeholders stand for what the reader chooses: CAPITALS (N, DIR, OUT.png)
and <angle brackets> become one plausible word, "2"; "[...]" spans (the
optional part of a synopsis) and "..." are dropped. The docs' examples of
a usage error (EXPECTED_ERRORS) must fail, with that error.

    python3 doc_commands.py OVALDEM SOURCE_DIR
"""
import pathlib
import re
import shlex
import subprocess
import sys

FENCE = re.compile(r"^\s*(```|~~~)")
SPAN = re.compile(r"`([^`]+)`")
START = re.compile(r"(?:^|[\s(;|&])(?:\./)?(?:build/bin/)?ovaldem\s")
PLACEHOLDER = re.compile(r"^(?:[A-Z][A-Z0-9_]*(?:[.][a-z0-9]+)?|<[^>]+>)$")
EXPECTED_ERRORS = {"ovaldem frob": "unknown command 'frob'"}
PAIR = re.compile(r"^[A-Z],[A-Z]$")  # --centre X,Y
# What a code span in prose may leave out: it names a command and its
# options ("`ovaldem run --resume` goes on"), not a whole command line.
PARTIAL = re.compile(r" is required \(see --help\)$| required \w+ missing \(see --help\)$")


def command_lines(path):
    """(line number, text, whether it is a whole line) of each command line:
    a code block's lines are whole lines, a code span in prose may be part of one."""
    fenced, buffer = False, ""
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        texts = [line] if fenced else SPAN.findall(line)
        for text in texts:
            whole = fenced
            if fenced and text.rstrip().endswith("\\"):
                buffer += text.rstrip()[:-1] + " "
                continue
            text, buffer = buffer + text, ""
            for part in re.split(r"&&|\|\||;|\|", text.split(" #")[0]):
                if START.search(" " + part):
                    yield number, part.strip(), whole


def argv_of(text):
    """The arguments after `ovaldem`, placeholders filled; None where the
    text only names ovaldem (`import ovaldem`, "ovaldem is ...")."""
    text = re.sub(r"\[[^\[\]]*\]", " ", text)  # optional parts of a synopsis
    text = re.sub(r"\s[<>]{1,2}\s?\S+", " ", text)  # redirections
    text = text.replace("...", " ")
    words = shlex.split(text)
    at = [k for k, w in enumerate(words) if w == "ovaldem" or w.endswith("/ovaldem")]
    # The command: first on its line, or after VAR=value assignments.
    if not at or not all("=" in w for w in words[:at[0]]):
        return None
    words = words[at[0] + 1:]
    return ["2,2" if PAIR.match(w) else "2" if PLACEHOLDER.match(w) else w for w in words]


def unknown_options(ovaldem, argv, helps):
    """The options of a partial line that its command's --help does not list."""
    command = argv[0]
    if command not in helps:
        out = subprocess.run([ovaldem, command, "--help"], capture_output=True, text=True).stdout
        helps[command] = set(re.findall(r"(?<![\w-])(--?[A-Za-z][\w-]*)", out))
    return [w.split("=")[0] for w in argv[1:] if w.startswith("-") and w.split("=")[0] not in helps[command]]


def main():
    ovaldem, root = sys.argv[1], pathlib.Path(sys.argv[2])
    pages = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    checked, failed, helps = 0, [], {}
    for page in pages:
        for number, text, whole in command_lines(page):
            try:
                argv = argv_of(text)
            except ValueError as e:  # an unclosed quote
                failed.append(f"{page.relative_to(root)}:{number}: `{text}`: {e}")
                continue
            if not argv:
                continue
            done = subprocess.run([ovaldem, "--parse-only", *argv], capture_output=True, text=True)
            checked += 1
            if text in EXPECTED_ERRORS:
                if done.returncode != 2 or EXPECTED_ERRORS[text] not in done.stderr:
                    failed.append(f"{page.relative_to(root)}:{number}: `{text}` should fail with "
                                  f"{EXPECTED_ERRORS[text]!r}: {done.returncode} {done.stderr.strip()}")
                continue
            if done.returncode != 0 and not whole and PARTIAL.search(done.stderr.strip()):
                unknown = unknown_options(ovaldem, argv, helps)
                if unknown:
                    failed.append(f"{page.relative_to(root)}:{number}: `{text}`: no option {', '.join(unknown)}")
                continue
            if done.returncode != 0:
                failed.append(f"{page.relative_to(root)}:{number}: `{text}`: {done.stderr.strip()}")
    for f in failed:
        print(f)
    print(f"{checked} command lines in {len(pages)} pages, {len(failed)} that do not parse")
    if checked < 50:
        sys.exit(f"only {checked} command lines found: the extraction is broken")
    if failed:
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
