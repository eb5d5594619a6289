#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The include rules of docs/ARCHITECTURE.md, checked.

    python3 .ci/check_layers.py

Each folder is a layer and may include its own headers and those of the
layers it stands on, never one above or beside it; no header includes
itself through others. Prints every breach and exits 1 if there is any.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
# What each layer may include (beside itself).
MAY_USE = {
    "solver": set(),
    "analysis": {"solver"},
    "render": {"solver", "analysis"},
    "export": {"solver"},
    "run": {"solver", "analysis", "render", "export"},
    "apps/view": {"solver", "analysis", "render", "export", "run"},
    "apps/options": {"solver", "analysis", "render", "export", "run"},
    "apps/cli": {"solver", "analysis", "render", "export", "run", "apps/options", "apps/view"},
    "apps/python": {"solver", "analysis", "render", "export", "run", "apps/options"},
    "apps": {"solver", "analysis", "render", "export", "run", "apps/options", "apps/view", "apps/cli"},  # main.cpp
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def layer_of(path):
    """The layer a repository path ("run/x.hpp", "apps/cli/y.cpp") lies in."""
    parts = pathlib.PurePosixPath(path).parts
    if parts[0] == "apps" and len(parts) > 2:
        return "apps/" + parts[1]
    return parts[0]


def main():
    breaches = []
    graph = {}
    for layer in MAY_USE:
        for path in sorted((ROOT / layer).glob("*")):
            if path.suffix not in (".cpp", ".hpp") or not path.is_file():
                continue
            rel = path.relative_to(ROOT).as_posix()
            graph[rel] = []
            for inc in INCLUDE.findall(path.read_text(errors="replace")):
                if not (ROOT / inc).exists():
                    continue  # generated (build folder) or a system header in quotes
                graph[rel].append(inc)
                used = layer_of(inc)
                if used != layer and used not in MAY_USE[layer]:
                    breaches.append(f"{rel}: includes {inc} ({used} is not below {layer})")
    # Cycles among headers: a depth-first search for a back edge.
    state = {}

    def visit(node, stack):
        state[node] = 1
        for nxt in graph.get(node, []):
            if state.get(nxt) == 1:
                breaches.append("circular includes: " + " -> ".join(stack[stack.index(nxt):] + [nxt]))
            elif nxt not in state:
                visit(nxt, stack + [nxt])
        state[node] = 2

    for node in graph:
        if node not in state:
            visit(node, [node])
    for b in breaches:
        print(b)
    print(f"check_layers: {len(graph)} files, {len(breaches)} breaches")
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
