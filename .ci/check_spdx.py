"""Every source file of ovaldem's own names its licence in an SPDX line.

C++, JavaScript: `// SPDX-License-Identifier: MIT` first; shell, Python,
CMake: `# SPDX-License-Identifier: MIT` first or after the #! line; HTML:
`<!-- SPDX-License-Identifier: MIT -->` after the doctype. Data (tests/data,
the fuzz corpora), the case and study files and the docs are not sources.

    python3 .ci/check_spdx.py [--add]   (--add writes the line where it is missing)
"""
import pathlib
import subprocess
import sys

LINE = "SPDX-License-Identifier: MIT"
COMMENT = {".cpp": "// ", ".hpp": "// ", ".mjs": "// ", ".py": "# ", ".sh": "# ", ".cmake": "# ", ".txt": "# "}


def comment_of(path):
    name = path.name
    if name.endswith(".in"):
        return comment_of(path.with_name(name[:-3]))
    if name == "CMakeLists.txt":
        return "# "
    if name in ("run", "build.sh"):
        return "# "
    if path.suffix == ".html":
        return "<!-- "
    return COMMENT.get(path.suffix) if path.suffix != ".txt" else None


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    files = subprocess.run(["git", "ls-files"], cwd=root, capture_output=True, text=True, check=True).stdout.split()
    add = "--add" in sys.argv[1:]
    missing = []
    for name in files:
        if name.startswith(("tests/data/", "tests/fuzz/corpus", "tests/fuzz/regressions", "docs/")):
            continue
        path = root / name
        prefix = comment_of(path)
        if prefix is None:
            continue
        text = path.read_text(encoding="utf-8")
        lines = text.splitlines(keepends=True)
        if any(LINE in l for l in lines[:3]):
            continue
        missing.append(name)
        if add:
            line = prefix + LINE + (" -->" if prefix == "<!-- " else "") + "\n"
            at = 1 if lines and (lines[0].startswith("#!") or lines[0].lower().startswith("<!doctype")) else 0
            path.write_text("".join(lines[:at] + [line] + lines[at:]), encoding="utf-8")
    for name in missing:
        print(f"{'added the SPDX line to' if add else 'no SPDX line:'} {name}")
    print(f"spdx: {len(files)} files, {len(missing)} {'given the line' if add else 'without the line'}")
    if missing and not add:
        sys.exit(1)


if __name__ == "__main__":
    main()
