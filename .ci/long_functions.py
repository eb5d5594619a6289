#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Functions longer than a limit (default 100 lines) in C++ sources.

    python3 .ci/long_functions.py [--limit N] DIR...

A function is a brace block opened at namespace or class scope after a
closing parenthesis (a definition, a constructor with its initialisers, an
operator); its length runs from the line of its name to its closing brace.
Lambdas count towards the function that holds them. Prints one line per
function over the limit and exits 1 if there is any.
"""
import argparse
import pathlib
import re
import sys


def strip(text):
    """Comments, string and character literals blanked, newlines kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        elif c == "#" and (i == 0 or text[text.rfind("\n", 0, i) + 1:i].strip() == ""):
            j = i
            while True:  # a directive, with its continuation lines
                j = text.find("\n", j)
                if j < 0 or text[j - 1] != "\\":
                    break
                j += 1
            j = n if j < 0 else j
            out.append("\n" * text.count("\n", i, j))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    text = strip(path.read_text(errors="replace"))
    stack = []  # (kind, start line, name)
    head_start, head = None, ""
    line = 1
    for c in text:
        if c == "\n":
            line += 1
        if c == "{" and head.count("(") > head.count(")"):  # a default argument's braces
            stack.append(("inline", line, ""))
            head += c
        elif c == "{":
            inside = any(k == "function" for k, _, _ in stack)
            h = head.strip()
            kind = "block"
            if not inside:
                if re.search(r"\b(namespace|extern\s*\"\")\b", h) or re.match(r"extern", h):
                    kind = "namespace"
                elif re.search(r"\b(class|struct|union|enum)\b[^()]*$", h):
                    kind = "class"
                elif ")" in h and not re.search(r"=\s*$", h) and not re.match(r"^(if|for|while|switch)\b", h):
                    kind = "function"
            name = ""
            if kind == "function":
                m = re.search(r"(operator\s*[^\s(]+|[~\w:]+)\s*\(", h)
                name = m.group(1) if m else h[:40]
            stack.append((kind, head_start or line, name))
            head, head_start = "", None
        elif c == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "inline":
                    head += c
                    continue
                if kind == "function":
                    yield name, start, line
            head, head_start = "", None
        elif c == ";":
            head, head_start = "", None
        else:
            if not c.isspace() and head_start is None:
                head_start = line
            head += c
            # A label or access specifier ends a head too ("public:").
            if re.search(r"\b(public|private|protected)\s*:$", head):
                head, head_start = "", None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--limit", type=int, default=100)
    parser.add_argument("dirs", nargs="+")
    args = parser.parse_args()
    long, count = [], 0
    for d in args.dirs:
        for path in sorted(pathlib.Path(d).rglob("*")):
            if path.suffix not in (".cpp", ".hpp", ".h", ".cc"):
                continue
            for name, start, end in functions(path):
                count += 1
                if end - start + 1 > args.limit:
                    long.append((end - start + 1, f"{path}:{start}: {name} ({end - start + 1} lines)"))
    for _, text in sorted(long, reverse=True):
        print(text)
    print(f"long_functions: {count} functions, {len(long)} over {args.limit} lines")
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
