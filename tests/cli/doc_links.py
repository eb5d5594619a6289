# SPDX-License-Identifier: MIT
"""Every relative link of the README and docs/*.md resolves.

A link [text](PATH) or [text](PATH#ANCHOR) or [text](#ANCHOR) must name a
file of the repository, and its anchor a heading of that file (the anchors
GitHub makes: lower case, punctuation but '-' and '_' dropped, spaces to
'-'). Addresses with a scheme (https:, mailto:) are not followed: the
machines that run the tests reach no network.

    python3 doc_links.py SOURCE_DIR
"""
import pathlib
import re
import sys

LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)|!\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$")
FENCE = re.compile(r"^\s*(```|~~~)")


def anchors(path):
    """The anchors of a Markdown file's headings, as GitHub makes them."""
    seen, out, fenced = {}, set(), False
    for line in path.read_text(encoding="utf-8").splitlines():
        if FENCE.match(line):
            fenced = not fenced
        m = None if fenced else HEADING.match(line)
        if not m:
            continue
        text = re.sub(r"`|\*|_(?=\w)|(?<=\w)_", "", m.group(1)).lower()
        slug = re.sub(r"[^\w\- ]", "", text).replace(" ", "-")
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        out.add(slug if n == 0 else f"{slug}-{n}")
    return out


def links(path):
    """(line number, target) of each link outside code."""
    fenced = False
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
        if fenced or line.startswith("    "):
            continue
        for m in LINK.finditer(re.sub(r"`[^`]*`", "", line)):
            yield number, m.group(1) or m.group(2)


def main(source):
    root = pathlib.Path(source).resolve()
    pages = [root / "README.md", *sorted((root / "docs").glob("*.md"))]
    broken = []
    for page in pages:
        for number, target in links(page):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                continue
            file_part, _, anchor = target.partition("#")
            linked = (page.parent / file_part).resolve() if file_part else page
            where = f"{page.relative_to(root)}:{number}: {target}"
            if not linked.exists():
                broken.append(f"{where}: no such file")
            elif anchor and linked.suffix == ".md" and anchor not in anchors(linked):
                broken.append(f"{where}: no heading with that anchor in {linked.relative_to(root)}")
    for b in broken:
        print("FAIL", b)
    count = sum(1 for page in pages for _ in links(page))
    print(f"{count} links in {len(pages)} pages, {len(broken)} broken")
    if not broken:
        print("doc links: all checks passed")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
